//! Which settings each search of a run plans with.
//!
//! Why vary them: the searches of a run race (see [`super::race`]), and a
//! race between two searches alike buys only a second draw of the same
//! luck. Problems differ in what holds a search back. Where the free space
//! is wide (a part lifted out of its case, a room with furniture) plain
//! RRT-Connect is fastest; where the part must pass a short, tight gate (a
//! cube through a window little wider than itself, a key through its
//! slot) it can search for a very long time, and local trees rooted in the
//! gaps ([`super::local`]) solve it. Nobody should have to know which kind
//! a new problem is before planning it, so by default every second search
//! also roots local trees: after [`NARROW_AFTER`] rounds, in which it is
//! the plain search (problems that plain RRT-Connect solves quickly are
//! then barely slower: their second search usually wins or loses within
//! those rounds). Search 0 is always the plain one, so `--searches 1` is
//! exactly the single search of the settings given.
//!
//! A run whose settings already choose how targets or trees are drawn
//! (any of [`STRATEGY_PARAMS`]) plans every search with them: the user's
//! choice is not second-guessed. Only RRT-Connect has local trees; RRT's
//! searches are always alike.

use super::Params;

/// How the searches of one run are set up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SearchMix {
    /// Every search with the settings given.
    Alike,
    /// Every second search (1, 3, ...) also roots local trees in narrow
    /// passages, unless the settings choose a strategy themselves.
    #[default]
    Varied,
}

/// Planner settings that choose how targets or trees are drawn; a run that
/// sets any of them plans all its searches alike.
pub const STRATEGY_PARAMS: [&str; 4] = [
    "axis-samples",
    "bridge-samples",
    "bridge-trees",
    "square-bridges",
];

/// Rounds a varied search runs as the plain one before it seeks local
/// trees.
pub const NARROW_AFTER: f64 = 256.0;

/// What a varied search adds (RRT-Connect's settings): local trees in a
/// third of the rounds, half of their bridge tests begun square to a
/// nearby obstacle. Measured on gates of both kinds (a cube through a
/// window, which passes face-on; OMPL.app's Twistycool and twist-key,
/// which pass turned) and on problems without one: see the README,
/// `--search-mix`. Why 256 rounds' delay: without it the SM-465's median
/// search made 17 % more queries (clutter-room 56 %), with it 3 % (25 %),
/// and the gates were solved as often.
pub const NARROW: [(&str, f64); 3] = [
    ("bridge-trees", 0.3),
    ("square-bridges", 0.5),
    ("bridge-trees-after", NARROW_AFTER),
];

/// Whether search `index` of a run with `planner` and settings `given`
/// plans with the narrow-passage settings.
pub fn varies(mix: SearchMix, planner: &str, given: &Params, index: usize) -> bool {
    mix == SearchMix::Varied
        && index % 2 == 1
        && planner == super::rrt_connect::ENTRY.name
        && !STRATEGY_PARAMS.iter().any(|k| given.contains_key(*k))
}

/// The settings search `index` plans with.
pub fn params(mix: SearchMix, planner: &str, given: &Params, index: usize) -> Params {
    let mut p = given.clone();
    if varies(mix, planner, given, index) {
        for (k, v) in NARROW {
            p.insert(k.into(), v);
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_rrt_connect_searches_vary_unless_a_strategy_is_given() {
        let plain = Params::new();
        let rc = "rrt-connect";
        assert!(!varies(SearchMix::Varied, rc, &plain, 0));
        assert!(varies(SearchMix::Varied, rc, &plain, 1));
        assert!(!varies(SearchMix::Varied, rc, &plain, 2));
        assert!(varies(SearchMix::Varied, rc, &plain, 3));
        assert!(!varies(SearchMix::Alike, rc, &plain, 1));
        assert!(!varies(SearchMix::Varied, "rrt", &plain, 1));
        let p = params(SearchMix::Varied, rc, &plain, 1);
        assert_eq!(p.get("bridge-trees"), Some(&0.3));
        assert_eq!(p.get("bridge-trees-after"), Some(&NARROW_AFTER));
        // A range is not a strategy: the search still varies, range kept.
        let ranged = Params::from([("range".to_string(), 0.1)]);
        let p = params(SearchMix::Varied, rc, &ranged, 1);
        assert_eq!(p.get("range"), Some(&0.1));
        assert!(p.contains_key("bridge-trees"));
        for k in STRATEGY_PARAMS {
            let given = Params::from([(k.to_string(), 0.1)]);
            assert!(!varies(SearchMix::Varied, rc, &given, 1), "{k}");
            assert_eq!(params(SearchMix::Varied, rc, &given, 1), given);
        }
    }

    #[test]
    fn the_narrow_settings_are_valid_rrt_connect_settings() {
        let p = params(SearchMix::Varied, "rrt-connect", &Params::new(), 1);
        assert!(super::super::create("rrt-connect", &p).is_ok());
    }
}
