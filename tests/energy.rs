//! The energy bookkeeping (src/energy.rs) against closed forms and an
//! independent reference: steady cycles (W = D = π c ω X²), the balance
//! E_v(t) − E_v(0) = W − D (+ parameter work) at every frame, the running
//! integrals against a fine RK4 of the augmented equation, reset and
//! parameter changes. `cargo test --test energy -- --nocapture` prints the
//! figures.

use std::f64::consts::{PI, TAU};
use washing_machine_sim::{Param, Params, Simulation};

/// ω_n = 40 rad/s exactly (m_T = 62.5 kg, k = 1e5 N/m).
fn machine(r: f64, zeta: f64) -> Params {
    let mut p = Params::default();
    p.set(Param::WasherMass, 47.0).unwrap();
    let (m, k) = (p.total_mass(), p.stiffness);
    p.set(Param::Damping, zeta * 2.0 * (k * m).sqrt()).unwrap();
    p.set(Param::DrumSpeed, r * (k / m).sqrt()).unwrap();
    p
}

fn on_steady_motion(mut p: Params) -> Params {
    let (x0, v0) = p.steady_start().unwrap();
    p.set(Param::InitialDisplacement, x0).unwrap();
    p.set(Param::InitialVelocity, v0).unwrap();
    p
}

#[test]
fn a_steady_cycle_dissipates_what_the_motor_puts_in() {
    // On the steady motion Δy = X sin(ωt − φ): over [0, t]
    // D = c X² ω² [t/2 + (sin 2(ωt − φ) + sin 2φ) / 4ω], which is π c ω X²
    // per period, and W equals it up to E_v(t) − E_v(0) (0 over a period).
    let mut worst: f64 = 0.0;
    for (r, zeta) in [(0.05, 0.156), (0.5, 0.156), (1.0, 0.05), (2.7, 0.156), (3.0, 0.01), (0.3, 1.0), (20.0, 0.1)] {
        let p = on_steady_motion(machine(r, zeta));
        let (w, c) = (p.drum_speed, p.damping);
        let (x, phi) = p.steady_response(w);
        let mut sim = Simulation::new(p).unwrap();
        let period = TAU / w;
        for _ in 0..7 {
            sim.step(period / 7.0).unwrap();
        }
        let t = sim.time();
        let e = sim.energy();
        let loss = c * x * x * w * w * (0.5 * t + ((2.0 * (w * t - phi)).sin() + (2.0 * phi).sin()) / (4.0 * w));
        let per_cycle = PI * c * w * x * x;
        let mean_power = 0.5 * c * w * w * x * x;
        let balance = (e.motor_work - e.damping_loss).abs() / per_cycle;
        let against_closed = (e.damping_loss - loss).abs() / loss;
        println!(
            "r = {r}, ζ = {zeta}: W = {:.6e} J, D = {:.6e} J, π c ω X² = {per_cycle:.6e}; |W − D|/D = {balance:.1e}, \
             |D − closed form|/D = {against_closed:.1e}, mean power W/t = {:.6e} vs ½ c ω² X² = {mean_power:.6e} W",
            e.motor_work,
            e.damping_loss,
            e.motor_work / t
        );
        assert!(balance <= 1e-9, "r = {r}: W − D = {balance:e} of a cycle's loss");
        assert!(against_closed <= 1e-10, "r = {r}: D off the closed form by {against_closed:e}");
        assert!((e.motor_work / t - mean_power).abs() <= 1e-9 * mean_power);
        worst = worst.max(balance).max(against_closed);
    }
    println!("worst steady-cycle discrepancy {worst:.1e}");
}

#[test]
fn a_cycles_work_is_as_accurate_as_its_phase_allows() {
    // W over whole cycles is the small mean of a power that swings 1/sin φ
    // times more than it (f Δẏ = ½ F0 X ω [sin φ + sin(2ωt − φ)]), so its
    // rounding, summed over n substeps as a random walk, is about
    // √n ε / sin φ of it; D's integrand is never negative, so it keeps √n ε.
    // Here n = t (ω_n + c/m_T + ω), about the substeps taken. Over ζ from
    // 1e-4 to 10 and r from 0.003 to 250 the measured constants stay below
    // 10 (9.1 for W, 6.6 for D when this was written); the bar is 16.
    let eps = f64::EPSILON;
    let (mut worst_w, mut worst_d): (f64, f64) = (0.0, 0.0);
    for zeta in [1e-4, 1e-3, 0.01, 0.05, 0.156, 0.5, 1.0, 3.0, 10.0] {
        for r in [0.003, 0.01, 0.05, 0.1, 0.3, 0.7, 0.95, 1.0, 1.05, 1.5, 3.0, 20.0, 100.0, 250.0] {
            let p = on_steady_motion(machine(r, zeta));
            let (w, c) = (p.drum_speed, p.damping);
            let (x, phi) = p.steady_response(w);
            for cycles in [1.0, 10.0] {
                let mut sim = Simulation::new(p).unwrap();
                let period = TAU / w;
                for _ in 0..(7.0 * cycles) as usize {
                    sim.step(period / 7.0).unwrap();
                }
                let (t, e) = (sim.time(), sim.energy());
                let per = PI * c * w * x * x * cycles;
                let loss =
                    c * x * x * w * w * (0.5 * t + ((2.0 * (w * t - phi)).sin() + (2.0 * phi).sin()) / (4.0 * w));
                let n = t * (p.natural_frequency() + c / p.total_mass() + w);
                let kw = (e.motor_work - per).abs() / per * phi.sin() / (n.sqrt() * eps);
                let kd = (e.damping_loss - loss).abs() / loss / (n.sqrt() * eps);
                assert!(
                    kw <= 16.0 && kd <= 16.0,
                    "ζ = {zeta}, r = {r}, {cycles} cycles: W off by {kw:.1} √n ε / sin φ, D by {kd:.1} √n ε"
                );
                worst_w = worst_w.max(kw);
                worst_d = worst_d.max(kd);
            }
        }
    }
    println!("over whole steady cycles: |W − π c ω X²| ≤ {worst_w:.1} √n ε / sin φ of it, |D − closed form| ≤ {worst_d:.1} √n ε");
}

/// The balance's residual now, and the size it is measured against: the
/// largest energy the run has held or moved so far (`largest`, updated here
/// with E_v, |W| and D). At a node of an undamped beat E_v, W and D can all be
/// near 0 at once while the run has held far more; the residual then is
/// still the rounding of those larger amounts.
fn balance_error(sim: &Simulation, e0: f64, largest: &mut f64) -> (f64, f64) {
    let e = sim.energy();
    let residual = (e.vibration - e0) - (e.motor_work - e.damping_loss + e.parameter_work);
    *largest = largest.max(e.vibration).max(e0).max(e.motor_work.abs()).max(e.damping_loss);
    (residual.abs(), *largest)
}

#[test]
fn the_balance_holds_at_every_frame_along_a_spin_up() {
    // Spin-up through resonance (ramp substeps, then constant speed),
    // started from a displacement, at 60 Hz and at irregular steps.
    let mut worst: f64 = 0.0;
    for (r, zeta) in [(2.7, 0.156), (3.0, 0.01), (0.7, 0.05), (20.0, 0.1)] {
        let mut p = machine(r, zeta);
        p.set(Param::SpinUpTime, 8.0).unwrap();
        p.set(Param::InitialDisplacement, 0.002).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        let e0 = sim.energy().vibration;
        let mut largest = 0.0;
        let mut seed: u64 = 7;
        while sim.time() < 12.0 {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            let dt = if sim.time() < 6.0 { 1.0 / 60.0 } else { 0.001 + 0.049 * ((seed >> 11) as f64 / 2f64.powi(53)) };
            sim.step(dt).unwrap();
            let (err, scale) = balance_error(&sim, e0, &mut largest);
            assert!(err <= 1e-10 * scale, "r = {r}, t = {}: residual {err:e} of {scale:e}", sim.time());
            worst = worst.max(err / scale);
        }
    }
    println!("worst balance residual along spin-ups: {worst:.1e} of the largest energy held or moved so far");
}

#[test]
fn the_balance_holds_from_rest_and_through_a_beat_node() {
    // From rest E_v(0) = 0, so only what the run has held or moved can
    // measure the residual. Three runs no other test makes: the spin-up
    // preset (1000 rpm in 12 s, the default machine), a spin-up from rest
    // through resonance on a lightly damped machine, and an undamped machine
    // at r = 2 from rest, whose free and forced motions beat: at a node E_v
    // falls to ~1e-9 J while it has held ~1e-4 J (against the instantaneous
    // max(E_v, |W|, D), the residual there read 5.5e-5).
    let mut preset = Params::default();
    preset.set(Param::SpinUpTime, 12.0).unwrap();
    let mut light = machine(3.0, 0.01);
    light.set(Param::SpinUpTime, 6.0).unwrap();
    let beats = machine(2.0, 0.0);
    let mut report = Vec::new();
    for (name, p, until) in
        [("the spin-up preset", preset, 14.0), ("a light spin-up", light, 8.0), ("undamped, r = 2", beats, 20.0)]
    {
        let mut sim = Simulation::new(p).unwrap();
        let e0 = sim.energy().vibration;
        assert_eq!(e0, 0.0, "{name} starts at rest");
        let (mut largest, mut worst, mut least): (f64, f64, f64) = (0.0, 0.0, f64::INFINITY);
        while sim.time() < until {
            sim.step(1.0 / 60.0).unwrap();
            let (err, scale) = balance_error(&sim, e0, &mut largest);
            assert!(err <= 1e-12 * scale, "{name}, t = {}: residual {err:e} of {scale:e}", sim.time());
            worst = worst.max(err / scale);
            if sim.time() > 1.0 {
                least = least.min(sim.energy().vibration / largest);
            }
        }
        report.push(format!("{name}: {worst:.1e} (E_v fell to {least:.1e} of the largest)"));
        // The beat really passes a node: E_v there is a sliver of what it held.
        assert!(name != "undamped, r = 2" || least < 1e-3, "{name}: E_v only fell to {least:e} of the largest");
    }
    println!("the balance from rest, worst residual of the largest energy held or moved:\n{}", report.join("\n"));
}

/// `(Δy, Δẏ, W, D)` of `m Δÿ + c Δẏ + k Δy = f(t)`, `Ẇ = f Δẏ`, `Ḋ = c Δẏ²`,
/// by classical RK4 with step `h` to each of `times`, for the spin-up law
/// written out here (independent of src/spin.rs and the integrator).
fn rk4_reference(p: &Params, times: &[f64], h: f64) -> Vec<[f64; 4]> {
    let (m, c, k) = (p.total_mass(), p.damping, p.stiffness);
    let (w, ts, me) = (p.drum_speed, p.spin_up_time, p.clothes_mass * p.eccentricity);
    let force = |t: f64| {
        let (th, dth, ddth) =
            if t < ts { (0.5 * w / ts * t * t, w * t / ts, w / ts) } else { (0.5 * w * ts + w * (t - ts), w, 0.0) };
        me * (dth * dth * th.sin() - ddth * th.cos())
    };
    let rhs = |t: f64, s: [f64; 4]| {
        let f = force(t);
        [s[1], (f - c * s[1] - k * s[0]) / m, f * s[1], c * s[1] * s[1]]
    };
    let mut s = [p.initial_displacement, p.initial_velocity, 0.0, 0.0];
    let mut t = 0.0;
    let mut out = Vec::new();
    let axpy = |s: [f64; 4], a: f64, d: [f64; 4]| [s[0] + a * d[0], s[1] + a * d[1], s[2] + a * d[2], s[3] + a * d[3]];
    for &target in times {
        // Whole steps, never across the end of the ramp (where f jumps).
        while t < target {
            let stop = if t < ts { ts.min(target) } else { target };
            let n = ((stop - t) / h).ceil().max(1.0) as usize;
            let dt = (stop - t) / n as f64;
            for i in 0..n {
                let t0 = t + i as f64 * dt;
                let k1 = rhs(t0, s);
                let k2 = rhs(t0 + 0.5 * dt, axpy(s, 0.5 * dt, k1));
                let k3 = rhs(t0 + 0.5 * dt, axpy(s, 0.5 * dt, k2));
                let k4 = rhs(t0 + dt, axpy(s, dt, k3));
                for j in 0..4 {
                    s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
                }
            }
            t = stop;
        }
        out.push(s);
    }
    out
}

#[test]
fn work_and_loss_agree_with_an_independent_reference() {
    // The spin-up and a start from rest at resonance, each integral against
    // an RK4 of the augmented equation at 5 µs steps (its own error, checked
    // by halving, is below 1e-11 of the loss).
    let mut worst: f64 = 0.0;
    for (name, r, zeta, spin_up) in [("spin-up to r = 2.7", 2.7, 0.156, 8.0), ("from rest at r = 1", 1.0, 0.05, 0.0)] {
        let mut p = machine(r, zeta);
        p.set(Param::SpinUpTime, spin_up).unwrap();
        let times: Vec<f64> = (1..=10).map(f64::from).collect();
        let reference = rk4_reference(&p, &times, 5e-6);
        let halved = rk4_reference(&p, &times, 1e-5);
        let mut sim = Simulation::new(p).unwrap();
        for (i, (&t, want)) in times.iter().zip(&reference).enumerate() {
            while sim.time() < t {
                sim.step((t - sim.time()).min(1.0 / 60.0)).unwrap();
            }
            let e = sim.energy();
            let scale = want[3];
            let (dw, dd) = ((e.motor_work - want[2]).abs() / scale, (e.damping_loss - want[3]).abs() / scale);
            let own = (halved[i][3] - want[3]).abs().max((halved[i][2] - want[2]).abs()) / scale;
            assert!(own <= 1e-10, "{name}: the reference itself moves by {own:e} at t = {t}");
            assert!(dw <= 1e-9 && dd <= 1e-9, "{name}, t = {t}: W off by {dw:e}, D by {dd:e} of D");
            worst = worst.max(dw).max(dd);
        }
    }
    println!("worst |W − W_ref|, |D − D_ref| over 10 s: {worst:.1e} of D");
}

#[test]
fn reset_zeroes_the_integrals_and_replays_them() {
    let mut p = machine(2.7, 0.156);
    p.set(Param::SpinUpTime, 3.0).unwrap();
    let mut sim = Simulation::new(p).unwrap();
    let run = |sim: &mut Simulation| {
        for _ in 0..300 {
            sim.step(1.0 / 60.0).unwrap();
        }
        let e = sim.energy();
        (e.motor_work.to_bits(), e.damping_loss.to_bits())
    };
    let first = run(&mut sim);
    assert!(sim.energy().damping_loss > 0.0);
    sim.set_params(&[(Param::Stiffness, 2e5)]).unwrap();
    sim.reset();
    let e = sim.energy();
    assert_eq!((e.motor_work, e.damping_loss, e.parameter_work), (0.0, 0.0, 0.0));
    sim.set_params(&[(Param::Stiffness, 1e5)]).unwrap();
    sim.reset();
    assert_eq!(run(&mut sim), first);
}

#[test]
fn parameter_changes_keep_the_balance_with_their_own_work() {
    // Stiffness and mass changed mid-run: E_v jumps by what the change does
    // (parameterWork), and E_v − E_v(0) = W − D + parameterWork throughout.
    let p = machine(2.7, 0.156);
    let mut sim = Simulation::new(p).unwrap();
    let e0 = sim.energy().vibration;
    let (mut worst, mut largest): (f64, f64) = (0.0, 0.0);
    for (i, change) in
        [[(Param::Stiffness, 2.5e5), (Param::WasherMass, 60.0)], [(Param::Gravity, 3.0), (Param::Damping, 50.0)]]
            .iter()
            .enumerate()
    {
        for _ in 0..90 {
            sim.step(1.0 / 60.0).unwrap();
        }
        let before = sim.energy();
        sim.set_params(change).unwrap();
        let after = sim.energy();
        let jump = (after.parameter_work - before.parameter_work) - (after.vibration - before.vibration);
        assert!(jump.abs() <= 1e-15 * after.vibration.max(before.vibration), "change {i}: {jump:e}");
        assert_eq!((after.motor_work, after.damping_loss), (before.motor_work, before.damping_loss));
        assert!(after.parameter_work != 0.0, "change {i} moved nothing");
        for _ in 0..90 {
            sim.step(1.0 / 60.0).unwrap();
            let (err, scale) = balance_error(&sim, e0, &mut largest);
            worst = worst.max(err / scale);
        }
    }
    assert!(worst <= 1e-10, "{worst:e}");
}

#[test]
fn an_instant_speed_change_does_the_work_of_a_short_ramp() {
    // The velocity impulse of an instant change is the limit of a ramp's
    // forcing, so its work ½ m_T (Δẏ₊² − Δẏ₋²) is motor work, and W after it
    // tends to W after a short ramp (which differs by its lag ΔωT/2).
    let run = |ramp: f64| {
        let mut sim = Simulation::new(machine(0.5, 0.05)).unwrap();
        sim.step(1.3).unwrap();
        sim.set_params(&[(Param::DrumSpeed, 120.0), (Param::SpinUpTime, ramp)]).unwrap();
        sim.step(2.0).unwrap();
        sim.energy()
    };
    let (instant, ramped) = (run(0.0), run(1e-9));
    // Nothing but the speed changed: no parameter work beyond the rounding
    // of the state's change of frame.
    assert!(instant.parameter_work.abs() <= 1e-15 * instant.vibration, "{}", instant.parameter_work);
    let diff = (instant.motor_work - ramped.motor_work).abs() / ramped.damping_loss;
    assert!(diff <= 1e-6, "{diff:e}");
    assert!((instant.damping_loss - ramped.damping_loss).abs() <= 1e-6 * ramped.damping_loss);
}

#[test]
fn the_stores_are_the_notebooks() {
    // T and U from the getters, as the notebook writes them about static
    // equilibrium: T = ½ m_T ẏ² + m_c e θ̇ ẏ cos θ + ½ (I_cd + m_c e²) θ̇²,
    // U = ½ k Δy² + m_c g e sin θ; powers f Δẏ and c Δẏ².
    let mut p = machine(1.3, 0.1);
    p.set(Param::SpinUpTime, 2.0).unwrap();
    let mut sim = Simulation::new(p).unwrap();
    sim.step(1.234).unwrap();
    let (dy, v, th, w) = (sim.displacement(), sim.velocity(), sim.drum_angle(), sim.drum_speed_now());
    let (m, me, e) = (p.total_mass(), p.clothes_mass * p.eccentricity, p.eccentricity);
    let rotor = 0.5 * (p.drum_inertia + me * e) * w * w;
    let t = 0.5 * m * v * v + me * w * v * th.cos() + rotor;
    let u = 0.5 * p.stiffness * dy * dy + me * p.gravity * th.sin();
    let got = sim.energy();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs().max(1e-300);
    assert!(close(got.kinetic, t) && close(got.potential, u) && close(got.rotor_kinetic, rotor), "{got:?}");
    assert!(close(got.vibration, 0.5 * m * v * v + 0.5 * p.stiffness * dy * dy));
    assert!(close(got.motor_power, sim.forcing() * v) && close(got.damping_power, p.damping * v * v));
    // At rest at equilibrium with the drum stopped, every store is empty.
    let mut rest = Params::default();
    rest.set(Param::DrumSpeed, 0.0).unwrap();
    let e = Simulation::new(rest).unwrap().energy();
    assert_eq!(e.record(), [0.0; washing_machine_sim::energy::ENERGY_FIELDS]);
}

/// The bookkeeping is the fixed floor's: with feet that may leave the floor
/// every value is NaN (not a number that silently ignores the flights), and
/// back on the fixed floor after a reset it is kept again.
#[test]
fn energy_is_not_reported_for_feet_that_leave_the_floor() {
    use washing_machine_sim::floor::FloorContact;
    let mut sim = Simulation::new(Params::default()).unwrap();
    sim.set_params_and_floor(&[(Param::ClothesMass, 4.0), (Param::Eccentricity, 0.25)], Some(FloorContact::Unilateral))
        .unwrap();
    sim.step(0.5).unwrap();
    let e = sim.energy();
    for v in [
        e.kinetic,
        e.potential,
        e.vibration,
        e.motor_work,
        e.damping_loss,
        e.parameter_work,
        e.motor_power,
        e.damping_power,
        e.rotor_kinetic,
    ] {
        assert!(v.is_nan(), "{e:?}");
    }
    sim.set_params_and_floor(&[], Some(FloorContact::Fixed)).unwrap();
    sim.reset();
    sim.step(0.5).unwrap();
    let e = sim.energy();
    assert!(e.motor_work.is_finite() && e.damping_loss > 0.0, "{e:?}");
}

#[test]
fn the_balance_holds_again_after_a_stretch_with_feet_that_may_leave_the_floor() {
    // A hopping machine: 1 s on a fixed floor, 0.5 s free to leave it (the
    // books stand still, E_v changes), then fixed again. From there the
    // balance holds with the same E_v(0): the stretch's whole change of E_v
    // is one jump in parameterWork at the switch back.
    use washing_machine_sim::floor::FloorContact;
    let p = Params { clothes_mass: 4.0, eccentricity: 0.25, drum_speed: 146.0, spin_up_time: 0.0, ..Params::default() };
    let mut sim = Simulation::new(p).unwrap();
    let e0 = sim.energy().vibration;
    for _ in 0..60 {
        sim.step(1.0 / 60.0).unwrap();
    }
    sim.set_params_and_floor(&[], Some(FloorContact::Unilateral)).unwrap();
    let mut hops = 0.0;
    for _ in 0..30 {
        sim.step(1.0 / 60.0).unwrap();
        hops = f64::max(hops, sim.clearance());
    }
    assert!(hops > 0.0, "the machine never left the floor");
    // A parameter change in the stretch is inside the same jump, not counted twice.
    sim.set_params(&[(Param::Stiffness, 1.2e5)]).unwrap();
    for _ in 0..6 {
        sim.step(1.0 / 60.0).unwrap();
    }
    let before = sim.energy();
    assert!(before.vibration.is_nan());
    sim.set_params_and_floor(&[], Some(FloorContact::Fixed)).unwrap();
    let (mut worst, mut largest): (f64, f64) = (0.0, 0.0);
    for _ in 0..60 {
        sim.step(1.0 / 60.0).unwrap();
        let (err, scale) = balance_error(&sim, e0, &mut largest);
        worst = worst.max(err / scale);
    }
    assert!(worst <= 1e-10, "{worst:e}");
    // Again after a second stretch, and a reset clears what was held.
    sim.set_params_and_floor(&[], Some(FloorContact::Unilateral)).unwrap();
    sim.step(0.3).unwrap();
    sim.set_params_and_floor(&[], Some(FloorContact::Fixed)).unwrap();
    sim.step(0.2).unwrap();
    let (err, scale) = balance_error(&sim, e0, &mut largest);
    assert!(err / scale <= 1e-10, "{:e}", err / scale);
    sim.set_params_and_floor(&[], Some(FloorContact::Unilateral)).unwrap();
    sim.reset();
    sim.set_params_and_floor(&[], Some(FloorContact::Fixed)).unwrap();
    let e = sim.energy();
    assert_eq!((e.motor_work, e.damping_loss, e.parameter_work), (0.0, 0.0, 0.0), "{e:?}");
}
