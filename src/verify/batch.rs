//! A class's images against one scene: one row per image, and a summary of the diagnosed
//! variants (as `grade` summarizes the diagnosed mistakes).
//!
//! In: the images' paths (every `*.png` of a folder, in name order) and one [`Subject`].
//! Out: a [`BatchSummary`]: per image its verdict, figures and first diagnosis, or the
//! reason it could not be read; how many matched, were explained, were not; and how often
//! each explanation was the first.

use super::{Subject, Verdict, Verification, load_png, verify};
use serde::Serialize;
use std::path::PathBuf;

/// One image's row.
#[derive(Clone, Debug, Serialize)]
pub struct BatchRow {
    pub file: String,
    /// `None` when the file could not be verified (then `error` says why).
    pub verdict: Option<Verdict>,
    pub within_2: Option<f64>,
    pub coverage_mismatch: Option<u64>,
    pub flip_mean: Option<f64>,
    /// The first diagnosis entry (the best explanation, or the closest).
    pub diagnosis: Option<String>,
    pub error: Option<String>,
}

/// The whole batch.
#[derive(Clone, Debug, Serialize)]
pub struct BatchSummary {
    pub rows: Vec<BatchRow>,
    pub matched: usize,
    pub explained: usize,
    pub unexplained: usize,
    pub unreadable: usize,
    /// Each first explanation and how many images it explains, most common first.
    pub variants: Vec<(String, usize)>,
}

/// Verifies every image against `subject`.
pub fn batch(images: &[PathBuf], subject: &Subject) -> BatchSummary {
    let rows: Vec<BatchRow> = images
        .iter()
        .map(|path| {
            let file = path
                .file_name()
                .map_or_else(|| path.display().to_string(), |f| f.to_string_lossy().into());
            let name = path.display().to_string();
            match load_png(path).and_then(|image| verify(&image, subject, &name)) {
                Ok(v) => row(file, &v),
                Err(e) => BatchRow {
                    file,
                    verdict: None,
                    within_2: None,
                    coverage_mismatch: None,
                    flip_mean: None,
                    diagnosis: None,
                    error: Some(e.to_string()),
                },
            }
        })
        .collect();
    let count = |v: Verdict| rows.iter().filter(|r| r.verdict == Some(v)).count();
    let mut variants: Vec<(String, usize)> = Vec::new();
    for r in rows.iter().filter(|r| r.verdict == Some(Verdict::Explained)) {
        let d = r.diagnosis.clone().unwrap_or_default();
        match variants.iter_mut().find(|v| v.0 == d) {
            Some(v) => v.1 += 1,
            None => variants.push((d, 1)),
        }
    }
    variants.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    BatchSummary {
        matched: count(Verdict::Match),
        explained: count(Verdict::Explained),
        unexplained: count(Verdict::Unexplained),
        unreadable: rows.iter().filter(|r| r.verdict.is_none()).count(),
        rows,
        variants,
    }
}

fn row(file: String, v: &Verification) -> BatchRow {
    BatchRow {
        file,
        verdict: Some(v.verdict),
        within_2: Some(v.within_2),
        coverage_mismatch: Some(v.coverage_mismatch),
        flip_mean: Some(v.flip_mean),
        diagnosis: v.diagnosis.first().map(|d| d.variant.clone()),
        error: None,
    }
}

impl BatchSummary {
    /// The table a person reads.
    pub fn table(&self) -> String {
        let mut out = format!(
            "{:<28} {:<10} {:>9} {:>9} {:>8}  {}\n",
            "image", "verdict", "within 2", "coverage", "FLIP", "diagnosis"
        );
        for r in &self.rows {
            match (&r.verdict, &r.error) {
                (Some(v), _) => {
                    out += &format!(
                        "{:<28} {:<10} {:>8.3}% {:>9} {:>8.5}  {}\n",
                        r.file,
                        v.name(),
                        100.0 * r.within_2.unwrap_or(0.0),
                        r.coverage_mismatch.unwrap_or(0),
                        r.flip_mean.unwrap_or(0.0),
                        match v {
                            Verdict::Match => "-".to_string(),
                            Verdict::Explained => r.diagnosis.clone().unwrap_or_default(),
                            Verdict::Unexplained =>
                                format!("closest: {}", r.diagnosis.clone().unwrap_or_else(|| "-".into())),
                        }
                    )
                }
                (None, e) => {
                    out += &format!(
                        "{:<28} {:<10} {}\n",
                        r.file,
                        "unreadable",
                        e.clone().unwrap_or_default()
                    )
                }
            }
        }
        out += &format!(
            "\n{} images: {} match, {} explained, {} no match, {} unreadable\n",
            self.rows.len(),
            self.matched,
            self.explained,
            self.unexplained,
            self.unreadable
        );
        if !self.variants.is_empty() {
            out += "diagnosed variants:\n";
            for (v, n) in &self.variants {
                out += &format!("  {n:>3} × {v}\n");
            }
        }
        out
    }

    pub fn json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain data")
    }
}
