//! The washing-machine model: parameters, their valid ranges, and the
//! quantities derived from them. Nothing here knows about time stepping or the
//! browser.
//!
//! # Physics (SI units throughout)
//!
//! The housing (mass `m_w`) and the drum (`m_d`) move together, vertically only,
//! on feet that act as one linear spring `k` (free length `y0`) and one viscous
//! damper `c`. A lump of clothes, a point mass `m_c`, rides in the drum at
//! distance `e` from its axis; its position is `(e cos θ, y + e sin θ)` with the
//! drum angle `θ(t)` prescribed by the motor (see [`crate::spin`]). The drum's
//! centroidal inertia `I_cd` only stores rotational energy about a fixed axis,
//! so it cannot enter the vertical equation; it is accepted and reported.
//! The machine is assumed never to leave the floor.
//!
//! Lagrange's equation in `y`, with `m_T = m_w + m_d + m_c`, gives
//!
//! ```text
//! m_T ÿ + c ẏ + k (y − y0) + m_T g = m_c e (θ̇² sin θ − θ̈ cos θ)
//! ```
//!
//! Static equilibrium is `y_eq = y0 − m_T g / k`, and with `Δy = y − y_eq`
//!
//! ```text
//! m_T Δÿ + c Δẏ + k Δy = f(t) = m_c e (θ̇² sin θ − θ̈ cos θ) = −m_c e d²(sin θ)/dt²
//! ```
//!
//! At constant speed (`θ = ω t`) the forcing is `F0 sin ωt` with
//! `F0 = m_c e ω²`, and the steady response is `X sin(ωt − φ)` with
//!
//! ```text
//! X = F0 / √((k − m_T ω²)² + (c ω)²),   φ = atan2(c ω, k − m_T ω²)   (lag, 0..π)
//! ```
//!
//! The feet push on the floor with `F_floor = m_T g − k Δy − c Δẏ` (positive:
//! pressing down). Its steady dynamic part has amplitude `X √(k² + (c ω)²)`;
//! when `F_floor < 0` a real machine would hop and the model's "never leaves the
//! floor" assumption has failed. [`Params::lift_off_speed`] is the lowest drum
//! speed at which that happens in the steady state, and `floorContact:
//! "unilateral"` ([`crate::floor`]) lets the machine leave the floor instead.

use crate::floor::FloorContact;
use std::fmt;

/// Every parameter of the model, in SI units. Construct with [`Params::default`]
/// and change through [`Params::set`], which validates each value.
// The wasm facade hands this to JS as a plain object keyed by the API's
// camelCase names, in the order of SPECS.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// `m_w`, mass of the housing, kg.
    pub washer_mass: f64,
    /// `m_d`, mass of the drum, kg.
    pub drum_mass: f64,
    /// `m_c`, the off-centre lump of clothes, kg.
    pub clothes_mass: f64,
    /// `I_cd`, centroidal moment of inertia of the drum, kg·m². Cannot affect
    /// the vertical motion (see the module docs).
    pub drum_inertia: f64,
    /// `e`, distance of the clothes from the drum axis, m.
    pub eccentricity: f64,
    /// `k`, stiffness of the feet, N/m.
    pub stiffness: f64,
    /// `c`, viscous damping of the feet, N·s/m.
    pub damping: f64,
    /// `ω`, target drum speed, rad/s.
    pub drum_speed: f64,
    /// `g`, gravitational acceleration, m/s².
    pub gravity: f64,
    /// `y0`, free length of the feet's spring (height of the housing with the
    /// spring unloaded), m.
    pub free_length: f64,
    /// `T_s`, time the motor takes to bring the drum from rest to `ω`, s;
    /// 0 means the drum turns at `ω` from the start.
    pub spin_up_time: f64,
    /// `T_r`, time the motor takes to bring the drum from its present speed
    /// to rest when told to stop ([`crate::Simulation::stop_drum`]), s; 0
    /// stops it at once. Changing it affects only the next stop.
    pub run_down_time: f64,
    /// `Δy(0)`, initial displacement from static equilibrium, m.
    pub initial_displacement: f64,
    /// `Δẏ(0)`, initial velocity, m/s.
    pub initial_velocity: f64,
    /// Whether the feet may leave the floor (not a number, so not in
    /// [`SPECS`]; the JS key is `floorContact`).
    pub floor_contact: FloorContact,
}

/// Defaults for a representative domestic front-loader (7 kg drum class).
///
/// These are round, plausible numbers, not a particular datasheet: such machines
/// weigh 60–75 kg empty, most of it housing and concrete counterweight; a 60 L
/// drum of radius about 0.24 m weighs about 15 kg (`I_cd ≈ ½ m_d r²`); a 0.5 kg
/// wet lump lying 0.2 m off the axis is the kind of imbalance a machine still
/// spins with; rubber feet that sag about 6.4 mm under the machine's weight
/// give `k = 1e5 N/m`, and elastomer mounts dissipate a damping ratio of 0.1
/// to 0.2 (`c = 800 N·s/m` gives 0.156). The natural frequency is then
/// 39 rad/s (373 rpm), well inside every spin cycle; at resonance the floor
/// force still stays positive, and the default speed is a 1000 rpm spin.
impl Default for Params {
    fn default() -> Self {
        Params {
            washer_mass: 50.0,
            drum_mass: 15.0,
            clothes_mass: 0.5,
            drum_inertia: 0.43,
            eccentricity: 0.2,
            stiffness: 1.0e5,
            damping: 800.0,
            drum_speed: 1000.0 * std::f64::consts::TAU / 60.0,
            gravity: 9.81,
            free_length: 0.5,
            spin_up_time: 0.0,
            run_down_time: 10.0,
            initial_displacement: 0.0,
            initial_velocity: 0.0,
            floor_contact: FloorContact::Fixed,
        }
    }
}

/// Identifies one parameter; its `name` is the key the JS API uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    WasherMass,
    DrumMass,
    ClothesMass,
    DrumInertia,
    Eccentricity,
    Stiffness,
    Damping,
    DrumSpeed,
    Gravity,
    FreeLength,
    SpinUpTime,
    RunDownTime,
    InitialDisplacement,
    InitialVelocity,
}

/// Lower bound kind of a valid range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lower {
    /// `value > bound`
    Above(f64),
    /// `value ≥ bound`
    AtLeast(f64),
}

/// The valid range and unit of one parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    pub param: Param,
    /// JS-facing key, camelCase.
    pub name: &'static str,
    pub unit: &'static str,
    pub lower: Lower,
    /// Inclusive upper bound. Generous on purpose: it only keeps the number of
    /// substeps finite, it is not a judgement of realism.
    pub upper: f64,
    /// The range in words, e.g. `"> 0 and ≤ 1e9 N/m"` (kept as text so that
    /// messages need no float formatting; a test checks it against the bounds).
    pub range: &'static str,
}

impl Spec {
    pub fn contains(&self, v: f64) -> bool {
        let above = match self.lower {
            Lower::Above(b) => v > b,
            Lower::AtLeast(b) => v >= b,
        };
        // NaN fails both comparisons, ±∞ fails one of them.
        above && v <= self.upper
    }
}

/// Formats a value as JavaScript would print it in a message (`NaN`,
/// `Infinity`, and exponent notation `6.36e+152` outside `1e-6 ≤ |v| < 1e21`),
/// since the messages are read by JS users.
pub fn js_number(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "Infinity" } else { "-Infinity" }.into()
    } else if v != 0.0 && !(1e-6..1e21).contains(&v.abs()) {
        let text = format!("{v:e}");
        if text.contains("e-") {
            text
        } else {
            text.replace('e', "e+")
        }
    } else {
        format!("{v}")
    }
}

/// The parameters in the order the API documents them.
pub const SPECS: [Spec; 14] = {
    use Lower::*;
    use Param::*;
    const fn s(
        param: Param,
        name: &'static str,
        unit: &'static str,
        lower: Lower,
        upper: f64,
        range: &'static str,
    ) -> Spec {
        Spec { param, name, unit, lower, upper, range }
    }
    [
        s(WasherMass, "washerMass", "kg", Above(0.0), 1e4, "> 0 and ≤ 1e4 kg"),
        s(DrumMass, "drumMass", "kg", Above(0.0), 1e4, "> 0 and ≤ 1e4 kg"),
        s(ClothesMass, "clothesMass", "kg", Above(0.0), 1e3, "> 0 and ≤ 1e3 kg"),
        s(DrumInertia, "drumInertia", "kg·m²", AtLeast(0.0), 1e4, "≥ 0 and ≤ 1e4 kg·m²"),
        s(Eccentricity, "eccentricity", "m", AtLeast(0.0), 10.0, "≥ 0 and ≤ 10 m"),
        s(Stiffness, "stiffness", "N/m", AtLeast(1e-3), 1e9, "≥ 1e-3 and ≤ 1e9 N/m"),
        s(Damping, "damping", "N·s/m", AtLeast(0.0), 1e8, "≥ 0 and ≤ 1e8 N·s/m"),
        s(DrumSpeed, "drumSpeed", "rad/s", AtLeast(0.0), 1e4, "≥ 0 and ≤ 1e4 rad/s"),
        s(Gravity, "gravity", "m/s²", AtLeast(0.0), 1e3, "≥ 0 and ≤ 1e3 m/s²"),
        s(FreeLength, "freeLength", "m", AtLeast(-1e3), 1e3, "≥ -1e3 and ≤ 1e3 m"),
        s(SpinUpTime, "spinUpTime", "s", AtLeast(0.0), 1e4, "≥ 0 and ≤ 1e4 s"),
        s(RunDownTime, "runDownTime", "s", AtLeast(0.0), 1e4, "≥ 0 and ≤ 1e4 s"),
        s(InitialDisplacement, "initialDisplacement", "m", AtLeast(-1e3), 1e3, "≥ -1e3 and ≤ 1e3 m"),
        s(InitialVelocity, "initialVelocity", "m/s", AtLeast(-1e4), 1e4, "≥ -1e4 and ≤ 1e4 m/s"),
    ]
};

/// The fastest rate the model may ask of the integrator, rad/s: the sum
/// `ω_n + c/m_T + ω`. It bounds the substeps per simulated second (about this
/// many), so that no combination of in-range parameters can stall a step.
pub const MAX_RATE: f64 = 1e5;
pub(crate) const MAX_RATE_TEXT: &str = "1e5";

/// How close to zero, in ulps of `k`, the exactly evaluated `k − m_T ω²`
/// must be for undamped resonance (see [`Params::undamped_resonance`]).
const RESONANCE_ULPS: f64 = 2.0;

/// Above this drum speed, rad/s, [`Params::steady_response`] forms
/// `k/ω² − m_T` directly (no cancellation is possible there for any accepted
/// machine, and the exact products would overflow near 1e150).
const EXACT_D_BELOW: f64 = 1e100;

impl Param {
    pub fn spec(self) -> &'static Spec {
        // SPECS is in the order of the enum (a test checks it); indexed by
        // the discriminant, no lookup can fail.
        &SPECS[self as usize % SPECS.len()]
    }

    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// Looks up a JS key; the error suggests the nearest valid key.
    pub fn from_name(name: &str) -> Result<Param, ParamError> {
        SPECS
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.param)
            .ok_or_else(|| ParamError::UnknownKey { key: name.to_owned() })
    }
}

/// Why a parameter change was refused. `Display` gives the message shown to
/// users: it names the key, the value and the valid range.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The key is not one of [`SPECS`].
    UnknownKey { key: String },
    /// The value is not a number (`got` describes what it was instead).
    NotANumber { param: Param, got: String },
    /// A number outside the parameter's range (includes NaN and ±∞).
    OutOfRange { param: Param, value: f64 },
    /// Each value is in range, but together they would make the motion faster
    /// than [`MAX_RATE`].
    TooFast { rate: f64, natural_frequency: f64, damping_rate: f64, drum_speed: f64 },
    /// The params argument itself is not an object.
    NotAnObject { got: String },
    /// Each value is valid, but applied to the machine as it moves now the
    /// change would carry the motion beyond what the simulation can represent
    /// ([`crate::simulation::MAX_MAGNITUDE`]): the changes asked for (each
    /// key once, with its last value), and the amplitude (m) and peak speed
    /// (m/s) the motion would have had.
    WouldOverflow { changes: Box<Asked>, amplitude: f64, speed: f64 },
    /// `floorContact` was not one of its allowed strings (`got` describes
    /// what it was).
    FloorContact { got: String },
}

/// The changes a refused call asked for ([`ParamError::WouldOverflow`]):
/// each key once, with its last value, in the order first asked. At most one
/// per parameter, so a fixed array (boxed in the error), whose allocation
/// cannot overflow: the wasm build has no allocation that could panic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Asked {
    list: [(Param, f64); SPECS.len()],
    len: usize,
}

impl Default for Asked {
    fn default() -> Self {
        Asked { list: [(Param::WasherMass, 0.0); SPECS.len()], len: 0 }
    }
}

impl Asked {
    /// Records `param = value`: a new value for a key already asked for
    /// replaces its old one.
    pub fn set(&mut self, param: Param, value: f64) {
        let len = self.len.min(self.list.len());
        if let Some(c) = self.list[..len].iter_mut().find(|c| c.0 == param) {
            c.1 = value;
        } else if let Some(slot) = self.list.get_mut(len) {
            *slot = (param, value);
            self.len = len + 1;
        }
    }

    pub fn as_slice(&self) -> &[(Param, f64)] {
        self.list.get(..self.len).unwrap_or(&[])
    }
}

impl ParamError {
    /// The message for users, with numbers written by `num` (the wasm facade
    /// passes JavaScript's own number formatting, which keeps Rust's float
    /// formatting code out of the download).
    pub fn message(&self, num: &dyn Fn(f64) -> String) -> String {
        match self {
            ParamError::UnknownKey { key } => {
                let near = nearest_key(key).map(|n| format!(" (did you mean \"{n}\"?)")).unwrap_or_default();
                let all: Vec<&str> = SPECS.iter().map(|s| s.name).collect();
                format!("unknown parameter \"{key}\"{near}; valid keys are {}", all.join(", "))
            }
            ParamError::NotANumber { param, got } => {
                let spec = param.spec();
                format!("{} must be a number {}, got {got}", spec.name, spec.range)
            }
            ParamError::OutOfRange { param, value } => {
                let spec = param.spec();
                format!("{} = {} is out of range: it must be {}", spec.name, num(*value), spec.range)
            }
            ParamError::TooFast { rate, natural_frequency, damping_rate, drum_speed } => format!(
                "these parameters move faster than the simulation supports: natural frequency \
                 √(stiffness/total mass) = {} rad/s, damping/total mass = {} 1/s and drumSpeed = {} rad/s \
                 add up to {}, which must be ≤ {MAX_RATE_TEXT}; lower stiffness, damping or drumSpeed, \
                 or raise the masses",
                num(*natural_frequency),
                num(*damping_rate),
                num(*drum_speed),
                num(*rate)
            ),
            ParamError::NotAnObject { got } => format!("params must be an object of parameter values, got {got}"),
            ParamError::WouldOverflow { changes, amplitude, speed } => format!(
                "changing {} was refused: with the machine moving as it does now, the motion would grow \
                 beyond what the simulation can represent (its amplitude √(Δy² + (Δẏ/ω_n)²) would be {} m and \
                 its peak speed {} m/s, and both must stay ≤ {}); nothing changed. Change less at once, add \
                 damping, or reset() first",
                changes
                    .as_slice()
                    .iter()
                    .map(|&(p, v)| format!("{} to {}", p.name(), num(v)))
                    .collect::<Vec<_>>()
                    .join(", "),
                num(*amplitude),
                num(*speed),
                crate::simulation::MAX_MAGNITUDE_TEXT
            ),
            ParamError::FloorContact { got } => {
                format!("floorContact must be {}, got {got}", FloorContact::ALLOWED)
            }
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&js_number))
    }
}

impl std::error::Error for ParamError {}

/// The valid key closest to a misspelt one, if any is within two edits.
fn nearest_key(key: &str) -> Option<&'static str> {
    let lower = key.to_ascii_lowercase();
    SPECS
        .iter()
        .map(|s| (edit_distance(&lower, &s.name.to_ascii_lowercase()), s.name))
        .filter(|&(d, _)| d <= 2)
        .min_by_key(|&(d, _)| d)
        .map(|(_, name)| name)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

impl Params {
    pub fn get(&self, p: Param) -> f64 {
        match p {
            Param::WasherMass => self.washer_mass,
            Param::DrumMass => self.drum_mass,
            Param::ClothesMass => self.clothes_mass,
            Param::DrumInertia => self.drum_inertia,
            Param::Eccentricity => self.eccentricity,
            Param::Stiffness => self.stiffness,
            Param::Damping => self.damping,
            Param::DrumSpeed => self.drum_speed,
            Param::Gravity => self.gravity,
            Param::FreeLength => self.free_length,
            Param::SpinUpTime => self.spin_up_time,
            Param::RunDownTime => self.run_down_time,
            Param::InitialDisplacement => self.initial_displacement,
            Param::InitialVelocity => self.initial_velocity,
        }
    }

    fn slot(&mut self, p: Param) -> &mut f64 {
        match p {
            Param::WasherMass => &mut self.washer_mass,
            Param::DrumMass => &mut self.drum_mass,
            Param::ClothesMass => &mut self.clothes_mass,
            Param::DrumInertia => &mut self.drum_inertia,
            Param::Eccentricity => &mut self.eccentricity,
            Param::Stiffness => &mut self.stiffness,
            Param::Damping => &mut self.damping,
            Param::DrumSpeed => &mut self.drum_speed,
            Param::Gravity => &mut self.gravity,
            Param::FreeLength => &mut self.free_length,
            Param::SpinUpTime => &mut self.spin_up_time,
            Param::RunDownTime => &mut self.run_down_time,
            Param::InitialDisplacement => &mut self.initial_displacement,
            Param::InitialVelocity => &mut self.initial_velocity,
        }
    }

    /// Sets one parameter after checking its range.
    ///
    /// # Errors
    /// [`ParamError::OutOfRange`] (the value is left unchanged). The combined
    /// limit is checked separately by [`Params::check_rates`].
    pub fn set(&mut self, p: Param, value: f64) -> Result<(), ParamError> {
        if !p.spec().contains(value) {
            return Err(ParamError::OutOfRange { param: p, value });
        }
        *self.slot(p) = value;
        Ok(())
    }

    /// Checks the one limit that involves several parameters together.
    ///
    /// # Errors
    /// [`ParamError::TooFast`] if `ω_n + c/m_T + ω > MAX_RATE`.
    pub fn check_rates(&self) -> Result<(), ParamError> {
        let natural_frequency = self.natural_frequency();
        let damping_rate = self.damping / self.total_mass();
        let rate = natural_frequency + damping_rate + self.drum_speed;
        if rate <= MAX_RATE {
            Ok(())
        } else {
            Err(ParamError::TooFast { rate, natural_frequency, damping_rate, drum_speed: self.drum_speed })
        }
    }

    /// `m_T = m_w + m_d + m_c`, kg.
    pub fn total_mass(&self) -> f64 {
        self.washer_mass + self.drum_mass + self.clothes_mass
    }

    /// `y_eq = y0 − m_T g / k`, m.
    pub fn equilibrium(&self) -> f64 {
        self.free_length - self.total_mass() * self.gravity / self.stiffness
    }

    /// `ω_n = √(k / m_T)`, rad/s.
    pub fn natural_frequency(&self) -> f64 {
        (self.stiffness / self.total_mass()).sqrt()
    }

    /// `ζ = c / (2 √(k m_T))`, dimensionless.
    pub fn damping_ratio(&self) -> f64 {
        self.damping / (2.0 * (self.stiffness * self.total_mass()).sqrt())
    }

    /// `ω_d = ω_n √(1 − ζ²)`, rad/s (`1 − ζ²` formed as `(1 − ζ)(1 + ζ)`,
    /// which keeps its digits near `ζ = 1`); 0 when `ζ ≥ 1`.
    pub fn damped_frequency(&self) -> f64 {
        let zeta = self.damping_ratio();
        if zeta < 1.0 {
            self.natural_frequency() * ((1.0 - zeta) * (1.0 + zeta)).sqrt()
        } else {
            0.0
        }
    }

    /// `δ = 2πζ / √(1 − ζ²)`, the logarithmic decrement of the free
    /// vibration: successive peaks, one damped period `2π/ω_d` apart, shrink
    /// by the factor `e^δ`. `+∞` when `ζ ≥ 1` (no second peak).
    pub fn log_decrement(&self) -> f64 {
        let zeta = self.damping_ratio();
        if zeta < 1.0 {
            std::f64::consts::TAU * zeta / ((1.0 - zeta) * (1.0 + zeta)).sqrt()
        } else {
            f64::INFINITY
        }
    }

    /// Transmissibility at drum speed `omega` (rad/s): the amplitude of the
    /// force the feet pass to the floor, `X √(k² + (c ω)²)`, over the forcing
    /// amplitude `F0 = m_c e ω²`,
    ///
    /// ```text
    /// TR = √(k² + (c ω)²) / √((k − m_T ω²)² + (c ω)²) = √(1 + (2ζr)²) / √((1 − r²)² + (2ζr)²)
    /// ```
    ///
    /// With `D = k − m_T ω²` exact ([`Params::dynamic_stiffness`]), and both
    /// parts divided by `ω²` above 1 rad/s so nothing overflows (TR → 0 like
    /// `c / (m_T ω)`, or `k / (m_T ω²)` undamped). 1 at `ω = 0` and at
    /// `r = √2` for every `ζ`; `+∞` only at undamped resonance. For finite
    /// `omega ≥ 0`.
    pub fn transmissibility(&self, omega: f64) -> f64 {
        if self.undamped_resonance(omega) {
            return f64::INFINITY;
        }
        let (m, k, c) = (self.total_mass(), self.stiffness, self.damping);
        let (num, re, im) = if omega >= EXACT_D_BELOW {
            let w2 = omega * omega;
            (k / w2, k / w2 - m, c / omega)
        } else if omega > 1.0 {
            let w2 = omega * omega;
            (k / w2, self.dynamic_stiffness(omega) / w2, c / omega)
        } else {
            (k, self.dynamic_stiffness(omega), c * omega)
        };
        num.hypot(im) / re.hypot(im)
    }

    /// The amplitude of the force passed to the floor at drum speed `omega`
    /// (rad/s), `F_T = F0 · TR = m_c e ω² TR`, N: it grows like `ω²` below
    /// resonance and still like `c ω` (or tends to `m_c e k / m_T`, undamped)
    /// above it, so a rotating unbalance is not isolated by a high ratio
    /// alone. `+∞` only at undamped resonance (and where the force itself is
    /// beyond the largest double, `c ω > 1e308`).
    pub fn transmitted_force(&self, omega: f64) -> f64 {
        let (x, _) = self.steady_response(omega);
        if x == 0.0 {
            return 0.0;
        }
        x * self.stiffness.hypot(self.damping * omega)
    }

    /// Steady response to a drum turning at `omega` (rad/s): `(X, φ)`, the
    /// amplitude (m) and the lag of `Δy` behind the forcing (rad, 0..π).
    ///
    /// Finite for every finite `omega ≥ 0` except at undamped resonance
    /// ([`Params::undamped_resonance`]), where it is `(+∞, π/2)`. Above 1 rad/s
    /// the ratio is formed with numerator and denominator divided by `ω²`,
    /// `X = m_c e / |k/ω² − m_T + i c/ω|`, so that neither `ω²` nor the forcing
    /// overflows: at `ω → ∞` X tends to `m_c e / m_T` (the clothes stay put and
    /// the machine circles them) instead of becoming 0 or NaN.
    ///
    /// `D = k − m_T ω²` comes from [`Params::dynamic_stiffness`], exact to
    /// about 1e-16 of itself however close to resonance, so X and φ are
    /// accurate to a few ulps there too (in f64 `k − m_T ω²` cancels: X was
    /// 3.4e-8 off at r = 1 + 1e-9 and 12 % off at |r − 1| ≈ 1e-15).
    pub fn steady_response(&self, omega: f64) -> (f64, f64) {
        let (m, k, c) = (self.total_mass(), self.stiffness, self.damping);
        let unbalance = self.clothes_mass * self.eccentricity;
        // (numerator, Re D, Im D), all divided by ω² above 1 rad/s.
        let (force, re, im) = if omega >= EXACT_D_BELOW {
            (unbalance, k / (omega * omega) - m, c / omega)
        } else if omega > 1.0 {
            (unbalance, self.dynamic_stiffness(omega) / (omega * omega), c / omega)
        } else {
            (unbalance * omega * omega, self.dynamic_stiffness(omega), c * omega)
        };
        if self.undamped_resonance(omega) {
            // No forcing, no motion; otherwise the amplitude grows without bound.
            return (if force == 0.0 { 0.0 } else { f64::INFINITY }, std::f64::consts::FRAC_PI_2);
        }
        // No forcing, no motion, even where the dynamic stiffness vanishes.
        let x = if force == 0.0 { 0.0 } else { force / re.hypot(im) };
        (x, im.atan2(re))
    }

    /// The dynamic stiffness `D = k − m_T ω²`, N/m, evaluated with exact
    /// products (Dekker's two-product, see [`crate::spin::two_prod`]) and an
    /// exact difference, then rounded once: its error is about ½ ulp of `D`
    /// plus 3ε² k, however close to resonance.
    ///
    /// "Exact" is for the `f64` parameters as the simulation holds them:
    /// `m_T` is the rounded sum `m_w + m_d + m_c` ([`Params::total_mass`]),
    /// because that is the mass the integrator integrates, so resonance and
    /// `X` are those of the machine that is simulated. (With the three masses
    /// summed exactly instead, `m_T` would differ by up to ½ ulp, which moves
    /// `D` by up to ε k: a different machine by a part in 1e16.)
    /// For `omega` below 1e100 rad/s (above it, `k − m_T ω²` has no
    /// cancellation and the caller forms it scaled).
    pub fn dynamic_stiffness(&self, omega: f64) -> f64 {
        use crate::spin::{two_prod, two_sum};
        let (p1, e1) = two_prod(self.total_mass(), omega);
        let (p2, e2) = two_prod(p1, omega);
        let (d, err) = two_sum(self.stiffness, -p2);
        d + (err - (e2 + e1 * omega))
    }

    /// Whether a drum at `omega` (rad/s) drives this machine at undamped
    /// resonance: `c = 0` and the exactly evaluated `D = k − m_T ω²`
    /// ([`Params::dynamic_stiffness`]) is within 2 ulps of `k` of zero.
    ///
    /// That is as close as the inputs can resolve: adjacent `f64` drum speeds
    /// are 1–2 ulps apart relatively, so they step `D` by 1–2 ulps of `k`
    /// (`δD = −2 m_T ω δω`). The float nearest to `√(k/m_T)` has
    /// `|D| ≤ ε k`, and `ω_n = √(k/m_T)` computed in `f64` (within 0.75 ulp
    /// of the root) has `|D| ≤ 1.5 ε k`; both are resonance, and so is an
    /// exact root (`D = 0`, e.g. `m_T = 62.5 kg`, `k = 1e5 N/m`, `ω = 40`).
    /// Any other speed has a finite `X`, exact to a few ulps. There the
    /// steady amplitude is infinite and the motion grows like `t`.
    pub fn undamped_resonance(&self, omega: f64) -> bool {
        self.damping == 0.0
            && omega.is_finite()
            && omega < EXACT_D_BELOW
            && self.dynamic_stiffness(omega).abs() <= RESONANCE_ULPS * f64::EPSILON * self.stiffness
    }

    /// Initial conditions `(Δy(0), Δẏ(0))` that put the machine on its steady
    /// motion `X sin(ωt − φ)` at the target speed from `θ(0) = 0`, so a run at
    /// constant speed starts without a start-up transient: `(−X sin φ, X ω cos φ)`.
    ///
    /// # Errors
    /// [`SteadyStartError::UndampedResonance`] at undamped resonance, where no
    /// steady motion exists, and [`SteadyStartError::OutOfRange`] when the
    /// steady motion needs an initial displacement or velocity outside the
    /// ranges [`Params::set`] accepts (near undamped resonance, e.g. already
    /// at `r = 1 + 1e-6` undamped on the default machine: `Δẏ(0) = −3e4 m/s`).
    pub fn steady_start(&self) -> Result<(f64, f64), SteadyStartError> {
        let w = self.drum_speed;
        let (x, phi) = self.steady_response(w);
        if !x.is_finite() {
            return Err(SteadyStartError::UndampedResonance);
        }
        let (sin_phi, cos_phi) = crate::trig::sin_cos(phi);
        let start = (-x * sin_phi, x * w * cos_phi);
        for (param, value) in [(Param::InitialDisplacement, start.0), (Param::InitialVelocity, start.1)] {
            if !param.spec().contains(value) {
                return Err(SteadyStartError::OutOfRange { param, value, drum_speed: w, amplitude: x });
            }
        }
        Ok(start)
    }

    /// The quantities [`Derived`] lists, for the target drum speed `ω`.
    pub fn derived(&self) -> Derived {
        let (k, c, w) = (self.stiffness, self.damping, self.drum_speed);
        let (steady_amplitude, phase) = self.steady_response(w);
        Derived {
            total_mass: self.total_mass(),
            equilibrium: self.equilibrium(),
            natural_frequency: self.natural_frequency(),
            damping_ratio: self.damping_ratio(),
            frequency_ratio: w / self.natural_frequency(),
            forcing_amplitude: self.clothes_mass * self.eccentricity * w * w,
            steady_amplitude,
            phase,
            floor_force_amplitude: steady_amplitude * k.hypot(c * w),
            lift_off_speed: self.lift_off_speed(),
            damped_frequency: self.damped_frequency(),
            log_decrement: self.log_decrement(),
        }
    }

    /// The lowest drum speed, rad/s, at which the steady floor force
    /// `m_T g − F_T sin(ωt + …)` first reaches zero: the smallest `ω` with
    /// `F_T(ω) = m_c e ω² √(k² + c²ω²) / |k − m_T ω² + i c ω| = m_T g`.
    /// Below it a machine on its steady motion never leaves the floor; above
    /// it, it does once per turn of the drum (for `floorContact:
    /// "unilateral"`). `0` without gravity (any motion lifts the weightless
    /// machine), `+∞` with no unbalance (`m_c e = 0`) or when `F_T` never
    /// reaches the weight. It may exceed the largest `drumSpeed` accepted.
    ///
    /// With `x = ω²`, `F_T ≥ m_T g` is the cubic `a²x²(k² + c²x) −
    /// W²((k − m_T x)² + c²x) ≥ 0` (`a = m_c e`, `W = m_T g`), negative at
    /// `x = 0`; its first positive root is bracketed between the turning
    /// points and bisected to the last bit.
    pub fn lift_off_speed(&self) -> f64 {
        let (m, k, c) = (self.total_mass(), self.stiffness, self.damping);
        let (a, w) = (self.clothes_mass * self.eccentricity, m * self.gravity);
        if w == 0.0 {
            return 0.0;
        }
        if a == 0.0 {
            return f64::INFINITY;
        }
        // Scaled by 1/(W k)² so that nothing overflows: p(x) = A x³ + B x² + C x − 1.
        let (ak, wk) = (a / w, 1.0 / k);
        let big_a = (ak * c * wk) * (ak * c * wk);
        let big_b = ak * ak - (m * wk) * (m * wk);
        let big_c = (2.0 * m - c * c * wk) * wk;
        let p = |x: f64| ((big_a * x + big_b) * x + big_c) * x - 1.0;
        // Turning points of p in (0, ∞): roots of 3A x² + 2B x + C.
        let mut cuts = [f64::NAN; 2];
        if big_a == 0.0 {
            if big_b != 0.0 {
                cuts[0] = -big_c / (2.0 * big_b);
            }
        } else {
            let disc = big_b * big_b - 3.0 * big_a * big_c;
            if disc >= 0.0 {
                let q = -(big_b + big_b.signum() * disc.sqrt());
                cuts = [q / (3.0 * big_a), if q != 0.0 { big_c / q } else { 0.0 }];
            }
        }
        if cuts[1] < cuts[0] {
            cuts.swap(0, 1);
        }
        let mut edges = [0.0, f64::INFINITY, f64::INFINITY];
        let mut n = 1;
        for x in cuts {
            // (n < 3 always: the test, and the min below, only spare the
            // wasm its bounds checks.)
            if x > 0.0 && x.is_finite() && n < edges.len() {
                edges[n] = x;
                n += 1;
            }
        }
        let n = n.min(edges.len());
        let rises = big_a > 0.0 || (big_a == 0.0 && (big_b > 0.0 || (big_b == 0.0 && big_c > 0.0)));
        for i in 0..n {
            let lo = edges[i];
            let mut hi = if i + 1 < n { edges[i + 1] } else { f64::INFINITY };
            if hi.is_infinite() {
                if !rises {
                    return f64::INFINITY;
                }
                hi = lo.max(1e-300) * 2.0;
                while p(hi) < 0.0 {
                    hi *= 2.0;
                    if hi.is_infinite() {
                        return f64::INFINITY;
                    }
                }
            } else if p(hi) < 0.0 {
                continue;
            }
            let mut lo = lo;
            loop {
                let mid = 0.5 * (lo + hi);
                if !(mid > lo && mid < hi) {
                    break;
                }
                if p(mid) < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return hi.sqrt();
        }
        f64::INFINITY
    }
}

/// Why [`Params::steady_start`] has no initial conditions to offer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SteadyStartError {
    /// `c = 0` and the drum at the natural frequency: the motion grows
    /// without bound.
    UndampedResonance,
    /// The steady motion (amplitude `amplitude` m at `drum_speed` rad/s)
    /// would need `param = value`, outside its range.
    OutOfRange { param: Param, value: f64, drum_speed: f64, amplitude: f64 },
}

impl SteadyStartError {
    /// The message, with values written by `num` (see [`ParamError::message`]).
    pub fn message(&self, num: &dyn Fn(f64) -> String) -> String {
        match *self {
            SteadyStartError::UndampedResonance => {
                "no steady motion exists at undamped resonance (damping = 0 and drumSpeed = natural frequency)".into()
            }
            SteadyStartError::OutOfRange { param, value, drum_speed, amplitude } => format!(
                "no usable steady start: at drumSpeed = {} the steady amplitude is {} m, and starting on it \
                 needs {} = {}, which is out of range (it must be {}). The drum is too close to undamped \
                 resonance; add damping or move drumSpeed away from the natural frequency",
                num(drum_speed),
                num(amplitude),
                param.name(),
                num(value),
                param.spec().range
            ),
        }
    }
}

impl fmt::Display for SteadyStartError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&js_number))
    }
}

impl std::error::Error for SteadyStartError {}

/// Quantities that follow from the parameters (see the module docs for the
/// formulas). At undamped resonance (no damping and `r = 1` to within
/// rounding, [`Params::undamped_resonance`]) the two amplitudes are `+∞` and
/// `φ = π/2`; otherwise every field is finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derived {
    /// `m_T`, kg.
    pub total_mass: f64,
    /// `y_eq`, m.
    pub equilibrium: f64,
    /// `ω_n`, rad/s.
    pub natural_frequency: f64,
    /// `ζ`.
    pub damping_ratio: f64,
    /// `r = ω / ω_n`.
    pub frequency_ratio: f64,
    /// `F0 = m_c e ω²`, N.
    pub forcing_amplitude: f64,
    /// `X`, m.
    pub steady_amplitude: f64,
    /// `φ`, rad in `[0, π]`: how far `Δy` lags the forcing `F0 sin ωt`.
    pub phase: f64,
    /// `X √(k² + (c ω)²)`, N: amplitude of the floor force about `m_T g`.
    pub floor_force_amplitude: f64,
    /// [`Params::lift_off_speed`], rad/s (`+∞` if never).
    pub lift_off_speed: f64,
    /// `ω_d = ω_n √(1 − ζ²)`, rad/s: the frequency of the free vibration
    /// (0 when `ζ ≥ 1`: no oscillation).
    pub damped_frequency: f64,
    /// `δ = 2πζ / √(1 − ζ²)`: the logarithmic decrement, `ln(x_n / x_{n+1})`
    /// of successive peaks of the free vibration (`+∞` when `ζ ≥ 1`, where
    /// there is no second peak).
    pub log_decrement: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_give_the_documented_machine() {
        let p = Params::default();
        for s in &SPECS {
            assert!(s.contains(p.get(s.param)), "{} default out of range", s.name);
        }
        p.check_rates().unwrap();
        let d = p.derived();
        assert!((d.natural_frequency - 39.073).abs() < 1e-3, "{}", d.natural_frequency);
        assert!((d.damping_ratio - 0.1563).abs() < 1e-4, "{}", d.damping_ratio);
        assert!((d.equilibrium - (0.5 - 65.5 * 9.81 / 1e5)).abs() < 1e-15);
        // The default machine does not hop even at resonance.
        let mut at_resonance = p;
        at_resonance.set(Param::DrumSpeed, d.natural_frequency).unwrap();
        assert!(at_resonance.derived().floor_force_amplitude < d.total_mass * p.gravity);
    }

    #[test]
    fn out_of_range_message_names_key_value_and_range() {
        let mut p = Params::default();
        let err = p.set(Param::Stiffness, -5.0).unwrap_err();
        assert_eq!(err.to_string(), "stiffness = -5 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m");
        assert_eq!(p, Params::default());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(p.set(Param::Damping, bad).is_err());
        }
        let msg = p.set(Param::Gravity, f64::INFINITY).unwrap_err().to_string();
        assert!(msg.starts_with("gravity = Infinity is out of range"), "{msg}");
        assert!(p.set(Param::Damping, 0.0).is_ok());
        assert!(p.set(Param::ClothesMass, 0.0).is_err());
    }

    #[test]
    fn specs_are_in_the_order_of_the_enum() {
        // Param::spec indexes SPECS by the discriminant.
        for (i, s) in SPECS.iter().enumerate() {
            assert_eq!(s.param as usize, i, "{}", s.name);
            assert_eq!(s.param.spec().name, s.name);
        }
    }

    #[test]
    fn asked_keeps_each_key_once_with_its_last_value() {
        let mut asked = Asked::default();
        for (p, v) in [(Param::Stiffness, 1.0), (Param::Damping, 2.0), (Param::Stiffness, 3.0)] {
            asked.set(p, v);
        }
        assert_eq!(asked.as_slice(), [(Param::Stiffness, 3.0), (Param::Damping, 2.0)]);
        for s in &SPECS {
            asked.set(s.param, 9.0);
        }
        assert_eq!(asked.as_slice().len(), SPECS.len());
    }

    #[test]
    fn range_text_states_the_bounds_that_are_enforced() {
        for s in &SPECS {
            let parse = |t: &str| t.parse::<f64>().unwrap();
            let words: Vec<&str> = s.range.split_whitespace().collect();
            assert_eq!(words.len(), 6, "{}: {}", s.name, s.range);
            let lower = match words[0] {
                ">" => Lower::Above(parse(words[1])),
                "≥" => Lower::AtLeast(parse(words[1])),
                other => panic!("{}: {other}", s.name),
            };
            assert_eq!((lower, words[2], words[3]), (s.lower, "and", "≤"), "{}", s.name);
            assert_eq!((parse(words[4]), words[5]), (s.upper, s.unit), "{}", s.name);
        }
    }

    #[test]
    fn numbers_are_written_as_javascript_writes_them() {
        let cases = [
            (0.0, "0"),
            (-5.0, "-5"),
            (0.25, "0.25"),
            (1e21, "1e+21"),
            (6.360885409222937e152, "6.360885409222937e+152"),
            (1e-7, "1e-7"),
            (123456.0, "123456"),
            (f64::NEG_INFINITY, "-Infinity"),
        ];
        for (v, text) in cases {
            assert_eq!(js_number(v), text);
        }
    }

    #[test]
    fn misspelt_key_suggests_the_right_one() {
        let msg = Param::from_name("stifness").unwrap_err().to_string();
        assert!(msg.starts_with("unknown parameter \"stifness\" (did you mean \"stiffness\"?)"), "{msg}");
        assert!(msg.contains("washerMass"), "{msg}");
        assert_eq!(Param::from_name("drumSpeed"), Ok(Param::DrumSpeed));
    }

    #[test]
    fn every_param_round_trips_through_its_name() {
        for s in &SPECS {
            assert_eq!(Param::from_name(s.name), Ok(s.param));
            assert_eq!(s.param.name(), s.name);
        }
    }

    #[test]
    fn steady_amplitude_and_phase_at_resonance() {
        let mut p = Params::default();
        let wn = p.natural_frequency();
        p.set(Param::DrumSpeed, wn).unwrap();
        let d = p.derived();
        // At r = 1 the stiffness and inertia cancel: X = F0 / (c ω), φ = π/2.
        let expect = d.forcing_amplitude / (p.damping * wn);
        assert!((d.steady_amplitude - expect).abs() <= 1e-9 * expect);
        assert!((d.phase - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
    }

    #[test]
    fn steady_start_lies_on_the_steady_solution() {
        let p = Params::default();
        let (x0, v0) = p.steady_start().unwrap();
        let (x, phi) = p.steady_response(p.drum_speed);
        assert!((x0 - x * (-phi).sin()).abs() < 1e-18 && (v0 - x * p.drum_speed * phi.cos()).abs() < 1e-15);
        let mut undamped = p;
        undamped.set(Param::Damping, 0.0).unwrap();
        undamped.set(Param::WasherMass, 47.0).unwrap();
        undamped.set(Param::DrumSpeed, 40.0).unwrap();
        assert_eq!(undamped.steady_start(), Err(SteadyStartError::UndampedResonance));
    }

    /// The textbook form `X = (m_c e / m_T) r² / √((1 − r²)² + (2ζr)²)`,
    /// `tan φ = 2ζr / (1 − r²)`, written from `r` and `ζ` (valid where `r²`
    /// and `r⁴` do not overflow).
    fn textbook_response(p: &Params, omega: f64) -> (f64, f64) {
        let r = omega / p.natural_frequency();
        let zeta = p.damping_ratio();
        let u = p.clothes_mass * p.eccentricity / p.total_mass();
        let x = u * r * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
        (x, (2.0 * zeta * r).atan2(1.0 - r * r))
    }

    #[test]
    fn steady_amplitude_stays_finite_at_any_finite_speed() {
        // Up to ω = 1e60 the textbook form is exact to rounding; beyond that
        // the response is its limit m_c e / m_T, φ = π (k/ω² and c/ω vanish
        // against m_T), which both ω² and the forcing m_c e ω² overflow on the
        // way to (they did: X was 0 at ω = 1e154 and NaN at 1e200).
        let p = Params::default();
        let limit = p.clothes_mass * p.eccentricity / p.total_mass();
        let mut omega: f64 = 1e-300;
        while omega.is_finite() {
            let (x, phi) = p.steady_response(omega);
            assert!(
                x.is_finite() && x >= 0.0 && (0.0..=std::f64::consts::PI).contains(&phi),
                "ω = {omega:e}: {x}, {phi}"
            );
            let (want_x, want_phi) =
                if omega < 1e60 { textbook_response(&p, omega) } else { (limit, std::f64::consts::PI) };
            // 1e-13: a few dozen roundings in either form.
            assert!((x - want_x).abs() <= 1e-13 * want_x, "ω = {omega:e}: X = {x:e}, want {want_x:e}");
            assert!((phi - want_phi).abs() <= 1e-13, "ω = {omega:e}: φ = {phi}, want {want_phi}");
            omega *= 1.37;
        }
        for omega in [1e154, 1e200, f64::MAX] {
            let (x, phi) = p.steady_response(omega);
            assert!((x - limit).abs() <= 1e-15 * limit && phi == std::f64::consts::PI, "ω = {omega:e}: {x}, {phi}");
        }
    }

    #[test]
    fn undamped_resonance_is_infinite() {
        // ω = √(k/m_T) in f64: k − m_T ω² rounds to about −1e-11 N/m, not 0,
        // which used to give X = 1e13 m and φ = π.
        let mut p = Params::default();
        p.set(Param::Damping, 0.0).unwrap();
        p.set(Param::DrumSpeed, (1e5f64 / 65.5).sqrt()).unwrap();
        assert!(p.undamped_resonance(p.drum_speed));
        let d = p.derived();
        assert_eq!((d.steady_amplitude, d.phase), (f64::INFINITY, std::f64::consts::FRAC_PI_2));
        assert_eq!(d.floor_force_amplitude, f64::INFINITY);
        assert_eq!(p.steady_start(), Err(SteadyStartError::UndampedResonance));
        // A part in a million off resonance the undamped response is finite,
        // in phase below and in antiphase above, as the closed form says.
        for (r, phase) in [(1.0 - 1e-6, 0.0), (1.0 + 1e-6, std::f64::consts::PI)] {
            let omega = r * p.natural_frequency();
            assert!(!p.undamped_resonance(omega));
            let (x, phi) = p.steady_response(omega);
            let (want, _) = textbook_response(&p, omega);
            assert!((x - want).abs() <= 1e-8 * want && phi == phase, "r = {r}: X = {x:e}, φ = {phi}");
            let mut q = p;
            q.set(Param::DrumSpeed, omega).unwrap();
            assert!(matches!(q.steady_start(), Err(SteadyStartError::OutOfRange { .. })));
        }
        // Damped, r = 1 is finite: X = F0 / (c ω).
        p.set(Param::Damping, 1e-6).unwrap();
        assert!(p.derived().steady_amplitude.is_finite());
    }

    #[test]
    fn steady_amplitude_is_exact_near_undamped_resonance() {
        // The reviewer's cases (default masses, m_T = 65.5 kg, undamped):
        // with k − m_T ω² in f64, X was 3.4e-8 off at r = 1 + 1e-9, 4.4e-5 at
        // 1 ± 1e-12 and 12 % at |r − 1| ≈ 1e-15. Reference: D from exact
        // products by fused multiply-add (not the Dekker split under test).
        let mut p = Params::default();
        p.set(Param::Damping, 0.0).unwrap();
        let m = p.total_mass();
        let wn = (1e5f64 / 65.5).sqrt();
        for eps in [1e-6, 1e-9, 1e-12, -1e-12, 1e-14, 1e-15, -1e-15] {
            let w = wn * (1.0 + eps);
            let (p1, e1) = (m * w, m.mul_add(w, -(m * w)));
            let (p2, e2) = (p1 * w, p1.mul_add(w, -(p1 * w)));
            let d = (1e5 - p2) - (e2 + e1 * w);
            let want = 0.1 * w * w / d.abs();
            assert!(!p.undamped_resonance(w), "r − 1 = {eps:e}");
            let (x, phi) = p.steady_response(w);
            assert!((x - want).abs() <= 1e-14 * want, "r − 1 = {eps:e}: X = {x:e}, want {want:e}");
            assert_eq!(phi, if d > 0.0 { 0.0 } else { std::f64::consts::PI });
            assert!((p.dynamic_stiffness(w) - d).abs() <= 1e-15 * d.abs());
        }
        // Damped near resonance, φ near π/2 from the exact D as well.
        p.set(Param::Damping, 1e-9).unwrap();
        let w = wn * (1.0 + 1e-12);
        let (x, phi) = p.steady_response(w);
        let d = p.dynamic_stiffness(w);
        let want = 0.1 * w * w / d.hypot(1e-9 * w);
        assert!((x - want).abs() <= 1e-14 * want && (phi - (1e-9 * w).atan2(d)).abs() <= 1e-15);
    }

    #[test]
    fn the_computed_natural_frequency_is_always_resonance() {
        // ω_n = √(k/m_T) in f64 is within 0.75 ulp of the root, so the exact
        // |k − m_T ω_n²| ≤ 1.5 ulps of k, inside the 2-ulp test; checked
        // over masses and stiffnesses spread across their ranges.
        let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut uniform = || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut p = Params::default();
        p.set(Param::Damping, 0.0).unwrap();
        let mut worst: f64 = 0.0;
        for _ in 0..200_000 {
            p.washer_mass = 10f64.powf(-3.0 + 7.0 * uniform());
            p.drum_mass = 10f64.powf(-3.0 + 7.0 * uniform());
            p.clothes_mass = 10f64.powf(-3.0 + 6.0 * uniform());
            p.stiffness = 10f64.powf(-3.0 + 12.0 * uniform());
            let w = p.natural_frequency();
            worst = worst.max(p.dynamic_stiffness(w).abs() / (f64::EPSILON * p.stiffness));
            assert!(p.undamped_resonance(w), "{p:?}");
        }
        assert!(worst <= 1.5, "{worst} ulps");
    }

    #[test]
    fn steady_start_refuses_what_set_params_would() {
        // At r = 1 + 1e-6, undamped, the steady motion needs Δẏ(0) = −3e4
        // m/s, beyond the ±1e4 m/s initialVelocity accepts; steadyStart used
        // to return it anyway.
        let mut p = Params::default();
        p.set(Param::Damping, 0.0).unwrap();
        p.set(Param::DrumSpeed, p.natural_frequency() * (1.0 + 1e-6)).unwrap();
        let err = p.steady_start().unwrap_err();
        let SteadyStartError::OutOfRange { param, value, .. } = err else { panic!("{err:?}") };
        assert_eq!(param, Param::InitialVelocity);
        assert!((value + 29_826.97).abs() < 0.1, "{value}");
        let msg = err.to_string();
        assert!(msg.contains("initialVelocity = -29826.97"), "{msg}");
        assert!(msg.contains("it must be ≥ -1e4 and ≤ 1e4 m/s") && msg.contains("undamped resonance"), "{msg}");
        // Displacement: below resonance and undamped φ = 0, so Δy(0) = 0, but
        // a lag just off 0 or π with a huge X puts it out of range.
        p.set(Param::Damping, 1e-12).unwrap();
        p.set(Param::DrumSpeed, p.natural_frequency() * (1.0 + 1e-15)).unwrap();
        let err = p.steady_start().unwrap_err();
        assert!(matches!(err, SteadyStartError::OutOfRange { param: Param::InitialDisplacement, .. }), "{err:?}");
        // Whatever it returns, set accepts.
        for r in [0.5, 0.999, 1.0, 1.001, 3.0] {
            let mut q = Params::default();
            q.set(Param::DrumSpeed, r * q.natural_frequency()).unwrap();
            let (x0, v0) = q.steady_start().unwrap();
            q.set(Param::InitialDisplacement, x0).unwrap();
            q.set(Param::InitialVelocity, v0).unwrap();
        }
    }

    #[test]
    fn transmissibility_is_the_textbook_ratio_and_exact_near_resonance() {
        // TR = √(1 + (2ζr)²) / √((1 − r²)² + (2ζr)²) and F_T = m_c e ω² TR,
        // across r and ζ; 1 at r = 0 and r = √2; ∞ only at undamped resonance.
        let mut p = Params::default();
        let wn = p.natural_frequency();
        for c in [0.0, 80.0, 800.0, 8000.0] {
            p.set(Param::Damping, c).unwrap();
            let zeta = p.damping_ratio();
            for r in [0.0, 0.01, 0.3, 0.9, 1.1, 2.0_f64.sqrt(), 3.0, 50.0, 1e4] {
                let w = r * wn;
                let textbook =
                    (1.0 + (2.0 * zeta * r).powi(2)).sqrt() / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
                let tr = p.transmissibility(w);
                assert!((tr - textbook).abs() <= 1e-12 * textbook, "c = {c}, r = {r}: {tr} vs {textbook}");
                let f0 = p.clothes_mass * p.eccentricity * w * w;
                let ft = p.transmitted_force(w);
                assert!((ft - f0 * tr).abs() <= 1e-13 * f0 * tr, "c = {c}, r = {r}: F_T {ft} vs {}", f0 * tr);
                if r == 0.0 || r == 2.0_f64.sqrt() {
                    assert!((tr - 1.0).abs() <= 1e-15, "c = {c}, r = {r}: {tr}");
                }
            }
        }
        // Undamped, a part in 1e12 off resonance: exact D (the f64 1 − r²
        // would be 4e-5 off here), and ∞ at resonance itself.
        p.set(Param::Damping, 0.0).unwrap();
        let w = wn * (1.0 + 1e-12);
        let want = p.stiffness / p.dynamic_stiffness(w).abs();
        assert!((p.transmissibility(w) - want).abs() <= 1e-14 * want);
        assert_eq!((p.transmissibility(wn), p.transmitted_force(wn)), (f64::INFINITY, f64::INFINITY));
        // Far above, finite and falling like k / (m_T ω²); the force tends to m_c e k / m_T.
        let w = 1e150;
        assert!((p.transmissibility(w) * p.total_mass() * w * w / p.stiffness - 1.0).abs() < 1e-14);
        let limit = p.clothes_mass * p.eccentricity * p.stiffness / p.total_mass();
        assert!((p.transmitted_force(w) - limit).abs() <= 1e-14 * limit);
    }

    #[test]
    fn too_fast_combination_is_refused_with_the_numbers() {
        let mut p = Params::default();
        p.set(Param::Stiffness, 1e9).unwrap();
        p.set(Param::WasherMass, 1e-6).unwrap();
        p.set(Param::DrumMass, 1e-6).unwrap();
        p.set(Param::ClothesMass, 1e-6).unwrap();
        let msg = p.check_rates().unwrap_err().to_string();
        assert!(msg.contains("natural frequency") && msg.contains("≤ 1e5"), "{msg}");
    }
}
