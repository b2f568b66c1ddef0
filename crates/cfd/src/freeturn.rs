//! The free-running turn of the hull's 2D section (the paper's Sect. 2.3,
//! Figs 9-12): the section with its bow fixed at beta, released at speed in
//! still water, moving in surge, sway and yaw under its own hydrodynamic
//! loads (OpenFOAM's sixDoFRigidBodyMotion, pimpleFoam, k-omega SST); its
//! trajectory, heading and fitted turning radius.
//!
//! How the motion is computed (a departure from the paper's overset mesh,
//! with the reason): the whole mesh of the section (the same one the fixed
//! 2D section runs on, [`crate::section`]) moves rigidly with the body
//! (`innerDistance` beyond the domain, every outer face moving with it), so
//! nothing is interpolated between meshes and the domain need not contain
//! the circle. The far field is still water: the velocity is zero where
//! water enters (relative to the moving faces) and free where it leaves,
//! the pressure zero. The coupling of the fluid and the body is iterated
//! within each step (three outer correctors, the mesh moved in each,
//! acceleration relaxation 0.4): the neutrally buoyant 2D body's added mass
//! exceeds its mass, which an explicit coupling would not survive.
//!
//! The body (an assumption: the paper gives none): the section as a
//! neutrally buoyant prism, mass rho A per metre of span and yaw inertia
//! rho J about its centroid, A and J the area and polar second moment of
//! the planform (the union of bow, body and wings, [`mass_properties`]).
//!
//! Propulsion (the paper says only that the foreground mesh starts at
//! 0.5 m/s; its trajectories are circles run at a steady speed, and its Fig
//! 12a varies that speed, so its speed was held): [`Propulsion::Thrust`], a
//! propeller on the body axis (the project's restraint `hugmbThrust`,
//! [`crate::plugin`]; its line is the shaft line y = 0, at the centre of
//! mass's station, so a centre of mass that a turned bow moves off the
//! axis feels its moment) whose thrust is the straight-running drag at the set
//! speed plus a proportional hold of the surge speed,
//! T = max(0, D0 (V/V0)^2 + K (V - u)), D0 the 2D section's own drag at
//! beta = 0 ([`STRAIGHT_DRAG_N_PER_M`], the committed CFD result), K = 2
//! D0 / V (as stiff again as the drag's own speed dependence). Or
//! [`Propulsion::None`]: the paper's words taken literally, a coast.
//!
//! The start: the body at the set speed in water at rest (the paper's
//! initial condition), an impulsive start that hands part of its momentum
//! to the added mass at once (at beta = -30 deg the first step leaves
//! 0.231 of the 0.5 m/s: a coast starts from there); the fit ignores the
//! first quarter turn.
//!
//! The turning radius: Kasa's circle ([`hugmb_numerics::circle`]) through
//! the centre of mass over the last whole turn of the heading (360 deg),
//! once the heading has turned [`TRANSIENT_DEG`] beyond its start; the run
//! stops once the last three whole turns' radii agree within [`CIRCLE_TOL`]
//! of the last ([`settled_turns`]; two until session 11, which stopped
//! turns that were still opening slowly: the body sheds vortices and
//! wobbles about its circle, the fit's residual says by how much; a turn
//! still tightening changes from turn to turn). A
//! run that ends sooner is fitted over what it has, and says so
//! (`converged_circle: false`, `heading_fitted_deg`). A turn whose
//! direction reverses (the heading coming back by more than a quarter turn
//! from its furthest value: the 2D section's own shedding can flip it) is
//! fitted only after its last reversal, and the result counts them.

use crate::case::{Body, CaseSpec, DEFAULT_MAX_ITER, Inflow, MeshLevel};
use crate::error::CfdError;
use crate::parse::{self, ForceSample};
use crate::run;
use crate::section::{Polygon, SPAN, planform};
use crate::template::render;
use hugmb_hydro::HullParams;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

macro_rules! tpl {
    ($name:literal) => {
        (
            $name,
            include_str!(concat!("../templates/freeturn/", $name)),
        )
    };
}

const CONTROL: (&str, &str) = tpl!("controlDict");
const SOLUTION: (&str, &str) = tpl!("fvSolution");
const DYNAMIC: (&str, &str) = tpl!("dynamicMeshDict");
const U: (&str, &str) = tpl!("U");
const P: (&str, &str) = tpl!("p");
const DISPLACEMENT: (&str, &str) = tpl!("pointDisplacement");

/// The file beside a free-turn case that describes it.
pub const INFO_FILE: &str = "hugmb-freeturn.json";
/// The result a finished run writes into its case.
pub const RESULT_FILE: &str = "free-turn-result.json";
/// The trajectory a run writes into its case.
pub const TRAJECTORY_FILE: &str = "trajectory.csv";

/// The 2D section's drag per metre of span in straight running at
/// [`STRAIGHT_DRAG_SPEED_M_S`], N/m: the committed result of the fixed
/// section at beta = 0 (coarse mesh; designs/cfd/section-sweep-results,
/// case `aoa+0.0_ss+0.0_a+0.0_b+0.0_s+0.0_v0.500_coarse_2d`, `drag_N`).
pub const STRAIGHT_DRAG_N_PER_M: f64 = 289.326_310_747_023_8;
/// The speed of [`STRAIGHT_DRAG_N_PER_M`], m/s.
pub const STRAIGHT_DRAG_SPEED_M_S: f64 = 0.5;
/// Heading turned before the fit's window may begin, deg (the impulsive
/// start's transient).
pub const TRANSIENT_DEG: f64 = 90.0;
/// How closely the radii of the last whole turns must agree for a
/// converged circle, as a fraction of the last radius.
pub const CIRCLE_TOL: f64 = 0.02;
/// How many whole turns must agree ([`settled_turns`]).
pub const SETTLED_TURNS: usize = 3;

/// Whether the last [`SETTLED_TURNS`] of these whole turns' radii (oldest
/// first) all lie within [`CIRCLE_TOL`] of the last one. Used by the run's
/// stop and, on the committed runs' recorded radii, by the report.
///
/// ```
/// use hugmb_cfd::freeturn::settled_turns;
/// assert!(settled_turns(&[0.29, 0.318, 0.316, 0.317]));
/// assert!(!settled_turns(&[0.287, 0.294])); // two turns are not enough
/// assert!(!settled_turns(&[0.496, 0.471, 0.470])); // still closing
/// ```
pub fn settled_turns(radii: &[f64]) -> bool {
    let n = radii.len();
    n >= SETTLED_TURNS && {
        let last = radii[n - 1];
        radii[n - SETTLED_TURNS..]
            .iter()
            .all(|r| (r - last).abs() <= CIRCLE_TOL * last)
    }
}

/// What pushes the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Propulsion {
    /// A propeller on the body axis holding the surge speed (see the
    /// module docs).
    Thrust,
    /// None: a coast from the initial speed.
    None,
}

impl Propulsion {
    /// Parses `thrust` or `none`.
    pub fn parse(s: &str) -> Result<Self, CfdError> {
        match s {
            "thrust" => Ok(Propulsion::Thrust),
            "none" => Ok(Propulsion::None),
            _ => Err(CfdError::invalid("propulsion", s, "thrust or none")),
        }
    }

    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            Propulsion::Thrust => "thrust",
            Propulsion::None => "none",
        }
    }
}

/// The mass properties of the 2D body, per metre of span (the frame of the
/// section's mesh: x forward, y starboard, z down, span from z = -1 to 0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MassProperties {
    /// Planform area, m^2.
    pub area_m2: f64,
    /// Mass of the span, kg.
    pub mass_kg: f64,
    /// Centre of mass (x, y, z), m.
    pub centre_of_mass_m: [f64; 3],
    /// Moments of inertia about the axes through the centre of mass (Ixx,
    /// Iyy, Izz), kg m^2; only Izz (yaw) acts in the plane (the product Ixy
    /// of a turned bow does not, under the yaw-only constraint).
    pub inertia_kg_m2: [f64; 3],
}

/// The x intervals where the horizontal line at `y` is inside `poly`
/// (even-odd rule), appended to `out`.
fn crossings(poly: &[[f64; 2]], y: f64, out: &mut Vec<(f64, f64)>) {
    let n = poly.len();
    let mut xs: Vec<f64> = Vec::new();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a[1] <= y) != (b[1] <= y) {
            xs.push(a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
        }
    }
    xs.sort_by(f64::total_cmp);
    out.extend(xs.chunks_exact(2).map(|c| (c[0], c[1])));
}

/// The mass properties of the union of `parts` (overlaps counted once) as a
/// prism of `span` and density `rho`: the plane integrals by scanlines
/// (`rows` of them across the parts' height, exact along x, midpoint rule
/// across).
pub fn mass_properties(parts: &[Polygon], rho: f64, span: f64, rows: usize) -> MassProperties {
    let (mut ylo, mut yhi) = (f64::INFINITY, f64::NEG_INFINITY);
    for p in parts {
        for q in p {
            ylo = ylo.min(q[1]);
            yhi = yhi.max(q[1]);
        }
    }
    let rows = rows.max(8);
    let dy = (yhi - ylo) / rows as f64;
    let (mut a, mut sx, mut sy, mut jxx, mut jyy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut iv: Vec<(f64, f64)> = Vec::new();
    for k in 0..rows {
        let y = ylo + (k as f64 + 0.5) * dy;
        iv.clear();
        for p in parts {
            crossings(p, y, &mut iv);
        }
        iv.sort_by(|u, v| u.0.total_cmp(&v.0));
        // The union of the intervals.
        let mut merged: Vec<(f64, f64)> = Vec::new();
        for &(x0, x1) in &iv {
            match merged.last_mut() {
                Some(last) if x0 <= last.1 => last.1 = last.1.max(x1),
                _ => merged.push((x0, x1)),
            }
        }
        for (x0, x1) in merged {
            let len = x1 - x0;
            a += len * dy;
            sx += 0.5 * (x1 * x1 - x0 * x0) * dy;
            sy += y * len * dy;
            jxx += (x1.powi(3) - x0.powi(3)) / 3.0 * dy;
            jyy += y * y * len * dy;
        }
    }
    let (cx, cy) = if a > 0.0 {
        (sx / a, sy / a)
    } else {
        (0.0, 0.0)
    };
    let m = rho * a * span;
    // Second moments about the centroid.
    let ixx_plane = jxx - a * cx * cx;
    let iyy_plane = jyy - a * cy * cy;
    let across = m * span * span / 12.0;
    MassProperties {
        area_m2: a,
        mass_kg: m,
        centre_of_mass_m: [cx, cy, -0.5 * span],
        inertia_kg_m2: [
            rho * span * iyy_plane + across,
            rho * span * ixx_plane + across,
            rho * span * (ixx_plane + iyy_plane),
        ],
    }
}

/// A free-running turn to write.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeTurn {
    /// The hull (its `bow_ratio` is the paper's L_B / L of Fig 12b).
    pub hull: HullParams,
    /// The bow's fixed beta, rad.
    pub beta: f64,
    /// The initial (and held) speed, m/s.
    pub speed: f64,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// What pushes the body.
    pub propulsion: Propulsion,
    /// End of the run, s (it stops sooner once it has fitted a whole turn).
    pub end_time_s: f64,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu: f64,
}

/// What a written free-turn case is (its [`INFO_FILE`]).
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FreeTurnInfo {
    /// `free-turn`.
    pub kind: String,
    /// The bow's beta, deg.
    pub beta_deg: f64,
    /// Initial (and held) speed, m/s.
    pub speed_m_s: f64,
    /// The bow's share of the length, L_B / L.
    pub bow_ratio: f64,
    /// Body length, m.
    pub length_m: f64,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// What pushes the body.
    pub propulsion: Propulsion,
    /// Thrust at the set speed, N per metre of span (0 without propulsion).
    pub thrust_N: f64,
    /// The speed hold's gain, N s/m per metre of span.
    pub speed_gain_N_s_m: f64,
    /// The body's mass properties.
    pub mass: MassProperties,
    /// End of the run, s.
    pub end_time_s: f64,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu: f64,
    /// Thickness of the 2D mesh, m.
    pub span_m: f64,
    /// The wall patches.
    pub walls: Vec<String>,
}

fn g(x: f64) -> String {
    format!("{x:.9e}")
}

impl FreeTurn {
    /// Checks every value, naming the field.
    pub fn validate(&self) -> Result<(), CfdError> {
        if !(self.beta.abs() <= 45f64.to_radians()) {
            return Err(CfdError::invalid(
                "beta_deg",
                self.beta.to_degrees(),
                "-45 to 45 deg",
            ));
        }
        if !(self.speed > 0.0 && self.speed <= 5.0) {
            return Err(CfdError::invalid(
                "speed_m_s",
                self.speed,
                "0 < speed <= 5 m/s",
            ));
        }
        check_end(self.end_time_s)?;
        crate::case::check_fluid(self.rho, self.nu)?;
        self.hull
            .validated()
            .map_err(|e| CfdError::invalid("hull", e.to_string(), "a valid hull"))?;
        Ok(())
    }

    /// Thrust at the set speed and the speed hold's gain (N/m and N s/m
    /// per metre of span; zero without propulsion).
    pub fn thrust(&self) -> (f64, f64) {
        match self.propulsion {
            Propulsion::None => (0.0, 0.0),
            Propulsion::Thrust => {
                let t = STRAIGHT_DRAG_N_PER_M * (self.speed / STRAIGHT_DRAG_SPEED_M_S).powi(2);
                (t, 2.0 * t / self.speed)
            }
        }
    }

    /// The body's mass properties.
    pub fn mass(&self) -> MassProperties {
        let parts: Vec<Polygon> = planform(&self.hull, self.beta, 160)
            .into_iter()
            .map(|(_, p)| p)
            .collect();
        mass_properties(&parts, self.rho, SPAN, 4000)
    }

    /// The fixed section this turn starts from (its mesh and turbulence
    /// settings).
    fn section_case(&self) -> CaseSpec {
        CaseSpec {
            body: Body::section(&self.hull, self.beta),
            inflow: Inflow {
                speed: self.speed,
                aoa: 0.0,
                sideslip: 0.0,
                pitch_rate: 0.0,
                yaw_rate: 0.0,
            },
            rho: self.rho,
            nu: self.nu,
            mesh: self.mesh,
            max_iter: DEFAULT_MAX_ITER,
            np: 1,
            freestream: crate::Freestream::Decaying,
            wall: crate::WallFunction::Nutk,
            lattice: crate::Lattice::Offset,
        }
    }

    /// The case's description.
    pub fn info(&self) -> FreeTurnInfo {
        let (thrust, gain) = self.thrust();
        FreeTurnInfo {
            kind: "free-turn".into(),
            // Degrees as given (the radians' round trip rounded off).
            beta_deg: (self.beta.to_degrees() * 1e9).round() / 1e9,
            speed_m_s: self.speed,
            bow_ratio: self.hull.bow_ratio,
            length_m: self.hull.length,
            mesh: self.mesh,
            propulsion: self.propulsion,
            thrust_N: thrust,
            speed_gain_N_s_m: gain,
            mass: self.mass(),
            end_time_s: self.end_time_s,
            rho: self.rho,
            nu: self.nu,
            span_m: SPAN,
            walls: self.section_case().body.parts,
        }
    }

    /// The case's text files, (relative path, content): the section's mesh
    /// steps and turbulence fields, and the free run's own fields, motion
    /// and controls.
    pub fn files(&self) -> Result<Vec<(PathBuf, String)>, CfdError> {
        self.validate()?;
        let sec = self.section_case();
        let info = self.info();
        let l = self.hull.length;
        let walls = info.walls.join("|");
        let own = [
            "0/U",
            "0/p",
            "system/controlDict",
            "system/fvSolution",
            "Allrun",
            crate::case::INFO_FILE,
        ];
        let mut files: Vec<(PathBuf, String)> = sec
            .files()?
            .into_iter()
            .filter(|(p, _)| !own.iter().any(|o| p == Path::new(o)))
            .collect();
        let m = &info.mass;
        let c = m.centre_of_mass_m;
        let restraint = match self.propulsion {
            Propulsion::Thrust => format!(
                "    propeller\n    {{\n        sixDoFRigidBodyMotionRestraint hugmbThrust;\n        direction       (1 0 0);\n        position        ({} 0 {});\n        thrust          {};\n        speed           {};\n        gain            {};\n    }}",
                g(c[0]),
                g(c[2]),
                g(info.thrust_N),
                g(self.speed),
                g(info.speed_gain_N_s_m)
            ),
            Propulsion::None => "    // no propulsion: a coast".into(),
        };
        let libs = match self.propulsion {
            Propulsion::Thrust => format!(
                "(sixDoFRigidBodyMotion \"plugin/{}\")",
                crate::plugin::LIBRARY
            ),
            Propulsion::None => "(sixDoFRigidBodyMotion)".into(),
        };
        let lu = l / self.speed;
        files.push((
            PathBuf::from("constant/dynamicMeshDict"),
            render(
                DYNAMIC.0,
                DYNAMIC.1,
                &[
                    ("libs", libs),
                    ("patches", info.walls.join(" ")),
                    ("inner", g(1000.0 * l)),
                    ("outer", g(1001.0 * l)),
                    ("mass", g(m.mass_kg)),
                    ("cx", g(c[0])),
                    ("cy", g(c[1])),
                    ("cz", g(c[2])),
                    ("ixx", g(m.inertia_kg_m2[0])),
                    ("iyy", g(m.inertia_kg_m2[1])),
                    ("izz", g(m.inertia_kg_m2[2])),
                    ("speed", g(self.speed)),
                    ("rho", g(self.rho)),
                    ("restraints", restraint),
                ],
            )?,
        ));
        files.push((
            PathBuf::from("system/controlDict"),
            render(
                CONTROL.0,
                CONTROL.1,
                &[
                    ("end_time", g(self.end_time_s)),
                    ("dt", g(0.001 * lu)),
                    ("max_dt", g(0.01 * lu)),
                    ("write_interval", g(2.0 * lu)),
                    ("patches", info.walls.join(" ")),
                    ("rho", g(self.rho)),
                ],
            )?,
        ));
        files.push((PathBuf::from("system/fvSolution"), SOLUTION.1.to_string()));
        for (name, t) in [("U", U), ("p", P), ("pointDisplacement", DISPLACEMENT)] {
            files.push((
                PathBuf::from("0").join(name),
                render(t.0, t.1, &[("walls", walls.clone())])?,
            ));
        }
        let allrun = "#!/bin/sh\n# The steps of this case, as `hugmb cfd free-turn` runs them (it also stops\n\
             # the solver once its last three whole turns agree). Debian's OpenFOAM needs WM_PROJECT_DIR.\n\
             cd \"${0%/*}\" || exit 1\nexport WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}\n\
             (cd mesh3d && blockMesh > log.blockMesh 2>&1 &&\n \
             surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1 &&\n \
             snappyHexMesh -overwrite > log.snappyHexMesh 2>&1) || exit 1\n\
             extrudeMesh > log.extrudeMesh 2>&1 || exit 1\n\
             createPatch -overwrite > log.createPatch 2>&1 || exit 1\n\
             checkMesh > log.checkMesh 2>&1\n\
             pimpleFoam > log.pimpleFoam 2>&1 || exit 1\n";
        files.push((PathBuf::from("Allrun"), allrun.to_string()));
        let json = serde_json::to_string_pretty(&info).map_err(|e| CfdError::Template {
            template: INFO_FILE.into(),
            what: e.to_string(),
        })?;
        files.push((PathBuf::from(INFO_FILE), json + "\n"));
        Ok(files)
    }

    /// Writes the case into `dir`; a thrust case gets a copy of the plugin
    /// `plugin` (from [`crate::plugin::build`]) in its `plugin/`.
    pub fn write(&self, dir: &Path, plugin: Option<&Path>) -> Result<FreeTurnInfo, CfdError> {
        let files = self.files()?;
        if self.propulsion == Propulsion::Thrust && plugin.is_none() {
            return Err(CfdError::invalid(
                "plugin",
                "none",
                "a built libhugmbThrust.so for a thrust case (hugmb cfd plugin builds it)",
            ));
        }
        for (rel, text) in &files {
            let p = dir.join(rel);
            if let Some(parent) = p.parent() {
                std::fs::create_dir_all(parent).map_err(|e| CfdError::io(parent, e))?;
            }
            std::fs::write(&p, text).map_err(|e| CfdError::io(&p, e))?;
        }
        if let (Propulsion::Thrust, Some(lib)) = (self.propulsion, plugin) {
            let d = dir.join("plugin");
            std::fs::create_dir_all(&d).map_err(|e| CfdError::io(&d, e))?;
            let to = d.join(crate::plugin::LIBRARY);
            std::fs::copy(lib, &to).map_err(|e| CfdError::io(&to, e))?;
        }
        Ok(self.info())
    }
}

/// Reads a free-turn case's [`FreeTurnInfo`].
pub fn info(case: &Path) -> Result<FreeTurnInfo, CfdError> {
    run::read_json(&case.join(INFO_FILE))
}

/// The end time's range, naming the field.
fn check_end(end_time_s: f64) -> Result<(), CfdError> {
    if end_time_s > 0.0 && end_time_s <= 3600.0 {
        Ok(())
    } else {
        Err(CfdError::invalid(
            "end_time_s",
            end_time_s,
            "0 < end <= 3600 s",
        ))
    }
}

/// A Slurm job for a written free-turn case (`job.sh` in the case): one
/// task of `np` MPI ranks that runs `hugmb cfd free-turn` on the case with
/// `flags` (the command line's own, so the job resumes this case and
/// refuses another). A run cut by the time limit resumes from its latest
/// written time when the job is submitted again; a finished one stops at
/// once.
pub fn slurm_job(flags: &str, np: u32) -> String {
    let np = np.max(1);
    format!(
        "#!/bin/bash\n\
         # hugmb free-running turn: one task, {np} MPI rank(s). Submit from this folder: sbatch job.sh\n\
         # Resubmit after a time limit: the run resumes from its latest written time.\n\
         # The propeller restraint (constant/libhugmbThrust*.so) was built against OpenFOAM\n\
         # v1912's headers; on another installation rebuild it (hugmb cfd plugin) and copy it here.\n\
         #SBATCH --job-name=hugmb-free-turn\n\
         #SBATCH --ntasks={np}\n\
         #SBATCH --time=24:00:00\n\
         #SBATCH --output=slurm-%j.out\n\
         set -euo pipefail\n\
         cd \"${{SLURM_SUBMIT_DIR:-$(dirname \"$0\")}}\"\n\
         hugmb cfd free-turn {flags} --np \"${{SLURM_NTASKS:-{np}}}\" --out . --json > free-turn.json\n"
    )
}

/// Moves a written case's end time (a longer or shorter run of it).
pub fn set_end(case: &Path, end_time_s: f64) -> Result<(), CfdError> {
    check_end(end_time_s)?;
    let mut i = info(case)?;
    i.end_time_s = end_time_s;
    crate::sweep::write_json_atomic(&case.join(INFO_FILE), &i)
}

/// One time step of the body's motion (the mesh's frame: x forward at the
/// start, y to starboard; heading about z, down).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionSample {
    /// Time, s.
    pub t_s: f64,
    /// Centre of mass (x, y), m.
    pub position_m: [f64; 2],
    /// Heading, rad, unwrapped (continuous through whole turns).
    pub heading_rad: f64,
    /// Velocity of the centre of mass (x, y), m/s, ground axes.
    pub velocity_m_s: [f64; 2],
    /// Yaw rate, rad/s.
    pub yaw_rate_rad_s: f64,
}

impl MotionSample {
    /// The velocity in body axes (u forward, v starboard), m/s.
    pub fn body_velocity(&self) -> [f64; 2] {
        let (s, c) = self.heading_rad.sin_cos();
        let [vx, vy] = self.velocity_m_s;
        [c * vx + s * vy, -s * vx + c * vy]
    }
}

/// The body's motion, from the `sixDoFRigidBodyState` function object
/// (`postProcessing/sixDoFRigidBodyState/<start>/sixDoFRigidBodyState*.dat`:
/// time, centre of rotation, centre of mass, rotation angles in degrees,
/// velocity, angular velocity in deg/s), merged over restarts as the force
/// histories are, the heading unwrapped.
pub fn motion_history(case: &Path) -> Result<Vec<MotionSample>, CfdError> {
    let rows = parse::restart_rows(case, "sixDoFRigidBodyState", "sixDoFRigidBodyState")?;
    let mut out: Vec<MotionSample> = Vec::with_capacity(rows.len());
    let mut last: Option<(f64, f64)> = None; // (wrapped deg, unwrapped rad)
    for r in rows.iter().filter(|r| r.len() >= 16) {
        let wrapped = r[9];
        let heading = match last {
            None => wrapped.to_radians(),
            Some((w0, h0)) => {
                let d = (wrapped - w0 + 540.0).rem_euclid(360.0) - 180.0;
                h0 + d.to_radians()
            }
        };
        last = Some((wrapped, heading));
        out.push(MotionSample {
            t_s: r[0],
            position_m: [r[4], r[5]],
            heading_rad: heading,
            velocity_m_s: [r[10], r[11]],
            yaw_rate_rad_s: r[15].to_radians(),
        });
    }
    Ok(out)
}

/// The turn fitted to a trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TurnFit {
    /// Radius of the circle through the centre of mass, m.
    pub turning_radius_m: f64,
    /// Its centre (x, y), m.
    pub centre_m: [f64; 2],
    /// RMS distance of the fitted points from the circle, m (the wobble of
    /// a body that sheds vortices).
    pub circle_residual_m: f64,
    /// The radius fitted to the whole turn before, m, if the run has one.
    pub previous_turn_radius_m: Option<f64>,
    /// The radius of every whole turn after the transient, oldest first
    /// (counted back from the end; the last is `turning_radius_m`).
    pub turn_radii_m: Vec<f64>,
    /// Whether the last three whole turns' radii agree within [`CIRCLE_TOL`]
    /// ([`settled_turns`]).
    pub converged_circle: bool,
    /// The fit's window, s.
    pub fit_window_s: [f64; 2],
    /// Heading turned over the window, deg.
    pub heading_fitted_deg: f64,
    /// Mean speed over the window, m/s.
    pub speed_m_s: f64,
    /// Mean yaw rate over the window, deg/s (positive: to starboard).
    pub yaw_rate_deg_s: f64,
    /// Mean drift angle over the window, deg: the velocity's direction in
    /// body axes, atan2(v, u) (positive: moving to starboard of the
    /// heading).
    pub drift_deg: f64,
    /// Mean speed over mean yaw rate, m (the radius of a steady turn from
    /// the rates alone: a check on the fit); `None` without a mean yaw rate.
    pub radius_from_rates_m: Option<f64>,
    /// Reversals of the turn's direction (by more than [`TRANSIENT_DEG`] of
    /// heading back from a turn's furthest heading) in the whole run; the
    /// fit uses only what followed the last one.
    #[serde(default)]
    pub reversals: u32,
    /// The direction of the fitted turn: `starboard` or `port`.
    #[serde(default)]
    pub turn_direction: String,
}

impl TurnFit {
    /// Whether this fit is of a settled turn: its window is a whole turn
    /// and its last whole turns agree ([`settled_turns`]). What
    /// `converged_circle` records, and what the report asks of runs that
    /// recorded it under the older two-turn rule.
    pub fn settled(&self) -> bool {
        self.heading_fitted_deg >= 359.0 && settled_turns(&self.turn_radii_m)
    }
}

/// Heading turned since the start, deg.
pub fn heading_turned_deg(hist: &[MotionSample]) -> f64 {
    match (hist.first(), hist.last()) {
        (Some(a), Some(b)) => (b.heading_rad - a.heading_rad).to_degrees(),
        _ => 0.0,
    }
}

/// The reversals of the turn's direction in `hist` and where the last turn
/// began: a reversal is the heading coming back by more than
/// [`TRANSIENT_DEG`] from its furthest value in the turn's direction (a
/// wobble of less does not count); the last turn begins at that furthest
/// heading (the run's first sample when there was none).
pub fn reversals(hist: &[MotionSample]) -> (u32, usize) {
    let Some(first) = hist.first() else {
        return (0, 0);
    };
    let lim = TRANSIENT_DEG.to_radians();
    let (mut n, mut begin) = (0_u32, 0_usize);
    // The turn's direction (0 until it has one) and its furthest heading.
    let (mut dir, mut ext, mut at) = (0.0_f64, first.heading_rad, 0_usize);
    for (i, s) in hist.iter().enumerate() {
        let d = s.heading_rad - ext;
        if dir == 0.0 {
            // The first turn begins at the release.
            if d.abs() > lim {
                dir = d.signum();
                ext = s.heading_rad;
                at = i;
            }
            continue;
        }
        if d * dir > 0.0 {
            ext = s.heading_rad;
            at = i;
        } else if -d * dir > lim {
            n += 1;
            begin = at;
            dir = -dir;
            ext = s.heading_rad;
            at = i;
        }
    }
    (n, begin)
}

/// The window of `hist` from the earliest sample after `start` within a
/// whole turn of heading of sample `end` (inclusive), and the heading it
/// spans, deg.
fn whole_turn(hist: &[MotionSample], start: usize, end: usize) -> (usize, f64) {
    let end_h = hist[end].heading_rad;
    let from = (start..=end)
        .find(|&i| (end_h - hist[i].heading_rad).abs().to_degrees() <= 360.0)
        .unwrap_or(start);
    (from, (end_h - hist[from].heading_rad).abs().to_degrees())
}

/// Kasa's circle through the centre of mass over `w`.
fn circle(w: &[MotionSample]) -> Option<hugmb_numerics::circle::CircleFit> {
    let pts: Vec<(f64, f64)> = w
        .iter()
        .map(|s| (s.position_m[0], s.position_m[1]))
        .collect();
    hugmb_numerics::circle::fit_circle(&pts)
}

/// Fits the turn: the last whole turn of the heading after the first
/// [`TRANSIENT_DEG`] (or, short of one, everything after it when that spans
/// at least 30 deg), and the whole turn before it when there is one. The
/// turn is converged when both are whole turns whose radii agree within
/// [`CIRCLE_TOL`]: a body that sheds vortices wobbles about its circle (the
/// residual says by how much), but a turn still tightening or widening
/// changes from one turn to the next. `None` when the heading has not
/// turned that far.
pub fn fit_turn(hist: &[MotionSample]) -> Option<TurnFit> {
    let (reversals, turn_start) = reversals(hist);
    let h0 = hist.get(turn_start)?.heading_rad;
    let turned = |s: &MotionSample| (s.heading_rad - h0).abs().to_degrees();
    let start = turn_start
        + hist[turn_start..]
            .iter()
            .position(|s| turned(s) >= TRANSIENT_DEG)?;
    let end = hist.len() - 1;
    let (from, fitted) = whole_turn(hist, start, end);
    let w = &hist[from..];
    if w.len() < 10 || fitted < 30.0 {
        return None;
    }
    let c = circle(w)?;
    // The whole turns before this one, back to the transient.
    let mut turn_radii = Vec::new();
    let mut to = from;
    while to > start {
        let (i, deg) = whole_turn(hist, start, to);
        if deg < 359.0 || to - i < 10 {
            break;
        }
        match circle(&hist[i..=to]) {
            Some(p) => turn_radii.push(p.radius),
            None => break,
        }
        to = i;
    }
    let previous = turn_radii.first().copied();
    turn_radii.reverse();
    if fitted >= 359.0 {
        turn_radii.push(c.radius);
    }
    // Time-weighted means over the window (the steps are not uniform).
    let span = w[w.len() - 1].t_s - w[0].t_s;
    let mean = |f: &dyn Fn(&MotionSample) -> f64| {
        if span <= 0.0 {
            return f(&w[0]);
        }
        w.windows(2)
            .map(|p| 0.5 * (f(&p[0]) + f(&p[1])) * (p[1].t_s - p[0].t_s))
            .sum::<f64>()
            / span
    };
    let speed = mean(&|s| s.velocity_m_s[0].hypot(s.velocity_m_s[1]));
    let rate = mean(&|s| s.yaw_rate_rad_s);
    let drift = mean(&|s| {
        let [u, v] = s.body_velocity();
        v.atan2(u)
    });
    let mut fit = TurnFit {
        turning_radius_m: c.radius,
        centre_m: [c.centre.0, c.centre.1],
        circle_residual_m: c.rms_residual,
        previous_turn_radius_m: previous,
        turn_radii_m: turn_radii,
        converged_circle: false,
        fit_window_s: [w[0].t_s, hist[end].t_s],
        heading_fitted_deg: fitted,
        speed_m_s: speed,
        yaw_rate_deg_s: rate.to_degrees(),
        drift_deg: drift.to_degrees(),
        radius_from_rates_m: (rate != 0.0).then(|| speed / rate.abs()),
        reversals,
        turn_direction: if rate >= 0.0 { "starboard" } else { "port" }.into(),
    };
    fit.converged_circle = fit.settled();
    Some(fit)
}

/// Whether the run has what it needs: three whole turns after the
/// transient whose radii agree (see [`fit_turn`]).
pub fn has_circled(hist: &[MotionSample]) -> bool {
    heading_turned_deg(hist).abs() >= TRANSIENT_DEG + 360.0 * SETTLED_TURNS as f64
        && fit_turn(hist).is_some_and(|f| f.converged_circle)
}

/// How to run a free turn.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeTurnOptions {
    /// MPI ranks (1: serial).
    pub np: u32,
    /// Whether to stop once the last three whole turns agree.
    pub stop_when_turned: bool,
    /// How often the motion is read.
    pub poll: Duration,
}

impl Default for FreeTurnOptions {
    fn default() -> Self {
        FreeTurnOptions {
            np: 1,
            stop_when_turned: true,
            poll: Duration::from_secs(5),
        }
    }
}

/// What a free-turn run gives (the issue's JSON keys first).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FreeTurnResult {
    /// Fitted turning radius, m (`None` when the heading never turned past
    /// the transient: no turn to fit).
    pub turning_radius_m: Option<f64>,
    /// The radius in body lengths.
    pub turning_radius_body_lengths: Option<f64>,
    /// Flow time simulated, s.
    pub simulated_s: f64,
    /// Cells of the mesh.
    pub cells: u64,
    /// Whether the last three whole turns' radii agree within [`CIRCLE_TOL`]
    /// ([`settled_turns`]).
    pub converged_circle: bool,
    /// RMS residual of the circle fit, m.
    pub circle_residual_m: Option<f64>,
    /// The fit's details.
    pub fit: Option<TurnFit>,
    /// Heading turned since the release, deg (positive: to starboard).
    pub heading_turned_deg: f64,
    /// Speed at the end, m/s.
    pub final_speed_m_s: f64,
    /// The case.
    pub case: FreeTurnInfo,
    /// Time steps in all.
    pub steps: u64,
    /// Time steps of this run.
    pub steps_this_run: u64,
    /// Wall time of this run (meshing included when it meshed), s.
    pub wall_s: f64,
    /// Solver wall time per step of this run, s (`None` when this run took
    /// no step: a finished case run again).
    pub s_per_step: Option<f64>,
    /// MPI ranks of this run.
    pub np: u32,
}

/// The figures of a motion history: the fitted turn, the heading turned
/// (deg), the final speed (m/s) and the time simulated (s).
pub fn summarise(hist: &[MotionSample]) -> (Option<TurnFit>, f64, f64, f64) {
    let speed = hist
        .last()
        .map_or(0.0, |s| s.velocity_m_s[0].hypot(s.velocity_m_s[1]));
    (
        fit_turn(hist),
        heading_turned_deg(hist),
        speed,
        hist.last().map_or(0.0, |s| s.t_s),
    )
}

/// The spacing of [`TRAJECTORY_FILE`]'s rows, s (the solver's steps are a
/// few milliseconds; the motion's fastest wobble takes about a second).
pub const TRAJECTORY_EVERY_S: f64 = 0.05;

/// The trajectory as CSV: time, position, heading, body-axis velocity,
/// speed, yaw rate, and the fluid's loads in body axes (X, Y per metre of
/// span and N about the centre of mass) where the force history has the
/// same step; a row at most every `every_s` (the first and last always).
pub fn trajectory_csv(hist: &[MotionSample], forces: &[ForceSample], every_s: f64) -> String {
    let mut s =
        String::from("t_s,x_m,y_m,heading_deg,u_m_s,v_m_s,speed_m_s,yaw_rate_deg_s,X_N,Y_N,N_Nm\n");
    let mut j = 0;
    let mut kept = f64::NEG_INFINITY;
    for (i, m) in hist.iter().enumerate() {
        if m.t_s - kept < every_s - 1e-12 && i + 1 != hist.len() {
            continue;
        }
        kept = m.t_s;
        while j < forces.len() && forces[j].iter < m.t_s - 1e-9 {
            j += 1;
        }
        let [u, v] = m.body_velocity();
        let loads = forces
            .get(j)
            .filter(|f| (f.iter - m.t_s).abs() <= 1e-9 * m.t_s.abs().max(1.0))
            .map(|f| {
                let (sn, cs) = m.heading_rad.sin_cos();
                let (fx, fy) = (f.force[0], f.force[1]);
                // The moment function object is about the origin: move it
                // to the centre of mass.
                let [x, y] = m.position_m;
                let n = f.moment[2] - (x * fy - y * fx);
                format!(
                    "{:.6},{:.6},{:.6}",
                    cs * fx + sn * fy,
                    -sn * fx + cs * fy,
                    n
                )
            })
            .unwrap_or_else(|| ",,".into());
        s.push_str(&format!(
            "{:.6},{:.6},{:.6},{:.4},{:.6},{:.6},{:.6},{:.4},{}\n",
            m.t_s,
            m.position_m[0],
            m.position_m[1],
            m.heading_rad.to_degrees(),
            u,
            v,
            m.velocity_m_s[0].hypot(m.velocity_m_s[1]),
            m.yaw_rate_rad_s.to_degrees(),
            loads
        ));
    }
    s
}

/// Runs a written free-turn case (meshing it first if it has no mesh,
/// resuming from its latest written time otherwise) until its last three
/// whole turns agree ([`has_circled`]) or its end time, calling
/// `progress(time, end)`; writes
/// [`TRAJECTORY_FILE`] and [`RESULT_FILE`] into the case.
pub fn run_free_turn(
    case: &Path,
    opts: &FreeTurnOptions,
    progress: &mut dyn FnMut(f64, f64),
) -> Result<FreeTurnResult, CfdError> {
    let info = info(case)?;
    run::installation()?;
    if info.propulsion == Propulsion::Thrust
        && !case.join("plugin").join(crate::plugin::LIBRARY).is_file()
    {
        return Err(CfdError::invalid(
            "plugin",
            case.join("plugin").display(),
            "the case's copy of libhugmbThrust.so (write the case again with hugmb cfd free-turn)",
        ));
    }
    let t0 = Instant::now();
    let cells = if run::has_mesh(case) {
        run::cell_count(case)?
    } else {
        run::mesh(case)?
    };
    let np = run::prepare_transient(case, info.end_time_s, opts.np)?;
    let before = motion_history(case).map(|h| h.len()).unwrap_or(0);
    let ts = Instant::now();
    run::watch(case, "pimpleFoam", np, opts.poll, || {
        match motion_history(case) {
            Ok(h) => {
                if let Some(s) = h.last() {
                    progress(s.t_s, info.end_time_s);
                }
                opts.stop_when_turned && has_circled(&h)
            }
            Err(_) => false,
        }
    })?;
    let solver_s = ts.elapsed().as_secs_f64();
    run::reconstruct(case, np)?;
    let hist = motion_history(case)?;
    if hist.is_empty() {
        return Err(CfdError::Parse {
            path: case.join("postProcessing/sixDoFRigidBodyState"),
            what: "the solver wrote no motion".into(),
        });
    }
    let forces = parse::force_history(case, "forces").unwrap_or_default();
    let csv = trajectory_csv(&hist, &forces, TRAJECTORY_EVERY_S);
    crate::sweep::write_atomic(&case.join(TRAJECTORY_FILE), &csv)?;
    let (fit, turned, final_speed, simulated) = summarise(&hist);
    let now = hist.len().saturating_sub(before) as u64;
    let result = FreeTurnResult {
        turning_radius_m: fit.as_ref().map(|f| f.turning_radius_m),
        turning_radius_body_lengths: fit.as_ref().map(|f| f.turning_radius_m / info.length_m),
        simulated_s: simulated,
        cells,
        converged_circle: fit.as_ref().is_some_and(|f| f.converged_circle),
        circle_residual_m: fit.as_ref().map(|f| f.circle_residual_m),
        fit,
        heading_turned_deg: turned,
        final_speed_m_s: final_speed,
        case: info,
        steps: hist.len() as u64,
        steps_this_run: now,
        wall_s: t0.elapsed().as_secs_f64(),
        s_per_step: (now > 0).then(|| solver_s / now as f64),
        np,
    };
    crate::sweep::write_json_atomic(&case.join(RESULT_FILE), &result)?;
    Ok(result)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
        vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
    }

    #[test]
    fn a_rectangle_has_its_textbook_moments() {
        let (a, b) = (2.0, 0.5);
        let m = mass_properties(&[rect(-1.0, -0.25, 1.0, 0.25)], 1000.0, 1.0, 2000);
        assert!((m.area_m2 - a * b).abs() < 1e-9);
        assert!(m.centre_of_mass_m[0].abs() < 1e-12 && m.centre_of_mass_m[1].abs() < 1e-12);
        let mass = 1000.0 * a * b;
        assert!((m.mass_kg - mass).abs() < 1e-6);
        // Izz = m (a^2 + b^2) / 12 (midpoint rule across: O(dy^2)).
        let izz = mass * (a * a + b * b) / 12.0;
        assert!((m.inertia_kg_m2[2] - izz).abs() < 1e-6 * izz, "{m:?}");
    }

    #[test]
    fn overlaps_count_once_and_the_centroid_moves_with_the_parts() {
        // Two unit squares overlapping by half: area 1.5, centroid at 0.75.
        let m = mass_properties(
            &[rect(0.0, 0.0, 1.0, 1.0), rect(0.5, 0.0, 1.5, 1.0)],
            1.0,
            1.0,
            1000,
        );
        assert!((m.area_m2 - 1.5).abs() < 1e-9);
        assert!((m.centre_of_mass_m[0] - 0.75).abs() < 1e-9);
        assert!((m.centre_of_mass_m[1] - 0.5).abs() < 1e-9);
        // A part inside another adds nothing.
        let n = mass_properties(
            &[rect(0.0, 0.0, 1.0, 1.0), rect(0.2, 0.2, 0.4, 0.4)],
            1.0,
            1.0,
            1000,
        );
        assert!((n.area_m2 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn the_section_is_symmetric_at_beta_zero_and_not_when_turned() {
        let t = turn(0.0);
        let m = t.mass();
        assert!(m.centre_of_mass_m[1].abs() < 1e-9, "{m:?}");
        assert!(m.area_m2 > 0.1 && m.area_m2 < 1.0);
        assert!(m.inertia_kg_m2.iter().all(|&i| i > 0.0));
        let m30 = turn(-30f64.to_radians()).mass();
        assert!(m30.centre_of_mass_m[1].abs() > 1e-5);
        // The bow turns about U: the area barely changes (overlaps).
        assert!((m30.area_m2 - m.area_m2).abs() < 0.05 * m.area_m2);
    }

    fn turn(beta: f64) -> FreeTurn {
        FreeTurn {
            hull: HullParams::default(),
            beta,
            speed: 0.5,
            mesh: MeshLevel::Coarse,
            propulsion: Propulsion::Thrust,
            end_time_s: 120.0,
            rho: 1025.0,
            nu: 1.19e-6,
        }
    }

    #[test]
    fn the_case_moves_the_whole_mesh_with_a_thrust_along_the_hull() {
        let t = turn(-30f64.to_radians());
        let files = t.files().unwrap();
        let get = |p: &str| {
            files
                .iter()
                .find(|(q, _)| q == Path::new(p))
                .map(|(_, s)| s.clone())
                .unwrap_or_else(|| panic!("no {p}"))
        };
        let dm = get("constant/dynamicMeshDict");
        assert!(dm.contains("sixDoFRigidBodyMotionRestraint hugmbThrust;"));
        assert!(dm.contains("plugin/libhugmbThrust.so"));
        // The thrust's line is the shaft line (y = 0), not through the
        // centre of mass, which a turned bow moves off the axis.
        let m = t.mass();
        assert!(m.centre_of_mass_m[1].abs() > 1e-4);
        assert!(
            dm.contains(&format!(
                "position        ({} 0 {});",
                g(m.centre_of_mass_m[0]),
                g(-0.5)
            )),
            "{dm}"
        );
        assert!(dm.contains("sixDoFRigidBodyMotionConstraint plane;"));
        assert!(dm.contains("velocity        (5.000000000e-1 0 0);"), "{dm}");
        assert!(!dm.contains("{{"));
        let u = get("0/U");
        assert!(u.contains("movingWallVelocity") && u.contains("inletOutlet"));
        assert!(get("0/pointDisplacement").contains("calculated"));
        assert!(get("system/controlDict").contains("sixDoFRigidBodyState"));
        // The section's mesh steps come along, its own run files do not.
        assert!(
            files
                .iter()
                .any(|(p, _)| p == Path::new("mesh3d/system/snappyHexMeshDict"))
        );
        assert!(
            !files
                .iter()
                .any(|(p, _)| p == Path::new(crate::case::INFO_FILE))
        );
        let (thrust, gain) = t.thrust();
        assert!((thrust - STRAIGHT_DRAG_N_PER_M).abs() < 1e-9 && gain > 0.0);
        // No propulsion: no plugin, no thrust.
        let mut c = t.clone();
        c.propulsion = Propulsion::None;
        let dm = c
            .files()
            .unwrap()
            .into_iter()
            .find(|(p, _)| p == Path::new("constant/dynamicMeshDict"))
            .unwrap()
            .1;
        assert!(!dm.contains("hugmbThrust") && c.thrust() == (0.0, 0.0));
        // A thrust case cannot be written without the plugin.
        let d = tempfile::tempdir().unwrap();
        assert!(t.write(d.path(), None).is_err());
    }

    #[test]
    fn bad_values_are_named() {
        for (f, t) in [
            (
                "beta_deg",
                FreeTurn {
                    beta: 1.0,
                    ..turn(0.0)
                },
            ),
            (
                "speed_m_s",
                FreeTurn {
                    speed: 0.0,
                    ..turn(0.0)
                },
            ),
            (
                "end_time_s",
                FreeTurn {
                    end_time_s: f64::NAN,
                    ..turn(0.0)
                },
            ),
            (
                "rho",
                FreeTurn {
                    rho: 1.0,
                    ..turn(0.0)
                },
            ),
        ] {
            let e = t.validate().unwrap_err().to_string();
            assert!(e.contains(f), "{e}");
        }
        let mut h = turn(0.0);
        h.hull.bow_ratio = 1.5;
        assert!(h.validate().unwrap_err().to_string().contains("hull"));
        assert!(Propulsion::parse("oars").is_err());
        assert_eq!(Propulsion::parse("none").unwrap(), Propulsion::None);
    }

    /// A steady turn at radius r, speed v, drift d, with an initial straight
    /// run: the fit recovers it.
    fn circle_history(r: f64, v: f64, drift: f64, turns: f64) -> Vec<MotionSample> {
        let omega = v / r;
        let n = 4000;
        let t_end = turns * 2.0 * std::f64::consts::PI / omega;
        (0..=n)
            .map(|k| {
                let t = t_end * k as f64 / n as f64;
                let course = omega * t;
                MotionSample {
                    t_s: t,
                    position_m: [r * course.sin(), r * (1.0 - course.cos())],
                    heading_rad: course - drift,
                    velocity_m_s: [v * course.cos(), v * course.sin()],
                    yaw_rate_rad_s: omega,
                }
            })
            .collect()
    }

    #[test]
    fn a_steady_turn_is_fitted_over_its_last_whole_turn() {
        let h = circle_history(3.6, 0.5, 10f64.to_radians(), 3.5);
        assert!(has_circled(&h));
        let f = fit_turn(&h).unwrap();
        assert!((f.turning_radius_m - 3.6).abs() < 1e-6, "{f:?}");
        assert!(f.converged_circle && f.circle_residual_m < 1e-6);
        assert!((f.previous_turn_radius_m.unwrap() - 3.6).abs() < 1e-6);
        assert_eq!(f.turn_radii_m.len(), 3, "{:?}", f.turn_radii_m);
        // Two whole turns are not enough to call it steady (session 11:
        // a turn opening slowly can agree with itself over two).
        let two = circle_history(3.6, 0.5, 0.0, 2.5);
        assert!(!fit_turn(&two).unwrap().converged_circle && !has_circled(&two));
        // One whole turn only: fitted, but not known to be steady.
        let one = circle_history(3.6, 0.5, 0.0, 1.5);
        let g = fit_turn(&one).unwrap();
        assert!(!g.converged_circle && g.previous_turn_radius_m.is_none());
        assert!((g.heading_fitted_deg - 360.0).abs() < 0.2 && !has_circled(&one));
        assert!((f.heading_fitted_deg - 360.0).abs() < 0.4);
        assert!((f.speed_m_s - 0.5).abs() < 1e-9);
        assert!((f.radius_from_rates_m.unwrap() - 3.6).abs() < 1e-6);
        assert_eq!((f.reversals, f.turn_direction.as_str()), (0, "starboard"));
        // Heading lags the course by the drift: the velocity points 10 deg
        // to starboard of the nose.
        assert!((f.drift_deg - 10.0).abs() < 1e-6, "{}", f.drift_deg);
        assert!((f.yaw_rate_deg_s - (0.5f64 / 3.6).to_degrees()).abs() < 1e-9);
    }

    #[test]
    fn a_reversed_turn_is_fitted_after_its_reversal() {
        // One and a half turns to starboard at 0.4 m, then three and a half
        // to port at 0.5 m: only the port turns count.
        let mut h = circle_history(0.4, 0.5, 0.0, 1.5);
        let last = *h.last().unwrap();
        let port: Vec<MotionSample> = circle_history(0.5, 0.5, 0.0, 3.5)
            .into_iter()
            .skip(1)
            .map(|m| MotionSample {
                t_s: last.t_s + m.t_s,
                position_m: [
                    last.position_m[0] + m.position_m[0],
                    last.position_m[1] - m.position_m[1],
                ],
                heading_rad: last.heading_rad - m.heading_rad,
                velocity_m_s: [m.velocity_m_s[0], -m.velocity_m_s[1]],
                yaw_rate_rad_s: -m.yaw_rate_rad_s,
            })
            .collect();
        h.extend(port);
        let (n, begin) = reversals(&h);
        assert_eq!(n, 1);
        assert!((h[begin].t_s - last.t_s).abs() < 1e-9, "{}", h[begin].t_s);
        let f = fit_turn(&h).unwrap();
        assert_eq!(f.reversals, 1);
        assert_eq!(f.turn_direction, "port");
        assert!((f.turning_radius_m - 0.5).abs() < 1e-6, "{f:?}");
        assert!(f.converged_circle && f.turn_radii_m.len() == 3);
        assert!(f.fit_window_s[0] > last.t_s);
        // A wobble of less than the transient is not a reversal.
        assert_eq!(reversals(&circle_history(1.0, 0.5, 0.0, 2.0)).0, 0);
    }

    #[test]
    fn a_widening_turn_is_not_converged() {
        // The radius grows 10 % a turn: each turn is nearly a circle, but
        // the last two differ.
        let (r0, v, dt) = (2.0, 0.5, 0.01);
        let (mut x, mut y, mut c, mut t) = (0.0, 0.0, 0.0_f64, 0.0);
        let mut h = Vec::new();
        while c < 4.0 * std::f64::consts::TAU {
            let r = r0 * (1.0 + 0.1 * c / std::f64::consts::TAU);
            h.push(MotionSample {
                t_s: t,
                position_m: [x, y],
                heading_rad: c,
                velocity_m_s: [v * c.cos(), v * c.sin()],
                yaw_rate_rad_s: v / r,
            });
            x += v * c.cos() * dt;
            y += v * c.sin() * dt;
            c += v / r * dt;
            t += dt;
        }
        let f = fit_turn(&h).unwrap();
        let p = f.previous_turn_radius_m.unwrap();
        assert!(f.turning_radius_m > 1.05 * p, "{f:?}");
        assert!(!f.converged_circle && !has_circled(&h));
        // Oldest first, widening.
        assert!(f.turn_radii_m.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn a_short_arc_is_fitted_but_not_converged_and_no_turn_is_none() {
        let h = circle_history(2.0, 0.5, 0.0, 0.5);
        assert!(!has_circled(&h));
        let f = fit_turn(&h).unwrap();
        assert!(!f.converged_circle && (f.turning_radius_m - 2.0).abs() < 1e-6);
        assert!((f.heading_fitted_deg - 90.0).abs() < 0.2);
        let straight: Vec<MotionSample> = (0..100)
            .map(|k| MotionSample {
                t_s: k as f64,
                position_m: [0.5 * k as f64, 0.0],
                heading_rad: 0.0,
                velocity_m_s: [0.5, 0.0],
                yaw_rate_rad_s: 0.0,
            })
            .collect();
        assert!(fit_turn(&straight).is_none() && fit_turn(&[]).is_none());
    }

    #[test]
    fn the_trajectory_csv_puts_the_loads_in_body_axes() {
        let m = MotionSample {
            t_s: 1.0,
            position_m: [2.0, 0.0],
            heading_rad: std::f64::consts::FRAC_PI_2,
            velocity_m_s: [0.0, 0.5],
            yaw_rate_rad_s: 0.1,
        };
        assert!((m.body_velocity()[0] - 0.5).abs() < 1e-12 && m.body_velocity()[1].abs() < 1e-12);
        let f = ForceSample {
            iter: 1.0,
            force: [0.0, -10.0, 0.0],
            moment: [0.0, 0.0, 5.0],
        };
        let csv = trajectory_csv(&[m], &[f], 0.0);
        let row: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
        // Heading +90 deg (nose along +y): a force along -y is drag (-X).
        assert!(
            (row[8].parse::<f64>().unwrap() + 10.0).abs() < 1e-6,
            "{csv}"
        );
        assert!(row[9].parse::<f64>().unwrap().abs() < 1e-6);
        // N about the centre of mass: 5 - (2 * -10) = 25.
        assert!((row[10].parse::<f64>().unwrap() - 25.0).abs() < 1e-6);
        // No force at that step: empty load columns.
        let csv = trajectory_csv(&[m], &[], 0.0);
        assert!(csv.lines().nth(1).unwrap().ends_with(",,"));
    }
}
