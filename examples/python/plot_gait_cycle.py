"""plot_gait_cycle.py - the mean gait cycle of a simulated walk, from Python.

Simulates a gait with the ctypes module (gait.py beside this file), splits
the run at right heel strikes, resamples each stride to 0..100 % and prints
the mean hip, knee and ankle angles; with matplotlib installed it also plots
them (and the vertical GRF) into a PNG. Run from the source tree after `make`:

    python3 examples/python/plot_gait_cycle.py [--preset level] [--duration 10]
        [--out gait_cycle.png]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gait  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--preset", default="level")
ap.add_argument("--duration", type=float, default=10.0, help="simulated time, s")
ap.add_argument("--out", default="gait_cycle.png", help="figure (needs matplotlib)")
args = ap.parse_args()

params, env, model = gait.preset(args.preset)  # the preset's model too (weak40 ...: their deficit)
env.duration = args.duration
sim = gait.Sim(params, env, model)
frames = list(sim.frames(every=4))  # every 4th step: ~0.7 ms apart, plenty
r = sim.result()
print("preset %s, %.1f s: objective %.6g, speed %.3f m/s, end: %s"
      % (args.preset, args.duration, r["objective"], r["speed"], r["end"]))

curves = {}
for label, key, i, scale in (("hip flexion", "q", gait.COORDS.index("hip_r"), gait.DEG),
                             ("knee flexion", "q", gait.COORDS.index("knee_r"), gait.DEG),
                             ("ankle dorsiflexion", "q", gait.COORDS.index("ankle_r"), gait.DEG)):
    pct, mean, strides = gait.gait_cycles(frames, key, i, skip=gait.STRIDES_SKIPPED)
    curves[label] = (pct, [v * scale for v in mean], len(strides))
weight = model.body_mass() * model.get("gravity")  # the body weight of the model in use (no load)
pct, grf, _ = gait.gait_cycles([dict(f, grf_v=f["grf"][0][1] / weight) for f in frames], "grf_v", skip=gait.STRIDES_SKIPPED)

n = curves["hip flexion"][2]
print("mean of %d strides (right heel strike to right heel strike), degrees" % n)
print("%6s %12s %12s %19s %9s" % ("%", "hip flexion", "knee flexion", "ankle dorsiflexion", "GRF (BW)"))
for k in range(0, 101, 10) if n else []:
    print("%6d %12.1f %12.1f %19.1f %9.2f" % (k, curves["hip flexion"][1][k], curves["knee flexion"][1][k],
                                               curves["ankle dorsiflexion"][1][k], grf[k]))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not installed: no figure")
    sys.exit(0)
if not n:
    sys.exit("no complete stride to plot")
fig, ax = plt.subplots(1, 4, figsize=(14, 3.2))
for a, (label, (x, y, _)) in zip(ax, curves.items()):
    a.plot(x, y)
    a.set_title(label)
    a.set_xlabel("% gait cycle")
    a.set_ylabel("deg")
ax[3].plot(pct, grf)
ax[3].set_title("vertical GRF, right foot")
ax[3].set_xlabel("% gait cycle")
ax[3].set_ylabel("body weights")
fig.tight_layout()
fig.savefig(args.out, dpi=100)
print("wrote " + args.out)
