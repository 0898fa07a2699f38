//! An animated GIF of the part moving along its path, drawn with the figure
//! renderer from one fixed camera.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use plotters::prelude::*;
use rayon::prelude::*;

use super::figures::{FIGURE_WIDTH, draw_error, path_overlays};
use super::motion::{arc_lengths, pose_at};
use super::raster::Fill;
use super::render::{Picture, Renderer};
use super::scene::{PathView, Scene};
use super::solids::{ROBOT_ALPHA, Solids};
use super::tessellate::FIGURE_DETAIL;
use super::{FigureInfo, View, VizError};

/// Pixel width of the animation.
pub const GIF_WIDTH: u16 = 800;
/// Pixel height of the animation.
pub const GIF_HEIGHT: u16 = 600;
/// Fewest frames: a smaller count asked for is raised to this.
pub const MIN_FRAMES: usize = 60;
/// Most frames: a larger count asked for is lowered to this.
pub const MAX_FRAMES: usize = 150;
/// Frame delay in hundredths of a second (25 frames per second).
pub const FRAME_DELAY: u16 = 4;
/// NeuQuant speed for the per-frame palettes (1 best .. 30 fastest).
const QUANT_SPEED: i32 = 10;
/// Frames rendered before they are handed to the encoder, bounding memory.
const CHUNK: usize = 24;

impl Renderer {
    /// GIF of the part moving along the path: `frames` (clamped to
    /// [`MIN_FRAMES`]..=[`MAX_FRAMES`]) evenly spaced along the path by arc
    /// length of the poses (centre travel plus rotation times the part's
    /// radius), with a progress bar and "frame k/n" in the top-left corner.
    /// Frames are rendered in parallel on the renderer's threads and written
    /// in order; `progress` is called once per finished frame. Returns the
    /// number of frames written.
    #[allow(clippy::too_many_arguments)]
    pub fn write_gif(
        &self,
        file: &Path,
        scene: &Scene,
        path: &PathView,
        view: View,
        frames: usize,
        info: &FigureInfo,
        progress: &(dyn Fn() + Sync),
    ) -> Result<usize, VizError> {
        write_gif_sized(
            self,
            file,
            scene,
            path,
            view,
            frames,
            info,
            progress,
            (GIF_WIDTH, GIF_HEIGHT),
        )
    }
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn write_gif_sized(
    renderer: &Renderer,
    file: &Path,
    scene: &Scene,
    path: &PathView,
    view: View,
    frames: usize,
    info: &FigureInfo,
    progress: &(dyn Fn() + Sync),
    (w, h): (u16, u16),
) -> Result<usize, VizError> {
    if path.poses.is_empty() {
        return Err(VizError::EmptyPath {
            path: file.to_path_buf(),
        });
    }
    let n = frames.clamp(MIN_FRAMES, MAX_FRAMES);
    let solids = Solids::new(scene, FIGURE_DETAIL)?;

    // One camera framing for every frame: the world and the part at every
    // path pose.
    let mut frame_box = solids.world_bounds();
    for p in &path.poses {
        frame_box.union(&solids.robot_bounds(p));
    }
    let frame_box = frame_box.padded(0.05);
    let world_faces = solids.world_faces();
    let (lines, markers) = path_overlays(scene, path, 0.45);
    let cum = arc_lengths(scene, &path.poses);
    let total = cum.last().copied().unwrap_or(0.0);

    let out = File::create(file).map_err(|source| VizError::Io {
        path: file.to_path_buf(),
        source,
    })?;
    let gif_err = |source| VizError::Gif {
        path: file.to_path_buf(),
        source,
    };
    let mut encoder = gif::Encoder::new(BufWriter::new(out), w, h, &[]).map_err(gif_err)?;
    encoder.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;

    let render_frame = |k: usize| -> Result<gif::Frame<'static>, VizError> {
        let s = if n > 1 {
            total * k as f64 / (n - 1) as f64
        } else {
            0.0
        };
        let pose = pose_at(scene, &path.poses, &cum, s);
        let mut faces = world_faces.clone();
        faces.extend(solids.robot_faces(&pose, ROBOT_ALPHA, None));
        let pic = Picture {
            view,
            title: info.title.clone(),
            frame: frame_box,
            faces,
            lines: lines.clone(),
            markers: markers.clone(),
            legend: Vec::new(),
            progress: Some((k + 1, n)),
            scale: f64::from(w) / f64::from(FIGURE_WIDTH),
        };
        let mut rgb = vec![0u8; usize::from(w) * usize::from(h) * 3];
        {
            let root = BitMapBackend::with_buffer(&mut rgb, (u32::from(w), u32::from(h)))
                .into_drawing_area();
            renderer
                .draw(&root, &pic, Fill::Spans)
                .map_err(|e| draw_error(file, e))?;
            root.present().map_err(|e| draw_error(file, e))?;
        }
        let mut frame = gif::Frame::from_rgb_speed(w, h, &rgb, QUANT_SPEED);
        frame.delay = FRAME_DELAY;
        progress();
        Ok(frame)
    };

    let mut written = 0;
    for start in (0..n).step_by(CHUNK) {
        let chunk: Vec<gif::Frame<'static>> = renderer.pool().install(|| {
            (start..(start + CHUNK).min(n))
                .into_par_iter()
                .map(render_frame)
                .collect::<Result<_, _>>()
        })?;
        for frame in &chunk {
            encoder.write_frame(frame).map_err(gif_err)?;
            written += 1;
        }
    }
    let writer = encoder.into_inner().map_err(|source| VizError::Io {
        path: file.to_path_buf(),
        source,
    })?;
    writer.into_inner().map_err(|e| VizError::Io {
        path: file.to_path_buf(),
        source: e.into_error(),
    })?;
    Ok(written)
}

#[cfg(test)]
mod tests {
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

        let err = r.write_gif(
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
}

#[cfg(test)]
mod bench {
    use super::*;
    use crate::viz::test_scene;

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
}
