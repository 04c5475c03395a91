//! What a sweep covers: the configurations (model × level × precision × interpolation), the
//! timing protocol, and the scene at each tessellation level.
//!
//! A level is a factor on every primitive's tessellation counts (sphere stacks and slices,
//! plane divisions, cylinder slices and stacks; an icosphere gains `log2(level)` subdivisions).
//! OBJ meshes and corrugated strips (whose ridges are their shape, not a tessellation) are left
//! as they are.

use crate::error::Error;
use crate::raster::Interpolation;
use crate::render::{Precision, RenderOptions};
use crate::scene::{Scene, Shape};
use crate::shading::ShadingModel;
use serde::{Serialize, Serializer};

/// The default tessellation levels: half, once, twice, four and eight times the scene's own.
pub const DEFAULT_LEVELS: [f64; 5] = [0.5, 1.0, 2.0, 4.0, 8.0];
/// The largest level factor accepted.
pub const MAX_LEVEL: f64 = 1024.0;
/// The most timed runs (or warm-up runs) accepted per configuration.
/// The most rounds of timing.
pub const MAX_ROUNDS: u32 = 100;

pub const MAX_RUNS: u32 = 1000;

/// One point of the sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Config {
    pub model: ShadingModel,
    pub level: f64,
    pub precision: Precision,
    #[serde(serialize_with = "interpolation_name")]
    pub interpolation: Interpolation,
}

/// `screen-linear` or `perspective-correct`.
fn interpolation_name<S: Serializer>(i: &Interpolation, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(i.name())
}

impl Config {
    pub fn options(&self) -> RenderOptions {
        RenderOptions {
            precision: self.precision,
            interpolation: self.interpolation,
            ..RenderOptions::new(self.model)
        }
    }
}

/// How each configuration is timed: in rounds, every configuration in turn (interleaved, so a
/// slow spell of a shared machine hits them all), a round's batch being `warmup` untimed
/// renders then the median of `runs`; at least [`Timing::MIN_ROUNDS`] rounds (fewer only when
/// `rounds` is smaller) and at most `rounds`, stopping once every configuration's round
/// medians agree within `spread` (interquartile range over median).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Timing {
    pub runs: u32,
    pub warmup: u32,
    /// The most rounds.
    pub rounds: u32,
    /// The relative interquartile range of the round medians that ends the rounds.
    pub spread: f64,
}

impl Timing {
    /// Rounds run whatever the spread (the interquartile range needs a few values).
    pub const MIN_ROUNDS: u32 = 3;

    /// `runs` timed renders after `warmup`, one round (tests, the handbook).
    pub fn once(runs: u32, warmup: u32) -> Self {
        Timing {
            runs,
            warmup,
            rounds: 1,
            ..Timing::default()
        }
    }
}

impl Default for Timing {
    fn default() -> Self {
        Timing {
            runs: 7,
            warmup: 1,
            rounds: 7,
            spread: 0.1,
        }
    }
}

/// The sweep asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSpec {
    pub models: Vec<ShadingModel>,
    pub levels: Vec<f64>,
    pub precisions: Vec<Precision>,
    pub interpolations: Vec<Interpolation>,
    pub timing: Timing,
    /// Render at this size instead of the scene's.
    pub size: Option<(u32, u32)>,
}

impl Default for SweepSpec {
    fn default() -> Self {
        SweepSpec {
            models: ShadingModel::ALL.to_vec(),
            levels: DEFAULT_LEVELS.to_vec(),
            precisions: vec![Precision::F32, Precision::F64],
            interpolations: vec![Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect],
            timing: Timing::default(),
            size: None,
        }
    }
}

impl SweepSpec {
    /// Checks every field; errors name the flag.
    pub fn validate(&self) -> crate::Result<()> {
        let empty = |flag: &str| Error::input(flag, "needs at least one value");
        if self.models.is_empty() {
            return Err(empty("--models"));
        }
        if self.levels.is_empty() {
            return Err(empty("--levels"));
        }
        if self.precisions.is_empty() {
            return Err(empty("--precisions"));
        }
        if self.interpolations.is_empty() {
            return Err(empty("--interpolations"));
        }
        for &level in &self.levels {
            if !(level > 0.0 && level <= MAX_LEVEL) {
                return Err(Error::number(
                    "--levels",
                    level,
                    format!("a factor greater than 0 and at most {MAX_LEVEL}"),
                ));
            }
        }
        if !(1..=MAX_RUNS).contains(&self.timing.runs) {
            let expected = format!("a whole number from 1 to {MAX_RUNS}");
            return Err(Error::number("--runs", self.timing.runs as f64, expected));
        }
        if self.timing.warmup > MAX_RUNS {
            let expected = format!("a whole number from 0 to {MAX_RUNS}");
            return Err(Error::number("--warmup", self.timing.warmup as f64, expected));
        }
        if !(1..=MAX_ROUNDS).contains(&self.timing.rounds) {
            let expected = format!("a whole number from 1 to {MAX_ROUNDS}");
            return Err(Error::number("--rounds", self.timing.rounds as f64, expected));
        }
        if !(self.timing.spread >= 0.0 && self.timing.spread.is_finite()) {
            return Err(Error::number(
                "--spread",
                self.timing.spread,
                "a finite share ≥ 0",
            ));
        }
        if let Some((w, h)) = self.size {
            crate::limits::check_image_size(w.into(), h.into(), "--size")?;
        }
        Ok(())
    }

    /// The levels in increasing order, without repeats.
    pub fn sorted_levels(&self) -> Vec<f64> {
        let mut levels = self.levels.clone();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        levels
    }

    /// Every configuration, grouped by model, then level, precision, interpolation.
    pub fn configs(&self) -> Vec<Config> {
        let mut configs = Vec::new();
        for &model in &self.models {
            for level in self.sorted_levels() {
                for &precision in &self.precisions {
                    for &interpolation in &self.interpolations {
                        configs.push(Config {
                            model,
                            level,
                            precision,
                            interpolation,
                        });
                    }
                }
            }
        }
        configs.dedup();
        configs
    }
}

/// `n · level`, rounded, at least `min`.
fn scaled(n: u32, level: f64, min: u32) -> u32 {
    let v = (n as f64 * level).round();
    if v >= u32::MAX as f64 {
        u32::MAX
    } else {
        (v as u32).max(min)
    }
}

/// The shape with its tessellation counts multiplied by `level`.
fn level_shape(shape: &Shape, level: f64) -> Shape {
    match *shape {
        Shape::UvSphere { stacks, slices } => Shape::UvSphere {
            stacks: scaled(stacks, level, 2),
            slices: scaled(slices, level, 3),
        },
        Shape::Icosphere { level: subdivisions } => Shape::Icosphere {
            level: (subdivisions as f64 + level.log2()).round().max(0.0) as u32,
        },
        Shape::Plane { divisions, size } => Shape::Plane {
            divisions: scaled(divisions, level, 1),
            size,
        },
        Shape::Cylinder { slices, stacks, caps } => Shape::Cylinder {
            slices: scaled(slices, level, 3),
            stacks: scaled(stacks, level, 1),
            caps,
        },
        ref other => other.clone(),
    }
}

/// The scene with every primitive's tessellation scaled by `level`.
pub fn level_scene(scene: &Scene, level: f64) -> Scene {
    let mut s = scene.clone();
    for o in &mut s.objects {
        o.shape = level_shape(&o.shape, level);
    }
    s
}

/// Whether any object has a tessellation the levels change.
pub fn has_tessellation_axis(scene: &Scene) -> bool {
    scene.objects.iter().any(|o| {
        matches!(
            o.shape,
            Shape::UvSphere { .. } | Shape::Icosphere { .. } | Shape::Plane { .. } | Shape::Cylinder { .. }
        )
    })
}

/// The objects' tessellations, e.g. `uv_sphere 16x32; plane 8`.
pub fn tessellation(scene: &Scene) -> String {
    let one = |shape: &Shape| match shape {
        Shape::UvSphere { stacks, slices } => format!("uv_sphere {stacks}x{slices}"),
        Shape::Icosphere { level } => format!("icosphere {level}"),
        Shape::Plane { divisions, .. } => format!("plane {divisions}"),
        Shape::Cylinder { slices, stacks, .. } => format!("cylinder {slices}x{stacks}"),
        Shape::Corrugated { ridges, .. } => format!("corrugated {ridges}"),
        Shape::Obj(path) => format!("obj {}", path.file_name().unwrap_or_default().to_string_lossy()),
    };
    scene
        .objects
        .iter()
        .map(|o| one(&o.shape))
        .collect::<Vec<_>>()
        .join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_scale_the_default_scene() {
        let s = level_scene(&Scene::default_scene(), 2.0);
        assert_eq!(tessellation(&s), "uv_sphere 16x32; plane 8");
        let s = level_scene(&Scene::default_scene(), 0.25);
        assert_eq!(tessellation(&s), "uv_sphere 2x4; plane 1");
    }

    #[test]
    fn an_icosphere_gains_one_subdivision_per_doubling() {
        assert_eq!(
            level_shape(&Shape::Icosphere { level: 2 }, 4.0),
            Shape::Icosphere { level: 4 }
        );
        assert_eq!(
            level_shape(&Shape::Icosphere { level: 1 }, 0.25),
            Shape::Icosphere { level: 0 }
        );
    }

    #[test]
    fn the_default_sweep_has_sixty_configurations() {
        let spec = SweepSpec::default();
        spec.validate().unwrap();
        assert_eq!(spec.configs().len(), 3 * 5 * 2 * 2);
    }

    #[test]
    fn bad_specs_name_their_flag() {
        let spec = SweepSpec {
            levels: vec![0.0],
            ..SweepSpec::default()
        };
        assert!(spec.validate().unwrap_err().to_string().contains("--levels"));
        let spec = SweepSpec {
            timing: Timing::once(0, 0),
            ..SweepSpec::default()
        };
        assert!(spec.validate().unwrap_err().to_string().contains("--runs"));
    }
}
