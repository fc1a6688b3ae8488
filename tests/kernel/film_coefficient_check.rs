//! The kernel's linearised coefficients (`Journal::coefficients_translational`: the Newton
//! Jacobian at the converged state, row kinds frozen) against the derivative of the force of
//! fully re-solved films whose cavitation boundary is free to move.
//!
//! `film_properties.rs` checks the same coefficients with steps so small that no node changes
//! kind (asserted there): both sides are then derivatives of one smooth discrete function and
//! agree to 1e-9. Here the steps move the rupture line, the saturation front, the
//! half-Sommerfeld clip line and the drained edges by several nodes, so the finite
//! differences see whatever the frozen rows leave out.
//!
//! # Cases
//!
//! Every cavitation model (generic over `C: Cavitation<f64>`: one `model_tests!` line each)
//! on three bores of the plain test journal's size (R = 25 mm, B = 25 mm, η = 0.02 Pa·s,
//! 6000 rpm), at ε = 0.2, 0.4, 0.6, 0.8:
//!
//! - plain bore, c = 50 µm, ambient edges;
//! - two axial supply grooves at 0° and 180° (the horizontal split line, 90° either side of the
//!   vertical load line), 20° span, 70 % of the width, 0.2 mm deep, fed at 2 bar; free-draining
//!   edges (only the two-phase model drains; the others keep ambient edges);
//! - three-lobe bore, preload 0.5, lobe clearance 100 µm (so the bearing clearance
//!   c_b = c_l(1 − m) = 50 µm and ε = e/c_b), lobes centred at 90°, 210°, 330° (the load
//!   between the two lower lobes), ambient edges.
//!
//! The static load is vertical, W along −Y (gravity): the journal sits at eccentricity ε·c_b
//! along the attitude angle where the film force points along +Y, found per case by a secant
//! iteration on the force's direction. Velocities are perturbed about zero (a steady journal).
//!
//! Grid 80 × 13 for every case; two cases where the finite differences need a finer grid are
//! repeated on one ([`RTOL_CLIP_THREE_LOBE_80`], [`RTOL_POCKET_80`]).
//!
//! # The finite differences
//!
//! Each column (e_X, e_Y, v_X, v_Y) is sampled at `±t_k`, `t_k = k·step`, k = 1..=samples
//! ([`Window`]; the displacement in units of c_b, the velocity in units of c_b·ω), each sample
//! a full solve warm-started from the base state with every row kind free (re-decided from the
//! first iteration). Every sample's drained edges are checked against the edge rule, and the
//! largest steps are re-solved cold (the same force where no edge drains; see
//! [`RTOL_EDGE_BRANCHES`] where edges drain). The odd part `g(t) = −(F(t) − F(−t))/2` is
//! piecewise smooth in `t` (a kink where a node switches kind, a small step where an edge
//! switches between held and draining), so no single step is trusted: a least-squares fit
//! `g ≈ d₁t + d₃t³ + d₅t⁵` over all samples (a Richardson extrapolation averaged over all the
//! step sizes; fitting `g` rather than the secant `g/t` keeps the smallest steps, which see
//! only the local piece of the discrete force, from dominating) gives the free-boundary
//! derivative `d₁`, and `g ≈ d₁t + d₃t³` over the first half of the samples a second estimate.
//! Their difference (relative to the matrix, as below) bounds the finite-difference error and
//! must be below [`RTOL_FD_CONVERGED`]. The table prints, per case, how many nodes of the base
//! state changed kind at the largest steps (most of them on the cavitation boundary; one
//! rupture line crosses the 11 interior rows of the 80 × 13 grid).
//!
//! # Error measure
//!
//! `max |K_an − K_fd| / max |K_fd|` over the translational 2×2 block (cross-coupled entries
//! can be small, so each is judged against the block), the same for C. Tolerance
//! [`RTOL_FREE_BOUNDARY`]. The table of all errors is printed
//! (`cargo test --test kernel film_coefficient_check -- --nocapture`).

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Edges, FilmOutput, FilmState, Grid, Grooved, HalfSommerfeld,
    Journal, Kinematics, Multilobe, PlainBore, Pose, SolveOptions, SwiftStieber, Treatment,
    Workspace,
};

/// Journal speed, rad/s (6000 rpm).
const OMEGA: f64 = 6000.0 / 60.0 * TAU;
/// Film temperature, K.
const T_FILM: f64 = fixtures::TEMPERATURE;
/// Bearing clearance of all three bores (the three-lobe bore's c_l(1 − m)), m: ε = e/C_B.
const C_B: f64 = PLAIN_CLEARANCE;
/// Eccentricity ratios.
const EPS: [f64; 4] = [0.2, 0.4, 0.6, 0.8];
/// Residual tolerance of every solve here: its force noise over the smallest step
/// (1e-12 / 5e-4) is negligible against the tolerances.
const SOLVE_TOLERANCE: f64 = 1e-12;

/// Sample steps of the finite differences: `samples` steps of `step` per sign, in units of
/// c_b (displacement) or c_b·ω (velocity).
#[derive(Clone, Copy)]
struct Window {
    step: f64,
    samples: usize,
}

/// ±0.08 (ε ± 0.08, a squeeze velocity up to 0.08·c_b·ω) in 32 steps: wide enough that the
/// boundary moves by several nodes of the 80 × 13 grid and the kinks average out, narrow
/// enough for a quintic odd trend; the steps resolve the kinks (a node switches every
/// ~0.002–0.02).
const WIDE: Window = Window {
    step: 0.0025,
    samples: 32,
};
/// ±0.006 in 12 steps, on a finer grid: for a film whose force bends on a scale the wide
/// window cannot resolve ([`RTOL_POCKET_80`]).
const LOCAL: Window = Window {
    step: 0.0005,
    samples: 12,
};

/// Analytic against free-boundary finite differences, relative to the block (above). The two
/// agree in the continuum limit (a Swift-Stieber rupture boundary has p = p_cav and ∂p/∂n = 0,
/// so its motion changes the force at second order; the two-phase F(p) is continuous, with its
/// slope in the Jacobian; the clipped load pressure is zero on the clip line); the discrete
/// force is only
/// piecewise smooth, and 2 % is the budget for that discretisation error (measured at 80 × 13,
/// outside the two cases below, up to 1.9 %: Swift-Stieber, three-lobe, ε = 0.2, C; the
/// worst of these within 0.4 % on 160 × 25 with small steps, [`FINE_CASES`]). A missing term
/// of the sensitivity solve (a wrong right-hand side, a dropped fraction slope) shows as tens
/// of per cent.
const RTOL_FREE_BOUNDARY: f64 = 0.02;
/// The two finite-difference estimates (all samples, quintic; the first half, cubic) must
/// agree to half the tolerance, so that a pass or a failure of the comparison is the
/// coefficients' and not the differences'.
const RTOL_FD_CONVERGED: f64 = 0.01;

/// Half-Sommerfeld on the three-lobe bore at 80 × 13: its own tolerances, for errors and for
/// the finite differences' convergence. The reported force clips whole nodes, the
/// coefficients weight the cells the clip line crosses by their positive share (sub-cell,
/// second order: `load_slope` in the kernel). The clip lines of this film move slowly (at
/// ε = 0.8 they sit at 131° and 314° and move 1.5° per 0.04·c_b; a cell is 4.5°), so over the
/// whole ±0.08 window they cross about one cell: the differences see mostly the node-wise
/// clip's derivative, first order in Δθ, and its kinks do not average out (measured: K off
/// by 2.2 % at ε = 0.8, spread up to 1.2 %). The same films at 160 × 13 meet the common
/// tolerances (their own test; measured within 0.7 %, spread 0.6 %).
const RTOL_CLIP_THREE_LOBE_80: f64 = 0.03;
/// See [`RTOL_CLIP_THREE_LOBE_80`].
const RTOL_FD_CLIP_THREE_LOBE_80: f64 = 0.015;
/// The two-groove bore at ε = 0.4, every model, at 80 × 13: its own tolerance. The static
/// pose sits next to a change of the cavitation zone's topology: the sub-ambient (cavitated)
/// pocket between the minimum gap (328°) and the downstream groove at 0° spans the width at
/// v_X = −0.01·c_b·ω; at rest it is left only near the edges (half-Sommerfeld, Swift-Stieber)
/// or still spans the width (two-phase, which opens at mid-width by +0.01·c_b·ω; maps of the
/// node kinds on 160 × 25). The damping force bends on that scale (its secant slope is linear
/// in the step beyond ~0.005·c_b·ω, on every grid tried from 80 × 13 to 320 × 25), so the
/// wide window measures a secant across the change, not the derivative at rest (C off by up
/// to 2.4 %; 3.1 % two-phase since the grooves are held at supply pressure up to their true
/// edges, which moves the pocket's closing by a fraction of a cell). A window of ±0.006, on
/// a grid fine enough that its few switched nodes do not dominate (160 × 25), meets the
/// common tolerances ([`FINE_CASES`]: measured within 0.12 %).
const RTOL_POCKET_80: f64 = 0.04;

/// A cold solve and the warm-started solve of the same perturbed film, where neither drains
/// an edge: the same discrete problem to the solve tolerance (measured 1e-13), so the warm
/// start is not stuck on the base state's rows.
const RTOL_WARM_COLD: f64 = 1e-8;
/// The same where edges drain (the two-phase film of the grooved bore): the edge rule (drain
/// where the neighbouring node is below ambient) admits more than one consistent set of
/// drained edges, so a warm and a cold solve can settle on sets that differ by a few edge
/// nodes (both consistent with the rule: asserted), and their forces differ by that
/// hysteresis (measured up to 3.3e-3 of the force at the largest steps, 2 to 6 edge nodes).
/// Over the ±0.08 window that is a few tenths of a per cent of the coefficients.
const RTOL_EDGE_BRANCHES: f64 = 1e-2;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Bore {
    Plain,
    TwoGrooves,
    ThreeLobe,
}

const BORES: [Bore; 3] = [Bore::Plain, Bore::TwoGrooves, Bore::ThreeLobe];

fn journal<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    bore: Bore,
    cav: C,
) -> Journal<f64, C, NX, NY> {
    let grid = Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap();
    let deg = PI / 180.0;
    match bore {
        Bore::Plain => fixtures::plain_journal(cav).unwrap(),
        Bore::TwoGrooves => {
            let groove = |centre: f64| AxialGroove {
                centre: centre * deg,
                span: 20.0 * deg,
                length: 0.7 * PLAIN_WIDTH,
                depth: 2e-4,
            };
            let grooves = [groove(0.0), groove(180.0)];
            let gap = Grooved {
                bore: PlainBore::new(C_B).unwrap(),
                grooves: &grooves,
            };
            let boundary = Boundary {
                ambient_pressure: AMBIENT,
                supply_pressure: 2e5,
                edges: Edges::FreeDraining,
            };
            Journal::new(grid, &gap, cav, fixtures::oil(), boundary).unwrap()
        }
        Bore::ThreeLobe => {
            let gap = Multilobe::new(3, 2.0 * C_B, 0.5, FRAC_PI_2).unwrap();
            Journal::new(grid, &gap, cav, fixtures::oil(), fixtures::ambient()).unwrap()
        }
    }
}

fn opts() -> SolveOptions<f64> {
    SolveOptions {
        tolerance: SOLVE_TOLERANCE,
        ..SolveOptions::default()
    }
}

fn kin_at(e: f64, psi: f64) -> Kinematics<f64> {
    Kinematics::steady(
        Pose {
            ex: e * psi.cos(),
            ey: e * psi.sin(),
            gx: 0.0,
            gy: 0.0,
        },
        OMEGA,
        T_FILM,
    )
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

/// The pose at eccentricity `eps·c_b` whose film force points along +Y (it carries a load
/// along −Y), solved into `s`: a secant iteration on the force direction (for a plain bore the
/// direction turns with the pose one to one, so it converges in a few steps everywhere here).
fn attitude<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    eps: f64,
    s: &mut FilmState<f64, NX, NY>,
    ws: &mut Workspace<f64, NX, NY>,
) -> Kinematics<f64> {
    let e = eps * C_B;
    let mut last = f64::NAN;
    let mut miss = |psi: f64| {
        let k = kin_at(e, psi);
        // A warm start after the secant's first step (a turn of ~15°) can stall on the finer
        // two-phase grids (measured: 160 × 25, ε = 0.8, residual 1.2e-2 after 50 iterations);
        // the cold start converges.
        let o = match j.solve(s, ws, &k, &opts()) {
            Ok(o) => o,
            Err(err) => {
                println!(
                    "note: eps {eps}: warm solve at {:.2} deg from {:.2} deg: {err:?}; cold",
                    psi.to_degrees(),
                    last.to_degrees()
                );
                s.reset();
                j.solve(s, ws, &k, &opts()).unwrap()
            }
        };
        last = psi;
        wrap(o.force[1].atan2(o.force[0]) - FRAC_PI_2)
    };
    // First guess: an attitude of 45° (the journal 45° past the bottom, with the rotation).
    let mut a = -FRAC_PI_2 + FRAC_PI_4;
    let mut ma = miss(a);
    let mut b = a - ma;
    for _ in 0..30 {
        let mb = miss(b);
        if mb.abs() < 1e-12 {
            return kin_at(e, b);
        }
        let slope = if mb != ma { (mb - ma) / (b - a) } else { 1.0 };
        (a, ma) = (b, mb);
        b -= mb / slope;
    }
    panic!("attitude angle not found at eps {eps}");
}

/// Whether an edge node is draining (not held at ambient).
fn drained(p: f64) -> bool {
    (p - AMBIENT).abs() > 1e-9 * AMBIENT
}

/// Node kinds of a state, for counting how far the boundary moved: bit 0 lubricant fraction
/// below 1, bit 1 on the model's floor (cavitated), bit 2 load pressure clipped; edge nodes:
/// 8 where draining.
fn kinds<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    s: &FilmState<f64, NX, NY>,
) -> [[u8; NY]; NX] {
    let mut k = [[0u8; NY]; NX];
    let tiny = 1e-9 * AMBIENT;
    for (ki, pi) in k.iter_mut().zip(s.pressure.iter()) {
        for (jj, (kv, &p)) in ki.iter_mut().zip(pi.iter()).enumerate() {
            let g = p - AMBIENT;
            *kv = if jj == 0 || jj == NY - 1 {
                if drained(p) { 8 } else { 0 }
            } else {
                let mut c = 0;
                if j.cavitation.fraction(p, T_FILM).f < 1.0 {
                    c |= 1;
                }
                if j.cavitation.floor().is_some_and(|fl| p <= fl + tiny) {
                    c |= 2;
                }
                if j.cavitation.load_pressure(g) != g {
                    c |= 4;
                }
                c
            };
        }
    }
    k
}

fn switched<const NX: usize, const NY: usize>(a: &[[u8; NY]; NX], b: &[[u8; NY]; NX]) -> usize {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .filter(|(x, y)| x != y)
        .count()
}

/// Whether every edge node of a converged state obeys the kernel's edge rule: draining
/// exactly where its interior neighbour is below ambient (free-draining films; elsewhere no
/// edge drains).
fn edges_obey_the_rule<const NX: usize, const NY: usize>(
    s: &FilmState<f64, NX, NY>,
    drains: bool,
) -> bool {
    s.pressure.iter().all(|c| {
        [(c[0], c[1]), (c[NY - 1], c[NY - 2])]
            .iter()
            .all(|&(edge, next)| drained(edge) == (drains && next < AMBIENT))
    })
}

/// Least-squares fit of the odd part `g(t) ≈ Σ d_p t^p` (odd powers `pw`, t scaled by the
/// window) to the first `n` samples: `d₁`.
fn slope_at_zero(ts: &[f64], g: &[f64], n: usize, pw: &[i32]) -> f64 {
    let h = ts[n - 1];
    let m = pw.len();
    let mut a = [[0.0; 3]; 3];
    let mut r = [0.0; 3];
    for (&t, &gv) in ts.iter().zip(g).take(n) {
        let mut phi = [0.0; 3];
        for (v, &p) in phi.iter_mut().zip(pw) {
            *v = (t / h).powi(p);
        }
        for p in 0..m {
            for q in 0..m {
                a[p][q] += phi[p] * phi[q];
            }
            r[p] += phi[p] * gv;
        }
    }
    // Gaussian elimination of the (symmetric positive definite) normal equations.
    for k in 0..m {
        for i in k + 1..m {
            let f = a[i][k] / a[k][k];
            let pivot_row = a[k];
            for (x, y) in a[i][k..m].iter_mut().zip(&pivot_row[k..m]) {
                *x -= f * y;
            }
            r[i] -= f * r[k];
        }
    }
    let mut x = [0.0; 3];
    for k in (0..m).rev() {
        let s: f64 = (k + 1..m).map(|q| a[k][q] * x[q]).sum();
        x[k] = (r[k] - s) / a[k][k];
    }
    x[0] / h
}

/// `max |a − b| / max |b|` over a 2×2 block.
fn block_error(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let mut scale: f64 = 0.0;
    let mut err: f64 = 0.0;
    for (ra, rb) in a.iter().zip(b) {
        for (&x, &y) in ra.iter().zip(rb) {
            scale = scale.max(y.abs());
            err = err.max((x - y).abs());
        }
    }
    err / scale
}

/// Free-boundary finite differences of one case.
struct FreeBoundary {
    /// K and C (2×2) from all samples.
    k: [[f64; 2]; 2],
    c: [[f64; 2]; 2],
    /// Relative difference from the estimate of the first half of the samples.
    spread_k: f64,
    spread_c: f64,
    /// Most nodes switched at the largest steps (both signs) by a displacement column, by a
    /// velocity column.
    switched_e: usize,
    switched_v: usize,
    /// Largest force difference of a warm and a cold solve of the largest steps, relative.
    warm_cold: f64,
}

fn free_boundary<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    base: &FilmState<f64, NX, NY>,
    k0: &Kinematics<f64>,
    win: Window,
) -> FreeBoundary {
    let n = win.samples;
    let ts: Vec<f64> = (1..=n).map(|k| k as f64 * win.step).collect();
    let base_kinds = kinds(j, base);
    // The kernel's rule (`Journal::new`): free-draining edges drain for the models that
    // release gas, the others keep ambient edges.
    let drains = j.boundary.edges == Edges::FreeDraining && C::TREATMENT == Treatment::Fraction;
    let mut ws = Box::new(Workspace::new());
    let mut s = Box::new(*base);
    let mut all = [[0.0; 4]; 2];
    let mut half = [[0.0; 4]; 2];
    let mut moved = [0usize; 4];
    let mut warm_cold: f64 = 0.0;
    for q in 0..4 {
        let unit = if q < 2 { C_B } else { C_B * OMEGA };
        let perturbed = |t: f64| {
            let mut k = *k0;
            let d = t * unit;
            match q {
                0 => k.pose.ex += d,
                1 => k.pose.ey += d,
                2 => k.rate.vx += d,
                _ => k.rate.vy += d,
            }
            k
        };
        let mut g = [vec![], vec![]];
        for (m, &t) in ts.iter().enumerate() {
            let mut f = [[0.0; 2]; 2];
            for (side, sign) in [1.0, -1.0].into_iter().enumerate() {
                *s = *base;
                let kq = perturbed(sign * t);
                let o = j.solve(&mut s, &mut ws, &kq, &opts()).unwrap();
                assert!(
                    edges_obey_the_rule(&s, drains),
                    "a re-solved film breaks the edge rule"
                );
                f[side] = o.force;
                if m + 1 == n {
                    moved[q] += switched(&base_kinds, &kinds(j, &s));
                    let mut cold = Box::new(FilmState::new(AMBIENT));
                    let oc = j.solve(&mut cold, &mut ws, &kq, &opts()).unwrap();
                    assert!(edges_obey_the_rule(&cold, drains));
                    warm_cold = warm_cold.max(force_difference(&o, &oc));
                }
            }
            for (a, ga) in g.iter_mut().enumerate() {
                ga.push(-(f[0][a] - f[1][a]) / (2.0 * unit));
            }
        }
        for a in 0..2 {
            all[a][q] = slope_at_zero(&ts, &g[a], n, &[1, 3, 5]);
            half[a][q] = slope_at_zero(&ts, &g[a], n / 2, &[1, 3]);
        }
    }
    let block =
        |m: &[[f64; 4]; 2], off: usize| [[m[0][off], m[0][off + 1]], [m[1][off], m[1][off + 1]]];
    let (k, c) = (block(&all, 0), block(&all, 2));
    FreeBoundary {
        k,
        c,
        spread_k: block_error(&block(&half, 0), &k),
        spread_c: block_error(&block(&half, 2), &c),
        switched_e: moved[0].max(moved[1]),
        switched_v: moved[2].max(moved[3]),
        warm_cold,
    }
}

/// `|F_a − F_b| / |F_a|`.
fn force_difference(a: &FilmOutput<f64>, b: &FilmOutput<f64>) -> f64 {
    (a.force[0] - b.force[0]).hypot(a.force[1] - b.force[1]) / a.force[0].hypot(a.force[1])
}

/// Whether the model clips the load pressure (half-Sommerfeld), as the kernel decides it.
fn clips<C: Cavitation<f64>>(cav: &C) -> bool {
    cav.load_pressure(-1.0) == 0.0
}

/// Tolerances of one case: the coefficients' error and the finite differences' spread.
#[derive(Clone, Copy)]
struct Tolerance {
    error: f64,
    fd: f64,
}

const COMMON: Tolerance = Tolerance {
    error: RTOL_FREE_BOUNDARY,
    fd: RTOL_FD_CONVERGED,
};

/// The tolerances at 80 × 13, with the two documented exceptions.
fn tolerance_80(clip: bool, bore: Bore, eps: f64) -> Tolerance {
    if clip && bore == Bore::ThreeLobe {
        Tolerance {
            error: RTOL_CLIP_THREE_LOBE_80,
            fd: RTOL_FD_CLIP_THREE_LOBE_80,
        }
    } else if bore == Bore::TwoGrooves && eps == 0.4 {
        Tolerance {
            error: RTOL_POCKET_80,
            ..COMMON
        }
    } else {
        COMMON
    }
}

/// One row of the table.
struct Row {
    bore: Bore,
    eps: f64,
    psi_deg: f64,
    err_k: f64,
    err_c: f64,
    fd: FreeBoundary,
    tol: Tolerance,
}

/// The cases `(bore, ε)` of one model on one grid with one window: the table, then the
/// assertions.
fn check_model<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    label: &str,
    cav: C,
    cases: &[(Bore, f64)],
    win: Window,
    tolerance: impl Fn(Bore, f64) -> Tolerance,
) {
    let mut rows = Vec::new();
    for &(bore, eps) in cases {
        let j = journal::<_, NX, NY>(bore, cav);
        let mut s = Box::new(FilmState::new(AMBIENT));
        let mut ws = Box::new(Workspace::new());
        let k0 = attitude(&j, eps, &mut s, &mut ws);
        let an = j
            .coefficients_translational(&s, &mut ws, &k0, &opts())
            .unwrap();
        let fd = free_boundary(&j, &s, &k0, win);
        let block = |m: &[[f64; 4]; 4]| [[m[0][0], m[0][1]], [m[1][0], m[1][1]]];
        rows.push(Row {
            bore,
            eps,
            psi_deg: k0.pose.ey.atan2(k0.pose.ex).to_degrees(),
            err_k: block_error(&block(&an.stiffness), &fd.k),
            err_c: block_error(&block(&an.damping), &fd.c),
            fd,
            tol: tolerance(bore, eps),
        });
    }
    let window = win.step * win.samples as f64;
    let mut table = format!(
        "{label}, {NX}x{NY}, window +-{window}: analytic K, C against free-boundary finite \
         differences, max |an - fd| / max |fd| (FD: spread of the two estimates; switched: \
         nodes changed kind at the largest steps, displacement / velocity; warm-cold: force \
         difference of a warm and a cold solve)\n\
         {:<11} {:>4} {:>8} {:>9} {:>8} {:>9} {:>8} {:>9} {:>9} {:>10}\n",
        "bore",
        "eps",
        "psi deg",
        "err K",
        "FD K",
        "err C",
        "FD C",
        "switched",
        "warm-cold",
        "tol err/FD"
    );
    for r in &rows {
        table += &format!(
            "{:<11} {:>4} {:>8.2} {:>9.2e} {:>8.1e} {:>9.2e} {:>8.1e} {:>9} {:>9.1e} {:>10}\n",
            format!("{:?}", r.bore),
            r.eps,
            r.psi_deg,
            r.err_k,
            r.fd.spread_k,
            r.err_c,
            r.fd.spread_c,
            format!("{}/{}", r.fd.switched_e, r.fd.switched_v),
            r.fd.warm_cold,
            format!("{}%/{}%", r.tol.error * 100.0, r.tol.fd * 100.0),
        );
    }
    println!("{table}");
    for r in &rows {
        let case = format!("{label} {:?} eps {} ({NX}x{NY})", r.bore, r.eps);
        assert!(
            r.fd.spread_k < r.tol.fd && r.fd.spread_c < r.tol.fd,
            "{case}: finite differences not converged (spread K {:e}, C {:e})",
            r.fd.spread_k,
            r.fd.spread_c
        );
        assert!(
            r.fd.switched_e > 0 && r.fd.switched_v > 0,
            "{case}: precondition: the steps must move the boundary"
        );
        let branches = if r.bore == Bore::TwoGrooves {
            RTOL_EDGE_BRANCHES
        } else {
            RTOL_WARM_COLD
        };
        assert!(
            r.fd.warm_cold < branches,
            "{case}: warm and cold solves differ by {:e} of the force",
            r.fd.warm_cold
        );
        assert!(r.err_k < r.tol.error, "{case}: K off by {:e}", r.err_k);
        assert!(r.err_c < r.tol.error, "{case}: C off by {:e}", r.err_c);
    }
}

/// The cases of the fine-grid check with small steps (160 × 25, [`LOCAL`]): the two-groove
/// film at ε = 0.4 ([`RTOL_POCKET_80`]) for every model, and for the models that do not clip
/// three of the cases with the largest 80 × 13 errors (Swift-Stieber: its next three, 1.9 %,
/// 1.8 %, 1.6 % in C; two-phase: 1.4 %, its largest, 1.1 %, 1.1 %; measured on 160 × 25
/// within 0.4 %). Their 80 × 13 differences are the discrete boundary's:
/// with the finer grid's smaller kinks a small window resolves the derivative at the pose, and
/// the boundary still moves by tens of nodes. A clipping model is checked in the wide window
/// only, but at the pocket: with ±0.006 its clip line crosses a few nodes, and the
/// differences see the node-wise clip's derivative (measured 2.1–2.3 % off in C at
/// ε = 0.8 on 160 × 25, for all three bores), not the trend.
const FINE_CASES: [(Bore, f64); 4] = [
    (Bore::TwoGrooves, 0.4),
    (Bore::ThreeLobe, 0.2),
    (Bore::Plain, 0.8),
    (Bore::TwoGrooves, 0.8),
];

/// The checks of one cavitation model, in a module of their own: all bores and ε at 80 × 13
/// (`free_boundary`), and [`FINE_CASES`] in the small window on 160 × 25
/// (`fine_grid_small_steps`). Adding a model is one line.
macro_rules! model_tests {
    ($module:ident, $label:expr, $cav:expr) => {
        mod $module {
            use super::*;

            #[test]
            fn free_boundary() {
                let cav = $cav;
                let clip = clips(&cav);
                let cases: Vec<_> = BORES
                    .iter()
                    .flat_map(|&b| EPS.iter().map(move |&e| (b, e)))
                    .collect();
                check_model::<_, 80, 13>($label, cav, &cases, WIDE, |bore, eps| {
                    tolerance_80(clip, bore, eps)
                });
            }

            #[test]
            fn fine_grid_small_steps() {
                let cav = $cav;
                let cases: &[(Bore, f64)] = if clips(&cav) {
                    &FINE_CASES[..1]
                } else {
                    &FINE_CASES
                };
                check_model::<_, 160, 25>($label, cav, cases, LOCAL, |_, _| COMMON);
            }
        }
    };
}

model_tests!(two_phase, "two-phase", fixtures::two_phase::<f64>());
model_tests!(
    swift_stieber,
    "Swift-Stieber",
    SwiftStieber { p_cav: AMBIENT }
);
model_tests!(half_sommerfeld, "half-Sommerfeld", HalfSommerfeld);

/// The half-Sommerfeld three-lobe films, which have their own tolerances at 80 × 13
/// ([`RTOL_CLIP_THREE_LOBE_80`]), meet the common ones on a grid twice as fine around.
#[test]
fn half_sommerfeld_three_lobe_at_160_cells() {
    let cases = EPS.map(|e| (Bore::ThreeLobe, e));
    check_model::<_, 160, 13>("half-Sommerfeld", HalfSommerfeld, &cases, WIDE, |_, _| {
        COMMON
    });
}
