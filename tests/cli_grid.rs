//! The `shellgrid grid` subcommand end to end: outputs written, report and table printed, bad
//! arguments refused with exit code 2 and a clear message.

use std::process::Command;

fn shellgrid(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_shellgrid")).args(args).output().expect("the binary runs")
}

#[test]
fn writes_grid_pictures_and_report() {
    let dir = std::env::temp_dir().join(format!("shellgrid-cli-grid-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = |name: &str| dir.join(name).display().to_string();
    let out = shellgrid(&[
        "grid",
        "--surface",
        "saddle",
        "--angle",
        "-12",
        "--dx",
        "0.3",
        "-o",
        &p("g.obj"),
        "--members",
        "--svg",
        &p("plan.svg"),
        "--axo-svg",
        &p("axo.svg"),
        "--grid-json",
        &p("g.json"),
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let members = report["metrics"]["members"]["count"].as_u64().unwrap();
    let obj = std::fs::read_to_string(p("g.obj")).unwrap();
    assert_eq!(obj.lines().filter(|l| l.starts_with("l ")).count() as u64, members);
    assert_eq!(report["metrics"]["nodes"]["irregular_interior"].as_array().unwrap().len(), 0);
    let grid: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(p("g.json")).unwrap()).unwrap();
    assert_eq!(grid["members"].as_array().unwrap().len() as u64, members);
    assert!((grid["params"]["angle_deg"].as_f64().unwrap() + 12.0).abs() < 1e-12);
    for svg in ["plan.svg", "axo.svg"] {
        assert!(std::fs::read_to_string(p(svg)).unwrap().contains("</svg>"));
    }
    // round trip: the written grid is itself a valid input mesh
    let again = shellgrid(&["grid", &p("g.obj"), "--units", "m", "--length", "1.4"]);
    assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
    assert!(String::from_utf8_lossy(&again.stdout).contains("member length CoV r"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_arguments_are_refused() {
    for (args, needle) in [
        (vec!["grid", "--surface", "dome", "--units", "ft"], "unknown model unit `ft`"),
        (vec!["grid", "--surface", "dome", "--length", "0"], "must be > 0"),
        (vec!["grid", "--surface", "dome", "--length", "500"], "no lattice triangle"),
        (vec!["grid", "--surface", "dome", "--nx", "2", "--ny", "2"], "use nx >= "),
        (vec!["grid", "--surface", "tent"], "unknown built-in surface"),
        (vec!["grid", "/nonexistent/roof.obj", "--length", "1"], "/nonexistent/roof.obj"),
    ] {
        let out = shellgrid(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
