//! `whirl`: dynamics of rotors on hydrodynamic (oil-film) bearings.
//!
//! This facade re-exports the two crates of the project so that integration tests and
//! benchmarks can name both:
//!
//! - [`kernel`] (`whirl-kernel`): `no_std`, heap-free film physics (Reynolds equation with
//!   mass-conserving two-phase cavitation, forces, coefficients, thermal helpers);
//! - [`sim`] (`whirl-sim`): the host simulator (finite-element rotor, bearings, run-up, CLI).

pub use whirl_kernel as kernel;
pub use whirl_sim as sim;
