//! The specialized kernels against `illum::shade`, point by point, over random scenes.

use super::{KernelChoice, KernelInputs, KernelUser, Needs, lit, run_with_kernel};
use crate::illum::{Light, LightSource, Lighting, Material, Viewer, shade};
use crate::math::simd::{Simd, Vectorized};
use crate::math::{Real, Rgb, Vector3};
use crate::shading::Kernel;
use crate::shading::lanes::{LANES, Lanes};
use glam::DVec3;
use proptest::prelude::*;

/// The colour (or `None`) the kernel gives each point of object 0.
struct ShadeEach<T: Real> {
    points: Vec<(T::Vec3, T::Vec3)>,
}

impl<T: Real> KernelUser<T> for ShadeEach<T> {
    type Output = Vec<Option<Rgb<T>>>;
    fn run<K: Kernel<T>>(self, kernel: &K) -> Self::Output {
        self.points.iter().map(|&(p, n)| kernel.shade(0, p, n)).collect()
    }
}

/// The colour (or `None`) the kernel gives each point of object 0, `W` points at a time
/// ([`Kernel::shade_lanes`]) compiled for `simd`.
struct ShadeLanes<T: Real, const W: usize> {
    points: Vec<(T::Vec3, T::Vec3)>,
    simd: Simd,
}

impl<T: Real, const W: usize> KernelUser<T> for ShadeLanes<T, W> {
    type Output = Vec<Option<Rgb<T>>>;
    fn run<K: Kernel<T>>(self, kernel: &K) -> Self::Output {
        self.simd.run(Blocks::<T, K, W> {
            kernel,
            points: &self.points,
        })
    }
}

/// [`ShadeLanes`]' work, for [`Simd::run`].
struct Blocks<'a, T: Real, K, const W: usize> {
    kernel: &'a K,
    points: &'a [(T::Vec3, T::Vec3)],
}

impl<T: Real, K: Kernel<T>, const W: usize> Vectorized for Blocks<'_, T, K, W> {
    type Output = Vec<Option<Rgb<T>>>;
    #[inline(always)]
    fn run(self) -> Self::Output {
        let mut out = Vec::with_capacity(self.points.len());
        for block in self.points.chunks_exact(W) {
            let p = Lanes::<T, W>::from_fn(|k| block[k].0.to_array());
            let n = Lanes::<T, W>::from_fn(|k| block[k].1.to_array());
            let colours = self.kernel.shade_lanes(0, &p, &n).lanes();
            out.extend(colours.into_iter().map(|c| lit(&c).then_some(c)));
        }
        out
    }
}

/// What a specialized kernel must compute for these inputs (as the render plan reads it).
fn needs(inputs: &KernelInputs<'_>) -> Needs {
    let (lighting, m) = (inputs.lighting, &inputs.materials[0]);
    let colours = [lighting.ambient, m.ambient(), m.diffuse(), m.specular()];
    Needs {
        specular: !lighting.lights.is_empty() && !m.specular().all(|c| c == 0.0),
        point_lights: lighting
            .lights
            .iter()
            .any(|l| matches!(l.source(), LightSource::Point { .. })),
        local_viewer: matches!(inputs.viewer, Viewer::Position(_)),
        grey: colours.iter().all(|c| c.is_grey()) && lighting.lights.iter().all(|l| l.intensity().is_grey()),
        ambient: !lighting.ambient.times(m.ambient()).all(|c| c == 0.0),
    }
}

/// The specialized kernel's colours and `illum::shade`'s at the same points, in precision `T`:
/// equal as numbers (only the sign of a zero may differ), or both undefined.
fn compare<T: Real>(inputs: &KernelInputs<'_>, points: &[(DVec3, DVec3)]) -> Result<(), TestCaseError> {
    let lighting: Lighting<T> = inputs.lighting.convert();
    let material: Material<T> = inputs.materials[0].convert();
    let viewer: Viewer<T> = inputs.viewer.convert();
    let points: Vec<(T::Vec3, T::Vec3)> = points
        .iter()
        .map(|&(p, n)| (T::Vec3::from_f64(p), T::Vec3::from_f64(n)))
        .collect();
    let choice = KernelChoice::Specialized(needs(inputs));
    let fast = run_with_kernel::<T, _>(
        inputs,
        choice,
        ShadeEach::<T> {
            points: points.clone(),
        },
    );
    for (&(p, n), &fast) in points.iter().zip(&fast) {
        let general = shade(&lighting, &material, p, n, &viewer).ok();
        let same = match (fast, general) {
            (Some(a), Some(b)) => a.channels() == b.channels(),
            (None, None) => true,
            _ => false,
        };
        prop_assert!(
            same,
            "{} {choice:?} at {p:?}, {n:?}: {fast:?} vs {general:?}",
            T::NAME
        );
    }
    // Eight (the renderer's width) and sixteen at a time, at every level: each point's colour
    // bit for bit, defined where it is.
    let bits = |c: Option<Rgb<T>>| c.map(|c| c.to_f64().channels().map(f64::to_bits));
    for simd in Simd::ALL.into_iter().filter(|s| s.available()) {
        let by_eight = ShadeLanes::<T, LANES> {
            points: points.clone(),
            simd,
        };
        let by_sixteen = ShadeLanes::<T, 16> {
            points: points.clone(),
            simd,
        };
        let widths = [
            (LANES, run_with_kernel::<T, _>(inputs, choice, by_eight)),
            (16, run_with_kernel::<T, _>(inputs, choice, by_sixteen)),
        ];
        for (width, lanes) in widths {
            prop_assert_eq!(lanes.len(), points.len());
            for (i, (&lane, &one)) in lanes.iter().zip(&fast).enumerate() {
                prop_assert_eq!(
                    bits(lane),
                    bits(one),
                    "{} {:?} {} by {}: point {} ({:?}): {:?} vs {:?}",
                    T::NAME,
                    choice,
                    simd.name(),
                    width,
                    i,
                    points[i],
                    lane,
                    one
                );
            }
        }
    }
    Ok(())
}

fn vector(range: f64) -> impl Strategy<Value = DVec3> {
    proptest::array::uniform3(-range..range).prop_map(DVec3::from_array)
}

/// A colour, grey or not, sometimes zero.
fn colour(grey: bool) -> impl Strategy<Value = Rgb<f64>> {
    prop_oneof![
        1 => Just(Rgb::zero()),
        3 => proptest::array::uniform3(0.0..1.0f64)
            .prop_map(move |c| if grey { Rgb::grey(c[0]) } else { Rgb::from_channels(c) }),
    ]
}

fn light(grey: bool) -> impl Strategy<Value = Light<f64>> {
    (any::<bool>(), vector(3.0), colour(grey)).prop_filter_map("a light", |(point, v, i)| match point {
        true => Light::point(v, i).ok(),
        false => Light::directional(v, i).ok(),
    })
}

/// Lighting, a material and a viewer, grey or not.
fn scene() -> impl Strategy<Value = (Lighting<f64>, Material<f64>, Viewer<f64>)> {
    any::<bool>().prop_flat_map(|grey| {
        (
            colour(grey),
            proptest::collection::vec(light(grey), 0..4),
            // integer exponents too: the power raises them by squaring, any other takes `powf`
            (
                colour(grey),
                colour(grey),
                colour(grey),
                prop_oneof![0.0..200.0f64, (0_u32..200).prop_map(f64::from)],
            ),
            any::<bool>(),
            vector(3.0).prop_filter("a direction", |v| v.length() > 1e-3),
        )
            .prop_map(|(ambient, lights, (ka, kd, ks, n), local, v)| {
                let lighting = Lighting::new(ambient, lights).unwrap();
                let material = Material::new(ka, kd, ks, n).unwrap();
                let viewer = if local {
                    Viewer::Position(v)
                } else {
                    Viewer::Direction(v)
                };
                (lighting, material, viewer)
            })
    })
}

proptest! {
    #![proptest_config(crate::testing::config(64))]

    /// Every specialized kernel (the one the plan would pick for a random scene: any mix of
    /// directional and point lights, grey or coloured, with or without ambient and specular,
    /// a local or distant viewer) lights each point exactly as `illum::shade`, f32 and f64,
    /// including the points where the lighting is undefined (a zero normal, a point on a light);
    /// and eight or sixteen points at a time, compiled for every `Simd` level, each as one at
    /// a time, bit for bit.
    #[test]
    fn every_specialized_kernel_lights_a_point_as_illum_shade_and_many_at_every_simd_level_as_one(
        (lighting, material, viewer) in scene(),
        mut points in proptest::collection::vec((vector(2.0), vector(1.0)), 16),
    ) {
        // A point on the first point light, and a zero normal.
        if let Some(&LightSource::Point { position }) = lighting.lights.first().map(|l| l.source()) {
            points[0].0 = position;
        }
        points[1].1 = DVec3::ZERO;
        let inputs = KernelInputs { lighting: &lighting, materials: vec![material], viewer };
        compare::<f32>(&inputs, &points)?;
        compare::<f64>(&inputs, &points)?;
    }
}
