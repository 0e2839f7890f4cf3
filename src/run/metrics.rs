//! The metrics of a run, the numbers that answer the paper's claims: tracking errors per
//! variable, peaks and recoveries after the pick and the place, hold-phase error, smoothness
//! (total variation of roll and pitch), control effort, compute time. Computed online.

use super::{ComputeStats, Recorder, RunRecord, Sample};
use crate::control::ControllerKind;
use crate::disturbance::DisturbancesFile;
use crate::frames::wrap_angle;
use crate::kinematics::idx;
use crate::math;
use crate::plant::SimStatus;
use crate::scenario::Scenario;
use crate::simulation::{
    EventRecord, MixerModel, PayloadAction, Segment, Simulation, advance_cursor,
};
use serde::Serialize;
use std::fmt::Write as _;

/// Metrics of one tracked variable.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChannelMetrics {
    /// Variable name.
    pub channel: String,
    /// Unit of the errors.
    pub unit: &'static str,
    /// RMS error over the run.
    pub rmse: f64,
    /// Largest |error|.
    pub max_error: f64,
    /// Largest |error| in the 5 s after the pick.
    pub peak_after_pick: Option<f64>,
    /// Largest |error| in the 5 s after the place.
    pub peak_after_place: Option<f64>,
    /// Time after the pick until the error stays within 1 cm / 1 degree (within 5 s), s;
    /// `None` if it never settles in that window.
    pub recovery_after_pick_s: Option<f64>,
    /// The same after the place.
    pub recovery_after_place_s: Option<f64>,
}

/// Metrics of one run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunMetrics {
    /// The controller.
    pub controller: String,
    /// How the run ended: in JSON `{"status": "completed"}` when it reached its end (the
    /// plant was still running), else `diverged` / `crashed` with their time and reason.
    #[serde(serialize_with = "serialize_run_end")]
    pub status: SimStatus,
    /// The mixer's rotor model.
    pub mixer_model: MixerModel,
    /// Per variable: the 8 coordinates and the 6 end-effector variables.
    pub channels: Vec<ChannelMetrics>,
    /// Largest tilt acos(cos(phi) cos(theta)), rad.
    pub max_tilt_rad: f64,
    /// RMS of the thrust deviation from its mean, N, and of the three moments and two joint
    /// torques, N m: the control effort.
    pub effort_rms: [f64; 6],
    /// Total variation of phi and theta (sum of |changes| at the log period), rad: lower is
    /// smoother.
    pub total_variation_phi_theta_rad: [f64; 2],
    /// Largest end-effector position error in the hold phases (no move in progress, from 2 s
    /// after each move and away from 5 s after a payload event), m.
    pub hold_ee_position_error_max_m: f64,
    /// RMS of the end-effector position error over the same hold-phase samples, m.
    pub hold_ee_position_error_rms_m: f64,
    /// Controller compute time per step, mean and 99th percentile, ns.
    pub compute_ns_mean_p99: [f64; 2],
    /// Fraction of samples with any rotor saturated.
    pub rotor_saturation_fraction: f64,
    /// RMS of the rotor speeds' rate of change between samples (over the four rotors),
    /// rad/s^2: the control effort as the motors feel it.
    pub rotor_rate_rms_rad_s2: f64,
    /// The disturbances the run flew in, as configured (absent: none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub disturbances: Option<DisturbancesFile>,
}

/// The 5 s window after a payload event: peak |error| and the recovery into the band.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct EventWindow {
    peak: Option<f64>,
    last_out: Option<f64>,
    last_in_window: Option<f64>,
}

/// How long after an event its window lasts, s.
const EVENT_WINDOW_S: f64 = 5.0;

impl EventWindow {
    fn add(&mut self, t0: f64, ti: f64, e: f64, tol: f64) {
        if ti >= t0 && ti <= t0 + EVENT_WINDOW_S {
            self.peak = Some(self.peak.map_or(e.abs(), |p: f64| p.max(e.abs())));
            if e.abs() > tol {
                self.last_out = Some(ti);
            }
            self.last_in_window = Some(ti);
        }
    }

    /// (peak, recovery time after `t0`).
    fn result(&self, t0: f64) -> (Option<f64>, Option<f64>) {
        let recovery = match (self.last_out, self.last_in_window) {
            (None, Some(_)) => Some(0.0),
            (Some(lo), Some(li)) if lo < li => Some(lo - t0),
            _ => None,
        };
        (self.peak, recovery)
    }
}

/// One tracked variable's running sums.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct ChannelAccumulator {
    sum_sq: f64,
    max_abs: f64,
    after_pick: EventWindow,
    after_place: EventWindow,
}

/// The tracked variables: the 8 coordinates, then the 6 end-effector variables.
const CHANNEL_COUNT: usize = 14;
const EE_NAMES: [&str; 6] = [
    "ee_x",
    "ee_y",
    "ee_z",
    "gripper_roll",
    "gripper_pitch",
    "gripper_yaw",
];

fn channel_name(c: usize) -> &'static str {
    if c < 8 {
        crate::control::CHANNELS[c]
    } else {
        EE_NAMES[c - 8]
    }
}

fn channel_is_angle(c: usize) -> bool {
    if c < 8 { c >= idx::PHI } else { c >= 11 }
}

/// Desired minus actual of channel `c` (angles wrapped).
fn channel_error(s: &Sample, c: usize) -> f64 {
    let (d, a) = if c < 8 {
        (s.q_desired[c], s.q[c])
    } else {
        (s.ee_desired[c - 8], s.ee[c - 8])
    };
    if channel_is_angle(c) {
        wrap_angle(d - a)
    } else {
        d - a
    }
}

/// The metrics of a run, computed online as its samples come: memory does not grow with the
/// run (two cursors over the plan's moves and the event log replace the scans over them).
/// [`metrics`] feeds it a stored run; `qms run` feeds it while running.
#[derive(Clone, Debug)]
pub struct MetricsAccumulator {
    moves: Vec<Segment>,
    disturbances: Option<DisturbancesFile>,
    move_cursor: usize,
    event_cursor: usize,
    pick_s: Option<f64>,
    place_s: Option<f64>,
    events_seen: usize,
    n: u64,
    channels: [ChannelAccumulator; CHANNEL_COUNT],
    max_tilt_rad: f64,
    thrust_mean: f64,
    thrust_m2: f64,
    sum_sq_effort: [f64; 5],
    tv: [f64; 2],
    previous_angles: Option<[f64; 2]>,
    hold_max_m: f64,
    hold_sum_sq_m2: f64,
    hold_n: u64,
    rotor_saturated: u64,
    previous_rotors: Option<(f64, [f64; 4])>,
    rotor_rate_sum_sq: f64,
    rotor_rate_n: u64,
}

impl MetricsAccumulator {
    /// An accumulator for a run of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        Self {
            disturbances: scenario.file.disturbances.clone(),
            ..Self::for_moves(&scenario.plan.segments)
        }
    }

    /// An accumulator for a run along these moves (the hold phases are outside them).
    pub fn for_moves(moves: &[Segment]) -> Self {
        Self {
            moves: moves.to_vec(),
            disturbances: None,
            move_cursor: 0,
            event_cursor: 0,
            pick_s: None,
            place_s: None,
            events_seen: 0,
            n: 0,
            channels: [ChannelAccumulator::default(); CHANNEL_COUNT],
            max_tilt_rad: 0.0,
            thrust_mean: 0.0,
            thrust_m2: 0.0,
            sum_sq_effort: [0.0; 5],
            tv: [0.0; 2],
            previous_angles: None,
            hold_max_m: 0.0,
            hold_sum_sq_m2: 0.0,
            hold_n: 0,
            rotor_saturated: 0,
            previous_rotors: None,
            rotor_rate_sum_sq: 0.0,
            rotor_rate_n: 0,
        }
    }

    /// The samples taken so far.
    pub fn samples(&self) -> u64 {
        self.n
    }

    fn see_events(&mut self, events: &[EventRecord]) {
        for e in events.iter().skip(self.events_seen) {
            match e.action {
                PayloadAction::Pick { .. } if self.pick_s.is_none() => self.pick_s = Some(e.time_s),
                PayloadAction::Place if self.place_s.is_none() => self.place_s = Some(e.time_s),
                _ => {}
            }
        }
        self.events_seen = self.events_seen.max(events.len());
    }

    /// Whether a move is in progress (or ended less than 2 s ago) at `t_s`; times only grow
    /// (a cursor: O(1) per sample, a binary search when it has far to go).
    fn moving(&mut self, t_s: f64) -> bool {
        // The moves are ordered and do not overlap, so their ends are ordered too: skip the
        // ones whose settling ended; the next is in progress if it has started.
        let settled = |g: &Segment| !(t_s < g.end_s + 2.0);
        self.move_cursor = advance_cursor(&self.moves, self.move_cursor, settled);
        self.moves
            .get(self.move_cursor)
            .is_some_and(|g| t_s >= g.start_s)
    }

    /// Whether `t_s` is within 5 s after a payload event; times only grow.
    fn near_event(&mut self, t_s: f64, events: &[EventRecord]) -> bool {
        let over = |e: &EventRecord| !(t_s < e.time_s + EVENT_WINDOW_S);
        self.event_cursor = advance_cursor(events, self.event_cursor, over);
        events
            .get(self.event_cursor)
            .is_some_and(|e| t_s >= e.time_s)
    }

    /// Take one sample; `events` is the event log so far.
    pub fn add(&mut self, s: &Sample, events: &[EventRecord]) {
        self.see_events(events);
        self.n += 1;
        let deg = 1f64.to_radians();
        let ti = s.time_s;
        for c in 0..CHANNEL_COUNT {
            let e = channel_error(s, c);
            let tol = if channel_is_angle(c) { deg } else { 0.01 };
            let acc = &mut self.channels[c];
            acc.sum_sq += e * e;
            acc.max_abs = acc.max_abs.max(e.abs());
            if let Some(t0) = self.pick_s {
                acc.after_pick.add(t0, ti, e, tol);
            }
            if let Some(t0) = self.place_s {
                acc.after_place.add(t0, ti, e, tol);
            }
        }
        let tilt =
            math::acos((math::cos(s.q[idx::PHI]) * math::cos(s.q[idx::THETA])).clamp(-1.0, 1.0));
        self.max_tilt_rad = self.max_tilt_rad.max(tilt);
        // Welford's running mean and squared deviation of the thrust.
        let delta = s.thrust_n - self.thrust_mean;
        self.thrust_mean += delta / self.n as f64;
        self.thrust_m2 += delta * (s.thrust_n - self.thrust_mean);
        let effort = [
            s.moments_nm[0],
            s.moments_nm[1],
            s.moments_nm[2],
            s.joint_torques_nm[0],
            s.joint_torques_nm[1],
        ];
        for (sum, v) in self.sum_sq_effort.iter_mut().zip(effort) {
            *sum += v * v;
        }
        let angles = [s.q[idx::PHI], s.q[idx::THETA]];
        if let Some(prev) = self.previous_angles {
            for i in 0..2 {
                self.tv[i] += (angles[i] - prev[i]).abs();
            }
        }
        self.previous_angles = Some(angles);
        let moving = self.moving(ti);
        let near_event = self.near_event(ti, events);
        if ti >= 2.0 && !moving && !near_event {
            let d = [
                s.ee_desired[0] - s.ee[0],
                s.ee_desired[1] - s.ee[1],
                s.ee_desired[2] - s.ee[2],
            ];
            let e2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            self.hold_max_m = self.hold_max_m.max(e2.sqrt());
            self.hold_sum_sq_m2 += e2;
            self.hold_n += 1;
        }
        if s.saturated[0] {
            self.rotor_saturated += 1;
        }
        if let Some((t0, w0)) = self.previous_rotors
            && ti > t0
        {
            let dt = ti - t0;
            for (w, w_prev) in s.rotor_speeds_rad_s.iter().zip(w0) {
                let rate = (w - w_prev) / dt;
                self.rotor_rate_sum_sq += rate * rate;
            }
            self.rotor_rate_n += 4;
        }
        self.previous_rotors = Some((ti, s.rotor_speeds_rad_s));
    }

    /// The metrics of the samples taken.
    pub fn finish(
        &self,
        kind: ControllerKind,
        status: &SimStatus,
        mixer_model: &MixerModel,
        compute: &ComputeStats,
    ) -> RunMetrics {
        let n = self.n.max(1) as f64;
        let channels = (0..CHANNEL_COUNT)
            .map(|c| {
                let acc = &self.channels[c];
                let (pp, rp) = self
                    .pick_s
                    .map_or((None, None), |t0| acc.after_pick.result(t0));
                let (pl, rl) = self
                    .place_s
                    .map_or((None, None), |t0| acc.after_place.result(t0));
                ChannelMetrics {
                    channel: channel_name(c).to_owned(),
                    unit: if channel_is_angle(c) { "rad" } else { "m" },
                    rmse: (acc.sum_sq / n).sqrt(),
                    max_error: acc.max_abs,
                    peak_after_pick: pp,
                    peak_after_place: pl,
                    recovery_after_pick_s: rp,
                    recovery_after_place_s: rl,
                }
            })
            .collect();
        let rms = |sum: f64| (sum / n).sqrt();
        RunMetrics {
            controller: kind.name().to_owned(),
            status: status.clone(),
            mixer_model: mixer_model.clone(),
            channels,
            max_tilt_rad: self.max_tilt_rad,
            effort_rms: [
                rms(self.thrust_m2),
                rms(self.sum_sq_effort[0]),
                rms(self.sum_sq_effort[1]),
                rms(self.sum_sq_effort[2]),
                rms(self.sum_sq_effort[3]),
                rms(self.sum_sq_effort[4]),
            ],
            total_variation_phi_theta_rad: self.tv,
            hold_ee_position_error_max_m: self.hold_max_m,
            hold_ee_position_error_rms_m: (self.hold_sum_sq_m2 / self.hold_n.max(1) as f64).sqrt(),
            compute_ns_mean_p99: [compute.mean_ns(), compute.quantile_ns(0.99)],
            rotor_saturation_fraction: self.rotor_saturated as f64 / n,
            rotor_rate_rms_rad_s2: (self.rotor_rate_sum_sq / self.rotor_rate_n.max(1) as f64)
                .sqrt(),
            disturbances: self.disturbances.clone(),
        }
    }
}

impl Recorder for MetricsAccumulator {
    fn record(&mut self, sample: &Sample, events: &[EventRecord]) {
        self.add(sample, events);
    }
}

/// The metrics of a stored run of `scenario` (the same accumulator `qms run` uses online).
pub fn metrics(scenario: &Scenario, record: &RunRecord) -> RunMetrics {
    let mut acc = MetricsAccumulator::new(scenario);
    for s in &record.samples {
        acc.add(s, &record.events);
    }
    acc.finish(
        record.kind,
        &record.status,
        &record.mixer_model,
        &record.compute,
    )
}

fn opt(v: Option<f64>, scale: f64, digits: usize) -> String {
    v.map_or("-".to_owned(), |x| format!("{:.*}", digits, x * scale))
}

/// The metrics as Markdown: a comparison table, then one table per controller.
pub fn metrics_markdown(scenario_name: &str, all: &[RunMetrics]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# QMS run metrics: {scenario_name}\n");
    let _ = writeln!(
        s,
        "Errors are desired minus actual. Positions in mm, angles in degrees. Peaks and recoveries are over the 5 s after the event; recovery is the time until the error stays within 1 cm / 1 degree (`-`: not within 5 s).\n"
    );
    let _ = writeln!(s, "## Comparison\n");
    let _ = writeln!(
        s,
        "| controller | status | mixer model | hold EE error max (mm) | max tilt (deg) | TV phi (rad) | TV theta (rad) | thrust RMS dev (N) | tau_a1 RMS (N m) | tau_a2 RMS (N m) | compute mean (ns) | compute p99 (ns) |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for m in all {
        let status = match &m.status {
            SimStatus::Running => "completed".to_owned(),
            SimStatus::Diverged { time_s, .. } => format!("diverged at {time_s:.2} s"),
            SimStatus::Crashed { time_s, .. } => format!("crashed at {time_s:.2} s"),
        };
        let mixer = match m.mixer_model {
            MixerModel::Plant => "plant",
            MixerModel::Given { .. } => "given (identified)",
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.3} | {:.3} | {:.3} | {:.4} | {:.4} | {:.4} | {:.0} | {:.0} |",
            m.controller.to_uppercase(),
            status,
            mixer,
            m.hold_ee_position_error_max_m * 1e3,
            m.max_tilt_rad.to_degrees(),
            m.total_variation_phi_theta_rad[0],
            m.total_variation_phi_theta_rad[1],
            m.effort_rms[0],
            m.effort_rms[1],
            m.effort_rms[2],
            m.compute_ns_mean_p99[0],
            m.compute_ns_mean_p99[1],
        );
    }
    for m in all {
        let _ = writeln!(s, "\n## {}\n", m.controller.to_uppercase());
        let _ = writeln!(
            s,
            "| variable | RMSE | max error | peak after pick | recovery after pick (s) | peak after place | recovery after place (s) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for c in &m.channels {
            let (scale, unit, d) = if c.unit == "m" {
                (1e3, "mm", 2)
            } else {
                (180.0 / std::f64::consts::PI, "deg", 3)
            };
            let _ = writeln!(
                s,
                "| {} ({unit}) | {:.*} | {:.*} | {} | {} | {} | {} |",
                c.channel,
                d,
                c.rmse * scale,
                d,
                c.max_error * scale,
                opt(c.peak_after_pick, scale, d),
                opt(c.recovery_after_pick_s, 1.0, 2),
                opt(c.peak_after_place, scale, d),
                opt(c.recovery_after_place_s, 1.0, 2),
            );
        }
    }
    s
}

/// A run's end in JSON: a plant still running at the end of the run completed it.
fn serialize_run_end<S: serde::Serializer>(status: &SimStatus, ser: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    match status {
        SimStatus::Running => {
            let mut map = ser.serialize_map(Some(1))?;
            map.serialize_entry("status", "completed")?;
            map.end()
        }
        other => other.serialize(ser),
    }
}

/// A whole run with its metrics computed as it goes and nothing else kept: the cost of one
/// robustness-sweep run, and the closed loop that the speed benchmarks time (criterion's
/// `paper_scenario_100s_with_metrics`, `qms bench`, the wasm core in Node and the page's
/// `?bench`).
pub fn run_with_metrics(scenario: &Scenario, sim: &Simulation) -> RunMetrics {
    let mut acc = MetricsAccumulator::new(scenario);
    let out = super::run_with(sim, false, &mut acc);
    acc.finish(out.kind, &out.status, &out.mixer_model, &out.compute)
}
