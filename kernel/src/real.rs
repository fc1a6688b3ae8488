//! The scalar abstraction: `f32` on the microcontroller, `f64` on the host.
//!
//! Every transcendental function goes through `libm` on every target, so host tests predict
//! firmware numbers bit-for-bit (the same idea as nalgebra's `libm-force`). With the
//! `micromath` feature, `f32` uses micromath's fast approximations instead; their accuracy
//! against libm is measured in this module's tests (`MICROMATH_*` budgets).

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod private {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// Floating-point scalar of the kernel. Sealed: implemented for `f32` and `f64` only.
pub trait Real:
    Copy
    + Default
    + PartialOrd
    + Debug
    + private::Sealed
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// 1/2.
    const HALF: Self;
    /// π.
    const PI: Self;
    /// 2π.
    const TAU: Self;
    /// Machine epsilon.
    const EPSILON: Self;
    /// Conversion from `f64` (rounds to nearest for `f32`).
    fn from_f64(x: f64) -> Self;
    /// Conversion to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Conversion to `f32` (diagnostics).
    fn to_f32(self) -> f32;
    /// Conversion of a small integer (grid indices).
    fn from_usize(n: usize) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Exponential.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
    /// Four-quadrant arctangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `true` unless NaN or infinite.
    fn is_finite(self) -> bool;
    /// Larger of two values (NaN-ignoring as `libm::fmax`).
    #[inline]
    fn max(self, other: Self) -> Self {
        if self >= other || other.partial_cmp(&other).is_none() {
            self
        } else {
            other
        }
    }
    /// Smaller of two values.
    #[inline]
    fn min(self, other: Self) -> Self {
        if self <= other || other.partial_cmp(&other).is_none() {
            self
        } else {
            other
        }
    }
    /// `self * self`.
    #[inline]
    fn sq(self) -> Self {
        self * self
    }
    /// `self^3`.
    #[inline]
    fn cube(self) -> Self {
        self * self * self
    }
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const TWO: Self = 2.0;
    const HALF: Self = 0.5;
    const PI: Self = core::f64::consts::PI;
    const TAU: Self = core::f64::consts::TAU;
    const EPSILON: Self = f64::EPSILON;
    #[inline]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn to_f32(self) -> f32 {
        self as f32
    }
    #[inline]
    fn from_usize(n: usize) -> Self {
        n as f64
    }
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline]
    fn exp(self) -> Self {
        libm::exp(self)
    }
    #[inline]
    fn ln(self) -> Self {
        libm::log(self)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        libm::sincos(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        libm::atan2(self, x)
    }
    #[inline]
    fn abs(self) -> Self {
        // core's abs is a sign-bit mask (one instruction); libm's is an out-of-line call.
        f64::abs(self)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const TWO: Self = 2.0;
    const HALF: Self = 0.5;
    const PI: Self = core::f32::consts::PI;
    const TAU: Self = core::f32::consts::TAU;
    const EPSILON: Self = f32::EPSILON;
    #[inline]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self as f64
    }
    #[inline]
    fn to_f32(self) -> f32 {
        self
    }
    #[inline]
    fn from_usize(n: usize) -> Self {
        n as f32
    }
    #[cfg(not(feature = "micromath"))]
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrtf(self)
    }
    #[cfg(feature = "micromath")]
    #[inline]
    fn sqrt(self) -> Self {
        micromath::F32(self).sqrt().0
    }
    #[cfg(not(feature = "micromath"))]
    #[inline]
    fn exp(self) -> Self {
        libm::expf(self)
    }
    #[cfg(feature = "micromath")]
    #[inline]
    fn exp(self) -> Self {
        micromath::F32(self).exp().0
    }
    #[inline]
    fn ln(self) -> Self {
        libm::logf(self)
    }
    #[cfg(not(feature = "micromath"))]
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        libm::sincosf(self)
    }
    #[cfg(feature = "micromath")]
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        (micromath::F32(self).sin().0, micromath::F32(self).cos().0)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        libm::atan2f(self, x)
    }
    #[inline]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[inline]
    fn f64_matches_std() {
        for &x in &[0.0, 0.3, 1.0, 2.5, -3.0] {
            // libm and the platform libm may differ in the last ulp.
            assert!((Real::exp(x) - f64::exp(x)).abs() <= 4.0 * f64::EPSILON * f64::exp(x));
            let (s, c) = Real::sin_cos(x);
            assert!((s - f64::sin(x)).abs() < 1e-15 && (c - f64::cos(x)).abs() < 1e-15);
        }
        assert_eq!(Real::max(1.0_f64, f64::NAN), 1.0);
        assert_eq!(Real::min(f64::NAN, 2.0_f64), 2.0);
    }

    /// Relative error budget of micromath's `exp` against libm over the range the Vogel law
    /// uses (exponents -5..15). micromath documents roughly 1e-3-class accuracy for its
    /// approximations; the budget is what we measured, with margin.
    #[cfg(feature = "micromath")]
    const MICROMATH_EXP_RTOL: f32 = 5e-3;
    /// Absolute error budget of micromath's sin/cos against libm.
    #[cfg(feature = "micromath")]
    const MICROMATH_TRIG_ATOL: f32 = 2e-3;
    /// Relative error budget of micromath's sqrt against libm.
    #[cfg(feature = "micromath")]
    const MICROMATH_SQRT_RTOL: f32 = 1e-3;

    #[cfg(feature = "micromath")]
    #[test]
    #[inline]
    fn micromath_accuracy_against_libm() {
        let (mut e_exp, mut e_trig, mut e_sqrt) = (0.0f32, 0.0f32, 0.0f32);
        for k in 0..2000 {
            let x = -5.0 + 20.0 * k as f32 / 2000.0;
            let r = libm::expf(x);
            e_exp = e_exp.max(((Real::exp(x) - r) / r).abs());
            let t = -7.0 + 14.0 * k as f32 / 2000.0;
            let (s, c) = Real::sin_cos(t);
            e_trig = e_trig.max((s - libm::sinf(t)).abs().max((c - libm::cosf(t)).abs()));
            let q = 1e-6 + 1e6 * k as f32 / 2000.0;
            e_sqrt = e_sqrt.max(((Real::sqrt(q) - libm::sqrtf(q)) / libm::sqrtf(q)).abs());
        }
        std::println!(
            "micromath max errors: exp rel {e_exp:e}, trig abs {e_trig:e}, sqrt rel {e_sqrt:e}"
        );
        assert!(e_exp < MICROMATH_EXP_RTOL, "exp rel error {e_exp}");
        assert!(e_trig < MICROMATH_TRIG_ATOL, "trig abs error {e_trig}");
        assert!(e_sqrt < MICROMATH_SQRT_RTOL, "sqrt rel error {e_sqrt}");
    }
}
