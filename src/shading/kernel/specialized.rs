//! [`Specialized`]: the Phong sum reduced to the render plan, one point or eight at a time.
//!
//! In: [`KernelInputs`] in f64; five flags fixed at compile time. Out: a [`Kernel`] whose
//! `shade`, `shade_lanes` and `shade_pair` compute only the terms the flags keep (the lanes
//! in two steps, `directions` then `terms`, which `shade_pair` runs for two batches side by
//! side).
//!
//! Invariant: [`Specialized`] computes the same floating-point operations, in the same order,
//! as `illum::shade` on the terms it keeps (`I_p k_d` and `I_p k_s` are folded per light and
//! object, which is the order `shade` multiplies them in), and the terms it drops are exactly
//! zero; so both give the same colours (equal as numbers; only the sign of a zero may
//! differ). `shade_lanes` is `shade`'s operations lane by lane: equal to it bit for bit, and
//! NaN where `shade` gives `None`.

use super::{Kernel, KernelInputs};
use crate::illum::{
    LightSource, Lighting, Material, Viewer, diffuse_factor, reflect, specular_factor, specular_factors,
};
use crate::math::power::Exponent;
use crate::math::{Real, Rgb, Vector3, try_normalize};
use crate::shading::lanes::{Colours, Lanes};

/// One light as one object sees it: `I_p k_d`, `I_p k_s`, and `L` (directional) or the
/// light's position (point).
#[derive(Clone, Copy, Debug)]
struct LitBy<T: Real> {
    ip_kd: Rgb<T>,
    ip_ks: Rgb<T>,
    vector: T::Vec3,
    point: bool,
}

#[derive(Clone, Debug)]
struct ObjectTerms<T: Real> {
    /// `I_a k_a`.
    ambient: Rgb<T>,
    /// The shininess, decided once as the powers raise by it.
    shininess: Exponent<T>,
    lights: Vec<LitBy<T>>,
}

/// The Phong model reduced to the plan: `SPECULAR` (some `k_s ≠ 0`), `LOCAL_L` (some point
/// light), `LOCAL_V` (local viewer), `GREY` (one channel), `AMBIENT` (some `I_a k_a ≠ 0`).
/// Without attenuation, transmission or Blinn (those scenes run [`Full`](super::Full)).
pub struct Specialized<
    T: Real,
    const SPECULAR: bool,
    const LOCAL_L: bool,
    const LOCAL_V: bool,
    const GREY: bool,
    const AMBIENT: bool,
> {
    objects: Vec<ObjectTerms<T>>,
    /// `V` (normalized) when constant, else the eye's position.
    view: T::Vec3,
}

impl<T: Real, const S: bool, const LL: bool, const LV: bool, const G: bool, const A: bool>
    Specialized<T, S, LL, LV, G, A>
{
    pub fn new(inputs: &KernelInputs<'_>) -> Self {
        let lighting: Lighting<T> = inputs.lighting.convert();
        let objects = inputs
            .materials
            .iter()
            .map(|m| {
                let m: Material<T> = m.convert();
                let lights = lighting
                    .lights
                    .iter()
                    .map(|l| {
                        let (vector, point) = match *l.source() {
                            LightSource::Directional { towards } => (towards, false),
                            LightSource::Point { position } => (position, true),
                        };
                        LitBy {
                            ip_kd: l.intensity().times(m.diffuse()),
                            ip_ks: l.intensity().times(m.specular()),
                            vector,
                            point,
                        }
                    })
                    .collect();
                ObjectTerms {
                    ambient: lighting.ambient.times(m.ambient()),
                    shininess: Exponent::new(m.shininess()),
                    lights,
                }
            })
            .collect();
        let view = match inputs.viewer.convert::<T>() {
            Viewer::Direction(v) => try_normalize(v).unwrap_or(v),
            Viewer::Position(eye) => eye,
        };
        Specialized { objects, view }
    }
}

/// `sum + c · f` per channel (only the first when `GREY`, copied to the others).
#[inline(always)]
fn add_scaled<T: Real, const GREY: bool>(sum: Rgb<T>, c: Rgb<T>, f: T) -> Rgb<T> {
    if GREY {
        Rgb::grey(sum.r + c.r * f)
    } else {
        sum.plus(c.scale(f))
    }
}

#[inline(always)]
fn add<T: Real, const GREY: bool>(a: Rgb<T>, b: Rgb<T>) -> Rgb<T> {
    if GREY { Rgb::grey(a.r + b.r) } else { a.plus(b) }
}

impl<T: Real, const S: bool, const LL: bool, const LV: bool, const G: bool, const A: bool> Kernel<T>
    for Specialized<T, S, LL, LV, G, A>
{
    #[inline]
    fn shade(&self, object: usize, p: T::Vec3, n: T::Vec3) -> Option<Rgb<T>> {
        let o = &self.objects[object];
        let n = try_normalize(n)?;
        // V = normalize(eye − P), or the constant direction
        let v = if LV {
            try_normalize(self.view - p)?
        } else {
            self.view
        };
        let (mut diffuse, mut specular) = (Rgb::zero(), Rgb::zero());
        for light in &o.lights {
            // L = normalize(light − P) for a point light, the constant direction otherwise
            let l = if LL && light.point {
                try_normalize(light.vector - p)?
            } else {
                light.vector
            };
            let n_dot_l = n.dot(l);
            // I_p k_d max(0, N·L)
            diffuse = add_scaled::<T, G>(diffuse, light.ip_kd, diffuse_factor(n_dot_l));
            if S {
                // I_p k_s min(1, V·R)^n with R = 2(N·L)N − L, zero-specular rule
                let r = reflect(n, l);
                let f = specular_factor(n_dot_l, v.dot(r), o.shininess.n());
                specular = add_scaled::<T, G>(specular, light.ip_ks, f);
            }
        }
        // I = I_a k_a + Σ diffuse + Σ specular, in shade's order
        let mut total = if A {
            add::<T, G>(o.ambient, diffuse)
        } else {
            diffuse
        };
        if S {
            total = add::<T, G>(total, specular);
        }
        Some(total)
    }

    fn ambient(&self, object: usize) -> Rgb<T> {
        self.objects[object].ambient
    }

    /// `shade`'s operations lane by lane, each lane in `shade`'s order (so the results are
    /// equal bit for bit); the power `min(1, V·R)^n` too ([`specular_factors`]), which is SIMD
    /// code for an integer `n` (a scalar `powf` per lane otherwise). A lane whose `N`, `V` or `L` has no
    /// direction is NaN. Inlined, so that it is compiled for the caller's
    /// [`Simd`](crate::math::simd::Simd) level.
    #[inline(always)]
    fn shade_lanes<const L: usize>(&self, object: usize, p: &Lanes<T, L>, n: &Lanes<T, L>) -> Colours<T, L> {
        let directions = self.directions(p, n);
        self.terms(object, p, directions)
    }

    /// `shade_lanes` of two batches in two steps: both batches' normalized `N` and `V`,
    /// then each batch's terms. One batch's normalizations (two divisions and a square root
    /// each, one after the other) and its terms form a chain too long for the processor to
    /// overlap with the next batch's; the two batches' normalizations are independent, so
    /// written side by side they overlap.
    #[inline(always)]
    fn shade_pair<const L: usize>(
        &self,
        object: usize,
        (p0, n0): (&Lanes<T, L>, &Lanes<T, L>),
        (p1, n1): (&Lanes<T, L>, &Lanes<T, L>),
    ) -> (Colours<T, L>, Colours<T, L>) {
        let first = self.directions(p0, n0);
        let second = self.directions(p1, n1);
        (self.terms(object, p0, first), self.terms(object, p1, second))
    }
}

/// `sum[k] += c · f[k]` lane by lane (a term's channel of [`Specialized::terms`]).
#[inline(always)]
fn add_lanes<T: Real, const L: usize>(sum: &mut [T; L], c: T, f: &[T; L]) {
    for k in 0..L {
        sum[k] += c * f[k];
    }
}

/// The normalized `N` and `V` of `L` points, and `undefined`: the sum of their `x`, NaN in
/// the lanes where a direction is undefined (the normalizations write NaN there), finite
/// otherwise (each term in [−1, 1]). A float, so the compiler keeps it in a vector register,
/// where flags combined lane by lane became bytes.
#[derive(Clone, Copy)]
struct Directions<T: Real, const L: usize> {
    n: Lanes<T, L>,
    v: Lanes<T, L>,
    undefined: [T; L],
}

/// The lights' terms summed so far at `L` points, channel by channel, and `undefined` as in
/// [`Directions`] (NaN too where a point light's `L` has no direction).
struct Sums<T: Real, const L: usize> {
    diffuse: [[T; L]; 3],
    specular: [[T; L]; 3],
    undefined: [T; L],
}

impl<T: Real, const S: bool, const LL: bool, const LV: bool, const G: bool, const A: bool>
    Specialized<T, S, LL, LV, G, A>
{
    /// `N` normalized, and `V = normalize(eye − P)` or the constant direction.
    #[inline(always)]
    fn directions<const L: usize>(&self, p: &Lanes<T, L>, n: &Lanes<T, L>) -> Directions<T, L> {
        let mut n = *n;
        n.normalize_or_nan();
        let mut undefined = n.x;
        let v = if LV {
            let mut v = p.towards(self.view);
            v.normalize_or_nan();
            (0..L).for_each(|k| undefined[k] += v.x[k]);
            v
        } else {
            Lanes::splat(self.view)
        };
        Directions { n, v, undefined }
    }

    /// One light's diffuse and specular terms at `L` points added to `sums`: its `L`
    /// (normalized per point for a point light, NaN in `sums.undefined` where it has no
    /// direction), `N·L`, and for the specular `R = 2(N·L)N − L`, `V·R` and the power.
    #[inline(always)]
    fn add_light<const L: usize>(
        &self,
        shininess: Exponent<T>,
        light: &LitBy<T>,
        p: &Lanes<T, L>,
        (n, v): (&Lanes<T, L>, &Lanes<T, L>),
        sums: &mut Sums<T, L>,
    ) {
        let channels = if G { 1 } else { 3 };
        let l = if LL && light.point {
            let mut l = p.towards(light.vector);
            l.normalize_or_nan();
            (0..L).for_each(|k| sums.undefined[k] += l.x[k]);
            l
        } else {
            Lanes::splat(light.vector)
        };
        let n_dot_l = n.dot(&l);
        // Channel after channel, each over the lanes: the loops the compiler turns into
        // one vector operation a channel (lane after lane, it packed the channels).
        let factors = n_dot_l.map(diffuse_factor);
        let ip_kd = light.ip_kd.channels();
        for (sum, &c) in sums.diffuse.iter_mut().zip(&ip_kd).take(channels) {
            add_lanes(sum, c, &factors);
        }
        if S {
            // R = 2(N·L)N − L, lane by lane as `reflect`
            let r = Lanes::reflect(n, &l, n_dot_l);
            let cos_alpha = v.dot(&r);
            let ip_ks = light.ip_ks.channels();
            let factors = specular_factors(n_dot_l, cos_alpha, shininess);
            for (sum, &c) in sums.specular.iter_mut().zip(&ip_ks).take(channels) {
                add_lanes(sum, c, &factors);
            }
        }
    }

    /// The sum of the terms at `L` points of `object` given their [`Directions`]: each
    /// light's `L` (normalized per point for a point light), diffuse and specular, then the
    /// ambient term; NaN where a direction is undefined.
    #[inline(always)]
    fn terms<const L: usize>(
        &self,
        object: usize,
        p: &Lanes<T, L>,
        directions: Directions<T, L>,
    ) -> Colours<T, L> {
        let o = &self.objects[object];
        let Directions { n, v, undefined } = directions;
        let zero = [T::ZERO; L];
        let mut sums = Sums {
            diffuse: [zero; 3],
            specular: [zero; 3],
            undefined,
        };
        // The first light apart from the others: a batch lit by one light (most scenes)
        // runs no loop, whose entry zeroed the sums and moved them to and from the stack
        // around its body (one light, f32, AVX2: 263 → 229 instructions a batch of eight).
        if let Some((first, others)) = o.lights.split_first() {
            self.add_light(o.shininess, first, p, (&n, &v), &mut sums);
            for light in others {
                self.add_light(o.shininess, light, p, (&n, &v), &mut sums);
            }
        }
        let Sums {
            diffuse,
            specular,
            undefined,
        } = sums;
        let ambient = o.ambient.channels();
        let mut totals = [zero; 3];
        for (channel, totals) in totals.iter_mut().enumerate() {
            let c = if G { 0 } else { channel };
            for k in 0..L {
                let mut total = if A {
                    ambient[c] + diffuse[c][k]
                } else {
                    diffuse[c][k]
                };
                if S {
                    total += specular[c][k];
                }
                // undefined where a direction is (a select on the floats' own test: cheaper
                // for the caller than an array of flags)
                totals[k] = if undefined[k].is_nan() { T::NAN } else { total };
            }
        }
        // The channels' sums in memory before a consumer reads them lane by lane: without
        // this barrier the compiler packed the three channels of a lane together again,
        // through all the terms, instead of a vector of lanes a channel.
        Colours {
            channels: std::hint::black_box(totals),
        }
    }
}
