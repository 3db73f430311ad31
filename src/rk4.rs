//! A plain classical Runge–Kutta integrator of the same equation, one RK4 step
//! per call with no substepping: the baseline the benchmark compares against
//! (and what a quick browser toy would do). Not used by [`crate::Simulation`].
//!
//! `Δÿ = (f(t) − c Δẏ − k Δy) / m_T` with `f` from [`crate::spin::forcing`].

use crate::integrator::{Coefficients, State};
use crate::spin::{forcing, Angle, Spin};

fn derivative(k: &Coefficients, spin: &Spin, t: f64, s: State) -> State {
    // The plain baseline: the drum angle as one f64, as a textbook RK4 has it.
    let (theta, speed, accel) = spin.at_plain(t);
    let f = forcing(k.unbalance, (Angle::new(theta), speed, accel));
    [s[1], (f - k.damping * s[1] - k.stiffness * s[0]) / k.mass]
}

/// One RK4 step of length `dt` from time `t`.
pub fn step(k: &Coefficients, spin: &Spin, t: f64, s: &mut State, dt: f64) {
    let add = |a: State, b: State, h: f64| [a[0] + h * b[0], a[1] + h * b[1]];
    let k1 = derivative(k, spin, t, *s);
    let k2 = derivative(k, spin, t + 0.5 * dt, add(*s, k1, 0.5 * dt));
    let k3 = derivative(k, spin, t + 0.5 * dt, add(*s, k2, 0.5 * dt));
    let k4 = derivative(k, spin, t + dt, add(*s, k3, dt));
    for i in 0..2 {
        s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}
