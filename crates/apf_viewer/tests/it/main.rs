//! The viewer's integration tests, in one binary: each test binary links the whole egui and wgpu
//! stack, so one binary instead of four saves three links and about 1.5 GB of disk in a debug
//! build (matklad, "Delete Cargo Integration Tests").

mod canvas_legend;
mod gpu_field;
mod shapes_and_motion;
mod ui;
