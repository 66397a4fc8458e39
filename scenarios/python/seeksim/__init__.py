"""seeksim from Python: the testbed's scenes, frames, detectors, scenarios and search, and
Gymnasium-style environments over its closed loop (docs/python.md)."""

from seeksim._seeksim import (  # noqa: F401
    DetectionTrial,
    FusionDetector,
    Frame,
    GraphDetector,
    GreenBoxTrial,
    Region,
    Scenario,
    Scene,
    cli,
    git_revision,
)
from seeksim.envs import ActiveViewEnv, GreenBoxSearchEnv, SecondLook  # noqa: F401
from seeksim.spaces import to_gymnasium  # noqa: F401

__all__ = [
    "ActiveViewEnv",
    "DetectionTrial",
    "Frame",
    "FusionDetector",
    "GraphDetector",
    "GreenBoxSearchEnv",
    "GreenBoxTrial",
    "Region",
    "Scenario",
    "Scene",
    "SecondLook",
    "cli",
    "git_revision",
    "to_gymnasium",
]
