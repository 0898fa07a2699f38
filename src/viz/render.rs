//! The one renderer behind the figures and the animation frames: an
//! orthographic camera of our own, flat shading with a fixed light, faces
//! painted back to front (painter's algorithm) as 2-D polygons on a plotters
//! chart whose coordinates are projected millimetres, then line and marker
//! overlays, axes, legend and an optional progress bar.

use nalgebra::{Point3, Vector3};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::View;
use super::mesh::{Aabb, Face, Role};

/// An orthographic camera: world point to projected millimetres (u right,
/// v up) and a depth that grows away from the viewer.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Camera {
    right: Vector3<f64>,
    up: Vector3<f64>,
    fwd: Vector3<f64>,
}

impl Camera {
    pub fn new(view: View) -> Camera {
        match view {
            View::Iso => {
                // Looking from the (+x, -y, +z) octant towards the origin,
                // world z up on screen.
                let fwd = -Vector3::new(1.0, -1.0, 1.0).normalize();
                let right = fwd.cross(&Vector3::z()).normalize();
                let up = right.cross(&fwd);
                Camera { right, up, fwd }
            }
            View::Yz => Camera {
                right: Vector3::y(),
                up: Vector3::z(),
                fwd: -Vector3::x(),
            },
            View::Xy => Camera {
                right: Vector3::x(),
                up: Vector3::y(),
                fwd: -Vector3::z(),
            },
        }
    }

    /// Projected position in millimetres.
    pub fn uv(&self, p: &Point3<f64>) -> (f64, f64) {
        (
            1000.0 * self.right.dot(&p.coords),
            1000.0 * self.up.dot(&p.coords),
        )
    }

    pub fn depth(&self, p: &Point3<f64>) -> f64 {
        self.fwd.dot(&p.coords)
    }
}

/// Direction towards the light (world frame): from above and +x, a little
/// from -y, so the three box faces the iso view shows differ clearly and
/// the faces the yz view looks at are still well lit.
fn light_dir() -> Vector3<f64> {
    Vector3::new(0.7, -0.35, 0.85).normalize()
}

const AMBIENT: f64 = 0.4;

pub(crate) type Rgb = (u8, u8, u8);

fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

fn scaled(c: Rgb, k: f64) -> RGBColor {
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
    pub fn from_face(f: &Face, role: Role, alpha: f64, group: Option<u32>) -> PaintFace {
        PaintFace {
            verts: f.verts.clone(),
            normal: f.normal,
            colour: role.rgb(),
            alpha,
            outline: f.outline,
            group,
        }
    }
}

#[derive(Debug, Clone)]
pub(crate) struct Polyline {
    pub points: Vec<Point3<f64>>,
    pub colour: Rgb,
    pub alpha: f64,
    pub width: u32,
}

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

#[derive(Debug, Clone)]
pub(crate) struct LegendEntry {
    pub label: String,
    pub colour: Rgb,
    pub alpha: f64,
    pub glyph: Glyph,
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

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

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

fn ticks(lo: f64, hi: f64, target: f64) -> Vec<f64> {
    let step = nice_step(hi - lo, target);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last.max(first - 1))
        .map(|k| k as f64 * step)
        .collect()
}

fn fmt_mm(v: f64) -> String {
    let r = if v.abs() < 1e-9 { 0.0 } else { v };
    if (r - r.round()).abs() < 1e-6 {
        format!("{:.0}", r)
    } else {
        format!("{:.1}", r)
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

/// Draws the picture on `root` (any plotters backend), `root` being the
/// whole drawing surface.
pub(crate) fn draw_picture<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    pic: &Picture,
    fill: Fill,
) -> DrawResult<DB> {
    let s = pic.scale;
    let px = |v: f64| (v * s).round().max(1.0) as i32;
    let font = |size: f64| TextStyle::from(("sans-serif", (size * s).max(6.0)).into_font());

    root.fill(&WHITE)?;
    let (w, _h) = root.dim_in_pixel();
    let title_h = px(44.0).max(12) as u32;
    let (title_area, body) = root.split_vertically(title_h);
    title_area.draw(&Text::new(
        pic.title.clone(),
        (w as i32 / 2, title_h as i32 / 2),
        font(24.0).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;

    let cam = Camera::new(pic.view);
    let flat_view = pic.view != View::Iso;
    let (x_label, y_label) = if flat_view {
        (px(52.0), px(78.0))
    } else {
        (0, 0)
    };
    let margin = px(16.0);
    let build = |u: std::ops::Range<f64>, v: std::ops::Range<f64>| {
        ChartBuilder::on(&body)
            .margin(margin)
            .margin_top(px(4.0))
            .x_label_area_size(x_label)
            .y_label_area_size(y_label)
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
    let mut chart = build(uc - hu..uc + hu, vc - hv..vc + hv)?;

    if flat_view {
        let (xd, yd) = match pic.view {
            View::Yz => ("y [mm]", "z [mm]"),
            _ => ("x [mm]", "y [mm]"),
        };
        chart
            .configure_mesh()
            .x_desc(xd)
            .y_desc(yd)
            .x_labels(12)
            .y_labels(10)
            .x_label_formatter(&|v| fmt_mm(*v))
            .y_label_formatter(&|v| fmt_mm(*v))
            .label_style(font(15.0))
            .axis_desc_style(font(18.0))
            .bold_line_style(RGBColor(226, 226, 226))
            .light_line_style(TRANSPARENT)
            .draw()?;
    } else {
        draw_box_axes(&chart, &cam, &frame, px_per_mm, s)?;
    }

    let to_px = PixelMap::new(&chart, (uc - hu, uc + hu), (vc - hv, vc + hv));
    let painter = Painter { root, fill, to_px };
    draw_faces(&chart, &painter, &cam, &pic.faces)?;

    let area = chart.plotting_area();
    for line in &pic.lines {
        let pts: Vec<(f64, f64)> = line.points.iter().map(|p| cam.uv(p)).collect();
        if pts.len() >= 2 {
            area.draw(&PathElement::new(
                pts,
                rgb(line.colour)
                    .mix(line.alpha)
                    .stroke_width(((f64::from(line.width) * s).round() as u32).max(1)),
            ))?;
        }
    }
    for m in &pic.markers {
        draw_marker(area, &cam, m, s)?;
    }

    for entry in &pic.legend {
        let colour = rgb(entry.colour).mix(entry.alpha.max(0.35));
        let solid = rgb(entry.colour);
        let r = px(6.0);
        let series = chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label(entry.label.clone());
        match entry.glyph {
            Glyph::Fill => series.legend(move |(x, y)| {
                Rectangle::new([(x, y - r), (x + 3 * r, y + r)], colour.filled())
            }),
            Glyph::Line => series.legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 3 * r, y)], solid.stroke_width(3))
            }),
            Glyph::Cross => series
                .legend(move |(x, y)| Cross::new((x + 3 * r / 2, y), r, solid.stroke_width(2))),
            Glyph::Circle => {
                series.legend(move |(x, y)| Circle::new((x + 3 * r / 2, y), r, solid.filled()))
            }
            Glyph::Triangle => series.legend(move |(x, y)| {
                TriangleMarker::new((x + 3 * r / 2, y), r + 1, solid.filled())
            }),
        };
    }
    if !pic.legend.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .margin(px(10.0))
            .legend_area_size(px(34.0))
            .label_font(font(15.0))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .draw()?;
    }

    if let Some((k, n)) = pic.progress {
        draw_progress(&chart.plotting_area().strip_coord_spec(), k, n, s)?;
    }
    Ok(())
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

/// Chart coordinates (projected mm) to sub-pixel backend coordinates.
#[derive(Debug, Clone, Copy)]
struct PixelMap {
    x: (f64, f64),
    y: (f64, f64),
    u: (f64, f64),
    v: (f64, f64),
}

impl PixelMap {
    fn new<DB: DrawingBackend>(chart: &Chart<'_, DB>, u: (f64, f64), v: (f64, f64)) -> PixelMap {
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        PixelMap {
            x: (f64::from(xr.start), f64::from(xr.end)),
            // Screen y grows downwards.
            y: (f64::from(yr.end), f64::from(yr.start)),
            u,
            v,
        }
    }

    fn map(&self, (u, v): (f64, f64)) -> (f64, f64) {
        let f = |t: f64, (t0, t1): (f64, f64), (p0, p1): (f64, f64)| {
            if t1 == t0 {
                p0
            } else {
                p0 + (t - t0) / (t1 - t0) * (p1 - p0)
            }
        };
        (f(u, self.u, self.x), f(v, self.v, self.y))
    }
}

/// Fills polygons the chosen way.
struct Painter<'r, DB: DrawingBackend> {
    root: &'r DrawingArea<DB, Shift>,
    fill: Fill,
    to_px: PixelMap,
}

impl<DB: DrawingBackend> Painter<'_, DB> {
    fn polygon(
        &self,
        area: &DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
        pts: Vec<(f64, f64)>,
        colour: RGBAColor,
    ) -> DrawResult<DB> {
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
fn draw_faces<DB: DrawingBackend>(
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

fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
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
        let font = ("sans-serif", (17.0 * s).max(6.0))
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        let off = r + (6.0 * s) as i32;
        area.draw(&(EmptyElement::at(at) + Text::new(label.clone(), (off, -off), font)))?;
    }
    Ok(())
}

/// Axes for the iso view: three edges of the frame box with millimetre
/// ticks, like a 3-D plot's axes, and the box itself faintly.
fn draw_box_axes<DB: DrawingBackend>(
    chart: &Chart<'_, DB>,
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
    let tick_font = ("sans-serif", (14.0 * s).max(6.0))
        .into_font()
        .color(&axis_colour)
        .pos(Pos::new(HPos::Center, VPos::Center));
    let name_font = ("sans-serif", (18.0 * s).max(6.0))
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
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
            area.draw(
                &(EmptyElement::at(at) + Text::new(fmt_mm(t), off(24.0), tick_font.clone())),
            )?;
        }
        let m = ((a.0 + bq.0) / 2.0, (a.1 + bq.1) / 2.0);
        area.draw(
            &(EmptyElement::at(m) + Text::new(name.to_string(), off(56.0), name_font.clone())),
        )?;
    }
    Ok(())
}

fn draw_progress<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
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
    area.draw(&Text::new(
        format!("frame {k}/{n}"),
        (x0 + bw + px(10.0), y0 + bh / 2),
        ("sans-serif", (16.0 * s).max(6.0))
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center)),
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cameras_are_right_handed() {
        for v in View::ALL {
            let c = Camera::new(v);
            assert!((c.right.cross(&c.up) + c.fwd).norm() < 1e-12, "{v}");
        }
        let yz = Camera::new(View::Yz);
        assert_eq!(yz.uv(&Point3::new(5.0, 0.001, 0.002)), (1.0, 2.0));
    }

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
