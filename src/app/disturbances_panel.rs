//! The Disturbances panel: wind speed and direction, turbulence level, a gust now, sensor
//! noise and delay, each rotor's effectiveness; all live, all back to the scenario's on reset.
//! The panel only calls the session's setters ([`crate::interactive::Session`]); the physics
//! is the core's.

use super::Widgets;
use crate::disturbance::TurbulenceLevel;
use crate::interactive::Session;
use crate::math;
use eframe::egui;

/// The Disturbances panel's own state.
#[derive(Debug, Default)]
pub(super) struct DisturbancesPanelState {
    /// The wind direction shown (kept while the wind is calm), degrees.
    pub(super) wind_heading_deg: f64,
}

/// The turbulence choices: label and 20 ft wind speed (none: off).
const TURBULENCE: [(&str, Option<TurbulenceLevel>); 4] = [
    ("none", None),
    ("light", Some(TurbulenceLevel::Light)),
    ("moderate", Some(TurbulenceLevel::Moderate)),
    ("severe", Some(TurbulenceLevel::Severe)),
];

impl DisturbancesPanelState {
    /// The panel's widgets (in the left side panel), acting on `session`; the rectangles of
    /// the widgets the tests press go into `widgets`.
    pub(super) fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session, widgets: &mut Widgets) {
        let mut problem = None;
        let mean = session.wind_mean_m_s();
        let mut speed = math::hypot(mean[0], mean[1]);
        if speed > 1e-9 {
            self.wind_heading_deg = math::atan2(mean[1], mean[0]).to_degrees().rem_euclid(360.0);
        }
        let r = ui
            .add(egui::Slider::new(&mut speed, 0.0..=15.0).text("wind (m/s)"))
            .on_hover_text("mean wind speed at the vehicle, m/s (drag acts on the airspeed)");
        widgets.insert("disturbance/wind_speed".into(), r.rect);
        let speed_changed = r.changed();
        let r = ui
            .add(
                egui::Slider::new(&mut self.wind_heading_deg, 0.0..=360.0)
                    .text("towards (deg)")
                    .suffix("°"),
            )
            .on_hover_text("where the wind blows to, degrees from +X towards +Y");
        widgets.insert("disturbance/wind_heading".into(), r.rect);
        if speed_changed || r.changed() {
            let (s, c) = math::sin_cos(self.wind_heading_deg.to_radians());
            if let Err(e) = session.set_wind([speed * c, speed * s, mean[2]]) {
                problem = Some(e);
            }
        }
        let current = session.turbulence_wind20_m_s();
        ui.horizontal_wrapped(|ui| {
            ui.label("turbulence")
                .on_hover_text("Dryden turbulence, MIL-F-8785C low altitude: the intensity of a 7.7, 15.4 or 23.2 m/s wind at 20 ft");
            for (name, level) in TURBULENCE {
                let w20 = level.map(TurbulenceLevel::wind20_m_s);
                let on = match (current, w20) {
                    (None, None) => true,
                    (Some(a), Some(b)) => (a - b).abs() < 1e-9,
                    _ => false,
                };
                let r = ui.selectable_label(on, name);
                widgets
                    .insert(format!("disturbance/turbulence/{name}"), r.rect);
                if r.clicked()
                    && !on
                    && let Err(e) = session.set_turbulence(w20)
                {
                    problem = Some(e);
                }
            }
        });
        if let Some(w) = current
            && !TURBULENCE
                .iter()
                .any(|(_, l)| l.is_some_and(|l| (l.wind20_m_s() - w).abs() < 1e-9))
        {
            ui.label(format!("(the scenario's: {w:.1} m/s at 20 ft)"));
        }
        let r = ui.button("gust now").on_hover_text(format!(
            "a 1-cosine gust of {} m/s for {} s across the wind",
            crate::interactive::LIVE_GUST.0,
            crate::interactive::LIVE_GUST.1
        ));
        widgets.insert("disturbance/gust".into(), r.rect);
        if r.clicked() {
            session.gust_now();
        }
        let mut noise = session.noise_scale();
        let r = ui
            .add(egui::Slider::new(&mut noise, 0.0..=5.0).text("noise (x mocap)"))
            .on_hover_text("sensor noise on what the controller sees, as a multiple of RotorPy's motion capture (3.5 mm, 0.2 deg at 100 Hz)");
        widgets.insert("disturbance/noise".into(), r.rect);
        if r.changed()
            && let Err(e) = session.set_noise_scale(noise)
        {
            problem = Some(e);
        }
        let mut delay = session.delay_ms();
        let r = ui
            .add(
                egui::Slider::new(&mut delay, 0.0..=100.0)
                    .text("delay (ms)")
                    .step_by(1.0),
            )
            .on_hover_text("measurement delay: the controller sees the state this long ago (whole plant steps)");
        widgets.insert("disturbance/delay".into(), r.rect);
        if r.changed()
            && let Err(e) = session.set_delay_ms(delay)
        {
            problem = Some(e);
        }
        let effectiveness = session.rotor_effectiveness();
        for (i, e) in effectiveness.into_iter().enumerate() {
            let mut v = e;
            let r = ui
                .add(egui::Slider::new(&mut v, 0.0..=1.0).text(format!("rotor {}", i + 1)))
                .on_hover_text("the rotor's effectiveness: the fraction of its thrust and drag moment left (0: failed); the mixer does not know");
            widgets.insert(format!("disturbance/rotor{}", i + 1), r.rect);
            if r.changed()
                && let Err(e) = session.set_rotor_effectiveness(i as u8 + 1, v)
            {
                problem = Some(e);
            }
        }
        let f = session.applied_force_n();
        let air = session.focused().sim.air(&session.focused().state);
        let w = air.wind_m_s;
        let fixed = super::format::fixed;
        ui.label(format!(
            "air at the vehicle {}, {}, {} m/s; push {} N",
            fixed(w[0], 1),
            fixed(w[1], 1),
            fixed(w[2], 1),
            fixed(math::hypot(math::hypot(f[0], f[1]), f[2]), 1)
        ));
        ui.label("Ctrl + drag the vehicle or its gripper in the view to push it.");
        if let Some(e) = problem {
            session.message = e;
        }
    }
}
