//! Arbitrary URDF text through loading, model building and queries.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rrt_planner::fuzzing::urdf_text(data));
