//! Floating-ring bearings (physics notes §3): a ring between the journal and the housing with
//! two films coupled through channels in the ring wall, and the ring as a body of its own.
//!
//! # Model
//!
//! - **Inner film** (journal-ring): the case's journal film (multilobe bore, channel-mouth
//!   grooves, journal tilt), bore speed = ring speed.
//! - **Outer film** (ring-housing): a parallel squeeze-film land (the ring does not tilt) with
//!   a circumferential supply groove at mid-width held at the supply pressure, journal
//!   speed = ring speed (zero for a semi-floating ring: squeeze only).
//! - **Channels**: Hagen-Poiseuille holes from the outer groove into the inner film
//!   ([`whirl_kernel::Channel`]), solved inside the inner film's Newton system. The outer
//!   groove is held at the supply pressure, so the oil balance of the bearing is
//!   `outer groove supply + Σ channels = side flow of both films (+ storage)`, exact to the
//!   solver tolerance.
//! - **Ring body**: `m_r a_r = −F_inner(on journal) + F_outer + m_r g + F_contact`; a
//!   full-floating ring spins with `J_r ω̇_r = T_inner(on ring) + T_outer(on ring)`.
//! - **Contact** ([`Contact`]): a smooth penalty where a film's minimum thickness falls below
//!   an onset film, on the journal in each film (ring on housing; journal on ring).
//!
//! # Frames and the full-floating approximation
//!
//! Both films are solved in the housing frame. For a full-floating ring the bore features
//! of the inner film (grooves, channel mouths) turn with the ring; the film is solved with
//! them at their housing-frame positions (steady in the ring's features, the usual
//! approximation for plain-bore full-floating rings, whose torques and forces are dominated
//! by the smooth lands).

mod config;

pub use config::{ChannelConfig, ContactConfig, RingConfig, RingKind};

use crate::SimError;
use crate::bearing::{BearingCase, FilmSpec};
use crate::runup::{FilmBearing, FilmLoad, FilmMotion, Linearise, build_film};
use serde::Serialize;

/// The contact law of [`ContactConfig`], on the "journal" body of one film (the ring in the
/// outer film, the shaft in the inner film).
#[derive(Clone, Copy, Debug)]
pub struct Contact {
    /// Film thickness at the onset of contact, m.
    pub onset_film: f64,
    /// Penalty stiffness, N/m^1.5.
    pub stiffness: f64,
    /// Hunt-Crossley damping, s/m.
    pub damping: f64,
}

/// Contact force on the journal and its Jacobians.
#[derive(Clone, Copy, Debug, Default)]
pub struct ContactLoad {
    /// Force on the journal (F_X, F_Y), N (pushes it back towards the bore centre).
    pub force: [f64; 2],
    /// −∂F/∂e, N/m.
    pub stiffness: [[f64; 2]; 2],
    /// −∂F/∂ė, N·s/m.
    pub damping: [[f64; 2]; 2],
}

impl From<&ContactConfig> for Contact {
    fn from(c: &ContactConfig) -> Self {
        Self {
            onset_film: c.onset_film,
            stiffness: c.stiffness,
            damping: c.damping,
        }
    }
}

impl Contact {
    /// Contact at journal position `e` and velocity `v` (m, m/s) relative to the bore, for
    /// a film of minimum thickness `h_min` (m). The interference is `δ = onset − h_min`; the
    /// force acts along the line of centres `ê = e/|e|` (for a plain bore `∂h_min/∂e = −ê`
    /// exactly; for lobed bores it is the direction of closest approach to first order).
    pub fn load(&self, e: [f64; 2], v: [f64; 2], h_min: f64) -> ContactLoad {
        let d = self.onset_film - h_min;
        let r = (e[0] * e[0] + e[1] * e[1]).sqrt();
        if d <= 0.0 || r == 0.0 {
            return ContactLoad::default();
        }
        let n = [e[0] / r, e[1] / r];
        let ddot = v[0] * n[0] + v[1] * n[1];
        let k = self.stiffness;
        let a = self.damping;
        let elastic = k * d.powf(1.5);
        let factor = (1.0 + a * ddot).max(0.0);
        let f = elastic * factor;
        // dF/dδ (radial), and the tangential rotation of the direction (F/r).
        let df_dd = 1.5 * k * d.sqrt() * factor;
        let mut stiffness = [[0.0; 2]; 2];
        let mut damping = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                let nn = n[i] * n[j];
                let tt = if i == j { 1.0 } else { 0.0 } - nn;
                stiffness[i][j] = df_dd * nn + f / r * tt;
                if factor > 0.0 {
                    damping[i][j] = elastic * a * nn;
                }
            }
        }
        ContactLoad {
            force: [-f * n[0], -f * n[1]],
            stiffness,
            damping,
        }
    }
}

/// The two films and the ring of one floating-ring bearing, built from a case.
pub struct FloatingRing {
    /// Inner film (journal in the ring).
    pub inner: Box<dyn FilmBearing>,
    /// Outer film (ring in the housing).
    pub outer: Box<dyn FilmBearing>,
    /// Semi- or full-floating.
    pub kind: RingKind,
    /// Ring mass, kg.
    pub mass: f64,
    /// Ring polar inertia, kg·m² (0 if not given).
    pub polar_inertia: f64,
    /// Contact law (both films).
    pub contact: Contact,
    /// Smallest inner clearance, m.
    pub inner_clearance: f64,
    /// Outer clearance, m.
    pub outer_clearance: f64,
    /// Number of channels.
    pub channels: usize,
    /// Lumped energy balance of both films (None: isothermal at the fluid temperature).
    pub thermal: Option<Thermal>,
}

/// The lumped film energy balance of a ring's films.
#[derive(Clone, Copy, Debug)]
pub struct Thermal {
    /// Kernel model.
    pub model: whirl_kernel::LumpedFilm<f64>,
    /// Oil supply temperature, K.
    pub supply_temperature: f64,
    /// Oil density, kg/m³.
    pub density: f64,
    /// Specific heat, J/(kg·K).
    pub specific_heat: f64,
}

/// Fixed-point iterations of the lumped film temperatures.
const THERMAL_ITERATIONS: usize = 200;
/// Converged when no film temperature moves by more than this, K.
const THERMAL_TOL: f64 = 1e-4;
/// Under-relaxation of the temperature update (the balance's slope is negative: hotter oil
/// dissipates less and flows more; plain substitution can oscillate).
const THERMAL_RELAXATION: f64 = 0.5;

/// The films of a floating ring from the inner film's spec and the ring's table, at the
/// inner grid and the ring's outer grid (default: the inner one). `prefix` is the key path
/// of the inner film's tables (`""` or `"film[0]."`).
pub fn build_ring(
    inner: &FilmSpec<'_>,
    ring: &RingConfig,
    grid: (usize, usize),
    name: &str,
    prefix: &str,
) -> Result<FloatingRing, SimError> {
    let channels = ring.kernel_channels(inner.geometry);
    let inner_spec = FilmSpec {
        channels: &channels,
        ..*inner
    };
    let inner_film = build_film(&inner_spec, grid, &format!("{name}.inner"), prefix)?;
    let outer_spec = FilmSpec {
        geometry: &ring.outer,
        channels: &[],
        ..*inner
    };
    let og = ring.outer_grid.as_ref().map_or(grid, |g| (g.nx, g.ny));
    let outer_film = build_film(
        &outer_spec,
        og,
        &format!("{name}.outer"),
        &format!("{prefix}ring.outer."),
    )?;
    Ok(FloatingRing {
        inner: inner_film,
        outer: outer_film,
        kind: ring.kind,
        mass: ring.mass,
        polar_inertia: ring.polar_inertia.unwrap_or(0.0),
        contact: Contact::from(&ring.contact),
        inner_clearance: inner.geometry.min_clearance(),
        outer_clearance: ring.outer.clearance,
        channels: channels.len(),
        thermal: None,
    })
}

/// One film at static equilibrium (with its contact).
#[derive(Clone, Copy, Debug, Default)]
pub struct FilmEquilibrium {
    /// Journal position relative to the bore, m.
    pub position: [f64; 2],
    /// Film solution there.
    pub load: FilmLoad,
    /// Contact force on the journal, N.
    pub contact: [f64; 2],
}

/// Newton iterations of one film equilibrium.
const EQUILIBRIUM_ITERATIONS: usize = 80;
/// Converged when the Newton step is below this fraction of the clearance.
const EQUILIBRIUM_STEP_TOL: f64 = 1e-10;
/// Largest Newton step, fraction of the clearance.
const EQUILIBRIUM_MAX_STEP: f64 = 0.2;

/// A start for [`film_equilibrium`]: 0.3 of the clearance `c` (m) along the force `f`.
fn start_along(c: f64, f: [f64; 2]) -> [f64; 2] {
    let fr = (f[0] * f[0] + f[1] * f[1]).sqrt().max(1e-300);
    [0.3 * c * f[0] / fr, 0.3 * c * f[1] / fr]
}

/// The ring in equilibrium on its outer film (and contact, `clearance` m) under the push of
/// the inner film: `inner_force` and `inner_contact` are the inner film's and its contact's
/// forces on the shaft journal (N; the ring feels their opposite), `weight` the ring's
/// weight (N); the ring spins at `ring_speed` (rad/s) in the fixed housing. Shared by
/// `whirl bearing` and the run-up's static start.
pub(crate) fn ring_on_outer_film(
    outer: &mut dyn FilmBearing,
    contact: &Contact,
    clearance: f64,
    inner_force: [f64; 2],
    inner_contact: [f64; 2],
    weight: [f64; 2],
    ring_speed: f64,
) -> Result<FilmEquilibrium, SimError> {
    let push = [
        -inner_force[0] - inner_contact[0] + weight[0],
        -inner_force[1] - inner_contact[1] + weight[1],
    ];
    film_equilibrium(
        outer,
        contact,
        clearance,
        push,
        ring_speed,
        0.0,
        [0.0; 2],
        start_along(clearance, push),
    )
}

/// Static equilibrium of the journal of `film` (with the contact law) under the external
/// force `external` (N, on the journal) at spins `omega`, `omega_bushing` (rad/s): Newton on
/// the position with the film's and the contact's stiffness, steps limited to a fifth of the
/// clearance and halved while a trial position closes the film. `tilt` is the journal's
/// (fixed) slope (g_X, g_Y).
#[allow(clippy::too_many_arguments)]
pub fn film_equilibrium(
    film: &mut dyn FilmBearing,
    contact: &Contact,
    clearance: f64,
    external: [f64; 2],
    omega: f64,
    omega_bushing: f64,
    tilt: [f64; 2],
    start: [f64; 2],
) -> Result<FilmEquilibrium, SimError> {
    let motion = |e: [f64; 2]| FilmMotion {
        pose: [e[0], e[1], tilt[0], tilt[1]],
        rate: [0.0; 4],
        omega,
        omega_bushing,
    };
    let mut e = start;
    let mut load = film.evaluate(&motion(e), None, Linearise::Translation)?;
    for _ in 0..EQUILIBRIUM_ITERATIONS {
        let c = contact.load(e, [0.0; 2], load.h_min);
        let r = [
            load.force[0] + c.force[0] + external[0],
            load.force[1] + c.force[1] + external[1],
        ];
        // K de = r with K = K_film + K_contact (K = −∂F/∂e).
        let k = [
            [
                load.stiffness[0][0] + c.stiffness[0][0],
                load.stiffness[0][1] + c.stiffness[0][1],
            ],
            [
                load.stiffness[1][0] + c.stiffness[1][0],
                load.stiffness[1][1] + c.stiffness[1][1],
            ],
        ];
        let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
        let mut de = if det.abs() > 0.0 && det.is_finite() {
            [
                (k[1][1] * r[0] - k[0][1] * r[1]) / det,
                (k[0][0] * r[1] - k[1][0] * r[0]) / det,
            ]
        } else {
            // No stiffness (a squeeze film at rest, out of contact): go to where the contact
            // alone carries the net force, `k δ^{3/2} = |r|` along r.
            let fr = (r[0] * r[0] + r[1] * r[1]).sqrt();
            if fr == 0.0 {
                film.accept();
                return Ok(FilmEquilibrium {
                    position: e,
                    load,
                    contact: [0.0; 2],
                });
            }
            let target = clearance - contact.onset_film + (fr / contact.stiffness).powf(2.0 / 3.0);
            let dir = [r[0] / fr, r[1] / fr];
            [target * dir[0] - e[0], target * dir[1] - e[1]]
        };
        let step = (de[0] * de[0] + de[1] * de[1]).sqrt() / clearance;
        if step > EQUILIBRIUM_MAX_STEP {
            let s = EQUILIBRIUM_MAX_STEP / step;
            de = [de[0] * s, de[1] * s];
        }
        let mut trial_ok = None;
        for _ in 0..30 {
            let t = [e[0] + de[0], e[1] + de[1]];
            match film.evaluate(&motion(t), None, Linearise::Translation) {
                Ok(l) => {
                    trial_ok = Some((t, l));
                    break;
                }
                Err(SimError::Film { .. }) => {
                    film.reject();
                    de = [de[0] * 0.5, de[1] * 0.5];
                }
                Err(other) => return Err(other),
            }
        }
        let Some((t, l)) = trial_ok else {
            return Err(SimError::Numerics(
                "film equilibrium: no admissible Newton step (film closes)".into(),
            ));
        };
        e = t;
        load = l;
        if step < EQUILIBRIUM_STEP_TOL {
            let c = contact.load(e, [0.0; 2], load.h_min);
            film.accept();
            return Ok(FilmEquilibrium {
                position: e,
                load,
                contact: c.force,
            });
        }
    }
    Err(SimError::Numerics(format!(
        "film equilibrium under {external:?} N did not converge in {EQUILIBRIUM_ITERATIONS} Newton steps"
    )))
}

/// Static equilibrium of shaft and ring.
#[derive(Clone, Copy, Debug)]
pub struct RingState {
    /// Ring speed, rad/s.
    pub ring_speed: f64,
    /// Inner film (journal relative to ring).
    pub inner: FilmEquilibrium,
    /// Outer film (ring relative to housing).
    pub outer: FilmEquilibrium,
    /// Film temperatures (inner, outer) the films were solved at, K.
    pub temperatures: [f64; 2],
}

/// Bisection steps (Illinois) of the full-floating ring's speed ratio.
const SPEED_RATIO_ITERATIONS: usize = 60;
/// Converged when the torque imbalance is below this fraction of the inner film's torque.
const TORQUE_TOL: f64 = 1e-8;

/// Root of the net torque on a ring `torque(ratio)` (N·m) for a ring speed ratio in (0, 1) by
/// the Illinois method: positive at rest (the inner film drags the ring), negative at the
/// shaft speed. The last evaluation is at the returned root. `what` names the ring in errors.
pub(crate) fn illinois(
    mut torque: impl FnMut(f64) -> Result<f64, SimError>,
    what: &str,
) -> Result<f64, SimError> {
    let (mut a, mut b) = (0.0, 1.0);
    let mut fa = torque(a)?;
    let mut fb = torque(b)?;
    if !(fa > 0.0 && fb < 0.0) {
        return Err(SimError::Numerics(format!(
            "{what}: no torque balance between ring speed 0 and the shaft speed (torques {fa:e}, {fb:e} N m)"
        )));
    }
    let scale = fa.abs();
    let mut side = 0;
    for _ in 0..SPEED_RATIO_ITERATIONS {
        let m = (a * fb - b * fa) / (fb - fa);
        let fm = torque(m)?;
        if fm.abs() < TORQUE_TOL * scale || (b - a) < 1e-12 {
            return Ok(m);
        }
        if (fm > 0.0) == (fa > 0.0) {
            a = m;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = m;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Err(SimError::Numerics(format!(
        "{what}: the torque balance did not converge"
    )))
}

impl FloatingRing {
    /// Equilibrium of shaft and ring under `load` on the journal (N) and gravity `g` (m/s²,
    /// vector) on the ring, at shaft speed `omega` (rad/s); the ring's speed from the torque
    /// balance for a full-floating ring, zero for a semi-floating one.
    pub fn equilibrium(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
    ) -> Result<RingState, SimError> {
        match self.kind {
            RingKind::SemiFloating => self.at_ring_speed(load, g, omega, 0.0),
            RingKind::FullFloating => {
                let torque = |s: &mut Self, ratio: f64| -> Result<(f64, RingState), SimError> {
                    let st = s.at_ring_speed(load, g, omega, ratio * omega)?;
                    Ok((
                        st.inner.load.torque_bushing + st.outer.load.torque_journal,
                        st,
                    ))
                };
                let mut last = None;
                illinois(
                    |ratio| {
                        let (t, st) = torque(self, ratio)?;
                        last = Some(st);
                        Ok(t)
                    },
                    "full-floating ring",
                )?;
                last.ok_or_else(|| SimError::Numerics("full-floating ring: no solve".into()))
            }
        }
    }

    /// Equilibrium of both films at a given ring speed (rad/s); with a [`Thermal`] model the
    /// films' temperatures are iterated to their energy balances.
    fn at_ring_speed(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
        ring_speed: f64,
    ) -> Result<RingState, SimError> {
        let Some(th) = self.thermal else {
            return self.isothermal(load, g, omega, ring_speed);
        };
        for _ in 0..THERMAL_ITERATIONS {
            let st = self.isothermal(load, g, omega, ring_speed)?;
            let mut moved: f64 = 0.0;
            for (film, eq) in [
                (self.inner.as_mut(), &st.inner),
                (self.outer.as_mut(), &st.outer),
            ] {
                let l = &eq.load;
                let target = th
                    .model
                    .effective_temperature(
                        th.supply_temperature,
                        l.power_loss,
                        l.side_flow.max(1e-12),
                        th.density,
                        th.specific_heat,
                    )
                    .map_err(|e| SimError::Numerics(format!("lumped film temperature: {e}")))?;
                let t = film.temperature();
                let next = t + THERMAL_RELAXATION * (target - t);
                moved = moved.max((target - t).abs());
                film.set_temperature(next);
            }
            if moved < THERMAL_TOL {
                return Ok(st);
            }
        }
        Err(SimError::Numerics(
            "floating ring: the lumped film temperatures did not converge".into(),
        ))
    }

    fn isothermal(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
        ring_speed: f64,
    ) -> Result<RingState, SimError> {
        let inner = film_equilibrium(
            self.inner.as_mut(),
            &self.contact,
            self.inner_clearance,
            load,
            omega,
            ring_speed,
            [0.0; 2],
            start_along(self.inner_clearance, load),
        )?;
        // The inner film pushes the ring with −(film force on the journal) = the journal's
        // load; gravity adds the ring's weight.
        let outer = ring_on_outer_film(
            self.outer.as_mut(),
            &self.contact,
            self.outer_clearance,
            [inner.load.force[0], inner.load.force[1]],
            inner.contact,
            [self.mass * g[0], self.mass * g[1]],
            ring_speed,
        )?;
        Ok(RingState {
            ring_speed,
            inner,
            outer,
            temperatures: [self.inner.temperature(), self.outer.temperature()],
        })
    }
}

/// One film of a floating-ring result, SI.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct FilmReport {
    /// |e|/c (S 33): journal relative to ring (inner) or ring relative to housing (outer).
    pub eccentricity_ratio: f64,
    /// Journal position relative to its bore, m.
    pub position_m: [f64; 2],
    /// Film force on the journal (shaft for the inner film, ring for the outer), N.
    pub force_N: [f64; 2],
    /// Contact force on the journal, N.
    pub contact_force_N: [f64; 2],
    /// Minimum film thickness, m.
    pub min_film_m: f64,
    /// Maximum absolute pressure, Pa.
    pub max_pressure_Pa: f64,
    /// Minimum lubricant fraction, dimensionless.
    pub min_fraction: f64,
    /// Film torque on the journal about +Z, N·m.
    pub torque_journal_Nm: f64,
    /// Film torque on the bore about +Z, N·m.
    pub torque_bore_Nm: f64,
    /// Power dissipated, W.
    pub power_loss_W: f64,
    /// Side leakage over both edges, m³/s.
    pub side_flow_m3_s: f64,
    /// Flow from grooves held at supply pressure, m³/s.
    pub supply_flow_m3_s: f64,
    /// Flow in through the channels, m³/s.
    pub channel_flow_m3_s: f64,
    /// Linearised stiffness [[kxx, kxy], [kyx, kyy]] of the film, N/m.
    pub stiffness_N_per_m: [[f64; 2]; 2],
    /// Linearised damping of the film, N·s/m.
    pub damping_N_s_per_m: [[f64; 2]; 2],
    /// Oil-balance closure of the film solve, dimensionless.
    pub mass_balance_rel_error: f64,
}

impl FilmReport {
    fn new(e: &FilmEquilibrium, clearance: f64) -> Self {
        let l = &e.load;
        let k2 = |m: [[f64; 4]; 4]| [[m[0][0], m[0][1]], [m[1][0], m[1][1]]];
        Self {
            eccentricity_ratio: (e.position[0].powi(2) + e.position[1].powi(2)).sqrt() / clearance,
            position_m: e.position,
            force_N: [l.force[0], l.force[1]],
            contact_force_N: e.contact,
            min_film_m: l.h_min,
            max_pressure_Pa: l.p_max,
            min_fraction: l.fraction_min,
            torque_journal_Nm: l.torque_journal,
            torque_bore_Nm: l.torque_bushing,
            power_loss_W: l.power_loss,
            side_flow_m3_s: l.side_flow,
            supply_flow_m3_s: l.supply_flow,
            channel_flow_m3_s: l.channel_flow,
            stiffness_N_per_m: k2(l.stiffness),
            damping_N_s_per_m: k2(l.damping),
            mass_balance_rel_error: l.mass_balance_error,
        }
    }
}

/// Result of `whirl bearing` for a floating-ring case, SI; speeds in rev/min.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct RingResult {
    /// `"semi-floating"` or `"full-floating"`.
    pub kind: String,
    /// Cavitation model of both films.
    pub model: String,
    /// Shaft speed, rev/min.
    pub speed_rpm: f64,
    /// Ring speed, rev/min.
    pub ring_speed_rpm: f64,
    /// Ring speed / shaft speed, dimensionless.
    pub ring_speed_ratio: f64,
    /// Load on the journal, N.
    pub load_N: [f64; 2],
    /// Journal position relative to the housing (inner + outer), m.
    pub shaft_position_m: [f64; 2],
    /// Inner film (journal in the ring).
    pub inner: FilmReport,
    /// Outer film (ring in the housing).
    pub outer: FilmReport,
    /// Oil supplied to the bearing: the outer groove's flow into the outer film plus the
    /// channels' flow into the inner film, m³/s.
    pub supply_flow_m3_s: f64,
    /// Flow of each channel from the outer groove into the inner film, m³/s (negative: oil
    /// returning to the groove), in the order of `[[ring.channel]]`.
    pub channel_flows_m3_s: Vec<f64>,
    /// Side leakage of both films, m³/s.
    pub side_flow_m3_s: f64,
    /// |supply − side| / supply of the whole bearing, dimensionless.
    pub oil_balance_rel_error: f64,
    /// Total power loss, W.
    pub power_loss_W: f64,
    /// Film temperatures (inner, outer), K: the fluid temperature, or the lumped energy
    /// balance's with `[thermal]`.
    pub film_temperatures_K: [f64; 2],
}

/// Solves a `whirl bearing` case with a `[ring]` table: equilibrium of shaft and ring under
/// `operating.load` (gravity on the ring along −Y).
pub fn run(case: &BearingCase) -> Result<RingResult, SimError> {
    let ring = case
        .ring
        .as_ref()
        .ok_or_else(|| SimError::config("ring", "missing"))?;
    let op = &case.operating;
    let load = op.load.ok_or_else(|| {
        SimError::config(
            "operating.load",
            "a floating-ring case needs load = [Fx, Fy] (N): shaft and ring positions follow from it",
        )
    })?;
    let spec = FilmSpec {
        geometry: &case.geometry,
        fluid: &case.fluid,
        cavitation: &case.cavitation,
        ambient_pressure: op.ambient_pressure,
        supply_pressure: op.supply_pressure(),
        channels: &[],
    };
    case.validate()?;
    let mut fr = build_ring(&spec, ring, (case.grid.nx, case.grid.ny), "bearing", "")?;
    fr.thermal = case.thermal.map(|t| Thermal {
        model: whirl_kernel::LumpedFilm {
            heat_fraction: t.heat_fraction,
        },
        supply_temperature: case.fluid.temperature,
        density: case.fluid.density,
        specific_heat: case.fluid.specific_heat,
    });
    let omega = op.speed_rpm * std::f64::consts::TAU / 60.0;
    let g = [0.0, -crate::rotor::STANDARD_GRAVITY];
    let st = fr.equilibrium(load, g, omega)?;
    let inner = FilmReport::new(&st.inner, fr.inner_clearance);
    let outer = FilmReport::new(&st.outer, fr.outer_clearance);
    let supply = st.outer.load.supply_flow + st.inner.load.channel_flow;
    let side = st.outer.load.side_flow + st.inner.load.side_flow;
    let rpm = 60.0 / std::f64::consts::TAU;
    Ok(RingResult {
        kind: match ring.kind {
            RingKind::SemiFloating => "semi-floating",
            RingKind::FullFloating => "full-floating",
        }
        .into(),
        model: match case.cavitation.model {
            crate::bearing::CavitationModel::TwoPhase => "two-phase",
            crate::bearing::CavitationModel::HalfSommerfeld => "half-sommerfeld",
            crate::bearing::CavitationModel::SwiftStieber => "swift-stieber",
        }
        .into(),
        speed_rpm: op.speed_rpm,
        ring_speed_rpm: st.ring_speed * rpm,
        ring_speed_ratio: if omega != 0.0 {
            st.ring_speed / omega
        } else {
            0.0
        },
        load_N: load,
        shaft_position_m: [
            st.inner.position[0] + st.outer.position[0],
            st.inner.position[1] + st.outer.position[1],
        ],
        oil_balance_rel_error: (supply - side).abs() / supply.abs().max(side.abs()),
        supply_flow_m3_s: supply,
        channel_flows_m3_s: st.inner.load.channel_flows[..fr.channels].to_vec(),
        side_flow_m3_s: side,
        power_loss_W: st.inner.load.power_loss + st.outer.load.power_loss,
        film_temperatures_K: st.temperatures,
        inner,
        outer,
    })
}
