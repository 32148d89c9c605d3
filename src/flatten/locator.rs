//! Point location in the flat mesh Mp: a uniform grid over the uv triangles (about one cell per
//! face, each face listed in every cell its bounding box touches) and, for points outside Mp, the
//! nearest point on its boundary through a [`SegmentBvh`] of the uv boundary loops.
//!
//! Barycentric coordinates come from signed sub-triangle areas. A point is inside a face when every
//! coordinate is at least `-BARY_TOLERANCE`, so points exactly on an edge or a vertex are found
//! despite rounding; among several candidate faces the one with the largest smallest coordinate wins
//! (ties: the smaller face index), and coordinates are clamped to [0, 1] and renormalised to sum 1.

use super::frames::{face_uv, twice_signed_area};
use crate::mesh::{Point, SegmentBvh};

/// Coordinates below `-BARY_TOLERANCE` put a point outside a face.
const BARY_TOLERANCE: f64 = 1e-12;

/// A point of Mp (or M2): a face and barycentric coordinates in it (each in [0, 1], sum 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location {
    /// Face index in M2 (the same faces as Mp).
    pub face: u32,
    /// Barycentric coordinates over the face's corners, in the order of `triangles[face]`.
    pub bary: [f64; 3],
}

/// The point-location index of a flat mesh.
#[derive(Debug, Clone)]
pub(crate) struct UvLocator {
    origin: [f64; 2],
    inverse_cell: f64,
    nx: usize,
    ny: usize,
    offsets: Vec<u32>,
    faces: Vec<u32>,
    boundary: SegmentBvh,
    /// Per boundary segment: its face and the corners (0..3) of its two endpoints in that face.
    segment_faces: Vec<(u32, [u8; 2])>,
}

impl UvLocator {
    /// Builds the index over `triangles` in `uv`; `boundary_segments[i]` is the directed boundary
    /// edge of face `boundary_faces[i]`.
    pub(crate) fn new(uv: &[[f64; 2]], triangles: &[[u32; 3]], boundary: &[([u32; 2], u32)]) -> Self {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in uv {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let extent = [(hi[0] - lo[0]).max(f64::MIN_POSITIVE), (hi[1] - lo[1]).max(f64::MIN_POSITIVE)];
        let cell =
            (extent[0] * extent[1] / triangles.len().max(1) as f64).sqrt().max(extent[0].max(extent[1]) / 4096.0);
        let inverse_cell = 1.0 / cell;
        let nx = ((extent[0] * inverse_cell) as usize + 1).min(4096);
        let ny = ((extent[1] * inverse_cell) as usize + 1).min(4096);
        let mut locator = UvLocator {
            origin: lo,
            inverse_cell,
            nx,
            ny,
            offsets: Vec::new(),
            faces: Vec::new(),
            boundary: SegmentBvh::new(Vec::new(), Vec::new()),
            segment_faces: Vec::new(),
        };
        // Counting sort into cells: count, prefix-sum, fill (faces stay in increasing order per cell).
        let cells_of = |t: &[u32; 3]| {
            let p = face_uv(uv, *t);
            let lo = locator.cell_of([p[0][0].min(p[1][0]).min(p[2][0]), p[0][1].min(p[1][1]).min(p[2][1])]);
            let hi = locator.cell_of([p[0][0].max(p[1][0]).max(p[2][0]), p[0][1].max(p[1][1]).max(p[2][1])]);
            (lo, hi)
        };
        let mut offsets = vec![0u32; nx * ny + 1];
        for t in triangles {
            let ((x0, y0), (x1, y1)) = cells_of(t);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    offsets[y * nx + x + 1] += 1;
                }
            }
        }
        for i in 0..nx * ny {
            offsets[i + 1] += offsets[i];
        }
        let mut fill = offsets.clone();
        let mut faces = vec![0u32; offsets[nx * ny] as usize];
        for (f, t) in triangles.iter().enumerate() {
            let ((x0, y0), (x1, y1)) = cells_of(t);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = y * nx + x;
                    faces[fill[c] as usize] = f as u32;
                    fill[c] += 1;
                }
            }
        }
        locator.offsets = offsets;
        locator.faces = faces;
        let points: Vec<Point> = uv.iter().map(|p| Point::new(p[0], p[1], 0.0)).collect();
        let segments: Vec<[u32; 2]> = boundary.iter().map(|(s, _)| *s).collect();
        locator.segment_faces = boundary
            .iter()
            .map(|&([a, b], f)| {
                let t = triangles[f as usize];
                let corner = |v: u32| t.iter().position(|&w| w == v).unwrap_or(0) as u8;
                (f, [corner(a), corner(b)])
            })
            .collect();
        locator.boundary = SegmentBvh::new(points, segments);
        locator
    }

    /// Grid cell of a point, clamped to the grid.
    fn cell_of(&self, p: [f64; 2]) -> (usize, usize) {
        let x = ((p[0] - self.origin[0]) * self.inverse_cell).max(0.0) as usize;
        let y = ((p[1] - self.origin[1]) * self.inverse_cell).max(0.0) as usize;
        (x.min(self.nx - 1), y.min(self.ny - 1))
    }

    /// The face containing `p` (see the module docs for edges, vertices and ties).
    pub(crate) fn locate(&self, p: [f64; 2], uv: &[[f64; 2]], triangles: &[[u32; 3]]) -> Option<Location> {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return None;
        }
        let gx = (p[0] - self.origin[0]) * self.inverse_cell;
        let gy = (p[1] - self.origin[1]) * self.inverse_cell;
        // Outside the grid by more than rounding: no face can contain the point.
        let slack = 1e-9;
        if gx < -slack || gy < -slack || gx > self.nx as f64 + slack || gy > self.ny as f64 + slack {
            return None;
        }
        let (x, y) = self.cell_of(p);
        let c = y * self.nx + x;
        let mut best: Option<(f64, u32, [f64; 3])> = None;
        for &f in &self.faces[self.offsets[c] as usize..self.offsets[c + 1] as usize] {
            let bary = barycentric(p, face_uv(uv, triangles[f as usize]));
            let worst = bary[0].min(bary[1]).min(bary[2]);
            if worst >= -BARY_TOLERANCE && best.map_or(true, |(w, _, _)| worst > w) {
                best = Some((worst, f, bary));
            }
        }
        best.map(|(_, face, bary)| Location { face, bary: clamp_bary(bary) })
    }

    /// The nearest point of Mp's boundary to `p`: its location and distance.
    pub(crate) fn nearest_on_boundary(&self, p: [f64; 2]) -> Option<(Location, f64)> {
        let hit = self.boundary.closest_point(&Point::new(p[0], p[1], 0.0))?;
        let (face, [ca, cb]) = self.segment_faces[hit.segment as usize];
        let mut bary = [0.0; 3];
        bary[ca as usize] += 1.0 - hit.t;
        bary[cb as usize] += hit.t;
        Some((Location { face, bary }, hit.distance_squared.sqrt()))
    }
}

/// Barycentric coordinates of `p` in triangle `t` (unnormalised rounding aside, they sum to 1).
pub(crate) fn barycentric(p: [f64; 2], t: [[f64; 2]; 3]) -> [f64; 3] {
    let area = twice_signed_area(t);
    let b0 = twice_signed_area([p, t[1], t[2]]) / area;
    let b1 = twice_signed_area([t[0], p, t[2]]) / area;
    let b2 = twice_signed_area([t[0], t[1], p]) / area;
    [b0, b1, b2]
}

/// Clamps coordinates to [0, 1] and renormalises them to sum 1.
fn clamp_bary(b: [f64; 3]) -> [f64; 3] {
    let c = b.map(|x| x.clamp(0.0, 1.0));
    let s = c[0] + c[1] + c[2];
    c.map(|x| x / s)
}
