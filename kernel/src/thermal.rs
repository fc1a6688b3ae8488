//! Thermal helpers of the kernel: thermal clearance change (S 32) and the lumped (bulk)
//! energy balance of a film.

use crate::Real;
use crate::error::ParamError;

/// Lumped energy balance of a film (the classical effective-temperature method): the oil
/// that flows through the film carries the share `heat_fraction` of the dissipated power `P`
/// out, so it leaves at `T_out = T_in + κ P/(ρ c_p Q)`; the film's viscosity is taken at the
/// mean of inlet and outlet, `T_eff = T_in + κ P/(2 ρ c_p Q)` (Raimondi and Boyd's
/// convention). The rest `(1 − κ) P` is conducted into journal and bore. Solved by the caller
/// as a fixed point (P and Q depend on the viscosity at `T_eff`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LumpedFilm<T> {
    /// Share κ of the dissipated power carried out by the film's oil flow, in (0, 1].
    pub heat_fraction: T,
}

impl<T: Real> LumpedFilm<T> {
    /// Effective film temperature, K, for supply temperature `t_in` (K), dissipated power
    /// `power` (W), through-flow `flow` (m³/s, the oil leaving the film), density `rho`
    /// (kg/m³) and specific heat `cp` (J/(kg·K)). Errors name the argument (no panic, no NaN).
    pub fn effective_temperature(
        &self,
        t_in: T,
        power: T,
        flow: T,
        rho: T,
        cp: T,
    ) -> Result<T, ParamError> {
        let k = self.heat_fraction;
        if !(k > T::ZERO && k <= T::ONE) {
            return Err(ParamError::OutOfRange("heat fraction (in (0, 1])"));
        }
        crate::error::positive(t_in, "supply temperature (K)")?;
        crate::error::positive(flow, "film through-flow (m^3/s)")?;
        crate::error::positive(rho, "density (kg/m^3)")?;
        crate::error::positive(cp, "specific heat (J/(kg K))")?;
        crate::error::finite(power, "dissipated power (W)")?;
        Ok(t_in + k * power.max(T::ZERO) / (T::TWO * rho * cp * flow))
    }
}

/// Relative clearance Ψ = c/R as a function of temperature (S 32):
/// `Ψ(T) = Ψ_ref + (α_H − α_S·d_S/d_H)·(T − T_ref)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ThermalClearance<T> {
    /// Relative clearance Ψ_ref = c/R at the reference temperature, dimensionless.
    pub relative_clearance_ref: T,
    /// Reference temperature T_ref, K.
    pub temperature_ref: T,
    /// Thermal expansion coefficient of the bore (housing or ring) α_H, 1/K.
    pub expansion_bore: T,
    /// Thermal expansion coefficient of the journal (shaft or ring) α_S, 1/K.
    pub expansion_journal: T,
    /// Diameter ratio d_S/d_H of journal to bore, dimensionless (≈ 1 for thin films).
    pub diameter_ratio: T,
}

impl<T: Real> ThermalClearance<T> {
    /// Relative clearance Ψ at temperature `t` (K), dimensionless.
    #[inline]
    pub fn relative_clearance(&self, t: T) -> T {
        self.relative_clearance_ref
            + (self.expansion_bore - self.expansion_journal * self.diameter_ratio)
                * (t - self.temperature_ref)
    }

    /// Radial clearance c = Ψ(T)·R at temperature `t` (K) for radius `radius` (m), m.
    #[inline]
    pub fn clearance(&self, t: T, radius: T) -> T {
        self.relative_clearance(t) * radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lumped_film_closes_its_energy_balance() {
        // 500 W into 1e-5 m^3/s of oil (850 kg/m^3, 2000 J/(kg K)) with 60 % to the oil:
        // T_out - T_in = 0.6 * 500 / 17 W/K = 17.647 K, T_eff halfway.
        let m = LumpedFilm { heat_fraction: 0.6 };
        let t: f64 = m
            .effective_temperature(353.15, 500.0, 1e-5, 850.0, 2000.0)
            .unwrap();
        let rise = 0.6 * 500.0 / (850.0 * 2000.0 * 1e-5);
        assert!((t - (353.15 + rise / 2.0)).abs() < 1e-12);
        // Energy carried out = kappa * P.
        assert!(((t - 353.15) * 2.0 * 850.0 * 2000.0 * 1e-5 - 300.0).abs() < 1e-9);
        assert!(
            m.effective_temperature(353.15, 500.0, 0.0, 850.0, 2000.0)
                .is_err()
        );
        assert!(
            LumpedFilm { heat_fraction: 1.5 }
                .effective_temperature(353.15, 1.0, 1.0, 1.0, 1.0)
                .is_err()
        );
        assert!(
            m.effective_temperature(353.15, f64::NAN, 1.0, 1.0, 1.0)
                .is_err()
        );
    }

    #[test]
    fn steel_journal_in_bronze_bore_opens_when_hot() {
        // Bronze bore (19e-6/K) around a steel journal (12e-6/K): the clearance grows by
        // (19e-6 - 12e-6) * 50 K = 3.5e-4 in Psi for 50 K of heating (hand calculation).
        let m = ThermalClearance {
            relative_clearance_ref: 2e-3,
            temperature_ref: 293.15,
            expansion_bore: 19e-6,
            expansion_journal: 12e-6,
            diameter_ratio: 1.0,
        };
        let psi: f64 = m.relative_clearance(343.15);
        assert!((psi - (2e-3 + 3.5e-4)).abs() < 1e-15);
        assert!((m.clearance(343.15, 0.01) - 2.35e-5).abs() < 1e-15);
        // An aluminium housing around a steel ring shrinks the outer gap only if alpha_H < alpha_S.
        let shrink = ThermalClearance {
            expansion_bore: 10e-6,
            ..m
        };
        assert!(shrink.relative_clearance(343.15) < 2e-3);
    }
}
