"""The Python widget on its own (no browser): traitlet round trips as the
front end sends and receives them, validation with the simulation's own
messages (checked against the built wasm, run in Node), samples' shape and
units, and the version. Run: scripts/test-jupyter.sh, or pytest python/tests."""

import json
import math
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest
import traitlets

import washing_machine_sim
from washing_machine_sim import PARAM_KEYS, PRESETS, SAMPLE_COLUMNS, WashingMachine
from washing_machine_sim.model import js_number

ROOT = Path(__file__).resolve().parents[2]


def test_version_is_the_npm_package_version():
    npm = json.loads((ROOT / "package.json").read_text())["version"]
    assert washing_machine_sim.__version__ == npm
    pyproject = (ROOT / "python" / "pyproject.toml").read_text()
    assert f'version = "{npm}"' in pyproject


def test_the_module_ships_inside_the_package():
    w = WashingMachine()
    assert "export" in w._esm and len(w._esm) > 50_000  # the wasm is inline
    assert "render" in w._esm


def test_keyword_traits_reach_the_state_the_front_end_reads():
    w = WashingMachine(preset="spinup", damping=200, panels=["scene", "chart"], theme="dark", timeScale=0.5)
    state = w.get_state()
    assert state["preset"] == "spinup"
    assert state["damping"] == 200.0
    assert state["stiffness"] is None  # the preset's value
    assert state["panels"] == "scene chart"
    assert state["theme"] == "dark"
    assert state["timeScale"] == 0.5
    assert set(PARAM_KEYS) <= set(state)


def test_front_end_updates_come_back_as_traits_params_and_derived_dicts():
    w = WashingMachine()
    params = {k: 1.0 for k in PARAM_KEYS}
    derived = {"naturalFrequency": 39.1, "dampingRatio": 0.156}
    # What ipywidgets does with an update message from the browser.
    w.set_state({"drumSpeed": 100.0, "preset": "above", "params": params, "derived": derived, "error": ""})
    assert w.drumSpeed == 100.0
    assert w.preset == "above"
    assert isinstance(w.params, dict) and w.params["drumSpeed"] == 1.0
    assert isinstance(w.derived, dict) and w.derived["dampingRatio"] == 0.156
    # A student's change back to the preset's value arrives as None.
    w.set_state({"drumSpeed": None})
    assert w.drumSpeed is None


def test_set_params_sets_traits_in_one_message_and_is_all_or_nothing():
    w = WashingMachine(preset="resonance")
    sent = []
    w.send_state = lambda key=None: sent.append(set(key) if key is not None else None)
    w.set_params(damping=200, clothesMass=1.5)
    assert (w.damping, w.clothesMass) == (200.0, 1.5)
    assert len(sent) == 1 and set(sent[0]) >= {"damping", "clothesMass"}
    with pytest.raises(ValueError, match=r"^stiffness = -1 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m$"):
        w.set_params(damping=300, stiffness=-1)
    assert (w.damping, w.stiffness) == (200.0, None)
    with pytest.raises(ValueError, match='did you mean "damping"'):
        w.set_params(dampnig=1)
    # Jointly valid values are accepted together, whichever comes first.
    w.set_params(stiffness=1e9, washerMass=1e4, drumMass=1e4)
    assert w.stiffness == 1e9
    w.set_params(stiffness=None, washerMass=None, drumMass=None)
    assert w.stiffness is None


def test_floor_contact_is_a_word_trait_checked_in_the_simulations_words():
    w = WashingMachine(preset="hop", floorContact="unilateral")
    assert w.get_state()["floorContact"] == "unilateral"
    assert WashingMachine().floorContact is None  # the preset's
    with pytest.raises(traitlets.TraitError, match=r'^floorContact must be "fixed" or "unilateral", got the string "glued"$'):
        w.floorContact = "glued"
    assert w.floorContact == "unilateral"
    w.set_params(floorContact="fixed", damping=300)
    assert (w.floorContact, w.damping) == ("fixed", 300.0)
    with pytest.raises(ValueError, match="floorContact must be"):
        w.set_params(floorContact="sticky", damping=100)
    assert (w.floorContact, w.damping) == ("fixed", 300.0)  # all or nothing
    # The front end writes the student's choice back.
    w.set_state({"floorContact": None})
    assert w.floorContact is None


def test_the_floor_contact_message_is_the_simulations(wasm_says):
    assert wasm_says["contact"] == 'floorContact must be "fixed" or "unilateral", got the string "glued"'


def test_play_pause_reset_send_commands():
    w = WashingMachine()
    sent = []
    w.send = lambda content, buffers=None: sent.append(content)
    w.play()
    w.pause()
    w.reset()
    assert sent == [{"cmd": "play"}, {"cmd": "pause"}, {"cmd": "reset"}]


def test_view_traits_are_checked():
    w = WashingMachine()
    with pytest.raises(traitlets.TraitError, match="panels: plot"):
        w.panels = "scene plot"
    with pytest.raises(traitlets.TraitError, match="theme"):
        w.theme = "blue"
    with pytest.raises(traitlets.TraitError, match="timeScale"):
        w.timeScale = 2
    with pytest.raises(traitlets.TraitError, match="preset"):
        w.preset = "tumble"
    w.sliders = "damping drumSpeed"
    assert w.sliders == "damping drumSpeed"


# ---- the simulation's own messages -------------------------------------------------

NODE_PROBE = r"""
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "./www/pkg/washing_machine_sim.js";
initSync({ module: readFileSync("./www/pkg/washing_machine_sim_bg.wasm") });
const cases = JSON.parse(process.argv[1]);
const out = cases.map((params) => {
  try { new Simulation(params).free(); return null; } catch (e) { return e.message; }
});
const numbers = JSON.parse(process.argv[2]).map((v) => String(v));
let contact = null;
try { new Simulation({ floorContact: "glued" }).free(); } catch (e) { contact = e.message; }
console.log(JSON.stringify({ out, numbers, contact }));
"""

CASES = [
    ({"stiffness": -1}, "stiffness"),
    ({"damping": -0.5}, "damping"),
    ({"washerMass": 0}, "washerMass"),
    ({"eccentricity": 10.5}, "eccentricity"),
    ({"drumSpeed": 12345.678}, "drumSpeed"),
    ({"initialVelocity": -1e-7 - 1e4}, "initialVelocity"),
    ({"gravity": 1e21}, "gravity"),
    ({"freeLength": 1234.5}, "freeLength"),
    ({"stiffness": 1e9, "drumSpeed": 1e4, "washerMass": 0.001, "drumMass": 0.001, "clothesMass": 0.001}, None),
    ({"damping": 1e8}, None),
]
NUMBERS = [1, -5, 0.1, 1e21, 1.5e-7, 123456789012345680000, 1e-6, 0.000123, 2 / 3, -1e-300, 6.36e152, 100]


@pytest.fixture(scope="module")
def wasm_says():
    node = shutil.which("node")
    if not node or not (ROOT / "www/pkg/washing_machine_sim_bg.wasm").exists():
        pytest.fail("needs node and the wasm build (npm run build) to compare messages with the simulation")
    # The widget's base is its preset (resonance by default), so the probe starts there too.
    base = PRESETS[washing_machine_sim.model.DEFAULT_PRESET]["params"]
    cases = [{**base, **c} for c, _ in CASES]
    run = subprocess.run(
        [node, "--input-type=module", "-e", NODE_PROBE, json.dumps(cases), json.dumps(NUMBERS)],
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=True,
    )
    return json.loads(run.stdout)


def test_refusals_carry_the_simulations_own_message(wasm_says):
    for (values, _), expected in zip(CASES, wasm_says["out"]):
        assert expected, f"the simulation accepted {values}"
        w = WashingMachine()
        with pytest.raises(ValueError) as err:
            w.set_params(**values)
        assert str(err.value) == expected
        assert all(getattr(w, k) is None for k in values), "a refused set changes nothing"


def test_a_refused_trait_assignment_carries_the_message_too(wasm_says):
    w = WashingMachine()
    with pytest.raises(traitlets.TraitError) as err:
        w.stiffness = -1
    assert str(err.value) == wasm_says["out"][0]
    with pytest.raises(traitlets.TraitError) as err:
        WashingMachine(damping=1e8)
    assert str(err.value) == wasm_says["out"][-1]


def test_numbers_are_written_as_javascript_writes_them(wasm_says):
    assert [js_number(v) for v in NUMBERS] == wasm_says["numbers"]
    assert js_number(math.inf) == "Infinity" and js_number(math.nan) == "NaN"


def test_preset_table_matches_the_widget():
    assert {"spin", "below", "resonance", "above", "spinup", "beats", "hop"} <= set(PRESETS)
    assert PRESETS["hop"]["params"]["clothesMass"] == 4


# ---- samples -------------------------------------------------------------------------

def _samples_bytes(n):
    t = [0.005 * i for i in range(n)]
    cols = [t, [1e-3 * math.sin(40 * x) for x in t], [637.0 + x for x in t], [20 * math.sin(40 * x) for x in t], [40.0] * n]
    return struct.pack(f"<{5 * n}d", *[v for c in cols for v in c]), cols


def test_samples_are_a_dict_of_lists_without_pandas(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    w = WashingMachine()
    assert w.samples == {name: [] for name in SAMPLE_COLUMNS}
    data, cols = _samples_bytes(7)
    w.set_state({"_samples": memoryview(data)})  # as ipywidgets hands over a binary buffer
    s = w.samples
    assert list(s) == ["t", "dy", "floor_force", "forcing", "drum_speed"]
    assert all(len(v) == 7 for v in s.values())
    assert s["t"] == cols[0] and s["drum_speed"] == [40.0] * 7
    assert SAMPLE_COLUMNS == {"t": "s", "dy": "m", "floor_force": "N", "forcing": "N", "drum_speed": "rad/s"}


def test_samples_are_a_dataframe_with_units_with_pandas():
    pandas = pytest.importorskip("pandas")
    w = WashingMachine()
    data, cols = _samples_bytes(11)
    w.set_state({"_samples": memoryview(data)})
    frame = w.samples
    assert isinstance(frame, pandas.DataFrame)
    assert frame.shape == (11, 5)
    assert list(frame.columns) == list(SAMPLE_COLUMNS)
    assert frame.attrs["units"]["floor_force"] == "N"
    assert frame["dy"].tolist() == cols[1]
