//! The 3D view: camera interaction (orbit, pan, zoom, follow), dragging the target marker,
//! the Ctrl-drag push, compare mode's click-to-focus, the scene's paint callback and the
//! overlays drawn by egui.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

/// The 3D view's own state: the camera, what the pointer holds, the framing asked for.
#[derive(Debug)]
pub struct ViewState {
    /// The camera.
    pub camera: OrbitCamera,
    /// Whether the camera follows the vehicle.
    pub follow: bool,
    /// How the scene is drawn (the rotors' phase, compare mode's lanes).
    pub(super) visuals: Visuals,
    /// Whether the target marker is being dragged.
    pub(super) dragging_target: bool,
    /// The push held by Ctrl-drag, if any.
    pub(super) push_grab: Option<push::Grab>,
    /// Frame the vehicle and the payload in the next frame (at start, F, "frame").
    pub frame_pending: bool,
}

impl Default for ViewState {
    /// The default camera, framing at the first frame.
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            follow: false,
            visuals: Visuals::default(),
            dragging_target: false,
            push_grab: None,
            frame_pending: true,
        }
    }
}

/// Where the view drew things last frame, in screen points (the tests, compare mode's
/// click-to-focus and the browser's state hook read them).
#[derive(Debug, Default)]
pub struct Drawn {
    /// The 3D view's rectangle.
    pub view_rect: Option<egui::Rect>,
    /// The target marker.
    pub target_screen: Option<egui::Pos2>,
    /// The focused vehicle's body centre.
    pub body_screen: Option<egui::Pos2>,
    /// Its gripper.
    pub ee_screen: Option<egui::Pos2>,
    /// Each vehicle's body.
    pub vehicle_screens: Vec<Option<egui::Pos2>>,
    /// Mesh instances in the scene.
    pub scene_instances: usize,
}

/// What the 3D view reads and changes for a frame: the session, the view's own state, where
/// it draws things, the widget registry, and what it is told of the app (a renderer, a
/// recorded instant shown, the layout's touch and narrow modes).
pub(super) struct View3d<'a> {
    /// The session shown (its target moved by dragging the marker, pushed by Ctrl-drag).
    pub session: &'a mut Session,
    /// The camera and what the pointer holds.
    pub view: &'a mut ViewState,
    /// Where things were drawn, written every frame.
    pub drawn: &'a mut Drawn,
    /// The widgets' rectangles for the tests.
    pub widgets: &'a mut Widgets,
    /// Whether a GPU renderer draws the scene (headless tests have none).
    pub has_renderer: bool,
    /// A recorded instant is shown: looked at, not changed.
    pub reviewing: bool,
    /// A touch screen was seen (a larger marker to grab, the touch hint).
    pub touch_seen: bool,
    /// The "move target" mode: any drag moves the target.
    pub touch_target: bool,
    /// A phone's layout (the touch hint).
    pub narrow: bool,
}

impl View3d<'_> {
    /// Where vehicle `i` is drawn relative to where it flies (compare mode's lanes), m.
    pub(super) fn lane_m(&self, i: usize) -> [f64; 3] {
        let o = scene::lane_offset_m(self.session, &self.view.visuals, i);
        [o.x, o.y, o.z]
    }

    /// What "frame the vehicle" keeps in view: every vehicle's body and gripper, the target,
    /// the payloads.
    fn framed_points(&self) -> Vec<[f64; 3]> {
        let mut points = vec![];
        for (i, v) in self.session.vehicles.iter().enumerate() {
            let lane = self.lane_m(i);
            let at = |p: [f64; 3]| [p[0] + lane[0], p[1] + lane[1], p[2] + lane[2]];
            let first = points.len();
            points.push(self.session.target.position_m);
            let q = v.state.plant.q;
            points.push([q[0], q[1], q[2]]);
            points.push(v.sim.ee_actual(&v.state).position);
            let p = v.payload.position_world_m;
            points.push([p.x, p.y, p.z]);
            // Where the plan flies the body, and the arm's reach below it there (the paper
            // scenario places the payload 1.8 m from where it starts): the focused vehicle's
            // (in lanes every lane flies the same plan).
            if i == self.session.focus {
                let reach = v.sim.plant.reach_m();
                for goal in v.sim.plan.segments.iter().map(|s| s.to) {
                    points.push([goal[0], goal[1], goal[2]]);
                    points.push([goal[0], goal[1], goal[2] - reach]);
                }
            }
            for p in &mut points[first..] {
                *p = at(*p);
            }
        }
        points
    }

    /// The view for a frame: input first, then the scene and its overlays.
    pub(super) fn ui(&mut self, ui: &mut egui::Ui) {
        let (rect, response) =
            ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
        self.drawn.view_rect = Some(rect);
        let size = [
            f64::from(rect.width()).max(1.0),
            f64::from(rect.height()).max(1.0),
        ];
        if self.view.frame_pending {
            self.view.frame_pending = false;
            self.view.camera = self
                .view
                .camera
                .framing(&self.framed_points(), size[0] / size[1]);
        }
        let q = self.session.focused().state.plant.q;
        let ee = self
            .session
            .focused()
            .sim
            .ee_actual(&self.session.focused().state)
            .position;
        if self.view.follow {
            // Between the body and the gripper: the arm stays in the view (in its lane).
            let l = self.lane_m(self.session.focus);
            self.view.camera.target = [
                0.5 * (q[0] + ee[0]) + l[0],
                0.5 * (q[1] + ee[1]) + l[1],
                0.5 * (q[2] + ee[2]) + l[2],
            ];
        }
        let to_local = |p: egui::Pos2| [f64::from(p.x - rect.min.x), f64::from(p.y - rect.min.y)];
        let on_screen = |p: [f64; 2]| rect.min + egui::vec2(p[0] as f32, p[1] as f32);
        // Drawn in the focused vehicle's lane (compare mode), flown where it is.
        let lane = self.lane_m(self.session.focus);
        let drawn = |p: [f64; 3]| [p[0] + lane[0], p[1] + lane[1], p[2] + lane[2]];
        self.drawn.target_screen = self
            .view
            .camera
            .project(drawn(self.session.target.position_m), size)
            .map(on_screen);
        self.drawn.body_screen = self
            .view
            .camera
            .project(drawn([q[0], q[1], q[2]]), size)
            .map(on_screen);
        self.drawn.ee_screen = self.view.camera.project(drawn(ee), size).map(on_screen);
        self.drawn.vehicle_screens = (0..self.session.vehicles.len())
            .map(|i| {
                let q = self.session.vehicles[i].state.plant.q;
                let l = self.lane_m(i);
                self.view
                    .camera
                    .project([q[0] + l[0], q[1] + l[1], q[2] + l[2]], size)
                    .map(on_screen)
            })
            .collect();
        compare::focus_by_click(&response, self.session, &self.drawn.vehicle_screens);
        // A recorded instant shown is looked at, not changed.
        let reviewing = self.reviewing;
        let pushing = !reviewing && self.push_by_mouse(ui, &response, rect, size);
        // Start dragging the target when the press lands on its marker.
        // Hit-test where the button went down, not where the pointer is once the drag is
        // recognized (it may have moved past the marker by then at a low frame rate).
        let press = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        // Two fingers: pan (their common motion) and zoom (their spread, below); no orbit.
        let multi = ui.input(|i| i.multi_touch());
        // A finger is wider than a mouse pointer: a larger marker to hit.
        let grab_radius = if self.touch_seen { 32.0 } else { 18.0 };
        if response.drag_started_by(egui::PointerButton::Primary)
            && !pushing
            && !reviewing
            && multi.is_none()
            && let (Some(pos), Some(marker)) = (press, self.drawn.target_screen)
        {
            // In "move target" mode any drag in the view moves the target.
            self.view.dragging_target = self.touch_target || pos.distance(marker) < grab_radius;
        }
        let shift = ui.input(|i| i.modifiers.shift);
        if let Some(touch) = multi {
            let d = touch.translation_delta;
            self.view
                .camera
                .pan(f64::from(d.x), f64::from(d.y), size[1]);
        } else if self.view.dragging_target && response.dragged_by(egui::PointerButton::Primary) {
            let mut p = self.session.target.position_m;
            if shift {
                p[2] -= f64::from(response.drag_delta().y) * self.view.camera.distance_m * 0.002;
            } else if let Some(pos) = response.interact_pointer_pos()
                && let Some(hit) = self
                    .view
                    .camera
                    .ray(to_local(pos), size)
                    .hit_horizontal_plane(p[2] + lane[2])
            {
                // Back from the focused lane to the world the vehicles fly in.
                p[0] = hit.x - lane[0];
                p[1] = hit.y - lane[1];
            }
            let rpy = self.session.target.gripper_rpy_rad;
            self.session.preview_target(p, rpy);
        } else if response.dragged_by(egui::PointerButton::Primary) && !pushing {
            let d = response.drag_delta();
            self.view.camera.orbit(f64::from(d.x), f64::from(d.y));
        }
        if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
        {
            let d = response.drag_delta();
            self.view
                .camera
                .pan(f64::from(d.x), f64::from(d.y), size[1]);
        }
        if response.drag_stopped() && self.view.dragging_target {
            self.view.dragging_target = false;
            let _ = self.session.commit_target();
        }
        if response.hovered()
            || response.dragged()
            || multi.is_some_and(|m| rect.contains(m.center_pos))
        {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            self.view
                .camera
                .zoom(f64::from(zoom) * (f64::from(scroll) * 0.002).exp());
        }
        let frame = build_scene(
            self.session,
            &self.view.camera,
            size[0] / size[1],
            &self.view.visuals,
        );
        self.drawn.scene_instances = frame.instance_count();
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, Color32::from_rgb(232, 236, 242));
        if self.has_renderer {
            painter.add(egui_wgpu::Callback::new_paint_callback(
                rect,
                render::SceneCallback { frame },
            ));
        } else {
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "3D view needs the wgpu renderer",
                egui::FontId::proportional(16.0),
                Color32::DARK_GRAY,
            );
        }
        // Grid scale labels and the target's state, drawn by egui over the 3D view.
        for v in [-4.0, -2.0, 2.0, 4.0] {
            if let Some(p) = self.view.camera.project([v, 0.0, 0.0], size) {
                painter.text(
                    rect.min + egui::vec2(p[0] as f32, p[1] as f32),
                    egui::Align2::CENTER_TOP,
                    format!("{v} m"),
                    egui::FontId::proportional(11.0),
                    Color32::DARK_GRAY,
                );
            }
        }
        if let (Some(marker), Some(problem)) =
            (self.drawn.target_screen, &self.session.target.problem)
        {
            painter.text(
                marker + egui::vec2(14.0, -14.0),
                egui::Align2::LEFT_BOTTOM,
                format!("unreachable: {problem}"),
                egui::FontId::proportional(12.0),
                Color32::RED,
            );
        }
        self.disturbance_overlays(&painter, rect, size);
        compare::compare_legend(&painter, rect, self.session, &self.drawn.vehicle_screens);
        let hint = if self.narrow || self.touch_seen {
            "one finger: orbit   two: pan   pinch: zoom   ?: help"
        } else {
            "drag: orbit   right-drag: pan   wheel: zoom   drag the marker: move the target (Shift: vertical)   Ctrl+drag the vehicle: push   P: pick   L: place   Space: pause   ?: help"
        };
        // Wrapped to the view's width (a narrow view, compare mode's legend beside it): the
        // whole hint, on as many lines as it needs, above the bottom edge.
        let galley = painter.layout(
            hint.to_owned(),
            egui::FontId::proportional(11.0),
            Color32::DARK_GRAY,
            (rect.width() - 16.0).max(40.0),
        );
        let at = rect.left_bottom() + egui::vec2(8.0, -8.0 - galley.size().y);
        self.widgets.insert(
            "view/hint".into(),
            egui::Rect::from_min_size(at, galley.size()),
        );
        painter.galley(at, galley, Color32::DARK_GRAY);
    }
}
