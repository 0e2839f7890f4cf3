//! Rotor parameter identification (the paper's section 4): a virtual test stand that steps one
//! rotor's speed on a 6-axis force/torque sensor, and the least-squares fit of `F = KF W^2` and
//! `M = KM W^2` (through the origin, and with an offset term) with standard errors, 95%
//! confidence intervals, R^2 and residuals. Measured data can be loaded from CSV
//! (`speed_rad_s,thrust_n,moment_nm`).
//!
//! The stand is a plain library API ([`TestStand::start`], [`TestStand::step`],
//! [`StandState`]) so a UI can step it and draw it while it runs.

use crate::csvio;
use crate::math;
use crate::params::Params;
use crate::random::{Rng, Stream};
use crate::rotors::MotorLag;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

/// The speed steps of an experiment.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SpeedSchedule {
    /// First speed, rad/s.
    pub from_rad_s: f64,
    /// Last speed (inclusive when the steps land on it), rad/s.
    pub to_rad_s: f64,
    /// Step between speeds, rad/s.
    pub step_rad_s: f64,
    /// Time at each speed, s.
    pub dwell_s: f64,
    /// Time discarded at the start of each dwell while the motor settles, s. A real stand
    /// waits for the reading to settle; here the default is 8 lag time constants (0.2 s for
    /// the 0.025 s slow-down constant), after which the transient is below 0.04%.
    pub settle_s: f64,
}

impl Default for SpeedSchedule {
    fn default() -> Self {
        Self {
            from_rad_s: 100.0,
            to_rad_s: 800.0,
            step_rad_s: 50.0,
            dwell_s: 2.0,
            settle_s: 0.2,
        }
    }
}

impl SpeedSchedule {
    /// The speeds, rad/s.
    pub fn speeds(&self) -> Vec<f64> {
        let n = ((self.to_rad_s - self.from_rad_s) / self.step_rad_s + 1e-9).floor() as usize + 1;
        (0..n)
            .map(|i| self.from_rad_s + i as f64 * self.step_rad_s)
            .collect()
    }

    /// What is wrong with the schedule for a rotor limited to `max_speed_rad_s`, if anything.
    pub fn check(&self, max_speed_rad_s: f64) -> Result<(), String> {
        let ok = |v: f64| v.is_finite();
        if !(ok(self.from_rad_s) && self.from_rad_s >= 0.0) {
            return Err(format!(
                "from: must be a finite speed >= 0 rad/s, got {}",
                self.from_rad_s
            ));
        }
        if !(ok(self.to_rad_s)
            && self.to_rad_s > self.from_rad_s
            && self.to_rad_s <= max_speed_rad_s)
        {
            return Err(format!(
                "to: must be above from ({} rad/s) and at most the rotor limit {} rad/s, got {}",
                self.from_rad_s, max_speed_rad_s, self.to_rad_s
            ));
        }
        if !(ok(self.step_rad_s) && self.step_rad_s > 0.0) {
            return Err(format!(
                "step: must be a finite number > 0 rad/s, got {}",
                self.step_rad_s
            ));
        }
        if self.speeds().len() < 3 {
            return Err("the schedule needs at least 3 speeds to fit and estimate an error".into());
        }
        if !(ok(self.dwell_s) && self.dwell_s > 0.0) {
            return Err(format!(
                "dwell: must be a finite number > 0 s, got {}",
                self.dwell_s
            ));
        }
        if !(ok(self.settle_s) && self.settle_s >= 0.0 && self.settle_s < self.dwell_s) {
            return Err(format!(
                "settle: must be in [0, dwell = {} s), got {}",
                self.dwell_s, self.settle_s
            ));
        }
        Ok(())
    }
}

/// The force/torque sensor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SensorModel {
    /// Standard deviation of the thrust noise, N.
    pub thrust_noise_sd_n: f64,
    /// Standard deviation of the moment noise, N m.
    pub moment_noise_sd_nm: f64,
    /// Constant thrust bias, N.
    pub thrust_bias_n: f64,
    /// Constant moment bias, N m.
    pub moment_bias_nm: f64,
    /// Samples per second, Hz.
    pub sample_rate_hz: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for SensorModel {
    fn default() -> Self {
        Self {
            thrust_noise_sd_n: 0.05,
            moment_noise_sd_nm: 0.002,
            thrust_bias_n: 0.0,
            moment_bias_nm: 0.0,
            sample_rate_hz: 1000.0,
            seed: 1,
        }
    }
}

impl SensorModel {
    /// What is wrong with the sensor settings, if anything.
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [
            ("thrust noise", self.thrust_noise_sd_n),
            ("moment noise", self.moment_noise_sd_nm),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name}: must be a finite number >= 0, got {v}"));
            }
        }
        for (name, v) in [
            ("thrust bias", self.thrust_bias_n),
            ("moment bias", self.moment_bias_nm),
        ] {
            if !v.is_finite() {
                return Err(format!("{name}: must be finite, got {v}"));
            }
        }
        if !(self.sample_rate_hz.is_finite()
            && self.sample_rate_hz > 0.0
            && self.sample_rate_hz <= 1e6)
        {
            return Err(format!(
                "sample rate: must be in (0, 1e6] Hz, got {}",
                self.sample_rate_hz
            ));
        }
        Ok(())
    }
}

/// One sensor sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RawSample {
    /// Time, s.
    pub time_s: f64,
    /// Commanded speed, rad/s.
    pub command_rad_s: f64,
    /// Actual rotor speed, rad/s.
    pub speed_rad_s: f64,
    /// Measured thrust, N.
    pub thrust_n: f64,
    /// Measured drag moment, N m.
    pub moment_nm: f64,
    /// Whether this sample is inside the settling time (discarded).
    pub transient: bool,
}

/// One speed step's averaged measurement: a data point of the fit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DataPoint {
    /// Speed, rad/s.
    pub speed_rad_s: f64,
    /// Mean thrust, N.
    pub thrust_n: f64,
    /// Mean moment, N m.
    pub moment_nm: f64,
}

/// The virtual test stand: one rotor with the plant's true coefficients (no state).
#[derive(Clone, Debug, PartialEq)]
pub struct TestStand {
    /// Rotor number, 1..4.
    pub rotor: usize,
    /// True KF, N s^2.
    pub kf: f64,
    /// True KM, N m s^2.
    pub km: f64,
    /// The motor lag, if on.
    pub lag: Option<MotorLag>,
    /// The rotor limit, rad/s.
    pub max_speed_rad_s: f64,
    /// The experiment.
    pub schedule: SpeedSchedule,
    /// The sensor.
    pub sensor: SensorModel,
}

/// The stand's evolving quantities.
#[derive(Clone, Debug)]
pub struct StandState {
    /// Time, s.
    pub time_s: f64,
    /// Actual rotor speed, rad/s.
    pub speed_rad_s: f64,
    /// Every sample so far.
    pub samples: Vec<RawSample>,
    /// Averaged points of the completed steps.
    pub points: Vec<DataPoint>,
    thrust_noise: Rng,
    moment_noise: Rng,
    step_index: usize,
    step_sum: (f64, f64, usize),
}

impl TestStand {
    /// Rotor `rotor` (1..4) of the plant parameters, with the motor lag forced on (a real
    /// motor lags: this is what the settling time is for) unless `with_lag` is false.
    pub fn new(
        params: &Params,
        rotor: usize,
        schedule: SpeedSchedule,
        sensor: SensorModel,
        with_lag: bool,
    ) -> Result<Self, String> {
        if !(1..=4).contains(&rotor) {
            return Err(format!("rotor: must be 1, 2, 3 or 4, got {rotor}"));
        }
        let r = &params.rotors;
        Self::of_rotor(
            rotor,
            (
                r.thrust_coefficients_n_s2[rotor - 1],
                r.drag_coefficients_n_m_s2[rotor - 1],
            ),
            r.max_speed_rad_s,
            with_lag.then_some(MotorLag {
                time_constant_up_s: r.time_constant_up_s,
                time_constant_down_s: r.time_constant_down_s,
            }),
            schedule,
            sensor,
        )
    }

    /// The stand of one rotor's true coefficients `(KF, KM)`, limit and lag, the experiment and
    /// the sensor checked.
    fn of_rotor(
        rotor: usize,
        (kf, km): (f64, f64),
        max_speed_rad_s: f64,
        lag: Option<MotorLag>,
        schedule: SpeedSchedule,
        sensor: SensorModel,
    ) -> Result<Self, String> {
        schedule.check(max_speed_rad_s)?;
        sensor.check()?;
        Ok(Self {
            rotor,
            kf,
            km,
            lag,
            max_speed_rad_s,
            schedule,
            sensor,
        })
    }

    /// Rotor `rotor` (1 to the rotor count) of any vehicle, as [`TestStand::new`] does for the
    /// paper's parameters.
    pub fn for_vehicle(
        vehicle: &crate::vehicle::Vehicle,
        rotor: usize,
        schedule: SpeedSchedule,
        sensor: SensorModel,
        with_lag: bool,
    ) -> Result<Self, String> {
        let n = vehicle.rotors.len();
        if !(1..=n).contains(&rotor) {
            return Err(format!(
                "rotor: must be 1 to {n} for vehicle \"{}\", got {rotor}",
                vehicle.name
            ));
        }
        let r = &vehicle.rotors[rotor - 1];
        Self::of_rotor(
            rotor,
            (r.thrust_coefficient_n_s2, r.moment_coefficient_n_m_s2),
            r.max_speed_rad_s,
            with_lag.then_some(MotorLag {
                time_constant_up_s: r.time_constant_up_s,
                time_constant_down_s: r.time_constant_down_s,
            }),
            schedule,
            sensor,
        )
    }

    /// The stand before the first sample: rotor at the first speed's command, at rest.
    pub fn start(&self) -> StandState {
        StandState {
            time_s: 0.0,
            speed_rad_s: 0.0,
            samples: Vec::new(),
            points: Vec::new(),
            thrust_noise: Rng::new(
                self.sensor.seed,
                Stream::TestStandThrust {
                    rotor: self.rotor as u8,
                },
            ),
            moment_noise: Rng::new(
                self.sensor.seed,
                Stream::TestStandMoment {
                    rotor: self.rotor as u8,
                },
            ),
            step_index: 0,
            step_sum: (0.0, 0.0, 0),
        }
    }

    /// Whether the experiment is over.
    pub fn finished(&self, s: &StandState) -> bool {
        s.step_index >= self.schedule.speeds().len()
    }

    /// Take one sensor sample (advance by one sample period). Returns false when finished.
    pub fn step(&self, s: &mut StandState) -> bool {
        let speeds = self.schedule.speeds();
        let Some(&command) = speeds.get(s.step_index) else {
            return false;
        };
        let dt = 1.0 / self.sensor.sample_rate_hz;
        let t_in_step = s.time_s - s.step_index as f64 * self.schedule.dwell_s;
        // The rotor speed over the sample period (exact first-order response).
        s.speed_rad_s = match &self.lag {
            Some(lag) => {
                let tau = if command >= s.speed_rad_s {
                    lag.time_constant_up_s
                } else {
                    lag.time_constant_down_s
                };
                command + (s.speed_rad_s - command) * math::exp(-dt / tau)
            }
            None => command,
        };
        s.time_s += dt;
        let w2 = s.speed_rad_s * s.speed_rad_s;
        let thrust = self.kf * w2
            + self.sensor.thrust_bias_n
            + self.sensor.thrust_noise_sd_n * s.thrust_noise.standard_normal();
        let moment = self.km * w2
            + self.sensor.moment_bias_nm
            + self.sensor.moment_noise_sd_nm * s.moment_noise.standard_normal();
        let transient = t_in_step < self.schedule.settle_s;
        s.samples.push(RawSample {
            time_s: s.time_s,
            command_rad_s: command,
            speed_rad_s: s.speed_rad_s,
            thrust_n: thrust,
            moment_nm: moment,
            transient,
        });
        if !transient {
            s.step_sum.0 += thrust;
            s.step_sum.1 += moment;
            s.step_sum.2 += 1;
        }
        if s.time_s >= (s.step_index + 1) as f64 * self.schedule.dwell_s - 0.5 * dt {
            let (f, m, n) = s.step_sum;
            let n = n.max(1) as f64;
            // The speed of a point is the commanded (settled) speed, as a tachometer reads it
            // once the step has settled.
            s.points.push(DataPoint {
                speed_rad_s: command,
                thrust_n: f / n,
                moment_nm: m / n,
            });
            s.step_index += 1;
            s.step_sum = (0.0, 0.0, 0);
        }
        true
    }

    /// Run the whole experiment.
    pub fn run(&self) -> StandState {
        let mut s = self.start();
        while self.step(&mut s) {}
        s
    }
}

/// Student's t quantile for a two-sided 95% interval with `dof` degrees of freedom
/// (`statrs`; at least 1 degree of freedom).
pub fn t_quantile_975(dof: usize) -> f64 {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    match StudentsT::new(0.0, 1.0, dof.max(1) as f64) {
        Ok(t) => t.inverse_cdf(0.975),
        Err(_) => f64::NAN,
    }
}

/// A least-squares fit of `y = k x` (or `y = k x + c`), `x = W^2`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fit {
    /// The coefficient k.
    pub coefficient: f64,
    /// Its standard error.
    pub standard_error: f64,
    /// Its 95% confidence interval.
    pub ci95: [f64; 2],
    /// The offset c (with-offset fit only).
    pub offset: Option<f64>,
    /// The offset's standard error.
    pub offset_standard_error: Option<f64>,
    /// R^2 (uncentred for the fit through the origin, centred with an offset).
    pub r2: f64,
    /// y - fit, per point.
    pub residuals: Vec<f64>,
}

/// Why a fit could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Too few points.
    #[error("a fit needs at least {needed} data points, got {got}")]
    TooFewPoints {
        /// Required.
        needed: usize,
        /// Given.
        got: usize,
    },
    /// All speeds equal (or zero).
    #[error("the speeds do not vary: the coefficient cannot be identified")]
    Degenerate,
}

/// `y = k x` by least squares: `k = sum(x y) / sum(x^2)`.
pub fn fit_through_origin(x: &[f64], y: &[f64]) -> Result<Fit, FitError> {
    let n = x.len();
    if n < 2 {
        return Err(FitError::TooFewPoints { needed: 2, got: n });
    }
    let sxx: f64 = x.iter().map(|v| v * v).sum();
    if !(sxx > 0.0) {
        return Err(FitError::Degenerate);
    }
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| a * b).sum();
    let k = sxy / sxx;
    let residuals: Vec<f64> = x.iter().zip(y).map(|(a, b)| b - k * a).collect();
    let ss_res: f64 = residuals.iter().map(|r| r * r).sum();
    let s2 = ss_res / (n - 1) as f64;
    let se = (s2 / sxx).sqrt();
    let t = t_quantile_975(n - 1);
    let syy: f64 = y.iter().map(|v| v * v).sum();
    Ok(Fit {
        coefficient: k,
        standard_error: se,
        ci95: [k - t * se, k + t * se],
        offset: None,
        offset_standard_error: None,
        r2: if syy > 0.0 { 1.0 - ss_res / syy } else { 1.0 },
        residuals,
    })
}

/// `y = k x + c` by least squares.
pub fn fit_with_offset(x: &[f64], y: &[f64]) -> Result<Fit, FitError> {
    let n = x.len();
    if n < 3 {
        return Err(FitError::TooFewPoints { needed: 3, got: n });
    }
    let nf = n as f64;
    let mx = x.iter().sum::<f64>() / nf;
    let my = y.iter().sum::<f64>() / nf;
    let sxx: f64 = x.iter().map(|v| (v - mx) * (v - mx)).sum();
    if !(sxx > 0.0) {
        return Err(FitError::Degenerate);
    }
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let k = sxy / sxx;
    let c = my - k * mx;
    let residuals: Vec<f64> = x.iter().zip(y).map(|(a, b)| b - (k * a + c)).collect();
    let ss_res: f64 = residuals.iter().map(|r| r * r).sum();
    let s2 = ss_res / (n - 2) as f64;
    let se = (s2 / sxx).sqrt();
    let se_c = (s2 * (1.0 / nf + mx * mx / sxx)).sqrt();
    let t = t_quantile_975(n - 2);
    let ss_tot: f64 = y.iter().map(|v| (v - my) * (v - my)).sum();
    Ok(Fit {
        coefficient: k,
        standard_error: se,
        ci95: [k - t * se, k + t * se],
        offset: Some(c),
        offset_standard_error: Some(se_c),
        r2: if ss_tot > 0.0 {
            1.0 - ss_res / ss_tot
        } else {
            1.0
        },
        residuals,
    })
}

/// Both coefficients of one rotor, fitted both ways.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RotorFit {
    /// `F = KF W^2`.
    pub thrust: Fit,
    /// `M = KM W^2`.
    pub moment: Fit,
    /// `F = KF W^2 + F0`.
    pub thrust_with_offset: Fit,
    /// `M = KM W^2 + M0`.
    pub moment_with_offset: Fit,
}

/// Fit a rotor's data points.
pub fn fit_rotor(points: &[DataPoint]) -> Result<RotorFit, FitError> {
    let x: Vec<f64> = points
        .iter()
        .map(|p| p.speed_rad_s * p.speed_rad_s)
        .collect();
    let f: Vec<f64> = points.iter().map(|p| p.thrust_n).collect();
    let m: Vec<f64> = points.iter().map(|p| p.moment_nm).collect();
    Ok(RotorFit {
        thrust: fit_through_origin(&x, &f)?,
        moment: fit_through_origin(&x, &m)?,
        thrust_with_offset: fit_with_offset(&x, &f)?,
        moment_with_offset: fit_with_offset(&x, &m)?,
    })
}

/// The CSV header of data points.
pub const CSV_HEADER: &str = "speed_rad_s,thrust_n,moment_nm";

/// The data columns.
pub const CSV_COLUMNS: [&str; 3] = ["speed_rad_s", "thrust_n", "moment_nm"];

/// Data points as CSV (round-trips through [`parse_csv`]).
pub fn points_to_csv(points: &[DataPoint]) -> String {
    let mut w = csvio::Writer::in_memory();
    let _ = w.row(CSV_COLUMNS);
    for p in points {
        let _ = w.number(p.speed_rad_s);
        let _ = w.number(p.thrust_n);
        let _ = w.number(p.moment_nm);
        let _ = w.end_row();
    }
    w.into_string()
}

/// Raw sensor samples as CSV.
pub fn samples_to_csv(samples: &[RawSample]) -> String {
    let mut w = csvio::Writer::in_memory();
    let _ = w.row([
        "time_s",
        "command_rad_s",
        "speed_rad_s",
        "thrust_n",
        "moment_nm",
        "transient",
    ]);
    for r in samples {
        for v in [
            r.time_s,
            r.command_rad_s,
            r.speed_rad_s,
            r.thrust_n,
            r.moment_nm,
        ] {
            let _ = w.number(v);
        }
        let _ = w.integer(i64::from(r.transient));
        let _ = w.end_row();
    }
    w.into_string()
}

/// Parse measured data: an optional header naming the columns `speed_rad_s`, `thrust_n`,
/// `moment_nm` (in any order; other columns are ignored), then one row per point. Accepts
/// what spreadsheets export (see [`csvio`]: byte-order mark, quotes, CRLF, `;` with decimal
/// commas, comment lines). Errors name the line and the column; non-finite values, negative
/// speeds and files without data are refused. `file` labels errors.
pub fn parse_csv(bytes: &[u8], file: &str) -> Result<Vec<DataPoint>, String> {
    let table = csvio::read_table(bytes, file, csvio::first_cell_is_text)?;
    let rows = table.numeric_columns(&CSV_COLUMNS)?;
    let at = table.column_indices(&CSV_COLUMNS)?;
    let mut points = Vec::with_capacity(rows.len());
    for (line, v) in rows {
        if v[0] < 0.0 {
            return Err(format!(
                "{file}:{line}: column {} (speed_rad_s): a speed must be >= 0 rad/s, got {}",
                at[0] + 1,
                v[0]
            ));
        }
        points.push(DataPoint {
            speed_rad_s: v[0],
            thrust_n: v[1],
            moment_nm: v[2],
        });
    }
    if points.is_empty() {
        return Err(format!(
            "{file}: no data rows (expected `{CSV_HEADER}` rows)"
        ));
    }
    Ok(points)
}

/// Read measured data from a CSV file.
pub fn load_csv(path: &Path) -> Result<Vec<DataPoint>, String> {
    let bytes = std::fs::read(path)
        .map_err(|e| format!("{}: cannot read the file: {e}", path.display()))?;
    parse_csv(&bytes, &path.display().to_string())
}

/// One rotor's identified coefficients, as `qms identify --json` prints them.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct RotorReport {
    /// Rotor number, 1..4.
    pub rotor: usize,
    /// Estimated KF (fit through the origin), N s^2.
    pub kf: f64,
    /// Its standard error.
    pub kf_se: f64,
    /// Its 95% confidence interval.
    pub kf_ci95: [f64; 2],
    /// Estimated KM, N m s^2.
    pub km: f64,
    /// Its standard error.
    pub km_se: f64,
    /// Its 95% confidence interval.
    pub km_ci95: [f64; 2],
    /// R^2 of the thrust fit.
    pub r2_thrust: f64,
    /// R^2 of the moment fit.
    pub r2_moment: f64,
    /// The true KF, where known (the virtual stand).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kf_true: Option<f64>,
    /// The true KM, where known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub km_true: Option<f64>,
    /// KF and thrust offset of the fit with an offset term.
    #[serde(default)]
    pub kf_with_offset: Option<[f64; 2]>,
    /// KM and moment offset of the fit with an offset term.
    #[serde(default)]
    pub km_with_offset: Option<[f64; 2]>,
    /// Number of data points.
    #[serde(default)]
    pub points: usize,
}

/// The report of an identification: one entry per rotor.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct IdentifyReport {
    /// Per rotor.
    pub rotors: Vec<RotorReport>,
}

impl RotorReport {
    /// The report of a rotor's fit.
    pub fn new(rotor: usize, fit: &RotorFit, truth: Option<(f64, f64)>, points: usize) -> Self {
        Self {
            rotor,
            kf: fit.thrust.coefficient,
            kf_se: fit.thrust.standard_error,
            kf_ci95: fit.thrust.ci95,
            km: fit.moment.coefficient,
            km_se: fit.moment.standard_error,
            km_ci95: fit.moment.ci95,
            r2_thrust: fit.thrust.r2,
            r2_moment: fit.moment.r2,
            kf_true: truth.map(|t| t.0),
            km_true: truth.map(|t| t.1),
            kf_with_offset: Some([
                fit.thrust_with_offset.coefficient,
                fit.thrust_with_offset.offset.unwrap_or(0.0),
            ]),
            km_with_offset: Some([
                fit.moment_with_offset.coefficient,
                fit.moment_with_offset.offset.unwrap_or(0.0),
            ]),
            points,
        }
    }
}

impl IdentifyReport {
    /// The identified coefficients of all four rotors, for the controller's mixer: an error
    /// names what is missing or wrong.
    pub fn mixer_coefficients(&self) -> Result<([f64; 4], [f64; 4]), String> {
        let mut kf = [f64::NAN; 4];
        let mut km = [f64::NAN; 4];
        for r in &self.rotors {
            if !(1..=4).contains(&r.rotor) {
                return Err(format!("rotor {}: rotor numbers are 1 to 4", r.rotor));
            }
            if !(r.kf.is_finite() && r.kf > 0.0 && r.km.is_finite() && r.km > 0.0) {
                return Err(format!(
                    "rotor {}: kf and km must be finite and > 0, got {} and {}",
                    r.rotor, r.kf, r.km
                ));
            }
            kf[r.rotor - 1] = r.kf;
            km[r.rotor - 1] = r.km;
        }
        if let Some(missing) = (0..4).find(|&i| kf[i].is_nan()) {
            return Err(format!(
                "rotor {} is missing: the mixer needs all four rotors",
                missing + 1
            ));
        }
        Ok((kf, km))
    }

    /// A table for people.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "| rotor | coefficient | true | estimated | std. error | 95% CI | R^2 |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for r in &self.rotors {
            let t = |v: Option<f64>| v.map_or("-".to_owned(), |x| format!("{x:.4e}"));
            let _ = writeln!(
                s,
                "| {} | KF (N s^2) | {} | {:.4e} | {:.2e} | [{:.4e}, {:.4e}] | {:.6} |",
                r.rotor,
                t(r.kf_true),
                r.kf,
                r.kf_se,
                r.kf_ci95[0],
                r.kf_ci95[1],
                r.r2_thrust
            );
            let _ = writeln!(
                s,
                "| {} | KM (N m s^2) | {} | {:.4e} | {:.2e} | [{:.4e}, {:.4e}] | {:.6} |",
                r.rotor,
                t(r.km_true),
                r.km,
                r.km_se,
                r.km_ci95[0],
                r.km_ci95[1],
                r.r2_moment
            );
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_match_tables() {
        for (dof, want) in [
            (1, 12.706),
            (2, 4.303),
            (5, 2.571),
            (10, 2.228),
            (14, 2.145),
            (30, 2.042),
            (1000, 1.962),
        ] {
            assert!(
                (t_quantile_975(dof) - want).abs() < 1e-3,
                "dof {dof}: {}",
                t_quantile_975(dof)
            );
        }
    }
}
