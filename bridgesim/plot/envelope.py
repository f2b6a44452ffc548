"""Railway speed-sweep envelopes (layout ``envelope``).

Peak deck acceleration and deflection against speed, one curve per train, with the EN 1990 A2.4.4.2.1(4)
acceleration limit drawn; the figure says what the bridge is (spans, f1, zeta, line speed), which case governs,
and which trains still peak at the top speed of the sweep.  A sweep of one or a few speeds is drawn as markers.
"""

from __future__ import annotations

import numpy as np

from bridgesim.plot import label, legend, run_label


def _names(run) -> list[str]:
    tc = run.coords["train"]
    names = str(tc.attrs.get("names", ""))
    return names.split(",") if names else [str(int(i)) for i in tc.data]


def _units(v) -> str:
    return "-" if v.units in ("1", "") else v.units


def describe(run) -> list[str]:
    """Lines that say what the bridge is and what governs, from the stored variables and attributes only."""
    a, var = run.attrs, run.variables
    bits = []
    if "spans" in a:
        spans = np.atleast_1d(np.asarray(a["spans"], dtype=float))
        bits.append(("span " if spans.size == 1 else "spans ") + " + ".join(f"{s:g}" for s in spans) + " m")
    if "natural_frequency" in var:
        f = var["natural_frequency"]
        bits.append(f"f1 = {float(np.asarray(f.data)[0]):.3g} {f.units}")
    if "damping_ratio" in var:
        bits.append(f"zeta = {float(np.asarray(var['damping_ratio'].data)[0]) * 100:.3g} %")
    if "line_speed" in a:
        src = "" if a.get("line_speed_source", "given") == "given" else f" ({a['line_speed_source']})"
        bits.append(f"line speed V = {float(a['line_speed']) * 3.6:.0f} km/h{src}")
    if "track" in a:
        bits.append(f"{a['track']} track")
    lines = [", ".join(bits)] if bits else []
    if "governing_train" in a and "acceleration_limit" in var:
        lim = var["acceleration_limit"]
        limit, peak = float(np.asarray(lim.data)), float(a["governing_acceleration"])
        lines.append(f"governs: {a['governing_train']} at {float(a['governing_speed']) * 3.6:.0f} km/h, "
                     f"{peak:.3g} of {limit:g} {_units(lim)}: {'OK' if peak <= limit else 'EXCEEDED'}")
    speeds = np.asarray(run.coords["speed"].data, dtype=float)
    if speeds.size == 1:
        lines.append(f"one speed only ({speeds[0] * 3.6:.1f} km/h): no sweep, drawn as markers")
    elif "speed_of_max_acceleration" in var:
        top = np.asarray(var["speed_of_max_acceleration"].data).max(axis=1) >= speeds.max()
        edge = [n for n, t in zip(_names(run), top) if t]
        if edge:
            rest = [n for n, t in zip(_names(run), top) if not t]
            which = ", ".join(edge) if len(edge) <= 3 or len(rest) > 3 else "all but " + ", ".join(rest) if rest else "all"
            lines.append(f"{len(edge)} of {top.size} trains peak at the top speed {speeds.max() * 3.6:.0f} km/h "
                         f"({which}): a resonance may lie above the swept range")
    if "dynamic_analysis_verdict" in a:
        lines.append(f"EN 1991-2 6.4.4 dynamic analysis: {a['dynamic_analysis_verdict']}")
    return lines


def draw(plt, runs):
    """Two panels: max |acceleration| and max |deflection| against speed [km/h] at the governing point."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5.2))
    text = []
    for r in runs:
        acc, disp = r.variables["max_acceleration"], r.variables["max_displacement"]
        v_kmh = np.asarray(r.coords["speed"].data) * 3.6
        ip = int(np.argmax(np.asarray(acc.data).max(axis=(0, 1))))
        x = float(np.asarray(r.coords["point"].data)[ip])
        pre = f"{run_label(r)}: " if len(runs) > 1 else ""
        style = {"marker": "o", "ms": 5} if v_kmh.size <= 3 else {}
        for it, name in enumerate(_names(r)):
            line, = ax1.plot(v_kmh, np.asarray(acc.data)[it, :, ip], lw=1.0, label=pre + name, **style)
            ax2.plot(v_kmh, np.asarray(disp.data)[it, :, ip] * 1e3, lw=1.0, color=line.get_color(), **style)
        if "acceleration_limit" in r.variables:
            lv = r.variables["acceleration_limit"]
            lim = float(np.asarray(lv.data))
            ax1.axhline(lim, color="k", ls="--", lw=1.2, label=f"EN limit {lim:g} {_units(lv)} ({r.attrs.get('track', '')})")
        if "static_displacement" in r.variables:
            st = np.asarray(r.variables["static_displacement"].data)[:, ip].max() * 1e3
            ax2.axhline(st, color="grey", ls=":", lw=1.0, label="largest static deflection")
        ax1.set_title(f"peak deck acceleration at x = {x:g} m")
        ax2.set_title(f"peak deflection at x = {x:g} m")
        ax1.set_ylabel(label(acc))
        ax2.set_ylabel(f"{disp.long_name} [mm]")
        text += [(pre + ln) for ln in describe(r)][: 4 if len(runs) == 1 else 2]
    for ax in (ax1, ax2):
        ax.set_xlabel(f"{runs[0].coords['speed'].long_name} [km/h]")
        ax.grid(alpha=0.3)
    legend(ax1, fontsize=7, ncol=2)
    legend(ax2, fontsize=7)
    fig.tight_layout()
    if text:  # the description above the panels, in the room it needs (9 pt lines, about 0.17 in each)
        height = fig.get_size_inches()[1]
        fig.text(0.01, 1 - 0.08 / height, "\n".join(text), fontsize=9, ha="left", va="top")
        fig.subplots_adjust(top=1 - (0.17 * len(text) + 0.45) / height)
    return fig
