//! The condition monitor (`whirl-monitor`) against independent references.
//!
//! One test binary: `cargo test --test monitor`.
//!
//! - **Load estimate**: the host's full model (`whirl bearing`: the kernel film at 80x13 in
//!   f64, its static equilibrium under a known load) gives the journal's position; the
//!   monitor's film model (the firmware's reduced grid, f32) at that position must give the
//!   load back. This is the monitor's use in the field: the probes give the static
//!   position, the model the load.

mod fuzz_monitor;
mod load;
mod runup;
