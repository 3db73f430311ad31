//! Where the energy goes: the notebook's kinetic and potential energy, the
//! motor's work on the vertical motion and the dashpot's loss, J and W.
//!
//! # The stores
//!
//! With the clothes at `(e cos θ, y + e sin θ)` and `θ` prescribed, the
//! kinetic energy the notebook writes (housing, drum, clothes) is
//!
//! ```text
//! T = ½ m_T ẏ²                   vertical motion of housing, drum and clothes together
//!   + m_c e θ̇ ẏ cos θ            coupling: the clothes' orbital velocity against the housing's
//!   + ½ (I_cd + m_c e²) θ̇²      the rotor: the drum's spin and the clothes' orbit about the axis
//! ```
//!
//! and its potential energy is gravity on all three plus the spring,
//! `U = m_T g y + m_c g e sin θ + ½ k (y − y0)²`. About static equilibrium
//! (`y = y_eq + Δy`, `k (y0 − y_eq) = m_T g`) the weight's linear term and
//! the spring's cancel, and
//!
//! ```text
//! U = ½ k Δy² + m_c g e sin θ + U_eq,    U_eq = m_T g y_eq + (m_T g)² / (2k)
//! ```
//!
//! This module reports `U − U_eq`: zero with the machine at rest at
//! equilibrium and the lump level with the axis (the notebook's second form
//! of `U`). `½ k Δy²` is "spring plus gravity"; `m_c g e sin θ` is the lump
//! raised and lowered on its circle.
//!
//! # The balance
//!
//! Multiplying `m_T Δÿ + c Δẏ + k Δy = f`, `f = m_c e (θ̇² sin θ − θ̈ cos θ)`,
//! by `Δẏ` gives the balance of the vertical motion's energy
//!
//! ```text
//! E_v = ½ m_T Δẏ² + ½ k Δy²,       dE_v/dt = f Δẏ − c Δẏ²
//! W_motor(t) = ∫₀ᵗ f Δẏ dt          (the motor's work on the vertical motion)
//! D(t)       = ∫₀ᵗ c Δẏ² dt         (the dashpot's loss, the notebook's 2R integrated)
//! E_v(t) − E_v(0) = W_motor(t) − D(t)
//! ```
//!
//! `Δẏ = ẏ` while the parameters hold. The rest of the motor's work goes into
//! the stores that `θ(t)` alone decides or that couple to it: the torque the
//! prescribed motion needs, `τ = (I_cd + m_c e²) θ̈ + m_c e (ÿ + g) cos θ`,
//! delivers `τ θ̇ = d/dt[½ (I_cd + m_c e²) θ̇² + m_c g e sin θ + m_c e θ̇ ẏ cos θ] + f ẏ`,
//! so `T + U` changes by the motor's total work minus `D`. At steady speed
//! the rotor store is constant and the other two average to zero over a
//! revolution; `W_motor` is the part that reaches the feet. Over one steady
//! cycle of `X sin(ωt − φ)`, `W_motor = D = π c ω X²` (mean power `½ c ω² X²`).
//!
//! # How the integrals are taken
//!
//! On every integrator substep (see [`crate::integrator`]) `∫ f Δẏ` and
//! `∫ c Δẏ²` are taken by 8-point Gauss–Legendre quadrature on the
//! substep's exact solution, evaluated at the nodes by weights cached with
//! the propagator: at constant speed the state at a node is
//! `exp(A τ) x` of the 4-state system (a row of it, from the Taylor series
//! of `A h`, `ρh ≤ 1`), so the quadrature error is that of a smooth integrand
//! of bandwidth `2ρ`, below round-off. During a ramp the node states also
//! need the forcing inside the substep, which is interpolated through its
//! eight nodes (degree 7; the interpolation error is about `(ωh)⁸/10⁹` of
//! the forcing, and it enters only the forced part of the state within one
//! substep). The running sums are compensated. Measured in
//! `tests/energy.rs` and `tests/rundown.rs`: the balance closes to ~1e-14 of
//! the largest energy the run has held or moved (`E_v`, `|W|`, `D`) at every
//! frame of spin-ups, run-downs and undamped beats from rest; `W`, `D` agree
//! with an RK4 of the augmented equation to 2e-11 (the reference's own
//! level). Over whole steady cycles `D` is exact to a few `√n ε` (`n`
//! substeps), while `W`, the small mean `½ F₀ X ω sin φ` of a power that
//! swings `1/sin φ` times more, is exact to a few `√n ε / sin φ`.
//!
//! Cost: per substep, eight 4-vector dot-product pairs at constant speed
//! (about 140 flops beside the substep's `sin_cos` and 4×4 product) and an
//! 8×8 forcing sum during a ramp; per new substep length, the node rows (a
//! Taylor series of up to 30 terms) and, for ramps, 64 evaluations of the
//! impulse response. (Folding the constant-speed nodes into two cached
//! quadratic forms halves the per-substep flops but adds 430 gzipped bytes.)
//!
//! # Parameter changes
//!
//! `W_motor` and `D` are integrals over time and do not jump. A change of
//! `k`, a mass, `g` or `y0` re-expresses `Δy` about the new equilibrium and
//! changes `m_T`, so `E_v` jumps; that jump (the work an outside hand would do
//! to swap the feet or add mass in an instant) is kept in its own sum,
//! `parameterWork`, so that `E_v(t) − E_v(0) = W_motor − D + parameterWork`
//! holds across changes. An instant drum-speed change (`spinUpTime = 0`, or
//! `stopDrum` with `runDownTime = 0`) is the limit of a short ramp, whose
//! forcing does the work `½ m_T (Δẏ₊² − Δẏ₋²)` on the velocity jump: that is
//! counted as motor work. `reset()` zeroes all three sums.
//!
//! With `floorContact: "unilateral"` the books stand still (every energy
//! value reads NaN: the fixed floor's spring, which also pulls, is not the
//! unilateral one's). When the floor is fixed again, whatever `E_v` gained
//! or lost meanwhile, motor, dashpot, flights and parameter changes
//! together, enters `parameterWork` as one jump at that instant, so the
//! balance holds again from there with the same `E_v(0)`.

use crate::integrator::{Frame, GL8};
use crate::spin::two_sum;
use glam::{DMat2, DMat4, DVec2, DVec4};

/// Values in one record of [`Energy::record`]: `T`, `U`, `E_v`, `W_motor`,
/// `D`, parameter work (J), motor power, damping power (W), rotor energy (J).
pub const ENERGY_FIELDS: usize = 9;

/// Taylor terms for the node rows: `‖A h‖∞ ≤ 2` here, and `2³⁰/30!` is 4e-24.
const TAYLOR_TERMS: usize = 30;

/// A running sum with its rounding error carried (Knuth's two-sum).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sum {
    hi: f64,
    lo: f64,
}

impl Sum {
    #[inline]
    pub fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.hi, x);
        self.hi = s;
        self.lo += e;
    }

    pub fn value(self) -> f64 {
        self.hi + self.lo
    }
}

/// What an advance adds: the motor's work on the vertical motion and the
/// dashpot's loss, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Flow {
    pub work: Sum,
    pub loss: Sum,
}

/// The running integrals since the last reset (see the module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ledger {
    /// `W_motor`, J.
    pub work: Sum,
    /// `D`, J.
    pub loss: Sum,
    /// Jumps of `E_v` at parameter changes, J.
    pub jumps: Sum,
    /// While `floorContact` is "unilateral" (the books stand still): the
    /// `E_v(0)` they implied when it began, `E_v − (W_motor − D + jumps)`, J.
    pub held: Option<f64>,
}

impl Ledger {
    pub fn add(&mut self, flow: &Flow) {
        self.work.add(flow.work.hi);
        self.work.add(flow.work.lo);
        self.loss.add(flow.loss.hi);
        self.loss.add(flow.loss.lo);
    }
}

/// The energy of the machine now (see the module docs), J and W.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energy {
    /// `T`, J: the notebook's kinetic energy of housing, drum and clothes.
    pub kinetic: f64,
    /// `U − U_eq`, J: spring plus gravity about static equilibrium, with the
    /// lump's height measured from the drum axis.
    pub potential: f64,
    /// `E_v = ½ m_T Δẏ² + ½ k Δy²`, J: the vertical motion's energy.
    pub vibration: f64,
    /// `W_motor`, J, since the last reset.
    pub motor_work: f64,
    /// `D`, J, since the last reset.
    pub damping_loss: f64,
    /// Sum of the jumps of `E_v` at parameter changes, J.
    pub parameter_work: f64,
    /// `f Δẏ`, W: the motor's power into the vertical motion now.
    pub motor_power: f64,
    /// `c Δẏ²`, W: the dashpot's power now.
    pub damping_power: f64,
    /// `½ (I_cd + m_c e²) θ̇²`, J: the rotor's part of `T`.
    pub rotor_kinetic: f64,
}

impl Energy {
    /// The fields in [`ENERGY_FIELDS`] order.
    pub fn record(&self) -> [f64; ENERGY_FIELDS] {
        [
            self.kinetic,
            self.potential,
            self.vibration,
            self.motor_work,
            self.damping_loss,
            self.parameter_work,
            self.motor_power,
            self.damping_power,
            self.rotor_kinetic,
        ]
    }
}

/// `E_v = ½ m_T Δẏ² + ½ k Δy²`, J.
pub fn vibration(mass: f64, stiffness: f64, [dy, dv]: [f64; 2]) -> f64 {
    0.5 * (mass * dv * dv + stiffness * dy * dy)
}

/// Gauss–Legendre weights on the nodes of one substep: the motor's work and
/// the dashpot's loss over it are `Σ_j work_j f_j Δẏ_j` and `Σ_j loss_j Δẏ_j²`.
fn node_weights(h: f64, damping: f64) -> ([f64; 8], [f64; 8]) {
    let work = GL8.map(|(_, w)| w * h);
    (work, work.map(|w| damping * w))
}

/// Constant-speed substep weights: `Δẏ(τ_j) = velocity_j · x`,
/// `f(τ_j) = force_j · x` for the substep's starting 4-state `x` (scaled
/// `q₀, q₁/s`, `u sin θ`, `u cos θ`), with the quadrature weight in `force`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ConstantNodes {
    pub velocity: [DVec4; 8],
    pub force: [DVec4; 8],
    pub loss: [f64; 8],
}

/// `e₂ᵀ exp(B x_j)` for each node `x_j` (as columns), from the Taylor series
/// of `B`; `bt` is `Bᵀ`, `e2` the second unit vector, `size` the largest
/// entry. The series stops once a term is below 1e-18 (the rows are of order
/// 1, between e^{−2} and e²): after about 20 terms at `ρh = 1`.
fn node_rows<V>(bt: impl Fn(V) -> V, e2: V, size: impl Fn(V) -> f64) -> [V; 8]
where
    V: Copy + std::ops::Add<Output = V> + std::ops::Mul<f64, Output = V>,
{
    let mut term = e2;
    let mut rows = [e2; 8];
    let mut powers = [1.0; 8];
    for n in 1..=TAYLOR_TERMS {
        term = bt(term) * (1.0 / n as f64);
        if size(term) < 1e-18 {
            break;
        }
        for ((row, x), &(node, _)) in rows.iter_mut().zip(powers.iter_mut()).zip(GL8.iter()) {
            *x *= node;
            *row = *row + term * *x;
        }
    }
    rows
}

/// Weights for a constant-speed substep of length `h` with the scaled
/// system matrix `a` (velocity scale `s`) at drum speed `omega`.
pub(crate) fn constant_nodes(
    a: DMat4,
    s: f64,
    omega: f64,
    h: f64,
    frame: Frame,
    mass: f64,
    damping: f64,
) -> ConstantNodes {
    let bt = (a * h).transpose();
    let rows = node_rows(|v| bt * v, DVec4::Y, |v| v.abs().max_element());
    let (work, loss) = node_weights(h, damping);
    let mut velocity = [DVec4::ZERO; 8];
    let mut force = [DVec4::ZERO; 8];
    for j in 0..8 {
        let (sn, cs) = crate::trig::sin_cos(omega * (GL8[j].0 * h));
        // u sin θ and u cos θ a time τ on: S cos ωτ + C sin ωτ, C cos ωτ − S sin ωτ.
        velocity[j] = match frame {
            Frame::Housing => rows[j] * s,
            Frame::CentreOfMass => rows[j] * s - DVec4::new(0.0, 0.0, -sn, cs) * omega,
        };
        force[j] = DVec4::new(0.0, 0.0, cs, sn) * (mass * omega * omega * work[j]);
    }
    ConstantNodes { velocity, force, loss }
}

/// Ramp substep weights: the scaled velocity at node `j` is
/// `rows_j · z + Σ_i inner_ji F_i` for the substep's starting scaled state
/// `z` and the scaled forcing `F_i` at the nodes, interpolated between them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RampNodes {
    pub rows: [DVec2; 8],
    pub inner: [[f64; 8]; 8],
    pub work: [f64; 8],
    pub loss: [f64; 8],
}

/// The Lagrange basis polynomial of node `i` of [`GL8`] at `y`.
fn lagrange(i: usize, y: f64) -> f64 {
    let xi = GL8[i].0;
    GL8.iter().enumerate().filter(|&(m, _)| m != i).map(|(_, &(xm, _))| (y - xm) / (xi - xm)).product()
}

/// Weights for a ramp substep of length `h` with the scaled homogeneous
/// matrix `m` (the forcing enters the scaled velocity).
pub(crate) fn ramp_nodes(m: DMat2, h: f64, damping: f64) -> RampNodes {
    let bt = (m * h).transpose();
    let rows = node_rows(|v| bt * v, DVec2::Y, |v| v.abs().max_element());
    // g(t) = e₂ᵀ exp(M h t) e₂ = Σ g_n tⁿ: the velocity's response to a unit
    // scaled forcing impulse, t in units of h.
    let mut g = [0.0; TAYLOR_TERMS + 1];
    let mut term = DVec2::Y;
    g[0] = 1.0;
    let mut terms = 1;
    for (n, gn) in g.iter_mut().enumerate().skip(1) {
        term = bt * term * (1.0 / n as f64);
        if term.abs().max_element() < 1e-18 {
            break;
        }
        *gn = term.y;
        terms = n + 1;
    }
    let g = g.get(..terms).unwrap_or(&g); // (terms ≤ g.len(): no bounds check)
    let response = |t: f64| g.iter().rev().fold(0.0, |acc, &c| acc * t + c);
    // inner_ji = ∫₀^{τ_j} g(τ_j − σ) L_i(σ) dσ, by Gauss–Legendre on [0, τ_j]
    // (the integrand is a degree-7 polynomial times g: exact to round-off),
    // with the weights x_j w_m L_i(σ_m x_j) (σ_m, w_m the nodes and weights on
    // [0, 1]) formed here, once per new substep length: a table of them, as
    // a constant, would add 4 KB to the wasm, and kept in a `OnceLock` it
    // brought the lock's panic (and Rust's formatting) into it.
    let mut inner = [[0.0; 8]; 8];
    for (row, &(x, _)) in inner.iter_mut().zip(GL8.iter()) {
        for &(sigma, w) in GL8.iter() {
            let g = h * response(x * (1.0 - sigma));
            for (i, c) in row.iter_mut().enumerate() {
                let weight = x * w * lagrange(i, sigma * x);
                *c += weight * g;
            }
        }
    }
    let (work, loss) = node_weights(h, damping);
    RampNodes { rows, inner, work, loss }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lagrange_basis_interpolates_degree_7() {
        // Σ_i L_i(y) x_i^p = y^p for p ≤ 7.
        for p in 0..=7 {
            for y in [0.0, 0.13, 0.5, 0.97, 1.0] {
                let got: f64 = (0..8).map(|i| lagrange(i, y) * GL8[i].0.powi(p)).sum();
                assert!((got - y.powi(p)).abs() < 1e-13, "p = {p}, y = {y}: {got}");
            }
        }
    }

    #[test]
    fn compensated_sum_keeps_small_terms() {
        let mut s = Sum::default();
        s.add(1.0);
        for _ in 0..1000 {
            s.add(1e-17);
        }
        assert!((s.value() - (1.0 + 1e-14)).abs() < 1e-18, "{}", s.value() - 1.0);
    }
}
