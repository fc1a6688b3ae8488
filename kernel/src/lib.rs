#![cfg_attr(not(test), no_std)]
#![doc = include_str!("../README.md")]

pub mod cavitation;
pub mod error;
pub mod fluid;
pub mod real;
pub mod thermal;

pub use cavitation::{Cavitation, Fraction, HalfSommerfeld, SwiftStieber, Treatment, TwoPhase};
pub use error::{ParamError, SolveError};
pub use fluid::{Fluid, Viscosity};
pub use real::Real;
pub use thermal::ThermalClearance;
