//! # hugmb-cfd
//!
//! Virtual captive tests of the glider's hull with its deflected bow on
//! OpenFOAM (v1912, Debian's `openfoam`): the paper's Sect. 2.1 computed its
//! Fig 5 loads with Fluent and k-omega SST; this crate writes the same kind
//! of steady RANS case from the design (or from any closed STL), runs
//! OpenFOAM's applications as subprocesses (serial or under MPI), judges
//! convergence from the force history, and parses the loads into SI body
//! axes. Nothing on board depends on it.
//!
//! | module | what |
//! |---|---|
//! | [`case`] | the case writer: body (design hull or STL), inflow, mesh levels, dictionaries from `templates/` |
//! | [`run`] | the runner: environment, steps, logs, FATAL lines, convergence, results |
//! | [`parse`] | OpenFOAM's output: force histories, y+, cell counts, residuals |
//! | [`section`] | the hull's 2D section in the plane of beta (planform prisms for the 2D route: snappy slab, extrudeMesh) |
//! | [`sweep`] | manifests, resumable sweeps (mesh shared, warm starts), collect, Slurm export |
//! | [`template`] | the `{{key}}` renderer of the dictionaries |
//! | [`field`] | a 2D case's fields from foamToVTK, sampled on a grid for drawing |
//! | [`freeturn`] | the 2D section running free (sixDoFRigidBodyMotion, the whole mesh moving): trajectory, circle fit |
//! | [`plugin`] | the body-fixed thrust restraint (libhugmbThrust.so): source, build against v1912's headers |
//! | [`flow2d`] | 2D unsteady flows on overset meshes (overPimpleDyMFoam): mesh writer, the cylinder validation, shedding analysis |
//! | [`axisym`] | the SUBOFF hull on a wedge with its wall resolved: the 3D pipeline's mesh and wall function separated from the model |
//! | [`plate`] | a flat plate: the wall treatments of nu_t (resolved, nutk, Spalding) against one another and the plate lines |
//! | [`wall`] | where a finished case's friction acts along the hull: local C_f and y+ from the nose to the tail |
//! | [`urans`] | a steady 3D case continued in time (pimpleFoam): is the steady answer one? Loads averaged over a window, a settle test |
//! | [`gci`](mod@gci) | grid convergence: Richardson extrapolation and the GCI (Celik et al. 2008) |
//!
//! Units: SI and radians inside; the far-field velocity is the water's
//! velocity relative to the body, -(u, v, w).

#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod axisym;
pub mod case;
pub mod error;
pub mod field;
pub mod flow2d;
pub mod freeturn;
pub mod gci;
pub mod parse;
pub mod plate;
pub mod plugin;
pub mod run;
pub mod section;
mod steady;
pub mod suboff;
pub mod sweep;
pub mod template;
pub mod urans;
pub mod wall;

pub use case::{Body, CaseSpec, Freestream, Inflow, Lattice, MeshLevel, WallFunction};
pub use error::CfdError;
pub use run::{CaseResult, Criterion, RunOptions, run_case};
