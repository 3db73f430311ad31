//! The motor: the prescribed drum angle `θ(t)`.
//!
//! A [`Spin`] is one segment of the motor's programme, starting at time `t0`
//! with angle `θ0` and speed `ω0`: the speed changes linearly to the target `ω1`
//! over `T` seconds and then holds,
//!
//! ```text
//! θ̇(t) = ω0 + (ω1 − ω0) · min((t − t0) / T, 1)
//! ```
//!
//! so `θ` is quadratic in `t` during the ramp and linear after it. The spin-up
//! of the model, `θ(0) = 0`, `θ̇ = ω · min(t / T_s, 1)`, is the segment
//! `(t0, θ0, ω0, ω1, T) = (0, 0, 0, ω, T_s)`; a later change of speed starts a
//! new segment from the current angle and speed, so `θ` and `θ̇` stay
//! continuous (`θ̈` jumps at segment ends). `T = 0` means the speed is `ω1`
//! from `t0` on, and so does any ramp the `f64` clock cannot resolve: shorter
//! than [`RAMP_ULPS`] ulps of `t0` (so that `t0 + T` would round to about
//! `t0`), or than [`MIN_RAMP`] (so that `θ̈ = Δω/T` could overflow). Any
//! longer ramp is integrated as the ramp it is, so results vary smoothly with
//! `T` down to that limit; whoever starts a segment with an instant change
//! applies the impulse a vanishing ramp would give (see
//! [`crate::simulation`]). Angles are cumulative radians, not wrapped.

/// Ramps shorter than this, s, are instant changes: with `|ω1 − ω0| ≤ 1e4`
/// rad/s it keeps `θ̈` below 1e294 rad/s², and its products finite.
pub const MIN_RAMP: f64 = 1e-290;

/// Ramps shorter than this many ulps of their start time (`ε |t0|`) are
/// instant changes: the clock could not place their end.
pub const RAMP_ULPS: f64 = 8.0;

/// One segment of the motor's programme (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spin {
    /// Start time, s.
    pub t0: f64,
    /// Angle at `t0`, rad.
    pub theta0: f64,
    /// Speed at `t0`, rad/s.
    pub omega0: f64,
    /// Speed after the ramp, rad/s.
    pub omega1: f64,
    /// Ramp duration, s (0: no ramp).
    pub ramp: f64,
}

impl Spin {
    /// A segment from `(t0, θ0, ω0)` to speed `ω1` over `ramp` seconds.
    pub fn new(t0: f64, theta0: f64, omega0: f64, omega1: f64, ramp: f64) -> Spin {
        if ramp > MIN_RAMP && ramp > RAMP_ULPS * f64::EPSILON * t0.abs() && omega0 != omega1 {
            Spin { t0, theta0, omega0, omega1, ramp }
        } else {
            Spin { t0, theta0, omega0: omega1, omega1, ramp: 0.0 }
        }
    }

    /// The motor programme at t = 0 for target speed `omega` and spin-up time
    /// `spin_up` (0: constant speed from rest position θ = 0).
    pub fn start(omega: f64, spin_up: f64) -> Spin {
        Spin::new(0.0, 0.0, 0.0, omega, spin_up)
    }

    /// Angular acceleration during the ramp, rad/s².
    pub fn accel(&self) -> f64 {
        if self.ramp > 0.0 {
            (self.omega1 - self.omega0) / self.ramp
        } else {
            0.0
        }
    }

    /// Time at which the ramp ends (`t0` when there is none), s.
    pub fn ramp_end(&self) -> f64 {
        self.t0 + self.ramp
    }

    /// Whether `t` lies within the ramp (where `θ̈ ≠ 0`).
    pub fn ramping_at(&self, t: f64) -> bool {
        self.ramp > 0.0 && t < self.ramp_end()
    }

    /// `(θ, θ̇, θ̈)` at time `t ≥ t0`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let tau = t - self.t0;
        if self.ramping_at(t) {
            let a = self.accel();
            (self.theta0 + tau * (self.omega0 + 0.5 * a * tau), self.omega0 + a * tau, a)
        } else {
            let theta_end = self.theta0 + 0.5 * (self.omega0 + self.omega1) * self.ramp;
            (theta_end + self.omega1 * (tau - self.ramp), self.omega1, 0.0)
        }
    }

    /// Largest speed reached on `[t0, ∞)`, rad/s.
    pub fn max_speed(&self) -> f64 {
        self.omega0.abs().max(self.omega1.abs())
    }
}

/// The forcing `f = m_c e (θ̇² sin θ − θ̈ cos θ)`, N, for `unbalance = m_c e`.
#[inline]
pub fn forcing(unbalance: f64, (theta, omega, accel): (f64, f64, f64)) -> f64 {
    let (s, c) = theta.sin_cos();
    unbalance * (omega * omega * s - accel * c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spin_up_matches_the_prescribed_speed_law() {
        let (w, ts) = (100.0, 4.0);
        let spin = Spin::start(w, ts);
        for &t in &[0.0, 1.0, 3.999, 4.0, 7.5] {
            let (theta, omega, accel) = spin.at(t);
            let speed = w * f64::min(t / ts, 1.0);
            let angle = if t <= ts { 0.5 * w / ts * t * t } else { 0.5 * w * ts + w * (t - ts) };
            assert!((omega - speed).abs() < 1e-12, "t={t}");
            assert!((theta - angle).abs() < 1e-12 * angle.max(1.0), "t={t}");
            assert_eq!(accel, if t < ts { w / ts } else { 0.0 });
        }
    }

    #[test]
    fn vanishing_ramps_are_instant_changes() {
        // Below 1e-290 s, or below 8 ulps of t0 = 1 s (1.8e-15 s).
        for ramp in [5e-324, 1e-300, 1e-15] {
            let spin = Spin::new(1.0, 0.0, 0.0, 100.0, ramp);
            assert_eq!((spin.ramp, spin.omega0, spin.accel()), (0.0, 100.0, 0.0), "ramp {ramp}");
        }
        // Anything the clock resolves is a ramp, with a finite θ̈ and an end
        // after its start.
        for (t0, ramp) in [(1.0, 1e-12), (0.0, 1e-289), (1e6, 1e-8)] {
            let spin = Spin::new(t0, 0.0, 0.0, 1e4, ramp);
            assert_eq!(spin.ramp, ramp);
            assert!(spin.accel().is_finite() && spin.ramp_end() > t0, "t0 {t0}, ramp {ramp}");
        }
    }

    #[test]
    fn constant_speed_is_omega_t() {
        let spin = Spin::start(7.0, 0.0);
        assert_eq!(spin.at(3.0), (21.0, 7.0, 0.0));
    }

    #[test]
    fn angle_and_speed_are_continuous_at_the_ramp_end() {
        let spin = Spin::new(2.0, 1.0, 10.0, 30.0, 0.5);
        let (a, b) = (spin.at(2.5 - 1e-12), spin.at(2.5));
        assert!((a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9);
    }
}
