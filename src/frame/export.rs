//! Export of the analysed frame as a self-contained JSON FE model (`--fe-model FILE.json`), so it can
//! be re-run in another FE program (see `bench/frame_vs_opensees.py`).
//!
//! Layout (`format = "shellgrid-fe-model"`, `version = 1`), SI units unless marked `_model`:
//! `nodes[{id, xyz_model, xyz_m}]`, `members[{id, nodes, vecxz, local_z, section, material, truss}]`
//! with `vecxz` the web reference vector as given and `local_z` the computed unit local z axis,
//! `sections[{label, A, Iy, Iz, J, Wy, Wz}]` (m2, m4, m3; Iy strong axis, about local y),
//! `materials[{name, E, nu, G, rho, fy}]`, `supports[{node, fixed[6]}]`,
//! `load_cases[{name, loads[{node, load[6]}]}]` (N, N m, global, summed per node) and
//! `results{cases[{name, U_J, displacements[[6]], member_end_forces[[12]], ...}], buckling}`.

use super::FrameResult;
use crate::error::{Error, Result};
use serde_json::{json, Value};

/// The FE model and results as JSON. `model_unit_m` converts the node coordinates back to model
/// units (`xyz_model`).
///
/// # Errors
/// Section errors (the model was analysed, so none in practice) and member axis errors.
pub fn export_fe_model(result: &FrameResult, model_unit_m: f64) -> Result<Value> {
    let model = &result.model;
    let elements = model.elements()?;
    let props = model.section_properties()?;
    let nodes: Vec<Value> = model
        .nodes
        .iter()
        .enumerate()
        .map(|(i, p)| json!({"id": i, "xyz_model": p.map(|c| c / model_unit_m), "xyz_m": p}))
        .collect();
    let members: Vec<Value> = model
        .members
        .iter()
        .zip(&elements)
        .enumerate()
        .map(|(i, (m, e))| {
            json!({"id": i, "nodes": m.nodes, "vecxz": m.web, "local_z": e.axes[2], "section": m.section,
                   "material": m.material, "truss": m.truss, "length_m": e.length})
        })
        .collect();
    let sections: Vec<Value> = model
        .sections
        .iter()
        .zip(&props)
        .map(
            |(s, p)| json!({"label": s.label(), "A": p.area, "Iy": p.iy, "Iz": p.iz, "J": p.j, "Wy": p.wy, "Wz": p.wz}),
        )
        .collect();
    let materials: Vec<Value> = model
        .materials
        .iter()
        .map(|m| json!({"name": m.name, "E": m.e, "nu": m.nu, "G": m.g, "rho": m.rho, "fy": m.f_y}))
        .collect();
    let supports: Vec<Value> = model.supports.iter().map(|s| json!({"node": s.node, "fixed": s.fixed})).collect();
    let load_cases: Vec<Value> = model
        .load_cases
        .iter()
        .map(|c| {
            let mut per_node = std::collections::BTreeMap::<u32, [f64; 6]>::new();
            for l in &c.loads {
                let e = per_node.entry(l.node).or_insert([0.0; 6]);
                e.iter_mut().zip(&l.load).for_each(|(a, b)| *a += b);
            }
            let loads: Vec<Value> = per_node.iter().map(|(n, f)| json!({"node": n, "load": f})).collect();
            json!({"name": c.name, "loads": loads})
        })
        .collect();
    let cases: Vec<Value> = result
        .cases
        .iter()
        .map(|c| {
            json!({"name": c.name, "U_J": c.strain_energy_j, "element_energy_J": c.element_energy_j,
                   "equilibrium_residual": c.equilibrium_residual, "max_displacement_m": c.max_displacement_m,
                   "displacements": c.displacements, "member_end_forces": c.member_forces,
                   "reactions": c.reactions})
        })
        .collect();
    let buckling = result.buckling.as_ref().map(|b| {
        json!({"factors": b.factors, "load_case": b.load_case, "subdivisions": b.subdivisions, "torsion": b.torsion,
               "converged": b.converged})
    });
    Ok(json!({
        "format": "shellgrid-fe-model",
        "version": 1,
        "units": {"length": "m", "force": "N", "moment": "N m", "stress": "Pa", "energy": "J"},
        "model_unit_m": model_unit_m,
        "conventions": {
            "dofs": "ux uy uz rx ry rz per node, global axes",
            "local_axes": "x from node i to j; vecxz in the local x-z plane (OpenSees geomTransf); z = unit(vecxz - (vecxz.x) x); y = z cross x",
            "end_forces": "local axes, forces of the nodes on the member (OpenSees localForce): N Vy Vz T My Mz at i, then at j",
            "element": "3D Euler-Bernoulli, rigid joints (elasticBeamColumn E A Iz Iy G J); truss = axial only"
        },
        "nodes": nodes,
        "members": members,
        "sections": sections,
        "materials": materials,
        "supports": supports,
        "load_cases": load_cases,
        "results": {"mass_kg": result.mass_kg, "cases": cases, "buckling": buckling},
    }))
}

/// Writes [`export_fe_model`] to `path` (pretty JSON).
///
/// # Errors
/// [`Error::Io`] when the file cannot be written.
pub fn write_fe_model(result: &FrameResult, model_unit_m: f64, path: &std::path::Path) -> Result<()> {
    let value = export_fe_model(result, model_unit_m)?;
    let text = serde_json::to_string(&value)
        .map_err(|e| Error::Io { path: path.display().to_string(), reason: e.to_string() })?;
    std::fs::write(path, text).map_err(|e| Error::Io { path: path.display().to_string(), reason: e.to_string() })
}

/// A compact JSON report of the analysis (no per-node arrays): counts, mass, per-case energy,
/// residuals, extremes and resultants, supports with snap distances, buckling factors.
pub fn report_json(result: &FrameResult) -> Value {
    let cases: Vec<Value> = result
        .cases
        .iter()
        .map(|c| {
            json!({"name": c.name, "strain_energy_J": c.strain_energy_j, "element_energy_J": c.element_energy_j,
                   "energy_relative_difference": c.energy_relative_difference,
                   "equilibrium_residual": c.equilibrium_residual, "max_displacement_m": c.max_displacement_m,
                   "max_displacement_node": c.max_displacement_node, "max_stress_Pa": c.max_stress_pa,
                   "max_utilisation": c.max_utilisation, "max_utilisation_member": c.max_utilisation_member,
                   "applied_resultant": c.applied_resultant, "reaction_resultant": c.reaction_resultant})
        })
        .collect();
    json!({
        "nodes": result.n_nodes,
        "members": result.n_members,
        "free_dofs": result.n_free_dofs,
        "factor_nnz": result.factor_nnz,
        "factor_flops": result.factor_flops,
        "mass_kg": result.mass_kg,
        "strain_energy_J": result.strain_energy_j(),
        "cases": cases,
        "supports": result.supports,
        "point_loads": result.point_loads,
        "buckling": result.buckling.as_ref().map(|b| json!({
            "factors": b.factors, "converged": b.converged, "load_case": b.load_case, "subdivisions": b.subdivisions,
            "torsion": b.torsion, "dofs": b.n_dofs, "lanczos_steps": b.lanczos_steps})),
    })
}
