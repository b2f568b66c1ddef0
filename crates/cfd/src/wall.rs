//! Where along the hull a finished steady case's friction acts: the local
//! skin friction C_f = 2 |tau_x| / U^2 (tau kinematic, as simpleFoam
//! writes it) on the walls, in bins of the distance from the nose along
//! the axis, xi / L, with the walls' y+. (The wall pressure is not there:
//! its zeroGradient wall condition writes no face values.)
//!
//! It is the tool behind issue 10's question of where a 3D case loses
//! friction against the same hull with its wall resolved on a wedge
//! ([`crate::axisym`]): the two profiles side by side show which part of the
//! length (the nose's accelerating boundary layer, the parallel middle
//! body, the stern) carries the difference. Beyond the paper.
//!
//! How: OpenFOAM's own function objects on the latest written time
//! (`simpleFoam -postProcess -func wallShearStress` with the case's
//! turbulence model, `postProcess -func writeCellCentres`), their boundary
//! lists read back for every wall patch. A bin's value is the plain mean
//! over its faces (not area-weighted: the local coefficients are intensive;
//! a bin of the 3D mesh holds hundreds of faces, of the wedge about ten).
//! The axis is body x: a 3D case's nose is its largest x (the body moves
//! towards +x), a wedge's its smallest (its stream runs along +x).
//!
//! Assumptions: the flow is along the axis (tau_x is the friction's drag
//! component; at an incidence of a few degrees cos(aoa) ~ 1); the body is
//! the case's walls, whole (every wall patch of a 3D case, `hull` of a
//! wedge). A rotating-frame case (SRFSimpleFoam) is not supported.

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
    /// Mean local skin friction coefficient 2 |tau_x| / U^2.
    pub c_f: f64,
    /// Mean y+ of the wall's first cells.
    pub y_plus: f64,
    /// Wall faces in the bin.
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
/// and writeCellCentres on the latest time when their fields are not there
/// yet (their logs kept as `log.wallShearStress`, `log.writeCellCentres`).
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
    if !t.join("C").exists() {
        post(case, "postProcess", "writeCellCentres", &time)?;
    }
    let read = |name: &str| -> Result<String, CfdError> {
        let p = t.join(name);
        std::fs::read_to_string(&p).map_err(|e| CfdError::io(&p, e))
    };
    let (c_text, tau_text, y_text) = (read("C")?, read("wallShearStress")?, read("yPlus").ok());
    let missing = |field: &str, patch: &str| CfdError::Parse {
        path: t.join(field),
        what: format!("no list of values on the patch {patch}"),
    };
    // (x, C_f, y+) of every wall face.
    let mut faces: Vec<[f64; 3]> = Vec::new();
    let q = 0.5 * s.speed * s.speed;
    for patch in &s.patches {
        let c = parse::patch_vectors(&c_text, patch).ok_or_else(|| missing("C", patch))?;
        let tau = parse::patch_vectors(&tau_text, patch)
            .ok_or_else(|| missing("wallShearStress", patch))?;
        let y = y_text
            .as_deref()
            .and_then(|y| parse::patch_scalars(y, patch))
            .filter(|y| y.len() == c.len())
            .unwrap_or_else(|| vec![f64::NAN; c.len()]);
        if tau.len() != c.len() {
            return Err(CfdError::Parse {
                path: t.clone(),
                what: format!(
                    "the patch {patch} has {} face centres and {} shear values",
                    c.len(),
                    tau.len()
                ),
            });
        }
        for i in 0..c.len() {
            faces.push([c[i][0], tau[i][0].abs() / q, y[i]]);
        }
    }
    if faces.is_empty() {
        return Err(CfdError::Parse {
            path: t.clone(),
            what: "no wall faces".into(),
        });
    }
    let nose = if s.nose_sign > 0.0 {
        faces.iter().map(|f| f[0]).fold(f64::NEG_INFINITY, f64::max)
    } else {
        faces.iter().map(|f| f[0]).fold(f64::INFINITY, f64::min)
    };
    let mut sums = vec![([0.0f64; 2], 0usize); bins];
    for f in &faces {
        let xi = s.nose_sign * (nose - f[0]) / s.length;
        let i = ((xi * bins as f64).floor().max(0.0) as usize).min(bins - 1);
        let b = &mut sums[i];
        b.0[0] += f[1];
        b.0[1] += f[2];
        b.1 += 1;
    }
    let bins_out = sums
        .iter()
        .enumerate()
        .filter(|(_, b)| b.1 > 0)
        .map(|(i, (v, n))| {
            let n_f = *n as f64;
            WallBin {
                xi: (i as f64 + 0.5) / bins as f64,
                c_f: v[0] / n_f,
                y_plus: v[1] / n_f,
                faces: *n,
            }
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
