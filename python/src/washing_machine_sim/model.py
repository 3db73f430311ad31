"""The simulation's parameters, ranges and presets, as the wasm build states them.

``static/model.json`` is written by ``scripts/anywidget-model.mjs`` from the
built wasm (each range in the words of its own refusal) and the widget's
presets, so Python refuses exactly what the simulation refuses, with the same
message, before anything reaches the browser. Only the checks that depend on
the motion as it is at that moment (a change that would carry it beyond what
the simulation can represent) are left to the front end, which reports them in
``WashingMachine.error``.
"""

from __future__ import annotations

import json
import math
from decimal import Decimal
from importlib import resources
from numbers import Real
from typing import Dict, Mapping, Optional

_STATIC = resources.files(__package__) / "static"


def _load() -> dict:
    try:
        return json.loads((_STATIC / "model.json").read_text(encoding="utf-8"))
    except FileNotFoundError:  # pragma: no cover - a source tree before the build
        raise ImportError(
            "washing_machine_sim has no static/model.json: build it from the repository with "
            "'npm run build && bash scripts/build-anywidget.sh', then install ./python again"
        ) from None


MODEL = _load()
SPECS: Dict[str, dict] = {p["key"]: p for p in MODEL["params"]}
#: Parameter API names, in the documented order.
PARAM_KEYS = list(SPECS)
PRESETS: Dict[str, dict] = MODEL["presets"]
DEFAULT_PRESET: str = MODEL["defaultPreset"]
PANELS = list(MODEL["panels"])
SLIDERS = list(MODEL["sliders"])
THEMES = list(MODEL["themes"])
#: The words of ``floorContact``: the feet held to the floor, or free to leave it.
FLOOR_CONTACTS = list(MODEL["floorContacts"])
MAX_RATE: float = MODEL["maxRate"]


def js_number(v: float) -> str:
    """``v`` written as JavaScript's ``String(v)`` writes it (the simulation's messages do)."""
    v = float(v)
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "Infinity" if v > 0 else "-Infinity"
    if v == 0:
        return "0"
    sign = "-" if v < 0 else ""
    # repr is the shortest round-tripping decimal, as in JavaScript.
    _, digits, exp = Decimal(repr(abs(v))).as_tuple()
    s = "".join(map(str, digits))
    stripped = s.rstrip("0")
    exp += len(s) - len(stripped)
    s = stripped
    k = len(s)
    n = k + exp  # v = 0.s × 10^n
    if k <= n <= 21:
        out = s + "0" * (n - k)
    elif 0 < n <= 21:
        out = s[:n] + "." + s[n:]
    elif -6 < n <= 0:
        out = "0." + "0" * (-n) + s
    else:
        e = n - 1
        out = s[0] + ("." + s[1:] if k > 1 else "") + "e" + ("+" if e > 0 else "-") + str(abs(e))
    return sign + out


def _edit_distance(a: str, b: str) -> int:
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a):
        prev, row[0] = row[0], i + 1
        for j, cb in enumerate(b):
            cur = row[j + 1]
            row[j + 1] = min(prev + (ca != cb), row[j] + 1, cur + 1)
            prev = cur
    return row[len(b)]


def unknown_key_message(key: str) -> str:
    """The simulation's refusal of a key it does not know (with the nearest one, within two edits)."""
    lower = key.lower()
    scored = [(_edit_distance(lower, k.lower()), k) for k in PARAM_KEYS]
    near = min((s for s in scored if s[0] <= 2), key=lambda s: s[0], default=None)
    hint = f' (did you mean "{near[1]}"?)' if near else ""
    return f'unknown parameter "{key}"{hint}; valid keys are {", ".join(PARAM_KEYS)}'


def contact_problem(value) -> Optional[str]:
    """Why the simulation would refuse ``value`` for ``floorContact``, in its words; None if it would not."""
    if value is None or value in FLOOR_CONTACTS:
        return None
    words = " or ".join(f'"{w}"' for w in FLOOR_CONTACTS)
    return f'floorContact must be {words}, got the string "{value}"'


def value_problem(key: str, value) -> Optional[str]:
    """Why the simulation would refuse ``value`` for ``key`` on its own, in its words; None if it would not."""
    spec = SPECS.get(key)
    if spec is None:
        return unknown_key_message(key)
    if isinstance(value, bool) or not isinstance(value, Real):
        return f"{key} must be a number {spec['range']}, got {value!r}"
    v = float(value)
    above = v >= spec["lower"] if spec["lowerInclusive"] else v > spec["lower"]
    if not (above and v <= spec["upper"]):
        return f"{key} = {js_number(v)} is out of range: it must be {spec['range']}"
    return None


def rate_problem(params: Mapping[str, float]) -> Optional[str]:
    """The one limit on several parameters together: ω_n + c/m_T + ω ≤ 1e5 rad/s."""
    total = params["washerMass"] + params["drumMass"] + params["clothesMass"]
    natural = math.sqrt(params["stiffness"] / total)
    damping_rate = params["damping"] / total
    rate = natural + damping_rate + params["drumSpeed"]
    if rate <= MAX_RATE:
        return None
    return (
        "these parameters move faster than the simulation supports: natural frequency "
        f"√(stiffness/total mass) = {js_number(natural)} rad/s, damping/total mass = "
        f"{js_number(damping_rate)} 1/s and drumSpeed = {js_number(params['drumSpeed'])} rad/s "
        f"add up to {js_number(rate)}, which must be ≤ 1e5; lower stiffness, damping or drumSpeed, "
        "or raise the masses"
    )


def preset_params(name: str) -> Dict[str, float]:
    """A preset's full parameter set (the defaults with its overrides), SI units."""
    return dict(PRESETS[name]["params"])
