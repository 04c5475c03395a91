//! The speed/accuracy trade-off: a sweep over shading model × tessellation level × precision ×
//! interpolation, each configuration timed and compared against the analytic reference.
//!
//! In: a [`Scene`](crate::scene::Scene) and a [`SweepSpec`] (which models, levels, precisions,
//! interpolations; how many timed runs after how many warm-up runs; an optional image size).
//! Out: a [`Sweep`]: one [`Row`] per configuration (median wall time per frame, lighting
//! evaluations, pixels shaded, [`ErrorMetrics`] against the reference, Pareto mark), and the
//! answers to "most accurate within a time budget" and "cheapest under an error bound";
//! [`report`] turns it into a table, CSV, JSON and the log–log plot.
//!
//! Invariants: the measurement ([`measure`]), the error metrics ([`error_metrics`]) and the
//! Pareto rule ([`pareto_front`]) are separate functions; the last two are pure. Errors are
//! compared over the pixels both images cover, on colours clamped to [0, 1] (what a display
//! shows); see `docs/tradeoff.md`.

mod config;
mod measure;
mod metrics;
mod pareto;
pub mod report;
mod sweep;

pub use config::{
    Config, DEFAULT_LEVELS, MAX_LEVEL, MAX_ROUNDS, MAX_RUNS, SweepSpec, Timing, has_tessellation_axis,
    level_scene, tessellation,
};
pub use measure::{Measurement, measure, measure_as, median};
pub use metrics::{ErrorMetrics, OFF_THRESHOLD_LEVELS, PixelError, error_metrics, pixel_errors};
pub use pareto::{ERROR_TIE, Point, cheapest_under_error, most_accurate_within, pareto_front};
pub use sweep::{ReferenceKind, Row, Sweep, run};
