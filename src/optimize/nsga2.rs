//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan, IEEE TEC 6(2), 2002) over any [`Problem`], with pymoo 0.6's
//! operator defaults, duplicate elimination after quantisation, an evaluation archive and exact resume.
//!
//! One generation: binary tournaments pick parents from the population, SBX and polynomial mutation make
//! children, children are quantised to the gene steps, children equal to a population member or to an
//! earlier child are discarded and mating repeats (at most 100 rounds, pymoo's `n_max_iterations`) until the
//! offspring count is reached; the children are evaluated in one parallel batch; the next population is the
//! best `population` of parents + children by constrained non-domination rank, then crowding distance
//! (ties by position, so survival is deterministic).
//!
//! Determinism and resume: generation `g` draws all its random numbers from its own stream
//! [`Rng::for_generation`]`(seed, g)`. Survival uses no randomness. So the whole run is a pure function of
//! the options and the problem, independent of the thread count, and a saved history can be replayed
//! (regenerating each generation's candidates, checking them against the history and reusing its
//! evaluations) to continue exactly where it stopped.

use crate::error::{Error, Result};
use crate::optimize::dominance::{crowding_distance, non_dominated_sort};
use crate::optimize::history::{History, Record};
use crate::optimize::hypervolume::hypervolume_estimate;
use crate::optimize::operators::{polynomial_mutation, sbx, select_parents, Contestant, TournamentRule, Variation};
use crate::optimize::problem::{evaluate_batch, validate_problem, GeneSpec, Problem};
use crate::optimize::rng::Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::hash::{BuildHasherDefault, Hasher};
use std::ops::ControlFlow;
use std::time::Instant;

/// How many mating (or sampling) rounds may be spent refilling children lost to duplicate elimination,
/// as pymoo's `n_max_iterations`.
pub(crate) const MAX_MATING_ROUNDS: usize = 100;

/// Run settings. Defaults are pymoo 0.6's NSGA2 defaults with a population of 100 and 100 generations.
/// As JSON (serde) every field is optional and an unknown field is an error (a typo must not pass silently).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OptimizeOptions {
    /// Population size (>= 2). Odd sizes are allowed: each generation makes `population` children, the
    /// second child of the last mating is dropped when needed (as pymoo).
    pub population: usize,
    /// Number of generations, counting the initial population as the first (pymoo's `n_gen`), so an
    /// unconstrained run makes at most `population * generations` evaluations. >= 1.
    pub generations: usize,
    /// Stop after this many evaluations (the last generation is cut short to fit); `None` = no limit.
    pub max_evaluations: Option<usize>,
    /// Stop before starting a generation (after the initial one, which always runs) once this many seconds
    /// have passed (wall clock: a run stopped by time is not reproducible in length; its history can still be
    /// resumed exactly). `None` = no limit.
    pub time_limit_s: Option<f64>,
    /// Seed of the random streams.
    pub seed: u64,
    /// Probability that a mating applies SBX at all (pymoo: 0.9).
    pub crossover_probability: f64,
    /// Probability that SBX crosses a given variable (pymoo's `prob_var`: 0.5).
    pub crossover_variable_probability: f64,
    /// Probability that the two children's values of a crossed variable are exchanged (pymoo's
    /// `prob_bin`: 0.5).
    pub crossover_swap_probability: f64,
    /// SBX distribution index (pymoo: 15).
    pub eta_c: f64,
    /// Per-variable mutation probability; `None` = `min(0.5, 1 / n_genes)` (pymoo's default).
    pub mutation_probability: Option<f64>,
    /// Polynomial-mutation distribution index (pymoo: 20).
    pub eta_m: f64,
    /// How tournaments between feasible designs are decided.
    pub tournament: TournamentRule,
    /// Hypervolume reference point (one value per objective). `None` = derived once from the first
    /// generation that has a feasible design: per objective `max + 0.1 * max(max - min, |max|)` over its
    /// feasible members (1 where that is 0).
    pub reference_point: Option<Vec<f64>>,
}

impl Default for OptimizeOptions {
    fn default() -> Self {
        OptimizeOptions {
            population: 100,
            generations: 100,
            max_evaluations: None,
            time_limit_s: None,
            seed: 1,
            crossover_probability: 0.9,
            crossover_variable_probability: 0.5,
            crossover_swap_probability: 0.5,
            eta_c: 15.0,
            mutation_probability: None,
            eta_m: 20.0,
            tournament: TournamentRule::default(),
            reference_point: None,
        }
    }
}

impl OptimizeOptions {
    /// Checks every setting for a problem with `n_objectives` objectives. Errors:
    /// [`Error::InvalidArgument`] naming the field (population < 2, generations 0, max_evaluations 0,
    /// a probability outside [0, 1], a negative distribution index, a reference point of the wrong length),
    /// [`Error::NonFinite`] for NaN settings.
    pub fn validate(&self, n_objectives: usize) -> Result<()> {
        if self.population < 2 {
            return Err(Error::invalid(
                "population",
                format!("must be >= 2 (tournaments and crossover need two parents), got {}", self.population),
            ));
        }
        if self.generations == 0 {
            return Err(Error::invalid("generations", "must be >= 1 (1 = evaluate the initial population only)"));
        }
        if self.max_evaluations == Some(0) {
            return Err(Error::invalid("max_evaluations", "must be >= 1, or unset for no limit"));
        }
        if let Some(t) = self.time_limit_s {
            if t.is_nan() || t <= 0.0 {
                return Err(Error::invalid("time_limit_s", format!("must be > 0 seconds, got {t}")));
            }
        }
        let probabilities = [
            ("crossover_probability", Some(self.crossover_probability)),
            ("crossover_variable_probability", Some(self.crossover_variable_probability)),
            ("crossover_swap_probability", Some(self.crossover_swap_probability)),
            ("mutation_probability", self.mutation_probability),
        ];
        for (name, p) in probabilities {
            if let Some(p) = p {
                if !(0.0..=1.0).contains(&p) {
                    return Err(Error::invalid(name, format!("must be a probability in [0, 1], got {p}")));
                }
            }
        }
        for (name, eta) in [("eta_c", self.eta_c), ("eta_m", self.eta_m)] {
            if !eta.is_finite() {
                return Err(Error::NonFinite { name: name.into(), index: 0 });
            }
            if eta < 0.0 {
                return Err(Error::invalid(name, format!("distribution index must be >= 0, got {eta}")));
            }
        }
        if let Some(r) = &self.reference_point {
            if r.len() != n_objectives {
                return Err(Error::invalid(
                    "reference_point",
                    format!("has {} values, the problem has {n_objectives} objectives", r.len()),
                ));
            }
            if let Some(i) = r.iter().position(|v| !v.is_finite()) {
                return Err(Error::NonFinite { name: "reference_point".into(), index: i });
            }
        }
        Ok(())
    }

    fn variation(&self, n_genes: usize) -> Variation {
        Variation {
            crossover_probability: self.crossover_probability,
            crossover_variable_probability: self.crossover_variable_probability,
            crossover_swap_probability: self.crossover_swap_probability,
            eta_c: self.eta_c,
            mutation_variable_probability: self.mutation_probability.unwrap_or((1.0 / n_genes as f64).min(0.5)),
            eta_m: self.eta_m,
        }
    }
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// All generations ran.
    Generations,
    /// The evaluation budget is spent.
    Evaluations,
    /// The time limit passed.
    TimeLimit,
    /// The progress callback returned `ControlFlow::Break`.
    Cancelled,
    /// No new unique design could be made (the quantised gene space is exhausted).
    Exhausted,
}

/// Per-generation figures (also what the progress callback sees).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GenerationStats {
    /// Generation index (0 = initial population).
    pub generation: usize,
    /// Evaluations so far, this generation included.
    pub evaluations: usize,
    /// Hypervolume of the population's feasible non-dominated designs (`None` until a reference point is
    /// known, see [`OptimizeOptions::reference_point`]); exact up to 5 objectives, a seeded Monte Carlo
    /// estimate beyond (see [`crate::optimize::hypervolume::hypervolume_estimate`]).
    pub hypervolume: Option<f64>,
    /// Standard error of `hypervolume` (0 when exact).
    pub hypervolume_std_error: f64,
    /// Members of the population's first front.
    pub front_size: usize,
    /// Feasible members of the population.
    pub feasible: usize,
    /// Seconds since the run (or the resume) started.
    pub elapsed_s: f64,
}

/// What the progress callback receives after each generation that evaluated something.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress {
    /// The generation just finished.
    pub stats: GenerationStats,
    /// The generation limit of the run.
    pub max_generations: usize,
    /// The evaluation limit, if any.
    pub max_evaluations: Option<usize>,
}

impl Progress {
    /// Fraction of the run done, in [0, 1] (the larger of the generation and evaluation fractions).
    pub fn fraction_done(&self) -> f64 {
        let by_generation = (self.stats.generation + 1) as f64 / self.max_generations as f64;
        let by_evaluation = self.max_evaluations.map_or(0.0, |m| self.stats.evaluations as f64 / m as f64);
        by_generation.max(by_evaluation).min(1.0)
    }

    /// Evaluations per second so far.
    pub fn evaluations_per_second(&self) -> f64 {
        if self.stats.elapsed_s > 0.0 {
            self.stats.evaluations as f64 / self.stats.elapsed_s
        } else {
            0.0
        }
    }
}

/// The outcome of a run: the archive, the final front and per-generation figures.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Every evaluation, in order.
    pub history: History,
    /// The final population (indices into `history.records`, in survival order).
    pub population: Vec<usize>,
    /// The final population's first front under constrained domination (feasible non-dominated designs,
    /// or the least-violating designs when none is feasible), sorted by objectives (lexicographic).
    pub front: Vec<usize>,
    /// One entry per generation.
    pub generations: Vec<GenerationStats>,
    /// The hypervolume reference point used (given or derived).
    pub reference_point: Option<Vec<f64>>,
    /// Why the run ended.
    pub stop_reason: StopReason,
    /// Wall-clock seconds of this call.
    pub seconds: f64,
}

impl RunResult {
    /// Number of evaluations in the history.
    pub fn evaluations(&self) -> usize {
        self.history.records.len()
    }

    /// The hypervolume of the last generation, if a reference point is known.
    pub fn final_hypervolume(&self) -> Option<f64> {
        self.generations.last().and_then(|g| g.hypervolume)
    }

    /// The front's records, in front order.
    pub fn front_records(&self) -> impl Iterator<Item = &Record> + '_ {
        self.front.iter().map(|&i| &self.history.records[i])
    }

    /// The front's objective vectors, in front order.
    pub fn front_objectives(&self) -> Vec<Vec<f64>> {
        self.front_records().map(|r| r.evaluation.objectives.clone()).collect()
    }
}

/// A population member: a history record with its survival attributes.
#[derive(Debug, Clone, Copy)]
struct Member {
    record: usize,
    violation: f64,
    rank: usize,
    crowding: f64,
}

/// Bit pattern of a quantised gene vector, for exact duplicate detection.
fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// A fast non-cryptographic hasher for gene keys (multiply–xorshift per 8 bytes; the set is only used for
/// membership, never iterated, so its order cannot leak into results).
#[derive(Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        let h = self.0 ^ (self.0 >> 32);
        h.wrapping_mul(0x9E37_79B9_7F4A_7C15)
    }
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x517C_C1B7_2722_0A95);
    }
}

/// An empty set of gene keys with room for `capacity` keys.
fn key_set(capacity: usize) -> HashSet<Vec<u64>, BuildHasherDefault<KeyHasher>> {
    HashSet::with_capacity_and_hasher(capacity, BuildHasherDefault::default())
}

/// Draws one uniform design: continuous genes uniformly in their bounds, stepped genes uniformly among
/// their grid values.
fn random_design(genes: &[GeneSpec], rng: &mut Rng) -> Vec<f64> {
    genes
        .iter()
        .map(|g| match g.effective_step() {
            Some(step) => {
                let k_max = ((g.max - g.min) / step + 1e-9).floor() as usize;
                g.quantise(g.min + rng.below(k_max + 1) as f64 * step)
            }
            None => g.quantise(g.min + rng.uniform() * (g.max - g.min)),
        })
        .collect()
}

/// The initial population: `n` unique uniform designs (fewer if the gene space is smaller).
fn sample_initial(genes: &[GeneSpec], n: usize, rng: &mut Rng) -> Vec<Vec<f64>> {
    let mut seen = key_set(2 * n);
    let mut out = Vec::with_capacity(n);
    for _ in 0..MAX_MATING_ROUNDS {
        let need = n - out.len();
        if need == 0 {
            break;
        }
        for _ in 0..need {
            let x = random_design(genes, rng);
            if seen.insert(key(&x)) {
                out.push(x);
            }
        }
    }
    out
}

/// Children of `population` for one generation: up to `n` quantised designs, unique among themselves and
/// new to the population.
fn make_offspring(
    genes: &[GeneSpec],
    history: &History,
    population: &[Member],
    n: usize,
    variation: &Variation,
    rule: TournamentRule,
    rng: &mut Rng,
) -> Vec<Vec<f64>> {
    let contestants: Vec<Contestant> = population
        .iter()
        .map(|m| Contestant {
            objectives: &history.records[m.record].evaluation.objectives,
            violation: m.violation,
            rank: m.rank,
            crowding: m.crowding,
        })
        .collect();
    let mut seen = key_set(population.len() + 2 * n);
    seen.extend(population.iter().map(|m| key(&history.records[m.record].genes)));
    let mut out = Vec::with_capacity(n);
    for _ in 0..MAX_MATING_ROUNDS {
        let need = n - out.len();
        if need == 0 {
            break;
        }
        for (a, b) in select_parents(&contestants, need.div_ceil(2), rule, rng) {
            let (pa, pb) = (&history.records[population[a].record].genes, &history.records[population[b].record].genes);
            let (c1, c2) = sbx(genes, pa, pb, variation, rng);
            for mut child in [c1, c2] {
                polynomial_mutation(genes, &mut child, variation, rng);
                crate::optimize::problem::quantise_genes(genes, &mut child);
                if out.len() < n && seen.insert(key(&child)) {
                    out.push(child);
                }
            }
        }
    }
    out
}

/// Environmental selection: the best `n` of `pool` (history indices) by constrained rank, then crowding.
fn survive(history: &History, pool: &[usize], n: usize) -> Vec<Member> {
    let objectives: Vec<&[f64]> = pool.iter().map(|&r| history.records[r].evaluation.objectives.as_slice()).collect();
    let violations: Vec<f64> = pool.iter().map(|&r| history.records[r].evaluation.violation()).collect();
    let mut survivors = Vec::with_capacity(n);
    for (rank, front) in non_dominated_sort(&objectives, &violations).into_iter().enumerate() {
        let crowding =
            if violations[front[0]] == 0.0 { crowding_distance(&objectives, &front) } else { vec![0.0; front.len()] };
        let mut members: Vec<(usize, f64)> = front.into_iter().zip(crowding).collect();
        if survivors.len() + members.len() > n {
            members.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
            members.truncate(n - survivors.len());
        }
        survivors.extend(members.into_iter().map(|(i, crowding)| Member {
            record: pool[i],
            violation: violations[i],
            rank,
            crowding,
        }));
        if survivors.len() >= n {
            break;
        }
    }
    survivors
}

/// The derived reference point (see [`OptimizeOptions::reference_point`]) from feasible objective vectors.
fn derived_reference(feasible: &[&[f64]]) -> Option<Vec<f64>> {
    let m = feasible.first()?.len();
    Some(
        (0..m)
            .map(|k| {
                let lo = feasible.iter().map(|f| f[k]).fold(f64::INFINITY, f64::min);
                let hi = feasible.iter().map(|f| f[k]).fold(f64::NEG_INFINITY, f64::max);
                let margin = 0.1 * (hi - lo).max(hi.abs());
                hi + if margin > 0.0 { margin } else { 1.0 }
            })
            .collect(),
    )
}

/// Runs NSGA-II on `problem`. `progress` is called after every generation; returning
/// `ControlFlow::Break(())` stops the run after that generation (its history can be resumed).
///
/// Errors: an invalid problem declaration ([`Error::InvalidGene`], [`Error::NonFinite`],
/// [`Error::InvalidArgument`]) or invalid options (see [`OptimizeOptions::validate`]). Designs that fail
/// to evaluate are not errors: they are invalid records in the history.
pub fn optimize<P, F>(problem: &P, opts: &OptimizeOptions, progress: F) -> Result<RunResult>
where
    P: Problem + ?Sized,
    F: FnMut(&Progress) -> ControlFlow<()>,
{
    run(problem, opts, None, progress)
}

/// Continues a run from its saved `history` (e.g. read back with [`History::from_csv`]) with the same
/// problem and options (a larger `generations` or budget extends it). The result equals that of one
/// uninterrupted run with `opts`: the history's evaluations are reused, not repeated.
///
/// Errors: those of [`optimize`], and [`Error::ResumeMismatch`] when the history's names differ from the
/// problem's or its designs are not those these options generate (another seed, population or operator
/// setting).
pub fn resume<P, F>(problem: &P, opts: &OptimizeOptions, history: &History, progress: F) -> Result<RunResult>
where
    P: Problem + ?Sized,
    F: FnMut(&Progress) -> ControlFlow<()>,
{
    run(problem, opts, Some(history), progress)
}

fn run<P, F>(problem: &P, opts: &OptimizeOptions, previous: Option<&History>, mut progress: F) -> Result<RunResult>
where
    P: Problem + ?Sized,
    F: FnMut(&Progress) -> ControlFlow<()>,
{
    validate_problem(problem)?;
    opts.validate(problem.objective_names().len())?;
    let start = Instant::now();
    let genes = problem.genes();
    let variation = opts.variation(genes.len());
    let mut history = History::new(problem);
    if let Some(h) = previous {
        check_resumable(&history, h)?;
        check_same_evaluations(problem, h)?;
    }
    let previous = previous.map(|h| &h.records[..]).unwrap_or(&[]);
    let mismatch = |generation: usize, row: usize, reason: String| Error::ResumeMismatch { generation, row, reason };
    let (n_objectives, n_constraints) = (problem.objective_names().len(), problem.constraint_names().len());
    let budget = opts.max_evaluations.unwrap_or(usize::MAX);
    let mut cursor = 0usize;
    let mut population: Vec<Member> = Vec::new();
    let mut reference = opts.reference_point.clone();
    let mut generations = Vec::new();
    let mut stop_reason = StopReason::Generations;
    for g in 0..opts.generations {
        if history.records.len() >= budget {
            stop_reason = StopReason::Evaluations;
            break;
        }
        let replaying = cursor < previous.len();
        if let (true, false, Some(t)) = (g > 0, replaying, opts.time_limit_s) {
            if start.elapsed().as_secs_f64() >= t {
                stop_reason = StopReason::TimeLimit;
                break;
            }
        }
        let mut rng = Rng::for_generation(opts.seed, g);
        let candidates = if g == 0 {
            sample_initial(genes, opts.population, &mut rng)
        } else {
            make_offspring(genes, &history, &population, opts.population, &variation, opts.tournament, &mut rng)
        };
        if candidates.is_empty() {
            stop_reason = StopReason::Exhausted;
            break;
        }
        let allowed = candidates.len().min(budget - history.records.len());
        let first = history.records.len();
        // Replay the history's rows of this generation: they must be a prefix of the candidates.
        let mut reused = 0;
        while cursor < previous.len() && previous[cursor].generation == g {
            let row = &previous[cursor];
            if reused >= candidates.len() {
                return Err(mismatch(
                    g,
                    cursor,
                    format!("the history has more designs than the {} this generation makes", candidates.len()),
                ));
            }
            if key(&row.genes) != key(&candidates[reused]) {
                return Err(mismatch(g, cursor, "its genes differ from the design this run generates there".into()));
            }
            if reused < allowed {
                // A history written by this optimiser is already sanitised; a hand-edited one may not be.
                let evaluation = row.evaluation.clone().sanitised(n_objectives, n_constraints);
                history.records.push(Record { generation: g, genes: row.genes.clone(), evaluation });
            }
            reused += 1;
            cursor += 1;
        }
        if cursor < previous.len() && (previous[cursor].generation != g + 1 || reused < candidates.len()) {
            return Err(mismatch(
                g,
                cursor,
                format!(
                    "generation {g} has {reused} of its {} designs but is followed by generation {}",
                    candidates.len(),
                    previous[cursor].generation
                ),
            ));
        }
        let fresh = &candidates[reused.min(allowed)..allowed];
        for (x, evaluation) in fresh.iter().zip(evaluate_batch(problem, fresh)) {
            history.records.push(Record { generation: g, genes: x.clone(), evaluation });
        }
        let pool: Vec<usize> = population.iter().map(|m| m.record).chain(first..history.records.len()).collect();
        population = survive(&history, &pool, opts.population);

        let front: Vec<&[f64]> = population
            .iter()
            .filter(|m| m.rank == 0 && m.violation == 0.0)
            .map(|m| history.records[m.record].evaluation.objectives.as_slice())
            .collect();
        if reference.is_none() {
            let feasible: Vec<&[f64]> = population
                .iter()
                .filter(|m| m.violation == 0.0)
                .map(|m| history.records[m.record].evaluation.objectives.as_slice())
                .collect();
            reference = derived_reference(&feasible);
        }
        let hv = reference.as_ref().map(|r| hypervolume_estimate(&front, r, opts.seed ^ g as u64)).transpose()?;
        let stats = GenerationStats {
            generation: g,
            evaluations: history.records.len(),
            hypervolume: hv.map(|h| h.value),
            hypervolume_std_error: hv.map_or(0.0, |h| h.std_error),
            front_size: population.iter().filter(|m| m.rank == 0).count(),
            feasible: population.iter().filter(|m| m.violation == 0.0).count(),
            elapsed_s: start.elapsed().as_secs_f64(),
        };
        generations.push(stats.clone());
        if !fresh.is_empty() {
            let p = Progress { stats, max_generations: opts.generations, max_evaluations: opts.max_evaluations };
            if progress(&p).is_break() {
                stop_reason = StopReason::Cancelled;
                break;
            }
        }
    }
    let mut front: Vec<usize> = population.iter().filter(|m| m.rank == 0).map(|m| m.record).collect();
    front.sort_by(|&a, &b| {
        let (x, y) = (&history.records[a].evaluation.objectives, &history.records[b].evaluation.objectives);
        x.iter().zip(y).map(|(p, q)| p.total_cmp(q)).find(|o| o.is_ne()).unwrap_or(a.cmp(&b))
    });
    Ok(RunResult {
        population: population.iter().map(|m| m.record).collect(),
        front,
        history,
        generations,
        reference_point: reference,
        stop_reason,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Re-evaluates the first and the last record of a history to resume and requires bit-identical
/// objectives and constraints, so a history written for another problem with the same column names (or
/// another configuration of the same one) is refused instead of silently mixed in.
fn check_same_evaluations<P: Problem + ?Sized>(problem: &P, previous: &History) -> Result<()> {
    let n = previous.records.len();
    let rows: Vec<usize> = if n > 1 { vec![0, n - 1] } else { (0..n).collect() };
    let designs: Vec<Vec<f64>> = rows.iter().map(|&r| previous.records[r].genes.clone()).collect();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (&row, now) in rows.iter().zip(evaluate_batch(problem, &designs)) {
        let then = &previous.records[row].evaluation;
        let same = now.status == then.status
            && (now.status != crate::optimize::problem::EvalStatus::Ok
                || (bits(&now.objectives) == bits(&then.objectives)
                    && bits(&now.constraints) == bits(&then.constraints)));
        if !same {
            return Err(Error::ResumeMismatch {
                generation: previous.records[row].generation,
                row,
                reason: format!(
                    "the problem now evaluates this design to {:?} / {:?}, the history says {:?} / {:?} (was it written for another problem or configuration?)",
                    now.objectives, now.constraints, then.objectives, then.constraints
                ),
            });
        }
    }
    Ok(())
}

/// Checks that a history to resume has the problem's column names and vector lengths.
fn check_resumable(fresh: &History, previous: &History) -> Result<()> {
    let columns = [
        ("gene", &fresh.gene_names, &previous.gene_names),
        ("objective", &fresh.objective_names, &previous.objective_names),
        ("constraint", &fresh.constraint_names, &previous.constraint_names),
    ];
    for (what, ours, theirs) in columns {
        if ours != theirs {
            return Err(Error::ResumeMismatch {
                generation: 0,
                row: 0,
                reason: format!("the history's {what} names {theirs:?} are not the problem's {ours:?}"),
            });
        }
    }
    match previous.records.iter().position(|r| {
        r.genes.len() != fresh.gene_names.len()
            || r.evaluation.objectives.len() != fresh.objective_names.len()
            || r.evaluation.constraints.len() != fresh.constraint_names.len()
    }) {
        Some(row) => Err(Error::ResumeMismatch {
            generation: previous.records[row].generation,
            row,
            reason: "its gene, objective or constraint count differs from the problem's".into(),
        }),
        None => Ok(()),
    }
}
