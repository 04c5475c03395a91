//! The framebuffer a render produces and the analyses read.
//!
//! In: a target size and a background colour; the shading stage writes colours, the
//! rasterizer's polygon-id (edge map) buffer rides along (depth is each band's own, see
//! `render::output`).
//! Out: a [`Framebuffer`]: linear, unclamped colours per pixel (f64, whatever precision the
//! lighting ran in), which pixels are covered, which polygon covered each, and 8-/16-bit PNG
//! export (the only place colours are clamped and quantized). Or a [`Picture`]: the 8-bit
//! pixels alone, quantized band by band as the frame is drawn (an eighth of the memory), the
//! same bytes as [`Framebuffer::to_canvas_as`].

use crate::error::Error;
use crate::math::Rgb;
use crate::picture::{Canvas, write_png_16};
use crate::raster::{PolygonIdBuffer, Target, try_cleared};
use std::path::Path;

#[derive(Clone, Debug)]
pub struct Framebuffer {
    pub target: Target,
    pub background: Rgb<f64>,
    pub colour: Vec<Rgb<f64>>,
    /// The polygon that covered each pixel last (the edge map), `PolygonIdBuffer::NONE` if none.
    pub polygons: PolygonIdBuffer,
}

/// Linear [0, 1] → 8-bit, clamped and rounded (half away from zero; NaN → 0).
///
/// `round()` is a library call on the baseline x86-64 (no SSE4.1 `roundsd`), once per channel
/// of every pixel; this is the same function without it: for `x ≥ 0.5`, `x + 0.5` truncated
/// equals `x.round()` (the sum is exact, or crosses into the next binade exactly where the
/// rounding goes up too), and below 0.5 the answer is 0 (where `x + 0.5` can round up to 1).
/// `to_8bit_is_round_half_away_from_zero` compares the two over the boundaries and at random.
/// Straight-line code (the `x < 0.5` case is a select) without a saturating conversion:
/// `max`/`min` (unlike `clamp`, which keeps NaN) send NaN to 0, the byte it always gave,
/// and leave the unchecked conversion a number in range.
#[inline(always)]
#[allow(clippy::manual_clamp)] // on purpose: `clamp` keeps NaN, and NaN must become 0 here
pub fn to_8bit(v: f64) -> u8 {
    let x = v.max(0.0).min(1.0) * 255.0;
    // SAFETY: x is a number in [0, 255], so x + 0.5 lies in [0.5, 255.5]: an i32.
    let up = unsafe { (x + 0.5).to_int_unchecked::<i32>() } as u8;
    if x < 0.5 { 0 } else { up }
}

/// How the 8-bit values encode the linear colours.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Encoding {
    /// The value is the linear colour (the lecture's, and GL's without `GL_FRAMEBUFFER_SRGB`).
    #[default]
    Linear,
    /// The sRGB transfer curve (IEC 61966-2-1) applied to the shaded pixels before quantizing:
    /// a gamma "correction" added in a shader (the background, the clear colour, as given).
    Srgb,
}

impl Encoding {
    /// The encoded value of a linear colour channel, clamped to [0, 1].
    pub fn encode(self, v: f64) -> f64 {
        let v = v.clamp(0.0, 1.0);
        match self {
            Encoding::Linear => v,
            // 12.92 v below 0.0031308, 1.055 v^(1/2.4) − 0.055 above
            Encoding::Srgb if v <= 0.003_130_8 => 12.92 * v,
            Encoding::Srgb => 1.055 * v.powf(1.0 / 2.4) - 0.055,
        }
    }
}

/// The order the image's rows are written in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Rows {
    /// The top row first, as PNG stores it and as the image is drawn (y down).
    #[default]
    TopDown,
    /// The bottom row first: GL's `glReadPixels` order written to a PNG without flipping
    /// (the image comes out upside down).
    BottomUp,
}

/// How a framebuffer becomes an 8-bit picture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Export {
    pub encoding: Encoding,
    pub rows: Rows,
}

impl Framebuffer {
    pub fn new(target: Target, background: Rgb<f64>) -> Self {
        Framebuffer {
            target,
            background,
            colour: crate::raster::cleared(background, target.pixel_count()),
            polygons: PolygonIdBuffer::new(target),
        }
    }

    /// [`Framebuffer::new`], or an error (not an abort) when the memory is not there.
    pub fn try_new(target: Target, background: Rgb<f64>) -> Result<Self, Error> {
        let n = target.pixel_count();
        Ok(Framebuffer {
            target,
            background,
            colour: try_cleared(background, n).map_err(|_| out_of_memory("colour buffer", n, 24))?,
            polygons: PolygonIdBuffer::try_new(target)
                .map_err(|_| out_of_memory("polygon-id buffer", n, 4))?,
        })
    }

    pub fn width(&self) -> u32 {
        self.target.width()
    }

    pub fn height(&self) -> u32 {
        self.target.height()
    }

    pub fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width() as usize + x as usize
    }

    pub fn get(&self, x: u32, y: u32) -> Rgb<f64> {
        self.colour[self.index(x, y)]
    }

    /// Whether a polygon covers pixel `(x, y)`.
    pub fn is_covered(&self, x: u32, y: u32) -> bool {
        self.polygons.get(x, y) != PolygonIdBuffer::NONE
    }

    /// How many pixels some polygon covers.
    pub fn covered_count(&self) -> usize {
        self.polygons
            .as_slice()
            .iter()
            .filter(|&&id| id != PolygonIdBuffer::NONE)
            .count()
    }

    /// The 8-bit picture (clamped, rounded).
    pub fn to_canvas(&self) -> Canvas {
        let mut canvas = Canvas::new(self.width(), self.height(), [0, 0, 0]);
        for (pixel, c) in canvas.pixels.iter_mut().zip(&self.colour) {
            *pixel = [to_8bit(c.r), to_8bit(c.g), to_8bit(c.b)];
        }
        canvas
    }

    /// The 8-bit picture as `export` asks (the default is [`Framebuffer::to_canvas`]).
    pub fn to_canvas_as(&self, export: Export) -> Canvas {
        let mut canvas = match export.encoding {
            Encoding::Linear => self.to_canvas(),
            encoding => {
                // The shaded pixels only: the background is the clear colour, which a shader's
                // encoding never touches.
                let mut canvas = self.to_canvas();
                let encode = |v: f64| to_8bit(encoding.encode(v));
                let ids = self.polygons.as_slice();
                for ((pixel, c), &id) in canvas.pixels.iter_mut().zip(&self.colour).zip(ids) {
                    if id != PolygonIdBuffer::NONE {
                        *pixel = [encode(c.r), encode(c.g), encode(c.b)];
                    }
                }
                canvas
            }
        };
        if export.rows == Rows::BottomUp {
            let width = self.width() as usize;
            let rows: Vec<_> = canvas.pixels.chunks(width).rev().flatten().copied().collect();
            canvas.pixels = rows;
        }
        canvas
    }

    /// Writes the image as PNG, 8 bits per channel or 16 with `sixteen_bit`.
    pub fn write_png(&self, path: &Path, sixteen_bit: bool) -> Result<(), Error> {
        if sixteen_bit {
            write_png_16(path, self.width(), self.height(), &self.colour)
        } else {
            self.to_canvas().write_png(path)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::to_8bit;

    fn rounded(v: f64) -> u8 {
        (v.clamp(0.0, 1.0) * 255.0).round() as u8
    }

    #[test]
    fn to_8bit_is_round_half_away_from_zero() {
        let mut values = vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -0.0,
            0.0,
            1.0,
            -1.0,
            2.0,
        ];
        // every level's half-way point in 8-bit units, and the 64 doubles on either side of
        // it and of the level itself, then the inputs that give them
        for level in 0..=255 {
            for centre in [level as f64 + 0.5, level as f64] {
                let (mut below, mut above) = (centre, centre);
                for _ in 0..64 {
                    below = below.next_down();
                    above = above.next_up();
                    values.extend([below / 255.0, above / 255.0, centre / 255.0]);
                    values.extend([below / 255.0, above / 255.0].map(|v: f64| v.next_up()));
                }
            }
        }
        // and a million uniform bit patterns of [0, 1]
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..1_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            values.push((state >> 11) as f64 / (1u64 << 53) as f64);
        }
        for v in values {
            assert_eq!(to_8bit(v), rounded(v), "{v:e}");
        }
    }
}

/// A frame as 8-bit pixels only, quantized band by band while it is drawn (by
/// `render::render_picture`): what `render` writes as PNG. Its rows are stored in the
/// export's order.
#[derive(Clone, Debug)]
pub struct Picture {
    pub target: Target,
    pub background: Rgb<f64>,
    pub export: Export,
    pub canvas: Canvas,
}

impl Picture {
    /// A picture of `target`'s size (every pixel is written by the render), or an error when
    /// the memory is not there.
    pub fn try_new(target: Target, background: Rgb<f64>, export: Export) -> Result<Self, Error> {
        let n = target.pixel_count();
        let pixels = try_cleared([0u8; 3], n).map_err(|_| out_of_memory("picture", n, 3))?;
        Ok(Picture {
            target,
            background,
            export,
            canvas: Canvas {
                width: target.width(),
                height: target.height(),
                pixels,
            },
        })
    }

    /// Writes the picture as an 8-bit PNG.
    pub fn write_png(&self, path: &Path) -> Result<(), Error> {
        self.canvas.write_png(path)
    }
}

/// The error an allocation of `n` values of `size` bytes that failed becomes.
fn out_of_memory(what: &str, n: usize, size: usize) -> Error {
    Error::input(
        "image size",
        format!(
            "the {what} needs {:.1} GB and the memory is not there; choose a smaller image",
            (n as f64 * size as f64) / 1e9
        ),
    )
}
