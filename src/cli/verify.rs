//! `shadelab verify IMAGE (SCENE | --mesh FILE | --sphere SxS | --peer-json FILE)`: another
//! renderer's image against the reference, the diagnosis of what it did differently, the
//! figure and report (`-o DIR`); `--batch DIR` for a class's images against one scene.
//!
//! Exit 0 when the image matches the reference under the claimed conventions (`--conventions`,
//! the lecture's by default) within the tolerance, 1 when it does not, 2 for bad input
//! (an unreadable PNG, a size other than the scene's, an unknown model or convention).

use super::Outcome;
use super::args::ModelArg;
use super::scene::SceneArgs;
use clap::Args;
use shadelab::Error;
use shadelab::output::write_file;
use shadelab::shading::ShadingModel;
use shadelab::verify::{Subject, Verdict, batch, figure, load_png, verify};
use std::path::{Path, PathBuf};

#[derive(Args, Clone, Debug)]
pub struct VerifyArgs {
    /// The image to check (PNG); with --batch, omit it.
    #[arg(required_unless_present = "batch")]
    pub image: Option<PathBuf>,
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The shading model the image claims (phong unless a peer's JSON names its mode).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// One JSON object instead of the report.
    #[arg(long)]
    pub json: bool,
    /// Folder for the figure (figure.png: image | reference | error | FLIP) and report.json.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Every *.png in this folder against the same scene: one row each, and the variants diagnosed.
    #[arg(long)]
    pub batch: Option<PathBuf>,
}

pub fn run(args: &VerifyArgs) -> Result<Outcome, Error> {
    let mut scene_args = args.scene.clone();
    // `verify --batch DIR scene.toml`: the one positional is the scene.
    if args.batch.is_some() && scene_args.scene.is_none() {
        scene_args.scene = args.image.clone();
    }
    let resolved = scene_args.resolve(false)?;
    let subject = Subject {
        model: args
            .model
            .map(ShadingModel::from)
            .or(resolved.model)
            .unwrap_or(ShadingModel::Phong),
        claimed: resolved.conventions,
        declared: resolved.declared,
        scene: resolved.scene,
    };
    if let Some(dir) = &args.batch {
        return run_batch(args, dir, &subject);
    }
    let path = args.image.as_deref().expect("required without --batch");
    let image = load_png(path)?;
    let v = verify(&image, &subject, &path.display().to_string())?;
    if args.json {
        println!("{}", v.json());
    } else {
        print!("{}", v.text());
    }
    if let Some(dir) = &args.output {
        write_file(&dir.join("report.json"), v.json().as_bytes())?;
        if let Some(f) = figure(&v) {
            f.write_png(&dir.join("figure.png"))?;
        }
        if !args.json {
            println!(
                "wrote {} and {}",
                dir.join("figure.png").display(),
                dir.join("report.json").display()
            );
        }
    }
    Ok(match v.verdict {
        Verdict::Match => Outcome::Success,
        _ => Outcome::Wrong,
    })
}

fn run_batch(args: &VerifyArgs, dir: &Path, subject: &Subject) -> Result<Outcome, Error> {
    let io = |e: std::io::Error| Error::Io {
        path: dir.display().to_string(),
        message: e.to_string(),
    };
    let mut images: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("png")))
        .collect();
    images.sort();
    if images.is_empty() {
        return Err(Error::input(dir.display().to_string(), "has no *.png to verify"));
    }
    let summary = batch(&images, subject);
    if args.json {
        println!("{}", summary.json());
    } else {
        print!("{}", summary.table());
    }
    if let Some(out) = &args.output {
        write_file(&out.join("report.json"), summary.json().as_bytes())?;
    }
    // Graded, like `grade`: 0 once every image was read (the rows say who matched).
    Ok(match summary.unreadable {
        0 => Outcome::Success,
        _ => Outcome::Wrong,
    })
}
