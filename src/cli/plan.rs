//! The planning command: flags to a library `Setup`, its solution to a
//! report and output files.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rrt_planner::geometry::fixed;
use rrt_planner::path::{self, PathQuality, Processed};
use rrt_planner::planner::{Outcome, Stats};
use rrt_planner::setup::Setup;
use rrt_planner::validity::QueryCounts;
use serde::Serialize;

use super::CliError;
use super::args::PlanArgs;
use super::setup;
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
    planner: String,
    seed: u64,
    /// Independent searches run.
    searches: usize,
    /// The search whose path this is, from 1 as in the text output and
    /// bench's CSV (when none solved, the first, whose outcome is the one
    /// reported).
    winning_search: usize,
    /// Whether that search also rooted local trees in narrow passages.
    winning_search_varied: bool,
    /// Queries of all searches (`planning_queries` are the winner's).
    all_searches_queries: QueryCounts,
    edges: String,
    solved: bool,
    planning_time_s: f64,
    post_time_s: f64,
    iterations: u64,
    tree_sizes: Vec<usize>,
    /// Local trees the winning search rooted, and how many it grafted
    /// into a main tree.
    local_trees: usize,
    grafted_local_trees: usize,
    planning_queries: QueryCounts,
    /// Queries after the search: shortcuts, certification, clearance.
    post_queries: QueryCounts,
    raw: Option<PathSummary>,
    simplified: Option<PathSummary>,
    /// What each post-processing step did.
    post: Option<Processed>,
    verified: bool,
    min_clearance_m: Option<f64>,
    /// Spacing (point displacement) of the states the clearance was taken at.
    clearance_sampling_m: f64,
    path_file: Option<String>,
    path_rows: Option<usize>,
    outputs: Vec<String>,
    /// Requested outputs this run did not write (a file of that name from
    /// an earlier run, if any, is left as it was).
    not_written: Vec<String>,
    /// What the setup warned of (also printed on stderr): a start or pose
    /// goal inside a closed mesh.
    warnings: Vec<String>,
}

#[derive(Debug, Serialize)]
struct PathSummary {
    waypoints: usize,
    quality: PathQuality,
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

/// Fails now, before planning, if `file` could not be written: probes its
/// directory only, so a failed run leaves no empty file behind.
pub(super) fn ensure_writable(flag: &str, file: &Path) -> Result<(), CliError> {
    let err = |e: std::io::Error| {
        CliError::Input(format!("{flag} {}: cannot write: {e}", file.display()))
    };
    if file.is_dir() {
        return Err(CliError::Input(format!(
            "{flag} {}: is a directory",
            file.display()
        )));
    }
    let dir = match file.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(d) => d.to_path_buf(),
        None => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir).map_err(err)?;
    tempfile::NamedTempFile::new_in(&dir).map_err(err)?;
    Ok(())
}

/// Writes `file` through a temporary file renamed into place, so readers
/// never see a partial file and a failure leaves any old file untouched.
pub(super) fn write_atomic(
    flag: &str,
    file: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    let err = |e: std::io::Error| CliError::Output(format!("{flag} {}: {e}", file.display()));
    let dir = match file.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(d) => d.to_path_buf(),
        None => PathBuf::from("."),
    };
    let mut tmp = tempfile::NamedTempFile::new_in(&dir).map_err(err)?;
    {
        let mut out = std::io::BufWriter::new(tmp.as_file_mut());
        write(&mut out).map_err(err)?;
        out.flush().map_err(err)?;
    }
    tmp.persist(file).map_err(|e| err(e.error))?;
    Ok(())
}

/// Flags that only mean something together with another one.
fn check_flag_combinations(a: &PlanArgs, planner: &str) -> Result<(), CliError> {
    let outputs = [
        ("--path", &a.path),
        ("--tree", &a.tree),
        ("--animate", &a.animate),
        ("--gltf", &a.gltf),
    ];
    for (i, (fa, a_file)) in outputs.iter().enumerate() {
        for (fb, b_file) in &outputs[i + 1..] {
            if let (Some(x), Some(y)) = (a_file, b_file)
                && x == y
            {
                return Err(CliError::Input(format!(
                    "{fa} and {fb} name the same file {}",
                    x.display()
                )));
            }
        }
    }
    if a.search.goal_bias.is_some() && planner != "rrt" {
        return Err(CliError::Input(format!(
            "--goal-bias applies to --planner rrt only, not to {planner}"
        )));
    }
    if a.animate.is_none() && a.animate_frames_given() {
        return Err(CliError::Input(
            "--animate-frames/--animate-view apply only with --animate FILE.gif".into(),
        ));
    }
    if let Some(f) = &a.animate
        && !f.extension().is_some_and(|e| e.eq_ignore_ascii_case("gif"))
    {
        return Err(CliError::Input(format!(
            "--animate {}: the animation is a GIF; name the file .gif",
            f.display()
        )));
    }
    if a.path.is_none() && (a.path_resolution.is_some() || a.write_unverified) {
        return Err(CliError::Input(
            "--path-resolution/--write-unverified apply only with --path FILE.csv".into(),
        ));
    }
    Ok(())
}

pub fn run(a: &PlanArgs) -> Result<(), CliError> {
    if a.search.problems.len() > 1 {
        return Err(CliError::Input(
            "--problem: planning takes one problem file (bench takes several)".into(),
        ));
    }
    let inputs = setup::inputs(&a.files, a.search.problems.first().map(PathBuf::as_path))?;
    let file = inputs.file.as_ref();
    let planner = setup::planner_name(&a.search, file);
    check_flag_combinations(a, &planner)?;
    let (robot, world) = (&inputs.robot, &inputs.world);
    let models = setup::load(
        robot,
        world,
        &inputs.joints,
        &inputs.package_paths,
        a.search.threads,
    )?;
    for w in models
        .tree
        .warnings()
        .iter()
        .chain(models.world.tree().warnings())
    {
        say!("warning: {w}");
    }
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
    let mut options = setup::options(&a.search, a.search.goal, &planner, file)?;
    options.record_samples = a.plot.is_some();
    options.path_resolution = a.path_resolution;
    let time_limit = options.time_limit;
    let setup = Setup::new(&models, options).map_err(|e| CliError::from_setup_in(e, file))?;
    for w in setup.warnings() {
        say!("warning: {w}");
    }
    let seed = a.seed.unwrap_or_else(|| {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos() as u64)
            .unwrap_or(0)
    });
    let spinner = Spinner::new(a.quiet);
    let solution = setup
        .solve(seed, &mut |it, nodes| spinner.tick(it, nodes))
        .map_err(|e| CliError::from_setup_in(e, file))?;
    spinner.finish();
    let problem = setup.problem();
    let outcome = &solution.outcome;
    let tree = &models.tree;
    let mut report = Report {
        robot: model_summary(robot, tree.bodies().len(), models.part.shapes().len(), {
            let b = models
                .part
                .world_aabb(&problem.space.root_pose(&problem.start));
            rrt_planner::math::aabb_from_parry(&b)
        }),
        world: model_summary(
            models.world.tree().source(),
            models.world.tree().bodies().len(),
            models.world.shapes().len(),
            models.world.bounds(),
        ),
        start_free: true,
        warnings: setup.warnings().to_vec(),
        start_clearance_m: setup.start_clearance(),
        planner: solution.planner.to_string(),
        seed,
        searches: solution.searches.n,
        winning_search: solution.searches.winner + 1,
        winning_search_varied: solution.searches.varied,
        all_searches_queries: solution.searches.queries,
        edges: setup.edges(),
        solved: solution.solved(),
        planning_time_s: solution.planning_seconds,
        post_time_s: solution.post_seconds,
        iterations: outcome.stats.iterations,
        tree_sizes: outcome.stats.tree_sizes.clone(),
        local_trees: outcome.stats.local_trees,
        grafted_local_trees: outcome.stats.grafted,
        planning_queries: outcome.stats.queries,
        post_queries: solution.post_queries,
        raw: None,
        simplified: None,
        post: None,
        verified: solution.verified,
        min_clearance_m: solution.min_clearance,
        clearance_sampling_m: setup.path_resolution(),
        path_file: None,
        path_rows: None,
        outputs: Vec::new(),
        not_written: Vec::new(),
    };
    if let Some(r) = a.search.range
        && r > problem.space.extent()
    {
        say!(
            "warning: --range {r} is beyond the space's extent ({} m): steps are at most the extent",
            fixed(problem.space.extent(), 4)
        );
    }

    if let Some(file) = &a.tree {
        write_atomic("--tree", file, |out| {
            write_tree(out, &problem.space, outcome)
        })?;
        report.outputs.push(file.display().to_string());
    }
    let (Some(raw), Some(simplified)) = (&outcome.path, &solution.simplified) else {
        report.not_written = unwritten(a, &report);
        print_report(&report, a.json);
        return Err(CliError::Failed(no_path_message(
            &outcome.stats,
            time_limit,
        )));
    };
    report.raw = Some(PathSummary {
        waypoints: raw.len(),
        quality: path::quality(&problem.space, raw),
    });
    if let Some(p) = &solution.processed {
        report.simplified = Some(PathSummary {
            waypoints: simplified.len(),
            quality: path::quality(&problem.space, simplified),
        });
        report.post = Some(p.clone());
    }
    if !report.verified {
        if let (Some(file), true) = (&a.path, a.write_unverified) {
            let dense = path::resample(
                &problem.space,
                simplified,
                setup.path_resolution(),
                rrt_planner::setup::MAX_PATH_ROWS,
            )
            .map_err(|e| CliError::Input(format!("--path-resolution: {e}")))?;
            write_atomic("--path", file, |out| {
                path::write_csv(out, &problem.space, &dense)
            })?;
            report.path_file = Some(file.display().to_string());
            report.path_rows = Some(dense.len());
        }
        report.not_written = unwritten(a, &report);
        print_report(&report, a.json);
        return Err(CliError::Failed(
            "the final path could not be certified collision-free (not verified)".into(),
        ));
    }
    let dense = &solution.dense;
    if let Some(file) = &a.path {
        write_atomic("--path", file, |out| {
            path::write_csv(out, &problem.space, dense)
        })?;
        report.path_file = Some(file.display().to_string());
        report.path_rows = Some(dense.len());
    }
    let written = visual::write_all(a, &models, problem, outcome, dense, &report_title(&report))?;
    report.outputs.extend(written);
    print_report(&report, a.json);
    Ok(())
}

/// Outputs asked for but not written by this run.
fn unwritten(a: &PlanArgs, r: &Report) -> Vec<String> {
    let mut files: Vec<&PathBuf> = [&a.path, &a.animate, &a.gltf]
        .into_iter()
        .flatten()
        .collect();
    files.extend(a.plot.iter());
    files
        .into_iter()
        .map(|f| f.display().to_string())
        .filter(|f| r.path_file.as_ref() != Some(f) && !r.outputs.contains(f))
        .collect()
}

fn report_title(r: &Report) -> String {
    let len = r
        .simplified
        .as_ref()
        .or(r.raw.as_ref())
        .map(|p| p.quality.centre_m)
        .unwrap_or(0.0);
    format!("{}, seed {}, path {} m", r.planner, r.seed, fixed(len, 3))
}

fn no_path_message(stats: &Stats, limit: f64) -> String {
    format!(
        "no path found within {:.1} s (limit {:.1} s): {} iterations, tree sizes {:?}, {} collision and {} distance queries",
        stats.seconds,
        limit,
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
        if m.collision_shapes == 0 {
            return format!(
                "{}: {} links, no collision geometry (free space)",
                m.file, m.links
            );
        }
        format!(
            "{}: {} links, {} collision shapes, box [{}] to [{}] m",
            m.file,
            m.links,
            m.collision_shapes,
            m.bounds_min.map(|v| fixed(v, 3)).join(", "),
            m.bounds_max.map(|v| fixed(v, 3)).join(", ")
        )
    };
    s += &format!("robot       {}\n", b(&r.robot));
    s += &format!("world       {}\n", b(&r.world));
    s += &format!(
        "start       free, clearance {} mm\n",
        fixed(r.start_clearance_m * 1e3, 3)
    );
    s += &format!(
        "planner     {}, seed {}, edges {}\n",
        r.planner, r.seed, r.edges
    );
    let by = if r.searches > 1 && r.solved {
        let local = if r.winning_search_varied {
            ", with local trees"
        } else {
            ""
        };
        format!(" (search {} of {}{local})", r.winning_search, r.searches)
    } else {
        String::new()
    };
    let locals = if r.local_trees > 0 {
        let plural = if r.local_trees == 1 { "" } else { "s" };
        format!(
            ", {} local tree{plural} ({} grafted)",
            r.local_trees, r.grafted_local_trees
        )
    } else {
        String::new()
    };
    s += &format!(
        "result      {} in {:.1} ms{by}, {} iterations, tree sizes {:?}{locals}\n",
        if r.solved { "solved" } else { "NOT solved" },
        r.planning_time_s * 1e3,
        r.iterations,
        r.tree_sizes
    );
    let all = if r.searches > 1 {
        format!(
            ", {} in all {} searches",
            r.all_searches_queries.total(),
            r.searches
        )
    } else {
        String::new()
    };
    s += &format!(
        "queries     {} collision, {} distance (planning{all}); {} and {} after\n",
        r.planning_queries.collision,
        r.planning_queries.distance,
        r.post_queries.collision,
        r.post_queries.distance
    );
    let p = |p: &PathSummary| {
        format!(
            "{} waypoints, centre {} m, rotation {:.4} rad (largest turn {:.4} rad)",
            p.waypoints,
            fixed(p.quality.centre_m, 4),
            p.quality.rotation_rad,
            p.quality.max_rotation_rad
        )
    };
    if let Some(raw) = &r.raw {
        s += &format!("path raw    {}\n", p(raw));
    }
    if let Some(simple) = &r.simplified {
        s += &format!("final       {}\n", p(simple));
    }
    if let Some(post) = &r.post {
        s += &format!(
            "post        {:.1} ms{}\n",
            r.post_time_s * 1e3,
            if post.out_of_time {
                ", cut short by --time-limit"
            } else {
                ""
            }
        );
        if let Some(o) = &post.optimize {
            s += &format!(
                "optimize    cost {} -> {} m ({} of {} rounds improved)\n",
                fixed(o.cost_before, 4),
                fixed(o.cost_after, 4),
                o.improved,
                o.rounds
            );
        }
        if let Some(c) = &post.clearance {
            s += &format!(
                "clearance   target {} mm: smallest waypoint {} -> {} mm; {} waypoints and {} edges still below\n",
                fixed(c.target_m * 1e3, 4),
                fixed(c.before_m * 1e3, 4),
                fixed(c.after_m * 1e3, 4),
                c.waypoints_below.len(),
                c.edges_below.len()
            );
        }
    }
    if r.solved {
        s += &format!(
            "verified    {}\n",
            if r.verified {
                "yes, every edge certified collision-free"
            } else {
                "NO: an edge could not be certified"
            }
        );
    }
    if let Some(c) = r.min_clearance_m {
        s += &format!(
            "clearance   smallest {} mm along the path (sampled every {} mm)\n",
            fixed(c * 1e3, 4),
            fixed(r.clearance_sampling_m * 1e3, 4)
        );
    }
    if let (Some(f), Some(n)) = (&r.path_file, r.path_rows) {
        s += &format!("written     {f} ({n} poses)\n");
    } else if r.verified && r.not_written.is_empty() {
        s += "written     nothing (--path FILE.csv writes the path)\n";
    }
    for o in &r.outputs {
        s += &format!("written     {o}\n");
    }
    for o in &r.not_written {
        if Path::new(o).exists() {
            s += &format!("not written {o} (the older file of that name is left as it was)\n");
        } else {
            s += &format!("not written {o}\n");
        }
    }
    let _ = std::io::stdout().write_all(s.as_bytes());
}

/// `id,parent,tree,x,y,z,qx,qy,qz,qw`, parent -1 for roots; poses as in the
/// path file (root-link world poses).
fn write_tree(
    out: &mut dyn Write,
    space: &rrt_planner::space::StateSpace,
    o: &Outcome,
) -> std::io::Result<()> {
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
    Ok(())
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
