//! The app from the command line: `qms` without a subcommand opens the native window (feature
//! `app`), with `--compare`, `--robustness`, `--identification`, a link or a recording, or
//! takes one screenshot and exits.

use std::path::PathBuf;
use std::process::ExitCode;

/// What the app opens with (the app's flags).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(not(feature = "app"), allow(dead_code))]
pub(super) struct StartWith {
    pub(super) compare: bool,
    pub(super) robustness: bool,
    pub(super) identification: bool,
}

/// Open the native app (feature `app`), optionally to take one screenshot and exit.
#[cfg(feature = "app")]
pub(super) fn run_app(
    screenshot: Option<(PathBuf, u64)>,
    start: StartWith,
    open: Option<crate::timeline::recording::Recording>,
) -> ExitCode {
    let options = eframe::NativeOptions {
        depth_buffer: 24,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("QMS: quadrotor manipulation system")
            .with_inner_size([1400.0, 900.0]),
        ..Default::default()
    };
    let capture = screenshot.map(|(path, frames)| crate::app::capture::Capture::new(path, frames));
    let result = capture.as_ref().map(|c| c.result.clone());
    let started = eframe::run_native(
        "QMS",
        options,
        Box::new(move |cc| {
            let mut app = crate::app::QmsApp::new(cc);
            app.capture = capture;
            if start.compare {
                let _ = app
                    .session
                    .set_compare(&crate::control::ControllerKind::all());
            }
            if start.robustness {
                app.start_robustness();
            }
            if start.identification {
                app.start_identification();
            }
            if let Some(recording) = &open
                && let Err(e) = app.open_recording(recording, "the recorded run")
            {
                app.share.notice = Some(format!("The recording was not opened: {e}"));
            }
            Ok(Box::new(app))
        }),
    );
    if let Err(e) = started {
        eprintln!("qms: the app could not start: {e}");
        return ExitCode::from(2);
    }
    let Some(result) = result else {
        return ExitCode::SUCCESS;
    };
    let outcome = result.lock().unwrap_or_else(|e| e.into_inner()).take();
    match outcome {
        Some(Ok(what)) => {
            println!("{what}");
            ExitCode::SUCCESS
        }
        Some(Err(e)) => {
            eprintln!("qms: screenshot failed: {e}");
            ExitCode::FAILURE
        }
        None => {
            eprintln!("qms: the window closed before the screenshot was taken");
            ExitCode::FAILURE
        }
    }
}

/// Without the app feature there is nothing to open.
#[cfg(not(feature = "app"))]
pub(super) fn run_app(
    _screenshot: Option<(PathBuf, u64)>,
    _start: StartWith,
    _open: Option<crate::timeline::recording::Recording>,
) -> ExitCode {
    eprintln!("qms: built without the `app` feature; give a subcommand (see `qms --help`)");
    ExitCode::from(2)
}
