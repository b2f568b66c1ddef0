//! A triangulated surface of the hull with the bow deflected by the
//! mechanism (attitude alpha, beta about U and the stroke s), and its export
//! as ASCII STL (for CAD and for CFD meshing). The bow and the fuselage are
//! two closed shells (the real bow overlaps the fuselage under a shroud);
//! each wing is a thin closed box.

use crate::hull::HullParams;
use hugmb_mechanism::{Attitude, BowRotation};
use std::fmt::Write as _;

/// A point or vector in the body frame, m.
pub type P3 = [f64; 3];

/// A triangle soup.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Triangles, vertices counter-clockwise seen from outside.
    pub triangles: Vec<[P3; 3]>,
}

/// The mechanism-to-body rotation applied to the bow (z0 -> x, x0 -> -y,
/// y0 -> -z; see hull.rs).
pub fn bow_rotation_body(att: Attitude) -> [[f64; 3]; 3] {
    let r = BowRotation::new(att).r;
    // T maps mechanism components to body components: b = T m.
    let t = [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
    let mut tr = [[0.0; 3]; 3];
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            tr[i][j] = (0..3).map(|k| t[i][k] * r[k][j]).sum();
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3).map(|k| tr[i][k] * t[j][k]).sum(); // T R T^T
        }
    }
    out
}

fn ring(p: &HullParams, xi: f64, n: usize) -> Vec<P3> {
    let r = p.radius(xi);
    (0..n)
        .map(|j| {
            let f = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
            [-xi, r * f.cos(), r * f.sin()]
        })
        .collect()
}

fn shell(p: &HullParams, from: f64, to: f64, nx: usize, nt: usize) -> Mesh {
    let mut m = Mesh::default();
    // Cosine spacing: fine near the ends, where the profile curves.
    let st: Vec<f64> = (0..=nx)
        .map(|k| {
            from + (to - from) * 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / nx as f64).cos())
        })
        .collect();
    let rings: Vec<Vec<P3>> = st.iter().map(|&x| ring(p, x, nt)).collect();
    for k in 0..nx {
        for j in 0..nt {
            let (a, b) = (rings[k][j], rings[k][(j + 1) % nt]);
            let (c, d) = (rings[k + 1][j], rings[k + 1][(j + 1) % nt]);
            m.triangles.push([a, c, b]);
            m.triangles.push([b, c, d]);
        }
    }
    // Close open ends with fans (a ring of zero radius gives degenerate,
    // harmless triangles).
    for (k, front) in [(0usize, true), (nx, false)] {
        let centre = [-st[k], 0.0, 0.0];
        if p.radius(st[k]) > 0.0 {
            for j in 0..nt {
                let (a, b) = (rings[k][j], rings[k][(j + 1) % nt]);
                m.triangles.push(if front {
                    [centre, a, b]
                } else {
                    [centre, b, a]
                });
            }
        }
    }
    m
}

fn wing(p: &HullParams, side: f64) -> Mesh {
    let (r, b, h) = (0.5 * p.diameter, 0.5 * p.wing_span, 0.5 * p.wing_thickness);
    let x0 = -p.wing_position;
    // Planform corners: root LE, root TE, tip TE, tip LE (tip swept so the
    // quarter-chord line is straight).
    let qc = x0 - 0.25 * p.wing_root_chord;
    let tip_le = qc + 0.25 * p.wing_tip_chord;
    let pts = [
        [x0, side * r],
        [x0 - p.wing_root_chord, side * r],
        [tip_le - p.wing_tip_chord, side * b],
        [tip_le, side * b],
    ];
    let top: Vec<P3> = pts.iter().map(|q| [q[0], q[1], -h]).collect();
    let bot: Vec<P3> = pts.iter().map(|q| [q[0], q[1], h]).collect();
    let mut m = Mesh::default();
    let quad = |m: &mut Mesh, a: P3, b: P3, c: P3, d: P3| {
        m.triangles.push([a, b, c]);
        m.triangles.push([a, c, d]);
    };
    quad(&mut m, top[0], top[1], top[2], top[3]);
    quad(&mut m, bot[3], bot[2], bot[1], bot[0]);
    for i in 0..4 {
        let j = (i + 1) % 4;
        quad(&mut m, top[j], top[i], bot[i], bot[j]);
    }
    if side < 0.0 {
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
    }
    m
}

/// The vertical tail fin: a thin box standing on the hull's top (-z).
fn fin(p: &HullParams) -> Mesh {
    let mut m = Mesh::default();
    if p.fin_height <= 0.0 {
        return m;
    }
    let (x0, x1) = (-p.fin_position, -p.fin_position - p.fin_chord);
    let root = -p.radius(p.fin_position + 0.5 * p.fin_chord) + 0.002;
    let top = root - p.fin_height;
    let h = 0.5 * p.wing_thickness;
    // Corners on the +y side and the -y side: LE root, TE root, TE top, LE top.
    let c = |y: f64| [[x0, y, root], [x1, y, root], [x1, y, top], [x0, y, top]];
    let (a, b) = (c(h), c(-h));
    let quad = |m: &mut Mesh, p: P3, q: P3, r: P3, t: P3| {
        m.triangles.push([p, q, r]);
        m.triangles.push([p, r, t]);
    };
    quad(&mut m, a[0], a[1], a[2], a[3]);
    quad(&mut m, b[3], b[2], b[1], b[0]);
    for i in 0..4 {
        let j = (i + 1) % 4;
        quad(&mut m, b[i], b[j], a[j], a[i]);
    }
    // Orient outward (the +y face's normal must point to +y).
    let t = m.triangles[0];
    let (u, v) = (
        [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]],
        [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]],
    );
    if u[2] * v[0] - u[0] * v[2] < 0.0 {
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
    }
    m
}

/// The hull's surface with the bow at attitude `att` and stroke `s` (m).
pub fn hull_mesh(p: &HullParams, att: Attitude, s: f64, nx: usize, nt: usize) -> Mesh {
    let a = p.bow_length();
    let mut bow = shell(p, 0.0, a, nx.max(4) / 2, nt.max(8));
    let rot = bow_rotation_body(att);
    let u = [-a, 0.0, 0.0];
    for t in &mut bow.triangles {
        for v in t.iter_mut() {
            let d = [v[0] - u[0], v[1] - u[1], v[2] - u[2]];
            let w: Vec<f64> = (0..3)
                .map(|i| rot[i][0] * d[0] + rot[i][1] * d[1] + rot[i][2] * d[2])
                .collect();
            *v = [u[0] + w[0] + s, u[1] + w[1], u[2] + w[2]];
        }
    }
    let mut m = shell(p, a, p.length, nx.max(4), nt.max(8));
    m.triangles.extend(bow.triangles);
    m.triangles.extend(wing(p, 1.0).triangles);
    m.triangles.extend(wing(p, -1.0).triangles);
    m.triangles.extend(fin(p).triangles);
    m
}

impl Mesh {
    /// ASCII STL text.
    pub fn to_stl(&self, name: &str) -> String {
        let mut s = String::with_capacity(self.triangles.len() * 250);
        let _ = writeln!(s, "solid {name}");
        for t in &self.triangles {
            let (a, b, c) = (t[0], t[1], t[2]);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-300);
            let _ = writeln!(
                s,
                "  facet normal {:e} {:e} {:e}",
                n[0] / l,
                n[1] / l,
                n[2] / l
            );
            let _ = writeln!(s, "    outer loop");
            for p in t {
                let _ = writeln!(s, "      vertex {:e} {:e} {:e}", p[0], p[1], p[2]);
            }
            let _ = writeln!(s, "    endloop\n  endfacet");
        }
        let _ = writeln!(s, "endsolid {name}");
        s
    }

    /// Enclosed volume by the divergence theorem (closed, outward-oriented
    /// shells), m^3.
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (t[0], t[1], t[2]);
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            })
            .sum::<f64>()
            / 6.0
    }
}
