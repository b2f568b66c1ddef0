//! The hull (the paper's Sect. 2 shape; its Table 1 is lost): a revolved bow,
//! a revolved fuselage (cylinder and tail) and flat wings. Body frame
//! forward-right-down (SNAME), origin at the nose tip of the undeflected bow,
//! x aft being negative... no: x forward, so body stations run from x = 0 at
//! the nose tip to x = -L at the tail; a station is given as its distance
//! `xi` from the nose (0..L), and x = -xi.
//!
//! Profiles (Myring's, as used for REMUS by Prestero 2001):
//!   bow (length a = ratio L): r = R (1 - ((xi - a) / a)^2)^(1/n),
//!   tail (length c, end half-angle theta), with t = xi - (L - c):
//!   r = R - (3R/c^2 - tan(theta)/c) t^2 + (2R/c^3 - tan(theta)/c^2) t^3.
//!
//! The movable bow is the part ahead of the universal joint U, which sits on
//! the axis at the bow's base (xi = a). The mechanism frame maps onto the
//! body frame as z0 -> x (forward), y0 -> -z (up, where the dynamics put
//! gravity's opposite), x0 -> -y (port); so beta > 0 turns the bow to port
//! (yaw left) and alpha > 0 pitches it down, and the stroke s moves it
//! forward.

use serde::{Deserialize, Serialize};

/// Why a hull was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HullError {
    /// A field is outside its allowed range.
    #[error("hull.{field} = {value} is not allowed: {allowed}")]
    Field {
        /// The key.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
}

/// Hull parameters, SI.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HullParams {
    /// Body length L, m (the paper's numbers imply 1.6 m).
    pub length: f64,
    /// Maximum diameter, m.
    pub diameter: f64,
    /// Bow-to-body ratio L_B / L, in (0, 1).
    pub bow_ratio: f64,
    /// Bow profile exponent n (2: ellipsoidal).
    pub nose_exponent: f64,
    /// Tail length, m.
    pub tail_length: f64,
    /// Tail end half-angle, rad.
    pub tail_angle: f64,
    /// Wing span tip to tip, m.
    pub wing_span: f64,
    /// Wing root chord, m.
    pub wing_root_chord: f64,
    /// Wing tip chord, m.
    pub wing_tip_chord: f64,
    /// Distance from the nose to the wing root's leading edge, m.
    pub wing_position: f64,
    /// Wing thickness, m.
    pub wing_thickness: f64,
    /// Height of the vertical tail fin above the hull's top, m (0: no fin).
    pub fin_height: f64,
    /// Chord of the vertical fin, m.
    pub fin_chord: f64,
    /// Distance from the nose to the fin's leading edge, m.
    pub fin_position: f64,
    /// Whether the bow floods (a shell open at U: the water inside moves
    /// with it, its weight and buoyancy cancel wherever the bow points) or
    /// is dry (sealed: its displaced volume, and so the centre of buoyancy,
    /// moves with the bow). The paper does not say; the default bow, a 2 mm
    /// shell open at U, floods.
    pub bow_flooded: bool,
}

impl HullParams {
    /// Validates the parameters.
    pub fn validated(self) -> Result<Self, HullError> {
        let pos = |field: &'static str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(HullError::Field {
                    field,
                    value: v,
                    allowed: "a finite number > 0",
                })
            }
        };
        pos("length_m", self.length)?;
        pos("diameter_m", self.diameter)?;
        pos("nose_exponent", self.nose_exponent)?;
        pos("tail_length_m", self.tail_length)?;
        pos("wing_span_m", self.wing_span)?;
        pos("wing_root_chord_m", self.wing_root_chord)?;
        pos("wing_tip_chord_m", self.wing_tip_chord)?;
        pos("wing_thickness_m", self.wing_thickness)?;
        if !(self.bow_ratio > 0.0 && self.bow_ratio < 1.0) {
            return Err(HullError::Field {
                field: "bow_ratio",
                value: self.bow_ratio,
                allowed: "a ratio in (0, 1)",
            });
        }
        if !(self.tail_angle >= 0.0 && self.tail_angle < 1.2) {
            return Err(HullError::Field {
                field: "tail_angle_deg",
                value: self.tail_angle.to_degrees(),
                allowed: "0 <= angle < 69 deg",
            });
        }
        if self.bow_ratio * self.length + self.tail_length > self.length {
            return Err(HullError::Field {
                field: "tail_length_m",
                value: self.tail_length,
                allowed: "bow length + tail length <= body length",
            });
        }
        if !(self.wing_position >= 0.0 && self.wing_position + self.wing_root_chord <= self.length)
        {
            return Err(HullError::Field {
                field: "wing_position_m",
                value: self.wing_position,
                allowed: "the wing root within the body length",
            });
        }
        if !(self.fin_height >= 0.0 && self.fin_height.is_finite()) {
            return Err(HullError::Field {
                field: "fin_height_m",
                value: self.fin_height,
                allowed: "a finite number >= 0 (0: no fin)",
            });
        }
        if self.fin_height > 0.0 {
            pos("fin_chord_m", self.fin_chord)?;
            if !(self.fin_position >= self.bow_length()
                && self.fin_position + self.fin_chord <= self.length)
            {
                return Err(HullError::Field {
                    field: "fin_position_m",
                    value: self.fin_position,
                    allowed: "the fin behind the bow and within the body length",
                });
            }
        }
        if self.wing_span <= self.diameter {
            return Err(HullError::Field {
                field: "wing_span_m",
                value: self.wing_span,
                allowed: "a span larger than the diameter",
            });
        }
        Ok(self)
    }

    /// The bow's displaced volume (apex to U), m^3, and its centroid's
    /// distance from U along the axis towards the apex, m.
    pub fn bow_volume(&self) -> (f64, f64) {
        let a = self.bow_length();
        let n = 4000;
        let area = |x: f64| std::f64::consts::PI * self.radius(x).powi(2);
        let v = crate::added_mass::integrate(area, 0.0, a, n);
        let m = crate::added_mass::integrate(|x| (a - x) * area(x), 0.0, a, n);
        (v, m / v.max(1e-300))
    }

    /// The bow's length L_B, m.
    pub fn bow_length(&self) -> f64 {
        self.bow_ratio * self.length
    }

    /// Hull radius at `xi` m from the nose (0 outside the body).
    pub fn radius(&self, xi: f64) -> f64 {
        let r = 0.5 * self.diameter;
        let a = self.bow_length();
        let c = self.tail_length;
        let l = self.length;
        if !(0.0..=l).contains(&xi) {
            0.0
        } else if xi < a {
            let u = (xi - a) / a;
            r * (1.0 - u * u).max(0.0).powf(1.0 / self.nose_exponent)
        } else if xi <= l - c {
            r
        } else {
            let t = xi - (l - c);
            let tt = self.tail_angle.tan();
            (r - (3.0 * r / (c * c) - tt / c) * t * t
                + (2.0 * r / (c * c * c) - tt / (c * c)) * t * t * t)
                .max(0.0)
        }
    }

    /// Semi-span-wise chord of the wing at lateral distance `y` from the axis
    /// (0 inside the body or beyond the tip), m.
    pub fn chord(&self, y: f64) -> f64 {
        let (r, b) = (0.5 * self.diameter, 0.5 * self.wing_span);
        let y = y.abs();
        if y < r || y > b {
            0.0
        } else {
            let f = (y - r) / (b - r);
            self.wing_root_chord + f * (self.wing_tip_chord - self.wing_root_chord)
        }
    }
}

impl Default for HullParams {
    /// An assumed hull for the paper's prototype (Table 1 is lost): 1.6 m long
    /// (the paper's 3.616 m = 2.26 BL), 0.2 m diameter (a fineness of 8, usual
    /// for hybrid gliders), an ellipsoidal bow of 1/8 of the length (0.2 m, the
    /// mechanism's assumed U-to-apex distance Ls), a 0.3 m Myring tail closing
    /// to a 10 deg half-angle, 1.0 m span trapezoidal wings (0.15 / 0.08 m
    /// chord, 10 mm thick) with their root leading edge 0.85 m from the nose
    /// (the quarter chord 0.14 m aft of the centre of buoyancy), and a
    /// vertical tail fin 0.2 m high with a 0.2 m chord from 1.3 m (a hybrid
    /// glider's usual rudder fin). Wing station and fin size are the
    /// smallest (in 0.05 m and 0.02 m steps) that make the straight run
    /// stable from 0.25 to 1.5 m/s: the potential (Munk) moments of a
    /// slender hull are destabilising in pitch and yaw, and with the wing at
    /// 0.7 m or a 0.18 m fin the linearised vehicle has an eigenvalue with a
    /// positive real part (test `straight_run_is_stable` in hugmb-vehicle).
    fn default() -> Self {
        HullParams {
            length: 1.6,
            diameter: 0.2,
            bow_ratio: 0.125,
            nose_exponent: 2.0,
            tail_length: 0.3,
            tail_angle: 10f64.to_radians(),
            wing_span: 1.0,
            wing_root_chord: 0.15,
            wing_tip_chord: 0.08,
            wing_position: 0.85,
            wing_thickness: 0.01,
            fin_height: 0.2,
            fin_chord: 0.2,
            fin_position: 1.3,
            bow_flooded: true,
        }
    }
}
