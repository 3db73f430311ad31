"""``WashingMachine``: the washing-machine vibration widget in a notebook."""

from __future__ import annotations

import sys
from array import array
from typing import Dict, List, Union

import anywidget
import traitlets

from .model import (
    DEFAULT_PRESET,
    PANELS,
    PARAM_KEYS,
    PRESETS,
    SLIDERS,
    SPECS,
    THEMES,
    _STATIC,
    contact_problem,
    preset_params,
    rate_problem,
    unknown_key_message,
    value_problem,
)

try:  # ipywidgets' own (de)serialisation of binary traits
    from ipywidgets.widgets.trait_types import bytes_serialization as _BYTES
except ImportError:  # pragma: no cover
    _BYTES = {}

#: The columns of ``WashingMachine.samples`` and their units.
SAMPLE_COLUMNS = {
    "t": "s",
    "dy": "m",
    "floor_force": "N",
    "forcing": "N",
    "drum_speed": "rad/s",
}
#: Time scale and magnification limits (the element's own).
TIME_SCALE = (1e-3, 1.0)
MAGNIFICATION = (1.0, 1000.0)

# Written by the front end only; echoing them back would double the traffic.
_FROM_FRONT_END = {"sync": True, "echo_update": False}


def _param_trait(key: str) -> traitlets.TraitType:
    spec = SPECS[key]
    return traitlets.Float(
        None,
        allow_none=True,
        help=f"{spec['label']}, {spec['unit']} (range {spec['range']}); None: the preset's value.",
    ).tag(sync=True)


class WashingMachine(anywidget.AnyWidget):
    """A washing machine whose drum carries an off-centre lump of clothes, shaking
    on its spring-and-damper feet.

    Every keyword is optional::

        WashingMachine(preset="resonance", damping=200, panels="scene chart")

    ``preset``: a named starting point (``spin``, ``below``, ``resonance``,
    ``above``, ``spinup``, ``beats``, ``hop``, ``rundown``, ``isolation``,
    ``free``, ``undamped``, ``overdamped``); changing it restarts the run.

    Any simulation parameter by its API name, SI units, applied on top of the
    preset (None, the default, means the preset's value): ``washerMass`` kg,
    ``drumMass`` kg, ``clothesMass`` kg, ``drumInertia`` kg·m², ``eccentricity``
    m, ``stiffness`` N/m, ``damping`` N·s/m, ``drumSpeed`` rad/s, ``gravity``
    m/s², ``freeLength`` m, ``spinUpTime`` s, ``runDownTime`` s,
    ``initialDisplacement`` m, ``initialVelocity`` m/s, and ``floorContact``
    (``"fixed"``, the feet held to the floor as in the notebook's model, or
    ``"unilateral"``, feet that push but never pull, so the machine can hop).
    Changing one applies it mid-run, as a slider does,
    without a restart; a value the simulation would refuse raises
    ``traitlets.TraitError`` with the simulation's own message. A student's
    change in the widget is written back to these traits.

    The view: ``panels`` (any of ``scene chart response controls equation
    energy transmissibility phase``; None: the first four),
    ``sliders`` (the parameter sliders to show), ``timeScale`` (simulated
    seconds per wall-clock second, 1e-3 to 1), ``magnification`` (1 to 1000),
    ``theme`` (``auto``, ``light``, ``dark``), ``autoplay``.

    Read back from the widget once it is displayed: ``params`` and
    ``derived`` (dicts, SI units), ``samples`` (the chart's recorded run) and
    ``error`` (the simulation's message for a change the front end refused,
    else "").
    """

    _esm = _STATIC / "anywidget.mjs"

    preset = traitlets.Unicode(DEFAULT_PRESET, help="The preset the run starts from.").tag(sync=True)
    locals().update({key: _param_trait(key) for key in PARAM_KEYS})
    floorContact = traitlets.Unicode(
        None,
        allow_none=True,
        help="fixed (the feet held to the floor) or unilateral (they push but never pull); None: the preset's.",
    ).tag(sync=True)
    panels = traitlets.Union(
        [traitlets.Unicode(), traitlets.List(traitlets.Unicode())],
        default_value=None,
        allow_none=True,
        help="Panels to show, space-separated (or a list); None: all.",
    ).tag(sync=True)
    sliders = traitlets.Union(
        [traitlets.Unicode(), traitlets.List(traitlets.Unicode())],
        default_value=None,
        allow_none=True,
        help="Sliders to show, space-separated (or a list); None: all.",
    ).tag(sync=True)
    timeScale = traitlets.Float(None, allow_none=True, help="Simulated s per wall-clock s, 1e-3 to 1; None: the preset's.").tag(sync=True)
    magnification = traitlets.Float(None, allow_none=True, help="Drawing magnification of Δy, 1 to 1000; None: the preset's.").tag(sync=True)
    theme = traitlets.Unicode("auto", help="auto (follow the notebook), light or dark.").tag(sync=True)
    autoplay = traitlets.Bool(True, help="Start playing when shown.").tag(sync=True)

    params = traitlets.Dict(help="The simulation's present parameters, SI units (read from the widget).").tag(**_FROM_FRONT_END)
    derived = traitlets.Dict(
        help="Derived values for the target speed: totalMass kg, equilibrium m, naturalFrequency rad/s, "
        "dampingRatio, frequencyRatio, forcingAmplitude N, steadyAmplitude m, phase rad, floorForceAmplitude N."
    ).tag(**_FROM_FRONT_END)
    error = traitlets.Unicode("", help="The simulation's message for a change the widget refused, else ''.").tag(**_FROM_FRONT_END)
    _samples = traitlets.Bytes(b"").tag(**_FROM_FRONT_END, **_BYTES)

    def __init__(self, **kwargs):
        # Check the parameters together, so that values valid only jointly are accepted.
        values = {k: v for k, v in kwargs.items() if k in SPECS and v is not None}
        self._pending: Dict[str, float] = {}
        self._check_together(kwargs.get("preset", DEFAULT_PRESET), values)
        self._pending = values
        try:
            super().__init__(**kwargs)
        finally:
            self._pending = {}

    # ---- validation ------------------------------------------------------------
    def _effective(self, preset: str, overrides: Dict[str, float]) -> Dict[str, float]:
        params = preset_params(preset if preset in PRESETS else DEFAULT_PRESET)
        for k in PARAM_KEYS:
            v = self._trait_values.get(k) if hasattr(self, "_trait_values") else None
            if v is not None:
                params[k] = v
        params.update(self._pending)
        params.update(overrides)
        return params

    def _check_together(self, preset: str, values: Dict[str, float]) -> None:
        for k, v in values.items():
            problem = value_problem(k, v)
            if problem:
                raise traitlets.TraitError(problem)
        problem = rate_problem(self._effective(preset, values))
        if problem:
            raise traitlets.TraitError(problem)

    @traitlets.validate(*PARAM_KEYS)
    def _valid_param(self, proposal):
        key, value = proposal["trait"].name, proposal["value"]
        if value is None:
            return None
        problem = value_problem(key, value)
        if problem:
            raise traitlets.TraitError(problem)
        problem = rate_problem(self._effective(self.preset, {key: float(value)}))
        if problem:
            raise traitlets.TraitError(problem)
        return float(value)

    @traitlets.validate("floorContact")
    def _valid_floor_contact(self, proposal):
        problem = contact_problem(proposal["value"])
        if problem:
            raise traitlets.TraitError(problem)
        return proposal["value"]

    @traitlets.validate("preset")
    def _valid_preset(self, proposal):
        if proposal["value"] not in PRESETS:
            raise traitlets.TraitError(f'preset: "{proposal["value"]}" is not one of {", ".join(PRESETS)}')
        return proposal["value"]

    def _valid_list(self, name, value, allowed):
        if value is None:
            return None
        words = value.split() if isinstance(value, str) else list(value)
        bad = [w for w in words if w not in allowed]
        if bad:
            raise traitlets.TraitError(f"{name}: {', '.join(bad)} not among {', '.join(allowed)}")
        return " ".join(words)

    @traitlets.validate("panels")
    def _valid_panels(self, proposal):
        return self._valid_list("panels", proposal["value"], PANELS)

    @traitlets.validate("sliders")
    def _valid_sliders(self, proposal):
        return self._valid_list("sliders", proposal["value"], SLIDERS)

    @traitlets.validate("theme")
    def _valid_theme(self, proposal):
        if proposal["value"] not in THEMES:
            raise traitlets.TraitError(f"theme: {proposal['value']} is not one of {', '.join(THEMES)}")
        return proposal["value"]

    def _valid_range(self, name, value, lo_hi):
        lo, hi = lo_hi
        if value is not None and not lo <= value <= hi:
            raise traitlets.TraitError(f"{name} = {value} is out of range: it must be ≥ {lo:g} and ≤ {hi:g}")
        return value

    @traitlets.validate("timeScale")
    def _valid_time_scale(self, proposal):
        return self._valid_range("timeScale", proposal["value"], TIME_SCALE)

    @traitlets.validate("magnification")
    def _valid_magnification(self, proposal):
        return self._valid_range("magnification", proposal["value"], MAGNIFICATION)

    # ---- methods -----------------------------------------------------------------
    def set_params(self, **values: float) -> None:
        """Sets parameters by API name, SI units (``w.set_params(damping=200, drumSpeed=40)``),
        mid-run as a slider does: the motion goes on from where it is, and a new
        ``drumSpeed`` (rad/s) ramps over ``spinUpTime`` seconds. All or nothing:
        a refused set raises ``ValueError`` with the simulation's message and
        changes nothing. None puts a parameter back to the preset's value."""
        for k in values:
            if k not in SPECS and k != "floorContact":
                raise ValueError(unknown_key_message(k))
        problem = contact_problem(values.get("floorContact"))
        if problem:
            raise ValueError(problem)
        given = {k: v for k, v in values.items() if v is not None and k != "floorContact"}
        try:
            self._check_together(self.preset, given)
        except traitlets.TraitError as err:
            raise ValueError(str(err)) from None
        self._pending = {k: float(v) for k, v in given.items()}
        try:
            with self.hold_sync():
                for k, v in values.items():
                    setattr(self, k, v)
        finally:
            self._pending = {}

    def play(self) -> None:
        """Starts the animation (in every view of this widget)."""
        self.send({"cmd": "play"})

    def pause(self) -> None:
        """Stops the animation where it is."""
        self.send({"cmd": "pause"})

    def reset(self) -> None:
        """Back to t = 0 and the initial conditions, with the present parameters."""
        self.send({"cmd": "reset"})

    @property
    def samples(self) -> Union["pandas.DataFrame", Dict[str, List[float]]]:  # noqa: F821
        """The chart's recorded run, oldest first, evenly spaced in simulated time:
        ``t`` (s), ``dy`` (Δy, m, from static equilibrium), ``floor_force``
        (F_floor, N), ``forcing`` (m_c e (θ̇² sin θ − θ̈ cos θ), N) and
        ``drum_speed`` (θ̇, rad/s). A pandas DataFrame when pandas is installed
        (units in ``.attrs["units"]``), else a dict of lists. The widget sends it
        about once a second while it plays, and when it pauses or resets; it holds
        the last few seconds the chart shows (at most 3000 rows), and is empty
        until the widget has been displayed."""
        values = array("d")
        values.frombytes(bytes(self._samples)[: len(self._samples) // 8 * 8])
        if sys.byteorder == "big":  # the front end writes little-endian
            values.byteswap()
        n = len(values) // len(SAMPLE_COLUMNS)
        data = {name: values[j * n : (j + 1) * n].tolist() for j, name in enumerate(SAMPLE_COLUMNS)}
        try:
            import pandas
        except ImportError:
            return data
        frame = pandas.DataFrame(data)
        frame.attrs["units"] = dict(SAMPLE_COLUMNS)
        return frame
