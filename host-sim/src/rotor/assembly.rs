//! The assembled rotor: node and DOF numbering, global matrices, loads.

use faer::{Mat, MatMut};

use super::bearing::LinearBearing;
use super::disk::{Disk, Unbalance};
use super::shaft::{Planar, ShaftElement};
use crate::SimError;
use crate::config::check::{finite, non_negative, positive};

pub use crate::units::STANDARD_GRAVITY;

/// Number of lateral DOF per node: `x, y, theta_x, theta_y`.
pub const DOF_PER_NODE: usize = 4;

/// Index of a node, counted from 0 at the left (compressor) end. Node `i` is the left end of
/// shaft element `i`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u16);

/// Lateral direction of a nodal DOF.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Direction {
    /// Horizontal displacement x, m.
    X,
    /// Vertical displacement y (up), m.
    Y,
    /// Rotation theta_x about +x, rad (`theta_x ~ -dy/dz`).
    ThetaX,
    /// Rotation theta_y about +y, rad (`theta_y ~ dx/dz`).
    ThetaY,
}

impl Direction {
    /// Offset of the direction inside a node's block of [`DOF_PER_NODE`] DOF.
    pub const fn offset(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::ThetaX => 2,
            Self::ThetaY => 3,
        }
    }
}

/// One lateral DOF: a node and a direction. Its global index is [`Rotor::index`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Dof {
    /// Node.
    pub node: NodeId,
    /// Direction.
    pub dir: Direction,
}

/// Global matrices of the free rotor (shaft + disks, no bearings), dense, `n_dof x n_dof`.
///
/// The equation of motion with a prescribed spin speed `Omega(t)` and angular acceleration
/// `alpha(t)` is
///
/// ```text
/// M q'' + (C + Omega G) q' + (K + alpha K_a) q = f
/// ```
///
/// where `C` and the extra stiffness come from bearings (see [`Rotor::add_bearings_into`]).
#[derive(Clone, Debug)]
pub struct SystemMatrices {
    /// Mass matrix M (symmetric positive definite), kg, kg m, kg m^2.
    pub mass: Mat<f64>,
    /// Stiffness matrix K of the shaft (symmetric, positive semi-definite: rigid-body modes).
    pub stiffness: Mat<f64>,
    /// Gyroscopic matrix G (skew-symmetric); the gyroscopic force is `-Omega G q'`.
    pub gyroscopic: Mat<f64>,
    /// Angular-acceleration stiffness K_a (Friswell et al. 2010, eq. 5.119, `K_st`); the force
    /// is `-alpha K_a q`. It is `-P` where `G = P^T - P`.
    pub acceleration_stiffness: Mat<f64>,
}

/// Rotor model: shaft elements along the axis, rigid disks, linear bearings and unbalances,
/// assembled into [`SystemMatrices`] once by [`Rotor::new`].
///
/// DOF numbering: node `i` owns global indices `4 i .. 4 i + 4` in the order
/// `(x, y, theta_x, theta_y)`; the rigid axial DOF z of the whole rotor is the last index
/// `4 n_nodes` ([`Rotor::axial_index`]).
#[derive(Clone, Debug)]
pub struct Rotor {
    elements: Vec<ShaftElement>,
    disks: Vec<Disk>,
    bearings: Vec<LinearBearing>,
    unbalances: Vec<Unbalance>,
    node_positions: Vec<f64>,
    matrices: SystemMatrices,
}

impl Rotor {
    /// Validates the parts and assembles the global matrices.
    ///
    /// Errors ([`SimError::Config`]) name the offending part like the case file does:
    /// `shaft[2].length`, `disk[0].node`, `bearing[1].kxx`, `unbalance[0].magnitude`
    /// (0-based positions in the lists).
    pub fn new(
        elements: Vec<ShaftElement>,
        disks: Vec<Disk>,
        bearings: Vec<LinearBearing>,
        unbalances: Vec<Unbalance>,
    ) -> Result<Self, SimError> {
        if elements.is_empty() {
            return Err(SimError::config(
                "shaft",
                "at least one [[shaft]] element is required",
            ));
        }
        if elements.len() >= usize::from(u16::MAX) {
            return Err(SimError::config(
                "shaft",
                "too many elements (at most 65534)",
            ));
        }
        for (i, e) in elements.iter().enumerate() {
            positive(&format!("shaft[{i}].length"), e.length, "m")?;
            positive(&format!("shaft[{i}].outer_diameter"), e.outer_diameter, "m")?;
            non_negative(&format!("shaft[{i}].inner_diameter"), e.inner_diameter, "m")?;
            if e.inner_diameter >= e.outer_diameter {
                return Err(SimError::config(
                    format!("shaft[{i}].inner_diameter"),
                    format!(
                        "must be smaller than outer_diameter ({} m), in m; got {}",
                        e.outer_diameter, e.inner_diameter
                    ),
                ));
            }
            non_negative(&format!("shaft[{i}].added_mass"), e.added_mass, "kg")?;
            positive("material.density", e.material.density, "kg/m^3")?;
            positive("material.youngs_modulus", e.material.youngs_modulus, "Pa")?;
            positive("material.shear_modulus", e.material.shear_modulus, "Pa")?;
        }
        let n_nodes = elements.len() + 1;
        let node_key = |what: &str, i: usize, node: NodeId| -> Result<(), SimError> {
            if usize::from(node.0) < n_nodes {
                Ok(())
            } else {
                Err(SimError::config(
                    format!("{what}[{i}].node"),
                    format!(
                        "node {} is out of range: the shaft has {} elements, so nodes 0..={}",
                        node.0,
                        n_nodes - 1,
                        n_nodes - 1
                    ),
                ))
            }
        };
        for (i, d) in disks.iter().enumerate() {
            node_key("disk", i, d.node)?;
            non_negative(&format!("disk[{i}].mass"), d.mass, "kg")?;
            non_negative(
                &format!("disk[{i}].polar_inertia"),
                d.polar_inertia,
                "kg m^2",
            )?;
            non_negative(
                &format!("disk[{i}].diametral_inertia"),
                d.diametral_inertia,
                "kg m^2",
            )?;
        }
        for (i, b) in bearings.iter().enumerate() {
            validate_bearing(i, b)?;
            node_key("bearing", i, b.node)?;
        }
        for (i, u) in unbalances.iter().enumerate() {
            node_key("unbalance", i, u.node)?;
            non_negative(&format!("unbalance[{i}].magnitude"), u.magnitude, "kg m")?;
            finite(&format!("unbalance[{i}].phase_deg"), u.phase, "deg")?;
        }
        let mut node_positions = Vec::with_capacity(n_nodes);
        let mut z = 0.0;
        node_positions.push(z);
        for e in &elements {
            z += e.length;
            node_positions.push(z);
        }
        let matrices = assemble(&elements, &disks);
        Ok(Self {
            elements,
            disks,
            bearings,
            unbalances,
            node_positions,
            matrices,
        })
    }

    /// Number of nodes (elements + 1).
    pub fn n_nodes(&self) -> usize {
        self.node_positions.len()
    }

    /// Number of DOF: 4 per node plus the axial DOF.
    pub fn n_dof(&self) -> usize {
        DOF_PER_NODE * self.n_nodes() + 1
    }

    /// Number of lateral DOF (4 per node); they come first, indices `0..n_lateral_dof()`.
    pub fn n_lateral_dof(&self) -> usize {
        DOF_PER_NODE * self.n_nodes()
    }

    /// Global index of a lateral DOF. Panics if the node is out of range.
    pub fn index(&self, dof: Dof) -> usize {
        assert!(
            usize::from(dof.node.0) < self.n_nodes(),
            "node {} out of range",
            dof.node.0
        );
        DOF_PER_NODE * usize::from(dof.node.0) + dof.dir.offset()
    }

    /// Global indices of `(x, y, theta_x, theta_y)` of `node`.
    pub fn node_dofs(&self, node: NodeId) -> [usize; 4] {
        let base = self.index(Dof {
            node,
            dir: Direction::X,
        });
        [base, base + 1, base + 2, base + 3]
    }

    /// Global index of the rigid axial DOF z of the rotor (the last one).
    pub fn axial_index(&self) -> usize {
        DOF_PER_NODE * self.n_nodes()
    }

    /// Axial positions z of the nodes, m, from 0 at node 0.
    pub fn node_positions(&self) -> &[f64] {
        &self.node_positions
    }

    /// Shaft elements in order along the axis.
    pub fn elements(&self) -> &[ShaftElement] {
        &self.elements
    }

    /// Rigid disks.
    pub fn disks(&self) -> &[Disk] {
        &self.disks
    }

    /// Linear bearings and seals.
    pub fn bearings(&self) -> &[LinearBearing] {
        &self.bearings
    }

    /// Unbalances.
    pub fn unbalances(&self) -> &[Unbalance] {
        &self.unbalances
    }

    /// Global matrices of the free rotor (no bearings).
    pub fn matrices(&self) -> &SystemMatrices {
        &self.matrices
    }

    /// Adds the linear bearings' stiffness and damping at `speed` (rad/s) into `k` and `c`
    /// (`n_dof x n_dof`, e.g. copies of the free-rotor matrices).
    pub fn add_bearings_into(&self, speed: f64, mut k: MatMut<'_, f64>, mut c: MatMut<'_, f64>) {
        for b in &self.bearings {
            let [x, y, tx, ty] = self.node_dofs(b.node);
            let (kb, cb) = b.coefficients(speed);
            let idx = [x, y];
            for r in 0..2 {
                for s in 0..2 {
                    k[(idx[r], idx[s])] += kb[r][s];
                    c[(idx[r], idx[s])] += cb[r][s];
                }
            }
            for t in [tx, ty] {
                k[(t, t)] += b.tilt_stiffness;
                c[(t, t)] += b.tilt_damping;
            }
            let a = self.axial_index();
            k[(a, a)] += b.axial_stiffness;
            c[(a, a)] += b.axial_damping;
        }
    }

    /// Gravity load vector (length `n_dof`) for gravity `gravity` (m/s^2, e.g.
    /// [`STANDARD_GRAVITY`]) acting along -y: `f = -g M u_y` with `u_y` the rigid unit
    /// translation in y, i.e. consistent nodal forces and moments.
    pub fn gravity_load(&self, gravity: f64) -> Vec<f64> {
        let m = &self.matrices.mass;
        let n = self.n_dof();
        let ys: Vec<usize> = (0..self.n_nodes()).map(|i| DOF_PER_NODE * i + 1).collect();
        (0..n)
            .map(|r| -gravity * ys.iter().map(|&j| m[(r, j)]).sum::<f64>())
            .collect()
    }

    /// Adds the unbalance forces at spin angle `angle` (rad), speed `speed` (rad/s) and angular
    /// acceleration `acceleration` (rad/s^2) into `f` (length >= `n_lateral_dof`).
    pub fn add_unbalance_load(&self, angle: f64, speed: f64, acceleration: f64, f: &mut [f64]) {
        for u in &self.unbalances {
            let [x, y, _, _] = self.node_dofs(u.node);
            let [fx, fy] = u.force(angle, speed, acceleration);
            f[x] += fx;
            f[y] += fy;
        }
    }

    /// Adds a force `(F_x, F_y)` (N) and moment `(M_x, M_y)` (N m) acting on `node` into `f`.
    /// This is how a run-up applies nonlinear bearing forces.
    pub fn add_node_load(&self, node: NodeId, force: [f64; 2], moment: [f64; 2], f: &mut [f64]) {
        let [x, y, tx, ty] = self.node_dofs(node);
        f[x] += force[0];
        f[y] += force[1];
        f[tx] += moment[0];
        f[ty] += moment[1];
    }

    /// `(x, y, theta_x, theta_y)` of `node` taken from a global vector `q` (displacements or
    /// velocities). This is what a film needs: journal centre `(x, y)` and, with the slope
    /// convention of the film, `dX/dZ = theta_y`, `dY/dZ = -theta_x`.
    pub fn node_values(&self, q: &[f64], node: NodeId) -> [f64; 4] {
        let [x, y, tx, ty] = self.node_dofs(node);
        [q[x], q[y], q[tx], q[ty]]
    }

    /// Total mass of the parts (shaft, added masses, disks), kg.
    pub fn total_mass(&self) -> f64 {
        self.elements.iter().map(ShaftElement::mass).sum::<f64>()
            + self.disks.iter().map(|d| d.mass).sum::<f64>()
    }

    /// Axial position of the centre of mass, m.
    pub fn center_of_mass(&self) -> f64 {
        let z = &self.node_positions;
        let shaft: f64 = self
            .elements
            .iter()
            .enumerate()
            .map(|(i, e)| e.mass() * 0.5 * (z[i] + z[i + 1]))
            .sum();
        let disks: f64 = self
            .disks
            .iter()
            .map(|d| d.mass * z[usize::from(d.node.0)])
            .sum();
        (shaft + disks) / self.total_mass()
    }

    /// Polar moment of inertia of the parts about the axis, kg m^2 (added masses excluded:
    /// they carry no rotary inertia).
    pub fn polar_inertia(&self) -> f64 {
        self.elements
            .iter()
            .map(ShaftElement::polar_inertia)
            .sum::<f64>()
            + self.disks.iter().map(|d| d.polar_inertia).sum::<f64>()
    }

    /// Diametral moment of inertia of the parts about a transverse axis through `z` (m),
    /// kg m^2 (parallel-axis theorem on every part).
    pub fn diametral_inertia_about(&self, z: f64) -> f64 {
        let zn = &self.node_positions;
        let shaft: f64 = self
            .elements
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let (a, b) = (zn[i] - z, zn[i + 1] - z);
                // rho I L (cross-sections) + mass per length * int z^2 dz
                e.material.density * e.second_moment() * e.length
                    + e.mass() / e.length * (b.powi(3) - a.powi(3)) / 3.0
            })
            .sum();
        let disks: f64 = self
            .disks
            .iter()
            .map(|d| d.diametral_inertia + d.mass * (zn[usize::from(d.node.0)] - z).powi(2))
            .sum();
        shaft + disks
    }
}

fn validate_bearing(i: usize, b: &LinearBearing) -> Result<(), SimError> {
    let n = b.speeds.len();
    if n == 0 || b.stiffness.len() != n || b.damping.len() != n {
        return Err(SimError::config(
            format!("bearing[{i}].speeds_rpm"),
            format!(
                "every coefficient table needs one value per speed (rpm): {} speeds, {} stiffness \
                 and {} damping entries",
                n,
                b.stiffness.len(),
                b.damping.len()
            ),
        ));
    }
    for (j, s) in b.speeds.iter().enumerate() {
        non_negative(&format!("bearing[{i}].speeds_rpm[{j}]"), *s, "rpm")?;
        if j > 0 && *s <= b.speeds[j - 1] {
            return Err(SimError::config(
                format!("bearing[{i}].speeds_rpm"),
                "must be strictly increasing, in rpm",
            ));
        }
    }
    const NAMES: [[&str; 2]; 2] = [["xx", "xy"], ["yx", "yy"]];
    for (table, prefix, unit) in [(&b.stiffness, "k", "N/m"), (&b.damping, "c", "N s/m")] {
        for m in table.iter() {
            for r in 0..2 {
                for c in 0..2 {
                    finite(
                        &format!("bearing[{i}].{prefix}{}", NAMES[r][c]),
                        m[r][c],
                        unit,
                    )?;
                }
            }
        }
    }
    non_negative(
        &format!("bearing[{i}].tilt_stiffness"),
        b.tilt_stiffness,
        "N m/rad",
    )?;
    non_negative(
        &format!("bearing[{i}].tilt_damping"),
        b.tilt_damping,
        "N m s/rad",
    )?;
    non_negative(&format!("bearing[{i}].kzz"), b.axial_stiffness, "N/m")?;
    non_negative(&format!("bearing[{i}].czz"), b.axial_damping, "N s/m")?;
    Ok(())
}

/// (global index, sign) of the planar DOF `(w1, phi1, w2, phi2)`.
type PlaneMap = [(usize, f64); 4];

/// Planar DOF `(w1, phi1, w2, phi2)` of the x-z and y-z planes of element `e` as
/// (global index, sign) pairs: x-z uses `(x, theta_y)`, y-z uses `(y, -theta_x)`.
fn plane_maps(e: usize) -> (PlaneMap, PlaneMap) {
    let (a, b) = (DOF_PER_NODE * e, DOF_PER_NODE * (e + 1));
    (
        [(a, 1.0), (a + 3, 1.0), (b, 1.0), (b + 3, 1.0)],
        [(a + 1, 1.0), (a + 2, -1.0), (b + 1, 1.0), (b + 2, -1.0)],
    )
}

fn stamp(
    target: &mut Mat<f64>,
    rows: &[(usize, f64); 4],
    cols: &[(usize, f64); 4],
    m: &Planar,
    f: f64,
) {
    for (i, &(r, sr)) in rows.iter().enumerate() {
        for (j, &(c, sc)) in cols.iter().enumerate() {
            target[(r, c)] += f * sr * sc * m[i][j];
        }
    }
}

fn assemble(elements: &[ShaftElement], disks: &[Disk]) -> SystemMatrices {
    let n_nodes = elements.len() + 1;
    let n = DOF_PER_NODE * n_nodes + 1;
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut stiffness = Mat::<f64>::zeros(n, n);
    // P with T_gyro = -Omega q'^T P q; G = P^T - P, K_a = -P.
    let mut p = Mat::<f64>::zeros(n, n);
    let mut total_mass = 0.0;
    for (e, el) in elements.iter().enumerate() {
        let (xz, yz) = plane_maps(e);
        let k = el.planar_stiffness();
        let mt = el.planar_translational_mass();
        let mr = el.planar_rotary_inertia();
        for plane in [&xz, &yz] {
            stamp(&mut stiffness, plane, plane, &k, 1.0);
            stamp(&mut mass, plane, plane, &mt, 1.0);
            stamp(&mut mass, plane, plane, &mr, 1.0);
        }
        // theta_y = phi_xz and theta_x = -phi_yz, rho J = 2 rho I, R = int rho I N_phi^T N_phi:
        // P = int rho J N_thy^T N_thx dz = -2 S_xz^T R S_yz (S_yz carries the minus of theta_x).
        stamp(&mut p, &xz, &yz, &mr, -2.0);
        total_mass += el.mass();
    }
    for d in disks {
        let b = DOF_PER_NODE * usize::from(d.node.0);
        mass[(b, b)] += d.mass;
        mass[(b + 1, b + 1)] += d.mass;
        mass[(b + 2, b + 2)] += d.diametral_inertia;
        mass[(b + 3, b + 3)] += d.diametral_inertia;
        // T_gyro = -Omega I_p theta_y' theta_x: P[theta_y, theta_x] = I_p.
        p[(b + 3, b + 2)] += d.polar_inertia;
        total_mass += d.mass;
    }
    let axial = n - 1;
    mass[(axial, axial)] = total_mass;
    let gyroscopic = p.transpose() - &p;
    let acceleration_stiffness = -&p;
    SystemMatrices {
        mass,
        stiffness,
        gyroscopic,
        acceleration_stiffness,
    }
}
