//! Canonical films shared by unit tests, integration tests, benches and the firmware
//! (feature `fixtures`).
//!
//! All fixtures are isoviscous unless named otherwise, SI, pressures absolute.

use crate::Real;
use crate::cavitation::{Cavitation, TwoPhase};
use crate::error::ParamError;
use crate::film::{Boundary, Edges, Journal};
use crate::fluid::{Fluid, Viscosity};
use crate::gap::{AxialGroove, Grooved, Multilobe, PlainBore};
use crate::grid::Grid;

/// Radius of the plain test journal, m (50 mm bore).
pub const PLAIN_RADIUS: f64 = 0.025;
/// Width of the plain test journal, m (L/D = 0.5).
pub const PLAIN_WIDTH: f64 = 0.025;
/// Radial clearance of the plain test journal, m.
pub const PLAIN_CLEARANCE: f64 = 5.0e-5;
/// Viscosity of the test oil, Pa·s.
pub const OIL_VISCOSITY: f64 = 0.02;
/// Density of the test oil, kg/m³.
pub const OIL_DENSITY: f64 = 850.0;
/// Thermal conductivity of the test oil, W/(m·K) (a mineral oil).
pub const OIL_CONDUCTIVITY: f64 = 0.13;
/// Ambient pressure, Pa.
pub const AMBIENT: f64 = 1.0e5;
/// Film temperature of the fixtures, K.
pub const TEMPERATURE: f64 = 323.15;

/// Isoviscous test oil.
pub fn oil<T: Real>() -> Fluid<T> {
    Fluid {
        density: T::from_f64(OIL_DENSITY),
        specific_heat: T::from_f64(1900.0),
        conductivity: T::from_f64(OIL_CONDUCTIVITY),
        viscosity: Viscosity::Constant(T::from_f64(OIL_VISCOSITY)),
    }
}

/// Two-phase parameters of a mineral oil: p0 = 1 bar, T0 = 293.15 K, r_B0 = 1 %, α_B = 0.085.
pub fn two_phase<T: Real>() -> TwoPhase<T> {
    TwoPhase {
        p0: T::from_f64(1.0e5),
        t0: T::from_f64(293.15),
        r_b0: T::from_f64(0.01),
        alpha_b: T::from_f64(0.085),
    }
}

/// Ambient (flooded) edges and ambient supply.
pub fn ambient<T: Real>() -> Boundary<T> {
    Boundary {
        ambient_pressure: T::from_f64(AMBIENT),
        supply_pressure: T::from_f64(AMBIENT),
        edges: Edges::Ambient,
    }
}

/// Plain journal (R = 25 mm, B = 25 mm, c = 50 µm) with cavitation model `cav`.
pub fn plain_journal<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize>(
    cav: C,
) -> Result<Journal<T, C, NX, NY>, ParamError> {
    plain_journal_with(
        T::from_f64(PLAIN_RADIUS),
        T::from_f64(PLAIN_WIDTH),
        T::from_f64(PLAIN_CLEARANCE),
        cav,
    )
}

/// Plain journal of any size.
pub fn plain_journal_with<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize>(
    radius: T,
    width: T,
    clearance: T,
    cav: C,
) -> Result<Journal<T, C, NX, NY>, ParamError> {
    Journal::new(
        Grid::new(radius, width)?,
        &PlainBore::new(clearance)?,
        cav,
        oil(),
        ambient(),
    )
}

/// Inner film of a seed-like semi-floating ring: R = 9 mm, B = 9 mm, three lobes
/// (c_l = 30 µm, preload 0.3, first lobe at 90°), three feed grooves at the channel mouths
/// (30°, 150°, 270°; 12° span, 3 mm long, 0.2 mm deep) at 3 bar supply, free-draining edges.
pub fn seed_inner_film<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize>(
    cav: C,
) -> Result<Journal<T, C, NX, NY>, ParamError> {
    let deg = T::PI / T::from_f64(180.0);
    let lobes = Multilobe {
        lobes: 3,
        lobe_clearance: T::from_f64(30e-6),
        preload: T::from_f64(0.3),
        first_lobe: T::from_f64(90.0) * deg,
    };
    let groove = |c: f64| AxialGroove {
        centre: T::from_f64(c) * deg,
        span: T::from_f64(12.0) * deg,
        length: T::from_f64(3e-3),
        depth: T::from_f64(2e-4),
    };
    let grooves = [groove(30.0), groove(150.0), groove(270.0)];
    let gap = Grooved {
        bore: lobes,
        grooves: &grooves,
    };
    let grid = Grid::new(T::from_f64(9e-3), T::from_f64(9e-3))?;
    let boundary = Boundary {
        ambient_pressure: T::from_f64(AMBIENT),
        supply_pressure: T::from_f64(3.0e5),
        edges: Edges::FreeDraining,
    };
    Journal::new(grid, &gap, cav, oil(), boundary)
}
