//! Timing one configuration, the crate's one timing loop (`tradeoff` and `shadelab bench`):
//! `warmup` untimed renders, then `runs` timed ones, each frame reusing the previous frame's
//! framebuffer (`render_into`, as a real-time renderer and the peer harness's OSMesa context
//! do); the wall time per frame is their median (robust against the odd slow run on a shared
//! machine).
//!
//! In: a prepared scene, render options, a [`Timing`] (and, for [`measure_as`], the output:
//! a linear framebuffer or an 8-bit picture). Out: a [`Measurement`] with the samples, their
//! median and the last render (output and counts).

use super::config::Timing;
use crate::framebuffer::Framebuffer;
use crate::render::{Output, Prepared, Render, RenderOptions, Stages, render_as};
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct Measurement<O = Framebuffer> {
    /// Wall time of each timed run, seconds (each call of `render_into`, clearing included).
    pub samples: Vec<f64>,
    /// The median of `samples`, seconds per frame.
    pub seconds: f64,
    /// The last timed render.
    pub render: Render<O>,
    /// Each timed run's stages ([`Render::stages`]), in the order of `samples`.
    pub stages: Vec<Stages>,
}

pub use crate::math::median;

/// Renders `warmup` times untimed, then `timing.runs` (at least one) times timed.
pub fn measure(prepared: &Prepared, options: &RenderOptions, timing: Timing) -> crate::Result<Measurement> {
    measure_as(prepared, options, (), timing)
}

/// [`measure`] rendering into output `O` made with `settings` (`shadelab bench` times the
/// 8-bit picture `render` writes).
pub fn measure_as<O: Output>(
    prepared: &Prepared,
    options: &RenderOptions,
    settings: O::Settings,
    timing: Timing,
) -> crate::Result<Measurement<O>> {
    let mut last: Option<Render<O>> = None;
    let frame = |last: &mut Option<Render<O>>| {
        render_as(prepared, options, settings, last.take().map(|r| r.framebuffer)).map(|r| *last = Some(r))
    };
    for _ in 0..timing.warmup {
        frame(&mut last)?;
    }
    let mut samples = Vec::with_capacity(timing.runs as usize);
    let mut stages = Vec::with_capacity(timing.runs as usize);
    for _ in 0..timing.runs.max(1) {
        let start = Instant::now();
        frame(&mut last)?;
        samples.push(start.elapsed().as_secs_f64());
        stages.extend(last.as_ref().map(|r| r.stages));
    }
    let render = last.expect("at least one timed run");
    let seconds = median(&samples).unwrap_or(render.seconds);
    Ok(Measurement {
        samples,
        seconds,
        render,
        stages,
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
