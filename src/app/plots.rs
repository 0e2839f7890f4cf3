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
        // About a point per pixel of the plot's width: each run of `bucket` samples drawn as
        // its lowest and highest (the line's envelope is kept, spikes included).
        let longest = series.iter().map(|(_, s)| s.len()).max().unwrap_or(0);
        let bucket = envelope_bucket(longest, ui.available_width());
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
                        let actual = PlotPoints::from(envelope(samples, |s| (v.read)(s).1, bucket));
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
                            let desired = PlotPoints::from(envelope(
                                samples,
                                |s| (v.read)(s).0.unwrap_or(f64::NAN),
                                bucket * DESIRED_THINNING,
                            ));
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

/// How many times coarser than the measured lines the desired ones are drawn. They are the
/// planned trajectories (quintics, continuous), and dashed: egui cuts a dashed line into a
/// segment per point it passes, so at a point per pixel a dashed line was about 500 shapes
/// to tessellate, the most of any shape in the frame.
const DESIRED_THINNING: usize = 4;

/// The run of samples [`envelope`] draws as two points, for `n` samples across `width_px`
/// pixels: one point per pixel or so; 1 (every sample) when they are fewer.
pub fn envelope_bucket(n: usize, width_px: f32) -> usize {
    let width = f64::from(width_px.max(50.0));
    ((2 * n) as f64 / width).ceil().max(1.0) as usize
}

/// The samples' values as plot points: every one when `bucket` is 1 or 2, else per run of
/// `bucket` samples its lowest and its highest value, in time order (a non-finite value, a
/// gap in the line, is kept as it is). The first and the last sample are always kept.
pub fn envelope(
    samples: &[crate::run::Sample],
    read: impl Fn(&crate::run::Sample) -> f64,
    bucket: usize,
) -> Vec<[f64; 2]> {
    if bucket <= 2 {
        return samples.iter().map(|s| [s.time_s, read(s)]).collect();
    }
    let mut out = Vec::with_capacity(2 * samples.len() / bucket + 2);
    for run in samples.chunks(bucket) {
        let points = run.iter().map(|s| [s.time_s, read(s)]);
        if let Some(gap) = points.clone().find(|p| !p[1].is_finite()) {
            out.push(gap);
            continue;
        }
        let lo = points.clone().min_by(|a, b| a[1].total_cmp(&b[1]));
        let hi = points.clone().max_by(|a, b| a[1].total_cmp(&b[1]));
        if let (Some(lo), Some(hi)) = (lo, hi) {
            if lo[0] == hi[0] {
                out.push(lo);
            } else if lo[0] < hi[0] {
                out.extend([lo, hi]);
            } else {
                out.extend([hi, lo]);
            }
        }
    }
    if let (Some(last), Some(s)) = (out.last(), samples.last())
        && last[0] != s.time_s
    {
        out.push([s.time_s, read(s)]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sample of the paper scenario, its time and Z replaced.
    fn samples(values: &[f64]) -> Vec<crate::run::Sample> {
        let mut session = Session::new(Scenario::paper());
        for _ in 0..40 {
            session.step_once();
        }
        let one = *session
            .history
            .samples
            .back()
            .expect("a sample every 20 ms");
        values
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let mut s = one;
                s.time_s = i as f64 * 0.02;
                s.q[2] = *v;
                s
            })
            .collect()
    }

    #[test]
    fn the_envelope_keeps_each_runs_extremes_in_time_order_and_the_last_sample() {
        // A spike in one sample of 1500 survives the thinning.
        let mut values: Vec<f64> = (0..1500).map(|i| (i as f64 * 0.01).sin()).collect();
        values[777] = 9.0;
        let s = samples(&values);
        let bucket = envelope_bucket(s.len(), 700.0);
        assert_eq!(bucket, 5);
        let e = envelope(&s, |x| x.q[2], bucket);
        assert!(e.len() <= 2 * 1500 / bucket + 1, "{} points", e.len());
        assert!(e.iter().any(|p| p[1] == 9.0), "the spike is kept");
        assert!(e.windows(2).all(|w| w[0][0] < w[1][0]), "time increases");
        assert_eq!(e.last().unwrap()[0], s.last().unwrap().time_s);
        let (lo, hi) = values
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        let (elo, ehi) = e
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
        assert_eq!((elo, ehi), (lo, hi));
        // A flat run: its first and last sample (the first lowest, the last highest).
        let flat = envelope(&samples(&[1.0; 10]), |x| x.q[2], 5);
        assert_eq!(flat.len(), 4);
        assert!(flat.windows(2).all(|w| w[0][0] < w[1][0]));
        // Few samples: every one.
        let few = samples(&values[..300]);
        assert_eq!(
            envelope(&few, |x| x.q[2], envelope_bucket(300, 700.0)).len(),
            300
        );
        // A gap (NaN: no desired value) stays a gap.
        let mut gap = values.clone();
        gap[40] = f64::NAN;
        let e = envelope(&samples(&gap), |x| x.q[2], 5);
        assert!(e.iter().any(|p| p[1].is_nan()));
    }
}
