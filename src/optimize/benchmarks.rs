//! Standard test problems implementing [`Problem`]: ZDT1–3 (Zitzler, Deb & Thiele, "Comparison of
//! multiobjective evolutionary algorithms: empirical results", Evol. Comput. 8(2), 2000), DTLZ2 (Deb,
//! Thiele, Laumanns & Zitzler, "Scalable test problems for evolutionary multiobjective optimization",
//! 2005) and the constrained TNK (Tanaka et al. 1995, as in Deb's 2001 book and pymoo).

use crate::error::{Error, Result};
use crate::optimize::problem::{Evaluation, GeneSpec, Problem};
use std::f64::consts::PI;

/// Which ZDT function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ZdtVariant {
    /// Convex front `f2 = 1 - sqrt(f1)`.
    Zdt1,
    /// Concave front `f2 = 1 - f1^2`.
    Zdt2,
    /// Disconnected front `f2 = 1 - sqrt(f1) - f1 sin(10 pi f1)`.
    Zdt3,
}

/// A ZDT problem with `n` variables in [0, 1] and two objectives.
#[derive(Debug, Clone)]
pub struct Zdt {
    variant: ZdtVariant,
    genes: Vec<GeneSpec>,
    objectives: Vec<String>,
}

impl Zdt {
    /// ZDT `variant` with `n_var` variables (the standard is 30). Errors if `n_var < 2`.
    pub fn new(variant: ZdtVariant, n_var: usize) -> Result<Self> {
        if n_var < 2 {
            return Err(Error::invalid("n_var", format!("ZDT needs at least 2 variables, got {n_var}")));
        }
        Ok(Zdt {
            variant,
            genes: (0..n_var).map(|i| GeneSpec::real(format!("x{}", i + 1), 0.0, 1.0)).collect(),
            objectives: vec!["f1".into(), "f2".into()],
        })
    }
}

impl Problem for Zdt {
    fn genes(&self) -> &[GeneSpec] {
        &self.genes
    }
    fn objective_names(&self) -> &[String] {
        &self.objectives
    }
    fn constraint_names(&self) -> &[String] {
        &[]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let f1 = x[0];
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (x.len() - 1) as f64;
        let r = f1 / g;
        let h = match self.variant {
            ZdtVariant::Zdt1 => 1.0 - r.sqrt(),
            ZdtVariant::Zdt2 => 1.0 - r * r,
            ZdtVariant::Zdt3 => 1.0 - r.sqrt() - r * (10.0 * PI * f1).sin(),
        };
        Evaluation::ok(vec![f1, g * h], vec![])
    }
}

/// DTLZ2 with `n_var` variables in [0, 1] and `n_obj` objectives; the front is the unit sphere's positive
/// orthant (`sum f_i^2 = 1`).
#[derive(Debug, Clone)]
pub struct Dtlz2 {
    genes: Vec<GeneSpec>,
    objectives: Vec<String>,
}

impl Dtlz2 {
    /// DTLZ2 (the standard 3-objective case has 12 variables). Errors if `n_obj < 2` or `n_var < n_obj`.
    pub fn new(n_var: usize, n_obj: usize) -> Result<Self> {
        if n_obj < 2 || n_var < n_obj {
            return Err(Error::invalid(
                "n_var",
                format!("DTLZ2 needs n_obj >= 2 and n_var >= n_obj, got {n_var}, {n_obj}"),
            ));
        }
        Ok(Dtlz2 {
            genes: (0..n_var).map(|i| GeneSpec::real(format!("x{}", i + 1), 0.0, 1.0)).collect(),
            objectives: (1..=n_obj).map(|i| format!("f{i}")).collect(),
        })
    }
}

impl Problem for Dtlz2 {
    fn genes(&self) -> &[GeneSpec] {
        &self.genes
    }
    fn objective_names(&self) -> &[String] {
        &self.objectives
    }
    fn constraint_names(&self) -> &[String] {
        &[]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let m = self.objectives.len();
        let g: f64 = x[m - 1..].iter().map(|v| (v - 0.5) * (v - 0.5)).sum();
        let f = (0..m)
            .map(|i| {
                let mut v = 1.0 + g;
                for xj in &x[..m - 1 - i] {
                    v *= (xj * PI / 2.0).cos();
                }
                if i > 0 {
                    v *= (x[m - 1 - i] * PI / 2.0).sin();
                }
                v
            })
            .collect();
        Evaluation::ok(f, vec![])
    }
}

/// TNK: minimise `(x1, x2)` on `[1e-12, pi]^2` subject to `x1^2 + x2^2 - 1 - 0.1 cos(16 atan(x1 / x2)) >= 0`
/// and `(x1 - 0.5)^2 + (x2 - 0.5)^2 <= 0.5`. Its front is a wavy, disconnected piece of the first
/// constraint's boundary.
#[derive(Debug, Clone)]
pub struct Tnk {
    genes: Vec<GeneSpec>,
    objectives: Vec<String>,
    constraints: Vec<String>,
}

impl Default for Tnk {
    fn default() -> Self {
        Tnk {
            genes: vec![GeneSpec::real("x1", 1e-12, PI), GeneSpec::real("x2", 1e-12, PI)],
            objectives: vec!["f1".into(), "f2".into()],
            constraints: vec!["outside_wave".into(), "inside_circle".into()],
        }
    }
}

impl Problem for Tnk {
    fn genes(&self) -> &[GeneSpec] {
        &self.genes
    }
    fn objective_names(&self) -> &[String] {
        &self.objectives
    }
    fn constraint_names(&self) -> &[String] {
        &self.constraints
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let (a, b) = (x[0], x[1]);
        let g1 = -(a * a + b * b - 1.0 - 0.1 * (16.0 * a.atan2(b)).cos());
        let g2 = (a - 0.5).powi(2) + (b - 0.5).powi(2) - 0.5;
        Evaluation::ok(vec![a, b], vec![g1, g2])
    }
}

/// The benchmark names [`benchmark`] accepts.
pub fn benchmark_names() -> &'static [&'static str] {
    &["zdt1", "zdt2", "zdt3", "dtlz2", "tnk"]
}

/// A benchmark by name, in its standard size: `zdt1`, `zdt2`, `zdt3` (30 variables), `dtlz2` (12 variables,
/// 3 objectives), `tnk` (2 variables, 2 constraints). Errors: [`Error::UnknownName`].
pub fn benchmark(name: &str) -> Result<Box<dyn Problem + Send>> {
    Ok(match name {
        "zdt1" => Box::new(Zdt::new(ZdtVariant::Zdt1, 30)?),
        "zdt2" => Box::new(Zdt::new(ZdtVariant::Zdt2, 30)?),
        "zdt3" => Box::new(Zdt::new(ZdtVariant::Zdt3, 30)?),
        "dtlz2" => Box::new(Dtlz2::new(12, 3)?),
        "tnk" => Box::new(Tnk::default()),
        _ => {
            return Err(Error::UnknownName {
                kind: "benchmark".into(),
                name: name.into(),
                known: benchmark_names().join(", "),
            })
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zdt_on_front_when_tail_is_zero() {
        let mut x = vec![0.0; 30];
        x[0] = 0.25;
        let f = Zdt::new(ZdtVariant::Zdt1, 30).unwrap().evaluate(&x).objectives;
        assert_eq!(f, vec![0.25, 0.5]);
        let f = Zdt::new(ZdtVariant::Zdt2, 30).unwrap().evaluate(&x).objectives;
        assert_eq!(f, vec![0.25, 0.9375]);
        x[1] = 1.0;
        let f = Zdt::new(ZdtVariant::Zdt1, 30).unwrap().evaluate(&x).objectives;
        let g: f64 = 1.0 + 9.0 / 29.0;
        assert!((f[1] - g * (1.0 - (0.25 / g).sqrt())).abs() < 1e-15);
    }

    #[test]
    fn dtlz2_front_is_the_unit_sphere() {
        let p = Dtlz2::new(12, 3).unwrap();
        let mut x = vec![0.5; 12];
        x[0] = 0.3;
        x[1] = 0.8;
        let f = p.evaluate(&x).objectives;
        assert!((f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-14);
        x[5] = 1.0; // g = 0.25
        let f = p.evaluate(&x).objectives;
        assert!((f.iter().map(|v| v * v).sum::<f64>().sqrt() - 1.25).abs() < 1e-14);
    }

    #[test]
    fn tnk_feasibility() {
        let p = Tnk::default();
        assert!(p.evaluate(&[1.0, 0.5]).is_feasible());
        assert!(!p.evaluate(&[0.2, 0.2]).is_feasible());
        assert!(!p.evaluate(&[3.0, 3.0]).is_feasible());
        assert!(matches!(benchmark("zdt9"), Err(Error::UnknownName { .. })));
        assert_eq!(benchmark("dtlz2").unwrap().objective_names().len(), 3);
    }
}
