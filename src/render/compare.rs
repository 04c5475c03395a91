//! The lecture's "Flat | Gouraud | Phong" figure: the three models side by side, each
//! labelled with its name and its count of lighting evaluations.

use super::draw::{Render, RenderOptions, render};
use super::prepare::Prepared;
use crate::picture::{Canvas, Panel, labelled_row};
use crate::shading::ShadingModel;

/// Renders the scene in the three models with otherwise the same options.
pub fn compare(prepared: &Prepared, options: &RenderOptions) -> crate::Result<Vec<Render>> {
    ShadingModel::ALL
        .iter()
        .map(|&model| render(prepared, &RenderOptions { model, ..*options }))
        .collect()
}

/// The renders side by side, each captioned `Flat` / `160 evaluations (1 per polygon)`.
pub fn comparison_figure(renders: &[Render]) -> Canvas {
    let panels: Vec<Panel> = renders
        .iter()
        .map(|r| Panel {
            canvas: r.framebuffer.to_canvas(),
            title: r.options.model.title().to_string(),
            caption: format!(
                "{} evaluations (1 per {})",
                r.counts.evaluations,
                r.options.model.evaluated_per()
            ),
        })
        .collect();
    labelled_row(&panels)
}
