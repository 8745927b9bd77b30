//! `apf_core`: the artificial potential field with local attractors, its analysis and robot simulation.
//!
//! This crate is pure: it has no GUI, no I/O, no clock and no threads, and it builds for
//! `wasm32-unknown-unknown`. Everything is `f64`. Units are metres and seconds; the world frame has
//! `y` up and angles counter-clockwise from `+x`.
//!
//! The equation numbers in the doc comments refer to the paper "Robot Collision Avoidance based on
//! Artificial Potential Field with Local Attractors".
//!
//! Entry points:
//! - [`Scene`]: the scene file (serde), parsed and validated by [`Scene::from_json`];
//! - [`Field`]: the validated total potential U_t, eq. (7), with analytic gradient and Hessian;
//! - [`analysis::analyze`]: the bounds, Table 1, critical points and numeric onset, as one report;
//! - [`sim::simulate`]: the unicycle and holonomic robot simulations.

pub mod analysis;
pub mod bounds;
pub mod edit;
pub mod field;
pub mod motion;
pub mod paper;
pub mod presets;
pub mod scene;
pub mod shape;
pub mod sim;
pub mod sweep;
pub mod text;

pub use field::{Field, FieldSample, Hessian};
pub use glam::DVec2;
pub use scene::{Attractor, Goal, Obstacle, Region, Robot, Scene, SceneError};
pub use shape::Shape;
