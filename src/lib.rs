//! rrt-planner: motion planning for rigid parts loaded from URDF.
//!
//! The pieces, as OMPL separates them: a [`robot::RigidBodyTree`] and a
//! [`world::World`] (the model, immutable and shareable), collision queries
//! in [`collision`], and (in later modules) the state space, validity and
//! motion checking, and the planners.

pub mod cli;
pub mod collision;
pub mod error;
pub mod geometry;
pub mod math;
pub mod path;
pub mod planner;
pub mod problem;
pub mod robot;
pub mod space;
pub mod validity;
pub mod viz;
pub mod world;
