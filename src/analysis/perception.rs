//! The perceptual model: a centre–surround (lateral-inhibition) filter over a luminance
//! profile, predicting the light and dark bands a viewer sees where the luminance has a step
//! or a kink (Mach bands), and the Weber fraction at which they become visible.
//!
//! In: a luminance profile (linear luminance per pixel along a line). Out: the [`Dog`]
//! response and perceived profile; [`Band`]s with their Weber contrast.
//! Invariant: the kernels have unit sum, so a constant or linear profile has zero response
//! away from the clamped ends; only steps and changes of slope respond.

use serde::Serialize;

/// The Weber fraction `ΔL / L` at which a band becomes visible (about 1–2 % for luminance
/// steps in photopic vision; we take 2 %).
pub const WEBER_FRACTION: f64 = 0.02;
/// Luminance below which contrasts are taken against this floor (no division by black).
pub const LUMINANCE_FLOOR: f64 = 0.01;

/// A band the centre–surround model predicts near an edge.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Band {
    /// Where its extreme lies along the line.
    pub position: usize,
    /// Brighter (> 0) or darker (< 0) than the luminance there: the DoG response over it.
    pub contrast: f64,
}

impl Band {
    pub fn is_light(&self) -> bool {
        self.contrast > 0.0
    }
    pub fn is_visible(&self) -> bool {
        self.contrast.abs() >= WEBER_FRACTION
    }
}

/// A difference-of-Gaussians centre–surround filter (lateral inhibition), in pixels.
///
/// `response = G(σ_c) * L − G(σ_s) * L` (both kernels of unit sum, so a constant or a linear
/// ramp gives 0 away from the ends); the perceived profile is `L + gain · response`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Dog {
    pub centre_sigma: f64,
    pub surround_sigma: f64,
    pub gain: f64,
}

impl Dog {
    /// σ_c = 1 px, σ_s = 4 px, gain 1: with a pixel about 1 arcminute (a 480-pixel image at
    /// arm's length), the centre and surround of foveal ganglion receptive fields.
    pub const STANDARD: Dog = Dog {
        centre_sigma: 1.0,
        surround_sigma: 4.0,
        gain: 1.0,
    };

    /// The centre–surround response along `values` (ends clamped).
    pub fn response(&self, values: &[f64]) -> Vec<f64> {
        let centre = blur(values, self.centre_sigma);
        let surround = blur(values, self.surround_sigma);
        centre.iter().zip(&surround).map(|(c, s)| c - s).collect()
    }

    /// The predicted perceived profile `L + gain · response`.
    pub fn perceived(&self, values: &[f64]) -> Vec<f64> {
        let r = self.response(values);
        values.iter().zip(&r).map(|(v, r)| v + self.gain * r).collect()
    }
}

/// Gaussian blur with unit-sum weights, radius 3σ, ends clamped.
fn blur(values: &[f64], sigma: f64) -> Vec<f64> {
    let n = values.len();
    if n == 0 || sigma <= 0.0 || !sigma.is_finite() {
        return values.to_vec();
    }
    let radius = (3.0 * sigma).ceil().min(n as f64 * 4.0) as isize;
    let weights: Vec<f64> = (-radius..=radius)
        .map(|k| (-(k * k) as f64 / (2.0 * sigma * sigma)).exp())
        .collect();
    let total: f64 = weights.iter().sum();
    (0..n as isize)
        .map(|i| {
            let sum: f64 = (-radius..=radius)
                .zip(&weights)
                .map(|(k, w)| w * values[(i + k).clamp(0, n as isize - 1) as usize])
                .sum();
            sum / total
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dog_of_a_ramp_is_zero_and_a_ramp_meeting_a_plateau_shows_a_light_band_at_the_knee() {
        let ramp: Vec<f64> = (0..40).map(|i| 0.1 + 0.01 * i as f64).collect();
        let r = Dog::STANDARD.response(&ramp);
        assert!(r[15..25].iter().all(|v| v.abs() < 1e-12));
        // A ramp rising into a plateau: the light Mach band sits at the upper knee.
        let roof: Vec<f64> = (0..40).map(|i| 0.1 + 0.01 * (i.min(20)) as f64).collect();
        let r = Dog::STANDARD.response(&roof);
        // (Away from the clamped low end, which has a dark band of its own.)
        let (at, peak) = r
            .iter()
            .enumerate()
            .skip(12)
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .unwrap();
        assert!(
            (18..=22).contains(&at) && *peak > WEBER_FRACTION * roof[at],
            "{at} {peak}"
        );
    }
}
