"""`qms.run`, `qms.sweep`, the Python controllers and the kinematics over numpy arrays."""

import json
import subprocess

import numpy as np
import pytest

import qms
from controllers import HoverPD, Raises, ReturnsNaN, WrongShape


def without_wall_clock(metrics):
    return [{k: v for k, v in m.items() if k != "compute_ns_mean_p99"} for m in metrics]


def test_run_metrics_equal_the_command_lines_metrics_json(qms_bin, root, tmp_path):
    scenario = qms.Scenario.load(str(root / "assets/scenarios/paper-windy.toml")).until(20.0)
    path = tmp_path / "windy-20s.toml"
    path.write_text(scenario.to_toml())
    out = subprocess.run(
        [qms_bin, "run", str(path), "--controller", "ric", "--json", "--no-files"],
        check=True, capture_output=True, text=True,
    )
    expected = json.loads(out.stdout)
    run = qms.run(qms.Scenario.load(str(path)), controller="ric")
    assert without_wall_clock([run.metrics]) == without_wall_clock(expected)
    assert run.status == "completed" and run.reason is None
    # Every CSV column, by name: a sample per 10 ms over 20 s, the final state included.
    assert len(run["time_s"]) == 2001
    assert run["time_s"][0] == 0.0
    assert "wind_x_m_s" in run and "x_measured_m" in run
    with pytest.raises(KeyError, match="no column `nope`"):
        run["nope"]


def test_a_python_pd_hovers_and_tracks_the_paper_scenarios_first_move():
    scenario = qms.Scenario.paper().until(14.5)
    pd = HoverPD()
    run = qms.run(scenario, controller=pd)
    assert run.status == "completed", run.reason
    assert run.controller == "hover-pd"
    assert pd.calls == 1450  # 100 Hz for 14.5 s
    t = run["time_s"]
    hover = t < 5.0
    assert np.max(np.abs(run["z_m"][hover] - 1.0)) < 0.02
    # After the 5-13 s move to (1.0, 0.5, 0.5): the gripper within 5 cm of the pick pose.
    held = t > 14.0
    err = np.sqrt(
        (run["ee_x_desired_m"] - run["ee_x_m"]) ** 2
        + (run["ee_y_desired_m"] - run["ee_y_m"]) ** 2
        + (run["ee_z_desired_m"] - run["ee_z_m"]) ** 2
    )
    assert np.max(err[held]) < 0.05, np.max(err[held])
    assert abs(run["ee_x_m"][-1] - 1.0) < 0.05


@pytest.mark.parametrize(
    "controller, message",
    [
        (Raises(), "update() raised RuntimeError: the sensor went away"),
        (WrongShape(), "`moments_nm`: expected 3 numbers, got 2"),
        (ReturnsNaN(), "commanded W1 = NaN"),
    ],
)
def test_a_failing_python_controller_ends_its_run_with_its_message(controller, message):
    run = qms.run(qms.Scenario.paper().until(2.0), controller=controller)
    assert run.status == "diverged"
    assert message in run.reason, run.reason
    assert controller.name in run.reason


def test_a_sweep_flies_a_python_controller_beside_a_built_in_one(root, tmp_path):
    spec = tmp_path / "sweep.toml"
    (tmp_path / "first-move.toml").write_text(qms.Scenario.paper().until(14.0).to_toml())
    spec.write_text(
        'name = "pd vs ric"\nscenario = "first-move.toml"\n'
        'controllers = ["ric", "hover-pd"]\n'
        '[[axes]]\nvariable = "wind_speed_m_s"\nvalues = [0.0, 1.0]\n'
    )
    result = qms.sweep(str(spec), controllers=[HoverPD], jobs=2)
    assert len(result) == 4
    assert sorted(set(result.rows["controller"])) == ["hover-pd", "ric"]
    assert all(o == "completed" for o in result.rows["outcome"])
    assert "controllers" in json.dumps(result.summary)


def test_bad_input_raises_a_value_error_naming_the_problem():
    with pytest.raises(ValueError, match="duration_s"):
        qms.Scenario.from_toml("duration_s = -1.0\n")
    with pytest.raises(ValueError, match=r"disturbances.wind.mean_m_s`: invalid length 2"):
        qms.Scenario.paper().replace(disturbances={"wind": {"mean_m_s": [1.0, 2.0]}})
    with pytest.raises(ValueError, match="unknown field `windd`"):
        qms.Scenario.paper().replace(disturbances={"windd": {}})
    with pytest.raises(ValueError, match="unknown controller `nope`"):
        qms.run(qms.Scenario.paper(), controller="nope")
    with pytest.raises(ValueError, match="period_s"):
        qms.run(qms.Scenario.paper(), controller=type("NoPeriod", (), {"update": lambda s, t, o: {}})())
    with pytest.raises(ValueError, match=r"q\[0, 3\]: not a finite number"):
        qms.fk(np.array([[0.0, 0.0, 1.0, np.nan, 0.0, 0.0, 1.5, 0.0]]))
    with pytest.raises(ValueError, match=r"expected shape \(N, 8\)"):
        qms.fk(np.zeros((2, 7)))


def test_disturbances_are_set_from_python_and_read_back():
    calm = qms.Scenario.paper()
    assert calm.disturbances is None
    windy = calm.replace(disturbances={"wind": {"mean_m_s": [2.0, 0.0, 0.0], "turbulence": "light", "seed": 4},
                                       "delay_ms": 5.0})
    assert windy.disturbances["wind"]["mean_m_s"] == [2.0, 0.0, 0.0]
    assert windy.disturbances["delay_ms"] == 5.0
    assert qms.Scenario.from_toml(windy.to_toml()).to_dict() == windy.to_dict()


def test_ik_of_fk_returns_the_pose_over_arrays():
    rng = np.random.default_rng(1)
    n = 50
    position = np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(0.4, 1.5, n)])
    rpy = np.column_stack([np.zeros(n), rng.uniform(-0.3, 0.3, n), rng.uniform(-1, 1, n)])
    q, ok = qms.ik(position, rpy)
    assert ok.sum() > n // 2
    pose = qms.fk(q[ok])
    np.testing.assert_allclose(pose["position_m"], position[ok], atol=1e-9)
    np.testing.assert_allclose(pose["gripper_rpy_rad"], rpy[ok], atol=1e-9)
    assert np.all(np.isnan(q[~ok]))


def test_dynamics_free_fall_accelerates_at_g():
    q = np.array([[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, np.pi / 2, 0.0]])
    ddq = qms.dynamics(q, np.zeros((1, 8)), np.zeros((1, 4)))
    assert ddq.shape == (1, 8)
    np.testing.assert_allclose(ddq[0, 2], -9.81, atol=1e-9)
    with pytest.raises(ValueError, match="rotor_speeds_rad_s\\[0, 2\\]: must be >= 0"):
        qms.dynamics(q, np.zeros((1, 8)), np.array([[1.0, 1.0, -1.0, 1.0]]))
