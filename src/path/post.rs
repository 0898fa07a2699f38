//! The post-processing pipeline: from the planner's raw path to the one a
//! person would take. Order and why:
//! 1. move the end within a region goal ([`improve_goal`]): a raw path
//!    often wanders on after it could have left straight, and everything
//!    after that point is wasted work for the later steps;
//! 2. drop redundant waypoints, twist removal from suffixes
//!    ([`untwist_suffixes`]), then whole, translation-only, rotation-only
//!    and twist shortcuts ([`partial_shortcuts`]), then drop redundant
//!    waypoints again; for a symmetric part, stretches relabelled by its
//!    symmetries ([`relabel_symmetric`]) and shortcuts again;
//! 3. move the end and untwist again (the shortened path may now leave
//!    earlier);
//! 4. turning less at each waypoint, the centre giving way ([`deflate`]):
//!    what a shortcut cannot do when the straight version collides;
//! 5. corner cutting ([`smooth`]), then deflating again: the corners are
//!    new waypoints, each free to turn less;
//! 6. a clearance margin, if asked ([`push_clearance`]);
//! 7. anytime improvement within a budget, if asked ([`optimize`]).
//!
//! Every step keeps only `Free` edges; the caller re-validates the result
//! with [`super::validate`] like any path.

use std::time::{Duration, Instant};

use rand::Rng;

use super::{
    ClearanceReport, OptimizeReport, PathQuality, deflate, improve_goal, optimize,
    partial_shortcuts, push_clearance, quality, relabel_symmetric, smooth, untwist_suffixes,
};
use crate::problem::Problem;
use crate::space::State;
use crate::validity::Checker;

/// Goal states sampled per goal-improvement step, besides the
/// shortest-way-out candidates.
const GOAL_SAMPLES: usize = 8;
/// Corner-cutting passes.
const SMOOTH_PASSES: usize = 2;

/// What post-processing does.
#[derive(Debug, Clone, PartialEq)]
pub struct PostOptions {
    /// Random shortcut attempts (whole, translation-only, rotation-only).
    pub shortcuts: usize,
    /// Move the path's end within a region goal.
    pub better_goal: bool,
    /// Lower each waypoint's turn, moving its centre if need be.
    pub deflate: bool,
    /// Corner cutting after shortcutting.
    pub smooth: bool,
    /// Keep at least this clearance (metres) where the geometry allows.
    pub clearance: Option<f64>,
    /// Keep improving the cost for this long after the other steps.
    pub optimize: Option<Duration>,
}

impl Default for PostOptions {
    fn default() -> Self {
        PostOptions {
            shortcuts: super::DEFAULT_SHORTCUTS,
            better_goal: true,
            deflate: true,
            smooth: true,
            clearance: None,
            optimize: None,
        }
    }
}

/// One step's effect.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StepReport {
    /// The step's name: `goal`, `shortcut`, `symmetry`, `deflate`,
    /// `smooth`, `clearance` or `optimize`.
    pub step: &'static str,
    /// The path after the step.
    pub quality: PathQuality,
    /// Wall-clock seconds the step took.
    pub seconds: f64,
    /// Collision and distance queries the step made.
    pub queries: u64,
}

/// The post-processed path and what each step did.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Processed {
    /// The post-processed path: start first, last state in the goal, every
    /// edge `Free` under the checker's edge mode.
    #[serde(skip)]
    pub path: Vec<State>,
    /// Quality of the raw path, before any step.
    pub raw: PathQuality,
    /// Quality of the final path.
    pub quality: PathQuality,
    /// Every step that ran, in order.
    pub steps: Vec<StepReport>,
    /// What the clearance step achieved, when asked for.
    pub clearance: Option<ClearanceReport>,
    /// What anytime improvement achieved, when asked for.
    pub optimize: Option<OptimizeReport>,
    /// Wall-clock seconds of the whole post-processing.
    pub seconds: f64,
    /// The deadline cut some step short.
    pub out_of_time: bool,
}

/// Post-processes a raw planned path (start first, last state in the goal,
/// every edge `Free`) for `problem`. Every loop stops at `deadline`.
pub fn post_process<R: Rng>(
    checker: &mut Checker<'_>,
    problem: &Problem,
    raw: &[State],
    opts: &PostOptions,
    rng: &mut R,
    deadline: Instant,
) -> Processed {
    let started = Instant::now();
    let space = checker.space();
    let goal = &*problem.goal;
    let mut steps = Vec::new();
    let mut path = raw.to_vec();
    let mut clearance = None;
    let mut optimized = None;
    let mut step =
        |name: &'static str, checker: &mut Checker<'_>, path: &[State], t0: Instant, q0: u64| {
            steps.push(StepReport {
                step: name,
                quality: quality(space, path),
                seconds: t0.elapsed().as_secs_f64(),
                queries: queries(checker) - q0,
            });
        };
    if path.len() >= 2 {
        if opts.better_goal {
            let (t0, q0) = (Instant::now(), queries(checker));
            if let Some(p) = improve_goal(checker, goal, &path, GOAL_SAMPLES, rng, deadline) {
                path = p;
            }
            step("goal", checker, &path, t0, q0);
        }
        let after_goal = path.clone();
        let (t0, q0) = (Instant::now(), queries(checker));
        // Redundant waypoints go first: raw paths have dozens, bisection
        // drops most in a few certifications, and untwisting and the
        // partial shortcuts' stall rule both cost in proportion to them.
        path = super::shortcut::remove_redundant_until(checker, path, Some(deadline));
        path = untwist_suffixes(checker, goal, path, deadline);
        path = partial_shortcuts(checker, path, opts.shortcuts, rng, deadline);
        path = super::shortcut::remove_redundant_until(checker, path, Some(deadline));
        step("shortcut", checker, &path, t0, q0);
        // A symmetric part may have passed a narrow place in an attitude
        // far from both ends, which no shortcut undoes (see
        // [`relabel_symmetric`]); shortcut again where it moved.
        let symmetries = checker.part_symmetries();
        if !symmetries.is_empty() {
            let (t0, q0) = (Instant::now(), queries(checker));
            let before = path.clone();
            path = relabel_symmetric(checker, goal, path, &symmetries, deadline);
            if path != before {
                path = partial_shortcuts(checker, path, opts.shortcuts, rng, deadline);
                path = super::shortcut::remove_redundant_until(checker, path, Some(deadline));
            }
            step("symmetry", checker, &path, t0, q0);
        }
        // The shortened path may leave earlier, or untwist further, now.
        let (t0, q0) = (Instant::now(), queries(checker));
        // Unless shortcutting changed nothing: the same path would meet the
        // same candidates again (all but the random samples, which the
        // first pass drew from the same late points).
        if opts.better_goal
            && path != after_goal
            && let Some(p) = improve_goal(checker, goal, &path, GOAL_SAMPLES, rng, deadline)
        {
            path = p;
        }
        path = untwist_suffixes(checker, goal, path, deadline);
        step("goal", checker, &path, t0, q0);
        if opts.deflate {
            let (t0, q0) = (Instant::now(), queries(checker));
            path = deflate(checker, path, rng, deadline);
            step("deflate", checker, &path, t0, q0);
        }
        if opts.smooth {
            let (t0, q0) = (Instant::now(), queries(checker));
            path = smooth(checker, path, SMOOTH_PASSES, deadline);
            step("smooth", checker, &path, t0, q0);
        }
        // Corner cutting leaves new waypoints, each free to turn less.
        if opts.deflate && opts.smooth {
            let (t0, q0) = (Instant::now(), queries(checker));
            path = deflate(checker, path, rng, deadline);
            step("deflate", checker, &path, t0, q0);
        }
        if let Some(target) = opts.clearance {
            let (t0, q0) = (Instant::now(), queries(checker));
            let (p, report) = push_clearance(checker, path, target, rng, deadline);
            path = p;
            clearance = Some(report);
            step("clearance", checker, &path, t0, q0);
        }
        if let Some(budget) = opts.optimize {
            let (t0, q0) = (Instant::now(), queries(checker));
            let until = deadline.min(Instant::now() + budget);
            let (p, report) = optimize(checker, goal, path, rng, until);
            path = p;
            optimized = Some(report);
            step("optimize", checker, &path, t0, q0);
        }
    }
    let out_of_time = Instant::now() >= deadline;
    Processed {
        raw: quality(space, raw),
        quality: quality(space, &path),
        path,
        steps,
        clearance,
        optimize: optimized,
        seconds: started.elapsed().as_secs_f64(),
        out_of_time,
    }
}

fn queries(checker: &Checker<'_>) -> u64 {
    checker.counts.collision + checker.counts.distance
}
