//! The least-squares circle through plane points (Kasa's algebraic fit,
//! I. Kasa, IEEE Trans. Instrum. Meas. 25, 1976): the turning radius of a
//! trajectory, shared by the 6-DOF vehicle's manoeuvres and the 2D CFD's
//! free-running turn. The points are centred on their mean before the
//! normal equations are formed (the fit is translation-invariant, and a
//! track far from the origin would otherwise lose digits), and the 3x3
//! system is solved by Cramer's rule (no allocator, no linear-algebra
//! crate: it builds for the Cortex-M4F with the rest of this crate).
//!
//! Kasa's fit is exact for points on a circle and, for a whole revolution
//! of a noisy track, unbiased to first order; on a short arc it shrinks the
//! radius, which is why [`CircleFit::rms_residual`] is reported beside it.

/// A fitted circle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircleFit {
    /// Centre (x, y).
    pub centre: (f64, f64),
    /// Radius (positive).
    pub radius: f64,
    /// Root mean square of the points' distances from the circle, in the
    /// points' unit.
    pub rms_residual: f64,
}

#[cfg(feature = "std")]
fn sqrt(x: f64) -> f64 {
    x.sqrt()
}

#[cfg(not(feature = "std"))]
fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The least-squares circle through `pts`, or `None` for fewer than three
/// points, collinear points or a non-finite one.
///
/// ```
/// use hugmb_numerics::circle::fit_circle;
/// let pts: Vec<(f64, f64)> = (0..12)
///     .map(|k| {
///         let t = k as f64 * 0.5;
///         (3.0 + 2.5 * t.cos(), -1.0 + 2.5 * t.sin())
///     })
///     .collect();
/// let c = fit_circle(&pts).unwrap();
/// assert!((c.radius - 2.5).abs() < 1e-9 && c.rms_residual < 1e-9);
/// assert!(fit_circle(&pts[..2]).is_none());
/// ```
pub fn fit_circle(pts: &[(f64, f64)]) -> Option<CircleFit> {
    if pts.len() < 3 || pts.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |s, p| (s.0 + p.0 / n, s.1 + p.1 / n));
    // x^2 + y^2 + D x + E y + F = 0 in centred coordinates.
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for p in pts {
        let (x, y) = (p.0 - mx, p.1 - my);
        let row = [x, y, 1.0];
        let rhs = -(x * x + y * y);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            b[i] += row[i] * rhs;
        }
    }
    let d = det3(a);
    let scale = a[0][0].max(a[1][1]).max(1e-300);
    if !(d.abs() > 1e-12 * scale * scale * n) {
        return None;
    }
    let solve = |k: usize| {
        let mut m = a;
        for i in 0..3 {
            m[i][k] = b[i];
        }
        det3(m) / d
    };
    let (dd, ee, ff) = (solve(0), solve(1), solve(2));
    let (cx, cy) = (-0.5 * dd, -0.5 * ee);
    let r2 = cx * cx + cy * cy - ff;
    if !(r2 > 0.0 && r2.is_finite()) {
        return None;
    }
    let radius = sqrt(r2);
    let ss = pts
        .iter()
        .map(|p| {
            let (x, y) = (p.0 - mx - cx, p.1 - my - cy);
            let e = sqrt(x * x + y * y) - radius;
            e * e
        })
        .sum::<f64>();
    Some(CircleFit {
        centre: (cx + mx, cy + my),
        radius,
        rms_residual: sqrt(ss / n),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(cx: f64, cy: f64, r: f64, n: usize, arc: f64) -> [(f64, f64); 64] {
        let mut p = [(0.0, 0.0); 64];
        for (k, q) in p.iter_mut().enumerate().take(n) {
            let t = arc * k as f64 / n as f64;
            *q = (cx + r * libm::cos(t), cy + r * libm::sin(t));
        }
        p
    }

    #[test]
    fn exact_on_a_circle_far_from_the_origin() {
        let p = ring(1.0e5, -2.0e5, 3.6, 64, 6.0);
        let c = fit_circle(&p).unwrap();
        assert!((c.centre.0 - 1.0e5).abs() < 1e-6 && (c.centre.1 + 2.0e5).abs() < 1e-6);
        assert!((c.radius - 3.6).abs() < 1e-7 && c.rms_residual < 1e-7);
    }

    #[test]
    fn translation_and_scale_carry_through() {
        let p = ring(0.0, 0.0, 1.0, 40, 4.0);
        let c0 = fit_circle(&p[..40]).unwrap();
        let q: [(f64, f64); 40] =
            core::array::from_fn(|i| (7.0 + 2.0 * p[i].0, -3.0 + 2.0 * p[i].1));
        let c1 = fit_circle(&q).unwrap();
        assert!((c1.radius - 2.0 * c0.radius).abs() < 1e-9);
        assert!((c1.centre.0 - (7.0 + 2.0 * c0.centre.0)).abs() < 1e-9);
    }

    #[test]
    fn degenerate_input_is_refused() {
        let line = [(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)];
        assert!(fit_circle(&line).is_none());
        assert!(fit_circle(&[(0.0, 0.0), (1.0, 0.0), (f64::NAN, 1.0)]).is_none());
        assert!(fit_circle(&[(0.0, 0.0); 5]).is_none());
    }

    #[test]
    fn residual_measures_the_scatter() {
        // Alternating radii r +- e: the residual is e.
        let mut p = ring(0.0, 0.0, 2.0, 64, core::f64::consts::TAU);
        for (k, q) in p.iter_mut().enumerate() {
            let f = if k % 2 == 0 { 1.01 } else { 0.99 };
            *q = (q.0 * f, q.1 * f);
        }
        let c = fit_circle(&p).unwrap();
        assert!((c.radius - 2.0).abs() < 1e-3);
        assert!((c.rms_residual - 0.02).abs() < 1e-3);
    }
}
