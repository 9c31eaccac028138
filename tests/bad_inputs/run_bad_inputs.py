#!/usr/bin/env python3
"""Runs every bad input of tests/bad_inputs/ through the real `demir` binary (README.md there).

Each case must be refused with exit status 2, no signal, within a time bound, by exactly one
line naming the expected FILE[:LINE:COLUMN] and containing the expected message. Run configs
and missions go through both `demir validate` and `demir run`, which must print the same line
(validate equals run); PSPLIB files go through `demir import psplib`.

Usage: run_bad_inputs.py DEMIR PLUGIN_DIR CASES_DIR [NAME_SUBSTRING]
"""
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

TIME_BOUND = 10.0  # s per command; every case is refused in well under a second
MAX_LINE = 2000  # characters: a message quotes what it refuses, not megabytes of it
EXPECT_RE = re.compile(r"^#?\s*expect(-at)?:\s?(.*)$")
TEAM_RE = re.compile(r"^#\s*team:\s*(.*)$")


class Case:
    def __init__(self, name, kind, path, at, message, team=None, run_only=False):
        self.name, self.kind, self.path = name, kind, Path(path)
        self.at, self.message, self.team, self.run_only = at, message, team, run_only


def read_expectation(case_file):
    """(at, message, team) from CASE.expect beside the case, else from the case's own comments."""
    side = Path(str(case_file) + ".expect")
    source = side if side.exists() else case_file
    at = message = team = None
    with open(source, "rb") as f:
        for raw in f.read().decode("utf-8", "replace").splitlines()[:40]:
            m = EXPECT_RE.match(raw.strip())
            if m and m.group(1):
                at = m.group(2).strip()
            elif m:
                message = m.group(2).strip()
            t = TEAM_RE.match(raw.strip())
            if t:
                team = t.group(1).strip()
    if at is None or not message:
        raise SystemExit(f"{case_file}: needs '# expect-at:' and '# expect:' lines (or a {side.name})")
    return at, message, team


def file_cases(cases_dir):
    cases = []
    for kind, folder, pattern in (("config", "configs", "*.yaml"), ("mission", "missions", "*.yaml"),
                                  ("psplib", "psplib", "*.sm")):
        for f in sorted((cases_dir / folder).glob(pattern)):
            at, message, team = read_expectation(f)
            cases.append(Case(f"{folder}/{f.name}", kind, f, at, message, team))
    return cases


def generated_cases(tmp):
    """Cases that cannot be files in git: special files, huge files, bytes chosen at run time."""
    cases = []

    def config(name, text):
        p = tmp / name
        p.write_text(text)
        return p

    base = "team: [{id: r1}]\nworld: kinematic\ntransport: ideal\n"
    # A directory, a FIFO and character devices, as the config and as its mission. None may be
    # opened for reading: a FIFO without a writer would block the reader forever.
    (tmp / "adir.yaml").mkdir()
    os.mkfifo(tmp / "afifo.yaml")
    special = [("directory", tmp / "adir.yaml", "cannot read: is a directory"),
               ("fifo", tmp / "afifo.yaml", "cannot read: not a regular file (a FIFO)"),
               ("dev-zero", Path("/dev/zero"), "cannot read: not a regular file (a character device)"),
               ("dev-urandom", Path("/dev/urandom"), "cannot read: not a regular file (a character device)")]
    for label, path, msg in special:
        cases.append(Case(f"gen/{label}-as-config", "config", path, "none", msg))
        p = config(f"{label}-mission.yaml", f"mission: {path}\n" + base)
        cases.append(Case(f"gen/{label}-as-mission", "config", p, "1:10", f"mission file '{path}': {msg}"))
    # A symlink is followed: to a device it is refused like the device.
    os.symlink("/dev/zero", tmp / "link-to-zero.yaml")
    cases.append(Case("gen/symlink-to-dev-zero", "config", tmp / "link-to-zero.yaml", "none",
                      "cannot read: not a regular file (a character device)"))
    # Sparse, so it costs no disk: refused from its size before a byte is read.
    big = tmp / "huge.yaml"
    with open(big, "wb") as f:
        f.truncate((64 << 20) + 1)
    cases.append(Case("gen/over-64-MiB", "config", big, "none", "file too large (67108865 bytes, limit 67108864)"))
    # Alias-free, but over the node limit: the message names the limit, not aliases.
    nodes = config("many-nodes.yaml", "name: x\nlist: [" + ",".join(["0"] * 1_000_001) + "]\n")
    cases.append(Case("gen/node-limit-without-aliases", "config", nodes, "2:1999998",
                      "more than 1000000 nodes; expected a smaller document"))
    # Binary junk: bytes that are neither UTF-8 text nor YAML (a fixed pattern, not random).
    junk = tmp / "junk.yaml"
    junk.write_bytes(b"name: \xff\xfe\x00\x81\x9f binary\n" + bytes(range(128, 256)) * 8)
    cases.append(Case("gen/binary-junk", "config", junk, "1:7", "text is not valid UTF-8; expected UTF-8 text"))
    # A huge id with one bad character: the message quotes the start, not 4 MB.
    long_id = config("long-id.yaml", "team:\n  - {id: \"" + "r" * (4 << 20) + " x\"}\n" +
                     "mission: {tasks: [{id: t1, type: work, relinfo: {duration: 1}}]}\n")
    cases.append(Case("gen/huge-id-bad-char", "config", long_id, "2:10", "robot id 'rrrrrrrr"))
    # Limits (docs/config.md, "Limits"): a 10 MB task id, which no message could carry; a team
    # listed robot by robot past 10 000; a mission of 100 001 tasks.
    huge_task = config("huge-task-id.yaml", "team: [{id: r1}]\nmission: {tasks: [{id: " + "t" * (10 << 20) +
                       ", type: work, relinfo: {duration: 1}}]}\n")
    cases.append(Case("gen/huge-task-id", "config", huge_task, "2:24",
                      "task id of 10485760 bytes is longer than the limit of 256"))
    team = config("team-over-limit.yaml", "team:\n" + "".join(f"  - {{id: r{i}}}\n" for i in range(10001)) +
                  "mission: {tasks: [{id: t1, type: work, relinfo: {duration: 1}}]}\n")
    cases.append(Case("gen/team-over-limit", "config", team, "10002:5",
                      "a team of more than 10000 robots is over the limit"))
    tasks = config("tasks-over-limit.yaml", "team: [{id: r1}]\nmission:\n  tasks:\n" +
                   "".join(f"    - {{id: t{i}, type: work}}\n" for i in range(100001)))
    cases.append(Case("gen/tasks-over-limit", "config", tasks, "4:5",
                      "a mission of 100001 tasks is over the limit of 100000"))
    # A mission file handed to `demir run`: validate accepts it (it is a valid mission).
    mission = config("a-mission.yaml", "tasks:\n  - {id: t1, type: work, relinfo: {duration: 1}}\n")
    cases.append(Case("gen/mission-given-to-run", "config", mission, "none",
                      "a mission file, not a run config", run_only=True))
    return cases


def run(cmd, cwd):
    try:
        p = subprocess.run(cmd, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, timeout=TIME_BOUND)
    except subprocess.TimeoutExpired:
        return None, f"no answer within {TIME_BOUND} s"
    return p.returncode, (p.stdout + p.stderr).decode("utf-8", "replace")


def refusal(case, cmd, cwd, summary_of=None):
    """The one error line of `cmd`, or a reason it is not a proper refusal."""
    status, out = run(cmd, cwd)
    if status is None:
        return None, out
    if status < 0:
        return None, f"killed by signal {-status}:\n{out[:2000]}"
    if status != 2:
        return None, f"exit status {status}, expected 2:\n{out[:2000]}"
    lines = [l for l in out.splitlines() if l.strip()]
    if summary_of is not None:  # validate's count line, "PATH: 1 error"
        if not lines or lines[-1] != f"{summary_of}: 1 error":
            return None, f"expected the last line '{summary_of}: 1 error':\n{out[:2000]}"
        lines = lines[:-1]
    if len(lines) != 1:
        return None, f"{len(lines)} lines, expected exactly one:\n{out[:2000]}"
    if len(lines[0]) > MAX_LINE:
        return None, f"a line of {len(lines[0])} characters, expected at most {MAX_LINE}:\n{lines[0][:500]}..."
    return lines[0], None


def check_line(case, line, cases_dir):
    where = str(case.path)
    if case.at != "none":
        loc = case.at
        if not re.match(r"^\d+:\d+$", loc):  # FILE:LINE:COLUMN in another file, beside the case
            file, _, loc = loc.partition(":")
            where = str(case.path.parent / file)
        where += ":" + loc
    head = where + ": "
    if not line.startswith(head):
        return f"the line does not start with '{head}':\n{line[:500]}"
    if case.message not in line[len(head):]:
        return f"the line lacks '{case.message}':\n{line[:500]}"
    return None


def wrapper_for(case, tmp):
    """A run config that names the mission case, so `demir run` reads it as it would any mission."""
    w = tmp / ("wrap-" + case.path.name)
    team = case.team or "{generate: {count: 1}}"
    w.write_text(f"mission: {case.path}\nteam: {team}\nworld: kinematic\ntransport: ideal\n")
    return w


def check(case, demir, tmp, cases_dir):
    out_dir = tmp / "out"
    if case.kind == "psplib":
        line, err = refusal(case, [demir, "import", "psplib", str(case.path), "-o", str(tmp / "imported.yaml")], tmp)
        return err or check_line(case, line, cases_dir)
    run_target = wrapper_for(case, tmp) if case.kind == "mission" else case.path
    run_line, err = refusal(case, [demir, "run", str(run_target), "-q", "--out", str(out_dir)], tmp)
    if err:
        return "demir run: " + err
    err = check_line(case, run_line, cases_dir)
    if err:
        return "demir run: " + err
    if case.run_only:
        return None
    line, err = refusal(case, [demir, "validate", str(case.path)], tmp, summary_of=str(case.path))
    if err:
        return "demir validate: " + err
    if line != run_line:
        return f"validate and run differ:\n  validate: {line[:500]}\n  run:      {run_line[:500]}"
    return None


def main():
    if len(sys.argv) not in (4, 5):
        raise SystemExit(__doc__)
    demir, plugins, cases_dir = os.path.abspath(sys.argv[1]), sys.argv[2], Path(sys.argv[3]).resolve()
    only = sys.argv[4] if len(sys.argv) == 5 else ""
    os.environ["DEMIR_PLUGIN_PATH"] = plugins
    failed = passed = 0
    with tempfile.TemporaryDirectory(prefix="demir-bad-inputs-") as t:
        tmp = Path(t)
        gen = tmp / "gen"
        gen.mkdir()
        cases = file_cases(cases_dir) + generated_cases(gen)
        for case in cases:
            if only not in case.name:
                continue
            work = tmp / "work"
            work.mkdir()
            err = check(case, demir, work, cases_dir)
            subprocess.run(["rm", "-rf", str(work)], check=True)
            if err:
                failed += 1
                print(f"FAIL {case.name}: {err}")
            else:
                passed += 1
    print(f"{passed} passed, {failed} failed ({len(cases)} cases)")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
