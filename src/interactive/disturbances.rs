//! The session's live disturbances: what the app's Disturbances panel and the Ctrl-drag push
//! change while the simulation runs. Everything acts through the core's
//! [`crate::disturbance::Disturbances`] (the app only sets and shows); a reset returns to the
//! scenario's own disturbances.

use super::{Session, Vehicle};
use crate::disturbance::{
    DisturbanceState, Disturbances, Gust, NoiseLevels, PushPoint, Sensors, SpringPush, Turbulence,
    WindField,
};
use crate::kinematics::Q;

/// The "gust now" button's gust: a 1-cosine of this peak speed, m/s, and duration, s, across
/// the mean wind (along +Y in still air).
pub const LIVE_GUST: (f64, f64) = (3.0, 2.0);

/// The disturbances of a vehicle and their state, created (calm, the plant given drag) if
/// the scenario had none.
fn disturbances_mut(v: &mut Vehicle) -> (&mut Disturbances, &mut DisturbanceState) {
    if v.sim.disturbances.is_none() || v.state.disturbance.is_none() {
        let d = Disturbances::none(v.sim.plant_dt_s);
        v.state.disturbance = Some(d.start(&v.state.plant.q, &v.state.plant.dq));
        v.sim.disturbances = Some(d);
    }
    if v.sim.plant.drag.is_none() {
        v.sim.plant = v.sim.plant.clone().with_drag();
    }
    match (&mut v.sim.disturbances, &mut v.state.disturbance) {
        (Some(d), Some(s)) => (d, s),
        _ => unreachable!("both set above"),
    }
}

fn rebuild_wind(v: &mut Vehicle, edit: &dyn Fn(&mut crate::disturbance::WindConfig)) {
    let dt = v.sim.plant_dt_s;
    let (d, s) = disturbances_mut(v);
    let mut config = d.wind.config.clone();
    edit(&mut config);
    let had = d.wind.filters.is_some();
    d.wind = WindField::new(config, dt);
    if had != d.wind.filters.is_some() {
        s.wind = d.wind.start();
    }
}

fn rebuild_sensors(v: &mut Vehicle, noise: NoiseLevels, delay_steps: usize) {
    let dt = v.sim.plant_dt_s;
    let (q, dq): (Q, Q) = (v.state.plant.q, v.state.plant.dq);
    let (d, s) = disturbances_mut(v);
    let (bias, seed) = d
        .sensors
        .as_ref()
        .map_or((Default::default(), 0), |m| (m.bias, m.seed));
    if noise == NoiseLevels::NONE && delay_steps == 0 && bias == Default::default() {
        d.sensors = None;
        s.sensors = None;
        return;
    }
    let m = Sensors::new(noise, bias, delay_steps, dt, seed);
    if s.sensors.is_none() {
        s.sensors = Some(m.start(&q, &dq));
    }
    d.sensors = Some(m);
}

impl Session {
    /// The mean wind, {E}, m/s.
    pub fn wind_mean_m_s(&self) -> [f64; 3] {
        self.focused()
            .sim
            .disturbances
            .as_ref()
            .map_or([0.0; 3], |d| d.wind.config.mean_m_s)
    }

    /// The turbulence's intensity as the 20 ft wind speed, m/s (`None`: no turbulence).
    pub fn turbulence_wind20_m_s(&self) -> Option<f64> {
        self.focused()
            .sim
            .disturbances
            .as_ref()
            .and_then(|d| d.wind.config.turbulence.map(|t| t.wind20_m_s))
    }

    /// Set the mean wind of every vehicle's world, {E}, m/s (each component within +-30 m/s).
    pub fn set_wind(&mut self, mean_m_s: [f64; 3]) -> Result<(), String> {
        super::limits::wind(&mean_m_s)?;
        for v in &mut self.vehicles {
            rebuild_wind(v, &|c| c.mean_m_s = mean_m_s);
        }
        self.log(super::Input::Wind { mean_m_s });
        let [x, y, z] = mean_m_s;
        self.message = format!("wind {x:.1}, {y:.1}, {z:.1} m/s");
        Ok(())
    }

    /// Set the Dryden turbulence by its 20 ft wind speed, m/s (`None`: off). The scales are
    /// the scenario's (or 10 ft and the mean wind's speed, at least 1 m/s, as advection).
    pub fn set_turbulence(&mut self, wind20_m_s: Option<f64>) -> Result<(), String> {
        super::limits::turbulence(wind20_m_s)?;
        let edit = |c: &mut crate::disturbance::WindConfig| {
            let [mx, my, _] = c.mean_m_s;
            let previous = c.turbulence;
            c.turbulence = wind20_m_s.map(|wind20_m_s| Turbulence {
                wind20_m_s,
                altitude_m: previous.map_or(3.048, |t| t.altitude_m),
                advection_m_s: previous
                    .map_or((mx * mx + my * my).sqrt().max(1.0), |t| t.advection_m_s),
                seed: previous.map_or(0, |t| t.seed),
            });
        };
        for v in &mut self.vehicles {
            rebuild_wind(v, &edit);
        }
        self.log(super::Input::Turbulence { wind20_m_s });
        self.message = match wind20_m_s {
            Some(w) => format!("turbulence of a {w:.1} m/s wind at 20 ft"),
            None => "turbulence off".into(),
        };
        Ok(())
    }

    /// A 1-cosine gust starting now ([`LIVE_GUST`]).
    pub fn gust_now(&mut self) {
        let now = self.focused().state.plant.time_s;
        let [mx, my, _] = self.wind_mean_m_s();
        let h = (mx * mx + my * my).sqrt();
        let across = if h > 1e-9 {
            [-my / h, mx / h, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let (peak, duration_s) = LIVE_GUST;
        let gust = Gust {
            start_s: now,
            duration_s,
            peak_m_s: across.map(|a| a * peak),
        };
        for v in &mut self.vehicles {
            rebuild_wind(v, &|c| {
                // Gusts that are over add nothing any more: drop them (every step reads the list).
                c.gusts.retain(|g| g.start_s + g.duration_s > now);
                c.gusts.push(gust);
            });
        }
        self.log(super::Input::Gust);
        self.message = format!("gust of {peak} m/s for {duration_s} s at t = {now:.2} s");
    }

    /// The sensors, if the controller does not see the true state.
    pub fn sensors(&self) -> Option<&Sensors> {
        self.focused().sim.disturbances.as_ref()?.sensors.as_ref()
    }

    /// The noise as a multiple of the `mocap` preset (0: none).
    pub fn noise_scale(&self) -> f64 {
        self.sensors().map_or(0.0, |s| {
            let m = NoiseLevels::MOCAP.position_m;
            s.noise.position_m / m
        })
    }

    /// The measurement delay, ms.
    pub fn delay_ms(&self) -> f64 {
        self.sensors().map_or(0.0, |s| s.delay_s() * 1e3)
    }

    /// Sensor noise as a multiple of the `mocap` preset, in [0, 10].
    pub fn set_noise_scale(&mut self, k: f64) -> Result<(), String> {
        super::limits::noise_scale(k)?;
        let delay = self.sensors().map_or(0, |s| s.delay_steps);
        for v in &mut self.vehicles {
            rebuild_sensors(v, NoiseLevels::MOCAP.scaled(k), delay);
        }
        self.log(super::Input::Noise { scale: k });
        self.message = format!("sensor noise {k:.2} x mocap");
        Ok(())
    }

    /// The measurement delay, ms, in [0, 200] (rounded to whole plant steps).
    pub fn set_delay_ms(&mut self, ms: f64) -> Result<(), String> {
        super::limits::delay_ms(ms)?;
        let steps = (ms * 1e-3 / self.focused().sim.plant_dt_s).round() as usize;
        let noise = self.sensors().map_or(NoiseLevels::NONE, |s| s.noise);
        for v in &mut self.vehicles {
            rebuild_sensors(v, noise, steps);
        }
        self.log(super::Input::Delay { ms });
        self.message = format!("measurement delay {:.0} ms", self.delay_ms());
        Ok(())
    }

    /// Each rotor's effectiveness now.
    pub fn rotor_effectiveness(&self) -> [f64; 4] {
        self.focused()
            .sim
            .air(&self.focused().state)
            .rotor_effectiveness
    }

    /// Rotor `rotor` (1 to 4) at `effectiveness` in [0, 1] from now on, on every vehicle.
    pub fn set_rotor_effectiveness(&mut self, rotor: u8, effectiveness: f64) -> Result<(), String> {
        let fault =
            super::limits::rotor_fault(rotor, effectiveness, self.focused().state.plant.time_s)?;
        for v in &mut self.vehicles {
            let faults = &mut disturbances_mut(v).0.faults;
            // Faults of this rotor that started by now are overridden for good (the last one
            // started holds): drop them, so dragging a slider does not grow the list that
            // every plant step reads. Scenario faults still to come stay.
            faults.retain(|f| f.rotor != rotor || f.start_s > fault.start_s);
            faults.push(fault);
        }
        self.log(super::Input::Rotor {
            rotor,
            effectiveness,
        });
        self.message = format!("rotor {rotor} at {:.0}% from now", effectiveness * 100.0);
        Ok(())
    }

    /// Start (or move) a push by hand: a spring from the focused vehicle's point `at` to
    /// `anchor_world_m` ([`crate::disturbance::spring`]); the other vehicles feel the same
    /// force.
    pub fn hold_push(&mut self, at: PushPoint, anchor_world_m: [f64; 3]) {
        if anchor_world_m.iter().any(|v| !v.is_finite()) {
            return;
        }
        let spring = SpringPush { at, anchor_world_m };
        if self.held_push() == Some(&spring) {
            return;
        }
        for v in &mut self.vehicles {
            disturbances_mut(v);
        }
        let (_, s) = disturbances_mut(&mut self.vehicles[self.focus]);
        s.spring = Some(spring);
        self.log(super::Input::Push { at, anchor_world_m });
    }

    /// Let go of the push.
    pub fn release_push(&mut self) {
        if self.held_push().is_none() {
            return;
        }
        self.log(super::Input::Release);
        for v in &mut self.vehicles {
            if let Some(s) = &mut v.state.disturbance {
                s.spring = None;
                s.hand_force = None;
            }
        }
    }

    /// The push held by hand, if any.
    pub fn held_push(&self) -> Option<&SpringPush> {
        self.focused().state.disturbance.as_ref()?.spring.as_ref()
    }

    /// The force the hand applies to the focused vehicle now (for the other vehicles).
    pub(super) fn hand_force(&self) -> Option<(PushPoint, [f64; 3])> {
        let spring = self.held_push()?;
        Some((
            spring.at,
            spring.force_n(&self.focused().sim.plant, &self.focused().state.plant),
        ))
    }

    /// The total external force the pushes apply now, {E}, N.
    pub fn applied_force_n(&self) -> [f64; 3] {
        self.focused().sim.air(&self.focused().state).total_push_n()
    }
}
