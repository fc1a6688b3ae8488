//! Shaft material and the shear coefficient of circular sections.

use crate::SimError;
use crate::config::check::positive;

/// Isotropic, linear-elastic shaft material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Density rho, kg/m^3.
    pub density: f64,
    /// Young's modulus E, Pa.
    pub youngs_modulus: f64,
    /// Shear modulus G, Pa.
    pub shear_modulus: f64,
}

impl Material {
    /// Validated material from density (kg/m^3), Young's modulus (Pa) and shear modulus (Pa).
    ///
    /// The Poisson ratio `E / (2 G) - 1` must lie in `(-1, 0.5]`, otherwise the pair of moduli is
    /// not a physical isotropic material.
    pub fn new(density: f64, youngs_modulus: f64, shear_modulus: f64) -> Result<Self, SimError> {
        positive("material.density", density, "kg/m^3")?;
        positive("material.youngs_modulus", youngs_modulus, "Pa")?;
        positive("material.shear_modulus", shear_modulus, "Pa")?;
        let material = Self {
            density,
            youngs_modulus,
            shear_modulus,
        };
        let nu = material.poisson_ratio();
        if !(nu > -1.0 && nu <= 0.5) {
            return Err(SimError::config(
                "material.shear_modulus",
                format!(
                    "implies a Poisson ratio E/(2G) - 1 = {nu:.3} outside (-1, 0.5]; give G in Pa \
                     consistent with youngs_modulus"
                ),
            ));
        }
        Ok(material)
    }

    /// Validated material from density (kg/m^3), Young's modulus (Pa) and Poisson ratio (-),
    /// with `G = E / (2 (1 + nu))`.
    pub fn with_poisson_ratio(
        density: f64,
        youngs_modulus: f64,
        poisson_ratio: f64,
    ) -> Result<Self, SimError> {
        if !(poisson_ratio.is_finite() && poisson_ratio > -1.0 && poisson_ratio <= 0.5) {
            return Err(SimError::config(
                "material.poisson_ratio",
                format!("must lie in (-1, 0.5] (dimensionless); got {poisson_ratio}"),
            ));
        }
        Self::new(
            density,
            youngs_modulus,
            youngs_modulus / (2.0 * (1.0 + poisson_ratio)),
        )
    }

    /// Structural steel: rho = 7810 kg/m^3, E = 2.11e11 Pa, G = 8.12e10 Pa (nu ~ 0.30).
    pub const fn steel() -> Self {
        Self {
            density: 7810.0,
            youngs_modulus: 2.11e11,
            shear_modulus: 8.12e10,
        }
    }

    /// Poisson ratio nu = E / (2 G) - 1, dimensionless.
    pub fn poisson_ratio(&self) -> f64 {
        self.youngs_modulus / (2.0 * self.shear_modulus) - 1.0
    }
}

/// Shear coefficient kappa of a (hollow) circular cross-section after Cowper (1966), "The shear
/// coefficient in Timoshenko's beam theory", J. Appl. Mech. 33, Table 1:
///
/// `kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2)`, `m = d_i / d_o`.
///
/// A solid section (`m = 0`) gives `6 (1 + nu) / (7 + 6 nu)` (0.886 for nu = 0.3); a thin tube
/// (`m -> 1`) gives `2 (1 + nu) / (4 + 3 nu)` (0.53 for nu = 0.3).
pub fn cowper_shear_coefficient(
    poisson_ratio: f64,
    inner_diameter: f64,
    outer_diameter: f64,
) -> f64 {
    let nu = poisson_ratio;
    let m = inner_diameter / outer_diameter;
    let m2 = m * m;
    let a = (1.0 + m2) * (1.0 + m2);
    6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cowper's solid-section value for nu = 0.3 is 6 * 1.3 / 8.8 = 0.886364 (his Table 1).
    #[test]
    fn cowper_solid_and_thin_tube() {
        let solid = cowper_shear_coefficient(0.3, 0.0, 1.0);
        assert!((solid - 7.8 / 8.8).abs() < 1e-12);
        let thin = cowper_shear_coefficient(0.3, 0.999_999, 1.0);
        assert!((thin - 2.6 / 4.9).abs() < 1e-5, "{thin}");
    }

    #[test]
    fn steel_poisson_ratio_and_validation() {
        assert!((Material::steel().poisson_ratio() - 0.2993).abs() < 1e-3);
        assert!(
            Material::new(7800.0, 2e11, 5e10).is_err(),
            "nu = 1 is not physical"
        );
        let m = Material::with_poisson_ratio(7800.0, 2.0e11, 0.25).unwrap();
        assert!((m.shear_modulus - 8.0e10).abs() < 1.0);
        assert!(Material::new(f64::NAN, 2e11, 8e10).is_err());
    }
}
