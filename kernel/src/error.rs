//! Error types of the kernel: small, `Copy`, allocation-free, with `Display`.
//!
//! Diagnostics are `f32` so the error types are not generic over the scalar.

use core::fmt;

/// A parameter failed validation when a kernel object was built.
///
/// The payload names the field and its unit, e.g. `"radial clearance c (m)"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum ParamError {
    /// The value must be strictly positive.
    NonPositive(&'static str),
    /// The value is outside its admissible range.
    OutOfRange(&'static str),
    /// The value is NaN or infinite.
    NonFinite(&'static str),
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonPositive(name) => write!(f, "{name} must be positive"),
            Self::OutOfRange(name) => write!(f, "{name} is out of range"),
            Self::NonFinite(name) => write!(f, "{name} must be a finite number"),
        }
    }
}

impl core::error::Error for ParamError {}

/// A film solve failed.
///
/// The caller keeps its last good [`FilmState`](crate::film::FilmState): a failed solve
/// leaves the state at the last Newton iterate, which is finite but not converged.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum SolveError {
    /// Newton did not reach the tolerance within the iteration limit. Retry from a
    /// better start (smaller step of the kinematics) or raise `max_iterations`.
    NotConverged {
        /// Iterations performed.
        iterations: u16,
        /// Scaled residual at the end (dimensionless).
        residual: f32,
    },
    /// The gap is zero or negative at cell `(i, j)`: the journal touches the bore.
    GapClosed {
        /// Circumferential index.
        i: u16,
        /// Axial index.
        j: u16,
    },
    /// An input (kinematics, temperature, time step) is NaN or infinite, or an iterate
    /// became non-finite, or a result would not be finite (a converged film whose force,
    /// flow or power integrals overflow the scalar, e.g. at an absurd speed or squeeze
    /// rate: no call returns a non-finite figure).
    NonFinite,
    /// The linear solve met a singular pivot (degenerate film, e.g. no pressure reference).
    Singular,
    /// The call does not fit the transient's time scheme or the state's stage (e.g. the
    /// TR-BDF2 step's storage error asked outside its second stage).
    SchemeMismatch,
    /// A thrust film was given a number of film states other than its number of pads.
    StateCount {
        /// The pads.
        expected: u16,
        /// The states given.
        given: u16,
    },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "film solve did not converge in {iterations} iterations (residual {residual:e})"
            ),
            Self::GapClosed { i, j } => write!(f, "film gap closed at cell ({i}, {j})"),
            Self::NonFinite => write!(f, "non-finite input or iterate in film solve"),
            Self::Singular => write!(f, "singular film Jacobian"),
            Self::SchemeMismatch => write!(f, "call does not fit the time scheme's stage"),
            Self::StateCount { expected, given } => write!(
                f,
                "thrust film needs one film state per pad: {expected} pads, {given} states"
            ),
        }
    }
}

impl core::error::Error for SolveError {}

/// Checks `x > 0` and finite.
pub(crate) fn positive<T: crate::Real>(x: T, name: &'static str) -> Result<T, ParamError> {
    if !x.is_finite() {
        Err(ParamError::NonFinite(name))
    } else if x <= T::ZERO {
        Err(ParamError::NonPositive(name))
    } else {
        Ok(x)
    }
}

/// Checks `lo <= x <= hi` and finite.
pub(crate) fn in_range<T: crate::Real>(
    x: T,
    lo: T,
    hi: T,
    name: &'static str,
) -> Result<T, ParamError> {
    if !x.is_finite() {
        Err(ParamError::NonFinite(name))
    } else if x < lo || x > hi {
        Err(ParamError::OutOfRange(name))
    } else {
        Ok(x)
    }
}

/// Checks finiteness only.
pub(crate) fn finite<T: crate::Real>(x: T, name: &'static str) -> Result<T, ParamError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ParamError::NonFinite(name))
    }
}
