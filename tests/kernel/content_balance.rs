//! The lubricant content's discrete balance of a history transient, restated from the
//! scheme's definition (`whirl_kernel::TimeScheme`) independently of the kernel: a total
//! content `W` (m³) sampled at accepted steps must follow the scheme's recurrence with the
//! film's net inflow `Q` (m³/s), `w W − b₁ W₋₁ − b₂ W₋₂ = Q`; for TR-BDF2 the trapezoidal
//! rule `W − W₋₁ = Δt (Q + Q₋₁)/2` on its first stages and the backward difference through
//! the step's start on its second.

use whirl_kernel::TimeScheme;

/// The recurrence's memory: the last two totals and the step between them.
pub struct ContentBalance {
    scheme: TimeScheme,
    w1: f64,
    w2: f64,
    dt_prev: f64,
    depth: u8,
    /// TR-BDF2: the net inflow at the end of the last second stage (`None` before one).
    q_prev: Option<f64>,
    /// TR-BDF2: the next step is a second stage.
    mid: bool,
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
            q_prev: None,
            mid: false,
        }
    }

    /// The step of `dt` (s) to the total `w` with net inflow `q` at its end: returns the
    /// recurrence's defect as a volume, `Δt (w W − b₁ W₋₁ − b₂ W₋₂ − Q)` (m³), and advances.
    /// Second order from the second step on (the first is backward Euler, as the kernel's).
    /// For TR-BDF2 each call is one stage, alternating as the kernel's.
    pub fn step(&mut self, dt: f64, w: f64, q: f64) -> f64 {
        let bdf2 = |dt_prev: f64| {
            let om = dt / dt_prev;
            (
                (1.0 + 2.0 * om) / (1.0 + om),
                1.0 + om,
                -om * om / (1.0 + om),
            )
        };
        let defect = match (self.scheme, self.mid) {
            (TimeScheme::TrBdf2, false) => {
                self.mid = true;
                match self.q_prev {
                    Some(q0) => w - self.w1 - 0.5 * dt * (q + q0),
                    None => w - self.w1 - dt * q,
                }
            }
            (TimeScheme::TrBdf2, true) => {
                self.mid = false;
                self.q_prev = Some(q);
                let (a, b1, b2) = bdf2(self.dt_prev);
                a * w - b1 * self.w1 - b2 * self.w2 - dt * q
            }
            (TimeScheme::Bdf2, _) if self.depth >= 2 => {
                let (a, b1, b2) = bdf2(self.dt_prev);
                a * w - b1 * self.w1 - b2 * self.w2 - dt * q
            }
            _ => w - self.w1 - dt * q,
        };
        (self.w2, self.w1, self.dt_prev, self.depth) = (self.w1, w, dt, 2);
        defect
    }
}
