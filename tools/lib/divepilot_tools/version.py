"""The version line every tool's --version prints, as the binaries do (cmake/WriteVersion.cmake):
"NAME X.Y.Z (git <describe>)", the project VERSION from the top CMakeLists.txt and `git describe`
of the checkout ("unknown" outside git)."""
from __future__ import annotations

import os
import re
import subprocess

ROOT = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", ".."))


def project_version(root: str = ROOT) -> str:
    with open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(\s*divepilot\s+VERSION\s+([0-9][0-9.]*)", f.read())
    return m.group(1) if m else "unknown"


def git_describe(root: str = ROOT) -> str:
    try:
        r = subprocess.run(["git", "-C", root, "describe", "--always", "--dirty", "--tags"],
                           capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    return r.stdout.strip() if r.returncode == 0 and r.stdout.strip() else "unknown"


def version_line(name: str) -> str:
    return f"{name} {project_version()} (git {git_describe()})"


def version_argument(name: str) -> dict:
    """ap.add_argument("--version", **version_argument("tools/sil"))."""
    import argparse

    class _Version(argparse.Action):
        def __init__(self, option_strings, dest, **kw):
            super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS,
                             help="print the version (project version and git describe) and exit")

        def __call__(self, parser, namespace, values, option_string=None):
            print(version_line(name))  # computed only when asked: git runs on --version alone
            parser.exit(0)

    return {"action": _Version}
