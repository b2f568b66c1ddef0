//! The case writer: a complete OpenFOAM v1912 case (blockMesh background,
//! surfaceFeatureExtract, snappyHexMesh with prism layers, steady simpleFoam
//! with k-omega SST, the paper's turbulence model in Sect. 2.1) for the hull
//! with its bow deflected by (alpha, beta, s), or for any closed STL.
//!
//! Frames: the surface is written in the vehicle's body axes (x forward, y
//! starboard, z down; nose at the origin, the tail at x = -L), so the
//! `forces` function objects report X, Y, Z and K, M, N in the body frame
//! directly, about the reference point on the axis (`x_ref`, by default
//! mid-length, where `hugmb hydro` tables put their moments). The vehicle
//! moves at (u, v, w) = V (cos a cos b, sin b, sin a cos b) through still
//! water (a: angle of attack, b: sideslip), so the water's velocity relative
//! to the body, the far-field value, is -(u, v, w). Every outer face of the
//! background block is one far-field patch with freestream conditions, so
//! the inflow direction alone sets the angles and the mesh is reused across
//! angles of attack and sideslip (and speeds).
//!
//! Mesh levels (background cell h, surface levels on it): `draft` (a quick
//! look: h = L/4, body level 3, appendages 4, one layer), `coarse` h = L/4,
//! `medium` h = L/(4 sqrt 2), `fine` h = L/8, all with the body at level 5,
//! wings and fin at level 6, distance bands at levels 4 and 3, a wake box at
//! level 2 and three prism layers: one refinement ratio sqrt(2) between
//! levels (Celik et al. 2008 ask for more than 1.3). Cells for the default
//! hull with its bow at home: draft 27 358, coarse 145 009, medium 291 344
//! (fine not meshed yet). The box reaches 3 L
//! upstream, 6 L downstream and 2 L to the sides (the setup measured on these
//! machines, shared notes), shifted by a fraction of a cell so that no cell
//! face lies on the axis or a wing's surface.

use crate::error::CfdError;
use crate::template::render;
use hugmb_hydro::{HullParams, Mesh, hull_solids};
use hugmb_mechanism::Attitude;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

macro_rules! tpl {
    ($name:literal) => {
        ($name, include_str!(concat!("../templates/", $name)))
    };
}

const BLOCK: (&str, &str) = tpl!("blockMeshDict");
const BLOCK_SECTION: (&str, &str) = tpl!("blockMeshDict.section");
const EXTRUDE: (&str, &str) = tpl!("extrudeMeshDict");
const CREATE_PATCH: (&str, &str) = tpl!("createPatchDict");
const CONTROL_SECTION: (&str, &str) = tpl!("section/controlDict");
const SCHEMES_SECTION: (&str, &str) = tpl!("section/fvSchemes");
const SOLUTION_SECTION: (&str, &str) = tpl!("section/fvSolution");

/// A 2D section's run: at most this many body lengths of travel (it stops
/// sooner once its shedding is periodic).
pub const SECTION_END_LENGTHS: f64 = 60.0;
const FEATURES: (&str, &str) = tpl!("surfaceFeatureExtractDict");
const SNAPPY: (&str, &str) = tpl!("snappyHexMeshDict");
const CONTROL: (&str, &str) = tpl!("controlDict");
const FORCES: (&str, &str) = tpl!("forces.fo");
const SCHEMES: (&str, &str) = tpl!("fvSchemes");
const SOLUTION: (&str, &str) = tpl!("fvSolution");
const DECOMPOSE: (&str, &str) = tpl!("decomposeParDict");
const TRANSPORT: (&str, &str) = tpl!("transportProperties");
const TURBULENCE: (&str, &str) = tpl!("turbulenceProperties");
const SRF: (&str, &str) = tpl!("SRFProperties");
const UREL: (&str, &str) = tpl!("Urel");
const P_SRF: (&str, &str) = tpl!("p.srf");
/// The initial fields (name, template).
pub(crate) const FIELDS: [(&str, &str); 5] =
    [tpl!("U"), tpl!("p"), tpl!("k"), tpl!("omega"), tpl!("nut")];

/// Mesh resolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum MeshLevel {
    /// A quick look (smoke tests, checking a setup): background L/4, the
    /// body at level 3, appendages at 4, one prism layer; not for numbers.
    Draft,
    /// Background cell L/4 (1.45e5 cells for the default hull).
    Coarse,
    /// Background cell L/(4 sqrt 2) (2.9e5 cells for the default hull).
    Medium,
    /// Background cell L/8.
    Fine,
}

impl MeshLevel {
    /// Parses `coarse`, `medium` or `fine`.
    pub fn parse(s: &str) -> Result<Self, CfdError> {
        match s {
            "draft" => Ok(MeshLevel::Draft),
            "coarse" => Ok(MeshLevel::Coarse),
            "medium" => Ok(MeshLevel::Medium),
            "fine" => Ok(MeshLevel::Fine),
            _ => Err(CfdError::invalid(
                "mesh",
                s,
                "draft, coarse, medium or fine",
            )),
        }
    }

    /// The level's name.
    pub fn name(self) -> &'static str {
        match self {
            MeshLevel::Draft => "draft",
            MeshLevel::Coarse => "coarse",
            MeshLevel::Medium => "medium",
            MeshLevel::Fine => "fine",
        }
    }

    /// Refinement levels on the background: (body surface, appendages and
    /// feature edges, near distance band, far band, wake box, prism layers).
    pub fn levels(self) -> (u32, u32, u32, u32, u32, u32) {
        match self {
            MeshLevel::Draft => (3, 4, 2, 1, 1, 1),
            _ => (5, 6, 4, 3, 2, 3),
        }
    }

    /// Background cell size over the body length.
    pub fn background_over_length(self) -> f64 {
        match self {
            MeshLevel::Draft | MeshLevel::Coarse => 0.25,
            MeshLevel::Medium => 0.25 / std::f64::consts::SQRT_2,
            MeshLevel::Fine => 0.125,
        }
    }
}

/// The free stream's turbulence between the inlet and the body.
///
/// k-omega SST lets the inlet's turbulence (1 % intensity, nu_t / nu = 10)
/// decay on its way to the body: over the 3 L upstream it falls by orders
/// of magnitude, so a body's boundary layer starts laminar in the RANS and
/// turns turbulent where the model lets it (on the SUBOFF hull at Re
/// 1.2e7, 0.4 m behind the nose on the fine mesh and 1.3 m on the coarse
/// one; docs/VALIDATION.md, session 10). Spalart &
/// Rumsey (2007, AIAA J 45(10), "Effective inflow conditions for turbulence
/// models in aerodynamic calculations") hold it at the inlet value with
/// source terms (v1912's kOmegaSST `decayControl`, kInf and omegaInf).
///
/// Held at the inlet's values (`Sustained`), the frequency scale is
/// omega L / U = 1.5e-5 Re: 10 for the glider, 175 for SUBOFF, far above
/// the shear rates of the outer boundary layer, which Spalart & Rumsey say
/// it must stay below. The flat plate showed what that does (plate module,
/// docs/VALIDATION.md, session 11): at Re 1.17e7 it damps the boundary
/// layer's turbulence: C_F falls to 0.79 of Schoenherr's line, against 0.92
/// with the ambient values. `Ambient`
/// holds instead the ambient values Menter (1994, AIAA J 32(8)) recommends,
/// omega = 5 U / L (his range 1-10) with nu_t / nu = 10, from the inlet on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Freestream {
    /// As SST lets it decay: every case of sessions 3-9 (the committed
    /// tables, sections and free turns).
    #[default]
    Decaying,
    /// Held at the inlet's value up to the body (Spalart & Rumsey 2007).
    Sustained,
    /// Menter's ambient values, omega = 5 U / L and nu_t / nu = 10, at the
    /// inlet and held up to the body.
    Ambient,
}

impl Freestream {
    /// The name in manifests and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Freestream::Decaying => "decaying",
            Freestream::Sustained => "sustained",
            Freestream::Ambient => "ambient",
        }
    }

    /// Whether this is the default (left out of a case's JSON).
    pub fn is_decaying(&self) -> bool {
        *self == Freestream::Decaying
    }

    /// The inlet's turbulence (k, omega) for a body of length `length` (m)
    /// at `speed` (m/s) in a fluid of `nu` (m^2/s): 1 % intensity and
    /// nu_t / nu = 10, or for `Ambient` omega = 5 U / L and nu_t / nu = 10.
    pub fn inlet(self, speed: f64, length: f64, nu: f64) -> (f64, f64) {
        match self {
            Freestream::Ambient => {
                let w = 5.0 * speed / length;
                (10.0 * nu * w, w)
            }
            Freestream::Decaying | Freestream::Sustained => {
                let k = 1.5 * (0.01 * speed).powi(2);
                (k, k / (10.0 * nu))
            }
        }
    }

    /// The kOmegaSST coefficients that hold (k, omega) up to the body
    /// (none when decaying: the model's defaults).
    pub fn sst_coeffs(self, (k, w): (f64, f64)) -> String {
        match self {
            Freestream::Decaying => String::new(),
            Freestream::Sustained | Freestream::Ambient => {
                format!(" kOmegaSSTCoeffs {{ decayControl yes; kInf {k:e}; omegaInf {w:e}; }}")
            }
        }
    }
}

/// The turbulent viscosity's wall condition.
///
/// The glider's coarse cases have their first cells at y+ 14-33 (the
/// buffer layer), where the standard wall function (nutk: the log law,
/// laminar below y+ 11) and Spalding's single law of the wall (valid
/// through the sublayer, buffer and log layers) part: its straight-running
/// drag is 0.988 N with nutk and 1.179 N with Spalding's (docs/VALIDATION.md,
/// session 10). On the SUBOFF hull at y+ 270 they agree within 1.2 % under
/// the sustained free stream, but not under Menter's ambient one (medium
/// mesh, 5.92 kn: 78.8 N with nutk, 88.4 N with Spalding's, 87.4 N
/// measured): with little k at the nose, nutk's y+ (from k) falls into its
/// laminar branch and the first fifth of the hull keeps a laminar-like
/// friction, where Spalding's (u_tau from the velocity) is turbulent from
/// the nose as the wall-resolved wedge is (`hugmb cfd wall`; session 12).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WallFunction {
    /// nutkWallFunction: every case of sessions 3-9 (the committed tables).
    #[default]
    Nutk,
    /// nutUSpaldingWallFunction (Spalding 1961).
    Spalding,
}

impl WallFunction {
    /// The name in manifests and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            WallFunction::Nutk => "nutk",
            WallFunction::Spalding => "spalding",
        }
    }

    /// OpenFOAM's boundary condition.
    pub fn foam_type(self) -> &'static str {
        match self {
            WallFunction::Nutk => "nutkWallFunction",
            WallFunction::Spalding => "nutUSpaldingWallFunction",
        }
    }

    /// Whether this is the default (left out of a case's JSON).
    pub fn is_nutk(&self) -> bool {
        *self == WallFunction::Nutk
    }
}

/// Where the background mesh's lattice lies across the body's plane of
/// symmetry (the x-z plane, y = 0).
///
/// `Offset`, every case through session 13 (the committed tables): the
/// lattice shifted 0.3 h off the axis in y and z, so the hull's port and
/// starboard sides are cut differently by the cells (at the fin's level,
/// 0.3 of a cell). `Mirror` (session 14): the lattice symmetric about
/// y = 0 (z stays offset), so the cells are mirror images about the x-z
/// plane (to snappyHexMesh's own ordering) and a case at -beta meshes as
/// the mirror of the one at +beta. On the medium mesh at beta = 0 the
/// straight case's spurious yaw moment (a flow state the steady solver
/// finds behind the fin) fell from 0.11 to 0.034 N m with it
/// (docs/VALIDATION.md, session 14).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Lattice {
    /// Shifted 0.3 h off the axis in y and z (the committed tables).
    #[default]
    Offset,
    /// Symmetric about y = 0; shifted 0.3 h in z.
    Mirror,
}

impl Lattice {
    /// The name in manifests and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Lattice::Offset => "offset",
            Lattice::Mirror => "mirror",
        }
    }

    /// Whether this is the default (left out of a case's JSON).
    pub fn is_offset(&self) -> bool {
        *self == Lattice::Offset
    }
}

/// The body: its surface as named closed solids, and its reference values.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The STL text (one solid per part).
    pub stl: String,
    /// The parts (solid names = wall patches).
    pub parts: Vec<String>,
    /// Reference length (the body length), m.
    pub length: f64,
    /// Reference area for coefficients, m^2.
    pub ref_area: f64,
    /// Reference point on the axis (body x), m.
    pub x_ref: f64,
    /// Bounding box (min, max), m.
    pub bounds: ([f64; 3], [f64; 3]),
    /// A 2D section (prisms across the plane z = 0; [`Body::section`]):
    /// meshed on a slab and extruded into one layer, loads per metre of
    /// span.
    pub section: bool,
}

fn bounds_of(meshes: &[&Mesh]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for m in meshes {
        for t in &m.triangles {
            for v in t {
                for k in 0..3 {
                    lo[k] = lo[k].min(v[k]);
                    hi[k] = hi[k].max(v[k]);
                }
            }
        }
    }
    (lo, hi)
}

impl Body {
    /// The design's hull with the bow at `att` and stroke `s` (m); reference
    /// area the frontal area pi D^2 / 4, reference point at mid-length.
    pub fn from_hull(hull: &HullParams, att: Attitude, s: f64) -> Self {
        let solids = hull_solids(hull, att, s, 200, 64);
        let meshes: Vec<&Mesh> = solids.iter().map(|s| &s.mesh).collect();
        Body {
            stl: hugmb_hydro::solids_to_stl(&solids),
            parts: solids.iter().map(|s| s.part.name().to_string()).collect(),
            length: hull.length,
            ref_area: std::f64::consts::PI * 0.25 * hull.diameter * hull.diameter,
            x_ref: -0.5 * hull.length,
            bounds: bounds_of(&meshes),
            section: false,
        }
    }

    /// Any closed ASCII STL (one or more named solids) in metres, nose at the
    /// origin, axis along -x from it (the body frame; an STL with its axis
    /// along +x is mirrored onto it), with its reference length and area;
    /// reference point at mid-length.
    pub fn from_stl(path: &Path, length: f64, ref_area: f64) -> Result<Self, CfdError> {
        if !(length > 0.0 && length.is_finite()) {
            return Err(CfdError::invalid(
                "--length-m",
                length,
                "a finite length > 0",
            ));
        }
        if !(ref_area > 0.0 && ref_area.is_finite()) {
            return Err(CfdError::invalid(
                "--ref-area-m2",
                ref_area,
                "a finite area > 0",
            ));
        }
        let text = std::fs::read_to_string(path).map_err(|e| CfdError::io(path, e))?;
        let surf = |what: String| CfdError::Surface {
            path: path.display().to_string(),
            what,
        };
        let mut solids = parse_ascii_stl(&text).map_err(surf)?;
        let (lo, hi) = bounds_of(&solids.iter().map(|s| &s.1).collect::<Vec<_>>());
        if hi[0] - lo[0] <= 0.0 {
            return Err(surf("the surface has no extent along x".into()));
        }
        // Axis along +x: mirror x (and y, to keep a right-handed frame).
        if lo[0] >= -1e-6 * length && hi[0] > 0.0 {
            for (_, m) in &mut solids {
                for t in &mut m.triangles {
                    for v in t.iter_mut() {
                        v[0] = -v[0];
                        v[1] = -v[1];
                    }
                }
            }
        }
        for (name, m) in &solids {
            m.check_closed()
                .map_err(|e| surf(format!("solid {name}: {e}")))?;
            if m.volume().abs() <= 0.0 {
                return Err(surf(format!("solid {name} encloses no volume")));
            }
        }
        let meshes: Vec<&Mesh> = solids.iter().map(|s| &s.1).collect();
        let bounds = bounds_of(&meshes);
        let mut stl = String::new();
        for (name, m) in &solids {
            stl.push_str(&m.to_stl(name));
        }
        Ok(Body {
            stl,
            parts: solids.iter().map(|s| s.0.clone()).collect(),
            length,
            ref_area,
            x_ref: -0.5 * length,
            bounds,
            section: false,
        })
    }
}

/// Whether a line between two neighbouring cell centres of the background
/// lattice (origin `min`, cell `h`) crosses a triangle of the surface `stl`
/// (tested near the body's `bounds` only, the Moller-Trumbore test).
fn lattice_sees(
    stl: &str,
    min: [f64; 3],
    h: f64,
    bounds: ([f64; 3], [f64; 3]),
) -> Result<bool, CfdError> {
    let solids = parse_ascii_stl(stl).map_err(|what| CfdError::Surface {
        path: "constant/triSurface/hull.stl".into(),
        what,
    })?;
    let (lo, hi) = bounds;
    // Centre indices whose cell centre lies within h of the bounds.
    let range = |k: usize| {
        let a = ((lo[k] - h - min[k]) / h - 0.5).floor() as i64;
        let b = ((hi[k] + h - min[k]) / h - 0.5).ceil() as i64;
        a..=b
    };
    let centre = |i: i64, j: i64, k: i64| {
        [
            min[0] + (i as f64 + 0.5) * h,
            min[1] + (j as f64 + 0.5) * h,
            min[2] + (k as f64 + 0.5) * h,
        ]
    };
    let tris: Vec<&[[f64; 3]; 3]> = solids.iter().flat_map(|(_, m)| &m.triangles).collect();
    for i in range(0) {
        for j in range(1) {
            for k in range(2) {
                let a = centre(i, j, k);
                for b in [
                    centre(i + 1, j, k),
                    centre(i, j + 1, k),
                    centre(i, j, k + 1),
                ] {
                    if tris.iter().any(|t| segment_hits(a, b, t)) {
                        return Ok(true);
                    }
                }
            }
        }
    }
    Ok(false)
}

/// Whether the segment a-b crosses the triangle t (Moller & Trumbore 1997).
fn segment_hits(a: [f64; 3], b: [f64; 3], t: &[[f64; 3]; 3]) -> bool {
    let sub = |p: [f64; 3], q: [f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
    let cross = |p: [f64; 3], q: [f64; 3]| {
        [
            p[1] * q[2] - p[2] * q[1],
            p[2] * q[0] - p[0] * q[2],
            p[0] * q[1] - p[1] * q[0],
        ]
    };
    let dot = |p: [f64; 3], q: [f64; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
    let d = sub(b, a);
    let (e1, e2) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let p = cross(d, e2);
    let det = dot(e1, p);
    if det.abs() < 1e-300 {
        return false;
    }
    let s = sub(a, t[0]);
    let u = dot(s, p) / det;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let q = cross(s, e1);
    let v = dot(d, q) / det;
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    let w = dot(e2, q) / det;
    (0.0..=1.0).contains(&w)
}

/// Reads an ASCII STL into (solid name, triangles); unnamed solids are
/// called `body`, `body2`, ...
pub fn parse_ascii_stl(text: &str) -> Result<Vec<(String, Mesh)>, String> {
    let mut out: Vec<(String, Mesh)> = Vec::new();
    let mut cur: Option<(String, Mesh)> = None;
    let mut verts: Vec<[f64; 3]> = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("solid") => {
                let name: String = w
                    .next()
                    .map(|s| {
                        s.chars()
                            .filter(|c| c.is_ascii_alphanumeric() || *c == '_')
                            .collect()
                    })
                    .filter(|s: &String| !s.is_empty())
                    .unwrap_or_else(|| {
                        if out.is_empty() {
                            "body".into()
                        } else {
                            format!("body{}", out.len() + 1)
                        }
                    });
                cur = Some((name, Mesh::default()));
            }
            Some("vertex") => {
                let v: Vec<f64> = w.filter_map(|s| s.parse().ok()).collect();
                if v.len() != 3 || v.iter().any(|x| !x.is_finite()) {
                    return Err(format!(
                        "line {}: a vertex needs three finite numbers",
                        ln + 1
                    ));
                }
                verts.push([v[0], v[1], v[2]]);
            }
            Some("endloop") => {
                if verts.len() != 3 {
                    return Err(format!("line {}: a facet needs three vertices", ln + 1));
                }
                let c = cur
                    .as_mut()
                    .ok_or_else(|| format!("line {}: a facet outside a solid", ln + 1))?;
                c.1.triangles.push([verts[0], verts[1], verts[2]]);
                verts.clear();
            }
            Some("endsolid") => {
                if let Some(c) = cur.take() {
                    out.push(c);
                }
            }
            _ => {}
        }
    }
    if let Some(c) = cur.take() {
        out.push(c);
    }
    if out.iter().all(|s| s.1.triangles.is_empty()) {
        return Err("no triangles (an ASCII STL is expected: solid / facet / vertex)".into());
    }
    out.retain(|s| !s.1.triangles.is_empty());
    Ok(out)
}

/// The flow of one case.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inflow {
    /// Speed through the water, m/s.
    pub speed: f64,
    /// Angle of attack, rad.
    pub aoa: f64,
    /// Sideslip, rad.
    pub sideslip: f64,
    /// The body's pitch rate q, rad/s (a rotating-arm case when q or r is
    /// not zero; left out of the JSON when zero).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub pitch_rate: f64,
    /// The body's yaw rate r, rad/s.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub yaw_rate: f64,
}

/// A rotating-arm case: the frame that turns with the body (OpenFOAM's
/// single rotating frame, `SRFSimpleFoam`), body axes.
///
/// The body moves with velocity V at the reference point P and turns at
/// Omega = (0, q, r). Split V = V_perp + V_ax along Omega; the motion is a
/// rotation about the axis through C = P + (Omega x V) / |Omega|^2 (then
/// Omega x (P - C) = V_perp) and a slide V_ax along it (a helix; none when
/// V is normal to Omega). In the frame that turns with the body about C
/// and slides with it, the body is still and the still water moves at
/// U_rel(x) = -V_ax - Omega x (x - C): OpenFOAM's `SRFFreestreamVelocity`
/// with the absolute free stream U_inf = -V_ax. The water at rest has a
/// uniform pressure in this frame (the convective, Coriolis and
/// centrifugal terms of a rigid rotation cancel), so the wall loads are the
/// hydrodynamic loads of the steady turn, added-mass (Munk) terms
/// included, as a rotating-arm test measures them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotatingFrame {
    /// A point on the rotation axis (C), body axes, m.
    pub origin: [f64; 3],
    /// The axis, unit, along Omega.
    pub axis: [f64; 3],
    /// |Omega| in revolutions per minute (OpenFOAM's `rpm` model).
    pub rpm: f64,
    /// The absolute free stream in the sliding frame (-V_ax), m/s.
    pub u_inf: [f64; 3],
}

impl Inflow {
    /// The body's angular velocity (p, q, r), rad/s.
    pub fn rates(&self) -> [f64; 3] {
        [0.0, self.pitch_rate, self.yaw_rate]
    }

    /// Whether the body turns (a rotating-frame case).
    pub fn is_rotating(&self) -> bool {
        self.pitch_rate != 0.0 || self.yaw_rate != 0.0
    }

    /// The rotating frame of a turning body whose reference point is at
    /// body x = `x_ref` on the axis; `None` when it does not turn.
    pub fn rotating_frame(&self, x_ref: f64) -> Option<RotatingFrame> {
        if !self.is_rotating() {
            return None;
        }
        let om = self.rates();
        let w = self.water_velocity();
        let v = [-w[0], -w[1], -w[2]];
        let o2: f64 = om.iter().map(|x| x * x).sum();
        let on = o2.sqrt();
        let c = hugmb_mechanism::motion::cross3(om, v);
        let along = (0..3).map(|k| om[k] * v[k]).sum::<f64>() / o2;
        Some(RotatingFrame {
            origin: [x_ref + c[0] / o2, c[1] / o2, c[2] / o2],
            axis: [om[0] / on, om[1] / on, om[2] / on],
            rpm: on * 60.0 / std::f64::consts::TAU,
            u_inf: [-along * om[0], -along * om[1], -along * om[2]],
        })
    }

    /// The water's velocity relative to the body, body axes, m/s.
    pub fn water_velocity(&self) -> [f64; 3] {
        let (a, b, v) = (self.aoa, self.sideslip, self.speed);
        [-v * a.cos() * b.cos(), -v * b.sin(), -v * a.sin() * b.cos()]
    }

    /// The unit vector along which drag acts (the water's velocity relative
    /// to the body, against the body's motion), body axes.
    pub fn drag_direction(&self) -> [f64; 3] {
        let w = self.water_velocity();
        let s = self.speed.max(f64::MIN_POSITIVE);
        [w[0] / s, w[1] / s, w[2] / s]
    }
}

/// Everything a case is made of.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseSpec {
    /// The body.
    pub body: Body,
    /// The flow.
    pub inflow: Inflow,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu: f64,
    /// Mesh resolution.
    pub mesh: MeshLevel,
    /// Iteration limit.
    pub max_iter: u32,
    /// MPI ranks the case is decomposed for (1: serial).
    pub np: u32,
    /// The free stream's turbulence on its way to the body.
    pub freestream: Freestream,
    /// The turbulent viscosity's wall condition.
    pub wall: WallFunction,
    /// The background lattice across the plane of symmetry.
    pub lattice: Lattice,
}

/// What the runner needs to know of a case (written beside it as
/// [`INFO_FILE`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseInfo {
    /// The flow.
    pub inflow: Inflow,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu: f64,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// Reference length, m.
    pub length: f64,
    /// Reference area, m^2.
    pub ref_area: f64,
    /// Reference point on the axis (body x), m.
    pub x_ref: f64,
    /// Wall patches.
    pub parts: Vec<String>,
    /// MPI ranks the case is decomposed for.
    pub np: u32,
    /// Iteration limit.
    pub max_iter: u32,
    /// A 2D section (loads per metre of span); left out of the JSON of a
    /// 3D case.
    #[serde(default, skip_serializing_if = "is_false")]
    pub section: bool,
    /// The free stream's turbulence (left out when decaying: the cases
    /// written before it was a choice).
    #[serde(default, skip_serializing_if = "Freestream::is_decaying")]
    pub freestream: Freestream,
    /// The wall condition of nu_t (left out when nutk: the cases written
    /// before it was a choice).
    #[serde(default, skip_serializing_if = "WallFunction::is_nutk")]
    pub wall: WallFunction,
    /// The background lattice (left out when offset: the cases written
    /// before it was a choice).
    #[serde(default, skip_serializing_if = "Lattice::is_offset")]
    pub lattice: Lattice,
    /// A 3D case continued in time from a steady one ([`crate::urans`]):
    /// its run goes to the plan's end time and averages the loads over the
    /// plan's window; left out of the JSON of a steady case.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transient: Option<crate::urans::UransPlan>,
}

impl CaseInfo {
    /// Whether the case runs in time (pimpleFoam): a 2D section, or a 3D
    /// case continued from a steady one.
    pub fn is_transient(&self) -> bool {
        self.section || self.transient.is_some()
    }
}

/// The water's density and viscosity, each in its range, naming the field.
pub(crate) fn check_fluid(rho: f64, nu: f64) -> Result<(), CfdError> {
    if !(rho > 100.0 && rho < 3000.0) {
        return Err(CfdError::invalid("rho", rho, "100 < rho < 3000 kg/m^3"));
    }
    if !(nu > 1e-8 && nu < 1e-3) {
        return Err(CfdError::invalid("nu", nu, "1e-8 < nu < 1e-3 m^2/s"));
    }
    Ok(())
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// The file beside a case that holds its [`CaseInfo`].
pub const INFO_FILE: &str = "hugmb-case.json";

/// Default iteration limit of a case.
pub const DEFAULT_MAX_ITER: u32 = 1500;

impl CaseSpec {
    /// Checks every value, naming the field.
    pub fn validate(&self) -> Result<(), CfdError> {
        let i = &self.inflow;
        if !(i.speed > 0.0 && i.speed <= 20.0) {
            return Err(CfdError::invalid(
                "speed_m_s",
                i.speed,
                "0 < speed <= 20 m/s",
            ));
        }
        if !(i.aoa.abs() <= 45f64.to_radians()) {
            return Err(CfdError::invalid(
                "aoa_deg",
                i.aoa.to_degrees(),
                "-45 to 45 deg",
            ));
        }
        if !(i.sideslip.abs() <= 45f64.to_radians()) {
            return Err(CfdError::invalid(
                "sideslip_deg",
                i.sideslip.to_degrees(),
                "-45 to 45 deg",
            ));
        }
        // A rotating-arm case: the turn's radius at least 2 L (a
        // non-dimensional rate |Omega| L / V of at most 0.5), beyond which
        // the body's own wake curves back into the box.
        let l = self.body.length;
        for (name, rate) in [
            ("pitch_rate_deg_s", i.pitch_rate),
            ("yaw_rate_deg_s", i.yaw_rate),
        ] {
            if !(rate.is_finite() && rate.abs() * l <= 0.5 * i.speed) {
                return Err(CfdError::invalid(
                    name,
                    rate.to_degrees(),
                    &format!(
                        "|rate| L / V <= 0.5 (at most {:.2} deg/s at {} m/s for L = {} m: a turn's radius of at least 2 L)",
                        (0.5 * i.speed / l).to_degrees(),
                        i.speed,
                        l
                    ),
                ));
            }
        }
        if self.body.section {
            for (name, v) in [
                ("aoa_deg", i.aoa),
                ("pitch_rate_deg_s", i.pitch_rate),
                ("yaw_rate_deg_s", i.yaw_rate),
            ] {
                if v != 0.0 {
                    return Err(CfdError::invalid(
                        name,
                        v.to_degrees(),
                        "0 for a 2D section (it lies in the plane of beta, and its transient run has no rotating frame yet): sideslip only",
                    ));
                }
            }
        }
        check_fluid(self.rho, self.nu)?;
        if !(10..=100_000).contains(&self.max_iter) {
            return Err(CfdError::invalid("max_iter", self.max_iter, "10 to 100000"));
        }
        if !(1..=1024).contains(&self.np) {
            return Err(CfdError::invalid("np", self.np, "1 to 1024 ranks"));
        }
        Ok(())
    }

    /// The summary the runner reads back.
    pub fn info(&self) -> CaseInfo {
        CaseInfo {
            inflow: self.inflow,
            rho: self.rho,
            nu: self.nu,
            mesh: self.mesh,
            length: self.body.length,
            ref_area: self.body.ref_area,
            x_ref: self.body.x_ref,
            parts: self.body.parts.clone(),
            np: self.np,
            max_iter: self.max_iter,
            section: self.body.section,
            freestream: self.freestream,
            wall: self.wall,
            lattice: self.lattice,
            transient: None,
        }
    }

    /// The kOmegaSST coefficients the free stream asks for (none when
    /// decaying: the model's defaults).
    fn sst_coeffs(&self) -> String {
        self.freestream.sst_coeffs(self.turbulence())
    }

    /// Inlet turbulence (k, omega): [`Freestream::inlet`] for this body.
    pub fn turbulence(&self) -> (f64, f64) {
        self.freestream
            .inlet(self.inflow.speed, self.body.length, self.nu)
    }

    /// The case's text files, (relative path, content), in writing order.
    pub fn files(&self) -> Result<Vec<(PathBuf, String)>, CfdError> {
        self.validate()?;
        let b = &self.body;
        let l = b.length;
        let h = self.mesh.background_over_length() * l;
        let (lo, hi) = b.bounds;
        // The box: 3 L upstream, 6 L downstream, 2 L sideways, a whole
        // number of cells, shifted off the axis by 0.3 h. A 2D section is
        // blunter (its wings lie across the flow) and its blockage acts in
        // one plane only: 10 L downstream and 5 L to either side (a first
        // run in the 3D box drew Cp near -1 across the whole wake side).
        let cells = |len: f64| (len / h).ceil().max(1.0);
        let (down, side) = if b.section { (10.0, 5.0) } else { (6.0, 2.0) };
        let nx = cells(hi[0] - lo[0] + (3.0 + down) * l);
        let nyz = cells(2.0 * side * l + (hi[1] - lo[1]).max(hi[2] - lo[2]));
        let xmax = hi[0] + 3.0 * l + 0.3 * h;
        let xmin = xmax - nx * h;
        let mut zmin = -0.5 * nyz * h - 0.3 * h;
        // Symmetric about y = 0 on request (a body the lattice would not
        // see, below, is moved off it as before).
        let mut ymin = match self.lattice {
            Lattice::Offset => zmin,
            Lattice::Mirror => -0.5 * nyz * h,
        };
        // snappyHexMesh refines towards a surface only where a line between
        // two neighbouring background cell centres crosses it, and only
        // before its distance shells: a slender body with nothing across
        // the flow (a body of revolution: the towing-tank validation's
        // SUBOFF) can lie between the centres and stay at the shells'
        // level (a first SUBOFF mesh had 1274 faces on the hull, 3x too
        // little friction). Where no centre line crosses the body, the
        // lattice moves so one line of centres runs along the body's
        // middle, 0.05 h off it in y and z (the nose's apex is a vertex).
        if !b.section && !lattice_sees(&b.stl, [xmin, ymin, zmin], h, b.bounds)? {
            let mid = |k: usize| 0.5 * (lo[k] + hi[k]) + 0.05 * h;
            // The lattice origin nearest `min` with a cell centre at `m`.
            let snap = |m: f64, min: f64| m - (((m - min) / h - 0.5).round() + 0.5) * h;
            ymin = snap(mid(1), ymin);
            zmin = snap(mid(2), zmin);
            if !lattice_sees(&b.stl, [xmin, ymin, zmin], h, b.bounds)? {
                return Err(CfdError::invalid(
                    "mesh",
                    self.mesh.name(),
                    "a level whose background cell (h) is small enough that a line between \
                     two cell centres crosses the body's surface: a finer level",
                ));
            }
        }
        let (ymax, zmax) = (ymin + nyz * h, zmin + nyz * h);
        let n = |x: f64| format!("{}", x as u64);
        let g = |x: f64| format!("{x:.6}");
        // A section's slab is one cell thick, across z from 0 to h.
        let (zmin, zmax) = if b.section { (0.0, h) } else { (zmin, zmax) };
        let block_tpl = if b.section { BLOCK_SECTION } else { BLOCK };
        let block = render(
            block_tpl.0,
            block_tpl.1,
            &[
                ("xmin", g(xmin)),
                ("xmax", g(xmax)),
                ("ymin", g(ymin)),
                ("ymax", g(ymax)),
                ("zmin", g(zmin)),
                ("zmax", g(zmax)),
                ("nx", n(nx)),
                ("ny", n(nyz)),
                ("nz", n(nyz)),
            ],
        )?;
        let appendage = |p: &str| p == "wings" || p == "fin";
        let (body_level, app_level, dist1, dist2, wake_level, n_layers) = self.mesh.levels();
        let mut regions = String::new();
        let mut levels = String::new();
        let mut layers = String::new();
        for p in &b.parts {
            regions.push_str(&format!("            {p} {{ name {p}; }}\n"));
            let lv = if appendage(p) { app_level } else { body_level };
            levels.push_str(&format!(
                "                {p} {{ level ({lv} {lv}); patchInfo {{ type wall; }} }}\n"
            ));
            layers.push_str(&format!("        {p} {{ nSurfaceLayers {n_layers}; }}\n"));
        }
        let snappy = render(
            SNAPPY.0,
            SNAPPY.1,
            &[
                ("level", self.mesh.name().into()),
                ("h", g(h)),
                ("body_level", body_level.to_string()),
                ("app_level", app_level.to_string()),
                ("layers", n_layers.to_string()),
                ("regions", regions.trim_end().into()),
                ("surface_levels", levels.trim_end().into()),
                ("layer_spec", layers.trim_end().into()),
                ("wake_xmin", g(lo[0] - 1.5 * l)),
                ("wake_xmax", g(hi[0] + 0.1 * l)),
                ("wake_ymin", g(lo[1] - 0.1 * l)),
                ("wake_ymax", g(hi[1] + 0.1 * l)),
                ("wake_zmin", g(if b.section { -h } else { lo[2] - 0.1 * l })),
                (
                    "wake_zmax",
                    g(if b.section { 2.0 * h } else { hi[2] + 0.1 * l }),
                ),
                ("d1", g(0.0375 * l)),
                ("dist_level1", dist1.to_string()),
                ("d2", g(0.156 * l)),
                ("dist_level2", dist2.to_string()),
                ("wake_level", wake_level.to_string()),
                // A point in the water, upstream and off every face.
                ("loc_x", g(hi[0] + 1.013 * l + 0.137 * h)),
                ("loc_y", g(0.311 * l + 0.071 * h)),
                (
                    "loc_z",
                    g(if b.section {
                        0.43 * h
                    } else {
                        0.297 * l + 0.037 * h
                    }),
                ),
            ],
        )?;
        let walls = b.parts.join("|");
        let fo = |name: &str, patches: &str| {
            render(
                FORCES.0,
                FORCES.1,
                &[
                    ("name", name.to_string()),
                    ("patches", patches.to_string()),
                    ("rho", g(self.rho)),
                    ("cofr_x", g(b.x_ref)),
                ],
            )
        };
        let mut force_functions = fo("forces", &b.parts.join(" "))?;
        for p in &b.parts {
            force_functions.push_str(&fo(&format!("forces_{p}"), p)?);
        }
        let frame = self.inflow.rotating_frame(b.x_ref);
        let u = self.velocity_field();
        if frame.is_some() {
            // The solver's velocity is the relative one.
            force_functions = force_functions.replace(
                "        rho             rhoInf;",
                "        U               Urel;\n        rho             rhoInf;",
            );
        }
        let control = render(
            CONTROL.0,
            CONTROL.1,
            &[
                ("application", self.application().into()),
                ("max_iter", self.max_iter.to_string()),
                ("write_interval", "100".into()),
                ("force_functions", force_functions.trim_end().into()),
            ],
        )?;
        let mut files = vec![
            (PathBuf::from("system/blockMeshDict"), block),
            (
                PathBuf::from("system/surfaceFeatureExtractDict"),
                FEATURES.1.to_string(),
            ),
            (PathBuf::from("system/snappyHexMeshDict"), snappy),
            (PathBuf::from("system/controlDict"), control),
            (
                PathBuf::from("system/fvSchemes"),
                render(SCHEMES.0, SCHEMES.1, &[("u", u.into())])?,
            ),
            (
                PathBuf::from("system/fvSolution"),
                render(SOLUTION.0, SOLUTION.1, &[("u", u.into())])?,
            ),
            (
                PathBuf::from("system/decomposeParDict"),
                render(DECOMPOSE.0, DECOMPOSE.1, &[("np", self.np.to_string())])?,
            ),
            (
                PathBuf::from("constant/transportProperties"),
                render(
                    TRANSPORT.0,
                    TRANSPORT.1,
                    &[("nu", format!("{:e}", self.nu))],
                )?,
            ),
            (
                PathBuf::from("constant/turbulenceProperties"),
                render(
                    TURBULENCE.0,
                    TURBULENCE.1,
                    &[("sst_coeffs", self.sst_coeffs())],
                )?,
            ),
            (PathBuf::from("constant/triSurface/hull.stl"), b.stl.clone()),
        ];
        if let Some(f) = frame {
            files.push((
                PathBuf::from("constant/SRFProperties"),
                render(
                    SRF.0,
                    SRF.1,
                    &[
                        ("ox", g(f.origin[0])),
                        ("oy", g(f.origin[1])),
                        ("oz", g(f.origin[2])),
                        ("ax", g(f.axis[0])),
                        ("ay", g(f.axis[1])),
                        ("az", g(f.axis[2])),
                        ("rpm", format!("{:.9}", f.rpm)),
                    ],
                )?,
            ));
        }
        for (name, text) in self.field_files(&walls)? {
            let text = if b.section {
                text.replacen(
                    "boundaryField\n{\n",
                    "boundaryField\n{\n    frontAndBack { type empty; }\n",
                    1,
                )
            } else {
                text
            };
            files.push((PathBuf::from("0").join(name), text));
        }
        if b.section {
            // snappyHexMesh works on the slab in mesh3d/ (with its own copy
            // of the controls); the case itself holds the extruded mesh.
            let mut moved = Vec::new();
            for (rel, text) in &files {
                let r = rel.to_string_lossy();
                if r == "system/blockMeshDict"
                    || r == "system/surfaceFeatureExtractDict"
                    || r == "system/snappyHexMeshDict"
                    || r == "constant/triSurface/hull.stl"
                {
                    moved.push((PathBuf::from("mesh3d").join(rel), text.clone()));
                } else if r == "system/controlDict"
                    || r == "system/fvSchemes"
                    || r == "system/fvSolution"
                {
                    // snappy reads the steady ones; the case runs pimpleFoam.
                    moved.push((PathBuf::from("mesh3d").join(rel), text.clone()));
                    let lu = l / self.inflow.speed;
                    let transient = match r.as_ref() {
                        "system/controlDict" => render(
                            CONTROL_SECTION.0,
                            CONTROL_SECTION.1,
                            &[
                                ("end_time", g(SECTION_END_LENGTHS * lu)),
                                ("dt", g(0.01 * lu)),
                                ("write_interval", g(5.0 * lu)),
                                ("force_functions", force_functions.trim_end().into()),
                            ],
                        )?,
                        "system/fvSchemes" => SCHEMES_SECTION.1.to_string(),
                        _ => SOLUTION_SECTION.1.to_string(),
                    };
                    moved.push((rel.clone(), transient));
                } else {
                    moved.push((rel.clone(), text.clone()));
                }
            }
            files = moved;
            let span = format!("{}", crate::section::SPAN);
            files.push((
                PathBuf::from("system/extrudeMeshDict"),
                render(EXTRUDE.0, EXTRUDE.1, &[("span", span)])?,
            ));
            files.push((
                PathBuf::from("system/createPatchDict"),
                CREATE_PATCH.1.to_string(),
            ));
        }
        files.push((PathBuf::from("Allrun"), self.allrun()));
        let info = serde_json::to_string_pretty(&self.info()).map_err(|e| CfdError::Template {
            template: INFO_FILE.into(),
            what: e.to_string(),
        })?;
        files.push((PathBuf::from(INFO_FILE), info));
        Ok(files)
    }

    /// The solver: `simpleFoam`, `SRFSimpleFoam` for a turning body,
    /// `pimpleFoam` for a 2D section (transient: it sheds).
    pub fn application(&self) -> &'static str {
        if self.body.section {
            "pimpleFoam"
        } else if self.inflow.is_rotating() {
            "SRFSimpleFoam"
        } else {
            "simpleFoam"
        }
    }

    /// The solver's velocity field: `U`, or `Urel` in a rotating frame.
    pub fn velocity_field(&self) -> &'static str {
        if self.inflow.is_rotating() {
            "Urel"
        } else {
            "U"
        }
    }

    /// The initial fields (uniform), (name, text). A rotating-frame case
    /// has `Urel` and its own pressure condition in place of `U` and `p`.
    pub(crate) fn field_files(&self, walls: &str) -> Result<Vec<(&'static str, String)>, CfdError> {
        let u = self.inflow.water_velocity();
        let (k, omega) = self.turbulence();
        let e = |x: f64| format!("{x:e}");
        let uinf = self
            .inflow
            .rotating_frame(self.body.x_ref)
            .map_or([0.0; 3], |f| f.u_inf);
        let values = [
            ("ux", e(u[0])),
            ("uy", e(u[1])),
            ("uz", e(u[2])),
            ("uinf_x", e(uinf[0])),
            ("uinf_y", e(uinf[1])),
            ("uinf_z", e(uinf[2])),
            ("k", e(k)),
            ("omega", e(omega)),
            ("walls", walls.to_string()),
            ("nut_wall", self.wall.foam_type().to_string()),
        ];
        let rotating = self.inflow.is_rotating();
        FIELDS
            .iter()
            .map(|&(name, t)| match name {
                "U" if rotating => (UREL.0, UREL.1),
                "p" if rotating => ("p", P_SRF.1),
                _ => (name, t),
            })
            .map(|(name, t)| Ok((name, render(name, t, &values)?)))
            .collect()
    }

    /// The steps as a shell script, for a user who runs a case by hand (the
    /// `hugmb cfd run` runner does the same, and judges convergence).
    fn allrun(&self) -> String {
        let mut s = String::from(
            "#!/bin/sh\n# The steps of this case, as `hugmb cfd run` runs them (it also stops the\n\
             # solver once the forces have converged). Debian's OpenFOAM needs WM_PROJECT_DIR.\n\
             cd \"${0%/*}\" || exit 1\nexport WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}\n\
             blockMesh > log.blockMesh 2>&1 || exit 1\n\
             surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1 || exit 1\n\
             snappyHexMesh -overwrite > log.snappyHexMesh 2>&1 || exit 1\n\
             checkMesh > log.checkMesh 2>&1\n",
        );
        if self.body.section {
            s = s.replace(
                "blockMesh > log.blockMesh 2>&1 || exit 1\n",
                "(cd mesh3d && blockMesh > log.blockMesh 2>&1 &&\n \
                 surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1 &&\n \
                 snappyHexMesh -overwrite > log.snappyHexMesh 2>&1) || exit 1\n\
                 extrudeMesh > log.extrudeMesh 2>&1 || exit 1\n\
                 createPatch -overwrite > log.createPatch 2>&1 || exit 1\n",
            );
            s = s
                .replace(
                    "surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1 || exit 1\n",
                    "",
                )
                .replace(
                    "snappyHexMesh -overwrite > log.snappyHexMesh 2>&1 || exit 1\n",
                    "",
                );
        }
        let app = self.application();
        if self.np > 1 {
            s.push_str(&format!(
                "decomposePar -force > log.decomposePar 2>&1 || exit 1\n\
                 mpirun --allow-run-as-root -np {} {app} -parallel > log.{app} 2>&1 || exit 1\n\
                 reconstructPar -latestTime > log.reconstructPar 2>&1\n",
                self.np
            ));
        } else {
            s.push_str(&format!("{app} > log.{app} 2>&1 || exit 1\n"));
        }
        s
    }

    /// Writes the case into `dir` (created; existing files overwritten).
    pub fn write(&self, dir: &Path) -> Result<(), CfdError> {
        for (rel, text) in self.files()? {
            let path = dir.join(&rel);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent).map_err(|e| CfdError::io(parent, e))?;
            }
            std::fs::write(&path, text).map_err(|e| CfdError::io(&path, e))?;
        }
        set_executable(&dir.join("Allrun"));
        Ok(())
    }
}

#[cfg(unix)]
fn set_executable(p: &Path) {
    use std::os::unix::fs::PermissionsExt;
    let _ = std::fs::set_permissions(p, std::fs::Permissions::from_mode(0o755));
}

#[cfg(not(unix))]
fn set_executable(_: &Path) {}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri_stl(t: [[f64; 3]; 3]) -> String {
        let m = Mesh { triangles: vec![t] };
        m.to_stl("t")
    }

    #[test]
    fn segments_cross_triangles_only_where_they_do() {
        let t = [[0.0, -1.0, -1.0], [0.0, 1.0, -1.0], [0.0, 0.0, 1.0]];
        assert!(segment_hits([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], &t));
        // Short of the plane, or beside the triangle.
        assert!(!segment_hits([-1.0, 0.0, 0.0], [-0.1, 0.0, 0.0], &t));
        assert!(!segment_hits([-1.0, 2.0, 0.0], [1.0, 2.0, 0.0], &t));
        // Parallel to it.
        assert!(!segment_hits(
            [0.0, -2.0, 0.0],
            [0.0, 2.0, 0.0],
            &[[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 0.0, 1.0]]
        ));
        // A lattice whose centre lines straddle a small triangle misses it;
        // one with a centre line through it sees it.
        let small = [[0.0, 0.1, 0.1], [0.0, 0.2, 0.1], [0.0, 0.1, 0.2]];
        let b = ([0.0, 0.1, 0.1], [0.0, 0.2, 0.2]);
        assert!(!lattice_sees(&tri_stl(small), [-0.5, -0.5, -0.5], 1.0, b).unwrap());
        assert!(lattice_sees(&tri_stl(small), [-0.7, -0.38, -0.38], 1.0, b).unwrap());
    }

    /// A body of revolution alone (nothing across the flow) between the
    /// default lattice's centre lines gets a lattice with a centre line
    /// through its middle; the glider's own lattice is left as it was.
    #[test]
    fn the_background_sees_a_slender_body() {
        let stations = hugmb_hydro::cosine_stations(0.0, 4.0, 40);
        let m = hugmb_hydro::revolution(
            &stations,
            |x| 0.25 * (1.0 - (1.0 - x / 2.0).powi(2)).max(0.0).sqrt(),
            32,
        );
        let (lo, hi) = bounds_of(&[&m]);
        let body = Body {
            stl: m.to_stl("hull"),
            parts: vec!["hull".into()],
            length: 4.0,
            ref_area: 1.0,
            x_ref: -2.0,
            bounds: (lo, hi),
            section: false,
        };
        let h = 1.0;
        let default_min = -0.5 * (2.0 * 2.0 * 4.0 / h + 0.5f64).ceil() * h - 0.3 * h;
        assert!(!lattice_sees(&body.stl, [0.0, default_min, default_min], h, body.bounds).unwrap());
        let spec = CaseSpec {
            body,
            inflow: Inflow {
                speed: 1.0,
                aoa: 0.0,
                sideslip: 0.0,
                pitch_rate: 0.0,
                yaw_rate: 0.0,
            },
            rho: 1000.0,
            nu: 1e-6,
            mesh: MeshLevel::Coarse,
            max_iter: 100,
            np: 1,
            freestream: Freestream::Sustained,
            wall: WallFunction::Spalding,
            lattice: Lattice::Offset,
        };
        let files = spec.files().unwrap();
        let block = &files
            .iter()
            .find(|(p, _)| p.ends_with("blockMeshDict"))
            .unwrap()
            .1;
        let v: Vec<f64> = block
            .lines()
            .map(|l| {
                l.replace(['(', ')'], " ")
                    .split_whitespace()
                    .filter_map(|s| s.parse().ok())
                    .collect::<Vec<f64>>()
            })
            .find(|v| v.len() == 3)
            .unwrap();
        // The sustained free stream asks SST for its source terms.
        let tp = &files
            .iter()
            .find(|(p, _)| p.ends_with("turbulenceProperties"))
            .unwrap()
            .1;
        assert!(
            tp.contains("decayControl yes; kInf 1.5000000000000001e-4;"),
            "{tp}"
        );
        // Spalding's wall law on nu_t.
        let nut = &files.iter().find(|(p, _)| p.ends_with("0/nut")).unwrap().1;
        assert!(nut.contains("type nutUSpaldingWallFunction;"), "{nut}");
        // A cell centre 0.05 h off the axis in y and z.
        for ymin in [v[1], v[2]] {
            let off = (0.0 - ymin) / h - 0.5;
            let frac = off - off.round();
            assert!((frac + 0.05).abs() < 1e-9, "{ymin}: {frac}");
        }
    }
}
