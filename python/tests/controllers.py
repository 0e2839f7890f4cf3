"""Controllers written in Python for the tests."""

import numpy as np


class HoverPD:
    """A PD at the thrust-and-attitude level: position PD into a desired tilt, the weight fed
    forward, the joints by PD with the plan's accelerations ignored."""

    name = "hover-pd"
    period_s = 0.01

    def __init__(self, kp=4.0, kd=3.0):
        self.kp, self.kd = kp, kd
        self.calls = 0

    def reset(self):
        self.calls = 0

    def update(self, t, obs):
        self.calls += 1
        q, dq, sp = obs["q"], obs["dq"], obs["setpoint"]
        g, m = obs["gravity_m_s2"], obs["nominal_mass_kg"]
        a = self.kp * (sp["x"] - q[:3]) + self.kd * (sp["x_dot"] - dq[:3]) + sp["x_ddot"]
        psi = q[5]
        c, s = np.cos(psi), np.sin(psi)
        theta_d = np.clip((a[0] * c + a[1] * s) / g, -0.3, 0.3)
        phi_d = np.clip((a[0] * s - a[1] * c) / g, -0.3, 0.3)
        thrust = m * (g + a[2]) / (np.cos(q[3]) * np.cos(q[4]))
        tm = 1.5 * (sp["joints"] - q[6:]) + 0.2 * (sp["joints_dot"] - dq[6:])
        return {
            "thrust_n": thrust,
            "attitude_rad": [phi_d, theta_d, sp["yaw"]],
            "joint_torques_nm": tm,
        }


class Raises:
    name = "raises"
    period_s = 0.01

    def update(self, t, obs):
        if t > 0.5:
            raise RuntimeError("the sensor went away")
        return {"rotor_speeds_rad_s": [400.0] * 4}


class WrongShape:
    name = "wrong-shape"
    period_s = 0.01

    def update(self, t, obs):
        return {"thrust_n": 10.0, "moments_nm": [0.0, 0.0]}


class ReturnsNaN:
    name = "returns-nan"
    period_s = 0.01

    def update(self, t, obs):
        return {"rotor_speeds_rad_s": [float("nan"), 0.0, 0.0, 0.0]}
