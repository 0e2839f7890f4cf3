//! What an environment is: its task, the level its actions command at, the episode's length
//! and the domain randomization, each checked with a message naming the option and its range.

/// The task.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Task {
    /// Bring the gripper to a random reachable pose and hold it.
    Reach,
    /// The scenario's pick and place with a random payload mass.
    PickPlace,
}

impl Task {
    /// Its name (`reach`, `pick_place`).
    pub fn name(self) -> &'static str {
        match self {
            Task::Reach => "reach",
            Task::PickPlace => "pick_place",
        }
    }

    /// From its name.
    pub fn parse(name: &str) -> Result<Task, String> {
        match name {
            "reach" => Ok(Task::Reach),
            "pick_place" => Ok(Task::PickPlace),
            other => Err(format!(
                "task: unknown task `{other}` (allowed: reach, pick_place)"
            )),
        }
    }
}

/// What the first four action values command (the last two are always the joint torques).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActionLevel {
    /// Rotor speeds: `a` in [-1, 1] is `(a + 1) / 2` of the rotors' top speed.
    RotorSpeeds,
    /// Collective thrust `m g (1 + a0)` (0 hovers the nominal vehicle) and body moments
    /// `a1..a3` times [`MOMENT_SCALE_NM`], through the mixer.
    ThrustMoments,
    /// Collective thrust as above, and roll and pitch `a1, a2` times the cascade's tilt limit,
    /// yaw the measured heading plus `a3` times 0.05 rad, through the built-in attitude loop
    /// and the mixer.
    ThrustAttitude,
}

/// The body moments an action of 1 commands at [`ActionLevel::ThrustMoments`], N m (roll,
/// pitch, yaw).
pub const MOMENT_SCALE_NM: [f64; 3] = [0.5, 0.5, 0.1];

impl ActionLevel {
    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            ActionLevel::RotorSpeeds => "rotor_speeds",
            ActionLevel::ThrustMoments => "thrust_moments",
            ActionLevel::ThrustAttitude => "thrust_attitude",
        }
    }

    /// From its name.
    pub fn parse(name: &str) -> Result<ActionLevel, String> {
        match name {
            "rotor_speeds" => Ok(ActionLevel::RotorSpeeds),
            "thrust_moments" => Ok(ActionLevel::ThrustMoments),
            "thrust_attitude" => Ok(ActionLevel::ThrustAttitude),
            other => Err(format!(
                "action: unknown level `{other}` (allowed: rotor_speeds, thrust_moments, thrust_attitude)"
            )),
        }
    }
}

/// Domain randomization: each episode draws its world from these ranges (all zero or one:
/// the calm, exact world).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Randomization {
    /// The mean wind's speed is drawn from [0, this], m/s (0 to 30), its heading uniformly.
    pub wind_max_m_s: f64,
    /// Dryden turbulence of the drawn wind's intensity (W20 = the wind speed).
    pub turbulence: bool,
    /// The sensor noise is the motion-capture preset times a scale drawn from [0, this]
    /// (0 to 100).
    pub noise_scale_max: f64,
    /// The measurement delay is drawn from [0, this] ms, in whole ms (0 to 1000).
    pub delay_ms_max: f64,
    /// The chance that one rotor (drawn) loses effectiveness at a drawn time (0 to 1).
    pub fault_probability: f64,
    /// The faulty rotor's effectiveness is drawn from [this, 1] (0 to 1).
    pub fault_min_effectiveness: f64,
    /// The plant's masses over the nominal ones, drawn from this range (0.25 to 4).
    pub mass_scale: [f64; 2],
    /// The plant's body inertia over the nominal one, drawn from this range (0.25 to 4).
    pub inertia_scale: [f64; 2],
    /// The payload's mass, kg, drawn from this range ([`Task::PickPlace`]; 0.01 to 2).
    pub payload_kg: [f64; 2],
}

impl Default for Randomization {
    fn default() -> Self {
        Self {
            wind_max_m_s: 0.0,
            turbulence: false,
            noise_scale_max: 0.0,
            delay_ms_max: 0.0,
            fault_probability: 0.0,
            fault_min_effectiveness: 1.0,
            mass_scale: [1.0, 1.0],
            inertia_scale: [1.0, 1.0],
            payload_kg: [0.05, 0.3],
        }
    }
}

fn check_in(name: &str, value: f64, lo: f64, hi: f64) -> Result<(), String> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(format!("{name}: must be in [{lo}, {hi}], got {value}"))
    }
}

fn check_range(name: &str, range: [f64; 2], lo: f64, hi: f64) -> Result<(), String> {
    check_in(&format!("{name}[0]"), range[0], lo, hi)?;
    check_in(&format!("{name}[1]"), range[1], lo, hi)?;
    if range[0] > range[1] {
        return Err(format!(
            "{name}: the low end {} is above the high end {}",
            range[0], range[1]
        ));
    }
    Ok(())
}

impl Randomization {
    /// Check every range, naming the first that is out of bounds.
    pub fn check(&self) -> Result<(), String> {
        check_in("wind_max_m_s", self.wind_max_m_s, 0.0, 30.0)?;
        check_in("noise_scale_max", self.noise_scale_max, 0.0, 100.0)?;
        check_in("delay_ms_max", self.delay_ms_max, 0.0, 1000.0)?;
        check_in("fault_probability", self.fault_probability, 0.0, 1.0)?;
        check_in(
            "fault_min_effectiveness",
            self.fault_min_effectiveness,
            0.0,
            1.0,
        )?;
        check_range("mass_scale", self.mass_scale, 0.25, 4.0)?;
        check_range("inertia_scale", self.inertia_scale, 0.25, 4.0)?;
        check_range("payload_kg", self.payload_kg, 0.01, 2.0)
    }

    /// Whether any disturbance is randomized (the world then has a `[disturbances]` section).
    pub fn any(&self) -> bool {
        self.wind_max_m_s > 0.0
            || self.noise_scale_max > 0.0
            || self.delay_ms_max > 0.0
            || self.fault_probability > 0.0
            || self.mass_scale != [1.0, 1.0]
            || self.inertia_scale != [1.0, 1.0]
    }
}

/// An environment's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvConfig {
    /// The task.
    pub task: Task,
    /// The action level.
    pub action: ActionLevel,
    /// The episode's length, s (truncation): `None` is the task's (Reach 5 s, PickPlace the
    /// scenario's length).
    pub episode_s: Option<f64>,
    /// Domain randomization.
    pub randomization: Randomization,
}

impl EnvConfig {
    /// The task's defaults: thrust and attitude actions, no randomization.
    pub fn new(task: Task) -> Self {
        Self {
            task,
            action: ActionLevel::ThrustAttitude,
            episode_s: None,
            randomization: Randomization::default(),
        }
    }

    /// Check the settings.
    pub fn check(&self) -> Result<(), String> {
        if let Some(s) = self.episode_s {
            check_in("episode_s", s, 0.01, 1000.0)?;
        }
        self.randomization.check()
    }
}
