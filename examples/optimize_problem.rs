//! Implementing [`Problem`] for your own model and optimising it with NSGA-II.
//!
//! A 4 m aluminium cantilever with a 5 kN tip load and a rectangular hollow section: genes are the depth
//! and width (stepped like Grasshopper sliders) and the wall thickness (a choice among stock sizes);
//! objectives are mass per metre and tip deflection; the bending stress must stay below 160 MPa. Sections
//! whose walls meet in the middle cannot be made: they are invalid designs, not errors.
//!
//! Run: `cargo run --release --example optimize_problem -- /tmp/beam` (writes pareto.csv, history.csv,
//! front.json and pareto.svg there).

use shellgrid::optimize::output::{front_table, write_run};
use shellgrid::optimize::{optimize, pick_designs, Evaluation, GeneSpec, OptimizeOptions, Problem};
use std::ops::ControlFlow;

const LENGTH_MM: f64 = 4000.0;
const LOAD_N: f64 = 5000.0;
const E_MPA: f64 = 70_000.0;
const DENSITY_KG_MM3: f64 = 2.7e-6;
const STRESS_LIMIT_MPA: f64 = 160.0;
const WALLS_MM: [f64; 4] = [3.0, 4.0, 6.0, 8.0];

struct Cantilever {
    genes: Vec<GeneSpec>,
    objectives: Vec<String>,
    constraints: Vec<String>,
}

impl Cantilever {
    fn new() -> Self {
        Cantilever {
            genes: vec![
                GeneSpec::stepped("depth_mm", 60.0, 400.0, 10.0),
                GeneSpec::stepped("width_mm", 15.0, 300.0, 5.0),
                GeneSpec::choice("wall", WALLS_MM.len() as u32),
            ],
            objectives: vec!["mass_kg_per_m".into(), "deflection_mm".into()],
            constraints: vec!["stress_over_limit_mpa".into()],
        }
    }
}

impl Problem for Cantilever {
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
        let (h, b, t) = (x[0], x[1], WALLS_MM[x[2] as usize]);
        if 2.0 * t >= b.min(h) {
            return Evaluation::invalid(2, 1, format!("walls of {t} mm close a {b} x {h} mm section"));
        }
        let (hi, bi) = (h - 2.0 * t, b - 2.0 * t);
        let area = b * h - bi * hi;
        let inertia = (b * h.powi(3) - bi * hi.powi(3)) / 12.0;
        let stress = LOAD_N * LENGTH_MM * (h / 2.0) / inertia;
        let deflection = LOAD_N * LENGTH_MM.powi(3) / (3.0 * E_MPA * inertia);
        let mass_per_m = area * DENSITY_KG_MM3 * 1000.0;
        Evaluation::ok(vec![mass_per_m, deflection], vec![stress - STRESS_LIMIT_MPA])
    }
}

fn main() -> Result<(), shellgrid::Error> {
    let problem = Cantilever::new();
    let opts = OptimizeOptions { population: 60, generations: 40, seed: 7, ..Default::default() };
    let result = optimize(&problem, &opts, |p| {
        if p.stats.generation % 10 == 0 {
            eprintln!(
                "generation {}: {} evaluations, front {}",
                p.stats.generation, p.stats.evaluations, p.stats.front_size
            );
        }
        ControlFlow::Continue(())
    })?;
    let picks = pick_designs(&result.front_objectives(), 8);
    print!("{}", front_table(&problem, &result, &picks));
    if let Some(dir) = std::env::args().nth(1) {
        write_run(std::path::Path::new(&dir), &problem, &opts, &result, &picks)?;
        println!("wrote {dir}/pareto.svg and friends");
    }
    Ok(())
}
