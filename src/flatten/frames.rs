//! Per-triangle linear elements of the 3D mesh: each face laid isometrically into its own 2D frame,
//! with the gradients of its barycentric basis functions, so that the Jacobian of a uv map on face
//! `t` is `J_t = sum_i uv_i g_i^T` (2 x 2, model units / model units).

use crate::mesh::TriMesh;

/// The linear element of one face: 3D area and basis gradients in the face's own 2D frame.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Element {
    /// Area of the 3D face, model units squared.
    pub area: f64,
    /// Gradients of the barycentric basis functions, 1 / model units.
    pub grad: [[f64; 2]; 3],
}

/// The elements of every face. Faces must be non-degenerate (validated meshes are).
pub(crate) fn elements(mesh: &TriMesh) -> Vec<Element> {
    (0..mesh.n_faces())
        .map(|f| {
            let [p0, p1, p2] = mesh.corners(f);
            let e1 = p1 - p0;
            let e2 = p2 - p0;
            let len1 = e1.norm();
            let x_axis = e1 / len1;
            let normal = e1.cross(&e2);
            let y_axis = normal.cross(&x_axis).normalize();
            let local = [[0.0, 0.0], [len1, 0.0], [e2.dot(&x_axis), e2.dot(&y_axis)]];
            let twice_area = normal.norm();
            let mut grad = [[0.0; 2]; 3];
            for (i, g) in grad.iter_mut().enumerate() {
                let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                let d = [local[k][0] - local[j][0], local[k][1] - local[j][1]];
                *g = [-d[1] / twice_area, d[0] / twice_area];
            }
            Element { area: 0.5 * twice_area, grad }
        })
        .collect()
}

/// The Jacobian `[[du/dx, du/dy], [dv/dx, dv/dy]]` of the uv map on a face.
pub(crate) fn jacobian(e: &Element, uv: [[f64; 2]; 3]) -> [[f64; 2]; 2] {
    let mut j = [[0.0; 2]; 2];
    for (r, row) in j.iter_mut().enumerate() {
        for (c, value) in row.iter_mut().enumerate() {
            *value = (0..3).map(|i| uv[i][r] * e.grad[i][c]).sum();
        }
    }
    j
}

/// The rotation closest to `j` in the Frobenius norm, as `(cos, sin)`: it maximises
/// `cos (a + d) + sin (c - b)` for `j = [[a, b], [c, d]]`.
pub(crate) fn closest_rotation(j: [[f64; 2]; 2]) -> (f64, f64) {
    let (x, y) = (j[0][0] + j[1][1], j[1][0] - j[0][1]);
    let r = x.hypot(y);
    if r > 0.0 {
        (x / r, y / r)
    } else {
        (1.0, 0.0)
    }
}

/// Signed singular values `(sigma1, sigma2)` of a 2 x 2 matrix, `sigma1 >= |sigma2|`; `sigma2 < 0`
/// exactly when the determinant is negative (a flipped face).
pub(crate) fn signed_singular_values(j: [[f64; 2]; 2]) -> (f64, f64) {
    let e = 0.5 * (j[0][0] + j[1][1]);
    let f = 0.5 * (j[0][0] - j[1][1]);
    let g = 0.5 * (j[1][0] + j[0][1]);
    let h = 0.5 * (j[1][0] - j[0][1]);
    let q = e.hypot(h);
    let r = f.hypot(g);
    (q + r, q - r)
}

/// The three uv corners of face `t`.
pub(crate) fn face_uv(uv: &[[f64; 2]], t: [u32; 3]) -> [[f64; 2]; 3] {
    [uv[t[0] as usize], uv[t[1] as usize], uv[t[2] as usize]]
}

/// Twice the signed area of a uv triangle (positive when counter-clockwise).
pub(crate) fn twice_signed_area(p: [[f64; 2]; 3]) -> f64 {
    (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Point;

    #[test]
    fn isometric_map_has_a_rotation_jacobian() {
        let mesh = TriMesh::new(
            vec![Point::new(0.0, 0.0, 0.0), Point::new(2.0, 0.0, 1.0), Point::new(0.5, 1.5, 0.0)],
            vec![[0, 1, 2]],
        );
        let e = elements(&mesh)[0];
        assert!((e.area - mesh.face_area(0)).abs() < 1e-14);
        // Lay the triangle out by its edge lengths: the Jacobian must be a rotation.
        let [p0, p1, p2] = mesh.corners(0);
        let (a, b) = ((p1 - p0).norm(), (p2 - p0).norm());
        let cos = (p1 - p0).dot(&(p2 - p0)) / (a * b);
        let uv = [[1.0, 1.0], [1.0 + a, 1.0], [1.0 + b * cos, 1.0 + b * (1.0 - cos * cos).sqrt()]];
        let j = jacobian(&e, uv);
        let (s1, s2) = signed_singular_values(j);
        assert!((s1 - 1.0).abs() < 1e-12 && (s2 - 1.0).abs() < 1e-12, "{s1} {s2}");
        let (c, s) = closest_rotation(j);
        assert!((c - j[0][0]).abs() < 1e-12 && (s - j[1][0]).abs() < 1e-12);
        // A mirrored layout has a negative second singular value.
        let mirrored = uv.map(|p| [p[0], -p[1]]);
        assert!(signed_singular_values(jacobian(&e, mirrored)).1 < 0.0);
        assert!(twice_signed_area(uv) > 0.0 && twice_signed_area(mirrored) < 0.0);
    }
}
