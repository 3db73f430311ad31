//! The JS API in a real headless browser (`wasm-pack test --headless --chrome`):
//! real JS values go in through the facade, real `Error`s come out.
#![cfg(target_arch = "wasm32")]

use js_sys::{Object, Reflect};
use washing_machine_sim::wasm::Simulation;
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const KEYS: [&str; 14] = [
    "washerMass",
    "drumMass",
    "clothesMass",
    "drumInertia",
    "eccentricity",
    "stiffness",
    "damping",
    "drumSpeed",
    "gravity",
    "freeLength",
    "spinUpTime",
    "runDownTime",
    "initialDisplacement",
    "initialVelocity",
];

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &(*k).into(), v).unwrap();
    }
    o.into()
}

fn num(v: f64) -> JsValue {
    JsValue::from_f64(v)
}

fn get(o: &JsValue, key: &str) -> f64 {
    Reflect::get(o, &key.into()).unwrap().as_f64().unwrap_or_else(|| panic!("{key} is not a number"))
}

fn floor_contact(p: &JsValue) -> String {
    Reflect::get(p, &"floorContact".into()).unwrap().as_string().expect("floorContact is a string")
}

fn keys_of(o: &JsValue) -> Vec<String> {
    let o: &Object = o.unchecked_ref();
    Object::keys(o).iter().map(|k| k.as_string().unwrap()).collect()
}

/// The message of a thrown JS `Error`.
fn message(err: JsValue) -> String {
    let e: js_sys::Error = err.dyn_into().expect("a JS Error");
    e.message().into()
}

/// Everything observable, bit for bit.
fn snapshot(sim: &Simulation) -> Vec<u64> {
    let mut v = vec![
        sim.time(),
        sim.displacement(),
        sim.velocity(),
        sim.position(),
        sim.drum_angle(),
        sim.drum_speed_now(),
        sim.floor_force(),
        sim.clearance(),
        sim.hop_count(),
        sim.last_impact_speed(),
        f64::from(u8::from(sim.in_contact())),
    ];
    let p = sim.params();
    v.extend(KEYS.iter().map(|k| get(&p, k)));
    v.push(if floor_contact(&p) == "unilateral" { 1.0 } else { 0.0 });
    v.into_iter().map(f64::to_bits).collect()
}

#[wasm_bindgen_test]
fn defaults_fill_every_key() {
    for arg in [JsValue::UNDEFINED, JsValue::NULL, Object::new().into()] {
        let sim = Simulation::new(arg).unwrap();
        let p = sim.params();
        let mut keys = KEYS.to_vec();
        keys.push("floorContact");
        assert_eq!(keys_of(&p), keys);
        assert_eq!(get(&p, "stiffness"), 1e5);
        assert_eq!(floor_contact(&p), "fixed");
        assert_eq!(sim.time(), 0.0);
    }
}

#[wasm_bindgen_test]
fn derived_has_the_documented_keys() {
    let sim = Simulation::new(obj(&[("drumSpeed", num(40.0)), ("washerMass", num(47.0))])).unwrap();
    let d = sim.derived();
    assert_eq!(
        keys_of(&d),
        [
            "totalMass",
            "equilibrium",
            "naturalFrequency",
            "dampingRatio",
            "frequencyRatio",
            "forcingAmplitude",
            "steadyAmplitude",
            "phase",
            "floorForceAmplitude",
            "liftOffSpeed",
            "dampedFrequency",
            "logDecrement"
        ]
    );
    assert_eq!(get(&d, "totalMass"), 62.5);
    assert_eq!(get(&d, "naturalFrequency"), 40.0);
    assert_eq!(get(&d, "frequencyRatio"), 1.0);
}

#[wasm_bindgen_test]
fn a_copy_is_the_same_machine_and_independent() {
    let mut sim = Simulation::new(obj(&[
        ("drumSpeed", num(55.0)),
        ("spinUpTime", num(3.0)),
        ("floorContact", JsValue::from_str("unilateral")),
        ("clothesMass", num(4.0)),
    ]))
    .unwrap();
    sim.step(num(1.3)).unwrap();
    let mut twin = sim.copy();
    assert_eq!(snapshot(&twin), snapshot(&sim));
    // Stepped alike, they stay bit-identical (the ramp and the floor state came along).
    sim.step(num(0.7)).unwrap();
    twin.step(num(0.7)).unwrap();
    assert_eq!(snapshot(&twin), snapshot(&sim));
    // Changing one leaves the other as it was.
    let before = snapshot(&sim);
    twin.set_params(obj(&[("damping", num(1600.0))])).unwrap();
    twin.step(num(0.5)).unwrap();
    assert_eq!(snapshot(&sim), before);
    assert_ne!(twin.displacement(), sim.displacement());
}

#[wasm_bindgen_test]
fn step_advances_time_by_exactly_dt() {
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    let mut t = 0.0;
    for dt in [1.0 / 60.0, 1.0 / 144.0, 0.05, 1.0] {
        sim.step(num(dt)).unwrap();
        t += dt;
        assert_eq!(sim.time(), t);
    }
    assert!(sim.displacement() != 0.0, "the machine should be shaking");
}

#[wasm_bindgen_test]
fn bad_values_throw_naming_key_value_and_range_and_change_nothing() {
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    sim.step(num(0.3)).unwrap();
    let before = snapshot(&sim);
    let cases: Vec<(&str, JsValue, &str)> = vec![
        ("washerMass", num(0.0), "washerMass = 0 is out of range: it must be > 0 and ≤ 1e4 kg"),
        ("drumMass", num(-3.0), "drumMass = -3 is out of range"),
        ("clothesMass", num(-1.0), "clothesMass = -1 is out of range"),
        ("stiffness", num(0.0), "stiffness = 0 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m"),
        ("damping", num(-0.5), "damping = -0.5 is out of range: it must be ≥ 0"),
        ("eccentricity", num(-0.1), "eccentricity = -0.1 is out of range"),
        ("spinUpTime", num(-2.0), "spinUpTime = -2 is out of range"),
        ("drumSpeed", num(f64::NAN), "drumSpeed = NaN is out of range"),
        ("gravity", num(f64::INFINITY), "gravity = Infinity is out of range"),
        ("freeLength", num(f64::NEG_INFINITY), "freeLength = -Infinity is out of range"),
        ("stiffness", "12".into(), "stiffness must be a number ≥ 1e-3 and ≤ 1e9 N/m, got the string \"12\""),
        ("damping", JsValue::TRUE, "damping must be a number ≥ 0 and ≤ 1e8 N·s/m, got the boolean true"),
        ("drumSpeed", JsValue::NULL, "got null"),
        ("eccentricity", JsValue::UNDEFINED, "got undefined"),
        ("clothesMass", Object::new().into(), "got an object"),
        ("stifness", num(1e5), "unknown parameter \"stifness\" (did you mean \"stiffness\"?)"),
    ];
    for (key, value, expect) in cases {
        let partial = obj(&[("damping", num(123.0)), (key, value)]);
        let err = message(sim.set_params(partial.clone()).unwrap_err());
        assert!(err.contains(expect), "setParams {key}: {err:?} lacks {expect:?}");
        assert_eq!(snapshot(&sim), before, "setParams {key} changed the simulation");
        let err = message(Simulation::new(partial).err().expect("constructor should throw"));
        assert!(err.contains(expect), "constructor {key}: {err:?}");
    }
    for bad in [JsValue::from_str("fast"), num(3.0), js_sys::Array::new().into()] {
        let err = message(sim.set_params(bad).unwrap_err());
        assert!(err.starts_with("params must be an object"), "{err}");
        assert_eq!(snapshot(&sim), before);
    }
}

#[wasm_bindgen_test]
fn bad_dt_throws_and_changes_nothing() {
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    sim.step(num(0.2)).unwrap();
    let before = snapshot(&sim);
    let cases: Vec<(JsValue, &str)> = vec![
        (num(0.0), "dt = 0 is out of range: it must be a number > 0 and ≤ 10 s"),
        (num(-0.01), "dt = -0.01 is out of range"),
        (num(f64::NAN), "dt = NaN is out of range"),
        (num(f64::INFINITY), "dt = Infinity is out of range"),
        (num(11.0), "dt = 11 is out of range"),
        ("0.016".into(), "got the string \"0.016\""),
        (JsValue::UNDEFINED, "got undefined"),
    ];
    for (dt, expect) in cases {
        let err = message(sim.step(dt).unwrap_err());
        assert!(err.contains(expect), "{err:?} lacks {expect:?}");
        assert_eq!(snapshot(&sim), before);
    }
}

#[wasm_bindgen_test]
fn absurd_combinations_are_refused_not_run() {
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    let before = snapshot(&sim);
    let tiny = num(1e-6);
    let err = message(
        sim.set_params(obj(&[
            ("washerMass", tiny.clone()),
            ("drumMass", tiny.clone()),
            ("clothesMass", tiny),
            ("stiffness", num(1e9)),
        ]))
        .unwrap_err(),
    );
    assert!(err.contains("natural frequency") && err.contains("≤ 1e5"), "{err}");
    assert_eq!(snapshot(&sim), before);
}

#[wasm_bindgen_test]
fn reset_replays_bit_for_bit() {
    let mut sim = Simulation::new(obj(&[("spinUpTime", num(2.0)), ("initialVelocity", num(0.01))])).unwrap();
    let mut first = Vec::new();
    for i in 0..300 {
        sim.step(num(0.004 + 0.001 * f64::from(i % 5))).unwrap();
        first.push(snapshot(&sim));
    }
    sim.reset();
    assert_eq!(sim.time(), 0.0);
    for i in 0..300 {
        sim.step(num(0.004 + 0.001 * f64::from(i % 5))).unwrap();
        assert_eq!(snapshot(&sim), first[i as usize], "step {i}");
    }
}

#[wasm_bindgen_test]
fn set_params_keeps_y_velocity_and_angle_continuous() {
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    sim.step(num(0.8)).unwrap();
    let (y, v, theta) = (sim.position(), sim.velocity(), sim.drum_angle());
    sim.set_params(obj(&[("stiffness", num(3e5)), ("gravity", num(1.62))])).unwrap();
    assert!((sim.position() - y).abs() <= 1e-15, "{} vs {y}", sim.position());
    assert_eq!(sim.velocity(), v);
    assert_eq!(sim.drum_angle(), theta);
    let eq = get(&sim.derived(), "equilibrium");
    assert!((sim.displacement() - (sim.position() - eq)).abs() <= 1e-15);
    assert_eq!(get(&sim.params(), "gravity"), 1.62);
    // An instant speed change is the limit of a short ramp, whose forcing
    // −m_c e θ̈ cos θ integrates to the impulse −m_c e Δω cos θ: y and θ stay
    // put, the velocity jumps by −(m_c e / m_T) Δω cos θ.
    let (omega, p) = (sim.drum_speed_now(), sim.params());
    let ratio = get(&p, "clothesMass") * get(&p, "eccentricity") / get(&sim.derived(), "totalMass");
    sim.set_params(obj(&[("drumSpeed", num(30.0))])).unwrap();
    assert!((sim.position() - y).abs() <= 1e-15);
    assert_eq!(sim.drum_angle(), theta);
    let jump = -ratio * (30.0 - omega) * theta.cos();
    assert!((sim.velocity() - (v + jump)).abs() <= 1e-12 * jump.abs(), "{} vs {}", sim.velocity(), v + jump);
}

#[wasm_bindgen_test]
fn floor_force_goes_negative_when_the_machine_would_hop() {
    // A big, far-out lump at 1400 rpm: F_floor's dynamic part exceeds the weight.
    let mut sim =
        Simulation::new(obj(&[("clothesMass", num(4.0)), ("eccentricity", num(0.25)), ("drumSpeed", num(146.6))]))
            .unwrap();
    let d = sim.derived();
    assert!(get(&d, "floorForceAmplitude") > get(&d, "totalMass") * 9.81);
    let mut lowest = f64::INFINITY;
    for _ in 0..600 {
        sim.step(num(1.0 / 60.0)).unwrap();
        lowest = lowest.min(sim.floor_force());
    }
    assert!(lowest < 0.0, "lowest floor force {lowest}");
}

#[wasm_bindgen_test]
fn memory_does_not_grow_over_a_million_steps() {
    let mut sim = Simulation::new(obj(&[("spinUpTime", num(1e4))])).unwrap();
    let dt = num(1.0 / 60.0);
    for _ in 0..1000 {
        sim.step(dt.clone()).unwrap();
    }
    let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
    let bytes = || memory.buffer().unchecked_into::<js_sys::ArrayBuffer>().byte_length();
    let before = bytes();
    for _ in 0..1_000_000 {
        sim.step(dt.clone()).unwrap();
    }
    assert_eq!(bytes(), before, "wasm memory grew while stepping");
    assert!(sim.displacement().is_finite());
}

#[wasm_bindgen(inline_js = r#"
export function hostile() {
  const { proxy: revoked, revoke } = Proxy.revocable({}, {});
  revoke();
  return [
    [new Proxy({ damping: 1 }, { ownKeys() { throw new Error("no keys"); } }), "params: listing its keys threw Error: no keys"],
    [new Proxy({ damping: 1 }, { getOwnPropertyDescriptor() { throw new Error("no"); } }), "params[\"damping\"]: reading its property descriptor threw Error: no"],
    [new Proxy({ damping: 1 }, { ownKeys: () => ["damping", "damping"] }), "params: listing its keys threw TypeError"],
    [revoked, "params must be an object of parameter values, got a revoked Proxy"],
    [{ damping: revoked }, "damping must be a number ≥ 0 and ≤ 1e8 N·s/m, got a revoked Proxy"],
    [{ get stiffness() { throw 42; } }, "params[\"stiffness\"]: reading its value threw 42"],
  ];
}
export function revoked() {
  const { proxy, revoke } = Proxy.revocable({}, {});
  revoke();
  return proxy;
}
"#)]
extern "C" {
    fn hostile() -> js_sys::Array;
    fn revoked() -> JsValue;
}

/// In each engine: objects that run code while being read (throwing Proxy
/// traps and getters, revoked Proxies) are refused with an Error naming the
/// key, the simulation is bit-identical, and it still steps.
#[wasm_bindgen_test]
fn hostile_params_objects_are_refused_in_this_engine() {
    let mut sim = Simulation::new(obj(&[("spinUpTime", num(3.0))])).unwrap();
    sim.step(num(0.4)).unwrap();
    let before = snapshot(&sim);
    for case in hostile().iter() {
        let case: js_sys::Array = case.unchecked_into();
        let (value, expect) = (case.get(0), case.get(1).as_string().unwrap());
        let err = message(sim.set_params(value.clone()).unwrap_err());
        assert!(err.starts_with(&expect), "setParams: {err:?} does not start with {expect:?}");
        assert_eq!(snapshot(&sim), before);
        let err = message(Simulation::new(value).err().expect("constructor should throw"));
        assert!(err.starts_with(&expect), "constructor: {err:?}");
    }
    for (what, call) in [
        ("dt", sim.step(revoked()).map(|_| ()).unwrap_err()),
        ("until", sim.advance_sampled(revoked(), num(0.01), num(0.0)).map(|_| ()).unwrap_err()),
        ("omega", sim.steady_amplitude_at("0x10".into()).map(|_| ()).unwrap_err()),
    ] {
        let err = message(call);
        assert!(err.starts_with(&format!("{what} must be a number")), "{err}");
    }
    assert_eq!(snapshot(&sim), before);
    sim.step(num(0.1)).unwrap();
    assert!(sim.displacement().is_finite());
}

/// The hop preset's machine with feet that only push.
fn hopping() -> Simulation {
    Simulation::new(obj(&[
        ("clothesMass", num(4.0)),
        ("eccentricity", num(0.25)),
        ("drumSpeed", num(146.6)),
        ("floorContact", "unilateral".into()),
    ]))
    .unwrap()
}

#[wasm_bindgen_test]
fn unilateral_feet_leave_the_floor_and_report_it() {
    let mut sim = hopping();
    assert_eq!(floor_contact(&sim.params()), "unilateral");
    let lift = get(&sim.derived(), "liftOffSpeed");
    assert!(lift > 0.0 && lift < 146.6, "{lift}");
    assert!(sim.in_contact() && sim.clearance() == 0.0 && sim.hop_count() == 0.0);
    assert_eq!(sim.last_impact_speed(), 0.0);
    let (mut highest, mut flying) = (0.0f64, 0);
    for _ in 0..240 {
        sim.step(num(1.0 / 240.0)).unwrap();
        assert!(sim.floor_force() >= 0.0, "{}", sim.floor_force());
        highest = highest.max(sim.clearance());
        if !sim.in_contact() {
            flying += 1;
            assert_eq!(sim.floor_force(), 0.0);
        }
    }
    assert!(highest > 0.005 && flying > 50, "clearance {highest}, {flying} frames in flight");
    // From rest the first hops are tall (24 cm): 3 in the first second.
    assert!(sim.hop_count() >= 2.0 && sim.last_impact_speed() > 1.0, "{} hops", sim.hop_count());
    // Back to the fixed floor mid-run: the state carries on, the force can pull.
    let y = sim.position();
    sim.set_params(obj(&[("floorContact", "fixed".into())])).unwrap();
    assert_eq!(floor_contact(&sim.params()), "fixed");
    assert_eq!(sim.position(), y);
    assert!(sim.in_contact() && sim.clearance() == 0.0);
    sim.reset();
    assert_eq!((sim.hop_count(), sim.last_impact_speed()), (0.0, 0.0));
}

#[wasm_bindgen_test]
fn bad_floor_contact_is_refused_naming_the_value_and_the_choices() {
    let mut sim = hopping();
    sim.step(num(0.3)).unwrap();
    let before = snapshot(&sim);
    let string_object = boxed_string();
    let cases: Vec<(JsValue, &str)> = vec![
        ("glued".into(), "the string \"glued\""),
        ("Unilateral".into(), "the string \"Unilateral\""),
        ("".into(), "the string \"\""),
        (num(1.0), "the number 1"),
        (num(f64::NAN), "the number NaN"),
        (JsValue::TRUE, "the boolean true"),
        (JsValue::NULL, "null"),
        (JsValue::UNDEFINED, "undefined"),
        (Object::new().into(), "an object"),
        (js_sys::Array::new().into(), "an array"),
        (revoked(), "a revoked Proxy"),
        (string_object, "an object"),
    ];
    for (value, got) in cases {
        let want = format!("floorContact must be \"fixed\" or \"unilateral\", got {got}");
        // Alone and with a valid change next to it: all or nothing.
        for partial in
            [obj(&[("floorContact", value.clone())]), obj(&[("damping", num(5.0)), ("floorContact", value.clone())])]
        {
            let err = message(sim.set_params(partial.clone()).unwrap_err());
            assert_eq!(err, want);
            assert_eq!(snapshot(&sim), before, "setParams changed the simulation");
            let err = message(Simulation::new(partial).err().expect("constructor should throw"));
            assert_eq!(err, want);
        }
    }
    sim.step(num(0.1)).unwrap();
    assert!(sim.displacement().is_finite());
}

#[wasm_bindgen(inline_js = r#"
export function boxedString() {
  return new String("unilateral");
}
export function hostileFloor() {
  return [
    [{ get floorContact() { throw new Error("nope"); } }, "params[\"floorContact\"]: reading its value threw Error: nope"],
    [{ floorContact: { toString() { return "unilateral"; } } }, "floorContact must be \"fixed\" or \"unilateral\", got an object"],
    [new Proxy({ floorContact: "unilateral" }, { get() { throw new RangeError("trap"); } }), "params[\"floorContact\"]: reading its value threw RangeError: trap"],
  ];
}
"#)]
extern "C" {
    #[wasm_bindgen(js_name = hostileFloor)]
    fn hostile_floor() -> js_sys::Array;
    /// `new String("unilateral")`: an object, not a string.
    #[wasm_bindgen(js_name = boxedString)]
    fn boxed_string() -> JsValue;
}

#[wasm_bindgen_test]
fn hostile_floor_contact_values_are_refused() {
    let mut sim = hopping();
    sim.step(num(0.2)).unwrap();
    let before = snapshot(&sim);
    for case in hostile_floor().iter() {
        let case: js_sys::Array = case.unchecked_into();
        let (value, expect) = (case.get(0), case.get(1).as_string().unwrap());
        let err = message(sim.set_params(value.clone()).unwrap_err());
        assert!(err.starts_with(&expect), "setParams: {err:?} does not start with {expect:?}");
        assert_eq!(snapshot(&sim), before);
    }
    sim.step(num(0.1)).unwrap();
}

/// The energy API (issue 11): getters and the one-crossing record agree, the
/// steady cycle balances, stopDrum runs the drum down, the transmissibility
/// is the closed form, and bad arguments throw naming themselves while the
/// simulation stays bit-identical.
#[wasm_bindgen_test]
fn energy_run_down_and_transmissibility() {
    let mut sim = Simulation::new(obj(&[("washerMass", num(47.0)), ("drumSpeed", num(108.0))])).unwrap();
    let start = sim.steady_start().unwrap();
    sim.set_params(start).unwrap();
    sim.reset();
    let e0 = sim.vibration_energy();
    let period = std::f64::consts::TAU / 108.0;
    for _ in 0..5 {
        sim.step(num(period / 5.0)).unwrap();
    }
    let ptr = sim.energy_record();
    let record: Vec<f64> = (0..9).map(|i| unsafe { *ptr.add(i) }).collect();
    let getters = [
        sim.kinetic_energy(),
        sim.potential_energy(),
        sim.vibration_energy(),
        sim.motor_work(),
        sim.damping_loss(),
        sim.parameter_work(),
        sim.motor_power(),
        sim.damping_power(),
    ];
    assert_eq!(record[..8], getters);
    let d = sim.derived();
    let (c, x) = (get(&sim.params(), "damping"), get(&d, "steadyAmplitude"));
    let cycle = std::f64::consts::PI * c * 108.0 * x * x;
    assert!((sim.motor_work() - cycle).abs() <= 1e-9 * cycle, "W = {}, π c ω X² = {cycle}", sim.motor_work());
    assert!((sim.damping_loss() - cycle).abs() <= 1e-9 * cycle, "D = {}", sim.damping_loss());
    // Transmissibility: the closed form at r = 2.7, 1 at r = √2.
    let (wn, zeta) = (get(&d, "naturalFrequency"), get(&d, "dampingRatio"));
    let r: f64 = 2.7;
    let want = (1.0 + (2.0 * zeta * r).powi(2)).sqrt() / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
    let tr = sim.transmissibility_at(num(r * wn)).unwrap();
    assert!((tr - want).abs() <= 1e-12 * want, "{tr} vs {want}");
    assert!((sim.transmissibility_at(num(2f64.sqrt() * wn)).unwrap() - 1.0).abs() < 1e-15);
    let f0 = 0.1 * (r * wn).powi(2);
    assert!((sim.transmitted_force_at(num(r * wn)).unwrap() - f0 * tr).abs() <= 1e-12 * f0 * tr);
    // Hostile and out-of-range arguments: refused, nothing changes.
    let before = snapshot(&sim);
    for (value, expect) in [
        ("0x10".into(), "omega must be a number ≥ 0 and finite (rad/s), got the string \"0x10\""),
        (revoked(), "omega must be a number"),
        (num(-1.0), "omega = -1 is out of range: it must be ≥ 0 and finite (rad/s)"),
        (num(f64::INFINITY), "omega = Infinity is out of range"),
    ] {
        let err = message(sim.transmissibility_at(value.clone()).unwrap_err());
        assert!(err.starts_with(expect), "{err}");
        let err = message(sim.transmitted_force_at(value).unwrap_err());
        assert!(err.starts_with(expect), "{err}");
    }
    let err = message(sim.set_params(obj(&[("runDownTime", num(-1.0))])).unwrap_err());
    assert_eq!(err, "runDownTime = -1 is out of range: it must be ≥ 0 and ≤ 1e4 s");
    assert_eq!(snapshot(&sim), before);
    // Stop over 2 s: the drum slows linearly and stops; the target is 0.
    sim.set_params(obj(&[("runDownTime", num(2.0))])).unwrap();
    sim.stop_drum().unwrap();
    assert_eq!(get(&sim.params(), "drumSpeed"), 0.0);
    sim.step(num(1.0)).unwrap();
    assert!((sim.drum_speed_now() - 54.0).abs() < 1e-12, "{}", sim.drum_speed_now());
    sim.step(num(1.5)).unwrap();
    assert_eq!(sim.drum_speed_now(), 0.0);
    let residual = (sim.vibration_energy() - e0) - (sim.motor_work() - sim.damping_loss() + sim.parameter_work());
    assert!(residual.abs() <= 1e-12 * sim.damping_loss(), "balance off by {residual:e} J");
    sim.reset();
    assert_eq!((sim.motor_work(), sim.damping_loss(), sim.parameter_work()), (0.0, 0.0, 0.0));
}
