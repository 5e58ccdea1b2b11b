//! Hot loops allocate nothing: the vehicle simulator's integration (the state lives on the stack,
//! the right-hand side uses fixed-size matrices), and inverse dynamics along a task (its outputs
//! are allocated once, whatever the number of samples). Checked with a global allocator that
//! counts the allocations of the calling thread (the harness's own threads may allocate meanwhile).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use modyn::input::SourceFile;
use modyn::input::builtin;
use modyn::input::builtin::case;
use modyn::model::ChainModel;
use modyn::motion::inverse::inverse;
use modyn::sim::integrator::{Dopri5, Integrator, NoEvent};
use modyn::sim::vehicle::VehicleOde;
use nalgebra::SVector;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn integrating_case_2_allocates_nothing() {
    let v = builtin::articulated_inspection();
    let s = case(2, &v);
    let mut ode = VehicleOde::new(&v, &s.inputs);
    let y0 = SVector::from([0.0, s.initial.theta_rad, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut integrator = Dopri5::new(s.tolerances);
    let mut steps = 0u64;
    let before = allocations();
    let (_, stats) = integrator.integrate(&mut ode, 0.0, y0, s.t_end_s, &NoEvent, |_| steps += 1).unwrap();
    let after = allocations();
    assert!(stats.accepted_steps > 1000 && steps == stats.accepted_steps);
    assert_eq!(after - before, 0, "allocations during {} steps", stats.accepted_steps);
}

#[test]
fn inverse_dynamics_allocations_do_not_grow_with_the_samples() {
    let chain = builtin::trttr_demining();
    let (path, _, text) = modyn::input::builtin::TASKS[0];
    let t = modyn::input::task::parse(&SourceFile::from_text(path, text), &chain).unwrap();
    let count = |dt: f64| {
        let before = allocations();
        let run = inverse(&ChainModel::compile(&chain), &t, dt).unwrap();
        let n = allocations() - before;
        (n, run.t_s.len())
    };
    let (coarse, n_coarse) = count(0.1);
    let (fine, n_fine) = count(0.001);
    assert!(n_fine > 30 * n_coarse);
    assert_eq!(fine, coarse, "allocations for {n_coarse} and {n_fine} samples");
}
