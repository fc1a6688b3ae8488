//! The 3-D thermal model against closed forms, conservation and grid convergence.

use super::sparse::Assembly;
use super::*;
use whirl_kernel::fixtures::{self, AMBIENT};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Edges, FilmState, Fluid, Grid, Grooved, HalfSommerfeld,
    Journal, Kinematics, PlainBore, Pose, PoseRate, SolveOptions, Workspace,
};
use whirl_kernel::{FilmFluxes, NodeKind};

const OMEGA: f64 = 6000.0 / 60.0 * std::f64::consts::TAU;
const RADIUS: f64 = 0.025;
const WIDTH: f64 = 0.025;
const CLEARANCE: f64 = 50e-6;
const ETA: f64 = 0.02;
const SUPPLY: f64 = 323.15;

fn oil() -> Fluid<f64> {
    Fluid {
        density: 850.0,
        specific_heat: 2000.0,
        conductivity: 0.13,
        viscosity: Viscosity::Constant(ETA),
    }
}

fn host_oil(f: &Fluid<f64>) -> Oil {
    Oil {
        density: f.density,
        specific_heat: f.specific_heat,
        conductivity: f.conductivity,
        viscosity: f.viscosity,
    }
}

/// The flows of `j` converged at `kin` (quasi-static).
fn flows<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    kin: &Kinematics<f64>,
) -> FlowField {
    solved(j, kin).0
}

/// The flows of `j` converged at `kin` and the film's own dissipation, W
/// ([`whirl_kernel::FilmOutput::dissipation`]).
fn solved<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    kin: &Kinematics<f64>,
) -> (FlowField, f64) {
    let mut s = Box::new(FilmState::<f64, NX, NY>::new(AMBIENT));
    let mut w = Box::new(Workspace::<f64, NX, NY>::new());
    let opts = SolveOptions::default();
    let out = j.solve(&mut s, &mut w, kin, &opts).unwrap();
    let mut f = Box::new(FilmFluxes::new());
    j.fluxes_in(&s, &mut w, kin, &opts.transient, &mut f)
        .unwrap();
    let eta = j.fluid.viscosity.at(kin.temperature);
    (FlowField::of(&f, |_, _| eta), out.dissipation)
}

/// The observed orders of `errors` on grids refined by 2 each lie in `range` (printed).
fn assert_orders(errors: &[f64], range: std::ops::RangeInclusive<f64>) {
    println!("errors {errors:.3?}");
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("observed order {order:.3}");
        assert!(range.contains(&order), "order {order} from {errors:?}");
    }
}

fn centred() -> Kinematics<f64> {
    Kinematics::steady(Pose::default(), OMEGA, SUPPLY)
}

fn model(nz: usize, journal: Side, bore: Side, carry_over: f64) -> JournalModel {
    JournalModel {
        nz,
        oil: host_oil(&oil()),
        supply_temperature: SUPPLY,
        carry_over,
        radius: RADIUS,
        clearance: CLEARANCE,
        journal,
        bore,
    }
}

/// The centred journal of the Couette tests with one 15° axial groove (full length, 0.2 mm
/// deep) held at the ambient supply pressure, half-Sommerfeld, oil `fluid`: its flows at
/// the supply temperature.
fn groove_couette_flow<const NX: usize, const NY: usize>(fluid: Fluid<f64>) -> FlowField {
    let grooves = [AxialGroove {
        centre: 0.0,
        span: 15f64.to_radians(),
        length: WIDTH,
        depth: 2e-4,
    }];
    let gap = Grooved {
        bore: PlainBore::new(CLEARANCE).unwrap(),
        grooves: &grooves,
    };
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: AMBIENT,
        edges: Edges::Ambient,
    };
    let j = Journal::<f64, _, NX, NY>::new(
        Grid::new(RADIUS, WIDTH).unwrap(),
        &gap,
        HalfSommerfeld,
        fluid,
        boundary,
    )
    .unwrap();
    flows(&j, &centred())
}

/// The groove's own balance in [`groove_couette_flow`]'s film: the Couette shear released in
/// its nodes at `ETA` (W) and the Couette flow leaving it (m³/s). A groove node and the edge
/// strips beside it (the half cells the groove's columns own) count; a strip carries its
/// share of its row's flow.
fn groove_balance(flow: &FlowField) -> (f64, f64) {
    let (nx, ny) = (flow.nx, flow.ny);
    let u = OMEGA * RADIUS;
    let owner = |n: usize| match n % ny {
        0 => n + 1,
        j if j + 1 == ny => n - 1,
        _ => n,
    };
    let in_groove = |n: usize| flow.kind[owner(n)] == NodeKind::Supply;
    let (mut d_g, mut q_g) = (0.0, 0.0);
    for n in 0..nx * ny {
        if in_groove(n) {
            d_g += ETA * u * u / flow.gap[n] * flow.area[n];
            let east = ((n / ny + 1) % nx) * ny + n % ny;
            if !in_groove(east) {
                let o = owner(n);
                q_g += flow.couette_x[o] * flow.area[n] / flow.area[o];
            }
        }
    }
    (d_g, q_g)
}

/// The adiabatic Couette limit: a centred journal with one axial groove held at the
/// (ambient) supply pressure carries the pure Couette flow `U h/2` per unit width around
/// from the groove, and with adiabatic walls and no carry-over each row's bulk
/// (flow-weighted) temperature rises by the shear's `η U²/h` per unit area over that flow:
/// `T_b(x) = T_g + 2 η U x/(ρ c_p h²)` at `x` downstream of the groove's edge, `T_g` the
/// groove's mixed temperature (fresh oil plus the groove's own shear over its outflow).
/// The finite volumes' upwind balance is exact for it at any grid and any number of layers
/// (the cross-gap distribution is not: the layers' share of the flow and of the heat
/// differ): rounding only.
#[test]
fn adiabatic_couette_bulk_temperature_rises_linearly() {
    const RTOL: f64 = 1e-9;
    let flow = groove_couette_flow::<48, 10>(oil());
    let mut m = model(6, Side::Adiabatic, Side::Adiabatic, 0.0);
    // The closed form leaves out conduction along the film (here ~1e-8 of the rise, at the
    // ends of the land where the linear profile stops); the bulk temperature does not
    // depend on the conduction across the gap.
    m.oil.conductivity = 1e-12;
    let e = m.solve(&flow, &m.start(&flow)).unwrap();
    let (nx, ny) = (48, 10);
    let rc = 850.0 * 2000.0;
    let u = OMEGA * RADIUS;
    // The groove's mixed temperature from its own balance.
    let (d_g, q_g) = groove_balance(&flow);
    let t_g = SUPPLY + d_g / (rc * q_g);
    let g = e.cells.grooves[0];
    assert!(
        (e.temperature[g] - t_g).abs() < RTOL * (t_g - SUPPLY),
        "groove {} vs {t_g}",
        e.temperature[g]
    );
    let dx = flow.dx[0];
    let slope = 2.0 * ETA * u / (rc * CLEARANCE * CLEARANCE);
    let mut checked = 0;
    let mut sc = vec![0.0; 6];
    super::profile::Profile::new(&[ETA; 6]).couette_shares(u, 0.0, &mut sc);
    for jj in 1..ny - 1 {
        // Land columns from the groove's downstream edge.
        let first = (0..nx)
            .find(|&i| {
                flow.kind[i * ny + jj] == NodeKind::Supply
                    && flow.kind[((i + 1) % nx) * ny + jj] != NodeKind::Supply
            })
            .unwrap();
        let mut count = 0;
        let mut i = (first + 1) % nx;
        while flow.kind[i * ny + jj] != NodeKind::Supply {
            count += 1;
            let n = i * ny + jj;
            let bulk: f64 = (0..6).map(|k| sc[k] * e.cell(n, k)).sum();
            let want = t_g + slope * count as f64 * dx;
            assert!(
                (bulk - want).abs() < RTOL * (want - SUPPLY),
                "row {jj}, column {i}: {bulk} vs {want}"
            );
            checked += 1;
            i = (i + 1) % nx;
        }
    }
    assert!(checked > 300, "{checked}");
    assert!(e.ledger.rel_error() < RTOL, "{:?}", e.ledger);
}

/// Couette flow between two walls at one temperature: far from any inlet the heat of the
/// shear `η (U/h)²` per unit volume is conducted to both walls, `T = T_w + η U²/(2λ) ζ(1−ζ)`
/// (max `η U²/(8λ)` mid-gap). The cell-centred volumes with half-cell wall distances
/// converge to it at second order in the layers: observed order from 4, 8, 16, 32 layers.
#[test]
fn couette_between_isothermal_walls_converges_at_second_order_across_the_gap() {
    /// Observed order of a second-order scheme, from errors of a grid ratio of 2.
    const ORDER_MIN: f64 = 1.9;
    const ORDER_MAX: f64 = 2.1;
    let j = fixtures::plain_journal_with::<f64, _, 32, 8>(RADIUS, WIDTH, CLEARANCE, HalfSommerfeld)
        .unwrap();
    let mut j = j;
    j.fluid = oil();
    let flow = flows(&j, &centred());
    let tw = 340.0;
    let u = OMEGA * RADIUS;
    let lam = 0.13;
    let mut errors = Vec::new();
    for nz in [4, 8, 16, 32] {
        let m = model(nz, Side::Fixed(tw), Side::Fixed(tw), 0.0);
        let e = m.solve(&flow, &m.start(&flow)).unwrap();
        let n = 5 * 8 + 4;
        let mut err: f64 = 0.0;
        for k in 0..nz {
            let z = (k as f64 + 0.5) / nz as f64;
            let want = tw + ETA * u * u / (2.0 * lam) * z * (1.0 - z);
            err = err.max((e.cell(n, k) - want).abs());
        }
        errors.push(err);
        assert!(e.ledger.rel_error() < 1e-9, "{:?}", e.ledger);
    }
    assert_orders(&errors, ORDER_MIN..=ORDER_MAX);
}

/// Conduction alone through a cylindrical wall (a shell between fixed inner and outer
/// temperatures): `Q = 2π λ L ΔT / ln(r_o/r_i)`, approached at second order in the cells
/// through the wall.
#[test]
fn shell_conduction_converges_to_the_logarithmic_law() {
    /// Observed 1.90, 1.97, 1.99 from 2-4, 4-8, 8-16 cells: the coarsest pair is not yet
    /// asymptotic (the wall is 1.5 times its inner radius thick).
    const ORDER_MIN: f64 = 1.85;
    const ORDER_MAX: f64 = 2.1;
    let (ri, ro, lam, l): (f64, f64, f64, f64) = (0.02, 0.05, 50.0, 0.03);
    let (t1, t2) = (400.0, 300.0);
    let exact = std::f64::consts::TAU * lam * l * (t1 - t2) / (ro / ri).ln();
    let mut errors = Vec::new();
    for nr in [2, 4, 8, 16] {
        let s = Shell {
            inner: ri,
            outer: ro,
            conductivity: lam,
            nt: 6,
            nr,
            rows: vec![l / 3.0; 3],
            outside: Some((t2, 0.0)),
            offset: 0,
        };
        let mut sys = Assembly::new(s.len());
        s.assemble(&mut sys);
        let dth = std::f64::consts::TAU / 6.0;
        let dr = (ro - ri) / nr as f64;
        for it in 0..6 {
            for jj in 0..3 {
                sys.fixed_link(
                    s.cell(it, jj, 0),
                    t1,
                    lam * ri * dth * (l / 3.0) / (0.5 * dr),
                );
            }
        }
        let t = sys.solve().unwrap();
        let ledger = sys.audit(&t);
        // Heat in at the inner face (negative: it enters) equals heat out at the outer.
        let q = ledger.fixed;
        assert!(q.abs() < 1e-9 * exact, "net {q}");
        let mut q_in = 0.0;
        for it in 0..6 {
            for jj in 0..3 {
                q_in += lam * ri * dth * (l / 3.0) / (0.5 * dr) * (t1 - t[s.cell(it, jj, 0)]);
            }
        }
        errors.push((q_in - exact).abs() / exact);
    }
    assert_orders(&errors, ORDER_MIN..=ORDER_MAX);
}

/// The discrete energy balance of a film as the run-up meets it: the seed's three-lobe
/// inner film (grooves at 3 bar, free-draining edges), two-phase, loaded and squeezing
/// (storage), a viscosity falling with temperature, carry-over, the shaft with its ends
/// held and a bushing with its outside held: the heat released equals the heat carried
/// away by the oil (edges, grooves, storage) plus the heat through the held boundaries,
/// to the direct solve's rounding (the acceptance's 1e-9).
#[test]
fn conjugate_film_conserves_energy() {
    const RTOL: f64 = 1e-9;
    let mut j = fixtures::seed_inner_film::<f64, _, 48, 10>(fixtures::two_phase()).unwrap();
    j.fluid.viscosity = Viscosity::Exponential {
        eta_ref: 0.008,
        t_ref: 363.15,
        beta: 0.0234,
    };
    let c = 30e-6;
    let mut kin = Kinematics::steady(
        Pose {
            ex: 0.1 * c,
            ey: -0.5 * c,
            gx: 0.0,
            gy: 0.0,
        },
        OMEGA * 10.0,
        363.15,
    );
    kin.rate = PoseRate {
        vx: 0.0,
        vy: -0.01,
        wx: 0.0,
        wy: 0.0,
    };
    let (flow, film_dissipation) = solved(&j, &kin);
    assert!(flow.storage.iter().any(|s| s.abs() > 0.0));
    let mut m = model(
        10,
        Side::Shaft {
            conductivity: 45.0,
            nr: 6,
            ends: Some((380.0, 0.01)),
        },
        Side::Shell {
            thickness: 5e-3,
            conductivity: 100.0,
            nr: 4,
            outside: Some((370.0, 0.002)),
        },
        0.8,
    );
    m.oil = host_oil(&j.fluid);
    m.supply_temperature = 363.15;
    m.radius = 9e-3;
    m.clearance = c;
    let mut prev = m.start(&flow);
    for _ in 0..3 {
        let e = m.solve(&flow, &prev).unwrap();
        let l = e.ledger;
        assert!(l.rel_error() < RTOL, "{l:?}");
        assert!(
            (l.sources - film_dissipation).abs() < 1e-12 * l.sources,
            "released {} vs the film's {film_dissipation}",
            l.sources
        );
        assert!(
            l.fixed.abs() > 1e-3 * l.sources,
            "the solids take heat: {l:?}"
        );
        prev = e.temperature;
    }
}

/// The run-up's update (`JournalModel::solve_released`): the film ran at a uniform `T₀`, and
/// each cell's heat follows its own viscosity, `q η(T)/η(T₀)`. In the adiabatic Couette film
/// of [`adiabatic_couette_bulk_temperature_rises_linearly`] (one layer, no conduction) the
/// bulk then obeys `dT/dx = s₀ η(T)/η₀`, `s₀ = 2 η₀ U/(ρ c_p h²)`, whose solution for the
/// exponential law `η = η₀ e^{−β (T − T₀)}` is `T(x) = T₀ + ln(e^{β (T_g − T₀)} + β s₀ x)/β`
/// from the groove's mixed temperature `T_g` (itself the root of its balance with its heat
/// following its viscosity, solved here by Newton). With `β ΔT ≈ 1.2` (2.3 for the isoviscous rise; where a lagged
/// dissipation overshoots) the linearised source's iteration converges (each change at most
/// a tenth of the last: superlinear), the groove matches its root to rounding, and the
/// upwind volumes (implicit in x) converge to the closed form at first order.
#[test]
fn released_dissipation_follows_the_viscosity_to_the_closed_form() {
    /// Oil temperature coefficient, 1/K: β times the isoviscous 23 K rise is 2.3.
    const BETA: f64 = 0.1;
    /// The groove's root is exact in the discrete system: rounding of the iteration.
    const GROOVE_RTOL: f64 = 1e-9;
    /// The iteration stops below this change, K.
    const NEWTON_TOL: f64 = 1e-10;
    fn errors<const NX: usize>() -> f64 {
        let mut fluid = oil();
        fluid.viscosity = Viscosity::Exponential {
            eta_ref: ETA,
            t_ref: SUPPLY,
            beta: BETA,
        };
        let flow = groove_couette_flow::<NX, 6>(fluid);
        let ny = 6;
        let mut m = model(1, Side::Adiabatic, Side::Adiabatic, 0.0);
        m.oil = host_oil(&fluid);
        m.oil.conductivity = 1e-12;
        let start = m.start(&flow);
        let mut solver = EnergySolver::new();
        let mut t = start.clone();
        let mut changes = Vec::new();
        for _ in 0..20 {
            let e = m
                .solve_released(&mut solver, &flow, &t, Some(&start))
                .unwrap();
            let change = e
                .temperature
                .iter()
                .zip(&t)
                .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
            changes.push(change);
            t = e.temperature;
            assert!(e.ledger.rel_error() < 1e-9, "{:?}", e.ledger);
            if change < NEWTON_TOL {
                break;
            }
        }
        println!("{NX}: changes {changes:?}");
        assert!(*changes.last().unwrap() < NEWTON_TOL, "{changes:?}");
        for w in changes.windows(2).skip(1) {
            assert!(w[1] < 0.1 * w[0], "not superlinear: {changes:?}");
        }
        let e = m
            .solve_released(&mut solver, &flow, &t, Some(&start))
            .unwrap();
        let rc = 850.0 * 2000.0;
        let u = OMEGA * RADIUS;
        let (d_g, q_g) = groove_balance(&flow);
        let eta = |t: f64| (-BETA * (t - SUPPLY)).exp();
        // rc q_g (T − T_s) = d_g η(T)/η₀, by Newton.
        let mut t_g = SUPPLY;
        for _ in 0..50 {
            let f = rc * q_g * (t_g - SUPPLY) - d_g * eta(t_g);
            t_g -= f / (rc * q_g + BETA * d_g * eta(t_g));
        }
        let groove = e.temperature[e.cells.grooves[0]];
        assert!(
            (groove - t_g).abs() < GROOVE_RTOL * (t_g - SUPPLY),
            "groove {groove} vs {t_g}"
        );
        let s0 = 2.0 * ETA * u / (rc * CLEARANCE * CLEARANCE);
        let exact = |x: f64| SUPPLY + ((BETA * (t_g - SUPPLY)).exp() + BETA * s0 * x).ln() / BETA;
        let dx = flow.dx[0];
        let jj = ny / 2;
        let first = (0..NX)
            .find(|&i| {
                flow.kind[i * ny + jj] == NodeKind::Supply
                    && flow.kind[((i + 1) % NX) * ny + jj] != NodeKind::Supply
            })
            .unwrap();
        let (mut worst, mut count, mut i) = (0.0f64, 0, (first + 1) % NX);
        while flow.kind[i * ny + jj] != NodeKind::Supply {
            count += 1;
            let x = count as f64 * dx;
            worst = worst.max((e.cell(i * ny + jj, 0) - exact(x)).abs());
            i = (i + 1) % NX;
        }
        let rise = exact(count as f64 * dx) - SUPPLY;
        println!(
            "{NX}: rise {rise:.2} K, beta rise {:.2}, worst {worst:.3e} K",
            BETA * rise
        );
        assert!(BETA * rise > 1.0, "{rise}");
        worst
    }
    assert_orders(
        &[errors::<48>(), errors::<96>(), errors::<192>()],
        0.9..=1.1,
    );
}

// ---- Thrust faces: one pad pitch of the polar film between the runner and the pads. ----

const PAD_INNER: f64 = 0.008;
const PAD_OUTER: f64 = 0.016;
const PAD_GAP: f64 = 30e-6;
const PADS: u8 = 8;

/// A face of 8 pads with grooves `groove_deg` wide (0.2 mm deep), its land gap `PAD_GAP`,
/// taper `taper` (m over 60 % of the arc), edges and supply at `supply` (Pa), and `cav`.
fn thrust_face<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    groove_deg: f64,
    cav: C,
    fluid: Fluid<f64>,
    taper: f64,
    supply: f64,
    centrifugal: bool,
) -> whirl_kernel::Thrust<f64, C, NX, NY> {
    let pads =
        whirl_kernel::ThrustPads::new(PADS, groove_deg.to_radians(), 0.6, taper, PAD_GAP, 2e-4)
            .unwrap();
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: supply,
        edges: Edges::Ambient,
    };
    whirl_kernel::Thrust::new(
        PAD_INNER,
        PAD_OUTER,
        pads,
        cav,
        fluid,
        boundary,
        centrifugal,
    )
    .unwrap()
}

/// The pads' mean flow field at `kin` (as the host's thrust film gives it) and the face's
/// dissipation over its pads, W.
fn thrust_flows<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    t: &whirl_kernel::Thrust<f64, C, NX, NY>,
    kin: &whirl_kernel::ThrustKinematics<f64>,
) -> (FlowField, f64) {
    let n = t.n_pads();
    let mut states = vec![FilmState::<f64, NX, NY>::new(AMBIENT); n];
    let mut w = Box::new(Workspace::<f64, NX, NY>::new());
    let opts = SolveOptions::default();
    let out = t.solve(&mut states, &mut w, kin, &opts).unwrap();
    let eta = t.film().fluid.viscosity.at(kin.temperature);
    let mut f = Box::new(FilmFluxes::new());
    let mut mean: Option<FlowField> = None;
    for (k, s) in states.iter().enumerate() {
        t.pad_fluxes_in(k, s, &mut w, kin, &opts.transient, &mut f)
            .unwrap();
        let pad = FlowField::of(&f, |_, _| eta);
        mean.get_or_insert_with(|| pad.zeroed())
            .add_scaled(&pad, 1.0 / n as f64)
            .unwrap();
    }
    (mean.unwrap(), out.dissipation)
}

/// The adiabatic Couette limit of a thrust face: flat pads parallel to the runner with the
/// grooves at the ambient pressure carry no pressure flow, only the Couette flow
/// `u h/2` (per unit radial width) of the runner's `u = ω r`, so with adiabatic walls and
/// no carry-over each row's bulk (flow-weighted) temperature rises from the groove's mixed
/// temperature by `2 η u x/(ρ c_p h²)` at `x = r θ` past the groove's edge: a rise that grows
/// as `r²` across the pad (the polar film's metric and speeds). The rim rows' half strips
/// move with the rows beside them (the model's edge strips), so those two rows rise by the
/// pair's shear over the pair's flow, `Σ η u² A/h / (ρ c_p Σ u h w/2)` per column (`A`, `w`
/// each row's cell area and radial width). Exact for the upwind volumes at any grid (as
/// the journal's): rounding only.
#[test]
fn adiabatic_couette_thrust_pad_bulk_temperature_rises_with_radius_squared() {
    const RTOL: f64 = 1e-9;
    const NZ: usize = 6;
    let (nx, ny) = (30, 12);
    // 9° = 6 cells of the 45° pitch: the groove's edges on faces (the nodes sit at half
    // cells from the groove's centre), as the journal's Couette test has them, so each land
    // node is whole cells downstream of the edge.
    let t = thrust_face::<_, 30, 12>(9.0, HalfSommerfeld, oil(), 0.0, AMBIENT, false);
    let kin = whirl_kernel::ThrustKinematics::steady(0.0, OMEGA, SUPPLY);
    let (flow, _) = thrust_flows(&t, &kin);
    let mut m = model(NZ, Side::Adiabatic, Side::Adiabatic, 0.0);
    m.oil.conductivity = 1e-12;
    let e = m.solve(&flow, &m.start(&flow)).unwrap();
    assert!(e.ledger.rel_error() < RTOL, "{:?}", e.ledger);
    let rc = 850.0 * 2000.0;
    let t_g = e.temperature[e.cells.grooves[0]];
    assert!(t_g > SUPPLY, "the groove's own shear warms its oil");
    let width = flow.row_widths();
    // Closed-form rise per column of row `jj` with the rows `merged` into it.
    let rise = |merged: &[usize]| {
        let (mut heat, mut q) = (0.0, 0.0);
        for &j in merged {
            let r = t.radius(j);
            let u = OMEGA * r;
            let dx = r * std::f64::consts::TAU / f64::from(PADS) / nx as f64;
            heat += ETA * u * u / PAD_GAP * dx * width[j];
            q += u * PAD_GAP / 2.0 * width[j];
        }
        heat / (rc * q)
    };
    let mut sc = vec![0.0; NZ];
    let mut checked = 0;
    let mut trailing = Vec::new();
    for jj in 1..ny - 1 {
        let r = t.radius(jj);
        let u = OMEGA * r;
        assert!((flow.journal_speed[jj] - u).abs() < 1e-12 * u);
        super::profile::Profile::new(&[ETA; NZ]).couette_shares(u, 0.0, &mut sc);
        let per_column = match jj {
            1 => rise(&[0, 1]),
            j if j == ny - 2 => rise(&[j, j + 1]),
            j => rise(&[j]),
        };
        let first = (0..nx)
            .find(|&i| {
                flow.kind[i * ny + jj] == NodeKind::Supply
                    && flow.kind[((i + 1) % nx) * ny + jj] != NodeKind::Supply
            })
            .unwrap();
        let mut count = 0;
        let mut i = (first + 1) % nx;
        let mut last = 0.0;
        while flow.kind[i * ny + jj] != NodeKind::Supply {
            count += 1;
            let n = i * ny + jj;
            let bulk: f64 = (0..NZ).map(|k| sc[k] * e.cell(n, k)).sum();
            let want = t_g + per_column * count as f64;
            assert!(
                (bulk - want).abs() < RTOL * (want - SUPPLY),
                "row {jj}, column {i}: {bulk} vs {want}"
            );
            last = bulk - t_g;
            checked += 1;
            i = (i + 1) % nx;
        }
        if (2..ny - 2).contains(&jj) {
            trailing.push((r, last));
        }
    }
    assert!(checked > 200, "{checked}");
    // The interior rows' trailing rise over r² is one constant across the pad.
    let k0 = trailing[0].1 / trailing[0].0.powi(2);
    for (r, rise) in &trailing {
        assert!((rise / (r * r) - k0).abs() < RTOL * k0, "{r}: {rise}");
    }
}

/// Conduction through a plate: with its film side held at `T₁` and its back at `T₂` the
/// heat through the pads' ring (3-D, `nt` = the film's columns) and through the spinning
/// runner (one cell around a row) is `λ A (T₁ − T₂)/t` with `A` one pitch's sector
/// `θ_p (r_o² − r_i²)/2`: the film's rows (half rows at the rims, arcs `r_j Δθ`) integrate
/// `r dr` exactly, and the volumes are exact for the linear profile.
#[test]
fn thrust_plates_conduct_their_sector() {
    /// The sparse solve's own tolerance (measured 1.8e-11).
    const RTOL: f64 = 1e-9;
    let t = thrust_face::<_, 15, 8>(10.0, HalfSommerfeld, oil(), 2e-5, 3e5, false);
    let kin = whirl_kernel::ThrustKinematics::steady(0.0, OMEGA, SUPPLY);
    let (flow, _) = thrust_flows(&t, &kin);
    let (lam, thick, t1, t2) = (40.0, 4e-3, 380.0, 330.0);
    let pitch = std::f64::consts::TAU / f64::from(PADS);
    let exact = lam * pitch * 0.5 * (PAD_OUTER.powi(2) - PAD_INNER.powi(2)) * (t1 - t2) / thick;
    for nt in [1, flow.nx] {
        let p = Plate {
            thickness: thick,
            conductivity: lam,
            nt,
            nx: flow.nx,
            nz: 5,
            arcs: flow.dx.clone(),
            rows: flow.row_widths(),
            back: Some((t2, 0.0)),
            offset: 0,
        };
        let mut sys = Assembly::new(p.len());
        p.assemble(&mut sys);
        let g = |j: usize| {
            let cols = flow.nx as f64 / nt as f64;
            lam * cols * p.arcs[j] * p.rows[j] / (0.5 * thick / 5.0)
        };
        for it in 0..nt {
            for j in 0..flow.ny {
                sys.fixed_link(p.cell(it, j, 0), t1, g(j));
            }
        }
        let temp = sys.solve().unwrap();
        let mut q = 0.0;
        for it in 0..nt {
            for j in 0..flow.ny {
                q += g(j) * (t1 - temp[p.cell(it, j, 0)]);
            }
        }
        assert!((q - exact).abs() < RTOL * exact, "nt {nt}: {q} vs {exact}");
        assert!((p.surface_mean(&temp) - (t1 - 0.1 * (t1 - t2))).abs() < 1e-9);
    }
}

/// The discrete energy balance of a thrust face as `whirl thrust` meets it: tapered pads,
/// grooves at 3 bar, two-phase with free-draining rims, the runner tilted and squeezing
/// (each pad's flow differs, so their mean is the pitch's), the centrifugal flow, a
/// viscosity falling with temperature, carry-over, the runner and the pads' ring with
/// their backs held: the heat released equals the heat the oil carries away plus the heat
/// through the backs to the direct solve's rounding, and the heat released is the face's
/// dissipation per pad.
#[test]
fn conjugate_thrust_face_conserves_energy() {
    const RTOL: f64 = 1e-9;
    let mut fluid = oil();
    fluid.viscosity = Viscosity::Exponential {
        eta_ref: 0.008,
        t_ref: 363.15,
        beta: 0.0234,
    };
    let t = thrust_face::<_, 30, 12>(10.0, fixtures::two_phase(), fluid, 2.5e-5, 3e5, true);
    let mut kin = whirl_kernel::ThrustKinematics::steady(0.0, OMEGA * 8.0, 363.15);
    kin.tilt = [2e-4, -1e-4];
    kin.axial_rate = -2e-3;
    let (flow, dissipation) = thrust_flows(&t, &kin);
    let mut m = model(
        8,
        Side::Plate {
            thickness: 6e-3,
            conductivity: 45.0,
            nz: 5,
            spins: true,
            back: Some((375.0, 5e-3)),
        },
        Side::Plate {
            thickness: 8e-3,
            conductivity: 50.0,
            nz: 4,
            spins: false,
            back: Some((365.0, 5e-3)),
        },
        0.8,
    );
    m.oil = host_oil(&fluid);
    m.supply_temperature = 353.15;
    let mut prev = m.start(&flow);
    for _ in 0..3 {
        let e = m.solve(&flow, &prev).unwrap();
        let l = e.ledger;
        assert!(l.rel_error() < RTOL, "{l:?}");
        let per_pad = dissipation / f64::from(PADS);
        assert!(
            (l.sources - per_pad).abs() < 1e-12 * per_pad,
            "released {} vs the face's {per_pad} per pad",
            l.sources
        );
        assert!(
            l.fixed.abs() > 1e-3 * l.sources,
            "the backs take heat: {l:?}"
        );
        assert!(e.journal_plate.is_some() && e.bore_plate.is_some());
        prev = e.temperature;
    }
}
