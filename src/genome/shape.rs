//! Shape genes (paper section 3.1 (2), "adjustable surface shape"): a smooth vertical displacement
//! field over the plan, driven by the heights of a B-spline control net.
//!
//! The net is a tensor product of uniform clamped cubic B-splines over the plan bounding box, with
//! `nu x nv` control heights. The outer row of control points is held at zero, and the field is
//! multiplied by a fade that is 0 on the roof's outline and 1 farther than `fade_distance` inside,
//! so the outline, the holes and the supports on them never move, whatever the plan's shape.

use crate::error::{Error, Result};
use crate::mesh::{Point, TriMesh};

/// A vertical displacement field `dz(x, y)` in model units.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeField {
    /// Control points along x (>= 4: the outer two rows are held at zero).
    pub nu: usize,
    /// Control points along y (>= 4).
    pub nv: usize,
    /// Plan box the net spans: `[x_min, y_min, x_max, y_max]`.
    pub plan_box: [f64; 4],
    /// Heights of the free (inner) control points, row-major over `(nu - 2) x (nv - 2)`, model units.
    pub heights: Vec<f64>,
    /// Distance from the outline over which the field fades in, model units.
    pub fade_distance: f64,
}

impl ShapeField {
    /// Number of free heights (shape genes) for an `nu x nv` net.
    pub fn n_free(nu: usize, nv: usize) -> usize {
        nu.saturating_sub(2) * nv.saturating_sub(2)
    }

    /// A field over `plan_box` with the given free heights.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for nets smaller than 4 x 4, a wrong number of heights, an empty
    /// box or a non-positive fade distance; [`Error::NonFinite`] for NaN heights.
    pub fn new(nu: usize, nv: usize, plan_box: [f64; 4], heights: Vec<f64>, fade_distance: f64) -> Result<Self> {
        if nu < 4 || nv < 4 {
            return Err(Error::invalid("shape net", format!("needs at least 4 x 4 control points, got {nu} x {nv}")));
        }
        if heights.len() != Self::n_free(nu, nv) {
            return Err(Error::invalid(
                "shape heights",
                format!("a {nu} x {nv} net has {} free heights, got {}", Self::n_free(nu, nv), heights.len()),
            ));
        }
        if let Some(i) = heights.iter().position(|h| !h.is_finite()) {
            return Err(Error::NonFinite { name: "shape heights".into(), index: i });
        }
        if !(plan_box[2] > plan_box[0] && plan_box[3] > plan_box[1]) {
            return Err(Error::invalid("plan_box", "must have positive width and depth"));
        }
        crate::error::ensure_positive("fade_distance", fade_distance)?;
        Ok(ShapeField { nu, nv, plan_box, heights, fade_distance })
    }

    /// The net's value at plan point (x, y), before the outline fade (0 outside the box).
    pub fn net_value(&self, x: f64, y: f64) -> f64 {
        let u = (x - self.plan_box[0]) / (self.plan_box[2] - self.plan_box[0]);
        let v = (y - self.plan_box[1]) / (self.plan_box[3] - self.plan_box[1]);
        if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
            return 0.0;
        }
        let bu = clamped_cubic_basis(self.nu, u);
        let bv = clamped_cubic_basis(self.nv, v);
        let mut z = 0.0;
        for (j, wv) in bv.iter().enumerate().take(self.nv - 1).skip(1) {
            for (i, wu) in bu.iter().enumerate().take(self.nu - 1).skip(1) {
                z += wu * wv * self.heights[(j - 1) * (self.nu - 2) + (i - 1)];
            }
        }
        z
    }

    /// Displaces every vertex of `mesh` vertically by the field times the fade, where the fade uses
    /// each vertex's plan distance to the mesh's boundary loops.
    pub fn apply(&self, mesh: &TriMesh, distance_to_outline: &[f64]) -> TriMesh {
        let positions = mesh
            .positions
            .iter()
            .zip(distance_to_outline)
            .map(|(p, &d)| Point::new(p.x, p.y, p.z + self.fade(d) * self.net_value(p.x, p.y)))
            .collect();
        TriMesh::new(positions, mesh.triangles.clone())
    }

    /// Smooth fade: 0 at the outline, 1 beyond `fade_distance` (C1 smoothstep).
    pub fn fade(&self, distance: f64) -> f64 {
        let t = (distance / self.fade_distance).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    }
}

/// The `n` uniform clamped cubic B-spline basis values at `t` in [0, 1] (Cox–de Boor recursion;
/// knots 0,0,0,0, 1/(n-3), ..., 1,1,1,1). They are non-negative and sum to 1.
pub fn clamped_cubic_basis(n: usize, t: f64) -> Vec<f64> {
    let degree = 3;
    let spans = n - degree;
    let knot = |k: usize| -> f64 {
        if k <= degree {
            0.0
        } else if k >= n {
            1.0
        } else {
            (k - degree) as f64 / spans as f64
        }
    };
    // Degree-0 basis: the span containing t (t = 1 belongs to the last span).
    let mut b = vec![0.0; n + degree];
    let span = ((t * spans as f64).floor() as usize).min(spans - 1) + degree;
    b[span] = 1.0;
    for d in 1..=degree {
        for k in 0..(n + degree - d) {
            let left_den = knot(k + d) - knot(k);
            let right_den = knot(k + d + 1) - knot(k + 1);
            let left = if left_den > 0.0 { (t - knot(k)) / left_den * b[k] } else { 0.0 };
            let right = if right_den > 0.0 { (knot(k + d + 1) - t) / right_den * b[k + 1] } else { 0.0 };
            b[k] = left + right;
        }
    }
    b.truncate(n);
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_is_a_partition_of_unity() {
        for n in 4..9 {
            for i in 0..=100 {
                let t = i as f64 / 100.0;
                let b = clamped_cubic_basis(n, t);
                assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-12, "n {n} t {t}");
                assert!(b.iter().all(|&w| w >= -1e-15));
            }
            // Clamped: interpolates the end control points.
            assert!((clamped_cubic_basis(n, 0.0)[0] - 1.0).abs() < 1e-15);
            assert!((clamped_cubic_basis(n, 1.0)[n - 1] - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn field_vanishes_on_the_box_edge_and_fades_at_the_outline() {
        let f = ShapeField::new(5, 5, [0.0, 0.0, 10.0, 10.0], vec![1.0; 9], 2.0).unwrap();
        for s in [0.0, 2.5, 7.0, 10.0] {
            assert!(f.net_value(s, 0.0).abs() < 1e-15 && f.net_value(10.0, s).abs() < 1e-15);
        }
        assert!(f.net_value(5.0, 5.0) > 0.5);
        assert_eq!(f.fade(0.0), 0.0);
        assert_eq!(f.fade(5.0), 1.0);
        let mesh = TriMesh::from_flat(&[5., 5., 1., 6., 5., 1., 5., 6., 1.], &[0, 1, 2]).unwrap();
        let moved = f.apply(&mesh, &[0.0, 3.0, 3.0]);
        assert_eq!(moved.positions[0].z, 1.0, "a vertex on the outline stays");
        assert!(moved.positions[1].z > 1.5);
    }

    #[test]
    fn bad_nets_are_rejected() {
        assert!(ShapeField::new(3, 5, [0., 0., 1., 1.], vec![], 1.0).is_err());
        assert!(ShapeField::new(4, 4, [0., 0., 1., 1.], vec![0.0; 3], 1.0).is_err());
        assert!(matches!(
            ShapeField::new(4, 4, [0., 0., 1., 1.], vec![f64::NAN; 4], 1.0),
            Err(Error::NonFinite { .. })
        ));
        assert!(ShapeField::new(4, 4, [0., 0., 0., 1.], vec![0.0; 4], 1.0).is_err());
    }
}
