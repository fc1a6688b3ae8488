//! Floating-ring bearings at static equilibrium (physics notes §3): oil balance of the coupled
//! films and channels, decoupling with the channels closed, the full-floating ring's speed
//! against the Petroff torque balance, a heavily loaded semi-floating ring resting on its
//! contact. (`whirl bearing` on the example ring: tests/cli/bearing.rs.)
//!
//! Measured values are printed
//! (`cargo test -p whirl-sim --test host floating_ring -- --nocapture`).

use crate::support::{edited_example, example_text};
use whirl_sim::bearing::{self, BearingCase};
use whirl_sim::ring::{self, RingResult};

/// The example case (examples/floating_ring.toml) with `edits` applied as (old, new) line
/// replacements.
fn case(edits: &[(&str, &str)]) -> BearingCase {
    let text = edited_example("floating_ring.toml", edits);
    let c = BearingCase::from_toml(&text).unwrap();
    c.validate().unwrap();
    c
}

fn solve(edits: &[(&str, &str)]) -> RingResult {
    ring::run(&case(edits)).unwrap()
}

/// Oil balance of the whole bearing: what the outer groove and the channels supply leaves
/// over the four film edges. Each film's balance closes to ~1e-14 (the Newton residual);
/// the bearing's sum inherits that.
const RTOL_OIL_BALANCE: f64 = 1e-10;

#[test]
fn oil_supplied_leaves_over_the_edges_of_both_films() {
    for kind in ["semi-floating", "full-floating"] {
        for model in ["two-phase", "half-sommerfeld"] {
            let r = solve(&[
                ("kind = \"semi-floating\"", &format!("kind = \"{kind}\"")),
                ("model = \"two-phase\"", &format!("model = \"{model}\"")),
            ]);
            println!(
                "{kind}, {model}: supply {:.5e} m^3/s (outer groove {:.4e}, channels {:.4e}), \
                 side {:.5e}, balance {:.1e}; ring ratio {:.4}, eps inner {:.4}, outer {:.4}",
                r.supply_flow_m3_s,
                r.outer.supply_flow_m3_s,
                r.inner.channel_flow_m3_s,
                r.side_flow_m3_s,
                r.oil_balance_rel_error,
                r.ring_speed_ratio,
                r.inner.eccentricity_ratio,
                r.outer.eccentricity_ratio
            );
            assert!(
                r.inner.channel_flow_m3_s > 0.0,
                "the channels feed the inner film"
            );
            assert_eq!(r.inner.supply_flow_m3_s, 0.0, "inner grooves are not held");
            assert!(r.oil_balance_rel_error < RTOL_OIL_BALANCE);
            // The journal's load is carried: film + contact on the shaft.
            let f = r.inner.force_N[1] + r.inner.contact_force_N[1];
            assert!((f - 150.0).abs() < 1e-6 * 150.0, "{f}");
        }
    }
}

/// Agreement of the decoupled inner film with the plain journal film: both are equilibria of
/// the same discrete film solved to the kernel's tolerance by different Newton iterations
/// (the host's 2-D Newton with contact, the kernel's own), so they agree to the step
/// tolerance (1e-10 of the clearance) amplified by the conditioning.
const RTOL_DECOUPLED: f64 = 1e-6;

/// With the channels closed (a 1 µm bore: conductance ∝ r⁴, 1e-12 of the example's), the
/// inner film sees no supply and no ring influence at a fixed ring: its equilibrium must equal
/// the journal film's of `whirl bearing` with the same geometry. Half-Sommerfeld with
/// ambient edges and no grooves, so that the plain journal film needs no supply either.
#[test]
fn with_the_channels_closed_the_inner_film_is_the_journal_film() {
    let edits = [
        ("model = \"two-phase\"", "model = \"half-sommerfeld\""),
        ("radius = 1.0e-3 ", "radius = 1.0e-6 "),
        ("radius = 1.0e-3\n", "radius = 1.0e-6\n"),
        ("radius = 1.0e-3\n", "radius = 1.0e-6\n"),
    ];
    let text_case = |drop_grooves: bool| {
        let mut text = example_text("floating_ring.toml");
        for (old, new) in &edits {
            text = text.replacen(old, new, 1);
        }
        if drop_grooves {
            let a = text.find("axial_groove = [").unwrap();
            let b = a + text[a..].find("]\n").unwrap() + 2;
            text.replace_range(a..b, "");
        }
        text
    };
    let with_ring = BearingCase::from_toml(&text_case(true)).unwrap();
    with_ring.validate().unwrap();
    let r = ring::run(&with_ring).unwrap();
    let mut plain = with_ring.clone();
    plain.ring = None;
    let b = bearing::run(&plain).unwrap();
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
    let ep = ((r.inner.position_m[0] - b.film.position_m[0]).abs()
        + (r.inner.position_m[1] - b.film.position_m[1]).abs())
        / plain.geometry.clearance;
    let ek = (0..2)
        .flat_map(|i| (0..2).map(move |j| (i, j)))
        .map(|(i, j)| {
            (r.inner.stiffness_N_per_m[i][j] - b.film.stiffness_N_per_m[i][j]).abs()
                / b.film.stiffness_N_per_m[0][0].abs()
        })
        .fold(0.0, f64::max);
    println!(
        "closed channels: inner position {:?} m vs journal {:?} m; error {ep:.1e} c; \
         stiffness error {ek:.1e}; channel flow {:.1e} m^3/s; power {:.6e} vs {:.6e} W",
        r.inner.position_m,
        b.film.position_m,
        r.inner.channel_flow_m3_s,
        r.inner.power_loss_W,
        b.film.power_loss_W
    );
    assert!(ep < RTOL_DECOUPLED, "position {ep:e}");
    assert!(ek < RTOL_DECOUPLED, "stiffness {ek:e}");
    assert!(rel(r.inner.power_loss_W, b.film.power_loss_W) < RTOL_DECOUPLED);
    // 1 µm channels pass ~1e-12 of the 1 mm channels' ~1e-6 m³/s.
    assert!(
        r.inner.channel_flow_m3_s.abs() < 1e-14,
        "{:e}",
        r.inner.channel_flow_m3_s
    );
}

/// Light load: both films nearly centred, where the torques are Petroff's,
/// `T = 2π η R³ B Δω / c` (shear η Δu/h over a film of uniform thickness). The torque balance
/// of a full-floating ring then gives the closed form
/// `ω_r/ω_s = 1 / (1 + (R_o³ B_o c_i)/(R_i³ B_i c_o))`.
/// Plain bores without grooves here (half-Sommerfeld, ambient edges: the channels are the
/// inner film's only supply), so the closed form holds exactly for centred films; the
/// residual difference is the films' eccentricity (ε < 0.01 here, second order) and the
/// pressure (Poiseuille) part of the torque near the channel mouths: measured 1.2e-5.
const RTOL_PETROFF_RATIO: f64 = 1e-4;

/// The example with plain bores: no lobes, no grooves.
fn plain_bores(text: &str) -> String {
    let mut t = text.replacen(
        "multilobe = { lobes = 3, preload = 0.3, first_lobe_deg = 90.0 }\n",
        "",
        1,
    );
    let a = t.find("axial_groove = [").unwrap();
    let b = a + t[a..].find("]\n").unwrap() + 2;
    t.replace_range(a..b, "");
    t.replacen(
        "circumferential_groove = { width = 0.004, depth = 5.0e-4 }",
        "",
        1,
    )
}

#[test]
fn full_floating_ring_speed_follows_the_petroff_torque_balance_at_light_load() {
    let mut text = plain_bores(&example_text("floating_ring.toml"));
    for (old, new) in [
        ("kind = \"semi-floating\"", "kind = \"full-floating\""),
        ("model = \"two-phase\"", "model = \"half-sommerfeld\""),
        ("load = [0.0, -150.0]", "load = [0.0, -5.0]"),
        ("mass = 0.21 ", "mass = 0.001 "),
        ("speed_rpm = 20000.0", "speed_rpm = 60000.0"),
    ] {
        text = text.replacen(old, new, 1);
    }
    let c = BearingCase::from_toml(&text).unwrap();
    c.validate().unwrap();
    let r = ring::run(&c).unwrap();
    let (ri, bi, ci): (f64, f64, f64) = (0.0225, 0.020, 4.0e-5);
    let (ro, bo, co): (f64, f64, f64) = (0.030, 0.020, 7.0e-5);
    let petroff = 1.0 / (1.0 + ro.powi(3) * bo * ci / (ri.powi(3) * bi * co));
    let err = (r.ring_speed_ratio - petroff).abs() / petroff;
    println!(
        "full-floating, plain bores, 5 N, 60000 rpm: ratio {:.5} (Petroff {petroff:.5}, rel. \
         error {err:.2e}); eps inner {:.4}, outer {:.4}; torques on the ring {:.4e} + {:.4e} N m",
        r.ring_speed_ratio,
        r.inner.eccentricity_ratio,
        r.outer.eccentricity_ratio,
        r.inner.torque_bore_Nm,
        r.outer.torque_journal_Nm
    );
    assert!(err < RTOL_PETROFF_RATIO, "{err:e}");
    // The ring is in torque balance.
    let t = r.inner.torque_bore_Nm + r.outer.torque_journal_Nm;
    assert!(t.abs() < 1e-6 * r.inner.torque_bore_Nm.abs(), "{t:e}");
}

/// Turbocharger full-floating rings run at 20-50 % of the shaft speed, and the ratio falls
/// as the shaft speeds up: the inner film runs hotter and thinner than the outer one and
/// drives the ring less (San Andrés and Kerth, "Thermal effects on the performance of
/// floating ring bearings for turbochargers", Proc. IMechE J 218, 2004; Trippett and Li,
/// ASME J. Tribol. 106, 1984).
const RING_RATIO_RANGE: (f64, f64) = (0.2, 0.5);

/// The example as a full-floating ring on a Vogel oil (8 mPa·s at 90 °C supply).
fn full_floating(rpm: &str, thermal: bool) -> RingResult {
    let mut text = edited_example(
        "floating_ring.toml",
        &[
            ("kind = \"semi-floating\"", "kind = \"full-floating\""),
            ("speed_rpm = 20000.0", &format!("speed_rpm = {rpm}")),
            (
                "viscosity = 0.008 ",
                "vogel = { a = 5.0e-5, b = 1100.0, c = -140.0 } ",
            ),
        ],
    );
    if thermal {
        text.push_str("\n[thermal]\nmodel = \"lumped\"\n");
    }
    ring::run(&BearingCase::from_toml(&text).unwrap()).unwrap()
}

/// Isothermal, the ratio rises with speed towards the Petroff value: the outer film's
/// eccentricity under the load brakes the ring most at low speed.
#[test]
fn isothermal_full_floating_ring_speeds_up_towards_petroff() {
    let mut last = 0.0;
    for rpm in ["5000.0", "20000.0", "60000.0"] {
        let r = full_floating(rpm, false);
        println!(
            "full-floating isothermal, 150 N, {rpm} rpm: ratio {:.4}, eps inner {:.4}, outer {:.4}",
            r.ring_speed_ratio, r.inner.eccentricity_ratio, r.outer.eccentricity_ratio
        );
        assert!(r.ring_speed_ratio > last);
        assert!(r.film_temperatures_K == [363.15, 363.15]);
        last = r.ring_speed_ratio;
    }
}

/// With the lumped energy balance (the heat to the oil and, through the ring, between the
/// films; adiabatic shaft and housing) the inner film heats
/// with speed (power ∝ ω², through-flow set by the supply), its viscosity drops, and once the
/// ring has lifted off (above 20 000 rpm here) the ratio falls with speed, in the range
/// reported for turbocharger rings.
#[test]
fn full_floating_ring_slows_relative_to_the_shaft_as_its_inner_film_heats() {
    let mut last = (f64::INFINITY, 0.0);
    for rpm in ["20000.0", "40000.0", "60000.0"] {
        let r = full_floating(rpm, true);
        let [ti, to] = r.film_temperatures_K;
        println!(
            "full-floating, lumped thermal, 150 N, {rpm} rpm: ratio {:.4}, inner {:.1} C, \
             outer {:.1} C, eps inner {:.3}, outer {:.3}",
            r.ring_speed_ratio,
            ti - 273.15,
            to - 273.15,
            r.inner.eccentricity_ratio,
            r.outer.eccentricity_ratio
        );
        assert!(
            (RING_RATIO_RANGE.0..RING_RATIO_RANGE.1).contains(&r.ring_speed_ratio),
            "{}",
            r.ring_speed_ratio
        );
        assert!(r.ring_speed_ratio < last.0, "the ratio falls with speed");
        assert!(ti > last.1 && ti > to, "the inner film heats most");
        last = (r.ring_speed_ratio, ti);
    }
}

/// A semi-floating ring under a heavy load at low speed rests on the housing: the outer film
/// (squeeze only, no rotation) carries nothing statically, so the contact carries the journal
/// load plus the ring's weight, and the outer film is thinner than the onset film.
#[test]
fn heavily_loaded_semi_floating_ring_rests_on_its_contact() {
    let r = solve(&[
        ("load = [0.0, -150.0]", "load = [40.0, -600.0]"),
        ("speed_rpm = 20000.0", "speed_rpm = 3000.0"),
    ]);
    let weight = 0.21 * 9.80665;
    let carried = [
        r.outer.contact_force_N[0] + r.outer.force_N[0],
        r.outer.contact_force_N[1] + r.outer.force_N[1],
    ];
    println!(
        "semi-floating, 600 N, 3000 rpm: outer eps {:.4}, h_min {:.3e} m, contact {:?} N, \
         film {:?} N; inner eps {:.4}",
        r.outer.eccentricity_ratio,
        r.outer.min_film_m,
        r.outer.contact_force_N,
        r.outer.force_N,
        r.inner.eccentricity_ratio
    );
    assert!(r.outer.min_film_m < 2.0e-6 && r.outer.min_film_m > 1.0e-6);
    assert!((carried[0] + 40.0).abs() < 1e-6 * 600.0);
    assert!((carried[1] - 600.0 - weight).abs() < 1e-6 * 600.0);
    assert_eq!(r.ring_speed_ratio, 0.0);
}
