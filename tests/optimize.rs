//! Integration tests of the optimiser: hypervolume against closed forms, determinism across thread
//! counts, exact resume, constraints and invalid designs, quantisation, bad input, cancel, outputs, and
//! the issue-7 bar against pymoo's NSGA-II (release mode).

use shellgrid::optimize::benchmarks::{benchmark, Dtlz2, Tnk, Zdt, ZdtVariant};
use shellgrid::optimize::output::{front_json, front_table, write_run};
use shellgrid::optimize::rng::Rng;
use shellgrid::optimize::{
    evaluate_batch, hypervolume, optimize, pick_designs, resume, EvalStatus, Evaluation, GeneSpec, History,
    OptimizeOptions, Problem, RunResult, StopReason, TournamentRule, Truncation,
};
use shellgrid::Error;
use std::ops::ControlFlow;

fn go(_: &shellgrid::optimize::Progress) -> ControlFlow<()> {
    ControlFlow::Continue(())
}

fn small(seed: u64) -> OptimizeOptions {
    OptimizeOptions {
        population: 40,
        generations: 30,
        seed,
        reference_point: Some(vec![1.1, 1.1]),
        ..Default::default()
    }
}

/// Bitwise equality of two runs' histories and fronts (NaN-safe).
fn assert_same_run(a: &RunResult, b: &RunResult) {
    assert_eq!(a.history.records.len(), b.history.records.len());
    for (i, (x, y)) in a.history.records.iter().zip(&b.history.records).enumerate() {
        let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
        assert_eq!(x.generation, y.generation, "row {i}");
        assert_eq!(bits(&x.genes), bits(&y.genes), "row {i}");
        assert_eq!(bits(&x.evaluation.objectives), bits(&y.evaluation.objectives), "row {i}");
        assert_eq!(x.evaluation.status, y.evaluation.status, "row {i}");
    }
    assert_eq!(a.front, b.front);
    assert_eq!(a.population, b.population);
    let hv = |r: &RunResult| r.generations.iter().map(|g| g.hypervolume.map(f64::to_bits)).collect::<Vec<_>>();
    assert_eq!(hv(a), hv(b));
}

// ---- hypervolume ----------------------------------------------------------------------------------

#[test]
fn hypervolume_of_zdt1_analytic_front_matches_closed_form() {
    // f2 = 1 - sqrt(f1) on [0, 1], reference (1.1, 1.1): HV = int_0^1 (0.1 + sqrt x) dx + 0.1 * 1.1.
    let exact = 0.1 + 2.0 / 3.0 + 0.11;
    let n = 100_000;
    let front: Vec<Vec<f64>> = (0..=n)
        .map(|i| {
            let x = i as f64 / n as f64;
            vec![x, 1.0 - x.sqrt()]
        })
        .collect();
    let hv = hypervolume(&front, &[1.1, 1.1]).unwrap();
    assert!(hv < exact && exact - hv < 1e-3, "{hv} vs {exact}");
    assert!((exact - 0.876_666_666).abs() < 1e-6);
}

#[test]
fn hypervolume_of_dtlz2_sampled_sphere_approaches_closed_form() {
    // Front: unit sphere's positive orthant; reference 1.1: HV = 1.1^3 - pi / 6.
    let exact = 1.1f64.powi(3) - std::f64::consts::PI / 6.0;
    let k = 60;
    let mut front = Vec::new();
    for i in 0..=k {
        for j in 0..=k {
            let (a, b) =
                (i as f64 / k as f64 * std::f64::consts::FRAC_PI_2, j as f64 / k as f64 * std::f64::consts::FRAC_PI_2);
            front.push(vec![a.cos() * b.cos(), a.cos() * b.sin(), a.sin()]);
        }
    }
    let hv = hypervolume(&front, &[1.1; 3]).unwrap();
    assert!(hv < exact && exact - hv < 0.03, "{hv} vs {exact}");
}

#[test]
fn three_d_hypervolume_agrees_with_monte_carlo() {
    let mut rng = Rng::from_seed(21);
    let pts: Vec<Vec<f64>> = (0..60)
        .map(|_| {
            let (a, b) = (rng.uniform(), rng.uniform());
            vec![a, b, (1.0 - a * b).max(0.0) * rng.uniform()]
        })
        .collect();
    let hv = hypervolume(&pts, &[1.0; 3]).unwrap();
    let samples = 400_000;
    let hits = (0..samples)
        .filter(|_| {
            let q = [rng.uniform(), rng.uniform(), rng.uniform()];
            pts.iter().any(|p| p.iter().zip(&q).all(|(a, b)| a <= b))
        })
        .count();
    let p = hits as f64 / samples as f64;
    let sigma = (p * (1.0 - p) / samples as f64).sqrt();
    assert!((hv - p).abs() < 5.0 * sigma, "exact {hv} vs Monte Carlo {p} +- {sigma}");
}

#[test]
fn six_objectives_report_a_seeded_monte_carlo_hypervolume() {
    let problem = Dtlz2::new(12, 6).unwrap();
    let opts = OptimizeOptions { population: 20, generations: 4, reference_point: Some(vec![3.0; 6]), ..small(1) };
    let a = optimize(&problem, &opts, go).unwrap();
    let last = a.generations.last().unwrap();
    assert!(last.hypervolume.unwrap() > 0.0 && last.hypervolume_std_error > 0.0);
    assert!(last.hypervolume_std_error < 0.01 * 3f64.powi(6));
    assert_same_run(&a, &optimize(&problem, &opts, go).unwrap());
    // Three objectives: exact, no error.
    let b = optimize(&Dtlz2::new(12, 3).unwrap(), &OptimizeOptions { reference_point: Some(vec![3.0; 3]), ..opts }, go)
        .unwrap();
    assert_eq!(b.generations.last().unwrap().hypervolume_std_error, 0.0);
}

// ---- determinism and resume -------------------------------------------------------------------------

#[test]
fn same_seed_same_run_on_one_and_two_threads() {
    let problem = Zdt::new(ZdtVariant::Zdt1, 30).unwrap();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| optimize(&problem, &small(3), go).unwrap())
    };
    let (one, two) = (run(1), run(2));
    assert_same_run(&one, &two);
    assert_eq!(one.evaluations(), 40 * 30);
    let other_seed = optimize(&problem, &small(4), go).unwrap();
    assert_ne!(one.history.records[0].genes, other_seed.history.records[0].genes);
}

/// ZDT1 taking at least 30 us per evaluation, so that batches take rayon's parallel path.
struct Slow(Zdt);

impl Problem for Slow {
    fn genes(&self) -> &[GeneSpec] {
        self.0.genes()
    }
    fn objective_names(&self) -> &[String] {
        self.0.objective_names()
    }
    fn constraint_names(&self) -> &[String] {
        self.0.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        std::thread::sleep(std::time::Duration::from_micros(30));
        self.0.evaluate(x)
    }
}

#[test]
fn parallel_batches_give_the_same_run_on_one_and_two_threads() {
    let problem = Slow(Zdt::new(ZdtVariant::Zdt1, 30).unwrap());
    let opts = OptimizeOptions { population: 24, generations: 6, ..small(11) };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| optimize(&problem, &opts, go).unwrap())
    };
    let (one, two) = (run(1), run(2));
    assert_same_run(&one, &two);
    // And the same as the sequential path of the cheap problem.
    assert_same_run(&one, &optimize(&problem.0, &opts, go).unwrap());
}

#[test]
fn resume_after_fewer_generations_equals_uninterrupted_run() {
    let problem = Zdt::new(ZdtVariant::Zdt2, 30).unwrap();
    let full = optimize(&problem, &small(5), go).unwrap();
    let part = optimize(&problem, &OptimizeOptions { generations: 12, ..small(5) }, go).unwrap();
    assert_eq!(part.history.generations(), 12);
    // Through the CSV file form, as the CLI resumes.
    let saved = History::from_csv(&part.history.to_csv(), &problem).unwrap();
    assert_eq!(saved, part.history);
    let mut fresh_evaluations = 0;
    let resumed = resume(&problem, &small(5), &saved, |p| {
        fresh_evaluations = p.stats.evaluations;
        ControlFlow::Continue(())
    })
    .unwrap();
    assert_same_run(&full, &resumed);
    assert_eq!(fresh_evaluations, full.evaluations());
}

#[test]
fn resume_after_cancel_and_after_budget_cut_mid_generation() {
    let problem = Dtlz2::new(12, 3).unwrap();
    let opts = OptimizeOptions { reference_point: Some(vec![1.1; 3]), ..small(8) };
    let full = optimize(&problem, &opts, go).unwrap();
    let cancelled = optimize(&problem, &opts, |p| {
        if p.stats.generation == 6 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    })
    .unwrap();
    assert_eq!(cancelled.stop_reason, StopReason::Cancelled);
    assert_eq!(cancelled.generations.len(), 7);
    assert_same_run(&full, &resume(&problem, &opts, &cancelled.history, go).unwrap());

    // 555 = 13 generations of 40 + 35 of the 14th: resume must evaluate only the 5 missing designs.
    let cut = optimize(&problem, &OptimizeOptions { max_evaluations: Some(555), ..opts.clone() }, go).unwrap();
    assert_eq!(cut.stop_reason, StopReason::Evaluations);
    assert_eq!(cut.evaluations(), 555);
    assert_same_run(&full, &resume(&problem, &opts, &cut.history, go).unwrap());
    // A smaller budget on resume gives the same as an uninterrupted run with that budget.
    let short = OptimizeOptions { max_evaluations: Some(300), ..opts.clone() };
    assert_same_run(&optimize(&problem, &short, go).unwrap(), &resume(&problem, &short, &cut.history, go).unwrap());
}

#[test]
fn resume_with_other_settings_or_problem_is_refused() {
    let problem = Zdt::new(ZdtVariant::Zdt1, 30).unwrap();
    let part = optimize(&problem, &OptimizeOptions { generations: 5, ..small(1) }, go).unwrap();
    let e = resume(&problem, &small(2), &part.history, go).unwrap_err();
    assert!(matches!(e, Error::ResumeMismatch { generation: 0, row: 0, .. }), "{e}");
    let e = resume(&problem, &OptimizeOptions { population: 30, ..small(1) }, &part.history, go).unwrap_err();
    assert!(matches!(e, Error::ResumeMismatch { .. }), "{e}");
    let other = Zdt::new(ZdtVariant::Zdt1, 10).unwrap();
    assert!(matches!(History::from_csv(&part.history.to_csv(), &other), Err(Error::Parse { line: 1, .. })));
    assert!(matches!(resume(&other, &small(1), &part.history, go), Err(Error::ResumeMismatch { .. })));
    // Same names and genes, different function: caught by re-evaluating the first and last rows.
    let zdt2 = Zdt::new(ZdtVariant::Zdt2, 30).unwrap();
    let e = resume(&zdt2, &small(1), &part.history, go).unwrap_err();
    assert!(matches!(e, Error::ResumeMismatch { row: 0, .. }), "{e}");
    assert!(e.to_string().contains("another problem"));
    let broken = part.history.to_csv().replace(",ok,", ",maybe,");
    assert!(matches!(History::from_csv(&broken, &problem), Err(Error::Parse { line: 2, .. })));
}

// ---- constraints, invalid designs, quantisation ------------------------------------------------------

#[test]
fn tnk_front_is_feasible_and_on_the_constraint_boundary() {
    let problem = Tnk::default();
    let opts = OptimizeOptions { population: 100, generations: 100, seed: 2, ..Default::default() };
    let result = optimize(&problem, &opts, go).unwrap();
    let infeasible = result.history.records.iter().filter(|r| !r.evaluation.is_feasible()).count();
    assert!(infeasible > 50, "the constraints must matter: {infeasible} infeasible evaluations");
    assert!(result.front.len() >= 60, "front of {}", result.front.len());
    for r in result.front_records() {
        assert!(r.evaluation.is_feasible());
        // Optimal TNK designs lie on the wavy constraint g1 = 0.
        assert!(r.evaluation.constraints[0] > -0.05, "{:?}", r.evaluation);
    }
    // Reference point derived from the first feasible generation, HV grows.
    let hv: Vec<f64> = result.generations.iter().filter_map(|g| g.hypervolume).collect();
    assert!(hv.len() >= 90 && hv.last().unwrap() > &hv[0]);
}

/// ZDT1 on which designs with x1 > 0.6 cannot be "generated" and x1 in (0.3, 0.31) makes the problem panic.
struct Fragile(Zdt);

impl Problem for Fragile {
    fn genes(&self) -> &[GeneSpec] {
        self.0.genes()
    }
    fn objective_names(&self) -> &[String] {
        self.0.objective_names()
    }
    fn constraint_names(&self) -> &[String] {
        self.0.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if x[0] > 0.3 && x[0] < 0.31 {
            panic!("simulated bug");
        }
        if x[0] > 0.6 {
            return Evaluation::invalid(2, 0, "grid does not fit the surface");
        }
        self.0.evaluate(x)
    }
}

#[test]
fn invalid_and_panicking_designs_never_reach_the_front() {
    let problem = Fragile(Zdt::new(ZdtVariant::Zdt1, 30).unwrap());
    let result = optimize(&problem, &small(6), go).unwrap();
    let invalid: Vec<_> =
        result.history.records.iter().filter(|r| r.evaluation.status == EvalStatus::Invalid).collect();
    assert!(invalid.iter().any(|r| r.evaluation.message.contains("does not fit")));
    assert!(invalid.iter().any(|r| r.evaluation.message.contains("panicked")));
    assert!(!result.front.is_empty());
    for r in result.front_records() {
        assert_eq!(r.evaluation.status, EvalStatus::Ok);
        assert!(r.genes[0] <= 0.6);
    }
}

/// Two stepped reals and one integer; objectives a simple convex pair.
struct Stepped {
    genes: Vec<GeneSpec>,
    names: Vec<String>,
}

impl Stepped {
    fn new(genes: Vec<GeneSpec>) -> Self {
        Stepped { genes, names: vec!["a".into(), "b".into()] }
    }
}

impl Problem for Stepped {
    fn genes(&self) -> &[GeneSpec] {
        &self.genes
    }
    fn objective_names(&self) -> &[String] {
        &self.names
    }
    fn constraint_names(&self) -> &[String] {
        &[]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let s: f64 = x.iter().sum();
        Evaluation::ok(vec![s, x.iter().map(|v| (v - 3.0).powi(2)).sum()], vec![])
    }
}

#[test]
fn genes_stay_on_their_steps_and_designs_are_unique() {
    let problem = Stepped::new(vec![
        GeneSpec::stepped("l", 1800.0, 2000.0, 25.0),
        GeneSpec::stepped("angle", 0.0, 60.0, 0.5),
        GeneSpec::integer("iterations", 0, 20),
    ]);
    let opts = OptimizeOptions { population: 30, generations: 20, seed: 9, ..Default::default() };
    let result = optimize(&problem, &opts, go).unwrap();
    for r in &result.history.records {
        assert_eq!(((r.genes[0] - 1800.0) / 25.0).fract(), 0.0, "{:?}", r.genes);
        assert_eq!((r.genes[1] / 0.5).fract(), 0.0, "{:?}", r.genes);
        assert_eq!(r.genes[2].fract(), 0.0);
        assert!((1800.0..=2000.0).contains(&r.genes[0]) && (0.0..=20.0).contains(&r.genes[2]));
    }
    // Within a generation no design repeats.
    for g in 0..result.history.generations() {
        let mut keys: Vec<Vec<u64>> = result
            .history
            .records
            .iter()
            .filter(|r| r.generation == g)
            .map(|r| r.genes.iter().map(|v| v.to_bits()).collect())
            .collect();
        let n = keys.len();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), n, "duplicate in generation {g}");
    }
}

#[test]
fn a_tiny_gene_space_is_exhausted_without_error() {
    let problem = Stepped::new(vec![GeneSpec::integer("n", 0, 4), GeneSpec::choice("c", 2)]);
    let opts = OptimizeOptions { population: 20, generations: 50, ..Default::default() };
    let result = optimize(&problem, &opts, go).unwrap();
    // 10 designs exist; all are found in the initial population, then nothing new can be made.
    assert_eq!(result.evaluations(), 10);
    assert_eq!(result.stop_reason, StopReason::Exhausted);
}

/// Single objective: the sphere function around 0.3.
struct Sphere(Vec<GeneSpec>, Vec<String>);

impl Problem for Sphere {
    fn genes(&self) -> &[GeneSpec] {
        &self.0
    }
    fn objective_names(&self) -> &[String] {
        &self.1
    }
    fn constraint_names(&self) -> &[String] {
        &[]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        Evaluation::ok(vec![x.iter().map(|v| (v - 0.3) * (v - 0.3)).sum()], vec![])
    }
}

#[test]
fn a_single_objective_converges_and_outputs_still_work() {
    let problem = Sphere((0..5).map(|i| GeneSpec::real(format!("x{i}"), -1.0, 1.0)).collect(), vec!["f".into()]);
    let opts = OptimizeOptions { population: 30, generations: 60, ..Default::default() };
    let result = optimize(&problem, &opts, go).unwrap();
    assert_eq!(result.front.len(), 1);
    let best = result.front_records().next().unwrap().evaluation.objectives[0];
    assert!(best < 1e-3, "best {best}");
    let picks = pick_designs(&result.front_objectives(), 8);
    assert_eq!(picks.len(), 1);
    assert!(shellgrid::optimize::svg::pareto_svg(&result, &picks).contains(">A1</text>"));
}

// ---- bad input, options, cancel ----------------------------------------------------------------------

#[test]
fn bad_input_is_a_typed_error() {
    let bad_gene = Stepped::new(vec![GeneSpec::real("x", 2.0, 1.0)]);
    assert!(matches!(optimize(&bad_gene, &OptimizeOptions::default(), go), Err(Error::InvalidGene { index: 0, .. })));
    let nan_gene = Stepped::new(vec![GeneSpec::real("ok", 0.0, 1.0), GeneSpec::real("x", f64::NAN, 1.0)]);
    assert!(matches!(optimize(&nan_gene, &OptimizeOptions::default(), go), Err(Error::NonFinite { index: 1, .. })));
    let none = Stepped::new(vec![]);
    assert!(matches!(optimize(&none, &OptimizeOptions::default(), go), Err(Error::InvalidArgument { .. })));
    let zdt = Zdt::new(ZdtVariant::Zdt1, 5).unwrap();
    for opts in [
        OptimizeOptions { population: 0, ..Default::default() },
        OptimizeOptions { population: 1, ..Default::default() },
        OptimizeOptions { generations: 0, ..Default::default() },
        OptimizeOptions { offspring: Some(0), ..Default::default() },
        OptimizeOptions { max_evaluations: Some(0), ..Default::default() },
        OptimizeOptions { crossover_probability: 1.5, ..Default::default() },
        OptimizeOptions { mutation_probability: Some(-0.1), ..Default::default() },
        OptimizeOptions { eta_c: -1.0, ..Default::default() },
        OptimizeOptions { time_limit_s: Some(0.0), ..Default::default() },
        OptimizeOptions { reference_point: Some(vec![1.1]), ..Default::default() },
    ] {
        let e = optimize(&zdt, &opts, go).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { .. }), "{opts:?}: {e}");
    }
    let e = optimize(&zdt, &OptimizeOptions { eta_m: f64::NAN, ..Default::default() }, go).unwrap_err();
    assert!(matches!(e, Error::NonFinite { .. }));
    assert!(Zdt::new(ZdtVariant::Zdt1, 1).is_err());
    assert!(matches!(benchmark("zdt7"), Err(Error::UnknownName { .. })));
}

#[test]
fn odd_population_makes_that_many_children_per_generation() {
    let zdt = Zdt::new(ZdtVariant::Zdt1, 5).unwrap();
    let result = optimize(&zdt, &OptimizeOptions { population: 7, generations: 9, ..small(1) }, go).unwrap();
    assert_eq!(result.evaluations(), 63);
    assert_eq!(result.population.len(), 7);
    for g in 0..9 {
        assert_eq!(result.history.records.iter().filter(|r| r.generation == g).count(), 7);
    }
}

#[test]
fn offspring_sets_the_children_per_generation_and_resume_still_replays_exactly() {
    let zdt = Zdt::new(ZdtVariant::Zdt3, 12).unwrap();
    let opts = OptimizeOptions { population: 20, generations: 15, offspring: Some(6), ..small(3) };
    let full = optimize(&zdt, &opts, go).unwrap();
    assert_eq!(full.evaluations(), 20 + 14 * 6);
    assert_eq!(full.population.len(), 20);
    assert_eq!(full.history.records.iter().filter(|r| r.generation == 0).count(), 20);
    for g in 1..15 {
        assert_eq!(full.history.records.iter().filter(|r| r.generation == g).count(), 6, "generation {g}");
    }
    // the same run on two threads, and resumed from its first 7 generations
    let two = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    assert_same_run(&full, &two.install(|| optimize(&zdt, &opts, go).unwrap()));
    let part = optimize(&zdt, &OptimizeOptions { generations: 7, ..opts.clone() }, go).unwrap();
    assert_same_run(&full, &resume(&zdt, &opts, &part.history, go).unwrap());
    // a history written with another offspring count is not this run's
    let other = OptimizeOptions { offspring: Some(5), ..opts.clone() };
    assert!(matches!(resume(&zdt, &other, &part.history, go), Err(Error::ResumeMismatch { .. })));
    // the default is the population size
    let default = optimize(&zdt, &OptimizeOptions { offspring: None, ..opts.clone() }, go).unwrap();
    let explicit = optimize(&zdt, &OptimizeOptions { offspring: Some(20), ..opts }, go).unwrap();
    assert_same_run(&default, &explicit);
}

#[test]
fn callback_cancel_and_time_limit_stop_the_run() {
    let zdt = Zdt::new(ZdtVariant::Zdt3, 30).unwrap();
    let mut seen = Vec::new();
    let result = optimize(&zdt, &small(2), |p| {
        seen.push(p.stats.generation);
        if p.stats.generation == 3 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    })
    .unwrap();
    assert_eq!(seen, vec![0, 1, 2, 3]);
    assert_eq!(result.stop_reason, StopReason::Cancelled);
    assert_eq!(result.evaluations(), 4 * 40);
    let timed = optimize(&zdt, &OptimizeOptions { time_limit_s: Some(1e-9), ..small(2) }, go).unwrap();
    assert_eq!(timed.stop_reason, StopReason::TimeLimit);
    assert_eq!(timed.evaluations(), 40);
}

#[test]
fn batch_evaluation_is_ordered_and_checks_lengths() {
    let zdt = Zdt::new(ZdtVariant::Zdt1, 3).unwrap();
    let rows: Vec<Vec<f64>> = (0..50).map(|i| vec![i as f64 / 50.0, 0.1, 0.2]).chain([vec![0.5]]).collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let evals = pool.install(|| evaluate_batch(&zdt, &rows));
    for (i, e) in evals.iter().take(50).enumerate() {
        assert_eq!(e.objectives[0], i as f64 / 50.0);
    }
    assert_eq!(evals[50].status, EvalStatus::Invalid);
    assert!(evals[50].message.contains("1 values"));
    // A slow problem switches to the parallel path part-way; order and values are unchanged.
    let slow = Slow(Zdt::new(ZdtVariant::Zdt1, 3).unwrap());
    let slow_evals = pool.install(|| evaluate_batch(&slow, &rows));
    assert_eq!(slow_evals[..50], evals[..50]);
    assert_eq!(slow_evals[50].message, evals[50].message);
}

// ---- outputs ----------------------------------------------------------------------------------------

#[test]
fn outputs_are_written_and_read_back() {
    let problem = Zdt::new(ZdtVariant::Zdt1, 30).unwrap();
    let opts = small(1);
    let result = optimize(&problem, &opts, go).unwrap();
    let picks = pick_designs(&result.front_objectives(), 8);
    assert_eq!(picks.len(), 8);
    let dir = std::env::temp_dir().join(format!("shellgrid-optimize-test-{}", std::process::id()));
    write_run(&dir, &problem, &opts, &result, &picks).unwrap();
    let history = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    assert_eq!(History::from_csv(&history, &problem).unwrap(), result.history);
    let pareto = std::fs::read_to_string(dir.join("pareto.csv")).unwrap();
    assert_eq!(pareto.lines().count(), result.front.len() + 1);
    assert!(pareto.starts_with("generation,x1,"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("front.json")).unwrap()).unwrap();
    assert_eq!(json["front"].as_array().unwrap().len(), result.front.len());
    assert_eq!(json["picks"][0]["label"], "A1");
    assert_eq!(json["picks"][2]["reason"]["kind"], "knee");
    let options: OptimizeOptions = serde_json::from_value(json["options"].clone()).unwrap();
    assert_eq!(options, opts);
    let direct = front_json(&problem, &opts, &result, &picks);
    assert_eq!(json["picks"], direct["picks"]);
    assert_eq!(json["evaluations"], 1200);
    assert_eq!(json["generations"].as_array().unwrap().len(), 30);
    let svg = std::fs::read_to_string(dir.join("pareto.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains(">A8</text>"));
    assert_eq!(svg.matches("<circle").count(), result.evaluations() + result.front.len() + 8);
    let table = front_table(&problem, &result, &picks);
    assert_eq!(table.lines().count(), result.front.len() + 1);
    assert!(table.contains("A1") && table.contains("(+24 genes)"));
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(matches!(
        write_run(std::path::Path::new("/dev/null/x"), &problem, &opts, &result, &picks),
        Err(Error::Io { .. })
    ));
}

// ---- the issue-7 bar --------------------------------------------------------------------------------

/// pymoo 0.6.2 NSGA2 (defaults), population 100, 100 generations, seeds 1-5, reference 1.1: mean final
/// hypervolume, measured with `bench/nsga2_vs_pymoo.py` (per-seed spread in BENCHMARKS.md).
const PYMOO_MEAN_HV: [(&str, f64); 4] = [("zdt1", 0.84873), ("zdt2", 0.49268), ("zdt3", 1.29702), ("dtlz2", 0.69657)];

/// Final hypervolumes (reference 1.1) of seeds 1-5 on the benchmark `name` with the options `with(seed)`
/// (its reference point is set here); each run must make 10,000 evaluations.
fn five_seed_hypervolumes(name: &str, with: impl Fn(u64) -> OptimizeOptions) -> Vec<f64> {
    let problem = benchmark(name).unwrap();
    let n_obj = problem.objective_names().len();
    (1..=5)
        .map(|seed| {
            let opts = OptimizeOptions { reference_point: Some(vec![1.1; n_obj]), ..with(seed) };
            let result = optimize(problem.as_ref(), &opts, go).unwrap();
            assert_eq!(result.evaluations(), 10_000, "{name} seed {seed}");
            result.final_hypervolume().unwrap()
        })
        .collect()
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
#[cfg_attr(debug_assertions, ignore = "the pymoo bar runs in release mode: cargo test --release --test optimize")]
fn mean_hypervolume_matches_pymoo_at_the_same_budget() {
    for (name, pymoo) in PYMOO_MEAN_HV {
        let hv = five_seed_hypervolumes(name, |seed| OptimizeOptions { seed, ..Default::default() });
        // Tolerance: pymoo's own per-seed spread is 0.008 (ZDT1) to 0.024 (ZDT2); the standard error of a
        // 5-seed mean is about a third of that, so 1% of the value is a fair "not worse than pymoo".
        assert!(mean(&hv) >= pymoo * 0.99, "{name}: mean HV {} ({hv:?}) below pymoo's {pymoo}", mean(&hv));
    }
    // Deb's crowded-comparison tournament (rank, then crowding) does as well on ZDT1.
    let rank = |seed| OptimizeOptions { seed, tournament: TournamentRule::RankThenCrowding, ..Default::default() };
    let hv = five_seed_hypervolumes("zdt1", rank);
    assert!(mean(&hv) >= 0.84873 * 0.99, "rank tournament: mean HV {} ({hv:?})", mean(&hv));
}

/// With 20 children per generation (a smaller generation gap) and the same 10,000 evaluations, the
/// 5-seed mean hypervolume is above pymoo's generational default on all four problems; seeds 1-5 are the
/// issue's, the setting was chosen on seeds 101-300 (`BENCHMARKS.md`).
#[test]
#[cfg_attr(debug_assertions, ignore = "the pymoo bar runs in release mode: cargo test --release --test optimize")]
fn twenty_children_per_generation_beat_pymoos_default_at_the_same_budget() {
    let twenty = |seed| OptimizeOptions {
        seed,
        offspring: Some(20),
        generations: 1 + (10_000 - 100) / 20,
        ..Default::default()
    };
    for (name, pymoo) in PYMOO_MEAN_HV {
        let hv = five_seed_hypervolumes(name, twenty);
        assert!(mean(&hv) > pymoo, "{name}: mean HV {} ({hv:?}) not above pymoo's {pymoo}", mean(&hv));
    }
}

// ---- CLI --------------------------------------------------------------------------------------------

#[test]
fn cli_prints_json_summary_and_rejects_bad_arguments() {
    let exe = env!("CARGO_BIN_EXE_shellgrid");
    let out = std::process::Command::new(exe)
        .args([
            "optimize",
            "--benchmark",
            "dtlz2",
            "--population",
            "20",
            "--generations",
            "10",
            "--seed",
            "3",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["evaluations"], 200);
    assert_eq!(summary["reference_point"], serde_json::json!([1.1, 1.1, 1.1]));
    let hv = summary["hypervolume"].as_f64().unwrap();
    assert!(hv > 0.0 && hv < 1.1f64.powi(3));
    // Same library run, same hypervolume.
    let problem = benchmark("dtlz2").unwrap();
    let opts = OptimizeOptions {
        population: 20,
        generations: 10,
        seed: 3,
        reference_point: Some(vec![1.1; 3]),
        ..Default::default()
    };
    // (serde_json's default float parser may be 1 ulp off; the CSV files are the bit-exact record.)
    let library = optimize(problem.as_ref(), &opts, go).unwrap().final_hypervolume().unwrap();
    assert!((library - hv).abs() <= 1e-15 * hv, "{library} vs {hv}");
    let bad = std::process::Command::new(exe)
        .args(["optimize", "--benchmark", "zdt1", "--population", "1"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("population"));
    let missing = std::process::Command::new(exe).args(["optimize"]).output().unwrap();
    assert!(!missing.status.success());
}

#[test]
fn options_json_rejects_unknown_fields() {
    let ok: OptimizeOptions = serde_json::from_str(r#"{"population": 64, "seed": 7}"#).unwrap();
    assert_eq!((ok.population, ok.seed, ok.generations), (64, 7, 100));
    assert!(serde_json::from_str::<OptimizeOptions>(r#"{"populaton": 64}"#).is_err());
}

#[test]
fn cli_resume_continues_a_saved_run_exactly() {
    let exe = env!("CARGO_BIN_EXE_shellgrid");
    let base = std::env::temp_dir().join(format!("shellgrid-cli-resume-{}", std::process::id()));
    let (part, resumed, direct) = (base.join("part"), base.join("resumed"), base.join("direct"));
    let run = |extra: &[&str]| {
        let mut args = vec!["optimize", "--benchmark", "dtlz2", "--json"];
        args.extend_from_slice(extra);
        let out = std::process::Command::new(exe).args(&args).output().unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let p = part.to_str().unwrap();
    run(&["--population", "24", "--generations", "6", "--seed", "4", "-o", p]);
    let r = run(&["--resume", p, "--generations", "12", "-o", resumed.to_str().unwrap()]);
    let d = run(&["--population", "24", "--generations", "12", "--seed", "4", "-o", direct.to_str().unwrap()]);
    assert_eq!(r["evaluations"], 24 * 12);
    assert_eq!(r["hypervolume"], d["hypervolume"]);
    let csv = |dir: &std::path::Path| std::fs::read_to_string(dir.join("history.csv")).unwrap();
    assert_eq!(csv(&resumed), csv(&direct));
    // Another benchmark with the same column names is refused.
    let wrong =
        std::process::Command::new(exe).args(["optimize", "--benchmark", "zdt1", "--resume", p]).output().unwrap();
    assert_eq!(wrong.status.code(), Some(2));
    std::fs::remove_dir_all(&base).unwrap();
}

#[test]
fn pareto_svg_keeps_every_point_inside_the_plot() {
    let problem = Zdt::new(ZdtVariant::Zdt1, 30).unwrap();
    let opts = OptimizeOptions { population: 50, generations: 60, ..small(2) };
    let result = optimize(&problem, &opts, go).unwrap();
    let svg = shellgrid::optimize::svg::pareto_svg(&result, &pick_designs(&result.front_objectives(), 8));
    assert!(svg.contains("off-scale, on the edge"), "the early generations lie far above the front");
    // Plot rectangle: x in [80, 696], y in [36, 480] (see svg.rs).
    for circle in svg.split("<circle ").skip(1) {
        let attr = |name: &str| -> f64 {
            let start = circle.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
            circle[start..].split('"').next().unwrap().parse().unwrap()
        };
        let (cx, cy) = (attr("cx"), attr("cy"));
        assert!((80.0..=696.0).contains(&cx) && (36.0..=480.0).contains(&cy), "circle at {cx}, {cy}");
    }
}

/// Schott's spacing: the standard deviation of each front member's L1 distance to its nearest neighbour
/// (0 for a perfectly even front).
fn spacing(front: &[Vec<f64>]) -> f64 {
    let nearest: Vec<f64> = front
        .iter()
        .enumerate()
        .map(|(i, a)| {
            front
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>())
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let mean = nearest.iter().sum::<f64>() / nearest.len() as f64;
    (nearest.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (nearest.len() - 1) as f64).sqrt()
}

#[test]
fn pruning_truncation_spreads_the_front_more_evenly_and_stays_deterministic() {
    // Per seed the spacing also reflects how far each run has converged (seed 6 is the exception at
    // this budget), so the claim is on the mean over six seeds: measured 0.01070 vs 0.00972.
    let problem = Zdt::new(ZdtVariant::Zdt1, 30).unwrap();
    let (mut one_shot_sum, mut pruned_sum) = (0.0, 0.0);
    for seed in 1..=6 {
        let opts = |truncation| OptimizeOptions {
            population: 60,
            generations: 100,
            seed,
            truncation,
            reference_point: Some(vec![1.1; 2]),
            ..Default::default()
        };
        let one_shot = optimize(&problem, &opts(Truncation::Crowding), go).unwrap();
        let pruned = optimize(&problem, &opts(Truncation::PruningCrowding), go).unwrap();
        one_shot_sum += spacing(&one_shot.front_objectives());
        pruned_sum += spacing(&pruned.front_objectives());
        assert_ne!(one_shot.front, pruned.front, "seed {seed}: the truncation option must take effect");
        if seed == 1 {
            let two_threads = rayon::ThreadPoolBuilder::new()
                .num_threads(2)
                .build()
                .unwrap()
                .install(|| optimize(&problem, &opts(Truncation::PruningCrowding), go).unwrap());
            assert_same_run(&pruned, &two_threads);
        }
    }
    assert!(
        pruned_sum < 0.95 * one_shot_sum,
        "mean spacing one-shot {}, pruned {}",
        one_shot_sum / 6.0,
        pruned_sum / 6.0
    );
}
