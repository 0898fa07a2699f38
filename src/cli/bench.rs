//! `bench`: seeded runs per planner and goal, as a table and as CSV.

use std::io::Write;
use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::path;
use crate::planner::{self, PlannerKind};
use crate::validity::Checker;

use super::CliError;
use super::args::{BenchArgs, GoalArg, PoseArg};
use super::setup;

/// The SM-465 reference goal: displaced (0, -0.160, +0.370), no rotation.
pub const REFERENCE_GOAL: [f64; 6] = [0.0, -0.160, 0.370, 0.0, 0.0, 0.0];

struct Run {
    planner: PlannerKind,
    goal: String,
    seed: u64,
    solved: bool,
    seconds: f64,
    queries: u64,
    length_m: f64,
}

pub fn run(a: &BenchArgs) -> Result<(), CliError> {
    let models = setup::load(&a.model.robot, &a.model.world, &a.model.joints)?;
    if let Some(f) = &a.csv {
        super::plan::ensure_writable("--csv", f)?;
    }
    let planners = if a.planners.is_empty() {
        vec![PlannerKind::RrtConnect, PlannerKind::Rrt]
    } else {
        a.planners.clone()
    };
    let goals = if a.goals.is_empty() {
        vec![GoalArg::Extracted, GoalArg::Pose(PoseArg(REFERENCE_GOAL))]
    } else {
        a.goals.clone()
    };
    let mut runs = Vec::new();
    let started = Instant::now();
    for &goal in &goals {
        let goal_name = match goal {
            GoalArg::Extracted => "extracted".to_string(),
            GoalArg::Pose(p) => format!("pose {:?}", p.0),
        };
        let (problem, mode, mut settings) = setup::problem(&models, &a.search, Some(goal))?;
        for &planner in &planners {
            settings.range = a.search.range.unwrap_or_else(|| planner.default_range());
            for seed in 1..=a.runs {
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                let mut checker = Checker::new(&models.world, &models.part, &problem.space, mode);
                let o = planner::plan(
                    planner,
                    &problem,
                    &mut checker,
                    &settings,
                    &mut rng,
                    &mut |_, _| {},
                );
                let length_m = match &o.path {
                    Some(p) if !a.search.no_simplify => {
                        let s = path::simplify(&mut checker, p, a.search.shortcuts, &mut rng);
                        path::length(&problem.space, &s).centre_m
                    }
                    Some(p) => path::length(&problem.space, p).centre_m,
                    None => f64::NAN,
                };
                runs.push(Run {
                    planner,
                    goal: goal_name.clone(),
                    seed,
                    solved: o.path.is_some(),
                    seconds: o.stats.seconds,
                    queries: o.stats.queries.collision + o.stats.queries.distance,
                    length_m,
                });
            }
        }
    }
    print_table(&runs, &planners, &goals_names(&goals));
    println!(
        "({} runs in {:.1} s)",
        runs.len(),
        started.elapsed().as_secs_f64()
    );
    let csv = to_csv(&runs);
    println!("\n{csv}");
    if let Some(f) = &a.csv {
        std::fs::File::create(f)
            .and_then(|mut file| file.write_all(csv.as_bytes()))
            .map_err(|e| CliError::Input(format!("--csv {}: {e}", f.display())))?;
    }
    Ok(())
}

fn goals_names(goals: &[GoalArg]) -> Vec<String> {
    goals
        .iter()
        .map(|g| match g {
            GoalArg::Extracted => "extracted".to_string(),
            GoalArg::Pose(p) => format!("pose {:?}", p.0),
        })
        .collect()
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

fn print_table(runs: &[Run], planners: &[PlannerKind], goals: &[String]) {
    println!(
        "{:<12} {:<40} {:>7} {:>10} {:>10} {:>12} {:>10}",
        "planner", "goal", "solved", "median ms", "p90 ms", "queries/run", "length m"
    );
    for goal in goals {
        for &p in planners {
            let rs: Vec<&Run> = runs
                .iter()
                .filter(|r| r.planner == p && &r.goal == goal)
                .collect();
            // Unsolved runs count at the time limit they used up.
            let mut times: Vec<f64> = rs.iter().map(|r| r.seconds * 1e3).collect();
            times.sort_by(f64::total_cmp);
            let mut queries: Vec<f64> = rs.iter().map(|r| r.queries as f64).collect();
            queries.sort_by(f64::total_cmp);
            let mut lengths: Vec<f64> =
                rs.iter().filter(|r| r.solved).map(|r| r.length_m).collect();
            lengths.sort_by(f64::total_cmp);
            println!(
                "{:<12} {:<40} {:>3}/{:<3} {:>10.1} {:>10.1} {:>12.0} {:>10.3}",
                p.name(),
                goal,
                rs.iter().filter(|r| r.solved).count(),
                rs.len(),
                quantile(&times, 0.5),
                quantile(&times, 0.9),
                quantile(&queries, 0.5),
                quantile(&lengths, 0.5)
            );
        }
    }
}

fn to_csv(runs: &[Run]) -> String {
    let mut s = String::from("planner,goal,seed,solved,time_s,queries,length_m\n");
    for r in runs {
        s += &format!(
            "{},\"{}\",{},{},{},{},{}\n",
            r.planner.name(),
            r.goal,
            r.seed,
            r.solved,
            r.seconds,
            r.queries,
            r.length_m
        );
    }
    s
}
