//! The run-up's checkpoint files (`whirl runup --checkpoint-every`, `--resume`; the format
//! in docs/output.md).
//!
//! A file is `WHIRLCKP`, the format version (u32), the build that wrote it (string), the
//! hash of the resolved case (u64), the recorder's position in `timeseries.csv` (bytes,
//! rows, next sample time, wall time so far), the run's state ([`crate::runup::RunUp::save`])
//! and an FNV-1a hash of everything before it, all little-endian, lengths as u64. It is
//! written to `checkpoint.tmp`, synced, and renamed to `checkpoint.bin`; the one it replaces
//! becomes `checkpoint.prev.bin`, the fallback when the latest is corrupt or truncated.

use crate::SimError;
use crate::film::persist::{Decoder, Encoder};
use std::path::{Path, PathBuf};

/// First bytes of a checkpoint file.
const MAGIC: &[u8; 8] = b"WHIRLCKP";
/// Version of the file format (and of the payload's order).
const VERSION: u32 = 2;
/// The latest checkpoint.
pub const LATEST: &str = "checkpoint.bin";
/// The one before it.
pub const PREVIOUS: &str = "checkpoint.prev.bin";
/// Being written.
const TMP: &str = "checkpoint.tmp";

/// 64-bit FNV-1a of `data`.
pub fn fnv64(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The build that runs: the package version and a hash of the executable (a checkpoint of
/// another build is refused: its arithmetic may differ).
pub fn build_id() -> String {
    static ID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    ID.get_or_init(|| {
        // FNV-1a over 8-byte words: the executable is large (a debug build 250 MB).
        let exe = std::env::current_exe()
            .and_then(std::fs::read)
            .map_or(0, |b| {
                let words = b.chunks_exact(8);
                let tail = fnv64(words.remainder());
                words.fold(tail ^ b.len() as u64, |h, w| {
                    let w = u64::from_le_bytes(w.try_into().unwrap_or([0; 8]));
                    (h ^ w).wrapping_mul(0x0100_0000_01b3)
                })
            });
        format!("whirl {} ({exe:016x})", env!("CARGO_PKG_VERSION"))
    })
    .clone()
}

/// Where the recording stood at a checkpoint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Position {
    /// Bytes of `timeseries.csv` written (header included).
    pub csv_bytes: u64,
    /// Sample rows written.
    pub rows: u64,
    /// Time of the next sample, s.
    pub next_sample: f64,
    /// Wall time of the run so far, s.
    pub wall_s: f64,
    /// Simulated time, s, and speed, rev/min (for messages).
    pub time: f64,
    /// Speed at `time`, rev/min.
    pub speed_rpm: f64,
}

/// A checkpoint read back.
#[derive(Debug)]
pub struct Checkpoint {
    /// The file it came from.
    pub file: PathBuf,
    /// The build that wrote it.
    pub build: String,
    /// Hash of its resolved case.
    pub case_hash: u64,
    /// The recorder's position.
    pub position: Position,
    /// The run's state.
    pub payload: Vec<u8>,
}

/// Writes a checkpoint into `dir` atomically (the latest kept as the previous). Returns the
/// file's size in bytes.
pub fn write(dir: &Path, case_hash: u64, pos: &Position, payload: &[u8]) -> Result<u64, SimError> {
    let mut e = Encoder::default();
    e.buf.extend_from_slice(MAGIC);
    e.buf.extend_from_slice(&VERSION.to_le_bytes());
    e.str(&build_id());
    e.u64(case_hash);
    e.u64(pos.csv_bytes);
    e.u64(pos.rows);
    e.f64(pos.next_sample);
    e.f64(pos.wall_s);
    e.f64(pos.time);
    e.f64(pos.speed_rpm);
    e.u64(payload.len() as u64);
    e.buf.extend_from_slice(payload);
    let sum = fnv64(&e.buf);
    e.u64(sum);
    let (tmp, latest, prev) = (dir.join(TMP), dir.join(LATEST), dir.join(PREVIOUS));
    let io = |p: &Path| {
        let p = p.display().to_string();
        move |err: std::io::Error| SimError::output(&p, err)
    };
    {
        use std::io::Write;
        let mut f = std::fs::File::create(&tmp).map_err(io(&tmp))?;
        f.write_all(&e.buf).map_err(io(&tmp))?;
        f.sync_all().map_err(io(&tmp))?;
    }
    if latest.exists() {
        std::fs::rename(&latest, &prev).map_err(io(&prev))?;
    }
    std::fs::rename(&tmp, &latest).map_err(io(&latest))?;
    Ok(e.buf.len() as u64)
}

/// Reads and checks one checkpoint file (magic, version, length, checksum).
pub fn read(file: &Path) -> Result<Checkpoint, SimError> {
    let bad = |why: &str| SimError::Checkpoint(format!("{}: {why}", file.display()));
    let data = std::fs::read(file).map_err(|e| bad(&e.to_string()))?;
    if data.len() < MAGIC.len() + 4 + 8 || &data[..MAGIC.len()] != MAGIC {
        return Err(bad("not a whirl checkpoint (or truncated)"));
    }
    let version = u32::from_le_bytes(data[8..12].try_into().unwrap_or([0; 4]));
    if version != VERSION {
        return Err(bad(&format!(
            "format version {version}, this build reads {VERSION}"
        )));
    }
    let (body, tail) = data.split_at(data.len() - 8);
    let sum = u64::from_le_bytes(tail.try_into().unwrap_or([0; 8]));
    if fnv64(body) != sum {
        return Err(bad("checksum mismatch: the file is corrupt or truncated"));
    }
    let mut d = Decoder::new(&body[12..]);
    let build = d.str();
    let case_hash = d.u64();
    let position = Position {
        csv_bytes: d.u64(),
        rows: d.u64(),
        next_sample: d.f64(),
        wall_s: d.f64(),
        time: d.f64(),
        speed_rpm: d.f64(),
    };
    let n = d.u64() as usize;
    let start = body.len().saturating_sub(n);
    if d.failed() || 12 + n > body.len() {
        return Err(bad("truncated header"));
    }
    Ok(Checkpoint {
        file: file.to_path_buf(),
        build,
        case_hash,
        position,
        payload: body[start..].to_vec(),
    })
}

/// The checkpoint to resume `dir` from: the latest, or the previous when the latest is
/// corrupt or truncated (`warnings` says so). `Ok(None)`: no checkpoint at all (the run
/// starts from t = 0). A checkpoint of another case or build is refused (no fallback: the
/// previous one is of the same run).
pub fn load(
    dir: &Path,
    case_hash: u64,
    warnings: &mut Vec<String>,
) -> Result<Option<Checkpoint>, SimError> {
    let mut found = false;
    for name in [LATEST, PREVIOUS] {
        let file = dir.join(name);
        if !file.exists() {
            continue;
        }
        found = true;
        match read(&file) {
            Ok(c) => {
                if c.build != build_id() {
                    return Err(SimError::Checkpoint(format!(
                        "{} was written by another build ({}; this is {}): refused, its \
                         arithmetic may differ; run without --resume to start over",
                        file.display(),
                        c.build,
                        build_id()
                    )));
                }
                if c.case_hash != case_hash {
                    return Err(SimError::Checkpoint(format!(
                        "{} belongs to another case (or preset, or edited case file): \
                         refused; resume with the case it was written for, or run without \
                         --resume to start over",
                        file.display()
                    )));
                }
                return Ok(Some(c));
            }
            Err(e) => warnings.push(format!("{e}; trying the previous checkpoint")),
        }
    }
    if found {
        return Err(SimError::Checkpoint(format!(
            "no usable checkpoint in {} ({}); run without --resume to start over",
            dir.display(),
            warnings.join("; ")
        )));
    }
    Ok(None)
}
