//! The integrator against closed-form solutions, in every regime the widget
//! shows, at the frame steps a browser produces.
//!
//! Metric: the largest |Δy error| over 12 s divided by the largest |Δy|.
//! Bars: 1e-9 at constant speed (the first issue's figure), 1e-11 during
//! spin-up (issue 23: the frame follows the drum's present speed, and the
//! references' drum angle is exact, so the errors seen are ≤ 1.1e-12). Both
//! are far above round-off, so a failure means a real loss of accuracy, not
//! noise.

use washing_machine_sim::exact;
use washing_machine_sim::{Param, Params, Simulation};

const DURATION: f64 = 12.0;

/// The regimes, as (name, frequency ratio r, damping ratio ζ). `m_T = 62.5 kg`
/// and `k = 1e5 N/m` give ω_n = 40 rad/s exactly.
const REGIMES: [(&str, f64, f64); 7] = [
    ("resonance", 1.0, 0.05),
    ("far above", 3.0, 0.05),
    ("far below", 0.3, 0.05),
    ("beats, near-zero damping", 0.9, 1e-4),
    ("undamped resonance", 1.0, 0.0),
    ("critically damped", 1.5, 1.0),
    ("overdamped", 0.7, 3.0),
];

fn machine(r: f64, zeta: f64) -> Params {
    let mut p = Params::default();
    p.set(Param::WasherMass, 47.0).unwrap();
    let (m, k) = (p.total_mass(), p.stiffness);
    let wn = (k / m).sqrt();
    assert_eq!(wn, 40.0);
    p.set(Param::Damping, zeta * 2.0 * (k * m).sqrt()).unwrap();
    p.set(Param::DrumSpeed, r * wn).unwrap();
    p
}

/// Frame-step schedules: 60 Hz, 144 Hz, and irregular 1–50 ms.
fn schedules() -> Vec<(&'static str, Vec<f64>)> {
    let regular = |hz: f64| vec![1.0 / hz; (DURATION * hz).round() as usize];
    // A fixed linear congruential sequence: irregular but reproducible.
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    let mut irregular = Vec::new();
    let mut t = 0.0;
    while t < DURATION {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
        let dt = 0.001 + 0.049 * u;
        irregular.push(dt);
        t += dt;
    }
    vec![("60 Hz", regular(60.0)), ("144 Hz", regular(144.0)), ("irregular 1-50 ms", irregular)]
}

/// Runs `p` through `steps`, returning the times and displacements seen.
fn run(p: Params, steps: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut sim = Simulation::new(p).unwrap();
    let (mut times, mut disp) = (Vec::new(), Vec::new());
    for &dt in steps {
        sim.step(dt).unwrap();
        times.push(sim.time());
        disp.push(sim.displacement());
    }
    (times, disp)
}

/// Like [`run`], also returning the velocities.
fn run_with_velocity(p: Params, steps: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut sim = Simulation::new(p).unwrap();
    let (mut times, mut disp, mut vel) = (Vec::new(), Vec::new(), Vec::new());
    for &dt in steps {
        sim.step(dt).unwrap();
        times.push(sim.time());
        disp.push(sim.displacement());
        vel.push(sim.velocity());
    }
    (times, disp, vel)
}

fn relative_error(got: &[f64], want: &[f64]) -> f64 {
    max_error(got, want) / largest(want)
}

fn max_error(got: &[f64], want: &[f64]) -> f64 {
    got.iter().zip(want).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
}

fn largest(v: &[f64]) -> f64 {
    v.iter().map(|v| v.abs()).fold(0.0, f64::max)
}

/// The velocity metric: max |Δẏ error| over the larger of max |Δẏ| and
/// `ω_n` max |Δy|. A displacement known to a relative ε (one rounding of
/// the state) leaves a free oscillation of velocity `ω_n ε X`, so velocity
/// errors are measured against that scale where the velocity itself is
/// smaller (below resonance, `ω X < ω_n X`): there max |Δẏ| alone is
/// ill-conditioned by `1/r` (see `velocity_bar_at_tiny_frequency_ratios`).
fn velocity_error(p: &Params, got_v: &[f64], want_v: &[f64], want: &[f64]) -> f64 {
    max_error(got_v, want_v) / largest(want_v).max(p.natural_frequency() * largest(want))
}

fn with_initial_conditions(mut p: Params) -> Params {
    // A transient on top of the forced motion, so that both are checked.
    p.set(Param::InitialDisplacement, 0.004).unwrap();
    p.set(Param::InitialVelocity, -0.1).unwrap();
    p
}

#[test]
fn constant_speed_matches_closed_form_in_every_regime() {
    let mut report = Vec::new();
    for (name, r, zeta) in REGIMES {
        let p = with_initial_conditions(machine(r, zeta));
        for (sched, steps) in schedules() {
            let (times, got, got_v) = run_with_velocity(p, &steps);
            let (want, want_v): (Vec<f64>, Vec<f64>) = times.iter().map(|&t| exact::constant_speed(&p, t)).unzip();
            let err = relative_error(&got, &want);
            let err_v = velocity_error(&p, &got_v, &want_v, &want);
            report.push(format!("{name:26} {sched:18} {err:.2e}  (velocity {err_v:.2e})"));
            assert!(
                err <= 1e-9 && err_v <= 1e-9,
                "{name}, {sched}: relative errors {err:e}, {err_v:e} > 1e-9\n{}",
                report.join("\n")
            );
        }
    }
    println!("constant speed, max |error| / max |Δy|:\n{}", report.join("\n"));
}

/// Duhamel panels: short enough that the 5-point rule is exact to round-off.
const PANEL: f64 = 5e-4;

#[test]
fn duhamel_reference_has_converged() {
    // Halving the panels must not move the reference: its own error is then
    // far below the 1e-11 bar it is used to check.
    let mut p = machine(3.0, 0.05);
    p.set(Param::SpinUpTime, 6.0).unwrap();
    let times: Vec<f64> = (1..=120).map(|i| f64::from(i) * 0.1).collect();
    let coarse: Vec<f64> = exact::spin_up(&p, &times, PANEL).iter().map(|s| s.0).collect();
    let fine: Vec<f64> = exact::spin_up(&p, &times, PANEL / 2.0).iter().map(|s| s.0).collect();
    let err = relative_error(&coarse, &fine);
    assert!(err < 1e-11, "reference moved by {err:e} when panels were halved");
}

#[test]
fn spin_up_matches_duhamel_reference_in_every_regime() {
    let mut report = Vec::new();
    for (name, r, zeta) in REGIMES {
        let mut p = machine(r, zeta);
        // Ramp for half the run, so the end of the ramp and the constant-speed
        // tail after it are both inside the 12 s.
        p.set(Param::SpinUpTime, 6.0).unwrap();
        let p = with_initial_conditions(p);
        for (sched, steps) in schedules() {
            let (times, got) = run(p, &steps);
            let want: Vec<f64> = exact::spin_up(&p, &times, PANEL).iter().map(|s| s.0).collect();
            let err = relative_error(&got, &want);
            report.push(format!("{name:26} {sched:18} {err:.2e}"));
            assert!(err <= 1e-11, "{name}, {sched}: relative error {err:e} > 1e-11\n{}", report.join("\n"));
        }
    }
    println!("spin-up, max |error| / max |Δy|:\n{}", report.join("\n"));
}

#[test]
fn spin_up_agrees_with_a_fine_rk4() {
    // An independent check of the reference and integrator together: classical
    // RK4 at 10 µs (ρh ≈ 2e-3, global error ~1e-10 here) on the same spin-up
    // through resonance.
    use washing_machine_sim::{
        rk4,
        simulation::coefficients,
        spin::{Angle, Spin},
    };
    let mut p = machine(2.0, 0.05);
    p.set(Param::SpinUpTime, 4.0).unwrap();
    let k = coefficients(&p);
    let spin = Spin::start(p.drum_speed, p.spin_up_time);
    let (mut s, mut rk_disp) = ([0.0, 0.0], Vec::new());
    let h = 1e-5;
    // Two legs, so that a step boundary falls exactly on the end of the ramp
    // where θ̈ jumps, and the first leg's last stage sees the ramp's side of
    // the jump (a ramp to 2ω over 8 s is the same motion up to t = 4 s).
    // Otherwise RK4 drops to first order there.
    let ramp = Spin::new(0.0, Angle::new(0.0), 0.0, 2.0 * p.drum_speed, 8.0);
    for (start, spin) in [(0.0, ramp), (4.0, spin)] {
        for i in 0..200_000u32 {
            rk4::step(&k, &spin, start + 2.0 * f64::from(i) * h, &mut s, h);
            rk4::step(&k, &spin, start + (2.0 * f64::from(i) + 1.0) * h, &mut s, h);
            if (i + 1) % 50 == 0 {
                rk_disp.push(s[0]);
            }
        }
    }
    let (_, got) = run(p, &vec![1e-3; 8000]);
    let err = relative_error(&got, &rk_disp);
    assert!(err < 1e-10, "integrator and fine RK4 differ by {err:e}");
}

#[test]
fn steady_motion_far_above_resonance_stays_accurate() {
    // Starting on the steady motion leaves no transient to inflate max |Δy|,
    // so any slip between the clock and the drum angle would show here.
    // Higher ratios, to the top of the range: see
    // `constant_speed_keeps_the_bar_at_every_frequency_ratio`.
    for r in [3.0, 20.0] {
        let mut p = machine(r, 0.05);
        let (x0, v0) = p.steady_start().unwrap();
        p.set(Param::InitialDisplacement, x0).unwrap();
        p.set(Param::InitialVelocity, v0).unwrap();
        for (sched, steps) in schedules() {
            let (times, got) = run(p, &steps);
            let want: Vec<f64> = times.iter().map(|&t| exact::constant_speed(&p, t).0).collect();
            let err = relative_error(&got, &want);
            println!("steady start, r = {r:5}, {sched:18} {err:.2e}");
            assert!(err <= 1e-9, "r = {r}, {sched}: relative error {err:e} > 1e-9");
        }
    }
}

#[test]
fn a_day_of_motion_keeps_its_phase() {
    // Step one simulated day at 60 Hz, then compare the next 12 s with the
    // closed form: the error may not grow with the length of the run.
    let mut p = machine(2.7, 0.05);
    let (x0, v0) = p.steady_start().unwrap();
    p.set(Param::InitialDisplacement, x0).unwrap();
    p.set(Param::InitialVelocity, v0).unwrap();
    let mut sim = Simulation::new(p).unwrap();
    for _ in 0..(86_400 * 60) {
        sim.step(1.0 / 60.0).unwrap();
    }
    let (mut got, mut want) = (Vec::new(), Vec::new());
    for _ in 0..720 {
        sim.step(1.0 / 60.0).unwrap();
        got.push(sim.displacement());
        want.push(exact::constant_speed(&p, sim.time()).0);
    }
    let err = relative_error(&got, &want);
    println!("12 s after one simulated day at 60 Hz: {err:.2e}");
    // At t ≈ 9e4 s one f64 holds ωt ≈ 9e6 rad only to ½ ulp ≈ 1e-9 rad; the
    // drum angle and the closed form's phase are double-doubles, so the error
    // is round-off of the motion itself (it was 9.0e-10 with one f64).
    assert!(err <= 1e-12, "after a day: relative error {err:e} > 1e-12");
}

#[test]
fn hours_at_high_speed_keep_the_phase() {
    // At ω = 1e4 rad/s the drum angle after an hour is 3.6e7 rad, which one
    // f64 holds to ½ ulp ≈ 3.7e-9 rad; sin θ from it put that error into
    // Δy = z − u sin θ (2.96e-9 of X after 1 h, 6.3e-9 after 3 h at r = 3).
    // Now the angle is a double-double, and the closed form's phase is too.
    // Big steps (10 s) for the hours, then 12 s at 60 Hz compared.
    // Undamped too, where nothing decays: the rounding of ω·i·h within a
    // step (7e-12 rad per substep) used to add up to 2.6e-9 of X in an hour.
    for (r, zeta, hours) in [(3.0, 0.05, 2.0), (20.0, 0.05, 1.0), (3.0, 0.0, 1.0)] {
        let p = on_steady_motion(machine_at(1e4, r, zeta));
        let mut sim = Simulation::new(p).unwrap();
        for _ in 0..(360.0 * hours) as usize {
            sim.step(10.0).unwrap();
        }
        let (mut got, mut want) = (Vec::new(), Vec::new());
        for _ in 0..720 {
            sim.step(1.0 / 60.0).unwrap();
            got.push(sim.displacement());
            want.push(exact::constant_speed(&p, sim.time()).0);
        }
        let err = relative_error(&got, &want);
        println!("r = {r}, ζ = {zeta}, 12 s after {hours} h at 1e4 rad/s in 10 s steps: {err:.2e}");
        assert!(err <= 1e-10, "r = {r}, ζ = {zeta}, after {hours} h: relative error {err:e} > 1e-10");
    }
}

#[test]
fn velocity_bar_at_tiny_frequency_ratios() {
    // k = 1e9 N/m on 1 kg (ω_n = 3.2e4 rad/s), undamped, drum at 1e-6 rad/s
    // (r = 3.2e-11), on the steady motion: Δy = X sin ωt, Δẏ = X ω cos ωt.
    // The reviewer saw 4.4e-9 relative to max |Δẏ|. That metric is
    // ill-conditioned as r → 0: Δy held to one rounding of the steady
    // amplitude (ε X) leaves a free oscillation of velocity ω_n ε X =
    // (ε/r) ω X, and the closed form itself moves by that much (7e-6 here,
    // 1600 times the simulation's error). Against ω_n max |Δy| the error is
    // 2.8e-14: the round-off of 1.6e5 undamped substeps (√n ε ≈ 9e-14), with
    // Δy itself to 2.7e-14 of max |Δy|. No digits are lost to the method.
    let mut p = Params::default();
    for (k, v) in [
        (Param::Stiffness, 1e9),
        (Param::WasherMass, 0.6),
        (Param::DrumMass, 0.35),
        (Param::ClothesMass, 0.05),
        (Param::Damping, 0.0),
        (Param::DrumSpeed, 1e-6),
    ] {
        p.set(k, v).unwrap();
    }
    let p = on_steady_motion(p);
    let (times, got, got_v) = run_with_velocity(p, &[0.1; 50]);
    let (want, want_v): (Vec<f64>, Vec<f64>) = times.iter().map(|&t| exact::constant_speed(&p, t)).unzip();
    let plain = max_error(&got_v, &want_v) / largest(&want_v);
    let scaled = velocity_error(&p, &got_v, &want_v, &want);
    // One ulp of X added to Δy(0): how far the exact velocity moves.
    let x = p.derived().steady_amplitude;
    let mut nudged = p;
    nudged.set(Param::InitialDisplacement, p.initial_displacement + x * f64::EPSILON).unwrap();
    let moved: Vec<f64> = times.iter().map(|&t| exact::constant_speed(&nudged, t).1).collect();
    let sensitivity = max_error(&moved, &want_v) / largest(&want_v);
    println!(
        "r = {:.1e}: Δẏ error {plain:.2e} of max |Δẏ|, {scaled:.2e} of ω_n max |Δy|; one ulp of Δy(0) moves Δẏ by {sensitivity:.2e}",
        p.drum_speed / p.natural_frequency()
    );
    let err = relative_error(&got, &want);
    assert!(err <= 1e-12 && scaled <= 1e-12, "Δy {err:e}, Δẏ {scaled:e}");
    assert!(sensitivity >= 100.0 * plain, "{sensitivity:e} vs {plain:e}");
}

/// A machine of natural frequency `omega / r` with the drum at `omega`
/// (rad/s) and damping ratio `zeta`: `m_T = 2.1e4 kg` when `r` is large
/// enough to need a stiffness below the 1e-3 N/m floor otherwise.
fn machine_at(omega: f64, r: f64, zeta: f64) -> Params {
    let mut p = Params::default();
    let wn = omega / r;
    if p.total_mass() * wn * wn < 1e-2 {
        p.set(Param::WasherMass, 1e4).unwrap();
        p.set(Param::DrumMass, 1e4).unwrap();
        p.set(Param::ClothesMass, 1e3).unwrap();
    }
    let m = p.total_mass();
    p.set(Param::Stiffness, m * wn * wn).unwrap();
    p.set(Param::Damping, zeta * 2.0 * (p.stiffness * m).sqrt()).unwrap();
    p.set(Param::DrumSpeed, omega).unwrap();
    p.check_rates().unwrap();
    p
}

fn on_steady_motion(mut p: Params) -> Params {
    let (x0, v0) = p.steady_start().unwrap();
    p.set(Param::InitialDisplacement, x0).unwrap();
    p.set(Param::InitialVelocity, v0).unwrap();
    p
}

#[test]
fn constant_speed_keeps_the_bar_at_every_frequency_ratio() {
    // The issue measured 2.1e-8 at r = 3e3, 5.4e-8 at r = 1e4 and 2.7e-6 at
    // r ≥ 1e5 (steady start, 60 Hz, ζ = 0.1): rounding of the drum phase
    // amplified by min(r, ωT) in the housing frame. The top of the range is
    // ω = 1e4 rad/s on the softest, heaviest machine, r = 4.6e7.
    let mut report = Vec::new();
    let r_max = 1e4 / (1e-3f64 / 2.1e4).sqrt();
    for r in [1e2, 1e3, 3e3, 1e4, 1e5, 1e6, r_max * (1.0 - 1e-12)] {
        for zeta in [0.1, 0.01, 2.0] {
            let p = machine_at(1e4, r, zeta);
            for (start, p) in [("steady", on_steady_motion(p)), ("at rest", p)] {
                for (sched, steps) in schedules() {
                    if sched == "144 Hz" {
                        continue;
                    }
                    let (times, got, got_v) = run_with_velocity(p, &steps);
                    let (want, want_v): (Vec<f64>, Vec<f64>) =
                        times.iter().map(|&t| exact::constant_speed(&p, t)).unzip();
                    let err = relative_error(&got, &want);
                    let err_v = velocity_error(&p, &got_v, &want_v, &want);
                    report.push(format!(
                        "r = {r:8.2e} ζ = {zeta:4} {start:7} {sched:18} {err:.2e} (velocity {err_v:.2e})"
                    ));
                    assert!(err <= 1e-9 && err_v <= 1e-9, "{}", report.join("\n"));
                }
            }
        }
    }
    println!("constant speed, high r, max |error| / max |Δy|:\n{}", report.join("\n"));
}

/// Duhamel panels for a drum up to `omega`: a tenth of a radian of its
/// motion, so that the 5-point rule is exact to round-off.
fn panel_for(p: &Params) -> f64 {
    PANEL.min(0.1 / (p.drum_speed + p.natural_frequency() + p.damping / p.total_mass()))
}

#[test]
fn centre_of_mass_reference_agrees_with_the_housing_reference() {
    // The two Duhamel integrals solve the same motion through different
    // equations; where both are accurate (r ≤ 3) they must agree.
    for (r, zeta) in [(3.0, 0.05), (0.7, 0.3), (1.0, 0.0)] {
        let mut p = with_initial_conditions(machine(r, zeta));
        p.set(Param::SpinUpTime, 6.0).unwrap();
        let times: Vec<f64> = (1..=120).map(|i| f64::from(i) * 0.1).collect();
        let a: Vec<f64> = exact::spin_up(&p, &times, PANEL).iter().map(|s| s.0).collect();
        let b: Vec<f64> = exact::spin_up_centre_of_mass(&p, &times, PANEL).iter().map(|s| s.0).collect();
        let err = relative_error(&a, &b);
        assert!(err < 1e-11, "r = {r}: references differ by {err:e}");
    }
}

#[test]
fn spin_up_keeps_the_bar_far_above_resonance() {
    // The issue measured up to 4.3e-7 for spin-ups with r ≥ 125 and
    // ω ≥ 1390 rad/s. Reference: the centre-of-mass Duhamel integral, its
    // convergence checked by halving the panels at the hardest case.
    let mut report = Vec::new();
    let r_max = 1e4 / (1e-3f64 / 2.1e4).sqrt() * (1.0 - 1e-12);
    let cases = [
        (1390.0, 125.0, 0.1),
        (1e4, 125.0, 0.1),
        (1e4, 1e3, 0.1),
        (1e4, 1e4, 0.01),
        (1e4, 1e5, 0.5),
        (1e4, r_max, 0.1),
    ];
    for (omega, r, zeta) in cases {
        let mut p = machine_at(omega, r, zeta);
        p.set(Param::SpinUpTime, 6.0).unwrap();
        let steps: Vec<f64> = vec![1.0 / 60.0; 720];
        let (times, got, got_v) = run_with_velocity(p, &steps);
        let panel = panel_for(&p);
        let reference = exact::spin_up_centre_of_mass(&p, &times, panel);
        let (want, want_v): (Vec<f64>, Vec<f64>) = reference.into_iter().unzip();
        if omega == 1e4 && r == 1e5 {
            let finer: Vec<f64> = exact::spin_up_centre_of_mass(&p, &times, panel / 2.0).iter().map(|s| s.0).collect();
            let moved = relative_error(&want, &finer);
            assert!(moved < 1e-10, "reference moved by {moved:e} when panels were halved");
        }
        let err = relative_error(&got, &want);
        let err_v = velocity_error(&p, &got_v, &want_v, &want);
        report.push(format!("ω = {omega:6} r = {r:8.2e} ζ = {zeta:4} {err:.2e} (velocity {err_v:.2e})"));
        assert!(err <= 1e-11 && err_v <= 1e-11, "{}", report.join("\n"));
    }
    println!("spin-up, high r, max |error| / max |Δy|:\n{}", report.join("\n"));
}

/// `p` with stiffness `k`, damping `c`, the drum ramped from rest to `omega`
/// over `spin_up` seconds.
fn ramp_machine(k: f64, c: f64, omega: f64, spin_up: f64) -> Params {
    let mut p = Params::default();
    for (key, v) in
        [(Param::Stiffness, k), (Param::Damping, c), (Param::DrumSpeed, omega), (Param::SpinUpTime, spin_up)]
    {
        p.set(key, v).unwrap();
    }
    p
}

#[test]
fn a_slow_spin_up_does_not_depend_on_its_top_speed() {
    // Two ramps of the same acceleration, one towards a speed above
    // resonance and one towards a speed below, turn the drum identically
    // until the shorter one ends, so Δy must agree there to round-off. The
    // top speed once chose the frame for the whole ramp: the one heading
    // above resonance was integrated in the centre-of-mass frame while
    // r(t) ≪ 1 and differed by 1.6e-9 (k = 1e7) and 5.6e-9 (k = 1e9) of
    // max |Δy|. Halving speed and ramp time together by a power of two keeps
    // θ̈ = ω/T_s bit-identical. Each pair is also held to the Duhamel
    // reference through the housing, accurate at r ≪ 1.
    let mut report = Vec::new();
    for (k, c, omega, spin_up, halvings, dt) in [
        (1e7, 1.0, 1000.0, 1e4, 2, 0.5f64),
        (1e9, 1.0, 1e4, 1e4, 2, 0.5),
        (1e9, 800.0, 1e4, 1e4, 3, 1.0 / 60.0),
        (1e5, 0.0, 400.0, 1e4, 4, 1.0 / 60.0),
    ] {
        let scale = 0.5f64.powi(halvings);
        let above = ramp_machine(k, c, omega, spin_up);
        let below = ramp_machine(k, c, omega * scale, spin_up * scale);
        assert!(above.drum_speed > above.natural_frequency() && below.drum_speed < below.natural_frequency());
        let steps = vec![dt; (10.0 / dt).round() as usize];
        let (times, a) = run(above, &steps);
        let (_, b) = run(below, &steps);
        let panel = 0.1 / (omega * 10.0 / spin_up + above.natural_frequency() + c / above.total_mass());
        let want: Vec<f64> = exact::spin_up(&above, &times, panel.min(PANEL)).iter().map(|s| s.0).collect();
        let (apart, err) = (relative_error(&a, &b), relative_error(&a, &want));
        report.push(format!(
            "k = {k:.0e} c = {c:5} ω = {omega:5} T_s = {spin_up:.0e}: the two runs {apart:.2e}, reference {err:.2e}"
        ));
        assert!(apart <= 1e-12 && err <= 1e-11, "{}", report.join("\n"));
    }
    println!("ramps from rest, the first 10 s, max |difference| / max |Δy|:\n{}", report.join("\n"));
}

#[test]
fn spin_ups_from_rest_through_resonance_keep_the_bar() {
    // Ramps of 1e4 s from rest to far above resonance: the drum crosses
    // resonance after T_s / r_top and the state changes frame there, inside
    // the ramp; the windows of 20 s cover the crossing. Reference: the
    // Duhamel integral through the housing for a window that ends below
    // resonance, through the centre of mass for one that ends above it.
    // There max |Δy| ≈ u, so the centre-of-mass integral's cancellation
    // early on (ε u, while Δy is still small) stays far below the bar.
    let mut report = Vec::new();
    let mut worst: f64 = 0.0;
    let r_max = 1e4 / (1e-3f64 / 2.1e4).sqrt() * (1.0 - 1e-12);
    let cases = [
        (1e4, 1e3, 0.1, 20.0),
        (1e4, 1e3, 0.01, 20.0),
        (1e4, 1e3, 0.0, 20.0),
        (1e3, 1e3, 0.1, 20.0),
        (1e4, 1e2, 0.05, 5.0),
        (1e4, 1e5, 0.1, 12.0),
        (1e4, r_max, 0.1, 12.0),
    ];
    for (omega, r, zeta, window) in cases {
        let mut p = machine_at(omega, r, zeta);
        p.set(Param::SpinUpTime, 1e4).unwrap();
        let steps: Vec<f64> = vec![1.0 / 60.0; (window * 60.0) as usize];
        let (times, got, got_v) = run_with_velocity(p, &steps);
        let speed_at_end = omega * window / 1e4;
        let panel = PANEL.min(0.1 / (speed_at_end + p.natural_frequency() + p.damping / p.total_mass()));
        let reference = if speed_at_end > p.natural_frequency() {
            exact::spin_up_centre_of_mass(&p, &times, panel)
        } else {
            exact::spin_up(&p, &times, panel)
        };
        let (want, want_v): (Vec<f64>, Vec<f64>) = reference.into_iter().unzip();
        let err = relative_error(&got, &want);
        let err_v = velocity_error(&p, &got_v, &want_v, &want);
        worst = worst.max(err).max(err_v);
        report.push(format!(
            "ω_top = {omega:6} r_top = {r:8.2e} ζ = {zeta:4} T_s = 1e4 s, 0-{window} s (r up to {:.2e}): {err:.2e} (velocity {err_v:.2e})",
            speed_at_end / p.natural_frequency()
        ));
        assert!(err <= 1e-11 && err_v <= 1e-11, "{}", report.join("\n"));
    }
    println!(
        "spin-ups from rest through resonance, max |error| / max |Δy|:\n{}\nworst: {worst:.2e}",
        report.join("\n")
    );
}
