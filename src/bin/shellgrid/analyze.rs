//! `shellgrid analyze`: the grid as a rigid-jointed space frame (strain energy, displacements,
//! utilisation, mass, buckling), optionally exporting the FE model as JSON.

use crate::common::CliResult;
use shellgrid::frame::{
    analyze, write_fe_model, BucklingOptions, GridLoadCase, KgTorsion, Material, Section, StructureOptions,
    SupportKind, SupportSpec,
};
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
    /// Model units: mm, cm, m, in, ft, or metres per unit as a number (default m; built-ins: their own).
    #[arg(long)]
    units: Option<String>,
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
    fe_model: Option<PathBuf>,
    /// Run the analysis this many times and report the fastest (for timing).
    #[arg(long, default_value_t = 1)]
    repeat: usize,
    /// Print a JSON report instead of text.
    #[arg(long)]
    json: bool,
}

fn parse_units(text: &str) -> Result<f64, Error> {
    match text.trim().to_ascii_lowercase().as_str() {
        "mm" => Ok(0.001),
        "cm" => Ok(0.01),
        "m" => Ok(1.0),
        "in" => Ok(0.0254),
        "ft" => Ok(0.3048),
        other => other.parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0).ok_or_else(|| Error::UnknownName {
            kind: "unit".into(),
            name: text.into(),
            known: "mm, cm, m, in, ft, or metres per model unit".into(),
        }),
    }
}

pub fn run(args: Args) -> CliResult {
    let builtin = args.builtin.as_deref().map(surfaces::builtin_cached).transpose()?;
    let mesh = match (builtin, &args.grid) {
        (Some(b), _) => b.mesh.clone(),
        (None, Some(path)) => shellgrid::mesh::io::read_mesh(path)?.0,
        (None, None) => return Err(Error::invalid("GRID", "give a grid file or --builtin NAME")),
    };
    let model_unit_m = match (&args.units, builtin) {
        (Some(u), _) => parse_units(u)?,
        (None, Some(b)) => b.model_unit_m,
        (None, None) => 1.0,
    };
    let supports = match (&args.supports, builtin) {
        (Some(s), _) => SupportSpec::parse(s)?,
        (None, Some(b)) => SupportSpec::Points(b.supports.clone()),
        (None, None) => SupportSpec::default(),
    };
    let torsion = match args.kg_torsion.to_ascii_lowercase().as_str() {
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
        section: Section::parse(&args.section)?,
        material: Material::parse(&args.material)?,
        load_cases: vec![GridLoadCase {
            area_load_kn_m2: args.load,
            on_plan: args.plan_load,
            self_weight: args.self_weight,
            ..Default::default()
        }],
        model_unit_m,
        supports,
        support_kind: SupportKind::parse(&args.support_kind)?,
        support_tolerance: args.support_tolerance,
        member_normals: None,
        buckling: BucklingOptions { modes: args.buckling, subdivisions: args.subdivisions, torsion, case: 0 },
    };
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
    if args.buckling > 0 {
        let (t, r) = time(&opts)?;
        buckling_seconds = Some(t);
        result = r;
    }
    if let Some(path) = &args.fe_model {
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
        println!("nodes {}  members {}  free DOFs {}", result.n_nodes, result.n_members, result.n_free_dofs);
        for s in &result.supports {
            println!("support at node {} (snap distance {:.3} model units)", s.node, s.snap_distance);
        }
        println!(
            "strain energy U       {:.6e} J (element sum {:.6e} J, rel. diff {:.1e})",
            c.strain_energy_j, c.element_energy_j, c.energy_relative_difference
        );
        println!("equilibrium residual  {:.1e}", c.equilibrium_residual);
        println!("max displacement      {:.6e} m at node {}", c.max_displacement_m, c.max_displacement_node);
        println!(
            "max stress            {:.4e} Pa, utilisation {:.4} (member {})",
            c.max_stress_pa, c.max_utilisation, c.max_utilisation_member
        );
        println!("mass                  {:.3} kg", result.mass_kg);
        if let Some(b) = &result.buckling {
            println!(
                "buckling factors      {:?} ({} subdivisions, converged {})",
                b.factors, b.subdivisions, b.converged
            );
        }
        println!(
            "time                  {:.3} ms static{}",
            static_seconds * 1e3,
            buckling_seconds.map(|t| format!(", {:.3} ms with buckling", t * 1e3)).unwrap_or_default()
        );
    }
    Ok(())
}
