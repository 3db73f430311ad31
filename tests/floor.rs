//! Feet that only push (`floorContact: "unilateral"`, src/floor.rs) against
//! an independent event-driven reference: classic RK4 at 1e-5 s on each
//! regime's own equation, with each switch found by bisecting the step to
//! 1e-14 s. It shares nothing with the simulation but the parameters.

use std::f64::consts::TAU;
use washing_machine_sim::floor::{Regime, Switch};
use washing_machine_sim::integrator::{Integrator, DISPLACEMENT};
use washing_machine_sim::simulation::coefficients;
use washing_machine_sim::spin::Spin;
use washing_machine_sim::{FloorContact, Param, Params, Simulation, StepError};

fn machine(changes: &[(Param, f64)]) -> Params {
    let mut p = Params::default();
    for &(k, v) in changes {
        p.set(k, v).unwrap();
    }
    p
}

fn steady(mut p: Params) -> Params {
    let (x0, v0) = p.steady_start().unwrap();
    p.set(Param::InitialDisplacement, x0).unwrap();
    p.set(Param::InitialVelocity, v0).unwrap();
    p
}

fn unilateral(mut p: Params) -> Params {
    p.floor_contact = FloorContact::Unilateral;
    p
}

/// The `hop` preset of www/src/presets.js: a 4 kg lump at 0.25 m, 1400 rpm,
/// started on the fixed floor's steady motion.
fn hop() -> Params {
    steady(machine(&[(Param::ClothesMass, 4.0), (Param::Eccentricity, 0.25), (Param::DrumSpeed, 1400.0 * TAU / 60.0)]))
}

/// The reference's own statement of the model.
struct Reference {
    m: f64,
    k: f64,
    c: f64,
    g: f64,
    a: f64,
    omega: f64,
    ramp: f64,
    t: f64,
    x: [f64; 2],
    regime: Regime,
    switches: Vec<Switch>,
}

const REF_STEP: f64 = 1e-5;

impl Reference {
    fn new(p: &Params) -> Reference {
        let mut r = Reference {
            m: p.total_mass(),
            k: p.stiffness,
            c: p.damping,
            g: p.gravity,
            a: p.clothes_mass * p.eccentricity,
            omega: p.drum_speed,
            ramp: p.spin_up_time,
            t: 0.0,
            x: [p.initial_displacement, p.initial_velocity],
            regime: Regime::Contact,
            switches: Vec::new(),
        };
        let h = r.weight() - r.k * r.x[0] - r.c * r.x[1].max(0.0);
        r.regime = if h > 0.0 { Regime::Contact } else { Regime::Flight };
        r
    }

    fn weight(&self) -> f64 {
        self.m * self.g
    }

    /// `(θ, θ̇, θ̈)`: a spin-up from rest over `ramp`, then constant speed;
    /// `in_ramp` says which side of the ramp's end a step is on (θ̈ jumps there).
    fn drum(&self, t: f64, in_ramp: bool) -> (f64, f64, f64) {
        if in_ramp {
            let alpha = self.omega / self.ramp;
            (0.5 * alpha * t * t, alpha * t, alpha)
        } else if self.ramp > 0.0 {
            (0.5 * self.omega * self.ramp + self.omega * (t - self.ramp), self.omega, 0.0)
        } else {
            (self.omega * t, self.omega, 0.0)
        }
    }

    fn deriv(&self, regime: Regime, t: f64, x: [f64; 2], in_ramp: bool) -> [f64; 2] {
        let (theta, w, alpha) = self.drum(t, in_ramp);
        let f = self.a * (w * w * theta.sin() - alpha * theta.cos());
        // m ÿ = −m g + R + f, written about the static equilibrium.
        let r = match regime {
            Regime::Contact => self.weight() - self.k * x[0] - self.c * x[1],
            Regime::Flight => 0.0,
        };
        [x[1], (f + r - self.weight()) / self.m]
    }

    fn rk4(&self, regime: Regime, t: f64, x: [f64; 2], h: f64) -> [f64; 2] {
        let add = |x: [f64; 2], k: [f64; 2], s: f64| [x[0] + s * k[0], x[1] + s * k[1]];
        let r = self.ramp > 0.0 && t < self.ramp;
        let k1 = self.deriv(regime, t, x, r);
        let k2 = self.deriv(regime, t + 0.5 * h, add(x, k1, 0.5 * h), r);
        let k3 = self.deriv(regime, t + 0.5 * h, add(x, k2, 0.5 * h), r);
        let k4 = self.deriv(regime, t + h, add(x, k3, h), r);
        [
            x[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            x[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
        ]
    }

    /// Positive while the regime holds: the contact force in contact, and in
    /// flight minus min(k δ, k δ + c δ̇).
    fn inside(&self, regime: Regime, x: [f64; 2]) -> f64 {
        let push = self.weight() - self.k * x[0] - self.c * x[1];
        match regime {
            Regime::Contact => push,
            Regime::Flight => -push.min(self.weight() - self.k * x[0]),
        }
    }

    fn run_to(&mut self, end: f64) {
        while self.t < end {
            let mut h = REF_STEP.min(end - self.t);
            if self.ramp > 0.0 && self.t < self.ramp {
                h = h.min(self.ramp - self.t);
            }
            let next = self.rk4(self.regime, self.t, self.x, h);
            if self.inside(self.regime, next) >= 0.0 {
                self.x = next;
                self.t = if h == end - self.t { end } else { self.t + h };
                continue;
            }
            let (mut lo, mut hi) = (0.0, h);
            while hi - lo > 1e-14 {
                let mid = 0.5 * (lo + hi);
                if self.inside(self.regime, self.rk4(self.regime, self.t, self.x, mid)) >= 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            self.x = self.rk4(self.regime, self.t, self.x, hi);
            self.t += hi;
            self.regime = match self.regime {
                Regime::Contact => Regime::Flight,
                Regime::Flight => Regime::Contact,
            };
            self.switches.push(Switch { time: self.t, to: self.regime });
        }
    }
}

/// The three step patterns: 60 Hz, 144 Hz and irregular steps.
fn patterns() -> Vec<(&'static str, Vec<f64>)> {
    let regular = |rate: f64| (0..(10.0 * rate) as usize).map(|_| 1.0 / rate).collect();
    let mut irregular = Vec::new();
    let (mut t, mut i) = (0.0, 0u32);
    while t < 10.0 {
        let dt = 0.001 + 0.03 * ((f64::from(i) * 0.618_033_988_75).fract());
        irregular.push(dt);
        t += dt;
        i += 1;
    }
    vec![("60 Hz", regular(60.0)), ("144 Hz", regular(144.0)), ("irregular", irregular)]
}

/// Runs `p` (unilateral) over the pattern against the reference: worst
/// |Δy| error over max |Δy|, worst switch-time error, and the switch count.
fn compare(p: Params, dts: &[f64]) -> (f64, f64, usize) {
    let mut sim = Simulation::new(unilateral(p)).unwrap();
    sim.record_switches(true);
    let mut reference = Reference::new(&p);
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for &dt in dts {
        sim.step(dt).unwrap();
        reference.run_to(sim.time());
        worst = worst.max((sim.displacement() - reference.x[DISPLACEMENT]).abs());
        peak = peak.max(reference.x[DISPLACEMENT].abs());
        assert!(sim.floor_force() >= 0.0);
    }
    let ours = sim.switches();
    if ours.len() != reference.switches.len() {
        println!("switch counts differ: {} vs the reference's {}", ours.len(), reference.switches.len());
        return (worst / peak, f64::INFINITY, ours.len());
    }
    let mut worst_time = 0.0f64;
    for (a, b) in ours.iter().zip(&reference.switches) {
        assert_eq!(a.to, b.to);
        worst_time = worst_time.max((a.time - b.time).abs());
    }
    (worst / peak, worst_time, ours.len())
}

fn check_against_reference(name: &str, p: Params, min_switches: usize) {
    for (pattern, dts) in patterns() {
        let (dy, dt, n) = compare(p, &dts);
        println!("{name}, {pattern}: {n} switches, Δy error {dy:.2e} of max, switch times within {dt:.2e} s");
        assert!(n >= min_switches, "{name}, {pattern}: only {n} switches");
        assert!(dy <= 1e-8, "{name}, {pattern}: Δy error {dy:e} of max |Δy|");
        assert!(dt <= 1e-9, "{name}, {pattern}: switch times off by {dt:e} s");
    }
}

#[test]
fn hop_preset_matches_the_reference() {
    check_against_reference("hop", hop(), 400);
}

#[test]
fn just_above_the_threshold_matches_the_reference() {
    let base = machine(&[(Param::ClothesMass, 2.0), (Param::Eccentricity, 0.2)]);
    let lift = base.derived().lift_off_speed;
    let mut p = base;
    p.set(Param::DrumSpeed, 1.02 * lift).unwrap();
    check_against_reference("just above", steady(p), 10);
}

#[test]
fn a_large_lump_matches_the_reference() {
    // 20 kg at 0.2 m (a quarter of the machine's mass) from rest at 100
    // rad/s: 9 mm hops from the first turn. (At lower speeds such a lump
    // throws the machine up for most of a second and lands it at a drum
    // angle that depends sensitively on the flight: those runs are chaotic,
    // and two correct integrators part ways after a few landings.)
    let p = machine(&[(Param::ClothesMass, 20.0), (Param::Eccentricity, 0.2), (Param::DrumSpeed, 100.0)]);
    check_against_reference("large lump", p, 200);
}

#[test]
fn a_spin_up_through_the_threshold_matches_the_reference() {
    // The hop machine spun up from rest over 6 s: the threshold (about
    // 21.6 rad/s) is crossed in the ramp, and the ramp ends in flight or
    // contact, whichever comes.
    let p = machine(&[
        (Param::ClothesMass, 4.0),
        (Param::Eccentricity, 0.25),
        (Param::DrumSpeed, 1400.0 * TAU / 60.0),
        (Param::SpinUpTime, 6.0),
    ]);
    check_against_reference("spin-up", p, 200);
}

/// The fixed model as the integrator steps it, with no Simulation around
/// it: the path the fixed floor has always taken.
fn fixed_by_hand(p: &Params, dts: &[f64]) -> Vec<u64> {
    let mut integrator = Integrator::new(coefficients(p));
    let spin = Spin::start(p.drum_speed, p.spin_up_time);
    let u = integrator.offset();
    let mut t = 0.0;
    let mut q =
        integrator.frame_at(&spin, t).from_housing([p.initial_displacement, p.initial_velocity], u, spin.state(t));
    let mut out = Vec::new();
    for &dt in dts {
        let end = t + dt;
        integrator.advance(&mut q, &spin, t, end - t);
        t = end;
        out.push(integrator.frame_at(&spin, t).to_housing(q, u, spin.state(t))[DISPLACEMENT].to_bits());
    }
    out
}

#[test]
fn fixed_floor_is_bit_identical_to_the_integrator_alone() {
    let spin_up = machine(&[(Param::SpinUpTime, 3.0), (Param::ClothesMass, 4.0), (Param::Eccentricity, 0.25)]);
    let cases = [Params::default(), hop(), spin_up, machine(&[(Param::DrumSpeed, 39.0)])];
    for p in cases {
        for (_, dts) in patterns() {
            let want = fixed_by_hand(&p, &dts);
            // Default, explicitly fixed, and switched to unilateral and back
            // before any step: all take the fixed path, bit for bit.
            let mut explicit = Simulation::new(p).unwrap();
            explicit.set_params_and_floor(&[], Some(FloorContact::Fixed)).unwrap();
            let mut toggled = Simulation::new(p).unwrap();
            toggled.set_params_and_floor(&[], Some(FloorContact::Unilateral)).unwrap();
            toggled.set_params_and_floor(&[], Some(FloorContact::Fixed)).unwrap();
            for sim in [Simulation::new(p).unwrap(), explicit, toggled] {
                let mut sim = sim;
                let got: Vec<u64> = dts
                    .iter()
                    .map(|&dt| {
                        sim.step(dt).unwrap();
                        sim.displacement().to_bits()
                    })
                    .collect();
                assert!(got == want, "fixed floor differs from the integrator");
                assert!(sim.in_contact() && sim.clearance() == 0.0 && sim.hop_count() == 0);
            }
        }
    }
    // And the hop preset does pull on the floor in the fixed model.
    let mut sim = Simulation::new(hop()).unwrap();
    let mut least = f64::INFINITY;
    for _ in 0..60 {
        sim.step(1.0 / 600.0).unwrap();
        least = least.min(sim.floor_force());
    }
    assert!(least < -1000.0, "{least}");
}

/// `½ m Δẏ² + m g Δy + ½ k max(0, s − Δy)²`, J (s the sag: the spring's
/// energy while compressed, gravity's about the equilibrium).
fn energy(p: &Params, sim: &Simulation) -> f64 {
    let m = p.total_mass();
    let sag = m * p.gravity / p.stiffness;
    let (dy, v) = (sim.displacement(), sim.velocity());
    0.5 * m * v * v + m * p.gravity * dy + 0.5 * p.stiffness * (sag - dy).max(0.0).powi(2)
}

#[test]
fn a_dropped_machine_bounces_elastically_without_damping() {
    // Drum stopped, no damping, released 1 cm above the floor: every bounce
    // returns to the same height, energy conserved to 1e-10 relative.
    let base = machine(&[(Param::Damping, 0.0), (Param::DrumSpeed, 0.0)]);
    let sag = base.total_mass() * base.gravity / base.stiffness;
    let p = unilateral(machine(&[
        (Param::Damping, 0.0),
        (Param::DrumSpeed, 0.0),
        (Param::InitialDisplacement, sag + 0.01),
    ]));
    let mut sim = Simulation::new(p).unwrap();
    let e0 = energy(&p, &sim);
    let scale = e0 - 0.5 * p.stiffness * sag * sag; // above resting on the floor
    let mut worst = 0.0f64;
    for _ in 0..600 {
        sim.step(1.0 / 60.0).unwrap();
        worst = worst.max((energy(&p, &sim) - e0).abs() / scale);
    }
    println!("dropped: {} hops in 10 s, energy within {worst:.2e}", sim.hop_count());
    assert!(sim.hop_count() >= 40, "{} hops", sim.hop_count());
    assert!(worst <= 1e-10, "energy drifted by {worst:e} of the drop energy");
    // Arrival speed √(2 g · 1 cm) at every touchdown.
    let want = (2.0 * p.gravity * 0.01).sqrt();
    assert!((sim.last_impact_speed() - want).abs() <= 1e-9 * want, "{} vs {want}", sim.last_impact_speed());
}

#[test]
fn a_dropped_machine_with_damping_comes_to_rest() {
    let base = machine(&[(Param::DrumSpeed, 0.0)]);
    let sag = base.total_mass() * base.gravity / base.stiffness;
    let p = unilateral(machine(&[(Param::DrumSpeed, 0.0), (Param::InitialDisplacement, sag + 0.01)]));
    let mut sim = Simulation::new(p).unwrap();
    for _ in 0..600 {
        sim.step(1.0 / 60.0).unwrap();
    }
    let hops = sim.hop_count();
    assert!((1..20).contains(&hops), "{hops} hops");
    for _ in 0..600 {
        sim.step(1.0 / 60.0).unwrap();
    }
    assert_eq!(sim.hop_count(), hops, "still hopping after 10 s");
    assert!(sim.in_contact() && sim.displacement().abs() < 1e-6, "{}", sim.displacement());
}

#[test]
fn energy_changes_by_the_motor_work_alone_without_damping() {
    // Undamped, the hop machine at 60 rad/s from rest: over 2 s,
    // E(t) − E(0) = ∫ f Δẏ dt, the work of the unbalance's forcing on the
    // vertical motion (Simpson's rule on 1e-5 s steps).
    let p = unilateral(machine(&[
        (Param::Damping, 0.0),
        (Param::ClothesMass, 4.0),
        (Param::Eccentricity, 0.25),
        (Param::DrumSpeed, 60.0),
    ]));
    let mut sim = Simulation::new(p).unwrap();
    let e0 = energy(&p, &sim);
    let h = 1e-5;
    let power = |sim: &Simulation| sim.forcing() * sim.velocity();
    let (mut work, mut worst, mut largest) = (0.0, 0.0f64, 0.0f64);
    let mut previous = power(&sim);
    for _ in 0..100_000 {
        sim.step(0.5 * h).unwrap();
        let mid = power(&sim);
        sim.step(0.5 * h).unwrap();
        let end = power(&sim);
        work += h / 6.0 * (previous + 4.0 * mid + end);
        previous = end;
        let change = energy(&p, &sim) - e0;
        largest = largest.max(change.abs());
        worst = worst.max((change - work).abs());
    }
    println!("motor work: {} hops, |ΔE − W| ≤ {worst:.2e} J of max |ΔE| {largest:.2e} J", sim.hop_count());
    assert!(sim.hop_count() > 5);
    assert!(worst <= 1e-8 * largest, "{worst:e} J against {largest:e} J");
}

#[test]
fn lift_off_speed_is_where_the_steady_floor_force_reaches_zero() {
    for p in [hop(), machine(&[(Param::ClothesMass, 2.0)]), machine(&[(Param::Damping, 0.0)])] {
        let w = p.derived().lift_off_speed;
        let amplitude = |omega: f64| {
            let mut q = p;
            q.set(Param::DrumSpeed, omega).unwrap();
            q.derived().floor_force_amplitude
        };
        let weight = p.total_mass() * p.gravity;
        assert!((amplitude(w) - weight).abs() <= 1e-9 * weight, "{} vs {weight}", amplitude(w));
        // Smallest: below it, on a fine grid, the amplitude stays under the weight.
        for i in 1..2000 {
            let omega = w * f64::from(i) / 2000.0;
            assert!(amplitude(omega) < weight, "ω = {omega}: {} ≥ {weight}", amplitude(omega));
        }
    }
    // The default machine does not lift even at resonance; it does at higher speed.
    let d = Params::default().derived();
    assert!(d.lift_off_speed > d.natural_frequency && d.lift_off_speed.is_finite());
    assert_eq!(machine(&[(Param::Eccentricity, 0.0)]).derived().lift_off_speed, f64::INFINITY);
    assert_eq!(machine(&[(Param::Gravity, 0.0)]).derived().lift_off_speed, 0.0);
}

#[test]
fn threshold_just_below_never_lifts_and_just_above_lifts_where_predicted() {
    let base = machine(&[(Param::ClothesMass, 2.0), (Param::Eccentricity, 0.2)]);
    let lift = base.derived().lift_off_speed;
    // Just below, started on the steady motion: standing for 10 s.
    let mut below = base;
    below.set(Param::DrumSpeed, lift * (1.0 - 1e-6)).unwrap();
    let mut sim = Simulation::new(unilateral(steady(below))).unwrap();
    for _ in 0..600 {
        sim.step(1.0 / 60.0).unwrap();
        assert!(sim.in_contact());
    }
    assert_eq!(sim.switch_count().0, 0);
    // Just above: the first lift-off is where the steady floor force
    // m_T g − F_T sin(ωt − φ + β) first reaches 0, β = atan2(c ω, k).
    for excess in [1e-4, 1e-2, 0.3] {
        let mut above = base;
        let w = lift * (1.0 + excess);
        above.set(Param::DrumSpeed, w).unwrap();
        let d = above.derived();
        let weight = above.total_mass() * above.gravity;
        let beta = (above.damping * w).atan2(above.stiffness);
        let mut phase = (weight / d.floor_force_amplitude).asin() + d.phase - beta;
        while phase < 0.0 {
            phase += TAU;
        }
        let want = phase / w;
        let mut sim = Simulation::new(unilateral(steady(above))).unwrap();
        sim.record_switches(true);
        while sim.switch_count().0 == 0 {
            sim.step(1.0 / 60.0).unwrap();
        }
        let first = sim.switches()[0];
        assert_eq!(first.to, Regime::Flight);
        println!("{excess:e} above: lift-off at {} s, predicted {want} s", first.time);
        assert!((first.time - want).abs() <= 1e-9, "excess {excess}: lift-off at {} s, want {want} s", first.time);
    }
}

/// A stiff, light machine (ω_n = 1e4 rad/s) dropped a tenth of its sag:
/// a bounce every 0.63 ms, each a touchdown and a lift-off.
fn chatter() -> Params {
    let base = machine(&[
        (Param::Stiffness, 1e9),
        (Param::WasherMass, 5.0),
        (Param::DrumMass, 4.5),
        (Param::Damping, 0.0),
        (Param::DrumSpeed, 0.0),
        (Param::Eccentricity, 0.0),
    ]);
    let sag = base.total_mass() * base.gravity / base.stiffness;
    let mut p = base;
    p.set(Param::InitialDisplacement, 1.1 * sag).unwrap();
    unilateral(p)
}

#[test]
fn ten_thousand_switches_never_stall() {
    // In steps of maxStep every call goes through, each within the work
    // limit; one call asked for all 1e4 switches at once returns at once,
    // refused with nothing changed.
    let p = chatter();
    let mut sim = Simulation::new(p).unwrap();
    let before = (sim.time(), sim.displacement(), sim.velocity());
    let err = sim.step(3.5).unwrap_err();
    assert!(matches!(err, StepError::TooLong { .. } | StepError::TooManySwitches { .. }), "{err:?}");
    assert_eq!(
        (sim.time(), sim.displacement(), sim.velocity(), sim.switch_count().0),
        (before.0, before.1, before.2, 0)
    );
    let mut calls = 0;
    while sim.switch_count().0 < 10_000 {
        sim.step(sim.max_step()).unwrap();
        calls += 1;
    }
    println!("{} switches in {calls} calls of {} s", sim.switch_count().0, sim.max_step());
    // Elastic: still arriving at the speed of the first drop.
    let sag = p.total_mass() * p.gravity / p.stiffness;
    let want = (2.0 * p.gravity * 0.1 * sag).sqrt();
    assert!((sim.last_impact_speed() - want).abs() <= 1e-6 * want, "{} vs {want}", sim.last_impact_speed());
}

#[test]
fn airborne_samples_are_exact() {
    // advanceSampled's records during flight agree with stepping to each
    // sample time, and the floor force recorded is 0 there.
    let p = unilateral(hop());
    let (mut a, mut b) = (Simulation::new(p).unwrap(), Simulation::new(p).unwrap());
    let mut out = [0.0; washing_machine_sim::simulation::SAMPLE_FIELDS * 16];
    let (mut index, mut flying) = (0.0, 0);
    for _ in 0..60 {
        let until = a.time() + 1.0 / 60.0;
        let n = a.advance_sampled(until, 0.002, index, &mut out).unwrap();
        for r in out.chunks(washing_machine_sim::simulation::SAMPLE_FIELDS).take(n) {
            if r[0] > b.time() {
                b.step(r[0] - b.time()).unwrap();
            }
            assert!((r[1] - b.displacement()).abs() <= 1e-12, "{} vs {}", r[1], b.displacement());
            // Frame ends split some steps in `a`: agreement to rounding.
            assert!((r[2] - b.floor_force()).abs() <= 1e-9 * 2000.0, "{} vs {}", r[2], b.floor_force());
            if !b.in_contact() {
                flying += 1;
                assert_eq!(r[2], 0.0);
            }
        }
        index += n as f64;
    }
    assert!(flying > 50, "{flying} samples in flight");
}

#[test]
fn getters_in_flight_and_reset() {
    let mut sim = Simulation::new(unilateral(hop())).unwrap();
    let mut seen_clear = 0.0f64;
    for _ in 0..120 {
        sim.step(1.0 / 240.0).unwrap();
        let clear = sim.clearance();
        assert!(clear >= 0.0);
        if clear > 0.0 {
            assert!(!sim.in_contact() && sim.floor_force() == 0.0);
            let p = sim.params();
            assert!((clear - (sim.position() - p.free_length)).abs() <= 1e-12);
        }
        seen_clear = seen_clear.max(clear);
    }
    assert!(seen_clear > 0.005 && sim.hop_count() > 5 && sim.last_impact_speed() > 1.0);
    sim.reset();
    assert_eq!((sim.hop_count(), sim.last_impact_speed(), sim.switch_count().0), (0, 0.0, 0));
    assert!(sim.switch_count().1.is_nan());
}
