//! Axes with millimetre ticks: a grid with labelled left and bottom axes
//! for the flat views, three labelled edges of the framing box for the iso
//! view.

use nalgebra::Point3;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::bounds::Aabb;
use super::camera::PixelMap;
use super::camera::{Camera, View};
use super::raster::{Chart, DrawResult};
use super::text::{Label, Typeface};

/// A "nice" tick step (1, 2, 2.5 or 5 times a power of ten) giving about
/// `target` intervals over `span`.
pub(crate) fn nice_step(span: f64, target: f64) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let raw = span / target.max(1.0);
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let k = if norm <= 1.0 {
        1.0
    } else if norm <= 2.0 {
        2.0
    } else if norm <= 2.5 {
        2.5
    } else if norm <= 5.0 {
        5.0
    } else {
        10.0
    };
    k * mag
}

pub(crate) fn ticks(lo: f64, hi: f64, target: f64) -> Vec<f64> {
    let step = nice_step(hi - lo, target);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last.max(first - 1))
        .map(|k| k as f64 * step)
        .collect()
}

pub(crate) fn fmt_mm(v: f64) -> String {
    let r = if v.abs() < 1e-9 { 0.0 } else { v };
    if (r - r.round()).abs() < 1e-6 {
        format!("{:.0}", r)
    } else {
        format!("{:.1}", r)
    }
}

/// Grid, axis lines, ticks and labels of a flat view. `map` takes projected
/// millimetres to pixels of `root`; `u` and `v` are the visible ranges; the
/// labels go into the `left` and `below` pixel bands outside the plot.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw_flat_axes<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    face: &Typeface,
    view: View,
    map: &PixelMap,
    u: (f64, f64),
    v: (f64, f64),
    (left, below): (i32, i32),
    s: f64,
) -> DrawResult<DB> {
    let px = |d: f64| (d * s).round().max(1.0) as i32;
    let (x0, _) = map.map((u.0, v.0));
    let (x1, _) = map.map((u.1, v.0));
    let (_, y0) = map.map((u.0, v.1));
    let (_, y1) = map.map((u.0, v.0));
    let (x0, x1, y0, y1) = (
        x0.round() as i32,
        x1.round() as i32,
        y0.round() as i32,
        y1.round() as i32,
    );
    let grid = RGBColor(226, 226, 226).stroke_width(1);
    let ink = BLACK.stroke_width(1);
    let tick_font = face.style((15.0 * s).max(6.0));
    let name_font = face.style((18.0 * s).max(6.0));
    let across = ticks(u.0, u.1, 8.0);
    let down = ticks(v.0, v.1, 6.0);
    for &t in &across {
        let x = map.map((t, v.0)).0.round() as i32;
        root.draw(&PathElement::new(vec![(x, y0), (x, y1)], grid))?;
    }
    for &t in &down {
        let y = map.map((u.0, t)).1.round() as i32;
        root.draw(&PathElement::new(vec![(x0, y), (x1, y)], grid))?;
    }
    root.draw(&PathElement::new(vec![(x0, y0), (x0, y1), (x1, y1)], ink))?;
    let top_centre = Pos::new(HPos::Center, VPos::Top);
    for &t in &across {
        let x = map.map((t, v.0)).0.round() as i32;
        root.draw(&PathElement::new(vec![(x, y1), (x, y1 + px(5.0))], ink))?;
        let label = Label::new((x, y1 + px(8.0)), fmt_mm(t), tick_font.anchor(top_centre));
        root.draw(&label)?;
    }
    let right_middle = Pos::new(HPos::Right, VPos::Center);
    for &t in &down {
        let y = map.map((u.0, t)).1.round() as i32;
        root.draw(&PathElement::new(vec![(x0 - px(5.0), y), (x0, y)], ink))?;
        let label = Label::new((x0 - px(8.0), y), fmt_mm(t), tick_font.anchor(right_middle));
        root.draw(&label)?;
    }
    let (x_name, y_name) = match view {
        View::Yz => ("y [mm]", "z [mm]"),
        _ => ("x [mm]", "y [mm]"),
    };
    let centred = Pos::new(HPos::Center, VPos::Center);
    let bottom = (((x0 + x1) / 2), y1 + below - px(14.0));
    root.draw(&Label::new(bottom, x_name, name_font.anchor(centred)))?;
    let side = (x0 - left + px(14.0), (y0 + y1) / 2);
    root.draw(&Label::new(
        side,
        y_name,
        name_font.anchor(centred).upright(),
    ))?;
    Ok(())
}

/// Axes for the iso view: three edges of the frame box with millimetre
/// ticks, like a 3-D plot's axes, and the box itself faintly.
pub(crate) fn draw_box_axes<DB: DrawingBackend>(
    chart: &Chart<'_, DB>,
    face: &Typeface,
    cam: &Camera,
    b: &Aabb,
    px_per_mm: f64,
    s: f64,
) -> DrawResult<DB> {
    let area = chart.plotting_area();
    let corners = b.corners();
    // The 12 edges: corner index pairs differing in one bit (bit 0 = x, 1 =
    // y, 2 = z).
    let mut edges: [Vec<(usize, usize)>; 3] = Default::default();
    for i in 0..8usize {
        for (axis, list) in edges.iter_mut().enumerate() {
            let j = i | (1 << axis);
            if j != i {
                list.push((i, j));
            }
        }
    }
    let faint = RGBColor(200, 200, 200).stroke_width(1);
    for list in &edges {
        for &(i, j) in list {
            area.draw(&PathElement::new(
                vec![cam.uv(&corners[i]), cam.uv(&corners[j])],
                faint,
            ))?;
        }
    }

    let centre = Point3::from((b.min.coords + b.max.coords) / 2.0);
    let (cu, cv) = cam.uv(&centre);
    let mid = |e: (usize, usize)| Point3::from((corners[e.0].coords + corners[e.1].coords) / 2.0);
    let depth = |e: (usize, usize)| cam.depth(&mid(e));
    let screen_u = |e: (usize, usize)| cam.uv(&mid(e)).0;
    let pick = |axis: usize| -> Option<(usize, usize)> {
        let list = &edges[axis];
        if axis == 2 {
            // The leftmost vertical edge, the nearer one on a tie.
            list.iter().copied().min_by(|a, b| {
                screen_u(*a)
                    .total_cmp(&screen_u(*b))
                    .then(depth(*a).total_cmp(&depth(*b)))
            })
        } else {
            // The nearer of the two bottom edges.
            list.iter()
                .copied()
                .filter(|&(i, _)| i & 4 == 0)
                .min_by(|a, b| depth(*a).total_cmp(&depth(*b)))
        }
    };

    let axis_colour = RGBColor(60, 60, 60);
    let centred = Pos::new(HPos::Center, VPos::Center);
    let tick_font = face
        .style((14.0 * s).max(6.0))
        .colour(axis_colour)
        .anchor(centred);
    let name_font = face.style((18.0 * s).max(6.0)).anchor(centred);
    for (axis, name) in ["x [mm]", "y [mm]", "z [mm]"].into_iter().enumerate() {
        let Some(e) = pick(axis) else { continue };
        let (p0, p1) = (corners[e.0], corners[e.1]);
        let (a, bq) = (cam.uv(&p0), cam.uv(&p1));
        area.draw(&PathElement::new(vec![a, bq], axis_colour.stroke_width(2)))?;
        // Outward direction on screen, in pixels (screen y grows down).
        let (du, dv) = (bq.0 - a.0, bq.1 - a.1);
        let len = du.hypot(dv);
        let (eu, ev) = if len > 0.0 {
            (du / len, dv / len)
        } else {
            (1.0, 0.0)
        };
        let (mu, mv) = ((a.0 + bq.0) / 2.0 - cu, (a.1 + bq.1) / 2.0 - cv);
        let along = mu * eu + mv * ev;
        let (mut ou, mut ov) = (mu - along * eu, mv - along * ev);
        let ol = ou.hypot(ov);
        if ol > 1e-9 {
            ou /= ol;
            ov /= ol;
        } else {
            (ou, ov) = (-ev, eu);
        }
        let off = |dist: f64| {
            (
                (ou * dist * s).round() as i32,
                (-ov * dist * s).round() as i32,
            )
        };

        let (lo, hi) = (1000.0 * p0[axis], 1000.0 * p1[axis]);
        let span_px = len * px_per_mm;
        let target = (span_px / (90.0 * s)).clamp(2.0, 8.0);
        for t in ticks(lo.min(hi), lo.max(hi), target) {
            let mut p = p0;
            p[axis] = t / 1000.0;
            let at = cam.uv(&p);
            area.draw(
                &(EmptyElement::at(at)
                    + PathElement::new(vec![(0, 0), off(8.0)], axis_colour.stroke_width(1))),
            )?;
            area.draw(&Label::new(at, fmt_mm(t), tick_font).shifted(off(24.0)))?;
        }
        let m = ((a.0 + bq.0) / 2.0, (a.1 + bq.1) / 2.0);
        area.draw(&Label::new(m, name, name_font).shifted(off(56.0)))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_nice() {
        assert_eq!(nice_step(300.0, 6.0), 50.0);
        assert_eq!(nice_step(12.0, 6.0), 2.0);
        assert_eq!(
            ticks(-149.0, 151.0, 6.0),
            vec![-100.0, -50.0, 0.0, 50.0, 100.0, 150.0]
        );
    }
}
