"""Work per rank of the SLIM ParaView plugin on 1, 2 and 3 ranks (pvbatch, IceT).

    /usr/bin/python3 bench_paraview.py --plugin SLIMParaView.so --out DIR TREE...

For each tree and rank count: nodes drawn and fragments shaded per rank (the mapper's pass
statistics; -1 where the driver has no pipeline-statistics query), their max/min ratio, the
frame wall time seen by the client (mean of --frames renders: draw on every rank plus IceT
compositing and the image's return), the slowest rank's own draw time (CPU, ms) and the
largest channel difference of the image against one rank's. Run from the main build's
Python (it calls pv-env.sh itself).
"""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_paraview as tp  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--size", default="400x400")
    p.add_argument("trees", nargs="+")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print("%-12s %5s %-22s %-30s %7s %9s %9s %5s" % ("tree", "ranks", "nodes drawn per rank",
          "fragments per rank", "max/min", "frame ms", "draw ms", "diff"))
    for tree in a.trees:
        base = os.path.splitext(os.path.basename(tree))[0]
        reference = None
        for n in (1, 2, 3):
            image = os.path.join(a.out, "%s-%d.png" % (base, n))
            stats = os.path.join(a.out, "%s-stats-%d" % (base, n))
            for old in [f for f in os.listdir(a.out) if f.startswith(os.path.basename(stats) + ".")]:
                os.remove(os.path.join(a.out, old))
            env = dict(os.environ, SLIM_PARAVIEW_STATS=stats)
            cmd = [tp.ENV] + tp.XVFB + tp.MPI + ["-n", str(n), "pvbatch",
                   os.path.join(tp.HERE, "slim_render.py"), "--plugin", a.plugin, "--input", tree,
                   "-o", image, "--size", a.size, "--azimuth", "30", "--elevation", "10",
                   "--measure", "--frames", str(a.frames)]
            tp.run(cmd, image + ".log", env, timeout=600)
            with open(image + ".log") as f:
                frame = float(re.search(r"frame_ms ([0-9.]+)", f.read()).group(1))
            rows = []
            for r in range(n):
                with open("%s.%d" % (stats, r)) as f:
                    lines = f.read().strip().splitlines()
                rows.append([json.loads(line) for line in lines[-a.frames:]])
            drawn = [rs[-1]["drawn_nodes"] for rs in rows]
            frags = [rs[-1]["hit_fragments"] + rs[-1]["blend_fragments"] + rs[-1]["resolve_fragments"]
                     for rs in rows]
            draw = max(sum(r["cpu_ms"] for r in rs) / len(rs) for rs in rows)
            ratio = max(frags) / max(min(frags), 1) if min(frags) > 0 else max(drawn) / min(drawn)
            if reference is None:
                reference, diff = image, 0
            else:
                ref, img = tp.load_png(reference), tp.load_png(image)
                diff = int(abs(ref - img).max())
            print("%-12s %5d %-22s %-30s %7.2f %9.1f %9.1f %5d" % (base, n, drawn, frags, ratio,
                  frame, draw, diff))
            sys.stdout.flush()


if __name__ == "__main__":
    try:
        main()
    except tp.Failure as e:
        print("bench_paraview: %s" % e, file=sys.stderr)
        sys.exit(1)
