//! OptFlowCam camera-space math: the closed-form geodesics of the simplified 7D
//! camera space and the geodesic Catmull-Rom spline of Piotrowski, Motejat,
//! Rössl & Theisel, *OptFlowCam*, CGF 43(2), 2024 (Sections 4–5, Appendix A),
//! plus the comparison methods of Sec. 6, gap repair, and image-flow speed.
//!
//! Conventions (handedness, view direction, `f`, quaternion order) are stated
//! once in [`camera`]. Everything is `f64` and scale invariant: there are no
//! absolute thresholds in scene units.
//!
//! The wasm-bindgen API (the path and fit handles, flat `Float64Array`s) is
//! the crate `optflowcam-core-wasm` (core-wasm/); this crate has no
//! wasm-bindgen in its dependency tree.

mod arc_length;
mod baselines;
pub mod camera;
mod fit;
mod gaps;
mod geodesic;
mod lane_math;
mod lanes;
mod lens;
pub mod input;
mod knots;
mod limits;
mod log_geodesic;
mod orbit;
mod pair_pyramid;
mod path;
mod rotation;
mod speed;
mod spline;
mod user_error;
mod zoom_pan;

pub use arc_length::{measure_arc_length, ArcLengthTable, BASE_INTERVALS, MAX_NODES, MAX_REFINE_ROUNDS, MAX_REFINE_SPLIT, REFINE_SPEED_RATIO};
pub use baselines::{linear_eye_poi, transformation, EuclideanCatmullRom};
pub use camera::{focal_from_vfov, rotation_error, Camera};
pub use fit::{deviation, fit_keyframes, Fit, FitOptions, Key, RecordedCamera, DEFAULT_TOLERANCE};
pub use gaps::search::{scan_steps, segment_gap_times, MAX_SCAN_STEPS, MIN_SCAN_STEPS, SCAN_STEP_TURN};
pub use gaps::{find_gaps, repair_gaps, repair_spline_gaps, segment_gaps, Gap, GapCache, GapLevel, Insertion, Repair, Side};
pub use geodesic::{distance, Geodesic, PAPER_RHO};
pub use knots::{parametrized_knots, KnotError, Parametrization};
pub use limits::{knot_ratio, out_of_range, KNOT_RATIO_LIMIT};
pub use orbit::{orbit, orbit_deviation, Orbit, OrbitKey, OrbitSpec, MAX_ORBIT_KEYS, MAX_ZOOM_FACTOR, MIN_KEYS_PER_TURN, SAMPLES_PER_SEGMENT};
pub use path::{CameraPath, Change, Method, PathPoint, UserKey, SAMPLE_STRIDE};
pub use rotation::{angle_between, RotationGeodesic};
pub use speed::{speed_at, speed_of_samples, step_length};
pub use spline::{CatmullRom, Pyramid};
pub use user_error::UserError;
pub use zoom_pan::ZoomPanParameters;
