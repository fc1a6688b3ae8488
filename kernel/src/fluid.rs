//! Lubricant properties: density, heat capacity and viscosity (constant, Vogel law S 31,
//! exponential law).

use crate::Real;
use crate::error::{ParamError, finite, positive};

/// Dynamic viscosity law of the liquid.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Viscosity<T> {
    /// Isoviscous η, Pa·s (validation against isoviscous design tables).
    Constant(T),
    /// Vogel law η(T) = a·exp(b/(T + c)) (S 31): `a` in Pa·s, `b` and `c` in K, T in K.
    Vogel {
        /// Pre-factor a, Pa·s.
        a: T,
        /// Activation temperature b, K.
        b: T,
        /// Temperature shift c, K (often negative, e.g. -150 K for mineral oils).
        c: T,
    },
    /// Exponential (Reynolds) law η(T) = η_ref·exp(−β (T − T_ref)): a fit of a mineral oil
    /// over a narrow temperature band.
    Exponential {
        /// Viscosity η_ref at the reference temperature, Pa·s.
        eta_ref: T,
        /// Reference temperature T_ref, K.
        t_ref: T,
        /// Temperature coefficient β, 1/K (≥ 0: the viscosity falls as the oil warms; 0 is
        /// isoviscous).
        beta: T,
    },
}

impl<T: Real> Viscosity<T> {
    /// Viscosity η at absolute temperature `temperature` (K), Pa·s.
    ///
    /// For the Vogel law the caller keeps `temperature + c > 0` ([`Viscosity::validate_at`]
    /// checks it); outside that range the law has no physical meaning.
    #[inline]
    pub fn at(&self, temperature: T) -> T {
        match *self {
            Self::Constant(eta) => eta,
            Self::Vogel { a, b, c } => a * (b / (temperature + c)).exp(),
            Self::Exponential {
                eta_ref,
                t_ref,
                beta,
            } => eta_ref * (-(beta * (temperature - t_ref))).exp(),
        }
    }

    /// Checks the law's parameters and that it gives a positive, finite viscosity at
    /// `temperature` (K).
    pub fn validate_at(&self, temperature: T) -> Result<(), ParamError> {
        match *self {
            Self::Constant(eta) => positive(eta, "viscosity eta (Pa s)").map(|_| ()),
            Self::Vogel { a, b, c } => {
                positive(a, "Vogel coefficient a (Pa s)")?;
                finite(b, "Vogel coefficient b (K)")?;
                finite(c, "Vogel coefficient c (K)")?;
                positive(temperature, "temperature (K)")?;
                positive(temperature + c, "temperature + Vogel c (K)")?;
                positive(
                    self.at(temperature),
                    "Vogel viscosity at temperature (Pa s)",
                )?;
                Ok(())
            }
            Self::Exponential {
                eta_ref,
                t_ref,
                beta,
            } => {
                positive(eta_ref, "reference viscosity eta_ref (Pa s)")?;
                positive(t_ref, "reference temperature t_ref (K)")?;
                crate::error::in_range(beta, T::ZERO, T::ONE, "viscosity coefficient beta (1/K)")?;
                positive(temperature, "temperature (K)")?;
                positive(
                    self.at(temperature),
                    "exponential viscosity at temperature (Pa s)",
                )?;
                Ok(())
            }
        }
    }
}

/// Liquid lubricant. Density is independent of temperature (S §5).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Fluid<T> {
    /// Liquid density ρ, kg/m³.
    pub density: T,
    /// Specific heat capacity c_p, J/(kg·K).
    pub specific_heat: T,
    /// Viscosity law.
    pub viscosity: Viscosity<T>,
}

impl<T: Real> Fluid<T> {
    /// Checks all fields at the temperature `temperature` (K).
    pub fn validate_at(&self, temperature: T) -> Result<(), ParamError> {
        positive(self.density, "fluid density (kg/m^3)")?;
        positive(self.specific_heat, "fluid specific heat (J/(kg K))")?;
        self.viscosity.validate_at(temperature)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Vogel law against a hand calculation: a = 5e-5 Pa s, b = 900 K, c = -160 K at 373.15 K
    /// gives 5e-5 * exp(900 / 213.15) = 3.40978e-3 Pa s (computed independently with Python).
    #[test]
    fn vogel_matches_closed_form() {
        let v = Viscosity::Vogel {
            a: 5e-5,
            b: 900.0,
            c: -160.0,
        };
        let eta: f64 = v.at(373.15);
        let expected = 5e-5 * (900.0f64 / 213.15).exp();
        assert!((eta - expected).abs() / expected < 1e-14);
        assert!((eta - 3.40978e-3).abs() < 1e-8);
        // Viscosity falls with temperature.
        assert!(v.at(393.15) < eta);
    }

    /// Exponential law against a hand calculation: η_ref = 0.02 Pa s at 313.15 K, β = 0.03 /K;
    /// at 353.15 K, 0.02·exp(−1.2) = 6.02388e-3 Pa s. η_ref exactly at T_ref (exp(0) = 1), and
    /// isoviscous for β = 0.
    #[test]
    fn exponential_matches_closed_form() {
        let v = Viscosity::Exponential {
            eta_ref: 0.02,
            t_ref: 313.15,
            beta: 0.03,
        };
        let eta: f64 = v.at(353.15);
        assert!((eta - 0.02 * (-1.2f64).exp()).abs() < 1e-15);
        assert!((eta - 6.02388e-3).abs() < 1e-8);
        assert_eq!(v.at(313.15), 0.02);
        let flat = Viscosity::Exponential {
            eta_ref: 0.02,
            t_ref: 313.15,
            beta: 0.0,
        };
        assert_eq!(flat.at(400.0), 0.02);
        assert_eq!(
            Viscosity::Exponential {
                eta_ref: 0.02,
                t_ref: 313.15,
                beta: -0.01
            }
            .validate_at(300.0),
            Err(ParamError::OutOfRange("viscosity coefficient beta (1/K)"))
        );
    }

    #[test]
    fn validation_names_the_field() {
        let v = Viscosity::Vogel {
            a: 5e-5,
            b: 900.0,
            c: -400.0,
        };
        assert_eq!(
            v.validate_at(373.15),
            Err(ParamError::NonPositive("temperature + Vogel c (K)"))
        );
        assert_eq!(
            Viscosity::Constant(f64::NAN).validate_at(300.0),
            Err(ParamError::NonFinite("viscosity eta (Pa s)"))
        );
    }
}
