//! The render plan and the parallel renderer: the plan reads the scene right, the kernels
//! specialized to it give the image of the general model, and neither the number of bands
//! nor the number of threads changes a pixel.

use glam::DVec3;
use proptest::prelude::*;
use shadelab::illum::{Attenuation, DistanceFrom, Light, LightSource, Lighting, Material};
use shadelab::math::{Real, Rgb, Vector3};
use shadelab::raster::Interpolation;
use shadelab::render::{
    Kernel, KernelUser, LANES, Lanes, Plan, PlanChoice, Precision, Prepared, Render, RenderOptions, lit,
    prepare, render, render_into, render_picture, with_kernel,
};
use shadelab::scene::{Scene, ViewerKind};
use shadelab::shading::ShadingModel;

const MODELS: [ShadingModel; 3] = [ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong];

/// The default scene (sphere over a floor) at 96 × 72, with its lighting and materials
/// replaced.
fn scene(lighting: Lighting<f64>, material: Material<f64>, viewer: ViewerKind) -> Prepared {
    let mut s = Scene::default_scene();
    s.width = 96;
    s.height = 72;
    s.lighting = lighting;
    s.viewer = viewer;
    for o in &mut s.objects {
        o.material = material;
    }
    prepare(&s).unwrap()
}

fn grey(v: f64) -> Rgb<f64> {
    Rgb::grey(v)
}

fn directional() -> Light<f64> {
    Light::directional(DVec3::new(-1.0, 0.9, 0.6).normalize(), Rgb::new(0.9, 0.8, 0.7)).unwrap()
}

fn point(at: DVec3) -> Light<f64> {
    Light::point(at, Rgb::new(0.6, 0.7, 0.8)).unwrap()
}

fn plastic_rgb() -> Material<f64> {
    Material::new(grey(0.1), Rgb::new(0.7, 0.5, 0.3), grey(0.5), 32.0).unwrap()
}

/// The scenes of the equality test, each named, with what its plan must say.
fn scenes() -> Vec<(&'static str, Prepared)> {
    let diffuse_only = Material::new(grey(0.1), Rgb::new(0.7, 0.5, 0.3), grey(0.0), 32.0).unwrap();
    let grey_material = Material::new(grey(0.1), grey(0.6), grey(0.4), 20.0).unwrap();
    let grey_light = Light::directional(DVec3::new(0.3, 1.0, 0.5).normalize(), grey(0.9)).unwrap();
    let points = vec![
        point(DVec3::new(1.5, 2.5, -1.5)),
        point(DVec3::new(-2.0, 1.0, 2.0)),
    ];
    let attenuated: Vec<Light<f64>> = points
        .iter()
        .map(|l| {
            l.with_attenuation(Attenuation::lecture(1.0, DistanceFrom::Light).unwrap())
                .unwrap()
        })
        .collect();
    vec![
        (
            "diffuse only",
            scene(
                Lighting::new(grey(1.0), vec![directional()]).unwrap(),
                diffuse_only,
                ViewerKind::Local,
            ),
        ),
        (
            "directional light, infinite viewer",
            scene(
                Lighting::new(grey(1.0), vec![directional()]).unwrap(),
                plastic_rgb(),
                ViewerKind::Infinite,
            ),
        ),
        (
            "point lights, local viewer, no ambient",
            scene(
                Lighting::new(grey(0.0), points.clone()).unwrap(),
                plastic_rgb(),
                ViewerKind::Local,
            ),
        ),
        (
            "point lights with attenuation",
            scene(
                Lighting::new(grey(1.0), attenuated).unwrap(),
                plastic_rgb(),
                ViewerKind::Local,
            ),
        ),
        (
            "grey",
            scene(
                Lighting::new(grey(1.0), vec![grey_light]).unwrap(),
                grey_material,
                ViewerKind::Local,
            ),
        ),
        (
            "mixed lights, RGB",
            scene(
                Lighting::new(grey(0.5), vec![directional(), points[0]]).unwrap(),
                plastic_rgb(),
                ViewerKind::Local,
            ),
        ),
    ]
}

fn options(model: ShadingModel, precision: Precision, plan: PlanChoice) -> RenderOptions {
    RenderOptions {
        precision,
        plan,
        ..RenderOptions::new(model)
    }
}

/// Same pixels, same polygons, same counts. Colours are compared as numbers (`==`): the
/// only difference the specialized kernels are allowed is the sign of a zero.
fn assert_same(a: &Render, b: &Render, what: &str) {
    assert_eq!(
        a.framebuffer.polygons, b.framebuffer.polygons,
        "{what}: polygon ids"
    );
    for (i, (x, y)) in a.framebuffer.colour.iter().zip(&b.framebuffer.colour).enumerate() {
        assert!(x == y, "{what}: pixel {i}: {x:?} vs {y:?}");
    }
    assert_eq!(a.counts, b.counts, "{what}: counts");
    assert_eq!(
        a.degenerate_points, b.degenerate_points,
        "{what}: degenerate points"
    );
}

#[test]
fn the_plan_reads_terms_constant_inputs_and_channels_from_the_scene() {
    let s = scenes();
    let plan = |i: usize| Plan::of(&s[i].1);
    assert!(!plan(0).specular && plan(0).ambient && plan(0).constant_l && !plan(0).constant_v);
    assert!(plan(1).specular && plan(1).constant_l && plan(1).constant_v && !plan(1).grey);
    assert!(!plan(2).ambient && !plan(2).constant_l && !plan(2).attenuation && plan(2).specializable());
    assert!(plan(3).attenuation && !plan(3).specializable());
    assert!(plan(4).grey);
    assert!(!plan(5).constant_l && !plan(5).grey);
    assert!(!plan(0).transmission && !plan(0).blinn);
}

#[test]
fn specialized_kernels_give_the_image_of_the_full_model() {
    for (name, prepared) in scenes() {
        for model in MODELS {
            for precision in [Precision::F32, Precision::F64] {
                let fast = render(&prepared, &options(model, precision, PlanChoice::Specialized)).unwrap();
                let full = render(&prepared, &options(model, precision, PlanChoice::Full)).unwrap();
                assert!(fast.counts.pixels > 0, "{name}: something is drawn");
                assert_same(&fast, &full, &format!("{name}, {model:?}, {precision:?}"));
            }
        }
    }
}

#[test]
fn bands_and_threads_do_not_change_the_image() {
    let (_, prepared) = scenes().swap_remove(5);
    for model in MODELS {
        for interpolation in [Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect] {
            let mut o = options(model, Precision::F32, PlanChoice::Specialized);
            o.interpolation = interpolation;
            let one_band = render(&prepared, &RenderOptions { bands: 1, ..o }).unwrap();
            let single = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
            let single_thread = single.install(|| render(&prepared, &o)).unwrap();
            for bands in [0, 2, 7, 72, 1000] {
                let many = rayon::ThreadPoolBuilder::new().num_threads(4).build().unwrap();
                let banded = many
                    .install(|| render(&prepared, &RenderOptions { bands, ..o }))
                    .unwrap();
                let what = format!("{model:?}, {interpolation:?}, {bands} bands");
                assert_same(&one_band, &banded, &what);
                assert_same(&single_thread, &banded, &what);
            }
        }
    }
}

/// A rendering thread keeps its band buffers (depth, and a picture's colours and ids) from
/// one band and frame to the next, and clears only the rows the last band's spans touched.
/// So a thread that drew a larger scene, in another size and other bands, must draw the next
/// scene exactly as a fresh thread does: were a row written to left out, its stale depth
/// would hide polygons and its stale ids show in the picture.
#[test]
fn a_thread_reusing_its_band_buffers_draws_the_next_scene_as_a_fresh_thread_does() {
    use shadelab::framebuffer::Export;
    let big = {
        let mut s = Scene::default_scene();
        (s.width, s.height) = (96, 72);
        prepare(&s).unwrap()
    };
    let small = {
        let mut s = Scene::default_scene();
        (s.width, s.height) = (64, 48);
        s.objects.truncate(1);
        prepare(&s).unwrap()
    };
    let export = Export::default();
    for model in MODELS {
        for precision in [Precision::F32, Precision::F64] {
            let o = options(model, precision, PlanChoice::Specialized);
            let (first, then) = (RenderOptions { bands: 3, ..o }, RenderOptions { bands: 5, ..o });
            let fresh = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
            let expected = fresh.install(|| {
                (
                    render(&small, &then).unwrap(),
                    render_picture(&small, &then, export).unwrap(),
                )
            });
            let reused = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
            let (linear, picture) = reused.install(|| {
                render(&big, &first).unwrap();
                render_picture(&big, &first, export).unwrap();
                (
                    render(&small, &then).unwrap(),
                    render_picture(&small, &then, export).unwrap(),
                )
            });
            let what = format!("{model:?}, {precision:?}");
            assert_same(&expected.0, &linear, &what);
            assert_eq!(
                picture.framebuffer.canvas, expected.1.framebuffer.canvas,
                "{what}: picture"
            );
            assert_eq!(picture.counts, expected.1.counts, "{what}: picture counts");
        }
    }
}

/// `render_picture` quantizes each band as it is drawn; its bytes must be those of the linear
/// framebuffer exported afterwards, for every export (encoding, row order), precision and
/// band count, with the same counts.
#[test]
fn a_picture_holds_the_bytes_of_the_framebuffer_exported_in_every_export() {
    use shadelab::framebuffer::{Encoding, Export, Rows};
    for (name, prepared) in scenes() {
        for model in MODELS {
            for precision in [Precision::F32, Precision::F64] {
                let o = options(model, precision, PlanChoice::Specialized);
                let linear = render(&prepared, &o).unwrap();
                for encoding in [Encoding::Linear, Encoding::Srgb] {
                    for rows in [Rows::TopDown, Rows::BottomUp] {
                        for bands in [0, 3] {
                            let export = Export { encoding, rows };
                            let o = RenderOptions { bands, ..o };
                            let picture = render_picture(&prepared, &o, export).unwrap();
                            let what = format!("{name}, {model:?}, {precision:?}, {export:?}, {bands} bands");
                            assert_eq!(
                                picture.framebuffer.canvas,
                                linear.framebuffer.to_canvas_as(export),
                                "{what}"
                            );
                            assert_eq!(picture.counts, linear.counts, "{what}: counts");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn render_explain_shows_no_specular_for_a_diffuse_only_scene() {
    let scratch = crate::common::scratch();
    let text = shadelab::scene::DEFAULT_SCENE
        .replace("ks = 0.5", "ks = 0.0")
        .replace("ks = 0.35", "ks = 0.0");
    crate::common::write(scratch.path(), "diffuse.toml", &text);
    let run = crate::common::shadelab_in(
        scratch.path(),
        &["render", "--explain", "-o", "diffuse.png", "diffuse.toml"],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(
        run.stdout.contains("specular      none (every k_s = 0)"),
        "{}",
        run.stdout
    );
    assert!(run.stdout.contains("kernel        specialized"), "{}", run.stdout);
}

#[test]
fn rendering_into_an_earlier_frame_gives_the_same_image() {
    let s = scenes();
    let first = render(
        &s[1].1,
        &options(ShadingModel::Phong, Precision::F32, PlanChoice::Specialized),
    )
    .unwrap();
    for model in MODELS {
        let o = options(model, Precision::F64, PlanChoice::Specialized);
        let fresh = render(&s[5].1, &o).unwrap();
        let reused = render_into(&s[5].1, &o, Some(first.framebuffer.clone())).unwrap();
        assert_same(&fresh, &reused, &format!("{model:?}"));
    }
}

/// The benchmark scenes at 128 × 128 in the peers' set-up: the teapot, the Stanford bunny and
/// the 64 × 32 UV sphere.
fn benchmark_scenes() -> Vec<(String, Prepared)> {
    let meshes = crate::common::meshes();
    [
        Scene::for_mesh(&meshes.join("teapot.obj")).unwrap(),
        Scene::for_mesh(&meshes.join("stanford-bunny.obj")).unwrap(),
        Scene::peer_uv_sphere(64, 32).unwrap(),
    ]
    .into_iter()
    .map(|mut s| {
        s.width = 128;
        s.height = 128;
        (s.name.clone(), prepare(&s).unwrap())
    })
    .collect()
}

#[test]
fn the_f32_fast_path_stays_within_1_over_255_of_f64_on_the_benchmark_scenes() {
    for (name, prepared) in benchmark_scenes() {
        for model in MODELS {
            let fast = render(
                &prepared,
                &options(model, Precision::F32, PlanChoice::Specialized),
            )
            .unwrap();
            let reference = render(&prepared, &options(model, Precision::F64, PlanChoice::Full)).unwrap();
            assert_eq!(
                fast.framebuffer.polygons, reference.framebuffer.polygons,
                "{name} {model:?}"
            );
            let worst = fast
                .framebuffer
                .colour
                .iter()
                .zip(&reference.framebuffer.colour)
                .map(|(a, b)| (a.r - b.r).abs().max((a.g - b.g).abs()).max((a.b - b.b).abs()))
                .fold(0.0, f64::max);
            assert!(worst < 1.0 / 255.0, "{name} {model:?}: {worst}");
        }
    }
}

/// Runs [`Kernel::shade_lanes`] and [`Kernel::shade`] on the same points and compares them;
/// and [`Kernel::shade_pair`] of two blocks against `shade_lanes` of each.
struct LanesAgainstScalar<T: Real> {
    points: Vec<(T::Vec3, T::Vec3)>,
}

/// The points of `block` as lanes: positions, normals.
fn lanes_of<T: Real>(block: &[(T::Vec3, T::Vec3)]) -> (Lanes<T>, Lanes<T>) {
    (
        Lanes::from_fn(|k| block[k].0.to_array()),
        Lanes::from_fn(|k| block[k].1.to_array()),
    )
}

impl<T: Real> KernelUser<T> for LanesAgainstScalar<T> {
    type Output = Result<(), String>;

    fn run<K: Kernel<T>>(self, kernel: &K) -> Result<(), String> {
        // the same bits in every channel (NaN where undefined, the sign of a zero), widened
        // exactly to f64
        let bits = |c: &Rgb<T>| c.to_f64().channels().map(f64::to_bits);
        let same = |a: &Rgb<T>, b: &Rgb<T>| lit(a) == lit(b) && bits(a) == bits(b);
        for pair in self.points.chunks_exact(2 * LANES) {
            let ((p0, n0), (p1, n1)) = (lanes_of::<T>(&pair[..LANES]), lanes_of::<T>(&pair[LANES..]));
            let (first, second) = kernel.shade_pair(0, (&p0, &n0), (&p1, &n1));
            let (first, second) = (first.lanes(), second.lanes());
            let alone = [
                kernel.shade_lanes(0, &p0, &n0).lanes(),
                kernel.shade_lanes(0, &p1, &n1).lanes(),
            ];
            for (b, (paired, alone)) in [first, second].iter().zip(&alone).enumerate() {
                for k in 0..LANES {
                    if !same(&paired[k], &alone[k]) {
                        return Err(format!("pair {b}, lane {k}: {:?} vs {:?}", paired[k], alone[k]));
                    }
                }
            }
        }
        for block in self.points.chunks_exact(LANES) {
            let (p, n) = lanes_of::<T>(block);
            let colours = kernel.shade_lanes(0, &p, &n);
            let lit = colours.lit();
            let colours = colours.lanes();
            for (k, &(p, n)) in block.iter().enumerate() {
                match kernel.shade(0, p, n) {
                    Some(c) if lit[k] && c.channels() == colours[k].channels() => {}
                    None if !lit[k] => {}
                    one => {
                        return Err(format!(
                            "lane {k}, p {p:?}, n {n:?}: {one:?} vs {:?}",
                            (lit[k], colours[k])
                        ));
                    }
                }
            }
        }
        Ok(())
    }
}

/// A coordinate: ordinary, tiny, huge, zero or not a number (so lanes fail where `shade` does).
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -3.0..3.0f64,
        1 => Just(0.0),
        1 => -1e-30..1e-30f64,
        1 => prop_oneof![Just(f64::NAN), Just(1e30), Just(-1e35)],
    ]
}

proptest! {
    #![proptest_config(crate::common::config(24))]

    /// The specialized kernels light eight points at a time (vectorized) exactly as they light
    /// one, and two such batches a call as one batch: every plan of the equality scenes, f32
    /// and f64, points on and off the scene, with zero, tiny, huge and NaN normals and points
    /// on the point lights.
    #[test]
    fn eight_points_at_a_time_and_two_batches_a_call_are_lit_as_one_at_a_time_bit_for_bit(
        raw in proptest::collection::vec(proptest::array::uniform6(coordinate()), LANES * 4),
        on_light in 0..LANES * 4,
    ) {
        for (name, prepared) in scenes() {
            let plan = Plan::of(&prepared);
            let mut points: Vec<(DVec3, DVec3)> = raw
                .iter()
                .map(|c| (DVec3::new(c[0], c[1], c[2]), DVec3::new(c[3], c[4], c[5])))
                .collect();
            // One point exactly on a point light (L undefined there), when the scene has one.
            if let Some(l) = prepared.lighting.lights.iter().find_map(|l| match *l.source() {
                LightSource::Point { position } => Some(position),
                LightSource::Directional { .. } => None,
            }) {
                points[on_light].0 = l;
            }
            let f32_points = points.iter().map(|&(p, n)| (p.as_vec3(), n.as_vec3())).collect();
            let f32_result = with_kernel::<f32, _>(&prepared, &plan, false, LanesAgainstScalar::<f32> { points: f32_points });
            prop_assert!(f32_result.is_ok(), "{name}, f32: {:?}", f32_result);
            let f64_result = with_kernel::<f64, _>(&prepared, &plan, false, LanesAgainstScalar::<f64> { points });
            prop_assert!(f64_result.is_ok(), "{name}, f64: {:?}", f64_result);
        }
    }
}
