//! The browser entry point: start the app on the page's canvas (the backend and the app's
//! flags from the address, `?bench`, a `#run=` link at start and on `hashchange` handed to the
//! app's inbox), the state hook `window.qms.state()`, and a readable message in the page if
//! it panics or cannot start. It uses the app; the app knows nothing of it (the browser's
//! services, downloads and video, are the app's own: `app::browser`).

use eframe::wasm_bindgen::{self, JsCast};
use std::fmt::Write as _;

fn show_error(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(el) = document.get_element_by_id("qms_error") {
        el.set_text_content(Some(message));
        let _ = el.set_attribute("style", "display: block");
    }
    web_sys::console::error_1(&message.into());
}

/// The page address's fragment when it may hold a share link (`#run=` in it), or its refusal
/// by length alone: JavaScript gives the length without the text being copied into the wasm
/// memory, which never shrinks, and a refused fragment is taken out of the address (eframe
/// copies the address into its frame information at start and on every `hashchange`), so a
/// link too long costs the page nothing and nothing of it stays. `None`: no fragment, or
/// (`only_links`) one without `run=`.
fn address_link(only_links: bool) -> Option<Result<String, crate::timeline::link::LinkError>> {
    let location = web_sys::window()?.location();
    let hash: js_sys::JsString = js_sys::Reflect::get(&location, &"hash".into())
        .ok()?
        .dyn_into()
        .ok()?;
    let units = hash.length() as usize;
    if units <= 1 || (only_links && !hash.includes("run=", 0)) {
        return None;
    }
    if let Err(e) = crate::timeline::link::check_address_length(units) {
        // The address without its fragment (no `hashchange`, no reload).
        let path = location.pathname().unwrap_or_default() + &location.search().unwrap_or_default();
        if let Ok(history) = web_sys::window()?.history() {
            let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&path));
        }
        return Some(Err(e));
    }
    Some(Ok(String::from(hash)))
}

thread_local! {
    /// The running app, for the state hook.
    static RUNNER: std::cell::RefCell<Option<eframe::WebRunner>> =
        const { std::cell::RefCell::new(None) };
    /// `?bench`'s result, for the state hook.
    static BENCH: std::cell::RefCell<Option<serde_json::Value>> =
        const { std::cell::RefCell::new(None) };
}

/// Timed runs of `?bench` (after one untimed warm-up run).
const BENCH_RUNS: usize = 5;

/// `?bench`: the 100 s paper scenario with RIC, metrics computed online (the run `qms bench`
/// times natively and `e2e/wasm-bench.mjs` in Node), timed with the page's
/// `performance.now()` before the app starts; the result goes into the page and the state
/// hook (`bench`).
fn run_bench() {
    let Some(performance) = web_sys::window().and_then(|w| w.performance()) else {
        show_error("QMS: ?bench needs window.performance");
        return;
    };
    let sc = crate::scenario::Scenario::paper();
    let r = crate::run::bench::bench(
        &sc,
        "paper",
        crate::control::ControllerKind::Ric,
        BENCH_RUNS,
        || performance.now(),
    );
    let text = format!(
        "bench: the 100 s paper scenario with RIC in wasm32 ({} plant steps, metrics online): median {:.1} ms, min {:.1} ms over {BENCH_RUNS} runs",
        r.plant_steps_per_run, r.median_ms, r.min_ms
    );
    if let Some(el) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("qms_bench"))
    {
        el.set_text_content(Some(&text));
        let _ = el.set_attribute("style", "display: block");
    }
    web_sys::console::log_1(&text.clone().into());
    let mut report = serde_json::to_value(&r).unwrap_or_default();
    report["text"] = text.into();
    BENCH.with(|b| *b.borrow_mut() = Some(report));
}

/// The read-only state hook (`window.qms.state()` in `index.html` parses it): the app's
/// state as JSON text (see `app::hook`), or `null` before the app has started or while it
/// is drawing a frame.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn qms_state() -> String {
    RUNNER.with(|r| {
        r.borrow()
            .as_ref()
            .and_then(|runner| runner.app_mut::<crate::app::QmsApp>())
            .map_or_else(
                || "null".to_owned(),
                |app| {
                    let mut state = app.state_json();
                    state["bench"] = BENCH.with(|b| b.borrow().clone()).unwrap_or_default();
                    // The wasm memory's size, bytes (it grows and never shrinks).
                    state["wasm_memory_bytes"] = wasm_bindgen::memory()
                        .dyn_into::<js_sys::WebAssembly::Memory>()
                        .map(|m| {
                            m.buffer()
                                .unchecked_into::<js_sys::ArrayBuffer>()
                                .byte_length()
                        })
                        .unwrap_or(0)
                        .into();
                    state.to_string()
                },
            )
    })
}

/// The GPU backends to try: `?backend=webgpu` or `?backend=gl` in the page's address forces
/// one (the browser tests run both); otherwise WebGPU where the browser offers it, else
/// WebGL2.
fn requested_backends() -> Result<eframe::wgpu::Backends, String> {
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    let value = search
        .trim_start_matches('?')
        .split('&')
        .find_map(|kv| kv.strip_prefix("backend="));
    match value {
        None | Some("") => Ok(eframe::wgpu::Backends::BROWSER_WEBGPU | eframe::wgpu::Backends::GL),
        Some("webgpu") => Ok(eframe::wgpu::Backends::BROWSER_WEBGPU),
        Some("gl") | Some("webgl2") => Ok(eframe::wgpu::Backends::GL),
        Some(other) => Err(format!(
            "QMS: unknown backend={other} in the address (allowed: webgpu, gl)"
        )),
    }
}

/// What the page lacks to draw with `backends`, or `None` when it has one of them: a WebGL2
/// context (tried on a canvas of its own) or a WebGPU adapter (`navigator.gpu.requestAdapter()`
/// answering one). Asked before the app starts, so a browser without either gets a page that
/// says so instead of wgpu's error.
async fn missing_graphics(backends: eframe::wgpu::Backends) -> Option<String> {
    use eframe::wgpu::Backends;
    let window = web_sys::window()?;
    let webgl2 = || {
        window
            .document()
            .and_then(|d| d.create_element("canvas").ok())
            .and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
            .and_then(|c| c.get_context("webgl2").ok().flatten())
            .is_some()
    };
    if backends.contains(Backends::GL) && webgl2() {
        return None;
    }
    if backends.contains(Backends::BROWSER_WEBGPU) && webgpu_adapter(&window).await {
        return None;
    }
    Some(
        if backends == Backends::GL {
            "This browser offers no WebGL2, which the address asks for (?backend=gl): remove \
             ?backend=gl to let QMS use WebGPU where the browser has it."
        } else if backends == Backends::BROWSER_WEBGPU {
            "This browser offers no WebGPU adapter, which the address asks for (?backend=webgpu): \
             remove ?backend=webgpu to let QMS use WebGL2."
        } else {
            "This browser offers neither WebGPU nor WebGL2, and QMS draws its 3D view and its \
             panels with one of them."
        }
        .to_string(),
    )
}

/// Whether `navigator.gpu.requestAdapter()` gives an adapter.
async fn webgpu_adapter(window: &web_sys::Window) -> bool {
    use js_sys::Reflect;
    let Ok(navigator) = Reflect::get(window, &"navigator".into()) else {
        return false;
    };
    let gpu = match Reflect::get(&navigator, &"gpu".into()) {
        Ok(gpu) if !gpu.is_undefined() && !gpu.is_null() => gpu,
        _ => return false,
    };
    let Some(request) = Reflect::get(&gpu, &"requestAdapter".into())
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
    else {
        return false;
    };
    let Some(promise) = request
        .call0(&gpu)
        .ok()
        .and_then(|p| p.dyn_into::<js_sys::Promise>().ok())
    else {
        return false;
    };
    wasm_bindgen_futures::JsFuture::from(promise)
        .await
        .is_ok_and(|adapter| !adapter.is_null() && !adapter.is_undefined())
}

/// The page's own explanation (`#qms_nogpu` in index.html: what to try, the user guide),
/// with what is missing, instead of the canvas.
fn show_no_graphics(missing: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    for id in ["qms_loading", "the_canvas_id"] {
        if let Some(el) = document.get_element_by_id(id) {
            el.remove();
        }
    }
    if let Some(el) = document.get_element_by_id("qms_nogpu_missing") {
        el.set_text_content(Some(missing));
    }
    if let Some(el) = document.get_element_by_id("qms_nogpu") {
        let _ = el.set_attribute("style", "display: block");
    }
    web_sys::console::error_1(&format!("QMS: {missing}").into());
}

/// Whether the address asks for `flag` (`?flag`, `?flag=1`, `?flag=true`): `compare` (compare
/// mode), `robustness` (the Robustness window with its default sweep running),
/// `identification` (the Identification window, its default experiment fitted), `bench` (the
/// core's speed, before the app starts).
fn requested(flag: &str) -> bool {
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    search
        .trim_start_matches('?')
        .split('&')
        .any(|kv| kv == flag || kv == format!("{flag}=1") || kv == format!("{flag}=true"))
}

/// Start the app on `<canvas id="the_canvas_id">` with the user's own controllers registered
/// first (compare mode, links and the scoreboard know them by name); one that cannot be
/// registered is shown as the page's error.
pub fn start_with(controllers: impl IntoIterator<Item = crate::control::CustomController>) {
    for c in controllers {
        if let Err(e) = crate::control::register(c) {
            show_error(&format!("QMS could not register a controller: {e}"));
            return;
        }
    }
    start();
}

/// Start the app on `<canvas id="the_canvas_id">`.
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let mut msg = String::from("QMS stopped with an internal error (please report it):\n");
        let _ = write!(msg, "{info}");
        show_error(&msg);
    }));
    let mut web_options = eframe::WebOptions {
        depth_buffer: 24,
        ..Default::default()
    };
    let backends = match requested_backends() {
        Ok(backends) => backends,
        Err(e) => {
            show_error(&e);
            return;
        }
    };
    if let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) = &mut web_options.wgpu_options.wgpu_setup
    {
        setup.instance_descriptor.backends = backends;
    }
    if requested("bench") {
        run_bench();
    }
    // A link pasted into the address of the open page changes only its fragment: no reload.
    // It goes into the app's inbox, which the app reads at its next frame.
    let links = crate::app::LinkInbox::default();
    let inbox = links.clone();
    let on_hash = wasm_bindgen::closure::Closure::<dyn FnMut()>::new(move || {
        if let Some(link) = address_link(true) {
            *inbox.borrow_mut() = Some(link);
        }
    });
    if let Some(w) = web_sys::window() {
        w.set_onhashchange(Some(on_hash.as_ref().unchecked_ref()));
    }
    // The page's lifetime.
    on_hash.forget();
    wasm_bindgen_futures::spawn_local(async move {
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("the_canvas_id"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            show_error("QMS: the page has no <canvas id=\"the_canvas_id\">");
            return;
        };
        if let Some(missing) = missing_graphics(backends).await {
            show_no_graphics(&missing);
            return;
        }
        // Before eframe reads the address.
        let start_link = address_link(false);
        let runner = eframe::WebRunner::new();
        let started = runner
            .start(
                canvas,
                web_options,
                Box::new(move |cc| {
                    let mut app = crate::app::QmsApp::new(cc);
                    app.pasted_links = links;
                    if requested("compare") {
                        let _ = app
                            .session
                            .set_compare(&crate::control::ControllerKind::all());
                    }
                    if requested("robustness") {
                        app.start_robustness();
                    }
                    if requested("identification") {
                        app.start_identification();
                    }
                    // A share link: `#run=...` in the address (a bad one is refused with a
                    // notice; the default scenario stays).
                    match start_link {
                        Some(Ok(link)) => {
                            let _ = app.open_link(&link);
                        }
                        Some(Err(e)) => app.refuse_link(&e.to_string()),
                        None => {}
                    }
                    Ok(Box::new(app))
                }),
            )
            .await;
        if started.is_ok() {
            RUNNER.with(|r| *r.borrow_mut() = Some(runner));
        }
        if let Some(loading) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("qms_loading"))
        {
            loading.remove();
        }
        if let Err(e) = started {
            show_error(&format!("QMS could not start: {e:?}"));
        }
    });
}
