//! The viewer's integration tests, in one binary: each test binary links the whole egui and wgpu
//! stack, so one binary instead of one per file saves links and about 0.5 GB of disk per file in a debug
//! build (matklad, "Delete Cargo Integration Tests").

mod canvas_legend;
mod fonts;
mod gpu_field;
mod shapes_and_motion;
mod support;
mod ui;
