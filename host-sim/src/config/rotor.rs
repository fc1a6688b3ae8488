//! Case-file (TOML) types of the rotor: `[material]`, `[[shaft]]`, `[[disk]]`, `[[bearing]]`,
//! `[[unbalance]]`. SI units unless a key says otherwise (`speeds_rpm`, `phase_deg`).
//!
//! These tables are shared by every case that contains a rotor (`whirl modes`, the run-up):
//! a case type lists the same fields next to its own and calls [`RotorConfig::build`]. Every
//! table rejects unknown keys. The reference of every key is `docs/rotor.md`.

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};

use super::check::non_negative;
use super::parse_error;
use crate::SimError;
use crate::units::RAD_PER_S_PER_RPM;

/// `[material]`: shaft material; steel ([`crate::rotor::Material::steel`]) when the table is absent.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialConfig {
    /// Density rho, kg/m^3.
    pub density: f64,
    /// Young's modulus E, Pa.
    pub youngs_modulus: f64,
    /// Shear modulus G, Pa (give this or `poisson_ratio`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_modulus: Option<f64>,
    /// Poisson ratio nu, dimensionless (give this or `shear_modulus`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
}

/// `[[shaft]]`: one shaft element; elements follow each other along +z and node `i` is the
/// left end of element `i`.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftConfig {
    /// Element length, m.
    pub length: f64,
    /// Outer diameter, m.
    pub outer_diameter: f64,
    /// Inner diameter (bore), m; 0 for a solid shaft.
    #[serde(default)]
    pub inner_diameter: f64,
    /// Mass carried without stiffness (blades, nuts, sleeves), spread over the element, kg.
    #[serde(default)]
    pub added_mass: f64,
}

/// `[[disk]]`: rigid disk at a node, given by mass and inertias or by geometry.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DiskConfig {
    /// Node index.
    pub node: u32,
    /// Label (e.g. "compressor wheel"), informative only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Mass, kg (with `polar_inertia` and `diametral_inertia`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Polar moment of inertia about the axis, kg m^2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polar_inertia: Option<f64>,
    /// Diametral moment of inertia about a diameter through the disk's centre, kg m^2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diametral_inertia: Option<f64>,
    /// Geometry instead of mass and inertias: axial width, m (material from `[material]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<f64>,
    /// Geometry: outer diameter, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_diameter: Option<f64>,
    /// Geometry: inner diameter, m (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_diameter: Option<f64>,
}

/// A bearing coefficient: one number (speed-independent) or one number per entry of the
/// bearing's `speeds_rpm`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Coefficient {
    /// Same value at every speed.
    Constant(f64),
    /// One value per table speed.
    Table(Vec<f64>),
}

impl Default for Coefficient {
    fn default() -> Self {
        Self::Constant(0.0)
    }
}

impl<'de> Deserialize<'de> for Coefficient {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Coefficient;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a number or an array of numbers (one per entry of speeds_rpm)")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Coefficient, E> {
                Ok(Coefficient::Constant(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Coefficient, E> {
                Ok(Coefficient::Constant(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Coefficient, E> {
                Ok(Coefficient::Constant(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Coefficient, A::Error> {
                let mut out = Vec::new();
                while let Some(v) = seq.next_element::<f64>()? {
                    out.push(v);
                }
                Ok(Coefficient::Table(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// `[[bearing]]`: linear bearing or seal at a node. `F = -K q - C q'` on `(x, y)`.
#[derive(Clone, Debug, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BearingConfig {
    /// Node index.
    pub node: u32,
    /// Label (e.g. "turbine bearing"), informative only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Table speeds for speed-dependent coefficients, rpm, strictly increasing. Coefficients
    /// given as arrays have one value per entry; single numbers apply at every speed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speeds_rpm: Option<Vec<f64>>,
    /// Stiffness k_xx, N/m.
    #[serde(default)]
    pub kxx: Coefficient,
    /// Stiffness k_xy (force in x per displacement in y), N/m.
    #[serde(default)]
    pub kxy: Coefficient,
    /// Stiffness k_yx, N/m.
    #[serde(default)]
    pub kyx: Coefficient,
    /// Stiffness k_yy, N/m.
    #[serde(default)]
    pub kyy: Coefficient,
    /// Damping c_xx, N s/m.
    #[serde(default)]
    pub cxx: Coefficient,
    /// Damping c_xy, N s/m.
    #[serde(default)]
    pub cxy: Coefficient,
    /// Damping c_yx, N s/m.
    #[serde(default)]
    pub cyx: Coefficient,
    /// Damping c_yy, N s/m.
    #[serde(default)]
    pub cyy: Coefficient,
    /// Isotropic tilt stiffness on theta_x, theta_y, N m/rad.
    #[serde(default)]
    pub tilt_stiffness: f64,
    /// Isotropic tilt damping, N m s/rad.
    #[serde(default)]
    pub tilt_damping: f64,
    /// Axial stiffness (thrust bearing), N/m.
    #[serde(default)]
    pub kzz: f64,
    /// Axial damping, N s/m.
    #[serde(default)]
    pub czz: f64,
}

/// `[[unbalance]]`: static unbalance at a node.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct UnbalanceConfig {
    /// Node index.
    pub node: u32,
    /// Unbalance m_u e, kg m (1 g mm = 1e-6 kg m).
    pub magnitude: f64,
    /// Angular position at spin angle 0, from +x towards +y, degrees.
    #[serde(default)]
    pub phase_deg: f64,
}

/// The rotor tables of a case file.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RotorConfig {
    /// Shaft material; steel when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<MaterialConfig>,
    /// Shaft elements, in order along the axis.
    pub shaft: Vec<ShaftConfig>,
    /// Rigid disks.
    #[serde(default)]
    pub disk: Vec<DiskConfig>,
    /// Linear bearings and seals.
    #[serde(default)]
    pub bearing: Vec<BearingConfig>,
    /// Unbalances.
    #[serde(default)]
    pub unbalance: Vec<UnbalanceConfig>,
}

/// `[analysis]` of a `whirl modes` case.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisConfig {
    /// Spin speeds, rpm, strictly increasing, >= 0.
    pub speeds_rpm: Vec<f64>,
    /// Number of modes reported per speed (lowest damped natural frequencies).
    #[serde(default = "default_modes")]
    pub modes: usize,
    /// Fixed-interface modes kept by the Craig-Bampton reduction; 0 solves the full model.
    /// Default `4 modes + 24`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interior_modes: Option<usize>,
}

fn default_modes() -> usize {
    8
}

/// A `whirl modes` case: the rotor tables plus `[analysis]`.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ModesCase {
    /// Shaft material; steel when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<MaterialConfig>,
    /// Shaft elements, in order along the axis.
    pub shaft: Vec<ShaftConfig>,
    /// Rigid disks.
    #[serde(default)]
    pub disk: Vec<DiskConfig>,
    /// Linear bearings and seals.
    #[serde(default)]
    pub bearing: Vec<BearingConfig>,
    /// Unbalances (not used by the modal analysis).
    #[serde(default)]
    pub unbalance: Vec<UnbalanceConfig>,
    /// Speeds and number of modes.
    pub analysis: AnalysisConfig,
}

impl ModesCase {
    /// Parses a case from TOML text. Errors are one line with the line number and the key.
    pub fn from_toml(path: &str, text: &str) -> Result<Self, SimError> {
        toml::from_str(text).map_err(|e| parse_error(path, text, &e))
    }

    /// The rotor tables.
    pub fn rotor(&self) -> RotorConfig {
        RotorConfig {
            material: self.material.clone(),
            shaft: self.shaft.clone(),
            disk: self.disk.clone(),
            bearing: self.bearing.clone(),
            unbalance: self.unbalance.clone(),
        }
    }

    /// Validated speeds, rad/s.
    pub fn speeds(&self) -> Result<Vec<f64>, SimError> {
        let s = &self.analysis.speeds_rpm;
        if s.is_empty() {
            return Err(SimError::config(
                "analysis.speeds_rpm",
                "needs at least one speed, in rpm",
            ));
        }
        for (i, v) in s.iter().enumerate() {
            non_negative(&format!("analysis.speeds_rpm[{i}]"), *v, "rpm")?;
            if i > 0 && *v <= s[i - 1] {
                return Err(SimError::config(
                    format!("analysis.speeds_rpm[{i}]"),
                    format!(
                        "must be strictly increasing, in rpm; got {v} after {}",
                        s[i - 1]
                    ),
                ));
            }
        }
        if self.analysis.modes == 0 {
            return Err(SimError::config(
                "analysis.modes",
                "must be at least 1 (number of modes)",
            ));
        }
        Ok(s.iter().map(|v| v * RAD_PER_S_PER_RPM).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CASE: &str = r#"
[[shaft]]
length = 0.1
outer_diameter = 0.02
[[shaft]]
length = 0.1
outer_diameter = 0.02
[[bearing]]
node = 0
speeds_rpm = [0.0, 1000.0]
kxx = [1e6, 2e6]
kyy = 1e6
[analysis]
speeds_rpm = [0.0, 500.0]
"#;

    #[test]
    fn parses_tables_and_coefficient_forms() {
        let case = ModesCase::from_toml("case.toml", CASE).unwrap();
        let rotor = case.rotor().build().unwrap();
        let (k, _) = rotor.bearings()[0].coefficients(500.0 * RAD_PER_S_PER_RPM);
        assert!((k[0][0] - 1.5e6).abs() < 1e-6 && (k[1][1] - 1e6).abs() < 1e-9);
        assert_eq!(case.analysis.modes, 8);
    }

    #[test]
    fn errors_name_the_key() {
        let bad = CASE.replace(
            "length = 0.1\nouter_diameter = 0.02\n[[bearing]]",
            "length = -0.1\nouter_diameter = 0.02\n[[bearing]]",
        );
        let e = ModesCase::from_toml("c", &bad)
            .unwrap()
            .rotor()
            .build()
            .unwrap_err()
            .to_string();
        assert!(e.contains("shaft[1].length") && e.contains(" m;"), "{e}");
        let bad = CASE.replace("kyy = 1e6", "kyy = 1e6\nkzx = 3.0");
        let e = ModesCase::from_toml("c", &bad).unwrap_err().to_string();
        assert!(
            e.contains("kzx") && e.contains("line 13") && !e.contains('\n'),
            "{e}"
        );
        let bad = CASE.replace("kxx = [1e6, 2e6]", "kxx = [1e6]");
        let e = ModesCase::from_toml("c", &bad)
            .unwrap()
            .rotor()
            .build()
            .unwrap_err()
            .to_string();
        assert!(e.contains("bearing[0].kxx"), "{e}");
        let bad = CASE.replace("node = 0", "node = 7");
        let e = ModesCase::from_toml("c", &bad)
            .unwrap()
            .rotor()
            .build()
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("bearing[0].node") && e.contains("out of range"),
            "{e}"
        );
        let bad = CASE.replace("length = 0.1", "length = nan");
        let e = ModesCase::from_toml("c", &bad)
            .unwrap()
            .rotor()
            .build()
            .unwrap_err()
            .to_string();
        assert!(e.contains("shaft[0].length") && e.contains("NaN"), "{e}");
    }
}
