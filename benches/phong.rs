//! Phong-term evaluations per second: the general `illum::shade` and the plan's specialized
//! kernel, in f32 and f64, with one and with eight lights, over a batch of surface points;
//! one point at a time (`Kernel::shade`) and many side by side (`Kernel::shade_lanes`: eight,
//! the width Phong shading's per-pixel pass takes, and sixteen; and eight two batches a call,
//! `Kernel::shade_pair`), compiled for each
//! instruction-set level this processor has (`Simd`: baseline SSE2, AVX2, AVX-512), on one
//! thread and on two (the batch split in halves, as the renderer's bands split a frame).
//! Criterion reports elements (evaluations) per second.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;
use shadelab::illum::{Light, Lighting};
use shadelab::math::simd::{Simd, Vectorized};
use shadelab::math::{Real, Rgb, Vector3};
use shadelab::render::{Colours, Kernel, KernelUser, LANES, Lanes, Plan, Prepared, prepare, with_kernel};
use shadelab::scene::Scene;
use std::hint::black_box;

const POINTS: usize = 4096;

/// The two-thread rows light their points this many times over per iteration, each thread
/// its half: about a millisecond of work, which outweighs waking the second thread.
const PASSES: usize = 64;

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

/// Every batch lit `W` points at a time (two batches a call, `Kernel::shade_pair`, when
/// `PAIRS`), for `Simd::run`: the sum of the lit red channels.
struct Batches<'a, T: Real, K, const W: usize, const PAIRS: bool> {
    kernel: &'a K,
    batches: &'a [(Lanes<T, W>, Lanes<T, W>)],
}

impl<T: Real, K: Kernel<T>, const W: usize, const PAIRS: bool> Vectorized for Batches<'_, T, K, W, PAIRS> {
    type Output = T;
    #[inline(always)]
    fn run(self) -> T {
        // a sum per lane, so the consumer adds no serial chain of its own to the kernel's
        let mut sums = [T::ZERO; W];
        let mut add = |colours: &Colours<T, W>| {
            let lit = colours.lit();
            for k in 0..W {
                sums[k] += if lit[k] { colours.channels[0][k] } else { T::ZERO };
            }
        };
        if PAIRS {
            for pair in self.batches.chunks_exact(2) {
                let (first, second) = (&pair[0], &pair[1]);
                let (a, b) = self.kernel.shade_pair(
                    0,
                    (black_box(&first.0), black_box(&first.1)),
                    (black_box(&second.0), black_box(&second.1)),
                );
                add(&a);
                add(&b);
            }
        } else {
            for (p, n) in self.batches {
                add(&self.kernel.shade_lanes(0, black_box(p), black_box(n)));
            }
        }
        sums.into_iter().fold(T::ZERO, |a, b| a + b)
    }
}

/// `W` points side by side (two batches a call when `pairs`), compiled for `simd`, on
/// `threads` threads (1 or 2).
#[derive(Clone, Copy)]
struct Wide {
    simd: Simd,
    width: usize,
    threads: usize,
    pairs: bool,
}

impl Wide {
    fn name(self, general: bool) -> String {
        let kind = if general { "general" } else { "specialized" };
        let width = if self.width == LANES { "eight" } else { "sixteen" };
        let threads = if self.threads == 2 { ", two threads" } else { "" };
        let pairs = if self.pairs { ", two batches a call" } else { "" };
        format!("{kind} {width}-lane {}{threads}{pairs}", self.simd.name())
    }
}

struct Evaluate<'a, 'c, T: Real> {
    points: &'a [(T::Vec3, T::Vec3)],
    /// Many points at a time; `None`: one at a time.
    lanes: Option<Wide>,
    group: &'a mut criterion::BenchmarkGroup<'c, criterion::measurement::WallTime>,
    id: BenchmarkId,
}

impl<T: Real> Evaluate<'_, '_, T> {
    /// The points `W` at a time (two batches a call when `PAIRS`) as `wide` says.
    fn lanes<K: Kernel<T>, const W: usize, const PAIRS: bool>(self, kernel: &K, wide: Wide) {
        let batches: Vec<(Lanes<T, W>, Lanes<T, W>)> = self
            .points
            .chunks_exact(W)
            .map(|c| {
                let a = |v: T::Vec3| [v.x(), v.y(), v.z()];
                (Lanes::from_fn(|k| a(c[k].0)), Lanes::from_fn(|k| a(c[k].1)))
            })
            .collect();
        let passes = if wide.threads == 2 { PASSES } else { 1 };
        self.group
            .throughput(Throughput::Elements((passes * batches.len() * W) as u64));
        let simd = wide.simd;
        let run = |batches| {
            (0..passes).fold(T::ZERO, |sum, _| {
                sum + simd.run(Batches::<T, K, W, PAIRS> { kernel, batches })
            })
        };
        self.group.bench_function(self.id, |b| {
            b.iter(|| {
                if wide.threads == 2 {
                    let (a, b) = batches.split_at(batches.len() / 2);
                    let (a, b) = rayon::join(|| run(a), || run(b));
                    a + b
                } else {
                    run(&batches)
                }
            })
        });
    }
}

impl<T: Real> KernelUser<T> for Evaluate<'_, '_, T> {
    type Output = ();
    fn run<K: Kernel<T>>(self, kernel: &K) {
        let points = self.points;
        match self.lanes {
            Some(wide) if wide.pairs => return self.lanes::<K, LANES, true>(kernel, wide),
            Some(wide) if wide.width == LANES => return self.lanes::<K, LANES, false>(kernel, wide),
            Some(wide) => return self.lanes::<K, 16, false>(kernel, wide),
            None => {}
        }
        self.group.throughput(Throughput::Elements(POINTS as u64));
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
            // the general kernel calls `illum::shade` per lane: one width, one thread
            let general = Wide {
                simd,
                width: LANES,
                threads: 1,
                pairs: false,
            };
            runs.push((general.name(true), true, Some(general)));
            let shapes = [
                (LANES, 1, false),
                (16, 1, false),
                (LANES, 2, false),
                (16, 2, false),
                (LANES, 1, true),
                (LANES, 2, true),
            ];
            for (width, threads, pairs) in shapes {
                let wide = Wide {
                    simd,
                    width,
                    threads,
                    pairs,
                };
                runs.push((wide.name(false), false, Some(wide)));
            }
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
