//! Compare mode's scoreboard: one column per compared controller, the numbers the paper
//! compares, over the plot window, from the same metrics accumulator as `qms run`'s
//! ([`crate::interactive::Vehicle::window_metrics`]); the best of each row highlighted; copy
//! as Markdown.

use super::Widgets;
use super::compare::{colour32, label};
use crate::interactive::Session;
use crate::plant::SimStatus;
use crate::run::RunMetrics;
use eframe::egui::{self, Color32, RichText};

/// One row: its name, whether lower is better (else none is), and how to read it.
struct Row {
    name: &'static str,
    lower_is_better: bool,
    read: fn(&Column) -> Option<f64>,
    digits: usize,
}

/// One controller's numbers.
#[derive(Debug)]
pub struct Column {
    /// Which controller.
    pub kind: crate::control::ControllerKind,
    /// The end-effector position error now, m.
    pub ee_error_now_m: f64,
    /// The window's metrics.
    pub metrics: RunMetrics,
}

fn ee(m: &RunMetrics, f: impl Fn(&crate::run::ChannelMetrics) -> Option<f64>) -> Option<f64> {
    // The end-effector position channels are 8, 9, 10 (x, y, z).
    let v: Vec<f64> = m.channels[8..11].iter().filter_map(f).collect();
    (!v.is_empty()).then(|| v.iter().copied().fold(0.0, f64::max))
}

const ROWS: [Row; 10] = [
    Row {
        name: "EE error now (mm)",
        lower_is_better: true,
        read: |c| Some(c.ee_error_now_m * 1e3),
        digits: 1,
    },
    Row {
        name: "EE RMS error (mm)",
        lower_is_better: true,
        read: |c| {
            let ch = &c.metrics.channels;
            let s: f64 = ch[8..11].iter().map(|x| x.rmse * x.rmse).sum();
            Some(s.sqrt() * 1e3)
        },
        digits: 1,
    },
    Row {
        name: "EE max error, an axis (mm)",
        lower_is_better: true,
        read: |c| ee(&c.metrics, |x| Some(x.max_error)).map(|v| v * 1e3),
        digits: 1,
    },
    Row {
        name: "peak after pick, an axis (mm)",
        lower_is_better: true,
        read: |c| ee(&c.metrics, |x| x.peak_after_pick).map(|v| v * 1e3),
        digits: 1,
    },
    Row {
        name: "recovery after pick (s)",
        lower_is_better: true,
        read: |c| c.metrics.channels[10].recovery_after_pick_s,
        digits: 2,
    },
    Row {
        name: "peak after place, an axis (mm)",
        lower_is_better: true,
        read: |c| ee(&c.metrics, |x| x.peak_after_place).map(|v| v * 1e3),
        digits: 1,
    },
    Row {
        name: "recovery after place (s)",
        lower_is_better: true,
        read: |c| c.metrics.channels[10].recovery_after_place_s,
        digits: 2,
    },
    Row {
        name: "TV roll + pitch (rad)",
        lower_is_better: true,
        read: |c| {
            let [a, b] = c.metrics.total_variation_phi_theta_rad;
            Some(a + b)
        },
        digits: 3,
    },
    Row {
        name: "rotor rate RMS (rad/s^2)",
        lower_is_better: true,
        read: |c| Some(c.metrics.rotor_rate_rms_rad_s2),
        digits: 0,
    },
    Row {
        name: "compute per step (us)",
        lower_is_better: true,
        read: |c| {
            let ns = c.metrics.compute_ns_mean_p99[0];
            (ns > 0.0).then_some(ns * 1e-3)
        },
        digits: 2,
    },
];

fn status_text(s: &SimStatus) -> String {
    match s {
        SimStatus::Running => "flying".into(),
        SimStatus::Crashed { time_s, reason } => format!("crashed at {time_s:.2} s: {reason}"),
        SimStatus::Diverged { time_s, reason } => format!("diverged at {time_s:.2} s: {reason}"),
    }
}

/// The columns of the compared vehicles now.
pub fn columns(session: &Session) -> Vec<Column> {
    session
        .vehicles
        .iter()
        .map(|v| {
            let a = v.sim.ee_actual(&v.state).position;
            let d = v.sim.ee_desired(&v.state).position;
            let e = (0..3)
                .map(|k| (a[k] - d[k]) * (a[k] - d[k]))
                .sum::<f64>()
                .sqrt();
            Column {
                kind: v.kind,
                ee_error_now_m: e,
                metrics: v.window_metrics(),
            }
        })
        .collect()
}

/// The scoreboard as a Markdown table.
pub fn markdown(columns: &[Column], window_s: f64) -> String {
    let mut out = format!("Over the last {window_s:.0} s.\n\n| |");
    for c in columns {
        out += &format!(" {} |", label(c.kind));
    }
    out += "\n|---|";
    out += &"---|".repeat(columns.len());
    out.push('\n');
    for row in &ROWS {
        out += &format!("| {} |", row.name);
        for c in columns {
            out += &match (row.read)(c) {
                Some(v) => format!(" {} |", super::format::fixed(v, row.digits)),
                None => " - |".into(),
            };
        }
        out.push('\n');
    }
    out += "| status |";
    for c in columns {
        out += &format!(" {} |", status_text(&c.metrics.status));
    }
    out.push('\n');
    out
}

/// The scoreboard (compare mode only).
pub(super) fn scoreboard(ui: &mut egui::Ui, session: &mut Session, widgets: &mut Widgets) {
    if !session.comparing() {
        return;
    }
    let columns = columns(session);
    let window = session.focused().history.window_s;
    ui.label(RichText::new(format!("Scoreboard (last {window:.0} s)")).strong())
        .on_hover_text("over the plot window; peaks and recoveries after the last pick and place in it (5 s windows, 1 cm band); best of each row highlighted");
    egui::Grid::new("scoreboard")
        .striped(true)
        .num_columns(columns.len() + 1)
        .show(ui, |ui| {
            ui.label("");
            for c in &columns {
                ui.label(
                    RichText::new(label(c.kind))
                        .color(colour32(c.kind))
                        .strong(),
                );
            }
            ui.end_row();
            for row in &ROWS {
                ui.label(row.name);
                let values: Vec<Option<f64>> = columns.iter().map(|c| (row.read)(c)).collect();
                let best = values
                    .iter()
                    .flatten()
                    .copied()
                    .fold(None, |b: Option<f64>, v| {
                        Some(b.map_or(v, |b| {
                            if row.lower_is_better {
                                b.min(v)
                            } else {
                                b.max(v)
                            }
                        }))
                    });
                for v in &values {
                    match v {
                        Some(v) => {
                            let text = RichText::new(super::format::fixed(*v, row.digits));
                            let is_best = columns.len() > 1 && Some(*v) == best;
                            ui.label(if is_best {
                                // Readable on the dark and the light theme.
                                text.strong()
                                    .underline()
                                    .color(Color32::from_rgb(40, 170, 80))
                            } else {
                                text
                            });
                        }
                        None => {
                            ui.label("-");
                        }
                    }
                }
                ui.end_row();
            }
            ui.label("status");
            for c in &columns {
                let running = c.metrics.status.is_running();
                let text =
                    RichText::new(if running { "flying" } else { "stopped" }).color(if running {
                        Color32::from_rgb(20, 140, 60)
                    } else {
                        Color32::RED
                    });
                ui.label(text).on_hover_text(status_text(&c.metrics.status));
            }
            ui.end_row();
        });
    let r = ui.button("copy as Markdown");
    widgets.insert("scoreboard/copy".into(), r.rect);
    if r.clicked() {
        let md = markdown(&columns, window);
        ui.ctx().copy_text(md);
        session.message = "scoreboard copied as Markdown".into();
    }
}
