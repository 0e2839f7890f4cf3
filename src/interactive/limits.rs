//! The ranges the session's live settings accept, one check each: the session's setters and
//! a recording's check ([`crate::timeline::recording`]) both call these. A refusal is an
//! [`InputError`] naming the setting (its field) and the allowed range.

use crate::input::InputError;

/// The mean wind: each component finite, within +-30 m/s.
pub fn wind(mean_m_s: &[f64; 3]) -> Result<(), InputError> {
    match mean_m_s
        .iter()
        .find(|v| !(v.is_finite() && v.abs() <= 30.0))
    {
        Some(v) => Err(InputError::field(
            "wind.mean_m_s",
            format!("each component must be in [-30, 30] m/s, got {v}"),
        )),
        None => Ok(()),
    }
}

/// The turbulence's 20 ft wind speed, m/s, in [0, 60] (none: off).
pub fn turbulence(wind20_m_s: Option<f64>) -> Result<(), InputError> {
    match wind20_m_s {
        Some(w) if !(w.is_finite() && (0.0..=60.0).contains(&w)) => Err(InputError::field(
            "turbulence.wind20_m_s",
            format!("must be in [0, 60] m/s at 20 ft, got {w}"),
        )),
        _ => Ok(()),
    }
}

/// The sensor noise's multiple of the mocap preset, in [0, 10].
pub fn noise_scale(k: f64) -> Result<(), InputError> {
    if k.is_finite() && (0.0..=10.0).contains(&k) {
        Ok(())
    } else {
        Err(InputError::field(
            "noise.scale",
            format!("must be in [0, 10], got {k}"),
        ))
    }
}

/// The measurement delay, ms, in [0, 200].
pub fn delay_ms(ms: f64) -> Result<(), InputError> {
    if ms.is_finite() && (0.0..=200.0).contains(&ms) {
        Ok(())
    } else {
        Err(InputError::field(
            "delay_ms",
            format!("must be in [0, 200] ms, got {ms}"),
        ))
    }
}

/// The resting payload's mass, kg, in [0.01, 0.5].
pub fn payload_mass(mass_kg: f64) -> Result<(), InputError> {
    if mass_kg.is_finite() && (0.01..=0.5).contains(&mass_kg) {
        Ok(())
    } else {
        Err(InputError::field(
            "payload.mass_kg",
            format!("must be in [0.01, 0.5] kg, got {mass_kg}"),
        ))
    }
}

/// A rotor's effectiveness from `start_s` on: rotor 1 to 4, effectiveness in [0, 1].
pub fn rotor_fault(
    rotor: u8,
    effectiveness: f64,
    start_s: f64,
) -> Result<crate::disturbance::RotorFault, InputError> {
    let fault = crate::disturbance::RotorFault {
        rotor,
        effectiveness,
        start_s,
    };
    fault.check(f64::INFINITY).map_err(|e| e.within("fault"))?;
    Ok(fault)
}

/// The rotor coefficients a mixer may assume: each KF and KM positive, finite and at most
/// 0.01 (N s^2, N m s^2; the paper's are near 1e-5 and 1e-7), so `G~` stays invertible.
pub fn mixer(model: &crate::scenario::MixerOverride) -> Result<(), InputError> {
    let named = model
        .thrust_coefficients_n_s2
        .iter()
        .enumerate()
        .map(|(i, v)| (format!("KF{}", i + 1), *v))
        .chain(
            model
                .drag_coefficients_n_m_s2
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("KM{}", i + 1), *v)),
        );
    for (name, v) in named {
        if !(v.is_finite() && v > 0.0 && v <= 0.01) {
            return Err(InputError::field(
                format!("mixer.{name}"),
                format!("must be in (0, 0.01], got {v}"),
            ));
        }
    }
    Ok(())
}
