//! The one interpolation abstraction: weighted sums of value vectors.
//!
//! In: per-vertex value vectors `&[f64]` of one length (depth, `inv_w` and every attribute
//! side by side, like euc's `WeightedSum`), weights.
//! Out: the combination written into a caller-provided `&mut [f64]`: no allocation.
//! Invariant: `out`, `a`, `b` have the same length (extra elements are left alone).

/// `a + t (b − a)`: one value of [`lerp_into`].
#[inline(always)]
pub(crate) fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + t * (b - a)
}

/// `out = a + t (b − a)`.
#[inline(always)]
pub(crate) fn lerp_into(out: &mut [f64], a: &[f64], b: &[f64], t: f64) {
    for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
        *o = lerp(a, b, t);
    }
}

/// `(a + s (b − a), (b − a) · k)`: one value of [`start_and_step`].
#[inline(always)]
pub(crate) fn start_step(a: f64, b: f64, s: f64, k: f64) -> (f64, f64) {
    (a + s * (b - a), (b - a) * k)
}

/// `start = a + s (b − a)`, `step = (b − a) · k`: a value at a parameter and its rate.
#[inline(always)]
pub(crate) fn start_and_step(start: &mut [f64], step: &mut [f64], a: &[f64], b: &[f64], s: f64, k: f64) {
    for (((o, d), &a), &b) in start.iter_mut().zip(step.iter_mut()).zip(a).zip(b) {
        (*o, *d) = start_step(a, b, s, k);
    }
}

/// `out = Σ w_i v_i` over three vectors (barycentric combination).
#[inline(always)]
pub(crate) fn weighted_sum3(out: &mut [f64], v: [&[f64]; 3], w: [f64; 3]) {
    for (((o, &a), &b), &c) in out.iter_mut().zip(v[0]).zip(v[1]).zip(v[2]) {
        *o = w[0] * a + w[1] * b + w[2] * c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lerp_hits_both_ends_and_the_middle() {
        let mut out = [0.0; 2];
        lerp_into(&mut out, &[1.0, -2.0], &[3.0, 2.0], 0.5);
        assert_eq!(out, [2.0, 0.0]);
        let (mut s, mut d) = ([0.0; 2], [0.0; 2]);
        start_and_step(&mut s, &mut d, &[0.0, 1.0], &[4.0, 1.0], 0.25, 0.5);
        assert_eq!((s, d), ([1.0, 1.0], [2.0, 0.0]));
        weighted_sum3(
            &mut out,
            [&[1.0, 0.0], &[0.0, 1.0], &[1.0, 1.0]],
            [0.5, 0.25, 0.25],
        );
        assert_eq!(out, [0.75, 0.5]);
    }
}
