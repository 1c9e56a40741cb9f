#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run a command, print its stderr then stdout, then "exit status: N"; exit 0.

CTest's PASS_REGULAR_EXPRESSION ignores the exit status: a test that matches this
output checks both the message and the status (e.g. "^slim: [^\\n]*\\nexit status: 1\\n$").
"""
import subprocess
import sys

run = subprocess.run(sys.argv[1:], capture_output=True, text=True, check=False)
sys.stdout.write(run.stderr + run.stdout + "exit status: %d\n" % run.returncode)
