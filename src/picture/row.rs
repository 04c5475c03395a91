//! Pictures side by side on a dark strip, each with a title and a caption under it
//! (the lecture's "Flat | Gouraud | Phong" layout).

use super::canvas::Canvas;

/// One picture of a row, with its labels.
pub struct Panel {
    pub canvas: Canvas,
    pub title: String,
    pub caption: String,
}

/// Height of the label strip under each picture.
const LABEL_HEIGHT: i64 = 40;
const GAP: i64 = 8;

/// The panels left to right, top-aligned, each captioned.
pub fn labelled_row(panels: &[Panel]) -> Canvas {
    let width: i64 = panels.iter().map(|p| p.canvas.width as i64 + GAP).sum::<i64>() + GAP;
    let height = panels.iter().map(|p| p.canvas.height as i64).max().unwrap_or(0);
    let mut row = Canvas::new(
        width.max(1) as u32,
        (height + LABEL_HEIGHT + 2 * GAP) as u32,
        [24, 24, 28],
    );
    let mut x = GAP;
    for panel in panels {
        row.blit(&panel.canvas, x, GAP);
        row.text(x, GAP + height + 8, &panel.title, 2, [255, 255, 255]);
        row.text(x, GAP + height + 26, &panel.caption, 1, [200, 200, 200]);
        x += panel.canvas.width as i64 + GAP;
    }
    row
}
