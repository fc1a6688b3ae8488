//! Cavitation models: how a film handles pressures below the gas saturation or cavitation
//! pressure. One trait, four models, static dispatch: the film solver is generic over it.
//!
//! Pressures are **absolute** (Pa) and temperatures absolute (K) throughout.
//!
//! The film's unknown at a node ([`FilmState::pressure`](crate::film::FilmState::pressure))
//! is the absolute pressure for every model except [`ElrodAdams`], whose unknown is a
//! universal variable in pascals that carries the pressure in the full film and the
//! lubricant fraction in the cavitated zone. [`Cavitation::film_pressure`] maps the unknown
//! to the pressure (identity for the other models).

use crate::Real;
use crate::error::{ParamError, positive};

/// Lubricant (volume) fraction F and its pressure derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fraction<T> {
    /// Lubricant fraction F in (0, 1], dimensionless.
    pub f: T,
    /// ∂F/∂p, 1/Pa (one-sided from below at the saturation kink).
    pub df_dp: T,
}

/// How the film solver must treat a cavitation model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Treatment {
    /// F ≡ 1 and no constraint: the Reynolds equation is linear, one linear solve.
    Linear,
    /// F = F(p) smooth below saturation: Newton with projection onto p ≥ `floor`.
    Fraction,
    /// F ≡ 1 with the complementarity condition p ≥ `floor` (semi-smooth Newton /
    /// primal-dual active set).
    Complementarity,
}

/// A cavitation model.
pub trait Cavitation<T: Real>: Copy {
    /// How the solver treats this model.
    const TREATMENT: Treatment;
    /// Lubricant fraction F and ∂F/∂p at absolute pressure `p` (Pa) and temperature `t` (K).
    /// `p` is the film's unknown (see [`Cavitation::film_pressure`]): for [`ElrodAdams`] the
    /// universal variable, and the derivative is with respect to it.
    fn fraction(&self, p: T, t: T) -> Fraction<T>;
    /// The film pressure of the unknown `u` (Pa, absolute) and its derivative `dp/du`: the
    /// pressure whose differences drive the Poiseuille flux, that feeds the channels and
    /// loads the surfaces. Identity for every model whose unknown is the pressure (the
    /// default); `max(u, p_cav)` for [`ElrodAdams`] (one-sided derivative, 1 at the kink).
    #[inline]
    fn film_pressure(&self, u: T) -> (T, T) {
        (u, T::ONE)
    }
    /// Lowest admissible absolute pressure, Pa (`None`: unbounded).
    fn floor(&self) -> Option<T>;
    /// Checks the model's parameters (a film checks them when it is built: the models'
    /// fields are public, so a model need not have come from its checked constructor).
    /// Default: nothing to check.
    fn validate(&self) -> Result<(), ParamError> {
        Ok(())
    }
    /// Universal variable u(p) of the Newton update and du/dp, at pressure `p` (Pa) and
    /// temperature `t` (K). Newton steps are taken in u: for the two-phase model u = F below
    /// saturation, so a step is linear in the lubricant fraction there. Default: u = p.
    #[inline]
    fn universal(&self, p: T, _t: T) -> (T, T) {
        (p, T::ONE)
    }
    /// Inverse of [`Cavitation::universal`]: the pressure of universal value `u`, Pa.
    #[inline]
    fn pressure_of(&self, u: T, _t: T) -> T {
        u
    }
    /// Gauge pressure that loads the surfaces, Pa, from the solved gauge pressure.
    /// Identity except for half-Sommerfeld.
    #[inline]
    fn load_pressure(&self, p_gauge: T) -> T {
        p_gauge
    }
    /// Whether shear in the cavitated zone scales with F (two-phase) or is taken over the full
    /// film (the convention of the classic design tables).
    const SHEAR_SCALES_WITH_FRACTION: bool;
    /// Whether F and the film pressure are piecewise linear in the unknown (JFO), with kinks
    /// where a node changes between full film and cavitation. A Newton step then solves the
    /// linear system of the current branches exactly, and the solver takes it whole (an
    /// active-set iteration, as for the complementarity model) instead of damping it: a damped
    /// step stops between the kinks, where the next linearisation is no better. Default:
    /// false (smooth models: damped Newton with line search).
    const PIECEWISE_LINEAR: bool = false;
}

/// Mass-conserving two-phase model with Henry/Bunsen gas solubility (S 8-18, as corrected in
/// the physics notes: dissolved gas mass proportional to p).
///
/// `F(p, T) = p / ((r_B0 + α_B) p0 T/T0 + (1 − α_B) p)`, clipped at 1 above the saturation
/// pressure `p_sat = (1 + r_B0/α_B) p0 T/T0`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TwoPhase<T> {
    /// Reference pressure p0 of the bubble content, Pa (absolute).
    pub p0: T,
    /// Reference temperature T0 of the bubble content, K.
    pub t0: T,
    /// Bubble content r_B0 at the reference state: undissolved gas volume / liquid volume.
    pub r_b0: T,
    /// Bunsen solubility coefficient α_B, dimensionless (0.08-0.09 for mineral oils).
    pub alpha_b: T,
}

impl<T: Real> TwoPhase<T> {
    /// Lowest saturation pressure at which the model's pointwise functions are finite, Pa
    /// (physical ones are near 1 bar): below it the slope ∂F/∂p at p = 0, `a/a²` with
    /// `a = α_B p_sat`, can overflow (an f32 `a²` underflowed at p0 = 1e-23 Pa; at a
    /// temperature of 1e-308 K even an f64's did).
    pub const MIN_SATURATION_PRESSURE: f64 = 1.0e-10;

    /// Builds a validated model.
    pub fn new(p0: T, t0: T, r_b0: T, alpha_b: T) -> Result<Self, ParamError> {
        positive(p0, "two-phase reference pressure p0 (Pa)")?;
        positive(t0, "two-phase reference temperature T0 (K)")?;
        positive(r_b0, "bubble content r_B0 (-)")?;
        crate::error::in_range(
            alpha_b,
            T::EPSILON,
            T::ONE - T::EPSILON,
            "Bunsen coefficient alpha_B (-)",
        )?;
        let model = Self {
            p0,
            t0,
            r_b0,
            alpha_b,
        };
        // The model's pressure scale (r_B0 + α_B) p0 and its saturation pressure at T0 must
        // be numbers of the scalar, inside the domain of its functions: an f32 r_B0 of 7e31
        // made the scale infinite, and `fraction` answered ∂F/∂p = NaN.
        crate::error::in_range(
            model.saturation_pressure(t0),
            T::from_f64(Self::MIN_SATURATION_PRESSURE),
            T::from_f64(f64::MAX),
            "two-phase saturation pressure (1 + r_B0/alpha_B) p0 (Pa, at least 1e-10)",
        )?;
        Ok(model)
    }

    /// Saturation pressure p_sat at temperature `t` (K), Pa: F = 1 at and above it. The
    /// model's pointwise functions are finite wherever this is finite and at least
    /// [`TwoPhase::MIN_SATURATION_PRESSURE`] (every film temperature; a film solve turns a
    /// temperature outside into [`SolveError::NonFinite`](crate::SolveError)).
    #[inline]
    pub fn saturation_pressure(&self, t: T) -> T {
        (T::ONE + self.r_b0 / self.alpha_b) * self.p0 * t / self.t0
    }

    /// Pressure-related fraction F_D = F/p (S 18), 1/Pa. Finite at p → 0.
    #[inline]
    pub fn pressure_related(&self, p: T, t: T) -> T {
        let a = (self.r_b0 + self.alpha_b) * self.p0 * t / self.t0;
        let p = p.max(T::ZERO);
        let d = a + (T::ONE - self.alpha_b) * p;
        // F = p/d below saturation, F = 1 above: F_D = min(1/d, 1/p).
        let fd = T::ONE / d;
        if p * fd > T::ONE { T::ONE / p } else { fd }
    }
}

impl<T: Real> Cavitation<T> for TwoPhase<T> {
    const TREATMENT: Treatment = Treatment::Fraction;
    const SHEAR_SCALES_WITH_FRACTION: bool = true;

    /// As [`TwoPhase::new`] (a struct literal with α_B = −0.45 gave fractions of −3).
    fn validate(&self) -> Result<(), ParamError> {
        Self::new(self.p0, self.t0, self.r_b0, self.alpha_b).map(|_| ())
    }

    /// (S 17) with the clip F ≤ 1; ∂F/∂p = a/(a + (1−α)p)² below saturation.
    #[inline]
    fn fraction(&self, p: T, t: T) -> Fraction<T> {
        let a = (self.r_b0 + self.alpha_b) * self.p0 * t / self.t0;
        let p = p.max(T::ZERO);
        let d = a + (T::ONE - self.alpha_b) * p;
        let f = p / d;
        if f >= T::ONE {
            Fraction {
                f: T::ONE,
                df_dp: T::ZERO,
            }
        } else {
            Fraction {
                f,
                df_dp: a / (d * d),
            }
        }
    }

    fn floor(&self) -> Option<T> {
        Some(T::ZERO)
    }

    /// `u = p/(a + (1 − α)p)` (= F) below p_sat = a/α, continued linearly with the same slope
    /// α²/a above it (C¹), where `a = (r_B0 + α_B) p0 T/T0`.
    #[inline]
    fn universal(&self, p: T, t: T) -> (T, T) {
        let a = (self.r_b0 + self.alpha_b) * self.p0 * t / self.t0;
        let al = self.alpha_b;
        let p_sat = a / al;
        if p >= p_sat {
            let s = al * al / a;
            (T::ONE + (p - p_sat) * s, s)
        } else {
            let p = p.max(T::ZERO);
            let d = a + (T::ONE - al) * p;
            (p / d, a / (d * d))
        }
    }

    #[inline]
    fn pressure_of(&self, u: T, t: T) -> T {
        let a = (self.r_b0 + self.alpha_b) * self.p0 * t / self.t0;
        let al = self.alpha_b;
        if u >= T::ONE {
            a / al + (u - T::ONE) * a / (al * al)
        } else {
            let u = u.max(T::ZERO);
            a * u / (T::ONE - (T::ONE - al) * u)
        }
    }
}

/// Gümbel / half-Sommerfeld: the film is solved full (F = 1, linear), and negative gauge
/// pressure is dropped when forces are integrated. Not mass conserving; the seed's
/// comparison case.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct HalfSommerfeld;

impl<T: Real> Cavitation<T> for HalfSommerfeld {
    const TREATMENT: Treatment = Treatment::Linear;
    const SHEAR_SCALES_WITH_FRACTION: bool = false;
    #[inline]
    fn fraction(&self, _p: T, _t: T) -> Fraction<T> {
        Fraction {
            f: T::ONE,
            df_dp: T::ZERO,
        }
    }
    fn floor(&self) -> Option<T> {
        None
    }
    #[inline]
    fn load_pressure(&self, p_gauge: T) -> T {
        p_gauge.max(T::ZERO)
    }
}

/// Reynolds / Swift-Stieber: p ≥ p_cav as a complementarity condition (film rupture where
/// p = p_cav and the full-film balance would demand lower pressure). Matches the classic
/// design tables (Raimondi & Boyd).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SwiftStieber<T> {
    /// Cavitation pressure p_cav, Pa (absolute).
    pub p_cav: T,
}

impl<T: Real> Cavitation<T> for SwiftStieber<T> {
    const TREATMENT: Treatment = Treatment::Complementarity;
    const SHEAR_SCALES_WITH_FRACTION: bool = false;
    #[inline]
    fn fraction(&self, _p: T, _t: T) -> Fraction<T> {
        Fraction {
            f: T::ONE,
            df_dp: T::ZERO,
        }
    }
    fn floor(&self) -> Option<T> {
        Some(self.p_cav)
    }
}

/// Jakobsson-Floberg-Olsson (JFO) mass-conserving cavitation in the universal variable of
/// Elrod and Adams: `p ≥ p_cav`, `0 ≤ θ ≤ 1`, `(p − p_cav)(1 − θ) = 0`, with the lubricant
/// fraction θ carried by the Couette flux and stored in `∂(hθ)/∂t`, and the Poiseuille flux
/// driven by the pressure alone (zero inside a cavitated zone, where `p = p_cav`).
///
/// # The unknown
///
/// The film's unknown `u` (Pa, [`FilmState::pressure`](crate::film::FilmState::pressure)) is
/// one number per node that is the pressure in the full film and the lubricant fraction in
/// the cavitated zone:
///
/// - `u ≥ p_cav`: full film, `p = u`, `θ = 1`;
/// - `u < p_cav`: cavitated, `p = p_cav`, `θ = 1 + (u − p_cav)/P_s`,
///
/// with the fixed scale `P_s` = [`ElrodAdams::FRACTION_SCALE`] (1 bar) and the floor
/// `u ≥ p_cav − P_s` (θ ≥ 0) that the Newton iterates are projected on. `P_s` only sets how
/// far a Newton step in `u` moves θ (the conditioning): the discrete equations in `(p, θ)`
/// and so their solution do not depend on it. It is a constant rather than `p_cav` so that a
/// small cavitation pressure (the two-phase model's limit, `p_cav → 0`) does not make θ
/// hypersensitive to `u`. Both complementarity branches meet at `u = p_cav` (`p = p_cav`,
/// `θ = 1`); the map is continuous and piecewise linear, so the film solver's Newton is
/// semi-smooth, with the one-sided derivatives of the full-film side at the kink (`dp/du =
/// 1`, `dθ/du = 0`), which keeps a film at rest on the cavitation pressure (e.g. the cold
/// start at `p_amb = p_cav`) a full film with a regular Jacobian.
///
/// # What the film solver does with it
///
/// [`Treatment::Fraction`] with [`Cavitation::PIECEWISE_LINEAR`]: semi-smooth Newton in `u`
/// itself ([`Cavitation::universal`] is the identity) with full steps (an active-set
/// iteration: each step solves the linear system of the current full/cavitated branches
/// exactly) and projection on the floor; no chord steps. A cold solve starts, as for the
/// two-phase model, from the full-film (linear) step; its sub-floor pressures are projected on
/// the floor (θ = 0), and the next step, exact on each branch, transports θ through the cavity
/// from there. A cavitated node whose outflow does not grow with its own θ (no Couette outflow
/// and no storage, e.g. a quasi-static film with no sliding and `∂h/∂t = 0` there; or a
/// quasi-static squeeze closing the gap faster than the Couette flow empties it) has no
/// usable diagonal in the Jacobian; the solver puts the
/// full-film diagonal there instead (see `film/assembly.rs`), which holds θ where nothing
/// feeds the node and lets the node fill where its neighbours feed it. Edges: as the
/// two-phase model, held at ambient pressure, or free-draining (zero gradient of `u`) where a
/// held edge would draw fluid in: a cavitated zone at a drained edge then neither sucks air
/// nor oil in. Shear in the cavitated zone scales with θ (the striated-flow convention of
/// JFO). Forces use the gauge film pressure, without clipping.
///
/// # A mass-conserving film needs a feed
///
/// A steady JFO film keeps only the lubricant that reaches it: a supply groove or hole, a
/// channel, or flooded edges at ambient pressure above `p_cav` (which then draw oil into a
/// sub-ambient cavity). With `p_cav` equal to the ambient pressure, ambient edges and no
/// supply, nothing replaces the oil that leaves at the edges, and the only steady states are
/// starved films without load (their lubricant content is then not even fixed by the steady
/// equations). The quasi-static transient (`F ∂h/∂t`) also drops the cavity's memory
/// `h ∂θ/∂t`; for squeeze motion use [`Transient::History`](crate::film::Transient::History).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ElrodAdams<T> {
    /// Cavitation pressure p_cav, Pa (absolute).
    pub p_cav: T,
}

impl<T: Real> ElrodAdams<T> {
    /// Pressure scale `P_s` of the lubricant fraction in the universal variable, Pa: in the
    /// cavitated zone `θ = 1 + (u − p_cav)/P_s`. One bar, the order of the ambient pressures
    /// the films run at; only the conditioning of the Newton steps depends on it.
    pub const FRACTION_SCALE: f64 = 1.0e5;

    /// Builds a validated model: `p_cav > 0` (Pa, absolute).
    pub fn new(p_cav: T) -> Result<Self, ParamError> {
        positive(p_cav, "JFO cavitation pressure p_cav (Pa, absolute)")?;
        Ok(Self { p_cav })
    }

    /// The universal variable of film pressure `p` (Pa) and lubricant fraction `theta`: `p`
    /// where `p > p_cav` (full film, θ = 1 implied), else `p_cav − P_s (1 − θ)`, θ clipped to
    /// `[0, 1]`.
    #[inline]
    pub fn unknown_of(&self, p: T, theta: T) -> T {
        if p > self.p_cav {
            p
        } else {
            let theta = theta.max(T::ZERO).min(T::ONE);
            self.p_cav - T::from_f64(Self::FRACTION_SCALE) * (T::ONE - theta)
        }
    }
}

impl<T: Real> Cavitation<T> for ElrodAdams<T> {
    const TREATMENT: Treatment = Treatment::Fraction;
    const SHEAR_SCALES_WITH_FRACTION: bool = true;
    const PIECEWISE_LINEAR: bool = true;

    /// As [`ElrodAdams::new`].
    fn validate(&self) -> Result<(), ParamError> {
        Self::new(self.p_cav).map(|_| ())
    }

    /// θ of the universal variable `u` and `dθ/du`: 1 and 0 at and above `p_cav`,
    /// `1 + (u − p_cav)/P_s` and `1/P_s` below, down to the floor (θ = 0, where the slope is
    /// still `1/P_s`: one-sided from above, so Newton can refill an empty node); 0 and 0 below
    /// the floor (only a drained edge's extrapolation goes there).
    #[inline]
    fn fraction(&self, u: T, _t: T) -> Fraction<T> {
        if u >= self.p_cav {
            Fraction {
                f: T::ONE,
                df_dp: T::ZERO,
            }
        } else {
            let s = T::from_f64(Self::FRACTION_SCALE);
            let f = T::ONE + (u - self.p_cav) / s;
            if f >= T::ZERO {
                Fraction {
                    f,
                    df_dp: T::ONE / s,
                }
            } else if u >= self.p_cav - s {
                // The floor itself, where rounding left f a few ulps below zero.
                Fraction {
                    f: T::ZERO,
                    df_dp: T::ONE / s,
                }
            } else {
                Fraction {
                    f: T::ZERO,
                    df_dp: T::ZERO,
                }
            }
        }
    }

    fn floor(&self) -> Option<T> {
        Some(self.p_cav - T::from_f64(Self::FRACTION_SCALE))
    }

    #[inline]
    fn film_pressure(&self, u: T) -> (T, T) {
        if u >= self.p_cav {
            (u, T::ONE)
        } else {
            (self.p_cav, T::ZERO)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oil() -> TwoPhase<f64> {
        TwoPhase::new(1e5, 293.15, 0.01, 0.085).unwrap()
    }

    #[test]
    fn fraction_is_one_at_and_above_saturation() {
        let m = oil();
        let t = 350.0;
        let ps = m.saturation_pressure(t);
        // Independent: p_sat = (1 + r_B0/alpha_B) p0 T/T0.
        assert!((ps - (1.0 + 0.01 / 0.085) * 1e5 * 350.0 / 293.15).abs() < 1e-6);
        assert!((m.fraction(ps * (1.0 - 1e-12), t).f - 1.0).abs() < 1e-9);
        assert_eq!(m.fraction(2.0 * ps, t).f, 1.0);
        assert_eq!(m.fraction(2.0 * ps, t).df_dp, 0.0);
    }

    #[test]
    fn fraction_bounds_and_monotonic() {
        let m = oil();
        let mut last = -1.0;
        for k in 0..=400 {
            let p = 2e5 * k as f64 / 400.0;
            let fr = m.fraction(p, 320.0);
            assert!(fr.f >= 0.0 && fr.f <= 1.0);
            assert!(fr.f >= last);
            last = fr.f;
            if k > 0 {
                assert!(fr.f > 0.0);
            }
        }
        assert_eq!(m.fraction(0.0, 320.0).f, 0.0);
        // F_D finite at p = 0 and equal to 1/a.
        let a = (0.01 + 0.085) * 1e5 * 320.0 / 293.15;
        assert!((m.pressure_related(0.0, 320.0) - 1.0 / a).abs() < 1e-18);
    }

    #[test]
    fn derivative_matches_central_difference() {
        let m = oil();
        for &p in &[1e3, 2e4, 6e4, 1e5] {
            let h = p * 1e-6;
            let fd = (m.fraction(p + h, 300.0).f - m.fraction(p - h, 300.0).f) / (2.0 * h);
            let an = m.fraction(p, 300.0).df_dp;
            assert!((fd - an).abs() <= 1e-6 * an.abs(), "p={p}: {fd} vs {an}");
        }
    }

    #[test]
    fn universal_variable_round_trips_and_is_c1() {
        let m = oil();
        let t = 330.0;
        let ps = m.saturation_pressure(t);
        for &p in &[0.0, 1e3, 3e4, 0.999 * ps, ps, 1.001 * ps, 3e5, 5e6] {
            let (u, du) = m.universal(p, t);
            assert!(
                (m.pressure_of(u, t) - p).abs() <= 1e-9 * p.max(1.0),
                "p {p}"
            );
            // u = F below saturation.
            if p < ps {
                assert!((u - m.fraction(p, t).f).abs() < 1e-15);
            }
            // du/dp against a central difference (smooth except exactly at p_sat).
            if (p - ps).abs() > 1e-3 * ps && p > 0.0 {
                let h = 1e-6 * p;
                let fd = (m.universal(p + h, t).0 - m.universal(p - h, t).0) / (2.0 * h);
                assert!((fd - du).abs() < 1e-6 * du, "p {p}: {fd} vs {du}");
            }
        }
        // C¹ at the saturation pressure.
        let below = m.universal(ps * (1.0 - 1e-9), t).1;
        let above = m.universal(ps * (1.0 + 1e-9), t).1;
        assert!((below - above).abs() < 1e-6 * above);
    }

    #[test]
    fn higher_temperature_releases_more_gas() {
        // S §5: heating shifts the phase transition to higher pressure.
        let m = oil();
        assert!(m.saturation_pressure(380.0) > m.saturation_pressure(300.0));
        assert!(m.fraction(1e5, 380.0).f < m.fraction(1e5, 300.0).f);
    }

    #[test]
    fn elrod_adams_branches_meet_at_the_cavitation_pressure() {
        const P_CAV: f64 = 0.3e5;
        let m = ElrodAdams::new(P_CAV).unwrap();
        let ps = ElrodAdams::<f64>::FRACTION_SCALE;
        let fl = m.floor().unwrap();
        assert_eq!(fl, P_CAV - ps);
        // A sweep of the unknown from below the floor to well into the full film.
        for k in 0..=400 {
            let u = fl - 0.1 * ps + 3.0 * ps * k as f64 / 400.0;
            let fr = m.fraction(u, 300.0);
            let (p, dp) = m.film_pressure(u);
            // JFO: p ≥ p_cav, 0 ≤ θ ≤ 1 and (p − p_cav)(1 − θ) = 0.
            assert!(p >= P_CAV && (0.0..=1.0).contains(&fr.f), "u {u}");
            assert_eq!((p - P_CAV) * (1.0 - fr.f), 0.0, "u {u}");
            if u >= P_CAV {
                assert_eq!((p, dp, fr.f, fr.df_dp), (u, 1.0, 1.0, 0.0));
            } else if u >= fl {
                // θ = 1 + (u − p_cav)/P_s, independent of the temperature.
                assert!((fr.f - (1.0 + (u - P_CAV) / ps)).abs() < 1e-15);
                assert_eq!((p, dp, fr.df_dp), (P_CAV, 0.0, 1.0 / ps));
                assert_eq!(m.fraction(u, 400.0), fr);
            } else {
                assert_eq!((p, fr.f, fr.df_dp), (P_CAV, 0.0, 0.0));
            }
        }
        // Continuous at the kink: both branches give (p_cav, θ = 1) there.
        let below = P_CAV * (1.0 - 1e-12);
        assert!((m.fraction(below, 300.0).f - 1.0).abs() < 1e-12);
        assert!((m.film_pressure(below).0 - m.film_pressure(P_CAV).0).abs() < 1e-12);
        // The unknown of (p, θ) maps back.
        for (p, th) in [
            (2e5, 1.0),
            (P_CAV, 1.0),
            (P_CAV, 0.4),
            (P_CAV, 0.0),
            (P_CAV, -0.5),
        ] {
            let u = m.unknown_of(p, th);
            assert_eq!(m.film_pressure(u).0, p);
            assert!((m.fraction(u, 300.0).f - th.clamp(0.0, 1.0)).abs() < 1e-15);
        }
        // Identity for the other models.
        assert_eq!(oil().film_pressure(1234.5), (1234.5, 1.0));
        assert_eq!(
            Cavitation::<f64>::film_pressure(&HalfSommerfeld, -5.0),
            (-5.0, 1.0)
        );
    }

    #[test]
    fn elrod_adams_is_exact_in_single_precision() {
        // The fraction scale (1 bar) is exact in f32, and θ at the floor is 0, not a few ulps
        // below it.
        let m = ElrodAdams::new(1.0e5_f32).unwrap();
        let fl = m.floor().unwrap();
        assert_eq!(fl, 0.0);
        let fr = m.fraction(fl, 300.0);
        assert_eq!((fr.f, fr.df_dp), (0.0, 1.0e-5));
        assert_eq!(m.fraction(0.5e5, 300.0).f, 0.5);
        let m = ElrodAdams::new(0.3e5_f32).unwrap();
        let fr = m.fraction(m.floor().unwrap(), 300.0);
        assert!(fr.f >= 0.0 && fr.f < 1e-6 && fr.df_dp > 0.0);
    }

    #[test]
    fn validation() {
        assert_eq!(
            ElrodAdams::new(0.0).unwrap_err(),
            ParamError::NonPositive("JFO cavitation pressure p_cav (Pa, absolute)")
        );
        assert_eq!(
            ElrodAdams::new(f64::NAN).unwrap_err(),
            ParamError::NonFinite("JFO cavitation pressure p_cav (Pa, absolute)")
        );
        assert!(ElrodAdams::new(-1.0e4).is_err());
        assert_eq!(ElrodAdams::new(2.0e4).unwrap(), ElrodAdams { p_cav: 2.0e4 });
        assert_eq!(
            TwoPhase::new(1e5, 293.15, 0.01, 1.5).unwrap_err(),
            ParamError::OutOfRange("Bunsen coefficient alpha_B (-)")
        );
        assert!(TwoPhase::new(-1.0, 293.15, 0.01, 0.08).is_err());
    }
}
