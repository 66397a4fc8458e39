"""Render a frame of a shipped scene and plot its colour, depth and labels with matplotlib.

    PYTHONPATH=build/python python3 scenarios/python/examples/render_frame.py [SCENE] [OUT.png]
"""

import sys

import numpy as np

import seeksim

scene_name = sys.argv[1] if len(sys.argv) > 1 else "baxter_drawer"
out = sys.argv[2] if len(sys.argv) > 2 else "frame.png"

scene = seeksim.Scene(scene_name, seed=1)
frame = scene.render(width=320, height=240)
valid = np.isfinite(frame.depth)
print(f"{scene_name}: camera {frame.camera}, {frame.width} x {frame.height}, GL {scene.gl}")
print(f"depth valid {valid.mean():.1%}, {frame.depth[valid].min():.3f} to {frame.depth[valid].max():.3f} m; "
      f"{len(np.unique(frame.labels)) - 1} bodies in view; cloud {frame.cloud().shape[0]} points")
print("K =\n", np.array2string(frame.K, precision=1))

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("no plot: this example plots with matplotlib (apt-get install python3-matplotlib)")
    sys.exit(0)
fig, axes = plt.subplots(1, 3, figsize=(12, 3.2))
axes[0].imshow(frame.rgb)
axes[1].imshow(frame.depth, cmap="viridis")
axes[2].imshow(frame.labels, cmap="tab20")
for ax, title in zip(axes, ("rgb", "depth (m)", "body labels")):
    ax.set_title(title)
    ax.axis("off")
fig.savefig(out, dpi=100, bbox_inches="tight")
print("wrote", out)
