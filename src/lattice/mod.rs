//! The lattice stage (paper section 2.1, steps 3-4): base lattice B1 over the flat domain Mp,
//! clipped to B2, boundary snapped to B3.
//!
//! Input is any [`PlanarDomain`] (from a flattening, or the plan projection of a height-field
//! roof); output is a [`PlanarGrid`]: nodes in the plane, lattice triangles, boundary loops with
//! corner flags and the domain loop each lies on. Interior nodes keep their lattice positions and
//! their six lattice neighbours, so every interior node is regular by construction; the rules for
//! each step are documented in [`base`], [`clip`] and [`snap`].

pub mod base;
pub mod clip;
pub mod domain;
pub mod snap;

pub use base::{LatticeFrame, LatticeParams};
pub use clip::ClipCounts;
pub use domain::{LoopPoint, PlanarDomain, Uv};
pub use snap::{min_angle_deg, GridLoop, PlanarGrid, SnapCounts};

use crate::error::{Error, Result};

/// What the lattice stage did (non-fatal outcomes).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LatticeReport {
    /// The placed lattice (reduced angle and offset, counts used and needed).
    pub frame: LatticeFrame,
    /// Triangles of B1 (`2 nx ny`).
    pub b1_triangles: usize,
    /// Clipping counts (B2).
    pub clip: ClipCounts,
    /// Snapping counts (B3).
    pub snap: SnapCounts,
    /// Nodes of B3.
    pub nodes: usize,
    /// Triangles of B3.
    pub triangles: usize,
}

impl PlanarGrid {
    /// Per node: 0 interior, 1 boundary, 2 corner.
    pub fn node_flags(&self) -> Vec<u8> {
        let mut flags = vec![0u8; self.uv.len()];
        for l in &self.loops {
            for (i, &v) in l.nodes.iter().enumerate() {
                flags[v as usize] = if l.corners[i] { 2 } else { 1 };
            }
        }
        flags
    }
}

/// Builds B1, clips it to B2 and snaps it to B3 over `domain`.
///
/// # Errors
/// Those of [`LatticeFrame::new`] (bad length, anchor off the surface, counts too small, too many
/// triangles), [`Error::NoFaceSurvives`] when no lattice triangle lies on the domain, and
/// [`Error::GridTopology`] when the clipped lattice cannot follow the outline (a part of the
/// surface narrower than about one member).
pub fn build(domain: &PlanarDomain, params: &LatticeParams) -> Result<(PlanarGrid, LatticeReport)> {
    let frame = LatticeFrame::new(params, domain)?;
    let mut set = clip::centroid_rule(&frame, domain);
    let mut clip_counts = ClipCounts { centroid_inside: set.kept.iter().filter(|k| **k).count(), ..Default::default() };
    let mut snap_counts = SnapCounts::default();
    let no_face = || {
        let (umin, umax, vmin, vmax) = frame.domain_extent(domain);
        Error::NoFaceSurvives { length: frame.length, width: umax - umin, height: vmax - vmin }
    };
    for round in 0..=snap::MAX_REPAIR_ROUNDS {
        clip::clean_up(&mut set, &mut clip_counts);
        if !set.kept.iter().any(|k| *k) {
            return Err(no_face());
        }
        let mut counts =
            SnapCounts { repair_dropped: snap_counts.repair_dropped, repair_rounds: round, ..Default::default() };
        let (grid, bad) = snap::snap(&set, domain, |a, b| frame.node(a, b), frame.length, &mut counts)?;
        snap_counts = counts;
        if bad.is_empty() || round == snap::MAX_REPAIR_ROUNDS {
            let report = LatticeReport {
                frame,
                b1_triangles: frame.b1_triangles(),
                clip: clip_counts,
                snap: snap_counts,
                nodes: grid.uv.len(),
                triangles: grid.triangles.len(),
            };
            return Ok((grid, report));
        }
        for t in bad {
            set.kept[t] = false;
            snap_counts.repair_dropped += 1;
        }
    }
    unreachable!("the repair loop returns in its last round")
}
