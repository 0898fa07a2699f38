//! Every validation error names the file and what is wrong.

use rrt_planner::error::UrdfError;
use rrt_planner::robot::RigidBodyTree;

fn error_of(name: &str) -> (UrdfError, String) {
    let path = format!("tests/urdf/bad/{name}.urdf");
    let err = RigidBodyTree::from_urdf_file(&path).expect_err(name);
    let msg = err.to_string();
    assert!(msg.contains(&path), "message does not name the file: {msg}");
    (err, msg)
}

macro_rules! bad {
    ($test:ident, $file:literal, $pat:pat, [$($word:literal),*]) => {
        #[test]
        fn $test() {
            let (err, msg) = error_of($file);
            assert!(matches!(err, $pat), "{msg}");
            $(assert!(msg.contains($word), "{msg} lacks {}", $word);)*
        }
    };
}

bad!(
    malformed_xml,
    "malformed",
    UrdfError::Parse { .. },
    ["malformed"]
);
bad!(
    no_links,
    "no_links",
    UrdfError::NoLinks { .. },
    ["no <link>"]
);
bad!(
    two_roots,
    "two_roots",
    UrdfError::MultipleRoots { .. },
    ["base", "stray"]
);
bad!(
    missing_parent,
    "missing_parent",
    UrdfError::MissingParent { .. },
    ["j1", "ghost"]
);
bad!(
    missing_child,
    "missing_child",
    UrdfError::MissingChild { .. },
    ["j1", "ghost"]
);
bad!(
    two_parents,
    "two_parents",
    UrdfError::TwoParents { .. },
    ["'b'", "j1", "j2"]
);
bad!(cycle, "cycle", UrdfError::Cycle { .. }, ["cycle", "a", "b"]);
bad!(
    mimic_missing,
    "mimic_missing",
    UrdfError::MimicMissing { .. },
    ["elbow", "shoulder_missing"]
);
bad!(
    negative_dimension,
    "negative_dimension",
    UrdfError::BadDimension { .. },
    ["plate", "box size y", "-0.2"]
);
bad!(
    nonfinite_dimension,
    "nonfinite_dimension",
    UrdfError::BadDimension { .. },
    ["rod", "radius", "NaN"]
);
bad!(
    zero_dimension,
    "zero_dimension",
    UrdfError::BadDimension { .. },
    ["ball", "radius"]
);
bad!(
    duplicate_link,
    "duplicate_link",
    UrdfError::DuplicateLink { .. },
    ["arm"]
);
bad!(
    duplicate_joint,
    "duplicate_joint",
    UrdfError::DuplicateJoint { .. },
    ["j1"]
);
bad!(
    floating_joint,
    "floating_joint",
    UrdfError::UnsupportedJoint { .. },
    ["free", "floating", "unsupported"]
);
bad!(
    planar_joint,
    "planar_joint",
    UrdfError::UnsupportedJoint { .. },
    ["slide_plane", "planar", "unsupported"]
);

#[test]
fn missing_file() {
    let err =
        RigidBodyTree::from_urdf_file("tests/urdf/bad/does_not_exist.urdf").expect_err("missing");
    assert!(matches!(err, UrdfError::Read { .. }));
    let msg = err.to_string();
    assert!(
        msg.contains("does_not_exist.urdf") && msg.contains("cannot read"),
        "{msg}"
    );
}

#[test]
fn a_directory_is_unreadable() {
    let err = RigidBodyTree::from_urdf_file("tests/urdf").expect_err("directory");
    assert!(matches!(err, UrdfError::Read { .. }), "{err}");
}
