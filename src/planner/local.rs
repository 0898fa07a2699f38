//! Local trees rooted in narrow passages, for RRT-Connect.
//!
//! A tree that must enter a short, tight gap (a part through a slot in a
//! wall) reaches it only by an extension that arrives with the right
//! position and turn at once, which is as rare as the gap is thin. Leaving
//! the gap is easier: from inside, the directions open up within a step
//! or two. So a state found in a gap by the bridge test (ends differing in
//! position only, [`crate::planner::targets::translation_bridge`])
//! becomes the root of a local tree, which grows like the main trees and
//! tries to CONNECT to each of them; once it has met both, its branch
//! between the two meeting points completes the path. (Local trees in narrow passages are
//! Strandberg's idea, "Augmenting RRT-planners with local trees", ICRA
//! 2004; here they never merge into the main trees, they only link.)

use rand::Rng;

use super::targets::{BRIDGE_SPREAD, translation_bridge};
use super::{Budget, Tree, connect, extend};
use crate::problem::Problem;
use crate::space::State;
use crate::validity::Checker;

/// Local trees kept at most. Why a cap: every local tree costs a share of
/// each round, and bridge states also turn up in gaps no path needs.
pub const MAX_LOCAL_TREES: usize = 8;

/// The local trees of one search.
#[derive(Debug, Default)]
pub struct LocalTrees {
    /// Chance per round of seeking a bridge state to root a new tree at.
    share: f64,
    /// Share of the bridge tries whose first end is square to a nearby
    /// obstacle ([`translation_bridge`]).
    square: f64,
    trees: Vec<Local>,
    /// Which tree grows next (they take turns).
    turn: usize,
}

#[derive(Debug)]
struct Local {
    tree: Tree,
    /// Where it met main tree k: (its node, the main tree's node).
    links: [Option<(usize, usize)>; 2],
}

impl LocalTrees {
    /// Local trees seeded in a `share` of the rounds (0: none, and the
    /// search draws no random numbers for them), at bridges whose first
    /// end is square to a nearby obstacle in a share `square` of the tries.
    pub fn new(share: f64, square: f64) -> Self {
        LocalTrees {
            share,
            square,
            ..LocalTrees::default()
        }
    }

    /// The local trees, for pictures and statistics.
    pub fn trees(self) -> impl Iterator<Item = Tree> {
        self.trees.into_iter().map(|l| l.tree)
    }

    /// One round: perhaps roots a new local tree, then grows one towards
    /// `target` and tries to link it to the main trees (start tree first).
    /// Returns a path start to goal once a local tree has met both.
    #[allow(clippy::too_many_arguments)]
    pub fn step<R: Rng + ?Sized>(
        &mut self,
        problem: &Problem,
        checker: &mut Checker<'_>,
        rng: &mut R,
        mains: &[Tree; 2],
        target: &State,
        range: f64,
        budget: &Budget,
    ) -> Option<Vec<State>> {
        if self.share == 0.0 {
            return None;
        }
        if self.trees.len() < MAX_LOCAL_TREES && rng.random::<f64>() < self.share {
            self.seed(problem, checker, rng, mains, range);
        }
        if self.trees.is_empty() {
            return None;
        }
        let l = self.turn % self.trees.len();
        self.turn += 1;
        let local = &mut self.trees[l];
        let (near, _) = local.tree.nearest(problem, target)?;
        let (new, _) = extend(problem, checker, &mut local.tree, near, target, range)?;
        let q = local.tree.states[new];
        for (link, main) in local.links.iter_mut().zip(mains.iter()) {
            if link.is_some() {
                continue;
            }
            let Some((t, _)) = main.nearest(problem, &q) else {
                continue;
            };
            let goal = main.states[t];
            if let Some(id) = connect(problem, checker, &mut local.tree, &goal, range, budget) {
                *link = Some((id, t));
            }
        }
        let (Some((l0, t0)), Some((l1, t1))) = (local.links[0], local.links[1]) else {
            return None;
        };
        let mut path = mains[0].branch(t0);
        path.extend(between(&local.tree, l0, l1).into_iter().skip(1));
        let mut back = mains[1].branch(t1);
        back.reverse();
        path.extend(back.into_iter().skip(1));
        Some(path)
    }

    /// Roots a local tree at a bridge state, unless none is found or it
    /// lies within a step of a tree already there (the main trees reach
    /// such gaps themselves).
    fn seed<R: Rng + ?Sized>(
        &mut self,
        problem: &Problem,
        checker: &mut Checker<'_>,
        rng: &mut R,
        mains: &[Tree; 2],
        range: f64,
    ) {
        let Some(m) = translation_bridge(problem, checker, rng, range * BRIDGE_SPREAD, self.square)
        else {
            return;
        };
        let near = |t: &Tree| t.nearest(problem, &m).is_some_and(|(_, d)| d <= range);
        if mains.iter().any(near) || self.trees.iter().any(|l| near(&l.tree)) {
            return;
        }
        self.trees.push(Local {
            tree: Tree::with_root(&problem.space, m),
            links: [None, None],
        });
    }
}

/// States along `tree` from node `a` to node `b`: up from `a` to their
/// nearest common ancestor, then down to `b`.
fn between(tree: &Tree, a: usize, b: usize) -> Vec<State> {
    let up = |mut n: usize| {
        let mut chain = vec![n];
        while let Some(p) = tree.parents[n] {
            chain.push(p);
            n = p;
        }
        chain
    };
    let (ua, ub) = (up(a), up(b));
    // Both chains end at the root; strip their common tail but its first.
    let common = ua
        .iter()
        .rev()
        .zip(ub.iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let mut ids: Vec<usize> = ua[..=ua.len() - common].to_vec();
    ids.extend(ub[..ub.len() - common].iter().rev());
    ids.into_iter().map(|n| tree.states[n]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::{Rotations, StateSpace};
    use nalgebra::{Point3, UnitQuaternion, Vector3};

    fn at(x: f64) -> State {
        State {
            centre: Vector3::new(x, 0.0, 0.0),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        }
    }

    #[test]
    fn between_goes_up_to_the_common_ancestor_and_down() {
        // 0 - 1 - 2 - 3, and 1 - 4 - 5: node ids are their x.
        let space = StateSpace::new(
            Point3::origin(),
            1.0,
            (Vector3::repeat(-10.0), Vector3::repeat(10.0)),
            [true; 3],
            Rotations::Full,
            at(0.0),
        );
        let mut t = Tree::with_root(&space, at(0.0));
        for (x, parent) in [(1.0, 0), (2.0, 1), (3.0, 2), (4.0, 1), (5.0, 4)] {
            t.add(at(x), Some(parent), f64::NAN);
        }
        let xs = |a, b| {
            between(&t, a, b)
                .iter()
                .map(|s| s.centre.x)
                .collect::<Vec<_>>()
        };
        assert_eq!(xs(3, 5), [3.0, 2.0, 1.0, 4.0, 5.0]);
        assert_eq!(xs(5, 3), [5.0, 4.0, 1.0, 2.0, 3.0]);
        assert_eq!(xs(3, 0), [3.0, 2.0, 1.0, 0.0]);
        assert_eq!(xs(0, 2), [0.0, 1.0, 2.0]);
        assert_eq!(xs(4, 4), [4.0]);
    }
}
