#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""The committed corpus of damaged inputs (Testing/Data/Damaged, see its make_corpus.py):
each file gets the answer its EXPECTED line says, as one clean line.

    damaged_corpus.py SLIM CORPUS_DIR OUT_DIR

"ok": exit 0. A regex: exit 1, and exactly one line on stderr that is not a warning or a
progress bar, "slim: FILE: MESSAGE", MESSAGE matching the regex; nothing of VTK's own
logging (ERROR: In ..., line N headers, vtkInformation dumps, object addresses, colours)
anywhere in the output. Every file of the folder must be listed.
"""
import os
import re
import subprocess
import sys

SLIM, CORPUS, OUT = sys.argv[1:4]
os.makedirs(OUT, exist_ok=True)
NOISE = re.compile(r"ERROR: In |Warning: In |vtkInformation|\(0x[0-9a-f]+\)|\x1b\[")
expected = {}
for line in open(os.path.join(CORPUS, "EXPECTED")):
    if line.strip() and not line.startswith("#"):
        name, command, want = line.split(None, 2)
        expected[name] = (command, want.strip())
failures = []
listed = set(expected) | {"EXPECTED", "make_corpus.py"}
for name in sorted(set(os.listdir(CORPUS)) - listed):
    failures.append("%s: not in EXPECTED" % name)
for name, (command, want) in sorted(expected.items()):
    path = os.path.join(CORPUS, name)
    args = [SLIM, command, path]
    if command == "fit":
        args += ["-o", os.path.join(OUT, name + ".vtp")]
    run = subprocess.run(args, capture_output=True, text=True, timeout=120, check=False)
    errors = [l for l in run.stderr.replace("\r", "\n").splitlines()
              if l.strip() and not l.startswith(("slim: warning:", "fitting ["))]
    problem = None
    if NOISE.search(run.stdout + run.stderr):
        problem = "VTK's logging in the output: %r" % (run.stdout + run.stderr)[-300:]
    elif want == "ok":
        if run.returncode != 0:
            problem = "exit %d (want 0): %r" % (run.returncode, run.stderr[-300:])
    elif run.returncode != 1:
        problem = "exit %d (want 1): %r" % (run.returncode, run.stderr[-300:])
    elif len(errors) != 1:
        problem = "%d error lines (want 1): %r" % (len(errors), errors)
    else:
        prefix = "slim: %s: " % path
        if not errors[0].startswith(prefix) or not re.search(want, errors[0][len(prefix):]):
            problem = "message %r does not match %r" % (errors[0], want)
    print("%s %s %s%s" % ("FAIL" if problem else "ok  ", command, name,
                          (": " + problem) if problem else ""))
    if problem:
        failures.append(name)
print("%d damaged inputs, %d failures" % (len(expected), len(failures)))
sys.exit(1 if failures else 0)
