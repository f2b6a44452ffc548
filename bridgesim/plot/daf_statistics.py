"""DAF statistics against speed as a band (layout ``daf_statistics``).

Mean, mean +- std, 95th percentile,
minimum-maximum envelope at the stored deck point; with the contact-force ratio and ride comfort when stored.
Speeds where a passage lost contact are marked, and a run whose messages say its results are not physical
(a bilateral tyre that pulled on the road) carries that warning on the figure.
"""

from __future__ import annotations

import textwrap

import numpy as np

from bridgesim.plot import label, legend, run_label

#: wrap width of the y labels [characters]
_WRAP = 42


def wrapped(text: str, width: int = _WRAP) -> str:
    """``text`` on lines of at most ``width`` characters (math text kept whole)."""
    return "\n".join(textwrap.wrap(text, width, break_long_words=False, break_on_hyphens=False)) or text


def nonphysical(runs) -> list[str]:
    """The stored messages of ``runs`` that say their results are not physical, prefixed by the run when several."""
    out = []
    for r in runs:
        msgs = str(r.attrs.get("messages", "") or "").split("\n")
        if not any("not physical" in m for m in msgs):
            continue
        for m in msgs:
            if "not physical" in m or m.startswith("passages with a loss of contact"):
                head = m.split(": the ", 1)[0].split(", at speeds", 1)[0]
                out.append((f"{run_label(r)}: " if len(runs) > 1 else "") + head)
    return out


def warn(fig, runs, top: float = 0.9) -> float:
    """Write the not-physical warnings of ``runs`` across the top of ``fig``; returns the top of the axes area."""
    lines = nonphysical(runs)
    if not lines:
        return top
    text = "NOT PHYSICAL: " + "; ".join(dict.fromkeys(lines)) + " (a bilateral tyre pulled on the road; see the run's " \
        "messages: use load.contact: unilateral, a smoother road or a lower speed)"
    body = wrapped(text, int(fig.get_figwidth() * 15))
    fig.text(0.5, 0.995, body, ha="center", va="top", fontsize=8.5, color="#b00000",
             bbox={"boxstyle": "round", "facecolor": "#fff0f0", "edgecolor": "#b00000"})
    # 8.5 pt lines (1.25 line spacing) plus the box's padding, as a fraction of the figure height
    return top - ((body.count("\n") + 1) * 8.5 * 1.25 / 72 + 0.2) / fig.get_figheight()


def draw(plt, runs):
    """DAF band over speed (plus contact-force ratio and body acceleration panels when stored)."""
    extra = [n for n in ("contact_force_ratio_max", "body_acceleration_rms") if all(n in r.variables for r in runs)]
    fig, axes = plt.subplots(1, 1 + len(extra), figsize=(5.2 * (1 + len(extra)), 4.6), squeeze=False)
    ax = axes[0, 0]
    for r in runs:
        v = r.coords["speed"].data
        mean, std = r.variables["daf_mean"].data, r.variables["daf_std"].data
        tag = f" {run_label(r)}" if len(runs) > 1 else ""
        ax.fill_between(v, r.variables["daf_min"].data, r.variables["daf_max"].data, alpha=0.15, label="min-max" + tag)
        ax.fill_between(v, mean - std, mean + std, alpha=0.35, label="mean +- std" + tag)
        ax.plot(v, mean, lw=1.5, label="mean" + tag)
        ax.plot(v, r.variables["daf_p95"].data, "--", lw=1.2, label="95th percentile" + tag)
        if "contact_losses" in r.variables:
            lost = np.asarray(r.variables["contact_losses"].data).sum(axis=1) > 0
            if lost.any():
                ax.plot(v[lost], mean[lost], "x", color="#b00000", ms=7, mew=1.5,
                        label="loss of contact at this speed" + tag)
        ax.set_xlabel(label(r.coords["speed"]))
    point = runs[0].attrs.get("point")
    where = f" at x = {float(point):g} m" if point is not None else ""
    ax.set_ylabel(wrapped(f"dynamic amplification factor{where} [-]"))
    n = runs[0].coords["realisation"].data.size
    ax.set_title(f"DAF{where}, {n} road realisations per speed", fontsize=10)
    for k, name in enumerate(extra, start=1):
        a = axes[0, k]
        for r in runs:
            d = r.variables[name].data
            v = r.coords["speed"].data
            tag = f" {run_label(r)}" if len(runs) > 1 else ""
            a.fill_between(v, d.min(axis=1), d.max(axis=1), alpha=0.2, label="min-max over roads" + tag)
            a.plot(v, d.mean(axis=1), lw=1.5, label="mean" + tag)
            a.set_xlabel(label(r.coords["speed"]))
        a.set_ylabel(wrapped(label(runs[0].variables[name])))
        if name == "contact_force_ratio_max":
            a.axhline(1.0, color="k", lw=0.6, ls=":")
        legend(a, fontsize=8)
    for a in axes[0]:
        a.grid(alpha=0.3)
    legend(ax, fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, warn(fig, runs, 1.0)))
    return fig
