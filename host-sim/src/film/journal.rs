//! The kernel-backed journal film (also the squeeze film of a floating ring's outer land):
//! case tables -> kernel [`Journal`], its state and workspace behind [`FilmBearing`], and the
//! crate's one grid x cavitation dispatch ([`build_film`]).
//!
//! Grids offered: 32x8, 48x10, 80x13, 160x26 (`NX x NY`: cells around x nodes across).

use super::cavitation::{WithCavitation, with_cavitation};
use super::{FilmBearing, FilmLoad, FilmMotion, Linearise, Matrices4};
use crate::SimError;
use crate::config::{BearingCase, CavitationConfig, EdgeConfig, FluidConfig, GeometryConfig};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Channel, CircumferentialGroove, EarlierContent, Edges,
    Field, FilmFluxes, FilmOutput, FilmState, Gap, Grid, Grooved, Journal, Kinematics, Multilobe,
    NotFed, PlainBore, Pose, PoseRate, SolveOptions, StorageTolerance, TimeScheme, Transient,
    Workspace,
};

/// Bore profile chosen at run time.
#[derive(Clone, Copy, Debug)]
enum Bore {
    Plain(PlainBore<f64>),
    Lobed(Multilobe<f64>),
}

impl Gap<f64> for Bore {
    fn clearance(&self, theta: f64, y: f64) -> f64 {
        match self {
            Self::Plain(b) => b.clearance(theta, y),
            Self::Lobed(b) => b.clearance(theta, y),
        }
    }
}

/// The keys that define one journal film, shared by `whirl bearing` and the run-up's films.
#[derive(Clone, Copy, Debug)]
pub struct FilmSpec<'a> {
    /// Geometry tables.
    pub geometry: &'a GeometryConfig,
    /// Lubricant.
    pub fluid: &'a FluidConfig,
    /// Cavitation model and edges.
    pub cavitation: &'a CavitationConfig,
    /// Ambient pressure, Pa absolute.
    pub ambient_pressure: f64,
    /// Supply pressure in the grooves, Pa absolute.
    pub supply_pressure: f64,
    /// Connecting channels into this film (a floating ring's inner film), fed from a groove
    /// at `supply_pressure`. With channels, the axial grooves are the channels' mouths:
    /// they deepen the gap but are not held at supply pressure.
    pub channels: &'a [Channel<f64>],
}

impl<'a> FilmSpec<'a> {
    /// The journal film of a `whirl bearing` case (no channels: a ring adds its own).
    pub fn of_case(case: &'a BearingCase) -> Self {
        let op = &case.operating;
        Self {
            geometry: &case.geometry,
            fluid: &case.fluid,
            cavitation: &case.cavitation,
            ambient_pressure: op.ambient_pressure,
            supply_pressure: op.supply_pressure(),
            channels: &[],
        }
    }
}

/// Builds the kernel film of `spec` with the cavitation model `cav` at grid `NX × NY`.
/// `prefix` is the key path of the film's tables in the case file (for error messages, e.g.
/// `"film[0]."`; empty for `whirl bearing`).
fn build_journal<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    spec: &FilmSpec<'_>,
    cav: C,
    prefix: &str,
) -> Result<Journal<f64, C, NX, NY>, SimError> {
    let geo = spec.geometry;
    let key = |k: &str| format!("{prefix}{k}");
    let grid = Grid::<f64, NX, NY>::new(geo.radius, geo.width)
        .map_err(|e| SimError::config(key("geometry"), e.to_string()))?;
    let deg = std::f64::consts::PI / 180.0;
    let bore = match &geo.multilobe {
        None => Bore::Plain(
            PlainBore::new(geo.clearance)
                .map_err(|e| SimError::config(key("geometry.clearance"), e.to_string()))?,
        ),
        Some(m) => Bore::Lobed(
            Multilobe::new(m.lobes, geo.clearance, m.preload, m.first_lobe_deg * deg)
                .map_err(|e| SimError::config(key("geometry.multilobe"), e.to_string()))?,
        ),
    };
    let grooves: Vec<AxialGroove<f64>> = geo
        .axial_groove
        .iter()
        .map(|g| AxialGroove {
            centre: g.center_deg * deg,
            span: g.span_deg * deg,
            length: g.length.unwrap_or(geo.width),
            depth: g.depth,
        })
        .collect();
    let gap = Grooved {
        bore,
        grooves: &grooves,
    };
    let edges = match spec.cavitation.edges() {
        EdgeConfig::Ambient => Edges::Ambient,
        EdgeConfig::FreeDraining => Edges::FreeDraining,
    };
    let boundary = Boundary {
        ambient_pressure: spec.ambient_pressure,
        supply_pressure: spec.supply_pressure,
        edges,
    };
    let fluid = spec.fluid.kernel();
    let made = match (&geo.circumferential_groove, spec.channels.is_empty()) {
        (None, true) => Journal::<f64, C, NX, NY>::new(grid, &gap, cav, fluid, boundary),
        (None, false) => {
            Journal::with_channels(grid, &NotFed(gap), cav, fluid, boundary, spec.channels)
        }
        (Some(cg), _) => {
            let gap = CircumferentialGroove {
                bore: gap,
                width: cg.width,
                depth: cg.depth,
            };
            Journal::with_channels(grid, &gap, cav, fluid, boundary, spec.channels)
        }
    };
    made.map_err(|e| SimError::config(key(journal_key(!spec.channels.is_empty())), e.to_string()))
}

/// The case-file key (relative to the film's tables) of a film the kernel's [`Journal`]
/// constructor rejected. Every value it checks is validated with its own key before a film
/// is built (pressures, fluid, edges, geometry: [`crate::config`]); what only the kernel can
/// judge is how the channels sit on the grid (a mouth in a supply groove, two mouths on one
/// node) and how the grooves fit the bore, so the key is the table that fed it.
fn journal_key(has_channels: bool) -> &'static str {
    if has_channels {
        "ring.channel"
    } else {
        "geometry"
    }
}

struct KernelFilm<C: Cavitation<f64>, const NX: usize, const NY: usize> {
    journal: Journal<f64, C, NX, NY>,
    state: Box<FilmState<f64, NX, NY>>,
    accepted: Box<FilmState<f64, NX, NY>>,
    ws: Box<Workspace<f64, NX, NY>>,
    /// Kinematics and transient of the last solve (what [`FilmBearing::accept`] stores).
    last: Option<(Kinematics<f64>, Transient<f64>)>,
    /// Time scheme of the history solves.
    scheme: TimeScheme,
    /// The lubricant content three accepted steps back and the step from it to the next
    /// (`None` until the history is that deep): the storage error's third point.
    earlier: Box<Field<f64, NX, NY>>,
    /// The step of [`KernelFilm::earlier`] (`None`: not that deep, or after a quasi-static
    /// step).
    earlier_dt: Option<f64>,
    temperature: f64,
    name: String,
}

impl<C: Cavitation<f64>, const NX: usize, const NY: usize> KernelFilm<C, NX, NY> {
    /// Fills in the coefficients `linearise` asks for, about the film's current solution.
    fn linearise(
        &mut self,
        kin: &Kinematics<f64>,
        opts: &SolveOptions<f64>,
        linearise: Linearise,
        load: &mut FilmLoad,
    ) -> Result<(), whirl_kernel::SolveError> {
        let (j, st, ws) = (&self.journal, &self.state, &mut self.ws);
        let c = match linearise {
            Linearise::No => return Ok(()),
            Linearise::Full => j.coefficients(st, ws, kin, opts)?,
            Linearise::Translation => j.coefficients_translational(st, ws, kin, opts)?,
        };
        load.stiffness = c.stiffness;
        load.damping = c.damping;
        Ok(())
    }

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

/// Minimum film, as a fraction of the mean clearance, at which [`KernelFilm::capacity_along`]
/// takes the film's force as its capacity: the journal nearly touching the bore.
const CAPACITY_MIN_FILM: f64 = 0.01;
/// Directions of the journal's displacement the capacity probe tries (every 15 degrees).
const CAPACITY_DIRECTIONS: usize = 24;
/// Bisection steps of the displacement in each direction (the largest feasible displacement
/// to 0.4 % of 1.5 clearances).
const CAPACITY_BISECTIONS: usize = 8;
/// A load counts as beyond the capacity above this share of the probed capacity (the probe
/// stops at a small but finite minimum film, so the true capacity lies a little higher).
const CAPACITY_MARGIN: f64 = 0.95;

impl<C: Cavitation<f64> + Send + Sync + Copy + 'static, const NX: usize, const NY: usize>
    KernelFilm<C, NX, NY>
{
    /// The largest load along `load`'s direction the film carries at the speeds of `m`
    /// (N): the film force opposing it, maximised over displacements of the journal in
    /// [`CAPACITY_DIRECTIONS`] directions, each as far as the film stays at least
    /// [`CAPACITY_MIN_FILM`] of the clearance thick. `None` if no displacement solves. Only
    /// called when an equilibrium fails (a few hundred film solves).
    fn capacity_along(&mut self, load: [f64; 2], m: &FilmMotion) -> Option<f64> {
        let magnitude = load[0].hypot(load[1]);
        if !(magnitude.is_finite() && magnitude > 0.0) {
            return None;
        }
        let dir = [load[0] / magnitude, load[1] / magnitude];
        let c = self.journal.mean_clearance();
        let opts = SolveOptions::default();
        // The probe's solves leave the film as the failed equilibrium left it.
        let saved = self.state.clone();
        let mut best: Option<f64> = None;
        for k in 0..CAPACITY_DIRECTIONS {
            let a = core::f64::consts::TAU * k as f64 / CAPACITY_DIRECTIONS as f64;
            let (mut lo, mut hi) = (0.0, 1.5 * c);
            let mut carried: Option<f64> = None;
            for _ in 0..CAPACITY_BISECTIONS {
                let r = 0.5 * (lo + hi);
                let mut kin = self.kinematics(m);
                kin.pose.ex = r * a.cos();
                kin.pose.ey = r * a.sin();
                kin.rate = PoseRate::default();
                self.state.reset();
                match self
                    .journal
                    .solve(&mut self.state, &mut self.ws, &kin, &opts)
                {
                    Ok(out) if out.h_min >= CAPACITY_MIN_FILM * c => {
                        lo = r;
                        // The film force on the journal opposes the load it carries.
                        carried = Some(-(out.force[0] * dir[0] + out.force[1] * dir[1]));
                    }
                    _ => hi = r,
                }
            }
            if let Some(f) = carried.filter(|f| f.is_finite()) {
                best = Some(best.map_or(f, |b: f64| b.max(f)));
            }
        }
        self.state = saved;
        best
    }
}

impl<C: Cavitation<f64> + Send + Sync + Copy + 'static, const NX: usize, const NY: usize>
    FilmBearing for KernelFilm<C, NX, NY>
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
        let mut opts = SolveOptions {
            transient: match dt {
                Some(dt) => Transient::History {
                    dt,
                    scheme: self.scheme,
                },
                None => Transient::QuasiStatic,
            },
            ..SolveOptions::default()
        };
        // Built only on failure: no allocation on the solve's path.
        let error = |name: &str, e| SimError::Film {
            context: match e {
                whirl_kernel::SolveError::GapClosed { .. } => format!(
                    "film {name}: the journal touches the bore at pose {:?} m",
                    m.pose
                ),
                _ => format!("film {name} at pose {:?} m", m.pose),
            },
            source: e,
        };
        let out = match self
            .journal
            .solve(&mut self.state, &mut self.ws, &kin, &opts)
        {
            Ok(o) => o,
            Err(_) => {
                // Retry once from a cold start (a large step can leave the warm start poor);
                // then, for the second-order history, once with backward Euler (its
                // extrapolated content can be out of a JFO film's reach at a rupture).
                self.state.reset();
                match self
                    .journal
                    .solve(&mut self.state, &mut self.ws, &kin, &opts)
                {
                    Ok(o) => o,
                    Err(e) => match opts.transient {
                        Transient::History {
                            dt,
                            scheme: TimeScheme::Bdf2,
                        } => {
                            opts.transient = Transient::backward_euler(dt);
                            self.state.reset();
                            self.journal
                                .solve(&mut self.state, &mut self.ws, &kin, &opts)
                                .map_err(|_| error(&self.name, e))?
                        }
                        _ => return Err(error(&self.name, e)),
                    },
                }
            }
        };
        self.last = Some((kin, opts.transient));
        let mut load = load_of(&out);
        self.linearise(&kin, &opts, linearise, &mut load)
            .map_err(|e| error(&self.name, e))?;
        Ok(load)
    }

    fn equilibrium(
        &mut self,
        load: [f64; 2],
        m: &FilmMotion,
        linearise: Linearise,
    ) -> Result<(FilmMotion, FilmLoad), SimError> {
        let opts = SolveOptions::default();
        let start = self.kinematics(m);
        let (kin, out) =
            match self
                .journal
                .equilibrium(&mut self.state, &mut self.ws, load, &start, &opts)
            {
                Ok(v) => v,
                Err(e) => {
                    // A load beyond what the film can carry at this speed: say so, with the
                    // capacity, instead of the solver's residual.
                    let magnitude = load[0].hypot(load[1]);
                    if let Some(capacity) = self.capacity_along(load, m)
                        && magnitude > CAPACITY_MARGIN * capacity
                    {
                        return Err(SimError::Numerics(format!(
                            "film {}: the load of {magnitude:.3e} N is beyond the film's capacity \
                         at this speed and temperature: the journal would touch the bore \
                         (with a minimum film of {:.0} % of the clearance, {:.2e} m, it \
                         carries {capacity:.3e} N)",
                            self.name,
                            100.0 * CAPACITY_MIN_FILM,
                            CAPACITY_MIN_FILM * self.journal.mean_clearance()
                        )));
                    }
                    return Err(SimError::Film {
                        context: format!("film {}: equilibrium under load {load:?} N", self.name),
                        source: e,
                    });
                }
            };
        self.last = Some((kin, opts.transient));
        let mut film_load = load_of(&out);
        self.linearise(&kin, &opts, linearise, &mut film_load)
            .map_err(|e| SimError::Film {
                context: format!("film {}: linearised coefficients", self.name),
                source: e,
            })?;
        let p = kin.pose;
        let motion = FilmMotion {
            pose: [p.ex, p.ey, p.gx, p.gy],
            rate: [0.0; 4],
            ..*m
        };
        Ok((motion, film_load))
    }

    fn mean_clearance(&self) -> f64 {
        self.journal.mean_clearance()
    }

    fn save_state(&mut self, out: &mut super::persist::Encoder) {
        out.str(&format!("journal {} {NX}x{NY}", self.name));
        self.journal.persist_clearance(out);
        self.state.persist(out);
        self.accepted.persist(out);
        self.ws.persist(out);
        out.bool(self.last.is_some());
        let (kin, transient) = self.last.unwrap_or((
            Kinematics::steady(Pose::default(), 0.0, 0.0),
            Transient::QuasiStatic,
        ));
        out.kinematics(&kin);
        out.transient(&transient);
        out.scheme(self.scheme);
        whirl_kernel::StateVisitor::reals(out, self.earlier.as_flattened_mut());
        out.opt_f64(self.earlier_dt);
        out.f64(self.temperature);
    }

    fn restore_state(&mut self, inp: &mut super::persist::Decoder<'_>) {
        inp.check_tag(&format!("journal {} {NX}x{NY}", self.name));
        if inp.failed() {
            return;
        }
        self.journal.persist_clearance(inp);
        self.state.persist(inp);
        self.accepted.persist(inp);
        self.ws.persist(inp);
        let some = inp.bool();
        let kin = inp.kinematics();
        let transient = inp.transient();
        self.last = some.then_some((kin, transient));
        self.scheme = inp.scheme();
        whirl_kernel::StateVisitor::reals(inp, self.earlier.as_flattened_mut());
        self.earlier_dt = inp.opt_f64();
        self.temperature = inp.f64();
    }

    fn boxed_clone(&self) -> Box<dyn FilmBearing> {
        Box::new(Self {
            journal: self.journal,
            state: self.state.clone(),
            accepted: self.accepted.clone(),
            ws: Box::new(Workspace::new()),
            last: self.last,
            scheme: self.scheme,
            earlier: self.earlier.clone(),
            earlier_dt: self.earlier_dt,
            temperature: self.temperature,
            name: self.name.clone(),
        })
    }

    fn set_history_scheme(&mut self, scheme: TimeScheme) {
        self.scheme = scheme;
    }

    fn accept(&mut self) -> Result<(), SimError> {
        let Some((kin, transient)) = self.last else {
            return Ok(());
        };
        // Copied in place: no allocation on the time step's path. The storage error's
        // fourth content: the one this accept moves out of the state (for TR-BDF2, after
        // its second stage, the step's first stage).
        self.earlier_dt = match transient {
            Transient::History {
                dt,
                scheme: TimeScheme::TrBdf2,
            } => {
                *self.earlier = self.state.volume_prev;
                Some(dt)
            }
            Transient::History { .. } if self.accepted.history_depth() >= 2 => {
                *self.earlier = self.accepted.volume_prev2;
                Some(self.accepted.dt_prev)
            }
            _ => None,
        };
        // At the node temperatures the state was solved at (a 3-D thermal model's field):
        // the two-phase content depends on them.
        self.journal
            .accept_in(&mut self.state, &self.ws, &kin, &transient)
            .map_err(|e| SimError::Film {
                context: format!("film {}: accepting the time step", self.name),
                source: e,
            })?;
        *self.accepted = *self.state;
        Ok(())
    }

    fn accept_stage(&mut self) -> Result<(), SimError> {
        let Some((kin, transient)) = self.last else {
            return Ok(());
        };
        self.journal
            .accept_in(&mut self.state, &self.ws, &kin, &transient)
            .map_err(|e| SimError::Film {
                context: format!("film {}: accepting a step's first stage", self.name),
                source: e,
            })
    }

    fn reject(&mut self) {
        *self.state = *self.accepted;
    }

    fn storage_error(&self, atol: f64, rtol: f64) -> Result<f64, SimError> {
        let Some((kin, transient)) = self.last else {
            return Ok(0.0);
        };
        let earlier = self.earlier_dt.map(|dt| EarlierContent {
            volume: &self.earlier,
            dt,
        });
        self.journal
            .storage_error(
                &self.state,
                &self.ws,
                &kin,
                &transient,
                earlier,
                StorageTolerance { atol, rtol },
            )
            .map_err(|e| SimError::Film {
                context: format!("film {}: storage error estimate", self.name),
                source: e,
            })
    }

    fn temperature(&self) -> f64 {
        self.temperature
    }

    fn set_temperature(&mut self, kelvin: f64) {
        self.temperature = kelvin;
    }

    fn clearance_change(&self) -> f64 {
        self.journal.clearance_change()
    }

    fn flow_field(&mut self) -> Result<crate::thermal::energy::FlowField, SimError> {
        let Some((kin, transient)) = self.last else {
            return Err(SimError::Numerics(format!(
                "film {}: no solve yet, so no flow field",
                self.name
            )));
        };
        let mut f = Box::new(FilmFluxes::<f64, NX, NY>::new());
        self.journal
            .fluxes_in(&self.state, &mut self.ws, &kin, &transient, &mut f)
            .map_err(|e| SimError::Film {
                context: format!("film {}: flow field", self.name),
                source: e,
            })?;
        let uniform = self.journal.fluid.viscosity.at(self.temperature);
        let field = self.ws.viscosity_field();
        Ok(crate::thermal::energy::FlowField::of(&f, |i, j| {
            field.map_or(uniform, |e| e[i][j])
        }))
    }

    fn set_viscosity_field(&mut self, field: Option<(&[f64], &[f64])>) -> Result<(), SimError> {
        let Some((eta, temp)) = field else {
            self.ws.clear_temperature_field();
            return Ok(());
        };
        let (e, t) = super::node_grids::<NX, NY>(&format!("film {}", self.name), eta, temp)?;
        self.ws.set_viscosity_field(&e, &t).map_err(|err| {
            SimError::Numerics(format!("film {}: viscosity field: {err}", self.name))
        })
    }

    fn set_clearance_change(&mut self, change: f64) -> Result<(), SimError> {
        let old = self.journal.clearance_change();
        self.journal
            .set_clearance_change(change)
            .map_err(|e| SimError::config(format!("film {}", self.name), e.to_string()))?;
        self.journal.carry_history(&mut self.state, old);
        self.journal.carry_history(&mut self.accepted, old);
        // The storage error's oldest content is of the old gap too: carried at the last
        // accepted pose (its own is not kept; the clearance change is uniform, so the factor
        // differs by the motion between them, a second-order term of a small change).
        let pose = self.accepted.pose_prev;
        self.journal.carry_content(&mut self.earlier, &pose, old);
        Ok(())
    }
}

/// The film's load in the journal's generalised coordinates: forces (F_X, F_Y) and the
/// moments conjugate to the slopes, `∬y dF_X = M_Y`, `∬y dF_Y = −M_X`.
fn load_of(out: &FilmOutput<f64>) -> FilmLoad {
    FilmLoad {
        force: [out.force[0], out.force[1], out.moment[1], -out.moment[0]],
        fraction_min: out.fraction_min,
        fraction_min_interior: out.fraction_min_interior,
        h_min: out.h_min,
        p_max: out.p_max,
        torque_journal: out.torque_journal,
        torque_bushing: out.torque_bushing,
        power_loss: out.power_loss,
        flows: whirl_kernel::FilmFlows::of(out),
        side_flow: out.side_flow,
        supply_flow: out.supply_flow,
        channel_flow: out.channel_flow,
        channel_flows: out.channel_flows,
        storage_flow: out.storage_flow,
        mass_balance_error: out.mass_balance_error,
        iterations: out.info.iterations,
        unsettled_edges: out.info.unsettled_edges,
        ..FilmLoad::default()
    }
}

/// Builds the film of `spec` at the grid `(nx, ny)` with the configured model.
pub fn build_film(
    spec: &FilmSpec<'_>,
    grid: (usize, usize),
    name: &str,
    prefix: &str,
) -> Result<Box<dyn FilmBearing>, SimError> {
    fn make<C: Cavitation<f64> + Send + Sync + Copy + 'static, const NX: usize, const NY: usize>(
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
            last: None,
            scheme: TimeScheme::Split,
            earlier: Box::new([[0.0; NY]; NX]),
            earlier_dt: None,
            temperature: spec.fluid.temperature,
            name: name.to_string(),
        }))
    }
    struct Make<'s, 'a, const NX: usize, const NY: usize> {
        spec: &'s FilmSpec<'a>,
        name: &'s str,
        prefix: &'s str,
    }
    impl<const NX: usize, const NY: usize> WithCavitation for Make<'_, '_, NX, NY> {
        type Output = Box<dyn FilmBearing>;
        fn with<C: Cavitation<f64> + Send + Sync + Copy + 'static>(
            self,
            model: C,
        ) -> Result<Self::Output, SimError> {
            make::<C, NX, NY>(self.spec, model, self.name, self.prefix)
        }
    }
    fn with_grid<const NX: usize, const NY: usize>(
        spec: &FilmSpec<'_>,
        name: &str,
        prefix: &str,
    ) -> Result<Box<dyn FilmBearing>, SimError> {
        let m = Make::<NX, NY> { spec, name, prefix };
        with_cavitation(spec.cavitation, spec.ambient_pressure, prefix, m)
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
