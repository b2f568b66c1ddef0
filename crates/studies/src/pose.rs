//! The mechanism at one pose, in the edge units people and programs use
//! (degrees, millimetres): inverse kinematics (Eqs 3-1 to 3-10, exact
//! closure, both assemblies), forward kinematics (exact and the paper's
//! planar Eqs 3-12, 3-13) and the velocity model (Eqs 3-16, 3-17; printed,
//! derived and corrected). `hugmb ik | fk | jacobian` print these, and the
//! Python package evaluates them over arrays.
//!
//! A [`Poser`] holds what every pose of a design shares (the geometry, the
//! safe drive box of the driving range, the vehicle's stroke choice), so a
//! batch computes the driving range once.

use crate::analysis::{self as an, d};
use crate::error::{Error, Result};
use hugmb_design::Design;
use hugmb_mechanism::{
    Drive, DriveBox, Geometry, Phase, apex, corrected_eq316, forward, forward_planar,
    inverse_roots, jacobian, phase_of, printed_eq316,
};
use hugmb_vehicle::BowEnvelope;
use serde::Serialize;

/// Inverse kinematics at one pose (`hugmb ik --json`, less the design-wide
/// safe box, which [`Poser::safe_box_deg`] gives).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Ik {
    /// Bow pitch, deg.
    pub alpha_deg: f64,
    /// Bow yaw, deg.
    pub beta_deg: f64,
    /// Stroke, mm (given, or chosen as the vehicle does).
    pub s_mm: f64,
    /// Whether the stroke was chosen (Phase I at 0, else the nearest reaching stroke).
    pub s_chosen: bool,
    /// Crank 1, home assembly, deg.
    pub theta1_deg: f64,
    /// Crank 2, home assembly, deg.
    pub theta2_deg: f64,
    /// Whether the cranks lie inside the safe drive box.
    pub in_safe_range: bool,
    /// The other assembly's cranks, deg.
    pub other_assembly: Cranks,
}

/// One pose of [`Poser::ik_batch`]: [`Ik`]'s numbers, flat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IkRow {
    /// Crank 1, home assembly, deg.
    pub theta1_deg: f64,
    /// Crank 2, home assembly, deg.
    pub theta2_deg: f64,
    /// Crank 1, other assembly, deg.
    pub other_theta1_deg: f64,
    /// Crank 2, other assembly, deg.
    pub other_theta2_deg: f64,
    /// Stroke, mm.
    pub s_mm: f64,
    /// Whether the home cranks lie inside the safe drive box.
    pub in_safe_range: bool,
}

impl From<&Ik> for IkRow {
    fn from(r: &Ik) -> Self {
        IkRow {
            theta1_deg: r.theta1_deg,
            theta2_deg: r.theta2_deg,
            other_theta1_deg: r.other_assembly.theta1_deg,
            other_theta2_deg: r.other_assembly.theta2_deg,
            s_mm: r.s_mm,
            in_safe_range: r.in_safe_range,
        }
    }
}

/// A pair of crank angles, deg.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Cranks {
    /// Crank 1, deg.
    pub theta1_deg: f64,
    /// Crank 2, deg.
    pub theta2_deg: f64,
}

/// Forward kinematics at one crank pair (`hugmb fk --json`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fk {
    /// Crank 1, deg.
    pub theta1_deg: f64,
    /// Crank 2, deg.
    pub theta2_deg: f64,
    /// Stroke, mm.
    pub s_mm: f64,
    /// Bow pitch, exact, deg.
    pub alpha_deg: f64,
    /// Bow yaw, exact, deg.
    pub beta_deg: f64,
    /// Bow pitch of the paper's planar Eqs 3-12, 3-13, deg.
    pub planar_alpha_deg: f64,
    /// Bow yaw of the planar equations, deg.
    pub planar_beta_deg: f64,
    /// Planar minus exact pitch, deg.
    pub planar_error_alpha_deg: f64,
    /// Planar minus exact yaw, deg.
    pub planar_error_beta_deg: f64,
    /// The apex M in the body frame, mm.
    pub apex_mm: [f64; 3],
    /// Whether the cranks lie inside the safe drive box.
    pub in_safe_range: bool,
}

/// The velocity model at one pose (`hugmb jacobian --json`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Jacobian {
    /// Bow pitch, deg.
    pub alpha_deg: f64,
    /// Bow yaw, deg.
    pub beta_deg: f64,
    /// Stroke, mm.
    pub s_mm: f64,
    /// Crank 1 (home assembly), deg.
    pub theta1_deg: f64,
    /// Crank 2 (home assembly), deg.
    pub theta2_deg: f64,
    /// I = d(theta1, theta2)/d(alpha, beta), derived.
    #[serde(rename = "I")]
    pub i: [[f64; 2]; 2],
    /// Its inverse (Eq 3-17).
    #[serde(rename = "I_inv")]
    pub i_inv: [[f64; 2]; 2],
    /// Condition number of I.
    pub condition_number: f64,
    /// How near each branch is to a dead centre (0 at one).
    pub dead_centre_measure: [f64; 2],
    /// How near the pose is to losing attitude control (0 there).
    pub attitude_measure: f64,
    /// Eq 3-16 as printed.
    pub printed_eq3_16: [[f64; 2]; 2],
    /// Printed minus derived.
    pub printed_minus_derived: [[f64; 2]; 2],
    /// Eq 3-16 with its misprints corrected.
    pub corrected_eq3_16: [[f64; 2]; 2],
}

/// What every pose of a design shares.
#[derive(Clone, Debug)]
pub struct Poser {
    design: Design,
    /// The geometry and the safe drive box of the driving range.
    env: BowEnvelope,
}

impl Poser {
    /// The poses of `design`: its driving range is computed once here.
    ///
    /// ```
    /// let p = hugmb_studies::pose::Poser::new(&hugmb_design::Design::prototype()?)?;
    /// let ik = p.ik(0.0, -20.0, Some(0.0))?;
    /// assert!(ik.in_safe_range);
    /// # Ok::<(), hugmb_studies::Error>(())
    /// ```
    pub fn new(design: &Design) -> Result<Self> {
        Ok(Poser {
            design: design.clone(),
            env: BowEnvelope {
                geometry: design.geometry,
                drive_box: an::range(design)?.drive_box(),
            },
        })
    }

    /// The geometry.
    pub fn geometry(&self) -> &Geometry {
        &self.design.geometry
    }

    /// The safe drive box, rad.
    pub fn drive_box(&self) -> DriveBox {
        self.env.drive_box
    }

    /// The safe drive box, deg: ([theta1 lo, hi], [theta2 lo, hi]).
    pub fn safe_box_deg(&self) -> ([f64; 2], [f64; 2]) {
        (
            [
                d(self.env.drive_box.theta1.0),
                d(self.env.drive_box.theta1.1),
            ],
            [
                d(self.env.drive_box.theta2.0),
                d(self.env.drive_box.theta2.1),
            ],
        )
    }

    /// The design's stroke range, mm.
    pub fn stroke_range_mm(&self) -> (f64, f64) {
        let g = self.geometry();
        (g.s_min() * 1e3, g.s_max() * 1e3)
    }

    /// A stroke in mm checked against the design's stroke (`--s`), in m.
    pub fn stroke(&self, s_mm: f64) -> Result<f64> {
        an::stroke_flag(&self.design, s_mm)
    }

    /// Inverse kinematics at (alpha, beta) deg and stroke `s_mm` (None: the
    /// vehicle's choice, Phase I at 0, else the nearest reaching stroke).
    /// An unreachable pose's error says which stroke would reach it.
    pub fn ik(&self, alpha_deg: f64, beta_deg: f64, s_mm: Option<f64>) -> Result<Ik> {
        let att = an::att_deg(alpha_deg, beta_deg);
        let s = match s_mm {
            Some(mm) => self.stroke(mm)?,
            None => self.env.reach(att).map(|c| c.s).unwrap_or(0.0),
        };
        let roots = inverse_roots(self.geometry(), att, s).map_err(|e| {
            let hint = match self.env.reach(att) {
                Ok(c) if s_mm.is_some() => format!(
                    " (s = {:.1} mm reaches this pose inside the safe range: give --s {:.1}, or leave --s out)",
                    c.s * 1e3,
                    c.s * 1e3
                ),
                Ok(_) => String::new(),
                Err(_) => format!(
                    " (no stroke in the design's range reaches this pose inside the safe range; {})",
                    self.env.reach_hint(att)
                ),
            };
            Error::Kinematics {
                context: format!(
                    "ik at alpha = {alpha_deg} deg, beta = {beta_deg} deg, s = {} mm{hint}",
                    s * 1e3
                ),
                source: e,
            }
        })?;
        let dr = Drive::new(roots[0].home, roots[1].home);
        Ok(Ik {
            alpha_deg,
            beta_deg,
            s_mm: s * 1e3,
            s_chosen: s_mm.is_none(),
            theta1_deg: d(dr.theta1),
            theta2_deg: d(dr.theta2),
            in_safe_range: self.env.drive_box.contains(dr),
            other_assembly: Cranks {
                theta1_deg: d(roots[0].other),
                theta2_deg: d(roots[1].other),
            },
        })
    }

    /// [`Poser::ik`] over many poses at given strokes (degrees, mm; the
    /// slices as long as each other, or `s_mm` of length one: that stroke
    /// for every pose, checked once), four poses to a SIMD vector
    /// ([`hugmb_mechanism::batch`]): `each(i, result)` for pose i, in order.
    /// The rows equal [`Poser::ik`]'s to a few ulp (the vector maths
    /// library's sin/cos and atan2); a pose the vector path refuses (a
    /// stroke outside the design's, an unreachable pose, a non-finite input)
    /// is handed to [`Poser::ik`], so its error is that function's. `each`
    /// may end the batch early (`ControlFlow::Break`: a caller that raises
    /// on the first error need not have the rest's messages built).
    pub fn ik_batch(
        &self,
        alpha_deg: &[f64],
        beta_deg: &[f64],
        s_mm: &[f64],
        mut each: impl FnMut(usize, Result<IkRow>) -> std::ops::ControlFlow<()>,
    ) {
        use hugmb_mechanism::batch::{LANES, inverse_roots_x4};
        let g = self.geometry();
        let one = s_mm.len() == 1;
        let n = alpha_deg.len().min(beta_deg.len());
        let n = if one { n } else { n.min(s_mm.len()) };
        let s_of = |k: usize| if one { s_mm[0] } else { s_mm[k] };
        // The scalar path's stroke (checked, clamped); a refused one NaN,
        // which the vector path refuses too (and hands back to `ik`).
        let stroke = |mm: f64| self.stroke(mm).unwrap_or(f64::NAN);
        let s_one = s_mm.first().map_or(f64::NAN, |mm| stroke(*mm));
        // Two vectors a step: their dependency chains (sin/cos, the bow
        // points, sqrt, atan2) are independent, so the processor overlaps
        // them.
        const STEP: usize = 2 * LANES;
        let mut i = 0;
        while i < n {
            let m = (n - i).min(STEP);
            // The last step padded with the home pose.
            let (mut a, mut b, mut s) = ([0.0; STEP], [0.0; STEP], [0.0; STEP]);
            for l in 0..m {
                a[l] = alpha_deg[i + l].to_radians();
                b[l] = beta_deg[i + l].to_radians();
                s[l] = if one { s_one } else { stroke(s_mm[i + l]) };
            }
            let half = |v: &[f64; STEP], h: usize| -> [f64; LANES] {
                [
                    v[h * LANES],
                    v[h * LANES + 1],
                    v[h * LANES + 2],
                    v[h * LANES + 3],
                ]
            };
            let r0 = inverse_roots_x4(g, half(&a, 0), half(&b, 0), half(&s, 0));
            let r1 = inverse_roots_x4(g, half(&a, 1), half(&b, 1), half(&s, 1));
            for l in 0..m {
                let k = i + l;
                let r = if l < LANES { r0[l] } else { r1[l - LANES] };
                let flow = each(
                    k,
                    match r {
                        Some([b1, b2]) => Ok(IkRow {
                            theta1_deg: d(b1.home),
                            theta2_deg: d(b2.home),
                            other_theta1_deg: d(b1.other),
                            other_theta2_deg: d(b2.other),
                            s_mm: s[l] * 1e3,
                            in_safe_range: self
                                .env
                                .drive_box
                                .contains(Drive::new(b1.home, b2.home)),
                        }),
                        None => self
                            .ik(alpha_deg[k], beta_deg[k], Some(s_of(k)))
                            .map(|r| IkRow::from(&r)),
                    },
                );
                if flow.is_break() {
                    return;
                }
            }
            i += m;
        }
    }

    /// The pose's phase (Sect. 4.2.1): Phase I (s = 0), Phase II with the
    /// stroke it needs, or unreachable in the safe box (scans 200 strokes).
    pub fn phase(&self, alpha_deg: f64, beta_deg: f64) -> String {
        phase_name(&phase_of(
            self.geometry(),
            &self.env.drive_box,
            an::att_deg(alpha_deg, beta_deg),
            200,
        ))
    }

    /// Forward kinematics at cranks (theta1, theta2) deg and stroke `s_mm`.
    pub fn fk(&self, theta1_deg: f64, theta2_deg: f64, s_mm: f64) -> Result<Fk> {
        let g = self.geometry();
        let s = self.stroke(s_mm)?;
        let dr = Drive::new(theta1_deg.to_radians(), theta2_deg.to_radians());
        // The context is formatted only on failure: a batch pays nothing.
        let ctx =
            || format!("fk at theta1 = {theta1_deg} deg, theta2 = {theta2_deg} deg, s = {s_mm} mm");
        let ex = forward(g, dr, s).map_err(|e| Error::kin(ctx())(e))?;
        let pl =
            forward_planar(g, dr, s).map_err(|e| Error::kin(format!("planar {}", ctx()))(e))?;
        let m = apex(g, ex, s);
        Ok(Fk {
            theta1_deg,
            theta2_deg,
            s_mm,
            alpha_deg: d(ex.alpha),
            beta_deg: d(ex.beta),
            planar_alpha_deg: d(pl.alpha),
            planar_beta_deg: d(pl.beta),
            planar_error_alpha_deg: d(pl.alpha - ex.alpha),
            planar_error_beta_deg: d(pl.beta - ex.beta),
            apex_mm: [m[0] * 1e3, m[1] * 1e3, m[2] * 1e3],
            in_safe_range: self.env.drive_box.contains(dr),
        })
    }

    /// The velocity model at (alpha, beta) deg and stroke `s_mm`.
    pub fn jacobian(&self, alpha_deg: f64, beta_deg: f64, s_mm: f64) -> Result<Jacobian> {
        let g = self.geometry();
        let s = self.stroke(s_mm)?;
        let att = an::att_deg(alpha_deg, beta_deg);
        let (dr, j) = jacobian(g, att, s).map_err(|e| {
            Error::kin(format!(
                "jacobian at alpha = {alpha_deg} deg, beta = {beta_deg} deg, s = {s_mm} mm"
            ))(e)
        })?;
        let p = printed_eq316(g, att, s, dr);
        let c = corrected_eq316(g, att, s, dr);
        let diff = [
            [p[0][0] - j.i[0][0], p[0][1] - j.i[0][1]],
            [p[1][0] - j.i[1][0], p[1][1] - j.i[1][1]],
        ];
        Ok(Jacobian {
            alpha_deg,
            beta_deg,
            s_mm,
            theta1_deg: d(dr.theta1),
            theta2_deg: d(dr.theta2),
            i: j.i,
            i_inv: j.i_inv,
            condition_number: j.condition,
            dead_centre_measure: j.dead_centre_measure,
            attitude_measure: j.attitude_measure,
            printed_eq3_16: p,
            printed_minus_derived: diff,
            corrected_eq3_16: c,
        })
    }
}

/// A phase, as `hugmb ik` prints it.
pub fn phase_name(p: &Phase) -> String {
    match p {
        Phase::One { .. } => "I (s = 0)".into(),
        Phase::Two { s, .. } => format!("II (needs s = {:.2} mm)", s * 1e3),
        Phase::Unreachable => "unreachable in the safe box".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poser() -> Poser {
        Poser::new(&Design::prototype().unwrap()).unwrap()
    }

    #[test]
    fn ik_then_fk_returns_the_pose() {
        let p = poser();
        for (a, b) in [(0.0, 0.0), (10.0, -20.0), (-15.0, 25.0), (20.0, 10.0)] {
            let ik = p.ik(a, b, Some(0.0)).unwrap();
            let fk = p.fk(ik.theta1_deg, ik.theta2_deg, 0.0).unwrap();
            assert!((fk.alpha_deg - a).abs() < 1e-9, "{a} {b}: {fk:?}");
            assert!((fk.beta_deg - b).abs() < 1e-9, "{a} {b}: {fk:?}");
        }
    }

    #[test]
    fn jacobian_inverse_is_an_inverse() {
        let j = poser().jacobian(12.0, -18.0, 0.0).unwrap();
        for r in 0..2 {
            for c in 0..2 {
                let v: f64 = (0..2).map(|k| j.i[r][k] * j.i_inv[k][c]).sum();
                let want = if r == c { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-9, "{r}{c}: {v}");
            }
        }
    }

    #[test]
    fn a_chosen_stroke_reaches_what_s_zero_cannot() {
        let p = poser();
        // beta = -30 deg at alpha = 0 misses closure at s = 0 (issue 13) ...
        let e = p.ik(0.0, -30.0, Some(0.0)).unwrap_err().to_string();
        assert!(e.contains("reaches this pose"), "{e}");
        // ... and the vehicle's choice of stroke reaches it.
        let ik = p.ik(0.0, -30.0, None).unwrap();
        assert!(ik.s_chosen && ik.s_mm != 0.0 && ik.in_safe_range, "{ik:?}");
    }

    #[test]
    fn a_pose_no_stroke_reaches_names_the_reachable_range() {
        let e = poser().ik(0.0, 40.0, None).unwrap_err().to_string();
        assert!(
            e.contains("the bow reaches beta =") && e.contains("the nearest pose being beta ="),
            "{e}"
        );
    }

    #[test]
    fn the_batch_equals_ik_pose_by_pose_errors_included() {
        let p = poser();
        let (lo, hi) = p.stroke_range_mm();
        let n = 67;
        let f = |i: usize, k: f64| ((i as f64 * k).sin() * 1e4).fract();
        let a: Vec<f64> = (0..n).map(|i| 32.0 * f(i, 1.3)).collect();
        let b: Vec<f64> = (0..n).map(|i| 32.0 * f(i, 2.7)).collect();
        let mut s: Vec<f64> = (0..n)
            .map(|i| lo + (hi - lo) * (0.5 + 0.6 * f(i, 0.9)))
            .collect();
        s[7] = f64::NAN;
        s[8] = hi; // the stroke's end itself
        let mut a = a;
        a[9] = f64::INFINITY;
        let (mut seen, mut failed) = (0, 0);
        p.ik_batch(&a, &b, &s, |i, got| {
            assert_eq!(i, seen);
            seen += 1;
            match (p.ik(a[i], b[i], Some(s[i])), got) {
                (Ok(w), Ok(g)) => {
                    for (x, y) in [
                        (w.theta1_deg, g.theta1_deg),
                        (w.theta2_deg, g.theta2_deg),
                        (w.other_assembly.theta1_deg, g.other_theta1_deg),
                        (w.other_assembly.theta2_deg, g.other_theta2_deg),
                        (w.s_mm, g.s_mm),
                    ] {
                        assert!((x - y).abs() < 1e-11, "pose {i}: {x} vs {y}");
                    }
                    assert_eq!(w.in_safe_range, g.in_safe_range, "pose {i}");
                }
                (Err(w), Err(g)) => {
                    failed += 1;
                    assert_eq!(w.to_string(), g.to_string());
                }
                (w, g) => panic!("pose {i}: ik {w:?}, batch {g:?}"),
            }
            std::ops::ControlFlow::Continue(())
        });
        assert_eq!(seen, n);
        // Both outcomes are exercised (the poses reach past the workspace).
        assert!(failed >= 3 && failed < n / 2, "{failed} of {n} failed");
        // A caller may stop at the first error: nothing after it is seen.
        let mut last = None;
        p.ik_batch(&a, &b, &s, |i, got| {
            last = Some(i);
            if got.is_err() {
                std::ops::ControlFlow::Break(())
            } else {
                std::ops::ControlFlow::Continue(())
            }
        });
        assert_eq!(last, Some(7), "the first failing pose is the NaN stroke's");
        // One stroke for every pose: the same rows as that stroke repeated,
        // and a refused one fails every pose with ik's error.
        for one in [0.5 * (lo + hi), hi + 1.0] {
            let many = vec![one; n];
            let (mut x, mut y) = (Vec::new(), Vec::new());
            p.ik_batch(&a, &b, &[one], |_, r| {
                x.push(r.map_err(|e| e.to_string()));
                std::ops::ControlFlow::Continue(())
            });
            p.ik_batch(&a, &b, &many, |_, r| {
                y.push(r.map_err(|e| e.to_string()));
                std::ops::ControlFlow::Continue(())
            });
            assert_eq!(x.len(), n);
            assert_eq!(x, y, "s = {one} mm");
            assert_eq!(x.iter().all(|r| r.is_err()), one > hi, "s = {one} mm");
        }
    }

    #[test]
    fn strokes_outside_the_design_are_refused_naming_the_range() {
        let e = poser().fk(0.0, 0.0, 1e3).unwrap_err().to_string();
        assert!(e.contains("--s") && e.contains("stroke"), "{e}");
    }
}
