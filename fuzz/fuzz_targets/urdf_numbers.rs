//! The shipped URDFs with their numbers replaced by extreme values.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rrt_planner::fuzzing::urdf_numbers(data));
