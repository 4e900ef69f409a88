//! Knot parametrization from the geodesic distance (Sec. 4.5, after Yuksel et al. 2009).
//!
//! Knot spacing `t_i+1 − t_i ∝ dist(c_i, c_i+1)^α` with α = 0 (uniform),
//! ½ (centripetal) or 1 (chordal), scaled so that the knots run from `first`
//! to `last`. The values are exact (the authors' "Redistribute Frames" operator
//! truncates them to integer frames; we do not).

use crate::camera::Camera;
use crate::geodesic::distance;
use crate::user_error::UserError;

/// Knot parametrization of a Catmull-Rom spline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Parametrization {
    Uniform,
    Centripetal,
    Chordal,
}

impl Parametrization {
    /// The exponent α of the knot spacing.
    #[must_use]
    pub fn alpha(self) -> f64 {
        match self {
            Self::Uniform => 0.0,
            Self::Centripetal => 0.5,
            Self::Chordal => 1.0,
        }
    }
}

/// Why knots cannot be formed.
#[derive(Clone, Debug, PartialEq)]
pub enum KnotError {
    TooFewKeys,
    /// Keyframes `i` and `i + 1` are the same camera, so they would share a knot.
    IdenticalNeighbours(usize),
    /// Keyframes `i` and `i + 1` are so close, against the rest of the path,
    /// that their knots would round to the same time.
    TooClose(usize),
}


impl From<&KnotError> for UserError {
    fn from(e: &KnotError) -> Self {
        match *e {
            KnotError::TooFewKeys => Self::new("at least two keyframes are needed to space times"),
            KnotError::IdenticalNeighbours(i) => Self::about(
                &[i, i + 1],
                "keyframes {0} and {1} are the same camera; centripetal or chordal spacing needs distinct neighbours",
            ),
            KnotError::TooClose(i) => Self::about(
                &[i, i + 1],
                "keyframes {0} and {1} are too close against the rest of the path to get distinct times by distance",
            ),
        }
    }
}

impl std::fmt::Display for KnotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        UserError::from(self).fmt(f)
    }
}

/// Knots with spacing `∝ dist^alpha` (geodesic distance for `rho`), from `first` to `last`.
///
/// # Errors
/// Fewer than two keys, two neighbours at distance 0 with `alpha > 0`, or
/// spacings so uneven that two knots would round to the same time.
pub fn parametrized_knots(keys: &[Camera], alpha: f64, first: f64, last: f64, rho: f64) -> Result<Vec<f64>, KnotError> {
    if keys.len() < 2 {
        return Err(KnotError::TooFewKeys);
    }
    let mut spacing = Vec::with_capacity(keys.len() - 1);
    for (i, pair) in keys.windows(2).enumerate() {
        let d = distance(&pair[0], &pair[1], rho);
        let w = if alpha == 0.0 { 1.0 } else { d.powf(alpha) };
        if !(w > 0.0 && w.is_finite()) {
            return Err(KnotError::IdenticalNeighbours(i));
        }
        spacing.push(w);
    }
    let total: f64 = spacing.iter().sum();
    let mut knots = Vec::with_capacity(keys.len());
    let mut acc = 0.0;
    knots.push(first);
    for w in &spacing[..spacing.len() - 1] {
        acc += w;
        knots.push(first + (last - first) * (acc / total));
    }
    knots.push(last);
    match knots.windows(2).position(|w| !(w[0] < w[1])) {
        Some(i) => Err(KnotError::TooClose(i)),
        None => Ok(knots),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::PAPER_RHO;
    use glam::{DQuat, DVec3};

    fn cam(x: f64, s: f64) -> Camera {
        Camera { m: DVec3::new(x, 0.0, 0.0), s, q: DQuat::IDENTITY }
    }

    #[test]
    fn uniform_spacing_is_even() {
        let k = [cam(0.0, 1.0), cam(10.0, 1.0), cam(11.0, 1.0)];
        let knots = parametrized_knots(&k, 0.0, 0.0, 10.0, PAPER_RHO).unwrap();
        assert_eq!(knots, vec![0.0, 5.0, 10.0]);
    }

    #[test]
    fn chordal_spacing_follows_the_distance() {
        // Pure zooms: distances |ln(s ratio)|/2 = ln(100)/2 and ln(10)/2, ratio 2:1.
        let k = [cam(0.0, 1.0), cam(0.0, 100.0), cam(0.0, 1000.0)];
        let knots = parametrized_knots(&k, 1.0, 0.0, 3.0, PAPER_RHO).unwrap();
        assert!((knots[1] - 2.0).abs() < 1e-14, "{knots:?}");
        assert_eq!(knots[2], 3.0);
    }

    #[test]
    fn identical_neighbours_are_reported() {
        let k = [cam(0.0, 1.0), cam(0.0, 1.0), cam(1.0, 1.0)];
        assert_eq!(parametrized_knots(&k, 0.5, 0.0, 1.0, PAPER_RHO), Err(KnotError::IdenticalNeighbours(0)));
        assert!(parametrized_knots(&k, 0.0, 0.0, 1.0, PAPER_RHO).is_ok());
    }

    #[test]
    fn knots_that_would_coincide_are_reported() {
        // Zooms: distance 1e-16 between two of them against 6.9 on either side,
        // so the knot step next to 0.5 is below one ulp.
        let k = [cam(0.0, 1.0), cam(0.0, 1e6), cam(0.0, 1e6 * (1.0 + f64::EPSILON)), cam(0.0, 1e12)];
        let e = parametrized_knots(&k, 1.0, 0.0, 1.0, PAPER_RHO).unwrap_err();
        assert_eq!(e, KnotError::TooClose(1));
        assert!(e.to_string().starts_with("keyframes 2 and 3 are too close"), "{e}");
    }
}
