"""Config schemas of road bridges.

The ``vehicle`` load (``load.kind: vehicle``) with its vehicle models,
convoy and road profile, and the analyses ``vehicle_passage`` and ``vbi_monte_carlo``.

The bridge is ``model.kind: beam`` (:mod:`bridgesim.config.railway`).  All quantities are SI.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import ConfigDict, Field, field_validator, model_validator

from bridgesim.config.base import AnalysisSection, KeyedValueError, Range, Section

# --- vehicles ---------------------------------------------------------------------------------


class MovingForceVehicle(Section):
    """A constant force (no vehicle dynamics): weight ``mass * gravity`` or ``force``."""

    kind: Literal["moving_force"] = "moving_force"
    mass: float | None = Field(None, gt=0, description="mass [kg]; the force is mass * load.gravity")
    force: float | None = Field(None, gt=0, description="the force [N] (instead of mass)")

    @model_validator(mode="after")
    def _one(self) -> "MovingForceVehicle":
        if (self.mass is None) == (self.force is None):
            raise ValueError("give exactly one of mass [kg] or force [N]")
        return self


class MovingMassVehicle(Section):
    """A point mass rigidly following the deck (inertia, Coriolis and centripetal terms)."""

    kind: Literal["moving_mass"] = "moving_mass"
    mass: float = Field(gt=0, description="mass [kg]")


class SprungMassVehicle(Section):
    """One body on a spring and dashpot (Yang & Yau 1997)."""

    kind: Literal["sprung_mass"] = "sprung_mass"
    mass: float = Field(gt=0, description="body mass [kg]")
    stiffness: float = Field(gt=0, description="spring stiffness [N/m]")
    damping: float = Field(0.0, ge=0, description="dashpot [N s/m]")


class QuarterCarVehicle(Section):
    """Body, suspension, axle mass and tyre."""

    kind: Literal["quarter_car"] = "quarter_car"
    body_mass: float = Field(gt=0, description="sprung (body) mass [kg]")
    suspension_stiffness: float = Field(gt=0, description="[N/m]")
    suspension_damping: float = Field(0.0, ge=0, description="[N s/m]")
    axle_mass: float = Field(gt=0, description="unsprung (axle) mass [kg]")
    tyre_stiffness: float = Field(gt=0, description="[N/m]")
    tyre_damping: float = Field(0.0, ge=0, description="[N s/m]")


class HalfCarAxle(Section):
    """One axle of a half car."""

    position: float = Field(ge=-50.0, le=50.0, description="distance of the axle ahead of the body's centre of mass [m] "
                            "(behind: negative); within +-50 m, the half length of any road vehicle")
    suspension_stiffness: float = Field(gt=0, description="[N/m]")
    suspension_damping: float = Field(0.0, ge=0, description="[N s/m]")
    axle_mass: float = Field(gt=0, description="[kg]")
    tyre_stiffness: float = Field(gt=0, description="[N/m]")
    tyre_damping: float = Field(0.0, ge=0, description="[N s/m]")


class HalfCarVehicle(Section):
    """Body bounce and pitch on two (or more) suspended axles."""

    kind: Literal["half_car"] = "half_car"
    body_mass: float = Field(gt=0, description="[kg]")
    pitch_inertia: float = Field(gt=0, description="[kg m^2]")
    axles: list[HalfCarAxle] = Field(min_length=2, description="the axles, in any order")

    @field_validator("axles")
    @classmethod
    def _two_positions(cls, v: list[HalfCarAxle]) -> list[HalfCarAxle]:
        pos = {a.position for a in v}
        if len(pos) < 2:
            raise ValueError(f"every axle stands at position {v[0].position:g} m, so nothing resists the body's pitch "
                             "(the stiffness matrix is singular): place the axles at two or more positions, e.g. "
                             "2.5 and -2.5 m, or use a quarter_car for one axle line")
        return v


class Truck2Axle(Section):
    """Preset two-axle truck: VBI-2D's E01_Example.m Vehicle_2 (Cantero; see bridgesim.loads.vehicles.truck_2axle)."""

    kind: Literal["truck_2axle"] = "truck_2axle"


class Truck5Axle(Section):
    """Preset five-axle articulated truck: VBI-2D's E01_Example.m Vehicle_2A3 masses and springs (Cantero), our geometry."""

    kind: Literal["truck_5axle"] = "truck_5axle"


VehicleSpec = Annotated[
    MovingForceVehicle | MovingMassVehicle | SprungMassVehicle | QuarterCarVehicle | HalfCarVehicle | Truck2Axle
    | Truck5Axle,
    Field(discriminator="kind"),
]


class ConvoyMember(Section):
    """A vehicle following the one ahead of it."""

    vehicle: VehicleSpec
    spacing: float = Field(gt=0, description="gap from the rear axle of the vehicle ahead to this front axle [m]")


# --- road profiles ----------------------------------------------------------------------------


class Iso8608Roughness(Section):
    """ISO 8608 random roughness, G_d(n) = G_d(n0) (n/n0)^-2, n0 = 0.1 cycles/m, class geometric means."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, populate_by_name=True, serialize_by_alias=True)

    kind: Literal["iso8608"] = "iso8608"
    road_class: Literal["A", "B", "C", "D", "E", "F", "G", "H"] = Field(
        alias="class", description="ISO 8608 class A (best) .. H: G_d(n0) = 16 * 4^k * 1e-6 m^3")
    band: tuple[float, float] = Field((0.011, 2.83), description="spatial-frequency band [n_min, n_max] [cycles/m]")

    @model_validator(mode="after")
    def _band(self) -> "Iso8608Roughness":
        if not 0 < self.band[0] < self.band[1]:
            raise ValueError("band must be [n_min, n_max] with 0 < n_min < n_max (cycles/m)")
        return self


class NoRoughness(Section):
    """A perfectly smooth road."""

    kind: Literal["none"] = "none"


class BumpRoughness(Section):
    """A cosine bump (h/2)(1 - cos(2 pi (x - x0)/l)) on [x0, x0 + l]."""

    kind: Literal["bump"] = "bump"
    height: float = Field(description="height h [m] (negative: a pothole)")
    length: float = Field(gt=0, description="length l [m]")
    position: float = Field(description="start x0 [m] from the left end of the deck")


class RampRoughness(Section):
    """A half-cosine ramp of height h over length l from x0, constant after."""

    kind: Literal["ramp"] = "ramp"
    height: float = Field(description="height h [m]")
    length: float = Field(gt=0, description="length l [m]")
    position: float = Field(description="start x0 [m] from the left end of the deck")


class CsvRoughness(Section):
    """A measured profile: a CSV file with columns x [m] (from the left end of the deck), z [m]."""

    kind: Literal["csv"] = "csv"
    path: str = Field(description="CSV file (x, z), relative to the working directory")


RoughnessSpec = Annotated[
    Iso8608Roughness | NoRoughness | BumpRoughness | RampRoughness | CsvRoughness, Field(discriminator="kind")]


class VehicleLoad(Section):
    """Vehicles (a lead vehicle and an optional convoy) crossing the deck at one speed over a road profile."""

    kind: Literal["vehicle"] = "vehicle"
    vehicle: VehicleSpec = Field(description="the lead vehicle, e.g. {kind: truck_2axle} or {kind: sprung_mass, mass, "
                                 "stiffness, damping}")
    convoy: list[ConvoyMember] = Field(default_factory=list, description="vehicles following the lead one")
    speed: float | None = Field(None, gt=0, description="vehicle_passage: the speed [m/s]")
    gravity: float = Field(9.80665, gt=0, description="acceleration of gravity g [m s^-2]")
    roughness: RoughnessSpec = Field(default_factory=NoRoughness, description="the road profile")
    approach: float = Field(50.0, ge=0, description="approach length [m] the front axle travels on the profile "
                            "before the deck; the vehicle starts in static equilibrium")
    contact: Literal["bilateral", "unilateral"] = Field(
        "bilateral", description="bilateral: the tyre may pull (every loss of contact counted and reported); "
        "unilateral: a tyre force below zero is set to zero (the wheel flies)")
    profile_spacing: float = Field(0.02, gt=0, le=1.0, description="spacing of the sampled profile [m]")


# --- analyses --------------------------------------------------------------------------------


class _Stepping(AnalysisSection):
    dt: float | None = Field(None, gt=0, description="time step on the deck [s]; default min(1/omega_max, "
                             "0.25/omega_vehicle, 1/(10 v n_max)) (see README, Road bridges)")
    approach_dt: float | None = Field(None, gt=0, description="largest step of the vehicle-only approach [s]; "
                                      "default min(0.25/omega_vehicle, 1/(10 v n_max))")
    free_vibration: float = Field(0.0, ge=0, description="time integrated after the last axle left the deck [s]")


class VehiclePassage(_Stepping):
    """Time histories of one passage: deck displacement and acceleration at points, vehicle DOFs, tyre forces."""

    kind: Literal["vehicle_passage"] = "vehicle_passage"
    points: list[float] | None = Field(None, min_length=1, description="deck points [m from the left end] "
                                       "(default: midspan of the first span)")
    realisation: int = Field(0, ge=0, description="which profile realisation (of the seeded sequence) to drive on")


class VbiMonteCarlo(_Stepping):
    """DAF statistics over speeds x road-profile realisations, one batch."""

    kind: Literal["vbi_monte_carlo"] = "vbi_monte_carlo"
    speeds: Range = Field(description="speeds [m/s]: {start, stop, num}")
    realisations: int = Field(100, ge=1, le=1_000_000, description="profile realisations per speed (the same roads at "
                              "every speed)")
    point: float | None = Field(None, description="DAF point [m from the left end] (default: midspan of the first span)")

    @model_validator(mode="after")
    def _positive(self) -> "VbiMonteCarlo":
        for end in ("start", "stop"):
            if getattr(self.speeds, end) <= 0:
                raise KeyedValueError(f"speeds.{end}", f"vehicle speeds must be positive [m/s] (got "
                                      f"{getattr(self.speeds, end):g})")
        return self
