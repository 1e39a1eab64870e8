//! The table "Defaults: simulator and module" of `sim/scenarios/README.md` against its sources: the
//! simulator's defaults through its own API, the module's from the `DCF_` section of `gvf_dcf.xml`
//! and the `#define DCF_...` defaults of `gvf_dcf_pprz.c` (a `GVF_DCF_` name resolved through
//! `include/gvf_dcf.h`). A cell that no longer says its source's value, a reason beside two values
//! that agree (or none beside two that differ), or a module define the table lacks fails.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

use dcf_sim::scenario::{Direction, Scenario, WindAwareMode, limits};

use common::path3;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

fn read(path: &str) -> String {
    let path = Path::new(ROOT).join(path);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// One row of the table.
#[derive(Debug)]
struct Row {
    sim_key: String,
    sim_default: String,
    module_define: String,
    module_default: String,
    reason: String,
}

/// The rows of the table under `## Defaults: simulator and module`.
fn table() -> Vec<Row> {
    let readme = read("sim/scenarios/README.md");
    let (_, section) = readme
        .split_once("\n## Defaults: simulator and module\n")
        .expect("the README has the defaults section");
    let rows: Vec<Row> = section
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .map(|line| {
            let cells: Vec<String> = line
                .trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().to_string())
                .collect();
            assert_eq!(cells.len(), 6, "a row of six cells: {line}");
            Row {
                sim_key: cells[1].clone(),
                sim_default: cells[2].clone(),
                module_define: cells[3].trim_matches('`').to_string(),
                module_default: cells[4].clone(),
                reason: cells[5].clone(),
            }
        })
        .collect();
    assert!(rows.len() > 10, "the table has its rows: {rows:?}");
    rows
}

/// The first word of a cell, without its backticks and quotes: the default it states.
fn stated(cell: &str) -> String {
    cell.split_whitespace()
        .next()
        .unwrap_or("")
        .trim_matches(|c| c == '`' || c == '"')
        .to_string()
}

/// `#define NAME VALUE` lines of a C header or source, by name (the first of each).
fn c_defines(text: &str) -> BTreeMap<String, String> {
    let mut defines = BTreeMap::new();
    for line in text.lines() {
        let mut words = line.split_whitespace();
        if words.next() == Some("#define")
            && let (Some(name), Some(value)) = (words.next(), words.next())
        {
            defines.entry(name.to_string()).or_insert(value.to_string());
        }
    }
    defines
}

/// The module's defaults: `DCF_NAME` to its value, from `gvf_dcf_pprz.c`'s `#ifndef DCF_NAME` /
/// `#define DCF_NAME VALUE` pairs, checked against the XML's `<define name="NAME" value="..."/>`
/// where the XML has it (and every XML define must be one of the source's); a `GVF_DCF_` value is
/// the header's.
fn module_defaults() -> BTreeMap<String, String> {
    let header = c_defines(&read("include/gvf_dcf.h"));
    let resolve = |value: &str| -> String {
        let value = header.get(value).map_or(value, String::as_str);
        match value.strip_suffix('f') {
            Some(number) if number.parse::<f64>().is_ok() => number.to_string(),
            _ => value.to_string(),
        }
    };
    let source = read("paparazzi_module/modules/gvf_dcf/gvf_dcf_pprz.c");
    let lines: Vec<&str> = source.lines().map(str::trim).collect();
    let mut defaults = BTreeMap::new();
    for w in lines.windows(2) {
        let (Some(name), Some(define)) =
            (w[0].strip_prefix("#ifndef "), w[1].strip_prefix("#define "))
        else {
            continue;
        };
        if let Some(value) = define.strip_prefix(name).and_then(|v| v.strip_prefix(' '))
            && name.starts_with("DCF_")
        {
            defaults.insert(name.to_string(), resolve(value.trim()));
        }
    }
    assert!(defaults.len() > 10, "the source's defaults: {defaults:?}");

    let xml = read("paparazzi_module/modules/gvf_dcf/gvf_dcf.xml");
    let (_, section) = xml
        .split_once(r#"<section name="DCF" prefix="DCF_">"#)
        .expect("the XML's DCF_ section");
    let (section, _) = section.split_once("</section>").expect("its end");
    let attribute = |tag: &str, key: &str| -> Option<String> {
        let (_, rest) = tag.split_once(&format!(" {key}=\""))?;
        Some(rest.split_once('"')?.0.to_string())
    };
    for tag in section.split("<define").skip(1) {
        let name = format!("DCF_{}", attribute(tag, "name").expect("a name"));
        let value = resolve(&attribute(tag, "value").expect("a value"));
        let in_source = defaults
            .get(&name)
            .unwrap_or_else(|| panic!("{name} of the XML has no default in gvf_dcf_pprz.c"));
        assert!(
            same(&value, in_source),
            "{name}: the XML says {value}, gvf_dcf_pprz.c {in_source}"
        );
    }
    defaults
}

/// Two stated values are the same: equal numbers (to the precision of an `f32`), else equal text.
fn same(a: &str, b: &str) -> bool {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => (x - y).abs() <= 1e-6 * x.abs().max(y.abs()).max(1.0),
        _ => a == b,
    }
}

/// A simulator default: as the table states it, and in the unit of the module's setting (none for
/// a setting the simulator does not have).
struct SimDefault {
    stated: String,
    in_module_unit: Option<f64>,
}

/// The simulator's default of each key of the table, from the scenario a file of nothing but its
/// formation gives (every section's `Default`), and the rover's lowest speed.
fn sim_default(key: &str) -> SimDefault {
    let s = Scenario::from_toml_str(&path3([1, 2, 3], [0, 0]), "defaults.toml", None)
        .expect("a minimal file is accepted");
    let spec = &s.spec;
    let number = |x: f64| SimDefault {
        stated: x.to_string(),
        in_module_unit: Some(x),
    };
    match key {
        "`[gains] max_neighbors`" => number(f64::from(spec.gains.max_neighbors)),
        "`[gains] k`" => number(spec.gains.k),
        "`[circle] radius_m`" => number(spec.circle.radius_m),
        "`[gains] timeout_ms`" => number(f64::from(spec.gains.timeout_ms)),
        "`[gains] ke`" => number(spec.gains.ke),
        "`[gains] kn`" => number(spec.gains.kn),
        "`[gains] roll_max_rad`" => number(spec.gains.roll_max_rad),
        "`[link] compensate_ms`" => number(f64::from(spec.link.compensate_ms)),
        "`[wind_aware] estimator_tau_s`" => number(spec.wind_aware.estimator_tau_s),
        "`[wind_aware] ratio_max`" => number(spec.wind_aware.ratio_max),
        "`[vehicle] speed_mps` (lowest)" => number(limits::ROVER_SPEED_MPS.0),
        // DCF_BROADTIME is the period in ms.
        "`[link] rate_hz`" => SimDefault {
            stated: spec.link.rate_hz.to_string(),
            in_module_unit: Some(1000.0 / spec.link.rate_hz),
        },
        // DCF_PHASE_GATE is in radians.
        "`[gains] phase_gate_deg`" => SimDefault {
            stated: spec.gains.phase_gate_deg.to_string(),
            in_module_unit: Some(spec.gains.phase_gate_deg.to_radians()),
        },
        // DCF_S is the sign.
        "`[circle] direction`" => SimDefault {
            stated: match spec.circle.direction {
                Direction::Clockwise => "clockwise",
                Direction::CounterClockwise => "counter_clockwise",
            }
            .to_string(),
            in_module_unit: Some(f64::from(spec.circle.direction.sign())),
        },
        "`[gains] predict_phase`" => SimDefault {
            stated: spec.gains.predict_phase.to_string(),
            in_module_unit: Some(f64::from(u8::from(spec.gains.predict_phase))),
        },
        // DCF_WIND_SOURCE: 0 none, 1 Paparazzi's state (the simulator's true wind), 2 the estimate.
        "`[wind_aware] mode`" => SimDefault {
            stated: match spec.wind_aware.mode {
                WindAwareMode::Off => "off",
                WindAwareMode::True => "true",
                WindAwareMode::Onboard => "onboard",
            }
            .to_string(),
            in_module_unit: Some(match spec.wind_aware.mode {
                WindAwareMode::Off => 0.0,
                WindAwareMode::True => 1.0,
                WindAwareMode::Onboard => 2.0,
            }),
        },
        "none" => SimDefault {
            stated: "none".to_string(),
            in_module_unit: None,
        },
        other => panic!("the table names a simulator key this test does not know: {other}"),
    }
}

#[test]
fn the_defaults_table_says_what_the_simulator_and_the_module_default_to() {
    let module = module_defaults();
    let rows = table();
    for row in &rows {
        let sim = sim_default(&row.sim_key);
        assert!(
            same(&stated(&row.sim_default), &sim.stated),
            "{}: the table says {:?}, the simulator defaults to {}",
            row.sim_key,
            row.sim_default,
            sim.stated
        );
        let value = module
            .get(&row.module_define)
            .unwrap_or_else(|| panic!("{} has no default in the module", row.module_define));
        assert!(
            same(&stated(&row.module_default), value),
            "{}: the table says {:?}, the module defaults to {value}",
            row.module_define,
            row.module_default
        );
        let agree = match (sim.in_module_unit, value.parse::<f64>()) {
            (Some(x), Ok(y)) => same(&x.to_string(), &y.to_string()),
            _ => false,
        };
        if agree {
            assert_eq!(
                row.reason, "-",
                "{}: the two agree, the table gives a reason",
                row.sim_key
            );
        } else {
            assert!(
                row.reason.len() > 20,
                "{} ({}) and {} ({value}) differ: the table must say why",
                row.sim_key,
                sim.stated,
                row.module_define
            );
        }
    }
    for name in module.keys() {
        assert!(
            rows.iter().any(|r| &r.module_define == name),
            "the module's {name} is not in the table"
        );
    }
}

#[test]
fn the_table_check_can_fail() {
    assert!(!same("0.4", "0.5"));
    assert!(same("0.7", &f64::from(0.7f32).to_string()));
    assert_eq!(stated("`\"clockwise\"`"), "clockwise");
    assert_eq!(stated("200 ms (5 Hz)"), "200");
    let defines = c_defines("#define GVF_DCF_MAX_ROLL_RAD 1.5\n#define X 2");
    assert_eq!(defines["GVF_DCF_MAX_ROLL_RAD"], "1.5");
}
