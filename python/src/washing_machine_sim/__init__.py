"""The washing-machine vibration widget for notebooks (anywidget).

    from washing_machine_sim import WashingMachine
    w = WashingMachine(preset="resonance")
    w
"""

from .model import PARAM_KEYS, PRESETS
from .widget import SAMPLE_COLUMNS, WashingMachine

__version__ = "0.1.0"
__all__ = ["WashingMachine", "PARAM_KEYS", "PRESETS", "SAMPLE_COLUMNS", "__version__"]
