//! The per-sample path allocates nothing: a counting global allocator around one Talos sample
//! loop (kinematics, frames, CoM, centroidal dynamics, gravito-inertial wrench, ZMP, RNEA).
//!
//! `unsafe` is needed here and only here (this test binary, not the library, which forbids it):
//! implementing `GlobalAlloc` is an `unsafe impl`. The impl only forwards to `System` and bumps
//! a thread-local counter, so it upholds `GlobalAlloc`'s contract exactly as `System` does.
#![allow(unsafe_code)] // a counting `GlobalAlloc` for this test binary only

mod multibody;

use copzmp::algorithms::{centroidal, com, kinematics::forward_kinematics, rnea::inverse_dynamics};
use copzmp::balance::{zero_moment_point, STANDARD_GRAVITY};
use copzmp::model::{sample, Data, State};
use copzmp::spatial::Plane;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn bump() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every method forwards its arguments unchanged to `System`, which implements the
// `GlobalAlloc` contract; the counter is a const-initialised thread-local `Cell` that never
// allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn per_sample_path_allocates_nothing() {
    // The counter works.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations() > before);
    drop(v);

    let model = multibody::robot("talos_full_v2.urdf");
    let sole = model.frame_id("left_sole_link").unwrap();
    let floor = Plane::horizontal(0.0);
    let mut data = Data::new(&model);
    let mut state = State::new(&model);
    let before = allocations();
    let mut checksum = 0.0;
    for k in 0..200 {
        sample::fill_random_state(&mut state, k);
        let mut kin = forward_kinematics(&model, &mut data, &state).unwrap();
        let pose = kin.frame_pose(sole);
        let acc = kin.frame_acceleration(sole);
        let vel = kin.frame_velocity(sole);
        let g = com::center_of_mass(&kin);
        let c = centroidal::centroidal_dynamics(&kin);
        let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
        let zmp = zero_moment_point(&gi, &floor, 5.0);
        let id = inverse_dynamics(&mut kin, STANDARD_GRAVITY);
        checksum += pose.translation.vector.x
            + acc.linear.y
            + vel.angular.z
            + g.position.z
            + c.angular_momentum_rate.x
            + zmp.map_or(0.0, |z| z.point.x)
            + id.joint_torques[3]
            + id.base_wrench.force.z;
    }
    let during = allocations() - before;
    assert!(checksum.is_finite());
    assert_eq!(during, 0, "{during} heap allocations in 200 samples");
}
