//! Per-shape candidate lists that survive small moves: along an edge the
//! part moves a little between queries, and testing each of its shapes'
//! boxes against every world box again cost more than all the exact
//! queries together (measured on the SM-465 near its start).

use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};

/// For each shape of the part, a box around where it was when its list was
/// made, grown by a margin (`fat`), and every world shape whose box comes
/// within `reach` of `fat`. While a shape's box stays inside `fat`, no
/// world shape off the list is within `reach` of it (a box inside another
/// is at least as far from anything), so the list answers both overlap
/// tests and distance queries capped at most at `reach` exactly as a scan
/// of the whole world would.
#[derive(Debug, Default)]
pub(crate) struct NearLists {
    /// (world, part) the lists were made for.
    key: Option<(u64, u64)>,
    entries: Vec<Entry>,
}

#[derive(Debug)]
struct Entry {
    fat: Aabb,
    reach: f64,
    list: Vec<u32>,
}

impl NearLists {
    /// Forgets every list unless they were made for this world and part.
    pub(crate) fn keep_for(&mut self, world: u64, part: u64, shapes: usize) {
        if self.key != Some((world, part)) || self.entries.len() != shapes {
            self.key = Some((world, part));
            self.entries.clear();
            self.entries.resize_with(shapes, || Entry {
                fat: Aabb::new_invalid(),
                reach: f64::NEG_INFINITY,
                list: Vec::new(),
            });
        }
    }

    /// A superset of the world shapes whose boxes come within `reach` of
    /// `aabb`, the box of part shape `i`. A new list looks `grow` beyond
    /// `aabb`, out to at least `grow`; `fill` must push every world shape
    /// whose box is within the given distance of the given box.
    #[inline]
    pub(crate) fn near(
        &mut self,
        i: usize,
        aabb: &Aabb,
        reach: f64,
        grow: f64,
        fill: impl FnOnce(&Aabb, f64, &mut Vec<u32>),
    ) -> &[u32] {
        let e = &mut self.entries[i];
        // Negated so that a NaN anywhere makes a new list.
        if !(reach <= e.reach && e.fat.contains(aabb)) {
            e.fat = aabb.loosened(grow);
            e.reach = reach.max(grow);
            e.list.clear();
            fill(&e.fat, e.reach, &mut e.list);
        }
        &e.list
    }
}
