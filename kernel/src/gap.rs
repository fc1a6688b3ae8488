//! Gap geometry (physics notes §1): bore profiles, grooves and journal pose.
//!
//! `h(θ, y) = C(θ, y) − (eX + gX·y)·cos θ − (eY + gY·y)·sin θ`, where `C` is the bore profile
//! supplied by a [`Gap`] and the pose terms come from the journal's displacement and tilt.
//! The film solver samples a `Gap` once, when the film is built, so the profile costs nothing
//! per solve and the solver is not generic over it.

use crate::Real;
use crate::error::{ParamError, in_range, positive};

/// Journal position relative to the bore centre.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Pose<T> {
    /// Displacement eX, m.
    pub ex: T,
    /// Displacement eY, m.
    pub ey: T,
    /// Tilt gX = dX/dZ of the journal axis, m/m.
    pub gx: T,
    /// Tilt gY = dY/dZ of the journal axis, m/m.
    pub gy: T,
}

/// Journal velocity relative to the bore centre (time derivative of [`Pose`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PoseRate<T> {
    /// Velocity vX, m/s.
    pub vx: T,
    /// Velocity vY, m/s.
    pub vy: T,
    /// Tilt rate wX = d(gX)/dt, 1/s.
    pub wx: T,
    /// Tilt rate wY = d(gY)/dt, 1/s.
    pub wy: T,
}

/// A bore profile: clearance and which points are fed at supply pressure.
pub trait Gap<T: Real> {
    /// Bore clearance C(θ, y) of the centred journal, m (including groove depth).
    fn clearance(&self, theta: T, y: T) -> T;
    /// Whether the point (θ, y) lies in a supply groove or hole held at supply pressure.
    fn fed(&self, _theta: T, _y: T) -> bool {
        false
    }
}

/// Plain cylindrical bore.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PlainBore<T> {
    /// Radial clearance c, m.
    pub clearance: T,
}

impl<T: Real> PlainBore<T> {
    /// Validated plain bore.
    pub fn new(clearance: T) -> Result<Self, ParamError> {
        Ok(Self {
            clearance: positive(clearance, "radial clearance c (m)")?,
        })
    }
}

impl<T: Real> Gap<T> for PlainBore<T> {
    #[inline]
    fn clearance(&self, _theta: T, _y: T) -> T {
        self.clearance
    }
}

/// Smallest minimum clearance `c_l (1 − m)` of a lobed bore that [`Multilobe::new`]
/// accepts, m: a nanometre (a real bore's is microns).
pub const MIN_BORE_CLEARANCE: f64 = 1e-9;

/// Largest magnitude of [`Multilobe::first_lobe`] that [`Multilobe::new`] accepts, rad.
pub const MAX_LOBE_ANGLE: f64 = 1.0e3;

/// Multilobe bore: `n` equal lobes, lobe `k` centred at `θ_k = θ_0 + k·2π/n`, with
/// `C = c_l − m·c_l·cos(θ − θ_k)` inside lobe `k` (smallest gap `c_l(1 − m)` at the lobe
/// middle).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Multilobe<T> {
    /// Number of lobes n (2..=8).
    pub lobes: u8,
    /// Lobe clearance c_l, m.
    pub lobe_clearance: T,
    /// Preload m, dimensionless (0 ≤ m < 1).
    pub preload: T,
    /// Centre θ_0 of the first lobe, rad (from +X towards +Y; within ±[`MAX_LOBE_ANGLE`]).
    pub first_lobe: T,
}

impl<T: Real> Multilobe<T> {
    /// Validated multilobe bore.
    pub fn new(
        lobes: u8,
        lobe_clearance: T,
        preload: T,
        first_lobe: T,
    ) -> Result<Self, ParamError> {
        if !(2..=8).contains(&lobes) {
            return Err(ParamError::OutOfRange("number of lobes (2..=8)"));
        }
        positive(lobe_clearance, "lobe clearance c_l (m)")?;
        in_range(
            preload,
            T::ZERO,
            T::ONE - T::from_f64(1e-6),
            "preload m (-)",
        )?;
        // A bore thinner than a nanometre anywhere is a units error, and a subnormal lobe
        // clearance (5e-324 m) rounded the film's gap to 0.
        if !(lobe_clearance * (T::ONE - preload) >= T::from_f64(MIN_BORE_CLEARANCE)) {
            return Err(ParamError::OutOfRange(
                "minimum bore clearance c_l (1 - m) (m, at least 1e-9)",
            ));
        }
        // Beyond a thousand turns an angle is a units error, and near the scalar's range
        // the wrap onto the nearest lobe overflows (f32: a centre at 3.4e38 rad gave a NaN
        // clearance).
        in_range(
            first_lobe,
            -T::from_f64(MAX_LOBE_ANGLE),
            T::from_f64(MAX_LOBE_ANGLE),
            "first lobe centre (rad, within +-1000)",
        )?;
        Ok(Self {
            lobes,
            lobe_clearance,
            preload,
            first_lobe,
        })
    }
    /// Minimum bore clearance c_l(1 − m) of the centred journal, m.
    pub fn min_clearance(&self) -> T {
        self.lobe_clearance * (T::ONE - self.preload)
    }
}

impl<T: Real> Gap<T> for Multilobe<T> {
    fn clearance(&self, theta: T, _y: T) -> T {
        let span = T::TAU / T::from_usize(self.lobes as usize);
        // Angle from the first lobe centre, wrapped to [−span/2, span/2) of the nearest lobe.
        let mut d = theta - self.first_lobe;
        let turns = d / span + T::HALF;
        let k = floor(turns);
        d -= k * span;
        self.lobe_clearance * (T::ONE - self.preload * d.sin_cos().1)
    }
}

/// `floor` without libm's f32/f64 split (exact for the small values used here).
fn floor<T: Real>(x: T) -> T {
    let t = T::from_f64(libm::trunc(x.to_f64()));
    if t > x { t - T::ONE } else { t }
}

/// An axial groove or supply pocket: added depth over an angular span and an axial length,
/// held at supply pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct AxialGroove<T> {
    /// Centre angle, rad (from +X towards +Y).
    pub centre: T,
    /// Angular span, rad.
    pub span: T,
    /// Axial length, m, centred at mid-width (use the film width for a through groove;
    /// the edge nodes always keep their boundary condition).
    pub length: T,
    /// Added depth, m.
    pub depth: T,
}

impl<T: Real> AxialGroove<T> {
    fn contains(&self, theta: T, y: T) -> bool {
        let mut d = theta - self.centre;
        d -= floor(d / T::TAU + T::HALF) * T::TAU;
        d.abs() <= self.span * T::HALF && y.abs() <= self.length * T::HALF
    }
    /// Validates the groove.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::error::finite(self.centre, "groove centre (rad)")?;
        in_range(self.span, T::ZERO, T::TAU, "groove span (rad)")?;
        positive(self.length, "groove axial length (m)")?;
        in_range(self.depth, T::ZERO, T::from_f64(1.0), "groove depth (m)")?;
        Ok(())
    }
}

/// A bore with axial grooves / pockets (borrowed list: a gap is only sampled when a film is
/// built).
#[derive(Clone, Copy, Debug)]
pub struct Grooved<'a, T, G> {
    /// Bore profile without grooves.
    pub bore: G,
    /// Grooves.
    pub grooves: &'a [AxialGroove<T>],
}

impl<T: Real, G: Gap<T>> Gap<T> for Grooved<'_, T, G> {
    fn clearance(&self, theta: T, y: T) -> T {
        let mut c = self.bore.clearance(theta, y);
        for g in self.grooves {
            if g.contains(theta, y) {
                c += g.depth;
            }
        }
        c
    }
    fn fed(&self, theta: T, y: T) -> bool {
        self.bore.fed(theta, y) || self.grooves.iter().any(|g| g.contains(theta, y))
    }
}

/// A bore whose grooves deepen the gap but are **not** held at supply pressure: grooves at the
/// mouths of connecting channels ([`crate::Channel`]), fed by the channels' flow. Wraps any
/// [`Gap`] (typically [`Grooved`]) and keeps its clearance.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NotFed<G>(pub G);

impl<T: Real, G: Gap<T>> Gap<T> for NotFed<G> {
    fn clearance(&self, theta: T, y: T) -> T {
        self.0.clearance(theta, y)
    }
    fn fed(&self, _theta: T, _y: T) -> bool {
        false
    }
}

/// A squeeze-film-damper land with a circumferential supply groove at mid-width held at
/// supply pressure (the outer film of a floating ring).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CircumferentialGroove<T, G> {
    /// Bore profile of the lands.
    pub bore: G,
    /// Groove width b_g, m.
    pub width: T,
    /// Groove depth, m.
    pub depth: T,
}

impl<T: Real, G: Gap<T>> Gap<T> for CircumferentialGroove<T, G> {
    fn clearance(&self, theta: T, y: T) -> T {
        let c = self.bore.clearance(theta, y);
        if y.abs() <= self.width * T::HALF {
            c + self.depth
        } else {
            c
        }
    }
    fn fed(&self, theta: T, y: T) -> bool {
        self.bore.fed(theta, y) || y.abs() <= self.width * T::HALF
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multilobe_profile() {
        let m = Multilobe::new(3, 50e-6, 0.4, core::f64::consts::FRAC_PI_2).unwrap();
        let pi = core::f64::consts::PI;
        // Lobe middle: c_l(1 - m); lobe boundaries (60 deg away): c_l(1 - m cos 60 deg).
        assert!((m.clearance(pi / 2.0, 0.0) - 30e-6).abs() < 1e-18);
        assert!((m.clearance(pi / 2.0 + 2.0 * pi / 3.0, 0.0) - 30e-6).abs() < 1e-15);
        assert!((m.clearance(pi / 2.0 + pi / 3.0 - 1e-9, 0.0) - 40e-6).abs() < 1e-12);
        assert!((m.clearance(pi / 2.0 + pi / 3.0 + 1e-9, 0.0) - 40e-6).abs() < 1e-12);
        // Periodic.
        assert!((m.clearance(0.3, 0.0) - m.clearance(0.3 + 2.0 * pi, 0.0)).abs() < 1e-15);
        assert!((m.clearance(-0.3, 0.0) - m.clearance(2.0 * pi - 0.3, 0.0)).abs() < 1e-15);
        assert!(Multilobe::new(1, 50e-6, 0.4, 0.0).is_err());
    }

    #[test]
    fn grooves_feed_and_deepen() {
        let g = [AxialGroove {
            centre: 0.0,
            span: 0.2,
            length: 0.01,
            depth: 1e-4,
        }];
        let gap = Grooved {
            bore: PlainBore::new(5e-5).unwrap(),
            grooves: &g,
        };
        assert!(gap.fed(6.25, 0.0)); // wraps around 2 pi
        assert!(!gap.fed(0.2, 0.0));
        assert!(!gap.fed(0.0, 0.006));
        assert!((gap.clearance(0.05, 0.0) - 1.5e-4).abs() < 1e-18);
        let sfd = CircumferentialGroove {
            bore: PlainBore::new(1e-4).unwrap(),
            width: 2e-3,
            depth: 1e-3,
        };
        assert!(sfd.fed(1.0, 0.0009) && !sfd.fed(1.0, 0.0011));
    }
}
