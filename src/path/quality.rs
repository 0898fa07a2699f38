//! What a person looks at in a path: how far the part's centre travels, how
//! much it turns in total and in one go, and the cost the post-processing
//! lowers (the metric length).

use crate::space::{State, StateSpace};

/// Quality measures of a path.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct PathQuality {
    /// Centre travel (metres).
    pub centre_m: f64,
    /// Total rotation: the sum of every edge's rotation angle (radians).
    pub rotation_rad: f64,
    /// The largest rotation of a single edge (radians).
    pub max_rotation_rad: f64,
    /// Length in the state-space metric, |Δcentre| + r·angle (metres).
    pub metric_length: f64,
    /// Number of states in the path.
    pub waypoints: usize,
}

/// Quality measures of `path` in `space` (travel and rotation zero for fewer
/// than two states).
pub fn quality(space: &StateSpace, path: &[State]) -> PathQuality {
    let mut q = PathQuality {
        waypoints: path.len(),
        ..PathQuality::default()
    };
    for w in path.windows(2) {
        let angle = space.angle_between(&w[0], &w[1]);
        q.centre_m += (w[1].centre - w[0].centre).norm();
        q.rotation_rad += angle;
        q.max_rotation_rad = q.max_rotation_rad.max(angle);
        q.metric_length += space.distance(&w[0], &w[1]);
    }
    q
}
