//! The explicit frame model: nodes (m), members, sections, materials, supports and load cases.
//! [`super::analyze`] builds one from a triangle mesh; tests and other front ends build it directly.

use super::element::{local_axes, Element};
use super::material::Material;
use super::section::{Section, SectionProperties};
use crate::error::{Error, Result};
use serde::Serialize;

/// Standard gravity, m/s2 (for self-weight).
pub(crate) const GRAVITY: f64 = 9.80665;

/// One member: a frame element between two nodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Member {
    /// End nodes i, j (indices into [`FrameModel::nodes`]).
    pub nodes: [u32; 2],
    /// Web reference vector (global, any length): lies in the local x-z plane (OpenSees `vecxz`).
    pub web: [f64; 3],
    /// Index into [`FrameModel::sections`].
    pub section: u32,
    /// Index into [`FrameModel::materials`].
    pub material: u32,
    /// Pin-ended bar (spherical hinges at both ends): axial stiffness only.
    pub truss: bool,
}

/// A support: which of the node's six global DOFs `[ux, uy, uz, rx, ry, rz]` are fixed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Support {
    /// The supported node.
    pub node: u32,
    /// `true` = restrained.
    pub fixed: [bool; 6],
}

impl Support {
    /// Translations fixed, rotations free.
    pub fn hinged(node: u32) -> Self {
        Support { node, fixed: [true, true, true, false, false, false] }
    }
    /// All six DOFs fixed.
    pub fn fixed(node: u32) -> Self {
        Support { node, fixed: [true; 6] }
    }
}

/// A load at a node in global axes: forces `[Fx, Fy, Fz]` in N, moments `[Mx, My, Mz]` in N m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NodalLoad {
    /// The loaded node.
    pub node: u32,
    /// `[Fx, Fy, Fz, Mx, My, Mz]`.
    pub load: [f64; 6],
}

/// A named set of nodal loads, analysed on its own.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadCase {
    /// Name for reports.
    pub name: String,
    /// The loads (several on one node add up).
    pub loads: Vec<NodalLoad>,
}

/// A rigid-jointed space frame in SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameModel {
    /// Node positions, m.
    pub nodes: Vec<[f64; 3]>,
    /// Members.
    pub members: Vec<Member>,
    /// Sections referenced by the members.
    pub sections: Vec<Section>,
    /// Materials referenced by the members.
    pub materials: Vec<Material>,
    /// Supports (at most one per node).
    pub supports: Vec<Support>,
    /// Load cases (at least one).
    pub load_cases: Vec<LoadCase>,
}

fn invalid(reason: String) -> Error {
    Error::FrameModelInvalid { reason }
}

impl FrameModel {
    /// Checks indices, finiteness, sections and materials, supports and loads.
    ///
    /// # Errors
    /// [`Error::FrameModelInvalid`], [`Error::FrameSection`], [`Error::FrameMaterial`],
    /// [`Error::FrameLoad`] or [`Error::DegenerateMember`].
    pub fn validate(&self) -> Result<()> {
        let nn = self.nodes.len();
        if nn == 0 || self.members.is_empty() {
            return Err(invalid(format!(
                "{nn} nodes and {} members: a frame needs at least one member",
                self.members.len()
            )));
        }
        if let Some(i) = self.nodes.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(invalid(format!("node {i} has a non-finite coordinate")));
        }
        for s in &self.sections {
            s.properties()?;
        }
        for m in &self.materials {
            m.validate()?;
        }
        for (i, m) in self.members.iter().enumerate() {
            if m.nodes.iter().any(|&n| n as usize >= nn) || m.nodes[0] == m.nodes[1] {
                return Err(invalid(format!(
                    "member {i} joins nodes {:?}; they must be two different nodes < {nn}",
                    m.nodes
                )));
            }
            if m.section as usize >= self.sections.len() || m.material as usize >= self.materials.len() {
                return Err(invalid(format!(
                    "member {i} uses section {} / material {}, but there are {} / {}",
                    m.section,
                    m.material,
                    self.sections.len(),
                    self.materials.len()
                )));
            }
        }
        let mut seen = vec![false; nn];
        for s in &self.supports {
            let n = s.node as usize;
            if n >= nn {
                return Err(invalid(format!("a support is at node {n}, but there are only {nn} nodes")));
            }
            if std::mem::replace(&mut seen[n], true) {
                return Err(invalid(format!("node {n} has two supports; merge them into one")));
            }
        }
        if self.load_cases.is_empty() {
            return Err(invalid("no load case: give at least one".into()));
        }
        for (c, case) in self.load_cases.iter().enumerate() {
            for (i, l) in case.loads.iter().enumerate() {
                if l.node as usize >= nn {
                    return Err(Error::FrameLoad {
                        case: c,
                        index: i,
                        reason: format!("node {} does not exist", l.node),
                    });
                }
                if !l.load.iter().all(|v| v.is_finite()) {
                    return Err(Error::FrameLoad {
                        case: c,
                        index: i,
                        reason: "a component is NaN or infinite".into(),
                    });
                }
            }
        }
        Ok(())
    }

    /// The section constants of every section.
    ///
    /// # Errors
    /// [`Error::FrameSection`].
    pub fn section_properties(&self) -> Result<Vec<SectionProperties>> {
        self.sections.iter().map(|s| s.properties()).collect()
    }

    /// The elements of the model (one per member), in member order.
    ///
    /// # Errors
    /// [`Error::DegenerateMember`] and section errors.
    pub fn elements(&self) -> Result<Vec<Element>> {
        let props = self.section_properties()?;
        self.members
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let [a, b] = m.nodes;
                let (axes, length) = local_axes(i, self.nodes[a as usize], self.nodes[b as usize], m.web)?;
                let mat = &self.materials[m.material as usize];
                Ok(Element::new(m.nodes, axes, length, &props[m.section as usize], mat.e, mat.g, m.truss))
            })
            .collect()
    }

    /// Member lengths, m.
    pub fn member_length(&self, member: usize) -> f64 {
        let [a, b] = self.members[member].nodes;
        super::element::norm(super::element::sub(self.nodes[b as usize], self.nodes[a as usize]))
    }

    /// Total member mass, kg (sum of rho A L).
    ///
    /// # Errors
    /// Section errors.
    pub fn mass_kg(&self) -> Result<f64> {
        let props = self.section_properties()?;
        Ok(self
            .members
            .iter()
            .enumerate()
            .map(|(i, m)| {
                props[m.section as usize].mass_per_m(self.materials[m.material as usize].rho) * self.member_length(i)
            })
            .sum())
    }

    /// Self-weight lumped to the member ends (half of `rho A L g` each, global -Z), as nodal loads.
    ///
    /// # Errors
    /// Section errors.
    pub fn self_weight_loads(&self) -> Result<Vec<NodalLoad>> {
        let props = self.section_properties()?;
        let mut w = vec![0.0; self.nodes.len()];
        for (i, m) in self.members.iter().enumerate() {
            let weight = props[m.section as usize].mass_per_m(self.materials[m.material as usize].rho)
                * self.member_length(i)
                * GRAVITY;
            for &n in &m.nodes {
                w[n as usize] += 0.5 * weight;
            }
        }
        Ok(w.iter()
            .enumerate()
            .filter(|(_, &v)| v > 0.0)
            .map(|(n, &v)| NodalLoad { node: n as u32, load: [0.0, 0.0, -v, 0.0, 0.0, 0.0] })
            .collect())
    }
}
