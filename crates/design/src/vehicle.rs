//! `[vehicle]` and `[vehicle.autopilot]`: the whole vehicle's masses,
//! actuators and autopilot gains (the paper gives none: hugmb-vehicle's
//! defaults, stated there and in docs/VALIDATION.md). Units are in the keys.

use hugmb_vehicle::manoeuvre::Autopilot;
use hugmb_vehicle::{Vehicle, VehicleError, VehicleParams};
use serde::{Deserialize, Serialize};

/// `[vehicle]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleSection {
    /// Centre of gravity below the centre of buoyancy, m.
    pub ballast_bg_m: f64,
    /// Movable (battery) mass, kg.
    pub movable_mass_kg: f64,
    /// Its travel either side of trim, m.
    pub movable_travel_m: f64,
    /// Its rate, m/s.
    pub movable_rate_m_s: f64,
    /// Buoyancy engine's range either side of neutral, L.
    pub buoyancy_max_l: f64,
    /// Its pumping rate, mL/s.
    pub buoyancy_rate_ml_s: f64,
    /// Largest thrust, N.
    pub thrust_max_n: f64,
    /// Propeller time constant, s.
    pub thrust_tau_s: f64,
    /// The bow's mass, kg.
    pub bow_mass_kg: f64,
    /// The bow's centre of mass ahead of U, m.
    pub bow_com_m: f64,
    /// The bow's attitude rate, deg/s.
    pub bow_rate_deg_s: f64,
    /// The bow's stroke rate, mm/s.
    pub stroke_rate_mm_s: f64,
    /// Gravity, m/s^2.
    pub gravity_m_s2: f64,
    /// Autopilot gains.
    pub autopilot: AutopilotSection,
}

/// `[vehicle.autopilot]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AutopilotSection {
    /// Thrust per m/s of speed error, N s/m.
    pub speed_kp: f64,
    /// Thrust per m of integrated speed error, N/m.
    pub speed_ki: f64,
    /// Pitch command per m of depth error, deg/m.
    pub depth_kp_deg_m: f64,
    /// Integral gain, deg/(m s).
    pub depth_ki_deg_m_s: f64,
    /// Pitch command per m/s of depth rate, deg s/m.
    pub depth_kd_deg_s_m: f64,
    /// Largest pitch command, deg.
    pub max_pitch_deg: f64,
    /// Bow alpha per unit pitch error.
    pub pitch_kp: f64,
    /// Bow alpha per unit pitch rate, s.
    pub pitch_kd_s: f64,
    /// Largest bow alpha asked for, deg.
    pub max_bow_alpha_deg: f64,
    /// Bandwidth of the depth observer, rad/s.
    pub observer_bandwidth_rad_s: f64,
}

impl Default for VehicleSection {
    fn default() -> Self {
        let p = VehicleParams::default();
        VehicleSection {
            ballast_bg_m: p.ballast_bg,
            movable_mass_kg: p.movable_mass,
            movable_travel_m: p.movable_travel,
            movable_rate_m_s: p.movable_rate,
            buoyancy_max_l: p.buoyancy_max * 1e3,
            buoyancy_rate_ml_s: p.buoyancy_rate * 1e6,
            thrust_max_n: p.thrust_max,
            thrust_tau_s: p.thrust_tau,
            bow_mass_kg: p.bow_mass,
            bow_com_m: p.bow_com,
            bow_rate_deg_s: p.bow_rate.to_degrees(),
            stroke_rate_mm_s: p.stroke_rate * 1e3,
            gravity_m_s2: p.gravity,
            autopilot: AutopilotSection::default(),
        }
    }
}

impl Default for AutopilotSection {
    fn default() -> Self {
        let a = Autopilot::default();
        AutopilotSection {
            speed_kp: a.speed_kp,
            speed_ki: a.speed_ki,
            depth_kp_deg_m: a.depth_kp.to_degrees(),
            depth_ki_deg_m_s: a.depth_ki.to_degrees(),
            depth_kd_deg_s_m: a.depth_kd.to_degrees(),
            max_pitch_deg: a.max_pitch.to_degrees(),
            pitch_kp: a.pitch_kp,
            pitch_kd_s: a.pitch_kd,
            max_bow_alpha_deg: a.max_bow_alpha.to_degrees(),
            observer_bandwidth_rad_s: a.observer_bandwidth,
        }
    }
}

impl VehicleSection {
    /// The parameters in SI (validated).
    pub fn params(&self) -> Result<VehicleParams, VehicleError> {
        VehicleParams {
            ballast_bg: self.ballast_bg_m,
            movable_mass: self.movable_mass_kg,
            movable_travel: self.movable_travel_m,
            movable_rate: self.movable_rate_m_s,
            buoyancy_max: self.buoyancy_max_l * 1e-3,
            buoyancy_rate: self.buoyancy_rate_ml_s * 1e-6,
            thrust_max: self.thrust_max_n,
            thrust_tau: self.thrust_tau_s,
            bow_mass: self.bow_mass_kg,
            bow_com: self.bow_com_m,
            bow_rate: self.bow_rate_deg_s.to_radians(),
            stroke_rate: self.stroke_rate_mm_s * 1e-3,
            gravity: self.gravity_m_s2,
        }
        .validated()
    }
}

impl AutopilotSection {
    /// The gains in SI (validated: finite, the limits > 0).
    pub fn autopilot(&self) -> Result<Autopilot, VehicleError> {
        let a = self;
        for (field, v) in [
            ("autopilot.speed_kp", a.speed_kp),
            ("autopilot.speed_ki", a.speed_ki),
            ("autopilot.depth_kp_deg_m", a.depth_kp_deg_m),
            ("autopilot.depth_ki_deg_m_s", a.depth_ki_deg_m_s),
            ("autopilot.depth_kd_deg_s_m", a.depth_kd_deg_s_m),
            ("autopilot.pitch_kp", a.pitch_kp),
            ("autopilot.pitch_kd_s", a.pitch_kd_s),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(VehicleError::Field {
                    field,
                    value: v,
                    allowed: "a finite gain >= 0",
                });
            }
        }
        for (field, v) in [
            ("autopilot.max_pitch_deg", a.max_pitch_deg),
            ("autopilot.max_bow_alpha_deg", a.max_bow_alpha_deg),
        ] {
            if !(v > 0.0 && v < 90.0) {
                return Err(VehicleError::Field {
                    field,
                    value: v,
                    allowed: "0 < limit < 90 deg",
                });
            }
        }
        if !(a.observer_bandwidth_rad_s > 0.0 && a.observer_bandwidth_rad_s <= 10.0) {
            return Err(VehicleError::Field {
                field: "autopilot.observer_bandwidth_rad_s",
                value: a.observer_bandwidth_rad_s,
                allowed: "0 < bandwidth <= 10 rad/s",
            });
        }
        Ok(Autopilot {
            speed_kp: a.speed_kp,
            speed_ki: a.speed_ki,
            depth_kp: a.depth_kp_deg_m.to_radians(),
            depth_ki: a.depth_ki_deg_m_s.to_radians(),
            depth_kd: a.depth_kd_deg_s_m.to_radians(),
            max_pitch: a.max_pitch_deg.to_radians(),
            pitch_kp: a.pitch_kp,
            pitch_kd: a.pitch_kd_s,
            max_bow_alpha: a.max_bow_alpha_deg.to_radians(),
            observer_bandwidth: a.observer_bandwidth_rad_s,
        })
    }
}

/// The vehicle of a design: its hull, water and `[vehicle]` (validated).
pub fn vehicle(
    hull: &crate::file::HullSection,
    section: &VehicleSection,
) -> Result<Vehicle, VehicleError> {
    let p = hull.params()?;
    Vehicle::new(p, hull.water_density_kg_m3, section.params()?)
}
