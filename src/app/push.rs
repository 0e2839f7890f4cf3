//! Push by mouse, as MuJoCo's viewer does: Ctrl + drag on the vehicle's body or on its gripper
//! pulls that point with a spring towards the cursor (the core's
//! [`crate::disturbance::SpringPush`]) for as long as the button is held; release lets go.
//! The cursor moves in the plane through the grabbed point facing the camera. Also the view's
//! overlays: the wind arrow at the vehicle and the push arrow from the grabbed point to the
//! cursor.

use super::view::View3d;
use crate::disturbance::{PushPoint, spring};
use eframe::egui::{self, Color32, Stroke};
use nalgebra::Vector3;

/// How close to the body's or the gripper's drawn position a Ctrl-press must land, points.
const GRAB_RADIUS: f32 = 30.0;

/// A held push: which point, and the plane the cursor moves in.
#[derive(Clone, Copy, Debug)]
pub struct Grab {
    /// The grabbed point.
    pub at: PushPoint,
    /// A point of the cursor's plane (the grabbed point when it was grabbed), world.
    plane_point: Vector3<f64>,
}

impl View3d<'_> {
    /// Handle the Ctrl-drag push; returns whether the pointer is busy with it (so it does not
    /// orbit the camera too).
    pub(super) fn push_by_mouse(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: egui::Rect,
        size: [f64; 2],
    ) -> bool {
        let ctrl = ui.input(|i| i.modifiers.ctrl || i.modifiers.command);
        let to_local = |p: egui::Pos2| [f64::from(p.x - rect.min.x), f64::from(p.y - rect.min.y)];
        let press = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        if response.drag_started_by(egui::PointerButton::Primary)
            && ctrl
            && let Some(pos) = press
        {
            let candidates = [
                (PushPoint::EndEffector, self.drawn.ee_screen),
                (PushPoint::Body, self.drawn.body_screen),
            ];
            let hit = candidates
                .iter()
                .filter_map(|(at, p)| p.map(|p| (*at, p.distance(pos))))
                .filter(|(_, d)| *d < GRAB_RADIUS)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((at, _)) = hit {
                let st = &self.session.focused().state.plant;
                let (p, _) = spring::point_motion(&self.session.focused().sim.plant, st, at);
                let l = self.lane_m(self.session.focus);
                self.view.push_grab = Some(Grab {
                    at,
                    plane_point: Vector3::new(p.x + l[0], p.y + l[1], p.z + l[2]),
                });
            }
        }
        let Some(grab) = self.view.push_grab else {
            return false;
        };
        if response.drag_stopped() || !ui.input(|i| i.pointer.primary_down()) {
            self.view.push_grab = None;
            self.session.release_push();
            return true;
        }
        if let Some(pos) = response
            .interact_pointer_pos()
            .or(ui.input(|i| i.pointer.latest_pos()))
            && let Some(hit) = self
                .view
                .camera
                .ray(to_local(pos), size)
                .hit_plane(&grab.plane_point, &self.view.camera.forward())
        {
            // The cursor in the focused lane; the anchor in the world the vehicle flies in.
            let l = self.lane_m(self.session.focus);
            self.session
                .hold_push(grab.at, [hit.x - l[0], hit.y - l[1], hit.z - l[2]]);
        }
        true
    }

    /// The wind arrow at the vehicle (0.1 m per m/s) and the held push's arrow.
    pub(super) fn disturbance_overlays(
        &self,
        painter: &egui::Painter,
        rect: egui::Rect,
        size: [f64; 2],
    ) {
        // Drawn in the focused vehicle's lane (compare mode).
        let l = self.lane_m(self.session.focus);
        let on_screen = |p: [f64; 3]| {
            self.view
                .camera
                .project([p[0] + l[0], p[1] + l[1], p[2] + l[2]], size)
                .map(|s| rect.min + egui::vec2(s[0] as f32, s[1] as f32))
        };
        let q = self.session.focused().state.plant.q;
        let air = self
            .session
            .focused()
            .sim
            .air(&self.session.focused().state);
        let w = air.wind_m_s;
        let speed = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        if speed > 0.05 {
            let tail = [
                q[0] - w[0] * 0.1,
                q[1] - w[1] * 0.1,
                q[2] + 0.25 - w[2] * 0.1,
            ];
            let head = [q[0], q[1], q[2] + 0.25];
            if let (Some(a), Some(b)) = (on_screen(tail), on_screen(head)) {
                let blue = Color32::from_rgb(40, 110, 200);
                painter.arrow(a, b - a, Stroke::new(2.5, blue));
                painter.text(
                    a,
                    egui::Align2::RIGHT_CENTER,
                    format!("wind {speed:.1} m/s "),
                    egui::FontId::proportional(12.0),
                    blue,
                );
            }
        }
        if let Some(held) = self.session.held_push() {
            let (p, _) = spring::point_motion(
                &self.session.focused().sim.plant,
                &self.session.focused().state.plant,
                held.at,
            );
            let f = self.session.applied_force_n();
            let n = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
            if let (Some(a), Some(b)) = (on_screen([p.x, p.y, p.z]), on_screen(held.anchor_world_m))
            {
                let orange = Color32::from_rgb(230, 120, 20);
                painter.arrow(a, b - a, Stroke::new(3.0, orange));
                painter.circle_filled(b, 4.0, orange);
                painter.text(
                    b + egui::vec2(8.0, -8.0),
                    egui::Align2::LEFT_BOTTOM,
                    format!("{n:.1} N"),
                    egui::FontId::proportional(13.0),
                    orange,
                );
            }
        }
    }
}
