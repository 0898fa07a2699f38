//! Arbitrary mesh files through `rrt_planner::mesh::load_mesh`.
//! TODO(mesh merge): disabled in fuzz/Cargo.toml until that API exists.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rrt_planner::fuzzing::mesh_file(data));
