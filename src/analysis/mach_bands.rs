//! Mach bands: breaks of the intensity profile at polygon edges, and what a viewer sees.
//!
//! In: a framebuffer (luminance of its linear colours, its polygon-id edge map) and the
//! [`Adjacency`] of the polygons drawn (which ids share a mesh edge).
//! Out: per edge crossing of every row and column, a [`Break`]: the C0 jump (flat shading's
//! step), the C1 kink (Gouraud's change of slope), its [`BreakKind`], and the band the
//! centre–surround model [`Dog`] predicts there ([`Band`]), visible when its Weber contrast
//! reaches [`WEBER_FRACTION`]; a [`Summary`] per image.
//!
//! Estimation, per crossing between pixels `i − 1` and `i` (both sides at least [`MIN_SIDE`]
//! pixels of one polygon each): each side's profile is extrapolated by the quadratic through
//! its three nearest samples to the pixel interval `[i − 1, i]` that contains the edge; the
//! jump is the smallest `|R(x) − L(x)|` on it (0 when the two cross there: exact for
//! Gouraud's rows, linear inside each polygon, whatever the subpixel position of the edge,
//! and to third order along columns, where a quad's values are not linear). The kink is the
//! difference of the two sides' slopes at the pixel boundary from the same quadratics.
//! A jump is a C0 break beyond [`BREAK_TOLERANCE`] + [`ESTIMATE_FACTOR`] × the sides' second
//! differences + [`SUBPIXEL_FACTOR`] × their per-pixel change; a kink is a C1 break beyond
//! the first two terms.
//! Crossings between polygons that share no edge (silhouettes, occlusion) are counted apart.

pub use super::perception::{Band, Dog, LUMINANCE_FLOOR, WEBER_FRACTION};
use super::{luminance, median};
use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::picture::plot::{LinePlot, PALETTE, Series, Style};
use crate::raster::PolygonIdBuffer;
use crate::render::Prepared;
use serde::Serialize;
use std::collections::{HashMap, HashSet};

/// A jump or kink of at most this (linear luminance units) is no break: exact arithmetic's zero.
pub const BREAK_TOLERANCE: f64 = 1e-9;
/// How many times the sides' second differences a break must exceed (extrapolation error).
pub const ESTIMATE_FACTOR: f64 = 2.0;
/// A jump must exceed this many times the sides' per-pixel change to be a C0 break: with the
/// edge somewhere inside a pixel, a smaller jump cannot be told apart from the slope where
/// the interpolant is not linear (a quad's Gouraud values along a column are rational in y).
/// Zero slope (flat shading) leaves every jump measurable.
pub const SUBPIXEL_FACTOR: f64 = 1.0;
/// Pixels of one polygon needed on each side of a crossing to measure it.
pub const MIN_SIDE: usize = 3;
/// Points of the pixel interval at which the two sides' extrapolations are compared.
const JUMP_SAMPLES: usize = 16;
/// Rows or columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Axis {
    Row,
    Column,
}

/// The luminance and polygon ids along one row or column.
#[derive(Clone, Debug)]
pub struct Profile {
    pub axis: Axis,
    /// The row's y or the column's x.
    pub line: u32,
    pub luminance: Vec<f64>,
    pub polygons: Vec<u32>,
}

impl Profile {
    pub fn row(fb: &Framebuffer, y: u32) -> Profile {
        let luminance = (0..fb.width()).map(|x| luminance(fb.get(x, y))).collect();
        let polygons = (0..fb.width()).map(|x| fb.polygons.get(x, y)).collect();
        Profile {
            axis: Axis::Row,
            line: y,
            luminance,
            polygons,
        }
    }

    pub fn column(fb: &Framebuffer, x: u32) -> Profile {
        let luminance = (0..fb.height()).map(|y| luminance(fb.get(x, y))).collect();
        let polygons = (0..fb.height()).map(|y| fb.polygons.get(x, y)).collect();
        Profile {
            axis: Axis::Column,
            line: x,
            luminance,
            polygons,
        }
    }

    /// Indices `i ≥ 1` where the polygon id changes from `i − 1` (the edge map's crossings).
    pub fn crossings(&self) -> impl Iterator<Item = usize> + '_ {
        (1..self.polygons.len()).filter(|&i| self.polygons[i] != self.polygons[i - 1])
    }
}

/// Which polygon ids share a mesh edge (ids numbered as the renderer numbers them: object
/// after object, each object's polygons in order).
#[derive(Clone, Debug, Default)]
pub struct Adjacency {
    pairs: HashSet<(u32, u32)>,
}

impl Adjacency {
    /// From meshes in drawing order; polygons sharing two consecutive corners (by vertex
    /// index) are neighbours.
    pub fn of_meshes<'a>(meshes: impl IntoIterator<Item = &'a Mesh>) -> Adjacency {
        let mut pairs = HashSet::new();
        let mut first = 0u32;
        for mesh in meshes {
            let mut edges: HashMap<(usize, usize), Vec<u32>> = HashMap::new();
            for (p, polygon) in mesh.polygons().enumerate() {
                for k in 0..polygon.len() {
                    let (a, b) = (polygon[k], polygon[(k + 1) % polygon.len()]);
                    edges
                        .entry((a.min(b), a.max(b)))
                        .or_default()
                        .push(first + p as u32);
                }
            }
            for ids in edges.values() {
                for &a in ids {
                    for &b in ids {
                        if a != b {
                            pairs.insert((a, b));
                        }
                    }
                }
            }
            first += mesh.polygon_count() as u32;
        }
        Adjacency { pairs }
    }

    pub fn of_prepared(prepared: &Prepared) -> Adjacency {
        Self::of_meshes(prepared.objects.iter().map(|o| &o.mesh))
    }

    pub fn shares_edge(&self, a: u32, b: u32) -> bool {
        self.pairs.contains(&(a, b))
    }
}

/// What an edge does to the profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum BreakKind {
    /// A jump in value (flat shading).
    C0,
    /// Continuous, with a jump in slope (Gouraud).
    C1,
    /// Neither, within the estimate's tolerance.
    Smooth,
}

impl BreakKind {
    /// `C0`, `C1` or `smooth`.
    pub fn name(self) -> &'static str {
        match self {
            BreakKind::C0 => "C0",
            BreakKind::C1 => "C1",
            BreakKind::Smooth => "smooth",
        }
    }
}

/// One measured crossing of a shared polygon edge.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Break {
    pub axis: Axis,
    pub line: u32,
    /// The first pixel past the edge.
    pub position: usize,
    pub before: u32,
    pub after: u32,
    /// Mean luminance of the two pixels either side.
    pub value: f64,
    /// Signed C0 jump `R − L` at the edge.
    pub jump: f64,
    /// Signed change of slope, per pixel.
    pub kink: f64,
    /// The smallest |jump| that would have counted as a C0 break here.
    pub c0_limit: f64,
    pub kind: BreakKind,
    pub band: Option<Band>,
}

impl Break {
    /// The jump as a Weber fraction `|ΔL| / L`.
    pub fn contrast(&self) -> f64 {
        self.jump.abs() / self.value.max(LUMINANCE_FLOOR)
    }
}

/// The C0 jump and C1 kink at the crossing before index `i`, when both sides are measurable.
fn measure(s: &[f64], ids: &[u32], i: usize) -> Option<Estimate> {
    if i < MIN_SIDE || i + MIN_SIDE > s.len() {
        return None;
    }
    let same = |range: std::ops::Range<usize>, id: u32| ids[range].iter().all(|&x| x == id);
    if !same(i - MIN_SIDE..i, ids[i - 1]) || !same(i..i + MIN_SIDE, ids[i]) {
        return None;
    }
    let (l1, l2, l3) = (s[i - 1], s[i - 2], s[i - 3]);
    let (r0, r1, r2) = (s[i], s[i + 1], s[i + 2]);
    let (dl, dr) = (l1 - l2, r1 - r0);
    let (cl, cr) = (l1 - 2.0 * l2 + l3, r2 - 2.0 * r1 + r0);
    // Each side's quadratic through its three samples, u pixels past its nearest sample:
    // L(u) = l1 + u (dl + cl/2) + u² cl/2 (u ≥ 0 towards the edge), R likewise mirrored.
    let left = |u: f64| l1 + u * (dl + cl / 2.0) + u * u * cl / 2.0;
    let right = |u: f64| r0 + u * (dr - cr / 2.0) + u * u * cr / 2.0;
    // J(x) = R(x) − L(x) on [i − 1, i]: the smallest |J| there (0 if it changes sign).
    let j = |f: f64| right(f - 1.0) - left(f);
    let samples: Vec<f64> = (0..=JUMP_SAMPLES)
        .map(|k| j(k as f64 / JUMP_SAMPLES as f64))
        .collect();
    let changes_sign = samples.windows(2).any(|w| w[0] * w[1] <= 0.0);
    let jump = if changes_sign {
        0.0
    } else {
        samples
            .iter()
            .copied()
            .min_by(|a, b| a.abs().total_cmp(&b.abs()))
            .unwrap_or(0.0)
    };
    // Slopes at the pixel boundary i − ½ from the same quadratics.
    let kink = (dr - cr) - (dl + cl);
    Some(Estimate {
        jump,
        kink,
        curvature: cl.abs().max(cr.abs()),
        slope: dl.abs().max(dr.abs()),
    })
}

/// A crossing's measured jump and kink, and what limits their precision.
struct Estimate {
    jump: f64,
    kink: f64,
    /// The larger second difference of the two sides.
    curvature: f64,
    /// The larger per-pixel change of the two sides.
    slope: f64,
}

impl Estimate {
    /// The smallest jump that is a C0 break: beyond the quadratic's error, and beyond
    /// [`SUBPIXEL_FACTOR`] × one pixel's change (the edge lies somewhere inside a pixel).
    fn c0_limit(&self) -> f64 {
        BREAK_TOLERANCE + ESTIMATE_FACTOR * self.curvature + SUBPIXEL_FACTOR * self.slope
    }

    fn kind(&self) -> BreakKind {
        if self.jump.abs() > self.c0_limit() {
            BreakKind::C0
        } else if self.kink.abs() > BREAK_TOLERANCE + ESTIMATE_FACTOR * self.curvature {
            BreakKind::C1
        } else {
            BreakKind::Smooth
        }
    }
}

/// The strongest centre–surround response within 2 σ_s of the crossing before `i`, on the
/// pixels of the two polygons that meet there (not across a silhouette further on).
fn band_near(response: &[f64], s: &[f64], ids: &[u32], i: usize, dog: &Dog) -> Option<Band> {
    let reach = (2.0 * dog.surround_sigma).ceil() as usize;
    let (before, after) = (ids[i - 1], ids[i]);
    let left = (i.saturating_sub(reach)..i)
        .rev()
        .take_while(|&k| ids[k] == before)
        .last()?;
    let right = (i..(i + reach).min(s.len()))
        .take_while(|&k| ids[k] == after)
        .last()?;
    let at = (left..=right).max_by(|&a, &b| response[a].abs().total_cmp(&response[b].abs()))?;
    Some(Band {
        position: at,
        contrast: response[at] / s[at].max(LUMINANCE_FLOOR),
    })
}

/// The crossings of one profile: measured breaks at shared edges, and how many other
/// crossings there were (silhouettes, occlusions, unmeasurable narrow polygons).
pub fn profile_breaks(profile: &Profile, adjacency: &Adjacency, dog: &Dog) -> (Vec<Break>, Tally) {
    let (s, ids) = (&profile.luminance, &profile.polygons);
    let mut tally = Tally::default();
    let mut breaks = Vec::new();
    let mut response: Option<Vec<f64>> = None;
    for i in profile.crossings() {
        let (before, after) = (ids[i - 1], ids[i]);
        if before == PolygonIdBuffer::NONE
            || after == PolygonIdBuffer::NONE
            || !adjacency.shares_edge(before, after)
        {
            tally.other += 1;
            continue;
        }
        let Some(estimate) = measure(s, ids, i) else {
            tally.unmeasured += 1;
            continue;
        };
        let response = response.get_or_insert_with(|| dog.response(s));
        breaks.push(Break {
            axis: profile.axis,
            line: profile.line,
            position: i,
            before,
            after,
            value: (s[i - 1] + s[i]) / 2.0,
            jump: estimate.jump,
            kink: estimate.kink,
            c0_limit: estimate.c0_limit(),
            kind: estimate.kind(),
            band: band_near(response, s, ids, i, dog),
        });
    }
    (breaks, tally)
}

/// Crossings not measured as breaks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Tally {
    /// Between polygons sharing no edge, or a polygon and the background.
    pub other: usize,
    /// At a shared edge, but a side narrower than [`MIN_SIDE`] pixels.
    pub unmeasured: usize,
}

/// Every row's and column's breaks, and their summaries.
#[derive(Clone, Debug, Serialize)]
pub struct MachBandReport {
    pub breaks: Vec<Break>,
    /// Along the rows (scanlines): exact for Gouraud, linear along a row inside a polygon.
    pub rows: Summary,
    /// Along the columns: Gouraud's values there are linear only for triangles (a quad's
    /// change regime at its vertices' rows), so jumps are estimates.
    pub columns: Summary,
}

/// Counts and magnitudes along one axis of an image.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Summary {
    pub measured: usize,
    pub c0: usize,
    pub c1: usize,
    pub smooth: usize,
    pub other_crossings: usize,
    pub unmeasured: usize,
    pub max_jump: f64,
    /// Median |jump| of the C0 breaks.
    pub median_jump: f64,
    /// Median Weber contrast `|jump| / L` of the C0 breaks.
    pub median_c0_contrast: f64,
    pub max_kink: f64,
    /// Median |kink| over every measured break.
    pub median_kink: f64,
    /// Breaks where the centre–surround model predicts a visible band.
    pub visible_bands: usize,
}

impl Summary {
    fn of<'a>(breaks: impl Iterator<Item = &'a Break> + Clone, tally: Tally) -> Summary {
        let c0 = || breaks.clone().filter(|b| b.kind == BreakKind::C0);
        Summary {
            measured: breaks.clone().count(),
            c0: c0().count(),
            c1: breaks.clone().filter(|b| b.kind == BreakKind::C1).count(),
            smooth: breaks.clone().filter(|b| b.kind == BreakKind::Smooth).count(),
            other_crossings: tally.other,
            unmeasured: tally.unmeasured,
            max_jump: breaks.clone().map(|b| b.jump.abs()).fold(0.0, f64::max),
            median_jump: median(c0().map(|b| b.jump.abs())),
            median_c0_contrast: median(c0().map(Break::contrast)),
            max_kink: breaks.clone().map(|b| b.kink.abs()).fold(0.0, f64::max),
            median_kink: median(breaks.clone().map(|b| b.kink.abs())),
            visible_bands: breaks
                .filter(|b| b.band.is_some_and(|band| band.is_visible()))
                .count(),
        }
    }
}

/// The breaks along every row and every column of `fb`.
pub fn mach_bands(fb: &Framebuffer, adjacency: &Adjacency, dog: &Dog) -> MachBandReport {
    let mut breaks = Vec::new();
    let mut tallies = [Tally::default(); 2];
    let profiles = (0..fb.height())
        .map(|y| Profile::row(fb, y))
        .chain((0..fb.width()).map(|x| Profile::column(fb, x)));
    for profile in profiles {
        let (b, t) = profile_breaks(&profile, adjacency, dog);
        breaks.extend(b);
        let tally = &mut tallies[usize::from(profile.axis == Axis::Column)];
        tally.other += t.other;
        tally.unmeasured += t.unmeasured;
    }
    let along = |axis: Axis| breaks.iter().filter(move |b| b.axis == axis);
    let rows = Summary::of(along(Axis::Row), tallies[0]);
    let columns = Summary::of(along(Axis::Column), tallies[1]);
    MachBandReport {
        breaks,
        rows,
        columns,
    }
}

/// The row with the most measured breaks (the plot's scanline), if any.
pub fn busiest_row(report: &MachBandReport) -> Option<u32> {
    let mut counts: HashMap<u32, usize> = HashMap::new();
    for b in report.breaks.iter().filter(|b| b.axis == Axis::Row) {
        *counts.entry(b.line).or_default() += 1;
    }
    counts
        .into_iter()
        .max_by_key(|&(line, n)| (n, std::cmp::Reverse(line)))
        .map(|(line, _)| line)
}

/// The plot of one scanline: its luminance, the perceived (centre–surround) profile, and the
/// polygon edges the row crosses (from the edge map) as vertical lines.
pub fn profile_plot(fb: &Framebuffer, y: u32, dog: &Dog, title: &str) -> LinePlot {
    let profile = Profile::row(fb, y);
    let perceived = dog.perceived(&profile.luminance);
    let covered = |i: &usize| profile.polygons[*i] != PolygonIdBuffer::NONE;
    let series = |name: &str, values: &[f64], colour| {
        let points = (0..values.len())
            .filter(covered)
            .map(|i| (i as f64, values[i]))
            .collect();
        Series::new(name, points, colour, Style::Line)
    };
    LinePlot {
        title: title.to_string(),
        x_label: "x (pixels along the scanline)".into(),
        y_label: "luminance Y".into(),
        series: vec![
            series("luminance of the render", &profile.luminance, PALETTE[0]),
            series("perceived (centre–surround model)", &perceived, PALETTE[1]),
        ],
        markers: fb.polygons.edge_crossings(y).map(|x| x as f64 - 0.5).collect(),
        marker_label: "polygon edges".into(),
        headroom: 0.3,
        width: 1200,
        height: 560,
        ..Default::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(values: Vec<f64>, ids: Vec<u32>) -> Profile {
        Profile {
            axis: Axis::Row,
            line: 0,
            luminance: values,
            polygons: ids,
        }
    }

    fn neighbours() -> Adjacency {
        Adjacency {
            pairs: [(0, 1), (1, 0)].into_iter().collect(),
        }
    }

    #[test]
    fn a_step_is_c0_a_kink_is_c1_and_a_line_through_the_edge_is_smooth() {
        let ids: Vec<u32> = (0..12).map(|i| u32::from(i >= 6)).collect();
        let step: Vec<f64> = (0..12).map(|i| if i >= 6 { 0.6 } else { 0.5 }).collect();
        let kink: Vec<f64> = (0..12).map(|i| 0.5 + 0.01 * (i as f64 - 5.3).abs()).collect();
        let line: Vec<f64> = (0..12).map(|i| 0.2 + 0.03 * i as f64).collect();
        let first =
            |v: Vec<f64>| profile_breaks(&profile(v, ids.clone()), &neighbours(), &Dog::STANDARD).0[0];
        let b = first(step);
        assert_eq!(b.kind, BreakKind::C0);
        assert!((b.jump - 0.1).abs() < 1e-12);
        let b = first(kink);
        assert_eq!(b.kind, BreakKind::C1);
        assert!(b.jump.abs() < 1e-12, "a kink between the centres has no jump");
        assert!((b.kink - 0.02).abs() < 1e-12);
        assert_eq!(first(line).kind, BreakKind::Smooth);
    }
}
