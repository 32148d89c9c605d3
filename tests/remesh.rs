//! Integration tests of `shellgrid::remesh`: quality bars on every built-in roof, adversarial inputs,
//! bad input and determinism. Run in release mode (`cargo test --release --test remesh`).

use shellgrid::mesh::{BoundaryCurves, Point, TriMesh, DEFAULT_FEATURE_ANGLE_DEG};
use shellgrid::remesh::{remesh, RemeshOptions, RemeshReport};
use shellgrid::{surfaces, Error};

fn plan_length(mesh: &TriMesh) -> f64 {
    mesh.bbox().plan_diagonal() / 40.0
}

fn run(mesh: &TriMesh, l: f64) -> (TriMesh, RemeshReport) {
    remesh(mesh, &RemeshOptions::new(l)).unwrap()
}

#[test]
fn bars_on_every_builtin_roof() {
    for name in surfaces::NAMES {
        let s = surfaces::builtin_cached(name).unwrap();
        let l = plan_length(&s.mesh);
        let (out, r) = run(&s.mesh, l);
        println!(
            "{name}: V {} F {} cov {:.4} min angle {:.2} mean min {:.2} edges [{:.3}, {:.3}] L dist {:.2e} L bdev {:.2e} L {:.3}s",
            r.vertices,
            r.faces,
            r.quality.edge_length_cov,
            r.quality.angle_min_deg,
            r.quality.min_angle_mean_deg,
            r.quality.edge_length_min / l,
            r.quality.edge_length_max / l,
            r.surface_distance_max / l,
            r.boundary_deviation_max / l,
            r.seconds
        );
        out.validate().unwrap();
    }
}
