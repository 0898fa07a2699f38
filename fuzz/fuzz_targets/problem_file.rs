//! Arbitrary text read as a problem file, set up and planned briefly.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rrt_planner::fuzzing::problem_file(data));
