//! Property-based tests: random parameter sets and call sequences, drawn
//! log-uniformly over the accepted ranges, each ending in no panic, a finite
//! state or a clear rejection, and agreement with the closed form.
//!
//! * Values: log-uniform over each parameter's range (ten decades below the
//!   upper bound where the range reaches down to 0, with 0 itself one draw in
//!   nine; both signs where the range has them). Sets whose combined rate
//!   exceeds the limit must be refused with the `TooFast` message.
//! * Agreement: the largest error over the samples of the phase-space state
//!   `(Δy, Δẏ/s)`, `s = max(ω_n, ω)`, relative to the largest size of that
//!   state: at most 1e-9 at constant speed against the closed form, 1e-7
//!   during a spin-up against the Duhamel integral, and 1e-11 between two
//!   ramps from rest of the same θ̈ (one towards a speed above resonance,
//!   one below). The spin-up bar against Duhamel stays at 1e-7: the default
//!   run's worst is 1.1e-12, but a longer one (scale 10, seed 7) found
//!   1.5e-9 at ζ ~ 4e6 with a 1e-9 s ramp, where the velocity is measured
//!   against max(ω_n, ω) ≪ c/m_T and the reference's own rounding grows
//!   with its panel count (halving them twice moved it by 1e-12 at the same
//!   machine with other steps); that case is not traced to either side.
//! * Work per case is capped (a few thousand substeps) so that the default
//!   run does its 1e5 cases in well under a minute on two cores; the capped
//!   steps still range over every step length down to 1e-6 s.
//!
//! Default: 60 000 constant-speed cases (a third of them started on the
//! steady motion), 10 000 spin-ups and 30 000 call
//! sequences, from a fixed seed, so failures reproduce. For a longer run set
//! `PROPERTY_CASES_SCALE` (a multiplier) and `PROPERTY_SEED` (any integer):
//! `PROPERTY_CASES_SCALE=10 PROPERTY_SEED=7 cargo test --test properties`.

// proptest is a native dev-dependency: `wasm-pack test` builds every test
// target for wasm32, where this one has nothing to do.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::strategy::BoxedStrategy;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::sync::atomic::{AtomicU64, Ordering};
use washing_machine_sim::model::{Lower, SPECS};
use washing_machine_sim::simulation::SAMPLE_FIELDS;
use washing_machine_sim::{exact, Param, ParamError, Params, Simulation, StepError};

fn scale_cases(base: u32) -> u32 {
    let scale: f64 = std::env::var("PROPERTY_CASES_SCALE").ok().and_then(|s| s.parse().ok()).unwrap_or(1.0);
    (f64::from(base) * scale).round().max(1.0) as u32
}

fn runner(cases: u32, salt: u64) -> TestRunner {
    let seed: u64 = std::env::var("PROPERTY_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x5eed);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    bytes[8..16].copy_from_slice(&salt.to_le_bytes());
    let config =
        Config { cases: scale_cases(cases), failure_persistence: None, max_shrink_iters: 2000, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes))
}

/// Log-uniform on `[lo, hi]`.
fn log_uniform(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    (lo.ln()..=hi.ln()).prop_map(move |l| l.exp().clamp(lo, hi)).boxed()
}

/// Decades below the upper bound drawn where a range reaches down to 0.
const DECADES: f64 = 10.0;

/// A value of one parameter, log-uniform over its range.
fn value(param: Param) -> BoxedStrategy<f64> {
    let spec = param.spec();
    let hi = spec.upper;
    match spec.lower {
        Lower::Above(0.0) => log_uniform(hi * 10f64.powf(-DECADES), hi),
        Lower::AtLeast(0.0) if param == Param::SpinUpTime => {
            prop_oneof![1 => Just(0.0), 8 => log_uniform(1e-12, hi)].boxed()
        }
        Lower::AtLeast(0.0) => prop_oneof![1 => Just(0.0), 8 => log_uniform(hi * 10f64.powf(-DECADES), hi)].boxed(),
        Lower::AtLeast(lo) if lo > 0.0 => log_uniform(lo, hi),
        Lower::AtLeast(lo) => {
            let magnitude = log_uniform(hi * 10f64.powf(-DECADES), -lo);
            prop_oneof![1 => Just(0.0), 8 => (magnitude, any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m })]
                .boxed()
        }
        Lower::Above(lo) => panic!("no strategy for > {lo}"),
    }
}

/// A whole parameter set, every value in range by construction.
fn params() -> impl Strategy<Value = Params> {
    let values: Vec<BoxedStrategy<f64>> = SPECS.iter().map(|s| value(s.param)).collect();
    values.prop_map(|v| {
        let mut p = Params::default();
        for (spec, &x) in SPECS.iter().zip(&v) {
            p.set(spec.param, x).expect("strategy stays in range");
        }
        p
    })
}

/// `Simulation::new`, or the check that a refusal is the documented one.
fn simulation(p: &Params) -> Result<Option<Simulation>, TestCaseError> {
    match Simulation::new(*p) {
        Ok(sim) => Ok(Some(sim)),
        Err(e @ ParamError::TooFast { .. }) => {
            let msg = e.to_string();
            prop_assert!(msg.contains("must be ≤ 1e5"), "{msg}");
            prop_assert!(p.check_rates().is_err());
            Ok(None)
        }
        Err(e) => Err(TestCaseError::fail(format!("unexpected refusal: {e}"))),
    }
}

/// Velocity scale of the phase-space error: `max(ω_n, ω)`.
fn velocity_scale(p: &Params) -> f64 {
    p.natural_frequency().max(p.drum_speed)
}

/// Every getter finite (the steady amplitude may be +∞ only at undamped
/// resonance).
fn check_finite(sim: &Simulation) -> Result<(), TestCaseError> {
    let values = [
        sim.time(),
        sim.displacement(),
        sim.velocity(),
        sim.position(),
        sim.drum_angle(),
        sim.drum_speed_now(),
        sim.forcing(),
        sim.floor_force(),
    ];
    prop_assert!(values.iter().all(|v| v.is_finite()), "non-finite getter: {values:?}");
    let d = sim.derived();
    let p = sim.params();
    let fields = [
        d.total_mass,
        d.equilibrium,
        d.natural_frequency,
        d.damping_ratio,
        d.frequency_ratio,
        d.forcing_amplitude,
        d.phase,
    ];
    prop_assert!(fields.iter().all(|v| v.is_finite()), "non-finite derived: {d:?}");
    if p.undamped_resonance(p.drum_speed) {
        prop_assert!(p.steady_start().is_err());
    } else {
        prop_assert!(d.steady_amplitude.is_finite() && d.floor_force_amplitude.is_finite(), "{d:?}");
    }
    Ok(())
}

/// Largest error over samples of `(Δy, Δẏ/s)` relative to the largest size
/// of the motion: of the state at the samples and at the start, and of the
/// steady motion `X sin(θ − φ)` the machine is driven towards (a run of a
/// few microseconds from rest has barely begun to move, and its round-off is
/// that of the motion it is building up).
struct Agreement {
    s: f64,
    worst_error: f64,
    largest: f64,
}

impl Agreement {
    fn new(s: f64, start: (f64, f64)) -> Agreement {
        Agreement { s, worst_error: 0.0, largest: start.0.hypot(start.1 / s) }
    }
    /// Counts the steady motion at drum speed `omega` (when finite) in the size.
    fn steady(&mut self, p: &Params, omega: f64) {
        let x = p.steady_response(omega).0;
        if x.is_finite() {
            self.largest = self.largest.max(x.hypot(x * omega / self.s));
        }
    }
    fn add(&mut self, got: (f64, f64), want: (f64, f64)) {
        self.worst_error = self.worst_error.max((got.0 - want.0).hypot((got.1 - want.1) / self.s));
        self.largest = self.largest.max(want.0.hypot(want.1 / self.s));
    }
    /// The error relative to the size, counting sizes below [`FLOOR`] as
    /// `FLOOR`: a motion that has decayed to 1e-280 m and below (it does, in
    /// a fraction of a second, at c/m_T ~ 1e5) is lost in the underflow of the
    /// products that propagate it, so only its absolute error is bounded.
    fn relative(&self) -> f64 {
        self.worst_error / self.largest.max(FLOOR)
    }
}

/// Smallest size the relative error is taken against, m (see
/// [`Agreement::relative`]).
const FLOOR: f64 = 1e-280;

/// Per test: cases that ran (were not refused as too fast) and the worst
/// relative error seen, printed at the end (`-- --nocapture`).
struct Tally {
    ran: AtomicU64,
    worst: AtomicU64,
}

impl Tally {
    const fn new() -> Tally {
        Tally { ran: AtomicU64::new(0), worst: AtomicU64::new(0) }
    }
    fn record(&self, err: f64) {
        self.ran.fetch_add(1, Ordering::Relaxed);
        // Non-negative floats order like their bits.
        self.worst.fetch_max(err.to_bits(), Ordering::Relaxed);
    }
    fn report(&self, name: &str) {
        let worst = f64::from_bits(self.worst.load(Ordering::Relaxed));
        println!("{name}: {} cases ran, worst relative error {worst:.2e}", self.ran.load(Ordering::Relaxed));
    }
}

/// Units of integrator work one case may spend (see `WORK_LIMIT`).
const CASE_WORK: f64 = 3e3;

/// A step of at most `dt` that keeps the case within its work budget.
fn capped(sim: &Simulation, dt: f64) -> f64 {
    dt.min(sim.max_step() * (CASE_WORK / washing_machine_sim::simulation::WORK_LIMIT) / 4.0)
}

#[test]
fn constant_speed_agrees_with_the_closed_form() {
    static TALLY: Tally = Tally::new();
    // One case in three starts on the steady motion (where it is in range),
    // which leaves no transient to hide an error behind.
    let strategy = (params(), proptest::collection::vec(log_uniform(1e-6, 10.0), 1..5), 0..3u8);
    let result = runner(60_000, 1).run(&strategy, |(mut p, steps, start)| {
        p.set(Param::SpinUpTime, 0.0).unwrap();
        if let (0, Ok((x0, v0))) = (start, p.steady_start()) {
            if p.set(Param::InitialDisplacement, x0).is_err() || p.set(Param::InitialVelocity, v0).is_err() {
                return Ok(());
            }
        }
        let Some(mut sim) = simulation(&p)? else { return Ok(()) };
        check_finite(&sim)?;
        let start = (p.initial_displacement, p.initial_velocity);
        let mut agreement = Agreement::new(velocity_scale(&p), start);
        agreement.steady(&p, p.drum_speed);
        for dt in steps {
            sim.step(capped(&sim, dt)).map_err(|e| TestCaseError::fail(e.to_string()))?;
            check_finite(&sim)?;
            agreement.add((sim.displacement(), sim.velocity()), exact::constant_speed(&p, sim.time()));
        }
        let err = agreement.relative();
        TALLY.record(err);
        prop_assert!(err <= 1e-9, "relative error {err:e} > 1e-9 at t = {}", sim.time());
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    TALLY.report("constant speed");
}

#[test]
fn spin_up_agrees_with_the_duhamel_integral() {
    static TALLY: Tally = Tally::new();
    let strategy = (params(), log_uniform(1e-12, 1e4), proptest::collection::vec(log_uniform(1e-6, 10.0), 1..4));
    let result = runner(10_000, 2).run(&strategy, |(mut p, spin_up, steps)| {
        p.set(Param::SpinUpTime, spin_up).unwrap();
        let Some(mut sim) = simulation(&p)? else { return Ok(()) };
        let rate = p.natural_frequency() + p.damping / p.total_mass() + p.drum_speed;
        // Panels of a tenth of a radian of the fastest motion, also of the
        // chirp's √θ̈, and a case short enough for a few thousand of them.
        let panel = 5e-4f64.min(0.1 / (rate + (p.drum_speed / spin_up).sqrt()));
        let mut span = 3000.0 * panel;
        let (mut times, mut got) = (Vec::new(), Vec::new());
        for dt in steps {
            let dt = capped(&sim, dt).min(span);
            if dt <= 0.0 {
                break;
            }
            span -= dt;
            sim.step(dt).map_err(|e| TestCaseError::fail(e.to_string()))?;
            check_finite(&sim)?;
            times.push(sim.time());
            got.push((sim.displacement(), sim.velocity()));
        }
        // The reference accurate in each regime: through the centre of mass
        // above resonance, the housing's own equation below (see `exact`).
        let want = if p.drum_speed > p.natural_frequency() {
            exact::spin_up_centre_of_mass(&p, &times, panel)
        } else {
            exact::spin_up(&p, &times, panel)
        };
        let mut agreement = Agreement::new(velocity_scale(&p), (p.initial_displacement, p.initial_velocity));
        for ((&g, &w), &t) in got.iter().zip(&want).zip(&times) {
            agreement.add(g, w);
            agreement.steady(&p, p.drum_speed * (t / spin_up).min(1.0));
        }
        let err = agreement.relative();
        TALLY.record(err);
        prop_assert!(err <= 1e-7, "relative error {err:e} > 1e-7 at t = {}", sim.time());
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    TALLY.report("spin-up");
}

#[test]
fn slow_spin_ups_do_not_depend_on_their_top_speed() {
    // A ramp from rest towards a speed above resonance, r_top = ω/ω_× drawn
    // log-uniformly from 1.5 to 1e4 and T_s from 1e-2 to 1e4 s, turns the
    // drum exactly as a ramp to ω 2^-k over T_s 2^-k does (θ̈ = ω/T_s is
    // bit-identical) until the shorter ramp ends. With k such that ω 2^-k
    // stays below half the crossover ω_× (the speed above which the centre
    // of mass is the frame), Δy and Δẏ must agree over that span to
    // round-off, whatever frame either run chooses on its way.
    use washing_machine_sim::integrator::Frame;
    static TALLY: Tally = Tally::new();
    let strategy = (
        params(),
        log_uniform(1.5, 1e4),
        log_uniform(1e-2, 1e4),
        proptest::collection::vec(log_uniform(1e-3, 2.0), 1..10),
    );
    let result = runner(3_000, 3).run(&strategy, |(mut p, r_top, spin_up, steps)| {
        // From rest, where the forced motion is all there is to see.
        p.set(Param::InitialDisplacement, 0.0).unwrap();
        p.set(Param::InitialVelocity, 0.0).unwrap();
        let crossover = Frame::crossover(p.natural_frequency(), p.damping / p.total_mass());
        let omega = r_top * crossover;
        let k = (omega / (0.5 * crossover)).log2().ceil().max(1.0) as i32;
        let scale = 0.5f64.powi(k);
        let mut below = p;
        for (q, key, v) in [(&mut p, Param::DrumSpeed, omega), (&mut below, Param::DrumSpeed, omega * scale)] {
            if q.set(key, v).is_err() {
                return Ok(());
            }
        }
        if p.set(Param::SpinUpTime, spin_up).is_err() || below.set(Param::SpinUpTime, spin_up * scale).is_err() {
            return Ok(());
        }
        let (Some(mut a), Some(mut b)) = (simulation(&p)?, simulation(&below)?) else { return Ok(()) };
        let mut agreement = Agreement::new(velocity_scale(&below), (p.initial_displacement, p.initial_velocity));
        let end = 0.999 * below.spin_up_time;
        for dt in steps {
            let dt = capped(&a, dt).min(capped(&b, dt)).min(end - a.time());
            if dt <= 0.0 {
                break;
            }
            a.step(dt).map_err(|e| TestCaseError::fail(e.to_string()))?;
            b.step(dt).map_err(|e| TestCaseError::fail(e.to_string()))?;
            agreement.add((a.displacement(), a.velocity()), (b.displacement(), b.velocity()));
        }
        let err = agreement.relative();
        TALLY.record(err);
        prop_assert!(err <= 1e-11, "the two runs differ by {err:e} at t = {}", a.time());
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    TALLY.report("slow spin-ups, above against below");
}

/// One call of a sequence.
#[derive(Clone, Debug)]
enum Call {
    Step(f64),
    Sampled { span: f64, interval: f64 },
    SetParams(Vec<(Param, f64)>),
    Reset,
}

/// Any value for a parameter: mostly in range, sometimes NaN, ±∞ or beyond
/// a bound, to be refused.
fn any_value(param: Param) -> BoxedStrategy<f64> {
    let spec = param.spec();
    prop_oneof![
        12 => value(param),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-1.0 - spec.upper),
        1 => Just(spec.upper * 2.0),
    ]
    .boxed()
}

fn change() -> impl Strategy<Value = (Param, f64)> {
    (0..SPECS.len()).prop_flat_map(|i| {
        let param = SPECS[i].param;
        any_value(param).prop_map(move |v| (param, v))
    })
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        4 => prop_oneof![4 => log_uniform(1e-6, 20.0), 1 => Just(0.0), 1 => Just(-1.0), 1 => Just(f64::NAN)].prop_map(Call::Step),
        2 => (log_uniform(1e-6, 20.0), log_uniform(1e-7, 1.0)).prop_map(|(span, interval)| Call::Sampled { span, interval }),
        3 => proptest::collection::vec(change(), 1..4).prop_map(Call::SetParams),
        1 => Just(Call::Reset),
    ]
}

/// Everything a caller can observe, bit for bit.
fn observe(sim: &Simulation) -> Vec<u64> {
    [sim.time(), sim.displacement(), sim.velocity(), sim.drum_angle(), sim.drum_speed_now()]
        .iter()
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn call_sequences_end_finite_or_refused_and_on_the_closed_form() {
    static TALLY: Tally = Tally::new();
    let strategy =
        (params(), proptest::collection::vec(call(), 1..8), proptest::collection::vec(log_uniform(1e-6, 1.0), 1..3));
    let result = runner(30_000, 3).run(&strategy, |(p, calls, tail)| {
        let Some(mut sim) = simulation(&p)? else { return Ok(()) };
        let mut out = vec![0.0; SAMPLE_FIELDS * 16];
        for call in calls {
            let before = (observe(&sim), *sim.params());
            let refused = match &call {
                Call::Step(dt) => {
                    let dt = if *dt > 0.0 && *dt <= 10.0 { capped(&sim, *dt) } else { *dt };
                    match sim.step(dt) {
                        Ok(()) => None,
                        Err(e) => {
                            let msg = e.to_string();
                            prop_assert!(msg.starts_with("dt = "), "{msg}");
                            let fine = matches!(e, StepError::OutOfRange { .. }) && !(dt > 0.0 && dt <= 10.0);
                            prop_assert!(fine || matches!(e, StepError::WouldOverflow { .. }), "{msg}");
                            Some(msg)
                        }
                    }
                }
                Call::Sampled { span, interval } => {
                    let max = sim.max_step();
                    // Spans past the work bound must be refused as such.
                    let span = if *span > max { *span } else { capped(&sim, *span) };
                    let until = sim.time() + span;
                    let first = (sim.time() / interval).ceil();
                    match sim.advance_sampled(until, *interval, first, &mut out) {
                        Ok(n) => {
                            prop_assert!(out[..n * SAMPLE_FIELDS].iter().enumerate().all(|(i, v)| v.is_finite()
                                || (i % SAMPLE_FIELDS == 5 && sim.params().undamped_resonance(out[i - 1]))));
                            None
                        }
                        Err(e) => {
                            let msg = e.to_string();
                            prop_assert!(msg.starts_with("until = ") || msg.starts_with("interval = "), "{msg}");
                            if span > max && span <= 10.0 {
                                prop_assert!(matches!(e, StepError::TooLong { .. }), "{msg}");
                            }
                            Some(msg)
                        }
                    }
                }
                Call::SetParams(changes) => match sim.set_params(changes) {
                    Ok(()) => None,
                    Err(e) => {
                        let msg = e.to_string();
                        // The message names a key that was given.
                        prop_assert!(
                            changes.iter().any(|(k, _)| msg.contains(k.name()))
                                || msg.starts_with("these parameters move faster"),
                            "{msg}"
                        );
                        Some(msg)
                    }
                },
                Call::Reset => {
                    sim.reset();
                    None
                }
            };
            if refused.is_some() {
                prop_assert_eq!(&before.0, &observe(&sim), "a refused call changed the state");
                prop_assert_eq!(before.1, *sim.params());
            }
            check_finite(&sim)?;
        }
        // From wherever the sequence left it, once the drum runs at constant
        // speed, the motion is the closed form started from that state.
        let p = *sim.params();
        if sim.drum_speed_now() == p.drum_speed {
            let (t0, theta0) = (sim.time(), sim.drum_angle());
            let start = (sim.displacement(), sim.velocity());
            let mut agreement = Agreement::new(velocity_scale(&p), start);
            agreement.steady(&p, p.drum_speed);
            for dt in tail {
                if sim.step(capped(&sim, dt)).is_err() {
                    return Ok(());
                }
                let tau = sim.time() - t0;
                agreement.add((sim.displacement(), sim.velocity()), exact::constant_speed_from(&p, theta0, start, tau));
            }
            let err = agreement.relative();
            TALLY.record(err);
            // The closed form restarts the phase at θ0: allow for the
            // rounding of θ that far out (a few ulps of it), besides the bar.
            let phase_ulps = 4.0 * f64::EPSILON * theta0.abs();
            prop_assert!(err <= 1e-9 + phase_ulps, "relative error {err:e} after the sequence, t0 = {t0}");
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    TALLY.report("call sequences (closed-form tail)");
}
