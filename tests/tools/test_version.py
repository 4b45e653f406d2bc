"""Every tool's --version: one line "tools/NAME X.Y.Z (git <describe>)", exit 0, the version the
top CMakeLists.txt declares (the binaries' are checked by the version.* CTest tests)."""
import os
import re
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))
from divepilot_tools.version import git_describe, project_version  # noqa: E402

TOOLS = ["sil", "campaign", "metrics", "plot", "sine-fit", "fault-campaign", "with-vcan", "test", "bootstrap"]


class Version(unittest.TestCase):
    def test_project_version_is_the_cmake_one(self):
        with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
            declared = re.search(r"project\(divepilot VERSION ([0-9.]+)", f.read()).group(1)
        self.assertEqual(project_version(), declared)

    def test_every_tool_prints_one_version_line_and_exits_zero(self):
        expected_git = git_describe()
        for tool in TOOLS:
            with self.subTest(tool=tool):
                r = subprocess.run([os.path.join(ROOT, "tools", tool), "--version"], capture_output=True, text=True,
                                   timeout=60, cwd="/")
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertEqual(r.stderr, "")
                self.assertEqual(r.stdout, f"tools/{tool} {project_version()} (git {expected_git})\n")

    def test_outside_git_the_describe_is_unknown(self):
        self.assertEqual(git_describe("/"), "unknown")


if __name__ == "__main__":
    unittest.main()
