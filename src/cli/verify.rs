//! `verify`: certify any path file against a robot and a world, as the
//! planner certifies its own edges. Exit 0: valid; 1: not valid; 2: bad
//! input.

use std::io::Write;

use serde::Serialize;

use rrt_planner::geometry::fixed;
use rrt_planner::path::{self, Certificate};
use rrt_planner::setup::{Edges, GoalChoice, Options, Setup};

use super::CliError;
use super::args::{GoalArg, VerifyArgs};
use super::setup;

#[derive(Debug, Serialize)]
struct Report<'a> {
    path_file: String,
    /// The columns read, as [`path::PathFile::format`] says.
    path_columns: String,
    #[serde(skip)]
    lines: &'a [usize],
    edges: String,
    goal: String,
    valid: bool,
    /// Shapes the first row puts inside a closed mesh (see
    /// [`rrt_planner::setup::Models::enclosure_warnings`]).
    warnings: Vec<String>,
    /// How far the last row is from the goal, when it is not in it.
    goal_shortfall: Option<String>,
    #[serde(flatten)]
    certificate: &'a Certificate,
}

pub fn run(a: &VerifyArgs) -> Result<(), CliError> {
    let inputs = setup::inputs(&a.files, a.problem.as_deref())?;
    let pf = inputs.file.as_ref();
    let models = setup::load(
        &inputs.robot,
        &inputs.world,
        &inputs.joints,
        &inputs.package_paths,
        None,
    )?;
    let of_file = pf.map(|f| f.options()).unwrap_or_default();
    let goal = match (a.goal, &of_file.goal) {
        (Some(GoalArg::Pose(p)), _) => GoalChoice::Pose {
            pose: p.isometry(),
            position: a.goal_tolerance.map(|t| t.0),
            angle: a.goal_tolerance.and_then(|t| t.1),
        },
        (None, GoalChoice::Pose { pose, .. }) if pf.is_some() => GoalChoice::Pose {
            pose: *pose,
            position: a
                .goal_tolerance
                .map(|t| t.0)
                .or(pf.and_then(|f| f.goal_tolerance.map(|t| t.0))),
            angle: a
                .goal_tolerance
                .or(pf.and_then(|f| f.goal_tolerance))
                .and_then(|t| t.1),
        },
        _ => GoalChoice::Extracted {
            margin: a.goal_margin.or(pf.and_then(|f| f.goal_margin)),
        },
    };
    if a.goal_margin.is_some() && matches!(goal, GoalChoice::Pose { .. }) {
        return Err(CliError::Input(
            "--goal-margin applies to --goal extracted, not to a goal pose".into(),
        ));
    }
    if a.goal_tolerance.is_some() && matches!(goal, GoalChoice::Extracted { .. }) {
        return Err(CliError::Input(
            "--goal-tolerance applies to a goal pose, not to --goal extracted".into(),
        ));
    }
    // A problem file states its start and goal, so both are checked.
    let start_given = a.start.is_some() || pf.is_some();
    let goal_given = a.goal.is_some() || pf.is_some();
    let floor = a.floor.or(pf.and_then(|f| f.floor));
    let bounds = a.bounds.or(of_file.bounds);
    let mut options = Options {
        start: a.start.map(|p| p.isometry()).unwrap_or(of_file.start),
        goal,
        bounds,
        dof: a.dof.unwrap_or(of_file.dof),
        edges: Edges::Certified { floor },
        ..Options::default()
    };
    // Not a planning query: a start (given or the identity standing in)
    // in collision or already in the goal is for the certificate to
    // report, not an input error.
    let set_up =
        |o: Options| Setup::for_paths(&models, o).map_err(|e| CliError::from_setup_in(e, pf));
    let mut s = set_up(options.clone())?;
    let mut file = path::read_path_file(&a.path, &s.problem().space)?;
    if bounds.is_none() {
        // Bounds are a planning choice: a path is held to them only when
        // they are given, so the default box grows to hold every row.
        let (mut lo, mut hi) = s.problem().space.bounds();
        for st in &file.states {
            lo = lo.inf(&st.centre);
            hi = hi.sup(&st.centre);
        }
        if (lo, hi) != s.problem().space.bounds() {
            options.bounds = Some((lo, hi));
            s = set_up(options)?;
            file = path::read_path_file(&a.path, &s.problem().space)?;
        }
    }
    let problem = s.problem();
    let states = &file.states;
    let mut checker = s.checker();
    // The start and the goal are checked when they are given.
    let cert = path::certify(
        &mut checker,
        states,
        start_given.then_some(&problem.start),
        goal_given.then_some(&*problem.goal),
    );
    let goal_shortfall = match (cert.ends_in_goal, states.last()) {
        (Some(false), Some(last)) => problem.goal.shortfall(&checker, last),
        _ => None,
    };
    let edges = s.edges();
    // The first row stands for the whole path: certified motions cannot
    // cross a surface, so every row is inside whatever the first is.
    let warnings = states.first().map_or_else(Vec::new, |first| {
        models.enclosure_warnings(&problem.space.root_pose(first), &rows(&file.lines, 0, 0))
    });
    if !a.json {
        for w in &warnings {
            say!("warning: {w}");
        }
    }
    let report = Report {
        warnings,
        goal_shortfall,
        path_file: a.path.display().to_string(),
        path_columns: file.format.clone(),
        edges,
        goal: problem.goal.describe(),
        valid: cert.is_valid(),
        certificate: &cert,
        lines: &file.lines,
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
            "{}: not a valid path: {}",
            report.path_file,
            problems(&cert, &file.lines, report.goal_shortfall.as_deref()).join("; ")
        )))
    }
}

/// Rows `from` to `to` of the data (0-based) and their lines in the file
/// (`lines[i]`: row `i`'s).
fn rows(lines: &[usize], from: usize, to: usize) -> String {
    let line = |i: usize| lines.get(i).copied().unwrap_or(i + 2);
    if from == to {
        format!("row {from} (line {})", line(from))
    } else {
        format!("rows {from}-{to} (lines {}-{})", line(from), line(to))
    }
}

fn problems(c: &Certificate, lines: &[usize], shortfall: Option<&str>) -> Vec<String> {
    let rows = |from, to| rows(lines, from, to);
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
            "the last row, {}, is not in the goal{}",
            rows(c.rows - 1, c.rows - 1),
            shortfall.map(|m| format!(": {m}")).unwrap_or_default()
        ));
    }
    out
}

fn text(r: &Report<'_>) -> String {
    let c = r.certificate;
    let rows = |from, to| rows(r.lines, from, to);
    let mut s = format!(
        "path        {}: {} rows, columns {}\n",
        r.path_file, c.rows, r.path_columns
    );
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
            "clearance   smallest {} mm, at {}\n",
            fixed(c.min_clearance_m.max(0.0) * 1e3, 4),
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
    for p in problems(c, r.lines, r.goal_shortfall.as_deref()) {
        s += &format!("problem     {p}\n");
    }
    s += &format!(
        "verdict     {}\n",
        if r.valid { "valid" } else { "NOT valid" }
    );
    s
}
