//! The geometry of a film's faces where the bore is not smooth: the land part of a face that
//! a supply groove's edge crosses ([`FedSegment`]), the land volumes beside a groove
//! ([`Journal::cell_share`]), and the series conductance and Couette gap of a face across a
//! step of the bore (`stepped_*`), with the viscosity weights of a temperature field.

use super::build::step_share;
use super::{Journal, east, west};
use crate::Real;
use crate::cavitation::Cavitation;

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// The area of land node (i, j)'s volume as a share of the cell `Δx·Δy`. Next to a
    /// supply groove the groove's edge is the Dirichlet point, at the share `land` of the
    /// face's interval from the node ([`Journal::fed_segment_x`]): the node's volume ends
    /// halfway to it (`land/2` instead of the half interval), as between two nodes, so the
    /// face's flux (the land part's, taken at its middle) is the flux through the volume's
    /// boundary. (The half interval regardless put up to half a cell of groove into the
    /// land's squeeze, or lost as much land to the supply: the grooved damper's damping
    /// moved by ±3 % with the edge's place in the cell.) 1 elsewhere (and for fed nodes,
    /// whose rows hold the supply pressure).
    #[inline]
    pub(super) fn cell_share(&self, i: usize, j: usize) -> T {
        let g = &self.geometry;
        if self.sealed_row(j) {
            // The half annulus [r_o − Δr/2, r_o]: `(r_o − Δr/4) Δr/2` against `r_o Δr`.
            let dy = self.grid.dy();
            return T::HALF * (T::ONE - dy * T::HALF * T::HALF / self.radius_at(j));
        }
        if g.fed[i][j] || j == 0 || j + 1 >= NY {
            return T::ONE;
        }
        let iw = west::<NX>(i);
        let half = T::HALF;
        let side = |k: u8, first: bool| -> T {
            if k == 0 {
                half
            } else if first {
                half * step_share::<T>(k)
            } else {
                half * (T::ONE - step_share::<T>(k))
            }
        };
        let x = side(g.fed_x[i][j], true) + side(g.fed_x[iw][j], false);
        let y = side(g.fed_y[i][j], true) + side(g.fed_y[i][j - 1], false);
        x * y
    }

    /// The land part of the x-face east of node (i, j), which a supply groove's edge crosses
    /// (`share` in 256ths, [`super::build`]).
    ///
    /// The fed region is held at the supply pressure up to its edge, so only the land part
    /// of the interval resists: the face conducts `k h³ / land` with the land's share `land`
    /// and its gap `h` at the middle of the land part (the land node's bore clearance, the
    /// journal's displacement at that angle: a wedge's gap changes by O(Δθ) across the
    /// part), and the Couette flux crosses the edge at that gap.
    #[inline]
    pub(super) fn fed_segment_x(&self, i: usize, j: usize, share: u8) -> FedSegment<T> {
        let g = &self.geometry;
        let s = step_share::<T>(share);
        let dth = self.geometry.dth;
        // The land part's middle, off the face's middle (θ_i + Δθ/2) in cells.
        let (land, il, off) = if g.fed[i][j] {
            (T::ONE - s, east::<NX>(i), s * T::HALF)
        } else {
            (s, i, (s - T::ONE) * T::HALF)
        };
        let (sin, cos) = super::build::rotated((g.sin_f[i], g.cos_f[i]), off * dth);
        FedSegment {
            land,
            clearance: g.c_node[il][j],
            cos,
            sin,
            y: g.y[j],
            radius: self.polar_radius(),
        }
    }

    /// The same for the y-face north of node (i, j): the middle of the land part in y.
    #[inline]
    pub(super) fn fed_segment_y(&self, i: usize, j: usize, share: u8) -> FedSegment<T> {
        let g = &self.geometry;
        let s = step_share::<T>(share);
        let dy = self.grid.dy();
        let jn = (j + 1).min(NY - 1);
        let (land, jl, t) = if g.fed[i][j] {
            (T::ONE - s, jn, (T::ONE + s) * T::HALF)
        } else {
            (s, j, s * T::HALF)
        };
        FedSegment {
            land,
            clearance: g.c_node[i][jl],
            cos: g.cos_c[i],
            sin: g.sin_c[i],
            y: g.y[j] + t * dy,
            radius: self.polar_radius(),
        }
    }

    /// The mean radius R of a polar form (`r = R + y`), `None` for a journal.
    #[inline]
    pub(super) fn polar_radius(&self) -> Option<T> {
        P.then_some(self.grid.radius)
    }
}

/// The land part of a face across a supply groove's edge ([`Journal::fed_segment_x`]).
#[derive(Clone, Copy)]
pub(super) struct FedSegment<T> {
    /// Share of the face interval that is land, in (0, 1).
    pub(super) land: T,
    /// Bore clearance of the land node, m.
    pub(super) clearance: T,
    /// cos θ, sin θ and y (m) at the middle of the land part.
    pub(super) cos: T,
    pub(super) sin: T,
    pub(super) y: T,
    /// The mean radius of a polar form (`r = R + y`), `None` for a journal.
    pub(super) radius: Option<T>,
}

impl<T: Real> FedSegment<T> {
    /// The gap at the middle of the land part for `pose`, m.
    #[inline]
    pub(super) fn gap(&self, pose: &crate::gap::Pose<T>) -> T {
        if let Some(r0) = self.radius {
            return self.clearance
                + super::build::pose_gap_polar(pose, r0 + self.y, self.sin, self.cos);
        }
        self.clearance
            - (pose.ex + pose.gx * self.y) * self.cos
            - (pose.ey + pose.gy * self.y) * self.sin
    }
}

/// How the temperature field's viscosities enter one face ([`Journal::x_face_viscosity`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum FaceViscosity<T> {
    /// The face's conductance at the reference viscosity times this factor `η_ref/η_f`.
    Scaled(T),
    /// A face across a step of the bore: the weights `(s η_a/η_ref, (1 − s) η_b/η_ref)` of
    /// its two parts ([`stepped_cube_w`], [`stepped_couette_w`]).
    Stepped(T, T),
}

/// The effective `h³` of a face whose interval lies a share `s` at gap `ha` and `1 − s` at
/// `hb`, with the weights `wa = s`, `wb = 1 − s`: `1 / (s/ha³ + (1 − s)/hb³)` (the series
/// resistance `∫ dy/h³` of the two parts); with a temperature field the weights
/// `s η_a/η_ref`, `(1 − s) η_b/η_ref` ([`Solver::step_weights`]): the series resistance
/// `∫ η dy/h³` relative to `η_ref`.
#[inline]
pub(super) fn stepped_cube_w<T: Real>(ha: T, hb: T, wa: T, wb: T) -> T {
    T::ONE / (wa / ha.cube() + wb / hb.cube())
}

/// `(∂/∂ha, ∂/∂hb)` of [`stepped_cube_w`] with the weights `s`, `1 − s`: `3 s g²/ha⁴` and
/// `3 (1 − s) g²/hb⁴`.
#[inline]
pub(super) fn stepped_cube_slopes<T: Real>(ha: T, hb: T, s: T) -> (T, T) {
    stepped_cube_slopes_w(ha, hb, s, T::ONE - s)
}

/// `(∂/∂ha, ∂/∂hb)` of [`stepped_cube_w`]: `3 wa g²/ha⁴` and `3 wb g²/hb⁴`.
#[inline]
pub(super) fn stepped_cube_slopes_w<T: Real>(ha: T, hb: T, wa: T, wb: T) -> (T, T) {
    let g = stepped_cube_w(ha, hb, wa, wb);
    let three_g2 = T::from_f64(3.0) * g.sq();
    (three_g2 * wa / ha.sq().sq(), three_g2 * wb / hb.sq().sq())
}

/// The gap of the Couette flux of a face whose interval lies a share `s` at gap `ha` and
/// `1 − s` at `hb`, with the weights of [`stepped_cube_w`]: `(wa/ha² + wb/hb²) /
/// (wa/ha³ + wb/hb³)` (`(s/ha² + (1 − s)/hb²) / (s/ha³ + (1 − s)/hb³)` without a field).
#[inline]
pub(super) fn stepped_couette_w<T: Real>(ha: T, hb: T, wa: T, wb: T) -> T {
    let n = wa / ha.sq() + wb / hb.sq();
    let d = wa / ha.cube() + wb / hb.cube();
    n / d
}

/// `(∂/∂ha, ∂/∂hb)` of [`stepped_couette_w`] with the weights `s`, `1 − s`:
/// `w/h³ (3N/h − 2D)/D²` with the share `w` of each part and `N`, `D` its numerator and
/// denominator.
#[inline]
pub(super) fn stepped_couette_slopes<T: Real>(ha: T, hb: T, s: T) -> (T, T) {
    stepped_couette_slopes_w(ha, hb, s, T::ONE - s)
}

/// `(∂/∂ha, ∂/∂hb)` of [`stepped_couette_w`], the same with the weights `wa`, `wb`.
#[inline]
pub(super) fn stepped_couette_slopes_w<T: Real>(ha: T, hb: T, wa: T, wb: T) -> (T, T) {
    let n = wa / ha.sq() + wb / hb.sq();
    let d = wa / ha.cube() + wb / hb.cube();
    let (two, three) = (T::TWO, T::from_f64(3.0));
    let slope = |w: T, h: T| w / h.cube() * (three * n / h - two * d) / d.sq();
    (slope(wa, ha), slope(wb, hb))
}
