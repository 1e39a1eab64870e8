//! `dcf-sim`: the command line. See `dcf-sim --help` and `dcf-sim <command> --help`.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use dcf_sim::analysis::{SettleStatus, summarize};
use dcf_sim::graph::Formation;
use dcf_sim::scenario::{Scenario, VehicleKind, limits, within};
use dcf_sim::shape::Track;
use dcf_sim::{bench, faults, figures, import, output, plot, preflight, sim, sweep};

/// `println!` that ends the process quietly when standard output is closed (`dcf-sim paper | head
/// -1`): with the status a shell gives a process killed by `SIGPIPE`, 141, and no panic.
macro_rules! out {
    ($($arg:tt)*) => {
        say(format_args!($($arg)*))
    };
}

/// The exit status of a process whose reader went away (128 + `SIGPIPE`).
const EXIT_CLOSED_PIPE: i32 = 141;

fn say(args: std::fmt::Arguments) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = writeln!(stdout, "{args}").and_then(|()| stdout.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(EXIT_CLOSED_PIPE);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// Exit statuses of `paper`, `run`, `sweep` and `faults` (see `--help`): the verdict, for scripts.
mod status {
    /// Settled (or in the band from the start) and confined.
    pub const OK: u8 = 0;
    /// Bad input, or the run could not be made (a file, a scenario, the output folder).
    pub const ERROR: u8 = 1;
    /// Not settled (a sweep: some run; faults: some fault did not re-settle).
    pub const NOT_SETTLED: u8 = 3;
    /// Confinement broken: a radius command out of `r +- pi k N_i`, or an aircraft beyond the disc
    /// after joining (or never joining); wins over [`NOT_SETTLED`].
    pub const CONFINEMENT_BROKEN: u8 = 4;
    /// The library output a NaN or infinity; wins over the others.
    pub const NON_FINITE: u8 = 5;
}

/// The status of a verdict: the worst of its failures.
fn verdict_status(settled: bool, confined: bool, finite: bool) -> u8 {
    if !finite {
        status::NON_FINITE
    } else if !confined {
        status::CONFINEMENT_BROKEN
    } else if !settled {
        status::NOT_SETTLED
    } else {
        status::OK
    }
}

/// The process's exit code for `status`, saying why on standard error unless it is 0; `0` anyway
/// with `--report-only`.
fn exit_with(code: u8, report_only: bool) -> ExitCode {
    let why = match code {
        status::NOT_SETTLED => "not settled",
        status::CONFINEMENT_BROKEN => "confinement broken",
        status::NON_FINITE => "a non-finite output",
        _ => return ExitCode::from(code),
    };
    if report_only {
        eprintln!("dcf-sim: verdict {why} (status {code}); --report-only: exit status 0");
        ExitCode::SUCCESS
    } else {
        eprintln!("dcf-sim: exit status {code}: {why} (--report-only exits 0)");
        ExitCode::from(code)
    }
}

/// The GVF distributed circular formation in simulation (the gvf_dcf library in the loop).
///
/// Desired inter-vehicle angles are in tenths of a degree everywhere (900 = 90 degrees): in the
/// formation JSON (`desired_intervehicle_angles`, as dcfInitTables.py sends it to the aircraft) and
/// in scenario files (`desired_angles_ddeg`).
#[derive(Parser, Debug)]
#[command(
    name = "dcf-sim",
    version,
    subcommand_required = true,
    arg_required_else_help = true,
    after_help = "Outputs go to --out DIR (default out/<scenario>): timeseries.csv, summary.json, and \
                  trajectories, errors, decay and radius plots as SVG and PNG (sweep: \
                  sweep_summary.json and settle_histogram.svg/.png). Scenario keys: \
                  sim/scenarios/README.md.\n\nExit status of paper, run, sweep and faults: 0 settled (or within the \
                  band from the start) and confined; 1 bad input or a failed run (file, scenario, output); 2 a usage \
                  error (unknown option, bad value); 3 not settled (sweep: some run; faults: some fault did not \
                  re-settle for the dwell); 4 confinement broken (a radius command outside r +- pi k N_i, or an \
                  aircraft beyond the disc after joining, or never joining; wins over 3); 5 a non-finite library \
                  output (wins over both). The reason goes to standard error. --report-only exits 0 whatever the \
                  verdict once the run itself worked. check exits 1 when it refuses the formation (2 on a usage \
                  error), wind 1 on FAIL; a closed standard output \
                  (`| head`) ends the process quietly with status 141."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Fly the paper's flight (the built-in scenario: 3 aircraft, 600 s) and plot it (exit status 3
    /// when not settled, 4 when the confinement broke: see `dcf-sim --help`).
    Paper(RunOptions),
    /// Fly any scenario file (TOML; see sim/scenarios/README.md for its keys) and plot it (exit
    /// status 3 when not settled, 4 when the confinement broke: see `dcf-sim --help`).
    Run {
        /// The scenario file (TOML). A formation JSON goes into a scenario's
        /// `[formation] file = ".."`, or to `dcf-sim check`.
        #[arg(value_name = "SCENARIO.toml")]
        scenario: PathBuf,
        #[command(flatten)]
        options: RunOptions,
    },
    /// Analyse a formation and check it before it flies: cycles, eigenvalues of B^T B, predicted
    /// rate, confinement disc; refused (exit status 1, one line per refusal, each followed by its
    /// fix) for a cycle (unless --allow-cycles), a disconnected graph, ids that are not the
    /// --aircraft, r - pi k N_i below the 1 m the tracker flies, or two aircraft at the same
    /// altitude whose settled targets come closer than --min-distance-m. Exit status 2: a usage
    /// error.
    Check {
        /// A formation JSON (the ground script's file), a scenario TOML, or `paper`.
        #[arg(value_name = "FORMATION.json|SCENARIO.toml|paper")]
        file: String,
        /// Circle radius r [m] (default: the file's, else 80).
        #[arg(long, value_name = "M", value_parser = radius_m, allow_negative_numbers = true)]
        radius: Option<f64>,
        /// Formation gain k [m/rad], >= 0 (default: the file's, else 10).
        #[arg(long, value_name = "K", value_parser = gain_k, allow_negative_numbers = true)]
        gain: Option<f64>,
        /// Airspeed v [m/s] (default: the scenario's, else 13).
        #[arg(long, value_name = "V", value_parser = airspeed_mps, allow_negative_numbers = true)]
        airspeed: Option<f64>,
        #[command(flatten)]
        preflight: PreflightArgs,
    },
    /// Run N seeded variations of a scenario in parallel on all cores, and count how many settle
    /// (exit status 3 when a run does not settle, 4 when one breaks the confinement).
    Sweep {
        /// The scenario file (TOML), or `paper` for the built-in one.
        #[arg(value_name = "SCENARIO.toml|paper")]
        scenario: String,
        /// Number of runs (seeds SEED, SEED + 1, ..), at least 1.
        #[arg(short = 'n', long, value_name = "N", default_value_t = 100, value_parser = runs, allow_negative_numbers = true)]
        runs: usize,
        #[command(flatten)]
        options: RunOptions,
    },
    /// Fly the paper's flight (500 s) under each radio and sensor fault, and print a table of
    /// faults against outcomes, each judged as `run` judges a flight (exit status 3 when a fault does
    /// not re-settle within the band for the settling dwell, 4 when it breaks the confinement, 5 when
    /// the library outputs a non-finite value).
    Faults(RunOptions),
    /// Fly the wind and late-radio scenarios (built in: sim/scenarios/wind_*.toml and latency*.toml) and
    /// print their figures against the targets: the spread in 5 m/s of wind, wind-aware, settles with
    /// its largest error over the last 300 s at most 10 deg (goal 5), at most 15 deg on the on-board
    /// wind estimate; the consensus no worse wind-aware; a 200 ms link with reordering, compensated,
    /// within 2 deg of no delay on board (exit status 1 when a target is missed).
    Wind {
        /// Output folder: one folder per scenario with its plots, timeseries.csv and summary.json,
        /// and figures.md with the table.
        #[arg(short, long, value_name = "DIR", default_value = "out/wind")]
        out: PathBuf,
        /// Seeds per scenario: its file's seed and the ones after it; each figure is judged on its
        /// mean over them (the folders hold the file seed's flights) [default: 32].
        #[arg(long, value_name = "N", default_value_t = figures::DEFAULT_SEEDS, value_parser = clap::value_parser!(u64).range(1..=1000))]
        seeds: u64,
    },
    /// Measure simulated aircraft-ticks per second on one core.
    Bench,
    /// Judge and plot a flight recorded elsewhere (e.g. Paparazzi NPS): read a CSV in the
    /// simulator's timeseries.csv columns and write summary.json and the same plots as `run`.
    Analyze {
        /// The scenario of the flight (formation, circle, gains, link blackouts, analysis keys);
        /// its `duration_s` becomes the CSV's last time.
        #[arg(value_name = "SCENARIO.toml")]
        scenario: PathBuf,
        /// The time series: t_s, and per aircraft east_ID_m, north_ID_m, radius_cmd_ID_m,
        /// roll_ID_deg (optional: per edge eK_TAIL_HEAD_deg and onboard_eK_TAIL_HEAD_deg,
        /// per aircraft fresh_ID).
        #[arg(long, value_name = "FILE")]
        csv: PathBuf,
        /// Output folder (summary.json and the plots; the CSV is not rewritten).
        #[arg(short, long, value_name = "DIR")]
        out: PathBuf,
    },
}

/// What `check` is told about the flight beyond the formation.
#[derive(Args, Debug)]
struct PreflightArgs {
    /// Register a graph with cycles anyway (prints why cycles can trap).
    #[arg(long)]
    allow_cycles: bool,
    /// The AC_IDs that fly, e.g. 21,22,23: every formation id must be one of them.
    #[arg(long, value_name = "ID,ID,..", value_parser = aircraft_ids)]
    aircraft: Option<IdList>,
    /// The altitude of each aircraft [m], in the order of --aircraft (else of the formation's
    /// ids), e.g. 0,2,5 [default: all at one altitude].
    #[arg(long, value_name = "M,M,..", value_parser = altitudes_m, allow_negative_numbers = true)]
    altitude_separation_m: Option<NumberList>,
    /// Closest two aircraft at the same altitude (within 1 m) may be once settled [m] [default:
    /// 10 for fixed-wing aircraft, 3 for rovers].
    #[arg(long, value_name = "M", value_parser = min_distance_m)]
    min_distance_m: Option<f64>,
    /// What flies, for the default --min-distance-m [default: a scenario's `[vehicle] kind`, else
    /// fixed-wing].
    #[arg(long, value_name = "KIND", value_parser = ["fixed-wing", "rover"])]
    vehicle: Option<String>,
}

/// Where the results go and which seed flies.
#[derive(Args, Debug)]
struct RunOptions {
    /// Output folder [default: out/<scenario>].
    #[arg(short, long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Seed of every random draw (the scenario's by default; a sweep's first seed).
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// Exit 0 whatever the verdict once the run itself worked (without it: 3 not settled, 4
    /// confinement broken, 5 a non-finite output; see `dcf-sim --help`).
    #[arg(long)]
    report_only: bool,
}

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("expected a number, found `{s}`"))
}

fn ranged(s: &str, key: &str, (low, high): (f64, f64), unit: &str) -> Result<f64, String> {
    let v = number(s)?;
    within(key, v, low, high, unit).map_err(|e| e.to_string())?;
    Ok(v)
}

fn radius_m(s: &str) -> Result<f64, String> {
    ranged(s, "--radius", limits::RADIUS_M, "m")
}

fn gain_k(s: &str) -> Result<f64, String> {
    ranged(s, "--gain", limits::GAIN_K, "m/rad")
}

fn airspeed_mps(s: &str) -> Result<f64, String> {
    ranged(s, "--airspeed", limits::AIRSPEED_MPS, "m/s")
}

/// A comma-separated list of AC_IDs (one option value).
#[derive(Clone, Debug)]
struct IdList(Vec<u8>);

/// A comma-separated list of numbers (one option value).
#[derive(Clone, Debug)]
struct NumberList(Vec<f64>);

fn aircraft_ids(s: &str) -> Result<IdList, String> {
    let mut ids: Vec<u8> = Vec::new();
    for part in s.split(',') {
        let id = match part.trim().parse::<u8>() {
            Ok(id) if id >= 1 => id,
            _ => {
                return Err(format!(
                    "expected AC_IDs from 1 to 255 separated by commas (e.g. 21,22,23), found `{part}`"
                ));
            }
        };
        if ids.contains(&id) {
            return Err(format!("aircraft {id} is given twice"));
        }
        ids.push(id);
    }
    Ok(IdList(ids))
}

fn altitudes_m(s: &str) -> Result<NumberList, String> {
    s.split(',')
        .map(|part| match part.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(format!(
                "expected one altitude in metres per aircraft, separated by commas (e.g. 0,2,5), found `{part}`"
            )),
        })
        .collect::<Result<Vec<f64>, String>>()
        .map(NumberList)
}

fn min_distance_m(s: &str) -> Result<f64, String> {
    match number(s)? {
        v if v.is_finite() && (0.0..=10_000.0).contains(&v) => Ok(v),
        v => Err(format!("expected a distance from 0 to 10000 m, found {v}")),
    }
}

/// Largest sweep.
const MAX_RUNS: usize = 1_000_000;

fn runs(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_RUNS).contains(&n) => Ok(n),
        _ => Err(format!(
            "expected a whole number of runs from 1 to {MAX_RUNS}, found `{s}`"
        )),
    }
}

fn load(arg: &str) -> Result<Scenario> {
    if arg == "paper" && !Path::new(arg).exists() {
        Ok(Scenario::paper())
    } else {
        Scenario::load(Path::new(arg))
    }
}

fn run_one(mut scenario: Scenario, options: &RunOptions) -> Result<u8> {
    if let Some(seed) = options.seed {
        scenario.spec.seed = seed;
    }
    let spec = &scenario.spec;
    let analysis = scenario.analyse_formation();
    out!("formation of {}:", scenario.name);
    out!("  {}", angles_line(&scenario.formation));
    for line in analysis
        .report(spec.circle.radius_m, spec.gains.k, scenario.speed_mps())
        .lines()
    {
        out!("  {line}");
    }
    if analysis.cycles > 0 {
        eprintln!(
            "warning: the formation graph has a cycle; the paper's convergence result does not cover it"
        );
    }
    let t0 = Instant::now();
    let result = sim::simulate(&scenario, true)?;
    let sim_s = t0.elapsed().as_secs_f64();
    let summary = summarize(&scenario, &result);
    let out = options
        .out
        .clone()
        .unwrap_or_else(|| Path::new("out").join(&scenario.name));
    let files = output::write_all(&out, &scenario, &result.trace, &summary)?;
    out!(
        "\nsimulated {} aircraft for {:.0} s ({} ticks each) in {:.3} s",
        scenario.ids().len(),
        scenario.spec.duration_s,
        result.ticks,
        sim_s
    );
    out!("\nsummary:\n{}", summary.table());
    out!("wrote:");
    for f in files {
        out!("  {}", f.display());
    }
    out!("\n{}", summary.verdict);
    Ok(verdict_status(
        summary.settle_status != SettleStatus::NotSettled,
        summary.confinement_held,
        summary.nonfinite_outputs == 0,
    ))
}

/// The desired angles as sent (tenths of a degree) and in degrees, edge by edge.
fn angles_line(formation: &Formation) -> String {
    let angles: Vec<String> = formation
        .edges()
        .iter()
        .map(|e| {
            format!(
                "{}-{}: {} ddeg = {} deg",
                formation.ids[e.tail],
                formation.ids[e.head],
                e.angle_ddeg,
                e.angle_deg()
            )
        })
        .collect();
    format!(
        "desired angles (tenths of a degree, as sent): {}",
        angles.join(", ")
    )
}

/// What `check` found.
enum CheckOutcome {
    /// The formation may fly.
    Passed,
    /// Refused: the reasons are printed.
    Refused,
    /// The options do not fit the formation (exit status 2).
    Usage(String),
}

fn check(
    file: &str,
    radius: Option<f64>,
    gain: Option<f64>,
    airspeed: Option<f64>,
    pre: &PreflightArgs,
) -> Result<CheckOutcome> {
    let is_json = Path::new(file)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let (formation, r, k, v, track, direction, rover) = if is_json {
        let text = std::fs::read_to_string(file).with_context(|| format!("cannot read {file}"))?;
        let parsed = Formation::from_upstream_json(&text).with_context(|| file.to_string())?;
        let r = radius.or(parsed.radius_m).unwrap_or(80.0);
        let k = gain.or(parsed.gain).unwrap_or(10.0);
        within(
            "desired_stationary_radius_meters",
            r,
            limits::RADIUS_M.0,
            limits::RADIUS_M.1,
            "m",
        )
        .with_context(|| file.to_string())?;
        within("gain", k, limits::GAIN_K.0, limits::GAIN_K.1, "m/rad")
            .with_context(|| file.to_string())?;
        (
            parsed.formation,
            r,
            k,
            airspeed.unwrap_or(13.0),
            Track::circles([0.0, 0.0]),
            1.0,
            false,
        )
    } else {
        let s = load(file)?;
        let (r, k, v) = (
            radius.unwrap_or(s.spec.circle.radius_m),
            gain.unwrap_or(s.spec.gains.k),
            airspeed.unwrap_or(s.speed_mps()),
        );
        let track = s.track();
        let direction = f64::from(s.spec.circle.direction.sign());
        let rover = s.spec.vehicle.kind == VehicleKind::Rover;
        (s.formation, r, k, v, track, direction, rover)
    };
    let rover = pre.vehicle.as_deref().map_or(rover, |v| v == "rover");
    let aircraft = pre.aircraft.as_ref().map(|a| a.0.clone());
    let altitudes = pre.altitude_separation_m.as_ref().map(|a| a.0.clone());
    if let Some(alt) = &altitudes {
        let (what, count) = match &aircraft {
            Some(a) => ("--aircraft", a.len()),
            None => ("the formation's ids", formation.ids.len()),
        };
        if alt.len() != count {
            return Ok(CheckOutcome::Usage(format!(
                "--altitude-separation-m: expected one altitude per aircraft of {what} ({count}), found {}",
                alt.len()
            )));
        }
    }
    let options = preflight::Options {
        allow_cycles: pre.allow_cycles,
        aircraft,
        altitudes_m: altitudes,
        min_distance_m: pre.min_distance_m.unwrap_or(if rover {
            preflight::MIN_DISTANCE_ROVER_M
        } else {
            preflight::MIN_DISTANCE_FIXED_WING_M
        }),
        direction,
        rover,
    };
    let analysis = formation.analyse(&track, r, k, v);
    out!(
        "formation {file} (ids {:?}), r = {r} m, k = {k}, v = {v} m/s",
        formation.ids
    );
    out!("  {}", angles_line(&formation));
    for line in analysis.report(r, k, v).lines() {
        out!("  {line}");
    }
    let verdict = preflight::check(&formation, &analysis, &track, r, k, &options);
    let altitudes = match &options.altitudes_m {
        Some(a) => format!("altitudes {a:?} m"),
        None => "all at one altitude".to_string(),
    };
    out!(
        "  separation: {altitudes}, minimum {} m between the settled targets of two aircraft within {} m of altitude",
        options.min_distance_m,
        preflight::SAME_ALTITUDE_M
    );
    for note in &verdict.notes {
        out!("note: {note}");
    }
    for refusal in &verdict.refusals {
        out!("REFUSED ({}): {}", refusal.kind, refusal.problem);
        out!("  fix: {}", refusal.fix);
    }
    if verdict.refusals.is_empty() {
        out!("OK");
        Ok(CheckOutcome::Passed)
    } else {
        out!("FAIL: {} refusal(s)", verdict.refusals.len());
        Ok(CheckOutcome::Refused)
    }
}

fn run_sweep(scenario: &str, runs: usize, options: &RunOptions) -> Result<u8> {
    let scenario = load(scenario)?;
    let first = options.seed.unwrap_or(scenario.spec.seed);
    out!(
        "sweeping {} over {runs} seeds on {} threads",
        scenario.name,
        rayon::current_num_threads()
    );
    let t0 = Instant::now();
    let summary = sweep::sweep(&scenario, runs, first, true)?;
    out!(
        "done in {:.1} s\n{}",
        t0.elapsed().as_secs_f64(),
        summary.table()
    );
    let out = options
        .out
        .clone()
        .unwrap_or_else(|| Path::new("out").join(format!("{}-sweep", scenario.name)));
    summary.write(&out)?;
    out!(
        "wrote {}/sweep_summary.json and settle_histogram.svg/.png",
        out.display()
    );
    Ok(verdict_status(
        summary.not_settled_runs == 0,
        summary.confinement_broken_runs == 0,
        summary.nonfinite_runs == 0,
    ))
}

fn run_faults(options: &RunOptions) -> Result<u8> {
    let mut base = Scenario::paper();
    if let Some(seed) = options.seed {
        base.spec.seed = seed;
    }
    let timeline = faults::Timeline::paper();
    let cases = faults::cases(&base, &timeline);
    out!(
        "flying the paper's scenario ({:.0} s, seed {}) under {} faults on {} threads",
        timeline.duration_s,
        base.spec.seed,
        cases.len() - 1,
        rayon::current_num_threads()
    );
    let t0 = Instant::now();
    let outcomes = faults::run_all(&cases)?;
    out!("done in {:.1} s\n", t0.elapsed().as_secs_f64());
    out!("{}", faults::table(&outcomes));
    out!(
        "{}",
        faults::notes(&outcomes, "from random starts 150 m to 400 m out")
    );
    let out = options
        .out
        .clone()
        .unwrap_or_else(|| Path::new("out").join("faults"));
    for o in &outcomes {
        output::write_all(
            &out.join(&o.case.name),
            &o.case.scenario,
            &o.result.trace,
            &o.summary,
        )?;
    }
    out!(
        "wrote {}/<fault>/ (plots, timeseries.csv, summary.json)",
        out.display()
    );
    let code = outcomes
        .iter()
        .map(|o| verdict_status(o.settled(), o.confined(), o.result.nonfinite_outputs == 0))
        .max()
        .unwrap_or(status::OK);
    if code != status::OK {
        out!("FAIL: a fault broke a property (see the table)");
    }
    Ok(code)
}

fn run_wind(out: &Path, seeds: u64) -> Result<bool> {
    let scenarios = figures::scenarios()?;
    out!(
        "flying {} wind and late-radio scenarios, {seeds} seeds each, on {} threads",
        scenarios.len(),
        rayon::current_num_threads()
    );
    let t0 = Instant::now();
    let flights = figures::fly(&scenarios, seeds)?;
    out!("done in {:.1} s\n", t0.elapsed().as_secs_f64());
    let rows = figures::figures(&flights);
    let table = figures::table(&rows);
    let notes = figures::notes(&flights);
    out!("{table}\n{notes}");
    // The file seed's flight of each scenario.
    for f in flights.iter().filter(|f| {
        scenarios
            .iter()
            .any(|s| s.name == f.scenario.name && s.spec.seed == f.scenario.spec.seed)
    }) {
        output::write_all(
            &out.join(&f.scenario.name),
            &f.scenario,
            &f.result.trace,
            &f.summary,
        )?;
    }
    let md = out.join("figures.md");
    std::fs::write(&md, format!("{table}\n{notes}"))
        .with_context(|| format!("cannot write {}", md.display()))?;
    out!(
        "wrote {} and {}/<scenario>/ (plots, timeseries.csv, summary.json)",
        md.display(),
        out.display()
    );
    let ok = rows.iter().all(|r| r.pass);
    if !ok {
        out!("FAIL: a figure misses its target (see the table)");
    }
    Ok(ok)
}

fn run_analyze(scenario: &Path, csv: &Path, out: &Path) -> Result<()> {
    let mut scenario = Scenario::load(scenario)?;
    let text =
        std::fs::read_to_string(csv).with_context(|| format!("cannot read {}", csv.display()))?;
    let trace = import::read_trace(&scenario, &text).with_context(|| csv.display().to_string())?;
    scenario.spec.duration_s = trace.t[trace.len() - 1];
    let result = sim::RunResult {
        trace,
        ..sim::RunResult::default()
    };
    let summary = summarize(&scenario, &result);
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let json_path = out.join("summary.json");
    let json = serde_json::to_string_pretty(&summary).context("summary to JSON")?;
    std::fs::write(&json_path, json + "\n")
        .with_context(|| format!("cannot write {}", json_path.display()))?;
    let plots = plot::write_run_plots(out, &scenario, &result.trace, &summary)
        .with_context(|| format!("cannot draw the plots in {}", out.display()))?;
    out!(
        "analysed {} samples of {} aircraft from {}",
        result.trace.len(),
        scenario.ids().len(),
        csv.display()
    );
    out!("\nsummary:\n{}", summary.table());
    out!("wrote:\n  {}", json_path.display());
    for f in plots {
        out!("  {}", f.display());
    }
    out!("\n{}", summary.verdict);
    Ok(())
}

fn run_bench() -> Result<()> {
    let report = bench::run(1.0)?;
    out!("one core, release build:");
    out!(
        "  throughput (8 aircraft, 3000 s, no recording): {:.2} million aircraft-ticks/s",
        report.ticks_per_s / 1e6
    );
    out!(
        "  paper scenario (3 aircraft, 600 s at 20 Hz): {:.4} s simulation ({:.2} million aircraft-ticks/s), {:.4} s with recording and analysis",
        report.paper_sim_s,
        report.paper_ticks_per_s / 1e6,
        report.paper_total_s
    );
    Ok(())
}

fn main_inner(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Paper(options) => {
            return Ok(exit_with(
                run_one(Scenario::paper(), &options)?,
                options.report_only,
            ));
        }
        Command::Run { scenario, options } => {
            return Ok(exit_with(
                run_one(Scenario::load(&scenario)?, &options)?,
                options.report_only,
            ));
        }
        Command::Check {
            file,
            radius,
            gain,
            airspeed,
            preflight,
        } => match check(&file, radius, gain, airspeed, &preflight)? {
            CheckOutcome::Passed => {}
            CheckOutcome::Refused => return Ok(ExitCode::from(1)),
            CheckOutcome::Usage(why) => {
                eprintln!("error: {why}");
                return Ok(ExitCode::from(2));
            }
        },
        Command::Sweep {
            scenario,
            runs,
            options,
        } => {
            return Ok(exit_with(
                run_sweep(&scenario, runs, &options)?,
                options.report_only,
            ));
        }
        Command::Faults(options) => {
            return Ok(exit_with(run_faults(&options)?, options.report_only));
        }
        Command::Wind { out, seeds } => {
            if !run_wind(&out, seeds)? {
                return Ok(ExitCode::from(1));
            }
        }
        Command::Bench => run_bench()?,
        Command::Analyze { scenario, csv, out } => run_analyze(&scenario, &csv, &out)?,
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    // Bad arguments: clap prints the error and a usage line and exits with status 2.
    let cli = Cli::parse();
    match main_inner(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(status::ERROR)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }
}
