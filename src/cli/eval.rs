//! `shadelab eval`: the Phong model at one surface point, every term printed.
//!
//! In: flags (`--normal`, `--light` repeated with `--ip`, `--view` or `--eye`, coefficients,
//! `--attenuation`, `--blinn`, `--precision`, `--json`).
//! Out: a worked breakdown on stdout, or one JSON object with `--json`.

use super::Outcome;
use super::args::PrecisionArg;
use super::values::{colour, number, vector};
use clap::Args;
use glam::DVec3;
use shadelab::Error;
use shadelab::illum::spec::{check_per_light, for_light, parse_attenuation, parse_light};
use shadelab::illum::{Attenuation, Lighting, Material, SpecularModel, Terms, Viewer, evaluate, report};
use shadelab::math::{Real, Rgb, Vector3};

#[derive(Args, Clone, Debug)]
pub struct EvalArgs {
    /// Surface normal N (any length; normalized before use), e.g. `0,1,0`.
    #[arg(long, allow_hyphen_values = true)]
    pub normal: String,
    /// A light: its direction from the surface (`1,1,0`) or `at:X,Y,Z` for a point light. Repeat for many.
    #[arg(long = "light", required = true, allow_hyphen_values = true)]
    pub lights: Vec<String>,
    /// Light intensity I_p, scalar or `r,g,b`: once for all lights, or once per light (default 1).
    #[arg(long = "ip", allow_hyphen_values = true)]
    pub intensities: Vec<String>,
    /// Direction from the surface to the viewer V (a non-local viewer).
    #[arg(
        long,
        allow_hyphen_values = true,
        conflicts_with = "eye",
        required_unless_present = "eye"
    )]
    pub view: Option<String>,
    /// The eye's position (V = eye − P); needed for eye-distance attenuation.
    #[arg(long, allow_hyphen_values = true)]
    pub eye: Option<String>,
    /// The surface point P.
    #[arg(long, default_value = "0,0,0", allow_hyphen_values = true)]
    pub position: String,
    /// Ambient reflectance k_a (scalar or `r,g,b`).
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub ka: String,
    /// Ambient intensity I_a (scalar or `r,g,b`).
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub ia: String,
    /// Diffuse reflectance k_d (scalar or `r,g,b`).
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub kd: String,
    /// Specular reflectance k_s (scalar or `r,g,b`).
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub ks: String,
    /// Shininess n (0 allowed).
    #[arg(long, default_value = "2", allow_hyphen_values = true)]
    pub n: String,
    /// Transmission coefficient k_t (used with --it).
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub kt: String,
    /// Transmitted intensity I_t: turns the transmission term I_t k_t on.
    #[arg(long, allow_hyphen_values = true)]
    pub it: Option<String>,
    /// Attenuation: `none`, `lecture:K` (1/(s+k), s the light distance), `lecture-eye:K`
    /// (s the eye distance), `poly:C1,C2,C3` (min(1, 1/(c1 + c2 d + c3 d²))); once for all
    /// lights, or once per light (default none).
    #[arg(long = "attenuation", allow_hyphen_values = true)]
    pub attenuations: Vec<String>,
    /// Blinn–Phong's half vector (N·H) instead of Phong's V·R.
    #[arg(long)]
    pub blinn: bool,
    /// Arithmetic precision (f64 is the reference).
    #[arg(long, value_enum, default_value_t = PrecisionArg::F64)]
    pub precision: PrecisionArg,
    /// One JSON object instead of the breakdown.
    #[arg(long)]
    pub json: bool,
}

/// One evaluation in precision `T`, with the inputs it used.
struct Evaluated<T: Real> {
    terms: Terms<T>,
    lighting: Lighting<T>,
    material: Material<T>,
}

/// The evaluation, validated in f64 with every flag named.
struct EvalConfig {
    lighting: Lighting<f64>,
    material: Material<f64>,
    position: DVec3,
    normal: DVec3,
    viewer: Viewer<f64>,
}

impl EvalConfig {
    fn from_args(args: &EvalArgs) -> Result<Self, Error> {
        let intensities = args
            .intensities
            .iter()
            .map(|s| colour(s, "--ip"))
            .collect::<Result<Vec<_>, _>>()?;
        check_per_light(intensities.len(), args.lights.len(), "--ip")?;
        let rules = args
            .attenuations
            .iter()
            .map(|s| parse_attenuation(s, "--attenuation"))
            .collect::<Result<Vec<_>, _>>()?;
        check_per_light(rules.len(), args.lights.len(), "--attenuation")?;
        let lights = args
            .lights
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                let ip = for_light(&intensities, i).unwrap_or(Rgb::grey(1.0));
                let rule = for_light(&rules, i).unwrap_or(Attenuation::None);
                parse_light(spec, ip, rule, "--light", "--attenuation")
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut lighting = Lighting::new(colour(&args.ia, "--ia")?, lights).map_err(|e| e.within("--ia"))?;
        if let Some(it) = &args.it {
            lighting = lighting
                .with_transmitted(colour(it, "--it")?)
                .map_err(|e| e.within("--it"))?;
        }
        if args.blinn {
            lighting = lighting.with_specular_model(SpecularModel::Blinn);
        }
        let within = |flag: &'static str| move |e: Error| e.within(flag);
        let material = Material::new(
            colour(&args.ka, "--ka")?,
            colour(&args.kd, "--kd")?,
            colour(&args.ks, "--ks")?,
            number(&args.n, "--n")?,
        )
        .map_err(|e| match &e {
            Error::InvalidNumber { field, .. } => {
                e.clone().within(&format!("--{}", field.replace("k_", "k")))
            }
            _ => e,
        })?
        .with_transmission(colour(&args.kt, "--kt")?)
        .map_err(within("--kt"))?;
        let normal = vector(&args.normal, "--normal")?;
        shadelab::math::normalize(normal, "--normal")?;
        let viewer = match (&args.view, &args.eye) {
            (Some(v), _) => {
                let v = vector(v, "--view")?;
                shadelab::math::normalize(v, "--view")?;
                Viewer::Direction(v)
            }
            (None, Some(e)) => Viewer::Position(vector(e, "--eye")?),
            (None, None) => return Err(Error::input("--view", "give --view DIR or --eye POS")),
        };
        Ok(EvalConfig {
            lighting,
            material,
            position: vector(&args.position, "--position")?,
            normal,
            viewer,
        })
    }

    /// Evaluates in precision `T` (the inputs converted from the validated f64 ones).
    fn evaluate<T: Real>(&self) -> Result<Evaluated<T>, Error> {
        let v = |p: DVec3| T::Vec3::from_f64(p);
        let lighting = self.lighting.convert::<T>();
        let material = self.material.convert::<T>();
        let viewer = match self.viewer {
            Viewer::Direction(d) => Viewer::Direction(direction::<T>(d)),
            Viewer::Position(p) => Viewer::Position(v(p)),
        };
        let terms = evaluate(
            &lighting,
            &material,
            v(self.position),
            direction::<T>(self.normal),
            &viewer,
        )?;
        if !terms.total.all(|c| c.is_finite()) {
            return Err(Error::input(
                "--precision",
                format!("the result overflows {}: use --precision f64", T::NAME),
            ));
        }
        Ok(Evaluated {
            terms,
            lighting,
            material,
        })
    }
}

/// A validated direction in precision `T`: as given where `T` holds its components faithfully,
/// else its unit vector (so `0, 1e-320, 0` is still `+y` in f32, where 1e-320 is 0).
fn direction<T: Real>(d: DVec3) -> T::Vec3 {
    let m = shadelab::math::max_abs(d);
    if (1e-30..=1e30).contains(&m) {
        T::Vec3::from_f64(d)
    } else {
        T::Vec3::from_f64(shadelab::math::try_normalize(d).unwrap_or(d))
    }
}

fn print<T: Real>(config: &EvalConfig, json: bool) -> Result<(), Error> {
    let Evaluated {
        terms,
        lighting,
        material,
    } = config.evaluate::<T>()?;
    if json {
        let mut value = serde_json::to_value(&terms).expect("terms serialize");
        value["precision"] = T::NAME.into();
        value["specular_model"] = serde_json::to_value(lighting.specular_model).expect("serializes");
        println!("{value}");
    } else {
        let model = match lighting.specular_model {
            SpecularModel::Phong => "Phong, V·R",
            SpecularModel::Blinn => "Blinn–Phong, N·H",
        };
        println!(
            "Phong illumination at P = {}   [{}, specular: {model}]",
            report::vector(config.position),
            T::NAME
        );
        for line in report::breakdown(&terms, &material, &lighting, "  ") {
            println!("{line}");
        }
    }
    Ok(())
}

pub fn run(args: &EvalArgs) -> Result<Outcome, Error> {
    let config = EvalConfig::from_args(args)?;
    match args.precision {
        PrecisionArg::F32 => print::<f32>(&config, args.json)?,
        PrecisionArg::F64 => print::<f64>(&config, args.json)?,
    }
    Ok(Outcome::Success)
}
