//! Distortion figures of a flattening and the report returned by [`super::flatten`].

use super::frames::{face_uv, jacobian, signed_singular_values, Element};
use serde::Serialize;

/// Which algorithm produced the uv coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FlattenMethod {
    /// Vertical projection onto XY ([`super::FlattenMode::Plan`]).
    PlanProjection,
    /// Plain ARAP local/global iterations, verified injective afterwards.
    Arap,
    /// The injective fallback: Tutte embedding + ARAP with steps bounded by the first flip time and
    /// by boundary overlap.
    BoundedArap,
}

/// Where the iterations started.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FlattenStart {
    /// The plan projection (x, y), used when it is already injective (a height field).
    PlanProjection,
    /// Tutte's embedding with the outer loop on a circle.
    Tutte,
}

/// Outcome of [`super::flatten`]: injectivity, distortion, iterations and timing.
///
/// Ratios are 2D / 3D. "rms error" of edge lengths is `sqrt(mean((l2/l3 - 1)^2))` over unique edges
/// (dimensionless, 0.01 = 1 %). Area and angle figures are per face; means are area-weighted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlattenReport {
    /// Faces whose uv triangle is not counter-clockwise (0 on success).
    pub flipped_triangles: usize,
    /// Intersecting pairs of non-adjacent boundary segments, plus hole loops that do not run
    /// clockwise in uv (0 on success).
    pub boundary_overlaps: usize,
    /// Smallest edge-length ratio.
    pub edge_ratio_min: f64,
    /// Largest edge-length ratio.
    pub edge_ratio_max: f64,
    /// Root-mean-square relative edge-length error.
    pub edge_length_rms_error: f64,
    /// Largest `|A2/A3 - 1|` over faces.
    pub area_distortion_max: f64,
    /// Area-weighted mean of `|A2/A3 - 1|`.
    pub area_distortion_mean: f64,
    /// Largest `sigma1 / sigma2` (1 = conformal) over faces.
    pub angle_distortion_max: f64,
    /// Area-weighted mean of `sigma1 / sigma2`.
    pub angle_distortion_mean: f64,
    /// Normalised ARAP energy `sum A ||J - R||^2 / sum A` of the result.
    pub arap_energy: f64,
    /// Iterations of the method that produced the result (0 for the plan projection).
    pub iterations: usize,
    /// The method that produced the result.
    pub method: FlattenMethod,
    /// The starting point of the iterations.
    pub start: FlattenStart,
    /// True when plain ARAP folded and the injective fallback ran.
    pub fallback_used: bool,
    /// Rotation applied to align the result with the plan, degrees counter-clockwise.
    pub alignment_rotation_deg: f64,
    /// Wall-clock time of `flatten`, seconds.
    pub seconds: f64,
    /// Non-fatal findings (e.g. distortion above the warning level), each with its figure.
    pub warnings: Vec<String>,
}

/// Distortion figures of `uv` against the 3D mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Distortion {
    pub edge_ratio_min: f64,
    pub edge_ratio_max: f64,
    pub edge_length_rms_error: f64,
    pub area_distortion_max: f64,
    pub area_distortion_mean: f64,
    pub angle_distortion_max: f64,
    pub angle_distortion_mean: f64,
}

/// Measures `uv` on a mesh with unique `edges` and 3D edge lengths `lengths`.
pub(crate) fn distortion(
    uv: &[[f64; 2]],
    edges: &[[u32; 2]],
    lengths: &[f64],
    triangles: &[[u32; 3]],
    elements: &[Element],
) -> Distortion {
    let (mut rmin, mut rmax, mut sq) = (f64::INFINITY, 0.0f64, 0.0);
    for (e, &l3) in edges.iter().zip(lengths) {
        let (a, b) = (uv[e[0] as usize], uv[e[1] as usize]);
        let r = (b[0] - a[0]).hypot(b[1] - a[1]) / l3;
        rmin = rmin.min(r);
        rmax = rmax.max(r);
        sq += (r - 1.0).powi(2);
    }
    let (mut amax, mut asum, mut gmax, mut gsum, mut total) = (0.0f64, 0.0, 0.0f64, 0.0, 0.0);
    for (t, el) in triangles.iter().zip(elements) {
        let (s1, s2) = signed_singular_values(jacobian(el, face_uv(uv, *t)));
        let area_error = (s1 * s2 - 1.0).abs();
        let angle = if s2 > 0.0 { s1 / s2 } else { f64::INFINITY };
        amax = amax.max(area_error);
        gmax = gmax.max(angle);
        asum += el.area * area_error;
        gsum += el.area * angle;
        total += el.area;
    }
    Distortion {
        edge_ratio_min: rmin,
        edge_ratio_max: rmax,
        edge_length_rms_error: (sq / edges.len().max(1) as f64).sqrt(),
        area_distortion_max: amax,
        area_distortion_mean: asum / total,
        angle_distortion_max: gmax,
        angle_distortion_mean: gsum / total,
    }
}
