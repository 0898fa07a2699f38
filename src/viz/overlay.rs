//! What is drawn over the solids: polylines (path, tree edges), markers with
//! optional labels (samples, nodes, start, goal) and the animation's
//! progress bar.

use nalgebra::Point3;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::camera::Camera;
use super::raster::{DrawResult, Plane, Rgb, rgb};
use super::scene::{PathView, Scene};
use super::text::{Label, Typeface};

pub(crate) const PATH_COLOUR: Rgb = (220, 20, 60);
pub(crate) const START_COLOUR: Rgb = (40, 170, 60);
pub(crate) const GOAL_COLOUR: Rgb = (150, 40, 200);

#[derive(Debug, Clone)]
pub(crate) struct Polyline {
    pub points: Vec<Point3<f64>>,
    pub colour: Rgb,
    pub alpha: f64,
    pub width: u32,
}

/// The symbol of a marker or a legend entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Glyph {
    Fill,
    Line,
    Cross,
    Circle,
    Triangle,
}

#[derive(Debug, Clone)]
pub(crate) struct Marker {
    pub at: Point3<f64>,
    pub glyph: Glyph,
    pub colour: Rgb,
    /// Half-size in pixels (before the picture's scale).
    pub size: f64,
    pub label: Option<String>,
}

/// Start and goal markers and the centre polyline of a path.
pub(crate) fn path_overlays(
    scene: &Scene,
    path: &PathView,
    alpha: f64,
) -> (Vec<Polyline>, Vec<Marker>) {
    let centres: Vec<_> = path.poses.iter().map(|p| p * scene.robot_centre).collect();
    let (Some(first), Some(last)) = (centres.first().copied(), centres.last().copied()) else {
        return (Vec::new(), Vec::new());
    };
    let lines = vec![Polyline {
        points: centres,
        colour: PATH_COLOUR,
        alpha,
        width: 3,
    }];
    let markers = vec![
        Marker {
            at: first,
            glyph: Glyph::Circle,
            colour: START_COLOUR,
            size: 7.0,
            label: Some("start".to_string()),
        },
        Marker {
            at: last,
            glyph: Glyph::Triangle,
            colour: GOAL_COLOUR,
            size: 8.0,
            label: Some("goal".to_string()),
        },
    ];
    (lines, markers)
}

pub(crate) fn draw_line<DB: DrawingBackend>(
    area: &Plane<DB>,
    cam: &Camera,
    line: &Polyline,
    s: f64,
) -> DrawResult<DB> {
    let pts: Vec<(f64, f64)> = line.points.iter().map(|p| cam.uv(p)).collect();
    if pts.len() < 2 {
        return Ok(());
    }
    let width = ((f64::from(line.width) * s).round() as u32).max(1);
    area.draw(&PathElement::new(
        pts,
        rgb(line.colour).mix(line.alpha).stroke_width(width),
    ))
}

pub(crate) fn draw_marker<DB: DrawingBackend>(
    area: &Plane<DB>,
    face: &Typeface,
    cam: &Camera,
    m: &Marker,
    s: f64,
) -> DrawResult<DB> {
    let at = cam.uv(&m.at);
    let r = (m.size * s).round().max(1.0) as i32;
    let c = rgb(m.colour);
    let edge = BLACK.stroke_width(((1.5 * s).round() as u32).max(1));
    match m.glyph {
        Glyph::Cross => area.draw(&Cross::new(
            at,
            r,
            c.stroke_width(((1.6 * s) as u32).max(1)),
        ))?,
        Glyph::Circle => {
            area.draw(&Circle::new(at, r, c.filled()))?;
            area.draw(&Circle::new(at, r, edge))?;
        }
        Glyph::Triangle => {
            area.draw(&TriangleMarker::new(at, r + 1, c.filled()))?;
        }
        Glyph::Fill => area.draw(&Rectangle::new([at, at], c.filled()))?,
        Glyph::Line => {}
    }
    if let Some(label) = &m.label {
        let style = face
            .style((17.0 * s).max(6.0))
            .anchor(Pos::new(HPos::Left, VPos::Center));
        let off = r + (6.0 * s) as i32;
        area.draw(&Label::new(at, label.clone(), style).shifted((off, -off)))?;
    }
    Ok(())
}

/// "frame k/n" with a bar, in the top-left corner of `area`.
pub(crate) fn draw_progress<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    face: &Typeface,
    k: usize,
    n: usize,
    s: f64,
) -> DrawResult<DB> {
    let px = |v: f64| (v * s).round() as i32;
    let (x0, y0) = (px(12.0), px(12.0));
    let (bw, bh) = (px(220.0).max(20), px(16.0).max(4));
    let frac = if n == 0 { 0.0 } else { k as f64 / n as f64 };
    area.draw(&Rectangle::new(
        [
            (x0 - px(6.0), y0 - px(6.0)),
            (x0 + bw + px(140.0), y0 + bh + px(6.0)),
        ],
        WHITE.mix(0.85).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [
            (x0, y0),
            (x0 + (f64::from(bw) * frac).round() as i32, y0 + bh),
        ],
        RGBColor(40, 110, 200).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + bw, y0 + bh)],
        BLACK.stroke_width(1),
    ))?;
    let style = face
        .style((16.0 * s).max(6.0))
        .anchor(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Label::new(
        (x0 + bw + px(10.0), y0 + bh / 2),
        format!("frame {k}/{n}"),
        style,
    ))
}
