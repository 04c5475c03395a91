//! Eight points side by side: the structure of arrays the lighting kernels vectorize over.
//!
//! In: [`LANES`] 3-vectors (positions or normals), gathered lane by lane ([`Lanes::from_fn`],
//! or one lane at a time with [`Lanes::set`]).
//! Out: the lane-by-lane operations [`Kernel::shade_lanes`](super::Kernel::shade_lanes)
//! needs (`a − p`, `try_normalize` with NaN where it fails, `·`), each in the order of its
//! one-vector form, so a lane equals the scalar result bit for bit; and the [`Colours`] the
//! kernels light lanes to, channel by channel.

use crate::math::{Real, Rgb, Vector3};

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

/// The colours of `L` points lit together ([`Kernel::shade_lanes`](super::Kernel::shade_lanes)),
/// channel by channel as the lanes compute them: `channels[c][k]` is channel `c` (red, green,
/// blue) of lane `k`; NaN in every channel of a lane the kernel could not light. (Returned
/// lane by lane, as `[Rgb; L]`, the channels were transposed in registers before every
/// consumer, and a consumer's test of which lanes are lit went lane by lane.)
#[derive(Clone, Copy, Debug)]
pub struct Colours<T: Real, const L: usize = LANES> {
    pub channels: [[T; L]; 3],
}

impl<T: Real, const L: usize> Colours<T, L> {
    /// The colours of lanes given one by one.
    #[inline(always)]
    pub fn from_lanes(colours: [Rgb<T>; L]) -> Self {
        Colours {
            channels: [colours.map(|c| c.r), colours.map(|c| c.g), colours.map(|c| c.b)],
        }
    }

    /// Lane `k`'s colour.
    #[inline(always)]
    pub fn lane(&self, k: usize) -> Rgb<T> {
        Rgb::new(self.channels[0][k], self.channels[1][k], self.channels[2][k])
    }

    /// Every lane's colour, lane by lane.
    pub fn lanes(&self) -> [Rgb<T>; L] {
        std::array::from_fn(|k| self.lane(k))
    }

    /// Which lanes are lit ([`lit`](super::lit) of each lane's colour).
    #[inline(always)]
    pub fn lit(&self) -> [bool; L] {
        std::array::from_fn(|k| super::lit(&self.lane(k)))
    }

    /// [`Colours::lit`] as bits, lane `k` in bit `k` (for `L ≤ 64`): where the `bool`s of the
    /// lanes became bytes packed and unpacked again in the Phong pass.
    #[inline(always)]
    pub fn lit_bits(&self) -> u64 {
        self.lit()
            .iter()
            .enumerate()
            .fold(0, |bits, (k, &lit)| bits | (u64::from(lit) << k))
    }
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

#[cfg(test)]
mod tests {
    use super::{Colours, LANES};
    use crate::math::Rgb;

    #[test]
    fn colours_read_back_lane_by_lane_as_given_and_their_lit_bits_mark_exactly_the_defined_lanes() {
        let mut random = crate::math::xorshift(11);
        for case in 0..500 {
            // about a third of the lanes undefined (NaN in every channel), the rest any colour
            let lanes: [Rgb<f32>; LANES] = std::array::from_fn(|_| match random() % 3 {
                0 => Rgb::grey(f32::NAN),
                _ => Rgb::new(
                    (random() % 1000) as f32 / 7.0,
                    -((random() % 1000) as f32),
                    f32::from_bits(random() as u32 & 0x7f7f_ffff),
                ),
            });
            let colours = Colours::from_lanes(lanes);
            let bits = |c: Rgb<f32>| c.channels().map(f32::to_bits);
            for (k, &lane) in lanes.iter().enumerate() {
                assert_eq!(bits(colours.lane(k)), bits(lane), "case {case}, lane {k}");
                assert_eq!(colours.channels[1][k].to_bits(), lane.g.to_bits());
            }
            let defined: [bool; LANES] = lanes.map(|c| !c.r.is_nan());
            assert_eq!(colours.lit(), defined, "case {case}");
            let expected = (0..LANES)
                .filter(|&k| defined[k])
                .map(|k| 1_u64 << k)
                .sum::<u64>();
            assert_eq!(colours.lit_bits(), expected, "case {case}");
            assert_eq!(colours.lanes().map(bits), lanes.map(bits));
        }
        // sixteen lanes: the bits above the eighth
        let wide = Colours::<f64, 16>::from_lanes(std::array::from_fn(|k| {
            Rgb::grey(if k % 5 == 0 { f64::NAN } else { k as f64 })
        }));
        assert_eq!(wide.lit_bits(), 0xffff & !(1 | 1 << 5 | 1 << 10 | 1 << 15));
    }
}
