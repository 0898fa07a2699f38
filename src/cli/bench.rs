//! `bench`: seeded runs per planner and goal through the same library
//! pipeline as planning (run N is exactly the plan `--seed N` gives), as a
//! table and as CSV. Besides the search and post-processing it times what
//! else a user of `rrt-planner --problem` waits for: loading the problem
//! and models, and writing the path CSV.

use std::io::Write;
use std::path::Path;
use std::time::Instant;

use rrt_planner::path;
use rrt_planner::problem_file::ProblemFile;
use rrt_planner::setup::{GoalChoice, Setup, Solution};

use super::CliError;
use super::args::{BenchArgs, GoalArg};
use super::setup;

struct Run {
    problem: String,
    planner: String,
    goal: String,
    seed: u64,
    solved: bool,
    verified: bool,
    planning_s: f64,
    post_s: f64,
    total_s: f64,
    /// Reading the problem file and models, and setting the problem up:
    /// once per problem and row, the same for each of the row's runs.
    load_s: f64,
    /// Writing the final path as CSV (0 when there was none to write).
    write_s: f64,
    queries: u64,
    length_m: f64,
    rotation_rad: f64,
    max_rotation_rad: f64,
    /// The winning search, from 1 as the planning command prints it (1
    /// when none solved), whether it rooted local trees by the search mix,
    /// and how many local trees it rooted and grafted.
    search: usize,
    varied: bool,
    local_trees: usize,
    grafted: usize,
}

fn goal_name(g: &GoalChoice) -> String {
    match g {
        GoalChoice::Extracted { .. } => "extracted".to_string(),
        GoalChoice::Pose { pose, .. } => {
            let t = pose.translation.vector;
            let (r, p, y) = pose.rotation.euler_angles();
            format!(
                "pose {:.3},{:.3},{:.3},{:.3},{:.3},{:.3}",
                t.x, t.y, t.z, r, p, y
            )
        }
    }
}

pub fn run(a: &BenchArgs) -> Result<(), CliError> {
    if let Some(f) = &a.csv {
        super::plan::ensure_writable("--csv", f)?;
    }
    // One problem from the flags, or a suite of problem files.
    let files: Vec<Option<&Path>> = if a.search.problems.is_empty() {
        vec![None]
    } else {
        a.search
            .problems
            .iter()
            .map(|p| Some(p.as_path()))
            .collect()
    };
    let started = Instant::now();
    let mut runs = Vec::new();
    let mut rows = Vec::new();
    for file in files {
        let loading = Instant::now();
        let inputs = setup::inputs(&a.files, file)?;
        let models = setup::load(
            &inputs.robot,
            &inputs.world,
            &inputs.joints,
            &inputs.package_paths,
            a.search.threads,
        )?;
        let load_s = loading.elapsed().as_secs_f64();
        let name = inputs
            .file
            .as_ref()
            .map(|f| f.name.clone())
            .unwrap_or_else(|| inputs.world.display().to_string());
        let problem = Problem {
            models: &models,
            file: inputs.file.as_ref(),
            name: &name,
            load_s,
        };
        bench_problem(a, &problem, &mut runs, &mut rows)?;
    }
    // New columns go at the end, so scripts reading the older ones by
    // position keep working.
    let csv = to_csv(&runs);
    let text = format!(
        "{}({} runs in {:.1} s)\n\n{csv}\n",
        table(&runs, &rows),
        runs.len(),
        started.elapsed().as_secs_f64()
    );
    // A closed pipe (`| head`) ends the output, not the run: the CSV file
    // is still written.
    let _ = std::io::stdout().write_all(text.as_bytes());
    if let Some(f) = &a.csv {
        super::plan::write_atomic("--csv", f, |out| out.write_all(csv.as_bytes()))?;
    }
    Ok(())
}

/// Table rows: (problem, goal, planner).
type Row = (String, String, String);

/// One problem of the bench, loaded.
struct Problem<'a> {
    models: &'a rrt_planner::setup::Models,
    file: Option<&'a ProblemFile>,
    name: &'a str,
    /// Seconds reading the problem file and loading the models.
    load_s: f64,
}

fn bench_problem(
    a: &BenchArgs,
    pb: &Problem<'_>,
    runs: &mut Vec<Run>,
    rows: &mut Vec<Row>,
) -> Result<(), CliError> {
    let (models, file, problem) = (pb.models, pb.file, pb.name);
    let mut planners: Vec<String> = a.search.planner.iter().cloned().collect();
    planners.extend(a.planners.iter().cloned());
    if planners.is_empty()
        && let Some(p) = file.and_then(|f| f.planner.clone())
    {
        planners.push(p);
    }
    if planners.is_empty() {
        planners = rrt_planner::planner::registry()
            .iter()
            .map(|e| e.name.to_string())
            .collect();
    }
    planners.dedup();
    // A problem's own goal is the default: never another model's (`None`:
    // the problem file's, or `extracted`).
    let mut goals: Vec<Option<GoalArg>> = a.search.goal.iter().map(|g| Some(*g)).collect();
    goals.extend(a.goals.iter().map(|g| Some(*g)));
    if goals.is_empty() {
        goals.push(None);
    }
    if a.search.goal_bias.is_some() && !planners.iter().any(|p| p == "rrt") {
        return Err(CliError::Input(
            "--goal-bias applies to rrt only, which this bench does not run".into(),
        ));
    }
    // What the loader and the setup noticed, once per problem.
    let mut warned = std::collections::HashSet::new();
    for w in models
        .tree
        .warnings()
        .iter()
        .chain(models.world.tree().warnings())
    {
        if warned.insert(w.to_string()) {
            say!("warning: {problem}: {w}");
        }
    }
    for goal in &goals {
        for planner in &planners {
            let mut options = setup::options(&a.search, *goal, planner, file)?;
            if planner != "rrt" {
                options.planner_params.remove("goal-bias");
            }
            let goal = goal_name(&options.goal);
            let setting_up = Instant::now();
            let s = Setup::new(models, options).map_err(|e| CliError::from_setup_in(e, file))?;
            let load_s = pb.load_s + setting_up.elapsed().as_secs_f64();
            for w in s.warnings() {
                if warned.insert(w.clone()) {
                    say!("warning: {problem}: {w}");
                }
            }
            rows.push((problem.to_string(), goal.clone(), planner.clone()));
            // (Saturating: seeds near u64::MAX run fewer times, never wrap.)
            for seed in a.first_seed..=a.first_seed.saturating_add(a.runs - 1) {
                let sol = s
                    .solve(seed, &mut |_, _| {})
                    .map_err(|e| CliError::from_setup_in(e, file))?;
                let mut run = record(&s, &sol, problem, planner, goal.clone());
                run.load_s = load_s;
                run.write_s = write_seconds(&s, &sol)?;
                runs.push(run);
            }
        }
    }
    Ok(())
}

/// Seconds writing the path CSV a plan with `--path` writes (to an
/// anonymous temporary file: the same formatting and system calls).
fn write_seconds(s: &Setup<'_>, sol: &Solution) -> Result<f64, CliError> {
    if !sol.verified {
        return Ok(0.0);
    }
    let started = Instant::now();
    let err = |e: std::io::Error| CliError::Output(format!("timing the path CSV: {e}"));
    let file = tempfile::tempfile().map_err(err)?;
    let mut out = std::io::BufWriter::new(file);
    path::write_csv(&mut out, &s.problem().space, &sol.dense).map_err(err)?;
    out.flush().map_err(err)?;
    Ok(started.elapsed().as_secs_f64())
}

fn record(s: &Setup<'_>, sol: &Solution, problem: &str, planner: &str, goal: String) -> Run {
    let q = sol
        .simplified
        .as_ref()
        .map(|p| path::quality(&s.problem().space, p));
    Run {
        problem: problem.to_string(),
        planner: planner.to_string(),
        goal,
        seed: sol.seed,
        solved: sol.solved(),
        verified: sol.verified,
        planning_s: sol.planning_seconds,
        post_s: sol.post_seconds,
        total_s: sol.total_seconds,
        load_s: 0.0,
        write_s: 0.0,
        queries: sol.stats().queries.total() + sol.post_queries.total(),
        length_m: q.map_or(f64::NAN, |l| l.centre_m),
        rotation_rad: q.map_or(f64::NAN, |l| l.rotation_rad),
        max_rotation_rad: q.map_or(f64::NAN, |l| l.max_rotation_rad),
        search: sol.searches.winner + 1,
        varied: sol.searches.varied,
        local_trees: sol.stats().local_trees,
        grafted: sol.stats().grafted,
    }
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

fn sorted(v: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = v.collect();
    v.sort_by(f64::total_cmp);
    v
}

fn table(runs: &[Run], rows: &[Row]) -> String {
    let mut out = format!(
        "{:<16} {:<12} {:<41} {:>7} {:>8} {:>10} {:>9} {:>10} {:>9} {:>9} {:>9} {:>9} {:>12} {:>9} {:>8} {:>8}\n",
        "problem",
        "planner",
        "goal",
        "solved",
        "verified",
        "plan ms",
        "p90 ms",
        "total ms",
        "post ms",
        "load ms",
        "whole ms",
        "p90 whole",
        "queries/run",
        "length m",
        "turn rad",
        "max turn"
    );
    for (problem, goal, p) in rows {
        {
            let rs: Vec<&Run> = runs
                .iter()
                .filter(|r| &r.problem == problem && &r.planner == p && &r.goal == goal)
                .collect();
            // Unsolved runs count at the time they used up.
            let plan = sorted(rs.iter().map(|r| r.planning_s * 1e3));
            let total = sorted(rs.iter().map(|r| r.total_s * 1e3));
            let post = sorted(rs.iter().map(|r| r.post_s * 1e3));
            let load = sorted(rs.iter().map(|r| r.load_s * 1e3));
            let whole = sorted(rs.iter().map(|r| r.whole_s() * 1e3));
            let queries = sorted(rs.iter().map(|r| r.queries as f64));
            let solved: Vec<&&Run> = rs.iter().filter(|r| r.solved).collect();
            let length = sorted(solved.iter().map(|r| r.length_m));
            let turn = sorted(solved.iter().map(|r| r.rotation_rad));
            let max_turn = sorted(solved.iter().map(|r| r.max_rotation_rad));
            out += &format!(
                "{:<16} {:<12} {:<41} {:>3}/{:<3} {:>8} {:>10.1} {:>9.1} {:>10.1} {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>12.0} {:>9} {:>8.3} {:>8.3}\n",
                problem,
                p,
                goal,
                solved.len(),
                rs.len(),
                rs.iter().filter(|r| r.verified).count(),
                quantile(&plan, 0.5),
                quantile(&plan, 0.9),
                quantile(&total, 0.5),
                quantile(&post, 0.5),
                quantile(&load, 0.5),
                quantile(&whole, 0.5),
                quantile(&whole, 0.9),
                quantile(&queries, 0.5),
                rrt_planner::geometry::fixed(quantile(&length, 0.5), 3),
                quantile(&turn, 0.5),
                quantile(&max_turn, 0.5)
            );
        }
    }
    out
}

impl Run {
    /// What one `rrt-planner --problem ... --path FILE.csv` run waits for,
    /// less starting the process: loading, search, post-processing, writing.
    fn whole_s(&self) -> f64 {
        self.load_s + self.total_s + self.write_s
    }
}

fn to_csv(runs: &[Run]) -> String {
    let mut s = String::from(
        "problem,planner,goal,seed,solved,verified,planning_s,post_s,total_s,queries,length_m,rotation_rad,max_rotation_rad,load_s,write_s,whole_s,search,varied,local_trees,grafted\n",
    );
    for r in runs {
        s += &format!(
            "\"{}\",{},\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            r.problem,
            r.planner,
            r.goal,
            r.seed,
            r.solved,
            r.verified,
            r.planning_s,
            r.post_s,
            r.total_s,
            r.queries,
            r.length_m,
            r.rotation_rad,
            r.max_rotation_rad,
            r.load_s,
            r.write_s,
            r.whole_s(),
            r.search,
            r.varied,
            r.local_trees,
            r.grafted
        );
    }
    s
}
