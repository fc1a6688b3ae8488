//! `whirl bearing CASE.toml`: one journal film at a prescribed position or at equilibrium.

use crate::SimError;
use crate::bearing::{self, BearingCase, BearingResult};
use clap::Args;
use std::path::PathBuf;

/// Solves one journal film: static equilibrium under `operating.load`, or the film at
/// `operating.position`, and prints eccentricity, attitude angle, Sommerfeld number, film
/// extremes, friction, flows and the 8 linearised coefficients.
///
/// The case format (TOML, SI units) is documented in docs/bearing-case.md; an example is
/// examples/bearing.toml.
#[derive(Args, Debug)]
pub struct BearingArgs {
    /// Case file (TOML).
    pub case: PathBuf,
    /// Print machine-readable JSON on stdout instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command; returns the text to print.
pub fn run(args: &BearingArgs) -> Result<String, SimError> {
    let case = BearingCase::from_file(&args.case)?;
    let r = bearing::run(&case)?;
    if args.json {
        serde_json::to_string_pretty(&r).map_err(|e| SimError::Numerics(e.to_string()))
    } else {
        Ok(table(&r))
    }
}

fn table(r: &BearingResult) -> String {
    let k = r.stiffness_N_per_m;
    let c = r.damping_N_s_per_m;
    format!(
        "whirl bearing: {model} film on a {nx} x {ny} grid ({it} Newton iterations)\n\
         eccentricity ratio       {e:>12.4}\n\
         attitude angle           {att:>12.2} deg\n\
         position (x, y)          {px:>12.4e} {py:>12.4e} m\n\
         film force (x, y)        {fx:>12.4e} {fy:>12.4e} N\n\
         Sommerfeld number        {s:>12.4e}\n\
         minimum film             {h:>12.4e} m\n\
         maximum pressure         {p:>12.4e} Pa (absolute)\n\
         minimum fraction         {f:>12.4}\n\
         friction torque          {t:>12.4e} N m\n\
         power loss               {pl:>12.4e} W\n\
         side flow                {q:>12.4e} m^3/s\n\
         supply flow              {qs:>12.4e} m^3/s\n\
         mass balance error       {mb:>12.2e}\n\
         stiffness  kxx kxy       {k00:>12.4e} {k01:>12.4e} N/m\n\
         \u{20}          kyx kyy       {k10:>12.4e} {k11:>12.4e} N/m\n\
         damping    cxx cxy       {c00:>12.4e} {c01:>12.4e} N s/m\n\
         \u{20}          cyx cyy       {c10:>12.4e} {c11:>12.4e} N s/m",
        model = r.model,
        nx = r.grid[0],
        ny = r.grid[1],
        it = r.iterations,
        e = r.eccentricity_ratio,
        att = r.attitude_angle_deg,
        px = r.position_m[0],
        py = r.position_m[1],
        fx = r.force_N[0],
        fy = r.force_N[1],
        s = r.sommerfeld,
        h = r.min_film_m,
        p = r.max_pressure_Pa,
        f = r.min_fraction,
        t = r.friction_torque_Nm,
        pl = r.power_loss_W,
        q = r.side_flow_m3_s,
        qs = r.supply_flow_m3_s,
        mb = r.mass_balance_rel_error,
        k00 = k[0][0],
        k01 = k[0][1],
        k10 = k[1][0],
        k11 = k[1][1],
        c00 = c[0][0],
        c01 = c[0][1],
        c10 = c[1][0],
        c11 = c[1][1],
    )
}
