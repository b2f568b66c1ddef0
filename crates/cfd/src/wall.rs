//! Where along the hull a finished steady case's friction and pressure
//! act: in bins of the distance from the nose along the axis, xi / L, the
//! area-weighted local skin friction C_f = 2 (-tau . d) / U^2 and pressure
//! coefficient C_p = p / (U^2 / 2) (tau and p kinematic, as simpleFoam
//! writes them; d the drag direction, so C_f < 0 where the flow reverses),
//! the walls' y+, and each bin's friction and pressure drag in newtons
//! (the whole body's: a wedge's scaled by 360 / its angle). The bins' sums
//! are the forces function object's viscous and pressure drag, by another
//! route (a test says so).
//!
//! It is the tool behind issue 10's question of where a 3D case loses
//! friction against the same hull with its wall resolved on a wedge
//! ([`crate::axisym`]): the profiles side by side show which part of the
//! length (the nose's accelerating boundary layer, the parallel middle
//! body, the stern) carries the difference. Beyond the paper.
//!
//! How: OpenFOAM's wallShearStress function object on the latest written
//! time (`simpleFoam -postProcess -func wallShearStress`, the case's
//! turbulence model; its log `log.wallShearStress`), its boundary list read
//! back for every wall patch; the wall faces' area vectors and centres from
//! the mesh (`constant/polyMesh`: points, faces, owner, boundary; a face's
//! area vector is the sum of the triangles from its points' mean to its
//! edges); the wall pressure from the owner cell (the walls' p is
//! zeroGradient). The axis is body x: a 3D case's nose is its largest x
//! (the body moves towards +x), a wedge's its smallest (its stream runs
//! along +x). ASCII cases only (the project writes them so).
//!
//! Assumptions: the body is the case's walls, whole (every wall patch of a
//! 3D case, or those asked for; `hull` of a wedge). A rotating-frame case
//! (SRFSimpleFoam) is not supported.

use crate::axisym;
use crate::case::{CaseInfo, INFO_FILE};
use crate::error::CfdError;
use crate::parse;
use crate::run::{self, step_logged};
use crate::suboff;
use crate::sweep::latest_time;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// One bin of a wall profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WallBin {
    /// The bin's centre, distance from the nose over the length.
    pub xi: f64,
    /// Area-weighted local skin friction coefficient 2 (-tau . d) / U^2.
    pub c_f: f64,
    /// Area-weighted pressure coefficient p / (U^2 / 2).
    pub c_p: f64,
    /// Area-weighted y+ of the wall's first cells.
    pub y_plus: f64,
    /// The bin's friction drag, N (whole body).
    pub friction_n: f64,
    /// The bin's pressure drag, N (whole body).
    pub pressure_n: f64,
    /// Wetted area in the bin, m^2 (whole body).
    pub area_m2: f64,
    /// Wall faces in the bin (of the mesh).
    pub faces: usize,
}

/// A finished case's wall profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WallProfile {
    /// The case folder, as given.
    pub case: String,
    /// `"3d"` or `"wedge"`.
    pub kind: String,
    /// The wall treatment of nu_t: `"nutk"`, `"spalding"` or `"resolved"`
    /// (a wedge's, y+ about 1).
    pub wall: String,
    /// The free stream's turbulence (`"decaying"`, `"sustained"`, `"ambient"`).
    pub freestream: String,
    /// Free-stream speed, m/s.
    pub speed_m_s: f64,
    /// Body length, m.
    pub length_m: f64,
    /// Reynolds number U L / nu.
    pub reynolds: f64,
    /// The latest written iteration the profile is of.
    pub iteration: f64,
    /// The wall patches read.
    pub patches: Vec<String>,
    /// Friction drag of those walls, N (the bins' sum).
    pub friction_n: f64,
    /// Pressure drag of those walls, N (the bins' sum).
    pub pressure_n: f64,
    /// The bins, nose to tail.
    pub bins: Vec<WallBin>,
}

/// What the profile needs from a case folder.
struct Setup {
    kind: &'static str,
    wall: &'static str,
    freestream: &'static str,
    speed: f64,
    length: f64,
    nu: f64,
    patches: Vec<String>,
    /// +1: nose at the largest x; -1: nose at the smallest.
    nose_sign: f64,
    rho: f64,
    /// The drag direction (the water's velocity relative to the body).
    drag_dir: [f64; 3],
    /// The whole body over the mesh's part of it (a wedge's 360 / angle).
    whole: f64,
}

fn setup(case: &Path) -> Result<Setup, CfdError> {
    if case.join(INFO_FILE).exists() {
        let info: CaseInfo = run::case_info(case)?;
        if info.section {
            return Err(CfdError::invalid(
                "case",
                case.display(),
                "a steady 3D case or a SUBOFF wedge (a 2D section's loads are per metre of span)",
            ));
        }
        if info.inflow.is_rotating() {
            return Err(CfdError::invalid(
                "case",
                case.display(),
                "a case without a rotating frame (SRFSimpleFoam's walls move)",
            ));
        }
        return Ok(Setup {
            kind: "3d",
            wall: info.wall.name(),
            freestream: info.freestream.name(),
            speed: info.inflow.speed,
            length: info.length,
            nu: info.nu,
            patches: info.parts.clone(),
            nose_sign: 1.0,
            rho: info.rho,
            drag_dir: info.inflow.drag_direction(),
            whole: 1.0,
        });
    }
    if case.join(axisym::INFO_FILE).exists() {
        let a: axisym::AxiCase = run::read_json(&case.join(axisym::INFO_FILE))?;
        return Ok(Setup {
            kind: "wedge",
            wall: "resolved",
            // The wedge's free stream is Menter's ambient one (axisym.rs).
            freestream: crate::Freestream::Ambient.name(),
            speed: a.speed(),
            length: suboff::LENGTH_M,
            nu: suboff::NU_FRESH_15C,
            patches: vec!["hull".into()],
            nose_sign: -1.0,
            rho: suboff::RHO_FRESH_15C,
            drag_dir: [1.0, 0.0, 0.0],
            whole: 360.0 / axisym::WEDGE_DEG,
        });
    }
    Err(CfdError::invalid(
        "case",
        case.display(),
        &format!(
            "a case folder written by `hugmb cfd case`/`sweep` ({INFO_FILE}) or `cfd suboff --axisymmetric` ({})",
            axisym::INFO_FILE
        ),
    ))
}

/// The wall profile of a finished steady case in `bins` bins along the
/// length (2 to 200), over its wall patches or only those named in
/// `patches` (the glider's `bow` and `body`, say, without the wings' and
/// fin's leading edges in the same bins). Runs OpenFOAM's wallShearStress
/// on the latest time when its field is not there yet.
pub fn wall_profile(
    case: &Path,
    bins: usize,
    patches: Option<&[String]>,
) -> Result<WallProfile, CfdError> {
    if !(2..=200).contains(&bins) {
        return Err(CfdError::invalid("bins", bins, "2 to 200"));
    }
    let mut s = setup(case)?;
    if let Some(only) = patches {
        if let Some(bad) = only.iter().find(|p| !s.patches.contains(p)) {
            return Err(CfdError::invalid(
                "patch",
                bad,
                &format!("one of the case's walls: {}", s.patches.join(", ")),
            ));
        }
        s.patches.retain(|p| only.contains(p));
    }
    let (iteration, t) = latest_time(case).ok_or_else(|| {
        CfdError::invalid(
            "case",
            case.display(),
            "a case with a written solution (run it first)",
        )
    })?;
    let time = t
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default()
        .to_string();
    if !t.join("wallShearStress").exists() {
        post(case, "simpleFoam", "wallShearStress", &time)?;
    }
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| CfdError::io(p, e));
    let bad = |p: &Path, what: &str| CfdError::Parse {
        path: p.to_path_buf(),
        what: what.into(),
    };
    let mesh = case.join("constant/polyMesh");
    let (pts_path, faces_path, owner_path, bnd_path) = (
        mesh.join("points"),
        mesh.join("faces"),
        mesh.join("owner"),
        mesh.join("boundary"),
    );
    let points =
        parse::point_list(&read(&pts_path)?).ok_or_else(|| bad(&pts_path, "no ASCII points"))?;
    let (labels, starts) =
        parse::face_list(&read(&faces_path)?).ok_or_else(|| bad(&faces_path, "no ASCII faces"))?;
    let owner =
        parse::label_list(&read(&owner_path)?).ok_or_else(|| bad(&owner_path, "no ASCII owner"))?;
    let boundary = parse::boundary_patches(&read(&bnd_path)?);
    let (tau_path, p_path, y_path) = (t.join("wallShearStress"), t.join("p"), t.join("yPlus"));
    let tau_text = read(&tau_path)?;
    let p_cells = parse::internal_scalars(&read(&p_path)?)
        .ok_or_else(|| bad(&p_path, "no ASCII cell values"))?;
    let y_text = read(&y_path).ok();
    let q = 0.5 * s.speed * s.speed;
    let d = s.drag_dir;
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // (x of the face centre, |S|, friction and pressure drag per rho, y+, p).
    let mut faces: Vec<[f64; 6]> = Vec::new();
    for patch in &s.patches {
        let &(_, n, start) = boundary
            .iter()
            .find(|b| &b.0 == patch)
            .ok_or_else(|| bad(&bnd_path, &format!("no patch {patch}")))?;
        let tau = parse::patch_vectors(&tau_text, patch).ok_or_else(|| {
            bad(
                &tau_path,
                &format!("no list of values on the patch {patch}"),
            )
        })?;
        let y = y_text
            .as_deref()
            .and_then(|y| parse::patch_scalars(y, patch))
            .filter(|y| y.len() == n)
            .unwrap_or_else(|| vec![f64::NAN; n]);
        if tau.len() != n || start + n >= starts.len() || start + n > owner.len() {
            return Err(bad(
                &tau_path,
                &format!(
                    "the patch {patch} has {n} faces in the mesh and {} shear values",
                    tau.len()
                ),
            ));
        }
        for (i, f) in (start..start + n).enumerate() {
            let ids = &labels[starts[f]..starts[f + 1]];
            let at = |k: usize| points.get(k).copied().unwrap_or([f64::NAN; 3]);
            let m = ids.len().max(1) as f64;
            let c: [f64; 3] =
                core::array::from_fn(|j| ids.iter().map(|&k| at(k)[j]).sum::<f64>() / m);
            let mut area = [0.0; 3];
            for (a, b) in ids.iter().zip(ids.iter().cycle().skip(1)) {
                let (pa, pb) = (at(*a), at(*b));
                let (u, v) = (
                    [pa[0] - c[0], pa[1] - c[1], pa[2] - c[2]],
                    [pb[0] - c[0], pb[1] - c[1], pb[2] - c[2]],
                );
                area[0] += 0.5 * (u[1] * v[2] - u[2] * v[1]);
                area[1] += 0.5 * (u[2] * v[0] - u[0] * v[2]);
                area[2] += 0.5 * (u[0] * v[1] - u[1] * v[0]);
            }
            let mag = dot(&area, &area).sqrt();
            let p = p_cells.get(owner[f]).copied().unwrap_or(f64::NAN);
            // The wall's stress on the water is tau; the water's on the wall
            // -tau. The pressure pushes along the area vector (out of the
            // water, into the body).
            let friction = -dot(&tau[i], &d) * mag;
            let pressure = p * dot(&area, &d);
            faces.push([c[0], mag, friction, pressure, y[i], p]);
        }
    }
    if faces.is_empty()
        || faces
            .iter()
            .any(|f| ![f[0], f[1], f[2], f[3], f[5]].iter().all(|v| v.is_finite()))
    {
        return Err(bad(
            &t,
            "no wall faces, or faces with no finite area, shear or pressure",
        ));
    }
    let nose = if s.nose_sign > 0.0 {
        faces.iter().map(|f| f[0]).fold(f64::NEG_INFINITY, f64::max)
    } else {
        faces.iter().map(|f| f[0]).fold(f64::INFINITY, f64::min)
    };
    // Per bin: area, friction and pressure drag (per rho), area times y+,
    // area times p (kinematic); faces.
    let mut sums = vec![([0.0f64; 5], 0usize); bins];
    for f in &faces {
        let xi = s.nose_sign * (nose - f[0]) / s.length;
        let i = ((xi * bins as f64).floor().max(0.0) as usize).min(bins - 1);
        let b = &mut sums[i];
        b.0[0] += f[1];
        b.0[1] += f[2];
        b.0[2] += f[3];
        b.0[3] += f[1] * f[4];
        b.0[4] += f[1] * f[5];
        b.1 += 1;
    }
    let k = s.rho * s.whole;
    let bins_out: Vec<WallBin> = sums
        .iter()
        .enumerate()
        .filter(|(_, b)| b.1 > 0 && b.0[0] > 0.0)
        .map(|(i, (v, n))| WallBin {
            xi: (i as f64 + 0.5) / bins as f64,
            c_f: v[1] / v[0] / q,
            c_p: v[4] / v[0] / q,
            y_plus: v[3] / v[0],
            friction_n: k * v[1],
            pressure_n: k * v[2],
            area_m2: s.whole * v[0],
            faces: *n,
        })
        .collect();
    Ok(WallProfile {
        case: case.display().to_string(),
        kind: s.kind.into(),
        wall: s.wall.into(),
        freestream: s.freestream.into(),
        speed_m_s: s.speed,
        length_m: s.length,
        reynolds: s.speed * s.length / s.nu,
        iteration,
        patches: s.patches,
        friction_n: bins_out.iter().map(|b| b.friction_n).sum(),
        pressure_n: bins_out.iter().map(|b| b.pressure_n).sum(),
        bins: bins_out,
    })
}

/// One function object on one written time, its log kept as `log.<func>`
/// (the solver's own log is left as it was).
fn post(case: &Path, app: &str, func: &str, time: &str) -> Result<(), CfdError> {
    let mut args = vec!["-func", func, "-time", time];
    if app != "postProcess" {
        args.insert(0, "-postProcess");
    }
    step_logged(case, app, &args, 1, func)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_a_folder_that_is_no_case_and_bad_bins() {
        let d = tempfile::tempdir().unwrap();
        let e = wall_profile(d.path(), 20, None).unwrap_err().to_string();
        assert!(e.contains("hugmb-case.json"), "{e}");
        let e = wall_profile(d.path(), 1, None).unwrap_err().to_string();
        assert!(e.contains("bins") && e.contains("2 to 200"), "{e}");
    }
}
