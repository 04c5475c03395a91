//! `verify`: another renderer's image checked against the reference, and what it did
//! differently. The image-level analogue of `check` for a number.
//!
//! In: an 8-bit image (a PNG) and what it claims to show: a [`Subject`] (the scene, the
//! shading model, the conventions it claims to follow; the lecture's unless said, and for a
//! peer's render the conventions the peer declares).
//! Out: a [`Verification`]: the comparison with the reference under the claimed conventions
//! (coverage on silhouettes and interior edges, per-channel error, the shares within 1/255 and
//! 2/255, FLIP), the verdict, and the diagnosis: the variants (conventions and known mistakes,
//! one list with `crate::conventions`) ranked by how well they explain the image, each with
//! its figures, re-rendered through `render`; plus the figure (`figure`) and the JSON report.
//! A match is claimed only within the stated tolerance ([`MATCH_WITHIN_2`],
//! [`MATCH_COVERAGE`]).
//!
//! Sits beside `analysis`: it reads images and re-renders, and its output types are plain
//! structs for the CLI, `serve` and the handbook.

mod batch;
mod compare;
mod diagnosis;
mod figure;
mod flip;
mod render;

pub use batch::{BatchRow, BatchSummary, batch};
pub use compare::{ChannelError, Comparison, Coverage, MATCH_COVERAGE, MATCH_WITHIN_2, Reference, compare};
pub use diagnosis::{Candidate, diagnose, meaning};
pub use figure::figure;
pub use flip::{Flip, PIXELS_PER_DEGREE, flip};
pub use render::Renderer;

use crate::conventions::Conventions;
use crate::error::Error;
use crate::picture::Canvas;
use crate::scene::Scene;
use crate::shading::ShadingModel;
use serde::Serialize;
use std::path::Path;

/// Diagnosis entries reported (each with its FLIP).
pub const REPORTED: usize = 8;

/// What an image claims to show.
#[derive(Clone, Debug)]
pub struct Subject {
    pub scene: Scene,
    pub model: ShadingModel,
    /// The conventions the image is checked against (the lecture's unless `--conventions`).
    pub claimed: Conventions,
    /// The conventions a peer says it drew with (a peer JSON's), checked against the diagnosis.
    pub declared: Option<Conventions>,
}

/// The verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The image matches the reference under the claimed conventions.
    Match,
    /// It does not, but a variant does (the first diagnosis entry).
    Explained,
    /// Nothing tried matches within the tolerance (the entries are the closest, not claims).
    Unexplained,
}

impl Verdict {
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Match => "match",
            Verdict::Explained => "explained",
            Verdict::Unexplained => "no match",
        }
    }
}

/// One ranked explanation.
#[derive(Clone, Debug, Serialize)]
pub struct DiagnosisEntry {
    /// The changes from the claimed conventions, `key=value` joined by ` + ` (`model=…` for
    /// another shading model).
    pub variant: String,
    pub changes: Vec<String>,
    /// What each change means, as a mistake or a convention.
    pub meaning: Vec<String>,
    /// Named sets of conventions that draw the same picture (`gl`, `glsl`, `declared`).
    pub same_as: Vec<String>,
    pub within_1: f64,
    pub within_2: f64,
    pub coverage_mismatch: u64,
    pub unexplained: u64,
    pub flip_mean: f64,
    /// Whether the image matches this variant within the tolerance.
    pub matches: bool,
}

/// What `verify` found.
#[derive(Clone, Debug, Serialize)]
pub struct Verification {
    pub scene: String,
    pub model: ShadingModel,
    pub width: u32,
    pub height: u32,
    /// The claimed conventions (`lecture`, a named set, or `key=value` differences).
    pub conventions: String,
    /// Pixels covered in the image or the reference.
    pub covered: u64,
    pub coverage_mismatch: u64,
    pub coverage: Coverage,
    pub channels: [ChannelError; 3],
    pub within_1: f64,
    pub within_2: f64,
    pub over_1: f64,
    pub over_2: f64,
    pub flip_mean: f64,
    pub verdict: Verdict,
    /// The tolerance a match is claimed within.
    pub tolerance: Tolerance,
    pub diagnosis: Vec<DiagnosisEntry>,
    /// For a peer's render: whether the best explanation draws the picture the peer's
    /// declared conventions draw.
    pub declared_agrees: Option<bool>,
    /// The conventions the peer declared, as differences from the lecture's.
    pub declared: Option<String>,
    /// Renders made.
    pub renders: usize,
    #[serde(skip)]
    pub pictures: Pictures,
}

/// The stated tolerance.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Tolerance {
    pub within_2_at_least: f64,
    pub coverage_mismatch_at_most: f64,
}

/// The pictures behind the figure.
#[derive(Clone, Debug, Default)]
pub struct Pictures {
    pub image: Option<Canvas>,
    /// The reference under the claimed conventions, its comparison and FLIP.
    pub reference: Option<(Canvas, Comparison, Flip)>,
    /// The best explanation (when the claimed conventions do not match).
    pub best: Option<(String, Canvas, Comparison, Flip)>,
}

/// Reads an 8-bit (or 16-bit, reduced) RGB(A) PNG as an RGB8 canvas.
pub fn load_png(path: &Path) -> crate::Result<Canvas> {
    let name = path.display().to_string();
    let image = image::open(path).map_err(|e| match e {
        image::ImageError::IoError(io) => Error::Io {
            path: name.clone(),
            message: io.to_string(),
        },
        other => Error::input(&name, format!("not a readable PNG: {other}")),
    })?;
    let rgb = image.into_rgb8();
    Ok(Canvas {
        width: rgb.width(),
        height: rgb.height(),
        pixels: rgb.pixels().map(|p| p.0).collect(),
    })
}

/// Checks that the image has the scene's size.
pub fn check_size(image: &Canvas, subject: &Subject, name: &str) -> crate::Result<()> {
    let (w, h) = (subject.scene.width, subject.scene.height);
    if (image.width, image.height) != (w, h) {
        return Err(Error::input(
            name,
            format!(
                "is {} × {} pixels, the scene {} × {} (give the size with --size or the scene's [image])",
                image.width, image.height, w, h
            ),
        ));
    }
    Ok(())
}

/// Verifies `image` against `subject`: the comparison under the claimed conventions and,
/// unless it matches, the diagnosis.
pub fn verify(image: &Canvas, subject: &Subject, name: &str) -> crate::Result<Verification> {
    check_size(image, subject, name)?;
    let mut renderer = Renderer::new(subject.scene.clone());
    let reference = renderer.reference(&subject.claimed, subject.model)?;
    let comparison = compare(image, &reference);
    let base_flip = flip(&reference.canvas, image, PIXELS_PER_DEGREE);
    let matched = comparison.matches();
    let candidates = match matched {
        true => Vec::new(),
        false => diagnose(
            image,
            &mut renderer,
            &subject.claimed,
            subject.model,
            subject.declared.as_ref(),
        )?,
    };
    let entries: Vec<(DiagnosisEntry, Flip, &Candidate)> = candidates
        .iter()
        .filter(|c| !c.changes.is_empty())
        .take(REPORTED)
        .map(|c| {
            let f = flip(&c.canvas, image, PIXELS_PER_DEGREE);
            let entry = DiagnosisEntry {
                variant: c.name(),
                changes: c.changes.clone(),
                meaning: c.changes.iter().map(|ch| meaning(ch)).collect(),
                same_as: c.same_as.clone(),
                within_1: c.comparison.within_1,
                within_2: c.comparison.within_2,
                coverage_mismatch: c.comparison.coverage.mismatch(),
                unexplained: c.comparison.unexplained,
                flip_mean: f.mean,
                matches: c.comparison.matches(),
            };
            (entry, f, c)
        })
        .collect();
    let verdict = match (matched, entries.first()) {
        (true, _) => Verdict::Match,
        (false, Some((e, _, _))) if e.matches => Verdict::Explained,
        _ => Verdict::Unexplained,
    };
    // The peer's declared conventions agree when they match within the tolerance and the
    // best explanation changes nothing they do not (it may leave out what has no effect).
    let declared_agrees = match subject.declared {
        None => None,
        Some(d) if matched => Some(compare(image, &renderer.reference(&d, subject.model)?).matches()),
        Some(d) => {
            let declared = d.differences(&subject.claimed);
            let by_declared = candidates.iter().find(|c| {
                c.same_as.iter().any(|s| s == "declared") || (c.conventions == d && c.model == subject.model)
            });
            Some(
                by_declared.is_some_and(|c| c.comparison.matches())
                    && entries.first().is_some_and(|(e, _, _)| {
                        e.matches && e.changes.iter().all(|ch| declared.contains(ch))
                    }),
            )
        }
    };
    let best = entries.first().filter(|_| !matched).map(|(e, f, c)| {
        (
            e.variant.clone(),
            c.canvas.clone(),
            c.comparison.clone(),
            f.clone(),
        )
    });
    Ok(Verification {
        scene: subject.scene.name.clone(),
        model: subject.model,
        width: image.width,
        height: image.height,
        conventions: subject.claimed.to_string(),
        covered: comparison.covered,
        coverage_mismatch: comparison.coverage.mismatch(),
        coverage: comparison.coverage,
        channels: comparison.channels,
        within_1: comparison.within_1,
        within_2: comparison.within_2,
        over_1: comparison.over_1,
        over_2: comparison.over_2,
        flip_mean: base_flip.mean,
        verdict,
        tolerance: Tolerance {
            within_2_at_least: MATCH_WITHIN_2,
            coverage_mismatch_at_most: MATCH_COVERAGE,
        },
        diagnosis: entries.iter().map(|e| e.0.clone()).collect(),
        declared_agrees,
        declared: subject.declared.map(|d| d.to_string()),
        renders: renderer.renders,
        pictures: Pictures {
            image: Some(image.clone()),
            reference: Some((reference.canvas, comparison, base_flip)),
            best,
        },
    })
}

impl Verification {
    /// One JSON object (the figure's pictures left out).
    pub fn json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain data")
    }

    /// The report a person reads.
    pub fn text(&self) -> String {
        let pct = |v: f64| format!("{:.3} %", 100.0 * v);
        let mut out = String::new();
        out += &format!(
            "{}: {} × {}, {} shading, conventions: {}\n",
            self.scene,
            self.width,
            self.height,
            self.model.title(),
            self.conventions
        );
        out += &format!(
            "  coverage   {} covered, {} mismatched ({} only in the image, {} only in the reference; {} on silhouettes, {} on interior edges)\n",
            self.covered,
            self.coverage_mismatch,
            self.coverage.only_in_image,
            self.coverage.only_in_reference,
            self.coverage.on_silhouettes,
            self.coverage.on_interior_edges
        );
        out += &format!(
            "  error      max R {} G {} B {} (of 255), mean {:.3} {:.3} {:.3}\n",
            self.channels[0].max,
            self.channels[1].max,
            self.channels[2].max,
            self.channels[0].mean,
            self.channels[1].mean,
            self.channels[2].mean
        );
        out += &format!(
            "  within     1/255: {}   2/255: {}   FLIP mean {:.5}\n",
            pct(self.within_1),
            pct(self.within_2),
            self.flip_mean
        );
        out += &format!(
            "  verdict    {} (a match: ≥ {} within 2/255, ≤ {} coverage mismatch)\n",
            self.verdict.name(),
            pct(self.tolerance.within_2_at_least),
            pct(self.tolerance.coverage_mismatch_at_most)
        );
        if !self.diagnosis.is_empty() {
            out += "  diagnosis (ranked by the pixels left unexplained)\n";
            out += &format!(
                "    {:<4} {:<62} {:>9} {:>9} {:>9} {:>8}\n",
                "", "variant", "within 1", "within 2", "coverage", "FLIP"
            );
            for (i, e) in self.diagnosis.iter().enumerate() {
                let mark = if e.matches { "✓" } else { " " };
                let same = match e.same_as.is_empty() {
                    true => String::new(),
                    false => format!("  (= {})", e.same_as.join(", ")),
                };
                out += &format!(
                    "    {:>2}{} {:<62} {:>9} {:>9} {:>9} {:>8.5}{}\n",
                    i + 1,
                    mark,
                    e.variant,
                    pct(e.within_1),
                    pct(e.within_2),
                    e.coverage_mismatch,
                    e.flip_mean,
                    same
                );
            }
            if let Some(first) = self.diagnosis.first() {
                let lead = if first.matches {
                    "explained by"
                } else {
                    "closest, not a match"
                };
                out += &format!("  {lead}: {}\n", first.meaning.join("; "));
            }
        }
        if let (Some(declared), Some(agrees)) = (&self.declared, self.declared_agrees) {
            out += &format!(
                "  the peer declares: {declared} — {}\n",
                if agrees {
                    "the diagnosis agrees"
                } else {
                    "the diagnosis does NOT agree"
                }
            );
        }
        out
    }
}
