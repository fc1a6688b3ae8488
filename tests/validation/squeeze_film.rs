//! Squeeze-film damper (the outer film of a floating ring): forces of a centred circular
//! orbit (CCO) against the short-bearing closed forms.
//!
//! A journal whirling at ω on a circle of radius e = εc about the bore centre, not spinning,
//! with open ends (ambient pressure at both edges). The short-length (L/D → 0) Reynolds
//! equation `∂/∂z(h³/(12μ) ∂p/∂z) = ∂h/∂t` integrates to `p = 6μ ḣ (z² − L²/4)/h³`, and
//! the radial and tangential forces of the orbit are (e.g. Vance, *Rotordynamics of
//! Turbomachinery*, Wiley 1988, §6; San Andrés, *Squeeze film dampers*, Texas A&M notes,
//! eq. for the short open-end SFD):
//!
//! - 2π film (full film, negative pressures kept):
//!   `F_r = 0`, `F_t = −(μ R L³ ω / c²) · π ε / (1 − ε²)^{3/2}`
//! - π film (Gümbel: only the positive half of the pressure loads the journal):
//!   `F_r = −(μ R L³ ω / c²) · 2 ε² / (1 − ε²)²`,
//!   `F_t = −(μ R L³ ω / c²) · π ε / (2 (1 − ε²)^{3/2})`
//!
//! (`F_r` along the line of centres, positive outwards; `F_t` along the whirl velocity.)
//! The kernel solves the finite-length film, so it approaches the closed forms as L/D → 0;
//! the test checks both the agreement at a small L/D and that the error falls with L/D at
//! the rate of the finite-length correction (∝ (L/D)²).

use core::f64::consts::PI;
use whirl_kernel::fixtures::{self, AMBIENT, OIL_VISCOSITY, TEMPERATURE};
use whirl_kernel::{
    Boundary, Cavitation, CircumferentialGroove, Edges, FilmState, Grid, HalfSommerfeld, Journal,
    Kinematics, PlainBore, Pose, PoseRate, SolveOptions, SwiftStieber, Workspace,
};

const RADIUS: f64 = 0.03;
const CLEARANCE: f64 = 1e-4;
/// Whirl frequency, rad/s (318 Hz: a turbocharger ring's subsynchronous whirl).
const WHIRL: f64 = 2000.0;
const NX: usize = 160;
const NY: usize = 26;

/// (F_r, F_t) of the kernel's film for the CCO at ε, L/D.
fn cco<C: Cavitation<f64>>(cav: C, eps: f64, l_over_d: f64) -> (f64, f64) {
    let width = l_over_d * 2.0 * RADIUS;
    let j = Journal::<f64, _, NX, NY>::new(
        Grid::new(RADIUS, width).unwrap(),
        &PlainBore::new(CLEARANCE).unwrap(),
        cav,
        fixtures::oil(),
        Boundary {
            ambient_pressure: AMBIENT,
            supply_pressure: AMBIENT,
            edges: Edges::Ambient,
        },
    )
    .unwrap();
    let e = eps * CLEARANCE;
    // Journal on +X, moving along +Y (counter-clockwise whirl): radial = X, tangential = Y.
    let k = Kinematics {
        pose: Pose {
            ex: e,
            ..Pose::default()
        },
        rate: PoseRate {
            vy: e * WHIRL,
            ..PoseRate::default()
        },
        omega_journal: 0.0,
        omega_bushing: 0.0,
        temperature: TEMPERATURE,
    };
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    let out = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    (out.force[0], out.force[1])
}

fn scale(l_over_d: f64) -> f64 {
    let l = l_over_d * 2.0 * RADIUS;
    OIL_VISCOSITY * RADIUS * l.powi(3) * WHIRL / CLEARANCE.powi(2)
}

/// Agreement with the short-bearing closed forms at L/D = 1/16: measured 3.4e-3 (ε 0.2) and
/// 5.1e-3 (ε 0.5) for the tangential forces of both films, the finite-length correction
/// (which the closed forms leave out, O((L/D)²)) plus the 160×26 grid's error. Twice that.
const RTOL_SHORT: f64 = 0.01;
/// The radial π-film force comes from the Gümbel cut at the pressure's sign change, which
/// the grid resolves at first order in Δθ: measured 6.4e-3 and 9.0e-3. Twice that.
const RTOL_SHORT_RADIAL: f64 = 0.02;
/// Halving L/D must cut the relative error at least by this factor: the finite-length
/// correction is O((L/D)²), ideally 4; measured 3.5 and 3.0 (the grid's share grows as the
/// correction shrinks).
const MIN_ERROR_RATIO: f64 = 2.5;

#[test]
fn full_film_cco_matches_the_short_bearing_2pi_film() {
    // Cavitation pressure far below anything the orbit produces: a full (2π) film.
    let full = SwiftStieber { p_cav: -1e12 };
    let mut prev: Option<f64> = None;
    for l_over_d in [0.25, 0.125, 0.0625] {
        for eps in [0.2, 0.5] {
            let (fr, ft) = cco(full, eps, l_over_d);
            let s = scale(l_over_d);
            let ft_cf = -s * PI * eps / (1.0 - eps * eps).powf(1.5);
            let et = (ft - ft_cf).abs() / ft_cf.abs();
            println!(
                "2pi film, L/D {l_over_d}, eps {eps}: F_t {ft:.5e} N (short {ft_cf:.5e}), \
                 rel. error {et:.2e}; F_r {fr:.3e} N ({:.1e} of F_t)",
                fr.abs() / ft.abs()
            );
            assert!(
                fr.abs() < 1e-6 * ft.abs(),
                "a full film has no radial force"
            );
            if eps == 0.5 {
                if let Some(p) = prev {
                    assert!(p / et > MIN_ERROR_RATIO, "error {p:e} -> {et:e}");
                }
                prev = Some(et);
            }
            if l_over_d == 0.0625 {
                assert!(et < RTOL_SHORT, "tangential {et:e}");
            }
        }
    }
}

#[test]
fn gumbel_cco_matches_the_short_bearing_pi_film() {
    for eps in [0.2, 0.5] {
        let l_over_d = 0.0625;
        let (fr, ft) = cco(HalfSommerfeld, eps, l_over_d);
        let s = scale(l_over_d);
        let fr_cf = -s * 2.0 * eps * eps / (1.0 - eps * eps).powi(2);
        let ft_cf = -s * PI * eps / (2.0 * (1.0 - eps * eps).powf(1.5));
        let (er, et) = (
            (fr - fr_cf).abs() / fr_cf.abs(),
            (ft - ft_cf).abs() / ft_cf.abs(),
        );
        println!(
            "pi film, L/D {l_over_d}, eps {eps}: F_r {fr:.5e} N (short {fr_cf:.5e}, error \
             {er:.2e}), F_t {ft:.5e} N (short {ft_cf:.5e}, error {et:.2e})"
        );
        assert!(et < RTOL_SHORT, "tangential {et:e}");
        assert!(er < RTOL_SHORT_RADIAL, "radial {er:e}");
    }
}

// ---------------------------------------------------------------------------------------------
// A squeeze-film damper split by a circumferential supply groove damps like its two lands.
// ---------------------------------------------------------------------------------------------

/// The reference turbocharger's outer film: R 30 mm, B 20 mm, a 4 mm groove 0.5 mm deep at
/// mid-width (held at the supply pressure), c 70 µm; each land is 8 mm wide.
const SFD_RADIUS: f64 = 0.03;
const SFD_WIDTH: f64 = 0.02;
const SFD_GROOVE: f64 = 0.004;
const SFD_GROOVE_DEPTH: f64 = 5e-4;
const SFD_CLEARANCE: f64 = 7e-5;
const SFD_SUPPLY: f64 = 3e5;
/// Damping of the grooved damper against twice a land's on the coarsest grid (32 x 8, a
/// cell 2.9 mm wide against the 8 mm land), the acceptance of the film-fidelity work. The
/// groove's edge is the land's Dirichlet point (face conductances, the land node's volume
/// and the force integral end there) and the axial end corrections integrate the land's
/// parabola exactly: measured −0.22 % at 32 x 8, −0.08 % at 48 x 10, −0.10 % at 80 x 13 and
/// 160 x 26. (The edge on the faces alone gave −2.4 / +3.0 / −0.4 / −0.9 %, errors that
/// partly cancelled; with the volumes and force integral right but the trapezoidal rule
/// across the width, −11.5 / −6.8 / −4.0 / −0.9 %: its `(Δy/L)²`. Before the groove's
/// edge entered the faces: −71 / −47 / −45 / −27 %.)
const RTOL_TWO_LANDS_COARSE: f64 = 0.10;
/// ... and on the finer grids (48 x 10 and up).
const RTOL_TWO_LANDS: f64 = 0.05;
/// A land (L/D = 0.133) against the short-bearing closed form π μ R L³/c³ of a centred
/// full-film damper: the finite-length correction O((L/D)²) is ~4x the 0.5-1 % measured at
/// L/D = 1/16 (see above), so a few percent.
const RTOL_LAND_SHORT: f64 = 0.05;

/// Direct damping c_xx (N s/m) of a centred, non-spinning full film of width `width` on the
/// grid NX x NY: grooved (`groove` m wide at mid-width, held at the supply pressure) or a
/// plain land with both ends at fixed pressure.
fn centred_damping<const NX: usize, const NY: usize>(width: f64, groove: Option<f64>) -> f64 {
    let grid = Grid::<f64, NX, NY>::new(SFD_RADIUS, width).unwrap();
    let bore = PlainBore::new(SFD_CLEARANCE).unwrap();
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: SFD_SUPPLY,
        edges: Edges::Ambient,
    };
    let full = SwiftStieber { p_cav: -1e12 };
    let j = match groove {
        Some(w) => Journal::new(
            grid,
            &CircumferentialGroove {
                bore,
                width: w,
                depth: SFD_GROOVE_DEPTH,
            },
            full,
            fixtures::oil(),
            boundary,
        ),
        None => Journal::new(grid, &bore, full, fixtures::oil(), boundary),
    }
    .unwrap();
    let k = Kinematics::steady(Pose::default(), 0.0, TEMPERATURE);
    let opts = SolveOptions::default();
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    j.solve(&mut s, &mut ws, &k, &opts).unwrap();
    j.coefficients(&s, &mut ws, &k, &opts).unwrap().damping[0][0]
}

#[test]
fn grooved_damper_damps_like_its_two_lands() {
    let land = 0.5 * (SFD_WIDTH - SFD_GROOVE);
    let two_lands = 2.0 * centred_damping::<160, 26>(land, None);
    let short = 2.0 * PI * OIL_VISCOSITY * SFD_RADIUS * land.powi(3) / SFD_CLEARANCE.powi(3);
    let e_short = (two_lands - short).abs() / short;
    println!(
        "two 8 mm lands, 160x26: {two_lands:.4e} N s/m (short-bearing {short:.4e}, {e_short:.2e})"
    );
    assert!(e_short < RTOL_LAND_SHORT, "land vs closed form {e_short:e}");
    let grooved = [
        (
            "32x8",
            centred_damping::<32, 8>(SFD_WIDTH, Some(SFD_GROOVE)),
        ),
        (
            "48x10",
            centred_damping::<48, 10>(SFD_WIDTH, Some(SFD_GROOVE)),
        ),
        (
            "80x13",
            centred_damping::<80, 13>(SFD_WIDTH, Some(SFD_GROOVE)),
        ),
        (
            "160x26",
            centred_damping::<160, 26>(SFD_WIDTH, Some(SFD_GROOVE)),
        ),
    ];
    let mut errors = Vec::new();
    for (name, c) in grooved {
        let e = (c - two_lands) / two_lands;
        println!(
            "grooved damper {name}: {c:.4e} N s/m, {:+.2} % of two lands",
            100.0 * e
        );
        errors.push((name, e));
    }
    for &(name, e) in &errors {
        let tol = if name == "32x8" {
            RTOL_TWO_LANDS_COARSE
        } else {
            RTOL_TWO_LANDS
        };
        assert!(e.abs() < tol, "{name}: {e:+.3e}");
    }
    let errors: Vec<f64> = errors.iter().map(|e| e.1.abs()).collect();
    assert!(
        errors[3] < errors[0],
        "the error falls with refinement: {errors:?}"
    );
}
