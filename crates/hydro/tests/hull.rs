//! Hull geometry, the deflected bow, STL and added mass.

use hugmb_hydro::*;
use hugmb_mechanism::Attitude;
use proptest::prelude::*;

#[test]
fn bad_hulls_name_the_field() {
    for r in [0.0, 1.0, 1.2, f64::NAN] {
        let p = HullParams {
            bow_ratio: r,
            ..HullParams::default()
        };
        match p.validated() {
            Err(HullError::Field {
                field: "bow_ratio", ..
            }) => {}
            other => panic!("bow_ratio {r}: {other:?}"),
        }
    }
    let p = HullParams {
        length: -1.6,
        ..HullParams::default()
    };
    assert!(matches!(
        p.validated(),
        Err(HullError::Field {
            field: "length_m",
            ..
        })
    ));
    let p = HullParams {
        tail_length: 1.5,
        ..HullParams::default()
    };
    assert!(matches!(
        p.validated(),
        Err(HullError::Field {
            field: "tail_length_m",
            ..
        })
    ));
    assert!(HullParams::default().validated().is_ok());
}

#[test]
fn profile_is_continuous_and_closed() {
    let p = HullParams::default();
    assert_eq!(p.radius(0.0), 0.0);
    let a = p.bow_length();
    let e = 1e-9;
    assert!((p.radius(a - e) - p.radius(a + e)).abs() < 1e-4);
    let t = p.length - p.tail_length;
    assert!((p.radius(t - e) - p.radius(t + e)).abs() < 1e-6);
    assert!(p.radius(p.length) >= 0.0 && p.radius(p.length) < 0.05);
    assert_eq!(p.radius(p.length + 0.1), 0.0);
}

#[test]
fn mesh_volume_matches_the_integral() {
    let p = HullParams::default();
    let m = hull_mesh(&p, Attitude::ZERO, 0.0, 400, 96);
    let v = volume(&p);
    assert!(
        (m.volume() - v).abs() < 0.01 * v,
        "mesh {} vs integral {v}",
        m.volume()
    );
    let stl = m.to_stl("hull");
    assert!(stl.starts_with("solid hull") && stl.trim_end().ends_with("endsolid hull"));
    assert_eq!(stl.matches("facet normal").count(), m.triangles.len());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, failure_persistence: None, ..ProptestConfig::default() })]

    /// The deflected bow is a rigid motion: the volume is unchanged and the
    /// bow's points keep their distance from U (before the stroke's shift).
    #[test]
    fn bow_deflection_is_rigid(a in -30.0..30.0f64, b in -30.0..30.0f64) {
        let p = HullParams::default();
        let att = Attitude::new(a.to_radians(), b.to_radians());
        let m0 = hull_mesh(&p, Attitude::ZERO, 0.0, 60, 24);
        let m1 = hull_mesh(&p, att, 0.0, 60, 24);
        prop_assert!((m0.volume() - m1.volume()).abs() < 1e-12);
        let r = bow_rotation_body(att);
        // Orthonormal with determinant 1.
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        prop_assert!((det - 1.0).abs() < 1e-12);
    }
}

/// beta > 0 turns the bow to port (body y < 0), alpha > 0 pitches it down
/// (body z > 0), the stroke moves it forward: the frame map of hull.rs.
#[test]
fn frame_map_directions() {
    let tip = |att: Attitude, s: f64| {
        let r = bow_rotation_body(att);
        let a = HullParams::default().bow_length();
        // The nose tip relative to U is (a, 0, 0) in the body frame.
        [r[0][0] * a + s - a, r[1][0] * a, r[2][0] * a]
    };
    let t = tip(Attitude::new(0.0, 0.3), 0.0);
    assert!(t[1] < -0.01 && t[2].abs() < 1e-12);
    let t = tip(Attitude::new(0.3, 0.0), 0.0);
    assert!(t[2] > 0.01 && t[1].abs() < 1e-12);
    let t = tip(Attitude::ZERO, 0.01);
    assert!((t[0] - 0.01).abs() < 1e-15);
}

#[test]
fn added_mass_is_positive_definite_and_consistent() {
    let p = HullParams {
        fin_height: 0.0,
        ..HullParams::default()
    };
    let rho = 1025.0;
    let m = added_mass(&p, rho, -0.8).unwrap();
    assert!((m - m.transpose()).amax() < 1e-12);
    // Sway added mass of a slender body of revolution is rho times its volume.
    let body_v = hugmb_hydro::added_mass::integrate(
        |x| std::f64::consts::PI * p.radius(x).powi(2),
        0.0,
        p.length,
        4000,
    );
    assert!(body_v < volume(&p));
    assert!(
        (m[(1, 1)] - rho * body_v).abs() < 1e-3 * rho * body_v,
        "{} vs {}",
        m[(1, 1)],
        rho * body_v
    );
    assert!(m[(3, 3)] > 0.0 && m[(0, 0)] > 0.0 && m[(0, 0)] < 0.1 * m[(1, 1)]);
    let k1 = lamb_k1(1.6, 0.2);
    assert!(k1 > 0.027 && k1 < 0.032, "k1(L/D = 8) = {k1}");
    assert!(lamb_k1(1.0, 0.2) > lamb_k1(1.6, 0.2));
    // The fin adds sway, yaw and roll added mass, and keeps A positive definite.
    let with_fin = added_mass(&HullParams::default(), rho, -0.8).unwrap();
    assert!(with_fin[(1, 1)] > m[(1, 1)] && with_fin[(5, 5)] > m[(5, 5)]);
    assert!(with_fin[(3, 3)] > m[(3, 3)] && with_fin.cholesky().is_some());
    assert_eq!(with_fin[(2, 2)], m[(2, 2)]);
}

#[test]
fn bad_fins_name_the_field() {
    for (p, field) in [
        (
            HullParams {
                fin_height: -0.1,
                ..HullParams::default()
            },
            "fin_height_m",
        ),
        (
            HullParams {
                fin_position: 1.55,
                ..HullParams::default()
            },
            "fin_position_m",
        ),
        (
            HullParams {
                fin_chord: 0.0,
                ..HullParams::default()
            },
            "fin_chord_m",
        ),
    ] {
        match p.validated() {
            Err(HullError::Field { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
    let no_fin = HullParams {
        fin_height: 0.0,
        fin_chord: 0.0,
        ..HullParams::default()
    };
    assert!(no_fin.validated().is_ok());
}

proptest! {
    /// Every hull the validation accepts has a positive-definite added mass.
    #[test]
    fn accepted_hulls_have_positive_definite_added_mass(
        length in 0.3..5.0f64, fineness in 3.0..20.0f64, ratio in 0.02..0.6f64,
        n in 1.0..4.0f64, tail in 0.05..0.5f64, span in 1.05..8.0f64,
        chord in 0.02..0.3f64, taper in 0.2..1.0f64, pos in 0.0..1.0f64,
        fin in 0.0..0.4f64,
    ) {
        let d = length / fineness;
        let p = HullParams {
            length,
            diameter: d,
            bow_ratio: ratio,
            nose_exponent: n,
            tail_length: tail * length,
            tail_angle: 0.15,
            wing_span: span * d,
            wing_root_chord: chord * length,
            wing_tip_chord: taper * chord * length,
            wing_position: pos * length,
            wing_thickness: 0.05 * chord * length,
            fin_height: fin * d,
            fin_chord: 0.1 * length,
            fin_position: 0.85 * length,
            bow_flooded: true,
        };
        if let Ok(p) = p.validated() {
            let m = added_mass(&p, 1025.0, -0.5 * p.length);
            prop_assert!(m.is_ok());
            let m = m.unwrap();
            prop_assert!(m.cholesky().is_some());
            prop_assert!((m - m.transpose()).amax() < 1e-9 * m.amax());
        }
    }
}

/// Every part is a closed manifold without degenerate triangles, with the
/// bow at home and deflected (what snappyHexMesh needs), and encloses a
/// positive volume.
#[test]
fn every_solid_is_closed_and_manifold() {
    let p = HullParams::default();
    for (a, b, s) in [(0.0, 0.0, 0.0), (10.0, -30.0, -0.0055), (-20.0, 20.0, 0.01)] {
        let att = Attitude::new(f64::to_radians(a), f64::to_radians(b));
        let solids = hugmb_hydro::hull_solids(&p, att, s, 120, 48);
        let names: Vec<&str> = solids.iter().map(|s| s.part.name()).collect();
        assert_eq!(names, ["bow", "body", "wings", "fin"]);
        for solid in &solids {
            solid
                .mesh
                .check_closed()
                .unwrap_or_else(|e| panic!("{} at ({a}, {b}, {s}): {e}", solid.part.name()));
            assert!(solid.mesh.volume() > 0.0, "{}", solid.part.name());
        }
        let stl = hugmb_hydro::solids_to_stl(&solids);
        assert_eq!(stl.matches("endsolid").count(), 4);
    }
}

/// The closedness check finds a hole: one triangle removed opens the bow.
#[test]
fn closedness_check_finds_a_hole() {
    let p = HullParams::default();
    let mut solids = hugmb_hydro::hull_solids(&p, Attitude::ZERO, 0.0, 60, 24);
    solids[0].mesh.triangles.pop();
    assert!(matches!(
        solids[0].mesh.check_closed(),
        Err(hugmb_hydro::MeshDefect::OpenOrNonManifold { count: 1, .. })
    ));
}

/// The foil wing's thickness follows the NACA section: zero at both edges,
/// the stated maximum near 30 % chord.
#[test]
fn naca_section_thickness() {
    use hugmb_hydro::mesh::naca_half_thickness as h;
    assert!(h(0.12, 0.0).abs() < 1e-15);
    assert!(h(0.12, 1.0).abs() < 1e-4);
    let max = (0..=1000)
        .map(|i| h(0.12, i as f64 / 1000.0))
        .fold(0.0, f64::max);
    assert!(
        (2.0 * max - 0.12).abs() < 1e-3,
        "max thickness {}",
        2.0 * max
    );
}

/// The foil section's area factor is the integral of its thickness.
#[test]
fn naca_area_factor_is_the_integral() {
    let n = 200_000;
    let a: f64 = (0..n)
        .map(|i| {
            let x = (i as f64 + 0.5) / n as f64;
            2.0 * hugmb_hydro::mesh::naca_half_thickness(1.0, x)
        })
        .sum::<f64>()
        / n as f64;
    assert!((a - hugmb_hydro::mesh::NACA_AREA).abs() < 1e-4, "{a}");
}
