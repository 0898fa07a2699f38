//! The four static figures (search trees and path, iso and yz views), each
//! written as PNG and SVG from one drawing routine.

use std::path::{Path, PathBuf};

use nalgebra::Isometry3;
use plotters::prelude::*;
use rayon::prelude::*;

use super::mesh::{self, Aabb, FIGURE_DETAIL, Face, Role};
use super::render::{self, Glyph, LegendEntry, Marker, PaintFace, Picture, Polyline, Rgb};
use super::scene::{PathView, Scene, SearchView};
use super::{FigureInfo, View, VizError};

/// Pixel size of every figure.
pub const FIGURE_WIDTH: u32 = 1200;
pub const FIGURE_HEIGHT: u32 = 900;

pub(crate) const PATH_COLOUR: Rgb = (220, 20, 60);
pub(crate) const START_COLOUR: Rgb = (40, 170, 60);
pub(crate) const GOAL_COLOUR: Rgb = (150, 40, 200);
const SAMPLE_COLOUR: Rgb = (0, 160, 0);
const NODE_COLOUR: Rgb = (215, 0, 0);
const TREE_COLOURS: [Rgb; 3] = [(30, 90, 230), (140, 60, 200), (0, 150, 170)];

/// Opacity of a world solid: the case is see-through so the part inside
/// stays visible.
pub(crate) fn world_alpha(role: Role) -> f64 {
    match role {
        Role::Case => 0.25,
        Role::Shaft => 0.5,
        _ => 0.4,
    }
}

pub(crate) const ROBOT_ALPHA: f64 = 0.92;
const GHOST_ALPHA: f64 = 0.2;
const GHOSTS: usize = 5;

/// The tessellated scene, shared by all pictures of one call.
pub(crate) struct Solids {
    pub world: Vec<(Role, Vec<Face>)>,
    /// Legend text for the shaft role: "countershaft" when that is all
    /// there is.
    shaft_label: &'static str,
    /// Robot faces in the root-link frame, with the index of their shape.
    pub robot: Vec<(u32, Face)>,
}

impl Solids {
    pub fn new(scene: &Scene) -> Result<Solids, VizError> {
        let world = mesh::tessellate_all(&scene.world, false, FIGURE_DETAIL)?;
        let only_countershaft = scene
            .world
            .iter()
            .filter(|s| Role::of(&s.link, false) == Role::Shaft)
            .all(|s| s.link.to_ascii_lowercase().starts_with("countershaft"));
        let shaft_label = if only_countershaft {
            Role::Shaft.label()
        } else {
            "shafts and gears"
        };
        let robot = mesh::tessellate_all(&scene.robot, true, FIGURE_DETAIL)?
            .into_iter()
            .zip(0u32..)
            .flat_map(|((_, faces), i)| faces.into_iter().map(move |f| (i, f)))
            .collect();
        Ok(Solids {
            world,
            shaft_label,
            robot,
        })
    }

    pub fn world_faces(&self) -> Vec<PaintFace> {
        self.world
            .iter()
            .flat_map(|(role, faces)| {
                faces
                    .iter()
                    .map(|f| PaintFace::from_face(f, *role, world_alpha(*role), None))
            })
            .collect()
    }

    /// The part at `pose`: solid, or as a ghost (each shape one outline)
    /// when `ghost` numbers the pose.
    pub fn robot_faces(
        &self,
        pose: &Isometry3<f64>,
        alpha: f64,
        ghost: Option<u32>,
    ) -> Vec<PaintFace> {
        let shapes = self.robot.last().map_or(0, |(i, _)| i + 1);
        self.robot
            .iter()
            .map(|(i, f)| {
                let group = ghost.map(|g| g.saturating_mul(shapes).saturating_add(*i));
                PaintFace::from_face(&f.transformed(pose), Role::Robot, alpha, group)
            })
            .collect()
    }

    pub fn world_bounds(&self) -> Aabb {
        let mut b = Aabb::empty();
        for (_, faces) in &self.world {
            b.add_faces(faces);
        }
        b
    }

    pub fn robot_bounds(&self, pose: &Isometry3<f64>) -> Aabb {
        let mut b = Aabb::empty();
        for (_, f) in &self.robot {
            for p in &f.verts {
                b.add(&(pose * p));
            }
        }
        b
    }

    /// Legend lines for the world roles present, then the part.
    pub fn legend(&self, robot_label: &str) -> Vec<LegendEntry> {
        let mut out = Vec::new();
        for role in [Role::Case, Role::Shaft, Role::WorldOther] {
            if self.world.iter().any(|(r, _)| *r == role) {
                out.push(LegendEntry {
                    label: if role == Role::Shaft {
                        self.shaft_label.to_string()
                    } else {
                        role.label().to_string()
                    },
                    colour: role.rgb(),
                    alpha: world_alpha(role) * 2.0,
                    glyph: Glyph::Fill,
                });
            }
        }
        if !self.robot.is_empty() {
            out.push(LegendEntry {
                label: robot_label.to_string(),
                colour: Role::Robot.rgb(),
                alpha: ROBOT_ALPHA,
                glyph: Glyph::Fill,
            });
        }
        out
    }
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

fn tree_picture(
    view: View,
    solids: &Solids,
    path: &PathView,
    search: &SearchView,
    info: &FigureInfo,
) -> Picture {
    let mut frame = solids.world_bounds();
    let mut faces = solids.world_faces();
    if let Some(start) = path.poses.first() {
        faces.extend(solids.robot_faces(start, ROBOT_ALPHA, None));
        frame.union(&solids.robot_bounds(start));
    }
    let mut lines = Vec::new();
    let mut markers = Vec::new();
    let mut legend = solids.legend("part at start");
    let two = search.trees.len() == 2;
    for (t, tree) in search.trees.iter().enumerate() {
        let colour = TREE_COLOURS[t % TREE_COLOURS.len()];
        for (i, parent) in tree.parents.iter().enumerate() {
            let (Some(c), Some(p)) = (
                tree.centres.get(i),
                parent.and_then(|p| tree.centres.get(p)),
            ) else {
                continue;
            };
            lines.push(Polyline {
                points: vec![*p, *c],
                colour,
                alpha: 0.9,
                width: 1,
            });
        }
        let label = match (two, t) {
            (true, 0) => "start-tree edges".to_string(),
            (true, _) => "goal-tree edges".to_string(),
            (false, _) if search.trees.len() == 1 => "tree edges".to_string(),
            (false, _) => format!("tree {} edges", t + 1),
        };
        legend.push(LegendEntry {
            label,
            colour,
            alpha: 1.0,
            glyph: Glyph::Line,
        });
    }
    for s in &search.samples {
        frame.add(s);
        markers.push(Marker {
            at: *s,
            glyph: Glyph::Cross,
            colour: SAMPLE_COLOUR,
            size: 4.0,
            label: None,
        });
    }
    let mut nodes = 0;
    for tree in &search.trees {
        for c in &tree.centres {
            frame.add(c);
            nodes += 1;
            markers.push(Marker {
                at: *c,
                glyph: Glyph::Cross,
                colour: NODE_COLOUR,
                size: 4.0,
                label: None,
            });
        }
    }
    legend.push(LegendEntry {
        label: format!("samples ({})", search.samples.len()),
        colour: SAMPLE_COLOUR,
        alpha: 1.0,
        glyph: Glyph::Cross,
    });
    legend.push(LegendEntry {
        label: format!("tree nodes ({nodes})"),
        colour: NODE_COLOUR,
        alpha: 1.0,
        glyph: Glyph::Cross,
    });
    Picture {
        view,
        title: info.title.clone(),
        frame: frame.padded(0.04),
        faces,
        lines,
        markers,
        legend,
        progress: None,
        scale: 1.0,
    }
}

fn path_picture(
    view: View,
    scene: &Scene,
    solids: &Solids,
    path: &PathView,
    info: &FigureInfo,
) -> Picture {
    let mut frame = solids.world_bounds();
    let mut faces = solids.world_faces();
    let mut legend = solids.legend("part at start");
    for p in &path.poses {
        frame.union(&solids.robot_bounds(p));
    }
    if let Some(start) = path.poses.first() {
        faces.extend(solids.robot_faces(start, ROBOT_ALPHA, None));
        let cum = super::arc_lengths(scene, &path.poses);
        let total = cum.last().copied().unwrap_or(0.0);
        if total > 0.0 && !solids.robot.is_empty() {
            for k in 1..=GHOSTS {
                let pose =
                    super::pose_at(scene, &path.poses, &cum, total * k as f64 / GHOSTS as f64);
                faces.extend(solids.robot_faces(&pose, GHOST_ALPHA, Some(k as u32)));
            }
            legend.push(LegendEntry {
                label: "part along the path".to_string(),
                colour: Role::Robot.rgb(),
                alpha: GHOST_ALPHA,
                glyph: Glyph::Fill,
            });
        }
    }
    let (lines, markers) = path_overlays(scene, path, 1.0);
    if !lines.is_empty() {
        legend.push(LegendEntry {
            label: "path of the part's centre".to_string(),
            colour: PATH_COLOUR,
            alpha: 1.0,
            glyph: Glyph::Line,
        });
        legend.push(LegendEntry {
            label: "start".to_string(),
            colour: START_COLOUR,
            alpha: 1.0,
            glyph: Glyph::Circle,
        });
        legend.push(LegendEntry {
            label: "goal".to_string(),
            colour: GOAL_COLOUR,
            alpha: 1.0,
            glyph: Glyph::Triangle,
        });
    }
    Picture {
        view,
        title: info.title.clone(),
        frame: frame.padded(0.04),
        faces,
        lines,
        markers,
        legend,
        progress: None,
        scale: 1.0,
    }
}

pub(crate) fn draw_error(path: &Path, e: impl std::fmt::Display) -> VizError {
    VizError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

fn write_png(file: &Path, pic: &Picture) -> Result<(), VizError> {
    let root = BitMapBackend::new(file, (FIGURE_WIDTH, FIGURE_HEIGHT)).into_drawing_area();
    render::draw_picture(&root, pic, render::Fill::Spans).map_err(|e| draw_error(file, e))?;
    root.present().map_err(|e| draw_error(file, e))
}

fn write_svg(file: &Path, pic: &Picture) -> Result<(), VizError> {
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (FIGURE_WIDTH, FIGURE_HEIGHT)).into_drawing_area();
        render::draw_picture(&root, pic, render::Fill::Polygons)
            .map_err(|e| draw_error(file, e))?;
        root.present().map_err(|e| draw_error(file, e))?;
    }
    std::fs::write(file, svg).map_err(|source| VizError::Io {
        path: file.to_path_buf(),
        source,
    })
}

/// Writes tree_iso, tree_yz, path_iso, path_yz, each as .png and .svg, into
/// dir (created if missing). Returns the files written.
pub fn write_figures(
    dir: &Path,
    scene: &Scene,
    path: &PathView,
    search: &SearchView,
    info: &FigureInfo,
) -> Result<Vec<PathBuf>, VizError> {
    super::ensure_font().map_err(|m| draw_error(dir, m))?;
    std::fs::create_dir_all(dir).map_err(|source| VizError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let solids = Solids::new(scene)?;
    let pictures = [
        (
            "tree_iso",
            tree_picture(View::Iso, &solids, path, search, info),
        ),
        (
            "tree_yz",
            tree_picture(View::Yz, &solids, path, search, info),
        ),
        (
            "path_iso",
            path_picture(View::Iso, scene, &solids, path, info),
        ),
        (
            "path_yz",
            path_picture(View::Yz, scene, &solids, path, info),
        ),
    ];
    let jobs: Vec<(PathBuf, &Picture, bool)> = pictures
        .iter()
        .flat_map(|(name, pic)| {
            [
                (dir.join(format!("{name}.png")), pic, true),
                (dir.join(format!("{name}.svg")), pic, false),
            ]
        })
        .collect();
    jobs.into_par_iter()
        .map(|(file, pic, png)| {
            if png {
                write_png(&file, pic)?;
            } else {
                write_svg(&file, pic)?;
            }
            Ok(file)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viz::test_scene;

    /// Pixels whose colour satisfies `pred`.
    fn count(img: &image::RgbImage, pred: impl Fn(i32, i32, i32) -> bool) -> usize {
        img.pixels()
            .filter(|p| pred(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
            .count()
    }

    fn grey(r: i32, g: i32, b: i32) -> bool {
        let (hi, lo) = (r.max(g).max(b), r.min(g).min(b));
        hi - lo <= 8 && lo >= 70 && hi <= 215
    }

    fn shaft(r: i32, g: i32, b: i32) -> bool {
        r >= g && g > b + 5 && r - b > 40
    }

    fn path_red(r: i32, g: i32, b: i32) -> bool {
        r > 170 && g < 80 && b < 110 && r - b > 100
    }

    #[test]
    fn figures_are_written_and_show_the_scene() {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("figs");
        let info = FigureInfo {
            title: "rrt-connect, seed 7, 23 ms, path 0.61 m".to_string(),
        };
        let t0 = std::time::Instant::now();
        let files = write_figures(
            &out,
            &test_scene::scene(),
            &test_scene::path(),
            &test_scene::search(),
            &info,
        )
        .expect("figures");
        eprintln!("figures: {:?}", t0.elapsed());
        assert_eq!(files.len(), 8);
        for name in ["tree_iso", "tree_yz", "path_iso", "path_yz"] {
            if let Ok(keep) = std::env::var("VIZ_KEEP") {
                let _ = std::fs::create_dir_all(&keep);
                for ext in ["png", "svg"] {
                    let _ = std::fs::copy(
                        out.join(format!("{name}.{ext}")),
                        Path::new(&keep).join(format!("{name}.{ext}")),
                    );
                }
            }
            for ext in ["png", "svg"] {
                let f = out.join(format!("{name}.{ext}"));
                assert!(files.contains(&f), "{f:?} not reported");
                let len = std::fs::metadata(&f).expect("written").len();
                assert!(len > 10_000, "{f:?} only {len} bytes");
            }
            let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).expect("svg");
            assert!(svg.contains("<svg") && svg.contains("rrt-connect, seed 7"));
            let img = image::open(out.join(format!("{name}.png")))
                .expect("png decodes")
                .to_rgb8();
            assert_eq!(img.dimensions(), (FIGURE_WIDTH, FIGURE_HEIGHT));
            let (g, s) = (count(&img, grey), count(&img, shaft));
            assert!(g > 20_000, "{name}: {g} case-grey pixels");
            assert!(s > 1_000, "{name}: {s} shaft pixels");
            if name.starts_with("path") {
                let p = count(&img, path_red);
                assert!(p > 300, "{name}: {p} path pixels");
            } else {
                let green = count(&img, |r, g, b| g > 130 && r < 60 && b < 60);
                assert!(green > 100, "{name}: {green} sample pixels");
            }
        }
    }

    #[test]
    fn mesh_geometry_is_reported_by_link() {
        let mut scene = test_scene::scene();
        scene.world.push(crate::viz::scene::SceneShape {
            link: "case_cover".to_string(),
            geometry: crate::geometry::Geometry::Mesh {
                filename: "package://gearbox/cover.stl".to_string(),
                scale: nalgebra::Vector3::repeat(1.0),
            },
            pose: Isometry3::identity(),
        });
        let dir = tempfile::tempdir().expect("tempdir");
        let err = write_figures(
            dir.path(),
            &scene,
            &test_scene::path(),
            &SearchView::default(),
            &FigureInfo::default(),
        )
        .expect_err("mesh must be refused");
        match err {
            VizError::MeshUnsupported { link, filename } => {
                assert_eq!(link, "case_cover");
                assert!(filename.ends_with("cover.stl"));
            }
            other => panic!("unexpected {other}"),
        }
    }

    #[test]
    fn empty_path_still_draws_the_trees() {
        let dir = tempfile::tempdir().expect("tempdir");
        let files = write_figures(
            dir.path(),
            &test_scene::scene(),
            &PathView { poses: Vec::new() },
            &test_scene::search(),
            &FigureInfo {
                title: "rrt, no path".to_string(),
            },
        )
        .expect("figures");
        assert_eq!(files.len(), 8);
    }
}
