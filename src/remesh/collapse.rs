//! Step 2 of a remeshing iteration: collapse every edge shorter than 4/5 L (Botsch & Kobbelt 2004),
//! unless the collapse would create an edge longer than 4/3 L, fold a face, break the link condition,
//! remove a locked vertex (corner, fixed vertex) or pull a boundary vertex off the boundary.
//!
//! Also the valence-driven collapses that follow the flips ([`Remesher::collapse_for_valence`]):
//! flips cannot remove a pair of adjacent valence-5 vertices facing two valence-7 vertices (or a
//! 5-6 pair facing 7-7), a collapse can: it merges the pair into one vertex of valence
//! `a + b - 4` and takes one edge from each opposite vertex.

use super::Remesher;
use crate::mesh::Point;

/// Safety cap on collapse sweeps.
const MAX_SWEEPS: usize = 10;

/// A changed face must keep its normal within this cosine of its old normal (60 degrees): stricter
/// than "not flipped", so collapses do not create near-degenerate faces that relaxation must undo.
const MIN_NORMAL_COSINE: f64 = 0.5;

/// A valence-driven collapse must lower the valence energy (sum of squared deviations from 6 inside,
/// 4 on the boundary, over the four vertices involved) by at least this much.
const VALENCE_COLLAPSE_GAIN: i64 = 2;

impl Remesher {
    /// Collapses short edges; returns the number of collapses.
    ///
    /// Whether an edge may collapse depends only on the one-rings of its two vertices, so a
    /// candidate refused once is tested again only after a collapse changed one of those rings
    /// (`changed[v]`: the collapse count when `v`'s ring last changed; `refused[e]`: the count when
    /// edge `e` was last refused). Same result as testing every candidate in every sweep, without
    /// re-testing the thousands of short edges that stay refused (measured: 8-25k per sweep at 50k
    /// faces).
    pub(super) fn collapse_short_edges(&mut self) -> usize {
        let mut total = 0;
        let mut clock = 1u32;
        let mut changed = vec![0u32; self.mesh.n_vertex_slots()];
        let mut refused = vec![0u32; self.mesh.n_edge_slots()];
        for _ in 0..MAX_SWEEPS {
            let mut collapses = 0;
            let candidates: Vec<(f64, u32)> = (0..self.mesh.n_edge_slots() as u32)
                .filter(|&e| !self.mesh.edge_deleted(e))
                .map(|e| (self.mesh.edge_length(e), e))
                .filter(|&(l, _)| l < self.low)
                .collect();
            for (_, e) in candidates {
                if self.mesh.edge_deleted(e) || self.mesh.edge_length(e) >= self.low {
                    continue;
                }
                let h01 = 2 * e;
                let h10 = h01 + 1;
                let (v0, v1) = (self.mesh.from(h01), self.mesh.to(h01));
                let r = refused[e as usize];
                if r != 0 && changed[v0 as usize] <= r && changed[v1 as usize] <= r {
                    continue;
                }
                let ok01 = self.may_remove(v0, v1, h01);
                let ok10 = self.may_remove(v1, v0, h10);
                let h = match (ok01, ok10) {
                    (true, true) => {
                        // pmp-library: remove the vertex of lower valence.
                        if self.mesh.valence(v0) < self.mesh.valence(v1) {
                            h01
                        } else {
                            h10
                        }
                    }
                    (true, false) => h01,
                    (false, true) => h10,
                    (false, false) => {
                        refused[e as usize] = clock;
                        continue;
                    }
                };
                let kept = self.mesh.to(h);
                self.mesh.collapse(h);
                clock += 1;
                changed[kept as usize] = clock;
                for o in self.mesh.outgoing(kept) {
                    changed[self.mesh.to(o) as usize] = clock;
                }
                collapses += 1;
            }
            total += collapses;
            if collapses == 0 {
                break;
            }
        }
        total
    }

    /// True when vertex `v` may be collapsed into its neighbour `into` along half-edge `h` (v -> into).
    pub(super) fn may_remove(&self, v: u32, into: u32, h: u32) -> bool {
        if self.locked[v as usize] {
            return false;
        }
        let vb = self.mesh.is_boundary_vertex(v);
        if vb && !self.mesh.is_boundary_vertex(into) {
            return false;
        }
        if vb && !self.mesh.is_boundary_edge(h >> 1) {
            return false;
        }
        self.mesh.is_collapse_ok(h) && self.collapse_geometry_ok(v, into)
    }

    /// Moving `v` onto `into` creates no edge longer than the high threshold and folds no face.
    fn collapse_geometry_ok(&self, v: u32, into: u32) -> bool {
        self.fan_survives_move(v, into, &self.mesh.pos[into as usize])
    }

    /// Moving vertex `x` to `p` (merging it with its neighbour `other`) leaves no edge of its fan
    /// longer than the high threshold and no surviving face of its fan with a normal turned by more
    /// than 60 degrees (faces through `other` vanish with the collapse; boundary half-edges have no
    /// face).
    fn fan_survives_move(&self, x: u32, other: u32, p: &Point) -> bool {
        let m = &self.mesh;
        let p0 = m.pos[x as usize];
        for a in m.outgoing(x) {
            let w = m.to(a);
            if w == other {
                continue;
            }
            let pw = m.pos[w as usize];
            if (pw - p).norm() > self.high {
                return false;
            }
            if m.is_boundary_halfedge(a) {
                continue;
            }
            let y = m.to(m.next(a));
            if y == other {
                continue;
            }
            let py = m.pos[y as usize];
            let old = (pw - p0).cross(&(py - p0));
            let new = (pw - p).cross(&(py - p));
            if new.dot(&old) <= MIN_NORMAL_COSINE * new.norm() * old.norm() {
                return false;
            }
        }
        true
    }

    /// Collapses interior edges shorter than L between two interior, unlocked vertices when that
    /// lowers the valence energy by at least [`VALENCE_COLLAPSE_GAIN`]; the merged vertex goes to the
    /// edge midpoint (projected onto M1 by the next relaxation). The same geometric guards as the
    /// length-driven collapses apply (no edge longer than 4/3 L, no folded or near-degenerate face,
    /// link condition). One sweep in edge order; returns the number of collapses.
    ///
    /// Measured on the built-in roofs at L = plan diagonal / 40 (with the final length-equalising
    /// sweeps): interior valence defects 190 -> 163 on the saddle, 211 -> 177 on the courtyard.
    pub(super) fn collapse_for_valence(&mut self) -> usize {
        let max_len = self.target;
        // Valences change only by the collapses below: computed once, updated per collapse.
        let mut valence: Vec<i64> = (0..self.mesh.n_vertex_slots() as u32)
            .map(|v| if self.mesh.vertex_deleted(v) { 0 } else { self.mesh.valence(v) as i64 })
            .collect();
        let mut total = 0;
        for e in 0..self.mesh.n_edge_slots() as u32 {
            if self.mesh.edge_deleted(e) || self.mesh.is_boundary_edge(e) {
                continue;
            }
            let h = 2 * e;
            let m = &self.mesh;
            let (v0, v1) = (m.from(h), m.to(h));
            let (a, b) = (valence[v0 as usize], valence[v1 as usize]);
            // Two regular ends merge into a valence-8 vertex: never a gain.
            if a == 6 && b == 6 {
                continue;
            }
            let movable = |v: u32| !m.is_boundary_vertex(v) && !self.locked[v as usize];
            if !movable(v0) || !movable(v1) || m.edge_length(e) > max_len {
                continue;
            }
            let (vl, vr) = (m.to(m.next(h)), m.to(m.next(h + 1)));
            let dev = |v: u32, d: i64| -> i64 {
                let t = if m.is_boundary_vertex(v) { 4 } else { 6 };
                let x = valence[v as usize] + d - t;
                x * x
            };
            let before = (a - 6).pow(2) + (b - 6).pow(2) + dev(vl, 0) + dev(vr, 0);
            let after = (a + b - 4 - 6).pow(2) + dev(vl, -1) + dev(vr, -1);
            if before - after < VALENCE_COLLAPSE_GAIN || !m.is_collapse_ok(h) {
                continue;
            }
            let mid = nalgebra::center(&m.pos[v0 as usize], &m.pos[v1 as usize]);
            if !self.collapse_geometry_at(v0, v1, &mid) {
                continue;
            }
            self.mesh.collapse(h);
            self.mesh.pos[v1 as usize] = mid;
            valence[v1 as usize] = a + b - 4;
            valence[vl as usize] -= 1;
            valence[vr as usize] -= 1;
            valence[v0 as usize] = 0;
            total += 1;
        }
        total
    }

    /// Merging `v` and `into` at point `p` creates no edge longer than the high threshold and folds
    /// no face (each surviving face keeps its normal within 60 degrees).
    fn collapse_geometry_at(&self, v: u32, into: u32, p: &Point) -> bool {
        self.fan_survives_move(v, into, p) && self.fan_survives_move(into, v, p)
    }
}
