//! The legend box in the top-right corner of a figure: one row per entry, a
//! swatch or symbol and its text.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::overlay::Glyph;
use super::raster::{DrawResult, Rgb, rgb};
use super::text::{Label, Typeface};

#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LegendEntry {
    pub label: String,
    pub colour: Rgb,
    pub alpha: f64,
    pub glyph: Glyph,
}

/// Draws the entries in a box at the top-right corner of `area` (the
/// plotting area), sizes relative to a 1200 x 900 figure times `s`.
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    face: &Typeface,
    entries: &[LegendEntry],
    s: f64,
) -> DrawResult<DB> {
    if entries.is_empty() {
        return Ok(());
    }
    let px = |v: f64| (v * s).round().max(1.0) as i32;
    let style = face
        .style((15.0 * s).max(6.0))
        .anchor(Pos::new(HPos::Left, VPos::Center));
    let (w, _) = area.dim_in_pixel();
    let (margin, pad, swatch, row) = (px(10.0), px(6.0), px(34.0), px(19.0));
    let text_w = entries
        .iter()
        .map(|e| style.extent(&e.label).0)
        .max()
        .unwrap_or(0);
    let box_w = pad + swatch + text_w + 2 * pad;
    let box_h = 2 * pad + row * entries.len() as i32;
    let x1 = w as i32 - margin;
    let (x0, y0) = (x1 - box_w, margin);
    area.draw(&Rectangle::new(
        [(x0, y0), (x1, y0 + box_h)],
        WHITE.mix(0.85).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(x0, y0), (x1, y0 + box_h)],
        BLACK.mix(0.4).stroke_width(1),
    ))?;
    let r = px(6.0);
    for (i, e) in entries.iter().enumerate() {
        let (x, y) = (x0 + pad, y0 + pad + row * i as i32 + row / 2);
        let colour = rgb(e.colour).mix(e.alpha.max(0.35));
        let solid = rgb(e.colour);
        let mid = (x + 3 * r / 2, y);
        match e.glyph {
            Glyph::Fill => area.draw(&Rectangle::new(
                [(x, y - r), (x + 3 * r, y + r)],
                colour.filled(),
            ))?,
            Glyph::Line => area.draw(&PathElement::new(
                vec![(x, y), (x + 3 * r, y)],
                solid.stroke_width(3),
            ))?,
            Glyph::Cross => area.draw(&Cross::new(mid, r, solid.stroke_width(2)))?,
            Glyph::Circle => area.draw(&Circle::new(mid, r, solid.filled()))?,
            Glyph::Triangle => area.draw(&TriangleMarker::new(mid, r + 1, solid.filled()))?,
        }
        area.draw(&Label::new((x + swatch, y), e.label.clone(), style))?;
    }
    Ok(())
}
