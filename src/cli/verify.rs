//! `verify`: certify any path file against a robot and a world, as the
//! planner certifies its own edges. Exit 0: valid; 1: not valid; 2: bad
//! input.

use std::io::Write;

use serde::Serialize;

use crate::path::{self, Certificate};
use crate::validity::{Checker, EdgeMode};

use super::CliError;
use super::args::{EdgesArg, SearchArgs, VerifyArgs};
use super::setup;

#[derive(Debug, Serialize)]
struct Report<'a> {
    path_file: String,
    edges: String,
    goal: String,
    valid: bool,
    #[serde(flatten)]
    certificate: &'a Certificate,
}

pub fn run(a: &VerifyArgs) -> Result<(), CliError> {
    let models = setup::load(&a.model.robot, &a.model.world, &a.model.joints)?;
    let search = SearchArgs {
        planner: crate::planner::PlannerKind::RrtConnect,
        start: a.start,
        goal: a.goal,
        goal_margin: a.goal_margin,
        goal_tolerance: a.goal_tolerance,
        bounds: a.bounds,
        dof: a.dof,
        range: None,
        goal_bias: 0.0,
        time_limit: 1.0,
        max_iterations: None,
        edges: EdgesArg::Certified,
        resolution: None,
        floor: a.floor,
        no_simplify: true,
        shortcuts: 0,
    };
    let (problem, mode, _) = setup::problem(&models, &search, a.goal)?;
    let states = path::read_csv(&a.path, &problem.space)?;
    let mut checker = Checker::new(&models.world, &models.part, &problem.space, mode);
    let cert = path::certify(
        &mut checker,
        &states,
        Some(&problem.start),
        Some(&*problem.goal),
    );
    let file = a.path.display().to_string();
    let edges = match mode {
        EdgeMode::Certified { floor } => format!("certified (floor {floor} m)"),
        EdgeMode::Discrete { resolution } => format!("discrete (resolution {resolution} m)"),
    };
    let report = Report {
        path_file: file.clone(),
        edges,
        goal: problem.goal.describe(),
        valid: cert.is_valid(),
        certificate: &cert,
    };
    if a.json {
        let text =
            serde_json::to_string(&report).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
        let _ = writeln!(std::io::stdout(), "{text}");
    } else {
        let _ = std::io::stdout().write_all(text(&report).as_bytes());
    }
    if cert.is_valid() {
        Ok(())
    } else {
        Err(CliError::Failed(format!(
            "{file}: not a valid path: {}",
            problems(&cert).join("; ")
        )))
    }
}

/// Row `i` of the data (0-based) is on line `i + 2` of the file.
fn rows(from: usize, to: usize) -> String {
    if from == to {
        format!("row {from} (line {})", from + 2)
    } else {
        format!("rows {from}-{to} (lines {}-{})", from + 2, to + 2)
    }
}

fn problems(c: &Certificate) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(r) = c.out_of_bounds_row {
        out.push(format!("{} has its centre outside the bounds", rows(r, r)));
    }
    if let Some(col) = &c.collision {
        out.push(if col.in_collision {
            let touching = col
                .contacts
                .iter()
                .map(|(p, w)| format!("{p} touches {w}"))
                .collect::<Vec<_>>()
                .join(", ");
            format!(
                "the motion of {} collides at {:.1}% of the way: {}",
                rows(col.from_row, col.to_row),
                col.fraction * 100.0,
                if touching.is_empty() {
                    "touches the world".into()
                } else {
                    touching
                }
            )
        } else {
            format!(
                "the motion of {} comes closer than the checker's floor at {:.1}% of the way (not proven free)",
                rows(col.from_row, col.to_row),
                col.fraction * 100.0
            )
        });
    }
    if c.starts_at_start == Some(false) {
        out.push("row 0 is not the start".into());
    }
    if c.ends_in_goal == Some(false) {
        out.push(format!(
            "the last row, {}, is not in the goal",
            rows(c.rows - 1, c.rows - 1)
        ));
    }
    out
}

fn text(r: &Report<'_>) -> String {
    let c = r.certificate;
    let mut s = format!("path        {}: {} rows\n", r.path_file, c.rows);
    s += &format!(
        "motions     {}, edges {}\n",
        if c.motions_certified {
            "every motion certified"
        } else {
            "NOT certified"
        },
        r.edges
    );
    if c.min_clearance_m.is_finite() {
        s += &format!(
            "clearance   smallest {:.4} mm, at {}\n",
            c.min_clearance_m.max(0.0) * 1e3,
            rows(c.min_clearance_row, c.min_clearance_row)
        );
    }
    if let Some(at) = c.starts_at_start {
        s += &format!(
            "start       row 0 {} the start\n",
            if at { "is" } else { "is NOT" }
        );
    }
    if let Some(inside) = c.ends_in_goal {
        s += &format!(
            "goal        the last row {} in the goal, {}\n",
            if inside { "is" } else { "is NOT" },
            r.goal
        );
    }
    for p in problems(c) {
        s += &format!("problem     {p}\n");
    }
    s += &format!(
        "verdict     {}\n",
        if r.valid { "valid" } else { "NOT valid" }
    );
    s
}
