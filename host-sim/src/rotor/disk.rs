//! Rigid disks (wheels, sealing disk, thrust collar) and unbalances attached to nodes.

use super::assembly::NodeId;
use super::material::Material;

/// Rigid disk attached to a node: mass and inertias, no stiffness.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disk {
    /// Node the disk centre sits on.
    pub node: NodeId,
    /// Mass m, kg.
    pub mass: f64,
    /// Polar moment of inertia I_p about the shaft axis, kg m^2.
    pub polar_inertia: f64,
    /// Diametral (transverse) moment of inertia I_d about a diameter through the disk's centre
    /// of mass, kg m^2.
    pub diametral_inertia: f64,
}

impl Disk {
    /// Disk from its mass (kg) and inertias (kg m^2).
    pub fn new(node: NodeId, mass: f64, polar_inertia: f64, diametral_inertia: f64) -> Self {
        Self {
            node,
            mass,
            polar_inertia,
            diametral_inertia,
        }
    }

    /// Disk from a cylinder (ring) of `width` (axial length), `inner_diameter` and
    /// `outer_diameter` (all m) of `material`, centred on the node:
    /// `m = rho pi/4 (d_o^2 - d_i^2) w`, `I_p = m (d_o^2 + d_i^2) / 8`,
    /// `I_d = I_p / 2 + m w^2 / 12`.
    pub fn from_geometry(
        node: NodeId,
        material: &Material,
        width: f64,
        inner_diameter: f64,
        outer_diameter: f64,
    ) -> Self {
        let (di2, do2) = (inner_diameter.powi(2), outer_diameter.powi(2));
        let mass = material.density * core::f64::consts::FRAC_PI_4 * (do2 - di2) * width;
        let polar_inertia = mass * (do2 + di2) / 8.0;
        let diametral_inertia = polar_inertia / 2.0 + mass * width * width / 12.0;
        Self {
            node,
            mass,
            polar_inertia,
            diametral_inertia,
        }
    }
}

/// Static unbalance at a node: an eccentric point mass `m_u` at radius `e` that rotates with
/// the shaft.
///
/// With the spin angle `phi(t)` (rad), speed `Omega = dphi/dt` and angular acceleration
/// `alpha = dOmega/dt`, the unbalance mass sits at `e (cos(phi + phase), sin(phi + phase))`
/// relative to the shaft centre and loads the shaft with its inertia force
///
/// ```text
/// F_x = m_u e (Omega^2 cos(phi + phase) + alpha sin(phi + phase))
/// F_y = m_u e (Omega^2 sin(phi + phase) - alpha cos(phi + phase))
/// ```
///
/// (Friswell et al. 2010, eq. 3.100, with the angular-acceleration term).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unbalance {
    /// Node the unbalance acts on.
    pub node: NodeId,
    /// Unbalance magnitude m_u e, kg m.
    pub magnitude: f64,
    /// Angular position at spin angle zero, measured from +x towards +y, rad.
    pub phase: f64,
}

impl Unbalance {
    /// Force `(F_x, F_y)` in N at spin angle `angle` (rad), speed `speed` (rad/s) and angular
    /// acceleration `acceleration` (rad/s^2).
    pub fn force(&self, angle: f64, speed: f64, acceleration: f64) -> [f64; 2] {
        let (s, c) = (angle + self.phase).sin_cos();
        let w2 = speed * speed;
        [
            self.magnitude * (w2 * c + acceleration * s),
            self.magnitude * (w2 * s - acceleration * c),
        ]
    }
}
