//! What the viewer's kittest modules share: the app of a returning visitor, a harness around it,
//! world-to-screen positions, a pointer drag and a two-finger gesture.

use apf_core::DVec2;
use apf_viewer::App;
use apf_viewer::persistence::Stored;
use apf_viewer::test_hook;
use egui_kittest::Harness;

/// The app with its default scene and settings, the first-visit introduction already read (its
/// window would cover the canvas; the first visit has its own test).
pub fn default_app() -> App {
    App::from_stored(&Stored {
        scene: None,
        settings: Some(r#"{"intro_seen": true}"#.to_owned()),
    })
}

/// `app` in a window of `size`, after its first `steps` frames.
pub fn harness_with(app: App, size: egui::Vec2, steps: usize) -> Harness<'static, App> {
    let mut harness = Harness::builder()
        .with_size(size)
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), app);
    harness.run_steps(steps);
    harness
}

/// Adds a shape from the toolbar's "+ Shape" menu: `item` is "Wall" or "Polygon".
pub fn add_shape(harness: &mut Harness<'_, App>, item: &str) {
    use egui_kittest::kittest::Queryable as _;
    harness
        .get_by_role_and_label(egui::Role::Button, "+ Shape")
        .click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(egui::Role::Button, item)
        .click();
    harness.run_steps(3);
}

/// The analysis report of the scene shown.
pub fn report(harness: &Harness<'_, App>) -> apf_core::analysis::AnalysisReport {
    harness
        .state()
        .derived()
        .outputs()
        .expect("computed")
        .report
        .clone()
}

/// Where the world point `p` is drawn.
pub fn screen(harness: &Harness<'_, App>, p: DVec2) -> egui::Pos2 {
    let [x, y] = test_hook::world_to_screen(harness.state(), p.x, p.y).expect("drawn");
    egui::pos2(x as f32, y as f32)
}

/// A pointer drag from `from` to `to` in six moves, each in its own frame, then three frames.
pub fn drag(harness: &mut Harness<'_, App>, from: egui::Pos2, to: egui::Pos2) {
    harness.hover_at(from);
    harness.step();
    harness.drag_at(from);
    harness.step();
    for k in 1..=6 {
        harness.hover_at(from + (to - from) * (k as f32 / 6.0));
        harness.step();
    }
    harness.drop_at(to);
    harness.run_steps(3);
}

/// Two touches on the canvas, each frame at the given positions, with the pointer events that
/// eframe's web runner sends for the first finger (a press, moves, a release).
pub fn touch_frames(harness: &mut Harness<'_, App>, frames: &[[egui::Pos2; 2]]) {
    let device_id = egui::TouchDeviceId(1);
    for (k, points) in frames.iter().enumerate() {
        let primary = points[0];
        harness.event(egui::Event::PointerMoved(primary));
        if k == 0 || k + 1 == frames.len() {
            harness.event(egui::Event::PointerButton {
                pos: primary,
                button: egui::PointerButton::Primary,
                pressed: k == 0,
                modifiers: egui::Modifiers::NONE,
            });
        }
        let phase = if k == 0 {
            egui::TouchPhase::Start
        } else if k + 1 == frames.len() {
            egui::TouchPhase::End
        } else {
            egui::TouchPhase::Move
        };
        for (finger, pos) in points.iter().enumerate() {
            harness.event(egui::Event::Touch {
                device_id,
                id: egui::TouchId(finger as u64),
                phase,
                pos: *pos,
                force: None,
            });
        }
        harness.run_steps(1);
    }
    harness.run_steps(2);
}

/// The frames of two fingers spreading apart about `center`, from 60 to 200 points apart in 8
/// frames (the last one lifts them, so the pinch counted ends 180 apart: a zoom of 3).
pub fn spreading_fingers(center: egui::Pos2) -> Vec<[egui::Pos2; 2]> {
    (0..8)
        .map(|k| {
            let half = egui::vec2(30.0 + 10.0 * k as f32, 0.0);
            [center - half, center + half]
        })
        .collect()
}
