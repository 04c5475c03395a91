//! The render pipeline and the three shading models on scenes and real meshes: what each
//! model guarantees, the evaluation counts, f32 against f64, the analytic reference, and bad
//! input through the CLI.

use glam::DVec3;
use proptest::prelude::*;
use shadelab::framebuffer::Framebuffer;
use shadelab::illum::{Viewer, shade};
use shadelab::raster::{Interpolation, PolygonIdBuffer};
use shadelab::render::{Precision, Prepared, RenderOptions, prepare, reference, render};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use std::collections::HashMap;

fn scene(text: &str) -> Prepared {
    prepare(&Scene::parse("test.toml", text).unwrap()).unwrap()
}

use crate::common::meshes;

/// A small version of the default scene.
fn small_default(width: u32, height: u32) -> Prepared {
    let mut s = Scene::default_scene();
    s.width = width;
    s.height = height;
    prepare(&s).unwrap()
}

fn draw(p: &Prepared, model: ShadingModel) -> shadelab::render::Render {
    render(p, &RenderOptions::new(model)).unwrap()
}

/// Pixels grouped by the polygon that covers them.
fn by_polygon(fb: &Framebuffer) -> HashMap<u32, Vec<usize>> {
    let mut groups: HashMap<u32, Vec<usize>> = HashMap::new();
    for (i, &id) in fb.polygons.as_slice().iter().enumerate() {
        if id != PolygonIdBuffer::NONE {
            groups.entry(id).or_default().push(i);
        }
    }
    groups
}

#[test]
fn a_flat_shaded_polygon_is_uniform() {
    let p = small_default(160, 120);
    let r = draw(&p, ShadingModel::Flat);
    for pixels in by_polygon(&r.framebuffer).values() {
        let first = r.framebuffer.colour[pixels[0]];
        assert!(pixels.iter().all(|&i| r.framebuffer.colour[i] == first));
    }
}

#[test]
fn gouraud_interior_is_a_convex_combination_of_the_vertex_colours() {
    let p = small_default(160, 120);
    let r = draw(&p, ShadingModel::Gouraud);
    // The vertex colours, computed independently with illum::shade.
    let mut polygons = Vec::new();
    for (o, object) in p.objects.iter().enumerate() {
        for q in 0..object.mesh.polygon_count() {
            let colours: Vec<_> = object
                .mesh
                .polygon(q)
                .iter()
                .map(|&v| {
                    let viewer = Viewer::Position(p.camera.eye());
                    let n = object.mesh.normals().unwrap()[v];
                    shade(
                        &p.lighting,
                        &p.objects[o].material,
                        object.mesh.position(v),
                        n,
                        &viewer,
                    )
                    .unwrap()
                })
                .collect();
            polygons.push(colours);
        }
    }
    let tol = 1e-9;
    for (id, pixels) in by_polygon(&r.framebuffer) {
        let colours = &polygons[id as usize];
        for &i in &pixels {
            for (ch, c) in r.framebuffer.colour[i].channels().into_iter().enumerate() {
                let max = colours.iter().map(|v| v.channels()[ch]).fold(f64::MIN, f64::max);
                let min = colours.iter().map(|v| v.channels()[ch]).fold(f64::MAX, f64::min);
                assert!(
                    c <= max + tol && c >= min - tol,
                    "polygon {id}: {c} not in [{min}, {max}]"
                );
            }
        }
    }
}

const PLANE: &str = r#"
[image]
width = 96
height = 72
[camera]
eye = [0.3, 2.0, 3.0]
target = [0.0, 0.0, 0.0]
viewer = "infinite"
[[lights]]
direction = [-0.5, 1.0, 0.3]
[materials.m]
kd = [0.6, 0.4, 0.2]
ks = 0.5
n = 8
[[objects]]
primitive = "plane"
divisions = 3
size = 2.0
material = "m"
"#;

#[test]
fn phong_on_a_plane_with_a_directional_light_and_a_non_local_viewer_equals_flat() {
    let p = scene(PLANE);
    let (flat, phong) = (draw(&p, ShadingModel::Flat), draw(&p, ShadingModel::Phong));
    assert!(phong.counts.pixels > 1000);
    for (a, b) in flat.framebuffer.colour.iter().zip(&phong.framebuffer.colour) {
        for (x, y) in a.channels().iter().zip(b.channels()) {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}");
        }
    }
}

#[test]
fn evaluation_counts_are_one_per_polygon_vertex_and_pixel() {
    let p = small_default(160, 120);
    let flat = draw(&p, ShadingModel::Flat);
    let gouraud = draw(&p, ShadingModel::Gouraud);
    let phong = draw(&p, ShadingModel::Phong);
    assert_eq!(flat.counts.evaluations, flat.counts.polygons);
    assert!(gouraud.counts.evaluations <= p.vertex_count() as u64 && gouraud.counts.evaluations > 0);
    assert_eq!(phong.counts.evaluations, phong.counts.pixels);
    assert!(flat.counts.evaluations < phong.counts.evaluations);
    // Every model covers the same pixels: coverage does not depend on shading.
    assert_eq!(flat.counts.pixels, gouraud.counts.pixels);
    assert_eq!(flat.counts.pixels, phong.counts.pixels);
}

#[test]
fn f32_render_stays_within_1_over_255_of_f64_on_every_pixel() {
    let p = small_default(120, 90);
    for model in ShadingModel::ALL {
        let r64 = render(&p, &RenderOptions::new(model)).unwrap();
        let r32 = render(
            &p,
            &RenderOptions {
                precision: Precision::F32,
                ..RenderOptions::new(model)
            },
        )
        .unwrap();
        let worst = r64
            .framebuffer
            .colour
            .iter()
            .zip(&r32.framebuffer.colour)
            .flat_map(|(a, b)| {
                a.channels()
                    .into_iter()
                    .zip(b.channels())
                    .map(|(x, y)| (x - y).abs())
            })
            .fold(0.0, f64::max);
        assert!(worst < 1.0 / 255.0, "{model:?}: {worst}");
    }
}

/// RMS colour difference over the pixels both cover.
fn rms_against(reference: &Framebuffer, fb: &Framebuffer) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            if fb.is_covered(x, y) && reference.is_covered(x, y) {
                let (a, b) = (fb.get(x, y), reference.get(x, y));
                sum += a
                    .channels()
                    .iter()
                    .zip(b.channels())
                    .map(|(p, q)| (p - q).powi(2))
                    .sum::<f64>()
                    / 3.0;
                n += 1;
            }
        }
    }
    (sum / n as f64).sqrt()
}

const SPHERE: &str = r#"
[image]
width = 80
height = 80
[camera]
eye = [0.0, 0.0, 4.0]
target = [0.0, 0.0, 0.0]
[[lights]]
direction = [-1.0, 1.0, 1.0]
[materials.m]
kd = 0.7
ks = 0.4
n = 16
[[objects]]
primitive = "uv_sphere"
stacks = STACKS
slices = SLICES
normals = "exact"
material = "m"
"#;

#[test]
fn phong_converges_to_the_analytic_reference_as_tessellation_grows() {
    let mut errors = Vec::new();
    for (stacks, slices) in [(6, 12), (16, 32), (48, 96)] {
        let p = scene(
            &SPHERE
                .replace("STACKS", &stacks.to_string())
                .replace("SLICES", &slices.to_string()),
        );
        let exact = reference(&p).unwrap();
        errors.push(rms_against(&exact, &draw(&p, ShadingModel::Phong).framebuffer));
    }
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "{errors:?}");
    assert!(errors[2] < 2e-3, "{errors:?}");
}

#[test]
fn the_reference_needs_exact_surfaces() {
    let text = format!(
        "[[objects]]\nmesh = \"{}\"\nmaterial = \"m\"\n[materials.m]\n",
        meshes().join("spot.obj").display()
    );
    let p = scene(&text);
    assert!(reference(&p).is_err());
}

#[test]
fn real_meshes_render_in_all_three_models_with_finite_colours() {
    for name in ["teapot.obj", "suzanne.obj", "spot.obj", "fandisk.obj"] {
        let p = prepare(&{
            let mut s = Scene::for_mesh(&meshes().join(name)).unwrap();
            s.width = 64;
            s.height = 64;
            s
        })
        .unwrap();
        for model in ShadingModel::ALL {
            let r = draw(&p, model);
            assert!(
                r.counts.pixels > 300,
                "{name} {model:?}: {} pixels",
                r.counts.pixels
            );
            assert!(
                r.framebuffer.colour.iter().all(|c| c.all(f64::is_finite)),
                "{name} {model:?}"
            );
        }
    }
}

#[test]
fn the_teapot_renders_from_a_scene_file_naming_it() {
    let scratch = crate::common::scratch();
    let dir = scratch.path();
    std::fs::copy(meshes().join("teapot.obj"), dir.join("teapot.obj")).unwrap();
    let text = "[image]\nwidth = 64\nheight = 48\n[materials.m]\n[[objects]]\nmesh = \"teapot.obj\"\nmaterial = \"m\"\nweld = true\n";
    std::fs::write(dir.join("scene.toml"), text).unwrap();
    let p = prepare(&Scene::load(&dir.join("scene.toml")).unwrap()).unwrap();
    assert!(p.vertex_count() < 3644, "welded");
    for model in ShadingModel::ALL {
        assert!(draw(&p, model).counts.pixels > 100);
    }
}

#[test]
fn a_floor_crossing_the_near_plane_is_clipped_not_dropped() {
    // The camera stands on a huge floor: most of it lies behind the near plane.
    let text = "[image]\nwidth = 64\nheight = 48\n[camera]\neye = [0, 0.5, 0]\ntarget = [0, 0.3, -2]\nnear = 0.1\nfar = 100\n\
        [materials.m]\n[[objects]]\nprimitive = \"plane\"\nsize = 200\nmaterial = \"m\"\n";
    let r = draw(&scene(text), ShadingModel::Gouraud);
    // The floor fills the lower part of the image and nothing else.
    let fb = &r.framebuffer;
    assert!(fb.is_covered(32, 47) && !fb.is_covered(32, 0));
    assert!(fb.colour.iter().all(|c| c.all(f64::is_finite)));
}

#[test]
fn perspective_correct_interpolation_changes_gouraud_but_not_coverage() {
    let p = small_default(120, 90);
    let linear = draw(&p, ShadingModel::Gouraud);
    let options = RenderOptions {
        interpolation: Interpolation::PerspectiveCorrect,
        ..RenderOptions::new(ShadingModel::Gouraud)
    };
    let correct = render(&p, &options).unwrap();
    assert_eq!(linear.framebuffer.polygons, correct.framebuffer.polygons);
    assert_ne!(linear.framebuffer.colour, correct.framebuffer.colour);
}

proptest! {
    #![proptest_config(crate::common::config(12))]
    #[test]
    fn random_cameras_give_finite_images_and_the_same_coverage_in_every_model(
        azimuth in 0.0..360.0f64, elevation in -80.0..80.0f64, distance in 0.3..12.0f64
    ) {
        let (a, e) = (azimuth.to_radians(), elevation.to_radians());
        let eye = DVec3::new(a.cos() * e.cos(), e.sin(), a.sin() * e.cos()) * distance + DVec3::new(0.0, 0.5, 0.0);
        let mut s = Scene::default_scene();
        s.width = 48;
        s.height = 36;
        s.camera.look_at = Some((eye, DVec3::new(0.0, 0.5, 0.0), DVec3::Y));
        let p = prepare(&s).unwrap();
        let flat = draw(&p, ShadingModel::Flat);
        let phong = draw(&p, ShadingModel::Phong);
        prop_assert_eq!(&flat.framebuffer.polygons, &phong.framebuffer.polygons);
        prop_assert!(phong.framebuffer.colour.iter().all(|c| c.all(f64::is_finite)));
    }
}

fn shadelab(args: &[&str]) -> (i32, String, String) {
    let r = crate::common::shadelab(args);
    (r.code, r.stdout, r.stderr)
}

#[test]
fn render_bad_input_exits_2_naming_the_file_and_writes_nothing() {
    let scratch = crate::common::scratch();
    let dir = scratch.path();
    let bad_obj = dir.join("bad.obj");
    std::fs::write(&bad_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").unwrap();
    let bad_scene = dir.join("bad.toml");
    std::fs::write(&bad_scene, "[image]\nwidth = 0\n").unwrap();
    let out = dir.join("never.png");
    let o = out.to_str().unwrap();
    for (args, names) in [
        (
            vec!["render", "--mesh", bad_obj.to_str().unwrap(), "-o", o],
            "bad.obj",
        ),
        (vec!["render", bad_scene.to_str().unwrap(), "-o", o], "bad.toml:2"),
        (
            vec!["render", "/nonexistent/scene.toml", "-o", o],
            "/nonexistent/scene.toml",
        ),
    ] {
        let (code, _, err) = shadelab(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(names), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists());
    }
}

#[test]
fn render_compare_writes_the_three_models_with_their_counts() {
    let scratch = crate::common::scratch();
    let out = scratch.path().join("compare.png");
    let (code, stdout, err) = shadelab(&["render", "--compare", "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let image = image::open(&out).unwrap();
    assert!(image.width() > 3 * 480);
    for model in ["Flat", "Gouraud", "Phong"] {
        assert!(stdout.contains(model), "{stdout}");
    }
}

#[test]
fn a_huge_floor_under_a_tiny_near_plane_is_guard_band_clipped_not_an_error() {
    // Without the guard band, vertices just past the near plane land ~1e11 pixels off screen.
    let text = "[image]\nwidth = 200\nheight = 150\n[camera]\neye = [0, 0.01, 0]\ntarget = [0, 0, -1]\n\
        near = 0.00001\nfar = 1000\n[[lights]]\ndirection = [0, 1, 0]\n[materials.m]\n\
        [[objects]]\nprimitive = \"plane\"\nsize = 10000\ndivisions = 1\nmaterial = \"m\"\n";
    let p = scene(text);
    for model in ShadingModel::ALL {
        let r = draw(&p, model);
        let fb = &r.framebuffer;
        // The floor fills the lower half up to the horizon, and nothing above it.
        assert!(
            fb.is_covered(100, 149) && fb.is_covered(0, 100) && !fb.is_covered(100, 10),
            "{model:?}"
        );
        assert!(fb.colour.iter().all(|c| c.all(f64::is_finite)));
    }
}

/// `--cull` decides back faces before the models light: on a closed sphere (whose back faces
/// the depth test hides anyway) the image is the one without culling, while flat lights only
/// the polygons it draws and Gouraud fewer vertices; and no model lights more than before.
#[test]
fn culling_back_faces_before_lighting_keeps_the_image_and_lights_only_front_faces() {
    let mut scene = Scene::peer_uv_sphere(24, 12).unwrap();
    (scene.width, scene.height) = (96, 80);
    let p = prepare(&scene).unwrap();
    for model in ShadingModel::ALL {
        for pixel_centre in [
            shadelab::raster::PixelCentre::Half,
            shadelab::raster::PixelCentre::Integer,
        ] {
            let all = render(
                &p,
                &RenderOptions {
                    pixel_centre,
                    ..RenderOptions::new(model)
                },
            )
            .unwrap();
            let culled = RenderOptions {
                cull_back_faces: true,
                pixel_centre,
                ..RenderOptions::new(model)
            };
            let culled = render(&p, &culled).unwrap();
            let what = format!("{model:?}, {pixel_centre:?}");
            assert_eq!(
                culled.framebuffer.to_canvas(),
                all.framebuffer.to_canvas(),
                "{what}"
            );
            assert!(
                culled.counts.polygons < all.counts.polygons,
                "{what}: back faces are not drawn"
            );
            match model {
                ShadingModel::Flat => assert_eq!(culled.counts.evaluations, culled.counts.polygons, "{what}"),
                ShadingModel::Gouraud => {
                    assert!(culled.counts.evaluations < all.counts.evaluations, "{what}")
                }
                ShadingModel::Phong => {
                    assert_eq!(culled.counts.evaluations, all.counts.evaluations, "{what}")
                }
            }
        }
    }
}

/// `--simd`: every instruction-set level this processor has renders the same PNG, byte for
/// byte (the teapot and the default scene, each model, f32 and f64, screen-linear and
/// perspective-correct); an unknown level is bad input (exit 2, the flag named, no file).
#[test]
fn every_simd_level_renders_the_same_png_bytes_and_an_unknown_level_exits_2_naming_the_flag() {
    use shadelab::math::simd::Simd;
    let dir = crate::common::scratch();
    let teapot = meshes().join("teapot.obj").display().to_string();
    let levels: Vec<Simd> = Simd::ALL.into_iter().filter(|s| s.available()).collect();
    for missing in Simd::ALL.into_iter().filter(|s| !s.available()) {
        eprintln!("this processor has no {}: not compared", missing.name());
    }
    let mut compared = 0;
    for mesh in [Some(teapot.as_str()), None] {
        for model in ["flat", "gouraud", "phong"] {
            for precision in ["f32", "f64"] {
                for interpolation in ["linear", "perspective"] {
                    let mut first: Option<Vec<u8>> = None;
                    for simd in &levels {
                        let out = dir.path().join(format!("{}.png", simd.name()));
                        let out = out.display().to_string();
                        let mut args = vec!["--simd", simd.name(), "render", "--model", model];
                        args.extend(["--precision", precision, "--interpolation", interpolation]);
                        args.extend(["--size", "192x160", "-o", &out]);
                        if let Some(mesh) = mesh {
                            args.extend(["--mesh", mesh]);
                        }
                        let run = crate::common::shadelab(&args);
                        assert_eq!(run.code, 0, "{args:?}: {}", run.stderr);
                        let bytes = std::fs::read(&out).expect("the PNG");
                        match &first {
                            None => first = Some(bytes),
                            Some(first) => {
                                assert!(first == &bytes, "{args:?}: not the baseline's bytes");
                                compared += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(compared, 24 * (levels.len() - 1));
    let out = dir.path().join("never.png");
    let run = crate::common::shadelab(&["--simd", "sse9", "render", "-o", &out.display().to_string()]);
    assert_eq!(run.code, 2, "{run:?}");
    assert!(
        run.stderr.contains("--simd") && run.stderr.contains("sse9"),
        "{}",
        run.stderr
    );
    assert!(!out.exists());
}
