use shellgrid::frame::*;
use std::time::Instant;
fn main() {
    let s = shellgrid::surfaces::builtin_cached("case-study").unwrap();
    let opts = StructureOptions {
        model_unit_m: s.model_unit_m,
        supports: SupportSpec::Points(s.supports.clone()),
        ..Default::default()
    };
    let (model, _) = build_frame_model(&s.mesh, &opts).unwrap();
    for _ in 0..3 {
        let t = Instant::now();
        let p = PreparedFrame::new(&model).unwrap();
        let t1 = t.elapsed();
        let t = Instant::now();
        let r = p.solve(0, &model.load_cases[0]).unwrap();
        println!("{p:?} prepare {:?} solve {:?} U {}", t1, t.elapsed(), r.strain_energy_j);
    }
}
