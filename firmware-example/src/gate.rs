//! The kernel entry points of the fuzzer (`tests/kernel/fuzz_kernel.rs`), called on opaque
//! inputs for the panic-freedom gates (`src/bin/panic_gate.rs`, `src/bin/panic_gate_f64.rs`).
//!
//! Every scalar, flag, enum and slice length is drawn through [`core::hint::black_box`], so
//! the optimiser must keep each call valid for any input; every film, thrust film, table and
//! model with private fields is built by its own constructor (a value with private fields
//! taken from `black_box` could hold contents no constructor makes). Public fields of a
//! built film and its states are then overwritten with opaque values, as the fuzzer tampers
//! with them. [`journal_entry_points`] and [`thrust_entry_points`] (the thrust films) cover,
//! in the scalar `T`:
//!
//! - Film construction: `Grid::new`, `Journal::new` and `with_channels` (0 to
//!   `MAX_CHANNELS` + 1 channels) over `PlainBore::new`, `Multilobe` (by `new` and as a
//!   literal), `Grooved` with `AxialGroove`s (fed and `NotFed`), `CircumferentialGroove`,
//!   every edge condition and every viscosity law (`Constant`, `Vogel`, `Exponential`,
//!   `Table` by `ViscosityTable::new`), with each cavitation model: `HalfSommerfeld`,
//!   `SwiftStieber`, `TwoPhase` (by `new` and as a literal), `ElrodAdams` (JFO, by `new` and
//!   as a literal).
//! - Solves and outputs, per model: `Journal::solve` (with `Workspace` and
//!   `TranslationalWorkspace`; cold, warm, from an opaque warm start, after
//!   `set_clearance_change`), `mean_clearance`, `clearance_change`, `carry_history`,
//!   `pressure_field`, `fraction_field_in`, `FilmFlows::of`, `fluxes_in` with
//!   `FilmFluxes::net_outflow`, `accept_in`, `storage_error`.
//! - Coefficients: `coefficients`, `coefficients_translational`,
//!   `coefficients_translational_in`, `dynamic_coefficients`; `equilibrium`.
//! - Viscosity fields: `Workspace::set_temperature_field`, `set_viscosity_field`,
//!   `has_temperature_field`, `viscosity_field`.
//! - Thrust, per model: `ThrustPads::new` (and as a literal), `Thrust::new`,
//!   `with_sealed_outer_rim`, `n_pads`, `solve` (any number of states, also too few or too
//!   many), `coefficients`, `axial_coefficients`, `pad_fluxes_in`, `accept_in`, `accept`,
//!   `storage_error`, `pressure_field`, `fraction_field`, `fraction_field_in`, `radius`,
//!   `angle`, `equilibrium`, `FilmFlows::of_thrust`.
//! - Pointwise: `TwoPhase::{new, fraction, saturation_pressure, pressure_related, universal,
//!   pressure_of}`, `ElrodAdams::{new, fraction, film_pressure, unknown_of}`,
//!   `HalfSommerfeld::load_pressure`, `PlainBore::{new, clearance}`,
//!   `Multilobe::{new, clearance, min_clearance}`, `AxialGroove::validate`,
//!   `Grooved::clearance`, `Grid::{dtheta, dy, theta, y, y_weight}`,
//!   `ThrustPads::{pitch, pad_arc, pad_start, clearance}`, `Viscosity::{at, validate_at}`,
//!   `ViscosityTable::{new, points, at}`, `Fluid::validate_at`.
//! - Thermal: `LumpedFilm::{validate, oil_path, film_temperature, wall_conductance, temperatures,
//!   balance}`, `FilmFlows::add_scaled`, `ThermalNetwork::{new, link, to_fixed, source,
//!   solve}` (opaque node indices), `ThermalClearance::{relative_clearance, clearance,
//!   relative_clearance_at, clearance_at}`.
//!
//! The grids are small (journal 8 x 4, thrust 8 x 5 per pad): the gates are linked, never
//! run, and the films, states and workspaces live on the stack, so no static memory is needed.
//! The four gates of these calls (journal and thrust, f32 and f64) are separate binaries: the
//! film code of every model in both scalars does not fit into the chip's 512 KiB of flash.

use core::hint::black_box as opaque;

use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Channel, CircumferentialGroove, ElrodAdams, FilmFlows,
    FilmFluxes, FilmState, Fluid, Gap, Grid, Grooved, HalfSommerfeld, Journal, Kinematics,
    LumpedFilm, MAX_CHANNELS, MAX_VISCOSITY_POINTS, Multilobe, NotFed, ParamError, PlainBore, Pose,
    PoseRate, Real, SolveOptions, StorageTolerance, SwiftStieber, ThermalClearance, ThermalNetwork,
    Thrust, ThrustKinematics, ThrustPads, Transient, TranslationalWorkspace, TwoPhase, Viscosity,
    ViscosityTable, Workspace,
};

/// Cells around the gate's journal films (the kernel's smallest circumferential count).
const NX: usize = 8;
/// Axial nodes of the gate's journal films.
const NY: usize = 4;
/// Cells of the gate's thrust films over one pad pitch.
const TX: usize = 8;
/// Radial nodes of the gate's thrust films.
const TY: usize = 5;
/// Film states the gate's thrust films may be given (a pad count up to this, or a wrong
/// count below it).
const MAX_PADS: usize = 8;

/// An opaque scalar.
fn x<T: Real>() -> T {
    opaque(T::ONE)
}

/// An opaque field.
fn field<T: Real, const X: usize, const Y: usize>() -> [[T; Y]; X] {
    opaque([[T::ONE; Y]; X])
}

/// The journal-film, pointwise and thermal calls of the fuzzer in the scalar `T`, on opaque
/// inputs (see the module's doc).
pub fn journal_entry_points<T: Real>() {
    let _ = opaque(pointwise::<T>());
    let _ = opaque(thermal::<T>());
    journal_model::<T, _>(HalfSommerfeld);
    journal_model::<T, _>(SwiftStieber { p_cav: x() });
    if let Ok(m) = TwoPhase::new(x(), x(), x(), x()) {
        journal_model::<T, _>(m);
    }
    journal_model::<T, _>(TwoPhase {
        p0: x(),
        t0: x(),
        r_b0: x(),
        alpha_b: x(),
    });
    if let Ok(m) = ElrodAdams::new(x()) {
        journal_model::<T, _>(m);
    }
    journal_model::<T, _>(ElrodAdams { p_cav: x() });
}

/// The thrust-film calls of the fuzzer in the scalar `T`, on opaque inputs (see the module's
/// doc).
pub fn thrust_entry_points<T: Real>() {
    thrust_model::<T, _>(HalfSommerfeld);
    thrust_model::<T, _>(SwiftStieber { p_cav: x() });
    thrust_model::<T, _>(TwoPhase {
        p0: x(),
        t0: x(),
        r_b0: x(),
        alpha_b: x(),
    });
    thrust_model::<T, _>(ElrodAdams { p_cav: x() });
}

/// The panic handler of a gate binary. Without the `panic-sites` feature it calls a function
/// that is defined nowhere, so the binary links only if no panic path survives release
/// optimisation with LTO (`undefined symbol: whirl_kernel_panic_path_is_reachable`); with
/// it, an ordinary handler, so the binary links and `tools/panic-sites` can disassemble it
/// and list the source lines that still reach the handler.
#[macro_export]
macro_rules! gate_panic_handler {
    () => {
        #[cfg(not(feature = "panic-sites"))]
        #[allow(
            unsafe_code,
            reason = "the gate relies on a deliberately undefined symbol"
        )]
        mod never {
            unsafe extern "C" {
                /// Defined nowhere, on purpose.
                pub safe fn whirl_kernel_panic_path_is_reachable() -> !;
            }
        }

        #[cfg(not(feature = "panic-sites"))]
        #[panic_handler]
        fn panic(_: &core::panic::PanicInfo) -> ! {
            never::whirl_kernel_panic_path_is_reachable()
        }

        #[cfg(feature = "panic-sites")]
        #[panic_handler]
        fn panic(_: &core::panic::PanicInfo) -> ! {
            cortex_m::asm::udf()
        }
    };
}

/// A viscosity law of any kind, a table built by [`ViscosityTable::new`] from an opaque
/// number of opaque points.
fn viscosity<T: Real>() -> Result<Viscosity<T>, ParamError> {
    Ok(match opaque(0u8) {
        0 => Viscosity::Constant(x()),
        1 => Viscosity::Vogel {
            a: x(),
            b: x(),
            c: x(),
        },
        2 => Viscosity::Exponential {
            eta_ref: x(),
            t_ref: x(),
            beta: x(),
        },
        _ => {
            let points = opaque([(T::ONE, T::ONE); MAX_VISCOSITY_POINTS + 1]);
            let n = opaque(0usize).min(points.len());
            let (given, _) = points.split_at(n);
            Viscosity::Table(ViscosityTable::new(given)?)
        }
    })
}

/// A fluid of opaque properties and any viscosity law.
fn fluid<T: Real>() -> Result<Fluid<T>, ParamError> {
    Ok(Fluid {
        density: x(),
        specific_heat: x(),
        conductivity: x(),
        viscosity: viscosity()?,
    })
}

/// Opaque boundary pressures and edge condition (a public enum: any value is one a caller
/// can write).
fn boundary<T: Real>() -> Boundary<T> {
    opaque(Boundary {
        ambient_pressure: T::ONE,
        supply_pressure: T::ONE,
        edges: whirl_kernel::Edges::FreeDraining,
    })
}

/// A journal film of any bore, built by `Journal::with_channels` from opaque inputs.
fn journal<T: Real, C: Cavitation<T>>(cav: C) -> Result<Journal<T, C, NX, NY>, ParamError> {
    let grid = Grid::new(x(), x())?;
    let fluid = fluid()?;
    let boundary = boundary();
    let channels = opaque(
        [Channel {
            angle: T::ONE,
            axial_position: T::ONE,
            radius: T::ONE,
            length: T::ONE,
        }; MAX_CHANNELS + 1],
    );
    let n = opaque(0usize).min(channels.len());
    let (channels, _) = channels.split_at(n);
    let grooves = opaque(
        [AxialGroove {
            centre: T::ONE,
            span: T::ONE,
            length: T::ONE,
            depth: T::ONE,
        }; 3],
    );
    let g = opaque(0usize).min(grooves.len());
    let (grooves, _) = grooves.split_at(g);
    match opaque(0u8) {
        0 => Journal::new(grid, &PlainBore::new(x())?, cav, fluid, boundary),
        1 => {
            let gap = Multilobe::new(opaque(3), x(), x(), x())?;
            Journal::with_channels(grid, &gap, cav, fluid, boundary, channels)
        }
        2 => {
            let gap = Multilobe {
                lobes: opaque(3),
                lobe_clearance: x(),
                preload: x(),
                first_lobe: x(),
            };
            Journal::with_channels(grid, &gap, cav, fluid, boundary, channels)
        }
        3 => {
            let gap = Grooved {
                bore: PlainBore::new(x())?,
                grooves,
            };
            Journal::with_channels(grid, &gap, cav, fluid, boundary, channels)
        }
        4 => {
            let gap = NotFed(Grooved {
                bore: PlainBore::new(x())?,
                grooves,
            });
            Journal::with_channels(grid, &gap, cav, fluid, boundary, channels)
        }
        5 => {
            let gap = CircumferentialGroove {
                bore: PlainBore::new(x())?,
                width: x(),
                depth: x(),
            };
            Journal::with_channels(grid, &gap, cav, fluid, boundary, channels)
        }
        _ => Journal::with_channels(grid, &PlainBore::new(x())?, cav, fluid, boundary, channels),
    }
}

/// Opaque kinematics of a journal.
fn kinematics<T: Real>() -> Kinematics<T> {
    Kinematics {
        pose: opaque(Pose::default()),
        rate: opaque(PoseRate::default()),
        omega_journal: x(),
        omega_bushing: x(),
        temperature: x(),
    }
}

/// Opaque solver options: tolerance, budget and transient (a public enum).
fn options<T: Real>() -> SolveOptions<T> {
    SolveOptions {
        tolerance: x(),
        max_iterations: opaque(0),
        transient: opaque(Transient::QuasiStatic),
    }
}

/// Opaque storage tolerances.
fn tolerance<T: Real>() -> StorageTolerance<T> {
    StorageTolerance {
        atol: x(),
        rtol: x(),
    }
}

/// The journal calls of the fuzzer (`exercise_journal`) with cavitation model `cav`.
fn journal_model<T: Real, C: Cavitation<T>>(cav: C) {
    let Ok(mut j) = journal::<T, C>(cav) else {
        return;
    };
    // The film's public fields, as a caller may overwrite them after `new`.
    if opaque(false) {
        j.grid.radius = x();
        j.grid.width = x();
        j.fluid.density = x();
        j.fluid.viscosity = Viscosity::Constant(x());
        j.boundary = boundary();
    }
    let _ = opaque(j.mean_clearance());
    let kin = kinematics::<T>();
    let kin2 = kinematics::<T>();
    let opts = options::<T>();
    let mut state = FilmState::<T, NX, NY>::new(x());
    let mut ws = Workspace::<T, NX, NY>::new();
    if opaque(false) {
        let _ = opaque(ws.set_temperature_field(&j.fluid, &field()));
        let _ = opaque(ws.has_temperature_field());
        let _ = opaque(ws.viscosity_field());
    }
    if opaque(false) {
        let _ = opaque(ws.set_viscosity_field(&field(), &field()));
    }
    let Ok(out) = opaque(j.solve(&mut state, &mut ws, &kin, &opts)) else {
        return;
    };
    let _ = opaque(state.is_warm());
    let _ = opaque(j.pressure_field(&state));
    let _ = opaque(j.fraction_field_in(&state, &ws, kin.temperature));
    let _ = opaque(FilmFlows::of(&out));
    let _ = opaque(j.coefficients(&state, &mut ws, &kin, &opts));
    let _ = opaque(j.coefficients_translational(&state, &mut ws, &kin, &opts));
    if opaque(false) {
        let mut slim = TranslationalWorkspace::<T, NX, NY>::translational();
        let mut s2 = state;
        if opaque(j.solve(&mut s2, &mut slim, &kin, &opts)).is_ok() {
            let _ = opaque(j.coefficients_translational_in(&s2, &mut slim, &kin, &opts));
        }
    }
    let _ = opaque(j.dynamic_coefficients(&state, &mut ws, &kin, &opts, x()));
    let mut fl = FilmFluxes::<T, NX, NY>::new();
    if opaque(j.fluxes_in(&state, &mut ws, &kin, &opts.transient, &mut fl)).is_ok() {
        let _ = opaque(fl.net_outflow(opaque(0), opaque(0)));
    }
    let _ = opaque(&fl);
    if opaque(j.accept_in(&mut state, &ws, &kin, &opts.transient)).is_ok() {
        let _ = opaque(j.storage_error(&state, &ws, &kin2, &opts.transient, None, tolerance()));
    }
    // A warm solve from an opaque warm start (the state's public fields).
    if opaque(false) {
        state.pressure = field();
        state.volume_prev = field();
        state.volume_prev2 = field();
        state.dt_prev = x();
        state.pose_prev = opaque(Pose::default());
    }
    let _ = opaque(j.solve(&mut state, &mut ws, &kin2, &opts));
    let old = j.clearance_change();
    if opaque(j.set_clearance_change(x())).is_ok() {
        let _ = opaque(j.mean_clearance());
        j.carry_history(&mut state, old);
        let _ = opaque(state.history_depth());
        let _ = opaque(j.solve(&mut state, &mut ws, &kin, &opts));
    }
    if opaque(false) {
        state.reset();
        let _ = opaque(j.equilibrium(&mut state, &mut ws, [x(), x()], &kin, &opts));
    }
}

/// Pads of opaque geometry, by `ThrustPads::new` or as a literal (its fields are public).
fn pads<T: Real>() -> Result<ThrustPads<T>, ParamError> {
    if opaque(false) {
        ThrustPads::new(opaque(8), x(), x(), x(), x(), x())
    } else {
        Ok(ThrustPads {
            pads: opaque(8),
            groove: x(),
            taper_fraction: x(),
            taper_depth: x(),
            land_gap: x(),
            groove_depth: x(),
        })
    }
}

/// The thrust calls of the fuzzer (`exercise_thrust`) with cavitation model `cav`.
fn thrust_model<T: Real, C: Cavitation<T>>(cav: C) {
    let Ok(pads) = pads::<T>() else {
        return;
    };
    let Ok(fluid) = fluid::<T>() else {
        return;
    };
    let Ok(th) = Thrust::<T, C, TX, TY>::new(x(), x(), pads, cav, fluid, boundary(), opaque(true))
    else {
        return;
    };
    let th = if opaque(false) {
        th.with_sealed_outer_rim()
    } else {
        th
    };
    let n = th.n_pads();
    let mut all = [FilmState::<T, TX, TY>::new(x()); MAX_PADS];
    let given = opaque(n).min(all.len());
    let (states, _) = all.split_at_mut(given);
    let mut ws = Workspace::<T, TX, TY>::new();
    let kin = ThrustKinematics {
        axial: x(),
        tilt: [x(), x()],
        axial_rate: x(),
        tilt_rate: [x(), x()],
        omega: x(),
        temperature: x(),
    };
    let opts = options::<T>();
    let Ok(out) = opaque(th.solve(states, &mut ws, &kin, &opts)) else {
        return;
    };
    let _ = opaque(FilmFlows::of_thrust(&out));
    for s in states.iter() {
        let _ = opaque(th.pressure_field(s));
        let _ = opaque(th.fraction_field(s, kin.temperature));
        let _ = opaque(th.fraction_field_in(s, &ws, kin.temperature));
    }
    let _ = opaque(th.radius(opaque(0)));
    let _ = opaque(th.angle(opaque(0), opaque(0)));
    let _ = opaque(th.coefficients(states, &mut ws, &kin, &opts));
    let _ = opaque(th.axial_coefficients(states, &mut ws, &kin, &opts));
    let mut fl = FilmFluxes::<T, TX, TY>::new();
    if let Some(s) = states.get(opaque(0)) {
        let _ = opaque(th.pad_fluxes_in(opaque(0), s, &mut ws, &kin, &opts.transient, &mut fl));
    }
    let _ = opaque(&fl);
    if opaque(th.accept_in(states, &ws, &kin, &opts.transient)).is_ok() {
        let _ = opaque(th.storage_error(states, &ws, &kin, &opts.transient, None, tolerance()));
    }
    let _ = opaque(th.accept(states, &kin, &opts.transient));
    if opaque(false) {
        for s in states.iter_mut() {
            s.reset();
        }
        let _ = opaque(th.equilibrium(states, &mut ws, x(), &kin, &opts));
    }
}

/// The pointwise models, gaps, grid, pads and viscosity helpers of the fuzzer
/// (`models_case`, `gap_case`, `viscosity_case`).
fn pointwise<T: Real>() -> Result<(), ParamError> {
    let (p, t) = (x::<T>(), x::<T>());
    if let Ok(m) = TwoPhase::new(x(), x(), x(), x()) {
        let _ = opaque(m.saturation_pressure(t));
        let _ = opaque(m.fraction(p, t));
        let _ = opaque(m.pressure_related(p, t));
        let (u, du) = m.universal(p, t);
        let _ = opaque((u, du, m.pressure_of(u, t)));
    }
    if let Ok(m) = ElrodAdams::new(x()) {
        let _ = opaque(m.fraction(p, t));
        let _ = opaque(m.film_pressure(p));
        let _ = opaque(m.unknown_of(p, x()));
    }
    let _ = opaque(Cavitation::<T>::load_pressure(&HalfSommerfeld, p));
    let (theta, y) = (x::<T>(), x::<T>());
    if let Ok(g) = PlainBore::new(x()) {
        let _ = opaque(g.clearance(theta, y));
    }
    if let Ok(m) = Multilobe::new(opaque(3), x(), x(), x()) {
        let _ = opaque(m.clearance(theta, y));
        let _ = opaque(m.min_clearance());
    }
    let g = AxialGroove {
        centre: x(),
        span: x(),
        length: x(),
        depth: x(),
    };
    if let (Ok(()), Ok(bore)) = (g.validate(), PlainBore::new(x())) {
        let gs = [g];
        let gap = Grooved { bore, grooves: &gs };
        let _ = opaque(gap.clearance(theta, y));
    }
    if let Ok(grid) = Grid::<T, NX, NY>::new(x(), x()) {
        let _ = opaque((grid.dtheta(), grid.dy()));
        let _ = opaque(grid.theta(opaque(0)));
        let j = opaque(0);
        let _ = opaque((grid.y(j), grid.y_weight(j)));
    }
    if let Ok(p) = ThrustPads::new(opaque(8), x(), x(), x(), x(), x()) {
        let _ = opaque((p.pitch(), p.pad_arc(), p.pad_start(opaque(0))));
        let _ = opaque(p.clearance(theta, y));
    }
    let law = viscosity::<T>()?;
    if law.validate_at(t).is_ok() {
        let _ = opaque(law.at(t));
    }
    if let Viscosity::Table(table) = &law {
        for (tk, eta) in table.points() {
            let _ = opaque((eta, table.at(tk)));
        }
    }
    let fl = Fluid {
        density: x(),
        specific_heat: x(),
        conductivity: x(),
        viscosity: law,
    };
    fl.validate_at(t)
}

/// The thermal helpers of the fuzzer (`thermal_case`).
fn thermal<T: Real>() -> Result<(), ParamError> {
    let l = LumpedFilm {
        supply_temperature: x(),
        carry_over: x(),
        supply_flow: opaque(Some(T::ONE)),
        density: x(),
        specific_heat: x(),
        conductivity: x(),
    };
    let flows = FilmFlows {
        dissipation: x(),
        groove_feed: x(),
        groove_return: x(),
        other_inflow: x(),
        inverse_gap_area: x(),
    };
    let _ = opaque(l.validate());
    let _ = opaque(flows.add_scaled(&flows, x()));
    let _ = opaque(l.oil_path(&flows));
    let walls = [opaque(Some(T::ONE)), opaque(Some(T::ONE))];
    if let Ok((tf, p)) = l.film_temperature(&flows, walls[0], walls[1]) {
        let gw = l.wall_conductance(&flows);
        let _ = opaque(l.temperatures(&p, tf));
        let ws = [(T::ONE, gw); 2];
        let k = opaque(0usize).min(ws.len());
        let (ws, _) = ws.split_at(k);
        let _ = opaque(l.balance(&flows, &p, tf, ws));
    }
    let mut net = ThermalNetwork::<T, 3>::new();
    for _ in 0..opaque(1usize) {
        match opaque(0u8) {
            0 => net.link(opaque(0), opaque(1), x()),
            1 => net.to_fixed(opaque(0), x(), x()),
            _ => net.source(opaque(0), x()),
        }
    }
    let _ = opaque(net.solve());
    let tc = ThermalClearance {
        relative_clearance_ref: x(),
        temperature_ref: x(),
        expansion_bore: x(),
        expansion_journal: x(),
        diameter_ratio: x(),
    };
    let (tb, tj, r) = (x::<T>(), x::<T>(), x::<T>());
    let _ = opaque((
        tc.relative_clearance(tb),
        tc.relative_clearance_at(tb, tj),
        tc.clearance(tb, r),
        tc.clearance_at(tb, tj, r),
    ));
    Ok(())
}
