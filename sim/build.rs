//! Compiles the aircraft model (`model/aircraft_model.h`, shared with the C tests and the firmware
//! closed loop) for the simulator.

fn main() {
    println!("cargo:rerun-if-changed=model/aircraft_model.h");
    println!("cargo:rerun-if-changed=model/aircraft_model.c");
    cc::Build::new()
        .file("model/aircraft_model.c")
        .include("model")
        .opt_level(2)
        // The model's arithmetic is plain IEEE double, as Rust's: no fused multiply-adds.
        .flag_if_supported("-ffp-contract=off")
        .warnings_into_errors(true)
        .compile("dcf_aircraft_model");
}
