//! Unit conversions used across the crate. Case files and outputs give speeds in rev/min
//! (keys ending in `_rpm`); everything inside computes in rad/s.

/// rad/s per rev/min: 2π/60.
pub const RAD_PER_S_PER_RPM: f64 = core::f64::consts::TAU / 60.0;

/// Speed in rev/min of `omega` rad/s (`omega · 60 / 2π`).
#[inline]
pub fn rpm(omega: f64) -> f64 {
    omega * 60.0 / core::f64::consts::TAU
}

/// Speed in rad/s of `rpm` rev/min (`rpm · 2π / 60`).
#[inline]
pub fn rad_per_s(rpm: f64) -> f64 {
    rpm * core::f64::consts::TAU / 60.0
}

/// rev/min per rad/s: 60/(2π).
pub const RPM_PER_RAD_S: f64 = 60.0 / core::f64::consts::TAU;

/// Standard gravity g_n, m/s² (ISO 80000-3).
pub const STANDARD_GRAVITY: f64 = 9.80665;
