//! The runner: OpenFOAM's applications as subprocesses, every log kept in
//! the case (`log.<application>`), serial or decomposed (hierarchical) under
//! `mpirun -np N`; while the solver runs, the force history is watched and,
//! once it has converged, the solver is told to write and stop (`stopAt
//! writeNow` in the re-read controlDict). A failing step is reported with
//! OpenFOAM's own FATAL line.
//!
//! Convergence: over the last `window` iterations (100 by default) every
//! component of the total force and moment, and the drag, moves by less
//! than `tol` (0.1 % by default) of its
//! scale (its mean magnitude, but at least q A_ref for forces and q A_ref L
//! for moments, so a component that is zero by symmetry does not demand an
//! impossible relative accuracy), after at least `min_iter`
//! iterations (a warm start, which begins from a converged neighbour's
//! fields, after one window: the window's test is the guard either way;
//! session 10). The reported loads are the means over that window and the
//! window's range is kept as the result's unsteadiness (`swing`). A case
//! that reaches its iteration limit first is reported with `converged:
//! false` and the same means and swing. The test a result was judged by is
//! recorded in it ([`CaseResult::criterion`]).
//!
//! The default test was 0.5 % over 50 iterations through session 11
//! ([`Criterion::LEGACY`]); it let slow drifts pass: the SUBOFF hull's fine
//! case at 5.92 kn passed it at 103 iterations with 79.6 N and reached 81.0
//! N (friction +5 %) once continued to its residuals' convergence, and the
//! glider's beta = -30 deg case moved its side force by 3 % and yaw moment
//! by 1.8 % over 150 more iterations (docs/VALIDATION.md, session 11). Since
//! session 12 the default is 0.1 % over 100, the SUBOFF validation's since
//! session 11, and the committed glider table was continued under it.

use crate::case::{CaseInfo, INFO_FILE};
use crate::error::CfdError;
use crate::parse::{self, ForceSample};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How to run a case.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOptions {
    /// MPI ranks (1: serial).
    pub np: u32,
    /// Iteration limit (None: the case's own).
    pub max_iter: Option<u32>,
    /// Convergence window, iterations.
    pub window: usize,
    /// Relative tolerance over the window.
    pub tol: f64,
    /// Fewest iterations before convergence is judged.
    pub min_iter: usize,
    /// How often the force history is read.
    pub poll: Duration,
}

impl RunOptions {
    /// The convergence test these options judge a steady run by.
    pub fn criterion(&self) -> Criterion {
        Criterion {
            window: self.window,
            tol: self.tol,
        }
    }

    /// Checks the convergence test's window and tolerance.
    ///
    /// ```
    /// use hugmb_cfd::RunOptions;
    /// let o = RunOptions { window: 100, tol: 1e-3, ..RunOptions::default() };
    /// assert!(o.validate().is_ok());
    /// let bad = RunOptions { tol: 0.0, ..RunOptions::default() };
    /// assert!(bad.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), CfdError> {
        if !(2..=10_000).contains(&self.window) {
            return Err(CfdError::invalid(
                "window",
                self.window,
                "2 to 10000 iterations",
            ));
        }
        if !(self.tol.is_finite() && self.tol > 0.0 && self.tol < 1.0) {
            return Err(CfdError::invalid(
                "tol",
                self.tol,
                "greater than 0 and less than 1",
            ));
        }
        Ok(())
    }

    /// The options a run starting cold or warm is judged with: a warm start
    /// (a converged neighbour's fields) needs no more than one window before
    /// its window's test may stop it.
    pub fn for_start(&self, warm: bool) -> RunOptions {
        RunOptions {
            min_iter: if warm {
                self.min_iter.min(self.window)
            } else {
                self.min_iter
            },
            ..self.clone()
        }
    }
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            np: 1,
            max_iter: None,
            window: 100,
            tol: 1e-3,
            min_iter: 100,
            poll: Duration::from_secs(2),
        }
    }
}

/// Loads on one part (or all), body axes, N and N m about the case's
/// reference point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct PartLoads {
    /// X, Y, Z, N.
    pub force: [f64; 3],
    /// K, M, N, N m.
    pub moment: [f64; 3],
}

/// What a finished case gives.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// Force X, N (body axes).
    pub Fx_N: f64,
    /// Force Y, N.
    pub Fy_N: f64,
    /// Force Z, N.
    pub Fz_N: f64,
    /// Moment K about the reference point, N m.
    pub Mx_Nm: f64,
    /// Moment M, N m.
    pub My_Nm: f64,
    /// Moment N, N m.
    pub Mz_Nm: f64,
    /// Drag (the force against the body's velocity), N.
    pub drag_N: f64,
    /// Whether the force history converged before the iteration limit.
    pub converged: bool,
    /// Iterations run.
    pub iterations: u64,
    /// Cells of the mesh.
    pub cells: u64,
    /// Wall time of this run (meshing included when it meshed), s.
    pub wall_s: f64,
    /// Mean of the walls' average y+.
    pub yplus_mean: f64,
    /// Largest y+ on the walls.
    pub yplus_max: f64,
    /// Range of (Fx, Fy, Fz, Mx, My, Mz) over the final window.
    pub swing: [f64; 6],
    /// Last initial residual of each field.
    pub residuals: Vec<(String, f64)>,
    /// Loads part by part (same frame and point).
    pub parts: Vec<(String, PartLoads)>,
    /// Reference point (body x), m.
    pub x_ref_m: f64,
    /// MPI ranks used.
    pub np: u32,
    /// Whether the run started from another case's fields.
    pub warm_start: bool,
    /// A 2D section's shedding Strouhal number f L / U (its loads are means
    /// over whole shedding periods, per metre of span); absent in 3D.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strouhal: Option<f64>,
    /// A transient run's simulated time, s; absent for a steady one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub simulated_s: Option<f64>,
    /// The convergence test a steady run was judged by; absent in results
    /// written before session 12, which were all judged by the runner's
    /// default ([`Criterion::LEGACY`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub criterion: Option<Criterion>,
    /// A continuation in time ([`crate::urans`]): the averaging window
    /// [from, to], s; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window_s: Option<[f64; 2]>,
    /// A continuation's settle test: the mean of the window's second half
    /// less its first's, (X, Y, Z, K, M, N) in N and N m; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drift: Option<[f64; 6]>,
}

/// A steady run's convergence test: every load's range over the last
/// `window` iterations within `tol` of its scale (the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Criterion {
    /// Window, iterations.
    pub window: usize,
    /// Relative tolerance over the window.
    pub tol: f64,
}

impl Criterion {
    /// The test every result without a recorded criterion was judged by
    /// (the runner's default through session 11: 0.5 % over 50 iterations).
    pub const LEGACY: Criterion = Criterion {
        window: 50,
        tol: 0.005,
    };

    /// Whether passing this test implies passing `other` as well: a window
    /// at least as long and a tolerance at least as tight.
    pub fn implies(&self, other: &Criterion) -> bool {
        self.window >= other.window && self.tol <= other.tol
    }
}

impl CaseResult {
    /// The convergence test this result was judged by (the legacy default
    /// when none was recorded); None for a transient section.
    pub fn judged_by(&self) -> Option<Criterion> {
        if self.simulated_s.is_some() {
            None
        } else {
            Some(self.criterion.unwrap_or(Criterion::LEGACY))
        }
    }

    /// Whether this result already answers a run asked for `asked`: it was
    /// judged by a test at least as strict (a transient result always).
    pub fn meets(&self, asked: &Criterion) -> bool {
        self.judged_by().is_none_or(|c| c.implies(asked))
    }
}

/// OpenFOAM on this machine: where its applications are, and its version.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Installation {
    /// simpleFoam's path.
    pub simple_foam: PathBuf,
    /// WM_PROJECT_DIR used.
    pub project_dir: PathBuf,
    /// The version the banner prints (e.g. "1912").
    pub version: String,
    /// mpirun's path, if any.
    pub mpirun: Option<PathBuf>,
}

fn which(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

fn project_dir() -> PathBuf {
    std::env::var_os("WM_PROJECT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/share/openfoam"))
}

/// Finds OpenFOAM (simpleFoam on PATH, its etc folder), or says why not.
pub fn installation() -> Result<Installation, CfdError> {
    let simple_foam =
        which("simpleFoam").ok_or_else(|| CfdError::NoOpenFoam("no simpleFoam on PATH".into()))?;
    let pd = project_dir();
    if !pd.join("etc").join("controlDict").exists() {
        return Err(CfdError::NoOpenFoam(format!(
            "{} has no etc/controlDict (set WM_PROJECT_DIR)",
            pd.display()
        )));
    }
    let version = Command::new(&simple_foam)
        .arg("-help")
        .env("WM_PROJECT_DIR", &pd)
        .output()
        .ok()
        .and_then(|o| {
            // The usage line: "Using: OpenFOAM- (1912) - visit www.openfoam.com".
            let t = String::from_utf8_lossy(&o.stdout).to_string();
            t.lines().find_map(|l| {
                let o = l.find("OpenFOAM")?;
                let i = l[o..].find('(')? + o + 1;
                let j = l[i..].find(')')? + i;
                Some(format!("v{}", &l[i..j]))
            })
        })
        .unwrap_or_else(|| "unknown".into());
    Ok(Installation {
        simple_foam,
        project_dir: pd,
        version,
        mpirun: which("mpirun"),
    })
}

/// Runs one application in `case`, its output into `log.<app>`.
pub(crate) fn step(case: &Path, app: &str, args: &[&str], np: u32) -> Result<(), CfdError> {
    step_logged(case, app, args, np, app)
}

/// [`step`] with its log kept as `log.<log_name>` (a post-processing run of
/// the solver must not overwrite the solver's own log).
pub(crate) fn step_logged(
    case: &Path,
    app: &str,
    args: &[&str],
    np: u32,
    log_name: &str,
) -> Result<(), CfdError> {
    let log = case.join(format!("log.{log_name}"));
    let file = std::fs::File::create(&log).map_err(|e| CfdError::io(&log, e))?;
    let err = file.try_clone().map_err(|e| CfdError::io(&log, e))?;
    let mut cmd = mpi_command(app, args, np);
    let status = cmd
        .current_dir(case)
        .stdout(Stdio::from(file))
        .stderr(Stdio::from(err))
        .status()
        .map_err(|e| step_error(app, &log, format!("cannot start: {e}")))?;
    if status.success() {
        return Ok(());
    }
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    Err(step_error(
        app,
        &log,
        parse::fatal(&text).unwrap_or_else(|| format!("exit status {status}")),
    ))
}

fn step_error(app: &str, log: &Path, fatal: String) -> CfdError {
    CfdError::Step {
        step: app.into(),
        log: log.to_path_buf(),
        fatal,
    }
}

fn mpi_command(app: &str, args: &[&str], np: u32) -> Command {
    let mut cmd = if np > 1 {
        let mut c = Command::new("mpirun");
        c.args(["-np", &np.to_string(), app])
            .args(args)
            .arg("-parallel");
        c
    } else {
        let mut c = Command::new(app);
        c.args(args);
        c
    };
    cmd.env("WM_PROJECT_DIR", project_dir())
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .stdin(Stdio::null());
    cmd
}

/// Reads a case's [`CaseInfo`].
pub fn case_info(case: &Path) -> Result<CaseInfo, CfdError> {
    read_json(&case.join(INFO_FILE))
}

/// Reads a JSON file the crate wrote.
pub(crate) fn read_json<T: serde::de::DeserializeOwned>(p: &Path) -> Result<T, CfdError> {
    let text = std::fs::read_to_string(p).map_err(|e| CfdError::io(p, e))?;
    serde_json::from_str(&text).map_err(|e| CfdError::Parse {
        path: p.to_path_buf(),
        what: e.to_string(),
    })
}

/// Whether a mesh is already in the case.
pub fn has_mesh(case: &Path) -> bool {
    case.join("constant/polyMesh/faces").exists() && case.join("log.checkMesh").exists()
}

/// Meshes the case: blockMesh, surfaceFeatureExtract, snappyHexMesh,
/// checkMesh. Returns the cell count.
///
/// A 2D section (a `mesh3d/` folder beside its system/) is meshed there on
/// its slab, then the case's own mesh is extruded from the slab's front
/// face (extrudeMesh) and its faces across the plane made empty
/// (createPatch).
pub fn mesh(case: &Path) -> Result<u64, CfdError> {
    let slab = case.join("mesh3d");
    let section = slab.join("system/snappyHexMeshDict").exists();
    let at = if section { slab.as_path() } else { case };
    step(at, "blockMesh", &[], 1)?;
    step(at, "surfaceFeatureExtract", &[], 1)?;
    step(at, "snappyHexMesh", &["-overwrite"], 1)?;
    if section {
        step(case, "extrudeMesh", &[], 1)?;
        step(case, "createPatch", &["-overwrite"], 1)?;
    }
    step(case, "checkMesh", &[], 1)?;
    cell_count(case)
}

pub(crate) fn cell_count(case: &Path) -> Result<u64, CfdError> {
    let log = case.join("log.checkMesh");
    let text = std::fs::read_to_string(&log).map_err(|e| CfdError::io(&log, e))?;
    parse::cells(&text).ok_or_else(|| CfdError::Parse {
        path: log,
        what: "no cell count".into(),
    })
}

/// The convergence judgement over a force history (see the module docs).
/// Returns the means and ranges over the window, if converged.
pub fn judge(
    hist: &[ForceSample],
    drag_dir: [f64; 3],
    scales: (f64, f64),
    opts: &RunOptions,
) -> (bool, [f64; 6], [f64; 6]) {
    let w = opts.window.max(2);
    let n = hist.len();
    let tail = &hist[n.saturating_sub(w)..];
    let (mean, range) = window_stats(tail);
    if n < opts.min_iter.max(w) {
        return (false, mean, range);
    }
    let drag = |s: &ForceSample| (0..3).map(|k| s.force[k] * drag_dir[k]).sum::<f64>();
    let (dlo, dhi, dsum) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY, 0.0), |a, s| {
            let v = drag(s);
            (a.0.min(v), a.1.max(v), a.2 + v)
        });
    let dmean = dsum / tail.len() as f64;
    let ok_drag = dhi - dlo <= opts.tol * dmean.abs().max(scales.0);
    let ok = (0..6).all(|k| {
        let floor = if k < 3 { scales.0 } else { scales.1 };
        range[k] <= opts.tol * mean[k].abs().max(floor)
    });
    (ok && ok_drag, mean, range)
}

/// The mean and the range (largest less smallest) of (X, Y, Z, K, M, N)
/// over `tail` (ranges infinite for an empty one).
fn window_stats(tail: &[ForceSample]) -> ([f64; 6], [f64; 6]) {
    let comp = |s: &ForceSample, k: usize| if k < 3 { s.force[k] } else { s.moment[k - 3] };
    let mut mean = [0.0; 6];
    let mut range = [0.0; 6];
    for k in 0..6 {
        let (lo, hi, sum) = tail
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY, 0.0), |a, s| {
                let v = comp(s, k);
                (a.0.min(v), a.1.max(v), a.2 + v)
            });
        mean[k] = sum / tail.len().max(1) as f64;
        range[k] = if tail.is_empty() {
            f64::INFINITY
        } else {
            hi - lo
        };
    }
    (mean, range)
}

fn set_stop_now(case: &Path) -> Result<(), CfdError> {
    set_control(case, &[("stopAt", "writeNow".into())])
}

/// Sets entries of the case's controlDict: each top-level line (outside
/// every `{ }` block: a function object's own `writeInterval` is left
/// alone) that starts with the key is replaced by `key value;`.
pub(crate) fn set_control(case: &Path, entries: &[(&str, String)]) -> Result<(), CfdError> {
    let p = case.join("system/controlDict");
    let text = std::fs::read_to_string(&p).map_err(|e| CfdError::io(&p, e))?;
    std::fs::write(&p, set_entries(&text, entries) + "\n").map_err(|e| CfdError::io(&p, e))
}

/// [`set_control`]'s edit of a dictionary's text.
fn set_entries(text: &str, entries: &[(&str, String)]) -> String {
    let mut depth = 0i64;
    text.lines()
        .map(|l| {
            let t = l.trim_start();
            let line = if depth == 0 {
                entries
                    .iter()
                    .find(|(k, _)| {
                        t.strip_prefix(k)
                            .is_some_and(|r| r.starts_with(char::is_whitespace))
                    })
                    .map_or_else(|| l.to_string(), |(k, v)| format!("{k:<16}{v};"))
            } else {
                l.to_string()
            };
            depth += l.matches('{').count() as i64 - l.matches('}').count() as i64;
            line
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The write interval and end of a run of `max_iter` iterations: OpenFOAM
/// writes only at write times, so the end must be one. The interval is the
/// largest divisor of the limit up to 100; a limit with none from 10 up is
/// rounded up to a multiple of 10.
pub fn write_plan(max_iter: u32) -> (u32, u32) {
    let d = (1..=100.min(max_iter))
        .rev()
        .find(|d| max_iter.is_multiple_of(*d))
        .unwrap_or(1);
    if d >= 10 {
        (d, max_iter)
    } else {
        let end = max_iter.div_ceil(10) * 10;
        (
            (1..=100.min(end))
                .rev()
                .find(|d| end.is_multiple_of(*d))
                .unwrap_or(10),
            end,
        )
    }
}

fn set_end_time(case: &Path, max_iter: u32) -> Result<(), CfdError> {
    let (interval, end) = write_plan(max_iter);
    set_control(
        case,
        &[
            ("endTime", end.to_string()),
            ("writeInterval", interval.to_string()),
            ("stopAt", "endTime".into()),
        ],
    )
}

/// Sets the decomposition of `case` to `np` subdomains along x.
pub(crate) fn set_subdomains(case: &Path, np: u32) -> Result<(), CfdError> {
    let p = case.join("system/decomposeParDict");
    let text = std::fs::read_to_string(&p).map_err(|e| CfdError::io(&p, e))?;
    let text = text
        .lines()
        .map(|l| {
            if l.starts_with("numberOfSubdomains") {
                format!("numberOfSubdomains {np};")
            } else if l.starts_with("hierarchicalCoeffs") {
                format!("hierarchicalCoeffs {{ n ({np} 1 1); order xyz; }}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&p, text + "\n").map_err(|e| CfdError::io(&p, e))
}

/// Readies a transient case for a run to `end_time_s` on `np` ranks: the
/// end time set (and stopAt reset, after a run that was told to stop), and
/// for `np > 1` the decomposition, made from the latest written time unless
/// one is there. Returns the ranks.
pub(crate) fn prepare_transient(case: &Path, end_time_s: f64, np: u32) -> Result<u32, CfdError> {
    set_control(
        case,
        &[
            ("stopAt", "endTime".into()),
            ("endTime", format!("{end_time_s}")),
        ],
    )?;
    let np = np.max(1);
    if np > 1 {
        set_subdomains(case, np)?;
        if !case.join("processor0").exists() {
            step(case, "decomposePar", &["-force", "-latestTime"], 1)?;
        }
    }
    Ok(np)
}

/// After a run on `np` ranks, its latest time reconstructed into the case.
pub(crate) fn reconstruct(case: &Path, np: u32) -> Result<(), CfdError> {
    if np > 1 {
        step(case, "reconstructPar", &["-latestTime"], 1)?;
    }
    Ok(())
}

/// Runs the solver `app` in `case` (appending to `log.<app>`), calling
/// `done` every `poll`; once it says the run is done, the solver is told
/// to write and stop. Returns the log's text; a failing solver is reported
/// with its FATAL line.
pub(crate) fn watch(
    case: &Path,
    app: &str,
    np: u32,
    poll: Duration,
    mut done: impl FnMut() -> bool,
) -> Result<String, CfdError> {
    let log = case.join(format!("log.{app}"));
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&log)
        .map_err(|e| CfdError::io(&log, e))?;
    let err = file.try_clone().map_err(|e| CfdError::io(&log, e))?;
    let mut child = mpi_command(app, &[], np)
        .current_dir(case)
        .stdout(Stdio::from(file))
        .stderr(Stdio::from(err))
        .spawn()
        .map_err(|e| step_error(app, &log, format!("cannot start: {e}")))?;
    // OpenFOAM re-reads controlDict only when its time stamp is newer than
    // the one it read by more than fileModificationSkew (10 s in v1912's
    // etc/controlDict), so the stop request is written again every 15 s
    // until the solver obeys (a restart that has already converged asks
    // within seconds of the launch).
    let mut stop_sent: Option<Instant> = None;
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| CfdError::io(&log, e))? {
            break s;
        }
        std::thread::sleep(poll);
        match stop_sent {
            None => {
                if done() {
                    set_stop_now(case)?;
                    stop_sent = Some(Instant::now());
                }
            }
            Some(t) if t.elapsed() > Duration::from_secs(15) => {
                set_stop_now(case)?;
                stop_sent = Some(Instant::now());
            }
            Some(_) => {}
        }
    };
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    if !status.success() {
        return Err(step_error(
            app,
            &log,
            parse::fatal(&text).unwrap_or_else(|| format!("exit status {status}")),
        ));
    }
    Ok(text)
}

/// The shedding of a 2D section, judged on its side force (Y) over five
/// whole periods to 2 %; the Strouhal number is on the body length.
fn section_shedding(
    hist: &[ForceSample],
    info: &CaseInfo,
) -> Result<crate::flow2d::Shedding, CfdError> {
    let q_area = 0.5 * info.rho * info.inflow.speed.powi(2) * info.ref_area;
    crate::flow2d::shedding(hist, q_area, info.length, info.inflow.speed, 5, 0.02)
}

/// Runs a written case to a result: meshes it if it has no mesh, runs the
/// solver (resuming from its latest written iteration), watches
/// convergence, and parses the loads. `warm` records that the case's
/// initial fields came from another case.
pub fn run_case(case: &Path, opts: &RunOptions, warm: bool) -> Result<CaseResult, CfdError> {
    run_case_with_progress(case, opts, warm, &mut |_, _| {})
}

/// [`run_case`], calling `progress(done, total)` as the force history
/// grows: iterations of the limit for a steady case, seconds of the end
/// time for a transient 2D section.
pub fn run_case_with_progress(
    case: &Path,
    opts: &RunOptions,
    warm: bool,
    progress: &mut dyn FnMut(f64, f64),
) -> Result<CaseResult, CfdError> {
    let info = case_info(case)?;
    opts.validate()?;
    installation()?;
    let opts = &opts.for_start(warm);
    let t0 = Instant::now();
    let cells = if has_mesh(case) {
        cell_count(case)?
    } else {
        mesh(case)?
    };
    let max_iter = opts.max_iter.unwrap_or(info.max_iter);
    let transient = info.is_transient();
    if transient {
        // A transient run ends at its written end time (or, a section, once
        // periodic).
        set_control(case, &[("stopAt", "endTime".into())])?;
    } else {
        set_end_time(case, max_iter)?;
    }
    let np = opts.np.max(1);
    if np > 1 {
        set_subdomains(case, np)?;
        if !case.join("processor0").exists() {
            step(case, "decomposePar", &["-force"], 1)?;
        }
    }
    // The solver, watched.
    let app = if transient {
        "pimpleFoam"
    } else if info.inflow.is_rotating() {
        "SRFSimpleFoam"
    } else {
        "simpleFoam"
    };
    let drag_dir = info.inflow.drag_direction();
    let q = 0.5 * info.rho * info.inflow.speed * info.inflow.speed;
    let scales = (q * info.ref_area, q * info.ref_area * info.length);
    let total = if let Some(plan) = &info.transient {
        plan.end_s(info.length, info.inflow.speed)
    } else if info.section {
        crate::case::SECTION_END_LENGTHS * info.length / info.inflow.speed
    } else {
        f64::from(max_iter)
    };
    let text = watch(case, app, np, opts.poll, || {
        parse::force_history(case, "forces").is_ok_and(|h| {
            if let Some(last) = h.last() {
                progress(last.iter, total);
            }
            if info.transient.is_some() {
                // A continuation runs to its end: its window is fixed.
                false
            } else if info.section {
                section_shedding(&h, &info).is_ok_and(|s| s.periodic)
            } else {
                judge(&h, drag_dir, scales, opts).0
            }
        })
    })?;
    if np > 1 {
        step(case, "reconstructPar", &["-latestTime"], 1)?;
    }
    let hist = parse::force_history(case, "forces")?;
    if hist.is_empty() {
        return Err(CfdError::Parse {
            path: case.join("postProcessing/forces"),
            what: "the solver wrote no force history".into(),
        });
    }
    // The averaging window: the last `window` iterations of a steady run,
    // the last whole shedding periods of a section's transient one (its last
    // fifth when it has not shed enough periods yet).
    let mut drift = None;
    let (converged, mean, swing, span, strouhal) = if let Some(plan) = &info.transient {
        let t0 = plan.average_from_s(info.length, info.inflow.speed);
        let tail: Vec<ForceSample> = hist.iter().filter(|s| s.iter >= t0).copied().collect();
        let (mean, swing) = window_stats(&tail);
        let (ok, d) = crate::urans::settled(&tail, scales, plan.tol);
        // Settled, and the run reached its end (not one cut short).
        let end = plan.end_s(info.length, info.inflow.speed);
        let reached = hist.last().is_some_and(|s| s.iter >= end * (1.0 - 1e-6));
        drift = Some(d);
        (ok && reached, mean, swing, (t0, f64::INFINITY), None)
    } else if info.section {
        let sh = section_shedding(&hist, &info);
        let (t0, t1) = match &sh {
            Ok(s) => (s.window_s[0], s.window_s[1]),
            Err(_) => (hist[hist.len() * 4 / 5].iter, f64::INFINITY),
        };
        let tail: Vec<ForceSample> = hist
            .iter()
            .filter(|s| s.iter >= t0 && s.iter < t1)
            .copied()
            .collect();
        let (mean, swing) = window_stats(&tail);
        let ok = sh.as_ref().is_ok_and(|s| s.periodic);
        (ok, mean, swing, (t0, t1), sh.ok().map(|s| s.strouhal))
    } else {
        let (c, m, sw) = judge(&hist, drag_dir, scales, opts);
        let from = hist[hist.len().saturating_sub(opts.window.max(2))].iter;
        (c, m, sw, (from, f64::INFINITY), None)
    };
    let within = |s: &&ForceSample| s.iter >= span.0 && s.iter < span.1;
    let tail: Vec<ForceSample> = hist.iter().filter(within).copied().collect();
    let drag = tail
        .iter()
        .map(|s| (0..3).map(|k| s.force[k] * drag_dir[k]).sum::<f64>())
        .sum::<f64>()
        / tail.len() as f64;
    let mut parts = Vec::new();
    for p in &info.parts {
        let h = parse::force_history(case, &format!("forces_{p}"))?;
        let t: Vec<ForceSample> = h.iter().filter(within).copied().collect();
        let n = t.len().max(1) as f64;
        let mut l = PartLoads::default();
        for s in &t {
            for k in 0..3 {
                l.force[k] += s.force[k] / n;
                l.moment[k] += s.moment[k] / n;
            }
        }
        parts.push((p.clone(), l));
    }
    let (yplus_mean, yplus_max) = parse::yplus(case).unwrap_or((f64::NAN, f64::NAN));
    if !mean.iter().all(|v| v.is_finite()) {
        return Err(CfdError::Parse {
            path: case.join("postProcessing/forces"),
            what: "non-finite loads (the solution diverged)".into(),
        });
    }
    Ok(CaseResult {
        Fx_N: mean[0],
        Fy_N: mean[1],
        Fz_N: mean[2],
        Mx_Nm: mean[3],
        My_Nm: mean[4],
        Mz_Nm: mean[5],
        drag_N: drag,
        converged,
        // A transient history's "iteration" is its time: count its steps.
        iterations: if transient {
            hist.len() as u64
        } else {
            hist.last().map_or(0, |s| s.iter as u64)
        },
        cells,
        wall_s: t0.elapsed().as_secs_f64(),
        yplus_mean,
        yplus_max,
        swing,
        residuals: parse::residuals(&text),
        parts,
        x_ref_m: info.x_ref,
        np,
        warm_start: warm,
        strouhal,
        simulated_s: transient.then(|| hist.last().map_or(0.0, |s| s.iter)),
        criterion: (!transient).then(|| opts.criterion()),
        window_s: info
            .transient
            .as_ref()
            .map(|_| [span.0, hist.last().map_or(span.0, |s| s.iter)]),
        drift,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_result_meets_only_tests_no_stricter_than_its_own() {
        let r: CaseResult = serde_json::from_str(include_str!(
            "../../../designs/cfd/default-sweep-spalding-results/cases/aoa+0.0_ss+0.0_a+0.0_b+0.0_s+0.0_v0.500_coarse/result.json"
        ))
        .unwrap();
        let legacy = RunOptions {
            window: 50,
            tol: 0.005,
            ..RunOptions::default()
        };
        let strict = RunOptions::default();
        assert_eq!(legacy.criterion(), Criterion::LEGACY);
        let mut old = r.clone();
        old.criterion = None;
        // Written before the test was recorded: judged by the legacy default.
        assert_eq!(old.judged_by(), Some(Criterion::LEGACY));
        assert!(old.meets(&legacy.criterion()));
        assert!(!old.meets(&strict.criterion()));
        let mut new = r.clone();
        new.criterion = Some(strict.criterion());
        assert!(new.meets(&strict.criterion()) && new.meets(&legacy.criterion()));
        // A longer window alone, or a tighter tolerance alone, is stricter.
        for c in [
            Criterion {
                window: 200,
                tol: 1e-3,
            },
            Criterion {
                window: 100,
                tol: 5e-4,
            },
        ] {
            assert!(!new.meets(&c), "{c:?}");
            assert!(c.implies(&strict.criterion()));
        }
        // A transient section is not judged by a window.
        let mut section = r;
        section.simulated_s = Some(10.0);
        assert_eq!(section.judged_by(), None);
        assert!(section.meets(&Criterion {
            window: 10_000,
            tol: 1e-9
        }));
        assert!(strict.validate().is_ok());
        for bad in [
            RunOptions {
                window: 1,
                ..legacy.clone()
            },
            RunOptions {
                tol: f64::NAN,
                ..legacy.clone()
            },
            RunOptions {
                tol: 1.0,
                ..legacy.clone()
            },
        ] {
            assert!(bad.validate().is_err(), "{bad:?}");
        }
    }

    #[test]
    fn control_edits_touch_top_level_entries_only() {
        let text = "FoamFile { version 2.0; }\nendTime         400;\nwriteInterval   100;\nfunctions\n{\n    forces\n    {\n        writeInterval   1;\n    }\n}";
        let out = set_entries(
            text,
            &[("writeInterval", "50".into()), ("endTime", "7".into())],
        );
        assert!(out.contains("\nwriteInterval   50;\n"), "{out}");
        assert!(out.contains("\nendTime         7;\n"), "{out}");
        assert!(out.contains("        writeInterval   1;"), "{out}");
        assert_eq!(out.lines().count(), text.lines().count());
    }

    #[test]
    fn a_warm_start_is_judged_after_one_window() {
        let o = RunOptions::default();
        assert_eq!(o.for_start(false), o);
        let w = o.for_start(true);
        assert_eq!(w.min_iter, o.window);
        assert_eq!((w.window, w.tol, w.np), (o.window, o.tol, o.np));
        // A floor already below the window stays.
        let low = RunOptions {
            min_iter: 10,
            ..RunOptions::default()
        };
        assert_eq!(low.for_start(true).min_iter, 10);
    }
}
