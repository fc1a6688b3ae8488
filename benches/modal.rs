//! Modal analysis cost: assembly of a 50-node rotor plus the damped eigen-solution at 100
//! speeds (Campbell diagram), with the default Craig-Bampton reduction and unreduced.
//!
//! `cargo bench --bench modal`; the `modal_ci` group is short enough for CI.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use whirl::sim::rotor::{
    Disk, LinearBearing, Material, ModalOptions, NodeId, RAD_PER_S_PER_RPM, Reduction, Rotor,
    ShaftElement, campbell,
};

const NODES: usize = 50;
const SPEEDS: usize = 100;

/// A 0.49 m stepped steel rotor with 49 elements, three disks and two bearings.
fn rotor() -> Rotor {
    let steel = Material::steel();
    let shaft: Vec<ShaftElement> = (0..NODES - 1)
        .map(|i| {
            let d = if (10..40).contains(&i) { 0.045 } else { 0.035 };
            ShaftElement::cylinder(0.01, 0.0, d, &steel)
        })
        .collect();
    let disks = vec![
        Disk::new(NodeId(3), 2.8, 0.0095, 0.0062),
        Disk::new(NodeId(25), 1.0, 0.002, 0.0012),
        Disk::new(NodeId(46), 9.5, 0.042, 0.025),
    ];
    let bearings = vec![
        LinearBearing::isotropic(NodeId(12), 5e6, 1.5e3),
        LinearBearing::isotropic(NodeId(38), 5e6, 1.5e3),
    ];
    Rotor::new(shaft, disks, bearings, vec![]).unwrap()
}

fn speeds() -> Vec<f64> {
    (0..SPEEDS)
        .map(|i| i as f64 * 400.0 * RAD_PER_S_PER_RPM)
        .collect()
}

fn assemble_and_solve(options: &ModalOptions) -> usize {
    let r = rotor();
    let c = campbell(&r, &speeds(), options).unwrap();
    c.results.iter().map(|m| m.modes.len()).sum()
}

fn bench(c: &mut Criterion) {
    let default = ModalOptions::new(8);
    let full = ModalOptions {
        modes: 8,
        reduction: Reduction::Full,
    };
    for (name, opts) in [("craig_bampton", &default), ("full", &full)] {
        let t = Instant::now();
        black_box(assemble_and_solve(opts));
        eprintln!(
            "modal/{name}: {NODES} nodes x {SPEEDS} speeds in {:.3} s (single run)",
            t.elapsed().as_secs_f64()
        );
    }
    let mut g = c.benchmark_group("modal_ci");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_secs(2));
    g.bench_function("assembly_50_nodes", |b| b.iter(|| black_box(rotor())));
    g.bench_function("campbell_50_nodes_100_speeds", |b| {
        b.iter(|| black_box(assemble_and_solve(&default)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
