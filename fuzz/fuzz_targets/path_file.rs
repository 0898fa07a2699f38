//! Arbitrary text read as a path file for `verify`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rrt_planner::fuzzing::path_file(data));
