//! The result of flattening: M2 with its uv coordinates Mp, boundary loops, corners and a point
//! locator, and the maps between the two.

use super::frames::{face_uv, twice_signed_area};
use super::injectivity::{boundary_overlaps, flipped_faces};
use super::locator::{Location, UvLocator};
use crate::error::{Error, Result};
use crate::mesh::{BoundaryCurves, ClosestPoint, Point, Topology, TriMesh, TriangleBvh, DEFAULT_FEATURE_ANGLE_DEG};

/// A fold-free flattening of a surface mesh M2: uv per vertex (Mp, model units, true lengths,
/// aligned to the plan) and a point locator. Immutable; cheap to share between threads.
#[derive(Debug, Clone)]
pub struct Flattening {
    mesh: TriMesh,
    uv: Vec<[f64; 2]>,
    boundary_loops: Vec<Vec<u32>>,
    outer_loop: usize,
    corners: Vec<u32>,
    locator: UvLocator,
}

impl Flattening {
    /// Pairs a valid disk-like mesh with uv coordinates, checking that the uv map is injective.
    /// Use it to reload a flattening (e.g. `shellgrid map-back FLAT.obj SURFACE.obj`).
    ///
    /// # Errors
    /// Mesh validation errors; [`Error::InvalidArgument`] for a uv count that differs from the vertex
    /// count or a non-finite uv; [`Error::FlattenFolded`] when a face flips or the boundary overlaps.
    pub fn from_uv(mesh: TriMesh, uv: Vec<[f64; 2]>) -> Result<Self> {
        mesh.validate()?;
        if uv.len() != mesh.n_vertices() {
            return Err(Error::invalid(
                "uv",
                format!("{} uv points for {} vertices: pass one per vertex, in order", uv.len(), mesh.n_vertices()),
            ));
        }
        if let Some(i) = uv.iter().position(|p| !(p[0].is_finite() && p[1].is_finite())) {
            return Err(Error::NonFinite { name: "uv".into(), index: i });
        }
        let topo = mesh.topology()?;
        let flipped = flipped_faces(&uv, &mesh.triangles);
        let overlaps = boundary_overlaps(&uv, &topo.boundary_loops);
        if !flipped.is_empty() || overlaps > 0 {
            return Err(Error::FlattenFolded {
                flipped: flipped.len(),
                overlaps,
                first_face: flipped.first().copied(),
            });
        }
        Ok(Self::assemble(mesh, uv, &topo))
    }

    /// Builds the flattening from an injective uv map (not re-checked).
    pub(crate) fn assemble(mesh: TriMesh, uv: Vec<[f64; 2]>, topo: &Topology) -> Self {
        let boundary_loops = topo.boundary_loops.clone();
        let outer_loop = outer_loop_3d(&mesh, &boundary_loops);
        let corners = BoundaryCurves::new(&mesh, topo, DEFAULT_FEATURE_ANGLE_DEG).corners;
        let segments: Vec<([u32; 2], u32)> = boundary_loops
            .iter()
            .flat_map(|l| (0..l.len()).map(move |i| [l[i], l[(i + 1) % l.len()]]))
            .map(|[a, b]| {
                let e = topo.find_edge(a, b).expect("boundary loop edges are mesh edges");
                ([a, b], topo.edge_faces[e][0])
            })
            .collect();
        let locator = UvLocator::new(&uv, &mesh.triangles, &segments);
        Flattening { mesh, uv, boundary_loops, outer_loop, corners, locator }
    }

    /// M2, the 3D mesh that was flattened.
    pub fn mesh(&self) -> &TriMesh {
        &self.mesh
    }

    /// Mp: uv per M2 vertex, model units.
    pub fn uv(&self) -> &[[f64; 2]] {
        &self.uv
    }

    /// Boundary loops as M2 vertex indices (outer counter-clockwise in uv, holes clockwise), in
    /// [`Topology::boundary_loops`] order.
    pub fn boundary_loops(&self) -> &[Vec<u32>] {
        &self.boundary_loops
    }

    /// Index into [`Flattening::boundary_loops`] of the outer loop.
    pub fn outer_loop(&self) -> usize {
        self.outer_loop
    }

    /// Corner vertices of the boundary loops (turning angle above 30 degrees in 3D), sorted.
    pub fn corners(&self) -> &[u32] {
        &self.corners
    }

    /// True when M2 vertex `v` is a boundary corner.
    pub fn is_corner(&self, v: u32) -> bool {
        self.corners.binary_search(&v).is_ok()
    }

    /// The flat mesh Mp as a [`TriMesh`]: uv with z = 0, the same faces as M2.
    pub fn flat_mesh(&self) -> TriMesh {
        TriMesh::new(self.uv.iter().map(|p| Point::new(p[0], p[1], 0.0)).collect(), self.mesh.triangles.clone())
    }

    /// The face of Mp containing `uv` and the barycentric coordinates there; `None` outside Mp (or
    /// for a non-finite point). Points exactly on an edge, a vertex or the boundary are found.
    pub fn locate(&self, uv: [f64; 2]) -> Option<Location> {
        self.locator.locate(uv, &self.uv, &self.mesh.triangles)
    }

    /// Like [`Flattening::locate`], but a point outside Mp (a hair outside the boundary, or inside a
    /// hole) goes to the nearest point of Mp's boundary. Returns the location and the distance from
    /// `uv` to it (0 inside). For a non-finite `uv` the distance is infinite and the location is
    /// corner 0 of face 0: check the distance.
    pub fn locate_clamped(&self, uv: [f64; 2]) -> (Location, f64) {
        if let Some(loc) = self.locate(uv) {
            return (loc, 0.0);
        }
        if uv[0].is_finite() && uv[1].is_finite() {
            if let Some(hit) = self.locator.nearest_on_boundary(uv) {
                return hit;
            }
        }
        (Location { face: 0, bary: [1.0, 0.0, 0.0] }, f64::INFINITY)
    }

    /// The point of M2 at a location (barycentric interpolation of the face's 3D corners).
    ///
    /// # Panics
    /// When `loc.face` is not a face of M2 (locations from [`Flattening::locate`] always are).
    pub fn surface_point(&self, loc: &Location) -> Point {
        let [a, b, c] = self.mesh.corners(loc.face as usize);
        Point::from(a.coords * loc.bary[0] + b.coords * loc.bary[1] + c.coords * loc.bary[2])
    }

    /// The uv of a point of M2 given by face and barycentric coordinates (the inverse map).
    ///
    /// # Panics
    /// When `loc.face` is not a face of M2.
    pub fn uv_of_surface_point(&self, loc: &Location) -> [f64; 2] {
        let p = face_uv(&self.uv, self.mesh.triangles[loc.face as usize]);
        let b = loc.bary;
        [b[0] * p[0][0] + b[1] * p[1][0] + b[2] * p[2][0], b[0] * p[0][1] + b[1] * p[1][1] + b[2] * p[2][1]]
    }

    /// Maps a point of Mp to M2 (3D, model units); `None` outside Mp.
    pub fn map_to_surface(&self, uv: [f64; 2]) -> Option<Point> {
        self.locate(uv).map(|loc| self.surface_point(&loc))
    }

    /// Maps a point of Mp to M2, then projects it onto the original surface M1 (closest point on
    /// `m1`, a [`TriangleBvh`] of M1); `None` outside Mp.
    pub fn map_to_original(&self, uv: [f64; 2], m1: &TriangleBvh) -> Option<ClosestPoint> {
        self.map_to_surface(uv).and_then(|p| m1.closest_point(&p))
    }

    /// Signed uv area of face `f` (positive for every face of a valid flattening).
    ///
    /// # Panics
    /// When `f` is not a face of M2.
    pub fn uv_face_area(&self, f: usize) -> f64 {
        0.5 * twice_signed_area(face_uv(&self.uv, self.mesh.triangles[f]))
    }
}

/// The loop with the largest 3D vector area (the outline; holes are smaller).
pub(crate) fn outer_loop_3d(mesh: &TriMesh, loops: &[Vec<u32>]) -> usize {
    let vector_area = |l: &Vec<u32>| {
        let n = l.len();
        (0..n)
            .map(|i| mesh.positions[l[i] as usize].coords.cross(&mesh.positions[l[(i + 1) % n] as usize].coords))
            .sum::<nalgebra::Vector3<f64>>()
            .norm()
    };
    (0..loops.len()).max_by(|&a, &b| vector_area(&loops[a]).total_cmp(&vector_area(&loops[b]))).unwrap_or(0)
}
