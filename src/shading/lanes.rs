//! Eight points side by side: the structure of arrays the lighting kernels vectorize over.
//!
//! In: [`LANES`] 3-vectors (positions or normals), gathered lane by lane ([`Lanes::from_fn`],
//! or one lane at a time with [`Lanes::set`]).
//! Out: the lane-by-lane operations [`Kernel::shade_lanes`](super::Kernel::shade_lanes)
//! needs (`a − p`, `try_normalize` with NaN where it fails, `·`), each in the order of its
//! one-vector form, so a lane equals the scalar result bit for bit.

use crate::math::{Real, Vector3};

/// Points lit together by [`Kernel::shade_lanes`](super::Kernel::shade_lanes).
pub const LANES: usize = 8;

/// `L` 3-vectors side by side ([`LANES`] unless said): a structure of arrays the compiler
/// can vectorize over.
#[derive(Clone, Copy, Debug)]
pub struct Lanes<T: Real, const L: usize = LANES> {
    pub x: [T; L],
    pub y: [T; L],
    pub z: [T; L],
}

impl<T: Real, const L: usize> Lanes<T, L> {
    pub fn splat(v: T::Vec3) -> Self {
        Lanes {
            x: [v.x(); L],
            y: [v.y(); L],
            z: [v.z(); L],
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

    /// Lane `k` set to `v`.
    #[inline(always)]
    pub fn set(&mut self, k: usize, v: T::Vec3) {
        (self.x[k], self.y[k], self.z[k]) = (v.x(), v.y(), v.z());
    }

    /// `a − self` lane by lane (the vector from each point to `a`).
    #[inline(always)]
    pub(crate) fn towards(&self, a: T::Vec3) -> Self {
        Lanes {
            x: self.x.map(|x| a.x() - x),
            y: self.y.map(|y| a.y() - y),
            z: self.z.map(|z| a.z() - z),
        }
    }

    /// [`try_normalize`](crate::math::try_normalize) lane by lane, NaN in the lanes that have
    /// no direction ([`try_normalize_lanes`](crate::math::try_normalize_lanes)).
    #[inline(always)]
    pub(crate) fn normalize_or_nan(&mut self) {
        crate::math::try_normalize_lanes(&mut self.x, &mut self.y, &mut self.z);
    }

    /// `self · o` lane by lane, in `Vector3::dot`'s order.
    #[inline(always)]
    pub(crate) fn dot(&self, o: &Self) -> [T; L] {
        std::array::from_fn(|k| self.x[k] * o.x[k] + self.y[k] * o.y[k] + self.z[k] * o.z[k])
    }

    /// `R = 2(N·L)N − L` lane by lane, in [`reflect`](crate::illum::reflect)'s order, given
    /// `N·L` per lane.
    #[inline(always)]
    pub(crate) fn reflect(n: &Self, l: &Self, n_dot_l: [T; L]) -> Self {
        let twice: [T; L] = n_dot_l.map(|d| T::TWO * d);
        Lanes {
            x: std::array::from_fn(|k| n.x[k] * twice[k] - l.x[k]),
            y: std::array::from_fn(|k| n.y[k] * twice[k] - l.y[k]),
            z: std::array::from_fn(|k| n.z[k] * twice[k] - l.z[k]),
        }
    }
}
