//! A hydrodynamic force model of the hull with its movable bow that needs no
//! CFD: every coefficient is computed from the hull's geometry by the
//! classical estimates of slender-body and wing theory (the paper's Sect. 2
//! used Fluent; issue 5 names a published glider coefficient set as an
//! alternative, which could not be verified here, so this default is
//! derived instead and says so).
//!
//! Body axes forward-right-down, loads about the reference point `x_ref` on
//! the axis. Every element computes its load from the flow at its own point
//! (v + omega x r), so body rates damp through the same terms that resist
//! incidence (quasi-steady), and every quasi-steady load either opposes its
//! point's velocity or is normal to it (the loads never feed energy in).
//! * skin friction: ITTC-57 C_f = 0.075 / (log10 Re - 2)^2 on the wetted area,
//!   with Hoerner's form factor 1 + 1.5 (d/L)^1.5 + 7 (d/L)^3, plus the
//!   wings' and the fin's profile drag 2 C_f (1 + 2 t/c), along -velocity
//!   at the centre of the wetted area;
//! * wing lift: each wing panel at its area centroid (quarter chord), with
//!   the lift slope of the whole wing's aspect ratio A by Helmbold,
//!   C_La = 2 pi A / (2 + sqrt(A^2 + 4)), capped at +-12 deg of incidence
//!   (stall), plus induced drag C_L^2 / (pi A); past stall a flat plate
//!   (normal force C_D90 sin i, blended in between 12 and 24 deg);
//! * the vertical tail fin: the same, with the effective aspect ratio 2h/c
//!   (the hull acts as a reflection plane);
//! * hull cross-flow drag (Allen-Perkins, C_dc = 1.2) in strips over the
//!   planform, each strip with its own cross-flow v + x r, w - x q;
//! * the potential (Munk) loads are those of the added mass: -C_A(nu) nu
//!   (Kirchhoff), in steady flow the destabilising moments
//!   M = (A33 - A11) u w and N = -(A22 - A11) u v. [`SlenderBodyModel::loads`]
//!   includes them (the steady tables of Fig 5); [`SlenderBodyModel::quasi_steady`]
//!   leaves them out, for a 6-DOF model that carries C_A itself;
//! * the bow: deflected by (alpha, beta) its axis makes an incidence with the
//!   flow; slender-body theory gives the potential normal force
//!   rho V^2 A_base sin(d) cos(d) at the centroid of dA/dx over the bow, plus
//!   the cross-flow drag of the bow's planform. The potential part is a
//!   lift normal to the flow with the slender-body induced drag L d / 2.
//!   The vehicle adds only what the deflection changes (the bow at its pose
//!   less the bow at home, [`SlenderBodyModel::bow_increment`]): the hull's
//!   strips and Munk couple already hold the straight nose. These are the bow's terms:
//!   yaw from beta, pitch from alpha, adding linearly at small angles, as the
//!   paper's Fig 5 finds.
//!
//! Departure from session 1's model: the Munk moments had the stabilising
//! sign there (-(A33 - A11) u w); the potential moment of a streamlined body
//! turns it further into the flow (Fossen 2011, Sect. 6.3.1; Newman 1977,
//! Sect. 4.15), so the sign is now the destabilising one.

use crate::added_mass::{added_mass, integrate};
use crate::hull::HullParams;
use crate::mesh::bow_rotation_body;
use hugmb_mechanism::Attitude;
use nalgebra::Matrix6;

/// Forces and moments on the hull, body axes, N and N m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads6 {
    /// X, Y, Z, N.
    pub force: [f64; 3],
    /// K, M, N about the reference point, N m.
    pub moment: [f64; 3],
}

impl Loads6 {
    /// Adds the force `f` acting at point `r` (relative to the reference).
    pub fn add_at(&mut self, r: [f64; 3], f: [f64; 3]) {
        let m = cross(r, f);
        for k in 0..3 {
            self.force[k] += f[k];
            self.moment[k] += m[k];
        }
    }

    /// The loads as a 6-vector (X, Y, Z, K, M, N).
    pub fn to_array(&self) -> [f64; 6] {
        let (f, m) = (self.force, self.moment);
        [f[0], f[1], f[2], m[0], m[1], m[2]]
    }
}

/// The flow the hull sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flow {
    /// Relative velocity (u, v, w) of the reference point, m/s.
    pub velocity: [f64; 3],
    /// Body rates (p, q, r), rad/s.
    pub rates: [f64; 3],
}

impl Flow {
    /// Steady flow at speed V with angle of attack a and sideslip b (rad).
    pub fn steady(speed: f64, aoa: f64, sideslip: f64) -> Self {
        Flow {
            velocity: [
                speed * aoa.cos() * sideslip.cos(),
                speed * sideslip.sin(),
                speed * aoa.sin() * sideslip.cos(),
            ],
            rates: [0.0; 3],
        }
    }

    /// Velocity of the point `r` (relative to the reference) of the body.
    pub fn at(&self, r: [f64; 3]) -> [f64; 3] {
        let w = cross(self.rates, r);
        [
            self.velocity[0] + w[0],
            self.velocity[1] + w[1],
            self.velocity[2] + w[2],
        ]
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// The bow's pose, with its rotation evaluated once (a vehicle model holds
/// it over a time step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BowPose {
    /// The attitude.
    pub attitude: Attitude,
    /// The stroke s, m.
    pub s: f64,
    rot: [[f64; 3]; 3],
}

impl BowPose {
    /// The bow at attitude `att` and stroke `s` (m).
    pub fn new(att: Attitude, s: f64) -> Self {
        BowPose {
            attitude: att,
            s,
            rot: bow_rotation_body(att),
        }
    }

    /// The bow's rotation in body components.
    pub fn rotation(&self) -> [[f64; 3]; 3] {
        self.rot
    }
}

/// Number of cross-flow strips along the hull.
const STRIPS: usize = 16;
/// Stall cap on a lifting surface's incidence, rad (12 deg).
const STALL: f64 = 0.2094;
/// Allen-Perkins cross-flow drag coefficient of a circular section.
const CDC: f64 = 1.2;
/// Normal-force coefficient of a flat plate of aspect ratio 5-10 broadside
/// to the flow (Hoerner 1965, Fluid-Dynamic Drag, Ch. 3: 1.17 for a square
/// plate, rising slowly with the aspect ratio).
const CD90: f64 = 1.2;
/// The rotation of the bow at home.
const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A lifting surface: area, lift slope, aspect ratio and point of action.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Surface {
    area: f64,
    cla: f64,
    ar: f64,
    at: [f64; 3],
}

/// The model: the hull's geometry and what is derived from it once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlenderBodyModel {
    /// The hull.
    pub hull: HullParams,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Kinematic viscosity, m^2/s.
    pub nu: f64,
    /// Reference point on the axis (body x), m.
    pub x_ref: f64,
    added: Matrix6<f64>,
    wetted: f64,
    friction_area: f64,
    drag_at: [f64; 3],
    wing_area: f64,
    wing_cla: f64,
    wings: [Surface; 2],
    fin: Option<Surface>,
    strip_x: [f64; STRIPS],
    strip_area: [f64; STRIPS],
    bow_base_area: f64,
    bow_cp: f64,
    bow_planform: f64,
    bow_planform_x: f64,
}

fn helmbold(ar: f64) -> f64 {
    2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt())
}

impl SlenderBodyModel {
    /// Derives the model's coefficients from a (validated) hull.
    pub fn new(hull: HullParams, rho: f64, x_ref: f64) -> Self {
        let p = hull;
        let n = 2000;
        let added = added_mass(&p, rho, x_ref).unwrap_or_else(|_| Matrix6::zeros());
        let l = p.length;
        let a = p.bow_length();
        // Wetted area of the body of revolution (slope term included).
        let h = 1e-5;
        let wetted = integrate(
            |x| {
                2.0 * std::f64::consts::PI
                    * p.radius(x)
                    * (1.0 + ((p.radius(x + h) - p.radius((x - h).max(0.0))) / (2.0 * h)).powi(2))
                        .sqrt()
            },
            0.0,
            l,
            n,
        );
        // Centre of the wetted area (of the body of revolution).
        let slope = |x: f64| {
            (1.0 + ((p.radius(x + h) - p.radius((x - h).max(0.0))) / (2.0 * h)).powi(2)).sqrt()
        };
        let wetted_x = -integrate(
            |x| 2.0 * std::f64::consts::PI * p.radius(x) * slope(x) * x,
            0.0,
            l,
            n,
        ) / wetted.max(1e-12);
        let (r, b) = (0.5 * p.diameter, 0.5 * p.wing_span);
        let wing_area = 2.0 * integrate(|y| p.chord(y), r, b, 400);
        let ar = (2.0 * (b - r)).powi(2) / wing_area;
        let wing_cla = helmbold(ar);
        // Each panel at its area centroid, on the quarter-chord line.
        let y_c = integrate(|y| p.chord(y) * y, r, b, 400) / (0.5 * wing_area);
        let wing_x = -p.wing_position - 0.25 * p.wing_root_chord - x_ref;
        let panel = |side: f64| Surface {
            area: 0.5 * wing_area,
            cla: wing_cla,
            ar,
            at: [wing_x, side * y_c, 0.0],
        };
        let fin = (p.fin_height > 0.0).then(|| {
            let xi = p.fin_position + 0.25 * p.fin_chord;
            let far = 2.0 * p.fin_height / p.fin_chord;
            Surface {
                area: p.fin_height * p.fin_chord,
                cla: helmbold(far),
                ar: far,
                at: [
                    -xi - x_ref,
                    0.0,
                    -(p.radius(p.fin_position + 0.5 * p.fin_chord) + 0.5 * p.fin_height),
                ],
            }
        });
        let dx = l / STRIPS as f64;
        let mut strip_x = [0.0; STRIPS];
        let mut strip_area = [0.0; STRIPS];
        for k in 0..STRIPS {
            let (x0, x1) = (k as f64 * dx, (k + 1) as f64 * dx);
            strip_area[k] = integrate(|x| 2.0 * p.radius(x), x0, x1, 40);
            strip_x[k] = -integrate(|x| 2.0 * p.radius(x) * x, x0, x1, 40)
                / strip_area[k].max(1e-15)
                - x_ref;
        }
        let base = std::f64::consts::PI * p.radius(a).powi(2);
        // Centre of the potential normal force on the bow: centroid of dA/dx.
        let da = |x: f64| {
            let (r1, r0) = (p.radius((x + h).min(a)), p.radius((x - h).max(0.0)));
            std::f64::consts::PI * (r1 * r1 - r0 * r0) / (2.0 * h)
        };
        let bow_cp = -integrate(|x| da(x) * x, 0.0, a, n) / integrate(da, 0.0, a, n).max(1e-12);
        let bow_planform = integrate(|x| 2.0 * p.radius(x), 0.0, a, n);
        let bow_planform_x =
            -integrate(|x| 2.0 * p.radius(x) * x, 0.0, a, n) / bow_planform.max(1e-12);
        let fr = p.diameter / p.length;
        let form = 1.0 + 1.5 * fr.powf(1.5) + 7.0 * fr.powi(3);
        let fin_area = if p.fin_height > 0.0 {
            2.0 * (1.0 + 2.0 * p.wing_thickness / p.fin_chord) * p.fin_height * p.fin_chord
        } else {
            0.0
        };
        let friction_area = form * wetted
            + 2.0 * (1.0 + 2.0 * p.wing_thickness / p.wing_root_chord) * wing_area
            + fin_area;
        SlenderBodyModel {
            hull: p,
            rho,
            nu: 1.19e-6,
            x_ref,
            added,
            wetted,
            friction_area,
            drag_at: [wetted_x - x_ref, 0.0, 0.0],
            wing_area,
            wing_cla,
            wings: [panel(1.0), panel(-1.0)],
            fin,
            strip_x,
            strip_area,
            bow_base_area: base,
            bow_cp,
            bow_planform,
            bow_planform_x,
        }
    }

    /// The wing's lift-curve slope (Helmbold), 1/rad.
    pub fn wing_lift_slope(&self) -> f64 {
        self.wing_cla
    }

    /// The added-mass matrix about the reference point (strip theory).
    pub fn added_mass(&self) -> Matrix6<f64> {
        self.added
    }

    /// Zero-incidence drag area (drag coefficient times its area), m^2, at
    /// speed V.
    pub fn drag_area(&self, speed: f64) -> f64 {
        let re = (speed.abs().max(1e-3) * self.hull.length / self.nu).max(1e3);
        // ITTC-57 on the wetted area with the form factor, plus the wings'
        // and the fin's profile drag 2 C_f (1 + 2 t/c) (folded into
        // `friction_area` once).
        let cf = 0.075 / (re.log10() - 2.0).powi(2);
        cf * self.friction_area
    }

    /// The hull's wetted area (body of revolution), m^2.
    pub fn wetted_area(&self) -> f64 {
        self.wetted
    }

    /// The bow's loads alone (about the reference point), for flow `f` and a
    /// bow at attitude `bow` and stroke `s`.
    pub fn bow_loads(&self, f: &Flow, bow: Attitude, s: f64) -> Loads6 {
        self.bow_loads_at(f, &BowPose::new(bow, s))
    }

    fn bow_loads_at(&self, f: &Flow, bow: &BowPose) -> Loads6 {
        self.bow_element(f, &bow.rot, bow.s)
    }

    /// What the bow's deflection adds to the straight hull's loads: the
    /// bow's loads at its pose less those at home (alpha = beta = s = 0).
    /// The straight hull's cross-flow strips and its added-mass (Munk)
    /// couple already run over the whole length, nose included, so only the
    /// deflection may add a load (issue 9: counting the home bow's
    /// slender-body force on top of them put a net lift on the straight nose
    /// that no theory gives, and about 40 % more destabilising yaw moment).
    pub fn bow_increment(&self, f: &Flow, bow: &BowPose) -> Loads6 {
        if bow.attitude == Attitude::ZERO && bow.s == 0.0 {
            return Loads6::default();
        }
        let mut out = self.bow_element(f, &bow.rot, bow.s);
        let home = self.bow_element(f, &IDENTITY, 0.0);
        for k in 0..3 {
            out.force[k] -= home.force[k];
            out.moment[k] -= home.moment[k];
        }
        out
    }

    /// The isolated bow's loads for a bow rotated by `rot` (body
    /// components) about U and moved by `s` along the axis.
    fn bow_element(&self, f: &Flow, rot: &[[f64; 3]; 3], s: f64) -> Loads6 {
        let axis = [rot[0][0], rot[1][0], rot[2][0]];
        // Points of action, rotated with the bow about U and moved by s.
        let u = -self.hull.bow_length();
        let at = |x: f64| {
            let d = x - u;
            [
                u + rot[0][0] * d + s - self.x_ref,
                rot[1][0] * d,
                rot[2][0] * d,
            ]
        };
        let (p1, p2) = (at(self.bow_cp), at(self.bow_planform_x));
        let v = f.at(p2);
        let speed = norm(v);
        if speed == 0.0 {
            return Loads6::default();
        }
        let e = [v[0] / speed, v[1] / speed, v[2] / speed];
        // The bow's incidence vector is the flow's component normal to its axis.
        let ua = e[0] * axis[0] + e[1] * axis[1] + e[2] * axis[2];
        let normal = [
            e[0] - ua * axis[0],
            e[1] - ua * axis[1],
            e[2] - ua * axis[2],
        ];
        let sin_d = norm(normal);
        let q = 0.5 * self.rho * speed * speed;
        let mut out = Loads6::default();
        // Potential (slender-body) force: the lift 2 q A_base sin d cos d
        // normal to the flow, with the slender-body induced drag L d / 2
        // along it (Jones 1946; Katz & Plotkin 2001, Sect. 8.1.2). The
        // normal force taken normal to the bow's axis instead (session 2)
        // has a drag component L tan d, twice the theory's.
        let n_pot = 2.0 * q * self.bow_base_area * ua;
        let along = normal[0] * e[0] + normal[1] * e[1] + normal[2] * e[2];
        let perp = [
            normal[0] - along * e[0],
            normal[1] - along * e[1],
            normal[2] - along * e[2],
        ];
        let lift = n_pot * norm(perp);
        let di = 0.5 * lift.abs() * sin_d.min(1.0).asin();
        out.add_at(
            p1,
            [
                -n_pot * perp[0] - di * e[0],
                -n_pot * perp[1] - di * e[1],
                -n_pot * perp[2] - di * e[2],
            ],
        );
        // Viscous cross-flow (Allen and Perkins): normal to the axis.
        let n_cf = q * CDC * self.bow_planform * sin_d;
        out.add_at(
            p2,
            [-n_cf * normal[0], -n_cf * normal[1], -n_cf * normal[2]],
        );
        out
    }

    /// The bow's moment about U (mechanism frame components about x0 and
    /// y0), N m: what the mechanism must hold (the paper's Mx, My).
    pub fn bow_moment_about_u(&self, f: &Flow, bow: Attitude, s: f64) -> [f64; 2] {
        let mut m = *self;
        m.x_ref = -self.hull.bow_length() + s;
        let l = m.bow_loads(f, bow, s);
        // Body -> mechanism: x0 = -y_b, y0 = -z_b.
        [-l.moment[1], -l.moment[2]]
    }

    /// A lifting surface's loads; `vertical`: a fin (lift along y).
    ///
    /// Attached flow up to the stall angle (12 deg): the lift slope, the
    /// lift normal to the in-plane velocity and the induced drag. Past
    /// stall the surface becomes a flat plate: its force is normal to the
    /// plate, C_N = C_D90 sin(i) (lift C_D90 sin i cos i, drag C_D90
    /// sin^2 i; Hoerner 1965), blended linearly with the capped attached
    /// lift between 12 and 24 deg. Session 2 kept the capped lift normal
    /// to the velocity at any incidence, so a wing moving broadside (a
    /// vehicle released at rest, rolling or sinking) was pushed forward
    /// (issue 9).
    fn surface(&self, f: &Flow, s: &Surface, vertical: bool, out: &mut Loads6) {
        let v = f.at(s.at);
        let speed = norm(v);
        if speed == 0.0 {
            return;
        }
        // In-plane component (x-z for a wing, x-y for the fin).
        let k = if vertical { 1 } else { 2 };
        let vp = (v[0] * v[0] + v[k] * v[k]).sqrt();
        if vp == 0.0 {
            return;
        }
        let inc = v[k].atan2(v[0]);
        let w = ((inc.abs() - STALL) / STALL).clamp(0.0, 1.0);
        let attached = s.cla * inc.clamp(-STALL, STALL);
        let (si, ci) = inc.sin_cos();
        let cl = (1.0 - w) * attached + w * CD90 * si * ci;
        let cd =
            (1.0 - w) * attached * attached / (std::f64::consts::PI * s.ar) + w * CD90 * si * si;
        let q = 0.5 * self.rho;
        let lift = q * vp * vp * s.area * cl;
        // Lift normal to the in-plane velocity, against the incidence.
        let mut force = [0.0; 3];
        force[0] = lift * v[k] / vp;
        force[k] = -lift * v[0] / vp;
        // Drag along -velocity.
        let d = q * speed * s.area * cd;
        for j in 0..3 {
            force[j] -= d * v[j];
        }
        out.add_at(s.at, force);
    }

    /// The viscous and lifting loads (everything but the potential,
    /// added-mass loads): drag, wings, fin, hull cross-flow, the bow.
    pub fn quasi_steady(&self, f: &Flow, bow: &BowPose) -> Loads6 {
        let mut out = self.bow_increment(f, bow);
        let vel = f.velocity;
        let speed = norm(vel);
        if speed == 0.0 && norm(f.rates) == 0.0 {
            return out;
        }
        // Friction drag along -velocity at the centre of the wetted area
        // (a fixed point of the hull, so the loads do not depend on the
        // reference point chosen), with that point's own velocity.
        let vd = f.at(self.drag_at);
        let sd = norm(vd);
        let d = 0.5 * self.rho * sd * self.drag_area(sd);
        out.add_at(self.drag_at, [-d * vd[0], -d * vd[1], -d * vd[2]]);
        for w in &self.wings {
            self.surface(f, w, false, &mut out);
        }
        if let Some(fin) = &self.fin {
            self.surface(f, fin, true, &mut out);
        }
        // Hull cross-flow, strip by strip.
        let [_, qr, rr] = f.rates;
        let k = 0.5 * self.rho * CDC;
        for j in 0..STRIPS {
            let x = self.strip_x[j];
            let (vy, vz) = (vel[1] + rr * x, vel[2] - qr * x);
            let c = k * self.strip_area[j] * (vy * vy + vz * vz).sqrt();
            let (fy, fz) = (-c * vy, -c * vz);
            out.force[1] += fy;
            out.force[2] += fz;
            out.moment[1] -= x * fz;
            out.moment[2] += x * fy;
        }
        out
    }

    /// The potential loads of the added mass, -C_A(nu) nu (Kirchhoff: with
    /// (a, b) = A nu, force -omega x a, moment -(omega x b + v x a)).
    pub fn potential(&self, f: &Flow) -> Loads6 {
        let nu = nalgebra::Vector6::new(
            f.velocity[0],
            f.velocity[1],
            f.velocity[2],
            f.rates[0],
            f.rates[1],
            f.rates[2],
        );
        let m = self.added * nu;
        let (a, b) = ([m[0], m[1], m[2]], [m[3], m[4], m[5]]);
        let (wa, wb, va) = (cross(f.rates, a), cross(f.rates, b), cross(f.velocity, a));
        Loads6 {
            force: [-wa[0], -wa[1], -wa[2]],
            moment: [-(wb[0] + va[0]), -(wb[1] + va[1]), -(wb[2] + va[2])],
        }
    }

    /// All hydrodynamic loads in steady flow (hull, wings, fin, bow, and
    /// the potential moments), for flow `f` and bow pose (the Fig 5 tables).
    pub fn loads(&self, f: &Flow, bow: Attitude, s: f64) -> Loads6 {
        let mut out = self.quasi_steady(f, &BowPose::new(bow, s));
        let p = self.potential(f);
        for k in 0..3 {
            out.force[k] += p.force[k];
            out.moment[k] += p.moment[k];
        }
        out
    }
}
