//! `shellgrid analyze`: the grid as a rigid-jointed space frame (strain energy, displacements,
//! utilisation, mass, buckling), optionally exporting the FE model as JSON.

use crate::common::CliResult;
use shellgrid::frame::{
    analyze, write_fe_model, BucklingOptions, GridLoadCase, KgTorsion, Material, Section, StructureOptions,
    SupportKind, SupportSpec,
};
use shellgrid::mesh::Point;
use shellgrid::{surfaces, Error};
use std::path::PathBuf;

/// Analyse a triangle grid (its edges are the members) as a space frame.
#[derive(clap::Args)]
pub struct Args {
    /// The grid mesh (OBJ); or use --builtin.
    #[arg(required_unless_present = "builtin", conflicts_with = "builtin")]
    grid: Option<PathBuf>,
    /// Use a built-in roof's input mesh as the grid (case-study, dome, saddle, courtyard); its
    /// units and suggested supports are the defaults.
    #[arg(long)]
    builtin: Option<String>,
    /// Model units: mm, cm or m (default m; built-ins: their own).
    #[arg(long)]
    units: Option<String>,
    /// The structural model.
    #[command(flatten)]
    structure: StructureArgs,
    /// Run the analysis this many times and report the fastest (for timing).
    #[arg(long, default_value_t = 1)]
    repeat: usize,
    /// Print a JSON report instead of text.
    #[arg(long)]
    json: bool,
}

/// The structural model options, shared by `shellgrid analyze` and `shellgrid grid --analyze`.
#[derive(clap::Args)]
pub struct StructureArgs {
    /// Supports: `auto:N` (N nodes evenly along the outer boundary) or points `x,y,z;x,y,z;...`
    /// (model units, snapped to the nearest boundary node). Default: auto:6, or the built-in's points.
    #[arg(long)]
    supports: Option<String>,
    /// Support kind: hinged (translations fixed) or fixed (all six DOFs).
    #[arg(long, default_value = "hinged")]
    support_kind: String,
    /// Largest snap distance of support points, model units (default: the mean member length).
    #[arg(long)]
    support_tolerance: Option<f64>,
    /// Area load in kN/m2 (global -Z).
    #[arg(long, default_value_t = 1.0)]
    load: f64,
    /// Apply the area load to the plan projection instead of the surface area.
    #[arg(long)]
    plan_load: bool,
    /// Add the members' self-weight.
    #[arg(long)]
    self_weight: bool,
    /// Member section: H<h>x<b>x<tw>x<tf>, RHS<h>x<b>x<t>, SHS<a>x<t>, CHS<d>x<t> (mm).
    #[arg(long, default_value = "H250x120x6x8")]
    section: String,
    /// Material: 6061-T6, S355, or E=..,nu=..,G=..,rho=..,fy=.. (SI).
    #[arg(long, default_value = "6061-T6")]
    material: String,
    /// Number of buckling modes (0 = none).
    #[arg(long, default_value_t = 0)]
    buckling: usize,
    /// Elements per member in the buckling analysis.
    #[arg(long, default_value_t = 2)]
    subdivisions: usize,
    /// Torsional term of the geometric stiffness: omit or polar.
    #[arg(long, default_value = "omit")]
    kg_torsion: String,
    /// Write the FE model with its results as JSON.
    #[arg(long)]
    pub fe_model: Option<PathBuf>,
}

pub fn run(args: Args) -> CliResult {
    let builtin = args.builtin.as_deref().map(surfaces::builtin_cached).transpose()?;
    let mesh = match (builtin, &args.grid) {
        (Some(b), _) => b.mesh.clone(),
        (None, Some(path)) => shellgrid::mesh::io::read_mesh(path)?.0,
        (None, None) => return Err(Error::invalid("GRID", "give a grid file or --builtin NAME")),
    };
    let model_unit_m = match (&args.units, builtin) {
        (Some(u), _) => shellgrid::surface::model_unit_m(u)?,
        (None, Some(b)) => b.model_unit_m,
        (None, None) => 1.0,
    };
    let opts = args.structure.options(model_unit_m, builtin.map(|b| &b.supports[..]))?;
    let static_only = StructureOptions { buckling: BucklingOptions { modes: 0, ..opts.buckling }, ..opts.clone() };
    let time = |o: &StructureOptions| -> Result<(f64, shellgrid::frame::FrameResult), Error> {
        let mut best = f64::INFINITY;
        let mut result = None;
        for _ in 0..args.repeat.max(1) {
            let t = std::time::Instant::now();
            let r = analyze(&mesh, o)?;
            best = best.min(t.elapsed().as_secs_f64());
            result = Some(r);
        }
        Ok((best, result.expect("at least one run")))
    };
    let (static_seconds, mut result) = time(&static_only)?;
    let mut buckling_seconds = None;
    if args.structure.buckling > 0 {
        let (t, r) = time(&opts)?;
        buckling_seconds = Some(t);
        result = r;
    }
    if let Some(path) = &args.structure.fe_model {
        write_fe_model(&result, model_unit_m, path)?;
    }
    let c = &result.cases[0];
    if args.json {
        let report = serde_json::json!({
            "nodes": result.n_nodes,
            "members": result.n_members,
            "free_dofs": result.n_free_dofs,
            "mass_kg": result.mass_kg,
            "strain_energy_J": c.strain_energy_j,
            "element_energy_J": c.element_energy_j,
            "energy_relative_difference": c.energy_relative_difference,
            "equilibrium_residual": c.equilibrium_residual,
            "max_displacement_m": c.max_displacement_m,
            "max_displacement_node": c.max_displacement_node,
            "max_stress_Pa": c.max_stress_pa,
            "max_utilisation": c.max_utilisation,
            "max_utilisation_member": c.max_utilisation_member,
            "applied_resultant": c.applied_resultant,
            "reaction_resultant": c.reaction_resultant,
            "supports": result.supports,
            "buckling": result.buckling.as_ref().map(|b| serde_json::json!({
                "factors": b.factors, "converged": b.converged, "subdivisions": b.subdivisions,
                "torsion": b.torsion, "dofs": b.n_dofs, "lanczos_steps": b.lanczos_steps})),
            "seconds_static": static_seconds,
            "seconds_with_buckling": buckling_seconds,
            "model_unit_m": model_unit_m,
            "section": opts.section.label(),
            "material": opts.material.name,
        });
        println!("{}", serde_json::to_string_pretty(&report).expect("a JSON value serialises"));
    } else {
        print!("{}", summary_text(&result));
        println!(
            "time                  {:.3} ms static{}",
            static_seconds * 1e3,
            buckling_seconds.map(|t| format!(", {:.3} ms with buckling", t * 1e3)).unwrap_or_default()
        );
    }
    Ok(())
}

impl StructureArgs {
    /// The analysis options for a grid in `model_unit_m`; `default_supports` (a built-in roof's
    /// points) apply when `--supports` is not given, else `auto:6`.
    pub fn options(&self, model_unit_m: f64, default_supports: Option<&[Point]>) -> Result<StructureOptions, Error> {
        let supports = match (&self.supports, default_supports) {
            (Some(s), _) => SupportSpec::parse(s)?,
            (None, Some(points)) => SupportSpec::Points(points.to_vec()),
            (None, None) => SupportSpec::default(),
        };
        let torsion = match self.kg_torsion.to_ascii_lowercase().as_str() {
            "omit" => KgTorsion::Omit,
            "polar" => KgTorsion::PolarRadius,
            other => {
                return Err(Error::UnknownName {
                    kind: "kg torsion".into(),
                    name: other.into(),
                    known: "omit, polar".into(),
                })
            }
        };
        let opts = StructureOptions {
            section: Section::parse(&self.section)?,
            material: Material::parse(&self.material)?,
            load_cases: vec![GridLoadCase {
                area_load_kn_m2: self.load,
                on_plan: self.plan_load,
                self_weight: self.self_weight,
                ..Default::default()
            }],
            model_unit_m,
            supports,
            support_kind: SupportKind::parse(&self.support_kind)?,
            support_tolerance: self.support_tolerance,
            member_normals: None,
            buckling: BucklingOptions { modes: self.buckling, subdivisions: self.subdivisions, torsion, case: 0 },
        };
        Ok(opts)
    }
}

/// The text summary of an analysis (counts, supports, energy, displacement, stress, mass, buckling).
pub fn summary_text(result: &shellgrid::frame::FrameResult) -> String {
    use std::fmt::Write as _;
    let case = &result.cases[0];
    let mut out = String::new();
    let _ = writeln!(out, "nodes {}  members {}  free DOFs {}", result.n_nodes, result.n_members, result.n_free_dofs);
    for s in &result.supports {
        let _ = writeln!(out, "support at node {} (snap distance {:.3} model units)", s.node, s.snap_distance);
    }
    let _ = writeln!(
        out,
        "strain energy U       {:.6e} J (element sum {:.6e} J, rel. diff {:.1e})",
        case.strain_energy_j, case.element_energy_j, case.energy_relative_difference
    );
    let _ = writeln!(out, "equilibrium residual  {:.1e}", case.equilibrium_residual);
    let _ =
        writeln!(out, "max displacement      {:.6e} m at node {}", case.max_displacement_m, case.max_displacement_node);
    let _ = writeln!(
        out,
        "max stress            {:.4e} Pa, utilisation {:.4} (member {})",
        case.max_stress_pa, case.max_utilisation, case.max_utilisation_member
    );
    let _ = writeln!(out, "mass                  {:.3} kg", result.mass_kg);
    if let Some(b) = &result.buckling {
        let _ = writeln!(
            out,
            "buckling factors      {:?} ({} subdivisions, converged {})",
            b.factors, b.subdivisions, b.converged
        );
    }
    out
}
