//! `dcf-sim`: flies the paper's formation experiment (and any other scenario) with the `gvf_dcf`
//! library in the loop, plots it, predicts it from the formation graph, and sweeps it.
//!
//! The program is `src/main.rs`; everything it does is here so that tests can call it.

pub mod analysis;
pub mod angle;
pub mod bench;
pub mod distribution;
pub mod faults;
pub mod figures;
pub mod graph;
pub mod import;
pub mod model;
pub mod output;
pub mod plot;
pub mod preflight;
pub mod rng;
pub mod rover;
pub mod scenario;
pub mod shape;
pub mod sim;
pub mod sweep;
pub mod wind;
pub mod windfield;
