//! Running a sweep: the scene prepared at each tessellation level, the reference rendered
//! once, every configuration measured and compared, the Pareto front marked.
//!
//! In: a [`Scene`], a [`SweepSpec`], and a callback told of each measurement as it starts
//! and how many are done (the CLI's progress bar). Out: a [`Sweep`].
//!
//! Timing is interleaved: round after round, every configuration in turn ([`Timing`]), until
//! each one's round medians agree within the spread asked for or the rounds run out. A
//! configuration's time is the median of its round medians, its noise band their
//! interquartile range; two configurations whose bands overlap are *tied* in time, and the
//! front ([`pareto_front`]) never prefers one of two tied points for its time. The
//! deterministic costs (evaluations, pixels, fragments) stand beside the time.
//!
//! The reference is the analytic one ([`crate::render::reference`]) when every object is a
//! primitive with an exact surface. Otherwise (an OBJ or a corrugated strip in the scene) it
//! is, as a stated fallback, Phong shading in f64 with perspective-correct interpolation at the
//! finest level swept: errors are then distances to the best this renderer does, not to the
//! truth. A scene without any tessellated primitive is swept at level 1 only.

use super::config::{Config, SweepSpec, Timing, has_tessellation_axis, level_scene, tessellation};
use super::measure::measure;
use super::metrics::{ErrorMetrics, error_metrics};
use super::pareto::{Point, cheapest_under_error, most_accurate_within, pareto_front, ties};
use crate::framebuffer::Framebuffer;
use crate::raster::Interpolation;
use crate::render::{Precision, Prepared, RenderOptions, prepare, reference, render};
use crate::scene::Scene;
use crate::shading::ShadingModel;
use serde::Serialize;

/// What the errors are measured against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReferenceKind {
    /// Exact surfaces and normals of the primitives, lit in f64.
    Analytic,
    /// Fallback: Phong, f64, perspective-correct, at the finest level.
    PhongF64Finest,
}

impl ReferenceKind {
    pub fn describe(self) -> &'static str {
        match self {
            ReferenceKind::Analytic => "the analytic reference (exact surfaces and normals, lit in f64)",
            ReferenceKind::PhongF64Finest => {
                "FALLBACK: Phong, f64, perspective-correct at the finest level (the scene has an \
                 object without an exact surface, so there is no analytic reference)"
            }
        }
    }
}

/// One configuration's results.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    #[serde(flatten)]
    pub config: Config,
    /// The objects' tessellations at this level, e.g. `uv_sphere 16x32; plane 8`.
    pub tessellation: String,
    /// Polygons in the scene's meshes at this level.
    pub polygons: u64,
    /// Median wall time per frame, milliseconds: the median of the round medians.
    pub ms_per_frame: f64,
    /// The noise band of the time: the round medians' first and third quartiles, ms.
    pub ms_band: (f64, f64),
    /// Each round's median, milliseconds, in round order.
    pub round_ms: Vec<f64>,
    /// Every timed run, milliseconds.
    pub samples_ms: Vec<f64>,
    /// Lighting evaluations per frame.
    pub evaluations: u64,
    /// Pixels covered (shaded) in the image.
    pub pixels: u64,
    /// Fragments that passed the depth test (overdraw included).
    pub fragments: u64,
    /// Against the reference; `None` when no pixel is covered by both.
    pub error: Option<ErrorMetrics>,
    /// On the Pareto front of time against RMS error.
    pub pareto: bool,
    /// The rows (by index, from 0) whose time is inside this one's noise band and whose
    /// error ties with this one's: the measurement cannot tell them apart.
    pub tied: Vec<usize>,
}

/// The first quartile, median and third quartile of `values` (linear interpolation between
/// order statistics; all three the value itself for one value).
pub fn quartiles(values: &[f64]) -> (f64, f64, f64) {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let at = |q: f64| {
        if v.is_empty() {
            return f64::NAN;
        }
        let x = q * (v.len() - 1) as f64;
        let (i, f) = (x.floor() as usize, x.fract());
        v[i] + (v[(i + 1).min(v.len() - 1)] - v[i]) * f
    };
    (at(0.25), at(0.5), at(0.75))
}

impl Row {
    pub fn rms(&self) -> Option<f64> {
        self.error.map(|e| e.rms)
    }

    /// The relative width of the noise band: interquartile range over the median.
    pub fn spread(&self) -> f64 {
        let (low, median, high) = quartiles(&self.round_ms);
        if median > 0.0 { (high - low) / median } else { 0.0 }
    }

    fn point(&self) -> Point {
        Point {
            time: self.ms_per_frame,
            band: self.ms_band,
            error: self.rms(),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Sweep {
    pub scene: String,
    pub width: u32,
    pub height: u32,
    pub reference: ReferenceKind,
    /// Pixels the reference covers.
    pub reference_pixels: u64,
    pub timing: Timing,
    /// Levels actually swept (level 1 only when nothing in the scene is tessellated).
    pub levels: Vec<f64>,
    pub rows: Vec<Row>,
    pub warnings: Vec<String>,
}

impl Sweep {
    fn points(&self) -> Vec<Point> {
        self.rows.iter().map(Row::point).collect()
    }

    /// The most accurate configuration within `budget_ms` per frame.
    pub fn most_accurate_within(&self, budget_ms: f64) -> Option<&Row> {
        most_accurate_within(&self.points(), budget_ms).map(|i| &self.rows[i])
    }

    /// The cheapest configuration with RMS error at most `max_error`.
    pub fn cheapest_under_error(&self, max_error: f64) -> Option<&Row> {
        cheapest_under_error(&self.points(), max_error).map(|i| &self.rows[i])
    }

    /// The configurations on the Pareto front, fastest first.
    pub fn front(&self) -> Vec<&Row> {
        let mut rows: Vec<&Row> = self.rows.iter().filter(|r| r.pareto).collect();
        rows.sort_by(|a, b| a.ms_per_frame.total_cmp(&b.ms_per_frame));
        rows
    }

    /// Marks the front from the rows' times and errors.
    pub fn mark_front(&mut self) {
        let points = self.points();
        let front = pareto_front(&points);
        for (i, (row, on)) in self.rows.iter_mut().zip(front).enumerate() {
            row.pareto = on;
            row.tied = (0..points.len())
                .filter(|&j| j != i && ties(points[i], points[j]))
                .collect();
        }
    }
}

/// The scene at the requested size.
fn sized(scene: &Scene, spec: &SweepSpec) -> Scene {
    let mut s = scene.clone();
    if let Some((w, h)) = spec.size {
        (s.width, s.height) = (w, h);
    }
    s
}

/// The reference image and its kind, from the finest level's prepared scene.
fn reference_for(finest: &Prepared) -> crate::Result<(Framebuffer, ReferenceKind)> {
    if finest.has_exact_surfaces() {
        return Ok((reference(finest)?, ReferenceKind::Analytic));
    }
    let options = RenderOptions {
        precision: Precision::F64,
        interpolation: Interpolation::PerspectiveCorrect,
        ..RenderOptions::new(ShadingModel::Phong)
    };
    Ok((
        render(finest, &options)?.framebuffer,
        ReferenceKind::PhongF64Finest,
    ))
}

/// Runs the sweep; `on_step(done, config)` is called before each configuration is measured,
/// with the number of configurations already measured.
pub fn run(scene: &Scene, spec: &SweepSpec, on_step: &mut dyn FnMut(usize, &Config)) -> crate::Result<Sweep> {
    spec.validate()?;
    let base = sized(scene, spec);
    let mut spec = spec.clone();
    if !has_tessellation_axis(&base) {
        spec.levels = vec![1.0];
    }
    let levels = spec.sorted_levels();
    let mut warnings = Vec::new();
    let mut prepared = Vec::with_capacity(levels.len());
    for &level in &levels {
        let s = level_scene(&base, level);
        let p = prepare(&s)?;
        for w in &p.warnings {
            if !warnings.contains(w) {
                warnings.push(w.clone());
            }
        }
        prepared.push((level, tessellation(&s), p));
    }
    let finest = &prepared.last().expect("at least one level").2;
    let (reference_image, kind) = reference_for(finest)?;
    let configs = spec.configs();
    let scene_of = |config: &Config| {
        prepared
            .iter()
            .find(|(level, _, _)| *level == config.level)
            .expect("every configured level is prepared")
    };
    // Round 1 measures every configuration and keeps its image for the error; later rounds
    // only time, in the same order, until the round medians agree.
    let mut rows = Vec::new();
    let mut done = 0;
    for config in &configs {
        on_step(done, config);
        done += 1;
        let (_, tess, p) = scene_of(config);
        let m = measure(p, &config.options(), spec.timing)?;
        rows.push(Row {
            config: *config,
            tessellation: tess.clone(),
            polygons: p.polygon_count() as u64,
            ms_per_frame: m.seconds * 1e3,
            ms_band: (m.seconds * 1e3, m.seconds * 1e3),
            round_ms: vec![m.seconds * 1e3],
            samples_ms: m.samples.iter().map(|s| s * 1e3).collect(),
            evaluations: m.render.counts.evaluations,
            pixels: m.render.counts.pixels,
            fragments: m.render.counts.fragments,
            error: error_metrics(&reference_image, &m.render.framebuffer),
            pareto: false,
            tied: Vec::new(),
        });
    }
    let settled = |rows: &[Row]| rows.iter().all(|r| r.spread() <= spec.timing.spread);
    for round in 2..=spec.timing.rounds {
        if round > Timing::MIN_ROUNDS && settled(&rows) {
            break;
        }
        for (config, row) in configs.iter().zip(rows.iter_mut()) {
            on_step(done, config);
            done += 1;
            let (_, _, p) = scene_of(config);
            let m = measure(p, &config.options(), spec.timing)?;
            row.round_ms.push(m.seconds * 1e3);
            row.samples_ms.extend(m.samples.iter().map(|s| s * 1e3));
        }
    }
    for row in &mut rows {
        let (low, median, high) = quartiles(&row.round_ms);
        row.ms_per_frame = median;
        row.ms_band = (low, high);
    }
    let mut sweep = Sweep {
        scene: base.name.clone(),
        width: base.width,
        height: base.height,
        reference: kind,
        reference_pixels: reference_image.covered_count() as u64,
        timing: spec.timing,
        levels,
        rows,
        warnings,
    };
    sweep.mark_front();
    Ok(sweep)
}
