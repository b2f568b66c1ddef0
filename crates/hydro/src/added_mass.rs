//! Added mass of the hull by slender-body strip theory (Newman, "Marine
//! Hydrodynamics", 1977, ch. 4; as Prestero 2001 applies it to REMUS): each
//! circular section of radius r carries rho pi r^2 of added mass for sway
//! and heave, each wing strip rho pi (c/2)^2 for heave; the axial term is
//! that of the prolate spheroid of the same length and diameter (Lamb's k1).
//! The matrix A is 6 x 6 over nu = (u, v, w, p, q, r) about a reference
//! point on the axis, from the kinetic energy nu^T A nu / 2 of the fluid:
//! a section at x moves with v + x r sideways and w - x q vertically. The
//! vertical tail fin adds its sway strips (a flat plate with its image).
//!
//! The bow's deflection is not in A (a few per cent of the sections move by
//! a few degrees); it enters through the forces of the hydrodynamic model.

use crate::hull::HullParams;
use nalgebra::Matrix6;

/// Why an added-mass matrix was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AddedMassError {
    /// Not positive definite (a degenerate hull).
    #[error(
        "the added-mass matrix is not positive definite for this hull (check hull.diameter_m and the wing sizes)"
    )]
    NotPositiveDefinite,
}

/// The trapezoid rule over [a, b] with n panels (the hull's profiles have
/// kinks at the bow's base and the tail's start, where higher-order rules
/// gain nothing; n is chosen per integral).
pub fn integrate<F: Fn(f64) -> f64>(f: F, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = 0.5 * (f(a) + f(b));
    for k in 1..n {
        s += f(a + h * k as f64);
    }
    s * h
}

/// The hull's displaced volume (revolved body plus wings), m^3.
pub fn volume(p: &HullParams) -> f64 {
    let body = integrate(
        |xi| std::f64::consts::PI * p.radius(xi).powi(2),
        0.0,
        p.length,
        4000,
    );
    let (r, b) = (0.5 * p.diameter, 0.5 * p.wing_span);
    // Foil sections (the mesh's NACA 4-digit, t/c constant along the span):
    // a section's area is NACA_AREA t c.
    let tc = p.wing_thickness / p.wing_root_chord;
    let wings = 2.0 * integrate(|y| p.chord(y).powi(2), r, b, 400) * tc * crate::mesh::NACA_AREA;
    let fin = p.fin_height * p.fin_chord * p.wing_thickness * crate::mesh::NACA_AREA;
    body + wings + fin
}

/// Lamb's axial added-mass coefficient k1 of a prolate spheroid of length
/// `l` and diameter `d`.
pub fn lamb_k1(l: f64, d: f64) -> f64 {
    let e = (1.0 - (d / l).powi(2)).max(1e-12).sqrt();
    let a0 = 2.0 * (1.0 - e * e) / e.powi(3) * (0.5 * ((1.0 + e) / (1.0 - e)).ln() - e);
    a0 / (2.0 - a0)
}

/// The added-mass matrix about the axis point `x_ref` (body x, m; the nose
/// tip is 0, stations aft are negative), for water density `rho`.
pub fn added_mass(p: &HullParams, rho: f64, x_ref: f64) -> Result<Matrix6<f64>, AddedMassError> {
    let n = 4000;
    let a = |xi: f64| rho * std::f64::consts::PI * p.radius(xi).powi(2);
    let x = |xi: f64| -xi - x_ref;
    let m0 = integrate(a, 0.0, p.length, n);
    let m1 = integrate(|xi| a(xi) * x(xi), 0.0, p.length, n);
    let m2 = integrate(|xi| a(xi) * x(xi).powi(2), 0.0, p.length, n);
    // Wings: heave strips at the quarter chord.
    let (r, b) = (0.5 * p.diameter, 0.5 * p.wing_span);
    let strip = |y: f64| rho * std::f64::consts::PI * (0.5 * p.chord(y)).powi(2);
    let w0 = 2.0 * integrate(strip, r, b, 400);
    let w2y = 2.0 * integrate(|y| strip(y) * y * y, r, b, 400);
    let xw = -p.wing_position - 0.25 * p.wing_root_chord - x_ref;
    let vol = integrate(
        |xi| std::f64::consts::PI * p.radius(xi).powi(2),
        0.0,
        p.length,
        n,
    );
    let mut m = Matrix6::zeros();
    m[(0, 0)] = lamb_k1(p.length, p.diameter) * rho * vol;
    m[(1, 1)] = m0;
    m[(2, 2)] = m0 + w0;
    m[(3, 3)] = w2y;
    m[(4, 4)] = m2 + w0 * xw * xw;
    m[(5, 5)] = m2;
    m[(1, 5)] = m1;
    m[(5, 1)] = m1;
    m[(2, 4)] = -(m1 + w0 * xw);
    m[(4, 2)] = m[(2, 4)];
    // The vertical fin: a plate of height h with its image in the hull
    // carries rho pi h^2 / 2 per unit chord in sway, at its centre (x_f, z_f);
    // a point there sways with v + x_f r - z_f p (a rank-one addition).
    if p.fin_height > 0.0 {
        let mf = 0.5 * rho * std::f64::consts::PI * p.fin_height.powi(2) * p.fin_chord;
        let xf = -p.fin_position - 0.5 * p.fin_chord - x_ref;
        let zf = -(p.radius(p.fin_position + 0.5 * p.fin_chord) + 0.5 * p.fin_height);
        let g = [(1, 1.0), (5, xf), (3, -zf)];
        for &(i, gi) in &g {
            for &(j, gj) in &g {
                m[(i, j)] += mf * gi * gj;
            }
        }
    }
    if m.cholesky().is_none() {
        return Err(AddedMassError::NotPositiveDefinite);
    }
    Ok(m)
}
