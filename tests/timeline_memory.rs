//! The timeline's byte count of a snapshot is what the allocator gives it: a test binary of
//! its own, since the counting allocator counts every thread (this binary has one test).

use qms::control::ControllerKind;
use qms::interactive::Session;
use qms::scenario::Scenario;
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

#[test]
fn a_snapshots_byte_count_is_what_the_allocator_gives_it() {
    for kinds in [
        &[ControllerKind::Ric][..],
        &[ControllerKind::Fmrlc][..],
        &ControllerKind::ALL[..],
    ] {
        let mut live = Session::new(Scenario::paper());
        live.set_compare(kinds).unwrap();
        live.set_turbulence(Some(7.7)).unwrap();
        // (RIC does not fly with a delay: README. A delay's line is counted all the same.)
        live.set_delay_ms(if kinds.len() == 1 && kinds[0] == ControllerKind::Fmrlc {
            20.0
        } else {
            0.0
        })
        .unwrap();
        live.set_noise_scale(1.0).unwrap();
        live.gust_now();
        for _ in 0..3_000 {
            live.step_once();
        }
        let region = Region::new(GLOBAL);
        let snapshot = live.snapshot();
        let change = region.change();
        let heap = change.bytes_allocated - change.bytes_deallocated;
        let total = heap + std::mem::size_of_val(&snapshot);
        let counted = snapshot.bytes;
        assert!(
            counted >= total && counted <= total * 11 / 10,
            "{kinds:?}: counted {counted} bytes, the allocator gave {heap} on the heap ({total} in all)"
        );
        eprintln!("{kinds:?}: a snapshot holds {total} bytes, {counted} counted");
    }
}
