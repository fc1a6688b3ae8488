//! The JFO / Elrod-Adams mass-conserving cavitation model (`whirl_kernel::ElrodAdams`):
//!
//! 1. the oscillatory squeeze film of Ausas, Jai & Buscaglia (2009), whose rupture front has
//!    a closed form while the cavity grows and follows an ODE of mass conservation while it
//!    shrinks (both derived below, independently of the kernel);
//! 2. the two-phase model tends to JFO as `r_B0 = α_B → 0`;
//! 3. a steady journal fed by a supply groove carries the Swift-Stieber load (the JFO
//!    rupture is the Reynolds condition), and its linearised coefficients match central
//!    differences of the force (quasi-static and history transient, frequency-dependent);
//! 4. f32 against f64, cold and warm starts.
//!
//! Every tolerance is a named constant with the reason for its size; the measured values are
//! printed (`cargo test --test kernel film_jfo -- --nocapture`).

use crate::content_balance::ContentBalance;
use core::f64::consts::{FRAC_PI_2, TAU};
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Edges, ElrodAdams, FilmOutput, FilmState, Fluid, Grid,
    Grooved, Journal, Kinematics, PlainBore, Pose, PoseRate, Real, SolveInfo, SolveOptions,
    SwiftStieber, TimeScheme, Transient, TwoPhase, Viscosity, Workspace,
};

/// Journal speed of the steady cases, rad/s (6000 rpm).
const OMEGA: f64 = 6000.0 / 60.0 * TAU;
/// Film temperature, K.
const T_FILM: f64 = fixtures::TEMPERATURE;

fn boxed<T: Real, const NX: usize, const NY: usize>(
    p_amb: T,
) -> (Box<FilmState<T, NX, NY>>, Box<Workspace<T, NX, NY>>) {
    (Box::new(FilmState::new(p_amb)), Box::new(Workspace::new()))
}

fn kin<T: Real>(ex: f64, ey: f64) -> Kinematics<T> {
    Kinematics::steady(
        Pose {
            ex: T::from_f64(ex),
            ey: T::from_f64(ey),
            gx: T::ZERO,
            gy: T::ZERO,
        },
        T::from_f64(OMEGA),
        T::from_f64(T_FILM),
    )
}

fn norm2(f: [f64; 2]) -> f64 {
    (f[0] * f[0] + f[1] * f[1]).sqrt()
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
// columns: the gap is uniform in θ, so no circumferential flow; asserted), no spin. Each
// step rebuilds the film at the clearance h_n, at rest: the history stores the lubricant
// content h θ of the last step, so the storage is the content's change whatever moved the
// gap. The history is backward Euler (see the test for why not the second-order scheme).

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
/// case. Measured: backward Euler 0.89 cells, 0.58 and 0.50 steps.
const SQ_FRONT_CELLS: f64 = 2.0;
const SQ_EVENT_STEPS: f64 = 2.0;
/// Lubricant balance over the run, relative to the volume exchanged through the edges: the
/// content follows the scheme's recurrence with the flow through the edges and with the
/// kernel's storage, to solver tolerance (the defects summed over the steps).
const SQ_MASS_RTOL: f64 = 1e-6;
/// The lubricant content frozen in the cavity, θ h(t) = h(τ(x)), against the kernel's θ at
/// the cavity's nodes two cells or more inside the front, absolute in θ: bounded by less than
/// one step's change of the gap at the fastest opening (ḣΔt/h = 6.5e-3), i.e. each node
/// ruptures within a step of the exact time. Measured backward Euler 1.3e-3.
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
    const NY: usize = SQ_NY;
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

    // Backward Euler: the second-order backward difference's extrapolated content
    // (`b₁ V₋₁ + b₂ V₋₂`, `b₂ < 0`) can ask a cavitated node for a content the complementarity
    // cannot give at the rupture, and the JFO active set then cycles (measured: no
    // convergence in 50 iterations at the rupture); the run-up falls back to backward Euler
    // for such a step.
    squeeze_run(TimeScheme::BackwardEuler, &reference, dy);
}

/// The kernel's oscillatory squeeze film with the history `scheme`, checked against
/// `reference` (the acceptance constants above).
fn squeeze_run(scheme: TimeScheme, reference: &SqueezeReference, dy: f64) {
    const NX: usize = SQ_NX;
    const NY: usize = SQ_NY;
    let period = 1.0 / SQ_FREQ;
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
    let transient = Transient::History { dt, scheme };
    let opts = SolveOptions {
        transient,
        ..SolveOptions::default()
    };
    let at_rest = Kinematics::steady(Pose::default(), 0.0, T_FILM);
    // The start: a full film at rest (ḣ = 0 at the smallest gap), content h₀.
    let h0 = sq_gap(sq_t0());
    s.set_history(&[[h0; NY]; NX], Pose::default(), None);
    let volume_0 = content(h0, &[[1.0; NY]; NX]);
    // The scheme's recurrence of the content with the storage and with the edge flow (their
    // defects summed), and the exchanged volume Σ |side flow|·Δt (the balance's scale).
    let mut by_storage = ContentBalance::new(scheme, volume_0);
    let mut by_edges = ContentBalance::new(scheme, volume_0);
    let (mut stored, mut out_edges, mut exchanged) = (0.0, 0.0, 0.0);
    let mut volume_n = volume_0;
    let (mut n_rupture, mut n_collapse) = (None, None);
    let (mut worst_front, mut worst_front_n) = (0.0f64, 0);
    let (mut worst_content, mut content_nodes) = (0.0f64, 0);
    let mut widest = 0usize;
    let mut iterations = 0u32;
    for n in 1..=SQ_STEPS {
        let t = sq_t0() + n as f64 * dt;
        let h = sq_gap(t);
        // The film at this step's clearance, at rest: the stored content of the last step
        // carries the gap's change (the history does not rebuild it from a pose rate).
        let film = Journal::new(grid, &PlainBore::new(h).unwrap(), cav, fluid, boundary).unwrap();
        let o = film.solve(&mut s, &mut ws, &at_rest, &opts).unwrap();
        film.accept(&mut s, &at_rest, &transient).unwrap();
        iterations += u32::from(o.info.iterations);
        exchanged += o.side_flow.abs() * dt;
        let f = film.fraction_field(&s, T_FILM);
        volume_n = content(h, &f);
        stored += by_storage.step(dt, volume_n, o.storage_flow).abs();
        out_edges += by_edges.step(dt, volume_n, -o.side_flow).abs();
        // One-dimensional: every column alike (the gap is uniform in θ).
        for (fc, uc) in f.iter().zip(s.pressure.iter()).skip(1) {
            for ((v, v0), (u, u0)) in fc.iter().zip(&f[0]).zip(uc.iter().zip(&s.pressure[0])) {
                assert!((v - v0).abs() < 1e-12, "θ varies with angle");
                assert!((u - u0).abs() < 1e-6, "u varies with angle");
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
        for (k, &theta) in f[0][centre..NY - 1].iter().enumerate() {
            let x = k as f64 * dy;
            if x + 2.0 * dy < reference.front(t).min(front) {
                worst_content = worst_content.max((theta - reference.fraction(x, t)).abs());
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
    let balance_out = out_edges / exchanged;
    let balance_stored = stored / exchanged;
    println!(
        "kernel ({scheme:?}, {NX} x {NY}, {SQ_STEPS} steps of {:.3} ms, {iterations} Newton iterations): \
         rupture at step {n_rupture} (exact {n_r:.2}), collapse at step {n_collapse} (exact \
         {n_c:.2}); widest cavity {widest} nodes per half; front error {:.2} cells at worst \
         (step {worst_front_n}); frozen content error {worst_content:.2e} over \
         {content_nodes} node-steps; lubricant volume change {:.4e} m3, exchanged through \
         the edges {exchanged:.4e} m3; the content's recurrence with the edge flow off by \
         {balance_out:.1e}, with the storage by {balance_stored:.1e}",
        dt * 1e3,
        worst_front / dy,
        volume_n - volume_0,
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

// ---------------------------------------------------------------------------------------------
// 2. The two-phase model tends to JFO.
// ---------------------------------------------------------------------------------------------
//
// TwoPhase: F(p) = p/(a + (1 − α_B) p), a = (r_B0 + α_B) p0 T/T0, F = 1 above p_sat = a/α_B.
// With r_B0 = α_B → 0 the saturation pressure stays at 2 p0 T/T0 (2.2 bar here), but it is not
// where the film cavitates: above p ~ a the fraction is 1 − F ≈ (a − α_B p)/p = O(α_B), a
// slightly compressible full film, and F falls to 0 only at pressures of order a → 0. The
// limit is therefore JFO with p_cav → 0 (absolute), whichever of r_B0, α_B goes first (both
// send a to zero); p_sat is only where the first, vanishing gas comes out. JFO needs
// p_cav > 0: 1 Pa stands for the limit (JFO at 1 and 10 Pa differ by 3e-5 in load, far below
// the smallest difference measured).

/// Cavitation pressure standing for the limit p_cav → 0⁺, Pa.
const LIMIT_P_CAV: f64 = 1.0;
/// The levels r_B0 = α_B of the two-phase model.
const TREND_LEVELS: [f64; 4] = [1e-1, 1e-2, 1e-3, 1e-4];
/// At the smallest level, the two-phase load and gas volume ∬(1 − F) dA within this fraction
/// of JFO's: the differences fall about fivefold per decade (roughly as α^0.7), measured
/// 5.1e-4 (load) and 4.2e-4 (gas volume) at 1e-4 (5.9e-2 and 1.2e-1 at 1e-1); the cavitated region (F < 0.99) has JFO's
/// 216 nodes there (272, 256, 218 at the larger levels).
const TREND_RTOL: f64 = 1e-3;

/// Load, gas volume ∬(1 − F) dA over the interior volumes (m²), and the nodes with F < 1 − 1e-2
/// (the cavitated region, read at a threshold so that the two-phase film's O(α) gas in the
/// full film does not count) of a solved state.
fn gas_and_region<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    s: &FilmState<f64, NX, NY>,
) -> (f64, usize) {
    let f = j.fraction_field(s, T_FILM);
    let da = PLAIN_RADIUS * TAU / NX as f64 * PLAIN_WIDTH / (NY - 1) as f64;
    let gas = f
        .iter()
        .map(|c| c[1..NY - 1].iter().map(|&v| (1.0 - v) * da).sum::<f64>())
        .sum();
    let region = f
        .iter()
        .map(|c| c[1..NY - 1].iter().filter(|&&v| v < 1.0 - 1e-2).count())
        .sum();
    (gas, region)
}

#[test]
fn two_phase_tends_to_jfo_as_the_gas_content_vanishes() {
    const NX: usize = 48;
    const NY: usize = 10;
    let k = kin::<f64>(0.0, -0.6 * PLAIN_CLEARANCE);
    let opts = SolveOptions::default();
    let jfo =
        fixtures::plain_journal::<f64, _, NX, NY>(ElrodAdams::new(LIMIT_P_CAV).unwrap()).unwrap();
    let (mut s, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    let o_jfo = jfo.solve(&mut s, &mut ws, &k, &opts).unwrap();
    let (gas_jfo, region_jfo) = gas_and_region(&jfo, &s);
    let w = norm2(o_jfo.force);
    println!(
        "JFO (p_cav {LIMIT_P_CAV} Pa): F {:?} N, gas volume {gas_jfo:.4e} m2, {region_jfo} \
         cavitated nodes",
        o_jfo.force
    );
    // Each level warm-starts from the previous one: the two-phase Newton needs more
    // iterations as F(p) steepens (from cold, 53 at 1e-4, above the default limit of 50).
    let (mut s, _) = boxed::<f64, NX, NY>(AMBIENT);
    let mut last = (f64::INFINITY, f64::INFINITY, usize::MAX);
    for level in TREND_LEVELS {
        let tp = fixtures::plain_journal::<f64, _, NX, NY>(
            TwoPhase::new(1e5, 293.15, level, level).unwrap(),
        )
        .unwrap();
        let o = tp.solve(&mut s, &mut ws, &k, &opts).unwrap();
        let (gas, region) = gas_and_region(&tp, &s);
        let d_force = norm2([o.force[0] - o_jfo.force[0], o.force[1] - o_jfo.force[1]]) / w;
        let d_gas = (gas - gas_jfo).abs() / gas_jfo;
        println!(
            "two-phase r_B0 = alpha_B = {level:.0e}: F {:?} N ({} iterations), gas volume \
             {gas:.4e} m2, {region} cavitated nodes; difference to JFO: load {d_force:.2e}, \
             gas volume {d_gas:.2e}",
            o.force, o.info.iterations
        );
        let d_region = region.abs_diff(region_jfo);
        assert!(
            d_force < last.0,
            "load difference not decreasing at {level:e}"
        );
        assert!(d_gas < last.1, "gas difference not decreasing at {level:e}");
        assert!(d_region <= last.2, "region difference growing at {level:e}");
        last = (d_force, d_gas, d_region);
        if level == TREND_LEVELS[TREND_LEVELS.len() - 1] {
            assert!(d_force < TREND_RTOL, "load {d_force:e} from JFO");
            assert!(d_gas < TREND_RTOL, "gas volume {d_gas:e} from JFO");
            assert_eq!(region, region_jfo, "cavitated region");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Steady journal: JFO against Swift-Stieber; linearised coefficients.
// ---------------------------------------------------------------------------------------------
//
// A mass-conserving film needs a feed: with p_cav = p_amb, ambient edges and no supply,
// nothing can refill the oil that leaves at the edges, and the steady JFO film is starved
// (no pressure, no load; the lubricant content is then not fixed by the steady equations).
// The classic comparison (Elrod & Adams 1974; Vijayaraghavan & Keith 1989) feeds the film
// from an axial groove at the largest gap: the plain test journal with one groove at the top
// (θ = 90°, 0.3 rad, 60 % of the width, 0.2 mm deep) fed at 2 bar, ambient edges,
// p_cav = p_amb in both models, the journal displaced downwards.

/// The grooved plain journal of the comparison with cavitation model `cav`.
fn grooved<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize>(
    cav: C,
) -> Journal<T, C, NX, NY> {
    let g = [AxialGroove {
        centre: T::from_f64(FRAC_PI_2),
        span: T::from_f64(0.3),
        length: T::from_f64(0.6 * PLAIN_WIDTH),
        depth: T::from_f64(2e-4),
    }];
    let gap = Grooved {
        bore: PlainBore::new(T::from_f64(PLAIN_CLEARANCE)).unwrap(),
        grooves: &g,
    };
    let b = Boundary {
        ambient_pressure: T::from_f64(AMBIENT),
        supply_pressure: T::from_f64(2e5),
        edges: Edges::Ambient,
    };
    Journal::new(
        Grid::new(T::from_f64(PLAIN_RADIUS), T::from_f64(PLAIN_WIDTH)).unwrap(),
        &gap,
        cav,
        fixtures::oil(),
        b,
    )
    .unwrap()
}

/// JFO against Swift-Stieber load on the 128 × 33 grid: the rupture is the Reynolds condition
/// in both, the reformation differs (JFO refills where the lubricant carried through the
/// cavity fills the gap, measured 8 cells = 22.5° after Swift-Stieber, which refills wherever
/// the full-film balance allows and makes up the difference with a mass source). The load
/// comes from the pressure zone, so the loads agree to the small pressure difference near the
/// reformation: measured 0.84 % (0.91 % on 48 × 10: a model difference, not a grid error).
/// Tolerance 1.5 %.
const RTOL_JFO_SWIFT_STIEBER: f64 = 0.015;
/// The rupture line (first cavitated node downstream of the pressure peak in the mid-plane)
/// of both models within this many cells. Measured 0.
const RUPTURE_CELLS: usize = 1;

/// The first cavitated cell downstream of the pressure peak along the mid-plane row, for
/// `cavitated(i)`.
fn rupture_cell<const NX: usize, const NY: usize>(
    p: &[[f64; NY]; NX],
    cavitated: impl Fn(usize) -> bool,
) -> usize {
    let mid = NY / 2;
    let peak = (0..NX)
        .max_by(|&a, &b| p[a][mid].total_cmp(&p[b][mid]))
        .unwrap();
    (1..NX)
        .map(|k| (peak + k) % NX)
        .find(|&i| cavitated(i))
        .unwrap()
}

#[test]
fn steady_jfo_carries_the_swift_stieber_load() {
    const NX: usize = 128;
    const NY: usize = 33;
    let k = kin::<f64>(0.0, -0.6 * PLAIN_CLEARANCE);
    let opts = SolveOptions::default();
    let ss = grooved::<f64, _, NX, NY>(SwiftStieber { p_cav: AMBIENT });
    let jfo = grooved::<f64, _, NX, NY>(ElrodAdams::new(AMBIENT).unwrap());
    let (mut s_ss, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    let mut s_jfo = Box::new(FilmState::new(AMBIENT));
    let o_ss = ss.solve(&mut s_ss, &mut ws, &k, &opts).unwrap();
    let o_jfo = jfo.solve(&mut s_jfo, &mut ws, &k, &opts).unwrap();
    let rel = norm2([
        o_jfo.force[0] - o_ss.force[0],
        o_jfo.force[1] - o_ss.force[1],
    ]) / norm2(o_ss.force);
    let p_ss = ss.pressure_field(&s_ss);
    let p_jfo = jfo.pressure_field(&s_jfo);
    let f_jfo = jfo.fraction_field(&s_jfo, T_FILM);
    let mid = NY / 2;
    let r_ss = rupture_cell(&p_ss, |i| p_ss[i][mid] == AMBIENT);
    let r_jfo = rupture_cell(&p_jfo, |i| f_jfo[i][mid] < 1.0);
    // Reformation: the first full (JFO) or pressurised (Swift-Stieber) cell after the rupture.
    let reform = |r: usize, cav: &dyn Fn(usize) -> bool| {
        (1..NX).map(|k| (r + k) % NX).find(|&i| !cav(i)).unwrap()
    };
    let f_ss = reform(r_ss, &|i| p_ss[i][mid] == AMBIENT);
    let f_j = reform(r_jfo, &|i| f_jfo[i][mid] < 1.0);
    println!(
        "Swift-Stieber F {:?} N ({} iterations), JFO F {:?} N ({} iterations, F_min {:.3}, \
         mass balance {:.1e}, cavitation source {:.1e} vs Swift-Stieber {:.3e} m3/s): load \
         difference {rel:.2e}; mid-plane rupture at cell {r_ss} / {r_jfo}, reformation at \
         cell {f_ss} / {f_j}",
        o_ss.force,
        o_ss.info.iterations,
        o_jfo.force,
        o_jfo.info.iterations,
        o_jfo.fraction_min,
        o_jfo.mass_balance_error,
        o_jfo.cavitation_source,
        o_ss.cavitation_source
    );
    assert!(o_jfo.fraction_min < 0.5, "precondition: a deep cavity");
    assert_eq!(o_jfo.cavitation_source, 0.0, "JFO conserves mass");
    assert!(o_jfo.mass_balance_error < 1e-9);
    assert!(rel < RTOL_JFO_SWIFT_STIEBER, "load differs by {rel:e}");
    assert!(
        r_ss.abs_diff(r_jfo) <= RUPTURE_CELLS,
        "rupture {r_ss} vs {r_jfo}"
    );
}

/// Relative step of the finite differences and tolerance of the perturbed solves, as in
/// film_properties.rs (truncation ~1e-10; force noise / step below 1e-8).
const REL_STEP: f64 = 1e-5;
const FD_SOLVE_TOLERANCE: f64 = 1e-13;
/// Coefficients against central differences, relative to the largest entry of each 2×2
/// block: both sides are derivatives of the same discrete force (piecewise linear in the
/// unknowns between the kinks; the perturbed solves keep every node on its branch, asserted),
/// so anything above the step and convergence noise is an inconsistency. Measured 1.3e-9.
const RTOL_COEFFICIENTS: f64 = 1e-6;

/// Generalised forces (F_X, F_Y, ∬y dF_X, ∬y dF_Y) of an output.
fn q_of(o: &FilmOutput<f64>) -> [f64; 4] {
    [o.force[0], o.force[1], o.moment[1], -o.moment[0]]
}

/// The kernel's coefficients (all eight columns) against central differences of re-solved
/// generalised forces from the converged state `s` at `k0` under `opts` (`ws` the workspace
/// of that solve); each 2×2 block judged against its largest entry. Asserts that no perturbed
/// solve moves a node across a kink.
fn coefficient_error<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    s: &FilmState<f64, NX, NY>,
    ws: &mut Workspace<f64, NX, NY>,
    info: &SolveInfo,
    k0: &Kinematics<f64>,
    opts: &SolveOptions<f64>,
) -> f64 {
    let an = j.coefficients(s, ws, k0, opts).unwrap();
    let mut ws = Box::new(Workspace::new());
    let fd_opts = SolveOptions {
        tolerance: FD_SOLVE_TOLERANCE,
        ..*opts
    };
    let c = PLAIN_CLEARANCE;
    let step_e = REL_STEP * c;
    let steps = [
        step_e,
        step_e,
        step_e / PLAIN_WIDTH,
        step_e / PLAIN_WIDTH,
        step_e * OMEGA,
        step_e * OMEGA,
        step_e * OMEGA / PLAIN_WIDTH,
        step_e * OMEGA / PLAIN_WIDTH,
    ];
    let mut fd = [[0.0; 8]; 4];
    for (q, &h) in steps.iter().enumerate() {
        let mut qf = [[0.0; 4]; 2];
        for (n, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut kq = *k0;
            let d = sign * h;
            match q {
                0 => kq.pose.ex += d,
                1 => kq.pose.ey += d,
                2 => kq.pose.gx += d,
                3 => kq.pose.gy += d,
                4 => kq.rate.vx += d,
                5 => kq.rate.vy += d,
                6 => kq.rate.wx += d,
                _ => kq.rate.wy += d,
            }
            let mut sq = Box::new(*s);
            let oq = j.solve(&mut sq, &mut ws, &kq, &fd_opts).unwrap();
            assert_eq!(
                (oq.info.cavitated_nodes, oq.info.draining_edges),
                (info.cavitated_nodes, info.draining_edges),
                "precondition: the step {q} must not move a node across a kink"
            );
            qf[n] = q_of(&oq);
        }
        for a in 0..4 {
            fd[a][q] = -(qf[0][a] - qf[1][a]) / (2.0 * h);
        }
    }
    let value = |a: usize, q: usize| {
        if q < 4 {
            an.stiffness[a][q]
        } else {
            an.damping[a][q - 4]
        }
    };
    let mut worst: f64 = 0.0;
    for (ra, qa) in [
        (0, 0),
        (0, 2),
        (2, 0),
        (2, 2),
        (0, 4),
        (0, 6),
        (2, 4),
        (2, 6),
    ] {
        let (mut scale, mut err) = (0.0f64, 0.0f64);
        for (a, row) in fd.iter().enumerate().skip(ra).take(2) {
            for (q, &v) in row.iter().enumerate().skip(qa).take(2) {
                scale = scale.max(v.abs());
                err = err.max((value(a, q) - v).abs());
            }
        }
        worst = worst.max(err / scale);
    }
    println!(
        "K [{:.4e} {:.4e}; {:.4e} {:.4e}] N/m, C [{:.4e} {:.4e}; {:.4e} {:.4e}] N s/m: \
         worst block error {worst:.2e}",
        an.stiffness[0][0],
        an.stiffness[0][1],
        an.stiffness[1][0],
        an.stiffness[1][1],
        an.damping[0][0],
        an.damping[0][1],
        an.damping[1][0],
        an.damping[1][1]
    );
    worst
}

/// A tilted, moving grooved journal: quasi-static, then in the history transient (the
/// lubricant field of a nearby pose accepted, the run-up's linearisation: the cavitated rows
/// then carry the storage h θ/Δt).
#[test]
fn jfo_coefficients_match_finite_differences() {
    const NX: usize = 48;
    const NY: usize = 10;
    let j = grooved::<f64, _, NX, NY>(ElrodAdams::new(AMBIENT).unwrap());
    let c = PLAIN_CLEARANCE;
    let mut k0 = kin::<f64>(0.05 * c, -0.5 * c);
    k0.pose.gx = 0.1 * c / PLAIN_WIDTH;
    k0.pose.gy = -0.15 * c / PLAIN_WIDTH;
    k0.rate = PoseRate {
        vx: 0.02 * c * OMEGA,
        vy: -0.01 * c * OMEGA,
        wx: 0.01 * c * OMEGA / PLAIN_WIDTH,
        wy: 0.02 * c * OMEGA / PLAIN_WIDTH,
    };
    let qs = SolveOptions::default();
    let (mut s, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    let o = j.solve(&mut s, &mut ws, &k0, &qs).unwrap();
    print!(
        "JFO quasi-static ({} cavitated nodes): ",
        o.info.cavitated_nodes
    );
    let e_qs = coefficient_error(&j, &s, &mut ws, &o.info, &k0, &qs);
    let history = SolveOptions {
        transient: Transient::bdf2(1e-4),
        ..qs
    };
    let mut kp = k0;
    kp.pose.ey += 0.01 * c;
    j.solve(&mut s, &mut ws, &kp, &qs).unwrap();
    j.accept(&mut s, &kp, &Transient::QuasiStatic).unwrap();
    let o = j.solve(&mut s, &mut ws, &k0, &history).unwrap();
    print!("JFO history ({} cavitated nodes): ", o.info.cavitated_nodes);
    let e_h = coefficient_error(&j, &s, &mut ws, &o.info, &k0, &history);
    assert!(o.fraction_min < 0.5, "precondition: a cavitated zone");
    assert!(e_qs < RTOL_COEFFICIENTS, "quasi-static {e_qs:e}");
    assert!(e_h < RTOL_COEFFICIENTS, "history {e_h:e}");
}

/// Frequency-dependent coefficients of the JFO film against a driven orbit in the history
/// transient, as film_dynamic.rs does for the two-phase film: the cavity's lubricant is stored
/// (h ∂θ/∂t), so the impedance moves with the whirl frequency (the quasi-static coefficients
/// are 1.8 % off). The history transient is the second-order backward difference (relative
/// phase error `(ωΔt)²/3` = 8e-5 at 400 steps per period): 1e-3, as film_dynamic.rs.
const RTOL_DYNAMIC: f64 = 1e-3;

#[test]
fn jfo_dynamic_coefficients_match_the_time_domain_film() {
    const NX: usize = 48;
    const NY: usize = 10;
    let j = grooved::<f64, _, NX, NY>(ElrodAdams::new(AMBIENT).unwrap());
    let ey0 = -0.4 * PLAIN_CLEARANCE;
    let k0 = kin::<f64>(0.0, ey0);
    let opts = SolveOptions::default();
    let (mut s, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    j.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    let qs = j.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    let whirl = 0.5 * OMEGA;
    let dynm = j
        .dynamic_coefficients(&s, &mut ws, &k0, &opts, whirl)
        .unwrap();
    // Driven orbit e_Y = e₀ + a sin(ωt), three periods of 400 steps; Fourier coefficients of
    // F_Y over the last.
    let (periods, steps) = (3, 400);
    let amp = 1e-3 * PLAIN_CLEARANCE;
    let dt = TAU / whirl / steps as f64;
    let (mut st, mut wt) = boxed::<f64, NX, NY>(AMBIENT);
    // Start: the quasi-static film at the orbit's initial pose and rate (consistent).
    let mut k_start = k0;
    k_start.rate.vy = amp * whirl;
    j.solve(&mut st, &mut wt, &k_start, &opts).unwrap();
    j.accept(&mut st, &k_start, &Transient::QuasiStatic)
        .unwrap();
    let transient = Transient::bdf2(dt);
    let hist = SolveOptions {
        tolerance: 1e-13,
        transient,
        ..opts
    };
    let (mut a_sin, mut a_cos) = (0.0, 0.0);
    for n in 1..=periods * steps {
        let t = n as f64 * dt;
        let mut k = kin::<f64>(0.0, ey0 + amp * (whirl * t).sin());
        k.rate.vy = amp * whirl * (whirl * t).cos();
        let out = j.solve(&mut st, &mut wt, &k, &hist).unwrap();
        j.accept(&mut st, &k, &transient).unwrap();
        if n > (periods - 1) * steps {
            a_sin += out.force[1] * (whirl * t).sin();
            a_cos += out.force[1] * (whirl * t).cos();
        }
    }
    let norm = 2.0 / steps as f64;
    let (kt, ct) = (-a_sin * norm / amp, -a_cos * norm / (amp * whirl));
    let z = |k: f64, c: f64| (k * k + (whirl * c).powi(2)).sqrt();
    let err_dyn = z(dynm.stiffness[1][1] - kt, dynm.damping[1][1] - ct) / z(kt, ct);
    let err_qs = z(qs.stiffness[1][1] - kt, qs.damping[1][1] - ct) / z(kt, ct);
    println!(
        "JFO, whirl 0.5 x spin: time domain K_yy {kt:.5e} N/m, C_yy {ct:.5e} N s/m; dynamic \
         {:.5e}, {:.5e} (impedance error {err_dyn:.2e}); quasi-static {:.5e}, {:.5e} (error \
         {err_qs:.2e})",
        dynm.stiffness[1][1], dynm.damping[1][1], qs.stiffness[1][1], qs.damping[1][1]
    );
    assert!(err_dyn < RTOL_DYNAMIC, "dynamic {err_dyn:e}");
    assert!(err_dyn < 0.5 * err_qs, "the storage term must matter here");
}

// ---------------------------------------------------------------------------------------------
// 4. Precision and starts.
// ---------------------------------------------------------------------------------------------

/// f32 force relative to f64: the f32 default residual tolerance (2e-5), as for the other
/// models in film_properties.rs. Measured 1.2e-6 at most.
const RTOL_F32: f64 = 2e-5;
/// Newton iterations of a cold and of a warm solve (after a 2 % move of the journal) at any
/// of the eccentricities below, both precisions: the active-set iteration of the JFO film
/// converges in a handful (measured 3-4 cold, 1 warm).
const COLD_ITERATIONS: u16 = 8;
const WARM_ITERATIONS: u16 = 4;

fn solve_at<T: Real, const NX: usize, const NY: usize>(
    j: &Journal<T, ElrodAdams<T>, NX, NY>,
    eps: f64,
) -> (FilmOutput<T>, FilmOutput<T>, Box<FilmState<T, NX, NY>>) {
    let (mut s, mut ws) = boxed::<T, NX, NY>(T::from_f64(AMBIENT));
    let opts = SolveOptions::<T>::default();
    let k = kin::<T>(0.1 * PLAIN_CLEARANCE, -eps * PLAIN_CLEARANCE);
    let cold = j.solve(&mut s, &mut ws, &k, &opts).unwrap();
    let mut k2 = k;
    k2.pose.ey = T::from_f64(-1.02 * eps * PLAIN_CLEARANCE);
    let warm = j.solve(&mut s, &mut ws, &k2, &opts).unwrap();
    (cold, warm, s)
}

#[test]
fn single_precision_matches_double_and_starts_converge() {
    const NX: usize = 32;
    const NY: usize = 8;
    let j32 = grooved::<f32, _, NX, NY>(ElrodAdams::new(AMBIENT as f32).unwrap());
    let j64 = grooved::<f64, _, NX, NY>(ElrodAdams::new(AMBIENT).unwrap());
    let mut worst: f64 = 0.0;
    for eps in [0.1, 0.5, 0.8, 0.95] {
        let (c32, w32, s32) = solve_at(&j32, eps);
        let (c64, w64, _) = solve_at(&j64, eps);
        let f = [w32.force[0] as f64, w32.force[1] as f64];
        let rel = norm2([f[0] - w64.force[0], f[1] - w64.force[1]]) / norm2(w64.force);
        worst = worst.max(rel);
        println!(
            "eps {eps}: f64 {:?} N ({} cold, {} warm iterations), f32 {:?} N ({} cold, {} \
             warm): relative difference {rel:.2e}",
            w64.force,
            c64.info.iterations,
            w64.info.iterations,
            w32.force,
            c32.info.iterations,
            w32.info.iterations
        );
        for (c, w) in [
            (c64.info.iterations, w64.info.iterations),
            (c32.info.iterations, w32.info.iterations),
        ] {
            assert!(c <= COLD_ITERATIONS, "eps {eps}: cold {c} iterations");
            assert!(w <= WARM_ITERATIONS, "eps {eps}: warm {w} iterations");
        }
        assert!(w32.info.residual <= 2e-5, "f32 residual");
        let theta = j32.fraction_field(&s32, T_FILM as f32);
        assert!(
            theta.iter().flatten().all(|&v| (0.0..=1.0).contains(&v))
                && s32.pressure.iter().flatten().all(|v| v.is_finite()),
            "eps {eps}: theta outside [0, 1] or a non-finite unknown"
        );
        assert!(w32.fraction_min < 1.0, "precondition: a cavitated zone");
    }
    assert!(worst < RTOL_F32, "f32 off by {worst:e}");
}
