//! What QMS understood of a vehicle (`qms vehicle`): its links, its joints in the order of `q`
//! and `tau`, its rotors with position, axis, direction and hover speed, its mass, the end
//! effector and the warnings; as text or JSON.

use super::Vehicle;
use serde_json::{Value, json};
use std::fmt::Write;

fn fmt3(v: &crate::frames::Vec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

fn limit(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "none".into()
    }
}

/// The report as text.
pub fn text(v: &Vehicle) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "vehicle \"{}\": {:.4} kg, {} joints, {} rotors",
        v.name,
        v.mass_kg(),
        v.joint_count(),
        v.rotors.len()
    );
    let _ = writeln!(
        s,
        "\nlinks (body: the moving body each link is fixed on; 0 the base):"
    );
    for f in &v.frames {
        let b = &v.bodies[f.body];
        let mass = if b.link == f.name {
            format!(
                "{:.4} kg (its body, with the links merged into it)",
                b.inertia.m
            )
        } else {
            "merged".into()
        };
        let _ = writeln!(
            s,
            "  {:<24} body {:>2}  at {} in body \"{}\"  {mass}",
            f.name,
            f.body,
            fmt3(&f.body_from_frame.translation),
            b.link
        );
    }
    let _ = writeln!(
        s,
        "\njoints, in the order of q, v and tau (after the base's 6: x y z, then roll pitch yaw rates):"
    );
    if v.joint_count() == 0 {
        let _ = writeln!(s, "  none: the gripper is fixed to the body");
    }
    for (k, b) in v.bodies[1..].iter().enumerate() {
        let l = &b.limits;
        let _ = writeln!(
            s,
            "  {k}: {:<20} {:<10} axis {} parent \"{}\" -> \"{}\"  limits [{}, {}]  effort {}  velocity {}  damping {}",
            b.joint,
            b.kind.name(),
            fmt3(&b.axis),
            v.bodies[b.parent].link,
            b.link,
            limit(l.lower),
            limit(l.upper),
            limit(l.effort),
            limit(l.velocity),
            l.damping
        );
    }
    let hover = v.uniform_hover_speed_rad_s();
    let _ = writeln!(
        s,
        "\nrotors (in the base frame; hover: the one speed that holds the vehicle level, arm at rest):"
    );
    for (k, r) in v.rotors.iter().enumerate() {
        let _ = writeln!(
            s,
            "  {}: {:<16} at {} axis {} {:<3} kf {:.4e} N s^2  km {:.4e} N m s^2  max {:.1} rad/s  lag {:.4}/{:.4} s  Ir {:.3e} kg m^2",
            k + 1,
            r.name,
            fmt3(&r.position_m),
            fmt3(&r.axis),
            r.direction.name(),
            r.thrust_coefficient_n_s2,
            r.moment_coefficient_n_m_s2,
            r.max_speed_rad_s,
            r.time_constant_up_s,
            r.time_constant_down_s,
            r.inertia_kg_m2
        );
    }
    match hover {
        Some(w) => {
            let max = v
                .rotors
                .iter()
                .map(|r| r.max_speed_rad_s)
                .fold(f64::INFINITY, f64::min);
            let _ = writeln!(
                s,
                "  hover speed {w:.1} rad/s ({:.0}% of the lowest rotor limit)",
                100.0 * w / max
            );
        }
        None => {
            let _ = writeln!(
                s,
                "  the rotors give no upward thrust: this vehicle cannot hover"
            );
        }
    }
    let ee = &v.end_effector;
    let _ = writeln!(
        s,
        "\nend effector: link \"{}\", at {} in body \"{}\"",
        ee.link,
        fmt3(&ee.body_from_ee.translation),
        v.bodies[ee.body].link
    );
    let _ = writeln!(
        s,
        "gravity {} m/s^2, base drag {} N s^2/m^2",
        v.gravity_m_s2,
        fmt3(&v.body_drag_n_s2_m2)
    );
    if v.warnings.is_empty() {
        let _ = writeln!(s, "\nno warnings");
    } else {
        let _ = writeln!(s, "\nwarnings:");
        for w in &v.warnings {
            let _ = writeln!(s, "  - {w}");
        }
    }
    s
}

fn finite_or_null(x: f64) -> Value {
    if x.is_finite() { json!(x) } else { Value::Null }
}

/// The report as JSON.
pub fn json(v: &Vehicle) -> Value {
    json!({
        "name": v.name,
        "mass_kg": v.mass_kg(),
        "nv": v.nv(),
        "links": v.frames.iter().map(|f| json!({
            "name": f.name,
            "body": f.body,
            "position_in_body_m": f.body_from_frame.translation.as_slice(),
        })).collect::<Vec<_>>(),
        "joints": v.bodies[1..].iter().map(|b| json!({
            "name": b.joint,
            "kind": b.kind.name(),
            "parent_link": v.bodies[b.parent].link,
            "child_link": b.link,
            "axis": b.axis.as_slice(),
            "lower": finite_or_null(b.limits.lower),
            "upper": finite_or_null(b.limits.upper),
            "effort": finite_or_null(b.limits.effort),
            "velocity": finite_or_null(b.limits.velocity),
            "damping": b.limits.damping,
            "friction": b.limits.friction,
        })).collect::<Vec<_>>(),
        "rotors": v.rotors.iter().map(|r| json!({
            "name": r.name,
            "position_m": r.position_m.as_slice(),
            "axis": r.axis.as_slice(),
            "direction": r.direction.name(),
            "thrust_coefficient_n_s2": r.thrust_coefficient_n_s2,
            "moment_coefficient_n_m_s2": r.moment_coefficient_n_m_s2,
            "max_speed_rad_s": r.max_speed_rad_s,
            "time_constant_up_s": r.time_constant_up_s,
            "time_constant_down_s": r.time_constant_down_s,
            "inertia_kg_m2": r.inertia_kg_m2,
        })).collect::<Vec<_>>(),
        "hover_speed_rad_s": v.uniform_hover_speed_rad_s(),
        "end_effector": {
            "link": v.end_effector.link,
            "position_in_body_m": v.end_effector.body_from_ee.translation.as_slice(),
            "body": v.end_effector.body,
        },
        "gravity_m_s2": v.gravity_m_s2,
        "warnings": v.warnings,
    })
}
