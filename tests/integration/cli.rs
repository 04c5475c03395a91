//! The command line as a person reads it: every option explained in `--help`, defaults shown
//! in the syntax they are typed in, values in words (`screen-linear`, not `ScreenLinear`),
//! tables with whole headers, sizes written as they are everywhere (`1024x1024`).

use crate::common::{scratch, shadelab};

const COMMANDS: [&str; 9] = [
    "eval", "solve", "check", "grade", "render", "tradeoff", "docs", "analyze", "bench",
];

/// The option lines of `shadelab COMMAND -h`, each with its description (continuation lines
/// joined): `("--model <MODEL>", "The shading model [default: phong] ...")`.
fn options(command: &str) -> Vec<(String, String)> {
    let out = shadelab(&[command, "-h"]);
    assert_eq!(out.code, 0, "{command} -h: {}", out.stderr);
    let section = out
        .stdout
        .split("Options:")
        .nth(1)
        .unwrap_or_default()
        .to_string();
    let mut options: Vec<(String, String)> = Vec::new();
    for line in section.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with('-') {
            let (flag, description) = trimmed.split_once("  ").unwrap_or((trimmed, ""));
            options.push((flag.trim().to_string(), description.trim().to_string()));
        } else if let Some(last) = options.last_mut().filter(|_| !trimmed.is_empty()) {
            last.1 = format!("{} {trimmed}", last.1).trim().to_string();
        }
    }
    options
}

#[test]
fn every_option_of_every_command_has_a_description() {
    for command in COMMANDS {
        let options = options(command);
        assert!(options.len() >= 2, "{command}: {options:?}");
        for (flag, description) in options {
            assert!(
                !description.is_empty() && !description.starts_with('['),
                "`{command} {flag}` has no description: {description:?}"
            );
        }
    }
}

#[test]
fn list_defaults_are_shown_comma_separated_and_run_when_copied() {
    let options = options("tradeoff");
    let default = |flag: &str| -> String {
        let (_, description) = options
            .iter()
            .find(|(f, _)| f.starts_with(flag))
            .unwrap_or_else(|| panic!("{flag} in {options:?}"));
        let start = description.find("[default: ").expect("a default") + "[default: ".len();
        description[start..].split(']').next().unwrap().to_string()
    };
    let lists = ["--models", "--levels", "--precisions", "--interpolations"];
    let mut args = vec!["tradeoff".to_string()];
    for flag in lists {
        let value = default(flag);
        assert!(value.contains(',') && !value.contains(' '), "{flag}: {value:?}");
        args.extend([flag.to_string(), value]);
    }
    assert_eq!(default("--levels"), "0.5,1,2,4,8", "the library's DEFAULT_LEVELS");
    let dir = scratch();
    args.extend(
        [
            "--size", "24x18", "--runs", "1", "--warmup", "0", "--quiet", "--out",
        ]
        .map(String::from),
    );
    args.push(dir.path().join("out").display().to_string());
    let out = shadelab(&args);
    assert_eq!(out.code, 0, "{args:?}: {}", out.stderr);
    assert!(out.stdout.contains("60 configurations"), "{}", out.stdout);
}

#[test]
fn render_names_its_interpolation_in_words_and_pads_no_brackets() {
    let dir = scratch();
    let png = dir.path().join("r.png").display().to_string();
    let out = shadelab(&["render", "--interpolation", "perspective", "-o", &png]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout.contains("perspective-correct interpolation"),
        "{}",
        out.stdout
    );
    let out = shadelab(&["render", "--compare", "-o", &png]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    for per in ["(1 per polygon)", "(1 per vertex)", "(1 per pixel)"] {
        assert!(out.stdout.contains(per), "{per}: {}", out.stdout);
    }
    for text in [&out.stdout, &out.stderr] {
        assert!(!text.contains(" )") && !text.contains("( "), "{text}");
        assert!(
            !text.contains("ScreenLinear") && !text.contains("PerspectiveCorrect"),
            "{text}"
        );
    }
}

#[test]
fn analyze_prints_whole_words_in_its_tables() {
    let dir = scratch();
    let out_dir = dir.path().display().to_string();
    let out = shadelab(&[
        "analyze",
        "exercises/scenes/corrugated.toml",
        "--normals",
        "--mach-bands",
        "--model",
        "flat",
        "--out-dir",
        &out_dir,
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.contains("unrepresentative"), "{}", out.stdout);
    assert!(!out.stdout.contains("unrepresentat. "), "{}", out.stdout);
    assert!(
        !out.stdout.contains("Smooth"),
        "break kinds in words: {}",
        out.stdout
    );
}

#[test]
fn bench_takes_its_size_as_width_x_height_or_one_side() {
    for (size, shown) in [("64x48", "64x48"), ("32", "32x32")] {
        let out = shadelab(&[
            "bench", "--sphere", "8x4", "--size", size, "--frames", "1", "--warmup", "0",
        ]);
        assert_eq!(out.code, 0, "{size}: {}", out.stderr);
        assert!(
            out.stdout.contains(&format!(" {shown} ")),
            "{size}: {}",
            out.stdout
        );
    }
    for bad in ["0x48", "wide", "20000x20000"] {
        let out = shadelab(&["bench", "--size", bad, "--frames", "1"]);
        assert_eq!(out.code, 2, "{bad}: {}", out.stdout);
        assert!(out.stderr.contains("--size"), "{bad}: {}", out.stderr);
    }
}
