//! Linear analyses of the run-up model about a static equilibrium at a constant speed: the
//! eigenvalues of the free motion (oil-whip threshold) and the steady unbalance response.
//! Functions of the model and an operating point; they work on their own copy of the state
//! and the films, so a run in progress is left as it is.

use super::Model;
use super::state::{Films, State};
use crate::SimError;
use crate::rotor::faer::linalg::solvers::Solve;
use crate::rotor::faer::{Mat, c64};
use crate::units::rad_per_s;

/// Re-evaluations of the films' frequency-dependent coefficients at the least damped mode's
/// frequency in a stability analysis with lubricant history.
const DYNAMIC_FREQUENCY_SWEEPS: usize = 8;
/// ... until that frequency moves by less than this fraction.
const DYNAMIC_FREQUENCY_TOL: f64 = 1e-6;

/// Eigen-analysis of the linearised motion about a static equilibrium ([`stability`]).
#[derive(Clone, Debug)]
pub struct Stability {
    /// Speed, rev/min.
    pub speed_rpm: f64,
    /// Eigenvalues λ = σ + iω_d (rad/s) with ω_d ≥ 0, least damped (largest σ) first.
    pub eigenvalues: Vec<c64>,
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

/// The linear stability threshold ([`stability_threshold`]).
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

/// An operating point's working data: a state and its films, moved to each analysed
/// speed's equilibrium (the previous equilibrium is the next one's start).
pub struct OperatingPoint {
    /// State (at the last analysed equilibrium).
    pub state: State,
    /// Films (solved there).
    pub films: Films,
}

impl Model {
    /// Stiffness `K + K_b + K_f` and damping `C_b + Ω G + C_f` (reduced coordinates) of the
    /// motion linearised about the static equilibrium at the constant speed `rpm`; moves the
    /// point to that equilibrium.
    fn linearised_at(
        &self,
        p: &mut OperatingPoint,
        rpm: f64,
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let omega = rad_per_s(rpm);
        let (kf, cf) = self.equilibrium_at(&mut p.state, &mut p.films, omega)?;
        self.system_matrices(omega, &kf, &cf)
    }

    /// The films' frequency-dependent stiffness and damping at whirl frequency `whirl`
    /// (rad/s) about the point's equilibrium (at spin `omega`), in the model's coordinates;
    /// contacts and torque slopes as in the quasi-static linearisation.
    fn dynamic_film_matrices(
        &self,
        p: &mut OperatingPoint,
        omega: f64,
        whirl: f64,
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = p.state.z.len();
        let mut kf = Mat::<f64>::zeros(n, n);
        let mut cf = Mat::<f64>::zeros(n, n);
        let mut dummy = vec![0.0; n];
        for s in 0..self.sites.len() {
            let m = self.motion(s, &p.state.z, &p.state.v, omega);
            let (k, c) = p.films.films[s].dynamic_coefficients(&m, whirl)?;
            let load = crate::film::FilmLoad {
                stiffness: k,
                damping: c,
                h_min: p.films.last[s].h_min,
                ..Default::default()
            };
            self.add_site_load(s, &m, &load, &mut dummy, Some((&mut kf, &mut cf)));
        }
        Ok((kf, cf))
    }

    /// Eigenvalues of the free motion with stiffness `k` and damping `c` (the axial DOF and
    /// spin angles left out), upper half-plane, least damped first.
    fn eigenvalues(&self, k: &Mat<f64>, c: &Mat<f64>, rpm: f64) -> Result<Vec<c64>, SimError> {
        let n = self.n_dof();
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
}

/// Linear stability of the static equilibrium at the constant speed `rpm`: the eigenvalues
/// of the free motion linearised about it, with the films' stiffness and damping from the
/// kernel, gyroscopic coupling at that speed and the linear bearings. This is the classical
/// oil-whip threshold analysis the nonlinear run-up is checked against. The films are
/// linearised as the run integrates them: quasi-static coefficients for quasi-static films,
/// frequency-dependent ones (lubricant storage) at the least damped mode's frequency for
/// films with history (`integration.film_history`). Moves `point` to that equilibrium.
pub fn stability(
    model: &Model,
    point: &mut OperatingPoint,
    rpm: f64,
) -> Result<Stability, SimError> {
    let (k, c) = model.linearised_at(point, rpm)?;
    let mut eigenvalues = model.eigenvalues(&k, &c, rpm)?;
    if model.opts.film_history {
        // Films with lubricant history: their coefficients depend on the frequency.
        // Evaluate them at the least damped mode's frequency and repeat until that
        // frequency settles (exact at the threshold, where the mode is harmonic).
        let omega = rad_per_s(rpm);
        for _ in 0..DYNAMIC_FREQUENCY_SWEEPS {
            let whirl = eigenvalues
                .iter()
                .find(|l| l.im > 0.0)
                .map_or(0.5 * omega, |l| l.im);
            let (kf, cf) = model.dynamic_film_matrices(point, omega, whirl)?;
            let (k, c) = model.system_matrices(omega, &kf, &cf)?;
            eigenvalues = model.eigenvalues(&k, &c, rpm)?;
            let next = eigenvalues
                .iter()
                .find(|l| l.im > 0.0)
                .map_or(whirl, |l| l.im);
            if (next - whirl).abs() <= DYNAMIC_FREQUENCY_TOL * whirl {
                break;
            }
        }
    }
    let eccentricity = model
        .sample(&point.state, &point.films)
        .films
        .iter()
        .map(|f| f.eccentricity)
        .collect();
    Ok(Stability {
        speed_rpm: rpm,
        eigenvalues,
        eccentricity,
    })
}

/// Linear steady unbalance response at the constant speed `rpm`: the complex amplitudes
/// (x̂, ŷ) in m of the record node, `x(t) = Re(x̂ e^{iΩt})` with the spin angle φ = Ω t,
/// from `(K + K_f − Ω² M + iΩ (C + Ω G + C_f)) ẑ = F̂` about the static equilibrium with the
/// films' linearised coefficients (quasi-static films) or their frequency-dependent
/// coefficients at the spin frequency (films with history). Moves `point` to that
/// equilibrium.
pub fn unbalance_response(
    model: &Model,
    point: &mut OperatingPoint,
    rpm: f64,
) -> Result<[c64; 2], SimError> {
    let omega = rad_per_s(rpm);
    let (mut k, mut c) = model.linearised_at(point, rpm)?;
    if model.opts.film_history {
        // Synchronous excitation: the films' coefficients at the spin frequency.
        let (kf, cf) = model.dynamic_film_matrices(point, omega, omega)?;
        (k, c) = model.system_matrices(omega, &kf, &cf)?;
    }
    let n = model.n_dof();
    let m = &model.m_all;
    // F̂ = f(φ = 0) − i f(φ = π/2) for f(φ) = Re(F̂ e^{iφ}).
    let (f0, f90) = (
        model.unbalance(0.0, omega, 0.0),
        model.unbalance(core::f64::consts::FRAC_PI_2, omega, 0.0),
    );
    let held = model.held_dofs();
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
    Ok([zh[(model.record_rows[0], 0)], zh[(model.record_rows[1], 0)]])
}

/// Onset speed of instability (rev/min) between `lo_rpm` and `hi_rpm`: the first sign change
/// of the least damped eigenvalue's real part on a scan of `scan` speeds, refined by
/// bisection to `tol_rpm`. `None` if the equilibrium is stable over the whole range. Each
/// speed's equilibrium starts from the previous one's.
pub fn stability_threshold(
    model: &Model,
    point: &mut OperatingPoint,
    lo_rpm: f64,
    hi_rpm: f64,
    scan: usize,
    tol_rpm: f64,
) -> Result<Option<Threshold>, SimError> {
    let scan = scan.max(2);
    let mut growth = |rpm: f64| stability(model, point, rpm);
    let mut prev = growth(lo_rpm)?;
    if prev.growth_rate() >= 0.0 {
        return Ok(Some(Threshold::from(prev)));
    }
    for i in 1..scan {
        let rpm = lo_rpm + (hi_rpm - lo_rpm) * i as f64 / (scan - 1) as f64;
        let cur = growth(rpm)?;
        if cur.growth_rate() >= 0.0 {
            let (mut a, mut b) = (prev, cur);
            while b.speed_rpm - a.speed_rpm > tol_rpm {
                let mid = growth(0.5 * (a.speed_rpm + b.speed_rpm))?;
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
