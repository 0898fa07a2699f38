//! The planning command: load, plan, simplify, re-validate, write, report.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::path::{self, PathLength};
use crate::planner::{self, Outcome, PlannerKind, Stats};
use crate::validity::{Checker, EdgeMode, QueryCounts};

use super::CliError;
use super::args::PlanArgs;
use super::setup::{self, Models};
use super::visual;

#[derive(Debug, Serialize)]
struct ModelSummary {
    file: String,
    links: usize,
    collision_shapes: usize,
    bounds_min: [f64; 3],
    bounds_max: [f64; 3],
}

#[derive(Debug, Serialize)]
struct Report {
    robot: ModelSummary,
    world: ModelSummary,
    start_free: bool,
    start_clearance_m: f64,
    planner: PlannerKind,
    seed: u64,
    edges: String,
    solved: bool,
    planning_time_s: f64,
    iterations: u64,
    tree_sizes: Vec<usize>,
    planning_queries: QueryCounts,
    raw: Option<PathSummary>,
    simplified: Option<PathSummary>,
    verified: bool,
    min_clearance_m: Option<f64>,
    /// Spacing (point displacement) of the states the clearance was taken at.
    clearance_sampling_m: f64,
    path_file: Option<String>,
    path_rows: Option<usize>,
    outputs: Vec<String>,
}

#[derive(Debug, Serialize)]
struct PathSummary {
    waypoints: usize,
    length: PathLength,
}

fn model_summary(
    file: &Path,
    links: usize,
    shapes: usize,
    b: (nalgebra::Point3<f64>, nalgebra::Point3<f64>),
) -> ModelSummary {
    ModelSummary {
        file: file.display().to_string(),
        links,
        collision_shapes: shapes,
        bounds_min: b.0.coords.into(),
        bounds_max: b.1.coords.into(),
    }
}

/// Fails now, before planning, if `file` cannot be written.
pub(super) fn ensure_writable(flag: &str, file: &Path) -> Result<(), CliError> {
    let err = |e: std::io::Error| {
        CliError::Input(format!("{flag} {}: cannot write: {e}", file.display()))
    };
    if let Some(dir) = file.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(err)?;
    }
    std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(file)
        .map_err(err)?;
    Ok(())
}

pub fn run(a: &PlanArgs) -> Result<(), CliError> {
    let (Some(robot), Some(world)) = (&a.robot, &a.world) else {
        return Err(CliError::Input(
            "--robot FILE and --world FILE are required (see --help)".into(),
        ));
    };
    let models = setup::load(robot, world, &a.joints)?;
    for (flag, file) in [
        ("--path", &a.path),
        ("--tree", &a.tree),
        ("--animate", &a.animate),
        ("--gltf", &a.gltf),
    ] {
        if let Some(f) = file {
            ensure_writable(flag, f)?;
        }
    }
    if let Some(dir) = &a.plot {
        visual::ensure_dir("--plot", dir)?;
    }
    let (problem, mode, mut settings) = setup::problem(&models, &a.search, a.search.goal)?;
    settings.record_samples = a.plot.is_some();
    let seed = a.seed.unwrap_or_else(|| {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos() as u64)
            .unwrap_or(0)
    });
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let Models { tree, part, world } = &models;
    let mut checker = Checker::new(world, part, &problem.space, mode);
    let start_clearance = checker.clearance(&problem.start, f64::INFINITY);
    checker.counts = QueryCounts::default();

    let spinner = Spinner::new(a.quiet);
    let outcome = planner::plan(
        a.search.planner,
        &problem,
        &mut checker,
        &settings,
        &mut rng,
        &mut |it, nodes| spinner.tick(it, nodes),
    );
    spinner.finish();

    let mut report = Report {
        robot: model_summary(robot, tree.bodies().len(), part.shapes().len(), {
            let b = part.world_aabb(&problem.space.root_pose(&problem.start));
            crate::math::aabb_from_parry(&b)
        }),
        world: model_summary(
            world.tree().source(),
            world.tree().bodies().len(),
            world.shapes().len(),
            world.bounds(),
        ),
        start_free: true,
        start_clearance_m: start_clearance,
        planner: a.search.planner,
        seed,
        edges: match mode {
            EdgeMode::Certified { floor } => format!("certified (floor {floor} m)"),
            EdgeMode::Discrete { resolution } => format!("discrete (resolution {resolution} m)"),
        },
        solved: outcome.path.is_some(),
        planning_time_s: outcome.stats.seconds,
        iterations: outcome.stats.iterations,
        tree_sizes: outcome.stats.tree_sizes.clone(),
        planning_queries: outcome.stats.queries,
        raw: None,
        simplified: None,
        verified: false,
        min_clearance_m: None,
        clearance_sampling_m: a.path_resolution,
        path_file: None,
        path_rows: None,
        outputs: Vec::new(),
    };

    if let Some(file) = &a.tree {
        write_tree(file, &problem.space, &outcome)
            .map_err(|e| CliError::Input(format!("--tree {}: {e}", file.display())))?;
        report.outputs.push(file.display().to_string());
    }
    let Some(raw) = &outcome.path else {
        print_report(&report, a.json);
        return Err(CliError::Failed(no_path_message(
            &outcome.stats,
            &settings.time_limit,
        )));
    };
    report.raw = Some(PathSummary {
        waypoints: raw.len(),
        length: path::length(&problem.space, raw),
    });
    let final_path = if a.search.no_simplify {
        raw.clone()
    } else {
        let p = path::simplify(&mut checker, raw, a.search.shortcuts, &mut rng);
        report.simplified = Some(PathSummary {
            waypoints: p.len(),
            length: path::length(&problem.space, &p),
        });
        p
    };
    report.verified = path::validate(&mut checker, &final_path);
    let rows = path::resampled_len(&problem.space, &final_path, a.path_resolution);
    if rows > path::MAX_RESAMPLED {
        return Err(CliError::Input(format!(
            "--path-resolution: {} m would resample this path into {rows:.3e} states (at most {:e}); use a coarser resolution",
            crate::geometry::show(a.path_resolution),
            path::MAX_RESAMPLED
        )));
    }
    let dense = path::resample(&problem.space, &final_path, a.path_resolution);
    report.min_clearance_m = Some(path::min_clearance(&mut checker, &dense));
    if !report.verified {
        print_report(&report, a.json);
        return Err(CliError::Failed(
            "the final path failed re-validation; nothing written".into(),
        ));
    }
    if let Some(file) = &a.path {
        path::write_csv(file, &problem.space, &dense)
            .map_err(|e| CliError::Input(format!("--path {}: {e}", file.display())))?;
        report.path_file = Some(file.display().to_string());
        report.path_rows = Some(dense.len());
    }
    let written = visual::write_all(
        a,
        &models,
        &problem,
        &outcome,
        &dense,
        &report_title(&report),
    )?;
    report.outputs.extend(written);
    print_report(&report, a.json);
    Ok(())
}

fn report_title(r: &Report) -> String {
    let len = r
        .simplified
        .as_ref()
        .or(r.raw.as_ref())
        .map(|p| p.length.centre_m)
        .unwrap_or(0.0);
    format!(
        "{}, seed {}, {:.0} ms, path {:.3} m",
        r.planner.name(),
        r.seed,
        r.planning_time_s * 1e3,
        len
    )
}

fn no_path_message(stats: &Stats, limit: &Duration) -> String {
    format!(
        "no path found within {:.1} s (limit {:.1} s): {} iterations, tree sizes {:?}, {} collision and {} distance queries",
        stats.seconds,
        limit.as_secs_f64(),
        stats.iterations,
        stats.tree_sizes,
        stats.queries.collision,
        stats.queries.distance
    )
}

fn print_report(r: &Report, json: bool) {
    if json {
        let text = serde_json::to_string(r).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
        let _ = writeln!(std::io::stdout(), "{text}");
        return;
    }
    let mut s = String::new();
    let b = |m: &ModelSummary| {
        format!(
            "{}: {} links, {} collision shapes, box [{:.3}, {:.3}, {:.3}] to [{:.3}, {:.3}, {:.3}] m",
            m.file,
            m.links,
            m.collision_shapes,
            m.bounds_min[0],
            m.bounds_min[1],
            m.bounds_min[2],
            m.bounds_max[0],
            m.bounds_max[1],
            m.bounds_max[2]
        )
    };
    s += &format!("robot       {}\n", b(&r.robot));
    s += &format!("world       {}\n", b(&r.world));
    s += &format!(
        "start       free, clearance {:.3} mm\n",
        r.start_clearance_m * 1e3
    );
    s += &format!(
        "planner     {}, seed {}, edges {}\n",
        r.planner.name(),
        r.seed,
        r.edges
    );
    s += &format!(
        "result      {} in {:.1} ms, {} iterations, tree sizes {:?}\n",
        if r.solved { "solved" } else { "NOT solved" },
        r.planning_time_s * 1e3,
        r.iterations,
        r.tree_sizes
    );
    s += &format!(
        "queries     {} collision, {} distance (planning)\n",
        r.planning_queries.collision, r.planning_queries.distance
    );
    let p = |p: &PathSummary| {
        format!(
            "{} waypoints, centre {:.4} m, rotation {:.4} rad",
            p.waypoints, p.length.centre_m, p.length.rotation_rad
        )
    };
    if let Some(raw) = &r.raw {
        s += &format!("path raw    {}\n", p(raw));
    }
    if let Some(simple) = &r.simplified {
        s += &format!("simplified  {}\n", p(simple));
    }
    if r.solved {
        s += &format!(
            "verified    {}\n",
            if r.verified {
                "yes, every edge re-validated"
            } else {
                "NO"
            }
        );
    }
    if let Some(c) = r.min_clearance_m {
        s += &format!(
            "clearance   smallest {:.4} mm along the path (sampled every {} m)\n",
            c * 1e3,
            r.clearance_sampling_m
        );
    }
    if let (Some(f), Some(n)) = (&r.path_file, r.path_rows) {
        s += &format!("written     {f} ({n} poses)\n");
    } else if r.verified {
        s += "written     nothing (--path FILE.csv writes the path)\n";
    }
    for o in &r.outputs {
        s += &format!("written     {o}\n");
    }
    let _ = std::io::stdout().write_all(s.as_bytes());
}

/// `id,parent,tree,x,y,z,qx,qy,qz,qw`, parent -1 for roots; poses as in the
/// path file (root-link world poses).
fn write_tree(
    file: &PathBuf,
    space: &crate::space::StateSpace,
    o: &Outcome,
) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(file)?);
    writeln!(out, "id,parent,tree,x,y,z,qx,qy,qz,qw")?;
    let mut offset = 0usize;
    for (tree_id, tree) in o.trees.iter().enumerate() {
        for (i, (s, parent)) in tree.states.iter().zip(&tree.parents).enumerate() {
            let pose = space.root_pose(s);
            let t = pose.translation.vector;
            let q = pose.rotation.quaternion().coords;
            let parent = parent.map(|p| (p + offset) as i64).unwrap_or(-1);
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{}",
                i + offset,
                parent,
                tree_id,
                t.x,
                t.y,
                t.z,
                q.x,
                q.y,
                q.z,
                q.w
            )?;
        }
        offset += tree.len();
    }
    out.flush()
}

/// Progress on stderr for plans longer than a second, when stderr is a
/// terminal and not --quiet.
struct Spinner {
    bar: Option<ProgressBar>,
    started: Instant,
    shown: std::cell::Cell<bool>,
}

impl Spinner {
    fn new(quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
            bar.set_style(
                ProgressStyle::with_template("{spinner} planning {elapsed} {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_spinner()),
            );
            bar
        });
        Spinner {
            bar,
            started: Instant::now(),
            shown: std::cell::Cell::new(false),
        }
    }

    fn tick(&self, iterations: u64, nodes: usize) {
        let Some(bar) = &self.bar else { return };
        if !self.shown.get() && self.started.elapsed() >= Duration::from_secs(1) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown.set(true);
        }
        bar.set_message(format!("{iterations} iterations, {nodes} nodes"));
        bar.tick();
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
