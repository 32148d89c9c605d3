//! Step 1 of a remeshing iteration: split every edge longer than 4/3 L at its midpoint
//! (Botsch & Kobbelt 2004, section 3), repeated until no edge is too long.

use super::Remesher;

/// Safety cap on split sweeps (each sweep at least halves the longest edge).
const MAX_SWEEPS: usize = 64;

impl Remesher {
    /// Splits edges longer than the high threshold; boundary edges get their new vertex on the M1
    /// boundary arc between their end points. Returns the number of splits.
    pub(super) fn split_long_edges(&mut self) -> usize {
        let mut total = 0;
        for _ in 0..MAX_SWEEPS {
            let mut splits = 0;
            let candidates: Vec<(f64, u32)> = (0..self.mesh.n_edge_slots() as u32)
                .filter(|&e| !self.mesh.edge_deleted(e))
                .map(|e| (self.mesh.edge_length(e), e))
                .filter(|&(l, _)| l > self.high)
                .collect();
            for (_, e) in candidates {
                if self.mesh.edge_deleted(e) || self.mesh.edge_length(e) <= self.high {
                    continue;
                }
                let boundary = self.mesh.is_boundary_edge(e);
                self.split_at_midpoint(2 * e, boundary);
                splits += 1;
            }
            total += splits;
            if splits == 0 {
                break;
            }
        }
        total
    }
}
