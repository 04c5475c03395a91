//! An RGB8 canvas: pictures copied in (at an integer scale), drawing through plotters, and
//! PNG export.

use crate::error::Error;
use crate::math::Rgb;
use image::ImageEncoder;
use plotters::coord::Shift;
use plotters::prelude::{BitMapBackend, DrawingArea, IntoDrawingArea};
use std::path::Path;

pub type Colour8 = [u8; 3];

#[derive(Clone, Debug, PartialEq)]
pub struct Canvas {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Colour8>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, background: Colour8) -> Self {
        Canvas {
            width,
            height,
            pixels: vec![background; width as usize * height as usize],
        }
    }

    pub fn get(&self, x: u32, y: u32) -> Colour8 {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Sets one pixel; a pixel outside the canvas is dropped (so shapes may cross the edge).
    pub fn set(&mut self, x: i64, y: i64, colour: Colour8) {
        if (0..i64::from(self.width)).contains(&x) && (0..i64::from(self.height)).contains(&y) {
            self.pixels[y as usize * self.width as usize + x as usize] = colour;
        }
    }

    /// Copies `other` with its top-left corner at `(x, y)`, each of its pixels drawn as a
    /// `scale × scale` block (nearest neighbour: the pixels stay exactly as they were).
    /// What falls outside the canvas is dropped.
    pub fn blit_scaled(&mut self, other: &Canvas, x: u32, y: u32, scale: u32) {
        let scale = scale.max(1);
        for yy in 0..(other.height * scale).min(self.height.saturating_sub(y)) {
            for xx in 0..(other.width * scale).min(self.width.saturating_sub(x)) {
                let i = (y + yy) as usize * self.width as usize + (x + xx) as usize;
                self.pixels[i] = other.get(xx / scale, yy / scale);
            }
        }
    }

    /// Draws on the canvas through a plotters drawing area.
    pub fn draw<R>(&mut self, f: impl FnOnce(&DrawingArea<BitMapBackend<'_>, Shift>) -> R) -> R {
        let size = (self.width, self.height);
        let area = BitMapBackend::with_buffer(self.pixels.as_flattened_mut(), size).into_drawing_area();
        let result = f(&area);
        // Presenting an in-memory buffer cannot fail.
        let _ = area.present();
        result
    }

    /// Writes an 8-bit RGB PNG (atomically, see [`crate::output`]); the folder is created
    /// when missing.
    pub fn write_png(&self, path: &Path) -> Result<(), Error> {
        // encoded from the pixels where they are (a picture can be hundreds of megabytes)
        let (bytes, width, height) = (self.pixels.as_flattened(), self.width, self.height);
        crate::output::write_with(path, |w| {
            image::codecs::png::PngEncoder::new(w)
                .write_image(bytes, width, height, image::ExtendedColorType::Rgb8)
                .map_err(std::io::Error::other)
        })
    }
}

/// Writes a 16-bit RGB PNG from linear colours in [0, 1] (clamped).
pub fn write_png_16(path: &Path, width: u32, height: u32, colours: &[Rgb<f64>]) -> Result<(), Error> {
    let data: Vec<u16> = colours
        .iter()
        .flat_map(|c| c.channels())
        .map(|c| (c.clamp(0.0, 1.0) * 65535.0).round() as u16)
        .collect();
    let image: image::ImageBuffer<image::Rgb<u16>, Vec<u16>> =
        image::ImageBuffer::from_raw(width, height, data).expect("sized by construction");
    write_image(path, &image)
}

/// PNG-encodes `image` into `path` through [`crate::output::write_with`].
fn write_image<P>(path: &Path, image: &image::ImageBuffer<P, Vec<P::Subpixel>>) -> Result<(), Error>
where
    P: image::PixelWithColorType,
    [P::Subpixel]: image::EncodableLayout,
{
    crate::output::write_with(path, |w| {
        image
            .write_with_encoder(image::codecs::png::PngEncoder::new(w))
            .map_err(std::io::Error::other)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scaled_copy_repeats_each_pixel_exactly_and_clips_at_the_edges() {
        let mut small = Canvas::new(2, 1, [0, 0, 0]);
        small.pixels[1] = [9, 8, 7];
        let mut c = Canvas::new(5, 3, [1, 1, 1]);
        c.blit_scaled(&small, 1, 1, 2);
        assert_eq!(c.get(1, 1), [0, 0, 0]);
        assert_eq!(c.get(2, 2), [0, 0, 0]);
        assert_eq!(c.get(3, 1), [9, 8, 7]);
        assert_eq!(c.get(4, 2), [9, 8, 7]);
        assert_eq!(c.get(0, 0), [1, 1, 1]);
    }
}
