//! The lecture's "Flat | Gouraud | Phong" figure: the three models side by side, each
//! labelled with its name and its count of lighting evaluations. The three are rendered
//! straight to 8-bit pictures (`render_picture`): the figure needs no linear colours, and an
//! 8192² comparison holds three 200 MB pictures, not three 2 GB framebuffers.

use super::draw::{Render, RenderOptions, render_picture};
use super::prepare::Prepared;
use crate::framebuffer::{Export, Picture};
use crate::picture::{Canvas, Panel, labelled_row};
use crate::shading::ShadingModel;

/// Renders the scene in the three models with otherwise the same options, as 8-bit
/// pictures (linear export, top row first).
pub fn compare(prepared: &Prepared, options: &RenderOptions) -> crate::Result<Vec<Render<Picture>>> {
    ShadingModel::ALL
        .iter()
        .map(|&model| render_picture(prepared, &RenderOptions { model, ..*options }, Export::default()))
        .collect()
}

/// The renders side by side, each captioned `Flat` / `160 evaluations (1 per polygon)`.
pub fn comparison_figure(renders: &[Render<Picture>]) -> Canvas {
    let panels: Vec<Panel> = renders
        .iter()
        .map(|r| Panel {
            canvas: r.framebuffer.canvas.clone(),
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
