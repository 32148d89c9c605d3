//! Keeping the remeshed surface M2 on the input M1: interior vertices go to their closest point on
//! M1 (through a [`TriangleBvh`]); boundary vertices live on the boundary polylines of M1 as an
//! arc-length parameter on their own loop.
//!
//! Storing boundary vertices as `(loop, s)` instead of projecting them to the nearest boundary point
//! guarantees what closest-point projection cannot: a vertex never jumps to another loop or across a
//! corner or a narrow part of its loop, and neighbours along the boundary keep their order. This is
//! the 1D counterpart of the feature-line handling of pmp-library's remeshing (tangential smoothing
//! along feature edges) and of CGAL's `relax_constraints` option.

use crate::mesh::{closest_point_on_triangle, Point, Topology, TriMesh, TriangleBvh};

/// One boundary loop of M1 as a closed polyline with cumulative arc length.
#[derive(Debug, Clone)]
pub(crate) struct LoopCurve {
    points: Vec<Point>,
    /// `cumulative[i]` = arc length from `points[0]` to `points[i]`; one extra entry = total length.
    cumulative: Vec<f64>,
}

impl LoopCurve {
    /// The closed polyline through `points` (last joined to first).
    pub fn new(points: Vec<Point>) -> Self {
        let n = points.len();
        let mut cumulative = Vec::with_capacity(n + 1);
        let mut s = 0.0;
        cumulative.push(0.0);
        for i in 0..n {
            s += (points[(i + 1) % n] - points[i]).norm();
            cumulative.push(s);
        }
        LoopCurve { points, cumulative }
    }

    /// Total length.
    pub fn length(&self) -> f64 {
        *self.cumulative.last().unwrap_or(&0.0)
    }

    /// Arc-length parameter of polyline vertex `i`.
    pub fn vertex_param(&self, i: usize) -> f64 {
        self.cumulative[i]
    }

    /// Wraps `s` into `[0, length)`.
    pub fn wrap(&self, s: f64) -> f64 {
        let len = self.length();
        let w = s.rem_euclid(len);
        if w >= len {
            0.0
        } else {
            w
        }
    }

    /// Point at arc length `s` (wrapped).
    pub fn eval(&self, s: f64) -> Point {
        let s = self.wrap(s);
        let n = self.points.len();
        let i = (self.cumulative.partition_point(|&c| c <= s).max(1) - 1).min(n - 1);
        let seg = self.cumulative[i + 1] - self.cumulative[i];
        let t = if seg > 0.0 { ((s - self.cumulative[i]) / seg).clamp(0.0, 1.0) } else { 0.0 };
        let (a, b) = (self.points[i], self.points[(i + 1) % n]);
        a + (b - a) * t
    }

    /// Forward arc length from `a` to `b` (in `[0, length)`).
    pub fn forward(&self, a: f64, b: f64) -> f64 {
        (b - a).rem_euclid(self.length())
    }

    /// Midpoint parameter of the shorter arc between `a` and `b`.
    pub fn mid(&self, a: f64, b: f64) -> f64 {
        let d = self.forward(a, b);
        if d <= 0.5 * self.length() {
            self.wrap(a + 0.5 * d)
        } else {
            self.wrap(b + 0.5 * (self.length() - d))
        }
    }
}

/// Walk steps of [`Reference::project_near`] before it falls back to the BVH.
const MAX_WALK_STEPS: usize = 16;

/// The reference surface M1: its triangles for closest points and its boundary loops as curves.
#[derive(Debug, Clone)]
pub(crate) struct Reference {
    bvh: TriangleBvh,
    /// Faces around each M1 vertex (CSR: `star[star_start[v]..star_start[v + 1]]`).
    star_start: Vec<u32>,
    star: Vec<u32>,
    /// Boundary loops of M1 in [`crate::mesh::Topology::boundary_loops`] order.
    pub loops: Vec<LoopCurve>,
}

impl Reference {
    /// The reference for `mesh` with topology `topo`.
    pub fn new(mesh: &TriMesh, topo: &Topology) -> Self {
        let loops = topo
            .boundary_loops
            .iter()
            .map(|l| LoopCurve::new(l.iter().map(|&v| mesh.positions[v as usize]).collect()))
            .collect();
        let mut star_start = Vec::with_capacity(mesh.n_vertices() + 1);
        let mut star = Vec::with_capacity(3 * mesh.n_faces());
        star_start.push(0);
        for v in 0..mesh.n_vertices() as u32 {
            star.extend_from_slice(topo.vertex_faces(v));
            star_start.push(star.len() as u32);
        }
        Reference { bvh: TriangleBvh::new(mesh), star_start, star, loops }
    }

    /// Cross product of face `f`'s edges (twice its area along its normal).
    pub fn face_cross(&self, f: u32) -> crate::mesh::Vector {
        self.bvh.mesh().face_cross(f as usize)
    }

    /// A face of M1 at vertex `v` (a starting hint for [`Reference::project_near`]).
    pub fn face_at(&self, v: u32) -> u32 {
        self.star[self.star_start[v as usize] as usize]
    }

    /// Closest point on M1 to `p` found by walking from face `hint` (the face of the vertex's last
    /// projection): each step takes the closest point over the faces around the current face's
    /// corners; it stops when that point lies inside a face or on an edge or vertex whose faces were
    /// all examined (a local minimum of the distance), and falls back to the BVH after
    /// [`MAX_WALK_STEPS`]. Returns the point and its face. Vertices move by a fraction of an edge per
    /// step, so the walk usually ends after one step, several times faster than a BVH query.
    pub fn project_near(&self, p: &Point, hint: u32) -> (Point, u32) {
        let mesh = self.bvh.mesh();
        // Fast path: the orthogonal foot inside the hint face is a local minimum already.
        let [a, b, c] = mesh.corners(hint as usize);
        let (q, bary) = closest_point_on_triangle(p, &a, &b, &c);
        if bary.iter().all(|&w| w > 0.0) {
            return (q, hint);
        }
        let mut face = hint;
        for _ in 0..MAX_WALK_STEPS {
            let corners = mesh.triangles[face as usize];
            let mut best = (f64::INFINITY, face, *p, [0.0; 3]);
            for (k, &c) in corners.iter().enumerate() {
                for &f in &self.star[self.star_start[c as usize] as usize..self.star_start[c as usize + 1] as usize] {
                    // A face around an earlier corner too was examined already (same order as
                    // without this test, so the same result, with a third of the closest-point work).
                    let t = mesh.triangles[f as usize];
                    if corners[..k].iter().any(|c| t.contains(c)) {
                        continue;
                    }
                    let [a, b, cc] = mesh.corners(f as usize);
                    let (q, bary) = closest_point_on_triangle(p, &a, &b, &cc);
                    let d = (q - p).norm_squared();
                    if d < best.0 {
                        best = (d, f, q, bary);
                    }
                }
            }
            let (_, f, q, bary) = best;
            // The point's support: the face's corners with non-zero barycentric weight. It is a local
            // minimum when every face touching the support was examined, i.e. the support contains
            // a corner of the current face (whose whole star was searched).
            let t = mesh.triangles[f as usize];
            let support_examined = (0..3).any(|k| bary[k] > 0.0 && corners.contains(&t[k]))
                && (0..3).filter(|&k| bary[k] > 0.0).count() <= 2
                || bary.iter().all(|&b| b > 0.0);
            if support_examined {
                return (q, f);
            }
            if f == face {
                break;
            }
            face = f;
        }
        self.bvh.closest_point(p).map_or((*p, hint), |c| (c.point, c.face))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_square() -> LoopCurve {
        LoopCurve::new(vec![
            Point::new(0., 0., 0.),
            Point::new(1., 0., 0.),
            Point::new(1., 1., 0.),
            Point::new(0., 1., 0.),
        ])
    }

    #[test]
    fn eval_wraps_and_interpolates() {
        let c = unit_square();
        assert_eq!(c.length(), 4.0);
        assert_eq!(c.eval(0.5), Point::new(0.5, 0., 0.));
        assert_eq!(c.eval(2.25), Point::new(0.75, 1., 0.));
        assert_eq!(c.eval(4.5), Point::new(0.5, 0., 0.));
        assert_eq!(c.eval(-0.5), Point::new(0., 0.5, 0.));
        assert_eq!(c.eval(4.0), Point::new(0., 0., 0.));
    }

    #[test]
    fn walk_projection_matches_the_bvh_on_a_curved_roof() {
        let s = crate::surfaces::builtin_cached("dome").unwrap();
        let topo = s.mesh.topology().unwrap();
        let r = Reference::new(&s.mesh, &topo);
        let bvh = TriangleBvh::new(&s.mesh);
        // Points above and below the surface, walked from a face a few faces away.
        for (k, f) in (0..s.mesh.n_faces()).step_by(37).enumerate() {
            let [a, b, c] = s.mesh.corners(f);
            let mut p = Point::from((a.coords * 0.2 + b.coords * 0.5 + c.coords * 0.3) / 1.0);
            p.z += if k % 2 == 0 { 0.3 } else { -0.3 };
            p.x += 0.4;
            let hint = r.face_at(s.mesh.triangles[f][0]);
            let (q, face) = r.project_near(&p, hint);
            let exact = bvh.closest_point(&p).unwrap();
            assert!(((q - p).norm() - exact.distance_squared.sqrt()).abs() < 1e-12, "face {f}");
            assert!(face < s.mesh.n_faces() as u32);
        }
    }

    #[test]
    fn mid_takes_the_shorter_arc() {
        let c = unit_square();
        assert_eq!(c.mid(1.0, 2.0), 1.5);
        assert_eq!(c.mid(3.5, 0.5), 0.0);
        assert_eq!(c.mid(0.5, 3.5), 0.0);
        assert_eq!(c.forward(3.5, 0.5), 1.0);
    }
}
