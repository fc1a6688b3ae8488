//! The monitor's load estimate from the static position, on the reference films: the
//! Jeffcott example's plain bearing (`examples/jeffcott.toml`, flooded edges) and the
//! reference turbocharger's inner film as a journal in a fixed bore (three lobes, three
//! grooves at 3 bar, free-draining edges; as `tests/validation/kernel_vs_full.rs`), each at
//! two speeds and two loads, isothermal (the load estimate on its own; the thermal balance
//! is the kernel's, validated in `tests/kernel/thermal.rs`).
//!
//! The reference is the host's full model, `whirl bearing` at 80x13 in f64: its equilibrium
//! under the load `W` gives the position; the monitor's [`FilmModel`] at a reduced grid in f32
//! (the firmware's 24x6 for the plain bore, 32x8 for the grooved one) solves the film at that position and must return `W`
//! within [`LOAD_RTOL`]. Both sides solve the same Reynolds equation, so the difference is
//! the reduced grid and the precision: what a monitor built on the reduced film gets wrong.

use whirl_kernel::{
    AxialGroove, Boundary, Edges, Fluid, Gap, Grid, Grooved, Journal, Multilobe, PlainBore,
    TwoPhase, Viscosity,
};
use whirl_monitor::{FilmModel, ModelInput};
use whirl_sim::bearing::{self, BearingCase};

/// The monitor model's grid for a plain bore: the firmware's
/// (`firmware-example/src/recording.rs`), 24 cells around, 6 nodes across.
const PLAIN_NX: usize = 24;
const PLAIN_NY: usize = 6;
/// The grid for a grooved bore: a 12° feed groove must hold a node, so cells of at most 12°
/// (32 around), 8 across (the host's `whirl monitor` and the run-up's quick preset).
const GROOVED_NX: usize = 32;
const GROOVED_NY: usize = 8;

/// The acceptance: the load within 5 % of the true static load.
const LOAD_RTOL: f64 = 0.05;

/// The film temperature of every case, K.
const TEMPERATURE: f64 = 353.15;

struct Spec {
    name: &'static str,
    radius: f64,
    width: f64,
    clearance: f64,
    /// `(lobes, preload, first lobe deg)`.
    lobes: Option<(u8, f64, f64)>,
    /// `(centre deg, span deg, length m)` of each feed groove, 0.2 mm deep.
    grooves: &'static [(f64, f64, f64)],
    supply_pressure: f64,
    viscosity: f64,
    free_draining: bool,
    speeds: [f64; 2],
    loads: [f64; 2],
}

/// The Jeffcott example's bearings: R 12.5 mm, B 12.5 mm, c 40 µm, 15 mPa s, flooded; a
/// bearing of the 10 kg rotor carries ~60 N.
const JEFFCOTT: Spec = Spec {
    name: "jeffcott",
    radius: 0.0125,
    width: 0.0125,
    clearance: 4.0e-5,
    lobes: None,
    grooves: &[],
    supply_pressure: 1.0e5,
    viscosity: 0.015,
    free_draining: false,
    speeds: [3000.0, 9000.0],
    loads: [30.0, 120.0],
};

/// The reference turbocharger's inner film (`examples/turbocharger.toml`) in a fixed bore,
/// its oil at 90 °C (8 mPa s).
const TURBO_INNER: Spec = Spec {
    name: "turbocharger inner film",
    radius: 0.0225,
    width: 0.020,
    clearance: 4.0e-5,
    lobes: Some((3, 0.3, 90.0)),
    grooves: &[
        (30.0, 12.0, 0.008),
        (150.0, 12.0, 0.008),
        (270.0, 12.0, 0.008),
    ],
    supply_pressure: 3.0e5,
    viscosity: 0.008,
    free_draining: true,
    speeds: [20000.0, 40000.0],
    loads: [60.0, 150.0],
};

impl Spec {
    /// The `whirl bearing` case (80x13, isothermal, load downwards).
    fn case(&self, rpm: f64, load: f64) -> String {
        let mut t = format!(
            "[geometry]\nradius = {}\nwidth = {}\nclearance = {}\n",
            self.radius, self.width, self.clearance
        );
        if let Some((n, pre, first)) = self.lobes {
            t += &format!(
                "multilobe = {{ lobes = {n}, preload = {pre}, first_lobe_deg = {first} }}\n"
            );
        }
        for (c, sp, l) in self.grooves {
            t += &format!(
                "[[geometry.axial_groove]]\ncenter_deg = {c}\nspan_deg = {sp}\nlength = {l}\ndepth = 2.0e-4\n"
            );
        }
        let edges = if self.free_draining {
            "free-draining"
        } else {
            "ambient"
        };
        t += &format!(
            "[fluid]\ndensity = 850.0\nspecific_heat = 2000.0\ntemperature = {TEMPERATURE}\n\
             viscosity = {}\n[operating]\nspeed_rpm = {rpm}\nload = [0.0, {}]\n\
             ambient_pressure = 1.0e5\nsupply_pressure = {}\n[cavitation]\n\
             model = \"two-phase\"\nbunsen = 0.085\nbubble_content = 0.01\n\
             reference_pressure = 1.0e5\nedges = \"{edges}\"\n[grid]\nnx = 80\nny = 13\n",
            self.viscosity, -load, self.supply_pressure
        );
        t
    }

    /// The monitor's film: the same bearing at the model grid in f32.
    fn estimate(&self, position: [f64; 2], rpm: f64) -> whirl_monitor::FilmEstimate {
        if self.grooves.is_empty() {
            self.estimate_on::<PLAIN_NX, PLAIN_NY>(position, rpm)
        } else {
            self.estimate_on::<GROOVED_NX, GROOVED_NY>(position, rpm)
        }
    }

    fn estimate_on<const NX: usize, const NY: usize>(
        &self,
        position: [f64; 2],
        rpm: f64,
    ) -> whirl_monitor::FilmEstimate {
        let c = self.clearance as f32;
        match self.lobes {
            None => self.estimate_with::<_, NX, NY>(PlainBore::new(c).unwrap(), position, rpm),
            Some((n, pre, first)) => {
                let bore = Multilobe::new(n, c, pre as f32, (first as f32).to_radians()).unwrap();
                self.estimate_with::<_, NX, NY>(bore, position, rpm)
            }
        }
    }

    fn estimate_with<G: Gap<f32>, const NX: usize, const NY: usize>(
        &self,
        bore: G,
        position: [f64; 2],
        rpm: f64,
    ) -> whirl_monitor::FilmEstimate {
        let grooves: Vec<AxialGroove<f32>> = self
            .grooves
            .iter()
            .map(|&(centre, span, length)| AxialGroove {
                centre: (centre as f32).to_radians(),
                span: (span as f32).to_radians(),
                length: length as f32,
                depth: 2.0e-4,
            })
            .collect();
        let gap = Grooved {
            bore,
            grooves: &grooves,
        };
        let fluid = Fluid {
            density: 850.0f32,
            specific_heat: 2000.0,
            conductivity: 0.13,
            viscosity: Viscosity::Constant(self.viscosity as f32),
        };
        let boundary = Boundary {
            ambient_pressure: 1.0e5f32,
            supply_pressure: self.supply_pressure as f32,
            edges: if self.free_draining {
                Edges::FreeDraining
            } else {
                Edges::Ambient
            },
        };
        let cav = TwoPhase::new(1.0e5f32, 293.15, 0.01, 0.085).unwrap();
        let film = Journal::<f32, _, NX, NY>::new(
            Grid::new(self.radius as f32, self.width as f32).unwrap(),
            &gap,
            cav,
            fluid,
            boundary,
        )
        .unwrap();
        let mut model = Box::new(FilmModel::<NX, NY>::new());
        let input = ModelInput {
            position: [position[0] as f32, position[1] as f32],
            speed_rpm: rpm as f32,
            temperature: TEMPERATURE as f32,
        };
        model.update(&film, &input).unwrap()
    }
}

/// The largest load error of `spec` over its speeds and loads, with each case printed; the
/// error of each case is also expressed as the position error that would explain it (the
/// force error over the estimate's largest stiffness entry), m.
fn load_errors(spec: &Spec) -> (f64, f64) {
    let (mut worst, mut worst_position) = (0.0f64, 0.0f64);
    for &rpm in &spec.speeds {
        for &load in &spec.loads {
            let full =
                bearing::run(&BearingCase::from_toml(&spec.case(rpm, load)).unwrap()).unwrap();
            let est = spec.estimate(full.film.position_m, rpm);
            // The load is downwards (−y): the estimate's vector against [0, −W].
            let df = ((est.load[0] as f64).powi(2) + (est.load[1] as f64 + load).powi(2)).sqrt();
            let err = df / load;
            let k = est
                .stiffness
                .iter()
                .flatten()
                .fold(0.0f32, |m, v| m.max(v.abs())) as f64;
            eprintln!(
                "{:<24} {rpm:>6} rpm {load:>5} N: eps {:.3}, estimate ({:+.2}, {:+.2}) N, \
                 error {:.2} % (a position error of {:.3} um), h_min {:.2} um (full {:.2})",
                spec.name,
                full.film.eccentricity_ratio,
                est.load[0],
                est.load[1],
                100.0 * err,
                1e6 * df / k,
                1e6 * est.min_film,
                1e6 * full.film.min_film_m,
            );
            worst = worst.max(err);
            worst_position = worst_position.max(df / k);
        }
    }
    (worst, worst_position)
}

/// The plain bearing at the firmware's grid: within the 5 % (measured: 3.6 % at
/// worst, the light load at the high speed, ε = 0.13).
#[test]
fn plain_bearing_load_within_5_percent() {
    let (worst, _) = load_errors(&JEFFCOTT);
    eprintln!("largest load error {:.2} %", 100.0 * worst);
    assert!(worst < LOAD_RTOL, "largest load error {worst}");
}

/// The preloaded three-lobe, three-groove film does NOT meet the 5 %: it carries 60-150 N at
/// eccentricities of 0.01-0.05 (0.4-2 µm), where its load is the small difference of the
/// lobes' large opposing forces, and the reduced grid (32x8: the 12° grooves on 11.25°
/// cells) moves that difference by up to 17 % (measured; 48x10 14 %, 64x8 10 %: the grid
/// converges slowly). Expressed as the position error that explains it, the estimate is
/// within [`LOBED_POSITION_TOL`] of the full model: what the probes must resolve anyway.
/// The bound [`LOBED_LOAD_RTOL`] is the measured 17 % with a fifth of margin, so a change that
/// degrades the reduced film fails.
#[test]
fn lobed_bearing_load_error_bounded() {
    const LOBED_LOAD_RTOL: f64 = 0.20;
    const LOBED_POSITION_TOL: f64 = 0.1e-6;
    let (worst, position) = load_errors(&TURBO_INNER);
    eprintln!(
        "largest load error {:.2} %, as a position {:.3} um",
        100.0 * worst,
        1e6 * position
    );
    assert!(worst < LOBED_LOAD_RTOL, "largest load error {worst}");
    assert!(
        position < LOBED_POSITION_TOL,
        "as a position error {position} m"
    );
}
