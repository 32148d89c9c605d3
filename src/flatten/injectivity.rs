//! Injectivity checks of a uv map: face orientation, boundary self-overlap and the largest step along
//! a direction that flips no face.
//!
//! A piecewise-linear map of a disk (with holes) whose faces all keep their orientation, whose
//! boundary loops stay simple and pairwise disjoint, and whose hole loops run clockwise (the outer
//! loop counter-clockwise) is injective: the number of preimages of a point is the sum of the loops'
//! winding numbers around it, which is then 0 or 1 everywhere. These checks certify a fold-free
//! flattening.

use super::frames::{face_uv, twice_signed_area};

/// Faces whose uv triangle is not strictly counter-clockwise (zero area counts as flipped).
pub(crate) fn flipped_faces(uv: &[[f64; 2]], triangles: &[[u32; 3]]) -> Vec<u32> {
    (0..triangles.len()).filter(|&f| twice_signed_area(face_uv(uv, triangles[f])) <= 0.0).map(|f| f as u32).collect()
}

/// Number of intersecting pairs of non-adjacent boundary segments, plus the number of hole loops that
/// do not run clockwise (a counter-clockwise hole is covered twice); 0 for a valid flattening. The
/// outer loop is the one with the largest signed area.
///
/// Segments are bucketed in a uniform grid of cells about twice the mean segment length, so the
/// check runs in about linear time; pairs are deduplicated before counting.
pub(crate) fn boundary_overlaps(uv: &[[f64; 2]], loops: &[Vec<u32>]) -> usize {
    let segments: Vec<[u32; 2]> =
        loops.iter().flat_map(|l| (0..l.len()).map(move |i| [l[i], l[(i + 1) % l.len()]])).collect();
    if segments.len() < 3 {
        return 0;
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let mut total_length = 0.0;
    for s in &segments {
        let (a, b) = (uv[s[0] as usize], uv[s[1] as usize]);
        for k in 0..2 {
            lo[k] = lo[k].min(a[k]).min(b[k]);
            hi[k] = hi[k].max(a[k]).max(b[k]);
        }
        total_length += (b[0] - a[0]).hypot(b[1] - a[1]);
    }
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
    let cell = (2.0 * total_length / segments.len() as f64).max(extent / 4096.0);
    let nx = (((hi[0] - lo[0]) / cell) as usize + 1).min(4096);
    let ny = (((hi[1] - lo[1]) / cell) as usize + 1).min(4096);
    let cell_of = |x: f64, k: usize, n: usize| (((x - lo[k]) / cell) as usize).min(n - 1);
    let mut entries: Vec<(u32, u32)> = Vec::new();
    for (i, s) in segments.iter().enumerate() {
        let (a, b) = (uv[s[0] as usize], uv[s[1] as usize]);
        let (x0, x1) = (cell_of(a[0].min(b[0]), 0, nx), cell_of(a[0].max(b[0]), 0, nx));
        let (y0, y1) = (cell_of(a[1].min(b[1]), 1, ny), cell_of(a[1].max(b[1]), 1, ny));
        for y in y0..=y1 {
            for x in x0..=x1 {
                entries.push(((y * nx + x) as u32, i as u32));
            }
        }
    }
    entries.sort_unstable();
    let mut pairs = Vec::new();
    let mut start = 0;
    while start < entries.len() {
        let mut end = start + 1;
        while end < entries.len() && entries[end].0 == entries[start].0 {
            end += 1;
        }
        for p in start..end {
            for q in p + 1..end {
                let (i, j) = (entries[p].1, entries[q].1);
                let (s, t) = (segments[i as usize], segments[j as usize]);
                if s[0] == t[0] || s[0] == t[1] || s[1] == t[0] || s[1] == t[1] {
                    continue;
                }
                if segments_intersect(uv[s[0] as usize], uv[s[1] as usize], uv[t[0] as usize], uv[t[1] as usize]) {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        }
        start = end;
    }
    pairs.sort_unstable();
    pairs.dedup();
    pairs.len() + misoriented_holes(uv, loops)
}

/// Hole loops (all but the one with the largest signed area) whose signed area is not negative.
fn misoriented_holes(uv: &[[f64; 2]], loops: &[Vec<u32>]) -> usize {
    if loops.len() < 2 {
        return 0;
    }
    let areas: Vec<f64> = loops
        .iter()
        .map(|l| {
            (0..l.len())
                .map(|i| {
                    let (p, q) = (uv[l[i] as usize], uv[l[(i + 1) % l.len()] as usize]);
                    p[0] * q[1] - q[0] * p[1]
                })
                .sum()
        })
        .collect();
    let outer = (0..areas.len()).max_by(|&a, &b| areas[a].total_cmp(&areas[b])).unwrap_or(0);
    (0..areas.len()).filter(|&l| l != outer && areas[l] >= 0.0).count()
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// True when closed segments `ab` and `cd` share a point (touching counts).
pub(crate) fn segments_intersect(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)) {
        return true;
    }
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        r[0] >= p[0].min(q[0]) && r[0] <= p[0].max(q[0]) && r[1] >= p[1].min(q[1]) && r[1] <= p[1].max(q[1])
    };
    (d1 == 0.0 && on(c, d, a)) || (d2 == 0.0 && on(c, d, b)) || (d3 == 0.0 && on(a, b, c)) || (d4 == 0.0 && on(a, b, d))
}

/// The largest `t > 0` such that `uv + s * dir` flips no face for every `s < t` (infinity when no
/// face ever degenerates along `dir`): the smallest positive root over faces of the quadratic signed
/// area `A(t)` (Smith & Schaefer 2015, "Bijective parameterization with free boundaries", sec. 4).
pub(crate) fn max_flip_free_step(uv: &[[f64; 2]], dir: &[[f64; 2]], triangles: &[[u32; 3]]) -> f64 {
    let mut t_max = f64::INFINITY;
    for t in triangles {
        let p = face_uv(uv, *t);
        let d = face_uv(dir, *t);
        let (ux, uy) = (p[1][0] - p[0][0], p[1][1] - p[0][1]);
        let (vx, vy) = (p[2][0] - p[0][0], p[2][1] - p[0][1]);
        let (dux, duy) = (d[1][0] - d[0][0], d[1][1] - d[0][1]);
        let (dvx, dvy) = (d[2][0] - d[0][0], d[2][1] - d[0][1]);
        // 2 A(t) = c + b t + a t^2
        let c = ux * vy - vx * uy;
        let b = ux * dvy + dux * vy - vx * duy - dvx * uy;
        let a = dux * dvy - dvx * duy;
        if let Some(root) = smallest_positive_root(a, b, c) {
            t_max = t_max.min(root);
        }
    }
    t_max
}

fn smallest_positive_root(a: f64, b: f64, c: f64) -> Option<f64> {
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return None;
    }
    if a.abs() <= 1e-14 * scale {
        return if b != 0.0 && -c / b > 0.0 { Some(-c / b) } else { None };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    // Numerically stable pair of roots.
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let mut roots = [q / a, if q != 0.0 { c / q } else { f64::INFINITY }];
    roots.sort_by(f64::total_cmp);
    roots.into_iter().find(|&r| r > 0.0 && r.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intersection_predicate_cases() {
        assert!(segments_intersect([0., 0.], [2., 2.], [0., 2.], [2., 0.]));
        assert!(!segments_intersect([0., 0.], [1., 0.], [0., 1.], [1., 1.]));
        assert!(segments_intersect([0., 0.], [2., 0.], [1., 0.], [1., 1.]), "T-touch counts");
        assert!(segments_intersect([0., 0.], [2., 0.], [1., 0.], [3., 0.]), "collinear overlap");
        assert!(!segments_intersect([0., 0.], [1., 0.], [2., 0.], [3., 0.]), "collinear apart");
    }

    #[test]
    fn self_crossing_loop_is_detected() {
        // A bow-tie quadrilateral loop 0-1-2-3 crosses itself once; a square does not.
        let bowtie = [[0., 0.], [1., 1.], [1., 0.], [0., 1.]];
        let square = [[0., 0.], [1., 0.], [1., 1.], [0., 1.]];
        let l = vec![vec![0, 1, 2, 3]];
        assert_eq!(boundary_overlaps(&bowtie, &l), 1);
        assert_eq!(boundary_overlaps(&square, &l), 0);
        // Two disjoint loops: an inner loop listed counter-clockwise is a hole covered twice, a
        // clockwise one is a proper hole; then a hole crossing the outline (two crossings).
        let mut two: Vec<[f64; 2]> = square.to_vec();
        two.extend([[0.25, 0.25], [0.75, 0.25], [0.75, 0.75], [0.25, 0.75]]);
        let loops = vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]];
        assert_eq!(boundary_overlaps(&two, &loops), 1);
        let clockwise_hole = vec![vec![0, 1, 2, 3], vec![7, 6, 5, 4]];
        assert_eq!(boundary_overlaps(&two, &clockwise_hole), 0);
        two[6] = [1.5, 0.75];
        assert_eq!(boundary_overlaps(&two, &clockwise_hole), 2);
    }

    #[test]
    fn flip_step_is_the_first_degeneracy() {
        let uv = [[0., 0.], [1., 0.], [0., 1.]];
        let tri = [[0, 1, 2]];
        // Moving vertex 2 straight down by 1 per unit step degenerates the face at t = 1.
        let dir = [[0., 0.], [0., 0.], [0., -1.]];
        assert!((max_flip_free_step(&uv, &dir, &tri) - 1.0).abs() < 1e-15);
        let away = [[0., 0.], [0., 0.], [0., 1.]];
        assert_eq!(max_flip_free_step(&uv, &away, &tri), f64::INFINITY);
        assert_eq!(flipped_faces(&uv, &tri), Vec::<u32>::new());
        assert_eq!(flipped_faces(&[[0., 0.], [0., 1.], [1., 0.]], &tri), vec![0]);
    }
}
