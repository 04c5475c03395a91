//! Exercises as courses write them (issue 11): conventions, OpenGL-style lights, checking as
//! course platforms check, variants, sheets, the PrairieLearn export, and bad input.

use crate::common::{scratch, shadelab, temp_file, write};
use shadelab::exercise::variants::generator::{SplitMix64, fnv1a};
use std::path::Path;
use std::process::{Command, Stdio};

fn check(file: &str, answer: &str) -> crate::common::Run {
    shadelab(&["check", file, "--answer", answer])
}

mod conventions {
    use super::*;

    #[test]
    fn a_textbook_answer_with_n_and_l_as_given_checks_right_under_normalize_false() {
        let run = check("exercises/textbook_unnormalized.toml", "diffuse=1");
        assert_eq!(run.code, 0, "{}", run.stdout);
        assert!(run.stdout.contains("diffuse: 1 is right"), "{}", run.stdout);
    }

    #[test]
    fn the_same_answer_under_the_lectures_normalization_is_diagnosed_as_n_and_l_both_unnormalized() {
        let text = std::fs::read_to_string("exercises/textbook_unnormalized.toml").unwrap();
        let lecture = temp_file(
            "lecture.toml",
            &text.replace("[conventions]\nnormalize = false\n", ""),
        );
        let run = check(&lecture.path, "diffuse=1");
        assert_eq!(run.code, 1, "{}", run.stdout);
        assert!(
            run.stdout
                .contains("diagnosis: matches the diffuse term with N and L both unnormalized"),
            "{}",
            run.stdout
        );
        // a single mistake is preferred where it fits: L alone unnormalized gives 1/2
        let run = check(&lecture.path, "diffuse=0.5");
        assert!(
            run.stdout
                .contains("diagnosis: matches the diffuse term with an unnormalized L"),
            "{}",
            run.stdout
        );
    }

    #[test]
    fn a_clamped_colour_checks_right_under_clamp_true_and_is_a_mistake_without_it() {
        let run = check("exercises/clamped_colour.toml", "diffuse=1, 0.6, 0");
        assert_eq!(run.code, 0, "{}", run.stdout);
        let run = check("exercises/clamped_colour.toml", "diffuse_unclamped=1, 0.6, 0");
        assert_eq!(run.code, 1);
        assert!(
            run.stdout
                .contains("clamped to [0, 1] (the exercise does not clamp colours)"),
            "{}",
            run.stdout
        );
        let run = check("exercises/clamped_colour.toml", "diffuse=1.2, 0.6, 0");
        assert!(
            run.stdout.contains("without clamping the colour to [0, 1]"),
            "{}",
            run.stdout
        );
    }

    #[test]
    fn gouraud_clamps_each_vertex_colour_before_interpolating() {
        let run = shadelab(&["solve", "exercises/clamped_colour.toml"]);
        assert!(
            run.stdout
                .contains("answer: gouraud = (0.73333, 0.40000, 0.00000) (= (11/15, 2/5, 0))"),
            "{}",
            run.stdout
        );
        // interpolating first would give red 0.8
        let run = check("exercises/clamped_colour.toml", "gouraud=0.8, 0.4, 0");
        assert_eq!(run.code, 1);
    }

    #[test]
    fn a_student_who_forgets_the_gate_or_reverses_the_light_is_diagnosed() {
        let gated = "[givens]\nnormal = \"0, 0, 1\"\ncamera = \"0, 0, 4\"\nspecular_model = \"blinn\"\nk_s = 1\nn = 2\n\
                     [[givens.lights]]\ndirection = \"0, 4, -1\"\nI_p = 1\n[[questions]]\nid = \"s\"\nquantity = \"specular\"\n\
                     [[questions]]\nid = \"nl\"\nquantity = \"N·L\"\n";
        let file = temp_file("gate.toml", gated);
        let h_z = {
            let l = glam::DVec3::new(0.0, 4.0, -1.0).normalize();
            (l + glam::DVec3::Z).normalize().z
        };
        let run = check(&file.path, &format!("s={}", h_z * h_z));
        assert!(
            run.stdout
                .contains("without zeroing the specular term where N·L ≤ 0"),
            "{}",
            run.stdout
        );
        let run = check(&file.path, &format!("nl={}", 1.0 / 17f64.sqrt()));
        assert!(
            run.stdout.contains("light's direction read the other way"),
            "{}",
            run.stdout
        );
    }

    #[test]
    fn two_sided_lighting_flips_the_normal_towards_the_viewer() {
        let run = shadelab(&["solve", "exercises/two_sided.toml"]);
        assert_eq!(run.code, 0);
        assert!(
            run.stdout
                .contains("two-sided: N·V < 0, so N is flipped towards the viewer"),
            "{}",
            run.stdout
        );
        assert!(
            run.stdout.contains("answer: back_facing = true"),
            "{}",
            run.stdout
        );
        let run = check("exercises/two_sided.toml", "back_facing=yes");
        assert_eq!(run.code, 0, "{}", run.stdout);
        let run = check("exercises/two_sided.toml", "total=0.1");
        assert!(
            run.stdout.contains("without flipping N towards the viewer"),
            "{}",
            run.stdout
        );
    }

    #[test]
    fn normals_go_through_the_inverse_transpose_and_the_step_is_shown() {
        let run = shadelab(&["solve", "exercises/transformed_normal.toml"]);
        assert!(
            run.stdout.contains(
                "normal matrix (M⁻¹)ᵀ of its upper 3×3 (rows) = [[1/2, 0, 0], [0, 1, 0], [0, 0, 1]]"
            ),
            "{}",
            run.stdout
        );
        let wrong = 1.0 / 5f64.sqrt(); // M n = (2, 1, 0)/√5: N·L = 1/√5
        let run = check("exercises/transformed_normal.toml", &format!("diffuse={wrong}"));
        assert!(
            run.stdout
                .contains("normals transformed by the model matrix M instead of its inverse transpose"),
            "{}",
            run.stdout
        );
    }
}

mod bundled_courses {
    use super::*;

    /// Every new bundled exercise solves, and each of the answers the author gave agrees.
    #[test]
    fn the_course_exercises_are_bundled_and_every_expected_answer_agrees() {
        let files = [
            "textbook_unnormalized",
            "opengl_lighting",
            "autograder_blinn_phong",
            "two_sided",
            "clamped_colour",
            "transformed_normal",
            "per_vertex_colours",
            "variants/exercise1_variants",
        ];
        for name in files {
            let path = format!("exercises/{name}.toml");
            assert!(
                shadelab::exercise::bundled::BUNDLED
                    .iter()
                    .any(|(p, _)| *p == path),
                "{path} is not bundled"
            );
            let run = shadelab(&["solve", &path, "--json"]);
            assert_eq!(run.code, 0, "{path}: {}", run.stderr);
            let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
            assert!(
                v["source"].as_str().is_some_and(|s| !s.is_empty()),
                "{path} states no source"
            );
            for s in v["solutions"].as_array().unwrap() {
                // the course files state the published answer of every question; the
                // variants' numbers change with the seed, so that file states none
                if name.starts_with("variants/") {
                    assert_eq!(
                        s["expected_agrees"],
                        serde_json::Value::Null,
                        "{path}: {}",
                        s["id"]
                    );
                } else {
                    assert_eq!(
                        s["expected_agrees"], true,
                        "{path}: {} has no expected answer or disagrees",
                        s["id"]
                    );
                }
            }
        }
    }

    #[test]
    fn the_opengl_file_lights_inside_the_cone_and_not_outside_with_quadratic_attenuation() {
        let run = shadelab(&["solve", "exercises/opengl_lighting.toml"]);
        for line in [
            "answer: attenuation = 0.50000 (= 1/2)",
            "answer: spot_inside = 0.80000 (= 4/5)",
            "answer: spot_outside = 0.00000",
            "(inside the cone)",
            "(outside the cone)",
            "La = 1/10, Ld = 4/5, Ls = 1/2",
            "f_att = 1/(c1 + c2 d + c3 d²)",
        ] {
            assert!(run.stdout.contains(line), "{line}:\n{}", run.stdout);
        }
    }

    #[test]
    fn the_autograder_file_gives_a_highlight_behind_the_surface_without_the_gate() {
        let run = shadelab(&["solve", "exercises/autograder_blinn_phong.toml"]);
        assert!(
            run.stdout
                .contains("(not gated: N·L ≤ 0 still gives a highlight)"),
            "{}",
            run.stdout
        );
        assert!(run.stdout.contains("answer: total = 1.00000"), "{}", run.stdout);
    }

    #[test]
    fn per_vertex_colours_light_each_vertex_and_interpolate_for_phong() {
        let run = shadelab(&["solve", "exercises/per_vertex_colours.toml"]);
        assert!(
            run.stdout
                .contains("answer: gouraud = (0.17678, 0.17678, 0.35355) (= (√2/8, √2/8, √2/4))"),
            "{}",
            run.stdout
        );
        assert!(
            run.stdout
                .contains("k_d at P = Σ w_i k_d,i = (0.25000, 0.25000, 0.50000)"),
            "{}",
            run.stdout
        );
    }
}

mod checking {
    use super::*;

    #[test]
    fn two_significant_figures_accept_0_35_for_root_2_over_4() {
        let run = check("exercises/textbook_unnormalized.toml", "diffuse_normalized=0.35");
        assert_eq!(run.code, 0, "{}", run.stdout);
        assert!(
            run.stdout.contains("tolerance 2 significant figures"),
            "{}",
            run.stdout
        );
        let run = check("exercises/textbook_unnormalized.toml", "diffuse_normalized=0.36");
        assert_eq!(run.code, 1, "{}", run.stdout);
        let run = check(
            "exercises/textbook_unnormalized.toml",
            "diffuse_normalized_2dp=0.35",
        );
        assert_eq!(run.code, 0, "{}", run.stdout);
    }
}

/// `shadelab variant FILE --seed SEED --json` as JSON.
fn variant_json(file: &str, seed: &str) -> serde_json::Value {
    let run = shadelab(&["variant", file, "--seed", seed, "--json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    serde_json::from_str(&run.stdout).unwrap()
}

/// `variant | solve --json`, through a pipe as a user types it.
fn solve_variant(file: &str, seed: u64) -> serde_json::Value {
    let variant = shadelab(&["variant", file, "--seed", &seed.to_string()]);
    assert_eq!(variant.code, 0, "{}", variant.stderr);
    let mut child = Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(["solve", "-", "--json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(variant.stdout.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    serde_json::from_slice(&out.stdout).unwrap()
}

const VARIANTS: &str = "exercises/variants/exercise1_variants.toml";

mod variants {
    use super::*;

    #[test]
    fn a_seed_gives_the_same_exercise_every_time_and_seeds_differ() {
        let a = shadelab(&["variant", VARIANTS, "--seed", "42"]);
        let b = shadelab(&["variant", VARIANTS, "--seed", "42"]);
        assert_eq!(a.code, 0, "{}", a.stderr);
        assert_eq!(a.stdout, b.stdout);
        let values: Vec<serde_json::Value> = (0..12)
            .map(|s| variant_json(VARIANTS, &s.to_string())["values"].clone())
            .collect();
        let distinct: std::collections::HashSet<String> = values.iter().map(|v| v.to_string()).collect();
        assert!(distinct.len() >= 8, "{distinct:?}");
    }

    /// The documented generator, written again here: sorted keys, SplitMix64, rejection.
    #[test]
    fn the_values_drawn_follow_the_documented_generator() {
        let directions = [
            "\"1, 1, 0\"",
            "\"1, 2, 0\"",
            "\"2, 1, 0\"",
            "\"1, 3, 0\"",
            "\"1, 1, 1\"",
            "\"-1, 2, 0\"",
        ];
        let k_d = ["0.5", "0.6", "0.7", "0.8", "0.9", "1.0"];
        let k_s = ["0.5", "0.8", "1"];
        let n = ["2", "3", "4", "8"];
        for seed in [0u64, 1, 7, 42, 12345] {
            // keys sorted: k_d, k_s, lights.1.direction, n; the first draw passes `require`
            // for these seeds unless the direction is (-1, 2, 0) with V·R ≤ 0 (never: V·R > 0
            // there too), so one draw is expected
            let mut g = SplitMix64::new(seed);
            let below = |g: &mut SplitMix64, count: u64| {
                let t = count.wrapping_neg() % count;
                loop {
                    let x = g.next_u64();
                    if x >= t {
                        return (x % count) as usize;
                    }
                }
            };
            let expected = [
                k_d[below(&mut g, 6)],
                k_s[below(&mut g, 3)],
                directions[below(&mut g, 6)],
                n[below(&mut g, 4)],
            ];
            let v = variant_json(VARIANTS, &seed.to_string());
            assert_eq!(v["attempts"], 1, "seed {seed}");
            let values = &v["values"];
            let got = [
                &values["k_d"],
                &values["k_s"],
                &values["lights.1.direction"],
                &values["n"],
            ]
            .map(|x| x.as_str().unwrap().to_string());
            assert_eq!(got, expected.map(String::from), "seed {seed}");
        }
    }

    #[test]
    fn a_name_as_seed_is_its_fnv1a_hash() {
        let by_name = variant_json(VARIANTS, "ada");
        let by_number = variant_json(VARIANTS, &fnv1a("ada").to_string());
        assert_eq!(by_name["exercise"], by_number["exercise"]);
    }

    #[test]
    fn a_variant_is_an_exercise_that_solve_and_check_accept() {
        let solved = solve_variant(VARIANTS, 7);
        let specular = &solved["solutions"][1];
        assert_eq!(specular["id"], "specular");
        let value = specular["value"][0].as_f64().unwrap();
        let dir = scratch();
        let text = shadelab(&["variant", VARIANTS, "--seed", "7"]).stdout;
        let file = write(dir.path(), "seven.toml", &text);
        let run = shadelab(&[
            "check",
            file.to_str().unwrap(),
            "--answer",
            &format!("specular={value}"),
        ]);
        assert_eq!(run.code, 0, "{}", run.stdout);
    }

    #[test]
    fn requirements_keep_degenerate_variants_out() {
        for seed in 0..40 {
            let solved = solve_variant(VARIANTS, seed);
            let specular = solved["solutions"][1]["value"][0].as_f64().unwrap();
            assert!(specular > 0.0, "seed {seed}: a zero highlight");
        }
    }
}

mod grading {
    use super::*;

    fn answers(seed: u64) -> Vec<String> {
        let solved = solve_variant(VARIANTS, seed);
        solved["solutions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["value"][0].as_f64().unwrap().to_string())
            .collect()
    }

    #[test]
    fn grade_with_a_seed_column_scores_each_student_against_their_own_numbers() {
        let (ada, bob) = (answers(3), answers(11));
        assert_ne!(ada, bob);
        let csv = format!(
            "student,seed,diffuse,specular,specular_moved_camera\nada,3,{}\nbob,11,{}\ncleo,3,{}\n",
            ada.join(","),
            bob.join(","),
            bob.join(",")
        );
        let file = temp_file("class.csv", &csv);
        let run = shadelab(&["grade", VARIANTS, &file.path, "--json"]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        let score = |i: usize| v["students"][i]["score"].as_u64().unwrap();
        assert_eq!((score(0), score(1)), (3, 3), "{v}");
        assert!(score(2) < 3, "cleo answered with bob's numbers: {v}");
        assert_eq!(v["students"][0]["seed"], 3);
    }

    #[test]
    fn seeds_may_come_from_the_students_names() {
        let ada = answers(fnv1a("ada"));
        let csv = format!(
            "student,diffuse,specular,specular_moved_camera\nada,{}\n",
            ada.join(",")
        );
        let file = temp_file("named.csv", &csv);
        let run = shadelab(&["grade", VARIANTS, &file.path, "--seed-from", "student"]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(
            run.stdout.contains("1 students, mean score 3.00/3"),
            "{}",
            run.stdout
        );
        // without a seed column or --seed-from, an exercise with variants cannot be graded
        let run = shadelab(&["grade", VARIANTS, &file.path]);
        assert_eq!(run.code, 2);
        assert!(run.stderr.contains("add a `seed` column"), "{}", run.stderr);
    }

    #[test]
    fn a_csv_with_a_byte_order_mark_has_its_student_column() {
        let file = temp_file("bom.csv", "\u{feff}student,diffuse\nann,sqrt(2)/2\n");
        let run = shadelab(&["grade", "exercises/exercise1.toml", &file.path]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(
            run.stdout.contains("1 students, mean score 1.00/1"),
            "{}",
            run.stdout
        );
        // ... with Windows line endings too, as a spreadsheet saves it
        let file = temp_file(
            "bom-crlf.csv",
            "\u{feff}student,diffuse\r\nann,sqrt(2)/2\r\nbo,1\r\n",
        );
        let run = shadelab(&["grade", "exercises/exercise1.toml", &file.path]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(
            run.stdout.contains("2 students, mean score 0.50/1"),
            "{}",
            run.stdout
        );
    }

    #[test]
    fn an_exercise_and_an_answers_file_with_a_byte_order_mark_keep_their_first_line() {
        let dir = scratch();
        let text = std::fs::read_to_string("exercises/exercise1.toml").unwrap();
        let from_givens = &text[text.find("[givens]").unwrap()..];
        let exercise = write(dir.path(), "bom.toml", &format!("\u{feff}{from_givens}"));
        // the first line of each is what a dropped line would lose
        let answers = write(dir.path(), "answers.toml", "\u{feff}diffuse = \"sqrt(2)/2\"\n");
        let run = shadelab(&[
            "check",
            exercise.to_str().unwrap(),
            "--answers",
            answers.to_str().unwrap(),
        ]);
        assert_eq!(run.code, 0, "{}{}", run.stdout, run.stderr);
        assert!(run.stdout.contains("diffuse: "), "{}", run.stdout);
        assert!(run.stdout.contains("is right"), "{}", run.stdout);
    }
}

mod sheets {
    use super::*;

    #[test]
    fn a_sheet_per_student_and_an_answer_key_that_grades_full_marks() {
        let dir = scratch();
        let roster = write(
            dir.path(),
            "roster.csv",
            "student,seed\nAda Lovelace,5\nbob,\n\"Doe, J.\",9\n",
        );
        let out = dir.path().join("sheets");
        let run = shadelab(&[
            "sheet",
            VARIANTS,
            "--roster",
            roster.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let ada = std::fs::read_to_string(out.join("Ada_Lovelace.md")).unwrap();
        assert!(
            ada.contains("**Student:** Ada Lovelace · **variant:** seed 5"),
            "{ada}"
        );
        let seed5 = variant_json(VARIANTS, "5")["values"]["k_d"]
            .as_str()
            .unwrap()
            .to_string();
        assert!(ada.contains(&format!("| `k_d` | `{seed5}` |")), "{ada}");
        assert!(out.join("bob.md").exists() && out.join("Doe__J_.md").exists());
        let key = out.join("answers.csv");
        let run = shadelab(&["grade", VARIANTS, key.to_str().unwrap()]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(
            run.stdout.contains("3 students, mean score 3.00/3 (100%)"),
            "{}",
            run.stdout
        );
        let run = shadelab(&[
            "sheet",
            VARIANTS,
            "--roster",
            roster.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--format",
            "html",
        ]);
        assert_eq!(run.code, 0);
        assert!(
            std::fs::read_to_string(out.join("bob.html"))
                .unwrap()
                .starts_with("<!DOCTYPE html>")
        );
    }
}

mod prairielearn {
    use super::*;

    const HARNESS: &str = r#"
import importlib.util, json, random, sys
spec = importlib.util.spec_from_file_location("server", sys.argv[1])
server = importlib.util.module_from_spec(spec)
spec.loader.exec_module(server)
out = []
for seed in range(int(sys.argv[2])):
    random.seed(seed)
    data = {"params": {}, "correct_answers": {}, "variant_seed": seed}
    server.generate(data)
    out.append(data)
print(json.dumps(out))
"#;

    fn export(file: &str, dir: &Path, variants: &str) -> crate::common::Run {
        shadelab(&[
            "export",
            "prairielearn",
            file,
            "-o",
            dir.to_str().unwrap(),
            "--variants",
            variants,
        ])
    }

    /// `generate(data)` of the exported `server.py` for seeds `0..count`, each `data` as
    /// JSON; `None` (said on stdout) where python3 is not installed.
    fn generate(dir: &Path, count: usize) -> Option<Vec<serde_json::Value>> {
        let Ok(python) = Command::new("python3")
            .arg("-c")
            .arg(HARNESS)
            .arg(dir.join("server.py"))
            .arg(count.to_string())
            .output()
        else {
            println!("python3 is not installed: the PrairieLearn export's server.py was not run");
            return None;
        };
        assert!(
            python.status.success(),
            "{}",
            String::from_utf8_lossy(&python.stderr)
        );
        Some(serde_json::from_slice(&python.stdout).unwrap())
    }

    #[test]
    fn server_py_reproduces_solves_answers_for_20_seeds() {
        let dir = scratch();
        let run = export(VARIANTS, dir.path(), "8");
        assert_eq!(run.code, 0, "{}", run.stderr);
        let Some(generated) = generate(dir.path(), 20) else {
            return;
        };
        assert_eq!(generated.len(), 20);
        let mut seeds = std::collections::HashSet::new();
        for data in &generated {
            let seed = data["params"]["shadelab_seed"].as_u64().unwrap();
            seeds.insert(seed);
            let solved = solve_variant(VARIANTS, seed);
            for s in solved["solutions"].as_array().unwrap() {
                let id = s["id"].as_str().unwrap();
                let ours = &data["correct_answers"][id];
                let value: Vec<f64> = s["value"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect();
                // the colours of this file are grey: asked, and answered, as one number
                assert_eq!(ours.as_f64(), Some(value[0]), "seed {seed}, {id}");
                assert!(value.iter().all(|c| *c == value[0]));
            }
            let k_d = variant_json(VARIANTS, &seed.to_string())["values"]["k_d"].clone();
            assert_eq!(data["params"]["given_k_d"], k_d, "seed {seed}");
        }
        assert!(seeds.len() > 1, "generate() always picked the same variant");
    }

    #[test]
    fn vectors_are_1_by_3_ndarrays_and_yes_no_answers_pick_the_choice() {
        let dir = scratch();
        assert_eq!(export("exercises/two_sided.toml", dir.path(), "1").code, 0);
        let Some(generated) = generate(dir.path(), 1) else {
            return;
        };
        let normal = &generated[0]["correct_answers"]["normal"];
        assert_eq!(normal["_type"], "ndarray");
        assert_eq!(normal["_value"], serde_json::json!([[0.0, 0.0, -1.0]]));
        assert_eq!(generated[0]["params"]["back_facing_true"], "true");
        assert_eq!(generated[0]["params"]["back_facing_false"], "false");
        assert!(
            generated[0]["correct_answers"].get("back_facing").is_none(),
            "pl-multiple-choice sets its own"
        );
    }

    #[test]
    fn question_html_has_an_input_per_question_with_the_tolerance_mapped() {
        let dir = scratch();
        let run = export("exercises/textbook_unnormalized.toml", dir.path(), "1");
        assert_eq!(run.code, 0, "{}", run.stderr);
        let html = std::fs::read_to_string(dir.path().join("question.html")).unwrap();
        for element in [
            "<pl-number-input answers-name=\"n_dot_l\" comparison=\"relabs\" rtol=\"0.01\" atol=\"0.00000001\"",
            // a colour grey in every variant is asked as one number
            "<pl-number-input answers-name=\"diffuse\" comparison=\"relabs\"",
            "<pl-number-input answers-name=\"diffuse_normalized\" comparison=\"sigfig\" digits=\"2\"",
            "<pl-number-input answers-name=\"diffuse_normalized_2dp\" comparison=\"decdig\" digits=\"2\"",
            "{{params.given_k_d}}",
        ] {
            assert!(html.contains(element), "{element}:\n{html}");
        }
        let dir = scratch();
        assert_eq!(export("exercises/two_sided.toml", dir.path(), "1").code, 0);
        let html = std::fs::read_to_string(dir.path().join("question.html")).unwrap();
        assert!(
            html.contains("<pl-multiple-choice answers-name=\"back_facing\""),
            "{html}"
        );
        assert!(
            html.contains("<pl-matrix-component-input answers-name=\"normal\" rows=\"1\" columns=\"3\""),
            "{html}"
        );
        let info: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.path().join("info.json")).unwrap()).unwrap();
        assert_eq!(info["type"], "v3");
        assert_eq!(info["uuid"].as_str().unwrap().len(), 36);
    }
}

mod bad_input {
    use super::*;

    /// Runs `args` on `text` written as `name`; asserts exit 2 and one line on stderr naming
    /// the file, a line and `key`; returns it.
    fn fails(name: &str, text: &str, args: &[&str], key: &str) -> String {
        let file = temp_file(name, text);
        let mut all = vec![args[0], file.path.as_str()];
        all.extend(&args[1..]);
        let run = shadelab(&all);
        assert_eq!(run.code, 2, "{}{}", run.stdout, run.stderr);
        assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
        let line = run.stderr.trim();
        assert_eq!(line.lines().count(), 1, "{line}");
        assert!(line.contains(&format!("{}:", file.path)), "no file: {line}");
        assert!(line.contains(key), "no {key}: {line}");
        let after = &line[line.find(&file.path).unwrap() + file.path.len()..];
        assert!(
            after.starts_with(':') && after[1..].starts_with(|c: char| c.is_ascii_digit()),
            "no line: {line}"
        );
        line.to_string()
    }

    const BASE: &str = "[givens]\nnormal = \"0, 1, 0\"\nk_d = 1\n[[givens.lights]]\ndirection = \"1, 1, 0\"\nI_p = 1\n\
                        [[questions]]\nid = \"d\"\nquantity = \"diffuse\"\n";

    #[test]
    fn a_convention_with_an_unknown_value() {
        let text = format!("[conventions]\nlight_direction = \"sideways\"\n{BASE}");
        let line = fails("c.toml", &text, &["solve"], "conventions.light_direction");
        assert!(line.contains("\"to_light\" or \"from_light\""), "{line}");
        let text = format!("[conventions]\nclamp = \"yes\"\n{BASE}");
        fails("c2.toml", &text, &["solve"], "conventions.clamp");
        let text = format!("[conventions]\nshading = true\n{BASE}");
        fails("c3.toml", &text, &["solve"], "shading");
        // per question too, named by the question's key
        let text = format!("{BASE}conventions = {{ face_normal = \"mean\" }}\n");
        let line = fails("c4.toml", &text, &["solve"], "conventions.face_normal");
        assert!(line.contains("questions[1] (id = d)"), "{line}");
        assert!(line.contains("\"geometric\" or \"vertex_average\""), "{line}");
    }

    #[test]
    fn a_variant_range_that_is_empty() {
        let text = format!("[variants]\nk_d = {{ range = [1, 0.5], step = 0.1 }}\n{BASE}");
        let line = fails("v.toml", &text, &["variant", "--seed", "1"], "variants.k_d.range");
        assert!(line.contains("empty"), "{line}");
    }

    #[test]
    fn a_require_that_no_variant_meets() {
        let text = format!("[variants]\nk_d = {{ choose = [1, 2] }}\nrequire = [\"d > 5\"]\n{BASE}");
        let line = fails("r.toml", &text, &["variant", "--seed", "1"], "variants.require");
        assert!(line.contains("no variant meets [d > 5] in 1000 draws"), "{line}");
    }

    #[test]
    fn a_model_matrix_that_is_singular() {
        let text = BASE.replace(
            "k_d = 1\n",
            "k_d = 1\nmodel = [\"1, 2, 0, 0\", \"2, 4, 0, 0\", \"0, 0, 1, 0\", \"0, 0, 0, 1\"]\n",
        );
        let line = fails("m.toml", &text, &["solve"], "givens.model");
        assert!(line.contains("singular"), "{line}");
    }

    #[test]
    fn a_spot_cutoff_outside_0_to_90_degrees_or_180() {
        let text = BASE.replace(
            "direction = \"1, 1, 0\"\n",
            "position = \"0, 2, 0\"\nspot = { direction = \"0, -1, 0\", cutoff = \"120deg\" }\n",
        );
        let line = fails("s.toml", &text, &["solve"], "givens.lights[1].spot.cutoff");
        assert!(line.contains("[0°, 90°]"), "{line}");
        // the neighbours: just past either end is refused, the ends and 180° are OpenGL's
        let spot = |cutoff: &str| {
            BASE.replace(
                "direction = \"1, 1, 0\"\n",
                &format!(
                    "position = \"0, 2, 0\"\nspot = {{ direction = \"0, -1, 0\", cutoff = \"{cutoff}\" }}\n"
                ),
            )
        };
        for (i, cutoff) in ["-1deg", "90.5deg", "179deg", "181deg", "3.2"].iter().enumerate() {
            fails(
                &format!("s{i}.toml"),
                &spot(cutoff),
                &["solve"],
                "givens.lights[1].spot.cutoff",
            );
        }
        for cutoff in ["0deg", "90deg", "180deg", "pi/2"] {
            let file = temp_file("spot.toml", &spot(cutoff));
            let run = shadelab(&["solve", &file.path]);
            assert_eq!(run.code, 0, "{cutoff}: {}", run.stderr);
        }
    }

    #[test]
    fn type_errors_name_the_key_not_the_parsers_words() {
        let line = fails(
            "t.toml",
            &BASE.replace("k_d = 1", "k_d = { a = 1 }"),
            &["solve"],
            "givens.k_d",
        );
        assert!(!line.contains("untagged"), "{line}");
        let line = fails(
            "id.toml",
            &BASE.replace("id = \"d\"\n", ""),
            &["solve"],
            "questions[1].id",
        );
        assert!(line.contains("missing"), "{line}");
    }

    #[test]
    fn long_inputs_are_cut_when_echoed() {
        let long = "1+".repeat(20_000) + "x";
        let text = BASE.replace("k_d = 1", &format!("k_d = \"{long}\""));
        let line = fails("long.toml", &text, &["solve"], "givens.k_d");
        assert!(line.len() < 400, "{} characters", line.len());
    }
}
