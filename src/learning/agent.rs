//! The agent as a controller: a law whose command is whatever the environment last wrote into
//! its state, flown through the same controller step, attitude loop and mixer as any law.

use crate::control::{
    Command, ControlInput, ControlLaw, ControlStep, ControllerKind, ControllerState,
    CustomController,
};
use std::sync::{Arc, OnceLock};

/// The name the agent flies under (in metrics and error messages).
pub const AGENT_NAME: &str = "agent";

/// The agent's sample period, s: 100 Hz, ten plant steps of the default 1 ms.
pub const AGENT_PERIOD_S: f64 = 0.01;

/// The agent's state: the command the environment set for this period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AgentState {
    /// The command, held until the environment sets the next one.
    pub command: Command,
}

impl Default for AgentState {
    fn default() -> Self {
        Self {
            command: Command::RotorSpeeds {
                speeds_rad_s: [0.0; 4],
                joint_torques_nm: [0.0; 2],
            },
        }
    }
}

/// The law: it returns its state's command.
#[derive(Debug, Default)]
pub struct AgentLaw;

impl ControlLaw for AgentLaw {
    fn name(&self) -> &str {
        AGENT_NAME
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(AgentState::default())
    }

    fn step(&self, state: &mut ControllerState, _input: &ControlInput<'_>) -> ControlStep {
        ControlStep::of(state.get_or_reset(AgentState::default).command)
    }
}

/// The agent's controller kind (registered once, on first use).
pub fn agent_kind() -> Result<ControllerKind, String> {
    static KIND: OnceLock<Result<ControllerKind, String>> = OnceLock::new();
    KIND.get_or_init(|| {
        crate::control::register_or_replace(CustomController {
            law: Arc::new(AgentLaw),
            period_s: AGENT_PERIOD_S,
        })
    })
    .clone()
}
