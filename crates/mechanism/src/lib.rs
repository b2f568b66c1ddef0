//! # hugmb-mechanism
//!
//! Kinematics of the 2RSS-PU movable-bow mechanism (MBM) of the hybrid
//! underwater glider with a movable bow: two crank-driven RSS branches and a
//! central prismatic-universal branch (Sect. 3 of the paper).
//!
//! `no_std`, no allocator, `f64` throughout, SI units and radians. With the
//! `std` feature the platform's maths routines replace libm's; nothing else
//! changes.
//!
//! | module | paper | what |
//! |---|---|---|
//! | [`geometry`] | Sect. 3.2, Fig 15 | structural parameters, validation |
//! | [`closure`] | Eqs 3-1..3-11 | joint positions, closure residuals, partials |
//! | [`ik`] | Sect. 3.2.1 | closed-form inverse kinematics, both assembly modes |
//! | `batch` (feature `simd`) | Sect. 3.2.1 | the same IK four poses to a SIMD vector, for batches |
//! | [`fk`] | Sect. 3.2.2, Eqs 3-12, 3-13 | exact coupled FK (Newton) and the planar version |
//! | [`velocity`] | Sect. 3.2.5, Eqs 3-16, 3-17 | I, I^-1, condition, singularities; printed Eq 3-16 |
//! | [`range`] | Sect. 3.2.3, Eq 3-14 | dead centres, transmission angle, safe drive range |
//! | [`workspace`] | Sect. 3.2.4, 4.2.1, Eq 3-15 | attitude workspace, Phase I/II, apex M |
//! | [`motion`] | Sect. 3.2.5 (s fixed), beyond the paper | second-order kinematics for the dynamics |
//!
//! Scope: kinematics only (up to accelerations). Dynamics, control and the vehicle live in other
//! crates of the workspace.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

#[cfg(feature = "simd")]
pub mod batch;
pub mod closure;
pub mod error;
pub mod fk;
pub mod geometry;
pub mod ik;
mod math;
pub mod motion;
pub mod range;
pub mod velocity;
pub mod workspace;

pub use closure::{
    Attitude, ClosureState, Drive, Vec3, closure_residuals, closure_state, joint_positions,
};
pub use error::{GeometryError, KinematicsError, Param, Singularity};
pub use fk::{FkOptions, forward, forward_from, forward_planar, planar_alpha, planar_beta};
pub use geometry::{Geometry, GeometryParams};
pub use ik::{Assembly, BranchRoots, inverse, inverse_assembly, inverse_roots};
pub use math::deg;
pub use motion::{BowRotation, CrankEnd, Motion};
pub use range::{
    Bound, DeadCentreCase, DesignLimits, DrivingRange, OverStroke, PlanarFourBar, RangeError,
    TransmissionExtreme, TransmissionPoint, driving_range, min_gamma_over_stroke,
};
pub use velocity::{
    Jacobian, Mat2, condition_number, corrected_eq316, inverse2, jacobian, jacobian_at,
    printed_eq316,
};
pub use workspace::{AxisReach, DriveBox, Phase, apex, axis_reach, map_grid, phase_of};
