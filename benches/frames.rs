//! Frames at 1024 × 1024: the teapot, the Stanford bunny and the 64 × 32 UV sphere (the meshes
//! in `tests/meshes/`), in each model
//! and precision; and the plan's saving: a diffuse-only scene against the same scene forced
//! through the full model.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use shadelab::illum::Material;
use shadelab::math::Rgb;
use shadelab::render::{PlanChoice, Precision, Prepared, RenderOptions, prepare, render};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use std::path::{Path, PathBuf};

const SIZE: u32 = 1024;

fn prepared(mut scene: Scene) -> Prepared {
    scene.width = SIZE;
    scene.height = SIZE;
    prepare(&scene).unwrap()
}

fn mesh_scene(path: &Path) -> Scene {
    Scene::for_mesh(path).unwrap()
}

/// The peers' UV sphere: 64 slices, 32 stacks, exact normals.
fn sphere_scene() -> Scene {
    Scene::peer_uv_sphere(64, 32).unwrap()
}

fn scenes() -> Vec<(&'static str, Prepared)> {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut out = vec![(
        "teapot",
        prepared(mesh_scene(&crate_dir.join("tests/meshes/teapot.obj"))),
    )];
    out.push((
        "bunny",
        prepared(mesh_scene(&crate_dir.join("tests/meshes/stanford-bunny.obj"))),
    ));
    out.push(("uv_sphere_64x32", prepared(sphere_scene())));
    out
}

fn frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame_1024");
    group.sample_size(10);
    for (name, scene) in scenes() {
        for model in ShadingModel::ALL {
            for precision in [Precision::F32, Precision::F64] {
                let options = RenderOptions {
                    precision,
                    ..RenderOptions::new(model)
                };
                let id = BenchmarkId::new(name, format!("{}_{}", model.title(), precision.name()));
                group.bench_function(id, |b| b.iter(|| render(&scene, &options).unwrap()));
            }
        }
    }
    group.finish();
}

/// The teapot with `k_s = 0`, Phong, drawn with the plan's kernel and with the full model.
fn plan_saving(c: &mut Criterion) {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut scene = mesh_scene(&crate_dir.join("tests/meshes/teapot.obj"));
    let plastic = Material::plastic();
    scene.objects[0].material = Material::new(
        plastic.ambient(),
        plastic.diffuse(),
        Rgb::grey(0.0),
        plastic.shininess(),
    )
    .unwrap();
    let scene = prepared(scene);
    let mut group = c.benchmark_group("diffuse_only_teapot_phong_1024");
    group.sample_size(10);
    for precision in [Precision::F32, Precision::F64] {
        for (name, plan) in [
            ("plan", PlanChoice::Specialized),
            ("full_model", PlanChoice::Full),
        ] {
            let options = RenderOptions {
                precision,
                plan,
                ..RenderOptions::new(ShadingModel::Phong)
            };
            group.bench_function(BenchmarkId::new(name, precision.name()), |b| {
                b.iter(|| render(&scene, &options).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, frames, plan_saving);
criterion_main!(benches);
