//! The manoeuvres of the paper's Sects. 2.3 and 5, and their metrics:
//! a steady turn at a fixed bow beta (turning radius, beside Fig 11-12),
//! the sawtooth glide with and without the bow's pitch (the steepest pitch,
//! beside 43.8 and 61.3 deg), a spiral with alpha and beta together, and
//! depth hold with bow-pitch compensation and the propeller (beside "within
//! 0.1 m over 1200 s").
//!
//! The autopilot: a PI speed loop on the propeller (with the straight-run
//! drag as feed-forward), and for depth an outer PID from depth error to a
//! pitch command and an inner PD from pitch error to the bow's alpha
//! (alpha > 0 pitches the bow, and so the vehicle, down).

use crate::envelope::{BowCommand, BowEnvelope};
use crate::model::{Actuators, StateVec, Vehicle, euler, state};
use crate::params::VehicleError;
use crate::sim::{Sample, Sim};
use crate::steady::{SteadyGlide, steady_glide};
use hugmb_numerics::Rng;
use serde::{Deserialize, Serialize};

/// Autopilot gains (SI, rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Autopilot {
    /// Speed loop: thrust per m/s of speed error, N s/m.
    pub speed_kp: f64,
    /// Speed loop: thrust per m of integrated speed error, N/m.
    pub speed_ki: f64,
    /// Depth loop: pitch command per m of depth error, rad/m.
    pub depth_kp: f64,
    /// Depth loop: integral gain, rad/(m s).
    pub depth_ki: f64,
    /// Depth loop: pitch command per m/s of depth rate, rad s/m.
    pub depth_kd: f64,
    /// Largest pitch command, rad.
    pub max_pitch: f64,
    /// Pitch loop: bow alpha per rad of pitch error.
    pub pitch_kp: f64,
    /// Pitch loop: bow alpha per rad/s of pitch rate, s.
    pub pitch_kd: f64,
    /// Largest bow alpha the autopilot asks for, rad.
    pub max_bow_alpha: f64,
    /// Bandwidth of the depth observer (pressure sensor with the
    /// water-relative vertical speed), rad/s.
    pub observer_bandwidth: f64,
}

impl Default for Autopilot {
    /// Gains chosen by hand on the linearised vehicle at 0.5 m/s (pitch
    /// loop first, then depth, each about a decade slower than the one
    /// inside it); not tuned to the paper's depth band.
    fn default() -> Self {
        Autopilot {
            speed_kp: 20.0,
            speed_ki: 4.0,
            depth_kp: 15f64.to_radians(),
            depth_ki: 0.5f64.to_radians(),
            depth_kd: 60f64.to_radians(),
            max_pitch: 20f64.to_radians(),
            pitch_kp: 2.0,
            pitch_kd: 2.0,
            max_bow_alpha: 30f64.to_radians(),
            observer_bandwidth: 0.3,
        }
    }
}

/// PI speed hold on the propeller.
#[derive(Clone, Copy, Debug)]
struct SpeedHold {
    target: f64,
    feed: f64,
    integral: f64,
}

impl SpeedHold {
    fn new(v: &Vehicle, target: f64) -> Self {
        SpeedHold {
            target,
            feed: 0.5 * v.rho * target * target * v.hydro.drag_area(target),
            integral: 0.0,
        }
    }

    fn thrust(&mut self, ap: &Autopilot, v: &Vehicle, u: f64, dt: f64) -> f64 {
        let e = self.target - u;
        let t = self.feed + ap.speed_kp * e + ap.speed_ki * self.integral;
        // Integrate only while the thruster is not saturated.
        if (t > 0.0 || e > 0.0) && (t < v.params.thrust_max || e < 0.0) {
            self.integral += e * dt;
        }
        t
    }
}

/// The plan-view track in the water's frame (the ground track less the
/// current's drift): a turn in a current is a circle there.
fn water_track(samples: &[&Sample], current: [f64; 3]) -> Vec<(f64, f64)> {
    samples
        .iter()
        .map(|s| {
            (
                s.north_m - current[0] * s.t_s,
                s.east_m - current[1] * s.t_s,
            )
        })
        .collect()
}

/// Least-squares circle through points (Kasa's fit, shared with the 2D
/// CFD's free-running turn in `hugmb_numerics::circle`): centre and radius.
pub fn fit_circle(pts: &[(f64, f64)]) -> Option<((f64, f64), f64)> {
    hugmb_numerics::circle::fit_circle(pts).map(|c| (c.centre, c.radius))
}

/// A straight line fit y = a + b x with its coefficient of determination.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LineFit {
    /// Intercept.
    pub intercept: f64,
    /// Slope.
    pub slope: f64,
    /// R^2.
    pub r2: f64,
}

/// Least-squares line through (x, y).
pub fn fit_line(x: &[f64], y: &[f64]) -> Option<LineFit> {
    let n = x.len().min(y.len());
    if n < 2 {
        return None;
    }
    let (mx, my) = (
        x[..n].iter().sum::<f64>() / n as f64,
        y[..n].iter().sum::<f64>() / n as f64,
    );
    let sxx: f64 = x[..n].iter().map(|a| (a - mx).powi(2)).sum();
    let sxy: f64 = (0..n).map(|i| (x[i] - mx) * (y[i] - my)).sum();
    let syy: f64 = y[..n].iter().map(|a| (a - my).powi(2)).sum();
    if sxx == 0.0 {
        return None;
    }
    let slope = sxy / sxx;
    let r2 = if syy > 0.0 {
        sxy * sxy / (sxx * syy)
    } else {
        1.0
    };
    Some(LineFit {
        intercept: my - slope * mx,
        slope,
        r2,
    })
}

/// The shallowest depth a manoeuvre may use, m: the model is a deep-water
/// one (no free surface, no waves), which a 0.2 m hull 1 m down nearly is.
pub const MIN_DEPTH_M: f64 = 1.0;

/// The most integration steps one run may take (duration / dt): 1e7 steps
/// is about half a minute of computing and 1e5 s at 0.01 s; longer runs are
/// refused before they start rather than left to run for hours.
pub const MAX_STEPS: f64 = 1e7;

/// The smallest time step, s (0.1 ms: far below the vehicle's fastest mode).
pub const MIN_DT_S: f64 = 1e-4;

fn check_run(duration: f64, dt: f64) -> Result<(), VehicleError> {
    if !(duration > 0.0 && duration.is_finite() && duration <= 1e5) {
        return Err(VehicleError::Field {
            field: "duration_s",
            value: duration,
            allowed: "0 < duration <= 100000 s",
        });
    }
    if !(MIN_DT_S..=0.5).contains(&dt) {
        return Err(VehicleError::Field {
            field: "dt_s",
            value: dt,
            allowed: "0.0001 <= dt <= 0.5 s",
        });
    }
    if !(duration > dt) {
        return Err(VehicleError::Field {
            field: "duration_s",
            value: duration,
            allowed: "longer than the time step (--dt)",
        });
    }
    if duration / dt > MAX_STEPS {
        return Err(VehicleError::Steps {
            steps: duration / dt,
            max: MAX_STEPS,
        });
    }
    Ok(())
}

/// Refuses a run whose measured window holds fewer than `min` logged
/// samples: its settled figures would be undefined.
fn check_window(
    n: usize,
    min: usize,
    what: &'static str,
    duration: f64,
) -> Result<(), VehicleError> {
    if n < min {
        return Err(VehicleError::TooShort {
            duration_s: duration,
            what,
            samples: n,
            min,
        });
    }
    Ok(())
}

/// Refuses a non-finite figure: NaN inside a computation is an error, not
/// an output.
fn finite(name: &'static str, v: f64) -> Result<f64, VehicleError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(VehicleError::NotFinite { name, value: v })
    }
}

fn check_speed(speed: f64) -> Result<(), VehicleError> {
    if !(speed > 0.0 && speed <= 3.0) {
        return Err(VehicleError::Field {
            field: "speed_m_s",
            value: speed,
            allowed: "0 < speed <= 3 m/s",
        });
    }
    Ok(())
}

/// A steady turn at fixed bow attitude, speed held by the propeller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnSpec {
    /// Bow beta, rad (< 0: bow to starboard, turning to starboard).
    pub beta: f64,
    /// Bow alpha, rad.
    pub alpha: f64,
    /// Speed held, m/s.
    pub speed: f64,
    /// Run length, s (the last half is the steady turn).
    pub duration: f64,
    /// Step, s.
    pub dt: f64,
    /// Log interval, s.
    pub log_every: f64,
    /// A constant current, NED, m/s.
    pub current: [f64; 3],
    /// Hold the starting depth with the bow's alpha (the depth autopilot)
    /// instead of keeping alpha fixed.
    pub hold_depth: bool,
    /// The gains (speed loop, and the depth loop when `hold_depth`).
    pub autopilot: Autopilot,
}

impl Default for TurnSpec {
    fn default() -> Self {
        TurnSpec {
            beta: -30f64.to_radians(),
            alpha: 0.0,
            speed: 0.5,
            duration: 300.0,
            dt: 0.02,
            log_every: 0.5,
            current: [0.0; 3],
            hold_depth: false,
            autopilot: Autopilot::default(),
        }
    }
}

/// A steady turn's metrics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TurnResult {
    /// Bow beta, deg.
    pub beta_deg: f64,
    /// Speed held (target), m/s.
    pub speed_target_m_s: f64,
    /// The stroke the mechanism needs for this beta (0: Phase I), mm.
    pub stroke_mm: f64,
    /// Turning radius (circle fitted to the plan-view track of the last
    /// half, in the water's frame), m.
    #[serde(skip_serializing_if = "not_finite")]
    pub turning_radius_m: f64,
    /// 1 / turning radius, 1/m (0 for a straight run, where the radius is
    /// infinite and left out of the JSON).
    pub curvature_1_m: f64,
    /// The same in body lengths.
    #[serde(skip_serializing_if = "not_finite")]
    pub turning_radius_body_lengths: f64,
    /// Radius from horizontal speed over yaw rate, m (a check on the fit).
    #[serde(skip_serializing_if = "not_finite")]
    pub kinematic_radius_m: f64,
    /// Mean yaw rate, deg/s.
    pub yaw_rate_deg_s: f64,
    /// Mean speed, m/s.
    pub speed_m_s: f64,
    /// Mean roll, deg.
    pub roll_deg: f64,
    /// Mean sideslip at B, deg.
    pub sideslip_deg: f64,
    /// Depth change over the run, m (> 0: deeper).
    pub depth_change_m: f64,
    /// Whether the bow's alpha held the depth.
    pub depth_held: bool,
    /// Mean bow alpha over the second half, deg.
    pub bow_alpha_deg: f64,
    /// Mean thrust, N.
    pub thrust_n: f64,
    /// The log.
    #[serde(skip)]
    pub samples: Vec<Sample>,
}

fn not_finite(v: &f64) -> bool {
    !v.is_finite()
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 { f64::NAN } else { s / n as f64 }
}

/// Runs a steady turn.
pub fn turn(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &TurnSpec,
) -> Result<TurnResult, VehicleError> {
    turn_driven(v, env, spec, None)
}

/// As [`turn`], with the bow moved by `drive` (the coupled mechanism) when
/// given.
pub fn turn_driven(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &TurnSpec,
    drive: Option<&mut dyn crate::sim::BowDrive>,
) -> Result<TurnResult, VehicleError> {
    check_run(spec.duration, spec.dt)?;
    check_speed(spec.speed)?;
    let mut bow = BowCommand::new(spec.alpha, spec.beta, 0.0);
    if let Some(e) = env {
        bow = e.reach(bow.attitude)?;
    }
    let ap = spec.autopilot;
    let mut pilot = DepthPilot::new(ap, 10.0);
    let x0 = state(
        [0.0, 0.0, 10.0],
        [0.0; 3],
        [spec.speed, 0.0, 0.0, 0.0, 0.0, 0.0],
    );
    let mut hold = SpeedHold::new(v, spec.speed);
    let act = Actuators {
        thrust: hold.feed,
        ..Actuators::default()
    };
    let mut sim = Sim::new(v, env, x0, act, spec.dt)?;
    sim.set_current(spec.current)?;
    let dt = spec.dt;
    let log = sim.run_driven(spec.duration, spec.log_every.max(dt), drive, |_, x, _| {
        let mut b = bow;
        if spec.hold_depth {
            b.attitude.alpha = pilot.alpha(x, x[2], dt);
        }
        Actuators {
            bow: b,
            buoyancy: 0.0,
            movable: 0.0,
            thrust: hold.thrust(&ap, v, x[7], dt),
        }
    })?;
    let half: Vec<&Sample> = log
        .iter()
        .filter(|s| s.t_s >= 0.5 * spec.duration)
        .collect();
    check_window(
        half.len(),
        3,
        "the turn, measured over its second half,",
        spec.duration,
    )?;
    let pts = water_track(&half, spec.current);
    let radius = fit_circle(&pts).map_or(f64::INFINITY, |(_, r)| r).abs();
    let r_mean = mean(half.iter().map(|s| s.r_deg_s));
    // Horizontal speed from the track.
    let vh = mean(
        pts.windows(2)
            .zip(half.windows(2))
            .map(|(p, w)| ((p[1].0 - p[0].0).hypot(p[1].1 - p[0].1)) / (w[1].t_s - w[0].t_s)),
    );
    let yaw_rate_world = mean(half.windows(2).map(|w| {
        let mut d = w[1].yaw_deg - w[0].yaw_deg;
        if d > 180.0 {
            d -= 360.0;
        }
        if d < -180.0 {
            d += 360.0;
        }
        d / (w[1].t_s - w[0].t_s)
    }));
    Ok(TurnResult {
        beta_deg: spec.beta.to_degrees(),
        speed_target_m_s: spec.speed,
        stroke_mm: bow.s * 1e3,
        turning_radius_m: radius,
        curvature_1_m: if radius.is_finite() {
            1.0 / radius
        } else {
            0.0
        },
        turning_radius_body_lengths: radius / v.hull.length,
        kinematic_radius_m: if yaw_rate_world == 0.0 {
            f64::INFINITY
        } else {
            vh / yaw_rate_world.to_radians().abs()
        },
        yaw_rate_deg_s: finite("yaw_rate_deg_s", r_mean)?,
        speed_m_s: finite("speed_m_s", mean(half.iter().map(|s| s.speed_m_s)))?,
        roll_deg: finite("roll_deg", mean(half.iter().map(|s| s.roll_deg)))?,
        sideslip_deg: finite(
            "sideslip_deg",
            mean(half.iter().map(|s| {
                (s.v_m_s / s.speed_m_s.max(1e-12))
                    .clamp(-1.0, 1.0)
                    .asin()
                    .to_degrees()
            })),
        )?,
        depth_change_m: log.last().map_or(0.0, |s| s.depth_m) - 10.0,
        depth_held: spec.hold_depth,
        bow_alpha_deg: finite("bow_alpha_deg", mean(half.iter().map(|s| s.bow_alpha_deg)))?,
        thrust_n: finite("thrust_n", mean(half.iter().map(|s| s.thrust_n)))?,
        samples: log,
    })
}

/// A sawtooth glide (propeller off).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlideSpec {
    /// Bow alpha on the dives (the climbs use -alpha), rad; 0: no bow.
    pub bow_alpha: f64,
    /// Turn-around depths, m.
    pub top_m: f64,
    /// Bottom turn-around depth, m.
    pub bottom_m: f64,
    /// Buoyancy engine stroke used, fraction of its range (0, 1].
    pub buoyancy_fraction: f64,
    /// Movable mass travel used, fraction of its range [0, 1].
    pub movable_fraction: f64,
    /// Dive-climb cycles.
    pub cycles: usize,
    /// Step, s.
    pub dt: f64,
    /// Log interval, s.
    pub log_every: f64,
    /// A constant current, NED, m/s.
    pub current: [f64; 3],
}

impl Default for GlideSpec {
    fn default() -> Self {
        GlideSpec {
            bow_alpha: 0.0,
            top_m: 5.0,
            bottom_m: 150.0,
            buoyancy_fraction: 1.0,
            movable_fraction: 1.0,
            cycles: 2,
            dt: 0.02,
            log_every: 0.5,
            current: [0.0; 3],
        }
    }
}

/// One leg of a sawtooth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Leg {
    /// Diving (true) or climbing.
    pub diving: bool,
    /// Mean pitch over the leg's last quarter, deg.
    pub pitch_deg: f64,
    /// Mean speed over the last quarter, m/s.
    pub speed_m_s: f64,
    /// Mean vertical speed over the last quarter, m/s (> 0 down).
    pub vertical_speed_m_s: f64,
    /// Leg duration, s.
    pub duration_s: f64,
}

/// A sawtooth's metrics, with the steady glide the same settings predict.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GlideResult {
    /// Bow alpha on the dives, deg.
    pub bow_alpha_deg: f64,
    /// The legs.
    pub legs: Vec<Leg>,
    /// Steepest leg pitch (largest |mean pitch| of a leg's last quarter), deg.
    pub steepest_pitch_deg: f64,
    /// The steady dive predicted by the equilibrium.
    pub predicted_dive: Option<SteadyGlide>,
    /// The steady climb predicted by the equilibrium.
    pub predicted_climb: Option<SteadyGlide>,
    /// The log.
    #[serde(skip)]
    pub samples: Vec<Sample>,
}

fn glide_settings(v: &Vehicle, spec: &GlideSpec, diving: bool) -> Actuators {
    let p = &v.params;
    let sg = if diving { 1.0 } else { -1.0 };
    Actuators {
        bow: BowCommand::new(sg * spec.bow_alpha, 0.0, 0.0),
        buoyancy: -sg * spec.buoyancy_fraction * p.buoyancy_max,
        movable: sg * spec.movable_fraction * p.movable_travel,
        thrust: 0.0,
    }
}

/// Runs a sawtooth glide.
pub fn glide(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &GlideSpec,
) -> Result<GlideResult, VehicleError> {
    glide_driven(v, env, spec, None)
}

/// As [`glide`], with the bow moved by `drive` (the coupled mechanism)
/// when given.
pub fn glide_driven(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &GlideSpec,
    mut drive: Option<&mut dyn crate::sim::BowDrive>,
) -> Result<GlideResult, VehicleError> {
    if !(spec.buoyancy_fraction > 0.0 && spec.buoyancy_fraction <= 1.0) {
        return Err(VehicleError::Field {
            field: "buoyancy_fraction",
            value: spec.buoyancy_fraction,
            allowed: "(0, 1]",
        });
    }
    if !(spec.movable_fraction >= 0.0 && spec.movable_fraction <= 1.0) {
        return Err(VehicleError::Field {
            field: "movable_fraction",
            value: spec.movable_fraction,
            allowed: "[0, 1]",
        });
    }
    if !(spec.top_m >= MIN_DEPTH_M && spec.top_m < 1e4) {
        return Err(VehicleError::Field {
            field: "top_m",
            value: spec.top_m,
            allowed: "at least 1 m deep (the model has no free surface)",
        });
    }
    if !(spec.bottom_m > spec.top_m + 1.0 && spec.bottom_m < 1e4) {
        return Err(VehicleError::Field {
            field: "bottom_m",
            value: spec.bottom_m,
            allowed: "at least 1 m below the top depth",
        });
    }
    if !(1..=50).contains(&spec.cycles) {
        return Err(VehicleError::Field {
            field: "cycles",
            value: spec.cycles as f64,
            allowed: "1 to 50",
        });
    }
    check_run(1e3, spec.dt)?;
    let (dive, climb) = (
        glide_settings(v, spec, true),
        glide_settings(v, spec, false),
    );
    let (mut dive, mut climb) = (dive, climb);
    if let Some(e) = env {
        dive.bow = e.reach(dive.bow.attitude)?;
        climb.bow = e.reach(climb.bow.attitude)?;
    }
    let x0 = state(
        [0.0, 0.0, spec.top_m],
        [0.0; 3],
        [0.05, 0.0, 0.0, 0.0, 0.0, 0.0],
    );
    let mut sim = Sim::new(v, env, x0, Actuators::default(), spec.dt)?;
    sim.set_current(spec.current)?;
    let mut diving = true;
    let mut legs_done = 0usize;
    let mut log = Vec::new();
    let mut legs = Vec::new();
    let mut leg_log: Vec<Sample> = Vec::new();
    let every = ((spec.log_every.max(spec.dt) / spec.dt).round() as usize).max(1);
    let mut k = 0usize;
    let max_t = 2.0 * spec.cycles as f64 * 20.0 * (spec.bottom_m - spec.top_m) + 600.0;
    log.push(sim.sample());
    // The legs end on depth, not time: the bar plans for the longest run.
    let mut progress = crate::progress::Tracker::new((max_t / spec.dt).ceil() as u64 + 1);
    while legs_done < 2 * spec.cycles {
        let cmd = if diving { dive } else { climb };
        sim.actuate_driven(&cmd, drive.as_deref_mut())?;
        sim.step()?;
        progress.step();
        k += 1;
        if k.is_multiple_of(every) {
            let s = sim.sample();
            log.push(s);
            leg_log.push(s);
        }
        let d = sim.x[2];
        let turn_now = (diving && d >= spec.bottom_m) || (!diving && d <= spec.top_m);
        if turn_now || sim.t > max_t {
            let second: Vec<&Sample> = leg_log.iter().skip(3 * leg_log.len() / 4).collect();
            legs.push(Leg {
                diving,
                pitch_deg: mean(second.iter().map(|s| s.pitch_deg)),
                speed_m_s: mean(second.iter().map(|s| s.speed_m_s)),
                vertical_speed_m_s: second
                    .first()
                    .zip(second.last())
                    .map_or(f64::NAN, |(a, b)| {
                        (b.depth_m - a.depth_m) / (b.t_s - a.t_s).max(1e-9)
                    }),
                duration_s: leg_log.last().map_or(0.0, |s| s.t_s)
                    - leg_log.first().map_or(0.0, |s| s.t_s),
            });
            leg_log.clear();
            legs_done += 1;
            diving = !diving;
            if sim.t > max_t {
                break;
            }
        }
    }
    let steepest = legs
        .iter()
        .map(|l| l.pitch_deg.abs())
        .fold(0.0f64, f64::max);
    Ok(GlideResult {
        bow_alpha_deg: spec.bow_alpha.to_degrees(),
        legs,
        steepest_pitch_deg: steepest,
        predicted_dive: steady_glide(v, &dive).ok(),
        predicted_climb: steady_glide(v, &climb).ok(),
        samples: log,
    })
}

/// A spiral: the bow at (alpha, beta), the vehicle heavy, propeller off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpiralSpec {
    /// Bow alpha, rad.
    pub alpha: f64,
    /// Bow beta, rad.
    pub beta: f64,
    /// Buoyancy engine stroke used (heavy), fraction of its range.
    pub buoyancy_fraction: f64,
    /// Movable mass forward, fraction of its travel.
    pub movable_fraction: f64,
    /// Propeller thrust, N.
    pub thrust: f64,
    /// Run length, s.
    pub duration: f64,
    /// Step, s.
    pub dt: f64,
    /// Log interval, s.
    pub log_every: f64,
    /// A constant current, NED, m/s.
    pub current: [f64; 3],
}

impl Default for SpiralSpec {
    fn default() -> Self {
        SpiralSpec {
            alpha: 20f64.to_radians(),
            beta: -20f64.to_radians(),
            buoyancy_fraction: 1.0,
            movable_fraction: 0.5,
            thrust: 0.0,
            duration: 400.0,
            dt: 0.02,
            log_every: 0.5,
            current: [0.0; 3],
        }
    }
}

/// A spiral's metrics (over its second half).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpiralResult {
    /// Bow alpha, deg.
    pub alpha_deg: f64,
    /// Bow beta, deg.
    pub beta_deg: f64,
    /// Plan-view radius, m (left out of the JSON when infinite: a straight
    /// descent).
    #[serde(skip_serializing_if = "not_finite")]
    pub radius_m: f64,
    /// 1 / radius, 1/m (0 for a straight descent).
    pub curvature_1_m: f64,
    /// Descent rate, m/s.
    pub descent_rate_m_s: f64,
    /// Mean pitch, deg.
    pub pitch_deg: f64,
    /// Mean roll, deg.
    pub roll_deg: f64,
    /// Mean speed, m/s.
    pub speed_m_s: f64,
    /// Mean yaw rate, deg/s.
    pub yaw_rate_deg_s: f64,
    /// The log.
    #[serde(skip)]
    pub samples: Vec<Sample>,
}

/// Runs a spiral.
pub fn spiral(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &SpiralSpec,
) -> Result<SpiralResult, VehicleError> {
    spiral_driven(v, env, spec, None)
}

/// As [`spiral`], with the bow moved by `drive` (the coupled mechanism) when
/// given.
pub fn spiral_driven(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &SpiralSpec,
    drive: Option<&mut dyn crate::sim::BowDrive>,
) -> Result<SpiralResult, VehicleError> {
    check_run(spec.duration, spec.dt)?;
    let p = &v.params;
    let mut cmd = Actuators {
        bow: BowCommand::new(spec.alpha, spec.beta, 0.0),
        buoyancy: -spec.buoyancy_fraction.clamp(0.0, 1.0) * p.buoyancy_max,
        movable: spec.movable_fraction.clamp(-1.0, 1.0) * p.movable_travel,
        thrust: spec.thrust,
    };
    if let Some(e) = env {
        cmd.bow = e.reach(cmd.bow.attitude)?;
    }
    let x0 = state([0.0, 0.0, 5.0], [0.0; 3], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut sim = Sim::new(v, env, x0, Actuators::default(), spec.dt)?;
    sim.set_current(spec.current)?;
    let log = sim.run_driven(
        spec.duration,
        spec.log_every.max(spec.dt),
        drive,
        |_, _, _| cmd,
    )?;
    let half: Vec<&Sample> = log
        .iter()
        .filter(|s| s.t_s >= 0.5 * spec.duration)
        .collect();
    check_window(
        half.len(),
        3,
        "the spiral, measured over its second half,",
        spec.duration,
    )?;
    let pts = water_track(&half, spec.current);
    let descent = half.first().zip(half.last()).map_or(f64::NAN, |(a, b)| {
        (b.depth_m - a.depth_m) / (b.t_s - a.t_s).max(1e-9)
    });
    let radius = fit_circle(&pts).map_or(f64::INFINITY, |(_, r)| r).abs();
    Ok(SpiralResult {
        alpha_deg: spec.alpha.to_degrees(),
        beta_deg: spec.beta.to_degrees(),
        radius_m: radius,
        curvature_1_m: if radius.is_finite() {
            1.0 / radius
        } else {
            0.0
        },
        descent_rate_m_s: finite("descent_rate_m_s", descent)?,
        pitch_deg: finite("pitch_deg", mean(half.iter().map(|s| s.pitch_deg)))?,
        roll_deg: finite("roll_deg", mean(half.iter().map(|s| s.roll_deg)))?,
        speed_m_s: finite("speed_m_s", mean(half.iter().map(|s| s.speed_m_s)))?,
        yaw_rate_deg_s: finite("yaw_rate_deg_s", mean(half.iter().map(|s| s.r_deg_s)))?,
        samples: log,
    })
}

/// The depth autopilot: depth error to a pitch command (PID with
/// anti-windup), pitch error to the bow's alpha (PD). Depth and depth rate
/// come from a complementary observer: the water-relative vertical speed
/// (attitude and water-track velocity, fast but blind to a vertical current)
/// integrated and pulled toward the pressure sensor's depth (slow, noisy),
/// with a second state that learns the vertical current:
///   d' = w_down + b + L1 (z - d),  b' = L2 (z - d),
/// L1 = 2 w_o, L2 = w_o^2 (critically damped at the observer's bandwidth).
#[derive(Clone, Copy, Debug)]
struct DepthPilot {
    ap: Autopilot,
    depth: f64,
    integral: f64,
    estimate: Option<(f64, f64)>,
}

impl DepthPilot {
    fn new(ap: Autopilot, depth: f64) -> Self {
        DepthPilot {
            ap,
            depth,
            integral: 0.0,
            estimate: None,
        }
    }

    /// The bow's alpha for state `x` and a measured depth.
    fn alpha(&mut self, x: &StateVec, measured_depth: f64, dt: f64) -> f64 {
        let ap = &self.ap;
        let e = euler(x);
        // Water-relative vertical speed: the third row of R times nu_r.
        let w_down =
            -e[1].sin() * x[7] + e[1].cos() * e[0].sin() * x[8] + e[1].cos() * e[0].cos() * x[9];
        let (mut d, mut b) = self.estimate.unwrap_or((measured_depth, 0.0));
        let wo = ap.observer_bandwidth;
        let innov = measured_depth - d;
        d += dt * (w_down + b + 2.0 * wo * innov);
        b += dt * wo * wo * innov;
        self.estimate = Some((d, b));
        let depth_err = d - self.depth;
        let d_rate = w_down + b;
        let raw = ap.depth_kp * depth_err + ap.depth_ki * self.integral + ap.depth_kd * d_rate;
        let pitch_cmd = raw.clamp(-ap.max_pitch, ap.max_pitch);
        if raw.abs() < ap.max_pitch || raw * depth_err < 0.0 {
            self.integral += depth_err * dt;
        }
        (ap.pitch_kp * (e[1] - pitch_cmd) + ap.pitch_kd * x[11])
            .clamp(-ap.max_bow_alpha, ap.max_bow_alpha)
    }
}

/// Depth hold: the bow's alpha and the propeller hold a depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthHoldSpec {
    /// The depth to hold, m.
    pub depth_m: f64,
    /// Speed held, m/s.
    pub speed: f64,
    /// Mistrim: the vehicle heavier than neutral by this much, kg.
    pub trim_error_kg: f64,
    /// Depth sensor's white noise (standard deviation), m.
    pub depth_noise_m: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
    /// Run length, s.
    pub duration: f64,
    /// Step, s.
    pub dt: f64,
    /// Log interval, s.
    pub log_every: f64,
    /// A constant current, NED, m/s.
    pub current: [f64; 3],
    /// The gains.
    pub autopilot: Autopilot,
}

impl Default for DepthHoldSpec {
    /// 1200 s at 10 m and 0.5 m/s, starting from rest, 50 g heavy, with a
    /// pressure sensor of 1 cm noise (0.1 % of a 10 m full scale).
    fn default() -> Self {
        DepthHoldSpec {
            depth_m: 10.0,
            speed: 0.5,
            trim_error_kg: 0.05,
            depth_noise_m: 0.01,
            seed: 1,
            duration: 1200.0,
            dt: 0.02,
            log_every: 1.0,
            current: [0.0; 3],
            autopilot: Autopilot::default(),
        }
    }
}

/// Depth hold's metrics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DepthHoldResult {
    /// Largest |depth - reference| over the whole run, m.
    pub max_depth_error_m: f64,
    /// The same after the first 60 s (the start from rest), m.
    pub max_depth_error_after_60s_m: f64,
    /// RMS depth error, m.
    pub rms_depth_error_m: f64,
    /// Largest |pitch|, deg.
    pub max_pitch_deg: f64,
    /// Largest |bow alpha|, deg.
    pub max_bow_alpha_deg: f64,
    /// Mean speed after 60 s, m/s.
    pub speed_m_s: f64,
    /// Mean thrust after 60 s, N.
    pub thrust_n: f64,
    /// The log.
    #[serde(skip)]
    pub samples: Vec<Sample>,
}

/// Runs depth hold.
pub fn depth_hold(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &DepthHoldSpec,
) -> Result<DepthHoldResult, VehicleError> {
    depth_hold_driven(v, env, spec, None)
}

/// As [`depth_hold`], with the bow moved by `drive` (the coupled mechanism) when
/// given.
pub fn depth_hold_driven(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    spec: &DepthHoldSpec,
    drive: Option<&mut dyn crate::sim::BowDrive>,
) -> Result<DepthHoldResult, VehicleError> {
    check_run(spec.duration, spec.dt)?;
    check_speed(spec.speed)?;
    if !(spec.depth_m >= MIN_DEPTH_M && spec.depth_m <= 1e4) {
        return Err(VehicleError::Field {
            field: "depth_m",
            value: spec.depth_m,
            allowed: "1 m to 10 km (the model has no free surface)",
        });
    }
    if !(spec.trim_error_kg.abs() <= 0.5 * v.rho * v.params.buoyancy_max.max(1e-3)) {
        return Err(VehicleError::Field {
            field: "trim_error_kg",
            value: spec.trim_error_kg,
            allowed: "|mistrim| within half the buoyancy engine's range (or 0.5 kg)",
        });
    }
    let ap = spec.autopilot;
    let dt = spec.dt;
    let x0 = state([0.0, 0.0, spec.depth_m], [0.0; 3], [0.0; 6]);
    let mut hold = SpeedHold::new(v, spec.speed);
    let trim = -spec.trim_error_kg / v.rho;
    let act = Actuators {
        buoyancy: trim,
        ..Actuators::default()
    };
    // The mistrim is part of the vehicle (not a command the engine follows
    // at its pumping rate): start with it in place.
    let mut sim = Sim::new(v, env, x0, act, dt)?;
    sim.set_current(spec.current)?;
    if !(spec.depth_noise_m >= 0.0 && spec.depth_noise_m <= 1.0) {
        return Err(VehicleError::Field {
            field: "depth_noise_m",
            value: spec.depth_noise_m,
            allowed: "0 to 1 m",
        });
    }
    let mut pilot = DepthPilot::new(ap, spec.depth_m);
    let mut noise = Rng::new(spec.seed);
    let run = sim.run_driven(
        spec.duration,
        spec.log_every.max(dt),
        drive,
        |_, x: &StateVec, a: &Actuators| {
            let measured = x[2] + spec.depth_noise_m * noise.normal();
            Actuators {
                bow: BowCommand::new(pilot.alpha(x, measured, dt), 0.0, 0.0),
                buoyancy: a.buoyancy,
                movable: 0.0,
                thrust: hold.thrust(&ap, v, x[7], dt),
            }
        },
    )?;
    let err = |s: &Sample| (s.depth_m - spec.depth_m).abs();
    let after: Vec<&Sample> = run.iter().filter(|s| s.t_s >= 60.0).collect();
    check_window(
        after.len(),
        3,
        "depth hold, whose settled figures are measured after the first 60 s,",
        spec.duration,
    )?;
    let n = run.len().max(1) as f64;
    Ok(DepthHoldResult {
        max_depth_error_m: run.iter().map(err).fold(0.0, f64::max),
        max_depth_error_after_60s_m: after.iter().map(|s| err(s)).fold(0.0, f64::max),
        rms_depth_error_m: (run.iter().map(|s| err(s).powi(2)).sum::<f64>() / n).sqrt(),
        max_pitch_deg: run.iter().map(|s| s.pitch_deg.abs()).fold(0.0, f64::max),
        max_bow_alpha_deg: run
            .iter()
            .map(|s| s.bow_alpha_deg.abs())
            .fold(0.0, f64::max),
        speed_m_s: finite("speed_m_s", mean(after.iter().map(|s| s.speed_m_s)))?,
        thrust_n: finite("thrust_n", mean(after.iter().map(|s| s.thrust_n)))?,
        samples: run,
    })
}

/// One point of the steady-glide curve against the bow's alpha.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GlidePoint {
    /// Bow alpha, deg (pitching the dive down).
    pub bow_alpha_deg: f64,
    /// The steady dive.
    pub dive: SteadyGlide,
}

/// The steady dive (buoyancy engine and movable mass at their dive limits)
/// as the bow's alpha grows from 0 by `step` up to `max_alpha` (rad),
/// followed by continuation; stops where no wings-level glide with pitch
/// under 88.8 deg exists (the vehicle goes vertical) or where the
/// mechanism's reach ends (each alpha uses the stroke nearest 0 that
/// reaches it).
pub fn glide_curve(
    v: &Vehicle,
    env: Option<&BowEnvelope>,
    max_alpha: f64,
    step: f64,
) -> Result<Vec<GlidePoint>, VehicleError> {
    if !(step > 0.0 && max_alpha >= 0.0 && max_alpha / step <= 1000.0) {
        return Err(VehicleError::Field {
            field: "alpha_step_deg",
            value: step.to_degrees(),
            allowed: "> 0, at most 1000 steps",
        });
    }
    let spec = GlideSpec::default();
    let mut out: Vec<GlidePoint> = Vec::new();
    let n = (max_alpha / step + 1e-9).floor() as usize;
    for k in 0..=n {
        let alpha = k as f64 * step;
        let mut act = glide_settings(
            v,
            &GlideSpec {
                bow_alpha: alpha,
                ..spec
            },
            true,
        );
        act.thrust = 0.0;
        if let Some(e) = env {
            // The curve ends where the mechanism's reach does.
            match e.reach(act.bow.attitude) {
                Ok(c) => act.bow = c,
                Err(_) => break,
            }
        }
        let g = match out.last() {
            Some(p) => crate::steady::steady_glide_near(v, &act, &p.dive),
            None => steady_glide(v, &act),
        };
        match g {
            Ok(d) => out.push(GlidePoint {
                bow_alpha_deg: alpha.to_degrees(),
                dive: d,
            }),
            Err(_) => break,
        }
    }
    Ok(out)
}

/// The vehicle let go with no thrust and the bow at home: the sanity
/// instrument people use on a new model (a neutral vehicle must not swim
/// away; a heavy one must sink, gliding only as far as its trim explains).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReleaseSpec {
    /// Initial roll, rad.
    pub roll: f64,
    /// Initial pitch, rad.
    pub pitch: f64,
    /// Initial heave velocity w, m/s.
    pub heave: f64,
    /// Net weight in water, kg (> 0: heavy), set by the buoyancy engine.
    pub net_buoyancy_kg: f64,
    /// Run length, s.
    pub duration: f64,
    /// Step, s.
    pub dt: f64,
    /// Log interval, s.
    pub log_every: f64,
}

impl Default for ReleaseSpec {
    fn default() -> Self {
        ReleaseSpec {
            roll: 0.0,
            pitch: 0.0,
            heave: 0.0,
            net_buoyancy_kg: 0.0,
            duration: 600.0,
            dt: 0.02,
            log_every: 1.0,
        }
    }
}

/// What a released vehicle did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReleaseResult {
    /// Horizontal distance from the release point at the end, m.
    pub horizontal_travel_m: f64,
    /// Speed through the water at the end, m/s.
    pub final_speed_m_s: f64,
    /// Depth change at the end, m (> 0: deeper).
    pub final_depth_change_m: f64,
    /// Pitch at the end, deg.
    pub final_pitch_deg: f64,
    /// Roll at the end, deg.
    pub final_roll_deg: f64,
    /// The log.
    #[serde(skip)]
    pub samples: Vec<Sample>,
}

/// Releases the vehicle at 100 m depth from rest (but for `heave`), the
/// propeller off, the bow at home, the movable mass at trim and the
/// buoyancy engine set for `net_buoyancy_kg`.
pub fn release(v: &Vehicle, spec: &ReleaseSpec) -> Result<ReleaseResult, VehicleError> {
    check_run(spec.duration, spec.dt)?;
    for (field, value, lim) in [
        ("roll_deg", spec.roll.to_degrees(), 90.0),
        ("pitch_deg", spec.pitch.to_degrees(), 89.0),
        ("heave_m_s", spec.heave, 3.0),
    ] {
        if !(value.abs() <= lim) {
            return Err(VehicleError::Field {
                field,
                value,
                allowed: match field {
                    "roll_deg" => "-90 to 90 deg",
                    "pitch_deg" => "-89 to 89 deg",
                    _ => "-3 to 3 m/s",
                },
            });
        }
    }
    let engine = v.params.buoyancy_max * v.rho;
    if !(spec.net_buoyancy_kg.abs() <= engine) {
        return Err(VehicleError::Field {
            field: "net_buoyancy_kg",
            value: spec.net_buoyancy_kg,
            allowed: "within the buoyancy engine's reach (vehicle.buoyancy_max_l x density)",
        });
    }
    let depth0 = 100.0;
    let x0 = state(
        [0.0, 0.0, depth0],
        [spec.roll, spec.pitch, 0.0],
        [0.0, 0.0, spec.heave, 0.0, 0.0, 0.0],
    );
    let act = Actuators {
        buoyancy: -spec.net_buoyancy_kg / v.rho,
        ..Actuators::default()
    };
    let mut sim = Sim::new(v, None, x0, act, spec.dt)?;
    let log = sim.run(spec.duration, spec.log_every.max(spec.dt), |_, _, a| *a)?;
    let last = log.last().copied().unwrap_or_else(|| sim.sample());
    Ok(ReleaseResult {
        horizontal_travel_m: last.north_m.hypot(last.east_m),
        final_speed_m_s: last.speed_m_s,
        final_depth_change_m: last.depth_m - depth0,
        final_pitch_deg: last.pitch_deg,
        final_roll_deg: last.roll_deg,
        samples: log,
    })
}
