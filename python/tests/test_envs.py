"""The Gymnasium environments: the checker, seeds, the vectorized environment against single
ones, bad input."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import qms
import qms.envs


@pytest.mark.parametrize("env_id", ["qms/Reach-v0", "qms/PickPlace-v0"])
def test_check_env_passes(env_id):
    env = gymnasium.make(env_id, randomization={"wind_max_m_s": 2.0, "noise_scale_max": 1.0})
    check_env(env.unwrapped, skip_render_check=True)


def test_rgb_array_frames_are_the_apps_renderer_drawn_offscreen():
    env = gymnasium.make("qms/Reach-v0", render_mode="rgb_array", render_size=(160, 120))
    check_env(env.unwrapped)
    env.reset(seed=2)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    # The vehicle at the centre of the view: dark body pixels there on the white background.
    centre = frame[50:70, 70:90].reshape(-1, 3)
    assert centre.min() < 100, centre.min()
    assert (frame.reshape(-1, 3).min(axis=1) > 200).mean() > 0.3  # mostly background
    with pytest.raises(ValueError, match="render_mode='human'"):
        qms.envs.ReachEnv(render_mode="human")


def episode(env, seed, steps=60):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = env.step(rng.uniform(-0.2, 0.2, 6))
        out.append(np.append(obs, reward))
        if terminated or truncated:
            break
    return out


def test_the_same_seed_gives_the_same_episode():
    options = {"randomization": {"wind_max_m_s": 3.0, "turbulence": True, "noise_scale_max": 2.0,
                                 "delay_ms_max": 20.0, "mass_scale": (0.9, 1.1)}}
    a = episode(gymnasium.make("qms/Reach-v0", **options), seed=5)
    b = episode(gymnasium.make("qms/Reach-v0", **options), seed=5)
    c = episode(gymnasium.make("qms/Reach-v0", **options), seed=6)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    # The first observation is the hanging home pose's in both; the target and the wind differ.
    assert not all(np.array_equal(x, y) for x, y in zip(a, c))


def test_the_vector_env_equals_single_envs_bit_for_bit():
    n = 4
    options = {"episode_s": 0.1, "randomization": {"wind_max_m_s": 3.0, "turbulence": True}}
    venv = gymnasium.make_vec("qms/Reach-v0", num_envs=n, vectorization_mode="vector_entry_point",
                              **options)
    assert venv.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.SAME_STEP
    singles = [gymnasium.make("qms/Reach-v0", **options).unwrapped for _ in range(n)]
    obs, _ = venv.reset(seed=[10, 11, 12, 13])
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=10 + i)
        assert np.array_equal(obs[i], o)
    rng = np.random.default_rng(2)
    finals = 0
    for _ in range(25):
        actions = rng.uniform(-0.3, 0.3, (n, 6))
        obs, rewards, terminated, truncated, infos = venv.step(actions)
        for i, env in enumerate(singles):
            o, r, te, tr, _ = env.step(actions[i])
            assert r == rewards[i] and te == terminated[i] and tr == truncated[i]
            if te or tr:
                finals += 1
                assert infos["_final_obs"][i]
                assert np.array_equal(infos["final_obs"][i], o)
                o, _ = env.reset()
            assert np.array_equal(obs[i], o)
    assert finals == 2 * n  # 10-step episodes: two ends each in 25 steps


def test_bad_input_raises_naming_the_problem():
    env = gymnasium.make("qms/Reach-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"expected shape \(6,\)"):
        env.step(np.zeros(5))
    with pytest.raises(ValueError, match=r"action\[2\]: not a finite number"):
        env.step(np.array([0.0, 0.0, np.nan, 0.0, 0.0, 0.0]))
    with pytest.raises(ValueError, match="unknown option `wind`"):
        gymnasium.make("qms/Reach-v0", randomization={"wind": 1.0})
    with pytest.raises(ValueError, match=r"wind_max_m_s: must be in \[0, 30\]"):
        gymnasium.make("qms/Reach-v0", randomization={"wind_max_m_s": 50.0})
    with pytest.raises(ValueError, match="unknown level `fast`"):
        gymnasium.make("qms/Reach-v0", action="fast")
    venv = gymnasium.make_vec("qms/Reach-v0", num_envs=3, vectorization_mode="vector_entry_point")
    venv.reset(seed=1)
    bad = np.zeros((3, 6))
    bad[1, 4] = np.inf
    with pytest.raises(ValueError, match=r"environment 1: action\[4\]"):
        venv.step(bad)


def test_falling_terminates_with_the_crash_reward_and_a_reason():
    env = gymnasium.make("qms/Reach-v0", action="rotor_speeds").unwrapped
    env.reset(seed=0)
    for _ in range(100):
        _, reward, terminated, truncated, info = env.step(np.array([-1, -1, -1, -1, 0, 0.0]))
        if terminated:
            break
    assert terminated and not truncated
    assert reward == qms._qms.CRASH_REWARD
    assert "ground" in info["reason"]


def pd_policy(o):
    """A PD on the observation vector (the thrust-and-attitude level)."""
    ex, ey, ez = o[20], o[21], o[22]
    vx, vy, vz = o[8] - o[26], o[9] - o[27], o[10] - o[28]
    ux, uy = 0.3 * ex - 0.3 * vx, 0.3 * ey - 0.3 * vy
    weight = 1.197 * 9.81
    return np.array([
        (6.0 * ez - 4.0 * vz) / weight, -uy / 0.5, ux / 0.5, o[23] / 0.05,
        (2.0 * o[24] - 0.3 * (o[14] - o[30])) / 0.63, (1.0 * o[25] - 0.1 * (o[15] - o[31])) / 0.40,
    ])


def test_a_policy_flies_the_same_bits_in_the_env_and_as_a_controller():
    env = gymnasium.make("qms/Reach-v0").unwrapped
    obs, _ = env.reset(seed=4)
    for _ in range(300):
        obs, _, terminated, truncated, info = env.step(pd_policy(obs))
        assert not terminated
    t, q, _, _ = env.plant_state()
    assert info["ee_error_m"] < 0.05
    run = qms.run(env.scenario(), controller=qms.envs.PolicyController(pd_policy, episode_s=5.0))
    assert run.status == "completed", run.reason
    k = int(np.argmin(np.abs(run["time_s"] - t)))
    for i, name in enumerate(["x_m", "y_m", "z_m", "phi_rad", "theta_rad", "psi_rad"]):
        assert run[name][k] == q[i], name
