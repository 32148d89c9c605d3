//! Edge-length, angle and valence statistics of a triangle mesh, shared by every stage that reports
//! mesh quality (remesh, lattice, smooth, metrics) so the figures are computed one way everywhere.

use crate::mesh::TriMesh;
use serde::Serialize;

/// Quality figures of a triangle mesh. Lengths in model units, angles in degrees.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshQuality {
    /// Number of unique edges.
    pub edges: usize,
    /// Mean edge length.
    pub edge_length_mean: f64,
    /// Coefficient of variation of the edge lengths: population standard deviation / mean.
    pub edge_length_cov: f64,
    /// Shortest edge.
    pub edge_length_min: f64,
    /// Longest edge.
    pub edge_length_max: f64,
    /// Smallest interior angle over all triangles.
    pub angle_min_deg: f64,
    /// Mean over triangles of each triangle's smallest angle (60 for an all-equilateral mesh;
    /// the mean of all angles is always 60, so it would say nothing).
    pub min_angle_mean_deg: f64,
    /// Largest interior angle over all triangles.
    pub angle_max_deg: f64,
    /// `valence_interior[k]` = number of interior vertices with k edges.
    pub valence_interior: Vec<usize>,
    /// `valence_boundary[k]` = number of boundary vertices with k edges.
    pub valence_boundary: Vec<usize>,
}

/// Computes [`MeshQuality`] of `mesh` in one pass over edges and faces (sequential, deterministic).
/// An empty mesh gives zeros.
pub fn mesh_quality(mesh: &TriMesh) -> MeshQuality {
    // Directed edges sorted: an undirected edge is a boundary edge when only one direction exists.
    let mut directed: Vec<(u32, u32)> = Vec::with_capacity(3 * mesh.n_faces());
    for t in &mesh.triangles {
        for i in 0..3 {
            directed.push((t[i], t[(i + 1) % 3]));
        }
    }
    let mut undirected: Vec<(u32, u32, bool)> = directed.iter().map(|&(a, b)| (a.min(b), a.max(b), true)).collect();
    undirected.sort_unstable();
    // Collapse pairs: an edge seen twice is interior.
    let mut edges: Vec<(u32, u32, bool)> = Vec::with_capacity(undirected.len() / 2 + 1);
    for e in undirected {
        match edges.last_mut() {
            Some(last) if last.0 == e.0 && last.1 == e.1 => last.2 = false,
            _ => edges.push(e),
        }
    }
    let n = mesh.n_vertices();
    let mut valence = vec![0usize; n];
    let mut boundary = vec![false; n];
    let (mut sum, mut sum2, mut min, mut max) = (0.0, 0.0, f64::INFINITY, 0.0f64);
    for &(a, b, is_boundary) in &edges {
        let l = (mesh.positions[a as usize] - mesh.positions[b as usize]).norm();
        sum += l;
        sum2 += l * l;
        min = min.min(l);
        max = max.max(l);
        valence[a as usize] += 1;
        valence[b as usize] += 1;
        if is_boundary {
            boundary[a as usize] = true;
            boundary[b as usize] = true;
        }
    }
    let ne = edges.len();
    let mean = if ne > 0 { sum / ne as f64 } else { 0.0 };
    let var = if ne > 0 { (sum2 / ne as f64 - mean * mean).max(0.0) } else { 0.0 };
    let (mut amin, mut amax, mut min_sum) = (f64::INFINITY, 0.0f64, 0.0);
    for f in 0..mesh.n_faces() {
        let [a, b, c] = mesh.corners(f);
        let angles = [(b - a).angle(&(c - a)), (a - b).angle(&(c - b)), (a - c).angle(&(b - c))];
        let lo = angles.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = angles.iter().copied().fold(0.0, f64::max);
        amin = amin.min(lo);
        amax = amax.max(hi);
        min_sum += lo;
    }
    let mut valence_interior = Vec::new();
    let mut valence_boundary = Vec::new();
    for v in 0..n {
        let hist = if boundary[v] { &mut valence_boundary } else { &mut valence_interior };
        if hist.len() <= valence[v] {
            hist.resize(valence[v] + 1, 0);
        }
        hist[valence[v]] += 1;
    }
    let nf = mesh.n_faces();
    MeshQuality {
        edges: ne,
        edge_length_mean: mean,
        edge_length_cov: if mean > 0.0 { var.sqrt() / mean } else { 0.0 },
        edge_length_min: if ne > 0 { min } else { 0.0 },
        edge_length_max: max,
        angle_min_deg: if nf > 0 { amin.to_degrees() } else { 0.0 },
        min_angle_mean_deg: if nf > 0 { (min_sum / nf as f64).to_degrees() } else { 0.0 },
        angle_max_deg: amax.to_degrees(),
        valence_interior,
        valence_boundary,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_right_triangle_square() {
        // Two right isosceles triangles: edges 1, 1, 1, 1, sqrt 2.
        let m = TriMesh::from_flat(&[0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.], &[0, 1, 2, 0, 2, 3]).unwrap();
        let q = mesh_quality(&m);
        assert_eq!(q.edges, 5);
        let mean = (4.0 + 2f64.sqrt()) / 5.0;
        assert!((q.edge_length_mean - mean).abs() < 1e-15);
        let var = (4.0 * (1.0 - mean).powi(2) + (2f64.sqrt() - mean).powi(2)) / 5.0;
        assert!((q.edge_length_cov - var.sqrt() / mean).abs() < 1e-12);
        assert!((q.angle_min_deg - 45.0).abs() < 1e-12 && (q.angle_max_deg - 90.0).abs() < 1e-12);
        assert!((q.min_angle_mean_deg - 45.0).abs() < 1e-12);
        assert_eq!(q.valence_interior, Vec::<usize>::new());
        assert_eq!(q.valence_boundary, vec![0, 0, 2, 2]);
    }

    #[test]
    fn empty_mesh_gives_zeros() {
        let q = mesh_quality(&TriMesh::default());
        assert_eq!((q.edges, q.edge_length_mean, q.angle_min_deg), (0, 0.0, 0.0));
    }
}
