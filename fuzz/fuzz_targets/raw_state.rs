//! A corrupted or foreign `gvf_dcf_state` (the first byte: bit 0 forces the "initialised" magic,
//! bit 1 says a corrupted `gvf_dcf_wind_estimator` follows the state; the next
//! `sizeof(gvf_dcf_state)` bytes: the state; then, with bit 1, `sizeof(gvf_dcf_wind_estimator)`
//! bytes of the estimator), then a sequence of C-ABI calls on them. No byte pattern may make the
//! library misbehave: statuses stay documented, outputs finite and bounded, and refusals change
//! nothing. After a successful `gvf_dcf_init` (`gvf_dcf_wind_estimator_init`) the full model-based
//! checks resume for the state (the estimator).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    gvf_dcf_fuzz::run_raw_state(data, 512);
});
