//! Closed-form solutions, for checking the integrator. They share no code
//! with it: the homogeneous motion comes from the characteristic roots, not
//! from a matrix exponential, and the drum law is written out again here.
//!
//! For `m Δÿ + c Δẏ + k Δy = f(t)` with `σ = c / 2m`, `ω_n² = k / m` and
//! `ω_d² = ω_n² − σ²`, the free motion from `(u0, v0)` is
//!
//! ```text
//! u(t) = e^{−σt} [u0 C(t) + (v0 + σ u0) S(t)]
//! C = cos ω_d t,  S = sin(ω_d t)/ω_d     (underdamped, ω_d² > 0)
//! C = 1,          S = t                  (critically damped)
//! C = cosh μt,    S = sinh(μt)/μ,  μ² = −ω_d²   (overdamped)
//! ```
//!
//! * Constant speed, `f = F0 sin ωt`: `Δy = Δy_p + u`, with the particular
//!   solution `Δy_p = Im(F0 e^{iωt} / (k − m ω² + i c ω))`, or, undamped at
//!   exactly `ω = ω_n`, `Δy_p = −F0 t cos(ωt) / (2 m ω)`; `u` starts from the
//!   initial conditions minus `Δy_p(0)`.
//! * Spin-up: Duhamel's integral `Δy(t) = u(t) + ∫₀ᵗ S̃(t − τ) f(τ) dτ / m`,
//!   `S̃ = e^{−στ} S(τ)`, evaluated on short panels with 5-point Gauss–Legendre
//!   quadrature (degree 9). It is closed-form apart from that quadrature,
//!   whose error is estimated by halving the panels (see the tests).
//! * Spin-up far above resonance: the same Duhamel integral for the centre of
//!   mass `z = Δy + u sin θ` (`u = m_c e / m_T`), which obeys
//!   `m z̈ + c ż + k z = u (c θ̇ cos θ + k sin θ)` (substitute `Δy = z − u sin θ`
//!   into the equation above: the `m u d²(sin θ)/dt²` terms cancel). Its
//!   forcing carries no `ω²`, so the rounding of the drum phase, which the
//!   `Δy` integral multiplies by up to `r`, costs it only `u δ`; and
//!   `Δy = z − u sin θ` at the end.

use crate::model::Params;

/// `a · b` exactly as `(p, err)`, by a fused multiply-add: independent of
/// the simulation's Dekker split (native only; this module is for tests).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// `k − m ω²` from exact products, rounded once.
fn dynamic_stiffness(m: f64, k: f64, w: f64) -> f64 {
    let (p1, e1) = two_prod(m, w);
    let (p2, e2) = two_prod(p1, w);
    // k − p2 is exact wherever it cancels (Sterbenz); elsewhere its rounding
    // is ½ ulp of the result.
    (k - p2) - (e2 + e1 * w)
}

/// Free motion of `m ẍ + c ẋ + k x = 0`.
#[derive(Clone, Copy, Debug)]
pub struct Free {
    sigma: f64,
    /// `ω_d²`; negative when overdamped.
    wd2: f64,
    /// `ω_n² = k/m`, kept as given: recovered from `ω_d² + σ²` it would carry
    /// the rounding of `σ²`, which is `ζ²` times larger.
    wn2: f64,
}

impl Free {
    pub fn new(mass: f64, damping: f64, stiffness: f64) -> Free {
        let sigma = damping / (2.0 * mass);
        let wn2 = stiffness / mass;
        Free { sigma, wd2: wn2 - sigma * sigma, wn2 }
    }

    /// `e^{−σt} (C, S, C', S')` at `t`, formed so that an overdamped case
    /// neither overflows nor cancels (see the branches).
    fn basis(&self, t: f64) -> (f64, f64, f64, f64) {
        let sigma = self.sigma;
        if self.wd2 > 0.0 {
            let wd = self.wd2.sqrt();
            let e = (-sigma * t).exp();
            let (s, c) = (wd * t).sin_cos();
            (e * c, e * s / wd, -e * wd * s, e * c)
        } else if self.wd2 < 0.0 {
            let mu = (-self.wd2).sqrt();
            let (ch, sh) = if mu * t < 20.0 {
                // sinh directly: as half the difference of the two decays it
                // would lose ε/(μt) of itself at short times.
                let e = (-sigma * t).exp();
                (e * (mu * t).cosh(), e * (mu * t).sinh())
            } else {
                // The fast decay is below 4e-18 of the slow one here, and the
                // product form would overflow cosh.
                let (slow, fast) = ((-(sigma - mu) * t).exp(), (-(sigma + mu) * t).exp());
                (0.5 * (slow + fast), 0.5 * (slow - fast))
            };
            (ch, sh / mu, mu * sh, ch)
        } else {
            let e = (-sigma * t).exp();
            (e, e * t, 0.0, e)
        }
    }

    /// `(u, u̇)` at `t` from `(u0, v0)` at 0.
    pub fn at(&self, t: f64, u0: f64, v0: f64) -> (f64, f64) {
        let sigma = self.sigma;
        if self.wd2 < 0.0 && (-self.wd2).sqrt() > 0.5 * sigma {
            // Strongly overdamped: as the sum of the two decays e^{λt}, with
            // the slow root λ₁ = −(σ − μ) formed as −ω_n²/(σ + μ). In the
            // cosh/sinh form both it and u̇ = −σu + … would cancel terms of
            // size σ down to ω_n²/σ, losing ζ² of the digits.
            let mu = (-self.wd2).sqrt();
            let (slow, fast) = (-self.wn2 / (sigma + mu), -(sigma + mu));
            let a = (v0 - fast * u0) / (2.0 * mu);
            let b = (slow * u0 - v0) / (2.0 * mu);
            if fast * t > -1.0 {
                // Before the fast decay: e^{λt} = 1 + expm1(λt), with a + b = u0
                // and λ₁a + λ₂b = v0, so no two decays near 1 are subtracted.
                let (ms, mf) = ((slow * t).exp_m1(), (fast * t).exp_m1());
                return (u0 + a * ms + b * mf, v0 + slow * a * ms + fast * b * mf);
            }
            let (es, ef) = ((slow * t).exp(), (fast * t).exp());
            return (a * es + b * ef, slow * a * es + fast * b * ef);
        }
        let (c, s, dc, ds) = self.basis(t);
        let b = v0 + sigma * u0;
        let u = u0 * c + b * s;
        let du = -sigma * u + u0 * dc + b * ds;
        (u, du)
    }
}

/// `(Δy, Δẏ)` at time `t` for a drum turning at constant `drum_speed` from
/// `θ(0) = 0`, from the initial conditions in `p`.
pub fn constant_speed(p: &Params, t: f64) -> (f64, f64) {
    constant_speed_from(p, 0.0, (p.initial_displacement, p.initial_velocity), t)
}

/// `(Δy, Δẏ)` a time `tau` after the state `start = (Δy, Δẏ)` with the drum at
/// angle `theta0`, turning at constant `drum_speed` (`θ = θ0 + ω τ`).
pub fn constant_speed_from(p: &Params, theta0: f64, start: (f64, f64), tau: f64) -> (f64, f64) {
    let (m, c, k, w) = (p.total_mass(), p.damping, p.stiffness, p.drum_speed);
    let f0 = p.clothes_mass * p.eccentricity * w * w;
    // k − m ω² with exact products, so that near resonance the particular
    // solution is not 1e-16/|1 − r²| off.
    let re = dynamic_stiffness(m, k, w);
    let im = c * w;
    // Undamped resonance to within 8 ulps of k: there the beat period of the
    // residue is far beyond any run, and the secular solution is the one to
    // compare with (the beating form would cancel two terms 1e13 times
    // larger than the motion).
    let secular = im == 0.0 && re.abs() <= 8.0 * f64::EPSILON * k;
    let particular = |tau: f64| -> (f64, f64) {
        // θ0 + ω τ as a double-double, so that a long run's phase is exact:
        // sin(hi + lo) = sin hi + lo cos hi.
        let (wt, lo) = two_prod(w, tau);
        let hi = theta0 + wt;
        // Knuth's two-sum of θ0 and ω τ.
        let (bb, aa) = (hi - theta0, hi - (hi - theta0));
        let lo = lo + ((theta0 - aa) + (wt - bb));
        let (sh, ch) = hi.sin_cos();
        let (s, co) = (sh + lo * ch, ch - lo * sh);
        if f0 == 0.0 {
            return (0.0, 0.0);
        }
        if secular {
            let a = f0 / (2.0 * m * w);
            return (-a * tau * co, -a * co + a * w * tau * s);
        }
        // F0 e^{iθ} / (re + i im) = F0 e^{iθ} (re − i im) / |·|²
        let d = re * re + im * im;
        let (g_re, g_im) = (f0 * re / d, -f0 * im / d);
        // Im((g_re + i g_im)(cos + i sin)) and its time derivative.
        (g_re * s + g_im * co, w * (g_re * co - g_im * s))
    };
    let (p0, dp0) = particular(0.0);
    let (pt, dpt) = particular(tau);
    let (u, du) = Free::new(m, c, k).at(tau, start.0 - p0, start.1 - dp0);
    (pt + u, dpt + du)
}

/// `a + b` exactly as `(s, err)` (Knuth).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// The product of two unevaluated sums `a.0 + a.1` and `b.0 + b.1`, to about
/// 1e-32 of itself.
fn mul2(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p, e) = two_prod(a.0, b.0);
    two_sum(p, e + (a.0 * b.1 + a.1 * b.0))
}

/// The prescribed spin-up, written out: `(sin θ, cos θ, θ̇, θ̈)`. The angle
/// `θ = ω t²/(2 T_s)` (then `ω T_s/2 + ω (t − T_s)`) is formed as an
/// unevaluated sum `θ_hi + θ_lo`, with `t / T_s` to a double-double, so it
/// is exact to ~1e-32 of itself: rounded to one `f64`, θ ≈ 9e4 rad (12 s
/// towards 1e4 rad/s) is off by up to 7e-12 rad, which is the size of the
/// error the references are meant to measure.
fn spin_up_law(w: f64, ts: f64, t: f64) -> (f64, f64, f64, f64) {
    let ((hi, lo), dth, ddth) = if ts > 0.0 && t < ts {
        let q = t / ts;
        let q = (q, (-q).mul_add(ts, t) / ts);
        let (h, l) = mul2(two_prod(w, t), q);
        ((0.5 * h, 0.5 * l), w * q.0, w / ts)
    } else {
        let (h, l) = two_prod(w, ts);
        let after = two_sum(t, -ts);
        let (a, b) = mul2((w, 0.0), after);
        let (s, e) = two_sum(0.5 * h, a);
        ((s, e + 0.5 * l + b), w, 0.0)
    };
    let (sh, ch) = hi.sin_cos();
    (sh + lo * ch, ch - lo * sh, dth, ddth)
}

/// 5-point Gauss–Legendre on [−1, 1].
fn gl5() -> [(f64, f64); 5] {
    let a = (5.0 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let b = (5.0 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let wa = (322.0 + 13.0 * 70.0f64.sqrt()) / 900.0;
    let wb = (322.0 - 13.0 * 70.0f64.sqrt()) / 900.0;
    [(-b, wb), (-a, wa), (0.0, 128.0 / 225.0), (a, wa), (b, wb)]
}

/// Duhamel reference for the spin-up in `p` (`θ̇ = ω min(t/T_s, 1)`): `(Δy, Δẏ)`
/// at each of the increasing `times`, marching panels no longer than `panel`.
pub fn spin_up(p: &Params, times: &[f64], panel: f64) -> Vec<(f64, f64)> {
    let unbalance = p.clothes_mass * p.eccentricity;
    let (w, ts) = (p.drum_speed, p.spin_up_time);
    let force = |t: f64| {
        let (sn, cs, dth, ddth) = spin_up_law(w, ts, t);
        unbalance * (dth * dth * sn - ddth * cs)
    };
    duhamel(p, times, panel, (p.initial_displacement, p.initial_velocity), force, ts)
}

/// Duhamel reference for any prescribed drum law `law(t) = (θ, θ̇, θ̈)`
/// whose `θ̈` jumps only at `kink` (a run-down's end, say): `(Δy, Δẏ)` at each
/// of the increasing `times` from the initial conditions in `p`.
pub fn prescribed(
    p: &Params,
    law: impl Fn(f64) -> (f64, f64, f64),
    kink: f64,
    times: &[f64],
    panel: f64,
) -> Vec<(f64, f64)> {
    let unbalance = p.clothes_mass * p.eccentricity;
    let force = |t: f64| {
        let (th, dth, ddth) = law(t);
        unbalance * (dth * dth * th.sin() - ddth * th.cos())
    };
    duhamel(p, times, panel, (p.initial_displacement, p.initial_velocity), force, kink)
}

/// [`spin_up`] by way of the centre of mass (see the module docs): the
/// reference far above resonance.
pub fn spin_up_centre_of_mass(p: &Params, times: &[f64], panel: f64) -> Vec<(f64, f64)> {
    let (c, k) = (p.damping, p.stiffness);
    let u = p.clothes_mass * p.eccentricity / p.total_mass();
    let (w, ts) = (p.drum_speed, p.spin_up_time);
    let force = |t: f64| {
        let (sn, cs, dth, _) = spin_up_law(w, ts, t);
        u * (c * dth * cs + k * sn)
    };
    let (_, _, dth0, _) = spin_up_law(w, ts, 0.0);
    let start = (p.initial_displacement, p.initial_velocity + u * dth0);
    let z = duhamel(p, times, panel, start, force, ts);
    times
        .iter()
        .zip(z)
        .map(|(&t, (z, dz))| {
            let (sn, cs, dth, _) = spin_up_law(w, ts, t);
            (z - u * sn, dz - u * dth * cs)
        })
        .collect()
}

/// `(x, ẋ)` of `m ẍ + c ẋ + k x = force(t)` from `start` at `t = 0`, at each
/// of the increasing `times`, by Duhamel's integral on panels no longer than
/// `panel` that never straddle `ts` (the end of the ramp), where `force` jumps.
fn duhamel(
    p: &Params,
    times: &[f64],
    panel: f64,
    start: (f64, f64),
    force: impl Fn(f64) -> f64,
    ts: f64,
) -> Vec<(f64, f64)> {
    let (m, c, k) = (p.total_mass(), p.damping, p.stiffness);
    let free = Free::new(m, c, k);
    let nodes = gl5();
    // One panel [a, b] that does not straddle T_s: free motion of the state
    // plus the forced response ∫ S̃(b − τ) f(τ) dτ / m and its derivative.
    let panel_step = |(x, v): (f64, f64), a: f64, b: f64| -> (f64, f64) {
        let (mut x1, mut v1) = free.at(b - a, x, v);
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        for &(xi, wi) in &nodes {
            let tau = mid + half * xi;
            let (g, dg) = free.at(b - tau, 0.0, 1.0 / m);
            let fw = wi * half * force(tau);
            x1 += g * fw;
            v1 += dg * fw;
        }
        (x1, v1)
    };
    let advance = |s: (f64, f64), a: f64, b: f64| -> (f64, f64) {
        if a < ts && ts < b {
            panel_step(panel_step(s, a, ts), ts, b)
        } else {
            panel_step(s, a, b)
        }
    };
    let mut out = Vec::with_capacity(times.len());
    let (mut t, mut s) = (0.0, start);
    for &target in times {
        while t + panel <= target {
            s = advance(s, t, t + panel);
            t += panel;
        }
        out.push(if target > t { advance(s, t, target) } else { s });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Param;

    #[test]
    fn constant_speed_satisfies_the_equation_of_motion() {
        // Residual of m Δÿ + c Δẏ + k Δy − F0 sin ωt, with Δÿ by central
        // differences, relative to the sum of the terms' sizes; the difference
        // quotient's own error is about (hω)²/6 of the inertia term.
        let mut p = Params::default();
        p.set(Param::InitialDisplacement, 0.003).unwrap();
        p.set(Param::InitialVelocity, -0.05).unwrap();
        // m_T = 62.5 kg makes ω_n = 40 rad/s exactly, so (0, 40) is undamped
        // resonance exactly: the secular t cos ωt branch.
        p.set(Param::WasherMass, 47.0).unwrap();
        for (c, w) in [(500.0, 104.0), (0.0, 40.0), (0.0, 36.0), (5000.0, 20.0), (20000.0, 60.0)] {
            p.set(Param::Damping, c).unwrap();
            p.set(Param::DrumSpeed, w).unwrap();
            let f0 = p.clothes_mass * p.eccentricity * w * w;
            let h = 1e-5;
            for t in [0.3, 1.7, 5.0] {
                let (x, v) = constant_speed(&p, t);
                let acc = (constant_speed(&p, t + h).1 - constant_speed(&p, t - h).1) / (2.0 * h);
                let terms = [p.total_mass() * acc, c * v, p.stiffness * x, -f0 * (w * t).sin()];
                let res: f64 = terms.iter().sum();
                let scale: f64 = terms.iter().map(|v| v.abs()).sum();
                assert!(res.abs() < 1e-7 * scale, "c={c} ω={w} t={t}: residual {res:e}");
            }
            let (x0, v0) = constant_speed(&p, 0.0);
            assert!((x0 - 0.003).abs() < 1e-15 && (v0 + 0.05).abs() < 1e-14, "{x0} {v0}");
        }
    }

    #[test]
    fn strongly_overdamped_free_motion_satisfies_its_equation() {
        // At ζ = 1e3 and 1e6 the slow mode's velocity is ω_n²/(2σ) times the
        // displacement; the cosh/sinh form lost 8ε ζ² of it (1e-9 and 1e3
        // relative). Residual of m ü + c u̇ + k u, relative to k |u|, with ü
        // by central differences of u̇ on the slow time scale (the fast mode
        // has long decayed at the times checked).
        // Values with no short binary expansion, so that σ² rounds.
        let (m, k): (f64, f64) = (63.7, 1.23e5 / 3.0);
        for zeta in [1e3, 1e6] {
            let c = zeta * 2.0 * (k * m).sqrt();
            let free = Free::new(m, c, k);
            let slow = k / c;
            for t in [0.3 / slow, 3.0 / slow] {
                let h = 1e-3 / slow;
                let (u, v) = free.at(t, 0.01, -0.5);
                let acc = (free.at(t + h, 0.01, -0.5).1 - free.at(t - h, 0.01, -0.5).1) / (2.0 * h);
                let residual = m * acc + c * v + k * u;
                assert!(residual.abs() <= 1e-11 * (k * u).abs(), "ζ = {zeta:e}, t = {t:e}: {:e}", residual / (k * u));
            }
        }
    }
}
