//! Pictures side by side on a dark strip, each with a title and a caption under it (the
//! lecture's "Flat | Gouraud | Phong" layout). Small renders are enlarged by a whole factor
//! (each pixel a square block, so every pixel stays exactly as rendered) to read on a
//! projector.

use super::canvas::{Canvas, Colour8};
use super::text::{Weight, draw_text, text_width};
use plotters::style::RGBColor;

/// One picture of a row, with its labels.
pub struct Panel {
    pub canvas: Canvas,
    pub title: String,
    pub caption: String,
}

const BACKGROUND: Colour8 = [24, 24, 28];
const TITLE: RGBColor = RGBColor(255, 255, 255);
const CAPTION: RGBColor = RGBColor(200, 200, 205);
const TITLE_SIZE: f64 = 22.0;
const CAPTION_SIZE: f64 = 16.0;
const GAP: u32 = 12;
/// Renders are enlarged towards this height (by the nearest whole factor, at least 1).
const READABLE_HEIGHT: u32 = 256;

/// The whole factor a row of pictures `height` tall is enlarged by.
pub fn enlargement(height: u32) -> u32 {
    ((READABLE_HEIGHT as f64 / height.max(1) as f64).round() as u32).max(1)
}

/// The panels left to right, top-aligned, each captioned.
pub fn labelled_row(panels: &[Panel]) -> Canvas {
    let tallest = panels.iter().map(|p| p.canvas.height).max().unwrap_or(0);
    let scale = enlargement(tallest);
    let columns: Vec<u32> = panels
        .iter()
        .map(|p| {
            (p.canvas.width * scale)
                .max(text_width(&p.title, TITLE_SIZE, Weight::Bold))
                .max(text_width(&p.caption, CAPTION_SIZE, Weight::Regular))
        })
        .collect();
    let width = columns.iter().map(|w| w + GAP).sum::<u32>() + GAP;
    let labels = GAP + TITLE_SIZE as u32 + 6 + CAPTION_SIZE as u32 + GAP;
    let mut row = Canvas::new(width.max(1), GAP + tallest * scale + labels, BACKGROUND);
    let mut x = GAP;
    for (panel, column) in panels.iter().zip(&columns) {
        row.blit_scaled(&panel.canvas, x, GAP, scale);
        x += column + GAP;
    }
    let under = (GAP + tallest * scale + GAP) as i32;
    row.draw(|area| {
        let mut x = GAP as i32;
        for (panel, column) in panels.iter().zip(&columns) {
            draw_text(area, &panel.title, (x, under), TITLE_SIZE, Weight::Bold, TITLE);
            let caption_y = under + TITLE_SIZE as i32 + 6;
            draw_text(
                area,
                &panel.caption,
                (x, caption_y),
                CAPTION_SIZE,
                Weight::Regular,
                CAPTION,
            );
            x += (column + GAP) as i32;
        }
    });
    row
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel(width: u32, height: u32, colour: Colour8) -> Panel {
        Panel {
            canvas: Canvas::new(width, height, colour),
            title: "Gouraud".into(),
            caption: "137 evaluations (1 per vertex)".into(),
        }
    }

    #[test]
    fn every_render_is_in_the_row_pixel_for_pixel_and_its_labels_are_drawn_under_it() {
        let panels = [panel(40, 30, [200, 10, 10]), panel(40, 30, [10, 200, 10])];
        let row = labelled_row(&panels);
        let scale = enlargement(30);
        assert!(scale > 1);
        let column = text_width(&panels[0].caption, CAPTION_SIZE, Weight::Regular).max(40 * scale);
        for (k, p) in panels.iter().enumerate() {
            let x0 = GAP + k as u32 * (column + GAP);
            for y in 0..30 * scale {
                for x in 0..40 * scale {
                    assert_eq!(row.get(x0 + x, GAP + y), p.canvas.get(x / scale, y / scale));
                }
            }
        }
        // Text under the pictures: some pixels there are neither the background nor a render.
        let strip = (GAP + 30 * scale) * row.width..row.height * row.width;
        let text = strip.filter(|&i| row.pixels[i as usize] != BACKGROUND).count();
        assert!(text > 100, "{text} text pixels");
    }
}
