//! 3-D energy solve timings (`whirl_sim::thermal::energy`).
//!
//! - `energy_80x13_nz10`: the seed-like inner film (`fixtures::seed_inner_film`, three lobes,
//!   three fed grooves at 3 bar, free-draining edges, two-phase, an exponential oil) on the
//!   seed's 80 × 13 journal grid, 1500 Hz, loaded (journal 0.5 of the lobe clearance below
//!   and 0.1 to the side), its flows by `Journal::fluxes_in`; the energy system with the
//!   seed's sizes: 10 layers, the shaft (45 W/(m K), 10 radial cells, ends held at 380 K
//!   5 mm away) and a 10 mm shell (50 W/(m K), 5 cells, outside held at 370 K 5 mm away):
//!   14 k unknowns. `cold` builds a new solver every time (ordering and symbolic
//!   factorisation included: what one stand-alone `JournalModel::solve` costs); `warm` keeps
//!   the `EnergySolver` across solves that alternate between two temperature iterates (the
//!   Picard loop of `whirl bearing`'s 3-D model).
//! - `energy_160x13_nz10`: the same film on a 160 × 13 grid: 28 k unknowns, the size of a
//!   floating ring's system (two films, the ring, the housing and the shaft).
//! - `energy_ring_80x13_nz10`: a semi-floating ring's system (`RingModel`): the inner film
//!   above; an outer squeeze film (plain, R = 30 mm, B = 20 mm, c = 70 µm, the ring at rest,
//!   squeezing at 1 mm/s, 0.3 of its clearance off centre) on 80 × 13; 10 layers each, the
//!   shaft as above, the ring (100 W/(m K), 7 cells through its wall, 80 around) and a 10 mm
//!   housing (50 W/(m K), 5 cells, outside held at 370 K 5 mm away).
//! - `sequence_fresh` and `sequence_reused` (80 × 13 and the ring): a run-up's updates, the
//!   films' flows alternately scaled by 1 + 1e-3, each solve from the last one's
//!   temperatures; the preconditioner factored for every solve, or kept (the default:
//!   factored again only when its iterations grow).
//!
//! Measured (median per solve; the machine shared, load ~3 on 2 cores for the second
//! figures): faer's sparse LU with partial pivoting each solve, 519 ms (80 × 13) and 1.04 s
//! (160 × 13), ~95 % of it the numeric factorisation (symbolic 22 ms, triplets to CSC
//! 12 ms); ILU(0) + GMRES(40) to 1e-12, 78-104 ms cold and 89-102 ms warm (80 × 13, ~120
//! iterations), 248-268 ms cold and 264-306 ms warm (160 × 13, ~200 iterations); the ring
//! (29.8 k unknowns) 640 ms warm. Then a structurally symmetric pattern built once (the
//! alternating iterates' upwind entries had rebuilt it every solve), BiCGSTAB instead of
//! GMRES(40) and a coarse-level correction (~250 aggregates, dense LU) before ILU(0): warm
//! 38 ms (80 × 13, 32 iterations, load ~1.8) and 136 ms (ring, 54-60 iterations, load
//! ~1.5). Target: ≤ 50 ms warm for the ring (not met).
//!
//! Then (callgrind instructions per solve, ring, warm-started sequence; wall medians with
//! the load of the run): a coarse level of ~n/8 aggregates on a sparse LU (iterations
//! ~55 → ~25), `A P` kept for the coarse correction, no allocation in the Krylov loop, the
//! slots of the entries that did not move not searched again: 1.45 G → 0.66 G fresh, 0.56 G with
//! the preconditioner kept (1 factorisation in 173 solves). Wall, load ~3.5 on 2 cores
//! (another build running): 80 × 13 warm 27 ms (~19 iterations), sequence 28 ms fresh and
//! 19 ms kept (15-17 iterations), cold 65 ms; the ring warm 70 ms (25-28 iterations),
//! sequence 75 ms fresh and 52 ms kept (18-20 iterations). Before, at load ~3: 44 ms
//! (80 × 13 warm) and 125 ms (ring warm). Target ≤ 50 ms for the ring's kept-preconditioner
//! update: at the edge on this loaded machine.
//!
//! `cargo bench --bench energy`.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use core::hint::black_box;
use criterion::{
    BenchmarkGroup, Criterion, criterion_group, criterion_main, measurement::WallTime,
};
use whirl::kernel::PoseRate;
use whirl::kernel::fixtures::{self, AMBIENT};
use whirl::kernel::{FilmFluxes, FilmState, Kinematics, Pose, SolveOptions, Viscosity, Workspace};
use whirl::sim::thermal::energy::{
    EnergySolver, FlowField, JournalModel, Oil, RingModel, RingSolids, Side,
};

/// Journal speed, rad/s (1500 Hz).
const OMEGA: f64 = 1500.0 * core::f64::consts::TAU;
/// Oil temperature of the film solve and fresh oil, K.
const SUPPLY: f64 = 363.15;
/// Lobe clearance of the seed-like film, m.
const CLEARANCE: f64 = 30e-6;

/// The outer squeeze film's flows (80 × 13): the ring at rest, off centre and squeezing.
fn outer_flow() -> FlowField {
    const C: f64 = 70e-6;
    let mut j =
        fixtures::plain_journal_with::<f64, _, 80, 13>(0.030, 0.020, C, fixtures::two_phase())
            .expect("outer squeeze film");
    j.fluid.viscosity = Viscosity::Exponential {
        eta_ref: 0.008,
        t_ref: SUPPLY,
        beta: 0.0234,
    };
    let mut kin = Kinematics::steady(
        Pose {
            ex: 0.0,
            ey: -0.3 * C,
            gx: 0.0,
            gy: 0.0,
        },
        0.0,
        SUPPLY,
    );
    kin.rate = PoseRate {
        vx: 0.0,
        vy: -1e-3,
        wx: 0.0,
        wy: 0.0,
    };
    let mut s = Box::new(FilmState::<f64, 80, 13>::new(AMBIENT));
    let mut w = Box::new(Workspace::<f64, 80, 13>::new());
    let opts = SolveOptions::default();
    j.solve(&mut s, &mut w, &kin, &opts)
        .expect("outer film solve");
    let mut f = Box::new(FilmFluxes::new());
    j.fluxes_in(&s, &mut w, &kin, &opts.transient, &mut f)
        .expect("outer film fluxes");
    let eta = j.fluid.viscosity.at(SUPPLY);
    FlowField::of(&f, |_, _| eta)
}

/// `f` with its volume flows scaled by `s` (a nearby operating point: the next update of a
/// run-up).
fn scaled(f: &FlowField, s: f64) -> FlowField {
    let mut g = f.clone();
    for v in [
        &mut g.poiseuille_x,
        &mut g.couette_x,
        &mut g.flow_y,
        &mut g.storage,
        &mut g.channel,
    ] {
        v.iter_mut().for_each(|x| *x *= s);
    }
    g
}

/// The converged film's flows and the energy model of the seed's sizes.
fn case<const NX: usize, const NY: usize>() -> (FlowField, JournalModel) {
    let mut j = fixtures::seed_inner_film::<f64, _, NX, NY>(fixtures::two_phase())
        .expect("seed-like inner film");
    j.fluid.viscosity = Viscosity::Exponential {
        eta_ref: 0.008,
        t_ref: SUPPLY,
        beta: 0.0234,
    };
    let kin = Kinematics::steady(
        Pose {
            ex: 0.1 * CLEARANCE,
            ey: -0.5 * CLEARANCE,
            gx: 0.0,
            gy: 0.0,
        },
        OMEGA,
        SUPPLY,
    );
    let mut s = Box::new(FilmState::<f64, NX, NY>::new(AMBIENT));
    let mut w = Box::new(Workspace::<f64, NX, NY>::new());
    let opts = SolveOptions::default();
    j.solve(&mut s, &mut w, &kin, &opts).expect("film solve");
    let mut f = Box::new(FilmFluxes::new());
    j.fluxes_in(&s, &mut w, &kin, &opts.transient, &mut f)
        .expect("film fluxes");
    let eta = j.fluid.viscosity.at(SUPPLY);
    let flow = FlowField::of(&f, |_, _| eta);
    let model = JournalModel {
        nz: 10,
        oil: Oil {
            density: j.fluid.density,
            specific_heat: j.fluid.specific_heat,
            conductivity: j.fluid.conductivity,
            viscosity: j.fluid.viscosity,
        },
        supply_temperature: SUPPLY,
        carry_over: 0.8,
        radius: 9e-3,
        clearance: CLEARANCE,
        journal: Side::Shaft {
            conductivity: 45.0,
            nr: 10,
            ends: Some((380.0, 0.005)),
        },
        bore: Side::Shell {
            thickness: 0.01,
            conductivity: 50.0,
            nr: 5,
            outside: Some((370.0, 0.005)),
        },
    };
    (flow, model)
}

fn group<const NX: usize, const NY: usize>(g: &mut BenchmarkGroup<'_, WallTime>) {
    let (flow, model) = case::<NX, NY>();
    // Two iterates for the layers' viscosities: the start and the first solve.
    let start = model.start(&flow);
    let mut solver = EnergySolver::new();
    let first = model
        .solve_with(&mut solver, &flow, &start)
        .expect("energy solve")
        .temperature;
    let again = model
        .solve_with(&mut solver, &flow, &first)
        .expect("energy solve");
    eprintln!(
        "{NX}x{NY}: {} unknowns; from the start then from the first iterate: {:?}, \
         {} pattern(s), balance {:.1e}",
        start.len(),
        solver.stats(),
        solver.patterns(),
        again.ledger.rel_error()
    );
    let prev = [start, first];
    g.bench_function("cold", |b| {
        b.iter(|| {
            let mut solver = EnergySolver::new();
            model
                .solve_with(&mut solver, black_box(&flow), black_box(&prev[1]))
                .expect("energy solve")
                .ledger
        })
    });
    let mut which = 0;
    g.bench_function("warm", |b| {
        b.iter(|| {
            which ^= 1;
            model
                .solve_with(&mut solver, black_box(&flow), black_box(&prev[which]))
                .expect("energy solve")
                .ledger
        })
    });
    // A run-up's updates: the flows alternately scaled by 1 + 1e-3, each solve from the
    // last one's temperatures.
    let flows = [flow.clone(), scaled(&flow, 1.0 + 1e-3)];
    for (name, reuse) in [("sequence_fresh", false), ("sequence_reused", true)] {
        let mut solver = EnergySolver::new();
        solver.set_reuse(reuse);
        let mut t = prev[1].clone();
        let mut k = 0;
        g.bench_function(name, |b| {
            b.iter(|| {
                k += 1;
                let e = model
                    .solve_with(&mut solver, black_box(&flows[k % 2]), black_box(&t))
                    .expect("energy solve");
                t = e.temperature;
                e.ledger
            })
        });
        eprintln!(
            "{NX}x{NY} {name}: {k} solves, {} preconditioner(s) factored, last {:?}",
            solver.factorisations(),
            solver.stats()
        );
    }
}

fn energy_ring_80x13_nz10(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("energy_ring_80x13_nz10");
    g.sample_size(10);
    let (fi, journal) = case::<80, 13>();
    let fo = outer_flow();
    let model = RingModel {
        nz: 10,
        oil: journal.oil,
        supply_temperature: SUPPLY,
        carry_over: 0.8,
        inner: (9e-3, CLEARANCE),
        outer: (0.030, 70e-6),
        spinning: false,
        solids: Some(RingSolids {
            shaft: (45.0, 10, Some((380.0, 0.005))),
            ring: (100.0, 7),
            housing: (0.01, 50.0, 5, Some((370.0, 0.005))),
        }),
    };
    let start = model.start(&fi, &fo);
    let mut solver = EnergySolver::new();
    let first = model
        .solve_with(&mut solver, &fi, &fo, &start)
        .expect("ring energy solve")
        .inner
        .temperature;
    let first_stats = solver.stats();
    let again = model
        .solve_with(&mut solver, &fi, &fo, &first)
        .expect("ring energy solve");
    eprintln!(
        "ring 80x13: {} unknowns; from the start {first_stats:?}, from the first iterate {:?}, \
         {} pattern(s), balance {:.1e}",
        start.len(),
        solver.stats(),
        solver.patterns(),
        again.ledger.rel_error()
    );
    let prev = [start, first];
    let mut which = 0;
    g.bench_function("warm", |b| {
        b.iter(|| {
            which ^= 1;
            model
                .solve_with(
                    &mut solver,
                    black_box(&fi),
                    black_box(&fo),
                    black_box(&prev[which]),
                )
                .expect("ring energy solve")
                .ledger
        })
    });
    // A run-up's updates: the flows alternately scaled by 1 + 1e-3, each solve from the
    // last one's temperatures.
    let fis = [fi.clone(), scaled(&fi, 1.0 + 1e-3)];
    let fos = [fo.clone(), scaled(&fo, 1.0 + 1e-3)];
    for (name, reuse) in [("sequence_fresh", false), ("sequence_reused", true)] {
        let mut solver = EnergySolver::new();
        solver.set_reuse(reuse);
        let mut t = prev[1].clone();
        let mut k = 0;
        g.bench_function(name, |b| {
            b.iter(|| {
                k += 1;
                let e = model
                    .solve_with(
                        &mut solver,
                        black_box(&fis[k % 2]),
                        black_box(&fos[k % 2]),
                        black_box(&t),
                    )
                    .expect("ring energy solve");
                t = e.inner.temperature;
                e.ledger
            })
        });
        eprintln!(
            "ring 80x13 {name}: {k} solves, {} preconditioner(s) factored, last {:?}",
            solver.factorisations(),
            solver.stats()
        );
    }
    g.finish();
}

fn energy_80x13_nz10(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("energy_80x13_nz10");
    g.sample_size(20);
    group::<80, 13>(&mut g);
    g.finish();
}

fn energy_160x13_nz10(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("energy_160x13_nz10");
    g.sample_size(10);
    group::<160, 13>(&mut g);
    g.finish();
}

criterion_group!(
    benches,
    energy_80x13_nz10,
    energy_160x13_nz10,
    energy_ring_80x13_nz10
);
criterion_main!(benches);
