//! Rigid alignment of a flattening to the plan view: weighted 2D Procrustes (Kabsch) restricted to
//! proper rotations, so lengths are kept and the result is never mirrored.

/// Rotation `(cos, sin)` and translation mapping `source` onto `target` in the weighted least-squares
/// sense: minimises `sum_i w_i |R s_i + t - p_i|^2` over rotations `R` (det +1) and translations `t`.
/// In 2D the optimum angle is `atan2(sum w (s x p), sum w (s . p))` over centred points.
pub(crate) fn rigid_fit(source: &[[f64; 2]], target: &[[f64; 2]], weights: &[f64]) -> ((f64, f64), [f64; 2]) {
    let total: f64 = weights.iter().sum();
    let centroid = |pts: &[[f64; 2]]| {
        let mut c = [0.0; 2];
        for (p, w) in pts.iter().zip(weights) {
            c[0] += w * p[0];
            c[1] += w * p[1];
        }
        [c[0] / total, c[1] / total]
    };
    let (cs, ct) = (centroid(source), centroid(target));
    let (mut dot, mut cross) = (0.0, 0.0);
    for ((s, p), w) in source.iter().zip(target).zip(weights) {
        let (sx, sy) = (s[0] - cs[0], s[1] - cs[1]);
        let (px, py) = (p[0] - ct[0], p[1] - ct[1]);
        dot += w * (sx * px + sy * py);
        cross += w * (sx * py - sy * px);
    }
    let r = dot.hypot(cross);
    let (c, s) = if r > 0.0 { (dot / r, cross / r) } else { (1.0, 0.0) };
    let t = [ct[0] - (c * cs[0] - s * cs[1]), ct[1] - (s * cs[0] + c * cs[1])];
    ((c, s), t)
}

/// Applies `p -> R p + t` in place.
pub(crate) fn apply(points: &mut [[f64; 2]], (c, s): (f64, f64), t: [f64; 2]) {
    for p in points {
        *p = [c * p[0] - s * p[1] + t[0], s * p[0] + c * p[1] + t[1]];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_a_rigid_motion_and_never_mirrors() {
        let source = [[0.0, 0.0], [2.0, 0.0], [0.0, 1.0], [1.0, 3.0]];
        let angle: f64 = 0.7;
        let mut target = source;
        apply(&mut target, (angle.cos(), angle.sin()), [5.0, -2.0]);
        let w = [1.0, 2.0, 0.5, 1.0];
        let ((c, s), t) = rigid_fit(&source, &target, &w);
        assert!((c - angle.cos()).abs() < 1e-14 && (s - angle.sin()).abs() < 1e-14);
        assert!((t[0] - 5.0).abs() < 1e-13 && (t[1] + 2.0).abs() < 1e-13);
        // A mirror image gets the best rotation, not a reflection: determinant stays +1.
        let mirrored: Vec<[f64; 2]> = target.iter().map(|p| [p[0], -p[1]]).collect();
        let ((c, s), _) = rigid_fit(&source, &mirrored, &w);
        assert!((c * c + s * s - 1.0).abs() < 1e-14);
    }
}
