//! The lubricant content's discrete balance of a history transient, restated from the
//! scheme's definition (`whirl_kernel::TimeScheme`) independently of the kernel: a total
//! content `W` (m³) sampled at accepted steps must follow the scheme's recurrence with the
//! film's net inflow `Q` (m³/s), `w W − b₁ W₋₁ − b₂ W₋₂ = Q`.

use whirl_kernel::TimeScheme;

/// The recurrence's memory: the last two totals and the step between them.
pub struct ContentBalance {
    scheme: TimeScheme,
    w1: f64,
    w2: f64,
    dt_prev: f64,
    depth: u8,
}

impl ContentBalance {
    /// Starts from the total `w0` of an accepted (quasi-static or initial) step.
    pub fn new(scheme: TimeScheme, w0: f64) -> Self {
        Self {
            scheme,
            w1: w0,
            w2: 0.0,
            dt_prev: 0.0,
            depth: 1,
        }
    }

    /// The step of `dt` (s) to the total `w` with net inflow `q` at its end: returns the
    /// recurrence's defect as a volume, `Δt (w W − b₁ W₋₁ − b₂ W₋₂ − Q)` (m³), and advances.
    /// Second order from the second step on (the first is backward Euler, as the kernel's).
    pub fn step(&mut self, dt: f64, w: f64, q: f64) -> f64 {
        let (a, b1, b2) = if self.scheme == TimeScheme::Bdf2 && self.depth >= 2 {
            let om = dt / self.dt_prev;
            (
                (1.0 + 2.0 * om) / (1.0 + om),
                1.0 + om,
                -om * om / (1.0 + om),
            )
        } else {
            (1.0, 1.0, 0.0)
        };
        let defect = a * w - b1 * self.w1 - b2 * self.w2 - dt * q;
        (self.w2, self.w1, self.dt_prev, self.depth) = (self.w1, w, dt, 2);
        defect
    }
}
