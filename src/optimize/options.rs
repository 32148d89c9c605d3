//! The settings of an NSGA-II run ([`OptimizeOptions`]) and their validation.

use crate::error::{Error, Result};
use crate::optimize::generation::Truncation;
use crate::optimize::operators::{TournamentRule, Variation};
use serde::{Deserialize, Serialize};

/// Run settings. Defaults are pymoo 0.6's NSGA2 defaults with a population of 100 and 100 generations.
/// As JSON (serde) every field is optional and an unknown field is an error (a typo must not pass silently).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OptimizeOptions {
    /// Population size (>= 2). Odd sizes (and odd `offspring` counts) are allowed: the second child of
    /// the last mating is dropped when needed (as pymoo).
    pub population: usize,
    /// Number of generations, counting the initial population as the first (pymoo's `n_gen`), so a
    /// run makes at most `population + (generations - 1) * offspring` evaluations
    /// (`population * generations` with the default offspring count). >= 1.
    pub generations: usize,
    /// Children made per generation (>= 1); `None` = `population`, the generational NSGA-II of
    /// Deb et al. and pymoo's default `n_offsprings`. Fewer children per generation mean more
    /// survival selections for the same evaluations: a smaller generation gap, towards the
    /// steady-state NSGA-II of Durillo, Nebro, Luna & Alba (*On the effect of the steady-state
    /// selection scheme in multi-objective genetic algorithms*, EMO 2009). Measured at 10,000
    /// evaluations (`BENCHMARKS.md`): 20 children per generation of 100 raise the final hypervolume
    /// on ZDT1-3 and DTLZ2 by 0.7-5 %, as much as pymoo gains with the same `n_offsprings`; on the
    /// case study the effect is within seed noise and the smaller batches keep a second thread
    /// less busy, so the default stays generational.
    pub offspring: Option<usize>,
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
    /// How the last front that does not fit whole is thinned (default: one-shot crowding distance, as pymoo).
    pub truncation: Truncation,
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
            offspring: None,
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
            truncation: Truncation::default(),
            reference_point: None,
        }
    }
}

impl OptimizeOptions {
    /// Checks every setting for a problem with `n_objectives` objectives. Errors:
    /// [`Error::InvalidArgument`] naming the field (population < 2, generations 0, offspring 0, max_evaluations 0,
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
        if self.offspring == Some(0) {
            return Err(Error::invalid(
                "offspring",
                "must be >= 1 child per generation, or unset for the population size",
            ));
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

    /// Children per generation: `offspring`, or the population size when unset.
    pub fn offspring_per_generation(&self) -> usize {
        self.offspring.unwrap_or(self.population)
    }

    /// The variation-operator settings for a problem with `n_genes` genes.
    pub(crate) fn variation(&self, n_genes: usize) -> Variation {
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
