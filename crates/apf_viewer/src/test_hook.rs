//! The test hook's views of the app: the state as JSON and where things were drawn. The browser
//! test reads them through `web::WebHandle`; native tests call them directly. They only read the
//! app's public state.

use apf_figure::style::Symbol;

use crate::App;
use crate::settings::ViewMode;

/// The state as the test hook's JSON: `{"scene", "analysis", "simulation", "frame", "playback",
/// "lesson", "sweep", "legend", "heat_scale"}`. `legend` lists the names the canvas legend
/// shows, the 3D view's in the 3D view (empty before the first canvas frame or with the legend
/// hidden); `heat_scale` is the
/// heatmap's `{scaling, low, high}`.
pub fn state_json(app: &App) -> String {
    let ctx = app.context();
    let outputs = ctx.outputs();
    let legend_shown = |rect| {
        ctx.settings.layers.is_shown("legend")
            && crate::canvas::layers::legend::expanded(ctx.session, rect)
    };
    let legend: Vec<&str> = match (outputs, ctx.transform) {
        // The 3D view lists what it drew in its last frame.
        (Some(_), Some(t))
            if ctx.settings.view_mode == ViewMode::Surface && legend_shown(t.rect) =>
        {
            app.egui_ctx()
                .and_then(crate::canvas::surface_drawn_last_frame)
                .map_or_else(Vec::new, |drawn| {
                    drawn.to_vec().into_iter().map(Symbol::name).collect()
                })
        }
        (Some(outputs), Some(t)) if legend_shown(t.rect) => {
            crate::canvas::layers::legend_names(&crate::canvas::layers::LayerView {
                ctx: &ctx,
                outputs,
                t: &t,
            })
        }
        _ => Vec::new(),
    };
    let heat_scale = outputs.map(|s| {
        let scale = s.heat_scale(ctx.settings.heat_scale);
        serde_json::json!({ "scaling": scale.scaling, "low": scale.low, "high": scale.high })
    });
    let session = ctx.session;
    let frame = ctx.frame;
    let lesson = ctx.settings.lesson.clamped();
    let step = &crate::lesson::LESSON[lesson.step];
    let value = serde_json::json!({
        "scene": ctx.scene(),
        "analysis": outputs.map(|s| &s.report),
        "simulation": outputs.map(|s| s.simulation(ctx.settings.model)),
        "frame": {
            "revision": ctx.document.revision(),
            "compute_ms": frame.compute_ms,
            "compute_ms_median": frame.median_compute_ms(),
            "fps": frame.fps(),
            "frames": frame.frames,
            "grid_nodes": frame.grid_nodes,
            "jobs_ms": frame.jobs_ms,
            "busy": ctx.derived.busy(),
            "onset_done": ctx.derived.onset_done(),
            "time": session.playback.time,
            "shown_time": outputs.map(|s| s.shown_time),
            "playing": session.playback.playing,
            "error": session.error.as_ref().map(ToString::to_string),
            "notice": session.notice,
            "help_open": session.help_open,
            "graphics": session.graphics,
            "renderer": if ctx.gpu_field() { "gpu" } else { "cpu" },
            "field_resolution": ctx.session.field_resolution(),
            "surface_heights": if ctx.session.surface_heights_cached { "texture" } else { "per vertex" },
            "surface_samples": ctx.session.surface_samples,
            "hover": ctx.hover_world.map(|p| [p.x, p.y]),
            "camera": ctx.settings.view,
            "view": ctx.settings.view_mode.name(),
            "layers": crate::canvas::layers::LAYERS
                .iter()
                .filter(|layer| ctx.settings.layers.is_shown(layer.id))
                .map(|layer| layer.id)
                .collect::<Vec<_>>(),
            "orbit": ctx.settings.orbit,
            "last_export": session.last_export.as_ref().map(|(name, bytes)| {
                serde_json::json!({ "name": name, "bytes": bytes })
            }),
        },
        "playback": {
            "playing": session.playback.playing,
            "time": session.playback.time,
            "speed": ctx.settings.speed,
            "end": ctx.simulation_end(),
            "looping": ctx.settings.looping,
        },
        "lesson": {
            "open": lesson.open,
            "step": lesson.step,
            "title": step.title,
            "highlight": format!("{:?}", step.highlight),
        },
        "sweep": ctx.derived.sweep.as_ref().map(|job| serde_json::json!({
            "param": job.param,
            "total": job.total(),
            "done": job.members.len(),
            "rows": job.rows(),
        })),
        "legend": legend,
        "heat_scale": heat_scale,
    });
    value.to_string()
}

/// Where world point `(x, y)` was drawn in the last frame, in egui points from the top-left of
/// the app's area; `None` before the first canvas frame.
pub fn world_to_screen(app: &App, x: f64, y: f64) -> Option<[f64; 2]> {
    app.canvas_transform().map(|t| {
        let p = t.to_screen(apf_core::DVec2::new(x, y));
        [f64::from(p.x), f64::from(p.y)]
    })
}

/// egui points per CSS pixel on the web (1 unless the user zoomed egui).
pub fn zoom_factor(app: &App) -> f64 {
    app.egui_ctx()
        .map_or(1.0, |ctx| f64::from(ctx.zoom_factor()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_has_every_part_and_reads_back() {
        let app = App::with_scene(apf_core::Scene::paper_default(), Default::default());
        let json: serde_json::Value = serde_json::from_str(&state_json(&app)).expect("json");
        for key in [
            "scene",
            "analysis",
            "simulation",
            "frame",
            "lesson",
            "legend",
            "heat_scale",
        ] {
            assert!(json.get(key).is_some(), "{key}");
        }
        let scene: apf_core::Scene =
            serde_json::from_value(json["scene"].clone()).expect("a scene");
        assert_eq!(&scene, app.document().scene());
        assert_eq!(json["simulation"]["outcome"], "reached");
        assert_eq!(json["heat_scale"]["scaling"], "log", "the default");
        assert_eq!(json["legend"], serde_json::json!([]), "nothing drawn yet");
        assert_eq!(
            json["frame"]["onset_done"], false,
            "no frame has run the jobs"
        );
        assert!(
            world_to_screen(&app, 0.0, 0.0).is_none(),
            "nothing drawn yet"
        );
    }
}
