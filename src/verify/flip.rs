//! NVIDIA's FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images",
//! HPG 2020), the field's perceptual difference of a rendered image from its reference, through
//! the `nv-flip` crate (NVlabs' reference C++ implementation, LDR-FLIP).
//!
//! In: the reference and the test picture (8-bit, displayed as they are: LDR-FLIP reads them
//! as sRGB-encoded), and the observer's pixels per degree of visual angle.
//! Out: a [`Flip`]: the per-pixel error in [0, 1], its mean (FLIP's headline number) and the
//! error map coloured with FLIP's magma map.

use crate::picture::Canvas;

/// FLIP's default observer: 0.7 m from a 0.7 m wide 4K monitor (67 pixels per degree).
pub const PIXELS_PER_DEGREE: f32 = nv_flip::DEFAULT_PIXELS_PER_DEGREE;

/// FLIP's error per pixel.
#[derive(Clone, Debug)]
pub struct Flip {
    pub values: Vec<f32>,
    pub mean: f64,
    pub width: u32,
    pub height: u32,
}

impl Flip {
    /// The error map in FLIP's magma colours (black: no visible difference).
    pub fn map(&self) -> Canvas {
        let image = nv_flip::FlipImageFloat::with_data(self.width, self.height, &self.values);
        let rgb = image.apply_color_lut(&nv_flip::magma_lut()).to_vec();
        Canvas {
            width: self.width,
            height: self.height,
            pixels: rgb.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
        }
    }
}

/// FLIP of `test` against `reference` (the same size: the caller checks).
pub fn flip(reference: &Canvas, test: &Canvas, pixels_per_degree: f32) -> Flip {
    let bytes = |c: &Canvas| -> Vec<u8> { c.pixels.iter().flatten().copied().collect() };
    let (width, height) = (reference.width, reference.height);
    let r = nv_flip::FlipImageRgb8::with_data(width, height, &bytes(reference));
    let t = nv_flip::FlipImageRgb8::with_data(width, height, &bytes(test));
    let error = nv_flip::flip(r, t, pixels_per_degree);
    let mean = f64::from(nv_flip::FlipPool::from_image(&error).mean());
    Flip {
        values: error.to_vec(),
        mean,
        width,
        height,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn canvas(width: u32, height: u32, f: impl Fn(u32, u32) -> [u8; 3]) -> Canvas {
        let mut c = Canvas::new(width, height, [0; 3]);
        for y in 0..height {
            for x in 0..width {
                c.pixels[(y * width + x) as usize] = f(x, y);
            }
        }
        c
    }

    #[test]
    fn identical_pictures_have_zero_flip_and_a_flipped_colour_a_large_one() {
        let a = canvas(32, 32, |x, y| [(x * 8) as u8, (y * 8) as u8, 100]);
        assert_eq!(flip(&a, &a, PIXELS_PER_DEGREE).mean, 0.0);
        let b = canvas(32, 32, |x, y| [255 - (x * 8) as u8, (y * 8) as u8, 100]);
        let f = flip(&a, &b, PIXELS_PER_DEGREE);
        assert!(f.mean > 0.2 && f.mean <= 1.0, "{}", f.mean);
        assert!(f.values.iter().all(|v| (0.0..=1.0).contains(v)));
    }

    #[test]
    fn flip_grows_with_the_size_of_a_difference() {
        let a = canvas(64, 64, |x, _| [(x * 3) as u8, 120, 80]);
        let means: Vec<f64> = [1u8, 8, 64]
            .iter()
            .map(|&step| {
                flip(
                    &a,
                    &canvas(64, 64, |x, _| [(x * 3) as u8 + step, 120, 80]),
                    PIXELS_PER_DEGREE,
                )
                .mean
            })
            .collect();
        assert!(
            0.0 < means[0] && means[0] < means[1] && means[1] < means[2],
            "{means:?}"
        );
    }
}
