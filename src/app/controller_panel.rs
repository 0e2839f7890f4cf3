//! The right panel: the controller choice (or compare mode and its scoreboard), every gain
//! of the shown channel, and an inspector of the controller's inner signals (RIC's
//! compensation, FMRLC's rule base as a heat map).
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::view::ViewState;
use super::*;

/// The Controller panel's own state.
#[derive(Debug)]
pub(super) struct ControllerPanelState {
    /// The channel whose gains are edited.
    pub(super) gain_channel: usize,
    /// The channel whose compensation or rule base is shown.
    pub(super) view_channel: usize,
    /// The scale the compensation plot was simplified at last frame.
    pub(super) compensation_scale: super::decimate::PlotScale,
}

impl Default for ControllerPanelState {
    /// Z's gains and compensation.
    fn default() -> Self {
        Self {
            gain_channel: 2,
            view_channel: 2,
            compensation_scale: Default::default(),
        }
    }
}

/// A grid of labelled gain fields (each published as `gain/{id}/{name}`, its tooltip from
/// `help`: what it is, the paper's symbol and equation, its unit and range); returns the one
/// the user edited this frame.
pub(super) fn gain_grid<'a>(
    ui: &mut egui::Ui,
    id: &str,
    names: &[&'a str],
    widgets: &mut std::collections::BTreeMap<String, egui::Rect>,
    value: impl Fn(&str) -> f64,
    help: impl Fn(&str) -> Option<String>,
) -> Option<(&'a str, f64)> {
    let mut edited = None;
    egui::Grid::new(format!("{id} gains"))
        .num_columns(2)
        .show(ui, |ui| {
            for &name in names {
                let mut v = value(name);
                let tip = help(name).unwrap_or_default();
                let label = ui.label(name).on_hover_text(&tip);
                let speed = v.abs().max(1e-3) * 0.01;
                let field = ui
                    .add(egui::DragValue::new(&mut v).speed(speed).range(0.0..=1e6))
                    .labelled_by(label.id)
                    .on_hover_text(&tip);
                widgets.insert(format!("gain/{id}/{name}"), field.rect);
                if field.changed() {
                    edited = Some((name, v));
                }
                ui.end_row();
            }
        });
    edited
}

/// The FMRLC rule base as an 11 x 11 heat map (blue negative, red positive, scaled by g_u).
pub(super) fn heat_map(ui: &mut egui::Ui, rules: &[[f64; FUZZY_SETS]; FUZZY_SETS], g_u: f64) {
    let cell = 18.0;
    let (rect, _) = ui.allocate_exact_size(
        egui::vec2(cell * FUZZY_SETS as f32, cell * FUZZY_SETS as f32),
        egui::Sense::hover(),
    );
    let painter = ui.painter_at(rect);
    for (a, row) in rules.iter().enumerate() {
        for (b, v) in row.iter().enumerate() {
            let x = (v / g_u.max(1e-12)).clamp(-1.0, 1.0) as f32;
            let color = if x >= 0.0 {
                Color32::from_rgb(255, (255.0 * (1.0 - x)) as u8, (255.0 * (1.0 - x)) as u8)
            } else {
                Color32::from_rgb((255.0 * (1.0 + x)) as u8, (255.0 * (1.0 + x)) as u8, 255)
            };
            let min = rect.min + egui::vec2(b as f32 * cell, a as f32 * cell);
            painter.rect_filled(
                egui::Rect::from_min_size(min, egui::vec2(cell - 1.0, cell - 1.0)),
                0.0,
                color,
            );
        }
    }
}

/// The right panel, handed its state, the session, the view (compare mode's lanes) and
/// the widget registry.
pub(super) fn controller_panel(
    ui: &mut egui::Ui,
    panel: &mut ControllerPanelState,
    session: &mut Session,
    view: &mut ViewState,
    widgets: &mut Widgets,
) {
    ui.heading("Controller");
    compare::controller_choice(ui, session, view, widgets);
    if session.comparing() {
        ui.separator();
        scoreboard::scoreboard(ui, session, widgets);
    }
    ui.separator();
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("gains of channel")
            .selected_text(CHANNELS[panel.gain_channel])
            .show_ui(ui, |ui| {
                for (c, name) in CHANNELS.iter().enumerate() {
                    ui.selectable_value(&mut panel.gain_channel, c, *name);
                }
            });
    });
    let c = panel.gain_channel;
    ui.label(RichText::new("RIC gains (Table 2)").strong());
    let ric = session.focused().sim.controller.ric.gains[c];
    let edit = gain_grid(
        ui,
        "ric",
        &RicGains::NAMES,
        widgets,
        |n| ric.get(n).unwrap_or(0.0),
        |n| crate::help::ric_gain(c, n),
    );
    if let Some((name, v)) = edit
        && let Err(e) = session.set_ric_gain(c, name, v)
    {
        session.message = e;
    }
    ui.label(RichText::new("FMRLC gains").strong());
    let fm = session.focused().sim.controller.fmrlc.gains[c];
    let edit = gain_grid(
        ui,
        "fmrlc",
        &FmrlcGains::NAMES,
        widgets,
        |n| fm.get(n).unwrap_or(0.0),
        |n| crate::help::fmrlc_gain(c, n),
    );
    if let Some((name, v)) = edit
        && let Err(e) = session.set_fmrlc_gain(c, name, v)
    {
        session.message = e;
    }
    // A registered controller's own gains, as it declares them.
    let declared = session.focused().sim.controller.declared_gains();
    if !declared.is_empty() {
        let kind = session.focused().kind;
        ui.label(RichText::new(format!("{} gains", kind.name())).strong());
        let mut edited = None;
        egui::Grid::new("declared gains")
            .num_columns(2)
            .show(ui, |ui| {
                for g in &declared {
                    let mut v = g.value;
                    let label = ui.label(&g.name).on_hover_text(&g.help);
                    let speed = v.abs().max(1e-3) * 0.01;
                    let field = ui
                        .add(
                            egui::DragValue::new(&mut v)
                                .speed(speed)
                                .range(g.min..=g.max),
                        )
                        .labelled_by(label.id)
                        .on_hover_text(&g.help);
                    widgets.insert(format!("gain/{}/{}", kind.name(), g.name), field.rect);
                    if field.changed() {
                        edited = Some((g.name.clone(), v));
                    }
                    ui.end_row();
                }
            });
        if let Some((name, v)) = edited
            && let Err(e) = session.set_declared_gain(kind, &name, v)
        {
            session.message = e;
        }
    }
    // The baselines' gains (for every channel at once), open while that controller flies.
    let flying = session.focused().kind;
    for (kind, title, names) in [
        (ControllerKind::Se3, "SE(3) gains", &Se3Gains::NAMES[..]),
        (ControllerKind::Pid, "PID gains", &PidGains::NAMES[..]),
    ] {
        let controller = &session.focused().sim.controller;
        let values: Vec<f64> = names
            .iter()
            .map(|n| controller.baseline_gain(kind, n).unwrap_or(0.0))
            .collect();
        let edit = egui::CollapsingHeader::new(RichText::new(title).strong())
            .id_salt(kind.name())
            .open((kind == flying).then_some(true))
            .show(ui, |ui| {
                gain_grid(
                    ui,
                    kind.name(),
                    names,
                    widgets,
                    |n| {
                        names
                            .iter()
                            .position(|m| *m == n)
                            .map_or(0.0, |i| values[i])
                    },
                    |n| crate::help::baseline_gain(kind, n),
                )
            })
            .body_returned
            .flatten();
        if let Some((name, v)) = edit
            && let Err(e) = session.set_baseline_gain(kind, name, v)
        {
            session.message = e;
        }
    }
    if ui.button("reset gains to defaults").clicked() {
        session.reset_gains();
    }
    ui.separator();
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("inspect channel")
            .selected_text(CHANNELS[panel.view_channel])
            .show_ui(ui, |ui| {
                for (c, name) in CHANNELS.iter().enumerate() {
                    ui.selectable_value(&mut panel.view_channel, c, *name);
                }
            });
    });
    let state = &session.focused().state.controller;
    if state.get::<RicState>().is_some() {
        ui.label("RIC internal-loop compensation u_k");
        let c = panel.view_channel;
        // Thinned as the live plots are (`decimate`).
        let samples = session.focused_mut().history.samples.make_contiguous();
        let width = ui.available_width();
        let bucket = decimate::envelope_bucket(samples.len(), width);
        let points = decimate::envelope(samples, |s| s.compensation[c], bucket);
        let scale = panel
            .compensation_scale
            .of(std::iter::once(points.as_slice()), [width, 160.0]);
        let points = decimate::simplify(&points, scale, decimate::tolerance(ui.pixels_per_point()));
        let response = Plot::new("compensation")
            .height(160.0)
            .show(ui, |p| p.line(Line::new("u_k", PlotPoints::from(points))));
        panel.compensation_scale.remember(&response.transform);
    } else if let Some(fuzzy) = state.get::<FuzzyState>() {
        ui.label(format!(
            "rule base of {} (rows: error, columns: change of error)",
            CHANNELS[panel.view_channel]
        ));
        heat_map(
            ui,
            &fuzzy.channels[panel.view_channel].rules,
            session.focused().sim.controller.fmrlc.gains[panel.view_channel].g_u,
        );
    }
}
