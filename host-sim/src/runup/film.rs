//! Nonlinear journal films of a run-up: the kernel film between a rotor node and the fixed
//! housing, with its state and workspace, behind one object-safe trait so the model and grid
//! are chosen once when the case is built.

use crate::SimError;
use crate::bearing::{CavitationModel, FilmSpec, build_journal};
use whirl_kernel::{
    Cavitation, FilmState, HalfSommerfeld, Journal, Kinematics, Pose, PoseRate, SolveOptions,
    SwiftStieber, Transient, TwoPhase, Workspace,
};

/// Journal kinematics in the film's frame (physics notes §1).
#[derive(Clone, Copy, Debug, Default)]
pub struct FilmMotion {
    /// Journal pose relative to the bore: (e_X, e_Y, g_X, g_Y), m and m/m.
    pub pose: [f64; 4],
    /// Its time derivative, m/s and 1/s.
    pub rate: [f64; 4],
    /// Journal spin, rad/s.
    pub omega: f64,
    /// Bore (bushing) spin, rad/s: a full-floating ring's speed in its outer film's bore
    /// and in the inner film, 0 for a fixed bore.
    pub omega_bushing: f64,
}

/// Film forces and their linearisation at one state.
#[derive(Clone, Copy, Debug, Default)]
pub struct FilmLoad {
    /// Generalised forces on the journal conjugate to the pose: (F_X, F_Y, ∬y dF_X, ∬y dF_Y),
    /// N and N·m.
    pub force: [f64; 4],
    /// Stiffness −∂Q/∂q in the same generalised coordinates (only when requested).
    pub stiffness: [[f64; 4]; 4],
    /// Damping −∂Q/∂q̇.
    pub damping: [[f64; 4]; 4],
    /// Minimum lubricant fraction.
    pub fraction_min: f64,
    /// Minimum film thickness, m.
    pub h_min: f64,
    /// Maximum absolute pressure, Pa.
    pub p_max: f64,
    /// Torque of the film on the journal about +Z, N·m.
    pub torque_journal: f64,
    /// Torque of the film on the bore about +Z, N·m.
    pub torque_bushing: f64,
    /// Power dissipated in the film, W.
    pub power_loss: f64,
    /// Net volume flow out over both edges, m³/s.
    pub side_flow: f64,
    /// Volume flow from the grooves held at supply pressure, m³/s.
    pub supply_flow: f64,
    /// Volume flow in through the connecting channels, m³/s.
    pub channel_flow: f64,
    /// Flow of each channel into the film, m³/s (unused entries zero).
    pub channel_flows: [f64; whirl_kernel::MAX_CHANNELS],
    /// Rate of change of the film's lubricant volume, m³/s.
    pub storage_flow: f64,
    /// Relative closure error of the film's oil balance.
    pub mass_balance_error: f64,
    /// Kernel Newton iterations of this solve.
    pub iterations: u16,
}

/// Stiffness and damping in the film's generalised coordinates (as [`FilmLoad`]).
pub type Matrices4 = ([[f64; 4]; 4], [[f64; 4]; 4]);

/// Which linearised coefficients a film solve fills in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Linearise {
    /// None: forces and film figures only.
    No,
    /// The displacement and velocity columns (e_X, e_Y, v_X, v_Y) of all four rows: for a
    /// journal without tilt coordinates (a ring's outer film, `tilt = false`). The tilt
    /// columns are left zero; half the kernel's sensitivity work.
    Translation,
    /// All eight columns.
    Full,
}

/// A film bearing of the run-up.
pub trait FilmBearing: Send {
    /// Solves the film at `motion`. `dt` is the time since the last accepted step (history
    /// transient) or `None` (quasi-static). `linearise` says which coefficients are filled in.
    fn evaluate(
        &mut self,
        motion: &FilmMotion,
        dt: Option<f64>,
        linearise: Linearise,
    ) -> Result<FilmLoad, SimError>;
    /// Makes the last solution the accepted time step (lubricant history).
    fn accept(&mut self);
    /// Keeps the accepted history but restores the accepted pressure field as warm start.
    fn reject(&mut self);
    /// Frequency-dependent stiffness and damping at whirl frequency `whirl` (rad/s) about the
    /// film's current (converged, quasi-static) solution at `motion`, with the lubricant
    /// storage of the mass-conserving film ([`whirl_kernel::Journal::dynamic_coefficients`]).
    fn dynamic_coefficients(
        &mut self,
        motion: &FilmMotion,
        whirl: f64,
    ) -> Result<Matrices4, SimError>;
    /// Film temperature used by the next solves, K.
    fn temperature(&self) -> f64;
    /// Sets the film temperature (viscosity, gas solubility) of the next solves, K.
    fn set_temperature(&mut self, kelvin: f64);
}

struct KernelFilm<C: Cavitation<f64>, const NX: usize, const NY: usize> {
    journal: Journal<f64, C, NX, NY>,
    state: Box<FilmState<f64, NX, NY>>,
    accepted: Box<FilmState<f64, NX, NY>>,
    ws: Box<Workspace<f64, NX, NY>>,
    temperature: f64,
    name: String,
}

impl<C: Cavitation<f64>, const NX: usize, const NY: usize> KernelFilm<C, NX, NY> {
    fn kinematics(&self, m: &FilmMotion) -> Kinematics<f64> {
        Kinematics {
            pose: Pose {
                ex: m.pose[0],
                ey: m.pose[1],
                gx: m.pose[2],
                gy: m.pose[3],
            },
            rate: PoseRate {
                vx: m.rate[0],
                vy: m.rate[1],
                wx: m.rate[2],
                wy: m.rate[3],
            },
            omega_journal: m.omega,
            omega_bushing: m.omega_bushing,
            temperature: self.temperature,
        }
    }
}

impl<C: Cavitation<f64> + Send, const NX: usize, const NY: usize> FilmBearing
    for KernelFilm<C, NX, NY>
{
    fn dynamic_coefficients(&mut self, m: &FilmMotion, whirl: f64) -> Result<Matrices4, SimError> {
        let kin = self.kinematics(m);
        let c = self
            .journal
            .dynamic_coefficients(
                &self.state,
                &mut self.ws,
                &kin,
                &SolveOptions::default(),
                whirl,
            )
            .map_err(|e| SimError::Film {
                context: format!(
                    "film {}: dynamic coefficients at {whirl:.1} rad/s",
                    self.name
                ),
                source: e,
            })?;
        Ok((c.stiffness, c.damping))
    }

    fn evaluate(
        &mut self,
        m: &FilmMotion,
        dt: Option<f64>,
        linearise: Linearise,
    ) -> Result<FilmLoad, SimError> {
        let kin = self.kinematics(m);
        let opts = SolveOptions {
            transient: match dt {
                Some(dt) => Transient::History { dt },
                None => Transient::QuasiStatic,
            },
            ..SolveOptions::default()
        };
        let context = || format!("film {} at pose {:?} m", self.name, m.pose);
        let out = match self
            .journal
            .solve(&mut self.state, &mut self.ws, &kin, &opts)
        {
            Ok(o) => o,
            Err(_) => {
                // Retry once from a cold start (a large step can leave the warm start poor).
                self.state.reset();
                self.journal
                    .solve(&mut self.state, &mut self.ws, &kin, &opts)
                    .map_err(|e| SimError::Film {
                        context: context(),
                        source: e,
                    })?
            }
        };
        let q = [out.force[0], out.force[1], out.moment[1], -out.moment[0]];
        let mut load = FilmLoad {
            force: q,
            fraction_min: out.fraction_min,
            h_min: out.h_min,
            p_max: out.p_max,
            torque_journal: out.torque_journal,
            torque_bushing: out.torque_bushing,
            power_loss: out.power_loss,
            side_flow: out.side_flow,
            supply_flow: out.supply_flow,
            channel_flow: out.channel_flow,
            channel_flows: out.channel_flows,
            storage_flow: out.storage_flow,
            mass_balance_error: out.mass_balance_error,
            iterations: out.info.iterations,
            ..FilmLoad::default()
        };
        if linearise != Linearise::No {
            let (j, st, ws) = (&self.journal, &self.state, &mut self.ws);
            let c = if linearise == Linearise::Full {
                j.coefficients(st, ws, &kin, &opts)
            } else {
                j.coefficients_translational(st, ws, &kin, &opts)
            };
            let c = c.map_err(|e| SimError::Film {
                context: context(),
                source: e,
            })?;
            load.stiffness = c.stiffness;
            load.damping = c.damping;
        }
        Ok(load)
    }

    fn accept(&mut self) {
        self.journal.accept(&mut self.state, self.temperature);
        *self.accepted = *self.state;
    }

    fn reject(&mut self) {
        *self.state = *self.accepted;
    }

    fn temperature(&self) -> f64 {
        self.temperature
    }

    fn set_temperature(&mut self, kelvin: f64) {
        self.temperature = kelvin;
    }
}

/// Builds the film of `spec` at the grid `(nx, ny)` with the configured model.
pub fn build_film(
    spec: &FilmSpec<'_>,
    grid: (usize, usize),
    name: &str,
    prefix: &str,
) -> Result<Box<dyn FilmBearing>, SimError> {
    fn make<C: Cavitation<f64> + Send + 'static, const NX: usize, const NY: usize>(
        spec: &FilmSpec<'_>,
        cav: C,
        name: &str,
        prefix: &str,
    ) -> Result<Box<dyn FilmBearing>, SimError> {
        let journal = build_journal::<C, NX, NY>(spec, cav, prefix)?;
        let state = Box::new(FilmState::new(spec.ambient_pressure));
        Ok(Box::new(KernelFilm {
            journal,
            accepted: state.clone(),
            state,
            ws: Box::new(Workspace::new()),
            temperature: spec.fluid.temperature,
            name: name.to_string(),
        }))
    }
    fn with_grid<const NX: usize, const NY: usize>(
        spec: &FilmSpec<'_>,
        name: &str,
        prefix: &str,
    ) -> Result<Box<dyn FilmBearing>, SimError> {
        let c = spec.cavitation;
        match c.model {
            CavitationModel::TwoPhase => {
                let m = TwoPhase::new(
                    c.reference_pressure,
                    c.reference_temperature,
                    c.bubble_content,
                    c.bunsen,
                )
                .map_err(|e| SimError::config(format!("{prefix}cavitation"), e.to_string()))?;
                make::<_, NX, NY>(spec, m, name, prefix)
            }
            CavitationModel::HalfSommerfeld => {
                make::<_, NX, NY>(spec, HalfSommerfeld, name, prefix)
            }
            CavitationModel::SwiftStieber => {
                let p_cav = c.cavitation_pressure.unwrap_or(spec.ambient_pressure);
                make::<_, NX, NY>(spec, SwiftStieber { p_cav }, name, prefix)
            }
        }
    }
    match grid {
        (32, 8) => with_grid::<32, 8>(spec, name, prefix),
        (48, 10) => with_grid::<48, 10>(spec, name, prefix),
        (80, 13) => with_grid::<80, 13>(spec, name, prefix),
        (160, 26) => with_grid::<160, 26>(spec, name, prefix),
        (nx, ny) => Err(SimError::config(
            format!("{prefix}grid"),
            format!("{nx} x {ny} is not offered; use nx, ny = 32, 8 | 48, 10 | 80, 13 | 160, 26"),
        )),
    }
}
