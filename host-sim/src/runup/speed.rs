//! The speed profile of a run-up: Ω(t) piecewise linear through points (a ramp has two),
//! its acceleration and the exact spin angle.

/// Speed profile: piecewise linear Ω(t) through points (a ramp has two).
#[derive(Clone, Debug)]
pub struct SpeedProfile {
    /// (t s, Ω rad/s), times increasing from 0.
    points: Vec<(f64, f64)>,
}

impl SpeedProfile {
    /// A linear ramp from `start` to `end` (rad/s) over `duration` (s).
    pub fn ramp(start: f64, end: f64, duration: f64) -> Self {
        Self {
            points: vec![(0.0, start), (duration, end)],
        }
    }
    /// Through `points` (t s, Ω rad/s), times increasing from 0 (validated by the case).
    pub fn table(points: Vec<(f64, f64)>) -> Self {
        Self { points }
    }
    /// Segment index of time t (the segment starting at or before t; the last one beyond).
    fn segment(&self, t: f64) -> usize {
        let n = self.points.len();
        match self.points.iter().rposition(|p| p.0 <= t) {
            Some(i) => i.min(n - 2),
            None => 0,
        }
    }
    /// Ω(t), rad/s.
    pub fn speed(&self, t: f64) -> f64 {
        let i = self.segment(t);
        let (t0, w0) = self.points[i];
        w0 + self.slope(i) * (t - t0)
    }
    fn slope(&self, i: usize) -> f64 {
        let ((t0, w0), (t1, w1)) = (self.points[i], self.points[i + 1]);
        (w1 - w0) / (t1 - t0)
    }
    /// Ω̇ at time t, rad/s² (of the segment starting at or before t).
    pub fn acceleration(&self, t: f64) -> f64 {
        self.slope(self.segment(t))
    }
    /// Spin angle φ(t) = ∫₀ᵗ Ω, rad (exact for the piecewise-linear profile).
    pub fn angle(&self, t: f64) -> f64 {
        let i = self.segment(t);
        let mut phi = 0.0;
        for k in 0..i {
            let ((a, wa), (b, wb)) = (self.points[k], self.points[k + 1]);
            phi += 0.5 * (wa + wb) * (b - a);
        }
        let (t0, w0) = self.points[i];
        let d = t - t0;
        phi + w0 * d + 0.5 * self.slope(i) * d * d
    }
    /// Speed at t = 0, rad/s.
    pub fn start(&self) -> f64 {
        self.points[0].1
    }
    /// Largest speed, rad/s.
    pub fn max(&self) -> f64 {
        self.points.iter().map(|p| p.1).fold(f64::MIN, f64::max)
    }
    /// End time, s.
    pub fn duration(&self) -> f64 {
        self.points[self.points.len() - 1].0
    }
    /// The first breakpoint after t, s (the end if none).
    pub fn next_break(&self, t: f64) -> f64 {
        self.points
            .iter()
            .map(|p| p.0)
            .find(|&b| b > t * (1.0 + 1e-12) + 1e-15)
            .unwrap_or_else(|| self.duration())
    }
}

#[cfg(test)]
mod tests {
    use super::SpeedProfile;

    /// The spin angle of a piecewise-linear profile against a fine midpoint quadrature of
    /// Ω(t) (exact for linear segments up to rounding: 1e-9 relative), and the speed's
    /// continuity and slopes at the breakpoints.
    #[test]
    fn table_profile_integrates_its_angle_exactly() {
        let p = SpeedProfile::table(vec![
            (0.0, 400.0),
            (1.0, 1000.0),
            (1.5, 1000.0),
            (3.0, 200.0),
        ]);
        let n = 300_000;
        let dt = 3.0 / n as f64;
        let mut phi = 0.0;
        for k in 0..n {
            let t = (k as f64 + 0.5) * dt;
            phi += p.speed(t) * dt;
            if (k + 1) % 50_000 == 0 {
                let t1 = (k + 1) as f64 * dt;
                assert!(
                    (p.angle(t1) - phi).abs() < 1e-9 * phi,
                    "{t1}: {} vs {phi}",
                    p.angle(t1)
                );
            }
        }
        assert_eq!(p.speed(1.0), 1000.0);
        assert_eq!(p.acceleration(0.5), 600.0);
        assert_eq!(p.acceleration(1.2), 0.0);
        assert!((p.acceleration(2.0) + 800.0 / 1.5).abs() < 1e-12);
        assert_eq!(p.next_break(0.2), 1.0);
        assert_eq!(p.next_break(1.0), 1.5);
        assert_eq!(p.next_break(2.9), 3.0);
        assert_eq!((p.start(), p.max(), p.duration()), (400.0, 1000.0, 3.0));
        let r = SpeedProfile::ramp(100.0, 300.0, 2.0);
        assert!((r.angle(2.0) - 400.0).abs() < 1e-12);
    }
}
