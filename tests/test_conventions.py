# SPDX-License-Identifier: Apache-2.0
"""Repository conventions: the licence line in every source, `default_nettype none` in every Verilog
module file, and generated files that match their generators."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NO_COMMENTS = (".md", ".json")            # formats without comments: the LICENSE file covers them


def tracked():
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.split()
    return [ROOT / f for f in out if (ROOT / f).is_file()]


def test_license_file():
    assert "Apache License" in (ROOT / "LICENSE").read_text()[:200]


def test_every_source_has_an_spdx_line():
    missing = [p.relative_to(ROOT).as_posix() for p in tracked()
               if p.suffix not in NO_COMMENTS and p.name != "LICENSE"
               and "SPDX-License-Identifier: Apache-2.0" not in "\n".join(p.read_text().splitlines()[:3])]
    assert not missing, missing


def test_verilog_default_nettype_none():
    bad = [p.relative_to(ROOT).as_posix() for p in tracked() if p.suffix == ".v"
           and "`default_nettype none" not in p.read_text()]
    assert not bad, bad


def test_generated_files_are_current():
    for module in ("lirs.fixed.gen_layout", "lirs.program"):
        done = subprocess.run([sys.executable, "-m", module, "--check"], cwd=ROOT, capture_output=True, text=True)
        assert done.returncode == 0, module + ": " + done.stdout + done.stderr
