//! The widget's frame loop natively, for counting its work: 12 s of 60 Hz
//! frames, each one `advance_sampled` to the frame's end at the chart's sample
//! interval (5 s window, 1200 samples) plus the energy panel's `energy()`
//! read, for the four cases of the benchmark. Timings on the shared machine
//! are noise-bound, so compare instruction counts between builds:
//!
//!   cargo build --release --example frame_cost
//!   valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/frame_cost
//!
//! (`Collected` is the instruction count; divide by 4 × 720 for one frame.)
//! With the argument `worst`, it makes instead the costliest calls the API
//! accepts (the cases of `benches/worst_case.rs`: `step(maxStep)` at the
//! combined rate limit, constant speed and spin-up), once each.

use std::hint::black_box;
use washing_machine_sim::simulation::SAMPLE_FIELDS;
use washing_machine_sim::{Param, Params, Simulation};

fn worst() {
    use Param::*;
    let stiff = [(Stiffness, 1e9), (WasherMass, 0.1), (DrumMass, 0.02), (ClothesMass, 0.004), (Damping, 0.0)];
    let damped = [(Damping, 8.8e7), (WasherMass, 1000.0), (DrumMass, 55.0), (ClothesMass, 1.0), (Stiffness, 1e9)];
    for changes in [&stiff[..], &damped[..]] {
        let mut p = Params::default();
        for &(k, v) in changes {
            p.set(k, v).unwrap();
        }
        let room = 1e5 - p.natural_frequency() - p.damping / p.total_mass();
        p.set(DrumSpeed, room.clamp(0.0, 1e4)).unwrap();
        for spin_up in [0.0, 1e4] {
            p.set(SpinUpTime, spin_up).unwrap();
            let mut sim = Simulation::new(p).unwrap();
            let dt = sim.max_step();
            sim.step(dt).unwrap();
            println!("{}", black_box(sim.displacement()));
        }
    }
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("worst") {
        return worst();
    }
    let base = Params::default();
    let wn = base.natural_frequency();
    let with = |changes: &[(Param, f64)]| {
        let mut p = base;
        for &(k, v) in changes {
            p.set(k, v).unwrap();
        }
        p
    };
    let cases = [
        base,
        with(&[(Param::DrumSpeed, wn)]),
        with(&[(Param::DrumSpeed, 3.0 * wn)]),
        with(&[(Param::SpinUpTime, 8.0)]),
    ];
    let mut out = [0.0; SAMPLE_FIELDS * 64];
    let mut sink = 0.0;
    for p in cases {
        let mut sim = Simulation::new(p).unwrap();
        let mut index = 0.0;
        for frame in 1..=720 {
            let until = f64::from(frame) / 60.0;
            index += sim.advance_sampled(until, 5.0 / 1200.0, index, &mut out).unwrap() as f64;
            sink += out[1];
            sink += sim.energy().damping_loss; // ENERGY
        }
    }
    println!("{}", black_box(sink));
}
