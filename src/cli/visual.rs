//! Pictures of a plan: turns planner results into the viz module's plain
//! scene data and calls the figure, animation and glTF writers.

use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use nalgebra::{Isometry3, Point3};

use crate::planner::Outcome;
use crate::problem::Problem;
use crate::robot::RigidBodyTree;
use crate::space::State;
use crate::viz::scene::{PathView, Scene, SceneShape, SearchView, TreeView};
use crate::viz::{self, FigureInfo, View};

use super::CliError;
use super::args::{PlanArgs, ViewArg};
use super::setup::Models;

/// Creates `dir` and checks a file can be written in it.
pub fn ensure_dir(flag: &str, dir: &Path) -> Result<(), CliError> {
    let err =
        |e: std::io::Error| CliError::Input(format!("{flag} {}: cannot write: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(err)?;
    let probe = dir.join(".rrt-planner-write-test");
    std::fs::write(&probe, b"").map_err(err)?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}

/// Shapes of a tree at its configuration: collision geometry (what the
/// planner saw), posed in the root frame (or the world frame for a world).
fn shapes(tree: &RigidBodyTree, q: &[f64]) -> Vec<SceneShape> {
    let mut poses = Vec::new();
    if tree
        .body_poses(&Isometry3::identity(), q, &mut poses)
        .is_err()
    {
        return Vec::new();
    }
    tree.collisions()
        .iter()
        .filter(|s| !matches!(s.geometry, crate::geometry::Geometry::Mesh { .. }))
        .map(|s| SceneShape {
            link: tree.bodies()[s.body].name.clone(),
            geometry: s.geometry.clone(),
            pose: poses[s.body] * s.origin,
        })
        .collect()
}

pub fn scene(models: &Models, q: &[f64]) -> Scene {
    Scene {
        world: shapes(models.world.tree(), &models.world.tree().home()),
        robot: shapes(&models.tree, q),
        robot_root: models.tree.root().name.clone(),
        robot_centre: models.part.centre(),
    }
}

fn search_view(o: &Outcome) -> SearchView {
    SearchView {
        trees: o
            .trees
            .iter()
            .map(|t| TreeView {
                centres: t.states.iter().map(|s| Point3::from(s.centre)).collect(),
                parents: t.parents.clone(),
            })
            .collect(),
        samples: o.samples.iter().map(|c| Point3::from(*c)).collect(),
    }
}

/// Writes whatever pictures were asked for; returns the files written.
pub fn write_all(
    a: &PlanArgs,
    models: &Models,
    problem: &Problem,
    outcome: &Outcome,
    dense: &[State],
    title: &str,
) -> Result<Vec<String>, CliError> {
    if a.plot.is_none() && a.animate.is_none() && a.gltf.is_none() {
        return Ok(Vec::new());
    }
    let q = models
        .tree
        .configuration(&a.joints)
        .map_err(|e| CliError::Input(format!("--joint: {e}")))?;
    let scene = scene(models, &q);
    let path = PathView {
        poses: dense.iter().map(|s| problem.space.root_pose(s)).collect(),
    };
    let info = FigureInfo {
        title: title.to_string(),
    };
    let viz_err = |e: viz::VizError| CliError::Input(e.to_string());
    let mut written = Vec::new();
    if let Some(dir) = &a.plot {
        let files = viz::plot::write_figures(dir, &scene, &path, &search_view(outcome), &info)
            .map_err(viz_err)?;
        written.extend(files.iter().map(|f| f.display().to_string()));
    }
    if let Some(file) = &a.animate {
        let view = match a.animate_view {
            ViewArg::Iso => View::Iso,
            ViewArg::Yz => View::Yz,
            ViewArg::Xy => View::Xy,
        };
        let bar = if a.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
            ProgressBar::hidden()
        } else {
            let bar = ProgressBar::new(a.animate_frames as u64);
            if let Ok(style) = ProgressStyle::with_template("rendering frames {bar:30} {pos}/{len}")
            {
                bar.set_style(style);
            }
            bar
        };
        let frames = viz::animate::write_gif(
            file,
            &scene,
            &path,
            view,
            a.animate_frames as usize,
            &info,
            &|| bar.inc(1),
        )
        .map_err(viz_err)?;
        bar.finish_and_clear();
        written.push(format!("{} ({frames} frames)", file.display()));
    }
    if let Some(file) = &a.gltf {
        viz::gltf::write_glb(file, &scene, &path).map_err(viz_err)?;
        written.push(file.display().to_string());
    }
    Ok(written)
}
