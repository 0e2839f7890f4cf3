//! Rotor faults (docs/model.md, "Rotor faults"): from a given time a rotor keeps only a fraction of
//! its effectiveness, ArduPilot's `SIM_ENGINE_MUL` semantics: the rotor's thrust `KF W^2` and
//! drag moment `KM W^2` are both scaled by the factor, its speed (and so its gyroscopic term and
//! its linear rotor drag) is not; 0 is a total failure (a broken propeller). The mixer does not
//! know: it keeps commanding the healthy rotor model.

use crate::input::InputError;
use serde::{Deserialize, Serialize};

/// `[[disturbances.faults]]`: rotor `rotor` (1 to 4) at `effectiveness` from `start_s` on.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorFault {
    /// Which rotor, 1 to 4 (docs/model.md's numbering: 1 at +x_B, 2 at -y_B, 3 at -x_B, 4 at +y_B).
    pub rotor: u8,
    /// The fraction of thrust and drag moment left, in [0, 1].
    pub effectiveness: f64,
    /// From when, s.
    pub start_s: f64,
}

impl RotorFault {
    /// The fault's problem, if any.
    pub fn check(&self, duration_s: f64) -> Result<(), InputError> {
        if !(1..=4).contains(&self.rotor) {
            return Err(InputError::field(
                "rotor",
                format!("must be 1, 2, 3 or 4, got {}", self.rotor),
            ));
        }
        if !(self.effectiveness.is_finite() && (0.0..=1.0).contains(&self.effectiveness)) {
            return Err(InputError::field(
                "effectiveness",
                format!("must be in [0, 1], got {}", self.effectiveness),
            ));
        }
        if !(self.start_s.is_finite() && self.start_s >= 0.0 && self.start_s <= duration_s) {
            return Err(InputError::field(
                "start_s",
                format!(
                    "must be a time in [0, {duration_s}] s, got {}",
                    self.start_s
                ),
            ));
        }
        Ok(())
    }
}

/// Each rotor's effectiveness at `t_s`: 1 unless a fault has started; of several faults on one
/// rotor, the one that started last holds (ties: the later in the list).
pub fn effectiveness_at(faults: &[RotorFault], t_s: f64) -> [f64; 4] {
    let mut e = [1.0; 4];
    let mut since = [f64::NEG_INFINITY; 4];
    for f in faults.iter().filter(|f| f.start_s <= t_s) {
        let i = usize::from(f.rotor - 1);
        if f.start_s >= since[i] {
            e[i] = f.effectiveness;
            since[i] = f.start_s;
        }
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_latest_fault_of_each_rotor_holds() {
        let f = |rotor, effectiveness, start_s| RotorFault {
            rotor,
            effectiveness,
            start_s,
        };
        let faults = [f(2, 0.8, 40.0), f(2, 0.5, 20.0), f(4, 0.0, 60.0)];
        assert_eq!(effectiveness_at(&faults, 0.0), [1.0; 4]);
        assert_eq!(effectiveness_at(&faults, 20.0), [1.0, 0.5, 1.0, 1.0]);
        assert_eq!(effectiveness_at(&faults, 45.0), [1.0, 0.8, 1.0, 1.0]);
        assert_eq!(effectiveness_at(&faults, 60.0), [1.0, 0.8, 1.0, 0.0]);
        assert!(f(0, 0.5, 1.0).check(10.0).is_err());
        assert!(f(1, 1.5, 1.0).check(10.0).is_err());
        assert!(f(1, 0.5, 11.0).check(10.0).is_err());
        assert!(f(4, 0.0, 10.0).check(10.0).is_ok());
    }
}
