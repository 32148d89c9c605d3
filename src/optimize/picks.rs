//! Choosing a handful of representative designs from a front for the architect (labelled A1, A2, ...).
//!
//! Rule, on objectives normalised to [0, 1] over the front:
//! 1. the extremes: the best design in each objective (ties: smaller normalised sum, then position);
//! 2. the knee: with two objectives, the design farthest from the line through the two extremes (Das 1999,
//!    "On characterizing the knee of the Pareto curve"); with three or more, the design closest to the ideal
//!    point (Euclidean, compromise programming), since no single line through the extremes exists;
//! 3. the rest evenly spread: with two objectives, at equal arc-length steps along the front (sorted by the
//!    first objective), each target taking the nearest design not yet picked; with three or more, greedy
//!    farthest-point sampling (each next pick maximises its distance to the picks so far).

use serde::Serialize;

/// Why a design was picked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum PickReason {
    /// Best in this objective (0-based index).
    Extreme {
        /// The objective.
        objective: usize,
    },
    /// The knee of the front.
    Knee,
    /// Evenly spread along the front.
    Spread,
}

/// One picked design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pick {
    /// "A1", "A2", ...
    pub label: String,
    /// Index into the front passed to [`pick_designs`].
    pub index: usize,
    /// The rule that chose it.
    pub reason: PickReason,
}

/// Picks up to `k` distinct designs from `front` (objective vectors of equal length, minimised, finite)
/// by the rule in the module documentation; fewer when the front is smaller. Deterministic.
pub fn pick_designs<O: AsRef<[f64]>>(front: &[O], k: usize) -> Vec<Pick> {
    let n = front.len();
    if n == 0 || k == 0 {
        return Vec::new();
    }
    let m = front[0].as_ref().len();
    let z = normalised(front, m);
    let sum = |i: usize| z[i].iter().sum::<f64>();
    let mut picks: Vec<(usize, PickReason)> = Vec::new();
    let taken = |picks: &[(usize, PickReason)], i: usize| picks.iter().any(|p| p.0 == i);

    let value = |i: usize, objective: usize| z[i][objective];
    for objective in 0..m {
        let best = (0..n).min_by(|&a, &b| {
            value(a, objective).total_cmp(&value(b, objective)).then(sum(a).total_cmp(&sum(b))).then(a.cmp(&b))
        });
        if let Some(best) = best.filter(|&b| picks.len() < k && !taken(&picks, b)) {
            picks.push((best, PickReason::Extreme { objective }));
        }
    }
    if picks.len() < k {
        if let Some(knee) = knee(&z, &picks.iter().map(|p| p.0).collect::<Vec<_>>()) {
            picks.push((knee, PickReason::Knee));
        }
    }
    let chosen: Vec<usize> = picks.iter().map(|p| p.0).collect();
    let remaining = k.min(n) - picks.len();
    let spread = if m == 2 { spread_2d(&z, &chosen, remaining) } else { farthest_points(&z, &chosen, remaining) };
    picks.extend(spread.into_iter().map(|i| (i, PickReason::Spread)));
    picks
        .into_iter()
        .enumerate()
        .map(|(j, (index, reason))| Pick { label: format!("A{}", j + 1), index, reason })
        .collect()
}

/// Objectives scaled to [0, 1] per objective over the front (0 where the range is 0).
fn normalised<O: AsRef<[f64]>>(front: &[O], m: usize) -> Vec<Vec<f64>> {
    let (mut lo, mut hi) = (vec![f64::INFINITY; m], vec![f64::NEG_INFINITY; m]);
    for f in front {
        for (k, &v) in f.as_ref().iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    front
        .iter()
        .map(|f| {
            f.as_ref()
                .iter()
                .enumerate()
                .map(|(k, &v)| if hi[k] > lo[k] { (v - lo[k]) / (hi[k] - lo[k]) } else { 0.0 })
                .collect()
        })
        .collect()
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

/// The knee among designs not in `chosen` (see the module documentation).
fn knee(z: &[Vec<f64>], chosen: &[usize]) -> Option<usize> {
    let free = (0..z.len()).filter(|i| !chosen.contains(i));
    let ideal = vec![0.0; z[0].len()];
    if z[0].len() == 2 && chosen.len() >= 2 {
        let (a, b) = (&z[chosen[0]], &z[chosen[1]]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len > 0.0 {
            // Distance to the line through the extremes, on the side of the ideal point.
            let score = |i: usize| ((z[i][0] - a[0]) * dy - (z[i][1] - a[1]) * dx).abs() / len;
            return free.max_by(|&p, &q| score(p).total_cmp(&score(q)).then(q.cmp(&p)));
        }
    }
    free.min_by(|&p, &q| distance(&z[p], &ideal).total_cmp(&distance(&z[q], &ideal)).then(p.cmp(&q)))
}

/// `count` designs evenly spaced along a 2-objective front: targets at equal arc-length steps, each taking
/// the nearest design not yet chosen.
fn spread_2d(z: &[Vec<f64>], chosen: &[usize], count: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..z.len()).collect();
    order.sort_by(|&a, &b| z[a][0].total_cmp(&z[b][0]).then(a.cmp(&b)));
    let mut arc = vec![0.0; z.len()];
    for w in 1..order.len() {
        arc[order[w]] = arc[order[w - 1]] + distance(&z[order[w]], &z[order[w - 1]]);
    }
    let total = arc[order[order.len() - 1]];
    let mut taken = chosen.to_vec();
    let mut out = Vec::with_capacity(count);
    for j in 1..=count {
        let target = total * j as f64 / (count + 1) as f64;
        let nearest = (0..z.len())
            .filter(|i| !taken.contains(i))
            .min_by(|&p, &q| (arc[p] - target).abs().total_cmp(&(arc[q] - target).abs()).then(p.cmp(&q)));
        if let Some(i) = nearest {
            taken.push(i);
            out.push(i);
        }
    }
    out
}

/// `count` designs by greedy farthest-point sampling: each next one is the free design farthest from every
/// design chosen so far.
fn farthest_points(z: &[Vec<f64>], chosen: &[usize], count: usize) -> Vec<usize> {
    let mut taken = chosen.to_vec();
    let mut out = Vec::with_capacity(count);
    for _ in 0..count {
        let gap = |i: usize| taken.iter().map(|&c| distance(&z[i], &z[c])).fold(f64::INFINITY, f64::min);
        let next =
            (0..z.len()).filter(|i| !taken.contains(i)).max_by(|&p, &q| gap(p).total_cmp(&gap(q)).then(q.cmp(&p)));
        match next {
            Some(i) => {
                taken.push(i);
                out.push(i);
            }
            None => break,
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_extremes_knee_then_spread_on_a_convex_front() {
        // f2 = (1 - sqrt f1)^2-like convex front sampled at 21 points; the knee is near the middle bulge.
        let front: Vec<Vec<f64>> = (0..=20)
            .map(|i| {
                let t = i as f64 / 20.0;
                vec![t, (1.0 - t.sqrt()).powi(2)]
            })
            .collect();
        let picks = pick_designs(&front, 8);
        assert_eq!(picks.len(), 8);
        assert_eq!(picks[0].index, 0);
        assert_eq!(picks[0].reason, PickReason::Extreme { objective: 0 });
        assert_eq!(picks[1].index, 20);
        assert_eq!(picks[2].reason, PickReason::Knee);
        // The knee of (1 - sqrt t)^2 w.r.t. the line f1 + f2 = 1 is at t = 1/4 (index 5).
        assert_eq!(picks[2].index, 5);
        let labels: Vec<&str> = picks.iter().map(|p| p.label.as_str()).collect();
        assert_eq!(labels, ["A1", "A2", "A3", "A4", "A5", "A6", "A7", "A8"]);
        let mut idx: Vec<usize> = picks.iter().map(|p| p.index).collect();
        idx.sort_unstable();
        idx.dedup();
        assert_eq!(idx.len(), 8, "picks are distinct");
    }

    #[test]
    fn small_fronts_and_many_objectives() {
        assert!(pick_designs::<Vec<f64>>(&[], 8).is_empty());
        let two = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
        assert_eq!(pick_designs(&two, 8).len(), 2);
        let three_d: Vec<Vec<f64>> = (0..30)
            .map(|i| {
                let a = i as f64 * 0.05;
                vec![a.cos() * 0.5, a.sin() * 0.5, 1.0 - 0.01 * i as f64]
            })
            .collect();
        let picks = pick_designs(&three_d, 6);
        assert_eq!(picks.len(), 6);
        assert!(picks.iter().any(|p| p.reason == PickReason::Knee));
    }
}
