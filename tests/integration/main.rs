//! shadelab's integration tests, one binary with a module per area (as tiny-skia's
//! `tests/integration`): one link instead of one per file, and one set of helpers
//! ([`common`]: the CLI runner, scratch folders, proptest settings).
//!
//! - [`illum`]: the Phong evaluators, the lecture's claims, stability, `eval`.
//! - [`mesh`]: real meshes, bad OBJ input, normals, welding, clipping, framing.
//! - [`raster`]: the scanline rasterizer against the barycentric cross-check.
//! - [`render`]: the pipeline and the three shading models.
//! - [`plan`]: the render plan, the specialized kernels and the parallel renderer.
//! - [`analysis`]: Mach bands, highlights, T-vertex seams, unrepresentative normals.
//! - [`exercise`]: the solver, the answer checker, grading.
//! - [`courses`]: exercises as courses write them: conventions, OpenGL lights, variants,
//!   sheets, the PrairieLearn export.
//! - [`exact`]: exact forms, whole small spaces searched.
//! - [`scaling`]: linear-time solving and grading (n against 10n in one run).
//! - [`tradeoff`]: the speed/accuracy sweep.
//! - [`verify`]: another renderer's image checked and diagnosed (Mesa llvmpipe fixtures).
//! - [`docs`]: the handbook equals what `shadelab docs` generates.
//! - [`cli`]: help text, defaults as typed, values in words.
//! - [`doc_commands`]: every command the README and docs show runs as written.
//! - [`hardening`]: bad input through every route: one-line errors, no abort, no NaN, no
//!   clobbered output (issue 16).
//! - [`fuzz_regressions`]: every input a fuzzer crashed on, and the fuzz corpora, replayed.
//! - [`serve`]: `shadelab serve`'s HTTP API, on a server started on a free port.
//! - [`browser`]: the page in headless Chromium (skipped without a browser).

mod common;

mod analysis;
mod browser;
mod cli;
mod courses;
mod doc_commands;
mod docs;
mod exact;
mod exercise;
mod fuzz_regressions;
mod hardening;
mod illum;
mod mesh;
mod plan;
mod raster;
mod render;
mod scaling;
mod serve;
mod tradeoff;
mod verify;
