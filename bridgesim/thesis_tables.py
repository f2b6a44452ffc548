"""Data tables of the thesis, once, without the numeric stack (the config schemas take their defaults here).

Kept free of numpy and numba, and outside ``bridgesim.models``, so that ``bridgesim.config`` imports nothing of
the physics while ``bridgesim --help`` and config validation stay light; the physics that uses the tables is in the
model modules
(:class:`TableIII` is re-exported by :mod:`bridgesim.models.cable_stayed`).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["TableIII"]


@dataclass(frozen=True)
class TableIII:
    """Physical data of thesis Table III in SI units (units repaired, see derivation doc).

    Attributes
    ----------
    L : deck length [m]. E : deck Young modulus [Pa] (table: "200.0 (kg/m)" -> 200 GPa steel).
    S : deck area [m^2]. I : deck second moment of area [m^4].
    M_b : deck mass per length [kg/m] (= 7850 kg/m^3 * S, consistent with steel).
    c : damping [N s/m^2]. L0 : length of the longest cable [m].
    E_k : cable modulus [Pa] (table: "131.0 MPa" -> 131 GPa). A_k : cable area [m^2].
    T_h : horizontal thrust [N] (table: "N/m"; a force). H : pylon height above deck [m].
    n_cables : number of cables of the reference design (18).
    """

    L: float = 628.1
    E: float = 200.0e9
    S: float = 4.8
    I: float = 12.0
    M_b: float = 37680.0
    c: float = 68.0
    L0: float = 158.13
    E_k: float = 131.0e9
    A_k: float = 5.48e-4
    T_h: float = 5.3e6
    H: float = 45.7
    n_cables: int = 18
