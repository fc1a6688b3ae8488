//! The run-up's 3-D thermal state (`[thermal] model = "adiabatic"` or `"3d"`): each journal
//! film, each floating ring (its two films, the ring; a full-floating ring's shell one cell
//! around, as it spins) and each thrust face without a
//! temperature table (one pad pitch between the runner and the pads' ring, the pads' mean
//! flow: [`crate::film::ThrustBearing::flow_field`]) is one conjugate energy system
//! ([`crate::thermal::energy`]), solved on the thermal step from the step's time-mean flow
//! fields; the films take the layers' viscosities back as node fields.
//!
//! # Update
//!
//! Over a thermal step the films' flow fields ([`FilmBearing::flow_field`] after every
//! accepted step) are averaged in time, each face's flows, each node's dissipation (the mean
//! of the products, so the heat is the friction power the rotor felt) and storage: the mean
//! of fields that each conserve mass conserves it too. At the update the system is solved
//! once for these flows with the dissipation following the solved temperatures
//! ([`JournalModel::solve_released`]): each cell's heat scaled by `η(T)/η(T_run)`, `T_run` the
//! cell's mean temperature over the step the flows were run at (the ramp's midpoint),
//! linearised at the last update's temperatures and implicit in the system. One update is
//! then a Newton step of the balance at the step's motion, and successive updates continue
//! the iteration while the motion changes slowly; a lagged dissipation (the heat of the
//! old viscosity) overshoots once `β ΔT > 1` (`β = −d ln η/dT`) and oscillates from update
//! to update, the lumped model's reason for its inner iteration ([`super::thermal`]).
//!
//! The new node fields (the layers' viscosities averaged across the gap, and their mean
//! temperatures) and hot clearances (from the solids' mean surface temperatures) are the
//! targets the films ramp to, linearly over the next thermal step, as the lumped model's
//! temperatures do. The shaft's ends and the housing's outside are held at the speed
//! tables' temperatures at the update's speed (absent tables: adiabatic); a thrust face's
//! runner is held at the shaft's, the back of its pads' ring at the housing's.
//!
//! At the start the systems are iterated with the static equilibrium to their fixed point.

use crate::SimError;
use crate::config::{RunUpCase, SolidsConfig, ThermalModel};
use crate::film::FilmBearing;
use crate::thermal::ClearanceLaw;
use crate::thermal::energy::{Energy, EnergySolver, FlowField, JournalModel, Oil, RingModel, Side};

/// A film's node fields for the kernel: viscosity (Pa s) and temperature (K), row-major.
pub(super) type NodeField = (Vec<f64>, Vec<f64>);

/// What an update sets for one film.
#[derive(Clone, Debug)]
pub(super) struct Target {
    /// The film's site.
    pub site: usize,
    /// Area-weighted mean oil temperature, K (the film's reported temperature).
    pub temperature: f64,
    /// Hot clearance change, m.
    pub clearance: f64,
    /// The node fields.
    pub field: NodeField,
    /// Mean surface temperatures of its journal and bore, K.
    pub solids: [f64; 2],
}

/// The films that share one energy system.
#[derive(Clone, Debug)]
enum Films3d {
    /// A film between the shaft and the housing: its site and clearance law.
    Journal(usize, Option<ClearanceLaw>),
    /// A floating ring: its inner and outer films' sites and clearance laws, and whether it
    /// spins (full-floating: its shell one cell around, the films' time-mean flows carrying
    /// the ring's surface speeds).
    Ring([usize; 2], [Option<ClearanceLaw>; 2], bool),
    /// A thrust face without a temperature table between the runner and the pads: its site
    /// and the pads' radial width (m). Its gap is the runner's axial position: no clearance
    /// law.
    Thrust(usize, f64),
}

/// One energy system of a run-up.
#[derive(Clone, Debug)]
pub(super) struct Group3d {
    films: Films3d,
    model: ThermalModel,
    solids: SolidsConfig,
    layers: usize,
    oil: Oil,
    supply: f64,
    carry_over: f64,
    /// Journal radius and clearance (m) of the (inner) film.
    inner: (f64, f64),
    /// A ring's outer radius and outer clearance, m.
    outer: (f64, f64),
}

/// A group's working data.
#[derive(Clone, Debug, Default)]
pub(super) struct GroupRun {
    solver: EnergySolver,
    /// Every unknown's temperature at the last update, K (empty before the first).
    last: Vec<f64>,
    /// At the update before it, K: the films ran on the ramp between the two.
    before: Vec<f64>,
    /// Krylov iterations of the group's solves so far.
    pub(super) iterations: u64,
}

impl GroupRun {
    /// The films reached the last update's state (at the start, where each sweep applies it
    /// in full).
    pub(super) fn settle(&mut self) {
        self.before.clone_from(&self.last);
    }

    /// The solve's starting temperatures and the cells' temperatures the flows released
    /// their heat at (K, the layout of `start`, the model's starting vector): the last
    /// update's, and the ramp's midpoint between the last two updates (the films ran on it).
    /// The first solve (of the start) begins at `start` and takes the dissipation as the films
    /// released it, at their uniform temperatures: a plain substitution, which the start's
    /// sweeps then continue.
    fn iterate_from(&self, start: Vec<f64>) -> (Vec<f64>, Option<Vec<f64>>) {
        if self.last.len() != start.len() {
            return (start, None);
        }
        let at = if self.before.len() == start.len() {
            self.last
                .iter()
                .zip(&self.before)
                .map(|(a, b)| 0.5 * (a + b))
                .collect()
        } else {
            self.last.clone()
        };
        (self.last.clone(), Some(at))
    }

    /// Preconditioner factorisations of the group's solver so far.
    pub(super) fn factorisations(&self) -> u64 {
        self.solver.factorisations() as u64
    }

    /// The largest change of any temperature between the last two updates, K.
    pub(super) fn change(&self) -> f64 {
        if self.before.len() != self.last.len() {
            return f64::INFINITY;
        }
        self.last
            .iter()
            .zip(&self.before)
            .fold(0.0, |a, (t, b)| a.max((t - b).abs()))
    }
}

impl Group3d {
    /// The 3-D groups of `case` (journal films and rings, in site order), empty unless its
    /// model is a 3-D one.
    pub(super) fn of(case: &RunUpCase) -> Vec<Self> {
        let th = &case.thermal;
        if !th.model.is_3d() {
            return Vec::new();
        }
        let e = th.expansion.as_ref();
        let mut groups = Vec::new();
        let mut site = 0;
        for f in &case.film {
            let g = &f.geometry;
            let films = match &f.ring {
                None => {
                    let law = ClearanceLaw::of(e, g.radius, g.clearance, |e| e.journal, |e| e.bore);
                    site += 1;
                    Films3d::Journal(site - 1, law)
                }
                Some(r) => {
                    let o = &r.outer;
                    let laws = [
                        ClearanceLaw::of(e, g.radius, g.clearance, |e| e.journal, |e| e.ring),
                        ClearanceLaw::of(e, o.radius, o.clearance, |e| e.ring, |e| e.bore),
                    ];
                    site += 2;
                    Films3d::Ring(
                        [site - 2, site - 1],
                        laws,
                        r.kind == crate::config::RingKind::FullFloating,
                    )
                }
            };
            groups.push(Self {
                films,
                model: th.model,
                solids: th.solids.unwrap_or_default(),
                layers: th.layers,
                oil: crate::thermal::oil(&f.fluid),
                supply: th.supply_temperature.unwrap_or(f.fluid.temperature),
                carry_over: th.carry_over,
                inner: (g.radius, g.clearance),
                outer: f
                    .ring
                    .as_ref()
                    .map_or((0.0, 0.0), |r| (r.outer.radius, r.outer.clearance)),
            });
        }
        for t in &case.thrust {
            // A face with a temperature table keeps it (the seed's way for its thrust films).
            if t.temperature_table.is_empty() {
                let g = &t.geometry;
                groups.push(Self {
                    films: Films3d::Thrust(site, g.outer_radius - g.inner_radius),
                    model: th.model,
                    solids: th.solids.unwrap_or_default(),
                    layers: th.layers,
                    oil: crate::thermal::oil(&t.fluid),
                    supply: th.supply_temperature.unwrap_or(t.fluid.temperature),
                    carry_over: th.carry_over,
                    inner: (0.5 * (g.inner_radius + g.outer_radius), t.land_gap),
                    outer: (0.0, 0.0),
                });
            }
            site += 1;
        }
        groups
    }

    /// The sites of the group's films.
    pub(super) fn sites(&self) -> Vec<usize> {
        match &self.films {
            Films3d::Journal(s, _) | Films3d::Thrust(s, _) => vec![*s],
            Films3d::Ring(s, _, _) => s.to_vec(),
        }
    }

    /// Solves the group's system for the flow fields `flows` (by site; the films ran on the
    /// ramp between `run`'s last two updates), the shaft's ends at `shaft` and the housing's
    /// outside at `housing` (K; `None`: adiabatic): the films' targets, and the system's
    /// relative energy-balance error.
    pub(super) fn update(
        &self,
        run: &mut GroupRun,
        flows: &[Option<FlowField>],
        shaft: Option<f64>,
        housing: Option<f64>,
    ) -> Result<(Vec<Target>, f64), SimError> {
        let flow = |s: usize| {
            flows.get(s).and_then(Option::as_ref).ok_or_else(|| {
                SimError::Numerics(format!("3-D thermal update: no flow field of film {s}"))
            })
        };
        let target = |site: usize, e: &Energy, flow: &FlowField, law: &Option<ClearanceLaw>| {
            let (journal, bore) = (e.journal_surface(flow), e.bore_surface(flow));
            Target {
                site,
                temperature: e.mean_oil(flow),
                clearance: law.map_or(0.0, |l| l.change(bore, journal)),
                field: e.kernel_fields(&self.oil),
                solids: [journal, bore],
            }
        };
        let (targets, temperature, error) = match &self.films {
            Films3d::Journal(site, law) => {
                let sides = crate::thermal::journal_sides(
                    self.model,
                    &self.solids,
                    self.inner.0,
                    shaft,
                    housing,
                );
                self.single(run, *site, flow(*site)?, sides, law, &target)?
            }
            // The runner's back at the shaft's table, the pads' ring's at the housing's.
            Films3d::Thrust(site, width) => {
                let sides =
                    crate::thermal::thrust_sides(self.model, &self.solids, *width, shaft, housing);
                self.single(run, *site, flow(*site)?, sides, &None, &target)?
            }
            Films3d::Ring([si, so], [li, lo], spinning) => {
                let model = RingModel {
                    nz: self.layers,
                    oil: self.oil,
                    supply_temperature: self.supply,
                    carry_over: self.carry_over,
                    inner: self.inner,
                    outer: self.outer,
                    spinning: *spinning,
                    solids: crate::thermal::ring_solids(
                        self.model,
                        &self.solids,
                        self.outer.0,
                        shaft,
                        housing,
                    ),
                };
                let (fi, fo) = (flow(*si)?, flow(*so)?);
                let (previous, at) = run.iterate_from(model.start(fi, fo));
                let e = model.solve_released(&mut run.solver, fi, fo, &previous, at.as_deref())?;
                let err = e.ledger.rel_error();
                (
                    vec![target(*si, &e.inner, fi, li), target(*so, &e.outer, fo, lo)],
                    e.inner.temperature,
                    err,
                )
            }
        };
        run.before = std::mem::replace(&mut run.last, temperature);
        run.iterations += run.solver.stats().iterations as u64;
        Ok((targets, error))
    }
}

impl Group3d {
    /// The update of a group of one film between `sides` ([`Group3d::update`]).
    fn single(
        &self,
        run: &mut GroupRun,
        site: usize,
        f: &FlowField,
        (journal, bore): (Side, Side),
        law: &Option<ClearanceLaw>,
        target: &impl Fn(usize, &Energy, &FlowField, &Option<ClearanceLaw>) -> Target,
    ) -> Result<(Vec<Target>, Vec<f64>, f64), SimError> {
        let model = JournalModel {
            nz: self.layers,
            oil: self.oil,
            supply_temperature: self.supply,
            carry_over: self.carry_over,
            radius: self.inner.0,
            clearance: self.inner.1,
            journal,
            bore,
        };
        let (previous, at) = run.iterate_from(model.start(f));
        let e = model.solve_released(&mut run.solver, f, &previous, at.as_deref())?;
        let err = e.ledger.rel_error();
        Ok((vec![target(site, &e, f, law)], e.temperature, err))
    }
}

/// Sets `film`'s node fields to the share `u` in [0, 1] of the way from `from` to `to`.
pub(super) fn apply_field(
    film: &mut dyn FilmBearing,
    from: Option<&NodeField>,
    to: &NodeField,
    u: f64,
) -> Result<(), SimError> {
    let Some(from) = from else {
        return film.set_viscosity_field(Some((&to.0, &to.1)));
    };
    let lerp = |a: &[f64], b: &[f64]| -> Vec<f64> {
        a.iter().zip(b).map(|(a, b)| a + u * (b - a)).collect()
    };
    let eta = lerp(&from.0, &to.0);
    let temp = lerp(&from.1, &to.1);
    film.set_viscosity_field(Some((&eta, &temp)))
}
