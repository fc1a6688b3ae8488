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
    if case.ring.is_some() {
        case.validate()?;
        let r = crate::ring::run(&case)?;
        return if args.json {
            serde_json::to_string_pretty(&r).map_err(|e| SimError::Numerics(e.to_string()))
        } else {
            Ok(ring_table(&r))
        };
    }
    let r = bearing::run(&case)?;
    if args.json {
        serde_json::to_string_pretty(&r).map_err(|e| SimError::Numerics(e.to_string()))
    } else {
        Ok(table(&r))
    }
}

fn table(r: &BearingResult) -> String {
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
         {coef}",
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
        coef = coefficient_rows(&r.stiffness_N_per_m, &r.damping_N_s_per_m, "").trim_end(),
    )
}

/// The four table rows of a film's 2×2 stiffness (N/m) and damping (N s/m), values from
/// column 26 on, each line starting with `indent` and ending with a newline.
fn coefficient_rows(k: &[[f64; 2]; 2], c: &[[f64; 2]; 2], indent: &str) -> String {
    let w = 25 - indent.len();
    let mut t = String::new();
    for (label, m, unit) in [
        (["stiffness kxx kxy", "          kyx kyy"], k, "N/m"),
        (["damping   cxx cxy", "          cyx cyy"], c, "N s/m"),
    ] {
        for (l, row) in label.iter().zip(m.iter()) {
            t += &format!(
                "{indent}{l:<w$}{:>12.4e} {:>12.4e} {unit}\n",
                row[0], row[1]
            );
        }
    }
    t
}

fn ring_table(r: &crate::ring::RingResult) -> String {
    use std::fmt::Write;
    let mut t = format!(
        "whirl bearing: {kind} ring, {model} films, {rpm:.0} rpm, load ({lx:.4e}, {ly:.4e}) N\n\
         ring speed               {rs:>12.1} rpm (ratio {ratio:.4})\n\
         film temperatures        {ti:>12.2} {to:>12.2} K (inner, outer)\n\
         shaft position (x, y)    {sx:>12.4e} {sy:>12.4e} m (from the housing centre)\n",
        kind = r.kind,
        model = r.model,
        rpm = r.speed_rpm,
        lx = r.load_N[0],
        ly = r.load_N[1],
        rs = r.ring_speed_rpm,
        ratio = r.ring_speed_ratio,
        ti = r.film_temperatures_K[0],
        to = r.film_temperatures_K[1],
        sx = r.shaft_position_m[0],
        sy = r.shaft_position_m[1],
    );
    for (name, f) in [("inner", &r.inner), ("outer", &r.outer)] {
        let _ = write!(
            t,
            "{name} film\n\
             \u{20} eccentricity ratio     {e:>12.4}\n\
             \u{20} position (x, y)        {px:>12.4e} {py:>12.4e} m\n\
             \u{20} film force (x, y)      {fx:>12.4e} {fy:>12.4e} N\n\
             \u{20} contact force (x, y)   {cx:>12.4e} {cy:>12.4e} N\n\
             \u{20} minimum film           {h:>12.4e} m\n\
             \u{20} maximum pressure       {p:>12.4e} Pa (absolute)\n\
             \u{20} minimum fraction       {fm:>12.4}\n\
             \u{20} power loss             {pl:>12.4e} W\n\
             \u{20} side flow              {q:>12.4e} m^3/s\n\
             \u{20} groove / channel flow  {qs:>12.4e} {qc:>12.4e} m^3/s\n\
             {coef}",
            e = f.eccentricity_ratio,
            px = f.position_m[0],
            py = f.position_m[1],
            fx = f.force_N[0],
            fy = f.force_N[1],
            cx = f.contact_force_N[0],
            cy = f.contact_force_N[1],
            h = f.min_film_m,
            p = f.max_pressure_Pa,
            fm = f.min_fraction,
            pl = f.power_loss_W + 0.0, // a ring at rest: print 0, not -0
            q = f.side_flow_m3_s,
            qs = f.supply_flow_m3_s,
            qc = f.channel_flow_m3_s,
            coef = coefficient_rows(&f.stiffness_N_per_m, &f.damping_N_s_per_m, "  "),
        );
    }
    let _ = write!(
        t,
        "channel flows            {ch} m^3/s\n\
         oil supplied             {qs:>12.4e} m^3/s (outer groove + channels)\n\
         side flow, both films    {q:>12.4e} m^3/s\n\
         oil balance error        {mb:>12.2e}\n\
         power loss, both films   {pl:>12.4e} W",
        ch = r
            .channel_flows_m3_s
            .iter()
            .map(|q| format!("{q:.4e}"))
            .collect::<Vec<_>>()
            .join(" "),
        qs = r.supply_flow_m3_s,
        q = r.side_flow_m3_s,
        mb = r.oil_balance_rel_error,
        pl = r.power_loss_W,
    );
    t
}
