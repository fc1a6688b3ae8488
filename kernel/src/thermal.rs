//! Thermal models of the kernel: the lumped (bulk) energy balance of a film with inlet
//! mixing at its grooves and conduction into its walls, a small network of lumped
//! temperatures (films and solids, e.g. a floating ring between two films), and the
//! thermal clearance change (S 32) with bore and journal each at their own temperature.

use crate::Real;
use crate::error::ParamError;
use crate::film::FilmOutput;
use crate::thrust::ThrustOutput;

/// What the lumped energy balance of a film reads from a solve ([`FilmOutput`]): its viscous
/// dissipation and the flows that carry oil into it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FilmFlows<T> {
    /// Viscous dissipation, W ([`FilmOutput::dissipation`]).
    pub dissipation: T,
    /// Gross flow from the supply grooves into the lands, m³/s.
    pub groove_feed: T,
    /// Gross flow from the lands into the grooves, m³/s (the hot oil the grooves receive).
    pub groove_return: T,
    /// Other oil entering the film, m³/s: drawn in at the edges and through the channels, at
    /// the supply temperature.
    pub other_inflow: T,
    /// `∬ F/h dA`, m ([`FilmOutput::inverse_gap_area`]).
    pub inverse_gap_area: T,
}

impl<T: Real> FilmFlows<T> {
    /// The figures of a journal or squeeze film's solve.
    pub fn of(out: &FilmOutput<T>) -> Self {
        let channels = out
            .channel_flows
            .iter()
            .fold(T::ZERO, |a, &q| a + q.max(T::ZERO));
        Self {
            dissipation: out.dissipation,
            groove_feed: out.groove_feed,
            groove_return: out.groove_return,
            other_inflow: out.edge_inflow + channels,
            inverse_gap_area: out.inverse_gap_area,
        }
    }

    /// The figures of a thrust film's solve (all pads).
    pub fn of_thrust(out: &ThrustOutput<T>) -> Self {
        Self {
            dissipation: out.dissipation,
            groove_feed: out.groove_feed,
            groove_return: out.groove_return,
            other_inflow: out.edge_inflow,
            inverse_gap_area: out.inverse_gap_area,
        }
    }

    /// Weighted sum `self + w·o` (for the time mean of a film's figures over an interval).
    pub fn add_scaled(&self, o: &Self, w: T) -> Self {
        Self {
            dissipation: self.dissipation + w * o.dissipation,
            groove_feed: self.groove_feed + w * o.groove_feed,
            groove_return: self.groove_return + w * o.groove_return,
            other_inflow: self.other_inflow + w * o.other_inflow,
            inverse_gap_area: self.inverse_gap_area + w * o.inverse_gap_area,
        }
    }
}

/// Lumped (bulk) energy balance of a film: one temperature `T_f` for the whole film, the
/// mean of the oil's inlet and outlet temperatures (Raimondi and Boyd's effective
/// temperature), from the steady balance
///
/// `Φ = ρ c_p Q_in (T_out − T_in) + Σ_walls G_w (T_f − T_w)`
///
/// of the dissipation `Φ` ([`FilmFlows::dissipation`]: shear and pressure-flow work, so a
/// squeeze film heats) against the heat the oil carries through the film and the heat
/// conducted into its walls.
///
/// **Inlet mixing at the grooves.** The oil `Q_in` entering the lands is the grooves' feed
/// `Q_f` and the oil drawn in at the edges and through channels (at the supply temperature
/// `T_s`). A groove receives the film's hot oil `Q_r` ([`FilmFlows::groove_return`], at
/// `T_out`), of which the share `λ` ([`LumpedFilm::carry_over`]) stays in the groove
/// (`m = min(λ Q_r, Q_f)`; the rest leaves the bearing through the groove's ends), and
/// fresh oil `Q_s` at `T_s` ([`LumpedFilm::supply_flow`]; by default what the lands draw,
/// `Q_f − m`: no fresh oil leaves through the groove's ends). The groove is well mixed,
/// `T_g = (Q_s T_s + m T_out)/(Q_s + m)`, and the lands' inlet the flow mean
/// `T_in = (Q_f T_g + Q_other T_s)/Q_in`. That makes `T_in − T_s = μ (T_out − T_s)` with
/// `μ = Q_f m / (Q_in (Q_s + m))`, and the oil's share of the balance a conductance from
/// the supply temperature: `ρ c_p Q_in (T_out − T_in) = G_oil (T_f − T_s)`,
/// `G_oil = 2 ρ c_p Q_in (1 − μ)/(1 + μ)` ([`OilPath`]).
///
/// **Walls.** A wall at temperature `T_w` takes `G_w (T_f − T_w)` with
/// `G_w = 6 k ∬ F/h dA` ([`LumpedFilm::wall_conductance`]): across a film of uniform
/// dissipation between two walls the temperature is a parabola whose mean exceeds the wall
/// temperature by `q h/(6 k)` for the heat flux `q` into that wall (the liquid share `F`
/// conducts). An adiabatic wall takes nothing. With walls of unknown temperature (a
/// floating ring between two films) the films and the solids form a [`ThermalNetwork`].
///
/// The balance is linear in the temperatures for given flows and dissipation; the caller
/// iterates it with the film solve (viscosity and clearance follow the temperature).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LumpedFilm<T> {
    /// Oil supply temperature `T_s`, K.
    pub supply_temperature: T,
    /// Share `λ` of the hot oil reaching a groove that stays in it and re-enters the film,
    /// dimensionless, in [0, 1] (0.8 is a common estimate for journal bearings).
    pub carry_over: T,
    /// Fresh oil into the grooves `Q_s`, m³/s; `None`: what the lands draw from them.
    pub supply_flow: Option<T>,
    /// Oil density ρ, kg/m³.
    pub density: T,
    /// Oil specific heat c_p, J/(kg·K).
    pub specific_heat: T,
    /// Oil thermal conductivity k, W/(m·K).
    pub conductivity: T,
}

/// The oil's path through one film at given flows ([`LumpedFilm::oil_path`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct OilPath<T> {
    /// `G_oil`, W/K: the heat the oil carries per kelvin of film temperature above supply.
    pub conductance: T,
    /// `μ = (T_in − T_s)/(T_out − T_s)`, dimensionless, in [0, 1] (1 where no fresh oil
    /// reaches the lands: all the grooves feed is carried over, and the oil takes no heat
    /// out, `G_oil = 0`).
    pub inlet_share: T,
    /// Oil entering the lands `Q_in`, m³/s.
    pub inflow: T,
    /// Hot oil carried over at the grooves `m`, m³/s.
    pub carried: T,
    /// Fresh oil into the grooves `Q_s`, m³/s.
    pub fresh: T,
    /// The grooves' feed into the lands `Q_f`, m³/s.
    pub feed: T,
    /// The grooves' return `Q_r`, m³/s.
    pub returned: T,
}

/// Temperatures of a film's oil ([`LumpedFilm::temperatures`]), K.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FilmTemperatures<T> {
    /// The film's temperature `T_f` (viscosity, gas solubility), the mean of inlet and
    /// outlet, K.
    pub film: T,
    /// Mixed inlet temperature of the lands `T_in`, K.
    pub inlet: T,
    /// Outlet temperature `T_out`, K: the oil leaving at the edges and into the grooves.
    pub outlet: T,
    /// Mixed temperature in the grooves `T_g`, K (the supply temperature without grooves).
    pub groove: T,
}

/// The energy balance of one film at its temperature ([`LumpedFilm::balance`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FilmBalance<T> {
    /// The oil's temperatures, K.
    pub temperatures: FilmTemperatures<T>,
    /// Viscous dissipation, W.
    pub dissipation: T,
    /// Heat carried away by the oil leaving the bearing, W: the enthalpy rise of every
    /// stream that leaves (edges, the grooves' ends) over the supply temperature.
    pub heat_to_oil: T,
    /// Heat conducted into the walls, W.
    pub heat_to_solids: T,
    /// `|heat to oil + heat to solids − dissipation| / dissipation`, dimensionless (each term
    /// from its own formula).
    pub energy_balance_rel_error: T,
}

/// A wall of a film in the lumped balance: its temperature (K) and its conductance from the
/// film (W/K).
pub type Wall<T> = (T, T);

impl<T: Real> LumpedFilm<T> {
    /// Checks the parameters; errors name the field and its unit.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::error::positive(self.supply_temperature, "supply temperature (K)")?;
        crate::error::in_range(self.carry_over, T::ZERO, T::ONE, "carry-over share (-)")?;
        if let Some(q) = self.supply_flow {
            crate::error::positive(q, "supply flow (m^3/s)")?;
        }
        crate::error::positive(self.density, "density (kg/m^3)")?;
        crate::error::positive(self.specific_heat, "specific heat (J/(kg K))")?;
        crate::error::positive(self.conductivity, "conductivity (W/(m K))")?;
        Ok(())
    }

    /// The oil's path through a film with `flows`: its conductance `G_oil` and inlet share.
    /// Errors: invalid parameters or flows, or a supply flow below what the grooves feed
    /// beyond the carried-over oil.
    pub fn oil_path(&self, flows: &FilmFlows<T>) -> Result<OilPath<T>, ParamError> {
        self.validate()?;
        let feed = flows.groove_feed;
        let returned = flows.groove_return;
        let other = flows.other_inflow;
        for (v, what) in [
            (feed, "groove feed flow (m^3/s)"),
            (returned, "groove return flow (m^3/s)"),
            (other, "edge and channel inflow (m^3/s)"),
        ] {
            crate::error::finite(v, what)?;
            if v < T::ZERO {
                return Err(ParamError::OutOfRange(what));
            }
        }
        let carried = (self.carry_over * returned).min(feed);
        let fresh = match self.supply_flow {
            Some(q) => {
                if q < feed - carried {
                    return Err(ParamError::OutOfRange(
                        "supply flow below what the grooves feed into the film (m^3/s)",
                    ));
                }
                q
            }
            None => feed - carried,
        };
        let inflow = feed + other;
        let rho_c = self.density * self.specific_heat;
        let (conductance, inlet_share) = if inflow > T::ZERO {
            let pool = fresh + carried;
            // Two shares, each in [0, 1]: the product of the flows in the denominator
            // underflowed for small flows (subnormal in f64, 1e-23 m^3/s in f32) to 0/0.
            let mu = if pool > T::ZERO {
                (feed / inflow) * (carried / pool)
            } else {
                T::ZERO
            };
            (T::TWO * rho_c * inflow * (T::ONE - mu) / (T::ONE + mu), mu)
        } else {
            (T::ZERO, T::ZERO)
        };
        // Flows at the end of the scalar's range overflow the oil's heat capacity flow.
        if !conductance.is_finite() {
            return Err(ParamError::NonFinite(
                "oil path conductance 2 rho c_p Q_in (W/K): the flows overflow",
            ));
        }
        Ok(OilPath {
            conductance,
            inlet_share,
            inflow,
            carried,
            fresh,
            feed,
            returned,
        })
    }

    /// Conductance of one wall from the film's mean temperature, W/K: `6 k ∬ F/h dA`.
    pub fn wall_conductance(&self, flows: &FilmFlows<T>) -> T {
        T::from_f64(6.0) * self.conductivity * flows.inverse_gap_area
    }

    /// The oil's temperatures in a film at temperature `film` (K) on the path `path`.
    pub fn temperatures(&self, path: &OilPath<T>, film: T) -> FilmTemperatures<T> {
        let ts = self.supply_temperature;
        let mu = path.inlet_share;
        // T_f − T_s = (T_out − T_s)(1 + μ)/2.
        let rise = T::TWO * (film - ts) / (T::ONE + mu);
        let outlet = ts + rise;
        let pool = path.fresh + path.carried;
        let groove = if pool > T::ZERO {
            ts + path.carried / pool * rise
        } else {
            ts
        };
        FilmTemperatures {
            film,
            inlet: ts + mu * rise,
            outlet,
            groove,
        }
    }

    /// The balance of a film with `flows` at temperature `film` (K) on `path`, with `walls`
    /// (temperature K, conductance W/K): what each term takes, and how well they close.
    pub fn balance(
        &self,
        flows: &FilmFlows<T>,
        path: &OilPath<T>,
        film: T,
        walls: &[Wall<T>],
    ) -> FilmBalance<T> {
        let t = self.temperatures(path, film);
        let ts = self.supply_temperature;
        let rho_c = self.density * self.specific_heat;
        // Every stream that leaves the bearing: the lands' outflow but the carried-over oil
        // at T_out (steady: the outflow equals the inflow), the grooves' ends at T_g.
        let out_hot = path.inflow - path.carried;
        let out_groove = path.fresh + path.carried - path.feed;
        let heat_to_oil = rho_c * (out_hot * (t.outlet - ts) + out_groove * (t.groove - ts));
        let heat_to_solids = walls
            .iter()
            .fold(T::ZERO, |a, &(tw, g)| a + g * (film - tw));
        let d = flows.dissipation;
        let scale = d.abs().max(heat_to_oil.abs()).max(heat_to_solids.abs());
        let energy_balance_rel_error = if scale > T::ZERO {
            (heat_to_oil + heat_to_solids - d).abs() / scale
        } else {
            T::ZERO
        };
        FilmBalance {
            temperatures: t,
            dissipation: d,
            heat_to_oil,
            heat_to_solids,
            energy_balance_rel_error,
        }
    }

    /// One film between walls of given temperature (or adiabatic: `None`): its temperature,
    /// K, from `Φ = G_oil (T_f − T_s) + Σ G_w (T_f − T_w)`. Errors: as
    /// [`LumpedFilm::oil_path`], and a film with neither oil flow nor a wall (no steady
    /// state).
    pub fn film_temperature(
        &self,
        flows: &FilmFlows<T>,
        journal: Option<T>,
        bore: Option<T>,
    ) -> Result<(T, OilPath<T>), ParamError> {
        let path = self.oil_path(flows)?;
        let gw = self.wall_conductance(flows);
        let mut net = ThermalNetwork::<T, 1>::new();
        net.to_fixed(0, self.supply_temperature, path.conductance);
        for t in [journal, bore].into_iter().flatten() {
            crate::error::positive(t, "wall temperature (K)")?;
            net.to_fixed(0, t, gw);
        }
        net.source(0, flows.dissipation);
        let [t] = net.solve()?;
        Ok((t, path))
    }
}

/// A small network of lumped temperatures (films and solids): nodes linked by conductances,
/// tied to fixed temperatures, heated by sources; the steady temperatures solve
/// `Σ_b G_ab (T_a − T_b) + Σ G_a,fix (T_a − T_fix) = P_a` at every node. `N` nodes, on the
/// stack, Gaussian elimination with partial pivoting.
#[derive(Clone, Copy, Debug)]
pub struct ThermalNetwork<T, const N: usize> {
    g: [[T; N]; N],
    rhs: [T; N],
}

impl<T: Real, const N: usize> Default for ThermalNetwork<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real, const N: usize> ThermalNetwork<T, N> {
    /// No links, no sources.
    pub fn new() -> Self {
        Self {
            g: [[T::ZERO; N]; N],
            rhs: [T::ZERO; N],
        }
    }

    /// Links nodes `a` and `b` by conductance `g`, W/K (out-of-range nodes are ignored).
    pub fn link(&mut self, a: usize, b: usize, g: T) {
        if a < N && b < N && a != b {
            self.g[a][a] += g;
            self.g[b][b] += g;
            self.g[a][b] -= g;
            self.g[b][a] -= g;
        }
    }

    /// Ties node `a` to the fixed temperature `t` (K) by conductance `g`, W/K.
    pub fn to_fixed(&mut self, a: usize, t: T, g: T) {
        if a < N {
            self.g[a][a] += g;
            self.rhs[a] += g * t;
        }
    }

    /// Heats node `a` by `p`, W.
    pub fn source(&mut self, a: usize, p: T) {
        if a < N {
            self.rhs[a] += p;
        }
    }

    /// The steady temperatures, K. Error when a node has no path to a fixed temperature
    /// (the steady state does not exist) or an input is not finite.
    pub fn solve(&self) -> Result<[T; N], ParamError> {
        let mut a = self.g;
        let mut b = self.rhs;
        let scale = a.iter().flatten().fold(T::ZERO, |m, &v| m.max(v.abs()));
        if !(scale.is_finite() && b.iter().all(|v| v.is_finite())) {
            return Err(ParamError::NonFinite(
                "thermal network conductances and heat (W/K, W)",
            ));
        }
        const SINGULAR: &str = "thermal network: a film or solid with no path to a fixed temperature (no oil flow, no wall) (W/K)";
        for k in 0..N {
            let mut piv = k;
            for r in k + 1..N {
                if a[r][k].abs() > a[piv][k].abs() {
                    piv = r;
                }
            }
            if !(a[piv][k].abs() > scale * T::from_f64(1e-12)) {
                return Err(ParamError::NonPositive(SINGULAR));
            }
            a.swap(k, piv);
            b.swap(k, piv);
            for r in k + 1..N {
                let f = a[r][k] / a[k][k];
                for c in k..N {
                    let v = a[k][c];
                    a[r][c] -= f * v;
                }
                let v = b[k];
                b[r] -= f * v;
            }
        }
        let mut x = [T::ZERO; N];
        for k in (0..N).rev() {
            let mut s = b[k];
            for c in k + 1..N {
                s -= a[k][c] * x[c];
            }
            x[k] = s / a[k][k];
        }
        if x.iter().all(|v| v.is_finite()) {
            Ok(x)
        } else {
            Err(ParamError::NonPositive(SINGULAR))
        }
    }
}

/// Relative clearance Ψ = c/R as a function of temperature (S 32):
/// `Ψ(T) = Ψ_ref + (α_H − α_S·d_S/d_H)·(T − T_ref)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ThermalClearance<T> {
    /// Relative clearance Ψ_ref = c/R at the reference temperature, dimensionless.
    pub relative_clearance_ref: T,
    /// Reference temperature T_ref, K.
    pub temperature_ref: T,
    /// Thermal expansion coefficient of the bore (housing or ring) α_H, 1/K.
    pub expansion_bore: T,
    /// Thermal expansion coefficient of the journal (shaft or ring) α_S, 1/K.
    pub expansion_journal: T,
    /// Diameter ratio d_S/d_H of journal to bore, dimensionless (≈ 1 for thin films).
    pub diameter_ratio: T,
}

impl<T: Real> ThermalClearance<T> {
    /// Relative clearance Ψ at temperature `t` (K), dimensionless.
    #[inline]
    pub fn relative_clearance(&self, t: T) -> T {
        self.relative_clearance_ref
            + (self.expansion_bore - self.expansion_journal * self.diameter_ratio)
                * (t - self.temperature_ref)
    }

    /// Radial clearance c = Ψ(T)·R at temperature `t` (K) for radius `radius` (m), m.
    #[inline]
    pub fn clearance(&self, t: T, radius: T) -> T {
        self.relative_clearance(t) * radius
    }

    /// Relative clearance with the bore at `t_bore` and the journal at `t_journal` (K), each
    /// expanding from the reference temperature on its own (physics notes §5):
    /// `Ψ = Ψ_ref + α_H (T_H − T_ref) − α_S (d_S/d_H) (T_S − T_ref)`, i.e.
    /// `c = c_ref + α_H R_H (T_H − T_ref) − α_S R_S (T_S − T_ref)` with `c = Ψ R_H`. Equal
    /// temperatures give [`ThermalClearance::relative_clearance`].
    #[inline]
    pub fn relative_clearance_at(&self, t_bore: T, t_journal: T) -> T {
        let t0 = self.temperature_ref;
        self.relative_clearance_ref + self.expansion_bore * (t_bore - t0)
            - self.expansion_journal * self.diameter_ratio * (t_journal - t0)
    }

    /// Radial clearance at bore and journal temperatures `t_bore`, `t_journal` (K) for the
    /// bore radius `radius` (m), m.
    #[inline]
    pub fn clearance_at(&self, t_bore: T, t_journal: T, radius: T) -> T {
        self.relative_clearance_at(t_bore, t_journal) * radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oil() -> LumpedFilm<f64> {
        LumpedFilm {
            supply_temperature: 353.15,
            carry_over: 0.8,
            supply_flow: None,
            density: 850.0,
            specific_heat: 2000.0,
            conductivity: 0.13,
        }
    }

    fn flows(feed: f64, ret: f64, other: f64) -> FilmFlows<f64> {
        FilmFlows {
            dissipation: 100.0,
            groove_feed: feed,
            groove_return: ret,
            other_inflow: other,
            inverse_gap_area: 20.0,
        }
    }

    /// Round-off of the closed forms against the hand calculations, relative.
    const HAND_RTOL: f64 = 1e-12;

    /// Inlet mixing against a hand calculation: 100 W, grooves feeding 2e-6 m³/s and
    /// receiving 1.5e-6 m³/s of hot oil, 80 % carried over (1.2e-6), adiabatic walls. The
    /// groove passes its mix into the land, `T_in = 0.4 T_s + 0.6 T_out`, and the land heats
    /// its oil by `Φ/(ρ c Q) = 100/3.4 K`; so `0.4 (T_out − T_s) = 29.412 K`,
    /// `T_out − T_s = 73.529 K`, `T_in − T_s = 44.118 K`, the film at their mean
    /// (58.824 K above supply), and the oil leaving (0.8e-6 m³/s at T_out) carries 100 W.
    #[test]
    fn groove_mixing_matches_the_hand_calculation() {
        let m = oil();
        let f = flows(2e-6, 1.5e-6, 0.0);
        let (t, path) = m.film_temperature(&f, None, None).unwrap();
        let dt_land = 100.0 / (850.0 * 2000.0 * 2e-6);
        let out = dt_land / 0.4;
        let inlet = 0.6 * out;
        assert!((path.inlet_share - 0.6).abs() < HAND_RTOL);
        assert!(((t - 353.15) - (out + inlet) / 2.0).abs() < HAND_RTOL * out);
        let temps = m.temperatures(&path, t);
        assert!((temps.outlet - 353.15 - out).abs() < HAND_RTOL * out);
        assert!((temps.inlet - 353.15 - inlet).abs() < HAND_RTOL * out);
        assert!((temps.groove - temps.inlet).abs() < HAND_RTOL * out);
        let b = m.balance(&f, &path, t, &[]);
        assert!((b.heat_to_oil - 100.0).abs() < 1e-9);
        assert!(b.energy_balance_rel_error < 1e-12);
        // No carry-over: T_f = T_s + Φ/(2 ρ c Q), the classical effective temperature.
        let cold = LumpedFilm {
            carry_over: 0.0,
            ..m
        };
        let (t0, _) = cold.film_temperature(&f, None, None).unwrap();
        assert!(((t0 - 353.15) - dt_land / 2.0).abs() < HAND_RTOL * dt_land);
        // More fresh oil than the lands draw (4e-6 m³/s into the grooves): the groove mixes
        // 4e-6 fresh with 1.2e-6 hot, `T_g − T_s = (1.2/5.2)(T_out − T_s)`, and the excess
        // leaves through the grooves' ends at T_g; the balance still closes.
        let flushed = LumpedFilm {
            supply_flow: Some(4e-6),
            ..m
        };
        let (t1, p1) = flushed.film_temperature(&f, None, None).unwrap();
        let mu = 1.2 / 5.2;
        let out1 = dt_land / (1.0 - mu);
        assert!(((t1 - 353.15) - out1 * (1.0 + mu) / 2.0).abs() < HAND_RTOL * out1);
        assert!(t1 < t);
        let b1 = flushed.balance(&f, &p1, t1, &[]);
        assert!(b1.energy_balance_rel_error < 1e-12);
        // Less fresh oil than the lands draw beyond the carried-over oil: refused.
        assert!(
            LumpedFilm {
                supply_flow: Some(0.5e-6),
                ..m
            }
            .oil_path(&f)
            .is_err()
        );
    }

    /// Walls at fixed temperatures take `G_w (T_f − T_w)` with `G_w = 6 k ∬F/h dA`: with the
    /// oil (no grooves: 1e-6 m³/s drawn in at the supply temperature, `G_oil = 2 ρ c Q`)
    /// and both walls, `T_f = (Φ + G_oil T_s + G_w (T_J + T_B))/(G_oil + 2 G_w)`.
    #[test]
    fn walls_at_fixed_temperatures_take_their_share() {
        let m = oil();
        let f = flows(0.0, 0.0, 1e-6);
        let (tj, tb) = (363.15, 343.15);
        let (t, path) = m.film_temperature(&f, Some(tj), Some(tb)).unwrap();
        let g_oil = 2.0 * 850.0 * 2000.0 * 1e-6;
        let gw = 6.0 * 0.13 * 20.0;
        let hand = (100.0 + g_oil * 353.15 + gw * (tj + tb)) / (g_oil + 2.0 * gw);
        assert!((t - hand).abs() < HAND_RTOL * hand);
        let b = m.balance(&f, &path, t, &[(tj, gw), (tb, gw)]);
        assert!(b.energy_balance_rel_error < 1e-12);
        assert!(b.heat_to_solids > 0.0 && b.heat_to_oil > 0.0);
        // No flow and no wall: no steady state, a named error rather than a NaN.
        assert!(
            m.film_temperature(&flows(0.0, 0.0, 0.0), None, None)
                .is_err()
        );
        assert!(m.film_temperature(&f, Some(f64::NAN), None).is_err());
        assert!(
            LumpedFilm {
                carry_over: 1.5,
                ..m
            }
            .oil_path(&f)
            .is_err()
        );
    }

    /// A ring between two films (inner film on a shaft at 373.15 K, outer film in a housing
    /// at 353.15 K), adiabatic elsewhere: the ring settles where the heat from the inner
    /// film leaves into the outer one, and all heat leaves with the oil or into the fixed
    /// solids (energy conserved to round-off).
    #[test]
    fn a_ring_between_two_films_passes_the_inner_films_heat_on() {
        let (gi, go, g_oil_i, g_oil_o) = (20.0, 15.0, 3.0, 5.0);
        let (ts, t_shaft, t_house) = (353.15, 373.15, 353.15);
        let (pi, po) = (400.0, 150.0);
        // Nodes: 0 inner film, 1 ring, 2 outer film.
        let mut n = ThermalNetwork::<f64, 3>::new();
        n.to_fixed(0, ts, g_oil_i);
        n.to_fixed(0, t_shaft, gi);
        n.link(0, 1, gi);
        n.link(1, 2, go);
        n.to_fixed(2, ts, g_oil_o);
        n.to_fixed(2, t_house, go);
        n.source(0, pi);
        n.source(2, po);
        let [ti, tr, to] = n.solve().unwrap();
        // The ring's balance and the whole network's.
        assert!((gi * (ti - tr) - go * (tr - to)).abs() < 1e-9);
        let out =
            g_oil_i * (ti - ts) + gi * (ti - t_shaft) + g_oil_o * (to - ts) + go * (to - t_house);
        assert!((out - (pi + po)).abs() < 1e-9 * (pi + po));
        assert!(ti > tr && tr > to);
        // A ring with no path to a fixed temperature but through itself: refused.
        let mut lone = ThermalNetwork::<f64, 2>::new();
        lone.to_fixed(0, ts, 1.0);
        lone.source(1, 1.0);
        assert!(lone.solve().is_err());
    }

    #[test]
    fn steel_journal_in_bronze_bore_opens_when_hot() {
        // Bronze bore (19e-6/K) around a steel journal (12e-6/K): the clearance grows by
        // (19e-6 - 12e-6) * 50 K = 3.5e-4 in Psi for 50 K of heating (hand calculation).
        let m = ThermalClearance {
            relative_clearance_ref: 2e-3,
            temperature_ref: 293.15,
            expansion_bore: 19e-6,
            expansion_journal: 12e-6,
            diameter_ratio: 1.0,
        };
        let psi: f64 = m.relative_clearance(343.15);
        assert!((psi - (2e-3 + 3.5e-4)).abs() < 1e-15);
        assert!((m.clearance(343.15, 0.01) - 2.35e-5).abs() < 1e-15);
        // An aluminium housing around a steel ring shrinks the outer gap only if alpha_H < alpha_S.
        let shrink = ThermalClearance {
            expansion_bore: 10e-6,
            ..m
        };
        assert!(shrink.relative_clearance(343.15) < 2e-3);
    }

    /// Bore and journal at their own temperatures (S 32 with two temperatures, physics notes
    /// §5), hand calculations of both signs: a steel ring (12e-6/K) at 393.15 K in a cast
    /// iron housing (10.5e-6/K) at 363.15 K, reference 293.15 K, R = 15 mm, c_ref = 60 µm,
    /// d_S/d_H = 0.996: the housing opens the gap by 10.5e-6·0.015·70 = 11.025 µm, the ring
    /// closes it by 12e-6·0.015·0.996·100 = 17.928 µm: c = 53.097 µm (the outer gap of the
    /// seed's Fig. 19 shrinks). The inner gap of a bronze ring (19e-6/K) at 393.15 K on a
    /// steel shaft at 373.15 K (R = 8 mm, c_ref = 20 µm, d_S/d_H = 0.9975): opens by
    /// 19e-6·0.008·100 = 15.2 µm, closes by 12e-6·0.008·0.9975·80 = 7.6608 µm: c = 27.5392 µm.
    #[test]
    fn two_temperature_clearance_matches_hand_calculations() {
        let outer = ThermalClearance {
            relative_clearance_ref: 60e-6 / 0.015,
            temperature_ref: 293.15,
            expansion_bore: 10.5e-6,
            expansion_journal: 12e-6,
            diameter_ratio: 0.996,
        };
        let c: f64 = outer.clearance_at(363.15, 393.15, 0.015);
        assert!((c - 53.097e-6).abs() < 1e-15, "{c:e}");
        let inner = ThermalClearance {
            relative_clearance_ref: 20e-6 / 0.008,
            temperature_ref: 293.15,
            expansion_bore: 19e-6,
            expansion_journal: 12e-6,
            diameter_ratio: 0.9975,
        };
        let c: f64 = inner.clearance_at(393.15, 373.15, 0.008);
        assert!((c - 27.5392e-6).abs() < 1e-15, "{c:e}");
        // One temperature: the one-temperature law.
        assert_eq!(
            inner.relative_clearance_at(350.0, 350.0),
            inner.relative_clearance(350.0)
        );
    }
}
