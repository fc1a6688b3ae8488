//! Structural properties of the assembled rotor model: symmetry and definiteness of M and K,
//! skew-symmetry of G, the assembled inertias against the sum of the parts, rigid-body modes
//! of a free-free rotor, gravity and unbalance loads.
//!
//! Frame (see `whirl_sim::rotor`): x horizontal, y up, z along the axis; theta_y = dx/dz and
//! theta_x = -dy/dz for a rigid rotation.

use whirl_sim::rotor::faer::{Mat, Side};
use whirl_sim::rotor::{
    Direction, Disk, Dof, LinearBearing, Material, ModalOptions, NodeId, Reduction, Rotor,
    STANDARD_GRAVITY, ShaftElement, Unbalance, Whirl, modal,
};

/// Assembly sums O(10) terms of magnitude |M|, |K|: round-off ~1e-15 relative.
const RTOL_ASSEMBLY: f64 = 1e-12;
/// Rigid-rotor nutation `Omega I_p / I_d` against the flexible rotor: flexibility shifts it by
/// ~(f_nutation / f_bending)^2 (5e-4 here).
const RTOL_NUTATION: f64 = 3e-3;

/// A stepped, hollow, free-free rotor with disks and added mass.
fn stepped_rotor(bearings: Vec<LinearBearing>) -> Rotor {
    let steel = Material::steel();
    let mut shaft = Vec::new();
    for (i, (l, di, d)) in [
        (0.03, 0.0, 0.02),
        (0.05, 0.008, 0.03),
        (0.04, 0.0, 0.025),
        (0.06, 0.01, 0.035),
        (0.05, 0.0, 0.02),
    ]
    .iter()
    .enumerate()
    {
        let e = ShaftElement::cylinder(*l, *di, *d, &steel);
        shaft.push(if i == 2 { e.with_added_mass(0.15) } else { e });
    }
    let disks = vec![
        Disk::new(NodeId(0), 1.2, 0.004, 0.0025),
        Disk::from_geometry(NodeId(3), &steel, 0.01, 0.02, 0.09),
        Disk::new(NodeId(5), 2.5, 0.011, 0.007),
    ];
    Rotor::new(shaft, disks, bearings, vec![]).unwrap()
}

fn max_abs(m: &Mat<f64>) -> f64 {
    let mut x: f64 = 0.0;
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            x = x.max(m[(i, j)].abs());
        }
    }
    x
}

/// Rigid translation in y, rigid rotations about x and y through z = 0.
fn rigid_fields(rotor: &Rotor) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = rotor.n_dof();
    let (mut ty, mut rx, mut ry) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for (i, &z) in rotor.node_positions().iter().enumerate() {
        let node = NodeId(i as u16);
        let [x, y, tx, tyy] = rotor.node_dofs(node);
        ty[y] = 1.0;
        rx[tx] = 1.0;
        rx[y] = -z; // theta_x = -dy/dz
        ry[tyy] = 1.0;
        ry[x] = z; // theta_y = dx/dz
    }
    (ty, rx, ry)
}

fn quad(a: &[f64], m: &Mat<f64>, b: &[f64]) -> f64 {
    let mut s = 0.0;
    for i in 0..a.len() {
        for j in 0..b.len() {
            s += a[i] * m[(i, j)] * b[j];
        }
    }
    s
}

#[test]
fn mass_and_stiffness_symmetric_definite_gyroscopic_skew() {
    let rotor = stepped_rotor(vec![]);
    let sys = rotor.matrices();
    let n = rotor.n_dof();
    for (name, m, sign) in [
        ("M", &sys.mass, 1.0),
        ("K", &sys.stiffness, 1.0),
        ("G", &sys.gyroscopic, -1.0),
    ] {
        let scale = max_abs(m);
        for i in 0..n {
            for j in 0..n {
                let d = m[(i, j)] - sign * m[(j, i)];
                assert!(
                    d.abs() <= RTOL_ASSEMBLY * scale,
                    "{name}[{i},{j}] symmetry defect {d}"
                );
            }
        }
    }
    assert!(max_abs(&sys.gyroscopic) > 0.0);
    // M positive definite: Cholesky succeeds.
    assert!(sys.mass.llt(Side::Lower).is_ok());
    // K positive semi-definite with exactly the 4 lateral + 1 axial rigid-body null vectors.
    let ev = sys.stiffness.self_adjoint_eigenvalues(Side::Lower).unwrap();
    let top = ev.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let zeros = ev.iter().filter(|v| v.abs() < 1e-10 * top).count();
    assert!(
        ev.iter().all(|v| *v > -1e-10 * top),
        "K has a negative eigenvalue"
    );
    assert_eq!(
        zeros, 5,
        "K null space: x, y, theta_x, theta_y rigid motions and the axial DOF"
    );
}

#[test]
fn assembled_inertias_equal_sum_of_parts() {
    let rotor = stepped_rotor(vec![]);
    let sys = rotor.matrices();
    let (ty, rx, ry) = rigid_fields(&rotor);
    let steel = Material::steel();
    // Sum of the parts, written out independently of Rotor's own helpers.
    let mut mass = 0.0;
    let mut polar = 0.0;
    let mut diametral = 0.0; // about z = 0
    let mut z0 = 0.0;
    for e in rotor.elements() {
        let a =
            core::f64::consts::FRAC_PI_4 * (e.outer_diameter.powi(2) - e.inner_diameter.powi(2));
        let i =
            core::f64::consts::PI / 64.0 * (e.outer_diameter.powi(4) - e.inner_diameter.powi(4));
        let m = steel.density * a * e.length + e.added_mass;
        let z1 = z0 + e.length;
        mass += m;
        polar += 2.0 * steel.density * i * e.length;
        diametral += steel.density * i * e.length + m / e.length * (z1.powi(3) - z0.powi(3)) / 3.0;
        z0 = z1;
    }
    for d in rotor.disks() {
        let z = rotor.node_positions()[usize::from(d.node.0)];
        mass += d.mass;
        polar += d.polar_inertia;
        diametral += d.diametral_inertia + d.mass * z * z;
    }
    let m_assembled = quad(&ty, &sys.mass, &ty);
    let ip_assembled = quad(&rx, &sys.gyroscopic, &ry);
    let id_assembled = quad(&ry, &sys.mass, &ry);
    let id_x = quad(&rx, &sys.mass, &rx);
    let axial = sys.mass[(rotor.axial_index(), rotor.axial_index())];
    println!(
        "mass {m_assembled} vs {mass}; Ip {ip_assembled} vs {polar}; Id {id_assembled} vs {diametral}"
    );
    for (name, got, want) in [
        ("mass", m_assembled, mass),
        ("axial mass", axial, mass),
        ("polar inertia (from G)", ip_assembled, polar),
        ("diametral inertia about z = 0 (y-z plane)", id_x, diametral),
        (
            "diametral inertia about z = 0 (x-z plane)",
            id_assembled,
            diametral,
        ),
        ("Rotor::total_mass", rotor.total_mass(), mass),
        ("Rotor::polar_inertia", rotor.polar_inertia(), polar),
        (
            "Rotor::diametral_inertia_about",
            rotor.diametral_inertia_about(0.0),
            diametral,
        ),
    ] {
        assert!(
            (got / want - 1.0).abs() < RTOL_ASSEMBLY,
            "{name}: {got} vs {want}"
        );
    }
    // Rigid motions load no spring.
    for v in [&ty, &rx, &ry] {
        let k = &sys.stiffness;
        let f: f64 = (0..v.len())
            .map(|i| (0..v.len()).map(|j| k[(i, j)] * v[j]).sum::<f64>().abs())
            .fold(0.0, f64::max);
        assert!(
            f < RTOL_ASSEMBLY * max_abs(k),
            "rigid motion strains the shaft: {f}"
        );
    }
}

#[test]
fn free_free_rotor_leaves_out_four_rigid_body_modes() {
    let rotor = stepped_rotor(vec![]);
    for reduction in [
        Reduction::Full,
        Reduction::CraigBampton { interior_modes: 30 },
    ] {
        let opts = ModalOptions {
            modes: 6,
            reduction,
        };
        let res = modal(&rotor, 0.0, &opts).unwrap();
        assert_eq!(res.rigid_body_modes, 4, "{reduction:?}");
        assert_eq!(res.modes.len(), 6);
        let first = res.modes[0].frequency_hz;
        assert!(
            first > 100.0,
            "{reduction:?}: lowest reported mode {first} Hz must be flexible"
        );
        // The same rotor on soft springs: no rigid-body modes, and the spring modes appear.
        let soft = stepped_rotor(vec![
            LinearBearing::isotropic(NodeId(1), 1e4, 0.0),
            LinearBearing::isotropic(NodeId(4), 1e4, 0.0),
        ]);
        let res = modal(&soft, 0.0, &opts).unwrap();
        assert_eq!(res.rigid_body_modes, 0);
        assert!(
            res.modes[0].frequency_hz < 10.0,
            "spring-mass modes of ~2-4 Hz expected"
        );
    }
    // At speed the free rotor keeps 4 rigid-body DOF in its stiffness null space, and the
    // tilting pair splits into precession (zero) and nutation (Omega Ip / Id, reported).
    // At 200 rad/s the nutation (~9 Hz) lies far below the first bending mode (~400 Hz), so
    // the shaft's flexibility shifts it by ~(9/400)^2 = 5e-4 only.
    let omega = 200.0;
    let res = modal(
        &rotor,
        omega,
        &ModalOptions {
            modes: 8,
            reduction: Reduction::Full,
        },
    )
    .unwrap();
    assert_eq!(res.rigid_body_modes, 4);
    let cg = rotor.center_of_mass();
    let nutation =
        omega * rotor.polar_inertia() / rotor.diametral_inertia_about(cg) / core::f64::consts::TAU;
    let found = res.modes.iter().any(|m| {
        (m.frequency_hz / nutation - 1.0).abs() < RTOL_NUTATION && m.whirl == Whirl::Forward
    });
    println!(
        "nutation expected {nutation:.4} Hz, modes {:?}",
        res.modes.iter().map(|m| m.frequency_hz).collect::<Vec<_>>()
    );
    assert!(found, "forward nutation of the free rotor at Omega Ip / Id");
}

#[test]
fn gravity_load_sums_to_weight_and_unbalance_has_the_acceleration_term() {
    let rotor = stepped_rotor(vec![]);
    let g = rotor.gravity_load(STANDARD_GRAVITY);
    let fy: f64 = (0..rotor.n_nodes())
        .map(|i| {
            g[rotor.index(Dof {
                node: NodeId(i as u16),
                dir: Direction::Y,
            })]
        })
        .sum();
    let fx: f64 = (0..rotor.n_nodes())
        .map(|i| {
            g[rotor.index(Dof {
                node: NodeId(i as u16),
                dir: Direction::X,
            })]
        })
        .sum();
    let weight = rotor.total_mass() * STANDARD_GRAVITY;
    assert!((fy / -weight - 1.0).abs() < RTOL_ASSEMBLY && fx == 0.0);
    // Moment balance about z = 0: sum(z F_y) - sum(M_x) equals -weight * z_cg.
    let mut moment = 0.0;
    for (i, &z) in rotor.node_positions().iter().enumerate() {
        let [_, y, tx, _] = rotor.node_dofs(NodeId(i as u16));
        moment += z * g[y] - g[tx];
    }
    assert!(
        (moment / (-weight * rotor.center_of_mass()) - 1.0).abs() < 1e-10,
        "{moment}"
    );

    // Unbalance: the force equals -m_u * (acceleration of the eccentric mass), checked by
    // differentiating its position twice numerically along a ramp phi = w0 t + a t^2 / 2.
    let u = Unbalance {
        node: NodeId(2),
        magnitude: 3e-5,
        phase: 0.7,
    };
    let (w0, a, t) = (50.0, 2000.0, 0.05);
    let phi = |t: f64| w0 * t + 0.5 * a * t * t;
    let pos = |t: f64| [(phi(t) + u.phase).cos(), (phi(t) + u.phase).sin()];
    let h = 1e-4;
    let f = u.force(phi(t), w0 + a * t, a);
    for (d, fd) in f.iter().enumerate() {
        let acc = (pos(t + h)[d] - 2.0 * pos(t)[d] + pos(t - h)[d]) / (h * h);
        let want = -u.magnitude * acc;
        // Central difference error ~ h^2 w^2 / 12 relative ~ 2e-5 at w = 150 rad/s.
        assert!(
            (fd - want).abs() < 1e-3 * u.magnitude * (w0 + a * t).powi(2),
            "{d}: {fd} vs {want}"
        );
    }
    let without_alpha = u.force(phi(t), w0 + a * t, 0.0);
    assert!(
        (f[0] - without_alpha[0]).abs() > 1e-3 * f[0].abs(),
        "the test must see the alpha term"
    );
}
