//! `cargo bench --bench worst_case`: wall-clock time of the most expensive
//! calls the API accepts, native, median of 9 (and the slowest of the 9). The
//! JS API promises every call returns within 50 ms in wasm, which runs about
//! 2–3× slower than this, so the figures here should stay near 15 ms.
//!
//! Each case uses the longest step the simulation accepts for it
//! ([`Simulation::max_step`]), at parameter sets that push the combined rate
//! `ω_n + c/m_T + ω` to its limit.

use std::hint::black_box;
use std::time::Instant;
use washing_machine_sim::simulation::SAMPLE_FIELDS;
use washing_machine_sim::{Param, Params, Simulation};

fn params(changes: &[(Param, f64)]) -> Params {
    let mut p = Params::default();
    for &(k, v) in changes {
        p.set(k, v).unwrap();
    }
    p
}

/// Median and maximum of 9 timings of `call` on fresh copies of `sim`, ms.
fn time(sim: &Simulation, mut call: impl FnMut(&mut Simulation)) -> (f64, f64) {
    let mut v: Vec<f64> = (0..9)
        .map(|_| {
            let mut s = sim.clone();
            let start = Instant::now();
            call(&mut s);
            black_box(s.displacement());
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    v.sort_by(f64::total_cmp);
    (v[4], v[8])
}

fn main() {
    use Param::*;
    // Stiff and light: ω_n ≈ 9e4 rad/s, with the drum at its top speed.
    let stiff = [(Stiffness, 1e9), (WasherMass, 0.1), (DrumMass, 0.02), (ClothesMass, 0.004), (Damping, 0.0)];
    // Heavy and strongly damped: c/m_T ≈ 8.3e4 1/s.
    let damped = [(Damping, 8.8e7), (WasherMass, 1000.0), (DrumMass, 55.0), (ClothesMass, 1.0), (Stiffness, 1e9)];
    let mut cases: Vec<(String, Params)> = Vec::new();
    for (name, base) in [("stiff, light", &stiff[..]), ("heavy, damped", &damped[..])] {
        let mut p = params(base);
        // The fastest drum the combined limit allows.
        let room = 1e5 - p.natural_frequency() - p.damping / p.total_mass();
        p.set(DrumSpeed, room.clamp(0.0, 1e4)).unwrap();
        cases.push((format!("{name}, constant speed"), p));
        p.set(SpinUpTime, 1e4).unwrap();
        cases.push((format!("{name}, spin-up"), p));
        p.set(SpinUpTime, 1e-3).unwrap();
        cases.push((format!("{name}, 1 ms spin-up then constant"), p));
    }
    println!("native, ms per call: median of 9 (slowest of 9)");
    let mut worst: f64 = 0.0;
    for (name, p) in &cases {
        let sim = Simulation::new(*p).unwrap();
        let dt = sim.max_step();
        let (med, max) = time(&sim, |s| s.step(dt).unwrap());
        worst = worst.max(med);
        println!("{name:42} step({dt:.3e})            {med:8.2} ({max:.2})");
        for interval in [1e-5, 1e-3, dt / 255.0, dt / 2.0] {
            let mut out = vec![0.0; SAMPLE_FIELDS * 256];
            let (med, max) = time(&sim, |s| {
                black_box(s.advance_sampled(dt, interval, 0.0, &mut out).unwrap());
            });
            worst = worst.max(med);
            println!("{name:42} advanceSampled(.., {interval:.1e}) {med:8.2} ({max:.2})");
        }
    }
    println!("worst median: {worst:.2} ms");
}
