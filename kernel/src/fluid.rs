//! Lubricant properties: density, heat capacity, thermal conductivity and viscosity
//! (constant, Vogel law S 31, exponential law, measured table).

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
    /// Measured viscosities at up to [`MAX_VISCOSITY_POINTS`] temperatures, interpolated
    /// linearly in ln η ([`ViscosityTable`]).
    Table(ViscosityTable<T>),
}

/// Most points a [`ViscosityTable`] holds.
pub const MAX_VISCOSITY_POINTS: usize = 16;

/// A viscosity table: η at 2 to [`MAX_VISCOSITY_POINTS`] temperatures, held in fixed arrays
/// (no heap; `Copy`).
///
/// Between two points ln η is linear in T (log-linear interpolation, the usual convention
/// for oil viscosity tables: exact for an exponential law, and η stays positive). Beyond the
/// table the end segments are extended in the same way (log-linear extrapolation): η stays
/// positive and follows the trend of the nearest two points. Nothing warns when a
/// temperature leaves the table; give points covering the temperatures the film reaches.
///
/// Built only by [`ViscosityTable::new`], which checks the points: a table is valid by
/// construction.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ViscosityTable<T> {
    /// Temperatures, K, strictly increasing; entries from `n` on are unused (zero).
    temperature: [T; MAX_VISCOSITY_POINTS],
    /// ln(η / (1 Pa·s)) at each temperature; entries from `n` on are unused (zero).
    ln_eta: [T; MAX_VISCOSITY_POINTS],
    /// Number of points, 2 to [`MAX_VISCOSITY_POINTS`].
    n: u8,
}

impl<T: Real> ViscosityTable<T> {
    /// Builds the table from `points`, each `(temperature (K), viscosity η (Pa·s))`: 2 to
    /// [`MAX_VISCOSITY_POINTS`] points, temperatures finite, positive and strictly
    /// increasing, viscosities finite and positive (and their logarithm's exponential too:
    /// not at the very end of the scalar's range).
    pub fn new(points: &[(T, T)]) -> Result<Self, ParamError> {
        if points.len() < 2 || points.len() > MAX_VISCOSITY_POINTS {
            return Err(ParamError::OutOfRange(
                "viscosity table point count (2 to 16 points)",
            ));
        }
        let mut table = Self {
            temperature: [T::ZERO; MAX_VISCOSITY_POINTS],
            ln_eta: [T::ZERO; MAX_VISCOSITY_POINTS],
            n: 0,
        };
        let mut previous: Option<T> = None;
        for ((t_slot, l_slot), &(t, eta)) in table
            .temperature
            .iter_mut()
            .zip(table.ln_eta.iter_mut())
            .zip(points)
        {
            positive(t, "viscosity table temperature (K)")?;
            if previous.is_some_and(|p| !(t > p)) {
                return Err(ParamError::OutOfRange(
                    "viscosity table temperature (K, strictly increasing)",
                ));
            }
            positive(eta, "viscosity table viscosity (Pa s)")?;
            let l = eta.ln();
            // The table keeps ln η and gives η back as its exponential: a value at the end of
            // the scalar's range (f32: 3.4e38, or a subnormal) would come back infinite or
            // zero.
            positive(
                l.exp(),
                "viscosity table viscosity (Pa s, within the scalar's range)",
            )?;
            *t_slot = t;
            *l_slot = l;
            previous = Some(t);
        }
        // 2..=16 fits a u8.
        table.n = points.len() as u8;
        Ok(table)
    }

    /// The points `(temperature (K), viscosity η (Pa·s))`, in increasing temperature. η is
    /// recomputed from the stored ln η: the given values to round-off (a few ulp).
    pub fn points(&self) -> impl ExactSizeIterator<Item = (T, T)> + '_ {
        self.temperature
            .iter()
            .zip(self.ln_eta.iter())
            .take(usize::from(self.n))
            .map(|(&t, &l)| (t, l.exp()))
    }

    /// Viscosity η at `temperature` (K), Pa·s: log-linear between the points, log-linear
    /// extrapolation of the end segments beyond them. NaN for a NaN temperature.
    #[inline]
    pub fn at(&self, temperature: T) -> T {
        // The segment [k, k + 1] holding the temperature: the last point at or below it,
        // but at most the last segment's start (extrapolation above the table) and at least
        // the first (below it). The clamp keeps every index inside the arrays even if `n`
        // were out of range (a table is built valid; the firmware has no panic paths).
        let n = usize::from(self.n).clamp(2, MAX_VISCOSITY_POINTS);
        let mut k = 0;
        for (i, &t) in self.temperature.iter().enumerate().take(n - 1).skip(1) {
            if temperature >= t {
                k = i;
            }
        }
        let k = k.min(MAX_VISCOSITY_POINTS - 2);
        let (t0, t1) = (self.temperature[k], self.temperature[k + 1]);
        let (l0, l1) = (self.ln_eta[k], self.ln_eta[k + 1]);
        let s = (temperature - t0) / (t1 - t0);
        (l0 + (l1 - l0) * s).exp()
    }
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
            Self::Table(ref table) => table.at(temperature),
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
            // The points are checked when the table is built; its extrapolation can still
            // overflow or underflow far outside it.
            Self::Table(ref table) => {
                positive(temperature, "temperature (K)")?;
                positive(
                    table.at(temperature),
                    "table viscosity at temperature (Pa s)",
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
    /// Thermal conductivity of the liquid k, W/(m·K) (about 0.13 for a mineral oil).
    pub conductivity: T,
    /// Viscosity law.
    pub viscosity: Viscosity<T>,
}

impl<T: Real> Fluid<T> {
    /// Checks all fields at the temperature `temperature` (K).
    pub fn validate_at(&self, temperature: T) -> Result<(), ParamError> {
        positive(self.density, "fluid density (kg/m^3)")?;
        positive(self.specific_heat, "fluid specific heat (J/(kg K))")?;
        positive(self.conductivity, "fluid conductivity (W/(m K))")?;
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

    /// Relative difference |a − b| / |b|.
    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Oil table of the log-linear tests: 0.0300 Pa s at 313.15 K (40 °C), 0.0060 Pa s at
    /// 373.15 K (100 °C).
    fn two_point_table() -> ViscosityTable<f64> {
        ViscosityTable::new(&[(313.15, 0.0300), (373.15, 0.0060)]).unwrap()
    }

    /// A table gives back its own points at their temperatures (to a few ulp: η is stored
    /// as ln η) and reads them back unchanged through `points`.
    #[test]
    fn table_reproduces_its_points() {
        let given = [
            (293.15, 0.1),
            (313.15, 0.0300),
            (333.15, 0.0135),
            (353.15, 0.0083),
            (373.15, 0.0060),
            (393.15, 0.0041),
        ];
        let table = ViscosityTable::new(&given).unwrap();
        let law = Viscosity::Table(table);
        for &(t, eta) in &given {
            assert!(rel(law.at(t), eta) < 1e-14, "{t} K: {} vs {eta}", law.at(t));
        }
        assert_eq!(table.points().len(), given.len());
        for (p, q) in table.points().zip(given) {
            assert_eq!(p.0, q.0);
            assert!(rel(p.1, q.1) < 1e-14, "{p:?} vs {q:?}");
        }
        assert_eq!(law.validate_at(350.0), Ok(()));
    }

    /// Between two points ln η is linear in T: midway between 313.15 K and 373.15 K,
    /// η = sqrt(0.03 · 0.006) = 0.0134164... Pa s (geometric mean), not the arithmetic mean
    /// 0.018 Pa s; a quarter of the way, η = 0.03^(3/4) · 0.006^(1/4) = 0.0200622... Pa s
    /// (both computed independently with Python).
    #[test]
    fn table_interpolates_log_linearly() {
        let law = Viscosity::Table(two_point_table());
        let mid = law.at(343.15);
        assert!(rel(mid, (0.03f64 * 0.006).sqrt()) < 1e-14, "{mid}");
        assert!((mid - 0.013_416_41).abs() < 1e-8, "{mid}");
        let quarter = law.at(328.15);
        let expected = 0.03f64.powf(0.75) * 0.006f64.powf(0.25);
        assert!(rel(quarter, expected) < 1e-14, "{quarter} vs {expected}");
        assert!((quarter - 0.020_062_2).abs() < 1e-7, "{quarter}");
        // Piecewise: with a third point the second segment has its own slope. At 383.15 K,
        // midway between 373.15 K (0.006) and 393.15 K (0.004): sqrt(0.006 · 0.004).
        let three =
            ViscosityTable::new(&[(313.15, 0.0300), (373.15, 0.0060), (393.15, 0.0040)]).unwrap();
        assert!(rel(three.at(383.15), (0.006f64 * 0.004).sqrt()) < 1e-14);
        assert!(rel(three.at(343.15), mid) < 1e-14);
    }

    /// Beyond the table the end segments continue log-linearly: the two-point table falls by
    /// a factor 5 per 60 K, so 60 K above it η = 0.006 / 5 and 30 K below it
    /// η = 0.03 · sqrt(5). Positive however far out.
    #[test]
    fn table_extrapolates_log_linearly_beyond_both_ends() {
        let law = Viscosity::Table(two_point_table());
        let above = law.at(433.15);
        assert!(rel(above, 0.006 / 5.0) < 1e-13, "{above}");
        let below = law.at(283.15);
        assert!(rel(below, 0.03 * 5.0f64.sqrt()) < 1e-13, "{below}");
        // A table of several points extrapolates with its end segments, not its first one:
        // above 393.15 K the slope of [373.15, 393.15] (a factor 1.5 per 20 K).
        let three =
            ViscosityTable::new(&[(313.15, 0.0300), (373.15, 0.0060), (393.15, 0.0040)]).unwrap();
        assert!(
            rel(three.at(413.15), 0.004 / 1.5) < 1e-13,
            "{}",
            three.at(413.15)
        );
        let hot = law.at(1000.0);
        assert!(hot > 0.0 && hot.is_finite(), "{hot}");
        assert!(law.at(f64::NAN).is_nan());
    }

    /// Sampled from an exponential law, the table is that law everywhere (ln η is linear in
    /// T for both), inside and outside the sampled range, to the round-off of ln and exp
    /// (1e-13 relative: |ln η| ≤ 10 here, times a few ulp).
    #[test]
    fn table_sampled_from_the_exponential_law_is_that_law() {
        let (eta_ref, t_ref, beta) = (0.02, 313.15, 0.03);
        let exponential = Viscosity::Exponential {
            eta_ref,
            t_ref,
            beta,
        };
        // Uneven spacing: 9 points from 293.15 K to 413.15 K.
        let temps = [
            293.15, 300.0, 313.15, 320.5, 340.0, 353.15, 371.0, 390.0, 413.15,
        ];
        let points = temps.map(|t| (t, exponential.at(t)));
        let table = Viscosity::Table(ViscosityTable::new(&points).unwrap());
        for k in 0..=400 {
            let t = 250.0 + 0.5 * k as f64;
            let (a, b) = (table.at(t), exponential.at(t));
            assert!(rel(a, b) < 1e-13, "{t} K: table {a} vs law {b}");
        }
        // f32 (the firmware's scalar): the same law to f32 round-off.
        let points32 = temps.map(|t| (t as f32, exponential.at(t) as f32));
        let table32 = ViscosityTable::new(&points32).unwrap();
        for t in [290.0f32, 330.0, 345.5, 400.0, 420.0] {
            let b = exponential.at(f64::from(t));
            assert!(rel(f64::from(table32.at(t)), b) < 1e-5, "{t} K");
        }
    }

    /// Bad tables are refused, each with the field and its unit named.
    #[test]
    fn table_rejects_bad_points_naming_the_field() {
        let count = Err(ParamError::OutOfRange(
            "viscosity table point count (2 to 16 points)",
        ));
        assert_eq!(ViscosityTable::new(&[(313.15, 0.03)]), count);
        assert_eq!(ViscosityTable::<f64>::new(&[]), count);
        // η falls linearly (not log-linearly) from 0.05 Pa s by 0.001 Pa s per K.
        let seventeen: [(f64, f64); 17] =
            core::array::from_fn(|k| (300.0 + k as f64, 0.05 - 0.001 * k as f64));
        assert_eq!(ViscosityTable::new(&seventeen), count);
        // 16 points are accepted, and the 16th is used: extrapolating the 15th segment would
        // give 0.036²/0.037 = 0.035027 Pa s at 315 K, not the tabled 0.035 Pa s.
        let sixteen = ViscosityTable::new(&seventeen[..16]).unwrap();
        assert_eq!(sixteen.points().len(), 16);
        assert!(
            rel(sixteen.at(315.0), 0.035) < 1e-14,
            "{}",
            sixteen.at(315.0)
        );
        let order = Err(ParamError::OutOfRange(
            "viscosity table temperature (K, strictly increasing)",
        ));
        assert_eq!(
            ViscosityTable::new(&[(313.15, 0.03), (313.15, 0.02)]),
            order
        );
        assert_eq!(
            ViscosityTable::new(&[(313.15, 0.03), (373.15, 0.006), (350.0, 0.01)]),
            order
        );
        for eta in [0.0, -0.01] {
            assert_eq!(
                ViscosityTable::new(&[(313.15, 0.03), (373.15, eta)]),
                Err(ParamError::NonPositive("viscosity table viscosity (Pa s)"))
            );
        }
        assert_eq!(
            ViscosityTable::new(&[(313.15, f64::NAN), (373.15, 0.006)]),
            Err(ParamError::NonFinite("viscosity table viscosity (Pa s)"))
        );
        // A NaN temperature would pass an order check written as `t <= previous`.
        assert_eq!(
            ViscosityTable::new(&[(313.15, 0.03), (f64::NAN, 0.006)]),
            Err(ParamError::NonFinite("viscosity table temperature (K)"))
        );
        assert_eq!(
            ViscosityTable::new(&[(-10.0, 0.03), (373.15, 0.006)]),
            Err(ParamError::NonPositive("viscosity table temperature (K)"))
        );
        assert_eq!(
            ViscosityTable::new(&[(313.15, 0.03), (f64::INFINITY, 0.006)]),
            Err(ParamError::NonFinite("viscosity table temperature (K)"))
        );
    }

    /// The table law's check at a temperature: the temperature must be positive, and the
    /// extrapolated viscosity a positive number (a steep table underflows far above it).
    #[test]
    fn table_validation_at_a_temperature() {
        let law = Viscosity::Table(two_point_table());
        assert_eq!(law.validate_at(343.15), Ok(()));
        assert_eq!(
            law.validate_at(-1.0),
            Err(ParamError::NonPositive("temperature (K)"))
        );
        let steep =
            Viscosity::Table(ViscosityTable::new(&[(300.0, 1.0), (301.0, 1e-300)]).unwrap());
        assert_eq!(
            steep.validate_at(310.0),
            Err(ParamError::NonPositive(
                "table viscosity at temperature (Pa s)"
            ))
        );
    }

    /// The fluid's conductivity is checked with the other properties.
    #[test]
    fn fluid_checks_its_conductivity() {
        let oil = crate::fixtures::oil::<f64>();
        assert_eq!(oil.validate_at(323.15), Ok(()));
        for (k, e) in [
            (0.0, ParamError::NonPositive("fluid conductivity (W/(m K))")),
            (
                -0.13,
                ParamError::NonPositive("fluid conductivity (W/(m K))"),
            ),
            (
                f64::NAN,
                ParamError::NonFinite("fluid conductivity (W/(m K))"),
            ),
        ] {
            let fluid = Fluid {
                conductivity: k,
                ..oil
            };
            assert_eq!(fluid.validate_at(323.15), Err(e));
        }
    }
}
