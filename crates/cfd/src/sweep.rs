//! Sweeps: a manifest (TOML) of cases over speed, angle of attack,
//! sideslip and the bow's alpha, beta and stroke; one folder per case under
//! `DIR/cases/`; resumable.
//!
//! * A finished case has `result.json`, written atomically (a temporary file
//!   renamed), so nothing half-written counts; it is never recomputed,
//!   except that a sweep asked for a stricter convergence test than a
//!   case's result was judged by (its recorded [`run::Criterion`]) continues
//!   that case from its latest written iteration under the new test (or,
//!   when its fields are gone, computes it again), and says so in the
//!   summary (`tightened`).
//! * An interrupted case restarts from its latest written iteration.
//! * A failed case is recorded (`failure.txt`, with the step and OpenFOAM's
//!   FATAL line) and the sweep goes on; a later sweep retries it only when
//!   asked to.
//! * Cases that share the bow's pose and the mesh level share one mesh (it
//!   is made once and copied), and a case starts from the converged fields
//!   of the nearest finished case of its group (in angle of attack,
//!   sideslip and speed), with its own far-field values and the velocity
//!   moved by the change of free stream ([`warm_start`]); the first of a
//!   group starts from a uniform field.
//! * `jobs` groups run at once.
//!
//! The manifest: an optional `[defaults]` table, a list of `[[case]]`
//! tables and an optional `[grid]` table (lists whose product is added to
//! the cases), each with any of `aoa_deg`, `sideslip_deg`, `alpha_deg`,
//! `beta_deg`, `s_mm`, `speed_m_s`, `mesh`, `max_iter`. Unset: 0 for the
//! angles and the stroke, the design's speed, `coarse`, 1500 iterations.

use crate::case::{Body, CaseSpec, DEFAULT_MAX_ITER, FIELDS, Inflow, MeshLevel};
use crate::error::CfdError;
use crate::run::{self, CaseResult, RunOptions};
use hugmb_hydro::HullParams;
use hugmb_mechanism::Attitude;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// One manifest entry (every key optional).
#[derive(Clone, Debug, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// Angle of attack, deg.
    pub aoa_deg: Option<f64>,
    /// Sideslip, deg.
    pub sideslip_deg: Option<f64>,
    /// Bow alpha, deg.
    pub alpha_deg: Option<f64>,
    /// Bow beta, deg.
    pub beta_deg: Option<f64>,
    /// Stroke, mm.
    pub s_mm: Option<f64>,
    /// Speed, m/s.
    pub speed_m_s: Option<f64>,
    /// The body's pitch rate q, deg/s (a rotating-arm case).
    pub pitch_rate_deg_s: Option<f64>,
    /// The body's yaw rate r, deg/s (a rotating-arm case).
    pub yaw_rate_deg_s: Option<f64>,
    /// Mesh level.
    pub mesh: Option<MeshLevel>,
    /// Iteration limit.
    pub max_iter: Option<u32>,
    /// The hull's 2D section in the plane of beta (transient; loads per
    /// metre of span) instead of the 3D hull.
    pub section: Option<bool>,
}

/// The grid form: the product of the lists (an absent list: the default).
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// Angles of attack, deg.
    #[serde(default)]
    pub aoa_deg: Vec<f64>,
    /// Sideslips, deg.
    #[serde(default)]
    pub sideslip_deg: Vec<f64>,
    /// Bow alphas, deg.
    #[serde(default)]
    pub alpha_deg: Vec<f64>,
    /// Bow betas, deg.
    #[serde(default)]
    pub beta_deg: Vec<f64>,
    /// Strokes, mm.
    #[serde(default)]
    pub s_mm: Vec<f64>,
    /// Speeds, m/s.
    #[serde(default)]
    pub speed_m_s: Vec<f64>,
    /// Pitch rates, deg/s.
    #[serde(default)]
    pub pitch_rate_deg_s: Vec<f64>,
    /// Yaw rates, deg/s.
    #[serde(default)]
    pub yaw_rate_deg_s: Vec<f64>,
}

/// A sweep manifest.
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Values for every case that does not set them.
    #[serde(default)]
    pub defaults: Entry,
    /// The cases.
    #[serde(default)]
    pub case: Vec<Entry>,
    /// A grid of cases.
    pub grid: Option<Grid>,
}

/// A case with every value set.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Angle of attack, deg.
    pub aoa_deg: f64,
    /// Sideslip, deg.
    pub sideslip_deg: f64,
    /// Bow alpha, deg.
    pub alpha_deg: f64,
    /// Bow beta, deg.
    pub beta_deg: f64,
    /// Stroke, mm.
    pub s_mm: f64,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Pitch rate, deg/s.
    #[serde(default)]
    pub pitch_rate_deg_s: f64,
    /// Yaw rate, deg/s.
    #[serde(default)]
    pub yaw_rate_deg_s: f64,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// Iteration limit.
    pub max_iter: u32,
    /// A 2D section (left out of the JSON of a 3D case).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub section: bool,
}

impl Point {
    /// The case's folder name (one per distinct point).
    /// A turning case adds its rates (`_q..._r...`, deg/s), so the ids of
    /// cases without rates stay what they were before rates existed.
    pub fn id(&self) -> String {
        let rates = if self.pitch_rate_deg_s != 0.0 || self.yaw_rate_deg_s != 0.0 {
            format!(
                "_q{:+.2}_r{:+.2}",
                self.pitch_rate_deg_s, self.yaw_rate_deg_s
            )
        } else {
            String::new()
        };
        format!(
            "aoa{:+.1}_ss{:+.1}_a{:+.1}_b{:+.1}_s{:+.1}_v{:.3}{rates}_{}{}",
            self.aoa_deg,
            self.sideslip_deg,
            self.alpha_deg,
            self.beta_deg,
            self.s_mm,
            self.speed_m_s,
            self.mesh.name(),
            if self.section { "_2d" } else { "" }
        )
    }

    /// The geometry (bow pose and mesh level): cases that share it share a mesh.
    pub fn geometry(&self) -> String {
        format!(
            "a{:+.1}_b{:+.1}_s{:+.1}_{}{}",
            self.alpha_deg,
            self.beta_deg,
            self.s_mm,
            self.mesh.name(),
            if self.section { "_2d" } else { "" }
        )
    }

    fn distance(&self, o: &Point) -> f64 {
        (self.aoa_deg - o.aoa_deg).abs()
            + (self.sideslip_deg - o.sideslip_deg).abs()
            + 10.0 * (self.speed_m_s - o.speed_m_s).abs()
            + (self.pitch_rate_deg_s - o.pitch_rate_deg_s).abs()
            + (self.yaw_rate_deg_s - o.yaw_rate_deg_s).abs()
    }
}

/// The file in a sweep's case folder that records its [`Point`].
pub const POINT_FILE: &str = "hugmb-point.json";
/// A finished case's result.
pub const RESULT_FILE: &str = "result.json";
/// A failed case's reason.
pub const FAILURE_FILE: &str = "failure.txt";

impl Manifest {
    /// Reads a manifest file.
    pub fn read(path: &Path) -> Result<Self, CfdError> {
        let text = std::fs::read_to_string(path).map_err(|e| CfdError::io(path, e))?;
        toml::from_str(&text).map_err(|e| CfdError::Manifest {
            path: path.into(),
            what: e.to_string().trim().replace('\n', " "),
        })
    }

    /// Every case with its values resolved (defaults, then the design's
    /// speed), duplicates removed, in the manifest's order (cases, then the
    /// grid).
    pub fn points(&self, design_speed: f64) -> Result<Vec<Point>, CfdError> {
        let d = &self.defaults;
        let resolve = |e: &Entry| -> Result<Point, CfdError> {
            let pick = |a: Option<f64>, b: Option<f64>, c: f64| a.or(b).unwrap_or(c);
            let p = Point {
                aoa_deg: pick(e.aoa_deg, d.aoa_deg, 0.0),
                sideslip_deg: pick(e.sideslip_deg, d.sideslip_deg, 0.0),
                alpha_deg: pick(e.alpha_deg, d.alpha_deg, 0.0),
                beta_deg: pick(e.beta_deg, d.beta_deg, 0.0),
                s_mm: pick(e.s_mm, d.s_mm, 0.0),
                speed_m_s: pick(e.speed_m_s, d.speed_m_s, design_speed),
                pitch_rate_deg_s: pick(e.pitch_rate_deg_s, d.pitch_rate_deg_s, 0.0),
                yaw_rate_deg_s: pick(e.yaw_rate_deg_s, d.yaw_rate_deg_s, 0.0),
                mesh: e.mesh.or(d.mesh).unwrap_or(MeshLevel::Coarse),
                max_iter: e.max_iter.or(d.max_iter).unwrap_or(DEFAULT_MAX_ITER),
                section: e.section.or(d.section).unwrap_or(false),
            };
            for (k, v, lim) in [
                ("aoa_deg", p.aoa_deg, 45.0),
                ("sideslip_deg", p.sideslip_deg, 45.0),
                ("alpha_deg", p.alpha_deg, 90.0),
                ("beta_deg", p.beta_deg, 90.0),
                ("s_mm", p.s_mm, 100.0),
                ("pitch_rate_deg_s", p.pitch_rate_deg_s, 90.0),
                ("yaw_rate_deg_s", p.yaw_rate_deg_s, 90.0),
            ] {
                if !(v.abs() <= lim) {
                    return Err(CfdError::invalid(k, v, &format!("-{lim} to {lim}")));
                }
            }
            if p.section {
                for (k, v) in [("alpha_deg", p.alpha_deg), ("s_mm", p.s_mm)] {
                    if v != 0.0 {
                        return Err(CfdError::invalid(
                            k,
                            v,
                            "0 for a 2D section (the bow turns by beta in its plane, no stroke)",
                        ));
                    }
                }
            }
            if !(p.speed_m_s > 0.0 && p.speed_m_s <= 20.0) {
                return Err(CfdError::invalid(
                    "speed_m_s",
                    p.speed_m_s,
                    "0 < speed <= 20 m/s",
                ));
            }
            if !(10..=100_000).contains(&p.max_iter) {
                return Err(CfdError::invalid("max_iter", p.max_iter, "10 to 100000"));
            }
            Ok(p)
        };
        let mut entries: Vec<Entry> = self.case.clone();
        if let Some(g) = &self.grid {
            let l = |v: &Vec<f64>| -> Vec<Option<f64>> {
                if v.is_empty() {
                    vec![None]
                } else {
                    v.iter().map(|x| Some(*x)).collect()
                }
            };
            let mut rates = Vec::new();
            for q in l(&g.pitch_rate_deg_s) {
                for r in l(&g.yaw_rate_deg_s) {
                    rates.push((q, r));
                }
            }
            for speed in l(&g.speed_m_s) {
                for s in l(&g.s_mm) {
                    for alpha in l(&g.alpha_deg) {
                        for beta in l(&g.beta_deg) {
                            for &(q, r) in &rates {
                                for ss in l(&g.sideslip_deg) {
                                    for aoa in l(&g.aoa_deg) {
                                        entries.push(Entry {
                                            aoa_deg: aoa,
                                            sideslip_deg: ss,
                                            alpha_deg: alpha,
                                            beta_deg: beta,
                                            s_mm: s,
                                            speed_m_s: speed,
                                            pitch_rate_deg_s: q,
                                            yaw_rate_deg_s: r,
                                            mesh: None,
                                            max_iter: None,
                                            section: None,
                                        });
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        if entries.is_empty() {
            return Err(CfdError::invalid(
                "case",
                "none",
                "at least one [[case]] or a [grid]",
            ));
        }
        let mut out: Vec<Point> = Vec::new();
        for e in &entries {
            let p = resolve(e)?;
            if !out.iter().any(|q| q.id() == p.id()) {
                out.push(p);
            }
        }
        Ok(out)
    }
}

/// What a sweep needs of the design.
#[derive(Clone, Copy, Debug)]
pub struct Setup {
    /// The hull.
    pub hull: HullParams,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu: f64,
    /// MPI ranks per case.
    pub np: u32,
    /// The free stream's turbulence of every case.
    pub freestream: crate::Freestream,
    /// The wall condition of nu_t of every case.
    pub wall: crate::WallFunction,
    /// The background lattice of every case.
    pub lattice: crate::Lattice,
}

impl Setup {
    /// The case of a point.
    pub fn spec(&self, p: &Point) -> CaseSpec {
        let att = Attitude::new(p.alpha_deg.to_radians(), p.beta_deg.to_radians());
        CaseSpec {
            body: if p.section {
                Body::section(&self.hull, att.beta)
            } else {
                Body::from_hull(&self.hull, att, p.s_mm * 1e-3)
            },
            inflow: Inflow {
                speed: p.speed_m_s,
                aoa: p.aoa_deg.to_radians(),
                sideslip: p.sideslip_deg.to_radians(),
                pitch_rate: p.pitch_rate_deg_s.to_radians(),
                yaw_rate: p.yaw_rate_deg_s.to_radians(),
            },
            rho: self.rho,
            nu: self.nu,
            mesh: p.mesh,
            max_iter: p.max_iter,
            np: self.np,
            freestream: self.freestream,
            wall: self.wall,
            lattice: self.lattice,
        }
    }
}

/// The state of one case folder.
#[derive(Clone, Debug, PartialEq)]
pub enum CaseState {
    /// Not written yet, or written and not finished.
    Pending,
    /// Finished.
    Done(Box<CaseResult>),
    /// Failed before (the reason).
    Failed(String),
}

/// Reads a case folder's state.
pub fn state(case: &Path) -> CaseState {
    if let Ok(text) = std::fs::read_to_string(case.join(RESULT_FILE))
        && let Ok(r) = serde_json::from_str::<CaseResult>(&text)
    {
        return CaseState::Done(Box::new(r));
    }
    match std::fs::read_to_string(case.join(FAILURE_FILE)) {
        Ok(why) => CaseState::Failed(why.trim().to_string()),
        Err(_) => CaseState::Pending,
    }
}

/// Writes `text` to `path` atomically (a temporary file, then a rename).
pub fn write_atomic(path: &Path, text: &str) -> Result<(), CfdError> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| CfdError::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| CfdError::io(path, e))
}

/// Writes `value` to `path` as pretty JSON, atomically.
pub fn write_json_atomic<T: serde::Serialize>(path: &Path, value: &T) -> Result<(), CfdError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| CfdError::Parse {
        path: path.to_path_buf(),
        what: e.to_string(),
    })?;
    write_atomic(path, &(text + "\n"))
}

/// Writes a case's result where a sweep and `collect` find it.
pub fn record_result(case: &Path, r: &CaseResult) -> Result<(), CfdError> {
    write_json_atomic(&case.join(RESULT_FILE), r)?;
    let _ = std::fs::remove_file(case.join(FAILURE_FILE));
    Ok(())
}

/// The latest written iteration folder of a case (> 0), if any.
pub fn latest_time(case: &Path) -> Option<(f64, PathBuf)> {
    std::fs::read_dir(case)
        .ok()?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let t: f64 = e.file_name().to_str()?.parse().ok()?;
            (t > 0.0 && e.path().join("U").exists()).then(|| (t, e.path()))
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
}

/// Copies a folder's tree into `to` (created).
pub(crate) fn copy_dir(from: &Path, to: &Path) -> Result<(), CfdError> {
    std::fs::create_dir_all(to).map_err(|e| CfdError::io(to, e))?;
    for e in std::fs::read_dir(from).map_err(|e| CfdError::io(from, e))? {
        let e = e.map_err(|e| CfdError::io(from, e))?;
        let (src, dst) = (e.path(), to.join(e.file_name()));
        if src.is_dir() {
            copy_dir(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst).map_err(|er| CfdError::io(&src, er))?;
        }
    }
    Ok(())
}

/// Starts `case` from the converged fields of `source` (same mesh): each
/// field's internal values are kept, its boundary conditions are the new
/// case's own (its far-field velocity and turbulence). Between two
/// non-rotating cases the velocity is moved by the change of the free
/// stream, U + (U_inf,new - U_inf,old) (session 10): the neighbour's
/// disturbance of the flow is kept and the far field is the new case's at
/// once, where before the whole domain's flow had to turn to the new
/// inflow direction (warm starts took as many iterations as cold ones).
pub fn warm_start(case: &Path, source: &Path, spec: &CaseSpec) -> Result<bool, CfdError> {
    let Some((_, src)) = latest_time(source) else {
        return Ok(false);
    };
    let shift = match run::case_info(source) {
        Ok(old) if !old.inflow.is_rotating() && !spec.inflow.is_rotating() => {
            let (a, b) = (spec.inflow.water_velocity(), old.inflow.water_velocity());
            Some([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
        }
        _ => None,
    };
    let walls = spec.body.parts.join("|");
    for (name, fresh) in spec.field_files(&walls)? {
        // The velocity relative to the body: `Urel` in a rotating-frame
        // case (whose `U` is the absolute velocity), `U` otherwise; either
        // starts either kind of case.
        let from = match name {
            "U" | "Urel" if src.join("Urel").exists() => src.join("Urel"),
            "U" | "Urel" => src.join("U"),
            _ => src.join(name),
        };
        let Ok(old) = std::fs::read_to_string(&from) else {
            return Ok(false);
        };
        let (Some(i), Some(j)) = (old.find("boundaryField"), fresh.find("boundaryField")) else {
            return Ok(false);
        };
        let head = match name {
            "Urel" => old[..i].replace("object U;", "object Urel;"),
            "U" => {
                let h = old[..i].replace("object Urel;", "object U;");
                match shift {
                    Some(d) if d.iter().any(|x| *x != 0.0) => match shift_internal(&h, d) {
                        Some(moved) => moved,
                        None => return Ok(false),
                    },
                    _ => h,
                }
            }
            _ => old[..i].to_string(),
        };
        let text = format!("{head}{}", &fresh[j..]);
        let to = case.join("0").join(name);
        std::fs::write(&to, text).map_err(|e| CfdError::io(&to, e))?;
    }
    debug_assert_eq!(FIELDS.len(), 5);
    Ok(true)
}

/// The head of a written vector field (up to `boundaryField`) with every
/// internal value moved by `d`: `internalField uniform (..)` or
/// `nonuniform List<vector> N ( (..) ... )`; None when it is neither.
pub fn shift_internal(head: &str, d: [f64; 3]) -> Option<String> {
    let at = head.find("internalField")?;
    let (before, rest) = head.split_at(at);
    let rest = &rest["internalField".len()..];
    let vec_of = |t: &str| -> Option<[f64; 3]> {
        let v: Vec<f64> = t
            .trim()
            .trim_start_matches('(')
            .trim_end_matches(')')
            .split_whitespace()
            .map(|x| x.parse().ok())
            .collect::<Option<_>>()?;
        (v.len() == 3).then(|| [v[0] + d[0], v[1] + d[1], v[2] + d[2]])
    };
    let fmt = |v: [f64; 3]| format!("({} {} {})", v[0], v[1], v[2]);
    let t = rest.trim_start();
    if let Some(u) = t.strip_prefix("uniform") {
        let close = u.find(')')?;
        let v = vec_of(&u[..=close])?;
        return Some(format!(
            "{before}internalField   uniform {}{}",
            fmt(v),
            &u[close + 1..]
        ));
    }
    let list = t
        .strip_prefix("nonuniform")?
        .trim_start()
        .strip_prefix("List<vector>")?;
    let open = list.find('(')?;
    let count: usize = list[..open].trim().parse().ok()?;
    let body = &list[open + 1..];
    let mut out = String::with_capacity(head.len() + 64);
    out.push_str(before);
    out.push_str(&format!(
        "internalField   nonuniform List<vector> \n{count}\n(\n"
    ));
    let mut rest = body;
    for _ in 0..count {
        let a = rest.find('(')?;
        let b = rest[a..].find(')')? + a;
        out.push_str(&fmt(vec_of(&rest[a..=b])?));
        out.push('\n');
        rest = &rest[b + 1..];
    }
    // The list's closing parenthesis and whatever follows it.
    let close = rest.find(')')?;
    out.push_str(&rest[close..]);
    Some(out)
}

/// What a sweep reports as it goes.
#[derive(Clone, Debug)]
pub enum Event {
    /// A case begins.
    Started {
        /// Its id.
        id: String,
    },
    /// A case is done (or was already).
    Finished {
        /// Its id.
        id: String,
        /// Whether it was computed now (false: found finished).
        computed: bool,
        /// Its wall time, s.
        wall_s: f64,
    },
    /// A case failed.
    Failed {
        /// Its id.
        id: String,
        /// Why.
        why: String,
    },
}

/// How a sweep ran.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Summary {
    /// Cases in the manifest.
    pub cases: usize,
    /// Finished before this sweep.
    pub already_done: usize,
    /// Computed now.
    pub computed: usize,
    /// Of those, finished before under a looser convergence test and
    /// continued (or recomputed) under the one asked for.
    pub tightened: usize,
    /// Failed (now or before).
    pub failed: usize,
    /// The failed cases' ids and reasons.
    pub failures: Vec<(String, String)>,
}

/// Options of a sweep.
#[derive(Clone, Debug)]
pub struct SweepOptions {
    /// Groups at once.
    pub jobs: usize,
    /// The runner's options.
    pub run: RunOptions,
    /// Retry cases that failed before.
    pub retry_failed: bool,
}

/// The folder of a point's case.
pub fn case_dir(out: &Path, p: &Point) -> PathBuf {
    out.join("cases").join(p.id())
}

/// Runs (or resumes) a sweep into `out`.
pub fn run_sweep(
    out: &Path,
    points: &[Point],
    setup: &Setup,
    opts: &SweepOptions,
    progress: &(dyn Fn(Event) + Sync),
) -> Result<Summary, CfdError> {
    run::installation()?;
    std::fs::create_dir_all(out.join("cases")).map_err(|e| CfdError::io(out, e))?;
    // Groups by geometry, in order of first appearance; within a group by
    // speed, sideslip, |AOA| so each warm start is from a near neighbour.
    let mut groups: Vec<(String, Vec<Point>)> = Vec::new();
    for p in points {
        match groups.iter_mut().find(|g| g.0 == p.geometry()) {
            Some(g) => g.1.push(*p),
            None => groups.push((p.geometry(), vec![*p])),
        }
    }
    for g in &mut groups {
        g.1.sort_by(|a, b| {
            (
                a.speed_m_s,
                a.sideslip_deg.abs(),
                a.aoa_deg.abs(),
                a.aoa_deg,
            )
                .partial_cmp(&(
                    b.speed_m_s,
                    b.sideslip_deg.abs(),
                    b.aoa_deg.abs(),
                    b.aoa_deg,
                ))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
    }
    let summary = Mutex::new(Summary {
        cases: points.len(),
        ..Summary::default()
    });
    let queue = Mutex::new(groups.into_iter());
    let worker = || {
        loop {
            let next = queue.lock().map(|mut q| q.next()).ok().flatten();
            let Some((_, group)) = next else { break };
            run_group(out, &group, setup, opts, progress, &summary);
        }
    };
    std::thread::scope(|s| {
        for _ in 0..opts.jobs.max(1) {
            s.spawn(worker);
        }
    });
    Ok(summary.into_inner().unwrap_or_default())
}

fn run_group(
    out: &Path,
    group: &[Point],
    setup: &Setup,
    opts: &SweepOptions,
    progress: &(dyn Fn(Event) + Sync),
    summary: &Mutex<Summary>,
) {
    let mut finished: Vec<(Point, PathBuf)> = Vec::new();
    let mut mesh_source: Option<PathBuf> = None;
    let tally = |f: &dyn Fn(&mut Summary)| {
        if let Ok(mut s) = summary.lock() {
            f(&mut s);
        }
    };
    for p in group {
        let dir = case_dir(out, p);
        let id = p.id();
        let mut before: Option<Box<CaseResult>> = None;
        match state(&dir) {
            // Judged by a looser test than asked: continued from its latest
            // fields (or, without them, computed again) under the new one.
            CaseState::Done(r) if !r.meets(&opts.run.criterion()) => {
                before = Some(r);
            }
            CaseState::Done(_) => {
                tally(&|s| s.already_done += 1);
                progress(Event::Finished {
                    id: id.clone(),
                    computed: false,
                    wall_s: 0.0,
                });
                if run::has_mesh(&dir) {
                    mesh_source.get_or_insert(dir.clone());
                }
                finished.push((*p, dir));
                continue;
            }
            CaseState::Failed(why) if !opts.retry_failed => {
                tally(&|s| {
                    s.failed += 1;
                    s.failures.push((id.clone(), why.clone()));
                });
                progress(Event::Failed {
                    id: id.clone(),
                    why,
                });
                continue;
            }
            _ => {}
        }
        progress(Event::Started { id: id.clone() });
        let result = (|| -> Result<CaseResult, CfdError> {
            let spec = setup.spec(p);
            let fresh = !dir.join(crate::case::INFO_FILE).exists() || latest_time(&dir).is_none();
            if fresh {
                spec.write(&dir)?;
                let point = serde_json::to_string_pretty(p).unwrap_or_default();
                write_atomic(&dir.join(POINT_FILE), &point)?;
            }
            if !run::has_mesh(&dir)
                && let Some(src) = &mesh_source
            {
                copy_dir(
                    &src.join("constant/polyMesh"),
                    &dir.join("constant/polyMesh"),
                )?;
                std::fs::copy(src.join("log.checkMesh"), dir.join("log.checkMesh"))
                    .map_err(|e| CfdError::io(src.join("log.checkMesh"), e))?;
            }
            let mut warm = false;
            if fresh
                && let Some((_, src)) = finished
                    .iter()
                    .min_by(|a, b| a.0.distance(p).total_cmp(&b.0.distance(p)))
            {
                warm = warm_start(&dir, src, &spec)?;
            }
            let mut r = run::run_case(&dir, &opts.run, warm)?;
            if let Some(b) = before.as_ref().filter(|_| !fresh) {
                // A continued run: its wall time is the whole case's.
                r.wall_s += b.wall_s;
                r.warm_start = b.warm_start;
            }
            Ok(r)
        })();
        match result {
            Ok(r) => {
                if before.is_some() {
                    tally(&|s| s.tightened += 1);
                }
                if let Err(e) = record_result(&dir, &r) {
                    let why = e.to_string();
                    tally(&|s| {
                        s.failed += 1;
                        s.failures.push((id.clone(), why.clone()));
                    });
                    progress(Event::Failed { id, why });
                    continue;
                }
                tally(&|s| s.computed += 1);
                progress(Event::Finished {
                    id,
                    computed: true,
                    wall_s: r.wall_s,
                });
                mesh_source.get_or_insert(dir.clone());
                finished.push((*p, dir));
            }
            Err(e) => {
                let why = e.to_string();
                let _ = write_atomic(&dir.join(FAILURE_FILE), &why);
                tally(&|s| {
                    s.failed += 1;
                    s.failures.push((id.clone(), why.clone()));
                });
                progress(Event::Failed { id, why });
            }
        }
    }
}

/// One row of a collected table.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CollectedRow {
    /// Angle of attack, deg.
    pub aoa_deg: f64,
    /// Bow alpha, deg.
    pub alpha_deg: f64,
    /// Bow beta, deg.
    pub beta_deg: f64,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Force X, N (body axes).
    pub X_N: f64,
    /// Force Y, N.
    pub Y_N: f64,
    /// Force Z, N.
    pub Z_N: f64,
    /// Moment K about mid-length, N m.
    pub K_Nm: f64,
    /// Moment M, N m.
    pub M_Nm: f64,
    /// Moment N, N m.
    pub N_Nm: f64,
    /// Sideslip, deg.
    pub sideslip_deg: f64,
    /// Stroke, mm.
    pub s_mm: f64,
    /// Drag, N.
    pub drag_N: f64,
    /// Whether the forces converged.
    pub converged: bool,
    /// Iterations.
    pub iterations: u64,
    /// Cells.
    pub cells: u64,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// Mean y+.
    pub yplus_mean: f64,
    /// The body's pitch rate q, deg/s (a rotating-arm case).
    pub pitch_rate_deg_s: f64,
    /// The body's yaw rate r, deg/s (a rotating-arm case).
    pub yaw_rate_deg_s: f64,
    /// A 2D section's row (loads per metre of span): the column exists only
    /// in a table of sections, which the 3D hull's readers refuse.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub section: bool,
}

/// The finished cases of a sweep folder as table rows (sorted), and the ids
/// of the folders that are not finished.
pub fn collect(out: &Path) -> Result<(Vec<CollectedRow>, Vec<String>), CfdError> {
    let cases = out.join("cases");
    let mut rows = Vec::new();
    let mut missing = Vec::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&cases)
        .map_err(|e| CfdError::io(&cases, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    for d in dirs {
        let name = d
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_string();
        let (CaseState::Done(r), Ok(pt)) = (state(&d), std::fs::read_to_string(d.join(POINT_FILE)))
        else {
            missing.push(name);
            continue;
        };
        let p: Point = serde_json::from_str(&pt).map_err(|e| CfdError::Parse {
            path: d.join(POINT_FILE),
            what: e.to_string(),
        })?;
        rows.push(CollectedRow {
            aoa_deg: p.aoa_deg,
            alpha_deg: p.alpha_deg,
            beta_deg: p.beta_deg,
            speed_m_s: p.speed_m_s,
            X_N: r.Fx_N,
            Y_N: r.Fy_N,
            Z_N: r.Fz_N,
            K_Nm: r.Mx_Nm,
            M_Nm: r.My_Nm,
            N_Nm: r.Mz_Nm,
            sideslip_deg: p.sideslip_deg,
            s_mm: p.s_mm,
            drag_N: r.drag_N,
            converged: r.converged,
            iterations: r.iterations,
            cells: r.cells,
            mesh: p.mesh,
            yplus_mean: r.yplus_mean,
            pitch_rate_deg_s: p.pitch_rate_deg_s,
            yaw_rate_deg_s: p.yaw_rate_deg_s,
            section: p.section,
        });
    }
    if rows.iter().any(|r| r.section) && rows.iter().any(|r| !r.section) {
        return Err(CfdError::invalid(
            "section",
            "both",
            "one kind of case a table: 2D sections (per metre of span) and 3D cases in separate sweep folders",
        ));
    }
    sort_rows(&mut rows);
    Ok((rows, missing))
}

/// The finished cases of several sweep folders as one table (a point found
/// in two folders counts once, from the first), sorted as [`collect`]
/// sorts, and the unfinished case folders of all of them.
pub fn collect_all(dirs: &[PathBuf]) -> Result<(Vec<CollectedRow>, Vec<String>), CfdError> {
    let mut rows: Vec<CollectedRow> = Vec::new();
    let mut missing = Vec::new();
    for d in dirs {
        let (r, m) = collect(d)?;
        for row in r {
            let same = |o: &CollectedRow| {
                (
                    o.aoa_deg,
                    o.sideslip_deg,
                    o.alpha_deg,
                    o.beta_deg,
                    o.s_mm,
                    o.speed_m_s,
                    o.pitch_rate_deg_s,
                    o.yaw_rate_deg_s,
                    o.mesh,
                ) == (
                    row.aoa_deg,
                    row.sideslip_deg,
                    row.alpha_deg,
                    row.beta_deg,
                    row.s_mm,
                    row.speed_m_s,
                    row.pitch_rate_deg_s,
                    row.yaw_rate_deg_s,
                    row.mesh,
                )
            };
            if !rows.iter().any(same) {
                rows.push(row);
            }
        }
        missing.extend(m.into_iter().map(|n| format!("{}/{n}", d.display())));
    }
    sort_rows(&mut rows);
    Ok((rows, missing))
}

fn sort_rows(rows: &mut [CollectedRow]) {
    rows.sort_by(|a, b| {
        (
            a.speed_m_s,
            a.sideslip_deg,
            a.pitch_rate_deg_s,
            a.yaw_rate_deg_s,
            a.s_mm,
            a.alpha_deg,
            a.beta_deg,
            a.aoa_deg,
        )
            .partial_cmp(&(
                b.speed_m_s,
                b.sideslip_deg,
                b.pitch_rate_deg_s,
                b.yaw_rate_deg_s,
                b.s_mm,
                b.alpha_deg,
                b.beta_deg,
                b.aoa_deg,
            ))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
}

/// The rows made mirror-symmetric: the hull is symmetric about its x-z
/// plane, so a row and its mirror (beta, sideslip and yaw rate of the
/// other sign, all else equal) must have equal X, Z, M and opposite Y, K, N; a row that
/// is its own mirror has Y = K = N = 0. Each pair is replaced by the mean of
/// the two readings, so what a mesh's asymmetry adds (at beta = 0 on the
/// coarse mesh, 0.08 N of side force and 0.04 N m of yaw moment) does not
/// become a load; a row without its mirror is kept as computed. Returns the
/// largest asymmetry removed, (force N, moment N m).
pub fn symmetrize(rows: &mut [CollectedRow]) -> (f64, f64) {
    let orig = rows.to_vec();
    let (mut df, mut dm) = (0.0f64, 0.0f64);
    for r in rows.iter_mut() {
        let Some(m) = orig.iter().find(|o| is_mirror(o, r)) else {
            continue;
        };
        let sym = |a: f64, b: f64| 0.5 * (a + b);
        let anti = |a: f64, b: f64| 0.5 * (a - b);
        df = df
            .max((r.Y_N + m.Y_N).abs() / 2.0)
            .max((r.X_N - m.X_N).abs() / 2.0);
        dm = dm
            .max((r.N_Nm + m.N_Nm).abs() / 2.0)
            .max((r.K_Nm + m.K_Nm).abs() / 2.0);
        let (x, y, z, k, mm, n) = (
            sym(r.X_N, m.X_N),
            anti(r.Y_N, m.Y_N),
            sym(r.Z_N, m.Z_N),
            anti(r.K_Nm, m.K_Nm),
            sym(r.M_Nm, m.M_Nm),
            anti(r.N_Nm, m.N_Nm),
        );
        r.X_N = x;
        r.Y_N = y;
        r.Z_N = z;
        r.K_Nm = k;
        r.M_Nm = mm;
        r.N_Nm = n;
        r.drag_N = sym(r.drag_N, m.drag_N);
    }
    (df, dm)
}

/// The mirror image of each row that has none: the hull is symmetric about
/// its x-z plane, so the flow about the bow at (alpha, -beta), sideslip
/// -b and yaw rate -r is the mirror of the computed one, with equal X, Z, M
/// and drag and opposite Y, K, N. It completes a grid that a table needs
/// whole. A mirrored row carries its original's share of the mesh's own
/// asymmetry, which only a computed partner lets `symmetrize` remove: the
/// committed table computes its beta = +30 deg rows (outside the safe drive
/// box, but a pose the linkage assembles; designs/cfd/beta30-mirror-sweep.toml)
/// rather than mirroring the -30 deg ones, which moved the -30 deg turn by
/// 8 % (docs/VALIDATION.md, session 12). Returns how many were added.
pub fn mirror_missing(rows: &mut Vec<CollectedRow>) -> usize {
    let mut added: Vec<CollectedRow> = Vec::new();
    for r in rows.iter() {
        let m = mirrored(r);
        if !is_mirror(r, r) && !rows.iter().chain(&added).any(|o| is_mirror(o, r)) {
            added.push(m);
        }
    }
    let n = added.len();
    rows.extend(added);
    sort_rows(rows);
    n
}

/// The row's mirror image about the hull's x-z plane: beta, sideslip and
/// yaw rate of the other sign, Y, K, N opposite, the rest equal.
fn mirrored(r: &CollectedRow) -> CollectedRow {
    CollectedRow {
        beta_deg: -r.beta_deg,
        sideslip_deg: -r.sideslip_deg,
        yaw_rate_deg_s: -r.yaw_rate_deg_s,
        Y_N: -r.Y_N,
        K_Nm: -r.K_Nm,
        N_Nm: -r.N_Nm,
        ..r.clone()
    }
}

/// Whether `o` is computed at the mirror pose of `r` (the same case with
/// beta, sideslip and yaw rate of the other sign); a row at its own mirror
/// pose (all three zero) is its own mirror.
fn is_mirror(o: &CollectedRow, r: &CollectedRow) -> bool {
    o.aoa_deg == r.aoa_deg
        && o.alpha_deg == r.alpha_deg
        && o.beta_deg == -r.beta_deg
        && o.sideslip_deg == -r.sideslip_deg
        && o.yaw_rate_deg_s == -r.yaw_rate_deg_s
        && o.pitch_rate_deg_s == r.pitch_rate_deg_s
        && o.s_mm == r.s_mm
        && o.speed_m_s == r.speed_m_s
        && o.mesh == r.mesh
}

/// The rows as CSV text.
pub fn rows_to_csv(rows: &[CollectedRow]) -> Result<String, CfdError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(|e| CfdError::Parse {
            path: "table".into(),
            what: e.to_string(),
        })?;
    }
    let bytes = w.into_inner().map_err(|e| CfdError::Parse {
        path: "table".into(),
        what: e.to_string(),
    })?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// Writes a Slurm job array for the sweep into `out`: every case folder
/// (not meshed: each task meshes its own case, since array tasks do not
/// share a mesh), `cases.txt`, `job.sh` (one case a task, `np` MPI ranks
/// inside, `hugmb cfd run` as the runner) and `collect.sh`.
pub fn write_slurm(out: &Path, points: &[Point], setup: &Setup) -> Result<Vec<PathBuf>, CfdError> {
    let mut ids = String::new();
    for p in points {
        let dir = case_dir(out, p);
        setup.spec(p).write(&dir)?;
        let point = serde_json::to_string_pretty(p).unwrap_or_default();
        write_atomic(&dir.join(POINT_FILE), &point)?;
        ids.push_str(&p.id());
        ids.push('\n');
    }
    let n = points.len();
    let np = setup.np.max(1);
    let job = format!(
        "#!/bin/bash\n\
         # hugmb CFD sweep: one case per array task, {np} MPI rank(s) each.\n\
         # Submit: sbatch job.sh; then: sbatch --dependency=afterany:<jobid> collect.sh\n\
         #SBATCH --job-name=hugmb-cfd\n\
         #SBATCH --array=0-{last}\n\
         #SBATCH --ntasks={np}\n\
         #SBATCH --time=04:00:00\n\
         #SBATCH --output=slurm-%A_%a.out\n\
         set -euo pipefail\n\
         cd \"${{SLURM_SUBMIT_DIR:-$(dirname \"$0\")}}\"\n\
         id=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" cases.txt)\n\
         # A finished case is not recomputed; an interrupted one resumes.\n\
         test -s \"cases/$id/result.json\" && exit 0\n\
         hugmb cfd run \"cases/$id\" --np \"${{SLURM_NTASKS:-{np}}}\" --json > \"cases/$id/run.json\"\n",
        last = n.saturating_sub(1)
    );
    let collect = "#!/bin/bash\n#SBATCH --job-name=hugmb-cfd-collect\n#SBATCH --ntasks=1\nset -euo pipefail\n\
                   cd \"${SLURM_SUBMIT_DIR:-$(dirname \"$0\")}\"\nhugmb cfd collect . --out table.csv\n";
    let files = [
        ("cases.txt", ids),
        ("job.sh", job),
        ("collect.sh", collect.to_string()),
    ];
    let mut written = Vec::new();
    for (name, text) in files {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| CfdError::io(&p, e))?;
        written.push(p);
    }
    Ok(written)
}
