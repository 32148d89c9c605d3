//! Anderson acceleration of a fixed-point iteration `u <- G(u)` (Anderson 1965; applied to
//! local/global solvers by Peng, Deng, Zhang & Dong 2018, "Anderson Acceleration for Geometry
//! Optimization and Physics Simulation"). The caller keeps the energy safeguard: it accepts the
//! extrapolated point only when the energy decreases, otherwise takes the plain step and resets.

use nalgebra::{DMatrix, DVector};
use std::collections::VecDeque;

/// Type-II Anderson mixing over the last `depth` iterations.
pub(crate) struct Anderson {
    depth: usize,
    df: VecDeque<Vec<f64>>,
    dg: VecDeque<Vec<f64>>,
    last: Option<(Vec<f64>, Vec<f64>)>,
}

impl Anderson {
    /// An accelerator remembering `depth` differences.
    pub(crate) fn new(depth: usize) -> Self {
        Anderson { depth, df: VecDeque::new(), dg: VecDeque::new(), last: None }
    }

    /// Forgets the history (after a rejected extrapolation).
    pub(crate) fn reset(&mut self) {
        self.df.clear();
        self.dg.clear();
        self.last = None;
    }

    /// The next iterate from `u` and `g = G(u)`: `g - sum_j theta_j dg_j` with `theta` minimising
    /// `|f - sum_j theta_j df_j|`, `f = g - u`; just `g` without history.
    pub(crate) fn extrapolate(&mut self, u: &[f64], g: &[f64]) -> Vec<f64> {
        let f: Vec<f64> = g.iter().zip(u).map(|(a, b)| a - b).collect();
        if let Some((f_prev, g_prev)) = self.last.take() {
            self.df.push_back(f.iter().zip(&f_prev).map(|(a, b)| a - b).collect());
            self.dg.push_back(g.iter().zip(&g_prev).map(|(a, b)| a - b).collect());
            if self.df.len() > self.depth {
                self.df.pop_front();
                self.dg.pop_front();
            }
        }
        self.last = Some((f.clone(), g.to_vec()));
        let m = self.df.len();
        if m == 0 {
            return g.to_vec();
        }
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let mut normal = DMatrix::<f64>::zeros(m, m);
        let mut rhs = DVector::<f64>::zeros(m);
        for i in 0..m {
            for j in i..m {
                let v = dot(&self.df[i], &self.df[j]);
                normal[(i, j)] = v;
                normal[(j, i)] = v;
            }
            rhs[i] = dot(&self.df[i], &f);
        }
        // Tikhonov regularisation keeps nearly dependent differences solvable.
        let scale = (0..m).map(|i| normal[(i, i)]).fold(0.0, f64::max);
        if scale <= 0.0 {
            return g.to_vec();
        }
        for i in 0..m {
            normal[(i, i)] += 1e-10 * scale;
        }
        let Some(theta) = normal.cholesky().map(|c| c.solve(&rhs)) else {
            return g.to_vec();
        };
        let mut next = g.to_vec();
        for (j, dg) in self.dg.iter().enumerate() {
            for (x, d) in next.iter_mut().zip(dg) {
                *x -= theta[j] * d;
            }
        }
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accelerates_a_linear_contraction_to_its_fixed_point() {
        // G(u) = A u + b with a slow contraction: plain iteration needs hundreds of steps; Anderson
        // with depth >= dimension converges in a few.
        let g = |u: &[f64]| vec![0.99 * u[0] + 0.01 * u[1] + 1.0, 0.005 * u[0] + 0.98 * u[1] - 2.0];
        let mut aa = Anderson::new(3);
        let mut u = vec![0.0, 0.0];
        for _ in 0..8 {
            let gu = g(&u);
            u = aa.extrapolate(&u, &gu);
        }
        let gu = g(&u);
        assert!((gu[0] - u[0]).abs() + (gu[1] - u[1]).abs() < 1e-8, "{u:?}");
        aa.reset();
        assert_eq!(aa.extrapolate(&u, &gu), gu, "no history: the plain step");
    }
}
