//! The browser entry point: the `WebHandle` that `index.html` creates, starts and assigns to
//! `window.apf`, with the test hook (a contract: keep the method names and shapes).

use wasm_bindgen::prelude::*;

use crate::App;

/// The runner's options. WebGL2 unless the page's query asks for `webgpu`: the app needs nothing
/// WebGPU adds, WebGL2 works wherever WebGPU does, and asking a browser without a WebGPU adapter
/// for one logs "No available adapters." on every load.
///
/// Touch moves arrive through a listener on `document`, which Chrome makes passive, so calling
/// `preventDefault` there logs "Unable to preventDefault inside passive event listener" for each
/// event. The canvas's CSS `touch-action: none` (in `index.html`) already keeps the browser from
/// scrolling or zooming the page under a gesture, so pointer moves are not prevented.
fn web_options(webgpu: bool) -> eframe::WebOptions {
    let mut options = eframe::WebOptions::default();
    if !webgpu
        && let eframe::egui_wgpu::WgpuSetup::CreateNew(create) =
            &mut options.wgpu_options.wgpu_setup
    {
        create.instance_descriptor.backends = eframe::wgpu::Backends::GL;
    }
    options.should_prevent_default =
        Box::new(|event| !matches!(event, egui::Event::PointerMoved(_)));
    options
}

/// The running app in the page, and the test hook.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// A handle with no app running yet.
    #[wasm_bindgen(constructor)]
    #[allow(clippy::new_without_default)]
    pub fn new() -> Self {
        Self {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the app in the canvas whose id is [`crate::CANVAS_ID`] (declared in `index.html`).
    pub async fn start(&self) -> Result<(), JsValue> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or_else(|| JsValue::from_str("no document"))?;
        let canvas = document
            .get_element_by_id(crate::CANVAS_ID)
            .ok_or_else(|| JsValue::from_str("no canvas with the id of CANVAS_ID"))?
            .dyn_into::<web_sys::HtmlCanvasElement>()?;
        let fragment = crate::platform::location_hash();
        self.runner
            .start(
                canvas,
                web_options(crate::platform::query_has("webgpu")),
                Box::new(move |cc| Ok(Box::new(App::new(cc, fragment)))),
            )
            .await
    }

    /// Whether the app has panicked.
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app has panicked.
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    /// `{"scene", "analysis", "simulation", "frame": {"compute_ms", "fps", …}}` as a JSON string.
    pub fn state_json(&self) -> Option<String> {
        self.runner
            .app_mut::<App>()
            .map(|app| crate::test_hook::state_json(&app))
    }

    /// Loads scene-file text. Returns `null` on success or the error message; on error the
    /// current scene is kept.
    pub fn load_scene_json(&self, text: &str) -> JsValue {
        self.update_app(|app| app.load_text(text))
    }

    /// Chooses who draws the heatmap and the isolines: `"gpu"` or `"cpu"` (as the Heatmap
    /// menu does). Returns `null`, or the error for another name. `state_json().frame.renderer`
    /// says which one draws (the CPU where no wgpu device runs the field pass).
    pub fn set_renderer(&self, name: &str) -> JsValue {
        let renderer = match name {
            "gpu" => crate::settings::Renderer::Gpu,
            "cpu" => crate::settings::Renderer::Cpu,
            _ => return JsValue::from_str("renderer: expected \"gpu\" or \"cpu\""),
        };
        self.update_app(|app| {
            let mut settings = app.settings().clone();
            settings.renderer = renderer;
            app.submit(settings)
        })
    }

    /// Shows or hides canvas layer `id` (one of the Layers menu's: `"heatmap"`, `"isolines"`,
    /// `"streamlines"`, …), as the menu's checkbox does. Returns `null`, or the error for an id
    /// the table does not know; `state_json().frame.layers` lists the shown ones.
    pub fn set_layer(&self, id: &str, shown: bool) -> JsValue {
        if crate::canvas::layers::spec(id).is_none() {
            let known: Vec<&str> = crate::canvas::layers::LAYERS.iter().map(|l| l.id).collect();
            return JsValue::from_str(&format!(
                "layer: unknown id {id:?} (expected one of {})",
                known.join(", ")
            ));
        }
        self.update_app(|app| {
            let mut settings = app.settings().clone();
            settings.layers = settings.layers.with(id, shown);
            app.submit(settings)
        })
    }

    /// Shows the plane, the surface or both: `"2d"`, `"3d"` or `"split"` (as the toolbar does).
    /// Returns `null`, or the error for another name; `state_json().frame.view` says which.
    pub fn set_view(&self, name: &str) -> JsValue {
        let Some(mode) = crate::settings::ViewMode::from_name(name) else {
            return JsValue::from_str("view: expected \"2d\", \"3d\" or \"split\"");
        };
        self.update_app(|app| app.submit(crate::command::ViewCommand::SetViewMode(mode)))
    }

    /// Moves the timeline to simulated time `t` (seconds) and pauses, as dragging its slider
    /// does; a scene with moving obstacles is then drawn and analysed at that time
    /// (`state_json().frame.shown_time`). Returns `null` or the error.
    pub fn seek(&self, t: f64) -> JsValue {
        self.update_app(|app| app.submit(crate::command::PlaybackCommand::Seek(t)))
    }

    /// Starts a sweep of the current scene, as the sweep panel's "Run sweep" button does.
    /// Returns `null` or the one-line error; the runs then go a few per frame.
    pub fn start_sweep(&self, path: &str, from: f64, to: f64, count: usize) -> JsValue {
        self.update_app(|app| {
            app.submit(crate::command::JobCommand::StartSweep(
                crate::sweep::SweepSettings {
                    path: path.to_owned(),
                    from,
                    to,
                    count,
                },
            ))
        })
    }

    /// Where world point `(x, y)` (metres) was last drawn, as `[px, py]` in CSS pixels relative
    /// to the page viewport; `null` before the first frame.
    pub fn world_to_screen(&self, x: f64, y: f64) -> JsValue {
        let point = self
            .runner
            .app_mut::<App>()
            .and_then(|app| crate::test_hook::world_to_screen(&app, x, y));
        let Some(point) = point else {
            return JsValue::NULL;
        };
        let [x, y] = self.to_page(point);
        let array = js_sys::Array::new();
        array.push(&JsValue::from_f64(x));
        array.push(&JsValue::from_f64(y));
        array.into()
    }

    /// The centre of the named widget (one of [`crate::anchors::NAMES`]) in CSS pixels relative
    /// to the page viewport, and whether it is in view: `{"x", "y", "visible"}` as JSON, `null` if
    /// it was never drawn. The browser test clicks real widgets there.
    pub fn widget(&self, name: &str) -> Option<String> {
        let ctx = self.runner.app_mut::<App>()?.egui_ctx()?.clone();
        let (rect, visible) = crate::anchors::get(&ctx, name)?;
        let center = rect.center();
        let [x, y] = self.to_page([f64::from(center.x), f64::from(center.y)]);
        Some(serde_json::json!({ "x": x, "y": y, "visible": visible }).to_string())
    }

    /// egui points from the app's top-left to CSS pixels relative to the page viewport.
    fn to_page(&self, [px, py]: [f64; 2]) -> [f64; 2] {
        let (left, top) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id(crate::CANVAS_ID))
            .map(|canvas| {
                let r = canvas.get_bounding_client_rect();
                (r.left(), r.top())
            })
            .unwrap_or((0.0, 0.0));
        let zoom = self
            .runner
            .app_mut::<App>()
            .map_or(1.0, |app| crate::test_hook::zoom_factor(&app));
        [left + px * zoom, top + py * zoom]
    }

    /// Runs `change` on the app and asks for a frame: `null`, or the error's message (also when
    /// the app is not running).
    fn update_app<E: std::fmt::Display>(
        &self,
        change: impl FnOnce(&mut App) -> Result<(), E>,
    ) -> JsValue {
        let Some(mut app) = self.runner.app_mut::<App>() else {
            return JsValue::from_str("the app is not running");
        };
        let result = change(&mut app);
        drop(app);
        self.request_repaint();
        match result {
            Ok(()) => JsValue::NULL,
            Err(error) => JsValue::from_str(&error.to_string()),
        }
    }

    fn request_repaint(&self) {
        if let Some(app) = self.runner.app_mut::<App>() {
            app.request_repaint();
        }
    }
}
