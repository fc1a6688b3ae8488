//! Builds the runtime [`Rotor`] from its case-file tables ([`crate::config::RotorConfig`]).

use super::assembly::{NodeId, Rotor};
use super::bearing::{Coefficients2, LinearBearing};
use super::campbell::RAD_PER_S_PER_RPM;
use super::disk::{Disk, Unbalance};
use super::material::Material;
use super::shaft::ShaftElement;
use crate::SimError;
use crate::config::check::{non_negative, positive};
use crate::config::{BearingConfig, Coefficient, DiskConfig, MaterialConfig, RotorConfig};

impl MaterialConfig {
    /// Validated runtime material.
    pub fn build(&self) -> Result<Material, SimError> {
        match (self.shear_modulus, self.poisson_ratio) {
            (Some(g), None) => Material::new(self.density, self.youngs_modulus, g),
            (None, Some(nu)) => Material::with_poisson_ratio(self.density, self.youngs_modulus, nu),
            (Some(_), Some(_)) => Err(SimError::config(
                "material.poisson_ratio",
                "give either shear_modulus (Pa) or poisson_ratio (-), not both",
            )),
            (None, None) => Err(SimError::config(
                "material.shear_modulus",
                "missing: give shear_modulus (Pa) or poisson_ratio (-)",
            )),
        }
    }
}

fn node_id(key: String, node: u32) -> Result<NodeId, SimError> {
    u16::try_from(node)
        .map(NodeId)
        .map_err(|_| SimError::config(key, format!("node {node} is out of range")))
}

impl RotorConfig {
    /// Validates the tables and builds the [`Rotor`]. Errors name the key, e.g.
    /// `shaft[3].length` (0-based position of the table in its array) and its unit.
    pub fn build(&self) -> Result<Rotor, SimError> {
        let material = match &self.material {
            Some(m) => m.build()?,
            None => Material::steel(),
        };
        let elements: Vec<ShaftElement> = self
            .shaft
            .iter()
            .map(|s| {
                ShaftElement::cylinder(s.length, s.inner_diameter, s.outer_diameter, &material)
                    .with_added_mass(s.added_mass)
            })
            .collect();
        let disks = self
            .disk
            .iter()
            .enumerate()
            .map(|(i, d)| disk(i, d, &material))
            .collect::<Result<Vec<_>, _>>()?;
        let bearings = self
            .bearing
            .iter()
            .enumerate()
            .map(|(i, b)| bearing(i, b))
            .collect::<Result<Vec<_>, _>>()?;
        let unbalances = self
            .unbalance
            .iter()
            .enumerate()
            .map(|(i, u)| {
                Ok(Unbalance {
                    node: node_id(format!("unbalance[{i}].node"), u.node)?,
                    magnitude: u.magnitude,
                    phase: u.phase_deg.to_radians(),
                })
            })
            .collect::<Result<Vec<_>, SimError>>()?;
        Rotor::new(elements, disks, bearings, unbalances)
    }
}

fn disk(i: usize, d: &DiskConfig, material: &Material) -> Result<Disk, SimError> {
    let node = node_id(format!("disk[{i}].node"), d.node)?;
    let inertial = [d.mass, d.polar_inertia, d.diametral_inertia];
    let geometric = d.width.is_some() || d.outer_diameter.is_some() || d.inner_diameter.is_some();
    match (inertial, geometric) {
        ([Some(m), Some(ip), Some(id)], false) => Ok(Disk::new(node, m, ip, id)),
        ([None, None, None], true) => {
            let width = d
                .width
                .ok_or_else(|| SimError::config(format!("disk[{i}].width"), "missing, in m"))?;
            let od = d.outer_diameter.ok_or_else(|| {
                SimError::config(format!("disk[{i}].outer_diameter"), "missing, in m")
            })?;
            let id = d.inner_diameter.unwrap_or(0.0);
            positive(&format!("disk[{i}].width"), width, "m")?;
            positive(&format!("disk[{i}].outer_diameter"), od, "m")?;
            non_negative(&format!("disk[{i}].inner_diameter"), id, "m")?;
            if id >= od {
                return Err(SimError::config(
                    format!("disk[{i}].inner_diameter"),
                    format!("must be smaller than outer_diameter ({od} m), in m; got {id}"),
                ));
            }
            Ok(Disk::from_geometry(node, material, width, id, od))
        }
        _ => Err(SimError::config(
            format!("disk[{i}]"),
            "give either mass (kg), polar_inertia and diametral_inertia (kg m^2), or width, \
             outer_diameter and inner_diameter (m)",
        )),
    }
}

fn bearing(i: usize, b: &BearingConfig) -> Result<LinearBearing, SimError> {
    let node = node_id(format!("bearing[{i}].node"), b.node)?;
    let speeds_rpm = b.speeds_rpm.clone().unwrap_or_else(|| vec![0.0]);
    let n = speeds_rpm.len();
    if n == 0 {
        return Err(SimError::config(
            format!("bearing[{i}].speeds_rpm"),
            "must not be empty, in rpm",
        ));
    }
    let table = |name: &str, c: &Coefficient, unit: &str| -> Result<Vec<f64>, SimError> {
        match c {
            Coefficient::Constant(v) => Ok(vec![*v; n]),
            Coefficient::Table(v) if v.len() == n && b.speeds_rpm.is_some() => Ok(v.clone()),
            Coefficient::Table(v) => Err(SimError::config(
                format!("bearing[{i}].{name}"),
                format!(
                    "has {} values but speeds_rpm has {}: give one value per table speed, in {unit}",
                    v.len(),
                    if b.speeds_rpm.is_some() { n } else { 0 }
                ),
            )),
        }
    };
    let kxx = table("kxx", &b.kxx, "N/m")?;
    let kxy = table("kxy", &b.kxy, "N/m")?;
    let kyx = table("kyx", &b.kyx, "N/m")?;
    let kyy = table("kyy", &b.kyy, "N/m")?;
    let cxx = table("cxx", &b.cxx, "N s/m")?;
    let cxy = table("cxy", &b.cxy, "N s/m")?;
    let cyx = table("cyx", &b.cyx, "N s/m")?;
    let cyy = table("cyy", &b.cyy, "N s/m")?;
    let stiffness: Vec<Coefficients2> = (0..n)
        .map(|j| [[kxx[j], kxy[j]], [kyx[j], kyy[j]]])
        .collect();
    let damping: Vec<Coefficients2> = (0..n)
        .map(|j| [[cxx[j], cxy[j]], [cyx[j], cyy[j]]])
        .collect();
    Ok(LinearBearing {
        node,
        speeds: speeds_rpm.iter().map(|s| s * RAD_PER_S_PER_RPM).collect(),
        stiffness,
        damping,
        tilt_stiffness: b.tilt_stiffness,
        tilt_damping: b.tilt_damping,
        axial_stiffness: b.kzz,
        axial_damping: b.czz,
    })
}
