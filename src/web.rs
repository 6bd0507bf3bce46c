//! The browser entry point.
//!
//! `index.html` loads the wasm-bindgen `--target web` module, calls its `init()`, then
//! [`start`] with the id of its canvas. [`start`]:
//!
//! - installs a panic hook that writes the panic message into the page (element
//!   [`MESSAGE_ELEMENT_ID`]) instead of leaving a frozen or blank canvas;
//! - reads `window.location.hash` and decodes it with [`link_from_fragment`] (the scenario and the lesson it was made in). A fragment
//!   that does not hold a valid scenario never stops the app: it opens the default scenario and
//!   says why in [`Startup::notice`];
//! - runs [`RinsApp`] with [`eframe::WebRunner`] on wgpu, WebGPU where the browser has it and
//!   WebGL2 otherwise.
//!
//! Errors before the first frame (no canvas, no WebGPU adapter nor WebGL2 context, ...) reject
//! the promise `start` returns; `index.html` shows them.

use crate::gui::{RinsApp, Startup};
use crate::share::link_from_fragment;
use eframe::{egui, egui_wgpu, wgpu};
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// The id of the page element that receives fatal messages (a panic).
pub const MESSAGE_ELEMENT_ID: &str = "rins-message";
/// The id of the page's loading indicator, hidden when a fatal message shows.
pub const LOADING_ELEMENT_ID: &str = "rins-loading";

thread_local! {
    /// The running app, kept so that [`stop`] can shut it down.
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
}

/// Starts the app on the `<canvas id=canvas_id>` of the page.
///
/// # Errors
/// No such canvas, no usable graphics (neither WebGPU nor WebGL2), or the app failed to start.
#[wasm_bindgen]
pub async fn start(canvas_id: String) -> Result<(), JsValue> {
    install_panic_hook();
    // Logs go to the browser console; eframe's info-level chatter is kept out.
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);

    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| JsValue::from_str("rins-explorer: no document to run in"))?;
    let canvas = document
        .get_element_by_id(&canvas_id)
        .ok_or_else(|| JsValue::from_str(&format!("rins-explorer: no element #{canvas_id}")))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| JsValue::from_str(&format!("rins-explorer: #{canvas_id} is not a canvas")))?;

    let startup = startup_from_fragment(&location_hash());
    crate::gui::finger_clock::install(&canvas)?;

    let runner = eframe::WebRunner::new();
    runner
        .start(
            canvas,
            web_options(),
            Box::new(move |cc| Ok(Box::new(RinsApp::new(cc, startup)))),
        )
        .await
        .map_err(|e| {
            JsValue::from_str(&format!(
                "rins-explorer could not start: {}",
                js_error_text(&e)
            ))
        })?;
    RUNNER.with(|r| r.replace(Some(runner)));
    Ok(())
}

/// What the running app is computing, as JSON ([`crate::gui::AppStatus`]; `null` before the app
/// has started): the browser test times a slow run and the design views with it.
#[wasm_bindgen]
pub fn status() -> String {
    RUNNER.with(|r| {
        let runner = r.borrow();
        let status = runner
            .as_ref()
            .and_then(|runner| runner.app_mut::<RinsApp>())
            .map(|app| app.status());
        serde_json::to_string(&status).unwrap_or_else(|_| "null".to_owned())
    })
}

/// Stops the app started by [`start`] (if any) and releases its canvas.
#[wasm_bindgen]
pub fn stop() {
    if let Some(runner) = RUNNER.with(|r| r.take()) {
        runner.destroy();
    }
}

/// What the app starts with, from the page's URL fragment (with or without its `#`).
///
/// Never fails: a fragment that holds no valid scenario gives the default scenario and a
/// notice saying why.
pub fn startup_from_fragment(fragment: &str) -> Startup {
    match link_from_fragment(fragment) {
        Ok(Some(link)) => Startup {
            scenario: Some(link.scenario),
            lesson: link.lesson,
            notice: None,
        },
        Ok(None) => Startup::default(),
        Err(e) => {
            let why = e.to_string();
            Startup {
                notice: Some(format!(
                    "{}. The default scenario is open instead.",
                    why.trim_end_matches('.')
                )),
                ..Startup::default()
            }
        }
    }
}

/// The fragment of the page's URL, `#...` or empty. Percent-escapes (`%3D` for `=`, as some
/// mailers write) are decoded; what does not decode is passed on as it is.
fn location_hash() -> String {
    let raw = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    js_sys::decode_uri_component(&raw)
        .ok()
        .and_then(|s| s.as_string())
        .unwrap_or(raw)
}

/// eframe's options: wgpu on WebGPU where the browser has an adapter, else WebGL2.
fn web_options() -> eframe::WebOptions {
    let mut options = eframe::WebOptions::default();
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    // wgpu probes WebGPU first (it needs an adapter, not just `navigator.gpu`) and drops it
    // for WebGL2 when there is none.
    setup.instance_descriptor.backends = wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL;
    options.wgpu_options.wgpu_setup = setup.into();
    // eframe listens to `touchmove` on the document, which browsers make passive: its
    // `preventDefault` there only logged "Unable to preventDefault inside passive event
    // listener" on every move of a finger. The page's `touch-action: none` (index.html)
    // already keeps the browser from scrolling or zooming it.
    options.should_prevent_default =
        Box::new(|event| !matches!(event, egui::Event::PointerMoved(_)));
    options
}

/// Installs a panic hook (chained before eframe's, which logs to the console) that shows the
/// panic in the page.
fn install_panic_hook() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            show_message(&format!(
                "rins-explorer stopped on an internal error. Reload the page to start again \
                 (a link with #s=... reopens its scenario).\n\n{info}"
            ));
            previous(info);
        }));
    });
}

/// Puts `text` in the page's message element and shows it. Must not panic: it runs in the
/// panic hook.
fn show_message(text: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(loading) = document.get_element_by_id(LOADING_ELEMENT_ID) {
        let _ = loading.set_attribute("hidden", "");
    }
    if let Some(el) = document.get_element_by_id(MESSAGE_ELEMENT_ID) {
        el.set_text_content(Some(text));
        let _ = el.remove_attribute("hidden");
    } else if let Some(body) = document.body() {
        // A page without the element still gets the message.
        if let Ok(el) = document.create_element("pre") {
            el.set_id(MESSAGE_ELEMENT_ID);
            el.set_text_content(Some(text));
            let _ = body.append_child(&el);
        }
    }
}

/// A JS error (or any value) as text.
fn js_error_text(value: &JsValue) -> String {
    if let Some(error) = value.dyn_ref::<js_sys::Error>() {
        return String::from(error.message());
    }
    value.as_string().unwrap_or_else(|| format!("{value:?}"))
}
