//! `whirl bearing CASE.toml`: one journal film at a prescribed position or at equilibrium.

use crate::SimError;
use crate::bearing::{self, BearingCase, BearingResult};
use crate::film::{FilmReport, REYNOLDS_WARNING};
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
    run_case(&BearingCase::from_file(&args.case)?, args.json)
}

/// Solves a loaded case (a journal film, or a floating ring when it has `[ring]`) and
/// returns what `whirl bearing` prints: the JSON of `--json` when `json`, else the table.
/// Warnings go to stderr. The Python package calls this too, so its results are the
/// command's to the last bit.
pub fn run_case(case: &BearingCase, json: bool) -> Result<String, SimError> {
    if case.ring.is_some() {
        case.validate()?;
        let r = crate::ring::run(case)?;
        warn_inertia("inner", &r.inner);
        warn_inertia("outer", &r.outer);
        return if json {
            self::json(&r)
        } else {
            Ok(ring_table(&r))
        };
    }
    let r = bearing::run(case)?;
    warn_inertia("journal", &r.film);
    if json { self::json(&r) } else { Ok(table(&r)) }
}

/// A warning on stderr when a film's modified Reynolds number exceeds
/// [`REYNOLDS_WARNING`] (the result is still printed).
fn warn_inertia(name: &str, f: &FilmReport) {
    if f.modified_reynolds > REYNOLDS_WARNING {
        eprintln!(
            "whirl: warning: {name} film: modified Reynolds number {:.2} > {REYNOLDS_WARNING}: its \
             fluid inertia, which the Reynolds equation neglects, is not small",
            f.modified_reynolds
        );
    }
    if f.unsettled_edges > 0 {
        eprintln!(
            "whirl: warning: {name} film: {} edge nodes sit on the free-draining switch (their \
             condition disagrees with the converged pressure next to them); the result holds \
             for the conditions the solver kept",
            f.unsettled_edges
        );
    }
}

/// A result as pretty JSON for stdout.
fn json(r: &impl serde::Serialize) -> Result<String, SimError> {
    serde_json::to_string_pretty(r).map_err(|e| SimError::output("stdout (JSON)", e))
}

/// Label column width of the tables: values start at column 26.
const LABEL_WIDTH: usize = 25;

/// Table rows `(label, values, unit)`: each line is `indent`, the label padded to the label
/// column, the values and the unit (none when empty).
fn rows(t: &mut String, indent: &str, rows: &[(&str, String, &str)]) {
    let w = LABEL_WIDTH - indent.len();
    for (label, values, unit) in rows {
        let line = format!("{indent}{label:<w$}{values} {unit}");
        t.push_str(line.trim_end());
        t.push('\n');
    }
}

/// Two values of a row in the tables' scientific format.
fn pair(v: [f64; 2]) -> String {
    format!("{:>12.4e} {:>12.4e}", v[0], v[1])
}

/// One value of a row in the tables' scientific format.
fn sci(v: f64) -> String {
    format!("{v:>12.4e}")
}

/// One value with `d` decimals, right-aligned in the value column.
fn fixed(v: f64, d: usize) -> String {
    format!("{v:>12.d$}")
}

/// The rows of a film's 2x2 stiffness (N/m) and damping (N s/m).
fn coefficient_rows(f: &FilmReport) -> [(&'static str, String, &'static str); 4] {
    let (k, c) = (&f.stiffness_N_per_m, &f.damping_N_s_per_m);
    [
        ("stiffness kxx kxy", pair(k[0]), "N/m"),
        ("          kyx kyy", pair(k[1]), "N/m"),
        ("damping   cxx cxy", pair(c[0]), "N s/m"),
        ("          cyx cyy", pair(c[1]), "N s/m"),
    ]
}

/// The rows of a film's minimum film, maximum pressure, minimum fraction and modified
/// Reynolds number.
fn extreme_rows(f: &FilmReport) -> [(&'static str, String, &'static str); 5] {
    [
        ("minimum film", sci(f.min_film_m), "m"),
        ("maximum pressure", sci(f.max_pressure_Pa), "Pa (absolute)"),
        ("minimum fraction", fixed(f.min_fraction, 4), "(whole film)"),
        (
            "  interior nodes",
            fixed(f.min_fraction_interior, 4),
            "(edges excluded)",
        ),
        ("modified Reynolds Re*", fixed(f.modified_reynolds, 4), ""),
    ]
}

fn table(r: &BearingResult) -> String {
    let f = &r.film;
    let mut t = format!(
        "whirl bearing: {} film on a {} x {} grid ({} Newton iterations)\n",
        r.model, r.grid[0], r.grid[1], r.iterations
    );
    rows(
        &mut t,
        "",
        &[
            ("eccentricity ratio", fixed(f.eccentricity_ratio, 4), ""),
            ("attitude angle", fixed(r.attitude_angle_deg, 2), "deg"),
            ("position (x, y)", pair(f.position_m), "m"),
            ("film force (x, y)", pair(f.force_N), "N"),
            ("Sommerfeld number", sci(r.sommerfeld), ""),
        ],
    );
    rows(&mut t, "", &extreme_rows(f));
    rows(
        &mut t,
        "",
        &[
            ("friction torque", sci(r.friction_torque_Nm), "N m"),
            ("power loss", sci(f.power_loss_W), "W"),
            ("side flow", sci(f.side_flow_m3_s), "m^3/s"),
            ("supply flow", sci(f.supply_flow_m3_s), "m^3/s"),
            (
                "mass balance error",
                format!("{:>12.2e}", f.mass_balance_rel_error),
                "",
            ),
        ],
    );
    rows(&mut t, "", &coefficient_rows(f));
    t.trim_end().to_string()
}

fn ring_table(r: &RingResult) -> String {
    let mut t = format!(
        "whirl bearing: {} ring, {} films, {:.0} rpm, load ({:.4e}, {:.4e}) N\n",
        r.kind, r.model, r.speed_rpm, r.load_N[0], r.load_N[1]
    );
    let ratio = format!("rpm (ratio {:.4})", r.ring_speed_ratio);
    let [ti, to] = r.film_temperatures_K;
    rows(
        &mut t,
        "",
        &[
            ("ring speed", fixed(r.ring_speed_rpm, 1), &ratio),
            (
                "film temperatures",
                format!("{ti:>12.2} {to:>12.2}"),
                "K (inner, outer)",
            ),
            (
                "shaft position (x, y)",
                pair(r.shaft_position_m),
                "m (from the housing centre)",
            ),
        ],
    );
    for (name, f) in [("inner", &r.inner), ("outer", &r.outer)] {
        t.push_str(&format!("{name} film\n"));
        let i = "  ";
        rows(
            &mut t,
            i,
            &[
                ("eccentricity ratio", fixed(f.eccentricity_ratio, 4), ""),
                ("position (x, y)", pair(f.position_m), "m"),
                ("film force (x, y)", pair(f.force_N), "N"),
                ("contact force (x, y)", pair(f.contact_force_N), "N"),
            ],
        );
        rows(&mut t, i, &extreme_rows(f));
        let flows = pair([f.supply_flow_m3_s, f.channel_flow_m3_s]);
        rows(
            &mut t,
            i,
            &[
                // A ring at rest: print 0, not -0.
                ("power loss", sci(f.power_loss_W + 0.0), "W"),
                ("side flow", sci(f.side_flow_m3_s), "m^3/s"),
                ("groove / channel flow", flows, "m^3/s"),
            ],
        );
        rows(&mut t, i, &coefficient_rows(f));
    }
    let channels: Vec<String> = r
        .channel_flows_m3_s
        .iter()
        .map(|q| format!("{q:.4e}"))
        .collect();
    rows(
        &mut t,
        "",
        &[
            ("channel flows", channels.join(" "), "m^3/s"),
            (
                "oil supplied",
                sci(r.supply_flow_m3_s),
                "m^3/s (outer groove + channels)",
            ),
            ("side flow, both films", sci(r.side_flow_m3_s), "m^3/s"),
            (
                "oil balance error",
                format!("{:>12.2e}", r.oil_balance_rel_error),
                "",
            ),
            ("power loss, both films", sci(r.power_loss_W), "W"),
        ],
    );
    t.trim_end().to_string()
}
