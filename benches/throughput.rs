//! `cargo bench` (or `npm run bench`): simulated seconds per wall-clock second
//! at 60 Hz frame steps, for the exact integrator and a plain RK4 at the same
//! steps, with each one's accuracy on the same case (max |Δy error| / max |Δy|
//! over the first 12 s, against the closed forms in `exact`). Medians of 9 runs.

use std::hint::black_box;
use std::time::Instant;
use washing_machine_sim::simulation::coefficients;
use washing_machine_sim::spin::Spin;
use washing_machine_sim::{exact, rk4, Param, Params, Simulation};

const DT: f64 = 1.0 / 60.0;
const ACCURACY_SPAN: f64 = 12.0;

fn cases() -> Vec<(&'static str, Params)> {
    let base = Params::default();
    let wn = base.natural_frequency();
    let with = |changes: &[(Param, f64)]| {
        let mut p = base;
        for &(k, v) in changes {
            p.set(k, v).unwrap();
        }
        p
    };
    vec![
        ("1000 rpm, r = 2.7", base),
        ("resonance, r = 1", with(&[(Param::DrumSpeed, wn)])),
        ("far above, r = 3", with(&[(Param::DrumSpeed, 3.0 * wn)])),
        ("spin-up 0 to 1000 rpm in 8 s", with(&[(Param::SpinUpTime, 8.0)])),
    ]
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Simulated seconds per wall second, median of 9 runs; each run repeats the
/// case's first 12 s (`run` simulates them once) `REPEATS` times.
const REPEATS: u32 = 500;
fn throughput(mut run: impl FnMut()) -> f64 {
    run(); // warm up
    median(
        (0..9)
            .map(|_| {
                let start = Instant::now();
                for _ in 0..REPEATS {
                    run();
                }
                f64::from(REPEATS) * ACCURACY_SPAN / start.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

fn reference(p: &Params, times: &[f64]) -> Vec<f64> {
    if p.spin_up_time > 0.0 {
        exact::spin_up(p, times, 5e-4).into_iter().map(|s| s.0).collect()
    } else {
        times.iter().map(|&t| exact::constant_speed(p, t).0).collect()
    }
}

fn relative_error(got: &[f64], want: &[f64]) -> f64 {
    let worst = got.iter().zip(want).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    worst / want.iter().map(|v| v.abs()).fold(0.0, f64::max)
}

fn main() {
    println!("native, 60 Hz steps (dt = 1/60 s); throughput = simulated s per wall s (median of 9)");
    println!("{:30} {:>14} {:>14} {:>8} {:>12} {:>12}", "case", "exact", "RK4", "ratio", "exact err", "RK4 err");
    for (name, p) in cases() {
        let frames = (ACCURACY_SPAN / DT).round() as usize;
        let times: Vec<f64> = (1..=frames).map(|i| i as f64 * DT).collect();
        let want = reference(&p, &times);

        let mut sim = Simulation::new(p).unwrap();
        let got: Vec<f64> = times.iter().map(|_| (sim.step(DT).unwrap(), sim.displacement()).1).collect();
        let exact_err = relative_error(&got, &want);

        let (k, spin) = (coefficients(&p), Spin::start(p.drum_speed, p.spin_up_time));
        let mut s = [p.initial_displacement, p.initial_velocity];
        let got: Vec<f64> = (0..frames)
            .map(|i| {
                rk4::step(&k, &spin, i as f64 * DT, &mut s, DT);
                s[0]
            })
            .collect();
        let rk4_err = relative_error(&got, &want);

        let exact_rate = throughput(|| {
            let mut sim = Simulation::new(p).unwrap();
            for _ in 0..frames {
                sim.step(black_box(DT)).unwrap();
            }
            black_box(sim.displacement());
        });
        let rk4_rate = throughput(|| {
            let mut s = [p.initial_displacement, p.initial_velocity];
            for i in 0..frames {
                rk4::step(&k, &spin, i as f64 * DT, &mut s, black_box(DT));
            }
            black_box(s);
        });
        println!(
            "{name:30} {exact_rate:>14.3e} {rk4_rate:>14.3e} {:>8.2} {exact_err:>12.1e} {rk4_err:>12.1e}",
            exact_rate / rk4_rate
        );
    }
}
