//! The complete check of a scenario file, one small check per section, in the file's order:
//! the parameters, the controller, the rates and the duration, the start, the waypoints
//! (each through the inverse kinematics), the payload events, the gain overrides, the cascade,
//! the mixer, the disturbances, and the plant scaled by the uncertainty. Each returns the first
//! problem it finds as an [`InputError`] naming the field; the loader adds the file and line.

use super::{CascadeOverride, EventSpec, MixerOverride, Rates, Scenario, ScenarioFile, Start};
use super::{FmrlcOverride, RicOverride, Waypoint, joint_inertias_at_home};
use crate::control::{
    CHANNELS, CascadeSettings, ControllerKind, FmrlcConfig, PidGains, RicConfig, Se3Gains,
};
use crate::frames::Vec3;
use crate::input::InputError;
use crate::kinematics::{Q, idx};
use crate::plant::Plant;
use crate::simulation::{PayloadAction, PayloadEvent, ReferencePlan};
use std::collections::BTreeMap;

/// Check a parsed file; the first problem found is returned.
pub(super) fn scenario(file: ScenarioFile) -> Result<Scenario, InputError> {
    if let Some(first) = file.params.validate().into_iter().next() {
        return Err(first.within("params"));
    }
    if let Some(v) = &file.vehicle {
        crate::vehicle::check_closed_loop_named(v).map_err(|m| InputError::field("vehicle", m))?;
    }
    let controller = controller(&file.controller)?;
    rates(file.duration_s, &file.rates)?;
    start_numbers(&file.start)?;
    let plant = Plant::new(file.params.clone()).map_err(|mut v| v.remove(0))?;
    let start_q = start_pose(&plant, &file.start)?;
    let plan = waypoints(&plant, &file.waypoints, start_q, file.duration_s)?;
    let events = events(&file.events, file.duration_s)?;
    let ric = ric(
        &file.ric,
        RicConfig::table2(joint_inertias_at_home(&file.params)),
    )?;
    let fmrlc = fmrlc(&file.fmrlc, FmrlcConfig::tuned())?;
    let (se3, pid) = (file.se3, file.pid);
    let value = |mut g: Se3Gains, n: &str| g.slot_mut(n).map_or(f64::NAN, |v| *v);
    baseline(
        "se3",
        &Se3Gains::NAMES,
        |n| value(se3, n),
        Se3Gains::must_be_positive,
    )?;
    let value = |mut g: PidGains, n: &str| g.slot_mut(n).map_or(f64::NAN, |v| *v);
    baseline(
        "pid",
        &PidGains::NAMES,
        |n| value(pid, n),
        PidGains::must_be_positive,
    )?;
    let cascade = cascade(&file.cascade, &plant, file.params.environment.gravity_m_s2)?;
    mixer(file.mixer.as_ref())?;
    let disturbances = match &file.disturbances {
        None => None,
        Some(d) => Some(
            d.check(file.duration_s, file.rates.plant_dt_s)
                .map_err(|e| e.within("disturbances"))?,
        ),
    };
    let scenario = Scenario {
        file,
        controller,
        plan,
        events,
        ric,
        fmrlc,
        se3,
        pid,
        cascade,
        disturbances,
    };
    if let Some(first) = scenario.plant_params().validate().into_iter().next() {
        return Err(InputError::field(
            "disturbances.uncertainty",
            format!(
                "the scaled plant is not valid: {}: {}",
                first.field_path(),
                first.message
            ),
        ));
    }
    Ok(scenario)
}

/// The first of a section's problems, if any.
fn first(problems: Vec<InputError>) -> Result<(), InputError> {
    problems.into_iter().next().map_or(Ok(()), Err)
}

fn positive(problems: &mut Vec<InputError>, name: &str, v: f64) {
    if !(v.is_finite() && v > 0.0) {
        problems.push(InputError::field(
            name,
            format!("must be a finite number > 0, got {v}"),
        ));
    }
}

fn finite_all(problems: &mut Vec<InputError>, name: &str, v: &[f64]) {
    for (i, x) in v.iter().enumerate() {
        if !x.is_finite() {
            problems.push(InputError::field(
                format!("{name}[{i}]"),
                format!("must be a finite number, got {x}"),
            ));
        }
    }
}

/// `controller`: a known name.
fn controller(name: &str) -> Result<ControllerKind, InputError> {
    ControllerKind::parse(name).ok_or_else(|| {
        InputError::field(
            "controller",
            format!(
                "unknown controller `{name}` (allowed: {})",
                ControllerKind::names()
            ),
        )
    })
}

/// `duration_s` and `[rates]`: positive; the plant step small enough for RK4; the other
/// periods whole multiples of it; not more than 1e9 plant steps.
fn rates(duration_s: f64, r: &Rates) -> Result<(), InputError> {
    let mut e = Vec::new();
    positive(&mut e, "duration_s", duration_s);
    positive(&mut e, "rates.plant_dt_s", r.plant_dt_s);
    positive(&mut e, "rates.ric_dt_s", r.ric_dt_s);
    positive(&mut e, "rates.fmrlc_dt_s", r.fmrlc_dt_s);
    positive(&mut e, "rates.se3_dt_s", r.se3_dt_s);
    positive(&mut e, "rates.pid_dt_s", r.pid_dt_s);
    positive(&mut e, "rates.log_dt_s", r.log_dt_s);
    first(e)?;
    if r.plant_dt_s > 0.01 {
        return Err(InputError::field(
            "rates.plant_dt_s",
            format!(
                "must be at most 0.01 s for RK4 on this plant, got {}",
                r.plant_dt_s
            ),
        ));
    }
    for (name, dt) in [
        ("rates.ric_dt_s", r.ric_dt_s),
        ("rates.fmrlc_dt_s", r.fmrlc_dt_s),
        ("rates.se3_dt_s", r.se3_dt_s),
        ("rates.pid_dt_s", r.pid_dt_s),
        ("rates.log_dt_s", r.log_dt_s),
    ] {
        let n = dt / r.plant_dt_s;
        if n < 1.0 - 1e-9 || (n - n.round()).abs() > 1e-6 {
            return Err(InputError::field(
                name,
                format!(
                    "must be a whole multiple (>= 1) of rates.plant_dt_s = {} s, got {dt}",
                    r.plant_dt_s
                ),
            ));
        }
    }
    if duration_s / r.plant_dt_s > 1e9 {
        return Err(InputError::field(
            "duration_s",
            "needs more than 1e9 plant steps: shorten it or enlarge rates.plant_dt_s",
        ));
    }
    Ok(())
}

/// `[start]`'s numbers: finite.
fn start_numbers(s: &Start) -> Result<(), InputError> {
    let mut e = Vec::new();
    finite_all(&mut e, "start.position_m", &s.position_m);
    finite_all(&mut e, "start.yaw_rad", &[s.yaw_rad]);
    finite_all(&mut e, "start.theta1_rad", &[s.theta1_rad]);
    finite_all(&mut e, "start.theta2_rad", &[s.theta2_rad]);
    first(e)
}

/// `[start]`'s pose: within the joint limits and above the ground. Returns its `q`.
fn start_pose(plant: &Plant, s: &Start) -> Result<Q, InputError> {
    let geometry = plant.multibody.geometry;
    let start_q = [
        s.position_m[0],
        s.position_m[1],
        s.position_m[2],
        0.0,
        0.0,
        s.yaw_rad,
        s.theta1_rad,
        s.theta2_rad,
    ];
    if !geometry.within_limits(s.theta1_rad, s.theta2_rad) {
        return Err(InputError::field(
            "start.theta1_rad",
            format!(
                "the start joints ({}, {}) rad are outside the joint limits theta1 in [{}, {}], theta2 in [{}, {}]",
                s.theta1_rad,
                s.theta2_rad,
                geometry.joint1_limits_rad.0,
                geometry.joint1_limits_rad.1,
                geometry.joint2_limits_rad.0,
                geometry.joint2_limits_rad.1
            ),
        ));
    }
    if let Some(why) = plant.ground_contact(&start_q) {
        return Err(InputError::field(
            "start.position_m",
            format!("the start pose is on or below the ground: {why}"),
        ));
    }
    Ok(start_q)
}

/// `[[waypoints]]`: finite, in time order within the run, each pose reachable with the arm
/// below the body and the vehicle above the ground. Returns the reference plan.
fn waypoints(
    plant: &Plant,
    waypoints: &[Waypoint],
    start_q: Q,
    duration_s: f64,
) -> Result<ReferencePlan, InputError> {
    let geometry = plant.multibody.geometry;
    let mut plan = ReferencePlan::hold([
        start_q[idx::X],
        start_q[idx::Y],
        start_q[idx::Z],
        start_q[idx::PSI],
        start_q[idx::THETA1],
        start_q[idx::THETA2],
    ]);
    let mut prev_end = 0.0;
    for (i, w) in waypoints.iter().enumerate() {
        let f = |name: &str| format!("waypoints[{i}].{name}");
        let mut e = Vec::new();
        finite_all(&mut e, &f("ee_position_m"), &w.ee_position_m);
        finite_all(&mut e, &f("gripper_rpy_rad"), &w.gripper_rpy_rad);
        if !(w.start_s.is_finite() && w.start_s >= prev_end) {
            e.push(InputError::field(
                f("start_s"),
                format!(
                    "must be a finite time at or after the previous move's end ({prev_end} s), got {}",
                    w.start_s
                ),
            ));
        } else if !(w.end_s.is_finite() && w.end_s > w.start_s) {
            e.push(InputError::field(
                f("end_s"),
                format!(
                    "must be later than start_s ({} s), got {}",
                    w.start_s, w.end_s
                ),
            ));
        } else if w.end_s > duration_s {
            e.push(InputError::field(
                f("end_s"),
                format!(
                    "must be within the run (duration_s = {duration_s} s), got {}",
                    w.end_s
                ),
            ));
        }
        first(e)?;
        let ik = geometry
            .inverse_gripper(
                &Vec3::from(w.ee_position_m),
                w.gripper_rpy_rad,
                Some(plan.last_target()[3]),
            )
            .map_err(|err| InputError::field(f("gripper_rpy_rad"), err.to_string()))?;
        let sol = ik.chosen_solution().ok_or_else(|| {
            InputError::field(
                f("gripper_rpy_rad"),
                format!(
                    "the pose is not reachable: {}",
                    ik.reason.clone().unwrap_or_default()
                ),
            )
        })?;
        if let Some(why) = plant.ground_contact(&sol.full_q()) {
            return Err(InputError::field(
                f("ee_position_m"),
                format!("reaching this pose puts the vehicle into the ground: {why}"),
            ));
        }
        plan.push_move(w.start_s, w.end_s, sol.q);
        prev_end = w.end_s;
    }
    Ok(plan)
}

/// `[[events]]`: in time order within the run, picks with a positive mass, a place only
/// while holding and a pick only while empty.
fn events(specs: &[EventSpec], duration_s: f64) -> Result<Vec<PayloadEvent>, InputError> {
    let mut events = Vec::new();
    let mut holding = false;
    let mut prev_t = 0.0;
    for (i, ev) in specs.iter().enumerate() {
        let f = |name: &str| format!("events[{i}].{name}");
        if !(ev.time_s.is_finite() && ev.time_s >= prev_t && ev.time_s <= duration_s) {
            return Err(InputError::field(
                f("time_s"),
                format!(
                    "must be a time in [{prev_t}, {duration_s}] s (events in time order, within the run), got {}",
                    ev.time_s
                ),
            ));
        }
        let action = match (ev.action.as_str(), ev.mass_kg) {
            ("pick", Some(m)) if m.is_finite() && m > 0.0 => {
                if holding {
                    return Err(InputError::field(
                        f("action"),
                        "a pick while the gripper already holds a payload",
                    ));
                }
                holding = true;
                PayloadAction::Pick { mass_kg: m }
            }
            ("pick", Some(m)) => {
                return Err(InputError::field(
                    f("mass_kg"),
                    format!("must be a finite number > 0 kg, got {m}"),
                ));
            }
            ("pick", None) => {
                return Err(InputError::field(
                    f("mass_kg"),
                    "a pick needs the payload's mass_kg (> 0)",
                ));
            }
            ("place", None) => {
                if !holding {
                    return Err(InputError::field(
                        f("action"),
                        "a place while the gripper holds nothing",
                    ));
                }
                holding = false;
                PayloadAction::Place
            }
            ("place", Some(_)) => {
                return Err(InputError::field(f("mass_kg"), "a place takes no mass_kg"));
            }
            (other, _) => {
                return Err(InputError::field(
                    f("action"),
                    format!("unknown action `{other}` (allowed: pick, place)"),
                ));
            }
        };
        events.push(PayloadEvent {
            time_s: ev.time_s,
            action,
        });
        prev_t = ev.time_s;
    }
    Ok(events)
}

/// A channel's name in a gain section (`[ric.theta1]`): one of `CHANNELS`, any case.
fn channel(section: &str, name: &str) -> Result<usize, InputError> {
    CHANNELS
        .iter()
        .position(|c| c.eq_ignore_ascii_case(name))
        .ok_or_else(|| {
            InputError::field(
                format!("{section}.{name}"),
                format!("unknown channel (allowed: {})", CHANNELS.join(", ")),
            )
        })
}

/// Write a section's given gains into their slots: each finite, and > 0 where `positive`
/// (else >= 0).
fn set_gains(
    section: &str,
    channel: &str,
    gains: Vec<(&str, &mut f64, Option<f64>, bool)>,
) -> Result<(), InputError> {
    for (key, slot, value, positive) in gains {
        if let Some(v) = value {
            let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                return Err(InputError::field(
                    format!("{section}.{channel}.{key}"),
                    format!(
                        "must be a finite number {} 0, got {v}",
                        if positive { ">" } else { ">=" }
                    ),
                ));
            }
            *slot = v;
        }
    }
    Ok(())
}

/// `[ric.CHANNEL]` overrides on the defaults.
fn ric(
    overrides: &BTreeMap<String, RicOverride>,
    mut ric: RicConfig,
) -> Result<RicConfig, InputError> {
    for (name, o) in overrides {
        let g = &mut ric.gains[channel("ric", name)?];
        set_gains(
            "ric",
            name,
            vec![
                ("kp", &mut g.kp, o.kp, false),
                ("kd", &mut g.kd, o.kd, false),
                ("kp_i", &mut g.kp_i, o.kp_i, false),
                ("kd_i", &mut g.kd_i, o.kd_i, false),
                ("ki_i", &mut g.ki_i, o.ki_i, false),
                ("tau_c", &mut g.tau_c, o.tau_c, true),
            ],
        )?;
    }
    Ok(ric)
}

/// `[fmrlc.CHANNEL]` overrides on the defaults.
fn fmrlc(
    overrides: &BTreeMap<String, FmrlcOverride>,
    mut fmrlc: FmrlcConfig,
) -> Result<FmrlcConfig, InputError> {
    for (name, o) in overrides {
        let g = &mut fmrlc.gains[channel("fmrlc", name)?];
        set_gains(
            "fmrlc",
            name,
            vec![
                ("g_e", &mut g.g_e, o.g_e, true),
                ("g_c", &mut g.g_c, o.g_c, true),
                ("g_u", &mut g.g_u, o.g_u, true),
                ("g_ye", &mut g.g_ye, o.g_ye, true),
                ("g_yc", &mut g.g_yc, o.g_yc, true),
                ("g_p", &mut g.g_p, o.g_p, false),
                ("omega_m_rad_s", &mut g.omega_m_rad_s, o.omega_m_rad_s, true),
                ("zeta_m", &mut g.zeta_m, o.zeta_m, true),
            ],
        )?;
    }
    Ok(fmrlc)
}

/// `[se3]`, `[pid]`: every gain finite, and > 0 where the law needs it (else >= 0).
fn baseline(
    section: &str,
    names: &[&str],
    value: impl Fn(&str) -> f64,
    must_be_positive: fn(&str) -> bool,
) -> Result<(), InputError> {
    for name in names {
        let v = value(name);
        let positive = must_be_positive(name);
        let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
        if !ok {
            return Err(InputError::field(
                format!("{section}.{name}"),
                format!(
                    "must be a finite number {} 0, got {v}",
                    if positive { ">" } else { ">=" }
                ),
            ));
        }
    }
    Ok(())
}

/// `[cascade]`: the tilt limit in (0, 1.5) rad; the nominal mass and gravity from the plant.
fn cascade(
    o: &CascadeOverride,
    plant: &Plant,
    gravity_m_s2: f64,
) -> Result<CascadeSettings, InputError> {
    let mut cascade = CascadeSettings {
        nominal_mass_kg: plant.multibody.total_mass_kg(0.0),
        gravity_m_s2,
        ..CascadeSettings::default()
    };
    if let Some(t) = o.max_tilt_rad {
        if !(t.is_finite() && t > 0.0 && t < 1.5) {
            return Err(InputError::field(
                "cascade.max_tilt_rad",
                format!("must be in (0, 1.5) rad, got {t}"),
            ));
        }
        cascade.max_tilt_rad = t;
    }
    Ok(cascade)
}

/// `[mixer]`: every coefficient positive.
fn mixer(m: Option<&MixerOverride>) -> Result<(), InputError> {
    let Some(m) = m else {
        return Ok(());
    };
    let mut e = Vec::new();
    for i in 0..4 {
        positive(
            &mut e,
            &format!("mixer.thrust_coefficients_n_s2[{i}]"),
            m.thrust_coefficients_n_s2[i],
        );
        positive(
            &mut e,
            &format!("mixer.drag_coefficients_n_m_s2[{i}]"),
            m.drag_coefficients_n_m_s2[i],
        );
    }
    first(e)
}
