//! `docs/artifacts.md`: the artefacts the lecture names, shown and measured: Mach bands
//! (image, scanline profile, predicted perceived profile), the Gouraud highlight miss and the
//! oversize highlight, a T-vertex seam before and after the two fixes, unrepresentative
//! averaged normals before and after the crease threshold.

use super::{Handbook, Page, Picture, Sources, lit_sphere, sci, table};
use crate::analysis::mach_bands::WEBER_FRACTION;
use crate::analysis::normals::UNREPRESENTATIVE_DEGREES;
use crate::analysis::perception::Dog;
use crate::analysis::study::{
    TJunctionFix, crease_study, highlight_study, mach_band_study, t_junction_study,
};
use crate::error::Error;
use crate::framebuffer::Framebuffer;
use crate::picture::Panel;
use crate::render::{Prepared, RenderOptions, prepare, render};
use crate::scene::Scene;
use crate::shading::ShadingModel;

fn draw(p: &Prepared, model: ShadingModel) -> Result<Framebuffer, Error> {
    Ok(render(p, &RenderOptions::new(model))?.framebuffer)
}

fn panel(fb: &Framebuffer, title: &str, caption: &str) -> Panel {
    Panel {
        canvas: fb.to_canvas(),
        title: title.to_string(),
        caption: caption.to_string(),
    }
}

fn mach_band_section(book: &mut Handbook) -> Result<String, Error> {
    let prepared = prepare(&Scene::default_scene())?;
    let dog = Dog::STANDARD;
    let mut rows = Vec::new();
    let mut panels = Vec::new();
    for study in mach_band_study(&prepared, &ShadingModel::ALL, &dog)? {
        let s = &study.report.rows;
        rows.push(vec![
            study.model.title().to_string(),
            s.measured.to_string(),
            s.c0.to_string(),
            s.c1.to_string(),
            sci(s.max_jump),
            sci(s.max_kink),
            s.visible_bands.to_string(),
        ]);
        if study.model != ShadingModel::Phong {
            book.pictures.push(Picture::plot(
                format!("img/mach-bands-{}.png", study.model.name()),
                study.plot(&dog).render(),
            ));
            panels.push(panel(
                &study.framebuffer,
                study.model.title(),
                &format!("profile plotted: scanline y = {}", study.scanline),
            ));
        }
    }
    book.pictures
        .push(Picture::row("img/mach-bands-renders.png", &panels));
    let mut text = format!(
        "## Mach bands\n\n\
        `shadelab analyze --mach-bands` on the default scene. Along every scanline, each crossing of\n\
        a polygon edge (from the rasterizer's edge map) is classified: a **C0 break** is a jump in\n\
        value (flat shading), a **C1 break** a kink, a jump in slope (Gouraud). A centre–surround\n\
        filter (difference of Gaussians, σ_c = {} px, σ_s = {} px) over the luminance predicts the\n\
        bands a viewer sees that are not in the luminance; a band counts as visible at a Weber\n\
        contrast of {WEBER_FRACTION} or more. The model and its parameters are in\n\
        [analyses.md](analyses.md).\n\n\
        ![The default scene, flat and Gouraud](img/mach-bands-renders.png)\n\n",
        dog.centre_sigma, dog.surround_sigma
    );
    text += &table(
        &[
            "model",
            "crossings measured",
            "C0",
            "C1",
            "max |jump|",
            "max |kink|",
            "visible bands",
        ],
        &rows,
    );
    text += "\nFlat shading breaks in value at nearly every edge; Gouraud never does (its largest jump is\n\
        0), but it kinks at the edges, and the kinks are predicted as bands too: \"humans are very\n\
        sensitive to the sudden change of the brightness\".\n\n\
        ![Flat: luminance, perceived profile, polygon edges](img/mach-bands-flat.png)\n\n\
        ![Gouraud: luminance, perceived profile, polygon edges](img/mach-bands-gouraud.png)\n";
    Ok(text)
}

fn highlight_section(book: &mut Handbook, sources: &Sources) -> Result<String, Error> {
    let scene = Scene::load(&sources.scenes.join("highlight-plane.toml"))?;
    let prepared = prepare(&scene)?;
    let study = highlight_study(&prepared)?;
    let (report, source) = (&study.report, study.reference_source);
    let panels = [
        panel(
            &draw(&prepared, ShadingModel::Gouraud)?,
            "Gouraud",
            "two triangles: the highlight is lost",
        ),
        panel(
            &draw(&prepared, ShadingModel::Phong)?,
            "Phong",
            "the same triangles: found",
        ),
    ];
    book.pictures
        .push(Picture::row("img/highlight-miss.png", &panels));
    let rows: Vec<Vec<String>> = report
        .polygons
        .iter()
        .map(|p| {
            vec![
                p.polygon.to_string(),
                format!("{:.3}", p.gouraud_peak),
                format!("{:.3}", p.phong_peak),
                format!("{:.3}", p.reference_peak),
                if p.miss { "yes" } else { "no" }.into(),
                if p.phong_found { "yes" } else { "no" }.into(),
            ]
        })
        .collect();
    let mut text = format!(
        "\n## The highlight Gouraud misses\n\n\
        `shadelab analyze exercises/scenes/highlight-plane.toml --highlights`: a plane of two large\n\
        triangles with a point light whose mirror point falls in the middle of one of them. Peaks are\n\
        the specular-only luminance; the reference is {source}.\n\n\
        ![Gouraud misses the highlight, Phong finds it](img/highlight-miss.png)\n\n"
    );
    text += &table(
        &[
            "polygon",
            "Gouraud peak",
            "Phong peak",
            "reference peak",
            "Gouraud misses",
            "Phong finds",
        ],
        &rows,
    );
    // Oversize: a coarse sphere.
    let mut rows = Vec::new();
    let mut panels = Vec::new();
    for slices in [12, 16, 32, 64] {
        let study = highlight_study(&prepare(&lit_sphere(slices, 128, [0.3, 0.5, 1.0], 0.8)?)?)?;
        let o = &study.report.objects[0];
        rows.push(vec![
            format!("{} × {slices}", slices / 2),
            o.gouraud_area.to_string(),
            o.phong_area.to_string(),
            o.reference_area.to_string(),
            if o.oversize() { "yes" } else { "no" }.into(),
        ]);
        panels.push(panel(
            &study.gouraud,
            &format!("{} × {slices} sphere", slices / 2),
            "Gouraud, specular only",
        ));
    }
    book.pictures
        .push(Picture::row("img/highlight-oversize.png", &panels));
    text += "\n## The highlight Gouraud makes too big\n\n\
        \"Gouraud shading linearly interpolates – makes highlight too big\": the specular highlight's\n\
        area (pixels at or above half its peak) on a sphere, in Gouraud, Phong and the reference: the\n\
        excess shrinks as the tessellation grows.\n\n\
        ![Gouraud's specular highlight at 12, 16, 32 and 64 slices](img/highlight-oversize.png)\n\n";
    text += &table(
        &[
            "sphere",
            "Gouraud area",
            "Phong area",
            "reference area",
            "oversize",
        ],
        &rows,
    );
    Ok(text)
}

fn t_vertex_section(book: &mut Handbook, sources: &Sources) -> Result<String, Error> {
    let prepared = prepare(&Scene::load(&sources.scenes.join("t-junction.toml"))?)?;
    let study = t_junction_study(&prepared, &TJunctionFix::BOTH)?;
    let rows: Vec<Vec<String>> = study
        .junctions
        .iter()
        .map(|j| {
            let seams = std::iter::once(&j.before)
                .chain(&j.after)
                .map(|s| sci(s.max_jump));
            [
                format!("{}–{}", j.junction.edge.0, j.junction.edge.1),
                j.junction.vertex.to_string(),
            ]
            .into_iter()
            .chain(seams)
            .collect()
        })
        .collect();
    let worst = |k: usize| {
        let seams = study
            .junctions
            .iter()
            .map(|j| if k == 0 { j.before } else { j.after[k - 1] });
        sci(seams.map(|s| s.max_jump).fold(0.0, f64::max))
    };
    let mut panels = vec![panel(
        &study.before,
        "Before",
        &format!("Gouraud, seam {}", worst(0)),
    )];
    for (k, (f, title)) in study.fixed.iter().zip(["Subdivided", "Ghost vertex"]).enumerate() {
        panels.push(panel(
            &f.framebuffer,
            title,
            &format!("Gouraud, seam {}", worst(k + 1)),
        ));
    }
    book.pictures.push(Picture::row("img/t-vertex.png", &panels));
    let mut text = format!(
        "\n## A T-vertex seam and its two fixes\n\n\
        `shadelab analyze exercises/scenes/t-junction.toml --t-junctions`: vertex C lies on the edge\n\
        A–B of the polygon on the left but is not one of its vertices, so \"shading information\n\
        calculated to the right of C will be different from that to the left\". The seam is the\n\
        largest colour jump across A–B in a Gouraud render. Fix 1 subdivides the polygon so that all\n\
        polygons share all their vertices; fix 2 inserts a **ghost vertex** at C, carrying C's values.\n\
        {} junction(s) found.\n\n\
        ![The seam, and the two fixes](img/t-vertex.png)\n\n",
        study.junctions.len()
    );
    text += &table(
        &[
            "edge A–B",
            "vertex C",
            "seam before",
            "after subdividing",
            "after ghost vertex",
        ],
        &rows,
    );
    Ok(text)
}

fn normals_section(book: &mut Handbook, sources: &Sources) -> Result<String, Error> {
    let prepared = prepare(&Scene::load(&sources.scenes.join("corrugated.toml"))?)?;
    let study = crease_study(&prepared)?;
    let r = &study.objects[0];
    let panels = [
        panel(&study.averaged_render, "Averaged normals", "Gouraud"),
        panel(&study.creased_render, "Crease angle 30°", "Gouraud"),
        panel(&draw(&prepared, ShadingModel::Flat)?, "Flat", "the facets"),
    ];
    book.pictures.push(Picture::row("img/normals.png", &panels));
    let rows = vec![
        vec![
            "averaged (the lecture's)".to_string(),
            r.vertices.to_string(),
            r.unrepresentative.len().to_string(),
            sci(r.shading_error),
        ],
        vec![
            format!("crease angle {}°", r.crease_degrees),
            r.fixed_vertices.to_string(),
            r.fixed_unrepresentative.to_string(),
            sci(r.fixed_shading_error),
        ],
    ];
    let mut text = format!(
        "\n## Unrepresentative averaged normals\n\n\
        `shadelab analyze exercises/scenes/corrugated.toml --normals`: on a corrugated strip the\n\
        averaged vertex normals are all parallel, so Gouraud shades the zig-zag as if it were flat.\n\
        A vertex is unrepresentative when its normal is more than {UNREPRESENTATIVE_DEGREES}° from every\n\
        adjacent face's normal; a crease-angle threshold (split a vertex where its faces meet at more\n\
        than the angle) \"defeats averaging\".\n\n\
        ![Averaged normals, the crease fix, flat shading](img/normals.png)\n\n"
    );
    text += &table(
        &["normals", "vertices", "unrepresentative", "corner shading error"],
        &rows,
    );
    Ok(text)
}

pub fn add(book: &mut Handbook, sources: &Sources) -> Result<(), Error> {
    let mut text = String::from(
        "# Shading artefacts, shown and measured\n\n\
         Generated by `shadelab docs` with the analyses of `shadelab analyze` (`src/analysis/`); the\n\
         method, the thresholds and the property tests behind each are in [analyses.md](analyses.md).\n\n",
    );
    text += &mach_band_section(book)?;
    text += &highlight_section(book, sources)?;
    text += &t_vertex_section(book, sources)?;
    text += &normals_section(book, sources)?;
    book.pages.push(Page {
        path: "artifacts.md".into(),
        text,
    });
    Ok(())
}
