//! The Mach band study: the scene in each model, its C0 / C1 breaks and predicted bands, and
//! the scanline with the most measured breaks (the one the profile plot shows).

use super::draw;
use crate::analysis::mach_bands::{Adjacency, MachBandReport, busiest_row, mach_bands, profile_plot};
use crate::analysis::perception::Dog;
use crate::error::Result;
use crate::framebuffer::Framebuffer;
use crate::picture::plot::LinePlot;
use crate::render::Prepared;
use crate::shading::ShadingModel;

/// One model's render and its Mach band report.
#[derive(Clone, Debug)]
pub struct MachBandStudy {
    pub model: ShadingModel,
    pub framebuffer: Framebuffer,
    pub report: MachBandReport,
    /// The row with the most measured breaks (the middle row when there is none).
    pub scanline: u32,
}

impl MachBandStudy {
    /// The profile plot of [`MachBandStudy::scanline`]: luminance, perceived profile, edges.
    pub fn plot(&self, dog: &Dog) -> LinePlot {
        let title = format!("{} shading, scanline y = {}", self.model.title(), self.scanline);
        profile_plot(&self.framebuffer, self.scanline, dog, &title)
    }
}

/// The scene rendered in each of `models` and measured with `dog`.
pub fn mach_band_study(
    prepared: &Prepared,
    models: &[ShadingModel],
    dog: &Dog,
) -> Result<Vec<MachBandStudy>> {
    let adjacency = Adjacency::of_prepared(prepared);
    models
        .iter()
        .map(|&model| {
            let framebuffer = draw(prepared, model)?;
            let report = mach_bands(&framebuffer, &adjacency, dog);
            let scanline = busiest_row(&report).unwrap_or(framebuffer.height() / 2);
            Ok(MachBandStudy {
                model,
                framebuffer,
                report,
                scanline,
            })
        })
        .collect()
}
