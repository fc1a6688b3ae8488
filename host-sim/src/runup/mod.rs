//! Nonlinear run-up: a rotor accelerating through its speed range on oil films solved at
//! every step (physics notes §7).
//!
//! # Model
//!
//! `M z̈ + (C + Ω G) ż + (K + Ω̇ K_a) z = f_unbalance(φ, Ω, Ω̇) + f_gravity + Σ f_film(z, ż)`
//! in Craig-Bampton coordinates `z` ([`ReducedRotor`]) with the film and record nodes kept
//! physical, so a film's journal pose is read straight from `z`. Films are kernel journal
//! films between a rotor node and the fixed housing; the journal pose is
//! `(e_X, e_Y, g_X, g_Y) = (x, y, θ_y, −θ_x)` of the node (the rotor's slope convention), and
//! the film's generalised forces map back as `f_x = F_X`, `f_y = F_Y`, `f_θx = −∬y dF_Y`,
//! `f_θy = ∬y dF_X`.
//!
//! Floating rings ([`crate::ring`]) are bodies of their own: two translations `(x_r, y_r)`
//! appended to `z` (mass m_r, gravity), and for a full-floating ring a spin angle whose rate
//! is the ring speed (inertia J_r, driven by the films' torques). A film couples any two
//! bodies by their relative kinematics: the inner film's pose is shaft minus ring, the outer
//! film's the ring's; each film's force acts on its journal body and, reversed, on its bore
//! body. Films of a ring also carry the contact law of [`crate::ring::Contact`].
//!
//! # Integration
//!
//! Trapezoidal rule (Newmark average acceleration: implicit, A-stable, second order — the
//! method of MATLAB's `ode23t` used by the seed) with adaptive steps. Each step solves for the
//! end acceleration by Newton with the iteration matrix
//! `M + h/2 (C + Ω G + C_f) + h²/4 (K + Ω̇ K_a + K_f)`, where `K_f`, `C_f` are the films'
//! linearised coefficients at the predictor (kernel sensitivity solves, refreshed every step).
//! Local error: the difference of corrector and second-order Taylor predictor divided by 3
//! (Milne's device for this pair), measured on the film and record nodes' displacements and
//! scaled by the smallest clearance: `err = max |Δ|/3 / (atol c + rtol |x|)`. Steps with
//! `err > 1` are rejected; the next step is `h · clamp(0.8 err^(−1/3), 0.3, 1.5)`. The films'
//! lubricant history is advanced on accepted steps only.
//!
//! # Speed
//!
//! Linear ramp `Ω(t) = Ω₀ + (Ω₁ − Ω₀) t/T`; spin angle `φ = Ω₀ t + ½ Ω̇ t²` exactly.

mod config;
mod film;

pub use config::{
    AxialLoadConfig, FilmConfig, IntegrationConfig, OutputConfig, RunUpCase, SpeedConfig,
};
pub use film::{FilmBearing, FilmLoad, FilmMotion, Linearise, build_film};

use crate::SimError;
use crate::bearing::FilmSpec;
use crate::ring::{Contact, RingKind, build_ring, illinois, ring_on_outer_film};
use crate::rotor::faer::Mat;
use crate::rotor::faer::linalg::solvers::Solve;
use crate::rotor::{NodeId, ReducedRotor, Rotor, RotorConfig};

/// Rotor-node DOF order `(x, y, θx, θy)` → film coordinate `(e_X, e_Y, g_X, g_Y)`: the node
/// DOF index of each film coordinate and its sign.
/// The step's Newton iteration stops when its last displacement correction on the film nodes
/// is below this fraction of the absolute error tolerance `atol·c`: the iteration error is
/// then two orders below the local truncation error the step is accepted with.
const NEWTON_FRACTION: f64 = 1e-2;

/// Re-evaluations of the films' frequency-dependent coefficients at the least damped mode's
/// frequency in a stability analysis with lubricant history.
const DYNAMIC_FREQUENCY_SWEEPS: usize = 8;
/// ... until that frequency moves by less than this fraction.
const DYNAMIC_FREQUENCY_TOL: f64 = 1e-6;

/// Alternations of joint equilibrium and ring-speed torque balance (full-floating rings).
const RING_SPEED_SWEEPS: usize = 20;
/// ... until the ring speeds change by less than this fraction.
const RING_SPEED_TOL: f64 = 1e-9;

/// Corrector iterations of one step before it is rejected.
const NEWTON_ITERATIONS: usize = 8;
/// A correction larger than this fraction of the previous one makes the next iteration
/// re-linearise the films at the iterate (modified Newton → Newton).
const NEWTON_SLOW_CONTRACTION: f64 = 0.2;

const FILM_MAP: [(usize, f64); 4] = [(0, 1.0), (1, 1.0), (3, 1.0), (2, -1.0)];

/// Speed profile: piecewise linear Ω(t) through points (a ramp has two).
#[derive(Clone, Debug)]
pub struct SpeedProfile {
    /// (t s, Ω rad/s), times increasing from 0.
    points: Vec<(f64, f64)>,
}

impl SpeedProfile {
    /// A linear ramp from `start` to `end` (rad/s) over `duration` (s).
    pub fn ramp(start: f64, end: f64, duration: f64) -> Self {
        Self {
            points: vec![(0.0, start), (duration, end)],
        }
    }
    /// Through `points` (t s, Ω rad/s), times increasing from 0 (validated by the case).
    pub fn table(points: Vec<(f64, f64)>) -> Self {
        Self { points }
    }
    /// Segment index of time t (the segment starting at or before t; the last one beyond).
    fn segment(&self, t: f64) -> usize {
        let n = self.points.len();
        match self.points.iter().rposition(|p| p.0 <= t) {
            Some(i) => i.min(n - 2),
            None => 0,
        }
    }
    /// Ω(t), rad/s.
    pub fn speed(&self, t: f64) -> f64 {
        let i = self.segment(t);
        let (t0, w0) = self.points[i];
        w0 + self.slope(i) * (t - t0)
    }
    fn slope(&self, i: usize) -> f64 {
        let ((t0, w0), (t1, w1)) = (self.points[i], self.points[i + 1]);
        (w1 - w0) / (t1 - t0)
    }
    /// Ω̇ at time t, rad/s² (of the segment starting at or before t).
    pub fn acceleration(&self, t: f64) -> f64 {
        self.slope(self.segment(t))
    }
    /// Spin angle φ(t) = ∫₀ᵗ Ω, rad (exact for the piecewise-linear profile).
    pub fn angle(&self, t: f64) -> f64 {
        let i = self.segment(t);
        let mut phi = 0.0;
        for k in 0..i {
            let ((a, wa), (b, wb)) = (self.points[k], self.points[k + 1]);
            phi += 0.5 * (wa + wb) * (b - a);
        }
        let (t0, w0) = self.points[i];
        let d = t - t0;
        phi + w0 * d + 0.5 * self.slope(i) * d * d
    }
    /// Speed at t = 0, rad/s.
    pub fn start(&self) -> f64 {
        self.points[0].1
    }
    /// Largest speed, rad/s.
    pub fn max(&self) -> f64 {
        self.points.iter().map(|p| p.1).fold(f64::MIN, f64::max)
    }
    /// End time, s.
    pub fn duration(&self) -> f64 {
        self.points[self.points.len() - 1].0
    }
    /// The first breakpoint after t, s (the end if none).
    pub fn next_break(&self, t: f64) -> f64 {
        self.points
            .iter()
            .map(|p| p.0)
            .find(|&b| b > t * (1.0 + 1e-12) + 1e-15)
            .unwrap_or_else(|| self.duration())
    }
}

/// How one surface of a film spins.
#[derive(Clone, Copy, Debug)]
enum Spin {
    /// With the shaft: the speed profile Ω(t).
    Shaft,
    /// Not at all (the housing, a semi-floating ring).
    Fixed,
    /// At the rate of this DOF (a full-floating ring's spin angle).
    Dof(usize),
}

/// One film of the model, between a journal body and a bore body.
struct Site {
    name: String,
    /// Film coordinate i = Σ sign·z[dof] over `terms[i]` (journal terms +, bore terms −).
    terms: Vec<Vec<(usize, f64)>>,
    /// Translation DOFs watched by the error control and the Newton iterations.
    watch: Vec<usize>,
    clearance: f64,
    journal_spin: Spin,
    bore_spin: Spin,
    /// Petroff torque slope 2π η R³ B / c, N·m·s (the iteration matrix's ∂T/∂ω only).
    petroff: f64,
    contact: Option<Contact>,
    film: Box<dyn FilmBearing>,
    last: FilmLoad,
    last_contact: [f64; 2],
}

/// A floating ring: DOFs appended to the rotor's reduced coordinates.
#[derive(Clone, Debug)]
struct Ring {
    /// (x_r, y_r) DOFs.
    dofs: [usize; 2],
    /// Spin-angle DOF of a full-floating ring.
    spin: Option<usize>,
    /// Index of its outer film's site.
    outer_site: usize,
    /// Index of its inner film's site.
    inner_site: usize,
    mass: f64,
}

/// Eigen-analysis of the linearised motion about a static equilibrium ([`RunUp::stability`]).
#[derive(Clone, Debug)]
pub struct Stability {
    /// Speed, rev/min.
    pub speed_rpm: f64,
    /// Eigenvalues λ = σ + iω_d (rad/s) with ω_d ≥ 0, least damped (largest σ) first.
    pub eigenvalues: Vec<crate::rotor::faer::c64>,
    /// Film eccentricities |e|/c at the equilibrium, in film order.
    pub eccentricity: Vec<f64>,
}

impl Stability {
    /// Growth rate σ of the least damped mode, 1/s (positive: unstable).
    pub fn growth_rate(&self) -> f64 {
        self.eigenvalues.first().map_or(f64::NEG_INFINITY, |l| l.re)
    }
    /// Damped frequency of the least damped mode, Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.eigenvalues
            .first()
            .map_or(0.0, |l| l.im / core::f64::consts::TAU)
    }
}

/// The linear stability threshold ([`RunUp::stability_threshold`]).
#[derive(Clone, Copy, Debug)]
pub struct Threshold {
    /// Onset speed, rev/min.
    pub speed_rpm: f64,
    /// Frequency of the mode that goes unstable, Hz.
    pub frequency_hz: f64,
}

impl From<Stability> for Threshold {
    fn from(s: Stability) -> Self {
        Self {
            speed_rpm: s.speed_rpm,
            frequency_hz: s.frequency_hz(),
        }
    }
}

/// Counters of a run.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct RunStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
    /// Film solves (each a kernel Newton solve).
    pub film_solves: u64,
    /// Newton iterations of the step equations.
    pub newton_iterations: u64,
    /// Re-linearisations of the films inside a step's Newton iteration.
    pub jacobian_refreshes: u64,
}

/// A state sample handed to observers after every accepted step.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Time, s.
    pub time: f64,
    /// Speed, rev/min.
    pub speed_rpm: f64,
    /// Record node (x, y), m.
    pub record: [f64; 2],
    /// Record node velocity (ẋ, ẏ), m/s.
    pub record_rate: [f64; 2],
    /// Per film: journal (e_X, e_Y) m, ε, F_min, (F_X, F_Y) N.
    pub films: Vec<FilmSample>,
    /// Speed of each floating ring, rev/min (in the order of the films with rings).
    pub ring_speeds_rpm: Vec<f64>,
    /// Axial displacement of the rotor, m.
    pub axial: f64,
}

/// Per-film values of a [`Sample`].
#[derive(Clone, Copy, Debug)]
pub struct FilmSample {
    /// Journal position (e_X, e_Y), m.
    pub position: [f64; 2],
    /// Normalised eccentricity |e|/c.
    pub eccentricity: f64,
    /// Minimum lubricant fraction.
    pub fraction_min: f64,
    /// Film force on the journal, N.
    pub force: [f64; 2],
    /// Minimum film thickness, m.
    pub h_min: f64,
    /// Power dissipated in the film, W.
    pub power_loss: f64,
    /// Contact force on the journal, N (films of floating rings).
    pub contact_force: [f64; 2],
    /// Side leakage, m³/s.
    pub side_flow: f64,
    /// Flow from grooves held at supply pressure, m³/s.
    pub supply_flow: f64,
    /// Flow in through connecting channels, m³/s.
    pub channel_flow: f64,
    /// Rate of change of the film's lubricant volume, m³/s.
    pub storage_flow: f64,
}

/// The run-up: model, state and integrator. The caller owns the loop:
/// `while run.time() < run.end_time() { run.step()?; }`.
pub struct RunUp {
    red: ReducedRotor,
    rotor: Rotor,
    gravity: Vec<f64>,
    /// Mass, stiffness, gyroscopic and acceleration-stiffness matrices of all DOFs (rotor
    /// reduced coordinates, then the rings'), built once.
    m_all: std::sync::Arc<Mat<f64>>,
    k_all: Mat<f64>,
    g_all: Mat<f64>,
    ka_all: Mat<f64>,
    sites: Vec<Site>,
    rings: Vec<Ring>,
    axial_load: Option<AxialLoadConfig>,
    record_rows: [usize; 2],
    speed: SpeedProfile,
    opts: IntegrationConfig,
    c_ref: f64,
    max_step: f64,
    t: f64,
    z: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    h: f64,
    stats: RunStats,
    record_name: String,
    last_reject: Option<String>,
}

fn matvec(m: &Mat<f64>, x: &[f64], out: &mut [f64]) {
    for (r, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (c, xc) in x.iter().enumerate() {
            s += m[(r, c)] * xc;
        }
        *o = s;
    }
}

impl RunUp {
    /// Builds the model from a case and its rotor tables.
    pub fn new(case: &RunUpCase, rotor_cfg: &RotorConfig) -> Result<Self, SimError> {
        let rotor = rotor_cfg.build()?;
        case.validate(rotor.n_nodes())?;
        let record = NodeId(case.output.record_node.unwrap_or(case.film[0].node));
        let mut boundary: Vec<NodeId> = case.film.iter().map(|f| NodeId(f.node)).collect();
        boundary.push(record);
        for b in rotor.bearings() {
            boundary.push(b.node);
        }
        let red = ReducedRotor::craig_bampton(&rotor, &boundary, case.integration.interior_modes)?;
        let n = red.n_reduced();
        let rad = core::f64::consts::TAU / 60.0;
        let speed = SpeedProfile::table(
            case.speed
                .points()
                .iter()
                .map(|p| (p[0], p[1] * rad))
                .collect(),
        );
        let mut sites = Vec::new();
        let mut rings = Vec::new();
        let mut n_all = n;
        for (i, f) in case.film.iter().enumerate() {
            let prefix = format!("film[{i}].");
            let spec = FilmSpec {
                geometry: &f.geometry,
                fluid: &f.fluid,
                cavitation: &f.cavitation,
                ambient_pressure: f.ambient_pressure,
                supply_pressure: f.supply_pressure.unwrap_or(f.ambient_pressure),
                channels: &[],
            };
            let dofs = red.node_dofs(NodeId(f.node)).ok_or_else(|| {
                SimError::config(
                    format!("{prefix}node"),
                    "not a physical node of the reduced model",
                )
            })?;
            let coords = if f.tilt { 4 } else { 2 };
            let shaft_terms: Vec<Vec<(usize, f64)>> = FILM_MAP
                .iter()
                .take(coords)
                .map(|&(d, sign)| vec![(dofs[d], sign)])
                .collect();
            let eta = f.fluid.kernel().viscosity.at(f.fluid.temperature);
            let petroff = |r: f64, b: f64, c: f64| core::f64::consts::TAU * eta * r.powi(3) * b / c;
            let Some(rc) = &f.ring else {
                let film = build_film(&spec, (f.grid.nx, f.grid.ny), &f.name, &prefix)?;
                sites.push(Site {
                    name: f.name.clone(),
                    terms: shaft_terms,
                    watch: vec![dofs[0], dofs[1]],
                    clearance: f.geometry.min_clearance(),
                    journal_spin: Spin::Shaft,
                    bore_spin: Spin::Fixed,
                    petroff: 0.0,
                    contact: None,
                    film,
                    last: FilmLoad::default(),
                    last_contact: [0.0; 2],
                });
                continue;
            };
            let fr = build_ring(&spec, rc, (f.grid.nx, f.grid.ny), &f.name, &prefix)?;
            let ring_dofs = [n_all, n_all + 1];
            n_all += 2;
            let spin = match rc.kind {
                RingKind::SemiFloating => None,
                RingKind::FullFloating => {
                    if rc.polar_inertia.is_none() {
                        return Err(SimError::config(
                            format!("{prefix}ring.polar_inertia"),
                            "a full-floating ring in a run-up needs its polar moment of inertia (kg m^2)",
                        ));
                    }
                    n_all += 1;
                    Some(n_all - 1)
                }
            };
            let ring_spin = spin.map_or(Spin::Fixed, Spin::Dof);
            // Inner film: shaft minus ring (the ring does not tilt).
            let mut inner_terms = shaft_terms;
            inner_terms[0].push((ring_dofs[0], -1.0));
            inner_terms[1].push((ring_dofs[1], -1.0));
            let g = &f.geometry;
            rings.push(Ring {
                dofs: ring_dofs,
                spin,
                inner_site: sites.len(),
                outer_site: sites.len() + 1,
                mass: fr.mass,
            });
            sites.push(Site {
                name: format!("{}_inner", f.name),
                terms: inner_terms,
                watch: vec![dofs[0], dofs[1], ring_dofs[0], ring_dofs[1]],
                clearance: fr.inner_clearance,
                journal_spin: Spin::Shaft,
                bore_spin: ring_spin,
                petroff: petroff(g.radius, g.width, g.clearance),
                contact: Some(fr.contact),
                film: fr.inner,
                last: FilmLoad::default(),
                last_contact: [0.0; 2],
            });
            let o = &rc.outer;
            sites.push(Site {
                name: format!("{}_outer", f.name),
                terms: vec![vec![(ring_dofs[0], 1.0)], vec![(ring_dofs[1], 1.0)]],
                watch: vec![ring_dofs[0], ring_dofs[1]],
                clearance: fr.outer_clearance,
                journal_spin: ring_spin,
                bore_spin: Spin::Fixed,
                petroff: petroff(o.radius, o.width, o.clearance),
                contact: Some(fr.contact),
                film: fr.outer,
                last: FilmLoad::default(),
                last_contact: [0.0; 2],
            });
        }
        let c_ref = sites
            .iter()
            .map(|s| s.clearance)
            .fold(f64::INFINITY, f64::min);
        let rec = red
            .node_dofs(record)
            .ok_or_else(|| SimError::config("output.record_node", "not a physical node"))?;
        let pad = |a: crate::rotor::faer::MatRef<'_, f64>| {
            Mat::from_fn(
                n_all,
                n_all,
                |i, j| if i < n && j < n { a[(i, j)] } else { 0.0 },
            )
        };
        let mut m_all = pad(red.mass());
        let k_all = pad(red.stiffness());
        let g_all = pad(red.gyroscopic());
        let ka_all = pad(red.acceleration_stiffness());
        let mut gravity = red.project(&rotor.gravity_load(case.integration.gravity));
        gravity.resize(n_all, 0.0);
        for (r, f) in rings
            .iter()
            .zip(case.film.iter().filter_map(|f| f.ring.as_ref()))
        {
            m_all[(r.dofs[0], r.dofs[0])] = r.mass;
            m_all[(r.dofs[1], r.dofs[1])] = r.mass;
            gravity[r.dofs[1]] = -r.mass * case.integration.gravity;
            if let Some(d) = r.spin {
                m_all[(d, d)] = f.polar_inertia.unwrap_or(0.0);
            }
        }
        let rev = core::f64::consts::TAU / speed.max();
        let max_step = case.integration.max_step.unwrap_or(rev / 20.0);
        let record_name = case
            .output
            .record_name
            .clone()
            .unwrap_or(format!("node{}", record.0));
        let mut run = Self {
            red,
            rotor,
            gravity,
            m_all: std::sync::Arc::new(m_all),
            k_all,
            g_all,
            ka_all,
            sites,
            rings,
            axial_load: case.axial_load.clone(),
            record_rows: [rec[0], rec[1]],
            speed,
            opts: case.integration.clone(),
            c_ref,
            max_step,
            t: 0.0,
            z: vec![0.0; n_all],
            v: vec![0.0; n_all],
            a: vec![0.0; n_all],
            h: max_step / 10.0,
            stats: RunStats::default(),
            record_name,
            last_reject: None,
        };
        run.static_equilibrium()?;
        run.consistent_acceleration()?;
        Ok(run)
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.t
    }
    /// End of the ramp, s.
    pub fn end_time(&self) -> f64 {
        self.speed.duration()
    }
    /// Counters.
    pub fn stats(&self) -> RunStats {
        self.stats
    }
    /// Speed profile.
    pub fn speed_profile(&self) -> SpeedProfile {
        self.speed.clone()
    }
    /// Names of the films, in order.
    pub fn film_names(&self) -> Vec<String> {
        self.sites.iter().map(|s| s.name.clone()).collect()
    }
    /// Name of the recorded node.
    pub fn record_name(&self) -> &str {
        &self.record_name
    }

    /// The current state as a sample.
    pub fn sample(&self) -> Sample {
        Sample {
            time: self.t,
            speed_rpm: self.speed.speed(self.t) * 60.0 / core::f64::consts::TAU,
            record: [self.z[self.record_rows[0]], self.z[self.record_rows[1]]],
            record_rate: [self.v[self.record_rows[0]], self.v[self.record_rows[1]]],
            films: self
                .sites
                .iter()
                .map(|s| {
                    let m = self.motion(s, &self.z, &self.v, 0.0);
                    let (ex, ey) = (m.pose[0], m.pose[1]);
                    FilmSample {
                        position: [ex, ey],
                        eccentricity: (ex * ex + ey * ey).sqrt() / s.clearance,
                        fraction_min: s.last.fraction_min,
                        force: [s.last.force[0], s.last.force[1]],
                        h_min: s.last.h_min,
                        power_loss: s.last.power_loss,
                        contact_force: s.last_contact,
                        side_flow: s.last.side_flow,
                        supply_flow: s.last.supply_flow,
                        channel_flow: s.last.channel_flow,
                        storage_flow: s.last.storage_flow,
                    }
                })
                .collect(),
            axial: self.z[self.red.axial_index()],
            ring_speeds_rpm: self
                .rings
                .iter()
                .map(|r| {
                    r.spin
                        .map_or(0.0, |d| self.v[d] * 60.0 / core::f64::consts::TAU)
                })
                .collect(),
        }
    }

    /// Stiffness and damping of the linear bearings at speed `omega` (rad/s): their tables
    /// may depend on speed, so they are evaluated at every use.
    fn linear_bearings(&self, omega: f64) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = self.z.len();
        let nr = self.red.n_reduced();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut c = Mat::<f64>::zeros(n, n);
        self.red.add_bearings_into(
            &self.rotor,
            omega,
            k.as_mut().submatrix_mut(0, 0, nr, nr),
            c.as_mut().submatrix_mut(0, 0, nr, nr),
        )?;
        Ok((k, c))
    }

    /// The unbalance load at (φ, Ω, Ω̇) on all DOFs.
    fn unbalance(&self, phi: f64, omega: f64, alpha: f64) -> Vec<f64> {
        let mut full = vec![0.0; self.rotor.n_dof()];
        self.rotor.add_unbalance_load(phi, omega, alpha, &mut full);
        let mut f = self.red.project(&full);
        f.resize(self.z.len(), 0.0);
        f
    }

    /// The speed-dependent axial force at spin `omega` (rad/s), N.
    fn axial_force(&self, omega: f64) -> f64 {
        self.axial_load
            .as_ref()
            .map_or(0.0, |a| a.force(omega * 60.0 / core::f64::consts::TAU))
    }

    /// DOFs without static stiffness that the static problems hold: the rotor's axial DOF
    /// (it floats axially) and the rings' spin angles.
    fn held_dofs(&self) -> Vec<usize> {
        let mut h = vec![self.red.axial_index()];
        h.extend(self.rings.iter().filter_map(|r| r.spin));
        h
    }

    fn motion(&self, site: &Site, z: &[f64], v: &[f64], omega: f64) -> FilmMotion {
        let spin = |s: Spin| match s {
            Spin::Shaft => omega,
            Spin::Fixed => 0.0,
            Spin::Dof(d) => v[d],
        };
        let mut m = FilmMotion {
            omega: spin(site.journal_spin),
            omega_bushing: spin(site.bore_spin),
            ..FilmMotion::default()
        };
        for (i, terms) in site.terms.iter().enumerate() {
            for &(d, sign) in terms {
                m.pose[i] += sign * z[d];
                m.rate[i] += sign * v[d];
            }
        }
        m
    }

    /// Adds site `s`'s film `load` (and its contact at `motion`) into `f` and, with `jac`,
    /// its stiffness and damping into `kf`, `cf`. Returns the contact force.
    fn add_site_load(
        site: &Site,
        motion: &FilmMotion,
        load: &FilmLoad,
        f: &mut [f64],
        jac: Option<(&mut Mat<f64>, &mut Mat<f64>)>,
    ) -> [f64; 2] {
        let contact = site.contact.map(|c| {
            c.load(
                [motion.pose[0], motion.pose[1]],
                [motion.rate[0], motion.rate[1]],
                load.h_min,
            )
        });
        let mut q = load.force;
        if let Some(c) = &contact {
            q[0] += c.force[0];
            q[1] += c.force[1];
        }
        for (i, terms) in site.terms.iter().enumerate() {
            for &(d, sign) in terms {
                f[d] += sign * q[i];
            }
        }
        let spin_dof = |s: Spin| match s {
            Spin::Dof(d) => Some(d),
            _ => None,
        };
        let (sj, sb) = (spin_dof(site.journal_spin), spin_dof(site.bore_spin));
        if let Some(d) = sj {
            f[d] += load.torque_journal;
        }
        if let Some(d) = sb {
            f[d] += load.torque_bushing;
        }
        if let Some((kf, cf)) = jac {
            for (i, ti) in site.terms.iter().enumerate() {
                for (j, tj) in site.terms.iter().enumerate() {
                    let (mut k, mut c) = (load.stiffness[i][j], load.damping[i][j]);
                    if let (Some(cl), true) = (&contact, i < 2 && j < 2) {
                        k += cl.stiffness[i][j];
                        c += cl.damping[i][j];
                    }
                    for &(di, si) in ti {
                        for &(dj, sj) in tj {
                            kf[(di, dj)] += si * sj * k;
                            cf[(di, dj)] += si * sj * c;
                        }
                    }
                }
            }
            // Torques: Petroff slopes ∂T_journal/∂ω_journal = −P, ∂T_journal/∂ω_bore = +P
            // (and alike for the bore): damping entries of the spin DOFs.
            let p = site.petroff;
            for (a, b) in [(sj, sj), (sb, sb)] {
                if let (Some(a), Some(b)) = (a, b) {
                    cf[(a, b)] += p;
                }
            }
            for (a, b) in [(sj, sb), (sb, sj)] {
                if let (Some(a), Some(b)) = (a, b) {
                    cf[(a, b)] -= p;
                }
            }
        }
        contact.map_or([0.0; 2], |c| c.force)
    }

    /// External and film forces at (t, z, v) into `f` (reduced); with `jac`, the film
    /// stiffness and damping are added into `kf`, `cf`.
    fn forces(
        &mut self,
        t: f64,
        z: &[f64],
        v: &[f64],
        dt: Option<f64>,
        f: &mut [f64],
        jac: Option<(&mut Mat<f64>, &mut Mat<f64>)>,
    ) -> Result<(), SimError> {
        let omega = self.speed.speed(t);
        let unb = self.unbalance(self.speed.angle(t), omega, self.speed.acceleration(t));
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.gravity[i] + unb[i];
        }
        f[self.red.axial_index()] += self.axial_force(omega);
        let linearise = jac.is_some();
        let mut jac = jac;
        let (motions, loads) = self.evaluate_films(z, v, omega, dt, linearise)?;
        for ((site, m), load) in self.sites.iter_mut().zip(&motions).zip(loads) {
            let j = jac.as_mut().map(|(k, c)| (&mut **k, &mut **c));
            site.last_contact = Self::add_site_load(site, m, &load, f, j);
            site.last = load;
        }
        Ok(())
    }

    /// Solves every film at (z, v) — in parallel on the machine's cores (the films are
    /// independent given the state) — and returns their motions and loads in site order.
    fn evaluate_films(
        &mut self,
        z: &[f64],
        v: &[f64],
        omega: f64,
        dt: Option<f64>,
        linearise: bool,
    ) -> Result<(Vec<FilmMotion>, Vec<FilmLoad>), SimError> {
        use rayon::prelude::*;
        let motions: Vec<FilmMotion> = self
            .sites
            .iter()
            .map(|s| self.motion(s, z, v, omega))
            .collect();
        let loads = self
            .sites
            .par_iter_mut()
            .zip(motions.par_iter())
            .map(|(site, m)| {
                // A site with translation coordinates only needs half the columns.
                let lin = match (linearise, site.terms.len() > 2) {
                    (false, _) => Linearise::No,
                    (true, false) => Linearise::Translation,
                    (true, true) => Linearise::Full,
                };
                site.film.evaluate(m, dt, lin)
            })
            .collect::<Result<Vec<_>, _>>()?;
        self.stats.film_solves += loads.len() as u64;
        Ok((motions, loads))
    }

    /// Static equilibrium at t = 0 under gravity (and no unbalance motion).
    fn static_equilibrium(&mut self) -> Result<(), SimError> {
        let omega = self.speed.speed(0.0);
        self.equilibrium_at(omega).map(|_| ())
    }

    /// Static equilibrium under gravity at the constant speed `omega` (rad/s), unbalance
    /// excluded: Newton on z with the film stiffness, journal steps limited to a fifth of the
    /// clearance. Leaves the state at the equilibrium (zero velocity and acceleration, rings
    /// spinning at their torque balance) and returns the films' stiffness and damping there.
    ///
    /// With floating rings, three stages: the rotor with the rings held where they are; each
    /// ring put in equilibrium on its outer film (and contact) under the inner film's push,
    /// its speed from the torque balance if it floats fully, the journal moved with it; then
    /// all DOFs together. (A semi-floating ring's outer film has no static stiffness, so the
    /// joint Newton needs a start in contact.)
    fn equilibrium_at(&mut self, omega: f64) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        self.a.fill(0.0);
        let spins: Vec<(usize, f64)> = self
            .rings
            .iter()
            .filter_map(|r| r.spin.map(|d| (d, self.v[d])))
            .collect();
        self.v.fill(0.0);
        for (d, w) in spins {
            self.v[d] = w;
        }
        if !self.rings.is_empty() {
            let ring_dofs: Vec<usize> = self.rings.iter().flat_map(|r| r.dofs).collect();
            self.newton_equilibrium(omega, &ring_dofs)?;
            self.place_rings(omega)?;
        }
        let mut result = self.newton_equilibrium(omega, &[])?;
        // Full-floating rings: the torque balance at the joint equilibrium's positions moves
        // the ring speeds, which moves the positions: alternate to a fixed point.
        for _ in 0..RING_SPEED_SWEEPS {
            if self.rebalance_ring_speeds(omega)? < RING_SPEED_TOL {
                break;
            }
            result = self.newton_equilibrium(omega, &[])?;
        }
        Ok(result)
    }

    /// Sets each full-floating ring's speed to the torque balance of its films at the
    /// current positions; returns the largest relative change.
    fn rebalance_ring_speeds(&mut self, omega: f64) -> Result<f64, SimError> {
        let mut change: f64 = 0.0;
        for r in 0..self.rings.len() {
            let ring = self.rings[r].clone();
            let Some(spin) = ring.spin else { continue };
            let zero = vec![0.0; self.z.len()];
            let mi = self.motion(&self.sites[ring.inner_site], &self.z, &zero, omega);
            let mo = self.motion(&self.sites[ring.outer_site], &self.z, &zero, omega);
            let name = self.sites[ring.inner_site].name.clone();
            let ratio = illinois(
                |ratio| {
                    let w = ratio * omega;
                    let (mut a, mut b) = (mi, mo);
                    a.omega_bushing = w;
                    b.omega = w;
                    let ti = self.sites[ring.inner_site]
                        .film
                        .evaluate(&a, None, Linearise::No)?;
                    let to = self.sites[ring.outer_site]
                        .film
                        .evaluate(&b, None, Linearise::No)?;
                    self.sites[ring.inner_site].film.reject();
                    self.sites[ring.outer_site].film.reject();
                    Ok(ti.torque_bushing + to.torque_journal)
                },
                &name,
            )?;
            let w = ratio * omega;
            change = change.max((w - self.v[spin]).abs() / w.abs().max(1e-300));
            self.v[spin] = w;
        }
        Ok(change)
    }

    /// Stage 2 of [`Self::equilibrium_at`]: each ring on its outer film.
    fn place_rings(&mut self, omega: f64) -> Result<(), SimError> {
        for r in 0..self.rings.len() {
            let ring = self.rings[r].clone();
            let (is, os) = (ring.inner_site, ring.outer_site);
            let weight = [self.gravity[ring.dofs[0]], self.gravity[ring.dofs[1]]];
            let zero = vec![0.0; self.z.len()];
            let inner_motion = self.motion(&self.sites[is], &self.z, &zero, omega);
            // Push of the inner film (and its contact) on the ring at ring speed `w`, and the
            // outer film's equilibrium under it.
            let at_speed = |run: &mut Self, w: f64| -> Result<(f64, [f64; 2]), SimError> {
                let mut m = inner_motion;
                m.omega_bushing = w;
                let site = &mut run.sites[is];
                let l = site.film.evaluate(&m, None, Linearise::No)?;
                site.film.reject();
                let c = site.contact.map_or([0.0; 2], |c| {
                    c.load([m.pose[0], m.pose[1]], [0.0; 2], l.h_min).force
                });
                let site = &mut run.sites[os];
                let contact = site.contact.unwrap_or(Contact {
                    onset_film: 0.0,
                    stiffness: 0.0,
                    damping: 0.0,
                });
                let eq = ring_on_outer_film(
                    site.film.as_mut(),
                    &contact,
                    site.clearance,
                    [l.force[0], l.force[1]],
                    c,
                    weight,
                    w,
                )?;
                Ok((l.torque_bushing + eq.load.torque_journal, eq.position))
            };
            let (w, pos) = match ring.spin {
                None => (0.0, at_speed(self, 0.0)?.1),
                Some(_) => {
                    let name = self.sites[is].name.clone();
                    let mut pos = [0.0; 2];
                    let ratio = illinois(
                        |ratio| {
                            let (t, p) = at_speed(self, ratio * omega)?;
                            pos = p;
                            Ok(t)
                        },
                        &name,
                    )?;
                    (ratio * omega, pos)
                }
            };
            if let Some(d) = ring.spin {
                self.v[d] = w;
            }
            // Move the ring and, by as much, the journal (the inner film's first terms are
            // the journal's translation DOFs): the inner film's pose is kept.
            for (k, &p) in pos.iter().enumerate() {
                let delta = p - self.z[ring.dofs[k]];
                self.z[ring.dofs[k]] = p;
                let (shaft, _) = self.sites[is].terms[k][0];
                self.z[shaft] += delta;
            }
        }
        Ok(())
    }

    /// Newton on the static equilibrium with the DOFs `held` (and [`Self::held_dofs`]) kept
    /// at their values.
    fn newton_equilibrium(
        &mut self,
        omega: f64,
        held: &[usize],
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = self.z.len();
        let (k_lin, _) = self.linear_bearings(omega)?;
        let ktot = &self.k_all + &k_lin;
        let v0 = self.v.clone();
        let ax = self.red.axial_index();
        let mut hold = self.held_dofs();
        if ktot[(ax, ax)] > 0.0 {
            // An axial support (thrust bearing) carries the axial load: solve the axial DOF.
            hold.retain(|&d| d != ax);
        }
        hold.extend_from_slice(held);
        for it in 0..60 {
            let mut f = self.gravity.clone();
            f[ax] += self.axial_force(omega);
            let mut kf = Mat::<f64>::zeros(n, n);
            let mut cf = Mat::<f64>::zeros(n, n);
            let z = self.z.clone();
            let (motions, loads) = self.evaluate_films(&z, &v0, omega, None, true)?;
            for ((site, m), load) in self.sites.iter_mut().zip(&motions).zip(loads) {
                site.last_contact =
                    Self::add_site_load(site, m, &load, &mut f, Some((&mut kf, &mut cf)));
                site.last = load;
            }
            // Residual r = f − (K + K_lin) z; J = K + K_lin + K_f.
            let mut kz = vec![0.0; n];
            matvec(&ktot, &z, &mut kz);
            let r: Vec<f64> = (0..n).map(|i| f[i] - kz[i]).collect();
            let mut j = &ktot + &kf;
            // The axial DOF has no static stiffness (the rotor floats axially) and no static
            // load, nor has a ring's spin angle: hold them (and `held`) instead of solving
            // singular rows.
            for &h in &hold {
                for i in 0..n {
                    j[(h, i)] = 0.0;
                    j[(i, h)] = 0.0;
                }
                j[(h, h)] = 1.0;
            }
            let rhs = Mat::from_fn(n, 1, |i, _| if hold.contains(&i) { 0.0 } else { r[i] });
            let dz = j.partial_piv_lu().solve(&rhs);
            if !dz.col(0).iter().all(|x| x.is_finite()) {
                return Err(SimError::Numerics(
                    "static equilibrium: non-finite update".into(),
                ));
            }
            let mut worst: f64 = 0.0;
            for s in &self.sites {
                for &d in &s.watch {
                    worst = worst.max(dz[(d, 0)].abs() / s.clearance);
                }
            }
            if worst < 1e-9 && it > 0 {
                // Converged: the films were evaluated at the equilibrium itself.
                for s in &mut self.sites {
                    s.film.accept();
                }
                return Ok((kf, cf));
            }
            let scale = if worst > 0.2 { 0.2 / worst } else { 1.0 };
            for i in 0..n {
                self.z[i] += scale * dz[(i, 0)];
            }
        }
        Err(SimError::Numerics(format!(
            "static equilibrium at {:.0} rpm did not converge: raise the speed or check the film loads",
            omega * 60.0 / core::f64::consts::TAU
        )))
    }

    /// Stiffness `K + K_b + K_f` and damping `C_b + Ω G + C_f` (reduced coordinates) of the
    /// motion linearised about the static equilibrium at the constant speed `rpm`; moves the
    /// state to that equilibrium.
    fn linearised_at(&mut self, rpm: f64) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let omega = rpm * core::f64::consts::TAU / 60.0;
        let (kf, cf) = self.equilibrium_at(omega)?;
        self.system_matrices(omega, &kf, &cf)
    }

    /// `K + K_b + K_f` and `C_b + Ω G + C_f` for given film matrices.
    fn system_matrices(
        &self,
        omega: f64,
        kf: &Mat<f64>,
        cf: &Mat<f64>,
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let (kb, cb) = self.linear_bearings(omega)?;
        let k = &self.k_all + &kb + kf;
        let c = &cb + &self.g_all * omega + cf;
        Ok((k, c))
    }

    /// The films' frequency-dependent stiffness and damping at whirl frequency `whirl`
    /// (rad/s) about the current equilibrium (left by [`Self::equilibrium_at`] at spin
    /// `omega`), in the model's coordinates; contacts and torque slopes as in the quasi-static
    /// linearisation.
    fn dynamic_film_matrices(
        &mut self,
        omega: f64,
        whirl: f64,
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = self.z.len();
        let mut kf = Mat::<f64>::zeros(n, n);
        let mut cf = Mat::<f64>::zeros(n, n);
        let mut dummy = vec![0.0; n];
        let (z, v) = (self.z.clone(), self.v.clone());
        for s in 0..self.sites.len() {
            let m = self.motion(&self.sites[s], &z, &v, omega);
            let site = &mut self.sites[s];
            let (k, c) = site.film.dynamic_coefficients(&m, whirl)?;
            let load = FilmLoad {
                stiffness: k,
                damping: c,
                h_min: site.last.h_min,
                ..FilmLoad::default()
            };
            Self::add_site_load(site, &m, &load, &mut dummy, Some((&mut kf, &mut cf)));
        }
        Ok((kf, cf))
    }

    /// Eigenvalues of the free motion with stiffness `k` and damping `c` (the axial DOF and
    /// spin angles left out), upper half-plane, least damped first.
    fn eigenvalues(
        &self,
        k: &Mat<f64>,
        c: &Mat<f64>,
        rpm: f64,
    ) -> Result<Vec<crate::rotor::faer::c64>, SimError> {
        let n = self.z.len();
        let held = self.held_dofs();
        let lat: Vec<usize> = (0..n).filter(|i| !held.contains(i)).collect();
        let nl = lat.len();
        let sub = |a: &Mat<f64>| Mat::from_fn(nl, nl, |i, j| a[(lat[i], lat[j])]);
        let (m, k, c) = (sub(&self.m_all), sub(k), sub(c));
        let lu = m.partial_piv_lu();
        let mk = lu.solve(&k);
        let mc = lu.solve(&c);
        let (a, _) = crate::rotor::modal::state_matrix(&mk, &mc);
        let evd = a.eigenvalues().map_err(|e| {
            SimError::Numerics(format!(
                "stability eigenvalues failed at {rpm:.0} rpm: {e:?}"
            ))
        })?;
        let mut eigenvalues: Vec<_> = evd.into_iter().filter(|l| l.im >= 0.0).collect();
        eigenvalues.sort_by(|a, b| b.re.total_cmp(&a.re));
        Ok(eigenvalues)
    }

    /// Linear stability of the static equilibrium at the constant speed `rpm`: the
    /// eigenvalues of the free motion linearised about it, with the films' stiffness and
    /// damping from the kernel, gyroscopic coupling at that speed and the linear bearings.
    /// This is the classical oil-whip threshold analysis the nonlinear run-up is checked
    /// against. The films are linearised as the run integrates them: quasi-static
    /// coefficients for quasi-static films, frequency-dependent ones (lubricant storage) at
    /// the least damped mode's frequency for films with history (`integration.film_history`).
    ///
    /// Moves the run's state to that equilibrium: use a separate [`RunUp`] for the analysis.
    pub fn stability(&mut self, rpm: f64) -> Result<Stability, SimError> {
        let (k, c) = self.linearised_at(rpm)?;
        let mut eigenvalues = self.eigenvalues(&k, &c, rpm)?;
        if self.opts.film_history {
            // Films with lubricant history: their coefficients depend on the frequency.
            // Evaluate them at the least damped mode's frequency and repeat until that
            // frequency settles (exact at the threshold, where the mode is harmonic).
            let omega = rpm * core::f64::consts::TAU / 60.0;
            for _ in 0..DYNAMIC_FREQUENCY_SWEEPS {
                let whirl = eigenvalues
                    .iter()
                    .find(|l| l.im > 0.0)
                    .map_or(0.5 * omega, |l| l.im);
                let (kf, cf) = self.dynamic_film_matrices(omega, whirl)?;
                let (k, c) = self.system_matrices(omega, &kf, &cf)?;
                eigenvalues = self.eigenvalues(&k, &c, rpm)?;
                let next = eigenvalues
                    .iter()
                    .find(|l| l.im > 0.0)
                    .map_or(whirl, |l| l.im);
                if (next - whirl).abs() <= DYNAMIC_FREQUENCY_TOL * whirl {
                    break;
                }
            }
        }
        let eccentricity = self.sample().films.iter().map(|f| f.eccentricity).collect();
        Ok(Stability {
            speed_rpm: rpm,
            eigenvalues,
            eccentricity,
        })
    }

    /// Linear steady unbalance response at the constant speed `rpm`: the complex amplitudes
    /// (x̂, ŷ) in m of the record node, `x(t) = Re(x̂ e^{iΩt})` with the spin angle φ = Ω t,
    /// from `(K + K_f − Ω² M + iΩ (C + Ω G + C_f)) ẑ = F̂` about the static equilibrium with
    /// the films' linearised coefficients (quasi-static films) or their frequency-dependent
    /// coefficients at the spin frequency (films with history). Moves the run's state to that
    /// equilibrium, as [`RunUp::stability`].
    pub fn unbalance_response(
        &mut self,
        rpm: f64,
    ) -> Result<[crate::rotor::faer::c64; 2], SimError> {
        use crate::rotor::faer::c64;
        let omega = rpm * core::f64::consts::TAU / 60.0;
        let (mut k, mut c) = self.linearised_at(rpm)?;
        if self.opts.film_history {
            // Synchronous excitation: the films' coefficients at the spin frequency.
            let (kf, cf) = self.dynamic_film_matrices(omega, omega)?;
            (k, c) = self.system_matrices(omega, &kf, &cf)?;
        }
        let n = self.z.len();
        let m = &*self.m_all;
        // F̂ = f(φ = 0) − i f(φ = π/2) for f(φ) = Re(F̂ e^{iφ}).
        let (f0, f90) = (
            self.unbalance(0.0, omega, 0.0),
            self.unbalance(core::f64::consts::FRAC_PI_2, omega, 0.0),
        );
        let held = self.held_dofs();
        let a = Mat::<c64>::from_fn(n, n, |i, j| {
            if held.contains(&i) || held.contains(&j) {
                // No axial unbalance load or spin excitation: hold those DOFs.
                return c64::new(if i == j { 1.0 } else { 0.0 }, 0.0);
            }
            c64::new(k[(i, j)] - omega * omega * m[(i, j)], omega * c[(i, j)])
        });
        let rhs = Mat::<c64>::from_fn(n, 1, |i, _| {
            if held.contains(&i) {
                c64::new(0.0, 0.0)
            } else {
                c64::new(f0[i], -f90[i])
            }
        });
        let zh = a.partial_piv_lu().solve(&rhs);
        Ok([zh[(self.record_rows[0], 0)], zh[(self.record_rows[1], 0)]])
    }

    /// Onset speed of instability (rev/min) between `lo_rpm` and `hi_rpm`: the first sign
    /// change of the least damped eigenvalue's real part on a scan of `scan` speeds, refined
    /// by bisection to `tol_rpm`. `None` if the equilibrium is stable over the whole range.
    pub fn stability_threshold(
        &mut self,
        lo_rpm: f64,
        hi_rpm: f64,
        scan: usize,
        tol_rpm: f64,
    ) -> Result<Option<Threshold>, SimError> {
        let scan = scan.max(2);
        let growth = |run: &mut Self, rpm: f64| run.stability(rpm);
        let mut prev = growth(self, lo_rpm)?;
        if prev.growth_rate() >= 0.0 {
            return Ok(Some(Threshold::from(prev)));
        }
        for i in 1..scan {
            let rpm = lo_rpm + (hi_rpm - lo_rpm) * i as f64 / (scan - 1) as f64;
            let cur = growth(self, rpm)?;
            if cur.growth_rate() >= 0.0 {
                let (mut a, mut b) = (prev, cur);
                while b.speed_rpm - a.speed_rpm > tol_rpm {
                    let mid = growth(self, 0.5 * (a.speed_rpm + b.speed_rpm))?;
                    if mid.growth_rate() >= 0.0 {
                        b = mid;
                    } else {
                        a = mid;
                    }
                }
                // Linear interpolation of the growth rate between the bracket ends.
                let (ga, gb) = (a.growth_rate(), b.growth_rate());
                let rpm = a.speed_rpm + (b.speed_rpm - a.speed_rpm) * ga / (ga - gb);
                let mut t = Threshold::from(b);
                t.speed_rpm = rpm;
                return Ok(Some(t));
            }
            prev = cur;
        }
        Ok(None)
    }

    /// Adds `velocity` (ẋ, ẏ in m/s) to the record node: an impulse that starts free motion
    /// from the current state (used to measure the growth or decay of the whirl modes). The
    /// acceleration is made consistent with the new state.
    pub fn kick_record_node(&mut self, velocity: [f64; 2]) -> Result<(), SimError> {
        self.v[self.record_rows[0]] += velocity[0];
        self.v[self.record_rows[1]] += velocity[1];
        self.consistent_acceleration()
    }

    /// Sets the acceleration from the equations of motion at the current (t, z, v), as the
    /// trapezoidal rule needs at its start.
    fn consistent_acceleration(&mut self) -> Result<(), SimError> {
        let n = self.z.len();
        let (t, z, v) = (self.t, self.z.clone(), self.v.clone());
        let omega = self.speed.speed(t);
        let mut f = vec![0.0; n];
        self.forces(t, &z, &v, None, &mut f, None)?;
        for s in &mut self.sites {
            // The evaluation above must not become the films' history.
            s.film.reject();
        }
        let (k_lin, c_lin) = self.linear_bearings(omega)?;
        let damping = &c_lin + &self.g_all * omega;
        let stiffness = &self.k_all + &k_lin + &self.ka_all * self.speed.acceleration(t);
        let mut tmp = vec![0.0; n];
        matvec(&damping, &v, &mut tmp);
        let mut r: Vec<f64> = (0..n).map(|i| f[i] - tmp[i]).collect();
        matvec(&stiffness, &z, &mut tmp);
        for i in 0..n {
            r[i] -= tmp[i];
        }
        let rhs = Mat::from_fn(n, 1, |i, _| r[i]);
        let a = self.m_all.partial_piv_lu().solve(&rhs);
        for i in 0..n {
            self.a[i] = a[(i, 0)];
        }
        Ok(())
    }

    /// Advances one accepted step (rejected attempts are retried with smaller steps).
    pub fn step(&mut self) -> Result<(), SimError> {
        loop {
            let h = self
                .h
                .min(self.max_step)
                .min(self.speed.next_break(self.t) - self.t)
                .max(1e-12);
            match self.attempt(h)? {
                Some(err) => {
                    let grow = if err > 0.0 {
                        (0.8 * err.powf(-1.0 / 3.0)).clamp(0.3, 1.5)
                    } else {
                        2.0
                    };
                    self.h = h * grow;
                    for s in &mut self.sites {
                        s.film.accept();
                    }
                    self.stats.steps += 1;
                    return Ok(());
                }
                None => {
                    self.stats.rejected_steps += 1;
                    for s in &mut self.sites {
                        s.film.reject();
                    }
                    if self.h < 1e-10 {
                        return Err(SimError::Numerics(format!(
                            "step size collapsed below 1e-10 s at t = {:.6} s ({:.0} rpm); last rejection: {}",
                            self.t,
                            self.speed.speed(self.t) * 60.0 / core::f64::consts::TAU,
                            self.last_reject.as_deref().unwrap_or("local error")
                        )));
                    }
                }
            }
        }
    }

    /// Film failures that a smaller step can cure (a predictor or iterate outside the
    /// clearance, a poor warm start) become `Ok(Some(reason))`: the step is rejected. Other
    /// errors pass through.
    fn retry(r: Result<(), SimError>) -> Result<Option<String>, SimError> {
        match r {
            Ok(()) => Ok(None),
            Err(
                e @ SimError::Film {
                    source:
                        whirl_kernel::SolveError::GapClosed { .. }
                        | whirl_kernel::SolveError::NotConverged { .. },
                    ..
                },
            ) => Ok(Some(e.to_string())),
            Err(e) => Err(e),
        }
    }

    /// One trapezoidal step of size h; `Some(err)` if accepted (state advanced), `None` if
    /// rejected (state unchanged, `self.h` reduced).
    fn attempt(&mut self, h: f64) -> Result<Option<f64>, SimError> {
        let n = self.z.len();
        let t1 = self.t + h;
        let omega = self.speed.speed(t1);
        // Steps end at the profile's breakpoints: one acceleration per step.
        let alpha = self.speed.acceleration(0.5 * (self.t + t1));
        let zp: Vec<f64> = (0..n)
            .map(|i| self.z[i] + h * self.v[i] + 0.5 * h * h * self.a[i])
            .collect();
        let vp: Vec<f64> = (0..n).map(|i| self.v[i] + h * self.a[i]).collect();
        let dt = if self.opts.film_history {
            Some(h)
        } else {
            None
        };
        // Film linearisation at the predictor.
        let mut kf = Mat::<f64>::zeros(n, n);
        let mut cf = Mat::<f64>::zeros(n, n);
        let mut f = vec![0.0; n];
        if let Some(r) =
            Self::retry(self.forces(t1, &zp, &vp, dt, &mut f, Some((&mut kf, &mut cf))))?
        {
            self.h = h * 0.25;
            self.last_reject = Some(r);
            return Ok(None);
        }
        // Shared, not borrowed: the corrector loop calls `self.forces`.
        let m_all = std::sync::Arc::clone(&self.m_all);
        let m = &*m_all;
        let (k_lin, c_lin) = self.linear_bearings(omega)?;
        let damping = &c_lin + &self.g_all * omega;
        let stiffness = &self.k_all + &k_lin + &self.ka_all * alpha;
        let iteration_matrix = |kf: &Mat<f64>, cf: &Mat<f64>| {
            (m + (&damping + cf) * (0.5 * h) + (&stiffness + kf) * (0.25 * h * h)).partial_piv_lu()
        };
        let mut lu = iteration_matrix(&kf, &cf);
        let mut a1 = self.a.clone();
        let mut z1 = zp.clone();
        let mut v1 = vp.clone();
        let mut converged = false;
        let mut tmp = vec![0.0; n];
        let mut prev_worst = f64::INFINITY;
        let mut refresh = false;
        for k in 0..NEWTON_ITERATIONS {
            for i in 0..n {
                z1[i] = self.z[i] + h * self.v[i] + 0.25 * h * h * (self.a[i] + a1[i]);
                v1[i] = self.v[i] + 0.5 * h * (self.a[i] + a1[i]);
            }
            if k > 0 {
                let jac = if refresh {
                    kf.fill(0.0);
                    cf.fill(0.0);
                    Some((&mut kf, &mut cf))
                } else {
                    None
                };
                if let Some(r) = Self::retry(self.forces(t1, &z1, &v1, dt, &mut f, jac))? {
                    self.h = h * 0.25;
                    self.last_reject = Some(r);
                    return Ok(None);
                }
                if refresh {
                    lu = iteration_matrix(&kf, &cf);
                    self.stats.jacobian_refreshes += 1;
                    refresh = false;
                }
            }
            // r = f − M a − D v − K z.
            let mut r = f.clone();
            matvec(m, &a1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            matvec(&damping, &v1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            matvec(&stiffness, &z1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            let rhs = Mat::from_fn(n, 1, |i, _| r[i]);
            let da = lu.solve(&rhs);
            self.stats.newton_iterations += 1;
            let mut worst: f64 = 0.0;
            for i in 0..n {
                a1[i] += da[(i, 0)];
            }
            for s in &self.sites {
                for &d in &s.watch {
                    worst = worst.max(0.25 * h * h * da[(d, 0)].abs());
                }
            }
            if !a1.iter().all(|x| x.is_finite()) {
                break;
            }
            if worst <= NEWTON_FRACTION * self.opts.atol * self.c_ref {
                converged = true;
                break;
            }
            // Slow contraction: the films' (or contacts') linearisation at the predictor is
            // too far off (a ring squeezing its film near contact): re-linearise at the
            // iterate for the next correction.
            if worst > NEWTON_SLOW_CONTRACTION * prev_worst {
                refresh = true;
            }
            prev_worst = worst;
        }
        if !converged {
            self.last_reject = Some("the step's Newton iteration did not converge".into());
            self.h = h * 0.25;
            return Ok(None);
        }
        for i in 0..n {
            z1[i] = self.z[i] + h * self.v[i] + 0.25 * h * h * (self.a[i] + a1[i]);
            v1[i] = self.v[i] + 0.5 * h * (self.a[i] + a1[i]);
        }
        // Local error on the film and record nodes.
        let mut err: f64 = 0.0;
        let mut rows: Vec<usize> = self
            .sites
            .iter()
            .flat_map(|s| s.watch.iter().copied())
            .collect();
        rows.extend(self.record_rows);
        for &d in &rows {
            let tol = self.opts.atol * self.c_ref + self.opts.rtol * z1[d].abs();
            err = err.max((z1[d] - zp[d]).abs() / 3.0 / tol);
        }
        if err > 1.0 {
            self.h = h * (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 0.9);
            return Ok(None);
        }
        // The films' last evaluation is at (z1, v1) only after a corrector pass: make it so,
        // so the accepted lubricant history and the recorded film values belong to the step.
        if let Some(r) = Self::retry(self.forces(t1, &z1, &v1, dt, &mut f, None))? {
            self.h = h * 0.25;
            self.last_reject = Some(r);
            return Ok(None);
        }
        self.t = t1;
        self.z = z1;
        self.v = v1;
        self.a = a1;
        Ok(Some(err))
    }
}

#[cfg(test)]
mod tests {
    use super::SpeedProfile;

    /// The spin angle of a piecewise-linear profile against a fine midpoint quadrature of
    /// Ω(t) (exact for linear segments up to rounding: 1e-9 relative), and the speed's
    /// continuity and slopes at the breakpoints.
    #[test]
    fn table_profile_integrates_its_angle_exactly() {
        let p = SpeedProfile::table(vec![
            (0.0, 400.0),
            (1.0, 1000.0),
            (1.5, 1000.0),
            (3.0, 200.0),
        ]);
        let n = 300_000;
        let dt = 3.0 / n as f64;
        let mut phi = 0.0;
        for k in 0..n {
            let t = (k as f64 + 0.5) * dt;
            phi += p.speed(t) * dt;
            if (k + 1) % 50_000 == 0 {
                let t1 = (k + 1) as f64 * dt;
                assert!(
                    (p.angle(t1) - phi).abs() < 1e-9 * phi,
                    "{t1}: {} vs {phi}",
                    p.angle(t1)
                );
            }
        }
        assert_eq!(p.speed(1.0), 1000.0);
        assert_eq!(p.acceleration(0.5), 600.0);
        assert_eq!(p.acceleration(1.2), 0.0);
        assert!((p.acceleration(2.0) + 800.0 / 1.5).abs() < 1e-12);
        assert_eq!(p.next_break(0.2), 1.0);
        assert_eq!(p.next_break(1.0), 1.5);
        assert_eq!(p.next_break(2.9), 3.0);
        assert_eq!((p.start(), p.max(), p.duration()), (400.0, 1000.0, 3.0));
        let r = SpeedProfile::ramp(100.0, 300.0, 2.0);
        assert!((r.angle(2.0) - 400.0).abs() < 1e-12);
    }
}
