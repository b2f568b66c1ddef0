//! # hugmb-numerics
//!
//! The small numerical pieces that several hugmb crates share, in one home
//! below them all instead of borrowed sideways between domain crates
//! (issue 13): the seeded noise of the simulated sensors (the control loop's
//! and the vehicle's depth sensor) and the Dormand-Prince 5(4) tableau of
//! every adaptive integrator (the mechanism's dynamics and the vehicle's), and
//! the least-squares circle of a trajectory (the turning radius of the 6-DOF
//! vehicle's manoeuvres and of the 2D CFD's free-running turn).
//! `no_std`, no allocator: it builds for the vehicle's Cortex-M4F.
//!
//! | module | what |
//! |---|---|
//! | [`rng`] | xorshift64* uniforms and Box-Muller normals, reproducible for a seed |
//! | [`dormand_prince`] | the nodes, stage matrix and 5th/4th-order weights |
//! | [`circle`] | the least-squares circle of a trajectory (turning radius) |

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod circle;
pub mod dormand_prince;
pub mod rng;

pub use rng::Rng;
