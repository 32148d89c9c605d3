//! Supports: placing them on a mesh (nearest boundary node, or `auto:N` by arc length along the outer
//! boundary) and checking that they stop every rigid-body motion of every connected part.

use super::model::{FrameModel, Support};
use crate::error::{Error, Result};
use crate::mesh::{Point, Topology, TriMesh};
use nalgebra::{Matrix6, SymmetricEigen};
use serde::Serialize;

/// Where the supports go on a mesh.
#[derive(Debug, Clone, PartialEq)]
pub enum SupportSpec {
    /// `N` nodes spread evenly by arc length along the outer boundary loop, starting at the loop's
    /// first vertex (its smallest index, see [`crate::mesh::Topology::boundary_loops`]).
    Auto(usize),
    /// The boundary nodes nearest to these points (model units).
    Points(Vec<Point>),
}

impl Default for SupportSpec {
    /// `auto:6` (the paper's six hinged supports).
    fn default() -> Self {
        SupportSpec::Auto(6)
    }
}

/// Hinged (translations fixed) or fixed (all six DOFs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SupportKind {
    /// Translations fixed, rotations free (DESIGN.md default).
    #[default]
    Hinged,
    /// All six DOFs fixed.
    Fixed,
}

impl SupportKind {
    /// The support of `node` of this kind.
    pub fn at(self, node: u32) -> Support {
        match self {
            SupportKind::Hinged => Support::hinged(node),
            SupportKind::Fixed => Support::fixed(node),
        }
    }

    /// Parses `hinged` / `pinned` or `fixed`.
    ///
    /// # Errors
    /// [`Error::UnknownName`].
    pub fn parse(text: &str) -> Result<Self> {
        match text.trim().to_ascii_lowercase().as_str() {
            "hinged" | "pinned" | "hinge" | "pin" => Ok(SupportKind::Hinged),
            "fixed" | "clamped" => Ok(SupportKind::Fixed),
            other => Err(Error::UnknownName {
                kind: "support kind".into(),
                name: other.into(),
                known: "hinged, fixed".into(),
            }),
        }
    }
}

impl SupportSpec {
    /// Parses `auto:N` or a point list `x,y,z;x,y,z;...` (model units).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `supports`.
    pub fn parse(text: &str) -> Result<Self> {
        let t = text.trim();
        if let Some(n) = t.strip_prefix("auto:") {
            let n: usize =
                n.trim().parse().map_err(|_| Error::invalid("supports", format!("`{t}`: auto:N needs a count")))?;
            return Ok(SupportSpec::Auto(n));
        }
        let points = t
            .split(';')
            .filter(|s| !s.trim().is_empty())
            .map(|p| {
                let c: Vec<f64> =
                    p.split(',').map(|v| v.trim().parse::<f64>()).collect::<std::result::Result<_, _>>().map_err(
                        |_| Error::invalid("supports", format!("`{p}`: expected x,y,z numbers (model units)")),
                    )?;
                if c.len() != 3 || !c.iter().all(|v| v.is_finite()) {
                    return Err(Error::invalid("supports", format!("`{p}`: expected three finite numbers x,y,z")));
                }
                Ok(Point::new(c[0], c[1], c[2]))
            })
            .collect::<Result<Vec<_>>>()?;
        if points.is_empty() {
            return Err(Error::invalid("supports", "give `auto:N` or points `x,y,z;x,y,z;...`"));
        }
        Ok(SupportSpec::Points(points))
    }
}

/// A support placed on the mesh.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlacedSupport {
    /// The mesh vertex (= frame node).
    pub node: u32,
    /// The requested point (model units); for `auto:N` the node itself.
    pub requested: [f64; 3],
    /// Distance from the requested point to the node, model units.
    pub snap_distance: f64,
}

/// Places supports on `mesh`'s boundary. `tolerance` (model units) bounds the snap distance of
/// given points.
///
/// # Errors
/// [`Error::SupportOffGrid`] when a point is farther than `tolerance` from every boundary node,
/// [`Error::SupportConflict`] when two points snap to one node, [`Error::TooFewSupports`] for
/// `auto:N` with N = 0 or more than the outer loop has nodes, mesh topology errors.
pub fn place_supports(mesh: &TriMesh, spec: &SupportSpec, tolerance: f64) -> Result<Vec<PlacedSupport>> {
    place_supports_with_topology(mesh, &mesh.topology()?, spec, tolerance)
}

/// [`place_supports`] with the mesh's [`Topology`] already built.
pub(crate) fn place_supports_with_topology(
    mesh: &TriMesh,
    topo: &Topology,
    spec: &SupportSpec,
    tolerance: f64,
) -> Result<Vec<PlacedSupport>> {
    let outer = topo.outer_loop(mesh).ok_or(Error::ClosedSurface)?;
    let placed = match spec {
        SupportSpec::Auto(n) => {
            let lp = &topo.boundary_loops[outer];
            if *n == 0 || *n > lp.len() {
                return Err(Error::TooFewSupports {
                    component: 0,
                    reason: format!("auto:{n} asks for {n} supports on an outer boundary of {} nodes", lp.len()),
                });
            }
            auto_on_loop(mesh, lp, *n)
        }
        SupportSpec::Points(points) => {
            let boundary: Vec<u32> = topo.boundary_loops.iter().flatten().copied().collect();
            let mut placed: Vec<PlacedSupport> = Vec::with_capacity(points.len());
            for (i, p) in points.iter().enumerate() {
                let (node, d) = boundary
                    .iter()
                    .map(|&v| (v, (mesh.positions[v as usize] - p).norm()))
                    .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
                    .ok_or(Error::ClosedSurface)?;
                if d.is_nan() || d > tolerance {
                    return Err(Error::SupportOffGrid { index: i, distance: d, tolerance });
                }
                if let Some(j) = placed.iter().position(|s| s.node == node) {
                    return Err(Error::SupportConflict { first: j, second: i, node });
                }
                placed.push(PlacedSupport { node, requested: [p.x, p.y, p.z], snap_distance: d });
            }
            placed
        }
    };
    Ok(placed)
}

/// `n` distinct loop vertices nearest (by arc length) to the targets `k P / n`.
fn auto_on_loop(mesh: &TriMesh, lp: &[u32], n: usize) -> Vec<PlacedSupport> {
    let m = lp.len();
    let mut s = vec![0.0; m + 1];
    for i in 0..m {
        let (a, b) = (lp[i] as usize, lp[(i + 1) % m] as usize);
        s[i + 1] = s[i] + (mesh.positions[b] - mesh.positions[a]).norm();
    }
    let perimeter = s[m];
    let mut taken = vec![false; m];
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let target = perimeter * k as f64 / n as f64;
        let dist = |i: usize| {
            let d = (s[i] - target).abs();
            d.min(perimeter - d)
        };
        let best = (0..m).filter(|&i| !taken[i]).min_by(|&a, &b| dist(a).total_cmp(&dist(b)).then(a.cmp(&b)));
        if let Some(i) = best {
            taken[i] = true;
            let p = mesh.positions[lp[i] as usize];
            out.push(PlacedSupport { node: lp[i], requested: [p.x, p.y, p.z], snap_distance: 0.0 });
        }
    }
    out
}

/// Checks that the supports of every connected part of `model` restrain all six rigid-body motions,
/// and that every node is connected to a member or fully restrained.
///
/// For each part the 6x6 Gram matrix `C^T C` of the rigid-body modes (3 translations, 3 rotations
/// about the part's centroid, lengths scaled by its size) restricted to the restrained DOFs must be
/// non-singular; its null vector says what can move.
///
/// # Errors
/// [`Error::TooFewSupports`], [`Error::CollinearSupports`] or [`Error::SingularFrame`].
pub fn check_rigid_body_restraint(model: &FrameModel) -> Result<()> {
    let nn = model.nodes.len();
    let (label, n_parts) = components(model);
    let mut support_of = vec![None; nn];
    for s in &model.supports {
        support_of[s.node as usize] = Some(s.fixed);
    }
    let mut connected = vec![false; nn];
    for m in &model.members {
        connected[m.nodes[0] as usize] = true;
        connected[m.nodes[1] as usize] = true;
    }
    for n in 0..nn {
        if !connected[n] && support_of[n] != Some([true; 6]) {
            return Err(Error::SingularFrame {
                node: n,
                dof: 0,
                reason: "no member connects it; remove the node or fix all six of its DOFs".into(),
            });
        }
    }
    for part in 0..n_parts {
        let nodes: Vec<usize> = (0..nn).filter(|&n| label[n] == part && connected[n]).collect();
        let mut c = [0.0; 3];
        for &n in &nodes {
            c.iter_mut().zip(&model.nodes[n]).for_each(|(a, b)| *a += b / nodes.len() as f64);
        }
        let size = nodes
            .iter()
            .map(|&n| super::element::norm(super::element::sub(model.nodes[n], c)))
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let mut gram = Matrix6::<f64>::zeros();
        let mut supported = Vec::new();
        for &n in &nodes {
            let Some(fixed) = support_of[n] else { continue };
            supported.push(n as u32);
            let r = super::element::scale(super::element::sub(model.nodes[n], c), 1.0 / size);
            for (dof, _) in fixed.iter().enumerate().filter(|(_, &f)| f) {
                // row of C: value of each rigid mode at this DOF
                let mut row = [0.0; 6];
                if dof < 3 {
                    row[dof] = 1.0;
                    for w in 0..3 {
                        let mut omega = [0.0; 3];
                        omega[w] = 1.0;
                        row[3 + w] = super::element::cross(omega, r)[dof];
                    }
                } else {
                    row[dof] = 1.0;
                }
                for i in 0..6 {
                    for j in 0..6 {
                        gram[(i, j)] += row[i] * row[j];
                    }
                }
            }
        }
        let eig = SymmetricEigen::new(gram);
        let (imin, &lmin) = eig.eigenvalues.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).unwrap();
        if lmin > 1e-9 * eig.eigenvalues.max().max(1.0) {
            continue;
        }
        let v = eig.eigenvectors.column(imin);
        let rot = (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]).sqrt();
        let restrained_translations = supported.len();
        if restrained_translations >= 2 && rot > 0.5 && collinear(model, &supported) {
            return Err(Error::CollinearSupports { nodes: supported });
        }
        let what = if rot > 0.5 {
            format!("it can rotate about axis ({:.3}, {:.3}, {:.3})", v[3] / rot, v[4] / rot, v[5] / rot)
        } else {
            "it can translate".to_string()
        };
        return Err(Error::TooFewSupports {
            component: part,
            reason: format!("{} supported node(s) {:?}: {what}", supported.len(), supported),
        });
    }
    Ok(())
}

/// Whether the nodes lie on one straight line (relative tolerance 1e-9 of their spread).
fn collinear(model: &FrameModel, nodes: &[u32]) -> bool {
    let p: Vec<[f64; 3]> = nodes.iter().map(|&n| model.nodes[n as usize]).collect();
    let (a, far) = (
        p[0],
        p.iter().copied().max_by(|x, y| {
            super::element::norm(super::element::sub(*x, p[0]))
                .total_cmp(&super::element::norm(super::element::sub(*y, p[0])))
        }),
    );
    let Some(b) = far else { return true };
    let d = super::element::sub(b, a);
    let len = super::element::norm(d);
    if len == 0.0 {
        return true;
    }
    p.iter().all(|q| super::element::norm(super::element::cross(d, super::element::sub(*q, a))) / len <= 1e-9 * len)
}

/// Connected components of the member graph (union-find), labels in order of first node.
fn components(model: &FrameModel) -> (Vec<usize>, usize) {
    let nn = model.nodes.len();
    let mut parent: Vec<usize> = (0..nn).collect();
    fn find(parent: &mut [usize], mut x: usize) -> usize {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    }
    for m in &model.members {
        let (a, b) = (find(&mut parent, m.nodes[0] as usize), find(&mut parent, m.nodes[1] as usize));
        if a != b {
            parent[a.max(b)] = a.min(b);
        }
    }
    let mut label = vec![usize::MAX; nn];
    let mut count = 0;
    for n in 0..nn {
        let r = find(&mut parent, n);
        if label[r] == usize::MAX {
            label[r] = count;
            count += 1;
        }
        label[n] = label[r];
    }
    (label, count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_support_specs() {
        assert_eq!(SupportSpec::parse("auto:6").unwrap(), SupportSpec::Auto(6));
        assert_eq!(
            SupportSpec::parse("0,0,0; 1,2,3").unwrap(),
            SupportSpec::Points(vec![Point::new(0.0, 0.0, 0.0), Point::new(1.0, 2.0, 3.0)])
        );
        assert!(SupportSpec::parse("auto:x").is_err());
        assert!(SupportSpec::parse("1,2").is_err());
        assert!(SupportSpec::parse("1,2,nan").is_err());
        assert!(SupportSpec::parse("").is_err());
        assert_eq!(SupportKind::parse("Fixed").unwrap(), SupportKind::Fixed);
        assert!(SupportKind::parse("roller").is_err());
    }
}
