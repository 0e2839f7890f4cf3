//! What the 3D view draws, computed on the CPU from a snapshot of the session: mesh
//! instances (box, cylinder, sphere with model matrices and colours) and coloured line
//! segments. The renderer only uploads and draws this.

use super::camera::OrbitCamera;
use crate::frames::{Mat3, Pose, Vec3};
use crate::interactive::{Session, Vehicle};
use crate::kinematics::Q;

/// Uniforms of a frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Globals {
    /// World to clip, column-major.
    pub view_proj: [[f32; 4]; 4],
    /// Towards the light (xyz), ambient (w).
    pub light_dir: [f32; 4],
    /// Camera position.
    pub eye: [f32; 4],
}

/// One mesh instance.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Instance {
    /// Model matrix, column-major.
    pub model: [[f32; 4]; 4],
    /// RGBA, linear 0..1.
    pub color: [f32; 4],
}

/// One line vertex.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LineVertex {
    /// World position.
    pub position: [f32; 3],
    /// RGBA.
    pub color: [f32; 4],
}

/// The three meshes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mesh {
    /// Unit cube centred at the origin.
    Cube = 0,
    /// Radius 1, from z = 0 to z = 1.
    Cylinder = 1,
    /// Radius 1.
    Sphere = 2,
}

/// Everything one frame draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneFrame {
    /// Uniforms.
    pub globals: Option<Globals>,
    /// Instances per mesh.
    pub instances: [Vec<Instance>; 3],
    /// Line list (pairs of vertices).
    pub lines: Vec<LineVertex>,
}

/// Per-frame visual state that is not simulation state: rotor blade angles, compare mode's
/// lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Visuals {
    /// Blade angle of each rotor, rad (advanced by the rotor speeds).
    pub rotor_phase_rad: [f64; 4],
    /// Compare mode draws each vehicle's world in a lane of its own, side by side (the
    /// physics untouched: the same world, the same target relative to each lane); off: the
    /// vehicles overlaid where they fly.
    pub lanes: bool,
    /// The lanes' direction, a horizontal unit vector in {E}: the camera's right when compare
    /// mode was turned on (sideways on the screen; it stays put while the camera orbits).
    pub lane_axis: [f64; 2],
}

impl Default for Visuals {
    fn default() -> Self {
        Self {
            rotor_phase_rad: [0.0; 4],
            lanes: true,
            lane_axis: lane_axis_of(&OrbitCamera::default()),
        }
    }
}

/// The distance between compare mode's lanes, m.
pub const LANE_SPACING_M: f64 = 0.8;

/// The camera's right, horizontal and of unit length (world X when it looks straight down).
pub fn lane_axis_of(camera: &OrbitCamera) -> [f64; 2] {
    let (sy, cy) = crate::math::sin_cos(camera.yaw_rad);
    let (x, y) = (sy, -cy);
    let n = crate::math::hypot(x, y);
    if n > 1e-9 { [x / n, y / n] } else { [1.0, 0.0] }
}

/// Where vehicle `i` of `session` is drawn relative to where it flies: its lane's offset along
/// the lanes' axis, the lanes centred on the world (zero outside compare mode or with lanes
/// off).
pub fn lane_offset_m(session: &Session, visuals: &Visuals, i: usize) -> Vec3 {
    let n = session.vehicles.len();
    if !(visuals.lanes && session.comparing()) || n < 2 {
        return Vec3::zeros();
    }
    let k = (i as f64 - (n - 1) as f64 / 2.0) * LANE_SPACING_M;
    Vec3::new(k * visuals.lane_axis[0], k * visuals.lane_axis[1], 0.0)
}

/// `q` with its body moved by a lane's offset (the whole vehicle drawn there).
fn in_lane(q: &Q, offset: &Vec3) -> Q {
    let mut q = *q;
    q[0] += offset.x;
    q[1] += offset.y;
    q[2] += offset.z;
    q
}

fn model_matrix(r: &Mat3, p: &Vec3, scale: [f64; 3]) -> [[f32; 4]; 4] {
    let mut m = [[0f32; 4]; 4];
    for c in 0..3 {
        for row in 0..3 {
            m[c][row] = (r[(row, c)] * scale[c]) as f32;
        }
    }
    m[3] = [p.x as f32, p.y as f32, p.z as f32, 1.0];
    m
}

fn rotation_z_to(dir: &Vec3) -> Mat3 {
    // A rotation taking +z to `dir` (unit).
    let z = Vec3::z();
    let c = z.dot(dir);
    if c > 1.0 - 1e-12 {
        return Mat3::identity();
    }
    if c < -1.0 + 1e-12 {
        return Mat3::from_diagonal(&Vec3::new(1.0, -1.0, -1.0));
    }
    let axis = z.cross(dir).normalize();
    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), c.acos())
        .into_inner()
}

impl SceneFrame {
    /// A box of `size` at `center` turned by `r`.
    pub fn cube(&mut self, r: &Mat3, center: &Vec3, size: [f64; 3], color: [f32; 4]) {
        self.instances[Mesh::Cube as usize].push(Instance {
            model: model_matrix(r, center, size),
            color,
        });
    }

    /// A cylinder of `radius` from `a` to `b`.
    pub fn rod(&mut self, a: &Vec3, b: &Vec3, radius: f64, color: [f32; 4]) {
        let d = b - a;
        let len = d.norm();
        if len < 1e-9 {
            return;
        }
        let r = rotation_z_to(&(d / len));
        self.instances[Mesh::Cylinder as usize].push(Instance {
            model: model_matrix(&r, a, [radius, radius, len]),
            color,
        });
    }

    /// A flat disc (thin cylinder) of `radius` centred at `c` with axis `r`'s z.
    pub fn disc(&mut self, r: &Mat3, c: &Vec3, radius: f64, thickness: f64, color: [f32; 4]) {
        let base = c - r.column(2) * (thickness / 2.0);
        self.instances[Mesh::Cylinder as usize].push(Instance {
            model: model_matrix(r, &base, [radius, radius, thickness]),
            color,
        });
    }

    /// A sphere.
    pub fn sphere(&mut self, c: &Vec3, radius: f64, color: [f32; 4]) {
        self.instances[Mesh::Sphere as usize].push(Instance {
            model: model_matrix(&Mat3::identity(), c, [radius; 3]),
            color,
        });
    }

    /// A line segment.
    pub fn line(&mut self, a: &Vec3, b: &Vec3, color: [f32; 4]) {
        self.lines.push(LineVertex {
            position: [a.x as f32, a.y as f32, a.z as f32],
            color,
        });
        self.lines.push(LineVertex {
            position: [b.x as f32, b.y as f32, b.z as f32],
            color,
        });
    }

    /// Number of mesh instances.
    pub fn instance_count(&self) -> usize {
        self.instances.iter().map(Vec::len).sum()
    }
}

/// Colours.
pub mod colors {
    /// The body.
    pub const BODY: [f32; 4] = [0.20, 0.22, 0.26, 1.0];
    /// Frame arms.
    pub const ARM: [f32; 4] = [0.35, 0.37, 0.42, 1.0];
    /// Rotors 1 and 3 (front/back), 2 and 4.
    pub const ROTOR_A: [f32; 4] = [0.85, 0.35, 0.20, 0.85];
    /// Rotors 2 and 4.
    pub const ROTOR_B: [f32; 4] = [0.25, 0.55, 0.85, 0.85];
    /// Links.
    pub const LINK: [f32; 4] = [0.90, 0.70, 0.15, 1.0];
    /// Gripper.
    pub const GRIPPER: [f32; 4] = [0.15, 0.15, 0.15, 1.0];
    /// Payload.
    pub const PAYLOAD: [f32; 4] = [0.55, 0.20, 0.70, 1.0];
    /// Reachable target.
    pub const TARGET_OK: [f32; 4] = [0.10, 0.75, 0.30, 1.0];
    /// Unreachable target.
    pub const TARGET_BAD: [f32; 4] = [0.90, 0.10, 0.10, 1.0];
    /// IK ghost.
    pub const GHOST: [f32; 4] = [0.10, 0.75, 0.85, 0.9];
}

/// How a vehicle is drawn: its own colours, or tinted with its controller's colour (compare
/// mode), opaque or translucent (the vehicles not in focus).
#[derive(Clone, Copy, Debug)]
pub struct Look {
    /// The tint of the body, frame and links, if any.
    pub tint: Option<[f32; 4]>,
    /// Opacity, 0 to 1.
    pub alpha: f32,
}

impl Look {
    /// The vehicle's own colours, opaque.
    pub const OWN: Look = Look {
        tint: None,
        alpha: 1.0,
    };

    fn apply(&self, base: [f32; 4], tint_share: f32) -> [f32; 4] {
        let mut c = match self.tint {
            Some(t) => std::array::from_fn(|i| {
                if i < 3 {
                    base[i] * (1.0 - tint_share) + t[i] * tint_share
                } else {
                    base[3]
                }
            }),
            None => base,
        };
        c[3] *= self.alpha;
        c
    }
}

/// The RGBA of a controller's colour.
pub fn controller_rgba(kind: crate::control::ControllerKind) -> [f32; 4] {
    let [r, g, b] = kind.colour_rgb();
    [
        f32::from(r) / 255.0,
        f32::from(g) / 255.0,
        f32::from(b) / 255.0,
        1.0,
    ]
}

/// Draw the vehicle and arm at `q` as solid meshes.
fn draw_vehicle(
    frame: &mut SceneFrame,
    vehicle: &Vehicle,
    q: &Q,
    rotor_speeds: &[f64; 4],
    visuals: &Visuals,
    look: Look,
) {
    let g = &vehicle.sim.plant.multibody.geometry;
    let poses = g.link_poses(q);
    let b: &Pose = &poses.world_from_body;
    let r = &b.rotation;
    let d = vehicle.sim.plant.rotors.arm_length_m;
    frame.cube(
        r,
        &b.translation,
        [0.11, 0.11, 0.05],
        look.apply(colors::BODY, 0.85),
    );
    frame.cube(
        r,
        &b.translation,
        [2.0 * d, 0.022, 0.018],
        look.apply(colors::ARM, 0.6),
    );
    frame.cube(
        r,
        &b.translation,
        [0.022, 2.0 * d, 0.018],
        look.apply(colors::ARM, 0.6),
    );
    let hubs = [
        Vec3::new(d, 0.0, 0.0),
        Vec3::new(0.0, -d, 0.0),
        Vec3::new(-d, 0.0, 0.0),
        Vec3::new(0.0, d, 0.0),
    ];
    for (i, hub) in hubs.iter().enumerate() {
        let c = b.transform_point(&(hub + Vec3::new(0.0, 0.0, 0.03)));
        let color = if i % 2 == 0 {
            colors::ROTOR_A
        } else {
            colors::ROTOR_B
        };
        // The disc (swept area) fades in with speed; the blade turns with it.
        let speed = rotor_speeds[i] / vehicle.sim.plant.rotors.max_speed_rad_s;
        let mut disc = color;
        disc[3] = 0.25 + 0.35 * speed.clamp(0.0, 1.0) as f32;
        frame.disc(r, &c, 0.1, 0.004, look.apply(disc, 0.0));
        let blade = r * crate::frames::rot_z(visuals.rotor_phase_rad[i]);
        frame.cube(
            &blade,
            &(c + r.column(2) * 0.004),
            [0.2, 0.018, 0.004],
            look.apply(colors::GRIPPER, 0.0),
        );
        frame.rod(
            &b.transform_point(hub),
            &c,
            0.008,
            look.apply(colors::ARM, 0.6),
        );
    }
    let j1 = poses.world_from_frame0.translation;
    let j2 = poses.world_from_frame1.translation;
    let ee = poses.world_from_ee.translation;
    frame.rod(&b.translation, &j1, 0.007, look.apply(colors::ARM, 0.6));
    frame.rod(&j1, &j2, 0.009, look.apply(colors::LINK, 0.7));
    frame.rod(&j2, &ee, 0.008, look.apply(colors::LINK, 0.7));
    frame.sphere(&j1, 0.014, look.apply(colors::GRIPPER, 0.0));
    frame.sphere(&j2, 0.013, look.apply(colors::GRIPPER, 0.0));
    let e = &poses.world_from_ee.rotation;
    // Gripper: two fingers along the link direction (x_ee), spread along z_ee.
    for side in [-1.0, 1.0] {
        let c = ee + e.column(0) * 0.012 + e.column(2) * (side * 0.012);
        frame.cube(
            e,
            &c,
            [0.028, 0.01, 0.006],
            look.apply(colors::GRIPPER, 0.0),
        );
    }
}

/// Draw the vehicle at `q` as lines (the IK ghost).
fn draw_ghost(frame: &mut SceneFrame, session: &Session, q: &Q) {
    let session: &Vehicle = session.focused();
    let g = &session.sim.plant.multibody.geometry;
    let poses = g.link_poses(q);
    let b = &poses.world_from_body;
    let d = session.sim.plant.rotors.arm_length_m;
    let p = |x: f64, y: f64| b.transform_point(&Vec3::new(x, y, 0.0));
    frame.line(&p(d, 0.0), &p(-d, 0.0), colors::GHOST);
    frame.line(&p(0.0, d), &p(0.0, -d), colors::GHOST);
    let j1 = poses.world_from_frame0.translation;
    let j2 = poses.world_from_frame1.translation;
    let ee = poses.world_from_ee.translation;
    frame.line(&b.translation, &j1, colors::GHOST);
    frame.line(&j1, &j2, colors::GHOST);
    frame.line(&j2, &ee, colors::GHOST);
}

/// The whole scene of a session seen through `camera` in a viewport of `aspect`.
pub fn build_scene(
    session: &Session,
    camera: &OrbitCamera,
    aspect: f64,
    visuals: &Visuals,
) -> SceneFrame {
    let mut frame = SceneFrame::default();
    let vp = camera.view_proj(aspect);
    let mut m = [[0f32; 4]; 4];
    for c in 0..4 {
        for r in 0..4 {
            m[c][r] = vp[(r, c)] as f32;
        }
    }
    let eye = camera.eye();
    frame.globals = Some(Globals {
        view_proj: m,
        light_dir: [0.4, -0.3, 0.85, 0.35],
        eye: [eye.x as f32, eye.y as f32, eye.z as f32, 1.0],
    });
    // Ground grid: 0.5 m cells over +-5 m (every metre darker), world axes.
    for i in -10..=10 {
        let v = i as f64 * 0.5;
        let color = if i % 2 == 0 {
            [0.45, 0.45, 0.48, 1.0]
        } else {
            [0.72, 0.72, 0.75, 1.0]
        };
        frame.line(&Vec3::new(v, -5.0, 0.0), &Vec3::new(v, 5.0, 0.0), color);
        frame.line(&Vec3::new(-5.0, v, 0.0), &Vec3::new(5.0, v, 0.0), color);
    }
    let o = Vec3::new(0.0, 0.0, 0.002);
    frame.line(&o, &(o + Vec3::x()), [0.9, 0.1, 0.1, 1.0]);
    frame.line(&o, &(o + Vec3::y()), [0.1, 0.7, 0.1, 1.0]);
    frame.line(&o, &(o + Vec3::z()), [0.1, 0.2, 0.9, 1.0]);
    let comparing = session.comparing();
    // The focused vehicle last: where the vehicles coincide (compare mode's start, the same
    // state), its opaque surfaces are drawn over the translucent ones at the same depth.
    let mut order: Vec<usize> = (0..session.vehicles.len())
        .filter(|&i| i != session.focus)
        .collect();
    order.push(session.focus);
    for i in order {
        let v = &session.vehicles[i];
        let look = if comparing {
            Look {
                tint: Some(controller_rgba(v.kind)),
                alpha: if i == session.focus { 1.0 } else { 0.45 },
            }
        } else {
            Look::OWN
        };
        let st = &v.state.plant;
        let lane = lane_offset_m(session, visuals, i);
        let q = in_lane(&st.q, &lane);
        draw_vehicle(&mut frame, v, &q, &st.rotor_speeds_rad_s, visuals, look);
        // Its payload.
        let mb = &v.sim.plant.multibody;
        let pm = v.payload.current_position(mb, st);
        let pm = if v.payload.carried {
            let e = mb.geometry.link_poses(&st.q).world_from_ee;
            pm + e.rotation.column(0) * 0.03
        } else {
            pm
        } + lane;
        frame.sphere(&pm, 0.03, look.apply(colors::PAYLOAD, 0.0));
        // Its fading trail.
        let trail_colour = if comparing {
            controller_rgba(v.kind)
        } else {
            [0.85, 0.30, 0.60, 1.0]
        };
        let n = v.trail.len();
        for (k, w) in v.trail.iter().zip(v.trail.iter().skip(1)).enumerate() {
            let mut c = trail_colour;
            c[3] = (k + 1) as f32 / n.max(1) as f32;
            frame.line(&(Vec3::from(*w.0) + lane), &(Vec3::from(*w.1) + lane), c);
        }
        // In lanes, each lane's copy of the target (the focused one's drawn below).
        if i != session.focus && lane != Vec3::zeros() {
            let mut c = if session.target.solution.is_some() {
                colors::TARGET_OK
            } else {
                colors::TARGET_BAD
            };
            c[3] = 0.45;
            frame.sphere(&(Vec3::from(session.target.position_m) + lane), 0.025, c);
        }
    }
    // Target marker, the gripper's target orientation, the IK ghost (in the focused lane).
    let focus_lane = lane_offset_m(session, visuals, session.focus);
    let t = Vec3::from(session.target.position_m) + focus_lane;
    let ok = session.target.solution.is_some();
    frame.sphere(
        &t,
        0.035,
        if ok {
            colors::TARGET_OK
        } else {
            colors::TARGET_BAD
        },
    );
    let [roll, pitch, yaw] = session.target.gripper_rpy_rad;
    let rt = crate::kinematics::rotation_from_gripper_rpy(roll, pitch, yaw);
    frame.line(&t, &(t + rt.column(0) * 0.12), [0.9, 0.1, 0.1, 1.0]);
    frame.line(&t, &(t + rt.column(2) * 0.12), [0.1, 0.2, 0.9, 1.0]);
    frame.line(&t, &Vec3::new(t.x, t.y, 0.0), [0.3, 0.3, 0.3, 0.5]);
    if let Some(sol) = &session.target.solution {
        draw_ghost(&mut frame, session, &in_lane(&sol.full_q(), &focus_lane));
    }
    frame
}
