//! The DARPA SUBOFF bare hull as an axisymmetric, wall-resolved RANS case:
//! the test that separates the 3D pipeline's mesh from the turbulence
//! model (issue 10; docs/VALIDATION.md, session 11).
//!
//! The 3D case of [`crate::suboff`] meshes the hull with snappyHexMesh and
//! three to eight prism layers and uses a wall function at y+ 100-400; its
//! drag came out 9 % under the towing tank's, its friction 18 % under
//! Schoenherr's line. The body is axisymmetric and at zero incidence, so the
//! same equations can be solved on a 5 deg wedge about its axis with a
//! body-fitted mesh whose first cell is at y+ about 1: the same k-omega SST,
//! the same dictionaries (templates/fvSchemes, fvSolution, controlDict), the
//! same fluid, speeds and free stream (Menter's ambient values), without
//! snappyHexMesh and without a wall function.
//!
//! * **Mesh** (blockMesh, written here): three blocks in the meridian
//!   plane, each with the hull as its bottom edge (a polyline through the
//!   profile of [`crate::suboff::radius`]) and the far field at R = 5 m
//!   (1.15 L) as its top: a C-block round the nose whose lines run forward
//!   along the axis from the nose's tip, a block over the middle of the body
//!   (0.6 m to L - 0.6 m), and a C-block round the stern whose lines run aft
//!   along the axis. The wedge's two faces are `wedge` patches; the axis is
//!   the blocks' collapsed sides. The first cell is put at the target y+
//!   with the friction velocity of Schlichting's local law at mid-body.
//!   Levels: coarse (cells growing 20 % a layer, 0.04 m along the middle
//!   body), medium (15 %, 0.02 m), fine (10 %, 0.01 m).
//! * **Far field**: the nose's arc is the inlet (fixed velocity and
//!   turbulence), the stern's arc the outlet (fixed pressure), the middle
//!   block's top slips; the blockage is 0.8 % of the far field's area.
//! * **Loads**: the forces function object on the hull, times 360 / 5 for
//!   the whole body; the axial force is the drag (pressure and viscous).
//!
//! Nothing is tuned: the case differs from the 3D one only in its mesh and
//! its wall treatment, which is what it is for.

use crate::MeshLevel;
use crate::error::CfdError;
use crate::flow2d::num;
use crate::parse;
use crate::plate::schoenherr;
use crate::run;
use crate::steady;
use crate::suboff::{self, KNOT_M_S, LENGTH_M, NU_FRESH_15C, RHO_FRESH_15C};
use crate::sweep;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The file in a case that says what it is.
pub const INFO_FILE: &str = "hugmb-axisym.json";
/// A finished case's result.
pub const RESULT_FILE: &str = "axisym-result.json";
/// The validation's summary in the output folder.
pub const SUMMARY_FILE: &str = "suboff-axisymmetric.json";

/// The wedge's angle, deg.
pub const WEDGE_DEG: f64 = 5.0;
/// The far field's radius, m.
const FAR_M: f64 = 5.0;
/// Where the C-blocks meet the middle block, m from either end.
const JOINT_M: f64 = 0.6;
/// The cell along the wall at the nose's and the stern's tips, m, and its
/// growth along the wall towards the middle block.
const TIP_CELL_M: f64 = 5e-4;
const TIP_GROWTH: f64 = 1.06;
/// Points on each polyline edge of the hull.
const EDGE_POINTS: usize = 150;
/// Iteration limit, and the force window that must settle to `TOL`: 0.2 %
/// over 200 iterations (the 3D runner's default is 0.1 % over 100; the
/// stern's pressure drifts by about 0.1 % over hundreds of iterations).
const MAX_ITER: u32 = 3000;
const WINDOW: usize = 200;
const TOL: f64 = 2e-3;

/// One axisymmetric case.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxiCase {
    /// Towed speed, knots.
    pub speed_kn: f64,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// The first cell's centre y+ aimed at (mid-body).
    pub y_plus_target: f64,
}

impl AxiCase {
    /// A case at a towing-tank speed, checked: speed in (0, 30] kn, y+ in
    /// (0, 2], and a mesh level coarse, medium or fine.
    ///
    /// ```
    /// use hugmb_cfd::axisym::AxiCase;
    /// use hugmb_cfd::MeshLevel;
    /// let c = AxiCase::new(5.92, MeshLevel::Medium, 1.0).unwrap();
    /// assert!(c.first_cell_m() < 1e-4);
    /// assert!(AxiCase::new(5.92, MeshLevel::Medium, 30.0).is_err());
    /// ```
    pub fn new(speed_kn: f64, mesh: MeshLevel, y_plus_target: f64) -> Result<Self, CfdError> {
        let bad = |field: &str, value: String, allowed: &str| CfdError::Invalid {
            field: field.into(),
            value,
            allowed: allowed.into(),
        };
        if !(speed_kn > 0.0 && speed_kn <= 30.0) {
            return Err(bad("speed_kn", format!("{speed_kn}"), "(0, 30] knots"));
        }
        if !(y_plus_target > 0.0 && y_plus_target <= 2.0) {
            return Err(bad(
                "y_plus",
                format!("{y_plus_target}"),
                "(0, 2]: the wall is resolved",
            ));
        }
        if mesh == MeshLevel::Draft {
            return Err(bad("mesh", "draft".into(), "coarse, medium or fine"));
        }
        Ok(AxiCase {
            speed_kn,
            mesh,
            y_plus_target,
        })
    }

    /// Speed, m/s.
    pub fn speed(&self) -> f64 {
        self.speed_kn * KNOT_M_S
    }

    /// The first cell's thickness, m: twice the centre's distance at the
    /// target y+, with Schlichting's local friction at mid-body.
    pub fn first_cell_m(&self) -> f64 {
        let re_half = 0.5 * self.speed() * LENGTH_M / NU_FRESH_15C;
        let u_tau = self.speed() * (0.5 * crate::plate::local_cf_schlichting(re_half)).sqrt();
        2.0 * self.y_plus_target * NU_FRESH_15C / u_tau
    }

    /// (growth of the cells off the wall, spacing along the middle body m).
    fn resolution(&self) -> (f64, f64) {
        match self.mesh {
            MeshLevel::Fine => (1.10, 0.01),
            MeshLevel::Medium => (1.15, 0.02),
            _ => (1.20, 0.04),
        }
    }

    /// The folder's name, e.g. `kn5.92-medium`.
    pub fn name(&self) -> String {
        format!("kn{:.2}-{}", self.speed_kn, self.mesh.name())
    }

    /// The blockMeshDict and the cell count.
    pub fn block_mesh(&self) -> (String, u64) {
        let (growth, along) = self.resolution();
        let (nr, er) = crate::flow2d::graded(FAR_M, self.first_cell_m(), growth);
        let half = 0.5 * WEDGE_DEG.to_radians();
        let (c, s) = (half.cos(), half.sin());
        let l = LENGTH_M;
        let r = suboff::radius;
        let p = |x: f64, rad: f64, back: bool| {
            let z = if back { rad * s } else { -rad * s };
            format!("({} {} {})", num(x), num(rad * c), num(z))
        };
        let mut verts: Vec<String> = Vec::new();
        let mut index: Vec<((i64, i64, bool), usize)> = Vec::new();
        let mut vertex = |x: f64, rad: f64, back: bool| -> usize {
            // A point on the axis is one vertex for both faces.
            let key = (
                (x * 1e9).round() as i64,
                (rad * 1e9).round() as i64,
                back && rad > 0.0,
            );
            if let Some(&(_, i)) = index.iter().find(|(k, _)| *k == key) {
                return i;
            }
            verts.push(p(x, rad, back));
            index.push((key, verts.len() - 1));
            verts.len() - 1
        };
        let hull_edge = |a: f64, b: f64, back: bool| -> String {
            (1..EDGE_POINTS)
                .map(|i| {
                    let t =
                        0.5 * (1.0 - (std::f64::consts::PI * i as f64 / EDGE_POINTS as f64).cos());
                    let x = a + (b - a) * t;
                    p(x, r(x), back)
                })
                .collect::<Vec<_>>()
                .join(" ")
        };
        let arc_len = |a: f64, b: f64| -> f64 {
            let n = 2000;
            (1..=n)
                .map(|i| {
                    let (x0, x1) = (
                        a + (b - a) * (i - 1) as f64 / n as f64,
                        a + (b - a) * i as f64 / n as f64,
                    );
                    (x1 - x0).hypot(r(x1) - r(x0))
                })
                .sum()
        };
        let (x1, x2) = (JOINT_M, l - JOINT_M);
        let (n_nose, g_nose) = crate::flow2d::graded(arc_len(0.0, x1), TIP_CELL_M, TIP_GROWTH);
        let n_mid = ((x2 - x1) / along).round().max(1.0) as u32;
        let (n_stern, g_stern) = crate::flow2d::graded(arc_len(x2, l), TIP_CELL_M, TIP_GROWTH);
        let mut blocks = String::new();
        let mut edges = String::new();
        let mut patch: [(&str, &str, String); 6] = [
            ("inlet", "patch", String::new()),
            ("outlet", "patch", String::new()),
            ("top", "patch", String::new()),
            ("hull", "wall", String::new()),
            ("front", "wedge", String::new()),
            ("back", "wedge", String::new()),
        ];
        let h = FAR_M * 0.5_f64.sqrt();
        let blocks_spec = [
            Block {
                corners: [(0.0, 0.0), (x1, r(x1)), (x1, FAR_M), (x1 - FAR_M, 0.0)],
                cells: n_nose,
                grading: g_nose,
                top: 0,
                arc: Some((x1 - h, h)),
            },
            Block {
                corners: [(x1, r(x1)), (x2, r(x2)), (x2, FAR_M), (x1, FAR_M)],
                cells: n_mid,
                grading: 1.0,
                top: 2,
                arc: None,
            },
            Block {
                corners: [(x2, r(x2)), (l, 0.0), (x2 + FAR_M, 0.0), (x2, FAR_M)],
                cells: n_stern,
                grading: 1.0 / g_stern,
                top: 1,
                arc: Some((x2 + h, h)),
            },
        ];
        let face = |q: [usize; 4]| format!(" ({} {} {} {})", q[0], q[1], q[2], q[3]);
        for Block {
            corners,
            cells: n,
            grading: g,
            top,
            arc,
        } in blocks_spec
        {
            let [c0, c1, ..] = corners;
            let f = corners.map(|(x, y)| vertex(x, y, false));
            let b = corners.map(|(x, y)| vertex(x, y, true));
            let _ = writeln!(
                blocks,
                "    hex ({} {} {} {} {} {} {} {}) ({n} {nr} 1) simpleGrading ({} {} 1)",
                f[0],
                f[1],
                f[2],
                f[3],
                b[0],
                b[1],
                b[2],
                b[3],
                num(g),
                num(er)
            );
            patch[4].2 += &face([f[0], f[3], f[2], f[1]]);
            patch[5].2 += &face([b[0], b[1], b[2], b[3]]);
            patch[3].2 += &face([f[0], f[1], b[1], b[0]]);
            patch[top].2 += &face([f[3], b[3], b[2], f[2]]);
            for (v, back) in [(f, false), (b, true)] {
                let _ = writeln!(
                    edges,
                    "    polyLine {} {} ({})",
                    v[0],
                    v[1],
                    hull_edge(c0.0, c1.0, back)
                );
                if let Some((mx, my)) = arc {
                    let _ = writeln!(edges, "    arc {} {} {}", v[2], v[3], p(mx, my, back));
                }
            }
        }
        let mut text = String::from(
            "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n\
             // Written by hugmb (crates/cfd/src/axisym.rs): the SUBOFF hull on a 5 deg wedge; metres.\n\
             scale 1;\nvertices\n(\n",
        );
        for v in &verts {
            text += &format!("    {v}\n");
        }
        text += ");\nblocks\n(\n";
        text += &blocks;
        text += ");\nedges\n(\n";
        text += &edges;
        text += ");\nboundary\n(\n";
        for (name, kind, faces) in &patch {
            text += &format!("    {name} {{ type {kind}; faces ({faces} ); }}\n");
        }
        text += ");\n";
        let cells = u64::from(n_nose + n_mid + n_stern) * u64::from(nr);
        (text, cells)
    }

    /// Writes the case into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), CfdError> {
        let u = self.speed();
        let ambient = crate::Freestream::Ambient;
        let (k, omega) = ambient.inlet(u, LENGTH_M, NU_FRESH_15C);
        let e = |x: f64| format!("{x:e}");
        let field = |name: &str,
                     class: &str,
                     dims: &str,
                     internal: &str,
                     [inlet, outlet, hull]: [String; 3]| {
            format!(
                "FoamFile {{ version 2.0; format ascii; class {class}; object {name}; }}\n\
                 dimensions      {dims};\n\
                 internalField   uniform {internal};\n\
                 boundaryField\n{{\n\
                 \x20   inlet {{ {inlet} }}\n\
                 \x20   outlet {{ {outlet} }}\n\
                 \x20   hull {{ {hull} }}\n\
                 \x20   top {{ type slip; }}\n\
                 \x20   \"(front|back)\" {{ type wedge; }}\n}}\n"
            )
        };
        let fixed = |v: &str| format!("type fixedValue; value uniform {v};");
        let io = |v: &str, inflow: &str| {
            format!("type inletOutlet; inletValue uniform {inflow}; value uniform {v};")
        };
        let uv = format!("({} 0 0)", e(u));
        let (ks, ws) = (e(k), e(omega));
        // The C-blocks' cells near the joints are up to 74 deg from
        // orthogonal: two non-orthogonal correctors.
        let sst = ambient.sst_coeffs((k, omega));
        let mut files =
            steady::dictionaries("hull", RHO_FRESH_15C, NU_FRESH_15C, &sst, MAX_ITER, "", 2)?;
        files.push(("system/blockMeshDict", self.block_mesh().0));
        files.extend([
            (
                "0/U",
                field(
                    "U",
                    "volVectorField",
                    "[0 1 -1 0 0 0 0]",
                    &uv,
                    [fixed(&uv), io(&uv, "(0 0 0)"), "type noSlip;".into()],
                ),
            ),
            (
                "0/p",
                field(
                    "p",
                    "volScalarField",
                    "[0 2 -2 0 0 0 0]",
                    "0",
                    [
                        "type zeroGradient;".into(),
                        fixed("0"),
                        "type zeroGradient;".into(),
                    ],
                ),
            ),
            (
                "0/k",
                field(
                    "k",
                    "volScalarField",
                    "[0 2 -2 0 0 0 0]",
                    &ks,
                    [fixed(&ks), io(&ks, &ks), fixed("1e-12")],
                ),
            ),
            (
                "0/omega",
                field(
                    "omega",
                    "volScalarField",
                    "[0 0 -1 0 0 0 0]",
                    &ws,
                    [
                        fixed(&ws),
                        io(&ws, &ws),
                        format!("type omegaWallFunction; value uniform {ws};"),
                    ],
                ),
            ),
            (
                "0/nut",
                field(
                    "nut",
                    "volScalarField",
                    "[0 2 -1 0 0 0 0]",
                    "0",
                    [
                        "type calculated; value uniform 0;".into(),
                        "type calculated; value uniform 0;".into(),
                        "type nutLowReWallFunction; value uniform 0;".into(),
                    ],
                ),
            ),
        ]);
        steady::write_files(dir, &files)?;
        sweep::write_json_atomic(&dir.join(INFO_FILE), self)
    }
}

/// One block of the meridian plane: its corners (x, r), the wall's two
/// first (along the hull), then the outer two; cells and grading along the
/// hull; the patch of its outer side (an index into the patch list) and,
/// when that side is an arc, the arc's midpoint.
struct Block {
    corners: [(f64, f64); 4],
    cells: u32,
    grading: f64,
    top: usize,
    arc: Option<(f64, f64)>,
}

/// A finished axisymmetric case against the towing tank.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxiResult {
    /// The case.
    pub case: AxiCase,
    /// Reynolds number on the length.
    pub reynolds: f64,
    /// Measured total resistance, N (Liu & Huang 1998).
    pub measured_n: f64,
    /// Computed drag, N (the mean over the last 200 iterations, or the last
    /// half of a shorter run), and its pressure and viscous parts.
    pub computed_n: f64,
    /// Pressure part, N.
    pub pressure_n: f64,
    /// Viscous (friction) part, N.
    pub viscous_n: f64,
    /// (computed - measured) / measured, %.
    pub error_percent: f64,
    /// Schoenherr's flat-plate friction over the wetted area, N.
    pub schoenherr_friction_n: f64,
    /// The drag's relative range over the last 200 iterations, on the means
    /// of successive pairs of iterations.
    pub settled: f64,
    /// Whether it settled to 0.2 % (or the solver's residuals met theirs).
    pub converged: bool,
    /// Iterations.
    pub iterations: u32,
    /// Cells (of the wedge).
    pub cells: u64,
    /// y+ over the hull: mean, largest.
    pub y_plus_mean: f64,
    /// Largest y+.
    pub y_plus_max: f64,
    /// Wall time, s.
    pub wall_s: f64,
}

/// Runs the case in `dir` to its result (written atomically; a finished
/// case is read back; an interrupted one restarts from its latest written
/// iteration).
pub fn run_case(dir: &Path) -> Result<AxiResult, CfdError> {
    let done = dir.join(RESULT_FILE);
    if done.exists() {
        return run::read_json(&done);
    }
    let case: AxiCase = run::read_json(&dir.join(INFO_FILE))?;
    let t0 = Instant::now();
    // The drag's range over the window on the means of successive pairs of
    // iterations: SIMPLEC's pressure on this wedge wobbles with a period of
    // two iterations (about 6 % of the drag, the friction steady).
    let settled =
        |h: &[parse::ForceSample]| h.len() >= 300 && steady::settled(h, WINDOW, true) <= TOL;
    let steady::Run {
        hist,
        residuals_met,
        cells,
    } = steady::run(dir, case.block_mesh().1, &settled)?;
    let last = hist[hist.len() - 1];
    let split = parse::force_split(dir, "forces")?;
    // Means over the settling window (a period-2 wobble of the pressure
    // part averages out; `settled` says how large it is).
    let tail = &split[split.len() - WINDOW.min(split.len() / 2).max(1)..];
    let mean = |f: &dyn Fn(&parse::SplitSample) -> f64| {
        tail.iter().map(f).sum::<f64>() / tail.len() as f64
    };
    let (pressure, viscous) = (mean(&|q| q.1[0]), mean(&|q| q.2[0]));
    let whole = 360.0 / WEDGE_DEG;
    let s = steady::settled(&hist, WINDOW, true);
    let measured = suboff::nearest(case.speed_kn).resistance_n;
    let u = case.speed();
    let reynolds = u * LENGTH_M / NU_FRESH_15C;
    let (area, _) = suboff::area_and_volume(4000);
    let (y_plus_mean, y_plus_max) = parse::yplus(dir).unwrap_or((f64::NAN, f64::NAN));
    let computed = whole * (pressure + viscous);
    let r = AxiResult {
        case,
        reynolds,
        measured_n: measured,
        computed_n: computed,
        pressure_n: whole * pressure,
        viscous_n: whole * viscous,
        error_percent: 100.0 * (computed - measured) / measured,
        schoenherr_friction_n: schoenherr(reynolds) * 0.5 * RHO_FRESH_15C * u * u * area,
        settled: s,
        converged: s <= TOL || residuals_met,
        iterations: last.iter as u32,
        cells,
        y_plus_mean,
        y_plus_max,
        wall_s: t0.elapsed().as_secs_f64(),
    };
    sweep::write_json_atomic(&done, &r)?;
    Ok(r)
}

/// Runs the towing tank's speeds (or the one nearest `speed_kn`) on
/// `mesh` under `out`, resumably; writes `suboff-axisymmetric.json`.
/// `progress(index, total, case)` is called before each case.
pub fn run(
    out: &Path,
    mesh: MeshLevel,
    speed_kn: Option<f64>,
    progress: &mut dyn FnMut(usize, usize, &AxiCase),
) -> Result<Vec<AxiResult>, CfdError> {
    let points = suboff::points(&suboff::ValidationOptions {
        speed_kn,
        ..suboff::ValidationOptions::default()
    })?;
    let cases = points
        .iter()
        .map(|p| AxiCase::new(p.speed_kn, mesh, 1.0))
        .collect::<Result<Vec<_>, _>>()?;
    steady::run_study(
        out,
        INFO_FILE,
        SUMMARY_FILE,
        &cases,
        AxiCase::name,
        AxiCase::write,
        run_case,
        progress,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mesh_has_three_blocks_on_one_wedge_and_its_axis_collapsed() {
        let c = AxiCase::new(5.92, MeshLevel::Coarse, 1.0).unwrap();
        let (text, cells) = c.block_mesh();
        assert_eq!(text.matches("hex (").count(), 3);
        assert_eq!(text.matches("polyLine").count(), 6);
        assert_eq!(text.matches("arc ").count(), 4);
        assert!((5_000..60_000).contains(&cells), "{cells}");
        // The nose's tip, the stern's tip and the two far points on the
        // axis are one vertex each: 3 blocks x 8 corners, shared corners
        // merged, 4 axis points single: 16 - 4 + ... counted directly.
        let vertices = text
            .split("vertices\n(\n")
            .nth(1)
            .unwrap()
            .split(");")
            .next()
            .unwrap()
            .lines()
            .count();
        // 8 distinct meridian points, 4 of them on the axis: 4 x 2 + 4.
        assert_eq!(vertices, 12, "{text}");
        for patch in ["inlet", "outlet", "top", "hull", "front", "back"] {
            assert!(text.contains(&format!("    {patch} {{ type")), "{patch}");
        }
    }

    #[test]
    fn finer_levels_have_more_cells_and_the_first_cell_follows_y_plus() {
        let cells = |m| AxiCase::new(5.92, m, 1.0).unwrap().block_mesh().1;
        assert!(cells(MeshLevel::Coarse) < cells(MeshLevel::Medium));
        assert!(cells(MeshLevel::Medium) < cells(MeshLevel::Fine));
        let a = AxiCase::new(5.92, MeshLevel::Medium, 1.0).unwrap();
        let b = AxiCase::new(5.92, MeshLevel::Medium, 0.5).unwrap();
        assert!((a.first_cell_m() / b.first_cell_m() - 2.0).abs() < 1e-12);
        // Faster: a thinner first cell for the same y+.
        let f = AxiCase::new(10.0, MeshLevel::Medium, 1.0).unwrap();
        assert!(f.first_cell_m() < a.first_cell_m());
    }

    #[test]
    fn refuses_what_it_cannot_compute() {
        assert!(AxiCase::new(0.0, MeshLevel::Medium, 1.0).is_err());
        assert!(AxiCase::new(5.92, MeshLevel::Draft, 1.0).is_err());
        assert!(AxiCase::new(5.92, MeshLevel::Fine, 5.0).is_err());
        assert!(AxiCase::new(f64::NAN, MeshLevel::Fine, 1.0).is_err());
    }

    #[test]
    fn writes_a_wall_resolved_wedge_case() {
        let dir = tempfile::tempdir().unwrap();
        let c = AxiCase::new(5.92, MeshLevel::Coarse, 1.0).unwrap();
        c.write(dir.path()).unwrap();
        let nut = std::fs::read_to_string(dir.path().join("0/nut")).unwrap();
        assert!(nut.contains("hull { type nutLowReWallFunction"), "{nut}");
        let u = std::fs::read_to_string(dir.path().join("0/U")).unwrap();
        assert!(u.contains("\"(front|back)\" { type wedge; }"), "{u}");
        let sol = std::fs::read_to_string(dir.path().join("system/fvSolution")).unwrap();
        assert!(sol.contains("nNonOrthogonalCorrectors 2;"));
        let back: AxiCase = run::read_json(&dir.path().join(INFO_FILE)).unwrap();
        assert_eq!(back, c);
    }
}
