//! The kernel-backed thrust film: case tables -> kernel [`Thrust`] (one pad's grid, one film
//! state per pad), its states and workspace behind [`ThrustBearing`], and the thrust film's
//! grid x cavitation dispatch ([`build_thrust`]).
//!
//! Grids offered per pad (`[cells over one pad pitch, radial nodes]`): 8x6, 15x8, 30x12 (the
//! seed's), 60x24.

use super::cavitation::{WithCavitation, with_cavitation};
use crate::SimError;
use crate::config::{CavitationConfig, EdgeConfig, FluidConfig, ThrustGeometryConfig};
use whirl_kernel::{
    Boundary, Cavitation, Edges, Field, FilmFluxes, FilmState, SolveOptions, StorageTolerance,
    Thrust, ThrustKinematics, ThrustOutput, ThrustPads, TimeScheme, Transient, Workspace,
};

/// The keys that define one thrust face, shared by `whirl thrust` and the run-up.
#[derive(Clone, Copy, Debug)]
pub struct ThrustSpec<'a> {
    /// Pads and profile.
    pub geometry: &'a ThrustGeometryConfig,
    /// Lubricant.
    pub fluid: &'a FluidConfig,
    /// Cavitation model and edges.
    pub cavitation: &'a CavitationConfig,
    /// Film at the flat land for the runner at axial displacement 0, m.
    pub land_gap: f64,
    /// Ambient pressure at the inner and outer radius, Pa absolute.
    pub ambient_pressure: f64,
    /// Supply pressure in the grooves, Pa absolute.
    pub supply_pressure: f64,
    /// Include the centrifugal radial flow.
    pub centrifugal: bool,
    /// Seal the outer rim (no flow out there).
    pub sealed_outer_rim: bool,
}

/// The runner relative to the pads of one face (the kernel's [`ThrustKinematics`] without
/// the temperature, which the film holds).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThrustMotion {
    /// Axial displacement of the runner away from the pads, m (the flat-land film is the land
    /// gap plus it).
    pub axial: f64,
    /// Tilt `[β_X, β_Y]` of the runner relative to the pads, rad.
    pub tilt: [f64; 2],
    /// Rate of `axial`, m/s.
    pub axial_rate: f64,
    /// Rate of `tilt`, rad/s.
    pub tilt_rate: [f64; 2],
    /// Runner spin, rad/s.
    pub omega: f64,
}

/// A thrust film's loads and figures at one state, SI.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThrustLoad {
    /// Generalised forces on the runner conjugate to `(z, β_X, β_Y)`: `(F_z, M_X, M_Y)`, N and
    /// N·m.
    pub force: [f64; 3],
    /// Stiffness `−∂Q/∂q` in `(z, β_X, β_Y)` (when requested).
    pub stiffness: [[f64; 3]; 3],
    /// Damping `−∂Q/∂q̇`.
    pub damping: [[f64; 3]; 3],
    /// Minimum film, m.
    pub min_film: f64,
    /// Maximum absolute pressure, Pa.
    pub max_pressure: f64,
    /// Minimum lubricant fraction, whole film.
    pub min_fraction: f64,
    /// Minimum lubricant fraction, interior nodes.
    pub min_fraction_interior: f64,
    /// Torque against the runner's spin, N·m.
    pub friction_torque: f64,
    /// Friction power, W.
    pub power_loss: f64,
    /// What the lumped energy balance reads ([`whirl_kernel::FilmFlows`], all pads).
    pub flows: whirl_kernel::FilmFlows<f64>,
    /// Flow out through the inner radius, m³/s.
    pub inner_flow: f64,
    /// Flow out through the outer radius, m³/s.
    pub outer_flow: f64,
    /// Flow from the grooves, m³/s.
    pub supply_flow: f64,
    /// Rate of change of the lubricant volume, m³/s.
    pub storage_flow: f64,
    /// Relative closure error of the oil balance (the worst pad's).
    pub mass_balance_error: f64,
    /// Kernel Newton iterations (the most of any pad).
    pub iterations: u16,
    /// Edge nodes left unsettled on the free-draining switch (all pads).
    pub unsettled_edges: u16,
}

impl ThrustLoad {
    fn of(o: &ThrustOutput<f64>) -> Self {
        Self {
            force: [o.axial_force, o.moment[0], o.moment[1]],
            min_film: o.min_film,
            max_pressure: o.max_pressure,
            min_fraction: o.min_fraction,
            min_fraction_interior: o.min_fraction_interior,
            friction_torque: o.friction_torque,
            power_loss: o.power_loss,
            flows: whirl_kernel::FilmFlows::of_thrust(o),
            inner_flow: o.inner_flow,
            outer_flow: o.outer_flow,
            supply_flow: o.supply_flow,
            storage_flow: o.storage_flow,
            mass_balance_error: o.mass_balance_error,
            iterations: o.info.iterations,
            unsettled_edges: o.info.unsettled_edges,
            ..Self::default()
        }
    }
}

/// A thrust film of `whirl thrust` or the run-up, as the journal's
/// [`FilmBearing`](super::FilmBearing) is for journals: solves, lubricant history, temperature.
pub trait ThrustBearing: Send {
    /// Solves the film at `motion`; `dt` the time since the last accepted step (history) or
    /// `None` (quasi-static); `linearise` fills in the 3x3 coefficients.
    fn evaluate(
        &mut self,
        motion: &ThrustMotion,
        dt: Option<f64>,
        linearise: bool,
    ) -> Result<ThrustLoad, SimError>;
    /// Axial equilibrium under `load` (N, positive: pressing the runner onto the pads) from
    /// the start `motion` (quasi-static); returns the motion there and the load, with the
    /// coefficients when `linearise`.
    fn equilibrium(
        &mut self,
        load: f64,
        motion: &ThrustMotion,
        linearise: bool,
    ) -> Result<(ThrustMotion, ThrustLoad), SimError>;
    /// The time scheme of history solves.
    fn set_history_scheme(&mut self, scheme: TimeScheme);
    /// Makes the last solution the accepted time step.
    fn accept(&mut self) -> Result<(), SimError>;
    /// Makes the last solution the history of the next solve (a TR-BDF2 first stage) without
    /// making it the step [`ThrustBearing::reject`] returns to.
    fn accept_stage(&mut self) -> Result<(), SimError>;
    /// Restores the last accepted step.
    fn reject(&mut self);
    /// Local error estimate of the lubricant history over the last solve's step, in
    /// tolerances ([`Thrust::storage_error`]).
    fn storage_error(&self, atol: f64, rtol: f64) -> Result<f64, SimError>;
    /// The film at the flat land for the runner at axial displacement 0, m.
    fn land_gap(&self) -> f64;
    /// A copy with the same states and history and a fresh workspace.
    fn boxed_clone(&self) -> Box<dyn ThrustBearing>;
    /// [`super::FilmBearing::save_state`] of the face (every pad's state, the shared
    /// workspace, the history).
    fn save_state(&mut self, out: &mut super::persist::Encoder);
    /// [`super::FilmBearing::restore_state`] of the face.
    fn restore_state(&mut self, inp: &mut super::persist::Decoder<'_>);
    /// Film temperature of the next solves, K.
    fn temperature(&self) -> f64;
    /// Sets the film temperature of the next solves, K.
    fn set_temperature(&mut self, kelvin: f64);
    /// The flows of the last solve face by face on one pad's grid, the mean of the pads'
    /// (with the node viscosities they used): what the 3-D energy equation convects
    /// ([`crate::thermal::energy`]). The pads share one temperature field, so their mean
    /// flow is the one its energy balance takes (each pad's field conserves its mass, so
    /// the mean does too; at zero tilt every pad's field is the same). Errors before any
    /// solve.
    fn flow_field(&mut self) -> Result<crate::thermal::energy::FlowField, SimError>;
    /// Sets a viscosity (Pa s) and temperature (K) per node of one pad's grid (row-major
    /// `i·ny + j`) for the next solves of every pad, or clears them (`None`: the uniform
    /// [`ThrustBearing::temperature`] again).
    fn set_viscosity_field(&mut self, field: Option<(&[f64], &[f64])>) -> Result<(), SimError>;
}

struct KernelThrust<C: Cavitation<f64>, const NX: usize, const NY: usize> {
    thrust: Thrust<f64, C, NX, NY>,
    states: Vec<FilmState<f64, NX, NY>>,
    accepted: Vec<FilmState<f64, NX, NY>>,
    /// A workspace per pad: each pad's solves keep their own factorisation for the chord
    /// steps of the next (one shared workspace refactors every pad every solve), and the
    /// pads solve in parallel. Pad 0's serves the calls on all pads at once (acceptance,
    /// storage error, flow field, equilibrium); every one holds the same temperature field.
    ws: Vec<Box<Workspace<f64, NX, NY>>>,
    last: Option<(ThrustKinematics<f64>, Transient<f64>)>,
    scheme: TimeScheme,
    /// Per pad: the content three accepted steps back (the storage error's fourth point).
    earlier: Vec<Field<f64, NX, NY>>,
    earlier_dt: Option<f64>,
    temperature: f64,
    name: String,
}

impl<C: Cavitation<f64> + Sync, const NX: usize, const NY: usize> KernelThrust<C, NX, NY> {
    fn kinematics(&self, m: &ThrustMotion) -> ThrustKinematics<f64> {
        ThrustKinematics {
            axial: m.axial,
            tilt: m.tilt,
            axial_rate: m.axial_rate,
            tilt_rate: m.tilt_rate,
            omega: m.omega,
            temperature: self.temperature,
        }
    }

    fn error(&self, what: &str, e: whirl_kernel::SolveError) -> SimError {
        SimError::Film {
            context: format!("thrust film {}: {what}", self.name),
            source: e,
        }
    }

    /// Every pad at `kin`, in parallel, each on its own workspace; the bearing's output
    /// summed in pad order ([`Thrust::sum`]), or the first failing pad's error.
    fn solve_pads(
        &mut self,
        kin: &ThrustKinematics<f64>,
        opts: &SolveOptions<f64>,
    ) -> Result<ThrustOutput<f64>, whirl_kernel::SolveError> {
        use rayon::prelude::*;
        let thrust = &self.thrust;
        let pads = self
            .states
            .par_iter_mut()
            .zip(self.ws.par_iter_mut())
            .enumerate()
            .with_max_len(1)
            .map(|(k, (st, ws))| thrust.solve_pad(k, st, ws, kin, opts))
            .collect::<Vec<_>>();
        // Every pad is solved even when one fails, and the first failure in pad order is
        // the one reported: the run stays reproducible to the bit.
        let pads = pads.into_iter().collect::<Result<Vec<_>, _>>()?;
        self.thrust.sum(&pads)
    }

    fn linearise(
        &mut self,
        kin: &ThrustKinematics<f64>,
        opts: &SolveOptions<f64>,
        load: &mut ThrustLoad,
    ) -> Result<(), SimError> {
        use rayon::prelude::*;
        let thrust = &self.thrust;
        // Each pad on its own workspace, in parallel; summed in pad order (reproducible).
        let pads: Vec<_> = self
            .states
            .par_iter()
            .zip(self.ws.par_iter_mut())
            .enumerate()
            .with_max_len(1)
            .map(|(k, (st, ws))| thrust.pad_coefficients(k, st, ws, kin, opts))
            .collect();
        let mut c = whirl_kernel::ThrustCoefficients {
            stiffness: [[0.0; 3]; 3],
            damping: [[0.0; 3]; 3],
        };
        for p in pads {
            c = c.plus(&p.map_err(|e| self.error("linearised coefficients", e))?);
        }
        load.stiffness = c.stiffness;
        load.damping = c.damping;
        Ok(())
    }
}

impl<C: Cavitation<f64> + Send + Sync + Copy + 'static, const NX: usize, const NY: usize>
    ThrustBearing for KernelThrust<C, NX, NY>
{
    fn evaluate(
        &mut self,
        m: &ThrustMotion,
        dt: Option<f64>,
        linearise: bool,
    ) -> Result<ThrustLoad, SimError> {
        let kin = self.kinematics(m);
        let opts = SolveOptions {
            transient: match dt {
                Some(dt) => Transient::History {
                    dt,
                    scheme: self.scheme,
                },
                None => Transient::QuasiStatic,
            },
            ..SolveOptions::default()
        };
        let out = match self.solve_pads(&kin, &opts) {
            Ok(o) => o,
            Err(_) => {
                // Retry once from cold starts (a large step can leave the warm starts poor).
                for s in self.states.iter_mut() {
                    s.reset();
                }
                self.solve_pads(&kin, &opts).map_err(|e| {
                    self.error(
                        &format!("solve at z = {:e} m, tilt {:?} rad", m.axial, m.tilt),
                        e,
                    )
                })?
            }
        };
        self.last = Some((kin, opts.transient));
        let mut load = ThrustLoad::of(&out);
        if linearise {
            self.linearise(&kin, &opts, &mut load)?;
        }
        Ok(load)
    }

    fn equilibrium(
        &mut self,
        load: f64,
        m: &ThrustMotion,
        linearise: bool,
    ) -> Result<(ThrustMotion, ThrustLoad), SimError> {
        let opts = SolveOptions::default();
        let start = self.kinematics(m);
        let (kin, out) = self
            .thrust
            .equilibrium(&mut self.states, &mut self.ws[0], load, &start, &opts)
            .map_err(|e| self.error(&format!("axial equilibrium under {load} N"), e))?;
        self.last = Some((kin, opts.transient));
        let mut l = ThrustLoad::of(&out);
        if linearise {
            self.linearise(&kin, &opts, &mut l)?;
        }
        Ok((
            ThrustMotion {
                axial: kin.axial,
                axial_rate: 0.0,
                tilt_rate: [0.0; 2],
                ..*m
            },
            l,
        ))
    }

    fn set_history_scheme(&mut self, scheme: TimeScheme) {
        self.scheme = scheme;
    }

    fn accept(&mut self) -> Result<(), SimError> {
        let Some((kin, transient)) = self.last else {
            return Ok(());
        };
        self.earlier_dt = match transient {
            Transient::History {
                dt,
                scheme: TimeScheme::TrBdf2,
            } => {
                for (e, s) in self.earlier.iter_mut().zip(self.states.iter()) {
                    *e = s.volume_prev;
                }
                Some(dt)
            }
            Transient::History { .. } if self.accepted[0].history_depth() >= 2 => {
                for (e, s) in self.earlier.iter_mut().zip(self.accepted.iter()) {
                    *e = s.volume_prev2;
                }
                Some(self.accepted[0].dt_prev)
            }
            _ => None,
        };
        self.thrust
            .accept_in(&mut self.states, &self.ws[0], &kin, &transient)
            .map_err(|e| self.error("accepting the time step", e))?;
        self.accepted.clone_from(&self.states);
        Ok(())
    }

    fn accept_stage(&mut self) -> Result<(), SimError> {
        let Some((kin, transient)) = self.last else {
            return Ok(());
        };
        self.thrust
            .accept_in(&mut self.states, &self.ws[0], &kin, &transient)
            .map_err(|e| self.error("accepting a step's first stage", e))
    }

    fn reject(&mut self) {
        self.states.clone_from(&self.accepted);
    }

    fn storage_error(&self, atol: f64, rtol: f64) -> Result<f64, SimError> {
        let Some((kin, transient)) = self.last else {
            return Ok(0.0);
        };
        // (No allocation on the time step's path: the contents are lent as they are.)
        let earlier = self.earlier_dt.map(|dt| (self.earlier.as_slice(), dt));
        self.thrust
            .storage_error(
                &self.states,
                &self.ws[0],
                &kin,
                &transient,
                earlier,
                StorageTolerance { atol, rtol },
            )
            .map_err(|e| self.error("storage error estimate", e))
    }

    fn land_gap(&self) -> f64 {
        self.thrust.pads.land_gap
    }

    fn save_state(&mut self, out: &mut super::persist::Encoder) {
        use whirl_kernel::StateVisitor;
        out.str(&format!(
            "thrust {} {NX}x{NY} {}",
            self.name,
            self.states.len()
        ));
        for st in self.states.iter_mut().chain(self.accepted.iter_mut()) {
            st.persist(out);
        }
        for ws in &mut self.ws {
            ws.persist(out);
        }
        out.bool(self.last.is_some());
        let (k, transient) = self.last.unwrap_or((
            ThrustKinematics {
                axial: 0.0,
                tilt: [0.0; 2],
                axial_rate: 0.0,
                tilt_rate: [0.0; 2],
                omega: 0.0,
                temperature: 0.0,
            },
            Transient::QuasiStatic,
        ));
        let mut x = [
            k.axial,
            k.tilt[0],
            k.tilt[1],
            k.axial_rate,
            k.tilt_rate[0],
            k.tilt_rate[1],
            k.omega,
            k.temperature,
        ];
        out.reals(&mut x);
        out.transient(&transient);
        out.scheme(self.scheme);
        for e in &mut self.earlier {
            out.reals(e.as_flattened_mut());
        }
        out.opt_f64(self.earlier_dt);
        out.f64(self.temperature);
    }

    fn restore_state(&mut self, inp: &mut super::persist::Decoder<'_>) {
        use whirl_kernel::StateVisitor;
        inp.check_tag(&format!(
            "thrust {} {NX}x{NY} {}",
            self.name,
            self.states.len()
        ));
        if inp.failed() {
            return;
        }
        for st in self.states.iter_mut().chain(self.accepted.iter_mut()) {
            st.persist(inp);
        }
        for ws in &mut self.ws {
            ws.persist(inp);
        }
        let some = inp.bool();
        let mut x = [0.0; 8];
        inp.reals(&mut x);
        let transient = inp.transient();
        let k = ThrustKinematics {
            axial: x[0],
            tilt: [x[1], x[2]],
            axial_rate: x[3],
            tilt_rate: [x[4], x[5]],
            omega: x[6],
            temperature: x[7],
        };
        self.last = some.then_some((k, transient));
        self.scheme = inp.scheme();
        for e in &mut self.earlier {
            inp.reals(e.as_flattened_mut());
        }
        self.earlier_dt = inp.opt_f64();
        self.temperature = inp.f64();
    }

    fn boxed_clone(&self) -> Box<dyn ThrustBearing> {
        Box::new(Self {
            thrust: self.thrust,
            states: self.states.clone(),
            accepted: self.accepted.clone(),
            ws: self.ws.iter().map(|_| Box::new(Workspace::new())).collect(),
            last: self.last,
            scheme: self.scheme,
            earlier: self.earlier.clone(),
            earlier_dt: self.earlier_dt,
            temperature: self.temperature,
            name: self.name.clone(),
        })
    }

    fn temperature(&self) -> f64 {
        self.temperature
    }

    fn set_temperature(&mut self, kelvin: f64) {
        self.temperature = kelvin;
    }

    fn flow_field(&mut self) -> Result<crate::thermal::energy::FlowField, SimError> {
        let Some((kin, transient)) = self.last else {
            return Err(SimError::Numerics(format!(
                "thrust film {}: no solve yet, so no flow field",
                self.name
            )));
        };
        let uniform = self.thrust.film().fluid.viscosity.at(self.temperature);
        let eta: Option<Box<Field<f64, NX, NY>>> =
            self.ws[0].viscosity_field().map(|e| Box::new(*e));
        let mut f = Box::new(FilmFluxes::<f64, NX, NY>::new());
        let n = self.states.len();
        let mut mean: Option<crate::thermal::energy::FlowField> = None;
        for k in 0..n {
            self.thrust
                .pad_fluxes_in(
                    k,
                    &self.states[k],
                    &mut self.ws[k],
                    &kin,
                    &transient,
                    &mut f,
                )
                .map_err(|e| self.error(&format!("flow field of pad {k}"), e))?;
            let pad = crate::thermal::energy::FlowField::of(&f, |i, j| {
                eta.as_ref().map_or(uniform, |e| e[i][j])
            });
            let m = mean.get_or_insert_with(|| pad.zeroed());
            m.add_scaled(&pad, 1.0 / n as f64)?;
        }
        mean.ok_or_else(|| SimError::Numerics(format!("thrust film {}: no pads", self.name)))
    }

    fn set_viscosity_field(&mut self, field: Option<(&[f64], &[f64])>) -> Result<(), SimError> {
        let Some((eta, temp)) = field else {
            for ws in &mut self.ws {
                ws.clear_temperature_field();
            }
            return Ok(());
        };
        let (e, t) = super::node_grids::<NX, NY>(&format!("thrust film {}", self.name), eta, temp)?;
        for ws in &mut self.ws {
            ws.set_viscosity_field(&e, &t).map_err(|err| {
                SimError::Numerics(format!("thrust film {}: viscosity field: {err}", self.name))
            })?;
        }
        Ok(())
    }
}

/// Builds the thrust film of `spec` at the per-pad grid `per_pad` with the configured model.
/// `prefix` is the key path of the face's tables (error messages), `name` the film's name.
pub fn build_thrust(
    spec: &ThrustSpec<'_>,
    per_pad: [usize; 2],
    name: &str,
    prefix: &str,
) -> Result<Box<dyn ThrustBearing>, SimError> {
    fn make<C: Cavitation<f64> + Send + Sync + Copy + 'static, const NX: usize, const NY: usize>(
        spec: &ThrustSpec<'_>,
        cav: C,
        name: &str,
        prefix: &str,
    ) -> Result<Box<dyn ThrustBearing>, SimError> {
        let g = spec.geometry;
        let key = |k: &str| format!("{prefix}geometry.{k}");
        let pads = ThrustPads::new(
            g.pads,
            g.groove_deg.to_radians(),
            g.taper_fraction,
            g.taper_depth,
            spec.land_gap,
            g.groove_depth,
        )
        .map_err(|e| SimError::config(key("pads"), e.to_string()))?;
        let boundary = Boundary {
            ambient_pressure: spec.ambient_pressure,
            supply_pressure: spec.supply_pressure,
            edges: match spec.cavitation.edges() {
                EdgeConfig::Ambient => Edges::Ambient,
                EdgeConfig::FreeDraining => Edges::FreeDraining,
            },
        };
        let mut thrust = Thrust::<f64, C, NX, NY>::new(
            g.inner_radius,
            g.outer_radius,
            pads,
            cav,
            spec.fluid.kernel(),
            boundary,
            spec.centrifugal,
        )
        .map_err(|e| SimError::config(format!("{prefix}geometry"), e.to_string()))?;
        if spec.sealed_outer_rim {
            thrust = thrust.with_sealed_outer_rim();
        }
        let n = thrust.n_pads();
        let states = vec![FilmState::new(spec.ambient_pressure); n];
        Ok(Box::new(KernelThrust {
            thrust,
            accepted: states.clone(),
            states,
            ws: (0..n).map(|_| Box::new(Workspace::new())).collect(),
            last: None,
            scheme: TimeScheme::TrBdf2,
            earlier: vec![[[0.0; NY]; NX]; n],
            earlier_dt: None,
            temperature: spec.fluid.temperature,
            name: name.to_string(),
        }))
    }
    struct Make<'s, 'a, const NX: usize, const NY: usize> {
        spec: &'s ThrustSpec<'a>,
        name: &'s str,
        prefix: &'s str,
    }
    impl<const NX: usize, const NY: usize> WithCavitation for Make<'_, '_, NX, NY> {
        type Output = Box<dyn ThrustBearing>;
        fn with<C: Cavitation<f64> + Send + Sync + Copy + 'static>(
            self,
            model: C,
        ) -> Result<Self::Output, SimError> {
            make::<C, NX, NY>(self.spec, model, self.name, self.prefix)
        }
    }
    fn with_grid<const NX: usize, const NY: usize>(
        spec: &ThrustSpec<'_>,
        name: &str,
        prefix: &str,
    ) -> Result<Box<dyn ThrustBearing>, SimError> {
        let m = Make::<NX, NY> { spec, name, prefix };
        with_cavitation(spec.cavitation, spec.ambient_pressure, prefix, m)
    }
    crate::config::check_thrust_grid(&format!("{prefix}grid.per_pad"), per_pad)?;
    match per_pad {
        [8, 6] => with_grid::<8, 6>(spec, name, prefix),
        [15, 8] => with_grid::<15, 8>(spec, name, prefix),
        [30, 12] => with_grid::<30, 12>(spec, name, prefix),
        _ => with_grid::<60, 24>(spec, name, prefix),
    }
}

/// A thrust face as a film of the run-up ([`FilmBearing`](super::FilmBearing)): the run-up's
/// film coordinates `(e_X, e_Y, g_X, g_Y)` carry the face's `(z, –, β_X, β_Y)` (the second
/// unused: zero motion, zero force), its generalised forces `(F_z, 0, M_X, M_Y)`, its
/// coefficients padded to 4x4 alike. The film temperature follows a speed table if one is
/// given (a speed-dependent temperature until a thermal model sets it).
pub struct ThrustAsFilm {
    film: Box<dyn ThrustBearing>,
    /// `(speed, temperature)` points, rev/min and K, increasing in speed.
    temperature_table: Vec<[f64; 2]>,
}

/// The run-up coordinate of each thrust coordinate `(z, β_X, β_Y)`.
const THRUST_SLOTS: [usize; 3] = [0, 2, 3];

impl ThrustAsFilm {
    /// The face `film`, its temperature from `temperature_table` (`(rev/min, K)` points,
    /// increasing in speed; empty: the film's own temperature).
    pub fn new(film: Box<dyn ThrustBearing>, temperature_table: Vec<[f64; 2]>) -> Self {
        Self {
            film,
            temperature_table,
        }
    }

    fn thrust_motion(m: &super::FilmMotion) -> ThrustMotion {
        ThrustMotion {
            axial: m.pose[0],
            tilt: [m.pose[2], m.pose[3]],
            axial_rate: m.rate[0],
            tilt_rate: [m.rate[2], m.rate[3]],
            omega: m.omega - m.omega_bushing,
        }
    }

    /// The table's temperature at `omega` (rad/s) ([`table_value`]).
    fn table_temperature(&self, omega: f64) -> Option<f64> {
        table_value(&self.temperature_table, crate::units::rpm(omega.abs()))
    }

    fn film_load(l: &ThrustLoad) -> super::FilmLoad {
        let mut out = super::FilmLoad {
            fraction_min: l.min_fraction,
            fraction_min_interior: l.min_fraction_interior,
            h_min: l.min_film,
            p_max: l.max_pressure,
            torque_journal: -l.friction_torque,
            power_loss: l.power_loss,
            flows: l.flows,
            side_flow: l.inner_flow + l.outer_flow,
            supply_flow: l.supply_flow,
            storage_flow: l.storage_flow,
            mass_balance_error: l.mass_balance_error,
            iterations: l.iterations,
            unsettled_edges: l.unsettled_edges,
            ..super::FilmLoad::default()
        };
        for (a, &sa) in THRUST_SLOTS.iter().enumerate() {
            out.force[sa] = l.force[a];
            for (b, &sb) in THRUST_SLOTS.iter().enumerate() {
                out.stiffness[sa][sb] = l.stiffness[a][b];
                out.damping[sa][sb] = l.damping[a][b];
            }
        }
        out
    }
}

impl super::FilmBearing for ThrustAsFilm {
    fn evaluate(
        &mut self,
        motion: &super::FilmMotion,
        dt: Option<f64>,
        linearise: super::Linearise,
    ) -> Result<super::FilmLoad, SimError> {
        if let Some(t) = self.table_temperature(motion.omega) {
            self.film.set_temperature(t);
        }
        let l = self.film.evaluate(
            &Self::thrust_motion(motion),
            dt,
            linearise != super::Linearise::No,
        )?;
        Ok(Self::film_load(&l))
    }
    fn set_history_scheme(&mut self, scheme: TimeScheme) {
        self.film.set_history_scheme(scheme);
    }
    fn accept(&mut self) -> Result<(), SimError> {
        self.film.accept()
    }
    fn accept_stage(&mut self) -> Result<(), SimError> {
        self.film.accept_stage()
    }
    fn reject(&mut self) {
        self.film.reject();
    }
    fn storage_error(&self, atol: f64, rtol: f64) -> Result<f64, SimError> {
        self.film.storage_error(atol, rtol)
    }
    /// The quasi-static coefficients: the thrust film's lubricant storage is left out of the
    /// frequency-dependent analysis (its pads run full in a thrust bearing's normal state).
    fn dynamic_coefficients(
        &mut self,
        motion: &super::FilmMotion,
        _whirl: f64,
    ) -> Result<super::Matrices4, SimError> {
        let l = self.evaluate(motion, None, super::Linearise::Full)?;
        Ok((l.stiffness, l.damping))
    }
    fn equilibrium(
        &mut self,
        _load: [f64; 2],
        _motion: &super::FilmMotion,
        _linearise: super::Linearise,
    ) -> Result<(super::FilmMotion, super::FilmLoad), SimError> {
        Err(SimError::Numerics(
            "a thrust film has no lateral equilibrium (its axial one is ThrustBearing::equilibrium)"
                .into(),
        ))
    }
    fn mean_clearance(&self) -> f64 {
        self.film.land_gap()
    }
    fn save_state(&mut self, out: &mut super::persist::Encoder) {
        self.film.save_state(out);
    }
    fn restore_state(&mut self, inp: &mut super::persist::Decoder<'_>) {
        self.film.restore_state(inp);
    }
    fn boxed_clone(&self) -> Box<dyn super::FilmBearing> {
        Box::new(Self {
            film: self.film.boxed_clone(),
            temperature_table: self.temperature_table.clone(),
        })
    }
    fn temperature(&self) -> f64 {
        self.film.temperature()
    }
    fn set_temperature(&mut self, kelvin: f64) {
        self.film.set_temperature(kelvin);
    }
    fn clearance_change(&self) -> f64 {
        0.0
    }
    fn set_clearance_change(&mut self, _change: f64) -> Result<(), SimError> {
        Ok(())
    }
    fn flow_field(&mut self) -> Result<crate::thermal::energy::FlowField, SimError> {
        self.film.flow_field()
    }
    fn set_viscosity_field(&mut self, field: Option<(&[f64], &[f64])>) -> Result<(), SimError> {
        self.film.set_viscosity_field(field)
    }
}

/// The value of a table of `(x, y)` points (increasing in x) at `x`: linear between points,
/// the end values beyond them; `None` for an empty table (the speed tables of thrust faces
/// and of the run-up's thermal state).
pub(crate) fn table_value(table: &[[f64; 2]], x: f64) -> Option<f64> {
    let (first, last) = (table.first()?, table.last()?);
    if x <= first[0] {
        return Some(first[1]);
    }
    if x >= last[0] {
        return Some(last[1]);
    }
    table.windows(2).find(|w| x <= w[1][0]).map(|w| {
        let s = (x - w[0][0]) / (w[1][0] - w[0][0]);
        w[0][1] + s * (w[1][1] - w[0][1])
    })
}

#[cfg(test)]
mod tests {
    use super::table_value;

    #[test]
    fn temperature_table_is_linear_between_points_and_constant_beyond() {
        let t = [[4000.0, 353.15], [40000.0, 383.15], [50000.0, 383.15]];
        assert_eq!(table_value(&t, 1000.0), Some(353.15));
        assert_eq!(table_value(&t, 60000.0), Some(383.15));
        assert_eq!(table_value(&t, 22000.0), Some(368.15));
        assert_eq!(table_value(&t, 45000.0), Some(383.15));
        assert_eq!(table_value(&[], 1000.0), None);
    }
}
