//! `shadelab analyze`: the lecture's artefacts measured on a scene or a mesh: Mach bands
//! (`--mach-bands`), Gouraud's highlight misses (`--highlights`), T-vertex seams and their
//! fixes (`--t-junctions`), unrepresentative averaged normals (`--normals`). The studies
//! (`shadelab::analysis::study`) render and measure; this module prints their tables and
//! writes their plots and images under `--out-dir`.

use super::Outcome;
use super::args::{FixArg, ModelArg};
use super::files::{in_folder, load_scene_or_mesh, prepare_with_warnings};
use clap::Args;
use shadelab::Error;
use shadelab::analysis::highlights::HighlightReport;
use shadelab::analysis::mach_bands::{Axis, WEBER_FRACTION};
use shadelab::analysis::normals::UNREPRESENTATIVE_DEGREES;
use shadelab::analysis::perception::Dog;
use shadelab::analysis::study::{
    MachBandStudy, TJunctionFix, crease_study, highlight_study, mach_band_study, t_junction_study,
};
use shadelab::mesh::{T_JUNCTION_TOLERANCE, write_obj};
use shadelab::render::Prepared;
use shadelab::shading::ShadingModel;
use std::path::{Path, PathBuf};

#[derive(Args, Clone, Debug)]
pub struct AnalyzeArgs {
    /// A scene (TOML) or a mesh (OBJ, shown in the default set-up); the default scene when omitted.
    pub input: Option<PathBuf>,
    /// Mach bands: C0/C1 breaks at polygon edges and the predicted perceived profile.
    #[arg(long)]
    pub mach_bands: bool,
    /// Only this shading model for --mach-bands (all three when omitted).
    #[arg(long, value_enum, requires = "mach_bands")]
    pub model: Option<ModelArg>,
    /// Highlights: peak and area in Gouraud, Phong and the reference; misses and oversize.
    #[arg(long)]
    pub highlights: bool,
    /// T-junctions: each one, and the Gouraud seam across its edge before and after the fixes.
    #[arg(long)]
    pub t_junctions: bool,
    /// Apply only this fix (both are measured when omitted).
    #[arg(long, value_enum, requires = "t_junctions")]
    pub fix: Option<FixArg>,
    /// Write the fixed mesh (with --fix) as OBJ.
    #[arg(short, long, requires = "fix")]
    pub output: Option<PathBuf>,
    /// Unrepresentative averaged normals, and the crease-angle fix.
    #[arg(long)]
    pub normals: bool,
    /// Folder for the plots and images.
    #[arg(long, default_value = "out/analysis")]
    pub out_dir: PathBuf,
}

pub fn run(args: &AnalyzeArgs) -> Result<Outcome, Error> {
    let all = !(args.mach_bands || args.highlights || args.t_junctions || args.normals);
    let scene = load_scene_or_mesh(args.input.as_deref())?;
    let prepared = prepare_with_warnings(&scene)?;
    if let Some(output) = &args.output {
        check_fixed_output(output, args.input.as_deref(), &obj_files(&scene), &prepared)?;
    }
    let mut outcome = Outcome::Success;
    if args.mach_bands || all {
        run_mach_bands(&prepared, args)?;
    }
    if args.highlights || all {
        run_highlights(&prepared)?;
    }
    if (args.t_junctions || all) && matches!(run_t_junctions(&prepared, args)?, Outcome::Wrong) {
        outcome = Outcome::Wrong;
    }
    if args.normals || all {
        run_normals(&prepared, args)?;
    }
    Ok(outcome)
}

/// The OBJ files a scene reads.
fn obj_files(scene: &shadelab::scene::Scene) -> Vec<PathBuf> {
    scene
        .objects
        .iter()
        .filter_map(|o| match &o.shape {
            shadelab::scene::Shape::Obj(path) => Some(path.clone()),
            _ => None,
        })
        .collect()
}

// ---- Mach bands -------------------------------------------------------------------------

fn run_mach_bands(prepared: &Prepared, args: &AnalyzeArgs) -> Result<(), Error> {
    let models = match args.model {
        Some(m) => vec![ShadingModel::from(m)],
        None => ShadingModel::ALL.to_vec(),
    };
    let dog = Dog::STANDARD;
    let studies = mach_band_study(prepared, &models, &dog)?;
    println!(
        "Mach bands — {} ({}×{}): shared polygon edges crossed by every row and column",
        prepared.name, prepared.width, prepared.height
    );
    println!(
        "perceptual model: DoG σ_c = {} px, σ_s = {} px, gain {}; visible at Weber contrast ≥ {}",
        dog.centre_sigma, dog.surround_sigma, dog.gain, WEBER_FRACTION
    );
    println!(
        "{:<8} {:<7} {:>8} {:>6} {:>6} {:>6} {:>6} {:>6} {:>10} {:>10} {:>9} {:>10} {:>10} {:>7}",
        "model",
        "along",
        "measured",
        "C0",
        "C1",
        "smooth",
        "other",
        "narrow",
        "max|jump|",
        "med|jump|",
        "med C0 c",
        "max|kink|",
        "med|kink|",
        "visible"
    );
    for study in &studies {
        let report = &study.report;
        for (axis, s) in [("rows", &report.rows), ("columns", &report.columns)] {
            println!(
                "{:<8} {:<7} {:>8} {:>6} {:>6} {:>6} {:>6} {:>6} {:>10.3e} {:>10.3e} {:>9.4} {:>10.3e} {:>10.3e} {:>7}",
                study.model.name(),
                axis,
                s.measured,
                s.c0,
                s.c1,
                s.smooth,
                s.other_crossings,
                s.unmeasured,
                s.max_jump,
                s.median_jump,
                s.median_c0_contrast,
                s.max_kink,
                s.median_kink,
                s.visible_bands
            );
        }
    }
    for study in &studies {
        print_row_and_plot(study, &dog, args)?;
    }
    Ok(())
}

fn print_row_and_plot(study: &MachBandStudy, dog: &Dog, args: &AnalyzeArgs) -> Result<(), Error> {
    let y = study.scanline;
    println!("\n{} — scanline y = {y}:", study.model.title());
    println!(
        "{:>6} {:>9} {:>8} {:>11} {:>11} {:>7} {:>16}",
        "x", "polygons", "L", "jump", "kink", "kind", "predicted band"
    );
    for b in study
        .report
        .breaks
        .iter()
        .filter(|b| b.axis == Axis::Row && b.line == y)
    {
        let band = match b.band {
            Some(band) if band.is_visible() => {
                format!(
                    "{} {:+.3} at {}",
                    if band.is_light() { "light" } else { "dark" },
                    band.contrast,
                    band.position
                )
            }
            Some(band) => format!("none ({:+.4})", band.contrast),
            None => "-".into(),
        };
        println!(
            "{:>6} {:>9} {:>8.4} {:>11.3e} {:>11.3e} {:>7} {:>16}",
            b.position,
            format!("{}|{}", b.before, b.after),
            b.value,
            b.jump,
            b.kink,
            b.kind.name(),
            band
        );
    }
    let path = in_folder(&args.out_dir, &format!("mach-bands-{}.png", study.model.name()))?;
    study.plot(dog).write_png(&path)?;
    println!("wrote {}", path.display());
    Ok(())
}

// ---- Highlights -------------------------------------------------------------------------

fn run_highlights(prepared: &Prepared) -> Result<(), Error> {
    let study = highlight_study(prepared)?;
    println!(
        "\nHighlights — {} (specular only: k_a = k_d = 0); reference: {}",
        prepared.name, study.reference_source
    );
    print_highlights(&study.report);
    Ok(())
}

fn print_highlights(report: &HighlightReport) {
    println!(
        "{:<7} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9}",
        "object", "Gouraud", "Phong", "reference", "area G", "area P", "area ref", "oversize"
    );
    for o in &report.objects {
        println!(
            "{:<7} {:>10.4} {:>10.4} {:>10.4} {:>9} {:>9} {:>9} {:>9}",
            o.object,
            o.gouraud_peak,
            o.phong_peak,
            o.reference_peak,
            o.gouraud_area,
            o.phong_area,
            o.reference_area,
            yes(o.oversize())
        );
    }
    println!("\nper polygon with a highlight (peak specular; area = pixels ≥ half the object's peak):");
    println!(
        "{:>8} {:>6} {:>7} {:>9} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7} {:>6} {:>6} {:>8}",
        "polygon",
        "object",
        "pixels",
        "Gouraud",
        "Phong",
        "ref",
        "area G",
        "area P",
        "area R",
        "inside",
        "miss",
        "found",
        "oversize"
    );
    let mut rows: Vec<_> = report.polygons.iter().collect();
    rows.sort_by(|a, b| {
        b.reference_peak
            .total_cmp(&a.reference_peak)
            .then(a.polygon.cmp(&b.polygon))
    });
    for p in rows.iter().take(MAX_LISTED) {
        println!(
            "{:>8} {:>6} {:>7} {:>9.4} {:>9.4} {:>9.4} {:>7} {:>7} {:>7} {:>7} {:>6} {:>6} {:>8}",
            p.polygon,
            p.object,
            p.pixels,
            p.gouraud_peak,
            p.phong_peak,
            p.reference_peak,
            p.gouraud_area,
            p.phong_area,
            p.reference_area,
            yes(p.reference_inside),
            yes(p.miss),
            yes(p.phong_found),
            yes(p.oversize)
        );
    }
    if rows.len() > MAX_LISTED {
        println!("... {} more", rows.len() - MAX_LISTED);
    }
    let misses: Vec<String> = report.misses().map(|p| p.polygon.to_string()).collect();
    let oversize = report.polygons.iter().filter(|p| p.oversize).count();
    println!(
        "Gouraud misses: {} ({}); oversize polygons: {oversize}",
        misses.len(),
        if misses.is_empty() {
            "none".into()
        } else {
            format!("polygon {}", misses.join(", "))
        }
    );
}

const MAX_LISTED: usize = 20;

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

// ---- T-junctions ------------------------------------------------------------------------

fn run_t_junctions(prepared: &Prepared, args: &AnalyzeArgs) -> Result<Outcome, Error> {
    let fixes: Vec<TJunctionFix> = match args.fix {
        Some(fix) => vec![fix.into()],
        None => TJunctionFix::BOTH.to_vec(),
    };
    let study = t_junction_study(prepared, &fixes)?;
    println!(
        "\nT-junctions — {}: {} found (a vertex inside another polygon's edge, within {:e} of its length)",
        prepared.name,
        study.junctions.len(),
        T_JUNCTION_TOLERANCE
    );
    if !study.junctions.is_empty() {
        println!(
            "(indices 0-based, into the prepared mesh; seam = largest colour jump across A–B in a Gouraud render)"
        );
        let mut header = format!(
            "{:<7} {:>8} {:>13} {:>8} {:>6} {:>12}",
            "object", "polygon", "edge A–B", "vertex C", "t", "seam before"
        );
        for f in &study.fixed {
            header += &format!(" {:>18}", format!("after {}", f.fix.name()));
        }
        println!("{header}");
        for j in &study.junctions {
            let mut line = format!(
                "{:<7} {:>8} {:>13} {:>8} {:>6.3} {:>12.4e}",
                j.object,
                j.junction.polygon,
                format!("{}–{}", j.junction.edge.0, j.junction.edge.1),
                j.junction.vertex,
                j.junction.t,
                j.before.max_jump
            );
            for seam in &j.after {
                line += &format!(" {:>18.4e}", seam.max_jump);
            }
            println!("{line} ({} rows sampled)", j.before.samples);
        }
    }
    if let (Some(path), Some(fixed)) = (&args.output, study.fixed.first()) {
        // With no junction, the mesh as it is.
        write_fixed(&fixed.prepared, path)?;
    }
    Ok(if study.fixes_close_every_seam() {
        Outcome::Success
    } else {
        Outcome::Wrong
    })
}

/// Refuses, before any work, an `--output` that is not an `.obj` name, that is the input
/// itself, or that is an OBJ file the input scene reads; and an input of several objects.
fn check_fixed_output(
    output: &Path,
    input: Option<&Path>,
    meshes: &[PathBuf],
    prepared: &Prepared,
) -> Result<(), Error> {
    shadelab::output::check_extension(output, "obj", "--output")?;
    let mut inputs: Vec<&Path> = input.into_iter().collect();
    inputs.extend(meshes.iter().map(|p| p.as_path()));
    shadelab::output::refuse_overwriting(output, &inputs, "--output")?;
    if prepared.objects.len() != 1 {
        return Err(Error::input(
            "--output",
            "writing the fixed mesh needs an input with exactly one object",
        ));
    }
    Ok(())
}

fn write_fixed(fixed: &Prepared, path: &Path) -> Result<(), Error> {
    let object = &fixed.objects[0]; // one object, checked by check_fixed_output
    write_obj(&object.mesh, path)?;
    println!("wrote {} (world space, with its vertex normals)", path.display());
    Ok(())
}

// ---- Normals ----------------------------------------------------------------------------

fn run_normals(prepared: &Prepared, args: &AnalyzeArgs) -> Result<(), Error> {
    let study = crease_study(prepared)?;
    println!(
        "\nAveraged normals — {}: vertices whose normal is > {UNREPRESENTATIVE_DEGREES}° from every adjacent face",
        prepared.name
    );
    println!(
        "{:<6} | {:>8} {:>16} {:>9} {:>12} | {:>8} {:>16} {:>12}",
        "", "averaged", "", "", "", "creased", "", ""
    );
    println!(
        "{:<6} | {:>8} {:>16} {:>9} {:>12} | {:>8} {:>16} {:>12}",
        "object",
        "vertices",
        "unrepresentative",
        "worst (°)",
        "corner error",
        "vertices",
        "unrepresentative",
        "corner error"
    );
    for (i, r) in study.objects.iter().enumerate() {
        println!(
            "{:<6} | {:>8} {:>16} {:>9.2} {:>12.4e} | {:>8} {:>16} {:>12.4e}",
            i,
            r.vertices,
            r.unrepresentative.len(),
            r.worst_degrees(),
            r.shading_error,
            r.fixed_vertices,
            r.fixed_unrepresentative,
            r.fixed_shading_error
        );
    }
    println!(
        "creased: normals recomputed with a {}° crease angle; corner error: largest |Gouraud vertex colour − colour with the face's own normal| at a polygon corner (luminance)",
        study.objects.first().map_or(0.0, |r| r.crease_degrees)
    );
    for (name, fb) in [
        ("normals-averaged.png", &study.averaged_render),
        ("normals-creased.png", &study.creased_render),
    ] {
        let path = in_folder(&args.out_dir, name)?;
        fb.write_png(&path, false)?;
        println!("wrote {} (Gouraud)", path.display());
    }
    Ok(())
}
