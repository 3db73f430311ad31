//! A washing machine shaking on its feet: the course model "Modeling a Washing
//! Machine Vibration" with an integrator that is exact to round-off, for
//! interactive textbook widgets.
//!
//! * [`model`]: parameters, ranges, derived quantities (the physics and units).
//! * [`spin`]: the prescribed drum angle, constant speed or spin-up.
//! * [`integrator`]: exact propagation over any step.
//! * [`floor`]: feet that push but never pull (`floorContact: "unilateral"`).
//! * [`energy`]: kinetic and potential energy, the motor's work and the
//!   dashpot's loss.
//! * [`simulation`]: the step/reset/setParams object the page drives.
//! * [`trig`]: `sin` and `cos`, without libm's large-argument reduction.
//! * [`exact`] and [`rk4`]: closed-form references and a plain RK4 baseline,
//!   for tests and benchmarks.
//! * `wasm` (wasm32 only): the thin `#[wasm_bindgen]` facade, the `Simulation`
//!   class of the JS API, and `heap`, its small allocator.

pub mod energy;
pub mod exact;
pub mod floor;
#[cfg(target_arch = "wasm32")]
mod heap;
pub mod integrator;
pub mod model;
pub mod rk4;
pub mod simulation;
pub mod spin;
pub mod trig;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

/// The wasm build's allocator (see `src/heap.rs`); natively, the system's.
#[cfg(target_arch = "wasm32")]
#[global_allocator]
static HEAP: heap::Pow2Heap = heap::Pow2Heap::new();

pub use floor::FloorContact;
pub use model::{Asked, Derived, Param, ParamError, Params, SteadyStartError};
pub use simulation::{Simulation, StepError, MAX_MAGNITUDE, MAX_STEP, WORK_LIMIT};
