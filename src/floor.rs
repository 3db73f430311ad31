//! Feet that push but never pull: the machine may leave the floor
//! (`floorContact: "unilateral"`).
//!
//! # The model (SI units)
//!
//! The feet are a massless spring `k` and dashpot `c` between the housing and
//! the floor. With `δ = y0 − y` their compression (`y0` the free length), they
//! press on the floor with
//!
//! ```text
//! R = max(0, k δ + c δ̇)   while δ > 0,      R = 0   once δ ≤ 0,
//! ```
//!
//! never with a negative (pulling) force. The housing's equation is
//! `m_T ÿ = −m_T g + R + m_c e (θ̇² sin θ − θ̈ cos θ)`, so there are two
//! regimes, each linear with a known forcing:
//!
//! * **Contact** (`R = P = k δ + c δ̇ > 0`): the fixed-floor equation,
//!   `m_T Δÿ + c Δẏ + k Δy = f(t)` with `Δy = y − y_eq`, `y_eq = y0 − m_T g/k`,
//!   so `P = m_T g − k Δy − c Δẏ` is the floor force of the fixed model.
//! * **Flight** (`R = 0`: airborne, or the feet unloading faster than the
//!   dashpot lets them): `m_T ÿ = −m_T g + f(t)`. The centre of mass
//!   `Z = Δy + u sin θ` (`u = m_c e / m_T`) then falls freely, `Z̈ = −g`, so
//!   `Δy(t) = Z₀ + Ż₀ τ − g τ²/2 − u sin θ(t)`: closed form for any motor
//!   programme, ramps included.
//!
//! # Switching
//!
//! Both switches are zeros of one continuous function of the state,
//!
//! ```text
//! h = min(k δ, P) = k δ + c·min(0, δ̇) = m_T g − k Δy − c·max(0, Δẏ),   N,
//! ```
//!
//! and the regime is its sign: contact while `h > 0`, flight while `h < 0`.
//!
//! * **Lift-off** (contact → flight): `P` falls through 0. In contact `δ`
//!   cannot reach 0 first: `P ≥ 0` means `δ̇ ≥ −(k/c) δ`, so
//!   `δ ≥ δ₀ e^{−k τ / c} > 0` (for `c = 0`, `P = k δ`).
//! * **Touchdown** (flight → contact with `Δẏ ≤ 0`): `δ` rises through 0; then
//!   `P = c δ̇ ≥ 0`, so the dashpot never pulls on arrival.
//! * **Re-engagement** (flight → contact with `Δẏ > 0`): the feet are still
//!   compressed (`δ > 0`) and `P` rises through 0 again; the feet never left
//!   the floor.
//! * `h = 0` exactly (a state given that way): contact if `h` grows under the
//!   flight equation (or stays and the machine accelerates downwards),
//!   flight otherwise. So a machine released at the free length is standing.
//!
//! `y` and `ẏ` are continuous at every switch, so no impact law is needed;
//! energy is lost only in the dashpot, and with `c = 0` bouncing is elastic.
//! Across `P = 0` the two equations agree (`R = 0` on both sides), so the
//! motion is `C²` there and a lift-off or re-engagement has no jump of any
//! kind; only a touchdown with `c > 0` makes `ÿ` jump by `c δ̇ / m_T`.
//!
//! # Why it cannot stall (no Zeno chatter)
//!
//! * Each switch is placed at the end `t₊` of a bracket `[t₋, t₊]` of width at
//!   most [`EVENT_TOLERANCE`] (or a few ulps of `t` in very long runs) in which
//!   the old regime's `h` changes sign, and the state at `t₊` is the old
//!   regime's exact state there, at which `h` already has the new sign
//!   strictly. The new regime therefore starts strictly inside its own
//!   region, with `ḣ` pointing inwards (across `P = 0` both regimes have the
//!   same `ḣ`; at a touchdown `kδ` is rising), so the rounding of the two
//!   closed forms cannot bounce it straight back: time advances by at least
//!   the tolerance per switch.
//! * Physically, switches are sparse: a contact lasts at least a substantial
//!   part of a natural half period, and a dropped machine with the drum
//!   stopped comes to rest on the floor after finitely many bounces when
//!   `c > 0` (the linear spring–dashpot's restitution does not depend on the
//!   speed, and below a speed set by `g/ω_n` the machine no longer lifts).
//! * Whatever the parameters, every evaluation and every switch is counted as
//!   work against [`crate::simulation::WORK_LIMIT`], and a call that would
//!   exceed it is refused with the state unchanged: no call can run long,
//!   however the machine chatters. The longest accepted step leaves nine
//!   tenths of the budget for switches, enough for a switch every π radians
//!   of the fastest motion; a machine that chatters faster than that gets
//!   the refusal and takes shorter steps. (A test runs 10⁴ switches through,
//!   and sees one call asked for all of them at once refused.)
//!
//! # Integration
//!
//! Each call is cut into substeps of at most one radian of the fastest
//! motion, `ω_n + c/m_T + ω` (plus `√|θ̈|` in a ramp). On each substep the
//! current regime is solved exactly: flight by the closed form above, contact
//! at constant speed by the steady response `X sin(θ − φ)` plus the
//! homogeneous solution in closed form, and contact during a ramp (or within
//! a factor 1000 of undamped resonance, where that split cancels) by the
//! fixed model's integrator ([`crate::integrator`]). A switch is found when
//! `h` changes sign over a substep, or when the slope of `h` turns towards 0
//! inside it (then the turning point is located first and `h` checked
//! there). Roots are polished by a bracketed Newton iteration on the exact
//! solution, with bisection as fallback. This assumes `h` turns at most once
//! per substep, which the one-radian substep makes true for the sinusoids and
//! parabolas involved.
//!
//! # Where the model stops
//!
//! Only the vertical motion is modelled. A real machine that leaves the floor
//! also walks (the horizontal component of the unbalance, `m_c e θ̇² cos θ`,
//! drags it sideways once friction no longer holds it) and rocks on its feet
//! (the unbalance is off the centre line, so the feet unload one side at a
//! time). Neither is modelled; nor are the feet's own mass and the floor's
//! compliance.

use crate::integrator::{Frame, Integrator, State, DISPLACEMENT, VELOCITY};
use crate::model::Params;
use crate::spin::{Angle, Spin};

/// The floor model: `"fixed"` (the feet hold the housing down as well as up:
/// the course's model) or `"unilateral"` (they only push; see the module
/// docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FloorContact {
    #[default]
    Fixed,
    Unilateral,
}

impl FloorContact {
    /// The allowed values, as error messages quote them.
    pub const ALLOWED: &'static str = "\"fixed\" or \"unilateral\"";

    /// The JS API's name for the value.
    pub fn name(self) -> &'static str {
        match self {
            FloorContact::Fixed => "fixed",
            FloorContact::Unilateral => "unilateral",
        }
    }

    pub fn from_name(name: &str) -> Option<FloorContact> {
        match name {
            "fixed" => Some(FloorContact::Fixed),
            "unilateral" => Some(FloorContact::Unilateral),
            _ => None,
        }
    }
}

/// Each switch is located to within this, s (see the module docs).
pub const EVENT_TOLERANCE: f64 = 1e-12;

/// Work units (see [`crate::simulation::WORK_LIMIT`]) of one evaluation of
/// the flight closed form, of the constant-speed contact closed form (twice
/// that when its homogeneous propagator is not the cached one of the last
/// length), the extra for the integrator's propagators being rebuilt for an
/// odd length, and the bookkeeping of a switch. Measured against the fixed
/// floor's unit (`node scripts/bench-floor.mjs`): a substep here costs 2–12
/// units and a switch, with its six or so evaluations, 40–90.
const FLIGHT_COST: f64 = 4.0;
const STEADY_COST: f64 = 4.0;
const REBUILD_COST: f64 = 8.0;
const SWITCH_COST: f64 = 8.0;

/// The share of [`crate::simulation::WORK_LIMIT`] the longest accepted call
/// spends on its substeps; the rest is for switches: enough for one switch
/// per π radians of the fastest motion (a contact lasts at least half a
/// natural period), about 1500 switches per call at the densest.
pub const SUBSTEP_SHARE: f64 = 0.1;

/// Which equation holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    Contact,
    Flight,
}

/// What the floor has seen since the last reset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloorLog {
    /// Flights in which the feet left the floor (`δ < 0`).
    pub hops: u64,
    /// Switches of regime of any kind.
    pub switches: u64,
    /// `−Δẏ` at the last touchdown, m/s (0 before any).
    pub last_impact_speed: f64,
    /// Time of the last switch, s (NaN before any).
    pub last_switch: f64,
    /// Whether the current flight has already been counted as a hop.
    pub counted: bool,
}

impl Default for FloorLog {
    fn default() -> Self {
        FloorLog { hops: 0, switches: 0, last_impact_speed: 0.0, last_switch: f64::NAN, counted: false }
    }
}

/// One switch, for tests and tools ([`crate::Simulation::record_switches`]):
/// its time (s) and the regime it enters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Switch {
    pub time: f64,
    pub to: Regime,
}

/// The list [`crate::Simulation::record_switches`] keeps: a `Vec`. In the
/// wasm build a type with no values instead, so that nothing is recorded:
/// the JS API never records, and a growable `Vec` would bring its
/// capacity-overflow panic, and with it Rust's string formatting, into the
/// download (the wasm has no panic path at all; see `src/wasm.rs`).
#[cfg(not(target_arch = "wasm32"))]
pub type SwitchLog = Vec<Switch>;
/// See [`SwitchLog`].
#[cfg(target_arch = "wasm32")]
pub type SwitchLog = NoSwitches;

/// The wasm build's [`SwitchLog`]: it has no values.
#[cfg(target_arch = "wasm32")]
#[derive(Clone, Debug, PartialEq)]
pub enum NoSwitches {}

#[cfg(target_arch = "wasm32")]
impl NoSwitches {
    pub fn push(&mut self, _: Switch) {
        match *self {}
    }
    pub fn truncate(&mut self, _: usize) {
        match *self {}
    }
    pub fn clear(&mut self) {
        match *self {}
    }
    pub fn len(&self) -> usize {
        match *self {}
    }
    pub fn is_empty(&self) -> bool {
        match *self {}
    }
}

#[cfg(target_arch = "wasm32")]
impl std::ops::Deref for NoSwitches {
    type Target = [Switch];
    fn deref(&self) -> &[Switch] {
        match *self {}
    }
}

/// The machine's constants for the floor: `m_T`, `k`, `c`, `g` and derived.
#[derive(Clone, Copy, Debug)]
pub struct Feet {
    mass: f64,
    stiffness: f64,
    damping: f64,
    gravity: f64,
    /// `m_T g`, N.
    weight: f64,
    /// `m_T g / k`, m: `Δy` at which the feet are unloaded (`δ = 0`).
    sag: f64,
    /// `m_c e`, kg·m.
    unbalance: f64,
    /// `u = m_c e / m_T`, m.
    offset: f64,
    /// `σ = c / (2 m_T)`, 1/s.
    sigma: f64,
    /// `ω_n²`, 1/s².
    wn2: f64,
}

impl Feet {
    pub fn new(p: &Params) -> Feet {
        let mass = p.total_mass();
        let weight = mass * p.gravity;
        Feet {
            mass,
            stiffness: p.stiffness,
            damping: p.damping,
            gravity: p.gravity,
            weight,
            sag: weight / p.stiffness,
            unbalance: p.clothes_mass * p.eccentricity,
            offset: p.clothes_mass * p.eccentricity / mass,
            sigma: 0.5 * p.damping / mass,
            wn2: p.stiffness / mass,
        }
    }

    /// `P = m_T g − k Δy − c Δẏ`, N: the fixed model's floor force.
    pub fn push(&self, x: State) -> f64 {
        self.weight - self.stiffness * x[DISPLACEMENT] - self.damping * x[VELOCITY]
    }

    /// The switching function `h = m_T g − k Δy − c max(0, Δẏ)`, N.
    pub fn switching(&self, x: State) -> f64 {
        self.weight - self.stiffness * x[DISPLACEMENT] - self.damping * x[VELOCITY].max(0.0)
    }

    /// The floor force `R`, N, in the given regime.
    pub fn reaction(&self, regime: Regime, x: State) -> f64 {
        match regime {
            Regime::Contact => self.push(x).max(0.0),
            Regime::Flight => 0.0,
        }
    }

    /// How far the feet are above the floor, m: `max(0, y − y0)`.
    pub fn clearance(&self, x: State) -> f64 {
        (x[DISPLACEMENT] - self.sag).max(0.0)
    }

    /// `Δÿ` in a regime, with the forcing `f` (N).
    fn accel(&self, regime: Regime, x: State, f: f64) -> f64 {
        match regime {
            Regime::Contact => (f - self.damping * x[VELOCITY] - self.stiffness * x[DISPLACEMENT]) / self.mass,
            Regime::Flight => f / self.mass - self.gravity,
        }
    }

    /// The regime of a state (see "Switching" in the module docs).
    pub fn regime(&self, x: State, f: f64) -> Regime {
        let h = self.switching(x);
        if h > 0.0 {
            return Regime::Contact;
        }
        if h < 0.0 {
            return Regime::Flight;
        }
        let a = self.accel(Regime::Flight, x, f);
        let rising = if x[VELOCITY] > 0.0 { self.damping * a } else { 0.0 };
        let dh = -self.stiffness * x[VELOCITY] - rising;
        if dh > 0.0 || (dh == 0.0 && a < 0.0) {
            Regime::Contact
        } else {
            Regime::Flight
        }
    }

    /// `(s, ṡ)`: a function of the state that is positive while `regime`
    /// holds and falls through 0 where it ends (`P` in contact, `−h` in flight).
    fn inside(&self, regime: Regime, x: State, f: f64) -> (f64, f64) {
        let (k, c) = (self.stiffness, self.damping);
        let a = self.accel(regime, x, f);
        match regime {
            Regime::Contact => (self.push(x), -k * x[VELOCITY] - c * a),
            Regime::Flight => {
                let rising = x[VELOCITY] > 0.0;
                (-self.switching(x), k * x[VELOCITY] + if rising { c * a } else { 0.0 })
            }
        }
    }

    /// The homogeneous contact propagator over `tau` (≤ one radian of the
    /// fastest motion, so nothing here can overflow or cancel):
    /// `e^{−στ} [C I + S (M + σ I)]` with `C = cos ω_d τ`, `S = sin(ω_d τ)/ω_d`
    /// (cosh and sinh when overdamped).
    fn homogeneous(&self, tau: f64) -> [[f64; 2]; 2] {
        let (s, wn2) = (self.sigma, self.wn2);
        let d = wn2 - s * s;
        let e = (-s * tau).exp();
        let (cc, ss) = if d > 0.0 {
            let w = d.sqrt();
            let (sn, cs) = crate::trig::sin_cos(w * tau);
            (cs, sn / w)
        } else if d < 0.0 {
            // cosh and sinh from one exp (libm's would add to the wasm);
            // a τ ≤ 1 here, and below 0.1 sinh(x)/x by its series.
            let a = (-d).sqrt();
            let x = a * tau;
            let e = x.exp();
            let sinhc = if x < 0.1 {
                let x2 = x * x;
                1.0 + x2 / 6.0 * (1.0 + x2 / 20.0 * (1.0 + x2 / 42.0 * (1.0 + x2 / 72.0)))
            } else {
                0.5 * (e - 1.0 / e) / x
            };
            (0.5 * (e + 1.0 / e), tau * sinhc)
        } else {
            (1.0, tau)
        };
        let (ec, es) = (e * cc, e * ss);
        [[ec + s * es, es], [-wn2 * es, ec - s * es]]
    }
}

/// The drum at one instant: `sin θ`, `cos θ`, `θ̇`, `θ̈`.
#[derive(Clone, Copy, Debug)]
struct Drum {
    sin: f64,
    cos: f64,
    speed: f64,
    accel: f64,
}

impl Drum {
    fn at(spin: &Spin, t: f64) -> Drum {
        let (theta, speed, accel): (Angle, f64, f64) = spin.state(t);
        let (sin, cos) = theta.sin_cos();
        Drum { sin, cos, speed, accel }
    }

    fn forcing(&self, unbalance: f64) -> f64 {
        unbalance * (self.speed * self.speed * self.sin - self.accel * self.cos)
    }
}

/// The steady contact response at constant speed: `X`, `sin φ`, `cos φ`.
#[derive(Clone, Copy, Debug)]
struct Steady {
    amplitude: f64,
    sin_phi: f64,
    cos_phi: f64,
}

impl Steady {
    /// `[X sin(θ − φ), X θ̇ cos(θ − φ)]`.
    fn at(&self, d: &Drum) -> State {
        let s = d.sin * self.cos_phi - d.cos * self.sin_phi;
        let c = d.cos * self.cos_phi + d.sin * self.sin_phi;
        [self.amplitude * s, self.amplitude * d.speed * c]
    }
}

/// The exact solution of one regime from `(t0, x0)`.
#[derive(Clone, Copy, Debug)]
enum Law {
    /// `Z₀`, `Ż₀` of the centre of mass.
    Flight { z: f64, zd: f64 },
    /// The transient `x0 − x_p(t0)` about the steady response.
    Steady { transient: State },
    /// Through [`Integrator::advance`]; `q0` in [`Integrator::frame_at`] `t0`.
    Integrated { q0: State },
}

/// A state with its time and the drum there.
#[derive(Clone, Copy, Debug)]
struct Point {
    t: f64,
    x: State,
    drum: Drum,
}

/// Advances one simulation's state in unilateral mode; see the module docs.
pub struct Stepper<'a> {
    pub feet: Feet,
    pub spin: &'a Spin,
    pub integrator: &'a mut Integrator,
    /// The steady response at the spin's final speed, when the closed form
    /// is usable there.
    steady: Option<Steady>,
    /// Work units left in this call.
    pub budget: f64,
    pub log: &'a mut FloorLog,
    pub record: Option<&'a mut SwitchLog>,
    /// The homogeneous propagator of the last length asked for (none yet:
    /// length −1).
    propagator: (f64, [[f64; 2]; 2]),
}

/// The call ran out of work (see [`crate::simulation::WORK_LIMIT`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutOfWork;

/// The fastest rate of the motion from `t` on, 1/s: `ω_n + c/m_T + θ̇_max`
/// (plus `√|θ̈|` while ramping). Substeps cover at most a radian of it.
pub fn rate(p: &Params, spin: &Spin, t: f64) -> f64 {
    let ramp = if spin.ramping_at(t) { spin.accel().abs().sqrt() } else { 0.0 };
    p.natural_frequency() + p.damping / p.total_mass() + spin.max_speed() + ramp
}

/// Work units per second of substeps from `t` on (the switches come on top).
pub fn substep_work_rate(p: &Params, spin: &Spin, t: f64) -> f64 {
    let per_substep = if spin.ramping_at(t) { crate::integrator::RAMP_COST + REBUILD_COST } else { STEADY_COST };
    rate(p, spin, t) * per_substep
}

impl<'a> Stepper<'a> {
    pub fn new(
        params: &Params,
        spin: &'a Spin,
        integrator: &'a mut Integrator,
        budget: f64,
        log: &'a mut FloorLog,
        record: Option<&'a mut SwitchLog>,
    ) -> Stepper<'a> {
        let feet = Feet::new(params);
        let omega = spin.omega1;
        let (x, phi) = params.steady_response(omega);
        // Usable where the split into steady and transient parts does not
        // cancel: X within 1000 times u·max(1, r²) (|1 − r² + 2iζr| ≥ 1e-3).
        let scale = feet.offset * (omega * omega / feet.wn2).max(1.0);
        let steady = (x.is_finite() && x <= 1e3 * scale).then(|| {
            let (sin_phi, cos_phi) = crate::trig::sin_cos(phi);
            Steady { amplitude: x, sin_phi, cos_phi }
        });
        Stepper { feet, spin, integrator, steady, budget, log, record, propagator: (-1.0, [[0.0; 2]; 2]) }
    }

    fn charge(&mut self, units: f64) -> Result<(), OutOfWork> {
        self.budget -= units;
        if self.budget < 0.0 {
            Err(OutOfWork)
        } else {
            Ok(())
        }
    }

    fn point(&self, t: f64, x: State) -> Point {
        Point { t, x, drum: Drum::at(self.spin, t) }
    }

    fn forcing(&self, p: &Point) -> f64 {
        p.drum.forcing(self.feet.unbalance)
    }

    /// The law of `regime` from `p`.
    fn law(&mut self, regime: Regime, p: &Point) -> Law {
        let u = self.feet.offset;
        match regime {
            Regime::Flight => {
                Law::Flight { z: p.x[DISPLACEMENT] + u * p.drum.sin, zd: p.x[VELOCITY] + u * p.drum.speed * p.drum.cos }
            }
            Regime::Contact => match self.steady {
                Some(s) if !self.spin.ramping_at(p.t) => {
                    let xp = s.at(&p.drum);
                    Law::Steady { transient: [p.x[0] - xp[0], p.x[1] - xp[1]] }
                }
                _ => {
                    let frame = self.integrator.frame_at(self.spin, p.t);
                    Law::Integrated { q0: frame.from_housing(p.x, u, self.spin.state(p.t)) }
                }
            },
        }
    }

    /// The exact state at `t ≥ from.t` under `law`.
    fn eval(&mut self, law: &Law, from: &Point, t: f64) -> Result<Point, OutOfWork> {
        let drum = Drum::at(self.spin, t);
        let tau = t - from.t;
        let u = self.feet.offset;
        let x = match *law {
            Law::Flight { z, zd } => {
                self.charge(FLIGHT_COST)?;
                let g = self.feet.gravity;
                [z + tau * (zd - 0.5 * g * tau) - u * drum.sin, zd - g * tau - u * drum.speed * drum.cos]
            }
            Law::Steady { transient } => {
                // Substeps of one call share a length up to the rounding of
                // their end times (a few ulps of t, far below the switches'
                // tolerance), and so one propagator.
                if (tau - self.propagator.0).abs() > 4.0 * f64::EPSILON * t.abs() {
                    self.charge(STEADY_COST)?;
                    self.propagator = (tau, self.feet.homogeneous(tau));
                }
                self.charge(STEADY_COST)?;
                let phi = self.propagator.1;
                let xp = self.steady.map(|s| s.at(&drum)).unwrap_or([0.0; 2]);
                [
                    xp[0] + phi[0][0] * transient[0] + phi[0][1] * transient[1],
                    xp[1] + phi[1][0] * transient[0] + phi[1][1] * transient[1],
                ]
            }
            Law::Integrated { q0 } => {
                let before = self.integrator.work_done();
                let mut q = q0;
                if tau > 0.0 {
                    self.integrator.advance(&mut q, self.spin, from.t, tau);
                }
                let done = self.integrator.work_done() - before;
                self.charge(done + REBUILD_COST)?;
                let frame: Frame = self.integrator.frame_at(self.spin, t);
                frame.to_housing(q, u, self.spin.state(t))
            }
        };
        Ok(Point { t, x, drum })
    }

    /// Advances `x` from `t` to `end > t`.
    pub fn advance(&mut self, params: &Params, x: &mut State, t: f64, end: f64) -> Result<(), OutOfWork> {
        let mut p = self.point(t, *x);
        while p.t < end {
            // Substeps never straddle the end of a ramp (θ̈ jumps there).
            let piece_end = if self.spin.ramping_at(p.t) { end.min(self.spin.ramp_end()) } else { end };
            let start = p.t;
            let span = piece_end - start;
            let n = (rate(params, self.spin, start) * span).ceil().max(1.0);
            let h = span / n;
            let count = n as u64;
            for i in 1..=count {
                let b = if i == count { piece_end } else { start + i as f64 * h };
                if b > p.t {
                    p = self.substep(p, b)?;
                }
            }
            if p.t < piece_end {
                p = self.substep(p, piece_end)?;
            }
        }
        *x = p.x;
        Ok(())
    }

    /// One substep from `a` to `b`, with any switches inside it.
    fn substep(&mut self, mut a: Point, b: f64) -> Result<Point, OutOfWork> {
        loop {
            let fa = self.forcing(&a);
            let regime = self.feet.regime(a.x, fa);
            let law = self.law(regime, &a);
            let end = self.eval(&law, &a, b)?;
            let (sa, da) = self.feet.inside(regime, a.x, fa);
            let (sb, db) = self.feet.inside(regime, end.x, self.forcing(&end));
            let bracket = if sb < 0.0 {
                Some((end, sb))
            } else if da < 0.0 && db > 0.0 {
                self.dip(regime, &law, &a, da, (&end, db))?
            } else {
                None
            };
            match bracket {
                None => {
                    self.note_clearance(regime, &end);
                    return Ok(end);
                }
                Some((hi, s_hi)) => {
                    let at = self.root(regime, &law, &a, sa, hi, s_hi)?;
                    self.switch(regime, &at)?;
                    if at.t >= b {
                        return Ok(at);
                    }
                    a = at;
                }
            }
        }
    }

    /// A flight counts as a hop once the feet are seen above the floor.
    fn note_clearance(&mut self, regime: Regime, p: &Point) {
        if regime == Regime::Flight && !self.log.counted && self.feet.clearance(p.x) > 0.0 {
            self.log.counted = true;
            self.log.hops += 1;
        }
    }

    /// Books a switch out of `from` at `p`.
    fn switch(&mut self, from: Regime, p: &Point) -> Result<(), OutOfWork> {
        self.charge(SWITCH_COST)?;
        self.log.switches += 1;
        self.log.last_switch = p.t;
        let to = match from {
            Regime::Contact => {
                self.log.counted = false;
                Regime::Flight
            }
            Regime::Flight => {
                if p.x[VELOCITY] <= 0.0 {
                    // Touchdown: the feet arrive from above the floor.
                    self.log.last_impact_speed = -p.x[VELOCITY];
                    if !self.log.counted {
                        self.log.hops += 1;
                    }
                }
                self.log.counted = false;
                Regime::Contact
            }
        };
        if let Some(record) = self.record.as_deref_mut() {
            record.push(Switch { time: p.t, to });
        }
        Ok(())
    }

    /// With `s(a) ≥ 0`, `ṡ(a) < 0 < ṡ(b)` (a turning point inside), finds a
    /// point where `s < 0`, or `None` if `s` stays positive.
    fn dip(
        &mut self,
        regime: Regime,
        law: &Law,
        a: &Point,
        da: f64,
        (b, db): (&Point, f64),
    ) -> Result<Option<(Point, f64)>, OutOfWork> {
        // Illinois on ṡ; stops as soon as s < 0 somewhere, or once the
        // quadratic model of s about the iterate leaves s clearly positive.
        let (mut lo, mut dlo, mut hi, mut dhi) = (a.t, da, b.t, db);
        let (mut wlo, mut whi) = (dlo, dhi);
        let mut side = 0;
        let tol = tolerance(b.t);
        for _ in 0..64 {
            let width = hi - lo;
            if width <= tol {
                break;
            }
            let mut t = lo - wlo * width / (whi - wlo);
            if !(t > lo && t < hi) {
                t = 0.5 * (lo + hi);
            }
            let p = self.eval(law, a, t)?;
            let (s, d) = self.feet.inside(regime, p.x, self.forcing(&p));
            if s < 0.0 {
                return Ok(Some((p, s)));
            }
            let curvature = (dhi - dlo) / width;
            if curvature > 0.0 && s > 2.0 * d * d / curvature {
                return Ok(None);
            }
            if d < 0.0 {
                (lo, dlo, wlo) = (t, d, d);
                if side == -1 {
                    whi *= 0.5;
                }
                side = -1;
            } else {
                (hi, dhi, whi) = (t, d, d);
                if side == 1 {
                    wlo *= 0.5;
                }
                side = 1;
            }
        }
        Ok(None)
    }

    /// With `s(a) ≥ 0 > s(hi)`, the first switch: bracketed Newton on the
    /// exact solution down to a bracket of [`tolerance`], returning the
    /// state at its far end (where `s < 0`). The first iterate is the secant
    /// point; once a Newton step is within the tolerance, the next point is
    /// put just past the root it predicts, which closes the bracket.
    fn root(
        &mut self,
        regime: Regime,
        law: &Law,
        a: &Point,
        sa: f64,
        mut hi: Point,
        s_hi: f64,
    ) -> Result<Point, OutOfWork> {
        let mut lo = a.t;
        let tol = tolerance(hi.t);
        let guard = 0.25 * tol;
        let mut next = lo - sa * (hi.t - lo) / (s_hi - sa);
        let mut last_step = hi.t - lo;
        for _ in 0..200 {
            if hi.t - lo <= tol {
                break;
            }
            if !(next > lo && next < hi.t) {
                next = 0.5 * (lo + hi.t);
            }
            // (Not `clamp`: its panic message would pull float formatting
            // into the wasm.)
            next = next.max(lo + guard).min(hi.t - guard);
            if !(next > lo && next < hi.t) {
                break;
            }
            let t = next;
            let p = self.eval(law, a, t)?;
            let (s, d) = self.feet.inside(regime, p.x, self.forcing(&p));
            if s < 0.0 {
                hi = p;
            } else {
                lo = t;
            }
            // Newton while it lands inside the bracket and at least halves
            // its step each time, bisection otherwise (as in `rtsafe`). A
            // step within the tolerance (perhaps below an ulp of t) means
            // converged: the next point goes just past the predicted root.
            let step = -s / d;
            if step.abs() <= 0.5 * tol {
                next = t + step + if step > 0.0 || (step == 0.0 && s >= 0.0) { guard } else { -guard };
            } else if t + step > lo && t + step < hi.t && step.abs() <= 0.5 * last_step {
                last_step = step.abs();
                next = t + step;
            } else {
                next = 0.5 * (lo + hi.t);
                last_step = 0.5 * (hi.t - lo);
            }
        }
        Ok(hi)
    }
}

/// The bracket width a switch is located to at time `t`: [`EVENT_TOLERANCE`],
/// or 8 ulps of `t` once that is larger (after about 4e3 s).
fn tolerance(t: f64) -> f64 {
    EVENT_TOLERANCE.max(8.0 * f64::EPSILON * t.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for f in [FloorContact::Fixed, FloorContact::Unilateral] {
            assert_eq!(FloorContact::from_name(f.name()), Some(f));
        }
        assert_eq!(FloorContact::from_name("Fixed"), None);
        assert_eq!(FloorContact::default(), FloorContact::Fixed);
    }

    #[test]
    fn homogeneous_propagator_solves_the_free_equation() {
        // Under-, critically and over-damped: Φ(τ) against a fine RK4 of
        // ÿ + 2σ ẏ + ω_n² y = 0 from (1, 0) and (0, 1).
        for damping in [0.0, 300.0, 2.0 * (1e5f64 * 65.5).sqrt(), 5e4] {
            let mut p = Params::default();
            p.set(crate::model::Param::Damping, damping).unwrap();
            let feet = Feet::new(&p);
            let tau = 1.0 / (p.natural_frequency() + damping / p.total_mass());
            let phi = feet.homogeneous(tau);
            for (col, x0) in [[1.0, 0.0], [0.0, 1.0]].iter().enumerate() {
                let f = |x: [f64; 2]| [x[1], -feet.wn2 * x[0] - 2.0 * feet.sigma * x[1]];
                let mut x = *x0;
                let n = 20_000;
                let h = tau / f64::from(n);
                for _ in 0..n {
                    let k1 = f(x);
                    let k2 = f([x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1]]);
                    let k3 = f([x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1]]);
                    let k4 = f([x[0] + h * k3[0], x[1] + h * k3[1]]);
                    for i in 0..2 {
                        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                    }
                }
                for row in 0..2 {
                    let scale = if row == 0 { 1.0 } else { p.natural_frequency() + damping / p.total_mass() };
                    let err = (phi[row][col] - x[row]).abs() / scale.max(1.0);
                    assert!(err < 1e-12, "c = {damping}: Φ[{row}][{col}] = {} vs {}", phi[row][col], x[row]);
                }
            }
        }
    }
}
