//! The frame's layout for the screen it is on. Wide screens: the controls on the left, the
//! controller on the right, the plots under the 3D view. Narrow screens (below
//! [`NARROW_WIDTH`] points, a phone or a tablet held upright): a full-width 3D view, a row of
//! tabs over it that open one drawer at a time (simulation, controller, plots, share) and a
//! "move target" mode for touch; the status line and the timeline stay at the bottom. Touch
//! screens get widgets large enough to hit, and the tabs answer a tap at any frame rate.

use super::*;

/// Below this width (egui points, CSS pixels in the browser) the side panels become drawers.
pub const NARROW_WIDTH: f32 = 800.0;

/// The height of a button on a touch screen, points (the spacing's interact height; 36 CSS
/// pixels is about 9.5 mm on a phone, near the 9 mm that touch guidelines ask for).
pub const TOUCH_HEIGHT: f32 = 36.0;

/// The layout's own state.
#[derive(Debug, Default)]
pub struct LayoutState {
    /// Whether the last frame was laid out for a narrow screen (drawers, not side panels).
    pub narrow: bool,
    /// The drawer open on a narrow screen, if any.
    pub drawer: Option<Drawer>,
    /// "Move target" mode: a one-finger drag anywhere in the view moves the target.
    pub touch_target: bool,
    /// Whether a touch was ever seen (touch-sized widgets from then on).
    pub touch_seen: bool,
    /// The tabs' taps, answered on release whatever the frame rate.
    tab_taps: TapTracker,
    /// Which spacing the style has: the touch-sized one or egui's (none before the first frame).
    spacing_for_touch: Option<bool>,
    /// egui's own spacing, kept to go back to it.
    base_spacing: Option<egui::style::Spacing>,
}

/// A drawer of the narrow layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drawer {
    /// The left panel's controls: simulation, target, payload, disturbances, files, view.
    Simulation,
    /// The controller, its gains, compare mode.
    Controller,
    /// The live plots.
    Plots,
    /// Links, recordings, pictures, the run's CSV.
    Share,
}

impl Drawer {
    /// Every drawer, in the tabs' order.
    pub const ALL: [Drawer; 4] = [
        Drawer::Simulation,
        Drawer::Controller,
        Drawer::Plots,
        Drawer::Share,
    ];

    /// The tab's label.
    pub fn label(self) -> &'static str {
        match self {
            Drawer::Simulation => "Simulation",
            Drawer::Controller => "Controller",
            Drawer::Plots => "Plots",
            Drawer::Share => "Share",
        }
    }

    /// The tab's tooltip.
    pub fn help(self) -> &'static str {
        match self {
            Drawer::Simulation => {
                "play, reset, the target, the payload, disturbances, robustness, identification, files, the view"
            }
            Drawer::Controller => "the controller, its gains, compare mode",
            Drawer::Plots => "the live plots",
            Drawer::Share => "copy a link, recordings, pictures, video, the run as CSV",
        }
    }

    /// The name the state hook gives its tab and its rectangle (`tab/simulation`,
    /// `drawer/simulation`).
    pub fn key(self) -> &'static str {
        match self {
            Drawer::Simulation => "simulation",
            Drawer::Controller => "controller",
            Drawer::Plots => "plots",
            Drawer::Share => "share",
        }
    }
}

/// A tap the tabs answer on its release, whatever the frame rate: egui's own click wants the
/// release within 0.8 s of the press as its frames measure it, and a page drawn at a frame a
/// second sees a quick tap's press in one frame and its release in the next, a second later
/// (a long press to egui: the tap is lost).
#[derive(Clone, Copy, Debug, Default)]
pub struct TapTracker {
    /// Where the primary press still down began, if it began on this tracker's layer.
    press: Option<egui::Pos2>,
}

impl TapTracker {
    /// Read this frame's events (once a frame): the press and release of a tap completed in
    /// it, if any (the first).
    pub(super) fn frame(&mut self, ui: &egui::Ui) -> Option<(egui::Pos2, egui::Pos2)> {
        let layer = ui.layer_id();
        // The primary button's presses and releases only (the frame's other events stay).
        let buttons: Vec<(egui::Pos2, bool)> = ui.input(|i| {
            i.events
                .iter()
                .filter_map(|e| match e {
                    egui::Event::PointerButton {
                        pos,
                        button: egui::PointerButton::Primary,
                        pressed,
                        ..
                    } => Some((*pos, *pressed)),
                    _ => None,
                })
                .collect()
        });
        let mut tap = None;
        for (pos, pressed) in buttons {
            if pressed {
                let on_layer = ui.ctx().layer_id_at(pos).is_none_or(|l| l == layer);
                self.press = on_layer.then_some(pos);
            } else if let Some(p) = self.press.take() {
                tap = tap.or(Some((p, pos)));
            }
        }
        tap
    }
}

/// Whether `tap` (from [`TapTracker::frame`]) pressed and released inside `rect`.
fn tapped(tap: Option<(egui::Pos2, egui::Pos2)>, rect: egui::Rect) -> bool {
    tap.is_some_and(|(p, q)| rect.contains(p) && rect.contains(q))
}

/// A side panel's content in a vertical scroll area whose bar shows whenever the content is
/// taller than the panel, beside it (egui's floating bar is invisible until hovered: a
/// section cut at the panel's bottom looked like the end), with a margin under the last
/// section so that, scrolled to the end, it does not touch the edge. The content's rectangle.
fn side_scroll(
    ui: &mut egui::Ui,
    content: impl FnOnce(&mut egui::Ui),
) -> egui::scroll_area::ScrollAreaOutput<egui::Rect> {
    ui.spacing_mut().scroll = egui::style::ScrollStyle::solid();
    egui::ScrollArea::vertical().show(ui, |ui| {
        let top = ui.cursor().min;
        content(ui);
        ui.add_space(ui.spacing().item_spacing.y * 2.0);
        egui::Rect::from_min_max(top, ui.min_rect().max)
    })
}

/// A window's width: `wanted`, or the screen's width less a margin when that is narrower.
pub(super) fn window_width(ctx: &egui::Context, wanted: f32) -> f32 {
    wanted.min(ctx.content_rect().width() - 16.0).max(160.0)
}

impl QmsApp {
    /// The 3D view handed what it reads and changes.
    fn view_3d(&mut self) -> view::View3d<'_> {
        view::View3d {
            session: &mut self.session,
            view: &mut self.view,
            drawn: &mut self.drawn,
            widgets: &mut self.widgets,
            has_renderer: self.has_renderer,
            reviewing: self.review.is_some(),
            touch_seen: self.layout.touch_seen,
            touch_target: self.layout.touch_target,
            narrow: self.layout.narrow,
        }
    }

    /// The panels of this frame, for the screen's width.
    pub(super) fn panels(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        if ui.input(|i| i.any_touches()) {
            self.layout.touch_seen = true;
        }
        self.layout.narrow = ctx.content_rect().width() < NARROW_WIDTH;
        self.touch_spacing(&ctx, self.layout.narrow || self.layout.touch_seen);
        if self.layout.narrow {
            self.narrow_panels(ui);
        } else {
            self.layout.drawer = None;
            self.wide_panels(ui);
        }
    }

    /// Touch-sized widgets, or egui's own sizes back.
    fn touch_spacing(&mut self, ctx: &egui::Context, touch: bool) {
        if self.layout.spacing_for_touch == Some(touch) {
            return;
        }
        let base = self
            .layout
            .base_spacing
            .get_or_insert_with(|| ctx.global_style().spacing.clone())
            .clone();
        ctx.all_styles_mut(|style| {
            style.spacing = base.clone();
            if touch {
                let s = &mut style.spacing;
                s.interact_size = egui::vec2(48.0, TOUCH_HEIGHT);
                s.button_padding = egui::vec2(10.0, 8.0);
                s.item_spacing = egui::vec2(10.0, 8.0);
                s.icon_width = 22.0;
                s.icon_width_inner = 12.0;
                s.slider_width = 140.0;
                s.scroll = egui::style::ScrollStyle::solid();
            }
        });
        self.layout.spacing_for_touch = Some(touch);
    }

    /// The status line at the bottom, handed what it reads and acts on.
    fn status_bar(&mut self, ui: &mut egui::Ui) {
        let live_time_s = self.review.as_ref().map(|r| r.live.time_s());
        let compact = self.layout.narrow;
        let shown = egui::Panel::bottom("status").show(ui, |ui| {
            status::status_line(
                ui,
                &self.frame_stats,
                &mut self.session,
                &mut self.widgets,
                &mut self.guide.open,
                live_time_s,
                compact,
            )
        });
        self.widgets
            .insert("panel/status".into(), shown.response.rect);
    }

    fn wide_panels(&mut self, ui: &mut egui::Ui) {
        self.status_bar(ui);
        egui::Panel::bottom("timeline").show(ui, |ui| self.timeline_bar(ui));
        // While a recorded instant is shown, nothing may change it: resume or go back first.
        let editable = !self.reviewing();
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(290.0)
            .show(ui, |ui| {
                let panel = ui.max_rect();
                let shown = side_scroll(ui, |ui| {
                    ui.add_enabled_ui(editable, |ui| self.controls(ui));
                });
                self.widgets.insert("panel/controls".into(), panel);
                self.widgets
                    .insert("panel/controls/content".into(), shown.inner);
            });
        egui::Panel::right("controller")
            .resizable(true)
            .default_size(300.0)
            .show(ui, |ui| {
                let panel = ui.max_rect();
                let shown = side_scroll(ui, |ui| {
                    ui.add_enabled_ui(editable, |ui| {
                        controller_panel::controller_panel(
                            ui,
                            &mut self.controller_panel,
                            &mut self.session,
                            &mut self.view,
                            &mut self.widgets,
                        )
                    });
                });
                self.widgets.insert("panel/controller".into(), panel);
                self.widgets
                    .insert("panel/controller/content".into(), shown.inner);
            });
        egui::Panel::bottom("plots")
            .resizable(true)
            .default_size(230.0)
            .show(ui, |ui| {
                let reviewing = self.reviewing();
                plots::plots_panel(
                    ui,
                    &mut self.plots,
                    &mut self.session,
                    &mut self.widgets,
                    reviewing,
                )
            });
        egui::CentralPanel::default().show(ui, |ui| self.view_3d().ui(ui));
    }

    fn narrow_panels(&mut self, ui: &mut egui::Ui) {
        egui::Panel::top("tabs").show(ui, |ui| self.tabs(ui));
        self.status_bar(ui);
        egui::Panel::bottom("timeline").show(ui, |ui| self.timeline_bar(ui));
        // The view from edge to edge: no margin around it.
        egui::CentralPanel::default()
            .frame(egui::Frame::central_panel(ui.style()).inner_margin(0.0))
            .show(ui, |ui| self.view_3d().ui(ui));
        if let (Some(drawer), Some(view)) = (self.layout.drawer, self.drawn.view_rect) {
            self.drawer_area(&ui.ctx().clone(), drawer, view);
        }
    }

    /// The tabs over the view, and the target's height in "move target" mode.
    fn tabs(&mut self, ui: &mut egui::Ui) {
        let tap = self.layout.tab_taps.frame(ui);
        ui.horizontal_wrapped(|ui| {
            for d in Drawer::ALL {
                let on = self.layout.drawer == Some(d);
                let r = ui
                    .selectable_label(on, d.label())
                    .on_hover_text(d.help());
                self.widgets.insert(format!("tab/{}", d.key()), r.rect);
                if r.clicked() || tapped(tap, r.rect) {
                    self.layout.drawer = if on { None } else { Some(d) };
                }
            }
            let r = ui
                .selectable_label(self.layout.touch_target, "move target")
                .on_hover_text("a one-finger drag in the view moves the end effector's target; the vehicle flies there when you let go");
            self.widgets.insert("tab/move_target".into(), r.rect);
            if r.clicked() || tapped(tap, r.rect) {
                self.layout.touch_target = !self.layout.touch_target;
                self.layout.drawer = None;
            }
        });
        if self.layout.touch_target && !self.reviewing() {
            ui.horizontal(|ui| {
                let mut z = self.session.target.position_m[2];
                let label = ui.label("height");
                let r = ui
                    .add(
                        egui::Slider::new(&mut z, 0.0..=3.0)
                            .suffix(" m")
                            .fixed_decimals(2),
                    )
                    .labelled_by(label.id)
                    .on_hover_text("the target's height; the vehicle flies there when you let go");
                self.widgets.insert("target/height".into(), r.rect);
                if r.changed() {
                    let mut p = self.session.target.position_m;
                    p[2] = z;
                    let rpy = self.session.target.gripper_rpy_rad;
                    self.session.preview_target(p, rpy);
                }
                if r.drag_stopped() || (r.changed() && !r.dragged()) {
                    let _ = self.session.commit_target();
                }
            });
        }
    }

    /// One drawer over the left of the view, as tall as the view, scrolled when its content
    /// is taller.
    fn drawer_area(&mut self, ctx: &egui::Context, drawer: Drawer, view: egui::Rect) {
        let width = view.width().min(420.0);
        let editable = !self.reviewing();
        let shown = egui::Area::new(egui::Id::unique("drawer"))
            .order(egui::Order::Middle)
            .fixed_pos(view.min)
            .show(ctx, |ui| {
                egui::Frame::window(ui.style())
                    .corner_radius(0.0)
                    .show(ui, |ui| {
                        let inner = width - 2.0 * ui.style().spacing.window_margin.leftf() - 2.0;
                        ui.set_width(inner);
                        ui.set_max_width(inner);
                        let height =
                            view.height() - 2.0 * ui.style().spacing.window_margin.topf() - 2.0;
                        if drawer == Drawer::Plots {
                            ui.allocate_ui(egui::vec2(inner, height.min(420.0)), |ui| {
                                plots::plots_panel(
                                    ui,
                                    &mut self.plots,
                                    &mut self.session,
                                    &mut self.widgets,
                                    !editable,
                                )
                            });
                            return;
                        }
                        egui::ScrollArea::vertical()
                            .auto_shrink([false, true])
                            .max_height(height)
                            .min_scrolled_height(height)
                            .show(ui, |ui| {
                                ui.add_enabled_ui(editable, |ui| match drawer {
                                    Drawer::Simulation => self.controls(ui),
                                    Drawer::Controller => controller_panel::controller_panel(
                                        ui,
                                        &mut self.controller_panel,
                                        &mut self.session,
                                        &mut self.view,
                                        &mut self.widgets,
                                    ),
                                    Drawer::Plots => {}
                                    Drawer::Share => self.share_drawer(ui),
                                });
                            });
                    });
            });
        self.widgets
            .insert(format!("drawer/{}", drawer.key()), shown.response.rect);
    }

    /// The Share drawer: what the timeline's second row holds on a wide screen.
    fn share_drawer(&mut self, ui: &mut egui::Ui) {
        ui.heading("Share");
        ui.horizontal_wrapped(|ui| self.share_row(ui));
        ui.separator();
        ui.label(RichText::new(self.timeline_summary()).small());
    }
}
