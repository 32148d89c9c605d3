//! Run outputs, generic over any [`Problem`]: `pareto.csv` (the front), `history.csv` (every evaluation),
//! `front.json` (problem, options, per-generation figures, front, picks), `pareto.svg` (see
//! [`pareto_svg`]) and a printable front table; and [`read_run`], which
//! reads a run directory back for [`resume`](crate::optimize::resume).

use crate::error::{Error, Result};
use crate::optimize::history::History;
use crate::optimize::options::OptimizeOptions;
use crate::optimize::picks::Pick;
use crate::optimize::problem::{EvalStatus, Problem};
use crate::optimize::report::RunResult;
use crate::optimize::svg::pareto_svg;
use serde_json::{json, Value};
use std::path::Path;

/// The label of the pick at front position `i`, if any.
fn label_of(picks: &[Pick], i: usize) -> Option<&str> {
    picks.iter().find(|p| p.index == i).map(|p| p.label.as_str())
}

/// `front.json`: the problem's declaration, the options, the outcome, per-generation statistics, every
/// front member (with its history row and pick label) and the picks.
pub fn front_json<P: Problem + ?Sized>(
    problem: &P,
    opts: &OptimizeOptions,
    result: &RunResult,
    picks: &[Pick],
) -> Value {
    let front: Vec<Value> = result
        .front
        .iter()
        .enumerate()
        .map(|(i, &row)| {
            let r = &result.history.records[row];
            json!({
                "history_row": row,
                "generation": r.generation,
                "genes": r.genes,
                "objectives": r.evaluation.objectives,
                "constraints": r.evaluation.constraints,
                "feasible": r.evaluation.is_feasible(),
                "pick": label_of(picks, i),
            })
        })
        .collect();
    let picks: Vec<Value> = picks
        .iter()
        .map(|p| json!({"label": p.label, "front_index": p.index, "history_row": result.front[p.index], "reason": p.reason}))
        .collect();
    json!({
        "genes": problem.genes(),
        "objectives": problem.objective_names(),
        "constraints": problem.constraint_names(),
        "options": opts,
        "stop_reason": result.stop_reason,
        "evaluations": result.evaluations(),
        "seconds": result.seconds,
        "reference_point": result.reference_point,
        "hypervolume": result.final_hypervolume(),
        "generations": result.generations,
        "front": front,
        "picks": picks,
    })
}

/// A plain-text table of the front, one row per design (sorted by objectives), with its pick label,
/// history row, objectives and genes (the first 6 genes when there are more).
pub fn front_table<P: Problem + ?Sized>(problem: &P, result: &RunResult, picks: &[Pick]) -> String {
    const MAX_GENES: usize = 6;
    let genes = problem.genes();
    let shown = genes.len().min(MAX_GENES);
    let mut header = vec!["pick".to_string(), "row".to_string()];
    header.extend(problem.objective_names().iter().cloned());
    header.extend(genes[..shown].iter().map(|g| g.name.clone()));
    if genes.len() > shown {
        header.push(format!("(+{} genes)", genes.len() - shown));
    }
    let mut rows = vec![header];
    for (i, &row) in result.front.iter().enumerate() {
        let r = &result.history.records[row];
        let mut cells = vec![label_of(picks, i).unwrap_or("").to_string(), row.to_string()];
        cells.extend(r.evaluation.objectives.iter().map(|v| format!("{v:.6}")));
        cells.extend(r.genes[..shown].iter().map(|v| format!("{v:.4}")));
        if r.evaluation.status == EvalStatus::Invalid || !r.evaluation.is_feasible() {
            cells.push("infeasible".into());
        }
        rows.push(cells);
    }
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> =
        (0..columns).map(|c| rows.iter().filter_map(|r| r.get(c)).map(String::len).max().unwrap_or(0)).collect();
    let mut out = String::new();
    for r in &rows {
        let line: Vec<String> = r.iter().enumerate().map(|(c, cell)| format!("{cell:>w$}", w = widths[c])).collect();
        out.push_str(line.join("  ").trim_end());
        out.push('\n');
    }
    out
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::Io { path: path.display().to_string(), reason: e.to_string() })
}

/// Writes `pareto.csv`, `history.csv`, `front.json` and `pareto.svg` into `dir` (created if missing).
/// Errors: [`Error::Io`] naming the file.
pub fn write_run<P: Problem + ?Sized>(
    dir: &Path,
    problem: &P,
    opts: &OptimizeOptions,
    result: &RunResult,
    picks: &[Pick],
) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::Io { path: dir.display().to_string(), reason: e.to_string() })?;
    write(&dir.join("pareto.csv"), &result.history.csv_of(result.front.iter().copied()))?;
    write(&dir.join("history.csv"), &result.history.to_csv())?;
    let json = serde_json::to_string_pretty(&front_json(problem, opts, result, picks))
        .map_err(|e| Error::invalid("front.json", e.to_string()))?;
    write(&dir.join("front.json"), &json)?;
    write(&dir.join("pareto.svg"), &pareto_svg(result, picks))
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::Io { path: path.display().to_string(), reason: e.to_string() })
}

/// Reads a run directory written by [`write_run`] for `problem`: the options from `front.json` and the
/// bit-exact history from `history.csv`, ready for [`resume`](crate::optimize::resume).
///
/// Errors: [`Error::Io`] for a missing file, [`Error::Parse`] for a malformed `front.json` (format "JSON",
/// with serde's line) or `history.csv` (format "CSV").
pub fn read_run<P: Problem + ?Sized>(dir: &Path, problem: &P) -> Result<(OptimizeOptions, History)> {
    let front_path = dir.join("front.json");
    let json: Value = serde_json::from_str(&read(&front_path)?).map_err(|e| Error::Parse {
        format: "JSON".into(),
        line: e.line(),
        reason: format!("{}: {e}", front_path.display()),
    })?;
    let options =
        serde_json::from_value(json.get("options").cloned().unwrap_or(Value::Null)).map_err(|e| Error::Parse {
            format: "JSON".into(),
            line: 0,
            reason: format!("{}: field `options`: {e}", front_path.display()),
        })?;
    let history = History::from_csv(&read(&dir.join("history.csv"))?, problem)?;
    Ok((options, history))
}
