//! `shadelab serve`: the server started on an ephemeral port (one per test binary) and driven
//! over HTTP: every endpoint, the pictures against the library's own renders, the pixel
//! breakdown against `shadelab eval --json`, the exports against `render` and `solve`, bad
//! parameters, path traversal, upload limits, and that it goes on after bad requests.

use crate::common::{meshes, scratch, shadelab_in, write};
use serde_json::Value;
use shadelab::render::probe::{F32_AGREEMENT, F64_AGREEMENT, pixel_terms_f64};
use shadelab::render::{Precision, RenderOptions, prepare, render};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::OnceLock;
use std::time::Duration;

/// The server of this test binary (started once, on a free port of 127.0.0.1).
fn server() -> SocketAddr {
    static ADDRESS: OnceLock<SocketAddr> = OnceLock::new();
    *ADDRESS.get_or_init(|| shadelab::serve::spawn_local().expect("the server binds 127.0.0.1:0"))
}

fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(Duration::from_secs(120)))
        .build()
        .into()
}

/// An answer: status, content type, headers we read, body.
struct Answer {
    status: u16,
    content_type: String,
    headers: Vec<(String, String)>,
    body: Vec<u8>,
}

impl Answer {
    fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    fn json(&self) -> Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&self.body)))
    }

    fn text(&self) -> String {
        String::from_utf8(self.body.clone()).expect("UTF-8")
    }

    fn png(&self) -> image::RgbImage {
        assert_eq!(
            self.content_type,
            "image/png",
            "{}",
            String::from_utf8_lossy(&self.body)
        );
        image::load_from_memory(&self.body).expect("a PNG").to_rgb8()
    }
}

fn answer(mut response: ureq::http::Response<ureq::Body>) -> Answer {
    let headers = response
        .headers()
        .iter()
        .map(|(n, v)| (n.as_str().to_string(), v.to_str().unwrap_or("").to_string()))
        .collect::<Vec<_>>();
    let content_type = response
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    Answer {
        status: response.status().as_u16(),
        content_type,
        headers,
        body: response
            .body_mut()
            .with_config()
            .limit(64 << 20)
            .read_to_vec()
            .expect("a body"),
    }
}

/// Percent-encodes a query value.
fn encode(s: &str) -> String {
    s.bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' => (b as char).to_string(),
            _ => format!("%{b:02X}"),
        })
        .collect()
}

fn query(pairs: &[(&str, &str)]) -> String {
    pairs
        .iter()
        .map(|(k, v)| format!("{k}={}", encode(v)))
        .collect::<Vec<_>>()
        .join("&")
}

fn get(path: &str, pairs: &[(&str, &str)]) -> Answer {
    let url = format!("http://{}{path}?{}", server(), query(pairs));
    answer(agent().get(&url).call().expect("the server answers"))
}

fn post(path: &str, body: &[u8]) -> Answer {
    let url = format!("http://{}{path}", server());
    answer(agent().post(&url).send(body).expect("the server answers"))
}

/// A request sent as raw bytes (no client normalizes its path); the status and the body.
fn raw(request: &[u8]) -> (u16, String) {
    let mut stream = TcpStream::connect(server()).expect("connects");
    stream.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    stream.write_all(request).unwrap();
    let mut text = Vec::new();
    let _ = stream.read_to_end(&mut text);
    let text = String::from_utf8_lossy(&text).into_owned();
    let status = text
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    (status, text)
}

/// A small view of the default scene with explicit lights (the page always sends them).
const LIT: &[(&str, &str)] = &[
    ("width", "96"),
    ("height", "72"),
    ("light", "-1,0.9,0.6"),
    ("ip", "0.85"),
    ("attenuation", "none"),
    ("light", "at:1.5,2.5,-1.5"),
    ("ip", "0.6,0.5,0.4"),
    ("attenuation", "lecture:1"),
    ("kd", "0.7,0.5,0.3"),
    ("ks", "0.6"),
    ("n", "24"),
];

fn with<'a>(base: &[(&'a str, &'a str)], more: &[(&'a str, &'a str)]) -> Vec<(&'a str, &'a str)> {
    let mut all = base.to_vec();
    all.extend_from_slice(more);
    all
}

#[test]
fn the_page_and_its_assets_are_served_embedded() {
    let page = get("/", &[]);
    assert_eq!(page.status, 200);
    assert!(page.content_type.starts_with("text/html"));
    let html = page.text();
    for asset in ["app.js", "style.css", "favicon.svg"] {
        assert!(html.contains(asset), "the page links {asset}");
        let a = get(&format!("/{asset}"), &[]);
        assert_eq!(a.status, 200, "{asset}");
        assert!(!a.body.is_empty());
    }
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "no CDN: everything is local"
    );
}

#[test]
fn nothing_but_the_embedded_assets_and_the_api_is_ever_served() {
    for path in [
        "/../Cargo.toml",
        "/%2e%2e/Cargo.toml",
        "/..%2fCargo.toml",
        "/%2e%2e%2fCargo.toml",
        "/src/lib.rs",
        "/Cargo.toml",
        "/assets/app.js",
        "/src/serve/assets/app.js",
        "//etc/passwd",
        "/api/../Cargo.toml",
        "/index.html/../../Cargo.toml",
        "/%2fetc%2fpasswd",
        "/..\\Cargo.toml",
        "/api/render/../../../../etc/passwd",
    ] {
        let (status, text) =
            raw(format!("GET {path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").as_bytes());
        assert!((400..500).contains(&status), "{path}: {status}");
        assert!(
            !text.contains("[package]") && !text.contains("root:") && !text.contains("pub mod"),
            "{path}"
        );
    }
    let missing = get("/no-such-page", &[]);
    assert_eq!(missing.status, 404);
    assert!(missing.json()["error"].as_str().unwrap().contains("no such page"));
}

#[test]
fn each_model_renders_the_picture_the_library_renders() {
    let mut scene = Scene::default_scene();
    (scene.width, scene.height) = (80, 60);
    let prepared = prepare(&scene).unwrap();
    for model in ShadingModel::ALL {
        let a = get(
            "/api/render",
            &[("width", "80"), ("height", "60"), ("model", model.name())],
        );
        assert_eq!(a.status, 200, "{}", String::from_utf8_lossy(&a.body));
        let picture = a.png();
        let expected = render(&prepared, &RenderOptions::new(model)).unwrap();
        let canvas = expected.framebuffer.to_canvas();
        assert_eq!(
            picture.as_raw().as_slice(),
            canvas.pixels.as_flattened(),
            "{}",
            model.name()
        );
        assert_eq!(
            a.header("x-shadelab-evaluations"),
            Some(expected.counts.evaluations.to_string().as_str())
        );
        assert_eq!(a.header("x-shadelab-evaluated-per"), Some(model.evaluated_per()));
        assert!(a.header("x-shadelab-render-ms").unwrap().parse::<f64>().unwrap() > 0.0);
    }
    let reference = get(
        "/api/render",
        &[("width", "80"), ("height", "60"), ("model", "reference")],
    );
    let expected = shadelab::render::reference(&prepared).unwrap().to_canvas();
    assert_eq!(
        reference.png().as_raw().as_slice(),
        expected.pixels.as_flattened()
    );
}

#[test]
fn all_four_models_stand_side_by_side() {
    let a = get(
        "/api/render",
        &[("width", "64"), ("height", "48"), ("model", "all")],
    );
    let picture = a.png();
    assert!(
        picture.width() > 4 * 64,
        "four panels in a row: {}",
        picture.width()
    );
    let frames: Value = serde_json::from_str(a.header("x-shadelab-frames").unwrap()).unwrap();
    let models: Vec<&str> = frames
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["model"].as_str().unwrap())
        .collect();
    assert_eq!(models, ["flat", "gouraud", "phong", "reference"]);
    // A mesh has no analytic reference: three panels.
    let mesh = get(
        "/api/render",
        &[
            ("object", "mesh:suzanne"),
            ("width", "64"),
            ("height", "48"),
            ("model", "all"),
        ],
    );
    let frames: Value = serde_json::from_str(mesh.header("x-shadelab-frames").unwrap()).unwrap();
    assert_eq!(frames.as_array().unwrap().len(), 3);
}

#[test]
fn every_listed_object_renders_with_wireframe_and_normals() {
    let objects = get("/api/objects", &[]).json();
    let list = objects["objects"].as_array().unwrap();
    assert!(list.len() >= 10, "{objects}");
    for o in list {
        let id = o["id"].as_str().unwrap();
        for normals in ["vertex", "face"] {
            let a = get(
                "/api/render",
                &[
                    ("object", id),
                    ("width", "64"),
                    ("height", "64"),
                    ("wireframe", "1"),
                    ("normals", normals),
                ],
            );
            assert_eq!(a.status, 200, "{id}: {}", String::from_utf8_lossy(&a.body));
            let plain = get(
                "/api/render",
                &[("object", id), ("width", "64"), ("height", "64")],
            )
            .png();
            assert_ne!(a.png(), plain, "{id}: the overlays draw something");
        }
        let defaults = get("/api/defaults", &[("object", id)]).json();
        assert_eq!(defaults["reference"], o["reference"], "{id}");
        assert!(
            defaults["lights"].as_array().is_some_and(|l| !l.is_empty()),
            "{id}"
        );
    }
}

#[test]
fn the_tessellation_slider_changes_the_sphere_and_only_the_sphere() {
    let coarse = get(
        "/api/render",
        &[
            ("width", "64"),
            ("height", "64"),
            ("tessellation", "3"),
            ("model", "flat"),
        ],
    );
    let fine = get(
        "/api/render",
        &[
            ("width", "64"),
            ("height", "64"),
            ("tessellation", "40"),
            ("model", "flat"),
        ],
    );
    let count = |a: &Answer| {
        a.header("x-shadelab-evaluations")
            .unwrap()
            .parse::<u64>()
            .unwrap()
    };
    assert!(
        count(&fine) > 10 * count(&coarse),
        "{} vs {}",
        count(&fine),
        count(&coarse)
    );
    let mesh = get("/api/render", &[("object", "mesh:teapot"), ("tessellation", "8")]);
    assert_eq!(mesh.status, 400);
    assert_eq!(mesh.json()["parameter"], "tessellation");
}

/// Runs the `eval` command the pixel answer gives, and returns its JSON.
fn eval_of(args: &Value) -> Value {
    let args: Vec<String> = args
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_str().unwrap().to_string())
        .collect();
    let dir = scratch();
    let run = shadelab_in(dir.path(), &args);
    assert_eq!(run.code, 0, "{args:?}: {}", run.stderr);
    serde_json::from_str(&run.stdout).unwrap()
}

/// Every key of `eval --json` holds exactly the same value in the pixel's answer.
fn assert_same_as_eval(pixel: &Value, eval: &Value, what: &str) {
    for (key, value) in eval.as_object().unwrap() {
        assert_eq!(&pixel[key], value, "{what}: `{key}`");
    }
}

#[test]
fn a_pixel_breakdown_equals_eval_json_exactly() {
    for precision in ["f64", "f32"] {
        for specular in ["phong", "blinn"] {
            for model in ["flat", "phong", "gouraud"] {
                let q = with(
                    LIT,
                    &[
                        ("model", model),
                        ("precision", precision),
                        ("specular", specular),
                        ("x", "40"),
                        ("y", "30"),
                    ],
                );
                let p = get("/api/pixel", &q).json();
                assert_eq!(p["covered"], true, "{p}");
                assert_eq!(p["precision"], precision);
                if model == "gouraud" {
                    for corner in p["corners"].as_array().unwrap() {
                        let args: Vec<Value> = shell_words(corner["eval"].as_str().unwrap());
                        assert_same_as_eval(
                            &corner["terms"],
                            &eval_of(&Value::from(args)),
                            "a Gouraud corner",
                        );
                    }
                } else {
                    assert_same_as_eval(&p, &eval_of(&p["eval_args"]), model);
                    // The lines shown are the lines `eval` prints.
                    let mut args: Vec<Value> = p["eval_args"].as_array().unwrap().clone();
                    args.pop();
                    let dir = scratch();
                    let run = shadelab_in(
                        dir.path(),
                        &args.iter().map(|a| a.as_str().unwrap()).collect::<Vec<_>>(),
                    );
                    let printed: Vec<&str> = run.stdout.lines().collect();
                    let shown: Vec<&str> = p["breakdown"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|l| l.as_str().unwrap())
                        .collect();
                    assert_eq!(printed, shown, "{model}");
                }
                let reference = &p["reference"];
                assert_eq!(reference["covered"], true);
                assert_same_as_eval(reference, &eval_of(&reference["eval_args"]), "the reference");
            }
        }
    }
}

/// Splits `shadelab eval …` back into arguments (single quotes only, as the server writes).
fn shell_words(command: &str) -> Vec<Value> {
    let mut words = Vec::new();
    let (mut word, mut quoted, mut any) = (String::new(), false, false);
    for c in command.chars() {
        match c {
            '\'' => {
                quoted = !quoted;
                any = true;
            }
            ' ' if !quoted => {
                if any || !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                }
                any = false;
            }
            c => word.push(c),
        }
    }
    if any || !word.is_empty() {
        words.push(word);
    }
    words.into_iter().skip(1).map(Value::from).collect()
}

#[test]
fn every_covered_pixels_breakdown_totals_to_the_rendered_pixel() {
    let mut scene = Scene::default_scene();
    (scene.width, scene.height) = (72, 54);
    let prepared = prepare(&scene).unwrap();
    for precision in [Precision::F64, Precision::F32] {
        let bound = match precision {
            Precision::F64 => F64_AGREEMENT,
            Precision::F32 => F32_AGREEMENT,
        };
        for model in ShadingModel::ALL {
            let options = RenderOptions {
                precision,
                ..RenderOptions::new(model)
            };
            let fb = render(&prepared, &options).unwrap().framebuffer;
            let mut covered = 0;
            for y in 0..fb.height() {
                for x in 0..fb.width() {
                    let Some(p) = pixel_terms_f64(&prepared, &options, &fb, x, y).unwrap() else {
                        assert!(!fb.is_covered(x, y));
                        continue;
                    };
                    covered += 1;
                    let weights: f64 = p.source.corners.iter().map(|c| c.weight).sum();
                    assert!((weights - 1.0).abs() < 1e-9, "weights sum to 1: {weights}");
                    let pixel = fb.get(x, y).channels();
                    for (a, b) in p.terms.total.channels().iter().zip(pixel) {
                        assert!(
                            (a - b).abs() <= bound,
                            "{model:?} {precision:?} ({x}, {y}): {a} vs {b}"
                        );
                    }
                }
            }
            assert!(covered > 1000, "{covered}");
        }
    }
}

#[test]
fn the_exported_scene_renders_with_shadelab_render_to_the_served_picture() {
    let dir = scratch();
    for object in ["default", "mesh:suzanne", "scene:highlight-plane"] {
        let q = with(
            LIT,
            &[
                ("object", object),
                ("model", "gouraud"),
                ("ia", "0.5"),
                ("specular", "blinn"),
            ],
        );
        let toml = get("/api/scene", &q);
        assert_eq!(toml.status, 200, "{}", toml.text());
        let path = write(dir.path(), "scene.toml", &toml.text());
        let out = dir.path().join("out.png");
        let run = shadelab_in(
            dir.path(),
            &[
                "render",
                path.to_str().unwrap(),
                "--model",
                "gouraud",
                "-o",
                out.to_str().unwrap(),
            ],
        );
        assert_eq!(run.code, 0, "{object}: {}\n{}", run.stderr, toml.text());
        let rendered = image::open(&out).unwrap().to_rgb8();
        assert_eq!(rendered, get("/api/render", &q).png(), "{object}");
    }
}

#[test]
fn the_exported_exercise_solves_to_the_pixels_numbers() {
    let dir = scratch();
    for (model, object) in [
        ("phong", "default"),
        ("flat", "default"),
        ("gouraud", "mesh:suzanne"),
        ("reference", "default"),
    ] {
        let q = with(
            LIT,
            &[("object", object), ("model", model), ("x", "48"), ("y", "36")],
        );
        let exercise = get("/api/exercise", &q);
        assert_eq!(exercise.status, 200, "{}", exercise.text());
        let path = write(dir.path(), "exercise.toml", &exercise.text());
        let run = shadelab_in(dir.path(), &["solve", path.to_str().unwrap(), "--json"]);
        assert_eq!(run.code, 0, "{model}: {}\n{}", run.stderr, exercise.text());
        let solution: Value = serde_json::from_str(&run.stdout).unwrap();
        for s in solution["solutions"].as_array().unwrap() {
            assert_eq!(s["expected_agrees"], true, "{model}: {s}");
        }
        if model != "gouraud" {
            let pixel = get("/api/pixel", &q).json();
            let total = solution["solutions"]
                .as_array()
                .unwrap()
                .iter()
                .find(|s| s["id"] == "total")
                .unwrap();
            assert_eq!(
                total["value"], pixel["total"],
                "{model}: the solver's total is the breakdown's"
            );
        }
    }
    let none = get("/api/exercise", &with(LIT, &[("x", "0"), ("y", "0")]));
    assert_eq!(none.status, 400, "the corner pixel shows the background");
}

#[test]
fn the_polar_diagram_samples_the_material() {
    let p = get(
        "/api/polar",
        &[("ks", "0.5"), ("n", "10"), ("kd", "0.3"), ("incidence", "30")],
    )
    .json();
    let angles = p["angles"].as_array().unwrap();
    assert_eq!(angles.len(), 181);
    let specular: Vec<f64> = p["specular"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let peak = specular
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap()
        .0;
    assert_eq!(angles[peak], 30.0, "the lobe peaks at the mirror angle");
    let blinn = get("/api/polar", &[("specular", "blinn"), ("incidence", "30")]).json();
    assert_eq!(blinn["specular_model"], "blinn");
}

#[test]
fn each_artefact_overlay_is_measured_and_drawn() {
    let small = [("width", "96"), ("height", "72")];
    let error = get(
        "/api/analysis",
        &with(&small, &[("overlay", "error"), ("model", "flat")]),
    )
    .json();
    assert!(error["metrics"]["rms"].as_f64().unwrap() > 0.0, "{error}");
    let phong = get(
        "/api/analysis",
        &with(&small, &[("overlay", "error"), ("model", "phong")]),
    )
    .json();
    assert!(
        phong["metrics"]["rms"].as_f64() < error["metrics"]["rms"].as_f64(),
        "Phong is closer to the reference than flat"
    );
    let mach = get(
        "/api/analysis",
        &with(&small, &[("overlay", "mach"), ("model", "flat")]),
    )
    .json();
    assert!(mach["rows"]["c0"].as_u64().unwrap() > 0, "{mach}");
    let highlight = get(
        "/api/analysis",
        &[
            ("object", "scene:highlight-plane"),
            ("overlay", "highlight"),
            ("model", "gouraud"),
        ],
    )
    .json();
    assert!(
        !highlight["missed_polygons"].as_array().unwrap().is_empty(),
        "{highlight}"
    );
    let seams = get(
        "/api/analysis",
        &[
            ("object", "scene:t-junction"),
            ("overlay", "tjunction"),
            ("model", "gouraud"),
        ],
    )
    .json();
    let junctions = seams["junctions"].as_array().unwrap();
    assert!(!junctions.is_empty(), "{seams}");
    let tolerance = seams["seam_tolerance"].as_f64().unwrap();
    for j in junctions {
        assert!(j["seam_unfixed"].as_f64().unwrap() > 100.0 * tolerance, "{j}");
        assert!(j["seam_subdivided"].as_f64().unwrap() <= tolerance, "{j}");
        assert!(j["seam_ghost_vertex"].as_f64().unwrap() <= tolerance, "{j}");
    }
    // Drawn over the picture, and the numbers ride along in a header.
    for (object, overlay) in [
        ("default", "error"),
        ("default", "mach"),
        ("scene:highlight-plane", "highlight"),
        ("scene:t-junction", "tjunction"),
    ] {
        let q = [
            ("object", object),
            ("model", "gouraud"),
            ("width", "96"),
            ("height", "72"),
        ];
        let plain = get("/api/render", &q).png();
        let drawn = get("/api/render", &with(&q, &[("overlay", overlay)]));
        assert!(drawn.header("x-shadelab-analysis").is_some(), "{overlay}");
        assert_ne!(drawn.png(), plain, "{overlay}");
    }
    for fix in ["subdivide", "ghost"] {
        let a = get(
            "/api/render",
            &[
                ("object", "scene:t-junction"),
                ("model", "gouraud"),
                ("fix", fix),
                ("overlay", "tjunction"),
            ],
        );
        assert_eq!(a.status, 200, "{fix}");
    }
    let no_reference = get("/api/render", &[("object", "mesh:teapot"), ("overlay", "error")]);
    assert_eq!(no_reference.status, 400);
    assert_eq!(no_reference.json()["parameter"], "overlay");
}

#[test]
fn bad_parameters_are_400_with_one_line_naming_the_parameter() {
    for (pairs, parameter) in [
        (vec![("kd", "-1")], "kd"),
        (vec![("kd", "sqrt(")], "kd"),
        (vec![("n", "nan")], "n"),
        (vec![("model", "toon")], "model"),
        (vec![("object", "mesh:../../etc/passwd")], "object"),
        (vec![("object", "upload:999")], "object"),
        (vec![("width", "0"), ("height", "10")], "width"),
        (vec![("width", "100000"), ("height", "100000")], "width"),
        (vec![("light", "0,0,0")], "light"),
        (
            vec![("light", "1,1,0"), ("attenuation", "lecture:1")],
            "attenuation",
        ),
        (
            vec![("light", "at:0,1,0"), ("attenuation", "lecture:-1")],
            "attenuation",
        ),
        (vec![("light", "1,1,0"), ("ip", "-2")], "ip"),
        (vec![("precision", "f16")], "precision"),
        (vec![("overlay", "glow")], "overlay"),
        (vec![("bogus", "1")], "bogus"),
        (vec![("x", "10")], "y"),
        (vec![("x", "5000"), ("y", "1")], "x"),
    ] {
        for endpoint in ["/api/render", "/api/pixel", "/api/scene"] {
            let a = get(endpoint, &pairs);
            assert_eq!(a.status, 400, "{endpoint} {pairs:?}: {}", a.text());
            assert_eq!(a.content_type, "application/json");
            assert!(!a.text().contains('\n'), "one line: {}", a.text());
            let j = a.json();
            assert_eq!(j["parameter"], parameter, "{endpoint} {pairs:?}: {j}");
            assert!(j["error"].as_str().unwrap().starts_with(parameter), "{j}");
        }
    }
    let outside = get(
        "/api/pixel",
        &[("width", "64"), ("height", "64"), ("x", "64"), ("y", "3")],
    );
    assert_eq!(outside.status, 400);
    assert_eq!(outside.json()["parameter"], "x");
}

#[test]
fn uploads_become_objects_and_over_the_limit_are_413() {
    let text = std::fs::read(meshes().join("suzanne.obj")).unwrap();
    let up = post("/api/upload?name=monkey.obj", &text);
    assert_eq!(up.status, 200, "{}", up.text());
    let j = up.json();
    let expected = shadelab::mesh::parse_obj(std::str::from_utf8(&text).unwrap(), "monkey.obj").unwrap();
    assert_eq!(j["polygons"], expected.mesh.polygon_count());
    assert_eq!(j["vertices"], expected.mesh.vertex_count());
    let id = j["id"].as_str().unwrap().to_string();
    let listed = get("/api/objects", &[]).json();
    assert!(
        listed["objects"]
            .as_array()
            .unwrap()
            .iter()
            .any(|o| o["id"] == id.as_str())
    );
    let picture = get(
        "/api/render",
        &[("object", &id), ("width", "64"), ("height", "64")],
    );
    assert_eq!(picture.status, 200, "{}", String::from_utf8_lossy(&picture.body));
    let scene = get("/api/scene", &[("object", &id)]).text();
    assert!(scene.contains("mesh = \"monkey.obj\""), "{scene}");

    // A declared length over the limit is refused before the body is read.
    let (status, text) = raw(
        format!(
            "POST /api/upload?name=big.obj HTTP/1.1\r\nHost: x\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
            shadelab::serve::UPLOAD_LIMIT + 1
        )
        .as_bytes(),
    );
    assert_eq!(status, 413, "{text}");
    assert!(text.contains(r#""parameter":"body""#), "{text}");
    // Without a declared length (chunked), the limit holds while reading.
    let mut stream = TcpStream::connect(server()).unwrap();
    stream.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    let chunk = vec![b'#'; 1 << 20];
    let _ = stream.write_all(
        b"POST /api/upload HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n",
    );
    for _ in 0..=shadelab::serve::UPLOAD_LIMIT >> 20 {
        if stream
            .write_all(format!("{:x}\r\n", chunk.len()).as_bytes())
            .is_err()
            || stream.write_all(&chunk).is_err()
            || stream.write_all(b"\r\n").is_err()
        {
            break;
        }
    }
    let _ = stream.write_all(b"0\r\n\r\n");
    let mut reply = Vec::new();
    let _ = stream.read_to_end(&mut reply);
    assert!(
        String::from_utf8_lossy(&reply).starts_with("HTTP/1.1 413"),
        "{}",
        String::from_utf8_lossy(&reply)
    );

    let bad = post("/api/upload?name=bad.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    assert_eq!(bad.status, 400);
    let message = bad.json()["error"].as_str().unwrap().to_string();
    assert!(message.contains("bad.obj"), "{message}");
}

#[test]
fn the_server_goes_on_after_bad_requests() {
    let garbage: [&[u8]; 6] = [
        b"NONSENSE\r\n\r\n",
        b"GET /api/render?kd=%FF%FE HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        b"GET /api/render?width=16&height=16&light=at:0,0,0 HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        b"DELETE /api/render HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        b"GET /api/pixel?x=1&y=1&width=16&height=16&light=at:0,1,0&attenuation=lecture-eye:1&viewer=infinite HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        b"POST /api/upload HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\nConnection: close\r\n\r\n\xff\xfe\x00\x01\x02",
    ];
    for request in garbage {
        let (status, text) = raw(request);
        assert!(status != 500, "{status}: {text}");
        let fine = get("/api/render", &[("width", "16"), ("height", "16")]);
        assert_eq!(
            fine.status,
            200,
            "still serving after {}",
            String::from_utf8_lossy(request)
        );
    }
    let long = format!(
        "GET /api/render?width=16&height=16&kd={}1 HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        "1%2B".repeat(12_000)
    );
    let (status, _) = raw(long.as_bytes());
    assert!(status != 500, "{status}");
    let fine = get("/api/render", &[("width", "32"), ("height", "32")]);
    assert_eq!(fine.status, 200, "still serving");
}
