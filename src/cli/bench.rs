//! `bench`: seeded runs per planner and goal through the same library
//! pipeline as planning (run N is exactly the plan `--seed N` gives), as a
//! table and as CSV.

use std::time::Instant;

use rrt_planner::path;
use rrt_planner::setup::{Setup, Solution};

use super::CliError;
use super::args::{BenchArgs, GoalArg};
use super::setup;

struct Run {
    planner: String,
    goal: String,
    seed: u64,
    solved: bool,
    verified: bool,
    planning_s: f64,
    post_s: f64,
    total_s: f64,
    queries: u64,
    length_m: f64,
    rotation_rad: f64,
}

fn goal_name(g: &GoalArg) -> String {
    match g {
        GoalArg::Extracted => "extracted".to_string(),
        GoalArg::Pose(p) => format!("pose {:?}", p.0),
    }
}

pub fn run(a: &BenchArgs) -> Result<(), CliError> {
    let models = setup::load(&a.model.robot, &a.model.world, &a.model.joints)?;
    if let Some(f) = &a.csv {
        super::plan::ensure_writable("--csv", f)?;
    }
    let mut planners: Vec<String> = a.search.planner.iter().cloned().collect();
    planners.extend(a.planners.iter().cloned());
    if planners.is_empty() {
        planners = rrt_planner::planner::registry()
            .iter()
            .map(|e| e.name.to_string())
            .collect();
    }
    planners.dedup();
    // A problem's own goal is the default: never another model's.
    let mut goals: Vec<GoalArg> = a.search.goal.iter().copied().collect();
    goals.extend(a.goals.iter().copied());
    if goals.is_empty() {
        goals.push(GoalArg::Extracted);
    }
    if a.search.goal_bias.is_some() && !planners.iter().any(|p| p == "rrt") {
        return Err(CliError::Input(
            "--goal-bias applies to rrt only, which this bench does not run".into(),
        ));
    }
    let mut runs = Vec::new();
    let started = Instant::now();
    for goal in &goals {
        for planner in &planners {
            let mut options = setup::options(&a.search, Some(*goal), planner)?;
            if planner != "rrt" {
                options.planner_params.remove("goal-bias");
            }
            let s = Setup::new(&models, options).map_err(CliError::from_setup)?;
            for seed in 1..=a.runs {
                let sol = s
                    .solve(seed, &mut |_, _| {})
                    .map_err(CliError::from_setup)?;
                runs.push(record(&s, &sol, planner, goal_name(goal)));
            }
        }
    }
    let names: Vec<String> = goals.iter().map(goal_name).collect();
    print_table(&runs, &planners, &names);
    println!(
        "({} runs in {:.1} s)",
        runs.len(),
        started.elapsed().as_secs_f64()
    );
    let csv = to_csv(&runs);
    println!("\n{csv}");
    if let Some(f) = &a.csv {
        super::plan::write_atomic("--csv", f, |out| out.write_all(csv.as_bytes()))?;
    }
    Ok(())
}

fn record(s: &Setup<'_>, sol: &Solution, planner: &str, goal: String) -> Run {
    let length = sol
        .simplified
        .as_ref()
        .map(|p| path::length(&s.problem().space, p));
    Run {
        planner: planner.to_string(),
        goal,
        seed: sol.seed,
        solved: sol.solved(),
        verified: sol.verified,
        planning_s: sol.planning_seconds,
        post_s: sol.post_seconds,
        total_s: sol.total_seconds,
        queries: sol.stats().queries.total() + sol.post_queries.total(),
        length_m: length.map_or(f64::NAN, |l| l.centre_m),
        rotation_rad: length.map_or(f64::NAN, |l| l.rotation_rad),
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

fn print_table(runs: &[Run], planners: &[String], goals: &[String]) {
    println!(
        "{:<12} {:<40} {:>7} {:>8} {:>10} {:>9} {:>10} {:>9} {:>12} {:>9} {:>8}",
        "planner",
        "goal",
        "solved",
        "verified",
        "plan ms",
        "p90 ms",
        "total ms",
        "post ms",
        "queries/run",
        "length m",
        "turn rad"
    );
    for goal in goals {
        for p in planners {
            let rs: Vec<&Run> = runs
                .iter()
                .filter(|r| &r.planner == p && &r.goal == goal)
                .collect();
            // Unsolved runs count at the time they used up.
            let plan = sorted(rs.iter().map(|r| r.planning_s * 1e3));
            let total = sorted(rs.iter().map(|r| r.total_s * 1e3));
            let post = sorted(rs.iter().map(|r| r.post_s * 1e3));
            let queries = sorted(rs.iter().map(|r| r.queries as f64));
            let solved: Vec<&&Run> = rs.iter().filter(|r| r.solved).collect();
            let length = sorted(solved.iter().map(|r| r.length_m));
            let turn = sorted(solved.iter().map(|r| r.rotation_rad));
            println!(
                "{:<12} {:<40} {:>3}/{:<3} {:>8} {:>10.1} {:>9.1} {:>10.1} {:>9.1} {:>12.0} {:>9.3} {:>8.3}",
                p,
                goal,
                solved.len(),
                rs.len(),
                rs.iter().filter(|r| r.verified).count(),
                quantile(&plan, 0.5),
                quantile(&plan, 0.9),
                quantile(&total, 0.5),
                quantile(&post, 0.5),
                quantile(&queries, 0.5),
                quantile(&length, 0.5),
                quantile(&turn, 0.5)
            );
        }
    }
}

fn to_csv(runs: &[Run]) -> String {
    let mut s = String::from(
        "planner,goal,seed,solved,verified,planning_s,post_s,total_s,queries,length_m,rotation_rad\n",
    );
    for r in runs {
        s += &format!(
            "{},\"{}\",{},{},{},{},{},{},{},{},{}\n",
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
            r.rotation_rad
        );
    }
    s
}
