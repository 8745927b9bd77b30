//! What differs between the browser and a native window: downloads, uploads, the URL fragment.
//! What arrives asynchronously (an uploaded file, a changed `#scene=` fragment, a figure the
//! browser rasterised) is put in an [`Inbox`] that the app polls each frame.

use std::cell::RefCell;
use std::rc::Rc;

/// What arrives from outside the frame loop (only the browser delivers any).
#[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Delivery {
    /// The content of an uploaded scene file.
    Upload(Vec<u8>),
    /// A new URL fragment (with its `#`).
    Fragment(String),
    /// A file the browser made and downloaded (a figure rasterised on its canvas): its name
    /// and size in bytes.
    Exported {
        /// The file's name.
        name: String,
        /// Its size in bytes.
        bytes: usize,
    },
    /// Why a file the browser was making could not be downloaded.
    ExportFailed(String),
}

/// A slot that browser callbacks fill and the app drains.
pub type Inbox = Rc<RefCell<Vec<Delivery>>>;

#[cfg(target_arch = "wasm32")]
mod imp {
    use std::rc::Rc;

    use super::{Delivery, Inbox};
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::closure::Closure;

    /// The page's URL fragment, with its `#`.
    pub fn location_hash() -> Option<String> {
        web_sys::window()?.location().hash().ok()
    }

    /// Whether the page's query string (`?a&b=c`) has the key `key`.
    pub fn query_has(key: &str) -> bool {
        web_sys::window()
            .and_then(|w| w.location().search().ok())
            .is_some_and(|search| {
                search
                    .trim_start_matches('?')
                    .split('&')
                    .any(|part| part.split('=').next() == Some(key))
            })
    }

    /// The page's URL without its fragment, to build share links on.
    pub fn base_url() -> String {
        web_sys::window()
            .and_then(|w| w.location().href().ok())
            .map(|href| href.split('#').next().unwrap_or_default().to_owned())
            .unwrap_or_default()
    }

    /// Puts `fragment` in the address bar without reloading.
    pub fn set_hash(fragment: &str) {
        if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
            let _ =
                history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(fragment));
        }
    }

    /// Offers `bytes` as a file download called `name`, of MIME type `mime`. The object URL is
    /// revoked a minute later, once the browser has surely read it.
    pub fn download(
        _dir: Option<&std::path::Path>,
        name: &str,
        mime: &str,
        bytes: &[u8],
    ) -> Result<(), String> {
        download_blob(name, &blob_of(name, mime, bytes)?)
    }

    /// A blob of `bytes` of type `mime`, for the file `name` (named in the error).
    fn blob_of(name: &str, mime: &str, bytes: &[u8]) -> Result<web_sys::Blob, String> {
        let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
        let options = web_sys::BlobPropertyBag::new();
        options.set_type(mime);
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
            .map_err(|_| format!("the browser could not hold {name} in memory"))
    }

    /// Offers `blob` as a file download called `name`.
    fn download_blob(name: &str, blob: &web_sys::Blob) -> Result<(), String> {
        let fail = |_| format!("the browser refused the download of {name}");
        let window = web_sys::window().ok_or("no window")?;
        let document = window.document().ok_or("no document")?;
        let url = web_sys::Url::create_object_url_with_blob(blob).map_err(fail)?;
        let anchor: web_sys::HtmlAnchorElement = document
            .create_element("a")
            .map_err(fail)?
            .dyn_into()
            .map_err(|_| "no anchor element".to_owned())?;
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.click();
        let revoke = Closure::once_into_js(move || {
            let _ = web_sys::Url::revoke_object_url(&url);
        });
        let _ = window
            .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 60_000);
        Ok(())
    }

    /// Rasterises `svg` on a canvas of the browser (its `<img>` decoder, then `toBlob`) and
    /// downloads the PNG as `name`, at the SVG's own pixel size. It finishes after this call
    /// returns: the download, or why it failed, lands in `inbox` and `repaint` is asked to draw
    /// the next frame.
    pub fn download_svg_as_png(
        name: String,
        svg: &str,
        inbox: &Inbox,
        repaint: Option<egui::Context>,
    ) -> Result<(), String> {
        let fail = |_| format!("the browser could not draw {name}");
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("no document")?;
        let blob = blob_of(&name, "image/svg+xml", svg.as_bytes())?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
        let image = web_sys::HtmlImageElement::new().map_err(fail)?;
        let canvas: web_sys::HtmlCanvasElement = document
            .create_element("canvas")
            .map_err(fail)?
            .dyn_into()
            .map_err(|_| "no canvas element".to_owned())?;
        // One report per export, whichever callback makes it.
        let report = {
            let (inbox, url) = (inbox.clone(), url.clone());
            Rc::new(move |delivery: Delivery| {
                let _ = web_sys::Url::revoke_object_url(&url);
                inbox.borrow_mut().push(delivery);
                if let Some(ctx) = &repaint {
                    ctx.request_repaint();
                }
            })
        };
        let on_error = {
            let (report, name) = (report.clone(), name.clone());
            Closure::once_into_js(move || {
                report(Delivery::ExportFailed(format!(
                    "the browser could not decode the figure {name}"
                )));
            })
        };
        let on_load = {
            let image = image.clone();
            Closure::once_into_js(move || {
                if let Err(why) = draw_and_download(&image, canvas, name, report.clone()) {
                    report(Delivery::ExportFailed(why));
                }
            })
        };
        image.set_onerror(Some(on_error.unchecked_ref()));
        image.set_onload(Some(on_load.unchecked_ref()));
        image.set_src(&url);
        Ok(())
    }

    /// Draws the loaded `image` on `canvas` at its natural size and downloads the canvas as
    /// the PNG `name`, reporting the download through `report`.
    fn draw_and_download(
        image: &web_sys::HtmlImageElement,
        canvas: web_sys::HtmlCanvasElement,
        name: String,
        report: Rc<dyn Fn(Delivery)>,
    ) -> Result<(), String> {
        let cannot_draw = format!("the browser could not draw {name}");
        let (width, height) = (image.natural_width(), image.natural_height());
        if width == 0 || height == 0 {
            return Err(format!("the figure {name} has no size"));
        }
        canvas.set_width(width);
        canvas.set_height(height);
        let context: web_sys::CanvasRenderingContext2d = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|context| context.dyn_into().ok())
            .ok_or("the browser has no 2D canvas")?;
        context
            .draw_image_with_html_image_element(image, 0.0, 0.0)
            .map_err(|_| cannot_draw.clone())?;
        let on_blob = Closure::once_into_js(move |blob: wasm_bindgen::JsValue| {
            let delivery = match blob.dyn_into::<web_sys::Blob>() {
                Err(_) => Delivery::ExportFailed(format!("the browser could not encode {name}")),
                Ok(blob) => match download_blob(&name, &blob) {
                    Ok(()) => Delivery::Exported {
                        bytes: blob.size() as usize,
                        name,
                    },
                    Err(why) => Delivery::ExportFailed(why),
                },
            };
            report(delivery);
        });
        canvas
            .to_blob_with_type(on_blob.unchecked_ref(), "image/png")
            .map_err(|_| cannot_draw)
    }

    /// Opens the browser's file picker; the chosen file's bytes land in `inbox`.
    pub fn upload(inbox: &Inbox, ctx: &egui::Context) -> Result<(), String> {
        let fail = |_| "the browser refused the file picker".to_owned();
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("no document")?;
        let input: web_sys::HtmlInputElement = document
            .create_element("input")
            .map_err(fail)?
            .dyn_into()
            .map_err(|_| "no input element".to_owned())?;
        input.set_type("file");
        input.set_accept(".json,application/json");
        let inbox = inbox.clone();
        let ctx = ctx.clone();
        let picker = input.clone();
        let on_change = Closure::<dyn FnMut()>::new(move || {
            let Some(file) = picker.files().and_then(|files| files.get(0)) else {
                return;
            };
            let inbox = inbox.clone();
            let ctx = ctx.clone();
            wasm_bindgen_futures::spawn_local(async move {
                // The bytes, so that the scene's own reader says what is wrong with a file that is
                // not UTF-8 (the browser's text() would replace the bad bytes).
                let bytes = wasm_bindgen_futures::JsFuture::from(file.array_buffer())
                    .await
                    .map(|buffer| js_sys::Uint8Array::new(&buffer).to_vec())
                    .unwrap_or_default();
                inbox.borrow_mut().push(Delivery::Upload(bytes));
                ctx.request_repaint();
            });
        });
        input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
        on_change.forget();
        input.click();
        Ok(())
    }

    /// Delivers every `hashchange` of the page into `inbox`.
    pub fn watch_hash(inbox: &Inbox, ctx: &egui::Context) {
        let Some(window) = web_sys::window() else {
            return;
        };
        let inbox = inbox.clone();
        let ctx = ctx.clone();
        let on_hash = Closure::<dyn FnMut()>::new(move || {
            if let Some(hash) = location_hash() {
                inbox.borrow_mut().push(Delivery::Fragment(hash));
                ctx.request_repaint();
            }
        });
        let _ =
            window.add_event_listener_with_callback("hashchange", on_hash.as_ref().unchecked_ref());
        on_hash.forget();
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    use super::Inbox;

    /// Share links made natively point at the local server of `cargo xtask serve`.
    pub fn base_url() -> String {
        "http://127.0.0.1:8080/".to_owned()
    }

    /// No address bar natively.
    pub fn set_hash(_fragment: &str) {}

    /// Natively the export is written to a file called `name` in `dir` (the working directory
    /// when `None`).
    pub fn download(
        dir: Option<&std::path::Path>,
        name: &str,
        _mime: &str,
        bytes: &[u8],
    ) -> Result<(), String> {
        let path = dir.map_or_else(|| std::path::PathBuf::from(name), |d| d.join(name));
        std::fs::write(&path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// Natively there is no picker: the app opens its paste window instead.
    pub fn upload(_inbox: &Inbox, _ctx: &egui::Context) -> Result<(), String> {
        Err("paste the scene JSON into the paste window".to_owned())
    }

    /// No URL natively.
    pub fn watch_hash(_inbox: &Inbox, _ctx: &egui::Context) {}
}

pub use imp::{base_url, download, set_hash, upload, watch_hash};
#[cfg(target_arch = "wasm32")]
pub use imp::{download_svg_as_png, location_hash, query_has};
