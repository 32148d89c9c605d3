//! Pareto ranking for NSGA-II (Deb, Pratap, Agarwal & Meyarivan, "A fast and elitist multiobjective
//! genetic algorithm: NSGA-II", IEEE TEC 6(2), 2002): constrained domination (section VI), non-dominated
//! sorting (section III-A; computed here by the faster ENS-BS, same fronts) and the crowding distance
//! (section III-B).

use std::cmp::Ordering;

/// The Pareto relation between two objective vectors (all minimised).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// The first is no worse in every objective and better in one.
    Dominates,
    /// The second dominates the first.
    Dominated,
    /// Neither dominates (including equal vectors).
    Indifferent,
}

/// Pareto relation of `a` to `b` (minimisation).
pub fn pareto_relation(a: &[f64], b: &[f64]) -> Relation {
    let (mut a_better, mut b_better) = (false, false);
    for (x, y) in a.iter().zip(b) {
        if x < y {
            a_better = true;
        } else if y < x {
            b_better = true;
        }
        if a_better && b_better {
            return Relation::Indifferent;
        }
    }
    match (a_better, b_better) {
        (true, false) => Relation::Dominates,
        (false, true) => Relation::Dominated,
        _ => Relation::Indifferent,
    }
}

/// Deb's constrained domination: a feasible design (violation 0) dominates an infeasible one; of two
/// infeasible designs the one with the smaller total violation dominates; two feasible designs compare
/// by Pareto dominance. `cv_*` are total constraint violations (`>= 0`, infinite for invalid designs).
pub fn constrained_relation(a: &[f64], cv_a: f64, b: &[f64], cv_b: f64) -> Relation {
    if cv_a == 0.0 && cv_b == 0.0 {
        return pareto_relation(a, b);
    }
    match cv_a.partial_cmp(&cv_b) {
        Some(Ordering::Less) => Relation::Dominates,
        Some(Ordering::Greater) => Relation::Dominated,
        _ => Relation::Indifferent,
    }
}

/// Non-dominated sort under constrained domination. `objectives[i]` and `violations[i]` describe design
/// `i` (`violations` shorter than `objectives` count as 0). Returns the fronts (front 0 = non-dominated),
/// each a list of indices in ascending order: the same fronts as Deb et al.'s fast non-dominated sort.
///
/// Feasible designs are sorted by the efficient non-dominated sort with binary search (ENS-BS, Zhang, Tian,
/// Cheng & Jin, IEEE TEC 19(2), 2015): in lexicographic order a design can only be dominated by earlier
/// ones, and "dominated by some member of front k" is monotone in k, so each design finds its front by
/// binary search. Infeasible designs follow in fronts of equal total violation, ascending (under Deb's
/// constrained domination two infeasible designs with equal violation are indifferent).
pub fn non_dominated_sort<O: AsRef<[f64]>>(objectives: &[O], violations: &[f64]) -> Vec<Vec<usize>> {
    let cv = |i: usize| violations.get(i).copied().unwrap_or(0.0);
    let (feasible, mut infeasible): (Vec<usize>, Vec<usize>) = (0..objectives.len()).partition(|&i| cv(i) == 0.0);
    let mut fronts = efficient_sort(objectives, feasible);
    infeasible.sort_by(|&a, &b| cv(a).total_cmp(&cv(b)).then(a.cmp(&b)));
    for group in infeasible.chunk_by(|&a, &b| cv(a) == cv(b)) {
        fronts.push(group.to_vec());
    }
    for f in &mut fronts {
        f.sort_unstable();
    }
    fronts
}

/// ENS-BS on the designs `members` (all feasible).
fn efficient_sort<O: AsRef<[f64]>>(objectives: &[O], mut members: Vec<usize>) -> Vec<Vec<usize>> {
    let f = |i: usize| objectives[i].as_ref();
    members.sort_by(|&a, &b| {
        f(a).iter()
            .zip(f(b))
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(Ordering::Equal)
            .then(a.cmp(&b))
    });
    let m = members.first().map_or(0, |&i| f(i).len());
    // the objectives in sorted order, contiguous: the dominance checks below read them linearly
    let sorted: Vec<f64> = members.iter().flat_map(|&i| f(i).iter().copied()).collect();
    let point = |p: usize| &sorted[m * p..m * (p + 1)];
    let mut fronts: Vec<Vec<usize>> = Vec::new();
    // with three objectives, per front the staircase of its members' (f2, f3) that no other member
    // weakly dominates in those two, f2 ascending (so f3 descending): it answers "does a member
    // dominate p" by one binary search instead of a scan of the front
    let mut stairs: Vec<Vec<(f64, f64)>> = Vec::new();
    for p in 0..members.len() {
        let x = point(p);
        // an exact copy of the previous design is dominated by the same designs: same front
        if p > 0 && point(p - 1) == x {
            let k = fronts.iter().position(|f| f.last() == Some(&(p - 1))).expect("p - 1 has a front");
            fronts[k].push(p);
            continue;
        }
        // q precedes p lexicographically, so q[0] <= p[0] and (p differing from every earlier design
        // but its copies, handled above) q dominates p iff q <= p in the other objectives. With two
        // objectives a front's last member has its smallest f2, so it alone decides.
        let k = match m {
            2 => fronts.partition_point(|front| {
                let q = point(front[front.len() - 1]);
                q[1] < x[1] || (q[1] == x[1] && q[0] < x[0])
            }),
            3 => stairs.partition_point(|stair| {
                let below = stair.partition_point(|s| s.0 <= x[1]);
                below > 0 && stair[below - 1].1 <= x[2]
            }),
            _ => fronts.partition_point(|front| {
                front.iter().rev().any(|&q| point(q)[1..].iter().zip(&x[1..]).all(|(a, b)| a <= b))
            }),
        };
        if k == fronts.len() {
            fronts.push(Vec::new());
            stairs.push(Vec::new());
        }
        fronts[k].push(p);
        if m == 3 {
            // p is not dominated within front k, so no step weakly dominates (f2, f3); drop the
            // steps it weakly dominates (f2 >= p2 and f3 >= p3: a run starting where f2 >= p2)
            let stair = &mut stairs[k];
            let at = stair.partition_point(|s| s.0 < x[1]);
            let end = at + stair[at..].iter().take_while(|s| s.1 >= x[2]).count();
            stair.splice(at..end, [(x[1], x[2])]);
        }
    }
    for front in &mut fronts {
        front.iter_mut().for_each(|p| *p = members[*p]);
    }
    fronts
}

/// Crowding distance of the members of one front (Deb et al. 2002, III-B): per objective, sort the front,
/// give both extremes infinity and every inner member the gap between its neighbours divided by the
/// objective's range; sum over objectives. An objective with zero (or non-finite) range adds nothing, not even
/// the infinite extremes (as pymoo's `calc_crowding_distance`). Ties are broken by the
/// position in `front`, so the result is deterministic. Returns one distance per member of `front`.
pub fn crowding_distance<O: AsRef<[f64]>>(objectives: &[O], front: &[usize]) -> Vec<f64> {
    let n = front.len();
    let mut distance = vec![0.0; n];
    if n == 0 {
        return distance;
    }
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = objectives[front[0]].as_ref().len();
    let mut order: Vec<(f64, usize)> = Vec::with_capacity(n);
    for k in 0..m {
        order.clear();
        order.extend(front.iter().enumerate().map(|(p, &i)| (objectives[i].as_ref()[k], p)));
        order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let range = order[n - 1].0 - order[0].0;
        if range <= 0.0 || !range.is_finite() {
            continue;
        }
        distance[order[0].1] = f64::INFINITY;
        distance[order[n - 1].1] = f64::INFINITY;
        for w in 1..n - 1 {
            distance[order[w].1] += (order[w + 1].0 - order[w - 1].0) / range;
        }
    }
    distance
}

/// Thins `front` to `keep` members by removing, one at a time, the member with the smallest crowding
/// distance and recomputing the distances of its neighbours after each removal ("pruning" crowding,
/// Kukkonen & Deb, "Improved pruning of non-dominated solutions based on crowding distance for
/// bi-objective optimization problems", CEC 2006; pymoo's `crowding_func="pcd"`). One-shot truncation
/// by [`crowding_distance`] can drop both members of a close pair and leave a gap; pruning removes one
/// and keeps the other, so the kept set is spread more evenly. Normalisation uses the full front's
/// ranges; ties go to the member later in `front` (removed first). Returns the kept positions in
/// `front` (ascending) with their crowding distances among the kept members. Cost
/// O(n (m log n + n - keep)) for n members and m objectives.
pub fn prune_by_crowding<O: AsRef<[f64]>>(objectives: &[O], front: &[usize], keep: usize) -> Vec<(usize, f64)> {
    const NONE: usize = usize::MAX;
    let n = front.len();
    if keep >= n {
        return crowding_distance(objectives, front).into_iter().enumerate().collect();
    }
    let m = if n == 0 { 0 } else { objectives[front[0]].as_ref().len() };
    let value = |p: usize, k: usize| objectives[front[p]].as_ref()[k];
    // Per objective with a positive finite range: the members as a doubly linked list in sorted order.
    let mut lists: Vec<(usize, f64, Vec<usize>, Vec<usize>)> = Vec::with_capacity(m);
    let mut order: Vec<usize> = (0..n).collect();
    for k in 0..m {
        order.sort_by(|&a, &b| value(a, k).total_cmp(&value(b, k)).then(a.cmp(&b)));
        let range = value(order[n - 1], k) - value(order[0], k);
        if range <= 0.0 || !range.is_finite() {
            continue;
        }
        let (mut prev, mut next) = (vec![NONE; n], vec![NONE; n]);
        for w in order.windows(2) {
            next[w[0]] = w[1];
            prev[w[1]] = w[0];
        }
        lists.push((k, range, prev, next));
    }
    let distance_of = |p: usize, lists: &[(usize, f64, Vec<usize>, Vec<usize>)]| -> f64 {
        let mut d = 0.0;
        for (k, range, prev, next) in lists {
            if prev[p] == NONE || next[p] == NONE {
                return f64::INFINITY;
            }
            d += (value(next[p], *k) - value(prev[p], *k)) / range;
        }
        d
    };
    let mut distance: Vec<f64> = (0..n).map(|p| distance_of(p, &lists)).collect();
    let mut alive = vec![true; n];
    for _ in keep..n {
        let mut worst = NONE;
        for p in (0..n).rev() {
            if alive[p] && (worst == NONE || distance[p] < distance[worst]) {
                worst = p;
            }
        }
        alive[worst] = false;
        let mut touched = Vec::with_capacity(2 * lists.len());
        for (_, _, prev, next) in &mut lists {
            let (a, b) = (prev[worst], next[worst]);
            if a != NONE {
                next[a] = b;
                touched.push(a);
            }
            if b != NONE {
                prev[b] = a;
                touched.push(b);
            }
        }
        for q in touched {
            distance[q] = distance_of(q, &lists);
        }
    }
    (0..n).filter(|&p| alive[p]).map(|p| (p, distance[p])).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relations() {
        assert_eq!(pareto_relation(&[1.0, 1.0], &[2.0, 1.0]), Relation::Dominates);
        assert_eq!(pareto_relation(&[2.0, 1.0], &[1.0, 1.0]), Relation::Dominated);
        assert_eq!(pareto_relation(&[1.0, 2.0], &[2.0, 1.0]), Relation::Indifferent);
        assert_eq!(pareto_relation(&[1.0, 2.0], &[1.0, 2.0]), Relation::Indifferent);
        // Feasible beats infeasible whatever the objectives; smaller violation beats larger.
        assert_eq!(constrained_relation(&[9.0], 0.0, &[0.0], 0.1), Relation::Dominates);
        assert_eq!(constrained_relation(&[0.0], 0.5, &[9.0], 0.1), Relation::Dominated);
        assert_eq!(constrained_relation(&[0.0], f64::INFINITY, &[9.0], 1e9), Relation::Dominated);
        assert_eq!(constrained_relation(&[0.0], 0.2, &[9.0], 0.2), Relation::Indifferent);
    }

    #[test]
    fn sort_hand_made_set() {
        // 0 (1,5) 1 (2,3) 2 (4,1): front 0; 3 (3,4) dominated by 1; 4 (5,5) dominated by 3; 5 (2,3) = 1.
        let pts = vec![vec![1.0, 5.0], vec![2.0, 3.0], vec![4.0, 1.0], vec![3.0, 4.0], vec![5.0, 5.0], vec![2.0, 3.0]];
        let fronts = non_dominated_sort(&pts, &[]);
        assert_eq!(fronts, vec![vec![0, 1, 2, 5], vec![3], vec![4]]);
    }

    #[test]
    fn sort_puts_infeasible_behind_by_violation() {
        let pts = vec![vec![0.0, 0.0], vec![5.0, 5.0], vec![6.0, 1.0], vec![-1.0, -1.0], vec![-2.0, -2.0]];
        let cv = [0.3, 0.0, 0.0, 0.1, f64::INFINITY];
        let fronts = non_dominated_sort(&pts, &cv);
        assert_eq!(fronts, vec![vec![1, 2], vec![3], vec![0], vec![4]]);
    }

    #[test]
    fn sort_matches_definition_on_random_sets_with_ties() {
        // Reference: a design's front is 1 + the highest front of any design that dominates it.
        let mut rng = crate::optimize::rng::Rng::from_seed(4);
        for m in [2usize, 3, 4] {
            for _ in 0..100 {
                let n = 1 + rng.below(80);
                let pts: Vec<Vec<f64>> = (0..n).map(|_| (0..m).map(|_| rng.below(6) as f64).collect()).collect();
                let cv: Vec<f64> =
                    (0..n).map(|_| if rng.uniform() < 0.2 { rng.below(3) as f64 } else { 0.0 }).collect();
                let mut rank = vec![0usize; n];
                let mut changed = true;
                while changed {
                    changed = false;
                    for i in 0..n {
                        for j in 0..n {
                            let dominates = constrained_relation(&pts[j], cv[j], &pts[i], cv[i]) == Relation::Dominates;
                            if dominates && rank[i] < rank[j] + 1 {
                                rank[i] = rank[j] + 1;
                                changed = true;
                            }
                        }
                    }
                }
                let fronts = non_dominated_sort(&pts, &cv);
                for (k, front) in fronts.iter().enumerate() {
                    assert!(front.windows(2).all(|w| w[0] < w[1]));
                    for &i in front {
                        assert_eq!(rank[i], k, "m {m}: design {i} {:?} cv {}", pts[i], cv[i]);
                    }
                }
                assert_eq!(fronts.iter().map(Vec::len).sum::<usize>(), n);
            }
        }
    }

    #[test]
    fn crowding_hand_made_front() {
        // Front on a line: x = 0, 1, 3, 4 with y = 4 - x. Range 4 in both objectives.
        let pts = vec![vec![3.0, 1.0], vec![0.0, 4.0], vec![1.0, 3.0], vec![4.0, 0.0]];
        let d = crowding_distance(&pts, &[0, 1, 2, 3]);
        assert!(d[1].is_infinite() && d[3].is_infinite());
        // Member (1,3): neighbours x 0 and 3 -> 3/4 per objective -> 1.5; member (3,1): 3/4 * 2 = 1.5.
        assert!((d[2] - 1.5).abs() < 1e-15);
        assert!((d[0] - 1.5).abs() < 1e-15);
        let d = crowding_distance(&pts, &[0, 2]);
        assert!(d.iter().all(|v| v.is_infinite()));
        // Zero range in an objective contributes nothing.
        let flat = vec![vec![0.0, 1.0], vec![1.0, 1.0], vec![3.0, 1.0]];
        let d = crowding_distance(&flat, &[0, 1, 2]);
        assert!((d[1] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn pruning_keeps_one_of_a_close_pair_where_one_shot_truncation_drops_both() {
        // A front on the line f2 = 1 - f1; 0.40 and 0.41 are the two most crowded members.
        let xs = [0.0, 0.19, 0.4, 0.41, 0.6, 0.8, 1.0];
        let pts: Vec<Vec<f64>> = xs.iter().map(|&x| vec![x, 1.0 - x]).collect();
        let front: Vec<usize> = (0..xs.len()).collect();
        let d = crowding_distance(&pts, &front);
        let mut one_shot: Vec<usize> = front.clone();
        one_shot.sort_by(|&a, &b| d[b].total_cmp(&d[a]).then(a.cmp(&b)));
        one_shot.truncate(5);
        assert!(!one_shot.contains(&2) && !one_shot.contains(&3));
        let kept: Vec<usize> = prune_by_crowding(&pts, &front, 5).into_iter().map(|(p, _)| p).collect();
        assert_eq!(kept.len(), 5);
        assert!(kept.contains(&2) != kept.contains(&3), "kept {kept:?}");
        assert!(kept.contains(&0) && kept.contains(&6), "extremes kept: {kept:?}");
        // Nothing to remove: the plain crowding distances.
        let all = prune_by_crowding(&pts, &front, 7);
        assert_eq!(all.iter().map(|&(p, _)| p).collect::<Vec<_>>(), front);
        assert!(all.iter().zip(&d).all(|(&(_, a), &b)| a == b));
    }

    #[test]
    fn pruning_equals_recomputing_every_distance_after_each_removal() {
        let mut rng = crate::optimize::rng::Rng::from_seed(11);
        for (m, n, keep) in [(2, 30, 12), (3, 40, 17), (2, 9, 4)] {
            let pts: Vec<Vec<f64>> = (0..n).map(|_| (0..m).map(|_| rng.uniform()).collect()).collect();
            let front: Vec<usize> = (0..n).collect();
            // Reference: full recomputation after each removal, ties to the later member. The extremes
            // are never removed here (keep >= 2m), so the ranges stay those of the full front.
            let mut alive = front.clone();
            while alive.len() > keep {
                let d = crowding_distance(&pts, &alive);
                let worst = (0..alive.len()).rev().min_by(|&a, &b| d[a].total_cmp(&d[b])).unwrap();
                alive.remove(worst);
            }
            let d = crowding_distance(&pts, &alive);
            let pruned = prune_by_crowding(&pts, &front, keep);
            assert_eq!(pruned.iter().map(|&(p, _)| p).collect::<Vec<_>>(), alive);
            for (&(_, a), &b) in pruned.iter().zip(&d) {
                assert!(a == b || (a - b).abs() < 1e-12, "{a} vs {b}");
            }
        }
    }
}
