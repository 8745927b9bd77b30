//! APF Lab's viewer: an egui app that draws what `apf_core` computes, natively and in the browser.
//!
//! - [`app`]: the persisted state, the undo history and the deferred [`app::Command`]s;
//! - [`compute`]: the derived data (field, analysis, simulations, grid, isolines, streamlines,
//!   the incremental numeric onset), cached and never persisted;
//! - [`canvas`]: the world↔screen transform, the layers and the mouse interaction;
//! - [`panels`]: the side panel (parameters, the α_a slider, Table 1, simulation, presets, I/O);
//! - [`share`]: `#scene=` share links and scene-text loading with size limits;
//! - [`sweep`]: parameter sweeps run a few members per frame, for the overlay and the plots;
//! - [`export`]: figure (SVG, PNG via `apf_figure`) and CSV exports;
//! - [`lesson`]: the guided lesson's steps, tasks and state;
//! - `web` (wasm32 only): the `WebHandle` that `index.html` starts, with the test hook.
//!
//! Coordinates: the world frame is metres with y up and angles counter-clockwise from +x; the
//! screen is egui points with y down. Only [`canvas::ViewTransform`] converts between them.

pub mod anchors;
pub mod app;
pub mod canvas;
pub mod compute;
pub mod export;
pub mod lesson;
pub mod panels;
mod platform;
pub mod share;
pub mod sweep;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::App;

/// The id of the HTML canvas the web app draws into. `index.html` declares the same id: keep the
/// two in step.
pub const CANVAS_ID: &str = "apf_canvas";
