//! Cross-sections of the members: I/H, rectangular hollow (RHS), circular hollow (CHS) by their
//! dimensions, or properties given directly.
//!
//! Axes follow the member's local frame (see [`super::element`]): the section's depth `h` lies along
//! local z (the web, which contains the surface normal), its width `b` along local y. So `Iy` is the
//! strong-axis second moment (bending in the web plane, deflection along z) and `Iz` the weak one.
//! All dimensions are metres here; the string forms (`H250x120x6x8`) are millimetres.
//!
//! Torsion constants are thin-walled: `J = sum b t^3 / 3` over the plates of an open section, Bredt's
//! `J = 4 A_m^2 t / p` (A_m area enclosed by the wall's centre line, p its perimeter) for closed ones.

use crate::error::{Error, Result};
use serde::Serialize;

/// A cross-section shape or its properties given directly. Dimensions in metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Section {
    /// Doubly symmetric I/H section: depth `h` (along local z), flange width `b`, web thickness
    /// `t_web`, flange thickness `t_flange`.
    IBeam {
        /// Overall depth, m.
        h: f64,
        /// Flange width, m.
        b: f64,
        /// Web thickness, m.
        t_web: f64,
        /// Flange thickness, m.
        t_flange: f64,
    },
    /// Rectangular hollow section: depth `h` (along local z), width `b`, wall `t`.
    Rhs {
        /// Overall depth, m.
        h: f64,
        /// Overall width, m.
        b: f64,
        /// Wall thickness, m.
        t: f64,
    },
    /// Circular hollow section: outside diameter `d`, wall `t`.
    Chs {
        /// Outside diameter, m.
        d: f64,
        /// Wall thickness, m.
        t: f64,
    },
    /// Properties given directly.
    Given(SectionProperties),
}

/// Section constants in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionProperties {
    /// Area, m2.
    pub area: f64,
    /// Second moment about local y (strong axis, bending in the web plane), m4.
    pub iy: f64,
    /// Second moment about local z (weak axis), m4.
    pub iz: f64,
    /// St. Venant torsion constant, m4.
    pub j: f64,
    /// Elastic section modulus about y, m3.
    pub wy: f64,
    /// Elastic section modulus about z, m3.
    pub wz: f64,
}

impl Default for Section {
    /// H250x120x6x8 (DESIGN.md default).
    fn default() -> Self {
        Section::IBeam { h: 0.250, b: 0.120, t_web: 0.006, t_flange: 0.008 }
    }
}

impl SectionProperties {
    /// Polar second moment `Iy + Iz` (m4), used for the torsional term of the geometric stiffness.
    pub fn polar(&self) -> f64 {
        self.iy + self.iz
    }

    /// Mass per metre (kg/m) for density `rho` (kg/m3).
    pub fn mass_per_m(&self, rho: f64) -> f64 {
        self.area * rho
    }

    /// Checks that every constant is finite and > 0.
    ///
    /// # Errors
    /// [`Error::FrameSection`] naming the constant.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in
            [("A", self.area), ("Iy", self.iy), ("Iz", self.iz), ("J", self.j), ("Wy", self.wy), ("Wz", self.wz)]
        {
            if !(v.is_finite() && v > 0.0) {
                return Err(section_error(format!("{name} = {v}; every section constant must be finite and > 0")));
            }
        }
        Ok(())
    }
}

fn section_error(reason: String) -> Error {
    Error::FrameSection { reason }
}

fn check_dims(dims: &[(&str, f64)]) -> Result<()> {
    for &(name, v) in dims {
        if !(v.is_finite() && v > 0.0) {
            return Err(section_error(format!("{name} = {v} m; every dimension must be finite and > 0")));
        }
    }
    Ok(())
}

impl Section {
    /// The section constants.
    ///
    /// # Errors
    /// [`Error::FrameSection`] for zero, negative or non-finite dimensions, or walls too thick for the
    /// outline (`2 t_flange >= h`, `t_web > b`, `2 t >= min(h, b)`, `2 t >= d`).
    pub fn properties(&self) -> Result<SectionProperties> {
        let p = match *self {
            Section::IBeam { h, b, t_web, t_flange } => {
                check_dims(&[("h", h), ("b", b), ("t_web", t_web), ("t_flange", t_flange)])?;
                if 2.0 * t_flange >= h || t_web > b {
                    return Err(section_error(format!(
                        "I-section h={h} b={b} t_web={t_web} t_flange={t_flange} m: need 2 t_flange < h and t_web <= b"
                    )));
                }
                let hw = h - 2.0 * t_flange;
                let iy = (b * h.powi(3) - (b - t_web) * hw.powi(3)) / 12.0;
                let iz = (2.0 * t_flange * b.powi(3) + hw * t_web.powi(3)) / 12.0;
                SectionProperties {
                    area: 2.0 * b * t_flange + hw * t_web,
                    iy,
                    iz,
                    j: (2.0 * b * t_flange.powi(3) + hw * t_web.powi(3)) / 3.0,
                    wy: 2.0 * iy / h,
                    wz: 2.0 * iz / b,
                }
            }
            Section::Rhs { h, b, t } => {
                check_dims(&[("h", h), ("b", b), ("t", t)])?;
                if 2.0 * t >= h.min(b) {
                    return Err(section_error(format!("RHS h={h} b={b} t={t} m: need 2 t < min(h, b)")));
                }
                let (hi, bi) = (h - 2.0 * t, b - 2.0 * t);
                let iy = (b * h.powi(3) - bi * hi.powi(3)) / 12.0;
                let iz = (h * b.powi(3) - hi * bi.powi(3)) / 12.0;
                let (hm, bm) = (h - t, b - t);
                SectionProperties {
                    area: h * b - hi * bi,
                    iy,
                    iz,
                    j: 4.0 * (hm * bm).powi(2) * t / (2.0 * (hm + bm)),
                    wy: 2.0 * iy / h,
                    wz: 2.0 * iz / b,
                }
            }
            Section::Chs { d, t } => {
                check_dims(&[("d", d), ("t", t)])?;
                if 2.0 * t >= d {
                    return Err(section_error(format!("CHS d={d} t={t} m: need 2 t < d")));
                }
                let di = d - 2.0 * t;
                let i = std::f64::consts::PI / 64.0 * (d.powi(4) - di.powi(4));
                let dm = d - t;
                SectionProperties {
                    area: std::f64::consts::PI / 4.0 * (d * d - di * di),
                    iy: i,
                    iz: i,
                    // Bredt: A_m = pi dm^2 / 4, p = pi dm  ->  J = pi dm^3 t / 4.
                    j: std::f64::consts::PI * dm.powi(3) * t / 4.0,
                    wy: 2.0 * i / d,
                    wz: 2.0 * i / d,
                }
            }
            Section::Given(p) => p,
        };
        p.validate()?;
        Ok(p)
    }

    /// Parses `H250x120x6x8` / `I250x120x6x8` (h x b x t_web x t_flange), `RHS200x100x8`
    /// (h x b x t), `SHS150x6`, `CHS168.3x8` (d x t), all millimetres, case-insensitive; or the
    /// properties given directly in SI units, `A=..,Iy=..,Iz=..,J=..,Wy=..,Wz=..` (m2, m4, m3;
    /// `Iy` the strong axis), e.g. `A=3.324e-3,Iy=3.16e-5,Iz=2.31e-6,J=8.9e-8,Wy=2.53e-4,Wz=3.85e-5`.
    ///
    /// # Errors
    /// [`Error::UnknownName`] for an unknown prefix or property, [`Error::FrameSection`] for a wrong
    /// number of dimensions, a missing property or bad values.
    pub fn parse(text: &str) -> Result<Section> {
        if text.contains('=') {
            return Self::parse_given(text);
        }
        let s = text.trim().to_ascii_uppercase();
        let (prefix, rest) = s.split_at(s.find(|c: char| c.is_ascii_digit() || c == '.').unwrap_or(s.len()));
        let dims: Vec<f64> = rest
            .split('X')
            .map(|d| d.trim().parse::<f64>().map(|v| v * 1e-3))
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| section_error(format!("`{text}`: dimensions must be numbers in mm separated by `x`")))?;
        let need = |n: usize| -> Result<()> {
            if dims.len() == n {
                Ok(())
            } else {
                Err(section_error(format!("`{text}`: {prefix} takes {n} dimensions in mm, got {}", dims.len())))
            }
        };
        let section = match prefix {
            "H" | "I" => {
                need(4)?;
                Section::IBeam { h: dims[0], b: dims[1], t_web: dims[2], t_flange: dims[3] }
            }
            "RHS" => {
                need(3)?;
                Section::Rhs { h: dims[0], b: dims[1], t: dims[2] }
            }
            "SHS" => {
                need(2)?;
                Section::Rhs { h: dims[0], b: dims[0], t: dims[1] }
            }
            "CHS" => {
                need(2)?;
                Section::Chs { d: dims[0], t: dims[1] }
            }
            _ => {
                return Err(Error::UnknownName {
                    kind: "section".into(),
                    name: text.into(),
                    known: "H<h>x<b>x<tw>x<tf>, I.., RHS<h>x<b>x<t>, SHS<a>x<t>, CHS<d>x<t> (mm)".into(),
                })
            }
        };
        section.properties()?;
        Ok(section)
    }

    /// The `A=..,Iy=..,Iz=..,J=..,Wy=..,Wz=..` form of [`Section::parse`].
    fn parse_given(text: &str) -> Result<Section> {
        const KEYS: [&str; 6] = ["a", "iy", "iz", "j", "wy", "wz"];
        let mut values = [None; 6];
        for kv in text.split(',') {
            let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
            let key = k.trim().to_ascii_lowercase();
            let slot = KEYS.iter().position(|&name| name == key).ok_or_else(|| Error::UnknownName {
                kind: "section property".into(),
                name: k.trim().into(),
                known: "A, Iy, Iz, J, Wy, Wz (m2, m4, m3)".into(),
            })?;
            let value: f64 =
                v.trim().parse().map_err(|_| section_error(format!("`{text}`: `{kv}` must be key=number (SI)")))?;
            values[slot] = Some(value);
        }
        let get = |i: usize| {
            values[i].ok_or_else(|| {
                section_error(format!(
                    "`{text}`: {} is missing (give A, Iy, Iz, J, Wy and Wz)",
                    ["A", "Iy", "Iz", "J", "Wy", "Wz"][i]
                ))
            })
        };
        let section = Section::Given(SectionProperties {
            area: get(0)?,
            iy: get(1)?,
            iz: get(2)?,
            j: get(3)?,
            wy: get(4)?,
            wz: get(5)?,
        });
        section.properties()?;
        Ok(section)
    }

    /// A short label, e.g. `H250x120x6x8` (mm), or the [`Section::parse`] form of given
    /// properties.
    pub fn label(&self) -> String {
        let mm = |v: f64| format!("{}", (v * 1e3 * 1e6).round() / 1e6);
        match *self {
            Section::IBeam { h, b, t_web, t_flange } => {
                format!("H{}x{}x{}x{}", mm(h), mm(b), mm(t_web), mm(t_flange))
            }
            Section::Rhs { h, b, t } => format!("RHS{}x{}x{}", mm(h), mm(b), mm(t)),
            Section::Chs { d, t } => format!("CHS{}x{}", mm(d), mm(t)),
            Section::Given(p) => {
                format!("A={},Iy={},Iz={},J={},Wy={},Wz={}", p.area, p.iy, p.iz, p.j, p.wy, p.wz)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn default_i_section_by_hand() {
        let p = Section::default().properties().unwrap();
        // A = 2*120*8 + 234*6 = 3324 mm2
        assert!(rel(p.area, 3324e-6) < 1e-12);
        // Iy = (120*250^3 - 114*234^3)/12 mm4
        assert!(rel(p.iy, (120.0 * 250f64.powi(3) - 114.0 * 234f64.powi(3)) / 12.0 * 1e-12) < 1e-12);
        assert!(rel(p.iz, (2.0 * 8.0 * 120f64.powi(3) + 234.0 * 216.0) / 12.0 * 1e-12) < 1e-12);
        assert!(rel(p.j, (2.0 * 120.0 * 512.0 + 234.0 * 216.0) / 3.0 * 1e-12) < 1e-12);
        assert!(rel(p.wy, 2.0 * p.iy / 0.25) < 1e-15);
        assert!(p.iy > p.iz);
    }

    #[test]
    fn hollow_sections_by_hand() {
        let r = Section::parse("RHS200x100x8").unwrap().properties().unwrap();
        assert!(rel(r.area, (200.0 * 100.0 - 184.0 * 84.0) * 1e-6) < 1e-12);
        assert!(rel(r.j, 4.0 * (192.0f64 * 92.0).powi(2) * 8.0 / (2.0 * (192.0 + 92.0)) * 1e-12) < 1e-12);
        let c = Section::parse("chs168.3x8").unwrap().properties().unwrap();
        let (d, di) = (0.1683f64, 0.1523f64);
        assert!(rel(c.iy, std::f64::consts::PI / 64.0 * (d.powi(4) - di.powi(4))) < 1e-12);
        // Bredt's J of a thin tube is close to the exact polar moment 2I.
        assert!(rel(c.j, 2.0 * c.iy) < 0.01);
        assert_eq!(Section::parse("SHS150x6").unwrap(), Section::Rhs { h: 0.15, b: 0.15, t: 0.006 });
    }

    #[test]
    fn parse_round_trips_the_label() {
        let s = Section::parse("H250x120x6x8").unwrap();
        assert_eq!(s, Section::default());
        assert_eq!(s.label(), "H250x120x6x8");
        assert_eq!(Section::parse("CHS168.3x8").unwrap().label(), "CHS168.3x8");
        let p = Section::default().properties().unwrap();
        let given = Section::Given(p);
        assert_eq!(Section::parse(&given.label()).unwrap(), given);
        let text = "a=3e-3, IY=3e-5,Iz=2e-6,J=9e-8,Wy=2.5e-4,wz=3.8e-5";
        let read = SectionProperties { area: 3e-3, iy: 3e-5, iz: 2e-6, j: 9e-8, wy: 2.5e-4, wz: 3.8e-5 };
        assert_eq!(Section::parse(text).unwrap(), Section::Given(read));
    }

    #[test]
    fn bad_sections_are_errors() {
        assert!(matches!(Section::parse("X100x10"), Err(Error::UnknownName { .. })));
        assert!(matches!(Section::parse("H250x120x6"), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse("H250x0x6x8"), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse("RHSaxb"), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse("CHS100x50"), Err(Error::FrameSection { .. })));
        assert!(Section::IBeam { h: -0.2, b: 0.1, t_web: 0.01, t_flange: 0.01 }.properties().is_err());
        assert!(Section::Rhs { h: 0.2, b: f64::NAN, t: 0.01 }.properties().is_err());
        let given = SectionProperties { area: 1e-3, iy: 1e-6, iz: 1e-6, j: 0.0, wy: 1e-5, wz: 1e-5 };
        assert!(matches!(Section::Given(given).properties(), Err(Error::FrameSection { .. })));
        let full = "A=3e-3,Iy=3e-5,Iz=2e-6,J=9e-8,Wy=2.5e-4,Wz=3.8e-5";
        assert!(matches!(Section::parse(&full.replace(",Wz=3.8e-5", "")), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse(&full.replace("J=9e-8", "J=x")), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse(&full.replace("J=9e-8", "J=-1")), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse(&full.replace("J=9e-8", "J=nan")), Err(Error::FrameSection { .. })));
        assert!(matches!(Section::parse(&full.replace("J=", "K=")), Err(Error::UnknownName { .. })));
    }
}
