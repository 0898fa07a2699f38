//! Local trees rooted in narrow passages, for RRT-Connect.
//!
//! A tree that must enter a short, tight gap (a part through a slot in a
//! wall) reaches it only by an extension that arrives with the right
//! position and turn at once, which is as rare as the gap is thin. Leaving
//! the gap is easier: from inside, the directions open up within a step
//! or two. So a state found in a gap by the bridge test (ends differing in
//! position only, [`crate::planner::targets::translation_bridge`])
//! becomes the root of a local tree, which grows like the main trees and
//! tries to CONNECT to each of them. Once it meets one, it is grafted into
//! that main tree (its nodes become the main tree's, hanging from the
//! meeting point): the main tree now reaches into the gap, and the search
//! goes on as plain RRT-Connect from there. (Local trees in narrow
//! passages are Strandberg's idea, "Augmenting RRT-planners with local
//! trees", ICRA 2004.) Why graft rather than keep a local tree apart until
//! it has met both: a main tree that holds the gap extends from it
//! towards every target on the far side, where a local tree grows one
//! round in many; on OMPL.app's Twistycool that took the median search
//! from 318 k to 60 k queries (20 seeds, 17 to 20 solved in 60 k rounds).
//! A CONNECT of the other main tree to the graft at once, as RRT-Connect
//! answers an extension, did no better (59 k) and solved twist-key less
//! often (30 of 40 seeds against 36).

use rand::Rng;

use super::gaps::gap_states;
use super::straight::escape;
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
    /// Rounds before the first local tree is sought.
    after: u64,
    /// Rounds so far.
    rounds: u64,
    trees: Vec<Tree>,
    /// Which tree grows next (they take turns).
    turn: usize,
    /// Whether trees were rooted at the gap states ([`gap_states`]): the
    /// first time a local tree is sought.
    gaps_sought: bool,
    /// Trees rooted and grafted so far.
    rooted: usize,
    grafted: usize,
}

impl LocalTrees {
    /// Local trees seeded in a `share` of the rounds (0: none, and the
    /// search draws no random numbers for them), at bridges whose first
    /// end is square to a nearby obstacle in a share `square` of the tries.
    pub fn new(share: f64, square: f64, after: u64) -> Self {
        LocalTrees {
            share,
            square,
            after,
            ..LocalTrees::default()
        }
    }

    /// The local trees not grafted, for pictures and statistics.
    pub fn trees(self) -> impl Iterator<Item = Tree> {
        self.trees.into_iter()
    }

    /// How many local trees were rooted, and how many of them grafted.
    pub fn counts(&self) -> (usize, usize) {
        (self.rooted, self.grafted)
    }

    /// One round: perhaps roots a new local tree, then grows one towards
    /// `target` and tries to CONNECT it to the main trees (start tree
    /// first); grafts it into the first it meets.
    #[allow(clippy::too_many_arguments)]
    pub fn step<R: Rng + ?Sized>(
        &mut self,
        problem: &Problem,
        checker: &mut Checker<'_>,
        rng: &mut R,
        mains: &mut [Tree; 2],
        target: &State,
        range: f64,
        budget: &Budget,
    ) {
        if self.share == 0.0 {
            return;
        }
        self.rounds += 1;
        if self.rounds <= self.after {
            return;
        }
        if self.trees.len() < MAX_LOCAL_TREES && rng.random::<f64>() < self.share {
            self.seed(problem, checker, rng, mains, range, budget);
        }
        if self.trees.is_empty() {
            return;
        }
        let l = self.turn % self.trees.len();
        self.turn += 1;
        let local = &mut self.trees[l];
        let Some((near, _)) = local.nearest(problem, target) else {
            return;
        };
        let Some((new, _)) = extend(problem, checker, local, near, target, range) else {
            return;
        };
        let q = local.states[new];
        for main in mains.iter_mut() {
            let Some((t, _)) = main.nearest(problem, &q) else {
                continue;
            };
            let meet = main.states[t];
            let Some(at) = connect(problem, checker, local, &meet, range, budget) else {
                continue;
            };
            let grafted = self.trees.swap_remove(l);
            main.graft(&grafted, at, t);
            self.grafted += 1;
            return;
        }
    }

    /// Roots a local tree at a bridge state, unless none is found or it
    /// lies within a step of a tree already there (the main trees reach
    /// such gaps themselves). The first time, trees at the gap states
    /// ([`gap_states`]) go first, up to half the trees, each with straight
    /// escape branches at once: a peg in a plate's hole leaves it only
    /// along the hole's axis, which random extensions seldom keep to. (The
    /// bridge seeding then draws as it would without them.)
    fn seed<R: Rng + ?Sized>(
        &mut self,
        problem: &Problem,
        checker: &mut Checker<'_>,
        rng: &mut R,
        mains: &[Tree; 2],
        range: f64,
        budget: &Budget,
    ) {
        if !self.gaps_sought {
            self.gaps_sought = true;
            for g in gap_states(problem, checker) {
                if self.trees.len() == MAX_LOCAL_TREES / 2 {
                    break;
                }
                if self.is_new(problem, mains, &g, range) {
                    let mut tree = Tree::with_root(&problem.space, g);
                    escape(problem, checker, &mut tree, 0, range, budget);
                    self.trees.push(tree);
                    self.rooted += 1;
                }
            }
        }
        let Some(m) = translation_bridge(problem, checker, rng, range * BRIDGE_SPREAD, self.square)
        else {
            return;
        };
        if self.is_new(problem, mains, &m, range) {
            self.trees.push(Tree::with_root(&problem.space, m));
            self.rooted += 1;
        }
    }

    /// No tree (main or local) has a node within `range` of `m`.
    fn is_new(&self, problem: &Problem, mains: &[Tree; 2], m: &State, range: f64) -> bool {
        let near = |t: &Tree| t.nearest(problem, m).is_some_and(|(_, d)| d <= range);
        !(mains.iter().any(near) || self.trees.iter().any(near))
    }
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
    fn a_graft_hangs_the_other_tree_from_the_meeting_node() {
        // Main: 0 - 1. Local (ids are x - 10): 10 - 11 - 12, 11 - 13;
        // its node 12 coincides with main node 1.
        let space = StateSpace::new(
            Point3::origin(),
            1.0,
            (Vector3::repeat(-20.0), Vector3::repeat(20.0)),
            [true; 3],
            Rotations::Full,
            at(0.0),
        );
        let mut main = Tree::with_root(&space, at(0.0));
        main.add(at(1.0), Some(0), 0.5);
        let mut local = Tree::with_root(&space, at(10.0));
        for (x, parent) in [(11.0, 0), (1.0, 1), (13.0, 1)] {
            local.add(at(x), Some(parent), x);
        }
        let ids = main.graft(&local, 2, 1);
        assert_eq!(ids[2], 1, "the meeting node is the main tree's");
        let xs = |id| {
            main.branch(id)
                .iter()
                .map(|s| s.centre.x)
                .collect::<Vec<_>>()
        };
        assert_eq!(xs(ids[0]), [0.0, 1.0, 11.0, 10.0]);
        assert_eq!(xs(ids[3]), [0.0, 1.0, 11.0, 13.0]);
        assert_eq!(main.len(), 5);
        // Clearances stay with their nodes; the meeting node keeps its own.
        assert_eq!(main.clearance[ids[3]], 13.0);
        assert_eq!(main.clearance[1], 0.5);
        let near = main.index.nearest(&space, &main.states, &at(12.9));
        assert_eq!(
            near.map(|n| n.0),
            Some(ids[3]),
            "grafted nodes are in the index"
        );
    }
}
