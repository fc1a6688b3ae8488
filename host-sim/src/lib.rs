//! `whirl-sim`: the host simulator of `whirl`.
//!
//! It reuses the film physics of [`whirl_kernel`] at full grid and adds what needs a heap or
//! is too big for a device: the finite-element rotor, bearings made of several films, time
//! integration, post-processing and I/O. The command-line tool `whirl` is a thin layer over
//! the modules in [`cli`].
//!
//! # Layers
//!
//! Every dependency between the modules points down this list; a module uses any module
//! below it and none above, and modules on one line do not use each other.
//!
//! ```text
//! cli                  the `whirl` subcommands: arguments, tables, exit codes
//! post                 run folders -> spectrogram, envelope, figures of merit, plots, summary.json
//! runup                Model (immutable) + State (plain value) + Films + Integrator; linear analyses
//! bearing  ring  rotor `whirl bearing` on one film | floating-ring bodies and their statics | FE rotor, modal, Campbell
//! film                 the film trait, the kernel-backed journal film (one grid x cavitation dispatch), contact, one-film equilibrium
//! config               case files (serde), validated once; errors name key and unit
//! units  error  plot   unit conversions | SimError | plotting helpers (no physics)
//! whirl_kernel         the physics of one film (no_std)
//! ```
//!
//! | module | owns |
//! |---|---|
//! | [`config`] | every case-file table and its checks |
//! | [`film`] | [`film::FilmBearing`]: motion in, loads and linearisation out; [`film::build_film`] |
//! | [`bearing`] | `whirl bearing` on one journal film ([`bearing::run`]) |
//! | [`ring`] | floating rings: their films, body and statics; `whirl bearing` on a ring case |
//! | [`rotor`] | Timoshenko FE rotor, Craig-Bampton reduction, modes, Campbell diagrams |
//! | [`runup`] | the nonlinear run-up and its linear stability / unbalance analyses |
//! | [`post`] | post-processing of run folders |
//! | [`cli`] | the subcommands of `whirl` |

pub mod bearing;
pub mod cli;
pub mod config;
pub mod error;
pub mod film;
pub mod plot;
pub mod post;
pub mod ring;
pub mod rotor;
pub mod runup;
pub mod thermal;
pub mod units;

pub use error::SimError;
