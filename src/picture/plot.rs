//! Line and scatter plots drawn with plotters on a [`Canvas`]: linear or log axes with ticks
//! in plain numbers (1, 2, 5 per decade on a short log axis), a grid, lines and markers that
//! say what they are in a legend, vertical marks (polygon edges on a profile), and labels
//! beside chosen points.
//!
//! In: a [`LinePlot`] description. Out: a canvas (`render`) or a PNG (`write_png`).

use super::canvas::{Canvas, Colour8};
use super::text::{Weight, font};
use crate::error::Error;
use plotters::coord::ranged1d::{KeyPointHint, KeyPointWeight, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::prelude::*;
use std::ops::Range;
use std::path::Path;

/// What a point of a series is drawn as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    Circle,
    Triangle,
    Square,
    /// A large ring around the point (marks a chosen subset, e.g. the Pareto front).
    Ring,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A line through the points in their order.
    Line,
    /// A line through the points, each marked.
    LineWithMarkers(Marker),
    /// Marked points, no line.
    Markers(Marker),
}

#[derive(Clone, Debug)]
pub struct Series {
    /// Its legend entry (none when empty).
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub colour: Colour8,
    pub style: Style,
    /// Text written beside each point (none, or one per point; an empty string writes none).
    pub labels: Vec<String>,
}

impl Series {
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, colour: Colour8, style: Style) -> Series {
        Series {
            name: name.into(),
            points,
            colour,
            style,
            labels: Vec::new(),
        }
    }
}

/// Where the legend goes inside the plot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Legend {
    #[default]
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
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
    pub legend: Legend,
    /// Room left above the data for the legend, as a fraction of the data's height.
    pub headroom: f64,
    pub width: u32,
    pub height: u32,
}

/// A palette of distinguishable colours for series (the "category10" colours).
pub const PALETTE: [Colour8; 6] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [255, 127, 14],
    [148, 103, 189],
    [90, 90, 90],
];

const MARK_COLOUR: RGBColor = RGBColor(175, 175, 175);
const TITLE_SIZE: f64 = 26.0;
const LABEL_SIZE: f64 = 18.0;
const TICK_SIZE: f64 = 16.0;
const POINT_LABEL_SIZE: f64 = 14.0;

fn rgb(c: Colour8) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// A number as people write it: `0.005`, `2`, `150`, `20 000` (at most four significant
/// digits, no exponent, no trailing zeros).
pub fn plain(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_finite() { "0".into() } else { format!("{v}") };
    }
    let decimals = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    let (sign, digits) = s.strip_prefix('-').map_or(("", s.as_str()), |d| ("-", d));
    let (whole, fraction) = digits
        .split_once('.')
        .map_or((digits, None), |(w, f)| (w, Some(f)));
    if whole.len() <= 4 {
        return s;
    }
    // Thousands separated by a thin space.
    let grouped: Vec<String> = whole
        .as_bytes()
        .rchunks(3)
        .rev()
        .map(|g| String::from_utf8_lossy(g).into_owned())
        .collect();
    let mut out = format!("{sign}{}", grouped.join("\u{2009}"));
    if let Some(f) = fraction {
        out = format!("{out}.{f}");
    }
    out
}

/// One axis: its span in data units (log10 units on a log axis) and its ticks.
#[derive(Clone, Debug)]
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
        let pad = 0.05 * (hi - lo);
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

    fn value(&self, t: f64) -> f64 {
        if self.log { 10f64.powf(t) } else { t }
    }

    /// The labelled ticks: 1, 2, 5 × 10^k on a short log axis, decades on a long one; a
    /// 1-2-5 step on a linear one.
    fn ticks(&self) -> Vec<f64> {
        let inside = |v: &f64| self.fraction(*v).is_some_and(|f| (0.0..=1.0).contains(&f));
        if self.log {
            let (a, b) = (self.lo.floor() as i32, self.hi.ceil() as i32);
            let span = self.hi - self.lo;
            let mantissas: &[f64] = if span < 2.6 { &[1.0, 2.0, 5.0] } else { &[1.0] };
            let every = ((span / 8.0).ceil() as i32).max(1);
            return (a..=b)
                .filter(|e| e.rem_euclid(every) == 0)
                .flat_map(|e| mantissas.iter().map(move |m| m * 10f64.powi(e)))
                .filter(inside)
                .collect();
        }
        let step = nice_step((self.hi - self.lo) / 6.0);
        ((self.lo / step).ceil() as i64..=(self.hi / step).floor() as i64)
            .map(|i| i as f64 * step)
            .filter(inside)
            .collect()
    }

    /// Grid lines between the ticks: 1…9 × 10^k on a log axis, half steps on a linear one.
    fn minor_ticks(&self) -> Vec<f64> {
        let inside = |v: &f64| self.fraction(*v).is_some_and(|f| (0.0..=1.0).contains(&f));
        if self.log {
            if self.hi - self.lo > 4.0 {
                return self.ticks();
            }
            let (a, b) = (self.lo.floor() as i32, self.hi.ceil() as i32);
            return (a..=b)
                .flat_map(|e| (1..10).map(move |m| f64::from(m) * 10f64.powi(e)))
                .filter(inside)
                .collect();
        }
        let step = nice_step((self.hi - self.lo) / 6.0) / 2.0;
        ((self.lo / step).ceil() as i64..=(self.hi / step).floor() as i64)
            .map(|i| i as f64 * step)
            .filter(inside)
            .collect()
    }
}

/// The smallest of 1, 2, 5 × 10^k at least `raw`.
fn nice_step(raw: f64) -> f64 {
    let magnitude = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(raw)
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        // Off the axis (≤ 0 on a log axis): far outside the plot, clipped away.
        let f = self.fraction(*value).unwrap_or(-10.0);
        (limit.0 as f64 + f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        match hint.weight() {
            KeyPointWeight::Bold => self.ticks(),
            KeyPointWeight::Any => self.minor_ticks(),
        }
    }

    fn range(&self) -> Range<f64> {
        self.value(self.lo)..self.value(self.hi)
    }
}

impl ValueFormatter<f64> for Axis {
    fn format(value: &f64) -> String {
        plain(*value)
    }
}

type Chart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<Axis, Axis>>;

fn draw_marker(chart: &mut Chart<'_, '_>, points: &[(f64, f64)], marker: Marker, colour: RGBColor) {
    let filled = colour.filled();
    let points = points.iter().copied();
    // Drawing on an in-memory buffer cannot fail.
    let _ = match marker {
        Marker::Circle => chart.draw_series(points.map(|p| Circle::new(p, 5, filled))),
        Marker::Square => chart
            .draw_series(points.map(|p| EmptyElement::at(p) + Rectangle::new([(-5, -5), (5, 5)], filled))),
        Marker::Triangle => chart.draw_series(points.map(|p| TriangleMarker::new(p, 7, filled))),
        Marker::Ring => chart.draw_series(points.map(|p| Circle::new(p, 9, BLACK.stroke_width(2)))),
    };
}

/// A position in pixels on the drawing.
type ScreenPoint = (i32, i32);

/// The outline of a marker of radius `r` around the origin, in pixels.
fn outline(marker: Marker, r: f64) -> Vec<(i32, i32)> {
    let polygon = |n: usize, start: f64| -> Vec<(i32, i32)> {
        (0..n)
            .map(|k| {
                let a = start + std::f64::consts::TAU * k as f64 / n as f64;
                ((r * a.cos()).round() as i32, (r * a.sin()).round() as i32)
            })
            .collect()
    };
    match marker {
        Marker::Circle => polygon(20, 0.0),
        Marker::Ring => polygon(28, 0.0),
        Marker::Triangle => polygon(3, -std::f64::consts::FRAC_PI_2),
        Marker::Square => polygon(4, std::f64::consts::FRAC_PI_4),
    }
}

/// The legend's sample of a series: its line, its marker, or both (one element type for
/// every style: a path, then a filled polygon, either of them empty).
fn legend_sample(
    style: Style,
    colour: RGBColor,
    (x, y): (i32, i32),
) -> (PathElement<ScreenPoint>, Polygon<ScreenPoint>) {
    let centre = (x + 12, y);
    let at = |points: Vec<(i32, i32)>| -> Vec<(i32, i32)> {
        points
            .into_iter()
            .map(|(dx, dy)| (centre.0 + dx, centre.1 + dy))
            .collect()
    };
    let line = || vec![(x, y), (x + 24, y)];
    let (path, path_style, fill) = match style {
        Style::Line => (line(), colour.stroke_width(3), Vec::new()),
        Style::LineWithMarkers(Marker::Ring) | Style::Markers(Marker::Ring) => {
            let mut ring = at(outline(Marker::Ring, 9.0));
            ring.push(ring[0]);
            (ring, BLACK.stroke_width(2), Vec::new())
        }
        Style::LineWithMarkers(m) => (line(), colour.stroke_width(3), at(outline(m, 6.0))),
        Style::Markers(m) => (Vec::new(), colour.stroke_width(3), at(outline(m, 6.0))),
    };
    (
        PathElement::new(path, path_style),
        Polygon::new(fill, colour.filled()),
    )
}

impl LinePlot {
    pub fn render(&self) -> Canvas {
        let (w, h) = (self.width.max(320), self.height.max(240));
        let mut canvas = Canvas::new(w, h, [255, 255, 255]);
        canvas.draw(|area| self.draw_on(area));
        canvas
    }

    fn draw_on(&self, area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>) -> Option<()> {
        let points = || self.series.iter().flat_map(|s| s.points.iter());
        let x_axis = Axis::fit(
            points().map(|p| p.0).chain(self.markers.iter().copied()),
            self.x_log,
        );
        let mut y_axis = Axis::fit(points().map(|p| p.1), self.y_log);
        y_axis.hi += self.headroom.max(0.0) * (y_axis.hi - y_axis.lo);
        let (y_lo, y_hi) = (y_axis.value(y_axis.lo), y_axis.value(y_axis.hi));
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, font(TITLE_SIZE, Weight::Bold))
            .margin(18)
            .x_label_area_size(56)
            .y_label_area_size(84)
            .build_cartesian_2d(x_axis, y_axis)
            .ok()?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style(font(LABEL_SIZE, Weight::Regular))
            .label_style(font(TICK_SIZE, Weight::Regular))
            .bold_line_style(RGBColor(215, 215, 215))
            .light_line_style(RGBColor(240, 240, 240))
            .axis_style(BLACK.stroke_width(1))
            .draw()
            .ok()?;
        if !self.markers.is_empty() {
            let lines = self
                .markers
                .iter()
                .map(|&x| PathElement::new(vec![(x, y_lo), (x, y_hi)], MARK_COLOUR.stroke_width(1)));
            let drawn = chart.draw_series(lines).ok()?;
            if !self.marker_label.is_empty() {
                drawn.label(&self.marker_label).legend(|(x, y)| {
                    PathElement::new(
                        vec![(x + 12, y - 8), (x + 12, y + 8)],
                        MARK_COLOUR.stroke_width(2),
                    )
                });
            }
        }
        for s in &self.series {
            let colour = rgb(s.colour);
            let (line, marker) = match s.style {
                Style::Line => (true, None),
                Style::LineWithMarkers(m) => (true, Some(m)),
                Style::Markers(m) => (false, Some(m)),
            };
            let anchor = if line {
                let points = s.points.iter().copied();
                chart
                    .draw_series(LineSeries::new(points, colour.stroke_width(3)))
                    .ok()?
            } else {
                chart
                    .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                    .ok()?
            };
            if !s.name.is_empty() {
                let style = s.style;
                anchor.label(&s.name).legend(move |at| {
                    let (path, fill) = legend_sample(style, colour, at);
                    EmptyElement::at((0, 0)) + path + fill
                });
            }
            if let Some(m) = marker {
                draw_marker(&mut chart, &s.points, m, colour);
            }
            let text = font(POINT_LABEL_SIZE, Weight::Regular).color(&RGBColor(60, 60, 60));
            let labels = s
                .points
                .iter()
                .zip(&s.labels)
                .filter(|(_, l)| !l.is_empty())
                .map(|(&p, l)| EmptyElement::at(p) + Text::new(l.clone(), (8, -20), text.clone()));
            chart.draw_series(labels).ok()?;
        }
        let position = match self.legend {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
            Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
        };
        chart
            .configure_series_labels()
            .position(position)
            .margin(12)
            .legend_area_size(36)
            .label_font(font(LABEL_SIZE, Weight::Regular))
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(160, 160, 160))
            .draw()
            .ok()
    }

    pub fn write_png(&self, path: &Path) -> Result<(), Error> {
        self.render().write_png(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_written_plainly() {
        let cases = [
            (0.0, "0"),
            (1.0, "1"),
            (2.0, "2"),
            (0.005, "0.005"),
            (0.25, "0.25"),
            (150.0, "150"),
            (5000.0, "5000"),
            (20000.0, "20\u{2009}000"),
            (-0.1, "-0.1"),
            (1e-4, "0.0001"),
        ];
        for (v, text) in cases {
            assert_eq!(plain(v), text, "{v}");
        }
    }

    #[test]
    fn a_short_log_axis_ticks_1_2_5_and_a_long_one_decades() {
        let short = Axis::fit([1.5, 40.0].into_iter(), true);
        assert_eq!(short.ticks(), [2.0, 5.0, 10.0, 20.0]);
        let long = Axis::fit([1e-3, 10.0].into_iter(), true);
        assert_eq!(long.ticks(), [1e-3, 1e-2, 1e-1, 1.0, 10.0]);
        let linear = Axis::fit([0.0, 470.0].into_iter(), false);
        assert_eq!(linear.ticks(), [0.0, 100.0, 200.0, 300.0, 400.0]);
    }

    #[test]
    fn a_plot_draws_each_series_in_its_colour() {
        let plot = LinePlot {
            title: "A title".into(),
            series: vec![Series::new(
                "squares",
                (0..20).map(|i| (i as f64, (i * i) as f64)).collect(),
                PALETTE[1],
                Style::LineWithMarkers(Marker::Square),
            )],
            markers: vec![5.0],
            marker_label: "edges".into(),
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
            series: vec![Series::new(
                "b",
                vec![(0.0, 1.0), (1.0, 0.0), (10.0, 100.0)],
                PALETTE[0],
                Style::Markers(Marker::Circle),
            )],
            x_log: true,
            y_log: true,
            ..Default::default()
        };
        let _ = plot.render();
    }
}
