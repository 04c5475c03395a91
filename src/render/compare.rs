//! The lecture's "Flat | Gouraud | Phong" figure: the three models side by side, each
//! labelled with its name and its count of lighting evaluations.

use super::draw::{Render, RenderOptions, render};
use super::prepare::Prepared;
use crate::picture::Canvas;
use crate::shading::ShadingModel;

/// Renders the scene in the three models with otherwise the same options.
pub fn compare(prepared: &Prepared, options: &RenderOptions) -> crate::Result<Vec<Render>> {
    ShadingModel::ALL
        .iter()
        .map(|&model| render(prepared, &RenderOptions { model, ..*options }))
        .collect()
}

/// Height of the label strip under each image.
const LABEL_HEIGHT: i64 = 40;
const GAP: i64 = 8;

/// The renders side by side on a dark strip, each captioned
/// `FLAT: 160 EVALUATIONS (1 PER POLYGON)`.
pub fn comparison_figure(renders: &[Render]) -> Canvas {
    let (w, h) = renders.first().map_or((0, 0), |r| {
        (r.framebuffer.width() as i64, r.framebuffer.height() as i64)
    });
    let n = renders.len() as i64;
    let mut canvas = Canvas::new(
        (n * w + (n + 1) * GAP) as u32,
        (h + LABEL_HEIGHT + 2 * GAP) as u32,
        [24, 24, 28],
    );
    for (i, r) in renders.iter().enumerate() {
        let x = GAP + i as i64 * (w + GAP);
        canvas.blit(&r.framebuffer.to_canvas(), x, GAP);
        let model = r.options.model;
        canvas.text(x, GAP + h + 8, model.title(), 2, [255, 255, 255]);
        let counts = format!(
            "{} EVALUATIONS (1 PER {})",
            r.counts.evaluations,
            model.evaluated_per().to_uppercase()
        );
        canvas.text(x, GAP + h + 26, &counts, 1, [200, 200, 200]);
    }
    canvas
}
