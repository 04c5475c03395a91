//! `shadelab serve` under a slider drag: a few hundred requests to the HTTP API, each with a
//! new `k_d` (so no answer can be reused), timed from the request to the last byte of the
//! answer, over one kept-alive connection as a browser's page makes them. Reported: median,
//! p95 and max per endpoint, and the ratio of the render endpoint to the library's own render
//! of the same frame (`render_into` a reused framebuffer + 8-bit conversion, in this process),
//! measured interleaved request by request.
//!
//! `cargo bench --bench serve` (`SERVE_BENCH_REQUESTS=N` for another count; default 300).

use shadelab::illum::Material;
use shadelab::math::Rgb;
use shadelab::render::{RenderOptions, prepare, render_into};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use std::path::Path;
use std::time::{Duration, Instant};

const SIZE: u32 = 512;

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let i = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

struct Series {
    name: String,
    ms: Vec<f64>,
}

impl Series {
    fn new(name: &str) -> Series {
        Series {
            name: name.to_string(),
            ms: Vec::new(),
        }
    }

    fn time<T>(&mut self, f: impl FnOnce() -> T) -> T {
        let start = Instant::now();
        let out = f();
        self.ms.push(start.elapsed().as_secs_f64() * 1e3);
        out
    }

    fn row(&self) -> (f64, f64, f64) {
        let mut s = self.ms.clone();
        s.sort_by(f64::total_cmp);
        (percentile(&s, 0.5), percentile(&s, 0.95), *s.last().unwrap())
    }
}

/// `k_d` of the `i`-th request: a drag back and forth from 0.30 to 0.90.
fn kd(i: usize) -> f64 {
    let t = (i % 120) as f64 / 60.0;
    0.3 + 0.6 * if t <= 1.0 { t } else { 2.0 - t }
}

fn main() {
    let requests: usize = std::env::var("SERVE_BENCH_REQUESTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300);
    let address = shadelab::serve::spawn_local().expect("the server binds");
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .timeout_global(Some(Duration::from_secs(60)))
        .build()
        .into();
    let fetch = |query: &str| {
        let url = format!("http://{address}{query}");
        let mut response = agent.get(&url).call().expect("an answer");
        response
            .body_mut()
            .with_config()
            .limit(64 << 20)
            .read_to_vec()
            .expect("a body")
    };
    let teapot = format!("object=mesh:teapot&width={SIZE}&height={SIZE}&model=phong&light=-0.4,0.8,0.6&ip=1");
    let default = format!("object=default&width={SIZE}&height={SIZE}&model=phong");

    // The library's own frame, for the ratio: the same scene, lights and material.
    let mut scene = Scene::for_mesh(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/meshes/teapot.obj"
    )))
    .unwrap();
    (scene.width, scene.height) = (SIZE, SIZE);
    let mut prepared = prepare(&scene).unwrap();
    let base = prepared.objects[0].material;
    let options = RenderOptions::new(ShadingModel::Phong);
    let mut reuse = None;

    // Warm-up: the prepared-scene cache, the page caches, the thread pools.
    for i in 0..20 {
        fetch(&format!("/api/render?{teapot}&kd={:.4}", kd(i)));
        fetch(&format!("/api/render?{default}&kd={:.4}", kd(i)));
    }
    let mut series = [
        Series::new("render, teapot, Phong, 512²"),
        Series::new("library render (same frame, in-process)"),
        Series::new("render, default scene, Phong, 512²"),
        Series::new("pixel, teapot, Phong"),
        Series::new("polar"),
    ];
    let mut bytes = 0usize;
    for i in 0..requests {
        let k = kd(i);
        bytes += series[0]
            .time(|| fetch(&format!("/api/render?{teapot}&kd={k:.4}")))
            .len();
        series[1].time(|| {
            prepared.objects[0].material =
                Material::new(base.ambient(), Rgb::grey(k), base.specular(), base.shininess()).unwrap();
            let frame = render_into(&prepared, &options, reuse.take())
                .unwrap()
                .framebuffer;
            let canvas = frame.to_canvas();
            reuse = Some(frame);
            canvas
        });
        series[2].time(|| fetch(&format!("/api/render?{default}&kd={k:.4}")));
        if i % 3 == 0 {
            series[3].time(|| fetch(&format!("/api/pixel?{teapot}&kd={k:.4}&x=256&y=256")));
            series[4].time(|| fetch(&format!("/api/polar?kd={k:.4}&n=20")));
        }
    }
    println!(
        "shadelab serve: {requests} requests per render series over HTTP/1.1 keep-alive, {SIZE}×{SIZE}, PNG {} KB a frame",
        bytes / requests / 1024
    );
    println!(
        "{:<44} {:>8} {:>10} {:>10} {:>10}",
        "series", "requests", "median ms", "p95 ms", "max ms"
    );
    for s in &series {
        let (median, p95, max) = s.row();
        println!(
            "{:<44} {:>8} {:>10.2} {:>10.2} {:>10.2}",
            s.name,
            s.ms.len(),
            median,
            p95,
            max
        );
    }
    let ratios: Vec<f64> = series[0]
        .ms
        .iter()
        .zip(&series[1].ms)
        .map(|(h, l)| h / l)
        .collect();
    let mut sorted = ratios.clone();
    sorted.sort_by(f64::total_cmp);
    println!(
        "render endpoint / library render, request by request: median {:.2}×, quartiles {:.2}–{:.2}×",
        percentile(&sorted, 0.5),
        percentile(&sorted, 0.25),
        percentile(&sorted, 0.75)
    );
}
