//! What the blockMesh-built steady cases share (the flat plate of
//! [`crate::plate`] and the SUBOFF wedge of [`crate::axisym`]): the 3D
//! cases' dictionaries filled for them, the run (blockMesh, checkMesh,
//! simpleFoam watched until its force settles), the settling measure, and
//! the output folder's check.

use crate::error::CfdError;
use crate::parse::{self, ForceSample};
use crate::run::{self, step};
use crate::template::render;
use std::path::Path;
use std::time::Duration;

/// The dictionaries common to a steady blockMesh case, (relative path,
/// text): controlDict (simpleFoam to `max_iter`, forces on `patch` with
/// density `rho` about the origin, and `extra_functions`), fvSchemes,
/// fvSolution (with `non_orth` non-orthogonal correctors),
/// turbulenceProperties (kOmegaSST with `sst_coeffs`) and
/// transportProperties (`nu`).
pub(crate) fn dictionaries(
    patch: &str,
    rho: f64,
    nu: f64,
    sst_coeffs: &str,
    max_iter: u32,
    extra_functions: &str,
    non_orth: u32,
) -> Result<Vec<(&'static str, String)>, CfdError> {
    let (every, end) = run::write_plan(max_iter);
    let forces = render(
        "forces.fo",
        include_str!("../templates/forces.fo"),
        &[
            ("name", "forces".into()),
            ("patches", patch.into()),
            ("rho", format!("{rho}")),
            ("cofr_x", "0".into()),
        ],
    )? + extra_functions;
    let u = [("u", "U".to_string())];
    Ok(vec![
        (
            "system/controlDict",
            render(
                "controlDict",
                include_str!("../templates/controlDict"),
                &[
                    ("application", "simpleFoam".into()),
                    ("max_iter", end.to_string()),
                    ("write_interval", every.to_string()),
                    ("force_functions", forces),
                ],
            )?,
        ),
        (
            "system/fvSchemes",
            render("fvSchemes", include_str!("../templates/fvSchemes"), &u)?,
        ),
        (
            "system/fvSolution",
            render("fvSolution", include_str!("../templates/fvSolution"), &u)?.replace(
                "nNonOrthogonalCorrectors 0;",
                &format!("nNonOrthogonalCorrectors {non_orth};"),
            ),
        ),
        (
            "constant/turbulenceProperties",
            render(
                "turbulenceProperties",
                include_str!("../templates/turbulenceProperties"),
                &[("sst_coeffs", sst_coeffs.into())],
            )?,
        ),
        (
            "constant/transportProperties",
            render(
                "transportProperties",
                include_str!("../templates/transportProperties"),
                &[("nu", format!("{nu:e}"))],
            )?,
        ),
    ])
}

/// Writes `files` (relative path, text) under `dir`.
pub(crate) fn write_files(dir: &Path, files: &[(&str, String)]) -> Result<(), CfdError> {
    for (rel, text) in files {
        let p = dir.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).map_err(|e| CfdError::io(parent, e))?;
        }
        std::fs::write(&p, text).map_err(|e| CfdError::io(&p, e))?;
    }
    Ok(())
}

/// The relative range of the axial force over the last `window` samples
/// (the last half of a shorter history), taken on the means of successive
/// pairs when `pairs` (a solution wobbling with a period of two
/// iterations); infinite for fewer than six samples.
pub(crate) fn settled(hist: &[ForceSample], window: usize, pairs: bool) -> f64 {
    if hist.len() < 6 {
        return f64::INFINITY;
    }
    let tail = &hist[hist.len() - window.min(hist.len() / 2)..];
    let values: Vec<f64> = if pairs {
        tail.windows(2)
            .map(|w| 0.5 * (w[0].force[0] + w[1].force[0]))
            .collect()
    } else {
        tail.iter().map(|s| s.force[0]).collect()
    };
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, &v| {
            (a.0.min(v), a.1.max(v))
        });
    (hi - lo) / hi.abs().max(1e-30)
}

/// A finished run: the force history, the solver's log, the cells.
pub(crate) struct Run {
    /// The forces function object's history.
    pub hist: Vec<ForceSample>,
    /// Whether simpleFoam's own residual control ended the run.
    pub residuals_met: bool,
    /// Cells (checkMesh's count, else `fallback_cells`).
    pub cells: u64,
}

/// Runs the case written in `dir`: blockMesh unless it has a mesh,
/// checkMesh, then simpleFoam from its latest written iteration, told to
/// stop once `done(history)` holds (checked every 2 s).
pub(crate) fn run(
    dir: &Path,
    fallback_cells: u64,
    done: &dyn Fn(&[ForceSample]) -> bool,
) -> Result<Run, CfdError> {
    run::installation()?;
    if !dir.join("constant/polyMesh/owner").exists() {
        step(dir, "blockMesh", &[], 1)?;
    }
    step(dir, "checkMesh", &[], 1)?;
    let log = std::fs::read_to_string(dir.join("log.checkMesh")).unwrap_or_default();
    let cells = parse::cells(&log).unwrap_or(fallback_cells);
    run::set_control(dir, &[("stopAt", "endTime".into())])?;
    let text = run::watch(dir, "simpleFoam", 1, Duration::from_secs(2), || {
        parse::force_history(dir, "forces").is_ok_and(|h| done(&h))
    })?;
    let hist = parse::force_history(dir, "forces")?;
    if hist.is_empty() {
        return Err(CfdError::Invalid {
            field: "forces".into(),
            value: dir.display().to_string(),
            allowed: "a force history (the solver wrote none)".into(),
        });
    }
    Ok(Run {
        hist,
        residuals_met: text.contains("solution converged in"),
        cells,
    })
}

/// Refuses an output folder that holds anything but case folders (each
/// with `info_file`) and the summary `summary`; creates it.
pub(crate) fn claim_out(out: &Path, info_file: &str, summary: &str) -> Result<(), CfdError> {
    if let Ok(entries) = std::fs::read_dir(out) {
        for e in entries.flatten() {
            let p = e.path();
            if !(p.is_dir() && p.join(info_file).exists()) && e.file_name() != summary {
                return Err(CfdError::Invalid {
                    field: "out".into(),
                    value: out.display().to_string(),
                    allowed: "a new or empty folder, or one holding this study (it holds \
                              something else, left untouched)"
                        .into(),
                });
            }
        }
    }
    std::fs::create_dir_all(out).map_err(|e| CfdError::io(out, e))
}

/// A study of steady cases under `out`, resumably: claims the folder
/// ([`claim_out`]), then per case calls `progress(index, total, case)`,
/// writes it into `out/<name>` unless it is there already, runs it (a
/// finished case is read back by `run`) and rewrites the summary after
/// each, so an interrupted study keeps what it finished. The plate and the
/// SUBOFF wedge run so.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_study<C, R: serde::Serialize>(
    out: &Path,
    info_file: &str,
    summary: &str,
    cases: &[C],
    name: impl Fn(&C) -> String,
    write: impl Fn(&C, &Path) -> Result<(), CfdError>,
    run: impl Fn(&Path) -> Result<R, CfdError>,
    progress: &mut dyn FnMut(usize, usize, &C),
) -> Result<Vec<R>, CfdError> {
    claim_out(out, info_file, summary)?;
    let mut results = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        progress(i, cases.len(), c);
        let dir = out.join(name(c));
        if !dir.join(info_file).exists() {
            write(c, &dir)?;
        }
        results.push(run(&dir)?);
        crate::sweep::write_json_atomic(&out.join(summary), &results)?;
    }
    Ok(results)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hist(values: &[f64]) -> Vec<ForceSample> {
        values
            .iter()
            .enumerate()
            .map(|(i, &v)| ForceSample {
                iter: i as f64,
                force: [v, 0.0, 0.0],
                moment: [0.0; 3],
            })
            .collect()
    }

    #[test]
    fn settling_is_the_window_range_and_pairs_remove_a_period_two_wobble() {
        let wobble: Vec<f64> = (0..400)
            .map(|i| if i % 2 == 0 { 1.1 } else { 0.9 })
            .collect();
        let h = hist(&wobble);
        assert!((settled(&h, 200, false) - 0.2 / 1.1).abs() < 1e-12);
        assert!(settled(&h, 200, true) < 1e-12);
        // A short history is judged on its last half; too short is never
        // settled.
        let ramp: Vec<f64> = (0..10).map(|i| 1.0 + 0.01 * i as f64).collect();
        assert!((settled(&hist(&ramp), 200, false) - 0.04 / 1.09).abs() < 1e-12);
        assert!(settled(&hist(&[1.0; 5]), 200, false).is_infinite());
    }

    #[test]
    fn an_output_folder_holding_something_else_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        claim_out(&out, "info.json", "summary.json").unwrap();
        std::fs::create_dir_all(out.join("case")).unwrap();
        std::fs::write(out.join("case/info.json"), "{}").unwrap();
        std::fs::write(out.join("summary.json"), "[]").unwrap();
        claim_out(&out, "info.json", "summary.json").unwrap();
        std::fs::write(out.join("notes.txt"), "mine").unwrap();
        assert!(claim_out(&out, "info.json", "summary.json").is_err());
    }
}
