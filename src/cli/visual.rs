//! Pictures of a plan: turns planner results into the viz module's plain
//! scene data and calls the figure, animation and glTF writers.

use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use nalgebra::Point3;

use rrt_planner::planner::Outcome;
use rrt_planner::problem::Problem;
use rrt_planner::space::State;
use rrt_planner::viz::scene::{PathView, Scene, SearchView, TreeView};
use rrt_planner::viz::{self, FigureInfo, Posed, Renderer, View};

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

/// The scene the pictures draw: the URDFs' visual geometry in their
/// material colours (collision geometry for links without visuals), the
/// robot at configuration `q`. Shapes that cannot be drawn as the URDF asks
/// are reported on stderr.
pub fn scene(models: &Models, q: &[f64]) -> Result<Scene, CliError> {
    let world = models.world.tree();
    let world_q = world.home();
    let (scene, warnings) = viz::scene_from_models(
        Posed {
            tree: &models.tree,
            q,
        },
        Posed {
            tree: world,
            q: &world_q,
        },
        models.part.centre(),
        // A visual mesh that cannot be read falls back to the collision
        // geometry, with the viz layer's warning.
        &mut |tree, spec| {
            let link = &tree.bodies()[spec.body].name;
            rrt_planner::setup::mesh_of(&models.meshes, tree.source(), spec, link).ok()
        },
    )
    .map_err(|e| CliError::Input(e.to_string()))?;
    for w in warnings {
        say!("warning: {w}");
    }
    Ok(scene)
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
        .configuration(&a.files.joints)
        .map_err(|e| CliError::Input(format!("--joint: {e}")))?;
    let scene = scene(models, &q)?;
    let path = PathView {
        poses: dense.iter().map(|s| problem.space.root_pose(s)).collect(),
    };
    let info = FigureInfo {
        title: title.to_string(),
    };
    let viz_err = |e: viz::VizError| CliError::Input(e.to_string());
    let mut written = Vec::new();
    // Figures and frames are drawn on one worker thread per available CPU.
    let renderer = match (&a.plot, &a.animate) {
        (None, None) => None,
        _ => Some(Renderer::new(0).map_err(viz_err)?),
    };
    if let (Some(dir), Some(renderer)) = (&a.plot, &renderer) {
        let files = renderer
            .write_figures(dir, &scene, &path, &search_view(outcome), &info)
            .map_err(viz_err)?;
        written.extend(files.iter().map(|f| f.display().to_string()));
    }
    if let (Some(file), Some(renderer)) = (&a.animate, &renderer) {
        let view = match a.view() {
            ViewArg::Iso => View::Iso,
            ViewArg::Yz => View::Yz,
            ViewArg::Xy => View::Xy,
        };
        let bar = if a.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
            ProgressBar::hidden()
        } else {
            let bar = ProgressBar::new(a.frames() as u64);
            if let Ok(style) = ProgressStyle::with_template("rendering frames {bar:30} {pos}/{len}")
            {
                bar.set_style(style);
            }
            bar
        };
        let frames = renderer
            .write_gif(
                file,
                &scene,
                &path,
                view,
                a.frames() as usize,
                &info,
                &|| bar.inc(1),
            )
            .map_err(viz_err)?;
        bar.finish_and_clear();
        written.push(format!("{} ({frames} frames)", file.display()));
    }
    if let Some(file) = &a.gltf {
        viz::write_glb(file, &scene, &path).map_err(viz_err)?;
        written.push(file.display().to_string());
    }
    Ok(written)
}
