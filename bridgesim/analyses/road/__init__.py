"""Road-bridge analyses.

One vehicle passage with its time histories, and the DAF Monte Carlo over
speeds x road-profile realisations (vehicle-bridge interaction, :mod:`bridgesim.models.vbi`).
"""

from bridgesim.analyses.road.monte_carlo import vbi_monte_carlo
from bridgesim.analyses.road.passage import vehicle_passage
from bridgesim.analyses.road.study import VbiStudy, step_sizes

__all__ = ["VbiStudy", "step_sizes", "vehicle_passage", "vbi_monte_carlo"]
