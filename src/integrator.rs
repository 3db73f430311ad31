//! Time stepping that is exact up to round-off, for any step length.
//!
//! The equation is linear, `m_T Δÿ + c Δẏ + k Δy = f(t)`, so its exact
//! solution over a substep of length `h` is the variation-of-constants formula
//!
//! ```text
//! x(t + h) = Φ(h) x(t) + ∫₀ʰ Φ(h − τ) b f(t + τ) dτ
//! ```
//!
//! with `Φ(h) = exp(M h)` the homogeneous propagator.
//!
//! # Two frames
//!
//! The state `q` is integrated in one of two coordinate frames ([`Frame`]),
//! both in m and m/s, with `u = m_c e / m_T`:
//!
//! * [`Frame::Housing`]: `q = (Δy, Δẏ)`, forced by `f/m_T = u (θ̇² sin θ − θ̈ cos θ)`.
//! * [`Frame::CentreOfMass`]: `q = (z, ż)` with `z = Δy + u sin θ`, the
//!   displacement of the centre of mass of housing, drum and clothes. Putting
//!   `Δy = z − u sin θ` into `m_T Δÿ + c Δẏ + k Δy = −m_c e d²(sin θ)/dt²`
//!   cancels the inertia of the clothes and leaves only the feet's forces:
//!
//!   ```text
//!   m_T z̈ + c ż + k z = u (c θ̇ cos θ + k sin θ)
//!   ```
//!
//!   with no `ω²` and no `θ̈` in the forcing.
//!
//! Far above resonance (`r ≫ 1`) the housing circles the clothes, `Δy ≈ −u sin θ`,
//! and in the housing frame that motion is the near-cancellation of a forcing
//! `u ω²` against the inertia: every rounding of the drum phase `δ` becomes an
//! impulse whose free oscillation is `r δ u`, so errors grow with `r` (or with
//! `ωT` when the run is shorter than a natural period). The centre of mass
//! barely moves there, and its forcing is `u ω_n²`-small, so the same rounding
//! costs `δ u / r`. Below resonance the roles swap (`Δy ≈ u r² sin θ` is small
//! while `z ≈ u sin θ` is not), so the frame follows the drum: the centre of
//! mass whenever its steady motion is the smaller one, which is above
//! resonance unless the damping dominates ([`Frame::for_motion`]), the housing
//! otherwise. The present speed `θ̇(t)` decides, also during a ramp: a slow
//! spin-up towards a speed above resonance spends its first seconds at
//! `r(t) ≪ 1`, where `Δy = z − u sin θ` would be a small difference of large
//! numbers (it lost four digits when the ramp's top speed decided). So a
//! step changes frame inside a ramp where `|θ̇|` crosses
//! [`Frame::crossover`], at `t₀ + (±ω_× − ω₀)/θ̈`; the map between the
//! frames is exact (`z = Δy + u sin θ`, `ż = Δẏ + u θ̇ cos θ`).
//!
//! # Scaled coordinates and substeps
//!
//! Inside a substep the state is scaled to `(q₀, q₁ / s)` with
//! `s = max(ω_n, ω)` at constant speed (`s = ω_n` during a ramp, where the
//! forcing stays outside the matrix), so that with `2σ = c/m_T`
//!
//! ```text
//! M = [[0, s], [−ω_n²/s, −2σ]]
//! ```
//!
//! has entries no larger than the physical rates `ω_n`, `ω` and `2σ`, and its
//! norm measures how much happens in a substep.
//!
//! * **Constant drum speed** (`θ = θ₀ + ω t`). The forcing is a combination of
//!   `S = u sin θ` and `C = u cos θ`, themselves the solution of a linear ODE,
//!   so appending them to the state makes the system linear and time-invariant:
//!
//!   ```text
//!   d/dt [q₀, q₁/s, S, C] = [[0, s, 0, 0], [−ω_n²/s, −2σ, a_S, a_C], [0, 0, 0, ω], [0, 0, −ω, 0]] · [q₀, q₁/s, S, C]
//!   a_S = ω²/s, a_C = 0              (housing frame)
//!   a_S = ω_n²/s, a_C = 2σ ω/s       (centre-of-mass frame)
//!   ```
//!
//!   and one 4×4 matrix exponential (glam's `DMat4`) advances it exactly. It
//!   stays exact at resonance with no damping (`t cos ωt` growth), where a
//!   particular-solution formula would divide by zero. The appended states are
//!   re-seeded from the exact drum angle every substep, so their phase never
//!   drifts.
//! * **During a speed ramp** the forcing is a chirp, not an LTI signal. The
//!   integral above is taken with 8-point Gauss–Legendre quadrature (exact for
//!   polynomials of degree 15) against the exact `Φ`, so the only error is the
//!   quadrature's, about `(ρh)¹⁶/16!`-small.
//!
//! Substeps are sized so that `ρ h ≤ 1`, with `ρ` the 1-norm of the scaled
//! system matrix plus, during a ramp, the forcing's own bandwidth (`θ̇` and
//! `√|θ̈|`); steps never straddle the end of a ramp, where `θ̈` jumps. The matrix
//! exponentials use a degree-16 Taylor polynomial after scaling the argument's
//! norm below ½ (truncation below 1e-19, far under round-off), with squaring.
//! They are cached per substep length, so steady frame rates pay for them once.
//!
//! # Phase in long runs
//!
//! Every `sin θ`, `cos θ` (seeds, frame changes, ramp nodes) comes from the
//! double-double drum angle ([`crate::spin::Angle`]), and the angle a
//! substep adds within a step, `ω·i·h`, is formed exactly too, so the
//! forced motion keeps its phase to ~1e-16 rad however long the run (one
//! `f64` angle was ½ ulp of ωt off: 3.7e-9 rad after an hour at 1e4 rad/s).
//! What is not re-synchronised is a free oscillation: `exp(M h)` is rounded,
//! so an undamped transient drifts in phase by about `ε ω_n t` (2.6e-9 of
//! its amplitude after an hour at ω_n = 3333 rad/s). Damping removes it with
//! the transient.
//!
//! # Work
//!
//! A call costs about one unit per constant-speed substep and [`RAMP_COST`]
//! units per ramp substep (eight forcing evaluations); [`Integrator::work`]
//! counts them before a step is taken and [`Integrator::max_span`] inverts
//! that, so a caller can bound the work of every call.
//!
//! Nothing here allocates.

use crate::energy::{self, ConstantNodes, Flow, RampNodes};
use crate::spin::{split, two_prod, two_sum, Angle, Spin};
use glam::{DMat2, DMat4, DVec2, DVec4};
use std::ops::{Add, Mul};

/// Index of the displacement (`Δy` or `z`, m) in [`State`].
pub const DISPLACEMENT: usize = 0;
/// Index of the velocity (`Δẏ` or `ż`, m/s) in [`State`].
pub const VELOCITY: usize = 1;
/// The time-varying state: `[Δy, Δẏ]` in the housing frame, `[z, ż]` in the
/// centre-of-mass frame (see [`Frame`]).
pub type State = [f64; 2];

/// Largest `ρ h` a substep may take (see the module docs).
const SUBSTEP_RATE_LIMIT: f64 = 1.0;

/// Work units of one ramp substep, against one for a constant-speed substep:
/// eight forcing evaluations (each a `sin_cos`) and sixteen 2-vector updates
/// against one `sin_cos` and a 4×4 product. Measured natively at 4–7×
/// (`cargo bench --bench worst_case`).
pub const RAMP_COST: f64 = 6.0;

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

/// The coordinates a [`State`] is expressed in (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// `q = (Δy, Δẏ)`: the housing about its static equilibrium.
    Housing,
    /// `q = (z, ż)`, `z = Δy + u sin θ`, `u = m_c e / m_T`: the centre of mass.
    CentreOfMass,
}

impl Frame {
    /// The frame for a drum at `speed` (rad/s) on a machine of natural
    /// frequency `omega_n` and `2σ = c/m_T` (`two_sigma`, 1/s): the one whose
    /// steady motion is the smaller. The housing's is `u r²/|D|`, the centre
    /// of mass's `u √(1 + (2ζr)²)/|D|`, so the centre of mass when
    /// `ω² > √(ω_n⁴ + (2σω)²)`: above resonance unless damping dominates.
    pub fn for_motion(speed: f64, omega_n: f64, two_sigma: f64) -> Frame {
        // Squared, without `hypot`: this runs several times per step, and
        // every term stays below 1e21 for the accepted parameters.
        let (w2, wn2, damping) = (speed * speed, omega_n * omega_n, two_sigma * speed);
        if w2 * w2 > wn2 * wn2 + damping * damping {
            Frame::CentreOfMass
        } else {
            Frame::Housing
        }
    }

    /// The speed `ω_×` (rad/s) above which [`Frame::for_motion`] chooses the
    /// centre of mass: `ω_×⁴ = ω_n⁴ + (2σ ω_×)²`, so
    /// `ω_×² = ((2σ)² + √((2σ)⁴ + 4 ω_n⁴)) / 2`.
    pub fn crossover(omega_n: f64, two_sigma: f64) -> f64 {
        let b = two_sigma * two_sigma;
        let wn2 = omega_n * omega_n;
        (0.5 * (b + (b * b + 4.0 * wn2 * wn2).sqrt())).sqrt()
    }

    /// `(Δy, Δẏ)` from a state in this frame, with `u = m_c e / m_T` (m) and
    /// the drum's `(θ, θ̇, θ̈)` at the state's time ([`Spin::state`]: `sin θ`
    /// is formed from the double-double angle, which a long run needs).
    pub fn to_housing(self, q: State, u: f64, (theta, omega, _): (Angle, f64, f64)) -> State {
        match self {
            Frame::Housing => q,
            Frame::CentreOfMass => {
                let (s, c) = theta.sin_cos();
                [q[DISPLACEMENT] - u * s, q[VELOCITY] - u * omega * c]
            }
        }
    }

    /// The state in this frame from `(Δy, Δẏ)`; the inverse of [`Frame::to_housing`].
    pub fn from_housing(self, x: State, u: f64, (theta, omega, _): (Angle, f64, f64)) -> State {
        match self {
            Frame::Housing => x,
            Frame::CentreOfMass => {
                let (s, c) = theta.sin_cos();
                [x[DISPLACEMENT] + u * s, x[VELOCITY] + u * omega * c]
            }
        }
    }
}

/// Gauss–Legendre nodes on [0, 1] and their weights, 8 points.
const GAUSS_NODES: usize = 8;
pub(crate) const GL8: [(f64, f64); GAUSS_NODES] = {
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
    frame: Frame,
    phi: DMat4,
    /// Quadrature weights for the energy integrals ([`crate::energy`]).
    nodes: ConstantNodes,
}

#[derive(Clone, Copy, Debug)]
struct RampCache {
    h: f64,
    scale: f64,
    phi: DMat2,
    /// `w_i h Φ(h (1 − x_i)) e₂`: what a unit scaled forcing at node `i`
    /// contributes to the scaled state at the end of the substep.
    kernel: [DVec2; GAUSS_NODES],
    nodes: RampNodes,
}

/// Advances the state of one parameter set. Create a new one when the
/// parameters change.
#[derive(Clone, Debug)]
pub struct Integrator {
    coeffs: Coefficients,
    omega_n: f64,
    two_sigma: f64,
    /// `u = m_c e / m_T`, m.
    offset: f64,
    constant: Option<ConstantCache>,
    ramp: Option<RampCache>,
    /// Work units done so far (see [`RAMP_COST`]), to check [`Integrator::work`].
    done: f64,
}

impl Integrator {
    pub fn new(coeffs: Coefficients) -> Integrator {
        Integrator {
            coeffs,
            omega_n: (coeffs.stiffness / coeffs.mass).sqrt(),
            two_sigma: coeffs.damping / coeffs.mass,
            offset: coeffs.unbalance / coeffs.mass,
            constant: None,
            ramp: None,
            done: 0.0,
        }
    }

    pub fn coefficients(&self) -> &Coefficients {
        &self.coeffs
    }

    /// Work units done since creation: one per constant-speed substep,
    /// [`RAMP_COST`] per ramp substep.
    pub fn work_done(&self) -> f64 {
        self.done
    }

    /// `ω_n = √(k/m_T)`, rad/s.
    pub fn natural_frequency(&self) -> f64 {
        self.omega_n
    }

    /// `u = m_c e / m_T`, m: the centre of mass's offset per unit `sin θ`.
    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// The scaled homogeneous matrix `M` for velocity scale `s`.
    fn homogeneous(&self, s: f64) -> DMat2 {
        let wn = self.omega_n;
        DMat2::from_cols(DVec2::new(0.0, -wn * (wn / s)), DVec2::new(s, -self.two_sigma))
    }

    /// The scaled 4×4 system matrix at constant speed `omega`, and its
    /// velocity scale `s`.
    fn augmented(&self, omega: f64, frame: Frame) -> (DMat4, f64) {
        let wn = self.omega_n;
        let s = wn.max(omega);
        let (a_s, a_c) = match frame {
            Frame::Housing => (omega * (omega / s), 0.0),
            Frame::CentreOfMass => (wn * (wn / s), self.two_sigma * (omega / s)),
        };
        let m = DMat4::from_cols(
            DVec4::new(0.0, -wn * (wn / s), 0.0, 0.0),
            DVec4::new(s, -self.two_sigma, 0.0, 0.0),
            DVec4::new(0.0, a_s, 0.0, -omega),
            DVec4::new(0.0, a_c, omega, 0.0),
        );
        (m, s)
    }

    /// The frame a state at time `t` under `spin` is kept in: the one for the
    /// drum's present speed `θ̇(t)` ([`Frame::for_motion`]), during a ramp as
    /// after it. [`Integrator::advance`] changes frame where the choice flips.
    pub fn frame_at(&self, spin: &Spin, t: f64) -> Frame {
        Frame::for_motion(spin.speed(t), self.omega_n, self.two_sigma)
    }

    /// The first time in `(from, to)` at which the ramp of `spin` takes the
    /// drum's speed across the [`Frame::crossover`] (`|θ̇| = ω_×`), if any.
    /// `θ̇ = ω₀ + θ̈ (t − t₀)` is linear, so there are at most two.
    fn flip_in(&self, spin: &Spin, from: f64, to: f64) -> Option<f64> {
        let (accel, w) = (spin.accel(), Frame::crossover(self.omega_n, self.two_sigma));
        if accel == 0.0 {
            return None;
        }
        [-w, w]
            .into_iter()
            .map(|speed| spin.t0 + (speed - spin.omega0) / accel)
            .filter(|&t| from < t && t < to)
            .min_by(f64::total_cmp)
    }

    /// Substep rate `ρ` at constant speed `omega`, 1/s.
    fn constant_rate(&self, omega: f64) -> f64 {
        let frame = Frame::for_motion(omega, self.omega_n, self.two_sigma);
        norm1_4(self.augmented(omega, frame).0)
    }

    /// Velocity scale and substep rate `ρ` during the ramp of `spin`. The
    /// forcing is not part of the matrix here, so `s = ω_n` keeps the norm at
    /// `ω_n + 2σ`, the homogeneous motion's own rate.
    fn ramp_rate(&self, spin: &Spin) -> (f64, f64) {
        let s = self.omega_n;
        let bandwidth = spin.max_speed() + spin.accel().abs().sqrt();
        (s, norm1_2(self.homogeneous(s)) + bandwidth)
    }

    /// Rates of the two kinds of substep from time `t` on: `(ramp time
    /// left, ramp rate, constant-speed rate)`.
    fn rates(&self, spin: &Spin, t: f64) -> (f64, f64, f64) {
        let ramp_left = if spin.ramping_at(t) { spin.ramp_end() - t } else { 0.0 };
        let ramp_rate = if ramp_left > 0.0 { self.ramp_rate(spin).1 } else { 0.0 };
        (ramp_left, ramp_rate, self.constant_rate(spin.omega1))
    }

    /// Work units (see [`RAMP_COST`]) that [`Integrator::advance`] from `t`
    /// by `dt` takes, to within one substep per piece (at most four: the
    /// ramp split at up to two frame changes, and the constant speed after it).
    pub fn work(&self, spin: &Spin, t: f64, dt: f64) -> f64 {
        let (ramp_left, ramp_rate, constant_rate) = self.rates(spin, t);
        let ramp = dt.min(ramp_left);
        RAMP_COST * ramp_rate * ramp + constant_rate * (dt - ramp).max(0.0)
    }

    /// The longest span from `t` whose [`Integrator::work`] is at most
    /// `budget`, s; with the fastest rate involved, 1/s.
    pub fn max_span(&self, spin: &Spin, t: f64, budget: f64) -> (f64, f64) {
        let (ramp_left, ramp_rate, constant_rate) = self.rates(spin, t);
        let ramp_work = RAMP_COST * ramp_rate * ramp_left;
        let rate = ramp_rate.max(constant_rate);
        if ramp_work >= budget {
            (budget / (RAMP_COST * ramp_rate), rate)
        } else {
            (ramp_left + (budget - ramp_work) / constant_rate, rate)
        }
    }

    /// Advances `q` from time `t` by `dt > 0` under the motor programme
    /// `spin` (whose `t0 ≤ t`); `q` is in [`Integrator::frame_at`] the time
    /// it is at, before and after. Returns the motor's work on the vertical
    /// motion and the dashpot's loss over the advance ([`crate::energy`]).
    pub fn advance(&mut self, q: &mut State, spin: &Spin, t: f64, dt: f64) -> Flow {
        let mut flow = Flow::default();
        let end = t + dt;
        // Pieces that no frame change and no end of ramp falls inside: at
        // most two crossovers, the end of the ramp, and the constant speed
        // after it. Each piece is integrated in the frame of its own
        // midpoint, so a crossover time that rounds to either side of the
        // flip only moves which frame a sliver is done in. The state is
        // mapped exactly between frames (`Frame::to_housing`), and left in
        // the frame of `end`.
        let (mut frame, mut at) = (self.frame_at(spin, t), t);
        while at < end {
            let ramping = spin.ramping_at(at);
            let to = if ramping {
                let stop = end.min(spin.ramp_end());
                self.flip_in(spin, at, stop).unwrap_or(stop)
            } else {
                end
            };
            let piece = self.frame_at(spin, 0.5 * (at + to));
            self.change_frame(q, &mut frame, piece, spin, at);
            if ramping {
                self.advance_ramp(q, frame, spin, at, to, &mut flow);
            } else {
                self.advance_constant(q, frame, spin, at, to, &mut flow);
            }
            at = to;
        }
        let last = self.frame_at(spin, end);
        self.change_frame(q, &mut frame, last, spin, end);
        flow
    }

    /// Maps `q` at time `t` from `frame` to `to` (exactly: Δy = z − u sin θ).
    fn change_frame(&self, q: &mut State, frame: &mut Frame, to: Frame, spin: &Spin, t: f64) {
        if *frame != to {
            let at = spin.state(t);
            *q = to.from_housing(frame.to_housing(*q, self.offset, at), self.offset, at);
            *frame = to;
        }
    }

    fn substeps(rate: f64, span: f64) -> (usize, f64) {
        // Callers bound rate × span (see `work`), so the count stays far
        // inside usize.
        let n = (rate * span / SUBSTEP_RATE_LIMIT).ceil().max(1.0) as usize;
        (n, span / n as f64)
    }

    fn advance_constant(&mut self, q: &mut State, frame: Frame, spin: &Spin, from: f64, to: f64, flow: &mut Flow) {
        let omega = spin.omega1;
        let (a, s) = self.augmented(omega, frame);
        let norm = norm1_4(a);
        let (n, h) = Self::substeps(norm, to - from);
        self.done += n as f64;
        let (phi, nodes) = match self.constant {
            Some(c) if c.h == h && c.omega == omega && c.frame == frame => (c.phi, c.nodes),
            _ => {
                let phi = expm(a * h, norm * h, DMat4::IDENTITY);
                let (mass, damping) = (self.coeffs.mass, self.coeffs.damping);
                let nodes = energy::constant_nodes(a, s, omega, h, frame, mass, damping);
                self.constant = Some(ConstantCache { h, omega, frame, phi, nodes });
                (phi, nodes)
            }
        };
        let u = self.offset;
        let mut z = DVec2::new(q[DISPLACEMENT], q[VELOCITY] / s);
        // The drum angle at each substep is θ(from) + ω·i·h. Taking sin and cos
        // of θ(from) once, from the double-double angle, and of the small
        // ω·i·h per substep (angle addition) keeps each substep's phase to
        // ~1e-16 rad, instead of one ulp of a large θ (6e-8 rad at θ ~ 1e9).
        // ω·i·h itself (up to 1e5 rad in a 10 s step) is formed exactly too:
        // rounded, its ½ ulp (7e-12 rad) per substep added up, in an undamped
        // run, to 2.6e-9 of X after an hour. With ω h = w1 + w2 + wl (Dekker's
        // split of fl(ω h) into 26-bit halves, and the product's error), the
        // products i·w1 and i·w2 are exact for i < 2^27 (n ≤ WORK_LIMIT + 1 here).
        let (s0, c0) = spin.state(from).0.sin_cos();
        let (wh, wl) = two_prod(omega, h);
        let (w1, w2) = split(wh);
        debug_assert!(n < 1 << 27);
        for i in 0..n {
            let k = i as f64;
            let (a, b) = (k * w1, k * w2);
            let hi = a + b;
            let lo = (b - (hi - a)) + k * wl;
            let (sh, ch) = crate::trig::sin_cos(hi);
            let (si, ci) = (sh + lo * ch, ch - lo * sh);
            let (sn, cs) = (s0 * ci + c0 * si, c0 * ci - s0 * si);
            let x = DVec4::new(z.x, z.y, u * sn, u * cs);
            let (mut work, mut loss) = (0.0, 0.0);
            for j in 0..GAUSS_NODES {
                let v = nodes.velocity[j].dot(x);
                work += nodes.force[j].dot(x) * v;
                loss += nodes.loss[j] * v * v;
            }
            flow.work.add(work);
            flow.loss.add(loss);
            let next = phi * x;
            z = DVec2::new(next.x, next.y);
        }
        q[DISPLACEMENT] = z.x;
        q[VELOCITY] = z.y * s;
    }

    fn advance_ramp(&mut self, q: &mut State, frame: Frame, spin: &Spin, from: f64, to: f64, flow: &mut Flow) {
        let (s, rate) = self.ramp_rate(spin);
        let (n, h) = Self::substeps(rate, to - from);
        self.done += RAMP_COST * n as f64;
        let m = self.homogeneous(s);
        let cache = match self.ramp {
            Some(c) if c.h == h && c.scale == s => c,
            _ => {
                let phi = expm(m * h, norm1_2(m) * h, DMat2::IDENTITY);
                let mut kernel = [DVec2::ZERO; GAUSS_NODES];
                for (k, &(x, w)) in kernel.iter_mut().zip(GL8.iter()) {
                    let tau = h * (1.0 - x);
                    *k = expm(m * tau, norm1_2(m) * tau, DMat2::IDENTITY).y_axis * (w * h);
                }
                let nodes = energy::ramp_nodes(m, h, self.coeffs.damping);
                let c = RampCache { h, scale: s, phi, kernel, nodes };
                self.ramp = Some(c);
                c
            }
        };
        // The forcing of the scaled velocity, per frame (see the module docs).
        let u = self.offset / s;
        let (wn2, two_sigma) = (self.omega_n * self.omega_n, self.two_sigma);
        let (unbalance, offset) = (self.coeffs.unbalance, self.offset);
        // At a node: the scaled forcing of the integration state, the
        // physical forcing f (N), and what Δẏ differs from the state's
        // velocity by (u θ̇ cos θ in the centre-of-mass frame, m/s).
        let forcing = |(theta, omega, accel): (Angle, f64, f64)| -> (f64, f64, f64) {
            let (sn, cs) = theta.sin_cos();
            let f = unbalance * (omega * omega * sn - accel * cs);
            match frame {
                Frame::Housing => (u * (omega * omega * sn - accel * cs), f, 0.0),
                Frame::CentreOfMass => (u * (wn2 * sn + two_sigma * omega * cs), f, offset * omega * cs),
            }
        };
        let mut z = DVec2::new(q[DISPLACEMENT], q[VELOCITY] / s);
        let accel = spin.accel();
        for i in 0..n {
            // The drum at the substep's start to a double-double, placed from
            // `from` exactly (see `Spin::state_after`; `from + i h` rounded
            // is off by an ulp of t, 4.5e-9 rad at t = 3600 s and 1e4 rad/s),
            // then the nodes by the small increment θ̇ δ + ½ θ̈ δ² (≤ 1 rad,
            // so its rounding is ~1e-16 rad): one double-double angle per
            // substep instead of eight.
            let (theta, speed, _) = spin.state_after(from, two_prod(i as f64, h));
            let mut next = cache.phi * z;
            let mut at_nodes = [(0.0, 0.0, 0.0); GAUSS_NODES];
            for ((k, &(x, _)), node) in cache.kernel.iter().zip(GL8.iter()).zip(at_nodes.iter_mut()) {
                let d = x * h;
                let (hi, e) = two_sum(theta.hi, d * (speed + 0.5 * accel * d));
                let at = Angle { hi, lo: e + theta.lo };
                *node = forcing((at, speed + accel * d, accel));
                next += *k * node.0;
            }
            let nodes = &cache.nodes;
            let (mut work, mut loss) = (0.0, 0.0);
            for j in 0..GAUSS_NODES {
                let mut v = nodes.rows[j].dot(z);
                for (c, node) in nodes.inner[j].iter().zip(at_nodes.iter()) {
                    v += c * node.0;
                }
                let dv = s * v - at_nodes[j].2;
                work += nodes.work[j] * at_nodes[j].1 * dv;
                loss += nodes.loss[j] * dv * dv;
            }
            flow.work.add(work);
            flow.loss.add(loss);
            z = next;
        }
        q[DISPLACEMENT] = z.x;
        q[VELOCITY] = z.y * s;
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
