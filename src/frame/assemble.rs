//! Sparse assembly: DOF numbering (restrained DOFs eliminated), the upper-triangular CSC pattern of
//! the stiffness matrix built once per topology, and a slot map so that every later assembly is a
//! plain scatter of element matrices (no sorting).

use super::element::{Element, Mat12};
use super::model::Support;

/// Marker for a restrained DOF in [`DofMap::index`].
pub(crate) const RESTRAINED: u32 = u32::MAX;

/// Free-DOF numbering: node-major, six DOFs per node, restrained ones skipped.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct DofMap {
    /// Equation number of node DOF `6 n + k`, or [`RESTRAINED`].
    pub index: Vec<u32>,
    /// Number of free DOFs.
    pub n_free: usize,
}

impl DofMap {
    pub fn new(n_nodes: usize, supports: &[Support]) -> Self {
        let mut fixed = vec![false; 6 * n_nodes];
        for s in supports {
            for k in 0..6 {
                fixed[6 * s.node as usize + k] |= s.fixed[k];
            }
        }
        let mut next = 0u32;
        let index = fixed
            .iter()
            .map(|&f| {
                if f {
                    RESTRAINED
                } else {
                    next += 1;
                    next - 1
                }
            })
            .collect();
        DofMap { index, n_free: next as usize }
    }

    /// The 12 equation numbers of an element.
    pub fn element_dofs(&self, e: &Element) -> [u32; 12] {
        let mut d = [RESTRAINED; 12];
        for (end, &n) in e.nodes.iter().enumerate() {
            for k in 0..6 {
                d[6 * end + k] = self.index[6 * n as usize + k];
            }
        }
        d
    }
}

/// Upper-triangular CSC pattern with, per element, the value slot of each of its 144 entries
/// (`u32::MAX` for entries below the diagonal or on restrained DOFs).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Pattern {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
    slots: Vec<u32>,
}

impl Pattern {
    pub fn new(dofs: &DofMap, elements: &[Element]) -> Self {
        let n = dofs.n_free;
        // (col, row, element entry) for every kept entry, sorted by (col, row).
        let mut entries: Vec<(u32, u32, u32)> = Vec::with_capacity(elements.len() * 78 + n);
        for (e, el) in elements.iter().enumerate() {
            let d = dofs.element_dofs(el);
            for a in 0..12 {
                for b in 0..12 {
                    let (r, c) = (d[a], d[b]);
                    if r != RESTRAINED && c != RESTRAINED && r <= c {
                        entries.push((c, r, (e * 144 + a * 12 + b) as u32));
                    }
                }
            }
        }
        entries.sort_unstable();
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::new();
        let mut slots = vec![u32::MAX; elements.len() * 144];
        let mut last = (u32::MAX, u32::MAX);
        for &(c, r, entry) in &entries {
            if (c, r) != last {
                row_idx.push(r as usize);
                col_ptr[c as usize + 1] += 1;
                last = (c, r);
            }
            slots[entry as usize] = (row_idx.len() - 1) as u32;
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        Pattern { n, col_ptr, row_idx, slots }
    }

    /// Number of stored (upper-triangle) entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Sums the element matrices `matrix(e)` into the pattern's values.
    pub fn assemble(&self, n_elements: usize, mut matrix: impl FnMut(usize) -> Mat12) -> Vec<f64> {
        let mut values = vec![0.0; self.nnz()];
        for e in 0..n_elements {
            let k = matrix(e);
            let slots = &self.slots[e * 144..(e + 1) * 144];
            for a in 0..12 {
                for b in 0..12 {
                    let s = slots[a * 12 + b];
                    if s != u32::MAX {
                        values[s as usize] += k[a][b];
                    }
                }
            }
        }
        values
    }

    /// `y = A x` for the symmetric matrix whose upper triangle is `values`.
    pub fn sym_mat_vec(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..self.n {
            let xj = x[j];
            let mut acc = 0.0;
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.row_idx[p];
                let v = values[p];
                if i == j {
                    acc += v * xj;
                } else {
                    y[i] += v * xj;
                    acc += v * x[i];
                }
            }
            y[j] += acc;
        }
    }
}
