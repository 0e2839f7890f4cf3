"""Gymnasium environments over QMS's learning environments (``qms::learning``, Rust).

- ``qms/Reach-v0``: bring the gripper to a random reachable pose (a 2 s move from the hanging
  home pose, then hold it), 5 s episodes.
- ``qms/PickPlace-v0``: the scenario's pick and place (the paper's by default) with a random
  payload mass, for the scenario's length (100 s).

Options (``gymnasium.make(id, **options)``): ``action`` (``"thrust_attitude"``, the default;
``"thrust_moments"``; ``"rotor_speeds"``), ``episode_s``, ``randomization`` (a dict:
``wind_max_m_s``, ``turbulence``, ``noise_scale_max``, ``delay_ms_max``,
``fault_probability``, ``fault_min_effectiveness``, ``mass_scale``, ``inertia_scale``,
``payload_kg``), ``scenario`` (a ``qms.Scenario``). The observation, action, reward and
termination are documented in ``docs/python.md``.
"""

from __future__ import annotations

from typing import Any, Dict, Optional

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv

from . import _qms

OBSERVATION_SIZE, ACTION_SIZE, OBSERVATION_NAMES, RANDOMIZATION_OPTIONS = _qms.spaces()

_OBS_SPACE = spaces.Box(-np.inf, np.inf, shape=(OBSERVATION_SIZE,), dtype=np.float64)
_ACT_SPACE = spaces.Box(-1.0, 1.0, shape=(ACTION_SIZE,), dtype=np.float32)


def _check_render_mode(render_mode: Optional[str], allowed) -> None:
    if render_mode is not None and render_mode not in allowed:
        raise ValueError(f"render_mode={render_mode!r}: allowed: None, {', '.join(allowed)}")


def _action(action) -> np.ndarray:
    a = np.asarray(action, dtype=np.float64)
    if a.shape != (ACTION_SIZE,):
        raise ValueError(
            f"action: expected shape ({ACTION_SIZE},) (4 for the level, 2 joint torques), got {a.shape}"
        )
    return np.ascontiguousarray(a)


class QmsEnv(gymnasium.Env):
    """One QMS environment (see the module's documentation)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}
    task = "reach"

    def __init__(self, action: str = "thrust_attitude", episode_s: Optional[float] = None,
                 randomization: Optional[Dict[str, Any]] = None, scenario=None,
                 render_mode: Optional[str] = None, render_size=(480, 360)):
        _check_render_mode(render_mode, self.metadata["render_modes"])
        self.render_mode = render_mode
        self.render_size = (int(render_size[0]), int(render_size[1]))
        self._env = _qms.Env(self.task, action, episode_s, randomization, scenario)
        self.observation_space = _OBS_SPACE
        self.action_space = _ACT_SPACE
        self._obs = np.zeros(OBSERVATION_SIZE)
        self._seeded = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None):
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset options: none are taken, got {sorted(options)}")
        if seed is None and not self._seeded:
            # Gymnasium's own seeding draws the first episode when none is given.
            seed = int(self.np_random.integers(0, 2**63))
        self._seeded = True
        self._env.reset(seed, self._obs)
        return self._obs.copy(), {"seed": self._env.seed}

    def step(self, action):
        reward, terminated, truncated, ee_error_m, reason = self._env.step(_action(action), self._obs)
        info = {"ee_error_m": ee_error_m}
        if reason is not None:
            info["reason"] = reason
        return self._obs.copy(), reward, terminated, truncated, info

    def render(self):
        """With ``render_mode="rgb_array"``: the episode now as the app draws it, offscreen
        ((height, width, 3) uint8; ``render_size`` = (width, height)); software rendering works."""
        if self.render_mode != "rgb_array":
            return None
        return self._env.render(*self.render_size)

    def scenario(self):
        """The episode's scenario (its target, payload and drawn disturbances): fly it with
        ``qms.run`` or open it in the app."""
        return self._env.scenario()

    def plant_state(self):
        """The plant's true state now: ``(time_s, q, dq, payload_kg)``."""
        return self._env.state()


class ReachEnv(QmsEnv):
    """``qms/Reach-v0``."""

    task = "reach"


class PickPlaceEnv(QmsEnv):
    """``qms/PickPlace-v0``."""

    task = "pick_place"


class QmsVectorEnv(VectorEnv):
    """``num_envs`` QMS environments stepped in Rust, in parallel on every core, into numpy
    arrays allocated once; episodes that end are reset in the same step (``final_obs`` in the
    infos, masked by ``_final_obs``)."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.SAME_STEP}
    task = "reach"

    def __init__(self, num_envs: int = 1, action: str = "thrust_attitude",
                 episode_s: Optional[float] = None,
                 randomization: Optional[Dict[str, Any]] = None, scenario=None,
                 render_mode: Optional[str] = None):
        _check_render_mode(render_mode, self.metadata["render_modes"])
        self.render_mode = render_mode
        self.num_envs = int(num_envs)
        self._env = _qms.VecEnv(self.num_envs, self.task, action, episode_s, randomization, scenario)
        self.single_observation_space = _OBS_SPACE
        self.single_action_space = _ACT_SPACE
        self.observation_space = gymnasium.vector.utils.batch_space(_OBS_SPACE, self.num_envs)
        self.action_space = gymnasium.vector.utils.batch_space(_ACT_SPACE, self.num_envs)
        n = self.num_envs
        self._obs = np.zeros((n, OBSERVATION_SIZE))
        self._actions = np.zeros((n, ACTION_SIZE))
        self._rewards = np.zeros(n)
        self._terminated = np.zeros(n, dtype=bool)
        self._truncated = np.zeros(n, dtype=bool)
        self._final_obs = np.zeros((n, OBSERVATION_SIZE))
        self._has_final = np.zeros(n, dtype=bool)
        self._seeded = False

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed if seed is None or isinstance(seed, int) else int(seed[0]))
        if options:
            raise ValueError(f"reset options: none are taken, got {sorted(options)}")
        if isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        elif seed is None:
            seeds = None if self._seeded else [
                int(s) for s in self.np_random.integers(0, 2**63, size=self.num_envs)
            ]
        else:
            seeds = [int(s) for s in seed]
        self._seeded = True
        self._env.reset(seeds, self._obs)
        return self._obs.copy(), {}

    def step(self, actions):
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, ACTION_SIZE):
            raise ValueError(
                f"actions: expected shape ({self.num_envs}, {ACTION_SIZE}), got {a.shape}"
            )
        self._actions[:] = a
        self._env.step(self._actions, self._obs, self._rewards, self._terminated,
                       self._truncated, self._final_obs, self._has_final)
        infos: Dict[str, Any] = {"ee_error_m": self._env.ee_errors(),
                                 "_ee_error_m": np.ones(self.num_envs, dtype=bool)}
        if self._has_final.any():
            infos["final_obs"] = self._final_obs.copy()
            infos["_final_obs"] = self._has_final.copy()
        return (self._obs.copy(), self._rewards.copy(), self._terminated.copy(),
                self._truncated.copy(), infos)

    def reason(self, i: int) -> Optional[str]:
        """Why environment ``i``'s episode terminated in the last step, if it did."""
        return self._env.reason(i)


class ReachVectorEnv(QmsVectorEnv):
    """``qms/Reach-v0``, vectorized."""

    task = "reach"


class PickPlaceVectorEnv(QmsVectorEnv):
    """``qms/PickPlace-v0``, vectorized."""

    task = "pick_place"


def register(gym) -> None:
    """Register the environments with Gymnasium (done on ``import qms``)."""
    for name, single, vector in [
        ("qms/Reach-v0", "ReachEnv", "ReachVectorEnv"),
        ("qms/PickPlace-v0", "PickPlaceEnv", "PickPlaceVectorEnv"),
    ]:
        if name in gym.registry:
            continue
        gym.register(
            id=name,
            entry_point=f"qms.envs:{single}",
            vector_entry_point=f"qms.envs:{vector}",
            disable_env_checker=False,
        )


class PolicyController:
    """A policy trained on these environments flown as a Python controller in ``qms.run`` and
    ``qms.sweep``: each controller step builds the observation the environment would give and
    turns the policy's action into the command the environment would fly.

    ``policy``: a callable from an observation (34,) to an action (6,), e.g.
    ``lambda o: model.predict(o, deterministic=True)[0]`` for a Stable-Baselines3 model.
    ``episode_s``: the episode length the policy was trained with (its time-fraction input).
    """

    period_s = 0.01

    def __init__(self, policy, action: str = "thrust_attitude", episode_s: float = 5.0,
                 scenario=None, name: str = "policy"):
        self.policy = policy
        self.name = name
        self.episode_s = float(episode_s)
        self._agent = _qms.Agent(action, scenario)

    def update(self, t, obs):
        sp = obs["setpoint"]
        q6 = np.concatenate([sp["x"], [sp["yaw"]], sp["joints"]])
        q6_rate = np.concatenate([sp["x_dot"], [sp["yaw_dot"]], sp["joints_dot"]])
        o = self._agent.observation(
            obs["q"].tolist(), obs["dq"].tolist(), q6.tolist(), q6_rate.tolist(),
            obs["payload_kg"] > 0.0, min(t / self.episode_s, 1.0),
        )
        action = np.asarray(self.policy(o), dtype=np.float64).reshape(-1)
        return self._agent.command(action.tolist(), float(obs["q"][5]))
