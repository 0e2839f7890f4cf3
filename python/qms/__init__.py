"""QMS from Python: the quadrotor with a 2-link arm of Khalifa and Fanni, its controllers, and
Gymnasium environments, over the same Rust core as the ``qms`` command line and the app.

>>> import qms
>>> run = qms.run(qms.Scenario.paper(), controller="ric")
>>> run["x_m"][-1], run.metrics["hold_ee_position_error_max_m"], run.status
"""

from __future__ import annotations

import csv
import io
import json
from typing import Any, Dict, Iterable, Optional, Sequence, Union

import numpy as np

from . import _qms
from ._qms import Scenario

__all__ = [
    "Scenario",
    "Run",
    "Sweep",
    "run",
    "sweep",
    "fk",
    "ik",
    "dynamics",
    "controllers",
    "OBSERVATION_NAMES",
]
__version__ = _qms.__version__
OBSERVATION_NAMES = tuple(_qms.OBSERVATION_NAMES)


class Run:
    """A finished run: every column of ``qms run``'s CSV as a numpy array (``run["time_s"]``,
    ``run["x_m"]``, ...), the metrics as its ``metrics.json`` gives them, how it ended."""

    def __init__(self, raw: Dict[str, Any]):
        self.columns: Dict[str, np.ndarray] = raw["columns"]
        self.metrics: Dict[str, Any] = raw["metrics"]
        #: ``completed``, ``crashed`` or ``diverged``.
        self.status: str = raw["status"]
        #: Why it stopped early (None when it completed).
        self.reason: Optional[str] = raw["reason"]
        self.end_time_s: float = raw["end_time_s"]
        self.controller: str = raw["controller"]
        #: The payload events: time, action, gripper position, error.
        self.events = raw["events"]

    def __getitem__(self, column: str) -> np.ndarray:
        try:
            return self.columns[column]
        except KeyError:
            raise KeyError(
                f"no column `{column}` (the columns: {', '.join(self.columns)})"
            ) from None

    def __contains__(self, column: str) -> bool:
        return column in self.columns

    def keys(self) -> Iterable[str]:
        return self.columns.keys()

    def __repr__(self) -> str:
        return (
            f"Run({self.controller}, {self.status} at {self.end_time_s:g} s, "
            f"{len(self.columns['time_s'])} samples)"
        )


def run(scenario: Scenario, controller: Union[str, Any, None] = None) -> Run:
    """Fly ``scenario`` with ``controller``: a name (``"ric"``, ``"fmrlc"``, ``"dflc"``,
    ``"se3"``, ``"pid"``, a registered one's), or a Python controller: an object with
    ``period_s`` and ``update(t, obs)`` returning a command dict (see ``docs``), flown as
    given (its ``reset()`` called first when it has one). None: the scenario's own."""
    return Run(_qms.run(scenario, controller))


class Sweep:
    """A finished sweep: ``rows`` (a numpy record array of ``runs.csv``), ``frame()`` (a pandas
    DataFrame when pandas is installed), ``summary`` (``summary.json``), ``csv`` (the text)."""

    def __init__(self, csv_text: str, summary_json: str):
        self.csv = csv_text
        self.summary = json.loads(summary_json)
        reader = csv.reader(io.StringIO(csv_text))
        header = next(reader)
        records = list(reader)
        columns = list(zip(*records)) if records else [()] * len(header)
        arrays = [_column(values) for values in columns]
        self.rows = np.rec.fromarrays(arrays, names=header) if records else np.rec.fromarrays(
            [np.array([], dtype=float) for _ in header], names=header
        )

    def frame(self):
        """The rows as a pandas DataFrame (pandas must be installed)."""
        import pandas as pd

        return pd.read_csv(io.StringIO(self.csv))

    def __len__(self) -> int:
        return len(self.rows)


def _column(values: Sequence[str]) -> np.ndarray:
    try:
        return np.array([float(v) if v != "" else np.nan for v in values])
    except ValueError:
        return np.array(values, dtype=object)


def sweep(
    spec: str,
    controllers: Optional[Sequence[Any]] = None,
    jobs: Optional[int] = None,
) -> Sweep:
    """Run the sweep of the spec file ``spec`` (``qms sweep``'s format) on ``jobs`` threads
    (None: every core). ``controllers``: Python controllers (objects, deep-copied for each
    run, or classes called for each run), registered under their names first so that the
    spec's ``controllers`` can name them."""
    text, summary = _qms.sweep(spec, list(controllers or []), jobs)
    return Sweep(text, summary)


def _rows(a, width: int, name: str) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.ndim == 1:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != width:
        raise ValueError(f"{name}: expected shape (N, {width}) or ({width},), got {a.shape}")
    return np.ascontiguousarray(a)


def fk(q, scenario: Optional[Scenario] = None) -> Dict[str, np.ndarray]:
    """Forward kinematics of states ``q`` (N, 8): ``position_m``, ``gripper_rpy_rad``,
    ``euler_zyx_rad`` (N, 3) and ``rotation`` (N, 3, 3)."""
    return _qms.fk(_rows(q, 8, "q"), scenario)


def ik(position_m, gripper_rpy_rad, scenario: Optional[Scenario] = None):
    """Inverse kinematics: ``(q, ok)`` for end-effector positions and gripper roll, pitch, yaw
    (N, 3 each); ``q`` (N, 8) in the reset configuration, NaN where ``ok`` is False."""
    return _qms.ik(
        _rows(position_m, 3, "position_m"), _rows(gripper_rpy_rad, 3, "gripper_rpy_rad"), scenario
    )


def dynamics(q, dq, rotor_speeds_rad_s, joint_torques_nm=None, payload_kg: float = 0.0,
             scenario: Optional[Scenario] = None) -> np.ndarray:
    """Forward dynamics: the accelerations ``ddq`` (N, 8) of states ``q``, ``dq`` (N, 8) under
    rotor speeds (N, 4) and joint torques (N, 2; None: zero)."""
    tm = None if joint_torques_nm is None else _rows(joint_torques_nm, 2, "joint_torques_nm")
    return _qms.dynamics(
        _rows(q, 8, "q"), _rows(dq, 8, "dq"), _rows(rotor_speeds_rad_s, 4, "rotor_speeds_rad_s"),
        tm, float(payload_kg), scenario,
    )


def controllers():
    """Every controller's name: the built-in ones, then the registered ones."""
    return _qms.controllers()


def _register_envs() -> None:
    try:
        import gymnasium
    except ImportError:  # the package works without Gymnasium; the environments need it
        return
    from .envs import register

    register(gymnasium)


_register_envs()
