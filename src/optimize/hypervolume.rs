//! Hypervolume indicator (Zitzler & Thiele 1998): the measure of the objective-space region dominated by a
//! set of points and bounded by a reference point (all objectives minimised).
//!
//! - 1 and 2 objectives: exact sweep, O(n log n).
//! - 3 objectives: exact dimension sweep along the third objective with an incrementally maintained 2D
//!   staircase (the scheme of Beume, Fonseca, López-Ibáñez, Paquete & Vahrenhold, IEEE TEC 13(5), 2009;
//!   here with a sorted vector instead of a balanced tree: O(n^2) worst case, O(n log n) typical).
//! - 4 or more objectives: exact "hypervolume by slicing objectives" (HSO, While, Hingston, Barone &
//!   Huband, IEEE TEC 10(1), 2006): slice along the last objective and recurse down to the 3D sweep.
//!   Exact, but its cost grows as O(n^(M-2)): 30 ms for 100 points in 5D, 0.6 s in 6D, 9 s for 200 in 6D.
//! - [`hypervolume_monte_carlo`]: a seeded Monte Carlo estimate with its standard error, for many objectives.
//!   [`hypervolume_estimate`] (what the optimiser reports per generation) is exact up to 5 objectives and
//!   uses 100 000 samples beyond (standard error at most `0.5 * box / sqrt(100 000)`, i.e. 0.16% of the
//!   sampled box, and reported).
//!
//! Points that do not strictly dominate the reference point, and points with a NaN objective, contribute
//! nothing and are ignored.

use crate::error::{Error, Result};
use crate::optimize::rng::Rng;
use serde::{Deserialize, Serialize};

/// Objectives up to which [`hypervolume_estimate`] is exact.
const EXACT_MAX_OBJECTIVES: usize = 5;
/// Monte Carlo samples of [`hypervolume_estimate`] beyond [`EXACT_MAX_OBJECTIVES`].
const MONTE_CARLO_SAMPLES: usize = 100_000;

/// A hypervolume value with its standard error (0 when exact).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HvEstimate {
    /// The hypervolume (exact or estimated).
    pub value: f64,
    /// One standard error of a Monte Carlo estimate; 0 for an exact value.
    pub std_error: f64,
}

/// Exact hypervolume of `points` (each of length `reference.len()`) with respect to `reference`.
///
/// Errors: [`Error::InvalidArgument`] for an empty reference or a point of the wrong length,
/// [`Error::NonFinite`] for a non-finite reference coordinate.
pub fn hypervolume<P: AsRef<[f64]>>(points: &[P], reference: &[f64]) -> Result<f64> {
    Ok(hv_inside(points_inside(points, reference)?, reference))
}

/// Monte Carlo estimate of the hypervolume: `samples` uniform points (seeded, reproducible) in the box
/// between the points' per-objective minimum and `reference`; the estimate is the box volume times the
/// dominated fraction `p`, its standard error the box volume times `sqrt(p (1 - p) / samples)`.
/// Cost O(samples * n * M). Errors: as [`hypervolume`], and `samples == 0`.
pub fn hypervolume_monte_carlo<P: AsRef<[f64]>>(
    points: &[P],
    reference: &[f64],
    samples: usize,
    seed: u64,
) -> Result<HvEstimate> {
    if samples == 0 {
        return Err(Error::invalid("samples", "a Monte Carlo estimate needs at least one sample"));
    }
    let inside = points_inside(points, reference)?;
    if inside.is_empty() {
        return Ok(HvEstimate { value: 0.0, std_error: 0.0 });
    }
    let m = reference.len();
    let lower: Vec<f64> = (0..m).map(|k| inside.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min)).collect();
    let box_volume: f64 = lower.iter().zip(reference).map(|(l, r)| r - l).product();
    let mut rng = Rng::from_seed(seed);
    let mut q = vec![0.0; m];
    let mut hits = 0usize;
    for _ in 0..samples {
        for k in 0..m {
            q[k] = lower[k] + rng.uniform() * (reference[k] - lower[k]);
        }
        if inside.iter().any(|p| p.iter().zip(&q).all(|(a, b)| a <= b)) {
            hits += 1;
        }
    }
    let p = hits as f64 / samples as f64;
    Ok(HvEstimate { value: box_volume * p, std_error: box_volume * (p * (1.0 - p) / samples as f64).sqrt() })
}

/// The hypervolume the optimiser reports: exact ([`hypervolume`]) up to 5 objectives, beyond that
/// [`hypervolume_monte_carlo`] with 100 000 samples and the given seed.
pub fn hypervolume_estimate<P: AsRef<[f64]>>(points: &[P], reference: &[f64], seed: u64) -> Result<HvEstimate> {
    if reference.len() <= EXACT_MAX_OBJECTIVES {
        Ok(HvEstimate { value: hypervolume(points, reference)?, std_error: 0.0 })
    } else {
        hypervolume_monte_carlo(points, reference, MONTE_CARLO_SAMPLES, seed)
    }
}

/// Checks the input and keeps the points that strictly dominate `reference`.
fn points_inside<P: AsRef<[f64]>>(points: &[P], reference: &[f64]) -> Result<Vec<Vec<f64>>> {
    let m = reference.len();
    if m == 0 {
        return Err(Error::invalid("reference", "the reference point needs at least one objective"));
    }
    if let Some(i) = reference.iter().position(|r| !r.is_finite()) {
        return Err(Error::NonFinite { name: "reference".into(), index: i });
    }
    if let Some(i) = points.iter().position(|p| p.as_ref().len() != m) {
        return Err(Error::invalid(
            "points",
            format!("point {i} has {} objectives, the reference point {m}", points[i].as_ref().len()),
        ));
    }
    Ok(points
        .iter()
        .map(|p| p.as_ref())
        .filter(|p| p.iter().zip(reference).all(|(x, r)| x < r))
        .map(|p| p.to_vec())
        .collect())
}

/// Hypervolume of points that all strictly dominate `reference` (any dimension >= 1).
fn hv_inside(mut points: Vec<Vec<f64>>, reference: &[f64]) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    match reference.len() {
        1 => reference[0] - points.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
        2 => hv2(&mut points, reference),
        3 => hv3(&mut points, reference),
        m => {
            // HSO: slices between consecutive values of the last objective.
            points.sort_by(|a, b| a[m - 1].total_cmp(&b[m - 1]));
            let mut volume = 0.0;
            for i in 0..points.len() {
                let top = if i + 1 < points.len() { points[i + 1][m - 1] } else { reference[m - 1] };
                let depth = top - points[i][m - 1];
                if depth <= 0.0 {
                    continue;
                }
                let slice: Vec<Vec<f64>> = points[..=i].iter().map(|p| p[..m - 1].to_vec()).collect();
                volume += depth * hv_inside(non_dominated(slice), &reference[..m - 1]);
            }
            volume
        }
    }
}

/// The non-dominated subset (weakly: duplicates kept once) of `points`, used to keep HSO slices small.
fn non_dominated(mut points: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    points.sort_by(|a, b| {
        a.iter().zip(b).map(|(x, y)| x.total_cmp(y)).find(|o| o.is_ne()).unwrap_or(std::cmp::Ordering::Equal)
    });
    points.dedup();
    let mut kept: Vec<Vec<f64>> = Vec::with_capacity(points.len());
    // Lexicographic order: a point can only be weakly dominated by one that comes before it.
    for p in points {
        if !kept.iter().any(|q| q.iter().zip(&p).all(|(a, b)| a <= b)) {
            kept.push(p);
        }
    }
    kept
}

/// 2D sweep: sort by the first objective; each point that lowers the running best second objective adds
/// the strip between the old and new best, from its first objective to the reference.
fn hv2(points: &mut [Vec<f64>], reference: &[f64]) -> f64 {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut best_y = reference[1];
    let mut area = 0.0;
    for p in points.iter() {
        if p[1] < best_y {
            area += (reference[0] - p[0]) * (best_y - p[1]);
            best_y = p[1];
        }
    }
    area
}

/// A 2D staircase of mutually non-dominated points (x ascending, y strictly descending) and the area it
/// dominates inside the reference box.
struct Staircase {
    steps: Vec<(f64, f64)>,
    area: f64,
    rx: f64,
    ry: f64,
}

impl Staircase {
    /// Inserts `(px, py)`, removing the steps it dominates and adding its exclusive area.
    fn insert(&mut self, px: f64, py: f64) {
        let pos = self.steps.partition_point(|&(x, _)| x < px);
        let dominated_left = pos > 0 && self.steps[pos - 1].1 <= py;
        let dominated_same_x = self.steps.get(pos).is_some_and(|&(x, y)| x == px && y <= py);
        if dominated_left || dominated_same_x {
            return;
        }
        let mut height = if pos > 0 { self.steps[pos - 1].1 } else { self.ry };
        let mut x_cur = px;
        let mut end = pos;
        let mut added = 0.0;
        while end < self.steps.len() && self.steps[end].1 >= py {
            let (x, y) = self.steps[end];
            added += (x - x_cur) * (height - py);
            height = y;
            x_cur = x;
            end += 1;
        }
        let x_end = if end < self.steps.len() { self.steps[end].0 } else { self.rx };
        added += (x_end - x_cur) * (height - py);
        self.steps.splice(pos..end, std::iter::once((px, py)));
        self.area += added;
    }
}

/// 3D dimension sweep: visit points by ascending third objective; between consecutive third-objective
/// values the dominated cross-section is the staircase area of the points seen so far.
fn hv3(points: &mut [Vec<f64>], reference: &[f64]) -> f64 {
    points.sort_by(|a, b| a[2].total_cmp(&b[2]).then(a[0].total_cmp(&b[0])).then(a[1].total_cmp(&b[1])));
    let mut stair = Staircase { steps: Vec::new(), area: 0.0, rx: reference[0], ry: reference[1] };
    let mut volume = 0.0;
    for i in 0..points.len() {
        stair.insert(points[i][0], points[i][1]);
        let top = if i + 1 < points.len() { points[i + 1][2] } else { reference[2] };
        volume += stair.area * (top - points[i][2]);
    }
    volume
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::rng::Rng;

    /// Exact hypervolume by inclusion–exclusion over all subsets (the union of boxes [p, r]).
    fn inclusion_exclusion(points: &[Vec<f64>], r: &[f64]) -> f64 {
        let n = points.len();
        let mut total = 0.0;
        for mask in 1u32..(1 << n) {
            let mut corner = vec![f64::NEG_INFINITY; r.len()];
            for (i, p) in points.iter().enumerate() {
                if mask & (1 << i) != 0 {
                    for k in 0..r.len() {
                        corner[k] = corner[k].max(p[k]);
                    }
                }
            }
            let vol: f64 = corner.iter().zip(r).map(|(c, rr)| (rr - c).max(0.0)).product();
            total += if mask.count_ones() % 2 == 1 { vol } else { -vol };
        }
        total
    }

    #[test]
    fn single_point_is_a_box() {
        assert_eq!(hypervolume(&[vec![0.25, 0.5]], &[1.0, 1.0]).unwrap(), 0.375);
        let v = hypervolume(&[vec![0.0, 0.5, 0.75]], &[1.0, 1.0, 1.0]).unwrap();
        assert!((v - 0.125).abs() < 1e-15);
        let v = hypervolume(&[vec![0.5; 5]], &[1.0; 5]).unwrap();
        assert!((v - 0.5f64.powi(5)).abs() < 1e-15);
        assert_eq!(hypervolume(&[vec![3.0]], &[5.0]).unwrap(), 2.0);
    }

    #[test]
    fn points_outside_reference_and_nan_are_ignored() {
        let pts = vec![vec![0.5, 0.5], vec![1.5, 0.1], vec![f64::NAN, 0.0], vec![0.2, 1.0]];
        assert_eq!(hypervolume(&pts, &[1.0, 1.0]).unwrap(), 0.25);
        assert_eq!(hypervolume::<Vec<f64>>(&[], &[1.0, 1.0]).unwrap(), 0.0);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(matches!(hypervolume(&[vec![0.0]], &[1.0, 1.0]), Err(Error::InvalidArgument { .. })));
        assert!(matches!(hypervolume(&[vec![0.0]], &[f64::NAN]), Err(Error::NonFinite { .. })));
        assert!(matches!(hypervolume::<Vec<f64>>(&[], &[]), Err(Error::InvalidArgument { .. })));
    }

    #[test]
    fn two_d_box_union() {
        // Boxes [0,2]x[1,2]... union of (0,1), (1,0) to (2,2): 2*1 + 1*2 - 1*1 = 3.
        let v = hypervolume(&[vec![0.0, 1.0], vec![1.0, 0.0], vec![1.5, 1.5]], &[2.0, 2.0]).unwrap();
        assert_eq!(v, 3.0);
    }

    #[test]
    fn three_and_four_d_match_inclusion_exclusion() {
        let mut rng = Rng::from_seed(11);
        for m in [3usize, 4, 5] {
            for trial in 0..40 {
                let n = 1 + trial % 10;
                let pts: Vec<Vec<f64>> =
                    (0..n).map(|_| (0..m).map(|_| (rng.uniform() * 8.0).floor() / 8.0).collect()).collect();
                let r = vec![1.0; m];
                let exact = inclusion_exclusion(&pts, &r);
                let v = hypervolume(&pts, &r).unwrap();
                assert!((v - exact).abs() < 1e-12, "m {m} trial {trial}: {v} vs {exact}");
            }
        }
    }

    #[test]
    fn monte_carlo_agrees_with_exact_within_its_error() {
        let mut rng = Rng::from_seed(8);
        let pts: Vec<Vec<f64>> = (0..40).map(|_| (0..4).map(|_| 0.2 + 0.8 * rng.uniform()).collect()).collect();
        let exact = hypervolume(&pts, &[1.0; 4]).unwrap();
        let mc = hypervolume_monte_carlo(&pts, &[1.0; 4], 50_000, 3).unwrap();
        assert!(mc.std_error > 0.0 && (mc.value - exact).abs() < 5.0 * mc.std_error, "{mc:?} vs {exact}");
        assert_eq!(mc, hypervolume_monte_carlo(&pts, &[1.0; 4], 50_000, 3).unwrap());
        assert!(hypervolume_monte_carlo(&pts, &[1.0; 4], 0, 3).is_err());
        let e = hypervolume_estimate(&pts, &[1.0; 4], 1).unwrap();
        assert_eq!((e.value, e.std_error), (exact, 0.0));
        let six: Vec<Vec<f64>> = (0..30).map(|_| (0..6).map(|_| rng.uniform()).collect()).collect();
        let e6 = hypervolume_estimate(&six, &[1.0; 6], 1).unwrap();
        let exact6 = hypervolume(&six, &[1.0; 6]).unwrap();
        assert!(e6.std_error > 0.0 && (e6.value - exact6).abs() < 5.0 * e6.std_error, "{e6:?} vs {exact6}");
    }

    #[test]
    fn three_d_with_duplicates_and_ties() {
        let pts = vec![vec![0.5, 0.5, 0.5], vec![0.5, 0.5, 0.5], vec![0.5, 0.2, 0.5], vec![0.2, 0.5, 0.5]];
        let exact = inclusion_exclusion(&pts, &[1.0; 3]);
        assert!((hypervolume(&pts, &[1.0; 3]).unwrap() - exact).abs() < 1e-15);
    }
}
