//! Triangulation of a simple polygon in O(n log n): a sweep splits it into y-monotone pieces,
//! each of which is triangulated in linear time (de Berg, Cheong, van Kreveld, Overmars,
//! *Computational Geometry*, chapter 3).
//!
//! In: the corners of a polygon in 2-D, counter-clockwise. Out: `n − 2` counter-clockwise
//! triangles (corner numbers), or `None` when the result does not tile the polygon exactly
//! (its triangles' areas must add up to the polygon's, which fails for a self-intersecting or
//! self-touching polygon): the caller then falls back to ear clipping.
//!
//! Ties in y are broken by x (a point is *above* another when its y is larger, or equal with
//! a smaller x), then by corner number, which turns the sweep by an infinitesimal angle and
//! makes every comparison strict.

use glam::DVec2;

/// Relative difference allowed between the triangles' total area and the polygon's.
pub const AREA_TOLERANCE: f64 = 1e-9;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Start,
    Split,
    End,
    Merge,
    Regular,
}

/// The sweep's state: the polygon, the order of its corners, and the status.
struct Sweep<'a> {
    points: &'a [DVec2],
    /// Position of each corner in the top-to-bottom order.
    rank: Vec<usize>,
    kind: Vec<Kind>,
    /// `helper[e]` for edge `e` (from corner `e` to `e + 1`) while it is in the status.
    helper: Vec<usize>,
    status: Status,
    diagonals: Vec<(usize, usize)>,
    steps: u64,
}

/// Triangles tiling the simple polygon `points`, and the work it took (comparisons and stack
/// steps); `None` when the triangles do not tile it.
pub fn triangulate(points: &[DVec2]) -> (Option<Vec<[usize; 3]>>, u64) {
    let n = points.len();
    if n < 3 {
        return (None, 0);
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| above(points, a, b));
    let mut rank = vec![0; n];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r;
    }
    let mut sweep = Sweep {
        points,
        kind: (0..n).map(|i| kind(points, &rank, i)).collect(),
        rank,
        helper: vec![usize::MAX; n],
        status: Status::default(),
        diagonals: Vec::new(),
        steps: n as u64,
    };
    for &v in &order {
        sweep.handle(v);
    }
    let Sweep {
        rank,
        diagonals,
        mut steps,
        ..
    } = sweep;
    let mut triangles = Vec::with_capacity(n - 2);
    for piece in pieces(points, &diagonals) {
        steps += piece.len() as u64;
        triangulate_monotone(points, &rank, &piece, &mut triangles);
    }
    (tiles(points, &triangles).then_some(triangles), steps)
}

/// The top-to-bottom order: larger y first, then smaller x, then the smaller corner number.
fn above(points: &[DVec2], a: usize, b: usize) -> std::cmp::Ordering {
    let (p, q) = (points[a], points[b]);
    q.y.total_cmp(&p.y).then(p.x.total_cmp(&q.x)).then(a.cmp(&b))
}

fn cross(o: DVec2, a: DVec2, b: DVec2) -> f64 {
    (a - o).perp_dot(b - o)
}

fn kind(points: &[DVec2], rank: &[usize], i: usize) -> Kind {
    let n = points.len();
    let (u, w) = ((i + n - 1) % n, (i + 1) % n);
    let (u_below, w_below) = (rank[u] > rank[i], rank[w] > rank[i]);
    let convex = cross(points[u], points[i], points[w]) > 0.0;
    match (u_below, w_below, convex) {
        (true, true, true) => Kind::Start,
        (true, true, false) => Kind::Split,
        (false, false, true) => Kind::End,
        (false, false, false) => Kind::Merge,
        _ => Kind::Regular,
    }
}

impl Sweep<'_> {
    fn prev(&self, i: usize) -> usize {
        (i + self.points.len() - 1) % self.points.len()
    }

    fn diagonal_to_merge_helper(&mut self, v: usize, edge: usize) {
        let h = self.helper[edge];
        if h != usize::MAX && self.kind[h] == Kind::Merge {
            self.diagonals.push((v, h));
        }
    }

    fn handle(&mut self, v: usize) {
        let p = self.points[v];
        let before = self.prev(v);
        match self.kind[v] {
            Kind::Start => self.insert(v),
            Kind::End => {
                self.diagonal_to_merge_helper(v, before);
                self.remove(before, p);
            }
            Kind::Split => {
                if let Some(left) = self.status.left_of(self.points, p, &mut self.steps) {
                    self.diagonals.push((v, self.helper[left]));
                    self.helper[left] = v;
                }
                self.insert(v);
            }
            Kind::Merge => {
                self.diagonal_to_merge_helper(v, before);
                self.remove(before, p);
                self.merge_left(v, p);
            }
            Kind::Regular => {
                // the interior lies right of v when the boundary goes down through it
                if self.rank[before] < self.rank[v] {
                    self.diagonal_to_merge_helper(v, before);
                    self.remove(before, p);
                    self.insert(v);
                } else {
                    self.merge_left(v, p);
                }
            }
        }
    }

    fn merge_left(&mut self, v: usize, p: DVec2) {
        if let Some(left) = self.status.left_of(self.points, p, &mut self.steps) {
            self.diagonal_to_merge_helper(v, left);
            self.helper[left] = v;
        }
    }

    fn insert(&mut self, edge: usize) {
        self.helper[edge] = edge;
        self.status.insert(self.points, edge, &mut self.steps);
    }

    fn remove(&mut self, edge: usize, at: DVec2) {
        self.status.remove(self.points, edge, at, &mut self.steps);
        self.helper[edge] = usize::MAX;
    }
}

/// The x where edge `e` (corner `e` to `e + 1`) crosses the sweep line through `p`.
fn x_at(points: &[DVec2], e: usize, p: DVec2) -> f64 {
    let (a, b) = (points[e], points[(e + 1) % points.len()]);
    if a.y == b.y {
        return p.x.clamp(a.x.min(b.x), a.x.max(b.x));
    }
    let t = ((p.y - a.y) / (b.y - a.y)).clamp(0.0, 1.0);
    a.x + t * (b.x - a.x)
}

/// The edges crossing the sweep line, left to right, in blocks of at most `2 × BLOCK` (a
/// simple structure with O(√n) updates, where the status of a comb holds n/2 edges).
#[derive(Default)]
struct Status {
    blocks: Vec<Vec<usize>>,
}

const BLOCK: usize = 128;

impl Status {
    /// The first (block, offset) whose edge crosses right of `p` (or the end).
    fn position(&self, points: &[DVec2], p: DVec2, steps: &mut u64) -> (usize, usize) {
        for (b, block) in self.blocks.iter().enumerate() {
            *steps += 1;
            let last = *block.last().expect("no empty block");
            if x_at(points, last, p) > p.x {
                let offset = block.partition_point(|&e| {
                    *steps += 1;
                    x_at(points, e, p) <= p.x
                });
                return (b, offset);
            }
        }
        (self.blocks.len(), 0)
    }

    fn insert(&mut self, points: &[DVec2], edge: usize, steps: &mut u64) {
        let p = points[edge];
        let (b, offset) = self.position(points, p, steps);
        if b == self.blocks.len() {
            match self.blocks.last_mut() {
                Some(block) if block.len() < 2 * BLOCK => block.push(edge),
                _ => self.blocks.push(vec![edge]),
            }
            return;
        }
        let block = &mut self.blocks[b];
        block.insert(offset, edge);
        if block.len() > 2 * BLOCK {
            let second = block.split_off(BLOCK);
            self.blocks.insert(b + 1, second);
        }
    }

    /// Removes `edge`, which ends at `at` (found by position; by a full scan if rounding put it
    /// elsewhere, as in a polygon that touches itself).
    fn remove(&mut self, points: &[DVec2], edge: usize, at: DVec2, steps: &mut u64) {
        let (b, _) = self.position(points, at, steps);
        // rounding may put the edge a place or two off: its block and the one before, then all
        let near = b.saturating_sub(1)..(b + 1).min(self.blocks.len());
        let found = near.chain(0..self.blocks.len()).find_map(|bb| {
            *steps += 1;
            self.blocks[bb].iter().position(|&e| e == edge).map(|k| (bb, k))
        });
        if let Some((bb, k)) = found {
            self.blocks[bb].remove(k);
            if self.blocks[bb].is_empty() {
                self.blocks.remove(bb);
            }
        }
    }

    /// The edge directly left of `p`: the rightmost crossing the sweep line left of `p`.
    fn left_of(&self, points: &[DVec2], p: DVec2, steps: &mut u64) -> Option<usize> {
        let (b, offset) = self.position(points, p, steps);
        if offset > 0 {
            return Some(self.blocks[b][offset - 1]);
        }
        let b = b.checked_sub(1)?;
        self.blocks[b].last().copied()
    }
}

/// The pieces the diagonals cut the polygon into, each as its corners counter-clockwise.
fn pieces(points: &[DVec2], diagonals: &[(usize, usize)]) -> Vec<Vec<usize>> {
    let n = points.len();
    if diagonals.is_empty() {
        return vec![(0..n).collect()];
    }
    // neighbours of each corner, counter-clockwise by angle
    let mut around: Vec<Vec<usize>> = (0..n).map(|i| vec![(i + 1) % n, (i + n - 1) % n]).collect();
    for &(a, b) in diagonals {
        around[a].push(b);
        around[b].push(a);
    }
    for (i, list) in around.iter_mut().enumerate() {
        let o = points[i];
        list.sort_by(|&a, &b| {
            let (da, db) = (points[a] - o, points[b] - o);
            da.y.atan2(da.x).total_cmp(&db.y.atan2(db.x)).then(a.cmp(&b))
        });
        list.dedup();
    }
    // directed edges u → w still to trace: the polygon's edges and both ways of each diagonal
    let mut used: std::collections::HashSet<(usize, usize)> = std::collections::HashSet::new();
    let mut starts: Vec<(usize, usize)> = (0..n).map(|i| (i, (i + 1) % n)).collect();
    starts.extend(diagonals.iter().flat_map(|&(a, b)| [(a, b), (b, a)]));
    let mut result = Vec::new();
    for start in starts {
        if used.contains(&start) {
            continue;
        }
        let mut piece = Vec::new();
        let (mut u, mut w) = start;
        while used.insert((u, w)) && piece.len() <= n {
            piece.push(u);
            // leaving w: the neighbour just clockwise of u around w (the sharpest left turn)
            let list = &around[w];
            let k = list.iter().position(|&x| x == u).unwrap_or(0);
            let x = list[(k + list.len() - 1) % list.len()];
            (u, w) = (w, x);
        }
        if piece.len() >= 3 {
            result.push(piece);
        }
    }
    result
}

/// The stack triangulation of a y-monotone piece (its corners counter-clockwise).
fn triangulate_monotone(points: &[DVec2], rank: &[usize], piece: &[usize], triangles: &mut Vec<[usize; 3]>) {
    let m = piece.len();
    if m == 3 {
        triangles.push(oriented(points, [piece[0], piece[1], piece[2]]));
        return;
    }
    let top = (0..m)
        .min_by_key(|&k| rank[piece[k]])
        .expect("a piece has corners");
    let bottom = (0..m)
        .max_by_key(|&k| rank[piece[k]])
        .expect("a piece has corners");
    // counter-clockwise from the top runs down the left chain to the bottom
    let mut left = vec![false; m];
    let mut k = top;
    while k != bottom {
        left[k] = true;
        k = (k + 1) % m;
    }
    let mut sorted: Vec<usize> = (0..m).collect();
    sorted.sort_by_key(|&k| rank[piece[k]]);
    let corner = |k: usize| points[piece[k]];
    let mut stack = vec![sorted[0], sorted[1]];
    for &u in &sorted[2..m - 1] {
        let top_of_stack = *stack.last().expect("the stack holds two corners");
        if left[u] != left[top_of_stack] {
            // the other chain: u sees every stacked corner
            for pair in stack.windows(2) {
                triangles.push(oriented(points, [piece[u], piece[pair[0]], piece[pair[1]]]));
            }
            stack = vec![top_of_stack, u];
        } else {
            let mut last = stack.pop().expect("the stack holds a corner");
            while let Some(&next) = stack.last() {
                let turn = cross(corner(next), corner(last), corner(u));
                let inside = if left[u] { turn > 0.0 } else { turn < 0.0 };
                if !inside {
                    break;
                }
                triangles.push(oriented(points, [piece[next], piece[last], piece[u]]));
                last = stack.pop().expect("just seen");
            }
            stack.push(last);
            stack.push(u);
        }
    }
    let u = sorted[m - 1];
    for pair in stack.windows(2) {
        triangles.push(oriented(points, [piece[u], piece[pair[0]], piece[pair[1]]]));
    }
}

/// The triangle counter-clockwise.
fn oriented(points: &[DVec2], [a, b, c]: [usize; 3]) -> [usize; 3] {
    if cross(points[a], points[b], points[c]) < 0.0 {
        [a, c, b]
    } else {
        [a, b, c]
    }
}

/// Whether `triangles` are `n − 2` and their areas add up to the polygon's (no overlap, no gap).
fn tiles(points: &[DVec2], triangles: &[[usize; 3]]) -> bool {
    let n = points.len();
    let twice_area: f64 = (0..n).map(|i| points[i].perp_dot(points[(i + 1) % n])).sum();
    let sum: f64 = triangles
        .iter()
        .map(|&[a, b, c]| cross(points[a], points[b], points[c]))
        .sum();
    triangles.len() == n - 2 && twice_area > 0.0 && (sum - twice_area).abs() <= AREA_TOLERANCE * twice_area
}
