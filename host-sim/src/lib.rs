//! `whirl-sim`: the host simulator of `whirl`.
//!
//! It reuses the film physics of [`whirl_kernel`] at full grid and adds what needs a heap or
//! is too big for a device: the finite-element rotor, bearings made of several films, time
//! integration, post-processing and I/O. The command-line tool `whirl` is a thin layer over
//! the modules in [`cli`].

pub mod bearing;
pub mod cli;
pub mod error;
pub mod plot;
pub mod post;
pub mod ring;
pub mod rotor;
pub mod runup;

pub use error::SimError;
