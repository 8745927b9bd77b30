//! The browser entry point: the `WebHandle` that `index.html` creates, starts and assigns to
//! `window.apf`, with the test hook (a contract: keep the method names and shapes).

use wasm_bindgen::prelude::*;

use crate::App;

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
                eframe::WebOptions::default(),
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
        self.runner.app_mut::<App>().map(|mut app| app.state_json())
    }

    /// Loads scene-file text. Returns `null` on success or the error message; on error the
    /// current scene is kept.
    pub fn load_scene_json(&self, text: &str) -> JsValue {
        let Some(mut app) = self.runner.app_mut::<App>() else {
            return JsValue::from_str("the app is not running");
        };
        let result = app.load_text(text);
        drop(app);
        self.request_repaint();
        match result {
            Ok(()) => JsValue::NULL,
            Err(message) => JsValue::from_str(&message),
        }
    }

    /// Where world point `(x, y)` (metres) was last drawn, as `[px, py]` in CSS pixels relative
    /// to the page viewport; `null` before the first frame.
    pub fn world_to_screen(&self, x: f64, y: f64) -> JsValue {
        let point = self
            .runner
            .app_mut::<App>()
            .and_then(|app| app.world_to_screen(x, y));
        let Some([px, py]) = point else {
            return JsValue::NULL;
        };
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
            .map_or(1.0, |app| app.zoom_factor());
        let array = js_sys::Array::new();
        array.push(&JsValue::from_f64(left + px * zoom));
        array.push(&JsValue::from_f64(top + py * zoom));
        array.into()
    }

    fn request_repaint(&self) {
        if let Some(app) = self.runner.app_mut::<App>() {
            app.request_repaint();
        }
    }
}
