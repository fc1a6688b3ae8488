"""``whirl.sweep``: one function over edits of a case, on a process pool or a Dask cluster."""

from __future__ import annotations

import concurrent.futures
import multiprocessing
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

from ._case import Case, apply_edits, as_dict


def _function(function: Union[None, str, Callable]) -> Callable:
    import whirl

    if function is None:
        return whirl.bearing
    if isinstance(function, str):
        if function not in ("bearing", "thrust", "modes", "runup"):
            raise ValueError(
                f"function {function!r}: one of bearing, thrust, modes, runup"
            )
        return getattr(whirl, function)
    return function


def run_one(
    function: Callable, base: dict, edits: Mapping[str, Any], kwargs: Mapping[str, Any]
) -> dict:
    """One case of a sweep: ``function(apply_edits(base, edits), **kwargs)`` as
    ``{"edits": edits, "result": ...}``, or ``{"edits": edits, "error": "Type: message"}``
    if the edits or the run fail (the error is reported, not raised)."""
    try:
        case = apply_edits(base, edits)
        return {"edits": dict(edits), "result": function(case, **kwargs)}
    except Exception as e:  # noqa: BLE001 - a failed case is reported, the others kept
        return {"edits": dict(edits), "error": f"{type(e).__name__}: {e}"}


def sweep(
    base_case: Case,
    changes: Sequence[Mapping[str, Any]],
    client: Any = None,
    function: Union[None, str, Callable] = None,
    max_workers: Optional[int] = None,
    **kwargs: Any,
) -> List[Dict[str, Any]]:
    """Runs ``function`` (default ``whirl.bearing``; or ``"thrust"``, ``"modes"``,
    ``"runup"``, or any picklable function of a case dict) on every edit of ``base_case``.

    ``changes``: a list of ``{dotted key: value}`` edits, each one case, e.g.
    ``[{"operating.load": [0.0, -1000.0 * k]} for k in range(1, 7)]`` (values in the case
    file's units; ``film[*].fluid.temperature`` edits every film, see ``apply_edits``).
    ``kwargs`` go to ``function`` (e.g. ``preset="quick"`` for run-ups).

    Without ``client`` the cases run on a local pool of ``max_workers`` processes (default:
    one per core; spawned, so a script calling this needs an ``if __name__ ==
    "__main__":`` guard). With a ``dask.distributed.Client`` they run on its workers
    (a ``LocalCluster``, or a ``dask_jobqueue`` ``SLURMCluster``/``PBSCluster``; the workers
    need ``whirl`` installed: docs/python.md).

    Returns one dict per edit, in the order of ``changes``: ``{"edits": ..., "result":
    ...}``, or ``{"edits": ..., "error": "WhirlError: <message>"}`` for a failed case (the
    others are kept)."""
    run = _function(function)
    base = as_dict(base_case)
    changes = [dict(c) for c in changes]
    if not changes:
        return []
    if client is not None:
        n = len(changes)
        futures = client.map(
            run_one, [run] * n, [base] * n, changes, [kwargs] * n, pure=False
        )
        return _collect(changes, futures)
    ctx = multiprocessing.get_context("spawn")
    workers = max_workers or min(len(changes), multiprocessing.cpu_count())
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        futures = [pool.submit(run_one, run, base, c, kwargs) for c in changes]
        return _collect(changes, futures)


def _collect(changes, futures):
    """The futures' results in order; a future that raises (a lost or crashed worker)
    fails its own case only: `{"edits": ..., "error": "Type: message"}`."""
    out = []
    for edits, f in zip(changes, futures):
        try:
            out.append(f.result())
        except Exception as e:  # noqa: BLE001 - one case's failure, the others kept
            out.append({"edits": edits, "error": f"{type(e).__name__}: {e}"})
    return out
