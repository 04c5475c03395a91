//! The Pareto front of time against error, and the two questions a user asks of a sweep.
//!
//! Rule: a point is on the front when no other point is at least as fast *and* at least as
//! accurate while strictly better in one of the two (the usual weak dominance; it differs
//! from "no other is both faster and more accurate" only on ties, where it keeps the faster
//! of two equally accurate points, not both). Errors within [`ERROR_TIE`] (relative) of each
//! other count as equal: f32 against f64 moves the RMS in the sixth digit, which is no reason
//! to keep a slower configuration. Points without an error (no reference) or with a
//! non-finite value are never on the front and never chosen.
//!
//! Times tie too: each point carries the noise band of its time (the interquartile range of
//! its interleaved rounds); two points whose bands overlap are tied in time, and neither
//! dominates the other for its time. So noise never picks the front: where the measurement
//! cannot tell two configurations apart, both stay.
//!
//! Pure functions of the points; `O(n²)`, fine for sweeps of hundreds.

/// One configuration's cost and error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Seconds (or milliseconds) per frame.
    pub time: f64,
    /// The noise band of `time` (low, high), in its unit; `(time, time)` when measured once.
    pub band: (f64, f64),
    /// RMS error; `None` when unknown.
    pub error: Option<f64>,
}

impl Point {
    /// `(time, error)` when both are finite.
    fn known(&self) -> Option<(f64, f64)> {
        let e = self.error?;
        (self.time.is_finite() && e.is_finite()).then_some((self.time, e))
    }
}

/// Errors closer than this fraction of the larger count as equal when comparing points.
pub const ERROR_TIE: f64 = 1e-3;

/// Whether two times are inside each other's noise: their bands overlap.
fn times_tie(a: &Point, b: &Point) -> bool {
    a.band.0 <= b.band.1 && b.band.0 <= a.band.1
}

/// Whether two errors tie (within [`ERROR_TIE`] of the larger).
fn errors_tie(a: f64, b: f64) -> bool {
    (a - b).abs() <= ERROR_TIE * a.abs().max(b.abs())
}

/// Whether the measurement cannot tell `a` and `b` apart: both known, times and errors tied.
pub fn ties(a: Point, b: Point) -> bool {
    match (a.known(), b.known()) {
        (Some((_, ea)), Some((_, eb))) => times_tie(&a, &b) && errors_tie(ea, eb),
        _ => false,
    }
}

/// Whether `a` dominates `b`: no worse in both, better in one (errors within [`ERROR_TIE`]
/// tie; times whose noise bands overlap tie).
fn dominates(a: &Point, b: &Point) -> bool {
    let (Some((ta, ea)), Some((tb, eb))) = (a.known(), b.known()) else {
        return false;
    };
    let time_tied = times_tie(a, b);
    let error_no_worse = ea <= eb || errors_tie(ea, eb);
    let error_better = ea < eb && !errors_tie(ea, eb);
    let time_no_worse = ta <= tb || time_tied;
    let time_better = ta < tb && !time_tied;
    time_no_worse && error_no_worse && (time_better || error_better)
}

/// For each point, whether it is on the front.
pub fn pareto_front(points: &[Point]) -> Vec<bool> {
    points
        .iter()
        .map(|b| b.known().is_some() && !points.iter().any(|a| dominates(a, b)))
        .collect()
}

/// The most accurate point with `time ≤ budget`, by index; among errors within [`ERROR_TIE`]
/// of the smallest, the fastest.
pub fn most_accurate_within(points: &[Point], budget: f64) -> Option<usize> {
    let least = points[best(points, |(t, _)| t <= budget, |(t, e)| (e, t))?].error?;
    let tie = ERROR_TIE * least.abs();
    best(points, |(t, e)| t <= budget && e <= least + tie, |(t, e)| (t, e))
}

/// The cheapest point with `error ≤ max_error` (ties: the more accurate), by index.
pub fn cheapest_under_error(points: &[Point], max_error: f64) -> Option<usize> {
    best(points, |(_, e)| e <= max_error, |(t, e)| (t, e))
}

fn best(
    points: &[Point],
    admissible: impl Fn((f64, f64)) -> bool,
    key: impl Fn((f64, f64)) -> (f64, f64),
) -> Option<usize> {
    points
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.known().map(|k| (i, k)))
        .filter(|&(_, k)| admissible(k))
        .min_by(|a, b| {
            let (ka, kb) = (key(a.1), key(b.1));
            ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
        })
        .map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter()
            .map(|&(time, e)| Point {
                time,
                band: (time, time),
                error: Some(e),
            })
            .collect()
    }

    #[test]
    fn times_inside_each_other_s_noise_tie_and_noise_picks_no_front() {
        // 1.0 ms (0.8–1.3) against 1.2 ms (1.1–1.4) with a worse error: tied in time, so the
        // faster-looking point's speed is noise and the better error dominates it; with bands
        // apart, the faster one dominates an equal error as before.
        let noisy = |time: f64, band: (f64, f64), error: f64| Point {
            time,
            band,
            error: Some(error),
        };
        let tied = [noisy(1.2, (1.1, 1.4), 2.0), noisy(1.0, (0.8, 1.3), 2.5)];
        assert_eq!(pareto_front(&tied), vec![true, false]);
        assert!(!ties(tied[0], tied[1]), "the errors differ");
        let apart = [noisy(1.2, (1.15, 1.25), 2.5), noisy(1.0, (0.95, 1.05), 2.5)];
        assert_eq!(pareto_front(&apart), vec![false, true]);
        let same = [noisy(1.2, (1.1, 1.4), 2.5), noisy(1.0, (0.8, 1.3), 2.5)];
        assert_eq!(
            pareto_front(&same),
            vec![true, true],
            "neither is faster beyond the noise"
        );
        assert!(ties(same[0], same[1]));
    }

    #[test]
    fn the_front_of_hand_made_points() {
        // (1, 10) fast and bad; (2, 5); (3, 6) dominated by (2, 5); (4, 1) slow and good;
        // (5, 1) dominated by (4, 1) (a tie in error, slower).
        let p = pts(&[(1.0, 10.0), (2.0, 5.0), (3.0, 6.0), (4.0, 1.0), (5.0, 1.0)]);
        assert_eq!(pareto_front(&p), vec![true, true, false, true, false]);
    }

    #[test]
    fn errors_within_the_tie_tolerance_count_as_equal() {
        // The slower point is better by only 0.01 %: dominated by the faster one.
        let p = pts(&[(1.0, 1.0001), (2.0, 1.0), (3.0, 0.5)]);
        assert_eq!(pareto_front(&p), vec![true, false, true]);
    }

    #[test]
    fn a_budget_prefers_the_faster_of_two_equally_accurate_points() {
        let p = pts(&[(1.0, 1.0), (2.0, 1.0 - 1e-6), (3.0, 0.5)]);
        assert_eq!(most_accurate_within(&p, 2.5), Some(0));
    }

    #[test]
    fn identical_points_are_both_kept_and_unknown_errors_never() {
        let mut p = pts(&[(1.0, 1.0), (1.0, 1.0)]);
        p.push(Point {
            time: 0.1,
            band: (0.1, 0.1),
            error: None,
        });
        p.push(Point {
            time: 0.1,
            band: (0.1, 0.1),
            error: Some(f64::NAN),
        });
        assert_eq!(pareto_front(&p), vec![true, true, false, false]);
    }

    #[test]
    fn budget_and_error_bound_choose_from_the_front() {
        let p = pts(&[(1.0, 10.0), (2.0, 5.0), (3.0, 6.0), (4.0, 1.0)]);
        assert_eq!(most_accurate_within(&p, 3.5), Some(1));
        assert_eq!(most_accurate_within(&p, 100.0), Some(3));
        assert_eq!(most_accurate_within(&p, 0.5), None);
        assert_eq!(cheapest_under_error(&p, 6.0), Some(1));
        assert_eq!(cheapest_under_error(&p, 1.0), Some(3));
        assert_eq!(cheapest_under_error(&p, 0.5), None);
    }
}
