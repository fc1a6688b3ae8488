//! Structured film grid, periodic in θ.
//!
//! # Indexing convention
//!
//! `NX` cells around the circumference, cell `i` centred at `θ_i = (i + ½)·2π/NX`, measured
//! from `+X` towards `+Y` (the direction of positive shaft rotation). `NY` nodes across the
//! width at `y_j = −B/2 + j·B/(NY − 1)`: nodes `j = 0` and `j = NY − 1` lie on the bearing
//! edges and carry the boundary conditions; the others are interior finite volumes of size
//! `R·Δθ × Δy`. Fields are indexed `[i][j]` (width-first), so one θ-column is contiguous and
//! the Newton Jacobian is block-tridiagonal with `NX` blocks of `NY × NY`.

use crate::Real;
use crate::error::{ParamError, positive};

/// Nodal field. `[T; NX * NY]` needs unstable `generic_const_exprs`, so the arrays nest.
pub type Field<T, const NX: usize, const NY: usize> = [[T; NY]; NX];

/// Film grid: radius and width; the shape is in the type.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Grid<T, const NX: usize, const NY: usize> {
    /// Film radius R, m.
    pub radius: T,
    /// Film width B, m.
    pub width: T,
}

impl<T: Real, const NX: usize, const NY: usize> Grid<T, NX, NY> {
    /// Builds a validated grid.
    pub fn new(radius: T, width: T) -> Result<Self, ParamError> {
        const {
            assert!(
                NX >= 8 && NY >= 4 && NY <= 255,
                "grid too coarse (NX >= 8, 4 <= NY <= 255)"
            )
        }
        positive(radius, "film radius R (m)")?;
        positive(width, "film width B (m)")?;
        Ok(Self { radius, width })
    }
    /// Cell angle Δθ, rad.
    #[inline]
    pub fn dtheta(&self) -> T {
        T::TAU / T::from_usize(NX)
    }
    /// Axial node spacing Δy, m.
    #[inline]
    pub fn dy(&self) -> T {
        self.width / T::from_usize(NY - 1)
    }
    /// Centre angle θ_i of cell `i`, rad.
    #[inline]
    pub fn theta(&self, i: usize) -> T {
        (T::from_usize(i) + T::HALF) * self.dtheta()
    }
    /// Axial position y_j of node `j`, m (0 at mid-width).
    #[inline]
    pub fn y(&self, j: usize) -> T {
        -self.width * T::HALF + T::from_usize(j) * self.dy()
    }
    /// Trapezoid weight of node `j` in axial integrals, m.
    #[inline]
    pub fn y_weight(&self, j: usize) -> T {
        if j == 0 || j == NY - 1 {
            self.dy() * T::HALF
        } else {
            self.dy()
        }
    }
}
