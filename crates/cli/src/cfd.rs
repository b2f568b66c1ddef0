//! `hugmb cfd`: OpenFOAM virtual captive tests (hugmb-cfd) from the command
//! line: check, case, run, sweep (with a progress bar), collect, slurm.

use crate::analysis::hull_params;
use crate::args::{CfdCaseArgs, CfdCommand, MeshArg};
use crate::error::{CliError, Result};
use crate::output::{Table, f, print_json, write_text};
use hugmb_cfd::sweep::{self, Event, Manifest, Setup, SweepOptions};
use hugmb_cfd::{Body, CaseSpec, Inflow, MeshLevel, RunOptions};
use hugmb_design::Design;
use hugmb_mechanism::Attitude;
use serde_json::json;

/// Sea water at 15 C, m^2/s (ITTC 2011 fresh and sea water tables); the
/// hydro model's value.
const NU_SEA: f64 = 1.19e-6;

/// Speed of the paper's CFD and of the default sweep, m/s.
const DESIGN_SPEED: f64 = 0.5;

pub fn cfd(design: &Design, c: &CfdCommand) -> Result<()> {
    match c {
        CfdCommand::Check { json } => check(*json),
        CfdCommand::Case(a) => case(design, a),
        CfdCommand::Run(a) => {
            let opts = RunOptions {
                np: a.np,
                max_iter: a.max_iter,
                window: a.test.window,
                tol: a.test.tol,
                ..RunOptions::default()
            };
            let bar = run_bar("ETA to the limit");
            let section = hugmb_cfd::run::case_info(&a.dir).is_ok_and(|i| i.is_transient());
            let mut progress = |done: f64, total: f64| {
                if let Some(b) = &bar {
                    b.set_position((1000.0 * done / total).clamp(0.0, 1000.0) as u64);
                    b.set_message(if section {
                        format!("t = {done:.1} of {total:.0} s")
                    } else {
                        format!("iteration {done:.0} of {total:.0}")
                    });
                }
            };
            let r = hugmb_cfd::run::run_case_with_progress(&a.dir, &opts, false, &mut progress)?;
            if let Some(b) = bar {
                b.finish_and_clear();
            }
            sweep::record_result(&a.dir, &r)?;
            if a.json {
                return print_json(&r);
            }
            let mut t = Table::new(
                &format!(
                    "{}: loads in body axes about x = {:.3} m",
                    a.dir.display(),
                    r.x_ref_m
                ),
                &["quantity", "value", "unit"],
            );
            for (k, v, u) in [
                ("X", r.Fx_N, "N"),
                ("Y", r.Fy_N, "N"),
                ("Z", r.Fz_N, "N"),
                ("K", r.Mx_Nm, "N m"),
                ("M", r.My_Nm, "N m"),
                ("N", r.Mz_Nm, "N m"),
                ("drag", r.drag_N, "N"),
                ("y+ mean / max", r.yplus_mean, ""),
            ] {
                t.row([k.to_string(), f(v, 4), u.to_string()]);
            }
            t.row([
                "converged / iterations / cells".into(),
                format!("{} / {} / {}", r.converged, r.iterations, r.cells),
                String::new(),
            ]);
            t.row(["wall time".into(), f(r.wall_s, 1), "s".into()]);
            out!("{}", t.render());
            outln!("wrote {}", a.dir.join(sweep::RESULT_FILE).display());
            Ok(())
        }
        CfdCommand::Sweep(a) => {
            let (points, setup) = plan(design, &a.manifest, a.np, &a.model)?;
            let opts = SweepOptions {
                jobs: a.jobs as usize,
                run: RunOptions {
                    np: a.np,
                    window: a.test.window,
                    tol: a.test.tol,
                    ..RunOptions::default()
                },
                retry_failed: a.retry_failed,
            };
            let bar = indicatif::ProgressBar::new(points.len() as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:30} {pos}/{len} cases, {elapsed} elapsed, ETA {eta} {msg}",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            let progress = |e: Event| match e {
                Event::Started { id } => bar.set_message(format!("running {id}")),
                Event::Finished {
                    id,
                    computed,
                    wall_s,
                } => {
                    bar.inc(1);
                    if computed {
                        bar.println(format!("done   {id} ({wall_s:.0} s)"));
                    }
                }
                Event::Failed { id, why } => {
                    bar.inc(1);
                    bar.println(format!("FAILED {id}: {why}"));
                }
            };
            let s = sweep::run_sweep(&a.out, &points, &setup, &opts, &progress)?;
            bar.finish_and_clear();
            if a.json {
                return print_json(&s);
            }
            outln!(
                "{} cases: {} finished before, {} computed now ({} of them continued under the stricter test), {} failed (sweep folder {})",
                s.cases,
                s.already_done,
                s.computed,
                s.tightened,
                s.failed,
                a.out.display()
            );
            for (id, why) in &s.failures {
                outln!("  failed {id}: {why}");
            }
            Ok(())
        }
        CfdCommand::Gci(a) => gci(a),
        CfdCommand::Cylinder(a) => cylinder(a),
        CfdCommand::FreeTurn(a) => free_turn(design, a),
        CfdCommand::Plugin(a) => {
            let p = build_plugin(a.openfoam_src.as_deref())?;
            if a.json {
                return print_json(&json!({ "plugin": p }));
            }
            outln!("{}", p.display());
            Ok(())
        }
        CfdCommand::Field(a) => field(a),
        CfdCommand::Wall(a) => wall(a),
        CfdCommand::Urans(a) => urans(a),
        CfdCommand::Suboff(a) => suboff(a),
        CfdCommand::Plate(a) => plate(a),
        CfdCommand::Collect(a) => {
            let (mut rows, missing) = sweep::collect_all(&a.dir)?;
            if a.symmetrize {
                let (df, dm) = sweep::symmetrize(&mut rows);
                outln!("made mirror pairs symmetric: removed up to {df:.4} N and {dm:.4} N m");
            }
            if a.mirror {
                let n = sweep::mirror_missing(&mut rows);
                outln!("added {n} mirror images of rows without one");
            }
            if rows.is_empty() {
                return Err(CliError::Flag {
                    flag: "DIR",
                    value: a
                        .dir
                        .iter()
                        .map(|d| d.display().to_string())
                        .collect::<Vec<_>>()
                        .join(" "),
                    allowed: "a sweep folder with at least one finished case".into(),
                });
            }
            write_text(&a.out, &sweep::rows_to_csv(&rows)?)?;
            outln!(
                "wrote {} rows to {} ({} case folders not finished)",
                rows.len(),
                a.out.display(),
                missing.len()
            );
            Ok(())
        }
        CfdCommand::Slurm(a) => {
            let (points, setup) = plan(design, &a.manifest, a.np, &a.model)?;
            let files = sweep::write_slurm(&a.out, &points, &setup)?;
            outln!("wrote {} cases and:", points.len());
            for p in files {
                outln!("  {}", p.display());
            }
            outln!("submit with: cd {} && sbatch job.sh", a.out.display());
            Ok(())
        }
    }
}

/// A bar of 1000 steps over a run's progress, on a terminal only (quiet when
/// stderr is piped); `eta` names what its ETA is to.
fn run_bar(eta: &str) -> Option<indicatif::ProgressBar> {
    std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template(&format!(
                "{{bar:30}} {{msg}}, {{elapsed}} elapsed, {eta} {{eta}}"
            ))
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    })
}

fn check(json_out: bool) -> Result<()> {
    let inst = hugmb_cfd::run::installation()?;
    if json_out {
        return print_json(&json!({
            "found": true,
            "version": inst.version,
            "simpleFoam": inst.simple_foam,
            "WM_PROJECT_DIR": inst.project_dir,
            "mpirun": inst.mpirun,
        }));
    }
    outln!(
        "OpenFOAM {} ({}; WM_PROJECT_DIR {}); MPI: {}",
        inst.version,
        inst.simple_foam.display(),
        inst.project_dir.display(),
        inst.mpirun
            .as_ref()
            .map_or("not found".to_string(), |p| p.display().to_string())
    );
    Ok(())
}

fn level(m: MeshArg) -> MeshLevel {
    match m {
        MeshArg::Draft => MeshLevel::Draft,
        MeshArg::Coarse => MeshLevel::Coarse,
        MeshArg::Medium => MeshLevel::Medium,
        MeshArg::Fine => MeshLevel::Fine,
    }
}

/// The bow pose must be one the mechanism can take.
fn check_pose(design: &Design, alpha_deg: f64, beta_deg: f64, s_mm: f64) -> Result<()> {
    let att = Attitude::new(alpha_deg.to_radians(), beta_deg.to_radians());
    hugmb_mechanism::inverse(&design.geometry, att, s_mm * 1e-3).map_err(CliError::kin(
        format!("cfd bow at alpha = {alpha_deg} deg, beta = {beta_deg} deg, s = {s_mm} mm"),
    ))?;
    Ok(())
}

/// A section has no stroke; its bow's angle must be one the mechanism
/// reaches at some stroke (beta = -30 deg needs s < 0).
fn check_section_pose(design: &Design, beta_deg: f64) -> Result<()> {
    let g = &design.geometry;
    let n = 200;
    let reached = (0..=n).any(|k| {
        let s = g.s_min() + (g.s_max() - g.s_min()) * k as f64 / n as f64;
        check_pose(design, 0.0, beta_deg, s * 1e3).is_ok()
    });
    if reached {
        Ok(())
    } else {
        check_pose(design, 0.0, beta_deg, 0.0)
    }
}

fn plan(
    design: &Design,
    manifest: &std::path::Path,
    np: u32,
    model: &crate::args::CfdModelArgs,
) -> Result<(Vec<sweep::Point>, Setup)> {
    let m = Manifest::read(manifest)?;
    let points = m.points(DESIGN_SPEED)?;
    for p in &points {
        if p.section {
            check_section_pose(design, p.beta_deg)?;
        } else {
            check_pose(design, p.alpha_deg, p.beta_deg, p.s_mm)?;
        }
    }
    let (freestream, wall, lattice) = model.values();
    let setup = Setup {
        hull: hull_params(design)?,
        rho: design.file.hull.water_density_kg_m3,
        nu: NU_SEA,
        np,
        freestream,
        wall,
        lattice,
    };
    Ok((points, setup))
}

fn case(design: &Design, a: &CfdCaseArgs) -> Result<()> {
    let body = match &a.stl {
        Some(path) => Body::from_stl(
            path,
            a.length_m.unwrap_or(f64::NAN),
            a.ref_area_m2.unwrap_or(f64::NAN),
        )?,
        None if a.section => {
            if a.alpha != 0.0 || a.s != 0.0 {
                return Err(CliError::Flag {
                    flag: if a.alpha != 0.0 { "--alpha" } else { "--s" },
                    value: if a.alpha != 0.0 { a.alpha } else { a.s }.to_string(),
                    allowed: "0 for a 2D section (the bow turns by beta in its plane, no stroke)"
                        .into(),
                });
            }
            check_section_pose(design, a.beta)?;
            Body::section(&hull_params(design)?, a.beta.to_radians())
        }
        None => {
            check_pose(design, a.alpha, a.beta, a.s)?;
            let att = Attitude::new(a.alpha.to_radians(), a.beta.to_radians());
            Body::from_hull(&hull_params(design)?, att, a.s * 1e-3)
        }
    };
    let (freestream, wall, lattice) = a.model.values();
    let spec = CaseSpec {
        body,
        inflow: Inflow {
            speed: a.speed,
            aoa: a.aoa.to_radians(),
            sideslip: a.sideslip.to_radians(),
            pitch_rate: a.pitch_rate.to_radians(),
            yaw_rate: a.yaw_rate.to_radians(),
        },
        rho: a.rho.unwrap_or(design.file.hull.water_density_kg_m3),
        nu: a.nu.unwrap_or(NU_SEA),
        mesh: level(a.mesh),
        max_iter: a.max_iter,
        np: a.np,
        freestream,
        wall,
        lattice,
    };
    spec.write(&a.out)?;
    let re = a.speed * spec.body.length / spec.nu;
    if a.json {
        return print_json(&json!({
            "dir": a.out, "mesh": spec.mesh.name(), "parts": spec.body.parts,
            "reynolds": re, "water_velocity_m_s": spec.inflow.water_velocity(),
            "x_ref_m": spec.body.x_ref, "ref_area_m2": spec.body.ref_area,
            "application": spec.application(),
            "rotation_axis_point_m": spec.inflow.rotating_frame(spec.body.x_ref).map(|f| f.origin),
            "section": spec.body.section,
        }));
    }
    outln!(
        "wrote the {} case to {} (parts {}; Re = {:.3e}; run it with: hugmb cfd run {})",
        spec.mesh.name(),
        a.out.display(),
        spec.body.parts.join(", "),
        re,
        a.out.display()
    );
    Ok(())
}

/// `hugmb cfd gci`: the grid convergence of each load of three finished
/// cases (the same case on three meshes).
fn gci(a: &crate::args::CfdGciArgs) -> Result<()> {
    let read = |dir: &std::path::Path| -> Result<hugmb_cfd::CaseResult> {
        let p = if dir.is_dir() {
            dir.join("result.json")
        } else {
            dir.to_path_buf()
        };
        let text = hugmb_design::read_text(&p, hugmb_design::MAX_INPUT_BYTES)?;
        serde_json::from_str(&text).map_err(|e| CliError::Flag {
            flag: "cfd gci",
            value: p.display().to_string(),
            allowed: format!("a finished case's result.json: {e}"),
        })
    };
    let r = [read(&a.fine)?, read(&a.medium)?, read(&a.coarse)?];
    let cells = r.each_ref().map(|x| x.cells as f64);
    type Pick = fn(&hugmb_cfd::CaseResult) -> f64;
    let quantities: [(&str, Pick); 6] = [
        ("drag_N", |x| x.drag_N),
        ("Fy_N", |x| x.Fy_N),
        ("Fz_N", |x| x.Fz_N),
        ("Mx_Nm", |x| x.Mx_Nm),
        ("My_Nm", |x| x.My_Nm),
        ("Mz_Nm", |x| x.Mz_Nm),
    ];
    let mut rows = Vec::new();
    let mut t = Table::new(
        &format!(
            "Grid convergence (Celik et al. 2008), cells {} / {} / {}",
            cells[0], cells[1], cells[2]
        ),
        &[
            "quantity",
            "fine",
            "medium",
            "coarse",
            "order_p",
            "extrapolated",
            "e_a_pct",
            "gci_fine_pct",
            "note",
        ],
    );
    for (name, pick) in quantities {
        let phi = r.each_ref().map(pick);
        match hugmb_cfd::gci::gci(phi, cells) {
            Ok(g) => {
                t.row([
                    name.to_string(),
                    f(phi[0], 5),
                    f(phi[1], 5),
                    f(phi[2], 5),
                    f(g.order, 3),
                    f(g.extrapolated, 5),
                    f(100.0 * g.approx_rel_error, 2),
                    f(100.0 * g.gci_fine, 2),
                    if g.oscillatory {
                        "oscillatory".into()
                    } else {
                        String::new()
                    },
                ]);
                rows.push(json!({"quantity": name, "gci": g}));
            }
            Err(e) => {
                t.row([
                    name.to_string(),
                    f(phi[0], 5),
                    f(phi[1], 5),
                    f(phi[2], 5),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    e.to_string(),
                ]);
                rows.push(json!({"quantity": name, "error": e.to_string()}));
            }
        }
    }
    if a.json {
        return print_json(&json!({"cells": cells, "quantities": rows}));
    }
    out!("{}", t.render());
    Ok(())
}

/// `cfd cylinder`: writes the case unless the folder holds it, runs it to
/// periodic shedding with a progress bar on a terminal, and compares.
fn urans(a: &crate::args::CfdUransArgs) -> Result<()> {
    use hugmb_cfd::urans::{self, UransPlan};
    let plan = UransPlan {
        lengths: a.lengths,
        average_lengths: a.average,
        max_co: a.max_co,
        outer: a.outer,
        ..UransPlan::default()
    };
    let info = match hugmb_cfd::run::case_info(&a.out) {
        Ok(existing) => {
            let Some(p) = &existing.transient else {
                return Err(CliError::Flag {
                    flag: "--out",
                    value: a.out.display().to_string(),
                    allowed: "a new folder, or one holding a continuation (it holds a steady case, left untouched)".into(),
                });
            };
            let same = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
            if !(same(p.max_co, plan.max_co) && p.outer == plan.outer) {
                return Err(CliError::Flag {
                    flag: "--out",
                    value: a.out.display().to_string(),
                    allowed: format!(
                        "the continuation's own numerics to resume it (--max-co {} --outer {}; --lengths and --average may change), or a new folder",
                        p.max_co, p.outer
                    ),
                });
            }
            if same(p.lengths, plan.lengths) && same(p.average_lengths, plan.average_lengths) {
                existing
            } else {
                // A longer (or shorter) run of the same continuation.
                urans::set_length(&a.out, plan.lengths, plan.average_lengths)?
            }
        }
        Err(_) if std::fs::read_dir(&a.out).is_ok_and(|mut d| d.next().is_some()) => {
            return Err(CliError::Flag {
                flag: "--out",
                value: a.out.display().to_string(),
                allowed: "a new or empty folder, or one holding a continuation (it holds something else, left untouched)".into(),
            });
        }
        Err(_) => {
            let info = urans::write_continuation(&a.steady, &a.out, &plan)?;
            eprintln!(
                "wrote the continuation of {} (from its iteration {}) to {}",
                a.steady.display(),
                info.transient.as_ref().map_or(0.0, |p| p.from_iteration),
                a.out.display()
            );
            info
        }
    };
    let lu = info.length / info.inflow.speed;
    let opts = RunOptions {
        np: a.np,
        ..RunOptions::default()
    };
    let bar = run_bar("ETA to the end time");
    let mut progress = |t: f64, end: f64| {
        if let Some(b) = &bar {
            b.set_position((1000.0 * t / end).clamp(0.0, 1000.0) as u64);
            b.set_message(format!("t = {:.2} of {:.0} L/U", t / lu, end / lu));
        }
    };
    let r = hugmb_cfd::run::run_case_with_progress(&a.out, &opts, true, &mut progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    sweep::record_result(&a.out, &r)?;
    if a.json {
        return print_json(&r);
    }
    let w = r.window_s.unwrap_or([f64::NAN; 2]);
    let d = r.drift.unwrap_or([f64::NAN; 6]);
    let mut t = Table::new(
        &format!(
            "{}: loads averaged over t = {:.2}..{:.2} s ({:.1}..{:.1} L/U), body axes about x = {:.3} m",
            a.out.display(),
            w[0],
            w[1],
            w[0] / lu,
            w[1] / lu,
            r.x_ref_m
        ),
        &[
            "quantity",
            "mean",
            "range",
            "drift (2nd half - 1st)",
            "unit",
        ],
    );
    let m = [r.Fx_N, r.Fy_N, r.Fz_N, r.Mx_Nm, r.My_Nm, r.Mz_Nm];
    for (k, (name, unit)) in [
        ("X", "N"),
        ("Y", "N"),
        ("Z", "N"),
        ("K", "N m"),
        ("M", "N m"),
        ("N", "N m"),
    ]
    .iter()
    .enumerate()
    {
        t.row([
            (*name).to_string(),
            f(m[k], 5),
            f(r.swing[k], 5),
            f(d[k], 5),
            (*unit).to_string(),
        ]);
    }
    out!("{}", t.render());
    outln!(
        "{} (time steps {}, simulated {:.2} s, {:.0} s wall, {} cells)",
        if r.converged {
            "settled: the window's halves agree"
        } else {
            "not settled: the window's halves differ (or the run is not at its end)"
        },
        r.iterations,
        r.simulated_s.unwrap_or(0.0),
        r.wall_s,
        r.cells
    );
    outln!("wrote {}", a.out.join(sweep::RESULT_FILE).display());
    Ok(())
}

fn cylinder(a: &crate::args::CfdCylinderArgs) -> Result<()> {
    use hugmb_cfd::flow2d::{self, Cylinder2d, UnsteadyOptions};
    let spec = Cylinder2d::new(a.re, level(a.mesh), a.end)?;
    match flow2d::info(&a.out) {
        Ok(existing) => {
            if existing.kind != "cylinder"
                || existing.reynolds != a.re
                || existing.mesh != spec.mesh
            {
                return Err(CliError::Flag {
                    flag: "--out",
                    value: a.out.display().to_string(),
                    allowed: format!(
                        "a new folder, or the same case (it holds a {} case at Re = {}, mesh {})",
                        existing.kind,
                        existing.reynolds,
                        existing.mesh.name()
                    ),
                });
            }
            // A longer or shorter run of the same case: only its end moves.
            let end_s = a.end * Cylinder2d::DIAMETER / Cylinder2d::SPEED;
            if existing.end_time_s != end_s {
                flow2d::set_end(&a.out, end_s)?;
            }
        }
        Err(_) if std::fs::read_dir(&a.out).is_ok_and(|mut d| d.next().is_some()) => {
            return Err(CliError::Flag {
                flag: "--out",
                value: a.out.display().to_string(),
                allowed: "a new or empty folder, or one holding this cylinder case (it holds something else, left untouched)".into(),
            });
        }
        Err(_) => {
            let info = spec.write(&a.out)?;
            eprintln!(
                "wrote the cylinder case ({} cells) to {}",
                info.cells,
                a.out.display()
            );
        }
    }
    let opts = UnsteadyOptions {
        np: a.np,
        stop_when_periodic: !a.no_stop,
        ..UnsteadyOptions::default()
    };
    let bar = run_bar("ETA to the end time");
    let mut progress = |t: f64, end: f64| {
        if let Some(b) = &bar {
            b.set_position((1000.0 * t / end).clamp(0.0, 1000.0) as u64);
            b.set_message(format!("t = {t:.1} of {end:.0} D/U"));
        }
    };
    let r = flow2d::run_cylinder(&a.out, &opts, &mut progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let st_ref = flow2d::strouhal_williamson(a.re);
    let park = (a.re == 100.0).then_some(flow2d::PARK_1998_RE100);
    let pct = |v: f64, reference: f64| 100.0 * (v / reference - 1.0);
    let s = &r.shedding;
    let doc = json!({
        "reynolds": a.re,
        "mesh": spec.mesh.name(),
        "strouhal": s.strouhal,
        "cd_mean": s.cd_mean,
        "cd_amplitude": s.cd_amplitude,
        "cl_amplitude": s.cl_amplitude,
        "cl_rms": s.cl_rms,
        "periods": s.periods,
        "converged": s.periodic,
        "period_spread": s.period_spread,
        "amplitude_spread": s.amplitude_spread,
        "simulated_s": r.simulated_s,
        "steps": r.steps,
        "cells": r.case.cells,
        "wall_s": r.wall_s,
        "s_per_step": r.s_per_step,
        "np": r.np,
        "reference": {
            "strouhal": st_ref,
            "strouhal_source": "Williamson (1988), Phys. Fluids 31, 2742: St = -3.3265/Re + 0.1816 + 1.6e-4 Re",
            "cd_mean": park.map(|p| p.0),
            "cl_amplitude": park.map(|p| p.1),
            "cd_source": park.map(|_| "Park, Kwon and Choi (1998), KSME Int. J. 12, 1200, Table 1 (2D computation, Re = 100)"),
        },
        "error_pct": {
            "strouhal": pct(s.strouhal, st_ref),
            "cd_mean": park.map(|p| pct(s.cd_mean, p.0)),
            "cl_amplitude": park.map(|p| pct(s.cl_amplitude, p.1)),
        },
    });
    let text = serde_json::to_string_pretty(&doc).map_err(|e| CliError::Flag {
        flag: "cfd cylinder",
        value: a.out.display().to_string(),
        allowed: format!("a result that serialises: {e}"),
    })?;
    sweep::write_atomic(&a.out.join("result.json"), &(text + "\n"))?;
    if a.json {
        return print_json(&doc);
    }
    let mut t = Table::new(
        &format!(
            "2D cylinder at Re = {} ({} mesh, {} cells): {} periods, {}",
            a.re,
            spec.mesh.name(),
            r.case.cells,
            s.periods,
            if s.periodic {
                "periodic"
            } else {
                "NOT yet periodic"
            }
        ),
        &["quantity", "hugmb", "reference", "error_pct"],
    );
    let opt = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| f(x, d));
    t.row([
        "Strouhal number".to_string(),
        f(s.strouhal, 4),
        f(st_ref, 4),
        f(pct(s.strouhal, st_ref), 2),
    ]);
    t.row([
        "mean drag coefficient".to_string(),
        f(s.cd_mean, 4),
        opt(park.map(|p| p.0), 3),
        opt(park.map(|p| pct(s.cd_mean, p.0)), 2),
    ]);
    t.row([
        "lift amplitude".to_string(),
        f(s.cl_amplitude, 4),
        opt(park.map(|p| p.1), 3),
        opt(park.map(|p| pct(s.cl_amplitude, p.1)), 2),
    ]);
    out!("{}", t.render());
    outln!(
        "{:.1} D/U simulated in {} steps; this run {:.0} s, {:.3} s a step on {} rank(s); references: Williamson 1988 (St), Park et al. 1998 (Cd, lift)",
        r.simulated_s,
        r.steps,
        r.wall_s,
        r.s_per_step,
        r.np
    );
    outln!("wrote {}", a.out.join("result.json").display());
    Ok(())
}

/// The propeller plugin, built once (with a note on stderr when it is
/// built now).
fn build_plugin(src: Option<&std::path::Path>) -> Result<std::path::PathBuf> {
    if let Some(p) = hugmb_cfd::plugin::find() {
        return Ok(p);
    }
    eprintln!(
        "building the propeller plugin {} (once; OpenFOAM's headers from {})",
        hugmb_cfd::plugin::path().display(),
        src.map_or_else(
            || "$FOAM_SRC or Debian's source of the installed package".to_string(),
            |s| s.display().to_string()
        )
    );
    Ok(hugmb_cfd::plugin::build(src)?)
}

/// `hugmb cfd suboff`: the DARPA SUBOFF bare hull through the glider's
/// pipeline against Liu & Huang's towing tank (hugmb-cfd's suboff::run).
fn suboff(a: &crate::args::CfdSuboffArgs) -> Result<()> {
    use hugmb_cfd::suboff::{self as sb, ValidationOptions};
    if a.axisymmetric {
        return suboff_axisymmetric(a);
    }
    let opts = ValidationOptions {
        mesh: level(a.mesh),
        np: a.np,
        max_iter: a.max_iter,
        speed_kn: a.speed_kn,
        freestream: a.freestream.map(|f| f.value()),
        wall: a.wall_function.value(),
    };
    let bar = run_bar("ETA to the limit");
    let mut progress = |p: &sb::TankPoint, done: f64, total: f64| {
        if let Some(b) = &bar {
            b.set_position((1000.0 * done / total).clamp(0.0, 1000.0) as u64);
            b.set_message(format!(
                "{} kn: iteration {done:.0} of {total:.0}",
                p.speed_kn
            ));
        }
    };
    let v = sb::run(&a.out, &opts, &mut progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    crate::output::record(&a.out.join("suboff.stl"));
    crate::output::record(&a.out.join(sb::RESULT_FILE));
    if a.json {
        return print_json(&v);
    }
    let t = suboff_table(
        &format!(
            "DARPA SUBOFF bare hull, {} mesh, against Liu & Huang's towing tank (wetted area {:.3} m^2, water {} kg/m^3, {:.4e} m^2/s)",
            v.mesh.name(),
            v.wetted_area_m2,
            v.water.rho_kg_m3,
            v.water.nu_m2_s
        ),
        std::slice::from_ref(&v),
    );
    out!("{}", t.render());
    Ok(())
}

/// `hugmb cfd suboff --axisymmetric`: the hull on a wedge with its wall
/// resolved (hugmb-cfd's axisym::run).
fn suboff_axisymmetric(a: &crate::args::CfdSuboffArgs) -> Result<()> {
    use hugmb_cfd::axisym::{self as ax, AxiCase};
    let bar = run_bar("cases");
    let mut progress = |i: usize, n: usize, c: &AxiCase| {
        if let Some(b) = &bar {
            b.set_position((1000 * i / n.max(1)) as u64);
            b.set_message(format!("case {} of {n}: {}", i + 1, c.name()));
        }
    };
    let rows = ax::run(&a.out, level(a.mesh), a.speed_kn, &mut progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    crate::output::record(&a.out.join(ax::SUMMARY_FILE));
    if a.json {
        return print_json(&rows);
    }
    let t = axisym_table(
        "DARPA SUBOFF bare hull, axisymmetric (5 deg wedge), wall resolved (y+ about 1), k-omega SST, Menter's ambient free stream, against Liu & Huang's towing tank",
        &rows,
    );
    out!("{}", t.render());
    Ok(())
}

/// SUBOFF's 3D validations as one table, a row per speed, free stream and
/// wall condition of each (the command's, one mesh, and the report's, all
/// three).
pub(crate) fn suboff_table(title: &str, validations: &[hugmb_cfd::suboff::Validation]) -> Table {
    let mut t = Table::new(
        title,
        &[
            "mesh",
            "speed, kn",
            "free stream",
            "wall",
            "Re",
            "measured, N",
            "computed, N",
            "error, %",
            "C_T measured",
            "C_T computed",
            "1+k measured",
            "1+k computed",
            "viscous share",
            "side force, N",
            "converged (iterations)",
            "cells",
            "y+ mean",
        ],
    );
    for v in validations {
        for c in &v.rows {
            t.row([
                v.mesh.name().into(),
                f(c.speed_kn, 2),
                c.freestream.name().into(),
                c.wall.name().into(),
                format!("{:.3e}", c.reynolds),
                f(c.measured_n, 1),
                f(c.computed_n, 1),
                f(c.error_percent, 1),
                format!("{:.3e}", c.ct_measured),
                format!("{:.3e}", c.ct_computed),
                f(c.one_plus_k_measured, 3),
                f(c.one_plus_k_computed, 3),
                c.viscous_share.map_or("-".into(), |v| f(v, 3)),
                format!(
                    "{} (swing {})",
                    f(c.side_force_n, 1),
                    f(c.side_force_swing_n, 1)
                ),
                format!("{} ({})", c.converged, c.iterations),
                c.cells.to_string(),
                f(c.yplus_mean, 0),
            ]);
        }
    }
    t
}

/// The SUBOFF wedge's results as a table (the command's and the report's).
pub(crate) fn axisym_table(title: &str, rows: &[hugmb_cfd::axisym::AxiResult]) -> Table {
    let mut t = Table::new(
        title,
        &[
            "speed, kn",
            "mesh",
            "Re",
            "measured, N",
            "computed, N",
            "error, %",
            "pressure, N",
            "friction, N",
            "friction / Schoenherr",
            "y+ mean (max)",
            "converged (iterations)",
            "cells",
        ],
    );
    for r in rows {
        t.row([
            f(r.case.speed_kn, 2),
            r.case.mesh.name().into(),
            format!("{:.3e}", r.reynolds),
            f(r.measured_n, 1),
            f(r.computed_n, 1),
            f(r.error_percent, 1),
            f(r.pressure_n, 1),
            f(r.viscous_n, 1),
            f(r.viscous_n / r.schoenherr_friction_n, 3),
            format!("{} ({})", f(r.y_plus_mean, 2), f(r.y_plus_max, 2)),
            format!("{} ({})", r.converged, r.iterations),
            r.cells.to_string(),
        ]);
    }
    t
}

/// `hugmb cfd plate`: the flat plate's wall-treatment study (hugmb-cfd's
/// plate::run_study), or one case of it.
fn plate(a: &crate::args::CfdPlateArgs) -> Result<()> {
    use hugmb_cfd::plate::{self as pl, PlateCase};
    let cases = match (a.reynolds, a.y_plus, a.wall) {
        (Some(re), Some(yp), Some(w)) => {
            vec![PlateCase::new(re, yp, w.value(), a.freestream.value())?]
        }
        _ => pl::study(),
    };
    let bar = run_bar("cases");
    let mut progress = |i: usize, n: usize, c: &PlateCase| {
        if let Some(b) = &bar {
            b.set_position((1000 * i / n.max(1)) as u64);
            b.set_message(format!("case {} of {n}: {}", i + 1, c.name()));
        }
    };
    let rows = pl::run_study(&a.out, &cases, &mut progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    crate::output::record(&a.out.join("plate-study.json"));
    if a.json {
        return print_json(&rows);
    }
    let mut t = Table::new(
        "Flat plate, k-omega SST (C_F = F / (q L b); resolved: first cell at y+ about 1, the model's own answer; ambient: omega = 5 U / L, nu_t / nu = 10, held)",
        &[
            "Re_L",
            "free stream",
            "wall",
            "y+ target",
            "y+ mean (max)",
            "C_F",
            "C_F / resolved",
            "C_F / Schoenherr",
            "Schoenherr",
            "Prandtl-Schlichting",
            "converged (iterations)",
            "cells",
        ],
    );
    for r in &rows {
        t.row([
            format!("{:.3e}", r.case.reynolds),
            r.case.freestream.name().into(),
            r.case.wall.name().into(),
            f(r.case.y_plus_target, 0),
            format!("{} ({})", f(r.y_plus_mean, 1), f(r.y_plus_max, 1)),
            format!("{:.4e}", r.c_f),
            r.c_f_over_resolved(&rows).map_or("-".into(), |v| f(v, 3)),
            f(r.c_f / r.c_f_schoenherr, 3),
            format!("{:.4e}", r.c_f_schoenherr),
            format!("{:.4e}", r.c_f_prandtl_schlichting),
            format!("{} ({})", r.converged, r.iterations),
            r.cells.to_string(),
        ]);
    }
    out!("{}", t.render());
    Ok(())
}

/// `cfd free-turn`: writes the case unless the folder holds it, runs it
/// until its last three whole turns agree (or its end), with a progress bar
/// on a terminal, and reports the fitted turn.
fn free_turn(design: &Design, a: &crate::args::CfdFreeTurnArgs) -> Result<()> {
    use crate::args::PropulsionArg;
    use hugmb_cfd::freeturn::{self, FreeTurn, FreeTurnOptions, Propulsion};
    let mut hull = hull_params(design)?;
    if let Some(r) = a.bow_ratio {
        hull.bow_ratio = r;
    }
    if a.bow_ratio.is_none() {
        check_section_pose(design, a.beta)?;
    }
    let spec = FreeTurn {
        hull,
        beta: a.beta.to_radians(),
        speed: a.speed,
        mesh: level(a.mesh),
        propulsion: match a.propulsion {
            PropulsionArg::Thrust => Propulsion::Thrust,
            PropulsionArg::None => Propulsion::None,
        },
        end_time_s: a.end,
        rho: design.file.hull.water_density_kg_m3,
        nu: NU_SEA,
    };
    spec.validate()?;
    match freeturn::info(&a.out) {
        Ok(existing) => {
            let want = spec.info();
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(1.0);
            let same = close(existing.beta_deg, want.beta_deg)
                && close(existing.speed_m_s, want.speed_m_s)
                && close(existing.bow_ratio, want.bow_ratio)
                && existing.mesh == want.mesh
                && existing.propulsion == want.propulsion;
            if !same {
                return Err(CliError::Flag {
                    flag: "--out",
                    value: a.out.display().to_string(),
                    allowed: format!(
                        "a new folder, or the same case (it holds beta {} deg, {} m/s, bow ratio {}, mesh {}, propulsion {})",
                        existing.beta_deg,
                        existing.speed_m_s,
                        existing.bow_ratio,
                        existing.mesh.name(),
                        existing.propulsion.name()
                    ),
                });
            }
            if existing.end_time_s != a.end {
                freeturn::set_end(&a.out, a.end)?;
            }
        }
        Err(_) if std::fs::read_dir(&a.out).is_ok_and(|mut d| d.next().is_some()) => {
            return Err(CliError::Flag {
                flag: "--out",
                value: a.out.display().to_string(),
                allowed: "a new or empty folder, or one holding this free-turn case (it holds something else, left untouched)".into(),
            });
        }
        Err(_) => {
            let plugin = match spec.propulsion {
                Propulsion::Thrust => Some(build_plugin(a.openfoam_src.as_deref())?),
                Propulsion::None => None,
            };
            let info = spec.write(&a.out, plugin.as_deref())?;
            eprintln!(
                "wrote the free-turn case to {} (mass {:.1} kg and Izz {:.2} kg m^2 per metre of span; thrust {:.1} N at {} m/s)",
                a.out.display(),
                info.mass.mass_kg,
                info.mass.inertia_kg_m2[2],
                info.thrust_N,
                info.speed_m_s
            );
        }
    }
    if a.slurm {
        let mut flags = format!(
            "--beta={} --speed={} --mesh={} --propulsion={} --end={}",
            a.beta,
            a.speed,
            level(a.mesh).name(),
            spec.propulsion.name(),
            a.end
        );
        if let Some(r) = a.bow_ratio {
            flags.push_str(&format!(" --bow-ratio={r}"));
        }
        if a.no_stop {
            flags.push_str(" --no-stop");
        }
        let job = a.out.join("job.sh");
        write_text(&job, &freeturn::slurm_job(&flags, a.np))?;
        outln!("submit with: cd {} && sbatch job.sh", a.out.display());
        return Ok(());
    }
    let opts = FreeTurnOptions {
        np: a.np,
        stop_when_turned: !a.no_stop,
        ..FreeTurnOptions::default()
    };
    let bar = run_bar("ETA to the end time");
    let mut progress = |t: f64, end: f64| {
        if let Some(b) = &bar {
            b.set_position((1000.0 * t / end).clamp(0.0, 1000.0) as u64);
            b.set_message(format!("t = {t:.1} of {end:.0} s"));
        }
    };
    let r = freeturn::run_free_turn(&a.out, &opts, &mut progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let svg = a.out.join("trajectory.svg");
    free_turn_figure(&a.out, &r, &svg)?;
    if a.json {
        return print_json(&r);
    }
    let side = if r.heading_turned_deg >= 0.0 {
        "starboard"
    } else {
        "port"
    };
    let mut t = Table::new(
        &format!(
            "free-running 2D section, beta = {:.1} deg, {} m/s, bow ratio {} ({} mesh, {} cells, propulsion {}): {}",
            r.case.beta_deg,
            r.case.speed_m_s,
            r.case.bow_ratio,
            r.case.mesh.name(),
            r.cells,
            r.case.propulsion.name(),
            if r.converged_circle {
                "its last three whole turns agree"
            } else {
                "NOT converged (no three whole turns that agree)"
            }
        ),
        &["quantity", "value"],
    );
    let opt = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| f(x, d));
    t.row(["turning radius, m".to_string(), opt(r.turning_radius_m, 3)]);
    t.row([
        "turning radius, body lengths".to_string(),
        opt(r.turning_radius_body_lengths, 3),
    ]);
    t.row([
        format!("heading turned, deg (to {side})"),
        f(r.heading_turned_deg, 1),
    ]);
    if let Some(fit) = &r.fit {
        t.row([
            "fitted over, deg of heading".to_string(),
            f(fit.heading_fitted_deg, 1),
        ]);
        t.row([
            "circle residual (RMS), m".to_string(),
            f(fit.circle_residual_m, 4),
        ]);
        t.row([
            "whole turns' radii (oldest first), m".to_string(),
            fit.turn_radii_m
                .iter()
                .map(|r| f(*r, 3))
                .collect::<Vec<_>>()
                .join(", "),
        ]);
        t.row(["speed in the turn, m/s".to_string(), f(fit.speed_m_s, 3)]);
        t.row(["yaw rate, deg/s".to_string(), f(fit.yaw_rate_deg_s, 2)]);
        t.row(["drift angle, deg".to_string(), f(fit.drift_deg, 1)]);
        t.row([
            "direction, reversals before it".to_string(),
            format!("{}, {}", fit.turn_direction, fit.reversals),
        ]);
        t.row([
            "speed / yaw rate, m".to_string(),
            opt(fit.radius_from_rates_m, 3),
        ]);
    }
    t.row(["final speed, m/s".to_string(), f(r.final_speed_m_s, 3)]);
    out!("{}", t.render());
    outln!(
        "{:.1} s simulated in {} steps; this run {:.0} s, {} s a step on {} rank(s)",
        r.simulated_s,
        r.steps,
        r.wall_s,
        opt(r.s_per_step, 3),
        r.np
    );
    outln!(
        "wrote {}, {} and {}",
        a.out.join(freeturn::RESULT_FILE).display(),
        a.out.join(freeturn::TRAJECTORY_FILE).display(),
        svg.display()
    );
    Ok(())
}

/// The plan view of a free turn: the centre of mass's track and the fitted
/// circle.
pub(crate) fn free_turn_figure(
    case: &std::path::Path,
    r: &hugmb_cfd::freeturn::FreeTurnResult,
    svg: &std::path::Path,
) -> Result<()> {
    use crate::plot::{self, Kind, Series};
    let hist = hugmb_cfd::freeturn::motion_history(case)?;
    // Plan view with north up: the mesh's x is the start's heading, y
    // starboard (east when the start heads north).
    let track: Vec<(f64, f64)> = hist
        .iter()
        .map(|m| (m.position_m[1], m.position_m[0]))
        .collect();
    let mut series = vec![Series::new("centre of mass", Kind::Line, track)];
    // The circle only where a whole turn was fitted (an arc's circle says
    // little).
    if let Some(fit) = r.fit.as_ref().filter(|f| f.heading_fitted_deg >= 359.0) {
        let (cx, cy, rad) = (fit.centre_m[0], fit.centre_m[1], fit.turning_radius_m);
        series.push(Series::new(
            &format!("fitted circle, R = {:.3} m", rad),
            Kind::Dashed,
            (0..=180)
                .map(|k| {
                    let t = std::f64::consts::TAU * k as f64 / 180.0;
                    (cy + rad * t.sin(), cx + rad * t.cos())
                })
                .collect(),
        ));
    }
    plot::plan_chart(
        svg,
        &format!(
            "Free-running 2D section, beta = {:.1} deg, {} m/s, L_B/L = {} ({} s, CFD)",
            r.case.beta_deg,
            r.case.speed_m_s,
            r.case.bow_ratio,
            r.simulated_s.round()
        ),
        "across the start's heading, to starboard (m)",
        "along the start's heading (m)",
        &series,
    )
}

/// `cfd field`: a 2D section's pressure coefficient or speed, sampled on a
/// grid around the body and drawn.
fn field(a: &crate::args::CfdFieldArgs) -> Result<()> {
    use crate::args::FieldArg;
    use hugmb_cfd::field;
    let info = hugmb_cfd::run::case_info(&a.dir)?;
    if !info.section {
        return Err(CliError::Flag {
            flag: "DIR",
            value: a.dir.display().to_string(),
            allowed: "a 2D section's case (hugmb cfd case --section; a 3D case's fields open in ParaView after foamToVTK)".into(),
        });
    }
    let vtu = field::latest_vtu(&a.dir)?;
    let (name, tag) = match a.field {
        FieldArg::P => ("p", "p"),
        FieldArg::U => ("U", "U"),
    };
    let mut f = field::read_vtu(&vtu, name, None)?;
    let (l, u) = (info.length, info.inflow.speed);
    // Incompressible solvers carry p / rho.
    let (scale, lo, hi, label) = match a.field {
        FieldArg::P => (0.5 * u * u, -1.0, 1.0, "Cp"),
        FieldArg::U => (u, 0.0, 1.6, "|U| / U"),
    };
    for v in &mut f.value {
        *v /= scale;
    }
    let (nx, ny) = (320, 220);
    let grid = field::sample(&f, [-1.3 * l, 0.3 * l, -0.55 * l, 0.55 * l], nx, ny);
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| a.dir.join(format!("field-{tag}.svg")));
    let title = a.title.clone().unwrap_or_else(|| {
        format!(
            "{}: {label} at t = {:.1} s",
            a.dir
                .file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into()),
            f.time
        )
    });
    crate::plot::field_map(
        &out,
        &title,
        ("x / L (body axes, nose at 0)", "y / L (starboard)"),
        &grid,
        l,
        (lo, hi, label),
    )?;
    if let Some(csv) = &a.csv {
        let [x0, x1, y0, y1] = grid.window;
        let (dx, dy) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
        let mut text = format!("x_m,y_m,{}\n", label.replace(' ', ""));
        for j in 0..ny {
            for i in 0..nx {
                let v = grid.values[j * nx + i].map_or(String::new(), |v| format!("{v:.5}"));
                text += &format!(
                    "{:.5},{:.5},{v}\n",
                    x0 + (i as f64 + 0.5) * dx,
                    y1 - (j as f64 + 0.5) * dy
                );
            }
        }
        write_text(csv, &text)?;
    }
    outln!(
        "drew {label} of {} cells at t = {:.2} s into {} (VTK for ParaView: {})",
        f.value.len(),
        f.time,
        out.display(),
        vtu.display()
    );
    Ok(())
}

/// `cfd wall`: the wall profiles of finished cases, side by side.
fn wall(a: &crate::args::CfdWallArgs) -> Result<()> {
    use crate::plot::{self, Kind, Series};
    let bar = run_bar("cases");
    let mut profiles = Vec::new();
    for (i, d) in a.dir.iter().enumerate() {
        if let Some(b) = &bar {
            b.set_position((1000 * i / a.dir.len()) as u64);
            b.set_message(format!("{} (wallShearStress)", d.display()));
        }
        profiles.push(hugmb_cfd::wall::wall_profile(
            d,
            a.bins,
            a.patches.as_deref(),
        )?);
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if let Some(out) = &a.out {
        std::fs::create_dir_all(out).map_err(|e| CliError::write(out, e))?;
        let mut t = Table::new("wall profiles", &["case", "xi", "c_f", "y_plus", "faces"]);
        for p in &profiles {
            for b in &p.bins {
                t.row([
                    p.case.clone(),
                    format!("{:.4}", b.xi),
                    format!("{:.6e}", b.c_f),
                    format!("{:.5}", b.c_p),
                    format!("{:.2}", b.y_plus),
                    format!("{:.6e}", b.friction_n),
                    format!("{:.6e}", b.pressure_n),
                    format!("{:.6e}", b.area_m2),
                    b.faces.to_string(),
                ]);
            }
        }
        let csv = out.join("wall-profile.csv");
        t.write_csv(&csv)?;
        let series: Vec<Series> = profiles
            .iter()
            .map(|p| {
                Series::new(
                    &format!("{} ({}, Re {:.2e})", p.case, p.kind, p.reynolds),
                    Kind::Line,
                    p.bins.iter().map(|b| (b.xi, 1e3 * b.c_f)).collect(),
                )
            })
            .collect();
        let svg = out.join("wall-friction.svg");
        plot::chart(
            &svg,
            "Local skin friction along the hull, nose to tail",
            "distance from the nose / L",
            "local C_f (x 1e-3)",
            &series,
            &[],
        )?;
    }
    if a.json {
        return print_json(&profiles);
    }
    for p in &profiles {
        let mut t = Table::new(
            &format!(
                "{} ({}, {} wall, {} free stream; U = {:.3} m/s, L = {:.3} m, Re = {:.3e}, iteration {}): friction {:.4} N, pressure {:.4} N \
                 (area-weighted bin means; C_f = 2 (-tau . d) / U^2, C_p = p / (U^2 / 2))",
                p.case,
                p.kind,
                p.wall,
                p.freestream,
                p.speed_m_s,
                p.length_m,
                p.reynolds,
                p.iteration,
                p.friction_n,
                p.pressure_n
            ),
            &[
                "xi / L",
                "C_f x 1e3",
                "C_p",
                "y+",
                "friction, N",
                "pressure, N",
                "faces",
            ],
        );
        for b in &p.bins {
            t.row([
                f(b.xi, 3),
                f(1e3 * b.c_f, 3),
                f(b.c_p, 3),
                f(b.y_plus, 1),
                f(b.friction_n, 4),
                f(b.pressure_n, 4),
                b.faces.to_string(),
            ]);
        }
        out!("{}", t.render());
    }
    Ok(())
}
