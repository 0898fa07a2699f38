//! Replays the fuzz corpus and every saved crash input through the fuzz
//! targets' own bodies (`rrt_planner::fuzzing`), on stable Rust: a
//! regression the fuzzer once found fails the ordinary test suite.

use std::path::{Path, PathBuf};

fn inputs(target: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut files = Vec::new();
    for dir in ["corpus", "regressions"] {
        let Ok(entries) = std::fs::read_dir(root.join(dir).join(target)) else {
            continue;
        };
        for e in entries.flatten() {
            if e.path().is_file() && e.file_name() != ".gitkeep" {
                files.push(e.path());
            }
        }
    }
    files.sort();
    files
}

fn replay(target: &str, body: fn(&[u8])) {
    let files = inputs(target);
    assert!(!files.is_empty(), "no corpus for {target}");
    for file in files {
        let data = std::fs::read(&file).expect("readable corpus file");
        // A panic inside names the input it came from.
        let result = std::panic::catch_unwind(|| body(&data));
        assert!(result.is_ok(), "{target} panics on {}", file.display());
    }
}

#[test]
fn urdf_text_corpus_and_regressions_replay_cleanly() {
    replay("urdf_text", rrt_planner::fuzzing::urdf_text);
}

#[test]
fn urdf_numbers_corpus_and_regressions_replay_cleanly() {
    replay("urdf_numbers", rrt_planner::fuzzing::urdf_numbers);
}

#[test]
fn mesh_load_corpus_and_regressions_replay_cleanly() {
    replay("mesh_load", rrt_planner::fuzzing::mesh_file);
}

#[test]
fn path_file_corpus_and_regressions_replay_cleanly() {
    replay("path_file", rrt_planner::fuzzing::path_file);
}

#[test]
fn problem_file_corpus_and_regressions_replay_cleanly() {
    replay("problem_file", rrt_planner::fuzzing::problem_file);
}
