//! shadelab: a reference and verification toolkit for Phong illumination and flat /
//! Gouraud / Phong shading, and an exercise solver.
//!
//! Modules follow the pipeline, each using only those listed before it:
//! `math, error, expr → illum → mesh → raster → shading → render → analysis → exercise`;
//! `serve` (the browser front end) uses them all, as the binary's CLI does.
//! The binary (`src/main.rs`, `src/cli/`) is the only place that knows clap.

pub mod analysis;
pub mod error;
pub mod exercise;
pub mod expr;
pub mod framebuffer;
pub mod handbook;
pub mod illum;
pub mod math;
pub mod mesh;
pub mod picture;
pub mod projection;
pub mod raster;
pub mod render;
pub mod scene;
pub mod serve;
pub mod shading;
#[cfg(test)]
mod testing;
pub mod toml_input;
pub mod tradeoff;

pub use error::{Error, Result};
