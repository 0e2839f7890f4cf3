//! Plant parameters: the paper's Table 1 and the assumptions of `docs/model.md`, read from and
//! written to TOML files whose field names carry their units.
//!
//! Every field is validated (finite; positive where it must be; joint ranges ordered); an
//! error names the file, the line and the field. Fields missing from a file keep their
//! Table 1 defaults, so a file may override only what it changes; unknown fields are errors.

use crate::input::{InputError, parse_toml, read_text};
use crate::output::write_atomically;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The quadrotor body (Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QuadrotorParams {
    /// m, the quadrotor alone (without arm), kg.
    pub mass_kg: f64,
    /// d, distance from the centre of mass to each rotor axis, m.
    pub arm_length_m: f64,
    /// Ix, kg m^2.
    pub inertia_xx_kg_m2: f64,
    /// Iy, kg m^2.
    pub inertia_yy_kg_m2: f64,
    /// Iz, kg m^2.
    pub inertia_zz_kg_m2: f64,
}

impl Default for QuadrotorParams {
    fn default() -> Self {
        Self {
            mass_kg: 1.0,
            arm_length_m: 0.2235,
            inertia_xx_kg_m2: 13.215e-3,
            inertia_yy_kg_m2: 12.522e-3,
            inertia_zz_kg_m2: 23.527e-3,
        }
    }
}

/// The four rotors (Table 1, eqs. 36-43) and their limits (`docs/model.md`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotorParams {
    /// KF1..KF4: thrust `F = KF W^2`, N s^2.
    pub thrust_coefficients_n_s2: [f64; 4],
    /// KM1..KM4: drag moment `M = KM W^2`, N m s^2.
    pub drag_coefficients_n_m_s2: [f64; 4],
    /// Ir, rotor inertia about its axis, kg m^2.
    pub rotor_inertia_kg_m2: f64,
    /// Wmax, the highest rotor speed, rad/s.
    pub max_speed_rad_s: f64,
    /// Whether rotor speeds follow their commands through a first-order lag.
    pub motor_lag: bool,
    /// Lag time constant while speeding up, s.
    pub time_constant_up_s: f64,
    /// Lag time constant while slowing down, s.
    pub time_constant_down_s: f64,
}

impl Default for RotorParams {
    fn default() -> Self {
        Self {
            thrust_coefficients_n_s2: [1.667e-5, 1.285e-5, 1.711e-5, 1.556e-5],
            drag_coefficients_n_m_s2: [3.965e-7, 2.847e-7, 4.404e-7, 3.170e-7],
            rotor_inertia_kg_m2: 33.216e-6,
            max_speed_rad_s: 838.0,
            motor_lag: false,
            time_constant_up_s: 0.0125,
            time_constant_down_s: 0.025,
        }
    }
}

/// The 2-link arm: DH lengths, link masses (uniform slender rods), joint and torque limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ArmParams {
    /// L0, body centre of mass to joint 1, m.
    pub link0_length_m: f64,
    /// L1, joint 1 to joint 2, m.
    pub link1_length_m: f64,
    /// L2, joint 2 to the end effector, m.
    pub link2_length_m: f64,
    /// m0, the rod fixed to the body, kg.
    pub link0_mass_kg: f64,
    /// m1, kg.
    pub link1_mass_kg: f64,
    /// m2, kg.
    pub link2_mass_kg: f64,
    /// Lower limit of theta1, rad.
    pub joint1_min_rad: f64,
    /// Upper limit of theta1, rad.
    pub joint1_max_rad: f64,
    /// Lower limit of theta2, rad.
    pub joint2_min_rad: f64,
    /// Upper limit of theta2, rad.
    pub joint2_max_rad: f64,
    /// |Tm1| limit (HS-5485HB at 6 V), N m.
    pub joint1_max_torque_n_m: f64,
    /// |Tm2| limit (HS-422 at 6 V), N m.
    pub joint2_max_torque_n_m: f64,
}

impl Default for ArmParams {
    fn default() -> Self {
        use std::f64::consts::{FRAC_PI_2, PI};
        Self {
            link0_length_m: 0.030,
            link1_length_m: 0.070,
            link2_length_m: 0.085,
            link0_mass_kg: 0.030,
            link1_mass_kg: 0.055,
            link2_mass_kg: 0.112,
            joint1_min_rad: 0.0,
            joint1_max_rad: PI,
            joint2_min_rad: -FRAC_PI_2,
            joint2_max_rad: FRAC_PI_2,
            joint1_max_torque_n_m: 0.63,
            joint2_max_torque_n_m: 0.40,
        }
    }
}

/// The environment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvironmentParams {
    /// g, acting along -Z, m/s^2 (0 allowed, for experiments without gravity).
    pub gravity_m_s2: f64,
}

impl Default for EnvironmentParams {
    fn default() -> Self {
        Self { gravity_m_s2: 9.81 }
    }
}

/// Aerodynamic drag (QMS's addition to the paper's model; docs/model.md, "Air and external
/// forces"). Used only when a run has air effects configured: the paper's scenario flies
/// without drag.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AerodynamicsParams {
    /// Quadratic body drag `C_D` along body x, y, z, N / (m/s)^2. Default (0.01, 0.01, 0.02):
    /// twice RotorPy's Hummingbird (0.5 kg; 0.005, 0.005, 0.01) for this 1 kg vehicle.
    pub body_drag_coefficients_n_s2_m2: [f64; 3],
    /// Rotor drag `k_d`, N / (m/s) per rad/s of rotor speed, summed over the rotors, in the
    /// rotor plane. Default 8.06e-5 (RotorS' `rotor_drag_coefficient`).
    pub rotor_drag_coefficient_n_s_m: f64,
}

impl Default for AerodynamicsParams {
    fn default() -> Self {
        Self {
            body_drag_coefficients_n_s2_m2: [0.01, 0.01, 0.02],
            rotor_drag_coefficient_n_s_m: 8.06e-5,
        }
    }
}

/// All plant parameters. `Params::default()` is Table 1 plus `docs/model.md`'s assumptions.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// The quadrotor body.
    pub quadrotor: QuadrotorParams,
    /// The rotors.
    pub rotors: RotorParams,
    /// The arm.
    pub arm: ArmParams,
    /// Gravity.
    pub environment: EnvironmentParams,
    /// Drag (only with air effects).
    pub aerodynamics: AerodynamicsParams,
}

fn require_positive(errors: &mut Vec<InputError>, field: &str, v: f64) {
    if !(v.is_finite() && v > 0.0) {
        errors.push(InputError::field(
            field.to_owned(),
            format!("must be a finite number > 0, got {v}"),
        ));
    }
}

fn require_non_negative(errors: &mut Vec<InputError>, field: &str, v: f64) {
    if !(v.is_finite() && v >= 0.0) {
        errors.push(InputError::field(
            field.to_owned(),
            format!("must be a finite number >= 0, got {v}"),
        ));
    }
}

fn require_finite(errors: &mut Vec<InputError>, field: &str, v: f64) {
    if !v.is_finite() {
        errors.push(InputError::field(
            field.to_owned(),
            format!("must be a finite number, got {v}"),
        ));
    }
}

impl Params {
    /// Every violated constraint, in file order. Empty when the parameters are valid.
    pub fn validate(&self) -> Vec<InputError> {
        let mut e = Vec::new();
        let q = &self.quadrotor;
        require_positive(&mut e, "quadrotor.mass_kg", q.mass_kg);
        require_positive(&mut e, "quadrotor.arm_length_m", q.arm_length_m);
        require_positive(&mut e, "quadrotor.inertia_xx_kg_m2", q.inertia_xx_kg_m2);
        require_positive(&mut e, "quadrotor.inertia_yy_kg_m2", q.inertia_yy_kg_m2);
        require_positive(&mut e, "quadrotor.inertia_zz_kg_m2", q.inertia_zz_kg_m2);
        if e.is_empty() {
            let (a, b, c) = (q.inertia_xx_kg_m2, q.inertia_yy_kg_m2, q.inertia_zz_kg_m2);
            for (name, lhs, rhs) in [
                ("quadrotor.inertia_xx_kg_m2", b + c, a),
                ("quadrotor.inertia_yy_kg_m2", a + c, b),
                ("quadrotor.inertia_zz_kg_m2", a + b, c),
            ] {
                if rhs > lhs {
                    e.push(InputError::field(
                        name.to_owned(),
                        format!(
                            "{rhs} exceeds the sum of the other two principal moments ({lhs}): \
                             no rigid body has such an inertia (triangle inequality)"
                        ),
                    ));
                }
            }
        }
        let r = &self.rotors;
        for (i, &kf) in r.thrust_coefficients_n_s2.iter().enumerate() {
            require_positive(&mut e, &format!("rotors.thrust_coefficients_n_s2[{i}]"), kf);
        }
        for (i, &km) in r.drag_coefficients_n_m_s2.iter().enumerate() {
            require_positive(&mut e, &format!("rotors.drag_coefficients_n_m_s2[{i}]"), km);
        }
        require_non_negative(&mut e, "rotors.rotor_inertia_kg_m2", r.rotor_inertia_kg_m2);
        require_positive(&mut e, "rotors.max_speed_rad_s", r.max_speed_rad_s);
        require_positive(&mut e, "rotors.time_constant_up_s", r.time_constant_up_s);
        require_positive(
            &mut e,
            "rotors.time_constant_down_s",
            r.time_constant_down_s,
        );
        let a = &self.arm;
        require_positive(&mut e, "arm.link0_length_m", a.link0_length_m);
        require_positive(&mut e, "arm.link1_length_m", a.link1_length_m);
        require_positive(&mut e, "arm.link2_length_m", a.link2_length_m);
        require_positive(&mut e, "arm.link0_mass_kg", a.link0_mass_kg);
        require_positive(&mut e, "arm.link1_mass_kg", a.link1_mass_kg);
        require_positive(&mut e, "arm.link2_mass_kg", a.link2_mass_kg);
        for (lo_name, lo, hi_name, hi) in [
            (
                "arm.joint1_min_rad",
                a.joint1_min_rad,
                "arm.joint1_max_rad",
                a.joint1_max_rad,
            ),
            (
                "arm.joint2_min_rad",
                a.joint2_min_rad,
                "arm.joint2_max_rad",
                a.joint2_max_rad,
            ),
        ] {
            require_finite(&mut e, lo_name, lo);
            require_finite(&mut e, hi_name, hi);
            if lo.is_finite() && hi.is_finite() && lo >= hi {
                e.push(InputError::field(
                    hi_name.to_owned(),
                    format!("must be greater than {lo_name} ({lo}), got {hi}"),
                ));
            }
        }
        require_positive(&mut e, "arm.joint1_max_torque_n_m", a.joint1_max_torque_n_m);
        require_positive(&mut e, "arm.joint2_max_torque_n_m", a.joint2_max_torque_n_m);
        require_non_negative(
            &mut e,
            "environment.gravity_m_s2",
            self.environment.gravity_m_s2,
        );
        let aero = &self.aerodynamics;
        for (i, c) in aero.body_drag_coefficients_n_s2_m2.iter().enumerate() {
            require_non_negative(
                &mut e,
                &format!("aerodynamics.body_drag_coefficients_n_s2_m2[{i}]"),
                *c,
            );
        }
        require_non_negative(
            &mut e,
            "aerodynamics.rotor_drag_coefficient_n_s_m",
            aero.rotor_drag_coefficient_n_s_m,
        );
        e
    }

    /// Parse and validate TOML text. `file` only labels errors.
    pub fn from_toml_str(text: &str, file: Option<&Path>) -> Result<Params, InputError> {
        let params: Params = parse_toml(text, file)?;
        if let Some(first) = params.validate().into_iter().next() {
            return Err(first.located(text, file));
        }
        Ok(params)
    }

    /// Read and validate a parameter file.
    pub fn load(path: &Path) -> Result<Params, InputError> {
        Self::from_toml_str(&read_text(path)?, Some(path))
    }

    /// The parameters as TOML, every field written, with a header comment.
    pub fn to_toml_string(&self) -> String {
        let body = toml::to_string(self).expect("plain structs of numbers always serialize");
        format!(
            "# QMS plant parameters: Table 1 of Khalifa and Fanni plus the assumptions of docs/model.md.\n\
             # SI units and radians; each field's unit is in its name.\n\n{body}"
        )
    }

    /// Write the parameters to a file (whole-file write through a temporary, so a failed write
    /// leaves the old file intact).
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        write_atomically(path, self.to_toml_string().as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table1_defaults_are_valid() {
        assert!(Params::default().validate().is_empty());
    }
}
