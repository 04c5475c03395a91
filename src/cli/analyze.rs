//! `shadelab analyze`: the lecture's artefacts measured on a scene or a mesh: Mach bands
//! (`--mach-bands`), Gouraud's highlight misses (`--highlights`), T-vertex seams and their
//! fixes (`--t-junctions`), unrepresentative averaged normals (`--normals`). This module
//! renders what the analyses need and prints their tables; plots go under `out/analysis/`.

use super::Outcome;
use super::render::{ModelArg, load_scene};
use clap::{Args, ValueEnum};
use shadelab::Error;
use shadelab::analysis::highlights::{
    HighlightReport, ObjectIds, highlights, reference_image, specular_only,
};
use shadelab::analysis::mach_bands::{
    Adjacency, Dog, MachBandReport, WEBER_FRACTION, busiest_row, mach_bands, profile_plot,
};
use shadelab::analysis::normals::{UNREPRESENTATIVE_DEGREES, crease_fix};
use shadelab::analysis::t_junctions::{SEAM_TOLERANCE, seam, with_fixed_meshes};
use shadelab::framebuffer::Framebuffer;
use shadelab::mesh::{Mesh, NormalWeighting, T_JUNCTION_TOLERANCE, TJunction, write_obj};
use shadelab::projection::{Projector, Viewport};
use shadelab::render::{Prepared, RenderOptions, prepare, render};
use shadelab::shading::ShadingModel;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FixArg {
    /// Solution 1: subdivide so that polygons share all their vertices.
    Subdivide,
    /// Solution 2: a ghost vertex sharing C's values in the neighbouring polygon.
    Ghost,
}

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
    let (prepared, meshes) = load(args.input.as_deref())?;
    if let Some(output) = &args.output {
        check_fixed_output(output, args.input.as_deref(), &meshes, &prepared)?;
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

/// The prepared input, and the OBJ files it read.
fn load(input: Option<&Path>) -> Result<(Prepared, Vec<PathBuf>), Error> {
    let is_obj = input.is_some_and(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("obj")));
    let scene = if is_obj {
        load_scene(None, input)?
    } else {
        load_scene(input, None)?
    };
    let prepared = prepare(&scene)?;
    for warning in &prepared.warnings {
        eprintln!("shadelab: warning: {warning}");
    }
    let meshes = scene
        .objects
        .iter()
        .filter_map(|o| match &o.shape {
            shadelab::scene::Shape::Obj(path) => Some(path.clone()),
            _ => None,
        })
        .collect();
    Ok((prepared, meshes))
}

fn model_of(arg: ModelArg) -> ShadingModel {
    match arg {
        ModelArg::Flat => ShadingModel::Flat,
        ModelArg::Gouraud => ShadingModel::Gouraud,
        ModelArg::Phong => ShadingModel::Phong,
    }
}

fn draw(prepared: &Prepared, model: ShadingModel) -> Result<Framebuffer, Error> {
    Ok(render(prepared, &RenderOptions::new(model))?.framebuffer)
}

fn out_path(args: &AnalyzeArgs, name: &str) -> Result<PathBuf, Error> {
    std::fs::create_dir_all(&args.out_dir).map_err(|e| Error::Io {
        path: args.out_dir.display().to_string(),
        message: format!("cannot create the folder: {e}"),
    })?;
    Ok(args.out_dir.join(name))
}

// ---- Mach bands -------------------------------------------------------------------------

fn run_mach_bands(prepared: &Prepared, args: &AnalyzeArgs) -> Result<(), Error> {
    let models = match args.model {
        Some(m) => vec![model_of(m)],
        None => ShadingModel::ALL.to_vec(),
    };
    let adjacency = Adjacency::of_prepared(prepared);
    let dog = Dog::STANDARD;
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
    let mut reports = Vec::new();
    for &model in &models {
        let fb = draw(prepared, model)?;
        let report = mach_bands(&fb, &adjacency, &dog);
        for (axis, s) in [("rows", &report.rows), ("columns", &report.columns)] {
            println!(
                "{:<8} {:<7} {:>8} {:>6} {:>6} {:>6} {:>6} {:>6} {:>10.3e} {:>10.3e} {:>9.4} {:>10.3e} {:>10.3e} {:>7}",
                model.name(),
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
        reports.push((model, fb, report));
    }
    for (model, fb, report) in &reports {
        print_row_and_plot(*model, fb, report, &dog, args)?;
    }
    Ok(())
}

fn print_row_and_plot(
    model: ShadingModel,
    fb: &Framebuffer,
    report: &MachBandReport,
    dog: &Dog,
    args: &AnalyzeArgs,
) -> Result<(), Error> {
    let y = busiest_row(report).unwrap_or(fb.height() / 2);
    println!("\n{} — scanline y = {y}:", model.title());
    println!(
        "{:>6} {:>9} {:>8} {:>11} {:>11} {:>7} {:>16}",
        "x", "polygons", "L", "jump", "kink", "kind", "predicted band"
    );
    for b in report
        .breaks
        .iter()
        .filter(|b| b.axis == shadelab::analysis::mach_bands::Axis::Row && b.line == y)
    {
        let band = match b.band {
            Some(band) if band.is_visible() => {
                format!(
                    "{} {:+.3} @{}",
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
            format!("{:?}", b.kind),
            band
        );
    }
    let plot = profile_plot(
        fb,
        y,
        dog,
        &format!("{} shading, scanline y = {y}", model.title()),
    );
    let path = out_path(args, &format!("mach-bands-{}.png", model.name()))?;
    plot.write_png(&path)?;
    println!("wrote {}", path.display());
    Ok(())
}

// ---- Highlights -------------------------------------------------------------------------

fn run_highlights(prepared: &Prepared) -> Result<(), Error> {
    let specular = specular_only(prepared)?;
    let gouraud = draw(&specular, ShadingModel::Gouraud)?;
    let phong = draw(&specular, ShadingModel::Phong)?;
    let (reference, source) = reference_image(&specular)?;
    let report = highlights(&gouraud, &phong, &reference, &ObjectIds::of_prepared(&specular))?;
    println!(
        "\nHighlights — {} (specular only: k_a = k_d = 0); reference: {source}",
        prepared.name
    );
    print_highlights(&report);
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

struct Junction {
    object: usize,
    junction: TJunction,
}

fn run_t_junctions(prepared: &Prepared, args: &AnalyzeArgs) -> Result<Outcome, Error> {
    let found: Vec<Junction> = prepared
        .objects
        .iter()
        .enumerate()
        .flat_map(|(object, o)| {
            o.mesh
                .t_junctions(T_JUNCTION_TOLERANCE)
                .into_iter()
                .map(move |junction| Junction { object, junction })
        })
        .collect();
    println!(
        "\nT-junctions — {}: {} found (a vertex inside another polygon's edge, within {:e} of its length)",
        prepared.name,
        found.len(),
        T_JUNCTION_TOLERANCE
    );
    if found.is_empty() {
        if let Some(path) = &args.output {
            write_fixed(prepared, path)?; // nothing to fix: the mesh as it is
        }
        return Ok(Outcome::Success);
    }
    let fixes: Vec<(&str, Prepared)> = [FixArg::Subdivide, FixArg::Ghost]
        .into_iter()
        .filter(|f| args.fix.is_none_or(|a| a == *f))
        .map(|f| Ok((fix_name(f), with_fixed_meshes(prepared, fix_fn(f))?)))
        .collect::<Result<_, Error>>()?;
    let projector = Projector::new(&prepared.camera, Viewport::new(prepared.width, prepared.height)?);
    let before = draw(prepared, ShadingModel::Gouraud)?;
    let after: Vec<Framebuffer> = fixes
        .iter()
        .map(|(_, p)| draw(p, ShadingModel::Gouraud))
        .collect::<Result<_, _>>()?;
    let mut header = format!(
        "{:<7} {:>8} {:>13} {:>8} {:>6} {:>12}",
        "object", "polygon", "edge A–B", "vertex C", "t", "seam before"
    );
    println!(
        "(indices 0-based, into the prepared mesh; seam = largest colour jump across A–B in a Gouraud render)"
    );
    for (name, _) in &fixes {
        header += &format!(" {:>18}", format!("after {name}"));
    }
    println!("{header}");
    let mut outcome = Outcome::Success;
    for j in &found {
        let mesh = &prepared.objects[j.object].mesh;
        let (a, b) = (mesh.position(j.junction.edge.0), mesh.position(j.junction.edge.1));
        let c = [mesh.position(j.junction.vertex)];
        let seam_in = |fb: &Framebuffer| seam(fb, &projector, a, b, &c);
        let s = seam_in(&before);
        let mut line = format!(
            "{:<7} {:>8} {:>13} {:>8} {:>6.3} {:>12.4e}",
            j.object,
            j.junction.polygon,
            format!("{}–{}", j.junction.edge.0, j.junction.edge.1),
            j.junction.vertex,
            j.junction.t,
            s.max_jump
        );
        for fb in &after {
            let fixed = seam_in(fb);
            if fixed.max_jump > SEAM_TOLERANCE {
                outcome = Outcome::Wrong;
            }
            line += &format!(" {:>18.4e}", fixed.max_jump);
        }
        println!("{line} ({} rows sampled)", s.samples);
    }
    if let (Some(path), Some((_, fixed))) = (&args.output, fixes.first()) {
        write_fixed(fixed, path)?;
    }
    Ok(outcome)
}

fn fix_name(f: FixArg) -> &'static str {
    match f {
        FixArg::Subdivide => "subdivide",
        FixArg::Ghost => "ghost vertex",
    }
}

fn fix_fn(f: FixArg) -> fn(&Mesh, &[TJunction]) -> Result<Mesh, Error> {
    match f {
        FixArg::Subdivide => Mesh::subdivided,
        FixArg::Ghost => Mesh::ghost_vertex_fixed,
    }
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
    let viewer = shadelab::render::viewer::<f64>(prepared);
    println!(
        "\nAveraged normals — {}: vertices whose normal is > {UNREPRESENTATIVE_DEGREES}° from every adjacent face",
        prepared.name
    );
    println!(
        "{:<7} {:>9} {:>15} {:>11} {:>12} | {:>9} {:>15} {:>12}",
        "object",
        "vertices",
        "unrepresentat.",
        "worst (°)",
        "corner err",
        "creased",
        "unrepresentat.",
        "corner err"
    );
    let mut fixed = prepared.clone();
    for (i, o) in prepared.objects.iter().enumerate() {
        let r = crease_fix(
            &o.mesh,
            NormalWeighting::Uniform,
            &prepared.lighting,
            &o.material,
            &viewer,
        )?;
        let worst = r.worst_degrees();
        println!(
            "{:<7} {:>9} {:>15} {:>11.2} {:>12.4e} | {:>9} {:>15} {:>12.4e}",
            i,
            r.vertices,
            r.unrepresentative.len(),
            worst,
            r.shading_error,
            r.fixed_vertices,
            r.fixed_unrepresentative,
            r.fixed_shading_error
        );
        let options = shadelab::mesh::VertexNormalOptions {
            weighting: NormalWeighting::Uniform,
            crease_angle_degrees: Some(r.crease_degrees),
        };
        fixed.objects[i].mesh = o.mesh.without_normals().with_vertex_normals(options)?;
    }
    println!(
        "corner err: largest |Gouraud vertex colour − colour with the face's own normal| at a polygon corner (luminance)"
    );
    for (name, p) in [
        ("normals-averaged.png", prepared),
        ("normals-creased.png", &fixed),
    ] {
        let path = out_path(args, name)?;
        draw(p, ShadingModel::Gouraud)?.write_png(&path, false)?;
        println!("wrote {} (Gouraud)", path.display());
    }
    Ok(())
}
