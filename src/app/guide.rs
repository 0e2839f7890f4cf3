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

/// The guide's own state: whether it is open, and what the app remembers of it between runs
/// (the settings and where they are kept).
#[derive(Debug, Default)]
pub struct GuideState {
    /// Whether the guide is shown.
    pub open: bool,
    /// What the app remembers between runs.
    pub settings: settings::Settings,
    /// Where it keeps them (none: nowhere, as in the headless tests).
    pub store: Option<settings::Store>,
}

impl GuideState {
    /// The settings kept in `store` (none: the defaults), the guide open unless it was
    /// dismissed before.
    pub fn from_store(store: Option<settings::Store>) -> Self {
        let settings = store.as_ref().map(|s| s.load()).unwrap_or_default();
        Self {
            open: !settings.guide_dismissed,
            settings,
            store,
        }
    }

    /// Close the guide and remember it (it is not shown at the next start); what went wrong
    /// keeping that, if anything.
    pub fn dismiss(&mut self) -> Result<(), String> {
        self.open = false;
        if self.settings.guide_dismissed {
            return Ok(());
        }
        self.settings.guide_dismissed = true;
        match &self.store {
            Some(store) => store.save(&self.settings),
            None => Ok(()),
        }
    }
}

/// What a button of the guide asks the app for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GuideAction {
    /// Run the paper's scenario from its start.
    RunPaper,
    /// Fly FMRLC.
    TryFmrlc,
    /// Close the guide and remember it.
    Dismiss,
}

/// The guide's window, when open; the action its buttons asked for.
pub(super) fn guide_window(
    ctx: &egui::Context,
    guide: &GuideState,
    widgets: &mut Widgets,
) -> Option<GuideAction> {
    if !guide.open {
        return None;
    }
    let mut action = None;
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
                .show(ui, |ui| guide_ui(ui, widgets, &mut action));
            ui.separator();
            // Always in sight, under the scrolled part: the user guide, and the close.
            user_guide_link(ui, widgets);
            let close = ui.button("got it").on_hover_text(
                "close the guide (it will not open by itself again; \"?\" brings it back)",
            );
            widgets.insert("guide/close".into(), close.rect);
            if close.clicked() {
                action = Some(GuideAction::Dismiss);
            }
        });
    if let Some(r) = response {
        widgets.insert("guide/window".into(), r.response.rect);
    }
    if !open {
        action = Some(GuideAction::Dismiss);
    }
    action
}

fn guide_ui(ui: &mut egui::Ui, widgets: &mut Widgets, action: &mut Option<GuideAction>) {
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
    widgets.insert("guide/paper".into(), paper.rect);
    if paper.clicked() {
        *action = Some(GuideAction::RunPaper);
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
    widgets.insert("guide/fmrlc".into(), fmrlc.rect);
    if fmrlc.clicked() {
        *action = Some(GuideAction::TryFmrlc);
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
fn user_guide_link(ui: &mut egui::Ui, widgets: &mut Widgets) {
    const WHAT: &str = "every panel and window, the file formats, the command line, the model \
                        and the controllers, Python";
    if cfg!(target_arch = "wasm32") {
        let link = ui
            .add(
                egui::Hyperlink::from_label_and_url("open the user guide", USER_GUIDE_URL)
                    .open_in_new_tab(true),
            )
            .on_hover_text(WHAT);
        widgets.insert("guide/user_guide".into(), link.rect);
    } else {
        ui.label("the user guide: docs/ in the repository")
            .on_hover_text(format!(
                "{WHAT}; `bash scripts/site.sh` builds it beside the web app"
            ));
    }
}
