//! Nearest neighbours under the SE(3) metric, through k-d trees on the
//! part's centre. The metric is at least the centre distance, so pruning a
//! subtree by its centre-space distance is exact.
//!
//! The trees are static and balanced, built by median splits on the axis
//! of widest spread, and kept as a binary counter of sizes BUCKET·2^k
//! (Bentley and Saxe's logarithmic method): an insert lands in a small
//! buffer, and a full buffer merges with the equal-sized trees into one
//! rebuilt tree. So no input order can unbalance them. An incremental k-d
//! tree, as this was before, degenerates into a list on the collinear,
//! sorted centres a tiny --range produces (each extension a little further
//! along a line), and inserts and queries become linear: a quadratic hang.

use crate::space::{State, StateSpace};

/// Inserts are buffered and scanned linearly until this many.
pub const BUCKET: usize = 32;

/// One balanced tree in implicit layout: the node of the index range
/// `[lo, hi)` sits at its middle, its subtrees at the two halves.
#[derive(Debug, Clone)]
struct StaticTree {
    ids: Vec<u32>,
    /// Split axis of the node at each position.
    axes: Vec<u8>,
}

/// Index over the states of one search tree (node ids are their indices).
#[derive(Debug, Clone, Default)]
pub struct NearestIndex {
    /// Ids not yet in a tree (fewer than BUCKET).
    loose: Vec<u32>,
    /// Sizes strictly decreasing, each BUCKET times a power of two.
    trees: Vec<StaticTree>,
    /// Ids placed by tree builds so far: the insert work, for tests.
    built: u64,
}

impl NearestIndex {
    /// An empty index.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds `states[id]` where `id == states.len() - 1` of the tree.
    pub fn insert(&mut self, states: &[State]) {
        let id = states.len() - 1;
        debug_assert_eq!(id, self.len());
        self.loose.push(id as u32);
        if self.loose.len() < BUCKET {
            return;
        }
        let mut ids = std::mem::take(&mut self.loose);
        while self.trees.last().is_some_and(|t| t.ids.len() == ids.len()) {
            if let Some(t) = self.trees.pop() {
                ids.extend(t.ids);
            }
        }
        self.built += ids.len() as u64;
        self.trees.push(StaticTree::build(ids, states));
    }

    /// Number of states indexed.
    pub fn len(&self) -> usize {
        self.loose.len() + self.trees.iter().map(|t| t.ids.len()).sum::<usize>()
    }

    /// Whether no state is indexed.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The id and distance of the state nearest to `q`; `None` when the
    /// index is empty (or no distance to `q` is finite), so that no caller
    /// can mistake "nothing" for node 0.
    pub fn nearest(&self, space: &StateSpace, states: &[State], q: &State) -> Option<(usize, f64)> {
        self.nearest_counted(space, states, q).0
    }

    /// [`Self::nearest`], and how many states it measured.
    fn nearest_counted(
        &self,
        space: &StateSpace,
        states: &[State],
        q: &State,
    ) -> (Option<(usize, f64)>, usize) {
        let mut best = (usize::MAX, f64::INFINITY);
        let mut visits = self.loose.len();
        for &id in &self.loose {
            if let Some(d) = distance_below(space, &states[id as usize], q, best.1) {
                best = (id as usize, d);
            }
        }
        // The largest tree first: it most likely holds the nearest state.
        let mut stack: Vec<(usize, usize, f64)> = Vec::with_capacity(64);
        for tree in &self.trees {
            stack.push((0, tree.ids.len(), 0.0));
            while let Some((lo, hi, lb)) = stack.pop() {
                if lo >= hi || lb >= best.1 {
                    continue;
                }
                let mid = lo + (hi - lo) / 2;
                let id = tree.ids[mid] as usize;
                visits += 1;
                if let Some(d) = distance_below(space, &states[id], q, best.1) {
                    best = (id, d);
                }
                let axis = tree.axes[mid] as usize;
                let diff = q.centre[axis] - states[id].centre[axis];
                // Left holds coordinates <= the split, right >= it.
                let (near, far) = if diff < 0.0 {
                    ((lo, mid), (mid + 1, hi))
                } else {
                    ((mid + 1, hi), (lo, mid))
                };
                // Far first so near is explored first.
                stack.push((far.0, far.1, lb.max(diff.abs())));
                stack.push((near.0, near.1, lb));
            }
        }
        ((best.0 != usize::MAX).then_some(best), visits)
    }
}

impl StaticTree {
    fn build(mut ids: Vec<u32>, states: &[State]) -> Self {
        let mut axes = vec![0; ids.len()];
        split(&mut ids, &mut axes, states);
        StaticTree { ids, axes }
    }
}

/// Median split on the axis of widest spread, recursively (depth log2 n).
fn split(ids: &mut [u32], axes: &mut [u8], states: &[State]) {
    if ids.len() <= 1 {
        return;
    }
    let centre = |id: u32| states[id as usize].centre;
    let mut lo = centre(ids[0]);
    let mut hi = lo;
    for &id in &ids[1..] {
        let c = centre(id);
        lo = lo.inf(&c);
        hi = hi.sup(&c);
    }
    let axis = (hi - lo).imax();
    let mid = ids.len() / 2;
    ids.select_nth_unstable_by(mid, |&a, &b| centre(a)[axis].total_cmp(&centre(b)[axis]));
    axes[mid] = axis as u8;
    let (left_ids, rest) = ids.split_at_mut(mid);
    let (left_axes, rest_axes) = axes.split_at_mut(mid);
    split(left_ids, left_axes, states);
    split(&mut rest[1..], &mut rest_axes[1..], states);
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
    // Then a bound on the angle without trigonometry: most candidates
    // that pass the centre test fail this one.
    if centre + space.radius() * space.angle_lower_bound(a, b) >= bound {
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
            let (id, d) = index.nearest(&space, &states, &q).expect("not empty");
            let brute = states
                .iter()
                .map(|s| space.distance(s, &q))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(d, brute);
            assert_eq!(space.distance(&states[id], &q), d);
        }
    }

    fn line_space() -> StateSpace {
        let start = State {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        };
        StateSpace::new(
            Point3::origin(),
            0.001,
            (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
            [true; 3],
            Rotations::Full,
            start,
        )
    }

    fn at(x: f64, y: f64) -> State {
        State {
            centre: Vector3::new(x, y, 0.5),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        }
    }

    /// Tiny steps along a line, each further than the last: what a point
    /// robot with --range 1e-5 grows in an empty room. Work must stay
    /// logarithmic per operation (asserted on counts, not time).
    #[test]
    fn collinear_sorted_inserts_keep_work_logarithmic() {
        let space = line_space();
        let n = 20_000;
        let mut states = Vec::new();
        let mut index = NearestIndex::new();
        for i in 0..n {
            states.push(at(i as f64 * 1e-5, 0.0));
            index.insert(&states);
        }
        assert_eq!(index.len(), n);
        let log = (n as f64 / BUCKET as f64).log2().ceil() as u64;
        // Each id is rebuilt at most once per doubling.
        assert!(index.built <= n as u64 * (log + 1), "{}", index.built);
        let mut worst = 0;
        for k in 0..200 {
            let q = at(
                k as f64 * 1.1e-3 - 0.01,
                if k % 2 == 0 { 0.0 } else { 1e-3 },
            );
            let (found, visits) = index.nearest_counted(&space, &states, &q);
            let (id, d) = found.expect("not empty");
            let brute = states
                .iter()
                .map(|s| space.distance(s, &q))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(d, brute);
            assert_eq!(space.distance(&states[id], &q), d);
            worst = worst.max(visits);
        }
        // A list-shaped tree would visit thousands of nodes.
        assert!(worst <= 400, "visited {worst} of {n}");
    }

    #[test]
    fn duplicate_states_are_found_without_scanning_them_all() {
        let space = line_space();
        let n = 5_000;
        let mut states = Vec::new();
        let mut index = NearestIndex::new();
        for _ in 0..n {
            states.push(at(0.25, 0.25));
            index.insert(&states);
        }
        let (found, visits) = index.nearest_counted(&space, &states, &at(0.25, 0.25));
        assert_eq!(found.map(|f| f.1), Some(0.0));
        assert!(visits <= BUCKET + 16, "visited {visits}");
        let (found, _) = index.nearest_counted(&space, &states, &at(0.5, 0.25));
        let d = found.expect("not empty").1;
        assert!((d - 0.25).abs() < 1e-12);
    }

    #[test]
    fn an_empty_index_has_no_nearest_state() {
        let space = line_space();
        let index = NearestIndex::new();
        assert_eq!(index.nearest(&space, &[], &at(0.25, 0.25)), None);
        // A state left out of the index is not found either.
        assert_eq!(
            index.nearest(&space, &[at(0.25, 0.25)], &at(0.25, 0.25)),
            None
        );
    }
}
