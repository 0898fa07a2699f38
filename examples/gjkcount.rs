use nalgebra::Isometry3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::RigidPart;
use rrt_planner::planner::{self, PlannerKind, Settings};
use rrt_planner::problem::*;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::validity::*;
use rrt_planner::world::*;
fn main() {
    let tree = RigidBodyTree::from_urdf_file("urdf/mainshaft.urdf").unwrap();
    let part = RigidPart::new(&tree, &tree.home()).unwrap();
    let world = World::from_urdf_file("urdf/case.urdf").unwrap();
    let spec = ProblemSpec { start: Isometry3::identity(), goal: GoalSpec::Extracted { margin: 0.01 }, bounds: None, dof: Dof::ALL };
    let problem = Problem::new(&world, &part, &spec).unwrap();
    {
        let mut qs = rrt_planner::collision::QueryScratch::new();
        for (name, pose) in [("start", Isometry3::identity()), ("raised 20mm", Isometry3::translation(0.0, 0.0, 0.02)), ("far", Isometry3::translation(0.0, 0.0, 1.0))] {
            let n = 100_000;
            let t = std::time::Instant::now();
            let mut acc = 0.0;
            for _ in 0..n { acc += world.distance(&part, &pose, 0.05, &mut qs); }
            let dt = t.elapsed().as_secs_f64() * 1e6 / n as f64;
            let t = std::time::Instant::now();
            let mut c = 0;
            for _ in 0..n { c += world.in_collision(&part, &pose, &mut qs) as u32; }
            let dc = t.elapsed().as_secs_f64() * 1e6 / n as f64;
            println!("{name}: distance {dt:.2} us ({acc}), in_collision {dc:.2} us ({c})");
        }
    }
    let mut q = 0;
    let t = std::time::Instant::now();
    for seed in 1..=20 {
        let mut checker = Checker::new(&world, &part, &problem.space, EdgeMode::Certified { floor: DEFAULT_FLOOR });
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let o = planner::plan(PlannerKind::RrtConnect, &problem, &mut checker, &Settings::default(), &mut rng, &mut |_, _| {});
        q += o.stats.queries.distance;
    }
    let g = GJK_CALLS.load(std::sync::atomic::Ordering::Relaxed);
    let p = PAIRS.load(std::sync::atomic::Ordering::Relaxed);
    println!("queries {q}, gjk {g} ({:.2}/query), pairs {p} ({:.2}/query), {:.2} us/query", g as f64 / q as f64, p as f64 / q as f64, t.elapsed().as_secs_f64() * 1e6 / q as f64);
}
#[allow(dead_code)]
fn micro() {}
