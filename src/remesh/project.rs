//! Keeping the remeshed surface M2 on the input M1: interior vertices go to their closest point on
//! M1 (through a [`TriangleBvh`]); boundary vertices live on the boundary polylines of M1 as an
//! arc-length parameter on their own loop.
//!
//! Storing boundary vertices as `(loop, s)` instead of projecting them to the nearest boundary point
//! guarantees what closest-point projection cannot: a vertex never jumps to another loop or across a
//! corner or a narrow part of its loop, and neighbours along the boundary keep their order. This is
//! the 1D counterpart of the feature-line handling of pmp-library's remeshing (tangential smoothing
//! along feature edges) and of CGAL's `relax_constraints` option.

use crate::mesh::{Point, TriMesh, TriangleBvh};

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

/// The reference surface M1: its triangles for closest points and its boundary loops as curves.
#[derive(Debug, Clone)]
pub(crate) struct Reference {
    bvh: TriangleBvh,
    /// Boundary loops of M1 in [`crate::mesh::Topology::boundary_loops`] order.
    pub loops: Vec<LoopCurve>,
}

impl Reference {
    /// The reference for `mesh` with boundary loops `loops` (vertex indices of `mesh`).
    pub fn new(mesh: &TriMesh, loops: &[Vec<u32>]) -> Self {
        let loops =
            loops.iter().map(|l| LoopCurve::new(l.iter().map(|&v| mesh.positions[v as usize]).collect())).collect();
        Reference { bvh: TriangleBvh::new(mesh), loops }
    }

    /// Closest point on M1 (the point itself for a mesh without faces, which validation excludes).
    pub fn project(&self, p: &Point) -> Point {
        self.bvh.closest_point(p).map_or(*p, |c| c.point)
    }

    /// Distance from `p` to M1.
    pub fn distance(&self, p: &Point) -> f64 {
        self.bvh.closest_point(p).map_or(0.0, |c| c.distance_squared.sqrt())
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
    fn mid_takes_the_shorter_arc() {
        let c = unit_square();
        assert_eq!(c.mid(1.0, 2.0), 1.5);
        assert_eq!(c.mid(3.5, 0.5), 0.0);
        assert_eq!(c.mid(0.5, 3.5), 0.0);
        assert_eq!(c.forward(3.5, 0.5), 1.0);
    }
}
