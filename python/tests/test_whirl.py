"""The package against the `whirl` command: same JSON, same floats, same messages."""

import pickle
from pathlib import Path

import numpy as np
import pytest

import whirl
from conftest import EXAMPLES


def test_installed_not_the_source_tree():
    # The tests import the installed package (its native module built by maturin), not
    # python/whirl from the checkout (which has no native module).
    assert Path(whirl._whirl.__file__).suffix in (".so", ".pyd")
    assert issubclass(whirl.WhirlError, ValueError)


@pytest.mark.parametrize("name", ["bearing.toml", "floating_ring.toml"])
def test_bearing_equals_cli(cli_json, name):
    path = EXAMPLES / name
    expected = cli_json("bearing", path, "--json")
    assert whirl.bearing(path) == expected
    # The same case as a str path, as TOML text and as a dict.
    assert whirl.bearing(str(path)) == expected
    assert whirl.bearing(path.read_text()) == expected
    assert whirl.bearing(whirl.load_case(path)) == expected


def test_thrust_equals_cli(cli_json):
    path = EXAMPLES / "thrust.toml"
    assert whirl.thrust(path) == cli_json("thrust", path, "--json")


def test_modes_equals_cli(cli_json):
    path = EXAMPLES / "jeffcott_rotor.toml"
    expected = cli_json("modes", path, "--json")
    assert whirl.modes(path) == expected
    assert whirl.modes(whirl.load_case(path)) == expected


def test_invalid_case_raises_with_the_cli_message(cli, tmp_path):
    case = whirl.load_case(EXAMPLES / "bearing.toml")
    case["geometry"]["clearance"] = -5.0e-5
    with pytest.raises(whirl.WhirlError) as e:
        whirl.bearing(case)
    assert "geometry.clearance" in str(e.value)
    # The command's message for the same case file, word for word.
    f = tmp_path / "bad.toml"
    f.write_text(whirl._case.tomli_w.dumps(case))
    code, _, err = cli("bearing", f, "--json")
    assert code == 2
    with pytest.raises(whirl.WhirlError) as e:
        whirl.bearing(f)
    assert err.strip() == f"whirl: {e.value}"


def test_unknown_key_names_it():
    case = whirl.apply_edits(
        whirl.load_case(EXAMPLES / "bearing.toml"), {"operating.lode": 1.0}
    )
    with pytest.raises(whirl.WhirlError, match="lode"):
        whirl.bearing(case)


def test_functions_pickle_by_reference():
    for f in (whirl.bearing, whirl.thrust, whirl.modes, whirl.runup, whirl.monitor,
              whirl.sweep):
        assert pickle.loads(pickle.dumps(f)) is f
    e = pickle.loads(pickle.dumps(whirl.WhirlError("geometry.clearance: m")))
    assert isinstance(e, whirl.WhirlError)


def test_apply_edits():
    base = {"a": {"b": 1.0}, "film": [{"t": 1.0}, {"t": 2.0}]}
    out = whirl.apply_edits(base, {"a.b": 3.0, "film[*].t": 5.0, "film[1].u": 1})
    assert out == {"a": {"b": 3.0}, "film": [{"t": 5.0}, {"t": 5.0, "u": 1}]}
    assert base["a"]["b"] == 1.0  # a copy
    with pytest.raises(KeyError):
        whirl.apply_edits(base, {"film[2].t": 1.0})


@pytest.fixture(scope="module")
def jeffcott(cli_json, tmp_path_factory):
    """The Jeffcott run-up at the quick preset, by the command and by the package."""
    case = EXAMPLES / "jeffcott.toml"
    cli_dir = tmp_path_factory.mktemp("cli")
    py_dir = tmp_path_factory.mktemp("py")
    expected = cli_json(
        "runup", case, "--preset", "quick", "--out", cli_dir, "--quiet", "--json"
    )
    run = whirl.runup(case, preset="quick", out=py_dir)
    return expected, run, cli_dir


def _without_wall_times(d, in_cost=False):
    # `*wall_time*` keys; in `cost`, every `*_s` key and `wall_ms` too (docs/output.md).
    if isinstance(d, dict):
        return {
            k: _without_wall_times(v, in_cost or k == "cost")
            for k, v in d.items()
            if "wall_time" not in k
            and not (in_cost and (k.endswith("_s") or k == "wall_ms"))
        }
    if isinstance(d, list):
        return [_without_wall_times(v, in_cost) for v in d]
    return d


def test_runup_jeffcott_quick_gives_the_cli_summary(jeffcott):
    expected, run, _ = jeffcott
    assert run.summary["wall_time_s"] > 0
    # Everything but the wall-clock times.
    assert _without_wall_times(run.summary) == _without_wall_times(expected)
    assert run.summary["whip_onset_f_rot"] is not None


def test_runup_arrays_are_the_csv(jeffcott):
    _, run, cli_dir = jeffcott
    with open(Path(run.path) / "timeseries.csv") as f:
        header = f.readline().strip().split(",")
    assert list(run.timeseries) == header
    table = np.loadtxt(Path(run.path) / "timeseries.csv", delimiter=",", skiprows=1)
    for i, name in enumerate(header):
        np.testing.assert_array_equal(run.timeseries[name], table[:, i])
    # The command's run folder holds the same samples.
    cli_table = np.loadtxt(cli_dir / "timeseries.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table, cli_table)
    s = run.spectrogram
    assert s["amplitude_m"].shape == (s["f_rot"].size, s["f"].size)
    assert np.all(np.diff(run.timeseries["time_s"]) > 0)


def test_monitor_equals_cli(cli_json, jeffcott):
    _, run, cli_dir = jeffcott
    expected = cli_json("monitor", cli_dir, "--json", "--no-plot")
    assert whirl.monitor(run) == expected
    # A dict of arrays: the record node's motion as one probe pair.
    ts = run.timeseries
    node = run.summary["record_node"]
    signal = {
        "time_s": ts["time_s"],
        "speed_rpm": ts["speed_rpm"],
        "x_m": ts[f"x_{node}_m"],
        "y_m": ts[f"y_{node}_m"],
    }
    r = whirl.monitor(signal, whirl_threshold=5e-6)
    assert set(expected) <= set(r)


def test_runup_invalid_preset():
    with pytest.raises(whirl.WhirlError, match="preset"):
        whirl.runup(EXAMPLES / "jeffcott.toml", preset="fast")


def test_runup_releases_the_interpreter(tmp_path):
    # A short run-up in a thread; the main thread keeps running Python meanwhile. Were the
    # interpreter held during the run, the loop would not get to run until it returned.
    import threading
    import time

    case = whirl.apply_edits(
        whirl.load_case(EXAMPLES / "jeffcott.toml"), {"speed.duration": 0.2}
    )
    t = threading.Thread(target=whirl.runup, args=(case, "quick", tmp_path))
    ticks = 0
    start = time.perf_counter()
    t.start()
    while t.is_alive():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.perf_counter() - start
    assert (tmp_path / "summary.json").exists()
    # Sleeps of 1 ms: at least one tick per 10 ms of the run (a loaded machine sleeps long).
    assert ticks > 0.1 * elapsed / 0.001, (ticks, elapsed)
