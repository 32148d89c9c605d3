//! The symbolic Cholesky analysis of a frame's stiffness matrix, done on its node graph: the
//! supernodes of the factor `L` and their row structures, in the storage that
//! [`super::cholesky`] fills and [`super::trisolve`] reads (supernode `s` owns columns
//! `begin[s]..end[s]` and a column-major block, its dense diagonal triangle on top of its
//! pattern's rows).
//!
//! Every node's free DOFs are numbered together, and a node's DOFs couple densely to each other
//! and to every neighbour's, so the factor's structure is the node graph's structure with each
//! node blown up to its DOFs. The analysis therefore runs on the graph of the nodes (six times
//! fewer vertices than equations):
//! - the elimination tree by Liu's algorithm with path compression (J. W. H. Liu, *The role of
//!   elimination trees in sparse factorization*, SIAM J. Matrix Anal. Appl. 11 (1990));
//! - each node's column structure in `L` as the union of its later neighbours and its children's
//!   structures;
//! - fundamental supernodes: a node joins the previous one when it is that node's parent, its only
//!   child, and its structure is the previous one's less itself;
//! - relaxed amalgamation: a supernode is merged into its parent when the parent follows it in the
//!   order and the explicit zeros this adds stay below [`RELAX`]'s share for the merged width
//!   (wider dense blocks run faster; Ashcraft & Grimes, *The influence of relaxed supernode
//!   partitions on the multifrontal method*, ACM TOMS 15 (1989)).

use super::assemble::DofMap;

/// Relaxed amalgamation: a supernode and its parent merge when the merged block has at most
/// `.0` columns and at most the share `.1` of its stored entries are explicit zeros (the first
/// pair that allows it). The same thresholds as faer's defaults, which measured best for frames.
const RELAX: [(usize, f64); 4] = [(4, 1.0), (16, 0.8), (48, 0.1), (usize::MAX, 0.05)];

/// No parent.
const NONE: usize = usize::MAX;

/// A supernodal factor's structure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Supernodes {
    /// Equations.
    n: usize,
    /// First column of each supernode, then `n`.
    begin: Vec<usize>,
    /// Each supernode's pattern `row_idx[row_ptr[s]..row_ptr[s + 1]]`: the rows below its columns.
    row_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// Start of each supernode's block of values, then their total.
    val_ptr: Vec<usize>,
}

impl Supernodes {
    /// The factor structure of the stiffness matrix numbered by `dofs`.
    pub fn analyse(dofs: &DofMap) -> Self {
        Self::analyse_with(dofs, &RELAX)
    }

    /// [`Supernodes::analyse`] with the given relaxation thresholds (none: fundamental
    /// supernodes only).
    pub fn analyse_with(dofs: &DofMap, relax: &[(usize, f64)]) -> Self {
        let graph = dofs.elimination_graph();
        let m = graph.width.len();
        // elimination tree (Liu), with path compression through `ancestor`
        let (mut parent, mut ancestor) = (vec![NONE; m], vec![NONE; m]);
        for p in 0..m {
            for &q in graph.earlier(p) {
                let mut r = q;
                while ancestor[r] != NONE && ancestor[r] != p {
                    let next = ancestor[r];
                    ancestor[r] = p;
                    r = next;
                }
                if ancestor[r] == NONE {
                    ancestor[r] = p;
                    parent[r] = p;
                }
            }
        }
        let mut children = vec![Vec::new(); m];
        for (c, &p) in parent.iter().enumerate() {
            if p != NONE {
                children[p].push(c);
            }
        }
        // column structures: later neighbours and the children's structures (without the node)
        let (mut structure_ptr, mut structure) = (vec![0usize], Vec::new());
        let mut seen = vec![NONE; m];
        for p in 0..m {
            let start = structure.len();
            seen[p] = p;
            for &q in graph.later(p) {
                if seen[q] != p {
                    seen[q] = p;
                    structure.push(q);
                }
            }
            for &c in &children[p] {
                for i in structure_ptr[c]..structure_ptr[c + 1] {
                    let q = structure[i];
                    if seen[q] != p {
                        seen[q] = p;
                        structure.push(q);
                    }
                }
            }
            structure[start..].sort_unstable();
            structure_ptr.push(structure.len());
        }
        let rows_of =
            |p: usize| structure[structure_ptr[p]..structure_ptr[p + 1]].iter().map(|&q| graph.width[q]).sum();
        // fundamental supernodes as node ranges [first, last]
        let mut nodes: Vec<(usize, usize)> = Vec::new();
        for p in 0..m {
            let joins = p > 0
                && parent[p - 1] == p
                && children[p].len() == 1
                && structure_ptr[p] - structure_ptr[p - 1] == structure_ptr[p + 1] - structure_ptr[p] + 1;
            match nodes.last_mut() {
                Some(last) if joins => last.1 = p,
                _ => nodes.push((p, p)),
            }
        }
        // relaxed amalgamation, children first: (first node, last node, columns, zeros) per
        // supernode, a merged child folded into its parent's entry
        let columns = |(a, b): (usize, usize)| graph.width[a..=b].iter().sum::<usize>();
        let stored = |cols: usize, rows: usize| cols * (cols + 1) / 2 + cols * rows;
        let mut merged: Vec<(usize, usize, usize, usize)> = Vec::with_capacity(nodes.len());
        for &(a, b) in &nodes {
            let (cols, rows) = (columns((a, b)), rows_of(b));
            let mut current = (a, b, cols, 0usize);
            if let Some(&(ca, cb, c_cols, c_zeros)) = merged.last() {
                // the previous supernode is a child of this one and directly before it
                if parent[cb] == a {
                    let all = cols + c_cols;
                    let c_rows = rows_of(cb);
                    let zeros = c_zeros + stored(all, rows) - stored(c_cols, c_rows) - stored(cols, rows);
                    let limit = stored(all, rows) as f64;
                    if relax.iter().any(|&(width, share)| all <= width && zeros as f64 <= share * limit) {
                        merged.pop();
                        current = (ca, b, all, zeros);
                    }
                }
            }
            merged.push(current);
        }
        // blow the node ranges up to DOFs
        let mut out = Supernodes {
            n: dofs.n_free,
            begin: Vec::with_capacity(merged.len() + 1),
            row_ptr: vec![0],
            row_idx: Vec::new(),
            val_ptr: vec![0],
        };
        for &(a, b, cols, _) in &merged {
            out.begin.push(graph.first[a]);
            for &q in &structure[structure_ptr[b]..structure_ptr[b + 1]] {
                out.row_idx.extend(graph.first[q]..graph.first[q] + graph.width[q]);
            }
            out.row_ptr.push(out.row_idx.len());
            let rows = out.row_ptr[out.row_ptr.len() - 1] - out.row_ptr[out.row_ptr.len() - 2];
            out.val_ptr.push(out.val_ptr[out.val_ptr.len() - 1] + (cols + rows) * cols);
        }
        out.begin.push(dofs.n_free);
        out
    }

    /// Number of supernodes.
    pub fn n_supernodes(&self) -> usize {
        self.begin.len() - 1
    }

    /// Number of equations.
    pub fn nrows(&self) -> usize {
        self.n
    }

    /// First column of each supernode.
    pub fn supernode_begin(&self) -> &[usize] {
        &self.begin[..self.begin.len() - 1]
    }

    /// One past the last column of each supernode.
    pub fn supernode_end(&self) -> &[usize] {
        &self.begin[1..]
    }

    /// Where each supernode's pattern starts in [`Supernodes::row_idx`] (and the end).
    pub fn col_ptr_for_row_idx(&self) -> &[usize] {
        &self.row_ptr
    }

    /// The supernodes' patterns, one after the other.
    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    /// Where each supernode's block of values starts (and the end).
    pub fn col_ptr_for_val(&self) -> &[usize] {
        &self.val_ptr
    }

    /// Number of values of the factor.
    pub fn len_val(&self) -> usize {
        self.val_ptr[self.val_ptr.len() - 1]
    }

    /// The structure of one of faer's supernodal symbolic factorisations (tests build theirs on
    /// general matrices with it).
    #[cfg(test)]
    pub fn from_faer(s: &faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky<usize>) -> Self {
        let ns = s.n_supernodes();
        Supernodes {
            n: s.nrows(),
            begin: s.supernode_begin().iter().copied().chain([s.nrows()]).collect(),
            row_ptr: s.col_ptr_for_row_idx()[..=ns].to_vec(),
            row_idx: s.row_idx()[..s.col_ptr_for_row_idx()[ns]].to_vec(),
            val_ptr: s.col_ptr_for_val()[..=ns].to_vec(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::assemble::Pattern;
    use crate::frame::{build_frame_model, StructureOptions, SupportKind, SupportSpec};
    use faer::sparse::linalg::cholesky::{
        factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholeskyRaw, SymmetricOrdering,
    };
    use faer::sparse::linalg::{SupernodalThreshold, SymbolicSupernodalParams};
    use faer::sparse::SymbolicSparseColMatRef;
    use faer::Side;

    /// faer's supernodal symbolic factorisation of the full lower pattern (given as its upper
    /// transpose) with the given relaxation, as [`Supernodes`].
    fn faer_supernodes(pattern: &Pattern, relax: Option<&[(usize, f64)]>) -> Supernodes {
        let n = pattern.n;
        let mut columns = vec![Vec::new(); n];
        for j in 0..n {
            for &i in &pattern.row_idx[pattern.col_ptr[j]..pattern.col_ptr[j + 1]] {
                columns[i].push(j);
            }
        }
        let col_ptr: Vec<usize> = std::iter::once(0)
            .chain(columns.iter().scan(0, |t, c| {
                *t += c.len();
                Some(*t)
            }))
            .collect();
        let row_idx = columns.concat();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            supernodal_params: SymbolicSupernodalParams { relax },
            ..Default::default()
        };
        let symbolic = factorize_symbolic_cholesky(sym, Side::Upper, SymmetricOrdering::Identity, params).unwrap();
        let SymbolicCholeskyRaw::Supernodal(s) = symbolic.raw() else { panic!("forced supernodal") };
        Supernodes::from_faer(s)
    }

    /// The node-level analysis gives exactly faer's DOF-level supernodes and row structures, without
    /// relaxation and with the same relaxation thresholds, with hinged and with fixed supports
    /// (supernodes of 3- and 6-DOF nodes) on the case-study mesh and on a case-study design grid.
    #[test]
    fn node_level_analysis_equals_faers_on_the_full_pattern() {
        let s = crate::surfaces::builtin_cached("case-study").unwrap();
        let problem = crate::genome::GridProblem::from_json(
            include_str!("../../examples/case_study.json"),
            std::path::Path::new("."),
        )
        .unwrap();
        let grid = problem.decode(&[1900.0, 15.0, 0.1, -0.2]).unwrap().grid.mesh();
        for (mesh, kind) in
            [(&s.mesh, SupportKind::Hinged), (&s.mesh, SupportKind::Fixed), (&grid, SupportKind::Hinged)]
        {
            let opts = StructureOptions {
                model_unit_m: s.model_unit_m,
                supports: SupportSpec::Points(s.supports.clone()),
                support_kind: kind,
                ..Default::default()
            };
            let (model, _) = build_frame_model(mesh, &opts).unwrap();
            let elements = model.elements().unwrap();
            let dofs = DofMap::new(model.nodes.len(), &model.supports, &elements);
            let pattern = Pattern::new(&dofs, &elements);
            let fundamental = Supernodes::analyse_with(&dofs, &[]);
            assert_eq!(fundamental, faer_supernodes(&pattern, None));
            let relaxed = Supernodes::analyse(&dofs);
            assert_eq!(relaxed, faer_supernodes(&pattern, Some(&RELAX)));
            assert!(relaxed.n_supernodes() < fundamental.n_supernodes(), "relaxation merges");
            assert!(relaxed.len_val() > fundamental.len_val(), "with explicit zeros");
        }
    }
}
