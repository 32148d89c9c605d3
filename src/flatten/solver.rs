//! A sparse symmetric positive-definite solver: faer's Cholesky (LL^T) with an AMD ordering, run
//! sequentially (`Par::Seq`: faer's default parallelism is far slower on systems this small). The
//! matrix is factored once and [`SpdSolver::solve`] reuses the numeric factor for any number of right-hand sides.

use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, MatMut, Par, Side};

/// A factored SPD matrix given by its upper-triangle entries (duplicates are summed).
pub(crate) struct SpdSolver {
    n: usize,
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    buffer: MemBuffer,
}

impl SpdSolver {
    /// Analyses and factors the `n x n` matrix whose upper triangle (`row <= col`) is `entries`.
    ///
    /// # Errors
    /// [`Error::FlattenFailed`] when the matrix is not numerically positive definite.
    pub(crate) fn new(n: usize, entries: &[Triplet<usize, usize, f64>], what: &str) -> Result<Self> {
        let matrix = assemble(n, entries, what)?;
        let symbolic =
            factorize_symbolic_cholesky(matrix.symbolic(), Side::Upper, Default::default(), Default::default())
                .map_err(|e| failed(what, &format!("{e:?}")))?;
        let buffer = MemBuffer::new(StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(2, Par::Seq),
        ]));
        let mut solver = SpdSolver { n, values: vec![0.0; symbolic.len_val()], symbolic, buffer };
        solver.factor(&matrix, what)?;
        Ok(solver)
    }

    fn factor(&mut self, matrix: &SparseColMat<usize, f64>, what: &str) -> Result<()> {
        self.symbolic
            .factorize_numeric_llt::<f64>(
                &mut self.values,
                matrix.as_ref(),
                Side::Upper,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut self.buffer),
                Default::default(),
            )
            .map_err(|e| failed(what, &format!("not positive definite ({e:?})")))?;
        Ok(())
    }

    /// Solves in place for `rhs.len() / n` right-hand sides stored column after column.
    pub(crate) fn solve(&mut self, rhs: &mut [f64]) {
        let k = rhs.len() / self.n;
        debug_assert_eq!(k * self.n, rhs.len());
        let mut stack_buffer;
        let stack = if k <= 2 {
            MemStack::new(&mut self.buffer)
        } else {
            stack_buffer = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(k, Par::Seq));
            MemStack::new(&mut stack_buffer)
        };
        let rhs = MatMut::from_column_major_slice_mut(rhs, self.n, k);
        LltRef::<usize, f64>::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            stack,
        );
    }
}

fn assemble(n: usize, entries: &[Triplet<usize, usize, f64>], what: &str) -> Result<SparseColMat<usize, f64>> {
    SparseColMat::try_new_from_triplets(n, n, entries).map_err(|e| failed(what, &format!("{e:?}")))
}

fn failed(what: &str, reason: &str) -> Error {
    Error::FlattenFailed { reason: format!("the {what} system could not be factored: {reason}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_small_spd_system_with_two_right_hand_sides() {
        // [[4, 1], [1, 3]] x = [1, 2] -> x = [1/11, 7/11]; duplicates on the diagonal are summed.
        let entries =
            [Triplet::new(0, 0, 2.0), Triplet::new(0, 0, 2.0), Triplet::new(0, 1, 1.0), Triplet::new(1, 1, 3.0)];
        let mut s = SpdSolver::new(2, &entries, "test").unwrap();
        let mut b = [1.0, 2.0, 2.0, 4.0];
        s.solve(&mut b);
        assert!((b[0] - 1.0 / 11.0).abs() < 1e-15 && (b[1] - 7.0 / 11.0).abs() < 1e-15);
        assert!((b[2] - 2.0 / 11.0).abs() < 1e-15 && (b[3] - 14.0 / 11.0).abs() < 1e-15);
    }

    #[test]
    fn indefinite_matrix_is_an_error_not_a_panic() {
        let entries = [Triplet::new(0, 0, 1.0), Triplet::new(0, 1, 2.0), Triplet::new(1, 1, 1.0)];
        assert!(matches!(SpdSolver::new(2, &entries, "test"), Err(Error::FlattenFailed { .. })));
    }
}
