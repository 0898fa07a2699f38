//! Nearest neighbours under the SE(3) metric, through k-d trees on the
//! part's centre and, with full rotations, the absolute values of its
//! quaternion's components. The metric |Δc| + r·θ is at least the centre
//! distance plus a rotation bound in the absolute components (see
//! `rotation_weight`), so pruning a subtree by the sum of its regions'
//! distances in the two key spaces is exact. (Centre keys alone prune little where
//! the rotation term dominates: random orientations put r·θ near r·π/2,
//! beyond most trees' centre spread.)
//!
//! The trees are static and balanced, built by median splits on the axis
//! of widest spread, and kept as a binary counter of sizes BUCKET·2^k
//! (Bentley and Saxe's logarithmic method): an insert lands in a small
//! buffer, and a full buffer merges with the equal-sized trees into one
//! rebuilt tree. So no input order can unbalance them. An incremental k-d
//! tree, as this was before, degenerates into a list on the collinear,
//! sorted centres a tiny --range produces (each extension a little further
//! along a line), and inserts and queries become linear: a quadratic hang.

use crate::space::{Rotations, State, StateSpace};

/// Inserts are buffered and scanned linearly until this many.
pub const BUCKET: usize = 32;
/// Trees of at most this many states are scanned, not searched. Why: in
/// the seven key dimensions of full rotations the pruning bound is weak
/// against the far nearest neighbours of uniform samples (an SM-465 search
/// visited 93 % of its nodes), and a plain scan costs a third of a visit.
/// Measured on RRT-grown trees in a 1 m cube, radius 0.3 m (`cargo bench
/// --bench nearest`): the scan is 3x faster at 100 states, 2x at 1,000,
/// 1.7x at 3,000, level near 10,000 and slower beyond.
const SCAN_MAX: usize = 4096;

/// One balanced tree in implicit layout: the node of the index range
/// `[lo, hi)` sits at its middle, its subtrees at the two halves.
#[derive(Debug, Clone)]
struct StaticTree {
    ids: Vec<u32>,
    /// Split axis of the node at each position.
    axes: Vec<u8>,
}

/// Index over the states of one search tree (node ids are their indices).
#[derive(Debug, Clone)]
pub struct NearestIndex {
    /// Scale of the rotation keys (see `rotation_weight`); 0 indexes the
    /// centre only.
    rot_weight: f64,
    /// Trees up to this size are scanned ([`SCAN_MAX`]; tests lower it to
    /// exercise the search).
    scan_max: usize,
    /// Ids not yet in a tree (fewer than BUCKET).
    loose: Vec<u32>,
    /// Sizes strictly decreasing, each BUCKET times a power of two.
    trees: Vec<StaticTree>,
    /// Ids placed by tree builds so far: the insert work, for tests.
    built: u64,
}

impl Default for NearestIndex {
    fn default() -> Self {
        NearestIndex {
            rot_weight: 0.0,
            scan_max: SCAN_MAX,
            loose: Vec::new(),
            trees: Vec::new(),
            built: 0,
        }
    }
}

impl NearestIndex {
    /// An empty index over the centre only (exact for any metric at least
    /// the centre distance).
    pub fn new() -> Self {
        Self::default()
    }

    /// `self`, searching every tree, however small (for tests of the
    /// search).
    #[cfg(test)]
    fn searching(self) -> Self {
        NearestIndex {
            scan_max: 0,
            ..self
        }
    }

    /// An empty index keyed for `space`'s metric.
    pub fn for_space(space: &StateSpace) -> Self {
        NearestIndex {
            rot_weight: rotation_weight(space),
            ..Self::default()
        }
    }

    fn axes(&self) -> usize {
        if self.rot_weight > 0.0 { 7 } else { 3 }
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
        let keys = Keys {
            weight: self.rot_weight,
            axes: self.axes(),
        };
        self.trees
            .push(StaticTree::build(ids, states, keys, self.scan_max));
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
        let keys = Keys {
            weight: self.rot_weight,
            axes: self.axes(),
        };
        // Each subtree's region lies beyond the query by `off[a]` on axis
        // a (incremental distance, Arya and Mount): the centre offsets'
        // norm bounds the centre distance and the rotation offsets' norm
        // the rotation term, so their sum bounds the metric.
        let bound = |off: &[f64; 7]| {
            let c = (off[0] * off[0] + off[1] * off[1] + off[2] * off[2]).sqrt();
            let r = (off[3] * off[3] + off[4] * off[4] + off[5] * off[5] + off[6] * off[6]).sqrt();
            c + r
        };
        // The largest tree first: it most likely holds the nearest state.
        let mut stack: Vec<(usize, usize, f64, [f64; 7])> = Vec::with_capacity(64);
        for tree in &self.trees {
            if tree.ids.len() <= self.scan_max {
                visits += tree.ids.len();
                for &id in &tree.ids {
                    if let Some(d) = distance_below(space, &states[id as usize], q, best.1) {
                        best = (id as usize, d);
                    }
                }
                continue;
            }
            stack.push((0, tree.ids.len(), 0.0, [0.0; 7]));
            while let Some((lo, hi, lb, off)) = stack.pop() {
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
                let diff = keys.key(q, axis) - keys.key(&states[id], axis);
                // Left holds coordinates <= the split, right >= it.
                let (near, far) = if diff < 0.0 {
                    ((lo, mid), (mid + 1, hi))
                } else {
                    ((mid + 1, hi), (lo, mid))
                };
                let mut far_off = off;
                far_off[axis] = far_off[axis].max(diff.abs());
                // Far first so near is explored first.
                stack.push((far.0, far.1, bound(&far_off), far_off));
                stack.push((near.0, near.1, lb, off));
            }
        }
        ((best.0 != usize::MAX).then_some(best), visits)
    }
}

/// Weight of the rotation keys: with full rotations, the angle θ between
/// unit quaternions p and q (either sign) is 2α for the angle α between
/// them as 4-vectors, and α ≥ 2·sin(α/2), the shorter of the chords
/// |p − q| and |p + q|; each component of either chord is at least the
/// difference of the components' absolute values. So r·θ ≥ 2r·‖|p| − |q|‖
/// (componentwise absolute values).
/// (Shrunk by 1e-9 against rounding.) Euler-angle spaces wrap each angle,
/// which no key difference bounds: they index the centre only.
fn rotation_weight(space: &StateSpace) -> f64 {
    match space.rotations() {
        Rotations::Full => 2.0 * space.radius() * (1.0 - 1e-9),
        Rotations::Euler { .. } => 0.0,
    }
}

/// The coordinates a tree splits on.
#[derive(Debug, Clone, Copy)]
struct Keys {
    weight: f64,
    axes: usize,
}

impl Keys {
    /// Axes 0-2: the centre; 3-6: the weighted absolute quaternion
    /// components (i, j, k, w).
    #[inline]
    fn key(&self, s: &State, axis: usize) -> f64 {
        if axis < 3 {
            s.centre[axis]
        } else {
            self.weight * s.rotation.coords[axis - 3].abs()
        }
    }
}

impl StaticTree {
    fn build(mut ids: Vec<u32>, states: &[State], keys: Keys, scan_max: usize) -> Self {
        let mut axes = vec![0; ids.len()];
        // A tree that will be scanned needs no order.
        if ids.len() > scan_max {
            split(&mut ids, &mut axes, states, keys);
        }
        StaticTree { ids, axes }
    }
}

/// Median split on the axis of widest spread, recursively (depth log2 n).
fn split(ids: &mut [u32], axes: &mut [u8], states: &[State], keys: Keys) {
    if ids.len() <= 1 {
        return;
    }
    let key = |id: u32, axis: usize| keys.key(&states[id as usize], axis);
    let mut lo = [f64::INFINITY; 7];
    let mut hi = [f64::NEG_INFINITY; 7];
    for &id in ids.iter() {
        for a in 0..keys.axes {
            let k = key(id, a);
            lo[a] = lo[a].min(k);
            hi[a] = hi[a].max(k);
        }
    }
    let axis = (0..keys.axes)
        .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
        .unwrap_or(0);
    let mid = ids.len() / 2;
    ids.select_nth_unstable_by(mid, |&a, &b| key(a, axis).total_cmp(&key(b, axis)));
    axes[mid] = axis as u8;
    let (left_ids, rest) = ids.split_at_mut(mid);
    let (left_axes, rest_axes) = axes.split_at_mut(mid);
    split(left_ids, left_axes, states, keys);
    split(&mut rest[1..], &mut rest_axes[1..], states, keys);
}

/// The metric distance if it is below `bound`. The centre part is cheap
/// and often already exceeds the bound, which saves the rotation angle (an
/// inverse trigonometric function).
#[inline]
fn distance_below(space: &StateSpace, a: &State, b: &State, bound: f64) -> Option<f64> {
    // Squared first, which skips the root for most candidates (with a
    // margin over the rounding, so that it rejects only what the test on
    // the root would).
    let centre2 = (b.centre - a.centre).norm_squared();
    if centre2 > bound * bound * (1.0 + 1e-12) {
        return None;
    }
    let centre = centre2.sqrt();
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

    /// Full rotations, a part of radius `r`, centres in a cube of
    /// half-side `half`.
    fn cube_space(r: f64, half: f64) -> StateSpace {
        let start = State {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        };
        StateSpace::new(
            Point3::origin(),
            r,
            (Vector3::repeat(-half), Vector3::repeat(half)),
            [true; 3],
            Rotations::Full,
            start,
        )
    }

    /// Searched or scanned, centre or rotation keys, the index finds the
    /// nearest state exactly; 9,000 states put one tree above
    /// [`SCAN_MAX`], so the default index both searches and scans.
    #[test]
    fn kd_tree_agrees_with_a_linear_scan() {
        let space = cube_space(0.3, 1.0);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut states = Vec::new();
        let mut indexes = [
            NearestIndex::new(),
            NearestIndex::new().searching(),
            NearestIndex::for_space(&space),
            NearestIndex::for_space(&space).searching(),
        ];
        for _ in 0..9000 {
            states.push(space.sample(&mut rng));
            for index in &mut indexes {
                index.insert(&states);
            }
        }
        assert!(indexes[0].trees[0].ids.len() > SCAN_MAX);
        for _ in 0..300 {
            let q = space.sample(&mut rng);
            let brute = states
                .iter()
                .map(|s| space.distance(s, &q))
                .fold(f64::INFINITY, f64::min);
            for index in &indexes {
                let (id, d) = index.nearest(&space, &states, &q).expect("not empty");
                assert_eq!(d, brute);
                assert_eq!(space.distance(&states[id], &q), d);
            }
        }
    }

    /// Keyed by rotation too, the index still finds exactly the nearest
    /// state, and where the rotation term dominates (a part large beside
    /// the bounds) it measures far fewer of them than centre keys do.
    #[test]
    fn rotation_keys_are_exact_and_prune_more() {
        let space = cube_space(1.0, 0.5);
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let states: Vec<State> = (0..3000).map(|_| space.sample(&mut rng)).collect();
        let (mut plain, mut keyed) = (
            NearestIndex::new().searching(),
            NearestIndex::for_space(&space).searching(),
        );
        for n in 1..=states.len() {
            plain.insert(&states[..n]);
            keyed.insert(&states[..n]);
        }
        let (mut plain_visits, mut keyed_visits) = (0, 0);
        for _ in 0..300 {
            let q = space.sample(&mut rng);
            let (found, visits) = keyed.nearest_counted(&space, &states, &q);
            let brute = states
                .iter()
                .map(|s| space.distance(s, &q))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(found.expect("not empty").1, brute);
            keyed_visits += visits;
            plain_visits += plain.nearest_counted(&space, &states, &q).1;
        }
        assert!(
            keyed_visits * 2 < plain_visits,
            "keyed {keyed_visits}, centre only {plain_visits}"
        );
    }

    fn line_space() -> StateSpace {
        cube_space(0.001, 1.0)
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
        let mut index = NearestIndex::new().searching();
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
        let mut index = NearestIndex::new().searching();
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
