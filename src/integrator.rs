//! Time stepping that is exact up to round-off, for any step length.
//!
//! The equation is linear, `m Δÿ + c Δẏ + k Δy = f(t)`, so its exact solution
//! over a substep of length `h` is the variation-of-constants formula
//!
//! ```text
//! x(t + h) = Φ(h) x(t) + ∫₀ʰ Φ(h − τ) b f(t + τ) dτ,     x = (Δy, Δẏ)
//! ```
//!
//! with `Φ(h) = exp(M h)` the homogeneous propagator. The integrator works in
//! scaled coordinates `z = (Δy, Δẏ / ω_n)`, in which
//! `M = [[0, ω_n], [−ω_n, −2σ]]`, `2σ = c/m`, and every entry is a rate of the
//! same kind, so a matrix norm measures how much happens in a substep.
//!
//! * **Constant drum speed** (`θ = θ₀ + ω t`). The forcing `F0 sin θ` is itself
//!   the solution of a linear ODE, so appending `a sin θ` and `a cos θ`
//!   (`a = F0/k`, the static deflection under `F0`) to the state makes the whole
//!   system linear and time-invariant:
//!
//!   ```text
//!   d/dt [z0, z1, z2, z3] = [[0, ω_n, 0, 0], [−ω_n, −2σ, ω_n, 0], [0, 0, 0, ω], [0, 0, −ω, 0]] z
//!   ```
//!
//!   and one 4×4 matrix exponential (glam's `DMat4`) advances it exactly. It
//!   stays exact at resonance with no damping (`t cos ωt` growth), where a
//!   particular-solution formula would divide by zero. The appended states are
//!   re-seeded from the exact drum angle every substep, so their phase never
//!   drifts.
//! * **During a speed ramp** the forcing `m_c e (θ̇² sin θ − θ̈ cos θ)` is a chirp,
//!   not an LTI signal. The integral above is taken with 8-point Gauss–Legendre
//!   quadrature (exact for polynomials of degree 15) against the exact `Φ`, so
//!   the only error is the quadrature's, about `(ρh)¹⁶/16!`-small.
//!
//! Substeps are sized so that `ρ h ≤ 1`, with `ρ` the 1-norm of the scaled
//! system matrix plus the forcing's own bandwidth (`θ̇` and `√|θ̈|` during a
//! ramp); steps never straddle the end of a ramp, where `θ̈` jumps. The matrix
//! exponentials use a degree-16 Taylor polynomial after scaling the argument's
//! norm below ½ (truncation below 1e-19, far under round-off), with squaring.
//! They are cached per substep length, so steady frame rates pay for them once.
//!
//! Nothing here allocates.

use crate::spin::{forcing, Spin};
use glam::{DMat2, DMat4, DVec2, DVec4};
use std::ops::{Add, Mul};

/// Index of `Δy` (m) in [`State`].
pub const DISPLACEMENT: usize = 0;
/// Index of `Δẏ` (m/s) in [`State`].
pub const VELOCITY: usize = 1;
/// The time-varying state: `[Δy, Δẏ]`.
pub type State = [f64; 2];

/// Largest `ρ h` a substep may take (see the module docs).
const SUBSTEP_RATE_LIMIT: f64 = 1.0;

/// Coefficients of `m Δÿ + c Δẏ + k Δy = m_c e (θ̇² sin θ − θ̈ cos θ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// `m_T`, kg (> 0).
    pub mass: f64,
    /// `c`, N·s/m (≥ 0).
    pub damping: f64,
    /// `k`, N/m (> 0).
    pub stiffness: f64,
    /// `m_c e`, kg·m.
    pub unbalance: f64,
}

/// Gauss–Legendre nodes on [0, 1] and their weights, 8 points.
const GAUSS_NODES: usize = 8;
const GL8: [(f64, f64); GAUSS_NODES] = {
    const X: [f64; 4] =
        [0.183_434_642_495_649_8, 0.525_532_409_916_329, 0.796_666_477_413_626_7, 0.960_289_856_497_536_3];
    const W: [f64; 4] =
        [0.362_683_783_378_362, 0.313_706_645_877_887_3, 0.222_381_034_453_374_5, 0.101_228_536_290_376_3];
    [
        (0.5 - 0.5 * X[3], 0.5 * W[3]),
        (0.5 - 0.5 * X[2], 0.5 * W[2]),
        (0.5 - 0.5 * X[1], 0.5 * W[1]),
        (0.5 - 0.5 * X[0], 0.5 * W[0]),
        (0.5 + 0.5 * X[0], 0.5 * W[0]),
        (0.5 + 0.5 * X[1], 0.5 * W[1]),
        (0.5 + 0.5 * X[2], 0.5 * W[2]),
        (0.5 + 0.5 * X[3], 0.5 * W[3]),
    ]
};

/// `exp(a)` for a small square matrix whose 1-norm is `norm`: Taylor degree
/// 16 on `a / 2^s` with `‖a‖/2^s ≤ ½`, then `s` squarings.
fn expm<M>(a: M, norm: f64, identity: M) -> M
where
    M: Copy + Add<Output = M> + Mul<Output = M> + Mul<f64, Output = M>,
{
    let mut squarings = 0;
    let mut scale = 1.0;
    while norm * scale > 0.5 && squarings < 1074 {
        scale *= 0.5;
        squarings += 1;
    }
    let x = a * scale;
    let mut p = identity;
    for j in (1..=16).rev() {
        p = identity + x * p * (1.0 / f64::from(j));
    }
    for _ in 0..squarings {
        p = p * p;
    }
    p
}

fn norm1_2(m: DMat2) -> f64 {
    m.x_axis.abs().element_sum().max(m.y_axis.abs().element_sum())
}

fn norm1_4(m: DMat4) -> f64 {
    [m.x_axis, m.y_axis, m.z_axis, m.w_axis].iter().map(|c| c.abs().element_sum()).fold(0.0, f64::max)
}

/// Propagators for one substep length, kept until the length changes.
#[derive(Clone, Copy, Debug)]
struct ConstantCache {
    h: f64,
    omega: f64,
    phi: DMat4,
}

#[derive(Clone, Copy, Debug)]
struct RampCache {
    h: f64,
    phi: DMat2,
    /// `w_i h Φ(h (1 − x_i)) e₁ / (m ω_n)`: what a unit force at node `i`
    /// contributes to the scaled state at the end of the substep.
    kernel: [DVec2; GAUSS_NODES],
}

/// Advances the state of one parameter set. Create a new one when the
/// parameters change.
#[derive(Clone, Debug)]
pub struct Integrator {
    coeffs: Coefficients,
    omega_n: f64,
    two_sigma: f64,
    constant: Option<ConstantCache>,
    ramp: Option<RampCache>,
}

impl Integrator {
    pub fn new(coeffs: Coefficients) -> Integrator {
        Integrator {
            coeffs,
            omega_n: (coeffs.stiffness / coeffs.mass).sqrt(),
            two_sigma: coeffs.damping / coeffs.mass,
            constant: None,
            ramp: None,
        }
    }

    pub fn coefficients(&self) -> &Coefficients {
        &self.coeffs
    }

    /// The scaled homogeneous matrix `M`.
    fn homogeneous(&self) -> DMat2 {
        DMat2::from_cols(DVec2::new(0.0, -self.omega_n), DVec2::new(self.omega_n, -self.two_sigma))
    }

    /// The scaled 4×4 system matrix at constant speed `omega`.
    fn augmented(&self, omega: f64) -> DMat4 {
        let wn = self.omega_n;
        DMat4::from_cols(
            DVec4::new(0.0, -wn, 0.0, 0.0),
            DVec4::new(wn, -self.two_sigma, 0.0, 0.0),
            DVec4::new(0.0, wn, 0.0, -omega),
            DVec4::new(0.0, 0.0, omega, 0.0),
        )
    }

    /// Advances `state` from time `t` by `dt > 0` under the motor programme
    /// `spin` (whose `t0 ≤ t`).
    pub fn advance(&mut self, state: &mut State, spin: &Spin, t: f64, dt: f64) {
        let end = t + dt;
        let ramp_end = spin.ramp_end();
        if spin.ramping_at(t) && ramp_end < end {
            self.advance_ramp(state, spin, t, ramp_end);
            self.advance_constant(state, spin, ramp_end, end);
        } else if spin.ramping_at(t) {
            self.advance_ramp(state, spin, t, end);
        } else {
            self.advance_constant(state, spin, t, end);
        }
    }

    fn substeps(rate: f64, span: f64) -> (usize, f64) {
        // `rate` is bounded by model::MAX_RATE and `span` by the largest step,
        // so the count stays far inside usize.
        let n = (rate * span / SUBSTEP_RATE_LIMIT).ceil().max(1.0) as usize;
        (n, span / n as f64)
    }

    fn advance_constant(&mut self, state: &mut State, spin: &Spin, from: f64, to: f64) {
        let omega = spin.omega1;
        let a = self.augmented(omega);
        let (n, h) = Self::substeps(norm1_4(a), to - from);
        let phi = match self.constant {
            Some(c) if c.h == h && c.omega == omega => c.phi,
            _ => {
                let phi = expm(a * h, norm1_4(a) * h, DMat4::IDENTITY);
                self.constant = Some(ConstantCache { h, omega, phi });
                phi
            }
        };
        // a = F0 / k: the forcing states in units of the static deflection.
        let amp = self.coeffs.unbalance * omega * omega / self.coeffs.stiffness;
        let wn = self.omega_n;
        let mut z = DVec2::new(state[DISPLACEMENT], state[VELOCITY] / wn);
        // The drum angle at each substep is θ(from) + ω·i·h. Taking sin and cos
        // of θ(from) once and of the small ω·i·h per substep (angle addition)
        // keeps each substep's phase to ~1e-16 rad instead of one ulp of a
        // large θ (1e-11 rad at θ ~ 1e5), which at high r would random-walk
        // into the motion over the many substeps of a step.
        let (s0, c0) = spin.at(from).0.sin_cos();
        for i in 0..n {
            let (si, ci) = (omega * (i as f64 * h)).sin_cos();
            let (s, c) = (s0 * ci + c0 * si, c0 * ci - s0 * si);
            let next = phi * DVec4::new(z.x, z.y, amp * s, amp * c);
            z = DVec2::new(next.x, next.y);
        }
        state[DISPLACEMENT] = z.x;
        state[VELOCITY] = z.y * wn;
    }

    fn advance_ramp(&mut self, state: &mut State, spin: &Spin, from: f64, to: f64) {
        let m = self.homogeneous();
        let bandwidth = spin.max_speed() + spin.accel().abs().sqrt();
        let (n, h) = Self::substeps(norm1_2(m) + bandwidth, to - from);
        let cache = match self.ramp {
            Some(c) if c.h == h => c,
            _ => {
                let phi = expm(m * h, norm1_2(m) * h, DMat2::IDENTITY);
                let input = 1.0 / (self.coeffs.mass * self.omega_n);
                let mut kernel = [DVec2::ZERO; GAUSS_NODES];
                for (k, &(x, w)) in kernel.iter_mut().zip(GL8.iter()) {
                    let tau = h * (1.0 - x);
                    *k = expm(m * tau, norm1_2(m) * tau, DMat2::IDENTITY).y_axis * (w * h * input);
                }
                let c = RampCache { h, phi, kernel };
                self.ramp = Some(c);
                c
            }
        };
        let wn = self.omega_n;
        let unbalance = self.coeffs.unbalance;
        let mut z = DVec2::new(state[DISPLACEMENT], state[VELOCITY] / wn);
        for i in 0..n {
            let t0 = from + i as f64 * h;
            let mut next = cache.phi * z;
            for (k, &(x, _)) in cache.kernel.iter().zip(GL8.iter()) {
                next += *k * forcing(unbalance, spin.at(t0 + x * h));
            }
            z = next;
        }
        state[DISPLACEMENT] = z.x;
        state[VELOCITY] = z.y * wn;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_degree_15_exactly() {
        for p in 0..=15 {
            let q: f64 = GL8.iter().map(|&(x, w)| w * x.powi(p)).sum();
            let exact = 1.0 / f64::from(p + 1);
            assert!((q - exact).abs() < 1e-15, "degree {p}: {q} vs {exact}");
        }
    }

    #[test]
    fn expm_of_rotation_generator_is_a_rotation() {
        // exp([[0, θ], [−θ, 0]]) = [[cos θ, sin θ], [−sin θ, cos θ]], for θ
        // small and large (the large one exercises the squarings).
        for theta in [1e-3, 0.4, 3.0, 50.0] {
            let a = DMat2::from_cols(DVec2::new(0.0, -theta), DVec2::new(theta, 0.0));
            let e = expm(a, theta, DMat2::IDENTITY);
            let (s, c) = f64::sin_cos(theta);
            let err = (e.x_axis - DVec2::new(c, -s))
                .abs()
                .max_element()
                .max((e.y_axis - DVec2::new(s, c)).abs().max_element());
            assert!(err < 1e-13 * theta.max(1.0), "θ = {theta}: error {err:e}");
        }
    }
}
