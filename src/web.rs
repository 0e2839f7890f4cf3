//! The browser entry point: start the app on the page's canvas, show a readable message in
//! the page if it panics or cannot start, and offer files as downloads.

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

thread_local! {
    /// The running app, for the state hook.
    static RUNNER: std::cell::RefCell<Option<eframe::WebRunner>> =
        const { std::cell::RefCell::new(None) };
    /// A share link pasted into the address of the open page (`hashchange`), for the app's
    /// next frame.
    static PENDING_LINK: std::cell::RefCell<Option<String>> =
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
    match requested_backends() {
        Ok(backends) => {
            if let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) =
                &mut web_options.wgpu_options.wgpu_setup
            {
                setup.instance_descriptor.backends = backends;
            }
        }
        Err(e) => {
            show_error(&e);
            return;
        }
    }
    if requested("bench") {
        run_bench();
    }
    // A link pasted into the address of the open page changes only its fragment: no reload.
    let on_hash = wasm_bindgen::closure::Closure::<dyn FnMut()>::new(|| {
        let hash = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        if hash.contains("run=") {
            PENDING_LINK.with(|p| *p.borrow_mut() = Some(hash));
        }
    });
    if let Some(w) = web_sys::window() {
        w.set_onhashchange(Some(on_hash.as_ref().unchecked_ref()));
    }
    // The page's lifetime.
    on_hash.forget();
    wasm_bindgen_futures::spawn_local(async {
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("the_canvas_id"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            show_error("QMS: the page has no <canvas id=\"the_canvas_id\">");
            return;
        };
        let runner = eframe::WebRunner::new();
        let started = runner
            .start(
                canvas,
                web_options,
                Box::new(|cc| {
                    let mut app = crate::app::QmsApp::new(cc);
                    if requested("compare") {
                        let _ = app
                            .session
                            .set_compare(&crate::control::ControllerKind::ALL);
                    }
                    if requested("robustness") {
                        app.start_robustness();
                    }
                    if requested("identification") {
                        app.start_identification();
                    }
                    // A share link: `#run=...` in the address (a bad one is refused with a
                    // notice; the default scenario stays).
                    let hash = web_sys::window()
                        .and_then(|w| w.location().hash().ok())
                        .unwrap_or_default();
                    if !hash.trim_start_matches('#').is_empty() {
                        let _ = app.open_link(&hash);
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

/// Offer `text` as a file download named `name`.
pub fn download(name: &str, text: &str) -> Result<(), String> {
    let parts = js_sys_array(text);
    let props = web_sys::BlobPropertyBag::new();
    props.set_type("text/plain");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &props)
        .map_err(|e| format!("{e:?}"))?;
    download_blob(name, &blob)
}

fn js_sys_array(text: &str) -> wasm_bindgen::JsValue {
    let arr = eframe::web_sys::js_sys::Array::new();
    arr.push(&wasm_bindgen::JsValue::from_str(text));
    arr.into()
}

/// Offer an RGBA image (`width` x `height`) as a PNG download named `name`, encoded by the
/// browser (a canvas of its size and `toBlob`).
pub fn download_png(name: &str, rgba: &[u8], width: u32, height: u32) -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let canvas = document
        .create_element("canvas")
        .map_err(|e| format!("{e:?}"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| "not a canvas")?;
    canvas.set_width(width);
    canvas.set_height(height);
    let context = canvas
        .get_context("2d")
        .map_err(|e| format!("{e:?}"))?
        .ok_or("no 2d context")?
        .dyn_into::<web_sys::CanvasRenderingContext2d>()
        .map_err(|_| "not a 2d context")?;
    let data = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
        wasm_bindgen::Clamped(rgba),
        width,
        height,
    )
    .map_err(|e| format!("{e:?}"))?;
    context
        .put_image_data(&data, 0.0, 0.0)
        .map_err(|e| format!("{e:?}"))?;
    let name = name.to_owned();
    let done = wasm_bindgen::closure::Closure::once_into_js(move |blob: Option<web_sys::Blob>| {
        if let Some(blob) = blob {
            let _ = download_blob(&name, &blob);
        }
    });
    canvas
        .to_blob(done.unchecked_ref())
        .map_err(|e| format!("{e:?}"))
}

fn download_blob(name: &str, blob: &web_sys::Blob) -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let url = web_sys::Url::create_object_url_with_blob(blob).map_err(|e| format!("{e:?}"))?;
    let a = document
        .create_element("a")
        .map_err(|e| format!("{e:?}"))?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "not an anchor")?;
    a.set_href(&url);
    a.set_download(name.rsplit('/').next().unwrap_or(name));
    a.click();
    // The download has its own reference to the blob by now; the URL can go once it started.
    let revoke = wasm_bindgen::closure::Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = web_sys::window() {
        let _ =
            w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
}

/// The page's canvas recorded as WebM by the browser's MediaRecorder; downloaded as
/// `qms-video.webm` when stopped.
pub struct VideoRecorder {
    recorder: web_sys::MediaRecorder,
    /// Set once the file was offered: what was downloaded.
    done: std::rc::Rc<std::cell::RefCell<Option<String>>>,
    _on_data: wasm_bindgen::closure::Closure<dyn FnMut(web_sys::BlobEvent)>,
    _on_stop: wasm_bindgen::closure::Closure<dyn FnMut()>,
}

impl std::fmt::Debug for VideoRecorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VideoRecorder")
            .field("state", &self.recorder.state())
            .finish()
    }
}

impl VideoRecorder {
    /// Start recording the canvas at `fps` frames per second.
    pub fn start(fps: f64) -> Result<VideoRecorder, String> {
        use wasm_bindgen::closure::Closure;
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("the_canvas_id"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
            .ok_or("the page has no canvas")?;
        let stream = canvas
            .capture_stream_with_frame_request_rate(fps)
            .map_err(|e| format!("this browser cannot capture the canvas: {e:?}"))?;
        let mime = [
            "video/webm;codecs=vp9",
            "video/webm;codecs=vp8",
            "video/webm",
        ]
        .into_iter()
        .find(|m| web_sys::MediaRecorder::is_type_supported(m))
        .ok_or("this browser records no WebM")?;
        let options = web_sys::MediaRecorderOptions::new();
        options.set_mime_type(mime);
        let recorder = web_sys::MediaRecorder::new_with_media_stream_and_media_recorder_options(
            &stream, &options,
        )
        .map_err(|e| format!("MediaRecorder: {e:?}"))?;
        let chunks: std::rc::Rc<std::cell::RefCell<Vec<web_sys::Blob>>> = Default::default();
        let done: std::rc::Rc<std::cell::RefCell<Option<String>>> = Default::default();
        let into = chunks.clone();
        let on_data =
            Closure::<dyn FnMut(web_sys::BlobEvent)>::new(move |e: web_sys::BlobEvent| {
                if let Some(b) = e.data()
                    && b.size() > 0.0
                {
                    into.borrow_mut().push(b);
                }
            });
        let (from, said) = (chunks, done.clone());
        let on_stop = Closure::<dyn FnMut()>::new(move || {
            let parts = eframe::web_sys::js_sys::Array::new();
            for b in from.borrow().iter() {
                parts.push(b);
            }
            let props = web_sys::BlobPropertyBag::new();
            props.set_type("video/webm");
            let result = web_sys::Blob::new_with_blob_sequence_and_options(&parts, &props)
                .map_err(|e| format!("{e:?}"))
                .and_then(|blob| {
                    download_blob("qms-video.webm", &blob)?;
                    Ok(blob.size())
                });
            *said.borrow_mut() = Some(match result {
                Ok(bytes) => format!("downloaded qms-video.webm ({bytes} bytes)"),
                Err(e) => format!("video: {e}"),
            });
        });
        recorder.set_ondataavailable(Some(on_data.as_ref().unchecked_ref()));
        recorder.set_onstop(Some(on_stop.as_ref().unchecked_ref()));
        recorder
            .start_with_time_slice(250)
            .map_err(|e| format!("MediaRecorder.start: {e:?}"))?;
        Ok(VideoRecorder {
            recorder,
            done,
            _on_data: on_data,
            _on_stop: on_stop,
        })
    }

    /// Whether it records.
    pub fn recording(&self) -> bool {
        self.recorder.state() == web_sys::RecordingState::Recording
    }

    /// Stop; the file is offered when the browser has the last data.
    pub fn stop(&self) {
        let _ = self.recorder.stop();
    }

    /// What was downloaded, once it was.
    pub fn finished(&self) -> Option<String> {
        self.done.borrow().clone()
    }
}

/// A link pasted into the open page's address since the last call.
pub fn take_pending_link() -> Option<String> {
    PENDING_LINK.with(|p| p.borrow_mut().take())
}
