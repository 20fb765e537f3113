//! The integration loop allocates nothing: `Integrator::advance` over many controller samples
//! of the leg on a class-D road, counted by a global allocator, after a warm-up. The
//! controller's own update is counted separately.

use kangaroo_bench::PlantFixture;
use kangaroo_control::Sensors;
use kangaroo_sim::{Method, SolverParams};
use kangaroo_sim::{Mode, Model};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts allocations made by the current thread (tests run on several threads).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

/// Allocations in `advance` and in the controller's `update` over `samples` 1 ms samples.
fn count(method: Method, mode: Mode, samples: u64) -> (u64, u64) {
    let params = SolverParams {
        method,
        ..SolverParams::default()
    };
    let fx = PlantFixture::new(2.0);
    let (mut plant, mut y) = fx.plant();
    let mut int = fx.integrator(params);
    let mut ctl = mode.controller(&Model::default()).expect("mode builds");
    let (mut in_advance, mut in_update) = (0, 0);
    let ts = 1e-3;
    for k in 0..samples + 10 {
        let t = k as f64 * ts;
        let sensors = Sensors {
            t,
            body_acc: y[1],
            body_vel: y[3],
            body_z: y[1],
            suspension_deflection: y[1] - y[0],
            wheel_vel: y[2],
            ..Sensors::default()
        };
        let before = allocations();
        plant.commands = ctl.update(&sensors);
        let mid = allocations();
        int.advance(&mut plant, t, t + ts, &mut y)
            .expect("advances");
        let after = allocations();
        if k >= 10 {
            in_update += mid - before;
            in_advance += after - mid;
        }
    }
    (in_advance, in_update)
}

#[test]
fn integration_loop_allocates_nothing() {
    for method in [Method::Rk4, Method::Dopri5] {
        for mode in Mode::ALL {
            let (advance, update) = count(method, mode, 1000);
            eprintln!(
                "{method:?} {}: {advance} allocations in advance, {update} in controller updates over 1000 samples",
                mode.name()
            );
            assert_eq!(
                advance,
                0,
                "{method:?} {} allocates in advance",
                mode.name()
            );
        }
    }
}

#[test]
fn the_lqr_controllers_update_without_allocating() {
    for mode in [Mode::Lqr, Mode::LqrObserver] {
        let (_, update) = count(Method::Rk4, mode, 1000);
        assert_eq!(update, 0, "{} allocates in update", mode.name());
    }
}

#[test]
fn metrics_accumulate_without_allocating() {
    use kangaroo_analysis::{MetricsAccumulator, MetricsSetup, Sample};
    let setup = MetricsSetup {
        sample_period_s: 1e-3,
        static_tyre_load_n: 5000.0,
        stops: vec!["theta1".into(), "theta2".into(), "theta3".into()],
        air: Default::default(),
    };
    let mut m = MetricsAccumulator::new(&setup).expect("metrics build");
    let before = allocations();
    for k in 0..5000 {
        let t = k as f64 * 1e-3;
        let s = Sample {
            body_acc_mps2: (20.0 * t).sin(),
            tyre_force_n: 5000.0 + 100.0 * t.cos(),
            ..Sample::default()
        };
        m.push(&s, [k % 7 == 0, false, true]);
    }
    assert_eq!(allocations() - before, 0, "metrics allocate per sample");
}
