//! Bad input through every route (issue 16): each case gives the right answer or exit 2 with
//! one line naming where; nothing aborts, hangs, prints NaN as an answer, or replaces an
//! existing output when it fails.

use crate::common::{Run, root, scratch, shadelab, shadelab_in, write};
use std::path::Path;

/// Exit 2, one line on stderr (`shadelab: error: …`) holding every one of `names`, and no
/// sign of a panic or an abort.
fn assert_refused(run: &Run, names: &[&str], what: &str) {
    assert_eq!(run.code, 2, "{what}: {run:?}");
    let lines: Vec<&str> = run.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{what}: not one line: {:?}", run.stderr);
    assert!(lines[0].starts_with("shadelab: error: "), "{what}: {}", lines[0]);
    assert!(
        lines[0].chars().count() < 400,
        "{what}: a long message: {}",
        lines[0]
    );
    for name in names {
        assert!(lines[0].contains(name), "{what}: `{name}` not in {}", lines[0]);
    }
}

fn assert_no_nan(run: &Run, what: &str) {
    shadelab::fuzzing::assert_finite_numbers(&run.stdout);
    assert!(!run.stdout.contains("NaN"), "{what}: {}", run.stdout);
}

const EVAL: [&str; 7] = ["eval", "--normal", "0,1,0", "--light", "1,1,0", "--view", "0,1,0"];

fn eval_with(flag: &str, value: &str) -> Run {
    let mut args: Vec<&str> = EVAL.to_vec();
    args.extend([flag, value]);
    shadelab(&args)
}

// ---- item 1: nesting ------------------------------------------------------------------------

fn nested(open: &str, inner: &str, close: &str, depth: usize) -> String {
    format!("{}{inner}{}", open.repeat(depth), close.repeat(depth))
}

#[test]
fn deep_nesting_in_a_flag_is_one_line_naming_the_flag_and_long_chains_are_read() {
    let limit = shadelab::expr::MAX_NESTING;
    for (what, value) in [
        ("20,000 parentheses", nested("(", "1", ")", 20_000)),
        ("20,000 nested sqrt", nested("sqrt(", "1", ")", 20_000)),
        ("nested abs and cos", nested("abs(cos(", "0", "))", 5_000)),
        ("one past the limit", nested("(", "1", ")", limit + 1)),
    ] {
        let run = eval_with("--kd", &value);
        assert_refused(&run, &["--kd", "nest deeper than 256"], what);
    }
    // chains need no nesting: the right answer, the same as --kd 1 (each flag under the
    // system's 128 KiB limit for one argument; longer chains go through files, below)
    let one = eval_with("--kd", "1");
    assert_eq!(one.code, 0, "{one:?}");
    for (what, value) in [
        ("the limit itself", nested("(", "1", ")", limit)),
        ("120,000 minus signs", format!("{}1", "-".repeat(120_000))),
        ("40,000 roots", format!("{}1", "√".repeat(40_000))),
        ("a 60,000-term power chain", vec!["1"; 60_000].join("^")),
        ("120,000 plus and minus", format!("{}1", "+-".repeat(60_000))),
        (
            "a 50,000-term sum",
            format!("{}-49999", vec!["1"; 50_000].join("+")),
        ),
    ] {
        let run = eval_with("--kd", &value);
        assert_eq!(
            (run.code, &run.stdout),
            (0, &one.stdout),
            "{what}: {}",
            run.stderr
        );
    }
}

#[test]
fn deep_nesting_in_an_exercise_an_answer_a_scene_and_a_csv_cell_is_refused_where_it_is() {
    let dir = scratch();
    let deep = nested("(", "1", ")", 20_000);
    let exercise = std::fs::read_to_string(root().join("exercises/exercise1.toml")).unwrap();
    let given = write(
        dir.path(),
        "deep.toml",
        &exercise.replace("k_d = 1", &format!("k_d = \"{deep}\"")),
    );
    let run = shadelab(&["solve", given.to_str().unwrap()]);
    assert_refused(&run, &["deep.toml:14:7", "givens.k_d", "nest deeper"], "a given");
    // a 300,000-term chain in a file is read, and is the number it says
    let chain = vec!["1"; 300_000].join("^");
    let long = write(
        dir.path(),
        "chain.toml",
        &exercise.replace("k_d = 1", &format!("k_d = \"{chain}\"")),
    );
    let run = shadelab(&["solve", long.to_str().unwrap()]);
    let plain = shadelab(&["solve", "exercises/exercise1.toml"]);
    let answers = |r: &Run| {
        r.stdout
            .lines()
            .filter(|l| l.contains("answer:"))
            .map(String::from)
            .collect::<Vec<_>>()
    };
    assert_eq!((run.code, answers(&run)), (0, answers(&plain)), "{}", run.stderr);

    let answer = format!("diffuse={deep}");
    let run = shadelab(&["check", "exercises/exercise1.toml", "--answer", &answer]);
    assert_refused(&run, &["--answer diffuse", "nest deeper"], "check --answer");

    let scene = write(
        dir.path(),
        "scene.toml",
        &format!("[materials.m]\nkd = \"{deep}\"\n[[objects]]\nprimitive = \"plane\"\nmaterial = \"m\"\n"),
    );
    let run = shadelab_in(dir.path(), &["render", scene.to_str().unwrap(), "-o", "x.png"]);
    assert_refused(
        &run,
        &["scene.toml:2", "materials.m.kd", "nest deeper"],
        "a scene value",
    );

    // one bad cell is that student's unreadable answer, not the end of the grading
    let sample = std::fs::read_to_string(root().join("exercises/submissions-sample.csv")).unwrap();
    let header = sample.lines().next().unwrap();
    let row = sample.lines().nth(1).unwrap();
    let csv = write(
        dir.path(),
        "class.csv",
        &format!("{header}\n{row}\neve,{deep},1,1,1,1\n"),
    );
    let run = shadelab(&["grade", "exercises/several_lights.toml", csv.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{run:?}");
    assert!(
        run.stdout.contains("eve") && run.stdout.contains("unreadable"),
        "{}",
        run.stdout
    );
}

// ---- item 2: subnormal and huge vectors -----------------------------------------------------

#[test]
fn subnormal_and_huge_directions_in_eval_give_the_answers_of_their_unit_vectors() {
    for precision in ["f64", "f32"] {
        let run = |normal: &str, light: &str, view: &str| {
            let args = [
                "eval",
                "--normal",
                normal,
                "--light",
                light,
                "--view",
                view,
                "--precision",
                precision,
            ];
            shadelab(&args)
        };
        let unit = run("0,1,0", "1,1,0", "0,1,0");
        assert_eq!(unit.code, 0, "{unit:?}");
        for (normal, light, view) in [
            ("0,1e-320,0", "1,1,0", "0,1,0"),
            ("0,5e-324,0", "1,1,0", "0,1,0"),
            ("0,1,0", "1e-320,1e-320,0", "0,1,0"),
            ("0,1,0", "1,1,0", "0,1e-320,0"),
            ("0,1e308,0", "1e308,1e308,0", "0,1.7e308,0"),
            ("0,1e-40,0", "1e-40,1e-40,0", "0,1e-45,0"),
        ] {
            let r = run(normal, light, view);
            assert_no_nan(&r, normal);
            assert_eq!(
                (r.code, &r.stdout),
                (0, &unit.stdout),
                "{precision} {normal} {light} {view}: {}",
                r.stderr
            );
        }
    }
}

#[test]
fn zero_vectors_and_overflowing_distances_are_refused_naming_what() {
    let run = |args: &[&str]| shadelab(&[&["eval"], args].concat());
    let cases: [(&[&str], &[&str]); 6] = [
        (
            &[
                "--normal",
                "0,1,0",
                "--light",
                "1,1,0",
                "--eye",
                "1e308,1e308,0",
                "--position",
                "-1e308,-1e308,0",
            ],
            &["eye position", "overflows", "too far"],
        ),
        (
            &[
                "--normal",
                "0,1,0",
                "--light",
                "1,1,0",
                "--eye",
                "0,1,0",
                "--position",
                "0,1,0",
            ],
            &["eye position", "the eye is on the surface point"],
        ),
        (
            &["--normal", "0,0,0", "--light", "1,1,0", "--view", "0,1,0"],
            &["--normal", "zero-length"],
        ),
        (
            &["--normal", "0,1,0", "--light", "0,-0,0", "--view", "0,1,0"],
            &["--light", "zero-length"],
        ),
        (
            &["--normal", "0,1,0", "--light", "1,1,0", "--view", "0,0,0"],
            &["--view", "zero-length"],
        ),
        (
            &[
                "--normal",
                "0,1,0",
                "--light",
                "at:1e308,1e308,0",
                "--position",
                "-1e308,-1e308,0",
                "--view",
                "0,1,0",
            ],
            &["light position", "overflows", "too far"],
        ),
    ];
    for (args, names) in cases {
        assert_refused(&run(args), names, &args.join(" "));
    }
}

#[test]
fn a_subnormal_normal_in_an_exercise_is_solved_and_checked_as_the_unit_normal() {
    let dir = scratch();
    let exercise = std::fs::read_to_string(root().join("exercises/exercise1.toml")).unwrap();
    let tiny = write(
        dir.path(),
        "tiny.toml",
        &exercise.replace("normal = \"0, 1, 0\"", "normal = \"0, 1e-320, 0\""),
    );
    // The numbers only: 1e-320 squared leaves the exact arithmetic's range (i128), so the
    // tiny normal's answers carry no exact form, but their values are the unit normal's.
    let answers = |run: &Run| -> Vec<String> {
        run.stdout
            .lines()
            .filter(|l| l.trim_start().starts_with("answer:"))
            .map(|l| l.split(" (=").next().unwrap_or(l).to_string())
            .collect()
    };
    let unit = shadelab(&["solve", "exercises/exercise1.toml"]);
    let solved = shadelab(&["solve", tiny.to_str().unwrap()]);
    assert_no_nan(&solved, "solve");
    assert_eq!(solved.code, 0, "{solved:?}");
    assert_eq!(answers(&solved), answers(&unit));
    assert_eq!(answers(&unit).len(), 3);
    let wrong = shadelab(&["check", tiny.to_str().unwrap(), "--answer", "specular=1"]);
    assert_eq!(wrong.code, 1, "a specular of 1 is wrong: {wrong:?}");
    let right = shadelab(&["check", tiny.to_str().unwrap(), "--answer", "specular=1/2"]);
    assert_eq!(right.code, 0, "{right:?}");
}

#[test]
fn a_scene_light_or_camera_up_with_subnormal_components_renders_as_its_unit_direction() {
    let dir = scratch();
    let scene = |light: &str, up: &str| {
        format!(
            "[image]\nwidth = 40\nheight = 30\n[camera]\neye = [0, 2, 3]\ntarget = [0, 0, 0]\nup = \"{up}\"\n\
             [[lights]]\ndirection = \"{light}\"\n[materials.m]\nkd = 0.6\nks = 0.4\n\
             [[objects]]\nprimitive = \"uv_sphere\"\nmaterial = \"m\"\n"
        )
    };
    let render = |name: &str, text: &str| {
        let path = write(dir.path(), &format!("{name}.toml"), text);
        let out = dir.path().join(format!("{name}.png"));
        let run = shadelab(&["render", path.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        assert_eq!(run.code, 0, "{name}: {run:?}");
        image::open(&out).unwrap().to_rgb8().into_raw()
    };
    let unit = render("unit", &scene("0, 1, 1", "0, 1, 0"));
    assert_eq!(render("tiny-light", &scene("0, 1e-320, 1e-320", "0, 1, 0")), unit);
    assert_eq!(render("tiny-up", &scene("0, 1, 1", "0, 1e-320, 0")), unit);
    assert_eq!(
        render("huge-light", &scene("0, 1e300, 1e300", "0, 1e300, 0")),
        unit
    );
}

// ---- item 3: ear clipping at scale ----------------------------------------------------------

#[test]
fn a_concave_20000_gon_renders_and_is_triangulated_into_n_minus_2_triangles() {
    let dir = scratch();
    // a comb: 10,000 teeth, concave at every gap
    let teeth = 10_000;
    let mut text = String::new();
    for i in 0..=2 * teeth {
        text += &format!(
            "v {} {} 0\n",
            i as f64 / teeth as f64,
            if i % 2 == 0 { 0.2 } else { 0.1 }
        );
    }
    text += "v 2 0 0\nv 0 0 0\nf";
    for k in (1..=2 * teeth + 3).rev() {
        text += &format!(" {k}");
    }
    text += "\n";
    let loaded = shadelab::mesh::parse_obj(&text, "comb.obj").unwrap();
    assert_eq!(loaded.report.triangulated_polygons, 1);
    assert_eq!(loaded.mesh.polygon_count(), 2 * teeth + 1);
    let path = write(dir.path(), "comb.obj", &text);
    let run = shadelab_in(
        dir.path(),
        &["render", "--mesh", path.to_str().unwrap(), "-o", "comb.png"],
    );
    assert_eq!(run.code, 0, "{run:?}");
}

// ---- item 5: atomic writes ------------------------------------------------------------------

/// Runs `shadelab` in `dir` under a shell limit (`ulimit -f 10`, `ulimit -v 1000000`), on
/// two threads whatever the machine (under `ulimit -v`, each thread's malloc arena reserves
/// address space).
#[cfg(unix)]
fn shadelab_under(dir: &Path, limit: &str, args: &[&str]) -> Run {
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!("{limit} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_shadelab"))
        .args(args)
        .env("RAYON_NUM_THREADS", "2")
        .current_dir(dir)
        .output()
        .expect("sh runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Runs `shadelab` in `dir` under a file size limit of `blocks` × 512 bytes (`ulimit -f`).
#[cfg(unix)]
fn shadelab_limited(dir: &Path, blocks: u32, args: &[&str]) -> Run {
    shadelab_under(dir, &format!("ulimit -f {blocks}"), args)
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[cfg(unix)]
#[test]
fn a_render_that_cannot_be_written_whole_leaves_the_old_output_untouched() {
    let dir = scratch();
    let old = b"the previous render, which must survive".to_vec();
    std::fs::write(dir.path().join("render.png"), &old).unwrap();
    // 4 KB: far less than the default scene's PNG
    let run = shadelab_limited(dir.path(), 8, &["render", "-o", "render.png"]);
    assert_refused(&run, &["render.png"], "a write beyond the file size limit");
    assert_eq!(std::fs::read(dir.path().join("render.png")).unwrap(), old);
    assert_eq!(names_in(dir.path()), ["render.png"], "no temporary file is left");
    // and without the limit the render replaces it whole
    let run = shadelab_in(dir.path(), &["render", "-o", "render.png"]);
    assert_eq!(run.code, 0, "{run:?}");
    assert!(image::open(dir.path().join("render.png")).is_ok());
    assert_eq!(names_in(dir.path()), ["render.png"]);
}

#[cfg(unix)]
#[test]
fn a_fixed_mesh_that_cannot_be_written_whole_leaves_the_old_file_untouched() {
    let dir = scratch();
    let scene = root().join("exercises/scenes/t-junction.toml");
    std::fs::write(dir.path().join("fixed.obj"), "# old\n").unwrap();
    let args = [
        "analyze",
        scene.to_str().unwrap(),
        "--t-junctions",
        "--fix",
        "ghost",
        "-o",
        "fixed.obj",
    ];
    let run = shadelab_limited(dir.path(), 0, &args);
    assert_refused(&run, &["fixed.obj"], "the fixed OBJ beyond the limit");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("fixed.obj")).unwrap(),
        "# old\n"
    );
}

// ---- items 6 and 9: messages, keys, outputs -------------------------------------------------

const OBJECT: &str = "[materials.m]\nkd = 0.5\n[[objects]]\nprimitive = \"plane\"\nmaterial = \"m\"\n";

#[test]
fn bad_scenes_are_one_line_naming_the_file_line_and_key() {
    let dir = scratch();
    let long_value = "x".repeat(100_000);
    let cases: Vec<(String, String, Vec<&str>)> = vec![
        (
            "syntax".into(),
            "[image]\nwidth = 100\nheight = [1\n".into(),
            vec!["syntax.toml:", "invalid array"],
        ),
        (
            "type".into(),
            format!("[image]\nwidth = \"abc\"\n{OBJECT}"),
            vec!["type.toml:2", "image.width"],
        ),
        (
            "point-direction".into(),
            format!("[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\ndirection = [0, 1, 0]\n{OBJECT}"),
            vec![
                "point-direction.toml:4",
                "lights[0].direction",
                "a point light has a position",
            ],
        ),
        (
            "directional-position".into(),
            format!("[[lights]]\ndirection = [0, 1, 0]\nposition = [0, 2, 0]\n{OBJECT}"),
            vec!["lights[0].position", "a directional light has a direction"],
        ),
        (
            "attenuation-key".into(),
            format!(
                "[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\nattenuation = {{ kind = \"polynomial\", k = 1 }}\n{OBJECT}"
            ),
            vec!["lights[0].attenuation.k", "unknown key"],
        ),
        (
            "far-light".into(),
            format!("[[lights]]\ntype = \"point\"\nposition = [0, 1e300, 0]\n{OBJECT}"),
            vec!["far-light.toml:3", "lights[0].position", "beyond the limit"],
        ),
        (
            "huge-scale".into(),
            format!("{OBJECT}scale = 1e200\n"),
            vec!["huge-scale.toml:6", "objects[0].scale", "1e200"],
        ),
        (
            "huge-plane".into(),
            format!("{}size = 1e150\nscale = 1e60\n", OBJECT),
            vec!["objects[0]", "world space", "beyond the limit"],
        ),
        (
            "huge-eye".into(),
            format!("[camera]\neye = [0, 0, 1e300]\ntarget = [0, 0, 0]\n{OBJECT}"),
            vec!["huge-eye.toml:2", "camera.eye", "beyond the limit"],
        ),
        (
            "long-value".into(),
            format!("[camera]\nprojection = \"{long_value}\"\n{OBJECT}"),
            vec!["camera.projection", "(100000 characters)"],
        ),
        (
            "size".into(),
            format!("[image]\nwidth = 9000\nheight = 9000\n{OBJECT}"),
            vec!["size.toml:1", "16384", "8192 × 8192"],
        ),
    ];
    for (name, text, names) in cases {
        let path = write(dir.path(), &format!("{name}.toml"), &text);
        let run = shadelab_in(dir.path(), &["render", path.to_str().unwrap(), "-o", "never.png"]);
        assert_refused(&run, &names, &name);
        assert!(!dir.path().join("never.png").exists());
    }
}

#[test]
fn a_scene_with_a_bom_and_classic_mac_line_endings_renders_as_its_plain_twin() {
    let dir = scratch();
    let plain = format!("[image]\nwidth = 32\nheight = 24\n{OBJECT}");
    let odd = format!("\u{feff}{}", plain.replace('\n', "\r"));
    let mut images = Vec::new();
    for (name, text) in [("plain", &plain), ("odd", &odd)] {
        let path = write(dir.path(), &format!("{name}.toml"), text);
        let out = format!("{name}.png");
        let run = shadelab_in(dir.path(), &["render", path.to_str().unwrap(), "-o", &out]);
        assert_eq!(run.code, 0, "{name}: {run:?}");
        images.push(std::fs::read(dir.path().join(out)).unwrap());
    }
    assert_eq!(images[0], images[1]);
    // and an error in such a file names its line
    let bad = write(dir.path(), "bad.toml", "\u{feff}[image]\rwidth = 0\r");
    let run = shadelab_in(dir.path(), &["render", bad.to_str().unwrap()]);
    assert_refused(&run, &["bad.toml:2", "image.width"], "CR-only scene");
}

#[test]
fn bad_objs_are_one_line_naming_the_line() {
    let dir = scratch();
    let long = "9".repeat(100_000);
    for (name, text, names) in [
        (
            "cr",
            "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 4\r".to_string(),
            vec!["cr.obj:4", "index 4"],
        ),
        (
            "bom",
            "\u{feff}v 0 0 0\nv 1 0 0\nf 1 2 3\n".to_string(),
            vec!["bom.obj:3", "index 3"],
        ),
        (
            "huge",
            "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n".to_string(),
            vec!["huge.obj:2", "beyond the limit"],
        ),
        (
            "long",
            format!("v 0 0 0\nv 1x{long} 0 0\n"),
            vec!["long.obj:2", "(100002 characters)"],
        ),
        (
            "index",
            format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 {long}\n"),
            vec!["index.obj:4", "characters)"],
        ),
    ] {
        let path = write(dir.path(), &format!("{name}.obj"), &text);
        let run = shadelab_in(
            dir.path(),
            &["render", "--mesh", path.to_str().unwrap(), "-o", "never.png"],
        );
        assert_refused(&run, &names, name);
    }
}

#[test]
fn an_obj_with_a_bom_or_cr_line_endings_loads_every_line() {
    let plain = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    let expected = shadelab::mesh::parse_obj(plain, "plain.obj").unwrap().mesh;
    for (name, text) in [
        ("bom", format!("\u{feff}{plain}")),
        ("cr", plain.replace('\n', "\r")),
        ("crlf", plain.replace('\n', "\r\n")),
        ("bom-cr", format!("\u{feff}{}", plain.replace('\n', "\r"))),
    ] {
        let loaded = shadelab::mesh::parse_obj(&text, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(loaded.mesh, expected, "{name}");
    }
}

#[test]
fn size_flags_name_the_flag_and_share_the_scene_s_limit() {
    for (args, names) in [
        (
            vec!["bench", "--size", "16384"],
            vec!["--size", "16384 × 16384", "8192 × 8192"],
        ),
        (vec!["bench", "--size", "100000"], vec!["--size", "16384"]),
        (vec!["bench", "--size", "0"], vec!["--size"]),
        (vec!["bench", "--size", "big"], vec!["--size", "`big`"]),
        (vec!["bench", "--size", "20000x20"], vec!["--size", "20000 × 20"]),
        (
            vec!["tradeoff", "--size", "20000x20", "-q"],
            vec!["--size", "20000 × 20", "16384"],
        ),
        (
            vec!["tradeoff", "--size", "9000x9000", "-q"],
            vec!["--size", "8192 × 8192"],
        ),
    ] {
        let run = shadelab(&args);
        assert_refused(&run, &names, &args.join(" "));
    }
    let run = shadelab(&["bench", "--size", "48x32", "--frames", "1", "--warmup", "0"]);
    assert_eq!(run.code, 0, "{run:?}");
    assert!(run.stdout.contains("48x32"), "{}", run.stdout);
}

#[test]
fn flag_messages_carry_their_flag_once() {
    for (flag, value, names) in [
        ("--attenuation", "foo", vec!["--attenuation: unknown rule `foo`"]),
        (
            "--attenuation",
            "lecture:-1",
            vec!["--attenuation: attenuation k"],
        ),
        (
            "--attenuation",
            "poly:1,0,1",
            vec!["--attenuation: a directional light has no distance"],
        ),
        ("--ka", "1/0", vec!["--ka: cannot read `1/0`"]),
    ] {
        let run = eval_with(flag, value);
        assert_refused(&run, &names, value);
        assert_eq!(run.stderr.matches(flag).count(), 1, "{}", run.stderr);
    }
}

#[test]
fn outputs_of_other_formats_and_outputs_over_inputs_are_refused_before_any_work() {
    let dir = scratch();
    let run = shadelab_in(dir.path(), &["render", "-o", "out.jpg"]);
    assert_refused(&run, &["--output", "out.jpg", ".png"], "render -o out.jpg");
    let run = shadelab_in(dir.path(), &["render", "--compare", "-o", "compare"]);
    assert_refused(&run, &["--output", ".png"], "render -o without extension");
    assert!(names_in(dir.path()).is_empty(), "{:?}", names_in(dir.path()));

    // analyze X.obj --fix ghost -o X.obj: the input survives
    // a square beside two half-height squares: vertex 7 sits inside the square's right edge
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 0.5 0\nv 1 0.5 0\nv 2 1 0\n\
                f 1 2 3 4\nf 2 5 6 7\nf 7 6 8 3\n";
    let mesh = write(dir.path(), "mesh.obj", text);
    for output in ["mesh.obj", "./mesh.obj"] {
        let args = [
            "analyze",
            "mesh.obj",
            "--t-junctions",
            "--fix",
            "ghost",
            "-o",
            output,
        ];
        let run = shadelab_in(dir.path(), &args);
        assert_refused(&run, &["--output", "input of this command"], output);
        assert_eq!(std::fs::read_to_string(&mesh).unwrap(), text);
    }
    // a scene's mesh is an input too
    write(
        dir.path(),
        "scene.toml",
        "[materials.m]\nkd = 0.5\n[[objects]]\nmesh = \"mesh.obj\"\nmaterial = \"m\"\n",
    );
    let args = [
        "analyze",
        "scene.toml",
        "--t-junctions",
        "--fix",
        "subdivide",
        "-o",
        "mesh.obj",
    ];
    assert_refused(
        &shadelab_in(dir.path(), &args),
        &["input of this command"],
        "the scene's mesh",
    );
    let args = [
        "analyze",
        "mesh.obj",
        "--t-junctions",
        "--fix",
        "ghost",
        "-o",
        "fixed.png",
    ];
    assert_refused(
        &shadelab_in(dir.path(), &args),
        &["--output", ".obj"],
        "analyze -o fixed.png",
    );
    assert_eq!(std::fs::read_to_string(&mesh).unwrap(), text);
    let args = [
        "analyze",
        "mesh.obj",
        "--t-junctions",
        "--fix",
        "ghost",
        "-o",
        "fixed.obj",
    ];
    let run = shadelab_in(dir.path(), &args);
    assert!(run.code == 0 || run.code == 1, "{run:?}");
    assert!(dir.path().join("fixed.obj").exists());
}

/// Runs the binary under an address-space limit of `kilobytes` (`ulimit -v`) in `dir`.
#[cfg(unix)]
fn shadelab_with_memory(dir: &std::path::Path, kilobytes: u64, args: &[&str]) -> Run {
    shadelab_under(dir, &format!("ulimit -v {kilobytes}"), args)
}

#[cfg(unix)]
#[test]
fn renders_that_do_not_fit_in_memory_exit_2_naming_the_size_and_keep_the_old_output() {
    let scratch = crate::common::scratch();
    let old = crate::common::write(scratch.path(), "out.png", "the old output");
    let big = crate::common::write(
        scratch.path(),
        "big.toml",
        &shadelab::scene::DEFAULT_SCENE
            .replacen("width = ", "width = 8192 #", 1)
            .replacen("height = ", "height = 8192 #", 1),
    );
    let big = big.to_str().unwrap();
    // 1 GB of address space: refused before anything is allocated, by the estimate
    for (args, names) in [
        (
            vec!["render", "--compare", "--size", "8192x8192", "-o", "out.png"],
            vec!["--size", "--compare of 8192 × 8192", "available"],
        ),
        (
            vec!["render", "--sixteen-bit", "--size", "8192", "-o", "out.png"],
            vec!["--size", "16-bit render of 8192 × 8192"],
        ),
        (
            vec!["render", big, "--reference", "-o", "out.png"],
            vec!["[image] width/height", "reference of 8192 × 8192"],
        ),
    ] {
        let run = shadelab_with_memory(scratch.path(), 1_000_000, &args);
        assert_refused(&run, &names, &args.join(" "));
    }
    // 120 MB: not even the 8-bit picture fits; whichever refuses, one line and exit 2
    let run = shadelab_with_memory(
        scratch.path(),
        120_000,
        &["render", "--size", "8192", "-o", "out.png"],
    );
    assert_eq!(run.code, 2, "{run:?}");
    assert_eq!(run.stderr.trim().lines().count(), 1, "{run:?}");
    assert!(
        !run.stderr.contains("panicked") && !run.stderr.contains("backtrace"),
        "{run:?}"
    );
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "the old output");
    // and the same render fits in 1 GB (its picture is 200 MB)
    let run = shadelab_with_memory(
        scratch.path(),
        1_000_000,
        &["render", "--size", "8192", "-o", "out.png"],
    );
    assert_eq!(run.code, 0, "{run:?}");
}
