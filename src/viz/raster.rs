//! The rasteriser: flat-shaded faces painted back to front (painter's
//! algorithm) as 2-D polygons, either as plotters polygons (vector output)
//! or with our own seam-free scanline fill (bitmaps).

use nalgebra::{Point3, Vector3};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::camera::{AMBIENT, Camera, PixelMap, light_dir};
use super::tessellate::Face;

/// An 8-bit sRGB colour.
pub(crate) type Rgb = (u8, u8, u8);

pub(crate) type DrawResult<DB> =
    Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;
pub(crate) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
pub(crate) type Plane<DB> = DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

pub(crate) fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

pub(crate) fn scaled(c: Rgb, k: f64) -> RGBColor {
    let f = |x: u8| (f64::from(x) * k).round().clamp(0.0, 255.0) as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

/// One face ready to paint, in world coordinates. Faces turned away from
/// the camera are skipped: every primitive is convex, so its front faces
/// cover its outline exactly once and a translucent solid is one layer.
#[derive(Debug, Clone)]
pub(crate) struct PaintFace {
    pub verts: Vec<Point3<f64>>,
    pub normal: Vector3<f64>,
    pub colour: Rgb,
    pub alpha: f64,
    pub outline: bool,
    /// Faces of one convex shape that are painted as a single polygon (its
    /// projected outline) instead of facet by facet: for faint ghosts, whose
    /// facet seams would otherwise show as stripes.
    pub group: Option<u32>,
}

impl PaintFace {
    pub fn from_face(f: &Face, colour: Rgb, alpha: f64, group: Option<u32>) -> PaintFace {
        PaintFace {
            verts: f.verts.clone(),
            normal: f.normal,
            colour,
            alpha,
            outline: f.outline,
            group,
        }
    }
}

/// How faces are filled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fill {
    /// plotters polygons (vector output).
    Polygons,
    /// Our own scanline fill with pixel-centre sampling, so faces that share
    /// an edge never both cover a pixel: translucent curved surfaces show no
    /// seams. Only for bitmap backends, whose filled rectangles are
    /// half-open.
    Spans,
}

/// Convex hull (counter-clockwise) of 2-D points.
pub(crate) fn convex_hull(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.retain(|p| p.0.is_finite() && p.1.is_finite());
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// What the painter paints, farthest first.
enum Item<'a> {
    Face(&'a PaintFace),
    /// A ghost shape: its outline, and the feature edges of its front faces.
    Ghost {
        first: &'a PaintFace,
        hull: Vec<(f64, f64)>,
        rings: Vec<&'a PaintFace>,
    },
}

/// Fills polygons the chosen way.
pub(crate) struct Painter<'r, DB: DrawingBackend> {
    pub root: &'r DrawingArea<DB, Shift>,
    pub fill: Fill,
    pub to_px: PixelMap,
}

impl<DB: DrawingBackend> Painter<'_, DB> {
    fn polygon(&self, area: &Plane<DB>, pts: Vec<(f64, f64)>, colour: RGBAColor) -> DrawResult<DB> {
        match self.fill {
            Fill::Polygons => area.draw(&Polygon::new(pts, colour.filled())),
            Fill::Spans => {
                let px: Vec<(f64, f64)> = pts.into_iter().map(|p| self.to_px.map(p)).collect();
                fill_spans(self.root, &px, colour)
            }
        }
    }
}

/// Scanline fill of a simple polygon in pixel coordinates: pixel (x, y) is
/// covered when its centre is inside (even-odd, half-open), so polygons that
/// share an edge partition the pixels between them exactly. Each edge's
/// crossing is computed from its endpoints in a fixed order, so both faces of
/// a shared edge agree bit for bit.
pub(crate) fn fill_spans<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    poly: &[(f64, f64)],
    colour: RGBAColor,
) -> DrawResult<DB> {
    if poly.len() < 3 || poly.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
        return Ok(());
    }
    let (w, h) = root.dim_in_pixel();
    let (lo, hi) = poly
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let y0 = ((lo - 0.5).ceil().max(0.0)) as i32;
    let y1 = ((hi - 0.5).ceil().min(f64::from(h))) as i32;
    let style = colour.filled();
    let mut xs: Vec<f64> = Vec::with_capacity(8);
    for y in y0..y1 {
        let yc = f64::from(y) + 0.5;
        xs.clear();
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let (p, q) = if (a.1, a.0) <= (b.1, b.0) {
                (a, b)
            } else {
                (b, a)
            };
            if p.1 <= yc && yc < q.1 {
                xs.push(p.0 + (yc - p.1) * (q.0 - p.0) / (q.1 - p.1));
            }
        }
        xs.sort_by(f64::total_cmp);
        for pair in xs.chunks_exact(2) {
            let xa = ((pair[0] - 0.5).ceil().max(0.0)) as i32;
            let xb = ((pair[1] - 0.5).ceil().min(f64::from(w))) as i32;
            if xb > xa {
                root.draw(&Rectangle::new([(xa, y), (xb, y + 1)], style))?;
            }
        }
    }
    Ok(())
}

/// Flat-shaded faces, farthest first.
pub(crate) fn draw_faces<DB: DrawingBackend>(
    chart: &Chart<'_, DB>,
    painter: &Painter<'_, DB>,
    cam: &Camera,
    faces: &[PaintFace],
) -> DrawResult<DB> {
    let light = light_dir();
    let depth =
        |f: &PaintFace| f.verts.iter().map(|p| cam.depth(p)).sum::<f64>() / f.verts.len() as f64;
    let front = |f: &&PaintFace| f.verts.len() >= 3 && f.normal.dot(&cam.fwd) <= 1e-9;
    let mut items: Vec<(f64, Item<'_>)> = Vec::with_capacity(faces.len());
    let mut groups: std::collections::BTreeMap<u32, Vec<&PaintFace>> = Default::default();
    for f in faces {
        match f.group {
            Some(g) => groups.entry(g).or_default().push(f),
            None if front(&f) => items.push((depth(f), Item::Face(f))),
            None => {}
        }
    }
    for list in groups.into_values() {
        let Some(first) = list.first().copied() else {
            continue;
        };
        let d = list.iter().map(|f| depth(f)).sum::<f64>() / list.len() as f64;
        let hull = convex_hull(
            list.iter()
                .flat_map(|f| f.verts.iter().map(|p| cam.uv(p)))
                .collect(),
        );
        let rings = list
            .iter()
            .copied()
            .filter(|f| f.outline && front(f))
            .collect();
        items.push((d, Item::Ghost { first, hull, rings }));
    }
    items.sort_by(|a, b| b.0.total_cmp(&a.0));

    let area = chart.plotting_area();
    let ring = |f: &PaintFace| {
        let mut pts: Vec<(f64, f64)> = f.verts.iter().map(|p| cam.uv(p)).collect();
        pts.push(pts[0]);
        pts
    };
    for (_, item) in items {
        match item {
            Item::Face(f) => {
                let k = AMBIENT + (1.0 - AMBIENT) * f.normal.dot(&light).max(0.0);
                let pts: Vec<(f64, f64)> = f.verts.iter().map(|p| cam.uv(p)).collect();
                painter.polygon(area, pts, scaled(f.colour, k).mix(f.alpha))?;
                if f.outline {
                    area.draw(&PathElement::new(
                        ring(f),
                        scaled(f.colour, 0.45 * k).mix((f.alpha * 1.6).min(1.0)),
                    ))?;
                }
            }
            Item::Ghost { first, hull, rings } => {
                if hull.len() >= 3 {
                    let mut closed = hull.clone();
                    closed.push(hull[0]);
                    painter.polygon(area, hull, scaled(first.colour, 0.95).mix(first.alpha))?;
                    area.draw(&PathElement::new(
                        closed,
                        scaled(first.colour, 0.5).mix((first.alpha * 2.0).min(1.0)),
                    ))?;
                }
                for f in rings {
                    area.draw(&PathElement::new(
                        ring(f),
                        scaled(f.colour, 0.5).mix((f.alpha * 1.6).min(1.0)),
                    ))?;
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_of_a_square_with_inner_points() {
        let h = convex_hull(vec![
            (0.0, 0.0),
            (1.0, 0.0),
            (0.5, 0.5),
            (1.0, 1.0),
            (0.0, 1.0),
            (0.2, 0.1),
        ]);
        assert_eq!(h, vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    }
}
