//! Integrals of a converged film: forces and moments, flows and the mass balance, friction
//! torques and power loss; the lubricant fraction field and accepting a time step.

use super::{
    FilmOutput, FilmState, Journal, Kinematics, MAX_CHANNELS, Row, SolveInfo, Solver, east, west,
};
use crate::Real;
use crate::cavitation::Cavitation;
use crate::grid::Field;

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize> Journal<T, C, NX, NY> {
    /// Gauge load pressure of node (i, j), Pa.
    #[inline]
    fn load(&self, p: T) -> T {
        // A drained edge node is an extrapolation that may dip below the floor.
        let p = match self.cavitation.floor() {
            Some(fl) => p.max(fl),
            None => p,
        };
        self.cavitation
            .load_pressure(p - self.boundary.ambient_pressure)
    }

    /// Integrates forces, flows and friction of a converged state. Requires `ws.f` at the
    /// converged pressure (true after `newton`).
    pub(super) fn output(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Solver<T, NX, NY>,
        kin: &Kinematics<T>,
        info: SolveInfo,
    ) -> FilmOutput<T> {
        let p = &state.pressure;
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.grid.dtheta();
        let dx = r * dth;
        let eta = self.fluid.viscosity.at(kin.temperature);
        let (us, uh) = (kin.omega_journal * r, kin.omega_bushing * r);
        let mut fx = T::ZERO;
        let mut fy = T::ZERO;
        let mut qx = T::ZERO; // ∬ y dF_X
        let mut qy = T::ZERO; // ∬ y dF_Y
        let mut h_min = T::from_f64(f64::MAX);
        let mut p_max = T::ZERO;
        let mut f_min = T::ONE;
        let mut f_min_interior = T::ONE;
        let mut tj = T::ZERO;
        let mut tb = T::ZERO;
        let mut side = T::ZERO;
        let mut supply = T::ZERO;
        let mut storage = T::ZERO;
        let mut source = T::ZERO;
        let mut channel_flows = [T::ZERO; MAX_CHANNELS];
        let inv_eta = T::ONE / eta;
        for (q, c) in channel_flows
            .iter_mut()
            .zip(self.channels.iter())
            .take(self.n_channels as usize)
        {
            let (i, j) = (c.i as usize % NX, c.j as usize % NY);
            *q = c.k * inv_eta * (self.boundary.supply_pressure - p[i][j]);
        }
        let channel: T = channel_flows.iter().fold(T::ZERO, |a, &q| a + q);
        for i in 0..NX {
            let (ie, iw) = (east::<NX>(i), west::<NX>(i));
            for j in 0..NY {
                let w = self.grid.y_weight(j);
                let da = r * dth * w;
                let pl = self.load(p[i][j]);
                let dfx = -pl * g.cos_c[i] * da;
                let dfy = -pl * g.sin_c[i] * da;
                fx += dfx;
                fy += dfy;
                qx += g.y[j] * dfx;
                qy += g.y[j] * dfy;
                let h = self.h_node(&kin.pose, i, j);
                h_min = h_min.min(h);
                p_max = p_max.max(p[i][j]);
                let interior = j > 0 && j + 1 < NY;
                f_min = f_min.min(ws.f[i][j]);
                if interior {
                    f_min_interior = f_min_interior.min(ws.f[i][j]);
                }
                // Wall shear: τ_S = η_eff (u_H − u_S)/h − (h/2) ∂p/∂x on the journal,
                // τ_H = −η_eff (u_H − u_S)/h − (h/2) ∂p/∂x on the bore.
                let f_shear = if C::SHEAR_SCALES_WITH_FRACTION {
                    ws.f[i][j]
                } else {
                    T::ONE
                };
                let dpdx = (self.load(p[ie][j]) - self.load(p[iw][j])) / (T::TWO * dx);
                let couette = eta * f_shear * (uh - us) / h;
                tj += r * (couette - h * T::HALF * dpdx) * da;
                tb += r * (-couette - h * T::HALF * dpdx) * da;
                if interior {
                    let (rf, _) = self.flow_residual(ws, p, i, j);
                    storage += ws.sa[i][j] * ws.f[i][j] - ws.sb[i][j];
                    match ws.rows[i][j] {
                        Row::Supply => supply += rf,
                        Row::Cavitated => source += rf,
                        _ => {}
                    }
                }
            }
            side += ws.gy[i][0] * (p[i][1] - p[i][0])
                + ws.gy[i][NY - 2] * (p[i][NY - 2] - p[i][NY - 1]);
        }
        // Σ(outflow + storage) over all interior volumes = side + storage; the flow rows sum
        // to zero, so supply + channels + source = side + storage. Scale: the Couette
        // throughput.
        let couette = (kin.omega_journal + kin.omega_bushing).abs()
            * r
            * T::HALF
            * self.geometry.c_mean
            * self.grid.width;
        let denom = supply
            .abs()
            .max(channel.abs())
            .max(side.abs())
            .max(storage.abs())
            .max(source.abs())
            .max(couette);
        let imbalance = supply + channel + source - side - storage;
        let mass_balance_error = if denom > T::ZERO {
            imbalance.abs() / denom
        } else {
            T::ZERO
        };
        FilmOutput {
            force: [fx, fy],
            moment: [-qy, qx],
            h_min,
            p_max,
            fraction_min: f_min,
            fraction_min_interior: f_min_interior,
            side_flow: side,
            supply_flow: supply,
            channel_flow: channel,
            channel_flows,
            storage_flow: storage,
            cavitation_source: source,
            mass_balance_error,
            torque_journal: tj,
            torque_bushing: tb,
            power_loss: -(tj * kin.omega_journal + tb * kin.omega_bushing),
            info,
        }
    }

    /// Lubricant fraction field of a solved state, dimensionless.
    pub fn fraction_field(&self, state: &FilmState<T, NX, NY>, temperature: T) -> Field<T, NX, NY> {
        let mut f = [[T::ONE; NY]; NX];
        for (fi, pi) in f.iter_mut().zip(state.pressure.iter()) {
            for (fv, &pv) in fi.iter_mut().zip(pi.iter()) {
                *fv = self.cavitation.fraction(pv, temperature).f;
            }
        }
        f
    }

    /// Marks the current solution as the accepted time step: its lubricant field becomes the
    /// history of the next [`Transient::History`](super::Transient::History) solve.
    pub fn accept(&self, state: &mut FilmState<T, NX, NY>, temperature: T) {
        state.fraction_prev = self.fraction_field(state, temperature);
    }
}
