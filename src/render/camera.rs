//! The orbit camera of the 3D view: yaw and pitch about a target point, a distance; Z up.
//! Projection to the screen and pointer rays for picking and dragging.

use nalgebra::{Matrix4, Point3, Vector3, Vector4};

/// An orbit camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at, world, m.
    pub target: [f64; 3],
    /// Azimuth of the camera around the target, rad (0: looking along +X).
    pub yaw_rad: f64,
    /// Elevation, rad (positive: looking down).
    pub pitch_rad: f64,
    /// Distance to the target, m.
    pub distance_m: f64,
    /// Vertical field of view, rad.
    pub fov_y_rad: f64,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            target: [0.0, 0.0, 0.8],
            yaw_rad: -2.2,
            pitch_rad: 0.45,
            distance_m: 5.5,
            fov_y_rad: 45f64.to_radians(),
        }
    }
}

/// A ray in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Origin, m.
    pub origin: Vector3<f64>,
    /// Unit direction.
    pub dir: Vector3<f64>,
}

impl Ray {
    /// Where the ray meets the horizontal plane Z = `z`, if in front of the camera.
    pub fn hit_horizontal_plane(&self, z: f64) -> Option<Vector3<f64>> {
        if self.dir.z.abs() < 1e-9 {
            return None;
        }
        let t = (z - self.origin.z) / self.dir.z;
        (t > 0.0).then(|| self.origin + self.dir * t)
    }
}

impl Ray {
    /// Where the ray meets the plane through `point` with normal `normal`, if in front of the
    /// camera.
    pub fn hit_plane(&self, point: &Vector3<f64>, normal: &Vector3<f64>) -> Option<Vector3<f64>> {
        let d = self.dir.dot(normal);
        if d.abs() < 1e-9 {
            return None;
        }
        let t = (point - self.origin).dot(normal) / d;
        (t > 0.0).then(|| self.origin + self.dir * t)
    }
}

/// How low the eye may go: orbiting and zooming keep it this far above the ground, m.
pub const MIN_EYE_HEIGHT_M: f64 = 0.05;

impl OrbitCamera {
    /// The unit direction the camera looks along, world.
    pub fn forward(&self) -> Vector3<f64> {
        (Vector3::from(self.target) - self.eye()).normalize()
    }

    /// Camera position, world.
    pub fn eye(&self) -> Vector3<f64> {
        let (sy, cy) = self.yaw_rad.sin_cos();
        let (sp, cp) = self.pitch_rad.sin_cos();
        let back = Vector3::new(-cy * cp, -sy * cp, sp) * self.distance_m;
        Vector3::from(self.target) + back
    }

    /// World to clip (wgpu depth range 0..1).
    pub fn view_proj(&self, aspect: f64) -> Matrix4<f64> {
        let eye = self.eye();
        let view = Matrix4::look_at_rh(
            &Point3::from(eye),
            &Point3::from(Vector3::from(self.target)),
            &Vector3::z(),
        );
        let near = (self.distance_m * 0.01).max(0.01);
        let proj = nalgebra::Perspective3::new(aspect.max(1e-3), self.fov_y_rad, near, 500.0)
            .to_homogeneous();
        // OpenGL clip z in [-1, 1] to wgpu's [0, 1].
        let gl_to_wgpu = Matrix4::new(
            1.0, 0.0, 0.0, 0.0, //
            0.0, 1.0, 0.0, 0.0, //
            0.0, 0.0, 0.5, 0.5, //
            0.0, 0.0, 0.0, 1.0,
        );
        gl_to_wgpu * proj * view
    }

    /// Project a world point into a viewport of `size` (pixels or points, origin top-left).
    pub fn project(&self, p: [f64; 3], size: [f64; 2]) -> Option<[f64; 2]> {
        let clip = self.view_proj(size[0] / size[1]) * Vector4::new(p[0], p[1], p[2], 1.0);
        if clip.w <= 1e-9 {
            return None;
        }
        let ndc = [clip.x / clip.w, clip.y / clip.w];
        Some([
            (ndc[0] + 1.0) * 0.5 * size[0],
            (1.0 - ndc[1]) * 0.5 * size[1],
        ])
    }

    /// The ray through a viewport position.
    pub fn ray(&self, pos: [f64; 2], size: [f64; 2]) -> Ray {
        let inv = self
            .view_proj(size[0] / size[1])
            .try_inverse()
            .unwrap_or_else(Matrix4::identity);
        let ndc_x = pos[0] / size[0] * 2.0 - 1.0;
        let ndc_y = 1.0 - pos[1] / size[1] * 2.0;
        let unproject = |z: f64| {
            let v = inv * Vector4::new(ndc_x, ndc_y, z, 1.0);
            Vector3::new(v.x / v.w, v.y / v.w, v.z / v.w)
        };
        let a = unproject(0.0);
        let b = unproject(1.0);
        Ray {
            origin: a,
            dir: (b - a).normalize(),
        }
    }

    /// Orbit by pointer motion (pixels).
    pub fn orbit(&mut self, dx: f64, dy: f64) {
        self.yaw_rad -= dx * 0.008;
        self.pitch_rad = (self.pitch_rad + dy * 0.008).clamp(-1.45, 1.45);
        self.keep_above_ground();
    }

    /// The eye no lower than [`MIN_EYE_HEIGHT_M`] above the ground: the pitch raised as far as
    /// needed (a view from below the target stays possible while the eye is above Z = 0).
    fn keep_above_ground(&mut self) {
        let lowest = ((MIN_EYE_HEIGHT_M - self.target[2]) / self.distance_m).clamp(-1.0, 1.0);
        let min_pitch = lowest.asin().max(-1.45);
        if self.pitch_rad < min_pitch {
            self.pitch_rad = min_pitch.min(1.45);
        }
    }

    /// Pan the target in the view plane by pointer motion (pixels) in a viewport `height`.
    pub fn pan(&mut self, dx: f64, dy: f64, height: f64) {
        let scale = 2.0 * self.distance_m * (self.fov_y_rad / 2.0).tan() / height.max(1.0);
        let (sy, cy) = self.yaw_rad.sin_cos();
        let right = Vector3::new(sy, -cy, 0.0);
        let forward = (Vector3::from(self.target) - self.eye()).normalize();
        let up = right.cross(&forward);
        let t = Vector3::from(self.target) - right * dx * scale + up * dy * scale;
        self.target = [t.x, t.y, t.z];
    }

    /// The camera at this one's yaw and pitch that frames `points` in a viewport of
    /// `aspect` (width / height): looking at the middle of their bounding box, from a
    /// distance where the sphere around it fits the narrower field of view with a margin.
    pub fn framing(&self, points: &[[f64; 3]], aspect: f64) -> OrbitCamera {
        let finite: Vec<[f64; 3]> = points
            .iter()
            .copied()
            .filter(|p| p.iter().all(|x| x.is_finite()))
            .collect();
        if finite.is_empty() {
            return *self;
        }
        let mut lo = finite[0];
        let mut hi = finite[0];
        for p in &finite {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let centre = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        // Half the box's diagonal, at least the vehicle's size.
        let radius = (0..3)
            .map(|k| (hi[k] - lo[k]) * 0.5)
            .map(|h| h * h)
            .sum::<f64>()
            .sqrt()
            .max(0.6);
        let half_v = self.fov_y_rad / 2.0;
        let half_h = (half_v.tan() * aspect.clamp(0.2, 5.0)).atan();
        let half = half_v.min(half_h);
        OrbitCamera {
            target: centre,
            distance_m: (1.25 * radius / half.sin()).clamp(0.3, 60.0),
            ..*self
        }
    }

    /// Zoom by a factor (> 1: closer).
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance_m = (self.distance_m / factor).clamp(0.3, 60.0);
            self.keep_above_ground();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn framing_keeps_every_point_in_the_view_at_any_aspect() {
        let points = [[0.0, 0.0, 1.0], [1.2, -0.8, 0.1], [0.3, 0.2, 0.8]];
        for aspect in [0.46, 1.0, 1.6, 2.4] {
            let cam = OrbitCamera::default().framing(&points, aspect);
            let size = [1000.0 * aspect, 1000.0];
            for p in points {
                let s = cam.project(p, size).unwrap();
                assert!(
                    (0.0..size[0]).contains(&s[0]) && (0.0..size[1]).contains(&s[1]),
                    "aspect {aspect}: {p:?} at {s:?}"
                );
            }
            // And not from far away: the points span a good part of the view.
            let xs: Vec<f64> = points
                .iter()
                .map(|p| cam.project(*p, size).unwrap()[0])
                .collect();
            let span = xs.iter().copied().fold(f64::MIN, f64::max)
                - xs.iter().copied().fold(f64::MAX, f64::min);
            assert!(span > 0.2 * size[0], "aspect {aspect}: span {span}");
        }
        // Nothing finite to frame: the camera stays.
        let cam = OrbitCamera::default();
        assert_eq!(cam.framing(&[[f64::NAN; 3]], 1.0), cam);
    }

    #[test]
    fn orbiting_and_zooming_never_take_the_eye_below_the_ground() {
        let mut cam = OrbitCamera::default();
        // Drag far down: the pitch would reach -1.45 rad, the eye under the floor.
        for _ in 0..100 {
            cam.orbit(3.0, -40.0);
            assert!(
                cam.eye().z >= MIN_EYE_HEIGHT_M - 1e-9,
                "{cam:?}: eye {}",
                cam.eye()
            );
        }
        assert!(
            cam.pitch_rad < 0.0,
            "a view from below the target stays possible"
        );
        // Zooming out from there keeps it above too.
        for _ in 0..40 {
            cam.zoom(0.8);
            assert!(cam.eye().z >= MIN_EYE_HEIGHT_M - 1e-9, "{cam:?}");
        }
        // Up is not limited by the ground.
        cam.orbit(0.0, 1e4);
        assert_eq!(cam.pitch_rad, 1.45);
    }

    #[test]
    fn the_target_projects_to_the_centre_and_rays_go_back_through_points() {
        let cam = OrbitCamera::default();
        let size = [800.0, 600.0];
        let c = cam.project(cam.target, size).unwrap();
        assert!((c[0] - 400.0).abs() < 1e-9 && (c[1] - 300.0).abs() < 1e-9);
        let p = [0.7, -0.4, 0.3];
        let s = cam.project(p, size).unwrap();
        let ray = cam.ray(s, size);
        let hit = ray.hit_horizontal_plane(0.3).unwrap();
        assert!((hit.x - 0.7).abs() < 1e-6 && (hit.y + 0.4).abs() < 1e-6);
        // Z is up on the screen.
        let up = cam
            .project([cam.target[0], cam.target[1], cam.target[2] + 0.5], size)
            .unwrap();
        assert!(up[1] < c[1]);
    }
}
