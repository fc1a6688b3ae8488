//! The value checks of every case file: one family, one message form. Each error names the
//! dotted key and the unit, `invalid input `geometry.clearance`: must be positive and finite,
//! in m; got -1`.

use crate::SimError;

/// `value` is finite and strictly positive.
pub fn positive(key: &str, value: f64, unit: &str) -> Result<(), SimError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SimError::config(
            key,
            format!("must be positive and finite, in {unit}; got {value}"),
        ))
    }
}

/// `value` is finite and not negative.
pub fn non_negative(key: &str, value: f64, unit: &str) -> Result<(), SimError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(SimError::config(
            key,
            format!("must be finite and >= 0, in {unit}; got {value}"),
        ))
    }
}

/// `value` is finite (any sign).
pub fn finite(key: &str, value: f64, unit: &str) -> Result<(), SimError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SimError::config(
            key,
            format!("must be finite, in {unit}; got {value}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each check names the key and the unit, and lets NaN through none of them.
    #[test]
    fn checks_name_key_and_unit_and_reject_nan() {
        for check in [positive, non_negative, finite] {
            let e = check("a.b", f64::NAN, "m").unwrap_err().to_string();
            assert!(
                e.contains("`a.b`") && e.contains("in m") && e.contains("NaN"),
                "{e}"
            );
            assert!(check("a.b", 1.0, "m").is_ok());
        }
        assert!(positive("k", 0.0, "Pa").is_err());
        assert!(non_negative("k", 0.0, "Pa").is_ok());
        assert!(non_negative("k", -1e-300, "Pa").is_err());
        assert!(finite("k", -1.0, "N").is_ok());
    }
}
