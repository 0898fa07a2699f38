//! The direct URDF reader (src/robot/reader.rs) against urdf-rs: on every
//! URDF of the repository, the fuzz corpus, and example-robot-data when it
//! is installed, a file it takes must come out exactly as urdf-rs reads it;
//! and the plain files it exists for must be taken, not left to urdf-rs.

use std::path::{Path, PathBuf};

use rrt_planner::fuzzing::readers_agree;

mod support;
use rrt_planner::robot::both_readers;

fn files_under(dir: &Path, keep: &dyn Fn(&Path) -> bool, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for path in entries.filter_map(Result::ok).map(|e| e.path()) {
        if path.is_dir() {
            if path
                .file_name()
                .is_some_and(|n| n != "target" && n != ".git")
            {
                files_under(&path, keep, out);
            }
        } else if keep(&path) {
            out.push(path);
        }
    }
}

fn check(files: &[PathBuf]) -> usize {
    let mut taken = 0;
    for f in files {
        let text = String::from_utf8_lossy(&std::fs::read(f).expect("readable file")).into_owned();
        let agreed = std::panic::catch_unwind(|| readers_agree(&text));
        assert!(agreed.is_ok(), "readers disagree on {}", f.display());
        taken += usize::from(both_readers(&text).is_some());
    }
    taken
}

#[test]
fn the_direct_reader_reads_every_repository_urdf_and_the_fuzz_corpus_as_urdf_rs_does() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut urdfs = Vec::new();
    files_under(
        root,
        &|p| p.extension().is_some_and(|e| e == "urdf"),
        &mut urdfs,
    );
    assert!(urdfs.len() > 20, "{} URDFs", urdfs.len());
    let mut corpus = Vec::new();
    for dir in ["fuzz/corpus/urdf_text", "fuzz/regressions/urdf_text"] {
        files_under(&root.join(dir), &|p| p.is_file(), &mut corpus);
    }
    assert!(corpus.len() > 100, "{} corpus files", corpus.len());
    let taken = check(&urdfs);
    check(&corpus);
    // The shipped models are the plain files the reader is for.
    for model in ["urdf/mainshaft.urdf", "urdf/case.urdf"] {
        let text = std::fs::read_to_string(root.join(model)).expect("model");
        assert!(both_readers(&text).is_some(), "{model} left to urdf-rs");
    }
    assert!(
        taken * 2 > urdfs.len(),
        "only {taken} of {} taken",
        urdfs.len()
    );
}

#[test]
fn the_direct_reader_reads_example_robot_data_as_urdf_rs_does() {
    let Some(dir) = support::example_robot_data().map(|d| d.join("robots")) else {
        println!("skipped: example-robot-data not installed");
        return;
    };
    let mut urdfs = Vec::new();
    files_under(
        &dir,
        &|p| p.extension().is_some_and(|e| e == "urdf"),
        &mut urdfs,
    );
    assert!(!urdfs.is_empty(), "no URDFs under {}", dir.display());
    let taken = check(&urdfs);
    println!(
        "example-robot-data: {taken} of {} URDFs read directly",
        urdfs.len()
    );
    // Real robots (xacro output, comments, materials, joints of every
    // kind) are what the reader is for.
    assert!(
        taken * 2 > urdfs.len(),
        "only {taken} of {} taken",
        urdfs.len()
    );
}
