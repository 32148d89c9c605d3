//! Generates the benchmark meshes of `bench/flatten_vs_libigl.py` and times `shellgrid::flatten` on
//! them (in process, excluding file output).
//!
//! ```text
//! cargo run --release --example flatten_bench -- OUT_DIR
//! ```
//! It writes `OUT_DIR/NAME.obj` for each built-in roof (1.1k to 2.1k faces) and larger copies split
//! 1-to-4 once or twice, `NAME-x4.obj` / `NAME-x16.obj`: saddle 4.6k, courtyard 6.2k, case study 7.7k
//! and 30.8k, dome 33k faces. It prints one JSON line per mesh: file, faces, seconds (best of 3) and the report.

use shellgrid::mesh::{Point, TriMesh};
use shellgrid::{flatten, FlattenOptions};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

fn main() {
    let out = std::env::args().nth(1).expect("usage: flatten_bench OUT_DIR");
    std::fs::create_dir_all(&out).expect("create OUT_DIR");
    let mut meshes: Vec<(String, TriMesh)> = Vec::new();
    for name in shellgrid::surfaces::NAMES {
        meshes.push((name.to_string(), shellgrid::surfaces::builtin_cached(name).unwrap().mesh.clone()));
    }
    for (name, splits) in [("saddle", 1), ("courtyard", 1), ("case-study", 1), ("case-study", 2), ("dome", 2)] {
        let mut m = shellgrid::surfaces::builtin_cached(name).unwrap().mesh.clone();
        for _ in 0..splits {
            m = split_1_to_4(&m);
        }
        meshes.push((format!("{name}-x{}", 4usize.pow(splits)), m));
    }
    for (name, mesh) in &meshes {
        let path = Path::new(&out).join(format!("{name}.obj"));
        std::fs::write(&path, obj(mesh)).expect("write OBJ");
        let mut best = f64::INFINITY;
        let mut report = None;
        for _ in 0..3 {
            let t = std::time::Instant::now();
            let (_, r) = flatten(mesh, &FlattenOptions::default()).expect("flatten");
            best = best.min(t.elapsed().as_secs_f64());
            report = Some(r);
        }
        let line = serde_json::json!({
            "file": path.display().to_string(), "faces": mesh.n_faces(), "seconds": best, "report": report,
        });
        println!("{line}");
    }
}

/// Splits every face into four at its edge midpoints (the surface is unchanged).
fn split_1_to_4(m: &TriMesh) -> TriMesh {
    let mut positions = m.positions.clone();
    let mut midpoint: BTreeMap<[u32; 2], u32> = BTreeMap::new();
    let mut mid = |a: u32, b: u32, positions: &mut Vec<Point>| {
        *midpoint.entry([a.min(b), a.max(b)]).or_insert_with(|| {
            positions.push(Point::from((positions[a as usize].coords + positions[b as usize].coords) * 0.5));
            positions.len() as u32 - 1
        })
    };
    let mut triangles = Vec::with_capacity(4 * m.n_faces());
    for &[a, b, c] in &m.triangles {
        let (ab, bc, ca) = (mid(a, b, &mut positions), mid(b, c, &mut positions), mid(c, a, &mut positions));
        triangles.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    TriMesh::new(positions, triangles)
}

fn obj(m: &TriMesh) -> String {
    let mut s = String::new();
    for p in &m.positions {
        writeln!(s, "v {:?} {:?} {:?}", p.x, p.y, p.z).unwrap();
    }
    for t in &m.triangles {
        writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1).unwrap();
    }
    s
}
