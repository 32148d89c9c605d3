//! The 3D Euler-Bernoulli frame element: local axes, 12x12 elastic stiffness, 12x12 geometric
//! stiffness, end forces.
//!
//! **Local axes** (OpenSees `geomTransf` convention): `x` runs from node i to node j; the member's
//! reference ("web") vector `v` lies in the local x-z plane, so `z = normalise(v - (v.x) x)` and
//! `y = z x x`, a right-handed frame. With `v` = the surface normal, the web (depth `h`, strong axis
//! bending, `Iy`) is in the plane of `x` and the normal: bending about local y deflects along z.
//!
//! **DOF order** per element: `[u, v, w, rx, ry, rz]` at node i, then at node j, local or global.
//!
//! **Elastic stiffness**: the standard cubic-Hermite beam, e.g. McGuire, Gallagher & Ziemian,
//! *Matrix Structural Analysis*, 2nd ed. (2000), eq. 4.34; axial EA/L, torsion GJ/L (St. Venant).
//! **Geometric stiffness**: the same book's eq. 9.19 with only the axial force N (tension positive)
//! kept: `N/L * [6/5, L/10, 2L^2/15, -L^2/30]` terms in both bending planes. The torsional term
//! `N I_p / (A L)` is optional ([`KgTorsion`]): without warping DOFs it produces spurious low
//! torsional modes of open sections, so the default omits it.
//!
//! The global matrices are built directly from outer products of the axis vectors
//! (`R^T K_loc R = sum K_loc[a][b] r_a r_b^T` for each 3x3 block), ten times cheaper than `T^T K T`.

use super::lanes::Real;
use super::section::SectionProperties;
use crate::error::{Error, Result};
use serde::Serialize;

/// How the torsional term of the geometric stiffness is treated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum KgTorsion {
    /// No torsion-axial coupling (the default): with no warping DOF the St. Venant-only torsional
    /// buckling load `GJ A / I_p` of an open section is far below the real one, so keeping the term
    /// gives spurious torsional modes first.
    #[default]
    Omit,
    /// Keep `N I_p / (A L)` on the twist DOFs with the polar radius of gyration `I_p = Iy + Iz`
    /// (McGuire et al. eq. 9.19's Wagner term for a doubly symmetric section).
    PolarRadius,
}

/// A 12x12 element matrix.
pub type Mat12 = [[f64; 12]; 12];

/// One frame element ready for assembly (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Element {
    /// End nodes i, j.
    pub nodes: [u32; 2],
    /// Local axes as rows: x (along the member), y, z (web).
    pub axes: [[f64; 3]; 3],
    /// Length, m.
    pub length: f64,
    /// E A, N.
    pub ea: f64,
    /// E Iy (strong axis), N m2.
    pub eiy: f64,
    /// E Iz (weak axis), N m2.
    pub eiz: f64,
    /// G J, N m2.
    pub gj: f64,
    /// I_p / A = (Iy + Iz) / A, m2 (for [`KgTorsion::PolarRadius`]).
    pub ip_over_a: f64,
    /// Pin-ended bar: axial stiffness only (both ends spherical hinges).
    pub truss: bool,
}

/// Local axes of a member from `pi` to `pj` with web reference vector `web` (any length).
///
/// # Errors
/// [`Error::DegenerateMember`] when the member has zero length or `web` is (nearly) parallel to it.
pub fn local_axes(member: usize, pi: [f64; 3], pj: [f64; 3], web: [f64; 3]) -> Result<([[f64; 3]; 3], f64)> {
    let d = sub(pj, pi);
    let length = norm(d);
    if !(length.is_finite() && length > 0.0) {
        return Err(Error::DegenerateMember { member, reason: format!("its length is {length}") });
    }
    let x = scale(d, 1.0 / length);
    let vn = norm(web);
    let along = dot(web, x);
    let zr = sub(web, scale(x, along));
    let zn = norm(zr);
    if !(vn.is_finite() && zn > 1e-6 * vn) {
        return Err(Error::DegenerateMember {
            member,
            reason: format!("its web vector {web:?} is zero or parallel to the member axis; give one across it"),
        });
    }
    let z = scale(zr, 1.0 / zn);
    let y = cross(z, x);
    Ok(([x, y, z], length))
}

impl Element {
    /// An element between `nodes` with the given axes, length (m), section and moduli (Pa).
    pub fn new(
        nodes: [u32; 2],
        axes: [[f64; 3]; 3],
        length: f64,
        p: &SectionProperties,
        e: f64,
        g: f64,
        truss: bool,
    ) -> Self {
        Element {
            nodes,
            axes,
            length,
            ea: e * p.area,
            eiy: e * p.iy,
            eiz: e * p.iz,
            gj: g * p.j,
            ip_over_a: p.polar() / p.area,
            truss,
        }
    }

    /// Elastic stiffness in local axes (N, m, rad).
    pub fn local_stiffness(&self) -> Mat12 {
        local_stiffness_of(self.length, [self.ea, self.gj, self.eiy, self.eiz], self.truss)
    }

    /// Elastic stiffness in global axes.
    pub fn global_stiffness(&self) -> Mat12 {
        let [x, y, z] = self.axes;
        let l = self.length;
        let mut k = [[0.0; 12]; 12];
        for a in 0..2 {
            for b in 0..2 {
                let s = if a == b { 1.0 } else { -1.0 };
                let (ra, rb) = (6 * a, 6 * b);
                add_outer(&mut k, ra, rb, s * self.ea / l, x, x);
                if self.truss {
                    continue;
                }
                let (ca, cb) = (if a == 0 { 1.0 } else { -1.0 }, if b == 0 { 1.0 } else { -1.0 });
                let (kz, ky) = (12.0 * self.eiz / l.powi(3), 12.0 * self.eiy / l.powi(3));
                add_outer(&mut k, ra, rb, s * kz, y, y);
                add_outer(&mut k, ra, rb, s * ky, z, z);
                let (cz, cy) = (6.0 * self.eiz / (l * l), 6.0 * self.eiy / (l * l));
                add_outer(&mut k, ra, rb + 3, ca * cz, y, z);
                add_outer(&mut k, ra, rb + 3, -ca * cy, z, y);
                add_outer(&mut k, ra + 3, rb, cb * cz, z, y);
                add_outer(&mut k, ra + 3, rb, -cb * cy, y, z);
                let (rz, ry, rt) = if a == b {
                    (4.0 * self.eiz / l, 4.0 * self.eiy / l, self.gj / l)
                } else {
                    (2.0 * self.eiz / l, 2.0 * self.eiy / l, -self.gj / l)
                };
                add_outer(&mut k, ra + 3, rb + 3, rt, x, x);
                add_outer(&mut k, ra + 3, rb + 3, rz, z, z);
                add_outer(&mut k, ra + 3, rb + 3, ry, y, y);
            }
        }
        k
    }

    /// Geometric stiffness in global axes for axial force `n` (N, tension positive).
    pub fn global_geometric(&self, n: f64, torsion: KgTorsion) -> Mat12 {
        let [x, y, z] = self.axes;
        let l = self.length;
        let mut k = [[0.0; 12]; 12];
        for a in 0..2 {
            for b in 0..2 {
                let s = if a == b { 1.0 } else { -1.0 };
                let (ra, rb) = (6 * a, 6 * b);
                if self.truss {
                    // A pin-ended bar: the string stiffness N/L on the transverse translations.
                    add_outer(&mut k, ra, rb, s * n / l, y, y);
                    add_outer(&mut k, ra, rb, s * n / l, z, z);
                    continue;
                }
                let (ca, cb) = (if a == 0 { 1.0 } else { -1.0 }, if b == 0 { 1.0 } else { -1.0 });
                let t = 1.2 * n / l;
                add_outer(&mut k, ra, rb, s * t, y, y);
                add_outer(&mut k, ra, rb, s * t, z, z);
                let c = n / 10.0;
                add_outer(&mut k, ra, rb + 3, ca * c, y, z);
                add_outer(&mut k, ra, rb + 3, -ca * c, z, y);
                add_outer(&mut k, ra + 3, rb, cb * c, z, y);
                add_outer(&mut k, ra + 3, rb, -cb * c, y, z);
                let r = if a == b { 2.0 * n * l / 15.0 } else { -n * l / 30.0 };
                add_outer(&mut k, ra + 3, rb + 3, r, y, y);
                add_outer(&mut k, ra + 3, rb + 3, r, z, z);
                if torsion == KgTorsion::PolarRadius {
                    add_outer(&mut k, ra + 3, rb + 3, s * n * self.ip_over_a / l, x, x);
                }
            }
        }
        k
    }

    /// `Kg u` for global element displacements `ug`, without forming the 12 x 12 matrix: the
    /// same terms as [`Element::global_geometric`], applied in local axes (the local geometric
    /// stiffness has 32 to 36 non-zeros, so this is several times cheaper than a dense product).
    pub fn geometric_product(&self, n: f64, torsion: KgTorsion, ug: &[f64; 12]) -> [f64; 12] {
        self.to_global(&self.local_geometric_product(n, torsion, &self.to_local(ug)))
    }

    /// `Kg d` in local axes: `d` and the result are local end displacements and forces (the
    /// product of [`Element::geometric_product`] before its rotations, for callers that rotate
    /// node by node).
    pub fn local_geometric_product(&self, n: f64, torsion: KgTorsion, d: &[f64; 12]) -> [f64; 12] {
        self.geometric_coefficients(n, torsion).local_product(d)
    }

    /// The scalars of the local geometric stiffness under the axial force `n` (N), for repeated
    /// products with [`GeometricCoefficients::local_product`] (a buckling eigen-solver applies the
    /// same element's Kg at every step).
    pub fn geometric_coefficients(&self, n: f64, torsion: KgTorsion) -> GeometricCoefficients {
        let l = self.length;
        GeometricCoefficients {
            truss: self.truss,
            string: n / l,
            beam: BeamGeometric {
                shear: 1.2 * n / l,
                coupling: n / 10.0,
                rotation_near: 2.0 * n * l / 15.0,
                rotation_far: -n * l / 30.0,
                torsion: if torsion == KgTorsion::PolarRadius { n * self.ip_over_a / l } else { 0.0 },
            },
        }
    }

    /// Global element displacements (12) to local axes.
    #[inline]
    pub fn to_local(&self, ug: &[f64; 12]) -> [f64; 12] {
        rotate_to_local(&self.axes, ug)
    }

    /// Local end forces to global axes.
    #[inline]
    pub fn to_global(&self, f: &[f64; 12]) -> [f64; 12] {
        rotate_to_global(&self.axes, f)
    }
}

/// Global element values (12: translation and rotation at each end) to the local axes `axes`
/// (rows x, y, z), each component `a_0 v_0 + a_1 v_1 + a_2 v_2`; for one member or four
/// ([`Real`]).
#[inline(always)]
pub(crate) fn rotate_to_local<T: Real>(axes: &[[T; 3]; 3], ug: &[T; 12]) -> [T; 12] {
    let mut d = [T::splat(0.0); 12];
    for blk in 0..4 {
        for (r, a) in axes.iter().enumerate() {
            d[3 * blk + r] = a[0] * ug[3 * blk] + a[1] * ug[3 * blk + 1] + a[2] * ug[3 * blk + 2];
        }
    }
    d
}

/// Local element values back to global axes (the transpose of [`rotate_to_local`]).
#[inline(always)]
pub(crate) fn rotate_to_global<T: Real>(axes: &[[T; 3]; 3], f: &[T; 12]) -> [T; 12] {
    let mut g = [T::splat(0.0); 12];
    for blk in 0..4 {
        for (r, axis) in axes.iter().enumerate() {
            for c in 0..3 {
                g[3 * blk + c] += axis[c] * f[3 * blk + r];
            }
        }
    }
    g
}

/// The scalars of an element's local geometric stiffness under one axial force `N` (McGuire et
/// al. eq. 9.19, with `N` in N and `L` in m): `N / L` for a pin-ended bar, and for a beam `1.2 N / L`
/// on the translations, `N / 10` for their coupling to the rotations, `2 N L / 15` and `-N L / 30`
/// on the rotations at the same and the other end, `N I_p / (A L)` on the twists (0 unless
/// [`KgTorsion::PolarRadius`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeometricCoefficients {
    truss: bool,
    string: f64,
    beam: BeamGeometric<f64>,
}

impl GeometricCoefficients {
    /// `Kg d` in local axes for local end displacements `d`.
    #[inline]
    pub fn local_product(&self, d: &[f64; 12]) -> [f64; 12] {
        if !self.truss {
            return self.beam.product(d);
        }
        let mut f = [0.0; 12];
        for a in 0..2 {
            for b in 0..2 {
                let s = if a == b { 1.0 } else { -1.0 };
                let (ra, rb) = (6 * a, 6 * b);
                f[ra + 1] += s * self.string * d[rb + 1];
                f[ra + 2] += s * self.string * d[rb + 2];
            }
        }
        f
    }

    /// The beam scalars; `None` for a pin-ended bar.
    pub(crate) fn beam(&self) -> Option<BeamGeometric<f64>> {
        (!self.truss).then_some(self.beam)
    }
}

/// The scalars of a beam element's local geometric stiffness ([`GeometricCoefficients`]), for one
/// member or four ([`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BeamGeometric<T> {
    pub shear: T,
    pub coupling: T,
    pub rotation_near: T,
    pub rotation_far: T,
    pub torsion: T,
}

impl<T: Real> BeamGeometric<T> {
    /// `Kg d` in local axes for local end displacements `d`.
    #[inline(always)]
    pub fn product(&self, d: &[T; 12]) -> [T; 12] {
        let mut f = [T::splat(0.0); 12];
        for a in 0..2 {
            for b in 0..2 {
                let s = T::splat(if a == b { 1.0 } else { -1.0 });
                let (ra, rb) = (6 * a, 6 * b);
                let (ca, cb) = (T::splat(if a == 0 { 1.0 } else { -1.0 }), T::splat(if b == 0 { 1.0 } else { -1.0 }));
                let t = s * self.shear;
                f[ra + 1] += t * d[rb + 1];
                f[ra + 2] += t * d[rb + 2];
                let c = self.coupling;
                // translation rows, rotation columns: ca c (y z^T - z y^T)
                f[ra + 1] += ca * c * d[rb + 5];
                f[ra + 2] -= ca * c * d[rb + 4];
                // rotation rows, translation columns: cb c (z y^T - y z^T)
                f[ra + 5] += cb * c * d[rb + 1];
                f[ra + 4] -= cb * c * d[rb + 2];
                let r = if a == b { self.rotation_near } else { self.rotation_far };
                f[ra + 4] += r * d[rb + 4];
                f[ra + 5] += r * d[rb + 5];
                f[ra + 3] += s * self.torsion * d[rb + 3];
            }
        }
        f
    }
}

/// `k[r][c] = k[c][r] = v`.
fn set_sym<T: Copy>(k: &mut [[T; 12]; 12], r: usize, c: usize, v: T) {
    k[r][c] = v;
    k[c][r] = v;
}

/// The elastic stiffness in local axes (N, m, rad) of a member of length `l` with rigidities
/// `[EA, GJ, EIy, EIz]`, axial terms only for a pin-ended bar (`truss`). Generic over [`Real`] so
/// that four members' matrices come side by side in lanes, each lane with the bits of its
/// [`Element::local_stiffness`].
#[inline(always)]
pub(crate) fn local_stiffness_of<T: Real>(l: T, [ea, gj, eiy, eiz]: [T; 4], truss: bool) -> [[T; 12]; 12] {
    let mut k = [[T::splat(0.0); 12]; 12];
    let ax = ea / l;
    set_sym(&mut k, 0, 0, ax);
    set_sym(&mut k, 6, 6, ax);
    set_sym(&mut k, 0, 6, -ax);
    if truss {
        return k;
    }
    let t = gj / l;
    set_sym(&mut k, 3, 3, t);
    set_sym(&mut k, 9, 9, t);
    set_sym(&mut k, 3, 9, -t);
    // x-y plane: v (1, 7) and rz (5, 11), EIz.
    bending(&mut k, [1, 5, 7, 11], eiz, l, 1.0);
    // x-z plane: w (2, 8) and ry (4, 10), EIy; ry = -dw/dx flips the coupling signs.
    bending(&mut k, [2, 4, 8, 10], eiy, l, -1.0);
    k
}

/// The 4x4 bending block on DOFs `[t1, r1, t2, r2]`; `sign` = +1 for the x-y plane, -1 for x-z.
#[inline(always)]
fn bending<T: Real>(k: &mut [[T; 12]; 12], d: [usize; 4], ei: T, l: T, sign: f64) {
    let s = |v: f64| T::splat(v);
    let (a, b, c, e) = (s(12.0) * ei / (l * l * l), s(6.0) * ei / (l * l), s(4.0) * ei / l, s(2.0) * ei / l);
    set_sym(k, d[0], d[0], a);
    set_sym(k, d[2], d[2], a);
    set_sym(k, d[0], d[2], -a);
    set_sym(k, d[1], d[1], c);
    set_sym(k, d[3], d[3], c);
    set_sym(k, d[1], d[3], e);
    set_sym(k, d[0], d[1], s(sign) * b);
    set_sym(k, d[0], d[3], s(sign) * b);
    set_sym(k, d[2], d[1], s(-sign) * b);
    set_sym(k, d[2], d[3], s(-sign) * b);
}

/// Adds `coef * a b^T` to the 3x3 block at (`r0`, `c0`).
#[inline]
fn add_outer(k: &mut Mat12, r0: usize, c0: usize, coef: f64, a: [f64; 3], b: [f64; 3]) {
    for i in 0..3 {
        let ai = coef * a[i];
        for j in 0..3 {
            k[r0 + i][c0 + j] += ai * b[j];
        }
    }
}

/// `m v` for a 12x12 matrix.
pub fn mat_vec(m: &Mat12, v: &[f64; 12]) -> [f64; 12] {
    let mut out = [0.0; 12];
    for (o, row) in out.iter_mut().zip(m) {
        *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
    }
    out
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
pub(crate) fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::section::Section;

    fn element(pi: [f64; 3], pj: [f64; 3], web: [f64; 3]) -> Element {
        let (axes, l) = local_axes(0, pi, pj, web).unwrap();
        Element::new([0, 1], axes, l, &Section::default().properties().unwrap(), 70e9, 27e9, false)
    }

    fn transform(e: &Element, k: &Mat12) -> Mat12 {
        // T^T K T with T = blockdiag(R, R, R, R), R rows = axes.
        let mut t = [[0.0; 12]; 12];
        for blk in 0..4 {
            for r in 0..3 {
                for c in 0..3 {
                    t[3 * blk + r][3 * blk + c] = e.axes[r][c];
                }
            }
        }
        let mut out = [[0.0; 12]; 12];
        for i in 0..12 {
            for j in 0..12 {
                let mut s = 0.0;
                for a in 0..12 {
                    for b in 0..12 {
                        s += t[a][i] * k[a][b] * t[b][j];
                    }
                }
                out[i][j] = s;
            }
        }
        out
    }

    fn max_abs_diff(a: &Mat12, b: &Mat12) -> (f64, f64) {
        let mut d: f64 = 0.0;
        let mut m: f64 = 0.0;
        for i in 0..12 {
            for j in 0..12 {
                d = d.max((a[i][j] - b[i][j]).abs());
                m = m.max(b[i][j].abs());
            }
        }
        (d, m)
    }

    #[test]
    fn axes_follow_the_opensees_vecxz_convention() {
        let (axes, l) = local_axes(0, [0.0; 3], [2.0, 0.0, 0.0], [0.3, 0.0, 5.0]).unwrap();
        assert_eq!(l, 2.0);
        assert_eq!(axes, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        assert!(local_axes(3, [0.0; 3], [0.0; 3], [0.0, 0.0, 1.0]).is_err());
        assert!(matches!(
            local_axes(3, [0.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, 2.0]),
            Err(Error::DegenerateMember { member: 3, .. })
        ));
    }

    #[test]
    fn global_stiffness_equals_transformed_local() {
        let e = element([0.1, 0.2, 0.3], [1.4, -0.7, 1.1], [0.2, 0.5, 1.0]);
        let (d, m) = max_abs_diff(&e.global_stiffness(), &transform(&e, &e.local_stiffness()));
        assert!(d < 1e-12 * m, "{d} vs {m}");
    }

    #[test]
    fn geometric_stiffness_matches_the_textbook_in_local_axes() {
        // Identity axes: global = local. McGuire et al. eq. 9.19 (axial part), N = -3 kN.
        let e = element([0.0; 3], [2.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        let (n, l) = (-3000.0, 2.0);
        let kg = e.global_geometric(n, KgTorsion::PolarRadius);
        let f = n / l;
        assert!((kg[1][1] - 1.2 * f).abs() < 1e-9);
        assert!((kg[1][5] - f * l / 10.0).abs() < 1e-9);
        assert!((kg[1][11] - f * l / 10.0).abs() < 1e-9);
        assert!((kg[7][5] + f * l / 10.0).abs() < 1e-9);
        assert!((kg[2][4] + f * l / 10.0).abs() < 1e-9);
        assert!((kg[8][4] - f * l / 10.0).abs() < 1e-9);
        assert!((kg[5][5] - f * 2.0 * l * l / 15.0).abs() < 1e-9);
        assert!((kg[5][11] + f * l * l / 30.0).abs() < 1e-9);
        assert!((kg[3][3] - f * e.ip_over_a).abs() < 1e-9);
        assert_eq!(e.global_geometric(n, KgTorsion::Omit)[3][3], 0.0);
        assert_eq!(kg[0][0], 0.0);
        // and it rotates like the elastic one
        let r = element([0.1, 0.2, 0.3], [1.4, -0.7, 1.1], [0.2, 0.5, 1.0]);
        let mut id = r;
        id.axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let (d, m) = max_abs_diff(
            &r.global_geometric(n, KgTorsion::PolarRadius),
            &transform(&r, &id.global_geometric(n, KgTorsion::PolarRadius)),
        );
        assert!(d < 1e-12 * m, "{d} vs {m}");
    }

    #[test]
    fn geometric_product_equals_the_dense_matrix() {
        for truss in [false, true] {
            let mut e = element([0.3, -0.2, 0.1], [2.1, 0.9, 0.7], [0.1, 0.3, 1.0]);
            e.truss = truss;
            let u: [f64; 12] = std::array::from_fn(|i| ((i * 7 + 3) as f64 * 0.61).sin());
            for torsion in [KgTorsion::Omit, KgTorsion::PolarRadius] {
                let dense = mat_vec(&e.global_geometric(-3.7e5, torsion), &u);
                let fast = e.geometric_product(-3.7e5, torsion, &u);
                for i in 0..12 {
                    assert!((dense[i] - fast[i]).abs() <= 1e-9 * dense.iter().fold(0.0f64, |a, v| a.max(v.abs())));
                }
            }
        }
    }

    #[test]
    fn rigid_body_motion_gives_no_forces() {
        let e = element([0.1, 0.2, 0.3], [1.4, -0.7, 1.1], [0.2, 0.5, 1.0]);
        let (t, w) = ([0.3, -0.2, 0.5], [0.01, 0.02, -0.03]);
        let mut ug = [0.0; 12];
        for (n, p) in [[0.1, 0.2, 0.3], [1.4, -0.7, 1.1]].iter().enumerate() {
            let u = cross(w, *p);
            for k in 0..3 {
                ug[6 * n + k] = t[k] + u[k];
                ug[6 * n + 3 + k] = w[k];
            }
        }
        let f = mat_vec(&e.local_stiffness(), &e.to_local(&ug));
        let scale = e.ea * 0.5;
        assert!(f.iter().all(|v| v.abs() < 1e-9 * scale), "{f:?}");
        let fg = mat_vec(&e.global_stiffness(), &ug);
        assert!(fg.iter().all(|v| v.abs() < 1e-9 * scale), "{fg:?}");
    }
}
