//! Kernel tests: properties and internal consistency of the film solver (whirl-kernel), one
//! module per subject. Comparisons with published results are in `tests/validation/`.
//!
//! One test binary: `cargo test --test kernel`, one module with
//! `cargo test --test kernel film_channels`.

mod content_balance;
mod film_channels;
mod film_coefficient_check;
mod film_dynamic;
mod film_jfo;
mod film_properties;
mod fuzz_kernel;
mod random_poses;
mod thermal;
mod thrust;
mod viscosity_field;
