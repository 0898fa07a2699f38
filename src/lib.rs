//! The crate documentation is the README: its "Using the library" section
//! is compiled and run as a doctest, so the walkthrough cannot go stale.
#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod collision;
pub mod error;
#[doc(hidden)]
pub mod fuzzing;
pub mod geometry;
pub mod goal;
pub mod math;
pub mod mesh;
pub mod path;
pub mod planner;
pub mod problem;
pub mod problem_file;
pub mod robot;
pub mod setup;
pub mod space;
pub mod tessellate;
pub mod validity;
pub mod viz;
pub mod world;
