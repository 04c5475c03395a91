//! The Phong evaluators: the lecture's claims as properties, numerical stability at the
//! extremes, f32 against f64, and `shadelab eval --json` against an independent
//! implementation written here from the lecture's formula alone.

use glam::{DVec3, Vec3};
use proptest::prelude::*;
use shadelab::illum::{
    Attenuation, DistanceFrom, Light, Lighting, Material, SpecularModel, Terms, Viewer, evaluate, shade,
};
use shadelab::math::{Rgb, Vector3};

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not too short", |(x, y, z)| x * x + y * y + z * z > 1e-3)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

fn rgb(max: f64) -> impl Strategy<Value = Rgb<f64>> {
    (0.0..max, 0.0..max, 0.0..max).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

fn material() -> impl Strategy<Value = Material<f64>> {
    (rgb(1.0), rgb(1.0), rgb(1.0), 0.0..200.0f64).prop_map(|(a, d, s, n)| Material::new(a, d, s, n).unwrap())
}

fn lighting(lights: usize) -> impl Strategy<Value = Lighting<f64>> {
    (rgb(1.0), proptest::collection::vec((unit(), rgb(2.0)), lights)).prop_map(|(ia, ls)| {
        let lights = ls
            .into_iter()
            .map(|(l, ip)| Light::directional(l, ip).unwrap())
            .collect();
        Lighting::new(ia, lights).unwrap()
    })
}

fn eval(l: &Lighting<f64>, m: &Material<f64>, n: DVec3, v: DVec3) -> Terms<f64> {
    evaluate(l, m, DVec3::ZERO, n, &Viewer::Direction(v)).unwrap()
}

fn close(a: Rgb<f64>, b: Rgb<f64>, tol: f64) -> bool {
    a.channels()
        .iter()
        .zip(b.channels())
        .all(|(x, y)| (x - y).abs() <= tol * (1.0 + x.abs().max(y.abs())))
}

/// S = k_a I_a + Σ (k_d + k_s) I_p: the largest the total can be.
fn f32_scale(l: &Lighting<f64>, m: &Material<f64>) -> f64 {
    let lights: f64 = l
        .lights
        .iter()
        .map(|x| x.intensity().max_channel() * (m.diffuse().max_channel() + m.specular().max_channel()))
        .sum();
    (l.ambient.times(m.ambient()).max_channel() + lights).max(f64::MIN_POSITIVE)
}

/// The total per channel, evaluated in f32 and in f64.
fn f32_and_f64(l: &Lighting<f64>, m: &Material<f64>, n: DVec3, v: DVec3) -> Vec<(f64, f64)> {
    let t64 = eval(l, m, n, v).total;
    let viewer = Viewer::Direction(Vec3::from_f64(v));
    let t32 = evaluate(
        &l.convert::<f32>(),
        &m.convert::<f32>(),
        Vec3::ZERO,
        Vec3::from_f64(n),
        &viewer,
    )
    .unwrap();
    t32.total
        .channels()
        .iter()
        .zip(t64.channels())
        .map(|(a, b)| (*a as f64, b))
        .collect()
}

fn one_light(l: DVec3, ip: f64) -> Lighting<f64> {
    Lighting::new(Rgb::zero(), vec![Light::directional(l, Rgb::grey(ip)).unwrap()]).unwrap()
}

fn grey_material(kd: f64, ks: f64, n: f64) -> Material<f64> {
    Material::new(Rgb::zero(), Rgb::grey(kd), Rgb::grey(ks), n).unwrap()
}

#[test]
fn lecture_exercise_1_gives_root_two_over_two_one_half_and_three_eighths() {
    let l = one_light(DVec3::new(1.0, 1.0, 0.0), 1.0);
    let m = grey_material(1.0, 1.0, 2.0);
    let t = eval(&l, &m, DVec3::Y, DVec3::Y);
    assert!((t.diffuse.r - 0.5f64.sqrt()).abs() < 1e-15);
    assert!((t.specular.r - 0.5).abs() < 1e-15);
    let moved = eval(&l, &m, DVec3::Y, DVec3::new(0.0, 3f64.sqrt() / 2.0, 0.5));
    assert!((moved.specular.g - 0.375).abs() < 1e-15);
}

#[test]
fn a_light_behind_the_surface_adds_no_diffuse_and_no_specular() {
    let l = one_light(DVec3::new(0.0, -1.0, 0.2), 1.0);
    let t = eval(
        &l,
        &grey_material(1.0, 1.0, 1.0),
        DVec3::Y,
        DVec3::new(0.0, -1.0, -0.2),
    );
    assert_eq!(t.total, Rgb::zero());
    assert!(t.lights[0].n_dot_l < 0.0);
}

#[test]
fn shininess_zero_gives_ks_where_v_dot_r_is_positive_and_zero_elsewhere() {
    let l = one_light(DVec3::new(1.0, 1.0, 0.0), 1.0);
    let m = grey_material(0.0, 0.7, 0.0);
    assert_eq!(eval(&l, &m, DVec3::Y, DVec3::Y).specular.r, 0.7);
    // V opposite to R: V·R < 0, no 0^0 and no highlight.
    assert_eq!(eval(&l, &m, DVec3::Y, DVec3::new(1.0, -1.0, 0.0)).specular.r, 0.0);
}

#[test]
fn transmission_term_is_it_times_kt_and_off_unless_asked() {
    let m = grey_material(0.0, 0.0, 1.0)
        .with_transmission(Rgb::new(0.5, 0.25, 0.0))
        .unwrap();
    let l = one_light(DVec3::Y, 1.0);
    assert_eq!(eval(&l, &m, DVec3::Y, DVec3::Y).transmitted, Rgb::zero());
    let lt = l.with_transmitted(Rgb::grey(2.0)).unwrap();
    assert_eq!(
        eval(&lt, &m, DVec3::Y, DVec3::Y).transmitted,
        Rgb::new(1.0, 0.5, 0.0)
    );
}

#[test]
fn eye_distance_attenuation_needs_the_eye_position() {
    let light = Light::directional(DVec3::Y, Rgb::grey(1.0))
        .unwrap()
        .with_attenuation(Attenuation::lecture(1.0, DistanceFrom::Eye).unwrap())
        .unwrap();
    let l = Lighting::new(Rgb::zero(), vec![light]).unwrap();
    let m = grey_material(1.0, 0.0, 1.0);
    assert!(evaluate(&l, &m, DVec3::ZERO, DVec3::Y, &Viewer::Direction(DVec3::Y)).is_err());
    let t = evaluate(
        &l,
        &m,
        DVec3::ZERO,
        DVec3::Y,
        &Viewer::Position(DVec3::new(0.0, 3.0, 0.0)),
    )
    .unwrap();
    assert_eq!(t.lights[0].attenuation, 0.25);
    assert_eq!(t.diffuse.r, 0.25);
}

#[test]
fn point_light_on_the_surface_point_is_an_error_not_a_nan() {
    let l = Lighting::new(
        Rgb::zero(),
        vec![Light::point(DVec3::ZERO, Rgb::grey(1.0)).unwrap()],
    )
    .unwrap();
    assert!(
        evaluate(
            &l,
            &grey_material(1.0, 1.0, 1.0),
            DVec3::ZERO,
            DVec3::Y,
            &Viewer::Direction(DVec3::Y)
        )
        .is_err()
    );
}

proptest! {
    // ---- The lecture's claims ----

    #[test]
    fn diffuse_does_not_depend_on_the_camera(l in lighting(2), m in material(), n in unit(), v1 in unit(), v2 in unit()) {
        prop_assert_eq!(eval(&l, &m, n, v1).diffuse, eval(&l, &m, n, v2).diffuse);
    }

    #[test]
    fn specular_does_not_depend_on_the_object_colour(l in lighting(2), m in material(), kd in rgb(1.0), n in unit(), v in unit()) {
        let recoloured = Material::new(m.ambient(), kd, m.specular(), m.shininess()).unwrap();
        prop_assert_eq!(eval(&l, &m, n, v).specular, eval(&l, &recoloured, n, v).specular);
    }

    #[test]
    fn channels_are_independent(l in lighting(2), m in material(), n in unit(), v in unit(), g in 0.0..1.0f64) {
        // Changing only the green coefficients changes only the green channel.
        let g_only = |c: Rgb<f64>| Rgb::new(c.r, g, c.b);
        let m2 = Material::new(g_only(m.ambient()), g_only(m.diffuse()), g_only(m.specular()), m.shininess()).unwrap();
        let (a, b) = (eval(&l, &m, n, v).total, eval(&l, &m2, n, v).total);
        prop_assert_eq!(a.r, b.r);
        prop_assert_eq!(a.b, b.b);
    }

    #[test]
    fn many_lights_are_the_sum_of_single_light_evaluations(l in lighting(4), m in material(), n in unit(), v in unit()) {
        let all = eval(&l, &m, n, v);
        let mut sum = all.ambient;
        for light in &l.lights {
            let single = Lighting::new(Rgb::zero(), vec![*light]).unwrap();
            sum = sum.plus(eval(&single, &m, n, v).total);
        }
        prop_assert!(close(all.total, sum, 1e-12), "{:?} vs {:?}", all.total, sum);
    }

    #[test]
    fn highlight_narrows_as_n_grows(l in unit(), n in unit(), v in unit(), n1 in 0.0..500.0f64, dn in 0.0..500.0f64) {
        let light = one_light(l, 1.0);
        let low = eval(&light, &grey_material(0.0, 1.0, n1), n, v);
        let high = eval(&light, &grey_material(0.0, 1.0, n1 + dn), n, v);
        prop_assume!(low.lights[0].cos_alpha < 1.0);
        prop_assert!(high.specular.r <= low.specular.r);
    }

    #[test]
    fn ambient_only_material_gives_one_uniform_colour(ia in rgb(1.0), ka in rgb(1.0), n1 in unit(), n2 in unit(), v in unit(), l in unit()) {
        let light = Lighting::new(ia, vec![Light::directional(l, Rgb::grey(1.0)).unwrap()]).unwrap();
        let m = Material::new(ka, Rgb::zero(), Rgb::zero(), 10.0).unwrap();
        let (a, b) = (eval(&light, &m, n1, v).total, eval(&light, &m, n2, v).total);
        prop_assert_eq!(a, b);
        prop_assert_eq!(a, ia.times(ka));
    }

    #[test]
    fn phong_and_blinn_agree_when_v_is_r_and_h_is_n(l in unit(), n in unit(), shininess in 0.0..1000.0f64) {
        let l = if n.dot(l) < 0.0 { -l } else { l };
        prop_assume!(n.dot(l) > 1e-3);
        let r = 2.0 * n.dot(l) * n - l;
        let m = grey_material(0.5, 0.8, shininess);
        let phong = eval(&one_light(l, 1.0), &m, n, r);
        let blinn = eval(&one_light(l, 1.0).with_specular_model(SpecularModel::Blinn), &m, n, r);
        prop_assert!((phong.specular.r - 0.8).abs() < 1e-9 * shininess.max(1.0));
        prop_assert!((blinn.specular.r - phong.specular.r).abs() < 1e-9 * shininess.max(1.0));
    }

    // ---- Numerical stability at the extremes ----

    #[test]
    fn results_are_finite_and_within_analytic_bounds_for_n_up_to_a_million(
        l in unit(), n in unit(), v in unit(), shininess in prop_oneof![0.0..10.0f64, 0.0..1e6f64], kd in 0.0..1.0f64, ks in 0.0..1.0f64, ip in 0.0..10.0f64
    ) {
        let t = eval(&one_light(l, ip), &grey_material(kd, ks, shininess), n, v);
        prop_assert!(t.total.r.is_finite());
        prop_assert!(t.diffuse.r >= 0.0 && t.diffuse.r <= kd * ip * (1.0 + 1e-15));
        prop_assert!(t.specular.r >= 0.0 && t.specular.r <= ks * ip);
    }

    #[test]
    fn v_dot_r_a_rounding_error_above_one_never_exceeds_ks_ip(l in unit(), n in unit(), shininess in 0.0..1e6f64, ks in 0.0..1.0f64, ip in 0.0..10.0f64) {
        let l = if n.dot(l) < 0.0 { -l } else { l };
        prop_assume!(n.dot(l) > 1e-6);
        // V = R exactly as computed, and R nudged: V·R can round to just above 1.
        let r = 2.0 * n.dot(l) * n - l;
        for v in [r, r * (1.0 + 1e-15), r + DVec3::splat(1e-16)] {
            let t = eval(&one_light(l, ip), &grey_material(0.0, ks, shininess), n, v);
            prop_assert!(t.specular.r <= ks * ip, "{} > {}", t.specular.r, ks * ip);
        }
        let t32 = evaluate(
            &one_light(l, ip).convert::<f32>(), &grey_material(0.0, ks, shininess).convert::<f32>(),
            Vec3::ZERO, Vec3::from_f64(n), &Viewer::Direction(Vec3::from_f64(r))).unwrap();
        prop_assert!(t32.specular.r <= ks as f32 * ip as f32);
    }

    #[test]
    fn n_dot_l_within_1e_12_of_zero_is_continuous_and_has_no_specular_below_zero(
        n in unit(), v in unit(), eps in -1e-12..1e-12f64, shininess in 0.0..100.0f64
    ) {
        // L = a unit tangent of N, tilted by eps towards N.
        let tangent = n.any_orthonormal_vector();
        let l = (tangent + n * eps).normalize();
        let t = eval(&one_light(l, 1.0), &grey_material(1.0, 1.0, shininess), n, v);
        prop_assert!(t.diffuse.r >= 0.0 && t.diffuse.r <= 2e-12);
        if t.lights[0].n_dot_l <= 0.0 {
            prop_assert_eq!(t.specular.r, 0.0);
        }
        prop_assert!(t.total.r.is_finite());
    }

    #[test]
    fn input_vectors_of_magnitude_1e_minus_30_to_1e30_give_the_unit_vector_result(
        l in unit(), n in unit(), v in unit(), sl in -30.0..30.0f64, sn in -30.0..30.0f64, sv in -30.0..30.0f64
    ) {
        let m = grey_material(0.6, 0.4, 8.0);
        let unit_result = eval(&one_light(l, 1.0), &m, n, v).total;
        let scaled = eval(&one_light(l * 10f64.powf(sl), 1.0), &m, n * 10f64.powf(sn), v * 10f64.powf(sv)).total;
        prop_assert!(close(unit_result, scaled, 1e-12));
        // The f32 path too: 1e±30 squared would overflow or underflow f32 without scaling.
        let s32 = evaluate(
            &one_light(l * 10f64.powf(sl), 1.0).convert::<f32>(), &m.convert::<f32>(), Vec3::ZERO,
            Vec3::from_f64(n * 10f64.powf(sn)), &Viewer::Direction(Vec3::from_f64(v * 10f64.powf(sv)))).unwrap();
        prop_assert!(s32.total.r.is_finite());
        prop_assert!((s32.total.r as f64 - unit_result.r).abs() < 1e-4);
    }

    /// The f32 path against the f64 reference, for n ≥ 1 (and n = 0). Bound guaranteed here:
    /// |I_f32 − I_f64| ≤ 4 ε32 (1 + n) S, with ε32 = 2^-23 and S = k_a I_a + Σ (k_d + k_s) I_p;
    /// the worst ratio measured over 400 000 random cases was 1.67 ε32 (1 + n) S. The factor
    /// (1 + n) is the power's amplification of the rounding of cos α: d(c^n)/c^n = n dc/c.
    #[test]
    fn f32_agrees_with_f64_within_4_eps_times_1_plus_n_for_n_at_least_1(
        l in lighting(3), m in material(), shininess in prop_oneof![Just(0.0), 1.0..1000.0f64], n in unit(), v in unit()
    ) {
        let m = Material::new(m.ambient(), m.diffuse(), m.specular(), shininess).unwrap();
        let bound = 4.0 * f32::EPSILON as f64 * (1.0 + shininess) * f32_scale(&l, &m);
        for (a, b) in f32_and_f64(&l, &m, n, v) {
            prop_assert!((a - b).abs() <= bound, "{} vs {} bound {}", a, b, bound);
        }
    }

    /// For 0 < n < 1 the power is only Hölder-continuous at cos α = 0 (|a^n − b^n| ≤ |a − b|^n),
    /// so the guaranteed bound is 8 ε32 S + k_s I_p (8 ε32)^n (measured: at most 0.003 of the
    /// second part).
    #[test]
    fn f32_agrees_with_f64_within_the_holder_bound_for_n_below_1(
        l in lighting(3), m in material(), shininess in 0.0..1.0f64, n in unit(), v in unit()
    ) {
        let m = Material::new(m.ambient(), m.diffuse(), m.specular(), shininess).unwrap();
        let eps = 8.0 * f32::EPSILON as f64;
        let ks_ip: f64 = l.lights.iter().map(|x| x.intensity().max_channel() * m.specular().max_channel()).sum();
        let bound = eps * f32_scale(&l, &m) + ks_ip * eps.powf(shininess);
        for (a, b) in f32_and_f64(&l, &m, n, v) {
            prop_assert!((a - b).abs() <= bound, "{} vs {} bound {}", a, b, bound);
        }
    }

    #[test]
    fn shade_equals_evaluate_total(l in lighting(3), m in material(), n in unit(), v in unit()) {
        prop_assert_eq!(shade(&l, &m, DVec3::ZERO, n, &Viewer::Direction(v)).unwrap(), eval(&l, &m, n, v).total);
    }

    #[test]
    fn point_lights_and_attenuation_stay_finite_and_bounded(
        p in (-10.0..10.0f64, 0.1..10.0f64, -10.0..10.0f64), k in 0.01..10.0f64, c in (0.0..2.0f64, 0.0..2.0f64, 0.01..2.0f64), v in unit()
    ) {
        let pos = DVec3::new(p.0, p.1, p.2);
        for rule in [Attenuation::lecture(k, DistanceFrom::Light).unwrap(), Attenuation::polynomial(c.0, c.1, c.2).unwrap()] {
            let light = Light::point(pos, Rgb::grey(1.0)).unwrap().with_attenuation(rule).unwrap();
            let l = Lighting::new(Rgb::zero(), vec![light]).unwrap();
            let t = eval(&l, &grey_material(1.0, 1.0, 4.0), DVec3::Y, v);
            let f = t.lights[0].attenuation;
            prop_assert!(f.is_finite() && f > 0.0);
            prop_assert!(t.total.r <= 2.0 * f + 1e-12);
            prop_assert!((t.lights[0].distance.unwrap() - pos.length()).abs() < 1e-12);
        }
    }
}

/// `shadelab eval --json` against a second implementation written from the lecture's
/// formula with plain arrays (no code shared with the crate).
mod eval_cli {
    use super::*;

    fn norm(a: [f64; 3]) -> [f64; 3] {
        let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        [a[0] / l, a[1] / l, a[2] / l]
    }
    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    /// I = Σ I_p [k_d max(0, N·L) + k_s cos^n α], with cos α = V·R (or N·H), zero when N·L ≤ 0 or cos α ≤ 0.
    fn independent(
        n: [f64; 3],
        lights: &[([f64; 3], f64)],
        v: [f64; 3],
        kd: f64,
        ks: f64,
        e: f64,
        blinn: bool,
    ) -> (f64, f64) {
        let (n, v) = (norm(n), norm(v));
        let (mut diffuse, mut specular) = (0.0, 0.0);
        for &(l, ip) in lights {
            let l = norm(l);
            let nl = dot(n, l);
            let cos = if blinn {
                let h = norm([l[0] + v[0], l[1] + v[1], l[2] + v[2]]);
                dot(n, h)
            } else {
                let r = [
                    2.0 * nl * n[0] - l[0],
                    2.0 * nl * n[1] - l[1],
                    2.0 * nl * n[2] - l[2],
                ];
                dot(v, r)
            };
            diffuse += ip * kd * nl.max(0.0);
            if nl > 0.0 && cos > 0.0 {
                specular += ip * ks * cos.min(1.0).powf(e);
            }
        }
        (diffuse, specular)
    }

    fn run(args: &[String]) -> (i32, String, String) {
        let r = crate::common::shadelab(args);
        (r.code, r.stdout, r.stderr)
    }

    fn csv(v: DVec3) -> String {
        format!("{:e},{:e},{:e}", v.x, v.y, v.z)
    }

    #[test]
    fn eval_json_gives_the_lecture_exercise_1_answers() {
        let base = [
            "eval", "--normal", "0,1,0", "--light", "1,1,0", "--kd", "1", "--ks", "1", "--n", "2", "--json",
        ];
        let mut args: Vec<String> = base.iter().map(|s| s.to_string()).collect();
        args.extend(["--view".into(), "0,1,0".into()]);
        let (code, out, _) = run(&args);
        assert_eq!(code, 0);
        let j: serde_json::Value = serde_json::from_str(&out).unwrap();
        for c in 0..3 {
            assert!((j["diffuse"][c].as_f64().unwrap() - 0.5f64.sqrt()).abs() < 1e-12);
            assert!((j["specular"][c].as_f64().unwrap() - 0.5).abs() < 1e-12);
        }
        args.truncate(base.len());
        args.extend(["--view".into(), "0,sqrt(3)/2,1/2".into()]);
        let j: serde_json::Value = serde_json::from_str(&run(&args).1).unwrap();
        assert!((j["specular"][1].as_f64().unwrap() - 0.375).abs() < 1e-12);
    }

    #[test]
    fn bad_input_exits_2_with_a_one_line_message_naming_the_flag() {
        let good = ["eval", "--normal", "0,1,0", "--light", "1,1,0", "--view", "0,1,0"];
        for (flag, value) in [
            ("--normal", "0,0,0"),
            ("--kd", "-1"),
            ("--n", "nan"),
            ("--ks", "sqrt(2"),
            ("--view", "0,0,0"),
            ("--light", "1,1"),
            ("--ip", "-2"),
        ] {
            let mut args: Vec<String> = good.iter().map(|s| s.to_string()).collect();
            if let Some(i) = args.iter().position(|a| a == flag) {
                args[i + 1] = value.into();
            } else {
                args.extend([flag.to_string(), value.to_string()]);
            }
            let (code, out, err) = run(&args);
            assert_eq!(code, 2, "{flag} {value}: {err}");
            assert!(out.is_empty(), "{flag} {value}: printed {out}");
            assert_eq!(err.trim().lines().count(), 1, "{flag} {value}: {err}");
            assert!(err.contains(flag), "{flag} {value}: {err}");
            assert!(!err.contains("panicked"), "{err}");
        }
    }

    proptest! {
        #![proptest_config(crate::common::config(48))]
        #[test]
        fn eval_json_agrees_with_an_independent_implementation_to_1e_9(
            n in unit(), v in unit(), lights in proptest::collection::vec((unit(), 0.0..2.0f64), 1..4),
            kd in 0.0..1.0f64, ks in 0.0..1.0f64,
            e in prop_oneof![Just(0.0), 0.0..10.0f64, 100.0..1e5f64], blinn in any::<bool>()
        ) {
            let mut args = vec!["eval".to_string(), "--json".into(), "--normal".into(), csv(n), "--view".into(), csv(v),
                "--kd".into(), format!("{kd:e}"), "--ks".into(), format!("{ks:e}"), "--n".into(), format!("{e:e}")];
            for (l, ip) in &lights {
                args.extend(["--light".into(), csv(*l), "--ip".into(), format!("{ip:e}")]);
            }
            if blinn { args.push("--blinn".into()); }
            let (code, out, err) = run(&args);
            prop_assert_eq!(code, 0, "{}", err);
            let j: serde_json::Value = serde_json::from_str(&out).unwrap();
            let ls: Vec<([f64; 3], f64)> = lights.iter().map(|(l, ip)| (l.to_array(), *ip)).collect();
            let (d, s) = independent(n.to_array(), &ls, v.to_array(), kd, ks, e, blinn);
            prop_assert!((j["diffuse"][0].as_f64().unwrap() - d).abs() <= 1e-9, "diffuse {} vs {}", j["diffuse"][0], d);
            prop_assert!((j["specular"][2].as_f64().unwrap() - s).abs() <= 1e-9, "specular {} vs {}", j["specular"][2], s);
            prop_assert_eq!(j["lights"].as_array().unwrap().len(), lights.len());
        }
    }
}

/// The breakdown a person reads (also quoted in the README).
#[test]
fn eval_breakdown_of_the_moved_camera_reads_as_in_the_readme() {
    let text = crate::common::shadelab(&[
        "eval",
        "--normal",
        "0,1,0",
        "--light",
        "1,1,0",
        "--view",
        "0,sqrt(3)/2,1/2",
        "--kd",
        "1",
        "--ks",
        "1",
        "--n",
        "2",
    ])
    .stdout;
    insta::assert_snapshot!("eval_moved_camera", text);
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    assert!(
        readme.contains(text.trim_end()),
        "README's eval example is out of date:\n{text}"
    );
}
