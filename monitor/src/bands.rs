//! Order-tracked band analysis of one probe pair: a Hann-windowed DFT over blocks of
//! [`BLOCK_REVOLUTIONS`] shaft revolutions in the angle domain, accumulated sample by sample.
//!
//! # Why this transform
//!
//! The bands the monitor watches are defined in orders of the running speed (1x; the
//! subsynchronous band 0.05-0.9x), and the speed changes during a run-up. A DFT over a
//! fixed number of revolutions of the shaft angle `φ = ∫ Ω dt` (from the keyphasor or tacho
//! speed) puts every order on a fixed bin whatever the speed does: bin `k` is order
//! `k / BLOCK_REVOLUTIONS`, 0.05x apart. With a Hann window over the block every integer
//! order (1x, 2x, ...) falls on a null of every bin at least two bins away, so the
//! subsynchronous bins (1..=18, 0.05-0.9x) carry none of the 1x or 2x response, at any
//! speed. Alternatives weighed:
//!
//! - a sliding DFT or Goertzel filter per bin needs a ring of samples over the window
//!   (20 revolutions: 12 000 samples of two probes at 1 000 rpm and 10 kHz, 96 KB);
//! - a short FFT over a time window smears the run-up's orders over the window and costs a
//!   buffer and a burst of work at each frame;
//! - one-pole tracking filters per order are cheap but leak: the 1x line reaches the 0.9x bin
//!   at ~13 % through a two-pole filter of the bins' spacing.
//!
//! The block DFT is accumulated per sample at a fixed cost (20 complex rotations and 40
//! complex multiply-adds, no transcendental function: the bins' phasors are powers of one
//! phasor advanced by a polynomial rotation), needs no sample buffer, and its result is
//! complete at the end of each block.
//!
//! # Forward and backward whirl
//!
//! With the two orthogonal probes as one complex displacement `z = x + i y` (x then y
//! counter-clockwise, the shaft spinning from +x towards +y), a forward whirl at order `r`
//! is `z = A e^{+i r φ}` and a backward one `z = A e^{−i r φ}`: bin `k` of `z e^{−i k φ/N}`
//! is the forward component, of `z e^{+i k φ/N}` the backward one. An elliptic orbit is
//! the sum of the two; its semi-major axis is `|A_f| + |A_b|`, its semi-minor `||A_f| − |A_b||`,
//! and the amplitude the x probe alone sees is `|A_f + conj(A_b)|`.
//!
//! # Static position and drift
//!
//! The block's weighted least-squares line `z ≈ a + b (u − ½)` (`u` the block's angle
//! fraction, weights the window) gives the static position `a` at the block centre (the
//! orbit mean) and its drift `b` over the block. The line's own spectrum (a Hann-windowed
//! ramp leaks into bins 1-3) is subtracted in closed form, so a journal rising in its
//! bearing during a run-up raises no subsynchronous reading.

use core::f32::consts::{PI, TAU};

/// Shaft revolutions per analysis block: the bins are `1/BLOCK_REVOLUTIONS` = 0.05 orders
/// apart, and a block's result is ready every 20 revolutions (0.4 s at 3 000 rpm).
pub const BLOCK_REVOLUTIONS: u32 = 20;
/// Bins tracked, `k = 0..=BINS − 1` at order `k / BLOCK_REVOLUTIONS` (0 to 1x).
pub const BINS: usize = BLOCK_REVOLUTIONS as usize + 1;
/// First bin of the subsynchronous band: 0.05x.
pub const SUB_FIRST: usize = 1;
/// Last bin of the subsynchronous band: 0.9x (two bins below 1x, on a null of its window).
pub const SUB_LAST: usize = 18;
/// The synchronous (1x) bin.
pub const SYNC: usize = BLOCK_REVOLUTIONS as usize;
/// Fewest samples per revolution a block needs to be analysed: below 4, the 1x line aliases
/// onto the subsynchronous band (the sample rate must exceed 4x the speed).
pub const MIN_SAMPLES_PER_REVOLUTION: f32 = 4.0;

/// A complex value, `re + i im`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Complex {
    /// Real part.
    pub re: f32,
    /// Imaginary part.
    pub im: f32,
}

impl Complex {
    /// `re + i im`.
    pub const fn new(re: f32, im: f32) -> Self {
        Self { re, im }
    }
    const ZERO: Self = Self::new(0.0, 0.0);
    const ONE: Self = Self::new(1.0, 0.0);
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        Self::new(self.re * s, self.im * s)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
    #[inline(always)]
    fn conj(self) -> Self {
        Self::new(self.re, -self.im)
    }
    /// Squared magnitude.
    #[inline(always)]
    pub fn norm_sq(self) -> f32 {
        self.re * self.re + self.im * self.im
    }
    /// Magnitude.
    #[inline]
    pub fn norm(self) -> f32 {
        libm::sqrtf(self.norm_sq())
    }
}

/// Direction of a whirl component relative to the spin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Direction {
    /// With the spin (oil whirl and whip are forward).
    Forward,
    /// Against the spin (rubs, anisotropic supports).
    Backward,
}

/// The strongest subsynchronous component of a block.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Subsynchronous {
    /// Radius of the strongest circular component in the band (the larger of forward and
    /// backward), refined between bins for the Hann window, m.
    pub amplitude: f32,
    /// Its order: whirl frequency over running speed, dimensionless (0.05 to 0.9).
    pub ratio: f32,
    /// Its frequency, Hz.
    pub frequency: f32,
    /// Forward or backward.
    pub direction: Direction,
    /// Radius of the other direction's component at the same bin, m (an elliptic orbit has
    /// both: semi-major axis `amplitude + counter_amplitude`).
    pub counter_amplitude: f32,
}

/// The result of one block of [`BLOCK_REVOLUTIONS`] revolutions.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Block {
    /// Block number since the start (0 first).
    pub index: u32,
    /// Time at the block's angular centre, s (sample count over the sample rate).
    pub time: f64,
    /// Speed at the block's angular centre, rev/min.
    pub speed_rpm: f32,
    /// Samples in the block.
    pub samples: u32,
    /// Whether the block had enough samples per revolution to be analysed
    /// ([`MIN_SAMPLES_PER_REVOLUTION`]); the figures below are zero otherwise.
    pub valid: bool,
    /// Static position (orbit mean at the block centre) `(x, y)`, m.
    pub static_position: [f32; 2],
    /// Change of the static position over the block `(x, y)`, m.
    pub drift: [f32; 2],
    /// Envelope: half the peak-to-peak motion of x and of y over the block, m.
    pub envelope: [f32; 2],
    /// 1x forward component (complex amplitude relative to the shaft angle), m.
    pub sync_forward: Complex,
    /// 1x backward component, m.
    pub sync_backward: Complex,
    /// The strongest subsynchronous component.
    pub sub: Subsynchronous,
}

impl Block {
    /// Semi-major axis of the 1x orbit, m: `|A_f| + |A_b|`.
    pub fn sync_amplitude(&self) -> f32 {
        self.sync_forward.norm() + self.sync_backward.norm()
    }
    /// Amplitude of the 1x motion the x probe alone sees, m: `|A_f + conj(A_b)|`.
    pub fn sync_amplitude_x(&self) -> f32 {
        self.sync_forward.add(self.sync_backward.conj()).norm()
    }
}

/// The running sums of one block (cleared at each block start).
#[derive(Clone, Copy, Debug)]
struct Sums {
    /// `Σ w δ`, `Σ w (u − ½) δ`, `Σ w (u − ½)² δ` (δ the angle step as a block fraction).
    s0: f32,
    s1: f32,
    s2: f32,
    /// `Σ w z δ` (bin 0), `Σ w (u − ½) z δ`.
    z0: Complex,
    z1: Complex,
    /// `Σ w z e^{−i2πku} δ` (forward) and `Σ w z e^{+i2πku} δ` (backward), k = 1..BINS
    /// at index k − 1.
    forward: [Complex; BINS - 1],
    backward: [Complex; BINS - 1],
    lo: [f32; 2],
    hi: [f32; 2],
    samples: u32,
    centre_sample: u64,
    centre_speed: f32,
    centre_seen: bool,
}

impl Sums {
    const ZERO: Self = Self {
        s0: 0.0,
        s1: 0.0,
        s2: 0.0,
        z0: Complex::ZERO,
        z1: Complex::ZERO,
        forward: [Complex::ZERO; BINS - 1],
        backward: [Complex::ZERO; BINS - 1],
        lo: [f32::INFINITY; 2],
        hi: [f32::NEG_INFINITY; 2],
        samples: 0,
        centre_sample: 0,
        centre_speed: 0.0,
        centre_seen: false,
    };
}

/// The per-sample band tracker of one probe pair (state only; see the module docs).
#[derive(Clone, Copy, Debug)]
pub struct BandTracker {
    /// Sample period, s.
    dt: f32,
    /// Angle fraction of the current block, [0, 1).
    u: f32,
    /// `e^{i2πu}`.
    p1: Complex,
    /// Speed of the previous sample, rad/s (trapezoidal angle).
    omega_prev: f32,
    started: bool,
    sums: Sums,
    /// Samples seen (accepted).
    sample: u64,
    /// Blocks completed.
    blocks: u32,
}

/// Radians of shaft angle per block.
const BLOCK_ANGLE: f32 = TAU * BLOCK_REVOLUTIONS as f32;
/// Longest step, as a fraction of the block, whose phasor rotation takes the Taylor series:
/// a = 2π du ≤ 0.16 rad, where the series to a⁶ is below f32 rounding.
const TAYLOR_MAX_STEP: f32 = 0.16 / TAU;

impl BandTracker {
    /// A tracker for samples `dt` seconds apart (the caller validates `dt`).
    pub const fn new(dt: f32) -> Self {
        Self {
            dt,
            u: 0.0,
            p1: Complex::ONE,
            omega_prev: 0.0,
            started: false,
            sums: Sums::ZERO,
            sample: 0,
            blocks: 0,
        }
    }

    /// Samples accepted so far.
    pub fn samples(&self) -> u64 {
        self.sample
    }

    /// Adds one sample: displacements `x`, `y` (m) and speed `omega` (rad/s, ≥ 0, finite;
    /// the caller checks). Returns the finished block when this sample starts the next one.
    pub fn push(&mut self, x: f32, y: f32, omega: f32) -> Option<Block> {
        let omega_prev = if self.started { self.omega_prev } else { omega };
        self.started = true;
        self.omega_prev = omega;
        // Trapezoidal shaft angle over the step, as a fraction of the block.
        let du = 0.5 * (omega + omega_prev) * self.dt * (1.0 / BLOCK_ANGLE);
        let mut finished = None;
        self.u += du;
        if self.u >= 1.0 {
            finished = Some(self.finish());
            self.u = (self.u - 1.0).clamp(0.0, 1.0);
            let (s, c) = libm::sincosf(TAU * self.u);
            self.p1 = Complex::new(c, s);
        } else if du > TAYLOR_MAX_STEP {
            // A step too long for the series (a speed glitch, or fewer than 2 samples per
            // revolution): the phasor from the angle itself. The series' error grows as a⁸
            // and its Newton step then diverges: a glitch of 8.3e6 rpm at 5.2 kHz gave NaN.
            let (s, c) = libm::sincosf(TAU * self.u);
            self.p1 = Complex::new(c, s);
        } else {
            // Rotate p1 by a = 2π du: cos and sin by their Taylor series to a⁶ (below f32
            // rounding for a ≤ 0.16, i.e. ≥ 2 samples per revolution of a 20-revolution block),
            // then one Newton step back onto the unit circle.
            let a = TAU * du;
            let a2 = a * a;
            let c = 1.0 - a2 * (0.5 - a2 * (1.0 / 24.0));
            let s = a * (1.0 - a2 * ((1.0 / 6.0) - a2 * (1.0 / 120.0)));
            let p = self.p1.mul(Complex::new(c, s));
            self.p1 = p.scale(1.5 - 0.5 * p.norm_sq());
        }
        self.accumulate(x, y, du, omega);
        self.sample += 1;
        finished
    }

    fn accumulate(&mut self, x: f32, y: f32, du: f32, omega: f32) {
        let s = &mut self.sums;
        if !s.centre_seen && self.u >= 0.5 {
            s.centre_seen = true;
            s.centre_sample = self.sample;
            s.centre_speed = omega;
        }
        s.samples += 1;
        s.lo = [s.lo[0].min(x), s.lo[1].min(y)];
        s.hi = [s.hi[0].max(x), s.hi[1].max(y)];
        // Hann weight w = (1 − cos 2πu)/2 from the phasor itself.
        let wd = 0.5 * (1.0 - self.p1.re) * du;
        let v = self.u - 0.5;
        let wv = wd * v;
        s.s0 += wd;
        s.s1 += wv;
        s.s2 += wv * v;
        let z = Complex::new(x, y);
        s.z0 = s.z0.add(z.scale(wd));
        s.z1 = s.z1.add(z.scale(wv));
        let wz = z.scale(wd);
        let p1 = self.p1;
        let mut p = p1;
        for (f, b) in s.forward.iter_mut().zip(s.backward.iter_mut()) {
            // wz·conj(p) and wz·p share their four products.
            let ac = wz.re * p.re;
            let bs = wz.im * p.im;
            let bc = wz.im * p.re;
            let a_s = wz.re * p.im;
            f.re += ac + bs;
            f.im += bc - a_s;
            b.re += ac - bs;
            b.im += bc + a_s;
            p = p.mul(p1);
        }
    }

    /// Closes the block: the trend fit, the line's leakage removed, the bands read.
    fn finish(&mut self) -> Block {
        let s = self.sums;
        self.sums = Sums::ZERO;
        let index = self.blocks;
        self.blocks = self.blocks.wrapping_add(1);
        let centre = if s.centre_seen {
            s.centre_sample
        } else {
            self.sample
        };
        let mut block = Block {
            index,
            time: centre as f64 * self.dt as f64,
            speed_rpm: s.centre_speed * (60.0 / TAU),
            samples: s.samples,
            valid: false,
            static_position: [0.0; 2],
            drift: [0.0; 2],
            envelope: [0.0; 2],
            sync_forward: Complex::ZERO,
            sync_backward: Complex::ZERO,
            sub: Subsynchronous {
                amplitude: 0.0,
                ratio: 0.0,
                frequency: 0.0,
                direction: Direction::Forward,
                counter_amplitude: 0.0,
            },
        };
        let det = s.s0 * s.s2 - s.s1 * s.s1;
        let per_rev = s.samples as f32 / BLOCK_REVOLUTIONS as f32;
        if !(per_rev >= MIN_SAMPLES_PER_REVOLUTION && det > 0.0 && s.s0 > 0.0) {
            return block;
        }
        // Weighted least-squares line z ≈ a + b (u − ½).
        let a = s.z0.scale(s.s2).sub(s.z1.scale(s.s1)).scale(1.0 / det);
        let b = s.z1.scale(s.s0).sub(s.z0.scale(s.s1)).scale(1.0 / det);
        block.valid = true;
        block.static_position = [a.re, a.im];
        block.drift = [b.re, b.im];
        block.envelope = [0.5 * (s.hi[0] - s.lo[0]), 0.5 * (s.hi[1] - s.lo[1])];
        // Bins with the line removed, as radii (m): a tone A e^{±i2πku} sums to A·s0.
        let inv = 1.0 / s.s0;
        let mut fwd = [Complex::ZERO; BINS];
        let mut bwd = [Complex::ZERO; BINS];
        // Squared radii for the peak search (a square root only where a radius is read).
        let mut fsq = [0.0f32; BINS];
        let mut bsq = [0.0f32; BINS];
        for k in 1..BINS {
            let (h, v) = LINE_LEAKAGE[k];
            // Forward: a·H_k + b·(i v_k); backward: a·H_k − b·(i v_k).
            let ib = Complex::new(-b.im * v, b.re * v);
            let line = a.scale(h);
            let f = s.forward[k - 1].sub(line.add(ib)).scale(inv);
            let g = s.backward[k - 1].sub(line.sub(ib)).scale(inv);
            fwd[k] = f;
            bwd[k] = g;
            fsq[k] = f.norm_sq();
            bsq[k] = g.norm_sq();
        }
        block.sync_forward = fwd[SYNC];
        block.sync_backward = bwd[SYNC];
        // The strongest subsynchronous bin of either direction.
        let (mut kf, mut kb) = (SUB_FIRST, SUB_FIRST);
        for k in SUB_FIRST..=SUB_LAST {
            if fsq[k] > fsq[kf] {
                kf = k;
            }
            if bsq[k] > bsq[kb] {
                kb = k;
            }
        }
        let (spec, other, k, direction) = if fsq[kf] >= bsq[kb] {
            (&fwd, &bwd, kf, Direction::Forward)
        } else {
            (&bwd, &fwd, kb, Direction::Backward)
        };
        let (offset, amplitude) = hann_peak(spec, k);
        let ratio = (k as f32 + offset) / BLOCK_REVOLUTIONS as f32;
        block.sub = Subsynchronous {
            amplitude,
            ratio,
            frequency: ratio * block.speed_rpm / 60.0,
            direction,
            counter_amplitude: other[k].norm(),
        };
        block
    }
}

/// The Hann-windowed spectrum of the unit line, bin by bin: `(H_k, v_k)` with
/// `∫ w e^{−i2πku} du = H_k` and `∫ w (u − ½) e^{−i2πku} du = i v_k` over the block
/// (`w = (1 − cos 2πu)/2`): `H_0 = ½`, `H_1 = −¼`, else 0; `v_1 = 3/(16π)`,
/// `v_k = −1/(4π k (k² − 1))` for `k ≥ 2`. A table: the block's end reads it, not a division
/// per bin.
const LINE_LEAKAGE: [(f32, f32); BINS] = {
    let mut t = [(0.0f32, 0.0f32); BINS];
    t[0] = (0.5, 0.0);
    t[1] = (-0.25, 3.0 / (16.0 * PI));
    let mut k = 2;
    while k < BINS {
        let kf = k as f32;
        t[k] = (0.0, -1.0 / (4.0 * PI * kf * (kf * kf - 1.0)));
        k += 1;
    }
    t
};

/// The offset (bins, −½..½) and amplitude of a tone near bin `k` of the bins `m`
/// (Hann window): from the ratio `α` of the larger neighbour to the peak,
/// `d = (2α − 1)/(1 + α)` and the amplitude `m_k / W(d)` with `W(d) = sinc(d)/(1 − d²)`, both
/// exact for the continuous window. The 1x bin's main lobe reaches bin 19, so the last
/// subsynchronous bin looks left only; bin 0 is empty after the trend fit, so bin 1 looks
/// right only.
fn hann_peak(m: &[Complex; BINS], k: usize) -> (f32, f32) {
    let peak = m[k].norm();
    if !(peak > 0.0) {
        return (0.0, 0.0);
    }
    let left = if k > SUB_FIRST { m[k - 1].norm() } else { 0.0 };
    let right = if k < SUB_LAST && k + 1 < BINS {
        m[k + 1].norm()
    } else {
        0.0
    };
    let (nb, sign) = if right >= left {
        (right, 1.0)
    } else {
        (left, -1.0)
    };
    let alpha = (nb / peak).clamp(0.0, 1.0);
    let d = ((2.0 * alpha - 1.0) / (1.0 + alpha)).clamp(0.0, 0.5);
    let w = if d > 1e-4 {
        libm::sinf(PI * d) / (PI * d * (1.0 - d * d))
    } else {
        1.0
    };
    (sign * d, peak / w)
}

#[cfg(test)]
mod tests {
    use super::*;

    const RATE: f32 = 4000.0;

    /// Runs `n` samples of `f(t, φ) -> (x, y)` at speed `rpm(t)` and returns the blocks.
    fn run(
        n: usize,
        rpm: impl Fn(f64) -> f64,
        f: impl Fn(f64, f64) -> (f64, f64),
    ) -> std::vec::Vec<Block> {
        let mut t = BandTracker::new(1.0 / RATE);
        let mut out = std::vec::Vec::new();
        let mut phi = 0.0f64;
        let dt = 1.0 / RATE as f64;
        for i in 0..n {
            let time = i as f64 * dt;
            if i > 0 {
                let w0 = rpm(time - dt) * core::f64::consts::TAU / 60.0;
                let w1 = rpm(time) * core::f64::consts::TAU / 60.0;
                phi += 0.5 * (w0 + w1) * dt;
            }
            let (x, y) = f(time, phi);
            let omega = (rpm(time) * core::f64::consts::TAU / 60.0) as f32;
            if let Some(b) = t.push(x as f32, y as f32, omega) {
                out.push(b);
            }
        }
        out
    }

    /// A circular forward 1x, an elliptic 2x, a static offset and a drift: the 1x reads its
    /// amplitude, the subsynchronous band reads nothing, the static position the offset.
    #[test]
    fn synchronous_lines_stay_out_of_the_band() {
        let (a1, a2, x0, y0, slope) = (10e-6, 4e-6, 20e-6, -15e-6, 2e-6);
        let blocks = run(
            200_000,
            |t| 3000.0 + 300.0 * t,
            |t, phi| {
                (
                    x0 + slope * t + a1 * phi.cos() + a2 * (2.0 * phi).cos(),
                    y0 + a1 * phi.sin() + 0.5 * a2 * (2.0 * phi).sin(),
                )
            },
        );
        assert!(blocks.len() > 20);
        for b in &blocks[1..] {
            assert!(b.valid);
            // 1x: f32 sums over ~1 600 samples; the speed ramp bends the window slightly.
            assert!(
                (b.sync_amplitude() - a1 as f32).abs() < 1e-3 * a1 as f32,
                "{b:?}"
            );
            assert!(b.sync_backward.norm() < 1e-3 * a1 as f32);
            // The band sees neither the 1x, nor the 2x, nor the ramp of the offset.
            assert!(b.sub.amplitude < 2e-3 * a1 as f32, "{:?}", b.sub);
            let t = b.time;
            let want_x = x0 + slope * t;
            assert!(
                (b.static_position[0] as f64 - want_x).abs() < 1e-3 * a1,
                "{b:?}"
            );
            assert!((b.static_position[1] as f64 - y0).abs() < 1e-3 * a1);
        }
    }

    /// A forward whirl at an order between bins: its ratio within a twentieth of a bin, its
    /// amplitude within 1 % (the window's closed-form peak correction).
    #[test]
    fn whirl_ratio_and_amplitude_between_bins() {
        for &(ratio, dir) in &[(0.43, 1.0), (0.475, 1.0), (0.3125, -1.0), (0.81, 1.0)] {
            let aw = 5e-6;
            let blocks = run(
                100_000,
                |_| 6000.0,
                |_, phi| {
                    (
                        aw * (ratio * phi).cos() + 8e-6 * phi.cos(),
                        dir * aw * (ratio * phi).sin() + 8e-6 * phi.sin(),
                    )
                },
            );
            for b in &blocks[1..] {
                let want = if dir > 0.0 {
                    Direction::Forward
                } else {
                    Direction::Backward
                };
                assert_eq!(b.sub.direction, want);
                assert!(
                    (b.sub.ratio - ratio as f32).abs() < 0.05 / 20.0,
                    "{:?}",
                    b.sub
                );
                assert!(
                    (b.sub.amplitude / aw as f32 - 1.0).abs() < 0.01,
                    "{:?}",
                    b.sub
                );
                let f = ratio as f32 * 100.0;
                assert!((b.sub.frequency - f).abs() < 0.003 * f);
            }
        }
    }
}
