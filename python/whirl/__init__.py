"""whirl: rotors on hydrodynamic bearings, from Python.

Each function runs what the ``whirl`` command runs and returns what it prints with
``--json``, parsed: the same keys and the same floats. Units are SI (m, kg, s, Pa, N, K)
unless a key says otherwise (``speed_rpm``, ``*_deg``), in the cases as in the results; the
case format is the command's (docs/bearing-case.md, docs/thrust.md, docs/rotor.md,
docs/runup.md).

A case is a path to a TOML file, the TOML text, or a dict of its tables (``load_case``).
An invalid case raises ``WhirlError`` (a ``ValueError``) with the command's message, which
names the key and its unit. The functions are plain module-level functions: they pickle by
reference, so process pools and Dask workers run them (``sweep``).
"""

from __future__ import annotations

import csv
import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Mapping, Optional, Union

import numpy as np

from . import _whirl
from ._case import Case, apply_edits, as_dict, load_case, source
from ._sweep import sweep

WhirlError = _whirl.WhirlError

__all__ = [
    "Case",
    "RunUp",
    "WhirlError",
    "apply_edits",
    "as_dict",
    "bearing",
    "load_case",
    "modes",
    "monitor",
    "runup",
    "sweep",
    "thrust",
]


def bearing(case: Case) -> dict:
    """One journal film (or a floating ring, with ``[ring]``): ``whirl bearing CASE --json``.

    The static equilibrium under ``operating.load`` (N) or the film at ``operating.position``
    (m). Returns the command's JSON as a dict: eccentricity ratio (-), attitude angle (deg),
    position (m), film force (N), Sommerfeld number (-), friction torque (N m), power loss
    (W), flows (m^3/s), the stiffness (N/m) and damping (N s/m) coefficients; keys name
    their units. Raises ``WhirlError`` for an invalid case."""
    return json.loads(_whirl.bearing_json(**source(case)))


def thrust(case: Case) -> dict:
    """One thrust-bearing face: ``whirl thrust CASE --json``.

    The film at ``operating.gap`` (m) or the gap carrying ``operating.load`` (N). Returns the
    command's JSON as a dict: gap (m), axial force (N), moments (N m), friction torque (N m),
    power loss (W), flows (m^3/s), the 3x3 stiffness and damping in (z, beta_X, beta_Y)
    (N/m, N/rad, N m/m, N m/rad and the same per unit rate). Raises ``WhirlError``."""
    return json.loads(_whirl.thrust_json(**source(case)))


def modes(case: Case) -> dict:
    """The Campbell diagram of a rotor on linear bearings: ``whirl modes ROTOR --json``.

    Returns ``{"modes": [{"speed_rpm", "frequencies_hz", "log_dec", "whirl"}, ...],
    "critical_speeds_rpm": [...]}`` (rev/min, Hz, log decrement -, "forward"/"backward").
    Raises ``WhirlError``."""
    return json.loads(_whirl.modes_json(**source(case)))


@dataclass
class RunUp:
    """The results of a run-up (``whirl.runup``), read from its run folder ``path``.

    - ``summary``: summary.json as a dict (docs/output.md: run info, resonance, whip onset
      as ``f_Rot`` = speed / max speed, film extremes);
    - ``timeseries``: ``{column: array}``, the columns of timeseries.csv (``time_s`` s,
      ``speed_rpm`` rev/min, ``x_NODE_m`` m, ``eps_FILM`` -, ``fx_FILM_N`` N, ...);
    - ``spectrogram``: ``{"amplitude_m": (frames, bins) m, "f_rot": (frames,) -,
      "f": (bins,) -}`` of the record node's x motion (frequencies over the max speed).
    """

    path: str
    summary: dict
    timeseries: Dict[str, np.ndarray] = field(repr=False)
    spectrogram: Dict[str, np.ndarray] = field(repr=False)

    @classmethod
    def read(cls, path: Union[str, "os.PathLike[str]"]) -> "RunUp":
        """The results in the run folder ``path`` (written by ``whirl runup``)."""
        p = Path(path)
        with open(p / "summary.json") as f:
            summary = json.load(f)
        names = (p / "columns.txt").read_text().split()
        data = np.load(p / "timeseries.npy")
        timeseries = {n: np.ascontiguousarray(data[:, i]) for i, n in enumerate(names)}
        spectrogram = {
            "amplitude_m": np.load(p / "spectrogram.npy"),
            "f_rot": np.load(p / "spectrogram_f_rot.npy"),
            "f": np.load(p / "spectrogram_f.npy"),
        }
        return cls(str(p), summary, timeseries, spectrogram)


def runup(
    case: Optional[Case] = None,
    preset: Optional[str] = None,
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
    progress: bool = False,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> RunUp:
    """The nonlinear run-up: ``whirl runup CASE --out OUT [--preset PRESET]``.

    ``case`` None runs the built-in reference turbocharger (at ``quick`` unless ``preset``).
    ``preset``: None (the case as written), ``"quick"`` (32 x 8 films, ramp at most 2 s,
    tolerances 1e-3) or ``"seed"`` (80 x 13 films, 10 s ramp, 1e-4). ``out``: the run folder
    (created; default a new temporary folder, kept). ``progress``: the command's progress bar
    on stderr. ``base_dir``: the folder a text or dict case's relative ``rotor_file`` is read
    from (default the working directory). The interpreter is released while it runs, so
    threads run run-ups in parallel. Returns a ``RunUp``; raises ``WhirlError``."""
    if out is None:
        out = tempfile.mkdtemp(prefix="whirl-runup-")
    kwargs: Dict[str, Any] = {} if case is None else source(case)
    if base_dir is not None:
        kwargs["base_dir"] = os.fspath(base_dir)
    _whirl.runup_json(
        out=os.fspath(out), preset=preset, progress=progress, **kwargs
    )
    return RunUp.read(out)


def monitor(
    signal: Union[str, "os.PathLike[str]", RunUp, Mapping[str, Any]],
    bearing: Optional[Union[str, "os.PathLike[str]"]] = None,
    whirl_threshold: Optional[float] = None,
    sync_alarm: Optional[float] = None,
    drift_limit: Optional[float] = None,
    hysteresis: float = 0.7,
    persistence: int = 2,
    temperature: Optional[float] = None,
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> dict:
    """The condition monitor over a recorded signal: ``whirl monitor SIGNAL --json``.

    ``signal``: a CSV of samples at a fixed rate (``time_s`` s, ``speed_rpm`` rev/min,
    ``x_m``, ``y_m`` m, more pairs ``x2_m``, ``y2_m``, ...), a run folder, a ``RunUp``, or a
    dict of equally long arrays with those columns. Options as the command's:
    ``whirl_threshold``, ``sync_alarm``, ``drift_limit`` (m), ``hysteresis`` (share of a
    level, in (0, 1]), ``persistence`` (blocks of 20 revolutions), ``bearing`` (a ``whirl
    bearing`` case file: the film model), ``temperature`` (K); ``out``: a folder for
    monitor.png and monitor_blocks.csv (default: no files). Returns the command's JSON:
    whirl onset (s, rpm), whirl ratio (-), frequency (Hz), events, static position (m),
    estimated load (N), minimum film (m), per pair. Raises ``WhirlError``."""
    tmp = None
    if isinstance(signal, RunUp):
        path = signal.path
    elif isinstance(signal, Mapping):
        tmp = tempfile.TemporaryDirectory(prefix="whirl-monitor-")
        path = os.path.join(tmp.name, "signal.csv")
        _write_csv(path, signal)
    else:
        path = os.fspath(signal)
    try:
        return json.loads(
            _whirl.monitor_json(
                path,
                bearing=None if bearing is None else os.fspath(bearing),
                whirl_threshold=whirl_threshold,
                sync_alarm=sync_alarm,
                drift_limit=drift_limit,
                hysteresis=hysteresis,
                persistence=persistence,
                temperature=temperature,
                out=None if out is None else os.fspath(out),
            )
        )
    finally:
        if tmp is not None:
            tmp.cleanup()


def _write_csv(path: str, columns: Mapping[str, Any]) -> None:
    names = list(columns)
    data = [np.asarray(columns[n], dtype=float) for n in names]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row in zip(*data):
            w.writerow([repr(float(v)) for v in row])
