//! Projection onto the user's surface M1: interior nodes onto its triangles (local walk from the
//! node's last face, BVH fallback), boundary nodes onto its boundary curves, corners onto its corner
//! vertices.

use crate::error::Result;
use crate::mesh::{
    closest_point_on_triangle, BoundaryCurves, Point, Topology, TriMesh, TriangleBvh, Vector, DEFAULT_FEATURE_ANGLE_DEG,
};

/// Most faces a local walk visits before falling back to the BVH.
const MAX_WALK_STEPS: usize = 12;

/// Closest points on a triangle mesh by local walks over face rings from a hint face, with a BVH
/// fallback (and for queries without a hint).
#[derive(Debug, Clone)]
pub struct FaceWalker {
    bvh: TriangleBvh,
    /// `across[f][i]`: the face across the edge from corner `i` to corner `i + 1` of face `f`.
    across: Vec<[u32; 3]>,
    /// Faces sharing a vertex with each face (including itself), CSR.
    ring_offsets: Vec<u32>,
    ring: Vec<u32>,
}

/// Everything needed to keep nodes on M1.
#[derive(Debug, Clone)]
pub struct SurfaceProjector {
    walker: FaceWalker,
    /// Unit face normals of M1.
    normals: Vec<Vector>,
    /// Boundary curves of M1 (loops, corners).
    pub curves: BoundaryCurves,
}

/// A point on a mesh with the face that holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The point.
    pub point: Point,
    /// The face.
    pub face: u32,
    /// Barycentric coordinates of the point in the face.
    pub bary: [f64; 3],
    /// Squared distance from the query point.
    pub distance_squared: f64,
}

impl FaceWalker {
    /// Builds the walker of `mesh` from its topology.
    pub fn new(mesh: &TriMesh, topo: &Topology) -> Self {
        let mut ring_offsets = vec![0u32];
        let mut ring = Vec::new();
        let mut buf = Vec::new();
        for t in &mesh.triangles {
            buf.clear();
            for &v in t {
                buf.extend_from_slice(topo.vertex_faces(v));
            }
            buf.sort_unstable();
            buf.dedup();
            ring.extend_from_slice(&buf);
            ring_offsets.push(ring.len() as u32);
        }
        let across = topo
            .face_edges
            .iter()
            .enumerate()
            .map(|(f, edges)| {
                edges.map(|e| {
                    let [a, b] = topo.edge_faces[e as usize];
                    if a as usize == f {
                        b
                    } else {
                        a
                    }
                })
            })
            .collect();
        FaceWalker { bvh: TriangleBvh::new(mesh), across, ring_offsets, ring }
    }

    /// The mesh.
    pub fn mesh(&self) -> &TriMesh {
        self.bvh.mesh()
    }

    /// Closest point of the mesh to `p` (global search).
    pub fn project(&self, p: &Point) -> SurfacePoint {
        let h = self.bvh.closest_point(p).expect("the mesh has faces");
        SurfacePoint { point: h.point, face: h.face, bary: h.bary, distance_squared: h.distance_squared }
    }

    /// Closest point of the mesh to `p`, found from face `hint`: first a barycentric walk (step
    /// across the edge facing the most negative barycentric coordinate of `p` projected onto the
    /// face's plane, until all are non-negative), then ring searches while they improve; a global
    /// search when the result is neither strictly inside a face nor on the mesh (`p` off the mesh
    /// near holes, edges and boundaries, where a walk can stop at a local minimum).
    pub fn project_near(&self, p: &Point, hint: u32) -> SurfacePoint {
        let mesh = self.bvh.mesh();
        let closest = |f: u32| {
            let [a, b, c] = mesh.corners(f as usize);
            let (q, bary) = closest_point_on_triangle(p, &a, &b, &c);
            SurfacePoint { point: q, face: f, bary, distance_squared: (q - p).norm_squared() }
        };
        let mut face = hint;
        for _ in 0..MAX_WALK_STEPS * 8 {
            let [a, b, c] = mesh.corners(face as usize);
            let n = (b - a).cross(&(c - a));
            let nn = n.norm_squared();
            if nn == 0.0 {
                break;
            }
            let w = [(c - b).cross(&(p - b)).dot(&n), (a - c).cross(&(p - c)).dot(&n), (b - a).cross(&(p - a)).dot(&n)];
            let k = (0..3).min_by(|&x, &y| w[x].total_cmp(&w[y])).unwrap_or(0);
            if w[k] >= -1e-12 * nn {
                break;
            }
            let next = self.across[face as usize][(k + 1) % 3];
            if next == crate::mesh::NO_FACE {
                break;
            }
            face = next;
        }
        let on_mesh = |s: &SurfacePoint| {
            let [a, b, c] = mesh.corners(s.face as usize);
            let scale = (b - a).norm_squared().max((c - b).norm_squared()).max((a - c).norm_squared());
            s.bary.iter().all(|&w| w > 1e-9) || s.distance_squared <= 1e-24 * scale
        };
        let mut best = closest(face);
        if on_mesh(&best) {
            return best;
        }
        for _ in 0..MAX_WALK_STEPS {
            let face = best.face;
            let ring =
                &self.ring[self.ring_offsets[face as usize] as usize..self.ring_offsets[face as usize + 1] as usize];
            for &g in ring {
                let c = closest(g);
                if c.distance_squared < best.distance_squared {
                    best = c;
                }
            }
            if best.face == face {
                break;
            }
        }
        // A walk that ends on a face edge may have stopped at a hole or a fold: confirm globally.
        if on_mesh(&best) {
            best
        } else {
            self.project(p)
        }
    }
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
        Ok(SurfaceProjector { walker: FaceWalker::new(m1, &topo), normals: m1.face_normals(), curves })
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
        self.walker.mesh()
    }

    /// Unit normal of face `f` of M1.
    pub fn normal(&self, f: u32) -> Vector {
        self.normals[f as usize]
    }

    /// Closest point of M1 to `p` (global search).
    pub fn project(&self, p: &Point) -> SurfacePoint {
        self.walker.project(p)
    }

    /// Closest point of M1 to `p` by a local walk from face `hint` (see [`FaceWalker::project_near`]).
    pub fn project_near(&self, p: &Point, hint: u32) -> SurfacePoint {
        self.walker.project_near(p, hint)
    }

    /// Closest point of boundary loop `loop_index` of M1 to `p`, with the face of M1 there (found
    /// by a walk from `hint`).
    pub fn project_onto_boundary(&self, p: &Point, loop_index: usize, hint: u32) -> SurfacePoint {
        let q = self.curves.project_onto_loop(p, loop_index).map(|h| h.hit.point).unwrap_or(*p);
        let s = self.project_near(&q, hint);
        SurfacePoint { point: q, distance_squared: (q - p).norm_squared(), ..s }
    }

    /// The corner vertex of M1 on loop `loop_index` nearest to `p`, if the loop has corners.
    pub fn nearest_corner(&self, p: &Point, loop_index: usize) -> Option<Point> {
        let mesh = self.mesh();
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
