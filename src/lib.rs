//! shadelab: a reference and verification toolkit for Phong illumination and flat /
//! Gouraud / Phong shading, and an exercise solver.
//!
//! Modules follow the pipeline, each using only those listed before it:
//! `math, error, limits, text, output, expr → illum → mesh → raster → shading → render →
//! analysis → exercise → fuzzing` (`fuzzing` holds the promises the fuzz targets check).
//! The binary (`src/main.rs`, `src/cli/`) is the only place that knows clap.

pub mod analysis;
pub mod error;
pub mod exercise;
pub mod expr;
pub mod framebuffer;
pub mod fuzzing;
pub mod handbook;
pub mod illum;
pub mod limits;
pub mod math;
pub mod mesh;
pub mod output;
pub mod picture;
pub mod projection;
pub mod raster;
pub mod render;
pub mod scene;
pub mod shading;
#[cfg(test)]
mod testing;
pub mod text;
pub mod toml_input;
pub mod tradeoff;

pub use error::{Error, Result};
