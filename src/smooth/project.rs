//! Projection onto the user's surface M1: interior nodes onto its triangles (local walk from the
//! node's last face, BVH fallback), boundary nodes onto its boundary curves, corners onto its corner
//! vertices.

use crate::error::Result;
use crate::mesh::{closest_point_on_triangle, BoundaryCurves, Point, Topology, TriMesh, TriangleBvh, Vector, DEFAULT_FEATURE_ANGLE_DEG};

/// Most faces a local walk visits before falling back to the BVH.
const MAX_WALK_STEPS: usize = 12;

/// Everything needed to keep nodes on M1.
#[derive(Debug, Clone)]
pub struct SurfaceProjector {
    bvh: TriangleBvh,
    /// Unit face normals of M1.
    normals: Vec<Vector>,
    /// Faces sharing a vertex with each face (including itself), CSR.
    ring_offsets: Vec<u32>,
    ring: Vec<u32>,
    /// Boundary curves of M1 (loops, corners).
    pub curves: BoundaryCurves,
}

/// A point on M1 with the face that holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The point.
    pub point: Point,
    /// Face of M1.
    pub face: u32,
}

impl SurfaceProjector {
    /// Builds the projector of `m1` with corners at boundary turns above `feature_angle_deg`
    /// ([`DEFAULT_FEATURE_ANGLE_DEG`] is the crate default).
    ///
    /// # Errors
    /// Topology errors of `m1` (non-manifold).
    pub fn new(m1: &TriMesh, feature_angle_deg: f64) -> Result<Self> {
        let topo: Topology = m1.topology()?;
        let curves = BoundaryCurves::new(m1, &topo, feature_angle_deg);
        let mut ring_offsets = vec![0u32];
        let mut ring = Vec::new();
        let mut buf = Vec::new();
        for t in &m1.triangles {
            buf.clear();
            for &v in t {
                buf.extend_from_slice(topo.vertex_faces(v));
            }
            buf.sort_unstable();
            buf.dedup();
            ring.extend_from_slice(&buf);
            ring_offsets.push(ring.len() as u32);
        }
        Ok(SurfaceProjector { bvh: TriangleBvh::new(m1), normals: m1.face_normals(), ring_offsets, ring, curves })
    }

    /// Builds the projector with the default corner angle.
    ///
    /// # Errors
    /// As [`SurfaceProjector::new`].
    pub fn with_default_corners(m1: &TriMesh) -> Result<Self> {
        SurfaceProjector::new(m1, DEFAULT_FEATURE_ANGLE_DEG)
    }

    /// The surface mesh M1.
    pub fn mesh(&self) -> &TriMesh {
        self.bvh.mesh()
    }

    /// Unit normal of face `f` of M1.
    pub fn normal(&self, f: u32) -> Vector {
        self.normals[f as usize]
    }

    /// Closest point of M1 to `p` (global search).
    pub fn project(&self, p: &Point) -> SurfacePoint {
        let h = self.bvh.closest_point(p).expect("M1 has faces");
        SurfacePoint { point: h.point, face: h.face }
    }

    /// Closest point of M1 to `p`, walking from face `hint` over face rings while that improves,
    /// with a global search when the walk does not settle.
    pub fn project_near(&self, p: &Point, hint: u32) -> SurfacePoint {
        let mesh = self.bvh.mesh();
        let closest = |f: u32| {
            let [a, b, c] = mesh.corners(f as usize);
            let (q, bary) = closest_point_on_triangle(p, &a, &b, &c);
            ((q - p).norm_squared(), q, bary)
        };
        let (mut best_d, mut best_q, bary) = closest(hint);
        let mut face = hint;
        if bary.iter().all(|&w| w > 1e-9) {
            return SurfacePoint { point: best_q, face };
        }
        for _ in 0..MAX_WALK_STEPS {
            let mut moved = false;
            let ring = &self.ring[self.ring_offsets[face as usize] as usize..self.ring_offsets[face as usize + 1] as usize];
            for &g in ring {
                let (d, q, _) = closest(g);
                if d < best_d {
                    best_d = d;
                    best_q = q;
                    face = g;
                    moved = true;
                }
            }
            if !moved {
                return SurfacePoint { point: best_q, face };
            }
        }
        self.project(p)
    }

    /// Closest point of boundary loop `loop_index` of M1 to `p`, and the face of M1 there.
    pub fn project_onto_boundary(&self, p: &Point, loop_index: usize) -> SurfacePoint {
        let q = self.curves.project_onto_loop(p, loop_index).map(|h| h.hit.point).unwrap_or(*p);
        let face = self.project(&q).face;
        SurfacePoint { point: q, face }
    }

    /// The corner vertex of M1 on loop `loop_index` nearest to `p`, if the loop has corners.
    pub fn nearest_corner(&self, p: &Point, loop_index: usize) -> Option<Point> {
        let mesh = self.bvh.mesh();
        self.curves.loops[loop_index]
            .iter()
            .filter(|v| self.curves.is_corner(**v))
            .map(|&v| mesh.positions[v as usize])
            .min_by(|a, b| (a - p).norm_squared().total_cmp(&(b - p).norm_squared()))
    }

    /// The boundary loop of M1 nearest to `p`.
    pub fn nearest_loop(&self, p: &Point) -> usize {
        self.curves.project(p).map(|h| h.loop_index).unwrap_or(0)
    }
}
