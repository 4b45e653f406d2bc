"""tools/plot writes a PNG of a run and of a comparison, and refuses what is not a run."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
sys.path.insert(0, HERE)
from test_run_metrics import write_run  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(path):
    """Width and height from the IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == PNG_SIGNATURE, "not a PNG"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


class Plot(unittest.TestCase):
    def run_plot(self, *args):
        return subprocess.run([sys.executable, os.path.join(TOOLS, "plot"), *args],
                              capture_output=True, text=True)

    def test_single_run_writes_plot_png_in_the_run_directory(self):
        d = tempfile.mkdtemp()
        write_run(d)
        r = self.run_plot(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(png_size(os.path.join(d, "plot.png")), (1100, 1100))

    def test_compare_overlays_two_runs(self):
        a, b = tempfile.mkdtemp(), tempfile.mkdtemp()
        write_run(a)
        write_run(b)
        out = os.path.join(tempfile.mkdtemp(), "both.png")
        r = self.run_plot("--compare", a, b, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(png_size(out), (1100, 1100))

    def test_two_runs_without_compare_is_a_usage_error(self):
        r = self.run_plot(tempfile.mkdtemp(), tempfile.mkdtemp())
        self.assertEqual(r.returncode, 2)
        self.assertIn("--compare", r.stderr)

    def test_not_a_run_directory(self):
        r = self.run_plot(tempfile.mkdtemp())
        self.assertEqual(r.returncode, 2)
        self.assertIn("no firmware.csv", r.stderr)


if __name__ == "__main__":
    unittest.main()
