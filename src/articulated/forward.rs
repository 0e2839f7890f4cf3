//! Forward dynamics: `M(q) a = tau - h(q, v)`, `M` by the CRBA and `h` by Newton-Euler, solved
//! by a Cholesky factorization in the workspace (no allocation).

use super::crba::crba_after_fk;
use super::rnea::bias_after_fk;
use super::{Data, forward_kinematics};
use crate::frames::Pose;
use crate::spatial::Motion;
use crate::vehicle::Vehicle;

/// `x . y` over the shorter length, in four interleaved partial sums (`(s0 + s1) + (s2 + s3)`,
/// lanes `k mod 4`), so the additions do not wait on each other: a fixed order, the same bits
/// on every target.
#[inline(always)]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    let (x, y) = (&x[..n], &y[..n]);
    let mut s = [0.0f64; 4];
    let mut xc = x.chunks_exact(4);
    let mut yc = y.chunks_exact(4);
    for (a, b) in (&mut xc).zip(&mut yc) {
        s[0] += a[0] * b[0];
        s[1] += a[1] * b[1];
        s[2] += a[2] * b[2];
        s[3] += a[3] * b[3];
    }
    for (k, (a, b)) in xc.remainder().iter().zip(yc.remainder()).enumerate() {
        s[k] += a * b;
    }
    (s[0] + s[1]) + (s[2] + s[3])
}

/// Factors the symmetric positive definite `a` (`n x n`, row-major, its lower triangle read)
/// in place into its lower Cholesky factor `L` (`a = L L^T`), the diagonal holding `1 / L_jj`
/// (so the solve multiplies). `Err` names the first pivot that is not positive.
pub fn cholesky_in_place(a: &mut [f64], n: usize) -> Result<(), usize> {
    debug_assert!(a.len() >= n * n);
    for j in 0..n {
        let (above, rest) = a.split_at_mut(j * n);
        let row_j = &mut rest[..n];
        // Row j's entries left of the diagonal, from the rows above.
        for k in 0..j {
            let row_k = &above[k * n..k * n + k];
            let s = row_j[k] - dot(&row_j[..k], row_k);
            row_j[k] = s * above[k * n + k];
        }
        let d = row_j[j] - dot(&row_j[..j], &row_j[..j]);
        if !(d > 0.0) {
            return Err(j);
        }
        row_j[j] = 1.0 / d.sqrt();
    }
    Ok(())
}

/// Solves `L L^T x = b` in place (`b` becomes `x`) with the factor of [`cholesky_in_place`].
pub fn cholesky_solve(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let s = b[i] - dot(&l[i * n..i * n + i], &b[..i]);
        b[i] = s * l[i * n + i];
    }
    for i in (0..n).rev() {
        let bi = b[i] * l[i * n + i];
        b[i] = bi;
        for k in 0..i {
            b[k] -= l[i * n + k] * bi;
        }
    }
}

/// Why the forward dynamics has no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum DynamicsError {
    /// The mass matrix is not positive definite: this coordinate moves no mass.
    Singular(usize),
    /// A number in or out is not finite.
    NotFinite,
}

/// The generalized acceleration `a` into `data.acc` (and `M`, `h` into `data.mass`,
/// `data.bias`) for the base at `world_from_base` moving at `v_base`, the joints at `q`, `dq`,
/// and the generalized force `tau` (`nv`: the wrench on the base in base coordinates, force
/// then moment, then the joints' efforts).
pub fn forward_dynamics(
    vehicle: &Vehicle,
    data: &mut Data,
    world_from_base: &Pose,
    q: &[f64],
    v_base: &Motion,
    dq: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    super::dynamics_kinematics(vehicle, data, world_from_base, q);
    crba_after_fk(vehicle, data);
    bias_after_fk(vehicle, data, v_base, dq);
    let nv = data.nv;
    data.chol.copy_from_slice(&data.mass);
    cholesky_in_place(&mut data.chol, nv).map_err(DynamicsError::Singular)?;
    for k in 0..nv {
        data.acc[k] = tau[k] - data.bias[k];
    }
    cholesky_solve(&data.chol, nv, &mut data.acc);
    if data.acc.iter().all(|a| a.is_finite()) {
        Ok(())
    } else {
        Err(DynamicsError::NotFinite)
    }
}

/// Whether the mass matrix is positive definite at the joints' rest positions: `Err` says
/// which coordinate moves no mass.
pub fn check_mass_matrix(vehicle: &Vehicle) -> Result<(), String> {
    let mut data = Data::new(vehicle);
    let q = vehicle.rest_positions();
    let nv = data.nv;
    forward_kinematics(vehicle, &mut data, &Pose::identity(), &q);
    crba_after_fk(vehicle, &mut data);
    if data.mass.iter().any(|m| !m.is_finite()) {
        return Err("the mass matrix is not finite (a link's mass or inertia is too large)".into());
    }
    data.chol.copy_from_slice(&data.mass);
    match cholesky_in_place(&mut data.chol, nv) {
        Ok(()) => Ok(()),
        Err(k) if k < 6 => Err("the vehicle has no mass: its base cannot be accelerated".into()),
        Err(k) => {
            let b = &vehicle.bodies[k - 6 + 1];
            Err(format!(
                "joint \"{}\" moves no mass or inertia (link \"{}\" and the links after it have none about its axis): its acceleration is undefined; give the links their inertials, or make the joint fixed",
                b.joint, b.link
            ))
        }
    }
}
