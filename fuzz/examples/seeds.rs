//! Writes the seed corpus: `cargo +nightly run --example seeds -- [CORPUS_DIR]` (default `corpus`,
//! relative to fuzz/). Each seed is checked to decode back to its calls and to pass the harness.
use std::path::PathBuf;

use gvf_dcf_fuzz::{Harness, decode_ops, encode_ops, run_raw_state, seeds};

fn main() {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "corpus".into()));
    let api = dir.join("api_sequence");
    let raw = dir.join("raw_state");
    std::fs::create_dir_all(&api).expect("create corpus/api_sequence");
    std::fs::create_dir_all(&raw).expect("create corpus/raw_state");
    for (name, ops) in seeds::all() {
        let bytes = encode_ops(&ops);
        assert_eq!(
            decode_ops(&bytes, usize::MAX),
            ops,
            "seed {name} does not round-trip"
        );
        Harness::new().run_bytes(&bytes, usize::MAX);
        std::fs::write(api.join(format!("seed_{name}")), &bytes).expect("write seed");
        println!(
            "api_sequence/seed_{name}: {} calls, {} bytes",
            ops.len(),
            bytes.len()
        );
    }
    // raw_state: [flags][state bytes][estimator bytes, with flags bit 1][calls].
    for seed in seeds::raw_states() {
        let bytes = seed.bytes();
        run_raw_state(&bytes, usize::MAX);
        std::fs::write(raw.join(format!("seed_{}", seed.name)), &bytes).expect("write seed");
        println!(
            "raw_state/seed_{}: {} calls, {} bytes",
            seed.name,
            seed.ops.len(),
            bytes.len()
        );
    }
}
