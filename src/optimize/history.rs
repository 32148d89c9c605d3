//! The archive of every evaluation of a run (Octopus's "history"), in evaluation order, with its CSV form.
//!
//! `history.csv` has one header row `generation,<genes>,<objectives>,<constraints>,status,message` and one
//! row per evaluation. Numbers are written in Rust's shortest round-trip form, so a history read back
//! is bit-identical to the one written, which is what makes resume exact.

use crate::error::{Error, Result};
use crate::optimize::problem::{EvalStatus, Evaluation, Problem};

/// One evaluated design.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// The generation that produced it (0 = initial population).
    pub generation: usize,
    /// The quantised gene vector.
    pub genes: Vec<f64>,
    /// What the problem returned (after the optimiser's contract checks).
    pub evaluation: Evaluation,
}

/// Every evaluation of a run, with the names of its columns.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    /// Gene names, in gene-vector order.
    pub gene_names: Vec<String>,
    /// Objective names.
    pub objective_names: Vec<String>,
    /// Constraint names.
    pub constraint_names: Vec<String>,
    /// The records, in evaluation order (grouped by generation, ascending).
    pub records: Vec<Record>,
}

/// Formats a number so that parsing it gives the same bits (`NaN`, `inf`, `-inf` for non-finite values).
pub fn format_number(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-5..1e16).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Quotes a CSV field when it holds a comma, a quote or a line break (RFC 4180).
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Splits CSV text into records of fields (RFC 4180: quoted fields may hold commas, quotes and newlines).
/// Returns each record with its 1-based starting line.
fn parse_csv(text: &str) -> Result<Vec<(usize, Vec<String>)>> {
    let mut rows = Vec::new();
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut chars = text.chars().peekable();
    let (mut line, mut row_line) = (1usize, 1usize);
    let mut in_quotes = false;
    let mut row_has_content = false;
    while let Some(c) = chars.next() {
        row_has_content = true;
        if in_quotes {
            match c {
                '"' if chars.peek() == Some(&'"') => {
                    chars.next();
                    field.push('"');
                }
                '"' => in_quotes = false,
                '\n' => {
                    line += 1;
                    field.push(c);
                }
                _ => field.push(c),
            }
            continue;
        }
        match c {
            '"' if field.is_empty() => in_quotes = true,
            ',' => fields.push(std::mem::take(&mut field)),
            '\r' => {}
            '\n' => {
                fields.push(std::mem::take(&mut field));
                rows.push((row_line, std::mem::take(&mut fields)));
                line += 1;
                row_line = line;
                row_has_content = false;
            }
            _ => field.push(c),
        }
    }
    if in_quotes {
        return Err(Error::Parse { format: "CSV".into(), line: row_line, reason: "unterminated quoted field".into() });
    }
    if row_has_content {
        fields.push(field);
        rows.push((row_line, fields));
    }
    Ok(rows)
}

impl History {
    /// An empty history for `problem`.
    pub fn new<P: Problem + ?Sized>(problem: &P) -> Self {
        History {
            gene_names: problem.genes().iter().map(|g| g.name.clone()).collect(),
            objective_names: problem.objective_names().to_vec(),
            constraint_names: problem.constraint_names().to_vec(),
            records: Vec::new(),
        }
    }

    /// Number of generations present (the highest generation index + 1; 0 when empty).
    pub fn generations(&self) -> usize {
        self.records.last().map_or(0, |r| r.generation + 1)
    }

    /// The header row of `history.csv` (and `pareto.csv`).
    pub fn csv_header(&self) -> String {
        let names = std::iter::once("generation")
            .chain(self.gene_names.iter().map(String::as_str))
            .chain(self.objective_names.iter().map(String::as_str))
            .chain(self.constraint_names.iter().map(String::as_str))
            .chain(["status", "message"]);
        names.map(csv_field).collect::<Vec<_>>().join(",")
    }

    /// One CSV row for `record` (no line break).
    pub fn csv_row(record: &Record) -> String {
        let e = &record.evaluation;
        let mut cols = vec![record.generation.to_string()];
        cols.extend(record.genes.iter().chain(&e.objectives).chain(&e.constraints).map(|&v| format_number(v)));
        cols.push(if e.status == EvalStatus::Ok { "ok".into() } else { "invalid".into() });
        cols.push(csv_field(&e.message));
        cols.join(",")
    }

    /// The CSV text of the records selected by `indices` (all records: [`History::to_csv`]).
    pub fn csv_of(&self, indices: impl IntoIterator<Item = usize>) -> String {
        let mut out = self.csv_header();
        out.push('\n');
        for i in indices {
            out.push_str(&Self::csv_row(&self.records[i]));
            out.push('\n');
        }
        out
    }

    /// The whole history as CSV.
    pub fn to_csv(&self) -> String {
        self.csv_of(0..self.records.len())
    }

    /// Reads a history written by [`History::to_csv`] for `problem`. The header must name exactly the
    /// problem's genes, objectives and constraints; generations must be non-decreasing.
    ///
    /// Errors: [`Error::Parse`] (format "CSV") with the line of the first bad row or header column.
    pub fn from_csv<P: Problem + ?Sized>(text: &str, problem: &P) -> Result<Self> {
        let mut history = History::new(problem);
        let err = |line: usize, reason: String| Error::Parse { format: "CSV".into(), line, reason };
        let rows = parse_csv(text)?;
        let Some((_, header)) = rows.first() else {
            return Err(err(1, "empty history: expected a header row".into()));
        };
        let expected: Vec<String> = parse_csv(&history.csv_header())?.remove(0).1;
        if header != &expected {
            let col =
                header.iter().zip(&expected).position(|(a, b)| a != b).unwrap_or(header.len().min(expected.len()));
            return Err(err(
                1,
                format!(
                    "header column {} is `{}` but this problem expects `{}` (the history was written for another problem)",
                    col + 1,
                    header.get(col).map_or("<missing>", String::as_str),
                    expected.get(col).map_or("<none>", String::as_str)
                ),
            ));
        }
        let (n_g, n_o, n_c) = (history.gene_names.len(), history.objective_names.len(), history.constraint_names.len());
        for (line, fields) in &rows[1..] {
            if fields.len() != expected.len() {
                return Err(err(*line, format!("{} fields, expected {}", fields.len(), expected.len())));
            }
            let number = |k: usize| -> Result<f64> {
                fields[k]
                    .trim()
                    .parse::<f64>()
                    .map_err(|_| err(*line, format!("column {} `{}` is not a number", k + 1, fields[k])))
            };
            let generation: usize = fields[0]
                .trim()
                .parse()
                .map_err(|_| err(*line, format!("generation `{}` is not a non-negative integer", fields[0])))?;
            if generation < history.generations().saturating_sub(1) {
                return Err(err(
                    *line,
                    format!("generation {generation} after generation {}", history.generations() - 1),
                ));
            }
            let values: Vec<f64> = (1..1 + n_g + n_o + n_c).map(number).collect::<Result<_>>()?;
            let status = match fields[1 + n_g + n_o + n_c].trim() {
                "ok" => EvalStatus::Ok,
                "invalid" => EvalStatus::Invalid,
                s => return Err(err(*line, format!("status `{s}` is neither `ok` nor `invalid`"))),
            };
            history.records.push(Record {
                generation,
                genes: values[..n_g].to_vec(),
                evaluation: Evaluation {
                    objectives: values[n_g..n_g + n_o].to_vec(),
                    constraints: values[n_g + n_o..].to_vec(),
                    status,
                    message: fields[2 + n_g + n_o + n_c].clone(),
                },
            });
        }
        Ok(history)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_bit_exactly() {
        for v in [0.1, 1.0 / 3.0, -2.5e-300, 1e300, 123456.789, f64::MIN_POSITIVE, -0.0, 7e-6, 1e16] {
            let s = format_number(v);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{v} -> {s}");
        }
        assert_eq!(format_number(f64::NAN), "NaN");
        assert_eq!(format_number(f64::NEG_INFINITY), "-inf");
        assert!(format_number(f64::INFINITY).parse::<f64>().unwrap().is_infinite());
    }

    #[test]
    fn csv_quotes_and_parses_awkward_fields() {
        let field = "bad, \"very\"\nbad";
        let text = format!("a,b\n1,{}\n", csv_field(field));
        let rows = parse_csv(&text).unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[1].1, vec!["1".to_string(), field.to_string()]);
        assert!(parse_csv("a,\"b\n").is_err());
    }
}
