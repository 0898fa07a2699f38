//! An animated GIF of the part moving along its path, drawn with the figure
//! renderer from one fixed camera.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use plotters::prelude::*;
use rayon::prelude::*;

use super::figures::{FIGURE_WIDTH, draw_error};
use super::motion::{arc_lengths, pose_at};
use super::overlay::path_overlays;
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
mod tests;
