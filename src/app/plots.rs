//! The live plots (egui_plot): the chosen variables over a rolling window, desired dashed,
//! one line per controller in compare mode, pause and a frozen copy.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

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

impl QmsApp {
    pub(super) fn plots(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            if ui
                .button(if self.plots_paused {
                    "resume plots"
                } else {
                    "pause plots"
                })
                .clicked()
            {
                self.plots_paused = !self.plots_paused;
                self.frozen = self.plots_paused.then(|| {
                    self.session
                        .vehicles
                        .iter()
                        .map(|v| (v.kind, v.history.samples.iter().copied().collect()))
                        .collect()
                });
            }
            let mut window = self.session.history.window_s;
            if ui
                .add(egui::Slider::new(&mut window, 5.0..=120.0).text("window (s)"))
                .changed()
            {
                for v in &mut self.session.vehicles {
                    v.history.window_s = window;
                }
            }
            for (k, v) in PLOT_VARS.iter().enumerate() {
                ui.checkbox(&mut self.plot_vars[k], v.label);
            }
        });
        let events: Vec<f64> = self
            .session
            .state
            .event_log
            .iter()
            .map(|e| e.time_s)
            .collect();
        let comparing = self.session.comparing();
        let focused_kind = self.session.kind;
        // The instant the timeline shows (the plots end there), as a cursor.
        let shown_s = self.review.is_some().then(|| self.session.time_s());
        // The live histories are read in place (no per-frame copy); a paused plot shows its
        // copy. One series per vehicle, in its controller's colour when comparing.
        let series: Vec<(ControllerKind, &[crate::run::Sample])> = match &self.frozen {
            Some(f) => f.iter().map(|(k, v)| (*k, v.as_slice())).collect(),
            None => self
                .session
                .vehicles
                .iter_mut()
                .map(|v| (v.kind, &*v.history.samples.make_contiguous()))
                .collect(),
        };
        let plot_vars = &self.plot_vars;
        Plot::new("live plots")
            .legend(Legend::default())
            .x_axis_label("time (s)")
            .show(ui, |p| {
                for (k, v) in PLOT_VARS.iter().enumerate() {
                    if !plot_vars[k] {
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
                        let actual: PlotPoints =
                            samples.iter().map(|s| [s.time_s, (v.read)(s).1]).collect();
                        let mut line = Line::new(name.clone(), actual);
                        if let Some(c) = colour {
                            line = line.color(c);
                        }
                        p.line(line);
                        // The desired line once (the focused vehicle's), except for roll and
                        // pitch: each controller's X/Y laws ask for their own.
                        let own_desired =
                            v.label.starts_with("phi") || v.label.starts_with("theta (");
                        let focused = *kind == focused_kind;
                        if samples.first().is_some_and(|s| (v.read)(s).0.is_some())
                            && (focused || own_desired)
                        {
                            let desired: PlotPoints = samples
                                .iter()
                                .map(|s| [s.time_s, (v.read)(s).0.unwrap_or(f64::NAN)])
                                .collect();
                            let mut line = Line::new(format!("{name} desired"), desired)
                                .style(LineStyle::dashed_loose());
                            if let Some(c) = colour {
                                line = line.color(c.gamma_multiply(0.6));
                            }
                            p.line(line);
                        }
                    }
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
    }
}
