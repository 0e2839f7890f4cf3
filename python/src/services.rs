//! `qms.fk`, `qms.ik`, `qms.dynamics` over numpy arrays of states (a row each), the same
//! functions as `qms fk`, `qms ik` and `qms dynamics`; the GIL released while they compute.

use crate::convert::value_error;
use crate::scenario::Scenario;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qms::plant::Plant;

fn plant_of(scenario: Option<&Scenario>) -> PyResult<Plant> {
    let params = scenario.map_or_else(qms::params::Params::default, |s| s.inner.plant_params());
    Plant::new(params).map_err(|e| {
        value_error(
            e.iter()
                .map(|e| e.to_string())
                .collect::<Vec<_>>()
                .join("; "),
        )
    })
}

/// The rows of an (N, `cols`) array, checked.
fn rows<const C: usize>(name: &str, a: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; C]>> {
    let shape = a.shape();
    if shape[1] != C {
        return Err(value_error(format!(
            "{name}: expected an array of shape (N, {C}), got ({}, {})",
            shape[0], shape[1]
        )));
    }
    let view = a.as_array();
    let mut out = Vec::with_capacity(shape[0]);
    for (i, row) in view.outer_iter().enumerate() {
        let mut r = [0.0; C];
        for (j, x) in row.iter().enumerate() {
            if !x.is_finite() {
                return Err(value_error(format!(
                    "{name}[{i}, {j}]: not a finite number ({x})"
                )));
            }
            r[j] = *x;
        }
        out.push(r);
    }
    Ok(out)
}

fn matrix<'py, const C: usize>(py: Python<'py>, rows: &[[f64; C]]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat)
        .reshape([rows.len(), C])
        .expect("the shape matches the data")
}

/// Forward kinematics (eqs. 11-14) of each row of `q` (N, 8): a dict of `position_m` (N, 3),
/// `gripper_rpy_rad` (N, 3), `euler_zyx_rad` (N, 3) and `rotation` (N, 3, 3).
#[pyfunction]
#[pyo3(signature = (q, scenario=None))]
pub fn fk<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    scenario: Option<&Scenario>,
) -> PyResult<Bound<'py, PyDict>> {
    let plant = plant_of(scenario)?;
    let qs = rows::<8>("q", &q)?;
    let poses = py.detach(|| {
        qs.iter()
            .map(|q| plant.multibody.geometry.forward(q))
            .collect::<Vec<_>>()
    });
    let out = PyDict::new(py);
    let pos: Vec<[f64; 3]> = poses.iter().map(|p| p.position).collect();
    let rpy: Vec<[f64; 3]> = poses.iter().map(|p| p.gripper_rpy).collect();
    let eul: Vec<[f64; 3]> = poses.iter().map(|p| p.euler_zyx).collect();
    let rot: Vec<[f64; 9]> = poses
        .iter()
        .map(|p| {
            let r = p.rotation;
            [
                r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
            ]
        })
        .collect();
    out.set_item("position_m", matrix(py, &pos))?;
    out.set_item("gripper_rpy_rad", matrix(py, &rpy))?;
    out.set_item("euler_zyx_rad", matrix(py, &eul))?;
    out.set_item("rotation", matrix(py, &rot).reshape([rot.len(), 3, 3])?)?;
    Ok(out)
}

/// The inverse kinematics' `q` rows and which were found.
type IkRows<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>);

/// Inverse kinematics (eqs. 15-27) of end-effector positions (N, 3) and gripper roll, pitch,
/// yaw (N, 3): `(q, ok)`, `q` (N, 8) in the reset configuration (phi = theta = 0; NaN rows
/// where no solution is within the joint limits with the arm below the body), `ok` (N,).
#[pyfunction]
#[pyo3(signature = (position_m, gripper_rpy_rad, scenario=None))]
pub fn ik<'py>(
    py: Python<'py>,
    position_m: PyReadonlyArray2<'py, f64>,
    gripper_rpy_rad: PyReadonlyArray2<'py, f64>,
    scenario: Option<&Scenario>,
) -> PyResult<IkRows<'py>> {
    let plant = plant_of(scenario)?;
    let p = rows::<3>("position_m", &position_m)?;
    let rpy = rows::<3>("gripper_rpy_rad", &gripper_rpy_rad)?;
    if p.len() != rpy.len() {
        return Err(value_error(format!(
            "gripper_rpy_rad: expected {} rows, one per position, got {}",
            p.len(),
            rpy.len()
        )));
    }
    let (q, ok): (Vec<[f64; 8]>, Vec<bool>) = py.detach(|| {
        p.iter()
            .zip(&rpy)
            .map(|(p, r)| {
                let g = &plant.multibody.geometry;
                match g
                    .inverse_gripper(&(*p).into(), *r, None)
                    .ok()
                    .and_then(|res| res.chosen_solution().map(|s| s.full_q()))
                {
                    Some(q) => (q, true),
                    None => ([f64::NAN; 8], false),
                }
            })
            .unzip()
    });
    Ok((matrix(py, &q), PyArray1::from_vec(py, ok)))
}

/// Forward dynamics: the accelerations `ddq` (N, 8) at states `q`, `dq` (N, 8) under rotor
/// speeds (N, 4, rad/s) and joint torques (N, 2, N m; None: zero), holding `payload_kg`.
#[pyfunction]
#[pyo3(signature = (q, dq, rotor_speeds_rad_s, joint_torques_nm=None, payload_kg=0.0, scenario=None))]
pub fn dynamics<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    dq: PyReadonlyArray2<'py, f64>,
    rotor_speeds_rad_s: PyReadonlyArray2<'py, f64>,
    joint_torques_nm: Option<PyReadonlyArray2<'py, f64>>,
    payload_kg: f64,
    scenario: Option<&Scenario>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let plant = plant_of(scenario)?;
    let q = rows::<8>("q", &q)?;
    let dq = rows::<8>("dq", &dq)?;
    let w = rows::<4>("rotor_speeds_rad_s", &rotor_speeds_rad_s)?;
    let tm = match &joint_torques_nm {
        Some(t) => rows::<2>("joint_torques_nm", t)?,
        None => vec![[0.0; 2]; q.len()],
    };
    for (name, n) in [
        ("dq", dq.len()),
        ("rotor_speeds_rad_s", w.len()),
        ("joint_torques_nm", tm.len()),
    ] {
        if n != q.len() {
            return Err(value_error(format!(
                "{name}: expected {} rows, one per row of q, got {n}",
                q.len()
            )));
        }
    }
    if !(payload_kg.is_finite() && payload_kg >= 0.0) {
        return Err(value_error(format!(
            "payload_kg: must be >= 0 kg, got {payload_kg}"
        )));
    }
    if let Some((i, j)) = w
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.iter().position(|&x| x < 0.0).map(|j| (i, j)))
    {
        return Err(value_error(format!(
            "rotor_speeds_rad_s[{i}, {j}]: must be >= 0 rad/s, got {}",
            w[i][j]
        )));
    }
    let ddq = py
        .detach(|| {
            (0..q.len())
                .map(|i| {
                    plant
                        .accelerations(&q[i], &dq[i], &w[i], tm[i], payload_kg)
                        .map_err(|e| format!("q[{i}]: {e}"))
                })
                .collect::<Result<Vec<_>, String>>()
        })
        .map_err(value_error)?;
    Ok(matrix(py, &ddq))
}
