//! `fk` and `check`: the model inspected without planning.

use std::io::Write;

use serde_json::{Map, Value, json};

use rrt_planner::collision::QueryScratch;
use rrt_planner::robot::RigidBodyTree;

use super::CliError;
use super::args::{CheckArgs, FkArgs};
use super::setup;

pub fn fk(a: &FkArgs) -> Result<(), CliError> {
    let tree = RigidBodyTree::from_urdf_file(&a.robot)?;
    print_warnings(&tree);
    let q = tree
        .configuration(&a.joints)
        .map_err(|e| CliError::Input(format!("--joint: {e}")))?;
    let mut poses = Vec::new();
    tree.body_poses(&a.base.isometry(), &q, &mut poses)?;
    let mut out = Map::new();
    for (body, pose) in tree.bodies().iter().zip(&poses) {
        let t = pose.translation.vector;
        let r = pose.rotation.quaternion().coords;
        out.insert(
            body.name.clone(),
            json!({"translation": [t.x, t.y, t.z], "rotation": [r.x, r.y, r.z, r.w]}),
        );
    }
    let text = serde_json::to_string_pretty(&Value::Object(out))
        .map_err(|e| CliError::Failed(e.to_string()))?;
    // A closed pipe (`| head`) is not an error worth a panic.
    let _ = writeln!(std::io::stdout(), "{text}");
    Ok(())
}

pub fn check(a: &CheckArgs) -> Result<(), CliError> {
    let md = &a.model;
    let m = setup::load(&md.robot, &md.world, &md.joints, &md.package_paths, None)?;
    print_warnings(&m.tree);
    print_warnings(m.world.tree());
    let pose = a.pose.isometry();
    let mut scratch = QueryScratch::new();
    let collision = m.world.in_collision(&m.part, &pose, &mut scratch);
    let distance = if collision {
        0.0
    } else {
        m.world
            .distance(&m.part, &pose, f64::INFINITY, &mut scratch)
    };
    let contacts: Vec<Value> = m
        .world
        .contacts(&m.part, &pose)
        .into_iter()
        .map(|(r, w)| json!({"robot_link": r, "world_link": w}))
        .collect();
    let out = json!({"collision": collision, "distance": distance, "contacts": contacts});
    let _ = writeln!(std::io::stdout(), "{out}");
    Ok(())
}

/// What the loader left out goes to stderr, so stdout stays pure JSON.
fn print_warnings(tree: &RigidBodyTree) {
    for w in tree.warnings() {
        say!("warning: {w}");
    }
}
