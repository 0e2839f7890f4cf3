"""Train a Reach policy with Stable-Baselines3's PPO on the vectorized environment, plot its
learning curve, then fly the trained policy in `qms.run` as a Python controller.

    pip install "./python[sb3]" matplotlib
    python3 python/examples/train_reach_ppo.py --steps 2000000 --out reach-ppo

Writes OUT/learning_curve.png, OUT/policy.zip, OUT/normalization.pkl and OUT/result.json (the training time, the
return reached, and the flown policy's end-effector errors next to a hand-tuned PD's).
"""

import argparse
import json
import os
import time

import numpy as np

import qms
import qms.envs
import qms.sb3


def pd_policy(o):
    ex, ey, ez = o[20], o[21], o[22]
    vx, vy, vz = o[8] - o[26], o[9] - o[27], o[10] - o[28]
    ux, uy = 0.3 * ex - 0.3 * vx, 0.3 * ey - 0.3 * vy
    return np.array([
        (6.0 * ez - 4.0 * vz) / (1.197 * 9.81), -uy / 0.5, ux / 0.5, o[23] / 0.05,
        (2.0 * o[24] - 0.3 * (o[14] - o[30])) / 0.63, (1.0 * o[25] - 0.1 * (o[15] - o[31])) / 0.40,
    ])


def ee_error(run):
    return np.sqrt(sum((run[f"ee_{a}_desired_m"] - run[f"ee_{a}_m"]) ** 2 for a in "xyz"))


def main():
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    p = argparse.ArgumentParser()
    p.add_argument("--steps", type=int, default=2_000_000)
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="reach-ppo")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)

    venv = VecMonitor(qms.sb3.make_vec_env("qms/Reach-v0", num_envs=args.envs, seed=args.seed))
    # Observations and rewards normalized online; a small initial exploration noise (random
    # actions of +-1 throw the vehicle to the ground at once).
    venv = VecNormalize(venv, norm_obs=True, norm_reward=True, gamma=0.99)
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=1024, n_epochs=5, gamma=0.99,
                learning_rate=3e-4, seed=args.seed, device="cpu", verbose=0,
                policy_kwargs={"log_std_init": -2.3, "net_arch": [128, 128]})
    curve = []

    from stable_baselines3.common.callbacks import BaseCallback

    class Curve(BaseCallback):
        def _on_step(self):
            for info in self.locals["infos"]:
                if "episode" in info:
                    curve.append((self.num_timesteps, info["episode"]["r"]))
            return True

    t0 = time.time()
    model.learn(args.steps, callback=Curve())
    train_s = time.time() - t0
    model.save(os.path.join(args.out, "policy.zip"))
    venv.save(os.path.join(args.out, "normalization.pkl"))
    venv.training = False

    steps, returns = np.array(curve).T
    window = max(1, len(returns) // 50)
    smooth = np.convolve(returns, np.ones(window) / window, mode="valid")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(steps, returns, ".", ms=1, alpha=0.3, color="tab:blue")
    ax.plot(steps[window - 1:], smooth, color="tab:blue", label=f"PPO, {args.envs} envs")
    ax.axhline(500, color="grey", ls=":", label="the best return (500 steps of reward 1)")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return")
    ax.set_title(f"qms/Reach-v0, PPO: {args.steps:,} steps in {train_s / 60:.1f} min")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "learning_curve.png"), dpi=120)

    # The trained policy flown as a controller on fresh episodes, beside the PD.
    env = qms.envs.ReachEnv()
    flown = {"ppo": [], "pd": []}
    for seed in range(1000, 1010):
        env.reset(seed=seed)
        scenario = env.scenario()
        ppo = lambda o: model.predict(venv.normalize_obs(o), deterministic=True)[0]  # noqa: E731
        for name, policy in [("ppo", ppo),
                             ("pd", pd_policy)]:
            run = qms.run(scenario, controller=qms.envs.PolicyController(policy, name=name))
            held = run["time_s"] > 3.0
            flown[name].append({"status": run.status,
                                "hold_ee_error_mean_m": float(np.mean(ee_error(run)[held]))
                                if run.status == "completed" else None})
    result = {
        "steps": args.steps, "envs": args.envs, "train_s": train_s,
        "final_return_mean": float(np.mean(returns[-max(1, len(returns) // 10):])),
        "flown": flown,
    }
    with open(os.path.join(args.out, "result.json"), "w") as f:
        json.dump(result, f, indent=2)
    print(json.dumps({k: v for k, v in result.items() if k != "flown"}, indent=2))
    for name, runs in flown.items():
        ok = [r["hold_ee_error_mean_m"] for r in runs if r["status"] == "completed"]
        print(f"{name}: {len(ok)}/10 episodes completed, mean hold error "
              f"{1000 * np.mean(ok) if ok else float('nan'):.1f} mm")


if __name__ == "__main__":
    main()
