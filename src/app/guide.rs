//! The first-run guide and the help: what the vehicle is, the few things to try first (each
//! with a button that does it), and the keyboard and pointer shortcuts. Shown at the first
//! start; closing it is remembered ([`super::settings`]); the "?" button of the status line
//! (or F1) opens it again.

use super::*;

/// The shortcuts: keys or gestures, what they do.
pub const SHORTCUTS: [(&str, &str); 12] = [
    ("drag", "orbit the camera (one finger on a touch screen)"),
    ("right-drag / two fingers", "pan"),
    ("wheel / pinch", "zoom"),
    (
        "drag the green marker",
        "move the end effector's target; it flies there when let go",
    ),
    (
        "Shift + drag the marker",
        "move the target vertically (touch: the height slider)",
    ),
    (
        "Ctrl + drag the vehicle",
        "push it by hand (a spring to the pointer)",
    ),
    ("P", "pick the payload when the gripper is near it"),
    ("L", "place the payload"),
    ("Space", "pause / play"),
    ("F", "frame the vehicle and the payload"),
    ("F1 or ?", "this guide"),
    ("Esc", "close the guide or the open drawer"),
];

/// The user guide, beside the app on the site `scripts/site.sh` builds (the app at the root,
/// the guide under `guide/`): relative to the page, so a fork's copy links to its own guide.
pub const USER_GUIDE_URL: &str = "guide/index.html";

impl QmsApp {
    /// Open the guide again.
    pub fn open_guide(&mut self) {
        self.guide_open = true;
    }

    /// Close the guide and remember it (it is not shown at the next start).
    pub fn dismiss_guide(&mut self) {
        self.guide_open = false;
        if !self.settings.guide_dismissed {
            self.settings.guide_dismissed = true;
            if let Some(store) = &self.settings_store
                && let Err(e) = store.save(&self.settings)
            {
                self.session.message = format!("the guide will show again: {e}");
            }
        }
    }

    /// The guide's window, when open.
    pub(super) fn guide_window(&mut self, ctx: &egui::Context) {
        if !self.guide_open {
            return;
        }
        let screen = ctx.content_rect();
        let width = (screen.width() - 24.0).clamp(200.0, 460.0);
        let mut open = true;
        let response = egui::Window::new("Welcome to QMS")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .min_width(width)
            .max_width(width)
            .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
            .show(ctx, |ui| {
                // The screen less the title bar, the user guide's line and the close button.
                let tall = (screen.height() - 210.0).max(120.0);
                egui::ScrollArea::vertical()
                    .max_height(tall)
                    .min_scrolled_height(tall.min(560.0))
                    .show(ui, |ui| self.guide_ui(ui));
                ui.separator();
                // Always in sight, under the scrolled part: the user guide, and the close.
                self.user_guide_link(ui);
                let close = ui.button("got it").on_hover_text(
                    "close the guide (it will not open by itself again; \"?\" brings it back)",
                );
                self.widgets.insert("guide/close".into(), close.rect);
                if close.clicked() {
                    self.dismiss_guide();
                }
            });
        if let Some(r) = response {
            self.widgets.insert("guide/window".into(), r.response.rect);
        }
        if !open {
            self.dismiss_guide();
        }
    }

    fn guide_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(
            "QMS simulates an aerial manipulator: a quadrotor with a two-link arm and a gripper \
             underneath (Khalifa and Fanni). One controller flies the body and the arm together; \
             the end effector follows a target you set.",
        );
        ui.add_space(6.0);
        let step = |ui: &mut egui::Ui, n: u32, text: &str| {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(format!("{n}.")).strong());
                ui.label(text);
            });
        };
        step(
            ui,
            1,
            "Run the paper's scenario: the vehicle picks a 150 g payload at 15 s and places it at 65 s.",
        );
        let paper = ui.button("run the paper scenario");
        self.widgets.insert("guide/paper".into(), paper.rect);
        if paper.clicked() {
            self.run_paper_scenario();
        }
        step(
            ui,
            2,
            "Drag the green marker in the view: the vehicle flies its gripper there when you let go.",
        );
        step(
            ui,
            3,
            "Bring the gripper near the payload (the box on the ground) and press P to pick it, L to place it.",
        );
        step(
            ui,
            4,
            "Try FMRLC, the paper's other controller, or fly all three side by side (compare, on the right).",
        );
        let fmrlc = ui.button("try FMRLC");
        self.widgets.insert("guide/fmrlc".into(), fmrlc.rect);
        if fmrlc.clicked() {
            self.session.switch_controller(ControllerKind::Fmrlc);
        }
        step(
            ui,
            5,
            "Blow wind at it, push it, fail a rotor (Disturbances), sweep a range (Robustness), \
             identify a rotor (Identification), share the run as a link (under the view).",
        );
        ui.add_space(6.0);
        egui::CollapsingHeader::new("Keys and gestures")
            .default_open(true)
            .show(ui, |ui| {
                // Wrapped lines, not a grid: a grid's cells do not wrap on a phone.
                for (key, what) in SHORTCUTS {
                    ui.horizontal_wrapped(|ui| {
                        ui.label(RichText::new(key).strong());
                        ui.label(what);
                    });
                }
            });
    }

    /// Where the rest is: the user guide (every panel, the formats, the command line, the
    /// model, Python), one short line that fits a phone's guide window. In the browser a link
    /// to it beside the app; natively where it is.
    fn user_guide_link(&mut self, ui: &mut egui::Ui) {
        const WHAT: &str = "every panel and window, the file formats, the command line, the model \
                            and the controllers, Python";
        if cfg!(target_arch = "wasm32") {
            let link = ui
                .add(
                    egui::Hyperlink::from_label_and_url("open the user guide", USER_GUIDE_URL)
                        .open_in_new_tab(true),
                )
                .on_hover_text(WHAT);
            self.widgets.insert("guide/user_guide".into(), link.rect);
        } else {
            ui.label("the user guide: docs/ in the repository")
                .on_hover_text(format!(
                    "{WHAT}; `bash scripts/site.sh` builds it beside the web app"
                ));
        }
    }
}
