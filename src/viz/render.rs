//! The renderer behind the figures and the animation frames. A [`Renderer`]
//! owns everything drawing needs (its font and its worker threads), so the
//! library keeps no process-wide state and two renderers never interfere.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::VizError;
use super::axes::{draw_box_axes, draw_flat_axes};
use super::bounds::Aabb;
use super::camera::PixelMap;
use super::camera::{Camera, View};
use super::legend::{LegendEntry, draw_legend};
use super::overlay::{Marker, Polyline, draw_line, draw_marker, draw_progress};
use super::raster::{DrawResult, Fill, PaintFace, Painter, draw_faces};
use super::text::{Label, Typeface};

/// Draws figures and animations: holds the font text is set in and the
/// thread pool frames and figure files are rendered on.
///
/// Output does not depend on the number of threads: work is split into
/// whole files or whole frames, and results are collected in order.
pub struct Renderer {
    face: Typeface,
    pool: rayon::ThreadPool,
}

impl std::fmt::Debug for Renderer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Renderer")
            .field("threads", &self.threads())
            .finish_non_exhaustive()
    }
}

impl Renderer {
    /// A renderer with the bundled font (DejaVu Sans) and `threads` worker
    /// threads; 0 means one per available CPU
    /// ([`std::thread::available_parallelism`]).
    pub fn new(threads: usize) -> Result<Renderer, VizError> {
        let face = Typeface::bundled().map_err(|e| VizError::Font {
            message: format!("the bundled DejaVuSans.ttf: {e}"),
        })?;
        Renderer::build(face, threads)
    }

    /// Like [`Renderer::new`], with text set in the given TrueType or
    /// OpenType font instead.
    pub fn with_font(font: Vec<u8>, threads: usize) -> Result<Renderer, VizError> {
        let face = Typeface::from_bytes(font).map_err(|e| VizError::Font {
            message: e.to_string(),
        })?;
        Renderer::build(face, threads)
    }

    fn build(face: Typeface, threads: usize) -> Result<Renderer, VizError> {
        let threads = if threads == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            threads
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("viz-{i}"))
            .build()
            .map_err(|e| VizError::Threads {
                message: e.to_string(),
            })?;
        Ok(Renderer { face, pool })
    }

    /// Number of worker threads.
    pub fn threads(&self) -> usize {
        self.pool.current_num_threads()
    }

    pub(crate) fn pool(&self) -> &rayon::ThreadPool {
        &self.pool
    }

    /// Draws the picture on `root` (any plotters backend), `root` being the
    /// whole drawing surface.
    pub(crate) fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        pic: &Picture,
        fill: Fill,
    ) -> DrawResult<DB> {
        draw_picture(root, &self.face, pic, fill)
    }
}

/// Everything one picture shows.
#[derive(Debug, Clone)]
pub(crate) struct Picture {
    pub view: View,
    pub title: String,
    /// World region that must be in frame.
    pub frame: Aabb,
    pub faces: Vec<PaintFace>,
    pub lines: Vec<Polyline>,
    pub markers: Vec<Marker>,
    pub legend: Vec<LegendEntry>,
    /// (frame number from 1, frame count) for the animation's corner.
    pub progress: Option<(usize, usize)>,
    /// Sizes of text, margins and markers relative to a 1200 x 900 figure.
    pub scale: f64,
}

/// Title, axes, faces back to front, lines, markers, legend, progress bar.
fn draw_picture<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    face: &Typeface,
    pic: &Picture,
    fill: Fill,
) -> DrawResult<DB> {
    let s = pic.scale;
    let px = |v: f64| (v * s).round().max(1.0) as i32;

    root.fill(&WHITE)?;
    let (w, _h) = root.dim_in_pixel();
    let title_h = px(44.0).max(12) as u32;
    let (title_area, body) = root.split_vertically(title_h);
    let title_style = face
        .style((24.0 * s).max(6.0))
        .anchor(Pos::new(HPos::Center, VPos::Center));
    title_area.draw(&Label::new(
        (w as i32 / 2, title_h as i32 / 2),
        pic.title.clone(),
        title_style,
    ))?;

    let cam = Camera::new(pic.view);
    let flat_view = pic.view != View::Iso;
    let (below, left) = if flat_view {
        (px(52.0), px(78.0))
    } else {
        (0, 0)
    };
    let margin = px(16.0);
    let build = |u: std::ops::Range<f64>, v: std::ops::Range<f64>| {
        ChartBuilder::on(&body)
            .margin(margin)
            .margin_top(px(4.0))
            .x_label_area_size(below)
            .y_label_area_size(left)
            .build_cartesian_2d(u, v)
    };

    // Equal millimetres per pixel on both axes, the frame centred.
    let (pw, ph) = {
        let probe = build(0.0..1.0, 0.0..1.0)?;
        probe.plotting_area().dim_in_pixel()
    };
    let frame = pic.frame.padded(0.0);
    let (mut u0, mut u1, mut v0, mut v1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for c in frame.corners() {
        let (u, v) = cam.uv(&c);
        u0 = u0.min(u);
        u1 = u1.max(u);
        v0 = v0.min(v);
        v1 = v1.max(v);
    }
    // Room for the iso view's own axis labels.
    let pad = if flat_view { 12.0 * s } else { 85.0 * s };
    let avail_w = (f64::from(pw) - 2.0 * pad).max(10.0);
    let avail_h = (f64::from(ph) - 2.0 * pad).max(10.0);
    let px_per_mm = (avail_w / (u1 - u0).max(1e-6)).min(avail_h / (v1 - v0).max(1e-6));
    let (uc, vc) = ((u0 + u1) / 2.0, (v0 + v1) / 2.0);
    let hu = f64::from(pw) / px_per_mm / 2.0;
    let hv = f64::from(ph) / px_per_mm / 2.0;
    let (u, v) = ((uc - hu, uc + hu), (vc - hv, vc + hv));
    let chart = build(u.0..u.1, v.0..v.1)?;
    let to_px = PixelMap::new(&chart, u, v);

    if flat_view {
        draw_flat_axes(root, face, pic.view, &to_px, u, v, (left, below), s)?;
    } else {
        draw_box_axes(&chart, face, &cam, &frame, px_per_mm, s)?;
    }

    let painter = Painter { root, fill, to_px };
    draw_faces(&chart, &painter, &cam, &pic.faces)?;

    let area = chart.plotting_area();
    for line in &pic.lines {
        draw_line(area, &cam, line, s)?;
    }
    for m in &pic.markers {
        draw_marker(area, face, &cam, m, s)?;
    }
    let plot = area.strip_coord_spec();
    draw_legend(&plot, face, &pic.legend, s)?;
    if let Some((k, n)) = pic.progress {
        draw_progress(&plot, face, k, n, s)?;
    }
    Ok(())
}
