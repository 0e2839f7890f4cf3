//! An open-loop flight of any vehicle, the same bytes on every platform (the native-vs-wasm32
//! check flies it: `qms vehicle NAME --open-loop SECONDS` and `e2e/wasm-core.mjs`): from rest at
//! 100 m, every rotor at the hover speed plus a pattern (rotor `i` at `1 + 0.03 sin(2 pi (0.5 +
//! 0.1 i) t)` times it), each joint's effort `0.2 effort_limit sin(2 pi (0.3 + 0.2 k) t)` (0.05 N m
//! without a limit), the motor lag on, RK4 at 1 ms; a CSV row every 10 ms.

use super::Data;
use super::state::{FloatingState, StepInput, StepOptions, step};
use crate::frames::Vec3;
use crate::math;
use crate::vehicle::Vehicle;
use std::f64::consts::TAU;
use std::fmt::Write;

/// The flight's CSV: `time_s`, the base position and quaternion (`w x y z`), each joint's
/// position, each rotor's speed; numbers in shortest round-trip form. Ends early (its last row
/// the stop) if the vehicle stops.
pub fn open_loop_csv(vehicle: &Vehicle, seconds: f64) -> String {
    let mut data = Data::new(vehicle);
    let hover = vehicle.uniform_hover_speed_rad_s().unwrap_or(0.0);
    let mut s = FloatingState::at_rest(vehicle, Vec3::new(0.0, 0.0, 100.0));
    let mut input = StepInput::uniform(vehicle, hover);
    let mut out = String::from("time_s,x_m,y_m,z_m,qw,qx,qy,qz");
    for b in &vehicle.bodies[1..] {
        let _ = write!(out, ",{}", b.joint);
    }
    for r in &vehicle.rotors {
        let _ = write!(out, ",{}_rad_s", r.name);
    }
    out.push('\n');
    let steps = (seconds / 1e-3).round() as u64;
    for k in 0..=steps {
        if k % 10 == 0 || !s.status.is_running() {
            let _ = write!(out, "{}", s.time_s);
            for x in s
                .position_m
                .iter()
                .chain(&s.quat_wxyz)
                .chain(&s.q)
                .chain(&s.rotor_speeds_rad_s)
            {
                let _ = write!(out, ",{x}");
            }
            out.push('\n');
        }
        if k == steps || !s.status.is_running() {
            break;
        }
        let t = s.time_s;
        for (i, c) in input.rotor_speed_commands_rad_s.iter_mut().enumerate() {
            *c = hover * (1.0 + 0.03 * math::sin(TAU * (0.5 + 0.1 * i as f64) * t));
        }
        for (j, (e, b)) in input
            .joint_efforts
            .iter_mut()
            .zip(&vehicle.bodies[1..])
            .enumerate()
        {
            let limit = if b.limits.effort.is_finite() {
                b.limits.effort
            } else {
                0.25
            };
            *e = 0.2 * limit * math::sin(TAU * (0.3 + 0.2 * j as f64) * t);
        }
        step(
            vehicle,
            &mut data,
            &mut s,
            &input,
            1e-3,
            StepOptions { motor_lag: true },
        );
    }
    out
}
