//! An RGB8 canvas: rectangles, lines, bitmap text, and PNG export.

use super::font;
use crate::error::Error;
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

    /// Sets a pixel; coordinates outside the canvas are ignored.
    pub fn set(&mut self, x: i64, y: i64, c: Colour8) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            self.pixels[y as usize * self.width as usize + x as usize] = c;
        }
    }

    pub fn get(&self, x: u32, y: u32) -> Colour8 {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    pub fn fill_rect(&mut self, x: i64, y: i64, w: i64, h: i64, c: Colour8) {
        for yy in y.max(0)..(y + h).min(self.height as i64) {
            for xx in x.max(0)..(x + w).min(self.width as i64) {
                self.set(xx, yy, c);
            }
        }
    }

    /// A line from `(x0, y0)` to `(x1, y1)`, `thickness` pixels wide (square pen).
    pub fn line(&mut self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), thickness: i64, c: Colour8) {
        if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
            return;
        }
        let steps = (x1 - x0).abs().max((y1 - y0).abs()).ceil().clamp(1.0, 1e5) as usize;
        for i in 0..=steps {
            let t = i as f64 / steps as f64;
            let (x, y) = (x0 + (x1 - x0) * t, y0 + (y1 - y0) * t);
            let half = thickness / 2;
            self.fill_rect(
                x.round() as i64 - half,
                y.round() as i64 - half,
                thickness,
                thickness,
                c,
            );
        }
    }

    /// Text with its top-left corner at `(x, y)`, each font pixel `scale` pixels wide.
    pub fn text(&mut self, x: i64, y: i64, s: &str, scale: i64, c: Colour8) {
        for (i, ch) in s.chars().enumerate() {
            let rows = font::glyph(ch);
            let x0 = x + i as i64 * (font::WIDTH as i64 + 1) * scale;
            for (row, bits) in rows.iter().enumerate() {
                for col in 0..font::WIDTH {
                    if bits & (1 << (font::WIDTH - 1 - col)) != 0 {
                        self.fill_rect(x0 + col as i64 * scale, y + row as i64 * scale, scale, scale, c);
                    }
                }
            }
        }
    }

    /// The width in pixels of `s` drawn at `scale`.
    pub fn text_width(s: &str, scale: i64) -> i64 {
        s.chars().count() as i64 * (font::WIDTH as i64 + 1) * scale - scale
    }

    /// Copies `other` with its top-left corner at `(x, y)`.
    pub fn blit(&mut self, other: &Canvas, x: i64, y: i64) {
        for yy in 0..other.height {
            for xx in 0..other.width {
                self.set(x + xx as i64, y + yy as i64, other.get(xx, yy));
            }
        }
    }

    /// Writes an 8-bit RGB PNG (atomically, see [`crate::output`]); the folder is created
    /// when missing.
    pub fn write_png(&self, path: &Path) -> Result<(), Error> {
        let bytes: Vec<u8> = self.pixels.iter().flatten().copied().collect();
        let image = image::RgbImage::from_raw(self.width, self.height, bytes).expect("sized by construction");
        write_image(path, &image)
    }
}

/// Writes a 16-bit RGB PNG from linear colours in [0, 1] (clamped).
pub fn write_png_16(path: &Path, width: u32, height: u32, colours: &[[f64; 3]]) -> Result<(), Error> {
    let data: Vec<u16> = colours
        .iter()
        .flatten()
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
    fn text_draws_inside_its_measured_box_only() {
        let mut c = Canvas::new(100, 20, [0, 0, 0]);
        c.text(2, 3, "FLAT 12", 1, [255, 255, 255]);
        let w = Canvas::text_width("FLAT 12", 1);
        for y in 0..20 {
            for x in 0..100 {
                if c.get(x, y) != [0, 0, 0] {
                    assert!(
                        (2..2 + w).contains(&(x as i64)) && (3..10).contains(&y),
                        "{x},{y}"
                    );
                }
            }
        }
        assert!(c.pixels.iter().any(|p| *p != [0, 0, 0]));
    }

    #[test]
    fn drawing_off_the_canvas_is_ignored() {
        let mut c = Canvas::new(4, 4, [0, 0, 0]);
        c.line((-100.0, -100.0), (100.0, 100.0), 3, [9, 9, 9]);
        c.line((f64::NAN, 0.0), (1.0, 1.0), 1, [9, 9, 9]);
        assert_eq!(c.get(2, 2), [9, 9, 9]);
    }
}
