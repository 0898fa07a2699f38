//! rrt-planner: motion planning for rigid parts loaded from URDF.
//!
//! The pieces, as OMPL separates them: a [`robot::RigidBodyTree`] and a
//! [`world::World`] (the model, immutable and shareable), collision queries
//! in [`collision`], the SE(3) [`space`], state and edge checking in
//! [`validity`], the [`problem`] (start, goal, bounds), the [`planner`]s,
//! and [`path`] post-processing; [`viz`] draws the results and [`cli`] is
//! the command line. `examples/sm465.rs` shows them working together.

pub mod cli;
pub mod collision;
pub mod error;
#[doc(hidden)]
pub mod fuzzing;
pub mod geometry;
pub mod math;
pub mod mesh;
pub mod path;
pub mod planner;
pub mod problem;
pub mod robot;
pub mod space;
pub mod validity;
pub mod viz;
pub mod world;
