//! Static problems of the run-up model: the equilibrium under gravity at a constant speed
//! (with floating rings placed on their outer films and full-floating rings at their torque
//! balance, through [`crate::ring`]'s statics) and the consistent initial acceleration.

use super::Model;
use super::state::{Films, SolveKind, State};
use crate::SimError;
use crate::film::cap_step;
use crate::ring::{RingFilm, balance_speed, place_on_outer_film};
use crate::rotor::faer::Mat;
use crate::rotor::faer::linalg::solvers::Solve;
use crate::units::rpm;

/// Alternations of joint equilibrium and ring-speed torque balance (full-floating rings).
const RING_SPEED_SWEEPS: usize = 20;
/// ... until the ring speeds change by less than this fraction.
const RING_SPEED_TOL: f64 = 1e-9;
/// Newton iterations of the static equilibrium.
const EQUILIBRIUM_ITERATIONS: usize = 60;
/// ... converged when the largest journal step is below this fraction of its clearance.
const EQUILIBRIUM_STEP_TOL: f64 = 1e-9;

pub(crate) fn matvec(m: &Mat<f64>, x: &[f64], out: &mut [f64]) {
    for (r, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (c, xc) in x.iter().enumerate() {
            s += m[(r, c)] * xc;
        }
        *o = s;
    }
}

impl Model {
    /// Static equilibrium under gravity at the constant speed `omega` (rad/s), unbalance
    /// excluded: Newton on z with the film stiffness, journal steps limited to a fifth of the
    /// clearance. Leaves `state` at the equilibrium (zero velocity and acceleration, rings
    /// spinning at their torque balance) and returns the films' stiffness and damping there.
    ///
    /// With floating rings, three stages: the rotor with the rings held where they are; each
    /// ring put in equilibrium on its outer film (and contact) under the inner film's push,
    /// its speed from the torque balance if it floats fully, the journal moved with it; then
    /// all DOFs together. (A semi-floating ring's outer film has no static stiffness, so the
    /// joint Newton needs a start in contact.)
    pub(crate) fn equilibrium_at(
        &self,
        state: &mut State,
        films: &mut Films,
        omega: f64,
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        state.a.fill(0.0);
        let spins: Vec<(usize, f64)> = self
            .rings
            .iter()
            .filter_map(|r| r.spin.map(|d| (d, state.v[d])))
            .collect();
        state.v.fill(0.0);
        for (d, w) in spins {
            state.v[d] = w;
        }
        if !self.rings.is_empty() {
            let ring_dofs: Vec<usize> = self.rings.iter().flat_map(|r| r.dofs).collect();
            self.newton_equilibrium(state, films, omega, &ring_dofs)?;
            self.place_rings(state, films, omega)?;
        }
        let mut result = self.newton_equilibrium(state, films, omega, &[])?;
        // Full-floating rings: the torque balance at the joint equilibrium's positions moves
        // the ring speeds, which moves the positions: alternate to a fixed point.
        for _ in 0..RING_SPEED_SWEEPS {
            if self.rebalance_ring_speeds(state, films, omega)? < RING_SPEED_TOL {
                break;
            }
            result = self.newton_equilibrium(state, films, omega, &[])?;
        }
        Ok(result)
    }

    /// Sets each full-floating ring's speed to the torque balance of its films at the
    /// current positions; returns the largest relative change.
    fn rebalance_ring_speeds(
        &self,
        state: &mut State,
        films: &mut Films,
        omega: f64,
    ) -> Result<f64, SimError> {
        let mut change: f64 = 0.0;
        let zero = vec![0.0; state.z.len()];
        for ring in &self.rings {
            let Some(spin) = ring.spin else { continue };
            let (is, os) = (ring.inner_site, ring.outer_site);
            let mi = self.motion(is, &state.z, &zero, omega);
            let mo = self.motion(os, &state.z, &zero, omega);
            let (inner, outer) = films.pair_mut(is, os)?;
            let w = balance_speed(inner, mi, outer, mo, omega, &self.sites[is].name)?;
            change = change.max((w - state.v[spin]).abs() / w.abs().max(1e-300));
            state.v[spin] = w;
        }
        Ok(change)
    }

    /// Stage 2 of [`Self::equilibrium_at`]: each ring on its outer film, the journal moved
    /// with it (the inner film's pose is kept).
    fn place_rings(
        &self,
        state: &mut State,
        films: &mut Films,
        omega: f64,
    ) -> Result<(), SimError> {
        let zero = vec![0.0; state.z.len()];
        for ring in &self.rings {
            let (is, os) = (ring.inner_site, ring.outer_site);
            let weight = [self.gravity[ring.dofs[0]], self.gravity[ring.dofs[1]]];
            let inner_motion = self.motion(is, &state.z, &zero, omega);
            let (inner, outer) = films.pair_mut(is, os)?;
            let (si, so) = (&self.sites[is], &self.sites[os]);
            let (w, pos) = place_on_outer_film(
                ring.kind,
                RingFilm {
                    film: inner,
                    contact: si.contact,
                    clearance: si.clearance,
                },
                inner_motion,
                RingFilm {
                    film: outer,
                    contact: so.contact,
                    clearance: so.clearance,
                },
                weight,
                omega,
                &si.name,
            )?;
            if let Some(d) = ring.spin {
                state.v[d] = w;
            }
            // Move the ring and, by as much, the journal (the inner film's first terms are
            // the journal's translation DOFs).
            for (k, &p) in pos.iter().enumerate() {
                let delta = p - state.z[ring.dofs[k]];
                state.z[ring.dofs[k]] = p;
                let (shaft, _) = si.terms[k][0];
                state.z[shaft] += delta;
            }
        }
        Ok(())
    }

    /// Newton on the static equilibrium with the DOFs `held` (and [`Self::held_dofs`]) kept
    /// at their values.
    fn newton_equilibrium(
        &self,
        state: &mut State,
        films: &mut Films,
        omega: f64,
        held: &[usize],
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = state.z.len();
        let (k_lin, _) = self.linear_bearings(omega)?;
        let ktot = &self.k_all + &k_lin;
        let v0 = state.v.clone();
        let ax = self.red.axial_index();
        let mut hold = self.held_dofs();
        if ktot[(ax, ax)] > 0.0 {
            // An axial support (thrust bearing) carries the axial load: solve the axial DOF.
            hold.retain(|&d| d != ax);
        }
        hold.extend_from_slice(held);
        for it in 0..EQUILIBRIUM_ITERATIONS {
            let mut f = self.gravity.clone();
            f[ax] += self.axial_force(omega);
            let mut kf = Mat::<f64>::zeros(n, n);
            let mut cf = Mat::<f64>::zeros(n, n);
            let z = state.z.clone();
            self.film_forces(
                SolveKind::Statics,
                films,
                &z,
                &v0,
                omega,
                None,
                &mut f,
                Some((&mut kf, &mut cf)),
            )?;
            // Residual r = f − (K + K_lin) z; J = K + K_lin + K_f.
            let mut kz = vec![0.0; n];
            matvec(&ktot, &z, &mut kz);
            let r: Vec<f64> = (0..n).map(|i| f[i] - kz[i]).collect();
            let mut j = &ktot + &kf;
            // The axial DOF has no static stiffness (the rotor floats axially) and no static
            // load, nor has a ring's spin angle: hold them (and `held`) instead of solving
            // singular rows.
            for &h in &hold {
                for i in 0..n {
                    j[(h, i)] = 0.0;
                    j[(i, h)] = 0.0;
                }
                j[(h, h)] = 1.0;
            }
            let rhs = Mat::from_fn(n, 1, |i, _| if hold.contains(&i) { 0.0 } else { r[i] });
            let dz = j.partial_piv_lu().solve(&rhs);
            if !dz.col(0).iter().all(|x| x.is_finite()) {
                return Err(SimError::Numerics(
                    "static equilibrium: non-finite update".into(),
                ));
            }
            let mut worst: f64 = 0.0;
            for s in &self.sites {
                for &d in &s.watch {
                    worst = worst.max(dz[(d, 0)].abs() / s.clearance);
                }
            }
            if worst < EQUILIBRIUM_STEP_TOL && it > 0 {
                // Converged: the films were evaluated at the equilibrium itself.
                films.accept()?;
                return Ok((kf, cf));
            }
            let scale = cap_step(worst);
            for i in 0..n {
                state.z[i] += scale * dz[(i, 0)];
            }
        }
        Err(SimError::Numerics(format!(
            "static equilibrium at {:.0} rpm did not converge: raise the speed or check the film loads",
            rpm(omega)
        )))
    }

    /// Sets the acceleration from the equations of motion at the current (t, z, v), as the
    /// trapezoidal rule needs at its start. The films' evaluation does not become their
    /// history.
    pub(crate) fn consistent_acceleration(
        &self,
        state: &mut State,
        films: &mut Films,
    ) -> Result<(), SimError> {
        let n = state.z.len();
        let (t, z, v) = (state.t, state.z.clone(), state.v.clone());
        let omega = self.speed.speed(t);
        let mut f = vec![0.0; n];
        self.forces(SolveKind::Statics, films, t, &z, &v, None, &mut f, None)?;
        films.reject();
        let (k_lin, c_lin) = self.linear_bearings(omega)?;
        let damping = &c_lin + &self.g_all * omega;
        let stiffness = &self.k_all + &k_lin + &self.ka_all * self.speed.acceleration(t);
        let mut tmp = vec![0.0; n];
        matvec(&damping, &v, &mut tmp);
        let mut r: Vec<f64> = (0..n).map(|i| f[i] - tmp[i]).collect();
        matvec(&stiffness, &z, &mut tmp);
        for i in 0..n {
            r[i] -= tmp[i];
        }
        let rhs = Mat::from_fn(n, 1, |i, _| r[i]);
        let a = self.m_all.partial_piv_lu().solve(&rhs);
        for i in 0..n {
            state.a[i] = a[(i, 0)];
        }
        Ok(())
    }
}
