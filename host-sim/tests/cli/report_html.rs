//! `report.html` opened in a real headless browser (Chromium): the page renders, its Table 1
//! holds the seed's rows and the run's, every embedded figure decodes, and the screenshot is
//! a page with content (not blank). The browser is `WHIRL_CHROMIUM` if set, else `chromium`
//! on the PATH (Debian's package `chromium`; `.ci/run` installs it). Without one the test
//! fails and says how to install it: a skipped browser check would pass on a broken page.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::support::synthetic_run::{remove, synthetic_run};
use crate::support::{json_of, whirl};

/// Wall time the browser may take for one page, s (a cold start on a loaded 2-core machine
/// takes ~3 s).
const BROWSER_TIMEOUT_S: u64 = 120;
/// Virtual time the page gets to load and run its load handler, ms.
const VIRTUAL_TIME_MS: u32 = 10_000;
/// Share of the screenshot's pixels that must differ from the white background: text,
/// tables and plots. A blank or failed page is ~0; the synthetic run's page is ~0.2.
const MIN_INK: f64 = 0.02;

fn browser() -> PathBuf {
    if let Some(p) = std::env::var_os("WHIRL_CHROMIUM") {
        return p.into();
    }
    for dir in std::env::var_os("PATH")
        .map(|p| std::env::split_paths(&p).collect::<Vec<_>>())
        .unwrap_or_default()
    {
        for name in ["chromium", "chromium-browser", "google-chrome"] {
            let p = dir.join(name);
            if p.is_file() {
                return p;
            }
        }
    }
    panic!(
        "no headless browser for the report.html test: install Chromium \
         (`apt-get install chromium`) or set WHIRL_CHROMIUM to its binary"
    );
}

/// Runs the headless browser on `page` with `args` (after the common flags); its stdout.
fn headless(page: &Path, profile: &Path, args: &[String]) -> String {
    let mut c = Command::new(browser());
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--hide-scrollbars",
    ])
    .arg(format!("--user-data-dir={}", profile.display()))
    .arg(format!("--virtual-time-budget={VIRTUAL_TIME_MS}"))
    .args(args)
    .arg(format!("file://{}", page.canonicalize().unwrap().display()));
    let child = c
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the browser starts");
    let id = child.id();
    let watchdog = std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_secs(BROWSER_TIMEOUT_S));
        let _ = Command::new("kill").arg("-9").arg(id.to_string()).status();
    });
    let out = child.wait_with_output().unwrap();
    drop(watchdog);
    assert!(
        out.status.success(),
        "the browser failed on {}: {}",
        page.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Share of the PNG's pixels that are not (near) white.
fn ink(png_path: &Path) -> (f64, u32, u32) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(png_path).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let px = &buf[..info.buffer_size()];
    let inked = px
        .chunks(channels)
        .filter(|p| p.iter().take(3).any(|&c| c < 200))
        .count();
    (
        inked as f64 / (info.width * info.height) as f64,
        info.width,
        info.height,
    )
}

/// The `<img` elements of a page and the count its load handler found decoded.
fn images(dom: &str) -> (usize, Option<usize>) {
    let n = dom.matches("<img ").count();
    let decoded = dom
        .split("data-images-decoded=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .and_then(|s| s.parse().ok());
    (n, decoded)
}

#[test]
fn report_html_renders_in_a_headless_browser_with_the_seed_table_and_every_figure() {
    let dir = synthetic_run("html");
    let other = synthetic_run("html-other");
    let profile = dir.join("browser-profile");
    let summary = json_of(
        whirl()
            .arg("report")
            .arg(&dir)
            .args(["--label", "two-phase run"])
            .arg("--compare")
            .arg(&other)
            .args(["--compare-label", "half-Sommerfeld run"]),
    );
    let page = dir.join("report.html");
    let pngs: Vec<String> = summary["files"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|f| f.as_str())
        .filter(|f| f.ends_with(".png"))
        .map(String::from)
        .collect();
    assert!(
        pngs.len() >= 5,
        "the synthetic run draws its figures: {pngs:?}"
    );

    let dom = headless(&page, &profile, &["--dump-dom".into()]);
    // Table 1: the seed's three rows and one row per run.
    let table = dom
        .split("id=\"table1\"")
        .nth(1)
        .and_then(|s| s.split("</table>").next())
        .expect("Table 1 on the page");
    for row in [
        "seed: measurement",
        "seed: half-Sommerfeld",
        "seed: two-phase",
        "two-phase run",
        "half-Sommerfeld run",
    ] {
        assert!(table.contains(row), "Table 1 lacks the row `{row}`");
    }
    // The synthetic run's resonance (0.3) and whip onset (0.5) appear in its row.
    let run_row = table.split("two-phase run").nth(1).unwrap();
    let resonance = summary["synchronous_resonance_f_rot"].as_f64().unwrap();
    assert!(
        run_row.contains(&format!("{resonance:.3}")),
        "the run's row shows its resonance {resonance:.3}"
    );
    // Every figure of both runs, decoded by the browser.
    let (n, decoded) = images(&dom);
    assert_eq!(n, 2 * pngs.len(), "both runs' figures are embedded");
    assert_eq!(
        decoded,
        Some(n),
        "the browser decoded every embedded figure (page's load handler)"
    );
    assert!(
        !dom.contains("src=\"file:") && !dom.contains("src=\"http"),
        "the page is self-contained"
    );

    // The rendered page has content.
    let shot = dir.join("report.png");
    headless(
        &page,
        &profile,
        &[
            format!("--screenshot={}", shot.display()),
            "--window-size=1400,2000".into(),
        ],
    );
    let (share, w, h) = ink(&shot);
    assert_eq!((w, h), (1400, 2000), "screenshot size");
    assert!(
        share > MIN_INK,
        "the screenshot is nearly blank ({share:.4} of its pixels inked)"
    );
    remove(&dir);
    remove(&other);
}

#[test]
fn a_single_run_folder_gets_its_own_report_html() {
    let dir = synthetic_run("html-single");
    let summary = json_of(whirl().arg("report").arg(&dir));
    let files: Vec<&str> = summary["files"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|f| f.as_str())
        .collect();
    assert!(files.contains(&"report.html"), "listed in summary.json");
    let text = std::fs::read_to_string(dir.join("report.html")).unwrap();
    let pngs = files.iter().filter(|f| f.ends_with(".png")).count();
    assert_eq!(text.matches("<img ").count(), pngs, "one image per PNG");
    assert!(
        !dir.join("report.html.tmp").exists(),
        "no partial page left"
    );
    // --no-plots: no page (it shows the plots).
    let bare = synthetic_run("html-bare");
    json_of(whirl().arg("report").arg(&bare).arg("--no-plots"));
    assert!(!bare.join("report.html").exists());
    let out = whirl()
        .arg("report")
        .arg(&bare)
        .arg("--no-plots")
        .arg("--compare")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--compare"), "names the option: {err}");
    remove(&dir);
    remove(&bare);
}
