//! The JFO / Elrod-Adams mass-conserving cavitation model (`whirl_kernel::ElrodAdams`) in the
//! oscillatory squeeze film of Ausas, Jai & Buscaglia (2009), whose rupture front has a closed
//! form while the cavity grows and follows an ODE of mass conservation while it shrinks (both
//! derived below, independently of the kernel).
//!
//! Every tolerance is a named constant with the reason for its size; the measured values are
//! printed (`cargo test --test kernel film_jfo -- --nocapture`).

use core::f64::consts::TAU;
use whirl_kernel::fixtures::{self, PLAIN_RADIUS};
use whirl_kernel::{
    Boundary, Edges, ElrodAdams, FilmState, Fluid, Grid, Journal, Kinematics, PlainBore, Pose,
    Real, SolveOptions, Transient, Viscosity, Workspace,
};

/// Film temperature, K.
const T_FILM: f64 = fixtures::TEMPERATURE;

fn boxed<T: Real, const NX: usize, const NY: usize>(
    p_amb: T,
) -> (Box<FilmState<T, NX, NY>>, Box<Workspace<T, NX, NY>>) {
    (Box::new(FilmState::new(p_amb)), Box::new(Workspace::new()))
}

// ---------------------------------------------------------------------------------------------
// 1. The oscillatory squeeze film (Ausas, Jai & Buscaglia 2009, ASME J. Tribol. 131, 031702).
// ---------------------------------------------------------------------------------------------
//
// A parallel gap h(t), uniform in space, between two plates of width L with no sliding and
// ambient pressure p_a at both ends (x = ±L/2). While the film is full,
// (h³/12η) p'' = ḣ gives p = p_a + g(t) (x² − L²/4) with g = 6ηḣ/h³: a separating film
// (ḣ > 0) sucks, and it ruptures at the centre when p_a − g L²/4 = p_cav, at t_r.
//
// Cavity |x| < s(t) at p_cav: no Poiseuille flux and no Couette flux, so ∂(hθ)/∂t = 0 there —
// every point keeps the lubricant it had when it cavitated, hθ = h(τ(x)) with τ(x) the
// time the front passed x. Full film s < |x| < L/2: p = p_cav + A (x − s) + g (x − s)², with
// p(L/2) = p_a fixing A = (Δp − g ℓ²)/ℓ, ℓ = L/2 − s, Δp = p_a − p_cav. Mass across the
// moving front: −(h³/12η) A = h (1 − θ⁻) ṡ with θ⁻ the fraction just inside the front.
//
// - Growth (rupture front): the point just inside has only just cavitated, θ⁻ = 1, so A = 0
//   (the Reynolds condition p' = 0) and, in closed form, s(t) = L/2 − √(Δp/g(t)). It grows
//   while g grows, up to t_m where ġ = 0 (ḧ h = 3ḣ²).
// - Shrinkage (reformation front, t > t_m): θ⁻ = h(τ(s))/h(t) < 1 and the front obeys
//   ṡ = −(h³/12η) A / (h(t) − h(τ(s))), integrated here by RK4 (τ(s) inverts the growth
//   law), until the cavity collapses at t_c.
//
// The kernel's film: the journal's width direction is the 1-D coordinate (ambient edges at
// y = ±L/2, NY nodes), a centred plain bore whose clearance is h(t) (NX = 8 identical
// columns: the gap is uniform in θ, so no circumferential flow; asserted), no spin. The
// kernel's history term forms the previous gap as h − ḣΔt from the pose rate, which cannot
// express a change of the bore's clearance; so each step rebuilds the film at the clearance
// h_n with zero pose rate and hands the solver the previous lubricant content in the new gap,
// θ_{n−1} h_{n−1}/h_n, as `FilmState::fraction_prev`: the history term is then exactly
// (h_n θ_n − h_{n−1} θ_{n−1})/Δt, backward Euler and mass conserving.

/// Plate width (the film's axial width), m.
const SQ_L: f64 = 0.02;
/// Viscosity, Pa·s.
const SQ_ETA: f64 = 0.02;
/// Ambient pressure at both ends, Pa (absolute).
const SQ_P_AMB: f64 = 1.0e5;
/// Cavitation pressure, Pa (absolute).
const SQ_P_CAV: f64 = 0.2e5;
/// Mean gap and amplitude, m: h(t) = H_MEAN + H_AMP cos(2π f t).
const SQ_H_MEAN: f64 = 50e-6;
const SQ_H_AMP: f64 = 25e-6;
/// Frequency of the gap, Hz.
const SQ_FREQ: f64 = 5.0;
/// Axial nodes (100 cells across the plate) and the minimal circumferential grid.
const SQ_NY: usize = 101;
const SQ_NX: usize = 8;
/// Time steps over the separating half period (the run).
const SQ_STEPS: usize = 400;

/// The kernel's rupture front within this many cells of the reference at every step, and
/// rupture (the end of the first step with a cavitated node) and collapse (of the first step
/// without one after it) within this many steps of the exact times: the acceptance of the
/// case. Measured: 0.89 cells, 0.58 and 0.50 steps.
const SQ_FRONT_CELLS: f64 = 2.0;
const SQ_EVENT_STEPS: f64 = 2.0;
/// Lubricant balance over the run, relative to the volume exchanged through the edges: the
/// volume lost equals the volume out through the edges (Σ side flow·Δt) and the kernel's
/// stored volume (Σ storage·Δt) to solver tolerance. Measured 1.7e-16 and 3.4e-16.
const SQ_MASS_RTOL: f64 = 1e-6;
/// The lubricant content frozen in the cavity, θ h(t) = h(τ(x)), against the kernel's θ at
/// the cavity's nodes two cells or more inside the front, absolute in θ: bounded by less than
/// one step's change of the gap at the fastest opening (ḣΔt/h = 6.5e-3), i.e. each node
/// ruptures within a step of the exact time. Measured 1.3e-3.
const SQ_CONTENT_ATOL: f64 = 5e-3;
/// The reference front with two RK4 step sizes (T/5e4 and T/1e5) agrees to this fraction of
/// a cell: the reference is converged far below the tolerances above. Measured 3.3e-8.
const SQ_REFERENCE_CELLS: f64 = 1e-3;

fn sq_omega() -> f64 {
    TAU * SQ_FREQ
}
fn sq_gap(t: f64) -> f64 {
    SQ_H_MEAN + SQ_H_AMP * (sq_omega() * t).cos()
}
fn sq_gap_rate(t: f64) -> f64 {
    -SQ_H_AMP * sq_omega() * (sq_omega() * t).sin()
}
fn sq_gap_accel(t: f64) -> f64 {
    -SQ_H_AMP * sq_omega().powi(2) * (sq_omega() * t).cos()
}
/// g(t) = 6ηḣ/h³, Pa/m²: the curvature of the full film's pressure over two.
fn sq_suction(t: f64) -> f64 {
    6.0 * SQ_ETA * sq_gap_rate(t) / sq_gap(t).powi(3)
}
/// Start of the run: the smallest gap, ḣ = 0 (the closing half period before it keeps the
/// film full and ends at uniform ambient pressure).
fn sq_t0() -> f64 {
    0.5 / SQ_FREQ
}

/// Root of `f` in `[lo, hi]` by bisection (`f(lo)` and `f(hi)` of opposite signs).
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    assert!(f_lo * f(hi) <= 0.0, "bisection needs a sign change");
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The exact front of the oscillatory squeeze film.
struct SqueezeReference {
    /// Rupture, end of growth and collapse times, s.
    t_rupture: f64,
    t_max: f64,
    t_collapse: f64,
    /// Largest half-width of the cavity, m.
    s_max: f64,
    /// The reformation front (t, s) at the RK4 steps from t_max to the collapse.
    shrink: Vec<(f64, f64)>,
}

impl SqueezeReference {
    fn new(ode_steps_per_period: usize) -> Self {
        let dp = SQ_P_AMB - SQ_P_CAV;
        let half = 0.5 * SQ_L;
        let t0 = sq_t0();
        let period = 1.0 / SQ_FREQ;
        // ġ = 0 where ḧ h = 3 ḣ², in the first quarter period of the opening.
        let t_max = bisect(
            |t| sq_gap_accel(t) * sq_gap(t) - 3.0 * sq_gap_rate(t).powi(2),
            t0 + 1e-9 * period,
            t0 + 0.25 * period,
        );
        assert!(
            sq_suction(t_max) * half * half > dp,
            "precondition: the film ruptures"
        );
        let t_rupture = bisect(|t| sq_suction(t) * half * half - dp, t0, t_max);
        let growth = |t: f64| half - (dp / sq_suction(t)).sqrt();
        let s_max = growth(t_max);
        // τ(s): when the growing front passed s (growth is increasing on [t_r, t_max]).
        let tau = |s: f64| growth_time(s, t_rupture, t_max);
        let rhs = |t: f64, s: f64| {
            let s = s.clamp(0.0, s_max);
            let l = half - s;
            let a = (dp - sq_suction(t) * l * l) / l;
            -(sq_gap(t).powi(3) / (12.0 * SQ_ETA)) * a / (sq_gap(t) - sq_gap(tau(s)))
        };
        // Start just after t_max (the right-hand side is 0/0 at t_max itself).
        let dt = period / ode_steps_per_period as f64;
        let (mut t, mut s) = (t_max + 1e-9 * period, s_max);
        let mut shrink = vec![(t, s)];
        let t_collapse = loop {
            let k1 = rhs(t, s);
            let k2 = rhs(t + 0.5 * dt, s + 0.5 * dt * k1);
            let k3 = rhs(t + 0.5 * dt, s + 0.5 * dt * k2);
            let k4 = rhs(t + dt, s + dt * k3);
            let s_new = s + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            if s_new <= 0.0 {
                // Linear interpolation of the collapse within the last step.
                break t + dt * s / (s - s_new);
            }
            (t, s) = (t + dt, s_new);
            shrink.push((t, s));
            assert!(
                t < t0 + 0.5 * period,
                "the cavity must collapse before ḣ < 0"
            );
        };
        Self {
            t_rupture,
            t_max,
            t_collapse,
            s_max,
            shrink,
        }
    }

    /// Half-width of the cavity at `t`, m (0 while the film is full).
    fn front(&self, t: f64) -> f64 {
        if t < self.t_rupture || t >= self.t_collapse {
            0.0
        } else if t <= self.t_max {
            0.5 * SQ_L - ((SQ_P_AMB - SQ_P_CAV) / sq_suction(t)).sqrt()
        } else {
            let k = self.shrink.partition_point(|&(ts, _)| ts <= t);
            if k >= self.shrink.len() {
                // Between the last RK4 point and the collapse.
                let (t1, s1) = self.shrink[self.shrink.len() - 1];
                s1 * (self.t_collapse - t) / (self.t_collapse - t1)
            } else {
                let (t1, s1) = self.shrink[k - 1];
                let (t2, s2) = self.shrink[k];
                s1 + (s2 - s1) * (t - t1) / (t2 - t1)
            }
        }
    }

    /// The lubricant fraction frozen at `x` (inside the cavity) at `t`: h(τ(x))/h(t).
    fn fraction(&self, x: f64, t: f64) -> f64 {
        sq_gap(growth_time(x, self.t_rupture, self.t_max)) / sq_gap(t)
    }
}

/// τ(s): the time in `[t_rupture, t_max]` at which the growing front passed `s`.
fn growth_time(s: f64, t_rupture: f64, t_max: f64) -> f64 {
    let growth = |t: f64| 0.5 * SQ_L - ((SQ_P_AMB - SQ_P_CAV) / sq_suction(t)).sqrt();
    if s <= growth(t_rupture) {
        t_rupture
    } else if s >= growth(t_max) {
        t_max
    } else {
        bisect(|t| growth(t) - s, t_rupture, t_max)
    }
}

#[test]
fn oscillatory_squeeze_film_front_follows_the_exact_solution() {
    const NX: usize = SQ_NX;
    const NY: usize = SQ_NY;
    let period = 1.0 / SQ_FREQ;
    let dy = SQ_L / (NY - 1) as f64;
    let reference = SqueezeReference::new(50_000);
    // The reference against itself at half the RK4 step.
    let finer = SqueezeReference::new(100_000);
    let mut ref_err: f64 = (reference.t_collapse - finer.t_collapse).abs()
        * (reference.s_max / (reference.t_collapse - reference.t_max));
    for k in 0..=100 {
        let t = reference.t_max + (reference.t_collapse - reference.t_max) * k as f64 / 100.0;
        ref_err = ref_err.max((reference.front(t) - finer.front(t)).abs());
    }
    println!(
        "reference: rupture at {:.4} ms, growth until {:.4} ms (half-width {:.3} mm = {:.2} \
         cells), collapse at {:.4} ms (from the smallest gap); two RK4 steps agree to {:.1e} \
         cells",
        (reference.t_rupture - sq_t0()) * 1e3,
        (reference.t_max - sq_t0()) * 1e3,
        reference.s_max * 1e3,
        reference.s_max / dy,
        (reference.t_collapse - sq_t0()) * 1e3,
        ref_err / dy
    );
    assert!(ref_err < SQ_REFERENCE_CELLS * dy, "reference not converged");

    let dt = 0.5 * period / SQ_STEPS as f64;
    let cav = ElrodAdams::new(SQ_P_CAV).unwrap();
    let boundary = Boundary {
        ambient_pressure: SQ_P_AMB,
        supply_pressure: SQ_P_AMB,
        edges: Edges::Ambient,
    };
    let grid = Grid::<f64, NX, NY>::new(PLAIN_RADIUS, SQ_L).unwrap();
    let fluid = Fluid {
        viscosity: Viscosity::Constant(SQ_ETA),
        ..fixtures::oil()
    };
    let cell = PLAIN_RADIUS * TAU / NX as f64 * dy;
    let content = |h: f64, f: &[[f64; NY]; NX]| -> f64 {
        f.iter()
            .map(|c| c[1..NY - 1].iter().map(|&v| v * h * cell).sum::<f64>())
            .sum()
    };
    let (mut s, mut ws) = boxed::<f64, NX, NY>(SQ_P_AMB);
    let opts = SolveOptions {
        transient: Transient::History { dt },
        ..SolveOptions::default()
    };
    let at_rest = Kinematics::steady(Pose::default(), 0.0, T_FILM);
    let volume_0 = content(sq_gap(sq_t0()), &s.fraction_prev);
    let (mut stored, mut out_edges, mut exchanged) = (0.0, 0.0, 0.0);
    let mut volume_n = volume_0;
    let (mut n_rupture, mut n_collapse) = (None, None);
    let (mut worst_front, mut worst_front_n) = (0.0f64, 0);
    let (mut worst_content, mut content_nodes) = (0.0f64, 0);
    let mut widest = 0usize;
    let mut iterations = 0u32;
    for n in 1..=SQ_STEPS {
        let t = sq_t0() + n as f64 * dt;
        let (h_prev, h) = (sq_gap(t - dt), sq_gap(t));
        let film = Journal::new(grid, &PlainBore::new(h).unwrap(), cav, fluid, boundary).unwrap();
        for v in s.fraction_prev.iter_mut().flatten() {
            *v *= h_prev / h;
        }
        let o = film.solve(&mut s, &mut ws, &at_rest, &opts).unwrap();
        film.accept(&mut s, T_FILM);
        iterations += u32::from(o.info.iterations);
        stored += o.storage_flow * dt;
        out_edges += o.side_flow * dt;
        exchanged += o.side_flow.abs() * dt;
        let f = s.fraction_prev;
        volume_n = content(h, &f);
        // One-dimensional: every column alike (the gap is uniform in θ).
        for c in f.iter().zip(s.pressure.iter()).skip(1) {
            for jj in 0..NY {
                assert!((c.0[jj] - f[0][jj]).abs() < 1e-12, "θ varies with angle");
                assert!(
                    (c.1[jj] - s.pressure[0][jj]).abs() < 1e-6,
                    "u varies with angle"
                );
            }
        }
        // Front: the outermost cavitated node of one half plus half a cell.
        let centre = (NY - 1) / 2;
        let cavitated = (centre..NY - 1).filter(|&jj| f[0][jj] < 1.0).count();
        widest = widest.max(cavitated);
        let front = if cavitated == 0 {
            0.0
        } else {
            (cavitated as f64 - 0.5) * dy
        };
        let err = (front - reference.front(t)).abs();
        if err > worst_front {
            (worst_front, worst_front_n) = (err, n);
        }
        if cavitated > 0 && n_rupture.is_none() {
            n_rupture = Some(n);
        }
        if cavitated == 0 && n_rupture.is_some() && n_collapse.is_none() {
            n_collapse = Some(n);
        }
        // The content frozen in the cavity, away from the front (two cells inside it).
        for jj in centre..NY - 1 {
            let x = (jj - centre) as f64 * dy;
            if x + 2.0 * dy < reference.front(t).min(front) {
                worst_content = worst_content.max((f[0][jj] - reference.fraction(x, t)).abs());
                content_nodes += 1;
            }
        }
    }
    // The exact events in steps from the start (fractional).
    let n_r = (reference.t_rupture - sq_t0()) / dt;
    let n_c = (reference.t_collapse - sq_t0()) / dt;
    let (n_rupture, n_collapse) = (n_rupture.unwrap() as f64, n_collapse.unwrap() as f64);
    let rupture_err = (n_rupture - n_r).abs();
    let collapse_err = (n_collapse - n_c).abs();
    let balance_out = ((volume_n - volume_0) + out_edges).abs() / exchanged;
    let balance_stored = ((volume_n - volume_0) - stored).abs() / exchanged;
    println!(
        "kernel ({NX} x {NY}, {SQ_STEPS} steps of {:.3} ms, {iterations} Newton iterations): \
         rupture at step {n_rupture} (exact {n_r:.2}), collapse at step {n_collapse} (exact \
         {n_c:.2}); widest cavity {widest} nodes per half; front error {:.2} cells at worst \
         (step {worst_front_n}); frozen content error {worst_content:.2e} over \
         {content_nodes} node-steps; lubricant volume change {:.4e} m3, drawn in through the \
         edges {:.4e} m3 (balance {balance_out:.1e}), stored {:.4e} m3 (balance \
         {balance_stored:.1e})",
        dt * 1e3,
        worst_front / dy,
        volume_n - volume_0,
        -out_edges,
        stored
    );
    assert!(
        reference.s_max > 10.0 * dy,
        "precondition: a cavity of many cells"
    );
    assert!(
        worst_front < SQ_FRONT_CELLS * dy,
        "front off by {} cells",
        worst_front / dy
    );
    assert!(
        rupture_err <= SQ_EVENT_STEPS,
        "rupture {n_rupture} vs {n_r}"
    );
    assert!(
        collapse_err <= SQ_EVENT_STEPS,
        "collapse {n_collapse} vs {n_c}"
    );
    assert!(content_nodes > 100, "precondition: a cavity to look into");
    assert!(
        worst_content < SQ_CONTENT_ATOL,
        "cavity content off by {worst_content:e}"
    );
    assert!(
        balance_out < SQ_MASS_RTOL,
        "balance with the edges {balance_out:e}"
    );
    assert!(
        balance_stored < SQ_MASS_RTOL,
        "stored volume {balance_stored:e}"
    );
}
