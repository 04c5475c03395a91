//! Timing one configuration: `warmup` untimed renders, then `runs` timed ones; the wall time
//! per frame is their median (robust against the odd slow run on a shared machine).
//!
//! In: a prepared scene, render options, a [`Timing`]. Out: a [`Measurement`] with the
//! samples, their median and the last render (framebuffer and counts).

use super::config::Timing;
use crate::render::{Prepared, Render, RenderOptions, render};
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct Measurement {
    /// Wall time of each timed run, seconds (each call of `render`, the framebuffer included).
    pub samples: Vec<f64>,
    /// The median of `samples`, seconds per frame.
    pub seconds: f64,
    /// The last timed render.
    pub render: Render,
}

pub use crate::math::median;

/// Renders `warmup` times untimed, then `timing.runs` (at least one) times timed.
pub fn measure(prepared: &Prepared, options: &RenderOptions, timing: Timing) -> crate::Result<Measurement> {
    for _ in 0..timing.warmup {
        render(prepared, options)?;
    }
    let mut samples = Vec::with_capacity(timing.runs as usize);
    let mut last = None;
    for _ in 0..timing.runs.max(1) {
        let start = Instant::now();
        let r = render(prepared, options)?;
        samples.push(start.elapsed().as_secs_f64());
        last = Some(r);
    }
    let render = last.expect("at least one timed run");
    let seconds = median(&samples).unwrap_or(render.seconds);
    Ok(Measurement {
        samples,
        seconds,
        render,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[7.0]), Some(7.0));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn one_slow_run_does_not_move_the_median() {
        assert_eq!(median(&[1.0, 1.1, 50.0, 0.9, 1.0]), Some(1.0));
    }
}
