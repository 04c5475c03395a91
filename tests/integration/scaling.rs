//! Time that grows linearly with the input: an exercise with 10n questions, a class of 10n
//! rows, and 10n students each with a variant of their own, against n in the same run,
//! interleaved (the ratio, not a wall-clock threshold; a quadratic step would make it about
//! 100, linear work about 10).

use shadelab::exercise::csv::Records;
use shadelab::exercise::grade::{SeedFrom, grade_records};
use shadelab::exercise::{Exercise, Source, solve};
use std::time::{Duration, Instant};

/// An exercise of `n` questions, half of them with overrides.
fn exercise_text(n: usize) -> String {
    let mut text = String::from(
        "[givens]\nnormal = \"0, 1, 0\"\ncamera = \"0, 2, 1\"\nk_d = 0.5\nk_s = 0.5\nn = 4\n\
         [[givens.lights]]\ndirection = \"1, 2, 0\"\nI_p = 1\n",
    );
    for i in 0..n {
        let quantity = ["diffuse", "specular", "N·L", "V·R"][i % 4];
        text += &format!("[[questions]]\nid = \"q{i}\"\nquantity = \"{quantity}\"\n");
        if i % 2 == 1 {
            text += &format!("[questions.overrides]\nk_d = {}\n", 0.1 + (i % 7) as f64 / 10.0);
        }
    }
    text
}

/// The shortest of three timings of `small` and of `large`, interleaved (so that a burst of
/// load on the machine falls on both), and their ratio `large / small`.
fn ratio(mut small: impl FnMut(), mut large: impl FnMut()) -> (Duration, Duration, f64) {
    let time = |work: &mut dyn FnMut()| {
        let start = Instant::now();
        work();
        start.elapsed()
    };
    let (mut a, mut b) = (Duration::MAX, Duration::MAX);
    for _ in 0..3 {
        a = a.min(time(&mut small));
        b = b.min(time(&mut large));
    }
    (a, b, b.as_secs_f64() / a.as_secs_f64())
}

#[test]
fn ten_times_the_questions_take_about_ten_times_as_long_to_read_and_solve() {
    let (small, large) = (exercise_text(1_000), exercise_text(10_000));
    let run = |text: &String| {
        let exercise = Exercise::parse(Source::new("many.toml", text.clone())).unwrap();
        let solution = solve(&exercise).unwrap();
        assert_eq!(solution.solutions.len(), exercise.questions.len());
    };
    let (a, b, ratio) = ratio(|| run(&small), || run(&large));
    println!("1,000 questions {a:?}, 10,000 questions {b:?}: ratio {ratio:.1}");
    assert!(
        ratio < 40.0,
        "10× the questions took {ratio:.1}× as long: super-linear"
    );
}

#[test]
fn ten_times_the_rows_take_about_ten_times_as_long_to_grade() {
    let exercise = Exercise::read("exercises/several_lights.toml").unwrap();
    let csv = |rows: usize| {
        let mut text = String::from("student,n_dot_l_2,diffuse_2,diffuse,specular,total\n");
        for i in 0..rows {
            let wrong = if i % 3 == 0 { "1" } else { "0.72426" };
            text += &format!("s{i},0.70711,0.42426,{wrong},0.3,1.22426\n");
        }
        text
    };
    let (small, large) = (csv(2_000), csv(20_000));
    let run = |text: &String| {
        let mut rows = 0;
        grade_records(
            &exercise,
            Records::new(text.as_bytes(), "class.csv"),
            SeedFrom::Column,
            |_| {
                rows += 1;
                Ok(())
            },
        )
        .unwrap();
        assert!(rows >= 2_000);
    };
    let (a, b, ratio) = ratio(|| run(&small), || run(&large));
    println!("2,000 rows {a:?}, 20,000 rows {b:?}: ratio {ratio:.1}");
    assert!(
        ratio < 40.0,
        "10× the rows took {ratio:.1}× as long: super-linear"
    );
}

#[test]
fn ten_times_the_students_each_with_their_own_variant_take_about_ten_times_as_long() {
    // every row a seed of its own: a variant drawn per row, the cache of variants bounded
    let exercise = Exercise::read("exercises/variants/exercise1_variants.toml").unwrap();
    let csv = |rows: usize| {
        let mut text = String::from("student,seed,diffuse,specular\n");
        for i in 0..rows {
            text += &format!("s{i},{i},0.7,0.5\n");
        }
        text
    };
    let (small, large) = (csv(60), csv(600));
    let run = |text: &String| {
        let mut seeds = std::collections::HashSet::new();
        grade_records(
            &exercise,
            Records::new(text.as_bytes(), "class.csv"),
            SeedFrom::Column,
            |s| {
                seeds.insert(s.seed);
                Ok(())
            },
        )
        .unwrap();
        assert!(seeds.len() >= 60);
    };
    let (a, b, ratio) = ratio(|| run(&small), || run(&large));
    println!("60 students {a:?}, 600 students {b:?}: ratio {ratio:.1}");
    assert!(
        ratio < 40.0,
        "10× the students took {ratio:.1}× as long: super-linear"
    );
}
