//! The speed/accuracy sweep (`shadelab tradeoff`): the lecture's claims on a tiny default
//! scene (Gouraud and Phong converge as tessellation rises, flat's error stays large), the
//! reference against itself, the Pareto front, the two answers on synthetic data, and the
//! CLI's files and exit codes.

use shadelab::raster::Interpolation;
use shadelab::render::{Precision, prepare, reference};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use shadelab::tradeoff::{
    self, Config, ERROR_TIE, ErrorMetrics, ReferenceKind, Row, Sweep, SweepSpec, Timing, error_metrics,
};
use std::sync::OnceLock;

const LEVELS: [f64; 4] = [1.0, 2.0, 4.0, 8.0];

/// The default scene at 64 × 48, the three models at levels 1–8, f64, screen-linear, one run.
fn small_sweep() -> &'static Sweep {
    static SWEEP: OnceLock<Sweep> = OnceLock::new();
    SWEEP.get_or_init(|| {
        let spec = SweepSpec {
            levels: LEVELS.to_vec(),
            precisions: vec![Precision::F64],
            interpolations: vec![Interpolation::ScreenLinear],
            timing: Timing::once(1, 0),
            size: Some((64, 48)),
            ..SweepSpec::default()
        };
        tradeoff::run(&Scene::default_scene(), &spec, &mut |_, _| {}).unwrap()
    })
}

/// RMS errors of one model, by level.
fn errors(model: ShadingModel) -> Vec<f64> {
    let sweep = small_sweep();
    LEVELS
        .iter()
        .map(|&level| {
            let row = sweep
                .rows
                .iter()
                .find(|r| r.config.model == model && r.config.level == level)
                .unwrap();
            row.rms().unwrap()
        })
        .collect()
}

fn metrics_at_finest(model: ShadingModel) -> ErrorMetrics {
    let sweep = small_sweep();
    let row = sweep
        .rows
        .iter()
        .find(|r| r.config.model == model && r.config.level == 8.0)
        .unwrap();
    row.error.unwrap()
}

#[test]
fn the_sweep_compares_against_the_analytic_reference() {
    let sweep = small_sweep();
    assert_eq!(sweep.reference, ReferenceKind::Analytic);
    assert_eq!(sweep.rows.len(), 3 * LEVELS.len());
    assert!(
        sweep
            .rows
            .iter()
            .all(|r| r.error.is_some_and(|e| e.compared > 1000))
    );
}

#[test]
fn gouraud_and_phong_errors_fall_as_tessellation_rises() {
    for model in [ShadingModel::Gouraud, ShadingModel::Phong] {
        let e = errors(model);
        assert!(
            e.windows(2).all(|w| w[1] < w[0]),
            "{} RMS at levels {LEVELS:?} should fall: {e:?} (measured about 4.9e-2, 2.3e-2, 6.1e-3, \
             1.6e-3 for Gouraud and 1.5e-2, 3.0e-3, 9.4e-4, 2.1e-4 for Phong)",
            model.name()
        );
    }
    for model in [ShadingModel::Gouraud, ShadingModel::Phong] {
        let interior: Vec<f64> = LEVELS
            .iter()
            .map(|&l| {
                let r = small_sweep()
                    .rows
                    .iter()
                    .find(|r| r.config.model == model && r.config.level == l);
                r.unwrap().error.unwrap().rms_interior.unwrap()
            })
            .collect();
        assert!(
            interior.windows(2).all(|w| w[1] < w[0]),
            "{} interior RMS (silhouettes left out) should fall too: {interior:?}",
            model.name()
        );
    }
    let phong = errors(ShadingModel::Phong);
    assert!(
        phong[3] < 1e-3,
        "Phong at level 8 is within 1e-3 RMS of the reference: {phong:?}"
    );
}

#[test]
fn flat_error_stays_large_as_the_lecture_says() {
    let (flat, gouraud, phong) = (
        errors(ShadingModel::Flat),
        errors(ShadingModel::Gouraud),
        errors(ShadingModel::Phong),
    );
    for i in 0..LEVELS.len() {
        assert!(
            flat[i] > phong[i],
            "flat RMS above Phong's at level {}: {flat:?} vs {phong:?}",
            LEVELS[i]
        );
    }
    assert!(
        flat[3] > 3.0 * gouraud[3] && flat[3] > 10.0 * phong[3],
        "at level 8 flat's RMS (about 8e-3) stays several times Gouraud's (1.6e-3) and Phong's (2e-4): \
         {flat:?} {gouraud:?} {phong:?}"
    );
    // The lecture: "the artefact remains although the polygon number is increased" — the
    // facets stay visible: many pixels stay more than 1/255 off.
    let (f, p) = (
        metrics_at_finest(ShadingModel::Flat),
        metrics_at_finest(ShadingModel::Phong),
    );
    assert!(
        f.off_share > 0.2 && p.off_share < 0.02,
        "at level 8, about 31 % of flat's pixels and under 1 % of Phong's are off by more than 1/255: \
         flat {:.3}, Phong {:.3}",
        f.off_share,
        p.off_share
    );
}

#[test]
fn the_reference_agrees_with_itself() {
    let mut scene = Scene::default_scene();
    (scene.width, scene.height) = (64, 48);
    let exact = reference(&prepare(&scene).unwrap()).unwrap();
    let m = error_metrics(&exact, &exact).unwrap();
    assert_eq!(
        (m.rms, m.max_abs, m.off_share, m.coverage_mismatch),
        (0.0, 0.0, 0.0, 0)
    );
    assert_eq!(m.compared as usize, exact.covered_count());
}

/// Whether `a` is faster and more accurate than `b` beyond the tie tolerance.
fn better(a: &Row, b: &Row) -> bool {
    let (ea, eb) = (a.rms().unwrap(), b.rms().unwrap());
    a.ms_per_frame < b.ms_per_frame && ea < eb - ERROR_TIE * ea.max(eb)
}

#[test]
fn the_pareto_front_is_non_dominated_and_everything_else_is_dominated() {
    let sweep = small_sweep();
    let front = sweep.front();
    assert!(!front.is_empty());
    for r in &sweep.rows {
        let dominated = sweep.rows.iter().any(|o| better(o, r));
        if r.pareto {
            assert!(!dominated, "on the front but dominated: {r:?}");
        }
    }
    for r in sweep.rows.iter().filter(|r| !r.pareto) {
        let beaten = sweep.rows.iter().any(|o| {
            let (eo, er) = (o.rms().unwrap(), r.rms().unwrap());
            o.ms_per_frame <= r.ms_per_frame && eo <= er + ERROR_TIE * eo.max(er) && !std::ptr::eq(o, r)
        });
        assert!(
            beaten,
            "off the front but nothing is as fast and as accurate: {r:?}"
        );
    }
    // Fastest first; along the front, the error falls.
    for pair in front.windows(2) {
        assert!(pair[0].ms_per_frame <= pair[1].ms_per_frame);
        assert!(pair[1].rms().unwrap() <= pair[0].rms().unwrap() * (1.0 + ERROR_TIE));
    }
}

/// A synthetic sweep: rows with the given (model, ms, rms).
fn synthetic(points: &[(ShadingModel, f64, f64)]) -> Sweep {
    let rows = points
        .iter()
        .map(|&(model, ms, rms)| Row {
            config: Config {
                model,
                level: 1.0,
                precision: Precision::F64,
                interpolation: Interpolation::ScreenLinear,
            },
            tessellation: String::new(),
            polygons: 0,
            ms_per_frame: ms,
            ms_band: (ms, ms),
            round_ms: vec![ms],
            samples_ms: vec![ms],
            evaluations: 0,
            pixels: 0,
            fragments: 0,
            error: Some(ErrorMetrics {
                rms,
                max_abs: rms,
                off_share: 0.0,
                compared: 1,
                coverage_mismatch: 0,
                rms_interior: Some(rms),
                interior: 1,
            }),
            pareto: false,
            tied: Vec::new(),
        })
        .collect();
    let mut sweep = Sweep {
        scene: "synthetic".into(),
        width: 1,
        height: 1,
        reference: ReferenceKind::Analytic,
        reference_pixels: 1,
        timing: Timing::default(),
        levels: vec![1.0],
        rows,
        warnings: Vec::new(),
    };
    sweep.mark_front();
    sweep
}

#[test]
fn budget_and_error_bound_choose_correctly_on_synthetic_data() {
    use ShadingModel::*;
    let sweep = synthetic(&[
        (Flat, 1.0, 0.10),
        (Gouraud, 2.0, 0.05),
        (Flat, 3.0, 0.06),
        (Phong, 8.0, 0.01),
    ]);
    let pareto: Vec<bool> = sweep.rows.iter().map(|r| r.pareto).collect();
    assert_eq!(
        pareto,
        [true, true, false, true],
        "(3 ms, 0.06) is beaten by (2 ms, 0.05)"
    );
    let ms = |r: Option<&Row>| r.map(|r| r.ms_per_frame);
    // Most accurate within a budget.
    assert_eq!(
        ms(sweep.most_accurate_within(0.5)),
        None,
        "nothing renders in 0.5 ms"
    );
    assert_eq!(
        ms(sweep.most_accurate_within(1.0)),
        Some(1.0),
        "the budget is inclusive"
    );
    assert_eq!(
        ms(sweep.most_accurate_within(5.0)),
        Some(2.0),
        "0.05 beats 0.06 and 0.10"
    );
    assert_eq!(ms(sweep.most_accurate_within(100.0)), Some(8.0));
    // Cheapest under an error bound.
    assert_eq!(ms(sweep.cheapest_under_error(0.2)), Some(1.0));
    assert_eq!(
        ms(sweep.cheapest_under_error(0.06)),
        Some(2.0),
        "2 ms at 0.05 is cheaper than 3 ms"
    );
    assert_eq!(
        ms(sweep.cheapest_under_error(0.01)),
        Some(8.0),
        "the bound is inclusive"
    );
    assert_eq!(ms(sweep.cheapest_under_error(0.001)), None);
}

use crate::common::shadelab;

const QUICK: [&str; 10] = [
    "tradeoff", "--size", "48x36", "--levels", "0.5,1", "--runs", "1", "--warmup", "0", "--quiet",
];

#[test]
fn the_cli_prints_the_table_and_writes_csv_json_and_png() {
    let scratch = crate::common::scratch();
    let dir = scratch.path().join("out");
    let mut args = QUICK.to_vec();
    args.extend(["--out", dir.to_str().unwrap(), "--budget-ms", "1000"]);
    let out = shadelab(&args);
    let stdout = &out.stdout;
    assert_eq!(out.code, 0, "{stdout}\n{}", out.stderr);
    assert!(
        stdout.contains("ms/frame") && stdout.contains("Pareto front"),
        "{stdout}"
    );
    assert!(stdout.contains("most accurate within 1000 ms/frame"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("model,level,"), "{}", lines[0]);
    assert_eq!(
        lines.len(),
        1 + 3 * 2 * 2 * 2,
        "header + models × levels × precisions × interpolations"
    );
    let header: Vec<&str> = lines[0].split(',').collect();
    let column = |name: &str| header.iter().position(|&h| h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.iter().skip(1).map(|l| l.split(',').collect()).collect();
    assert!(
        rows.iter().any(|r| r[column("pareto")] == "true"),
        "some row is on the front"
    );
    // interleaved rounds: at least 3, at most the default 7, the same for every row; the
    // time inside its noise band
    let number = |r: &Vec<&str>, name: &str| r[column(name)].parse::<f64>().unwrap();
    for r in &rows {
        let rounds = number(r, "rounds");
        assert!(
            (3.0..=7.0).contains(&rounds) && rounds == number(&rows[0], "rounds"),
            "{r:?}"
        );
        assert!(
            number(r, "ms_low") <= number(r, "ms_per_frame")
                && number(r, "ms_per_frame") <= number(r, "ms_high"),
            "{r:?}"
        );
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    assert_eq!(json["rows"].as_array().unwrap().len(), 24);
    assert_eq!(json["reference"], "analytic");
    let png = std::fs::read(dir.join("tradeoff.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn an_unreachable_error_bound_exits_1() {
    let scratch = crate::common::scratch();
    let dir = scratch.path().join("out");
    let mut args = QUICK.to_vec();
    args.extend([
        "--models",
        "flat",
        "--out",
        dir.to_str().unwrap(),
        "--max-error",
        "0",
    ]);
    let out = shadelab(&args);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(out.stdout.contains("no configuration reaches"));
}

#[test]
fn bad_input_exits_2_with_a_one_line_message() {
    let scratch = crate::common::scratch();
    let dir = scratch.path().join("out");
    let out_dir = dir.to_str().unwrap();
    let cases: [&[&str]; 7] = [
        &["tradeoff", "--size", "0x0", "--out", out_dir],
        &["tradeoff", "--size", "wide", "--out", out_dir],
        &["tradeoff", "--models", "toon", "--out", out_dir],
        &["tradeoff", "/no/such/scene.toml", "--out", out_dir],
        &["tradeoff", "--runs", "0", "--out", out_dir],
        &["tradeoff", "--levels", "-1", "--out", out_dir],
        &["tradeoff", "--budget-ms", "-1", "--out", out_dir],
    ];
    for args in cases {
        let out = shadelab(args);
        let stderr = &out.stderr;
        assert_eq!(out.code, 2, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
    for args in [
        &["tradeoff", "--size", "0x0"][..],
        &["tradeoff", "/no/such/scene.toml"][..],
    ] {
        let stderr = shadelab(args).stderr;
        assert_eq!(stderr.trim().lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with("shadelab: error:"), "{stderr}");
    }
    assert!(!dir.exists(), "nothing is written on bad input");
}

#[test]
fn an_obj_is_swept_at_one_level_against_the_stated_fallback() {
    let obj = crate::common::meshes().join("spot.obj");
    let spec = SweepSpec {
        models: vec![ShadingModel::Phong],
        precisions: vec![Precision::F64],
        timing: Timing::once(1, 0),
        size: Some((48, 36)),
        ..SweepSpec::default()
    };
    let sweep = tradeoff::run(&Scene::for_mesh(&obj).unwrap(), &spec, &mut |_, _| {}).unwrap();
    assert_eq!(sweep.reference, ReferenceKind::PhongF64Finest);
    assert_eq!(sweep.levels, [1.0], "an OBJ has no tessellation axis");
    let rms: Vec<f64> = sweep.rows.iter().map(|r| r.rms().unwrap()).collect();
    assert_eq!(rms.len(), 2);
    assert_eq!(
        rms[1], 0.0,
        "Phong f64 perspective-correct is the fallback reference itself: {rms:?}"
    );
}
