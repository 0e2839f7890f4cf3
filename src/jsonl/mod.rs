//! JSON-lines services behind `qms fk`, `qms ik` and `qms dynamics`: one request object per
//! input line, one answer object per output line. A bad line answers `{"error": "..."}`
//! naming the line and the field, and the next line is still served. `vehicle` serves
//! `qms fk --vehicle` and `qms dynamics --vehicle` for any vehicle.

pub mod vehicle;

use crate::frames::Vec3;
use crate::kinematics::{Q, mat_from_rows};
use crate::plant::Plant;
use serde_json::{Map, Value, json};
use std::io::{BufRead, Write};

/// Which service.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Service {
    /// Forward kinematics.
    Fk,
    /// Inverse kinematics.
    Ik,
    /// Forward dynamics.
    Dynamics,
}

/// Serve every line of `input`, writing one answer per non-blank line: a line that is not
/// valid UTF-8 gets its error like any other bad line, and the next line is still served.
/// Returns the number of lines that failed.
pub fn serve(
    service: Service,
    plant: &Plant,
    input: impl BufRead,
    output: impl Write,
) -> std::io::Result<usize> {
    serve_with(input, output, |line| answer_line(service, plant, line))
}

/// Serve every line of `input` with `answer` (a line's answer or what is wrong with it), as
/// [`serve`] does.
pub fn serve_with(
    input: impl BufRead,
    mut output: impl Write,
    mut answer: impl FnMut(&str) -> Result<Value, String>,
) -> std::io::Result<usize> {
    let mut failures = 0;
    for (i, bytes) in input.split(b'\n').enumerate() {
        let mut bytes = bytes?;
        if bytes.last() == Some(&b'\r') {
            bytes.pop();
        }
        let answer = match String::from_utf8(bytes) {
            Ok(line) if line.trim().is_empty() => continue,
            Ok(line) => answer(&line),
            Err(e) => Err(format!(
                "not valid UTF-8 (byte {} of the line)",
                e.utf8_error().valid_up_to() + 1
            )),
        };
        let answer = match answer {
            Ok(v) => v,
            Err(msg) => {
                failures += 1;
                json!({ "error": format!("line {}: {msg}", i + 1) })
            }
        };
        serde_json::to_writer(&mut output, &answer)?;
        output.write_all(b"\n")?;
    }
    output.flush()?;
    Ok(failures)
}

/// The answer to one request line, or what is wrong with it.
pub fn answer_line(service: Service, plant: &Plant, line: &str) -> Result<Value, String> {
    let value: Value = serde_json::from_str(line).map_err(|e| format!("not a JSON object: {e}"))?;
    let obj = value
        .as_object()
        .ok_or_else(|| "expected a JSON object".to_owned())?;
    match service {
        Service::Fk => fk(plant, obj),
        Service::Ik => ik(plant, obj),
        Service::Dynamics => dynamics(plant, obj),
    }
}

pub(crate) fn check_fields(obj: &Map<String, Value>, allowed: &[&str]) -> Result<(), String> {
    for k in obj.keys() {
        if !allowed.contains(&k.as_str()) {
            return Err(format!(
                "unknown field `{k}` (allowed: {})",
                allowed.join(", ")
            ));
        }
    }
    Ok(())
}

pub(crate) fn number(v: &Value, field: &str) -> Result<f64, String> {
    let x = v
        .as_f64()
        .ok_or_else(|| format!("field `{field}`: expected a number, got {v}"))?;
    if !x.is_finite() {
        return Err(format!("field `{field}`: must be finite, got {x}"));
    }
    Ok(x)
}

fn array<const N: usize>(obj: &Map<String, Value>, field: &str) -> Result<[f64; N], String> {
    let v = obj
        .get(field)
        .ok_or_else(|| format!("missing field `{field}` (an array of {N} numbers)"))?;
    let a = v
        .as_array()
        .ok_or_else(|| format!("field `{field}`: expected an array of {N} numbers, got {v}"))?;
    if a.len() != N {
        return Err(format!(
            "field `{field}`: expected {N} numbers, got {}",
            a.len()
        ));
    }
    let mut out = [0.0; N];
    for (i, x) in a.iter().enumerate() {
        out[i] = number(x, &format!("{field}[{i}]"))?;
    }
    Ok(out)
}

fn rows(obj: &Map<String, Value>, field: &str) -> Result<[[f64; 3]; 3], String> {
    let v = obj
        .get(field)
        .ok_or_else(|| format!("missing field `{field}`"))?;
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| format!("field `{field}`: expected 3 rows of 3 numbers, got {v}"))?;
    let mut out = [[0.0; 3]; 3];
    for (i, row) in a.iter().enumerate() {
        let r = row.as_array().filter(|r| r.len() == 3).ok_or_else(|| {
            format!("field `{field}[{i}]`: expected a row of 3 numbers, got {row}")
        })?;
        for (j, x) in r.iter().enumerate() {
            out[i][j] = number(x, &format!("{field}[{i}][{j}]"))?;
        }
    }
    Ok(out)
}

fn fk(plant: &Plant, obj: &Map<String, Value>) -> Result<Value, String> {
    check_fields(obj, &["q"])?;
    let q: Q = array(obj, "q")?;
    let ee = plant.multibody.geometry.forward(&q);
    serde_json::to_value(ee).map_err(|e| e.to_string())
}

fn ik(plant: &Plant, obj: &Map<String, Value>) -> Result<Value, String> {
    check_fields(obj, &["position", "rotation", "gripper_rpy", "psi_hint"])?;
    let p = Vec3::from(array::<3>(obj, "position")?);
    let psi_hint = match obj.get("psi_hint") {
        None | Some(Value::Null) => None,
        Some(v) => Some(number(v, "psi_hint")?),
    };
    let g = &plant.multibody.geometry;
    let result = match (
        obj.contains_key("rotation"),
        obj.contains_key("gripper_rpy"),
    ) {
        (true, false) => g.inverse(&p, &mat_from_rows(&rows(obj, "rotation")?), psi_hint),
        (false, true) => g.inverse_gripper(&p, array::<3>(obj, "gripper_rpy")?, psi_hint),
        (true, true) => return Err("give either `rotation` or `gripper_rpy`, not both".into()),
        (false, false) => {
            return Err(
                "missing field: give `rotation` (3x3 rows) or `gripper_rpy` (3 numbers)".into(),
            );
        }
    }
    .map_err(|e| {
        let field = if obj.contains_key("rotation") {
            "rotation"
        } else {
            "gripper_rpy"
        };
        match e {
            crate::kinematics::IkError::NonFinite(f) => format!("field `{f}`: not finite"),
            other => format!("field `{field}`: {other}"),
        }
    })?;
    let mut v = serde_json::to_value(&result).map_err(|e| e.to_string())?;
    if let Some(o) = v.as_object_mut() {
        o.insert("case".into(), json!(result.case as u8));
        if result.reason.is_none() {
            o.remove("reason");
        }
    }
    Ok(v)
}

fn dynamics(plant: &Plant, obj: &Map<String, Value>) -> Result<Value, String> {
    check_fields(
        obj,
        &[
            "q",
            "dq",
            "rotor_speeds_rad_s",
            "joint_torques_nm",
            "payload_kg",
        ],
    )?;
    let q: Q = array(obj, "q")?;
    let dq: Q = array(obj, "dq")?;
    let w: [f64; 4] = array(obj, "rotor_speeds_rad_s")?;
    for (i, &wi) in w.iter().enumerate() {
        if wi < 0.0 {
            return Err(format!(
                "field `rotor_speeds_rad_s[{i}]`: must be >= 0 rad/s, got {wi}"
            ));
        }
    }
    let tm: [f64; 2] = match obj.get("joint_torques_nm") {
        None => [0.0; 2],
        Some(_) => array(obj, "joint_torques_nm")?,
    };
    let payload = match obj.get("payload_kg") {
        None => 0.0,
        Some(v) => number(v, "payload_kg")?,
    };
    if payload < 0.0 {
        return Err(format!(
            "field `payload_kg`: must be >= 0 kg, got {payload}"
        ));
    }
    let ddq = plant
        .accelerations(&q, &dq, &w, tm, payload)
        .map_err(|e| format!("field `q`: {e}"))?;
    Ok(json!({ "ddq": ddq }))
}
