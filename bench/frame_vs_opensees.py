#!/usr/bin/env python3
"""Peer check of the space-frame analysis: the same FE model in OpenSeesPy and in shellgrid.

For each case, `shellgrid analyze ... --fe-model FE.json --json --repeat N` analyses the grid and
exports the model (nodes in metres, members, local z / vecxz, section and material constants,
supports, nodal loads, results). This script rebuilds exactly that model in OpenSeesPy
(elasticBeamColumn with geomTransf Linear and the same vecxz, UmfPack, LoadControl 1 step),
computes U = 1/2 F.u and compares it with shellgrid's U (bar: 1e-6 relative), and prints the time
ratio of OpenSeesPy (model build + solve + energy) to shellgrid's library call (mesh -> frame model,
assembly, factorisation, solve, energies, member forces; the `seconds_static` field, fastest of N).

Cases: the built-in case-study roof (mm, its six support points) and generated parabolic dome grids
on a 30 m x 30 m plan (m, auto:6 supports): 27 x 27 nodes (about 2,000 members, the size of the
issue's OpenSees reference figure of 40-45 ms for about 1,800 members) and 45 x 45 (about 2,000
nodes).

Setup:  pip install openseespy numpy
        openseespy's Linux wheel needs libblas.so.3: apt-get install -y libblas3 (the script tries it)
Run:    cargo build --release && python3 bench/frame_vs_opensees.py [--shellgrid target/release/shellgrid]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time


def import_opensees():
    try:
        import openseespy.opensees as ops  # noqa: F401
        return ops
    except ImportError as e:
        if "libblas" in str(e) and os.geteuid() == 0:
            print("openseespy needs libblas.so.3; installing libblas3 ...", file=sys.stderr)
            subprocess.run(["apt-get", "install", "-y", "libblas3"], check=False, capture_output=True)
            import openseespy.opensees as ops
            return ops
        sys.exit(f"cannot import openseespy ({e}); run: pip install openseespy numpy; apt-get install -y libblas3")


def write_dome_grid(path, n=45, size=30.0, rise=3.0):
    """A structured triangular grid (n x n nodes) on a square plan, z = rise * (1 - r^2 / R^2)."""
    h = size / (n - 1)
    with open(path, "w") as f:
        for j in range(n):
            for i in range(n):
                x, y = i * h - size / 2, j * h - size / 2
                z = rise * (1.0 - (x * x + y * y) / (2 * (size / 2) ** 2))
                f.write(f"v {x:.9f} {y:.9f} {z:.9f}\n")
        for j in range(n - 1):
            for i in range(n - 1):
                a, b, c, d = j * n + i + 1, j * n + i + 2, (j + 1) * n + i + 2, (j + 1) * n + i + 1
                if (i + j) % 2 == 0:
                    f.write(f"f {a} {b} {c}\nf {a} {c} {d}\n")
                else:
                    f.write(f"f {a} {b} {d}\nf {b} {c} {d}\n")


def run_shellgrid(exe, grid_args, fe_path, repeat):
    cmd = [exe, "analyze", *grid_args, "--fe-model", fe_path, "--json", "--repeat", str(repeat)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def opensees_energy(ops, fe):
    """Builds the exported model in OpenSees, solves it, returns (U, max displacement, seconds)."""
    t0 = time.perf_counter()
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    for n in fe["nodes"]:
        x, y, z = n["xyz_m"]
        ops.node(n["id"] + 1, x, y, z)
    for s in fe["supports"]:
        ops.fix(s["node"] + 1, *[1 if f else 0 for f in s["fixed"]])
    sections, materials = fe["sections"], fe["materials"]
    for m in fe["members"]:
        if m["truss"]:
            raise SystemExit("pin-ended members are not part of this peer check")
        tag = m["id"] + 1
        ops.geomTransf("Linear", tag, *m["vecxz"])
        s, mat = sections[m["section"]], materials[m["material"]]
        i, j = m["nodes"]
        # elasticBeamColumn 3D: A E G J Iy Iz transfTag (Iy about local y = our strong axis)
        ops.element("elasticBeamColumn", tag, i + 1, j + 1, s["A"], mat["E"], mat["G"], s["J"], s["Iy"], s["Iz"], tag)
    case = fe["load_cases"][0]
    ops.timeSeries("Linear", 1)
    ops.pattern("Plain", 1, 1)
    for load in case["loads"]:
        ops.load(load["node"] + 1, *load["load"])
    ops.system("UmfPack")
    ops.numberer("RCM")
    ops.constraints("Plain")
    ops.integrator("LoadControl", 1.0)
    ops.algorithm("Linear")
    ops.analysis("Static")
    if ops.analyze(1) != 0:
        raise SystemExit("OpenSees analysis failed")
    energy, umax = 0.0, 0.0
    for load in case["loads"]:
        d = ops.nodeDisp(load["node"] + 1)
        energy += 0.5 * sum(f * u for f, u in zip(load["load"], d))
    for n in fe["nodes"]:
        d = ops.nodeDisp(n["id"] + 1)
        umax = max(umax, (d[0] ** 2 + d[1] ** 2 + d[2] ** 2) ** 0.5)
    seconds = time.perf_counter() - t0
    return energy, umax, seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shellgrid", default=os.path.join("target", "release", "shellgrid"))
    ap.add_argument("--repeat", type=int, default=20, help="shellgrid runs (fastest reported)")
    ap.add_argument("--opensees-repeat", type=int, default=3, help="OpenSees runs (fastest reported)")
    args = ap.parse_args()
    ops = import_opensees()
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        dome, small = os.path.join(tmp, "dome2025.obj"), os.path.join(tmp, "dome729.obj")
        write_dome_grid(dome)
        write_dome_grid(small, n=27)
        cases = [
            ("case-study", ["--builtin", "case-study"]),
            ("dome 27x27 (729 nodes)", [small, "--units", "m", "--supports", "auto:6"]),
            ("dome 45x45 (2025 nodes)", [dome, "--units", "m", "--supports", "auto:6"]),
        ]
        print(f"{'case':26} {'nodes':>6} {'members':>7} {'U shellgrid (J)':>18} {'U OpenSees (J)':>18} "
              f"{'rel diff':>9} {'shellgrid ms':>12} {'OpenSees ms':>11} {'ratio':>6}")
        for name, grid_args in cases:
            fe_path = os.path.join(tmp, "fe.json")
            report = run_shellgrid(args.shellgrid, grid_args, fe_path, args.repeat)
            with open(fe_path) as f:
                fe = json.load(f)
            runs = [opensees_energy(ops, fe) for _ in range(args.opensees_repeat)]
            u_os, umax_os = runs[0][0], runs[0][1]
            t_os = min(r[2] for r in runs)
            u_sg, t_sg = report["strain_energy_J"], report["seconds_static"]
            rel = abs(u_sg - u_os) / abs(u_os)
            ok &= rel < 1e-6
            print(f"{name:26} {report['nodes']:>6} {report['members']:>7} {u_sg:>18.10e} {u_os:>18.10e} "
                  f"{rel:>9.1e} {t_sg * 1e3:>12.3f} {t_os * 1e3:>11.3f} {t_os / t_sg:>6.1f}")
            print(f"{'':26} max displacement: shellgrid {report['max_displacement_m']:.9e} m, "
                  f"OpenSees {umax_os:.9e} m")
    ops.wipe()
    print("PASS: U agrees to 1e-6" if ok else "FAIL: U differs by more than 1e-6")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
