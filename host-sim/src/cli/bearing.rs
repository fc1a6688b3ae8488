//! `whirl bearing CASE.toml`: one journal film at a prescribed position or at equilibrium.

use crate::SimError;
use crate::bearing::{self, BearingCase, BearingResult};
use crate::film::FilmReport;
use crate::ring::RingResult;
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
            json(&r)
        } else {
            Ok(ring_table(&r))
        };
    }
    let r = bearing::run(&case)?;
    if args.json { json(&r) } else { Ok(table(&r)) }
}

/// A result as pretty JSON for stdout.
fn json(r: &impl serde::Serialize) -> Result<String, SimError> {
    serde_json::to_string_pretty(r).map_err(|e| SimError::output("stdout (JSON)", e))
}

/// Label column width of the tables: values start at column 26.
const LABEL_WIDTH: usize = 25;

/// One table row: `indent`, the label padded to the label column, the values, the unit
/// (none when empty), a newline.
fn row(t: &mut String, indent: &str, label: &str, values: &str, unit: &str) {
    let w = LABEL_WIDTH - indent.len();
    let line = format!("{indent}{label:<w$}{values} {unit}");
    t.push_str(line.trim_end());
    t.push('\n');
}

/// Two values of a row in the tables' scientific format.
fn pair(v: [f64; 2]) -> String {
    format!("{:>12.4e} {:>12.4e}", v[0], v[1])
}

/// One value of a row in the tables' scientific format.
fn sci(v: f64) -> String {
    format!("{v:>12.4e}")
}

/// The rows of a film's 2x2 stiffness (N/m) and damping (N s/m).
fn coefficient_rows(t: &mut String, f: &FilmReport, indent: &str) {
    let (k, c) = (&f.stiffness_N_per_m, &f.damping_N_s_per_m);
    for (label, m, unit) in [
        (["stiffness kxx kxy", "          kyx kyy"], k, "N/m"),
        (["damping   cxx cxy", "          cyx cyy"], c, "N s/m"),
    ] {
        for (l, r) in label.iter().zip(m.iter()) {
            row(t, indent, l, &pair(*r), unit);
        }
    }
}

fn table(r: &BearingResult) -> String {
    let f = &r.film;
    let mut t = format!(
        "whirl bearing: {} film on a {} x {} grid ({} Newton iterations)\n",
        r.model, r.grid[0], r.grid[1], r.iterations
    );
    let t = &mut t;
    row(
        t,
        "",
        "eccentricity ratio",
        &format!("{:>12.4}", f.eccentricity_ratio),
        "",
    );
    row(
        t,
        "",
        "attitude angle",
        &format!("{:>12.2}", r.attitude_angle_deg),
        "deg",
    );
    row(t, "", "position (x, y)", &pair(f.position_m), "m");
    row(t, "", "film force (x, y)", &pair(f.force_N), "N");
    row(t, "", "Sommerfeld number", &sci(r.sommerfeld), "");
    film_extremes(t, f, "");
    row(t, "", "friction torque", &sci(r.friction_torque_Nm), "N m");
    row(t, "", "power loss", &sci(f.power_loss_W), "W");
    row(t, "", "side flow", &sci(f.side_flow_m3_s), "m^3/s");
    row(t, "", "supply flow", &sci(f.supply_flow_m3_s), "m^3/s");
    row(
        t,
        "",
        "mass balance error",
        &format!("{:>12.2e}", f.mass_balance_rel_error),
        "",
    );
    coefficient_rows(t, f, "");
    t.trim_end().to_string()
}

/// The rows of a film's minimum film, maximum pressure and minimum fraction.
fn film_extremes(t: &mut String, f: &FilmReport, indent: &str) {
    row(t, indent, "minimum film", &sci(f.min_film_m), "m");
    row(
        t,
        indent,
        "maximum pressure",
        &sci(f.max_pressure_Pa),
        "Pa (absolute)",
    );
    row(
        t,
        indent,
        "minimum fraction",
        &format!("{:>12.4}", f.min_fraction),
        "",
    );
}

fn ring_table(r: &RingResult) -> String {
    let mut t = format!(
        "whirl bearing: {} ring, {} films, {:.0} rpm, load ({:.4e}, {:.4e}) N\n",
        r.kind, r.model, r.speed_rpm, r.load_N[0], r.load_N[1]
    );
    let t = &mut t;
    let ratio = format!("{:>12.1}", r.ring_speed_rpm);
    row(
        t,
        "",
        "ring speed",
        &ratio,
        &format!("rpm (ratio {:.4})", r.ring_speed_ratio),
    );
    let temps = format!(
        "{:>12.2} {:>12.2}",
        r.film_temperatures_K[0], r.film_temperatures_K[1]
    );
    row(t, "", "film temperatures", &temps, "K (inner, outer)");
    let shaft = pair(r.shaft_position_m);
    row(
        t,
        "",
        "shaft position (x, y)",
        &shaft,
        "m (from the housing centre)",
    );
    for (name, f) in [("inner", &r.inner), ("outer", &r.outer)] {
        t.push_str(&format!("{name} film\n"));
        let i = "  ";
        row(
            t,
            i,
            "eccentricity ratio",
            &format!("{:>12.4}", f.eccentricity_ratio),
            "",
        );
        row(t, i, "position (x, y)", &pair(f.position_m), "m");
        row(t, i, "film force (x, y)", &pair(f.force_N), "N");
        row(t, i, "contact force (x, y)", &pair(f.contact_force_N), "N");
        film_extremes(t, f, i);
        // A ring at rest: print 0, not -0.
        row(t, i, "power loss", &sci(f.power_loss_W + 0.0), "W");
        row(t, i, "side flow", &sci(f.side_flow_m3_s), "m^3/s");
        let flows = pair([f.supply_flow_m3_s, f.channel_flow_m3_s]);
        row(t, i, "groove / channel flow", &flows, "m^3/s");
        coefficient_rows(t, f, i);
    }
    let channels: Vec<String> = r
        .channel_flows_m3_s
        .iter()
        .map(|q| format!("{q:.4e}"))
        .collect();
    row(t, "", "channel flows", &channels.join(" "), "m^3/s");
    row(
        t,
        "",
        "oil supplied",
        &sci(r.supply_flow_m3_s),
        "m^3/s (outer groove + channels)",
    );
    row(
        t,
        "",
        "side flow, both films",
        &sci(r.side_flow_m3_s),
        "m^3/s",
    );
    row(
        t,
        "",
        "oil balance error",
        &format!("{:>12.2e}", r.oil_balance_rel_error),
        "",
    );
    row(t, "", "power loss, both films", &sci(r.power_loss_W), "W");
    t.trim_end().to_string()
}
