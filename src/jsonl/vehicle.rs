//! `qms fk --vehicle` and `qms dynamics --vehicle`: any vehicle's kinematics and dynamics as
//! JSON lines, in Pinocchio's free-flyer convention (`docs/model.md`, "Any vehicle").
//!
//! - `q`: the base position (3), its orientation as a quaternion `x y z w` (4), the joints
//!   (one number each, in the vehicle's order; a continuous joint's angle, not Pinocchio's
//!   cos/sin pair). `qms fk` also takes `x y z roll pitch yaw` (Z-Y-X Euler angles) and the
//!   joints, one number fewer.
//! - `v`: the base's linear and angular velocity in base coordinates, the joints' rates.
//! - `tau`: the joints' efforts (default 0); `rotor_speeds_rad_s`: each rotor's speed
//!   magnitude (default 0).
//!
//! Dynamics answers `{"a", "mass_matrix", "bias"}`: Pinocchio's `aba`, `crba` and
//! `nonLinearEffects` for the URDF on a `JointModelFreeFlyer`, the rotors welded to their
//! parent and their wrench applied to the base.

use super::{check_fields, number};
use crate::articulated::{self, Data, rotors::rotor_wrench};
use crate::frames::{
    Pose, Vec3, euler_zyx_from_rotation, rotation_from_quat, world_from_body_rotation,
};
use crate::vehicle::Vehicle;
use serde_json::{Map, Value, json};

fn numbers(obj: &Map<String, Value>, field: &str, lens: &[usize]) -> Result<Vec<f64>, String> {
    let want = lens
        .iter()
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(" or ");
    let Some(v) = obj.get(field) else {
        return Err(format!(
            "missing field `{field}` (an array of {want} numbers)"
        ));
    };
    let a = v
        .as_array()
        .ok_or_else(|| format!("field `{field}`: expected an array of {want} numbers, got {v}"))?;
    if !lens.contains(&a.len()) {
        return Err(format!(
            "field `{field}`: expected {want} numbers for this vehicle, got {}",
            a.len()
        ));
    }
    a.iter()
        .enumerate()
        .map(|(i, x)| number(x, &format!("{field}[{i}]")))
        .collect()
}

fn optional(obj: &Map<String, Value>, field: &str, n: usize) -> Result<Vec<f64>, String> {
    if obj.get(field).is_none_or(Value::is_null) {
        Ok(vec![0.0; n])
    } else {
        numbers(obj, field, &[n])
    }
}

/// The base's pose and the joints from `q` (quaternion form, or Euler angles when allowed).
fn configuration(vehicle: &Vehicle, q: &[f64]) -> Result<(Pose, Vec<f64>), String> {
    let nj = vehicle.joint_count();
    let p = Vec3::new(q[0], q[1], q[2]);
    if q.len() == 7 + nj {
        let [x, y, z, w] = [q[3], q[4], q[5], q[6]];
        let n = (x * x + y * y + z * z + w * w).sqrt();
        if !((n - 1.0).abs() < 1e-6) {
            return Err(format!(
                "field `q[3..7]`: the quaternion (x y z w) has norm {n}, not 1"
            ));
        }
        let r = rotation_from_quat(&[w / n, x / n, y / n, z / n]);
        Ok((Pose::new(r, p), q[7..].to_vec()))
    } else {
        let r = world_from_body_rotation(q[3], q[4], q[5]);
        Ok((Pose::new(r, p), q[6..].to_vec()))
    }
}

fn rows(m: &[f64], n: usize) -> Vec<Vec<f64>> {
    m.chunks(n).map(<[f64]>::to_vec).collect()
}

/// The answer to one `qms fk --vehicle` line: the end effector's pose and each link's origin.
pub fn fk(vehicle: &Vehicle, data: &mut Data, line: &str) -> Result<Value, String> {
    let obj = object(line)?;
    check_fields(&obj, &["q"])?;
    let nj = vehicle.joint_count();
    let q = numbers(&obj, "q", &[7 + nj, 6 + nj])?;
    let (base, joints) = configuration(vehicle, &q)?;
    articulated::forward_kinematics(vehicle, data, &base, &joints);
    let ee = &vehicle.end_effector;
    let pose = articulated::world_from_point(data, ee.body, &ee.body_from_ee);
    let r = pose.rotation;
    let links: Map<String, Value> = vehicle
        .frames
        .iter()
        .map(|f| {
            let p = articulated::world_from_point(data, f.body, &f.body_from_frame);
            (f.name.clone(), json!(p.translation.as_slice()))
        })
        .collect();
    Ok(json!({
        "position": pose.translation.as_slice(),
        "rotation": [[r[(0,0)], r[(0,1)], r[(0,2)]], [r[(1,0)], r[(1,1)], r[(1,2)]], [r[(2,0)], r[(2,1)], r[(2,2)]]],
        "euler_zyx": euler_zyx_from_rotation(&r).as_slice(),
        "links": links,
    }))
}

fn object(line: &str) -> Result<Map<String, Value>, String> {
    let value: Value = serde_json::from_str(line).map_err(|e| format!("not a JSON object: {e}"))?;
    match value {
        Value::Object(o) => Ok(o),
        _ => Err("expected a JSON object".into()),
    }
}

/// The answer to one `qms dynamics --vehicle` line.
pub fn dynamics(vehicle: &Vehicle, data: &mut Data, line: &str) -> Result<Value, String> {
    let obj = object(line)?;
    check_fields(&obj, &["q", "v", "tau", "rotor_speeds_rad_s"])?;
    let nj = vehicle.joint_count();
    let nv = vehicle.nv();
    let q = numbers(&obj, "q", &[7 + nj])?;
    let v = numbers(&obj, "v", &[nv])?;
    let tau_joints = optional(&obj, "tau", nj)?;
    let speeds = optional(&obj, "rotor_speeds_rad_s", vehicle.rotors.len())?;
    if let Some(i) = speeds.iter().position(|w| *w < 0.0) {
        return Err(format!(
            "field `rotor_speeds_rad_s[{i}]`: a speed's magnitude, 0 or above, got {}",
            speeds[i]
        ));
    }
    let (base, joints) = configuration(vehicle, &q)?;
    let v_base = articulated::motion_from_six(&v[..6]);
    let wrench = rotor_wrench(vehicle, &speeds, &vec![1.0; speeds.len()], &v_base.ang);
    let mut tau = articulated::force_to_six(&wrench).to_vec();
    tau.extend_from_slice(&tau_joints);
    articulated::forward_dynamics(vehicle, data, &base, &joints, &v_base, &v[6..], &tau)
        .map_err(|e| format!("the dynamics has no answer at this state ({e:?})"))?;
    Ok(json!({
        "a": data.acc,
        "mass_matrix": rows(&data.mass, nv),
        "bias": data.bias,
    }))
}
