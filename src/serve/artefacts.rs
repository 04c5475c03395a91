//! The lecture's artefacts measured on the frame a view shows, by the library's analyses:
//! the error against the analytic reference (`tradeoff::pixel_errors` / `error_metrics`),
//! the predicted Mach bands (`analysis::mach_bands`, the centre–surround model of
//! `analyze --mach-bands`), Gouraud's missed and oversized highlights
//! (`analysis::highlights`), and T-vertex seams before and after the two fixes
//! (`mesh::t_junctions`, `analysis::t_junctions::seam`).
//!
//! In: the view, its prepared scene (and the unfixed one, for T-junctions), the frame shown.
//! Out: [`Measured`]: what to draw over the picture ([`Marks`]) and a JSON summary with the
//! numbers (the page's side panel, `/api/analysis`, the `X-Shadelab-Analysis` header).

use super::ApiError;
use super::frame::Rendered;
use super::params::{Artefact, Fix, Model};
use crate::analysis::highlights::{ObjectIds, highlights, reference_image, specular_only};
use crate::analysis::mach_bands::{Adjacency, Axis, Dog, WEBER_FRACTION, busiest_row, mach_bands};
use crate::analysis::t_junctions::{SEAM_TOLERANCE, seam, with_fixed_meshes};
use crate::framebuffer::Framebuffer;
use crate::mesh::{Mesh, T_JUNCTION_TOLERANCE};
use crate::projection::{Projector, Viewport};
use crate::render::{Prepared, RenderOptions, reference, render};
use crate::shading::ShadingModel;
use crate::tradeoff::{PixelError, error_metrics, pixel_errors};
use glam::DVec3;
use serde_json::{Value, json};

/// What an artefact overlay draws.
#[derive(Clone, Debug, Default)]
pub struct Marks {
    /// Per pixel (row-major), the error against the reference (replaces the picture by a map).
    pub errors: Option<Vec<PixelError>>,
    /// Predicted visible bands: (x, y, light?).
    pub bands: Vec<(u32, u32, bool)>,
    /// Polygon ids whose highlight Gouraud misses, and those it makes too large.
    pub missed: Vec<u32>,
    pub oversize: Vec<u32>,
    /// T-junctions: the edge A–B and the vertex C, world space.
    pub junctions: Vec<(DVec3, DVec3, DVec3)>,
}

/// An artefact's marks and numbers.
pub struct Measured {
    pub marks: Marks,
    pub summary: Value,
}

/// The error map's scale: errors from 10⁻⁴ to 10⁻¹ span the colour map (log scale).
pub const ERROR_SCALE: (f64, f64) = (1e-4, 1e-1);

fn model_error(what: &str) -> ApiError {
    ApiError::bad_request(
        "overlay",
        format!("overlay: {what} is measured on a flat, Gouraud or Phong frame, not on the reference"),
    )
}

/// Measures the view's artefact on `shown`; `None` for no overlay.
pub fn measure(
    artefact: Artefact,
    prepared: &Prepared,
    unfixed: &Prepared,
    options: &RenderOptions,
    shown: &Rendered,
) -> Result<Option<Measured>, ApiError> {
    let Model::Shaded(model) = shown.model else {
        return match artefact {
            Artefact::None => Ok(None),
            _ => Err(model_error("an artefact")),
        };
    };
    let fb = &shown.framebuffer;
    Ok(Some(match artefact {
        Artefact::None => return Ok(None),
        Artefact::Error => error_map(prepared, fb, model)?,
        Artefact::MachBands => bands(prepared, fb, model),
        Artefact::Highlights => highlight_marks(prepared, options)?,
        Artefact::TJunctions => junctions(unfixed, options)?,
    }))
}

fn failed(parameter: &str) -> impl Fn(crate::Error) -> ApiError + '_ {
    move |e| ApiError::bad_request(parameter, e.to_string())
}

fn error_map(prepared: &Prepared, fb: &Framebuffer, model: ShadingModel) -> Result<Measured, ApiError> {
    if !prepared.has_exact_surfaces() {
        return Err(ApiError::bad_request(
            "overlay",
            "overlay: the error map needs the analytic reference, which exists for scenes of spheres, planes and cylinders only",
        ));
    }
    let truth = reference(prepared).map_err(failed("overlay"))?;
    let metrics = error_metrics(&truth, fb);
    let errors =
        pixel_errors(&truth, fb).ok_or_else(|| ApiError::internal("the reference has another size"))?;
    Ok(Measured {
        summary: json!({
            "overlay": "error",
            "model": model.name(),
            "against": "the analytic reference (exact surfaces and normals, f64)",
            "metrics": metrics,
            "scale": { "from": ERROR_SCALE.0, "to": ERROR_SCALE.1, "kind": "log10 of the largest channel difference" },
        }),
        marks: Marks {
            errors: Some(errors),
            ..Marks::default()
        },
    })
}

fn bands(prepared: &Prepared, fb: &Framebuffer, model: ShadingModel) -> Measured {
    let dog = Dog::STANDARD;
    let report = mach_bands(fb, &Adjacency::of_prepared(prepared), &dog);
    let marks: Vec<(u32, u32, bool)> = report
        .breaks
        .iter()
        .filter_map(|b| {
            let band = b.band.filter(|band| band.is_visible())?;
            let (x, y) = match b.axis {
                Axis::Row => (band.position as u32, b.line),
                Axis::Column => (b.line, band.position as u32),
            };
            Some((x, y, band.is_light()))
        })
        .collect();
    Measured {
        summary: json!({
            "overlay": "mach",
            "model": model.name(),
            "perception": { "centre_sigma": dog.centre_sigma, "surround_sigma": dog.surround_sigma, "gain": dog.gain, "visible_at": WEBER_FRACTION },
            "rows": report.rows,
            "columns": report.columns,
            "busiest_row": busiest_row(&report),
            "marked_pixels": marks.len(),
        }),
        marks: Marks {
            bands: marks,
            ..Marks::default()
        },
    }
}

fn highlight_marks(prepared: &Prepared, options: &RenderOptions) -> Result<Measured, ApiError> {
    let specular = specular_only(prepared).map_err(failed("overlay"))?;
    let draw = |model| {
        render(&specular, &RenderOptions { model, ..*options })
            .map(|r| r.framebuffer)
            .map_err(failed("overlay"))
    };
    let (gouraud, phong) = (draw(ShadingModel::Gouraud)?, draw(ShadingModel::Phong)?);
    let (truth, source) = reference_image(&specular).map_err(failed("overlay"))?;
    let report = highlights(&gouraud, &phong, &truth, &ObjectIds::of_prepared(&specular))
        .map_err(failed("overlay"))?;
    let missed: Vec<u32> = report.misses().map(|p| p.polygon).collect();
    let oversize: Vec<u32> = report
        .polygons
        .iter()
        .filter(|p| p.oversize)
        .map(|p| p.polygon)
        .collect();
    Ok(Measured {
        summary: json!({
            "overlay": "highlight",
            "against": source,
            "objects": report.objects,
            "missed_polygons": missed,
            "oversize_polygons": oversize,
        }),
        marks: Marks {
            missed,
            oversize,
            ..Marks::default()
        },
    })
}

fn junctions(unfixed: &Prepared, options: &RenderOptions) -> Result<Measured, ApiError> {
    let gouraud = RenderOptions {
        model: ShadingModel::Gouraud,
        ..*options
    };
    let projector = Projector::new(
        &unfixed.camera,
        Viewport::new(unfixed.width, unfixed.height).map_err(failed("width"))?,
    );
    let draw = |p: &Prepared| render(p, &gouraud).map(|r| r.framebuffer).map_err(failed("fix"));
    let variants: Vec<(Fix, Framebuffer)> = [
        (Fix::None, draw(unfixed)?),
        (
            Fix::Subdivide,
            draw(&with_fixed_meshes(unfixed, Mesh::subdivided).map_err(failed("fix"))?)?,
        ),
        (
            Fix::Ghost,
            draw(&with_fixed_meshes(unfixed, Mesh::ghost_vertex_fixed).map_err(failed("fix"))?)?,
        ),
    ]
    .into();
    let mut marks = Vec::new();
    let mut rows = Vec::new();
    for (object, o) in unfixed.objects.iter().enumerate() {
        for j in o.mesh.t_junctions(T_JUNCTION_TOLERANCE) {
            let (a, b, c) = (
                o.mesh.position(j.edge.0),
                o.mesh.position(j.edge.1),
                o.mesh.position(j.vertex),
            );
            marks.push((a, b, c));
            let seams: Vec<f64> = variants
                .iter()
                .map(|(_, fb)| seam(fb, &projector, a, b, &[c]).max_jump)
                .collect();
            rows.push(json!({
                "object": object,
                "polygon": j.polygon,
                "edge": [j.edge.0, j.edge.1],
                "vertex": j.vertex,
                "t": j.t,
                "seam_unfixed": seams[0],
                "seam_subdivided": seams[1],
                "seam_ghost_vertex": seams[2],
            }));
        }
    }
    Ok(Measured {
        summary: json!({
            "overlay": "tjunction",
            "measured_in": "Gouraud renders: the largest colour jump across the edge A–B",
            "seam_tolerance": SEAM_TOLERANCE,
            "junctions": rows,
        }),
        marks: Marks {
            junctions: marks,
            ..Marks::default()
        },
    })
}
