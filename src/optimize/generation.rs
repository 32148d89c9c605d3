//! One NSGA-II generation's parts: the initial sampling, mating with duplicate elimination (after
//! quantisation) and environmental selection (constrained rank, then crowding distance).

use crate::optimize::dominance::{crowding_distance, non_dominated_sort, prune_by_crowding};
use crate::optimize::history::History;
use crate::optimize::operators::{polynomial_mutation, sbx, select_parents, Contestant, TournamentRule, Variation};
use crate::optimize::problem::{quantise_genes, GeneSpec};
use crate::optimize::rng::Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::hash::{BuildHasherDefault, Hasher};

/// How many mating (or sampling) rounds may be spent refilling children lost to duplicate elimination,
/// as pymoo's `n_max_iterations`.
pub(crate) const MAX_MATING_ROUNDS: usize = 100;

/// A population member: a history record with its survival attributes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Member {
    pub record: usize,
    pub violation: f64,
    pub rank: usize,
    pub crowding: f64,
}

/// Bit pattern of a quantised gene vector, for exact duplicate detection.
pub(crate) fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// A fast non-cryptographic hasher (multiply–xorshift per word) for design fingerprints.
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

/// 64-bit fingerprint of a design's bit pattern.
fn fingerprint(x: &[f64]) -> u64 {
    let mut h = KeyHasher::default();
    x.iter().for_each(|v| h.write_u64(v.to_bits()));
    h.finish()
}

/// Exact duplicate detection among designs: a set of fingerprints (no allocation per design), and
/// an exact bitwise comparison against the designs themselves when a fingerprint is seen again.
/// The set is only used for membership, never iterated, so its order cannot leak into results.
struct DesignSet(HashSet<u64, BuildHasherDefault<KeyHasher>>);

impl DesignSet {
    fn with_capacity(capacity: usize) -> Self {
        DesignSet(HashSet::with_capacity_and_hasher(capacity, BuildHasherDefault::default()))
    }

    /// Records `x` and returns true unless a design with its bit pattern is among `known` (the
    /// designs recorded so far, in any order).
    fn insert_new<'a>(&mut self, x: &[f64], known: impl IntoIterator<Item = &'a [f64]>) -> bool {
        let same = |y: &[f64]| y.len() == x.len() && y.iter().zip(x).all(|(a, b)| a.to_bits() == b.to_bits());
        self.0.insert(fingerprint(x)) || !known.into_iter().any(same)
    }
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
pub(crate) fn sample_initial(genes: &[GeneSpec], n: usize, rng: &mut Rng) -> Vec<Vec<f64>> {
    let mut seen = DesignSet::with_capacity(2 * n);
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(n);
    for _ in 0..MAX_MATING_ROUNDS {
        let need = n - out.len();
        if need == 0 {
            break;
        }
        for _ in 0..need {
            let x = random_design(genes, rng);
            if seen.insert_new(&x, out.iter().map(|y| y.as_slice())) {
                out.push(x);
            }
        }
    }
    out
}

/// Children of `population` for one generation: up to `n` quantised designs, unique among themselves and
/// new to the population.
pub(crate) fn make_offspring(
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
    let parents: Vec<&[f64]> = population.iter().map(|m| history.records[m.record].genes.as_slice()).collect();
    let mut seen = DesignSet::with_capacity(population.len() + 2 * n);
    for (i, &x) in parents.iter().enumerate() {
        seen.insert_new(x, parents[..i].iter().copied());
    }
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(n);
    for _ in 0..MAX_MATING_ROUNDS {
        let need = n - out.len();
        if need == 0 {
            break;
        }
        for (a, b) in select_parents(&contestants, need.div_ceil(2), rule, rng) {
            let (c1, c2) = sbx(genes, parents[a], parents[b], variation, rng);
            for mut child in [c1, c2] {
                polynomial_mutation(genes, &mut child, variation, rng);
                quantise_genes(genes, &mut child);
                let known = parents.iter().copied().chain(out.iter().map(|y| y.as_slice()));
                if out.len() < n && seen.insert_new(&child, known) {
                    out.push(child);
                }
            }
        }
    }
    out
}

/// How environmental selection thins the front that does not fit whole into the next population.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Truncation {
    /// Keep the members with the largest crowding distances computed once (Deb et al. 2002; pymoo's
    /// NSGA2 default, `crowding_func="cd"`).
    #[default]
    Crowding,
    /// Remove the most crowded member one at a time, updating its neighbours' crowding distances
    /// after each removal ([`prune_by_crowding`]; pymoo's `RankAndCrowding(crowding_func="pcd")`).
    /// Measured over 40 seeds at 100 x 100 (`BENCHMARKS.md`): mean hypervolume +0.9 % on ZDT2 (with a
    /// third of the seed spread: fewer runs collapse onto one end of the front) and +0.5 % on DTLZ2,
    /// but -0.1 % on ZDT1 and -0.2 % on ZDT3 (200 seeds), where it slows convergence slightly.
    PruningCrowding,
}

/// Environmental selection: the best `n` of `pool` (history indices) by constrained rank, then by
/// crowding as `truncation` says. Infeasible fronts (one violation each, sorted by it) are cut in order.
pub(crate) fn survive(history: &History, pool: &[usize], n: usize, truncation: Truncation) -> Vec<Member> {
    let objectives: Vec<&[f64]> = pool.iter().map(|&r| history.records[r].evaluation.objectives.as_slice()).collect();
    let violations: Vec<f64> = pool.iter().map(|&r| history.records[r].evaluation.violation()).collect();
    let mut survivors = Vec::with_capacity(n);
    for (rank, front) in non_dominated_sort(&objectives, &violations).into_iter().enumerate() {
        let room = n - survivors.len();
        let feasible = violations[front[0]] == 0.0;
        let members: Vec<(usize, f64)> = if !feasible {
            front.into_iter().take(room).map(|i| (i, 0.0)).collect()
        } else if front.len() > room && truncation == Truncation::PruningCrowding {
            prune_by_crowding(&objectives, &front, room).into_iter().map(|(p, d)| (front[p], d)).collect()
        } else {
            let mut members: Vec<(usize, f64)> =
                front.iter().copied().zip(crowding_distance(&objectives, &front)).collect();
            if members.len() > room {
                members.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
                members.truncate(room);
            }
            members
        };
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
