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
    /// `self x S` for a joint's motion subspace `S = Motion::about_z(rate)`, the same numbers
    /// as [`Motion::cross_motion`] without its products with zero.
    #[inline(always)]
    pub fn cross_about_z(&self, rate: f64) -> Motion {
        Motion {
            ang: Vec3::new(self.ang.y * rate, -(self.ang.x * rate), 0.0),
            lin: Vec3::new(self.lin.y * rate, -(self.lin.x * rate), 0.0),
        }
    }

    /// `k` times this motion.
    #[inline(always)]
    pub fn scaled(&self, k: f64) -> Motion {
        Motion {
            ang: self.ang * k,
            lin: self.lin * k,
        }
    }

    /// This motion plus a linear one.
    #[inline(always)]
    pub fn plus_linear(mut self, lin: &Vec3) -> Motion {
        self.lin += lin;
        self
    }

    /// `self + Motion::about_z(rate)` (a joint's rate added to its parent's motion), without
    /// the additions of zero.
    #[inline(always)]
    pub fn plus_about_z(mut self, rate: f64) -> Motion {
        self.ang.z += rate;
        self
    }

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
        shift_inertia(i.m, &h, &Mat3::from_fn(|a, b| rot[a][b]), &self.r)
    }
}

/// An inertia rotated into the parent's axes (mass `m`, first moment `h`, rotational inertia
/// `rot`, about the child's origin) moved to the parent's origin, `r` from it:
/// `ibar_p = rot - [r]x[h]x - [h + m r]x[r]x`, with `[a]x[b]x = b a^T - (a.b) 1`:
/// `ibar_p = rot - h r^T - r (h + m r)^T + (r.h + (h + m r).r) 1`.
#[inline(always)]
fn shift_inertia(m: f64, h: &Vec3, rot: &Mat3, r: &Vec3) -> Inertia {
    let hm = h + r * m;
    let diag = r.dot(h) + hm.dot(r);
    let mut ibar = Mat3::zeros();
    for a in 0..3 {
        for b in 0..3 {
            ibar[(a, b)] = rot[(a, b)] - h[a] * r[b] - r[a] * hm[b];
        }
        ibar[(a, a)] += diag;
    }
    Inertia { m, h: hm, ibar }
}

/// A fixed rotation that is a signed permutation of the axes, known when compiling: the
/// constant part of a joint's transform in [`RevoluteZ`]. Applying it only moves and negates
/// components (no arithmetic that rounds).
pub trait AxisPermutation: Copy + std::fmt::Debug {
    /// `T v`.
    fn apply(v: &Vec3) -> Vec3;
    /// `T^T v`.
    fn apply_transpose(v: &Vec3) -> Vec3;
    /// `T` as a matrix.
    fn matrix() -> Mat3 {
        Mat3::from_columns(&[
            Self::apply(&Vec3::x()),
            Self::apply(&Vec3::y()),
            Self::apply(&Vec3::z()),
        ])
    }
}

/// A column of a [`RevoluteZ`] rotation: its non-zero entries.
#[derive(Clone, Copy, Debug)]
enum SparseColumn {
    /// `(0, 0, e)`.
    Row2(f64),
    /// `(e0, e1, 0)`.
    Rows01(f64, f64),
}

impl SparseColumn {
    /// The column's dot product with `v`.
    #[inline(always)]
    fn dot(&self, v: &Vec3) -> f64 {
        match *self {
            SparseColumn::Row2(e) => e * v.z,
            SparseColumn::Rows01(e0, e1) => e0 * v.x + e1 * v.y,
        }
    }
}

/// The spatial transform from a parent body to the child of a revolute joint about the
/// child's z axis: `X = (E, r)` as [`Xform`] with `E = Rz(theta)^T T`, `T` the joint frame's
/// fixed rotation (`R_parent_from_joint^T`, an [`AxisPermutation`]) and `r` the joint's origin
/// in the parent. The rotation by `theta` touches two components of a vector (four products)
/// where a full `E` takes nine, and the inertia transform rotates a symmetric matrix about z
/// instead of multiplying two 3x3 matrices: the cost of the dynamics' recursions is mostly here.
#[derive(Clone, Copy, Debug)]
pub struct RevoluteZ<T> {
    sin: f64,
    cos: f64,
    /// The joint's origin in the parent's coordinates, m.
    pub r: Vec3,
    _t: std::marker::PhantomData<T>,
}

impl<T: AxisPermutation> RevoluteZ<T> {
    /// The transform at joint angle `theta_rad` with the joint at `r` in the parent.
    #[inline(always)]
    pub fn new(theta_rad: f64, r: Vec3) -> Self {
        let (sin, cos) = crate::math::sin_cos(theta_rad);
        Self {
            sin,
            cos,
            r,
            _t: std::marker::PhantomData,
        }
    }

    /// `Rz(theta)^T v`.
    #[inline(always)]
    fn rz_t(&self, v: &Vec3) -> Vec3 {
        let (s, c) = (self.sin, self.cos);
        Vec3::new(c * v.x + s * v.y, -s * v.x + c * v.y, v.z)
    }

    /// `Rz(theta) v`.
    #[inline(always)]
    fn rz(&self, v: &Vec3) -> Vec3 {
        let (s, c) = (self.sin, self.cos);
        Vec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
    }

    /// `E v` (parent coordinates to child coordinates).
    #[inline(always)]
    pub fn rotate(&self, v: &Vec3) -> Vec3 {
        self.rz_t(&T::apply(v))
    }

    /// `E^T v` (child coordinates to parent coordinates).
    #[inline(always)]
    pub fn rotate_back(&self, v: &Vec3) -> Vec3 {
        T::apply_transpose(&self.rz(v))
    }

    /// `E = R_parent_from_child^T` as a matrix.
    pub fn rotation(&self) -> Mat3 {
        Mat3::from_columns(&[
            self.rotate(&Vec3::x()),
            self.rotate(&Vec3::y()),
            self.rotate(&Vec3::z()),
        ])
    }

    /// The same transform as an [`Xform`].
    pub fn xform(&self) -> Xform {
        Xform {
            e: self.rotation(),
            r: self.r,
        }
    }

    /// `X m` ([`Xform::apply_motion`]).
    #[inline(always)]
    pub fn apply_motion(&self, m: &Motion) -> Motion {
        Motion {
            ang: self.rotate(&m.ang),
            lin: self.rotate(&(m.lin - self.r.cross(&m.ang))),
        }
    }

    /// `X a` for a purely linear motion `a = (0, lin)`: ([`RevoluteZ::apply_motion`] without
    /// its products with zero).
    #[inline(always)]
    pub fn apply_linear(&self, lin: &Vec3) -> Motion {
        Motion {
            ang: Vec3::zeros(),
            lin: self.rotate(lin),
        }
    }

    /// `X^* f` back to the parent ([`Xform::transpose_force`]).
    #[inline(always)]
    pub fn transpose_force(&self, f: &Force) -> Force {
        let lin = self.rotate_back(&f.lin);
        Force {
            ang: self.rotate_back(&f.ang) + self.r.cross(&lin),
            lin,
        }
    }

    /// Column `j` of `E`: `T e_j` is a signed axis, so the column has one non-zero entry in
    /// row 2 or two in rows 0 and 1 (the same numbers `E`'s full matrix holds).
    #[inline(always)]
    fn column(&self, j: usize) -> SparseColumn {
        let mut unit = Vec3::zeros();
        unit[j] = 1.0;
        let t = T::apply(&unit);
        let (s, c) = (self.sin, self.cos);
        if t.z != 0.0 {
            SparseColumn::Row2(t.z)
        } else if t.x != 0.0 {
            SparseColumn::Rows01(c * t.x, -s * t.x)
        } else {
            SparseColumn::Rows01(s * t.y, c * t.y)
        }
    }

    /// `X^T I X`: a child's inertia in the parent's coordinates
    /// ([`Xform::transpose_inertia`], to the bit: `E^T (ibar E)` over `E`'s non-zero entries
    /// only, the same products added in the same order).
    #[inline(always)]
    pub fn transpose_inertia(&self, i: &Inertia) -> Inertia {
        let cols = [self.column(0), self.column(1), self.column(2)];
        let ib = &i.ibar;
        let rows = [
            Vec3::new(ib[(0, 0)], ib[(0, 1)], ib[(0, 2)]),
            Vec3::new(ib[(1, 0)], ib[(1, 1)], ib[(1, 2)]),
            Vec3::new(ib[(2, 0)], ib[(2, 1)], ib[(2, 2)]),
        ];
        // ibar E, column by column.
        let ie: [Vec3; 3] = std::array::from_fn(|j| {
            Vec3::new(
                cols[j].dot(&rows[0]),
                cols[j].dot(&rows[1]),
                cols[j].dot(&rows[2]),
            )
        });
        let mut rot = Mat3::zeros();
        for a in 0..3 {
            for b in a..3 {
                let v = cols[a].dot(&ie[b]);
                rot[(a, b)] = v;
                rot[(b, a)] = v;
            }
        }
        shift_inertia(i.m, &self.rotate_back(&i.h), &rot, &self.r)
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
        // -(h x e_z) = (-h_y, h_x, 0).
        Force {
            ang: self.ibar.column(2).into_owned(),
            lin: Vec3::new(-self.h.y, self.h.x, 0.0),
        }
    }

    /// `I a` for a purely linear acceleration `a = (0, lin)` (the base's, with gravity):
    /// [`Inertia::mul_motion`] without its products with zero.
    #[inline(always)]
    pub fn mul_linear(&self, lin: &Vec3) -> Force {
        Force {
            ang: self.h.cross(lin),
            lin: lin * self.m,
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

    /// A permutation with every kind of move: `T v = (v_z, -v_x, -v_y)`.
    #[derive(Clone, Copy, Debug)]
    struct Cycle;

    impl AxisPermutation for Cycle {
        fn apply(v: &Vec3) -> Vec3 {
            Vec3::new(v.z, -v.x, -v.y)
        }
        fn apply_transpose(w: &Vec3) -> Vec3 {
            Vec3::new(-w.y, -w.z, w.x)
        }
    }

    #[test]
    fn a_revolute_transform_is_the_general_one_with_e_rz_transpose_t() {
        let theta = 0.83;
        let r = Vec3::new(0.2, -0.1, 0.4);
        let x = RevoluteZ::<Cycle>::new(theta, r);
        let general = Xform {
            e: rot_z(theta).transpose() * Cycle::matrix(),
            r,
        };
        let t_transpose = Mat3::from_columns(&[
            Cycle::apply_transpose(&Vec3::x()),
            Cycle::apply_transpose(&Vec3::y()),
            Cycle::apply_transpose(&Vec3::z()),
        ]);
        assert_eq!(t_transpose, Cycle::matrix().transpose());
        assert!((x.rotation() - general.e).abs().max() < 1e-15);
        let m = Motion {
            ang: Vec3::new(0.3, -1.0, 0.5),
            lin: Vec3::new(1.0, 2.0, -0.5),
        };
        let (a, b) = (x.apply_motion(&m), general.apply_motion(&m));
        assert!((a.ang - b.ang).norm() < 1e-15 && (a.lin - b.lin).norm() < 1e-15);
        let f = Force {
            ang: Vec3::new(-0.2, 0.4, 0.1),
            lin: Vec3::new(3.0, -1.0, 0.7),
        };
        let (a, b) = (x.transpose_force(&f), general.transpose_force(&f));
        assert!((a.ang - b.ang).norm() < 1e-14 && (a.lin - b.lin).norm() < 1e-15);
        let i = Inertia::from_com(
            1.3,
            &Vec3::new(0.1, 0.05, -0.2),
            &Mat3::new(0.02, 0.001, -0.002, 0.001, 0.03, 0.004, -0.002, 0.004, 0.05),
        );
        let (a, b) = (x.transpose_inertia(&i), general.transpose_inertia(&i));
        assert_eq!(a.m, b.m);
        assert!((a.h - b.h).norm() < 1e-15);
        assert!((a.ibar - b.ibar).abs().max() < 1e-15);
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
