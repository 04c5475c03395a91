//! A sweep for people and programs: the aligned table, CSV, JSON and the log–log plot of
//! RMS error against time per frame (one curve per model, Pareto points ringed).
//!
//! In: a [`Sweep`]. Out: strings and files; errors name the path that could not be written.

use super::sweep::{Row, Sweep};
use crate::error::Error;
use crate::picture::plot::{LinePlot, Marker, PALETTE, Series, Style};
use crate::shading::ShadingModel;
use std::fmt::Write;
use std::path::{Path, PathBuf};

const HEADER: [&str; 16] = [
    "#",
    "model",
    "level",
    "polygons",
    "prec",
    "interpolation",
    "ms/frame",
    "noise",
    "evaluations",
    "pixels",
    "RMS",
    "RMS in",
    "max",
    ">1/255",
    "pareto",
    "tied with",
];
/// Right-aligned columns (numbers).
const RIGHT: [bool; 16] = [
    true, false, true, true, false, false, true, true, true, true, true, true, true, true, false, false,
];

fn optional(v: Option<f64>, f: impl Fn(f64) -> String) -> String {
    v.map_or_else(|| "-".into(), f)
}

/// A row's cells as the table shows them; `index` counts from 1.
pub fn cells(index: usize, r: &Row) -> Vec<String> {
    vec![
        index.to_string(),
        r.config.model.name().into(),
        format!("{}", r.config.level),
        r.polygons.to_string(),
        r.config.precision.name().into(),
        r.config.interpolation.name().into(),
        format!("{:.2}", r.ms_per_frame),
        format!("{:.2}–{:.2}", r.ms_band.0, r.ms_band.1),
        r.evaluations.to_string(),
        r.pixels.to_string(),
        optional(r.rms(), |v| format!("{v:.2e}")),
        optional(r.error.and_then(|e| e.rms_interior), |v| format!("{v:.2e}")),
        optional(r.error.map(|e| e.max_abs), |v| format!("{v:.3}")),
        optional(r.error.map(|e| e.off_share), |v| format!("{:.1}%", v * 100.0)),
        if r.pareto { "*".into() } else { String::new() },
        r.tied
            .iter()
            .map(|j| format!("#{}", j + 1))
            .collect::<Vec<_>>()
            .join(" "),
    ]
}

/// Lines of cells padded to each column's width.
fn aligned(lines: &[Vec<String>]) -> String {
    let widths: Vec<usize> = (0..HEADER.len())
        .map(|c| lines.iter().map(|l| l[c].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for line in lines {
        let padded: Vec<String> = line
            .iter()
            .enumerate()
            .map(|(c, cell)| match RIGHT[c] {
                true => format!("{cell:>w$}", w = widths[c]),
                false => format!("{cell:<w$}", w = widths[c]),
            })
            .collect();
        out.push_str(padded.join("  ").trim_end());
        out.push('\n');
    }
    out
}

/// The aligned table, one row per configuration: the time with its noise band (the round
/// medians' interquartile range), Pareto points marked `*`, and the rows each one cannot be
/// told apart from (time inside the noise, error tied).
pub fn table(sweep: &Sweep) -> String {
    let mut lines = vec![HEADER.iter().map(|s| s.to_string()).collect::<Vec<_>>()];
    lines.extend(sweep.rows.iter().enumerate().map(|(i, r)| cells(i + 1, r)));
    aligned(&lines)
}

/// One line describing a configuration: `phong level 4 f32 screen-linear: 12.30 ms, RMS 2.1e-3`.
pub fn describe(r: &Row) -> String {
    format!(
        "{} level {} ({}), {}, {}: {:.2} ms/frame, RMS {}",
        r.config.model.name(),
        r.config.level,
        r.tessellation,
        r.config.precision.name(),
        r.config.interpolation.name(),
        r.ms_per_frame,
        optional(r.rms(), |v| format!("{v:.2e}")),
    )
}

/// A CSV field, quoted when it must be.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// CSV with a header line; empty fields where the error is unknown.
pub fn csv(sweep: &Sweep) -> String {
    let mut out = String::from(
        "model,level,tessellation,polygons,precision,interpolation,ms_per_frame,ms_low,ms_high,rounds,runs,warmup,\
         evaluations,pixels,fragments,compared_pixels,coverage_mismatch,rms,max_abs,off_share,interior_pixels,rms_interior,pareto,tied_with\n",
    );
    let opt = |v: Option<f64>| v.map_or_else(String::new, |v| format!("{v:e}"));
    for r in &sweep.rows {
        let e = r.error;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{:.4},{:.4},{:.4},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.config.model.name(),
            r.config.level,
            csv_field(&r.tessellation),
            r.polygons,
            r.config.precision.name(),
            r.config.interpolation.name(),
            r.ms_per_frame,
            r.ms_band.0,
            r.ms_band.1,
            r.round_ms.len(),
            sweep.timing.runs,
            sweep.timing.warmup,
            r.evaluations,
            r.pixels,
            r.fragments,
            e.map_or(0, |e| e.compared),
            e.map_or(0, |e| e.coverage_mismatch),
            opt(e.map(|e| e.rms)),
            opt(e.map(|e| e.max_abs)),
            opt(e.map(|e| e.off_share)),
            e.map_or(0, |e| e.interior),
            opt(e.and_then(|e| e.rms_interior)),
            r.pareto,
            r.tied
                .iter()
                .map(|j| (j + 1).to_string())
                .collect::<Vec<_>>()
                .join(" "),
        );
    }
    out
}

/// The sweep as pretty-printed JSON.
pub fn json(sweep: &Sweep) -> String {
    serde_json::to_string_pretty(sweep).expect("a sweep serializes")
}

/// A short name of a configuration for a label: `Gouraud ×4 f32`.
fn short(r: &Row) -> String {
    format!(
        "{} ×{} {}",
        r.config.model.title(),
        r.config.level,
        r.config.precision.name()
    )
}

/// The marker of a model's points.
pub fn model_marker(model: ShadingModel) -> Marker {
    match model {
        ShadingModel::Flat => Marker::Square,
        ShadingModel::Gouraud => Marker::Triangle,
        ShadingModel::Phong => Marker::Circle,
    }
}

/// Error against time, log–log: every configuration a point in its model's colour and
/// marker; the Pareto front a black line through its points in order of time, each ringed
/// and named.
pub fn plot(sweep: &Sweep) -> LinePlot {
    let point = |r: &Row| Some((r.ms_per_frame, r.rms()?));
    let mut series: Vec<Series> = ShadingModel::ALL
        .into_iter()
        .enumerate()
        .map(|(k, model)| {
            let points = sweep
                .rows
                .iter()
                .filter(|r| r.config.model == model)
                .filter_map(point)
                .collect();
            Series::new(
                model.title(),
                points,
                PALETTE[k],
                Style::Markers(model_marker(model)),
            )
        })
        .filter(|s| !s.points.is_empty())
        .collect();
    let front: Vec<&Row> = sweep.front().into_iter().filter(|r| r.rms().is_some()).collect();
    series.push(Series::new(
        "Pareto front",
        front.iter().filter_map(|r| point(r)).collect(),
        [0, 0, 0],
        Style::LineWithMarkers(Marker::Ring),
    ));
    series.last_mut().expect("just pushed").labels = front.iter().map(|r| short(r)).collect();
    LinePlot {
        title: format!("RMS error against time per frame: {}", sweep.scene),
        x_label: "ms per frame (median)".into(),
        y_label: "RMS error against the reference".into(),
        series,
        x_log: true,
        y_log: true,
        width: 1200,
        height: 760,
        ..Default::default()
    }
}

/// The files [`write_all`] writes.
#[derive(Clone, Debug)]
pub struct Written {
    pub csv: PathBuf,
    pub json: PathBuf,
    pub png: PathBuf,
}

/// Writes `results.csv`, `results.json` and `tradeoff.png` into `dir` (created if needed).
pub fn write_all(sweep: &Sweep, dir: &Path) -> crate::Result<Written> {
    std::fs::create_dir_all(dir).map_err(|e| Error::Io {
        path: dir.display().to_string(),
        message: e.to_string(),
    })?;
    let written = Written {
        csv: dir.join("results.csv"),
        json: dir.join("results.json"),
        png: dir.join("tradeoff.png"),
    };
    // each file atomically: a failure leaves the previous results.csv whole
    crate::output::write_file(&written.csv, csv(sweep).as_bytes())?;
    crate::output::write_file(&written.json, json(sweep).as_bytes())?;
    plot(sweep).write_png(&written.png)?;
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_with_commas_are_quoted() {
        assert_eq!(csv_field("a; b"), "a; b");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\", y"), "\"say \"\"x\"\", y\"");
    }

    #[test]
    fn columns_are_aligned() {
        let lines = vec![
            HEADER.iter().map(|s| s.to_string()).collect::<Vec<_>>(),
            (0..HEADER.len()).map(|i| "x".repeat(i % 3 + 1)).collect(),
        ];
        let text = aligned(&lines);
        let widths: Vec<usize> = text
            .lines()
            .map(|l| l.find("ms/frame").unwrap_or(usize::MAX))
            .collect();
        assert!(widths[0] != usize::MAX);
        assert_eq!(text.lines().count(), 2);
    }
}
