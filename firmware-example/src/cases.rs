// The kernel calls exercised on the target: one table drives the firmware checks, the
// panic-freedom gate and the instruction-count report.
//
// This file is compiled twice: into the firmware library (thumbv7em, `mod cases`) and into
// `build.rs` on the host (`include!`), which evaluates every case with the same kernel code and
// writes the expected results to `OUT_DIR/expected.rs`. It may therefore use only `core` and
// `whirl_kernel`, with absolute paths, and no inner attributes or inner doc comments.
//
// Adding a call: write an `eval` function below and append one `Case` to `CASES`.

use core::fmt;

use whirl_kernel::{
    Boundary, Cavitation, Edges, FilmState, Fluid, Kinematics, ParamError, Pose, PoseRate,
    SolveError, SolveOptions, SolveWorkspace, ThermalClearance, Thrust, ThrustKinematics,
    ThrustPads, TwoPhase, Viscosity, Workspace,
};

/// Number of input and of output slots of a case (unused slots are zero).
pub const SLOTS: usize = 8;

/// Inputs or outputs of a case, f32 as on the target.
pub type Values = [f32; SLOTS];

/// An error returned by a kernel call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KernelError {
    /// A parameter failed validation.
    Param(ParamError),
    /// A film solve failed.
    Solve(SolveError),
}

impl From<ParamError> for KernelError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

impl From<SolveError> for KernelError {
    fn from(e: SolveError) -> Self {
        Self::Solve(e)
    }
}

impl fmt::Display for KernelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Param(e) => write!(f, "{e}"),
            Self::Solve(e) => write!(f, "{e}"),
        }
    }
}

/// One kernel entry point on fixed inputs.
pub struct Case {
    /// Name printed by the firmware and in the instruction-count report.
    pub name: &'static str,
    /// Fixed inputs, SI units (the meaning of each slot is documented at the `eval` function).
    pub inputs: Values,
    /// Name and unit of each output slot that is checked, in order.
    pub outputs: &'static [&'static str],
    /// The kernel call. Only array slots with constant indices: no panic paths of its own.
    pub eval: fn(&Values) -> Result<Values, KernelError>,
}

/// Pads `x` with zeros to [`SLOTS`] values (a compile error if `N > SLOTS`).
pub const fn pad<const N: usize>(x: [f32; N]) -> Values {
    let mut out = [0.0; SLOTS];
    let mut k = 0;
    while k < N {
        out[k] = x[k];
        k += 1;
    }
    out
}

/// The table. The firmware measures and checks the cases in this order.
pub const CASES: &[Case] = &[
    Case {
        name: "vogel_viscosity",
        inputs: pad([5.0e-5, 900.0, -160.0, OIL_TEMPERATURE]),
        outputs: &["eta (Pa s)"],
        eval: vogel_viscosity,
    },
    Case {
        name: "fluid_validate",
        inputs: pad([860.0, 2000.0, 5.0e-5, 900.0, -160.0, OIL_TEMPERATURE]),
        outputs: &["valid (1)"],
        eval: fluid_validate,
    },
    Case {
        name: "two_phase_new_saturation",
        inputs: pad([1.0e5, 293.15, 0.01, 0.085, OIL_TEMPERATURE]),
        outputs: &["p_sat (Pa)"],
        eval: two_phase_new_saturation,
    },
    Case {
        name: "two_phase_fraction",
        inputs: pad([1.0e5, 293.15, 0.01, 0.085, 0.6e5, OIL_TEMPERATURE]),
        outputs: &["F (-)", "dF/dp (1/Pa)"],
        eval: two_phase_fraction,
    },
    Case {
        name: "two_phase_pressure_related",
        inputs: pad([1.0e5, 293.15, 0.01, 0.085, 0.6e5, OIL_TEMPERATURE]),
        outputs: &["F_D (1/Pa)"],
        eval: two_phase_pressure_related,
    },
    Case {
        name: "thermal_clearance",
        inputs: pad([2.0e-3, 293.15, 19.0e-6, 12.0e-6, 1.0, OIL_TEMPERATURE, 0.01]),
        outputs: &["psi (-)", "c (m)"],
        eval: thermal_clearance,
    },
    Case {
        name: "film_journal_new",
        inputs: pad([0.0]),
        outputs: &["c_mean (m)"],
        eval: film_journal_new,
    },
    Case {
        name: "film_solve_cold",
        inputs: pad([0.2, -0.5, 2.0e4, OIL_TEMPERATURE]),
        outputs: &["F_X (N)", "F_Y (N)", "h_min (m)", "F_min (-)", "iterations"],
        eval: film_solve_cold,
    },
    Case {
        name: "film_solve_warm",
        inputs: pad([0.202, -0.505, 2.0e4, OIL_TEMPERATURE]),
        outputs: &["F_X (N)", "F_Y (N)", "h_min (m)", "F_min (-)", "iterations"],
        eval: film_solve_warm,
    },
    Case {
        name: "thrust_new",
        inputs: pad([0.0]),
        outputs: &["c_mean (m)"],
        eval: thrust_new,
    },
    Case {
        name: "thrust_solve_cold",
        inputs: pad([0.0, 2.0e-4, -1.0e-4, THRUST_OMEGA, THRUST_TEMPERATURE]),
        outputs: THRUST_OUTPUTS,
        eval: thrust_solve_cold,
    },
    Case {
        name: "thrust_solve_warm",
        inputs: pad([0.12e-6, 2.02e-4, -1.01e-4, THRUST_OMEGA, THRUST_TEMPERATURE]),
        outputs: THRUST_OUTPUTS,
        eval: thrust_solve_warm,
    },
];

/// Oil temperature of the demo, K (80 °C, a warm turbocharger bearing feed).
const OIL_TEMPERATURE: f32 = 353.15;

/// Vogel viscosity (S 31). Inputs: `[a (Pa s), b (K), c (K), T (K)]`.
fn vogel_viscosity(x: &Values) -> Result<Values, KernelError> {
    let law = Viscosity::Vogel { a: x[0], b: x[1], c: x[2] };
    Ok(pad([law.at(x[3])]))
}

/// Lubricant validation. Inputs: `[rho (kg/m3), c_p (J/(kg K)), a, b, c, T (K)]`.
fn fluid_validate(x: &Values) -> Result<Values, KernelError> {
    let fluid = Fluid {
        density: x[0],
        specific_heat: x[1],
        conductivity: 0.13,
        viscosity: Viscosity::Vogel { a: x[2], b: x[3], c: x[4] },
    };
    fluid.validate_at(x[5])?;
    Ok(pad([1.0]))
}

/// Validated two-phase model and its saturation pressure.
/// Inputs: `[p0 (Pa), T0 (K), r_B0 (-), alpha_B (-), T (K)]`.
fn two_phase_new_saturation(x: &Values) -> Result<Values, KernelError> {
    let oil = TwoPhase::new(x[0], x[1], x[2], x[3])?;
    Ok(pad([oil.saturation_pressure(x[4])]))
}

/// Lubricant fraction and its pressure derivative (S 17), below saturation.
/// Inputs: `[p0 (Pa), T0 (K), r_B0 (-), alpha_B (-), p (Pa), T (K)]`.
fn two_phase_fraction(x: &Values) -> Result<Values, KernelError> {
    let oil = TwoPhase { p0: x[0], t0: x[1], r_b0: x[2], alpha_b: x[3] };
    let fraction = oil.fraction(x[4], x[5]);
    Ok(pad([fraction.f, fraction.df_dp]))
}

/// Pressure-related fraction F_D = F/p (S 18). Inputs as [`two_phase_fraction`].
fn two_phase_pressure_related(x: &Values) -> Result<Values, KernelError> {
    let oil = TwoPhase { p0: x[0], t0: x[1], r_b0: x[2], alpha_b: x[3] };
    Ok(pad([oil.pressure_related(x[4], x[5])]))
}

/// Thermal clearance (S 32).
/// Inputs: `[psi_ref (-), T_ref (K), alpha_H (1/K), alpha_S (1/K), d_S/d_H (-), T (K), R (m)]`.
fn thermal_clearance(x: &Values) -> Result<Values, KernelError> {
    let model = ThermalClearance {
        relative_clearance_ref: x[0],
        temperature_ref: x[1],
        expansion_bore: x[2],
        expansion_journal: x[3],
        diameter_ratio: x[4],
    };
    Ok(pad([model.relative_clearance(x[5]), model.clearance(x[5], x[6])]))
}

/// Grid of the demo film: 32 cells around, 8 nodes across (the condition-monitoring size).
const FILM_NX: usize = 32;
/// Axial nodes of the demo film.
const FILM_NY: usize = 8;

/// Scratch memory of the demo film (29.6 KiB in f32, 2 KiB of it the room for a temperature
/// field and its viscosities, which every workspace carries): a `static`, so no stack frame
/// holds it; all zero, so it lives in .bss, not in the flash image. The firmware only
/// solves, so it holds the Newton memory alone (a full `Workspace` adds the coefficients'
/// scratch, 51 KiB more at this grid).
static mut FILM_WORKSPACE: SolveWorkspace<f32, FILM_NX, FILM_NY> = Workspace::solve_only();
/// State of the demo film (pressure and the lubricant contents of two steps, 3 KiB in f32).
static mut FILM_STATE: FilmState<f32, FILM_NX, FILM_NY> = FilmState::new(1.0e5);

/// The film's memory budget (state + workspace at 32 x 8 in f32, 32.6 KiB), checked at
/// compile time (32 KiB until the workspace carried a temperature field).
const FILM_MEMORY_BUDGET: usize = 33 * 1024;
const _: () = assert!(
    core::mem::size_of::<SolveWorkspace<f32, FILM_NX, FILM_NY>>()
        + core::mem::size_of::<FilmState<f32, FILM_NX, FILM_NY>>()
        <= FILM_MEMORY_BUDGET
);

/// Inner film of a seed-like floating ring (`whirl_kernel::fixtures::seed_inner_film`,
/// two-phase), solved quasi-statically at the journal position `(e_X, e_Y) = (x0, x1)·c_l`
/// (c_l = 30 µm) and journal speed `x2` (rad/s) at temperature `x3` (K), from the state left
/// by the previous film case (`cold`: from a reset state).
/// Outputs: film force (N), smallest gap (m), smallest lubricant fraction, Newton iterations.
fn film_solve(x: &Values, cold: bool) -> Result<Values, KernelError> {
    let journal = whirl_kernel::fixtures::seed_inner_film::<f32, _, FILM_NX, FILM_NY>(
        whirl_kernel::fixtures::two_phase(),
    )?;
    #[allow(
        unsafe_code,
        reason = "the one mutable borrow of the static film memory: the firmware and the build \
                  script are single-threaded and run the cases one at a time, so no other \
                  reference to FILM_STATE or FILM_WORKSPACE is live while these are"
    )]
    // SAFETY: see the reason above; the borrows end when this function returns.
    let (state, ws) = unsafe {
        (
            &mut *core::ptr::addr_of_mut!(FILM_STATE),
            &mut *core::ptr::addr_of_mut!(FILM_WORKSPACE),
        )
    };
    if cold {
        state.reset();
    }
    let c = 30.0e-6;
    let kin = Kinematics {
        pose: Pose { ex: x[0] * c, ey: x[1] * c, gx: 0.0, gy: 0.0 },
        rate: PoseRate::default(),
        omega_journal: x[2],
        omega_bushing: 0.0,
        temperature: x[3],
    };
    let out = journal.solve(state, ws, &kin, &SolveOptions::default())?;
    Ok(pad([
        out.force[0],
        out.force[1],
        out.h_min,
        out.fraction_min,
        f32::from(out.info.iterations),
    ]))
}

/// Builds the demo film alone (validation and sampling of the bore on the grid), to separate
/// its cost from the solves' (each film case builds it too). Output: its mean clearance.
fn film_journal_new(_: &Values) -> Result<Values, KernelError> {
    let journal = whirl_kernel::fixtures::seed_inner_film::<f32, _, FILM_NX, FILM_NY>(
        whirl_kernel::fixtures::two_phase(),
    )?;
    Ok(pad([journal.mean_clearance()]))
}

/// [`film_solve`] from a reset (cold) state.
fn film_solve_cold(x: &Values) -> Result<Values, KernelError> {
    film_solve(x, true)
}

/// [`film_solve`] warm-started from the previous case's solution after a 1 % journal move.
fn film_solve_warm(x: &Values) -> Result<Values, KernelError> {
    film_solve(x, false)
}

/// Pads of the demo thrust bearing.
const THRUST_PADS: usize = 8;
/// Cells of the demo thrust film over one pad pitch of 45°: 4.5° each, so the 10° feed
/// groove holds 2 nodes and the pad 8 cells (the seed's grid has 30 cells per pitch).
const THRUST_NX: usize = 10;
/// Radial nodes of the demo thrust film (the seed's grid has 12).
const THRUST_NY: usize = 6;
/// Runner speed of the demo thrust bearing, rad/s (60 000 rpm).
const THRUST_OMEGA: f32 = 6283.1855;
/// Film temperature of the demo thrust bearing, K (that of the kernel's test fixtures; the
/// oil is isoviscous, so it sets the two-phase model's saturation pressure only).
const THRUST_TEMPERATURE: f32 = 323.15;
/// Outputs of the thrust solves.
const THRUST_OUTPUTS: &[&str] = &[
    "F_z (N)",
    "M_X (N m)",
    "M_Y (N m)",
    "T_f (N m)",
    "P_loss (W)",
    "h_min (m)",
    "F_min (-)",
    "iterations",
];

/// Scratch memory of the demo thrust film, one pad's grid (6.0 KiB in f32 at 10 x 6, 0.5 KiB
/// of it the room for a temperature field): a
/// `static` in .bss as [`FILM_WORKSPACE`], one for all pads (they are solved one after the
/// other), solve-only (a full `Workspace` adds 12 KiB of coefficient scratch).
static mut THRUST_WORKSPACE: SolveWorkspace<f32, THRUST_NX, THRUST_NY> = Workspace::solve_only();
/// States of the demo thrust film, one per pad (744 B each in f32 at 10 x 6, 5.8 KiB for the
/// 8 pads; .data, as [`FILM_STATE`]).
static mut THRUST_STATES: [FilmState<f32, THRUST_NX, THRUST_NY>; THRUST_PADS] =
    [FilmState::new(1.0e5); THRUST_PADS];

/// The thrust film's memory budget (8 states + one workspace at 10 x 6 in f32, 11.9 KiB),
/// checked at compile time.
const THRUST_MEMORY_BUDGET: usize = 12 * 1024;
const _: () = assert!(
    core::mem::size_of::<SolveWorkspace<f32, THRUST_NX, THRUST_NY>>()
        + THRUST_PADS * core::mem::size_of::<FilmState<f32, THRUST_NX, THRUST_NY>>()
        <= THRUST_MEMORY_BUDGET
);

/// The demo thrust bearing: the reference bearing of the kernel's thrust tests
/// (`tests/kernel/thrust.rs`, a small turbocharger-like face) on a reduced grid of 10 x 6 per
/// pad: 8 pads from r = 8 mm to 16 mm, 10° feed grooves 0.2 mm deep at 3 bar, the leading
/// 60 % of each pad tapered by 25 µm, a 12 µm land gap, η = 0.01 Pa s (isoviscous), two-phase
/// cavitation, free-draining edges, centrifugal flow.
fn thrust_bearing() -> Result<Thrust<f32, TwoPhase<f32>, THRUST_NX, THRUST_NY>, KernelError> {
    let pads = ThrustPads::new(
        THRUST_PADS as u8,
        10.0 * core::f32::consts::PI / 180.0,
        0.6,
        25.0e-6,
        12.0e-6,
        2.0e-4,
    )?;
    let fluid = Fluid {
        density: whirl_kernel::fixtures::OIL_DENSITY as f32,
        specific_heat: 1900.0,
        conductivity: whirl_kernel::fixtures::OIL_CONDUCTIVITY as f32,
        viscosity: Viscosity::Constant(0.01),
    };
    let boundary = Boundary {
        ambient_pressure: 1.0e5,
        supply_pressure: 3.0e5,
        edges: Edges::FreeDraining,
    };
    Ok(Thrust::new(
        8.0e-3,
        16.0e-3,
        pads,
        whirl_kernel::fixtures::two_phase(),
        fluid,
        boundary,
        true,
    )?)
}

/// Builds the demo thrust film alone (validation, the pad profile sampled on one pad's grid,
/// the groove edges located), to separate its cost from the solves'. Output: the mean gap of
/// a pad pitch.
fn thrust_new(_: &Values) -> Result<Values, KernelError> {
    Ok(pad([thrust_bearing()?.film().mean_clearance()]))
}

/// The demo thrust bearing (8 pads, 10 x 6 each) solved quasi-statically with the runner at
/// axial displacement `x0` (m) and tilt `(β_X, β_Y) = (x1, x2)` (rad), spinning at `x3`
/// (rad/s), film temperature `x4` (K), from the states left by the previous thrust case
/// (`cold`: from reset states).
/// Outputs: axial force (N), moments M_X, M_Y (N m), friction torque (N m), power loss (W),
/// smallest gap (m), smallest lubricant fraction, most Newton iterations of any pad.
fn thrust_solve(x: &Values, cold: bool) -> Result<Values, KernelError> {
    let bearing = thrust_bearing()?;
    #[allow(
        unsafe_code,
        reason = "the one mutable borrow of the static thrust film memory: the firmware and the \
                  build script are single-threaded and run the cases one at a time, so no other \
                  reference to THRUST_STATES or THRUST_WORKSPACE is live while these are"
    )]
    // SAFETY: see the reason above; the borrows end when this function returns.
    let (states, ws) = unsafe {
        (
            &mut *core::ptr::addr_of_mut!(THRUST_STATES),
            &mut *core::ptr::addr_of_mut!(THRUST_WORKSPACE),
        )
    };
    if cold {
        for state in states.iter_mut() {
            state.reset();
        }
    }
    let kin = ThrustKinematics {
        tilt: [x[1], x[2]],
        ..ThrustKinematics::steady(x[0], x[3], x[4])
    };
    let out = bearing.solve(states, ws, &kin, &SolveOptions::default())?;
    Ok(pad([
        out.axial_force,
        out.moment[0],
        out.moment[1],
        out.friction_torque,
        out.power_loss,
        out.min_film,
        out.min_fraction,
        f32::from(out.info.iterations),
    ]))
}

/// [`thrust_solve`] from reset (cold) states.
fn thrust_solve_cold(x: &Values) -> Result<Values, KernelError> {
    thrust_solve(x, true)
}

/// [`thrust_solve`] warm-started from the previous case's solution after the runner moved
/// axially by 1 % of the land gap and tilted 1 % further.
fn thrust_solve_warm(x: &Values) -> Result<Values, KernelError> {
    thrust_solve(x, false)
}
