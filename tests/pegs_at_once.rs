//! A part that lifts straight out of its hole is out at once, on every
//! seed and with either planner: the start's shortest straight ways out
//! (along the world's axes and those of the frames near the part) are
//! tried first, and one CONNECT reaches the first free one. (Before, a seed whose first goal
//! samples missed it searched for seconds: mm-pin seed 45 took 53,000
//! iterations, seed 32 ran out of time; a 250 mm peg in a 200 mm deep hole,
//! and a peg in a tilted hole, were not solved in 10 s.) Iterations and
//! path shape, not times, are asserted.

use assert_cmd::Command;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

mod support;

/// The `--json` report of a successful plan of `args` with `seed`.
fn plan_json(args: &[&str], seed: u64) -> serde_json::Value {
    let out = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .args(args)
        .args(["--seed", &seed.to_string(), "--json"])
        .output()
        .expect("runs");
    assert!(out.status.success(), "{args:?} seed {seed}: {:?}", out);
    serde_json::from_slice(&out.stdout).expect("json")
}

/// Iterations, whether the path is verified, and its final centre travel
/// and rotation.
fn run(args: &[&str], seed: u64) -> (u64, bool, f64, f64) {
    let v = plan_json(args, seed);
    let q = &v["post"]["quality"];
    (
        v["iterations"].as_u64().expect("iterations"),
        v["verified"].as_bool() == Some(true),
        q["centre_m"].as_f64().expect("centre"),
        q["rotation_rad"].as_f64().expect("rotation"),
    )
}

/// Runs the planner on `args` with `seed` and asserts what a user relies
/// on: a verified path, found in at most `most` iterations, that does not
/// turn (under 0.05 rad) and moves the centre at most `longest` metres.
fn assert_goes_straight(args: &[&str], seed: u64, most: u64, longest: f64) {
    let label = format!("{args:?} seed {seed}");
    let (n, verified, centre, rotation) = run(args, seed);
    assert!(verified, "{label}: path not verified");
    assert!(n <= most, "{label}: {n} iterations");
    assert!(rotation < 0.05, "{label}: turned {rotation} rad");
    assert!(
        centre <= longest,
        "{label}: centre travelled {centre} m, at most {longest} m expected"
    );
}

#[test]
fn pegs_come_out_in_a_few_iterations_on_every_seed() {
    for problem in ["problems/blind-peg.toml", "problems/mm-pin.toml"] {
        for seed in 1..=60 {
            let (n, verified, _, _) = run(&["--problem", problem], seed);
            assert!(verified, "{problem} seed {seed}: path not verified");
            assert!(n <= 3, "{problem} seed {seed}: {n} iterations");
        }
    }
}

/// World box of boxes (centre, size) placed at `pose`, from their corners.
fn world_box(
    pose: &Isometry3<f64>,
    boxes: &[([f64; 3], [f64; 3])],
) -> (Vector3<f64>, Vector3<f64>) {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for (c, s) in boxes {
        for k in 0..8 {
            let sign = |bit: usize| if k & (1 << bit) == 0 { -0.5 } else { 0.5 };
            let p = pose
                * Point3::new(
                    c[0] + sign(0) * s[0],
                    c[1] + sign(1) * s[1],
                    c[2] + sign(2) * s[2],
                );
            lo = lo.inf(&p.coords);
            hi = hi.sup(&p.coords);
        }
    }
    (lo, hi)
}

/// Shortest pull of the peg (boxes `peg` at `start`) along its own z axis
/// after which its box clears the world's box grown by `margin`, by
/// bisection on the boxes' overlap.
fn straight_pull(
    start: &Isometry3<f64>,
    peg: &[([f64; 3], [f64; 3])],
    world: (Vector3<f64>, Vector3<f64>),
    margin: f64,
) -> f64 {
    let axis = start.rotation * Vector3::z();
    let clear = |s: f64| {
        let pose = Translation3::from(axis * s) * start;
        let (lo, hi) = world_box(&pose, peg);
        (0..3).any(|k| lo[k] > world.1[k] + margin || hi[k] < world.0[k] - margin)
    };
    let (mut a, mut b) = (0.0, 10.0);
    assert!(clear(b));
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if clear(m) { b = m } else { a = m }
    }
    b
}

const HOLE_40: [([f64; 3], [f64; 3]); 5] = [
    ([0.0, 0.0, -0.07], [0.14, 0.14, 0.02]),
    ([0.045, 0.0, -0.03], [0.05, 0.14, 0.06]),
    ([-0.045, 0.0, -0.03], [0.05, 0.14, 0.06]),
    ([0.0, 0.045, -0.03], [0.04, 0.05, 0.06]),
    ([0.0, -0.045, -0.03], [0.04, 0.05, 0.06]),
];
const HOLE_200: [([f64; 3], [f64; 3]); 5] = [
    ([0.0, 0.0, -0.21], [0.1, 0.1, 0.02]),
    ([0.035, 0.0, -0.1], [0.03, 0.1, 0.2]),
    ([-0.035, 0.0, -0.1], [0.03, 0.1, 0.2]),
    ([0.0, 0.035, -0.1], [0.04, 0.03, 0.2]),
    ([0.0, -0.035, -0.1], [0.04, 0.03, 0.2]),
];

/// A peg in a tilted hole leaves along its own axis (whether its link
/// frame or only its shape's frame follows the hole), and one whose
/// straight lift is longer than the way to a goal state beside the block
/// still lifts: both planners, every seed, in one go and without turning.
#[test]
fn pegs_in_tilted_and_deep_holes_come_straight_out() {
    let tilt = Isometry3::from_parts(
        Translation3::new(0.3, 0.1, -0.2),
        UnitQuaternion::from_euler_angles(0.4, -0.3, 0.2),
    );
    let tilted_pull = straight_pull(
        &tilt,
        &[([0.0, 0.0, -0.008], [0.036, 0.036, 0.1])],
        world_box(&tilt, &HOLE_40),
        0.01,
    );
    let cases = [
        (
            "tests/urdf/peg_square_36.urdf",
            "tests/urdf/peg_square_hole_40_tilted.urdf",
            "0.3,0.1,-0.2,0.4,-0.3,0.2",
            tilted_pull,
        ),
        // The same peg and start, its frame left at the origin (a CAD
        // export): the way out follows its box's axes.
        (
            "tests/urdf/peg_square_36_cad.urdf",
            "tests/urdf/peg_square_hole_40_tilted.urdf",
            "0,0,0,0,0,0",
            tilted_pull,
        ),
        (
            "tests/urdf/peg_square_36_250.urdf",
            "tests/urdf/peg_square_hole_40_200deep.urdf",
            "0,0,0,0,0,0",
            straight_pull(
                &Isometry3::identity(),
                &[([0.0, 0.0, -0.073], [0.036, 0.036, 0.25])],
                world_box(&Isometry3::identity(), &HOLE_200),
                0.01,
            ),
        ),
    ];
    for (robot, world, start, pull) in cases {
        for planner in ["rrt-connect", "rrt"] {
            for seed in 1..=10 {
                let args = [
                    "--robot",
                    robot,
                    "--world",
                    world,
                    "--start",
                    start,
                    "--goal-margin",
                    "0.01",
                    "--planner",
                    planner,
                    "--time-limit",
                    "20",
                ];
                assert_goes_straight(&args, seed, 3, pull * 1.05);
            }
        }
    }
}

/// A peg moved from one hole into another (2 mm to spare at both ends):
/// the start and the goal escape their holes along the holes' axis first,
/// and the escape branches' ends, each turned off its branch just above
/// the mouth, are joined by one edge in the first round, so the path lifts,
/// crosses and lowers without turning, within 2 % of the shortest. (Before
/// the escapes, no seed was solved in 10 s: nearly every random extension
/// hit a wall at once, at both ends; before the turn-offs, the path was up
/// to 15 % longer.)
#[test]
fn a_peg_moves_from_one_hole_into_another() {
    // Up 58 mm until the bottom clears the walls, across 0.2 m, down.
    let shortest = 0.058 + 0.2 + 0.058;
    for (planner, most) in [("rrt-connect", 1), ("rrt", 0)] {
        for seed in 1..=20 {
            let args = [
                "--robot",
                "tests/urdf/peg_square_36.urdf",
                "--world",
                "tests/urdf/two_square_holes_40.urdf",
                "--goal",
                "0.2,0,0,0,0,0",
                "--planner",
                planner,
                "--time-limit",
                "20",
            ];
            assert_goes_straight(&args, seed, most, shortest * 1.02);
        }
    }
}

/// Insertion: a peg started above the block (beyond the world's box grown
/// by the peg's size, so the default bounds must take the start in) goes
/// straight down into the hole, upright or tilted.
#[test]
fn a_peg_started_above_its_hole_goes_straight_in() {
    let tilt = UnitQuaternion::from_euler_angles(0.4, -0.3, 0.2);
    let above = Vector3::new(0.3, 0.1, -0.2) + tilt * Vector3::new(0.0, 0.0, 0.15);
    let tilted_start = format!("{},{},{},0.4,-0.3,0.2", above.x, above.y, above.z);
    let cases = [
        (
            "tests/urdf/peg_square_hole_40.urdf",
            "0,0,0.15,0,0,0".to_string(),
            "0,0,0,0,0,0",
        ),
        (
            "tests/urdf/peg_square_hole_40_tilted.urdf",
            tilted_start,
            "0.3,0.1,-0.2,0.4,-0.3,0.2",
        ),
    ];
    for (world, start, goal) in &cases {
        for planner in ["rrt-connect", "rrt"] {
            for seed in 1..=5 {
                let args = [
                    "--robot",
                    "tests/urdf/peg_square_36.urdf",
                    "--world",
                    world,
                    "--start",
                    start,
                    "--goal",
                    goal,
                    "--planner",
                    planner,
                    "--time-limit",
                    "20",
                ];
                assert_goes_straight(&args, seed, u64::MAX, 0.15 * 1.05);
            }
        }
    }
}

/// The 12 triangles of the box (centre, size) placed at `pose`.
fn box_triangles(pose: &Isometry3<f64>, (c, s): &([f64; 3], [f64; 3])) -> Vec<[Point3<f64>; 3]> {
    let corner = |k: usize| {
        let sign = |bit: usize| if k & (1 << bit) == 0 { -0.5 } else { 0.5 };
        pose * Point3::new(
            c[0] + sign(0) * s[0],
            c[1] + sign(1) * s[1],
            c[2] + sign(2) * s[2],
        )
    };
    // Corners by bits (x, y, z); two triangles per face.
    const FACES: [[usize; 4]; 6] = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    FACES
        .iter()
        .flat_map(|f| {
            [
                [corner(f[0]), corner(f[1]), corner(f[2])],
                [corner(f[0]), corner(f[2]), corner(f[3])],
            ]
        })
        .collect()
}

/// Writes mesh `m`, its vertices moved by `at`, as a binary STL.
fn write_mesh_stl(
    path: &std::path::Path,
    m: &rrt_planner::mesh::TriangleMesh,
    at: &Isometry3<f64>,
) {
    let triangles: Vec<_> = m
        .triangles
        .iter()
        .map(|t| t.map(|i| at * m.vertices[i as usize]))
        .collect();
    support::write_stl(path, &triangles);
}

/// A CAD export: the peg and the block as meshes whose vertices are in the
/// (tilted) assembly's frame, every URDF frame the identity. Nothing but
/// the peg's surface says where it points: its principal axes do.
#[test]
fn a_cad_mesh_peg_leaves_its_tilted_mesh_hole_along_its_axis() {
    let tilt = Isometry3::from_parts(
        Translation3::new(0.3, 0.1, -0.2),
        UnitQuaternion::from_euler_angles(0.4, -0.3, 0.2),
    );
    let peg_box = ([0.0, 0.0, -0.008], [0.036, 0.036, 0.1]);
    let dir = std::env::temp_dir().join(format!("rrt-planner-cad-peg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let hole: Vec<_> = HOLE_40
        .iter()
        .flat_map(|b| box_triangles(&tilt, b))
        .collect();
    support::write_stl(&dir.join("hole.stl"), &hole);
    support::write_stl(&dir.join("peg.stl"), &box_triangles(&tilt, &peg_box));
    for name in ["hole", "peg"] {
        let urdf = format!(
            "<?xml version=\"1.0\"?>\n<robot name=\"{name}\"><link name=\"base\"><collision>\
             <geometry><mesh filename=\"{name}.stl\"/></geometry></collision></link></robot>\n"
        );
        std::fs::write(dir.join(format!("{name}.urdf")), urdf).expect("writes the URDF");
    }
    let pull = straight_pull(&tilt, &[peg_box], world_box(&tilt, &HOLE_40), 0.01);
    let (robot, world) = (dir.join("peg.urdf"), dir.join("hole.urdf"));
    for planner in ["rrt-connect", "rrt"] {
        for seed in 1..=3 {
            let args = [
                "--robot",
                robot.to_str().expect("utf-8 path"),
                "--world",
                world.to_str().expect("utf-8 path"),
                "--goal-margin",
                "0.01",
                "--planner",
                planner,
                "--time-limit",
                "20",
            ];
            // The mesh's f32 vertices shift the walls by rounding: 1e-6 m.
            assert_goes_straight(&args, seed, 3, pull * 1.05 + 1e-6);
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A cube slid along a tunnel to the foot of a shaft, then lifted up it:
/// no straight way out from the start, but one from a node the search
/// reaches below the shaft (RRT-Connect tries random start-tree nodes'
/// ways out now and then; before, no seed was solved in 10 s).
#[test]
fn a_cube_leaves_an_l_shaped_channel() {
    let shortest = 0.18 + (0.178 + 0.01);
    for planner in ["rrt-connect", "rrt"] {
        for seed in 1..=10 {
            let args = [
                "--robot",
                "tests/urdf/cube_36.urdf",
                "--world",
                "tests/urdf/l_channel.urdf",
                "--start",
                "0,0,-0.16,0,0,0",
                "--goal-margin",
                "0.01",
                "--planner",
                planner,
                "--time-limit",
                "20",
            ];
            assert_goes_straight(&args, seed, 50_000, shortest * 1.05);
        }
    }
}

/// The clearance report of a peg lifted along the walls of its hole is the
/// walls' gap (the pin of problems/mm-pin is 30 um narrower than its hole
/// on each side), found in a few queries: sliding along a wall does not
/// count against the gap to it, so the report proves whole edges at once
/// instead of querying each of the path's 261 rows (and GJK's answers
/// near the hole's rim, which fall to 17 um, no longer set it).
#[test]
fn a_lifted_peg_reports_its_walls_gap_in_a_few_queries() {
    for seed in 1..=5 {
        let v = plan_json(&["--problem", "problems/mm-pin.toml"], seed);
        let clearance = v["min_clearance_m"].as_f64().expect("clearance");
        assert!(
            (0.99 * 30e-6..=30e-6 * (1.0 + 1e-6)).contains(&clearance),
            "seed {seed}: clearance {clearance} m"
        );
        let post = v["post_queries"]["distance"].as_u64().expect("queries");
        assert!(
            post <= 60,
            "seed {seed}: {post} distance queries after the search"
        );
    }
}

/// A round peg in a block exported as a mesh with a blind bore (a 64-gon),
/// for several sizes, gaps and depths, the peg a URDF cylinder or itself a
/// mesh, and both as a CAD export of a tilted assembly (every vertex in
/// its frame): out straight at once on every seed, with either planner,
/// proven in few distance queries. Level, each triangle's plane is
/// parallel to the lift: 5 queries for the cylinder (before: 144 and
/// more), 11 for the mesh peg. Tilted, the BVHs follow the parts' axes:
/// 84-94 and 382-385 (most of them ending the path a hair sooner with a
/// slip along the rim; before: about 620 and 1,450, the meshes in 6 s).
#[test]
fn a_round_peg_leaves_a_bored_mesh_block_straight() {
    let dir = std::env::temp_dir().join(format!("rrt-planner-bore-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let tilt = Isometry3::from_parts(
        Translation3::new(0.3, 0.1, -0.2),
        UnitQuaternion::from_euler_angles(0.4, -0.3, 0.2),
    );
    // (radius, gap, depth, mesh peg, tilted, most distance queries)
    let cases = [
        (0.02, 0.002, 0.06, false, false, 12),
        (0.01, 0.0005, 0.05, false, false, 12),
        (0.05, 0.002, 0.15, false, false, 12),
        (0.02, 0.002, 0.06, true, false, 24),
        (0.02, 0.002, 0.06, false, true, 150),
        (0.02, 0.002, 0.06, true, true, 600),
    ];
    for (k, (radius, gap, depth, mesh_peg, tilted, most)) in cases.into_iter().enumerate() {
        let pose = if tilted { tilt } else { Isometry3::identity() };
        let to_stl = |m: &rrt_planner::mesh::TriangleMesh, at: &Isometry3<f64>, name: &str| {
            write_mesh_stl(&dir.join(name), m, at)
        };
        to_stl(
            &support::bored_block(radius, depth, 2.5 * radius),
            &pose,
            &format!("block{k}.stl"),
        );
        let length = 1.2 * depth;
        // The peg's axis from 0.5 mm above the floor.
        let foot = pose * Translation3::new(0.0, 0.0, length / 2.0 + 0.0005);
        let geometry = if mesh_peg {
            let peg = rrt_planner::tessellate::cylinder_mesh(
                radius - gap,
                length,
                64,
                rrt_planner::tessellate::Fit::Inscribed,
            );
            to_stl(&peg, &foot, &format!("peg{k}.stl"));
            format!("<geometry><mesh filename=\"peg{k}.stl\"/></geometry>")
        } else {
            let (xyz, (r, p, y)) = (foot.translation.vector, foot.rotation.euler_angles());
            format!(
                "<origin xyz=\"{} {} {}\" rpy=\"{r} {p} {y}\"/><geometry><cylinder radius=\"{}\" \
                 length=\"{length}\"/></geometry>",
                xyz.x,
                xyz.y,
                xyz.z,
                radius - gap
            )
        };
        let (peg, world) = (
            dir.join(format!("peg{k}.urdf")),
            dir.join(format!("block{k}.urdf")),
        );
        std::fs::write(
            &peg,
            format!("<robot name=\"peg\"><link name=\"peg\"><collision>{geometry}</collision></link></robot>"),
        )
        .expect("writes the peg");
        std::fs::write(
            &world,
            format!(
                "<robot name=\"block\"><link name=\"block\"><collision><geometry>\
                 <mesh filename=\"block{k}.stl\"/></geometry></collision></link></robot>"
            ),
        )
        .expect("writes the block");
        // Along the axis until the peg's box clears the block's grown by
        // the goal margin (boxes of the shapes' boxes: an upper bound).
        let h = 2.5 * radius;
        let block_box = (
            [0.0, 0.0, (depth - 0.01) / 2.0],
            [2.0 * h, 2.0 * h, depth + 0.01],
        );
        let peg_box = (
            [0.0, 0.0, length / 2.0 + 0.0005],
            [2.0 * radius, 2.0 * radius, length],
        );
        let pull = straight_pull(&pose, &[peg_box], world_box(&pose, &[block_box]), 0.01);
        for planner in ["rrt-connect", "rrt"] {
            for seed in 1..=3 {
                let args = [
                    "--robot",
                    peg.to_str().expect("utf-8 path"),
                    "--world",
                    world.to_str().expect("utf-8 path"),
                    "--goal-margin",
                    "0.01",
                    "--planner",
                    planner,
                ];
                let label = format!("bore {k}, {planner}, seed {seed}");
                let v = plan_json(&args, seed);
                let q = &v["post"]["quality"];
                assert_eq!(v["verified"].as_bool(), Some(true), "{label}: not verified");
                let n = v["iterations"].as_u64().expect("iterations");
                assert!(n <= 3, "{label}: {n} iterations");
                let rotation = q["rotation_rad"].as_f64().expect("rotation");
                assert!(rotation < 0.05, "{label}: turned {rotation} rad");
                let centre = q["centre_m"].as_f64().expect("centre");
                // The STL's f32 vertices: within a micron.
                assert!(
                    centre <= pull * 1.05 + 1e-6,
                    "{label}: centre travelled {centre} m"
                );
                let distance = |key: &str| v[key]["distance"].as_u64().expect("queries");
                let queries = distance("planning_queries") + distance("post_queries");
                assert!(queries <= most, "{label}: {queries} distance queries");
            }
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// tools/make_problems.py's bore-cad at a fine chord tolerance: a
/// 768-gon peg (about 3,000 triangles) in a 768-gon bore (3,800), both in
/// the frame of a tilted assembly. Out straight at once, in few queries.
/// Before, a step bound's work budget was a fixed 4,096 triangle pairs,
/// fewer than such a peg has within reach of its bore: the step bounds
/// gave up and the proofs crept at the isotropic bound of exact distances
/// (300 queries of 5 ms and more).
#[test]
fn a_finely_tessellated_cad_peg_leaves_its_bore_in_few_queries() {
    let dir = std::env::temp_dir().join(format!("rrt-planner-fine-bore-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let tilt = Isometry3::from_parts(
        Translation3::new(0.5, -0.2, 0.8),
        UnitQuaternion::from_euler_angles(0.3, 0.5, -0.4),
    );
    let (radius, gap, n) = (0.015, 0.0005, 768);
    let to_stl = |m: &rrt_planner::mesh::TriangleMesh, at: &Isometry3<f64>, name: &str| {
        write_mesh_stl(&dir.join(name), m, at)
    };
    to_stl(
        &support::bored_block_n(radius, 0.05, 0.04, n),
        &tilt,
        "block.stl",
    );
    let peg = rrt_planner::tessellate::cylinder_mesh(
        radius - gap,
        0.07,
        n,
        rrt_planner::tessellate::Fit::Inscribed,
    );
    to_stl(
        &peg,
        &(tilt * Translation3::new(0.0, 0.0, 0.0355)),
        "peg.stl",
    );
    for name in ["block", "peg"] {
        std::fs::write(
            dir.join(format!("{name}.urdf")),
            format!(
                "<robot name=\"{name}\"><link name=\"{name}\"><collision><geometry>\
                 <mesh filename=\"{name}.stl\"/></geometry></collision></link></robot>"
            ),
        )
        .expect("writes the URDF");
    }
    let (peg, world) = (dir.join("peg.urdf"), dir.join("block.urdf"));
    let args = [
        "--robot",
        peg.to_str().expect("utf-8 path"),
        "--world",
        world.to_str().expect("utf-8 path"),
    ];
    let v = plan_json(&args, 1);
    assert_eq!(v["verified"].as_bool(), Some(true), "not verified");
    let distance = |key: &str| v[key]["distance"].as_u64().expect("queries");
    let queries = distance("planning_queries") + distance("post_queries");
    assert!(queries <= 100, "{queries} distance queries");
    std::fs::remove_dir_all(&dir).ok();
}

/// The suite's CAD-export bores (48- and 192-gon meshes, tilted): a peg
/// lifted straight out is post-processed in a few certified steps. Goal
/// improvement and corner cutting try candidate edges across the bore's
/// rim, nearly all of which collide: collision queries along them find
/// that for a fraction of a mesh step bound (without the eighths beside
/// meshes and the corner cuts' pre-checks: 20 to 24; without the
/// sixteenth and thirty-second: 9 to 10, a candidate that meets the rim
/// just after leaving the path certified until blocked).
#[test]
fn cad_bores_are_post_processed_in_few_certified_steps() {
    for name in ["bore-cad", "bore-fine"] {
        let file = format!("{}/problems/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        for seed in 1..=3 {
            let v = plan_json(&["--problem", &file], seed);
            assert_eq!(v["verified"].as_bool(), Some(true), "{name} seed {seed}");
            let rotation = v["post"]["quality"]["rotation_rad"]
                .as_f64()
                .expect("rotation");
            assert!(rotation < 0.05, "{name} seed {seed}: turned {rotation} rad");
            let post = v["post_queries"]["distance"].as_u64().expect("queries");
            assert!(
                post <= 8,
                "{name} seed {seed}: {post} distance queries after planning"
            );
        }
    }
}

/// A pose goal in straight sight of the start (the peg lifted straight out
/// of its hole) is one certified edge, found before any search round; one
/// beside the block, out of sight, is reached from the start's escape
/// branch (turned off just above the hole's mouth) by one more edge, in
/// the first round. Both planners, every seed; the paths do not turn and
/// are no longer than lifting out and crossing. (Before, CONNECT's steps,
/// each as long as the peg's clearance in the hole allows, took a distance
/// query per gap's width: 15-90 ms for meshes.)
#[test]
fn pose_goals_in_sight_of_the_start_or_its_way_out_are_one_edge() {
    for planner in ["rrt-connect", "rrt"] {
        for seed in 1..=5 {
            for (goal, most, longest) in [
                ("0,0,0.07,0,0,0", 0, 0.07 * 1.0001),
                ("0.2,0.1,0.07,0,0,0", 1, 0.07 + 0.224),
            ] {
                let args = [
                    "--robot",
                    "tests/urdf/peg_square_36.urdf",
                    "--world",
                    "tests/urdf/peg_square_hole_40.urdf",
                    "--goal",
                    goal,
                    "--planner",
                    planner,
                ];
                assert_goes_straight(&args, seed, most, longest);
            }
        }
    }
}
