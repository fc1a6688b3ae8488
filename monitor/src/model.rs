//! The model-based part: the kernel's film at the measured static position, at a slow rate.
//!
//! From the static position of the journal in its bearing (the orbit mean of a block,
//! [`crate::Block::static_position`]), the speed and the oil temperature, one update solves
//! the film quasi-statically at that position (the journal at rest there: the film then
//! carries exactly the static load), so
//!
//! - the bearing load is minus the film force on the journal, N;
//! - the minimum film thickness and the friction power come from the same solve;
//! - the lumped film temperature comes from the kernel's energy balance
//!   ([`whirl_kernel::LumpedFilm`], adiabatic walls) of that solve's dissipation and flows:
//!   one fixed-point step per update (the next update solves at the temperature this one
//!   found, so a slow-rate model converges over a few updates without costing more solves);
//! - the linear stability margin comes from the film's translational stiffness `K` and
//!   damping `C` at that position (the kernel's sensitivity solve, [`Journal::coefficients_translational_in`], whose
//!   slim workspace holds 4 right-hand sides):
//!   for a rigid journal of mass `m` on this film (Lund), a whirl root `s = iω` exists at
//!   `m ω² = K_eq = (K_xx C_yy + K_yy C_xx − K_xy C_yx − K_yx C_xy)/(C_xx + C_yy)` and
//!   `ω² = ((K_xx − K_eq)(K_yy − K_eq) − K_xy K_yx)/(C_xx C_yy − C_xy C_yx)`: the whirl
//!   ratio is `ω/Ω`, the critical mass `K_eq/ω²`, and the margin `m_crit/m − 1` (stable
//!   above 0).
//!
//! # Coordinates
//!
//! The position is the journal centre relative to the bore centre in the film's frame
//! (x, y; the kernel's `e_X`, `e_Y`), m: the caller maps the probes' zero (calibrated at the
//! bore centre, e.g. from a clearance sweep at rest) and axes onto it.
//!
//! # What the caller provides / owns
//!
//! The film itself (a kernel [`Journal`] in `f32` at a reduced grid, built once from the
//! bearing's geometry and oil) is passed to each update, so the model's memory (state and
//! workspace, the sizes of the film's grid) can sit in a `static` on firmware. The 2x2
//! algebra is closed form (no linear-algebra crate: nothing larger than 2x2 is solved here).

use whirl_kernel::{
    Cavitation, FilmFlows, FilmState, Journal, Kinematics, LumpedFilm, ParamError, Pose,
    SolveError, SolveOptions, TranslationalWorkspace, Workspace,
};

/// Standard gravity, m/s²: the journal mass of a gravity-loaded bearing from its load.
pub const GRAVITY: f32 = 9.806_65;

/// Why an update failed. The model keeps its last good state; the caller keeps its last
/// good [`FilmEstimate`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum ModelError {
    /// An input is out of range (the payload names it and its unit).
    Input(ParamError),
    /// The film solve or its linearisation failed.
    Solve(SolveError),
}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        Self::Input(e)
    }
}

impl From<SolveError> for ModelError {
    fn from(e: SolveError) -> Self {
        Self::Solve(e)
    }
}

impl core::fmt::Display for ModelError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Input(e) => write!(f, "monitor model input: {e}"),
            Self::Solve(e) => write!(f, "monitor model film solve: {e}"),
        }
    }
}

impl core::error::Error for ModelError {}

/// What one update is given.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ModelInput {
    /// Static position of the journal relative to the bore centre `(x, y)`, m.
    pub position: [f32; 2],
    /// Speed, rev/min.
    pub speed_rpm: f32,
    /// Oil temperature, K: the supply temperature when the model has a thermal balance
    /// ([`FilmModel::with_thermal`]), else the film temperature itself.
    pub temperature: f32,
}

/// The linear stability of the journal on its film.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Stability {
    /// Whirl frequency of the threshold root over the running speed, dimensionless.
    pub whirl_ratio: f32,
    /// Journal mass at which this film becomes unstable at this speed, kg.
    pub critical_mass: f32,
    /// `critical_mass / mass − 1`, dimensionless: > 0 stable, < 0 unstable.
    pub margin: f32,
}

/// The model's estimates at one update.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FilmEstimate {
    /// Static load on the bearing (the force the journal puts on the film) `(x, y)`, N.
    pub load: [f32; 2],
    /// Its magnitude, N.
    pub load_magnitude: f32,
    /// Minimum film thickness, m.
    pub min_film: f32,
    /// Friction power of the film, W.
    pub power_loss: f32,
    /// Film temperature the solve ran at, K.
    pub film_temperature: f32,
    /// Film temperature of the lumped balance of this solve, K (the next update's
    /// [`FilmEstimate::film_temperature`]); without a thermal balance the input temperature.
    pub balance_temperature: f32,
    /// Translational stiffness `[[K_xx, K_xy], [K_yx, K_yy]]`, N/m.
    pub stiffness: [[f32; 2]; 2],
    /// Translational damping, N·s/m.
    pub damping: [[f32; 2]; 2],
    /// Linear stability; `None` where the film has no whirl root at this speed
    /// (stable for any mass) or the coefficients are degenerate.
    pub stability: Option<Stability>,
    /// Newton iterations of the film solve.
    pub iterations: u16,
}

/// The model's memory: the film's state and workspace (grid `NX × NY`, `f32`), the thermal
/// balance and the journal mass.
pub struct FilmModel<const NX: usize, const NY: usize> {
    state: FilmState<f32, NX, NY>,
    workspace: TranslationalWorkspace<f32, NX, NY>,
    /// The thermal balance, used while `thermal_on` (a flag, not an `Option`: the model's
    /// initial value stays all zero, so a `static` model sits in .bss).
    thermal: LumpedFilm<f32>,
    thermal_on: bool,
    mass: Option<f32>,
    film_temperature: Option<f32>,
}

impl<const NX: usize, const NY: usize> Default for FilmModel<NX, NY> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const NX: usize, const NY: usize> FilmModel<NX, NY> {
    /// An isothermal model (the input temperature is the film's), the journal mass from the
    /// load over [`GRAVITY`] (a gravity-loaded bearing). `const` and all zero: in a `static`
    /// it goes to zero-initialised memory (.bss), not into the flash image (the first solve
    /// is cold and starts from the film's own ambient pressure).
    pub const fn new() -> Self {
        Self {
            state: FilmState::new(0.0),
            workspace: Workspace::translational(),
            thermal: LumpedFilm {
                supply_temperature: 0.0,
                carry_over: 0.0,
                supply_flow: None,
                density: 0.0,
                specific_heat: 0.0,
                conductivity: 0.0,
            },
            thermal_on: false,
            mass: None,
            film_temperature: None,
        }
    }

    /// Adds the lumped thermal balance (the input temperature is then the supply's).
    pub fn with_thermal(mut self, thermal: LumpedFilm<f32>) -> Result<Self, ParamError> {
        self.set_thermal(Some(thermal))?;
        Ok(self)
    }

    /// Sets the thermal balance in place (`None`: isothermal).
    pub fn set_thermal(&mut self, thermal: Option<LumpedFilm<f32>>) -> Result<(), ParamError> {
        if let Some(t) = &thermal {
            t.validate()?;
            self.thermal = *t;
        }
        self.thermal_on = thermal.is_some();
        self.film_temperature = None;
        Ok(())
    }

    /// Sets the journal's share of the rotor mass, kg (`None`: the load over [`GRAVITY`]).
    pub fn set_mass(&mut self, mass: Option<f32>) -> Result<(), ParamError> {
        if let Some(m) = mass
            && !(m > 0.0 && m.is_finite())
        {
            return Err(ParamError::NonPositive("journal mass (kg)"));
        }
        self.mass = mass;
        Ok(())
    }

    /// Forgets the warm start and the thermal fixed point (after a fault or a restart).
    pub fn reset(&mut self) {
        self.state.reset();
        self.film_temperature = None;
    }

    /// One update: the film at `input`'s position and speed (see the module docs).
    pub fn update<C: Cavitation<f32>>(
        &mut self,
        film: &Journal<f32, C, NX, NY>,
        input: &ModelInput,
    ) -> Result<FilmEstimate, ModelError> {
        let [x, y] = input.position;
        for (v, what) in [
            (x, "static position x (m)"),
            (y, "static position y (m)"),
            (input.speed_rpm, "speed (rpm)"),
            (input.temperature, "temperature (K)"),
        ] {
            if !v.is_finite() {
                return Err(ParamError::NonFinite(what).into());
            }
        }
        if !(input.speed_rpm > 0.0) {
            return Err(ParamError::NonPositive("speed (rpm)").into());
        }
        if !(input.temperature > 0.0) {
            return Err(ParamError::NonPositive("temperature (K)").into());
        }
        let omega = input.speed_rpm * (core::f32::consts::TAU / 60.0);
        let film_temperature = if self.thermal_on {
            self.film_temperature.unwrap_or(input.temperature)
        } else {
            input.temperature
        };
        let kin = Kinematics::steady(
            Pose {
                ex: x,
                ey: y,
                gx: 0.0,
                gy: 0.0,
            },
            omega,
            film_temperature,
        );
        let opts = SolveOptions::default();
        let out = match film.solve(&mut self.state, &mut self.workspace, &kin, &opts) {
            Ok(out) => out,
            Err(e) => {
                self.state.reset();
                return Err(e.into());
            }
        };
        let balance_temperature = if self.thermal_on {
            let th = LumpedFilm {
                supply_temperature: input.temperature,
                ..self.thermal
            };
            let (t, _) = th.film_temperature(&FilmFlows::of(&out), None, None)?;
            self.film_temperature = Some(t);
            t
        } else {
            film_temperature
        };
        let c =
            film.coefficients_translational_in(&self.state, &mut self.workspace, &kin, &opts)?;
        let k = [
            [c.stiffness[0][0], c.stiffness[0][1]],
            [c.stiffness[1][0], c.stiffness[1][1]],
        ];
        let d = [
            [c.damping[0][0], c.damping[0][1]],
            [c.damping[1][0], c.damping[1][1]],
        ];
        let load = [-out.force[0], -out.force[1]];
        // (hypot: the squares of a load of 2e19 N overflowed where the load did not.)
        let load_magnitude = libm::hypotf(load[0], load[1]);
        if !(load_magnitude.is_finite() && out.power_loss.is_finite()) {
            return Err(SolveError::NonFinite.into());
        }
        let mass = self.mass.unwrap_or(load_magnitude / GRAVITY);
        Ok(FilmEstimate {
            load,
            load_magnitude,
            min_film: out.h_min,
            power_loss: out.power_loss,
            film_temperature,
            balance_temperature,
            stiffness: k,
            damping: d,
            stability: stability(&k, &d, omega, mass),
            iterations: out.info.iterations,
        })
    }
}

/// Lund's threshold of a rigid journal of `mass` (kg) on a film with stiffness `k` (N/m) and
/// damping `d` (N·s/m) at speed `omega` (rad/s): see the module docs. `None` without a whirl
/// root (ω² ≤ 0), with degenerate coefficients, or without a margin to give (a mass that
/// is not positive, or so small that the margin overflows): every figure of a `Some` is
/// finite.
pub fn stability(k: &[[f32; 2]; 2], d: &[[f32; 2]; 2], omega: f32, mass: f32) -> Option<Stability> {
    let trace = d[0][0] + d[1][1];
    let det_c = d[0][0] * d[1][1] - d[0][1] * d[1][0];
    if !(trace > 0.0 && det_c > 0.0 && omega > 0.0 && omega.is_finite()) {
        return None;
    }
    let k_eq =
        (k[0][0] * d[1][1] + k[1][1] * d[0][0] - k[0][1] * d[1][0] - k[1][0] * d[0][1]) / trace;
    let w2 = ((k[0][0] - k_eq) * (k[1][1] - k_eq) - k[0][1] * k[1][0]) / det_c;
    if !(w2 > 0.0) || !(k_eq > 0.0) {
        return None;
    }
    let critical_mass = k_eq / w2;
    let margin = if mass > 0.0 {
        critical_mass / mass - 1.0
    } else {
        f32::NAN
    };
    let s = Stability {
        whirl_ratio: libm::sqrtf(w2) / omega,
        critical_mass,
        margin,
    };
    // (A ratio or a critical mass that underflows to zero is no whirl root either.)
    let finite = s.whirl_ratio.is_finite() && s.critical_mass.is_finite() && s.margin.is_finite();
    (finite && s.whirl_ratio > 0.0 && s.critical_mass > 0.0).then_some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the critical mass the rigid journal's characteristic determinant
    /// `det(K − m ω_w² I + i ω_w C)` vanishes, real and imaginary parts alike, and the whirl
    /// ratio is ω_w/Ω: an independent check of the closed form on made-up coefficients of a
    /// cross-coupled film.
    #[test]
    fn threshold_root_is_on_the_imaginary_axis() {
        let k = [[2.0e7, 3.5e7], [-1.2e7, 1.4e7]];
        let d = [[4.0e4, 1.1e4], [0.9e4, 6.0e4]];
        let omega = 1000.0;
        let s = stability(&k, &d, omega, 1.0).unwrap();
        let (m, w) = (s.critical_mass as f64, (s.whirl_ratio * omega) as f64);
        let a = |i: usize, j: usize| k[i][j] as f64 - if i == j { m * w * w } else { 0.0 };
        let b = |i: usize, j: usize| w * d[i][j] as f64;
        // (a00 + i b00)(a11 + i b11) − (a01 + i b01)(a10 + i b10)
        let re = a(0, 0) * a(1, 1) - b(0, 0) * b(1, 1) - (a(0, 1) * a(1, 0) - b(0, 1) * b(1, 0));
        let im = a(0, 0) * b(1, 1) + b(0, 0) * a(1, 1) - (a(0, 1) * b(1, 0) + b(0, 1) * a(1, 0));
        let scale = (k[0][0] as f64).powi(2);
        assert!(
            re.abs() < 1e-5 * scale && im.abs() < 1e-5 * scale,
            "{re} {im}"
        );
        assert!((s.margin - (s.critical_mass - 1.0)).abs() < 1e-6 * s.critical_mass);
        // Symmetric stiffness with diagonal damping (no circulatory force) has no whirl root.
        let d_diag = [[4.0e4, 0.0], [0.0, 6.0e4]];
        assert!(stability(&[[2e7, 5e6], [5e6, 1e7]], &d_diag, omega, 1.0).is_none());
    }

    /// The lumped film temperature, one fixed-point step per update, converges over updates
    /// to the temperature at which the film's own dissipation balances the oil's heat (the
    /// kernel's `LumpedFilm` of a solve at that temperature gives it back within 0.05 K),
    /// and lies above the supply temperature.
    #[test]
    fn lumped_temperature_converges_over_updates() {
        use whirl_kernel::{Boundary, Edges, Fluid, Grid, Journal, PlainBore, TwoPhase, Viscosity};
        const FIXED_POINT_TOL_K: f32 = 0.05;
        let fluid = Fluid {
            density: 850.0f32,
            specific_heat: 2000.0,
            conductivity: 0.13,
            // ISO VG 32-like Vogel law: 15 mPa s near 330 K.
            viscosity: Viscosity::Vogel {
                a: 5.0e-5,
                b: 900.0,
                c: -170.0,
            },
        };
        let film = Journal::<f32, _, 24, 6>::new(
            Grid::new(0.0125, 0.0125).unwrap(),
            &PlainBore::new(40e-6).unwrap(),
            TwoPhase::new(1.0e5, 293.15, 0.01, 0.085).unwrap(),
            fluid,
            Boundary {
                ambient_pressure: 1.0e5,
                supply_pressure: 1.0e5,
                edges: Edges::Ambient,
            },
        )
        .unwrap();
        let thermal = LumpedFilm {
            supply_temperature: 313.15,
            carry_over: 0.8,
            supply_flow: None,
            density: 850.0,
            specific_heat: 2000.0,
            conductivity: 0.13,
        };
        let mut model = std::boxed::Box::new(FilmModel::<24, 6>::new());
        model.set_thermal(Some(thermal)).unwrap();
        let input = ModelInput {
            position: [8e-6, -16e-6],
            speed_rpm: 9000.0,
            temperature: 313.15,
        };
        let mut last = None;
        for _ in 0..30 {
            last = Some(model.update(&film, &input).unwrap());
        }
        let e = last.unwrap();
        eprintln!(
            "film {} K, balance {} K, load {:?} N",
            e.film_temperature, e.balance_temperature, e.load
        );
        assert!(e.film_temperature > 313.15 + 1.0, "{e:?}");
        assert!(
            (e.balance_temperature - e.film_temperature).abs() < FIXED_POINT_TOL_K,
            "{} vs {}",
            e.balance_temperature,
            e.film_temperature
        );
    }
}
