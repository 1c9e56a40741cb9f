"""Work per rank of the SLIM ParaView plugin on 1, 2 and 3 ranks (pvbatch, IceT).

    /usr/bin/python3 bench_paraview.py --plugin SLIMParaView.so --out DIR TREE...

For each tree and rank count: nodes drawn and fragments shaded per rank (the mapper's pass
statistics; -1 where the driver has no pipeline-statistics query), their max/min ratio, the
frame wall time seen by the client (mean of --frames renders: draw on every rank plus IceT
compositing and the image's return), the slowest rank's own draw time (CPU, ms), IceT's
own compositing time (ICET_COMPOSITE_TIME, which ParaView's vtkIceTCompositePass logs per
rank and frame at the rendering log category's verbosity: PARAVIEW_LOG_RENDERING_VERBOSITY=INFO;
the least and the most over the ranks, mean of the frames: the most includes waiting for the
slowest rank's draw) and the largest channel difference of the image against one rank's.
--balance picks what the partition balances (slim_render.py's option). Run from the main
build's Python (it calls pv-env.sh itself).
"""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_paraview as tp  # noqa: E402


def icet_composite_ms(log, ranks, frames):
    """(least, most) over the ranks of the mean ICET_COMPOSITE_TIME of the measured frames
    (each rank's renders: two before the frames), in ms; None on one rank (no IceT)."""
    times = {}
    for rank, seconds in re.findall(r"\[pvbatch\.?(\d*) *\][^\n]*ICET_COMPOSITE_TIME: ([0-9.]+)", log):
        times.setdefault(int(rank or 0), []).append(1000.0 * float(seconds))
    if ranks < 2 or len(times) < ranks:
        return None
    means = [sum(t[2:2 + frames]) / len(t[2:2 + frames]) for t in times.values()]
    return min(means), max(means)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--size", default="400x400")
    p.add_argument("--balance", default="view", choices=["leaves", "area", "view"])
    p.add_argument("trees", nargs="+")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print("%-12s %5s %-22s %7s %-30s %7s %9s %9s %13s %5s" % (
          "tree", "ranks", "nodes drawn per rank", "max/min", "fragments per rank", "max/min",
          "frame ms", "draw ms", "IceT comp ms", "diff"))
    for tree in a.trees:
        base = os.path.splitext(os.path.basename(tree))[0]
        reference = None
        for n in (1, 2, 3):
            image = os.path.join(a.out, "%s-%d.png" % (base, n))
            stats = os.path.join(a.out, "%s-stats-%d" % (base, n))
            for old in [f for f in os.listdir(a.out) if f.startswith(os.path.basename(stats) + ".")]:
                os.remove(os.path.join(a.out, old))
            env = dict(os.environ, SLIM_PARAVIEW_STATS=stats,
                       PARAVIEW_LOG_RENDERING_VERBOSITY="INFO")
            cmd = [tp.ENV] + tp.XVFB + tp.MPI + ["-n", str(n), "pvbatch",
                   os.path.join(tp.HERE, "slim_render.py"), "--plugin", a.plugin, "--input", tree,
                   "-o", image, "--size", a.size, "--azimuth", "30", "--elevation", "10",
                   "--measure", "--frames", str(a.frames), "--balance", a.balance]
            tp.run(cmd, image + ".log", env, timeout=600)
            with open(image + ".log") as f:
                log = f.read()
            frame = float(re.search(r"frame_ms ([0-9.]+)", log).group(1))
            composite = icet_composite_ms(log, n, a.frames)
            rows = []
            for r in range(n):
                with open("%s.%d" % (stats, r)) as f:
                    lines = f.read().strip().splitlines()
                rows.append([json.loads(line) for line in lines[-a.frames:]])
            drawn = [rs[-1]["drawn_nodes"] for rs in rows]
            frags = [rs[-1]["hit_fragments"] + rs[-1]["blend_fragments"] + rs[-1]["resolve_fragments"]
                     for rs in rows]
            draw = max(sum(r["cpu_ms"] for r in rs) / len(rs) for rs in rows)
            node_ratio = max(drawn) / min(drawn)
            ratio = max(frags) / min(frags) if min(frags) > 0 else float("nan")
            if reference is None:
                reference, diff = image, 0
            else:
                ref, img = tp.load_png(reference), tp.load_png(image)
                diff = int(abs(ref - img).max())
            icet = "%.1f / %.1f" % composite if composite else "-"
            print("%-12s %5d %-22s %7.2f %-30s %7.2f %9.1f %9.1f %13s %5d" % (
                  base, n, drawn, node_ratio, frags, ratio, frame, draw, icet, diff))
            sys.stdout.flush()


if __name__ == "__main__":
    try:
        main()
    except tp.Failure as e:
        print("bench_paraview: %s" % e, file=sys.stderr)
        sys.exit(1)
