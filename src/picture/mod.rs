//! Pictures people look at: 8-bit canvases with labels, line plots, PNG files.
//!
//! In: pixels (from framebuffers), series of points (profiles, trade-offs), text.
//! Out: [`Canvas`] (RGB8, lines, rectangles, 5 × 7 bitmap text), [`plot::LinePlot`], and PNG
//! files written with errors that name the path.
//!
//! This module draws; it knows nothing of light or shading.

mod canvas;
pub mod font;
pub mod plot;
mod row;

pub use canvas::{Canvas, Colour8, write_png_16};
pub use row::{Panel, labelled_row};
