//! Headless runs of a scenario: the recorded samples, the CSV, and the metrics that answer
//! the paper's claims with numbers.

use crate::control::ControllerKind;
use crate::frames::wrap_angle;
use crate::kinematics::idx;
use crate::plant::SimStatus;
use crate::scenario::Scenario;
use crate::simulation::{EventRecord, MixerModel, PayloadAction, SimState, Simulation};
use serde::Serialize;
use std::fmt::Write as _;

/// One recorded instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Desired q (phi, theta: what the X/Y laws asked for).
    pub q_desired: [f64; 8],
    /// Actual q.
    pub q: [f64; 8],
    /// Desired end-effector (x, y, z, roll, pitch, yaw).
    pub ee_desired: [f64; 6],
    /// Actual end-effector (x, y, z, roll, pitch, yaw).
    pub ee: [f64; 6],
    /// Actual rotor speeds, rad/s.
    pub rotor_speeds_rad_s: [f64; 4],
    /// Commanded thrust, N.
    pub thrust_n: f64,
    /// Commanded moments, N m.
    pub moments_nm: [f64; 3],
    /// Applied joint torques (after the servo limits), N m.
    pub joint_torques_nm: [f64; 2],
    /// Payload in the gripper, kg.
    pub payload_kg: f64,
    /// Saturation: any rotor, servo 1, servo 2, tilt limit.
    pub saturated: [bool; 4],
    /// Each channel's compensation signal (RIC u_k, FMRLC p).
    pub compensation: [f64; 8],
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct RunRecord {
    /// The controller.
    pub kind: ControllerKind,
    /// The samples at the log period.
    pub samples: Vec<Sample>,
    /// What the payload events did.
    pub events: Vec<EventRecord>,
    /// How the run ended.
    pub status: SimStatus,
    /// Wall-clock time of each controller step, ns (not part of the CSV: it is not
    /// deterministic).
    pub control_times_ns: Vec<f64>,
    /// The mixer's rotor model.
    pub mixer_model: MixerModel,
}

/// The sample of the current state.
pub fn sample_of(sim: &Simulation, s: &SimState) -> Sample {
    let ee = sim.ee_actual(s);
    let ee_d = sim.ee_desired(s);
    let six = |e: &crate::kinematics::EePose| {
        [
            e.position[0],
            e.position[1],
            e.position[2],
            e.gripper_rpy[0],
            e.gripper_rpy[1],
            e.gripper_rpy[2],
        ]
    };
    let lim = sim.plant.params().arm.joint1_max_torque_n_m;
    let lim2 = sim.plant.params().arm.joint2_max_torque_n_m;
    let tm = s.output.joint_torques_nm;
    Sample {
        time_s: s.plant.time_s,
        q_desired: sim.q_desired(s),
        q: s.plant.q,
        ee_desired: six(&ee_d),
        ee: six(&ee),
        rotor_speeds_rad_s: s.plant.rotor_speeds_rad_s,
        thrust_n: s.output.thrust_n,
        moments_nm: s.output.moments_nm,
        joint_torques_nm: [tm[0].clamp(-lim, lim), tm[1].clamp(-lim2, lim2)],
        payload_kg: s.plant.payload_kg,
        saturated: [
            s.mixer_output.any_saturated() || s.saturation.rotors.iter().any(|&x| x),
            s.saturation.joints[0],
            s.saturation.joints[1],
            s.output.tilt_limited,
        ],
        compensation: s.output.compensation,
    }
}

/// Run a scenario with one controller. `time_control` measures each controller step's
/// wall-clock time (native only).
pub fn run(
    scenario: &Scenario,
    kind: ControllerKind,
    sim: &Simulation,
    time_control: bool,
) -> RunRecord {
    let mut s = sim.initial_state(scenario.start_state());
    let total = scenario.total_steps();
    let log_every = scenario.log_every();
    let mut samples = Vec::with_capacity((total / log_every + 2) as usize);
    let mut times = Vec::new();
    for k in 0..total {
        if !s.plant.status.is_running() {
            break;
        }
        sim.fire_events(&mut s);
        if sim.control_due(&s) {
            if time_control {
                let t0 = std::time::Instant::now();
                sim.control(&mut s);
                times.push(t0.elapsed().as_nanos() as f64);
            } else {
                sim.control(&mut s);
            }
        }
        if k % log_every == 0 {
            samples.push(sample_of(sim, &s));
        }
        sim.advance(&mut s);
    }
    samples.push(sample_of(sim, &s));
    RunRecord {
        kind,
        samples,
        events: s.event_log,
        status: s.plant.status,
        control_times_ns: times,
        mixer_model: sim.mixer_model.clone(),
    }
}

/// The CSV column names.
pub fn csv_header() -> String {
    let mut cols: Vec<String> = vec!["time_s".into()];
    let units = ["m", "m", "m", "rad", "rad", "rad", "rad", "rad"];
    for (c, u) in crate::control::CHANNELS.iter().zip(units) {
        cols.push(format!("{}_desired_{u}", c.to_lowercase()));
        cols.push(format!("{}_{u}", c.to_lowercase()));
    }
    for (n, u) in [
        ("ee_x", "m"),
        ("ee_y", "m"),
        ("ee_z", "m"),
        ("gripper_roll", "rad"),
        ("gripper_pitch", "rad"),
        ("gripper_yaw", "rad"),
    ] {
        cols.push(format!("{n}_desired_{u}"));
        cols.push(format!("{n}_{u}"));
    }
    for i in 1..=4 {
        cols.push(format!("rotor{i}_speed_rad_s"));
    }
    cols.push("thrust_n".into());
    for n in ["tau_a1_nm", "tau_a2_nm", "tau_a3_nm", "tm1_nm", "tm2_nm"] {
        cols.push(n.into());
    }
    cols.push("payload_kg".into());
    for n in ["sat_rotors", "sat_joint1", "sat_joint2", "sat_tilt"] {
        cols.push(n.into());
    }
    for c in crate::control::CHANNELS {
        cols.push(format!("compensation_{}", c.to_lowercase()));
    }
    cols.join(",")
}

/// The run as CSV (deterministic: the same run gives the same bytes).
pub fn to_csv(record: &RunRecord) -> String {
    let mut out = csv_header();
    out.push('\n');
    for s in &record.samples {
        let mut row = String::with_capacity(1024);
        let _ = write!(row, "{}", s.time_s);
        for c in 0..8 {
            let _ = write!(row, ",{},{}", s.q_desired[c], s.q[c]);
        }
        for c in 0..6 {
            let _ = write!(row, ",{},{}", s.ee_desired[c], s.ee[c]);
        }
        for w in s.rotor_speeds_rad_s {
            let _ = write!(row, ",{w}");
        }
        let _ = write!(row, ",{}", s.thrust_n);
        for m in s.moments_nm {
            let _ = write!(row, ",{m}");
        }
        for t in s.joint_torques_nm {
            let _ = write!(row, ",{t}");
        }
        let _ = write!(row, ",{}", s.payload_kg);
        for b in s.saturated {
            let _ = write!(row, ",{}", u8::from(b));
        }
        for c in s.compensation {
            let _ = write!(row, ",{c}");
        }
        out.push_str(&row);
        out.push('\n');
    }
    out
}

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
    /// How the run ended.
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
    /// Controller compute time per step, mean and 99th percentile, ns.
    pub compute_ns_mean_p99: [f64; 2],
    /// Fraction of samples with any rotor saturated.
    pub rotor_saturation_fraction: f64,
}

fn peak_and_recovery(t: &[f64], err: &[f64], t0: f64, tol: f64) -> (Option<f64>, Option<f64>) {
    let window = 5.0;
    let mut peak: Option<f64> = None;
    let mut last_out: Option<f64> = None;
    let mut last_in_window = None;
    for (ti, e) in t.iter().zip(err) {
        if *ti >= t0 && *ti <= t0 + window {
            peak = Some(peak.map_or(e.abs(), |p: f64| p.max(e.abs())));
            if e.abs() > tol {
                last_out = Some(*ti);
            }
            last_in_window = Some(*ti);
        }
    }
    let recovery = match (last_out, last_in_window) {
        (None, Some(_)) => Some(0.0),
        (Some(lo), Some(li)) if lo < li => Some(lo - t0),
        _ => None,
    };
    (peak, recovery)
}

/// Compute the metrics of a run for the scenario it came from.
pub fn metrics(scenario: &Scenario, record: &RunRecord) -> RunMetrics {
    let s = &record.samples;
    let t: Vec<f64> = s.iter().map(|x| x.time_s).collect();
    let pick = record
        .events
        .iter()
        .find(|e| matches!(e.action, PayloadAction::Pick { .. }))
        .map(|e| e.time_s);
    let place = record
        .events
        .iter()
        .find(|e| matches!(e.action, PayloadAction::Place))
        .map(|e| e.time_s);
    let mut channels = Vec::new();
    let mut push = |name: &str, unit: &'static str, tol: f64, err: Vec<f64>| {
        let n = err.len().max(1) as f64;
        let rmse = (err.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
        let max_error = err.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let (pp, rp) = pick.map_or((None, None), |t0| peak_and_recovery(&t, &err, t0, tol));
        let (pl, rl) = place.map_or((None, None), |t0| peak_and_recovery(&t, &err, t0, tol));
        channels.push(ChannelMetrics {
            channel: name.to_owned(),
            unit,
            rmse,
            max_error,
            peak_after_pick: pp,
            peak_after_place: pl,
            recovery_after_pick_s: rp,
            recovery_after_place_s: rl,
        });
    };
    let deg = 1f64.to_radians();
    // Desired minus actual for each recorded variable; angles wrapped, 1 degree or 1 cm bands.
    let mut channel = |name: &str, angle: bool, pick: &dyn Fn(&Sample) -> (f64, f64)| {
        let err: Vec<f64> = s
            .iter()
            .map(|x| {
                let (d, a) = pick(x);
                if angle { wrap_angle(d - a) } else { d - a }
            })
            .collect();
        let (unit, tol) = if angle { ("rad", deg) } else { ("m", 0.01) };
        push(name, unit, tol, err);
    };
    for (c, name) in crate::control::CHANNELS.iter().enumerate() {
        channel(name, c >= idx::PHI, &|x| (x.q_desired[c], x.q[c]));
    }
    const EE: [&str; 6] = [
        "ee_x",
        "ee_y",
        "ee_z",
        "gripper_roll",
        "gripper_pitch",
        "gripper_yaw",
    ];
    for (c, name) in EE.iter().enumerate() {
        channel(name, c >= 3, &|x| (x.ee_desired[c], x.ee[c]));
    }
    let max_tilt_rad = s.iter().fold(0.0f64, |m, x| {
        m.max(
            (x.q[idx::PHI].cos() * x.q[idx::THETA].cos())
                .clamp(-1.0, 1.0)
                .acos(),
        )
    });
    let n = s.len().max(1) as f64;
    let mean_t = s.iter().map(|x| x.thrust_n).sum::<f64>() / n;
    let rms = |f: &dyn Fn(&Sample) -> f64| (s.iter().map(|x| f(x).powi(2)).sum::<f64>() / n).sqrt();
    let effort_rms = [
        rms(&|x| x.thrust_n - mean_t),
        rms(&|x| x.moments_nm[0]),
        rms(&|x| x.moments_nm[1]),
        rms(&|x| x.moments_nm[2]),
        rms(&|x| x.joint_torques_nm[0]),
        rms(&|x| x.joint_torques_nm[1]),
    ];
    let tv = |c: usize| {
        s.windows(2)
            .map(|w| (w[1].q[c] - w[0].q[c]).abs())
            .sum::<f64>()
    };
    // Hold phases.
    let moving = |ti: f64| {
        scenario
            .plan
            .segments
            .iter()
            .any(|g| ti >= g.start_s && ti < g.end_s + 2.0)
    };
    let near_event = |ti: f64| {
        record
            .events
            .iter()
            .any(|e| ti >= e.time_s && ti < e.time_s + 5.0)
    };
    let hold_ee_position_error_max_m = s
        .iter()
        .filter(|x| x.time_s >= 2.0 && !moving(x.time_s) && !near_event(x.time_s))
        .map(|x| {
            ((x.ee_desired[0] - x.ee[0]).powi(2)
                + (x.ee_desired[1] - x.ee[1]).powi(2)
                + (x.ee_desired[2] - x.ee[2]).powi(2))
            .sqrt()
        })
        .fold(0.0, f64::max);
    let mut times = record.control_times_ns.clone();
    times.sort_by(f64::total_cmp);
    let compute = if times.is_empty() {
        [0.0, 0.0]
    } else {
        let mean = times.iter().sum::<f64>() / times.len() as f64;
        let p99 = times[((times.len() as f64 * 0.99) as usize).min(times.len() - 1)];
        [mean, p99]
    };
    RunMetrics {
        controller: record.kind.name().to_owned(),
        status: record.status.clone(),
        mixer_model: record.mixer_model.clone(),
        channels,
        max_tilt_rad,
        effort_rms,
        total_variation_phi_theta_rad: [tv(idx::PHI), tv(idx::THETA)],
        hold_ee_position_error_max_m,
        compute_ns_mean_p99: compute,
        rotor_saturation_fraction: s.iter().filter(|x| x.saturated[0]).count() as f64 / n,
    }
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
