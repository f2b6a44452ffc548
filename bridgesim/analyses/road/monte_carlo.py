"""DAF statistics over speeds x road realisations: the passages in numba kernel calls of about 0.3 s each."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from bridgesim.analyses import layouts
from bridgesim.analyses.layouts import Field
from bridgesim.analyses.road.passage import contact_messages
from bridgesim.analyses.road.study import VbiStudy
from bridgesim.models.vbi import initial_vehicle_state, run_batch, static_response
from bridgesim.result import Result, Variable, coord

#: bytes of profile grid held at once (z and slope); realisations are processed in blocks below it
_PROFILE_MEMORY = 2.0e8


def vbi_monte_carlo(study: VbiStudy, speeds: np.ndarray, realisations: int, point: float,
                    progress: Callable[[int, int, str], None] | None = None) -> Result:
    r"""DAF at ``point`` [m] for every speed [m/s] and profile realisation.

    :math:`\mathrm{DAF} = \max_t(-u(x_p, t)) / \max_t(-u_{st}(x_p, t))` with :math:`u_{st}` the deck
    displacement under the same vehicle's static axle loads moving quasi-statically (same modes, same
    time grid).  Realisation r is the same road at every speed (common random numbers).

    Returns
    -------
    Result (layout ``daf_statistics``)
        ``daf(speed, realisation)`` and its statistics per speed; ``contact_force_ratio_max(speed,
        realisation)`` (max over time and axles of F/W), ``contact_force_ratio_min``, ``contact_losses``,
        ``body_acceleration_rms`` [m s-2] (lead vehicle's body, on the deck), ``max_deflection`` [m],
        ``static_deflection_max(speed)`` [m].
    """
    progress = progress or (lambda done, total, what: None)
    sysm = study.system
    speeds = np.asarray(speeds, dtype=float)
    v_max = float(speeds.max())
    tables = study.tables(speeds)
    pts = np.array([float(point)])
    st_max = np.array([float((-static_response(sysm, tables, s, pts)).max()) for s in range(speeds.size)])
    n_x = study.grid(v_max, 1).z.shape[1]
    block = int(max(1, min(realisations, _PROFILE_MEMORY // (16 * n_x))))
    parts: list[dict[str, np.ndarray]] = []
    done = 0
    while done < realisations:
        n = min(block, realisations - done)
        grid = study.grid(v_max, n, first=done)
        z0 = initial_vehicle_state(sysm, grid, study.approach)
        parts.append(run_batch(sysm, tables, grid, z0, pts,
                               after_call=lambda k, _n, d=done: progress(d + k, realisations, "road realisations")))
        done += n
    out = {k: np.concatenate([p[k] for p in parts], axis=1) for k in parts[0]}
    dmax = out["max_deflection"][:, :, 0]
    msgs: list[str] = []
    if np.any(st_max <= 0):
        raise ValueError(f"analysis.point: the static deflection at x = {point} m is never downward; "
                         "choose a point inside a span")
    daf = dmax / st_max[:, None]
    losses = out["contact_losses"]
    if losses.sum() > 0:
        bad = np.flatnonzero(losses.sum(axis=1) > 0)
        s_low, r_low = np.unravel_index(int(np.argmin(out["force_ratio_min"])), out["force_ratio_min"].shape)
        lowest = (f"lowest tyre force {out['force_ratio_min'][s_low, r_low]:.3g} times the static axle load, at "
                  f"{speeds[s_low]:g} m/s on road {r_low}")
        msgs += contact_messages(int(losses.sum()), "(see contact_losses)", sysm.contact, lowest)
        msgs.append(f"passages with a loss of contact: {int((losses > 0).sum())} of {losses.size}, at speeds "
                    + ", ".join(f"{speeds[s]:g}" for s in bad[:10]) + (" ..." if bad.size > 10 else "") + " m/s")
    veh = sysm.vehicle
    sc = ("speed", "realisation")
    extra = {
        "contact_force_ratio_max": Variable(sc, out["force_ratio_max"], "1",
                                            "maximum contact-force ratio F/W (dynamic over static axle load)"),
        "contact_force_ratio_min": Variable(sc, out["force_ratio_min"], "1", "minimum contact-force ratio F/W"),
        "contact_losses": Variable(sc, losses.astype(np.int32), "1", "loss-of-contact events on the deck (F < 0)"),
        "max_deflection": Variable(sc, dmax, "m", f"maximum downward deflection at x = {point:g} m"),
        "static_deflection_max": Variable(("speed",), st_max, "m", "maximum quasi-static deflection"),
    }
    if veh.body_dof >= 0:
        extra["body_acceleration_rms"] = Variable(sc, out["body_acceleration_rms"], "m s-2",
                                                  "rms vertical body acceleration on the deck (lead vehicle)")
    return layouts.daf_statistics(
        coord("speed", speeds, "m s-1", "vehicle speed"),
        coord("realisation", np.arange(realisations), "1", "road-profile realisation"),
        Field(daf, "1", "dynamic amplification factor at the point"),
        extra_variables=extra,
        attrs={"point": float(point), "dt": float(tables.dt), "approach": float(study.approach),
               "vehicle": veh.name, "vehicle_reference": veh.reference, "contact": sysm.contact,
               "realisations": int(realisations), "common_random_numbers": 1,
               "scheme": "classical RK4 on the coupled first-order system, fixed step; numba batches (prange "
               "over passages)"},
        messages=tuple(msgs),
    )
