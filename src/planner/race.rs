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

use std::collections::VecDeque;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Condvar, Mutex, PoisonError};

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

/// Queries a search makes before it lets a waiting search have its turn
/// (see [`Turns`]): a millisecond or two of work, so the searches advance
/// together while a turn costs nothing next to it.
pub const TURN_QUERIES: u64 = 1024;

/// Lets at most `permits` of a run's searches run at a time, taking turns
/// in first-come order, when there are more searches than threads may
/// run. Why not one search after another: the first would use up a time
/// limit before the second began, and the second (with the default search
/// mix, the one that roots local trees) is the one that solves a problem
/// with a gate. Turns cannot change the result (see the module's rule);
/// they only bound how much runs at once.
#[derive(Debug)]
pub struct Turns {
    permits: usize,
    state: Mutex<TurnState>,
    changed: Condvar,
}

#[derive(Debug, Default)]
struct TurnState {
    running: usize,
    waiting: VecDeque<usize>,
}

impl Turns {
    /// Turns for `permits` (at least one) searches at a time.
    pub fn new(permits: usize) -> Self {
        Turns {
            permits: permits.max(1),
            state: Mutex::new(TurnState::default()),
            changed: Condvar::new(),
        }
    }

    /// Search `index` waits for its turn and takes it.
    pub fn begin(&self, index: usize) {
        let mut s = self.state.lock().unwrap_or_else(PoisonError::into_inner);
        s.waiting.push_back(index);
        self.wait_for(s, index);
    }

    /// Search `index`, running, lets the longest-waiting search run if
    /// any waits, and waits for its own next turn.
    pub fn pass(&self, index: usize) {
        let mut s = self.state.lock().unwrap_or_else(PoisonError::into_inner);
        if s.waiting.is_empty() {
            return;
        }
        s.running -= 1;
        s.waiting.push_back(index);
        self.changed.notify_all();
        self.wait_for(s, index);
    }

    /// A running search has finished.
    pub fn end(&self) {
        let mut s = self.state.lock().unwrap_or_else(PoisonError::into_inner);
        s.running = s.running.saturating_sub(1);
        self.changed.notify_all();
    }

    fn wait_for(&self, mut s: std::sync::MutexGuard<'_, TurnState>, index: usize) {
        while !(s.running < self.permits && s.waiting.front() == Some(&index)) {
            s = self.changed.wait(s).unwrap_or_else(PoisonError::into_inner);
        }
        s.waiting.pop_front();
        s.running += 1;
        // Another permit may be free for the next in line.
        self.changed.notify_all();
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

    #[test]
    fn searches_take_turns_with_at_most_the_permits_running() {
        use std::sync::Arc;
        use std::sync::atomic::AtomicUsize;
        let turns = Arc::new(Turns::new(2));
        let running = Arc::new(AtomicUsize::new(0));
        let most = Arc::new(AtomicUsize::new(0));
        let log = Arc::new(Mutex::new(Vec::new()));
        let threads: Vec<_> = (0..5)
            .map(|i| {
                let (turns, running, most, log) =
                    (turns.clone(), running.clone(), most.clone(), log.clone());
                std::thread::spawn(move || {
                    turns.begin(i);
                    for _ in 0..20 {
                        let now = running.fetch_add(1, Ordering::SeqCst) + 1;
                        most.fetch_max(now, Ordering::SeqCst);
                        log.lock().unwrap().push(i);
                        running.fetch_sub(1, Ordering::SeqCst);
                        turns.pass(i);
                    }
                    turns.end();
                })
            })
            .collect();
        for t in threads {
            t.join().unwrap();
        }
        assert!(most.load(Ordering::SeqCst) <= 2);
        assert_eq!(log.lock().unwrap().len(), 100, "every search finished");
    }

    #[test]
    fn a_search_that_passes_lets_the_waiting_one_run_first() {
        use std::sync::Arc;
        let turns = Arc::new(Turns::new(1));
        let log = Arc::new(Mutex::new(Vec::new()));
        turns.begin(0);
        let other = {
            let (turns, log) = (turns.clone(), log.clone());
            std::thread::spawn(move || {
                turns.begin(1);
                log.lock().unwrap().push("b1");
                turns.pass(1);
                log.lock().unwrap().push("b2");
                turns.end();
            })
        };
        while turns.state.lock().unwrap().waiting.is_empty() {
            std::thread::yield_now();
        }
        log.lock().unwrap().push("a1");
        turns.pass(0);
        log.lock().unwrap().push("a2");
        turns.end();
        other.join().unwrap();
        assert_eq!(*log.lock().unwrap(), ["a1", "b1", "a2", "b2"]);
    }
}
