//! Phong-term evaluations per second: the general `illum::shade` and the plan's specialized
//! kernel, in f32 and f64, with one and with eight lights, over a batch of surface points;
//! one point at a time (`Kernel::shade`) and eight side by side (`Kernel::shade_lanes`, the
//! path Phong shading's per-pixel pass takes), compiled for each instruction-set level this
//! processor has (`Simd`: baseline SSE2, AVX2, AVX-512). Criterion reports elements
//! (evaluations) per second.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;
use shadelab::illum::{Light, Lighting};
use shadelab::math::simd::{Simd, Vectorized};
use shadelab::math::{Real, Rgb, Vector3};
use shadelab::render::{Kernel, KernelUser, LANES, Lanes, Plan, Prepared, prepare, with_kernel};
use shadelab::scene::Scene;
use std::hint::black_box;

const POINTS: usize = 4096;

/// The default scene with `lights` directional lights.
fn scene(lights: usize) -> Prepared {
    let mut s = Scene::default_scene();
    let all = (0..lights)
        .map(|i| {
            let a = i as f64 * 0.7;
            Light::directional(DVec3::new(a.cos(), 1.0, a.sin()).normalize(), Rgb::grey(0.8)).unwrap()
        })
        .collect();
    s.lighting = Lighting::new(Rgb::grey(1.0), all).unwrap();
    prepare(&s).unwrap()
}

/// Points on the unit sphere with their normals.
fn points<T: Real>() -> Vec<(T::Vec3, T::Vec3)> {
    (0..POINTS)
        .map(|i| {
            let (u, v) = (i as f64 * 0.618, i as f64 * 0.377);
            let n = DVec3::new(u.cos() * v.sin(), v.cos(), u.sin() * v.sin()).normalize();
            (T::Vec3::from_f64(n + DVec3::Y), T::Vec3::from_f64(n))
        })
        .collect()
}

/// Every batch lit eight points at a time, for `Simd::run`: the sum of the lit red channels.
struct Batches<'a, T: Real, K> {
    kernel: &'a K,
    batches: &'a [(Lanes<T>, Lanes<T>)],
}

impl<T: Real, K: Kernel<T>> Vectorized for Batches<'_, T, K> {
    type Output = T;
    #[inline(always)]
    fn run(self) -> T {
        // a sum per lane, so the consumer adds no serial chain of its own to the kernel's
        let mut sums = [T::ZERO; LANES];
        for (p, n) in self.batches {
            let (colours, lit) = self.kernel.shade_lanes(0, black_box(p), black_box(n));
            for k in 0..LANES {
                sums[k] += if lit[k] { colours[k].r } else { T::ZERO };
            }
        }
        sums.into_iter().fold(T::ZERO, |a, b| a + b)
    }
}

struct Evaluate<'a, 'c, T: Real> {
    points: &'a [(T::Vec3, T::Vec3)],
    /// Eight points at a time, compiled for this level; `None`: one at a time.
    lanes: Option<Simd>,
    group: &'a mut criterion::BenchmarkGroup<'c, criterion::measurement::WallTime>,
    id: BenchmarkId,
}

impl<T: Real> KernelUser<T> for Evaluate<'_, '_, T> {
    type Output = ();
    fn run<K: Kernel<T>>(self, kernel: &K) {
        let points = self.points;
        if let Some(simd) = self.lanes {
            let batches: Vec<(Lanes<T>, Lanes<T>)> = points
                .chunks_exact(LANES)
                .map(|c| {
                    let a = |v: T::Vec3| [v.x(), v.y(), v.z()];
                    (Lanes::from_fn(|k| a(c[k].0)), Lanes::from_fn(|k| a(c[k].1)))
                })
                .collect();
            self.group.bench_function(self.id, |b| {
                b.iter(|| {
                    simd.run(Batches {
                        kernel,
                        batches: &batches,
                    })
                })
            });
            return;
        }
        self.group.bench_function(self.id, |b| {
            b.iter(|| {
                let mut sum = T::ZERO;
                for &(p, n) in points {
                    sum += kernel
                        .shade(0, black_box(p), black_box(n))
                        .map_or(T::ZERO, |c| c.r);
                }
                sum
            })
        });
    }
}

fn bench_precision<T: Real>(c: &mut Criterion) {
    let mut group = c.benchmark_group(format!("phong_terms_{}", T::NAME));
    group.throughput(Throughput::Elements(POINTS as u64));
    let points = points::<T>();
    for lights in [1, 8] {
        let prepared = scene(lights);
        let plan = Plan::of(&prepared);
        let levels = Simd::ALL.into_iter().filter(|s| s.available());
        let mut runs = vec![
            ("general".to_string(), true, None),
            ("specialized".to_string(), false, None),
        ];
        for simd in levels {
            runs.push((format!("general eight-lane {}", simd.name()), true, Some(simd)));
            runs.push((
                format!("specialized eight-lane {}", simd.name()),
                false,
                Some(simd),
            ));
        }
        for (name, full, lanes) in runs {
            let id = BenchmarkId::new(name, format!("{lights} lights"));
            let user = Evaluate::<T> {
                points: &points,
                lanes,
                group: &mut group,
                id,
            };
            with_kernel::<T, _>(&prepared, &plan, full, user);
        }
    }
    group.finish();
}

fn phong_terms(c: &mut Criterion) {
    bench_precision::<f32>(c);
    bench_precision::<f64>(c);
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = phong_terms
}
criterion_main!(benches);
