//! hugmb-cfd without OpenFOAM: the golden case, the parser on a recorded
//! run, the convergence judgement, manifests, STL input, and the collect ->
//! table -> vehicle correction round trip.

use hugmb_cfd::case::{Body, CaseSpec, Inflow, MeshLevel};
use hugmb_cfd::parse;
use hugmb_cfd::run::{CaseResult, RunOptions, judge};
use hugmb_cfd::sweep::{self, Manifest, POINT_FILE, Point};
use hugmb_hydro::HullParams;
use hugmb_mechanism::Attitude;
use std::path::{Path, PathBuf};

fn data(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel)
}

fn default_spec(mesh: MeshLevel) -> CaseSpec {
    CaseSpec {
        body: Body::from_hull(
            &HullParams::default(),
            Attitude::new(0.0, (-20f64).to_radians()),
            0.0,
        ),
        inflow: Inflow {
            speed: 0.5,
            aoa: 3f64.to_radians(),
            sideslip: 0.0,
            pitch_rate: 0.0,
            yaw_rate: 0.0,
        },
        rho: 1025.0,
        nu: 1.19e-6,
        mesh,
        max_iter: 1500,
        np: 1,
        freestream: hugmb_cfd::Freestream::Decaying,
        wall: hugmb_cfd::WallFunction::Nutk,
        lattice: hugmb_cfd::Lattice::Offset,
    }
}

/// What the case writer writes for the default hull at AOA 3 deg with the
/// bow at beta = -20 deg is pinned file by file (tests/data/golden/); the
/// STL by its solids, facet count and bounding box. A deliberate change
/// re-records it with HUGMB_BLESS=1 and says why in the commit.
#[test]
fn golden_case() {
    let files = default_spec(MeshLevel::Coarse).files().unwrap();
    let golden = data("golden");
    let bless = std::env::var_os("HUGMB_BLESS").is_some();
    let mut names = Vec::new();
    for (rel, text) in &files {
        let name = rel.to_string_lossy().replace('/', "__");
        let text = if name.ends_with("hull.stl") {
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for l in text
                .lines()
                .filter(|l| l.trim_start().starts_with("vertex"))
            {
                let v: Vec<f64> = l
                    .split_whitespace()
                    .skip(1)
                    .map(|s| s.parse().unwrap())
                    .collect();
                for k in 0..3 {
                    lo[k] = lo[k].min(v[k]);
                    hi[k] = hi[k].max(v[k]);
                }
            }
            let solids: Vec<&str> = text.lines().filter(|l| l.starts_with("solid ")).collect();
            format!(
                "{solids:?}\nfacets {}\nmin {:.6?}\nmax {:.6?}\n",
                text.matches("facet normal").count(),
                lo,
                hi
            )
        } else {
            text.clone()
        };
        let path = golden.join(&name);
        if bless {
            std::fs::create_dir_all(&golden).unwrap();
            std::fs::write(&path, &text).unwrap();
        }
        let want = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (bless with HUGMB_BLESS=1)", path.display()));
        assert_eq!(text, want, "{name} differs from its golden copy");
        names.push(name);
    }
    for must in [
        "system__blockMeshDict",
        "system__snappyHexMeshDict",
        "system__controlDict",
        "0__U",
        "constant__triSurface__hull.stl",
        "hugmb-case.json",
        "Allrun",
    ] {
        assert!(names.iter().any(|n| n == must), "{must} not written");
    }
}

/// The far field is the water's velocity relative to the body: against the
/// body's motion, with w > 0 (body moving down) at a positive AOA.
#[test]
fn inflow_direction_and_drag_axis() {
    let i = Inflow {
        speed: 0.5,
        aoa: 0.1,
        sideslip: 0.2,
        pitch_rate: 0.0,
        yaw_rate: 0.0,
    };
    let w = i.water_velocity();
    let body = [
        0.5 * 0.1f64.cos() * 0.2f64.cos(),
        0.5 * 0.2f64.sin(),
        0.5 * 0.1f64.sin() * 0.2f64.cos(),
    ];
    for k in 0..3 {
        assert!((w[k] + body[k]).abs() < 1e-15);
    }
    let d = i.drag_direction();
    assert!((d.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
}

/// The rotating arm: the frame's axis through C turns the reference point
/// at the body's velocity (Omega x (P - C) + the slide along the axis =
/// V), for a turn, a pitch and a helix; a straight case has no frame.
#[test]
fn rotating_frame_moves_the_reference_point_with_the_body() {
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let x_ref = -0.8;
    for (aoa, ss, q, r) in [
        (0.0, 0.0, 0.0, 0.05),
        (0.0, 0.0, -0.03, 0.0),
        (0.05, -0.1, 0.02, 0.04),
    ] {
        let i = Inflow {
            speed: 0.5,
            aoa,
            sideslip: ss,
            pitch_rate: q,
            yaw_rate: r,
        };
        let f = i.rotating_frame(x_ref).unwrap();
        let om_n = (q * q + r * r).sqrt();
        let rpm_om = f.rpm * std::f64::consts::TAU / 60.0;
        assert!((rpm_om - om_n).abs() < 1e-12);
        let om = [rpm_om * f.axis[0], rpm_om * f.axis[1], rpm_om * f.axis[2]];
        assert!((om[1] - q).abs() < 1e-12 && (om[2] - r).abs() < 1e-12);
        let pc = [x_ref - f.origin[0], -f.origin[1], -f.origin[2]];
        let turn = cross(om, pc);
        let w = i.water_velocity();
        for k in 0..3 {
            // The body's velocity at P is -w; the water's absolute free
            // stream in the sliding frame is u_inf = -(slide).
            let moved = turn[k] - f.u_inf[k];
            assert!((moved + w[k]).abs() < 1e-12, "{aoa} {ss} {q} {r}: {k}");
        }
    }
    let straight = Inflow {
        speed: 0.5,
        aoa: 0.0,
        sideslip: 0.0,
        pitch_rate: 0.0,
        yaw_rate: 0.0,
    };
    assert!(straight.rotating_frame(x_ref).is_none());
}

/// A turning case is an SRFSimpleFoam case (Urel, SRFProperties, the
/// rotating frame's far field), a straight one is what it was; a rate whose
/// turn is tighter than 2 L is refused naming it.
#[test]
fn rotating_case_files() {
    let mut s = default_spec(MeshLevel::Coarse);
    s.inflow.yaw_rate = 4f64.to_radians();
    let files = s.files().unwrap();
    let get = |name: &str| {
        files
            .iter()
            .find(|(p, _)| p.to_string_lossy() == name)
            .map(|(_, t)| t.clone())
            .unwrap_or_else(|| panic!("{name} not written"))
    };
    assert!(get("system/controlDict").contains("application     SRFSimpleFoam;"));
    assert!(get("system/controlDict").contains("U               Urel;"));
    assert!(get("0/Urel").contains("SRFFreestreamVelocity"));
    assert!(get("0/p").contains("outletInlet"));
    assert!(get("system/fvSchemes").contains("div(phi,Urel)"));
    assert!(get("system/fvSolution").contains("Urel 1e-6"));
    assert!(get("constant/SRFProperties").contains("rpm         0.666666667;"));
    assert!(get("Allrun").contains("SRFSimpleFoam > log.SRFSimpleFoam"));
    assert!(!files.iter().any(|(p, _)| p.to_string_lossy() == "0/U"));
    let straight = default_spec(MeshLevel::Coarse).files().unwrap();
    assert!(
        !straight
            .iter()
            .any(|(p, _)| p.to_string_lossy().contains("SRF"))
    );
    let mut s = default_spec(MeshLevel::Coarse);
    // 0.5 V / L = 0.156 rad/s = 8.95 deg/s is the limit.
    s.inflow.pitch_rate = 9f64.to_radians();
    let e = s.files().unwrap_err().to_string();
    assert!(e.contains("pitch_rate_deg_s") && e.contains("8.95"), "{e}");
}

/// The recorded run's pressure and viscous parts add up to its total force
/// at every iteration, merged over the restart the same way.
#[test]
fn force_split_adds_up_to_the_total() {
    let case = data("rec");
    let h = parse::force_history(&case, "forces").unwrap();
    let split = parse::force_split(&case, "forces").unwrap();
    assert_eq!(h.len(), split.len());
    for (s, (it, p, v)) in h.iter().zip(&split) {
        assert_eq!(s.iter, *it);
        for k in 0..3 {
            let scale = s.force[k].abs().max(1e-3);
            assert!(
                (p[k] + v[k] - s.force[k]).abs() < 1e-6 * scale,
                "iteration {it}: {} + {} vs {}",
                p[k],
                v[k],
                s.force[k]
            );
        }
    }
    // Drag on a streamlined hull at 4 deg: friction is most of X.
    let (_, p, v) = split.last().unwrap();
    assert!(v[0].abs() > p[0].abs(), "{p:?} {v:?}");
}

/// Bad values are refused naming the field.
#[test]
fn case_refuses_bad_values() {
    let mut s = default_spec(MeshLevel::Coarse);
    s.inflow.speed = 0.0;
    assert!(s.files().unwrap_err().to_string().contains("speed_m_s"));
    let mut s = default_spec(MeshLevel::Coarse);
    s.nu = f64::NAN;
    assert!(s.files().unwrap_err().to_string().contains("nu"));
    assert!(
        MeshLevel::parse("huge")
            .unwrap_err()
            .to_string()
            .contains("coarse")
    );
}

/// The recorded run (tests/data/rec: a coarse case at AOA 4 deg, restarted
/// once at iteration 100) parses into its force history, merged over the
/// restart; it converged by the runner's judgement; y+, cells and the last
/// residuals are read.
#[test]
fn parser_on_a_recorded_run() {
    let case = data("rec");
    let h = parse::force_history(&case, "forces").unwrap();
    assert_eq!(h.first().unwrap().iter, 5.0);
    assert_eq!(h.last().unwrap().iter, 263.0);
    assert!(
        h.windows(2).all(|w| w[1].iter > w[0].iter),
        "history not merged in order"
    );
    let info = hugmb_cfd::run::case_info(&case).unwrap();
    let q = 0.5 * info.rho * info.inflow.speed * info.inflow.speed;
    let scales = (q * info.ref_area, q * info.ref_area * info.length);
    let (ok, mean, range) = judge(
        &h,
        info.inflow.drag_direction(),
        scales,
        &RunOptions::default(),
    );
    assert!(ok, "range {range:?}");
    assert!(
        (mean[0] + 0.8411).abs() < 1e-3 && (mean[2] + 5.4563).abs() < 1e-3,
        "{mean:?}"
    );
    // The first 60 samples (to iteration 100 and a little beyond) had not.
    let (early, ..) = judge(
        &h[..40],
        info.inflow.drag_direction(),
        scales,
        &RunOptions::default(),
    );
    assert!(!early);
    let (ym, yx) = parse::yplus(&case).unwrap();
    assert!(
        (ym - 21.05).abs() < 0.01 && (yx - 158.53).abs() < 0.01,
        "{ym} {yx}"
    );
    let log = std::fs::read_to_string(case.join("log.checkMesh")).unwrap();
    assert_eq!(parse::cells(&log), Some(145_009));
    let sl = std::fs::read_to_string(case.join("log.simpleFoam")).unwrap();
    let res = parse::residuals(&sl);
    assert!(res.iter().any(|(f, v)| f == "p" && *v < 1e-5), "{res:?}");
}

/// An oscillating history never converges, however long; a flat one
/// converges once the window and the minimum are reached.
#[test]
fn convergence_judgement() {
    let mk = |n: usize, amp: f64| -> Vec<parse::ForceSample> {
        (0..n)
            .map(|i| parse::ForceSample {
                iter: i as f64 + 1.0,
                force: [-1.0 + amp * (i as f64 * 0.7).sin(), 0.0, -5.0],
                moment: [0.0, 0.1, 0.0],
            })
            .collect()
    };
    let opts = RunOptions::default();
    let dir = [-1.0, 0.0, 0.0];
    assert!(judge(&mk(300, 0.0), dir, (4.0, 6.4), &opts).0);
    assert!(!judge(&mk(99, 0.0), dir, (4.0, 6.4), &opts).0);
    assert!(!judge(&mk(1000, 0.05), dir, (4.0, 6.4), &opts).0);
}

/// Manifests: defaults, cases, the grid's product, duplicates once, an
/// unknown key or an impossible value refused naming it.
#[test]
fn manifests() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.toml");
    std::fs::write(
        &p,
        "[defaults]\nspeed_m_s = 0.6\n[[case]]\naoa_deg = 2\n[[case]]\naoa_deg = 2\n\
         [grid]\naoa_deg = [0, 2]\nbeta_deg = [-10, 0]\n",
    )
    .unwrap();
    let pts = Manifest::read(&p).unwrap().points(0.5).unwrap();
    assert_eq!(pts.len(), 4, "{pts:?}");
    // A case without rates keeps the id it had before rates existed; one
    // with a rate names it.
    assert_eq!(
        pts[0].id(),
        "aoa+2.0_ss+0.0_a+0.0_b+0.0_s+0.0_v0.600_coarse"
    );
    let mut turning = pts[0];
    turning.yaw_rate_deg_s = -2.0;
    assert_eq!(
        turning.id(),
        "aoa+2.0_ss+0.0_a+0.0_b+0.0_s+0.0_v0.600_q+0.00_r-2.00_coarse"
    );
    let old_point = r#"{"aoa_deg":0.0,"sideslip_deg":0.0,"alpha_deg":0.0,"beta_deg":0.0,
        "s_mm":0.0,"speed_m_s":0.5,"mesh":"coarse","max_iter":1500}"#;
    let q: Point = serde_json::from_str(old_point).unwrap();
    assert_eq!(q.yaw_rate_deg_s, 0.0);
    std::fs::write(
        &p,
        "[grid]\nyaw_rate_deg_s = [-2, 2]\npitch_rate_deg_s = [0, 1]\n",
    )
    .unwrap();
    let g = Manifest::read(&p).unwrap().points(0.5).unwrap();
    assert_eq!(g.len(), 4);
    assert!(
        g.iter()
            .any(|q| q.yaw_rate_deg_s == -2.0 && q.pitch_rate_deg_s == 1.0)
    );
    assert!(
        pts.iter()
            .all(|q| q.speed_m_s == 0.6 && q.mesh == MeshLevel::Coarse)
    );
    for (text, key) in [
        ("[[case]]\naoa = 2\n", "aoa"),
        ("[[case]]\nspeed_m_s = -1\n", "speed_m_s"),
        ("[[case]]\nmesh = \"huge\"\n", "mesh"),
        ("[[case]]\nsideslip_deg = 90\n", "sideslip_deg"),
        ("[[case]]\nyaw_rate_deg_s = 100\n", "yaw_rate_deg_s"),
        ("[defaults]\naoa_deg = 1\n", "case"),
    ] {
        std::fs::write(&p, text).unwrap();
        let e = Manifest::read(&p)
            .and_then(|m| m.points(0.5))
            .unwrap_err()
            .to_string();
        assert!(e.contains(key), "{text}: {e}");
    }
}

/// An STL that is not closed is refused before any meshing; a closed one
/// (the hull's own) is taken, its solids becoming the parts.
#[test]
fn stl_input() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.stl");
    let solids = hugmb_hydro::hull_solids(&HullParams::default(), Attitude::ZERO, 0.0, 60, 24);
    std::fs::write(&good, hugmb_hydro::solids_to_stl(&solids)).unwrap();
    let b = Body::from_stl(&good, 1.6, 0.0314).unwrap();
    assert_eq!(b.parts, ["bow", "body", "wings", "fin"]);
    let mut open = solids.clone();
    let n = open[1].mesh.triangles.len();
    open[1].mesh.triangles.truncate(n - 3);
    let bad = dir.path().join("bad.stl");
    std::fs::write(&bad, hugmb_hydro::solids_to_stl(&open)).unwrap();
    let e = Body::from_stl(&bad, 1.6, 0.0314).unwrap_err().to_string();
    assert!(
        e.contains("solid body") && e.contains("used 1 times"),
        "{e}"
    );
    let junk = dir.path().join("junk.stl");
    std::fs::write(&junk, "hello").unwrap();
    assert!(Body::from_stl(&junk, 1.6, 0.0314).is_err());
    assert!(
        Body::from_stl(&good, 0.0, 0.0314)
            .unwrap_err()
            .to_string()
            .contains("length")
    );
}

fn fake_result(x: f64, z: f64, m: f64) -> CaseResult {
    CaseResult {
        Fx_N: x,
        Fy_N: 0.0,
        Fz_N: z,
        Mx_Nm: 0.0,
        My_Nm: m,
        Mz_Nm: 0.0,
        drag_N: -x,
        converged: true,
        iterations: 200,
        cells: 1000,
        wall_s: 1.0,
        yplus_mean: 30.0,
        yplus_max: 60.0,
        swing: [0.0; 6],
        residuals: vec![],
        parts: vec![],
        x_ref_m: -0.8,
        np: 1,
        warm_start: false,
        strouhal: None,
        simulated_s: None,
        criterion: None,
        window_s: None,
        drift: None,
    }
}

/// collect -> CSV -> the hydro table reader -> the vehicle's correction: a
/// sweep folder whose loads are the model's own corrects nothing, and only
/// finished cases become rows (a failed and an unfinished one do not).
#[test]
fn collect_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    let hull = HullParams::default();
    let model = hugmb_hydro::SlenderBodyModel::new(hull, 1025.0, -0.8);
    for aoa in [-3.0, 0.0, 3.0] {
        for beta in [-20.0, 0.0] {
            let p = Point {
                aoa_deg: aoa,
                sideslip_deg: 0.0,
                alpha_deg: 0.0,
                beta_deg: beta,
                s_mm: 0.0,
                speed_m_s: 0.5,
                pitch_rate_deg_s: 0.0,
                yaw_rate_deg_s: 0.0,
                mesh: MeshLevel::Coarse,
                max_iter: 100,
                section: false,
            };
            let d = sweep::case_dir(out, &p);
            std::fs::create_dir_all(&d).unwrap();
            std::fs::write(d.join(POINT_FILE), serde_json::to_string(&p).unwrap()).unwrap();
            let l = model.loads(
                &hugmb_hydro::Flow::steady(0.5, aoa.to_radians(), 0.0),
                Attitude::new(0.0, beta.to_radians()),
                0.0,
            );
            let mut r = fake_result(l.force[0], l.force[2], l.moment[1]);
            r.Fy_N = l.force[1];
            r.Mx_Nm = l.moment[0];
            r.Mz_Nm = l.moment[2];
            sweep::record_result(&d, &r).unwrap();
        }
    }
    // A failed case and an unfinished one.
    let failed = out.join("cases/failed_case");
    std::fs::create_dir_all(&failed).unwrap();
    std::fs::write(failed.join(sweep::FAILURE_FILE), "snappyHexMesh failed").unwrap();
    std::fs::create_dir_all(out.join("cases/unfinished")).unwrap();
    let (rows, missing) = sweep::collect(out).unwrap();
    assert_eq!(rows.len(), 6);
    assert_eq!(missing.len(), 2);
    let csv = sweep::rows_to_csv(&rows).unwrap();
    let table = hugmb_hydro::table::from_csv(&csv).unwrap();
    let corr = hugmb_hydro::TableCorrection::new(&table, &model, -0.8).unwrap();
    let d = corr.delta(0.02, 0.0, -0.1, 0.5);
    assert!(d.iter().all(|v| v.abs() < 1e-9), "{d:?}");
}

/// Every run ends on a write time (OpenFOAM writes nothing at endTime
/// otherwise), with an interval of at least 10 iterations.
#[test]
fn runs_end_on_a_write() {
    for n in [10u32, 15, 97, 100, 263, 1500, 1999] {
        let (w, end) = hugmb_cfd::run::write_plan(n);
        assert!(
            end >= n && end < n + 10 && end % w == 0 && (10..=100).contains(&w),
            "{n}: {w} {end}"
        );
    }
}

fn row(beta: f64, sideslip: f64, y: f64, n: f64) -> sweep::CollectedRow {
    sweep::CollectedRow {
        aoa_deg: 0.0,
        alpha_deg: 0.0,
        beta_deg: beta,
        speed_m_s: 0.5,
        X_N: -1.0,
        Y_N: y,
        Z_N: 0.1,
        K_Nm: 0.01 * y,
        M_Nm: 0.05,
        N_Nm: n,
        sideslip_deg: sideslip,
        s_mm: -5.5,
        drag_N: 1.0,
        converged: true,
        iterations: 100,
        cells: 1000,
        mesh: MeshLevel::Coarse,
        yplus_mean: 20.0,
        pitch_rate_deg_s: 0.0,
        yaw_rate_deg_s: 0.0,
        section: false,
    }
}

#[test]
fn mirror_images_complete_the_grid_with_the_hulls_symmetry() {
    let mut rows = vec![
        row(-30.0, 0.0, 0.25, 0.24),
        row(0.0, 0.0, 0.0, 0.0),
        row(20.0, 0.0, -0.2, -0.16),
        row(-20.0, 0.0, 0.2, 0.16),
    ];
    assert_eq!(
        sweep::mirror_missing(&mut rows),
        1,
        "only beta = -30 lacks its mirror"
    );
    let m = rows.iter().find(|r| r.beta_deg == 30.0).unwrap();
    let o = rows.iter().find(|r| r.beta_deg == -30.0).unwrap();
    assert_eq!((m.Y_N, m.K_Nm, m.N_Nm), (-o.Y_N, -o.K_Nm, -o.N_Nm));
    assert_eq!(
        (m.X_N, m.Z_N, m.M_Nm, m.drag_N),
        (o.X_N, o.Z_N, o.M_Nm, o.drag_N)
    );
    // Twice is once: every row has its mirror now.
    assert_eq!(sweep::mirror_missing(&mut rows), 0);
    assert_eq!(rows.len(), 5);
}

/// 2D sections in a sweep: a manifest key, their own case ids and meshes, a
/// table with a `section` column that the 3D hull's table reader refuses,
/// and no table that mixes them with 3D cases; a section with a bow alpha
/// or a stroke is refused.
#[test]
fn sections_in_sweeps() {
    let m: sweep::Manifest =
        toml::from_str("[defaults]\nsection = true\n[grid]\nbeta_deg = [0, -30]\n").unwrap();
    let pts = m.points(0.5).unwrap();
    assert_eq!(pts.len(), 2);
    assert!(pts.iter().all(|p| p.section && p.id().ends_with("_2d")));
    assert!(pts[0].geometry().ends_with("_2d"));
    let bad: sweep::Manifest = toml::from_str("[[case]]\nsection = true\nalpha_deg = 5\n").unwrap();
    assert!(
        bad.points(0.5)
            .unwrap_err()
            .to_string()
            .contains("2D section")
    );
    let setup = sweep::Setup {
        hull: HullParams::default(),
        rho: 1025.0,
        nu: 1.19e-6,
        np: 1,
        freestream: hugmb_cfd::Freestream::Decaying,
        wall: hugmb_cfd::WallFunction::Nutk,
        lattice: hugmb_cfd::Lattice::Offset,
    };
    assert!(setup.spec(&pts[1]).body.section);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    let write = |p: &Point| {
        let d = sweep::case_dir(out, p);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join(POINT_FILE), serde_json::to_string(p).unwrap()).unwrap();
        sweep::record_result(&d, &fake_result(-200.0, 0.0, 0.0)).unwrap();
    };
    write(&pts[0]);
    let (rows, _) = sweep::collect(out).unwrap();
    let csv = sweep::rows_to_csv(&rows).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",section"));
    let e = hugmb_hydro::table::from_csv(&csv).unwrap_err().to_string();
    assert!(e.contains("2D section"), "{e}");
    let mut p3 = pts[0];
    p3.section = false;
    write(&p3);
    assert!(
        sweep::collect(out)
            .unwrap_err()
            .to_string()
            .contains("separate")
    );
}

/// A warm start's velocity moved by the change of the free stream: every
/// internal vector (uniform or a list) shifted, the count and what follows
/// kept, anything else refused.
#[test]
fn warm_start_shift_moves_every_internal_vector() {
    let d = [0.25, -0.5, 1.0];
    let head = "dimensions [0 1 -1 0 0 0 0];\n\ninternalField   nonuniform List<vector> \n3\n(\n(-0.5 0 0)\n(1e-3 -2.5e-1 4)\n(0 0 0)\n)\n;\n\n";
    let out = sweep::shift_internal(head, d).unwrap();
    assert!(out.starts_with("dimensions [0 1 -1 0 0 0 0];"));
    assert!(
        out.contains("\n3\n(\n(-0.25 -0.5 1)\n(0.251 -0.75 5)\n(0.25 -0.5 1)\n)\n;"),
        "{out}"
    );
    let u = sweep::shift_internal("internalField   uniform (-5e-1 -0e0 -0e0);\n", d).unwrap();
    assert_eq!(u, "internalField   uniform (-0.25 -0.5 1);\n");
    assert!(sweep::shift_internal("internalField   uniform 3;\n", d).is_none());
    assert!(
        sweep::shift_internal(
            "internalField nonuniform List<vector> 2\n(\n(1 2 3)\n)\n",
            d
        )
        .is_none()
    );
}

/// A steady case continued in time: the mesh and the latest iteration's
/// fields become the continuation's time 0, its dictionaries are
/// pimpleFoam's with the steady case's own force functions, the plan is
/// recorded, and what cannot be continued is refused with its reason.
#[test]
fn urans_continuation_of_a_steady_case() {
    use hugmb_cfd::urans::{UransPlan, write_continuation};
    let dir = tempfile::tempdir().unwrap();
    let steady = dir.path().join("steady");
    let mut spec = default_spec(MeshLevel::Coarse);
    spec.inflow.aoa = 0.0;
    spec.write(&steady).unwrap();
    let out = dir.path().join("urans");
    let plan = UransPlan::default();
    // Not meshed yet: refused, naming what to do.
    let e = write_continuation(&steady, &out, &plan)
        .unwrap_err()
        .to_string();
    assert!(e.contains("meshed case"), "{e}");
    // A stand-in for a mesh and for iterations 200 and 400.
    let mesh = steady.join("constant/polyMesh");
    std::fs::create_dir_all(&mesh).unwrap();
    std::fs::write(mesh.join("faces"), "faces").unwrap();
    std::fs::write(steady.join("log.checkMesh"), "    cells:            1234\n").unwrap();
    for it in ["200", "400"] {
        let t = steady.join(it);
        std::fs::create_dir_all(&t).unwrap();
        for f in ["U", "p", "k", "omega", "nut"] {
            std::fs::write(t.join(f), format!("{f} at {it}")).unwrap();
        }
    }
    let e = write_continuation(
        &steady,
        &out,
        &UransPlan {
            average_lengths: 20.0,
            ..plan.clone()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("average_lengths"), "{e}");
    let info = write_continuation(&steady, &out, &plan).unwrap();
    let p = info.transient.as_ref().unwrap();
    assert_eq!(p.from_iteration, 400.0);
    assert!(info.is_transient() && !info.section);
    for f in ["U", "p", "k", "omega", "nut"] {
        let text = std::fs::read_to_string(out.join("0").join(f)).unwrap();
        assert_eq!(text, format!("{f} at 400"));
    }
    assert!(out.join("constant/polyMesh/faces").exists());
    let control = std::fs::read_to_string(out.join("system/controlDict")).unwrap();
    assert!(control.contains("application     pimpleFoam;"));
    assert!(control.contains("adjustTimeStep  yes;"));
    let l_u = info.length / info.inflow.speed;
    let end: f64 = control
        .lines()
        .find_map(|l| l.strip_prefix("endTime"))
        .and_then(|v| v.trim().trim_end_matches(';').parse().ok())
        .unwrap();
    assert!((end - 6.0 * l_u).abs() < 1e-9 * end, "{end}");
    // The steady case's force functions, part by part, carried over.
    let steady_control = std::fs::read_to_string(steady.join("system/controlDict")).unwrap();
    for part in &info.parts {
        let name = format!("forces_{part}");
        assert!(
            steady_control.contains(&name) && control.contains(&name),
            "{name}"
        );
    }
    let schemes = std::fs::read_to_string(out.join("system/fvSchemes")).unwrap();
    assert!(schemes.contains("default backward;"));
    let solution = std::fs::read_to_string(out.join("system/fvSolution")).unwrap();
    assert!(solution.contains("nOuterCorrectors 2;"));
    // The info read back is the one written; a second write is refused.
    assert_eq!(hugmb_cfd::run::case_info(&out).unwrap(), info);
    let e = write_continuation(&steady, &out, &plan)
        .unwrap_err()
        .to_string();
    assert!(e.contains("without a case"), "{e}");
    // A continuation is not continued again.
    let e = write_continuation(&out, &dir.path().join("again"), &plan)
        .unwrap_err()
        .to_string();
    assert!(e.contains("continuation already"), "{e}");
    // A longer run of it: the plan and the end time move, the numerics stay.
    let longer = hugmb_cfd::urans::set_length(&out, 10.0, 4.0).unwrap();
    let p = longer.transient.as_ref().unwrap();
    assert_eq!(
        (p.lengths, p.average_lengths, p.max_co),
        (10.0, 4.0, plan.max_co)
    );
    assert_eq!(hugmb_cfd::run::case_info(&out).unwrap(), longer);
    let control = std::fs::read_to_string(out.join("system/controlDict")).unwrap();
    let end: f64 = control
        .lines()
        .find_map(|l| l.strip_prefix("endTime"))
        .and_then(|v| v.trim().trim_end_matches(';').parse().ok())
        .unwrap();
    assert!((end - 10.0 * l_u).abs() < 1e-9 * end, "{end}");
    let e = hugmb_cfd::urans::set_length(&out, 2.0, 4.0)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("average_lengths"), "{e}");
    let e = hugmb_cfd::urans::set_length(&steady, 10.0, 4.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("continuation in time"), "{e}");
}

/// The mirror lattice: the background block symmetric about y = 0, z as
/// the offset lattice's, the rest of the case unchanged, and the choice
/// recorded in the case's info (left out when offset).
#[test]
fn a_mirror_lattice_is_symmetric_about_the_plane_of_symmetry() {
    let bounds = |spec: &CaseSpec| -> ([f64; 3], [f64; 3], String) {
        let files = spec.files().unwrap();
        let block = &files
            .iter()
            .find(|(p, _)| p.ends_with("blockMeshDict"))
            .unwrap()
            .1;
        let verts: Vec<[f64; 3]> = block
            .lines()
            .filter_map(|l| {
                let t = l.trim();
                let v: Vec<f64> = t
                    .strip_prefix('(')?
                    .strip_suffix(')')?
                    .split_whitespace()
                    .map(|x| x.parse().ok())
                    .collect::<Option<_>>()?;
                (v.len() == 3).then(|| [v[0], v[1], v[2]])
            })
            .collect();
        assert_eq!(verts.len(), 8, "{block}");
        let lo = [0, 1, 2].map(|k| verts.iter().map(|v| v[k]).fold(f64::INFINITY, f64::min));
        let hi = [0, 1, 2].map(|k| verts.iter().map(|v| v[k]).fold(f64::NEG_INFINITY, f64::max));
        let info = files
            .iter()
            .find(|(p, _)| p.ends_with(hugmb_cfd::case::INFO_FILE))
            .unwrap()
            .1
            .clone();
        (lo, hi, info)
    };
    let offset = default_spec(MeshLevel::Medium);
    let mirror = CaseSpec {
        lattice: hugmb_cfd::Lattice::Mirror,
        ..offset.clone()
    };
    let (olo, ohi, oinfo) = bounds(&offset);
    let (mlo, mhi, minfo) = bounds(&mirror);
    // The offset lattice is not symmetric in y; the mirror one is, with the
    // same width and cell count.
    assert!((olo[1] + ohi[1]).abs() > 1e-3);
    assert!((mlo[1] + mhi[1]).abs() < 1e-5, "{mlo:?} {mhi:?}");
    assert!(((mhi[1] - mlo[1]) - (ohi[1] - olo[1])).abs() < 1e-5);
    for k in [0, 2] {
        assert!((mlo[k] - olo[k]).abs() < 1e-9 && (mhi[k] - ohi[k]).abs() < 1e-9);
    }
    assert!(!oinfo.contains("lattice"));
    assert!(minfo.contains("\"lattice\": \"mirror\""), "{minfo}");
    let info: hugmb_cfd::case::CaseInfo = serde_json::from_str(&minfo).unwrap();
    assert_eq!(info.lattice, hugmb_cfd::Lattice::Mirror);
}
