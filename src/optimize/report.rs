//! What a run reports: per-generation figures, the progress seen by the callback, the final result.

use crate::optimize::history::{History, Record};
use serde::{Deserialize, Serialize};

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
    /// known, see [`OptimizeOptions::reference_point`](crate::optimize::OptimizeOptions::reference_point)); exact up to 5 objectives, a seeded Monte Carlo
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
