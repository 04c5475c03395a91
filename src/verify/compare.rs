//! One image against one reference, pixel by pixel: coverage, per-channel error, FLIP.
//!
//! In: the image under test and a [`Reference`] (its 8-bit picture, which pixels a polygon
//! covers, the background's 8-bit colour), both of one size.
//! Out: a [`Comparison`]: pixels only in the image / only in the reference, each split into
//! silhouette and interior-edge pixels; per-channel maximum and mean error over the covered
//! pixels; the shares within 1/255 and 2/255; the error map. FLIP is separate
//! ([`super::flip`]): it costs more and is computed for the few comparisons reported.
//!
//! A pixel of the image is *covered* when it differs from the reference's background colour
//! (the peers choose a background no shading produces). The covered pixels are those of
//! either image; a pixel covered in one and not the other counts as a coverage mismatch and
//! never as within tolerance.

use crate::picture::Canvas;
use serde::Serialize;

/// Share of the covered pixels within 2/255 for a match (the 99.9 %).
pub const MATCH_WITHIN_2: f64 = 0.999;
/// Largest share of the covered pixels with a coverage mismatch for a match (0.01 %).
pub const MATCH_COVERAGE: f64 = 1e-4;

/// A rendered reference, as the image under test would look if it followed it.
#[derive(Clone, Debug)]
pub struct Reference {
    pub canvas: Canvas,
    /// Per pixel (row-major, as the canvas): whether a polygon covers it.
    pub covered: Vec<bool>,
    /// The background as the canvas holds it (after the export's encoding).
    pub background: [u8; 3],
}

/// Where the coverage of the two differs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Coverage {
    /// Pixels covered in the image only.
    pub only_in_image: u64,
    /// Pixels covered in the reference only.
    pub only_in_reference: u64,
    /// Of those, pixels next to the background in the reference (a silhouette moved).
    pub on_silhouettes: u64,
    /// Of those, pixels inside the covered region (a crack or an overlap at an interior
    /// edge between polygons).
    pub on_interior_edges: u64,
}

impl Coverage {
    /// Pixels whose coverage differs.
    pub fn mismatch(&self) -> u64 {
        self.only_in_image + self.only_in_reference
    }
}

/// Per-channel error over the covered pixels, in 8-bit steps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ChannelError {
    pub max: u8,
    pub mean: f64,
}

/// Everything measured between the image and a reference.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// Pixels covered in either.
    pub covered: u64,
    pub coverage: Coverage,
    /// Red, green, blue.
    pub channels: [ChannelError; 3],
    /// Share of the covered pixels whose every channel is within 1/255 (2/255) of the
    /// reference (coverage mismatches never are).
    pub within_1: f64,
    pub within_2: f64,
    /// Share of the covered pixels off by more than 1/255 (2/255) in some channel.
    pub over_1: f64,
    pub over_2: f64,
    /// Covered pixels not within 2/255: what the reference leaves unexplained.
    pub unexplained: u64,
    /// The sum of every channel's difference over the pixels covered in both (8-bit steps):
    /// what separates explanations that leave the same pixels unexplained.
    pub error_total: u64,
    /// Per pixel, the largest channel difference (0 outside the covered pixels).
    #[serde(skip)]
    pub error: Vec<u8>,
    /// Per pixel: 1 only in the image, 2 only in the reference, 0 otherwise.
    #[serde(skip)]
    pub coverage_map: Vec<u8>,
}

impl Comparison {
    /// Whether this comparison is a match within the stated tolerance: at least
    /// [`MATCH_WITHIN_2`] of the covered pixels within 2/255 and at most [`MATCH_COVERAGE`]
    /// of them with a coverage mismatch.
    pub fn matches(&self) -> bool {
        let covered = self.covered.max(1) as f64;
        self.within_2 >= MATCH_WITHIN_2 && self.coverage.mismatch() as f64 <= MATCH_COVERAGE * covered
    }
}

/// Compares `image` with `reference` (the same size: the caller checks).
pub fn compare(image: &Canvas, reference: &Reference) -> Comparison {
    let (width, height) = (image.width as usize, image.height as usize);
    let image_covered: Vec<bool> = image.pixels.iter().map(|p| *p != reference.background).collect();
    let mut coverage = Coverage::default();
    let mut error = vec![0u8; width * height];
    let mut coverage_map = vec![0u8; width * height];
    let (mut covered, mut within_1, mut within_2) = (0u64, 0u64, 0u64);
    let mut sums = [0u64; 3];
    let mut maxima = [0u8; 3];
    let background_next_to = |i: usize| {
        let (x, y) = (i % width, i / width);
        let neighbours = [
            (x > 0).then(|| i - 1),
            (x + 1 < width).then(|| i + 1),
            (y > 0).then(|| i - width),
            (y + 1 < height).then(|| i + width),
        ];
        neighbours.iter().flatten().any(|&j| !reference.covered[j])
    };
    for i in 0..width * height {
        let (in_image, in_reference) = (image_covered[i], reference.covered[i]);
        if !in_image && !in_reference {
            continue;
        }
        covered += 1;
        let (a, b) = (image.pixels[i], reference.canvas.pixels[i]);
        let d: [u8; 3] = std::array::from_fn(|c| a[c].abs_diff(b[c]));
        let worst = *d.iter().max().expect("three channels");
        error[i] = worst;
        if in_image != in_reference {
            coverage_map[i] = if in_image { 1 } else { 2 };
            match in_image {
                true => coverage.only_in_image += 1,
                false => coverage.only_in_reference += 1,
            }
            // Interior: every neighbour covered in the reference (a crack in one of them at an
            // edge between polygons); otherwise the silhouette moved.
            match background_next_to(i) {
                true => coverage.on_silhouettes += 1,
                false => coverage.on_interior_edges += 1,
            }
            continue;
        }
        for c in 0..3 {
            sums[c] += u64::from(d[c]);
            maxima[c] = maxima[c].max(d[c]);
        }
        within_1 += u64::from(worst <= 1);
        within_2 += u64::from(worst <= 2);
    }
    let share = |n: u64| {
        if covered == 0 {
            1.0
        } else {
            n as f64 / covered as f64
        }
    };
    let compared = (covered - coverage.mismatch()).max(1) as f64;
    Comparison {
        covered,
        coverage,
        channels: std::array::from_fn(|c| ChannelError {
            max: maxima[c],
            mean: sums[c] as f64 / compared,
        }),
        within_1: share(within_1),
        within_2: share(within_2),
        over_1: 1.0 - share(within_1),
        over_2: 1.0 - share(within_2),
        unexplained: covered - within_2,
        error_total: sums.iter().sum(),
        error,
        coverage_map,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference(pixels: &[[u8; 3]], covered: &[bool], width: u32) -> Reference {
        Reference {
            canvas: Canvas {
                width,
                height: pixels.len() as u32 / width,
                pixels: pixels.to_vec(),
            },
            covered: covered.to_vec(),
            background: [0, 0, 0],
        }
    }

    #[test]
    fn errors_of_one_and_three_steps_count_against_the_right_shares() {
        let r = reference(
            &[[10; 3], [10; 3], [10; 3], [0; 3]],
            &[true, true, true, false],
            2,
        );
        let image = Canvas {
            width: 2,
            height: 2,
            pixels: vec![[10, 10, 10], [11, 10, 10], [10, 13, 10], [0, 0, 0]],
        };
        let c = compare(&image, &r);
        assert_eq!(c.covered, 3);
        assert_eq!(c.coverage.mismatch(), 0);
        assert!((c.within_1 - 2.0 / 3.0).abs() < 1e-12 && (c.within_2 - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(
            (c.channels[0].max, c.channels[1].max, c.channels[2].max),
            (1, 3, 0)
        );
        assert_eq!(c.unexplained, 1);
        assert!(!c.matches());
    }

    #[test]
    fn coverage_mismatches_are_split_into_silhouette_and_interior_pixels() {
        // 3 × 3: the reference covers the two right columns. The image also covers the left
        // column's middle pixel (next to the background: the silhouette moved) and misses
        // the right column's middle one (its neighbours all covered: a crack).
        let covered: Vec<bool> = (0..9).map(|i| i % 3 != 0).collect();
        let pixels: Vec<[u8; 3]> = covered.iter().map(|&c| if c { [9; 3] } else { [0; 3] }).collect();
        let r = reference(&pixels, &covered, 3);
        let mut image = r.canvas.clone();
        image.pixels[3] = [9; 3];
        image.pixels[5] = [0; 3];
        let c = compare(&image, &r);
        assert_eq!(c.coverage.only_in_image, 1);
        assert_eq!(c.coverage.only_in_reference, 1);
        assert_eq!((c.coverage.on_silhouettes, c.coverage.on_interior_edges), (1, 1));
        assert_eq!(c.unexplained, 2);
    }
}
