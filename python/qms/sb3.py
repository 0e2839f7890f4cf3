"""Stable-Baselines3 takes its own ``VecEnv``, not Gymnasium's vector environments: this adapts
the QMS vector environment (stepped in Rust, in parallel) to it.

    from qms.sb3 import make_vec_env
    venv = make_vec_env("qms/Reach-v0", num_envs=16, seed=0)
    model = stable_baselines3.PPO("MlpPolicy", venv)

Needs ``pip install stable-baselines3`` (``pip install "./python[sb3]"``).
"""

from __future__ import annotations

from typing import Any, List, Optional

import gymnasium
import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from .envs import QmsVectorEnv


class SB3VecEnv(VecEnv):
    """A ``QmsVectorEnv`` as Stable-Baselines3's ``VecEnv``: ``dones`` are terminated or
    truncated; an ended episode's last observation is ``infos[i]["terminal_observation"]`` and
    ``infos[i]["TimeLimit.truncated"]`` says it was cut by the time limit (SB3 then
    bootstraps its value)."""

    def __init__(self, venv: QmsVectorEnv):
        self.venv = venv
        self._actions: Optional[np.ndarray] = None
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)

    def reset(self):
        seeds = None if all(s is None for s in self._seeds) else [int(s or 0) for s in self._seeds]
        obs, _ = self.venv.reset(seed=seeds)
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1)

    def step_wait(self):
        obs, rewards, terminated, truncated, infos = self.venv.step(self._actions)
        dones = terminated | truncated
        out: List[dict] = []
        for i in range(self.num_envs):
            info = {"ee_error_m": float(infos["ee_error_m"][i])}
            if dones[i]:
                info["terminal_observation"] = infos["final_obs"][i].copy()
                info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
                if terminated[i]:
                    info["reason"] = self.venv.reason(i)
            out.append(info)
        return obs, rewards.astype(np.float32), dones, out

    def close(self) -> None:
        self.venv.close()

    def get_attr(self, attr_name: str, indices=None) -> List[Any]:
        value = getattr(self.venv, attr_name)
        return [value for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        raise AttributeError(f"{attr_name}: the QMS environments take their settings when made")

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> List[Any]:
        raise AttributeError(f"{method_name}: the QMS environments are stepped together, not one by one")

    def env_is_wrapped(self, wrapper_class, indices=None) -> List[bool]:
        return [False for _ in self._get_indices(indices)]


def make_vec_env(env_id: str = "qms/Reach-v0", num_envs: int = 16, seed: Optional[int] = None,
                 **options) -> SB3VecEnv:
    """``gymnasium.make_vec(env_id, num_envs, vectorization_mode="vector_entry_point",
    **options)`` as an SB3 ``VecEnv``; ``seed`` seeds environment i with ``seed + i``."""
    venv = gymnasium.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point",
                              **options)
    env = SB3VecEnv(venv)
    if seed is not None:
        env.seed(seed)
    return env
