//! Rotor finite elements against closed forms.
//!
//! Sources and frames:
//! - Euler-Bernoulli beams: `omega_n = (beta_n L)^2 sqrt(E I / (rho A L^4))`, pinned-pinned
//!   `beta_n L = n pi`, free-free `beta_n L = 4.730041, 7.853205, 10.995608` (Blevins, *Formulas
//!   for natural frequency and mode shape*, table 8-1).
//! - Timoshenko pinned-pinned beam (Timoshenko 1921; Han, Benaroya & Wei 1999, eq. 52): with
//!   `k = n pi / L`, `omega^2` is the smaller root of
//!   `(rho^2 I / (kappa G)) w^4 - (rho A + rho I k^2 (1 + E / (kappa G))) w^2 + E I k^4 = 0`.
//!   The sine modes satisfy the Timoshenko pinned conditions exactly, so only discretisation
//!   error remains.
//! - Jeffcott rotor: massless shaft, central disk m, `omega = sqrt(k / m)` with the mid-span
//!   stiffness `1 / k = L^3 / (48 E I) + L / (4 kappa G A) + 1 / (2 k_b)` (bending, shear, the
//!   two bearings in series).
//! - Overhung disk (cantilever shaft, disk at the tip, Friswell et al. 2010, §3.6): per plane
//!   the tip flexibility for (force, moment) -> (deflection, rotation) of a Timoshenko beam is
//!   `[[L^3/3EI + L/(kappa G A), L^2/2EI], [L^2/2EI, L/EI]]`, plus the compliance of the
//!   elastic clamp (translation k_c, tilt k_t). In circular whirl at signed frequency `w`
//!   (positive: forward) the 2-DOF model gives
//!   `det [[k11 - m w^2, k12], [k12, k22 - I_d w^2 + I_p Omega w]] = 0`, a quartic in `w`.
//!
//! Frame mapping: the closed forms are planar; the FE rotor has `x` and `y` planes, so every
//! planar frequency appears twice (a degenerate pair) at zero speed.

use whirl::sim::rotor::faer::Mat;
use whirl::sim::rotor::{
    Direction, Disk, Dof, LinearBearing, Material, ModalOptions, NodeId, RAD_PER_S_PER_RPM,
    Reduction, Rotor, ShaftElement, Whirl, campbell, modal, undamped_frequencies,
};

const PI: f64 = core::f64::consts::PI;

/// Free-free and pinned-pinned slender beam (L/d = 100) against Euler-Bernoulli: the
/// Timoshenko element adds shear and rotary inertia, which lower mode n by about
/// `(1 + E/(kappa G)) (beta_n r_g)^2 / 2` (r_g = d/4): 2.5e-4 for the first mode and 1.4e-3
/// for the third. 40 elements make the discretisation error < 1e-6.
const RTOL_EULER_BERNOULLI: f64 = 2e-3;
/// An undamped model has purely imaginary eigenvalues; the non-symmetric eigen-solution leaves
/// real parts of ~1e-9 |lambda| (measured 6e-9 as log dec).
const LOG_DEC_ROUND_OFF: f64 = 1e-7;
/// 80 elements on the stubby beam (L/d = 5): once shear dominates an element
/// (`Phi = 12 E I / (kappa G A h^2)` = 200 here) the interdependent-interpolation element
/// interpolates w almost linearly and the frequency error falls as h^2 (see
/// `convergence_order_depends_on_shear`): measured 4e-6, 5e-5, 2e-4 for modes 1, 2, 3.
const RTOL_TIMOSHENKO: f64 = 3e-4;
/// Jeffcott and overhung-disk rotors use a shaft of 1e-4 x the steel density: its mass
/// (~1e-5 of the disk's) lowers the frequency by ~1e-5 relative.
const RTOL_MASSLESS_SHAFT: f64 = 5e-5;

fn uniform(n: usize, length: f64, diameter: f64, material: &Material) -> Vec<ShaftElement> {
    vec![ShaftElement::cylinder(length / n as f64, 0.0, diameter, material); n]
}

fn beam_props(d: f64) -> (f64, f64) {
    let a = PI / 4.0 * d * d;
    let i = PI / 64.0 * d.powi(4);
    (a, i)
}

fn pinned_dofs(rotor: &Rotor) -> Vec<usize> {
    let last = NodeId((rotor.n_nodes() - 1) as u16);
    let mut out = Vec::new();
    for node in [NodeId(0), last] {
        for dir in [Direction::X, Direction::Y] {
            out.push(rotor.index(Dof { node, dir }));
        }
    }
    out
}

/// Distinct frequencies of a list that holds each planar frequency twice.
fn pairs(freqs: &[f64]) -> Vec<f64> {
    freqs.chunks(2).map(|p| p[0]).collect()
}

fn timoshenko_pinned(n: usize, l: f64, d: f64, m: &Material, kappa: f64) -> f64 {
    let (a, i) = beam_props(d);
    let (rho, e, g) = (m.density, m.youngs_modulus, m.shear_modulus);
    let k = n as f64 * PI / l;
    let qa = rho * rho * i / (kappa * g);
    let qb = rho * a + rho * i * k * k * (1.0 + e / (kappa * g));
    let qc = e * i * k.powi(4);
    let w2 = (qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    w2.sqrt()
}

#[test]
fn pinned_pinned_slender_beam_matches_euler_bernoulli() {
    let steel = Material::steel();
    let (l, d) = (1.0, 0.01);
    let rotor = Rotor::new(uniform(40, l, d, &steel), vec![], vec![], vec![]).unwrap();
    let f = pairs(&undamped_frequencies(&rotor, &pinned_dofs(&rotor)).unwrap());
    let (a, i) = beam_props(d);
    for n in 1..=3 {
        let exact =
            (n as f64 * PI / l).powi(2) * (steel.youngs_modulus * i / (steel.density * a)).sqrt();
        let err = f[n - 1] / exact - 1.0;
        println!(
            "pinned-pinned EB mode {n}: FE {:.4} rad/s, exact {exact:.4}, rel err {err:.2e}",
            f[n - 1]
        );
        assert!(err.abs() < RTOL_EULER_BERNOULLI, "mode {n}: {err:e}");
        assert!(
            err < 0.0,
            "shear and rotary inertia must lower the frequency"
        );
    }
}

#[test]
fn free_free_slender_beam_has_four_rigid_modes_and_euler_bernoulli_frequencies() {
    let steel = Material::steel();
    let (l, d) = (1.0, 0.01);
    let rotor = Rotor::new(uniform(40, l, d, &steel), vec![], vec![], vec![]).unwrap();
    let mut opts = ModalOptions::new(6);
    opts.reduction = Reduction::Full;
    let res = modal(&rotor, 0.0, &opts).unwrap();
    assert_eq!(
        res.rigid_body_modes, 4,
        "x, y, theta_x, theta_y rigid-body modes"
    );
    let (a, i) = beam_props(d);
    let c = (steel.youngs_modulus * i / (steel.density * a * l.powi(4))).sqrt();
    let beta = [4.730_040_745, 7.853_204_624, 10.995_607_84];
    for (n, b) in beta.iter().enumerate() {
        let exact = b * b * c / (2.0 * PI);
        for m in &res.modes[2 * n..2 * n + 2] {
            let err = m.frequency_hz / exact - 1.0;
            println!(
                "free-free EB mode {}: FE {:.5} Hz, exact {exact:.5} Hz, rel err {err:.2e}",
                n + 1,
                m.frequency_hz
            );
            assert!(err.abs() < RTOL_EULER_BERNOULLI, "mode {}: {err:e}", n + 1);
            assert!(
                m.log_dec.abs() < LOG_DEC_ROUND_OFF,
                "undamped beam has log dec {}",
                m.log_dec
            );
        }
    }
    // The undamped symmetric solver agrees: four zeros, then the same pairs.
    let w = undamped_frequencies(&rotor, &[]).unwrap();
    assert!(w[..4].iter().all(|&x| x < 1e-3 * w[4]), "{:?}", &w[..5]);
    assert!((w[4] / (2.0 * PI) / res.modes[0].frequency_hz - 1.0).abs() < 1e-9);
}

#[test]
fn stubby_pinned_beam_matches_timoshenko_frequency_equation() {
    let steel = Material::steel();
    let (l, d) = (0.1, 0.02); // L/d = 5: shear matters
    let rotor = Rotor::new(uniform(80, l, d, &steel), vec![], vec![], vec![]).unwrap();
    let kappa = rotor.elements()[0].shear_coefficient();
    let f = pairs(&undamped_frequencies(&rotor, &pinned_dofs(&rotor)).unwrap());
    let (a, i) = beam_props(d);
    for n in 1..=3 {
        let exact = timoshenko_pinned(n, l, d, &steel, kappa);
        let eb =
            (n as f64 * PI / l).powi(2) * (steel.youngs_modulus * i / (steel.density * a)).sqrt();
        let err = f[n - 1] / exact - 1.0;
        println!(
            "Timoshenko pinned mode {n}: FE {:.3} rad/s, exact {exact:.3}, EB {eb:.3} (EB {:+.1} %), rel err {err:.2e}",
            f[n - 1],
            100.0 * (eb / exact - 1.0)
        );
        assert!(err.abs() < RTOL_TIMOSHENKO, "mode {n}: {err:e}");
        assert!(
            eb / exact - 1.0 > 0.02,
            "the test beam must be stubby enough for shear to matter"
        );
    }
}

/// Observed order of the frequency error with the element count. A slender beam (L/d = 100,
/// `Phi` < 0.3 per element) is bending-dominated and the Hermite cubics converge as h^4; a
/// stubby beam (L/d = 5, `Phi` = 6..90 per element) is shear-dominated, w becomes nearly linear
/// within an element and the error falls as h^2. Both orders must show within +-0.5.
#[test]
fn convergence_order_depends_on_shear() {
    let steel = Material::steel();
    let order = |l: f64, d: f64, counts: [usize; 3], mode: usize| -> Vec<f64> {
        let kappa = ShaftElement::cylinder(l, 0.0, d, &steel).shear_coefficient();
        let exact = timoshenko_pinned(mode, l, d, &steel, kappa);
        let e: Vec<f64> = counts
            .iter()
            .map(|&n| {
                let rotor = Rotor::new(uniform(n, l, d, &steel), vec![], vec![], vec![]).unwrap();
                let f = pairs(&undamped_frequencies(&rotor, &pinned_dofs(&rotor)).unwrap());
                (f[mode - 1] / exact - 1.0).abs()
            })
            .collect();
        let orders: Vec<f64> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        println!(
            "L/d = {:.0}, mode {mode}: errors {e:.3?}, observed orders {orders:.2?}",
            l / d
        );
        orders
    };
    for o in order(1.0, 0.01, [4, 8, 16], 2) {
        assert!((3.5..4.5).contains(&o), "slender beam: observed order {o}");
    }
    for o in order(0.1, 0.02, [8, 16, 32], 1) {
        assert!((1.5..2.5).contains(&o), "stubby beam: observed order {o}");
    }
}

/// The light shaft's own modes reach ~1e8 rad/s; the unreduced first-order form would spread
/// round-off of `eps omega_max^2 / omega` (2e-4 relative) over the disk modes. A Craig-Bampton
/// reduction keeping 8 fixed-interface modes drops those modes (their effect on the disk
/// modes is ~(omega / omega_shaft)^2 < 1e-8).
const LIGHT_SHAFT_OPTIONS: ModalOptions = ModalOptions {
    modes: 4,
    reduction: Reduction::CraigBampton { interior_modes: 8 },
};

fn light(material: &Material) -> Material {
    Material {
        density: material.density * 1e-4,
        ..*material
    }
}

#[test]
fn jeffcott_critical_speed_is_sqrt_k_over_m() {
    let steel = Material::steel();
    let shaft = light(&steel);
    let (l, d, m, kb) = (0.5, 0.025, 10.0, 2e8);
    let elements = uniform(10, l, d, &shaft);
    let kappa = elements[0].shear_coefficient();
    let (a, i) = beam_props(d);
    let flex = l.powi(3) / (48.0 * steel.youngs_modulus * i)
        + l / (4.0 * kappa * steel.shear_modulus * a)
        + 1.0 / (2.0 * kb);
    let omega = (1.0 / (flex * m)).sqrt();
    let disks = vec![Disk::new(NodeId(5), m, 0.08, 0.04)];
    let bearings = vec![
        LinearBearing::isotropic(NodeId(0), kb, 0.0),
        LinearBearing::isotropic(NodeId(10), kb, 0.0),
    ];
    let rotor = Rotor::new(elements, disks, bearings, vec![]).unwrap();
    let rpm = omega / RAD_PER_S_PER_RPM;
    let speeds: Vec<f64> = (0..=10)
        .map(|k| k as f64 * 0.2 * rpm * RAD_PER_S_PER_RPM)
        .collect();
    let c = campbell(&rotor, &speeds, &LIGHT_SHAFT_OPTIONS).unwrap();
    assert_eq!(c.critical_speeds.len(), 1, "{:?}", c.critical_speeds);
    let err = c.critical_speeds[0].speed / omega - 1.0;
    println!(
        "Jeffcott: critical {:.3} rad/s, sqrt(k/m) = {omega:.3} rad/s, rel err {err:.2e}",
        c.critical_speeds[0].speed
    );
    assert!(err.abs() < RTOL_MASSLESS_SHAFT, "{err:e}");
    // At zero speed the first pair is the Jeffcott frequency too.
    let f0 = c.results[0].modes[0].frequency_hz * 2.0 * PI;
    println!("Jeffcott: first frequency at rest {f0:.3} rad/s");
    assert!((f0 / omega - 1.0).abs() < RTOL_MASSLESS_SHAFT, "{f0}");
}

/// Real roots of `sum c_k w^k` (c[0] constant) via the companion matrix.
fn real_roots(c: &[f64]) -> Vec<f64> {
    let n = c.len() - 1;
    let lead = c[n];
    let comp = Mat::<f64>::from_fn(n, n, |i, j| {
        if i == 0 {
            -c[n - 1 - j] / lead
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    let mut r: Vec<f64> = comp
        .eigenvalues()
        .unwrap()
        .iter()
        .filter(|z| z.im.abs() < 1e-9 * z.re.abs())
        .map(|z| z.re)
        .collect();
    r.sort_by(f64::total_cmp);
    r
}

#[test]
fn overhung_disk_gyroscopic_splitting_matches_two_dof_model() {
    let steel = Material::steel();
    let shaft = light(&steel);
    let (l, d) = (0.2, 0.02);
    let (m, ip, id) = (2.0, 0.04, 0.022);
    let (kc, kt) = (5e8, 5e7); // elastic clamp: translation N/m, tilt N m/rad
    let n_el = 10;
    let elements = uniform(n_el, l, d, &shaft);
    let kappa = elements[0].shear_coefficient();
    let (a, i) = beam_props(d);
    let ei = steel.youngs_modulus * i;
    let a11 =
        l.powi(3) / (3.0 * ei) + l / (kappa * steel.shear_modulus * a) + 1.0 / kc + l * l / kt;
    let a12 = l * l / (2.0 * ei) + l / kt;
    let a22 = l / ei + 1.0 / kt;
    let det = a11 * a22 - a12 * a12;
    let (k11, k12, k22) = (a22 / det, -a12 / det, a11 / det);
    let mut clamp = LinearBearing::isotropic(NodeId(0), kc, 0.0);
    clamp.tilt_stiffness = kt;
    let rotor = Rotor::new(
        elements,
        vec![Disk::new(NodeId(n_el as u16), m, ip, id)],
        vec![clamp],
        vec![],
    )
    .unwrap();
    let opts = LIGHT_SHAFT_OPTIONS;
    for rpm in [0.0, 10_000.0, 30_000.0] {
        let omega = rpm * RAD_PER_S_PER_RPM;
        // (k11 - m w^2)(k22 - Id w^2 + Ip W w) - k12^2 = 0
        let coeffs = [
            k11 * k22 - k12 * k12,
            k11 * ip * omega,
            -(m * k22 + id * k11),
            -m * ip * omega,
            m * id,
        ];
        let roots = real_roots(&coeffs);
        let mut forward: Vec<f64> = roots.iter().filter(|&&w| w > 0.0).copied().collect();
        let mut backward: Vec<f64> = roots.iter().filter(|&&w| w < 0.0).map(|w| -w).collect();
        forward.sort_by(f64::total_cmp);
        backward.sort_by(f64::total_cmp);
        let res = modal(&rotor, omega, &opts).unwrap();
        let fe = |w: Whirl| -> Vec<f64> {
            res.modes
                .iter()
                .filter(|md| md.whirl == w)
                .map(|md| md.frequency_hz * 2.0 * PI)
                .collect()
        };
        let (fe_f, fe_b) = (fe(Whirl::Forward), fe(Whirl::Backward));
        for (name, exact, got) in [("forward", &forward, &fe_f), ("backward", &backward, &fe_b)] {
            for (k, w) in exact.iter().enumerate() {
                let err = got[k] / w - 1.0;
                println!(
                    "overhung disk {rpm} rpm {name} {k}: FE {:.3} rad/s, 2-DOF {w:.3}, rel err {err:.2e}",
                    got[k]
                );
                assert!(
                    err.abs() < RTOL_MASSLESS_SHAFT,
                    "{rpm} rpm {name} {k}: {err:e}"
                );
            }
        }
        if rpm > 0.0 {
            assert!(
                forward[1] > backward[1] * 1.2,
                "the test must show a clear gyroscopic split"
            );
        }
    }
}
