//! Stepping allocates nothing: a counting global allocator watches a long
//! run through every path (spin-up ramp, ramp end, constant speed, new step
//! lengths, a parameter change between steps, feet that leave the floor, a
//! run-down, the energy getters).
//!
//! Native only: on wasm32 the crate brings its own allocator (src/heap.rs).
#![cfg(not(target_arch = "wasm32"))]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};
use washing_machine_sim::{FloorContact, Param, Params, Simulation};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Only the test's own thread counts: the harness may allocate on others.
    static WATCHING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if WATCHING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_allocates_nothing() {
    let mut p = Params::default();
    p.set(Param::SpinUpTime, 3.0).unwrap();
    let mut sim = Simulation::new(p).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    WATCHING.with(|w| w.set(true));
    for i in 0..100_000u32 {
        sim.step(0.001 + 0.0001 * f64::from(i % 97)).unwrap();
        if i == 50_000 {
            sim.set_params(&[(Param::DrumSpeed, 60.0), (Param::Damping, 300.0)]).unwrap();
        }
        if i == 70_000 {
            sim.stop_drum().unwrap(); // the run-down ramp, with its energy quadrature
        }
        std::hint::black_box(sim.energy());
    }
    sim.reset();
    sim.step(1.0 / 60.0).unwrap();
    let mut out = [0.0; washing_machine_sim::simulation::SAMPLE_FIELDS * 16];
    let mut index = 5.0;
    for _ in 0..1000 {
        let until = sim.time() + 1.0 / 60.0;
        index += sim.advance_sampled(until, 0.004, index, &mut out).unwrap() as f64;
    }
    // Feet that only push: the hop machine leaves the floor every turn.
    // (The drum was stopped above: it spins up again, at the hop preset's speed.)
    sim.set_params_and_floor(
        &[(Param::ClothesMass, 4.0), (Param::Eccentricity, 0.25), (Param::DrumSpeed, 146.6)],
        Some(FloorContact::Unilateral),
    )
    .unwrap();
    for i in 0..2000u32 {
        sim.step(1.0 / 60.0 + 1e-4 * f64::from(i % 5)).unwrap();
    }
    assert!(sim.hop_count() > 50, "{} hops", sim.hop_count());
    for _ in 0..200 {
        let until = sim.time() + 1.0 / 60.0;
        index += sim.advance_sampled(until, 0.004, index, &mut out).unwrap() as f64;
    }
    WATCHING.with(|w| w.set(false));
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert_eq!(after - before, 0, "{} allocations while stepping", after - before);
}
