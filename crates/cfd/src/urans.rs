//! A steady 3D case continued in time (URANS): is the steady answer one?
//!
//! Why (session 14): on the medium mesh the straight case (bow at home,
//! AOA 0) never meets the steady test and settles on a yaw moment of 0.11
//! N m and a fin side force of -0.12 N where the body's port-starboard
//! symmetry allows none, and the +-30 deg mirror pairs' fin wake takes two
//! states (docs/VALIDATION.md, session 13). A steady solver that cannot
//! settle may be looking at a flow that is not steady; the answer of the
//! same RANS model to that is a time-accurate run (URANS) averaged over
//! enough of its time. Nothing here is in the paper, whose 3D loads (Sect.
//! 2.1, Fig 5) are steady: it is a check of the steady tables.
//!
//! What: [`write_continuation`] copies a steady case's mesh and its latest
//! written fields (as time 0) into a new case folder with pimpleFoam's
//! dictionaries (second-order backward time derivative, PIMPLE, the time
//! step adjusted to a Courant number), the steady case's own function
//! objects (the forces by part, same frame and point), and the
//! [`UransPlan`] in its `hugmb-case.json`. [`crate::run::run_case`] then
//! runs it to the plan's end (resuming from its latest written time) and
//! averages the loads over the plan's window; its `converged` says that the
//! average settled: the means of the window's two halves agree within
//! [`UransPlan::tol`] of q A (forces) and q A L (moments), the scales of the
//! steady test ([`crate::run::judge`]); `drift` records the difference.
//! The means are over the written steps, not weighted by their length: in
//! the window the step is held by the Courant limit of the same few cells,
//! so it is constant to a fraction of a per cent.
//!
//! Assumptions, each the project's choice (none is from the paper): times
//! are counted in body lengths of travel, L / U (3.2 s for the 1.6 m
//! prototype at 0.5 m/s); by default 6 of them are run and the last 3
//! averaged, which is what the slow changes of the wake behind the body
//! need (6 L / U is one flush of the 6 L domain behind it), not any
//! shedding period: a fin's trailing-edge shedding scales with its wake's
//! thickness, milliseconds here, far below what these steps and the wake's
//! cells resolve. The largest Courant number is 5 with two outer correctors
//! a step (PIMPLE, the first under-relaxed, no residual control), the
//! schemes the steady case used in space. The Courant number is set by a
//! few small cells at the appendages' edges (the mean is about 0.015 at 5):
//! at 2 the medium mesh's step was 3.3 ms, 7 800 steps for 8 L / U; whether
//! a history's slow changes depend on it a short segment at Courant 2
//! tells. The mesh is the steady one's, so the run is only as time-accurate
//! as its wake's cells allow (the medium mesh's wake region is level 2, 35
//! mm): a check of whether the steady flow is one, not a resolved unsteady
//! wake. The settle test's 0.2 % of q A L is 0.013 N m for the prototype,
//! about a tenth of the +-30 deg pair's antisymmetric yaw moment: read the
//! `drift` itself, not only the flag.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::case::{CaseInfo, INFO_FILE};
use crate::error::CfdError;
use crate::template::render;

macro_rules! tpl {
    ($name:literal) => {
        ($name, include_str!(concat!("../templates/urans/", $name)))
    };
}

const CONTROL: (&str, &str) = tpl!("controlDict");
const SCHEMES: (&str, &str) = tpl!("fvSchemes");
const SOLUTION: (&str, &str) = tpl!("fvSolution");

/// The fields a continuation takes from the steady case's latest time.
const FIELDS: [&str; 6] = ["U", "p", "k", "omega", "nut", "phi"];

/// What a continuation runs and averages, in body lengths of travel
/// (L / U) unless named otherwise.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UransPlan {
    /// Simulated time, body lengths of travel.
    pub lengths: f64,
    /// The averaging window at the end of the run, body lengths.
    pub average_lengths: f64,
    /// The Courant number the time step is held at.
    pub max_co: f64,
    /// PIMPLE outer correctors a step.
    pub outer: u32,
    /// The settle test: the window's two halves' means within this
    /// fraction of q A (forces) and q A L (moments).
    pub tol: f64,
    /// The steady case it continues (as given).
    #[serde(default)]
    pub from_case: String,
    /// The steady case's iteration its fields were taken from.
    #[serde(default)]
    pub from_iteration: f64,
}

impl Default for UransPlan {
    fn default() -> Self {
        UransPlan {
            lengths: 6.0,
            average_lengths: 3.0,
            max_co: 5.0,
            outer: 2,
            tol: 0.002,
            from_case: String::new(),
            from_iteration: 0.0,
        }
    }
}

impl UransPlan {
    /// Checks the plan, naming the field that is out of range.
    ///
    /// ```
    /// use hugmb_cfd::urans::UransPlan;
    /// assert!(UransPlan::default().validate().is_ok());
    /// let bad = UransPlan { average_lengths: 9.0, ..UransPlan::default() };
    /// assert!(bad.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), CfdError> {
        if !(self.lengths > 0.0 && self.lengths <= 1000.0) {
            return Err(CfdError::invalid(
                "lengths",
                self.lengths,
                "0 < lengths <= 1000 body lengths of travel",
            ));
        }
        if !(self.average_lengths > 0.0 && self.average_lengths <= self.lengths) {
            return Err(CfdError::invalid(
                "average_lengths",
                self.average_lengths,
                "0 < average <= lengths (the window is at most the run)",
            ));
        }
        if !(self.max_co > 0.0 && self.max_co <= 20.0) {
            return Err(CfdError::invalid(
                "max_co",
                self.max_co,
                "0 < Courant number <= 20",
            ));
        }
        if !(1..=20).contains(&self.outer) {
            return Err(CfdError::invalid(
                "outer",
                self.outer,
                "1..=20 outer correctors a step",
            ));
        }
        if !(self.tol > 0.0 && self.tol < 0.5) {
            return Err(CfdError::invalid("tol", self.tol, "0 < tol < 0.5"));
        }
        Ok(())
    }

    /// The run's end, s, for a body of `length` at `speed`.
    pub fn end_s(&self, length: f64, speed: f64) -> f64 {
        self.lengths * length / speed
    }

    /// Where the averaging window starts, s.
    pub fn average_from_s(&self, length: f64, speed: f64) -> f64 {
        (self.lengths - self.average_lengths) * length / speed
    }
}

/// The settle test of a window's loads: the means of its two halves,
/// (X, Y, Z, K, M, N), their difference (second less first), and whether
/// every difference is within `tol` of its scale (`scales` = (q A, q A L)).
/// An empty or one-sample window has not settled.
pub fn settled(
    tail: &[crate::parse::ForceSample],
    scales: (f64, f64),
    tol: f64,
) -> (bool, [f64; 6]) {
    let n = tail.len();
    if n < 2 {
        return (false, [f64::INFINITY; 6]);
    }
    let mean = |s: &[crate::parse::ForceSample], k: usize| {
        s.iter()
            .map(|x| if k < 3 { x.force[k] } else { x.moment[k - 3] })
            .sum::<f64>()
            / s.len() as f64
    };
    let (a, b) = tail.split_at(n / 2);
    let mut drift = [0.0; 6];
    for (k, d) in drift.iter_mut().enumerate() {
        *d = mean(b, k) - mean(a, k);
    }
    let ok = drift.iter().enumerate().all(|(k, d)| {
        let scale = if k < 3 { scales.0 } else { scales.1 };
        d.abs() <= tol * scale
    });
    (ok, drift)
}

/// Writes a continuation of the steady case `steady` into `out` (created;
/// refused if it already holds a case): its mesh, its latest written fields
/// as time 0, pimpleFoam's dictionaries and the plan. Returns the case's
/// info as written.
///
/// The steady case must be a 3D one (not a 2D section, not a rotating
/// frame: SRFPimpleFoam is not wired) with a mesh and at least one written
/// iteration.
pub fn write_continuation(
    steady: &Path,
    out: &Path,
    plan: &UransPlan,
) -> Result<CaseInfo, CfdError> {
    plan.validate()?;
    let mut info = crate::run::case_info(steady)?;
    if info.section {
        return Err(CfdError::invalid(
            "case",
            steady.display(),
            "a 3D steady case (a 2D section runs in time already)",
        ));
    }
    if info.transient.is_some() {
        return Err(CfdError::invalid(
            "case",
            steady.display(),
            "a steady case (this one is a continuation already)",
        ));
    }
    if info.inflow.is_rotating() {
        return Err(CfdError::invalid(
            "case",
            steady.display(),
            "a case without a turn rate (a rotating frame's transient solver is not wired)",
        ));
    }
    if !crate::run::has_mesh(steady) {
        return Err(CfdError::invalid(
            "case",
            steady.display(),
            "a meshed case (run it with `hugmb cfd run` first)",
        ));
    }
    let (iteration, latest) = crate::sweep::latest_time(steady).ok_or_else(|| {
        CfdError::invalid(
            "case",
            steady.display(),
            "a case with at least one written iteration (run it with `hugmb cfd run` first)",
        )
    })?;
    if out.join(INFO_FILE).exists() {
        return Err(CfdError::invalid(
            "out",
            out.display(),
            "a folder without a case (run the continuation there with `hugmb cfd run`)",
        ));
    }
    // The steady case's own function objects, and its solver's dictionaries
    // as the template for the rest.
    let control_path = steady.join("system/controlDict");
    let control =
        std::fs::read_to_string(&control_path).map_err(|e| CfdError::io(&control_path, e))?;
    let functions = control
        .find("\nfunctions")
        .map(|i| &control[i + 1..])
        .ok_or_else(|| CfdError::Parse {
            path: control_path.clone(),
            what: "no functions block (the forces) to carry over".into(),
        })?;
    let lu = info.length / info.inflow.speed;
    let g = |x: f64| format!("{x}");
    let head = render(
        CONTROL.0,
        CONTROL.1,
        &[
            ("end_time", g(plan.end_s(info.length, info.inflow.speed))),
            // The first step is small and grows to the Courant number.
            ("dt", g(1e-4 * lu)),
            ("max_dt", g(0.05 * lu)),
            ("write_interval", g(0.5 * lu)),
            ("max_co", g(plan.max_co)),
        ],
    )?;
    let solution = render(SOLUTION.0, SOLUTION.1, &[("outer", plan.outer.to_string())])?;

    std::fs::create_dir_all(out).map_err(|e| CfdError::io(out, e))?;
    crate::sweep::copy_dir(&steady.join("constant"), &out.join("constant"))?;
    crate::sweep::copy_dir(&steady.join("system"), &out.join("system"))?;
    let zero = out.join("0");
    std::fs::create_dir_all(&zero).map_err(|e| CfdError::io(&zero, e))?;
    for f in FIELDS {
        let src = latest.join(f);
        if src.exists() {
            std::fs::copy(&src, zero.join(f)).map_err(|e| CfdError::io(&src, e))?;
        }
    }
    for f in ["log.checkMesh", "hugmb-point.json"] {
        let src = steady.join(f);
        if src.exists() {
            std::fs::copy(&src, out.join(f)).map_err(|e| CfdError::io(&src, e))?;
        }
    }
    let write = |rel: &str, text: String| -> Result<(), CfdError> {
        let p: PathBuf = out.join(rel);
        std::fs::write(&p, text).map_err(|e| CfdError::io(&p, e))
    };
    write("system/controlDict", format!("{head}{functions}"))?;
    write("system/fvSchemes", SCHEMES.1.to_string())?;
    write("system/fvSolution", solution)?;
    info.transient = Some(UransPlan {
        from_case: steady.display().to_string(),
        from_iteration: iteration,
        ..plan.clone()
    });
    // One rank unless asked at run time; the steady case's decomposition
    // is not carried over.
    info.np = 1;
    // Written last, atomically: a folder with it is a whole continuation.
    crate::sweep::write_json_atomic(&out.join(INFO_FILE), &info)?;
    Ok(info)
}

/// A continuation's run made longer or shorter (and its window moved): the
/// plan in the case's info and the controlDict's end time, so that
/// [`crate::run::run_case`] resumes it from its latest written time to the
/// new end. The Courant number and the outer correctors stay (they are the
/// numerics the run so far was made with). Returns the updated info.
pub fn set_length(case: &Path, lengths: f64, average_lengths: f64) -> Result<CaseInfo, CfdError> {
    let mut info = crate::run::case_info(case)?;
    let Some(plan) = info.transient.as_mut() else {
        return Err(CfdError::invalid(
            "case",
            case.display(),
            "a continuation in time (`hugmb cfd urans`)",
        ));
    };
    let new = UransPlan {
        lengths,
        average_lengths,
        ..plan.clone()
    };
    new.validate()?;
    *plan = new;
    let end = plan.end_s(info.length, info.inflow.speed);
    crate::run::set_control(case, &[("endTime", format!("{end}"))])?;
    crate::sweep::write_json_atomic(&case.join(INFO_FILE), &info)?;
    Ok(info)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse::ForceSample;

    fn sample(t: f64, y: f64, n: f64) -> ForceSample {
        ForceSample {
            iter: t,
            force: [-1.0, y, 0.0],
            moment: [0.0, 0.0, n],
        }
    }

    #[test]
    fn an_oscillation_about_a_steady_mean_settles_a_drift_does_not() {
        let scales = (10.0, 10.0);
        // Whole periods in each half: the halves' means agree.
        let osc: Vec<ForceSample> = (0..400)
            .map(|i| {
                let t = i as f64 * 0.01;
                let w = (std::f64::consts::TAU * t).sin();
                sample(t, 0.5 * w, 0.3 * w)
            })
            .collect();
        let (ok, drift) = settled(&osc, scales, 0.002);
        assert!(ok, "{drift:?}");
        assert!(drift.iter().all(|d| d.abs() < 1e-3));
        // A slow drift of the side force over the window is caught.
        let drifting: Vec<ForceSample> = (0..400)
            .map(|i| sample(i as f64 * 0.01, 0.05 * i as f64 / 400.0, 0.0))
            .collect();
        let (ok, drift) = settled(&drifting, scales, 0.002);
        assert!(!ok);
        assert!((drift[1] - 0.025).abs() < 1e-3, "{drift:?}");
        assert!(!settled(&osc[..1], scales, 0.002).0);
    }

    #[test]
    fn a_plan_is_checked_field_by_field() {
        let d = UransPlan::default();
        assert!(d.validate().is_ok());
        assert!((d.end_s(1.6, 0.5) - 6.0 * 3.2).abs() < 1e-12);
        assert!((d.average_from_s(1.6, 0.5) - 3.0 * 3.2).abs() < 1e-12);
        for (bad, field) in [
            (
                UransPlan {
                    lengths: 0.0,
                    ..d.clone()
                },
                "lengths",
            ),
            (
                UransPlan {
                    average_lengths: f64::NAN,
                    ..d.clone()
                },
                "average_lengths",
            ),
            (
                UransPlan {
                    max_co: 50.0,
                    ..d.clone()
                },
                "max_co",
            ),
            (
                UransPlan {
                    outer: 0,
                    ..d.clone()
                },
                "outer",
            ),
            (UransPlan { tol: 0.0, ..d }, "tol"),
        ] {
            let e = bad.validate().unwrap_err().to_string();
            assert!(e.starts_with(field), "{e}");
        }
    }
}
