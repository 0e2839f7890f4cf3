//! What the paper's figures need of a run, kept while it runs: every `stride`-th sample (the
//! stride chosen from the run's planned length so that a figure gets about 2,500 points), the
//! last sample, the elementwise range of all samples (for the axes) and the events. Its size
//! does not depend on the run's length.

use super::{Recorder, Sample};
use crate::control::ControllerKind;
use crate::simulation::EventRecord;

/// About this many points per figure line.
pub const FIGURE_POINTS: u64 = 2500;

/// The decimated record of a run, for figures.
#[derive(Clone, Debug)]
pub struct FigureTrace {
    /// The controller.
    pub kind: ControllerKind,
    /// One sample of every `stride` kept.
    pub stride: u64,
    /// The kept samples, oldest first.
    pub samples: Vec<Sample>,
    /// The last sample seen.
    pub last: Option<Sample>,
    /// Elementwise smallest finite value of every sample seen (infinite where none was).
    pub lo: Sample,
    /// Elementwise largest finite value of every sample seen.
    pub hi: Sample,
    /// The payload events.
    pub events: Vec<EventRecord>,
    seen: u64,
}

/// The stride for a run of `samples` recorded samples (the figures' decimation).
pub fn figure_stride(samples: u64) -> u64 {
    (samples / FIGURE_POINTS).max(1)
}

fn fill(v: f64) -> Sample {
    Sample {
        time_s: v,
        q_desired: [v; 8],
        q: [v; 8],
        ee_desired: [v; 6],
        ee: [v; 6],
        rotor_speeds_rad_s: [v; 4],
        thrust_n: v,
        moments_nm: [v; 3],
        joint_torques_nm: [v; 2],
        payload_kg: v,
        saturated: [false; 4],
        compensation: [v; 8],
        wind_m_s: [v; 3],
        push_force_n: [v; 3],
        rotor_effectiveness: [v; 4],
        q_measured: [v; 8],
    }
}

/// Apply `f` to every number of `a` with the matching number of `b`.
fn zip_numbers(a: &mut Sample, b: &Sample, f: impl Fn(&mut f64, f64)) {
    f(&mut a.time_s, b.time_s);
    let pairs = a
        .q_desired
        .iter_mut()
        .zip(b.q_desired)
        .chain(a.q.iter_mut().zip(b.q))
        .chain(a.ee_desired.iter_mut().zip(b.ee_desired))
        .chain(a.ee.iter_mut().zip(b.ee))
        .chain(a.rotor_speeds_rad_s.iter_mut().zip(b.rotor_speeds_rad_s))
        .chain(std::iter::once((&mut a.thrust_n, b.thrust_n)))
        .chain(a.moments_nm.iter_mut().zip(b.moments_nm))
        .chain(a.joint_torques_nm.iter_mut().zip(b.joint_torques_nm))
        .chain(std::iter::once((&mut a.payload_kg, b.payload_kg)))
        .chain(a.compensation.iter_mut().zip(b.compensation))
        .chain(a.wind_m_s.iter_mut().zip(b.wind_m_s))
        .chain(a.push_force_n.iter_mut().zip(b.push_force_n))
        .chain(a.rotor_effectiveness.iter_mut().zip(b.rotor_effectiveness))
        .chain(a.q_measured.iter_mut().zip(b.q_measured));
    for (x, y) in pairs {
        f(x, y);
    }
}

impl FigureTrace {
    /// A trace of a run that will record about `planned_samples` samples.
    pub fn new(kind: ControllerKind, planned_samples: u64) -> Self {
        let stride = figure_stride(planned_samples);
        Self {
            kind,
            stride,
            samples: Vec::with_capacity((planned_samples / stride + 2) as usize),
            last: None,
            lo: fill(f64::INFINITY),
            hi: fill(f64::NEG_INFINITY),
            events: Vec::new(),
            seen: 0,
        }
    }

    /// Samples seen (kept or not).
    pub fn seen(&self) -> u64 {
        self.seen
    }

    /// Take one sample.
    pub fn add(&mut self, s: &Sample, events: &[EventRecord]) {
        if self.seen.is_multiple_of(self.stride) {
            self.samples.push(*s);
        }
        self.seen += 1;
        self.last = Some(*s);
        let finite_min = |x: &mut f64, v: f64| {
            if v.is_finite() {
                *x = x.min(v);
            }
        };
        let finite_max = |x: &mut f64, v: f64| {
            if v.is_finite() {
                *x = x.max(v);
            }
        };
        zip_numbers(&mut self.lo, s, finite_min);
        zip_numbers(&mut self.hi, s, finite_max);
        if events.len() > self.events.len() {
            self.events.extend_from_slice(&events[self.events.len()..]);
        }
    }
}

impl Recorder for FigureTrace {
    fn record(&mut self, sample: &Sample, events: &[EventRecord]) {
        self.add(sample, events);
    }
}
