//! The one error type of the crate.
//!
//! Every public function returns [`Result<T>`]. Each variant says *where* (vertex, face, line, field)
//! and *what to do*; [`Error::code`] maps it to the stable C status code of `src/ffi/status.rs`.
//! Variants are grouped by the pipeline stage that raises them; codes are never reused.

use thiserror::Error;

/// Result alias used throughout shellgrid.
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong in shellgrid.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    // ---- general -------------------------------------------------------------------------------
    /// An argument is outside its valid range.
    #[error("invalid argument `{name}`: {reason}")]
    InvalidArgument {
        /// The argument's name as the caller knows it.
        name: String,
        /// What is wrong and what would be valid.
        reason: String,
    },
    /// A floating-point input is NaN or infinite.
    #[error("non-finite value in `{name}` at index {index}: every coordinate and parameter must be finite")]
    NonFinite {
        /// The input that holds the value.
        name: String,
        /// Its index (vertex, component or gene).
        index: usize,
    },
    /// Reading or writing a file failed.
    #[error("I/O error on `{path}`: {reason}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's message.
        reason: String,
    },
    /// A text file (OBJ, OFF, JSON) is malformed.
    #[error("{format} parse error at line {line}: {reason}")]
    Parse {
        /// "OBJ", "OFF", "JSON", ...
        format: String,
        /// 1-based line number.
        line: usize,
        /// What was expected.
        reason: String,
    },
    /// An output would exceed a configured size limit.
    #[error("output too large: {what} would be about {estimated}, above the limit {limit}; {hint}")]
    TooLarge {
        /// What grows (faces, nodes).
        what: String,
        /// Estimated size.
        estimated: usize,
        /// The configured limit.
        limit: usize,
        /// How to fix it.
        hint: String,
    },
    /// A name (built-in surface, unit, section, material) is unknown.
    #[error("unknown {kind} `{name}`; known: {known}")]
    UnknownName {
        /// What kind of name.
        kind: String,
        /// The name given.
        name: String,
        /// The valid names, comma separated.
        known: String,
    },

    // ---- mesh validation -----------------------------------------------------------------------
    /// The mesh has no vertices or no faces.
    #[error("empty mesh: it has {vertices} vertices and {faces} faces; a roof needs at least one triangle")]
    EmptyMesh {
        /// Vertex count.
        vertices: usize,
        /// Face count.
        faces: usize,
    },
    /// A triangle references a vertex that does not exist.
    #[error(
        "face {face} references vertex {vertex}, but the mesh has only {n_vertices} vertices (indices are 0-based)"
    )]
    IndexOutOfRange {
        /// The face.
        face: usize,
        /// The bad index.
        vertex: u64,
        /// Number of vertices.
        n_vertices: usize,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate; fix or remove it")]
    NonFiniteVertex {
        /// The vertex.
        vertex: usize,
    },
    /// A face has (numerically) zero area or repeats a vertex.
    #[error("face {face} is degenerate (zero area or a repeated vertex); remove it or merge its vertices")]
    DegenerateFace {
        /// The face.
        face: usize,
    },
    /// Two faces use the same three vertices.
    #[error("faces {first} and {second} use the same three vertices; delete the duplicate")]
    DuplicateFace {
        /// The first occurrence.
        first: usize,
        /// The duplicate.
        second: usize,
    },
    /// An edge is shared by more than two faces.
    #[error("edge ({a}, {b}) is shared by {faces} faces (at most 2 allowed): the mesh is non-manifold there; split the surface or remove the extra faces")]
    NonManifoldEdge {
        /// First vertex of the edge.
        a: u32,
        /// Second vertex of the edge.
        b: u32,
        /// How many faces share it.
        faces: usize,
    },
    /// The faces around a vertex form more than one fan (a bow-tie).
    #[error("vertex {vertex} is non-manifold (a bow-tie: its faces form {fans} separate fans); duplicate the vertex per fan or remove faces")]
    NonManifoldVertex {
        /// The vertex.
        vertex: u32,
        /// Number of separate fans.
        fans: usize,
    },
    /// Neighbouring faces have opposite orientation.
    #[error("faces {face_a} and {face_b} have opposite orientation across edge ({a}, {b}); call `TriMesh::orient()` (CLI: `--orient`) to fix it")]
    InconsistentOrientation {
        /// One face.
        face_a: usize,
        /// The neighbour.
        face_b: usize,
        /// Shared edge, first vertex.
        a: u32,
        /// Shared edge, second vertex.
        b: u32,
    },
    /// The mesh is closed (or has no boundary at all).
    #[error("the mesh is closed (no boundary edge): a roof needs an outline; cut it open along its eaves")]
    ClosedSurface,
    /// The mesh has several connected components.
    #[error("the mesh has {components} connected components (face {face} is not connected to face 0); pass one roof surface at a time")]
    MultipleComponents {
        /// Number of components.
        components: usize,
        /// A face of the second component.
        face: usize,
    },
    /// A vertex is used by no face.
    #[error("vertex {vertex} is used by no face; call `TriMesh::compact()` to drop unused vertices")]
    UnreferencedVertex {
        /// The vertex.
        vertex: usize,
    },
    // ---- remesh --------------------------------------------------------------------------------
    // ---- flatten -------------------------------------------------------------------------------
    /// Plan-mode flattening of a surface that is not a height field.
    #[error("the surface is not a height field{}: plan mode projects vertically and would fold; use the isometric mode (CLI: `--mode isometric`)", match .face { Some(f) => format!(" (face {f} faces down or sideways in plan)"), None => " (its plan outline overlaps itself)".to_string() })]
    NotHeightField {
        /// A face whose plan projection is flipped or degenerate, if any (else the outline overlaps).
        face: Option<usize>,
    },
    /// The flattening stretches the surface more than the configured limit.
    #[error("the surface is too curved to flatten: edge-length rms error {:.2} % exceeds the limit {:.2} %; split the surface into flatter patches or raise `max_rms_length_error`", 100.0 * .rms_length_error, 100.0 * .limit)]
    TooDistorted {
        /// Measured edge-length rms error (dimensionless).
        rms_length_error: f64,
        /// The configured limit `max_rms_length_error`.
        limit: f64,
    },
    /// A uv map folds: flipped faces or an overlapping boundary.
    #[error("the uv map folds: {flipped} flipped faces{}, {overlaps} boundary overlaps; flatten the mesh with `flatten` instead of supplying uv coordinates", match .first_face { Some(f) => format!(" (first: face {f})"), None => String::new() })]
    FlattenFolded {
        /// Number of flipped (or zero-area) faces.
        flipped: usize,
        /// Number of intersecting boundary segment pairs.
        overlaps: usize,
        /// The first flipped face, if any.
        first_face: Option<u32>,
    },
    /// The mesh's normals point down, so the flattening would be a mirror image of the plan.
    #[error("the mesh normals point down (projected area {projected_area}): flattening would mirror the plan; call `TriMesh::orient()` (CLI: `--orient`) first")]
    FlattenNormalsDown {
        /// Signed plan area of the mesh (sum of face areas projected on XY), model units squared.
        projected_area: f64,
    },
    /// A flattening linear system could not be solved (numerically degenerate faces).
    #[error("flattening failed: {reason}")]
    FlattenFailed {
        /// What failed and what to do.
        reason: String,
    },
    // ---- lattice / grid / smooth ---------------------------------------------------------------
    // ---- frame ---------------------------------------------------------------------------------
    // ---- genome / optimize ---------------------------------------------------------------------
}

impl Error {
    /// Builds an [`Error::InvalidArgument`].
    pub fn invalid(name: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidArgument { name: name.into(), reason: reason.into() }
    }

    /// The stable C status code of this error (see `include/shellgrid.h`, `SG_ERR_*`).
    pub fn code(&self) -> i32 {
        use crate::ffi::status::*;
        match self {
            Error::InvalidArgument { .. } => SG_ERR_INVALID_ARGUMENT,
            Error::NonFinite { .. } => SG_ERR_NON_FINITE,
            Error::Io { .. } => SG_ERR_IO,
            Error::Parse { .. } => SG_ERR_PARSE,
            Error::TooLarge { .. } => SG_ERR_TOO_LARGE,
            Error::UnknownName { .. } => SG_ERR_UNKNOWN_NAME,
            Error::EmptyMesh { .. } => SG_ERR_EMPTY_MESH,
            Error::IndexOutOfRange { .. } => SG_ERR_INDEX_OUT_OF_RANGE,
            Error::NonFiniteVertex { .. } => SG_ERR_NON_FINITE,
            Error::DegenerateFace { .. } => SG_ERR_DEGENERATE_FACE,
            Error::DuplicateFace { .. } => SG_ERR_DUPLICATE_FACE,
            Error::NonManifoldEdge { .. } => SG_ERR_NON_MANIFOLD_EDGE,
            Error::NonManifoldVertex { .. } => SG_ERR_NON_MANIFOLD_VERTEX,
            Error::InconsistentOrientation { .. } => SG_ERR_INCONSISTENT_ORIENTATION,
            Error::ClosedSurface => SG_ERR_CLOSED_SURFACE,
            Error::MultipleComponents { .. } => SG_ERR_MULTIPLE_COMPONENTS,
            Error::UnreferencedVertex { .. } => SG_ERR_UNREFERENCED_VERTEX,
            // flatten
            Error::NotHeightField { .. } => SG_ERR_NOT_HEIGHT_FIELD,
            Error::TooDistorted { .. } => SG_ERR_TOO_DISTORTED,
            Error::FlattenFolded { .. } => SG_ERR_FLATTEN_FOLDED,
            Error::FlattenNormalsDown { .. } => SG_ERR_NORMALS_DOWN,
            Error::FlattenFailed { .. } => SG_ERR_FLATTEN_FAILED,
        }
    }
}

/// Checks that `value` is finite, naming it in the error.
pub fn ensure_finite(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite { name: name.to_string(), index: 0 })
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn ensure_positive(name: &str, value: f64) -> Result<f64> {
    ensure_finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(name, format!("must be > 0, got {value}")))
    }
}
