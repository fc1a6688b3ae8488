//! `whirl bearing` on a case with a `[ring]` table: shaft and ring at equilibrium, and the
//! figures of both films and of the whole bearing.

use super::statics::RingField;
use super::{Energy3d, RingKind, Thermal, build_ring};
use crate::SimError;
use crate::config::{BearingCase, ThermalModel};
use crate::film::{FilmReport, FilmSpec, modified_reynolds};
use crate::thermal::{ClearanceLaw, ThermalReport};
use crate::units::{RPM_PER_RAD_S, rad_per_s};
use serde::Serialize;

/// Result of `whirl bearing` for a floating-ring case, SI; speeds in rev/min.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct RingResult {
    /// `"semi-floating"` or `"full-floating"`.
    pub kind: String,
    /// Cavitation model of both films.
    pub model: String,
    /// Shaft speed, rev/min.
    pub speed_rpm: f64,
    /// Ring speed, rev/min.
    pub ring_speed_rpm: f64,
    /// Ring speed / shaft speed, dimensionless.
    pub ring_speed_ratio: f64,
    /// Load on the journal, N.
    pub load_N: [f64; 2],
    /// Journal position relative to the housing (inner + outer), m.
    pub shaft_position_m: [f64; 2],
    /// Inner film (journal in the ring).
    pub inner: FilmReport,
    /// Outer film (ring in the housing).
    pub outer: FilmReport,
    /// Oil supplied to the bearing: the outer groove's flow into the outer film plus the
    /// channels' flow into the inner film, m³/s.
    pub supply_flow_m3_s: f64,
    /// Flow of each channel from the outer groove into the inner film, m³/s (negative: oil
    /// returning to the groove), in the order of `[[ring.channel]]`.
    pub channel_flows_m3_s: Vec<f64>,
    /// Side leakage of both films, m³/s.
    pub side_flow_m3_s: f64,
    /// |supply − side| / supply of the whole bearing, dimensionless.
    pub oil_balance_rel_error: f64,
    /// Total power loss, W.
    pub power_loss_W: f64,
    /// Film temperatures (inner, outer), K: the fluid temperature, the lumped energy
    /// balance's with `[thermal] model = "lumped"`, or each film's mean oil temperature with
    /// the 3-D models.
    pub film_temperatures_K: [f64; 2],
    /// `"isothermal"`, `"lumped"`, `"adiabatic"` or `"3d"`.
    pub thermal_model: String,
    /// Ring temperature, K (the lumped model's; the fluid temperature when isothermal).
    pub ring_temperature_K: f64,
    /// The inner film's thermal figures (journal: the shaft; bore: the ring).
    pub inner_thermal: ThermalReport,
    /// The outer film's thermal figures (journal: the ring; bore: the housing).
    pub outer_thermal: ThermalReport,
}

/// Solves a `whirl bearing` case with a `[ring]` table: equilibrium of shaft and ring under
/// `operating.load` (gravity on the ring along −Y).
pub fn run(case: &BearingCase) -> Result<RingResult, SimError> {
    let ring = case
        .ring
        .as_ref()
        .ok_or_else(|| SimError::config("ring", "missing"))?;
    let op = &case.operating;
    let load = op.load.ok_or_else(|| {
        SimError::config(
            "operating.load",
            "a floating-ring case needs load = [Fx, Fy] (N): shaft and ring positions follow from it",
        )
    })?;
    let spec = FilmSpec::of_case(case);
    case.validate()?;
    let mut fr = build_ring(&spec, ring, (case.grid.nx, case.grid.ny), "bearing", "")?;
    let th = &case.thermal;
    if th.model == ThermalModel::Lumped {
        let supply = th.supply_temperature.unwrap_or(case.fluid.temperature);
        let e = th.expansion.as_ref();
        let geo = &case.geometry;
        fr.thermal = Some(Thermal {
            model: crate::thermal::lumped(&case.fluid, supply, th.carry_over, th.supply_flow),
            shaft: th.journal_temperature,
            housing: th.bore_temperature,
            inner_law: ClearanceLaw::of(e, geo.radius, geo.clearance, |e| e.journal, |e| e.ring),
            outer_law: ClearanceLaw::of(
                e,
                ring.outer.radius,
                ring.outer.clearance,
                |e| e.ring,
                |e| e.bore,
            ),
        });
        // The films start at the supply temperature.
        fr.inner.set_temperature(supply);
        fr.outer.set_temperature(supply);
    }
    if th.model.is_3d() {
        use crate::thermal::energy::RingModel;
        let supply = th.supply_temperature.unwrap_or(case.fluid.temperature);
        let e = th.expansion.as_ref();
        let geo = &case.geometry;
        let solids = crate::thermal::ring_solids(
            th.model,
            &th.solids.unwrap_or_default(),
            ring.outer.radius,
            th.journal_temperature,
            th.bore_temperature,
        );
        fr.energy = Some(Box::new(Energy3d {
            model: RingModel {
                nz: th.layers,
                oil: crate::thermal::oil(&case.fluid),
                supply_temperature: supply,
                carry_over: th.carry_over,
                inner: (geo.radius, fr.inner.mean_clearance()),
                outer: (ring.outer.radius, fr.outer.mean_clearance()),
                spinning: ring.kind == RingKind::FullFloating,
                solids,
            },
            inner_law: ClearanceLaw::of(e, geo.radius, geo.clearance, |e| e.journal, |e| e.ring),
            outer_law: ClearanceLaw::of(
                e,
                ring.outer.radius,
                ring.outer.clearance,
                |e| e.ring,
                |e| e.bore,
            ),
        }));
        fr.inner.set_temperature(supply);
        fr.outer.set_temperature(supply);
    }
    let omega = rad_per_s(op.speed_rpm);
    let g = [0.0, -crate::units::STANDARD_GRAVITY];
    let st = fr.equilibrium(load, g, omega)?;
    let viscosity = case.fluid.kernel().viscosity;
    let reynolds =
        |c: f64, t: f64| modified_reynolds(case.fluid.density, omega, c, viscosity.at(t));
    let supply_t = th.supply_temperature.unwrap_or(case.fluid.temperature);
    let three_d = st.energy.as_ref().map(|f| {
        [
            three_d_report(f, true, supply_t, fr.inner.mean_clearance()),
            three_d_report(f, false, supply_t, fr.outer.mean_clearance()),
        ]
    });
    // Under the 3-D models each film's temperature is its oil's mean (the films' viscosity
    // is a field; the mean stands for it in the figures that take one temperature).
    let [ti, to] = match &three_d {
        Some([i, o]) => [i.mean_temperature_K, o.mean_temperature_K],
        None => st.temperatures,
    };
    let inner = FilmReport::new(
        &st.inner,
        fr.inner_clearance,
        reynolds(case.geometry.clearance, ti),
    );
    let outer = FilmReport::new(
        &st.outer,
        fr.outer_clearance,
        reynolds(ring.outer.clearance, to),
    );
    let supply = st.outer.load.supply_flow + st.inner.load.channel_flow;
    let side = st.outer.load.side_flow + st.inner.load.side_flow;
    Ok(RingResult {
        kind: match ring.kind {
            RingKind::SemiFloating => "semi-floating",
            RingKind::FullFloating => "full-floating",
        }
        .into(),
        model: case.cavitation.model.name().into(),
        speed_rpm: op.speed_rpm,
        ring_speed_rpm: st.ring_speed * RPM_PER_RAD_S,
        ring_speed_ratio: if omega != 0.0 {
            st.ring_speed / omega
        } else {
            0.0
        },
        load_N: load,
        shaft_position_m: [
            st.inner.position[0] + st.outer.position[0],
            st.inner.position[1] + st.outer.position[1],
        ],
        oil_balance_rel_error: (supply - side).abs() / supply.abs().max(side.abs()),
        supply_flow_m3_s: supply,
        channel_flows_m3_s: st.inner.load.channel_flows[..fr.channels].to_vec(),
        side_flow_m3_s: side,
        power_loss_W: st.inner.load.power_loss + st.outer.load.power_loss,
        film_temperatures_K: [ti, to],
        thermal_model: th.model.name().into(),
        ring_temperature_K: match (&st.thermal, &st.energy) {
            (Some(t), _) => t.ring,
            (_, Some(f)) => f
                .energy
                .ring_temperature()
                .unwrap_or_else(|| f.energy.inner.bore_surface(&f.inner)),
            _ => case.fluid.temperature,
        },
        inner_thermal: match (&st.thermal, &three_d) {
            (Some(t), _) => ThermalReport::of(&t.inner, fr.inner.mean_clearance()),
            (_, Some([i, _])) => *i,
            _ => ThermalReport::isothermal(
                ti,
                st.inner.load.flows.dissipation,
                fr.inner.mean_clearance(),
            ),
        },
        outer_thermal: match (&st.thermal, &three_d) {
            (Some(t), _) => ThermalReport::of(&t.outer, fr.outer.mean_clearance()),
            (_, Some([_, o])) => *o,
            _ => ThermalReport::isothermal(
                to,
                st.outer.load.flows.dissipation,
                fr.outer.mean_clearance(),
            ),
        },
        inner,
        outer,
    })
}

/// One film's figures of a ring's 3-D solution (`inner`: the inner film), with the whole
/// system's energy balance.
fn three_d_report(f: &RingField, inner: bool, supply: f64, clearance: f64) -> ThermalReport {
    let (e, flow) = if inner {
        (&f.energy.inner, &f.inner)
    } else {
        (&f.energy.outer, &f.outer)
    };
    let mut r = crate::thermal::energy::report(e, flow, supply, clearance);
    r.energy_balance_rel_error = f.energy.ledger.rel_error();
    r
}
