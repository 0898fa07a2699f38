//! The four static figures (search trees and path, iso and yz views), each
//! written as PNG and SVG from one drawing routine.

use std::path::{Path, PathBuf};

use plotters::prelude::*;
use rayon::prelude::*;

use super::legend::LegendEntry;
use super::motion::{arc_lengths, pose_at};
use super::overlay::{
    GOAL_COLOUR, Glyph, Marker, PATH_COLOUR, Polyline, START_COLOUR, path_overlays,
};
use super::raster::{Fill, Rgb};
use super::render::{Picture, Renderer};
use super::scene::{PathView, Scene, SearchView};
use super::solids::{GHOST_ALPHA, ROBOT_ALPHA, Solids};
use super::tessellate::FIGURE_DETAIL;
use super::{FigureInfo, View, VizError};

/// Pixel width of every figure.
pub const FIGURE_WIDTH: u32 = 1200;
/// Pixel height of every figure.
pub const FIGURE_HEIGHT: u32 = 900;

const SAMPLE_COLOUR: Rgb = (0, 160, 0);
const NODE_COLOUR: Rgb = (215, 0, 0);
const TREE_COLOURS: [Rgb; 3] = [(30, 90, 230), (140, 60, 200), (0, 150, 170)];
/// Ghosts of the robot drawn along the path in the path figures.
const GHOSTS: usize = 5;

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
    let mut legend = solids.legend(" at start");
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
        // RRT grows one tree; RRT-Connect a start tree, a goal tree, then
        // any local trees (`--bridge-trees`).
        let label = match (search.trees.len(), t) {
            (1, _) => "tree edges".to_string(),
            (_, 0) => "start-tree edges".to_string(),
            (_, 1) => "goal-tree edges".to_string(),
            (_, t) => format!("local tree {} edges", t - 1),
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
    let mut legend = solids.legend(" at start");
    for p in &path.poses {
        frame.union(&solids.robot_bounds(p));
    }
    if let Some(start) = path.poses.first() {
        faces.extend(solids.robot_faces(start, ROBOT_ALPHA, None));
        let cum = arc_lengths(scene, &path.poses);
        let total = cum.last().copied().unwrap_or(0.0);
        if total > 0.0 && solids.has_robot() {
            for k in 1..=GHOSTS {
                let pose = pose_at(scene, &path.poses, &cum, total * k as f64 / GHOSTS as f64);
                faces.extend(solids.robot_faces(&pose, GHOST_ALPHA, Some(k as u32)));
            }
            legend.extend(solids.ghost_legend());
        }
    }
    let (lines, markers) = path_overlays(scene, path, 1.0);
    if !lines.is_empty() {
        legend.push(LegendEntry {
            label: format!("path of the {}'s centre", solids.robot_name()),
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

fn write_png(r: &Renderer, file: &Path, pic: &Picture) -> Result<(), VizError> {
    let root = BitMapBackend::new(file, (FIGURE_WIDTH, FIGURE_HEIGHT)).into_drawing_area();
    r.draw(&root, pic, Fill::Spans)
        .map_err(|e| draw_error(file, e))?;
    root.present().map_err(|e| draw_error(file, e))
}

fn write_svg(r: &Renderer, file: &Path, pic: &Picture) -> Result<(), VizError> {
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (FIGURE_WIDTH, FIGURE_HEIGHT)).into_drawing_area();
        r.draw(&root, pic, Fill::Polygons)
            .map_err(|e| draw_error(file, e))?;
        root.present().map_err(|e| draw_error(file, e))?;
    }
    std::fs::write(file, svg).map_err(|source| VizError::Io {
        path: file.to_path_buf(),
        source,
    })
}

impl Renderer {
    /// Writes tree_iso, tree_yz, path_iso, path_yz, each as .png and .svg,
    /// into dir (created if missing), the files in parallel on the
    /// renderer's threads. Returns the files written.
    pub fn write_figures(
        &self,
        dir: &Path,
        scene: &Scene,
        path: &PathView,
        search: &SearchView,
        info: &FigureInfo,
    ) -> Result<Vec<PathBuf>, VizError> {
        std::fs::create_dir_all(dir).map_err(|source| VizError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let solids = Solids::new(scene, FIGURE_DETAIL)?;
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
        self.pool().install(|| {
            jobs.into_par_iter()
                .map(|(file, pic, png)| {
                    if png {
                        write_png(self, &file, pic)?;
                    } else {
                        write_svg(self, &file, pic)?;
                    }
                    Ok(file)
                })
                .collect()
        })
    }
}

#[cfg(test)]
mod tests;
