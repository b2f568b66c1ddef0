//! Command-line arguments (clap derive). Degrees and millimetres at this edge;
//! every number is checked to be finite and inside its allowed range here, so
//! a bad flag is a usage error (exit code 2) that names the flag.

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

pub use hugmb_studies::choice::{
    ControllerArg, ModeArg, ObserverArg, ProfileArg, ReferenceArg, SensorArg,
};

/// hugmb: analysis toolkit for the hybrid underwater glider with a movable bow
/// (2RSS-PU movable-bow mechanism). Every command works on the embedded
/// default design (the paper's prototype, reconstructed) or on --design FILE.
#[derive(Debug, Parser)]
#[command(name = "hugmb", version, about, long_about = None)]
pub struct Cli {
    /// Design file (TOML); the embedded prototype when absent.
    #[arg(long, global = true, value_name = "FILE")]
    pub design: Option<PathBuf>,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Inverse kinematics: bow attitude (alpha, beta) and stroke s -> crank angles.
    Ik(IkArgs),
    /// Forward kinematics: crank angles and stroke -> bow attitude (exact and planar).
    Fk(FkArgs),
    /// Velocity model I = d(theta)/d(alpha, beta) at a pose (Eqs 3-16, 3-17).
    Jacobian(PoseArgs),
    /// Driving range: dead centres, transmission angle, safe range over the stroke (Fig 16).
    Range(RangeArgs),
    /// Workspace: attitude reach (Phase I/II), Figs 17, 18, 22, 24.
    Workspace(WorkspaceArgs),
    /// Design files: show the design, fit it to the paper's facts, calibrate it to measurements, or synthesise a new mechanism.
    #[command(subcommand)]
    Design(DesignCommand),
    /// Servo torques: the paper's model against the exact one (Figs 29, 30), coupling, servo sizing.
    Torque(TorqueArgs),
    /// Closed-loop tracking of Eq 4-1 on the exact plant with servo and sensor models (Fig 21).
    Control(ControlArgs),
    /// The bow's modes through the Phase I/II planner and the limiter (Figs 25-27).
    Mode(ModeArgs),
    /// The hull with the bow deflected: volume, added mass, STL export.
    Hull(HullArgs),
    /// Hydrodynamic loads and the bow's terms (Fig 5): sweep the default model or fit a CFD table.
    Hydro(HydroArgs),
    /// The whole vehicle in 6-DOF with its bow: turn, glide, spiral, depth hold, sweeps.
    Vehicle(VehicleArgs),
    /// The whole analysis: every figure, CSV and the paper-vs-ours table in report.html.
    Report(ReportArgs),
    /// CFD on OpenFOAM: captive tests of the hull with its deflected bow, sweeps, tables.
    #[command(subcommand)]
    Cfd(CfdCommand),
}

/// `vehicle` arguments.
#[derive(Debug, Args)]
pub struct VehicleArgs {
    /// A coefficient table (CSV, `hugmb hydro --table`'s format; moments about
    /// mid-length) from CFD: it corrects the default loads over its grid of
    /// AOA, alpha and beta.
    #[arg(long, global = true, value_name = "FILE")]
    pub table: Option<PathBuf>,
    /// Which loads: `cfd` (the default design's committed CFD table,
    /// designs/cfd/default-table-spalding.csv, correcting the model) or
    /// `model` (the geometry-derived loads alone). Default: cfd for the default hull,
    /// model for any other.
    #[arg(long, global = true, value_enum)]
    pub hydro: Option<HydroArg>,
    /// The manoeuvre.
    #[command(subcommand)]
    pub command: VehicleCommand,
}

/// Which hydrodynamic loads the vehicle flies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum HydroArg {
    /// The geometry-derived model alone.
    Model,
    /// The model corrected by the CFD table.
    Cfd,
}

/// The manoeuvres.
#[derive(Debug, Subcommand)]
pub enum VehicleCommand {
    /// Steady turn at a fixed bow beta, speed held by the propeller (Fig 11).
    Turn(TurnArgs),
    /// Turning radius against beta, speed and bow-to-body ratio (Figs 11b, 12).
    Sweep(SweepArgs),
    /// Sawtooth glide with and without the bow's pitch; steady pitch against alpha (Sect. 5).
    Glide(GlideArgs),
    /// Spiral with the bow's alpha and beta together.
    Spiral(SpiralArgs),
    /// Depth hold with bow-pitch compensation and the propeller (Sect. 5).
    DepthHold(DepthHoldArgs),
    /// Linear stability of the straight run: trim thrust and the eigenvalues of the linearised vehicle.
    Stability(StabilityArgs),
    /// The vehicle let go with no thrust and the bow at home: a sanity check of the model.
    Release(ReleaseArgs),
}

/// `vehicle release` arguments.
#[derive(Debug, Args)]
pub struct ReleaseArgs {
    /// Initial roll, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub roll: f64,
    /// Initial pitch, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub pitch: f64,
    /// Initial heave velocity w, m/s (> 0: downwards).
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = heave_m_s)]
    pub heave: f64,
    /// Net weight in water, kg (> 0: heavy), set by the buoyancy engine.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = trim_kg)]
    pub net_buoyancy: f64,
    /// Simulated time, s.
    #[arg(long, allow_hyphen_values = true, default_value = "600", value_parser = sim_duration_s)]
    pub duration: f64,
    /// Step, current, output.
    #[command(flatten)]
    pub run: RunArgs,
}

/// A heave velocity in m/s, [-3, 3].
pub fn heave_m_s(s: &str) -> Result<f64, String> {
    finite(s, -3.0, 3.0, "m/s")
}

/// `vehicle stability` arguments.
#[derive(Debug, Args)]
pub struct StabilityArgs {
    /// One speed, m/s (default: 0.25, 0.5, 1.0 and 1.5).
    #[arg(long, allow_hyphen_values = true, value_parser = speed_m_s)]
    pub speed: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// A finite number in (0, hi] (zero and below refused).
fn positive_up_to(s: &str, hi: f64, unit: &str) -> Result<f64, String> {
    bounded(s, 0.0, hi, true, false, unit)
}

/// A simulated duration in seconds, in (0, 100000].
pub fn sim_duration_s(s: &str) -> Result<f64, String> {
    positive_up_to(s, 1e5, "seconds")
}

/// A time step in seconds, in [0.0001, 0.5]: below 0.1 ms a run of the
/// longest duration would take more than 1e9 steps (the integrator is
/// explicit and the vehicle's fastest mode is far slower than that).
pub fn dt_s(s: &str) -> Result<f64, String> {
    finite(s, 1e-4, 0.5, "seconds")
}

/// A depth in metres, in [1, 1000] (no free surface in the model).
pub fn depth_m(s: &str) -> Result<f64, String> {
    finite(s, 1.0, 1000.0, "metres")
}

/// A current "N,E,D" in m/s, each finite and within +-3 m/s.
pub fn current_m_s(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!(
            "'{s}' is not a current (expected three numbers N,E,D in m/s, e.g. 0.2,0,0)"
        ));
    }
    let mut c = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        c[k] = finite(p, -3.0, 3.0, "m/s")?;
    }
    Ok(c)
}

/// A mistrim in kilograms, in [-5, 5] (checked against the buoyancy
/// engine's range later).
pub fn trim_kg(s: &str) -> Result<f64, String> {
    finite(s, -5.0, 5.0, "kg")
}

/// A sensor noise in metres, in [0, 1].
pub fn noise_m(s: &str) -> Result<f64, String> {
    finite(s, 0.0, 1.0, "metres")
}

/// What every vehicle run takes: the step, the current, the outputs.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Time step, s.
    #[arg(long, allow_hyphen_values = true, default_value = "0.02", value_parser = dt_s)]
    pub dt: f64,
    /// A constant current N,E,D, m/s (the water's velocity over ground).
    #[arg(long, default_value = "0,0,0", allow_hyphen_values = true, value_parser = current_m_s)]
    pub current: [f64; 3],
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the trajectory (CSV), tables and figures here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// `vehicle turn` arguments.
#[derive(Debug, Args)]
pub struct TurnArgs {
    /// Bow beta, degrees (< 0: bow to starboard; the paper: -10 to -30).
    #[arg(long, default_value = "-30", allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Bow alpha, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha: f64,
    /// Speed held by the propeller, m/s.
    #[arg(long, allow_hyphen_values = true, default_value = "0.5", value_parser = speed_m_s)]
    pub speed: f64,
    /// Hold the starting depth with the bow's alpha (the depth autopilot) while turning.
    #[arg(long)]
    pub hold_depth: bool,
    /// The bow on the mechanism (--coupled, --fault, --exact-plant).
    #[command(flatten)]
    pub coupling: CoupledArgs,
    /// Simulated time, s (the second half is measured).
    #[arg(long, allow_hyphen_values = true, default_value = "300", value_parser = sim_duration_s)]
    pub duration: f64,
    /// Step, current, output.
    #[command(flatten)]
    pub run: RunArgs,
}

/// `vehicle sweep` arguments.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Simulated time of each turn, s.
    #[arg(long, allow_hyphen_values = true, default_value = "300", value_parser = sim_duration_s)]
    pub duration: f64,
    /// The bow on the mechanism for the beta and speed turns (--coupled, --fault, --exact-plant); the bow-ratio turns keep the ideal bow (another bow has no mass properties in the design).
    #[command(flatten)]
    pub coupling: CoupledArgs,
    /// Time step, s.
    #[arg(long, allow_hyphen_values = true, default_value = "0.02", value_parser = dt_s)]
    pub dt: f64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Write CSV and figures here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// How a manoeuvre's bow is moved: ideal, or on the mechanism.
#[derive(Debug, Args)]
pub struct CoupledArgs {
    /// Move the bow by the mechanism's exact dynamics, servos, sensors and controller (RBF-SMC) under the flow's loads, not the ideal bow.
    #[arg(long)]
    pub coupled: bool,
    /// A fault in the coupled mechanism, KIND:CRANK:FROM_S:FOR_S (KIND servo-off, sensor-dropout or sensor-stuck; CRANK 1 or 2), e.g. servo-off:1:30:5; repeatable; needs --coupled.
    #[arg(long = "fault", value_parser = fault_spec, requires = "coupled")]
    pub faults: Vec<hugmb_control::sim::Fault>,
    /// Integrate the coupled mechanism with its exact dynamics at every RK4 stage (slow) instead of the exact dynamics linearised about a configuration that is rebuilt whenever a crank moves 1 mrad; needs --coupled.
    #[arg(long = "exact-plant", requires = "coupled")]
    pub exact_plant: bool,
}

/// `vehicle glide` arguments.
#[derive(Debug, Args)]
pub struct GlideArgs {
    /// Bow alpha on the dives (the climbs use the opposite), degrees.
    #[arg(long, default_value = "3", allow_hyphen_values = true, value_parser = angle_deg)]
    pub bow_alpha: f64,
    /// The bow on the mechanism (--coupled, --fault, --exact-plant).
    #[command(flatten)]
    pub coupling: CoupledArgs,
    /// Step, current, output.
    #[command(flatten)]
    pub run: RunArgs,
}

/// `vehicle spiral` arguments.
#[derive(Debug, Args)]
pub struct SpiralArgs {
    /// Bow alpha, degrees.
    #[arg(long, default_value = "20", allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha: f64,
    /// Bow beta, degrees.
    #[arg(long, default_value = "-20", allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Simulated time, s.
    #[arg(long, allow_hyphen_values = true, default_value = "400", value_parser = sim_duration_s)]
    pub duration: f64,
    /// The bow on the mechanism (--coupled, --fault, --exact-plant).
    #[command(flatten)]
    pub coupling: CoupledArgs,
    /// Step, current, output.
    #[command(flatten)]
    pub run: RunArgs,
}

/// `vehicle depth-hold` arguments.
#[derive(Debug, Args)]
pub struct DepthHoldArgs {
    /// Simulated time, s (the paper: 1200).
    #[arg(long, allow_hyphen_values = true, default_value = "1200", value_parser = sim_duration_s)]
    pub duration: f64,
    /// The bow on the mechanism (--coupled, --fault, --exact-plant).
    #[command(flatten)]
    pub coupling: CoupledArgs,
    /// The depth to hold, m.
    #[arg(long, allow_hyphen_values = true, default_value = "10", value_parser = depth_m)]
    pub depth: f64,
    /// Mistrim: the vehicle this much heavier than neutral, kg.
    #[arg(long, default_value = "0.05", allow_hyphen_values = true, value_parser = trim_kg)]
    pub trim_error: f64,
    /// Depth sensor noise (standard deviation), m.
    #[arg(long, allow_hyphen_values = true, default_value = "0.01", value_parser = noise_m)]
    pub noise: f64,
    /// Run a grid of mistrims (0 to 0.2 kg), sensor noises (0 to 3 cm) and vertical currents (+-5 cm/s) instead: how far the 0.1 m band holds.
    #[arg(long, conflicts_with = "coupled")]
    pub margin: bool,
    /// Step, current, output.
    #[command(flatten)]
    pub run: RunArgs,
}

/// `hull` arguments.
#[derive(Debug, Args)]
pub struct HullArgs {
    /// Bow angle alpha, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha: f64,
    /// Bow angle beta, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Stroke of P, mm.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: f64,
    /// Write the deflected hull as ASCII STL here.
    #[arg(long, value_name = "FILE")]
    pub stl: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `control` arguments.
#[derive(Debug, Args)]
pub struct ControlArgs {
    /// Controller on both cranks.
    #[arg(long, value_enum, default_value = "rbf-smc")]
    pub controller: ControllerArg,
    /// Reference trajectory.
    #[arg(long, value_enum, default_value = "paper")]
    pub reference: ReferenceArg,
    /// Duration, s (Eq 4-1 spans 20 s).
    #[arg(long, allow_hyphen_values = true, default_value = "20", value_parser = duration_s)]
    pub duration: f64,
    /// The angle and rate estimator (default: the design's `[control.observer] kind`).
    #[arg(long, value_enum)]
    pub observer: Option<ObserverArg>,
    /// The sensor: the design's realistic model, or ideal (exact samples).
    #[arg(long, value_enum, default_value = "realistic")]
    pub sensor: SensorArg,
    /// Seconds the loop holds the start pose before t = 0, so the controller and observer have learned the holding torque (default: the design's `[control] settle_s`, 0: a cold start with the plant already moving).
    #[arg(long, allow_hyphen_values = true, value_name = "S", value_parser = settle_s)]
    pub settle: Option<f64>,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write CSV and figures into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// A value's name as the command line spells it (`uniform-velocity`,
/// `rbf-smc`), for tables, titles and JSON.
pub fn flag_name<T: clap::ValueEnum>(v: &T) -> String {
    v.to_possible_value()
        .map(|p| p.get_name().to_string())
        .unwrap_or_default()
}

/// A coupled run's fault: KIND:CRANK:FROM_S:FOR_S.
pub fn fault_spec(s: &str) -> Result<hugmb_control::sim::Fault, String> {
    use hugmb_control::sim::{Fault, FaultKind};
    let parts: Vec<&str> = s.split(':').collect();
    let usage = "expected KIND:CRANK:FROM_S:FOR_S with KIND servo-off, sensor-dropout or sensor-stuck, CRANK 1 or 2, FROM_S in [0, 100000] and FOR_S in (0, 100000], e.g. servo-off:1:30:5";
    if parts.len() != 4 {
        return Err(format!("'{s}': {usage}"));
    }
    let kind = match parts[0] {
        "servo-off" => FaultKind::ServoOff,
        "sensor-dropout" => FaultKind::SensorDropout,
        "sensor-stuck" => FaultKind::SensorStuck,
        k => return Err(format!("'{k}' is not a fault: {usage}")),
    };
    let joint = match parts[1] {
        "1" => 0,
        "2" => 1,
        j => return Err(format!("crank '{j}': {usage}")),
    };
    let from = finite(parts[2], 0.0, 1e5, "seconds")?;
    let dur = positive_up_to(parts[3], 1e5, "seconds")?;
    Ok(Fault {
        kind,
        joint,
        from,
        until: from + dur,
    })
}

/// `mode` arguments.
#[derive(Debug, Args)]
pub struct ModeArgs {
    /// The mode.
    #[arg(value_enum)]
    pub mode: ModeArg,
    /// Swing amplitude, deg (default 30; the nine positions use half).
    #[arg(long, allow_hyphen_values = true, default_value = "30", value_parser = amplitude_deg)]
    pub amplitude: f64,
    /// Also emulate the prototype's error sources (simulation, not experiment).
    #[arg(long)]
    pub emulate: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Write CSV and figures into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The closed loop's duration in seconds, (0, 20]: Eq 4-1 (both
/// references) is fitted over 20 s and leaves the safe box beyond.
/// The tracking study's hold before t = 0, s, in [0, 10].
pub fn settle_s(s: &str) -> Result<f64, String> {
    finite(s, 0.0, hugmb_control::sim::MAX_SETTLE_S, "seconds")
}

pub fn duration_s(s: &str) -> Result<f64, String> {
    positive_up_to(s, 20.0, "seconds (Eq 4-1 spans 20 s)")
}

/// Which model's torques to print.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// The paper's decoupled model (misprints fixed; the printed one beside it).
    Paper,
    /// The exact closed-loop model.
    Exact,
    /// Both.
    Both,
}

/// A load in N m, finite, |x| <= 100.
pub fn load_nm(s: &str) -> Result<f64, String> {
    finite(s, -100.0, 100.0, "N m")
}

/// `torque` arguments.
#[derive(Debug, Args)]
pub struct TorqueArgs {
    /// Crank profile.
    #[arg(long, value_enum, default_value = "uniform-velocity")]
    pub profile: ProfileArg,
    /// Which model's torques to list.
    #[arg(long, value_enum, default_value = "both")]
    pub model: ModelArg,
    /// Stroke of P (fixed during the motion), mm.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: f64,
    /// Bow load Mx (conjugate to alpha), N m (the paper: 1.3).
    #[arg(long, default_value = "1.3", allow_hyphen_values = true, value_parser = load_nm)]
    pub mx: f64,
    /// Bow load My (conjugate to beta), N m (the paper: 0.8).
    #[arg(long, default_value = "0.8", allow_hyphen_values = true, value_parser = load_nm)]
    pub my: f64,
    /// Samples along the profile.
    #[arg(long, allow_hyphen_values = true, default_value = "201", value_parser = grid)]
    pub samples: usize,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write CSV and figures into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// A finite number in a range with its ends included or not; every numeric
/// flag goes through here, so the message states exactly the range checked.
fn bounded(
    s: &str,
    lo: f64,
    hi: f64,
    lo_open: bool,
    hi_open: bool,
    unit: &str,
) -> Result<f64, String> {
    // The design file's rule type: one text of a range and one test of it.
    let rule = hugmb_design::validate::Rule {
        key: "",
        lo,
        hi,
        lo_open,
        hi_open,
        why: "",
    };
    let range = rule.range();
    // "expected degrees in [-180, 180]", or "expected [50, 180]" unitless.
    let expected = if unit.is_empty() {
        range
    } else {
        format!("{unit} in {range}")
    };
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number (expected {expected})"))?;
    if !v.is_finite() {
        return Err(format!(
            "'{s}' is not a finite number (expected {expected})"
        ));
    }
    if !rule.admits(v) {
        return Err(format!(
            "{} is out of range (expected {expected})",
            hugmb_design::validate::fmt_value(v)
        ));
    }
    Ok(v)
}

/// A finite number in [lo, hi].
fn finite(s: &str, lo: f64, hi: f64, unit: &str) -> Result<f64, String> {
    bounded(s, lo, hi, false, false, unit)
}

/// An angle in degrees, finite, in [-180, 180].
pub fn angle_deg(s: &str) -> Result<f64, String> {
    finite(s, -180.0, 180.0, "degrees")
}

/// A body rate in deg/s, finite (checked against the speed and length
/// when the case is written).
pub fn rate_deg_s(s: &str) -> Result<f64, String> {
    finite(s, -90.0, 90.0, "deg/s")
}

/// A stroke in millimetres, finite (checked against the design's stroke later).
pub fn stroke_mm(s: &str) -> Result<f64, String> {
    finite(s, -1e3, 1e3, "millimetres")
}

/// A grid size.
pub fn grid(s: &str) -> Result<usize, String> {
    let v: usize = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a whole number (expected 2..=4000)"))?;
    if !(2..=4000).contains(&v) {
        return Err(format!("{v} is out of range (expected 2..=4000)"));
    }
    Ok(v)
}

/// `ik` arguments.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// Bow angle alpha about x0, degrees.
    #[arg(long, allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha: f64,
    /// Bow angle beta about y0, degrees.
    #[arg(long, allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Stroke of the prismatic drive P, mm (inside the design's stroke); when absent, chosen as the vehicle does: 0 (Phase I) if the pose is reachable there, else the stroke nearest 0 that reaches it (Phase II).
    #[arg(long, allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: Option<f64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `fk` arguments.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// Crank angle theta1 of R1, degrees.
    #[arg(long, allow_hyphen_values = true, value_parser = angle_deg)]
    pub theta1: f64,
    /// Crank angle theta2 of R2, degrees.
    #[arg(long, allow_hyphen_values = true, value_parser = angle_deg)]
    pub theta2: f64,
    /// Stroke of P, mm.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// A pose.
#[derive(Debug, Args)]
pub struct PoseArgs {
    /// Bow angle alpha about x0, degrees.
    #[arg(long, allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha: f64,
    /// Bow angle beta about y0, degrees.
    #[arg(long, allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Stroke of P, mm.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `range` arguments.
#[derive(Debug, Args)]
pub struct RangeArgs {
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write CSV and figures into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// `workspace` arguments.
#[derive(Debug, Args)]
pub struct WorkspaceArgs {
    /// Stroke of P for the attitude map, mm.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: f64,
    /// Grid nodes per crank axis of the attitude map.
    #[arg(long, allow_hyphen_values = true, default_value = "201", value_parser = grid)]
    pub grid: usize,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write CSV and figures into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// `design` subcommands.
#[derive(Debug, Subcommand)]
pub enum DesignCommand {
    /// Show the design (lengths by the paper's symbols, derived quantities).
    Show {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Print the whole design file as read, every defaulted key filled
        /// in (TOML).
        #[arg(long, conflicts_with = "json")]
        toml: bool,
    },
    /// Fit S, D0, L1, L3, L4 to a facts file by least squares; print every
    /// fact's residual and the fitted design.
    Fit(FitArgs),
    /// Calibrate a built mechanism: S, D0, L1, L3, L4 and the encoders'
    /// zero offsets from measured poses (CSV: theta1_deg, theta2_deg, s_mm,
    /// alpha_deg, beta_deg), with which parameters the data fix, their
    /// standard errors, and the poses to measure next.
    Calibrate(CalibrateArgs),
    /// Search the 2RSS-PU geometry (S, D0, L1, L3, L4, the stroke) for a bow
    /// that reaches +-B of beta and +-A of alpha with the transmission angle
    /// at least G, fits the bow and keeps the servos within their limit
    /// (particle swarm, seeded); write the design and the Pareto front.
    Optimize(OptimizeArgs),
}

/// `design optimize` arguments.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Symmetric beta reach, degrees.
    #[arg(long = "beta-deg", default_value = "40", allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta_deg: f64,
    /// Symmetric alpha reach, degrees.
    #[arg(long = "alpha-deg", default_value = "20", allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha_deg: f64,
    /// Smallest transmission angle over the used box and stroke, degrees.
    #[arg(long = "gamma-min-deg", default_value = "40", allow_hyphen_values = true, value_parser = angle_deg)]
    pub gamma_min_deg: f64,
    /// Largest stroke of P searched, mm (Phase II; the stroke is symmetric).
    #[arg(long = "stroke-mm", default_value = "10", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub stroke_mm: f64,
    /// Phase I (the bow reaches the goal at s = 0; the design's own stroke is kept) instead of Phase II (with a searched, symmetric stroke up to --stroke-mm).
    #[arg(long = "phase-one")]
    pub phase_one: bool,
    /// The bow's radius and length available to the linkage, mm (RADIUS,LENGTH); default: the design's hull (D/2 and its bow's length).
    #[arg(long = "envelope-mm", value_delimiter = ',', num_args = 2, allow_hyphen_values = true, value_parser = stroke_mm)]
    pub envelope_mm: Option<Vec<f64>>,
    /// What to minimise among the designs that meet the goal.
    #[arg(long, value_enum, default_value = "torque")]
    pub objective: ObjectiveArg,
    /// Particles of the swarm.
    #[arg(long, default_value = "40", value_parser = clap::value_parser!(u32).range(2..=1000))]
    pub particles: u32,
    /// Iterations of the swarm.
    #[arg(long, default_value = "60", value_parser = clap::value_parser!(u64).range(1..=10000))]
    pub iterations: u64,
    /// Seed of the swarm (the same seed gives the same design).
    #[arg(long, default_value = "1")]
    pub seed: u64,
    /// Write the design here (TOML).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Write the Pareto front here (CSV) and its figures beside it (SVG: reach against torque, FILE_3d.svg with the size too).
    #[arg(long, value_name = "FILE")]
    pub pareto: Option<PathBuf>,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// `design optimize --objective`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ObjectiveArg {
    /// The peak static servo torque at the goal's extremes.
    Torque,
    /// The sum of the linkage's lengths.
    Size,
}

/// `design calibrate` arguments.
#[derive(Debug, Args)]
pub struct CalibrateArgs {
    /// Measured poses (CSV with the header theta1_deg,theta2_deg,s_mm,alpha_deg,beta_deg; the cranks as the encoders read them).
    #[arg(long, value_name = "FILE")]
    pub measurements: PathBuf,
    /// Starting design; --design, else the embedded prototype.
    #[arg(long, value_name = "FILE")]
    pub start: Option<PathBuf>,
    /// Hold an unknown at its start value (S_mm, D0_mm, L1_mm, L3_mm, L4_mm, theta1_offset_deg, theta2_offset_deg); repeatable.
    #[arg(long = "fix", value_name = "NAME")]
    pub fix: Vec<String>,
    /// How many poses to suggest measuring next.
    #[arg(long, default_value = "3", value_parser = clap::value_parser!(u32).range(0..=50))]
    pub suggest: u32,
    /// Write the calibrated design here (TOML).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Write the residuals per pose here (CSV) and their figure beside it (SVG).
    #[arg(long, value_name = "FILE")]
    pub residuals: Option<PathBuf>,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// `design fit` arguments.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// Facts file (TOML); the paper's facts (designs/facts.toml) when absent.
    #[arg(long, value_name = "FILE")]
    pub facts: Option<PathBuf>,
    /// Starting design; --design, else the embedded designs/start.toml.
    #[arg(long, value_name = "FILE")]
    pub start: Option<PathBuf>,
    /// Write the fitted design here (TOML) instead of printing it.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// `report` arguments.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Output folder.
    #[arg(long, default_value = "out", value_name = "DIR")]
    pub out: PathBuf,
    /// Grid nodes per crank axis of the attitude map.
    #[arg(long, allow_hyphen_values = true, default_value = "201", value_parser = grid)]
    pub grid: usize,
}

/// Output format of a table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text.
    Text,
    /// JSON.
    Json,
}

/// A mode amplitude in degrees, (0, 60].
pub fn amplitude_deg(s: &str) -> Result<f64, String> {
    positive_up_to(s, 60.0, "degrees")
}

/// A speed in m/s, (0, 3] (the vehicle model's stated range).
pub fn speed_m_s(s: &str) -> Result<f64, String> {
    positive_up_to(s, 3.0, "m/s")
}

/// A CFD case's speed, m/s, (0, 20] (the case writer's range: an STL body
/// may be towed faster than the glider flies).
pub fn cfd_speed_m_s(s: &str) -> Result<f64, String> {
    positive_up_to(s, 20.0, "m/s")
}

/// `hydro` arguments.
#[derive(Debug, Args)]
pub struct HydroArgs {
    /// Flow speed, m/s (the paper's CFD: 0.5).
    #[arg(long, allow_hyphen_values = true, default_value = "0.5", value_parser = speed_m_s)]
    pub speed: f64,
    /// A coefficient table (CSV) to fit instead of the default model.
    #[arg(long, value_name = "FILE")]
    pub table: Option<PathBuf>,
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write the table (CSV) and the Fig 5 figures here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// `cfd` commands: OpenFOAM virtual captive tests.
#[derive(Debug, Subcommand)]
pub enum CfdCommand {
    /// Whether OpenFOAM is found: its version, MPI.
    Check {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Write an OpenFOAM case of the hull with its deflected bow (or of an STL).
    Case(CfdCaseArgs),
    /// Run a written case (mesh, solve until the forces converge, parse the loads).
    Run(CfdRunArgs),
    /// Run or resume a sweep of cases from a manifest (TOML).
    Sweep(CfdSweepArgs),
    /// Collect a sweep's finished cases into a coefficient table (CSV).
    Collect(CfdCollectArgs),
    /// Write a Slurm job array (one case a task, MPI inside) and its collect step.
    Slurm(CfdSlurmArgs),
    /// Grid convergence of three finished cases (fine, medium, coarse): Richardson extrapolation and the GCI (Celik et al. 2008) of each load.
    Gci(CfdGciArgs),
    /// The unsteady path's validation: a 2D circular cylinder in laminar flow on an overset mesh
    /// (overPimpleDyMFoam), run until its shedding is periodic; Strouhal number, mean drag and
    /// lift amplitude against the published values. Resumable: run it again on the same folder.
    Cylinder(CfdCylinderArgs),
    /// The paper's free-running turn (Sect. 2.3): the 2D section with its bow fixed at beta,
    /// released at speed in still water, free in surge, sway and yaw (sixDoFRigidBodyMotion, the
    /// whole mesh moving with it), pushed by a propeller on its axis that holds the speed;
    /// trajectory, heading and the fitted turning radius. Resumable: run it again on the same folder.
    FreeTurn(CfdFreeTurnArgs),
    /// Build the free turn's propeller (the OpenFOAM restraint libhugmbThrust.so) against
    /// OpenFOAM v1912's headers: $FOAM_SRC, --openfoam-src, or Debian's source of the installed
    /// package (fetched once, 45 MB, SHA-256 checked). Prints where it is.
    Plugin(CfdPluginArgs),
    /// The pipeline against a towing tank: the DARPA SUBOFF bare hull (Groves et al. 1989), written
    /// as an STL, read back, meshed and run like the glider at the speeds of Liu & Huang's (1998)
    /// resistance tests; computed drag, C_T and form factor against the measured ones.
    /// Resumable: a finished speed is not run again.
    Suboff(CfdSuboffArgs),
    /// The wall treatment checked where the answer is known: a smooth flat plate (2D, k-omega SST,
    /// the 3D cases' dictionaries) with a resolved wall and both wall functions at the y+ of the
    /// glider's cells (Re 6.7e5) and of SUBOFF's (Re 1.17e7); C_F against the resolved wall and
    /// the turbulent plate lines. Resumable: a finished case is not run again.
    Plate(CfdPlateArgs),
    /// Draw a run 2D section's field (pressure coefficient or speed) as a colour map (SVG),
    /// sampled on a grid (CSV on request); the VTK it reads (foamToVTK) opens in ParaView.
    Field(CfdFieldArgs),
    /// Where a finished steady case's friction acts along the hull: local C_f
    /// and y+ in bins from the nose to the tail (OpenFOAM's wallShearStress on the latest time),
    /// for one case or several side by side (a 3D case against the SUBOFF wedge, say).
    Wall(CfdWallArgs),
    /// Continue a steady 3D case in time (URANS, pimpleFoam) from its latest fields on its own
    /// mesh, and average its loads over the run's last part: whether the steady answer is one
    /// (a case that never met the steady test, a mirror pair whose wake took two states).
    /// Resumable: run it again on the same folder.
    Urans(CfdUransArgs),
}

/// `cfd urans` arguments.
#[derive(Debug, Args)]
pub struct CfdUransArgs {
    /// The steady case to continue (meshed and run, at least one iteration written).
    pub steady: PathBuf,
    /// Simulated time, in body lengths of travel (L / U).
    #[arg(long, default_value = "6", allow_hyphen_values = true, value_parser = travel_l)]
    pub lengths: f64,
    /// The averaging window at the run's end, body lengths of travel (at most --lengths).
    #[arg(long, default_value = "3", allow_hyphen_values = true, value_parser = travel_l)]
    pub average: f64,
    /// The largest Courant number the time step is held at.
    #[arg(long, default_value = "5", allow_hyphen_values = true, value_parser = courant)]
    pub max_co: f64,
    /// PIMPLE outer correctors a time step.
    #[arg(long, default_value = "2", allow_hyphen_values = true, value_parser = outer_correctors)]
    pub outer: u32,
    /// MPI ranks (1: serial).
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// The continuation's folder: written when it holds no case, resumed when it holds one (a
    /// new --lengths or --average lengthens, shortens or re-averages it).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// A run's length in body lengths of travel, (0, 1000].
pub fn travel_l(s: &str) -> Result<f64, String> {
    positive_up_to(s, 1000.0, "(L / U)")
}

/// A Courant number, (0, 20].
pub fn courant(s: &str) -> Result<f64, String> {
    positive_up_to(s, 20.0, "")
}

/// PIMPLE outer correctors, 1..=20.
pub fn outer_correctors(s: &str) -> Result<u32, String> {
    whole(s, 1, 20)
}

/// `cfd suboff` arguments.
#[derive(Debug, Args)]
pub struct CfdSuboffArgs {
    /// Mesh level (draft: a smoke test, not for numbers).
    #[arg(long, value_enum, default_value = "coarse")]
    pub mesh: MeshArg,
    /// Only the measured speed nearest this one, knots (default: every measured speed).
    #[arg(long, allow_hyphen_values = true, value_parser = knots)]
    pub speed_kn: Option<f64>,
    /// Only this free stream (default: all three, decaying, sustained and ambient).
    #[arg(long, value_enum)]
    pub freestream: Option<FreestreamArg>,
    /// The turbulent viscosity's wall condition (Spalding's cases are kept beside nutk's,
    /// `kn5.92-ambient-spalding`, and the record holds both).
    #[arg(long, value_enum, default_value = "nutk")]
    pub wall_function: WallFunctionArg,
    /// MPI ranks (1: serial).
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// Iteration limit of each case.
    #[arg(long, allow_hyphen_values = true, value_parser = iterations)]
    pub max_iter: Option<u32>,
    /// The hull on a 5 deg wedge about its axis with its wall resolved (y+ about 1, blockMesh,
    /// Menter's ambient free stream): the 3D pipeline's mesh and wall function taken out.
    #[arg(long, conflicts_with_all = ["freestream", "np", "max_iter", "wall_function"])]
    pub axisymmetric: bool,
    /// The folder: the STL, one case per speed, suboff-validation.json (suboff-axisymmetric.json).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `cfd plate` arguments.
#[derive(Debug, Args)]
pub struct CfdPlateArgs {
    /// One case only: the Reynolds number on the plate's length, [1e5, 1e9]
    /// (with --y-plus and --wall; default: the whole study).
    #[arg(long, allow_hyphen_values = true, requires_all = ["y_plus", "wall"])]
    pub reynolds: Option<f64>,
    /// One case only: the first cell's y+ aimed at, (0, 500] (at most 2 for a resolved wall).
    #[arg(long, allow_hyphen_values = true, requires_all = ["reynolds", "wall"])]
    pub y_plus: Option<f64>,
    /// One case only: the wall treatment.
    #[arg(long, value_enum, requires_all = ["reynolds", "y_plus"])]
    pub wall: Option<PlateWallArg>,
    /// One case only: the free stream's turbulence.
    #[arg(long, value_enum, default_value = "ambient")]
    pub freestream: FreestreamArg,
    /// The folder: one case each, plate-study.json.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The plate's wall treatment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PlateWallArg {
    /// The boundary layer resolved to the wall (y+ about 1).
    Resolved,
    /// nutkWallFunction, the log law.
    Nutk,
    /// nutUSpaldingWallFunction, Spalding's law.
    Spalding,
}

impl PlateWallArg {
    /// The library's value.
    pub fn value(self) -> hugmb_cfd::plate::PlateWall {
        use hugmb_cfd::plate::PlateWall;
        match self {
            PlateWallArg::Resolved => PlateWall::Resolved,
            PlateWallArg::Nutk => PlateWall::Function(hugmb_cfd::WallFunction::Nutk),
            PlateWallArg::Spalding => PlateWall::Function(hugmb_cfd::WallFunction::Spalding),
        }
    }
}

/// A towed speed in knots, (0, 30].
pub fn knots(s: &str) -> Result<f64, String> {
    positive_up_to(s, 30.0, "knots")
}

/// Which field `cfd field` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FieldArg {
    /// The pressure coefficient (p - p_inf) / (rho U^2 / 2).
    P,
    /// The speed over the free stream, |U| / U.
    U,
}

/// `cfd field` arguments.
#[derive(Debug, Args)]
pub struct CfdFieldArgs {
    /// The case folder (a run 2D section).
    pub dir: PathBuf,
    /// The field.
    #[arg(long, value_enum, default_value = "p")]
    pub field: FieldArg,
    /// The figure (SVG; default DIR/field-p.svg or field-U.svg).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Also write the sampled grid (x_m, y_m, value; empty inside the body).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// The figure's title (default: the folder's name and the time).
    #[arg(long)]
    pub title: Option<String>,
}

/// `cfd wall` arguments.
#[derive(Debug, Args)]
pub struct CfdWallArgs {
    /// Finished steady cases (`cfd case`/`sweep` folders, `cfd suboff` speeds, SUBOFF wedges).
    #[arg(required = true, num_args = 1..)]
    pub dir: Vec<PathBuf>,
    /// Bins along the length.
    #[arg(long, default_value = "20", allow_hyphen_values = true, value_parser = wall_bins)]
    pub bins: usize,
    /// Only these wall patches, comma-separated (the glider's: bow, body, wings, fin; SUBOFF's: hull).
    #[arg(long, value_delimiter = ',')]
    pub patches: Option<Vec<String>>,
    /// Also write wall-profile.csv and wall-friction.svg (every case's C_f) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print JSON (a list of profiles) instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Bins of a wall profile, 2..=200.
pub fn wall_bins(s: &str) -> Result<usize, String> {
    whole(s, 2, 200).map(|v| v as usize)
}

/// A cylinder Reynolds number, [50, 180].
pub fn cylinder_reynolds(s: &str) -> Result<f64, String> {
    finite(s, 50.0, 180.0, "")
}

/// A run's length in diameters of travel, (0, 2000].
pub fn travel_d(s: &str) -> Result<f64, String> {
    positive_up_to(s, 2000.0, "diameters")
}

/// `cfd cylinder` arguments.
#[derive(Debug, Args)]
pub struct CfdCylinderArgs {
    /// Reynolds number U D / nu.
    #[arg(long, default_value = "100", allow_hyphen_values = true, value_parser = cylinder_reynolds)]
    pub re: f64,
    /// Mesh level (draft: a smoke test, not for numbers).
    #[arg(long, value_enum, default_value = "coarse")]
    pub mesh: MeshArg,
    /// Longest run, in diameters of travel (D/U); it stops sooner once periodic.
    #[arg(long, default_value = "300", allow_hyphen_values = true, value_parser = travel_d)]
    pub end: f64,
    /// Run to the end even when the shedding is periodic sooner.
    #[arg(long)]
    pub no_stop: bool,
    /// MPI ranks (1: serial).
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// The case folder: written when it holds no case, resumed when it holds this one.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// What pushes a free-running section.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PropulsionArg {
    /// A propeller on the body axis holding the surge speed.
    Thrust,
    /// None: a coast from the initial speed (the paper's words taken literally).
    None,
}

/// A bow-to-body length ratio L_B / L, (0, 0.5].
pub fn bow_ratio(s: &str) -> Result<f64, String> {
    positive_up_to(s, 0.5, "(L_B / L)")
}

/// A free run's length, s, (0, 3600].
pub fn run_s(s: &str) -> Result<f64, String> {
    positive_up_to(s, 3600.0, "s")
}

/// `cfd free-turn` arguments.
#[derive(Debug, Args)]
pub struct CfdFreeTurnArgs {
    /// The bow's beta, degrees (fixed during the run).
    #[arg(long, default_value = "-30", allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Initial (and held) speed, m/s (the paper's: 0.5).
    #[arg(long, allow_hyphen_values = true, default_value = "0.5", value_parser = speed_m_s)]
    pub speed: f64,
    /// The bow's share of the length, L_B / L (the design's when absent; the paper's Fig 12b varies it).
    #[arg(long, allow_hyphen_values = true, value_parser = bow_ratio)]
    pub bow_ratio: Option<f64>,
    /// Mesh level (draft: a smoke test, not for numbers).
    #[arg(long, value_enum, default_value = "coarse")]
    pub mesh: MeshArg,
    /// What pushes the body.
    #[arg(long, value_enum, default_value = "thrust")]
    pub propulsion: PropulsionArg,
    /// Longest run, s of flow time; it stops sooner once its last three whole turns agree.
    #[arg(long, default_value = "120", allow_hyphen_values = true, value_parser = run_s)]
    pub end: f64,
    /// Run to the end even when two whole turns agree sooner.
    #[arg(long)]
    pub no_stop: bool,
    /// Write the case and a Slurm job for it (DIR/job.sh) instead of running it here.
    #[arg(long)]
    pub slurm: bool,
    /// MPI ranks (1: serial).
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// OpenFOAM v1912 src/ folder with headers, for building the propeller plugin.
    #[arg(long, value_name = "DIR")]
    pub openfoam_src: Option<PathBuf>,
    /// The case folder: written when it holds no case, resumed when it holds this one.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `cfd plugin` arguments.
#[derive(Debug, Args)]
pub struct CfdPluginArgs {
    /// OpenFOAM v1912 src/ folder with headers (default: $FOAM_SRC, else Debian's source).
    #[arg(long, value_name = "DIR")]
    pub openfoam_src: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// A kinematic viscosity in m^2/s.
pub fn viscosity(s: &str) -> Result<f64, String> {
    finite(s, 1e-8, 1e-3, "m^2/s")
}

/// A density in kg/m^3.
pub fn density(s: &str) -> Result<f64, String> {
    finite(s, 100.0, 3000.0, "kg/m^3")
}

/// A positive length or area.
pub fn positive(s: &str) -> Result<f64, String> {
    positive_up_to(s, 1e3, "a number")
}
/// A whole number in [lo, hi].
fn whole(s: &str, lo: u32, hi: u32) -> Result<u32, String> {
    let v: u32 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a whole number (expected {lo}..={hi})"))?;
    if !(lo..=hi).contains(&v) {
        return Err(format!("{v} is out of range (expected {lo}..={hi})"));
    }
    Ok(v)
}

/// An MPI rank count.
pub fn ranks(s: &str) -> Result<u32, String> {
    whole(s, 1, 1024)
}

/// An iteration count.
pub fn iterations(s: &str) -> Result<u32, String> {
    whole(s, 10, 100_000)
}

/// A mesh level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MeshArg {
    /// A quick look: background L/4, body level 3, one layer (not for numbers).
    Draft,
    /// Background cell L/4 (about 1.5e5 cells).
    Coarse,
    /// Background cell L/(4 sqrt 2).
    Medium,
    /// Background cell L/8.
    Fine,
}

/// The free stream's turbulence on its way to the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FreestreamArg {
    /// As k-omega SST lets the inlet's 1 % decay (the committed tables' cases).
    Decaying,
    /// Held at the inlet's value up to the body (Spalart & Rumsey 2007, decayControl).
    Sustained,
    /// Menter's (1994) ambient values, omega = 5 U / L and nu_t / nu = 10, held up to the body.
    Ambient,
}

impl FreestreamArg {
    /// The library's value.
    pub fn value(self) -> hugmb_cfd::Freestream {
        match self {
            FreestreamArg::Decaying => hugmb_cfd::Freestream::Decaying,
            FreestreamArg::Sustained => hugmb_cfd::Freestream::Sustained,
            FreestreamArg::Ambient => hugmb_cfd::Freestream::Ambient,
        }
    }
}

/// The turbulent viscosity's wall condition.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WallFunctionArg {
    /// nutkWallFunction, the log law (the committed tables' cases).
    Nutk,
    /// nutUSpaldingWallFunction, one law through the sublayer, buffer and log layers.
    Spalding,
}

impl WallFunctionArg {
    /// The library's value.
    pub fn value(self) -> hugmb_cfd::WallFunction {
        match self {
            WallFunctionArg::Nutk => hugmb_cfd::WallFunction::Nutk,
            WallFunctionArg::Spalding => hugmb_cfd::WallFunction::Spalding,
        }
    }
}

/// Where the background lattice lies across the hull's plane of symmetry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum LatticeArg {
    /// Shifted 0.3 cell off the axis in y and z (the committed tables' cases).
    Offset,
    /// Symmetric about y = 0, so a case at -beta meshes as the mirror of +beta.
    Mirror,
}

/// The modelling and meshing choices of a case, a sweep or a Slurm export
/// (the defaults are the committed cases').
#[derive(Debug, Args)]
pub struct CfdModelArgs {
    /// The free stream's turbulence on its way to the body.
    #[arg(long, value_enum, default_value = "decaying")]
    pub freestream: FreestreamArg,
    /// The turbulent viscosity's wall condition.
    #[arg(long, value_enum, default_value = "nutk")]
    pub wall_function: WallFunctionArg,
    /// The background lattice across the plane of symmetry (y = 0).
    #[arg(long, value_enum, default_value = "offset")]
    pub lattice: LatticeArg,
}

impl CfdModelArgs {
    /// The library's values: (free stream, wall function, lattice).
    pub fn values(
        &self,
    ) -> (
        hugmb_cfd::Freestream,
        hugmb_cfd::WallFunction,
        hugmb_cfd::Lattice,
    ) {
        let lattice = match self.lattice {
            LatticeArg::Offset => hugmb_cfd::Lattice::Offset,
            LatticeArg::Mirror => hugmb_cfd::Lattice::Mirror,
        };
        (self.freestream.value(), self.wall_function.value(), lattice)
    }
}

/// `cfd case` arguments.
#[derive(Debug, Args)]
pub struct CfdCaseArgs {
    /// The turbulence modelling choices.
    #[command(flatten)]
    pub model: CfdModelArgs,
    /// Bow angle alpha, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub alpha: f64,
    /// Bow angle beta, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub beta: f64,
    /// Stroke of P, mm.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = stroke_mm)]
    pub s: f64,
    /// Angle of attack, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub aoa: f64,
    /// Sideslip, degrees.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = angle_deg)]
    pub sideslip: f64,
    /// The body's pitch rate q, deg/s: a rotating-arm case (SRFSimpleFoam)
    /// when it or the yaw rate is not zero; |rate| L / V at most 0.5.
    #[arg(long = "pitch-rate", default_value = "0", allow_hyphen_values = true, value_parser = rate_deg_s)]
    pub pitch_rate: f64,
    /// The body's yaw rate r, deg/s (a rotating-arm case).
    #[arg(long = "yaw-rate", default_value = "0", allow_hyphen_values = true, value_parser = rate_deg_s)]
    pub yaw_rate: f64,
    /// Speed through the water, m/s (the paper's CFD: 0.5).
    #[arg(long, allow_hyphen_values = true, default_value = "0.5", value_parser = cfd_speed_m_s)]
    pub speed: f64,
    /// Mesh level.
    #[arg(long, value_enum, default_value = "coarse")]
    pub mesh: MeshArg,
    /// Water density, kg/m^3 (default: the design's).
    #[arg(long, allow_hyphen_values = true, value_parser = density)]
    pub rho: Option<f64>,
    /// Kinematic viscosity, m^2/s (default: 1.19e-6, sea water at 15 C).
    #[arg(long, allow_hyphen_values = true, value_parser = viscosity)]
    pub nu: Option<f64>,
    /// A closed ASCII STL in metres (nose at the origin, axis along x) instead of the design's hull.
    #[arg(long, value_name = "FILE", requires_all = ["length_m", "ref_area_m2"], conflicts_with = "section")]
    pub stl: Option<PathBuf>,
    /// The hull's 2D section in the plane of beta (the paper's Sect. 2.2-2.3 plane):
    /// bow, body and wings cut through the axis, loads per metre of span; --aoa, --alpha,
    /// --s and --pitch-rate stay 0.
    #[arg(long)]
    pub section: bool,
    /// The STL body's reference length, m.
    #[arg(long, allow_hyphen_values = true, value_parser = positive)]
    pub length_m: Option<f64>,
    /// The STL body's reference area, m^2.
    #[arg(long, allow_hyphen_values = true, value_parser = positive)]
    pub ref_area_m2: Option<f64>,
    /// MPI ranks the case is prepared for.
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// Iteration limit.
    #[arg(long, allow_hyphen_values = true, default_value = "1500", value_parser = iterations)]
    pub max_iter: u32,
    /// The case folder to write.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `cfd run` arguments.
#[derive(Debug, Args)]
pub struct CfdRunArgs {
    /// The case folder (written by `hugmb cfd case`).
    pub dir: PathBuf,
    /// MPI ranks (1: serial).
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// Iteration limit (default: the case's).
    #[arg(long, allow_hyphen_values = true, value_parser = iterations)]
    pub max_iter: Option<u32>,
    /// The convergence test.
    #[command(flatten)]
    pub test: CfdConvergenceArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// A steady run's convergence test (hugmb-cfd's runner).
#[derive(Debug, Args)]
pub struct CfdConvergenceArgs {
    /// Convergence window, iterations: every load's range over the last WINDOW
    /// iterations must be within TOL of its scale.
    #[arg(long, allow_hyphen_values = true, default_value = "100", value_parser = window_iterations)]
    pub window: usize,
    /// Relative tolerance over the window (until session 11 the default was 0.5 % over 50
    /// iterations; a sweep asked for a stricter test than its finished cases were judged by
    /// continues them).
    #[arg(long, allow_hyphen_values = true, default_value = "0.001", value_parser = tolerance)]
    pub tol: f64,
}

/// A convergence window, 2..=10000 iterations.
pub fn window_iterations(s: &str) -> Result<usize, String> {
    whole(s, 2, 10_000).map(|v| v as usize)
}

/// A relative tolerance in (0, 1).
pub fn tolerance(s: &str) -> Result<f64, String> {
    bounded(s, 0.0, 1.0, true, true, "")
}

/// `cfd sweep` arguments.
#[derive(Debug, Args)]
pub struct CfdSweepArgs {
    /// The manifest (TOML).
    pub manifest: PathBuf,
    /// The turbulence modelling choices.
    #[command(flatten)]
    pub model: CfdModelArgs,
    /// The sweep folder (cases/ inside; resumable).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Cases (mesh groups) at once.
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub jobs: u32,
    /// MPI ranks per case.
    #[arg(long, allow_hyphen_values = true, default_value = "1", value_parser = ranks)]
    pub np: u32,
    /// Retry cases that failed before.
    #[arg(long)]
    pub retry_failed: bool,
    /// The convergence test.
    #[command(flatten)]
    pub test: CfdConvergenceArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `cfd collect` arguments.
#[derive(Debug, Args)]
pub struct CfdCollectArgs {
    /// The sweep folders (one table of all their finished cases).
    #[arg(required = true, num_args = 1..)]
    pub dir: Vec<PathBuf>,
    /// Make mirror pairs (beta, sideslip, yaw rate of both signs) exactly symmetric,
    /// removing the mesh's asymmetry (the vehicle's table is written so).
    #[arg(long)]
    pub symmetrize: bool,
    /// Add the mirror image of each row that has none (beta, sideslip, yaw
    /// rate of the other sign; the hull is symmetric): completes a grid whose
    /// mirror poses the mechanism cannot reach (beta = +30 deg).
    #[arg(long)]
    pub mirror: bool,
    /// The table to write (CSV).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// `cfd gci` arguments.
#[derive(Debug, Args)]
pub struct CfdGciArgs {
    /// The finest mesh's case folder (with its result.json).
    pub fine: PathBuf,
    /// The medium mesh's case folder.
    pub medium: PathBuf,
    /// The coarsest mesh's case folder.
    pub coarse: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `cfd slurm` arguments.
#[derive(Debug, Args)]
pub struct CfdSlurmArgs {
    /// The manifest (TOML).
    pub manifest: PathBuf,
    /// The turbulence modelling choices.
    #[command(flatten)]
    pub model: CfdModelArgs,
    /// The folder to write the job array into.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// MPI ranks per case.
    #[arg(long, allow_hyphen_values = true, default_value = "4", value_parser = ranks)]
    pub np: u32,
}

#[cfg(test)]
mod tests {
    use super::*;

    type Parser = fn(&str) -> Result<f64, String>;

    /// Every numeric flag's message states exactly the range it checks: the
    /// range is read back from the message of a value far outside, and its
    /// ends are accepted when closed and refused when open, with values
    /// just beyond them refused.
    #[test]
    fn every_flag_range_in_the_message_is_the_one_checked() {
        let parsers: [(&str, Parser); 15] = [
            ("heave_m_s", heave_m_s),
            ("sim_duration_s", sim_duration_s),
            ("dt_s", dt_s),
            ("depth_m", depth_m),
            ("trim_kg", trim_kg),
            ("noise_m", noise_m),
            ("duration_s", duration_s),
            ("load_nm", load_nm),
            ("angle_deg", angle_deg),
            ("stroke_mm", stroke_mm),
            ("amplitude_deg", amplitude_deg),
            ("speed_m_s", speed_m_s),
            ("viscosity", viscosity),
            ("density", density),
            ("positive", positive),
        ];
        for (name, p) in parsers {
            let msg = p("1e30").unwrap_err();
            let open = msg.rfind(['[', '(']).unwrap();
            let close = msg[open..].find([']', ')']).unwrap() + open;
            let inner = &msg[open + 1..close];
            let (lo, hi) = inner.split_once(", ").unwrap();
            let (lo, hi): (f64, f64) = (lo.parse().unwrap(), hi.parse().unwrap());
            let lo_open = msg.as_bytes()[open] == b'(';
            let hi_open = msg.as_bytes()[close] == b')';
            assert_eq!(p(&lo.to_string()).is_ok(), !lo_open, "{name}: {msg}");
            assert_eq!(p(&hi.to_string()).is_ok(), !hi_open, "{name}: {msg}");
            let eps = |x: f64| x.abs().max(1e-300) * 1e-9;
            assert!(p(&(lo - eps(lo)).to_string()).is_err(), "{name} below {lo}");
            assert!(p(&(hi + eps(hi)).to_string()).is_err(), "{name} above {hi}");
            let mid = if lo_open || hi_open {
                0.5 * (lo + hi)
            } else {
                lo
            };
            assert!(p(&mid.to_string()).is_ok(), "{name} at {mid}");
            for bad in ["nan", "inf", "-inf", "x", ""] {
                let e = p(bad).unwrap_err();
                assert!(e.contains(inner), "{name}({bad:?}): {e} lacks {inner}");
            }
        }
    }
}
