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
//! Pure functions of the points; `O(n²)`, fine for sweeps of hundreds.

/// One configuration's cost and error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Seconds (or milliseconds) per frame.
    pub time: f64,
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

/// Whether `a` dominates `b`: no worse in both, better in one (errors within [`ERROR_TIE`] tie).
fn dominates(a: (f64, f64), b: (f64, f64)) -> bool {
    let tie = ERROR_TIE * a.1.abs().max(b.1.abs());
    let error_no_worse = a.1 <= b.1 + tie;
    let error_better = a.1 < b.1 - tie;
    a.0 <= b.0 && error_no_worse && (a.0 < b.0 || error_better)
}

/// For each point, whether it is on the front.
pub fn pareto_front(points: &[Point]) -> Vec<bool> {
    points
        .iter()
        .map(|p| {
            p.known()
                .is_some_and(|b| !points.iter().filter_map(Point::known).any(|a| dominates(a, b)))
        })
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
            .map(|&(time, e)| Point { time, error: Some(e) })
            .collect()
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
            error: None,
        });
        p.push(Point {
            time: 0.1,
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
