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
/// (`u32::MAX` for entries below the diagonal or on restrained DOFs), and a fill-reducing
/// ordering computed on the node graph (AMD on the nodes, each node's DOFs kept together).
///
/// Built in O(nnz) from node adjacency: with node-major equation numbers, column `c` (DOF `k` of
/// node `j`) holds the free DOFs of every neighbour `i < j` in ascending order, then those of `j`
/// up to `c`, so an entry's slot is `col_ptr[c] + offset of node i in column c + rank of its DOF`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Pattern {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
    slots: Vec<u32>,
    /// Fill-reducing permutation of the equations: `perm[new] = old`, `perm_inv[old] = new`.
    pub perm: Vec<usize>,
    pub perm_inv: Vec<usize>,
}

impl Pattern {
    pub fn new(dofs: &DofMap, elements: &[Element]) -> Self {
        let n = dofs.n_free;
        let nn = dofs.index.len() / 6;
        // upper node neighbours (i <= j) of every node j, as CSR, sorted, j itself last
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(2 * elements.len() + nn);
        for e in elements {
            let [a, b] = e.nodes;
            pairs.push((a.max(b), a.min(b)));
        }
        pairs.extend((0..nn as u32).map(|j| (j, j)));
        pairs.sort_unstable();
        pairs.dedup();
        let mut up_ptr = vec![0usize; nn + 1];
        for &(j, _) in &pairs {
            up_ptr[j as usize + 1] += 1;
        }
        for j in 0..nn {
            up_ptr[j + 1] += up_ptr[j];
        }
        let up_idx: Vec<u32> = pairs.iter().map(|p| p.1).collect();
        let nfree: Vec<usize> =
            (0..nn).map(|i| (0..6).filter(|&k| dofs.index[6 * i + k] != RESTRAINED).count()).collect();
        // offset of neighbour block t within each column of node j
        let mut up_off = vec![0usize; up_idx.len()];
        for j in 0..nn {
            let mut acc = 0;
            for t in up_ptr[j]..up_ptr[j + 1] {
                up_off[t] = acc;
                acc += nfree[up_idx[t] as usize];
            }
        }
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::new();
        for j in 0..nn {
            let diag = up_ptr[j + 1] - 1;
            for k in 0..6 {
                let c = dofs.index[6 * j + k];
                if c == RESTRAINED {
                    continue;
                }
                for &i in &up_idx[up_ptr[j]..diag] {
                    let i = i as usize;
                    row_idx.extend(
                        (0..6).map(|ki| dofs.index[6 * i + ki]).filter(|&r| r != RESTRAINED).map(|r| r as usize),
                    );
                }
                row_idx
                    .extend((0..=k).map(|ki| dofs.index[6 * j + ki]).filter(|&r| r != RESTRAINED).map(|r| r as usize));
                col_ptr[c as usize + 1] = row_idx.len();
            }
        }
        // rank[g]: free DOFs of g's node that come before DOF g (its row offset inside the node block).
        let rank: Vec<usize> =
            (0..6 * nn).map(|g| (0..g % 6).filter(|&k| dofs.index[6 * (g / 6) + k] != RESTRAINED).count()).collect();
        let mut slots = vec![u32::MAX; elements.len() * 144];
        for (e, el) in elements.iter().enumerate() {
            let d = dofs.element_dofs(el);
            // Position of node block (p, q) in column block q, for the four node pairs of the element
            // (only pairs with p <= q are stored: the upper triangle).
            let block = |p: u32, q: u32| -> Option<usize> {
                let list = &up_idx[up_ptr[q as usize]..up_ptr[q as usize + 1]];
                list.binary_search(&p).ok().map(|i| up_ptr[q as usize] + i)
            };
            let blocks = [
                [block(el.nodes[0], el.nodes[0]), block(el.nodes[0], el.nodes[1])],
                [block(el.nodes[1], el.nodes[0]), block(el.nodes[1], el.nodes[1])],
            ];
            for a in 0..12 {
                for b in 0..12 {
                    let (r, c) = (d[a], d[b]);
                    if r == RESTRAINED || c == RESTRAINED || r > c {
                        continue;
                    }
                    let p = el.nodes[a / 6] as usize;
                    let t = blocks[a / 6][b / 6].expect("neighbour in the pattern");
                    slots[e * 144 + a * 12 + b] = (col_ptr[c as usize] + up_off[t] + rank[6 * p + a % 6]) as u32;
                }
            }
        }
        let (perm, perm_inv) = node_ordering(dofs, nn, &up_ptr, &up_idx);
        Pattern { n, col_ptr, row_idx, slots, perm, perm_inv }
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
            let range = self.col_ptr[j]..self.col_ptr[j + 1];
            for (&i, &v) in self.row_idx[range.clone()].iter().zip(&values[range]) {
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

/// AMD (faer) on the node graph, expanded to the equations node by node.
fn node_ordering(dofs: &DofMap, nn: usize, up_ptr: &[usize], up_idx: &[u32]) -> (Vec<usize>, Vec<usize>) {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::amd;
    let row: Vec<usize> = up_idx.iter().map(|&i| i as usize).collect();
    let graph = faer::sparse::SymbolicSparseColMatRef::new_checked(nn, nn, up_ptr, None, &row);
    let (mut fwd, mut inv) = (vec![0usize; nn], vec![0usize; nn]);
    let mut mem = MemBuffer::new(amd::order_scratch::<usize>(nn, row.len()));
    let ordered = amd::order(&mut fwd, &mut inv, graph, amd::Control::default(), MemStack::new(&mut mem));
    if ordered.is_err() {
        // AMD only fails on allocation; the natural order is still a valid (slower) ordering
        fwd = (0..nn).collect();
    }
    let perm: Vec<usize> = fwd
        .iter()
        .flat_map(|&node| (0..6).map(move |k| dofs.index[6 * node + k]))
        .filter(|&i| i != RESTRAINED)
        .map(|i| i as usize)
        .collect();
    let mut perm_inv = vec![0; perm.len()];
    for (new, &old) in perm.iter().enumerate() {
        perm_inv[old] = new;
    }
    (perm, perm_inv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::element::local_axes;
    use crate::frame::section::Section;

    #[test]
    fn scatter_equals_dense_assembly_and_ordering_is_a_permutation() {
        let pos = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.2], [0.5, 1.0, 0.1], [1.5, 1.2, 0.0]];
        let p = Section::default().properties().unwrap();
        let elements: Vec<Element> = [[0u32, 1], [1, 2], [2, 0], [1, 3], [3, 2]]
            .iter()
            .map(|&[a, b]| {
                let (axes, l) = local_axes(0, pos[a as usize], pos[b as usize], [0.0, 0.0, 1.0]).unwrap();
                Element::new([a, b], axes, l, &p, 70e9, 27e9, false)
            })
            .collect();
        let supports = [Support::hinged(0), Support { node: 3, fixed: [false, true, false, false, false, true] }];
        let dofs = DofMap::new(4, &supports);
        assert_eq!(dofs.n_free, 24 - 3 - 2);
        let pattern = Pattern::new(&dofs, &elements);
        let values = pattern.assemble(elements.len(), |e| elements[e].global_stiffness());
        let n = dofs.n_free;
        let mut dense = vec![vec![0.0; n]; n];
        for e in &elements {
            let d = dofs.element_dofs(e);
            let k = e.global_stiffness();
            for a in 0..12 {
                for b in 0..12 {
                    if d[a] != RESTRAINED && d[b] != RESTRAINED {
                        dense[d[a] as usize][d[b] as usize] += k[a][b];
                    }
                }
            }
        }
        let mut from_pattern = vec![vec![0.0; n]; n];
        for j in 0..n {
            let rows = &pattern.row_idx[pattern.col_ptr[j]..pattern.col_ptr[j + 1]];
            assert!(rows.windows(2).all(|w| w[0] < w[1]) && *rows.last().unwrap() == j);
            for (off, &i) in rows.iter().enumerate() {
                from_pattern[i][j] = values[pattern.col_ptr[j] + off];
                from_pattern[j][i] = values[pattern.col_ptr[j] + off];
            }
        }
        for i in 0..n {
            for j in 0..n {
                assert!((dense[i][j] - from_pattern[i][j]).abs() <= 1e-9 * dense[i][i].abs(), "({i}, {j})");
            }
        }
        let mut seen = pattern.perm.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..n).collect::<Vec<_>>());
        assert!(pattern.perm.iter().enumerate().all(|(new, &old)| pattern.perm_inv[old] == new));
        // the symmetric product agrees with the dense one
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut y = vec![0.0; n];
        pattern.sym_mat_vec(&values, &x, &mut y);
        for i in 0..n {
            let d: f64 = (0..n).map(|j| dense[i][j] * x[j]).sum();
            assert!((y[i] - d).abs() <= 1e-9 * dense[i][i].abs());
        }
    }
}
