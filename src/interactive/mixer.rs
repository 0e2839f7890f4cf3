//! The rotor coefficients the controllers' mixers assume in a live session (eq. 43's `G~`):
//! the scenario's, or identified ones applied from the test stand. The plant keeps its own
//! true coefficients either way, so a wrong identification shows as a tracking error.

use super::{Input, Session, limits};
use crate::scenario::{MixerOverride, mixer_for};
use crate::simulation::MixerModel;

impl Session {
    /// The coefficients every vehicle's mixer assumes from now on (none: the scenario's),
    /// each checked by [`limits::mixer`]. Journaled.
    pub fn set_mixer(&mut self, model: Option<MixerOverride>) -> Result<(), String> {
        if let Some(m) = &model {
            limits::mixer(m)?;
        }
        let effective = model.clone().or_else(|| self.scenario.file.mixer.clone());
        let mut built = Vec::with_capacity(self.vehicles.len());
        for v in &self.vehicles {
            built.push(
                mixer_for(&v.sim.plant.rotors, effective.as_ref())
                    .ok_or("mixer: these coefficients give a singular G~")?,
            );
        }
        // Nothing changes unless every vehicle's mixer was built.
        for (v, (mixer, mixer_model)) in self.vehicles.iter_mut().zip(built) {
            v.sim.mixer = mixer;
            v.sim.mixer_model = mixer_model;
        }
        self.message = match &model {
            Some(_) => {
                "the mixer assumes the identified coefficients (the plant keeps its own)".into()
            }
            None => "the mixer assumes the scenario's coefficients".into(),
        };
        self.log(Input::Mixer { model });
        Ok(())
    }

    /// The coefficients the focused vehicle's mixer assumes when they are not the plant's.
    pub fn mixer_override(&self) -> Option<MixerOverride> {
        match &self.focused().sim.mixer_model {
            MixerModel::Plant => None,
            MixerModel::Given {
                thrust_coefficients_n_s2,
                drag_coefficients_n_m_s2,
            } => Some(MixerOverride {
                thrust_coefficients_n_s2: *thrust_coefficients_n_s2,
                drag_coefficients_n_m_s2: *drag_coefficients_n_m_s2,
            }),
        }
    }

    /// The coefficients the focused vehicle's mixer assumes: KF1..KF4, KM1..KM4.
    pub fn mixer_coefficients(&self) -> ([f64; 4], [f64; 4]) {
        let plant = &self.focused().sim.plant.rotors;
        match self.mixer_override() {
            Some(m) => (m.thrust_coefficients_n_s2, m.drag_coefficients_n_m_s2),
            None => (plant.kf, plant.km),
        }
    }
}
