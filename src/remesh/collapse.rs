//! Step 2 of a remeshing iteration: collapse every edge shorter than 4/5 L (Botsch & Kobbelt 2004),
//! unless the collapse would create an edge longer than 4/3 L, fold a face, break the link condition,
//! remove a locked vertex (corner, fixed vertex) or pull a boundary vertex off the boundary.

use super::Remesher;

/// Safety cap on collapse sweeps.
const MAX_SWEEPS: usize = 10;

/// A changed face must keep its normal within this cosine of its old normal (60 degrees): stricter
/// than "not flipped", so collapses do not create near-degenerate faces that relaxation must undo.
const MIN_NORMAL_COSINE: f64 = 0.5;

impl Remesher {
    /// Collapses short edges; returns the number of collapses.
    pub(super) fn collapse_short_edges(&mut self) -> usize {
        let mut total = 0;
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
                    (false, false) => continue,
                };
                self.mesh.collapse(h);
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
        let m = &self.mesh;
        let p0 = m.pos[v as usize];
        let p1 = m.pos[into as usize];
        for a in m.outgoing(v) {
            let w = m.to(a);
            if w == into {
                continue;
            }
            let pw = m.pos[w as usize];
            if (pw - p1).norm() > self.high {
                return false;
            }
            if m.is_boundary_halfedge(a) {
                continue;
            }
            let x = m.to(m.next(a));
            if x == into {
                continue;
            }
            let px = m.pos[x as usize];
            let old = (pw - p0).cross(&(px - p0));
            let new = (pw - p1).cross(&(px - p1));
            if new.dot(&old) <= MIN_NORMAL_COSINE * new.norm() * old.norm() {
                return false;
            }
        }
        true
    }
}
