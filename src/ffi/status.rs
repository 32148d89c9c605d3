//! Status codes returned by every `sg_*` function. `SG_OK` is 0; every error has its own code, grouped
//! by stage in ranges of 20 (general 1-19, mesh 20-49, remesh 50-69, flatten 70-89, grid 90-109,
//! frame 110-129, genome/optimize 130-149). A code, once published, is never reused or renumbered.

/// Success.
pub const SG_OK: i32 = 0;
/// A required pointer argument was NULL.
pub const SG_ERR_NULL_POINTER: i32 = 1;
/// An argument is out of range (see `sg_last_error_message`).
pub const SG_ERR_INVALID_ARGUMENT: i32 = 2;
/// A coordinate or parameter is NaN or infinite.
pub const SG_ERR_NON_FINITE: i32 = 3;
/// A caller buffer is too small; query the count first.
pub const SG_ERR_BUFFER_TOO_SMALL: i32 = 4;
/// A Rust panic was caught at the boundary (a bug: please report it with the message).
pub const SG_ERR_PANIC: i32 = 5;
/// A struct's `struct_size` field is smaller than this library's oldest supported layout.
pub const SG_ERR_STRUCT_SIZE: i32 = 6;
/// A file could not be read or written.
pub const SG_ERR_IO: i32 = 7;
/// A text input (OBJ, OFF, JSON) is malformed.
pub const SG_ERR_PARSE: i32 = 8;
/// The output would exceed a size limit.
pub const SG_ERR_TOO_LARGE: i32 = 9;
/// An unknown name (surface, unit, section, material).
pub const SG_ERR_UNKNOWN_NAME: i32 = 10;
/// A string argument is not valid UTF-8.
pub const SG_ERR_UTF8: i32 = 11;
/// A progress callback asked to stop.
pub const SG_ERR_CANCELLED: i32 = 12;

/// The mesh has no vertices or no faces.
pub const SG_ERR_EMPTY_MESH: i32 = 20;
/// A triangle index is out of range.
pub const SG_ERR_INDEX_OUT_OF_RANGE: i32 = 21;
/// A face has zero area or a repeated vertex.
pub const SG_ERR_DEGENERATE_FACE: i32 = 22;
/// Two faces share the same three vertices.
pub const SG_ERR_DUPLICATE_FACE: i32 = 23;
/// An edge is shared by more than two faces.
pub const SG_ERR_NON_MANIFOLD_EDGE: i32 = 24;
/// A vertex is a bow-tie.
pub const SG_ERR_NON_MANIFOLD_VERTEX: i32 = 25;
/// Neighbouring faces are oriented inconsistently.
pub const SG_ERR_INCONSISTENT_ORIENTATION: i32 = 26;
/// The mesh is closed; a roof needs a boundary.
pub const SG_ERR_CLOSED_SURFACE: i32 = 27;
/// The mesh has several connected components.
pub const SG_ERR_MULTIPLE_COMPONENTS: i32 = 28;
/// A vertex is used by no face.
pub const SG_ERR_UNREFERENCED_VERTEX: i32 = 29;

// ---- remesh (50-69) ----
// ---- flatten (70-89) ----
/// Plan-mode flattening of a surface that is not a height field.
pub const SG_ERR_NOT_HEIGHT_FIELD: i32 = 70;
/// The flattening's edge-length rms error exceeds `max_rms_length_error`.
pub const SG_ERR_TOO_DISTORTED: i32 = 71;
/// A supplied uv map folds (flipped faces or overlapping boundary).
pub const SG_ERR_FLATTEN_FOLDED: i32 = 72;
/// The mesh normals point down; orient it first.
pub const SG_ERR_NORMALS_DOWN: i32 = 73;
/// A flattening linear system could not be solved (degenerate faces).
pub const SG_ERR_FLATTEN_FAILED: i32 = 74;
// ---- grid (90-109) ----
/// The grid length is zero or negative.
pub const SG_ERR_GRID_LENGTH: i32 = 90;
/// Given lattice counts nx, ny do not cover the surface (the message names counts that would).
pub const SG_ERR_LATTICE_TOO_SMALL: i32 = 91;
/// No lattice triangle lies on the surface (grid length too large).
pub const SG_ERR_NO_FACE_SURVIVES: i32 = 92;
/// The lattice anchor is not on the flat surface.
pub const SG_ERR_ANCHOR_OFF_SURFACE: i32 = 93;
/// The clipped lattice cannot follow the outline (a part narrower than about one member).
pub const SG_ERR_GRID_TOPOLOGY: i32 = 94;
/// A grid node could not be mapped back onto the surface.
pub const SG_ERR_MAP_BACK_FAILED: i32 = 95;
// ---- frame (110-129) ----
/// A member section has bad dimensions or constants.
pub const SG_ERR_FRAME_SECTION: i32 = 110;
/// A material constant is out of range (E, G, nu, rho, fy).
pub const SG_ERR_FRAME_MATERIAL: i32 = 111;
/// A support point is farther than the tolerance from the grid boundary.
pub const SG_ERR_SUPPORT_OFF_GRID: i32 = 112;
/// Two support points snap to the same node.
pub const SG_ERR_SUPPORT_CONFLICT: i32 = 113;
/// The supports leave a rigid-body motion free.
pub const SG_ERR_TOO_FEW_SUPPORTS: i32 = 114;
/// All hinged supports lie on one line.
pub const SG_ERR_COLLINEAR_SUPPORTS: i32 = 115;
/// The frame stiffness matrix is singular (a mechanism).
pub const SG_ERR_SINGULAR_FRAME: i32 = 116;
/// A load is NaN, infinite or on a missing node.
pub const SG_ERR_FRAME_LOAD: i32 = 117;
/// A member has zero length or a web vector along its axis.
pub const SG_ERR_DEGENERATE_MEMBER: i32 = 118;
/// An explicit frame model is inconsistent.
pub const SG_ERR_FRAME_MODEL: i32 = 119;
/// The buckling eigen-solver found no converged mode.
pub const SG_ERR_BUCKLING_NOT_CONVERGED: i32 = 120;
// ---- genome / optimize (130-149) ----
/// A gene's bounds, step or kind are inconsistent (min > max, step <= 0, ...).
pub const SG_ERR_INVALID_GENE: i32 = 130;
/// A saved history does not match the problem or the run options it is resumed with.
pub const SG_ERR_RESUME_MISMATCH: i32 = 131;
// genome: problem configuration and gene vectors (140-149)
/// A problem configuration is inconsistent (see the message for the field).
pub const SG_ERR_INVALID_PROBLEM: i32 = 140;
/// A gene vector has the wrong number of values.
pub const SG_ERR_GENE_COUNT: i32 = 141;
/// A gene value is outside its range.
pub const SG_ERR_GENE_OUT_OF_RANGE: i32 = 142;

/// The symbolic name of a status code, NUL-terminated (for `sg_status_name`).
pub fn name(code: i32) -> &'static str {
    match code {
        SG_OK => "SG_OK\0",
        SG_ERR_NULL_POINTER => "SG_ERR_NULL_POINTER\0",
        SG_ERR_INVALID_ARGUMENT => "SG_ERR_INVALID_ARGUMENT\0",
        SG_ERR_NON_FINITE => "SG_ERR_NON_FINITE\0",
        SG_ERR_BUFFER_TOO_SMALL => "SG_ERR_BUFFER_TOO_SMALL\0",
        SG_ERR_PANIC => "SG_ERR_PANIC\0",
        SG_ERR_STRUCT_SIZE => "SG_ERR_STRUCT_SIZE\0",
        SG_ERR_IO => "SG_ERR_IO\0",
        SG_ERR_PARSE => "SG_ERR_PARSE\0",
        SG_ERR_TOO_LARGE => "SG_ERR_TOO_LARGE\0",
        SG_ERR_UNKNOWN_NAME => "SG_ERR_UNKNOWN_NAME\0",
        SG_ERR_UTF8 => "SG_ERR_UTF8\0",
        SG_ERR_CANCELLED => "SG_ERR_CANCELLED\0",
        SG_ERR_EMPTY_MESH => "SG_ERR_EMPTY_MESH\0",
        SG_ERR_INDEX_OUT_OF_RANGE => "SG_ERR_INDEX_OUT_OF_RANGE\0",
        SG_ERR_DEGENERATE_FACE => "SG_ERR_DEGENERATE_FACE\0",
        SG_ERR_DUPLICATE_FACE => "SG_ERR_DUPLICATE_FACE\0",
        SG_ERR_NON_MANIFOLD_EDGE => "SG_ERR_NON_MANIFOLD_EDGE\0",
        SG_ERR_NON_MANIFOLD_VERTEX => "SG_ERR_NON_MANIFOLD_VERTEX\0",
        SG_ERR_INCONSISTENT_ORIENTATION => "SG_ERR_INCONSISTENT_ORIENTATION\0",
        SG_ERR_CLOSED_SURFACE => "SG_ERR_CLOSED_SURFACE\0",
        SG_ERR_MULTIPLE_COMPONENTS => "SG_ERR_MULTIPLE_COMPONENTS\0",
        SG_ERR_UNREFERENCED_VERTEX => "SG_ERR_UNREFERENCED_VERTEX\0",
        // frame
        SG_ERR_FRAME_SECTION => "SG_ERR_FRAME_SECTION\0",
        SG_ERR_FRAME_MATERIAL => "SG_ERR_FRAME_MATERIAL\0",
        SG_ERR_SUPPORT_OFF_GRID => "SG_ERR_SUPPORT_OFF_GRID\0",
        SG_ERR_SUPPORT_CONFLICT => "SG_ERR_SUPPORT_CONFLICT\0",
        SG_ERR_TOO_FEW_SUPPORTS => "SG_ERR_TOO_FEW_SUPPORTS\0",
        SG_ERR_COLLINEAR_SUPPORTS => "SG_ERR_COLLINEAR_SUPPORTS\0",
        SG_ERR_SINGULAR_FRAME => "SG_ERR_SINGULAR_FRAME\0",
        SG_ERR_FRAME_LOAD => "SG_ERR_FRAME_LOAD\0",
        SG_ERR_DEGENERATE_MEMBER => "SG_ERR_DEGENERATE_MEMBER\0",
        SG_ERR_FRAME_MODEL => "SG_ERR_FRAME_MODEL\0",
        SG_ERR_BUCKLING_NOT_CONVERGED => "SG_ERR_BUCKLING_NOT_CONVERGED\0",
        // optimize
        SG_ERR_INVALID_GENE => "SG_ERR_INVALID_GENE\0",
        SG_ERR_RESUME_MISMATCH => "SG_ERR_RESUME_MISMATCH\0",
        // grid
        SG_ERR_GRID_LENGTH => "SG_ERR_GRID_LENGTH\0",
        SG_ERR_LATTICE_TOO_SMALL => "SG_ERR_LATTICE_TOO_SMALL\0",
        SG_ERR_NO_FACE_SURVIVES => "SG_ERR_NO_FACE_SURVIVES\0",
        SG_ERR_ANCHOR_OFF_SURFACE => "SG_ERR_ANCHOR_OFF_SURFACE\0",
        SG_ERR_GRID_TOPOLOGY => "SG_ERR_GRID_TOPOLOGY\0",
        SG_ERR_MAP_BACK_FAILED => "SG_ERR_MAP_BACK_FAILED\0",
        // genome
        SG_ERR_INVALID_PROBLEM => "SG_ERR_INVALID_PROBLEM\0",
        SG_ERR_GENE_COUNT => "SG_ERR_GENE_COUNT\0",
        SG_ERR_GENE_OUT_OF_RANGE => "SG_ERR_GENE_OUT_OF_RANGE\0",
        // flatten
        SG_ERR_NOT_HEIGHT_FIELD => "SG_ERR_NOT_HEIGHT_FIELD\0",
        SG_ERR_TOO_DISTORTED => "SG_ERR_TOO_DISTORTED\0",
        SG_ERR_FLATTEN_FOLDED => "SG_ERR_FLATTEN_FOLDED\0",
        SG_ERR_NORMALS_DOWN => "SG_ERR_NORMALS_DOWN\0",
        SG_ERR_FLATTEN_FAILED => "SG_ERR_FLATTEN_FAILED\0",
        // [status names]
        _ => "SG_UNKNOWN_STATUS\0",
    }
}
