//! The wall treatment of nu_t checked where the answer is known: a smooth
//! flat plate at zero incidence (issue 10; the evidence behind the default
//! table's wall law, docs/VALIDATION.md, session 11).
//!
//! The glider's first cells sit at y+ 14-33, in the buffer layer, and its
//! drag moved by 17 % between OpenFOAM's log-law wall function
//! (nutkWallFunction) and Spalding's single law (nutUSpaldingWallFunction);
//! the SUBOFF hull's friction came out 10-20 % under the flat-plate lines
//! at y+ 100-270. Which wall treatment is right at which y+ is a question a
//! flat plate answers on its own, free of a hull's pressure gradients and
//! of snappyHexMesh's layers: the same k-omega SST model, the same
//! dictionaries as the 3D cases (templates/controlDict, fvSchemes,
//! fvSolution, turbulenceProperties), a body-fitted 2D mesh whose first
//! cell is put at a chosen y+, and three wall treatments: the two wall
//! functions of the 3D cases (with kqRWallFunction and omegaWallFunction,
//! as there) and a resolved wall (first cell at y+ about 1,
//! nutLowReWallFunction, k = 0, omegaWallFunction in its viscous branch),
//! which is the model's own answer the wall functions should reproduce.
//!
//! * **Domain** (units of the plate: L = 1 m, U = 1 m/s, rho = 1 kg/m^3,
//!   nu = 1 / Re_L): x from -0.25 (inlet, a symmetry plane up to the
//!   leading edge at x = 0) to 1 (outlet, the trailing edge), y from 0 to
//!   1 (a symmetry plane: slip). The top's blockage (displacement
//!   thickness about 0.002 L against a 1 L height) raises the edge velocity
//!   by about 0.2 % and C_F by about 0.4 %: said, not corrected.
//! * **Mesh**: blockMesh, two blocks; along the plate 1e-3 L at the
//!   leading edge growing 3 % a cell, upstream growing 10 % a cell; across,
//!   the first cell from the target y+ with the friction velocity of
//!   Schlichting's local law C_f = 0.0592 Re_x^-0.2 at mid-plate
//!   ([`PlateCase::first_cell`]), growing 12 % a cell. The y+ the run
//!   reaches is reported beside the target.
//! * **Free stream**: Menter's (1994) ambient values, omega = 5 U / L and
//!   nu_t / nu = 10, held from the inlet on (`Freestream::Ambient`); the
//!   3D cases' inlet (1 % intensity, nu_t / nu = 10, decaying or held) is
//!   run on the resolved plate beside it, since held at SUBOFF's Re its
//!   frequency scale (omega L / U = 175) damps the boundary layer.
//! * **References** (checks, not targets): the turbulent flat plate's
//!   C_F by Schoenherr (1932), 0.242 / sqrt(C_F) = log10(Re C_F), and by
//!   Prandtl-Schlichting, 0.455 / (log10 Re)^2.58, both for a plate
//!   turbulent from its leading edge; ITTC-57 is a ship correlation line,
//!   not a plate, and is shown for the SUBOFF comparison it was used in.
//!
//! Nothing is tuned; every case is written and run as a user's would be.

use crate::error::CfdError;
use crate::flow2d::{BlockMesh2d, Rect};
use crate::parse;
use crate::run::{self, step};
use crate::steady;
use crate::sweep;
use crate::{Freestream, WallFunction};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// The file in a plate case that says what it is.
pub const INFO_FILE: &str = "hugmb-plate.json";
/// The finished case's result.
pub const RESULT_FILE: &str = "plate-result.json";
/// The study's summary in the output folder.
pub const SUMMARY_FILE: &str = "plate-study.json";

/// The plate's length (m), speed (m/s) and density (kg/m^3): the case is
/// in the plate's units, so forces per unit span are coefficients / 2.
const L: f64 = 1.0;
/// Span of the one cell across (m).
const SPAN: f64 = 0.1;
/// Upstream length (x from -0.25 L) and the domain's height (1 L).
const UPSTREAM: f64 = 0.25;
const HEIGHT: f64 = 1.0;
/// The leading edge's cell along the plate (m) and the growth rates.
const DX_LE: f64 = 1e-3;
const GROWTH_X: f64 = 1.03;
const GROWTH_UP: f64 = 1.10;
const GROWTH_Y: f64 = 1.12;
/// Iteration limit of one case.
pub const MAX_ITER: u32 = 6000;
/// The force window over which C_F must settle, iterations, and to what.
const WINDOW: usize = 200;
const TOL: f64 = 1e-4;

/// How the wall's turbulent viscosity is treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PlateWall {
    /// The boundary layer resolved to the wall (y+ about 1):
    /// nutLowReWallFunction, k = 0.
    Resolved,
    /// A wall function on nu_t, as the 3D cases use it.
    Function(WallFunction),
}

impl PlateWall {
    /// The name in a case's folder and tables.
    pub fn name(self) -> &'static str {
        match self {
            PlateWall::Resolved => "resolved",
            PlateWall::Function(w) => w.name(),
        }
    }
}

/// One plate case.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateCase {
    /// Reynolds number on the plate's length.
    pub reynolds: f64,
    /// The first cell's centre y+ aimed at (mid-plate, Schlichting's law).
    pub y_plus_target: f64,
    /// The wall treatment.
    pub wall: PlateWall,
    /// The free stream's turbulence (as in the 3D cases, with L the plate).
    pub freestream: Freestream,
}

/// Schlichting's local skin friction of a turbulent plate,
/// C_f = 0.0592 Re_x^-0.2 (5e5 < Re_x < 1e7).
pub fn local_cf_schlichting(re_x: f64) -> f64 {
    0.0592 * re_x.powf(-0.2)
}

/// Schoenherr's (1932) turbulent plate line: C_F with 0.242 / sqrt(C_F) =
/// log10(Re C_F), solved by bisection.
pub fn schoenherr(re: f64) -> f64 {
    let f = |c: f64| 0.242 / c.sqrt() - (re * c).log10();
    let (mut lo, mut hi) = (1e-5_f64, 0.05_f64);
    for _ in 0..200 {
        let m = (lo * hi).sqrt();
        // f falls as C_F rises.
        if f(m) > 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    (lo * hi).sqrt()
}

/// Prandtl-Schlichting's turbulent plate line, 0.455 / (log10 Re)^2.58.
pub fn prandtl_schlichting(re: f64) -> f64 {
    0.455 / re.log10().powf(2.58)
}

impl PlateCase {
    /// A case, checked: Re_L in [1e5, 1e9], the target y+ in (0, 500], and
    /// a resolved wall only with its first cell at y+ <= 2.
    ///
    /// ```
    /// use hugmb_cfd::plate::{PlateCase, PlateWall};
    /// use hugmb_cfd::{Freestream, WallFunction};
    /// let spalding = PlateWall::Function(WallFunction::Spalding);
    /// let c = PlateCase::new(6.7e5, 30.0, spalding, Freestream::Ambient).unwrap();
    /// assert!(c.first_cell() > 0.0);
    /// // A resolved wall needs its first cell at y+ <= 2.
    /// assert!(PlateCase::new(6.7e5, 30.0, PlateWall::Resolved, Freestream::Ambient).is_err());
    /// ```
    pub fn new(
        reynolds: f64,
        y_plus_target: f64,
        wall: PlateWall,
        freestream: Freestream,
    ) -> Result<Self, CfdError> {
        if !(1e5..=1e9).contains(&reynolds) {
            return Err(CfdError::Invalid {
                field: "reynolds".into(),
                value: format!("{reynolds}"),
                allowed: "[1e5, 1e9] (a turbulent plate)".into(),
            });
        }
        if !(y_plus_target > 0.0 && y_plus_target <= 500.0) {
            return Err(CfdError::Invalid {
                field: "y_plus".into(),
                value: format!("{y_plus_target}"),
                allowed: "(0, 500]".into(),
            });
        }
        if wall == PlateWall::Resolved && y_plus_target > 2.0 {
            return Err(CfdError::Invalid {
                field: "y_plus".into(),
                value: format!("{y_plus_target}"),
                allowed: "at most 2 for a resolved wall (a wall function for more)".into(),
            });
        }
        Ok(PlateCase {
            reynolds,
            y_plus_target,
            wall,
            freestream,
        })
    }

    /// The case's folder name, e.g. `re6.70e5-yp30-spalding-ambient`.
    pub fn name(&self) -> String {
        format!(
            "re{:.2e}-yp{}-{}-{}",
            self.reynolds,
            self.y_plus_target,
            self.wall.name(),
            self.freestream.name()
        )
        .replace("e+", "e")
    }

    /// The inlet's (k, omega) and the kOmegaSST coefficients that hold or
    /// let them decay: the 3D cases' choices ([`Freestream`]) with the
    /// plate as the length.
    fn turbulence(&self) -> (f64, f64, String) {
        let (k, w) = self.freestream.inlet(1.0, L, self.nu());
        (k, w, self.freestream.sst_coeffs((k, w)))
    }

    /// Kinematic viscosity in the plate's units, m^2/s.
    pub fn nu(&self) -> f64 {
        L / self.reynolds
    }

    /// The first cell's thickness (m): twice the centre's distance at the
    /// target y+, with the friction velocity of Schlichting's local law at
    /// mid-plate.
    pub fn first_cell(&self) -> f64 {
        let u_tau = (0.5 * local_cf_schlichting(0.5 * self.reynolds)).sqrt();
        2.0 * self.y_plus_target * self.nu() / u_tau
    }

    /// The mesh.
    pub fn block_mesh(&self) -> BlockMesh2d {
        let mut m = BlockMesh2d::new(SPAN);
        m.plate(
            Rect {
                x0: -UPSTREAM * L,
                x1: L,
                y0: 0.0,
                y1: HEIGHT * L,
            },
            (DX_LE, GROWTH_UP, GROWTH_X),
            (self.first_cell(), GROWTH_Y),
        );
        m
    }

    /// Writes the case into `dir` (created).
    pub fn write(&self, dir: &Path) -> Result<(), CfdError> {
        let nu = self.nu();
        let (k, omega, sst) = self.turbulence();
        let e = |x: f64| format!("{x:e}");
        let (nut_wall, k_wall) = match self.wall {
            PlateWall::Resolved => (
                "nutLowReWallFunction",
                "type fixedValue; value uniform 1e-12;",
            ),
            PlateWall::Function(w) => (w.foam_type(), "type kqRWallFunction; value uniform 0;"),
        };
        let shear = "    wallShearStress\n    {\n        type            wallShearStress;\n        \
                     libs            (\"libfieldFunctionObjects.so\");\n        \
                     patches         (plate);\n        writeControl    writeTime;\n    }\n";
        let mut files = steady::dictionaries("plate", 1.0, nu, &sst, MAX_ITER, shear, 0)?;
        files.push(("system/blockMeshDict", self.block_mesh().render()));
        files.extend([
            (
                "0/U",
                field(
                    "U",
                    "volVectorField",
                    "[0 1 -1 0 0 0 0]",
                    "(1 0 0)",
                    "type fixedValue; value uniform (1 0 0);",
                    "type inletOutlet; inletValue uniform (0 0 0); value uniform (1 0 0);",
                    "type noSlip;",
                ),
            ),
            (
                "0/p",
                field(
                    "p",
                    "volScalarField",
                    "[0 2 -2 0 0 0 0]",
                    "0",
                    "type zeroGradient;",
                    "type fixedValue; value uniform 0;",
                    "type zeroGradient;",
                ),
            ),
            (
                "0/k",
                field(
                    "k",
                    "volScalarField",
                    "[0 2 -2 0 0 0 0]",
                    &e(k),
                    &format!("type fixedValue; value uniform {};", e(k)),
                    &format!(
                        "type inletOutlet; inletValue uniform {0}; value uniform {0};",
                        e(k)
                    ),
                    k_wall,
                ),
            ),
            (
                "0/omega",
                field(
                    "omega",
                    "volScalarField",
                    "[0 0 -1 0 0 0 0]",
                    &e(omega),
                    &format!("type fixedValue; value uniform {};", e(omega)),
                    &format!(
                        "type inletOutlet; inletValue uniform {0}; value uniform {0};",
                        e(omega)
                    ),
                    &format!("type omegaWallFunction; value uniform {};", e(omega)),
                ),
            ),
            (
                "0/nut",
                field(
                    "nut",
                    "volScalarField",
                    "[0 2 -1 0 0 0 0]",
                    "0",
                    "type calculated; value uniform 0;",
                    "type calculated; value uniform 0;",
                    &format!("type {nut_wall}; value uniform 0;"),
                ),
            ),
        ]);
        steady::write_files(dir, &files)?;
        sweep::write_json_atomic(&dir.join(INFO_FILE), self)
    }
}

/// A field file: inlet, outlet and plate as given, the symmetry planes
/// (upstream of the plate and the top) and the empty sides.
fn field(
    name: &str,
    class: &str,
    dims: &str,
    internal: &str,
    inlet: &str,
    outlet: &str,
    plate: &str,
) -> String {
    format!(
        "FoamFile {{ version 2.0; format ascii; class {class}; object {name}; }}\n\
         dimensions      {dims};\n\
         internalField   uniform {internal};\n\
         boundaryField\n{{\n\
         \x20   inlet {{ {inlet} }}\n\
         \x20   outlet {{ {outlet} }}\n\
         \x20   plate {{ {plate} }}\n\
         \x20   \"(upstream|top)\" {{ type symmetryPlane; }}\n\
         \x20   frontAndBack {{ type empty; }}\n}}\n"
    )
}

/// A finished plate case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateResult {
    /// The case.
    pub case: PlateCase,
    /// The folder's name.
    pub name: String,
    /// The plate's friction coefficient, F_x / (q L b).
    pub c_f: f64,
    /// Its relative range over the last 200 iterations (the last half of
    /// a shorter run).
    pub c_f_settled: f64,
    /// Whether it settled to 1e-4 (or the solver's residuals met theirs).
    pub converged: bool,
    /// Iterations run.
    pub iterations: u32,
    /// Cells.
    pub cells: u64,
    /// The first cell's thickness, m (plate lengths).
    pub first_cell: f64,
    /// y+ over the plate at the end: mean, largest.
    pub y_plus_mean: f64,
    /// Largest y+.
    pub y_plus_max: f64,
    /// Schoenherr's C_F at this Re.
    pub c_f_schoenherr: f64,
    /// Prandtl-Schlichting's C_F.
    pub c_f_prandtl_schlichting: f64,
    /// ITTC-57's line.
    pub c_f_ittc57: f64,
    /// The local skin friction along the plate at x / L = 0.05, 0.10, ...
    /// 0.95 (interpolated between faces).
    pub local: Vec<LocalCf>,
    /// Wall time, s.
    pub wall_s: f64,
}

impl PlateResult {
    /// C_F over that of the resolved wall at the same Re and free stream
    /// among `all`, if there is one.
    pub fn c_f_over_resolved(&self, all: &[PlateResult]) -> Option<f64> {
        all.iter()
            .find(|q| {
                q.case.reynolds == self.case.reynolds
                    && q.case.freestream == self.case.freestream
                    && q.case.wall == PlateWall::Resolved
            })
            .map(|q| self.c_f / q.c_f)
    }
}

/// The local skin friction at one station.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocalCf {
    /// x / L.
    pub x: f64,
    /// C_f = tau_w / q.
    pub c_f: f64,
    /// Schlichting's turbulent line there, 0.0592 Re_x^-0.2.
    pub c_f_schlichting: f64,
}

/// The latest written time folder of a case.
fn latest_time(dir: &Path) -> Option<std::path::PathBuf> {
    std::fs::read_dir(dir)
        .ok()?
        .filter_map(|e| e.ok())
        .filter_map(|e| Some((e.file_name().to_str()?.parse::<f64>().ok()?, e.path())))
        .filter(|(t, _)| *t > 0.0)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, p)| p)
}

/// The local skin friction along the plate from the latest time's
/// wallShearStress (kinematic, so C_f = 2 |tau_x| at U = 1) and the face
/// centres (`postProcess -func writeCellCentres`), at x / L = 0.05 ..
/// 0.95.
fn local_friction(dir: &Path, reynolds: f64) -> Result<Vec<LocalCf>, CfdError> {
    let t = latest_time(dir).ok_or_else(|| CfdError::Invalid {
        field: "time".into(),
        value: dir.display().to_string(),
        allowed: "a written time (the solver wrote none)".into(),
    })?;
    step(
        dir,
        "postProcess",
        &["-func", "writeCellCentres", "-latestTime"],
        1,
    )?;
    let read = |name: &str| {
        let p = t.join(name);
        let text = std::fs::read_to_string(&p).map_err(|e| CfdError::io(&p, e))?;
        parse::patch_vectors(&text, "plate").ok_or_else(|| CfdError::Invalid {
            field: name.into(),
            value: p.display().to_string(),
            allowed: "a field with the plate's faces listed".into(),
        })
    };
    let (c, tau) = (read("C")?, read("wallShearStress")?);
    let mut pts: Vec<(f64, f64)> = c
        .iter()
        .zip(&tau)
        .map(|(c, w)| (c[0] / L, 2.0 * w[0].abs()))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let at = |x: f64| -> f64 {
        let i = pts.partition_point(|p| p.0 < x).clamp(1, pts.len() - 1);
        let (a, b) = (pts[i - 1], pts[i]);
        a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
    };
    if pts.len() < 2 {
        return Ok(Vec::new());
    }
    Ok((1..20)
        .map(|i| {
            let x = 0.05 * i as f64;
            LocalCf {
                x,
                c_f: at(x),
                c_f_schlichting: local_cf_schlichting(reynolds * x),
            }
        })
        .collect())
}

/// Runs the case written in `dir` (meshing it first) to its result, which
/// is written atomically as `plate-result.json`; a finished case is read
/// back, not recomputed; an interrupted one restarts from its latest
/// written iteration.
pub fn run_case(dir: &Path) -> Result<PlateResult, CfdError> {
    let done = dir.join(RESULT_FILE);
    if done.exists() {
        return run::read_json(&done);
    }
    let case: PlateCase = run::read_json(&dir.join(INFO_FILE))?;
    let t0 = Instant::now();
    // The relative range of F_x over the last WINDOW iterations (over the
    // last half of a shorter history, which the solver's own residual
    // control can end).
    let settled =
        |h: &[parse::ForceSample]| h.len() >= 300 && steady::settled(h, WINDOW, false) <= TOL;
    let steady::Run {
        hist,
        residuals_met,
        cells,
    } = steady::run(dir, case.block_mesh().cells(), &settled)?;
    let last = hist[hist.len() - 1];
    let c_f = last.force[0] / (0.5 * L * SPAN);
    let s = steady::settled(&hist, WINDOW, false);
    let local = local_friction(dir, case.reynolds)?;
    let (y_plus_mean, y_plus_max) = parse::yplus(dir).unwrap_or((f64::NAN, f64::NAN));
    let r = PlateResult {
        case,
        name: case.name(),
        c_f,
        c_f_settled: s,
        converged: s <= TOL || residuals_met,
        iterations: last.iter as u32,
        cells,
        first_cell: case.first_cell(),
        y_plus_mean,
        y_plus_max,
        c_f_schoenherr: schoenherr(case.reynolds),
        c_f_prandtl_schlichting: prandtl_schlichting(case.reynolds),
        c_f_ittc57: crate::suboff::ittc57(case.reynolds),
        local,
        wall_s: t0.elapsed().as_secs_f64(),
    };
    sweep::write_json_atomic(&done, &r)?;
    Ok(r)
}

/// The study, with Menter's ambient free stream: at the glider's Re_L
/// (0.5 m/s, 1.6 m, nu 1.19e-6: 6.7e5) a resolved wall and both wall
/// functions at y+ 5, 15 and 30 (the glider's cells lie at 14-33); at
/// SUBOFF's (1.17e7) a resolved wall and both at y+ 30, 100 and 270 (its
/// cells lie at 110-270). Then the resolved wall at both Re with the 3D
/// cases' other two free streams (the inlet's 1 % held, and decaying).
pub fn study() -> Vec<PlateCase> {
    let case = |reynolds, y_plus_target, wall, freestream| PlateCase {
        reynolds,
        y_plus_target,
        wall,
        freestream,
    };
    let mut v = Vec::new();
    for (re, yps) in [(6.7e5, [5.0, 15.0, 30.0]), (1.17e7, [30.0, 100.0, 270.0])] {
        v.push(case(re, 1.0, PlateWall::Resolved, Freestream::Ambient));
        for yp in yps {
            for w in [WallFunction::Nutk, WallFunction::Spalding] {
                v.push(case(re, yp, PlateWall::Function(w), Freestream::Ambient));
            }
        }
    }
    for re in [6.7e5, 1.17e7] {
        for f in [Freestream::Sustained, Freestream::Decaying] {
            v.push(case(re, 1.0, PlateWall::Resolved, f));
        }
    }
    v
}

/// Runs `cases` under `out` (one folder each), resumably, calling
/// `progress(index, total, case)` before each; a folder holding something
/// other than plate cases is refused.
pub fn run_study(
    out: &Path,
    cases: &[PlateCase],
    progress: &mut dyn FnMut(usize, usize, &PlateCase),
) -> Result<Vec<PlateResult>, CfdError> {
    steady::run_study(
        out,
        INFO_FILE,
        SUMMARY_FILE,
        cases,
        PlateCase::name,
        PlateCase::write,
        run_case,
        progress,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plate_lines_agree_with_their_tables() {
        // Schoenherr's line at Re 1e6 and 1e7 (ITTC 1957 tables: 0.004409,
        // 0.002934), and Prandtl-Schlichting's within 3 % of it.
        assert!(
            (schoenherr(1e6) - 0.004409).abs() < 2e-5,
            "{}",
            schoenherr(1e6)
        );
        assert!(
            (schoenherr(1e7) - 0.002934).abs() < 2e-5,
            "{}",
            schoenherr(1e7)
        );
        for re in [6.7e5, 1.17e7] {
            let r = prandtl_schlichting(re) / schoenherr(re);
            assert!((r - 1.0).abs() < 0.03, "{re}: {r}");
        }
    }

    #[test]
    fn first_cell_scales_with_y_plus_and_viscosity() {
        let w = PlateWall::Function(WallFunction::Nutk);
        let a = PlateCase::new(1e6, 10.0, w, Freestream::Ambient).unwrap();
        let b = PlateCase::new(1e6, 20.0, w, Freestream::Ambient).unwrap();
        assert!((b.first_cell() / a.first_cell() - 2.0).abs() < 1e-12);
        // u_tau ~ Re^-0.1, so y ~ Re^-0.9.
        let c = PlateCase::new(1e7, 10.0, w, Freestream::Ambient).unwrap();
        let expect = 10f64.powf(-0.9);
        assert!((c.first_cell() / a.first_cell() / expect - 1.0).abs() < 1e-9);
    }

    #[test]
    fn refuses_bad_cases() {
        let w = PlateWall::Function(WallFunction::Spalding);
        assert!(PlateCase::new(1e3, 10.0, w, Freestream::Ambient).is_err());
        assert!(PlateCase::new(1e6, 0.0, w, Freestream::Ambient).is_err());
        assert!(PlateCase::new(1e6, f64::NAN, w, Freestream::Ambient).is_err());
        assert!(PlateCase::new(1e6, 5.0, PlateWall::Resolved, Freestream::Ambient).is_err());
        assert!(PlateCase::new(1e6, 1.0, PlateWall::Resolved, Freestream::Ambient).is_ok());
    }

    #[test]
    fn writes_a_case_with_the_wall_treatment_asked_for() {
        let dir = tempfile::tempdir().unwrap();
        for (wall, nut, k) in [
            (PlateWall::Resolved, "nutLowReWallFunction", "fixedValue"),
            (
                PlateWall::Function(WallFunction::Spalding),
                "nutUSpaldingWallFunction",
                "kqRWallFunction",
            ),
        ] {
            let y_plus = if wall == PlateWall::Resolved {
                1.0
            } else {
                30.0
            };
            let c = PlateCase::new(6.7e5, y_plus, wall, Freestream::Ambient).unwrap();
            let d = dir.path().join(c.name());
            c.write(&d).unwrap();
            let nut_text = std::fs::read_to_string(d.join("0/nut")).unwrap();
            assert!(nut_text.contains(nut), "{nut_text}");
            let k_text = std::fs::read_to_string(d.join("0/k")).unwrap();
            assert!(k_text.contains(&format!("plate {{ type {k}")), "{k_text}");
            let bm = std::fs::read_to_string(d.join("system/blockMeshDict")).unwrap();
            for patch in [
                "inlet",
                "outlet",
                "plate",
                "upstream",
                "top",
                "frontAndBack",
            ] {
                assert!(bm.contains(&format!("    {patch}\n")), "{patch}: {bm}");
            }
            let back: PlateCase = run::read_json(&d.join(INFO_FILE)).unwrap();
            assert_eq!(back, c);
        }
    }

    #[test]
    fn ratios_are_taken_against_the_matching_resolved_wall() {
        let res = |re: f64, wall, freestream, c_f| PlateResult {
            case: PlateCase {
                reynolds: re,
                y_plus_target: 1.0,
                wall,
                freestream,
            },
            name: String::new(),
            c_f,
            c_f_settled: 0.0,
            converged: true,
            iterations: 1,
            cells: 1,
            first_cell: 1e-5,
            y_plus_mean: 1.0,
            y_plus_max: 1.0,
            c_f_schoenherr: 1.0,
            c_f_prandtl_schlichting: 1.0,
            c_f_ittc57: 1.0,
            local: vec![],
            wall_s: 0.0,
        };
        let f = PlateWall::Function(WallFunction::Nutk);
        let all = vec![
            res(1e6, PlateWall::Resolved, Freestream::Ambient, 2.0),
            res(1e6, PlateWall::Resolved, Freestream::Decaying, 4.0),
            res(2e6, PlateWall::Resolved, Freestream::Ambient, 8.0),
            res(1e6, f, Freestream::Ambient, 3.0),
            res(3e6, f, Freestream::Ambient, 3.0),
        ];
        assert_eq!(all[3].c_f_over_resolved(&all), Some(1.5));
        assert_eq!(all[0].c_f_over_resolved(&all), Some(1.0));
        assert_eq!(all[4].c_f_over_resolved(&all), None);
    }

    #[test]
    fn the_mesh_puts_its_first_cell_where_asked() {
        let c = PlateCase::new(1.17e7, 1.0, PlateWall::Resolved, Freestream::Ambient).unwrap();
        let m = c.block_mesh();
        let text = m.render();
        // Two blocks; the across-plate grading starts at first_cell.
        assert_eq!(text.matches("hex (").count(), 2);
        let cells = m.cells();
        assert!((5_000..60_000).contains(&cells), "{cells}");
        // "hex (v...) (nx ny 1) simpleGrading (gx gy 1)": the groups of
        // numbers in parentheses, the second and third.
        let hex = text.lines().find(|l| l.contains("hex (")).unwrap();
        let groups: Vec<Vec<f64>> = hex
            .split('(')
            .skip(1)
            .map(|g| {
                g.split(')')
                    .next()
                    .unwrap()
                    .split_whitespace()
                    .map(|w| w.parse().unwrap())
                    .collect()
            })
            .collect();
        let (ny, gy) = (groups[1][1], groups[2][1]);
        let r = gy.powf(1.0 / (ny - 1.0));
        let first = HEIGHT * L * (r - 1.0) / (r.powf(ny) - 1.0);
        assert!(
            (first / c.first_cell() - 1.0).abs() < 0.02,
            "{first} against {}",
            c.first_cell()
        );
    }
}
