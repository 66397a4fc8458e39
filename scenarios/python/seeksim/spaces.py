"""Observation and action spaces described as plain dicts, so that seeksim needs no Gymnasium
(Debian has none) and gymnasium.spaces can be built from them where it is installed."""


def discrete(n):
    return {"type": "Discrete", "n": int(n)}


def box(low, high, shape, dtype):
    return {"type": "Box", "low": low, "high": high, "shape": tuple(shape), "dtype": dtype}


def multi_binary(n):
    return {"type": "MultiBinary", "n": int(n)}


def dict_space(spaces):
    return {"type": "Dict", "spaces": dict(spaces)}


def to_gymnasium(space):
    """The gymnasium.spaces object a description stands for (needs Gymnasium installed)."""
    import numpy as np
    from gymnasium import spaces as gs

    kind = space["type"]
    if kind == "Discrete":
        return gs.Discrete(space["n"])
    if kind == "MultiBinary":
        return gs.MultiBinary(space["n"])
    if kind == "Box":
        return gs.Box(low=space["low"], high=space["high"], shape=space["shape"], dtype=np.dtype(space["dtype"]))
    if kind == "Dict":
        return gs.Dict({k: to_gymnasium(v) for k, v in space["spaces"].items()})
    raise ValueError(f"to_gymnasium: unknown space type {kind!r}")
