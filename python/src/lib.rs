//! `hugmb._hugmb`: the native half of hugmb's Python package (PyO3, abi3).
//!
//! A thin layer over `hugmb-studies`: it takes flat float64 numpy arrays and
//! plain values, calls the same functions as the CLI, and returns dicts
//! whose keys are the CLI's JSON keys, with numpy arrays where the CLI has
//! one value per pose or per sample. Broadcasting, shapes and docstrings
//! live in the pure-Python half (`python/hugmb/__init__.py`). Every error is
//! a `hugmb.HugmbError` (a `ValueError`) with the CLI's message.
//!
//! Batches run on all cores (rayon) with the GIL released.

use clap::ValueEnum;
use hugmb_design::Design;
use hugmb_studies::choice::{ControllerArg, ObserverArg, ProfileArg, ReferenceArg, SensorArg};
use hugmb_studies::pose::{IkRow, Poser};
use hugmb_studies::vehicle::{VehicleDesign, default_cfd_rows, setup};
use hugmb_vehicle::manoeuvre::{DepthHoldSpec, GlideSpec, SpiralSpec, TurnSpec};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use serde::Serialize;

pyo3::create_exception!(
    _hugmb,
    HugmbError,
    PyValueError,
    "An input hugmb refuses, or a computation that failed; the message is the CLI's."
);

fn err(e: impl std::fmt::Display) -> PyErr {
    HugmbError::new_err(e.to_string())
}

/// A choice by its command-line name (`rbf-smc`, `uniform-velocity`).
fn choice<T: ValueEnum>(what: &str, name: &str) -> PyResult<T> {
    T::from_str(name, false).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value().map(|p| p.get_name().to_string()))
            .collect();
        err(format!(
            "{what} = {name:?} is not allowed: one of {}",
            names.join(", ")
        ))
    })
}

/// JSON-like data as Python objects (dicts, lists, floats).
fn to_py<'py>(py: Python<'py>, v: &impl Serialize) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, v).map_err(err)
}

/// Records (a struct per sample) as a dict of columns: numbers become float
/// arrays, fixed-size number lists (n, k) arrays, booleans bool arrays,
/// anything else a list.
fn columns<'py, T: Serialize>(py: Python<'py>, records: &[T]) -> PyResult<Bound<'py, PyDict>> {
    let rows: Vec<serde_json::Value> = records
        .iter()
        .map(serde_json::to_value)
        .collect::<Result<_, _>>()
        .map_err(err)?;
    let out = PyDict::new(py);
    let Some(serde_json::Value::Object(first)) = rows.first() else {
        return Ok(out);
    };
    for (key, v0) in first {
        let col = |f: &dyn Fn(&serde_json::Value) -> Option<serde_json::Value>| {
            rows.iter()
                .map(|r| f(&r[key]).unwrap_or(serde_json::Value::Null))
                .collect::<Vec<_>>()
        };
        match v0 {
            serde_json::Value::Number(_) => {
                let xs: Vec<f64> = rows
                    .iter()
                    .map(|r| r[key].as_f64().unwrap_or(f64::NAN))
                    .collect();
                out.set_item(key, PyArray1::from_vec(py, xs))?;
            }
            serde_json::Value::Bool(_) => {
                let xs: Vec<bool> = rows
                    .iter()
                    .map(|r| r[key].as_bool().unwrap_or(false))
                    .collect();
                out.set_item(key, PyArray1::from_vec(py, xs))?;
            }
            serde_json::Value::Array(a) if a.iter().all(|x| x.is_number()) => {
                let k = a.len();
                let xs: Vec<f64> = rows
                    .iter()
                    .flat_map(|r| (0..k).map(move |i| r[key][i].as_f64().unwrap_or(f64::NAN)))
                    .collect();
                let arr = PyArray1::from_vec(py, xs);
                out.set_item(key, arr.call_method1("reshape", (rows.len(), k))?)?;
            }
            _ => {
                let vals = col(&|v| Some(v.clone()));
                out.set_item(key, to_py(py, &vals)?)?;
            }
        }
    }
    Ok(out)
}

/// A result as a dict whose `samples` are columns ([`columns`]), not a
/// list of dicts made first and thrown away.
fn with_columns<'py, T: Serialize, S: Serialize>(
    py: Python<'py>,
    result: &T,
    samples: &[S],
) -> PyResult<Bound<'py, PyDict>> {
    let mut v = serde_json::to_value(result).map_err(err)?;
    if let Some(m) = v.as_object_mut() {
        m.remove("samples");
    }
    let d = to_py(py, &v)?.cast_into::<PyDict>()?;
    d.set_item("samples", columns(py, samples)?)?;
    Ok(d)
}

/// A flat array's values.
fn slice<'a>(a: &'a PyReadonlyArray1<'_, f64>, name: &str) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| err(format!("{name}: a contiguous float64 array is needed")))
}

/// Poses per parallel task.
const CHUNK: usize = 4096;

/// Runs `f` over `n` poses on all cores, the GIL released, into one
/// row-major table of K values a pose and a (flag, ok) pair a pose. A pose
/// that fails is NaN with ok = false, or (`raise`) the lowest failing
/// index's error.
#[allow(clippy::type_complexity)]
fn batch<'py, const K: usize>(
    py: Python<'py>,
    n: usize,
    raise: bool,
    f: impl Fn(usize) -> hugmb_studies::Result<([f64; K], bool)> + Sync,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    batch_chunks::<K>(py, n, raise, |range, out| {
        for i in range {
            if out.put(i, f(i)).is_break() {
                return;
            }
        }
    })
}

/// Where [`batch_chunks`]'s `f` puts each pose's result: one chunk's rows
/// and flags, and the lowest failing index's error when asked to raise.
struct Put<'a, const K: usize> {
    start: usize,
    rows: &'a mut [f64],
    flags: &'a mut [bool],
    raise: bool,
    first: &'a std::sync::Mutex<Option<(usize, String)>>,
}

impl<const K: usize> Put<'_, K> {
    /// Pose `i`'s values and in-box flag, or its error (NaN values).
    /// Breaks once a pose has failed in a batch that raises: the chunk's
    /// later poses cannot be the lowest failing index, and their errors
    /// (whose messages scan the stroke) need not be built.
    #[inline]
    fn put(
        &mut self,
        i: usize,
        r: hugmb_studies::Result<([f64; K], bool)>,
    ) -> std::ops::ControlFlow<()> {
        let k = i - self.start;
        match r {
            Ok((v, inside)) => {
                self.rows[k * K..(k + 1) * K].copy_from_slice(&v);
                self.flags[2 * k] = inside;
                self.flags[2 * k + 1] = true;
                std::ops::ControlFlow::Continue(())
            }
            Err(e) => {
                self.rows[k * K..(k + 1) * K].fill(f64::NAN);
                if self.raise {
                    let mut g = self.first.lock().unwrap_or_else(|p| p.into_inner());
                    if g.as_ref().is_none_or(|(j, _)| i < *j) {
                        *g = Some((i, e.to_string()));
                    }
                    return std::ops::ControlFlow::Break(());
                }
                std::ops::ControlFlow::Continue(())
            }
        }
    }
}

/// [`batch`] with `f` handed a whole chunk of poses at a time (a range of
/// indices, and where to put each pose's result: every one, unless `put`
/// says to stop), for the batches that work on several poses at once.
/// Returns the (n, K) values and the (n, 2) flags as numpy arrays.
///
/// The arrays are numpy's own (`zeros`), filled in place with the GIL
/// released: numpy's allocator asks the kernel for huge pages for a large
/// array (madvise), where a Rust `Vec` of the same 40 MB, handed over
/// afterwards, was faulted in 4 KB pages, about 9 900 page faults a
/// 10^6-pose `ik` (session 14; docs/PERFORMANCE.md). Zeros, not NaN: the
/// zeroed pages are first touched by the parallel writers, not by one
/// thread filling them here; every pose is written, a failed one with NaN.
fn batch_chunks<'py, const K: usize>(
    py: Python<'py>,
    n: usize,
    raise: bool,
    f: impl Fn(std::ops::Range<usize>, &mut Put<'_, K>) + Sync,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let rows = PyArray2::<f64>::zeros(py, [n, K], false);
    let flags = PyArray2::<bool>::zeros(py, [n, 2], false);
    let first = {
        let (mut rw, mut fw) = (rows.readwrite(), flags.readwrite());
        let (rs, fs) = (
            rw.as_slice_mut().map_err(|e| err(e.to_string()))?,
            fw.as_slice_mut().map_err(|e| err(e.to_string()))?,
        );
        py.detach(|| {
            let first = std::sync::Mutex::new(None::<(usize, String)>);
            rs.par_chunks_mut(K * CHUNK)
                .zip(fs.par_chunks_mut(2 * CHUNK))
                .enumerate()
                .for_each(|(c, (rows, flags))| {
                    let start = c * CHUNK;
                    let len = flags.len() / 2;
                    let mut put = Put {
                        start,
                        rows,
                        flags,
                        raise,
                        first: &first,
                    };
                    f(start..start + len, &mut put);
                });
            first.into_inner().unwrap_or_else(|p| p.into_inner())
        })
    };
    match first {
        Some((i, e)) if n > 1 => Err(err(format!("pose {i}: {e}"))),
        Some((_, e)) => Err(err(e)),
        None => Ok((rows.into_any(), flags.into_any())),
    }
}

/// An IK row's columns as `ik` returns them (theta1, theta2, other
/// theta1, other theta2, s mm) and its in-box flag.
fn ik_values(r: IkRow) -> ([f64; 5], bool) {
    (
        [
            r.theta1_deg,
            r.theta2_deg,
            r.other_theta1_deg,
            r.other_theta2_deg,
            r.s_mm,
        ],
        r.in_safe_range,
    )
}

fn raise_of(errors: &str) -> PyResult<bool> {
    match errors {
        "raise" => Ok(true),
        "nan" => Ok(false),
        other => Err(err(format!(
            "errors = {other:?} is not allowed: \"raise\" or \"nan\""
        ))),
    }
}

/// A design: the embedded prototype, or a design file.
#[pyclass(module = "hugmb._hugmb", frozen)]
struct NativeDesign {
    design: Design,
    poser: Poser,
}

impl NativeDesign {
    fn vehicle_rows(&self, hydro: &str) -> PyResult<Option<Vec<hugmb_hydro::table::Row>>> {
        match hydro {
            "model" => Ok(None),
            "cfd" => default_cfd_rows(&self.design).map_err(err)?.map(Some).ok_or_else(|| {
                err("hydro = \"cfd\" is not allowed: the committed CFD table is the default hull's; use hydro=\"model\" for this hull")
            }),
            other => Err(err(format!(
                "hydro = {other:?} is not allowed: \"cfd\" or \"model\""
            ))),
        }
    }

    /// Runs a manoeuvre on the vehicle of this design with the loads
    /// `hydro` names (the GIL released), and returns its result as a dict
    /// with the samples as arrays.
    fn fly<'py, R: Serialize + Send>(
        &self,
        py: Python<'py>,
        hydro: &str,
        run: impl FnOnce(
            &hugmb_vehicle::Vehicle,
            &hugmb_vehicle::BowEnvelope,
            hugmb_vehicle::manoeuvre::Autopilot,
        ) -> Result<R, hugmb_vehicle::VehicleError>
        + Send,
        samples: impl FnOnce(&R) -> &[hugmb_vehicle::Sample],
    ) -> PyResult<Bound<'py, PyDict>> {
        let rows = self.vehicle_rows(hydro)?;
        let r = py
            .detach(|| {
                let vd = VehicleDesign {
                    design: &self.design,
                    table: rows.as_deref(),
                };
                let (v, env, ap) = setup(&vd)?;
                Ok::<_, hugmb_studies::Error>(run(&v, &env, ap)?)
            })
            .map_err(err)?;
        self.vehicle_result(py, hydro, &r, samples(&r))
    }

    fn vehicle_result<'py>(
        &self,
        py: Python<'py>,
        hydro: &str,
        result: &impl Serialize,
        samples: &[hugmb_vehicle::Sample],
    ) -> PyResult<Bound<'py, PyDict>> {
        let d = with_columns(py, result, samples)?;
        d.set_item("hydro", hydro)?;
        if hydro == "cfd" {
            d.set_item(
                "hydro_table",
                hugmb_studies::vehicle::DEFAULT_CFD_TABLE_SOURCE,
            )?;
        }
        d.set_item("frames", hugmb_studies::vehicle::FRAMES)?;
        Ok(d)
    }
}

#[pymethods]
impl NativeDesign {
    #[new]
    #[pyo3(signature = (path=None))]
    fn new(py: Python<'_>, path: Option<std::path::PathBuf>) -> PyResult<Self> {
        py.detach(|| {
            let design = match &path {
                Some(p) => Design::load(p)?,
                None => Design::prototype()?,
            };
            let poser = Poser::new(&design)?;
            Ok::<_, hugmb_studies::Error>(NativeDesign { design, poser })
        })
        .map_err(err)
    }

    fn show<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &hugmb_studies::analysis::design_json(&self.design))
    }

    fn toml(&self) -> String {
        self.design.to_toml()
    }

    fn geometry_m<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = self.poser.geometry();
        let d = PyDict::new(py);
        for (k, v) in [
            ("S", g.s()),
            ("D0", g.d0()),
            ("L1", g.l1()),
            ("L2", g.l2()),
            ("L3", g.l3()),
            ("L4", g.l4()),
            ("Ls", g.ls()),
            ("s_min", g.s_min()),
            ("s_max", g.s_max()),
        ] {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    fn safe_box_deg(&self) -> ([f64; 2], [f64; 2]) {
        self.poser.safe_box_deg()
    }

    fn stroke_range_mm(&self) -> (f64, f64) {
        self.poser.stroke_range_mm()
    }

    /// IK over flat arrays: (rows (n, 5): theta1, theta2, other theta1,
    /// other theta2, s_mm; flags (n, 2): in_safe_range, ok; phases or None).
    #[pyo3(signature = (alpha_deg, beta_deg, s_mm=None, phase=false, errors="raise"))]
    #[allow(clippy::type_complexity)]
    fn ik<'py>(
        &self,
        py: Python<'py>,
        alpha_deg: PyReadonlyArray1<'py, f64>,
        beta_deg: PyReadonlyArray1<'py, f64>,
        s_mm: Option<PyReadonlyArray1<'py, f64>>,
        phase: bool,
        errors: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>, Option<Vec<String>>)> {
        let raise = raise_of(errors)?;
        let (a, b) = (
            slice(&alpha_deg, "alpha_deg")?,
            slice(&beta_deg, "beta_deg")?,
        );
        let s = match &s_mm {
            Some(s) => Some(slice(s, "s_mm")?),
            None => None,
        };
        let p = &self.poser;
        let (rows, flags) = match s {
            // Given strokes: four poses to a SIMD vector (Poser::ik_batch).
            // One stroke for all (length one) is checked once.
            Some(s) => batch_chunks::<5>(py, a.len(), raise, |range, out| {
                let r = range.clone();
                let s = if s.len() == 1 { s } else { &s[r.clone()] };
                p.ik_batch(&a[r.clone()], &b[r], s, |k, row| {
                    out.put(range.start + k, row.map(ik_values))
                })
            })?,
            // Chosen strokes: pose by pose (the choice scans the stroke).
            None => batch::<5>(py, a.len(), raise, |i| {
                Ok(ik_values(IkRow::from(&p.ik(a[i], b[i], None)?)))
            })?,
        };
        let phases = phase.then(|| {
            py.detach(|| {
                (0..a.len())
                    .into_par_iter()
                    .map(|i| p.phase(a[i], b[i]))
                    .collect()
            })
        });
        Ok((rows, flags, phases))
    }

    /// FK over flat arrays: (rows (n, 9): alpha, beta, planar alpha, planar
    /// beta, their errors, apex x, y, z mm; flags (n, 2)).
    #[pyo3(signature = (theta1_deg, theta2_deg, s_mm, errors="raise"))]
    fn fk<'py>(
        &self,
        py: Python<'py>,
        theta1_deg: PyReadonlyArray1<'py, f64>,
        theta2_deg: PyReadonlyArray1<'py, f64>,
        s_mm: PyReadonlyArray1<'py, f64>,
        errors: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let raise = raise_of(errors)?;
        let (t1, t2, s) = (
            slice(&theta1_deg, "theta1_deg")?,
            slice(&theta2_deg, "theta2_deg")?,
            slice(&s_mm, "s_mm")?,
        );
        let p = &self.poser;
        let (rows, flags) = batch::<9>(py, t1.len(), raise, |i| {
            let r = p.fk(t1[i], t2[i], s[i])?;
            Ok((
                [
                    r.alpha_deg,
                    r.beta_deg,
                    r.planar_alpha_deg,
                    r.planar_beta_deg,
                    r.planar_error_alpha_deg,
                    r.planar_error_beta_deg,
                    r.apex_mm[0],
                    r.apex_mm[1],
                    r.apex_mm[2],
                ],
                r.in_safe_range,
            ))
        })?;
        Ok((rows, flags))
    }

    /// The velocity model over flat arrays: rows (n, 26): theta1, theta2,
    /// I, I_inv, printed, printed - derived, corrected (4 each, row-major),
    /// condition, dead-centre measures (2), attitude measure; flags (n, 2).
    #[pyo3(signature = (alpha_deg, beta_deg, s_mm, errors="raise"))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        alpha_deg: PyReadonlyArray1<'py, f64>,
        beta_deg: PyReadonlyArray1<'py, f64>,
        s_mm: PyReadonlyArray1<'py, f64>,
        errors: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let raise = raise_of(errors)?;
        let (a, b, s) = (
            slice(&alpha_deg, "alpha_deg")?,
            slice(&beta_deg, "beta_deg")?,
            slice(&s_mm, "s_mm")?,
        );
        let p = &self.poser;
        let (rows, flags) = batch::<26>(py, a.len(), raise, |i| {
            let j = p.jacobian(a[i], b[i], s[i])?;
            let mut v = [0.0; 26];
            v[0] = j.theta1_deg;
            v[1] = j.theta2_deg;
            for (k, m) in [
                j.i,
                j.i_inv,
                j.printed_eq3_16,
                j.printed_minus_derived,
                j.corrected_eq3_16,
            ]
            .iter()
            .enumerate()
            {
                v[2 + 4 * k..6 + 4 * k].copy_from_slice(&[m[0][0], m[0][1], m[1][0], m[1][1]]);
            }
            v[22] = j.condition_number;
            v[23] = j.dead_centre_measure[0];
            v[24] = j.dead_centre_measure[1];
            v[25] = j.attitude_measure;
            Ok((v, true))
        })?;
        Ok((rows, flags))
    }

    fn driving_range<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let r = py
            .detach(|| hugmb_studies::analysis::range(&self.design))
            .map_err(err)?;
        to_py(py, &hugmb_studies::analysis::range_json(&r))
    }

    #[pyo3(signature = (profile, s_mm, mx_nm, my_nm, n))]
    fn torque<'py>(
        &self,
        py: Python<'py>,
        profile: &str,
        s_mm: f64,
        mx_nm: f64,
        my_nm: f64,
        n: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        use hugmb_studies::torque as tq;
        let p: ProfileArg = choice("profile", profile)?;
        if !(2..=100_000).contains(&n) {
            return Err(err(format!(
                "n = {n} is not allowed: samples along the profile in [2, 100000]"
            )));
        }
        let loads = hugmb_dynamics::Loads {
            mx: mx_nm,
            my: my_nm,
        };
        let j = py
            .detach(|| {
                let s = self.poser.stroke(s_mm)?;
                let (st, cp, env) = tq::run_study(&self.design, p, s, loads, n)?;
                let w = tq::water_study(&self.design, p, s, loads, n)?;
                Ok::<_, hugmb_studies::Error>(tq::to_json(p, s_mm, loads, &st, &cp, &env, &w))
            })
            .map_err(err)?;
        with_columns(py, &j, &j.samples)
    }

    #[pyo3(signature = (controller, reference, duration_s, observer=None, sensor="realistic", settle_s=None))]
    #[allow(clippy::too_many_arguments)]
    fn control<'py>(
        &self,
        py: Python<'py>,
        controller: &str,
        reference: &str,
        duration_s: f64,
        observer: Option<&str>,
        sensor: &str,
        settle_s: Option<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let c: ControllerArg = choice("controller", controller)?;
        let r: ReferenceArg = choice("reference", reference)?;
        let o: Option<ObserverArg> = observer.map(|o| choice("observer", o)).transpose()?;
        let sn: SensorArg = choice("sensor", sensor)?;
        let design = hugmb_studies::control::with_loop(&self.design, o, sn, settle_s);
        let run = py
            .detach(|| hugmb_studies::control::run_one(&design, c, r, duration_s))
            .map_err(err)?;
        let m = &run.metrics;
        let d = PyDict::new(py);
        d.set_item("controller", c.name())?;
        d.set_item("reference", r.name())?;
        d.set_item("observer", hugmb_studies::control::observer_name(&design))?;
        d.set_item("sensor", sn.name())?;
        d.set_item("settle_s", design.file.control.settle_s)?;
        d.set_item("rmse_theta1_deg", m.rmse_theta1_deg)?;
        d.set_item("rmse_theta1_rate_deg_s", m.rmse_theta1_rate_deg_s)?;
        d.set_item("peak_error_theta1_deg", m.peak_error_theta1_deg)?;
        d.set_item("rmse_theta2_deg", m.rmse_theta2_deg)?;
        d.set_item("effort_rms_Nm", m.effort_rms_nm)?;
        d.set_item("chattering_Nm_per_step", m.chattering_nm)?;
        let deg = f64::to_degrees;
        let col = |f: &dyn Fn(&hugmb_control::sim::Sample) -> f64| {
            PyArray1::from_vec(py, run.samples.iter().map(f).collect())
        };
        let s = PyDict::new(py);
        s.set_item("t_s", col(&|x| x.t))?;
        s.set_item("theta1_ref_deg", col(&|x| deg(x.reference[0].pos)))?;
        s.set_item("theta1_deg", col(&|x| deg(x.theta[0])))?;
        s.set_item("theta1_rate_ref_deg_s", col(&|x| deg(x.reference[0].vel)))?;
        s.set_item("theta1_rate_deg_s", col(&|x| deg(x.rate[0])))?;
        s.set_item("theta1_measured_deg", col(&|x| deg(x.measured[0])))?;
        s.set_item("u1_Nm", col(&|x| x.u[0]))?;
        s.set_item("theta2_ref_deg", col(&|x| deg(x.reference[1].pos)))?;
        s.set_item("theta2_deg", col(&|x| deg(x.theta[1])))?;
        s.set_item("theta2_rate_deg_s", col(&|x| deg(x.rate[1])))?;
        s.set_item("u2_Nm", col(&|x| x.u[1]))?;
        s.set_item("alpha_deg", col(&|x| deg(x.attitude[0])))?;
        s.set_item("beta_deg", col(&|x| deg(x.attitude[1])))?;
        d.set_item("samples", s)?;
        d.set_item(
            "simulation",
            "exact plant, servo and sensor models; not an experiment",
        )?;
        Ok(d)
    }

    #[pyo3(signature = (beta_deg, alpha_deg, speed_m_s, duration_s, dt_s, hold_depth, hydro))]
    #[allow(clippy::too_many_arguments)]
    fn turn<'py>(
        &self,
        py: Python<'py>,
        beta_deg: f64,
        alpha_deg: f64,
        speed_m_s: f64,
        duration_s: f64,
        dt_s: f64,
        hold_depth: bool,
        hydro: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            hydro,
            |v, env, ap| {
                let spec = TurnSpec {
                    beta: beta_deg.to_radians(),
                    alpha: alpha_deg.to_radians(),
                    speed: speed_m_s,
                    duration: duration_s,
                    dt: dt_s,
                    hold_depth,
                    autopilot: ap,
                    ..TurnSpec::default()
                };
                hugmb_vehicle::manoeuvre::turn(v, Some(env), &spec)
            },
            |r| &r.samples,
        )
    }

    #[pyo3(signature = (bow_alpha_deg, dt_s, hydro))]
    fn glide<'py>(
        &self,
        py: Python<'py>,
        bow_alpha_deg: f64,
        dt_s: f64,
        hydro: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            hydro,
            |v, env, _| {
                let spec = GlideSpec {
                    bow_alpha: bow_alpha_deg.to_radians(),
                    dt: dt_s,
                    ..GlideSpec::default()
                };
                hugmb_vehicle::manoeuvre::glide(v, Some(env), &spec)
            },
            |r| &r.samples,
        )
    }

    #[pyo3(signature = (alpha_deg, beta_deg, duration_s, dt_s, hydro))]
    fn spiral<'py>(
        &self,
        py: Python<'py>,
        alpha_deg: f64,
        beta_deg: f64,
        duration_s: f64,
        dt_s: f64,
        hydro: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            hydro,
            |v, env, _| {
                let spec = SpiralSpec {
                    alpha: alpha_deg.to_radians(),
                    beta: beta_deg.to_radians(),
                    duration: duration_s,
                    dt: dt_s,
                    ..SpiralSpec::default()
                };
                hugmb_vehicle::manoeuvre::spiral(v, Some(env), &spec)
            },
            |r| &r.samples,
        )
    }

    #[pyo3(signature = (depth_m, duration_s, dt_s, trim_error_kg, depth_noise_m, hydro))]
    #[allow(clippy::too_many_arguments)]
    fn depth_hold<'py>(
        &self,
        py: Python<'py>,
        depth_m: f64,
        duration_s: f64,
        dt_s: f64,
        trim_error_kg: f64,
        depth_noise_m: f64,
        hydro: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            hydro,
            |v, env, ap| {
                let spec = DepthHoldSpec {
                    depth_m,
                    duration: duration_s,
                    dt: dt_s,
                    trim_error_kg,
                    depth_noise_m,
                    autopilot: ap,
                    ..DepthHoldSpec::default()
                };
                hugmb_vehicle::manoeuvre::depth_hold(v, Some(env), &spec)
            },
            |r| &r.samples,
        )
    }
}

/// The native module.
#[pymodule]
fn _hugmb(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeDesign>()?;
    m.add("HugmbError", m.py().get_type::<HugmbError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
