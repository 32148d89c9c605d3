//! The [`RemeshReport`]: what [`super::remesh`] produced and how good it is.

use super::project::Reference;
use super::quality::{mesh_quality, MeshQuality};
use super::RemeshOptions;
use crate::error::Result;
use crate::mesh::{BoundaryCurves, Point, TriMesh, DEFAULT_FEATURE_ANGLE_DEG};
use rayon::prelude::*;
use serde::Serialize;
use std::time::Instant;

/// Outcome of a remeshing run. Lengths in model units, angles in degrees, time in seconds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RemeshReport {
    /// Output vertex count.
    pub vertices: usize,
    /// Output face count.
    pub faces: usize,
    /// The target edge length L asked for.
    pub target_length: f64,
    /// Edge-length, angle and valence statistics of the output ([`super::mesh_quality`]).
    #[serde(flatten)]
    pub quality: MeshQuality,
    /// Largest distance from the output (vertices, edge midpoints, face centroids) to the input.
    pub surface_distance_max: f64,
    /// Hausdorff distance between the input's and the output's boundary polylines (both directions,
    /// vertices and quarter points of every segment sampled).
    pub boundary_deviation_max: f64,
    /// Euler characteristic of the output (equal to the input's).
    pub euler_characteristic: i64,
    /// Number of boundary loops of the output (equal to the input's).
    pub boundary_loops: usize,
    /// Output indices of the corners of the input's boundary (positions kept exactly).
    pub corners: Vec<u32>,
    /// Output indices of the requested fixed vertices, in the order given.
    pub fixed_vertices: Vec<u32>,
    /// Iterations run.
    pub iterations: u32,
    /// Wall-clock time of the whole call.
    pub seconds: f64,
}

/// Measures `output` against `input` and fills the report.
#[allow(clippy::too_many_arguments)]
pub(super) fn build(
    input: &TriMesh,
    input_curves: &BoundaryCurves,
    reference: &Reference,
    output: &TriMesh,
    hints: &[u32],
    opts: &RemeshOptions,
    corners: Vec<u32>,
    fixed_vertices: Vec<u32>,
    start: Instant,
) -> Result<RemeshReport> {
    let topo = output.topology()?;
    let output_curves = BoundaryCurves::new(output, &topo, DEFAULT_FEATURE_ANGLE_DEG);
    let quality = mesh_quality(output);
    let surface_distance_max = surface_samples(output, hints)
        .par_iter()
        .with_min_len(super::PARALLEL_CHUNK)
        .map(|(p, hint)| (reference.project_near(p, *hint).0 - p).norm())
        .reduce(|| 0.0, f64::max);
    let out_to_in = boundary_samples(output, &output_curves.loops)
        .par_iter()
        .with_min_len(super::PARALLEL_CHUNK)
        .map(|p| input_curves.project(p).map_or(0.0, |h| h.hit.distance_squared.sqrt()))
        .reduce(|| 0.0, f64::max);
    let in_to_out = boundary_samples(input, &input_curves.loops)
        .par_iter()
        .with_min_len(super::PARALLEL_CHUNK)
        .map(|p| output_curves.project(p).map_or(0.0, |h| h.hit.distance_squared.sqrt()))
        .reduce(|| 0.0, f64::max);
    Ok(RemeshReport {
        vertices: output.n_vertices(),
        faces: output.n_faces(),
        target_length: opts.target_length,
        quality,
        surface_distance_max,
        boundary_deviation_max: out_to_in.max(in_to_out),
        euler_characteristic: output.euler_characteristic(),
        boundary_loops: topo.boundary_loops.len(),
        corners,
        fixed_vertices,
        iterations: opts.iterations,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Vertices, edge midpoints and face centroids, each with an M1 face near it to start the projection
/// walk from (`hints[v]`: the face where output vertex `v` was last projected).
fn surface_samples(mesh: &TriMesh, hints: &[u32]) -> Vec<(Point, u32)> {
    let p = &mesh.positions;
    let mut s: Vec<(Point, u32)> = p.iter().copied().zip(hints.iter().copied()).collect();
    s.extend(mesh.edges().iter().map(|&[a, b]| (nalgebra::center(&p[a as usize], &p[b as usize]), hints[a as usize])));
    s.extend(mesh.triangles.iter().map(|t| {
        let [a, b, c] = t.map(|v| p[v as usize]);
        (Point::from((a.coords + b.coords + c.coords) / 3.0), hints[t[0] as usize])
    }));
    s
}

/// Loop vertices and the quarter points of every loop segment.
fn boundary_samples(mesh: &TriMesh, loops: &[Vec<u32>]) -> Vec<Point> {
    let mut s = Vec::new();
    for lp in loops {
        for i in 0..lp.len() {
            let a = mesh.positions[lp[i] as usize];
            let b = mesh.positions[lp[(i + 1) % lp.len()] as usize];
            for k in 0..4 {
                s.push(a + (b - a) * (k as f64 / 4.0));
            }
        }
    }
    s
}
