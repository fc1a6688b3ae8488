//! Host tests: the whirl-sim library (FE rotor, floating rings, run-ups, post-processing), one
//! module per subject. The `whirl` binary end to end is tested in `tests/cli/`.
//!
//! One test binary: `cargo test -p whirl-sim --test host`, one module with
//! `cargo test -p whirl-sim --test host floating_ring`.

#[path = "../support/mod.rs"]
mod support;

mod floating_ring;
mod post_report;
mod post_spectrum;
mod ring_runup;
mod rotor_modal;
mod rotor_properties;
mod runup_smoke;
mod runup_validation;
mod thermal;
