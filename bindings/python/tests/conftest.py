"""Shared fixtures: the repository root, a C compiler, and the layout numbers of include/shellgrid.h."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

PYTHON_DIR = Path(__file__).resolve().parents[1]
REPO = PYTHON_DIR.parents[1]
sys.path.insert(0, str(PYTHON_DIR))


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def cc() -> str:
    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not compiler:
        pytest.fail("no C compiler (cc) found: the layout and loader tests need one")
    return compiler


@pytest.fixture(scope="session")
def c_layout(cc, tmp_path_factory) -> dict:
    """``{"SgMeshInfo": {"sizeof": 136, "struct_size": 0, ...}, ...}`` as the C compiler lays the header out."""
    exe = tmp_path_factory.mktemp("layout") / "sg_layout"
    src = REPO / "bindings" / "layout" / "sg_layout.c"
    subprocess.run([cc, "-std=c11", "-Wall", "-Wextra", "-Werror", f"-I{REPO / 'include'}", str(src), "-o", str(exe)],
                   check=True)
    layout: dict = {}
    for line in subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.splitlines():
        key, value = line.rsplit(" ", 1)
        if key.endswith(" sizeof"):
            layout.setdefault(key.split()[0], {})["sizeof"] = int(value)
        else:
            struct, field = key.split(".")
            layout.setdefault(struct, {})[field] = int(value)
    return layout


def run_python(code: str, env_extra: dict) -> subprocess.CompletedProcess:
    """Runs ``code`` in a fresh interpreter with the binding importable and ``env_extra`` set."""
    env = dict(os.environ)
    env.update(env_extra)
    env["PYTHONPATH"] = str(PYTHON_DIR) + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
