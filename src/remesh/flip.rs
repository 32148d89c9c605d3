//! Step 3 of a remeshing iteration: flip edges to bring vertex valences toward their targets
//! (Botsch & Kobbelt 2004: 6 inside, 4 on a straight boundary), and the final angle-improving flips.
//!
//! The boundary target generalises "4" to corners: a boundary vertex whose interior angle is `a`
//! ideally holds `round(a / 60 deg)` near-equilateral triangles, so its target valence is that plus
//! one (at least 2): 4 on a straight boundary, 3 at a 90-120 degree corner, 2 at a 60-80 degree corner.
//! Without it, a sharp corner would be split into thin slivers by flips chasing valence 4.

use super::Remesher;
use crate::mesh::Point;
use std::f64::consts::FRAC_PI_3;

/// New faces of a flip must keep their normals within 60 degrees of both old faces' normals.
const MIN_NORMAL_COSINE: f64 = 0.5;
/// Gain in the cosine of the smaller minimum angle of a flip's two faces that makes an angle-driven
/// flip (and a valence-neutral one) worth it: any real gain. Measured (before the lattice seed, on
/// plain iterations from M1) at L = plan diagonal / 40 for
/// the valence-neutral flips against a gain of 0.05 rad (3 degrees): saddle edge-length CoV 0.1006 ->
/// 0.0973 (5-7 dislocations glide further and annihilate: 161 -> 151 interior defects), other roofs
/// within 0.001. Angles are compared through their cosines, so no `acos` is evaluated.
const MIN_COSINE_GAIN: f64 = 1e-9;
/// Safety cap on flip sweeps.
const MAX_SWEEPS: usize = 10;

impl Remesher {
    /// Target valence of vertex `v` (see the module docs).
    fn target_valence(&self, v: u32) -> i64 {
        if !self.mesh.is_boundary_vertex(v) {
            return 6;
        }
        let m = &self.mesh;
        let p = m.pos[v as usize];
        let mut angle = 0.0;
        for h in m.outgoing(v) {
            if m.is_boundary_halfedge(h) {
                continue;
            }
            let a = m.pos[m.to(h) as usize] - p;
            let b = m.pos[m.to(m.next(h)) as usize] - p;
            angle += a.angle(&b);
        }
        ((angle / FRAC_PI_3).round() as i64 + 1).max(2)
    }

    /// The four vertices around interior edge `e`: its ends `v0 -> v1` and the opposite vertices
    /// `v2` (left of `v0 -> v1`) and `v3` (right).
    fn quad(&self, e: u32) -> [u32; 4] {
        let m = &self.mesh;
        let h = 2 * e;
        [m.from(h), m.to(h), m.to(m.next(h)), m.to(m.next(h + 1))]
    }

    /// Flipping `e` keeps both new faces oriented like the old ones.
    fn flip_geometry_ok(&self, q: [u32; 4]) -> bool {
        let p = q.map(|v| self.mesh.pos[v as usize]);
        let cross = |a: &Point, b: &Point, c: &Point| (b - a).cross(&(c - a));
        let old = [cross(&p[0], &p[1], &p[2]), cross(&p[1], &p[0], &p[3])];
        let new = [cross(&p[0], &p[3], &p[2]), cross(&p[3], &p[1], &p[2])];
        new.iter().all(|n| old.iter().all(|o| n.dot(o) > MIN_NORMAL_COSINE * n.norm() * o.norm()))
    }

    /// Valence-driven flips; returns the number of flips.
    pub(super) fn equalize_valences(&mut self) -> usize {
        // Valences change only by the flips below, targets not at all (a flip keeps the angle sum
        // at a vertex): both are computed once.
        let n = self.mesh.n_vertex_slots();
        let mut deviation: Vec<i64> = (0..n as u32)
            .map(|v| if self.mesh.vertex_deleted(v) { 0 } else { self.mesh.valence(v) as i64 - self.target_valence(v) })
            .collect();
        let mut total = 0;
        for _ in 0..MAX_SWEEPS {
            let mut flips = 0;
            for e in 0..self.mesh.n_edge_slots() as u32 {
                if self.mesh.edge_deleted(e) || self.mesh.is_boundary_edge(e) {
                    continue;
                }
                let q = self.quad(e);
                let dev = q.map(|v| deviation[v as usize]);
                let before: i64 = dev.iter().map(|d| d * d).sum();
                let after = (dev[0] - 1).pow(2) + (dev[1] - 1).pow(2) + (dev[2] + 1).pow(2) + (dev[3] + 1).pow(2);
                // No boundary vertex below its target: that would make an ear (a face with two
                // boundary edges) at a vertex whose angle needs more faces.
                let below = |i: usize| dev[i] <= 0 && self.mesh.is_boundary_vertex(q[i]);
                // Equal valence energy: flip when it raises the minimum angle, which lets
                // 5-7 dislocations glide (and annihilate) instead of freezing.
                let tie = after == before && {
                    let p = q.map(|v| self.mesh.pos[v as usize]);
                    flip_raises_min_angle(&p)
                };
                if (after < before || tie)
                    && !below(0)
                    && !below(1)
                    && self.mesh.is_flip_ok(e)
                    && self.flip_geometry_ok(q)
                {
                    self.mesh.flip(e);
                    for (i, d) in [-1, -1, 1, 1].into_iter().enumerate() {
                        deviation[q[i] as usize] += d;
                    }
                    flips += 1;
                }
            }
            total += flips;
            if flips == 0 {
                break;
            }
        }
        total
    }

    /// Flips edges whose flip raises the smaller minimum angle of their two faces (a local
    /// Delaunay-like criterion that removes caps and needles); returns the number of flips.
    pub(super) fn improve_angles(&mut self) -> usize {
        let mut total = 0;
        for _ in 0..MAX_SWEEPS {
            let mut flips = 0;
            for e in 0..self.mesh.n_edge_slots() as u32 {
                if self.mesh.edge_deleted(e) || self.mesh.is_boundary_edge(e) {
                    continue;
                }
                let q = self.quad(e);
                let p = q.map(|v| self.mesh.pos[v as usize]);
                if flip_raises_min_angle(&p) && self.mesh.is_flip_ok(e) && self.flip_geometry_ok(q) {
                    self.mesh.flip(e);
                    flips += 1;
                }
            }
            total += flips;
            if flips == 0 {
                break;
            }
        }
        total
    }
}

/// True when flipping the edge `p[0]-p[1]` of the quad `p` (opposite vertices `p[2]` left, `p[3]`
/// right) raises the smaller of the two faces' minimum angles by more than [`MIN_COSINE_GAIN`] in
/// cosine.
fn flip_raises_min_angle(p: &[Point; 4]) -> bool {
    let before = max_cosine(&p[0], &p[1], &p[2]).max(max_cosine(&p[1], &p[0], &p[3]));
    let after = max_cosine(&p[0], &p[3], &p[2]).max(max_cosine(&p[3], &p[1], &p[2]));
    after < before - MIN_COSINE_GAIN
}

/// Cosine of the smallest interior angle of triangle (a, b, c); 1 for a triangle with a zero-length
/// edge. The smallest angle is opposite the shortest edge, so one law-of-cosines evaluation (one
/// square root) gives it.
pub(super) fn max_cosine(a: &Point, b: &Point, c: &Point) -> f64 {
    let (ab, bc, ca) = ((b - a).norm_squared(), (c - b).norm_squared(), (a - c).norm_squared());
    // `short` is the shortest edge's squared length, `s1`, `s2` the other two.
    let (short, s1, s2) = if ab <= bc && ab <= ca {
        (ab, bc, ca)
    } else if bc <= ca {
        (bc, ca, ab)
    } else {
        (ca, ab, bc)
    };
    if short == 0.0 {
        return 1.0;
    }
    ((s1 + s2 - short) / (2.0 * (s1 * s2).sqrt())).clamp(-1.0, 1.0)
}
