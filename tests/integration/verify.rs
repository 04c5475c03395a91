//! `verify`: Mesa llvmpipe's renders (the committed 256² fixtures of `tests/fixtures/mesa/`,
//! made by its `make.sh`) identified as the GL conventions they use and matching once those
//! are applied; images with planted mistakes, drawn by llvmpipe itself (`planted.py`),
//! diagnosed as those mistakes; the command's exit codes, JSON, files and batch mode.

use crate::common::{Run, root, scratch, shadelab};
use shadelab::conventions::Conventions;
use shadelab::scene::PeerScene;
use shadelab::verify::{Subject, Verdict, Verification, load_png, verify};
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    root().join("tests/fixtures/mesa")
}

fn subject(json: &Path, claimed: Option<Conventions>) -> Subject {
    let peer = PeerScene::load(json).unwrap();
    Subject {
        claimed: claimed.unwrap_or(peer.scene.conventions),
        model: peer.model,
        declared: Some(peer.declared),
        scene: peer.scene,
    }
}

fn verified(name: &str, claimed: Option<Conventions>) -> Verification {
    let png = fixtures().join(format!("{name}.png"));
    let s = subject(&fixtures().join(format!("{name}.json")), claimed);
    verify(&load_png(&png).unwrap(), &s, name).unwrap()
}

/// Each mode of one mesh: the diagnosis agrees with the peer's declared conventions, names
/// Blinn (flat, Gouraud), GL's vertex clamp (Gouraud) and GL's provoking vertex (flat), and
/// with it ≥ 99.9 % of the covered pixels are within 2/255 and ≤ 0.01 % mismatch in coverage.
fn mesa_mesh_is_identified_as_gl(mesh: &str) {
    for mode in ["flat", "gouraud", "phong"] {
        let name = format!("{mesh}-{mode}");
        let v = verified(&name, None);
        assert_eq!(v.declared_agrees, Some(true), "{name}:\n{}", v.text());
        let (within_2, mismatch, changes) = match v.verdict {
            Verdict::Match => (v.within_2, v.coverage_mismatch, Vec::new()),
            Verdict::Explained => {
                let d = &v.diagnosis[0];
                (d.within_2, d.coverage_mismatch, d.changes.clone())
            }
            Verdict::Unexplained => panic!("{name}: unexplained\n{}", v.text()),
        };
        assert!(within_2 >= 0.999, "{name}: {within_2}\n{}", v.text());
        assert!(mismatch as f64 <= 1e-4 * v.covered as f64, "{name}: {mismatch}");
        let has = |c: &str| changes.iter().any(|x| x == c);
        match mode {
            "flat" => assert!(
                has("specular=blinn") && has("flat_rule=provoking"),
                "{name}: {changes:?}"
            ),
            "gouraud" => assert!(
                has("specular=blinn") && has("clamp=vertex"),
                "{name}: {changes:?}"
            ),
            _ => assert!(!has("specular=blinn"), "{name}: {changes:?}"),
        }
    }
}

#[test]
fn mesa_teapot_renders_are_identified_as_gl_and_match_once_applied() {
    mesa_mesh_is_identified_as_gl("teapot");
}

#[test]
fn mesa_bunny_renders_are_identified_as_gl_and_match_once_applied() {
    mesa_mesh_is_identified_as_gl("bunny");
}

#[test]
fn mesa_sphere_renders_are_identified_as_gl_and_match_once_applied() {
    mesa_mesh_is_identified_as_gl("sphere");
}

/// Planted mistakes in llvmpipe's own Phong renders (GLSL, `planted.py`), verified against
/// the conventions the render otherwise follows (`glsl`): the first diagnosis is exactly the
/// planted mistake, and it matches.
fn planted_mistakes_are_diagnosed(mesh: &str) {
    let glsl = Conventions::named("glsl").unwrap();
    for (mistake, change) in [
        ("unnormalized", "normalize=false"),
        ("blinn", "specular=blinn"),
        ("ungated", "specular_gate=false"),
        ("srgb", "encoding=srgb"),
        ("y-flipped", "rows=bottom-up"),
        ("half-pixel", "pixel_centre=integer"),
    ] {
        let name = format!("planted/{mesh}-{mistake}");
        let v = verified(&name, Some(glsl));
        assert_eq!(v.verdict, Verdict::Explained, "{name}:\n{}", v.text());
        assert_eq!(v.diagnosis[0].changes, [change], "{name}:\n{}", v.text());
        assert!(v.diagnosis[0].matches, "{name}");
    }
}

#[test]
fn planted_mistakes_in_llvmpipe_sphere_renders_are_each_diagnosed_as_that_mistake() {
    planted_mistakes_are_diagnosed("sphere");
}

#[test]
fn planted_mistakes_in_llvmpipe_teapot_renders_are_each_diagnosed_as_that_mistake() {
    planted_mistakes_are_diagnosed("teapot");
}

fn fixture_arg(name: &str) -> String {
    fixtures().join(name).display().to_string()
}

fn run_verify(args: &[&str]) -> Run {
    let mut all = vec!["verify".to_string()];
    all.extend(args.iter().map(|s| s.to_string()));
    shadelab(&all)
}

#[test]
fn verify_exits_0_on_a_match_1_on_a_mismatch_and_0_once_the_conventions_are_named() {
    let (png, json) = (
        fixture_arg("teapot-gouraud.png"),
        fixture_arg("teapot-gouraud.json"),
    );
    let lecture = run_verify(&[&png, "--peer-json", &json]);
    assert_eq!(lecture.code, 1, "{}{}", lecture.stdout, lecture.stderr);
    assert!(
        lecture.stdout.contains("explained by") && lecture.stdout.contains("Blinn"),
        "{}",
        lecture.stdout
    );
    let gl = run_verify(&[&png, "--peer-json", &json, "--conventions", "gl"]);
    assert_eq!(gl.code, 0, "{}{}", gl.stdout, gl.stderr);
    assert!(gl.stdout.contains("verdict    match"), "{}", gl.stdout);
}

#[test]
fn verify_json_has_the_issue_s_fields_and_o_writes_the_figure_and_report() {
    let dir = scratch();
    let out = dir.path().join("report");
    let (png, json) = (fixture_arg("sphere-flat.png"), fixture_arg("sphere-flat.json"));
    let r = run_verify(&[
        &png,
        "--peer-json",
        &json,
        "--json",
        "-o",
        &out.display().to_string(),
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    for key in [
        "coverage_mismatch",
        "within_1",
        "within_2",
        "flip_mean",
        "verdict",
        "diagnosis",
    ] {
        assert!(v.get(key).is_some(), "no {key} in {}", r.stdout);
    }
    let first = &v["diagnosis"][0];
    for key in ["variant", "within_2", "flip_mean"] {
        assert!(first.get(key).is_some(), "no diagnosis[0].{key}");
    }
    assert_eq!(v["verdict"], "explained");
    let figure = load_png(&out.join("figure.png")).unwrap();
    assert!(
        figure.width > 4 * 256 && figure.height > 2 * 256,
        "two rows of four panels"
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(report, v);
}

#[test]
fn verify_exits_2_for_an_unreadable_png_a_wrong_size_and_an_unknown_model() {
    let dir = scratch();
    let bad = dir.path().join("bad.png");
    std::fs::write(&bad, "not a png").unwrap();
    let json = fixture_arg("sphere-phong.json");
    let r = run_verify(&[&bad.display().to_string(), "--peer-json", &json]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("bad.png"), "{}", r.stderr);
    let png = fixture_arg("sphere-phong.png");
    let r = run_verify(&[&png, "--peer-json", &json, "--size", "128x128"]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("256 × 256") && r.stderr.contains("128 × 128"),
        "{}",
        r.stderr
    );
    let r = run_verify(&[&png, "--peer-json", &json, "--model", "toon"]);
    assert_eq!(r.code, 2);
    let r = run_verify(&[&png, "--peer-json", &json, "--conventions", "clamp=always"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("always"), "{}", r.stderr);
}

#[test]
fn verify_batch_gives_one_row_per_image_and_summarizes_the_diagnosed_variants() {
    let dir = scratch();
    for (from, to) in [
        ("planted/sphere-srgb.png", "ann.png"),
        ("planted/sphere-y-flipped.png", "bob.png"),
        ("planted/sphere-blinn.png", "cat.png"),
        ("sphere-phong.png", "dan.png"),
    ] {
        std::fs::copy(fixtures().join(from), dir.path().join(to)).unwrap();
    }
    let json = fixture_arg("sphere-phong.json");
    let r = run_verify(&[
        "--batch",
        &dir.path().display().to_string(),
        "--peer-json",
        &json,
        "--conventions",
        "glsl",
    ]);
    assert_eq!(r.code, 0, "{}{}", r.stdout, r.stderr);
    for line in ["ann.png", "bob.png", "cat.png", "dan.png"] {
        assert!(r.stdout.contains(line), "{}", r.stdout);
    }
    assert!(
        r.stdout.contains("4 images: 1 match, 3 explained"),
        "{}",
        r.stdout
    );
    for variant in ["encoding=srgb", "rows=bottom-up", "specular=blinn"] {
        assert!(r.stdout.contains(&format!("1 × {variant}")), "{}", r.stdout);
    }
}

#[test]
fn render_with_the_peer_json_draws_the_peer_s_picture() {
    let dir = scratch();
    let out = dir.path().join("teapot.png");
    let json = fixture_arg("teapot-gouraud.json");
    let r = shadelab(&["render", "--peer-json", &json, "-o", &out.display().to_string()]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let ours = load_png(&out).unwrap();
    let theirs = load_png(&fixtures().join("teapot-gouraud.png")).unwrap();
    let close = ours
        .pixels
        .iter()
        .zip(&theirs.pixels)
        .filter(|(a, b)| (0..3).all(|c| a[c].abs_diff(b[c]) <= 2))
        .count();
    assert!(close as f64 >= 0.999 * ours.pixels.len() as f64, "{close}");
}
