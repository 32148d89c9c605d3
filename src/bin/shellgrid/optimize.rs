//! `shellgrid optimize`: NSGA-II on a built-in benchmark (the gridshell genome's `CONFIG.json` form joins
//! these arguments as an optional positional argument that conflicts with `--benchmark`).

use crate::common::CliResult;
use clap::builder::PossibleValuesParser;
use serde_json::json;
use shellgrid::optimize::benchmarks::{benchmark, benchmark_names};
use shellgrid::optimize::output::{front_table, read_run, write_run};
use shellgrid::optimize::progress::ProgressBar;
use shellgrid::optimize::{optimize, pick_designs, resume, OptimizeOptions, Progress};
use shellgrid::Error;
use std::ops::ControlFlow;
use std::path::PathBuf;

/// Number of labelled designs picked from the front (A1..A8).
const PICKS: usize = 8;

/// Multi-objective optimisation with NSGA-II.
#[derive(clap::Args)]
pub struct Args {
    /// Built-in benchmark problem (hypervolume reference point 1.1 per objective).
    #[arg(long, required = true, value_parser = PossibleValuesParser::new(benchmark_names().iter().copied()))]
    pub benchmark: Option<String>,
    /// Seed of the random streams (same seed, same result, on any number of threads) [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Population size (>= 2) [default: 100].
    #[arg(long)]
    pub population: Option<usize>,
    /// Generations, the initial population counting as the first (budget = population x generations)
    /// [default: 100].
    #[arg(long)]
    pub generations: Option<usize>,
    /// Continue the run saved in this directory (its front.json options and history.csv); the result equals
    /// one uninterrupted run. Give a larger --generations to extend it; outputs go to -o (default: DIR).
    #[arg(long, value_name = "DIR")]
    pub resume: Option<PathBuf>,
    /// Stop after this many evaluations.
    #[arg(long)]
    pub max_evaluations: Option<usize>,
    /// Stop starting new generations after this many seconds.
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// Worker threads for evaluation (default: rayon's, all cores); the result does not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write pareto.csv, history.csv, front.json and pareto.svg into this directory.
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the subcommand.
pub fn run(args: Args) -> CliResult {
    let name = args.benchmark.clone().unwrap_or_default();
    let problem = benchmark(&name)?;
    let n_obj = problem.objective_names().len();
    let (base, previous) = match &args.resume {
        Some(dir) => {
            let (opts, history) = read_run(dir, problem.as_ref())?;
            (opts, Some(history))
        }
        None => (OptimizeOptions { reference_point: Some(vec![1.1; n_obj]), ..OptimizeOptions::default() }, None),
    };
    let opts = OptimizeOptions {
        population: args.population.unwrap_or(base.population),
        generations: args.generations.unwrap_or(base.generations),
        max_evaluations: args.max_evaluations.or(base.max_evaluations),
        time_limit_s: args.time_limit.or(base.time_limit_s),
        seed: args.seed.unwrap_or(base.seed),
        ..base
    };
    let output = args.output.clone().or(args.resume.clone());
    let mut bar = ProgressBar::stderr();
    let mut go = || {
        let callback = |p: &Progress| {
            bar.update(p);
            ControlFlow::Continue(())
        };
        match &previous {
            Some(history) => resume(problem.as_ref(), &opts, history, callback),
            None => optimize(problem.as_ref(), &opts, callback),
        }
    };
    let result = match args.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| Error::invalid("threads", e.to_string()))?
            .install(go),
        None => go(),
    }?;
    bar.finish();
    let picks = pick_designs(&result.front_objectives(), PICKS);
    if let Some(dir) = &output {
        write_run(dir, problem.as_ref(), &opts, &result, &picks)?;
    }
    let hv = result.final_hypervolume().unwrap_or(0.0);
    if args.json {
        let summary = json!({
            "benchmark": name,
            "seed": opts.seed,
            "population": opts.population,
            "generations": result.generations.len(),
            "evaluations": result.evaluations(),
            "seconds": result.seconds,
            "hypervolume": hv,
            "reference_point": result.reference_point,
            "front_size": result.front.len(),
            "stop_reason": result.stop_reason,
        });
        println!("{summary}");
    } else {
        if output.is_some() {
            print!("{}", front_table(problem.as_ref(), &result, &picks));
        }
        println!(
            "benchmark {name}: population {}, {} generations, seed {}",
            opts.population,
            result.generations.len(),
            opts.seed
        );
        println!("hypervolume {hv:.6} (reference point {:?})", result.reference_point.as_deref().unwrap_or(&[]));
        println!(
            "{} evaluations in {:.4} s; front of {} designs",
            result.evaluations(),
            result.seconds,
            result.front.len()
        );
        if let Some(dir) = &output {
            println!("wrote pareto.csv, history.csv, front.json, pareto.svg to {}", dir.display());
        }
    }
    Ok(())
}
