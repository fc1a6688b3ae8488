#![cfg_attr(not(test), no_std)]
#![doc = include_str!("../README.md")]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]
// Stencil and block-matrix loops index several arrays by the same (i, j, k); range loops
// read as the equations they implement.
#![allow(clippy::needless_range_loop)]
// `!(x > tiny)` is deliberate: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod cavitation;
pub mod error;
pub mod film;
#[cfg(any(test, feature = "fixtures"))]
pub mod fixtures;
pub mod fluid;
pub mod gap;
pub mod grid;
pub mod real;
pub mod thermal;
pub mod thrust;

pub use cavitation::{
    Cavitation, ElrodAdams, Fraction, HalfSommerfeld, SwiftStieber, Treatment, TwoPhase,
};
pub use error::{ParamError, SolveError};
pub use film::{
    Boundary, Channel, CoefficientScratch, Coefficients, EarlierContent, Edges, FilmFluxes,
    FilmOutput, FilmState, Journal, Kinematics, MAX_CHANNELS, NodeKind, SolveInfo, SolveOnly,
    SolveOptions, SolveWorkspace, StateVisitor, StorageTolerance, TR_BDF2_ERROR_CONSTANT,
    TR_BDF2_GAMMA, TimeScheme, Transient, TranslationalScratch, TranslationalWorkspace, Workspace,
};
pub use fluid::{Fluid, MAX_VISCOSITY_POINTS, Viscosity, ViscosityTable};
pub use gap::{
    AxialGroove, CircumferentialGroove, Gap, Grooved, Multilobe, NotFed, PlainBore, Pose, PoseRate,
};
pub use grid::{Field, Grid};
pub use real::Real;
pub use thermal::{
    FilmBalance, FilmFlows, FilmTemperatures, LumpedFilm, OilPath, ThermalClearance,
    ThermalNetwork, Wall,
};
pub use thrust::{Thrust, ThrustCoefficients, ThrustKinematics, ThrustOutput, ThrustPads};
