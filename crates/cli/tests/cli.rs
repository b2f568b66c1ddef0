//! End-to-end tests of the `hugmb` binary: every command on the embedded
//! design, JSON fields, files written, and bad input (exit code 2, a message
//! naming the field).

use assert_cmd::Command;
use serde_json::Value;

fn hugmb() -> Command {
    Command::cargo_bin("hugmb").unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = hugmb().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Runs and expects exit code 2 with all `needles` in stderr.
fn fails(args: &[&str], needles: &[&str]) {
    let out = hugmb().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?} should exit 2");
    let err = String::from_utf8_lossy(&out.stderr);
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr lacks {n:?}: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

fn num(v: &Value, k: &str) -> f64 {
    v[k].as_f64()
        .unwrap_or_else(|| panic!("{k} missing in {v}"))
}

#[test]
fn ik_then_fk_through_the_cli() {
    let ik = json(&[
        "ik", "--alpha", "8", "--beta", "-12.5", "--s", "3", "--json",
    ]);
    assert_eq!(ik["in_safe_range"], Value::Bool(true));
    let (t1, t2) = (num(&ik, "theta1_deg"), num(&ik, "theta2_deg"));
    let fk = json(&[
        "fk",
        "--theta1",
        &t1.to_string(),
        "--theta2",
        &t2.to_string(),
        "--s",
        "3",
        "--json",
    ]);
    assert!((num(&fk, "alpha_deg") - 8.0).abs() < 1e-9);
    assert!((num(&fk, "beta_deg") + 12.5).abs() < 1e-9);
    // The planar estimate is there and differs (alpha != 0).
    assert!((num(&fk, "planar_beta_deg") - num(&fk, "beta_deg")).abs() > 1e-4);
    assert!(fk["apex_mm"].as_array().unwrap().len() == 3);
}

#[test]
fn ik_reports_outside_the_safe_range() {
    let ik = json(&["ik", "--alpha", "0", "--beta", "26", "--s", "0", "--json"]);
    assert_eq!(ik["in_safe_range"], Value::Bool(false));
    assert!(ik["phase"].as_str().unwrap().starts_with("II"));
}

#[test]
fn range_json_has_the_paper_keys() {
    let r = json(&["range", "--json"]);
    assert!((num(&r, "dead_center_case1_deg") + 79.2).abs() < 0.05);
    assert!((num(&r, "dead_center_case2_deg") - 128.9).abs() < 0.05);
    assert!((num(&r, "safe_max_deg") - 50.0).abs() < 1e-9);
    let lo = num(&r, "safe_min_deg");
    assert!(lo > -79.2 && lo < 0.0);
    assert!(
        (num(&r, "theta2_safe_max_deg") + lo).abs() < 1e-12,
        "theta2 mirrors theta1"
    );
}

#[test]
fn jacobian_json_shows_the_printed_misprint() {
    let j = json(&["jacobian", "--alpha", "10", "--beta", "15", "--json"]);
    let d = &j["printed_minus_derived"];
    assert!(
        d[0][1].as_f64().unwrap().abs() > 0.1,
        "row 1 of the printed Eq 3-16 is off"
    );
    assert!(d[1][0].as_f64().unwrap().abs() < 1e-9, "row 2 is right");
    assert!(num(&j, "condition_number") >= 1.0);
}

#[test]
fn design_show_names_the_paper_symbols() {
    let d = json(&["design", "show", "--json"]);
    for k in [
        "S_mm", "D0_mm", "L1_mm", "L2_mm", "L3_mm", "L4_mm", "Ls_mm", "s_min_mm", "s_max_mm",
    ] {
        assert!(d[k].is_number(), "{k}");
    }
}

#[test]
fn design_fit_writes_a_loadable_design() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fitted.toml");
    let r = json(&["design", "fit", "--out", out.to_str().unwrap(), "--json"]);
    assert_eq!(r["converged"], Value::Bool(true));
    assert!(r["comparisons"].as_array().unwrap().len() > 15);
    let show = json(&[
        "--design",
        out.to_str().unwrap(),
        "design",
        "show",
        "--json",
    ]);
    let proto = json(&["design", "show", "--json"]);
    assert!((num(&show, "L1_mm") - num(&proto, "L1_mm")).abs() < 1e-4);
}

#[test]
fn tables_print_for_people() {
    for args in [
        vec!["ik", "--alpha", "0", "--beta", "10"],
        vec!["fk", "--theta1", "20", "--theta2", "-10"],
        vec!["jacobian", "--alpha", "0", "--beta", "10"],
        vec!["range"],
        vec!["workspace", "--grid", "21"],
        vec!["design", "show"],
    ] {
        let out = hugmb().args(&args).output().unwrap();
        assert!(out.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stdout).lines().count() > 3,
            "{args:?}"
        );
    }
}

#[test]
fn range_and_workspace_write_their_figures() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().to_str().unwrap();
    hugmb().args(["range", "--out", p]).assert().success();
    hugmb()
        .args(["workspace", "--grid", "31", "--out", p])
        .assert()
        .success();
    for f in [
        "fig16_dead_centre_vs_s.svg",
        "fig16_dead_centre_vs_s.csv",
        "fig22_beta_vs_theta1.svg",
        "fig22_beta_vs_theta1.csv",
        "fig24_beta_vs_s.svg",
        "fig17_apex_position_space.svg",
        "fig18a_apex_sp10mm.svg",
        "fig18b_apex_s0mm.svg",
        "fig18c_apex_sm10mm.svg",
        "attitude_workspace_s0mm.csv",
    ] {
        let path = dir.path().join(f);
        let len = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        assert!(len > 200, "{f} missing or empty");
    }
    let csv = std::fs::read_to_string(dir.path().join("fig22_beta_vs_theta1.csv")).unwrap();
    assert!(csv.starts_with("theta1_deg,beta_alpha0_deg"));
}

#[test]
fn report_writes_html_json_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("rep");
    hugmb()
        .args(["report", "--grid", "31", "--out", p.to_str().unwrap()])
        .assert()
        .success();
    let html = std::fs::read_to_string(p.join("report.html")).unwrap();
    assert!(html.contains("Paper vs ours") && html.contains("fig16_dead_centre_vs_s.svg"));
    let j: Value =
        serde_json::from_str(&std::fs::read_to_string(p.join("report.json")).unwrap()).unwrap();
    assert!(j["facts"].as_array().unwrap().len() > 15);
    assert!(p.join("paper_vs_ours.csv").exists());
    // The first table: every number the paper reports, each with ours, the
    // command, a verdict of the four and the VALIDATION row.
    let pvo = j["paper_vs_ours"].as_array().unwrap();
    assert!(pvo.len() >= 49, "{}", pvo.len());
    for e in pvo {
        for k in [
            "id",
            "paper",
            "ours",
            "unit",
            "command",
            "verdict",
            "validation_row",
        ] {
            assert!(!e[k].is_null(), "{k} missing in {e}");
        }
        let v = e["verdict"].as_str().unwrap();
        assert!(
            ["reproduced", "differs: explained", "input", "not modelled"].contains(&v),
            "{v}"
        );
    }
    let ids: Vec<&str> = pvo.iter().map(|e| e["id"].as_str().unwrap()).collect();
    for must in [
        "hydrodynamics.reynolds_number",
        "turning.min_radius_m",
        "control.rmse_theta1_rate_deg_s",
        "vehicle.max_pitch_angle_deg.with_bow",
    ] {
        assert!(ids.contains(&must), "{must}");
    }
    let first = html.find("Paper vs ours: every number").unwrap();
    assert!(first < html.find("fig16_dead_centre_vs_s.svg").unwrap());
}

#[test]
fn bad_numbers_exit_2_naming_the_flag() {
    fails(
        &["ik", "--alpha", "abc", "--beta", "0"],
        &["--alpha", "not a number"],
    );
    fails(
        &["ik", "--alpha", "NaN", "--beta", "0"],
        &["--alpha", "finite"],
    );
    fails(
        &["ik", "--alpha", "0", "--beta", "inf"],
        &["--beta", "finite"],
    );
    fails(
        &["ik", "--alpha", "500", "--beta", "0"],
        &["--alpha", "[-180, 180]"],
    );
    fails(
        &["ik", "--alpha", "0", "--beta", "0", "--s", "20"],
        &["--s", "[-10, 10] mm"],
    );
    fails(&["fk", "--theta1", "0"], &["--theta2"]);
    fails(&["workspace", "--grid", "1"], &["--grid", "2..=4000"]);
}

#[test]
fn unreachable_poses_exit_2_with_the_miss() {
    fails(
        &["ik", "--alpha", "0", "--beta", "80"],
        &["unreachable", "branch 1", "mm"],
    );
    fails(&["fk", "--theta1", "170", "--theta2", "0"], &["fk"]);
}

#[test]
fn bad_design_files_exit_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let proto = hugmb_design::PROTOTYPE_TOML;
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let unknown = write(
        "u.toml",
        &proto.replace("[mechanism]", "[mechanism]\nL9_mm = 1.0"),
    );
    fails(
        &["--design", &unknown, "range"],
        &["L9_mm", "unknown field"],
    );
    let missing: String = proto
        .lines()
        .filter(|l| !l.starts_with("D0_mm"))
        .map(|l| format!("{l}\n"))
        .collect();
    let missing = write("m.toml", &missing);
    fails(&["--design", &missing, "design", "show"], &["D0_mm"]);
    let neg: String = proto
        .lines()
        .map(|l| {
            if l.starts_with("L1_mm") {
                "L1_mm = -2.0\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let neg = write("n.toml", &neg);
    fails(
        &["--design", &neg, "ik", "--alpha", "0", "--beta", "0"],
        &["mechanism.L1_mm", "(0, 1000]"],
    );
    let garbage = write("g.toml", "this is not toml [");
    fails(&["--design", &garbage, "range"], &["design file"]);
    fails(
        &["--design", "/nonexistent/x.toml", "range"],
        &["cannot read", "/nonexistent/x.toml"],
    );
}

#[test]
fn torque_json_has_the_paper_keys() {
    let j = json(&[
        "torque",
        "--profile",
        "uniform-velocity",
        "--samples",
        "41",
        "--json",
    ]);
    let (r1, r2) = (num(&j, "rmse_M1_Nm"), num(&j, "rmse_M2_Nm"));
    assert!(
        r1 > 0.0 && r1 < 0.05 && r2 > 0.0 && r2 < 0.05,
        "rmse {r1} {r2}"
    );
    assert!(num(&j, "formulations_max_diff_Nm") < 1e-9);
    assert!(
        num(&j, "rmse_printed_M1_Nm") > r1,
        "the printed model is worse"
    );
    assert_eq!(j["samples"].as_array().unwrap().len(), 41);
    for p in ["uniform-acceleration", "fast"] {
        let j = json(&["torque", "--profile", p, "--samples", "21", "--json"]);
        assert!(num(&j, "formulations_max_diff_Nm") < 1e-9, "{p}");
    }
}

#[test]
fn torque_writes_fig29_and_fig30() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().to_str().unwrap();
    hugmb()
        .args(["torque", "--samples", "21", "--out", p])
        .assert()
        .success();
    hugmb()
        .args([
            "torque",
            "--profile",
            "uniform-acceleration",
            "--samples",
            "21",
            "--out",
            p,
        ])
        .assert()
        .success();
    for f in [
        "fig29_torque_uniform_velocity.csv",
        "fig29_torque_uniform_velocity_a_M1.svg",
        "fig29_torque_uniform_velocity_b_M2.svg",
        "fig30_torque_uniform_acceleration_a_M1.svg",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
}

/// The mechanism submerged: a flooded bow displaces only its shell (mass /
/// PLA density) and carries its water, a dry one displaces its whole volume
/// and carries none inside; the water moves the fast move's torques, and a
/// dry bow's buoyancy (about 16 times its weight) raises the static envelope.
#[test]
fn torque_in_water() {
    let j = json(&["torque", "--profile", "fast", "--samples", "41", "--json"]);
    let w = &j["water"];
    assert_eq!(w["bow_flooded"], true);
    let shell = 0.2663 * 1025.0 / 1240.0;
    assert!((num(w, "displaced_mass_kg") - shell).abs() < 1e-3, "{w}");
    assert!(
        num(w, "added_inertia_transverse_kg_m2") > 10.0 * num(w, "bow_inertia_transverse_kg_m2")
    );
    let rc = w["rms_change_Nm"].as_array().unwrap();
    assert!(rc.iter().all(|v| v.as_f64().unwrap() > 1e-3), "{w}");
    assert_eq!(
        j["samples"][0]["exact_water_Nm"].as_array().unwrap().len(),
        2
    );
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("dry.toml");
    std::fs::write(
        &p,
        hugmb_design::PROTOTYPE_TOML.replace("bow_flooded = true", "bow_flooded = false"),
    )
    .unwrap();
    let d = json(&[
        "--design",
        p.to_str().unwrap(),
        "torque",
        "--profile",
        "fast",
        "--samples",
        "41",
        "--json",
    ]);
    let dw = &d["water"];
    assert_eq!(dw["bow_flooded"], false);
    assert!(num(dw, "displaced_mass_kg") > 4.0, "{dw}");
    assert!(num(dw, "added_inertia_transverse_kg_m2") < num(w, "added_inertia_transverse_kg_m2"));
    let peak = |v: &Value| v["envelope_peak_static_Nm"][1].as_f64().unwrap();
    assert!(peak(dw) > 1.5 * peak(w), "{} vs {}", peak(dw), peak(w));
}

#[test]
fn torque_bad_input_exits_2() {
    fails(&["torque", "--mx", "NaN"], &["--mx", "finite"]);
    fails(&["torque", "--profile", "sideways"], &["--profile"]);
    let dir = tempfile::tempdir().unwrap();
    let proto = hugmb_design::PROTOTYPE_TOML;
    let write = |name: &str, text: String| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let neg = write(
        "neg.toml",
        proto.replace("mass_kg = 0.0071", "mass_kg = -0.0071"),
    );
    fails(
        &["--design", &neg, "torque"],
        &["dynamics.crank.mass_kg", "[0, 10]"],
    );
    let bad_i = write(
        "i.toml",
        proto.replace("[0.0, 0.0, 1.905e-3]]", "[0.0, 0.0, -1.905e-3]]"),
    );
    fails(
        &["--design", &bad_i, "torque"],
        &["dynamics.bow.inertia_u_kg_m2", "positive definite"],
    );
    let narrow = write(
        "narrow.toml",
        proto.replace("layout_limit_deg = 50.0", "layout_limit_deg = 40.0"),
    );
    fails(
        &["--design", &narrow, "torque"],
        &["outside the safe drive box"],
    );
    let cut = proto.find("[dynamics]").unwrap();
    let none = write("none.toml", proto[..cut].to_string());
    fails(&["--design", &none, "torque"], &["dynamics"]);
    // The kinematics commands do not need the section.
    hugmb()
        .args(["--design", &none, "range"])
        .assert()
        .success();
}

#[test]
fn control_json_has_the_paper_keys() {
    let j = json(&["control", "--duration", "4", "--json"]);
    let r = num(&j, "rmse_theta1_deg");
    assert!(r > 0.0 && r < 1.0, "rmse {r}");
    assert!(num(&j, "rmse_theta1_rate_deg_s") > 0.0);
    for c in ["smc", "pid"] {
        let j = json(&[
            "control",
            "--controller",
            c,
            "--reference",
            "consistent",
            "--duration",
            "2",
            "--json",
        ]);
        assert!(num(&j, "rmse_theta1_deg").is_finite(), "{c}");
    }
}

#[test]
fn control_and_mode_write_their_figures() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().to_str().unwrap();
    hugmb()
        .args(["control", "--duration", "2", "--out", p])
        .assert()
        .success();
    hugmb()
        .args(["mode", "turning", "--out", p])
        .assert()
        .success();
    for f in [
        "fig21a_theta1_rbfsmc_paper.svg",
        "fig21_tracking_rbfsmc_paper.csv",
        "fig25_turning_mode.svg",
        "fig25_turning_mode.csv",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let m = json(&["mode", "positions", "--json"]);
    assert_eq!(
        num(&m, "phase2_fraction"),
        0.0,
        "the nine positions are Phase I"
    );
}

#[test]
fn control_bad_input_exits_2() {
    fails(&["control", "--duration", "0"], &["--duration", "(0, 20]"]);
    fails(&["control", "--controller", "lqr"], &["--controller"]);
    fails(&["mode", "sideways"], &["sideways"]);
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("c.toml");
    let text = hugmb_design::PROTOTYPE_TOML.replace("[control]\n", "[control]\nbogus = 1\n");
    std::fs::write(&p, text).unwrap();
    fails(&["--design", p.to_str().unwrap(), "control"], &["bogus"]);
    let p2 = dir.path().join("c2.toml");
    let text =
        hugmb_design::PROTOTYPE_TOML.replace("phi = 1.0\ngamma = 0.3", "phi = 0.0\ngamma = 0.3");
    std::fs::write(&p2, text).unwrap();
    fails(
        &["--design", p2.to_str().unwrap(), "control"],
        &["rbf_smc.phi"],
    );
}

#[test]
fn mode_emulation_is_labelled_simulation() {
    let out = hugmb()
        .args(["mode", "turning", "--amplitude", "20", "--emulate"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("SIMULATION, not experiment"));
    let j = json(&[
        "mode",
        "spiraling",
        "--amplitude",
        "20",
        "--emulate",
        "--json",
    ]);
    assert!(j["note"].as_str().unwrap().contains("not an experiment"));
    assert!(num(&j, "static_alpha_error_deg") > 0.0);
    fails(
        &["mode", "turning", "--amplitude", "90"],
        &["--amplitude", "60]"],
    );
}

#[test]
fn hull_exports_stl_and_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let stl = dir.path().join("h.stl");
    let j = json(&[
        "hull",
        "--beta",
        "-15",
        "--s",
        "2",
        "--stl",
        stl.to_str().unwrap(),
        "--json",
    ]);
    assert!((num(&j, "volume_m3") - num(&j, "mesh_volume_m3")).abs() < 0.01 * num(&j, "volume_m3"));
    let text = std::fs::read_to_string(&stl).unwrap();
    assert!(text.starts_with("solid bow"));
    for part in ["bow", "body", "wings", "fin"] {
        assert!(text.contains(&format!("endsolid {part}")), "{part}");
    }
    fails(&["hull", "--beta", "80"], &["unreachable"]);
    let bad = dir.path().join("b.toml");
    std::fs::write(
        &bad,
        hugmb_design::PROTOTYPE_TOML.replace("bow_ratio = 0.125", "bow_ratio = 1.5"),
    )
    .unwrap();
    fails(
        &["--design", bad.to_str().unwrap(), "hull"],
        &["bow_ratio", "(0, 1)"],
    );
}

#[test]
fn hydro_sweeps_fits_and_reads_tables() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().to_str().unwrap();
    let j = json(&["hydro", "--out", p, "--json"]);
    assert!(num(&j["yaw_fit"], "per_beta_deg") < 0.0);
    assert!(
        j["bow_moment_about_u_at_30deg_Nm"]["about_y0_beta"]
            .as_f64()
            .unwrap()
            > 0.1
    );
    for f in [
        "fig5_coefficients.csv",
        "fig5b_yaw_moment_vs_beta.svg",
        "fig5d_pitch_moment_vs_alpha.svg",
        "fig5f_lift_to_drag_vs_beta.svg",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let table = dir.path().join("fig5_coefficients.csv");
    let t = json(&["hydro", "--table", table.to_str().unwrap(), "--json"]);
    assert!((num(&t["yaw_fit"], "per_beta_deg") - num(&j["yaw_fit"], "per_beta_deg")).abs() < 1e-9);
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "aoa_deg,alpha_deg\n1,2\n").unwrap();
    fails(&["hydro", "--table", bad.to_str().unwrap()], &["--table"]);
    fails(&["hydro", "--speed", "0"], &["--speed"]);
}

#[test]
fn vehicle_turn_and_depth_hold_json_have_the_issue_keys() {
    let t = json(&[
        "vehicle",
        "turn",
        "--beta",
        "-20",
        "--duration",
        "120",
        "--dt",
        "0.05",
        "--json",
    ]);
    let r = num(&t, "turning_radius_m");
    // A turn (not a straight run): the CFD table gives about 37 m at -20 deg (docs/VALIDATION.md, session 11).
    assert!(r > 1.0 && r < 200.0, "{r}");
    assert_eq!(num(&t["turn"], "turning_radius_m"), r);
    assert_eq!(num(&t["turn"], "beta_deg"), -20.0);
    // Every vehicle JSON says which frame its numbers are in.
    let frames = t["frames"].as_str().unwrap();
    assert!(frames.contains("over the ground") && frames.contains("through the water"));
    let d = json(&[
        "vehicle",
        "depth-hold",
        "--duration",
        "120",
        "--dt",
        "0.05",
        "--json",
    ]);
    let e = num(&d, "max_depth_error_m");
    assert!((0.0..0.5).contains(&e), "{e}");
    assert_eq!(num(&d, "duration_s"), 120.0);
    let m = json(&[
        "vehicle",
        "depth-hold",
        "--margin",
        "--duration",
        "70",
        "--dt",
        "0.1",
        "--json",
    ]);
    let cases = m["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 16);
    // More mistrim, more error (at the same noise).
    let at = |t: f64| {
        cases
            .iter()
            .find(|c| {
                c["trim_error_kg"] == t && c["depth_noise_m"] == 0.0 && c["current_down_m_s"] == 0.0
            })
            .map(|c| num(c, "max_depth_error_m"))
            .unwrap()
    };
    assert!(at(0.2) > at(0.05));
}

#[test]
fn vehicle_commands_write_their_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    hugmb()
        .args([
            "vehicle",
            "spiral",
            "--duration",
            "60",
            "--dt",
            "0.05",
            "--out",
            out,
        ])
        .assert()
        .success();
    hugmb()
        .args(["vehicle", "glide", "--dt", "0.05", "--out", out])
        .assert()
        .success();
    for f in [
        "vehicle_spiral.csv",
        "vehicle_spiral_plan.svg",
        "vehicle_spiral_attitude.svg",
        "vehicle_glide_pitch_vs_alpha.svg",
        "vehicle_glide_legs.csv",
    ] {
        let p = dir.path().join(f);
        assert!(
            std::fs::metadata(&p)
                .map(|m| m.len() > 100)
                .unwrap_or(false),
            "{f}"
        );
    }
    let csv = std::fs::read_to_string(dir.path().join("vehicle_spiral.csv")).unwrap();
    assert!(csv.starts_with("t_s,north_m,east_m,depth_m,roll_deg,pitch_deg"));
}

#[test]
fn vehicle_bad_input_exits_2() {
    fails(
        &["vehicle", "turn", "--beta", "40"],
        &["vehicle", "out of the mechanism's reach", "beta = 40.00"],
    );
    fails(
        &["vehicle", "turn", "--dt", "0"],
        &["--dt", "[0.0001, 0.5]"],
    );
    fails(&["vehicle", "turn", "--speed", "nan"], &["--speed"]);
    fails(
        &["vehicle", "depth-hold", "--trim-error", "3"],
        &["trim_error_kg"],
    );
    fails(
        &["vehicle", "depth-hold", "--depth", "0.5"],
        &["--depth", "[1, 1000]"],
    );
    let dir = tempfile::tempdir().unwrap();
    let proto = hugmb_design::PROTOTYPE_TOML;
    let bad = dir.path().join("v.toml");
    std::fs::write(
        &bad,
        proto.replace("ballast_bg_m = 0.005", "ballast_bg_m = -0.005"),
    )
    .unwrap();
    fails(
        &["--design", bad.to_str().unwrap(), "vehicle", "turn"],
        &["vehicle", "ballast_bg_m"],
    );
    let bad = dir.path().join("l.toml");
    std::fs::write(&bad, proto.replace("length_m = 1.6", "length_m = -1.6")).unwrap();
    fails(
        &["--design", bad.to_str().unwrap(), "vehicle", "depth-hold"],
        &["hull.length_m", "(0, 10]"],
    );
    let bad = dir.path().join("h.toml");
    std::fs::write(&bad, proto.replace("bow_ratio = 0.125", "bow_ratio = 1.5")).unwrap();
    fails(
        &["--design", bad.to_str().unwrap(), "vehicle", "turn"],
        &["bow_ratio"],
    );
}

/// The project's own recorded vehicle numbers (tests/golden/vehicle.json),
/// not the paper's: the radius at beta = -30 deg and 0.5 m/s, the bow-ratio
/// radii and the 1200 s depth hold's worst error, to 0.1 %. A change of the
/// physics that moves them re-records the file (`HUGMB_BLESS=1 cargo test
/// -p hugmb --test cli golden`) and says why in docs/VALIDATION.md; the
/// comparison with the paper's 3.616 m and 0.1 m lives in the report.
/// The physics checked alongside: every radius finite, and every bow ratio
/// at -30 deg turning tighter than the default bow at -10 deg. (Neither 1/R
/// linear in beta nor radii falling with the bow ratio hold any more: near
/// beta = -30 deg the yaw rate takes the fin past stall and the turn has a
/// fin-attached and a fin-stalled branch, see docs/VALIDATION.md.)
#[test]
fn vehicle_numbers_match_the_recorded_golden_file() {
    let s = json(&[
        "vehicle",
        "sweep",
        "--dt",
        "0.05",
        "--duration",
        "240",
        "--json",
    ]);
    let r30 = s["beta"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["beta_deg"].as_f64().unwrap().round() == -30.0)
        .map(|t| num(t, "turning_radius_m"))
        .unwrap();
    assert!(r30.is_finite() && r30 > 0.0, "{r30}");
    let ratio: Vec<f64> = s["bow_ratio"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| num(&t["turn"], "turning_radius_m"))
        .collect();
    let r10 = s["beta"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["beta_deg"].as_f64().unwrap().round() == -10.0)
        .map(|t| num(t, "turning_radius_m"))
        .unwrap();
    assert!(
        ratio.iter().all(|r| r.is_finite() && *r > 0.0 && *r < r10),
        "{ratio:?} against {r10}"
    );
    let d = json(&["vehicle", "depth-hold", "--dt", "0.05", "--json"]);
    assert_eq!(num(&d, "duration_s"), 1200.0);
    let now = serde_json::json!({
        "turning_radius_m_beta_minus30_dt0.05_240s": r30,
        "turning_radius_m_vs_bow_ratio": ratio,
        "depth_hold_max_error_m_dt0.05": num(&d, "max_depth_error_m"),
    });
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/vehicle.json");
    if std::env::var_os("HUGMB_BLESS").is_some() {
        std::fs::write(&path, serde_json::to_string_pretty(&now).unwrap() + "\n").unwrap();
    }
    let rec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-3 * b.abs().max(1e-9);
    for key in [
        "turning_radius_m_beta_minus30_dt0.05_240s",
        "depth_hold_max_error_m_dt0.05",
    ] {
        let (a, b) = (num(&now, key), num(&rec, key));
        assert!(close(a, b), "{key}: now {a}, recorded {b}");
    }
    let rr: Vec<f64> = rec["turning_radius_m_vs_bow_ratio"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(rr.len(), ratio.len());
    for (a, b) in ratio.iter().zip(&rr) {
        assert!(close(*a, *b), "bow-ratio radius now {a}, recorded {b}");
    }
}

#[test]
fn vehicle_stability_says_which_hull_is_stable() {
    let s = json(&["vehicle", "stability", "--json"]);
    let runs = s["straight_run"].as_array().unwrap();
    assert_eq!(runs.len(), 4);
    assert!(runs.iter().all(|r| r["stable"] == true), "{s}");
    let dir = tempfile::tempdir().unwrap();
    let no_fin = dir.path().join("nofin.toml");
    std::fs::write(
        &no_fin,
        hugmb_design::PROTOTYPE_TOML.replace("fin_height_m = 0.2", "fin_height_m = 0.0"),
    )
    .unwrap();
    let s = json(&[
        "--design",
        no_fin.to_str().unwrap(),
        "vehicle",
        "stability",
        "--speed",
        "0.5",
        "--json",
    ]);
    let r = &s["straight_run"][0];
    assert_eq!(r["stable"], false);
    assert!(num(r, "max_real_part") > 0.0);
}

#[test]
fn vehicle_reads_a_coefficient_table() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    hugmb().args(["hydro", "--out", out]).assert().success();
    let table = dir.path().join("fig5_coefficients.csv");
    let args = [
        "vehicle",
        "--hydro",
        "model",
        "turn",
        "--beta",
        "-20",
        "--duration",
        "100",
        "--dt",
        "0.05",
        "--json",
    ];
    let p = json(&args);
    assert_eq!(p["hydro"], "model");
    assert!(p.get("hydro_table").is_none(), "{p}");
    let plain = num(&p, "turning_radius_m");
    // By default the default hull flies on the committed CFD table.
    let default: Vec<&str> = ["vehicle"]
        .into_iter()
        .chain(args[3..].iter().copied())
        .collect();
    let c = json(&default);
    assert_eq!(c["hydro"], "cfd");
    // ... and says which table, with its wall law.
    let source = c["hydro_table"].as_str().unwrap();
    assert!(
        source.contains("default-table-spalding.csv") && source.contains("Spalding"),
        "{source}"
    );
    // -20 and -30 deg are on the table's grid (beta -30..30 deg); a bow
    // alpha of 15 deg is not (alpha -10..10 deg), and says so.
    assert_eq!(c["outside_cfd_table"], false);
    let edge = json(&[
        "vehicle",
        "turn",
        "--beta",
        "-30",
        "--duration",
        "20",
        "--dt",
        "0.05",
        "--json",
    ]);
    assert_eq!(edge["outside_cfd_table"], false);
    let far = json(&[
        "vehicle",
        "turn",
        "--alpha",
        "15",
        "--beta",
        "-10",
        "--duration",
        "20",
        "--dt",
        "0.05",
        "--json",
    ]);
    assert_eq!(far["outside_cfd_table"], true);
    assert!(num(&c, "turning_radius_m") != plain);
    // Another hull has no committed table: --hydro cfd says so.
    let bad = dir.path().join("other.toml");
    let proto = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../designs/prototype.toml"
    ))
    .unwrap();
    std::fs::write(&bad, proto.replace("diameter_m = 0.2", "diameter_m = 0.22")).unwrap();
    fails(
        &[
            "--design",
            bad.to_str().unwrap(),
            "vehicle",
            "--hydro",
            "cfd",
            "turn",
            "--duration",
            "10",
        ],
        &["--hydro", "--table"],
    );
    let mut with: Vec<&str> = args.to_vec();
    with.extend(["--table", table.to_str().unwrap()]);
    // The default model's own table corrects nothing.
    let same = num(&json(&with), "turning_radius_m");
    assert!((same - plain).abs() < 1e-6 * plain, "{same} vs {plain}");
    // A table that is not a full grid is refused, naming the gap.
    let text = std::fs::read_to_string(&table).unwrap();
    let cut: String = text
        .lines()
        .enumerate()
        .filter(|(k, _)| *k != 2)
        .map(|(_, l)| format!("{l}\n"))
        .collect();
    let bad = dir.path().join("cut.csv");
    std::fs::write(&bad, cut).unwrap();
    fails(
        &["vehicle", "--table", bad.to_str().unwrap(), "turn"],
        &["coefficient table", "rows"],
    );
}

/// `[hull] bow_flooded`: a dry bow is accepted and says so; a value that is
/// not a boolean is refused naming the key.
#[test]
fn bow_flooded_key() {
    let dir = tempfile::tempdir().unwrap();
    let proto = hugmb_design::PROTOTYPE_TOML;
    let dry = dir.path().join("dry.toml");
    std::fs::write(
        &dry,
        proto.replace("bow_flooded = true", "bow_flooded = false"),
    )
    .unwrap();
    let j = json(&["--design", dry.to_str().unwrap(), "hydro", "--json"]);
    assert_eq!(j["bow_flooded"], false);
    assert!(num(&j, "dry_bow_buoyancy_moment_about_u_at_30deg_Nm") > 1.0);
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        proto.replace("bow_flooded = true", "bow_flooded = \"yes\""),
    )
    .unwrap();
    fails(
        &["--design", bad.to_str().unwrap(), "hydro"],
        &["bow_flooded"],
    );
}

/// `hugmb cfd`: a case is written (no OpenFOAM needed) with the flow from
/// the JSON; bad input exits 2 naming the field or the step.
#[test]
fn cfd_case_and_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case");
    let j = json(&[
        "cfd",
        "case",
        "--aoa",
        "3",
        "--beta",
        "-20",
        "--mesh",
        "draft",
        "--out",
        case.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(j["mesh"], "draft");
    assert!(num(&j, "reynolds") > 6e5 && num(&j, "reynolds") < 7e5);
    assert!(case.join("system/snappyHexMeshDict").exists());
    assert!(case.join("constant/triSurface/hull.stl").exists());
    fails(&["cfd", "case", "--speed", "0", "--out", "x"], &["--speed"]);
    fails(
        &["cfd", "case", "--beta", "80", "--out", "x"],
        &["beta = 80"],
    );
    let m = dir.path().join("m.toml");
    std::fs::write(&m, "[[case]]\naoa = 3\n").unwrap();
    fails(
        &["cfd", "sweep", m.to_str().unwrap(), "--out", "x"],
        &["aoa"],
    );
    std::fs::write(&m, "[[case]]\nbeta_deg = 85\n").unwrap();
    fails(
        &["cfd", "slurm", m.to_str().unwrap(), "--out", "x"],
        &["beta"],
    );
    // The convergence test's window and tolerance, named with their ranges.
    fails(
        &[
            "cfd",
            "sweep",
            m.to_str().unwrap(),
            "--out",
            "x",
            "--tol",
            "0",
        ],
        &["--tol", "(0, 1)"],
    );
    fails(
        &["cfd", "run", "x", "--window", "1"],
        &["--window", "2..=10000"],
    );
    fails(&["cfd", "run", "x", "--tol", "-0.1"], &["--tol", "(0, 1)"]);
    // A continuation in time: of a meshed steady case only, into a folder
    // without another case, with a plan in range.
    let c = case.to_str().unwrap();
    let u = dir.path().join("urans");
    let u = u.to_str().unwrap();
    fails(
        &["cfd", "urans", c, "--out", u],
        &["meshed case", "hugmb cfd run"],
    );
    fails(&["cfd", "urans", c, "--out", c], &["--out", "steady case"]);
    fails(
        &["cfd", "urans", c, "--out", u, "--max-co", "50"],
        &["--max-co", "(0, 20]"],
    );
    fails(
        &["cfd", "urans", c, "--out", u, "--lengths", "2"],
        &["average_lengths = 3", "at most the run"],
    );
    fails(
        &["cfd", "urans", c, "--out", u, "--outer", "0"],
        &["--outer", "1..=20"],
    );
    // A wall profile of a folder that is no case names what it needs.
    fails(
        &["cfd", "wall", dir.path().to_str().unwrap()],
        &["hugmb-case.json", "hugmb-axisym.json"],
    );
    fails(&["cfd", "wall", "x", "--bins", "1"], &["--bins", "2..=200"]);
    let stl = dir.path().join("open.stl");
    std::fs::write(
        &stl,
        "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n",
    )
    .unwrap();
    fails(
        &[
            "cfd",
            "case",
            "--stl",
            stl.to_str().unwrap(),
            "--length-m",
            "1",
            "--ref-area-m2",
            "0.1",
            "--out",
            "x",
        ],
        &["solid x", "used 1 times"],
    );
    fails(
        &[
            "cfd",
            "collect",
            dir.path().to_str().unwrap(),
            "--out",
            "t.csv",
        ],
        &["cases"],
    );
    // A 2D section: written with its slab, and refused out of its plane.
    let sec = dir.path().join("sec");
    let j = json(&[
        "cfd",
        "case",
        "--section",
        "--beta",
        "-30",
        "--out",
        sec.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(j["section"], true);
    assert_eq!(j["application"], "pimpleFoam");
    assert!(sec.join("mesh3d/system/snappyHexMeshDict").exists());
    // Its field drawn from a foamToVTK file (here two cells written by hand).
    let vtk = sec.join("VTK/sec_3");
    std::fs::create_dir_all(&vtk).unwrap();
    std::fs::write(
        vtk.join("internal.vtu"),
        "<!-- x -->\n<!-- case='sec' time='2' -->\n\
         <DataArray Name='TimeValue' format='ascii'>\n2\n</DataArray>\n\
         <DataArray Name='Points' NumberOfComponents='3' format='ascii'>\n\
         -1 -0.1 0 -0.9 -0.1 0 -0.9 0.1 0 -1 0.1 0 -1 -0.1 -1 -0.9 -0.1 -1 -0.9 0.1 -1 -1 0.1 -1\n</DataArray>\n\
         <DataArray Name='connectivity' format='ascii'>\n0 1 2 3 4 5 6 7\n</DataArray>\n\
         <DataArray Name='offsets' format='ascii'>\n8\n</DataArray>\n\
         <CellData>\n<DataArray Name='p' format='ascii'>\n0.0625\n</DataArray>\n</CellData>\n",
    )
    .unwrap();
    let grid = sec.join("grid.csv");
    let out = hugmb()
        .args([
            "cfd",
            "field",
            sec.to_str().unwrap(),
            "--csv",
            grid.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(sec.join("field-p.svg")).unwrap();
    assert!(svg.contains("<rect") && svg.contains("Cp"));
    let csv = std::fs::read_to_string(&grid).unwrap();
    assert_eq!(csv.lines().count(), 320 * 220 + 1);
    // p / rho = 0.0625 at 0.5 m/s is Cp = 0.5, where the cell is.
    assert!(csv.lines().any(|l| l.ends_with(",0.50000")));
    fails(&["cfd", "field", case.to_str().unwrap()], &["2D section"]);
    fails(
        &["cfd", "case", "--section", "--aoa", "3", "--out", "x"],
        &["aoa_deg", "2D section"],
    );
    fails(
        &["cfd", "case", "--section", "--alpha", "5", "--out", "x"],
        &["--alpha", "2D section"],
    );
    // The cylinder validation refuses what it cannot compute, and a folder
    // that holds another case (before running anything).
    fails(
        &["cfd", "cylinder", "--re", "300", "--out", "x"],
        &["--re", "300", "[50, 180]"],
    );
    fails(
        &["cfd", "cylinder", "--end", "0", "--out", "x"],
        &["--end", "(0, 2000]"],
    );
    let cyl = dir.path().join("cyl");
    hugmb_cfd::flow2d::Cylinder2d::new(100.0, hugmb_cfd::MeshLevel::Draft, 10.0)
        .unwrap()
        .write(&cyl)
        .unwrap();
    fails(
        &[
            "cfd",
            "cylinder",
            "--re",
            "120",
            "--mesh",
            "draft",
            "--out",
            cyl.to_str().unwrap(),
        ],
        &["--out", "Re = 100", "mesh draft"],
    );
    // A folder holding something else is left alone.
    fails(
        &["cfd", "cylinder", "--out", case.to_str().unwrap()],
        &["--out", "left untouched"],
    );
    assert!(case.join("system/snappyHexMeshDict").exists());
    // A case of an STL body may be towed faster than the glider flies, to
    // the case writer's 20 m/s.
    fails(
        &["cfd", "case", "--speed", "25", "--out", "x"],
        &["--speed", "20"],
    );
    fails(
        &["cfd", "case", "--wall-function", "magic", "--out", "x"],
        &["--wall-function", "nutk", "spalding"],
    );
    // The towing-tank validation refuses a speed out of range and a folder
    // holding something else.
    fails(
        &["cfd", "suboff", "--speed-kn", "0", "--out", "x"],
        &["--speed-kn", "knots"],
    );
    fails(
        &["cfd", "suboff", "--speed-kn", "-3", "--out", "x"],
        &["--speed-kn", "knots"],
    );
    fails(
        &["cfd", "suboff", "--out", case.to_str().unwrap()],
        &["out", "left untouched"],
    );
    // The axisymmetric, wall-resolved validation has no draft level and
    // holds its own free stream.
    fails(
        &[
            "cfd",
            "suboff",
            "--axisymmetric",
            "--mesh",
            "draft",
            "--out",
            "x",
        ],
        &["mesh = draft", "coarse, medium or fine"],
    );
    fails(
        &[
            "cfd",
            "suboff",
            "--axisymmetric",
            "--freestream",
            "decaying",
            "--out",
            "x",
        ],
        &["--axisymmetric", "--freestream"],
    );
    // The flat plate refuses a laminar Re, a resolved wall at a wall
    // function's y+, half a case, and a folder holding something else.
    fn plate<'a>(re: &'a str, yp: &'a str, wall: &'a str) -> Vec<&'a str> {
        vec![
            "cfd",
            "plate",
            "--reynolds",
            re,
            "--y-plus",
            yp,
            "--wall",
            wall,
            "--out",
            "x",
        ]
    }
    fails(
        &plate("1e3", "1", "resolved"),
        &["reynolds = 1000", "[1e5, 1e9]"],
    );
    fails(
        &plate("1e6", "30", "resolved"),
        &["y_plus = 30", "at most 2"],
    );
    fails(&plate("1e6", "-5", "nutk"), &["y_plus = -5", "(0, 500]"]);
    fails(
        &["cfd", "plate", "--reynolds", "1e6", "--out", "x"],
        &["--y-plus", "--wall"],
    );
    fails(
        &["cfd", "plate", "--out", case.to_str().unwrap()],
        &["out", "left untouched"],
    );
    // (run from the crate's folder: nothing was written there)
    assert!(
        !std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("x")
            .exists()
    );
    // The free turn refuses what it cannot compute before writing anything,
    // and a folder holding another case; a case without propulsion needs no
    // plugin and is written, then refused when asked for another beta.
    fails(
        &["cfd", "free-turn", "--bow-ratio", "0.7", "--out", "x"],
        &["--bow-ratio", "0.7"],
    );
    fails(
        &["cfd", "free-turn", "--speed", "0", "--out", "x"],
        &["--speed"],
    );
    fails(
        &["cfd", "free-turn", "--propulsion", "oars", "--out", "x"],
        &["--propulsion", "thrust", "none"],
    );
    fails(
        &["cfd", "free-turn", "--beta", "-60", "--out", "x"],
        &["beta"],
    );
    fails(
        &["cfd", "free-turn", "--out", case.to_str().unwrap()],
        &["--out", "left untouched"],
    );
    let ft = dir.path().join("ft");
    hugmb_cfd::freeturn::FreeTurn {
        hull: hugmb_hydro::HullParams::default(),
        beta: -20f64.to_radians(),
        speed: 0.5,
        mesh: hugmb_cfd::MeshLevel::Draft,
        propulsion: hugmb_cfd::freeturn::Propulsion::None,
        end_time_s: 1.0,
        rho: 1025.0,
        nu: 1.19e-6,
    }
    .write(&ft, None)
    .unwrap();
    fails(
        &[
            "cfd",
            "free-turn",
            "--beta",
            "-10",
            "--mesh",
            "draft",
            "--propulsion",
            "none",
            "--out",
            ft.to_str().unwrap(),
        ],
        &["--out", "beta -20 deg", "propulsion none"],
    );
    // A free turn for a cluster: the case and its job, nothing run; the
    // job resumes this case with the same flags.
    let fs = dir.path().join("ft-slurm");
    let out = hugmb()
        .args([
            "cfd",
            "free-turn",
            "--beta",
            "-20",
            "--mesh",
            "draft",
            "--propulsion",
            "none",
            "--end",
            "5",
            "--np",
            "4",
            "--slurm",
            "--out",
            fs.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let job = std::fs::read_to_string(fs.join("job.sh")).unwrap();
    for needle in [
        "#SBATCH --ntasks=4",
        "--beta=-20 --speed=0.5 --mesh=draft --propulsion=none --end=5",
        "--out . --json",
    ] {
        assert!(job.contains(needle), "job.sh lacks {needle:?}: {job}");
    }
    assert!(fs.join("hugmb-freeturn.json").exists());
    assert!(!fs.join("log.pimpleFoam").exists());
    // A Slurm export writes the array and its collect step.
    std::fs::write(&m, "[grid]\naoa_deg = [0, 3]\n").unwrap();
    let sl = dir.path().join("slurm");
    let out = hugmb()
        .args([
            "cfd",
            "slurm",
            m.to_str().unwrap(),
            "--out",
            sl.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let job = std::fs::read_to_string(sl.join("job.sh")).unwrap();
    assert!(job.contains("#SBATCH --array=0-1") && job.contains("hugmb cfd run"));
    assert_eq!(
        std::fs::read_to_string(sl.join("cases.txt"))
            .unwrap()
            .lines()
            .count(),
        2
    );
}

/// Issue 11's hostile inputs, each refused with exit 2 within a few seconds
/// (the debug build), naming the right key or flag and the range checked.
#[test]
fn hostile_inputs_are_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let proto = hugmb_design::PROTOTYPE_TOML;
    let with = |name: &str, from: &str, to: &str| {
        assert!(proto.contains(from), "{from}");
        let p = dir.path().join(name);
        std::fs::write(&p, proto.replacen(from, to, 1)).unwrap();
        p.to_str().unwrap().to_string()
    };
    let timed = |args: &[&str], needles: &[&str]| {
        let t = std::time::Instant::now();
        fails(args, needles);
        assert!(
            t.elapsed().as_secs_f64() < 5.0,
            "{args:?} took {:?}",
            t.elapsed()
        );
    };
    // Design keys (refused at load, before any command runs).
    for (from, to, key, range) in [
        (
            "torque_max_nm = 2.0",
            "torque_max_nm = -1",
            "control.servo.torque_max_nm",
            "(0, 100]",
        ),
        (
            "torque_max_nm = 2.0",
            "torque_max_nm = nan",
            "control.servo.torque_max_nm",
            "(0, 100]",
        ),
        (
            "rate_hz = 1000.0",
            "rate_hz = 9223372036854775807",
            "control.rate_hz",
            "[1, 20000]",
        ),
        (
            "rate_hz = 1000.0",
            "rate_hz = 1e9",
            "control.rate_hz",
            "[1, 20000]",
        ),
        (
            "substeps = 4",
            "substeps = 100000000",
            "control.substeps",
            "[1, 64]",
        ),
        (
            "com_mm = 22.7",
            "com_mm = 1e300",
            "dynamics.crank.com_mm",
            "[0, 1000]",
        ),
        (
            "com_mm = 22.7",
            "com_mm = 500",
            "dynamics.crank.com_mm",
            "inside the crank",
        ),
        (
            "mass_kg = 0.2663",
            "mass_kg = 1e300",
            "dynamics.bow.mass_kg",
            "[0, 100]",
        ),
        (
            "water_density_kg_m3 = 1025.0",
            "water_density_kg_m3 = 1e300",
            "hull.water_density_kg_m3",
            "[950, 1100]",
        ),
        (
            "water_density_kg_m3 = 1025.0",
            "water_density_kg_m3 = 0",
            "hull.water_density_kg_m3",
            "[950, 1100]",
        ),
        (
            "water_density_kg_m3 = 1025.0",
            "water_density_kg_m3 = 1e-6",
            "hull.water_density_kg_m3",
            "[950, 1100]",
        ),
        (
            "ballast_bg_m = 0.005",
            "ballast_bg_m = 9.2e18",
            "vehicle.ballast_bg_m",
            "(0, 1]",
        ),
        (
            "ballast_bg_m = 0.005",
            "ballast_bg_m = 0.15",
            "vehicle.ballast_bg_m",
            "inside the hull",
        ),
        (
            "dropout = 0.001",
            "dropout = 1.5",
            "control.sensor.dropout",
            "[0, 1)",
        ),
        (
            "Ls_mm = 200.0",
            "Ls_mm = 1e300",
            "mechanism.Ls_mm",
            "(0, 5000]",
        ),
        (
            "speed_max_deg_s",
            "speed_max_deg_s = nan\n#",
            "control.servo.speed_max_deg_s",
            "(0, 100000]",
        ),
        (
            "lag_s = 0.001",
            "lag_s = nan",
            "control.servo.lag_s",
            "[0, 1]",
        ),
        (
            "resolution_deg",
            "resolution_deg = nan\n#",
            "control.sensor.resolution_deg",
            "[0, 10]",
        ),
        (
            "inertia_kg_m2 = 0.0\nc = 60.0",
            "inertia_kg_m2 = nan\nc = 60.0",
            "control.rbf_smc.inertia_kg_m2",
            "[0, 1]",
        ),
        (
            "omega_rad_s = 60.0",
            "omega_rad_s = nan",
            "control.pid.omega_rad_s",
            "(0, 10000]",
        ),
    ] {
        let p = with("h.toml", from, to);
        timed(
            &["--design", &p, "control", "--duration", "1"],
            &[key, range],
        );
    }
    // The message echoes 1e308, not 309 digits.
    let p = with("big.toml", "Ls_mm = 200.0", "Ls_mm = 1e308");
    timed(&["--design", &p, "range"], &["mechanism.Ls_mm = 1e308 "]);
    // Bounded work.
    timed(
        &["vehicle", "turn", "--dt", "1e-9"],
        &["--dt", "[0.0001, 0.5]"],
    );
    timed(
        &[
            "vehicle",
            "depth-hold",
            "--dt",
            "0.0001",
            "--duration",
            "100000",
        ],
        &["--duration", "--dt", "steps"],
    );
    let p = with(
        "fast.toml",
        "rate_hz = 1000.0\nsubsteps = 4",
        "rate_hz = 20000.0\nsubsteps = 64",
    );
    timed(
        &["--design", &p, "control", "--duration", "20"],
        &["control.rate_hz", "control.substeps", "plant steps"],
    );
    timed(
        &["--design", "/dev/zero", "range"],
        &["/dev/zero", "not a regular file"],
    );
    // Undefined figures are refused, not printed as null.
    timed(
        &["vehicle", "turn", "--duration", "0.03", "--json"],
        &["--duration", "too short"],
    );
    timed(
        &["vehicle", "depth-hold", "--duration", "5", "--json"],
        &["--duration", "60 s"],
    );
    timed(
        &["vehicle", "turn", "--duration", "0.01"],
        &["--duration", "longer than the time step"],
    );
    let p = dir.path().join("nan.csv");
    let table = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../designs/cfd/default-table.csv"
    ))
    .unwrap();
    let mut lines: Vec<String> = table.lines().map(String::from).collect();
    let cells: Vec<&str> = lines[2].split(',').collect();
    let mut cells: Vec<String> = cells.iter().map(|c| c.to_string()).collect();
    cells[4] = "nan".into();
    lines[2] = cells.join(",");
    std::fs::write(&p, lines.join("\n")).unwrap();
    timed(
        &["hydro", "--table", p.to_str().unwrap()],
        &["--table", "X_N", "not a finite number"],
    );
    timed(
        &["hydro", "--table", "/nonexistent.csv"],
        &["cannot read /nonexistent.csv"],
    );
    // Consistent ranges in the messages.
    timed(&["vehicle", "turn", "--dt=-0.01"], &["[0.0001, 0.5]"]);
    timed(&["vehicle", "turn", "--speed", "5"], &["(0, 3]"]);
    timed(&["control", "--duration", "40"], &["--duration", "(0, 20]"]);
}

/// A straight run has no radius: the JSON says curvature_1_m = 0 and leaves
/// the radius out (README), never a null.
#[test]
fn straight_runs_report_zero_curvature() {
    let j = json(&[
        "vehicle",
        "turn",
        "--beta",
        "0",
        "--duration",
        "20",
        "--dt",
        "0.05",
        "--json",
    ]);
    assert!(
        num(&j, "curvature_1_m").abs() < 1e-3,
        "{}",
        j["curvature_1_m"]
    );
    let text = j.to_string();
    assert!(
        !text.contains("null") || j["cfd_table_range_deg"].is_null(),
        "{text}"
    );
    for (k, v) in j["turn"].as_object().unwrap() {
        assert!(!v.is_null(), "turn.{k} is null");
    }
}

/// `design show --toml` prints the design with every defaulted key filled in,
/// and it loads back as the same design.
#[test]
fn design_show_toml_round_trips() {
    let dir = tempfile::tempdir().unwrap();
    let short: String = hugmb_design::PROTOTYPE_TOML
        .lines()
        .filter(|l| !l.starts_with("thrust_max_n"))
        .map(|l| format!("{l}\n"))
        .collect();
    let p = dir.path().join("short.toml");
    std::fs::write(&p, short).unwrap();
    let out = hugmb()
        .args(["--design", p.to_str().unwrap(), "design", "show", "--toml"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("thrust_max_n = 10.0"),
        "the default is filled in"
    );
    let back = hugmb_design::Design::from_toml(&text, "back").unwrap();
    assert_eq!(back.file, hugmb_design::Design::prototype().unwrap().file);
}

/// The loop's estimator and sensor are chosen on the command line and named
/// in the JSON; an ideal sensor tracks at least as well as the realistic one.
#[test]
fn control_observer_and_sensor_flags() {
    let base = ["control", "--duration", "4", "--json"];
    let ideal = json(&[&base[..], &["--sensor", "ideal", "--observer", "kalman"]].concat());
    assert_eq!(ideal["observer"], "kalman");
    assert_eq!(ideal["sensor"], "ideal");
    let real = json(&[&base[..], &["--observer", "alpha-beta"]].concat());
    assert_eq!(real["observer"], "alpha-beta");
    assert_eq!(real["sensor"], "realistic");
    assert!(num(&ideal, "rmse_theta1_rate_deg_s") < num(&real, "rmse_theta1_rate_deg_s"));
    fails(&["control", "--observer", "magic"], &["--observer"]);
}

/// The held start and the disturbance feed-forward: named in the JSON; the
/// feed-forward cancels the loads (the angle error falls several times) and
/// the hold is bounded.
#[test]
fn control_settle_and_disturbance_feed_forward() {
    let base = ["control", "--duration", "4", "--settle", "1", "--json"];
    let plain = json(&base);
    assert_eq!(plain["settle_s"], 1.0);
    let dob = json(&[&base[..], &["--observer", "kalman-dob"]].concat());
    assert_eq!(dob["observer"], "kalman-dob");
    assert!(
        num(&dob, "rmse_theta1_deg") < num(&plain, "rmse_theta1_deg") / 3.0,
        "{dob} against {plain}"
    );
    let cold = json(&["control", "--duration", "4", "--json"]);
    assert_eq!(cold["settle_s"], 0.0);
    fails(&["control", "--settle", "-1"], &["--settle", "[0, 10]"]);
    fails(&["control", "--settle", "11"], &["--settle", "[0, 10]"]);
}

/// The quiet-sensor design (designs/quiet-sensor.toml, session 14): its
/// recorded 20 s run (docs/VALIDATION.md) against the same loop with the
/// prototype's sensor, so that the figure the issue's rate goal rests on is
/// the one the file gives.
#[test]
fn the_quiet_sensor_design_gives_its_recorded_rates() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../designs/quiet-sensor.toml"
    );
    let q = json(&[
        "control",
        "--design",
        file,
        "--reference",
        "consistent",
        "--json",
    ]);
    assert_eq!(q["observer"], "kalman-dob");
    assert_eq!(q["settle_s"], 1.0);
    let (angle, rate) = (
        num(&q, "rmse_theta1_deg"),
        num(&q, "rmse_theta1_rate_deg_s"),
    );
    assert!((angle - 0.0677).abs() < 0.003, "{q}");
    assert!((rate - 0.489).abs() < 0.015, "{q}");
    // The same loop with the prototype's 0.02 deg sensor: 0.737 deg/s.
    let loud = std::fs::read_to_string(file).unwrap().replace(
        "resolution_deg = 0.005\nnoise_deg = 0.01",
        "resolution_deg = 0.01\nnoise_deg = 0.02",
    );
    let dir = tempfile::tempdir().unwrap();
    let loud_file = dir.path().join("loud.toml");
    std::fs::write(&loud_file, loud).unwrap();
    let l = json(&[
        "control",
        "--design",
        loud_file.to_str().unwrap(),
        "--reference",
        "consistent",
        "--json",
    ]);
    assert!(
        (num(&l, "rmse_theta1_rate_deg_s") - 0.737).abs() < 0.02,
        "{l}"
    );
}

/// `--coupled` flies the bow on the mechanism loop and reports it; without
/// it `"coupled"` is false.
#[test]
fn vehicle_coupled_flag_reports_the_mechanism() {
    let j = json(&[
        "vehicle",
        "turn",
        "--beta",
        "-20",
        "--duration",
        "20",
        "--coupled",
        "--json",
    ]);
    let c = &j["coupled"];
    for k in ["bow_tracking_rmse_deg", "servo_energy_J", "load_work_J"] {
        assert!(c[k].as_f64().unwrap().is_finite(), "{k}: {c}");
    }
    assert_eq!(c["servo_torque_peak_Nm"].as_array().unwrap().len(), 2);
    assert!(c["limiter_events"].as_u64().is_some());
    assert!(num(c, "bow_tracking_rmse_deg") < 1.0, "{c}");
    let d = json(&[
        "vehicle",
        "depth-hold",
        "--duration",
        "80",
        "--coupled",
        "--json",
    ]);
    assert!(d["coupled"]["control_steps"].as_u64().unwrap() >= 80_000);
    let ideal = json(&[
        "vehicle",
        "turn",
        "--beta",
        "-20",
        "--duration",
        "20",
        "--json",
    ]);
    assert_eq!(ideal["coupled"], false);
}

/// `--coupled` on the sweep (every beta and speed turn and the depth-held
/// one, on both cores) and on the glide (without and with the bow); the
/// exact plant gives the local plant's turn.
#[test]
fn coupled_sweep_glide_and_exact_plant() {
    let sw = json(&[
        "vehicle",
        "sweep",
        "--duration",
        "30",
        "--coupled",
        "--json",
    ]);
    let c = &sw["coupled"];
    assert_eq!(c["beta"].as_array().unwrap().len(), 5, "{c}");
    assert_eq!(c["speed"].as_array().unwrap().len(), 4, "{c}");
    assert!(num(&c["held"], "bow_tracking_rmse_deg") < 1.0, "{c}");
    assert_eq!(c["held"]["commands_outside_box"], 0);
    let ideal = json(&["vehicle", "sweep", "--duration", "30", "--json"]);
    assert!(ideal["coupled"].is_null());
    let g = json(&["vehicle", "glide", "--coupled", "--json"]);
    for k in ["without_bow", "with_bow"] {
        assert!(
            g["coupled"][k]["control_steps"].as_u64().unwrap() > 1000,
            "{k}: {}",
            g["coupled"]
        );
    }
    let turn = |extra: &[&str]| {
        let mut a = vec![
            "vehicle",
            "turn",
            "--beta",
            "-20",
            "--duration",
            "8",
            "--coupled",
            "--json",
        ];
        a.extend_from_slice(extra);
        json(&a)
    };
    let (local, exact) = (turn(&[]), turn(&["--exact-plant"]));
    let (a, b) = (
        num(&local["coupled"], "bow_tracking_rmse_deg"),
        num(&exact["coupled"], "bow_tracking_rmse_deg"),
    );
    assert!((a - b).abs() < 0.02 * b, "local {a} vs exact {b}");
    fails(&["vehicle", "turn", "--exact-plant"], &["--coupled"]);
}

/// Faults in the coupled mechanism: a short one is ridden out and reported,
/// a long servo loss lets the bow fall out of the mechanism's reach (the
/// model has no end stops), which is refused naming the time.
#[test]
fn coupled_faults_are_ridden_out_or_named() {
    let base = [
        "vehicle",
        "turn",
        "--beta",
        "-20",
        "--duration",
        "40",
        "--coupled",
        "--json",
    ];
    let j = json(&[&base[..], &["--fault", "sensor-stuck:1:20:0.2"]].concat());
    assert!(
        num(&j["coupled"], "bow_tracking_max_deg") > 0.5,
        "{}",
        j["coupled"]
    );
    fails(
        &[&base[..], &["--fault", "servo-off:1:20:1"]].concat(),
        &["the bow's mechanism", "at t = 2", "reachable set"],
    );
    fails(
        &["vehicle", "turn", "--fault", "servo-off:1:20:1"],
        &["--coupled"],
    );
    fails(
        &["vehicle", "turn", "--coupled", "--fault", "melt:1:2:3"],
        &["--fault", "servo-off"],
    );
}

/// `ik` without `--s` chooses the stroke as the vehicle does and says so; with
/// a stroke that cannot reach, the message names the one that does.
#[test]
fn ik_chooses_the_stroke_and_names_the_reaching_one() {
    let j = json(&["ik", "--alpha", "0", "--beta", "-30", "--json"]);
    assert_eq!(j["s_chosen"], true);
    assert!((num(&j, "s_mm") + 5.5).abs() < 0.05, "{j}");
    assert_eq!(j["in_safe_range"], true);
    let j0 = json(&["ik", "--alpha", "0", "--beta", "10", "--json"]);
    assert_eq!(num(&j0, "s_mm"), 0.0);
    fails(
        &["ik", "--alpha", "0", "--beta", "-30", "--s", "0"],
        &["s = -5.5 mm reaches this pose", "--s -5.5"],
    );
    fails(&["ik", "--alpha", "0", "--beta", "45"], &["no stroke"]);
    fails(&["control", "--duration", "-1"], &["(0, 20]"]);
}

/// `cfd gci` on three cases built from a committed result with loads that
/// follow phi = phi0 + C h^2: the order 2 and the limit come back.
#[test]
fn cfd_gci_recovers_a_manufactured_order() {
    let base: Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../designs/cfd/default-sweep-results/cases/aoa+0.0_ss+0.0_a+0.0_b+20.0_s+0.0_v0.500_coarse/result.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let mut paths = Vec::new();
    for (k, h) in [1.0f64, 1.5, 2.25].iter().enumerate() {
        let mut v = base.clone();
        v["cells"] = ((1e6 / h.powi(3)).round() as u64).into();
        for (key, phi0, c) in [
            ("drag_N", 1.0, 0.02),
            ("Fy_N", 0.1, 0.01),
            ("Fz_N", 0.2, 0.01),
            ("Mx_Nm", 0.3, 0.01),
            ("My_Nm", 0.4, 0.01),
            ("Mz_Nm", -0.2, 0.005),
        ] {
            v[key] = (phi0 + c * h * h).into();
        }
        let p = dir.path().join(format!("m{k}"));
        std::fs::create_dir_all(&p).unwrap();
        std::fs::write(p.join("result.json"), v.to_string()).unwrap();
        paths.push(p.to_str().unwrap().to_string());
    }
    let j = json(&["cfd", "gci", &paths[0], &paths[1], &paths[2], "--json"]);
    let q = j["quantities"].as_array().unwrap();
    let drag = &q.iter().find(|x| x["quantity"] == "drag_N").unwrap()["gci"];
    assert!((num(drag, "order") - 2.0).abs() < 1e-3, "{drag}");
    assert!((num(drag, "extrapolated") - 1.0).abs() < 1e-3, "{drag}");
    fails(
        &["cfd", "gci", &paths[0], &paths[1], "/nonexistent"],
        &["cannot read"],
    );
}

/// `design calibrate`: measurements made by the prototype's own FK (through
/// `hugmb fk`) with encoders reading 1.5 deg high on crank 1, calibrated
/// from the reconstruction's start design, give back the prototype's
/// lengths and the offset; bad measurements exit 2 naming the column, the
/// row or the count.
#[test]
fn design_calibrate_recovers_the_prototype() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("theta1_deg,theta2_deg,s_mm,alpha_deg,beta_deg\n");
    for s in ["-8", "0", "8"] {
        for (t1, t2) in [
            (-20.0, -15.0),
            (-5.0, 18.0),
            (12.0, -8.0),
            (22.0, 20.0),
            (0.0, 0.0),
        ] {
            let fk = json(&[
                "fk",
                "--theta1",
                &format!("{t1}"),
                "--theta2",
                &format!("{t2}"),
                "--s",
                s,
                "--json",
            ]);
            csv.push_str(&format!(
                "{},{t2},{s},{},{}\n",
                t1 + 1.5,
                num(&fk, "alpha_deg"),
                num(&fk, "beta_deg")
            ));
        }
    }
    let m = dir.path().join("m.csv");
    std::fs::write(&m, &csv).unwrap();
    let out = dir.path().join("cal.toml");
    let res = dir.path().join("res.csv");
    let start = concat!(env!("CARGO_MANIFEST_DIR"), "/../../designs/start.toml");
    let j = json(&[
        "design",
        "calibrate",
        "--measurements",
        m.to_str().unwrap(),
        "--start",
        start,
        "--out",
        out.to_str().unwrap(),
        "--residuals",
        res.to_str().unwrap(),
        "--json",
    ]);
    let proto = json(&["design", "show", "--json"]);
    for k in ["S_mm", "D0_mm", "L1_mm", "L3_mm", "L4_mm"] {
        assert!(
            (num(&j, k) - num(&proto, k)).abs() < 1e-3,
            "{k}: {} vs {}",
            num(&j, k),
            num(&proto, k)
        );
    }
    assert!((num(&j, "theta1_offset_deg") - 1.5).abs() < 1e-4, "{j}");
    assert!(num(&j, "rms_residual_deg") < 1e-4);
    assert!(res.exists() && res.with_extension("svg").exists());
    // The calibrated design is a design file the CLI reads.
    let back = json(&[
        "--design",
        out.to_str().unwrap(),
        "design",
        "show",
        "--json",
    ]);
    assert!((num(&back, "D0_mm") - num(&proto, "D0_mm")).abs() < 1e-3);
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "theta1_deg,theta2_deg,s_mm,alpha_deg\n1,2,0,3\n").unwrap();
    let (b, o) = (bad.to_str().unwrap(), out.to_str().unwrap());
    fails(
        &["design", "calibrate", "--measurements", b, "--out", o],
        &["--measurements", "beta_deg"],
    );
    std::fs::write(
        &bad,
        "theta1_deg,theta2_deg,s_mm,alpha_deg,beta_deg\n1,2,0,3,4\n",
    )
    .unwrap();
    fails(
        &["design", "calibrate", "--measurements", b, "--out", o],
        &["cannot determine 7 unknowns"],
    );
    fails(
        &[
            "design",
            "calibrate",
            "--measurements",
            "/nonexistent.csv",
            "--out",
            o,
        ],
        &["nonexistent.csv"],
    );
}

/// `design optimize` on a loosened goal with a small swarm: the written
/// design meets it when the CLI's own workspace and range read it back, the
/// JSON has the issue's keys, the Pareto front is written; an impossible
/// goal and a goal outside the allowed range exit 2, the first naming the
/// constraint that binds, the second the flag.
#[test]
fn design_optimize_meets_a_loosened_goal() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("opt.toml");
    let pareto = dir.path().join("front.csv");
    let (o, p) = (out.to_str().unwrap(), pareto.to_str().unwrap());
    let base = [
        "design",
        "optimize",
        "--particles",
        "12",
        "--iterations",
        "8",
        "--seed",
        "5",
        "--out",
        o,
        "--json",
    ];
    let mut args = base.to_vec();
    args.extend_from_slice(&[
        "--beta-deg",
        "25",
        "--alpha-deg",
        "8",
        "--gamma-min-deg",
        "30",
        "--pareto",
        p,
    ]);
    let j = json(&args);
    for k in [
        "S_mm",
        "D0_mm",
        "L1_mm",
        "L2_mm",
        "L3_mm",
        "L4_mm",
        "s_min_mm",
        "s_max_mm",
        "beta_min_deg",
        "beta_max_deg",
        "alpha_min_deg",
        "alpha_max_deg",
        "gamma_min_deg",
        "peak_torque_Nm",
    ] {
        assert!(j[k].as_f64().is_some(), "{k} missing: {j}");
    }
    assert_eq!(j["feasible"], true, "{j}");
    assert!(num(&j, "beta_max_deg") >= 25.0 && num(&j, "beta_min_deg") <= -25.0);
    assert_eq!(j["evaluations"].as_u64(), Some(12 * 9));
    assert!(pareto.exists() && pareto.with_extension("svg").exists());
    let show = json(&["--design", o, "design", "show", "--json"]);
    assert!((num(&show, "S_mm") - num(&j, "S_mm")).abs() < 1e-6);
    let ws = json(&["--design", o, "workspace", "--json"]);
    assert!(ws.is_object());
    let mut hard = base.to_vec();
    hard.extend_from_slice(&[
        "--beta-deg",
        "79",
        "--alpha-deg",
        "70",
        "--gamma-min-deg",
        "70",
    ]);
    fails(&hard, &["the goal", "reach:", "--beta-deg"]);
    let mut bad = base.to_vec();
    bad.extend_from_slice(&["--beta-deg", "85"]);
    fails(&bad, &["--beta-deg"]);
}

/// `--out` never writes silently: stderr lists what was written (stdout's
/// JSON stays clean).
#[test]
fn out_lists_the_files_it_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let out = hugmb()
        .args(["range", "--out", d, "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let _: Value = serde_json::from_slice(&out.stdout).unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    let n = std::fs::read_dir(dir.path()).unwrap().count();
    assert!(
        err.contains(&format!("wrote {n} files")) && err.contains("driving_range.csv"),
        "{err}"
    );
    let quiet = hugmb().args(["range", "--json"]).output().unwrap();
    assert!(!String::from_utf8_lossy(&quiet.stderr).contains("wrote"));
}
