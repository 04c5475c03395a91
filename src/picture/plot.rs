//! Line and scatter plots drawn on a [`Canvas`]: axes with ticks, linear or log scales,
//! vertical markers (polygon edges on a profile), a legend.
//!
//! In: a [`LinePlot`] description. Out: a canvas (`render`) or a PNG (`write_png`).

use super::canvas::{Canvas, Colour8};
use crate::error::Error;
use std::path::Path;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    Points,
    /// Points drawn larger, with a ring (e.g. the Pareto front).
    Highlight,
}

#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub colour: Colour8,
    pub style: Style,
}

#[derive(Clone, Debug, Default)]
pub struct LinePlot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub x_log: bool,
    pub y_log: bool,
    /// x positions marked by thin vertical lines (with the label `marker_label` in the legend).
    pub markers: Vec<f64>,
    pub marker_label: String,
    pub width: u32,
    pub height: u32,
}

/// A palette of distinguishable colours for series.
pub const PALETTE: [Colour8; 6] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [255, 127, 14],
    [148, 103, 189],
    [90, 90, 90],
];

const MARGIN_LEFT: i64 = 70;
const MARGIN_RIGHT: i64 = 20;
const MARGIN_TOP: i64 = 34;
const MARGIN_BOTTOM: i64 = 46;

struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
}

impl Axis {
    fn fit(values: impl Iterator<Item = f64>, log: bool) -> Axis {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
            let v = if log { v.log10() } else { v };
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        if hi - lo < 1e-12 {
            (lo, hi) = (lo - 0.5, hi + 0.5);
        }
        let pad = if log { 0.05 * (hi - lo) } else { 0.04 * (hi - lo) };
        Axis {
            lo: lo - pad,
            hi: hi + pad,
            log,
        }
    }

    /// The fraction 0..1 along the axis of a data value (None for ≤ 0 on a log axis).
    fn fraction(&self, v: f64) -> Option<f64> {
        let v = if self.log {
            if v <= 0.0 {
                return None;
            }
            v.log10()
        } else {
            v
        };
        Some((v - self.lo) / (self.hi - self.lo))
    }

    /// Tick values and their labels.
    fn ticks(&self) -> Vec<(f64, String)> {
        if self.log {
            let (a, b) = (self.lo.ceil() as i32, self.hi.floor() as i32);
            if b - a < 2 {
                // Under two decades: 1, 2 and 5 in each decade.
                return (a - 1..=b)
                    .flat_map(|e| [1.0, 2.0, 5.0].map(|m| (m, e)))
                    .filter(|&(m, e)| (self.lo..=self.hi).contains(&(m * 10f64.powi(e)).log10()))
                    .map(|(m, e)| (m * 10f64.powi(e), format!("{m}E{e}")))
                    .collect();
            }
            let step = ((b - a) / 6).max(1);
            return (a..=b)
                .step_by(step as usize)
                .map(|e| (10f64.powi(e), format!("1E{e}")))
                .collect();
        }
        let raw = (self.hi - self.lo) / 6.0;
        let magnitude = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * magnitude)
            .find(|s| *s >= raw)
            .unwrap_or(raw);
        let first = (self.lo / step).ceil() as i64;
        let last = (self.hi / step).floor() as i64;
        let decimals = (-step.log10().floor()).max(0.0) as usize;
        (first..=last)
            .map(|i| i as f64 * step)
            .map(|v| (v, format!("{v:.decimals$}")))
            .collect()
    }
}

impl LinePlot {
    pub fn render(&self) -> Canvas {
        let (w, h) = (self.width.max(200) as i64, self.height.max(150) as i64);
        let mut c = Canvas::new(w as u32, h as u32, [255, 255, 255]);
        let points = || self.series.iter().flat_map(|s| s.points.iter());
        let x_axis = Axis::fit(
            points().map(|p| p.0).chain(self.markers.iter().copied()),
            self.x_log,
        );
        let y_axis = Axis::fit(points().map(|p| p.1), self.y_log);
        let (px, py, pw, ph) = (
            MARGIN_LEFT,
            MARGIN_TOP,
            w - MARGIN_LEFT - MARGIN_RIGHT,
            h - MARGIN_TOP - MARGIN_BOTTOM,
        );
        let to_screen = |x: f64, y: f64| -> Option<(f64, f64)> {
            let (fx, fy) = (x_axis.fraction(x)?, y_axis.fraction(y)?);
            Some((px as f64 + fx * pw as f64, (py + ph) as f64 - fy * ph as f64))
        };
        let grey = [200, 200, 200];
        for (v, label) in x_axis.ticks() {
            if let Some((sx, _)) = to_screen(
                v,
                if self.y_log {
                    10f64.powf(y_axis.lo)
                } else {
                    y_axis.lo
                },
            ) {
                c.line((sx, py as f64), (sx, (py + ph) as f64), 1, [235, 235, 235]);
                c.text(
                    sx as i64 - Canvas::text_width(&label, 1) / 2,
                    py + ph + 6,
                    &label,
                    1,
                    [60, 60, 60],
                );
            }
        }
        for (v, label) in y_axis.ticks() {
            if let Some((_, sy)) = to_screen(
                if self.x_log {
                    10f64.powf(x_axis.lo)
                } else {
                    x_axis.lo
                },
                v,
            ) {
                c.line((px as f64, sy), ((px + pw) as f64, sy), 1, [235, 235, 235]);
                c.text(
                    px - 6 - Canvas::text_width(&label, 1),
                    sy as i64 - 3,
                    &label,
                    1,
                    [60, 60, 60],
                );
            }
        }
        for m in &self.markers {
            let low = if self.y_log {
                10f64.powf(y_axis.lo)
            } else {
                y_axis.lo
            };
            if let Some((sx, _)) = to_screen(*m, low) {
                c.line((sx, py as f64), (sx, (py + ph) as f64), 1, grey);
            }
        }
        for s in &self.series {
            let screen: Vec<(f64, f64)> = s.points.iter().filter_map(|p| to_screen(p.0, p.1)).collect();
            match s.style {
                Style::Line => {
                    for pair in screen.windows(2) {
                        c.line(pair[0], pair[1], 2, s.colour);
                    }
                }
                Style::Points => screen
                    .iter()
                    .for_each(|p| c.fill_rect(p.0 as i64 - 2, p.1 as i64 - 2, 5, 5, s.colour)),
                Style::Highlight => screen.iter().for_each(|p| {
                    c.fill_rect(p.0 as i64 - 5, p.1 as i64 - 5, 11, 11, [0, 0, 0]);
                    c.fill_rect(p.0 as i64 - 3, p.1 as i64 - 3, 7, 7, s.colour);
                }),
            }
        }
        // Frame, title, labels, legend.
        let black = [0, 0, 0];
        c.line((px as f64, py as f64), (px as f64, (py + ph) as f64), 1, black);
        c.line(
            (px as f64, (py + ph) as f64),
            ((px + pw) as f64, (py + ph) as f64),
            1,
            black,
        );
        c.text(px, 10, &self.title, 2, black);
        c.text(
            px + pw / 2 - Canvas::text_width(&self.x_label, 1) / 2,
            h - 16,
            &self.x_label,
            1,
            black,
        );
        c.text(4, py - 14, &self.y_label, 1, black);
        let mut ly = py + 6;
        let mut legend: Vec<(String, Colour8)> = self
            .series
            .iter()
            .filter(|s| !s.name.is_empty())
            .map(|s| (s.name.clone(), s.colour))
            .collect();
        if !self.markers.is_empty() && !self.marker_label.is_empty() {
            legend.push((self.marker_label.clone(), grey));
        }
        let widest = legend
            .iter()
            .map(|(name, _)| Canvas::text_width(name, 1))
            .max()
            .unwrap_or(0);
        let lx = px + pw - widest - 28;
        if !legend.is_empty() {
            c.fill_rect(
                lx - 4,
                ly - 4,
                widest + 30,
                12 * legend.len() as i64 + 6,
                [255, 255, 255],
            );
        }
        for (name, colour) in legend {
            c.fill_rect(lx, ly + 1, 14, 5, colour);
            c.text(lx + 18, ly, &name, 1, black);
            ly += 12;
        }
        c
    }

    pub fn write_png(&self, path: &Path) -> Result<(), Error> {
        self.render().write_png(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plot_draws_each_series_in_its_colour() {
        let plot = LinePlot {
            title: "T".into(),
            series: vec![Series {
                name: "a".into(),
                points: (0..20).map(|i| (i as f64, (i * i) as f64)).collect(),
                colour: PALETTE[1],
                style: Style::Line,
            }],
            markers: vec![5.0],
            width: 400,
            height: 300,
            ..Default::default()
        };
        let c = plot.render();
        assert!(c.pixels.contains(&PALETTE[1]));
    }

    #[test]
    fn log_axes_skip_non_positive_values_without_panicking() {
        let plot = LinePlot {
            series: vec![Series {
                name: "b".into(),
                points: vec![(0.0, 1.0), (1.0, 0.0), (10.0, 100.0)],
                colour: PALETTE[0],
                style: Style::Points,
            }],
            x_log: true,
            y_log: true,
            ..Default::default()
        };
        let _ = plot.render();
    }
}
