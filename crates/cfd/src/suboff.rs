//! A published towing-tank experiment run through the same pipeline as the
//! glider (issue 10, item 7): the DARPA SUBOFF bare hull (configuration
//! AFF-1, DTRC model 5470), a body of revolution 4.356 m long and 0.508 m
//! across, the field's standard test of RANS for axisymmetric hulls.
//!
//! * **Geometry**: Groves, Huang & Chang (1989), "Geometric characteristics
//!   of DARPA SUBOFF models", DTRC/SHD-1298-01, Table 1: the bow equation
//!   (0 to 3.333333 ft from the nose), the parallel middle body (to
//!   10.645833 ft), the afterbody polynomial (to the aft perpendicular at
//!   13.979167 ft, r_h = 0.1175, K_0 = 10, K_1 = 44.6244) and its cap (to
//!   14.291667 ft), in feet at model scale; [`radius`] evaluates them in
//!   metres. The surface ([`mesh`]) is a closed solid of revolution with
//!   cosine-spaced stations on each of the four pieces.
//! * **Experiment**: Liu & Huang (1998), "Summary of DARPA SUBOFF
//!   experimental program data", NSWC Carderock CRDKNSWC/HD-1298-11: the
//!   bare hull's total resistance in the deep-water basin at 5.92 and
//!   10 knots ([`TOWING_TANK`]), the model tripped near its nose (the
//!   RANS is not: with the decaying free stream it runs laminar over a fore
//!   part; the sustained one holds the inlet's turbulence but damps the
//!   boundary layer at this Re; the ambient one holds Menter's values:
//!   [`Freestream`], and all three are run). The values
//!   are those the CFD literature quotes from the report; the report itself
//!   was not at hand (docs/VALIDATION.md says so beside the comparison).
//! * **Water**: fresh water at 15 C (ITTC 2011 tables: rho 999.10 kg/m^3,
//!   nu 1.1386e-6 m^2/s), an assumption: the basin's temperature is not
//!   among the quoted data. It gives Re = 1.17e7 at 5.92 knots, the
//!   "1.2e7" the literature quotes; the drag moves by about 0.13 % per 1 %
//!   of viscosity (ITTC-57's slope), so the assumption is worth well under
//!   1 %.
//! * **A check of the data that needs no CFD**: the ITTC-57 friction line
//!   C_F = 0.075 / (log10 Re - 2)^2 ([`ittc57`]); a tripped slender body of
//!   revolution has C_T / C_F = 1 + k with a form factor k of order 0.1
//!   (Hoerner 1965, ch. 6: k = 1.5 (D/L)^1.5 + 7 (D/L)^3 = 0.07 here).
//!
//! Nothing here is tuned: the case is the glider's own case writer and
//! runner, at the level the user names, reading the STL this module writes.

use crate::sweep::{self, CaseState};
use crate::{Body, CaseSpec, CfdError, Freestream, Inflow, MeshLevel, RunOptions, WallFunction};
use hugmb_hydro::{Mesh, cosine_stations, revolution};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// One foot, m.
const FT: f64 = 0.3048;
/// Groves et al. Table 1 stations, ft from the nose: end of the bow, of
/// the parallel middle body, the aft perpendicular, the end of the cap.
const X_BOW_FT: f64 = 3.333333;
const X_MID_FT: f64 = 10.645833;
const X_AP_FT: f64 = 13.979167;
const X_END_FT: f64 = 14.291667;
/// Largest radius, ft (5/6 ft: 0.508 m across).
const R_MAX_FT: f64 = 5.0 / 6.0;
/// Afterbody constants (Groves et al. Table 1).
const RH: f64 = 0.1175;
const K0: f64 = 10.0;
const K1: f64 = 44.6244;

/// Overall length, m (14.291667 ft).
pub const LENGTH_M: f64 = X_END_FT * FT;
/// Largest diameter, m.
pub const DIAMETER_M: f64 = 2.0 * R_MAX_FT * FT;
/// The cases' reference area, m^2: the frontal area pi D^2 / 4, as the
/// glider's, so the runner's convergence floor (a share of q A_ref) means
/// the same for both; the comparison's C_T is on the wetted area.
pub const FRONTAL_AREA_M2: f64 = std::f64::consts::PI * 0.25 * DIAMETER_M * DIAMETER_M;

/// Fresh water at 15 C (ITTC 2011 fresh-water table), kg/m^3 — the
/// basin's water assumed (see the module's notes).
pub const RHO_FRESH_15C: f64 = 999.10;
/// Its kinematic viscosity, m^2/s.
pub const NU_FRESH_15C: f64 = 1.1386e-6;

/// One knot, m/s.
pub const KNOT_M_S: f64 = 1852.0 / 3600.0;

/// A measured point: speed, knots, and the bare hull's total resistance, N.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TankPoint {
    /// Carriage speed, knots.
    pub speed_kn: f64,
    /// Measured total resistance, N.
    pub resistance_n: f64,
}

/// Liu & Huang (1998), bare hull (AFF-1): the two lowest speeds of the
/// resistance tests, as the CFD literature quotes them.
pub const TOWING_TANK: [TankPoint; 2] = [
    TankPoint {
        speed_kn: 5.92,
        resistance_n: 87.4,
    },
    TankPoint {
        speed_kn: 10.0,
        resistance_n: 242.2,
    },
];

/// The bare hull's radius, m, at `x` m from the nose (0 outside the body).
///
/// ```
/// use hugmb_cfd::suboff::{radius, DIAMETER_M, LENGTH_M};
/// assert_eq!(radius(2.0), DIAMETER_M / 2.0); // the parallel middle body
/// assert_eq!(radius(LENGTH_M), 0.0);
/// ```
pub fn radius(x: f64) -> f64 {
    let x = x / FT;
    let r = if !(x > 0.0 && x < X_END_FT) {
        0.0
    } else if x < X_BOW_FT {
        let a = 0.3 * x - 1.0;
        let v = 1.126395101 * x * a.powi(4) + 0.442874707 * x * x * a.powi(3) + 1.0
            - a.powi(4) * (1.2 * x + 1.0);
        R_MAX_FT * v.max(0.0).powf(1.0 / 2.1)
    } else if x <= X_MID_FT {
        R_MAX_FT
    } else if x <= X_AP_FT {
        let xi = (X_AP_FT - x) / 3.333333;
        let v = RH * RH
            + RH * K0 * xi.powi(2)
            + (20.0 - 20.0 * RH * RH - 4.0 * RH * K0 - K1 / 3.0) * xi.powi(3)
            + (-45.0 + 45.0 * RH * RH + 6.0 * RH * K0 + K1) * xi.powi(4)
            + (36.0 - 36.0 * RH * RH - 4.0 * RH * K0 - K1) * xi.powi(5)
            + (-10.0 + 10.0 * RH * RH + RH * K0 + K1 / 3.0) * xi.powi(6);
        R_MAX_FT * v.max(0.0).sqrt()
    } else {
        RH * R_MAX_FT * (1.0 - (3.2 * x - 44.733333).powi(2)).max(0.0).sqrt()
    };
    r * FT
}

/// Stations along the body, m from the nose: `n` cosine-spaced intervals
/// on the bow and on the afterbody, `n / 4` on the parallel middle body and
/// on the cap (at least 4 each).
pub fn stations(n: usize) -> Vec<f64> {
    let n = n.max(4);
    let q = (n / 4).max(4);
    let pieces = [
        (0.0, X_BOW_FT, n),
        (X_BOW_FT, X_MID_FT, q),
        (X_MID_FT, X_AP_FT, n),
        (X_AP_FT, X_END_FT, q),
    ];
    let mut out = vec![0.0];
    for (a, b, k) in pieces {
        out.extend(cosine_stations(a * FT, b * FT, k).into_iter().skip(1));
    }
    // The last station is the cap's apex: exactly the length.
    if let Some(last) = out.last_mut() {
        *last = LENGTH_M;
    }
    out
}

/// The closed surface, body frame (nose at the origin, axis along -x), `n`
/// stations per curved piece ([`stations`]) and `nt` around.
pub fn mesh(n: usize, nt: usize) -> Mesh {
    revolution(&stations(n), radius, nt.max(8))
}

/// Wetted area (m^2) and volume (m^3) of the profile, by frusta on `n`
/// stations per curved piece (converged to 1e-6 by n = 4000).
pub fn area_and_volume(n: usize) -> (f64, f64) {
    let st = stations(n);
    let (mut s, mut v) = (0.0, 0.0);
    for w in st.windows(2) {
        let (r0, r1) = (radius(w[0]), radius(w[1]));
        let dx = w[1] - w[0];
        s += std::f64::consts::PI * (r0 + r1) * (dx * dx + (r1 - r0) * (r1 - r0)).sqrt();
        v += std::f64::consts::PI * dx * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
    }
    (s, v)
}

/// The ITTC-57 model-ship correlation line, C_F = 0.075 / (log10 Re - 2)^2.
pub fn ittc57(re: f64) -> f64 {
    0.075 / (re.log10() - 2.0).powi(2)
}

/// Hoerner's form factor of a streamlined body of revolution,
/// k = 1.5 (D/L)^1.5 + 7 (D/L)^3 on the wetted area (Fluid-Dynamic Drag,
/// 1965, ch. 6).
pub fn hoerner_form_factor(d_over_l: f64) -> f64 {
    1.5 * d_over_l.powf(1.5) + 7.0 * d_over_l.powi(3)
}

/// One speed of the comparison.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// Speed, knots.
    pub speed_kn: f64,
    /// The free stream's turbulence of the case.
    pub freestream: Freestream,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Reynolds number on the overall length.
    pub reynolds: f64,
    /// Measured resistance, N.
    pub measured_n: f64,
    /// Computed drag, N.
    pub computed_n: f64,
    /// (computed - measured) / measured, percent.
    pub error_percent: f64,
    /// Measured C_T on the wetted area.
    pub ct_measured: f64,
    /// Computed C_T.
    pub ct_computed: f64,
    /// ITTC-57 C_F at this Re.
    pub cf_ittc57: f64,
    /// Measured C_T / C_F (1 + k).
    pub one_plus_k_measured: f64,
    /// Computed C_T / C_F.
    pub one_plus_k_computed: f64,
    /// The computed drag's viscous (skin-friction) share, when the force
    /// history has the split.
    pub viscous_share: Option<f64>,
    /// The resultant force across the axis, N: zero for this axisymmetric
    /// body at zero incidence, so a symmetry check of the computation (a
    /// separated, unsteady stern shows here first).
    pub side_force_n: f64,
    /// The largest swing of a cross force over the runner's final window,
    /// N (how unsteady the "converged" solution still is).
    pub side_force_swing_n: f64,
    /// Cells of the case.
    pub cells: u64,
    /// Iterations run.
    pub iterations: u64,
    /// Whether the force history converged.
    pub converged: bool,
    /// The wall condition of nu_t (left out when nutk: the rows of sessions
    /// 10-11).
    #[serde(default, skip_serializing_if = "WallFunction::is_nutk")]
    pub wall: WallFunction,
    /// Mean of the walls' y+.
    pub yplus_mean: f64,
    /// Largest y+.
    pub yplus_max: f64,
}

impl Comparison {
    /// The comparison at one measured point, from the computed drag (N) and
    /// its case's figures; the water and wetted area as given.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        point: TankPoint,
        freestream: Freestream,
        computed_n: f64,
        viscous_share: Option<f64>,
        case: &crate::CaseResult,
        rho: f64,
        nu: f64,
        wetted_area: f64,
    ) -> Result<Self, CfdError> {
        if !(wetted_area > 0.0 && wetted_area.is_finite()) {
            return Err(CfdError::invalid(
                "wetted_area_m2",
                wetted_area,
                "a finite area > 0",
            ));
        }
        crate::case::check_fluid(rho, nu)?;
        let v = point.speed_kn * KNOT_M_S;
        let re = v * LENGTH_M / nu;
        let q = 0.5 * rho * v * v * wetted_area;
        let cf = ittc57(re);
        let (ctm, ctc) = (point.resistance_n / q, computed_n / q);
        Ok(Comparison {
            speed_kn: point.speed_kn,
            freestream,
            speed_m_s: v,
            reynolds: re,
            measured_n: point.resistance_n,
            computed_n,
            error_percent: 100.0 * (computed_n - point.resistance_n) / point.resistance_n,
            ct_measured: ctm,
            ct_computed: ctc,
            cf_ittc57: cf,
            one_plus_k_measured: ctm / cf,
            one_plus_k_computed: ctc / cf,
            viscous_share,
            side_force_n: case.Fy_N.hypot(case.Fz_N),
            side_force_swing_n: case.swing[1].max(case.swing[2]),
            cells: case.cells,
            iterations: case.iterations,
            converged: case.converged,
            yplus_mean: case.yplus_mean,
            yplus_max: case.yplus_max,
            wall: WallFunction::Nutk,
        })
    }
}

/// What [`run`] computes.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationOptions {
    /// Mesh level of every case.
    pub mesh: MeshLevel,
    /// MPI ranks.
    pub np: u32,
    /// Iteration limit (None: the case writer's default).
    pub max_iter: Option<u32>,
    /// Only the measured speed nearest this one, knots (None: all).
    pub speed_kn: Option<f64>,
    /// Only this free stream (None: all three, decaying, sustained and ambient).
    pub freestream: Option<Freestream>,
    /// The wall condition of nu_t (the cases of sessions 10-11: nutk; the
    /// glider's table is on Spalding's).
    pub wall: WallFunction,
}

impl Default for ValidationOptions {
    fn default() -> Self {
        ValidationOptions {
            mesh: MeshLevel::Coarse,
            np: 1,
            max_iter: None,
            speed_kn: None,
            freestream: None,
            wall: WallFunction::Nutk,
        }
    }
}

/// The water of the runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Water {
    /// Density, kg/m^3.
    pub rho_kg_m3: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu_m2_s: f64,
    /// Where the values come from.
    pub assumed: String,
}

/// The validation's record (`suboff-validation.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Validation {
    /// The body and its source.
    pub body: String,
    /// The experiment and its source.
    pub experiment: String,
    /// Overall length, m.
    pub length_m: f64,
    /// Largest diameter, m.
    pub diameter_m: f64,
    /// Wetted area of the profile, m^2 (the coefficients' reference).
    pub wetted_area_m2: f64,
    /// Volume of the profile, m^3.
    pub volume_m3: f64,
    /// Hoerner's form factor k for this slenderness.
    pub hoerner_form_factor: f64,
    /// The water.
    pub water: Water,
    /// Mesh level.
    pub mesh: MeshLevel,
    /// One row per speed.
    pub rows: Vec<Comparison>,
}

/// The file [`run`] writes its record to.
pub const RESULT_FILE: &str = "suboff-validation.json";

/// Iterations over which the pressure / viscous split is averaged.
const SPLIT_WINDOW: usize = 50;

/// The measured points `opts` asks for.
pub fn points(opts: &ValidationOptions) -> Result<Vec<TankPoint>, CfdError> {
    match opts.speed_kn {
        Some(v) if !(v > 0.0 && v.is_finite()) => {
            Err(CfdError::invalid("speed_kn", v, "a finite speed > 0 knots"))
        }
        Some(v) => Ok(vec![nearest(v)]),
        None => Ok(TOWING_TANK.to_vec()),
    }
}

/// A case's folder name in the validation's folder: `kn5.92-ambient`, with
/// `-spalding` after it for Spalding's wall law.
pub fn case_name(p: &TankPoint, freestream: Freestream, wall: WallFunction) -> String {
    let base = format!("kn{:.2}-{}", p.speed_kn, freestream.name());
    match wall {
        WallFunction::Nutk => base,
        w => format!("{base}-{}", w.name()),
    }
}

/// The measured point whose speed is nearest `speed_kn`.
pub fn nearest(speed_kn: f64) -> TankPoint {
    let off = |p: &TankPoint| (p.speed_kn - speed_kn).abs();
    TOWING_TANK
        .into_iter()
        .min_by(|p, q| off(p).total_cmp(&off(q)))
        .unwrap_or(TOWING_TANK[0])
}

/// Runs (or resumes) the validation in `out`: writes `suboff.stl` (60
/// stations per curved piece, 96 around) once, then per measured speed and
/// free stream ([`Freestream`]) a case `kn<speed>-<freestream>` made from that STL by the glider's own case writer
/// ([`Body::from_stl`]), runs it unless it has finished before, and records
/// the comparison in [`RESULT_FILE`]. `progress(point, done, total)` follows
/// each run's iterations.
pub fn run(
    out: &Path,
    opts: &ValidationOptions,
    progress: &mut dyn FnMut(&TankPoint, f64, f64),
) -> Result<Validation, CfdError> {
    let points = points(opts)?;
    let stl = out.join("suboff.stl");
    if !stl.exists() && std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_some()) {
        return Err(CfdError::Invalid {
            field: "out".into(),
            value: out.display().to_string(),
            allowed: "a new or empty folder, or one holding this validation (it holds something \
                      else, left untouched)"
                .into(),
        });
    }
    std::fs::create_dir_all(out).map_err(|e| CfdError::io(out, e))?;
    let (area, volume) = area_and_volume(4000);
    if !stl.exists() {
        sweep::write_atomic(&stl, &mesh(60, 96).to_stl("hull"))?;
    }
    let (rho, nu) = (RHO_FRESH_15C, NU_FRESH_15C);
    let mut rows = Vec::new();
    let streams = match opts.freestream {
        Some(f) => vec![f],
        None => vec![
            Freestream::Decaying,
            Freestream::Sustained,
            Freestream::Ambient,
        ],
    };
    let cases = points
        .iter()
        .flat_map(|p| streams.iter().map(move |f| (p, *f)));
    for (p, freestream) in cases {
        let dir = out.join(case_name(p, freestream, opts.wall));
        let r = match sweep::state(&dir) {
            CaseState::Done(r) => *r,
            _ => {
                if !dir.join(crate::case::INFO_FILE).exists() {
                    CaseSpec {
                        body: Body::from_stl(&stl, LENGTH_M, FRONTAL_AREA_M2)?,
                        inflow: Inflow {
                            speed: p.speed_kn * KNOT_M_S,
                            aoa: 0.0,
                            sideslip: 0.0,
                            pitch_rate: 0.0,
                            yaw_rate: 0.0,
                        },
                        rho,
                        nu,
                        mesh: opts.mesh,
                        max_iter: opts.max_iter.unwrap_or(crate::case::DEFAULT_MAX_ITER),
                        np: opts.np,
                        freestream,
                        wall: opts.wall,
                        lattice: crate::Lattice::Offset,
                    }
                    .write(&dir)?;
                }
                // The runner's default test (0.1 % over 100 since session
                // 12; SUBOFF's own since session 11: at Re 1.2e7 the hull's
                // boundary layer kept developing after the older 0.5 % over
                // 50 had passed, see run.rs).
                let run_opts = RunOptions {
                    np: opts.np,
                    max_iter: opts.max_iter,
                    ..RunOptions::default()
                };
                let r = crate::run::run_case_with_progress(&dir, &run_opts, false, &mut |d, t| {
                    progress(p, d, t)
                })?;
                sweep::record_result(&dir, &r)?;
                r
            }
        };
        let d = crate::run::case_info(&dir)?.inflow.drag_direction();
        let along = |f: &[f64; 3]| f[0] * d[0] + f[1] * d[1] + f[2] * d[2];
        let split = crate::parse::force_split(&dir, "forces")?;
        let tail = &split[split.len().saturating_sub(SPLIT_WINDOW)..];
        let (pr, vi) = tail.iter().fold((0.0, 0.0), |(a, b), (_, pf, vf)| {
            (a + along(pf), b + along(vf))
        });
        let share = (!tail.is_empty() && pr + vi != 0.0).then(|| vi / (pr + vi));
        rows.push(Comparison {
            wall: opts.wall,
            ..Comparison::new(*p, freestream, r.drag_N, share, &r, rho, nu, area)?
        });
    }
    // The record keeps the rows of earlier runs in this folder that this
    // one did not ask for (another free stream or wall condition), so it is
    // the record of every case the folder holds.
    if let Ok(old) = crate::run::read_json::<Validation>(&out.join(RESULT_FILE)) {
        let key = |c: &Comparison| (c.speed_kn.to_bits(), c.freestream, c.wall);
        let asked: Vec<_> = rows.iter().map(key).collect();
        rows.extend(old.rows.into_iter().filter(|c| !asked.contains(&key(c))));
        rows.sort_by(|a, b| {
            (a.speed_kn, a.freestream as u8, a.wall as u8)
                .partial_cmp(&(b.speed_kn, b.freestream as u8, b.wall as u8))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
    }
    let v = Validation {
        body: "DARPA SUBOFF bare hull (AFF-1, DTRC model 5470): Groves, Huang & Chang 1989, \
               DTRC/SHD-1298-01, Table 1"
            .into(),
        experiment: "Liu & Huang 1998, CRDKNSWC/HD-1298-11: total resistance in the towing \
                     basin, as the CFD literature quotes it"
            .into(),
        length_m: LENGTH_M,
        diameter_m: DIAMETER_M,
        wetted_area_m2: area,
        volume_m3: volume,
        hoerner_form_factor: hoerner_form_factor(DIAMETER_M / LENGTH_M),
        water: Water {
            rho_kg_m3: rho,
            nu_m2_s: nu,
            assumed: "fresh water at 15 C (ITTC 2011 tables)".into(),
        },
        mesh: opts.mesh,
        rows,
    };
    sweep::write_json_atomic(&out.join(RESULT_FILE), &v)?;
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pieces_join() {
        // Bow and afterbody meet the middle body at R_max, the afterbody
        // ends at r_h R_max where the cap begins, the cap closes.
        let r = R_MAX_FT * FT;
        assert!((radius(X_BOW_FT * FT - 1e-9) - r).abs() < 1e-6 * r);
        assert!((radius(X_MID_FT * FT + 1e-9) - r).abs() < 1e-6 * r);
        let ap = X_AP_FT * FT;
        assert!((radius(ap - 1e-9) - RH * r).abs() < 1e-5 * r);
        assert!((radius(ap + 1e-9) - RH * r).abs() < 1e-5 * r);
        assert_eq!(radius(0.0), 0.0);
        assert_eq!(radius(LENGTH_M), 0.0);
        assert_eq!(radius(-1.0), 0.0);
        // Nowhere wider than R_max.
        for k in 0..=4000 {
            let x = LENGTH_M * k as f64 / 4000.0;
            assert!(radius(x) <= r * (1.0 + 1e-9), "x = {x}");
        }
    }

    #[test]
    fn the_surface_is_closed_and_matches_the_profile() {
        let m = mesh(60, 96);
        m.check_closed().expect("closed and manifold");
        let (s, v) = area_and_volume(4000);
        // The polygonal surface inscribes the circle: area and volume fall
        // short by the chord factor sin(pi/nt)/(pi/nt) and its square's kin.
        let c = (std::f64::consts::PI / 96.0).sin() / (std::f64::consts::PI / 96.0);
        assert!(
            (m.area() / (s * c) - 1.0).abs() < 2e-3,
            "{} vs {s}",
            m.area()
        );
        let cv = (2.0 * std::f64::consts::PI / 96.0).sin() / (2.0 * std::f64::consts::PI / 96.0);
        assert!(
            (m.volume() / (v * cv) - 1.0).abs() < 2e-3,
            "{} vs {v}",
            m.volume()
        );
        // The quadrature has converged.
        let (s2, v2) = area_and_volume(8000);
        assert!((s2 / s - 1.0).abs() < 1e-6 && (v2 / v - 1.0).abs() < 1e-6);
    }

    #[test]
    fn the_friction_line_and_form_factor() {
        // ITTC-57 at Re = 1e7: 0.075 / 25.
        assert!((ittc57(1e7) - 0.003).abs() < 1e-15);
        assert!(ittc57(2e7) < ittc57(1e7));
        let k = hoerner_form_factor(DIAMETER_M / LENGTH_M);
        assert!(k > 0.05 && k < 0.12, "{k}");
    }

    #[test]
    fn a_comparison_is_consistent_and_refuses_bad_values() {
        let case = crate::CaseResult {
            Fx_N: -90.0,
            Fy_N: 3.0,
            Fz_N: -4.0,
            Mx_Nm: 0.0,
            My_Nm: 0.0,
            Mz_Nm: 0.0,
            drag_N: 90.0,
            converged: true,
            iterations: 300,
            cells: 1000,
            wall_s: 1.0,
            yplus_mean: 100.0,
            yplus_max: 300.0,
            swing: [0.1, 0.2, 0.7, 0.0, 0.0, 0.0],
            residuals: vec![],
            parts: vec![],
            x_ref_m: -2.0,
            np: 1,
            warm_start: false,
            strouhal: None,
            simulated_s: None,
            criterion: None,
            window_s: None,
            drift: None,
        };
        let p = TOWING_TANK[0];
        let c = Comparison::new(
            p,
            Freestream::Sustained,
            90.0,
            Some(0.8),
            &case,
            999.1,
            1.1386e-6,
            6.0,
        )
        .unwrap();
        assert!((c.side_force_n - 5.0).abs() < 1e-12 && c.side_force_swing_n == 0.7);
        assert!((c.error_percent - 100.0 * (90.0 - 87.4) / 87.4).abs() < 1e-12);
        assert!((c.ct_computed / c.ct_measured - 90.0 / 87.4).abs() < 1e-12);
        assert!((c.one_plus_k_measured * c.cf_ittc57 - c.ct_measured).abs() < 1e-15);
        let refused = |rho: f64, area: f64| {
            Comparison::new(
                p,
                Freestream::Decaying,
                90.0,
                None,
                &case,
                rho,
                1.1386e-6,
                area,
            )
            .is_err()
        };
        assert!(refused(999.1, 0.0) && refused(-1.0, 6.0) && !refused(999.1, 6.0));
    }
}
