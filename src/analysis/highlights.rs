//! Highlights: where Gouraud misses a highlight or makes it too big (the lecture's
//! "Problems with Gouraud shading"), against Phong and the analytic reference.
//!
//! In: three *specular-only* framebuffers of one prepared scene (rendered by the caller with
//! `k_a = k_d = 0`): Gouraud, Phong, and the reference, whose polygon buffer holds object
//! indices; the [`ObjectIds`] saying which object each polygon id belongs to.
//! Out: a [`HighlightReport`]: per object, the peak specular (luminance) of each image and
//! the highlight's area, the pixels at or above [`HALF_PEAK`] of that image's peak on the
//! object; per polygon with a highlight, the same restricted to the polygon's pixels (as the
//! Gouraud render's edge map assigns them), and the verdicts:
//! - **miss**: the reference's brightest pixel in the polygon is an interior pixel (its four
//!   neighbours in the same polygon) and at least [`HALF_PEAK`] of the object's reference
//!   peak, while Gouraud's brightest pixel there is below [`MISS_FRACTION`] of it;
//! - **found** (Phong): Phong's peak there is within [`FOUND_FRACTION`] of the reference's;
//! - **oversize**: Gouraud's highlight area is larger than the reference's;
//! - **Phong's offset**: how far (in pixels) Phong's brightest pixel in the polygon lies from
//!   the reference's. With screen-linear interpolation under a perspective camera the
//!   interpolated position is not the point seen, so even on a flat polygon with equal normals
//!   Phong's highlight moves (it can leave the screen); perspective-correct interpolation puts
//!   it back within a pixel.
//!
//! An image whose peak on an object is below [`LISTED_FRACTION`] of the reference's has no
//! highlight there: its areas are 0 (half of a near-zero peak would mark noise).
//!
//! Invariant: the three images must have one size; pixels the reference does not cover count
//! as 0 for it.

use super::luminance;
use crate::error::{Error, Result};
use crate::framebuffer::Framebuffer;
use crate::illum::Material;
use crate::math::Rgb;
use crate::raster::Interpolation;
use crate::raster::PolygonIdBuffer;
use crate::render::{Prepared, RenderOptions, reference, render};
use crate::shading::ShadingModel;
use serde::Serialize;

/// A highlight's extent: the pixels at or above this fraction of its peak (full width at
/// half maximum, in two dimensions).
pub const HALF_PEAK: f64 = 0.5;
/// Gouraud misses a polygon's highlight when its brightest pixel there is below this
/// fraction of the reference's.
pub const MISS_FRACTION: f64 = 0.5;
/// Phong finds a highlight when its peak is within this fraction of the reference's:
/// `|phong − reference| ≤ FOUND_FRACTION · reference`.
pub const FOUND_FRACTION: f64 = 0.1;
/// A polygon is listed when its reference or Gouraud peak reaches this fraction of the
/// object's reference peak.
pub const LISTED_FRACTION: f64 = 0.1;

/// Which object each polygon id belongs to (ids numbered object after object).
#[derive(Clone, Debug)]
pub struct ObjectIds {
    first: Vec<u32>,
}

impl ObjectIds {
    pub fn of_prepared(prepared: &Prepared) -> ObjectIds {
        Self::from_counts(prepared.objects.iter().map(|o| o.mesh.polygon_count()))
    }

    pub fn from_counts(counts: impl IntoIterator<Item = usize>) -> ObjectIds {
        let mut first = vec![0u32];
        for c in counts {
            first.push(first.last().copied().unwrap_or(0) + c as u32);
        }
        ObjectIds { first }
    }

    pub fn object_count(&self) -> usize {
        self.first.len() - 1
    }

    /// The object of polygon `id`, `None` for [`PolygonIdBuffer::NONE`] or out of range.
    pub fn object_of(&self, id: u32) -> Option<usize> {
        let o = self.first.partition_point(|&f| f <= id);
        (o >= 1 && o < self.first.len()).then(|| o - 1)
    }
}

/// Peaks and areas of one object.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ObjectHighlight {
    pub object: usize,
    pub gouraud_peak: f64,
    pub phong_peak: f64,
    pub reference_peak: f64,
    pub gouraud_area: usize,
    pub phong_area: usize,
    pub reference_area: usize,
}

impl ObjectHighlight {
    pub fn oversize(&self) -> bool {
        self.gouraud_area > self.reference_area
    }
}

/// Peaks, areas and verdicts of one polygon.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PolygonHighlight {
    pub polygon: u32,
    pub object: usize,
    pub pixels: usize,
    pub gouraud_peak: f64,
    pub phong_peak: f64,
    pub reference_peak: f64,
    pub gouraud_area: usize,
    pub phong_area: usize,
    pub reference_area: usize,
    /// The reference's highlight peaks in this polygon's interior.
    pub reference_inside: bool,
    pub miss: bool,
    pub phong_found: bool,
    pub oversize: bool,
    /// Distance in pixels from the reference's brightest pixel in the polygon to Phong's.
    pub phong_offset: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct HighlightReport {
    pub objects: Vec<ObjectHighlight>,
    pub polygons: Vec<PolygonHighlight>,
}

impl HighlightReport {
    pub fn misses(&self) -> impl Iterator<Item = &PolygonHighlight> {
        self.polygons.iter().filter(|p| p.miss)
    }
}

/// Per-pixel specular luminance of a framebuffer.
fn specular(fb: &Framebuffer) -> Vec<f64> {
    fb.colour.iter().map(|&c| luminance(c)).collect()
}

/// The three images' values, and the object of each pixel in each.
struct Images {
    width: usize,
    ids: Vec<u32>,
    objects: Vec<Option<usize>>,
    reference_objects: Vec<Option<usize>>,
    values: [Vec<f64>; 3],
}

const GOURAUD: usize = 0;
const PHONG: usize = 1;
const REFERENCE: usize = 2;

impl Images {
    fn value(&self, model: usize, i: usize) -> f64 {
        let covered = if model == REFERENCE {
            self.reference_objects[i]
        } else {
            self.objects[i]
        };
        if covered.is_some() {
            self.values[model][i]
        } else {
            0.0
        }
    }

    fn object_at(&self, model: usize, i: usize) -> Option<usize> {
        if model == REFERENCE {
            self.reference_objects[i]
        } else {
            self.objects[i]
        }
    }

    /// Distance in pixels between pixels `a` and `b`.
    fn distance(&self, a: usize, b: usize) -> f64 {
        let (ax, ay) = ((a % self.width) as f64, (a / self.width) as f64);
        let (bx, by) = ((b % self.width) as f64, (b / self.width) as f64);
        (ax - bx).hypot(ay - by)
    }

    fn is_interior(&self, i: usize) -> bool {
        let (x, y, w) = (i % self.width, i / self.width, self.width);
        let h = self.ids.len() / w;
        x > 0
            && y > 0
            && x + 1 < w
            && y + 1 < h
            && [i - 1, i + 1, i - w, i + w]
                .iter()
                .all(|&j| self.ids[j] == self.ids[i])
    }
}

/// The highlight analysis of three specular-only images of one scene.
pub fn highlights(
    gouraud: &Framebuffer,
    phong: &Framebuffer,
    reference: &Framebuffer,
    ids: &ObjectIds,
) -> Result<HighlightReport> {
    let size = |fb: &Framebuffer| (fb.width(), fb.height());
    if size(gouraud) != size(phong) || size(gouraud) != size(reference) {
        return Err(Error::input(
            "highlights",
            "the Gouraud, Phong and reference images differ in size",
        ));
    }
    let polygon_ids = gouraud.polygons.as_slice().to_vec();
    let images = Images {
        width: gouraud.width() as usize,
        objects: polygon_ids.iter().map(|&id| ids.object_of(id)).collect(),
        reference_objects: reference
            .polygons
            .as_slice()
            .iter()
            .map(|&o| (o != PolygonIdBuffer::NONE && (o as usize) < ids.object_count()).then_some(o as usize))
            .collect(),
        ids: polygon_ids,
        values: [specular(gouraud), specular(phong), specular(reference)],
    };
    let objects: Vec<ObjectHighlight> = (0..ids.object_count())
        .map(|o| object_highlight(&images, o))
        .collect();
    let polygons = polygon_highlights(&images, &objects);
    Ok(HighlightReport { objects, polygons })
}

fn object_highlight(images: &Images, object: usize) -> ObjectHighlight {
    let n = images.ids.len();
    let peak = |m: usize| {
        (0..n)
            .filter(|&i| images.object_at(m, i) == Some(object))
            .map(|i| images.value(m, i))
            .fold(0.0, f64::max)
    };
    let peaks = [peak(GOURAUD), peak(PHONG), peak(REFERENCE)];
    let area = |m: usize| {
        if peaks[m] < LISTED_FRACTION * peaks[REFERENCE] {
            return 0; // no highlight at all in this image
        }
        (0..n)
            .filter(|&i| images.object_at(m, i) == Some(object) && above_half(images.value(m, i), peaks[m]))
            .count()
    };
    ObjectHighlight {
        object,
        gouraud_peak: peaks[GOURAUD],
        phong_peak: peaks[PHONG],
        reference_peak: peaks[REFERENCE],
        gouraud_area: area(GOURAUD),
        phong_area: area(PHONG),
        reference_area: area(REFERENCE),
    }
}

fn above_half(value: f64, peak: f64) -> bool {
    peak > 0.0 && value >= HALF_PEAK * peak
}

fn polygon_highlights(images: &Images, objects: &[ObjectHighlight]) -> Vec<PolygonHighlight> {
    let mut pixels: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
    for (i, &id) in images.ids.iter().enumerate() {
        if images.objects[i].is_some() {
            pixels.entry(id).or_default().push(i);
        }
    }
    pixels
        .into_iter()
        .filter_map(|(id, px)| {
            let object = images.objects[px[0]]?;
            let o = &objects[object];
            let object_peaks = [o.gouraud_peak, o.phong_peak, o.reference_peak];
            let peak_of = |m: usize| px.iter().map(|&i| images.value(m, i)).fold(0.0, f64::max);
            let exists = |m: usize| object_peaks[m] >= LISTED_FRACTION * o.reference_peak;
            let area = |m: usize| {
                if !exists(m) {
                    return 0;
                }
                px.iter()
                    .filter(|&&i| above_half(images.value(m, i), object_peaks[m]))
                    .count()
            };
            let (g, p, r) = (peak_of(GOURAUD), peak_of(PHONG), peak_of(REFERENCE));
            let listed = o.reference_peak > 0.0 && r.max(g) >= LISTED_FRACTION * o.reference_peak;
            if !listed {
                return None;
            }
            let brightest_in = |m: usize| {
                px.iter()
                    .copied()
                    .max_by(|&a, &b| images.value(m, a).total_cmp(&images.value(m, b)))
            };
            let brightest = brightest_in(REFERENCE);
            let phong_offset = match (brightest, brightest_in(PHONG)) {
                (Some(a), Some(b)) => images.distance(a, b),
                _ => 0.0,
            };
            let reference_inside =
                brightest.is_some_and(|i| images.is_interior(i)) && r >= HALF_PEAK * o.reference_peak;
            let (gouraud_area, reference_area) = (area(GOURAUD), area(REFERENCE));
            Some(PolygonHighlight {
                polygon: id,
                object,
                pixels: px.len(),
                gouraud_peak: g,
                phong_peak: p,
                reference_peak: r,
                gouraud_area,
                phong_area: area(PHONG),
                reference_area,
                reference_inside,
                miss: reference_inside && g < MISS_FRACTION * r,
                phong_found: r > 0.0 && (p - r).abs() <= FOUND_FRACTION * r,
                oversize: gouraud_area > reference_area,
                phong_offset,
            })
        })
        .collect()
}

/// The scene with every material's `k_a = k_d = 0` (and no transmission): specular only.
pub fn specular_only(prepared: &Prepared) -> Result<Prepared> {
    let mut p = prepared.clone();
    for o in &mut p.objects {
        let m = o.material;
        o.material = Material::new(Rgb::zero(), Rgb::zero(), m.specular(), m.shininess())?;
    }
    Ok(p)
}

/// The image highlights are judged against, and what it is: the analytic reference when
/// every object has an exact surface, else perspective-correct Phong (exact for flat faces
/// with their own normals), its polygon buffer turned into object indices.
pub fn reference_image(specular: &Prepared) -> Result<(Framebuffer, &'static str)> {
    Ok(if specular.has_exact_surfaces() {
        (
            reference(specular)?,
            "the analytic reference (exact surfaces and normals)",
        )
    } else {
        let mut options = RenderOptions::new(ShadingModel::Phong);
        options.interpolation = Interpolation::PerspectiveCorrect;
        let mut fb = render(specular, &options)?.framebuffer;
        // The reference's polygon buffer holds object indices.
        let ids = ObjectIds::of_prepared(specular);
        let objects: Vec<u32> = fb
            .polygons
            .as_slice()
            .iter()
            .map(|&id| ids.object_of(id).map_or(u32::MAX, |o| o as u32))
            .collect();
        for (i, o) in objects.into_iter().enumerate() {
            let (x, y) = (i as u32 % fb.width(), i as u32 / fb.width());
            fb.polygons.set(x, y, o);
        }
        (
            fb,
            "perspective-correct Phong (no analytic surface: exact for flat faces with their own normals)",
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygon_ids_map_to_their_objects() {
        let ids = ObjectIds::from_counts([3, 0, 2]);
        let objects: Vec<_> = (0..6).map(|i| ids.object_of(i)).collect();
        assert_eq!(objects, [Some(0), Some(0), Some(0), Some(2), Some(2), None]);
        assert_eq!(ids.object_of(PolygonIdBuffer::NONE), None);
    }
}
