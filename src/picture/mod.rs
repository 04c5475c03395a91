//! Pictures people look at: 8-bit canvases, line plots and labelled rows of renders, drawn
//! with plotters in an embedded font, and PNG files.
//!
//! In: pixels (from framebuffers), series of points (profiles, trade-offs), text.
//! Out: [`Canvas`] (RGB8, scaled copies, plotters drawing), [`plot::LinePlot`] (axes with
//! plain-number ticks, legends, markers), [`labelled_row`] (renders side by side with titles
//! and captions), and PNG files written with errors that name the path.
//!
//! This module draws; it knows nothing of light or shading.

mod canvas;
pub mod plot;
mod row;
pub mod text;

pub use canvas::{Canvas, Colour8, write_png_16};
pub use row::{Panel, enlargement, labelled_row};
