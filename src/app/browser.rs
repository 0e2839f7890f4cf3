//! The browser's services for the app (wasm32): files offered as downloads (text, and PNG
//! through a 2D canvas) and the canvas recorded to WebM with a MediaRecorder.

use eframe::wasm_bindgen::{self, JsCast};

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
