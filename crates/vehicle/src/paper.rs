//! The paper's vehicle-level numbers, copied with their sections
//! (../shared/reference/paper-figures.toml, `[turning]` and `[vehicle]`),
//! for the comparisons the CLI and the report print. They are facts to
//! compare with, never inputs of the model.

/// Minimum turning radius at beta = -30 deg and 0.5 m/s, m (Sect. 2.3, Fig 11).
pub const TURN_RADIUS_M: f64 = 3.616;
/// The same in body lengths (Sect. 2.3).
pub const TURN_RADIUS_BL: f64 = 2.26;
/// The bow angle of that turn, deg (Sect. 2.3).
pub const TURN_BETA_DEG: f64 = -30.0;
/// The speed of that turn, m/s (Sect. 2.3).
pub const TURN_SPEED_M_S: f64 = 0.5;
/// Turning radius with a bow of 1/4 of the length, m (Sect. 2.3, Fig 12b).
pub const BOW_RATIO_RADIUS_M: f64 = 0.392;
/// The same in body lengths (Sect. 6 (1)).
pub const BOW_RATIO_RADIUS_BL: f64 = 0.245;
/// The bow-to-body ratio of that turn (Sect. 2.3).
pub const BOW_RATIO_AT_MIN: f64 = 0.25;
/// Largest glide pitch without the bow, deg (Sect. 5).
pub const MAX_PITCH_WITHOUT_BOW_DEG: f64 = 43.8;
/// Largest glide pitch with the bow, deg (Sect. 5).
pub const MAX_PITCH_WITH_BOW_DEG: f64 = 61.3;
/// Depth-hold band, m (Sect. 5).
pub const DEPTH_BAND_M: f64 = 0.1;
/// Depth-hold duration, s (Sect. 5).
pub const DEPTH_HOLD_S: f64 = 1200.0;
