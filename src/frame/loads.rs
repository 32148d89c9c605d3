//! Loads on a triangle-mesh grid: an area load lumped to the nodes, and point loads applied at
//! the nodes nearest to them; the text forms the CLI reads.

use super::model::NodalLoad;
use super::GridLoadCase;
use crate::error::{Error, Result};
use crate::mesh::{Point, TriMesh};
use serde::Serialize;

/// A load at a point of the grid, applied at the node nearest to it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointLoad {
    /// Where the load acts, model units.
    pub point: [f64; 3],
    /// `[Fx, Fy, Fz, Mx, My, Mz]`, N and N m, global axes.
    pub load: [f64; 6],
}

/// Where a [`PointLoad`] went.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlacedPointLoad {
    /// Its load case.
    pub case: usize,
    /// Its index among the case's point loads.
    pub index: usize,
    /// The node (mesh vertex) it acts on.
    pub node: u32,
    /// The requested point, model units.
    pub requested: [f64; 3],
    /// Distance from the point to the node, model units.
    pub snap_distance: f64,
}

/// Comma-separated numbers of a load text.
fn numbers(text: &str, what: &str, whole: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(|v| v.trim().parse::<f64>())
        .collect::<std::result::Result<Vec<_>, _>>()
        .map_err(|_| Error::invalid(what, format!("`{whole}`: `{text}` must be numbers separated by commas")))
}

impl PointLoad {
    /// Reads `X,Y,Z:FX,FY,FZ[,MX,MY,MZ]`: the point in model units, forces in kN and moments in
    /// kN m (global axes), e.g. `12,4.5,3:0,0,-10` for 10 kN downwards.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for another form or a non-finite number.
    pub fn parse(text: &str) -> Result<PointLoad> {
        let what = "point load";
        let (at, load) = text.split_once(':').ok_or_else(|| {
            Error::invalid(what, format!("`{text}`: expected X,Y,Z:FX,FY,FZ[,MX,MY,MZ] (model units; kN, kN m)"))
        })?;
        let (p, f) = (numbers(at, what, text)?, numbers(load, what, text)?);
        if p.len() != 3 || !(f.len() == 3 || f.len() == 6) {
            return Err(Error::invalid(
                what,
                format!("`{text}`: a point takes 3 coordinates and a load 3 forces or 6 components"),
            ));
        }
        if let Some(v) = p.iter().chain(&f).find(|v| !v.is_finite()) {
            return Err(Error::invalid(what, format!("`{text}`: {v} is not finite")));
        }
        let mut load = [0.0; 6];
        load.iter_mut().zip(&f).for_each(|(l, v)| *l = v * 1e3);
        Ok(PointLoad { point: [p[0], p[1], p[2]], load })
    }
}

impl GridLoadCase {
    /// Reads `NAME:Q[,plan][,self-weight]`: an area load `Q` kN/m2 (on the plan projection with
    /// `plan`), the members' self-weight with `self-weight`, e.g. `snow:0.8,plan` or
    /// `dead:0,self-weight`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for another form, an empty name or a non-finite load.
    pub fn parse(text: &str) -> Result<GridLoadCase> {
        let what = "load case";
        let (name, rest) = text.split_once(':').filter(|(n, _)| !n.trim().is_empty()).ok_or_else(|| {
            Error::invalid(what, format!("`{text}`: expected NAME:Q[,plan][,self-weight] (Q in kN/m2)"))
        })?;
        let mut parts = rest.split(',');
        let q = parts.next().unwrap_or("").trim();
        let area_load_kn_m2: f64 =
            q.parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| {
                Error::invalid(what, format!("`{text}`: the area load `{q}` must be a number in kN/m2"))
            })?;
        let mut case = GridLoadCase { name: name.trim().into(), area_load_kn_m2, ..Default::default() };
        for flag in parts {
            match flag.trim().to_ascii_lowercase().as_str() {
                "plan" => case.on_plan = true,
                "self-weight" | "selfweight" | "sw" => case.self_weight = true,
                other => {
                    return Err(Error::UnknownName {
                        kind: "load case flag".into(),
                        name: other.into(),
                        known: "plan, self-weight".into(),
                    })
                }
            }
        }
        Ok(case)
    }
}

/// The nearest node to `p` (the lower index on a tie) and its distance, model units.
fn nearest_node(mesh: &TriMesh, p: &Point) -> Option<(u32, f64)> {
    mesh.positions
        .iter()
        .enumerate()
        .map(|(i, q)| (i as u32, (q - p).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
}

/// Places the point loads of load case `case` on the nodes nearest to them: the nodal loads and
/// where each went. `tolerance` (model units) bounds the snap distance.
///
/// # Errors
/// [`Error::FrameLoad`] for a non-finite point or load, or a point farther than `tolerance` from
/// every node.
pub fn place_point_loads(
    mesh: &TriMesh,
    loads: &[PointLoad],
    case: usize,
    tolerance: f64,
) -> Result<(Vec<NodalLoad>, Vec<PlacedPointLoad>)> {
    let mut nodal = Vec::with_capacity(loads.len());
    let mut placed = Vec::with_capacity(loads.len());
    for (index, l) in loads.iter().enumerate() {
        let bad = |reason: String| Error::FrameLoad { case, index, reason };
        if !l.point.iter().chain(&l.load).all(|v| v.is_finite()) {
            return Err(bad("a point load's point or components are not finite".into()));
        }
        let p = Point::new(l.point[0], l.point[1], l.point[2]);
        let (node, d) = nearest_node(mesh, &p).ok_or_else(|| bad("the grid has no nodes".into()))?;
        if d > tolerance {
            return Err(bad(format!(
                "the point load at {:?} is {d:.4} model units from the nearest node ({node}), farther than the snap tolerance {tolerance:.4}",
                l.point
            )));
        }
        nodal.push(NodalLoad { node, load: l.load });
        placed.push(PlacedPointLoad { case, index, node, requested: l.point, snap_distance: d });
    }
    Ok((nodal, placed))
}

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

    #[test]
    fn point_loads_go_to_the_nearest_node_within_the_tolerance() {
        let mesh = TriMesh::from_flat(&[0., 0., 0., 2., 0., 0., 2., 1., 0., 0., 1., 0.], &[0, 1, 2, 0, 2, 3]).unwrap();
        let load = [0.0, 0.0, -1e4, 0.0, 0.0, 0.0];
        let loads = [PointLoad { point: [1.9, 0.8, 0.1], load }, PointLoad { point: [1.0, 0.5, 0.0], load }];
        let (nodal, placed) = place_point_loads(&mesh, &loads, 3, 1.2).unwrap();
        assert_eq!(nodal, vec![NodalLoad { node: 2, load }, NodalLoad { node: 0, load }]);
        // (1, 0.5) is as far from all four corners: the lowest index wins
        assert_eq!(
            placed[1],
            PlacedPointLoad { case: 3, index: 1, node: 0, requested: [1.0, 0.5, 0.0], snap_distance: 1.25f64.sqrt() }
        );
        assert!((placed[0].snap_distance - 0.06f64.sqrt()).abs() < 1e-15);
        // too far, and non-finite
        let far = [PointLoad { point: [5.0, 0.0, 0.0], load }];
        assert!(matches!(place_point_loads(&mesh, &far, 1, 1.2), Err(Error::FrameLoad { case: 1, index: 0, .. })));
        let nan = [loads[0], PointLoad { point: [0.0, f64::NAN, 0.0], load }];
        assert!(matches!(place_point_loads(&mesh, &nan, 0, 1.2), Err(Error::FrameLoad { index: 1, .. })));
        let inf = [PointLoad { point: [0.0; 3], load: [f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0] }];
        assert!(place_point_loads(&mesh, &inf, 0, 1.2).is_err());
    }

    #[test]
    fn load_texts_parse_with_units_and_reject_bad_forms() {
        let p = PointLoad::parse("12, 4.5,3:0,0,-10").unwrap();
        assert_eq!(p, PointLoad { point: [12.0, 4.5, 3.0], load: [0.0, 0.0, -1e4, 0.0, 0.0, 0.0] });
        let m = PointLoad::parse("0,0,0:1,2,3,4,5,6").unwrap();
        assert_eq!(m.load, [1e3, 2e3, 3e3, 4e3, 5e3, 6e3]);
        for bad in ["0,0,0", "0,0:1,2,3", "0,0,0:1,2", "0,0,0:1,2,3,4", "a,0,0:1,2,3", "0,0,0:nan,0,0", "0,0,inf:0,0,1"]
        {
            assert!(matches!(PointLoad::parse(bad), Err(Error::InvalidArgument { .. })), "{bad}");
        }
        let c = GridLoadCase::parse("snow: 0.8, plan").unwrap();
        assert_eq!((c.name.as_str(), c.area_load_kn_m2, c.on_plan, c.self_weight), ("snow", 0.8, true, false));
        let d = GridLoadCase::parse("dead:0,self-weight").unwrap();
        assert_eq!((d.area_load_kn_m2, d.on_plan, d.self_weight), (0.0, false, true));
        for bad in ["snow", ":1", "snow:", "snow:x", "snow:inf", "snow:1,,plan"] {
            assert!(GridLoadCase::parse(bad).is_err(), "{bad}");
        }
        assert!(matches!(GridLoadCase::parse("snow:1,wind"), Err(Error::UnknownName { .. })));
    }
}
