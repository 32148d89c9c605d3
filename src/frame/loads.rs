//! Loads on a triangle-mesh grid: an area load lumped to the nodes.

use super::model::NodalLoad;
use crate::error::{Error, Result};
use crate::mesh::TriMesh;

/// Nodal loads (N, global -Z) from an area load `q_kn_m2` (kN/m2) on the mesh: each triangle's
/// area (or, with `on_plan`, its plan projection's area), converted to m2 with `model_unit_m`,
/// times q, shared equally by its three corners. Nodes are listed in index order, one load each.
///
/// # Errors
/// [`Error::FrameLoad`] for a non-finite `q_kn_m2`.
pub fn area_loads(
    mesh: &TriMesh,
    model_unit_m: f64,
    q_kn_m2: f64,
    on_plan: bool,
    case: usize,
) -> Result<Vec<NodalLoad>> {
    if !q_kn_m2.is_finite() {
        return Err(Error::FrameLoad { case, index: 0, reason: format!("area load {q_kn_m2} kN/m2 is not finite") });
    }
    let mut fz = vec![0.0; mesh.n_vertices()];
    let to_m2 = model_unit_m * model_unit_m;
    for (f, t) in mesh.triangles.iter().enumerate() {
        let c = mesh.face_cross(f);
        let area = if on_plan { 0.5 * c.z.abs() } else { 0.5 * c.norm() } * to_m2;
        let share = area * q_kn_m2 * 1e3 / 3.0;
        for &v in t {
            fz[v as usize] -= share;
        }
    }
    Ok(fz
        .iter()
        .enumerate()
        .filter(|(_, &v)| v != 0.0)
        .map(|(n, &v)| NodalLoad { node: n as u32, load: [0.0, 0.0, v, 0.0, 0.0, 0.0] })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn area_load_totals_area_times_q() {
        // a 2 m x 1 m rectangle tilted 30 degrees about x: true area 2 / cos 30, plan area 2
        let h = (30f64).to_radians().tan();
        let mesh = TriMesh::from_flat(&[0., 0., 0., 2., 0., 0., 2., 1., h, 0., 1., h], &[0, 1, 2, 0, 2, 3]).unwrap();
        let total = |l: &[NodalLoad]| l.iter().map(|n| n.load[2]).sum::<f64>();
        let surf = area_loads(&mesh, 1.0, 1.5, false, 0).unwrap();
        assert!((total(&surf) + 1500.0 * 2.0 / (30f64).to_radians().cos()).abs() < 1e-9);
        let plan = area_loads(&mesh, 1000.0, 1.5, true, 0).unwrap();
        assert!((total(&plan) + 1500.0 * 2.0e6).abs() < 1e-3);
        // node 0 touches one triangle of area A/2: 1/3 of it
        assert!((surf[1].load[2] - total(&surf) / 6.0).abs() < 1e-9);
        assert!(matches!(area_loads(&mesh, 1.0, f64::NAN, false, 2), Err(Error::FrameLoad { case: 2, .. })));
    }
}
