//! The one integration-test binary: the paper's claims and the core's contracts at its boundary.

mod critical_points;
mod hardening;
mod motion;
mod onset;
mod paper;
mod scene_contract;
mod shapes;
mod simulation;
