//! The controllers do not allocate on the heap once built (they are called every sample).

use kangaroo_control::{
    Controller, PaperFuzzy, PaperFuzzyParams, PaperPid, PidParams, Sensed, SensorOptions, Sensors,
};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts allocations made by the current thread.
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(c: &mut dyn Controller) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    for k in 0..2000 {
        let x = k as f64 * 1e-3;
        let s = Sensors {
            t: x,
            body_acc: 8.0 * (7.0 * x).sin(),
            ..Sensors::default()
        };
        let f = c.update(&s);
        c.observe_delivered(&f);
    }
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn update_does_not_allocate() {
    let mut fuzzy = PaperFuzzy::new(PaperFuzzyParams::default()).unwrap();
    let mut pid = PaperPid::new(PidParams::default()).unwrap();
    let options = SensorOptions {
        seed: 3,
        body_acc_std: 0.1,
        delay_samples: 5,
        ..Default::default()
    };
    let mut sensed = Sensed::new(
        PaperFuzzy::new(PaperFuzzyParams::default()).unwrap(),
        options,
    )
    .unwrap();
    assert_eq!(allocations_during(&mut fuzzy), 0);
    assert_eq!(allocations_during(&mut pid), 0);
    assert_eq!(allocations_during(&mut sensed), 0);
}
