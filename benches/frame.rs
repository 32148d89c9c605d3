//! Space-frame analysis speed: model build, symbolic + numeric factorisation, numeric refactorisation,
//! one static solve, the whole `analyze` call, and 6-mode buckling, on the case study (1,061 nodes)
//! and the dome roof (1,118 nodes).
//!
//! Run: `cargo bench --bench frame`.

use criterion::{criterion_group, criterion_main, Criterion};
use shellgrid::frame::{analyze, build_frame_model, BucklingOptions, PreparedFrame, StructureOptions, SupportSpec};
use shellgrid::{surfaces, TriMesh};
use std::hint::black_box;

/// The built-in roof `name` as a grid, with its support points.
fn builtin_case(name: &str) -> (TriMesh, StructureOptions) {
    let s = surfaces::builtin_cached(name).unwrap();
    let opts = StructureOptions {
        model_unit_m: s.model_unit_m,
        supports: SupportSpec::Points(s.supports.clone()),
        ..Default::default()
    };
    (s.mesh.clone(), opts)
}

fn bench_frame(c: &mut Criterion) {
    for name in ["case-study", "dome"] {
        let (mesh, opts) = builtin_case(name);
        let (model, _) = build_frame_model(&mesh, &opts).unwrap();
        let tag = format!("{name}-{}n", mesh.n_vertices());
        let mut g = c.benchmark_group(format!("frame/{tag}"));
        g.sample_size(20);
        g.bench_function("build_model", |b| b.iter(|| build_frame_model(black_box(&mesh), &opts).unwrap()));
        g.bench_function("prepare(symbolic+numeric)", |b| b.iter(|| PreparedFrame::new(black_box(&model)).unwrap()));
        let mut prepared = PreparedFrame::new(&model).unwrap();
        g.bench_function("refactor(numeric only)", |b| b.iter(|| prepared.refactor(black_box(&model)).unwrap()));
        g.bench_function("solve", |b| b.iter(|| prepared.solve(0, black_box(&model.load_cases[0])).unwrap()));
        g.bench_function("analyze(static)", |b| b.iter(|| analyze(black_box(&mesh), &opts).unwrap()));
        let case = prepared.solve(0, &model.load_cases[0]).unwrap();
        let six = BucklingOptions { modes: 6, ..Default::default() };
        g.bench_function("buckling(6 modes)", |b| {
            b.iter(|| prepared.buckling(&model, black_box(&case), &six).unwrap())
        });
        g.finish();
    }
}

criterion_group!(benches, bench_frame);
criterion_main!(benches);
