//! Text in figures: DejaVu Sans (regular and bold, cut to the characters figures use; see
//! `assets/fonts/README.md`), embedded in the binary and registered with plotters once, so
//! that no font is needed on the machine.
//!
//! In: a string, a size in pixels, a weight, a colour and where to put it. Out: anti-aliased
//! text drawn on a plotters drawing area, and its measured width.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, register_font};
use std::sync::Once;

const REGULAR: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-subset.ttf");
const BOLD: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-Bold-subset.ttf");

/// The family figures use (registered under plotters' `sans-serif`).
const FAMILY: &str = "sans-serif";

/// Registers the embedded fonts with plotters (once per process).
pub fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font (checked by a test); a failure would leave
        // figures without text, never a panic in a user's run.
        let _ = register_font(FAMILY, FontStyle::Normal, REGULAR);
        let _ = register_font(FAMILY, FontStyle::Bold, BOLD);
    });
}

/// Regular or bold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weight {
    Regular,
    Bold,
}

/// The font at `size` pixels.
pub fn font(size: f64, weight: Weight) -> FontDesc<'static> {
    register_fonts();
    let style = match weight {
        Weight::Regular => FontStyle::Normal,
        Weight::Bold => FontStyle::Bold,
    };
    FontDesc::new(FontFamily::Name(FAMILY), size, style)
}

/// The width of `text` in pixels.
pub fn text_width(text: &str, size: f64, weight: Weight) -> u32 {
    font(size, weight).box_size(text).map_or(0, |(w, _)| w)
}

/// Draws `text` with its top-left corner at `(x, y)`.
pub fn draw_text(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    text: &str,
    (x, y): (i32, i32),
    size: f64,
    weight: Weight,
    colour: RGBColor,
) {
    let style = font(size, weight)
        .color(&colour)
        .pos(Pos::new(HPos::Left, VPos::Top));
    // Drawing text on an in-memory buffer fails only for a missing font (see register_fonts).
    let _ = area.draw_text(text, &style, (x, y));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_fonts_are_valid_and_measure_text() {
        register_fonts();
        assert!(ab_glyph_valid(REGULAR) && ab_glyph_valid(BOLD));
        let narrow = text_width("il", 20.0, Weight::Regular);
        let wide = text_width("MW", 20.0, Weight::Regular);
        assert!(0 < narrow && narrow < wide, "{narrow} {wide}");
        assert!(text_width("Gouraud", 20.0, Weight::Bold) > text_width("Gouraud", 20.0, Weight::Regular));
    }

    fn ab_glyph_valid(bytes: &'static [u8]) -> bool {
        register_font("check", FontStyle::Normal, bytes).is_ok()
    }
}
