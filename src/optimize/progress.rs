//! A one-line terminal progress bar for optimisation runs, drawn on stderr only when stderr is a terminal
//! (so logs and pipes stay clean): generation, a bar, evaluations per second, hypervolume and ETA.

use crate::optimize::report::Progress;
use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Redraws at most this often (the last generation is always drawn).
const REDRAW_EVERY: Duration = Duration::from_millis(100);

/// The progress bar; feed it from the optimiser's progress callback.
#[derive(Debug)]
pub struct ProgressBar {
    enabled: bool,
    drawn: bool,
    last: Option<Instant>,
}

impl ProgressBar {
    /// A bar on stderr, active only if stderr is a terminal.
    pub fn stderr() -> Self {
        ProgressBar { enabled: std::io::stderr().is_terminal(), drawn: false, last: None }
    }

    /// Redraws the bar for `p` (throttled).
    pub fn update(&mut self, p: &Progress) {
        if !self.enabled {
            return;
        }
        let last_generation = p.stats.generation + 1 >= p.max_generations;
        if !last_generation && self.last.is_some_and(|t| t.elapsed() < REDRAW_EVERY) {
            return;
        }
        self.last = Some(Instant::now());
        self.drawn = true;
        let mut err = std::io::stderr().lock();
        // Carriage return and "erase line" keep the bar on one line; a failed write is not worth an error.
        let _ = write!(err, "\r\x1b[2K{}", format_progress(p, 30));
        let _ = err.flush();
    }

    /// Ends the bar's line (call once after the run).
    pub fn finish(&mut self) {
        if self.drawn {
            eprintln!();
            self.drawn = false;
        }
    }
}

/// The text of the bar for `p`, with a bar `width` characters wide, e.g.
/// `gen 37/100 [###########-------------------] 3700 evals  52000 ev/s  HV 0.81234  ETA 0.1 s`.
pub fn format_progress(p: &Progress, width: usize) -> String {
    let done = p.fraction_done();
    let filled = ((done * width as f64).round() as usize).min(width);
    let hv = p.stats.hypervolume.map_or("-".to_string(), |h| format!("{h:.5}"));
    let eta = if done > 0.0 { p.stats.elapsed_s * (1.0 - done) / done } else { f64::NAN };
    format!(
        "gen {}/{} [{}{}] {} evals  {:.0} ev/s  HV {}  ETA {}",
        p.stats.generation + 1,
        p.max_generations,
        "#".repeat(filled),
        "-".repeat(width - filled),
        p.stats.evaluations,
        p.evaluations_per_second(),
        hv,
        format_seconds(eta)
    )
}

/// Seconds as `0.4 s`, `42 s`, `3 min 5 s` or `2 h 10 min`; `?` when unknown.
fn format_seconds(s: f64) -> String {
    if !s.is_finite() {
        return "?".into();
    }
    if s < 10.0 {
        format!("{s:.1} s")
    } else if s < 60.0 {
        format!("{s:.0} s")
    } else if s < 3600.0 {
        format!("{} min {} s", (s / 60.0) as u64, (s % 60.0) as u64)
    } else {
        format!("{} h {} min", (s / 3600.0) as u64, ((s % 3600.0) / 60.0) as u64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::GenerationStats;

    #[test]
    fn bar_text() {
        let p = Progress {
            stats: GenerationStats {
                generation: 49,
                evaluations: 5000,
                hypervolume: Some(0.8),
                hypervolume_std_error: 0.0,
                front_size: 100,
                feasible: 100,
                elapsed_s: 2.0,
            },
            max_generations: 100,
            max_evaluations: None,
        };
        let s = format_progress(&p, 10);
        assert_eq!(s, "gen 50/100 [#####-----] 5000 evals  2500 ev/s  HV 0.80000  ETA 2.0 s");
        assert_eq!(format_seconds(185.0), "3 min 5 s");
        assert_eq!(format_seconds(f64::NAN), "?");
    }
}
