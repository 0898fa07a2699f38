//! Per-shape step bounds: how far along an edge the part can move before
//! any of its shapes could come within a margin of the world. A shape whose
//! points are within `reach_i` of the pivot moves at most
//! `|Δcentre| + reach_i·angle` per unit of edge (its rate), so shapes near
//! the pivot may move further than the whole part's radius allows.

use nalgebra::Isometry3;
use parry3d_f64::bounding_volume::BoundingVolume;

use super::{BroadPhase, World, representable};
use crate::collision::{
    QueryScratch, RigidPart, ScratchParts, WarmStart, aabb_distance, distance_split,
};

impl World {
    /// `min` over the part's shapes `i` of `(d_i − margin) / rates[i]`,
    /// where `d_i` is the distance from shape `i` to the world (GJK's
    /// answer, before any tolerance shrink), or `cap` when that minimum is
    /// at least `cap`. 0 when a shape is within `margin` (or touching), and
    /// for unrepresentable poses. `rates` must be positive, one per shape.
    ///
    /// One search over all pairs: a pair is handed to GJK only when its box
    /// distance could still lower the minimum, with the limit beyond which
    /// it could not (`margin + best·rate`), so most pairs never are.
    pub fn step_bound(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        rates: &[f64],
        margin: f64,
        cap: f64,
        scratch: &mut QueryScratch,
    ) -> f64 {
        if !representable(base) {
            return 0.0;
        }
        let reach = self.place_within_reach(part, base, scratch);
        let ScratchParts {
            poses,
            aabbs,
            pairs,
            warm,
            simplex,
        } = scratch.split();
        pairs.clear();
        let n_world = self.shapes.len();
        if warm.len() != aabbs.len() * n_world {
            warm.clear();
            warm.resize(aabbs.len() * n_world, WarmStart::default());
        }
        // Box distances bound shape distances from below, so `lb_t` bounds
        // the pair's share of the minimum from below (clamped at 0 so that
        // the float bits sort like the value).
        let lb_t = |lb: f64, i: usize| ((lb - margin) / rates[i]).max(0.0);
        let key = |t: f64, i: usize, j: usize| {
            ((t.to_bits() as u128) << 64) | ((i as u128) << 32) | j as u128
        };
        for (i, a) in aabbs.iter().enumerate() {
            let grow = (margin + cap * rates[i]).min(reach);
            match &self.broad {
                BroadPhase::Flat => {
                    for (j, w) in self.shapes.iter().enumerate() {
                        let t = lb_t(aabb_distance(a, &w.aabb), i);
                        if t < cap {
                            pairs.push(key(t, i, j));
                        }
                    }
                }
                BroadPhase::Bvh(bvh) => {
                    for j in bvh.intersect_aabb(&a.loosened(grow)) {
                        let t = lb_t(aabb_distance(a, &self.shapes[j as usize].aabb), i);
                        if t < cap {
                            pairs.push(key(t, i, j as usize));
                        }
                    }
                }
            }
        }
        let shapes = part.shapes();
        let t_of = |k: u128| f64::from_bits((k >> 64) as u64);
        let mut best = cap;
        let mut eval = |k: u128, best: f64, simplex: &mut _| {
            let (i, j) = (((k >> 32) as u32) as usize, (k as u32) as usize);
            let w = &self.shapes[j];
            let limit = (margin + best * rates[i]).min(reach);
            let (seen, skipped) = distance_split(
                &shapes[i].shape,
                &poses[i],
                &w.shape,
                &w.pose,
                limit,
                simplex,
                &mut warm[i * n_world + j],
            );
            // What a mesh traversal skipped is part of the answer too.
            (seen.min(skipped) - margin) / rates[i]
        };
        // The most promising pair first: its answer usually rules out most
        // others, so only the few left need sorting.
        let Some(first) = pairs.iter().copied().min() else {
            return best;
        };
        best = best.min(eval(first, best, simplex));
        if best.is_nan() || best <= 0.0 {
            return 0.0;
        }
        pairs.retain(|&k| k != first && t_of(k) < best);
        pairs.sort_unstable();
        for &k in pairs.iter() {
            if t_of(k) >= best {
                break;
            }
            best = best.min(eval(k, best, simplex));
            if best.is_nan() || best <= 0.0 {
                return 0.0;
            }
        }
        best
    }
}
