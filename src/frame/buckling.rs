//! Linear buckling: the lowest positive load factors `lambda` of `(K + lambda Kg) phi = 0`, `Kg`
//! from the static axial forces of one load case.
//!
//! Every beam member is subdivided into `subdivisions` elements (one cubic element per member
//! over-estimates the Euler load by about 20 %, two bring it within 0.5 %). Pin-ended bars are
//! not subdivided (their string stiffness is exact; an interior node would be a mechanism).
//!
//! The eigen-solver is Lanczos with full reorthogonalisation on the symmetric operator
//! `W^-1 (-Kg) W^-T`, where `K = W W^T` is the Cholesky-like factorisation of the subdivided
//! stiffness: its largest positive eigenvalues `mu = 1 / lambda` are the wanted lowest positive
//! buckling factors, and the mode shapes are `phi = W^-T x` (the spectral transformation of
//! Ericsson & Ruhe, *The spectral transformation Lanczos method*, Math. Comp. 35 (1980), here with
//! shift 0, in the symmetric form that needs no K inner products). Every step applies `W^-T`, an
//! element-by-element Kg product and `W^-1`; the interior nodes of the subdivided members are
//! eliminated onto the static analysis's factor (see `Subdivided`), so no second factorisation is
//! made. Ritz pairs are accepted when the residual bound `beta_m |s_m| <= 1e-5 |mu|`: by the
//! Kato-Temple inequality the Ritz value's error is at most the residual squared over the gap to
//! the rest of the spectrum, so the factors are accurate to about 1e-10 |mu| / (relative gap); on
//! the case study they agree with a 1e-7 acceptance to 2e-11 in 36 instead of 42 steps.

use super::assemble::{DofMap, RESTRAINED};
use super::element::{Element, KgTorsion};
use super::model::FrameModel;
use super::solve::{CaseResult, PreparedFrame};
use crate::error::{Error, Result};
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use nalgebra::{DMatrix, SymmetricEigen};
use serde::Serialize;

/// Largest accepted [`BucklingOptions::subdivisions`]: each member's interior block
/// (`6 (s - 1)` square) is kept dense, so the memory grows with `s^2` per member, and the Euler load
/// has converged long before.
pub(crate) const MAX_SUBDIVISIONS: usize = 8;

/// Buckling analysis settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BucklingOptions {
    /// Number of lowest positive buckling factors wanted (0 = no buckling analysis).
    pub modes: usize,
    /// Elements per member, 1 to 8 (2 recommended: within 0.5 % of the Euler load).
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

/// The subdivided model seen from the prepared (unsubdivided) one.
///
/// Each beam member of length `L` becomes a chain of `s` identical elements of length `L / s`
/// with `s - 1` interior nodes. The interior DOFs of a member couple only to each other and to its
/// two end nodes. With the end DOFs first, `K_mm` a member's interior block (`L_m L_m^T`) and
/// `K_me` its coupling to the end DOFs, the subdivided stiffness factors as `K = W W^T` with
/// `W = [[L_S, K_em K_mm^-1 L_m], [0, L_m]]`, where `S = L_S L_S^T = K_ee - K_em K_mm^-1 K_me` is
/// the Schur complement. `S` is exactly the unsubdivided stiffness: cubic Hermite elements
/// reproduce the homogeneous Euler-Bernoulli solution, so condensing the interior nodes of a chain
/// gives back the single element (static condensation, McGuire, Gallagher & Ziemian, *Matrix
/// Structural Analysis*, 2nd ed., sec. 6.3). `L_S` is therefore the static analysis's factor.
struct Subdivided<'a> {
    frame: &'a PreparedFrame,
    /// Elements per beam member.
    parts: usize,
    /// Free DOFs of the unsubdivided model (the interior DOFs follow them).
    n_end: usize,
    /// Every member, in member order.
    members: Vec<MemberChain>,
    /// Number of chains (beam members when `parts >= 2`).
    n_chains: usize,
    /// `L_m^-1` then `K_mm^-1` (each `6 (s - 1)` square, row major) of every chain, contiguous.
    chain_matrices: Vec<f64>,
}

/// One member of the subdivided model.
struct MemberChain {
    /// One of its identical sub-elements (the member itself when it is not subdivided).
    sub: Element,
    /// Axial force of the static load case (N, tension positive).
    axial: f64,
    /// Equation numbers of the member's end nodes (`RESTRAINED` for supported DOFs).
    ends: [u32; 12],
    /// The interior chain of a subdivided beam member.
    chain: Option<Chain>,
}

struct Chain {
    /// Coupling block `B` (rows: the first node of a sub-element, columns: the second), row major.
    b: [[f64; 6]; 6],
    /// First interior equation.
    first: usize,
    /// Offset of its `L_m^-1` in `Subdivided::chain_matrices` (`K_mm^-1` follows).
    matrices: usize,
}

impl<'a> Subdivided<'a> {
    fn new(frame: &'a PreparedFrame, axial: &[f64], parts: usize) -> Result<Self> {
        let n_end = frame.dofs.n_free;
        let m = 6 * (parts - 1);
        let mut members = Vec::with_capacity(frame.elements.len());
        let mut chain_matrices = Vec::new();
        let mut n_chains = 0;
        for (e, &n_axial) in frame.elements.iter().zip(axial) {
            let ends = frame.dofs.element_dofs(e);
            if e.truss || parts == 1 {
                members.push(MemberChain { sub: *e, axial: n_axial, ends, chain: None });
                continue;
            }
            let sub = Element { length: e.length / parts as f64, ..*e };
            let k = sub.global_stiffness();
            // K_mm: block tridiagonal, diagonal C + A, off-diagonal B (node t, node t + 1)
            let mut kmm = vec![0.0; m * m];
            for t in 0..parts - 1 {
                for r in 0..6 {
                    for c in 0..6 {
                        kmm[(6 * t + c) * m + 6 * t + r] = k[6 + r][6 + c] + k[r][c];
                        if t + 1 < parts - 1 {
                            kmm[(6 * t + 6 + c) * m + 6 * t + r] = k[r][6 + c];
                            kmm[(6 * t + c) * m + 6 * t + 6 + r] = k[6 + r][c];
                        }
                    }
                }
            }
            let (linv, inv) = chain_factors(kmm, m).ok_or(Error::SingularFrame {
                node: e.nodes[0] as usize,
                dof: 0,
                reason: "a subdivided member's interior stiffness is not positive definite".into(),
            })?;
            let b: [[f64; 6]; 6] = std::array::from_fn(|r| std::array::from_fn(|c| k[r][6 + c]));
            let chain = Chain { b, first: n_end + n_chains * m, matrices: chain_matrices.len() };
            chain_matrices.extend(linv);
            chain_matrices.extend(inv);
            members.push(MemberChain { sub, axial: n_axial, ends, chain: Some(chain) });
            n_chains += 1;
        }
        Ok(Subdivided { frame, parts, n_end, members, n_chains, chain_matrices })
    }

    fn n(&self) -> usize {
        self.n_end + self.n_chains * self.interior_len()
    }

    /// DOFs of one chain's interior nodes.
    fn interior_len(&self) -> usize {
        6 * (self.parts - 1)
    }

    /// `(L_m^-1, K_mm^-1)` of a chain.
    fn chain_factors(&self, ch: &Chain) -> (&[f64], &[f64]) {
        let mm = self.interior_len().pow(2);
        self.chain_matrices[ch.matrices..ch.matrices + 2 * mm].split_at(mm)
    }

    /// The interior rows of `W^-T x`: `out = L_m^-T x_m - K_mm^-1 K_me u`, with `u` the chain's end
    /// values of `W^-T x` (already solved) and `x_m` its interior values of `x`. `w` is scratch of
    /// the interior length.
    fn interior_of_w_inv_t(&self, ch: &Chain, u: &[f64; 12], xm: &[f64], w: &mut [f64], out: &mut [f64]) {
        let m = self.interior_len();
        let (linv, inv) = self.chain_factors(ch);
        // K_me u: first interior node B^T u_i, last B u_j (the same node when m = 6)
        w.iter_mut().for_each(|v| *v = 0.0);
        for r in 0..6 {
            let (mut wi, mut wj) = (0.0, 0.0);
            for c in 0..6 {
                wi += ch.b[c][r] * u[c];
                wj += ch.b[r][c] * u[6 + c];
            }
            w[r] += wi;
            w[m - 6 + r] += wj;
        }
        mat_t_vec_into(linv, m, xm, out);
        mat_vec_sub(inv, m, w, out);
    }

    /// The interior rows of `W^-1 z`, `out = L_m^-1 z_m`, and the chain's share of its end rows
    /// before the static solve: `z_e -= K_em K_mm^-1 z_m`. `t` is scratch of the interior length.
    fn condense_interior(
        &self,
        ch: &Chain,
        ends: &[u32; 12],
        zm: &[f64],
        ze: &mut [f64],
        t: &mut [f64],
        out: &mut [f64],
    ) {
        let m = self.interior_len();
        let (linv, inv) = self.chain_factors(ch);
        mat_vec_into(inv, m, zm, t);
        // K_em t: end i gets B t_first, end j gets B^T t_last
        for r in 0..6 {
            let (mut fi, mut fj) = (0.0, 0.0);
            for c in 0..6 {
                fi += ch.b[r][c] * t[c];
                fj += ch.b[c][r] * t[m - 6 + c];
            }
            if ends[r] != RESTRAINED {
                ze[ends[r] as usize] -= fi;
            }
            if ends[6 + r] != RESTRAINED {
                ze[ends[6 + r] as usize] -= fj;
            }
        }
        mat_vec_into(linv, m, zm, out);
    }

    /// `z = W^-1 z` in place: `z_m <- L_m^-1 z_m`, `z_e <- L_S^-1 (z_e - K_em K_mm^-1 z_m)`.
    fn w_inv(&self, z: &mut [f64]) {
        let m = self.interior_len();
        let (ze, zm) = z.split_at_mut(self.n_end);
        let (mut copy, mut t) = (vec![0.0; m], vec![0.0; m]);
        for (ch, mem) in self.members.iter().filter_map(|mem| Some((mem.chain.as_ref()?, mem))) {
            let y = &mut zm[ch.first - self.n_end..ch.first - self.n_end + m];
            copy.copy_from_slice(y);
            self.condense_interior(ch, &mem.ends, &copy, ze, &mut t, y);
        }
        self.frame.factor.half_solve(ze);
    }

    /// `x = W^-T x` in place: `x_e <- L_S^-T x_e`, `x_m <- L_m^-T x_m - K_mm^-1 K_me x_e`.
    fn w_inv_t(&self, x: &mut [f64]) {
        let m = self.interior_len();
        let (xe, xm) = x.split_at_mut(self.n_end);
        self.frame.factor.half_solve_transpose(xe);
        let (mut copy, mut w) = (vec![0.0; m], vec![0.0; m]);
        for (ch, mem) in self.members.iter().filter_map(|mem| Some((mem.chain.as_ref()?, mem))) {
            let u = gather(xe, &mem.ends);
            let y = &mut xm[ch.first - self.n_end..ch.first - self.n_end + m];
            copy.copy_from_slice(y);
            self.interior_of_w_inv_t(ch, &u, &copy, &mut w, y);
        }
    }

    /// The Lanczos operator `y = W^-1 G W^-T x` with `G = -Kg`, in one pass over the members
    /// between the two static half solves: per member the interior rows of `W^-T x`, the
    /// element-by-element `G` product along its chain and the interior rows of `W^-1` (each member's
    /// interior rows of `G W^-T x` come from its own sub-elements only).
    fn apply(&self, torsion: KgTorsion, x: &[f64], y: &mut [f64], scratch: &mut Scratch) {
        let Scratch { ends: ve, nodes, forces, interior } = scratch;
        ve.copy_from_slice(&x[..self.n_end]);
        self.frame.factor.half_solve_transpose(ve);
        let m = self.interior_len();
        let (ye, ym) = y.split_at_mut(self.n_end);
        ye.iter_mut().for_each(|v| *v = 0.0);
        for mem in &self.members {
            let u = gather(ve, &mem.ends);
            // node displacements of W^-T x along the chain: end i, interior nodes, end j
            let n_nodes = 6 * if mem.chain.is_some() { self.parts + 1 } else { 2 };
            let (disp, g) = (&mut nodes[..n_nodes], &mut forces[..n_nodes]);
            disp[..6].copy_from_slice(&u[..6]);
            disp[n_nodes - 6..].copy_from_slice(&u[6..]);
            if let Some(ch) = &mem.chain {
                let xm = &x[ch.first..ch.first + m];
                self.interior_of_w_inv_t(ch, &u, xm, interior, &mut disp[6..6 + m]);
            }
            chain_g_product(&mem.sub, mem.axial, torsion, disp, g);
            for q in 0..6 {
                if mem.ends[q] != RESTRAINED {
                    ye[mem.ends[q] as usize] += g[q];
                }
                if mem.ends[6 + q] != RESTRAINED {
                    ye[mem.ends[6 + q] as usize] += g[n_nodes - 6 + q];
                }
            }
            if let Some(ch) = &mem.chain {
                let out = &mut ym[ch.first - self.n_end..ch.first - self.n_end + m];
                self.condense_interior(ch, &mem.ends, &g[6..6 + m], ye, interior, out);
            }
        }
        self.frame.factor.half_solve(ye);
    }
}

/// Work vectors of [`Subdivided::apply`], allocated once per analysis.
struct Scratch {
    /// End DOFs.
    ends: Vec<f64>,
    /// Node displacements along one chain.
    nodes: Vec<f64>,
    /// Node forces along one chain.
    forces: Vec<f64>,
    /// One chain's interior DOFs.
    interior: Vec<f64>,
}

impl Scratch {
    fn new(sub: &Subdivided) -> Self {
        let chain = 6 * (sub.parts + 1);
        Scratch {
            ends: vec![0.0; sub.n_end],
            nodes: vec![0.0; chain],
            forces: vec![0.0; chain],
            interior: vec![0.0; sub.interior_len()],
        }
    }
}

/// A member's end values of `v` (0 for restrained DOFs).
fn gather(v: &[f64], ends: &[u32; 12]) -> [f64; 12] {
    std::array::from_fn(|q| if ends[q] == RESTRAINED { 0.0 } else { v[ends[q] as usize] })
}

/// `G = -Kg` applied along a chain of identical sub-elements `sub` (all with the member's axes):
/// `disp` are the global displacements of its nodes (6 per node: end i, interior nodes, end j),
/// `forces` (same length) receives the global nodal forces. Each node is rotated to local axes and
/// back once, not once per sub-element.
fn chain_g_product(sub: &Element, axial: f64, torsion: KgTorsion, disp: &mut [f64], forces: &mut [f64]) {
    let [ax, ay, az] = sub.axes;
    for v in disp.chunks_exact_mut(3) {
        let g = [v[0], v[1], v[2]];
        v[0] = ax[0] * g[0] + ax[1] * g[1] + ax[2] * g[2];
        v[1] = ay[0] * g[0] + ay[1] * g[1] + ay[2] * g[2];
        v[2] = az[0] * g[0] + az[1] * g[1] + az[2] * g[2];
    }
    forces.iter_mut().for_each(|f| *f = 0.0);
    for t in 0..disp.len() / 6 - 1 {
        let d: &[f64; 12] = disp[6 * t..6 * t + 12].try_into().expect("12 entries");
        let f = sub.local_geometric_product(axial, torsion, d);
        forces[6 * t..6 * t + 12].iter_mut().zip(&f).for_each(|(a, b)| *a -= b);
    }
    for v in forces.chunks_exact_mut(3) {
        let l = [v[0], v[1], v[2]];
        for c in 0..3 {
            v[c] = ax[c] * l[0] + ay[c] * l[1] + az[c] * l[2];
        }
    }
}

/// `(L^-1, A^-1)` for a symmetric positive definite `m x m` matrix `A = L L^T` (column major in,
/// both row major out, by nalgebra's Cholesky); `None` when `A` is not positive definite.
fn chain_factors(a: Vec<f64>, m: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    let cholesky = DMatrix::from_vec(m, m, a).cholesky()?;
    let linv = cholesky.l().solve_lower_triangular(&DMatrix::identity(m, m))?;
    if !linv.iter().all(|v| v.is_finite()) {
        return None;
    }
    let inv = linv.transpose() * &linv;
    // nalgebra stores column major: the transpose's storage is the row-major layout
    Some((linv.transpose().as_slice().to_vec(), inv.transpose().as_slice().to_vec()))
}

/// `y = M x` for a row-major `m x m` matrix (unrolled for the two-element chains, `m = 6`).
fn mat_vec_into(mat: &[f64], m: usize, x: &[f64], y: &mut [f64]) {
    if m == 6 {
        mat_vec_fixed::<6>(mat, x, y);
    } else {
        for (yi, row) in y.iter_mut().zip(mat.chunks_exact(m)) {
            *yi = row.iter().zip(x).map(|(a, b)| a * b).sum();
        }
    }
}

/// `y = M^T x` for a row-major `m x m` matrix.
fn mat_t_vec_into(mat: &[f64], m: usize, x: &[f64], y: &mut [f64]) {
    y.iter_mut().for_each(|v| *v = 0.0);
    for (row, &xr) in mat.chunks_exact(m).zip(x) {
        y.iter_mut().zip(row).for_each(|(yi, a)| *yi += a * xr);
    }
}

/// `y -= M x` for a row-major `m x m` matrix.
fn mat_vec_sub(mat: &[f64], m: usize, x: &[f64], y: &mut [f64]) {
    for (yi, row) in y.iter_mut().zip(mat.chunks_exact(m)) {
        *yi -= row.iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
    }
}

fn mat_vec_fixed<const M: usize>(mat: &[f64], x: &[f64], y: &mut [f64]) {
    let (x, y): (&[f64; M], &mut [f64; M]) = (x.try_into().expect("M entries"), y.try_into().expect("M entries"));
    for (yi, row) in y.iter_mut().zip(mat.chunks_exact(M)) {
        let row: &[f64; M] = row.try_into().expect("M entries");
        *yi = row.iter().zip(x).map(|(a, b)| a * b).sum();
    }
}

impl PreparedFrame {
    /// Linear buckling of `model` (the model this frame was prepared from) under the load case
    /// `static_result` (its axial forces build Kg).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for `subdivisions` outside 1..=8, singularity errors of the subdivided
    /// model, [`Error::BucklingNotConverged`] when no mode converged.
    pub fn buckling(
        &self,
        model: &FrameModel,
        static_result: &CaseResult,
        opts: &BucklingOptions,
    ) -> Result<BucklingResult> {
        if opts.subdivisions == 0 || opts.subdivisions > MAX_SUBDIVISIONS {
            return Err(Error::invalid(
                "buckling subdivisions",
                format!("{} is outside 1..={} (2 is the default)", opts.subdivisions, MAX_SUBDIVISIONS),
            ));
        }
        let axial: Vec<f64> = static_result.member_forces.iter().map(|f| f[6]).collect();
        let sub = Subdivided::new(self, &axial, opts.subdivisions)?;
        let n = sub.n();
        // start: W^-1 p for a fixed pseudo-random p (the K-normalised K^-1 p of the unsymmetric form)
        let mut start = start_vector(n);
        sub.w_inv(&mut start);
        let mut scratch = Scratch::new(&sub);
        let mut result =
            lanczos(start, |x: &[f64], y: &mut [f64]| sub.apply(opts.torsion, x, y, &mut scratch), opts.modes);
        for x in &mut result.vectors {
            sub.w_inv_t(x);
        }
        let n_interior = sub.n_chains * (opts.subdivisions - 1);
        let shapes: Vec<Vec<[f64; 6]>> = result
            .vectors
            .iter()
            .map(|v| mode_shape(&self.dofs, sub.n_end, v, model.nodes.len(), n_interior))
            .collect();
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
            n_dofs: n,
            lanczos_steps: result.steps,
        })
    }
}

/// Mode shape at the model's nodes (from `dofs`) and then at the interior nodes (equations
/// `n_end + 6 t + k`), scaled to a largest translation of +1.
fn mode_shape(dofs: &DofMap, n_end: usize, v: &[f64], n_nodes: usize, n_interior: usize) -> Vec<[f64; 6]> {
    let mut shape = vec![[0.0; 6]; n_nodes + n_interior];
    for (n, s) in shape[..n_nodes].iter_mut().enumerate() {
        for (sk, &i) in s.iter_mut().zip(&dofs.index[6 * n..6 * n + 6]) {
            if i != RESTRAINED {
                *sk = v[i as usize];
            }
        }
    }
    for (t, s) in shape[n_nodes..].iter_mut().enumerate() {
        s.copy_from_slice(&v[n_end + 6 * t..n_end + 6 * t + 6]);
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
    /// Converged largest positive eigenvalues of the operator, descending.
    mu: Vec<f64>,
    /// Their (unit) eigenvectors.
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

/// Lanczos with full reorthogonalisation on the symmetric operator `apply` (`y = A x`), from
/// `start` (any scale).
fn lanczos(start: Vec<f64>, mut apply: impl FnMut(&[f64], &mut [f64]), wanted: usize) -> Lanczos {
    let n = start.len();
    let mut out = Lanczos { mu: vec![], vectors: vec![], steps: 0, any_positive: false };
    let start_norm = dot(&start, &start).sqrt();
    if wanted == 0 || n == 0 || start_norm.is_nan() || start_norm <= 0.0 {
        return out;
    }
    let m_max = n.min(40 + 12 * wanted);
    // Lanczos vectors as the columns of a column-major n x m block (for the Gram-Schmidt GEMVs)
    let mut q: Vec<f64> = Vec::with_capacity(n * m_max.min(64));
    let col = |i: usize| i * n..(i + 1) * n;
    let (mut alpha, mut beta) = (Vec::<f64>::new(), Vec::<f64>::new());
    q.extend(start.iter().map(|v| v / start_norm));
    let mut r = vec![0.0; n];
    let mut coef = vec![0.0; m_max];
    loop {
        let m = q.len() / n;
        let j = m - 1;
        apply(&q[col(j)], &mut r);
        out.steps += 1;
        alpha.push(dot(&q[col(j)], &r));
        // three-term recurrence, then full reorthogonalisation (classical Gram-Schmidt; a second
        // pass only when the first removed much, Kahan's "twice is enough")
        let a = alpha[j];
        r.iter_mut().zip(&q[col(j)]).for_each(|(x, y)| *x -= a * y);
        if j > 0 {
            let bp = beta[j - 1];
            r.iter_mut().zip(&q[col(j - 1)]).for_each(|(x, y)| *x -= bp * y);
        }
        let qm = MatRef::from_column_major_slice(&q, n, m);
        for _ in 0..2 {
            let before = dot(&r, &r);
            let c = MatMut::from_column_major_slice_mut(&mut coef[..m], m, 1);
            matmul(c, Accum::Replace, qm.transpose(), MatRef::from_column_major_slice(&r, n, 1), 1.0, Par::Seq);
            let c = MatRef::from_column_major_slice(&coef[..m], m, 1);
            matmul(MatMut::from_column_major_slice_mut(&mut r, n, 1), Accum::Add, qm, c, -1.0, Par::Seq);
            if dot(&r, &r) > 0.5 * before {
                break;
            }
        }
        let b = dot(&r, &r).sqrt();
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
                    breakdown || b * eig.eigenvectors[(m - 1, i)].abs() <= 1e-5 * mu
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
                    for l in 0..m {
                        let s = eig.eigenvectors[(l, i)];
                        v.iter_mut().zip(&q[col(l)]).for_each(|(a, b)| *a += s * b);
                    }
                    out.mu.push(eig.eigenvalues[i]);
                    out.vectors.push(v);
                }
                return out;
            }
        }
        beta.push(b);
        q.extend(r.iter().map(|v| v / b));
    }
}
