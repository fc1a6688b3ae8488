//! The flows of a converged film face by face: what an energy equation on the film's grid
//! convects ([`Journal::fluxes_in`], [`FilmFluxes`]).

use super::{Journal, Kinematics, Row, Transient, Workspace, east};
use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::SolveError;
use crate::grid::Field;

/// What a node of the film is to the flows ([`FilmFluxes::kind`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NodeKind {
    /// A flux-balance volume of the interior (on the cavitation pressure too): its faces'
    /// outflows, its storage and its channel inflow sum to zero (to the solve's tolerance).
    #[default]
    Flow,
    /// Held at the supply pressure (a supply groove): what its faces carry is the supply.
    Supply,
    /// An edge node held at ambient or draining freely: what crosses the face to its
    /// interior neighbour leaves or enters the film.
    Edge,
}

/// The flows of a converged film per face and node, SI: the volume flows of the lubricant
/// (liquid volume, the density divided out, as the Reynolds equation balances them) on every
/// face of the finite-volume grid, split into the Poiseuille and Couette parts whose velocity
/// profiles across the gap differ, with the pressure drop each Poiseuille flow runs down (its
/// dissipation is the product), the nodes' storage and channel inflows, their lubricant
/// fractions, gaps and areas ([`Journal::fluxes_in`]).
///
/// Indexing as [`crate::grid`]: node `(i, j)`; the x-face of `(i, j)` is the face to
/// `(i + 1, j)` (periodic), the y-face of `(i, j)` the face to `(i, j + 1)` (none for
/// `j = NY − 1`: zero there). A flow is positive from `(i, j)` to its neighbour.
#[derive(Clone, Copy, Debug)]
pub struct FilmFluxes<T, const NX: usize, const NY: usize> {
    /// Poiseuille flow through the x-face, m³/s: `g_x (p_i − p_{i+1})`.
    pub poiseuille_x: Field<T, NX, NY>,
    /// Couette flow through the x-face, m³/s: `(u_S + u_H)/2 · h · F_upwind · Δy`.
    pub couette_x: Field<T, NX, NY>,
    /// Film pressure drop across the x-face, `p_i − p_{i+1}`, Pa.
    pub drop_x: Field<T, NX, NY>,
    /// Flow through the y-face, m³/s: its Poiseuille flow (and on a spinning thrust face the
    /// outward centrifugal flow, which rides on the same conductance).
    pub flow_y: Field<T, NX, NY>,
    /// Film pressure drop across the y-face, `p_j − p_{j+1}`, Pa.
    pub drop_y: Field<T, NX, NY>,
    /// Poiseuille conductance of the x-face, m³/(s·Pa) (`poiseuille_x = g_x · drop_x`).
    pub conductance_x: Field<T, NX, NY>,
    /// Poiseuille conductance of the y-face, m³/(s·Pa).
    pub conductance_y: Field<T, NX, NY>,
    /// Rate of change of the node's lubricant content, m³/s (flow nodes; zero elsewhere).
    pub storage: Field<T, NX, NY>,
    /// Flow into the node from its connecting channel, m³/s (zero but at channel mouths).
    pub channel: Field<T, NX, NY>,
    /// Lubricant fraction of the node, dimensionless.
    pub fraction: Field<T, NX, NY>,
    /// The share of the full-film shear the node's liquid carries, dimensionless: its
    /// lubricant fraction for the models whose shear scales with it
    /// ([`Cavitation::SHEAR_SCALES_WITH_FRACTION`]), 1 for the others.
    pub shear_fraction: Field<T, NX, NY>,
    /// Gap of the node, m.
    pub gap: Field<T, NX, NY>,
    /// Area of the node, m²: `r_j Δθ` times its share of the width (half a cell at the edge
    /// rows); the areas tile the film.
    pub area: Field<T, NX, NY>,
    /// What each node is to the flows.
    pub kind: [[NodeKind; NY]; NX],
    /// Circumferential node spacing of each row, m (`r_j Δθ`).
    pub dx: [T; NY],
    /// Axial (radial, on a thrust face) node spacing, m.
    pub dy: T,
    /// Speed of the journal's (runner's) surface at each row, m/s.
    pub journal_speed: [T; NY],
    /// Speed of the bore's (pad's) surface at each row, m/s.
    pub bore_speed: [T; NY],
}

impl<T: Real, const NX: usize, const NY: usize> FilmFluxes<T, NX, NY> {
    /// All zero.
    pub const fn new() -> Self {
        let z = [[T::ZERO; NY]; NX];
        Self {
            poiseuille_x: z,
            couette_x: z,
            drop_x: z,
            flow_y: z,
            drop_y: z,
            conductance_x: z,
            conductance_y: z,
            storage: z,
            channel: z,
            fraction: z,
            shear_fraction: z,
            gap: z,
            area: z,
            kind: [[NodeKind::Flow; NY]; NX],
            dx: [T::ZERO; NY],
            dy: T::ZERO,
            journal_speed: [T::ZERO; NY],
            bore_speed: [T::ZERO; NY],
        }
    }

    /// Net outflow of node `(i, j)` through its four faces, m³/s; NaN for a node outside the
    /// grid (`i >= NX` or `j >= NY`).
    pub fn net_outflow(&self, i: usize, j: usize) -> T {
        if i >= NX || j >= NY {
            return T::from_f64(f64::NAN);
        }
        let iw = (i + NX - 1) % NX;
        let mut q = self.poiseuille_x[i][j] + self.couette_x[i][j]
            - self.poiseuille_x[iw][j]
            - self.couette_x[iw][j];
        if j + 1 < NY {
            q += self.flow_y[i][j];
        }
        if j > 0 {
            q -= self.flow_y[i][j - 1];
        }
        q
    }
}

impl<T: Real, const NX: usize, const NY: usize> Default for FilmFluxes<T, NX, NY> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// The flows of the film `state` (converged by [`Journal::solve`] at `kin` with
    /// `transient`) face by face, into `out`: the face coefficients, lubricant fractions and
    /// row kinds are rebuilt from the state as the solve left them (and with the workspace's
    /// temperature field, if it holds one), so any call on the workspace in between does
    /// not matter. Interior flow nodes balance: [`FilmFluxes::net_outflow`] + storage −
    /// channel inflow is the solve's residual.
    ///
    /// Errors: as [`Journal::solve`]'s checks of the kinematics (a closed gap, a non-finite
    /// input, a transient without history).
    pub fn fluxes_in<S>(
        &self,
        state: &super::FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY, S>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        out: &mut FilmFluxes<T, NX, NY>,
    ) -> Result<(), SolveError> {
        if !kin.is_finite() {
            return Err(SolveError::NonFinite);
        }
        let ws = &mut ws.solver;
        self.prepare(ws, state, kin, transient)?;
        let full = C::TREATMENT != Treatment::Fraction;
        let p = &state.pressure;
        self.fractions(ws, p, kin.temperature, full);
        self.decide_rows(ws, p, true);
        let fp = |u: T| self.cavitation.film_pressure(u).0;
        let dth = self.geometry.dth;
        out.dy = self.grid.dy();
        for j in 0..NY {
            let rj = self.radius_at(j);
            out.dx[j] = rj * dth;
            out.journal_speed[j] = kin.omega_journal * rj;
            out.bore_speed[j] = kin.omega_bushing * rj;
        }
        for i in 0..NX {
            let ie = east::<NX>(i);
            for j in 0..NY {
                let pc = fp(p[i][j]);
                let de = pc - fp(p[ie][j]);
                out.drop_x[i][j] = de;
                out.conductance_x[i][j] = ws.gx[i][j];
                out.poiseuille_x[i][j] = ws.gx[i][j] * de;
                let f_up = if ws.forward { ws.f[i][j] } else { ws.f[ie][j] };
                out.couette_x[i][j] = ws.cx[i][j] * f_up;
                if j + 1 < NY {
                    let dn = pc - fp(p[i][j + 1]);
                    out.drop_y[i][j] = dn;
                    out.conductance_y[i][j] = ws.gy[i][j];
                    let mut q = ws.gy[i][j] * dn;
                    if P && ws.centrifugal {
                        q += ws.gy[i][j] * ws.lam[j] * ws.f[i][j];
                    }
                    // Nothing crosses a sealed rim (its face is inside the film, but the
                    // rim row's volume is the half cell inside the rim: the face is real).
                    out.flow_y[i][j] = q;
                } else {
                    out.drop_y[i][j] = T::ZERO;
                    out.conductance_y[i][j] = T::ZERO;
                    out.flow_y[i][j] = T::ZERO;
                }
                let kind = match ws.rows[i][j] {
                    Row::Supply => NodeKind::Supply,
                    Row::Ambient | Row::Drain => NodeKind::Edge,
                    Row::Flow | Row::Cavitated => NodeKind::Flow,
                };
                out.kind[i][j] = kind;
                out.storage[i][j] = if kind == NodeKind::Flow {
                    ws.sa[i][j] * ws.f[i][j] - ws.sb[i][j]
                } else {
                    T::ZERO
                };
                let ch = self.geometry.channel[i][j];
                out.channel[i][j] = if ch != 0 {
                    self.channel_inflow(ws, ch, pc)
                } else {
                    T::ZERO
                };
                out.fraction[i][j] = ws.f[i][j];
                out.shear_fraction[i][j] = if C::SHEAR_SCALES_WITH_FRACTION {
                    ws.f[i][j]
                } else {
                    T::ONE
                };
                out.gap[i][j] = self.h_node(&kin.pose, i, j);
                out.area[i][j] = out.dx[j] * self.grid.y_weight(j);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cavitation::HalfSommerfeld;
    use crate::film::{FilmState, SolveOptions};
    use crate::fixtures::{self, AMBIENT, TEMPERATURE};
    use crate::gap::{Pose, PoseRate};
    use std::boxed::Box;

    const OMEGA: f64 = 6000.0 / 60.0 * core::f64::consts::TAU;
    /// Node balances against the solve's own residual: the Newton tolerance scaled by the
    /// Couette throughput (the solve converges its scaled residual below ~1e-10).
    const BALANCE_RTOL: f64 = 1e-7;
    /// The same sums in a different order: rounding only.
    const SUM_RTOL: f64 = 1e-10;

    fn check<C: Cavitation<f64>>(cav: C, squeeze: f64) {
        let j = fixtures::plain_journal::<f64, _, 48, 10>(cav).unwrap();
        let mut s = Box::new(FilmState::<f64, 48, 10>::new(AMBIENT));
        let mut w = Box::new(Workspace::<f64, 48, 10>::new());
        let c = fixtures::PLAIN_CLEARANCE;
        let mut kin = Kinematics::steady(
            Pose {
                ex: 0.2 * c,
                ey: -0.6 * c,
                gx: 0.0,
                gy: 0.0,
            },
            OMEGA,
            TEMPERATURE,
        );
        kin.rate = PoseRate {
            vx: 0.0,
            vy: squeeze,
            wx: 0.0,
            wy: 0.0,
        };
        let opts = SolveOptions::default();
        let out = j.solve(&mut s, &mut w, &kin, &opts).unwrap();
        let mut fl = Box::new(FilmFluxes::new());
        j.fluxes_in(&s, &mut w, &kin, &opts.transient, &mut fl)
            .unwrap();
        let scale = OMEGA * fixtures::PLAIN_RADIUS * c * fixtures::PLAIN_WIDTH;
        let (mut side, mut storage, mut diss) = (0.0, 0.0, 0.0);
        let eta = j.fluid.viscosity.at(TEMPERATURE);
        for i in 0..48 {
            for jj in 0..10 {
                if fl.kind[i][jj] == NodeKind::Flow {
                    let r = fl.net_outflow(i, jj) + fl.storage[i][jj] - fl.channel[i][jj];
                    assert!(r.abs() < BALANCE_RTOL * scale, "node ({i}, {jj}): {r:e}");
                    storage += fl.storage[i][jj];
                }
                diss +=
                    fl.poiseuille_x[i][jj] * fl.drop_x[i][jj] + fl.flow_y[i][jj] * fl.drop_y[i][jj];
                let du = fl.bore_speed[jj] - fl.journal_speed[jj];
                diss += eta * fl.shear_fraction[i][jj] * du * du / fl.gap[i][jj] * fl.area[i][jj];
            }
            side += fl.flow_y[i][8] - fl.flow_y[i][0];
        }
        let close = |a: f64, b: f64, what: &str| {
            assert!(
                (a - b).abs() <= SUM_RTOL * b.abs().max(scale),
                "{what}: {a:e} vs {b:e}"
            );
        };
        close(side, out.side_flow, "side flow");
        close(storage, out.storage_flow, "storage");
        assert!(
            (diss - out.dissipation).abs() < SUM_RTOL * out.dissipation,
            "dissipation {diss} vs {}",
            out.dissipation
        );
        let area: f64 = fl.area.iter().flatten().sum();
        let full = core::f64::consts::TAU * fixtures::PLAIN_RADIUS * fixtures::PLAIN_WIDTH;
        assert!((area - full).abs() < SUM_RTOL * full, "{area} vs {full}");
    }

    /// Every flow node balances with the flows as reported, the edge rows' flows are the
    /// film's side flow, the storage its storage, and the faces' Poiseuille work plus the
    /// nodes' Couette shear its dissipation (independent sums of the solve's own output).
    #[test]
    fn fluxes_balance_and_sum_to_the_film_output() {
        check(HalfSommerfeld, 0.0);
        check(fixtures::two_phase::<f64>(), 0.0);
        check(fixtures::two_phase::<f64>(), -0.05);
    }
}
