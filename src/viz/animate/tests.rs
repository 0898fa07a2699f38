//! The animation's frame count, size and timing, and (ignored) timings.

use std::sync::atomic::{AtomicUsize, Ordering};

use super::*;
use crate::viz::test_scene;

fn decode(file: &Path) -> (u16, u16, usize, Vec<u16>) {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::Indexed);
    let mut dec = opts
        .read_info(File::open(file).expect("open gif"))
        .expect("gif header");
    let (w, h) = (dec.width(), dec.height());
    let mut delays = Vec::new();
    while let Some(frame) = dec.read_next_frame().expect("frame decodes") {
        assert_eq!((frame.width, frame.height), (w, h));
        delays.push(frame.delay);
    }
    (w, h, delays.len(), delays)
}

#[test]
fn gif_has_the_clamped_frame_count() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = test_scene::scene();
    let path = test_scene::path();
    let info = FigureInfo {
        title: "rrt-connect, seed 7".to_string(),
    };
    let calls = AtomicUsize::new(0);
    let tick = || {
        calls.fetch_add(1, Ordering::Relaxed);
    };
    let file = dir.path().join("path.gif");
    let t0 = std::time::Instant::now();
    // Asking for fewer than the minimum gives the minimum.
    let r = Renderer::new(2).expect("renderer");
    let n = r
        .write_gif(&file, &scene, &path, View::Iso, 10, &info, &tick)
        .expect("gif");
    eprintln!("gif ({n} frames): {:?}", t0.elapsed());
    assert_eq!(n, MIN_FRAMES);
    assert_eq!(calls.load(Ordering::Relaxed), MIN_FRAMES);
    let (w, h, count, delays) = decode(&file);
    assert_eq!((w, h), (GIF_WIDTH, GIF_HEIGHT));
    assert_eq!(count, MIN_FRAMES);
    assert!(delays.iter().all(|&d| d == FRAME_DELAY));
    if let Ok(keep) = std::env::var("VIZ_KEEP") {
        let _ = std::fs::create_dir_all(&keep);
        let _ = std::fs::copy(&file, Path::new(&keep).join("path_iso.gif"));
    }
}

#[test]
fn gif_frame_count_is_clamped_above_and_needs_a_path() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = test_scene::scene();
    // Small frames keep this quick; the count is clamped to the maximum.
    let path = test_scene::path();
    let file = dir.path().join("yz.gif");
    let r = Renderer::new(2).expect("renderer");
    let n = write_gif_sized(
        &r,
        &file,
        &scene,
        &path,
        View::Yz,
        1000,
        &FigureInfo::default(),
        &|| {},
        (200, 150),
    )
    .expect("gif");
    assert_eq!(n, MAX_FRAMES);
    let (w, h, count, _) = decode(&file);
    assert_eq!((w, h, count), (200, 150, MAX_FRAMES));
    // In range: as asked.
    let n = write_gif_sized(
        &r,
        &file,
        &scene,
        &path,
        View::Xy,
        77,
        &FigureInfo::default(),
        &|| {},
        (200, 150),
    )
    .expect("gif");
    assert_eq!((n, decode(&file).2), (77, 77));

    let err = r
        .write_gif(
            &file,
            &scene,
            &PathView { poses: Vec::new() },
            View::Xy,
            90,
            &FigureInfo::default(),
            &|| {},
        )
        .expect_err("no poses");
    assert!(matches!(err, VizError::EmptyPath { .. }));
}

/// Timings in a release build: `cargo test --release -- --ignored
/// --nocapture timings`. With VIZ_KEEP set, also keeps the outputs and
/// frame 30 of the GIF as a PNG.
#[test]
#[ignore]
fn timings() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = test_scene::scene();
    let path = test_scene::path();
    let info = FigureInfo {
        title: "rrt-connect, seed 7, 23 ms, path 0.61 m".to_string(),
    };
    let r = Renderer::new(0).expect("renderer");
    let t = std::time::Instant::now();
    r.write_figures(dir.path(), &scene, &path, &test_scene::search(), &info)
        .expect("figures");
    eprintln!("8 figure files: {:?}", t.elapsed());
    for view in View::ALL {
        let file = dir.path().join(format!("{view}.gif"));
        let t = std::time::Instant::now();
        let n = r
            .write_gif(&file, &scene, &path, view, 90, &info, &|| {})
            .expect("gif");
        eprintln!(
            "{view} GIF, {n} frames: {:?}, {} kB",
            t.elapsed(),
            std::fs::metadata(&file)
                .map(|m| m.len() / 1024)
                .unwrap_or(0)
        );
        if let Ok(keep) = std::env::var("VIZ_KEEP") {
            let _ = std::fs::create_dir_all(&keep);
            let _ = std::fs::copy(&file, Path::new(&keep).join(format!("path_{view}.gif")));
            let mut opts = gif::DecodeOptions::new();
            opts.set_color_output(gif::ColorOutput::RGBA);
            let mut dec = opts
                .read_info(File::open(&file).expect("open"))
                .expect("info");
            for k in 0..30 {
                let frame = dec.read_next_frame().expect("frame").expect("exists");
                if k == 29 {
                    let img = image::RgbaImage::from_raw(
                        u32::from(frame.width),
                        u32::from(frame.height),
                        frame.buffer.to_vec(),
                    )
                    .expect("rgba");
                    img.save(Path::new(&keep).join(format!("gif_{view}_frame30.png")))
                        .expect("save");
                }
            }
        }
    }
    let t = std::time::Instant::now();
    crate::viz::write_glb(&dir.path().join("s.glb"), &scene, &path).expect("glb");
    eprintln!("GLB: {:?}", t.elapsed());
}
