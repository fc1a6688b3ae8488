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
//! `f_θy = ∬y dF_X`. The design leaves room for more bodies (floating rings) coupled by films:
//! a film only needs the relative kinematics of its two surfaces.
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

pub use config::{FilmConfig, IntegrationConfig, OutputConfig, RunUpCase, SpeedConfig};
pub use film::{FilmBearing, FilmLoad, FilmMotion, build_film};

use crate::SimError;
use crate::bearing::FilmSpec;
use crate::rotor::faer::Mat;
use crate::rotor::faer::linalg::solvers::Solve;
use crate::rotor::{NodeId, ReducedRotor, Rotor, RotorConfig};

/// Rotor-node DOF order `(x, y, θx, θy)` → film coordinate `(e_X, e_Y, g_X, g_Y)`: the node
/// DOF index of each film coordinate and its sign.
/// The step's Newton iteration stops when its last displacement correction on the film nodes
/// is below this fraction of the absolute error tolerance `atol·c`: the iteration error is
/// then two orders below the local truncation error the step is accepted with.
const NEWTON_FRACTION: f64 = 1e-2;

const FILM_MAP: [(usize, f64); 4] = [(0, 1.0), (1, 1.0), (3, 1.0), (2, -1.0)];

/// Linear speed ramp.
#[derive(Clone, Copy, Debug)]
pub struct SpeedProfile {
    /// Speed at t = 0, rad/s.
    pub start: f64,
    /// Speed at the end, rad/s.
    pub end: f64,
    /// Duration, s.
    pub duration: f64,
}

impl SpeedProfile {
    /// Ω(t), rad/s.
    pub fn speed(&self, t: f64) -> f64 {
        self.start + self.acceleration() * t
    }
    /// Ω̇, rad/s².
    pub fn acceleration(&self) -> f64 {
        (self.end - self.start) / self.duration
    }
    /// Spin angle φ(t), rad.
    pub fn angle(&self, t: f64) -> f64 {
        self.start * t + 0.5 * self.acceleration() * t * t
    }
}

/// One film bearing of the model.
struct Site {
    name: String,
    dofs: [usize; 4],
    /// Film coordinates coupled to the rotor: 4 (translation and tilt) or 2 (self-aligning).
    coords: usize,
    clearance: f64,
    film: Box<dyn FilmBearing>,
    last: FilmLoad,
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
}

/// The run-up: model, state and integrator. The caller owns the loop:
/// `while run.time() < run.end_time() { run.step()?; }`.
pub struct RunUp {
    red: ReducedRotor,
    rotor: Rotor,
    gravity: Vec<f64>,
    sites: Vec<Site>,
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
        let speed = SpeedProfile {
            start: case.speed.min_rpm * core::f64::consts::TAU / 60.0,
            end: case.speed.max_rpm * core::f64::consts::TAU / 60.0,
            duration: case.speed.duration,
        };
        let mut sites = Vec::new();
        for (i, f) in case.film.iter().enumerate() {
            let spec = FilmSpec {
                geometry: &f.geometry,
                fluid: &f.fluid,
                cavitation: &f.cavitation,
                ambient_pressure: f.ambient_pressure,
                supply_pressure: f.supply_pressure.unwrap_or(f.ambient_pressure),
                channels: &[],
            };
            let film = build_film(
                &spec,
                (f.grid.nx, f.grid.ny),
                &f.name,
                &format!("film[{i}]."),
            )?;
            let dofs = red.node_dofs(NodeId(f.node)).ok_or_else(|| {
                SimError::config(
                    format!("film[{i}].node"),
                    "not a physical node of the reduced model",
                )
            })?;
            sites.push(Site {
                name: f.name.clone(),
                dofs,
                coords: if f.tilt { 4 } else { 2 },
                clearance: f.geometry.min_clearance(),
                film,
                last: FilmLoad::default(),
            });
        }
        let c_ref = sites
            .iter()
            .map(|s| s.clearance)
            .fold(f64::INFINITY, f64::min);
        let rec = red
            .node_dofs(record)
            .ok_or_else(|| SimError::config("output.record_node", "not a physical node"))?;
        let gravity = red.project(&rotor.gravity_load(case.integration.gravity));
        let rev = core::f64::consts::TAU / speed.end.max(speed.start);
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
            sites,
            record_rows: [rec[0], rec[1]],
            speed,
            opts: case.integration.clone(),
            c_ref,
            max_step,
            t: 0.0,
            z: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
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
        self.speed.duration
    }
    /// Counters.
    pub fn stats(&self) -> RunStats {
        self.stats
    }
    /// Speed profile.
    pub fn speed_profile(&self) -> SpeedProfile {
        self.speed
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
                    let (ex, ey) = (self.z[s.dofs[0]], self.z[s.dofs[1]]);
                    FilmSample {
                        position: [ex, ey],
                        eccentricity: (ex * ex + ey * ey).sqrt() / s.clearance,
                        fraction_min: s.last.fraction_min,
                        force: [s.last.force[0], s.last.force[1]],
                    }
                })
                .collect(),
        }
    }

    /// Stiffness and damping of the linear bearings at speed `omega` (rad/s): their tables
    /// may depend on speed, so they are evaluated at every use.
    fn linear_bearings(&self, omega: f64) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = self.z.len();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut c = Mat::<f64>::zeros(n, n);
        self.red
            .add_bearings_into(&self.rotor, omega, k.as_mut(), c.as_mut())?;
        Ok((k, c))
    }

    fn motion(&self, site: &Site, z: &[f64], v: &[f64], omega: f64) -> FilmMotion {
        let mut m = FilmMotion {
            omega,
            ..FilmMotion::default()
        };
        for (i, &(d, sign)) in FILM_MAP.iter().take(site.coords).enumerate() {
            m.pose[i] = sign * z[site.dofs[d]];
            m.rate[i] = sign * v[site.dofs[d]];
        }
        m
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
        let mut full = vec![0.0; self.rotor.n_dof()];
        self.rotor.add_unbalance_load(
            self.speed.angle(t),
            omega,
            self.speed.acceleration(),
            &mut full,
        );
        let unb = self.red.project(&full);
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.gravity[i] + unb[i];
        }
        let linearise = jac.is_some();
        let mut jac = jac;
        for s in 0..self.sites.len() {
            let m = self.motion(&self.sites[s], z, v, omega);
            let site = &mut self.sites[s];
            let load = site.film.evaluate(&m, dt, linearise)?;
            self.stats.film_solves += 1;
            for (i, &(d, sign)) in FILM_MAP.iter().take(site.coords).enumerate() {
                f[site.dofs[d]] += sign * load.force[i];
            }
            if let Some((kf, cf)) = jac.as_mut() {
                for (i, &(di, si)) in FILM_MAP.iter().take(site.coords).enumerate() {
                    for (j, &(dj, sj)) in FILM_MAP.iter().take(site.coords).enumerate() {
                        kf[(site.dofs[di], site.dofs[dj])] += si * sj * load.stiffness[i][j];
                        cf[(site.dofs[di], site.dofs[dj])] += si * sj * load.damping[i][j];
                    }
                }
            }
            site.last = load;
        }
        Ok(())
    }

    /// Static equilibrium at t = 0 under gravity (and no unbalance motion).
    fn static_equilibrium(&mut self) -> Result<(), SimError> {
        let omega = self.speed.speed(0.0);
        self.equilibrium_at(omega).map(|_| ())
    }

    /// Static equilibrium under gravity at the constant speed `omega` (rad/s), unbalance
    /// excluded: Newton on z with the film stiffness, journal steps limited to a fifth of the
    /// clearance. Leaves the state at the equilibrium (zero velocity and acceleration) and
    /// returns the films' stiffness and damping there (reduced coordinates).
    fn equilibrium_at(&mut self, omega: f64) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = self.z.len();
        let (k_lin, _) = self.linear_bearings(omega)?;
        let ktot = self.red.stiffness() + &k_lin;
        let zero = vec![0.0; n];
        self.v.fill(0.0);
        self.a.fill(0.0);
        for it in 0..60 {
            let mut f = self.gravity.clone();
            let mut kf = Mat::<f64>::zeros(n, n);
            let mut cf = Mat::<f64>::zeros(n, n);
            let z = self.z.clone();
            for s in 0..self.sites.len() {
                let m = self.motion(&self.sites[s], &z, &zero, omega);
                let site = &mut self.sites[s];
                let load = site.film.evaluate(&m, None, true)?;
                self.stats.film_solves += 1;
                for (i, &(di, si)) in FILM_MAP.iter().take(site.coords).enumerate() {
                    f[site.dofs[di]] += si * load.force[i];
                    for (j, &(dj, sj)) in FILM_MAP.iter().take(site.coords).enumerate() {
                        kf[(site.dofs[di], site.dofs[dj])] += si * sj * load.stiffness[i][j];
                        cf[(site.dofs[di], site.dofs[dj])] += si * sj * load.damping[i][j];
                    }
                }
                site.last = load;
            }
            // Residual r = f − (K + K_lin) z; J = K + K_lin + K_f.
            let mut kz = vec![0.0; n];
            matvec(&ktot, &z, &mut kz);
            let r: Vec<f64> = (0..n).map(|i| f[i] - kz[i]).collect();
            let mut j = &ktot + &kf;
            // The axial DOF has no static stiffness (the rotor floats axially) and no static
            // load: hold it at zero instead of solving a singular row.
            let ax = self.red.axial_index();
            for i in 0..n {
                j[(ax, i)] = 0.0;
                j[(i, ax)] = 0.0;
            }
            j[(ax, ax)] = 1.0;
            let rhs = Mat::from_fn(n, 1, |i, _| if i == ax { 0.0 } else { r[i] });
            let dz = j.partial_piv_lu().solve(&rhs);
            if !dz.col(0).iter().all(|x| x.is_finite()) {
                return Err(SimError::Numerics(
                    "static equilibrium: non-finite update".into(),
                ));
            }
            let mut worst: f64 = 0.0;
            for s in &self.sites {
                for &d in &s.dofs[..2] {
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
        let (kb, cb) = self.linear_bearings(omega)?;
        let k = self.red.stiffness() + &kb + &kf;
        let c = &cb + self.red.gyroscopic() * omega + &cf;
        Ok((k, c))
    }

    /// Linear stability of the static equilibrium at the constant speed `rpm`: the
    /// eigenvalues of the free motion linearised about it, with the films' stiffness and
    /// damping from the kernel (quasi-static films), gyroscopic coupling at that speed and the
    /// linear bearings. This is the classical oil-whip threshold analysis the nonlinear run-up
    /// is checked against.
    ///
    /// Moves the run's state to that equilibrium: use a separate [`RunUp`] for the analysis.
    pub fn stability(&mut self, rpm: f64) -> Result<Stability, SimError> {
        let (k, c) = self.linearised_at(rpm)?;
        let n = self.z.len();
        // The axial DOF is unsupported (a rigid-body pair of zero roots) and uncoupled from
        // the lateral motion: leave it out.
        let ax = self.red.axial_index();
        let lat: Vec<usize> = (0..n).filter(|&i| i != ax).collect();
        let nl = lat.len();
        let sub = |a: &Mat<f64>| Mat::from_fn(nl, nl, |i, j| a[(lat[i], lat[j])]);
        let (m, k, c) = (sub(&self.red.mass().to_owned()), sub(&k), sub(&c));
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
    /// the films' linearised coefficients (quasi-static). Moves the run's state to that
    /// equilibrium, as [`RunUp::stability`].
    pub fn unbalance_response(
        &mut self,
        rpm: f64,
    ) -> Result<[crate::rotor::faer::c64; 2], SimError> {
        use crate::rotor::faer::c64;
        let omega = rpm * core::f64::consts::TAU / 60.0;
        let (k, c) = self.linearised_at(rpm)?;
        let n = self.z.len();
        let m = self.red.mass();
        // F̂ = f(φ = 0) − i f(φ = π/2) for f(φ) = Re(F̂ e^{iφ}).
        let load = |phi: f64| {
            let mut full = vec![0.0; self.rotor.n_dof()];
            self.rotor.add_unbalance_load(phi, omega, 0.0, &mut full);
            self.red.project(&full)
        };
        let (f0, f90) = (load(0.0), load(core::f64::consts::FRAC_PI_2));
        let ax = self.red.axial_index();
        let a = Mat::<c64>::from_fn(n, n, |i, j| {
            if i == ax || j == ax {
                // No axial unbalance load: hold the free axial DOF at zero.
                return c64::new(if i == j { 1.0 } else { 0.0 }, 0.0);
            }
            c64::new(k[(i, j)] - omega * omega * m[(i, j)], omega * c[(i, j)])
        });
        let rhs = Mat::<c64>::from_fn(n, 1, |i, _| {
            if i == ax {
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
        let damping = &c_lin + self.red.gyroscopic() * omega;
        let stiffness = self.red.stiffness()
            + &k_lin
            + self.red.acceleration_stiffness() * self.speed.acceleration();
        let mut tmp = vec![0.0; n];
        matvec(&damping, &v, &mut tmp);
        let mut r: Vec<f64> = (0..n).map(|i| f[i] - tmp[i]).collect();
        matvec(&stiffness, &z, &mut tmp);
        for i in 0..n {
            r[i] -= tmp[i];
        }
        let rhs = Mat::from_fn(n, 1, |i, _| r[i]);
        let a = self.red.mass().to_owned().partial_piv_lu().solve(&rhs);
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
                .min(self.end_time() - self.t)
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
        let alpha = self.speed.acceleration();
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
        let m = self.red.mass().to_owned();
        let (k_lin, c_lin) = self.linear_bearings(omega)?;
        let damping = &c_lin + self.red.gyroscopic() * omega;
        let stiffness = self.red.stiffness() + &k_lin + self.red.acceleration_stiffness() * alpha;
        let iter = &m + (&damping + &cf) * (0.5 * h) + (&stiffness + &kf) * (0.25 * h * h);
        let lu = iter.partial_piv_lu();
        let mut a1 = self.a.clone();
        let mut z1 = zp.clone();
        let mut v1 = vp.clone();
        let mut converged = false;
        let mut tmp = vec![0.0; n];
        for k in 0..6 {
            for i in 0..n {
                z1[i] = self.z[i] + h * self.v[i] + 0.25 * h * h * (self.a[i] + a1[i]);
                v1[i] = self.v[i] + 0.5 * h * (self.a[i] + a1[i]);
            }
            if k > 0
                && let Some(r) = Self::retry(self.forces(t1, &z1, &v1, dt, &mut f, None))?
            {
                self.h = h * 0.25;
                self.last_reject = Some(r);
                return Ok(None);
            }
            // r = f − M a − D v − K z.
            let mut r = f.clone();
            matvec(&m, &a1, &mut tmp);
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
                for &d in &s.dofs[..2] {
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
            .flat_map(|s| [s.dofs[0], s.dofs[1]])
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
