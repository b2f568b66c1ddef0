"""hugmb: the hybrid-driven underwater glider with a movable bow, from Python.

The same computations as the ``hugmb`` command line (Rust, through PyO3):
the design file, the 2RSS-PU mechanism's kinematics over numpy arrays, its
driving range, the servo-torque and closed-loop control studies, and the
6-DOF vehicle's manoeuvres. Results are dicts whose keys are the command
line's JSON keys (``theta1_deg``, ``turning_radius_m``, ...), with numpy
arrays where there is one value per pose or per sample. Degrees and
millimetres at the edges, as the keys say.

>>> import hugmb
>>> d = hugmb.Design()                    # the embedded prototype
>>> r = d.ik([0.0, 10.0], [-20.0, 15.0])  # two poses at s = 0
>>> r["theta1_deg"].shape
(2,)

Errors are :class:`HugmbError` (a ``ValueError``) with the command line's
message.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Optional, Union

import numpy as np

from . import _hugmb
from ._hugmb import HugmbError

__all__ = ["Design", "HugmbError", "__version__"]
__version__: str = _hugmb.__version__

ArrayLike = Union[float, "np.typing.ArrayLike"]


def _flat(*xs: Any) -> "tuple[tuple[int, ...], list[np.ndarray]]":
    """Broadcast the inputs together; return the shape and flat float64 copies."""
    arrs = np.broadcast_arrays(*[np.asarray(x, dtype=np.float64) for x in xs])
    shape = arrs[0].shape
    return shape, [np.ascontiguousarray(a.reshape(-1)) for a in arrs]


def _shape(v: np.ndarray, shape: "tuple[int, ...]") -> np.ndarray:
    """A per-pose column (first axis the poses) in the inputs' broadcast shape."""
    return v.reshape(shape + v.shape[1:])


class Design:
    """A glider design: the embedded prototype, or a design file (TOML).

    ``Design()`` is the prototype the paper describes (reconstructed where
    its tables are lost; see docs/VALIDATION.md); ``Design(path)`` reads a
    design file, checked key by key as ``hugmb --design FILE`` does.
    """

    def __init__(self, path: Optional[Union[str, "os.PathLike[str]"]] = None) -> None:
        self._d = _hugmb.NativeDesign(None if path is None else os.fspath(path))

    def show(self) -> Dict[str, Any]:
        """The design as ``hugmb design show --json`` prints it (lengths in mm)."""
        return self._d.show()

    def toml(self) -> str:
        """The full design file, defaults included (``hugmb design show --toml``)."""
        return self._d.toml()

    @property
    def geometry_m(self) -> Dict[str, float]:
        """The mechanism's lengths as the kinematics use them, in metres: S, D0,
        L1, L2 (closed at home), L3, L4, Ls and the stroke's ends s_min, s_max."""
        return self._d.geometry_m()

    @property
    def stroke_range_mm(self) -> "tuple[float, float]":
        """The design's stroke s, (min, max) in mm."""
        return self._d.stroke_range_mm()

    def ik(
        self,
        alpha_deg: ArrayLike,
        beta_deg: ArrayLike,
        s_mm: Optional[ArrayLike] = 0.0,
        *,
        phase: bool = False,
        errors: str = "raise",
    ) -> Dict[str, Any]:
        """Inverse kinematics (Eqs 3-1 to 3-10, exact closure): bow attitude to cranks.

        The inputs broadcast together like numpy arrays. ``s_mm=None`` lets the
        stroke be chosen as the vehicle does (Phase I at 0, else the nearest
        reaching stroke). Returns ``theta1_deg``, ``theta2_deg`` (home assembly),
        ``other_assembly``, ``s_mm``, ``in_safe_range``, ``ok``, the safe crank box
        ``safe_theta1_deg`` / ``safe_theta2_deg``, and with ``phase=True`` the
        Sect. 4.2.1 phase of each pose (slower: it scans the stroke).
        ``errors="nan"`` puts NaN (and ``ok = False``) where a pose fails
        instead of raising.
        """
        if s_mm is None:
            shape, (a, b) = _flat(alpha_deg, beta_deg)
            rows, flags, phases = self._d.ik(a, b, None, phase, errors)
        elif np.ndim(s_mm) == 0:
            # One stroke for every pose: passed once, not broadcast.
            shape, (a, b) = _flat(alpha_deg, beta_deg)
            s = np.array([s_mm], dtype=np.float64)
            rows, flags, phases = self._d.ik(a, b, s, phase, errors)
        else:
            shape, (a, b, s) = _flat(alpha_deg, beta_deg, s_mm)
            rows, flags, phases = self._d.ik(a, b, s, phase, errors)
        s1, s2 = self._d.safe_box_deg()
        out: Dict[str, Any] = {
            "alpha_deg": _shape(a, shape),
            "beta_deg": _shape(b, shape),
            "s_mm": _shape(rows[:, 4], shape),
            "s_chosen": s_mm is None,
            "theta1_deg": _shape(rows[:, 0], shape),
            "theta2_deg": _shape(rows[:, 1], shape),
            "in_safe_range": _shape(flags[:, 0], shape),
            "ok": _shape(flags[:, 1], shape),
            "other_assembly": {
                "theta1_deg": _shape(rows[:, 2], shape),
                "theta2_deg": _shape(rows[:, 3], shape),
            },
            "safe_theta1_deg": list(s1),
            "safe_theta2_deg": list(s2),
        }
        if phases is not None:
            out["phase"] = np.array(phases, dtype=object).reshape(shape)
        return out

    def fk(
        self,
        theta1_deg: ArrayLike,
        theta2_deg: ArrayLike,
        s_mm: ArrayLike = 0.0,
        *,
        errors: str = "raise",
    ) -> Dict[str, Any]:
        """Forward kinematics: cranks to bow attitude, exact and planar (Eqs 3-12, 3-13).

        Returns ``alpha_deg``, ``beta_deg``, ``planar_alpha_deg``,
        ``planar_beta_deg``, their errors, ``apex_mm`` (..., 3), ``in_safe_range``
        and ``ok``.
        """
        shape, (t1, t2, s) = _flat(theta1_deg, theta2_deg, s_mm)
        rows, flags = self._d.fk(t1, t2, s, errors)
        names = ("alpha_deg", "beta_deg", "planar_alpha_deg", "planar_beta_deg",
                 "planar_error_alpha_deg", "planar_error_beta_deg")
        out: Dict[str, Any] = {
            "theta1_deg": _shape(t1, shape),
            "theta2_deg": _shape(t2, shape),
            "s_mm": _shape(s, shape),
        }
        out.update({k: _shape(rows[:, i], shape) for i, k in enumerate(names)})
        out["apex_mm"] = _shape(rows[:, 6:9], shape)
        out["in_safe_range"] = _shape(flags[:, 0], shape)
        out["ok"] = _shape(flags[:, 1], shape)
        return out

    def jacobian(
        self,
        alpha_deg: ArrayLike,
        beta_deg: ArrayLike,
        s_mm: ArrayLike = 0.0,
        *,
        errors: str = "raise",
    ) -> Dict[str, Any]:
        """The velocity model at each pose (Eqs 3-16, 3-17).

        ``I`` = d(theta1, theta2)/d(alpha, beta) (..., 2, 2), ``I_inv``, the
        printed and corrected Eq 3-16, ``condition_number``,
        ``dead_centre_measure`` (..., 2), ``attitude_measure``.
        """
        shape, (a, b, s) = _flat(alpha_deg, beta_deg, s_mm)
        rows, flags = self._d.jacobian(a, b, s, errors)
        n = a.size
        out: Dict[str, Any] = {
            "alpha_deg": _shape(a, shape),
            "beta_deg": _shape(b, shape),
            "s_mm": _shape(s, shape),
            "theta1_deg": _shape(rows[:, 0], shape),
            "theta2_deg": _shape(rows[:, 1], shape),
        }
        for k, name in enumerate(("I", "I_inv", "printed_eq3_16", "printed_minus_derived",
                                  "corrected_eq3_16")):
            out[name] = _shape(rows[:, 2 + 4 * k:6 + 4 * k].reshape(n, 2, 2), shape)
        out["condition_number"] = _shape(rows[:, 22], shape)
        out["dead_centre_measure"] = _shape(rows[:, 23:25], shape)
        out["attitude_measure"] = _shape(rows[:, 25], shape)
        out["ok"] = _shape(flags[:, 1], shape)
        return out

    def driving_range(self) -> Dict[str, Any]:
        """The driving range (Sect. 3.2): ``hugmb range --json``."""
        return self._d.driving_range()

    def torque(
        self,
        profile: str = "uniform-velocity",
        *,
        s_mm: float = 0.0,
        mx_nm: float = 1.3,
        my_nm: float = 0.8,
        n: int = 201,
    ) -> Dict[str, Any]:
        """Servo torques along a crank profile (Sect. 4.2.3, Figs 29-30).

        ``profile`` is ``uniform-velocity`` (Fig 29), ``uniform-acceleration``
        (Fig 30) or ``fast`` (1 s, rest to rest). The paper's decoupled model
        against the exact one, dry and submerged: ``hugmb torque --json``, with
        ``samples`` as arrays (``t_s``, ``theta_deg``, ``exact_Nm`` (n, 2), ...).
        """
        return self._d.torque(profile, float(s_mm), float(mx_nm), float(my_nm), int(n))

    def control(
        self,
        controller: str = "rbf-smc",
        reference: str = "paper",
        *,
        duration_s: float = 20.0,
        observer: Optional[str] = None,
        sensor: str = "realistic",
        settle_s: Optional[float] = None,
    ) -> Dict[str, Any]:
        """Closed-loop crank tracking (Sect. 4.1, Eq 4-1, Fig 21) on the exact plant.

        ``controller``: ``rbf-smc``, ``smc`` or ``pid``; ``reference``: ``paper``
        (Eq 4-1 as printed) or ``consistent``; ``observer``: ``alpha-beta``,
        ``kalman`` or ``kalman-dob`` (the Kalman observer with its disturbance
        estimate fed forward), None for the design's; ``sensor``:
        ``realistic`` or ``ideal``; ``settle_s``: seconds the start pose is held
        before t = 0 (None: the design's ``[control] settle_s``, 0 a cold
        start). Metrics as in ``hugmb control --json`` and ``samples`` (every
        1 ms control step) as arrays.
        """
        return self._d.control(
            controller,
            reference,
            float(duration_s),
            observer,
            sensor,
            None if settle_s is None else float(settle_s),
        )

    def turn(
        self,
        beta_deg: float = -30.0,
        *,
        alpha_deg: float = 0.0,
        speed_m_s: float = 0.5,
        duration_s: float = 300.0,
        dt_s: float = 0.02,
        hold_depth: bool = False,
        hydro: str = "cfd",
    ) -> Dict[str, Any]:
        """A steady turn with the bow at (alpha, beta) (Figs 11-12), 6-DOF.

        ``hydro="cfd"`` flies on the committed CFD table (the default hull
        only), ``"model"`` on the geometry-derived loads. Returns the turn's
        metrics (``turning_radius_m``, ...) and ``samples`` as arrays.
        """
        return self._d.turn(
            float(beta_deg), float(alpha_deg), float(speed_m_s), float(duration_s),
            float(dt_s), bool(hold_depth), hydro,
        )

    def glide(self, bow_alpha_deg: float = 0.0, *, dt_s: float = 0.02, hydro: str = "cfd") -> Dict[str, Any]:
        """A sawtooth glide with the bow pitched by ``bow_alpha_deg`` (Sect. 5)."""
        return self._d.glide(float(bow_alpha_deg), float(dt_s), hydro)

    def spiral(
        self,
        alpha_deg: float = 20.0,
        beta_deg: float = -30.0,
        *,
        duration_s: float = 400.0,
        dt_s: float = 0.02,
        hydro: str = "cfd",
    ) -> Dict[str, Any]:
        """A gliding spiral with the bow at (alpha, beta)."""
        return self._d.spiral(float(alpha_deg), float(beta_deg), float(duration_s), float(dt_s), hydro)

    def depth_hold(
        self,
        depth_m: float = 10.0,
        *,
        duration_s: float = 1200.0,
        dt_s: float = 0.02,
        trim_error_kg: float = 0.0,
        depth_noise_m: float = 0.0,
        hydro: str = "cfd",
    ) -> Dict[str, Any]:
        """Depth hold with the bow's alpha (Sect. 5's "0.1 m within 1200 s")."""
        return self._d.depth_hold(
            float(depth_m), float(duration_s), float(dt_s), float(trim_error_kg),
            float(depth_noise_m), hydro,
        )

    def __repr__(self) -> str:
        return f"hugmb.Design({self.show().get('name', '')!r})"
