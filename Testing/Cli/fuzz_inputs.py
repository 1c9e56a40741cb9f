"""Damaged input files never crash `slim`: seeded mutations of real files.

Usage: fuzz_inputs.py SLIM info|fit OUTDIR SEED COUNT FILE...

Each case is one of the FILEs (SLIM trees for `info`; point clouds and meshes for `fit`,
fitted at tolerance 0.01) with a random mutation: header bytes overwritten, bytes
overwritten anywhere, truncation, an int32 field set to an extreme, floats set to NaN /
infinity / huge, or a chunk duplicated. `slim` must either take the file (exit 0) or
refuse it with a line that starts with "slim: " (exit 1); a signal, another exit code or
a hang (60 s) fails the test. The failing cases are kept in OUTDIR to reproduce; the
others are removed.
"""

import os
import random
import re
import struct
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def mutate(rng, data):
    b = bytearray(data)
    kind = rng.randrange(6)
    if kind == 0:
        for _ in range(rng.randrange(1, 4)):
            i = rng.randrange(min(len(b), 64))
            b[i] = rng.randrange(256)
    elif kind == 1:
        for _ in range(rng.randrange(1, 20)):
            i = rng.randrange(len(b))
            b[i] = rng.randrange(256)
    elif kind == 2:
        b = b[:rng.randrange(len(b))]
    elif kind == 3:
        i = rng.randrange(0, min(len(b), 256) - 4, 4)
        b[i:i + 4] = struct.pack("<i", rng.choice([0, -1, 1, 2**31 - 1, -2**31, 2**24, 7]))
    elif kind == 4:
        for _ in range(rng.randrange(1, 50)):
            i = rng.randrange(0, len(b) - 4, 4)
            b[i:i + 4] = struct.pack("<f", rng.choice(
                [float("nan"), float("inf"), -float("inf"), 1e38, -1e38, 0.0]))
    else:
        i = rng.randrange(len(b))
        j = min(len(b), i + rng.randrange(1, 4096))
        b[i:i] = b[i:j]
    return bytes(b)


def main():
    slim, command, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
    seed, count, sources = int(sys.argv[4]), int(sys.argv[5]), sys.argv[6:]
    if command not in ("info", "fit"):
        print("usage: fuzz_inputs.py SLIM info|fit OUTDIR SEED COUNT FILE...")
        return 2
    os.makedirs(outdir, exist_ok=True)
    rng = random.Random(seed)
    originals = [open(path, "rb").read() for path in sources]
    cases = []
    for k in range(count):
        which = k % len(sources)
        path = os.path.join(outdir, "case%04d%s" % (k, os.path.splitext(sources[which])[1]))
        with open(path, "wb") as f:
            f.write(mutate(rng, originals[which]))
        cases.append(path)

    def run(path):
        args = [slim, command, path]
        if command == "fit":
            args += ["-o", path + ".vtp", "--tolerance", "0.01"]
        try:
            p = subprocess.run(args, capture_output=True, timeout=60)
        except subprocess.TimeoutExpired:
            return path, "hang (60 s)"
        if p.returncode == 0:
            return path, None
        if p.returncode == 1 and re.search(rb"(^|\n)slim: ", p.stderr):
            return path, None
        return path, "exit %d, stderr %r" % (p.returncode, p.stderr[-200:])

    failures = []
    with ThreadPoolExecutor(2) as pool:
        for path, problem in pool.map(run, cases):
            if problem:
                failures.append((path, problem))
            else:
                os.remove(path)
            if os.path.exists(path + ".vtp"):
                os.remove(path + ".vtp")
    print("%d damaged files, %d failures" % (len(cases), len(failures)))
    for path, problem in failures[:20]:
        print("FAILED: %s: %s" % (path, problem))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
