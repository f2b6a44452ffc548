"""bridgesim from Python: a railway envelope and a road Monte Carlo, run and plotted.

Run it as a script from any folder (``python examples/railway_and_road.py``: the figures are written to the
current folder as PNG files), or open ``railway_and_road.ipynb`` beside it, the same cells as a notebook
(``tests/test_examples.py`` keeps the two equal and runs the script).  The runs go to ``runs/`` in the current
folder, as ``bridgesim run`` puts them; a second execution reuses them and computes nothing.  The overrides
keep both runs to a few seconds; drop them for the full studies of the configs.
"""

# %% [markdown]
# # bridgesim from Python
#
# `bridgesim.run` runs a config exactly as `bridgesim run` does (same validation, run folder, reuse and
# provenance) and returns the stored result as an `xarray.Dataset`; `bridgesim.plot` returns the figure
# `bridgesim plot` draws; `bridgesim.open_run` opens any complete run folder again later.

# %%
from pathlib import Path

import bridgesim

CONFIGS = Path(bridgesim.__file__).resolve().parent.parent / "configs"  # the checkout's configs/

# %% [markdown]
# ## A railway bridge under the HSLM-A trains
#
# `configs/railway_hslm.yaml` is a 20 m prestressed-concrete span (f1 = 5 Hz) on ballasted track.  Three of
# the ten universal trains and a line speed of 180 km/h (speeds from 144 km/h up to 1.2 x 180 km/h) keep the envelope
# short.
# Overrides are the dotted keys of `--set`.

# %%
rail = bridgesim.run(CONFIGS / "railway_hslm.yaml",
                     overrides={"load.trains": ["HSLM-A1", "HSLM-A3", "HSLM-A8"], "analysis.line_speed": 50.0})
print(rail.attrs["run_dir"])
print(rail.attrs["messages"])  # the EN 1990 verdict per train, as the CLI's note: lines
peak = rail["max_acceleration"].max(("speed", "point"))  # m s-2, per train
peak

# %%
fig = bridgesim.plot(rail)
fig.savefig("railway_envelope.png", **bridgesim.plot.SAVE_OPTIONS)
fig

# %% [markdown]
# ## A road bridge: Monte Carlo of the dynamic amplification
#
# `configs/road_vbi.yaml` couples a two-axle truck to a 25 m deck over ISO 8608 class B roads.  Twenty road
# realisations at three speeds and four modes (the config has 500 x 13 and 10) are enough to see the DAF band.

# %%
road = bridgesim.run(CONFIGS / "road_vbi.yaml",
                     overrides={"analysis.realisations": 20, "analysis.speeds.num": 3, "model.modes": 4})
daf = road[["daf_mean", "daf_p95", "daf_max"]].to_dataframe()  # per speed [m/s]
daf

# %%
fig = bridgesim.plot(road)
fig.savefig("road_daf.png", **bridgesim.plot.SAVE_OPTIONS)
fig

# %% [markdown]
# A run folder opens again lazily, with the CF attributes of every variable (`units`, `long_name`):

# %%
again = bridgesim.open_run(road.attrs["run_dir"])
again["daf"].attrs
