//! Stopping the drum and letting the machine ring: the run-down motor law
//! against its closed form, the run-down motion against an independent
//! Duhamel reference (the bar of the spin-up, 1e-7), and the free vibration's
//! logarithmic decrement against 2πζ/√(1 − ζ²).
//! `cargo test --test rundown -- --nocapture` prints the figures.

use std::f64::consts::TAU;
use washing_machine_sim::exact;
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

#[test]
fn the_run_down_follows_its_motor_law() {
    // From ω₀ at t₀: θ̇ = ω₀ (1 − τ/T_r), θ = θ₀ + ω₀ τ − ½ (ω₀/T_r) τ²,
    // then θ̇ = 0 and θ = θ₀ + ω₀ T_r / 2 for good.
    let mut p = machine(2.7, 0.1);
    p.set(Param::SpinUpTime, 0.0).unwrap();
    p.set(Param::RunDownTime, 7.5).unwrap();
    let (w0, tr) = (p.drum_speed, p.run_down_time);
    let mut sim = Simulation::new(p).unwrap();
    sim.step(1.25).unwrap();
    let (t0, theta0) = (sim.time(), sim.drum_angle());
    sim.stop_drum().unwrap();
    assert_eq!(sim.params().drum_speed, 0.0);
    assert_eq!(sim.params().spin_up_time, 0.0, "spinUpTime is kept for the next start");
    assert_eq!(sim.drum_speed_now(), w0, "the speed is continuous");
    for dt in [0.5, 1.0 / 60.0, 3.0, 3.9833, 0.25, 2.0] {
        sim.step(dt).unwrap();
        let tau = sim.time() - t0;
        let (theta, speed) = if tau < tr {
            (theta0 + w0 * tau - 0.5 * (w0 / tr) * tau * tau, w0 * (1.0 - tau / tr))
        } else {
            (theta0 + 0.5 * w0 * tr, 0.0)
        };
        assert!((sim.drum_speed_now() - speed).abs() <= 1e-12 * w0, "τ = {tau}: {} vs {speed}", sim.drum_speed_now());
        assert!((sim.drum_angle() - theta).abs() <= 1e-13 * theta, "τ = {tau}: {} vs {theta}", sim.drum_angle());
    }
    assert_eq!(sim.drum_speed_now(), 0.0);
    // Stopping a stopped drum changes nothing; a new speed starts it again.
    let before = sim.clone();
    sim.stop_drum().unwrap();
    assert_eq!((sim.displacement(), sim.drum_angle()), (before.displacement(), before.drum_angle()));
    sim.set_params(&[(Param::DrumSpeed, 50.0)]).unwrap();
    assert_eq!(sim.drum_speed_now(), 50.0);
}

#[test]
fn an_instant_stop_gives_the_impulse_of_a_vanishing_ramp() {
    // runDownTime = 0: θ stays, θ̇ drops to 0, Δẏ jumps by +(m_c e/m_T) ω cos θ.
    let mut p = machine(2.7, 0.1);
    p.set(Param::RunDownTime, 0.0).unwrap();
    let mut sim = Simulation::new(p).unwrap();
    sim.step(0.77).unwrap();
    let (v, theta, w) = (sim.velocity(), sim.drum_angle(), sim.drum_speed_now());
    sim.stop_drum().unwrap();
    let u = p.clothes_mass * p.eccentricity / p.total_mass();
    assert_eq!((sim.drum_speed_now(), sim.drum_angle()), (0.0, theta));
    assert!(
        (sim.velocity() - (v + u * w * theta.cos())).abs() <= 1e-14,
        "{} vs {}",
        sim.velocity(),
        v + u * w * theta.cos()
    );
}

#[test]
fn the_run_down_matches_a_duhamel_reference() {
    // On the steady motion at r, then stopped at t = 0 over T_r = 8 s, so the
    // drum passes back through resonance; 12 s at 60 Hz and at irregular steps.
    let mut report = Vec::new();
    for (r, zeta) in [(2.7, 0.156), (2.7, 0.02), (1.6, 0.05)] {
        let mut p = machine(r, zeta);
        p.set(Param::RunDownTime, 8.0).unwrap();
        let (x0, v0) = p.steady_start().unwrap();
        p.set(Param::InitialDisplacement, x0).unwrap();
        p.set(Param::InitialVelocity, v0).unwrap();
        let (w, tr) = (p.drum_speed, p.run_down_time);
        let law = |t: f64| {
            if t < tr {
                (w * t - 0.5 * (w / tr) * t * t, w * (1.0 - t / tr), -w / tr)
            } else {
                (0.5 * w * tr, 0.0, 0.0)
            }
        };
        let irregular: Vec<f64> = (0..400).map(|i| 0.001 + 0.049 * f64::from((i * 37) % 100) / 100.0).collect();
        for (name, steps) in [("60 Hz", vec![1.0 / 60.0; 720]), ("irregular", irregular)] {
            let mut sim = Simulation::new(p).unwrap();
            sim.stop_drum().unwrap();
            let (mut times, mut got, mut peak_after) = (Vec::new(), Vec::new(), 0.0f64);
            for dt in steps {
                sim.step(dt).unwrap();
                times.push(sim.time());
                got.push(sim.displacement());
                if sim.time() > 2.0 {
                    peak_after = peak_after.max(sim.displacement().abs());
                }
            }
            let want: Vec<f64> = exact::prescribed(&p, law, tr, &times, 5e-4).iter().map(|s| s.0).collect();
            let largest = want.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            let err = got.iter().zip(&want).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / largest;
            report.push(format!(
                "r = {r}, ζ = {zeta}, {name}: {err:.2e} (peak passing resonance {:.2} X₀)",
                peak_after / x0.hypot(v0 / w)
            ));
            assert!(err <= 1e-7, "{}", report.join("\n"));
        }
    }
    println!("run-down, max |error| / max |Δy|:\n{}", report.join("\n"));
}

#[test]
fn the_energy_balance_holds_through_a_run_down() {
    let mut p = machine(2.7, 0.05);
    p.set(Param::RunDownTime, 6.0).unwrap();
    let mut sim = Simulation::new(p).unwrap();
    sim.step(2.0).unwrap();
    let e0 = sim.energy();
    sim.stop_drum().unwrap();
    let mut worst: f64 = 0.0;
    for _ in 0..600 {
        sim.step(1.0 / 60.0).unwrap();
        let e = sim.energy();
        let residual =
            (e.vibration - e0.vibration) - ((e.motor_work - e0.motor_work) - (e.damping_loss - e0.damping_loss));
        worst = worst.max(residual.abs() / e.damping_loss);
    }
    println!("run-down balance residual {worst:.1e} of D");
    assert!(worst <= 1e-10, "{worst:e}");
}

/// Free vibration from `Δy(0)`: the peaks (Δẏ = 0, Δy > 0), each found by
/// bisection on the step length to the velocity's sign change.
fn free_peaks(p: Params, count: usize) -> Vec<(f64, f64)> {
    let mut sim = Simulation::new(p).unwrap();
    let period = TAU / p.damped_frequency();
    let dt = period / 64.0;
    let mut peaks = Vec::new();
    while peaks.len() < count {
        let before = sim.clone();
        sim.step(dt).unwrap();
        if before.velocity() > 0.0 && sim.velocity() <= 0.0 {
            let (mut lo, mut hi) = (0.0, dt);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let mut probe = before.clone();
                probe.step(mid).unwrap();
                if probe.velocity() > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let mut at = before.clone();
            at.step(hi).unwrap();
            peaks.push((at.time(), at.displacement()));
        }
    }
    peaks
}

#[test]
fn free_vibration_decays_by_the_logarithmic_decrement() {
    // No forcing (the drum at rest: drumSpeed = 0 is in range), released from
    // 5 mm: successive peaks, one damped period apart, shrink by
    // exp(2πζ/√(1 − ζ²)) exactly in this model.
    for zeta in [0.01, 0.05, 0.156, 0.5] {
        let mut p = machine(0.0, zeta);
        p.set(Param::InitialDisplacement, 0.005).unwrap();
        let d = p.derived();
        let want = TAU * zeta / (1.0 - zeta * zeta).sqrt();
        assert!((d.log_decrement - want).abs() <= 1e-13 * want, "derived δ {} vs {want}", d.log_decrement);
        let wd = 40.0 * (1.0 - zeta * zeta).sqrt();
        assert!((d.damped_frequency - wd).abs() <= 1e-13 * wd);
        let peaks = free_peaks(p, 4);
        for pair in peaks.windows(2) {
            let measured = (pair[0].1 / pair[1].1).ln();
            let period = pair[1].0 - pair[0].0;
            println!(
                "ζ = {zeta}: δ measured {measured:.12}, 2πζ/√(1−ζ²) = {want:.12}; period {period:.12} vs {:.12}",
                TAU / wd
            );
            assert!((measured - want).abs() <= 1e-9 * want, "ζ = {zeta}: {measured} vs {want}");
            assert!((period - TAU / wd).abs() <= 1e-9 * period);
        }
    }
    // Critically and over-damped: no second peak, δ = ∞ and ω_d = 0.
    for zeta in [1.0, 3.0] {
        let d = machine(0.0, zeta).derived();
        assert_eq!((d.log_decrement, d.damped_frequency), (f64::INFINITY, 0.0), "ζ = {zeta}");
    }
}
