//! Integration tests of the raster stage: the scanline rasterizer against the barycentric
//! cross-check, watertightness, rotation (in)variance, exactness of linear attributes,
//! perspective-correct interpolation, and robustness on hostile input.
//!
//! Case counts are modest (`PROPTEST_CASES` raises them).

mod support;

mod agree;
mod fill_rule;
mod linear;
mod perspective;
mod robustness;
mod rotation;
mod watertight;
