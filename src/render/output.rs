//! Where a frame's bands end up: a linear [`Framebuffer`] (f64 colours and the polygon-id
//! edge map, for the analyses) or an 8-bit [`Picture`] written once (for `render`'s PNG).
//!
//! In: the band's rows, drawn by the shading stage into [`BandBuffers`]. The depth buffer is
//! always the band's own (a band of rows fits in cache, and nothing reads depth after the
//! frame); for a [`Picture`] the band's colours and ids are its own too, kept per thread.
//! With a model that paints a polygon in one colour (flat, `Model::colours_by_polygon`), its
//! polygons' colours by id ([`Output::palette`]: a picture's quantized once per polygon).
//! Out: per band, the background in every pixel nothing covered and the count of covered
//! pixels; a [`Framebuffer`]'s colours and ids, or a [`Picture`]'s 8-bit pixels, encoded and
//! quantized exactly as [`Framebuffer::to_canvas_as`] would (the same bytes); by id, each
//! covered pixel its polygon's entry.
//!
//! Invariant: a band is drawn into buffers cleared for it (depth +∞, ids `NONE`); every pixel
//! of the output is written once per frame, so a reused output is never cleared first.

use super::band::BAND_BYTES;
use crate::framebuffer::{Encoding, Export, Framebuffer, Picture, Rows, to_8bit};
use crate::math::Rgb;
use crate::math::simd::{Simd, Vectorized};
use crate::picture::Colour8;
use crate::raster::{DepthBuffer, PolygonIdBuffer, Target};
use crate::shading::Surfaces;
use crate::shading::sink::{BandBuffers, Record, Touched, with_record};
use rayon::prelude::*;
use std::ops::Range;
use std::time::Instant;

/// What a frame is rendered into (a [`Framebuffer`] or a [`Picture`]).
pub trait Output: Send + Sized {
    /// What the output is made with besides its size and background ([`Export`] for a
    /// [`Picture`]).
    type Settings: Copy + Send + Sync;

    /// `reuse` made ready for the next frame when it has `target`'s size, else a new output
    /// (an error, not an abort, when the memory is not there).
    fn reuse_or_allocate(
        reuse: Option<Self>,
        target: Target,
        background: Rgb<f64>,
        settings: Self::Settings,
    ) -> crate::Result<Self>;

    /// A flat frame's polygon colours (by polygon id) as the output stores its pixels.
    type Palette: Default + Send + Sync;

    /// `colours` (by polygon id) as the output's pixels, into `palette`.
    fn palette(&self, colours: &[Rgb<f64>], palette: &mut Self::Palette);

    /// The output cut into bands of `rows` rows, top first; with a `palette`, each band's
    /// covered pixels take their polygon's entry in it, not the colours the spans wrote.
    fn bands<'a>(&'a mut self, rows: u32, palette: Option<&'a Self::Palette>) -> Vec<Band<'a>>;

    /// Bytes per pixel the output itself holds (for the memory estimate).
    const BYTES_PER_PIXEL: u64;
    /// Bytes per pixel of a band the output adds to the shared band scratch.
    const SCRATCH_BYTES_PER_PIXEL: u64;
}

/// What resolving a band gave: its covered pixels, and the seconds its buffers took to
/// clear and to resolve.
#[derive(Clone, Copy, Debug, Default)]
pub struct Resolved {
    pub covered: u64,
    pub clear: f64,
    pub resolve: f64,
}

impl Resolved {
    /// A band resolved from `start` until now, `covered` pixels, after `clear` seconds of
    /// clearing.
    fn since(start: Instant, covered: u64, clear: f64) -> Self {
        Resolved {
            covered,
            clear,
            resolve: start.elapsed().as_secs_f64(),
        }
    }
}

/// Bytes every band holds per pixel whatever the output and model: its depth, colour and id
/// (the band's own for a [`Picture`], the [`Framebuffer`]'s slices for it).
pub(crate) const BAND_BYTES_PER_PIXEL: u64 = Depth::BYTES_PER_PIXEL + Pixels::BYTES_PER_PIXEL;

/// A band's depth buffer: a rendering thread's own, kept from band to band.
struct Depth {
    values: Vec<f64>,
    /// Where the values may not be +∞: the pixels of the rows the last band touched.
    dirty: Range<usize>,
}

impl Record for Depth {
    const BYTES_PER_PIXEL: u64 = 8;
    fn empty() -> Self {
        Depth {
            values: Vec::new(),
            dirty: 0..0,
        }
    }
    fn reserve(&mut self, pixels: usize) {
        self.values
            .resize(pixels.max(self.values.len()), DepthBuffer::CLEAR);
    }
}

/// `values` cleared to `clear` in `dirty`, the pixels the last band drawn into them touched
/// (everywhere else they hold it: they grow with cleared values); nothing dirty after.
fn clear_dirty<V: Copy>(values: &mut [V], dirty: &mut Range<usize>, clear: V) {
    values[std::mem::take(dirty)].fill(clear);
}

/// A band's colours and ids when the output keeps neither ([`Picture`]).
struct Pixels {
    colour: Vec<Rgb<f64>>,
    ids: Vec<u32>,
    /// Where the ids may not be `NONE`.
    dirty: Range<usize>,
}

impl Record for Pixels {
    // colour (3 × f64) and id (u32)
    const BYTES_PER_PIXEL: u64 = 24 + 4;
    fn empty() -> Self {
        Pixels {
            colour: Vec::new(),
            ids: Vec::new(),
            dirty: 0..0,
        }
    }
    fn reserve(&mut self, pixels: usize) {
        let n = pixels.max(self.ids.len());
        self.colour.resize(n, Rgb::grey(0.0));
        self.ids.resize(n, PolygonIdBuffer::NONE);
    }
}

/// Runs `draw` with this thread's band depth buffer, `pixels` long (rows `width` wide) and
/// cleared to +∞, and the seconds the clearing took; `draw` returns what it touched. Only
/// the rows the last band touched are cleared: the rest still holds +∞.
fn with_depth<R>(
    pixels: usize,
    width: usize,
    draw: impl FnOnce(&mut [f64], f64) -> (R, Touched),
) -> (R, Touched) {
    with_record::<Depth, _>(pixels, |depth| {
        let start = Instant::now();
        clear_dirty(&mut depth.values, &mut depth.dirty, DepthBuffer::CLEAR);
        let (result, touched) = draw(&mut depth.values[..pixels], start.elapsed().as_secs_f64());
        depth.dirty = touched.pixels(width);
        (result, touched)
    })
}

/// One band's part of an output. A value, not a type parameter: the band's drawing (the
/// rasterizer, the sinks, the lighting), compiled for each model, precision and kernel, is
/// compiled once for both outputs.
pub enum Band<'a> {
    Framebuffer(FramebufferBand<'a>),
    Picture(PictureBand<'a>),
}

impl Band<'_> {
    /// Draws the band (rows `y0..y1`): `draw` fills the band's buffers, then the band is
    /// resolved into the output. Returns the band's covered pixels and the seconds spent
    /// clearing the band's buffers and resolving it.
    pub fn draw(
        self,
        target: Target,
        rows: (u32, u32),
        draw: &mut dyn FnMut(&mut BandBuffers<'_>),
    ) -> Resolved {
        match self {
            Band::Framebuffer(band) => draw_framebuffer_band(band, target, rows, draw),
            Band::Picture(band) => draw_picture_band(band, target, rows, draw),
        }
    }
}

/// A band of a [`Framebuffer`]: its slices of the colours and ids, and the polygons'
/// colours by id when its pixels take them from there.
pub struct FramebufferBand<'a> {
    colour: &'a mut [Rgb<f64>],
    ids: &'a mut [u32],
    background: Rgb<f64>,
    palette: Option<&'a [Rgb<f64>]>,
}

impl Output for Framebuffer {
    type Settings = ();
    type Palette = Vec<Rgb<f64>>;
    // colour (3 × f64) and id (u32)
    const BYTES_PER_PIXEL: u64 = 24 + 4;
    const SCRATCH_BYTES_PER_PIXEL: u64 = 0;

    fn reuse_or_allocate(
        reuse: Option<Self>,
        target: Target,
        background: Rgb<f64>,
        _: (),
    ) -> crate::Result<Self> {
        match reuse {
            Some(mut fb) if fb.target == target => {
                // Ids only: each band paints the background into the pixels nothing covered,
                // so no colour is written twice.
                fb.background = background;
                fb.polygons.clear();
                Ok(fb)
            }
            _ => Framebuffer::try_new(target, background),
        }
    }

    fn palette(&self, colours: &[Rgb<f64>], palette: &mut Vec<Rgb<f64>>) {
        palette.clear();
        palette.extend_from_slice(colours);
    }

    fn bands<'a>(&'a mut self, rows: u32, palette: Option<&'a Vec<Rgb<f64>>>) -> Vec<Band<'a>> {
        let pixels = rows as usize * self.width() as usize;
        let background = self.background;
        let palette = palette.map(Vec::as_slice);
        self.colour
            .chunks_mut(pixels)
            .zip(self.polygons.as_mut_slice().chunks_mut(pixels))
            .map(|(colour, ids)| {
                Band::Framebuffer(FramebufferBand {
                    colour,
                    ids,
                    background,
                    palette,
                })
            })
            .collect()
    }
}

/// [`Band::draw`] into a framebuffer's band: drawn in place, then the background painted.
fn draw_framebuffer_band(
    band: FramebufferBand<'_>,
    target: Target,
    (y0, y1): (u32, u32),
    draw: &mut dyn FnMut(&mut BandBuffers<'_>),
) -> Resolved {
    let FramebufferBand {
        colour,
        ids,
        background,
        palette,
    } = band;
    let width = target.width() as usize;
    let (resolved, _) = with_depth(colour.len(), width, |depth, clear| {
        let mut buffers = BandBuffers {
            y0,
            y1,
            width,
            colour,
            depth,
            ids,
            touched: Touched::NOTHING,
        };
        draw(&mut buffers);
        let start = Instant::now();
        let covered = match palette {
            Some(palette) => fill_background(buffers.colour, buffers.ids, background, |run, ids, _| {
                by_id(run, ids, palette, background)
            }),
            // the colours are in place
            None => fill_background(buffers.colour, buffers.ids, background, |_, _, _| {}),
        };
        (Resolved::since(start, covered, clear), buffers.touched)
    });
    resolved
}

/// A band of a [`Picture`]: its rows of 8-bit pixels (in the order they are stored: bottom
/// first when the picture's rows are), how to encode them, and the polygons' 8-bit colours
/// by id when its pixels take them from there.
pub struct PictureBand<'a> {
    pixels: &'a mut [Colour8],
    export: Export,
    background: Colour8,
    palette: Option<&'a [Colour8]>,
}

impl Output for Picture {
    type Settings = Export;
    type Palette = Vec<Colour8>;
    const BYTES_PER_PIXEL: u64 = 3;
    // the band's own colours and ids
    const SCRATCH_BYTES_PER_PIXEL: u64 = Pixels::BYTES_PER_PIXEL;

    fn reuse_or_allocate(
        reuse: Option<Self>,
        target: Target,
        background: Rgb<f64>,
        export: Export,
    ) -> crate::Result<Self> {
        match reuse {
            Some(mut picture) if picture.target == target => {
                picture.background = background;
                picture.export = export;
                Ok(picture)
            }
            _ => Picture::try_new(target, background, export),
        }
    }

    /// Each polygon's colour encoded and quantized once, as [`resolve`] would each of its
    /// pixels, in parallel (a dense mesh has tens of thousands).
    fn palette(&self, colours: &[Rgb<f64>], palette: &mut Vec<Colour8>) {
        let encoding = self.export.encoding;
        colours
            .par_iter()
            .with_min_len(PALETTE_TASK)
            .map(|&c| quantize(c, encoding))
            .collect_into_vec(palette);
    }

    fn bands<'a>(&'a mut self, rows: u32, palette: Option<&'a Vec<Colour8>>) -> Vec<Band<'a>> {
        let pixels = rows as usize * self.target.width() as usize;
        let (export, background) = (self.export, self.background.channels().map(to_8bit));
        let palette = palette.map(Vec::as_slice);
        let band = |pixels| {
            Band::Picture(PictureBand {
                pixels,
                export,
                background,
                palette,
            })
        };
        match export.rows {
            Rows::TopDown => self.canvas.pixels.chunks_mut(pixels).map(band).collect(),
            // Band b's rows are the b-th chunk from the end, row order reversed.
            Rows::BottomUp => self.canvas.pixels.rchunks_mut(pixels).map(band).collect(),
        }
    }
}

/// [`Band::draw`] into a picture's band: drawn into the thread's own colours and ids, then
/// encoded and quantized into the picture.
fn draw_picture_band(
    band: PictureBand<'_>,
    target: Target,
    (y0, y1): (u32, u32),
    draw: &mut dyn FnMut(&mut BandBuffers<'_>),
) -> Resolved {
    let width = target.width() as usize;
    let n = band.pixels.len();
    with_record::<Pixels, _>(n, |scratch| {
        let start = Instant::now();
        clear_dirty(&mut scratch.ids, &mut scratch.dirty, PolygonIdBuffer::NONE);
        let ids_cleared = start.elapsed().as_secs_f64();
        let (ids, colour) = (&mut scratch.ids[..n], &mut scratch.colour[..n]);
        let (clear, touched) = with_depth(n, width, |depth, depth_cleared| {
            let mut buffers = BandBuffers {
                y0,
                y1,
                width,
                colour,
                depth,
                ids,
                touched: Touched::NOTHING,
            };
            draw(&mut buffers);
            (ids_cleared + depth_cleared, buffers.touched)
        });
        scratch.dirty = touched.pixels(width);
        let start = Instant::now();
        let covered = resolve(band, width, &scratch.colour[..n], &scratch.ids[..n], touched);
        Resolved::since(start, covered, clear)
    })
}

/// A band's colours into its 8-bit pixels: the background where nothing covered, the shaded
/// pixels encoded ([`Encoding::encode`]) and quantized ([`to_8bit`]); returns the covered
/// count. Only the `touched` rows are read: every other pixel is background. Compiled for
/// the [`Simd`] level chosen.
fn resolve(band: PictureBand<'_>, width: usize, colour: &[Rgb<f64>], ids: &[u32], touched: Touched) -> u64 {
    Simd::chosen().run(Resolve {
        band,
        width,
        colour,
        ids,
        touched,
    })
}

/// [`resolve`]'s work, for [`Simd::run`].
struct Resolve<'a, 'b> {
    band: PictureBand<'a>,
    width: usize,
    colour: &'b [Rgb<f64>],
    ids: &'b [u32],
    touched: Touched,
}

impl Vectorized for Resolve<'_, '_> {
    type Output = u64;
    #[inline(always)]
    fn run(self) -> u64 {
        let Resolve {
            band,
            width,
            colour,
            ids,
            touched,
        } = self;
        let PictureBand {
            pixels,
            export,
            background,
            palette,
        } = band;
        let encoding = export.encoding;
        let background_run = [background; RUN];
        let write = |out: &mut [Colour8], colour: &[Rgb<f64>], ids: &[u32]| match palette {
            Some(palette) => fill_background(out, ids, background, |run, ids, _| {
                by_id(run, ids, palette, background)
            }),
            None => fill_background(out, ids, background, |run, _, start| {
                quantize_run(run, &colour[start..start + run.len()], encoding);
            }),
        };
        match export.rows {
            Rows::TopDown => {
                // the rows before and after the touched ones, then those
                let touched = touched.pixels(width);
                let (before, rest) = pixels.split_at_mut(touched.start);
                let (inside, after) = rest.split_at_mut(touched.len());
                paint(before, &background_run);
                paint(after, &background_run);
                write(inside, &colour[touched.clone()], &ids[touched])
            }
            Rows::BottomUp => {
                let rows = pixels.chunks_mut(width).rev().enumerate();
                let mut covered = 0;
                for (r, out) in rows {
                    if touched.holds(r) {
                        let row = r * width..(r + 1) * width;
                        covered += write(out, &colour[row.clone()], &ids[row]);
                    } else {
                        paint(out, &background_run);
                    }
                }
                covered
            }
        }
    }
}

/// A linear channel as an 8-bit value: encoded ([`Encoding::encode`]; nothing to do for
/// linear) and quantized ([`to_8bit`]).
#[inline(always)]
fn quantize_channel(v: f64, encoding: Encoding) -> u8 {
    match encoding {
        Encoding::Linear => to_8bit(v),
        encoding => to_8bit(encoding.encode(v)),
    }
}

/// A linear colour as an 8-bit pixel, channel by channel ([`quantize_channel`]).
#[inline(always)]
fn quantize(c: Rgb<f64>, encoding: Encoding) -> Colour8 {
    c.channels().map(|v| quantize_channel(v, encoding))
}

/// [`quantize`] of each colour into its pixel, as one loop over the channels (a run of
/// pixels is its colours' channels in the same order): the compiler vectorizes it, four or
/// eight channels an instruction, where pixel by pixel it did one.
#[inline(always)]
fn quantize_run(out: &mut [Colour8], colours: &[Rgb<f64>], encoding: Encoding) {
    let (out, values) = (out.as_flattened_mut(), Rgb::channels_of(colours));
    let mut each = |encoding| {
        for (o, &v) in out.iter_mut().zip(values) {
            *o = quantize_channel(v, encoding);
        }
    };
    // the encoding a constant in the loop the compiler vectorizes
    match encoding {
        Encoding::Linear => each(Encoding::Linear),
        encoding => each(encoding),
    }
}

/// Polygons' colours a task of [`Output::palette`] quantizes at least.
const PALETTE_TASK: usize = 4096;

/// Each pixel of a run its polygon's entry in `palette` (by its id); the background where
/// the id has none (`NONE`, no polygon: past the end of any palette). The one rule for
/// both outputs.
#[inline(always)]
fn by_id<P: Copy>(run: &mut [P], ids: &[u32], palette: &[P], background: P) {
    for (pixel, &id) in run.iter_mut().zip(ids) {
        *pixel = palette.get(id as usize).copied().unwrap_or(background);
    }
}

/// Every pixel of `out` set to the background, [`RUN`] at a time ([`copy_run`]).
#[inline(always)]
fn paint<P: Copy>(out: &mut [P], background_run: &[P; RUN]) {
    let mut runs = out.chunks_exact_mut(RUN);
    for run in &mut runs {
        copy_run(run, background_run);
    }
    runs.into_remainder().fill(background_run[0]);
}

/// Pixels looked at together by [`fill_background`]: a run of uncovered ones is one fill.
const RUN: usize = 16;

/// Every pixel of `out` nothing covered (its id `NONE`) set to `background`, every other
/// as `covered(run, ids, start)` writes it; returns the covered count. Most of a frame is
/// background, in long runs: those go [`RUN`] pixels a time, one test a run. A run with a
/// covered pixel (its pixels from index `start` of the band slice, and their ids) is
/// handed to `covered` whole, which may write every pixel of it in straight-line code (an
/// uncovered one from whatever its buffers hold), and then the background is put back
/// where nothing covered.
#[inline(always)]
fn fill_background<P: Copy>(
    out: &mut [P],
    ids: &[u32],
    background: P,
    mut covered: impl FnMut(&mut [P], &[u32], usize),
) -> u64 {
    // a run with a covered pixel, or the tail: written, then the background put back
    let mut mixed = |pixels: &mut [P], ids: &[u32], start: usize| {
        covered(pixels, ids, start);
        keep_background(pixels, ids, background)
    };
    let mut count = 0;
    // a run of background, copied whole ([`copy_run`])
    let background_run = [background; RUN];
    let runs = out.chunks_exact_mut(RUN).zip(ids.chunks_exact(RUN));
    for (run, (pixels, ids)) in runs.enumerate() {
        if PolygonIdBuffer::none_of(ids) {
            copy_run(pixels, &background_run);
            continue;
        }
        count += mixed(pixels, ids, run * RUN);
    }
    let tail = out.len() - out.len() % RUN;
    count + mixed(&mut out[tail..], &ids[tail..], tail)
}

/// A run of pixels set to `run`. Out of line on purpose: inlined, the compiler knew the run's
/// pixels were all one and stored them channel by channel (32 stores for sixteen 8-bit
/// pixels); here it copies the bytes with a few vector moves.
#[inline(never)]
fn copy_run<P: Copy>(pixels: &mut [P], run: &[P; RUN]) {
    pixels.copy_from_slice(run);
}

/// The background put back into the pixels of a run nothing covered; returns the covered
/// count. (Counted first, in one vector loop: most runs with a covered pixel are covered
/// whole, and then no pixel is looked at.)
#[inline(always)]
fn keep_background<P: Copy>(pixels: &mut [P], ids: &[u32], background: P) -> u64 {
    let none = PolygonIdBuffer::NONE;
    let covered: u64 = ids.iter().map(|&id| u64::from(id != none)).sum();
    if covered != ids.len() as u64 {
        for (pixel, _) in pixels.iter_mut().zip(ids).filter(|(_, id)| **id == none) {
            *pixel = background;
        }
    }
    covered
}

/// Bytes a render of `target` into output `O` needs at its peak, roughly: the output, the
/// band scratch of each thread (depth, the output's own band buffers, Phong's surfaces at the
/// widest), `band_pixels` pixels a band, and at most [`BAND_BYTES`] (a band the renderer
/// sizes itself: `band_pixels` is then the largest, [`BAND_PIXELS`](super::BAND_PIXELS), that
/// of a model with no record). The geometry is not counted (it scales with the mesh, not the
/// image).
pub fn estimated_bytes<O: Output>(target: Target, band_pixels: u64) -> u64 {
    // depth, the output's band buffers, Phong's surfaces in f64
    let scratch = Depth::BYTES_PER_PIXEL + O::SCRATCH_BYTES_PER_PIXEL + Surfaces::<f64>::BYTES_PER_PIXEL;
    let threads = rayon::current_num_threads() as u64;
    let band = (band_pixels * scratch).min(BAND_BYTES);
    target.pixel_count() as u64 * O::BYTES_PER_PIXEL + threads * band
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::xorshift;

    /// [`resolve`]'s pixel, written out: the background where nothing covered, else the colour
    /// encoded and quantized channel by channel.
    fn expected(c: Rgb<f64>, id: u32, encoding: Encoding, background: Colour8) -> Colour8 {
        match id {
            PolygonIdBuffer::NONE => background,
            _ => c.channels().map(|v| to_8bit(encoding.encode(v))),
        }
    }

    /// A thread's band buffers are cleared only in the rows the last band touched: every band
    /// must still find its depth all +∞ and its ids all `NONE`, however the bands before it
    /// (of other widths and heights, into a picture or a framebuffer) wrote and what rows
    /// they touched.
    #[test]
    fn every_band_is_drawn_into_buffers_cleared_for_it_whatever_the_bands_before_it_touched() {
        let mut random = xorshift(11);
        for step in 0..300 {
            let width = [5, 16, 37, 64][(random() % 4) as usize];
            let rows = 1 + (random() % 9) as usize;
            let first = (random() % rows as u64) as usize;
            let end = first + 1 + (random() % (rows - first) as u64) as usize;
            let touched = Touched { rows: (first, end) };
            let target = Target::new(width as u32, rows as u32).unwrap();
            let seed = random();
            let mut draw = |b: &mut BandBuffers<'_>| {
                assert!(
                    b.depth.iter().all(|&d| d == DepthBuffer::CLEAR),
                    "step {step}: depth"
                );
                assert!(
                    b.ids.iter().all(|&id| id == PolygonIdBuffer::NONE),
                    "step {step}: ids"
                );
                let mut value = xorshift(seed);
                for i in touched.pixels(width) {
                    if !value().is_multiple_of(4) {
                        (b.depth[i], b.ids[i]) = ((value() % 100) as f64 / 100.0, (value() % 50) as u32);
                    }
                }
                b.touched = touched;
            };
            let pixels = width * rows;
            if step % 3 == 0 {
                let (mut colour, mut ids) =
                    (vec![Rgb::grey(0.0); pixels], vec![PolygonIdBuffer::NONE; pixels]);
                let band = FramebufferBand {
                    colour: &mut colour,
                    ids: &mut ids,
                    background: Rgb::grey(0.5),
                    palette: None,
                };
                draw_framebuffer_band(band, target, (0, rows as u32), &mut draw);
            } else {
                let mut out = vec![[0; 3]; pixels];
                let band = PictureBand {
                    pixels: &mut out,
                    export: Export::default(),
                    background: [1, 2, 3],
                    palette: None,
                };
                draw_picture_band(band, target, (0, rows as u32), &mut draw);
            }
        }
    }

    /// A framebuffer's band resolved by polygon id (flat): every covered pixel its polygon's
    /// colour whatever its buffer held (a stale colour from an earlier frame), every other
    /// the background; widths with and without a tail shorter than a run.
    #[test]
    fn a_framebuffer_band_by_id_gives_each_covered_pixel_its_polygons_colour() {
        let mut random = xorshift(5);
        let palette: Vec<Rgb<f64>> = (0..7).map(|k| Rgb::new(k as f64, 0.5, -(k as f64))).collect();
        let background = Rgb::grey(0.25);
        for width in [32, 45, 16, 3] {
            let rows = 5;
            let pixels = width * rows;
            let target = Target::new(width as u32, rows as u32).unwrap();
            let stale = Rgb::grey(99.0);
            let (mut colour, mut ids) = (vec![stale; pixels], vec![PolygonIdBuffer::NONE; pixels]);
            let drawn: Vec<u32> = (0..pixels)
                .map(|i| match (i % 40 < 20, random() % 3) {
                    (true, _) | (false, 0) => PolygonIdBuffer::NONE,
                    _ => (random() % 7) as u32,
                })
                .collect();
            let band = FramebufferBand {
                colour: &mut colour,
                ids: &mut ids,
                background,
                palette: Some(&palette),
            };
            let mut draw = |b: &mut BandBuffers<'_>| {
                b.ids.copy_from_slice(&drawn);
                b.touched = Touched::whole(rows);
            };
            let resolved = draw_framebuffer_band(band, target, (0, rows as u32), &mut draw);
            let covered = drawn.iter().filter(|&&id| id != PolygonIdBuffer::NONE).count() as u64;
            assert_eq!(resolved.covered, covered, "width {width}: covered count");
            for i in 0..pixels {
                let want = match drawn[i] {
                    PolygonIdBuffer::NONE => background,
                    id => palette[id as usize],
                };
                assert_eq!(colour[i], want, "width {width}: pixel {i}");
            }
        }
    }

    /// With the polygons' colours by id (flat), and without (the colours the spans wrote).
    #[test]
    fn the_resolve_at_every_simd_level_writes_each_pixel_as_quantizing_it_alone_does() {
        let (width, rows) = (45, 7); // a tail shorter than a run in every row
        let pixels = width * rows;
        let mut random = xorshift(7);
        let mut unit = move || (random() >> 11) as f64 / (1u64 << 53) as f64;
        let specials = [
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            -0.0,
            1.0,
            0.5 / 255.0,
            1.5,
        ];
        let colour: Vec<Rgb<f64>> = (0..pixels)
            .map(|_| {
                let mut channel = || match (unit() * 12.0) as usize {
                    k @ 0..7 => specials[k],
                    _ => unit() * 1.2 - 0.1,
                };
                Rgb::new(channel(), channel(), channel())
            })
            .collect();
        // long runs of background (whole runs of 16 skipped), then mixed ones
        let random_ids: Vec<u32> = (0..pixels)
            .map(|i| match (i % 60 < 30, unit() < 0.5) {
                (true, _) | (false, true) => PolygonIdBuffer::NONE,
                (false, false) => (unit() * 9.0) as u32,
            })
            .collect();
        let background = [10, 20, 30];
        // the 9 polygons' own colours, for a resolve by id (the band's colours then stale)
        let by_polygon: Vec<Rgb<f64>> = colour.iter().rev().take(9).copied().collect();
        // every row of the band touched; then some, nothing covered in the others (where the
        // resolve reads nothing: the colours there are as random as elsewhere)
        for touched in [Touched::whole(rows), Touched { rows: (2, rows - 3) }] {
            let inside = |i: usize| touched.holds(i / width);
            let ids: Vec<u32> = (0..pixels)
                .map(|i| {
                    if inside(i) {
                        random_ids[i]
                    } else {
                        PolygonIdBuffer::NONE
                    }
                })
                .collect();
            let cases = [Encoding::Linear, Encoding::Srgb]
                .into_iter()
                .flat_map(|e| [Rows::TopDown, Rows::BottomUp].map(|r| (e, r)))
                .flat_map(|(e, r)| [false, true].map(|by_id| (e, r, by_id)));
            for (encoding, order, by_id) in cases {
                let export = Export {
                    encoding,
                    rows: order,
                };
                let picture = Picture::try_new(Target::new(1, 1).unwrap(), Rgb::grey(0.0), export).unwrap();
                let mut palette = Vec::new();
                picture.palette(&by_polygon, &mut palette);
                let palette = by_id.then_some(palette.as_slice());
                let pixel_colour = |i: usize| match (by_id, ids[i]) {
                    (true, PolygonIdBuffer::NONE) | (false, _) => colour[i],
                    (true, id) => by_polygon[id as usize],
                };
                let mut want = vec![[0; 3]; pixels];
                for y in 0..rows {
                    let to = match order {
                        Rows::TopDown => y,
                        Rows::BottomUp => rows - 1 - y,
                    };
                    for x in 0..width {
                        let i = y * width + x;
                        want[to * width + x] = expected(pixel_colour(i), ids[i], encoding, background);
                    }
                }
                let covered = ids.iter().filter(|&&id| id != PolygonIdBuffer::NONE).count() as u64;
                for simd in Simd::ALL.into_iter().filter(|s| s.available()) {
                    let mut out = vec![[0; 3]; pixels];
                    let band = PictureBand {
                        pixels: &mut out,
                        export,
                        background,
                        palette,
                    };
                    let count = simd.run(Resolve {
                        band,
                        width,
                        colour: &colour,
                        ids: &ids,
                        touched,
                    });
                    let name = simd.name();
                    assert_eq!(
                        count, covered,
                        "{name} {encoding:?} {order:?} {touched:?} by id {by_id}: covered count"
                    );
                    for i in 0..pixels {
                        assert_eq!(
                            out[i], want[i],
                            "{name} {encoding:?} {order:?} {touched:?} by id {by_id}: pixel {i}"
                        );
                    }
                }
            }
        }
    }
}
