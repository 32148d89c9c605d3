//! Variation and selection operators of NSGA-II, following pymoo 0.6's definitions (Blank & Deb,
//! "pymoo: Multi-objective optimization in Python", IEEE Access 2020): simulated binary crossover
//! (Deb & Agrawal 1995, bounded form of Deb & Goyal 1996), polynomial mutation (Deb & Goyal 1996) and
//! binary tournament selection on random permutations.

use crate::optimize::dominance::{pareto_relation, Relation};
use crate::optimize::problem::GeneSpec;
use crate::optimize::rng::Rng;
use serde::{Deserialize, Serialize};

/// Parents closer than this in a variable are not crossed in it (pymoo's `eps`).
const SBX_EPS: f64 = 1e-14;

/// How a binary tournament between two feasible designs is decided (an infeasible design always loses
/// to a feasible one, and of two infeasible designs the smaller violation wins).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TournamentRule {
    /// Pareto dominance between the two, then larger crowding distance (pymoo's NSGA2 default,
    /// `comp_by_dom_and_crowding`).
    #[default]
    DominanceThenCrowding,
    /// Lower non-domination rank, then larger crowding distance: Deb et al.'s crowded-comparison operator
    /// (pymoo's `comp_by_rank_and_crowding`).
    RankThenCrowding,
}

/// What a tournament needs to know about a population member.
pub(crate) struct Contestant<'a> {
    pub objectives: &'a [f64],
    pub violation: f64,
    pub rank: usize,
    pub crowding: f64,
}

/// Winner of one binary tournament between `a` and `b` (indices into `pop`); ties go to a fair coin.
fn tournament(pop: &[Contestant], a: usize, b: usize, rule: TournamentRule, rng: &mut Rng) -> usize {
    let (x, y) = (&pop[a], &pop[b]);
    let coin = |rng: &mut Rng| if rng.uniform() < 0.5 { a } else { b };
    if x.violation > 0.0 || y.violation > 0.0 {
        return if x.violation < y.violation {
            a
        } else if y.violation < x.violation {
            b
        } else {
            coin(rng)
        };
    }
    let decided = match rule {
        TournamentRule::DominanceThenCrowding => match pareto_relation(x.objectives, y.objectives) {
            Relation::Dominates => Some(a),
            Relation::Dominated => Some(b),
            Relation::Indifferent => None,
        },
        TournamentRule::RankThenCrowding => match x.rank.cmp(&y.rank) {
            std::cmp::Ordering::Less => Some(a),
            std::cmp::Ordering::Greater => Some(b),
            std::cmp::Ordering::Equal => None,
        },
    };
    decided.unwrap_or_else(|| {
        if x.crowding > y.crowding {
            a
        } else if y.crowding > x.crowding {
            b
        } else {
            coin(rng)
        }
    })
}

/// Selects `2 * n_matings` parents by binary tournaments. As pymoo's `TournamentSelection`, contestants
/// are drawn from concatenated random permutations of the population, so every member enters about the
/// same number of tournaments. Returns the parent pairs.
pub(crate) fn select_parents(
    pop: &[Contestant],
    n_matings: usize,
    rule: TournamentRule,
    rng: &mut Rng,
) -> Vec<(usize, usize)> {
    let n_draws = 4 * n_matings;
    let mut draws = Vec::with_capacity(n_draws + pop.len());
    while draws.len() < n_draws {
        draws.extend(rng.permutation(pop.len()));
    }
    let winners: Vec<usize> =
        (0..2 * n_matings).map(|t| tournament(pop, draws[2 * t], draws[2 * t + 1], rule, rng)).collect();
    winners.chunks_exact(2).map(|w| (w[0], w[1])).collect()
}

/// `x^e`, by repeated multiplication when `e` is a small integer (the default distribution indices make
/// `eta + 1` integral; `powi` is several times faster than `powf` and as accurate for these exponents).
fn pow(x: f64, e: f64) -> f64 {
    if e.fract() == 0.0 && e.abs() <= 64.0 {
        x.powi(e as i32)
    } else {
        x.powf(e)
    }
}

/// The spread factor of bounded SBX for one child (pymoo's `calc_betaq`): `beta` measures the distance
/// to the nearer bound relative to the parents' gap, `u` is uniform in [0, 1).
fn sbx_betaq(beta: f64, eta: f64, u: f64) -> f64 {
    let alpha = 2.0 - pow(beta, -(eta + 1.0));
    if u <= 1.0 / alpha {
        (u * alpha).powf(1.0 / (eta + 1.0))
    } else {
        (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
    }
}

/// Settings of the variation operators (see [`crate::optimize::OptimizeOptions`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Variation {
    pub crossover_probability: f64,
    pub crossover_variable_probability: f64,
    pub crossover_swap_probability: f64,
    pub eta_c: f64,
    pub mutation_variable_probability: f64,
    pub eta_m: f64,
}

/// Simulated binary crossover of two parents into two children. With probability
/// `crossover_probability` the mating crosses; then each variable is crossed with probability
/// `crossover_variable_probability` (unless the parents coincide in it or its bounds are equal), the two
/// child values are swapped with probability `crossover_swap_probability`, and the results are clipped
/// to the bounds. Otherwise the children are copies of the parents.
pub(crate) fn sbx(genes: &[GeneSpec], p1: &[f64], p2: &[f64], v: &Variation, rng: &mut Rng) -> (Vec<f64>, Vec<f64>) {
    let (mut c1, mut c2) = (p1.to_vec(), p2.to_vec());
    if rng.uniform() >= v.crossover_probability {
        return (c1, c2);
    }
    for (i, g) in genes.iter().enumerate() {
        if rng.uniform() >= v.crossover_variable_probability {
            continue;
        }
        let (xl, xu) = (g.min, g.max);
        if (p1[i] - p2[i]).abs() <= SBX_EPS || xl == xu {
            continue;
        }
        let (y1, y2) = (p1[i].min(p2[i]), p1[i].max(p2[i]));
        let delta = y2 - y1;
        let u = rng.uniform();
        let b1 = sbx_betaq(1.0 + 2.0 * (y1 - xl) / delta, v.eta_c, u);
        let b2 = sbx_betaq(1.0 + 2.0 * (xu - y2) / delta, v.eta_c, u);
        let mut a = 0.5 * ((y1 + y2) - b1 * delta);
        let mut b = 0.5 * ((y1 + y2) + b2 * delta);
        if rng.uniform() < v.crossover_swap_probability {
            std::mem::swap(&mut a, &mut b);
        }
        c1[i] = a.clamp(xl, xu);
        c2[i] = b.clamp(xl, xu);
    }
    (c1, c2)
}

/// Polynomial mutation (pymoo's `mut_pm`): each variable with probability
/// `mutation_variable_probability` (and unequal bounds) moves by `deltaq * (xu - xl)`, clipped to bounds.
pub(crate) fn polynomial_mutation(genes: &[GeneSpec], x: &mut [f64], v: &Variation, rng: &mut Rng) {
    let eta = v.eta_m;
    let root = 1.0 / (eta + 1.0);
    for (g, xi) in genes.iter().zip(x.iter_mut()) {
        if rng.uniform() >= v.mutation_variable_probability || g.min == g.max {
            continue;
        }
        let (xl, xu) = (g.min, g.max);
        let d1 = (*xi - xl) / (xu - xl);
        let d2 = (xu - *xi) / (xu - xl);
        let u = rng.uniform();
        let deltaq = if u <= 0.5 {
            let val = 2.0 * u + (1.0 - 2.0 * u) * pow(1.0 - d1, eta + 1.0);
            val.powf(root) - 1.0
        } else {
            let val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * pow(1.0 - d2, eta + 1.0);
            1.0 - val.powf(root)
        };
        *xi = (*xi + deltaq * (xu - xl)).clamp(xl, xu);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variation() -> Variation {
        Variation {
            crossover_probability: 1.0,
            crossover_variable_probability: 1.0,
            crossover_swap_probability: 0.0,
            eta_c: 15.0,
            mutation_variable_probability: 1.0,
            eta_m: 20.0,
        }
    }

    #[test]
    fn sbx_children_are_symmetric_about_the_parents_mean_away_from_bounds() {
        // Far from the bounds beta is huge, betaq is the same for both children: c1 + c2 = p1 + p2.
        let genes = vec![GeneSpec::real("x", -1e6, 1e6)];
        let mut rng = Rng::from_seed(5);
        for _ in 0..1000 {
            let (c1, c2) = sbx(&genes, &[1.0], &[2.0], &variation(), &mut rng);
            assert!((c1[0] + c2[0] - 3.0).abs() < 1e-9);
        }
    }

    #[test]
    fn sbx_and_mutation_stay_in_bounds_and_respect_fixed_genes() {
        let genes = vec![GeneSpec::real("x", 0.0, 1.0), GeneSpec::real("fixed", 2.0, 2.0)];
        let mut rng = Rng::from_seed(9);
        for _ in 0..2000 {
            let (mut c1, c2) = sbx(&genes, &[0.01, 2.0], &[0.99, 2.0], &variation(), &mut rng);
            polynomial_mutation(&genes, &mut c1, &variation(), &mut rng);
            for c in [&c1, &c2] {
                assert!((0.0..=1.0).contains(&c[0]));
                assert_eq!(c[1], 2.0);
            }
        }
    }

    #[test]
    fn mutation_spread_shrinks_with_eta() {
        let genes = vec![GeneSpec::real("x", 0.0, 1.0)];
        let mut rng = Rng::from_seed(2);
        let mean_step = |eta: f64, rng: &mut Rng| {
            let v = Variation { eta_m: eta, ..variation() };
            (0..5000)
                .map(|_| {
                    let mut x = [0.5];
                    polynomial_mutation(&genes, &mut x, &v, rng);
                    (x[0] - 0.5).abs()
                })
                .sum::<f64>()
                / 5000.0
        };
        let (wide, narrow) = (mean_step(5.0, &mut rng), mean_step(50.0, &mut rng));
        assert!(wide > 2.0 * narrow, "{wide} vs {narrow}");
    }

    #[test]
    fn tournament_prefers_feasible_then_dominating_then_crowding() {
        let c = |objectives: &'static [f64], violation: f64, rank: usize, crowding: f64| Contestant {
            objectives,
            violation,
            rank,
            crowding,
        };
        let pop = vec![c(&[5.0, 5.0], 0.0, 1, 0.1), c(&[0.0, 0.0], 0.5, 0, 9.0), c(&[1.0, 1.0], 0.0, 0, 0.2)];
        let mut rng = Rng::from_seed(1);
        let rule = TournamentRule::DominanceThenCrowding;
        assert_eq!(tournament(&pop, 0, 1, rule, &mut rng), 0);
        assert_eq!(tournament(&pop, 0, 2, rule, &mut rng), 2);
        let pop2 = vec![c(&[0.0, 1.0], 0.0, 0, 0.1), c(&[1.0, 0.0], 0.0, 0, 0.7)];
        assert_eq!(tournament(&pop2, 0, 1, rule, &mut rng), 1);
        // Rank rule: rank 0 beats rank 1 even with less crowding.
        let pop3 = vec![c(&[0.0, 1.0], 0.0, 1, 5.0), c(&[1.0, 0.0], 0.0, 0, 0.1)];
        assert_eq!(tournament(&pop3, 0, 1, TournamentRule::RankThenCrowding, &mut rng), 1);
        assert_eq!(tournament(&pop3, 0, 1, rule, &mut rng), 0);
    }
}
