//! A small spatial-vector algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2),
//! with 6-vectors stored as (angular, linear) pairs of 3-vectors, transforms as a rotation and
//! a translation, and rigid-body inertias as mass, first moment and rotational inertia. No 6x6
//! matrices on the hot path.

use crate::frames::{Mat3, Vec3};

/// A motion vector (angular velocity, linear velocity of the frame origin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// omega, rad/s (or rad/s^2).
    pub ang: Vec3,
    /// v of the origin, m/s (or m/s^2).
    pub lin: Vec3,
}

/// A force vector (moment about the frame origin, force).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force {
    /// n about the origin, N m.
    pub ang: Vec3,
    /// f, N.
    pub lin: Vec3,
}

impl Motion {
    /// Zero motion.
    pub fn zero() -> Self {
        Self {
            ang: Vec3::zeros(),
            lin: Vec3::zeros(),
        }
    }
    /// A pure rotation rate about z (a revolute joint's motion subspace times its rate).
    #[inline(always)]
    pub fn about_z(rate: f64) -> Self {
        Self {
            ang: Vec3::new(0.0, 0.0, rate),
            lin: Vec3::zeros(),
        }
    }
    /// `self x m` (motion cross motion).
    #[inline(always)]
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion {
            ang: self.ang.cross(&m.ang),
            lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang),
        }
    }
    /// `self x* f` (motion cross force).
    #[inline(always)]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin),
            lin: self.ang.cross(&f.lin),
        }
    }
    /// The power pairing `m . f`.
    #[inline(always)]
    pub fn dot(&self, f: &Force) -> f64 {
        self.ang.dot(&f.ang) + self.lin.dot(&f.lin)
    }
}

impl std::ops::Add for Motion {
    type Output = Motion;
    #[inline(always)]
    fn add(self, o: Motion) -> Motion {
        Motion {
            ang: self.ang + o.ang,
            lin: self.lin + o.lin,
        }
    }
}

impl Force {
    /// Zero force.
    pub fn zero() -> Self {
        Self {
            ang: Vec3::zeros(),
            lin: Vec3::zeros(),
        }
    }
}

impl std::ops::Add for Force {
    type Output = Force;
    #[inline(always)]
    fn add(self, o: Force) -> Force {
        Force {
            ang: self.ang + o.ang,
            lin: self.lin + o.lin,
        }
    }
}

impl std::ops::Sub for Force {
    type Output = Force;
    #[inline(always)]
    fn sub(self, o: Force) -> Force {
        Force {
            ang: self.ang - o.ang,
            lin: self.lin - o.lin,
        }
    }
}

/// The coordinate transform `child_X_parent` for a child frame whose pose in the parent is
/// `parent_from_child = (R, p)`: `E = R^T`, `r = p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Xform {
    /// `E = R_child_from_parent`.
    pub e: Mat3,
    /// The child origin in parent coordinates.
    pub r: Vec3,
}

impl Xform {
    /// From the child's pose in its parent.
    #[inline(always)]
    pub fn from_parent_pose(
        parent_from_child_rotation: &Mat3,
        child_origin_in_parent: &Vec3,
    ) -> Self {
        Self {
            e: parent_from_child_rotation.transpose(),
            r: *child_origin_in_parent,
        }
    }
    /// Parent motion into child coordinates.
    #[inline(always)]
    pub fn apply_motion(&self, m: &Motion) -> Motion {
        Motion {
            ang: self.e * m.ang,
            lin: self.e * (m.lin - self.r.cross(&m.ang)),
        }
    }
    /// Child force into parent coordinates (`X^T f`).
    #[inline(always)]
    pub fn transpose_force(&self, f: &Force) -> Force {
        let lin = self.e.tr_mul(&f.lin);
        Force {
            ang: self.e.tr_mul(&f.ang) + self.r.cross(&lin),
            lin,
        }
    }
    /// A child rigid-body inertia in parent coordinates (`X^T I X`).
    #[inline(always)]
    pub fn transpose_inertia(&self, i: &Inertia) -> Inertia {
        let e = &self.e;
        let h = e.tr_mul(&i.h);
        // E^T ibar E, symmetric: form ibar E once, then the six distinct entries.
        let ie = i.ibar * e;
        let mut rot = [[0.0f64; 3]; 3];
        for a in 0..3 {
            for b in a..3 {
                let v = e[(0, a)] * ie[(0, b)] + e[(1, a)] * ie[(1, b)] + e[(2, a)] * ie[(2, b)];
                rot[a][b] = v;
                rot[b][a] = v;
            }
        }
        // ibar_p = ibar - [r]x[h]x - [h + m r]x[r]x, with [a]x[b]x = b a^T - (a.b) 1:
        // ibar_p = ibar - h r^T - r (h + m r)^T + (r.h + (h + m r).r) 1.
        let r = &self.r;
        let hm = h + r * i.m;
        let diag = r.dot(&h) + hm.dot(r);
        let mut ibar = Mat3::zeros();
        for a in 0..3 {
            for b in 0..3 {
                ibar[(a, b)] = rot[a][b] - h[a] * r[b] - r[a] * hm[b];
            }
            ibar[(a, a)] += diag;
        }
        Inertia {
            m: i.m,
            h: hm,
            ibar,
        }
    }
}

/// A rigid-body inertia about a frame origin: mass, first moment `h = m c`, rotational inertia
/// about the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass, kg.
    pub m: f64,
    /// First moment of mass `m c`, kg m.
    pub h: Vec3,
    /// Rotational inertia about the frame origin, kg m^2.
    pub ibar: Mat3,
}

impl Inertia {
    /// From mass, centre of mass and rotational inertia about the centre of mass.
    pub fn from_com(m: f64, com: &Vec3, inertia_about_com: &Mat3) -> Self {
        // ibar_o = I_c - m [c]x[c]x = I_c + m (|c|^2 1 - c c^T).
        let ibar =
            inertia_about_com + (Mat3::identity() * com.norm_squared() - com * com.transpose()) * m;
        Self {
            m,
            h: com * m,
            ibar,
        }
    }
    /// A point mass at `p`.
    pub fn point(m: f64, p: &Vec3) -> Self {
        Self::from_com(m, p, &Mat3::zeros())
    }
    /// Nothing.
    pub fn zero() -> Self {
        Self {
            m: 0.0,
            h: Vec3::zeros(),
            ibar: Mat3::zeros(),
        }
    }
    /// `I v`.
    #[inline(always)]
    pub fn mul_motion(&self, v: &Motion) -> Force {
        Force {
            ang: self.ibar * v.ang + self.h.cross(&v.lin),
            lin: v.lin * self.m - self.h.cross(&v.ang),
        }
    }
    /// `I` times a unit rotation rate about z: column 3 of the 6x6 matrix.
    #[inline(always)]
    pub fn mul_about_z(&self) -> Force {
        let ez = Vec3::z();
        Force {
            ang: self.ibar.column(2).into_owned(),
            lin: -self.h.cross(&ez),
        }
    }
    /// The centre of mass.
    pub fn com(&self) -> Vec3 {
        self.h / self.m
    }
}

impl std::ops::Add for Inertia {
    type Output = Inertia;
    #[inline(always)]
    fn add(self, o: Inertia) -> Inertia {
        Inertia {
            m: self.m + o.m,
            h: self.h + o.h,
            ibar: self.ibar + o.ibar,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{rot_x, rot_z};

    #[test]
    fn inertia_transform_matches_point_masses() {
        // Two point masses in the child frame; the transformed inertia must equal the point
        // masses placed directly in the parent frame.
        let r = rot_z(0.7) * rot_x(-0.4);
        let p = Vec3::new(0.3, -0.2, 0.5);
        let x = Xform::from_parent_pose(&r, &p);
        let a = Vec3::new(0.1, 0.2, -0.3);
        let b = Vec3::new(-0.4, 0.05, 0.2);
        let child = Inertia::point(2.0, &a) + Inertia::point(0.5, &b);
        let parent = Inertia::point(2.0, &(r * a + p)) + Inertia::point(0.5, &(r * b + p));
        let got = x.transpose_inertia(&child);
        assert!((got.m - parent.m).abs() < 1e-15);
        assert!((got.h - parent.h).norm() < 1e-14);
        assert!((got.ibar - parent.ibar).abs().max() < 1e-14);
    }

    #[test]
    fn power_is_invariant_under_transform() {
        let x = Xform::from_parent_pose(&(rot_z(1.1) * rot_x(0.3)), &Vec3::new(0.2, 0.1, -0.4));
        let m_parent = Motion {
            ang: Vec3::new(0.3, -1.0, 0.5),
            lin: Vec3::new(1.0, 2.0, -0.5),
        };
        let f_child = Force {
            ang: Vec3::new(-0.2, 0.4, 0.1),
            lin: Vec3::new(3.0, -1.0, 0.7),
        };
        let lhs = x.apply_motion(&m_parent).dot(&f_child);
        let rhs = m_parent.dot(&x.transpose_force(&f_child));
        assert!((lhs - rhs).abs() < 1e-13);
    }
}
