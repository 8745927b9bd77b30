//! APF Lab's viewer: an egui app that draws what `apf_core` computes, natively and in the browser.
//!
//! Data flows one way through each frame (see ARCHITECTURE.md):
//! - [`document`]: the scene, its revision and the undo [`history`]; the only place the scene
//!   changes, through `apf_core::edit`;
//! - [`settings`]: what persists beside the scene ([`persistence`] stores both);
//! - [`derived`]: everything computed from the document and the settings, once per frame, with
//!   the incremental jobs under one [`derived::scheduler`];
//! - [`context`]: the read-only [`context::ViewerContext`] that every panel and the canvas read;
//! - [`command`]: what they ask for, queued and carried out by the [`app`] at the end of the
//!   frame; [`shortcuts`] maps keys to commands;
//! - [`panels`] (behind one trait) and [`canvas`] (a layer table, and the interaction apart);
//! - [`session`], [`playback`], [`frame_stats`]: the state of the session that is not persisted;
//! - [`share`], [`export`], [`sweep`], [`lesson`]: links, files, parameter sweeps, the lesson;
//! - [`test_hook`], and `web` (wasm32 only): the `WebHandle` that `index.html` starts.
//!
//! Coordinates: the world frame is metres with y up and angles counter-clockwise from +x; the
//! screen is egui points with y down. Only [`canvas::ViewTransform`] converts between them.

pub mod anchors;
pub mod app;
pub mod canvas;
pub mod command;
pub mod context;
pub mod derived;
pub mod document;
pub mod error;
pub mod export;
pub mod fonts;
pub mod frame_stats;
pub mod graphics;
pub mod history;
pub mod lesson;
pub mod math_text;
pub mod panels;
pub mod persistence;
mod platform;
pub mod playback;
pub mod resolution;
pub mod session;
pub mod settings;
pub mod share;
pub mod shortcuts;
pub mod sweep;
pub mod test_hook;
#[cfg(target_arch = "wasm32")]
pub mod web;
#[cfg(target_arch = "wasm32")]
mod web_accessibility;

pub use app::App;

/// The id of the HTML canvas the web app draws into. `index.html` declares the same id: keep the
/// two in step.
pub const CANVAS_ID: &str = "apf_canvas";
