//! Thermal helpers of the kernel: thermal clearance change (S 32).
//!
//! The lumped film energy balance lives here too once the film solver provides friction
//! power and flows.

use crate::Real;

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
