//! Inverse kinematics of many poses at once, four to a SIMD vector (feature
//! `simd`; the `wide` crate's portable `f64x4`). The same closed form as
//! [`crate::ik`] (Sect. 3.2.1, from Eqs 3-10 and 3-11): the bow points from
//! the attitude, each branch's closure A cos t + B sin t = C, both roots
//! theta = atan2(B C - sigma A W, A C + sigma B W) with W = sqrt(A^2 + B^2 -
//! C^2) (the scalar code divides both arguments by A^2 + B^2, which atan2
//! does not need; W is shared by the two roots).
//!
//! What differs from the scalar path is only the maths library: `wide`'s
//! sin/cos and atan2 are Agner Fog's vector polynomials (a few ulp), so a
//! lane agrees with [`crate::inverse_roots`] to about 1e-15 rad, not to the
//! bit (a property test holds it to 1e-13). A lane that fails any of the
//! scalar path's checks (a non-finite input, |alpha| or |beta| beyond pi/2,
//! a stroke outside the geometry's, a branch that cannot close) comes back
//! `None`: the caller asks [`crate::inverse_roots`] for that pose's error,
//! so the batch never invents a message of its own.
//!
//! The on-board build leaves the feature off (nothing here runs on the
//! vehicle, and `wide` then is not compiled in).

use crate::geometry::Geometry;
use crate::ik::BranchRoots;
use wide::{CmpGe, CmpGt, CmpLe, f64x4};

/// Poses a vector holds.
pub const LANES: usize = 4;

/// Both assembly roots of both branches for four poses at once (radians;
/// `alpha`, `beta` and the stroke `s` per lane); `None` where the pose fails a
/// check of [`crate::inverse_roots`] (ask it for the error).
///
/// ```
/// use hugmb_mechanism::{batch, inverse_roots, Attitude, Geometry, GeometryParams};
/// let g = Geometry::with_home_closure(GeometryParams {
///     s: 0.0245, d0: 0.0403, l1: 0.020, l2: 0.0, l3: 0.015, l4: 0.012,
///     ls: 0.2, s_min: -0.01, s_max: 0.01,
/// }).unwrap();
/// let r = batch::inverse_roots_x4(&g, [0.0, 0.1, -0.2, 3.0], [0.0, -0.2, 0.1, 0.0], [0.0; 4]);
/// let one = inverse_roots(&g, Attitude::new(0.1, -0.2), 0.0).unwrap();
/// assert!((r[1].unwrap()[0].home - one[0].home).abs() < 1e-13);
/// assert!(r[3].is_none()); // alpha = 3 rad is outside [-pi/2, pi/2]
/// ```
#[inline(always)]
pub fn inverse_roots_x4(
    g: &Geometry,
    alpha: [f64; LANES],
    beta: [f64; LANES],
    s: [f64; LANES],
) -> [Option<[BranchRoots; 2]>; LANES] {
    let (a, b, sv) = (f64x4::from(alpha), f64x4::from(beta), f64x4::from(s));
    let lim = f64x4::splat(core::f64::consts::FRAC_PI_2);
    // The scalar path's checks; NaN fails every comparison.
    let eps = 1e-12;
    let mut ok = a.abs().cmp_le(lim)
        & b.abs().cmp_le(lim)
        & sv.cmp_ge(f64x4::splat(g.s_min() - eps))
        & sv.cmp_le(f64x4::splat(g.s_max() + eps));
    let (sa, ca) = a.sin_cos();
    let (sb, cb) = b.sin_cos();
    let (l3, l4) = (f64x4::splat(g.l3()), f64x4::splat(g.l4()));
    let d = f64x4::splat(g.d0()) + sv;
    // The bow points (closure::bow_points): Rx(alpha) Ry(beta) of (L3, 0, L4)
    // and (0, L3, L4) about U, lifted by D0 + s.
    let w = l4 * cb - l3 * sb;
    let p1 = [l3 * cb + l4 * sb, -w * sa, w * ca + d];
    let p2 = [l4 * sb, l3 * ca - l4 * cb * sa, l3 * sa + l4 * cb * ca + d];
    let (sbase, l1, l2) = (
        f64x4::splat(g.s()),
        f64x4::splat(g.l1()),
        f64x4::splat(g.l2()),
    );
    let k = l2 * l2 - l1 * l1;
    let two_l1 = f64x4::splat(2.0) * l1;
    // (radial, axial, lateral, sign of B) per branch, as ik::branch_equations.
    let branches = [(p1[0], p1[2], p1[1], 1.0), (p2[1], p2[2], p2[0], -1.0)];
    let mut roots = [[f64x4::ZERO; 2]; 2];
    for (i, (radial, axial, lateral, b_sign)) in branches.into_iter().enumerate() {
        let dr = sbase - radial;
        let ca_ = two_l1 * dr;
        let cb_ = f64x4::splat(b_sign) * two_l1 * axial;
        let cc = k - dr * dr - lateral * lateral - axial * axial;
        let r2 = ca_ * ca_ + cb_ * cb_;
        let w2 = r2 - cc * cc;
        ok &= w2.cmp_ge(f64x4::ZERO) & r2.cmp_gt(f64x4::ZERO);
        let wr = w2.max(f64x4::ZERO).sqrt();
        let sg = f64x4::splat(g.home_sign(i));
        let (ac, bc, aw, bw) = (ca_ * cc, cb_ * cc, ca_ * wr, cb_ * wr);
        roots[i][0] = (bc - sg * aw).atan2(ac + sg * bw);
        roots[i][1] = (bc + sg * aw).atan2(ac - sg * bw);
    }
    let ok = ok.move_mask();
    let (h1, o1) = (roots[0][0].to_array(), roots[0][1].to_array());
    let (h2, o2) = (roots[1][0].to_array(), roots[1][1].to_array());
    let lane = |l: usize| {
        ((ok >> l) & 1 == 1).then_some([
            BranchRoots {
                home: h1[l],
                other: o1[l],
            },
            BranchRoots {
                home: h2[l],
                other: o2[l],
            },
        ])
    };
    [lane(0), lane(1), lane(2), lane(3)]
}

/// [`inverse_roots_x4`] over slices of any length (the last partial vector
/// padded with the home pose): `out[i]` for pose i. The slices must be as
/// long as `out`; extra input is ignored.
pub fn inverse_roots_slices(
    g: &Geometry,
    alpha: &[f64],
    beta: &[f64],
    s: &[f64],
    out: &mut [Option<[BranchRoots; 2]>],
) {
    let n = out.len().min(alpha.len()).min(beta.len()).min(s.len());
    let mut i = 0;
    while i < n {
        let m = (n - i).min(LANES);
        let lane = |v: &[f64]| core::array::from_fn(|l| if l < m { v[i + l] } else { 0.0 });
        let r = inverse_roots_x4(g, lane(alpha), lane(beta), lane(s));
        out[i..i + m].copy_from_slice(&r[..m]);
        i += m;
    }
}
