//! Stability of the straight, level run: the vehicle trimmed at a speed
//! (neutral buoyancy, bow and battery centred, the propeller's thrust found
//! by bisection), the equations of motion linearised by central
//! differences over the attitude (the quaternion's vector part) and nu, and
//! the eigenvalues of that 9 x 9 Jacobian. One eigenvalue is zero (the yaw
//! angle: the vehicle is indifferent to its heading); every other must have
//! a negative real part. This is the check that sized the default wing
//! station and fin (docs/VALIDATION.md): the potential (Munk) moments of a
//! slender hull are destabilising in pitch and yaw.

use crate::model::{Actuators, Vehicle, state};
use crate::params::VehicleError;
use nalgebra::DMatrix;
use serde::Serialize;

/// One eigenvalue of the linearised straight run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// Real part, 1/s (< 0: decays).
    pub re: f64,
    /// Imaginary part, rad/s (>= 0; oscillatory modes come in pairs).
    pub im: f64,
    /// Damping ratio -re / |lambda| (1 for a real mode).
    pub damping: f64,
    /// Period of an oscillatory mode, s (infinite for a real one).
    pub period_s: f64,
}

/// The straight run's linear stability at one speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StraightRun {
    /// Speed through the water, m/s.
    pub speed_m_s: f64,
    /// Propeller thrust that trims it, N.
    pub trim_thrust_n: f64,
    /// The modes (the heading's zero left out, one of each conjugate pair),
    /// least stable first.
    pub modes: Vec<Mode>,
    /// Largest real part, 1/s.
    pub max_real_part: f64,
    /// Every mode decays.
    pub stable: bool,
}

/// Linear stability of the straight run at `speed` (m/s).
pub fn straight_run(v: &Vehicle, speed: f64) -> Result<StraightRun, VehicleError> {
    if !(speed > 0.0 && speed <= 3.0) {
        return Err(VehicleError::Field {
            field: "speed_m_s",
            value: speed,
            allowed: "0 < speed <= 3 m/s",
        });
    }
    let x0 = state([0.0; 3], [0.0; 3], [speed, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let surge = |thrust: f64| -> Result<f64, VehicleError> {
        let fr = v.frozen(&Actuators {
            thrust,
            ..Actuators::default()
        })?;
        Ok(v.derivative(&fr, &x0)[7])
    };
    let (mut lo, mut hi) = (0.0, v.params.thrust_max);
    if surge(hi)? < 0.0 {
        return Err(VehicleError::Field {
            field: "speed_m_s",
            value: speed,
            allowed: "a speed the propeller's thrust_max_n can hold",
        });
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if surge(mid)? > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let thrust = 0.5 * (lo + hi);
    let fr = v.frozen(&Actuators {
        thrust,
        ..Actuators::default()
    })?;
    let idx = [4usize, 5, 6, 7, 8, 9, 10, 11, 12];
    let mut j = DMatrix::<f64>::zeros(9, 9);
    let h = 1e-6;
    for (c, &k) in idx.iter().enumerate() {
        let (mut xp, mut xm) = (x0, x0);
        xp[k] += h;
        xm[k] -= h;
        let (dp, dm) = (v.derivative(&fr, &xp), v.derivative(&fr, &xm));
        for (r, &kk) in idx.iter().enumerate() {
            j[(r, c)] = (dp[kk] - dm[kk]) / (2.0 * h);
        }
    }
    if !j.iter().all(|x| x.is_finite()) {
        return Err(VehicleError::Diverged { t_s: 0.0 });
    }
    let mut modes: Vec<Mode> = j
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.norm() > 1e-7 && z.im >= 0.0)
        .map(|z| {
            let n = z.norm();
            Mode {
                re: z.re,
                im: z.im,
                damping: -z.re / n,
                period_s: if z.im > 1e-9 {
                    2.0 * std::f64::consts::PI / z.im
                } else {
                    f64::INFINITY
                },
            }
        })
        .collect();
    modes.sort_by(|a, b| b.re.total_cmp(&a.re));
    let max_re = modes.first().map_or(f64::NEG_INFINITY, |m| m.re);
    Ok(StraightRun {
        speed_m_s: speed,
        trim_thrust_n: thrust,
        stable: max_re < 0.0,
        max_real_part: max_re,
        modes,
    })
}
