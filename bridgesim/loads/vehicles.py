r"""Road vehicles for vehicle-bridge interaction (VBI).

Moving force, moving mass, sprung mass,
quarter car, half car, the truck presets and convoys.

Every vehicle is reduced to one linear system in generalised coordinates :math:`z` (upward,
measured from the static equilibrium on a flat rigid road)

.. math:: M_v \ddot z + C_v \dot z + K_v z = \sum_a e_{d(a)}\, f_a ,

where :math:`K_v, C_v` hold the suspensions only and :math:`f_a` is the dynamic part of the tyre
force of axle :math:`a`, a spring-dashpot between the generalised coordinate :math:`d(a)` (the
axle mass; for the sprung mass, the body) and the contact point.  The total tyre (contact) force,
compression positive, is :math:`F_a = W_a + f_a`; the static axle loads :math:`W_a` follow from
the static equilibrium under gravity :math:`g` (``load.gravity``, default 9.80665 m s-2):
:math:`(K_v + \sum_a k_{t,a} e_a e_a^T) z_{st} = -g\,G` and :math:`W_a = -k_{t,a} z_{st,d(a)}`.
Axles without a DOF are moving forces (:math:`F_a = W_a`) or moving masses rigidly following the
deck (``rigid_mass > 0``; :math:`F_a = m_a (g + \ddot c_a)`, see :mod:`bridgesim.models.vbi`).

Rigid bodies (half car, trucks) have bounce :math:`z_b` and pitch :math:`\theta_b` (nose up
positive); a point at distance :math:`p` ahead of the centre of mass moves by
:math:`z_b + p\,\theta_b`.  An articulation (fifth wheel) is a hinge: it transmits the vertical
force and no moment, i.e. the constraint :math:`z_1 + e_1\theta_1 = z_2 + e_2\theta_2`, which is
eliminated (the trailer's bounce is not a coordinate).

Axle offsets are measured backwards from the vehicle's front axle (m, >= 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "STANDARD_GRAVITY",
    "Vehicle",
    "Axle",
    "Body",
    "moving_force",
    "moving_mass",
    "sprung_mass",
    "quarter_car",
    "half_car",
    "rigid_body_vehicle",
    "truck_2axle",
    "truck_5axle",
    "convoy",
]

#: standard acceleration of gravity [m s-2] (CGPM 1901)
STANDARD_GRAVITY = 9.80665


@dataclass(frozen=True)
class Vehicle:
    """A linear vehicle (or convoy) in generalised coordinates.

    Attributes
    ----------
    name : str
        Name (preset name or kind).
    mass, damping, stiffness : ndarray, shape (n_dof, n_dof)
        :math:`M_v`, :math:`C_v`, :math:`K_v` (suspensions only) [kg or kg m2, N s/m, N/m].
    dof_names : tuple of str, length n_dof
    gravity_mass : ndarray, shape (n_dof,)
        :math:`G`: the generalised gravity force is :math:`-g G` [kg or kg m].
    axle_offset : ndarray, shape (n_axles,)
        Distance of each axle behind the front axle of the (lead) vehicle [m], >= 0.
    axle_dof : ndarray of int, shape (n_axles,)
        Coordinate the tyre acts on, -1 for a moving force or moving mass.
    tyre_stiffness, tyre_damping : ndarray, shape (n_axles,)
        :math:`k_t` [N/m], :math:`c_t` [N s/m].
    rigid_mass : ndarray, shape (n_axles,)
        Mass rigidly following the deck (moving mass) [kg], else 0.
    point_load : ndarray, shape (n_axles,)
        Weight of a massless moving force [N] (0 for other axles).
    body_dof : int
        Coordinate whose acceleration is reported as the body acceleration (-1: none).
    sprung_total : float
        Mass carried on tyres (bodies and axles) [kg]; the total mass adds the moving masses.
    reference : str
        Where the parameters come from.
    """

    name: str
    mass: NDArray[np.float64]
    damping: NDArray[np.float64]
    stiffness: NDArray[np.float64]
    dof_names: tuple[str, ...]
    gravity_mass: NDArray[np.float64]
    axle_offset: NDArray[np.float64]
    axle_dof: NDArray[np.int64]
    tyre_stiffness: NDArray[np.float64]
    tyre_damping: NDArray[np.float64]
    rigid_mass: NDArray[np.float64]
    point_load: NDArray[np.float64]
    body_dof: int = -1
    reference: str = ""
    sprung_total: float = 0.0

    @property
    def n_dof(self) -> int:
        """Number of generalised coordinates."""
        return int(self.mass.shape[0])

    @property
    def n_axles(self) -> int:
        """Number of axles (contact points)."""
        return int(self.axle_offset.shape[0])

    @property
    def length(self) -> float:
        """Front-to-rear axle distance [m]."""
        return float(self.axle_offset.max()) if self.n_axles else 0.0

    def static_axle_loads(self, gravity: float = STANDARD_GRAVITY) -> NDArray[np.float64]:
        r"""Static contact forces W_a [N], shape (n_axles,).

        Static contact forces :math:`W_a` [N], shape (n_axles,), from
        :math:`(K_v + \sum_a k_{t,a} e_a e_a^T) z_{st} = -g G`, :math:`W_a = -k_{t,a} z_{st,d(a)}`
        (tyre axles), :math:`W_a = m_a g` (moving masses) and the given weight (moving forces).
        """
        w = self.point_load + self.rigid_mass * gravity
        if self.n_dof:
            z = self.static_displacement(gravity)
            tyred = self.axle_dof >= 0
            w = w.copy()
            w[tyred] = -self.tyre_stiffness[tyred] * z[self.axle_dof[tyred]]
        return w

    def total_stiffness(self) -> NDArray[np.float64]:
        r""":math:`K_v + \sum_a k_{t,a} e_a e_a^T`: the vehicle on a rigid road, shape (n_dof, n_dof)."""
        k = self.stiffness.copy()
        for a in np.flatnonzero(self.axle_dof >= 0):
            d = self.axle_dof[a]
            k[d, d] += self.tyre_stiffness[a]
        return k

    def static_displacement(self, gravity: float = STANDARD_GRAVITY) -> NDArray[np.float64]:
        """Sag :math:`z_{st}` of every coordinate under gravity on a rigid road [m], shape (n_dof,)."""
        return np.linalg.solve(self.total_stiffness(), -gravity * self.gravity_mass)

    def natural_frequencies(self) -> NDArray[np.float64]:
        """Undamped natural frequencies on a rigid road [rad/s], ascending, shape (n_dof,)."""
        if not self.n_dof:
            return np.zeros(0)
        import scipy.linalg

        lam = scipy.linalg.eigh(self.total_stiffness(), self.mass, eigvals_only=True)
        return np.sqrt(np.maximum(lam, 0.0))

    def total_mass(self) -> float:
        """Mass of the whole vehicle [kg] (bodies, axles and moving masses)."""
        return float(self.sprung_total + self.rigid_mass.sum())


def _empty(n: int) -> NDArray[np.float64]:
    return np.zeros((n, n))


def moving_force(weight: float) -> Vehicle:
    """A constant force ``weight`` [N] moving with the vehicle (no dynamics), Frýba ch. 1."""
    return Vehicle("moving_force", _empty(0), _empty(0), _empty(0), (), np.zeros(0), np.zeros(1),
                   np.array([-1]), np.zeros(1), np.zeros(1), np.zeros(1), np.array([float(weight)]),
                   reference="Frýba, Vibration of Solids and Structures under Moving Loads, ch. 1")


def moving_mass(mass: float) -> Vehicle:
    """A point mass [kg] rigidly following the deck (inertia and convective terms), Frýba ch. 7."""
    return Vehicle("moving_mass", _empty(0), _empty(0), _empty(0), (), np.zeros(0), np.zeros(1),
                   np.array([-1]), np.zeros(1), np.zeros(1), np.array([float(mass)]), np.zeros(1),
                   reference="Frýba, Vibration of Solids and Structures under Moving Loads, ch. 7")


def sprung_mass(mass: float, stiffness: float, damping: float = 0.0) -> Vehicle:
    """One body [kg] on a spring [N/m] and dashpot [N s/m] to the contact point (Yang & Yau 1997)."""
    return Vehicle("sprung_mass", np.array([[float(mass)]]), _empty(1), _empty(1), ("body",), np.array([float(mass)]),
                   np.zeros(1), np.array([0]), np.array([float(stiffness)]), np.array([float(damping)]),
                   np.zeros(1), np.zeros(1), body_dof=0,
                   reference="Yang & Yau, J. Struct. Eng. 123(11), 1997 (sprung mass)", sprung_total=float(mass))


@dataclass(frozen=True)
class Body:
    """A rigid body: mass [kg], pitch inertia [kg m2] (0: bounce only), centre of mass ``position`` [m]."""

    mass: float
    pitch_inertia: float
    position: float


@dataclass(frozen=True)
class Axle:
    """One axle of a rigid-body vehicle.

    One axle: ``body`` index, ``position`` [m] behind the front axle, suspension (k, c)
    [N/m, N s/m], unsprung ``mass`` [kg] and tyre (k, c).
    """

    body: int
    position: float
    suspension_stiffness: float
    suspension_damping: float
    mass: float
    tyre_stiffness: float
    tyre_damping: float = 0.0


def rigid_body_vehicle(name: str, bodies: list[Body], axles: list[Axle],
                       hinges: list[tuple[int, int, float]] = (), reference: str = "") -> Vehicle:
    r"""Rigid bodies on suspended axles, with hinges (articulations) eliminated as constraints.

    Parameters
    ----------
    bodies, axles
        See :class:`Body`, :class:`Axle`; positions are measured backwards from the front axle.
    hinges
        ``(front body, rear body, position)``: the rear body's bounce is eliminated by
        :math:`z_r = z_f + (p_f - x)\theta_f - (p_r - x)\theta_r` with :math:`p` the bodies'
        centre-of-mass positions and :math:`x` the hinge position (behind the front axle).

    Returns
    -------
    Vehicle
        Coordinates: per body bounce (unless eliminated) and pitch (if pitch_inertia > 0), then
        one per axle mass.
    """
    names: list[str] = []
    idx_z: list[int] = []
    idx_t: list[int | None] = []
    diag: list[float] = []
    grav: list[float] = []
    for b, body in enumerate(bodies):
        idx_z.append(len(names))
        names.append(f"body{b}_bounce" if len(bodies) > 1 else "body_bounce")
        diag.append(body.mass)
        grav.append(body.mass)
        if body.pitch_inertia > 0:
            idx_t.append(len(names))
            names.append(f"body{b}_pitch" if len(bodies) > 1 else "body_pitch")
            diag.append(body.pitch_inertia)
            grav.append(0.0)
        else:
            idx_t.append(None)
    axle_idx = []
    for a, ax in enumerate(axles):
        axle_idx.append(len(names))
        names.append(f"axle{a + 1}")
        diag.append(ax.mass)
        grav.append(ax.mass)
    n = len(names)
    m = np.diag(diag)
    k = np.zeros((n, n))
    c = np.zeros((n, n))
    for a, ax in enumerate(axles):
        d = np.zeros(n)
        d[axle_idx[a]] = 1.0
        d[idx_z[ax.body]] -= 1.0
        if idx_t[ax.body] is not None:
            # the body point above the axle: z_b + p theta_b, with p ahead of the centre of mass
            d[idx_t[ax.body]] -= bodies[ax.body].position - ax.position
        k += ax.suspension_stiffness * np.outer(d, d)
        c += ax.suspension_damping * np.outer(d, d)
    g = np.array(grav)
    t = np.eye(n)
    eliminated = []
    for front, rear, x in hinges:
        if idx_t[front] is None or idx_t[rear] is None:
            raise ValueError("a hinge joins bodies that both pitch (pitch_inertia > 0)")
        row = np.zeros(n)
        row[idx_z[front]] = 1.0
        row[idx_t[front]] = bodies[front].position - x
        row[idx_t[rear]] = -(bodies[rear].position - x)
        t[idx_z[rear], :] = row
        eliminated.append(idx_z[rear])
    keep = [i for i in range(n) if i not in eliminated]
    t = t[:, keep]
    # t maps reduced to full coordinates: z = T y (rows of kept coordinates are unit rows)
    mr, cr, kr, gr = t.T @ m @ t, t.T @ c @ t, t.T @ k @ t, t.T @ g
    new = {old: i for i, old in enumerate(keep)}
    return Vehicle(
        name, mr, cr, kr, tuple(names[i] for i in keep), gr,
        np.array([ax.position for ax in axles], dtype=float) - min(ax.position for ax in axles),
        np.array([new[i] for i in axle_idx]), np.array([ax.tyre_stiffness for ax in axles], dtype=float),
        np.array([ax.tyre_damping for ax in axles], dtype=float), np.zeros(len(axles)), np.zeros(len(axles)),
        body_dof=new[idx_z[0]], reference=reference,
        sprung_total=float(sum(b.mass for b in bodies) + sum(ax.mass for ax in axles)))


def quarter_car(body_mass: float, suspension_stiffness: float, suspension_damping: float, axle_mass: float,
                tyre_stiffness: float, tyre_damping: float = 0.0) -> Vehicle:
    """Body [kg] on a suspension (k, c) over an axle mass [kg] on a tyre (k, c): two coordinates."""
    v = rigid_body_vehicle("quarter_car", [Body(body_mass, 0.0, 0.0)],
                           [Axle(0, 0.0, suspension_stiffness, suspension_damping, axle_mass, tyre_stiffness, tyre_damping)],
                           reference="quarter-car model (e.g. Cebon, Handbook of Vehicle-Road Interaction, 1999)")
    return v


def half_car(body_mass: float, pitch_inertia: float, axles: list[tuple[float, float, float, float, float, float]],
             name: str = "half_car", reference: str = "") -> Vehicle:
    """Body bounce and pitch over two or more suspended axles.

    Body bounce and pitch over axles ``(distance ahead of the centre of mass [m], k_s, c_s, axle mass,
    k_t, c_t)``; coordinates body_bounce, body_pitch, axle1..n (front first).

    Raises
    ------
    ValueError
        If every axle stands at one position (the pitch would have no stiffness).
    """
    ahead = [a[0] for a in axles]
    if len(set(ahead)) < 2:
        raise ValueError("a half car needs its axles at two or more positions: with every axle at one position "
                         "nothing resists the pitch")
    front = max(ahead)
    order = np.argsort(-np.asarray(ahead))
    ax = [Axle(0, front - axles[i][0], axles[i][1], axles[i][2], axles[i][3], axles[i][4], axles[i][5]) for i in order]
    return rigid_body_vehicle(name, [Body(body_mass, pitch_inertia, front)], ax, reference=reference)


def truck_2axle() -> Vehicle:
    """Two-axle truck preset: the ``Vehicle_2`` of VBI-2D's ``E01_Example.m`` (Cantero).

    Body 10 500 kg, pitch 50 000 kg m2, axles at +-2.5 m from the centre of mass, each with suspension
    6e6 N/m and 1e4 N s/m, axle mass 900 kg, tyre 1.75e6 N/m (undamped tyre), as in that example
    (D. Cantero, VBI-2D, github.com/DanielCanteroNTNU/VBI-2D; "VBI-2D - Road vehicle-bridge interaction
    simulation tool and verification framework for Matlab", SoftwareX, 2024).
    """
    axle = (6.0e6, 1.0e4, 900.0, 1.75e6, 0.0)
    return half_car(10_500.0, 50_000.0, [(2.5, *axle), (-2.5, *axle)], name="truck_2axle",
                    reference="VBI-2D E01_Example.m, Vehicle_2 (D. Cantero, SoftwareX 2024)")


#: geometry of truck_5axle [m behind the front axle]: our choice, documented in README "Road bridges"
TRUCK_5AXLE_GEOMETRY = {
    "axles": (0.0, 3.6, 10.6, 11.9, 13.2),
    "tractor_centre_of_mass": 1.8,
    "fifth_wheel": 3.3,
    "trailer_centre_of_mass": 8.5,
}


def truck_5axle() -> Vehicle:
    """Five-axle articulated truck: two-axle tractor (axles 1-2) and semitrailer on a tridem (axles 3-5).

    Masses and springs of the ``Vehicle_2A3`` of VBI-2D's ``E01_Example.m`` (Cantero; see
    :func:`truck_2axle`): tractor 3100 kg, 5000 kg m2; semitrailer 20 000 kg, 120 000 kg m2; suspension
    [6, 6, 10, 10, 10]e6 N/m and [1, 1, 2, 2, 2]e4 N s/m; axle masses [750, 750, 1100, 1100, 1100] kg;
    tyres [1.75, 1.75, 3.5, 3.5, 3.5]e6 N/m (undamped).  The example's geometry (its ``dj``, ``ai`` and
    ``bi`` distances) is not reproduced.  Geometry (ours, :data:`TRUCK_5AXLE_GEOMETRY`): axles at 0, 3.6,
    10.6, 11.9, 13.2 m behind the steer axle (tridem spacing 1.3 m); tractor centre of mass at 1.8 m; fifth
    wheel (a hinge: vertical force, no moment) at 3.3 m, 0.3 m ahead of the drive axle; semitrailer centre of
    mass at 8.5 m.
    Coordinates: tractor bounce and pitch, semitrailer pitch (its bounce is fixed by the hinge), axles 1-5.
    """
    geo = TRUCK_5AXLE_GEOMETRY
    ks = [6e6, 6e6, 10e6, 10e6, 10e6]
    cs = [1e4, 1e4, 2e4, 2e4, 2e4]
    ma = [750.0, 750.0, 1100.0, 1100.0, 1100.0]
    kt = [1.75e6, 1.75e6, 3.5e6, 3.5e6, 3.5e6]
    bodies = [Body(3100.0, 5000.0, geo["tractor_centre_of_mass"]), Body(20_000.0, 120_000.0, geo["trailer_centre_of_mass"])]
    axles = [Axle(0 if i < 2 else 1, geo["axles"][i], ks[i], cs[i], ma[i], kt[i]) for i in range(5)]
    return rigid_body_vehicle("truck_5axle", bodies, axles, [(0, 1, geo["fifth_wheel"])],
                              reference="VBI-2D E01_Example.m, Vehicle_2A3 masses and springs (D. Cantero, SoftwareX "
                              "2024); geometry: bridgesim TRUCK_5AXLE_GEOMETRY")


def convoy(vehicles: list[Vehicle], spacings: list[float]) -> Vehicle:
    """Vehicles one behind the other as one block-diagonal system.

    Parameters
    ----------
    vehicles
        Lead vehicle first.
    spacings
        ``spacings[i]`` is the gap [m] from the rear axle of vehicle i to the front axle of vehicle i+1
        (length ``len(vehicles) - 1``, each > 0).
    """
    if len(spacings) != len(vehicles) - 1:
        raise ValueError("one spacing per following vehicle")
    if len(vehicles) == 1:
        return vehicles[0]
    n = sum(v.n_dof for v in vehicles)
    m, c, k = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    names: list[str] = []
    grav: list[NDArray] = []
    off, dof, kt, ct, rm, pl = [], [], [], [], [], []
    i0 = 0
    x0 = 0.0
    for j, v in enumerate(vehicles):
        s = slice(i0, i0 + v.n_dof)
        m[s, s], c[s, s], k[s, s] = v.mass, v.damping, v.stiffness
        names += [f"v{j}_{d}" for d in v.dof_names]
        grav.append(v.gravity_mass)
        off.append(v.axle_offset + x0)
        dof.append(np.where(v.axle_dof >= 0, v.axle_dof + i0, -1))
        kt.append(v.tyre_stiffness)
        ct.append(v.tyre_damping)
        rm.append(v.rigid_mass)
        pl.append(v.point_load)
        i0 += v.n_dof
        if j < len(spacings):
            x0 += v.length + spacings[j]
    lead = vehicles[0]
    return Vehicle("convoy(" + ", ".join(v.name for v in vehicles) + ")", m, c, k, tuple(names), np.concatenate(grav),
                   np.concatenate(off), np.concatenate(dof), np.concatenate(kt), np.concatenate(ct), np.concatenate(rm),
                   np.concatenate(pl), body_dof=lead.body_dof, reference="; ".join(v.reference for v in vehicles),
                   sprung_total=sum(v.sprung_total for v in vehicles))
