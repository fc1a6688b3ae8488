//! Build script: places `memory.x` for cortex-m-rt's `link.x`, and computes on the host the
//! results the firmware must reproduce (same kernel code, same f32 inputs) into
//! `OUT_DIR/expected.rs`.

use core::fmt::Write as _;
use std::path::PathBuf;
use std::{env, fs};

#[allow(dead_code)]
mod cases {
    include!("src/cases.rs");
}

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));

    fs::copy("memory.x", out.join("memory.x")).expect("copy memory.x to OUT_DIR");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg-bins=-Tlink.x");
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=src/cases.rs");
    println!("cargo:rerun-if-changed=../kernel/src");

    // The `deliberate-mismatch` feature shifts one expected value by 1e-3 (relative), far
    // outside the tolerance: the firmware must then report a mismatch and exit non-zero.
    let perturb = env::var_os("CARGO_FEATURE_DELIBERATE_MISMATCH").is_some();

    let mut rows = String::new();
    for (k, case) in cases::CASES.iter().enumerate() {
        let mut got = match (case.eval)(&case.inputs) {
            Ok(v) => v,
            Err(e) => panic!("case {} fails on the host: {e}", case.name),
        };
        assert!(
            !case.outputs.is_empty() && case.outputs.len() <= cases::SLOTS,
            "case {}: 1..={} outputs",
            case.name,
            cases::SLOTS
        );
        if perturb && k == 0 {
            got[0] *= 1.0 + 1e-3;
        }
        let bits: Vec<String> = got
            .iter()
            .map(|v| format!("f32::from_bits({:#010x})", v.to_bits()))
            .collect();
        let shown: Vec<String> = got[..case.outputs.len()]
            .iter()
            .map(|v| format!("{v:e}"))
            .collect();
        writeln!(rows, "    // {}: {}", case.name, shown.join(", ")).unwrap();
        writeln!(rows, "    ({:?}, [{}]),", case.name, bits.join(", ")).unwrap();
    }
    let n = cases::CASES.len();
    let text = format!(
        "/// Name and host result of each case, in the order of `CASES`.\n\
         pub const EXPECTED: [(&str, crate::cases::Values); {n}] = [\n{rows}];\n"
    );
    fs::write(out.join("expected.rs"), text).expect("write expected.rs");
}
