"""Fixtures: the repository's examples and the `whirl` command to compare with."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def cli():
    """The `whirl` command built from this checkout in CARGO_TARGET_DIR (default target/):
    `cli(*args)` -> (exit code, stdout, stderr).

    It is built in python/'s workspace, release, as the extension module is: the same
    compiled dependencies (a build of the root workspace would compile them all again,
    its proc-macro crates' features differ), and the command and the package link the
    same whirl-sim code. `WHIRL_CLI` names an already built binary instead."""
    given = os.environ.get("WHIRL_CLI")
    if given:
        # A `whirl` binary built from this checkout elsewhere (CI: the root workspace's,
        # which its tests built already); it runs the same whirl-sim code.
        exe = Path(given)
    else:
        target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "python" / "target"))
        subprocess.run(
            [
                "cargo", "build", "--release", "--manifest-path", "python/Cargo.toml",
                "-p", "whirl-sim", "--bin", "whirl",
            ],
            cwd=ROOT,
            check=True,
        )
        exe = target / "release" / "whirl"

    def run(*args):
        p = subprocess.run(
            [str(exe), *map(str, args)], cwd=ROOT, capture_output=True, text=True
        )
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """`cli_json(*args)`: the command's stdout parsed as JSON (it must succeed)."""

    def run(*args):
        code, out, err = cli(*args)
        assert code == 0, err
        return json.loads(out)

    return run
