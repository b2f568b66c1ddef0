//! The steady glide of the same model, found without simulating: in the
//! vertical plane (bow beta = 0, no roll) a steady wings-level glide has
//! nu = (V cos a, 0, V sin a, 0, 0, 0) at pitch theta with u' = w' = q' = 0.
//! With the equations of motion of [`crate::model`] these are three
//! algebraic equations in (V, a, theta), solved here by damped Newton with a
//! finite-difference Jacobian (Leonard and Graver 2001 write the same
//! balance in closed form for their quadratic drag and linear lift; this
//! model's loads are not that simple, so the root is found numerically).
//! The glide path angle is theta - a.

use crate::model::{Actuators, StateVec, Vehicle, state};
use crate::params::VehicleError;
use serde::Serialize;

/// A steady wings-level glide.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SteadyGlide {
    /// Speed through the water, m/s.
    pub speed_m_s: f64,
    /// Angle of attack, deg.
    pub aoa_deg: f64,
    /// Pitch angle, deg.
    pub pitch_deg: f64,
    /// Glide path angle (pitch - AOA), deg (< 0: descending).
    pub glide_angle_deg: f64,
    /// Vertical speed, m/s (> 0: descending).
    pub sink_rate_m_s: f64,
    /// Largest residual acceleration at the root (m/s^2, rad/s^2).
    pub residual: f64,
}

fn glide_state(z: [f64; 3]) -> StateVec {
    let [v, a, th] = z;
    state(
        [0.0; 3],
        [0.0, th, 0.0],
        [v * a.cos(), 0.0, v * a.sin(), 0.0, 0.0, 0.0],
    )
}

fn residual(v: &Vehicle, fr: &crate::model::Frozen, z: [f64; 3]) -> [f64; 3] {
    let d = v.derivative(fr, &glide_state(z));
    [d[7], d[9], d[11]]
}

fn solve3(j: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let m = nalgebra::Matrix3::from_fn(|i, k| j[i][k]);
    let x = m.lu().solve(&nalgebra::Vector3::new(r[0], r[1], r[2]))?;
    Some([x[0], x[1], x[2]])
}

/// The steady glide for the actuators' settings (thrust included), from
/// a spread of starting guesses.
pub fn steady_glide(v: &Vehicle, act: &Actuators) -> Result<SteadyGlide, VehicleError> {
    let heavy = v.mass - v.rho * (v.volume + act.buoyancy);
    let sign = if heavy >= 0.0 { -1.0 } else { 1.0 };
    let mut guesses = Vec::new();
    for th0 in [25.0f64, 15.0, 40.0, 55.0, 70.0, 85.0, 5.0] {
        for a0 in [2.0f64, -2.0, 8.0, -8.0] {
            guesses.push([0.4, a0.to_radians(), sign * th0.to_radians()]);
        }
    }
    solve(v, act, &guesses)
}

/// The steady glide nearest a known one (continuation along a sweep).
pub fn steady_glide_near(
    v: &Vehicle,
    act: &Actuators,
    near: &SteadyGlide,
) -> Result<SteadyGlide, VehicleError> {
    let z = [
        near.speed_m_s,
        near.aoa_deg.to_radians(),
        near.pitch_deg.to_radians(),
    ];
    solve(v, act, &[z]).or_else(|_| steady_glide(v, act))
}

fn solve(v: &Vehicle, act: &Actuators, guesses: &[[f64; 3]]) -> Result<SteadyGlide, VehicleError> {
    let fr = v.frozen(act)?;
    let norm = |r: [f64; 3]| r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut best: Option<([f64; 3], f64)> = None;
    for g in guesses {
        {
            let mut z = *g;
            let mut r = residual(v, &fr, z);
            for _ in 0..60 {
                if norm(r) < 1e-11 {
                    break;
                }
                let mut j = [[0.0; 3]; 3];
                for k in 0..3 {
                    let h = 1e-7 * (1.0 + z[k].abs());
                    let (mut zp, mut zm) = (z, z);
                    zp[k] += h;
                    zm[k] -= h;
                    let (rp, rm) = (residual(v, &fr, zp), residual(v, &fr, zm));
                    for i in 0..3 {
                        j[i][k] = (rp[i] - rm[i]) / (2.0 * h);
                    }
                }
                let Some(dz) = solve3(j, r) else { break };
                let mut t = 1.0;
                let mut improved = false;
                for _ in 0..20 {
                    let zn = [z[0] - t * dz[0], z[1] - t * dz[1], z[2] - t * dz[2]];
                    if zn[0] > 0.01 && zn[2].abs() < 1.55 {
                        let rn = residual(v, &fr, zn);
                        if norm(rn) < norm(r) {
                            z = zn;
                            r = rn;
                            improved = true;
                            break;
                        }
                    }
                    t *= 0.5;
                }
                if !improved {
                    break;
                }
            }
            let res = norm(r);
            let physical = z[1].abs() < 30f64.to_radians() && z[0] > 0.01;
            if physical && res < 1e-8 && best.is_none_or(|(_, b)| res < b) {
                best = Some((z, res));
            }
        }
        if best.is_some() {
            break;
        }
    }
    let (z, res) = best.ok_or(VehicleError::NoEquilibrium(
        "Newton found no wings-level glide with |AOA| < 30 deg for these settings",
    ))?;
    let gamma = z[2] - z[1];
    Ok(SteadyGlide {
        speed_m_s: z[0],
        aoa_deg: z[1].to_degrees(),
        pitch_deg: z[2].to_degrees(),
        glide_angle_deg: gamma.to_degrees(),
        sink_rate_m_s: -z[0] * gamma.sin(),
        residual: res,
    })
}
