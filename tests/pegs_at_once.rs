//! A part that lifts straight out of its hole is out at once, on every
//! seed: the goal tree's first root is the start's shortest straight way
//! out, and one CONNECT reaches it. (Before, a seed whose first goal samples
//! missed it searched for seconds: mm-pin seed 45 took 53,000 iterations,
//! seed 32 ran out of time.) Iterations, not times, are asserted.

use assert_cmd::Command;

fn iterations(problem: &str, seed: u64) -> (u64, bool) {
    let out = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .args(["--problem", problem, "--seed", &seed.to_string(), "--json"])
        .output()
        .expect("runs");
    assert!(out.status.success(), "{problem} seed {seed}: {:?}", out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    (
        v["iterations"].as_u64().expect("iterations"),
        v["verified"].as_bool() == Some(true),
    )
}

#[test]
fn pegs_come_out_in_a_few_iterations_on_every_seed() {
    for problem in ["problems/blind-peg.toml", "problems/mm-pin.toml"] {
        for seed in 1..=60 {
            let (n, verified) = iterations(problem, seed);
            assert!(verified, "{problem} seed {seed}: path not verified");
            assert!(n <= 3, "{problem} seed {seed}: {n} iterations");
        }
    }
}
