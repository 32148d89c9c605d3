//! Bounding-volume hierarchies for closest-point queries: onto a triangle mesh (projection onto M1)
//! and onto polylines (projection onto boundary curves).
//!
//! Binary AABB tree, built by median split on the longest axis of the primitive centroids (O(n log n)),
//! queried depth-first, nearer child first, pruning boxes farther than the best hit. Closest point on a
//! triangle follows Ericson, *Real-Time Collision Detection* (2005), section 5.1.5 (Voronoi regions).
//! Ties are broken by the smaller primitive index, so queries are deterministic.

use super::{Point, TriMesh, Vector};

#[derive(Debug, Clone, Copy)]
struct Node {
    min: [f64; 3],
    max: [f64; 3],
    /// Leaf: `first..first + count` into `order`; inner: `count == 0`, children `first`, `first + 1`.
    first: u32,
    count: u32,
}

const LEAF_SIZE: usize = 4;

#[derive(Debug, Clone)]
struct Bvh {
    nodes: Vec<Node>,
    order: Vec<u32>,
}

impl Bvh {
    fn build(boxes: &[([f64; 3], [f64; 3])]) -> Self {
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        let centroids: Vec<[f64; 3]> = boxes
            .iter()
            .map(|(lo, hi)| [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])])
            .collect();
        let mut nodes = Vec::with_capacity(2 * boxes.len() / LEAF_SIZE + 1);
        nodes.push(Node { min: [0.0; 3], max: [0.0; 3], first: 0, count: 0 });
        // Explicit stack of (node index, range) to avoid recursion depth issues.
        let mut stack = vec![(0usize, 0usize, boxes.len())];
        while let Some((node, start, end)) = stack.pop() {
            let mut min = [f64::INFINITY; 3];
            let mut max = [f64::NEG_INFINITY; 3];
            let mut cmin = [f64::INFINITY; 3];
            let mut cmax = [f64::NEG_INFINITY; 3];
            for &p in &order[start..end] {
                let (lo, hi) = boxes[p as usize];
                let c = centroids[p as usize];
                for k in 0..3 {
                    min[k] = min[k].min(lo[k]);
                    max[k] = max[k].max(hi[k]);
                    cmin[k] = cmin[k].min(c[k]);
                    cmax[k] = cmax[k].max(c[k]);
                }
            }
            nodes[node].min = min;
            nodes[node].max = max;
            if end - start <= LEAF_SIZE {
                nodes[node].first = start as u32;
                nodes[node].count = (end - start) as u32;
                continue;
            }
            let axis = (0..3).max_by(|&a, &b| (cmax[a] - cmin[a]).total_cmp(&(cmax[b] - cmin[b]))).unwrap();
            let mid = (start + end) / 2;
            order[start..end].select_nth_unstable_by(mid - start, |&a, &b| {
                centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis]).then(a.cmp(&b))
            });
            let left = nodes.len();
            nodes.push(Node { min: [0.0; 3], max: [0.0; 3], first: 0, count: 0 });
            nodes.push(Node { min: [0.0; 3], max: [0.0; 3], first: 0, count: 0 });
            nodes[node].first = left as u32;
            nodes[node].count = 0;
            stack.push((left, start, mid));
            stack.push((left + 1, mid, end));
        }
        Bvh { nodes, order }
    }

    fn box_distance_squared(n: &Node, p: &Point) -> f64 {
        (0..3).map(|k| (n.min[k] - p[k]).max(0.0).max(p[k] - n.max[k]).powi(2)).sum()
    }

    /// Nearest primitive to `p` under `dist2(prim) -> squared distance`. Returns (prim, d2).
    fn nearest(&self, p: &Point, mut dist2: impl FnMut(u32) -> f64) -> Option<(u32, f64)> {
        if self.order.is_empty() {
            return None;
        }
        let mut best = (u32::MAX, f64::INFINITY);
        let mut stack: Vec<(u32, f64)> = Vec::with_capacity(64);
        stack.push((0, Self::box_distance_squared(&self.nodes[0], p)));
        while let Some((ni, d)) = stack.pop() {
            if d > best.1 {
                continue;
            }
            let n = &self.nodes[ni as usize];
            if n.count > 0 {
                for &prim in &self.order[n.first as usize..(n.first + n.count) as usize] {
                    let d2 = dist2(prim);
                    if d2 < best.1 || (d2 == best.1 && prim < best.0) {
                        best = (prim, d2);
                    }
                }
            } else {
                let (a, b) = (n.first, n.first + 1);
                let da = Self::box_distance_squared(&self.nodes[a as usize], p);
                let db = Self::box_distance_squared(&self.nodes[b as usize], p);
                // Push the farther child first so the nearer is explored first.
                if da <= db {
                    stack.push((b, db));
                    stack.push((a, da));
                } else {
                    stack.push((a, da));
                    stack.push((b, db));
                }
            }
        }
        Some(best)
    }
}

/// The closest point on a triangle mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// The face that holds the point.
    pub face: u32,
    /// The point, model units.
    pub point: Point,
    /// Barycentric coordinates of `point` in `face` (sum 1, each in [0, 1]).
    pub bary: [f64; 3],
    /// Squared distance from the query point.
    pub distance_squared: f64,
}

/// Closest point to `p` on triangle `(a, b, c)` and its barycentric coordinates
/// (Ericson 2005, section 5.1.5).
pub fn closest_point_on_triangle(p: &Point, a: &Point, b: &Point, c: &Point) -> (Point, [f64; 3]) {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(&ap);
    let d2 = ac.dot(&ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (*a, [1.0, 0.0, 0.0]);
    }
    let bp = p - b;
    let d3 = ab.dot(&bp);
    let d4 = ac.dot(&bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (*b, [0.0, 1.0, 0.0]);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, [1.0 - v, v, 0.0]);
    }
    let cp = p - c;
    let d5 = ab.dot(&cp);
    let d6 = ac.dot(&cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (*c, [0.0, 0.0, 1.0]);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, [1.0 - w, 0.0, w]);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, [0.0, 1.0 - w, w]);
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    (a + ab * v + ac * w, [1.0 - v - w, v, w])
}

/// Closest point to `p` on segment `(a, b)`: returns the point and its parameter `t` in [0, 1].
pub fn closest_point_on_segment(p: &Point, a: &Point, b: &Point) -> (Point, f64) {
    let ab: Vector = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 { ((p - a).dot(&ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (a + ab * t, t)
}

/// Closest-point index over the triangles of a mesh (owns a copy of the geometry).
#[derive(Debug, Clone)]
pub struct TriangleBvh {
    mesh: TriMesh,
    bvh: Bvh,
}

impl TriangleBvh {
    /// Builds the index. Faces may be degenerate (they are never nearer than their edges).
    pub fn new(mesh: &TriMesh) -> Self {
        let boxes: Vec<_> = (0..mesh.n_faces())
            .map(|f| {
                let c = mesh.corners(f);
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                for p in &c {
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                }
                (lo, hi)
            })
            .collect();
        TriangleBvh { mesh: mesh.clone(), bvh: Bvh::build(&boxes) }
    }

    /// The indexed mesh.
    pub fn mesh(&self) -> &TriMesh {
        &self.mesh
    }

    /// Closest point on the mesh to `p`; `None` only for a mesh without faces.
    pub fn closest_point(&self, p: &Point) -> Option<ClosestPoint> {
        let (face, d2) = self.bvh.nearest(p, |f| {
            let [a, b, c] = self.mesh.corners(f as usize);
            (closest_point_on_triangle(p, &a, &b, &c).0 - p).norm_squared()
        })?;
        let [a, b, c] = self.mesh.corners(face as usize);
        let (point, bary) = closest_point_on_triangle(p, &a, &b, &c);
        Some(ClosestPoint { face, point, bary, distance_squared: d2 })
    }
}

/// A hit on a polyline set: segment index, parameter along it, point and squared distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentHit {
    /// Index into the segment list given to [`SegmentBvh::new`].
    pub segment: u32,
    /// Parameter in [0, 1] from the segment's first to its second point.
    pub t: f64,
    /// The closest point.
    pub point: Point,
    /// Squared distance from the query point.
    pub distance_squared: f64,
}

/// Closest-point index over line segments (boundary polylines).
#[derive(Debug, Clone)]
pub struct SegmentBvh {
    points: Vec<Point>,
    segments: Vec<[u32; 2]>,
    bvh: Bvh,
}

impl SegmentBvh {
    /// Builds the index over `segments` (pairs of indices into `points`).
    pub fn new(points: Vec<Point>, segments: Vec<[u32; 2]>) -> Self {
        let boxes: Vec<_> = segments
            .iter()
            .map(|&[a, b]| {
                let (p, q) = (points[a as usize], points[b as usize]);
                ([p.x.min(q.x), p.y.min(q.y), p.z.min(q.z)], [p.x.max(q.x), p.y.max(q.y), p.z.max(q.z)])
            })
            .collect();
        SegmentBvh { bvh: Bvh::build(&boxes), points, segments }
    }

    /// Segments of the index.
    pub fn segments(&self) -> &[[u32; 2]] {
        &self.segments
    }

    /// Points of the index.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Closest point on any segment to `p`; `None` when there are no segments.
    pub fn closest_point(&self, p: &Point) -> Option<SegmentHit> {
        self.closest_point_filtered(p, |_| true)
    }

    /// Closest point on the segments accepted by `keep` (e.g. one boundary loop).
    pub fn closest_point_filtered(&self, p: &Point, keep: impl Fn(u32) -> bool) -> Option<SegmentHit> {
        let (segment, d2) = self.bvh.nearest(p, |s| {
            if !keep(s) {
                return f64::INFINITY;
            }
            let [a, b] = self.segments[s as usize];
            (closest_point_on_segment(p, &self.points[a as usize], &self.points[b as usize]).0 - p).norm_squared()
        })?;
        if !d2.is_finite() {
            return None;
        }
        let [a, b] = self.segments[segment as usize];
        let (point, t) = closest_point_on_segment(p, &self.points[a as usize], &self.points[b as usize]);
        Some(SegmentHit { segment, t, point, distance_squared: d2 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_regions() {
        let (a, b, c) = (Point::new(0., 0., 0.), Point::new(1., 0., 0.), Point::new(0., 1., 0.));
        let (q, w) = closest_point_on_triangle(&Point::new(0.25, 0.25, 3.0), &a, &b, &c);
        assert!((q - Point::new(0.25, 0.25, 0.0)).norm() < 1e-15);
        assert!((w[0] - 0.5).abs() < 1e-15 && (w[1] - 0.25).abs() < 1e-15);
        assert_eq!(closest_point_on_triangle(&Point::new(-1., -1., 0.), &a, &b, &c).0, a);
        let (q, _) = closest_point_on_triangle(&Point::new(1., 1., 0.), &a, &b, &c);
        assert!((q - Point::new(0.5, 0.5, 0.0)).norm() < 1e-15);
    }

    /// Brute force agrees with the tree on a wavy mesh.
    #[test]
    fn bvh_matches_brute_force() {
        let n = 20;
        let mut xyz = vec![];
        for j in 0..=n {
            for i in 0..=n {
                let (x, y) = (i as f64, j as f64);
                xyz.extend_from_slice(&[x, y, (x * 0.3).sin() * (y * 0.2).cos() * 2.0]);
            }
        }
        let mut tri = vec![];
        let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
        for j in 0..n {
            for i in 0..n {
                tri.extend_from_slice(&[
                    id(i, j),
                    id(i + 1, j),
                    id(i + 1, j + 1),
                    id(i, j),
                    id(i + 1, j + 1),
                    id(i, j + 1),
                ]);
            }
        }
        let mesh = TriMesh::from_flat(&xyz, &tri).unwrap();
        let bvh = TriangleBvh::new(&mesh);
        let mut s = 12345u64;
        let mut rnd = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200 {
            let p = Point::new(rnd() * 24.0 - 2.0, rnd() * 24.0 - 2.0, rnd() * 8.0 - 4.0);
            let hit = bvh.closest_point(&p).unwrap();
            let brute = (0..mesh.n_faces())
                .map(|f| {
                    let [a, b, c] = mesh.corners(f);
                    (closest_point_on_triangle(&p, &a, &b, &c).0 - p).norm_squared()
                })
                .fold(f64::INFINITY, f64::min);
            assert!((hit.distance_squared - brute).abs() <= 1e-12 * brute.max(1.0));
        }
        let seg = SegmentBvh::new(mesh.positions.clone(), (0..n as u32).map(|i| [i, i + 1]).collect());
        let (a, b) = (mesh.positions[3], mesh.positions[4]);
        let h = seg.closest_point(&(a + (b - a) * 0.3 + Vector::new(0.0, -1.0, 0.0))).unwrap();
        assert_eq!(h.segment, 3);
        assert!((h.t - 0.3).abs() < 1e-12);
        assert!((h.distance_squared - 1.0).abs() < 1e-12);
    }
}
