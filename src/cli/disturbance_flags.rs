//! The disturbance flags of `qms run` (one clap group): each an edit of the scenario file's
//! `[disturbances]` section through its setters, the same ones a sweep's axes use; the file is
//! checked once, after them.

use crate::disturbance::{DisturbancesFile, Gust, Push, PushPoint};

/// Wind, turbulence, gusts, pushes, faults, noise, delay and model uncertainty from the
/// command line.
#[derive(clap::Args, Debug, Default)]
pub(super) struct DisturbanceFlags {
    /// Mean wind in the world frame, m/s, as X,Y,Z (for example `--wind 3,0,0`: towards +X);
    /// overrides the scenario's `[disturbances.wind] mean_m_s`. Turns drag on.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    wind: Option<String>,
    /// Dryden turbulence level (MIL-F-8785C low altitude): none, light, moderate, severe.
    #[arg(long, value_name = "LEVEL")]
    turbulence: Option<String>,
    /// Seed of the turbulence.
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// A 1-cosine gust, START:DURATION:VX,VY,VZ (s, s, peak m/s in the world frame; for example
    /// `--gust 30:2:0,4,0`). Repeatable; added to the scenario's gusts.
    #[arg(long, value_name = "T:D:VX,VY,VZ", allow_hyphen_values = true)]
    gust: Vec<String>,
    /// A push at the body origin, START:DURATION:FX,FY,FZ (s, s, N in the world frame; for
    /// example `--push 50:0.2:5,0,0`). Repeatable; added to the scenario's pushes.
    #[arg(long, value_name = "T:D:FX,FY,FZ", allow_hyphen_values = true)]
    push: Vec<String>,
    /// A push at the end effector (the gripper's point), START:DURATION:FX,FY,FZ as for
    /// `--push`. Repeatable.
    #[arg(long, value_name = "T:D:FX,FY,FZ", allow_hyphen_values = true)]
    push_ee: Vec<String>,
    /// A rotor fault, ROTOR:EFFECTIVENESS@START (rotor 1-4, the fraction of thrust and drag
    /// moment left in [0, 1], from START s; for example `--fault 2:0.8@40`, or `--fault 3:0@20`
    /// for a total failure). Repeatable; added to the scenario's faults.
    #[arg(long, value_name = "R:E@T")]
    fault: Vec<String>,
    /// Sensor noise on what the controller sees: a preset (`none`, `mocap`: RotorPy's motion
    /// capture, 3.5 mm and 0.2 deg at 100 Hz) optionally scaled, `mocap*2`.
    #[arg(long, value_name = "PRESET[*SCALE]")]
    noise: Option<String>,
    /// Seed of the sensor noise.
    #[arg(long, value_name = "N")]
    noise_seed: Option<u64>,
    /// Measurement delay, ms (a whole number of plant steps).
    #[arg(long, value_name = "MS")]
    delay_ms: Option<f64>,
    /// The payload mass the controller assumes while carrying (adds its weight to the Z
    /// feed-forward), kg.
    #[arg(long, value_name = "KG")]
    controller_payload_kg: Option<f64>,
    /// The plant's true masses over the nominal ones the controller uses.
    #[arg(long, value_name = "K")]
    mass_scale: Option<f64>,
    /// The plant's true body inertia over the nominal one.
    #[arg(long, value_name = "K")]
    inertia_scale: Option<f64>,
}

impl DisturbanceFlags {
    /// The flags given, by name (a replayed link takes none of them).
    pub(super) fn given(&self) -> Vec<&'static str> {
        [
            ("--wind", self.wind.is_some()),
            ("--turbulence", self.turbulence.is_some()),
            ("--seed", self.seed.is_some()),
            ("--gust", !self.gust.is_empty()),
            ("--push", !self.push.is_empty()),
            ("--push-ee", !self.push_ee.is_empty()),
            ("--fault", !self.fault.is_empty()),
            ("--noise", self.noise.is_some()),
            ("--noise-seed", self.noise_seed.is_some()),
            ("--delay-ms", self.delay_ms.is_some()),
            (
                "--controller-payload-kg",
                self.controller_payload_kg.is_some(),
            ),
            ("--mass-scale", self.mass_scale.is_some()),
            ("--inertia-scale", self.inertia_scale.is_some()),
        ]
        .into_iter()
        .filter_map(|(flag, given)| given.then_some(flag))
        .collect()
    }

    /// Write the flags into a `[disturbances]` section (nothing is checked here).
    pub(super) fn apply(&self, d: &mut DisturbancesFile) -> Result<(), String> {
        if let Some(text) = &self.wind {
            d.set_mean_wind(parse_vec3("wind", text)?);
        }
        if let Some(level) = &self.turbulence {
            d.set_turbulence_level(level);
        }
        if let Some(seed) = self.seed {
            d.set_wind_seed(seed);
        }
        for g in &self.gust {
            let (start_s, duration_s, peak_m_s) = parse_timed_vec3("gust", g)?;
            d.add_gust(Gust {
                start_s,
                duration_s,
                peak_m_s,
            });
        }
        for (flag, texts, at) in [
            ("push", &self.push, PushPoint::Body),
            ("push-ee", &self.push_ee, PushPoint::EndEffector),
        ] {
            for p in texts {
                let (start_s, duration_s, force_n) = parse_timed_vec3(flag, p)?;
                d.add_push(Push {
                    start_s,
                    duration_s,
                    force_n,
                    moment_nm: [0.0; 3],
                    at,
                });
            }
        }
        for f in &self.fault {
            d.add_fault(parse_fault(f)?);
        }
        if let Some(text) = &self.noise {
            let (preset, scale) = parse_noise(text)?;
            d.set_noise(&preset, scale);
        }
        if let Some(seed) = self.noise_seed {
            d.set_noise_seed(seed);
        }
        if let Some(ms) = self.delay_ms {
            d.set_delay_ms(ms);
        }
        if let Some(kg) = self.controller_payload_kg {
            d.set_controller_payload_kg(kg);
        }
        if let Some(k) = self.mass_scale {
            d.set_mass_scale(k);
        }
        if let Some(k) = self.inertia_scale {
            d.set_inertia_scale(k);
        }
        Ok(())
    }
}

/// `ROTOR:EFFECTIVENESS@START`.
fn parse_fault(text: &str) -> Result<crate::disturbance::RotorFault, String> {
    let bad = || {
        format!("--fault: expected ROTOR:EFFECTIVENESS@START (for example 2:0.8@40), got `{text}`")
    };
    let (rotor, rest) = text.split_once(':').ok_or_else(bad)?;
    let (e, t) = rest.split_once('@').ok_or_else(bad)?;
    Ok(crate::disturbance::RotorFault {
        rotor: rotor.trim().parse().map_err(|_| bad())?,
        effectiveness: e.trim().parse().map_err(|_| bad())?,
        start_s: t.trim().parse().map_err(|_| bad())?,
    })
}

/// `PRESET` or `PRESET*SCALE`.
fn parse_noise(text: &str) -> Result<(String, Option<f64>), String> {
    match text.split_once('*') {
        None => Ok((text.trim().to_owned(), None)),
        Some((p, k)) => {
            let k: f64 = k.trim().parse().map_err(|_| {
                format!(
                    "--noise: expected PRESET or PRESET*SCALE (for example mocap*2), got `{text}`"
                )
            })?;
            Ok((p.trim().to_owned(), Some(k)))
        }
    }
}

/// Three comma-separated numbers.
fn parse_vec3(flag: &str, text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let values: Vec<f64> = parts.iter().filter_map(|p| p.parse().ok()).collect();
    if parts.len() != 3 || values.len() != 3 || values.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "--{flag}: expected three finite numbers X,Y,Z, got `{text}`"
        ));
    }
    Ok([values[0], values[1], values[2]])
}

/// `START:DURATION:X,Y,Z`.
fn parse_timed_vec3(flag: &str, text: &str) -> Result<(f64, f64, [f64; 3]), String> {
    let mut it = text.splitn(3, ':');
    let (Some(a), Some(b), Some(c)) = (it.next(), it.next(), it.next()) else {
        return Err(format!(
            "--{flag}: expected START:DURATION:X,Y,Z, got `{text}`"
        ));
    };
    let num = |s: &str, what: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("--{flag}: {what} must be a number of seconds, got `{s}`"))
    };
    Ok((num(a, "START")?, num(b, "DURATION")?, parse_vec3(flag, c)?))
}
