//! hugmb-cfd with OpenFOAM: one draft case end to end (mesh, a short run,
//! parse) and a resumed sweep. Where OpenFOAM is not installed these tests
//! say so and pass, except in CI (CI=true), which installs it and where its
//! absence is a failure.

use hugmb_cfd::case::MeshLevel;
use hugmb_cfd::run::{RunOptions, installation};
use hugmb_cfd::sweep::{self, Event, Point, Setup, SweepOptions};
use hugmb_hydro::HullParams;

fn openfoam() -> bool {
    match installation() {
        Ok(_) => true,
        Err(e) => {
            assert!(
                std::env::var_os("CI").is_none(),
                "CI must have OpenFOAM: {e}"
            );
            eprintln!("skipped: {e}");
            false
        }
    }
}

fn point(aoa: f64, max_iter: u32) -> Point {
    Point {
        aoa_deg: aoa,
        sideslip_deg: 0.0,
        alpha_deg: 0.0,
        beta_deg: 0.0,
        s_mm: 0.0,
        speed_m_s: 0.5,
        pitch_rate_deg_s: 0.0,
        yaw_rate_deg_s: 0.0,
        mesh: MeshLevel::Draft,
        max_iter,
        section: false,
    }
}

fn setup() -> Setup {
    Setup {
        hull: HullParams::default(),
        rho: 1025.0,
        nu: 1.19e-6,
        np: 1,
        freestream: hugmb_cfd::Freestream::Decaying,
        wall: hugmb_cfd::WallFunction::Nutk,
        lattice: hugmb_cfd::Lattice::Offset,
    }
}

/// A sweep of three cases on one mesh, interrupted: the first finished, the
/// second written and stopped before its result, the third not begun. The
/// resumed sweep leaves the first alone (its result untouched), finishes
/// the other two, shares the first one's mesh and warm-starts from it; the
/// loads are finite, the drag positive and the table has three rows.
#[test]
fn resumed_sweep_finishes_without_recomputing() {
    if !openfoam() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    let pts = [point(0.0, 20), point(2.0, 20), point(4.0, 20)];
    let opts = SweepOptions {
        jobs: 1,
        run: RunOptions::default(),
        retry_failed: false,
    };
    let quiet = |_: Event| {};
    let first = sweep::run_sweep(out, &pts[..1], &setup(), &opts, &quiet).unwrap();
    assert_eq!((first.computed, first.failed), (1, 0), "{first:?}");
    let r0 = sweep::case_dir(out, &pts[0]).join(sweep::RESULT_FILE);
    let stamp = std::fs::metadata(&r0).unwrap().modified().unwrap();
    // The second case was written (and would have been running) when the
    // sweep stopped.
    setup()
        .spec(&pts[1])
        .write(&sweep::case_dir(out, &pts[1]))
        .unwrap();
    let events = std::sync::Mutex::new(Vec::new());
    let log = |e: Event| events.lock().unwrap().push(format!("{e:?}"));
    let s = sweep::run_sweep(out, &pts, &setup(), &opts, &log).unwrap();
    assert_eq!((s.already_done, s.computed, s.failed), (1, 2, 0), "{s:?}");
    assert_eq!(std::fs::metadata(&r0).unwrap().modified().unwrap(), stamp);
    let (rows, missing) = sweep::collect(out).unwrap();
    assert_eq!(rows.len(), 3);
    assert!(missing.is_empty());
    for r in &rows {
        assert!(
            r.drag_N > 0.0 && r.X_N.is_finite() && r.Z_N.is_finite(),
            "{r:?}"
        );
        assert_eq!(r.iterations, 20);
    }
    for p in &pts[1..] {
        let text =
            std::fs::read_to_string(sweep::case_dir(out, p).join(sweep::RESULT_FILE)).unwrap();
        let r: hugmb_cfd::CaseResult = serde_json::from_str(&text).unwrap();
        assert!(r.warm_start, "{} not warm-started", p.id());
        assert_eq!(r.cells, rows[0].cells, "the mesh is shared");
    }
    // Lift grows with the angle of attack (Z more negative).
    assert!(rows[0].Z_N > rows[2].Z_N, "{rows:?}");
    // Asked for a stricter test than the cases were judged by (the default),
    // the sweep continues each from its latest iteration (10 more to the
    // new limit), records the new test, and a third sweep leaves them.
    let strict = SweepOptions {
        run: RunOptions {
            window: 100,
            tol: 1e-4,
            max_iter: Some(30),
            ..RunOptions::default()
        },
        ..opts
    };
    let t = sweep::run_sweep(out, &pts, &setup(), &strict, &quiet).unwrap();
    assert_eq!((t.computed, t.tightened, t.failed), (3, 3, 0), "{t:?}");
    for p in &pts {
        let text =
            std::fs::read_to_string(sweep::case_dir(out, p).join(sweep::RESULT_FILE)).unwrap();
        let r: hugmb_cfd::CaseResult = serde_json::from_str(&text).unwrap();
        assert_eq!(r.iterations, 30, "{} continued from 20", p.id());
        assert_eq!(r.criterion, Some(strict.run.criterion()));
        assert!(!r.converged);
    }
    let u = sweep::run_sweep(out, &pts, &setup(), &strict, &quiet).unwrap();
    assert_eq!((u.already_done, u.computed), (3, 0), "{u:?}");
}

/// The 2D overset path end to end on the draft cylinder: mesh (blockMesh,
/// topoSet, setFields, checkMesh), two diameters of travel of
/// overPimpleDyMFoam, the force history parsed (finite, the drag positive
/// and of the order of a cylinder's); then a longer end resumes the run
/// from its written time and the history goes on from there, once each
/// time.
#[test]
fn cylinder_overset_runs_and_resumes() {
    use hugmb_cfd::flow2d::{self, Cylinder2d, UnsteadyOptions, run_unsteady};
    if !openfoam() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path();
    Cylinder2d::new(100.0, MeshLevel::Draft, 2.0)
        .unwrap()
        .write(case)
        .unwrap();
    let opts = UnsteadyOptions {
        stop_when_periodic: false,
        poll: std::time::Duration::from_millis(500),
        ..UnsteadyOptions::default()
    };
    let mut seen = 0.0_f64;
    let (h, steps, _) = run_unsteady(case, &opts, |_| false, &mut |t, _| seen = t).unwrap();
    assert!(steps > 10 && h.len() as u64 == steps, "{steps} steps");
    let last = h.last().unwrap().iter;
    // The solver stops within half a step of the end time.
    assert!((last - 2.0).abs() < 0.05, "ended at {last}");
    assert!(h.iter().all(|s| s.force.iter().all(|v| v.is_finite())));
    let tail = &h[h.len() / 2..];
    let cd = tail.iter().map(|s| s.force[0] / 0.5).sum::<f64>() / tail.len() as f64;
    assert!((0.5..5.0).contains(&cd), "mean drag coefficient {cd}");
    assert!(seen > 0.0, "progress was reported");
    flow2d::set_end(case, 3.0).unwrap();
    let (h2, steps2, _) = run_unsteady(case, &opts, |_| false, &mut |_, _| {}).unwrap();
    assert!(steps2 > 5);
    assert!((h2.last().unwrap().iter - 3.0).abs() < 0.05);
    assert!(
        h2.windows(2).all(|w| w[1].iter > w[0].iter),
        "one sample a time"
    );
    assert_eq!(&h2[..h.len()], &h[..], "the first run's history is kept");
}

/// The free-running section end to end on the draft mesh: the propeller
/// plugin built (or found), the case written and meshed, a fraction of a
/// second of the moving mesh with the body-fixed thrust, the motion parsed
/// (it starts at the set speed, moves forward, and its thrust holds it);
/// then a longer end resumes from the written time, the history going on
/// once each time, and the trajectory and result written.
#[test]
fn free_turn_moves_the_body_and_resumes() {
    use hugmb_cfd::freeturn::{
        self, FreeTurn, FreeTurnOptions, Propulsion, motion_history, run_free_turn,
    };
    if !openfoam() {
        return;
    }
    let plugin = hugmb_cfd::plugin::build(None).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path();
    let spec = FreeTurn {
        hull: HullParams::default(),
        beta: -30f64.to_radians(),
        speed: 0.5,
        mesh: MeshLevel::Draft,
        propulsion: Propulsion::Thrust,
        end_time_s: 0.1,
        rho: 1025.0,
        nu: 1.19e-6,
    };
    spec.write(case, Some(&plugin)).unwrap();
    let opts = FreeTurnOptions {
        stop_when_turned: false,
        poll: std::time::Duration::from_millis(500),
        ..FreeTurnOptions::default()
    };
    let mut seen = 0.0_f64;
    let r = run_free_turn(case, &opts, &mut |t, _| seen = t).unwrap();
    let h = motion_history(case).unwrap();
    assert!(
        r.steps > 5 && r.steps == h.len() as u64,
        "{} steps",
        r.steps
    );
    assert!((r.simulated_s - 0.1).abs() < 0.01, "{}", r.simulated_s);
    let x0 = h[0].position_m[0];
    let last = h.last().unwrap();
    // Forward (+x), at about the set speed: the added mass takes part of
    // it at the impulsive start, the propeller gives it back.
    assert!(last.position_m[0] > x0 + 0.02, "{:?}", last);
    let u = last.body_velocity()[0];
    assert!(u > 0.2 && u < 0.6, "surge {u}");
    // Too short for a turn: nothing fitted, nothing claimed.
    assert!(r.turning_radius_m.is_none() && !r.converged_circle);
    assert!(seen > 0.0, "progress was reported");
    // The impulsive start hands part of the speed to the water at once; the
    // propeller (the plugin's restraint) gives it back.
    assert!(u > h[0].body_velocity()[0] + 0.01, "{u} after {:?}", h[0]);
    freeturn::set_end(case, 0.15).unwrap();
    let r2 = run_free_turn(case, &opts, &mut |_, _| {}).unwrap();
    let h2 = motion_history(case).unwrap();
    assert!(r2.steps_this_run > 2 && (r2.simulated_s - 0.15).abs() < 0.01);
    assert!(
        h2.windows(2).all(|w| w[1].t_s > w[0].t_s),
        "one sample a time"
    );
    let csv = std::fs::read_to_string(case.join(freeturn::TRAJECTORY_FILE)).unwrap();
    // One row every 0.05 s or so, the last step included.
    let rows = csv.lines().count() - 1;
    assert!((3..=6).contains(&rows), "{rows} rows");
    let t_last: f64 = csv
        .lines()
        .last()
        .and_then(|l| l.split(',').next())
        .and_then(|t| t.parse().ok())
        .unwrap();
    assert!((t_last - h2.last().unwrap().t_s).abs() < 1e-5, "{t_last}");
    assert!(case.join(freeturn::RESULT_FILE).is_file());
}

/// The towing-tank validation end to end on a draft mesh for a few
/// iterations (not for numbers): the STL is written and read back through
/// the case writer, the case runs, the record has the speed asked for with
/// a finite positive drag and a viscous share in (0, 1]; run again, the
/// finished case is not recomputed.
#[test]
fn suboff_validation_runs_and_resumes() {
    use hugmb_cfd::suboff::{self, ValidationOptions};
    if !openfoam() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let opts = ValidationOptions {
        mesh: MeshLevel::Draft,
        max_iter: Some(10),
        speed_kn: Some(6.0),
        freestream: Some(hugmb_cfd::Freestream::Sustained),
        ..ValidationOptions::default()
    };
    let v = suboff::run(dir.path(), &opts, &mut |_, _, _| {}).unwrap();
    assert_eq!(v.rows.len(), 1);
    let row = &v.rows[0];
    assert_eq!(row.speed_kn, suboff::TOWING_TANK[0].speed_kn);
    assert!(
        row.computed_n.is_finite() && row.computed_n > 0.0,
        "{row:?}"
    );
    let share = row.viscous_share.unwrap();
    assert!(share > 0.0 && share <= 1.0, "{share}");
    let case = dir.path().join("kn5.92-sustained");
    let tp = std::fs::read_to_string(case.join("constant/turbulenceProperties")).unwrap();
    assert!(tp.contains("decayControl yes"), "{tp}");
    let before = std::fs::read_to_string(case.join(sweep::RESULT_FILE)).unwrap();
    let again = suboff::run(dir.path(), &opts, &mut |_, _, _| panic!("recomputed")).unwrap();
    assert_eq!(again.rows, v.rows);
    assert_eq!(
        std::fs::read_to_string(case.join(sweep::RESULT_FILE)).unwrap(),
        before
    );
    let text = std::fs::read_to_string(dir.path().join(suboff::RESULT_FILE)).unwrap();
    assert!(text.contains("\"wetted_area_m2\""));
}

/// One flat-plate case of the committed study (Spalding's law at the
/// glider's Re and y+ 30, Menter's ambient free stream) run from scratch
/// reproduces its recorded C_F (designs/cfd/plate/plate-study.json:
/// 4.5873e-3) to 1 %, converges, and has its first cell near the y+ it was
/// put at; its local friction falls along the plate; run again, it is read
/// back, not recomputed.
#[test]
fn flat_plate_reproduces_its_recorded_friction() {
    use hugmb_cfd::plate::{self, PlateCase, PlateWall};
    if !openfoam() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let case = PlateCase::new(
        6.7e5,
        30.0,
        PlateWall::Function(hugmb_cfd::WallFunction::Spalding),
        hugmb_cfd::Freestream::Ambient,
    )
    .unwrap();
    let rows = plate::run_study(dir.path(), &[case], &mut |_, _, _| {}).unwrap();
    let r = &rows[0];
    assert!(r.converged, "{r:?}");
    assert!((r.c_f / 4.5873e-3 - 1.0).abs() < 0.01, "C_F {}", r.c_f);
    assert!(
        (20.0..50.0).contains(&r.y_plus_mean),
        "y+ {}",
        r.y_plus_mean
    );
    let aft: Vec<f64> = r
        .local
        .iter()
        .filter(|l| l.x > 0.3)
        .map(|l| l.c_f)
        .collect();
    assert!(aft.windows(2).all(|w| w[1] < w[0]), "{aft:?}");
    let result = dir.path().join(case.name()).join(plate::RESULT_FILE);
    let before = std::fs::read_to_string(&result).unwrap();
    let again = plate::run_study(dir.path(), &[case], &mut |_, _, _| {}).unwrap();
    assert!((again[0].c_f / r.c_f - 1.0).abs() < 1e-12);
    assert_eq!(std::fs::read_to_string(&result).unwrap(), before);
}

/// The SUBOFF hull on its wedge, coarse, at 5.92 kn, run from scratch:
/// its wall resolved (y+ under 2), converged, and its drag and friction
/// those recorded (designs/cfd/suboff/axisymmetric-coarse.json: 84.19 N,
/// 75.53 N) to 1 %.
#[test]
fn axisymmetric_suboff_reproduces_its_recorded_drag() {
    use hugmb_cfd::{axisym, suboff};
    if !openfoam() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let rows = axisym::run(dir.path(), MeshLevel::Coarse, Some(5.92), &mut |_, _, _| {}).unwrap();
    let r = &rows[0];
    assert!(r.converged, "{r:?}");
    assert!(r.y_plus_max < 2.0, "{r:?}");
    assert!((r.computed_n / 84.19 - 1.0).abs() < 0.01, "{r:?}");
    assert!((r.viscous_n / 75.53 - 1.0).abs() < 0.01, "{r:?}");
    // Its wall profile sums to the forces function object's pressure and
    // viscous drag at the same (latest) iteration, whole body (x 72): two
    // routes, the faces' shear and pressure with the mesh's area vectors
    // against OpenFOAM's own integration.
    let case = dir.path().join("kn5.92-coarse");
    let w = hugmb_cfd::wall::wall_profile(&case, 40, None).unwrap();
    assert_eq!((w.kind.as_str(), w.wall.as_str()), ("wedge", "resolved"));
    assert_eq!(w.bins.len(), 40, "every bin has faces");
    assert!(w.bins.windows(2).all(|b| b[1].xi > b[0].xi));
    assert!(w.bins.iter().all(|b| b.y_plus < 2.0), "{w:?}");
    let split = hugmb_cfd::parse::force_split(&case, "forces").unwrap();
    let last = split.iter().rfind(|s| s.0 == w.iteration).unwrap();
    let whole = 360.0 / axisym::WEDGE_DEG;
    let (pressure, viscous) = (whole * last.1[0], whole * last.2[0]);
    assert!(
        (w.friction_n / viscous - 1.0).abs() < 1e-3,
        "{} N from the faces against {viscous} N",
        w.friction_n
    );
    assert!(
        (w.pressure_n - pressure).abs() < 1e-3 * (pressure.abs() + viscous),
        "{} N from the faces against {pressure} N",
        w.pressure_n
    );
    // The wetted area is the hull's (within 1 %) and the friction positive
    // nearly everywhere.
    let area: f64 = w.bins.iter().map(|b| b.area_m2).sum();
    let (wetted, _) = suboff::area_and_volume(4000);
    assert!(
        (area / wetted - 1.0).abs() < 0.01,
        "{area} m^2 against {wetted}"
    );
    assert!(w.bins.iter().filter(|b| b.c_f <= 0.0).count() <= 2, "{w:?}");
    // Asked again, the fields written the first time are read back.
    let again = hugmb_cfd::wall::wall_profile(&case, 40, Some(&["hull".to_string()])).unwrap();
    assert_eq!(again.bins, w.bins);
    let e = hugmb_cfd::wall::wall_profile(&case, 40, Some(&["fin".to_string()])).unwrap_err();
    assert!(e.to_string().contains("hull"), "{e}");
}
