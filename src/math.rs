//! Scalars and vectors, written once for f32 and f64.
//!
//! In: nothing but glam's `Vec3` (f32) and `DVec3` (f64).
//! Out: the [`Real`] trait (a scalar with its own 3-vector type), the [`Vector3`] trait every
//! formula is written against, robust normalization ([`try_normalize`], [`normalize`]) that
//! survives magnitudes from 1e-30 to 1e30 even in f32, and [`Rgb`], one value per channel.
//!
//! Invariant: every formula in the crate is generic over `T: Real`; f64 is the reference and
//! f32 the fast path, and there is no hand-written copy of a formula for either.

pub mod power;
pub mod simd;

use crate::error::{Error, VectorProblem};
use serde::Serialize;
use std::fmt::{Debug, Display};
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// A floating-point scalar with its glam vector type.
pub trait Real:
    Copy
    + PartialOrd
    + Debug
    + Display
    + Default
    + Send
    + Sync
    + Serialize
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
{
    /// The 3-vector of this precision (`glam::Vec3` or `glam::DVec3`).
    type Vec3: Vector3<Scalar = Self>;
    const ZERO: Self;
    const ONE: Self;
    const TWO: Self;
    /// Machine epsilon of the type.
    const EPSILON: Self;
    /// Not a number: an undefined lane's value ([`try_normalize_lanes`]).
    const NAN: Self;
    /// The name used at the user interface: `"f32"` or `"f64"`.
    const NAME: &'static str;
    fn from_f64(value: f64) -> Self;
    fn to_f64(self) -> f64;
    fn sqrt(self) -> Self;
    /// The specular power `self^exponent` for `0 < self ≤ 1` ([`power`]'s rule: for integer
    /// exponents, double-double powering in f64, squaring in f64 rounded to f32 in f32;
    /// `powf` for others).
    fn specular_power(self, exponent: Self) -> Self;
    /// [`Real::specular_power`] of `L` values, each `wanted` lane bit for bit the one-point
    /// value; the others unspecified (a scalar `powf` is skipped there, and the powering of
    /// an integer exponent raises every lane: the caller zeroes what it does not want,
    /// [`specular_factors`]).
    ///
    /// [`specular_factors`]: crate::illum::specular_factors
    fn specular_powers<const L: usize>(
        values: [Self; L],
        exponent: power::Exponent<Self>,
        wanted: [bool; L],
    ) -> [Self; L];
    fn abs(self) -> Self;
    fn is_finite(self) -> bool;
    /// `self != self`: the one test of an undefined lane's NaN.
    fn is_nan(self) -> bool;
    fn max(self, other: Self) -> Self;
    fn min(self, other: Self) -> Self;
}

/// The vector operations the formulas need; implemented by glam's `Vec3` and `DVec3`. Its
/// scalar is an associated type (`f32` for `glam::Vec3`), so a formula on vectors has one type
/// parameter, `V: Vector3`, inferred from its arguments; and `T::Vec3` names the vector of a
/// scalar `T: Real`, the other way round.
pub trait Vector3:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<<Self as Vector3>::Scalar, Output = Self>
    + Neg<Output = Self>
{
    /// `f32` or `f64`.
    type Scalar: Real<Vec3 = Self>;
    fn new(x: Self::Scalar, y: Self::Scalar, z: Self::Scalar) -> Self;
    fn x(self) -> Self::Scalar;
    fn y(self) -> Self::Scalar;
    fn z(self) -> Self::Scalar;
    fn dot(self, other: Self) -> Self::Scalar;
    fn from_f64(v: glam::DVec3) -> Self;
    fn to_f64(self) -> glam::DVec3;
    fn to_array(self) -> [Self::Scalar; 3] {
        [self.x(), self.y(), self.z()]
    }
}

macro_rules! impl_real {
    ($t:ty, $v:ty, $name:literal, $power:path, $powers:path) => {
        impl Real for $t {
            type Vec3 = $v;
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const EPSILON: Self = <$t>::EPSILON;
            const NAN: Self = <$t>::NAN;
            const NAME: &'static str = $name;
            fn from_f64(value: f64) -> Self {
                value as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            fn specular_power(self, exponent: Self) -> Self {
                $power(self, exponent)
            }
            #[inline(always)]
            fn specular_powers<const L: usize>(
                values: [Self; L],
                exponent: power::Exponent<Self>,
                wanted: [bool; L],
            ) -> [Self; L] {
                $powers(values, exponent, wanted)
            }
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
        }

        impl Vector3 for $v {
            type Scalar = $t;
            fn new(x: $t, y: $t, z: $t) -> Self {
                <$v>::new(x, y, z)
            }
            fn x(self) -> $t {
                self.x
            }
            fn y(self) -> $t {
                self.y
            }
            fn z(self) -> $t {
                self.z
            }
            fn dot(self, other: Self) -> $t {
                <$v>::dot(self, other)
            }
            fn from_f64(v: glam::DVec3) -> Self {
                <$v>::new(v.x as $t, v.y as $t, v.z as $t)
            }
            fn to_f64(self) -> glam::DVec3 {
                glam::DVec3::new(self.x as f64, self.y as f64, self.z as f64)
            }
        }
    };
}

impl_real!(f32, glam::Vec3, "f32", power::f32_power, power::f32_powers);
impl_real!(f64, glam::DVec3, "f64", power::f64_power, power::f64_powers);

/// The largest absolute component of `v`.
pub fn max_abs<V: Vector3>(v: V) -> V::Scalar {
    v.x().abs().max(v.y().abs()).max(v.z().abs())
}

/// Euclidean length, computed after scaling by the largest component so that it neither
/// overflows nor underflows (|v| = m · |v/m|), subnormal and huge components included.
pub fn length<V: Vector3>(v: V) -> V::Scalar {
    let m = max_abs(v);
    if m == V::Scalar::ZERO || !m.is_finite() {
        return m;
    }
    let (s, back) = scaled_to_unit(v, m);
    back * s.dot(s).sqrt()
}

/// Largest components `m` for which `1/m` is a normal number in f32 and f64 alike, so that
/// `v · (1/m)` loses nothing: `[2⁻¹⁰⁰, 2¹⁰⁰]`. Outside, vectors are scaled by exact powers of two.
const PLAIN_SCALING: std::ops::RangeInclusive<f64> = 7.888609052210118e-31..=1.2676506002282294e30;

/// `(s, back)` with `s = v / back` and `back` close to the largest component `m` (> 0,
/// finite), so that `s`'s largest component is about 1 and `s·s` can neither overflow nor
/// underflow. In the usual range `back = m` (`s = v · (1/m)`); beyond it (subnormal or huge
/// components, where `1/m` would be infinite or lose bits) `back` is the power of two
/// `2^e ≤ m`, and `s = v · 2^−e` is exact, applied in two halves so each factor exists in `T`.
fn scaled_to_unit<V: Vector3>(v: V, m: V::Scalar) -> (V, V::Scalar) {
    let m64 = m.to_f64();
    if PLAIN_SCALING.contains(&m64) {
        return (v * (V::Scalar::ONE / m), m);
    }
    let e = binary_exponent(m64);
    let (first, second) = (-e / 2, -e - (-e / 2));
    let s = v * V::Scalar::from_f64(power_of_two(first)) * V::Scalar::from_f64(power_of_two(second));
    (s, V::Scalar::from_f64(power_of_two(e)))
}

/// `e` with `2^e ≤ x < 2^(e+1)`, for a finite `x > 0` (subnormals included).
fn binary_exponent(x: f64) -> i32 {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // subnormal: x = mantissa · 2⁻¹⁰⁷⁴
        let mantissa = bits & ((1 << 52) - 1);
        63 - mantissa.leading_zeros() as i32 - 1074
    } else {
        biased - 1023
    }
}

/// `2^e` exactly, for `e` in `−1074..=1023`.
fn power_of_two(e: i32) -> f64 {
    if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (e + 1074))
    }
}

/// Why `v` cannot be normalized, if it cannot.
pub fn vector_problem<V: Vector3>(v: V) -> Option<VectorProblem> {
    if !(v.x().is_finite() && v.y().is_finite() && v.z().is_finite()) {
        Some(VectorProblem::NotFinite)
    } else if max_abs(v) == V::Scalar::ZERO {
        Some(VectorProblem::ZeroLength)
    } else {
        None
    }
}

/// `v / |v|`, or `None` for a zero-length or non-finite vector. Scales by the largest
/// component first, so every finite non-zero vector normalizes to within rounding: magnitudes
/// of 1e-30 or 1e30 in f32, subnormal components (`(0, 1e-320, 0)`) or components near
/// `f64::MAX` in f64.
pub fn try_normalize<V: Vector3>(v: V) -> Option<V> {
    if vector_problem(v).is_some() {
        return None;
    }
    let m = max_abs(v);
    let (s, _) = scaled_to_unit(v, m);
    if PLAIN_SCALING.contains(&m.to_f64()) {
        return Some(s * (V::Scalar::ONE / s.dot(s).sqrt()));
    }
    // rare (subnormal or huge components): divided, so that an axis stays exactly an axis
    let l = s.dot(s).sqrt();
    Some(V::new(s.x() / l, s.y() / l, s.z() / l))
}

/// [`try_normalize`] of `L` vectors side by side (structure of arrays, `x`, `y`, `z` per
/// lane), written lane by lane so the compiler can vectorize it: the same operations in the
/// same order, so every lane equals [`try_normalize`] of its vector bit for bit. Returns per
/// lane whether it normalized; the lanes that did not hold NaN in every component.
///
/// Whether a lane normalized is read from its result (`x` not NaN) after the rare one-by-one
/// path, not carried through it as `bool`s: set lane by lane there, the flags became bytes
/// packed in an integer and unpacked again for every use. A kernel can so tell an undefined
/// lane from its floats alone ([`Kernel::shade_lanes`](crate::shading::Kernel::shade_lanes)).
#[inline(always)]
pub fn try_normalize_lanes<T: Real, const L: usize>(
    x: &mut [T; L],
    y: &mut [T; L],
    z: &mut [T; L],
) -> [bool; L] {
    let mut rest = [false; L];
    let (low, high) = (
        T::from_f64(*PLAIN_SCALING.start()),
        T::from_f64(*PLAIN_SCALING.end()),
    );
    // `max` without its NaN rule (a NaN lane never keeps this loop's result): `max_abs`
    // wherever no component is NaN, and a few instructions fewer per lane.
    let larger = |a: T, b: T| if a > b { a } else { b };
    let input = (*x, *y, *z);
    // Whether some lane needs the one-by-one path, reduced in registers: read back from
    // `rest`, the lanes' bytes (stored in pieces) would be a load no store forwards to.
    let mut any_rest = false;
    for k in 0..L {
        let m = larger(larger(x[k].abs(), y[k].abs()), z[k].abs());
        let inverse = T::ONE / m;
        let (sx, sy, sz) = (x[k] * inverse, y[k] * inverse, z[k] * inverse);
        let squares = sx * sx + sy * sy + sz * sz;
        let scale = T::ONE / squares.sqrt();
        (x[k], y[k], z[k]) = (sx * scale, sy * scale, sz * scale);
        // The usual lane: its largest component in the plain range (so finite, non-zero),
        // and no component NaN (the squares would be NaN); its components are then finite.
        // Any other lane's are NaN here (`m = 0`: `0 · ∞`; a NaN or infinite component: NaN
        // squares) or written by the path below.
        let no_nan = !squares.is_nan();
        // (`&`, not `&&`: a branch per lane would keep the loop from being vectorized)
        let ok = (m >= low) & (m <= high) & no_nan;
        // Any other but a zero vector (m = 0, or NaN and zeros: `try_normalize` rejects both):
        // subnormal, huge, infinite or NaN components.
        rest[k] = !ok & (m != T::ZERO);
        any_rest |= rest[k];
    }
    // rare: subnormal or huge lanes take the power-of-two scaling, one by one; lanes with
    // infinite or NaN components are rejected there (NaN written)
    if any_rest {
        for k in (0..L).filter(|&k| rest[k]) {
            let v = <T::Vec3 as Vector3>::new(input.0[k], input.1[k], input.2[k]);
            let n = try_normalize(v).map_or([T::NAN; 3], Vector3::to_array);
            (x[k], y[k], z[k]) = (n[0], n[1], n[2]);
        }
    }
    std::array::from_fn(|k| !x[k].is_nan())
}

/// A xorshift generator of 64-bit numbers: random inputs for the unit tests that sweep
/// more cases than a property test would (deterministic, dependency-free).
#[cfg(test)]
pub(crate) fn xorshift(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    }
}

/// [`try_normalize`] with a typed error naming the `field` that held the vector.
pub fn normalize<V: Vector3>(v: V, field: &str) -> Result<V, Error> {
    match vector_problem(v) {
        Some(problem) => Err(Error::InvalidVector {
            field: field.to_string(),
            problem,
        }),
        None => Ok(try_normalize(v).expect("checked above")),
    }
}

/// The lecture's vertex normal: the normalized sum of the adjacent face normals,
/// `N_v = Σ N_i / |Σ N_i|`. `None` when the sum vanishes (the normals cancel).
pub fn normalized_sum<V: Vector3>(normals: &[V]) -> Option<V> {
    let zero = V::new(V::Scalar::ZERO, V::Scalar::ZERO, V::Scalar::ZERO);
    try_normalize(normals.iter().fold(zero, |sum, &n| sum + n))
}

/// The median: the middle value, or the mean of the two middle ones; `None` when empty.
pub fn median(samples: &[f64]) -> Option<f64> {
    let mut s = samples.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(s[n / 2]),
        _ => Some((s[n / 2 - 1] + s[n / 2]) / 2.0),
    }
}

/// One value per colour channel. Colours are linear and unclamped inside the crate.
/// Laid out as three `T` in channel order (`repr(C)`), so a slice of colours is a slice of
/// channels ([`Rgb::channels_of`]).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
#[serde(into = "[f64; 3]")]
#[repr(C)]
pub struct Rgb<T: Real> {
    pub r: T,
    pub g: T,
    pub b: T,
}

impl<T: Real> From<Rgb<T>> for [f64; 3] {
    fn from(c: Rgb<T>) -> Self {
        [c.r.to_f64(), c.g.to_f64(), c.b.to_f64()]
    }
}

impl<T: Real> Rgb<T> {
    pub const fn new(r: T, g: T, b: T) -> Self {
        Rgb { r, g, b }
    }
    /// The same value in every channel.
    pub const fn grey(v: T) -> Self {
        Rgb { r: v, g: v, b: v }
    }
    pub fn zero() -> Self {
        Self::grey(T::ZERO)
    }
    pub fn channels(self) -> [T; 3] {
        [self.r, self.g, self.b]
    }
    /// The channels of `colours` one after another (`r, g, b, r, …`): a loop over them is
    /// one over consecutive values, which the compiler vectorizes.
    pub fn channels_of(colours: &[Self]) -> &[T] {
        const { assert!(std::mem::size_of::<Rgb<T>>() == 3 * std::mem::size_of::<T>()) };
        // SAFETY: `Rgb<T>` is `repr(C)`, three `T` and (asserted above) no padding, so `n`
        // colours are `3n` consecutive, initialized `T` in channel order, borrowed as long.
        unsafe { std::slice::from_raw_parts(colours.as_ptr().cast::<T>(), colours.len() * 3) }
    }
    pub fn from_channels(c: [T; 3]) -> Self {
        Rgb::new(c[0], c[1], c[2])
    }
    pub fn map(self, f: impl Fn(T) -> T) -> Self {
        Rgb::new(f(self.r), f(self.g), f(self.b))
    }
    pub fn zip(self, other: Self, f: impl Fn(T, T) -> T) -> Self {
        Rgb::new(f(self.r, other.r), f(self.g, other.g), f(self.b, other.b))
    }
    /// Channel-wise product (`I_p k_d` per channel).
    pub fn times(self, other: Self) -> Self {
        self.zip(other, |a, b| a * b)
    }
    pub fn scale(self, s: T) -> Self {
        self.map(|a| a * s)
    }
    pub fn plus(self, other: Self) -> Self {
        self.zip(other, |a, b| a + b)
    }
    pub fn is_grey(self) -> bool {
        self.r == self.g && self.g == self.b
    }
    pub fn all(self, f: impl Fn(T) -> bool) -> bool {
        f(self.r) && f(self.g) && f(self.b)
    }
    pub fn to_f64(self) -> Rgb<f64> {
        Rgb::new(self.r.to_f64(), self.g.to_f64(), self.b.to_f64())
    }
    pub fn from_f64(c: Rgb<f64>) -> Self {
        Rgb::new(T::from_f64(c.r), T::from_f64(c.g), T::from_f64(c.b))
    }
    pub fn max_channel(self) -> T {
        self.r.max(self.g).max(self.b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec3, Vec3};

    /// Eight lanes of vectors whose components are `specials` a third of the time, else
    /// `random()`: each lane of [`try_normalize_lanes`] is [`try_normalize`] bit for bit, and
    /// normalized exactly where `try_normalize` normalizes.
    fn lanes_agree_with_one_by_one<T: Real>(specials: &[T], mut random: impl FnMut(u32) -> T) {
        let bits = |v: T::Vec3| v.to_array().map(|c| c.to_f64().to_bits());
        let mut generator = xorshift(12345);
        let mut next = move || (generator() >> 32) as u32;
        for _ in 0..2000 {
            let mut pick = || match next() % 3 {
                0 => specials[(next() % specials.len() as u32) as usize],
                _ => random(next()),
            };
            let vectors: [T::Vec3; 8] = std::array::from_fn(|_| T::Vec3::new(pick(), pick(), pick()));
            let (mut x, mut y, mut z) = (
                vectors.map(|v| v.x()),
                vectors.map(|v| v.y()),
                vectors.map(|v| v.z()),
            );
            let ok = try_normalize_lanes(&mut x, &mut y, &mut z);
            for k in 0..8 {
                match try_normalize(vectors[k]) {
                    Some(n) => {
                        assert!(ok[k], "{:?}", vectors[k]);
                        assert_eq!(bits(T::Vec3::new(x[k], y[k], z[k])), bits(n), "{:?}", vectors[k]);
                    }
                    None => {
                        assert!(!ok[k], "{:?}", vectors[k]);
                        assert!([x[k], y[k], z[k]].iter().all(|c| c.is_nan()), "{:?}", vectors[k]);
                    }
                }
            }
        }
    }

    #[test]
    fn normalize_lanes_equals_normalize_bit_for_bit_lane_by_lane() {
        let specials = [
            0.0,
            -0.0,
            1e-38,
            1e-45,
            3.5,
            -7.25,
            1e30,
            3e38,
            // the plain range's limits, 2⁻¹⁰⁰ and 2¹⁰⁰, and just beyond them
            2f32.powi(-100),
            2f32.powi(-100) * 0.99,
            2f32.powi(100),
            2f32.powi(100) * 1.01,
            f32::INFINITY,
            -f32::INFINITY,
            f32::NAN,
        ];
        let mut exponent = xorshift(777);
        lanes_agree_with_one_by_one(&specials, move |r| {
            (r as f32 / u32::MAX as f32 - 0.5) * 10f32.powi((exponent() % 60) as i32 - 30)
        });
    }

    #[test]
    fn normalize_lanes_equals_normalize_bit_for_bit_lane_by_lane_in_f64() {
        let specials = [
            0.0,
            -0.0,
            5e-324,
            1e-310,
            3.5,
            -7.25,
            1e30,
            1e300,
            f64::MAX,
            // the plain range's limits and just beyond them
            2f64.powi(-100),
            2f64.powi(-100) * (1.0 - f64::EPSILON),
            2f64.powi(100),
            2f64.powi(100) * (1.0 + f64::EPSILON),
            f64::INFINITY,
            -f64::INFINITY,
            f64::NAN,
        ];
        let mut exponent = xorshift(778);
        lanes_agree_with_one_by_one(&specials, move |r| {
            (f64::from(r) / f64::from(u32::MAX) - 0.5) * 10f64.powi((exponent() % 600) as i32 - 300)
        });
    }

    #[test]
    fn normalize_survives_tiny_and_huge_magnitudes_in_f32() {
        for scale in [1e-30_f32, 1e30] {
            let n = try_normalize(Vec3::new(3.0, 4.0, 0.0) * scale).unwrap();
            assert!((n.x - 0.6).abs() < 1e-6 && (n.y - 0.8).abs() < 1e-6);
        }
    }

    #[test]
    fn normalize_rejects_zero_and_non_finite_vectors_with_the_field_name() {
        let err = normalize(DVec3::ZERO, "--normal").unwrap_err();
        assert!(err.to_string().contains("--normal"), "{err}");
        assert!(try_normalize(DVec3::new(f64::NAN, 0.0, 1.0)).is_none());
        assert!(try_normalize(DVec3::new(f64::INFINITY, 0.0, 1.0)).is_none());
    }

    #[test]
    fn normalized_sum_of_opposite_normals_is_none() {
        assert!(normalized_sum(&[DVec3::Y, -DVec3::Y]).is_none());
        let n = normalized_sum(&[DVec3::Y, DVec3::X]).unwrap();
        assert!((n - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
    }

    /// Vectors whose components are subnormal, tiny, huge or mixed: (vector, its exact
    /// direction, its length).
    fn extreme_vectors() -> Vec<(DVec3, DVec3, f64)> {
        let mut cases = Vec::new();
        for scale in [5e-324, 1e-320, 1e-310, 2.2e-308, 1e-200, 1e200, 1e307] {
            for (shape, size) in [
                ([0.0, 1.0, 0.0], 1.0),
                ([3.0, 4.0, 0.0], 5.0),
                ([1.0, -2.0, 2.0], 3.0),
            ] {
                let v = DVec3::from_array(shape) * scale;
                cases.push((v, DVec3::from_array(shape) / size, size * scale));
            }
        }
        let diagonal = DVec3::ONE / 3f64.sqrt();
        cases.push((DVec3::splat(f64::MAX), diagonal, f64::INFINITY));
        cases.push((
            DVec3::splat(f64::MAX / 2.0),
            diagonal,
            f64::MAX / 2.0 * 3f64.sqrt(),
        ));
        cases
    }

    #[test]
    fn subnormal_and_huge_vectors_normalize_to_the_exact_direction_in_f64() {
        for (v, direction, size) in extreme_vectors() {
            let n = try_normalize(v).unwrap_or_else(|| panic!("{v:?}"));
            assert!(
                (n - direction).abs().max_element() < 4.0 * f64::EPSILON,
                "{v:?} → {n:?}"
            );
            let l = length(v);
            assert!(
                l == size || (l / size - 1.0).abs() < 4.0 * f64::EPSILON,
                "|{v:?}| = {l}, not {size}"
            );
        }
        assert_eq!(try_normalize(DVec3::new(0.0, 1e-320, 0.0)), Some(DVec3::Y));
        assert_eq!(try_normalize(DVec3::new(-5e-324, 0.0, 0.0)), Some(-DVec3::X));
        assert_eq!(try_normalize(DVec3::new(0.0, 0.0, f64::MAX)), Some(DVec3::Z));
        assert_eq!(length(DVec3::new(3e-320, 4e-320, 0.0)), 5e-320);
    }

    #[test]
    fn subnormal_and_huge_vectors_normalize_in_f32_and_in_lanes() {
        for (v, expected) in [
            ([0.0, 1e-44, 0.0], [0.0, 1.0, 0.0]),
            ([3e-40, 4e-40, 0.0], [0.6, 0.8, 0.0]),
            ([f32::MAX, f32::MAX, 0.0], [0.70710677, 0.70710677, 0.0]),
            ([0.0, -1e38, 0.0], [0.0, -1.0, 0.0]),
        ] {
            let n = try_normalize(Vec3::from_array(v)).unwrap_or_else(|| panic!("{v:?}"));
            assert!(
                (n - Vec3::from_array(expected)).abs().max_element() < 1e-6,
                "{v:?} → {n:?}"
            );
            let (mut x, mut y, mut z) = ([v[0]; 8], [v[1]; 8], [v[2]; 8]);
            assert_eq!(try_normalize_lanes(&mut x, &mut y, &mut z), [true; 8]);
            assert_eq!([x[3], y[3], z[3]], n.to_array());
        }
        assert!(try_normalize(Vec3::ZERO).is_none());
    }

    #[test]
    fn length_does_not_overflow_in_f32() {
        let l = length(Vec3::new(1e30, 1e30, 0.0));
        assert!((l / 1e30 - 2f32.sqrt()).abs() < 1e-6);
    }
}
