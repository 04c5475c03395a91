//! The lighting kernels: the Phong sum at one point, as the shading models call it.
//!
//! In: the scene's lighting, one material per object and the viewer ([`KernelInputs`], f64 as
//! the scene gives them), converted once to the lighting's precision `T`; which kernel to run
//! ([`KernelChoice`], from the render plan). Out: a [`Kernel`]: the colour at a point
//! (position, interpolated normal), one point or [`LANES`](super::LANES) at a time, or two
//! batches of them a call.
//!
//! Two kinds: [`Full`] is `illum::shade` itself; [`Specialized`] is the sum reduced to what the
//! scene needs (five flags: specular, point lights, local viewer, one channel, ambient), one
//! type per combination, so the loops compiled for it test no term. `with_kernel!` names the
//! kernel a choice calls for and compiles its body once per kernel type; where the sum exists
//! in more than one form, and which test holds each equal to `illum`, see [`crate::illum`].

mod specialized;

pub use specialized::Specialized;

use super::lanes::{Colours, Lanes};
use crate::illum::{Lighting, Material, Viewer, shade};
use crate::math::{Real, Rgb};

/// The lighting of one point: position `p`, interpolated (not normalized) normal `n`.
pub trait Kernel<T: Real>: Sync {
    /// The colour; `None` where a direction is undefined (a point light or the eye on the
    /// point, a zero normal): the caller then uses [`Kernel::ambient`].
    fn shade(&self, object: usize, p: T::Vec3, n: T::Vec3) -> Option<Rgb<T>>;
    /// `I_a k_a`: the colour of a degenerate point.
    fn ambient(&self, object: usize) -> Rgb<T>;
    /// [`Kernel::shade`] of `L` points of one object ([`LANES`](super::LANES) in the renderer):
    /// per lane the colour ([`Colours`], channel by channel), NaN in every channel where it is
    /// undefined (where `shade` gives `None`; [`Colours::lit`] tells them apart). Each defined
    /// lane equals `shade` of its point bit for bit; this default calls it lane by lane.
    ///
    /// The undefined lanes are marked in the colours rather than by a second array of `bool`s:
    /// the flags, set lane by lane, became bytes packed in an integer that every consumer
    /// unpacked again (a standalone copy of the AVX2 kernel ran 1.29× faster without them;
    /// criterion, `benches/phong.rs`: up to 1.2× on two threads, within the noise on one).
    fn shade_lanes<const L: usize>(&self, object: usize, p: &Lanes<T, L>, n: &Lanes<T, L>) -> Colours<T, L> {
        Colours::from_lanes(std::array::from_fn(|k| {
            self.shade(object, p.lane(k), n.lane(k))
                .unwrap_or(Rgb::grey(T::NAN))
        }))
    }
    /// [`Kernel::shade_lanes`] of two batches of `L` points of one object, bit for bit; this
    /// default lights one after the other. A kernel may instead run each step of both batches
    /// before the next step, so that the two batches' chains of divisions and square roots
    /// overlap where one batch's would run alone.
    #[inline(always)]
    fn shade_pair<const L: usize>(
        &self,
        object: usize,
        (p0, n0): (&Lanes<T, L>, &Lanes<T, L>),
        (p1, n1): (&Lanes<T, L>, &Lanes<T, L>),
    ) -> (Colours<T, L>, Colours<T, L>) {
        (self.shade_lanes(object, p0, n0), self.shade_lanes(object, p1, n1))
    }
}

/// Whether a colour of [`Kernel::shade_lanes`] is defined (not NaN): where not, the caller
/// lights the point with [`Kernel::shade`] (which gives `None`) or uses [`Kernel::ambient`].
/// A colour NaN for another reason (intensities that overflow) is lit again by `shade`, which
/// gives the same NaN: the result is the same either way.
#[inline(always)]
pub fn lit<T: Real>(colour: &Rgb<T>) -> bool {
    !colour.r.is_nan()
}

/// What a kernel lights with: the scene's lighting, the material of each object (by index)
/// and the viewer, in f64 as the scene gives them.
#[derive(Clone, Debug)]
pub struct KernelInputs<'a> {
    pub lighting: &'a Lighting<f64>,
    pub materials: Vec<Material<f64>>,
    pub viewer: Viewer<f64>,
}

/// What a specialized kernel computes: the terms and per-point inputs the scene needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Needs {
    /// Some `k_s ≠ 0`: the specular term.
    pub specular: bool,
    /// Some point light: `L` per point (constant per light otherwise).
    pub point_lights: bool,
    /// A local viewer: `V` per point (constant otherwise).
    pub local_viewer: bool,
    /// Every colour grey: one channel computed and copied.
    pub grey: bool,
    /// Some `I_a k_a ≠ 0`: the ambient term.
    pub ambient: bool,
}

impl Needs {
    /// `[specular, point_lights, local_viewer, grey, ambient]`: [`Specialized`]'s parameters.
    pub fn flags(self) -> [bool; 5] {
        [
            self.specular,
            self.point_lights,
            self.local_viewer,
            self.grey,
            self.ambient,
        ]
    }
}

/// Which kernel lights a render.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KernelChoice {
    /// The general model, `illum::shade`, at every point.
    Full,
    /// The sum reduced to what the scene needs (without attenuation, transmission or Blinn).
    Specialized(Needs),
}

/// The general model at every point: `illum::shade`.
pub struct Full<T: Real> {
    lighting: Lighting<T>,
    materials: Vec<Material<T>>,
    viewer: Viewer<T>,
}

impl<T: Real> Full<T> {
    pub fn new(inputs: &KernelInputs<'_>) -> Self {
        Full {
            lighting: inputs.lighting.convert(),
            materials: inputs.materials.iter().map(Material::convert).collect(),
            viewer: inputs.viewer.convert(),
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

/// `with_kernel!(T, inputs, choice, |kernel| body)`: evaluates `body` with `kernel` bound to
/// (a reference to) the kernel `choice` names, built from `inputs` in precision `T`. The body
/// is compiled once per kernel type ([`Full`] and the 32 [`Specialized`] ones), so what it
/// calls is monomorphized for the kernel and decides no term per point.
macro_rules! with_kernel {
    ($t:ty, $inputs:expr, $choice:expr, |$kernel:ident| $body:expr) => {{
        use $crate::shading::kernel::{Full, KernelChoice, Specialized};
        let inputs: &$crate::shading::kernel::KernelInputs<'_> = $inputs;
        match $choice {
            KernelChoice::Full => {
                let $kernel = &Full::<$t>::new(inputs);
                $body
            }
            KernelChoice::Specialized(needs) => $crate::shading::kernel::specialized_arms!(
                needs.flags(),
                $t,
                inputs,
                $kernel,
                $body,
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
            ),
        }
    }};
}

/// One `match` arm per combination of [`Needs::flags`], each binding its [`Specialized`] kernel.
macro_rules! specialized_arms {
    ($flags:expr, $t:ty, $inputs:expr, $kernel:ident, $body:expr,
     $( [$s:literal, $ll:literal, $lv:literal, $g:literal, $a:literal] ),* $(,)?) => {
        match $flags {
            $( [$s, $ll, $lv, $g, $a] => {
                let $kernel = &Specialized::<$t, $s, $ll, $lv, $g, $a>::new($inputs);
                $body
            } )*
        }
    };
}

pub(crate) use {specialized_arms, with_kernel};

/// Something generic over the kernel, for callers outside the crate (tests, benchmarks):
/// [`run_with_kernel`] calls [`KernelUser::run`] once with the chosen kernel.
pub trait KernelUser<T: Real> {
    type Output;
    fn run<K: Kernel<T>>(self, kernel: &K) -> Self::Output;
}

/// Runs `user` with the kernel `choice` names (`with_kernel!` as a function).
pub fn run_with_kernel<T: Real, U: KernelUser<T>>(
    inputs: &KernelInputs<'_>,
    choice: KernelChoice,
    user: U,
) -> U::Output {
    with_kernel!(T, inputs, choice, |kernel| user.run(kernel))
}

#[cfg(test)]
mod tests;
