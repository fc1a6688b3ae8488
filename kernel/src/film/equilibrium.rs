//! Static equilibrium: the journal position where the film carries a given load.

use super::{FilmOutput, FilmState, Journal, Kinematics, SolveOptions, Workspace};
use crate::Real;
use crate::cavitation::Cavitation;
use crate::error::SolveError;
use crate::gap::PoseRate;

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// Static equilibrium: finds the journal position (e_X, e_Y) where the film carries the
    /// external `load` (N, on the journal), by Newton with the film stiffness. Tilt, spin and
    /// temperature come from `kin`; velocities are taken as zero. Returns the kinematics at
    /// equilibrium and the film output there.
    pub fn equilibrium(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        load: [T; 2],
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<(Kinematics<T>, FilmOutput<T>), SolveError> {
        let w = (load[0].sq() + load[1].sq()).sqrt();
        if !w.is_finite() || !kin.is_finite() {
            return Err(SolveError::NonFinite);
        }
        let c = self.geometry.c_mean;
        let mut k = *kin;
        k.rate = PoseRate::default();
        let tol = opts.tolerance.sqrt() * T::from_f64(1e-2);
        let e_max = T::from_f64(0.995) * self.min_clearance_centred();
        let max_outer = 60;
        // The force residual of the last iterate relative to the load (what `NotConverged`
        // reports).
        let mut last = f32::INFINITY;
        for it in 0..max_outer {
            let out = self.solve(state, ws, &k, opts)?;
            let rx = out.force[0] + load[0];
            let ry = out.force[1] + load[1];
            let resid = (rx.sq() + ry.sq()).sqrt();
            last = (resid / w.max(T::EPSILON)).to_f32();
            if resid <= tol * w.max(T::EPSILON) && it > 0 {
                return Ok((k, out));
            }
            self.factor_at(state, &mut ws.solver, &k, opts)?;
            let [dx, dy] = self.sensitivities(
                state,
                &ws.solver,
                &mut ws.scratch.pair,
                &k,
                &opts.transient,
                &[0, 1],
            )?;
            // F(e + δ) ≈ F + J δ with J = dF/de; solve J δ = −(F + W).
            let (a, b2, c2, d) = (dx[0], dy[0], dx[1], dy[1]);
            let det = a * d - b2 * c2;
            if !(det.abs() > T::ZERO) || !det.is_finite() {
                return Err(SolveError::Singular);
            }
            let mut sx = -(d * rx - b2 * ry) / det;
            let mut sy = -(-c2 * rx + a * ry) / det;
            // Limit the step to a fraction of the clearance and stay inside the bore.
            let smax = T::from_f64(0.2) * c;
            let sn = (sx.sq() + sy.sq()).sqrt();
            if sn > smax {
                sx = sx * smax / sn;
                sy = sy * smax / sn;
            }
            let mut nx = k.pose.ex + sx;
            let mut ny = k.pose.ey + sy;
            let en = (nx.sq() + ny.sq()).sqrt();
            if en > e_max {
                // Halfway to the wall along the step.
                let target = (k.pose.ex.sq() + k.pose.ey.sq()).sqrt() * T::HALF + e_max * T::HALF;
                nx = nx * target / en;
                ny = ny * target / en;
            }
            k.pose.ex = nx;
            k.pose.ey = ny;
        }
        Err(SolveError::NotConverged {
            iterations: max_outer,
            residual: last,
        })
    }

    /// Smallest bore clearance of the centred journal, m.
    fn min_clearance_centred(&self) -> T {
        let mut m = T::from_f64(f64::MAX);
        for i in 0..NX {
            for j in 0..NY {
                m = m.min(self.geometry.c_node[i][j]);
            }
        }
        m
    }
}
