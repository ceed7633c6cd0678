# SPDX-License-Identifier: Apache-2.0
"""Figures of a sweep: error per angle (paper Fig. 7), time per angle (Fig. 8), LIRS overlay (Fig. 4)."""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_error(rows, path, title="rotation-angle error"):
    pts = [(r["angle"], r["error"]) for r in rows if r["error"] is not None]
    fig, ax = plt.subplots(figsize=(8, 3.2))
    ax.plot([p[0] for p in pts], [p[1] for p in pts], ".-", ms=3, lw=0.6)
    ax.axhline(0.0, color="gray", lw=0.5)
    ax.set(xlabel="rotation angle (deg)", ylabel="measured - true (deg)", title=title)
    ax.grid(alpha=0.3)
    _save(fig, path)


def plot_time(rows, path, title="time per frame"):
    fig, ax = plt.subplots(figsize=(8, 3.2))
    ax.plot([r["angle"] for r in rows], [r["time_ms"] for r in rows], ".-", ms=3, lw=0.6)
    ax.set(xlabel="rotation angle (deg)", ylabel="time (ms)", title=title)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    _save(fig, path)


def _line(ax, x, y, deg, half, **kw):
    dx, dy = math.cos(math.radians(deg)) * half, -math.sin(math.radians(deg)) * half
    ax.plot([x - dx, x + dx], [y - dy, y + dy], **kw)


def _arrow(ax, x, y, dx, dy, color):
    ax.annotate("", xy=(x + dx, y + dy), xytext=(x, y),
                arrowprops=dict(arrowstyle="-|>", color=color, lw=1.8, mutation_scale=14))


def plot_overlay(panels, path, ref_deg=None):
    """panels: (gray, obj, title) triples. Axis (blue dotted), separation line (green dotted), direction
    vector from the centroid to the smaller side's centroid (red) and the reference direction (purple)."""
    fig, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 4.5), squeeze=False)
    for ax, (gray, obj, title) in zip(axes[0], panels):
        x0, y0, x1, y1 = obj["bbox"]
        m = max(x1 - x0, y1 - y0) // 8 + 4
        xa, ya = max(x0 - m, 0), max(y0 - m, 0)
        xb, yb = min(x1 + m, gray.shape[1] - 1), min(y1 + m, gray.shape[0] - 1)
        ax.imshow(gray[ya:yb + 1, xa:xb + 1], cmap="gray", vmin=0, vmax=255,
                  extent=(xa - 0.5, xb + 0.5, yb + 0.5, ya - 0.5))
        half = 0.6 * max(x1 - x0, y1 - y0)
        if obj["centroid"] is not None:
            cx, cy = obj["centroid"]
            ax.plot(cx, cy, "*", color="yellow", ms=10)
            if obj["axis_deg"] is not None:
                _line(ax, cx, cy, obj["axis_deg"], half, color="tab:blue", ls=":", lw=1.5, label="axis")
            if obj["lirs"]["line_deg"] is not None:
                _line(ax, cx, cy, obj["lirs"]["line_deg"], half, color="tab:green", ls=":", lw=1.5,
                      label="separation line")
            if ref_deg is not None:
                r = 0.5 * half
                _arrow(ax, cx, cy, r * math.cos(math.radians(ref_deg)), -r * math.sin(math.radians(ref_deg)),
                       "purple")
            vec = obj["lirs"].get("vector")
            if vec is None and obj["direction_deg"] is not None:   # the core reports the angle only
                r = 0.3 * half
                vec = (r * math.cos(math.radians(obj["direction_deg"])), -r * math.sin(math.radians(obj["direction_deg"])))
            if vec is not None:
                _arrow(ax, cx, cy, vec[0], vec[1], "red")
        ax.set_title(title, fontsize=9)
        ax.set_xlim(xa - 0.5, xb + 0.5)
        ax.set_ylim(yb + 0.5, ya - 0.5)
        ax.set_axis_off()
    axes[0][0].legend(loc="lower left", fontsize=7)
    _save(fig, path)
