//! The gene interface (Octopus-style): genes with ranges in, objectives and constraints out.

pub mod shape;
