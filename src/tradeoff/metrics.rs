//! Error of an image against a reference, over the pixels both cover.
//!
//! In: two framebuffers of the same size. Out: [`ErrorMetrics`]: the RMS and the largest
//! absolute difference of the colour channels, and the share of pixels "off by more than
//! 1/255", plus how many pixels were compared and how many only one image covers.
//!
//! Definitions (colours are clamped to [0, 1] first, as a display shows them):
//! - RMS = sqrt(Σ (a − b)² / (3 · compared)) over the three channels of every compared pixel;
//! - max = max |a − b| over the same channels;
//! - off share = the fraction of compared pixels where some channel's 8-bit value
//!   (`round(255 · clamp(c))`) differs by more than one level, i.e. by at least
//!   [`OFF_THRESHOLD_LEVELS`] of 255: a difference of exactly one level is rounding, not error.
//!
//! - interior RMS = the RMS over the compared pixels whose 3 × 3 neighbourhood in the
//!   reference is covered by one object: silhouettes left out, where the polygonal outline and
//!   the true one can see different surfaces (a whole colour of difference in a few pixels).
//!
//! [`pixel_errors`] gives the same differences per pixel (the error map of `shadelab serve`).
//!
//! Pure: reads the buffers, never renders.

use crate::framebuffer::{Framebuffer, to_8bit};
use serde::Serialize;

/// A pixel is off when some channel differs by at least this many 8-bit levels (more than 1/255).
pub const OFF_THRESHOLD_LEVELS: u8 = 2;

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ErrorMetrics {
    /// Root mean square channel difference, clamped linear colours.
    pub rms: f64,
    /// Largest absolute channel difference, clamped linear colours.
    pub max_abs: f64,
    /// Share (0..1) of compared pixels off by more than 1/255 in 8-bit terms.
    pub off_share: f64,
    /// Pixels both images cover.
    pub compared: u64,
    /// Pixels only one of the two covers (silhouette differences; not in the figures above).
    pub coverage_mismatch: u64,
    /// RMS over the compared pixels away from the reference's silhouettes; `None` if none.
    pub rms_interior: Option<f64>,
    /// How many compared pixels are away from the reference's silhouettes.
    pub interior: u64,
}

/// Whether the 3 × 3 neighbourhood of `(x, y)` lies in the image and is covered by the same
/// object (polygon id) in `fb`.
fn is_interior(fb: &Framebuffer, x: u32, y: u32) -> bool {
    let id = fb.polygons.get(x, y);
    let (w, h) = (fb.width() as i64, fb.height() as i64);
    (-1..=1).all(|dy: i64| {
        (-1..=1).all(|dx: i64| {
            let (nx, ny) = (x as i64 + dx, y as i64 + dy);
            (0..w).contains(&nx) && (0..h).contains(&ny) && fb.polygons.get(nx as u32, ny as u32) == id
        })
    })
}

/// The error of `image` against `reference`; `None` when the sizes differ or no pixel is
/// covered by both.
pub fn error_metrics(reference: &Framebuffer, image: &Framebuffer) -> Option<ErrorMetrics> {
    if reference.width() != image.width() || reference.height() != image.height() {
        return None;
    }
    let (mut sum, mut max_abs, mut off, mut compared, mut mismatch) = (0.0, 0.0f64, 0u64, 0u64, 0u64);
    let (mut interior_sum, mut interior) = (0.0, 0u64);
    for y in 0..image.height() {
        for x in 0..image.width() {
            match (reference.is_covered(x, y), image.is_covered(x, y)) {
                (true, true) => {}
                (false, false) => continue,
                _ => {
                    mismatch += 1;
                    continue;
                }
            }
            compared += 1;
            let (a, b) = (reference.get(x, y).channels(), image.get(x, y).channels());
            let (mut pixel_off, mut pixel_sum) = (false, 0.0);
            for (p, q) in a.iter().zip(b) {
                let d = (p.clamp(0.0, 1.0) - q.clamp(0.0, 1.0)).abs();
                pixel_sum += d * d;
                max_abs = max_abs.max(d);
                pixel_off |= to_8bit(*p).abs_diff(to_8bit(q)) >= OFF_THRESHOLD_LEVELS;
            }
            sum += pixel_sum;
            off += pixel_off as u64;
            if is_interior(reference, x, y) {
                interior_sum += pixel_sum;
                interior += 1;
            }
        }
    }
    (compared > 0).then(|| ErrorMetrics {
        rms: (sum / (3 * compared) as f64).sqrt(),
        max_abs,
        off_share: off as f64 / compared as f64,
        compared,
        coverage_mismatch: mismatch,
        rms_interior: (interior > 0).then(|| (interior_sum / (3 * interior) as f64).sqrt()),
        interior,
    })
}

/// One pixel of an image against the reference, by the definitions above.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PixelError {
    /// Neither image covers the pixel.
    Uncovered,
    /// Only one of the two covers it (a silhouette difference).
    Mismatch,
    /// Both cover it: the largest absolute channel difference of the clamped colours.
    Error(f64),
}

/// Per pixel, row-major: what [`error_metrics`] sums (its `max_abs` is the largest
/// [`PixelError::Error`]); `None` when the sizes differ.
pub fn pixel_errors(reference: &Framebuffer, image: &Framebuffer) -> Option<Vec<PixelError>> {
    if reference.width() != image.width() || reference.height() != image.height() {
        return None;
    }
    let pixel = |x: u32, y: u32| match (reference.is_covered(x, y), image.is_covered(x, y)) {
        (false, false) => PixelError::Uncovered,
        (true, true) => {
            let (a, b) = (reference.get(x, y).channels(), image.get(x, y).channels());
            let d = a
                .iter()
                .zip(b)
                .map(|(p, q)| (p.clamp(0.0, 1.0) - q.clamp(0.0, 1.0)).abs())
                .fold(0.0, f64::max);
            PixelError::Error(d)
        }
        _ => PixelError::Mismatch,
    };
    Some(
        (0..image.height())
            .flat_map(|y| (0..image.width()).map(move |x| (x, y)))
            .map(|(x, y)| pixel(x, y))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Rgb;
    use crate::raster::Target;

    /// A `w × h` framebuffer, every pixel covered by polygon 0 with colour `c`.
    fn filled(w: u32, h: u32, c: Rgb<f64>) -> Framebuffer {
        let mut fb = Framebuffer::new(Target::new(w, h).unwrap(), Rgb::grey(0.0));
        for y in 0..h {
            for x in 0..w {
                fb.polygons.set(x, y, 0);
                let i = fb.index(x, y);
                fb.colour[i] = c;
            }
        }
        fb
    }

    #[test]
    fn an_image_has_no_error_against_itself() {
        let fb = filled(4, 3, Rgb::new(0.2, 0.5, 0.9));
        let m = error_metrics(&fb, &fb).unwrap();
        assert_eq!((m.rms, m.max_abs, m.off_share, m.compared), (0.0, 0.0, 0.0, 12));
    }

    #[test]
    fn rms_max_and_off_share_on_a_hand_made_pair() {
        let reference = filled(2, 1, Rgb::grey(0.5));
        let mut image = reference.clone();
        // Pixel 0: red off by 0.3 (77 levels); pixel 1: green off by half a level.
        image.colour[0] = Rgb::new(0.8, 0.5, 0.5);
        image.colour[1] = Rgb::new(0.5, 0.5 + 0.5 / 255.0, 0.5);
        let m = error_metrics(&reference, &image).unwrap();
        let expected_rms = ((0.09 + (0.5f64 / 255.0).powi(2)) / 6.0).sqrt();
        assert!((m.rms - expected_rms).abs() < 1e-12, "{m:?}");
        assert!((m.max_abs - 0.3).abs() < 1e-12, "{m:?}");
        assert_eq!(m.off_share, 0.5, "one pixel of two is off by more than 1/255");
        let largest = pixel_errors(&reference, &image)
            .unwrap()
            .iter()
            .map(|e| match e {
                PixelError::Error(d) => *d,
                _ => panic!("both cover every pixel"),
            })
            .fold(0.0, f64::max);
        assert_eq!(
            largest, m.max_abs,
            "the per-pixel errors hold the metrics' maximum"
        );
    }

    #[test]
    fn one_level_is_rounding_two_levels_are_off() {
        let reference = filled(2, 1, Rgb::grey(100.0 / 255.0));
        let mut image = reference.clone();
        image.colour[0] = Rgb::grey(101.0 / 255.0);
        image.colour[1] = Rgb::grey(102.0 / 255.0);
        assert_eq!(error_metrics(&reference, &image).unwrap().off_share, 0.5);
    }

    #[test]
    fn colours_are_clamped_before_comparing() {
        let reference = filled(1, 1, Rgb::grey(1.0));
        let image = filled(1, 1, Rgb::grey(3.0));
        let m = error_metrics(&reference, &image).unwrap();
        assert_eq!((m.rms, m.off_share), (0.0, 0.0));
    }

    #[test]
    fn only_pixels_both_cover_are_compared() {
        let reference = filled(3, 1, Rgb::grey(0.5));
        let mut image = filled(3, 1, Rgb::grey(0.5));
        image.polygons = crate::raster::PolygonIdBuffer::new(image.target);
        image.polygons.set(1, 0, 7);
        image.colour[0] = Rgb::grey(0.0); // uncovered: ignored
        let m = error_metrics(&reference, &image).unwrap();
        assert_eq!((m.compared, m.coverage_mismatch, m.rms), (1, 2, 0.0));
    }

    #[test]
    fn the_interior_leaves_out_the_reference_silhouette() {
        // A 5 × 5 reference: object 0 left of x = 2, object 1 from x = 2; the image is off by
        // 0.5 on the boundary columns only (x = 1, 2), and 0.1 elsewhere.
        let mut reference = filled(5, 5, Rgb::grey(0.5));
        let mut image = reference.clone();
        for y in 0..5 {
            for x in 2..5 {
                reference.polygons.set(x, y, 1);
            }
            for x in 0..5 {
                let i = image.index(x, y);
                image.colour[i] = Rgb::grey(if x == 1 || x == 2 { 0.0 } else { 0.4 });
            }
        }
        let m = error_metrics(&reference, &image).unwrap();
        // Interior: 3 × 3 neighbourhoods inside the image on one object: (3, 1..=3) only.
        assert_eq!(m.interior, 3);
        assert!((m.rms_interior.unwrap() - 0.1).abs() < 1e-12, "{m:?}");
        assert!(m.rms > 0.3, "{m:?}");
    }

    #[test]
    fn nothing_to_compare_gives_none() {
        let a = filled(2, 2, Rgb::grey(0.5));
        let empty = Framebuffer::new(a.target, Rgb::grey(0.0));
        assert!(error_metrics(&a, &empty).is_none());
        assert!(error_metrics(&a, &filled(3, 2, Rgb::grey(0.5))).is_none());
    }
}
