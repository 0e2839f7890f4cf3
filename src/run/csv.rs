//! A run as CSV: one row per recorded sample, written as the run goes through
//! [`crate::csvio::Writer`] (numbers in shortest round-trip form: the same run gives the same
//! bytes, on every platform).

use super::{Recorder, RunRecord, Sample};
use crate::csvio;
use crate::simulation::EventRecord;
use std::io::Write;

/// The columns a run with disturbances adds: the wind at the vehicle and the pushes' total
/// force, {E}; each rotor's effectiveness; the `q` the controller saw (noisy, delayed).
pub const AIR_COLUMNS: [&str; 18] = [
    "wind_x_m_s",
    "wind_y_m_s",
    "wind_z_m_s",
    "push_x_n",
    "push_y_n",
    "push_z_n",
    "rotor1_effectiveness",
    "rotor2_effectiveness",
    "rotor3_effectiveness",
    "rotor4_effectiveness",
    "x_measured_m",
    "y_measured_m",
    "z_measured_m",
    "phi_measured_rad",
    "theta_measured_rad",
    "psi_measured_rad",
    "theta1_measured_rad",
    "theta2_measured_rad",
];

/// The CSV column names of a run, with the [`AIR_COLUMNS`] when `air`.
pub fn columns(air: bool) -> Vec<String> {
    let mut cols = csv_columns();
    if air {
        cols.extend(AIR_COLUMNS.iter().map(|c| (*c).to_owned()));
    }
    cols
}

/// The CSV column names of a run without disturbances.
pub fn csv_columns() -> Vec<String> {
    let mut cols: Vec<String> = vec!["time_s".into()];
    let units = ["m", "m", "m", "rad", "rad", "rad", "rad", "rad"];
    for (c, u) in crate::control::CHANNELS.iter().zip(units) {
        cols.push(format!("{}_desired_{u}", c.to_lowercase()));
        cols.push(format!("{}_{u}", c.to_lowercase()));
    }
    for (n, u) in [
        ("ee_x", "m"),
        ("ee_y", "m"),
        ("ee_z", "m"),
        ("gripper_roll", "rad"),
        ("gripper_pitch", "rad"),
        ("gripper_yaw", "rad"),
    ] {
        cols.push(format!("{n}_desired_{u}"));
        cols.push(format!("{n}_{u}"));
    }
    for i in 1..=4 {
        cols.push(format!("rotor{i}_speed_rad_s"));
    }
    cols.push("thrust_n".into());
    for n in ["tau_a1_nm", "tau_a2_nm", "tau_a3_nm", "tm1_nm", "tm2_nm"] {
        cols.push(n.into());
    }
    cols.push("payload_kg".into());
    for n in ["sat_rotors", "sat_joint1", "sat_joint2", "sat_tilt"] {
        cols.push(n.into());
    }
    for c in crate::control::CHANNELS {
        cols.push(format!("compensation_{}", c.to_lowercase()));
    }
    cols
}

/// The CSV header line (without the line end).
pub fn csv_header() -> String {
    csv_columns().join(",")
}

/// One value of a row: a number, or a flag (written 0 or 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell {
    /// A number.
    Number(f64),
    /// A flag.
    Flag(bool),
}

/// Hand each value of a sample's row to `f`, in the order of [`csv_columns`] (and then of
/// [`AIR_COLUMNS`] when `air`): the CSV's rows and the Python package's columns.
pub fn for_each_cell<E>(
    s: &Sample,
    air: bool,
    mut f: impl FnMut(Cell) -> Result<(), E>,
) -> Result<(), E> {
    let mut number = |x: f64| f(Cell::Number(x));
    number(s.time_s)?;
    for c in 0..8 {
        number(s.q_desired[c])?;
        number(s.q[c])?;
    }
    for c in 0..6 {
        number(s.ee_desired[c])?;
        number(s.ee[c])?;
    }
    for v in s.rotor_speeds_rad_s {
        number(v)?;
    }
    number(s.thrust_n)?;
    for v in s.moments_nm.into_iter().chain(s.joint_torques_nm) {
        number(v)?;
    }
    number(s.payload_kg)?;
    for b in s.saturated {
        f(Cell::Flag(b))?;
    }
    let mut number = |x: f64| f(Cell::Number(x));
    for v in s.compensation {
        number(v)?;
    }
    if air {
        for v in s.wind_m_s.into_iter().chain(s.push_force_n) {
            number(v)?;
        }
        for v in s.rotor_effectiveness.into_iter().chain(s.q_measured) {
            number(v)?;
        }
    }
    Ok(())
}

/// Writes each sample as a CSV row as it comes. The first write error is kept (and the rest of
/// the run written nowhere); [`CsvRecorder::finish`] returns it.
#[derive(Debug)]
pub struct CsvRecorder<W: Write> {
    out: csvio::Writer<W>,
    error: Option<std::io::Error>,
    rows: u64,
    air: bool,
}

impl<W: Write> CsvRecorder<W> {
    /// A recorder writing the header now (the columns of an undisturbed run).
    pub fn new(sink: W) -> Self {
        Self::with_air_columns(sink, false)
    }

    /// A recorder for runs of `scenario`: with the [`AIR_COLUMNS`] when it has disturbances.
    pub fn for_scenario(sink: W, scenario: &crate::scenario::Scenario) -> Self {
        Self::with_air_columns(sink, scenario.disturbances.is_some())
    }

    /// A recorder that also writes the [`AIR_COLUMNS`] when `air` (a run with disturbances).
    pub fn with_air_columns(sink: W, air: bool) -> Self {
        let mut out = csvio::Writer::new(sink);
        let error = out.row(columns(air)).err();
        Self {
            out,
            error,
            rows: 0,
            air,
        }
    }

    /// Data rows written.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    fn write_row(&mut self, s: &Sample) -> std::io::Result<()> {
        let w = &mut self.out;
        for_each_cell(s, self.air, |cell| match cell {
            Cell::Number(x) => w.number(x),
            Cell::Flag(b) => w.integer(i64::from(b)),
        })?;
        w.end_row()
    }

    /// Flush; the sink back, or the first error.
    pub fn finish(self) -> std::io::Result<W> {
        if let Some(e) = self.error {
            return Err(e);
        }
        self.out.into_inner()
    }
}

impl<W: Write> Recorder for CsvRecorder<W> {
    fn record(&mut self, sample: &Sample, _events: &[EventRecord]) {
        if self.error.is_some() {
            return;
        }
        match self.write_row(sample) {
            Ok(()) => self.rows += 1,
            Err(e) => self.error = Some(e),
        }
    }
}

/// Samples as CSV text (the app's export of its plot window).
pub fn samples_to_csv<'a>(samples: impl IntoIterator<Item = &'a Sample>) -> String {
    let mut rec = CsvRecorder::new(Vec::new());
    for s in samples {
        rec.record(s, &[]);
    }
    let bytes = rec.finish().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

/// A recorded run as CSV (deterministic: the same run gives the same bytes).
pub fn to_csv(record: &RunRecord) -> String {
    samples_to_csv(&record.samples)
}
