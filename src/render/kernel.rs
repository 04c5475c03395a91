//! The per-point lighting kernels the render loop calls: the general one ([`Full`], which is
//! `illum::shade`) and [`Specialized`], monomorphized over the [`Plan`]'s flags.
//!
//! In: the scene's lighting and materials in precision `T`, a [`Plan`]. Out: a [`Kernel`]
//! chosen once per draw and handed to a [`KernelUser`] (a generic function in disguise: the
//! pixel loops are compiled once per kernel, so no term is decided per pixel).
//!
//! Invariant: [`Specialized`] computes the same floating-point operations, in the same order,
//! as `illum::shade` on the terms it keeps (`I_p k_d` and `I_p k_s` are folded per light and
//! object, which is the order `shade` multiplies them in), and the terms it drops are exactly
//! zero; so both kernels give the same colours (equal as numbers; only the sign of a zero
//! may differ).

use super::plan::{Plan, constant_view};
use super::prepare::Prepared;
use crate::illum::{
    LightSource, Lighting, Material, Viewer, diffuse_factor, reflect, shade, specular_factor,
};
use crate::math::{Real, Rgb, Vector3, try_normalize};

/// Points lit together by [`Kernel::shade_lanes`] (Phong's per-pixel pass).
pub const LANES: usize = 8;

/// `LANES` 3-vectors side by side: a structure of arrays the compiler can vectorize over.
#[derive(Clone, Copy, Debug)]
pub struct Lanes<T: Real> {
    pub x: [T; LANES],
    pub y: [T; LANES],
    pub z: [T; LANES],
}

impl<T: Real> Lanes<T> {
    pub fn splat(v: T::Vec3) -> Self {
        Lanes {
            x: [v.x(); LANES],
            y: [v.y(); LANES],
            z: [v.z(); LANES],
        }
    }

    /// Lane `k` is `v(k)` (`[x, y, z]`).
    #[inline(always)]
    pub fn from_fn(v: impl Fn(usize) -> [T; 3]) -> Self {
        Lanes {
            x: std::array::from_fn(|k| v(k)[0]),
            y: std::array::from_fn(|k| v(k)[1]),
            z: std::array::from_fn(|k| v(k)[2]),
        }
    }

    pub fn lane(&self, k: usize) -> T::Vec3 {
        T::Vec3::new(self.x[k], self.y[k], self.z[k])
    }

    /// `a − self` lane by lane (the vector from each point to `a`).
    #[inline(always)]
    fn towards(&self, a: T::Vec3) -> Self {
        Lanes {
            x: self.x.map(|x| a.x() - x),
            y: self.y.map(|y| a.y() - y),
            z: self.z.map(|z| a.z() - z),
        }
    }

    /// [`try_normalize`] lane by lane; whether each lane normalized.
    #[inline(always)]
    fn try_normalize(&mut self) -> [bool; LANES] {
        crate::math::try_normalize_lanes(&mut self.x, &mut self.y, &mut self.z)
    }

    /// `self · o` lane by lane, in `Vector3::dot`'s order.
    #[inline(always)]
    fn dot(&self, o: &Self) -> [T; LANES] {
        std::array::from_fn(|k| self.x[k] * o.x[k] + self.y[k] * o.y[k] + self.z[k] * o.z[k])
    }
}

/// The lighting of one point: position `p`, interpolated (not normalized) normal `n`.
pub trait Kernel<T: Real>: Sync {
    /// The colour; `None` where a direction is undefined (a point light or the eye on the
    /// point, a zero normal): the caller then uses [`Kernel::ambient`].
    fn shade(&self, object: usize, p: T::Vec3, n: T::Vec3) -> Option<Rgb<T>>;
    /// `I_a k_a`: the colour of a degenerate point.
    fn ambient(&self, object: usize) -> Rgb<T>;
    /// [`Kernel::shade`] of `LANES` points of one object: per lane the colour and whether it
    /// is defined (where not, the colour is unspecified). Each lane equals `shade` of its
    /// point bit for bit; this default calls it lane by lane.
    fn shade_lanes(&self, object: usize, p: &Lanes<T>, n: &Lanes<T>) -> ([Rgb<T>; LANES], [bool; LANES]) {
        let mut lit = [false; LANES];
        let colours = std::array::from_fn(|k| {
            let c = self.shade(object, p.lane(k), n.lane(k));
            lit[k] = c.is_some();
            c.unwrap_or_else(Rgb::zero)
        });
        (colours, lit)
    }
}

/// Something generic over the kernel: called once per draw with the chosen one.
pub trait KernelUser<T: Real> {
    type Output;
    fn run<K: Kernel<T>>(self, kernel: &K) -> Self::Output;
}

/// The viewer model of the renderer: a direction for a non-local viewer or an orthographic
/// camera, the eye's position otherwise.
pub fn viewer<T: Real>(prepared: &Prepared) -> Viewer<T> {
    let camera = &prepared.camera;
    if constant_view(prepared) {
        Viewer::Direction(T::Vec3::from_f64(camera.eye() - camera.target()))
    } else {
        Viewer::Position(T::Vec3::from_f64(camera.eye()))
    }
}

/// The general model at every point: `illum::shade`.
pub struct Full<T: Real> {
    lighting: Lighting<T>,
    materials: Vec<Material<T>>,
    viewer: Viewer<T>,
}

impl<T: Real> Full<T> {
    pub fn new(prepared: &Prepared) -> Self {
        Full {
            lighting: prepared.lighting.convert(),
            materials: prepared.objects.iter().map(|o| o.material.convert()).collect(),
            viewer: viewer(prepared),
        }
    }
}

impl<T: Real> Kernel<T> for Full<T> {
    fn shade(&self, object: usize, p: T::Vec3, n: T::Vec3) -> Option<Rgb<T>> {
        shade(&self.lighting, &self.materials[object], p, n, &self.viewer).ok()
    }

    fn ambient(&self, object: usize) -> Rgb<T> {
        self.lighting.ambient.times(self.materials[object].ambient())
    }
}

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
    shininess: T,
    lights: Vec<LitBy<T>>,
}

/// The Phong model reduced to the plan: `SPECULAR` (some `k_s ≠ 0`), `LOCAL_L` (some point
/// light), `LOCAL_V` (local viewer), `GREY` (one channel), `AMBIENT` (some `I_a k_a ≠ 0`).
/// Without attenuation, transmission or Blinn (those scenes run [`Full`]).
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
    fn new(prepared: &Prepared) -> Self {
        let lighting: Lighting<T> = prepared.lighting.convert();
        let objects = prepared
            .objects
            .iter()
            .map(|o| {
                let m: Material<T> = o.material.convert();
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
                    shininess: m.shininess(),
                    lights,
                }
            })
            .collect();
        let view = match viewer::<T>(prepared) {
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
                let f = specular_factor(n_dot_l, v.dot(r), o.shininess);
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
    /// equal bit for bit); only the power `min(1, V·R)^n` is a scalar call per lane.
    #[inline]
    fn shade_lanes(&self, object: usize, p: &Lanes<T>, n: &Lanes<T>) -> ([Rgb<T>; LANES], [bool; LANES]) {
        let o = &self.objects[object];
        let mut n = *n;
        let mut lit = n.try_normalize();
        let v = if LV {
            let mut v = p.towards(self.view);
            let ok = v.try_normalize();
            (0..LANES).for_each(|k| lit[k] &= ok[k]);
            v
        } else {
            Lanes::splat(self.view)
        };
        let zero = [T::ZERO; LANES];
        let (mut diffuse, mut specular) = ([zero; 3], [zero; 3]);
        let channels = if G { 1 } else { 3 };
        for light in &o.lights {
            let l = if LL && light.point {
                let mut l = p.towards(light.vector);
                let ok = l.try_normalize();
                (0..LANES).for_each(|k| lit[k] &= ok[k]);
                l
            } else {
                Lanes::splat(light.vector)
            };
            let n_dot_l = n.dot(&l);
            let ip_kd = light.ip_kd.channels();
            for k in 0..LANES {
                let f = diffuse_factor(n_dot_l[k]);
                for c in 0..channels {
                    diffuse[c][k] += ip_kd[c] * f;
                }
            }
            if S {
                // R = 2(N·L)N − L, lane by lane as `reflect`
                let twice: [T; LANES] = n_dot_l.map(|d| T::TWO * d);
                let r = Lanes {
                    x: std::array::from_fn(|k| n.x[k] * twice[k] - l.x[k]),
                    y: std::array::from_fn(|k| n.y[k] * twice[k] - l.y[k]),
                    z: std::array::from_fn(|k| n.z[k] * twice[k] - l.z[k]),
                };
                let cos_alpha = v.dot(&r);
                let ip_ks = light.ip_ks.channels();
                for k in 0..LANES {
                    let f = specular_factor(n_dot_l[k], cos_alpha[k], o.shininess);
                    for c in 0..channels {
                        specular[c][k] += ip_ks[c] * f;
                    }
                }
            }
        }
        let ambient = o.ambient.channels();
        let colours = std::array::from_fn(|k| {
            let channel = |c: usize| {
                let c = if G { 0 } else { c };
                let mut total = if A {
                    ambient[c] + diffuse[c][k]
                } else {
                    diffuse[c][k]
                };
                if S {
                    total += specular[c][k];
                }
                total
            };
            Rgb::new(channel(0), channel(1), channel(2))
        });
        (colours, lit)
    }
}

/// Runs `user` with the kernel the plan calls for (or [`Full`] when `full`).
pub fn with_kernel<T: Real, U: KernelUser<T>>(
    prepared: &Prepared,
    plan: &Plan,
    full: bool,
    user: U,
) -> U::Output {
    if full || !plan.specializable() {
        return user.run(&Full::<T>::new(prepared));
    }
    let flags = [
        plan.specular,
        !plan.constant_l,
        !plan.constant_v,
        plan.grey,
        plan.ambient,
    ];
    dispatch::<T, U>(prepared, flags, user)
}

/// One `match` arm per combination of the five flags: 32 monomorphized kernels.
fn dispatch<T: Real, U: KernelUser<T>>(prepared: &Prepared, flags: [bool; 5], user: U) -> U::Output {
    macro_rules! arms {
        ($( [$s:literal, $ll:literal, $lv:literal, $g:literal, $a:literal] ),* $(,)?) => {
            match flags {
                $( [$s, $ll, $lv, $g, $a] => user.run(&Specialized::<T, $s, $ll, $lv, $g, $a>::new(prepared)), )*
            }
        };
    }
    arms!(
        [false, false, false, false, false],
        [false, false, false, false, true],
        [false, false, false, true, false],
        [false, false, false, true, true],
        [false, false, true, false, false],
        [false, false, true, false, true],
        [false, false, true, true, false],
        [false, false, true, true, true],
        [false, true, false, false, false],
        [false, true, false, false, true],
        [false, true, false, true, false],
        [false, true, false, true, true],
        [false, true, true, false, false],
        [false, true, true, false, true],
        [false, true, true, true, false],
        [false, true, true, true, true],
        [true, false, false, false, false],
        [true, false, false, false, true],
        [true, false, false, true, false],
        [true, false, false, true, true],
        [true, false, true, false, false],
        [true, false, true, false, true],
        [true, false, true, true, false],
        [true, false, true, true, true],
        [true, true, false, false, false],
        [true, true, false, false, true],
        [true, true, false, true, false],
        [true, true, false, true, true],
        [true, true, true, false, false],
        [true, true, true, false, true],
        [true, true, true, true, false],
        [true, true, true, true, true],
    )
}
