//! The gene interface (Octopus-style): genes with ranges in, objectives and constraints out.
//!
//! A [`GridProblem`] is configured by JSON ([`ProblemConfig`]): the surface (built-in or file) and
//! units, the genes (grid genes `length`, `angle`, `dx`, `dy` — the offsets optionally relative to
//! the length, as the paper's `[-l, l]` range needs —, smoothing genes, and `shape` genes that
//! displace the roof), objectives, constraints and the structural model. It implements
//! [`crate::optimize::Problem`].

pub mod config;
mod problem;
pub mod shape;

pub use config::{
    ConstraintConfig, GeneConfig, GeneTarget, ObjectiveKind, ProblemConfig, StructureConfig, SurfaceSource,
};
pub use problem::{Design, FrameSummary, GridProblem, Scores};
