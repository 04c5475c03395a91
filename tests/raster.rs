//! Integration tests of the raster stage: the scanline rasterizer against the barycentric
//! cross-check, watertightness, rotation (in)variance, exactness of linear attributes,
//! perspective-correct interpolation, and robustness on hostile input.
//!
//! Case counts are modest (`PROPTEST_CASES` raises them).

#[path = "raster/support.rs"]
mod support;

#[path = "raster/agree.rs"]
mod agree;
#[path = "raster/linear.rs"]
mod linear;
#[path = "raster/measure.rs"]
mod measure;
#[path = "raster/perspective.rs"]
mod perspective;
#[path = "raster/robustness.rs"]
mod robustness;
#[path = "raster/rotation.rs"]
mod rotation;
#[path = "raster/watertight.rs"]
mod watertight;
