//! Linear buckling: the lowest positive load factors `lambda` of `(K + lambda Kg) phi = 0`, `Kg`
//! from the static axial forces of one load case.
//!
//! Every beam member is subdivided into `subdivisions` elements (one cubic element per member
//! over-estimates the Euler load by about 20 %, two bring it within 0.5 %). Pin-ended bars are
//! not subdivided (their string stiffness is exact; an interior node would be a mechanism).
//!
//! The eigen-solver is Lanczos with full K-orthogonal reorthogonalisation on the operator
//! `K^-1 (-Kg)`, which is self-adjoint in the K inner product: its largest positive eigenvalues
//! `mu = 1 / lambda` are the wanted lowest positive buckling factors (Ericsson & Ruhe, *The spectral
//! transformation Lanczos method*, Math. Comp. 35 (1980); here with shift 0). Every step costs one
//! sparse Cholesky solve with the factor of K. Ritz pairs are accepted when the residual bound
//! `beta_m |s_m| <= 1e-7 |mu|` (the Ritz value is then accurate to about the square of that).

use super::assemble::{DofMap, Pattern, RESTRAINED};
use super::element::{Element, KgTorsion};
use super::model::FrameModel;
use super::solve::{dof_owners, CaseResult, Factor, PreparedFrame};
use crate::error::{Error, Result};
use nalgebra::{DMatrix, SymmetricEigen};
use serde::Serialize;

/// Buckling analysis settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BucklingOptions {
    /// Number of lowest positive buckling factors wanted (0 = no buckling analysis).
    pub modes: usize,
    /// Elements per member (>= 1; >= 2 recommended).
    pub subdivisions: usize,
    /// Treatment of the torsional term of Kg.
    pub torsion: KgTorsion,
    /// Index of the load case whose axial forces build Kg.
    pub case: usize,
}

impl Default for BucklingOptions {
    /// No buckling analysis; 2 subdivisions, torsional term omitted, first load case.
    fn default() -> Self {
        BucklingOptions { modes: 0, subdivisions: 2, torsion: KgTorsion::Omit, case: 0 }
    }
}

/// Buckling results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BucklingResult {
    /// Lowest positive load factors, ascending (fewer than requested when the load case has too
    /// few compressed members or Lanczos stopped first: see `converged`).
    pub factors: Vec<f64>,
    /// Mode shapes `[ux, uy, uz, rx, ry, rz]` at every node of the subdivided model, scaled to a
    /// largest translation of +1: first the model's nodes, then the `subdivisions - 1` interior
    /// nodes of each beam member in member order (from node i to node j).
    pub modes: Vec<Vec<[f64; 6]>>,
    /// Whether every requested mode converged.
    pub converged: bool,
    /// Elements per member used.
    pub subdivisions: usize,
    /// Torsional term treatment used.
    pub torsion: KgTorsion,
    /// Free DOFs of the subdivided model.
    pub n_dofs: usize,
    /// Lanczos steps taken (= sparse solves).
    pub lanczos_steps: usize,
}

/// The subdivided element set and its node count.
fn subdivide(model: &FrameModel, elements: &[Element], parts: usize) -> (Vec<Element>, Vec<usize>, usize) {
    let mut next = model.nodes.len() as u32;
    let mut out = Vec::with_capacity(elements.len() * parts);
    let mut owner = Vec::with_capacity(elements.len() * parts);
    for (m, e) in elements.iter().enumerate() {
        let k = if e.truss { 1 } else { parts };
        let mut prev = e.nodes[0];
        for s in 0..k {
            let end = if s + 1 == k {
                e.nodes[1]
            } else {
                next += 1;
                next - 1
            };
            out.push(Element { nodes: [prev, end], length: e.length / k as f64, ..*e });
            owner.push(m);
            prev = end;
        }
    }
    (out, owner, next as usize)
}

impl PreparedFrame {
    /// Linear buckling of `model` (the model this frame was prepared from) under the load case
    /// `static_result` (its axial forces build Kg).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for `subdivisions == 0`, singularity errors of the subdivided
    /// model, [`Error::BucklingNotConverged`] when no mode converged.
    pub fn buckling(
        &self,
        model: &FrameModel,
        static_result: &CaseResult,
        opts: &BucklingOptions,
    ) -> Result<BucklingResult> {
        if opts.subdivisions == 0 {
            return Err(Error::invalid("buckling subdivisions", "must be >= 1"));
        }
        let (elements, owner, n_nodes) = subdivide(model, &self.elements, opts.subdivisions);
        let axial: Vec<f64> = owner.iter().map(|&m| static_result.member_forces[m][6]).collect();
        let dofs = DofMap::new(n_nodes, &model.supports, &elements);
        let pattern = Pattern::new(&dofs, &elements);
        let k_values = pattern.assemble(elements.len(), |e| elements[e].global_stiffness());
        let factor = Factor::new(Factor::analyse(&pattern)?, &pattern, k_values, &dof_owners(&dofs))?;
        // G = -Kg
        let g_values = pattern.assemble(elements.len(), |e| {
            let mut kg = elements[e].global_geometric(axial[e], opts.torsion);
            kg.iter_mut().flatten().for_each(|v| *v = -*v);
            kg
        });
        let mut result = lanczos(&pattern, &g_values, &factor, opts.modes);
        let mut shapes = Vec::with_capacity(result.vectors.len());
        for v in &result.vectors {
            shapes.push(mode_shape(&dofs, v, n_nodes));
        }
        if opts.modes > 0 && result.mu.is_empty() && result.any_positive {
            return Err(Error::BucklingNotConverged { requested: opts.modes, steps: result.steps });
        }
        let factors: Vec<f64> = result.mu.iter().map(|m| 1.0 / m).collect();
        result.vectors.clear();
        Ok(BucklingResult {
            converged: factors.len() == opts.modes || !result.any_positive,
            factors,
            modes: shapes,
            subdivisions: opts.subdivisions,
            torsion: opts.torsion,
            n_dofs: dofs.n_free,
            lanczos_steps: result.steps,
        })
    }
}

fn mode_shape(dofs: &DofMap, v: &[f64], n_nodes: usize) -> Vec<[f64; 6]> {
    let mut shape = vec![[0.0; 6]; n_nodes];
    for (n, s) in shape.iter_mut().enumerate() {
        for (sk, &i) in s.iter_mut().zip(&dofs.index[6 * n..6 * n + 6]) {
            if i != RESTRAINED {
                *sk = v[i as usize];
            }
        }
    }
    let (mut big, mut sign) = (0.0, 1.0);
    for s in &shape {
        for &c in &s[..3] {
            if c.abs() > big {
                big = c.abs();
                sign = c.signum();
            }
        }
    }
    if big > 0.0 {
        for s in &mut shape {
            s.iter_mut().for_each(|c| *c *= sign / big);
        }
    }
    shape
}

struct Lanczos {
    /// Converged largest positive eigenvalues of K^-1 G, descending.
    mu: Vec<f64>,
    /// Their K-normalised eigenvectors.
    vectors: Vec<Vec<f64>>,
    steps: usize,
    /// Whether any positive eigenvalue was seen (false: no compression anywhere).
    any_positive: bool,
}

/// A deterministic start vector (xorshift; values in [-0.5, 0.5)).
fn start_vector(n: usize) -> Vec<f64> {
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn lanczos(pattern: &Pattern, g: &[f64], factor: &Factor, wanted: usize) -> Lanczos {
    let n = pattern.n;
    let mut out = Lanczos { mu: vec![], vectors: vec![], steps: 0, any_positive: false };
    if wanted == 0 || n == 0 {
        return out;
    }
    let m_max = n.min(40 + 12 * wanted);
    // Lanczos vectors q_i and their products K q_i (tracked, so that no K product is needed)
    let mut q: Vec<Vec<f64>> = Vec::with_capacity(m_max);
    let mut kq: Vec<Vec<f64>> = Vec::with_capacity(m_max);
    let (mut alpha, mut beta) = (Vec::<f64>::new(), Vec::<f64>::new());
    // q1 = K^-1 p / |.|_K
    let mut r = start_vector(n);
    let p = r.clone();
    factor.solve(&mut r);
    let b0 = dot(&r, &p).sqrt();
    q.push(r.iter().map(|v| v / b0).collect());
    kq.push(p.iter().map(|v| v / b0).collect());
    let mut gq = vec![0.0; n];
    let mut coef = Vec::with_capacity(m_max);
    loop {
        let j = q.len() - 1;
        pattern.sym_mat_vec(g, &q[j], &mut gq);
        let mut r = gq.clone();
        factor.solve(&mut r);
        let mut kr = gq.clone();
        out.steps += 1;
        alpha.push(dot(&q[j], &gq));
        // three-term recurrence, then full reorthogonalisation in the K inner product (classical
        // Gram-Schmidt; a second pass only when the first removed much, Kahan's "twice is enough")
        let a = alpha[j];
        r.iter_mut().zip(&q[j]).for_each(|(x, y)| *x -= a * y);
        kr.iter_mut().zip(&kq[j]).for_each(|(x, y)| *x -= a * y);
        if j > 0 {
            let bp = beta[j - 1];
            r.iter_mut().zip(&q[j - 1]).for_each(|(x, y)| *x -= bp * y);
            kr.iter_mut().zip(&kq[j - 1]).for_each(|(x, y)| *x -= bp * y);
        }
        for _ in 0..2 {
            let before = dot(&r, &kr);
            coef.clear();
            coef.extend(q.iter().map(|qi| dot(qi, &kr)));
            for ((qi, kqi), &c) in q.iter().zip(&kq).zip(&coef) {
                r.iter_mut().zip(qi).for_each(|(x, y)| *x -= c * y);
                kr.iter_mut().zip(kqi).for_each(|(x, y)| *x -= c * y);
            }
            if dot(&r, &kr) > 0.5 * before {
                break;
            }
        }
        let b = dot(&r, &kr).max(0.0).sqrt();
        let m = q.len();
        let breakdown = b.is_nan() || b <= 1e-12 * alpha.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let check = (m >= (2 * wanted + 10).min(m_max) && m % 2 == 0) || m == m_max || breakdown;
        if check {
            let mut t = DMatrix::<f64>::zeros(m, m);
            for i in 0..m {
                t[(i, i)] = alpha[i];
                if i + 1 < m {
                    t[(i, i + 1)] = beta[i];
                    t[(i + 1, i)] = beta[i];
                }
            }
            let eig = SymmetricEigen::new(t);
            let mut order: Vec<usize> = (0..m).collect();
            order.sort_by(|&a, &c| eig.eigenvalues[c].total_cmp(&eig.eigenvalues[a]).then(a.cmp(&c)));
            let scale = eig.eigenvalues.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(f64::MIN_POSITIVE);
            // round-off makes a tension-only Kg show tiny positive mu: ignore those below 1e-10 of the spectrum
            let positive: Vec<usize> = order.iter().copied().filter(|&i| eig.eigenvalues[i] > 1e-10 * scale).collect();
            out.any_positive = !positive.is_empty();
            let take: Vec<usize> = positive.iter().copied().take(wanted).collect();
            let converged: Vec<bool> = take
                .iter()
                .map(|&i| {
                    let mu = eig.eigenvalues[i];
                    breakdown || b * eig.eigenvectors[(m - 1, i)].abs() <= 1e-7 * mu
                })
                .collect();
            let exhausted = breakdown || m == m_max;
            let done = (take.len() == wanted && converged.iter().all(|&c| c)) || exhausted;
            if done {
                for (&i, &c) in take.iter().zip(&converged) {
                    if !c {
                        break;
                    }
                    let mut v = vec![0.0; n];
                    for (l, ql) in q.iter().enumerate() {
                        let s = eig.eigenvectors[(l, i)];
                        v.iter_mut().zip(ql).for_each(|(a, b)| *a += s * b);
                    }
                    out.mu.push(eig.eigenvalues[i]);
                    out.vectors.push(v);
                }
                return out;
            }
        }
        beta.push(b);
        r.iter_mut().for_each(|v| *v /= b);
        kr.iter_mut().for_each(|v| *v /= b);
        q.push(r);
        kq.push(kr);
    }
}
