//! `docs/analyses.md`: how the analyses decide (fixed text in `analyses-template.md`), with
//! every figure it quotes measured here by the studies `shadelab analyze` runs, so that the
//! page cannot drift from what the command prints.

use super::{Handbook, Page, Sources, lit_sphere, sci};
use crate::analysis::mach_bands::Adjacency;
use crate::analysis::mach_bands::{WEBER_FRACTION, mach_bands};
use crate::analysis::perception::Dog;
use crate::analysis::study::{
    TJunctionFix, crease_study, highlight_study, mach_band_study, t_junction_study,
};
use crate::error::Error;
use crate::render::{RenderOptions, prepare, render};
use crate::scene::Scene;
use crate::shading::ShadingModel;

const TEMPLATE: &str = include_str!("analyses-template.md");

/// The template with every `{{name}}` replaced by its value; an unknown or missing name is an
/// error (the page would show a hole).
pub fn fill(template: &str, values: &[(&str, String)]) -> Result<String, Error> {
    let mut text = template.to_string();
    for (name, value) in values {
        let key = format!("{{{{{name}}}}}");
        if !text.contains(&key) {
            return Err(Error::input(
                "analyses-template.md",
                format!("no {key} in the template"),
            ));
        }
        text = text.replace(&key, value);
    }
    match text.find("{{") {
        Some(i) => Err(Error::input(
            "analyses-template.md",
            format!(
                "no value for {}",
                &text[i..text[i..].find("}}").map_or(text.len(), |j| i + j + 2)]
            ),
        )),
        None => Ok(text),
    }
}

fn list(values: impl IntoIterator<Item = String>) -> String {
    values.into_iter().collect::<Vec<_>>().join(", ")
}

fn mach_band_values(values: &mut Vec<(&str, String)>) -> Result<(), Error> {
    let default = prepare(&Scene::default_scene())?;
    let gouraud = &mach_band_study(&default, &[ShadingModel::Gouraud], &Dog::STANDARD)?[0].report;
    values.push(("gouraud_rows_max_jump", format!("{}", gouraud.rows.max_jump)));
    values.push(("gouraud_columns_c0", gouraud.columns.c0.to_string()));
    values.push(("gouraud_columns_measured", gouraud.columns.measured.to_string()));
    let (mut c0, mut measured, mut jumps, mut contrasts, mut visible) = (0, 0, Vec::new(), Vec::new(), 0);
    for slices in [8, 16, 32, 64, 128] {
        let p = prepare(&lit_sphere(slices, 192, [0.0, 0.0, 1.0], 0.0)?)?;
        let fb = render(&p, &RenderOptions::new(ShadingModel::Flat))?.framebuffer;
        let rows = mach_bands(&fb, &Adjacency::of_prepared(&p), &Dog::STANDARD).rows;
        (c0, measured) = (c0 + rows.c0, measured + rows.measured);
        jumps.push(format!("{:.3}", rows.median_jump));
        contrasts.push(format!("{:.3}", rows.median_c0_contrast));
        if rows.median_c0_contrast > WEBER_FRACTION {
            visible = slices;
        }
    }
    let share = if c0 == measured {
        "every one".to_string()
    } else {
        format!("{c0} of {measured}")
    };
    values.push(("flat_sphere_c0_share", share));
    values.push(("flat_sphere_median_jumps", list(jumps)));
    values.push(("flat_sphere_median_contrasts", list(contrasts)));
    values.push(("flat_sphere_visible_up_to", visible.to_string()));
    Ok(())
}

fn highlight_values(values: &mut Vec<(&str, String)>, sources: &Sources) -> Result<(), Error> {
    let misses = |study: &crate::analysis::study::HighlightStudy, object: usize| {
        let m: Vec<String> = study
            .report
            .misses()
            .filter(|p| p.object == object)
            .map(|p| p.polygon.to_string())
            .collect();
        match m.len() {
            0 => "no miss".to_string(),
            1 => format!("a miss, polygon {}", m[0]),
            n => format!("{n} misses, polygons {}", m.join(", ")),
        }
    };
    let plane = highlight_study(&prepare(&Scene::load(
        &sources.scenes.join("highlight-plane.toml"),
    )?)?)?;
    let o = &plane.report.objects[0];
    values.push(("plane_gouraud_peak", format!("{:.4}", o.gouraud_peak)));
    values.push(("plane_phong_peak", format!("{:.4}", o.phong_peak)));
    values.push(("plane_reference_peak", format!("{:.4}", o.reference_peak)));
    values.push(("plane_misses", misses(&plane, 0)));
    let default = highlight_study(&prepare(&Scene::default_scene())?)?;
    let [sphere, floor] = [&default.report.objects[0], &default.report.objects[1]];
    values.push(("floor_gouraud_peak", format!("{:.3}", floor.gouraud_peak)));
    values.push(("floor_reference_peak", format!("{:.3}", floor.reference_peak)));
    values.push(("floor_misses", misses(&default, 1)));
    values.push(("sphere_gouraud_peak", format!("{:.3}", sphere.gouraud_peak)));
    values.push(("sphere_reference_peak", format!("{:.3}", sphere.reference_peak)));
    values.push(("sphere_gouraud_area", sphere.gouraud_area.to_string()));
    values.push(("sphere_reference_area", sphere.reference_area.to_string()));
    let oversize = if sphere.oversize() {
        "oversize"
    } else {
        "not oversize"
    };
    values.push(("sphere_oversize", oversize.to_string()));
    let sphere_study = |slices| -> Result<_, Error> {
        let s = highlight_study(&prepare(&lit_sphere(slices, 128, [0.3, 0.5, 1.0], 0.8)?)?)?;
        Ok(s.report.objects[0])
    };
    let mut excess = Vec::new();
    for slices in [12, 16, 32, 64] {
        let o = sphere_study(slices)?;
        excess.push(format!("{:+}", o.gouraud_area as i64 - o.reference_area as i64).replace('-', "−"));
    }
    values.push(("oversize_excess", list(excess)));
    let mut coarse = Vec::new();
    let mut all_missed = true;
    for slices in [6, 8] {
        let o = sphere_study(slices)?;
        let share = o.gouraud_peak / o.reference_peak;
        all_missed &= o.gouraud_area == 0;
        coarse.push(format!("{:.0} %", 100.0 * share));
    }
    values.push(("coarse_gouraud_peaks", list(coarse)));
    let verdict = if all_missed { "missed entirely" } else { "dimmed" };
    values.push(("coarse_verdict", verdict.to_string()));
    Ok(())
}

fn seam_and_normal_values(values: &mut Vec<(&str, String)>, sources: &Sources) -> Result<(), Error> {
    let t = prepare(&Scene::load(&sources.scenes.join("t-junction.toml"))?)?;
    let study = t_junction_study(&t, &TJunctionFix::BOTH)?;
    let j = &study.junctions[0];
    values.push(("seam_before", format!("{:.3}", j.before.max_jump)));
    values.push(("seam_subdivided", sci(j.after[0].max_jump)));
    values.push(("seam_ghost", sci(j.after[1].max_jump)));
    let corrugated = prepare(&Scene::load(&sources.scenes.join("corrugated.toml"))?)?;
    let r = &crease_study(&corrugated)?.objects[0];
    values.push((
        "corrugated_unrepresentative",
        r.unrepresentative.len().to_string(),
    ));
    values.push(("corrugated_vertices", r.vertices.to_string()));
    values.push(("corrugated_worst", format!("{:.0}", r.worst_degrees())));
    values.push(("corrugated_error", format!("{:.3}", r.shading_error)));
    values.push(("creased_vertices", r.fixed_vertices.to_string()));
    let none = |n: usize| if n == 0 { "none".to_string() } else { n.to_string() };
    values.push(("creased_unrepresentative", none(r.fixed_unrepresentative)));
    values.push(("creased_error", format!("{}", r.fixed_shading_error)));
    Ok(())
}

pub fn add(book: &mut Handbook, sources: &Sources) -> Result<(), Error> {
    let mut values = Vec::new();
    mach_band_values(&mut values)?;
    highlight_values(&mut values, sources)?;
    seam_and_normal_values(&mut values, sources)?;
    book.pages.push(Page {
        path: "analyses.md".into(),
        text: fill(TEMPLATE, &values)?,
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_template_is_filled_completely_or_not_at_all() {
        assert_eq!(
            fill("a {{x}} b {{y}}", &[("x", "1".into()), ("y", "2".into())]).unwrap(),
            "a 1 b 2"
        );
        assert!(
            fill("a {{x}} b {{y}}", &[("x", "1".into())])
                .unwrap_err()
                .to_string()
                .contains("{{y}}")
        );
        assert!(fill("a {{x}}", &[("x", "1".into()), ("z", "2".into())]).is_err());
    }
}
