//! The live plots (egui_plot): the chosen variables over a rolling window, desired dashed,
//! one line per controller in compare mode, pause and a frozen copy.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::decimate::{self, envelope, envelope_bucket, simplify};
use super::*;

/// The live plots' own state.
#[derive(Debug)]
pub(super) struct PlotsState {
    /// Which of `PLOT_VARS` are drawn.
    pub(super) vars: [bool; PLOT_VARS.len()],
    /// Whether the plots are paused.
    pub(super) paused: bool,
    /// The scale the lines were simplified at last frame.
    pub(super) scale: super::decimate::PlotScale,
    /// A frozen copy of the histories while paused.
    pub(super) frozen: Option<Vec<(ControllerKind, Vec<crate::run::Sample>)>>,
    /// The time axis's range drawn last frame, s.
    pub(super) time_range_s: Option<[f64; 2]>,
}

impl Default for PlotsState {
    /// Z and its desired value drawn, live.
    fn default() -> Self {
        let mut vars = [false; PLOT_VARS.len()];
        vars[2] = true;
        vars[10] = true;
        Self {
            vars,
            paused: false,
            time_range_s: None,
            scale: Default::default(),
            frozen: None,
        }
    }
}

/// A plottable variable: label and how to read (desired, actual) from a sample.
pub(super) struct PlotVar {
    pub(super) label: &'static str,
    read: fn(&crate::run::Sample) -> (Option<f64>, f64),
}

pub(super) const PLOT_VARS: [PlotVar; 29] = [
    PlotVar {
        label: "X (m)",
        read: |s| (Some(s.q_desired[0]), s.q[0]),
    },
    PlotVar {
        label: "Y (m)",
        read: |s| (Some(s.q_desired[1]), s.q[1]),
    },
    PlotVar {
        label: "Z (m)",
        read: |s| (Some(s.q_desired[2]), s.q[2]),
    },
    PlotVar {
        label: "phi (rad)",
        read: |s| (Some(s.q_desired[3]), s.q[3]),
    },
    PlotVar {
        label: "theta (rad)",
        read: |s| (Some(s.q_desired[4]), s.q[4]),
    },
    PlotVar {
        label: "psi (rad)",
        read: |s| (Some(s.q_desired[5]), s.q[5]),
    },
    PlotVar {
        label: "theta1 (rad)",
        read: |s| (Some(s.q_desired[6]), s.q[6]),
    },
    PlotVar {
        label: "theta2 (rad)",
        read: |s| (Some(s.q_desired[7]), s.q[7]),
    },
    PlotVar {
        label: "ee x (m)",
        read: |s| (Some(s.ee_desired[0]), s.ee[0]),
    },
    PlotVar {
        label: "ee y (m)",
        read: |s| (Some(s.ee_desired[1]), s.ee[1]),
    },
    PlotVar {
        label: "ee z (m)",
        read: |s| (Some(s.ee_desired[2]), s.ee[2]),
    },
    PlotVar {
        label: "gripper roll (rad)",
        read: |s| (Some(s.ee_desired[3]), s.ee[3]),
    },
    PlotVar {
        label: "gripper pitch (rad)",
        read: |s| (Some(s.ee_desired[4]), s.ee[4]),
    },
    PlotVar {
        label: "gripper yaw (rad)",
        read: |s| (Some(s.ee_desired[5]), s.ee[5]),
    },
    PlotVar {
        label: "rotor 1 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[0]),
    },
    PlotVar {
        label: "rotor 2 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[1]),
    },
    PlotVar {
        label: "rotor 3 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[2]),
    },
    PlotVar {
        label: "rotor 4 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[3]),
    },
    PlotVar {
        label: "thrust (N)",
        read: |s| (None, s.thrust_n),
    },
    PlotVar {
        label: "Tm1 (N m)",
        read: |s| (None, s.joint_torques_nm[0]),
    },
    PlotVar {
        label: "Tm2 (N m)",
        read: |s| (None, s.joint_torques_nm[1]),
    },
    PlotVar {
        label: "payload (kg)",
        read: |s| (None, s.payload_kg),
    },
    PlotVar {
        label: "wind x (m/s)",
        read: |s| (None, s.wind_m_s[0]),
    },
    PlotVar {
        label: "wind y (m/s)",
        read: |s| (None, s.wind_m_s[1]),
    },
    PlotVar {
        label: "wind z (m/s)",
        read: |s| (None, s.wind_m_s[2]),
    },
    PlotVar {
        label: "push x (N)",
        read: |s| (None, s.push_force_n[0]),
    },
    PlotVar {
        label: "push y (N)",
        read: |s| (None, s.push_force_n[1]),
    },
    PlotVar {
        label: "push z (N)",
        read: |s| (None, s.push_force_n[2]),
    },
    PlotVar {
        label: "Z seen by the controller (m)",
        read: |s| (None, s.q_measured[2]),
    },
];

/// The live plots, handed their state, the session they read (and whose plot window they
/// set) and the widget registry; `reviewing`: a recorded instant is shown (a cursor there).
pub(super) fn plots_panel(
    ui: &mut egui::Ui,
    plots: &mut PlotsState,
    session: &mut Session,
    widgets: &mut Widgets,
    reviewing: bool,
) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button(if plots.paused {
                "resume plots"
            } else {
                "pause plots"
            })
            .clicked()
        {
            plots.paused = !plots.paused;
            plots.frozen = plots.paused.then(|| {
                session
                    .vehicles
                    .iter()
                    .map(|v| (v.kind, v.history.samples.iter().copied().collect()))
                    .collect()
            });
        }
        let mut window = session.focused().history.window_s;
        if ui
            .add(egui::Slider::new(&mut window, 5.0..=120.0).text("window (s)"))
            .changed()
        {
            for v in &mut session.vehicles {
                v.history.window_s = window;
            }
        }
        let shown = plots.vars.iter().filter(|on| **on).count();
        // Open until a click outside it: several variables are ticked in a row.
        let (menu, _) = egui::containers::menu::MenuButton::new(format!(
            "variables ({shown} of {})…",
            PLOT_VARS.len()
        ))
        .config(
            egui::containers::menu::MenuConfig::new()
                .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside),
        )
        .ui(ui, |ui| variables_menu(ui, plots, widgets));
        let menu = menu.on_hover_text("the variables the plots show");
        widgets.insert("plots/variables".into(), menu.rect);
    });
    let events: Vec<f64> = session
        .focused()
        .state
        .event_log
        .iter()
        .map(|e| e.time_s)
        .collect();
    let comparing = session.comparing();
    let focused_kind = session.focused().kind;
    // The instant the timeline shows (the plots end there), as a cursor.
    let shown_s = reviewing.then(|| session.time_s());
    // The live histories are read in place (no per-frame copy); a paused plot shows its
    // copy. One series per vehicle, in its controller's colour when comparing.
    let series: Vec<(ControllerKind, &[crate::run::Sample])> = match &plots.frozen {
        Some(f) => f.iter().map(|(k, v)| (*k, v.as_slice())).collect(),
        None => session
            .vehicles
            .iter_mut()
            .map(|v| (v.kind, &*v.history.samples.make_contiguous()))
            .collect(),
    };
    // About a point per pixel of the plot's width: each run of `bucket` samples drawn as
    // its lowest and highest (the line's envelope is kept, spikes included).
    let longest = series.iter().map(|(_, s)| s.len()).max().unwrap_or(0);
    let size = ui.available_size();
    let bucket = envelope_bucket(longest, size.x);
    let mut lines: Vec<PlotLine> = Vec::new();
    for (k, v) in PLOT_VARS.iter().enumerate() {
        if !plots.vars[k] {
            continue;
        }
        for (kind, samples) in &series {
            let (name, colour) = if comparing {
                let [r, g, b] = kind.colour_rgb();
                (
                    format!("{} {}", v.label, kind.name().to_uppercase()),
                    Some(Color32::from_rgb(r, g, b)),
                )
            } else {
                (v.label.to_owned(), None)
            };
            let actual = envelope(samples, |s| (v.read)(s).1, bucket);
            lines.push(PlotLine {
                name: name.clone(),
                colour,
                dashed: false,
                points: actual,
            });
            // The desired line once (the focused vehicle's), except for roll and pitch:
            // each controller's X/Y laws ask for their own.
            let own_desired = v.label.starts_with("phi") || v.label.starts_with("theta (");
            let focused = *kind == focused_kind;
            if samples.first().is_some_and(|s| (v.read)(s).0.is_some()) && (focused || own_desired)
            {
                let desired = envelope(
                    samples,
                    |s| (v.read)(s).0.unwrap_or(f64::NAN),
                    bucket * DESIRED_THINNING,
                );
                let colour = colour.map(|c| c.gamma_multiply(0.6));
                lines.push(PlotLine {
                    name: format!("{name} desired"),
                    colour,
                    dashed: true,
                    points: desired,
                });
            }
        }
    }
    // Each line without the points that change it by less than a fraction of a pixel.
    let scale = plots
        .scale
        .of(lines.iter().map(|l| l.points.as_slice()), size.into());
    let tolerance = decimate::tolerance(ui.pixels_per_point());
    // Room above the data for the legend (top right, where the newest data would be).
    let (lo, hi) = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p[1]))
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
    let entries = lines.len() + usize::from(!events.is_empty()) + usize::from(shown_s.is_some());
    let top = legend_headroom(lo, hi, entries, f64::from(size.y));
    let mut plot = Plot::new("live plots")
        .legend(Legend::default().position(egui_plot::Corner::RightTop))
        .x_axis_label("time (s)");
    if let Some(top) = top {
        plot = plot.include_y(top);
    }
    let response = plot.show(ui, |p| {
        // Panned or zoomed by hand: never before t = 0 (the width kept).
        let b = p.plot_bounds();
        if !p.auto_bounds().x && b.min()[0] < 0.0 {
            p.set_plot_bounds_x(0.0..=b.width());
        }
        for l in lines {
            let points = simplify(&l.points, scale, tolerance);
            let mut line = Line::new(l.name, PlotPoints::from(points));
            if l.dashed {
                line = line.style(LineStyle::dashed_loose());
            }
            if let Some(c) = l.colour {
                line = line.color(c);
            }
            p.line(line);
        }
        for t in &events {
            p.vline(VLine::new("payload event", *t));
        }
        if let Some(t) = shown_s {
            p.vline(
                VLine::new("shown instant", t)
                    .color(Color32::from_rgb(230, 140, 20))
                    .width(2.0),
            );
        }
    });
    plots.scale.remember(&response.transform);
    let b = response.transform.bounds();
    plots.time_range_s = Some([b.min()[0], b.max()[0]]);
    widgets.insert("plots/plot".into(), response.response.rect);
}

/// Height of a legend entry and the legend's margins, points (egui's default text style).
const LEGEND_ENTRY_PT: f64 = 18.0;
const LEGEND_MARGIN_PT: f64 = 16.0;

/// The top of the y range that leaves a band above data spanning `[lo, hi]` tall enough for a
/// legend of `entries` lines in a plot `height_pt` tall (the data keep at least 40% of the
/// height); `None` without finite data.
fn legend_headroom(lo: f64, hi: f64, entries: usize, height_pt: f64) -> Option<f64> {
    if !(lo.is_finite() && hi.is_finite()) || entries == 0 || !(height_pt > 0.0) {
        return None;
    }
    let band = ((entries as f64 * LEGEND_ENTRY_PT + LEGEND_MARGIN_PT) / height_pt).min(0.6);
    // A flat line still gets a range (egui_plot widens it by the same rule).
    let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    Some(hi + span * band / (1.0 - band))
}

/// A line of the live plots, before it is simplified.
struct PlotLine {
    name: String,
    colour: Option<Color32>,
    dashed: bool,
    /// Its envelope's points (time, value).
    points: Vec<[f64; 2]>,
}

/// The groups of the variables menu: a heading and the range of [`PLOT_VARS`] under it.
const VAR_GROUPS: [(&str, std::ops::Range<usize>); 4] = [
    ("vehicle (body and arm)", 0..8),
    ("end effector", 8..14),
    ("actuators", 14..21),
    ("payload, disturbances, sensors", 21..29),
];

/// The variables menu: a checkbox per variable, in groups, and "none".
fn variables_menu(ui: &mut egui::Ui, plots: &mut PlotsState, widgets: &mut Widgets) {
    for (heading, range) in VAR_GROUPS {
        ui.label(RichText::new(heading).strong());
        for k in range {
            let on = ui.checkbox(&mut plots.vars[k], PLOT_VARS[k].label);
            widgets.insert(format!("plots/var/{}", PLOT_VARS[k].label), on.rect);
        }
        ui.separator();
    }
    if ui.button("none").clicked() {
        plots.vars = [false; PLOT_VARS.len()];
    }
}

impl PlotsState {
    /// The labels of the variables the plots show, in the menu's order.
    pub(super) fn plotted_labels(&self) -> Vec<&'static str> {
        PLOT_VARS
            .iter()
            .zip(self.vars)
            .filter_map(|(v, on)| on.then_some(v.label))
            .collect()
    }
}

/// How many times coarser than the measured lines the desired ones are drawn. They are the
/// planned trajectories (quintics, continuous), and dashed: egui cuts a dashed line into a
/// segment per point it passes, so at a point per pixel a dashed line was about 500 shapes
/// to tessellate, the most of any shape in the frame.
const DESIRED_THINNING: usize = 4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_gets_a_band_above_the_data_that_fits_it() {
        // Data in [-1, 2], three entries, a 300 pt plot: the band above 2 is tall enough.
        let top = legend_headroom(-1.0, 2.0, 3, 300.0).unwrap();
        let band_pt = (top - 2.0) / (top + 1.0) * 300.0;
        assert!(
            band_pt >= 3.0 * LEGEND_ENTRY_PT + LEGEND_MARGIN_PT - 1e-9,
            "{band_pt}"
        );
        // Many entries in a short plot: the data keep 40% of the height.
        let top = legend_headroom(0.0, 1.0, 40, 200.0).unwrap();
        assert!(((1.0 - 0.0) / (top - 0.0) - 0.4).abs() < 1e-12, "{top}");
        // A flat line and no data.
        assert!(legend_headroom(5.0, 5.0, 1, 300.0).unwrap() > 5.0);
        assert_eq!(
            legend_headroom(f64::INFINITY, f64::NEG_INFINITY, 1, 300.0),
            None
        );
    }

    #[test]
    fn the_menus_groups_hold_every_variable_once_in_order() {
        let mut next = 0;
        for (heading, range) in VAR_GROUPS {
            assert_eq!(range.start, next, "{heading}");
            assert!(!range.is_empty(), "{heading}");
            next = range.end;
        }
        assert_eq!(next, PLOT_VARS.len());
        // The groups' contents, by their labels.
        assert_eq!(PLOT_VARS[VAR_GROUPS[1].1.start].label, "ee x (m)");
        assert_eq!(PLOT_VARS[VAR_GROUPS[2].1.start].label, "rotor 1 (rad/s)");
        assert_eq!(PLOT_VARS[VAR_GROUPS[3].1.start].label, "payload (kg)");
    }
}
