//! Exact forms that are never wrong: whole small spaces searched deterministically, every
//! case checked against a form written independently here (not by the crate's printer).
//!
//! - every `p/q + b√k` (|p| ≤ 12, 1 ≤ q ≤ 12, 1 ≤ |b| ≤ 12, k square-free ≤ 30): 129,600
//!   expressions read exactly, shown as themselves;
//! - every rational `p/q` with |p| ≤ 60, 1 ≤ q ≤ 60: shown reduced, never as a surd;
//! - every integer vector in [−3, 3]³ but 0: normalized exactly (its squared length is an
//!   integer), the unit vector's squared length exactly 1;
//! - values that leave the field (π, cos 10°, 2^0.3, √(1 + √2)) get no form;
//! - the issue's collisions (`1/6 + 4√11` was shown as 13366/995) through `shadelab solve`.

use crate::common::{shadelab, temp_file};
use shadelab::exact::{Exact, Num, Triple};
use shadelab::exercise::forms::form;
use shadelab::expr::parse_exact;

const SQUARE_FREE: [i64; 18] = [2, 3, 5, 6, 7, 10, 11, 13, 14, 15, 17, 19, 21, 22, 23, 26, 29, 30];

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a.abs() } else { gcd(b, a % b) }
}

/// `p/q` reduced, as the lecture writes it.
fn fraction(p: i64, q: i64) -> (i64, i64) {
    let g = gcd(p, q).max(1);
    (p / g, q / g)
}

fn fraction_text(p: i64, q: i64) -> String {
    let (p, q) = fraction(p, q);
    if q == 1 { p.to_string() } else { format!("{p}/{q}") }
}

/// `c√k` with `c = p/q` (sign written by the caller when `signed` is false).
fn surd_text(p: i64, q: i64, k: i64, signed: bool) -> String {
    let (p, q) = fraction(p, q);
    let sign = if signed && p < 0 { "-" } else { "" };
    let factor = if p.abs() == 1 {
        String::new()
    } else {
        p.abs().to_string()
    };
    let over = if q == 1 { String::new() } else { format!("/{q}") };
    format!("{sign}{factor}√{k}{over}")
}

/// The form of `p/q + (b/1)√k` written independently of the crate.
fn expected_form(p: i64, q: i64, b: i64, k: i64) -> String {
    if p == 0 {
        return surd_text(b, 1, k, true);
    }
    let op = if b < 0 { "−" } else { "+" };
    format!("{} {op} {}", fraction_text(p, q), surd_text(b, 1, k, false))
}

#[test]
fn every_small_rational_plus_surd_is_shown_as_itself() {
    let mut checked = 0;
    for k in SQUARE_FREE {
        for b in (-12..=12).filter(|b| *b != 0) {
            for q in 1..=12 {
                for p in -12..=12 {
                    let text = format!("{p}/{q} + {b}*sqrt({k})");
                    let n = parse_exact(&text, "test").unwrap();
                    let value = p as f64 / q as f64 + b as f64 * (k as f64).sqrt();
                    assert!((n.value - value).abs() <= 1e-14 * value.abs().max(1.0), "{text}");
                    assert_eq!(
                        form(&n).as_deref(),
                        Some(expected_form(p, q, b, k).as_str()),
                        "{text}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 129_600);
}

#[test]
fn every_small_rational_is_shown_reduced_and_never_as_a_surd() {
    for q in 1..=60 {
        for p in -60..=60 {
            let n = parse_exact(&format!("{p}/{q}"), "test").unwrap();
            assert_eq!(form(&n).unwrap(), fraction_text(p, q), "{p}/{q}");
        }
    }
}

#[test]
fn every_small_integer_vector_normalizes_exactly_to_a_unit_vector() {
    let mut checked = 0;
    for x in -3..=3 {
        for y in -3..=3 {
            for z in -3..=3 {
                if (x, y, z) == (0, 0, 0) {
                    continue;
                }
                let v = Triple::new(Num::integer(x), Num::integer(y), Num::integer(z));
                let unit = v.normalize().unwrap();
                let length_squared = unit.dot(&unit);
                assert!(
                    length_squared.is_exact_integer() && (length_squared.value - 1.0).abs() < 1e-15,
                    "({x}, {y}, {z})"
                );
                let length = ((x * x + y * y + z * z) as f64).sqrt();
                for (c, n) in [x, y, z].iter().zip(unit.components()) {
                    let Exact::Known(s) = &n.exact else {
                        panic!("({x}, {y}, {z}) has no exact unit vector")
                    };
                    assert!((s.to_f64() - *c as f64 / length).abs() < 1e-15, "({x}, {y}, {z})");
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 342);
}

#[test]
fn values_outside_the_field_have_no_form() {
    for text in [
        "pi/4",
        "cos(10deg)",
        "2^0.3",
        "sqrt(1 + sqrt(2))",
        "e",
        "ln(2)",
        "0.1^0.5 + 1/3^(1/3)",
    ] {
        let n = parse_exact(text, "test").unwrap();
        assert_eq!(form(&n), None, "{text}");
    }
    // ... and special angles, denestable roots and integer powers do have one
    let cases = [
        ("cos(30deg)", "√3/2"),
        ("sqrt(3 + 2*sqrt(2))", "1 + √2"),
        ("(sqrt(6)/4)^2", "3/8"),
    ];
    for (text, shown) in cases {
        assert_eq!(
            form(&parse_exact(text, "test").unwrap()).as_deref(),
            Some(shown),
            "{text}"
        );
    }
}

#[test]
fn the_issues_collisions_are_shown_as_the_sums_they_are() {
    let exercise = |k_a: &str| {
        format!(
            "[givens]\nI_a = 1\nk_a = \"{k_a}\"\n[[questions]]\nid = \"ambient\"\nquantity = \"ambient\"\n"
        )
    };
    for (k_a, shown) in [
        ("1/6 + 4*sqrt(11)", "1/6 + 4√11"),
        ("1/3 + 7*sqrt(22)", "1/3 + 7√22"),
    ] {
        let file = temp_file("collision.toml", &exercise(k_a));
        let run = shadelab(&["solve", &file.path]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(run.stdout.contains(&format!("(= {shown})")), "{}", run.stdout);
        assert!(
            !run.stdout.contains("13366/995") && !run.stdout.contains("26135/788"),
            "{}",
            run.stdout
        );
    }
}

#[test]
fn every_sum_through_the_solver_keeps_its_form() {
    // one exercise, one question per case (k_a overridden), solved through the whole solver
    let mut text = String::from("[givens]\nI_a = 1\nk_a = 1\n");
    let mut cases = Vec::new();
    for k in [2, 3, 5, 7, 11, 22, 30] {
        for b in [-3, -1, 1, 2, 5] {
            for (p, q) in [(1, 6), (1, 3), (-5, 4), (7, 1), (2, 9)] {
                // a coefficient is ≥ 0: only the positive sums make a valid exercise
                if p as f64 / q as f64 + b as f64 * (k as f64).sqrt() <= 0.0 {
                    continue;
                }
                let id = cases.len();
                text += &format!(
                    "[[questions]]\nid = \"q{id}\"\nquantity = \"ambient\"\n[questions.overrides]\nk_a = \"{p}/{q} + {b}*sqrt({k})\"\n"
                );
                cases.push(expected_form(p, q, b, k));
            }
        }
    }
    let exercise =
        shadelab::exercise::Exercise::parse(shadelab::exercise::Source::new("sums.toml", text)).unwrap();
    let solution = shadelab::exercise::solve(&exercise).unwrap();
    assert!(cases.len() > 60);
    for (s, shown) in solution.solutions.iter().zip(&cases) {
        assert_eq!(s.closed_form.as_deref(), Some(shown.as_str()), "{}", s.id);
    }
}
