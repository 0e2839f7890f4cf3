//! What each controller gain is, for a front end's tooltips: its role, the paper's symbol and
//! equation (RIC: eqs. 44-48; FMRLC: Layne and Passino's algorithm as docs/control.md gives it),
//! its unit on the channel at hand, and the range the session accepts.
//!
//! Units follow what each channel's controller outputs (docs/control.md): Z a force (N), the
//! attitude angles a moment and the joints a torque (N m), X and Y a desired pitch and roll
//! (rad, eqs. 49-50).

use crate::control::{CHANNELS, ControllerKind, FmrlcGains, PidGains, RicGains, Se3Gains};

/// The unit of a channel's output and of its measured variable.
fn units(channel: usize) -> (&'static str, &'static str) {
    match channel {
        0 | 1 => ("rad", "m"),
        2 => ("N", "m"),
        _ => ("N m", "rad"),
    }
}

/// The accepted range of a gain.
fn range(must_be_positive: bool) -> &'static str {
    if must_be_positive {
        "valid: a finite number > 0 (at most 1e6 in the panel)"
    } else {
        "valid: a finite number >= 0 (at most 1e6 in the panel)"
    }
}

/// The tooltip of RIC gain `name` on channel `channel` (0..8), or `None` for an unknown name
/// or channel.
pub fn ric_gain(channel: usize, name: &str) -> Option<String> {
    let ch = CHANNELS.get(channel)?;
    let (u, y) = units(channel);
    let (what, unit) = match name {
        "kp" => (
            "RIC external loop proportional gain kp, eqs. 45-46: u_c = kp (r - y) + kd (dr - dy)",
            format!("{u}/{y}"),
        ),
        "kd" => (
            "RIC external loop derivative gain kd, eqs. 45-46: u_c = kp (r - y) + kd (dr - dy)",
            format!("{u}/({y}/s)"),
        ),
        "kp_i" => (
            "RIC internal loop proportional gain kp_i, eq. 47: u_k = kp_i e_m + kd_i de_m + ki_i int(e_m), e_m = y_m - y",
            format!("{u}/{y}"),
        ),
        "kd_i" => (
            "RIC internal loop derivative gain kd_i, eq. 47 (on dy_m - dy)",
            format!("{u}/({y}/s)"),
        ),
        "ki_i" => (
            "RIC internal loop integral gain ki_i, eq. 47 (on the integral of e_m: rejects a constant disturbance such as the payload's weight; 0 turns it off)",
            format!("{u}/({y} s)"),
        ),
        "tau_c" => (
            "RIC reference model's inertia tau_c, eq. 44: tau_c d2(y_m)/dt2 = u_c (smaller: a faster reference model)",
            format!("{u}/({y}/s^2)"),
        ),
        _ => return None,
    };
    Some(format!(
        "{what}. Channel {ch}, unit {unit}. {}",
        range(RicGains::must_be_positive(name))
    ))
}

/// The tooltip of FMRLC gain `name` on channel `channel` (0..8), or `None` for an unknown
/// name or channel.
pub fn fmrlc_gain(channel: usize, name: &str) -> Option<String> {
    let ch = CHANNELS.get(channel)?;
    let (u, y) = units(channel);
    let (what, unit) = match name {
        "g_e" => (
            "FMRLC fuzzy controller's error scale g_e: the input e = r - y is multiplied by it (membership centres -1..1)",
            format!("1/{y}"),
        ),
        "g_c" => (
            "FMRLC fuzzy controller's change-of-error scale g_c: the input c = (e_k - e_k-1)/T_f is multiplied by it",
            format!("s/{y}"),
        ),
        "g_u" => (
            "FMRLC fuzzy controller's output scale g_u: the rule centres lie within +-g_u",
            u.to_owned(),
        ),
        "g_ye" => (
            "FMRLC fuzzy inverse model's input scale g_ye, on y_e = y_m - y (the reference model's error)",
            format!("1/{y}"),
        ),
        "g_yc" => (
            "FMRLC fuzzy inverse model's change scale g_yc, on the change of y_e per step",
            format!("1/{y}"),
        ),
        "g_p" => (
            "FMRLC inverse model's output scale g_p: how far the fired rules move each step (the learning rate; 0: no learning, the direct fuzzy controller)",
            u.to_owned(),
        ),
        "omega_m_rad_s" => (
            "FMRLC reference model's natural frequency w_m of w_m^2 / (s^2 + 2 zeta_m w_m s + w_m^2)",
            "rad/s".to_owned(),
        ),
        "zeta_m" => (
            "FMRLC reference model's damping ratio zeta_m of w_m^2 / (s^2 + 2 zeta_m w_m s + w_m^2)",
            "1 (dimensionless)".to_owned(),
        ),
        _ => return None,
    };
    Some(format!(
        "{what}. Channel {ch}, unit {unit}. {}",
        range(FmrlcGains::must_be_positive(name))
    ))
}

/// The tooltip of a gain of the geometric (`se3`) or PID (`pid`) controller (docs/control.md,
/// the baselines), or `None` for another controller or an unknown name.
pub fn baseline_gain(kind: ControllerKind, name: &str) -> Option<String> {
    let (what, unit) = match (kind, name) {
        (ControllerKind::Se3, "k_x") => (
            "SE(3) position gain k_x: F = m (-k_x e_x - k_v e_v - k_i int(e_x) + a_d + g e3)",
            "1/s^2",
        ),
        (ControllerKind::Se3, "k_v") => ("SE(3) velocity gain k_v, on e_v = v - v_d", "1/s"),
        (ControllerKind::Se3, "k_i") => (
            "SE(3) position integral gain k_i (takes up the payload and the arm's reaction; 0: Lee et al.'s law as published)",
            "1/s^3",
        ),
        (ControllerKind::Se3, "integral_limit_m_s2") => (
            "SE(3) limit of the integral's acceleration, per axis",
            "m/s^2",
        ),
        (ControllerKind::Se3, "k_r") => (
            "SE(3) attitude gain k_R on SO(3): M = J (-k_R e_R - k_W e_W) + W x J W",
            "1/s^2",
        ),
        (ControllerKind::Se3, "k_w") => {
            ("SE(3) body-rate gain k_W, on e_W = W - R^T R_d W_d", "1/s")
        }
        (ControllerKind::Se3, "arm_k_p") => (
            "SE(3) arm: computed torque's proportional gain on each joint",
            "1/s^2",
        ),
        (ControllerKind::Se3, "arm_k_d") => ("SE(3) arm: computed torque's derivative gain", "1/s"),
        (ControllerKind::Se3, "arm_k_i") => (
            "SE(3) arm: computed torque's integral gain (takes up an unannounced payload)",
            "1/s^3",
        ),
        (ControllerKind::Se3, "arm_integral_limit_rad_s2") => (
            "SE(3) arm: limit of the joint integral's acceleration",
            "rad/s^2",
        ),
        (ControllerKind::Pid, "pos_k_p") => ("PID position P: v_sp = v_d + k_p (x_d - x)", "1/s"),
        (ControllerKind::Pid, "max_speed_m_s") => (
            "PID largest speed the position loop adds to the plan's",
            "m/s",
        ),
        (ControllerKind::Pid, "vel_k_p") => ("PID velocity P, on e_v = v_sp - v", "1/s"),
        (ControllerKind::Pid, "vel_k_i") => {
            ("PID velocity I (takes up the payload's weight)", "1/s^2")
        }
        (ControllerKind::Pid, "vel_k_d") => {
            ("PID velocity D, on the change of e_v", "1 (dimensionless)")
        }
        (ControllerKind::Pid, "vel_integral_limit_m_s2") => {
            ("PID limit of the velocity integral's acceleration", "m/s^2")
        }
        (ControllerKind::Pid, "att_k_p") => ("PID attitude P: W_sp = -k_p e_R + W_d", "1/s"),
        (ControllerKind::Pid, "rate_k_p") => (
            "PID body-rate P: M = J (k_p e_W + k_i int(e_W) - k_d dW/dt) + W x J W",
            "1/s",
        ),
        (ControllerKind::Pid, "rate_k_i") => ("PID body-rate I", "1/s^2"),
        (ControllerKind::Pid, "rate_k_d") => {
            ("PID body-rate D, on the measured rate", "1 (dimensionless)")
        }
        (ControllerKind::Pid, "rate_integral_limit_rad_s2") => (
            "PID limit of the rate integral's angular acceleration",
            "rad/s^2",
        ),
        (ControllerKind::Pid, "joint_k_p") => {
            ("PID joint P (times the joint's nominal inertia)", "1/s^2")
        }
        (ControllerKind::Pid, "joint_k_i") => ("PID joint I (takes up the arm's weight)", "1/s^3"),
        (ControllerKind::Pid, "joint_k_d") => ("PID joint D", "1/s"),
        (ControllerKind::Pid, "joint_integral_limit_rad_s2") => (
            "PID limit of the joint integral's angular acceleration",
            "rad/s^2",
        ),
        _ => return None,
    };
    let positive = match kind {
        ControllerKind::Se3 => Se3Gains::must_be_positive(name),
        _ => PidGains::must_be_positive(name),
    };
    Some(format!(
        "{what}. Per unit mass or inertia, unit {unit}. {}",
        range(positive)
    ))
}
