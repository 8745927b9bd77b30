//! The native entry point: `cargo run --release -p apf_viewer` opens a window.

fn main() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("APF Lab")
            .with_inner_size([1400.0, 860.0]),
        ..Default::default()
    };
    eframe::run_native(
        "APF Lab",
        options,
        Box::new(|cc| Ok(Box::new(apf_viewer::App::new(cc, None)))),
    )
}
