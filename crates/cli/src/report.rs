//! `hugmb report`: the whole analysis in one folder: report.html (tables and
//! figures), report.json (the numbers for programs), and every CSV and SVG.
//! Later capabilities (dynamics, control, vehicle) add their sections here.

use crate::analysis::{self as an, d};
use crate::args::ReportArgs;
use crate::commands::{design_table, fit_tables, range_tables, write_range, write_workspace};
use crate::error::{CliError, Result};
use crate::output::{Table, ensure_dir, f, html_escape, write_text};
use hugmb_design::{Design, FactsFile, evaluate, verdict};
use hugmb_mechanism::{Attitude, jacobian, printed_eq316};
use serde_json::json;
use std::path::Path;

struct Section {
    title: String,
    intro: String,
    tables: Vec<Table>,
    figures: Vec<(String, String)>,
}

/// (name, result JSON, trajectory CSV) of each committed free turn.
macro_rules! free_turn_cases {
    ($($name:literal),*) => {
        [$((
            $name,
            include_str!(concat!("../../../designs/cfd/free-turn/", $name, "/free-turn-result.json")),
            include_str!(concat!("../../../designs/cfd/free-turn/", $name, "/trajectory.csv")),
        )),*]
    };
}

/// The interactive 3D view (canvas; its data inline so that it works
/// offline from the report folder, where a browser would refuse to fetch a
/// local JSON file).
fn view3d_html(design: &Design) -> Result<String> {
    let v = hugmb_studies::view3d::view3d(design, 3.0, 5)?;
    let json = serde_json::to_string(&v)
        .map_err(|e| crate::error::CliError::write(Path::new("report.html"), e))?
        .replace("</", "<\\/");
    Ok(format!(
        "<h2 id=\"view3d-section\">Interactive 3D view: the mechanism and the hull</h2>\n\
         <p>The bow at any attitude and stroke of a {}-node grid, drawn from hugmb's own kinematics \
         (home-assembly IK, Eqs 3-1 to 3-10; the bow rotation of Eq 3-5): the cranks L1 (blue, red) on their pivots, \
         the couplers L2 (green, orange), the bow's plate and U, the apex M, and the hull's rings with the bow turned about U \
         (red rings where the mechanism cannot be assembled). Drag to turn the view.</p>\n\
         <div class=\"v3\"><label>alpha <input type=\"range\" id=\"v3-alpha\"></label> \
         <label>beta <input type=\"range\" id=\"v3-beta\"></label> \
         <label>s <input type=\"range\" id=\"v3-s\"></label> \
         <label>view <select id=\"v3-focus\"><option value=\"mechanism\">the mechanism</option>\
         <option value=\"hull\">the whole hull</option></select></label>\n\
         <p id=\"v3-readout\"></p>\n\
         <canvas id=\"view3d\" width=\"1000\" height=\"520\"></canvas></div>\n\
         <script type=\"application/json\" id=\"view3d-data\">{json}</script>\n\
         <script>\n{}\n</script>\n",
        v.poses.len(),
        include_str!("view3d.js")
    ))
}

fn render(design: &Design, sections: &[Section]) -> Result<String> {
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n");
    h.push_str("<title>hugmb report</title>\n<style>\n");
    h.push_str(
        "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n",
    );
    h.push_str("div.tw{overflow-x:auto;max-width:100%;margin:1em 0}table{border-collapse:collapse;font-size:0.9em}td,th{border:1px solid #ccc;padding:3px 8px}td:first-child,td.num{white-space:nowrap}\n");
    h.push_str(
        "th{background:#f0f0f0}td.num{text-align:right;font-variant-numeric:tabular-nums}\n",
    );
    h.push_str("figure{margin:1.5em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:0.9em;color:#444}\n");
    h.push_str("nav a{margin-right:1em}canvas{max-width:100%;border:1px solid #ddd}.v3 label{margin-right:1.5em}\n</style></head><body>\n");
    h.push_str(&format!(
        "<h1>hugmb report</h1>\n<p>Design: <b>{}</b>. Produced by hugmb {} (<code>hugmb report</code>). Units: degrees and millimetres. \
         Every table is also a CSV file in this folder; report.json holds the numbers for programs.</p>\n<nav>",
        html_escape(&design.file.name),
        env!("CARGO_PKG_VERSION")
    ));
    for (k, s) in sections.iter().enumerate() {
        h.push_str(&format!("<a href=\"#s{k}\">{}</a>", html_escape(&s.title)));
    }
    h.push_str("<a href=\"#view3d-section\">Interactive 3D view</a></nav>\n");
    h.push_str(&view3d_html(design)?);
    for (k, s) in sections.iter().enumerate() {
        h.push_str(&format!(
            "<h2 id=\"s{k}\">{}</h2>\n<p>{}</p>\n",
            html_escape(&s.title),
            html_escape(&s.intro)
        ));
        for t in &s.tables {
            if !t.title.is_empty() {
                h.push_str(&format!("<h3>{}</h3>\n", html_escape(&t.title)));
            }
            h.push_str(&t.to_html());
        }
        for (file, cap) in &s.figures {
            h.push_str(&format!(
                "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                html_escape(file),
                html_escape(file),
                html_escape(cap)
            ));
        }
    }
    h.push_str("</body></html>\n");
    Ok(h)
}

/// Writes the report.
pub fn report(design: &Design, a: &ReportArgs) -> Result<()> {
    let dir = &a.out;
    ensure_dir(dir)?;
    let r = an::range(design)?;
    let bx = r.drive_box();
    let mut sections = Vec::new();

    // Paper vs ours: every fact evaluated at this design.
    let facts = FactsFile::paper()?;
    let ev = evaluate(design, &facts)?;
    let mut pvo = Table::new(
        "Paper vs ours (mechanism)",
        &[
            "quantity",
            "source",
            "paper",
            "ours",
            "unit",
            "residual_sigma",
            "verdict",
        ],
    );
    for (c, fact) in ev.comparisons.iter().zip(comparison_sources(&facts)) {
        pvo.row([
            c.id.clone(),
            fact,
            f(c.paper, 3),
            crate::output::fo(c.model, 3),
            c.unit.to_string(),
            crate::output::fo(c.normalised(), 2),
            verdict(c).to_string(),
        ]);
    }
    let rows24 = an::fig24(design, 41);
    if let Some(sl) = an::slope(&rows24, 1) {
        pvo.row([
            "Fig 24 least-squares slope at theta1 = 0".to_string(),
            "Sect. 4.2.1".into(),
            f(1.0, 3),
            f(sl, 3),
            "deg/mm".into(),
            String::new(),
            "see phase2_slope".into(),
        ]);
    }
    pvo.write_csv(&dir.join("paper_vs_ours.csv"))?;
    let (_, fit_comparisons) = fit_tables(&ev);
    fit_comparisons.write_csv(&dir.join("fact_residuals.csv"))?;
    sections.push(Section {
        title: "The mechanism's facts and their fit".into(),
        intro: "Each number the paper reports about the mechanism, the value this design gives, and the residual in units of the \
                uncertainty the fact is taken to carry. Facts with weight 0 conflict with the others or with any geometry: \
                they are reported, never fitted (docs/VALIDATION.md explains each)."
            .into(),
        tables: vec![pvo],
        figures: vec![],
    });

    let dt = design_table(design);
    dt.write_csv(&dir.join("design.csv"))?;
    sections.push(Section {
        title: "Design".into(),
        intro: format!(
            "{} The paper's structural table is lost; these lengths are the output of `hugmb design fit` (see Paper vs ours).",
            design.file.description
        ),
        tables: vec![dt],
        figures: vec![],
    });

    let figs = write_range(design, &r, dir)?;
    let (t, _, _) = range_tables(design, &r);
    sections.push(Section {
        title: "Driving range (Sect. 3.2.3, Fig 16)".into(),
        intro: "Dead centres (Eq 3-14), transmission angle and layout limit over the whole stroke, each branch as a planar four-bar. \
                Branch 2 is the mirror of branch 1 under the paper's signs: its safe range is theta1's negated."
            .into(),
        tables: vec![t],
        figures: figs,
    });

    let figs = write_workspace(design, &r, 0.0, a.grid, dir)?;
    let (tp, _, _) = crate::commands::workspace_tables(design, &r);
    sections.push(Section {
        title: "Workspace (Sect. 3.2.4, 4.2.1; Figs 17, 18, 22, 24)".into(),
        intro: "Attitude reach inside the safe drive box: Phase I keeps s = 0, Phase II uses the stroke. Positive s turns the bow \
                further positive in beta (and negative in alpha), so the workspace is symmetric only at s = 0 in the sense that \
                alpha's reach mirrors beta's."
            .into(),
        tables: vec![tp],
        figures: figs,
    });

    // Velocity model and decoupling.
    let mut tv = Table::new(
        "Eq 3-16 as printed against the derived velocity model",
        &[
            "alpha_deg",
            "beta_deg",
            "I11",
            "I12",
            "I21",
            "I22",
            "printed I11",
            "printed I12",
            "printed I21",
            "printed I22",
        ],
    );
    for (al, be) in [(0.0, 0.0), (10.0, 15.0), (-15.0, 10.0), (20.0, -20.0)] {
        let att = Attitude::new(f64::to_radians(al), f64::to_radians(be));
        if let Ok((dr, j)) = jacobian(&design.geometry, att, 0.0) {
            let p = printed_eq316(&design.geometry, att, 0.0, dr);
            tv.row([
                f(al, 1),
                f(be, 1),
                f(j.i[0][0], 5),
                f(j.i[0][1], 5),
                f(j.i[1][0], 5),
                f(j.i[1][1], 5),
                f(p[0][0], 5),
                f(p[0][1], 5),
                f(p[1][0], 5),
                f(p[1][1], 5),
            ]);
        }
    }
    tv.write_csv(&dir.join("eq3_16_printed_vs_derived.csv"))?;
    let g = &design.geometry;
    let mut tdc = Table::new(
        "What the planar decoupling costs, and the checks, over a 101 x 101 grid of the safe box",
        &[
            "s_mm",
            "nodes",
            "max_beta_error_deg",
            "at_theta1_theta2_deg",
            "max_alpha_error_deg",
            "at_theta1_theta2_deg",
            "max_round_trip_rad",
            "max_condition",
        ],
    );
    let mut dec_json = Vec::new();
    for s in [g.s_min(), 0.0, g.s_max()] {
        let row = an::decoupling(design, &bx, s, 101);
        tdc.row([
            f(row.s_mm, 1),
            row.nodes.to_string(),
            f(row.max_beta_error_deg, 4),
            format!(
                "({:.1}, {:.1})",
                row.max_beta_error_at_deg[0], row.max_beta_error_at_deg[1]
            ),
            f(row.max_alpha_error_deg, 4),
            format!(
                "({:.1}, {:.1})",
                row.max_alpha_error_at_deg[0], row.max_alpha_error_at_deg[1]
            ),
            format!("{:.1e}", row.max_round_trip_error_rad),
            f(row.max_condition, 3),
        ]);
        dec_json.push(row);
    }
    tdc.write_csv(&dir.join("decoupling_error.csv"))?;
    sections.push(Section {
        title: "Velocity model and decoupling (Sect. 3.2.2, 3.2.5)".into(),
        intro: "Row 1 of the printed Eq 3-16 is wrong (I_v uses the length D where D_v belongs; E_v has cos(beta) for sin(beta)); \
                row 2 is right. The decoupling table compares the paper's planar FK (Eqs 3-12, 3-13) with the exact coupled FK: \
                the planar beta is exact at alpha = 0 and drifts as alpha grows. The round-trip column is max |IK(FK(theta)) - theta|."
            .into(),
        tables: vec![tv, tdc],
        figures: vec![],
    });

    // Dynamics (when the design has mass properties).
    let mut dyn_json = serde_json::Value::Null;
    if design.mass.is_some() {
        use crate::args::ProfileArg;
        use hugmb_dynamics::Loads;
        let loads = Loads { mx: 1.3, my: 0.8 };
        let mut td = Table::new(
            "The paper's decoupled model against the exact closed-loop model (theta1 = theta2 from -50 to 50 deg, s = 0)",
            &[
                "profile",
                "loads_Nm",
                "rmse_M1_Nm",
                "rmse_M2_Nm",
                "paper_vs_adams_Nm",
                "rmse_printed_M1_Nm",
                "rmse_printed_M2_Nm",
                "peak_M1_Nm",
                "peak_M2_Nm",
                "formulations_max_diff_Nm",
            ],
        );
        let mut figs = Vec::new();
        let mut runs = Vec::new();
        let extra = crate::torque::sizing(design, 0.0, loads)?;
        let mut tw = Table::new(
            "The exact model dry (the paper's Adams setting) and submerged (the bow's buoyancy and the water it moves, hugmb_design::bow::immersion)",
            &[
                "profile",
                "loads_Nm",
                "peak_air_M1_Nm",
                "peak_air_M2_Nm",
                "peak_water_M1_Nm",
                "peak_water_M2_Nm",
                "rms_change_M1_Nm",
                "rms_change_M2_Nm",
            ],
        );
        let mut water_runs = Vec::new();
        let mut water = None;
        for (p, l) in [
            (ProfileArg::UniformVelocity, loads),
            (ProfileArg::UniformAcceleration, loads),
            (ProfileArg::Fast, loads),
            (ProfileArg::Fast, Loads::default()),
        ] {
            let st = crate::torque::run_profile(design, p, 0.0, l, 201)?;
            let w = crate::torque::water_study(design, p, 0.0, l, 201)?;
            if l.mx != 0.0 {
                figs.extend(crate::torque::write(dir, p, &st, &w.study)?);
            }
            let rc = crate::torque::rms_change(&st, &w.study);
            tw.row([
                crate::args::flag_name(&p),
                format!("({}, {})", l.mx, l.my),
                f(st.peak_exact[0], 4),
                f(st.peak_exact[1], 4),
                f(w.study.peak_exact[0], 4),
                f(w.study.peak_exact[1], 4),
                f(rc[0], 5),
                f(rc[1], 5),
            ]);
            water_runs.push(json!({
                "profile": crate::args::flag_name(&p), "mx_Nm": l.mx, "my_Nm": l.my,
                "peak_air_Nm": st.peak_exact, "peak_water_Nm": w.study.peak_exact, "rms_change_Nm": rc,
            }));
            water = Some(w);
            td.row([
                crate::args::flag_name(&p),
                format!("({}, {})", l.mx, l.my),
                f(st.rmse_fixed[0], 5),
                f(st.rmse_fixed[1], 5),
                crate::torque::paper_rmse(p)
                    .filter(|_| l.mx != 0.0)
                    .map(|r| format!("{} / {}", r[0], r[1]))
                    .unwrap_or_default(),
                f(st.rmse_printed[0], 5),
                f(st.rmse_printed[1], 5),
                f(st.peak_exact[0], 4),
                f(st.peak_exact[1], 4),
                format!("{:.1e}", st.formulations_max_diff),
            ]);
            runs.push(json!({
                "profile": crate::args::flag_name(&p), "mx_Nm": l.mx, "my_Nm": l.my,
                "rmse_M1_Nm": st.rmse_fixed[0], "rmse_M2_Nm": st.rmse_fixed[1],
                "rmse_printed_M1_Nm": st.rmse_printed[0], "rmse_printed_M2_Nm": st.rmse_printed[1],
                "peak_exact_Nm": st.peak_exact, "formulations_max_diff_Nm": st.formulations_max_diff,
            }));
        }
        td.write_csv(&dir.join("torque_rmse.csv"))?;
        tw.write_csv(&dir.join("torque_in_water.csv"))?;
        let mut ts = Table::new(
            "Coupling and servo sizing over the safe drive box (s = 0)",
            &["quantity", "value", "where", "note"],
        );
        let (cp, env) = extra;
        ts.row([
            "coupling |M12|/sqrt(M11 M22), max".to_string(),
            f(cp.max_ratio, 4),
            format!("({:.1}, {:.1}) deg", d(cp.at[0]), d(cp.at[1])),
            format!("mean {:.4} over {} nodes", cp.mean_ratio, cp.nodes),
        ]);
        for k in 0..2 {
            ts.row([
                format!(
                    "static envelope |M{}| (gravity + loads up to (1.3, 0.8) N m)",
                    k + 1
                ),
                f(env.peak[k], 4),
                format!("({:.1}, {:.1}) deg", d(env.at[k][0]), d(env.at[k][1])),
                format!(
                    "with Mx = {}, My = {} N m",
                    env.loads[k][0], env.loads[k][1]
                ),
            ]);
        }
        if let Some(w) = &water {
            let bow = if w.flooded { "flooded" } else { "dry" };
            for k in 0..2 {
                ts.row([
                    format!("static envelope |M{}| in water ({bow} bow)", k + 1),
                    f(w.envelope.peak[k], 4),
                    format!(
                        "({:.1}, {:.1}) deg",
                        d(w.envelope.at[k][0]),
                        d(w.envelope.at[k][1])
                    ),
                    format!(
                        "buoyancy {:.3} kg at {:.1} mm from U",
                        w.immersion.displaced_mass,
                        w.immersion.buoyancy_centre[2] * 1e3
                    ),
                ]);
            }
        }
        let base_bow = design.mass.map_or(0.0, |m| m.bow.mass);
        let sens = crate::torque::bow_mass_sensitivity(design, &[0.15, 0.22, base_bow, 0.35, 0.5])?;
        let mut tb = Table::new(
            "The torque comparison's sensitivity to the bow's mass (uniform velocity, loads (1.3, 0.8) N m; the bow's inertia scaled with it)",
            &["bow_mass_kg", "rmse_M1_Nm", "rmse_M2_Nm", "note"],
        );
        for (m, r1, r2) in &sens {
            tb.row([
                f(*m, 4),
                f(*r1, 5),
                f(*r2, 5),
                if *m == base_bow {
                    "the design's (a 2 mm PLA shell of the hull's bow)".to_string()
                } else if *m == 0.35 {
                    "session 1's assumption".to_string()
                } else {
                    String::new()
                },
            ]);
        }
        tb.write_csv(&dir.join("torque_bow_mass_sensitivity.csv"))?;
        dyn_json = json!({
            "bow_mass_sensitivity": sens.iter().map(|(m, a, b)| json!({"bow_mass_kg": m, "rmse_M1_Nm": a, "rmse_M2_Nm": b})).collect::<Vec<_>>(),
            "runs": runs,
            "water": {
                "bow_flooded": water.as_ref().map(|w| w.flooded),
                "displaced_mass_kg": water.as_ref().map(|w| w.immersion.displaced_mass),
                "added_inertia_transverse_kg_m2": water.as_ref().map(|w| w.immersion.added_inertia_u[0][0]),
                "envelope_peak_static_Nm": water.as_ref().map(|w| w.envelope.peak),
                "runs": water_runs,
            },
            "coupling": {"max_ratio": cp.max_ratio, "at_deg": [d(cp.at[0]), d(cp.at[1])], "mean_ratio": cp.mean_ratio},
            "envelope": {"peak_static_Nm": env.peak, "at_deg": [[d(env.at[0][0]), d(env.at[0][1])], [d(env.at[1][0]), d(env.at[1][1])]], "loads_Nm": env.loads},
        });
        ts.write_csv(&dir.join("coupling_and_envelope.csv"))?;
        let note = design
            .file
            .dynamics
            .as_ref()
            .map(|x| x.note.clone())
            .unwrap_or_default();
        sections.push(Section {
            title: "Dynamics (Sect. 3.3, 4.2.3; Figs 29, 30)".into(),
            intro: format!(
                "Servo torques M1, M2 from the exact closed-loop model (virtual power; a Lagrange/Christoffel formulation agrees to the                  last column) and from the paper's decoupled Lagrange model, with its misprints fixed and as printed. The paper's                  RMSE figures are its Matlab model against Adams. Mass properties (Table 8 is lost, assumed): {note}"
            ),
            tables: vec![td, tw, ts, tb],
            figures: figs,
        });
    }

    // Control (needs the mass properties for the plant).
    let mut ctl_json = serde_json::Value::Null;
    if design.mass.is_some() {
        use crate::args::{ControllerArg, ModeArg, ReferenceArg};
        let mut tc = Table::new(
            "Tracking Eq 4-1 (20 s) under the realistic loop: exact plant, servo (torque, speed, lag) and sensor (quantisation, noise, bias drift, delay, zero drift, dropout) models, time-varying loads. Simulation, not experiment.",
            &[
                "controller",
                "reference",
                "rmse_theta1_deg",
                "rmse_theta1_rate_deg_s",
                "peak_error_deg",
                "rmse_theta2_deg",
                "effort_rms_M1_Nm",
                "chattering_M1_Nm_per_step",
            ],
        );
        let mut figs = Vec::new();
        let mut runs = Vec::new();
        for c in [
            ControllerArg::RbfSmc,
            ControllerArg::Smc,
            ControllerArg::Pid,
        ] {
            for r in [ReferenceArg::Paper, ReferenceArg::Consistent] {
                let run = crate::control::run_one(design, c, r, 20.0)?;
                let m = &run.metrics;
                tc.row([
                    crate::args::flag_name(&c),
                    crate::args::flag_name(&r),
                    f(m.rmse_theta1_deg, 4),
                    f(m.rmse_theta1_rate_deg_s, 4),
                    f(m.peak_error_theta1_deg, 4),
                    f(m.rmse_theta2_deg, 4),
                    f(m.effort_rms_nm[0], 4),
                    f(m.chattering_nm[0], 5),
                ]);
                if c == ControllerArg::RbfSmc {
                    figs.extend(crate::control::write_run(dir, c, r, &run)?);
                }
                runs.push(crate::control::metrics_json(c, r, &run));
            }
        }
        tc.row([
            "paper (Sect. 4.1, RBF-SMC, Simulink)".to_string(),
            "Eq 4-1".into(),
            "0.272".into(),
            "0.157".into(),
            String::new(),
            String::new(),
            String::new(),
            String::new(),
        ]);
        tc.write_csv(&dir.join("control_comparison.csv"))?;
        let mut tm = Table::new(
            "The modes through the Phase I/II planner and the limiter (kinematics, 50 Hz)",
            &[
                "mode",
                "max_attitude_error_deg",
                "max_stroke_mm",
                "phase2_samples",
                "unreachable_samples",
                "samples",
            ],
        );
        let mut modes = Vec::new();
        for m in [
            ModeArg::Turning,
            ModeArg::Diving,
            ModeArg::Spiraling,
            ModeArg::Positions,
        ] {
            let mr = crate::control::run_mode_amp(design, m, 30.0)?;
            figs.extend(crate::control::write_mode(dir, m, &mr)?);
            let (w, smax, p2, un, n) = crate::control::mode_summary(&mr);
            tm.row([
                crate::args::flag_name(&m),
                f(w, 3),
                f(smax, 3),
                p2.to_string(),
                un.to_string(),
                n.to_string(),
            ]);
            modes.push(json!({"mode": crate::args::flag_name(&m), "max_attitude_error_deg": w, "max_stroke_mm": smax, "phase2_samples": p2, "unreachable_samples": un, "samples": n}));
        }
        tm.write_csv(&dir.join("modes.csv"))?;
        let mut te = Table::new(
            "Emulated prototype (SIMULATION, not experiment): assembly offsets and backlash, R2 without angle feedback, P at 80 % of R2's pace, sensor zero drift",
            &[
                "mode",
                "amplitude_deg",
                "beta_max_deg",
                "beta_min_deg",
                "static_alpha_error_deg",
                "static_beta_error_deg",
                "dynamic_alpha_error_deg",
                "paper (experiment)",
            ],
        );
        let mut emus = Vec::new();
        for (m, amp, paper) in [
            (
                ModeArg::Turning,
                20.0,
                "beta peak 20.2, error 0.2; alpha overshoot 2.23 (Fig 23)",
            ),
            (
                ModeArg::Turning,
                30.0,
                "beta peak 30.6; alpha troughs 6.43 / 4.48 (Fig 25)",
            ),
            (ModeArg::Spiraling, 20.0, "alpha follows beta (Fig 26)"),
        ] {
            let (rows, sm) = crate::control::emulate_mode(design, m, amp)?;
            figs.extend(crate::control::write_emulation(dir, m, amp, &rows)?);
            te.row([
                crate::args::flag_name(&m),
                f(amp, 0),
                f(sm.beta_max_deg, 3),
                f(sm.beta_min_deg, 3),
                f(sm.static_alpha_error_deg, 3),
                f(sm.static_beta_error_deg, 3),
                f(sm.dynamic_alpha_error_deg, 3),
                paper.to_string(),
            ]);
            emus.push(
                json!({"mode": crate::args::flag_name(&m), "amplitude_deg": amp, "summary": sm}),
            );
        }
        te.write_csv(&dir.join("prototype_emulation.csv"))?;
        ctl_json = json!({"runs": runs, "modes": modes, "emulation": emus});
        sections.push(Section {
            title: "Control (Sect. 4.1, 4.2; Figs 21, 25-27)".into(),
            intro: "The RBF neural-network adaptive sliding-mode controller (and its baselines, plain SMC and PID) tracking the \
                    paper's Eq 4-1 on both cranks, with the exact dynamics as the plant and every imperfection of the loop on. \
                    The modes (Table 6 is lost: Turning and Diving to +-30 deg, Spiraling both, the nine positions at +-15 deg) \
                    run through the planner (Phase I at s = 0, Phase II with the stroke) and the limiter."
                .into(),
            tables: vec![tc, tm, te],
            figures: figs,
        });
    }

    // Hydrodynamics (Sect. 2.1, Fig 5): the geometry-derived default model.
    let hs = crate::hydro::study(design, 0.5, None)?;
    let mut hfigs = crate::hydro::write(dir, &hs)?;
    let mut hb = Table::new(
        "The bow's moment about U at 30 deg, 0.5 m/s, beside the paper's largest external moments",
        &["quantity", "ours_Nm", "paper_Nm"],
    );
    if let Some(e) = hs.bow_extremes {
        hb.row([
            "about x0 (alpha = 30 deg)".to_string(),
            f(e[0], 3),
            "Mx = 1.3".to_string(),
        ]);
        hb.row([
            "about y0 (beta = 30 deg)".to_string(),
            f(e[1], 3),
            "My = 0.8".to_string(),
        ]);
    }
    let hull = crate::analysis::hull_params(design)?;
    let nu = crate::hydro::model(design)?.nu;
    let hydro_json = json!({
        "yaw_fit": hs.yaw, "pitch_fit": hs.pitch, "bow_extremes_Nm": hs.bow_extremes,
        "reynolds_number": 0.5 * hull.length / nu, "speed_m_s": 0.5,
    });
    // The committed CFD against the model, case by case.
    let mut cfd_tables = Vec::new();
    if let Some(rows) = crate::vehicle::default_cfd_rows(design)? {
        let model = crate::hydro::model(design)?;
        let mut tc = Table::new(
            "CFD (OpenFOAM, coarse mesh, Spalding's wall law, designs/cfd/default-table-spalding.csv) against the geometry-derived model, 0.5 m/s, moments about mid-length",
            &[
                "aoa_deg",
                "alpha_deg",
                "beta_deg",
                "motion",
                "X_N cfd / model",
                "Y_N cfd / model",
                "Z_N cfd / model",
                "M_Nm cfd / model",
                "N_Nm cfd / model",
            ],
        );
        for r in &rows {
            let m = model.loads(
                &r.flow(),
                hugmb_mechanism::Attitude::new(r.alpha_deg.to_radians(), r.beta_deg.to_radians()),
                0.0,
            );
            let pair = |a: f64, b: f64| format!("{a:.3} / {b:.3}");
            let motion = if r.sideslip_deg != 0.0 {
                format!("sideslip {} deg", r.sideslip_deg)
            } else if r.yaw_rate_deg_s != 0.0 {
                format!("r = {} deg/s", r.yaw_rate_deg_s)
            } else if r.pitch_rate_deg_s != 0.0 {
                format!("q = {} deg/s", r.pitch_rate_deg_s)
            } else {
                "-".to_string()
            };
            tc.row([
                f(r.aoa_deg, 1),
                f(r.alpha_deg, 1),
                f(r.beta_deg, 1),
                motion,
                pair(r.X_N, m.force[0]),
                pair(r.Y_N, m.force[1]),
                pair(r.Z_N, m.force[2]),
                pair(r.M_Nm, m.moment[1]),
                pair(r.N_Nm, m.moment[2]),
            ]);
        }
        tc.write_csv(&dir.join("cfd_vs_model.csv"))?;
        let yaw = hugmb_hydro::table::fit_linear(&rows, |r| r.N_Nm).ok();
        let pitch = hugmb_hydro::table::fit_linear(&rows, |r| r.M_Nm).ok();
        if let (Some(y), Some(p)) = (yaw, pitch) {
            let mut tf = Table::new(
                "Fig 5's linear superposition fitted to the CFD (n/a: the table does not vary that angle yet)",
                &[
                    "moment",
                    "per_beta_deg",
                    "per_alpha_deg",
                    "per_aoa_deg",
                    "rms_residual_Nm",
                    "rms_value_Nm",
                ],
            );
            for (name, q) in [("yaw N", y), ("pitch M", p)] {
                tf.row([
                    name.to_string(),
                    f(q.per_beta_deg, 5),
                    f(q.per_alpha_deg, 5),
                    f(q.per_aoa_deg, 5),
                    f(q.rms_residual, 5),
                    f(q.rms_value, 5),
                ]);
            }
            cfd_tables.push(tf);
        }
        if let Ok(c) = hugmb_hydro::TableCorrection::new(&rows, &model, -0.5 * hull.length) {
            let d = hugmb_hydro::table::derivatives(
                &c,
                &model,
                design.file.hull.water_density_kg_m3,
                hull.length,
            );
            if !d.is_empty() {
                let td = crate::hydro::derivatives_table(&d);
                td.write_csv(&dir.join("motion_derivatives.csv"))?;
                cfd_tables.push(td);
            }
        }
        cfd_tables.insert(0, tc);
    }
    let mut hydro_tables = vec![crate::hydro::fit_table(&hs), hb];
    hydro_tables.extend(cfd_tables);
    hydro_tables.push(mesh_pairs_table()?);
    hydro_tables.push(steady_or_not_table()?);
    hydro_tables.push(cylinder_table()?);
    hydro_tables.push(suboff_table()?);
    hydro_tables.push(suboff_axisymmetric_table()?);
    hydro_tables.push(plate_table()?);
    hfigs.push(plate_figure(dir)?);
    hfigs.push(urans_figure(dir)?);
    hfigs.push(suboff_wall_figure(dir)?);
    sections.push(Section {
        title: "Hydrodynamics and the bow's terms (Sect. 2.1, Fig 5)".into(),
        intro: "Loads from a model derived from the hull's geometry alone (slender-body and wing theory; no CFD, no fitted numbers): \
                the bow's normal force and moment from its incidence, hull Munk moments and cross-flow, wing lift, friction drag. \
                The fit tests the paper's finding that the bow's effects superpose linearly; the residuals say how well. \
                The last tables put the committed CFD beside the model case by case: the model's bow terms are an order of \
                magnitude larger than the CFD's (docs/VALIDATION.md, session 3), its yaw and pitch damping less than half the \
                CFD's rotating-arm values (session 5), and the vehicle flies on the CFD. The last two tables check the 2D unsteady \
                path the paper's Sect. 2.2-2.3 studies need (overset meshes, shedding) on a cylinder whose answer is published, \
                the 3D pipeline on a towed body of revolution whose resistance was measured, and the wall treatments on a flat \
                plate, where the same model with its wall resolved gives the answer they should reproduce."
            .into(),
        tables: hydro_tables,
        figures: hfigs,
    });

    // The paper's 2D free-running turn (Sect. 2.3), computed.
    let fj = free_turn_section(dir, &mut sections)?;

    // The whole vehicle (Sects. 2.3 and 5; the paper's future work).
    let vj = vehicle_section(design, dir, &mut sections)?;
    let cj = if design.mass.is_some() {
        coupled_section(design, &mut sections)?
    } else {
        serde_json::Value::Null
    };
    let sj = if design.mass.is_some() {
        synthesis_section(design, dir, &mut sections)?
    } else {
        serde_json::Value::Null
    };

    let mut summary = json!({
        "design": design.file,
        "range": an::range_json(&r),
        "facts": ev.comparisons.iter().map(|c| json!({
            "id": c.id, "paper": c.paper, "model": c.model, "unit": c.unit,
            "sigma": c.sigma, "weight": c.weight, "residual_sigma": c.normalised(), "verdict": verdict(c),
        })).collect::<Vec<_>>(),
        "phase_reach": an::phases(design, &bx),
        "decoupling": dec_json,
        "dynamics": dyn_json,
        "control": ctl_json,
        "hydro": hydro_json,
        "free_turn": fj,
        "vehicle": vj,
        "coupled": cj,
        "synthesis": sj,
        "figures": sections.iter().flat_map(|s| s.figures.iter().map(|f| f.0.clone())).collect::<Vec<_>>(),
    });
    // The first table: every number the paper reports against ours.
    let (pvo_rows, pvo_table) = paper_vs_ours(&summary)?;
    pvo_table.write_csv(&dir.join("paper_vs_ours_all.csv"))?;
    summary["paper_vs_ours"] = serde_json::Value::Array(pvo_rows);
    sections.insert(
        0,
        Section {
            title: "Paper vs ours: every number the paper reports".into(),
            intro: "Each entry of the paper's reported numbers (designs/paper_vs_ours.toml, copied from the paper with its section), \
                    the value this analysis computes (read from report.json), the command that prints it, and a verdict: \
                    reproduced, differs: explained (docs/VALIDATION.md, the row named, says why), input (a value the design takes \
                    from the paper), not modelled. Vehicle numbers fly on the committed CFD table where the hull is the default one."
                .into(),
            tables: vec![pvo_table],
            figures: vec![],
        },
    );
    let html = render(design, &sections)?;
    write_text(&dir.join("report.html"), &html)?;
    let text = serde_json::to_string_pretty(&summary).unwrap_or_default();
    write_text(&dir.join("report.json"), &text)?;
    outln!(
        "wrote {} (and its CSV, SVG and report.json)",
        dir.join("report.html").display()
    );
    for s in &sections {
        let figs: Vec<&str> = s.figures.iter().map(|f| f.0.as_str()).collect();
        outln!(
            "  {}: {} table(s){}",
            s.title,
            s.tables.len(),
            if figs.is_empty() {
                String::new()
            } else {
                format!(", {}", figs.join(", "))
            }
        );
    }
    let _ = d(0.0);
    Ok(())
}

/// The vehicle section: the turning sweeps, the glide, a spiral and the
/// 1200 s depth hold, with their figures; returns the JSON summary.
/// The coupled loop (issue 12): a turn on the ideal bow and on the
/// mechanism, and faults during it.
/// Design synthesis and calibration (issue 14): a short seeded search for
/// the default goal with its Pareto front, the design judged
/// against it, and a calibration of synthetic measurements.
fn synthesis_section(
    design: &Design,
    dir: &Path,
    sections: &mut Vec<Section>,
) -> Result<serde_json::Value> {
    use hugmb_design::optimize::{Goal, Objective, SearchOptions, assess, optimize};
    let hull = &design.file.hull;
    let goal = Goal {
        beta: 40f64.to_radians(),
        alpha: 20f64.to_radians(),
        gamma_min: 40f64.to_radians(),
        phase_two: true,
        stroke_max: 0.01,
        envelope: [0.5 * hull.diameter_m, hull.bow_ratio * hull.length_m],
        objective: Objective::Torque,
    };
    let opts = SearchOptions {
        particles: 20,
        iterations: 15,
        seed: 1,
    };
    let own = assess(design, &goal)?;
    let r = optimize(design, &goal, &opts, &|| {})?;
    let mut t = Table::new(
        "The design and a synthesised mechanism against the goal +-40 deg beta, +-20 deg alpha, gamma >= 40 deg, stroke <= 10 mm (hugmb design optimize --particles 20 --iterations 15 --seed 1)",
        &[
            "design",
            "S_mm",
            "D0_mm",
            "L1_mm",
            "L2_mm",
            "L3_mm",
            "L4_mm",
            "beta_deg",
            "alpha_deg",
            "peak_torque_Nm",
            "meets the goal",
        ],
    );
    for (name, c) in [("this design", &own), ("synthesised", &r.best)] {
        t.row([
            name.to_string(),
            f(c.S_mm, 2),
            f(c.D0_mm, 2),
            f(c.L1_mm, 2),
            f(c.L2_mm, 2),
            f(c.L3_mm, 2),
            f(c.L4_mm, 2),
            format!("{} .. {}", f(c.beta_min_deg, 1), f(c.beta_max_deg, 1)),
            format!("{} .. {}", f(c.alpha_min_deg, 1), f(c.alpha_max_deg, 1)),
            f(c.peak_torque_Nm, 3),
            if c.feasible() {
                "yes".to_string()
            } else {
                c.violations().join("; ")
            },
        ]);
    }
    t.write_csv(&dir.join("synthesis.csv"))?;
    let fig = "synthesis_pareto.svg";
    crate::plot::pareto(&dir.join(fig), &r.pareto)?;
    let fig3 = "synthesis_pareto_3d.svg";
    crate::plot::pareto3d(&dir.join(fig3), &r.pareto)?;
    // Calibration of synthetic measurements: the design's own FK, encoders
    // reading 1.5 / -1 deg high, 0.05 deg of noise, 25 poses at three strokes.
    let bx = an::range(design)?.drive_box();
    let mut poses = Vec::new();
    for s_mm in [
        design.geometry.s_min() * 8e2,
        0.0,
        design.geometry.s_max() * 8e2,
    ] {
        for i in 0..3 {
            for k in 0..3 {
                let t1 = bx.theta1.0 + (bx.theta1.1 - bx.theta1.0) * (0.15 + 0.35 * i as f64);
                let t2 = bx.theta2.0 + (bx.theta2.1 - bx.theta2.0) * (0.15 + 0.35 * k as f64);
                poses.push((t1.to_degrees(), t2.to_degrees(), s_mm));
            }
        }
    }
    let data =
        hugmb_design::calibrate::synthesise(&design.geometry, [1.5, -1.0], &poses, 0.05, 11)?;
    let cal = hugmb_design::calibrate::calibrate(
        design,
        &data,
        &hugmb_design::calibrate::CalibrateOptions {
            fixed: vec![],
            suggest: 3,
        },
    )?;
    let mut tc = Table::new(
        "hugmb design calibrate on synthetic measurements of this design (27 poses at three strokes, encoders 1.5 / -1.0 deg high, 0.05 deg of noise): the unknowns recovered with their standard errors",
        &["unknown", "truth", "calibrated", "std_error"],
    );
    let p = design.geometry.params();
    let truth = [
        p.s * 1e3,
        p.d0 * 1e3,
        p.l1 * 1e3,
        p.l3 * 1e3,
        p.l4 * 1e3,
        1.5,
        -1.0,
    ];
    for (c, w) in cal.params.iter().zip(truth) {
        tc.row([
            c.name.to_string(),
            f(w, 4),
            f(c.value, 4),
            c.std_error.map_or("-".into(), |v| f(v, 4)),
        ]);
    }
    sections.push(Section {
        title: "Design synthesis and calibration (beyond the paper)".into(),
        intro: format!(
            "hugmb design optimize searches the 2RSS-PU geometry (particle swarm, seeded) for a bow that reaches a goal \
             with the transmission angle kept, inside the bow and within the servos' torque; each candidate is judged by \
             the same driving range, reach and inverse dynamics as the rest of this report. This design reaches {:.1} .. {:.1} \
             deg of beta; the short search here evaluated {} designs (the command's defaults evaluate 2440). hugmb design \
             calibrate recovers a built mechanism's lengths and encoder offsets from measured poses (RMS residual {:.3} deg \
             here, the noise), says which unknowns the data cannot fix and which poses to measure next.",
            own.beta_min_deg,
            own.beta_max_deg,
            r.evaluations,
            cal.rms_residual_deg
        ),
        tables: vec![t, tc],
        figures: vec![
            (
                fig.to_string(),
                "The Pareto front of the short search: designs that meet the goal, none beaten in reach, torque and size at once (reach against torque).".to_string(),
            ),
            (
                fig3.to_string(),
                "The same front in its three objectives: reach, torque and the linkage's size.".to_string(),
            ),
        ],
    });
    Ok(json!({
        "design_against_goal": own, "synthesised": r.best, "evaluations": r.evaluations,
        "pareto_size": r.pareto.len(), "calibration_rms_residual_deg": cal.rms_residual_deg,
        "calibration_params": cal.params,
    }))
}

fn coupled_section(design: &Design, sections: &mut Vec<Section>) -> Result<serde_json::Value> {
    use crate::vehicle as ve;
    use hugmb_control::sim::{Fault, FaultKind};
    use hugmb_vehicle::manoeuvre::{TurnSpec, turn, turn_driven};
    let cfd_rows = ve::default_cfd_rows(design)?;
    let d = &ve::VehicleDesign::default_for(design, cfd_rows.as_deref());
    let (v, env, ap) = ve::setup(d)?;
    let spec = TurnSpec {
        beta: -20f64.to_radians(),
        duration: 40.0,
        dt: 0.02,
        autopilot: ap,
        ..TurnSpec::default()
    };
    let ideal = turn(&v, Some(&env), &spec)?;
    let parts = ve::coupled_parts(design, 0.0, false)?;
    let mut t = Table::new(
        "A turn at beta = -20 deg, 0.5 m/s, 40 s (the radius over its last 20 s): the ideal bow, the bow on the mechanism (exact submerged dynamics, servos, sensors, RBF-SMC at the control rate, the flow's loads), and faults on crank 1 at 20 s",
        &[
            "case",
            "turning_radius_m",
            "bow_tracking_rmse_deg",
            "bow_tracking_max_deg",
            "servo1_peak_Nm",
            "servo2_peak_Nm",
            "servo_energy_J",
            "bow_load_peak_My_Nm",
            "outcome",
        ],
    );
    t.row([
        "ideal bow".to_string(),
        f(ideal.turning_radius_m, 3),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        "-".into(),
    ]);
    let mut rows = Vec::new();
    let cases: [(&str, Vec<Fault>); 4] = [
        ("coupled", vec![]),
        (
            "servo off 0.2 s",
            vec![Fault {
                kind: FaultKind::ServoOff,
                joint: 0,
                from: 20.0,
                until: 20.2,
            }],
        ),
        (
            "sensor stuck 0.2 s",
            vec![Fault {
                kind: FaultKind::SensorStuck,
                joint: 0,
                from: 20.0,
                until: 20.2,
            }],
        ),
        (
            "servo off 1 s",
            vec![Fault {
                kind: FaultKind::ServoOff,
                joint: 0,
                from: 20.0,
                until: 21.0,
            }],
        ),
    ];
    for (name, faults) in cases {
        let mut cb = parts.bow(&v, &faults)?;
        match turn_driven(&v, Some(&env), &spec, Some(&mut cb)) {
            Ok(r) => {
                let c = cb.report();
                t.row([
                    name.to_string(),
                    f(r.turning_radius_m, 3),
                    f(c.bow_tracking_rmse_deg, 4),
                    f(c.bow_tracking_max_deg, 3),
                    f(c.servo_torque_peak_nm[0], 3),
                    f(c.servo_torque_peak_nm[1], 3),
                    f(c.servo_energy_j, 3),
                    f(c.bow_load_peak_nm[1], 3),
                    "ridden out".into(),
                ]);
                rows.push(
                    json!({"case": name, "turning_radius_m": r.turning_radius_m, "coupled": c}),
                );
            }
            Err(e) => {
                t.row([
                    name.to_string(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    format!("lost: {e}"),
                ]);
                rows.push(json!({"case": name, "lost": e.to_string()}));
            }
        }
    }
    sections.push(Section {
        title: "The whole loop: the vehicle on its bow's mechanism (beyond the paper)".into(),
        intro: "hugmb-coupled: inside each vehicle step the mechanism runs at the control rate with its exact dynamics submerged \
                (the bow's buoyancy and the water it moves), the servo and sensor models and the on-board controller and limiter, \
                under the flow's moment on the bow; the bow's actual attitude goes back to the vehicle. The mechanism model has \
                no end stops, so a fault that lets the bow fall ends the run (docs/VALIDATION.md, the coupled loop)."
            .into(),
        tables: vec![t],
        figures: vec![],
    });
    Ok(json!({"ideal_turning_radius_m": ideal.turning_radius_m, "cases": rows}))
}

fn vehicle_section(
    design: &Design,
    dir: &Path,
    sections: &mut Vec<Section>,
) -> Result<serde_json::Value> {
    use crate::vehicle as ve;
    let cfd_rows = ve::default_cfd_rows(design)?;
    let d = &ve::VehicleDesign::default_for(design, cfd_rows.as_deref());
    let sw = ve::sweep(d, 300.0, 0.02, None)?;
    let mut figs = ve::write_sweep(dir, &sw)?;
    let gl = ve::glide_study(d, 3.0, 0.02, [0.0; 3], None)?;
    figs.extend(ve::write_glide(dir, &gl)?);
    let sp = ve::run_spiral(d, 20.0, -20.0, 400.0, 0.02, [0.0; 3])?;
    figs.extend(ve::write_spiral(dir, &sp)?);
    let dh = ve::run_depth_hold(d, 1200.0, 0.02, 10.0, 0.05, 0.01, [0.0; 3])?;
    figs.extend(ve::write_depth(dir, &dh, 1200.0)?);
    let margin = ve::depth_margin(d, 1200.0, 0.02)?;
    let tm = ve::margin_table(&margin, 1200.0);
    tm.write_csv(&dir.join("vehicle_depth_hold_margin.csv"))?;
    let [t1, t2, t3] = ve::sweep_tables(&sw);
    let [g1, g2] = ve::glide_tables(&gl);
    let steepest = gl
        .curve
        .iter()
        .map(|p| p.dive.pitch_deg.abs())
        .fold(0.0, f64::max);
    sections.push(Section {
        title: "The whole vehicle (Sects. 2.3, 5): turning, gliding, spiralling, holding depth".into(),
        intro: "hugmb-vehicle: 6-DOF rigid body plus strip-theory added mass (Kirchhoff form, quaternions, NED), the                 geometry-derived loads of every element at its own velocity, buoyancy engine, movable mass, propeller, the bow's                 loads and its shift of mass, the bow's commands checked against the mechanism's reach (Phase II where s = 0                 cannot reach). The masses, actuators and gains are assumptions (the paper gives none). The paper's turning                 numbers come from a 2D CFD of a coasting hull; these are 3D with the speed held by the propeller."
            .into(),
        tables: vec![
            t1,
            t2,
            t3,
            g1,
            g2,
            ve::sensitivity_table(&gl),
            ve::spiral_summary(&sp),
            ve::depth_summary(&dh, 1200.0),
            tm,
            ve::stability_table(&ve::stability(d, &ve::STABILITY_SPEEDS)?),
        ],
        figures: figs,
    });
    Ok(json!({
        "turning_radius_m_at_minus30deg": sw.beta.last().map(|t| t.turning_radius_m),
        "turning_radius_vs_beta": sw.beta.iter().map(|t| json!({"beta_deg": t.beta_deg, "turning_radius_m": t.turning_radius_m})).collect::<Vec<_>>(),
        "turning_radius_vs_bow_ratio": sw.ratio.iter().map(|(k, t)| json!({"bow_ratio": k, "turning_radius_m": t.turning_radius_m})).collect::<Vec<_>>(),
        "inverse_radius_vs_beta_fit": sw.inverse_fit,
        "steady_dive_pitch_without_bow_deg": gl.curve.first().map(|p| p.dive.pitch_deg),
        "steepest_steady_pitch_with_bow_deg": steepest,
        "spiral": sp,
        "depth_hold": dh,
        "max_depth_error_m": dh.max_depth_error_m,
    }))
}

/// The source of each comparison, in order (trajectory facts have several).
fn comparison_sources(facts: &FactsFile) -> Vec<String> {
    let mut out = Vec::new();
    for fact in &facts.fact {
        let n = if matches!(fact.claim, hugmb_design::Claim::Trajectory { .. }) {
            6
        } else {
            1
        };
        let short: String = fact.source.split(':').next().unwrap_or("").to_string();
        for _ in 0..n {
            out.push(short.clone());
        }
    }
    out
}

/// designs/paper_vs_ours.toml: every number the paper reports, where ours
/// comes from (a JSON pointer into report.json or a literal) and the verdict.
const PAPER_VS_OURS: &str = include_str!("../../../designs/paper_vs_ours.toml");

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PvoFile {
    entry: Vec<PvoEntry>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PvoEntry {
    id: String,
    section: String,
    paper: String,
    ours: String,
    #[serde(default)]
    scale: Option<f64>,
    unit: String,
    command: String,
    verdict: String,
    validation: String,
}

/// The paper-vs-ours rows (JSON) and table, "ours" resolved in `summary`.
fn paper_vs_ours(summary: &serde_json::Value) -> Result<(Vec<serde_json::Value>, Table)> {
    let file: PvoFile =
        toml::from_str(PAPER_VS_OURS).map_err(|e| crate::error::CliError::Flag {
            flag: "designs/paper_vs_ours.toml",
            value: "(embedded)".into(),
            allowed: e.to_string(),
        })?;
    let mut t = Table::new(
        "Paper vs ours (every number the paper reports)",
        &[
            "id", "section", "paper", "ours", "unit", "command", "verdict", "why",
        ],
    );
    let mut rows = Vec::new();
    for e in &file.entry {
        const VERDICTS: [&str; 4] = ["reproduced", "differs: explained", "input", "not modelled"];
        if !VERDICTS.contains(&e.verdict.as_str()) {
            return Err(crate::error::CliError::Flag {
                flag: "designs/paper_vs_ours.toml",
                value: format!("{}: verdict {}", e.id, e.verdict),
                allowed: format!("one of {VERDICTS:?}"),
            });
        }
        let ours: serde_json::Value = if e.ours.starts_with('/') {
            let v = summary
                .pointer(&e.ours)
                .and_then(|v| v.as_f64())
                .ok_or_else(|| crate::error::CliError::Flag {
                    flag: "designs/paper_vs_ours.toml",
                    value: format!("{}: ours = {}", e.id, e.ours),
                    allowed: "a pointer to a number in report.json".into(),
                })?;
            json!(v * e.scale.unwrap_or(1.0))
        } else {
            json!(e.ours)
        };
        let shown = match ours.as_f64() {
            Some(v) if v.abs() >= 1e4 => format!("{v:.3e}"),
            Some(v) => f(v, 3),
            None => e.ours.clone(),
        };
        t.row([
            e.id.clone(),
            e.section.clone(),
            e.paper.clone(),
            shown,
            e.unit.clone(),
            e.command.clone(),
            e.verdict.clone(),
            format!("docs/VALIDATION.md row {}", e.validation),
        ]);
        rows.push(json!({
            "id": e.id, "section": e.section, "paper": e.paper, "ours": ours, "unit": e.unit,
            "command": e.command, "verdict": e.verdict, "validation_row": e.validation,
        }));
    }
    Ok((rows, t))
}

/// The committed free-running 2D turns (`designs/cfd/free-turn/<case>/`:
/// `hugmb cfd free-turn` results and their trajectories, 20 rows a second).
const FREE_TURNS: &[(&str, &str, &str)] = &free_turn_cases!(
    "b0",
    "b-10",
    "b-20",
    "b-30",
    "b0-r0.25",
    "b-20-r0.25",
    "b-30-r0.25",
    "b-10-r0.25",
    "b-30-r0.25-v0.25",
    "b-30-r0.25-v1",
    "b-30-r0.25-medium"
);

/// The paper's 2D free-running turn, computed (issue 15, session 9): the
/// committed runs' table and their tracks in plan view.
fn free_turn_section(dir: &Path, sections: &mut Vec<Section>) -> Result<serde_json::Value> {
    use crate::plot::{self, Kind, Series};
    let mut t = Table::new(
        "Free-running 2D section (CFD, coarse mesh; the propeller holds the start's speed along the body's axis)",
        &[
            "case",
            "beta_deg",
            "bow_ratio",
            "speed_m_s",
            "simulated_s",
            "heading_turned_deg",
            "turning_radius_m",
            "whole turns' radii (m)",
            "circle_residual_m",
            "settled (last 3 turns within 2 %)",
            "paper_m",
        ],
    );
    let mut series = Vec::new();
    let mut rows = Vec::new();
    for (name, result, csv) in FREE_TURNS {
        let r: hugmb_cfd::freeturn::FreeTurnResult = committed(
            &format!("designs/cfd/free-turn/{name}/free-turn-result.json"),
            result,
        )?;
        let opt = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| f(x, d));
        // Judged here by the current test on the recorded turns (runs before
        // session 11 stopped on two).
        let settled = r.fit.as_ref().is_some_and(|fit| fit.settled());
        // The paper's Fig 11b (beta) and 12b (bow ratio) at 0.5 m/s.
        let at_half = (r.case.speed_m_s - 0.5).abs() < 1e-9;
        let paper = match (r.case.beta_deg.round() as i64, r.case.bow_ratio) {
            (-30, b) if at_half && (b - 0.125).abs() < 1e-9 => Some(3.616),
            (-30, b) if at_half && (b - 0.25).abs() < 1e-9 => Some(0.392),
            _ => None,
        };
        t.row([
            name.to_string(),
            f(r.case.beta_deg, 0),
            f(r.case.bow_ratio, 3),
            f(r.case.speed_m_s, 2),
            f(r.simulated_s, 1),
            f(r.heading_turned_deg, 0),
            opt(r.turning_radius_m, 3),
            r.fit.as_ref().map_or("-".to_string(), |fit| {
                fit.turn_radii_m
                    .iter()
                    .map(|x| f(*x, 2))
                    .collect::<Vec<_>>()
                    .join(", ")
            }),
            opt(r.circle_residual_m, 3),
            settled.to_string(),
            opt(paper, 3),
        ]);
        // The track in plan view, north along the start's heading.
        let track: Vec<(f64, f64)> = csv
            .lines()
            .skip(1)
            .filter_map(|l| {
                let mut w = l.split(',').skip(1);
                let x: f64 = w.next()?.parse().ok()?;
                let y: f64 = w.next()?.parse().ok()?;
                Some((y, x))
            })
            .collect();
        series.push(Series::new(
            &format!(
                "beta = {:.0} deg, L_B/L = {}, {} m/s",
                r.case.beta_deg, r.case.bow_ratio, r.case.speed_m_s
            ),
            Kind::Line,
            track,
        ));
        rows.push(json!({
            "case": name, "beta_deg": r.case.beta_deg, "bow_ratio": r.case.bow_ratio,
            "speed_m_s": r.case.speed_m_s,
            "turning_radius_m": r.turning_radius_m, "converged_circle": settled,
            "heading_turned_deg": r.heading_turned_deg, "simulated_s": r.simulated_s,
            "paper_m": paper,
        }));
    }
    let fig = "free_turn_tracks.svg";
    plot::plan_chart(
        &dir.join(fig),
        "Free-running 2D section: the centre of mass's track (CFD)",
        "across the start's heading, to starboard (m)",
        "along the start's heading (m)",
        &series,
    )?;
    sections.push(Section {
        title: "The paper's 2D free-running turn, computed (Sect. 2.3, Figs 9-12)".into(),
        intro: "The paper's turning radii (Figs 11-12) come from a 2D body free in surge, sway and yaw. hugmb computes the same \
                kind of run (hugmb cfd free-turn): the hull's 2D section (bow at beta, body, wings across the flow as in the \
                paper's plane) moves with its whole mesh under OpenFOAM's six-DoF solver, a neutrally buoyant prism per metre \
                of span, pushed by a propeller on its axis that holds its start's speed (0.5 m/s but for the Fig 12a pair). The run stops when its last three whole turns \
                agree within 2 %, or at its end; the table says which. The 2D section sheds large vortices from its wings \
                (fixed at straight running, its yaw moment swings through 81 N m per metre peak to peak, eleven times the bow's \
                own mean moment at -30 deg), \
                and the tracks show what that does to the turn: docs/VALIDATION.md (sessions 9 and 10) reads them."
            .into(),
        tables: vec![t],
        figures: vec![(
            fig.into(),
            "The free-running 2D section's tracks (centre of mass) from the committed runs, released heading up the page.".into(),
        )],
    });
    Ok(json!(rows))
}

/// A committed result file (its repository path and its embedded text),
/// parsed; a file that does not parse is the report's error, naming it.
fn committed<T: serde::de::DeserializeOwned>(path: &str, text: &str) -> Result<T> {
    serde_json::from_str(text).map_err(|e| CliError::Flag {
        flag: "report",
        value: path.into(),
        allowed: format!("the committed result: {e}"),
    })
}

/// The bow's mirror pairs on two meshes (session 13): the committed coarse
/// cases and the medium ones of designs/cfd/medium-pairs.toml, as
/// result files named by pose.
macro_rules! pair_case {
    ($dir:literal, $aoa:literal, $alpha:literal, $sign:literal, $b:literal, $s:literal, $mesh:literal) => {
        include_str!(concat!(
            "../../../designs/cfd/",
            $dir,
            "/cases/aoa",
            $aoa,
            "_ss+0.0_a",
            $alpha,
            "_b",
            $sign,
            $b,
            "_s",
            $s,
            "_v0.500_",
            $mesh,
            "/result.json"
        ))
    };
}
/// One pose's pair on both meshes: (AOA, alpha, |beta|, [coarse at -beta,
/// coarse at +beta, medium at -beta, medium at +beta]).
macro_rules! pose {
    ($aoa:literal, $alpha:literal, $beta:literal, $s:literal) => {
        (
            $aoa,
            $alpha,
            $beta,
            [
                pair_case!(
                    "default-sweep-spalding-results",
                    $aoa,
                    $alpha,
                    "-",
                    $beta,
                    $s,
                    "coarse"
                ),
                pair_case!(
                    "default-sweep-spalding-results",
                    $aoa,
                    $alpha,
                    "+",
                    $beta,
                    $s,
                    "coarse"
                ),
                pair_case!(
                    "medium-pairs-results",
                    $aoa,
                    $alpha,
                    "-",
                    $beta,
                    $s,
                    "medium"
                ),
                pair_case!(
                    "medium-pairs-results",
                    $aoa,
                    $alpha,
                    "+",
                    $beta,
                    $s,
                    "medium"
                ),
            ],
        )
    };
}
#[allow(clippy::type_complexity)]
const MESH_PAIRS: &[(&str, &str, &str, [&str; 4])] = &[
    pose!("+0.0", "+0.0", "20.0", "+0.0"),
    pose!("-3.0", "+0.0", "30.0", "-5.5"),
    pose!("+0.0", "+0.0", "30.0", "-5.5"),
    pose!("+3.0", "+0.0", "30.0", "-5.5"),
    pose!("+0.0", "-10.0", "30.0", "-5.2"),
    pose!("+0.0", "+10.0", "30.0", "-5.2"),
];

/// The turn's mesh test (session 13): each mirror pair's antisymmetric
/// yaw moment by part (what turns the vehicle) and its symmetric part (the
/// mesh's own asymmetry), coarse against medium.
fn mesh_pairs_table() -> Result<Table> {
    let mut t = Table::new(
        "The turn's mesh test: the bow's mirror pairs on the coarse and medium meshes; antisymmetric yaw moment N = (N(-beta) - N(+beta)) / 2 by part and in all, the pair's side force Y likewise, and the symmetric part of N (the solution's own asymmetry), N m and N about mid-length (designs/cfd/medium-pairs.toml; docs/VALIDATION.md, session 13: the bow's own moment agrees within 5 %, the net moment, a difference of large parts, by -24 to +15 %, and the fin's wake takes two states on the medium mesh)",
        &[
            "mesh",
            "aoa_deg",
            "alpha_deg",
            "beta_deg",
            "bow_N_Nm",
            "body_N_Nm",
            "fin_N_Nm",
            "total_N_Nm",
            "total_Y_N",
            "symmetric_N_Nm",
        ],
    );
    let read = |text: &str| -> Result<serde_json::Value> {
        committed::<serde_json::Value>("designs/cfd/medium-pairs-results", text)
    };
    let part = |v: &serde_json::Value, name: &str| -> f64 {
        v["parts"]
            .as_array()
            .and_then(|ps| ps.iter().find(|p| p[0] == name))
            .and_then(|p| p[1]["moment"][2].as_f64())
            .unwrap_or(f64::NAN)
    };
    for (aoa, alpha, beta, cases) in MESH_PAIRS {
        for (mesh, minus, plus) in [
            ("coarse", cases[0], cases[1]),
            ("medium", cases[2], cases[3]),
        ] {
            let (m, p) = (read(minus)?, read(plus)?);
            let num = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or(f64::NAN);
            let anti = |a: f64, b: f64| 0.5 * (a - b);
            t.row([
                mesh.to_string(),
                f(aoa.parse::<f64>().unwrap_or(f64::NAN), 1),
                f(alpha.parse::<f64>().unwrap_or(f64::NAN), 1),
                format!("+-{}", beta.trim_end_matches(".0")),
                f(anti(part(&m, "bow"), part(&p, "bow")), 3),
                f(anti(part(&m, "body"), part(&p, "body")), 3),
                f(anti(part(&m, "fin"), part(&p, "fin")), 3),
                f(anti(num(&m, "Mz_Nm"), num(&p, "Mz_Nm")), 3),
                f(anti(num(&m, "Fy_N"), num(&p, "Fy_N")), 3),
                f(0.5 * (num(&m, "Mz_Nm") + num(&p, "Mz_Nm")), 3),
            ]);
        }
    }
    Ok(t)
}

/// The straight case and the +-30 deg pair on the medium mesh by lattice
/// and solver (session 14): (case, lattice, solver, result file's text).
/// designs/cfd/urans/; the offset lattice's steady +-30 deg pair is
/// session 13's (designs/cfd/medium-pairs-results).
const STEADY_OR_NOT: &[(&str, &str, &str, &str)] = &[
    (
        "straight",
        "offset",
        "steady, 400 iterations",
        include_str!("../../../designs/cfd/urans/straight-offset-steady/result.json"),
    ),
    (
        "straight",
        "offset",
        "URANS, 6 L/U from the steady 400",
        include_str!("../../../designs/cfd/urans/straight-offset-urans-6L/result.json"),
    ),
    (
        "straight",
        "mirror",
        "steady, 400 iterations",
        include_str!("../../../designs/cfd/urans/straight-mirror-steady/result.json"),
    ),
    (
        "beta -30",
        "offset",
        "steady (session 13)",
        pair_case!(
            "medium-pairs-results",
            "+0.0",
            "+0.0",
            "-",
            "30.0",
            "-5.5",
            "medium"
        ),
    ),
    (
        "beta +30",
        "offset",
        "steady (session 13)",
        pair_case!(
            "medium-pairs-results",
            "+0.0",
            "+0.0",
            "+",
            "30.0",
            "-5.5",
            "medium"
        ),
    ),
    (
        "beta -30",
        "mirror",
        "steady",
        include_str!("../../../designs/cfd/urans/b-30-mirror-steady/result.json"),
    ),
    (
        "beta +30",
        "mirror",
        "steady",
        include_str!("../../../designs/cfd/urans/b+30-mirror-steady/result.json"),
    ),
];

/// Is the steady flow one? The straight case and the +-30 deg pair on the
/// medium mesh, steady and continued in time, on the offset and the mirror
/// lattice (session 14).
fn steady_or_not_table() -> Result<Table> {
    let mut t = Table::new(
        "Is the steady flow one? The medium mesh (Spalding's law, AOA 0, alpha 0) at beta = 0 and +-30 deg: side force Y and yaw moment N in all and the fin's, N and N m about mid-length; steady SIMPLE runs and their continuations in time (URANS, `hugmb cfd urans`, loads averaged over the run's last part), on the offset lattice of the committed tables and the mirror lattice (`--lattice mirror`). At beta = 0 the body's symmetry allows no Y or N (docs/VALIDATION.md, session 14)",
        &[
            "case",
            "lattice",
            "solver",
            "iterations_or_steps",
            "Y_N",
            "N_Nm",
            "fin_Y_N",
            "fin_N_Nm",
            "converged_or_settled",
        ],
    );
    for (case, lattice, solver, text) in STEADY_OR_NOT {
        let r: hugmb_cfd::CaseResult = committed("designs/cfd/urans", text)?;
        let fin = r
            .parts
            .iter()
            .find(|(n, _)| n == "fin")
            .map_or([f64::NAN; 2], |(_, l)| [l.force[1], l.moment[2]]);
        t.row([
            case.to_string(),
            lattice.to_string(),
            match r.window_s {
                Some(w) => format!("{solver}, mean over t = {:.1}..{:.1} s", w[0], w[1]),
                None => solver.to_string(),
            },
            r.iterations.to_string(),
            f(r.Fy_N, 3),
            f(r.Mz_Nm, 3),
            f(fin[0], 3),
            f(fin[1], 3),
            r.converged.to_string(),
        ]);
    }
    Ok(t)
}

/// The towing-tank validations committed (`hugmb cfd suboff --mesh M`),
/// one per mesh level.
const SUBOFF: &[(&str, &str)] = &[
    (
        "coarse",
        include_str!("../../../designs/cfd/suboff/coarse-validation.json"),
    ),
    (
        "medium",
        include_str!("../../../designs/cfd/suboff/medium-validation.json"),
    ),
    (
        "fine",
        include_str!("../../../designs/cfd/suboff/fine-validation.json"),
    ),
];

/// The 3D pipeline against a towing tank (session 10): the DARPA SUBOFF
/// bare hull's computed drag against Liu & Huang's measurements, per mesh
/// and free stream.
fn suboff_table() -> Result<Table> {
    let mut all = Vec::new();
    for (mesh, text) in SUBOFF {
        all.push(committed::<hugmb_cfd::suboff::Validation>(
            &format!("designs/cfd/suboff/{mesh}-validation.json"),
            text,
        )?);
    }
    Ok(crate::cfd::suboff_table(
        "The 3D pipeline against a towing tank: the DARPA SUBOFF bare hull (Groves et al. 1989), drag against Liu & Huang's (1998) measured resistance, \
         per mesh and free-stream turbulence (designs/cfd/suboff; docs/VALIDATION.md, sessions 10 and 11: `sustained` holds the inlet's 1 %, whose frequency scale damps the boundary layer at this Re; `ambient` holds Menter's omega = 5 U / L)",
        &all,
    ))
}

/// The committed axisymmetric, wall-resolved SUBOFF runs (`hugmb cfd
/// suboff --axisymmetric --mesh M`), one per mesh level.
const SUBOFF_AXI: &[(&str, &str)] = &[
    (
        "coarse",
        include_str!("../../../designs/cfd/suboff/axisymmetric-coarse.json"),
    ),
    (
        "medium",
        include_str!("../../../designs/cfd/suboff/axisymmetric-medium.json"),
    ),
];

/// SUBOFF on a wedge with its wall resolved (session 11): the 3D
/// pipeline's mesh and wall function taken out.
fn suboff_axisymmetric_table() -> Result<Table> {
    let mut rows = Vec::new();
    for (mesh, text) in SUBOFF_AXI {
        let r: Vec<hugmb_cfd::axisym::AxiResult> = committed(
            &format!("designs/cfd/suboff/axisymmetric-{mesh}.json"),
            text,
        )?;
        rows.extend(r);
    }
    Ok(crate::cfd::axisym_table(
        "The DARPA SUBOFF bare hull on a 5 deg wedge with its wall resolved (y+ about 1; the same k-omega SST, dictionaries and \
         ambient free stream as the 3D cases, without snappyHexMesh or a wall function; `hugmb cfd suboff --axisymmetric`, \
         designs/cfd/suboff; docs/VALIDATION.md, session 11)",
        &rows,
    ))
}

/// The wall treatment on a flat plate (session 11): the committed result
/// of `hugmb cfd plate`.
fn plate_table() -> Result<Table> {
    let rows: Vec<hugmb_cfd::plate::PlateResult> = committed(
        "designs/cfd/plate/plate-study.json",
        include_str!("../../../designs/cfd/plate/plate-study.json"),
    )?;
    let mut t = Table::new(
        "The wall treatment of nu_t on a smooth flat plate (2D, k-omega SST, the 3D cases' dictionaries; `hugmb cfd plate`, designs/cfd/plate; \
         docs/VALIDATION.md, session 11): C_F against the same model with the wall resolved (y+ about 1) and against Schoenherr's turbulent plate line. \
         The glider's first cells lie at y+ 14-33 (Re 6.7e5), SUBOFF's at 110-270 (Re 1.17e7)",
        &[
            "Re_L",
            "freestream",
            "wall",
            "y+ mean",
            "C_F",
            "C_F / resolved",
            "C_F / Schoenherr",
            "converged (iterations)",
        ],
    );
    for r in &rows {
        t.row([
            format!("{:.2e}", r.case.reynolds),
            r.case.freestream.name().to_string(),
            r.case.wall.name().to_string(),
            f(r.y_plus_mean, 1),
            format!("{:.3e}", r.c_f),
            r.c_f_over_resolved(&rows).map_or("-".into(), |v| f(v, 3)),
            f(r.c_f / r.c_f_schoenherr, 3),
            format!("{} ({})", r.converged, r.iterations),
        ]);
    }
    Ok(t)
}

/// The local skin friction along the plate at the glider's Re, each wall
/// treatment at the glider's y+ against the resolved wall and Schlichting's
/// turbulent line (the committed `hugmb cfd plate`).
/// The straight case continued in time (session 14): its yaw moment and
/// the fin's side force against time from the steady state, beside the
/// steady values.
fn urans_figure(dir: &Path) -> Result<(String, String)> {
    use crate::plot::{self, Kind, Ref, Series};
    let text = include_str!("../../../designs/cfd/urans/straight-offset-urans-6L/history.csv");
    let rows: Vec<[f64; 5]> = text
        .lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l.split(',').filter_map(|x| x.parse().ok()).collect();
            (v.len() == 5).then(|| [v[0], v[1], v[2], v[3], v[4]])
        })
        .collect();
    if rows.len() < 10 {
        return Err(CliError::Flag {
            flag: "report",
            value: "designs/cfd/urans/straight-offset-urans-6L/history.csv".into(),
            allowed: "the committed history (t_s, Y_N, N_Nm, fin_Y_N, fin_N_Nm)".into(),
        });
    }
    let steady: hugmb_cfd::CaseResult = committed(
        "designs/cfd/urans/straight-offset-steady",
        include_str!("../../../designs/cfd/urans/straight-offset-steady/result.json"),
    )?;
    let series = vec![
        Series::new(
            "yaw moment N, URANS",
            Kind::Line,
            rows.iter().map(|r| (r[0], r[2])).collect(),
        ),
        Series::new(
            "fin's side force Y, URANS (N)",
            Kind::Line,
            rows.iter().map(|r| (r[0], r[3])).collect(),
        ),
    ];
    let refs = [
        Ref::H(steady.Mz_Nm, "yaw moment N, steady (400 iterations)".into()),
        // Zero, what the body's symmetry asks: the axis's own 0.0 names it.
        Ref::H(0.0, String::new()),
    ];
    let fig = "urans_straight.svg";
    plot::chart(
        &dir.join(fig),
        "The straight case (beta = 0, AOA 0, medium mesh) continued in time from its steady state",
        "time from the steady state, s (L / U = 3.2 s)",
        "N (N m) and fin Y (N)",
        &series,
        &refs,
    )?;
    Ok((
        fig.into(),
        "The medium mesh's straight case, whose steady run settles on a yaw moment of 0.11 N m and a fin side force of \
         -0.12 N that the body's symmetry does not allow, continued in time (URANS, `hugmb cfd urans`, offset lattice): \
         the asymmetric state holds for about 2 L/U and then decays; over the last 3 of 6 L/U its mean is half the steady \
         value and still falling (docs/VALIDATION.md, session 14)."
            .into(),
    ))
}

fn plate_figure(dir: &Path) -> Result<(String, String)> {
    use crate::plot::{self, Kind, Series};
    let rows: Vec<hugmb_cfd::plate::PlateResult> = committed(
        "designs/cfd/plate/plate-study.json",
        include_str!("../../../designs/cfd/plate/plate-study.json"),
    )?;
    let glider = |r: &&hugmb_cfd::plate::PlateResult| {
        r.case.reynolds == 6.7e5
            && r.case.freestream == hugmb_cfd::Freestream::Ambient
            && (r.case.wall == hugmb_cfd::plate::PlateWall::Resolved
                || r.case.y_plus_target >= 15.0)
    };
    let mut series: Vec<Series> = rows
        .iter()
        .filter(glider)
        .map(|r| {
            let label = match r.case.wall {
                hugmb_cfd::plate::PlateWall::Resolved => "resolved wall (y+ 1)".to_string(),
                w => format!("{} (y+ {:.0})", w.name(), r.y_plus_mean),
            };
            Series::new(
                &label,
                Kind::Line,
                r.local.iter().map(|l| (l.x, 1e3 * l.c_f)).collect(),
            )
        })
        .collect();
    if let Some(r) = rows.iter().find(glider) {
        series.push(Series::new(
            "Schlichting's turbulent line, 0.0592 Re_x^-0.2",
            Kind::Dashed,
            r.local
                .iter()
                .map(|l| (l.x, 1e3 * l.c_f_schlichting))
                .collect(),
        ));
    }
    let fig = "plate_local_friction.svg";
    plot::chart(
        &dir.join(fig),
        "Flat plate at the glider's Re (6.7e5): local skin friction along the plate",
        "x / L",
        "local C_f (x 1e-3)",
        &series,
        &[],
    )?;
    Ok((
        fig.into(),
        "The flat plate at the glider's Reynolds number (k-omega SST, Menter's ambient free stream): the resolved wall \
         is transitional for most of the plate; Spalding's law stays 5-12 % under the local turbulent line (Schlichting's, \
         strictly for Re_x above 5e5) over the aft half at either y+, and its mean C_F within 4 % of Schoenherr's; \
         nutk's moves with the first cell's y+ (docs/VALIDATION.md, session 11)."
            .into(),
    ))
}

/// Where the 3D SUBOFF cases lose or gain friction (session 12): the local
/// skin friction along the hull at 5.92 kn on the medium 3D mesh with
/// either wall function and on the wall-resolved wedge, all with Menter's
/// ambient free stream (the committed `hugmb cfd wall ... --json`).
fn suboff_wall_figure(dir: &Path) -> Result<(String, String)> {
    use crate::plot::{self, Kind, Series};
    let profiles: Vec<hugmb_cfd::wall::WallProfile> = committed(
        "designs/cfd/suboff/wall-profiles.json",
        include_str!("../../../designs/cfd/suboff/wall-profiles.json"),
    )?;
    let series: Vec<Series> = profiles
        .iter()
        .map(|p| {
            let label = match p.kind.as_str() {
                "wedge" => "wedge, wall resolved (y+ about 1)".to_string(),
                _ => format!("3D medium mesh, {} wall function", p.wall),
            };
            Series::new(
                &label,
                if p.kind == "wedge" {
                    Kind::Dashed
                } else {
                    Kind::Line
                },
                p.bins.iter().map(|b| (b.xi, 1e3 * b.c_f)).collect(),
            )
        })
        .collect();
    let fig = "suboff_wall_friction.svg";
    plot::chart(
        &dir.join(fig),
        "DARPA SUBOFF at 5.92 kn (Re 1.17e7): local skin friction along the hull",
        "distance from the nose / L",
        "local C_f (x 1e-3)",
        &series,
        &[],
    )?;
    Ok((
        fig.into(),
        "Where the 3D SUBOFF cases' friction goes (`hugmb cfd wall`, designs/cfd/suboff/wall-profiles.json; \
         docs/VALIDATION.md, session 12): with nutk's wall function and Menter's ambient free stream the first fifth of \
         the hull keeps a laminar-like boundary layer (nutk takes y+ from k, which is near zero there, and so gives the \
         laminar stress), 11.5 N less friction there than on the wedge; Spalding's law, which takes u_tau from the \
         velocity, is turbulent from the nose as the wedge is, and 6.5 % under the wedge's friction over the rest. \
         Its pressure drag is 2.3 times the wedge's: the 3D mesh's remaining error."
            .into(),
    ))
}

/// The 2D unsteady path's validation (session 8): the committed result of
/// `hugmb cfd cylinder --re 100 --mesh coarse` against the published values.
fn cylinder_table() -> Result<Table> {
    let r: serde_json::Value = committed(
        "designs/cfd/cylinder-re100/coarse-result.json",
        include_str!("../../../designs/cfd/cylinder-re100/coarse-result.json"),
    )?;
    let n = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let mut t = Table::new(
        &format!(
            "The 2D unsteady path (overset, overPimpleDyMFoam) on a cylinder at Re = 100: {} cells, {} periods, {} steps (designs/cfd/cylinder-re100)",
            r["cells"], r["periods"], r["steps"]
        ),
        &["quantity", "hugmb", "published", "error_pct", "source"],
    );
    for (name, key, src) in [
        (
            "Strouhal number",
            "strouhal",
            "Williamson 1988 (experiments' fit)",
        ),
        (
            "mean drag coefficient",
            "cd_mean",
            "Park, Kwon and Choi 1998 (2D computation)",
        ),
        ("lift amplitude", "cl_amplitude", "Park, Kwon and Choi 1998"),
    ] {
        t.row([
            name.to_string(),
            f(n(&r[key]), 4),
            f(n(&r["reference"][key]), 4),
            f(n(&r["error_pct"][key]), 2),
            src.to_string(),
        ]);
    }
    Ok(t)
}
