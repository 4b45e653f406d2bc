"""Every shipped scenario resolves to exactly the committed JSON: divepilot-sim --scenario F --check
--json, run from the source root on the relative path, equals tests/integration/sil/scenario_json/
<path under sil/scenarios>.json byte for byte, less the two lines that say how the file is written
("file": the path given, "bases": its chain of base files). The expected files were generated from
the scenarios as they were before they were rewritten on `[scenario] base`, so this proves the
rewrite changed no resolved value; a change to a base shows up here for every scenario built on it.

Every scenario file (sil/scenarios/**/*.toml but the *.autopilot.toml configurations) needs its
expected file, and every expected file its scenario.

Usage: scenario_json_test.py DIVEPILOT_SIM [--update]
  --update  rewrite the expected files from the current output (after a deliberate change: review
            the diff before committing it)"""
import difflib
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))))
SCENARIOS = os.path.join("sil", "scenarios")
EXPECTED = os.path.join(os.path.dirname(os.path.realpath(__file__)), "scenario_json")
# How the file is written, not what it resolves to: the only lines left out of the comparison.
FILE_SPECIFIC = ('  "file": ', '  "bases": ')


def shipped() -> list[str]:
    """The scenario files, relative to sil/scenarios, sorted."""
    out = []
    for dirpath, _, files in os.walk(os.path.join(ROOT, SCENARIOS)):
        for name in sorted(files):
            if name.endswith(".toml") and not name.endswith(".autopilot.toml"):
                out.append(os.path.relpath(os.path.join(dirpath, name), os.path.join(ROOT, SCENARIOS)))
    return sorted(out)


def resolved(sim: str, rel: str) -> str:
    r = subprocess.run([sim, "--scenario", os.path.join(SCENARIOS, rel), "--check", "--json"], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise AssertionError(f"{rel}: divepilot-sim --check --json exited {r.returncode}: {r.stderr.strip()}")
    lines = r.stdout.splitlines(keepends=True)
    kept = [line for line in lines if not line.startswith(FILE_SPECIFIC)]
    if len(lines) - len(kept) != 2:
        raise AssertionError(f"{rel}: expected one \"file\" and one \"bases\" line in the output")
    return "".join(kept)


def expected_path(rel: str) -> str:
    return os.path.join(EXPECTED, os.path.splitext(rel)[0] + ".json")


def check_without_json(sim: str) -> list[str]:
    """--check alone still prints its one-line verdict; --json without --check is a usage error."""
    failures = []
    default = os.path.join(SCENARIOS, "default.toml")
    r = subprocess.run([sim, "--scenario", default, "--check"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    if r.returncode != 0 or r.stdout != f"divepilot-sim: {default}: scenario valid (default, 360 s)\n":
        failures.append(f"--check without --json: exit {r.returncode}, printed {r.stdout!r}")
    r = subprocess.run([sim, "--scenario", default, "--json"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    if r.returncode != 2 or "--json requires --check" not in r.stderr:
        failures.append(f"--json without --check: exit {r.returncode} (expected 2), stderr {r.stderr.strip()!r}")
    return failures


def main() -> int:
    sim = os.path.abspath(sys.argv[1])
    update = "--update" in sys.argv[2:]
    failures = [] if update else check_without_json(sim)
    passed = 0
    files = shipped()
    for rel in files:
        text = resolved(sim, rel)
        path = expected_path(rel)
        if update:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w") as f:
                f.write(text)
            continue
        if not os.path.exists(path):
            failures.append(f"{rel}: no expected file {os.path.relpath(path, ROOT)} (run with --update)")
            continue
        with open(path) as f:
            want = f.read()
        if text != want:
            diff = "".join(difflib.unified_diff(want.splitlines(keepends=True), text.splitlines(keepends=True),
                                                os.path.relpath(path, ROOT), f"{rel} (resolved now)", n=2))
            failures.append(f"{rel}: resolves differently from {os.path.relpath(path, ROOT)}:\n{diff}")
        else:
            passed += 1
            print(f"ok   {rel}")
    known = {expected_path(rel) for rel in files}
    for dirpath, _, names in os.walk(EXPECTED):
        for name in names:
            p = os.path.join(dirpath, name)
            if p not in known:
                failures.append(f"{os.path.relpath(p, ROOT)}: no scenario {os.path.join(SCENARIOS, os.path.relpath(p, EXPECTED))[:-5]}.toml")
    for f in failures:
        print(f"FAIL {f}")
    n = len(files)
    if update:
        print(f"scenario_json: {n} expected files written to {os.path.relpath(EXPECTED, ROOT)}")
    else:
        print(f"scenario_json: {passed} of {n} shipped scenarios resolve as committed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
