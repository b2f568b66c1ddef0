//! The 2D unsteady path without OpenFOAM: the cylinder case as written
//! (mesh blocks, patches, cell count, no unfilled placeholder), the shedding
//! analysis on histories whose answer is known, and the force history of a
//! run restarted from the same time.

use hugmb_cfd::MeshLevel;
use hugmb_cfd::flow2d::{self, Cylinder2d, graded, shedding};
use hugmb_cfd::parse::{ForceSample, force_history};
use std::f64::consts::PI;

fn read(dir: &std::path::Path, rel: &str) -> String {
    std::fs::read_to_string(dir.join(rel)).unwrap()
}

#[test]
fn cylinder_case_as_written() {
    let dir = tempfile::tempdir().unwrap();
    let c = Cylinder2d::new(100.0, MeshLevel::Coarse, 300.0).unwrap();
    let info = c.write(dir.path()).unwrap();
    assert_eq!(info.kind, "cylinder");
    assert!((info.nu - 0.01).abs() < 1e-15, "nu = U D / Re");
    assert_eq!(info.end_time_s, 300.0);
    assert_eq!(flow2d::info(dir.path()).unwrap(), info);
    // Nine background blocks and the four of the O-grid.
    let bm = read(dir.path(), "system/blockMeshDict");
    assert_eq!(bm.matches("hex (").count(), 13);
    assert_eq!(bm.matches("arc ").count(), 16);
    for patch in [
        "inlet",
        "outlet",
        "sides",
        "cylinder",
        "oversetPatch",
        "frontAndBack",
    ] {
        assert!(bm.contains(&format!("    {patch}\n")), "patch {patch}");
    }
    assert!(bm.contains("type overset;") && bm.contains("type wall;"));
    // The cell count is the blocks' product: the core's 160 x 80 at
    // h = D/20, the O-grid's 4 x 24 x 20, and the graded blocks.
    let (h, ring) = c.resolution();
    assert_eq!(h, 0.05);
    let (nl, _) = graded(13.0, h, 1.12);
    let (nr, _) = graded(24.0, h, 1.12);
    let (ny, _) = graded(18.0, h, 1.12);
    let expected = (nl + 160 + nr) as u64 * (2 * ny + 80) as u64
        + 4 * ring.n_quarter as u64 * ring.n_radial as u64;
    assert_eq!(info.cells, expected);
    for rel in [
        "system/controlDict",
        "system/fvSchemes",
        "system/fvSolution",
        "system/topoSetDict",
        "system/setFieldsDict",
        "system/decomposeParDict",
        "constant/dynamicMeshDict",
        "constant/transportProperties",
        "constant/turbulenceProperties",
        "0.orig/U",
        "0.orig/p",
        "0.orig/zoneID",
        "0.orig/pointDisplacement",
    ] {
        let t = read(dir.path(), rel);
        assert!(!t.contains("{{"), "{rel} has an unfilled placeholder");
    }
    let control = read(dir.path(), "system/controlDict");
    assert!(control.contains("application     overPimpleDyMFoam;"));
    assert!(control.contains("endTime         300;"));
    assert!(control.contains("startFrom       latestTime;"));
    assert!(control.contains("patches         (cylinder);"));
    // The step's ceiling is half a core cell's transit.
    assert!(control.contains("deltaT          0.025;"));
    assert!(read(dir.path(), "constant/transportProperties").contains("1.000000e-2"));
    assert!(read(dir.path(), "system/fvSolution").contains("PBiCGStab"));
    // The background point is in the background, not in the O-grid.
    assert!(read(dir.path(), "system/topoSetDict").contains("((-14.9 -19.9 0.5))"));
    // A longer run of the same case moves only its end.
    flow2d::set_end(dir.path(), 500.0).unwrap();
    assert_eq!(flow2d::info(dir.path()).unwrap().end_time_s, 500.0);
    assert!(flow2d::set_end(dir.path(), -1.0).is_err());
}

#[test]
fn cylinder_refuses_what_it_cannot_compute() {
    for re in [0.0, 40.0, 200.0, f64::NAN] {
        let e = Cylinder2d::new(re, MeshLevel::Coarse, 100.0).unwrap_err();
        assert!(e.to_string().contains("50 to 180"), "{e}");
    }
    for end in [0.0, -5.0, 3000.0, f64::INFINITY] {
        assert!(Cylinder2d::new(100.0, MeshLevel::Coarse, end).is_err());
    }
}

/// Finer levels have smaller cells and more of them, by about the
/// refinement ratio sqrt 2 in each direction of the core.
#[test]
fn mesh_levels_refine() {
    let cells = |m| {
        Cylinder2d::new(100.0, m, 100.0)
            .unwrap()
            .block_mesh()
            .cells() as f64
    };
    let (c, m, f) = (
        cells(MeshLevel::Coarse),
        cells(MeshLevel::Medium),
        cells(MeshLevel::Fine),
    );
    assert!(cells(MeshLevel::Draft) < c && c < m && m < f);
    for r in [m / c, f / m] {
        assert!((1.6..2.4).contains(&r), "cell ratio {r}");
    }
}

/// A lift history cl = A sin(2 pi f t) (after a growing start) and drag
/// Cd0 + a cos(4 pi f t): the analysis gives f D / U, Cd0 and A.
fn synthetic(f: f64, amp: f64, cd0: f64, growth_until: f64, t_end: f64) -> Vec<ForceSample> {
    let dt = 0.01;
    let q_area = 0.5;
    (0..(t_end / dt) as usize)
        .map(|i| {
            let t = (i + 1) as f64 * dt;
            let env = (t / growth_until).min(1.0);
            let cl = amp * env * (2.0 * PI * f * t).sin();
            let cd = cd0 + 0.05 * (4.0 * PI * f * t).cos();
            ForceSample {
                iter: t,
                force: [cd * q_area, cl * q_area, 0.0],
                moment: [0.0; 3],
            }
        })
        .collect()
}

#[test]
fn shedding_of_known_histories() {
    let h = synthetic(0.165, 0.33, 1.33, 40.0, 120.0);
    let s = shedding(&h, 0.5, 1.0, 1.0, 5, 0.01).unwrap();
    assert!((s.strouhal - 0.165).abs() < 1e-4, "{}", s.strouhal);
    assert!((s.cd_mean - 1.33).abs() < 2e-3, "{}", s.cd_mean);
    assert!((s.cl_amplitude - 0.33).abs() < 1e-3, "{}", s.cl_amplitude);
    assert!((s.cd_amplitude - 0.05).abs() < 1e-3);
    assert!((s.cl_rms - 0.33 / 2f64.sqrt()).abs() < 2e-3);
    assert!(s.periodic && s.period_spread < 1e-3);
    assert_eq!(s.window_periods, 5);
    assert!(s.periods >= 18);
    // Still growing over the window: not periodic.
    let g = synthetic(0.165, 0.33, 1.33, 400.0, 120.0);
    let s = shedding(&g, 0.5, 1.0, 1.0, 5, 0.01).unwrap();
    assert!(!s.periodic && s.amplitude_spread > 0.01);
    // Too short for the window: an error that says how many periods.
    let e = shedding(&h[..1500], 0.5, 1.0, 1.0, 5, 0.01).unwrap_err();
    assert!(e.to_string().contains("periods"), "{e}");
    // Scaling: twice the speed and length give the same Strouhal number.
    let s2 = shedding(&h, 0.5, 2.0, 2.0, 5, 0.01).unwrap();
    assert!((s2.strouhal - 0.165).abs() < 1e-4);
}

/// OpenFOAM writes force_<start>.dat beside force.dat when a run restarts
/// from the time an interrupted one began at: the later file wins, also in
/// a copy that gave the older file the newer modification time.
#[test]
fn restarted_history_reads_the_newer_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("postProcessing/forces/0");
    std::fs::create_dir_all(&d).unwrap();
    let line = |t: f64, x: f64| format!("{t} ({x} 0 0) ({x} 0 0) (0 0 0)\n");
    let stale: String = (1..=3).map(|i| line(i as f64, -1.0)).collect();
    std::fs::write(d.join("force.dat"), format!("# Time total\n{stale}")).unwrap();
    std::fs::write(d.join("moment.dat"), format!("# Time total\n{stale}")).unwrap();
    let fresh: String = (1..=5).map(|i| line(i as f64, 2.0)).collect();
    std::fs::write(d.join("force_0.dat"), format!("# Time total\n{fresh}")).unwrap();
    std::fs::write(d.join("moment_0.dat"), format!("# Time total\n{fresh}")).unwrap();
    // The stale file touched last, as a copy may leave it.
    std::fs::write(d.join("force.dat"), format!("# Time total\n{stale}")).unwrap();
    let h = force_history(dir.path(), "forces").unwrap();
    assert_eq!(h.len(), 5);
    assert!(h.iter().all(|s| s.force[0] == 2.0));
}

/// The hull's 2D section as written: the slab and its snappy controls in
/// mesh3d/, the extrusion and the empty faces in the case, the fields with
/// their empty patch, the loads per metre of span on L; a section refuses
/// an angle of attack or a pitch rate (out of its plane).
#[test]
fn section_case_as_written() {
    use hugmb_cfd::{Body, CaseSpec, Inflow};
    let hull = hugmb_hydro::HullParams::default();
    let spec = |aoa: f64, q: f64| CaseSpec {
        body: Body::section(&hull, -20f64.to_radians()),
        inflow: Inflow {
            speed: 0.5,
            aoa,
            sideslip: 0.0,
            pitch_rate: q,
            yaw_rate: 0.0,
        },
        rho: 1025.0,
        nu: 1.19e-6,
        mesh: MeshLevel::Coarse,
        max_iter: 1000,
        np: 1,
        freestream: hugmb_cfd::Freestream::Decaying,
        wall: hugmb_cfd::WallFunction::Nutk,
        lattice: hugmb_cfd::Lattice::Offset,
    };
    let files = spec(0.0, 0.0).files().unwrap();
    let get = |rel: &str| {
        files
            .iter()
            .find(|(p, _)| p.to_string_lossy() == rel)
            .map(|(_, t)| t.clone())
            .unwrap_or_else(|| panic!("{rel} not written"))
    };
    let block = get("mesh3d/system/blockMeshDict");
    assert!(block.contains("front { type patch; faces ( (0 3 2 1) ); }"));
    assert!(
        block.contains("1) simpleGrading"),
        "one cell across the slab"
    );
    assert!(get("mesh3d/system/snappyHexMeshDict").contains("locationInMesh"));
    assert!(get("mesh3d/constant/triSurface/hull.stl").contains("solid wings"));
    assert!(get("system/extrudeMeshDict").contains("thickness 1;"));
    assert!(get("system/createPatchDict").contains("type empty;"));
    for f in ["0/U", "0/p", "0/k", "0/omega", "0/nut"] {
        assert!(get(f).contains("frontAndBack { type empty; }"), "{f}");
    }
    assert!(get("Allrun").contains("extrudeMesh"));
    let info: hugmb_cfd::case::CaseInfo = serde_json::from_str(&get("hugmb-case.json")).unwrap();
    assert!(info.section);
    assert_eq!(info.ref_area, hull.length);
    assert_eq!(info.parts, ["bow", "body", "wings"]);
    assert!(
        files
            .iter()
            .all(|(p, _)| p.to_string_lossy() != "system/snappyHexMeshDict")
    );
    for (aoa, q) in [(0.05, 0.0), (0.0, 0.01)] {
        let e = spec(aoa, q).files().unwrap_err().to_string();
        assert!(e.contains("2D section"), "{e}");
    }
}

/// A foamToVTK file of two hexahedra (2D cells one layer thick) with a cell
/// pressure and velocity: its cells, values and time are read back, and a
/// grid over them takes each cell's value.
fn two_cell_vtu() -> String {
    let pts = "0 0 0  1 0 0  1 1 0  0 1 0  0 0 -1  1 0 -1  1 1 -1  0 1 -1 \
               2 0 0  2 1 0  2 0 -1  2 1 -1";
    format!(
        "<?xml version='1.0'?>\n<!-- case='c' region='region0' time='12.5' index='3' -->\n\
         <VTKFile type='UnstructuredGrid'><UnstructuredGrid><FieldData>\n\
         <DataArray type='Float32' Name='TimeValue' NumberOfTuples='1' format='ascii'>\n12.5\n</DataArray>\n\
         </FieldData><Piece NumberOfPoints='12' NumberOfCells='2'><Points>\n\
         <DataArray type='Float32' Name='Points' NumberOfComponents='3' format='ascii'>\n{pts}\n</DataArray>\n\
         </Points><Cells>\n<DataArray type='Int32' Name='connectivity' format='ascii'>\n\
         0 1 2 3 4 5 6 7 1 8 9 2 5 10 11 6\n</DataArray>\n\
         <DataArray type='Int32' Name='offsets' format='ascii'>\n8 16\n</DataArray>\n</Cells>\n\
         <CellData>\n<DataArray type='Float32' Name='p' format='ascii'>\n-0.05 0.1\n</DataArray>\n\
         <DataArray type='Float32' Name='U' NumberOfComponents='3' format='ascii'>\n3 4 0 0 1 0\n</DataArray>\n\
         </CellData></Piece></UnstructuredGrid></VTKFile>\n"
    )
}

#[test]
fn vtu_cells_and_their_grid() {
    use hugmb_cfd::field::{read_vtu, sample};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("internal.vtu");
    std::fs::write(&path, two_cell_vtu()).unwrap();
    let p = read_vtu(&path, "p", None).unwrap();
    assert_eq!(p.time, 12.5);
    assert_eq!(p.centre, vec![[0.5, 0.5], [1.5, 0.5]]);
    assert_eq!(p.half, vec![[0.5, 0.5], [0.5, 0.5]]);
    assert_eq!(p.value, vec![-0.05, 0.1]);
    let u = read_vtu(&path, "U", None).unwrap();
    assert_eq!(u.value, vec![5.0, 1.0], "a vector's magnitude");
    assert_eq!(read_vtu(&path, "U", Some(1)).unwrap().value, vec![4.0, 1.0]);
    assert!(read_vtu(&path, "k", None).is_err());
    let g = sample(&p, [0.0, 4.0, 0.0, 1.0], 8, 2);
    assert_eq!(g.values[0], Some(-0.05));
    assert_eq!(g.values[3], Some(0.1));
    assert_eq!(g.values[7], None, "no cell beyond x = 2");
}
