//! Same scene, same files: every picture output is byte-identical however
//! many threads render it and however often it is written.

use std::path::Path;

use super::animate::write_gif_sized;
use super::{FigureInfo, Renderer, View, test_scene, write_glb};

/// Every output file of one run, by name, in a fixed order.
fn outputs(threads: usize, dir: &Path) -> Vec<(String, Vec<u8>)> {
    let r = Renderer::new(threads).expect("renderer");
    let (scene, path, search) = (
        test_scene::scene(),
        test_scene::path(),
        test_scene::search(),
    );
    let info = FigureInfo {
        title: "rrt-connect, seed 7".to_string(),
    };
    let mut files = r
        .write_figures(&dir.join("figs"), &scene, &path, &search, &info)
        .expect("figures");
    let gif = dir.join("path.gif");
    write_gif_sized(
        &r,
        &gif,
        &scene,
        &path,
        View::Iso,
        60,
        &info,
        &|| {},
        (160, 120),
    )
    .expect("gif");
    let glb = dir.join("scene.glb");
    write_glb(&glb, &scene, &path).expect("glb");
    files.extend([gif, glb]);
    files
        .iter()
        .map(|f| {
            let name = f.strip_prefix(dir).unwrap_or(f).display().to_string();
            (name, std::fs::read(f).expect("read"))
        })
        .collect()
}

#[test]
fn pictures_are_byte_identical_across_runs_and_thread_counts() {
    let (a, b) = (
        tempfile::tempdir().expect("dir"),
        tempfile::tempdir().expect("dir"),
    );
    let one = outputs(1, a.path());
    let two = outputs(3, b.path());
    assert_eq!(one.len(), 10);
    for ((name, x), (other, y)) in one.iter().zip(&two) {
        assert_eq!(name, other);
        assert!(x == y, "{name} differs between runs");
    }
}

#[test]
fn a_renderer_has_the_threads_asked_for_and_refuses_a_non_font() {
    assert_eq!(Renderer::new(3).expect("renderer").threads(), 3);
    assert!(Renderer::new(0).expect("renderer").threads() >= 1);
    let err = Renderer::with_font(b"not a font".to_vec(), 1).expect_err("bad font");
    assert!(matches!(err, super::VizError::Font { .. }), "{err}");
}
