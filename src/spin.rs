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

/// A drum angle as an unevaluated sum `hi + lo` (a double-double), rad.
///
/// A long run turns the drum through ωt ~ 1e9 rad, which one `f64` holds only
/// to ½ ulp, about 6e-8 rad; `sin θ` would carry that error into every
/// forcing, seed and frame change. Formed with exact products and sums
/// ([`two_prod`], [`two_sum`]), the angle keeps about 1e-32 of itself, and
/// `sin(hi + lo) = sin hi + lo cos hi` to ~1e-16 absolute.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Angle {
    pub hi: f64,
    pub lo: f64,
}

/// `a + b` exactly, as `(s, err)` with `s = fl(a + b)` (Knuth's two-sum).
#[inline]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Dekker's split of `a` into two 26-bit halves, `a = hi + lo`.
#[inline]
pub fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a · b` exactly, as `(p, err)` with `p = fl(a b)` (Dekker's two-product,
/// with no fused multiply-add: wasm has none, and `f64::mul_add` there is a
/// slow software routine). Exact unless `a b` under- or overflows, or `|a|`,
/// `|b|` exceed about 1e300 (the split's `2^27 a`).
#[inline]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl Angle {
    /// An angle that is one `f64`.
    pub const fn new(theta: f64) -> Angle {
        Angle { hi: theta, lo: 0.0 }
    }

    /// `hi + lo`, renormalised so that `|lo| ≤ ½ ulp(hi)`.
    #[inline]
    fn norm(hi: f64, lo: f64) -> Angle {
        let (hi, e) = two_sum(hi, lo);
        Angle { hi, lo: e }
    }

    /// The angle rounded to one `f64`.
    #[inline]
    pub fn value(self) -> f64 {
        self.hi + self.lo
    }

    /// `self + x` for a double-double `x = (x_hi, x_lo)`.
    #[inline]
    pub fn plus(self, (x_hi, x_lo): (f64, f64)) -> Angle {
        let (s, e) = two_sum(self.hi, x_hi);
        Angle::norm(s, e + (self.lo + x_lo))
    }

    /// `(sin θ, cos θ)` to about 1e-16 absolute, however large θ is:
    /// `sin(hi + lo) = sin hi + lo cos hi` (`lo² ≤ 1e-30` dropped).
    #[inline]
    pub fn sin_cos(self) -> (f64, f64) {
        let (s, c) = crate::trig::sin_cos(self.hi);
        (s + self.lo * c, c - self.lo * s)
    }
}

/// `a · b` for a double-double `b`, as a double-double.
#[inline]
fn mul_dd(a: f64, (b_hi, b_lo): (f64, f64)) -> (f64, f64) {
    let (p, e) = two_prod(a, b_hi);
    two_sum(p, e + a * b_lo)
}

/// `a · b` for double-doubles.
#[inline]
fn mul_dd2((a_hi, a_lo): (f64, f64), (b_hi, b_lo): (f64, f64)) -> (f64, f64) {
    let (p, e) = two_prod(a_hi, b_hi);
    two_sum(p, e + (a_hi * b_lo + a_lo * b_hi))
}

/// One segment of the motor's programme (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spin {
    /// Start time, s.
    pub t0: f64,
    /// Angle at `t0`, rad.
    pub theta0: Angle,
    /// Speed at `t0`, rad/s.
    pub omega0: f64,
    /// Speed after the ramp, rad/s.
    pub omega1: f64,
    /// Ramp duration, s (0: no ramp).
    pub ramp: f64,
}

impl Spin {
    /// A segment from `(t0, θ0, ω0)` to speed `ω1` over `ramp` seconds.
    ///
    /// A ramp too short to resolve becomes an instant change at `t0` whose
    /// angle is moved back by the ramp's lag `(ω1 − ω0) T / 2`, so that
    /// after it the drum is where the ramp would have left it (otherwise the
    /// collapse shifts the phase by that much, 5e-10 rad at `t0 = 1e4 s`,
    /// `Δω = 90 rad/s`, half the constant-speed bar).
    pub fn new(t0: f64, theta0: Angle, omega0: f64, omega1: f64, ramp: f64) -> Spin {
        if ramp > MIN_RAMP && ramp > RAMP_ULPS * f64::EPSILON * t0.abs() && omega0 != omega1 {
            Spin { t0, theta0, omega0, omega1, ramp }
        } else {
            let lag = if ramp > 0.0 && ramp.is_finite() { -0.5 * (omega1 - omega0) * ramp } else { 0.0 };
            Spin { t0, theta0: theta0.plus((lag, 0.0)), omega0: omega1, omega1, ramp: 0.0 }
        }
    }

    /// The motor programme at t = 0 for target speed `omega` and spin-up time
    /// `spin_up` (0: constant speed from rest position θ = 0).
    pub fn start(omega: f64, spin_up: f64) -> Spin {
        Spin::new(0.0, Angle::new(0.0), 0.0, omega, spin_up)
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

    /// `θ̇` at time `t ≥ t0`, rad/s: the speed [`Spin::state`] gives, without the angle.
    #[inline]
    pub fn speed(&self, t: f64) -> f64 {
        if self.ramping_at(t) {
            self.omega0 + self.accel() * (t - self.t0)
        } else {
            self.omega1
        }
    }

    /// `(θ, θ̇, θ̈)` at time `t ≥ t0`, with θ rounded to one `f64` (see
    /// [`Spin::state`] for the angle to full accuracy).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let (theta, omega, accel) = self.state(t);
        (theta.value(), omega, accel)
    }

    /// `(θ, θ̇, θ̈)` at time `t ≥ t0` in plain `f64` arithmetic (θ off by
    /// up to an ulp or so of itself): the textbook formula, for the RK4
    /// baseline ([`crate::rk4`]) only.
    pub fn at_plain(&self, t: f64) -> (f64, f64, f64) {
        let tau = t - self.t0;
        let theta0 = self.theta0.value();
        if self.ramping_at(t) {
            let a = self.accel();
            (theta0 + tau * (self.omega0 + 0.5 * a * tau), self.omega0 + a * tau, a)
        } else {
            let theta_end = theta0 + 0.5 * (self.omega0 + self.omega1) * self.ramp;
            (theta_end + self.omega1 * (tau - self.ramp), self.omega1, 0.0)
        }
    }

    /// `(θ, θ̇, θ̈)` at time `t ≥ t0`, with θ as a double-double: the
    /// elapsed time `τ = t − t0` and every product of the angle law are
    /// formed exactly, so θ is exact to about 1e-32 of itself given the
    /// segment's floats (`θ̇` and `θ̈` are single roundings).
    #[inline]
    pub fn state(&self, t: f64) -> (Angle, f64, f64) {
        self.state_since(two_sum(t, -self.t0), self.ramping_at(t))
    }

    /// [`Spin::state`] at `t + dt`, with the sum formed exactly: a node a
    /// fraction of a substep after `t` is then placed to ~1e-16 of `dt`
    /// rather than to an ulp of `t` (4.5e-13 s at t = 3600 s, 4.5e-9 rad of
    /// phase at 1e4 rad/s).
    /// `dt` is a double-double `(hi, lo)`.
    #[inline]
    pub fn state_after(&self, t: f64, (dt, dt_lo): (f64, f64)) -> (Angle, f64, f64) {
        let (a, b) = two_sum(t, -self.t0);
        let (c, d) = two_sum(a, dt);
        self.state_since(two_sum(c, d + (b + dt_lo)), self.ramping_at(t + dt))
    }

    /// The state a double-double time `tau` after `t0`, in the ramp or not.
    #[inline]
    fn state_since(&self, tau: (f64, f64), ramping: bool) -> (Angle, f64, f64) {
        if ramping {
            let a = self.accel();
            // θ0 + ω0 τ + ½ (ω1 − ω0) τ (τ / T), with τ / T to a double-double.
            let q_hi = tau.0 / self.ramp;
            let (p, e) = two_prod(q_hi, self.ramp);
            let q = two_sum(q_hi, ((tau.0 - p) - e + tau.1) / self.ramp);
            let dw = two_sum(self.omega1, -self.omega0);
            let (h, l) = mul_dd2(mul_dd2(dw, tau), q);
            let theta = self.theta0.plus(mul_dd(self.omega0, tau)).plus((0.5 * h, 0.5 * l));
            (theta, self.omega0 + a * tau.0, a)
        } else if self.ramp > 0.0 {
            // θ0 + ½ (ω0 + ω1) T + ω1 (τ − T).
            let mean = two_sum(self.omega0, self.omega1);
            let (h, l) = mul_dd(self.ramp, mean);
            let after = two_sum(tau.0, -self.ramp);
            let after = two_sum(after.0, after.1 + tau.1);
            (self.theta0.plus((0.5 * h, 0.5 * l)).plus(mul_dd(self.omega1, after)), self.omega1, 0.0)
        } else {
            (self.theta0.plus(mul_dd(self.omega1, tau)), self.omega1, 0.0)
        }
    }

    /// `sin θ`, `cos θ` at time `t` from the double-double angle.
    #[inline]
    pub fn sin_cos_at(&self, t: f64) -> (f64, f64) {
        self.state(t).0.sin_cos()
    }

    /// Largest speed reached on `[t0, ∞)`, rad/s.
    pub fn max_speed(&self) -> f64 {
        self.omega0.abs().max(self.omega1.abs())
    }
}

/// The forcing `f = m_c e (θ̇² sin θ − θ̈ cos θ)`, N, for `unbalance = m_c e`
/// and the drum's [`Spin::state`].
#[inline]
pub fn forcing(unbalance: f64, (theta, omega, accel): (Angle, f64, f64)) -> f64 {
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
            let spin = Spin::new(1.0, Angle::new(0.0), 0.0, 100.0, ramp);
            assert_eq!((spin.ramp, spin.omega0, spin.accel()), (0.0, 100.0, 0.0), "ramp {ramp}");
        }
        // Anything the clock resolves is a ramp, with a finite θ̈ and an end
        // after its start.
        for (t0, ramp) in [(1.0, 1e-12), (0.0, 1e-289), (1e6, 1e-8)] {
            let spin = Spin::new(t0, Angle::new(0.0), 0.0, 1e4, ramp);
            assert_eq!(spin.ramp, ramp);
            assert!(spin.accel().is_finite() && spin.ramp_end() > t0, "t0 {t0}, ramp {ramp}");
        }
    }

    #[test]
    fn the_angle_is_exact_in_long_runs() {
        // θ = ω t after an hour and a day at 1e4 rad/s: hi + lo is the exact
        // product (checked by a fused multiply-add, independent of Dekker's
        // split); one f64 was off by up to ½ ulp, 3.7e-9 rad after an hour.
        let w = 1e4 + 1.0 / 3.0;
        let spin = Spin::start(w, 0.0);
        for t in [3600.0 + 1.0 / 60.0, 86_400.0 + 0.1, 3.0e5 / 7.0] {
            let (theta, _, _) = spin.state(t);
            assert_eq!(theta.hi, w * t);
            assert_eq!(theta.lo, w.mul_add(t, -theta.hi), "t = {t}");
            let (s, c) = theta.sin_cos();
            assert!((s * s + c * c - 1.0).abs() < 1e-15);
        }
        // A later segment and a ramp: continuity at the ramp's end to the
        // double-double's accuracy, not to an ulp of θ ~ 1e8.
        let ramp = Spin::new(1e4 + 1.0 / 3.0, Angle::new(1e8 / 3.0), 1e4, 1e4 - 90.0, 7.0 / 3.0);
        let end = ramp.ramp_end();
        let just_before = end - end * f64::EPSILON;
        let (before, after) = (ramp.state(just_before), ramp.state(end));
        let dt = end - just_before;
        let gap = (after.0.hi - before.0.hi) + (after.0.lo - before.0.lo);
        assert!((gap - (1e4 - 90.0) * dt).abs() < 1e-12, "gap {gap:e}");
    }

    #[test]
    fn a_collapsed_ramp_keeps_the_ramps_phase() {
        // 1e-11 s from 10 to 100 rad/s at t0 = 1e4 s is under 8 ulps of t0,
        // so an instant change; it used to lead the ramp by Δω T / 2 =
        // 4.5e-10 rad. Now the angle after it is the ramp's:
        // θ0 + ω1 (t − t0) − Δω T / 2.
        let (t0, ramp) = (1e4, 1e-11);
        let spin = Spin::new(t0, Angle::new(0.0), 10.0, 100.0, ramp);
        assert_eq!(spin.ramp, 0.0);
        let instant = Spin::new(t0, Angle::new(0.0), 10.0, 100.0, 0.0);
        let t = t0 + 1.0;
        let lag = spin.state(t).0.value() - instant.state(t).0.value();
        assert!((lag + 0.5 * 90.0 * ramp).abs() < 1e-15, "lag {lag:e}");
    }

    #[test]
    fn constant_speed_is_omega_t() {
        let spin = Spin::start(7.0, 0.0);
        assert_eq!(spin.at(3.0), (21.0, 7.0, 0.0));
    }

    #[test]
    fn angle_and_speed_are_continuous_at_the_ramp_end() {
        let spin = Spin::new(2.0, Angle::new(1.0), 10.0, 30.0, 0.5);
        let (a, b) = (spin.at(2.5 - 1e-12), spin.at(2.5));
        assert!((a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9);
    }
}
