//! Linear elastic, isotropic member materials.

use crate::error::{Error, Result};
use serde::Serialize;

/// A linear elastic material (SI units).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Material {
    /// Name (for reports), e.g. "6061-T6".
    pub name: String,
    /// Young's modulus E, Pa.
    pub e: f64,
    /// Poisson's ratio (used only when `g` is derived; reported).
    pub nu: f64,
    /// Shear modulus G, Pa.
    pub g: f64,
    /// Density, kg/m3.
    pub rho: f64,
    /// Design strength (0.2 % proof stress or yield stress) for the utilisation, Pa.
    pub f_y: f64,
}

impl Default for Material {
    /// Aluminium 6061-T6 (DESIGN.md default).
    fn default() -> Self {
        Material::aluminium_6061_t6()
    }
}

/// The names [`Material::parse`] knows.
const KNOWN: &str = "6061-T6 (aluminium, al), S355 (steel), or custom `E=70e9,nu=0.3,G=27e9,rho=2700,fy=240e6`";

impl Material {
    /// Aluminium EN AW-6061-T6: E 70 GPa, nu 0.3, G 27 GPa, rho 2700 kg/m3, f_0.2 = 240 MPa
    /// (EN 1999-1-1, Tables 3.2b and 3.1).
    pub fn aluminium_6061_t6() -> Self {
        Material { name: "6061-T6".into(), e: 70e9, nu: 0.3, g: 27e9, rho: 2700.0, f_y: 240e6 }
    }

    /// Structural steel S355 (EN 1993-1-1 3.2.6): E 210 GPa, nu 0.3, G = E / (2 (1 + nu)),
    /// rho 7850 kg/m3, f_y = 355 MPa.
    pub fn steel_s355() -> Self {
        Material { name: "S355".into(), e: 210e9, nu: 0.3, g: 210e9 / 2.6, rho: 7850.0, f_y: 355e6 }
    }

    /// A custom material; `g = None` derives G = E / (2 (1 + nu)).
    ///
    /// # Errors
    /// See [`Material::validate`].
    pub fn custom(name: &str, e: f64, nu: f64, g: Option<f64>, rho: f64, f_y: f64) -> Result<Self> {
        let m = Material { name: name.into(), e, nu, g: g.unwrap_or(e / (2.0 * (1.0 + nu))), rho, f_y };
        m.validate()?;
        Ok(m)
    }

    /// Checks E > 0, G > 0, -1 < nu < 0.5, rho >= 0, f_y > 0, all finite.
    ///
    /// # Errors
    /// [`Error::FrameMaterial`] naming the constant.
    pub fn validate(&self) -> Result<()> {
        let bad =
            |what: &str, v: f64| Error::FrameMaterial { material: self.name.clone(), reason: format!("{what} = {v}") };
        let finite = [self.e, self.nu, self.g, self.rho, self.f_y].iter().all(|v| v.is_finite());
        if !finite {
            return Err(Error::FrameMaterial {
                material: self.name.clone(),
                reason: "every constant must be finite".into(),
            });
        }
        if self.e <= 0.0 {
            return Err(bad("E must be > 0 Pa, got E", self.e));
        }
        if !(self.nu > -1.0 && self.nu < 0.5) {
            return Err(bad("Poisson's ratio must be in (-1, 0.5), got nu", self.nu));
        }
        if self.g <= 0.0 {
            return Err(bad("G must be > 0 Pa, got G", self.g));
        }
        if self.rho < 0.0 {
            return Err(bad("density must be >= 0 kg/m3, got rho", self.rho));
        }
        if self.f_y <= 0.0 {
            return Err(bad("the design strength must be > 0 Pa, got fy", self.f_y));
        }
        Ok(())
    }

    /// Parses a material name (`6061-T6`, `aluminium`, `al`, `S355`, `steel`, case-insensitive) or a
    /// custom list `E=..,nu=..,G=..,rho=..,fy=..` in SI units (E and fy required; nu defaults to 0.3,
    /// G to E / (2 (1 + nu)), rho to 0).
    ///
    /// # Errors
    /// [`Error::UnknownName`] for an unknown name or key, [`Error::FrameMaterial`] for bad values.
    pub fn parse(text: &str) -> Result<Material> {
        let t = text.trim();
        match t.to_ascii_lowercase().as_str() {
            "6061-t6" | "6061" | "aluminium" | "aluminum" | "al" => return Ok(Material::aluminium_6061_t6()),
            "s355" | "steel" => return Ok(Material::steel_s355()),
            _ => {}
        }
        if !t.contains('=') {
            return Err(Error::UnknownName { kind: "material".into(), name: t.into(), known: KNOWN.into() });
        }
        let (mut e, mut nu, mut g, mut rho, mut f_y) = (None, 0.3, None, 0.0, None);
        for kv in t.split(',') {
            let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
            let value: f64 = v.trim().parse().map_err(|_| Error::FrameMaterial {
                material: t.into(),
                reason: format!("`{kv}`: expected key=number"),
            })?;
            match k.trim().to_ascii_lowercase().as_str() {
                "e" => e = Some(value),
                "nu" => nu = value,
                "g" => g = Some(value),
                "rho" => rho = value,
                "fy" | "f02" | "f0.2" => f_y = Some(value),
                other => {
                    return Err(Error::UnknownName {
                        kind: "material constant".into(),
                        name: other.into(),
                        known: "E, nu, G, rho, fy".into(),
                    })
                }
            }
        }
        let missing = |what: &str| Error::FrameMaterial { material: t.into(), reason: format!("{what} is required") };
        Material::custom("custom", e.ok_or_else(|| missing("E"))?, nu, g, rho, f_y.ok_or_else(|| missing("fy"))?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_and_custom_materials() {
        assert_eq!(Material::parse("6061-T6").unwrap(), Material::default());
        assert_eq!(Material::parse("s355").unwrap().f_y, 355e6);
        let m = Material::parse("E=200e9, nu=0.25, rho=7800, fy=300e6").unwrap();
        assert_eq!(m.g, 200e9 / 2.5);
        assert_eq!(m.rho, 7800.0);
        assert!(Material::default().validate().is_ok());
    }

    #[test]
    fn bad_materials_are_errors() {
        assert!(matches!(Material::parse("wood"), Err(Error::UnknownName { .. })));
        assert!(matches!(Material::parse("E=-1,fy=1"), Err(Error::FrameMaterial { .. })));
        assert!(matches!(Material::parse("E=1e9,nu=0.5,fy=1"), Err(Error::FrameMaterial { .. })));
        assert!(matches!(Material::parse("E=1e9,nu=-1,fy=1"), Err(Error::FrameMaterial { .. })));
        assert!(matches!(Material::parse("E=1e9"), Err(Error::FrameMaterial { .. })));
        assert!(matches!(Material::parse("E=1e9,fy=x"), Err(Error::FrameMaterial { .. })));
        assert!(matches!(Material::parse("E=1e9,fy=1,q=2"), Err(Error::UnknownName { .. })));
        assert!(Material::custom("m", f64::NAN, 0.3, None, 0.0, 1.0).is_err());
        assert!(Material::custom("m", 1e9, 0.3, Some(0.0), 0.0, 1.0).is_err());
    }
}
