//! The SIMD batch IK (feature `simd`) against the scalar closed form: the
//! same roots to round-off on every lane, `None` exactly where the scalar
//! path errs, and the slice form's padding.
#![cfg(feature = "simd")]

mod common;

use hugmb_mechanism::batch::{LANES, inverse_roots_slices, inverse_roots_x4};
use hugmb_mechanism::*;
use proptest::prelude::*;

/// Agreement of a lane with the scalar path, rad (the two maths libraries
/// differ by a few ulp in sin/cos and atan2).
const TOL: f64 = 1e-13;

fn agree(
    g: &Geometry,
    a: f64,
    b: f64,
    s: f64,
    got: Option<[BranchRoots; 2]>,
) -> Result<(), TestCaseError> {
    match (inverse_roots(g, Attitude::new(a, b), s), got) {
        (Ok(want), Some(got)) => {
            for i in 0..2 {
                prop_assert!(
                    (want[i].home - got[i].home).abs() < TOL,
                    "home {i}: {} vs {}",
                    want[i].home,
                    got[i].home
                );
                prop_assert!(
                    (want[i].other - got[i].other).abs() < TOL,
                    "other {i}: {} vs {}",
                    want[i].other,
                    got[i].other
                );
            }
        }
        (Err(_), None) => {}
        (want, got) => prop_assert!(false, "scalar {want:?}, batch {got:?} at a {a} b {b} s {s}"),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, failure_persistence: None, ..ProptestConfig::default() })]

    /// Every lane equals the scalar IK, or fails where it fails, over poses
    /// wider than the reachable set (so both outcomes occur) and strokes past
    /// the ends.
    #[test]
    fn lanes_match_the_scalar_path(
        a in prop::array::uniform4(-1.8..1.8f64),
        b in prop::array::uniform4(-1.8..1.8f64),
        s in prop::array::uniform4(-0.012..0.012f64),
    ) {
        let g = common::geometry();
        let r = inverse_roots_x4(&g, a, b, s);
        for l in 0..LANES {
            agree(&g, a[l], b[l], s[l], r[l])?;
        }
    }

    /// Inside the working range (a tighter band: the roots must exist).
    #[test]
    fn reachable_lanes_match(
        a in prop::array::uniform4(-0.3..0.3f64),
        b in prop::array::uniform4(-0.3..0.3f64),
        s in prop::array::uniform4(-0.003..0.003f64),
    ) {
        let g = common::geometry();
        let r = inverse_roots_x4(&g, a, b, s);
        for l in 0..LANES {
            prop_assert!(r[l].is_some());
            agree(&g, a[l], b[l], s[l], r[l])?;
        }
    }
}

#[test]
fn non_finite_and_out_of_domain_lanes_are_none() {
    let g = common::geometry();
    let r = inverse_roots_x4(
        &g,
        [f64::NAN, 0.0, 0.0, f64::INFINITY],
        [0.0, f64::NAN, 2.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
    );
    assert!(r.iter().all(Option::is_none), "{r:?}");
    let r = inverse_roots_x4(&g, [0.0; 4], [0.0; 4], [f64::NAN, 0.02, -0.02, 0.0]);
    assert!(
        r[..3].iter().all(Option::is_none) && r[3].is_some(),
        "{r:?}"
    );
    // The home pose is theta = 0 on both branches.
    let h = r[3].unwrap();
    assert!(h[0].home.abs() < 1e-14 && h[1].home.abs() < 1e-14, "{h:?}");
}

#[test]
fn slices_of_any_length_are_filled_pose_by_pose() {
    let g = common::geometry();
    for n in [0usize, 1, 3, 4, 5, 9] {
        let a: Vec<f64> = (0..n).map(|i| 0.05 * i as f64 - 0.2).collect();
        let b: Vec<f64> = (0..n).map(|i| 0.2 - 0.03 * i as f64).collect();
        let s: Vec<f64> = (0..n).map(|i| 0.001 * i as f64 - 0.004).collect();
        let mut out = vec![None; n];
        inverse_roots_slices(&g, &a, &b, &s, &mut out);
        for i in 0..n {
            let want = inverse_roots(&g, Attitude::new(a[i], b[i]), s[i]).unwrap();
            let got = out[i].unwrap();
            assert!(
                (want[0].home - got[0].home).abs() < TOL
                    && (want[1].other - got[1].other).abs() < TOL
            );
        }
    }
}
