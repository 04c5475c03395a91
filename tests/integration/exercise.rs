//! Integration tests of the exercise solver and answer checker: the library's functions and
//! the `shadelab` binary's `solve`, `check`, `grade` and main job (exit codes and messages).

use crate::common::{self, temp_file};

/// Runs the binary in the repository's root; returns (exit code, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let r = common::shadelab(args);
    (r.code, r.stdout, r.stderr)
}

mod acceptance {
    use super::run;

    #[test]
    fn solve_exercise1_shows_the_three_answers_with_their_closed_forms() {
        let (code, out, _) = run(&["solve", "exercises/exercise1.toml"]);
        assert_eq!(code, 0);
        assert!(out.contains("answer: diffuse = 0.70711 (= √2/2)"), "{out}");
        assert!(out.contains("answer: specular = 0.50000 (= 1/2)"), "{out}");
        assert!(
            out.contains("answer: specular_moved_camera = 0.37500 (= 3/8)"),
            "{out}"
        );
    }

    #[test]
    fn solve_exercise1_text_is_stable() {
        let (_, out, _) = run(&["solve", "exercises/exercise1.toml"]);
        insta::assert_snapshot!("solve_exercise1", out);
    }

    #[test]
    fn check_exercise1_right_answers_exit_0() {
        let (code, out, _) = run(&[
            "check",
            "exercises/exercise1.toml",
            "--answer",
            "diffuse=sqrt(2)/2",
            "--answer",
            "specular=0.5",
            "--answer",
            "specular_moved_camera=3/8",
        ]);
        assert_eq!(code, 0, "{out}");
        assert!(out.contains("3/3 right"), "{out}");
        assert!(out.contains("tolerance relative 1e-2, absolute 1e-8"), "{out}");
    }

    #[test]
    fn check_exercise1_a_wrong_diffuse_exits_1() {
        let (code, out, _) = run(&["check", "exercises/exercise1.toml", "--answer", "diffuse=0.8"]);
        assert_eq!(code, 1, "{out}");
        assert!(out.contains("diffuse: 0.8 is wrong"), "{out}");
    }

    #[test]
    fn check_reads_an_answers_file_and_reports_json() {
        let answers = super::temp_file("answers1.toml", "diffuse = \"√2/2\"\nspecular = 0.70711\n");
        let answers = answers.path.as_str();
        let (code, out, _) = run(&[
            "check",
            "exercises/exercise1.toml",
            "--answers",
            answers,
            "--json",
        ]);
        assert_eq!(code, 1, "{out}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["right"], 1);
        assert_eq!(v["verdicts"][1]["diagnoses"][0]["mistake"], "no_exponent");
    }

    #[test]
    fn solve_json_carries_values_closed_forms_and_steps() {
        let (code, out, _) = run(&["solve", "exercises/exercise1.toml", "--json"]);
        assert_eq!(code, 0);
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let s = &v["solutions"][2];
        assert_eq!(s["id"], "specular_moved_camera");
        assert!(
            (s["value"][0].as_f64().unwrap() - 0.375).abs() < 1e-12,
            "a colour is [r, g, b]"
        );
        assert_eq!(s["closed_form"], "3/8");
        assert!(
            s["steps"]
                .as_array()
                .unwrap()
                .iter()
                .any(|st| st["label"] == "V·R")
        );
    }

    #[test]
    fn the_main_job_solves_every_bundled_exercise() {
        // In a folder of its own: the main job needs no files and writes out/compare.png there.
        let scratch = crate::common::scratch();
        let run = crate::common::shadelab_in(scratch.path(), &[] as &[&str]);
        let (code, out) = (run.code, run.stdout);
        assert!(scratch.path().join("out/compare.png").exists());
        assert_eq!(code, 0, "{out}");
        for (path, _) in shadelab::exercise::bundled::BUNDLED {
            assert!(out.contains(path), "{path} missing from:\n{out}");
        }
        assert!(out.contains("diffuse = 0.70711 (= √2/2)"), "{out}");
    }
}

mod bundled {
    use shadelab::exercise::{Quantity, bundled, solve};

    #[test]
    fn every_bundled_exercise_solves_and_agrees_with_its_expected_answers() {
        let exercises = bundled::all().unwrap();
        assert!(exercises.len() >= 9);
        for e in &exercises {
            let s = solve(e).unwrap();
            for sol in &s.solutions {
                assert_ne!(sol.expected_agrees, Some(false), "{}: {}", e.path, sol.id);
            }
        }
    }

    #[test]
    fn the_bundled_exercises_ask_every_kind_of_quantity_the_lecture_uses() {
        let asked: Vec<Quantity> = bundled::all()
            .unwrap()
            .iter()
            .flat_map(|e| e.questions.iter().map(|q| q.quantity).collect::<Vec<_>>())
            .collect();
        for q in [
            Quantity::Ambient,
            Quantity::Diffuse,
            Quantity::Specular,
            Quantity::Total,
            Quantity::NDotL,
            Quantity::Reflection,
            Quantity::VDotR,
            Quantity::HalfVector,
            Quantity::NDotH,
            Quantity::Attenuation,
            Quantity::VertexNormal,
            Quantity::Barycentric,
            Quantity::Gouraud,
            Quantity::PhongNormal,
            Quantity::PhongShaded,
            Quantity::Flat,
            Quantity::FaceNormal,
        ] {
            assert!(asked.contains(&q), "{q:?} is not asked");
        }
    }

    #[test]
    fn gouraud_and_phong_differ_at_the_highlight_of_the_triangle_exercise() {
        let (_, out, _) = super::run(&["solve", "exercises/triangle_shading.toml"]);
        assert!(
            out.contains("answer: gouraud = 0.81213 (= 3/5 + 3√2/20)"),
            "{out}"
        );
        assert!(out.contains("answer: phong = 1.10000 (= 11/10)"), "{out}");
        assert!(out.contains("along the edges, then across the scanline"), "{out}");
    }
}

mod diagnosis {
    use super::{run, temp_file};
    use glam::DVec3;

    /// An exercise written for this test in the documented format, not a bundled one.
    const MINE: &str = r#"
title = "A test's own exercise"
[givens]
normal = [0, 0, 1]
camera = "0, 1, 3"
k_s = 0.8
n = 5
[[givens.lights]]
direction = "1, 0, 2"
I_p = 1
[[questions]]
id = "spec"
quantity = "specular"
[[questions]]
id = "vr"
quantity = "V·R"
"#;

    /// The specular term by hand, with or without normalizing V, with an exponent.
    fn specular(normalize_v: bool, exponent: f64) -> f64 {
        let n = DVec3::Z;
        let l = DVec3::new(1.0, 0.0, 2.0).normalize();
        let raw_v = DVec3::new(0.0, 1.0, 3.0);
        let v = if normalize_v { raw_v.normalize() } else { raw_v };
        let r = 2.0 * n.dot(l) * n - l;
        0.8 * v.dot(r).powf(exponent)
    }

    fn check(answer: &str) -> (i32, String) {
        let file = temp_file("mine.toml", MINE);
        let (code, out, _) = run(&["check", &file.path, "--answer", answer]);
        (code, out)
    }

    #[test]
    fn an_unnormalized_v_is_diagnosed() {
        let (code, out) = check(&format!("spec={}", specular(false, 5.0)));
        assert_eq!(code, 1);
        assert!(
            out.contains("diagnosis: matches the specular term with an unnormalized V"),
            "{out}"
        );
    }

    #[test]
    fn a_missing_exponent_is_diagnosed() {
        let (_, out) = check(&format!("spec={}", specular(true, 1.0)));
        assert!(
            out.contains("diagnosis: matches cos α instead of cos^n α"),
            "{out}"
        );
    }

    #[test]
    fn blinn_instead_of_phong_is_diagnosed() {
        let (l, v) = (
            DVec3::new(1.0, 0.0, 2.0).normalize(),
            DVec3::new(0.0, 1.0, 3.0).normalize(),
        );
        let n_dot_h = DVec3::Z.dot((l + v).normalize());
        let (_, out) = check(&format!("vr={n_dot_h}"));
        assert!(
            out.contains("diagnosis: matches N·H (Blinn) instead of V·R"),
            "{out}"
        );
        let (_, out) = check(&format!("spec={}", 0.8 * n_dot_h.powi(5)));
        assert!(out.contains("with N·H (Blinn) instead of V·R"), "{out}");
    }

    #[test]
    fn a_right_answer_gets_no_diagnosis_and_an_unexplained_one_says_so() {
        let (code, out) = check(&format!("spec={}", specular(true, 5.0)));
        assert_eq!(code, 0, "{out}");
        assert!(!out.contains("diagnosis"), "{out}");
        let (_, out) = check("spec=0.123");
        assert!(out.contains("no known mistake gives this answer"), "{out}");
    }

    #[test]
    fn interpolation_mistakes_are_diagnosed_on_the_triangle_exercise() {
        let cases = [
            (
                "phong=0.81213",
                "Gouraud shading (colours interpolated) instead of Phong",
            ),
            (
                "gouraud=1.1",
                "Phong shading (normals interpolated) instead of Gouraud",
            ),
            ("phong_normal=0,0,0.85355", "interpolated normal not renormalized"),
            (
                "gouraud=0.71618",
                "averaged equally instead of weighted by barycentric",
            ),
        ];
        for (answer, expected) in cases {
            let (code, out, _) = run(&["check", "exercises/triangle_shading.toml", "--answer", answer]);
            assert_eq!(code, 1, "{answer}: {out}");
            assert!(out.contains(expected), "{answer}: {out}");
        }
    }

    #[test]
    fn lighting_mistakes_are_diagnosed_on_the_bundled_exercises() {
        let cases = [
            (
                "exercises/behind_and_grazing.toml",
                "behind_diffuse=-0.56569",
                "without the max(0, ·) clamp",
            ),
            (
                "exercises/behind_and_grazing.toml",
                "low_diffuse=0",
                "degrees taken as radians",
            ),
            (
                "exercises/attenuation.toml",
                "diffuse=2.16",
                "attenuation left out",
            ),
            (
                "exercises/attenuation.toml",
                "diffuse=0.45",
                "light's position used as its direction",
            ),
            (
                "exercises/several_lights.toml",
                "total=1.02426",
                "ambient term left out",
            ),
            (
                "exercises/vertex_normal.toml",
                "corner=1,1,1",
                "not divided by |Σ N_i|",
            ),
        ];
        for (file, answer, expected) in cases {
            let (code, out, _) = run(&["check", file, "--answer", answer]);
            assert_eq!(code, 1, "{answer}: {out}");
            assert!(out.contains(expected), "{answer}: {out}");
        }
    }
}

mod bad_input {
    use super::{run, temp_file};

    /// Runs `solve` on `text`; asserts exit 2, nothing on stdout; returns the message.
    fn solve_fails(name: &str, text: &str) -> String {
        let file = temp_file(name, text);
        let (code, out, err) = run(&["solve", &file.path]);
        assert_eq!(code, 2, "{out}{err}");
        assert!(out.is_empty(), "printed as if it were an answer: {out}");
        assert!(err.contains(&file.path), "the message names the file: {err}");
        assert!(!err.contains("panicked"), "{err}");
        err
    }

    const HEAD: &str =
        "[givens]\nnormal = \"0, 1, 0\"\nk_d = 1\n[[givens.lights]]\ndirection = \"1, 1, 0\"\nI_p = 1\n";

    #[test]
    fn malformed_toml_is_reported_at_its_line() {
        let err = solve_fails("malformed.toml", "[givens]\nk_d = = 1\n");
        assert!(err.contains("malformed.toml:2:"), "{err}");
    }

    #[test]
    fn a_question_id_used_twice_is_reported_at_its_second_use() {
        let err = solve_fails(
            "twice.toml",
            &format!(
                "{HEAD}[[questions]]\nid = \"a\"\nquantity = \"diffuse\"\n[[questions]]\nid = \"b\"\nquantity = \"N·L\"\n\
                 [[questions]]\nid = \"a\"\nquantity = \"N·L\"\n"
            ),
        );
        assert!(err.contains("twice.toml:14:"), "{err}");
        assert!(err.contains("`a` is used twice"), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }

    #[test]
    fn a_submissions_column_named_twice_exits_2_naming_both_columns() {
        let csv = temp_file("twice.csv", "student,diffuse,specular,diffuse\nann,0.7,0.5,0.7\n");
        let (code, out, err) = run(&["grade", "exercises/exercise1.toml", &csv.path]);
        assert_eq!(code, 2, "{out}{err}");
        assert!(err.contains("twice.csv:1: column 4"), "{err}");
        assert!(err.contains("`diffuse` appears twice (also column 2)"), "{err}");
    }

    #[test]
    fn an_unknown_quantity_is_reported_at_its_line_and_field() {
        let err = solve_fails(
            "unknown.toml",
            &format!("{HEAD}[[questions]]\nid = \"a\"\nquantity = \"glossiness\"\n"),
        );
        assert!(
            err.contains("unknown.toml:9:12: questions[1] (id = a).quantity"),
            "{err}"
        );
        assert!(err.contains("unknown quantity `glossiness`"), "{err}");
    }

    #[test]
    fn a_missing_given_names_the_question_and_the_key() {
        let err = solve_fails(
            "missing.toml",
            &format!("{HEAD}[[questions]]\nid = \"s\"\nquantity = \"specular\"\n"),
        );
        assert!(err.contains("missing.toml:7:1: questions[1] (id = s)"), "{err}");
        assert!(err.contains("needs givens.camera"), "{err}");
    }

    #[test]
    fn an_unknown_key_is_an_error_not_silence() {
        let err = solve_fails(
            "typo.toml",
            "[givens]\nkd = 1\n[[questions]]\nid = \"a\"\nquantity = \"diffuse\"\n",
        );
        assert!(err.contains("typo.toml:2:1") && err.contains("kd"), "{err}");
    }

    #[test]
    fn a_zero_vector_is_reported_at_its_line_and_field() {
        let text = HEAD.replace("normal = \"0, 1, 0\"", "normal = \"0, 0, 0\"");
        let err = solve_fails(
            "zero.toml",
            &format!("{text}[[questions]]\nid = \"d\"\nquantity = \"diffuse\"\n"),
        );
        assert!(
            err.contains("zero.toml:2:10: givens.normal: a zero-length vector"),
            "{err}"
        );
    }

    #[test]
    fn a_triangle_with_zero_area_is_reported() {
        let text = format!(
            "{HEAD}[[givens.vertices]]\nposition = \"0,0,0\"\n[[givens.vertices]]\nposition = \"1,1,1\"\n\
             [[givens.vertices]]\nposition = \"2,2,2\"\n[[questions]]\nid = \"f\"\nquantity = \"face_normal\"\n"
        );
        let err = solve_fails("flat.toml", &text);
        assert!(
            err.contains("givens.vertices") && err.contains("zero area"),
            "{err}"
        );
    }

    #[test]
    fn a_point_outside_the_triangle_is_reported() {
        let text = std::fs::read_to_string("exercises/triangle_shading.toml")
            .unwrap()
            .replace("point = \"1/2, 1, 0\"", "point = \"3, 3, 0\"");
        let err = solve_fails("outside.toml", &text);
        assert!(
            err.contains("givens.point: the point is outside the triangle"),
            "{err}"
        );
    }

    #[test]
    fn an_answer_that_is_not_a_number_exits_2_naming_the_answer() {
        let (code, out, err) = run(&["check", "exercises/exercise1.toml", "--answer", "diffuse=abc"]);
        assert_eq!((code, out.as_str()), (2, ""));
        assert!(err.contains("--answer diffuse: cannot read `abc`"), "{err}");
        let answers = temp_file("bad-answers.toml", "specular = 0.5\ndiffuse = \"half\"\n");
        let (code, _, err) = run(&["check", "exercises/exercise1.toml", "--answers", &answers.path]);
        assert_eq!(code, 2);
        assert!(err.contains("bad-answers.toml:2:11: diffuse"), "{err}");
    }

    #[test]
    fn an_unknown_question_id_exits_2() {
        let (code, _, err) = run(&["check", "exercises/exercise1.toml", "--answer", "ambient=0"]);
        assert_eq!(code, 2);
        assert!(err.contains("no question `ambient`"), "{err}");
    }

    #[test]
    fn a_submissions_file_with_an_unknown_column_exits_2() {
        let csv = temp_file("class.csv", "student,diffuse,glossy\nann,0.7,1\n");
        let (code, out, err) = run(&["grade", "exercises/exercise1.toml", &csv.path]);
        assert_eq!((code, out.as_str()), (2, ""));
        assert!(err.contains("class.csv:1: column 3"), "{err}");
    }

    #[test]
    fn a_missing_file_exits_2() {
        let (code, _, err) = run(&["solve", "no/such/exercise.toml"]);
        assert_eq!(code, 2);
        assert!(err.contains("no/such/exercise.toml"), "{err}");
    }
}

mod grading {
    use shadelab::exercise::{Exercise, Mistake, Source, grade};

    #[test]
    fn the_30_row_sample_is_scored_and_its_mistakes_summarized() {
        let exercise = Exercise::read("exercises/several_lights.toml").unwrap();
        let grades = grade(
            &exercise,
            &Source::read("exercises/submissions-sample.csv").unwrap(),
        )
        .unwrap();
        assert_eq!(grades.students.len(), 30);
        let ada = grades.students.iter().find(|s| s.student == "ada").unwrap();
        assert_eq!(ada.score, 5);
        let cleo = grades.students.iter().find(|s| s.student == "cleo").unwrap();
        assert_eq!(cleo.score, 0);
        let specular = grades.summary.iter().find(|q| q.id == "specular").unwrap();
        assert_eq!(specular.right + specular.wrong + specular.blank, 30);
        let found: Vec<Mistake> = specular.mistakes.iter().map(|m| m.mistake).collect();
        for m in [
            Mistake::UnnormalizedL,
            Mistake::NoExponent,
            Mistake::BlinnInsteadOfPhong,
        ] {
            assert!(found.contains(&m), "{m:?} not in {found:?}");
        }
        assert!(grades.table().contains("30 students, mean score"));
    }

    #[test]
    fn grade_prints_a_table_and_json() {
        let args = [
            "grade",
            "exercises/several_lights.toml",
            "exercises/submissions-sample.csv",
        ];
        let (code, out, _) = super::run(&args);
        assert_eq!(code, 0);
        assert!(
            out.contains("Per question:") && out.contains("× matches cos α instead of cos^n α"),
            "{out}"
        );
        let (_, json, _) = super::run(&[args[0], args[1], args[2], "--json"]);
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["students"].as_array().unwrap().len(), 30);
    }
}

mod properties {
    use proptest::prelude::*;
    use shadelab::exercise::check::{correct_value, diagnose_among};
    use shadelab::exercise::mistakes::results;
    use shadelab::exercise::{Exercise, Source, Value};

    /// A random exercise in the documented format: two lights (one a point light with
    /// attenuation), ambient, and a triangle with a point in it.
    fn random_exercise(ints: [i64; 12], weights: [i64; 3], coefficients: [u8; 4]) -> Option<Exercise> {
        let c = |i: usize| f64::from(coefficients[i]) / 10.0;
        let text = format!(
            r#"
[givens]
position = "0, 0, 0"
normal = "{}, {}, {}"
camera = "{}, {}, 4"
I_a = 0.5
k_a = {}
k_d = {}
k_s = {}
n = {}
barycentric = "{}/{s}, {}/{s}, {}/{s}"
[[givens.lights]]
direction = "{}, cos({}deg), 1"
I_p = 1
[[givens.lights]]
position = "{}, {}, 5"
I_p = 2
attenuation = {{ k = 1 }}
[[givens.vertices]]
position = "0, 0, 0"
normal = "{}, 1, 2"
[[givens.vertices]]
position = "3, 0, 0"
face_normals = ["1, 0, 1", "0, 2, 2"]
[[givens.vertices]]
position = "0, 3, 0"
normal = "0, 0, 1"
[[questions]]
id = "diffuse"
quantity = "diffuse"
[[questions]]
id = "specular"
quantity = "specular"
[[questions]]
id = "total"
quantity = "total"
[[questions]]
id = "vr"
quantity = "V·R"
[[questions]]
id = "nl"
quantity = "N·L"
light = 2
[[questions]]
id = "gouraud"
quantity = "gouraud"
[[questions]]
id = "phong"
quantity = "phong_shaded"
[[questions]]
id = "pn"
quantity = "phong_normal"
[[questions]]
id = "vn"
quantity = "vertex_normal"
vertex = 2
"#,
            ints[0],
            ints[1],
            ints[2].abs() + 1,
            ints[3],
            ints[4],
            c(0),
            c(1),
            c(2),
            coefficients[3] / 25 + 1,
            weights[0],
            weights[1],
            weights[2],
            ints[5],
            ints[6] * 15,
            ints[7],
            ints[8],
            ints[9],
            s = weights.iter().sum::<i64>()
        );
        Exercise::parse(Source::new("random.toml", text)).ok()
    }

    fn strategy() -> impl Strategy<Value = ([i64; 12], [i64; 3], [u8; 4])> {
        (
            proptest::array::uniform12(-3i64..=3),
            proptest::array::uniform3(1i64..=4),
            proptest::array::uniform4(1u8..=200),
        )
    }

    proptest! {
        #![proptest_config(crate::common::config(24))]

        #[test]
        fn every_mistake_applied_to_a_random_exercise_is_identified((ints, weights, coefficients) in strategy()) {
            let exercise = random_exercise(ints, weights, coefficients);
            prop_assume!(exercise.is_some(), "the random givens make no valid exercise");
            let exercise = exercise.unwrap();
            for q in &exercise.questions {
                let Ok(expected) = correct_value(q) else { continue };
                let all = results(q);
                for outcome in &all {
                    if q.tolerance.accepts(outcome.value, expected) {
                        continue;
                    }
                    let found = diagnose_among(q, &all, expected, outcome.value);
                    prop_assert!(
                        found.iter().any(|d| d.mistakes() == outcome.mistakes),
                        "{}: {:?} not identified", q.id, outcome.mistakes
                    );
                }
            }
        }

        #[test]
        fn a_diagnosis_is_never_claimed_outside_the_tolerance(
            (ints, weights, coefficients) in strategy(), scale in 0.2f64..3.0
        ) {
            let exercise = random_exercise(ints, weights, coefficients);
            prop_assume!(exercise.is_some(), "the random givens make no valid exercise");
            let exercise = exercise.unwrap();
            for q in &exercise.questions {
                let Ok(expected) = correct_value(q) else { continue };
                let all = results(q);
                let candidates: Vec<Value> = all.iter().map(|o| o.value)
                    .chain([scale_value(expected, scale)]).collect();
                for answer in candidates {
                    for d in diagnose_among(q, &all, expected, answer) {
                        prop_assert!(q.tolerance.accepts(answer, d.value));
                        prop_assert!(!q.tolerance.accepts(d.value, expected));
                    }
                }
            }
        }

        #[test]
        fn the_checker_accepts_the_exact_answer_and_values_within_tolerance(
            fraction in -0.99f64..0.99, beyond in 1.01f64..3.0
        ) {
            let exercise = Exercise::read("exercises/exercise1.toml").unwrap();
            for q in &exercise.questions {
                let expected = correct_value(q).unwrap();
                let allowed = q.tolerance.allowed(expected);
                let shift = |d: f64| match expected {
                    Value::Scalar(x) => Value::Scalar(x + d),
                    Value::Colour(c) => Value::Colour(c.map(|x| x + d)),
                    Value::Vector(v) => Value::Vector(v + glam::DVec3::splat(d)),
                    Value::Boolean(b) => Value::Boolean(b),
                };
                prop_assert!(q.tolerance.accepts(expected, expected));
                prop_assert!(q.tolerance.accepts(shift(fraction * allowed), expected));
                prop_assert!(!q.tolerance.accepts(shift(beyond * allowed), expected));
            }
        }
    }

    fn scale_value(v: Value, s: f64) -> Value {
        match v {
            Value::Scalar(x) => Value::Scalar(x * s),
            Value::Vector(x) => Value::Vector(x * s),
            Value::Colour(c) => Value::Colour(c.scale(s)),
            Value::Boolean(b) => Value::Boolean(b),
        }
    }
}
