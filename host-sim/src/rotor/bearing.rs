//! Linear bearings and seals: stiffness and damping matrices at a node, optionally
//! speed-dependent.

use super::assembly::NodeId;

/// 2 x 2 coefficient matrix `[[xx, xy], [yx, yy]]`.
pub type Coefficients2 = [[f64; 2]; 2];

/// Linear bearing or seal between a rotor node and the (rigid) ground.
///
/// The force on the rotor is `F = -K q - C dq/dt` with `q = (x, y)` of the node, i.e.
/// `F_x = -(k_xx x + k_xy y) - (c_xx x' + c_xy y')`; `K` in N/m, `C` in N s/m. Optional
/// isotropic tilt stiffness and damping act on `(theta_x, theta_y)`, and axial stiffness and
/// damping on the rotor's axial DOF.
///
/// Speed-dependent coefficients are tables over `speeds` (rad/s, strictly increasing), linearly
/// interpolated; outside the table the end values are held (constant extrapolation).
#[derive(Clone, Debug, PartialEq)]
pub struct LinearBearing {
    /// Node the bearing acts on.
    pub node: NodeId,
    /// Table speeds, rad/s, strictly increasing; one entry for constant coefficients.
    pub speeds: Vec<f64>,
    /// Stiffness matrix per table speed, N/m.
    pub stiffness: Vec<Coefficients2>,
    /// Damping matrix per table speed, N s/m.
    pub damping: Vec<Coefficients2>,
    /// Isotropic tilt stiffness on theta_x and theta_y, N m/rad.
    pub tilt_stiffness: f64,
    /// Isotropic tilt damping on theta_x and theta_y, N m s/rad.
    pub tilt_damping: f64,
    /// Axial stiffness on the rotor's axial DOF, N/m.
    pub axial_stiffness: f64,
    /// Axial damping on the rotor's axial DOF, N s/m.
    pub axial_damping: f64,
}

impl LinearBearing {
    /// Speed-independent bearing with stiffness `k` (N/m) and damping `c` (N s/m).
    pub fn constant(node: NodeId, k: Coefficients2, c: Coefficients2) -> Self {
        Self {
            node,
            speeds: vec![0.0],
            stiffness: vec![k],
            damping: vec![c],
            tilt_stiffness: 0.0,
            tilt_damping: 0.0,
            axial_stiffness: 0.0,
            axial_damping: 0.0,
        }
    }

    /// Isotropic bearing `k_xx = k_yy = k`, `c_xx = c_yy = c`, no cross-coupling.
    pub fn isotropic(node: NodeId, k: f64, c: f64) -> Self {
        Self::constant(node, [[k, 0.0], [0.0, k]], [[c, 0.0], [0.0, c]])
    }

    /// Stiffness and damping matrices at `speed` (rad/s), linearly interpolated in the table.
    pub fn coefficients(&self, speed: f64) -> (Coefficients2, Coefficients2) {
        let s = &self.speeds;
        if s.len() == 1 || speed <= s[0] {
            return (self.stiffness[0], self.damping[0]);
        }
        let last = s.len() - 1;
        if speed >= s[last] {
            return (self.stiffness[last], self.damping[last]);
        }
        let i = s.partition_point(|&v| v <= speed) - 1;
        let t = (speed - s[i]) / (s[i + 1] - s[i]);
        let lerp = |a: &Coefficients2, b: &Coefficients2| {
            let mut out = [[0.0; 2]; 2];
            for r in 0..2 {
                for c in 0..2 {
                    out[r][c] = a[r][c] + t * (b[r][c] - a[r][c]);
                }
            }
            out
        };
        (
            lerp(&self.stiffness[i], &self.stiffness[i + 1]),
            lerp(&self.damping[i], &self.damping[i + 1]),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_interpolation_and_clamping() {
        let mut b = LinearBearing::isotropic(NodeId(0), 1.0, 10.0);
        b.speeds = vec![0.0, 100.0, 300.0];
        b.stiffness = vec![
            [[1.0, 0.0], [0.0, 1.0]],
            [[3.0, 1.0], [-1.0, 3.0]],
            [[5.0, 2.0], [0.0, 7.0]],
        ];
        b.damping = vec![[[10.0, 0.0], [0.0, 10.0]]; 3];
        let (k, _) = b.coefficients(200.0);
        assert_eq!(k, [[4.0, 1.5], [-0.5, 5.0]]);
        assert_eq!(b.coefficients(-5.0).0, b.stiffness[0]);
        assert_eq!(b.coefficients(1e6).0, b.stiffness[2]);
        assert_eq!(b.coefficients(100.0).0, b.stiffness[1]);
    }
}
