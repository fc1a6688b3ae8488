//! The byte form of a film's memory for a run's checkpoint: little-endian values in a fixed
//! order ([`Encoder`] writes, [`Decoder`] reads back exactly; f64 by its bits), and the
//! kernel's [`StateVisitor`] over them.

use crate::SimError;
use whirl_kernel::{Kinematics, Pose, PoseRate, StateVisitor, TimeScheme, Transient};

/// Appends values to a checkpoint's payload.
#[derive(Default)]
pub struct Encoder {
    /// The bytes so far.
    pub buf: Vec<u8>,
}

impl Encoder {
    /// An f64, by its bits.
    pub fn f64(&mut self, x: f64) {
        self.buf.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    /// A run of f64 with its length.
    pub fn f64s(&mut self, x: &[f64]) {
        self.u64(x.len() as u64);
        for &v in x {
            self.f64(v);
        }
    }
    /// A u64.
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// A flag.
    pub fn bool(&mut self, x: bool) {
        self.buf.push(u8::from(x));
    }
    /// A string with its length.
    pub fn str(&mut self, x: &str) {
        self.u64(x.len() as u64);
        self.buf.extend_from_slice(x.as_bytes());
    }
    /// An optional f64.
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        self.f64(x.unwrap_or(0.0));
    }
    /// A time scheme.
    pub fn scheme(&mut self, s: TimeScheme) {
        self.buf.push(match s {
            TimeScheme::Bdf2 => 0,
            TimeScheme::BackwardEuler => 1,
            TimeScheme::Split => 2,
            TimeScheme::TrBdf2 => 3,
        });
    }
    /// A transient.
    pub fn transient(&mut self, t: &Transient<f64>) {
        match *t {
            Transient::QuasiStatic => self.bool(false),
            Transient::History { dt, scheme } => {
                self.bool(true);
                self.f64(dt);
                self.scheme(scheme);
            }
        }
    }
    /// Journal kinematics.
    pub fn kinematics(&mut self, k: &Kinematics<f64>) {
        let (p, r) = (k.pose, k.rate);
        for x in [
            p.ex,
            p.ey,
            p.gx,
            p.gy,
            r.vx,
            r.vy,
            r.wx,
            r.wy,
            k.omega_journal,
            k.omega_bushing,
            k.temperature,
        ] {
            self.f64(x);
        }
    }
}

impl StateVisitor<f64> for Encoder {
    fn reals(&mut self, values: &mut [f64]) {
        for &v in values.iter() {
            self.f64(v);
        }
    }
    fn bytes(&mut self, values: &mut [u8]) {
        self.buf.extend_from_slice(values);
    }
}

/// Reads a checkpoint's payload back. A read past the end or a malformed value sets
/// [`Decoder::failed`] (and yields zeros), checked by [`Decoder::finish`], so the kernel's
/// visitor needs no error path.
pub struct Decoder<'a> {
    data: &'a [u8],
    pos: usize,
    failed: Option<String>,
}

impl<'a> Decoder<'a> {
    /// Reads `data` from its start.
    pub fn new(data: &'a [u8]) -> Self {
        Self {
            data,
            pos: 0,
            failed: None,
        }
    }
    fn take(&mut self, n: usize) -> &'a [u8] {
        if self.failed.is_some() || self.pos + n > self.data.len() {
            self.fail("the payload ends early");
            return &[];
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        s
    }
    /// Marks the payload malformed (`why`), keeping the first reason.
    pub fn fail(&mut self, why: &str) {
        if self.failed.is_none() {
            self.failed = Some(why.to_string());
        }
    }
    /// A u64 (0 after a failure).
    pub fn u64(&mut self) -> u64 {
        let s = self.take(8);
        s.try_into().map_or(0, u64::from_le_bytes)
    }
    /// An f64 (0 after a failure).
    pub fn f64(&mut self) -> f64 {
        f64::from_bits(self.u64())
    }
    /// A run of f64 with its length.
    pub fn f64s(&mut self) -> Vec<f64> {
        let n = self.u64() as usize;
        if n > self.data.len() / 8 {
            self.fail("a length beyond the payload");
            return Vec::new();
        }
        (0..n).map(|_| self.f64()).collect()
    }
    /// A run of exactly `n` f64 with its length.
    pub fn f64s_of(&mut self, n: usize, what: &str) -> Vec<f64> {
        let v = self.f64s();
        if v.len() != n {
            self.fail(&format!(
                "{what}: {} values where the model has {n}",
                v.len()
            ));
            return vec![0.0; n];
        }
        v
    }
    /// A flag.
    pub fn bool(&mut self) -> bool {
        self.take(1).first().is_some_and(|&b| b != 0)
    }
    /// A string.
    pub fn str(&mut self) -> String {
        let n = self.u64() as usize;
        if n > self.data.len() {
            self.fail("a length beyond the payload");
            return String::new();
        }
        String::from_utf8_lossy(self.take(n)).into_owned()
    }
    /// An optional f64.
    pub fn opt_f64(&mut self) -> Option<f64> {
        let some = self.bool();
        let x = self.f64();
        some.then_some(x)
    }
    /// A time scheme.
    pub fn scheme(&mut self) -> TimeScheme {
        match self.take(1).first() {
            Some(0) => TimeScheme::Bdf2,
            Some(1) => TimeScheme::BackwardEuler,
            Some(3) => TimeScheme::TrBdf2,
            _ => TimeScheme::Split,
        }
    }
    /// A transient.
    pub fn transient(&mut self) -> Transient<f64> {
        if self.bool() {
            let dt = self.f64();
            let scheme = self.scheme();
            Transient::History { dt, scheme }
        } else {
            Transient::QuasiStatic
        }
    }
    /// Journal kinematics.
    pub fn kinematics(&mut self) -> Kinematics<f64> {
        let mut x = [0.0; 11];
        for v in &mut x {
            *v = self.f64();
        }
        Kinematics {
            pose: Pose {
                ex: x[0],
                ey: x[1],
                gx: x[2],
                gy: x[3],
            },
            rate: PoseRate {
                vx: x[4],
                vy: x[5],
                wx: x[6],
                wy: x[7],
            },
            omega_journal: x[8],
            omega_bushing: x[9],
            temperature: x[10],
        }
    }
    /// Checks that every value was there and that `expected` names what was read (a film's
    /// tag): `Err` with the reason otherwise.
    pub fn check_tag(&mut self, expected: &str) {
        let tag = self.str();
        if tag != expected {
            self.fail(&format!("found {tag:?} where {expected:?} was stored"));
        }
    }
    /// Whether the whole payload was read without a failure.
    pub fn finish(&self) -> Result<(), SimError> {
        if let Some(why) = &self.failed {
            return Err(SimError::Numerics(format!("checkpoint payload: {why}")));
        }
        if self.pos != self.data.len() {
            return Err(SimError::Numerics(format!(
                "checkpoint payload: {} bytes left over",
                self.data.len() - self.pos
            )));
        }
        Ok(())
    }
    /// Whether a read failed so far.
    pub fn failed(&self) -> bool {
        self.failed.is_some()
    }
}

impl StateVisitor<f64> for Decoder<'_> {
    fn reals(&mut self, values: &mut [f64]) {
        for v in values.iter_mut() {
            *v = self.f64();
        }
    }
    fn bytes(&mut self, values: &mut [u8]) {
        let s = self.take(values.len());
        if s.len() == values.len() {
            values.copy_from_slice(s);
        }
    }
}
