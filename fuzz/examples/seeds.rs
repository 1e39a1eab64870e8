//! Writes the seed corpus: `cargo +nightly run --example seeds -- [CORPUS_DIR]` (default `corpus`,
//! relative to fuzz/). Each seed is checked to decode back to its calls.
use std::path::PathBuf;

use gvf_dcf_fuzz::{Harness, decode_ops, encode_ops, seeds};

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
    // raw_state: [flags][state bytes][calls] (src/seeds.rs says which).
    for (name, flags, state, ops) in seeds::raw_states() {
        let mut bytes = vec![flags];
        bytes.extend_from_slice(&state);
        bytes.extend_from_slice(&encode_ops(&ops));
        std::fs::write(raw.join(format!("seed_{name}")), &bytes).expect("write seed");
        println!(
            "raw_state/seed_{name}: {} calls, {} bytes",
            ops.len(),
            bytes.len()
        );
    }
}
