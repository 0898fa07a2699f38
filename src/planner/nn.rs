//! Nearest neighbours under the SE(3) metric, through an incremental k-d
//! tree on the part's centre. The metric is at least the centre distance,
//! so pruning a subtree by its centre-space distance is exact.

use crate::space::{State, StateSpace};

/// Below this many nodes a linear scan beats walking the k-d tree.
pub const LINEAR_SCAN_BELOW: usize = 32;

#[derive(Debug, Clone, Copy)]
struct KdNode {
    axis: u8,
    left: u32,
    right: u32,
}

const NONE: u32 = u32::MAX;

/// Index over the states of one search tree (node ids are their indices).
#[derive(Debug, Clone, Default)]
pub struct NearestIndex {
    nodes: Vec<KdNode>,
}

impl NearestIndex {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds `states[id]` where `id == states.len() - 1` of the tree.
    pub fn insert(&mut self, states: &[State]) {
        let id = self.nodes.len();
        debug_assert_eq!(id + 1, states.len());
        let p = states[id].centre;
        let mut axis = 0u8;
        if id > 0 {
            let mut cur = 0usize;
            loop {
                let n = self.nodes[cur];
                let go_left = p[n.axis as usize] < states[cur].centre[n.axis as usize];
                let next = if go_left { n.left } else { n.right };
                if next == NONE {
                    if go_left {
                        self.nodes[cur].left = id as u32;
                    } else {
                        self.nodes[cur].right = id as u32;
                    }
                    axis = (n.axis + 1) % 3;
                    break;
                }
                cur = next as usize;
            }
        }
        self.nodes.push(KdNode {
            axis,
            left: NONE,
            right: NONE,
        });
    }

    /// The id and distance of the state nearest to `q`.
    pub fn nearest(&self, space: &StateSpace, states: &[State], q: &State) -> (usize, f64) {
        if states.len() < LINEAR_SCAN_BELOW {
            let mut best = (0, f64::INFINITY);
            for (i, s) in states.iter().enumerate() {
                if let Some(d) = distance_below(space, s, q, best.1) {
                    best = (i, d);
                }
            }
            return best;
        }
        let mut best = (0, f64::INFINITY);
        let mut stack: Vec<u32> = Vec::with_capacity(64);
        stack.push(0);
        // Entries carry no bound: a node is re-tested against `best` via its
        // parent's split distance when it was pushed (see below).
        let mut bounds: Vec<f64> = Vec::with_capacity(64);
        bounds.push(0.0);
        while let (Some(id), Some(lb)) = (stack.pop(), bounds.pop()) {
            if lb >= best.1 {
                continue;
            }
            let id = id as usize;
            if let Some(d) = distance_below(space, &states[id], q, best.1) {
                best = (id, d);
            }
            let n = self.nodes[id];
            let diff = q.centre[n.axis as usize] - states[id].centre[n.axis as usize];
            let (near, far) = if diff < 0.0 {
                (n.left, n.right)
            } else {
                (n.right, n.left)
            };
            // Push far first so near is explored first.
            if far != NONE {
                stack.push(far);
                bounds.push(diff.abs());
            }
            if near != NONE {
                stack.push(near);
                bounds.push(0.0);
            }
        }
        best
    }
}

/// The metric distance if it is below `bound`. The centre part is cheap
/// and often already exceeds the bound, which saves the rotation angle (an
/// inverse trigonometric function).
#[inline]
fn distance_below(space: &StateSpace, a: &State, b: &State, bound: f64) -> Option<f64> {
    let centre = (b.centre - a.centre).norm();
    if centre >= bound {
        return None;
    }
    let d = centre + space.radius() * space.angle_between(a, b);
    (d < bound).then_some(d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::Rotations;
    use nalgebra::{Point3, UnitQuaternion, Vector3};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn kd_tree_agrees_with_a_linear_scan() {
        let start = State {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        };
        let space = StateSpace::new(
            Point3::origin(),
            0.3,
            (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
            [true; 3],
            Rotations::Full,
            start,
        );
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut states = Vec::new();
        let mut index = NearestIndex::new();
        for _ in 0..2000 {
            states.push(space.sample(&mut rng));
            index.insert(&states);
        }
        for _ in 0..300 {
            let q = space.sample(&mut rng);
            let (id, d) = index.nearest(&space, &states, &q);
            let brute = states
                .iter()
                .map(|s| space.distance(s, &q))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(d, brute);
            assert_eq!(space.distance(&states[id], &q), d);
        }
    }
}
