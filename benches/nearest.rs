//! Nearest-neighbour queries per second in trees grown as RRT grows them
//! (each new state a bounded step from its nearest towards a uniform
//! sample), with full rotations: a 1 m cube and a part of radius 0.3 m,
//! about the SM-465's proportions. Queries are further uniform samples,
//! what every search iteration asks.
//!
//! cargo bench --bench nearest

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::{Point3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::planner::nn::NearestIndex;
use rrt_planner::space::{Rotations, State, StateSpace};

/// Longest step of the grown trees (metric metres).
const STEP: f64 = 0.2;

fn space() -> StateSpace {
    let start = State {
        centre: Vector3::zeros(),
        rotation: UnitQuaternion::identity(),
        angles: [0.0; 3],
    };
    StateSpace::new(
        Point3::origin(),
        0.3,
        (Vector3::repeat(-0.5), Vector3::repeat(0.5)),
        [true; 3],
        Rotations::Full,
        start,
    )
}

fn grown(space: &StateSpace, n: usize, rng: &mut ChaCha8Rng) -> (Vec<State>, NearestIndex) {
    let mut index = NearestIndex::for_space(space);
    let mut states = vec![space.sample(rng)];
    index.insert(&states);
    while states.len() < n {
        let q = space.sample(rng);
        let (near, d) = index.nearest(space, &states, &q).expect("not empty");
        states.push(space.interpolate(&states[near], &q, (STEP / d).min(1.0)));
        index.insert(&states);
    }
    (states, index)
}

fn nearest(c: &mut Criterion) {
    let space = space();
    for n in [100, 1_000, 10_000] {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let (states, index) = grown(&space, n, &mut rng);
        let queries: Vec<State> = (0..256).map(|_| space.sample(&mut rng)).collect();
        let mut g = c.benchmark_group(format!("nearest in {n} states"));
        g.throughput(Throughput::Elements(queries.len() as u64));
        g.bench_function("queries", |b| {
            b.iter(|| {
                queries
                    .iter()
                    .map(|q| index.nearest(&space, &states, q).map_or(0.0, |f| f.1))
                    .sum::<f64>()
            })
        });
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = nearest
}
criterion_main!(benches);
