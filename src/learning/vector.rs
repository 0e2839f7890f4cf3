//! Many environments stepped at once: in parallel on every core natively (rayon), one after
//! the other in wasm32; each environment the same bits as an [`Env`] given the same seeds and
//! actions. An environment whose episode ends is reset in the same step (Gymnasium's
//! "same-step" autoreset): its final observation is kept apart and the observation returned is
//! the next episode's first.

use super::env::{Env, Transition};
use super::{ACTION_SIZE, EnvConfig, OBSERVATION_SIZE};
use crate::scenario::Scenario;

/// A batch of environments and the buffers of their last step (allocated once).
#[derive(Clone, Debug)]
pub struct VecEnv {
    envs: Vec<Env>,
    /// Each environment's last transition.
    pub transitions: Vec<Transition>,
    /// Each environment's final observation when its episode ended in the last step
    /// (`has_final`), row-major.
    pub final_observations: Vec<f64>,
    /// Whether each environment's episode ended in the last step (and it was reset).
    pub has_final: Vec<bool>,
}

/// `obs` has a row for each of `n` environments.
fn check_observations(n: usize, obs: &[f64]) -> Result<(), String> {
    if obs.len() != n * OBSERVATION_SIZE {
        return Err(format!(
            "observations: expected {} values, got {}",
            n * OBSERVATION_SIZE,
            obs.len()
        ));
    }
    Ok(())
}

/// One environment's step into its rows of the buffers.
fn step_one(
    env: &mut Env,
    action: &[f64],
    obs: &mut [f64],
    final_obs: &mut [f64],
    transition: &mut Transition,
    has_final: &mut bool,
) -> Result<(), String> {
    let obs: &mut [f64; OBSERVATION_SIZE] = obs.try_into().map_err(|_| "observation rows")?;
    *transition = env.step(action)?;
    *has_final = transition.terminated || transition.truncated;
    env.observe(obs)?;
    if *has_final {
        final_obs.copy_from_slice(obs);
        env.reset(None)?;
        env.observe(obs)?;
    }
    Ok(())
}

impl VecEnv {
    /// `n` environments of `config` over `scenario` (see [`Env::new`]).
    pub fn new(config: EnvConfig, scenario: Option<&Scenario>, n: usize) -> Result<Self, String> {
        if n == 0 {
            return Err("num_envs: must be at least 1, got 0".to_owned());
        }
        let env = Env::new(config, scenario)?;
        Ok(Self {
            envs: vec![env; n],
            transitions: vec![Transition::default(); n],
            final_observations: vec![0.0; n * OBSERVATION_SIZE],
            has_final: vec![false; n],
        })
    }

    /// How many environments.
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Whether there are none (never: [`VecEnv::new`] refuses 0).
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }

    /// The environments.
    pub fn envs(&self) -> &[Env] {
        &self.envs
    }

    /// Reset every environment: environment `i` with `seeds[i]` (or, without seeds, its next
    /// episode), and write their observations into `obs` (`len() * OBSERVATION_SIZE`).
    pub fn reset(&mut self, seeds: Option<&[u64]>, obs: &mut [f64]) -> Result<(), String> {
        let n = self.envs.len();
        if let Some(s) = seeds
            && s.len() != n
        {
            return Err(format!(
                "seed: expected {n} seeds, one per environment, got {}",
                s.len()
            ));
        }
        check_observations(n, obs)?;
        for (i, (env, row)) in self
            .envs
            .iter_mut()
            .zip(obs.chunks_mut(OBSERVATION_SIZE))
            .enumerate()
        {
            env.reset(seeds.map(|s| s[i]))?;
            env.observe(row.try_into().map_err(|_| "observation rows")?)?;
        }
        self.has_final.fill(false);
        Ok(())
    }

    /// Step every environment with its row of `actions` (`len() * ACTION_SIZE`), writing the
    /// observations into `obs` and the rest into [`VecEnv::transitions`],
    /// [`VecEnv::final_observations`] and [`VecEnv::has_final`]. Every action is checked
    /// before any environment moves: a bad one is refused naming the environment, with
    /// nothing changed.
    pub fn step(&mut self, actions: &[f64], obs: &mut [f64]) -> Result<(), String> {
        let n = self.envs.len();
        if actions.len() != n * ACTION_SIZE {
            return Err(format!(
                "actions: expected {n} x {ACTION_SIZE} values, got {}",
                actions.len()
            ));
        }
        check_observations(n, obs)?;
        for (i, a) in actions.chunks(ACTION_SIZE).enumerate() {
            Env::check_action(a).map_err(|e| format!("environment {i}: {e}"))?;
        }
        if let Some(i) = self.envs.iter().position(|e| e.simulation().is_none()) {
            return Err(format!(
                "environment {i}: the environment has not been reset: call reset first"
            ));
        }
        self.step_all(actions, obs)
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn step_all(&mut self, actions: &[f64], obs: &mut [f64]) -> Result<(), String> {
        use rayon::prelude::*;
        self.envs
            .par_iter_mut()
            .zip(actions.par_chunks(ACTION_SIZE))
            .zip(obs.par_chunks_mut(OBSERVATION_SIZE))
            .zip(self.final_observations.par_chunks_mut(OBSERVATION_SIZE))
            .zip(self.transitions.par_iter_mut())
            .zip(self.has_final.par_iter_mut())
            .with_min_len(4)
            .enumerate()
            .try_for_each(|(i, (((((env, a), o), f), t), h))| {
                step_one(env, a, o, f, t, h).map_err(|e| format!("environment {i}: {e}"))
            })
    }

    #[cfg(target_arch = "wasm32")]
    fn step_all(&mut self, actions: &[f64], obs: &mut [f64]) -> Result<(), String> {
        for (i, (((((env, a), o), f), t), h)) in self
            .envs
            .iter_mut()
            .zip(actions.chunks(ACTION_SIZE))
            .zip(obs.chunks_mut(OBSERVATION_SIZE))
            .zip(self.final_observations.chunks_mut(OBSERVATION_SIZE))
            .zip(self.transitions.iter_mut())
            .zip(self.has_final.iter_mut())
            .enumerate()
        {
            step_one(env, a, o, f, t, h).map_err(|e| format!("environment {i}: {e}"))?;
        }
        Ok(())
    }
}
