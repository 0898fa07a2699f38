//! Several independent searches of one run, on as many threads as the
//! machine offers, with a result that depends on the seed only.
//!
//! Why this rule: the work a search needs to solve has a long tail, so the
//! least of two independent searches' is far below either's median, and a
//! second core is otherwise idle. Taking whichever search finishes first
//! in wall-clock time would make the path depend on the machine's load;
//! instead the winner is the search that solved with the fewest queries
//! (collision and distance; ties: the lower index), the work measure that
//! follows time most closely (iterations differ in cost: a long CONNECT is
//! one). Each search's course depends on its own random stream only, and a
//! search stops once it can no longer win (another solved with fewer
//! queries than it has made), so the winner and its path are the same on
//! one core or many, in any schedule. Only a deadline or a time limit,
//! which stops searches wherever they are, can change that, as it does for
//! a single search.

use std::sync::atomic::{AtomicU64, Ordering};

/// Most searches of one run.
pub const MAX_SEARCHES: usize = 64;

/// What the searches of one run share: the best (queries, index) of a
/// solved search so far, packed into one integer ordered the same way.
#[derive(Debug)]
pub struct Race {
    best: AtomicU64,
}

impl Default for Race {
    fn default() -> Self {
        Race {
            best: AtomicU64::new(u64::MAX),
        }
    }
}

fn key(index: usize, queries: u64) -> u64 {
    queries
        .saturating_mul(MAX_SEARCHES as u64)
        .saturating_add(index as u64)
}

impl Race {
    /// A race nobody has won yet.
    pub fn new() -> Self {
        Race::default()
    }

    /// Search `index` solved, having made `queries` queries in all.
    pub fn solved(&self, index: usize, queries: u64) {
        self.best.fetch_min(key(index, queries), Ordering::Relaxed);
    }

    /// Whether search `index`, having made `queries` queries, has lost
    /// however it goes on: another search solved with fewer (or as many,
    /// with a lower index). Its count never falls, so neither can its key.
    pub fn lost(&self, index: usize, queries: u64) -> bool {
        self.best.load(Ordering::Relaxed) < key(index, queries)
    }
}

/// Of the searches' results (by index, each `Some(queries)` when it
/// solved), the winner's index: fewest queries, then lowest index; `None`
/// when none solved.
pub fn winner(solved: &[Option<u64>]) -> Option<usize> {
    solved
        .iter()
        .enumerate()
        .filter_map(|(i, n)| n.map(|n| (key(i, n), i)))
        .min()
        .map(|(_, i)| i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_search_loses_only_to_fewer_queries_or_a_lower_index_at_a_tie() {
        let race = Race::new();
        assert!(!race.lost(0, 1_000_000));
        race.solved(2, 10);
        // Search 0 could still solve at its 10th query and win the tie;
        // search 3 could not.
        assert!(!race.lost(0, 10));
        assert!(race.lost(0, 11));
        assert!(!race.lost(3, 9));
        assert!(race.lost(3, 10));
        // A later, worse solution changes nothing.
        race.solved(1, 12);
        assert!(!race.lost(0, 10));
        assert!(race.lost(0, 11));
        assert_eq!(winner(&[None, Some(12), Some(10), None]), Some(2));
        assert_eq!(winner(&[Some(10), Some(12), Some(10)]), Some(0));
        assert_eq!(winner(&[None, None]), None);
    }
}
