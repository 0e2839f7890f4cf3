//! Payload pick (attach) and place (detach) on the plant state.
//!
//! The payload is a point mass at the tip of link 2 while carried (`docs/model.md`, the paper's
//! section 3.2). Picking a payload at rest in the world conserves the generalized momentum,
//! `M_after(q) dq_after = M_before(q) dq_before` (a perfectly inelastic grasp); placing it
//! keeps `dq` continuous.

use crate::dynamics::Multibody;
use crate::frames::Vec3;
use crate::plant::PlantState;
use nalgebra::SVector;

/// Why a pick or place was refused. The state is left unchanged.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PayloadError {
    /// The gripper already holds a payload.
    #[error("the gripper already holds a payload of {0} kg")]
    AlreadyHolding(f64),
    /// Nothing to place.
    #[error("the gripper holds no payload")]
    NothingHeld,
    /// The mass is not allowed.
    #[error("payload mass must be a finite number > 0 kg, got {0}")]
    BadMass(f64),
    /// The gripper is too far from the payload.
    #[error(
        "the gripper is {distance_m:.3} m from the payload; a pick needs it within {tolerance_m:.3} m"
    )]
    TooFar {
        /// Gripper to payload, m.
        distance_m: f64,
        /// Allowed, m.
        tolerance_m: f64,
    },
    /// The state is stopped.
    #[error("the simulation is stopped ({0})")]
    Stopped(String),
    /// The vehicle is tipped over (its attitude on SO(3)): no grasp.
    #[error("the vehicle is tipped over (pitch {0:.1} deg): no pick while tumbling")]
    Tumbling(f64),
    /// The mass matrix could not be factored (non-finite state).
    #[error("the mass matrix is singular at this state")]
    Singular,
}

/// Attach a payload of `mass_kg` at the gripper, conserving the generalized momentum.
pub fn attach(mb: &Multibody, state: &mut PlantState, mass_kg: f64) -> Result<(), PayloadError> {
    if !state.status.is_running() {
        return Err(PayloadError::Stopped(format!("{:?}", state.status)));
    }
    if state.payload_kg > 0.0 {
        return Err(PayloadError::AlreadyHolding(state.payload_kg));
    }
    if !(mass_kg.is_finite() && mass_kg > 0.0) {
        return Err(PayloadError::BadMass(mass_kg));
    }
    if state.so3.is_some() {
        return Err(PayloadError::Tumbling(state.q[4].to_degrees()));
    }
    let p_before = mb.generalized_momentum(&state.q, &state.dq, 0.0);
    let m_after = mb.mass_matrix(&state.q, mass_kg);
    let dq_after: SVector<f64, 8> = m_after
        .cholesky()
        .ok_or(PayloadError::Singular)?
        .solve(&p_before);
    state.dq.copy_from_slice(dq_after.as_slice());
    state.payload_kg = mass_kg;
    Ok(())
}

/// Release the payload where the gripper is; `dq` is kept. Returns the payload's mass and its
/// world position.
pub fn detach(mb: &Multibody, state: &mut PlantState) -> Result<(f64, Vec3), PayloadError> {
    if state.payload_kg <= 0.0 {
        return Err(PayloadError::NothingHeld);
    }
    let mass = state.payload_kg;
    let at = mb.geometry.link_poses(&state.q).world_from_ee.translation;
    state.payload_kg = 0.0;
    Ok((mass, at))
}

/// A payload in the world: resting somewhere, or carried.
#[derive(Clone, Debug, PartialEq)]
pub struct Payload {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Where it rests (or where it was picked, while carried), m.
    pub position_world_m: Vec3,
    /// Whether the gripper holds it.
    pub carried: bool,
}

impl Payload {
    /// A payload resting at `position_world_m`.
    pub fn resting(mass_kg: f64, position_world_m: Vec3) -> Self {
        Self {
            mass_kg,
            position_world_m,
            carried: false,
        }
    }

    /// Pick it if the gripper is within `tolerance_m` of it.
    pub fn pick(
        &mut self,
        mb: &Multibody,
        state: &mut PlantState,
        tolerance_m: f64,
    ) -> Result<(), PayloadError> {
        let ee = mb.geometry.link_poses(&state.q).world_from_ee.translation;
        let distance_m = (ee - self.position_world_m).norm();
        if !(distance_m <= tolerance_m) {
            return Err(PayloadError::TooFar {
                distance_m,
                tolerance_m,
            });
        }
        attach(mb, state, self.mass_kg)?;
        self.carried = true;
        Ok(())
    }

    /// Place it where the gripper is.
    pub fn place(&mut self, mb: &Multibody, state: &mut PlantState) -> Result<(), PayloadError> {
        if !self.carried {
            return Err(PayloadError::NothingHeld);
        }
        let (_, at) = detach(mb, state)?;
        self.position_world_m = at;
        self.carried = false;
        Ok(())
    }

    /// Where it is now: at the gripper while carried.
    pub fn current_position(&self, mb: &Multibody, state: &PlantState) -> Vec3 {
        if self.carried {
            mb.geometry.link_poses(&state.q).world_from_ee.translation
        } else {
            self.position_world_m
        }
    }
}
