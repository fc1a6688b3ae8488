//! The lumped thermal state of `whirl bearing` and `whirl thrust` cases (`[thermal] model =
//! "lumped"`): energy balances, the isoviscous limit, a floating ring's network, the hot
//! clearance against the hand formula (S 32 with two temperatures). The kernel's closed forms
//! are tested against hand calculations in `kernel/src/thermal.rs` and
//! `tests/kernel/thermal.rs`.
//!
//! Measured values are printed (`cargo test -p whirl-sim --test host thermal -- --nocapture`).

use crate::support::edited_example;
use whirl_sim::bearing::{self, BearingCase, BearingResult};
use whirl_sim::config::ThrustCase;
use whirl_sim::ring;

/// The acceptance bound of every thermal solve's energy balance: heat to oil + heat to
/// solids = dissipation to 1e-6 of the dissipation.
const ENERGY_RTOL: f64 = 1e-6;

/// The example journal (examples/bearing.toml) with the JFO model (its film does not read
/// the temperature but through the viscosity), an exponential viscosity law of coefficient
/// `beta` (1/K) anchored at the supply temperature, and `thermal` appended.
fn journal(beta: f64, thermal: &str) -> BearingResult {
    let mut text = edited_example(
        "bearing.toml",
        &[
            (
                "viscosity = 0.02 ",
                &format!("exponential = {{ eta_ref = 0.02, t_ref = 323.15, beta = {beta} }} "),
            ),
            ("model = \"two-phase\"", "model = \"jfo\""),
        ],
    );
    text.push_str(thermal);
    let case = BearingCase::from_toml(&text).unwrap();
    bearing::run(&case).unwrap()
}

const LUMPED: &str = "\n[thermal]\nmodel = \"lumped\"\n";

/// The isoviscous limit: with β = 0 the lumped film heats but its viscosity, and so its
/// equilibrium, is the isothermal film's; as β → 0 the temperature rise tends to the β = 0
/// rise linearly (a smooth fixed point), and the hotter film runs more eccentric.
#[test]
fn lumped_journal_tends_to_the_isoviscous_limit() {
    let iso = journal(0.0, "");
    let flat = journal(0.0, LUMPED);
    println!(
        "beta 0: isothermal eps {:.6}, lumped eps {:.6}, rise {:.4} K, dissipation {:.3} W",
        iso.film.eccentricity_ratio,
        flat.film.eccentricity_ratio,
        flat.thermal.mean_temperature_K - 323.15,
        flat.thermal.dissipation_W
    );
    assert!((flat.film.eccentricity_ratio - iso.film.eccentricity_ratio).abs() < 1e-9);
    assert!(flat.thermal.mean_temperature_K > 323.15 + 1.0);
    assert_eq!(iso.thermal.heat_to_oil_W, 0.0);
    let rise = |r: &BearingResult| r.thermal.mean_temperature_K - 323.15;
    let d1 = rise(&journal(1e-4, LUMPED)) - rise(&flat);
    let d2 = rise(&journal(2e-4, LUMPED)) - rise(&flat);
    println!(
        "rise change at beta 1e-4: {d1:.5e} K, at 2e-4: {d2:.5e} K, ratio {:.4}",
        d2 / d1
    );
    // Hotter oil is thinner: the rise falls with β, linearly near 0 (ratio 2 to within the
    // second-order term, a few per cent at these β ΔT ~ 1e-3).
    assert!(d1 < 0.0 && d2 < d1);
    assert!((d2 / d1 - 2.0).abs() < 0.05);
    for r in [&flat, &journal(0.03, LUMPED)] {
        let t = &r.thermal;
        assert!(t.energy_balance_rel_error < ENERGY_RTOL);
        assert!(
            (t.heat_to_oil_W + t.heat_to_solids_W - t.dissipation_W).abs()
                < ENERGY_RTOL * t.dissipation_W
        );
        assert!(t.outlet_temperature_K > t.mean_temperature_K);
        assert!(t.mean_temperature_K > t.inlet_temperature_K);
    }
    let hot = journal(0.03, LUMPED);
    assert!(hot.film.eccentricity_ratio > iso.film.eccentricity_ratio);
}

/// A journal with a fixed bore temperature below the film's gives it heat; the hot clearance
/// follows S 32 with the journal at the film's temperature (adiabatic) and the bore at its
/// own: `c = c₀ + α_H R_H (T_H − T_ref) − α_S R (T_S − T_ref)`, `R_H = R + c₀`.
#[test]
fn lumped_journal_with_a_cool_bore_and_its_hot_clearance() {
    let r = journal(
        0.03,
        "\n[thermal]\nmodel = \"lumped\"\nbore_temperature = 318.15\n\
         [thermal.expansion]\nreference_temperature = 293.15\njournal = 11.5e-6\nbore = 19e-6\n",
    );
    let t = &r.thermal;
    println!("cool bore: {t:?}");
    assert!(t.heat_to_solids_W > 0.0);
    assert_eq!(t.bore_temperature_K, 318.15);
    assert_eq!(t.journal_temperature_K, t.mean_temperature_K);
    assert!(t.energy_balance_rel_error < ENERGY_RTOL);
    let (c0, rad) = (5.0e-5, 0.025);
    let hand = c0 + 19e-6 * (rad + c0) * (318.15 - 293.15)
        - 11.5e-6 * rad * (t.journal_temperature_K - 293.15);
    println!(
        "hot clearance {:.6e} m, hand {hand:.6e} m",
        t.hot_clearance_m
    );
    let cold = journal(0.03, "").thermal.hot_clearance_m;
    println!(
        "cold mean clearance {cold:.6e} m: change {:.6e}, hand {:.6e} m",
        t.hot_clearance_m - cold,
        hand - c0
    );
    // The reported clearance is the mean of the bore as sampled (the groove's depth in it):
    // compare the change against the film's cold mean clearance.
    assert!(((t.hot_clearance_m - cold) - (hand - c0)).abs() < CLEARANCE_ATOL);
}

/// A floating ring between an adiabatic shaft and an adiabatic housing: the ring passes the
/// inner film's heat into the outer film, and every watt dissipated leaves with the oil; the
/// inner film is the hottest, the ring between its two films.
#[test]
fn a_floating_ring_between_adiabatic_solids_passes_its_heat_to_the_oil() {
    let mut text = edited_example("floating_ring.toml", &[]);
    text.push_str(
        "\n[thermal]\nmodel = \"lumped\"\n[thermal.expansion]\nreference_temperature = 363.15\n\
         journal = 11.5e-6\nring = 19e-6\nbore = 10.5e-6\n",
    );
    let r = ring::run(&BearingCase::from_toml(&text).unwrap()).unwrap();
    let (i, o) = (&r.inner_thermal, &r.outer_thermal);
    println!(
        "ring: inner {:.3} K, ring {:.3} K, outer {:.3} K; dissipation {:.3} + {:.3} W, to oil \
         {:.3} + {:.3} W; clearances {:.4e} {:.4e} m",
        i.mean_temperature_K,
        r.ring_temperature_K,
        o.mean_temperature_K,
        i.dissipation_W,
        o.dissipation_W,
        i.heat_to_oil_W,
        o.heat_to_oil_W,
        i.hot_clearance_m,
        o.hot_clearance_m
    );
    let total = i.dissipation_W + o.dissipation_W;
    assert!((i.heat_to_oil_W + o.heat_to_oil_W - total).abs() < ENERGY_RTOL * total);
    // The inner film's heat to its solids is the outer film's heat from the ring.
    assert!((i.heat_to_solids_W + o.heat_to_solids_W).abs() < ENERGY_RTOL * total);
    assert!(i.mean_temperature_K > r.ring_temperature_K);
    assert!(r.ring_temperature_K > o.mean_temperature_K);
    assert!(i.energy_balance_rel_error < ENERGY_RTOL && o.energy_balance_rel_error < ENERGY_RTOL);
}

/// The seed's Fig. 19 mechanism: with the shaft and housing held at the supply temperature
/// the ring runs hotter than both; expanding more than the housing (19e-6 against 10.5e-6
/// /K) it closes the outer gap, and its bore opens the inner one. Both changes against the
/// hand formula `c − c₀ = α_H R_H (T_H − T_ref) − α_S R_S (T_S − T_ref)` at the reported
/// temperatures.
#[test]
fn a_hot_floating_ring_closes_its_outer_gap_and_opens_its_inner_one() {
    let expansion = "[thermal.expansion]\nreference_temperature = 363.15\n\
                     journal = 11.5e-6\nring = 19e-6\nbore = 10.5e-6\n";
    let mut text = edited_example("floating_ring.toml", &[]);
    text.push_str(&format!(
        "\n[thermal]\nmodel = \"lumped\"\njournal_temperature = 363.15\n\
         bore_temperature = 363.15\n{expansion}"
    ));
    let r = ring::run(&BearingCase::from_toml(&text).unwrap()).unwrap();
    let iso =
        ring::run(&BearingCase::from_toml(&edited_example("floating_ring.toml", &[])).unwrap())
            .unwrap();
    let (i, o) = (&r.inner_thermal, &r.outer_thermal);
    let tr = r.ring_temperature_K;
    println!(
        "hot ring {tr:.3} K (films {:.3}, {:.3} K): inner clearance {:.5e} -> {:.5e} m, outer \
         {:.5e} -> {:.5e} m",
        i.mean_temperature_K,
        o.mean_temperature_K,
        iso.inner_thermal.hot_clearance_m,
        i.hot_clearance_m,
        iso.outer_thermal.hot_clearance_m,
        o.hot_clearance_m
    );
    assert!(tr > 363.15);
    let case = BearingCase::from_toml(&text).unwrap();
    let (ri, ci) = (case.geometry.radius, case.geometry.clearance);
    let ring_case = case.ring.as_ref().unwrap();
    let (ro, co) = (ring_case.outer.radius, ring_case.outer.clearance);
    let inner = 19e-6 * (ri + ci) * (tr - 363.15) - 11.5e-6 * ri * (363.15 - 363.15);
    let outer = 10.5e-6 * (ro + co) * (363.15 - 363.15) - 19e-6 * ro * (tr - 363.15);
    let di = i.hot_clearance_m - iso.inner_thermal.hot_clearance_m;
    let d_o = o.hot_clearance_m - iso.outer_thermal.hot_clearance_m;
    println!("changes: inner {di:.5e} (hand {inner:.5e}), outer {d_o:.5e} (hand {outer:.5e}) m");
    assert!(di > 0.0 && d_o < 0.0);
    assert!((di - inner).abs() < CLEARANCE_ATOL && (d_o - outer).abs() < CLEARANCE_ATOL);
}

/// The statics' fixed point stops once the clearance moves by less than 1e-11 m per
/// iteration (relaxed by 1/2): the reported clearance sits within twice that of the one the
/// reported temperatures give.
const CLEARANCE_ATOL: f64 = 3e-11;

/// A thrust face heats its oil: the lumped face at a fixed gap carries less than the
/// isothermal one (its oil thinner), and its balance closes.
#[test]
fn a_lumped_thrust_face_carries_less_than_an_isothermal_one() {
    let text = |thermal: &str| {
        let mut t = edited_example(
            "thrust.toml",
            &[
                (
                    "viscosity = 0.01 ",
                    "exponential = { eta_ref = 0.01, t_ref = 353.15, beta = 0.03 } ",
                ),
                ("load = 200.0 ", "gap = 1.2e-5 "),
            ],
        );
        t.push_str(thermal);
        t
    };
    let solve =
        |t: &str| whirl_sim::cli::thrust::solve(&ThrustCase::from_toml(&text(t)).unwrap()).unwrap();
    let iso = solve("");
    let hot = solve(LUMPED);
    println!(
        "thrust: isothermal {:.3} N, lumped {:.3} N at {:.3} K; to oil {:.3} W of {:.3} W",
        iso.axial_force_N,
        hot.axial_force_N,
        hot.thermal.mean_temperature_K,
        hot.thermal.heat_to_oil_W,
        hot.thermal.dissipation_W
    );
    assert!(hot.thermal.mean_temperature_K > 353.15);
    assert!(hot.axial_force_N < iso.axial_force_N);
    assert!(hot.thermal.energy_balance_rel_error < ENERGY_RTOL);
}

/// The 3-D thrust face (one pad pitch, the pads' mean flow, the face's heat as every pad's),
/// half-Sommerfeld: with an isoviscous oil the temperature changes nothing, so the 3-D face's film and its
/// dissipation are the isothermal one's, pad scaling included (rounding: the fixed point's
/// film solves are warm restarts of one converged film); with the viscosity falling with
/// temperature the adiabatic face, whose heat all stays in its oil, runs hotter than the
/// conjugate one whose runner and pads take heat to their held backs, and carries less at
/// its fixed gap than the isothermal face; every balance closes to the discrete system's
/// 1e-9.
#[test]
fn a_three_d_thrust_face_heats_its_oil_and_keeps_the_isoviscous_film() {
    const FILM_RTOL: f64 = 1e-9;
    const BALANCE_RTOL: f64 = 1e-9;
    // Half-Sommerfeld: the two-phase film's gas solubility follows the temperature too.
    let text = |oil: &str, thermal: &str| {
        let mut t = edited_example(
            "thrust.toml",
            &[
                ("viscosity = 0.01 ", oil),
                ("load = 200.0 ", "gap = 1.2e-5 "),
                ("model = \"two-phase\" ", "model = \"half-sommerfeld\" "),
            ],
        );
        t.push_str(thermal);
        t
    };
    let solve = |oil: &str, t: &str| {
        whirl_sim::cli::thrust::solve(&ThrustCase::from_toml(&text(oil, t)).unwrap()).unwrap()
    };
    let three_d = |model: &str| {
        format!(
            "\n[thermal]\nmodel = \"{model}\"\nsupply_temperature = 343.15\n\
             journal_temperature = 350.0\nbore_temperature = 345.0\nlayers = 6\n"
        )
    };
    let iso_oil = "viscosity = 0.01 ";
    let iso = solve(iso_oil, "");
    let flat = solve(iso_oil, &three_d("3d"));
    println!(
        "isoviscous thrust face: {:.6} N / {:.6} N, dissipation {:.6} W / {:.6} W",
        iso.axial_force_N,
        flat.axial_force_N,
        iso.thermal.dissipation_W,
        flat.thermal.dissipation_W
    );
    assert!((flat.axial_force_N - iso.axial_force_N).abs() < FILM_RTOL * iso.axial_force_N);
    assert!(
        (flat.thermal.dissipation_W - iso.thermal.dissipation_W).abs()
            < FILM_RTOL * iso.thermal.dissipation_W
    );
    assert!(flat.thermal.mean_temperature_K > 343.15);
    let oil = "exponential = { eta_ref = 0.01, t_ref = 353.15, beta = 0.03 } ";
    let iso = solve(oil, "");
    let adiabatic = solve(oil, &three_d("adiabatic"));
    let conj = solve(oil, &three_d("3d"));
    for (name, r) in [("adiabatic", &adiabatic), ("3d", &conj)] {
        let t = &r.thermal;
        println!(
            "thrust {name}: {:.3} N at mean {:.3} K (max {:.3} K), runner {:.3} K, pads {:.3} K, to oil {:.3} W, to solids {:.3} W of {:.3} W, balance {:.1e}, {} iterations",
            r.axial_force_N,
            t.mean_temperature_K,
            t.max_temperature_K,
            t.journal_temperature_K,
            t.bore_temperature_K,
            t.heat_to_oil_W,
            t.heat_to_solids_W,
            t.dissipation_W,
            t.energy_balance_rel_error,
            r.thermal_iterations
        );
        assert!(t.energy_balance_rel_error < BALANCE_RTOL, "{name}");
        assert_eq!(r.thermal_model, name);
    }
    assert_eq!(adiabatic.thermal.heat_to_solids_W, 0.0);
    assert!(conj.thermal.heat_to_solids_W.abs() > 1e-3 * conj.thermal.dissipation_W);
    assert!(adiabatic.thermal.max_temperature_K > conj.thermal.max_temperature_K);
    assert!(adiabatic.axial_force_N < iso.axial_force_N);
}

/// The 3-D models of `whirl bearing` (`"adiabatic"`, `"3d"`): the lumped model's JSON keys,
/// the discrete energy balance to the acceptance's 1e-9, and the physics in order:
/// adiabatic walls keep every watt in the oil and run hottest; the conducting shaft and
/// housing take heat and cool the film; without a viscosity–temperature dependence the
/// film's equilibrium is the isothermal one (the temperature then feeds nothing back).
#[test]
fn three_d_journal_keys_balance_and_limits() {
    /// The discrete system's energy balance (direct sparse solve: rounding).
    const ENERGY_3D_RTOL: f64 = 1e-9;
    let walls = "journal_temperature = 330.0\nbore_temperature = 325.0\n";
    let lumped = journal(0.03, &format!("{LUMPED}{walls}"));
    let adiabatic = journal(0.03, "\n[thermal]\nmodel = \"adiabatic\"\n");
    let cond = journal(0.03, &format!("\n[thermal]\nmodel = \"3d\"\n{walls}"));
    let keys = |r: &BearingResult| {
        let v = serde_json::to_value(r).unwrap();
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&lumped), keys(&cond));
    for (name, r) in [("adiabatic", &adiabatic), ("3d", &cond)] {
        let t = &r.thermal;
        println!("{name}: eps {:.4}, {t:?}", r.film.eccentricity_ratio);
        assert_eq!(r.thermal_model, name);
        assert!(r.thermal_iterations > 1);
        assert!(t.energy_balance_rel_error < ENERGY_3D_RTOL, "{name}");
        assert!(
            (t.heat_to_oil_W + t.heat_to_solids_W - t.dissipation_W).abs()
                < ENERGY_3D_RTOL * t.dissipation_W
        );
        // The heat the 3-D film releases is the film's friction power (the kernel's
        // dissipation at the converged viscosity field; the power loss is the torque's,
        // which differs by the Euler-Maclaurin correction of the edges' half cells).
        assert!((t.dissipation_W - r.film.power_loss_W).abs() < 0.01 * r.film.power_loss_W);
        assert!(t.max_temperature_K > t.mean_temperature_K);
        assert!(t.mean_temperature_K > 323.15);
    }
    assert_eq!(adiabatic.thermal.heat_to_solids_W, 0.0);
    assert!(cond.thermal.heat_to_solids_W > 0.0);
    assert!(adiabatic.thermal.mean_temperature_K > cond.thermal.mean_temperature_K);
    assert!(adiabatic.thermal.max_temperature_K > cond.thermal.max_temperature_K);
    // Hotter oil is thinner: the adiabatic film runs more eccentric.
    assert!(adiabatic.film.eccentricity_ratio > cond.film.eccentricity_ratio);
    let iso = journal(0.0, "");
    let flat = journal(0.0, "\n[thermal]\nmodel = \"adiabatic\"\n");
    assert!((flat.film.eccentricity_ratio - iso.film.eccentricity_ratio).abs() < 1e-9);
    assert!(flat.thermal.mean_temperature_K > 323.15 + 1.0);
}

/// A floating ring with the 3-D models (the example ring, exponential oil): the lumped
/// ring's JSON keys, the whole system's energy balance to 1e-9; adiabatic, the inner film
/// keeps its heat (none to the walls) and runs hotter than with the solids conducting; with
/// them, the ring takes the inner film's heat and passes it on (the outer film then takes
/// heat from the ring: a negative heat to solids) and sits between the inner film and the
/// housing.
#[test]
fn three_d_floating_ring_balances_and_passes_its_heat_on() {
    const ENERGY_3D_RTOL: f64 = 1e-9;
    let text = |model: &str| {
        edited_example(
            "floating_ring.toml",
            &[(
                "viscosity = 0.008 ",
                "exponential = { eta_ref = 0.008, t_ref = 363.15, beta = 0.0234 } ",
            )],
        ) + &format!(
            "\n[thermal]\nmodel = \"{model}\"\njournal_temperature = 373.0\nbore_temperature = 368.0\n"
        )
    };
    let run = |model: &str| ring::run(&BearingCase::from_toml(&text(model)).unwrap()).unwrap();
    let (lumped, adiabatic, cond) = (run("lumped"), run("adiabatic"), run("3d"));
    let keys = |r: &ring::RingResult| {
        let v = serde_json::to_value(r).unwrap();
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&lumped), keys(&cond));
    for (name, r) in [("adiabatic", &adiabatic), ("3d", &cond)] {
        let (i, o) = (&r.inner_thermal, &r.outer_thermal);
        println!(
            "ring {name}: ring {:.2} K; inner {:.2} K mean, {:.1} W to solids; outer {:.2} K, {:.1} W",
            r.ring_temperature_K,
            i.mean_temperature_K,
            i.heat_to_solids_W,
            o.mean_temperature_K,
            o.heat_to_solids_W
        );
        // (Each film's heat to its solids is what its oil does not carry away: the
        // system's balance is the check.)
        assert!(i.energy_balance_rel_error < ENERGY_3D_RTOL, "{name}");
        assert_eq!(i.energy_balance_rel_error, o.energy_balance_rel_error);
        // The films' one-temperature figures are their oils' means, not the supply's.
        assert_eq!(
            r.film_temperatures_K,
            [i.mean_temperature_K, o.mean_temperature_K]
        );
        assert!(i.mean_temperature_K > 363.15 + 1.0, "{name}");
    }
    let (i, o) = (&adiabatic.inner_thermal, &adiabatic.outer_thermal);
    assert!(i.heat_to_solids_W.abs() < 1e-6 * i.dissipation_W);
    assert!(o.heat_to_solids_W.abs() < 1e-6 * i.dissipation_W);
    let (ci, co) = (&cond.inner_thermal, &cond.outer_thermal);
    assert!(i.mean_temperature_K > ci.mean_temperature_K);
    assert!(ci.heat_to_solids_W > 0.0 && co.heat_to_solids_W < 0.0);
    assert!(cond.ring_temperature_K < ci.max_temperature_K);
    assert!(cond.ring_temperature_K > co.bore_temperature_K);
}

/// The example semi-floating ring between a hot shaft (393.15 K) and housing (378.15 K),
/// the reference turbocharger's tables at 40 000 rpm: the films' discrete switching (a
/// node's row type) makes the 3-D fixed point's map jump, and a relaxation of 0.5 cycled
/// across the jump for all 200 iterations (measured: 0.02-0.29 K at one unknown, the inner
/// film's position by 3.6 nm). The controlled relaxation ends within the jump's size: the
/// system balances to 1e-9, and the ring sits between the housing and the inner film.
#[test]
fn three_d_ring_between_hot_solids_converges_through_its_films_switching() {
    const ENERGY_3D_RTOL: f64 = 1e-9;
    let text = edited_example(
        "floating_ring.toml",
        &[(
            "viscosity = 0.008 ",
            "exponential = { eta_ref = 0.008, t_ref = 363.15, beta = 0.0234 } ",
        )],
    ) + "\n[thermal]\nmodel = \"3d\"\njournal_temperature = 393.15\nbore_temperature = 378.15\n";
    let r = ring::run(&BearingCase::from_toml(&text).unwrap()).unwrap();
    let (i, o) = (&r.inner_thermal, &r.outer_thermal);
    println!(
        "hot ring: ring {:.3} K; inner {:.3} K mean, {:.3} K max; outer {:.3} K",
        r.ring_temperature_K, i.mean_temperature_K, i.max_temperature_K, o.mean_temperature_K
    );
    assert!(i.energy_balance_rel_error < ENERGY_3D_RTOL);
    assert!(i.mean_temperature_K > 393.15);
    assert!(r.ring_temperature_K > 378.15 && r.ring_temperature_K < i.max_temperature_K);
}

/// A full-floating ring with the 3-D models: the torque balance inside the fixed point (the
/// ring's speed found at each iterate's viscosity fields; the spinning ring one cell around).
/// The system balances to 1e-9 and the ring spins between rest and half the shaft's speed
/// (Petroff's limit of equal films, which the hotter, thinner inner film lowers); as with a
/// semi-floating ring, the adiabatic inner film runs hotter than the conducting one and
/// the ring passes the inner film's heat on.
#[test]
fn three_d_full_floating_ring_spins_balances_and_passes_its_heat_on() {
    const ENERGY_3D_RTOL: f64 = 1e-9;
    let text = |model: &str| {
        edited_example(
            "floating_ring.toml",
            &[
                (
                    "viscosity = 0.008 ",
                    "exponential = { eta_ref = 0.008, t_ref = 363.15, beta = 0.0234 } ",
                ),
                ("kind = \"semi-floating\"", "kind = \"full-floating\""),
            ],
        ) + &format!(
            "\n[thermal]\nmodel = \"{model}\"\njournal_temperature = 373.0\nbore_temperature = 368.0\n"
        )
    };
    let run = |model: &str| ring::run(&BearingCase::from_toml(&text(model)).unwrap()).unwrap();
    let (lumped, adiabatic, cond) = (run("lumped"), run("adiabatic"), run("3d"));
    for (name, r) in [
        ("lumped", &lumped),
        ("adiabatic", &adiabatic),
        ("3d", &cond),
    ] {
        let (i, o) = (&r.inner_thermal, &r.outer_thermal);
        println!(
            "full-floating {name}: ring at {:.4} of the shaft's speed, {:.2} K; inner {:.2} K mean, {:.1} W to solids; outer {:.2} K, {:.1} W",
            r.ring_speed_ratio,
            r.ring_temperature_K,
            i.mean_temperature_K,
            i.heat_to_solids_W,
            o.mean_temperature_K,
            o.heat_to_solids_W
        );
        assert!(
            r.ring_speed_ratio > 0.0 && r.ring_speed_ratio < 0.5,
            "{name}"
        );
    }
    for r in [&adiabatic, &cond] {
        assert!(r.inner_thermal.energy_balance_rel_error < ENERGY_3D_RTOL);
    }
    let (i, ci, co) = (
        &adiabatic.inner_thermal,
        &cond.inner_thermal,
        &cond.outer_thermal,
    );
    assert!(i.heat_to_solids_W.abs() < 1e-6 * i.dissipation_W);
    assert!(i.mean_temperature_K > ci.mean_temperature_K);
    assert!(ci.heat_to_solids_W > 0.0 && co.heat_to_solids_W < 0.0);
    assert!(cond.ring_temperature_K > co.bore_temperature_K);
}

/// A thrust face has no floating ring: the ring keys of `[thermal.solids]` are refused by
/// key.
#[test]
fn a_thrust_face_refuses_the_ring_solids_by_key() {
    let thrust = edited_example("thrust.toml", &[])
        + "\n[thermal]\nmodel = \"3d\"\n[thermal.solids]\nring_cells = 3\n";
    let err = ThrustCase::from_toml(&thrust)
        .and_then(|c| c.validate())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("thermal.solids") && err.contains("ring"),
        "{err}"
    );
}

/// The onset of the reference turbocharger on its inner films (fixed bores fed at 3 bar,
/// 32 x 8 two-phase films, an exponential oil of β = 0.0234/K, lumped thermal state, the
/// shaft and housing tables of the reference case), ramped through its whirl onset at the
/// quick preset's rate from 12000 to 24000 rpm at rtol = atol = 1e-3, with the thermal step
/// `step` (s) and the thermal model `model`: the summary's `whip_onset_f_rot`, the run's
/// counts (and `frame_f_rot`, the spectrogram's frame step in f_Rot).
fn thermal_onset(model: &str, step: f64, dir: &std::path::Path) -> (f64, serde_json::Value) {
    thermal_onset_on(model, step, (32, 8), dir)
}

/// [`thermal_onset`] on the films' grid `grid` (nx, ny), the summary's whip frequency as
/// `whip_frequency_f` in the run's values.
fn thermal_onset_on(
    model: &str,
    step: f64,
    grid: (usize, usize),
    dir: &std::path::Path,
) -> (f64, serde_json::Value) {
    let (nx, ny) = (format!("nx = {}", grid.0), format!("ny = {}", grid.1));
    let mut text = edited_example(
        "turbocharger_journal.toml",
        &[
            ("nx = 48", &nx),
            ("ny = 10", &ny),
            ("min_rpm = 4000.0", "min_rpm = 12000.0"),
            ("max_rpm = 40000.0", "max_rpm = 24000.0"),
            (
                "duration = 10.0",
                &format!("duration = {}", 12000.0 / 18000.0),
            ),
            ("rtol = 1.0e-4", "rtol = 1e-3"),
            ("atol = 1.0e-4", "atol = 1e-3"),
        ],
    );
    let law = "exponential = { eta_ref = 0.008, t_ref = 363.15, beta = 0.0234 }";
    text = text.replacen("viscosity = 0.008", law, 2);
    text = text.replacen(
        "[speed]",
        &format!(
            "[thermal]\nmodel = \"{model}\"\nstep = {step:e}\n\
             shaft_temperature = [[4000.0, 363.15], [40000.0, 393.15]]\n\
             housing_temperature = [[4000.0, 363.15], [40000.0, 378.15]]\n\
             [thermal.expansion]\nreference_temperature = 363.15\njournal = 11.5e-6\n\
             bore = 10.5e-6\n\n[speed]"
        ),
        1,
    );
    let tag = match grid {
        (32, 8) => String::new(),
        (nx, ny) => format!("-{nx}x{ny}"),
    };
    let case = dir.join(format!("case-{model}-{step:e}{tag}.toml"));
    std::fs::write(&case, text).unwrap();
    let out = dir.join(format!("out-{model}-{step:e}{tag}"));
    whirl_sim::cli::runup::run(&whirl_sim::cli::runup::RunUpArgs {
        case: Some(case),
        out: out.clone(),
        preset: None,
        quiet: true,
        json: false,
        checkpoint_every: 0.0,
        checkpoint_every_steps: None,
        resume: None,
    })
    .unwrap();
    let read = |f: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join(f)).unwrap()).unwrap()
    };
    let summary = read("summary.json");
    let onset = summary["whip_onset_f_rot"]
        .as_f64()
        .expect("the turbocharger whirls between 12000 and 24000 rpm");
    let mut run = read("run.json");
    // The spectrogram's frame step in f_Rot: the onset detector's resolution.
    let stft = &summary["stft"];
    let hop = stft["hop_samples"].as_f64().unwrap() / stft["sample_rate_hz"].as_f64().unwrap();
    let sweep = (24000.0 - 12000.0) / (24000.0 * (12000.0 / 18000.0));
    run["frame_f_rot"] = serde_json::json!(hop * sweep);
    run["whip_frequency_f"] = summary["whip_frequency_f"].clone();
    (onset, run)
}

/// Acceptance: the run-up's thermal update converges in its step: halving it (5 ms to
/// 2.5 ms) moves the whip onset by less than 1 %; every update's energy balance closes to
/// 1e-6; the films heat over the ramp.
#[test]
fn turbocharger_whip_onset_converges_with_the_thermal_step() {
    /// Acceptance tolerance.
    const ONSET_STEP_RTOL: f64 = 0.01;
    let dir = crate::support::temp_dir("thermal-step");
    std::fs::copy(
        crate::support::example("turbocharger_rotor.toml"),
        dir.join("turbocharger_rotor.toml"),
    )
    .unwrap();
    let (a, run_a) = thermal_onset("lumped", 5e-3, &dir);
    let (b, run_b) = thermal_onset("lumped", 2.5e-3, &dir);
    println!(
        "whip onset f_Rot with the thermal step 5 ms: {a:.5}, 2.5 ms: {b:.5} ({:+.3} %); \
         updates {} and {}, balance errors {:.1e} and {:.1e}",
        100.0 * (a / b - 1.0),
        run_a["thermal_updates"],
        run_b["thermal_updates"],
        run_a["thermal_balance_error"].as_f64().unwrap(),
        run_b["thermal_balance_error"].as_f64().unwrap()
    );
    assert!((a / b - 1.0).abs() < ONSET_STEP_RTOL);
    for r in [&run_a, &run_b] {
        assert!(r["thermal_balance_error"].as_f64().unwrap() < ENERGY_RTOL);
        assert_eq!(r["thermal_model"], "lumped");
    }
    // The half step updates about twice as often.
    let (na, nb) = (
        run_a["thermal_updates"].as_u64().unwrap() as f64,
        run_b["thermal_updates"].as_u64().unwrap() as f64,
    );
    assert!((nb / na - 2.0).abs() < 0.1, "{na} {nb}");
    let rec =
        whirl_sim::post::Recording::from_csv(&dir.join("out-lumped-5e-3/timeseries.csv")).unwrap();
    let t = rec.column("temp_compressor_K").unwrap();
    println!("compressor film {:.2} K -> {:.2} K", t[0], t[t.len() - 1]);
    assert!(t[t.len() - 1] > t[0] + 1.0);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The run-up's 3-D update ([`whirl_sim::runup`]'s energy systems, `model = "3d"`) on the
/// case of [`turbocharger_whip_onset_converges_with_the_thermal_step`], at thermal steps of
/// 5, 2.5 and 1.25 ms: the whip onset converges in the step (the films lag the steady state
/// by the ramp's step and a half, a first-order error): from 2.5 to 1.25 ms the onset moves
/// by at most half of what it moved from 5 to 2.5 ms, and the seed's 5 ms step lies within
/// [`ONSET_5MS_RTOL`] of the 1.25 ms onset (measured 1.7 %, 3.7 spectrogram frames: the
/// figure docs/runup.md gives users). (An update is
/// converged in itself: three Newton steps instead of one moved the onset by 0.03 %.) Every
/// update's discrete system conserves energy to the acceptance's 1e-9, and the films heat
/// over the ramp. Printed: the onsets, and the solves' wall time.
#[test]
fn three_d_run_up_whip_onset_converges_with_the_thermal_step() {
    /// The discrete system's energy balance (acceptance).
    const ENERGY_3D_RTOL: f64 = 1e-9;
    /// The 5 ms step's onset error the docs promise (the converged value from 1.25 ms).
    const ONSET_5MS_RTOL: f64 = 0.025;
    let dir = crate::support::temp_dir("thermal-step-3d");
    std::fs::copy(
        crate::support::example("turbocharger_rotor.toml"),
        dir.join("turbocharger_rotor.toml"),
    )
    .unwrap();
    let runs: Vec<(f64, serde_json::Value)> = [5e-3, 2.5e-3, 1.25e-3]
        .iter()
        .map(|&step| thermal_onset("3d", step, &dir))
        .collect();
    for (step, (onset, run)) in [5.0, 2.5, 1.25].iter().zip(&runs) {
        println!(
            "3-D, thermal step {step} ms: whip onset f_Rot {onset:.5}; {} updates, balance \
             error {:.1e}, energy solves {:.2} s of {:.1} s",
            run["thermal_updates"],
            run["thermal_balance_error"].as_f64().unwrap(),
            run["thermal_energy_wall_time_s"].as_f64().unwrap(),
            run["wall_time_s"].as_f64().unwrap_or(f64::NAN),
        );
        assert!(run["thermal_balance_error"].as_f64().unwrap() < ENERGY_3D_RTOL);
        assert_eq!(run["thermal_model"], "3d");
    }
    let frame = runs[0].1["frame_f_rot"].as_f64().unwrap();
    let (o5, o2, o1) = (runs[0].0, runs[1].0, runs[2].0);
    println!(
        "onset changes {:.3} % (5 -> 2.5 ms) and {:.3} % (2.5 -> 1.25 ms); a frame is {:.3} %",
        100.0 * (o5 - o2) / o1,
        100.0 * (o2 - o1) / o1,
        100.0 * frame / o1
    );
    assert!((o5 / o1 - 1.0).abs() <= ONSET_5MS_RTOL, "{o5} {o1}");
    assert!((o2 - o1).abs() <= 0.5 * (o5 - o2).abs(), "{o5} {o2} {o1}");
    let rec =
        whirl_sim::post::Recording::from_csv(&dir.join("out-3d-5e-3/timeseries.csv")).unwrap();
    let t = rec.column("temp_compressor_K").unwrap();
    println!("compressor film {:.2} K -> {:.2} K", t[0], t[t.len() - 1]);
    assert!(t[t.len() - 1] > t[0] + 1.0);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Kernel vs full model on the run-up's figures (the agreement test, run-up part;
/// the statics' part is `tests/validation/kernel_vs_full.rs`): the reduced model a
/// firmware-sized kernel stands for (32 × 8 films, the lumped thermal state) against the full
/// model (80 × 13 films, the 3-D thermal model with shaft and housing) on the case of
/// [`turbocharger_whip_onset_converges_with_the_thermal_step`] (the reference turbocharger's
/// rotor on its inner films, ramped through its whirl onset at the quick preset's rate),
/// the difference split into its grid part (80 × 13 lumped against 32 × 8 lumped) and its
/// thermal part (80 × 13 3-D against 80 × 13 lumped). Each bound is the measured difference
/// plus about a third (as the statics' budget): the test holds the budget docs/thermal.md
/// gives. (The run-up's films are f64 on the host; the f32 part is the statics' test's.)
#[test]
fn kernel_vs_full_run_up_onset_and_whip_frequency() {
    /// |Δ onset| / onset, grid part: measured 0.60 %.
    const GRID_ONSET: f64 = 0.008;
    /// |Δ whip f| / f, grid part: measured 0.74 %.
    const GRID_WHIP: f64 = 0.01;
    /// |Δ onset| / onset, thermal part: measured 14.1 % (the 3-D films hotter: the onset
    /// earlier).
    const THERMAL_ONSET: f64 = 0.19;
    /// |Δ whip f| / f, thermal part: measured 14.0 %.
    const THERMAL_WHIP: f64 = 0.19;
    let dir = crate::support::temp_dir("kernel-vs-full-runup");
    std::fs::copy(
        crate::support::example("turbocharger_rotor.toml"),
        dir.join("turbocharger_rotor.toml"),
    )
    .unwrap();
    let reduced = thermal_onset_on("lumped", 5e-3, (32, 8), &dir);
    let fine = thermal_onset_on("lumped", 5e-3, (80, 13), &dir);
    let full = thermal_onset_on("3d", 5e-3, (80, 13), &dir);
    let whip = |r: &(f64, serde_json::Value)| r.1["whip_frequency_f"].as_f64().unwrap();
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    for (name, r) in [
        ("32x8 lumped", &reduced),
        ("80x13 lumped", &fine),
        ("80x13 3d", &full),
    ] {
        println!(
            "{name}: onset f_Rot {:.4}, whip f {:.4}, {:.1} s wall",
            r.0,
            whip(r),
            r.1["wall_time_s"].as_f64().unwrap_or(f64::NAN)
        );
    }
    let parts = [
        (
            "grid",
            rel(reduced.0, fine.0),
            rel(whip(&reduced), whip(&fine)),
        ),
        (
            "thermal",
            rel(fine.0, full.0),
            rel(whip(&fine), whip(&full)),
        ),
        (
            "total",
            rel(reduced.0, full.0),
            rel(whip(&reduced), whip(&full)),
        ),
    ];
    for (name, onset, f) in parts {
        println!(
            "{name}: onset {:.2} %, whip frequency {:.2} %",
            100.0 * onset,
            100.0 * f
        );
    }
    assert!(
        parts[0].1 <= GRID_ONSET && parts[0].2 <= GRID_WHIP,
        "{parts:?}"
    );
    assert!(
        parts[1].1 <= THERMAL_ONSET && parts[1].2 <= THERMAL_WHIP,
        "{parts:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A full-floating ring in a 3-D run-up: the compressor ring of the reference turbocharger
/// made full-floating, started at 20 000 rpm, where the run-up's start iterates the energy
/// systems with the static equilibrium (the ring's speed at its torque balance inside each
/// sweep). Its ring must sit where `whirl bearing` puts the same ring alone (3-D, the same
/// grid, oil, solids and expansion) under the film force the run-up's shaft puts on it, the
/// shaft and housing at the tables' temperatures: two paths (the run-up's released sweeps
/// against the statics' relaxed Picard iteration with the torque balance inside). The
/// tolerances: the start's sweeps stop at 1e-3 K; the run-up's journal carries the rotor's
/// small tilt, the statics' none, which moves the ring's speed and so the inner film's heat
/// (measured: the speed ratio 0.42310 against 0.42323, the inner film's mean 7.3e-3 K off on
/// a 17 K rise, the outer's 1.4e-3 K).
#[test]
fn three_d_run_up_full_floating_ring_starts_where_the_statics_put_it() {
    const TEMPERATURE_ATOL: f64 = 0.02;
    const SPEED_RATIO_ATOL: f64 = 1e-3;
    let text = edited_example(
        "turbocharger.toml",
        &[
            ("model = \"lumped\" ", "model = \"3d\" "),
            (
                "kind = \"semi-floating\"\nmass = 0.21 ",
                "kind = \"full-floating\"\npolar_inertia = 1.48e-4\nmass = 0.21 ",
            ),
        ],
    );
    let mut case = whirl_sim::runup::RunUpCase::from_toml(&text).unwrap();
    for f in &mut case.film {
        (f.grid.nx, f.grid.ny) = (32, 8);
    }
    case.speed.min_rpm = 20000.0;
    let rotor = case.rotor(&crate::support::examples_dir()).unwrap();
    let run = whirl_sim::runup::RunUp::new(&case, &rotor).unwrap();
    let s = run.sample();
    let th = &case.thermal;
    let table = |t: &[[f64; 2]], rpm: f64| {
        let (a, b) = (t[0], t[t.len() - 1]);
        a[1] + (b[1] - a[1]) * ((rpm - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0)
    };
    let f = &case.film[0];
    let (inner, outer) = (&s.films[0], &s.films[1]);
    // The film force on the journal is balanced by the load the shaft puts on it.
    let load = [-inner.force[0], -inner.force[1]];
    let bearing = BearingCase {
        geometry: f.geometry.clone(),
        fluid: f.fluid.clone(),
        operating: whirl_sim::config::OperatingConfig {
            speed_rpm: s.speed_rpm,
            bushing_speed_rpm: 0.0,
            load: Some(load),
            position: None,
            ambient_pressure: f.ambient_pressure,
            supply_pressure: f.supply_pressure,
        },
        cavitation: f.cavitation.clone(),
        grid: f.grid.clone(),
        ring: f.ring.clone(),
        thermal: whirl_sim::config::ThermalConfig {
            model: th.model,
            supply_temperature: th.supply_temperature,
            layers: th.layers,
            solids: th.solids,
            supply_flow: None,
            carry_over: th.carry_over,
            journal_temperature: Some(table(&th.shaft_temperature, s.speed_rpm)),
            bore_temperature: Some(table(&th.housing_temperature, s.speed_rpm)),
            expansion: th.expansion,
        },
    };
    let r = ring::run(&bearing).unwrap();
    let ratio = s.ring_speeds_rpm[0] / s.speed_rpm;
    println!(
        "full-floating at {:.0} rpm: run-up ring at {ratio:.5} of the shaft, films {:.4} / {:.4} K, ring surfaces {:.4} / {:.4} K; statics {:.5}, {:.4} / {:.4} K, ring {:.4} K",
        s.speed_rpm,
        inner.temperature,
        outer.temperature,
        inner.solids[1],
        outer.solids[0],
        r.ring_speed_ratio,
        r.inner_thermal.mean_temperature_K,
        r.outer_thermal.mean_temperature_K,
        r.ring_temperature_K,
    );
    assert!(ratio > 0.05 && ratio < 0.5, "{ratio}");
    assert!((ratio - r.ring_speed_ratio).abs() < SPEED_RATIO_ATOL);
    assert!(inner.temperature > th.supply_temperature.unwrap() + 1.0);
    for (a, b) in [
        (inner.temperature, r.inner_thermal.mean_temperature_K),
        (outer.temperature, r.outer_thermal.mean_temperature_K),
        (inner.solids[1], r.inner_thermal.bore_temperature_K),
        (outer.solids[0], r.outer_thermal.journal_temperature_K),
    ] {
        assert!((a - b).abs() < TEMPERATURE_ATOL, "{a} vs {b}");
    }
}

/// The run-up's 3-D thrust faces against `whirl thrust`: the reference turbocharger with
/// `model = "3d"` iterates its thermal state with the static equilibrium at the start
/// (here 20 000 rpm); each thrust face's energy system there (one pad pitch, the runner held at the
/// shaft table's temperature, the pads' ring at the housing table's) must be the one the
/// statics find for the same face alone at the same gap, speed, oil and solids. Two paths:
/// the run-up's start sweeps with the dissipation following the viscosity
/// (`solve_released`) against the statics' relaxed Picard iteration. The tolerance: the
/// start's sweeps stop at 1e-3 K and the run-up's face sees the collar's small tilt under
/// the rotor's weight, whose effect on the pads' mean is second order.
#[test]
fn three_d_run_up_thrust_faces_start_where_the_statics_put_them() {
    const TEMPERATURE_ATOL: f64 = 5e-3;
    let text = edited_example(
        "turbocharger.toml",
        &[("model = \"lumped\" ", "model = \"3d\" ")],
    );
    let mut case = whirl_sim::runup::RunUpCase::from_toml(&text).unwrap();
    for f in &mut case.film {
        (f.grid.nx, f.grid.ny) = (32, 8);
    }
    // Started at 20 000 rpm, where the faces' oil warms by several kelvin.
    case.speed.min_rpm = 20000.0;
    let rotor = case.rotor(&crate::support::examples_dir()).unwrap();
    let run = whirl_sim::runup::RunUp::new(&case, &rotor).unwrap();
    let s = run.sample();
    let names = run.film_names();
    let table = |t: &[[f64; 2]], rpm: f64| {
        let (a, b) = (t[0], t[t.len() - 1]);
        a[1] + (b[1] - a[1]) * ((rpm - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0)
    };
    let th = &case.thermal;
    for face in &case.thrust {
        let k = names.iter().position(|n| *n == face.name).unwrap();
        let f = &s.films[k];
        let g = &face.geometry;
        let statics = format!(
            "[geometry]\ninner_radius = {}\nouter_radius = {}\npads = {}\ngroove_deg = {}\n\
             taper_fraction = {}\ntaper_depth = {}\n\
             [fluid]\ndensity = 850.0\ntemperature = 363.15\n\
             exponential = {{ eta_ref = 0.008, t_ref = 363.15, beta = 0.0234 }}\n\
             [operating]\nspeed_rpm = {}\ngap = {}\nsupply_pressure = {}\n\
             [cavitation]\nmodel = \"two-phase\"\n[grid]\nper_pad = {:?}\n\
             [thermal]\nmodel = \"3d\"\nsupply_temperature = {}\ncarry_over = {}\n\
             journal_temperature = {}\nbore_temperature = {}\n",
            g.inner_radius,
            g.outer_radius,
            g.pads,
            g.groove_deg,
            g.taper_fraction,
            g.taper_depth,
            s.speed_rpm,
            face.land_gap + f.position[0],
            face.supply_pressure.unwrap(),
            face.grid.per_pad,
            th.supply_temperature.unwrap(),
            th.carry_over,
            table(&th.shaft_temperature, s.speed_rpm),
            table(&th.housing_temperature, s.speed_rpm),
        );
        let r = whirl_sim::cli::thrust::solve(&ThrustCase::from_toml(&statics).unwrap()).unwrap();
        println!(
            "{} at {:.0} rpm, gap {:.4e} m: run-up {:.4} K (runner {:.4}, pads {:.4}), statics {:.4} K (runner {:.4}, pads {:.4})",
            face.name,
            s.speed_rpm,
            face.land_gap + f.position[0],
            f.temperature,
            f.solids[0],
            f.solids[1],
            r.thermal.mean_temperature_K,
            r.thermal.journal_temperature_K,
            r.thermal.bore_temperature_K
        );
        assert!(f.temperature > th.supply_temperature.unwrap() + 1.0);
        for (a, b) in [
            (f.temperature, r.thermal.mean_temperature_K),
            (f.solids[0], r.thermal.journal_temperature_K),
            (f.solids[1], r.thermal.bore_temperature_K),
        ] {
            assert!(
                (a - b).abs() < TEMPERATURE_ATOL,
                "{}: {a} vs {b}",
                face.name
            );
        }
    }
}
