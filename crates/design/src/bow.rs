//! The bow's mass properties derived from its construction (the paper's
//! Table 8 is lost): the hull's own bow, the body of revolution from the
//! apex to U (hugmb-hydro's profile), as a thin shell of uniform thickness
//! and density, open at U (the joint side carries no base), with nothing
//! inside. Thin-shell integrals over the surface of revolution, dA = 2 pi r
//! sqrt(1 + r'^2) dxi, in the mechanism frame (z0 along the axis from U
//! towards the apex):
//!
//!   m = rho t A,  z_c = (1/A) int z dA,
//!   I_zz(U) = rho t int r^2 dA,  I_xx(U) = I_yy(U) = rho t int (r^2/2 + z^2) dA.
//!
//! Session 1's bow was "a 2 mm PLA conical shell, 180 mm base, 200 mm long
//! (0.35 kg)", a mass that its own description does not give (about 0.15 kg;
//! issue 9) and that a cone does not fit on the hull's 0.2 m ellipsoidal
//! bow. The default design now takes this derivation with 2 mm of PLA.

use hugmb_hydro::HullParams;
use hugmb_hydro::added_mass::integrate;

/// Density of printed PLA, kg/m^3 (the material's 1.24 g/cm^3; a printed
/// part's infill is taken as solid at 2 mm wall thickness).
pub const PLA_DENSITY: f64 = 1240.0;

/// The default bow shell's wall thickness, m.
pub const SHELL_THICKNESS: f64 = 0.002;

/// A bow shell's mass properties about U, mechanism frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BowShell {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass from U along z0, m.
    pub com: f64,
    /// Inertia about U: (I_xx = I_yy, I_zz), kg m^2.
    pub inertia_u: (f64, f64),
}

/// The shell of the hull's bow with wall `thickness` (m) and `density`
/// (kg/m^3).
pub fn bow_shell(hull: &HullParams, thickness: f64, density: f64) -> BowShell {
    let a = hull.bow_length();
    let h = 1e-6 * a;
    let slope = |x: f64| {
        let (x0, x1) = ((x - h).max(0.0), (x + h).min(a));
        (hull.radius(x1) - hull.radius(x0)) / (x1 - x0)
    };
    let da = |x: f64| 2.0 * std::f64::consts::PI * hull.radius(x) * (1.0 + slope(x).powi(2)).sqrt();
    let n = 20_000;
    let area = integrate(da, 0.0, a, n);
    let z = |x: f64| a - x;
    let mz = integrate(|x| z(x) * da(x), 0.0, a, n);
    let izz = integrate(|x| hull.radius(x).powi(2) * da(x), 0.0, a, n);
    let ixx = integrate(
        |x| (0.5 * hull.radius(x).powi(2) + z(x).powi(2)) * da(x),
        0.0,
        a,
        n,
    );
    let sigma = thickness * density;
    BowShell {
        mass: sigma * area,
        com: mz / area,
        inertia_u: (sigma * ixx, sigma * izz),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hemisphere (bow length = radius, exponent 2): the thin shell's
    /// known area 2 pi R^2, centroid R/2, I_zz = (2/3) m R^2 and, about the
    /// base centre, I_xx = (2/3) m R^2 as well (a full sphere shell's
    /// diameter moment, halved mass).
    #[test]
    fn hemisphere_shell() {
        let r = 0.1;
        let hull = HullParams {
            length: 0.8,
            diameter: 2.0 * r,
            bow_ratio: r / 0.8,
            nose_exponent: 2.0,
            ..HullParams::default()
        };
        let b = bow_shell(&hull, 1.0, 1.0);
        let m = 2.0 * std::f64::consts::PI * r * r;
        assert!((b.mass - m).abs() < 2e-3 * m, "{} vs {m}", b.mass);
        assert!((b.com - 0.5 * r).abs() < 2e-3 * r, "{}", b.com);
        let i = 2.0 / 3.0 * m * r * r;
        assert!(
            (b.inertia_u.1 - i).abs() < 3e-3 * i,
            "{} vs {i}",
            b.inertia_u.1
        );
        assert!(
            (b.inertia_u.0 - i).abs() < 3e-3 * i,
            "{} vs {i}",
            b.inertia_u.0
        );
    }
}
