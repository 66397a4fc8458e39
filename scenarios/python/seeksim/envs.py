"""Environments with the Gymnasium API over seeksim's closed loop (reset, step, action_space,
observation_space), without depending on Gymnasium."""

import math

import numpy as np

from seeksim import spaces
from seeksim._seeksim import Scenario

# Columns of the "regions" observation, one row per open region.
REGION_COLUMNS = ("x", "y", "half_x", "half_y", "depth", "probability")


class GreenBoxSearchEnv:
    """Seed 001's search for the green box, a look per step.

    Each episode is one trial of a green_box scenario: trial i is laid out from the scenario's seed
    and i alone, as `seeksim run` lays it out. The observation is the view just taken and the
    regions still open with their priorities. An action looks at an open region (its row in the
    observation), or declares the box found (the likeliest located look so far) or absent. seeksim's
    rules judge every look as the C++ search does: a FOUND is approached and confirmed, a LIKELY
    region split into four, a region below min_prob rejected. The reward is -1 a snapshot (approach
    views and retries included) and, when the episode ends, +success_reward for a success or
    -failure_penalty otherwise. Ground truth reaches `info` only when the episode ends.
    `detector`, a callable (frame, region) -> verdict, judges every look in place of the fusion
    detector (as Scenario.run(detector=...) does).
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario="st12_green_box", success_reward=100.0, failure_penalty=100.0, detector=None, **settings):
        self.scenario = Scenario.load(scenario, **settings)
        if self.scenario.kind != "green_box":
            raise ValueError(f"GreenBoxSearchEnv: scenario {scenario!r} is of kind {self.scenario.kind}, not green_box")
        self.success_reward = float(success_reward)
        self.failure_penalty = float(failure_penalty)
        self._settings = dict(settings)
        self._name = scenario
        self._next_trial = 0
        self._trial = None
        self._done = False
        self._detector = detector
        first = self.scenario.begin_trial(0, detector=detector)
        options = first.search["options"]
        first = None
        rows, cols, depth = options["initial_rows"], options["initial_cols"], options["max_depth"]
        # At most every region of the quadtree down to MAXDEPTH is open at once.
        self.max_regions = rows * cols * (4 ** depth - 1) // 3
        side = options["workspace"]["side"]
        self.width, self.height = self.scenario.image_size
        self.action_space = spaces.discrete(self.max_regions + 2)
        self.FOUND = self.max_regions
        self.ABSENT = self.max_regions + 1
        self.observation_space = spaces.dict_space({
            "regions": spaces.box(-side, side, (self.max_regions, len(REGION_COLUMNS)), "float64"),
            "region_ids": spaces.box(-(2 ** 31), 2 ** 31 - 1, (self.max_regions,), "int64"),
            "mask": spaces.multi_binary(self.max_regions),
            "posterior": spaces.box(0.0, 1.0, (), "float64"),
            "rgb": spaces.box(0, 255, (self.height, self.width, 3), "uint8"),
            "depth": spaces.box(0.0, math.inf, (self.height, self.width), "float32"),
        })

    # -- the Gymnasium API ---------------------------------------------------------------
    def reset(self, seed=None, options=None):
        """Starts the next trial (or options["trial"]); seed sets the scenario's seed and starts at trial 0."""
        options = options or {}
        if seed is not None:
            self.scenario = Scenario.load(self._name, **{**self._settings, "seed": int(seed)})
            self._next_trial = 0
        index = int(options.get("trial", self._next_trial))
        if not 0 <= index < self.scenario.trials:
            raise ValueError(f"GreenBoxSearchEnv.reset: trial {index} is not one of the scenario's {self.scenario.trials} trials")
        self._next_trial = index + 1
        self._trial = None
        self._trial = self.scenario.begin_trial(index, detector=self._detector)
        self._snapshots = 0
        self._done = self._trial.done
        obs = self._observation()
        info = {"trial": index, "seed": self.scenario.seed}
        if self._done:  # the trial's world could not be laid out
            info.update(self._final())
        return obs, info

    def step(self, action):
        if self._done:
            raise RuntimeError("GreenBoxSearchEnv.step: the episode has ended; call reset()")
        if self._trial is None:
            raise RuntimeError("GreenBoxSearchEnv.step: call reset() first")
        self._trial.act(self._action(action))
        search = self._trial.search
        snapshots = search["result"]["snapshots"]
        reward = -float(snapshots - self._snapshots)
        self._snapshots = snapshots
        obs = self._observation(search)
        info = {"look": search["last_look"], "snapshots": snapshots}
        terminated = self._trial.done
        if terminated:
            self._done = True
            final = self._final()
            info.update(final)
            reward += self.success_reward if final["success"] else -self.failure_penalty
        return obs, reward, terminated, False, info

    def close(self):
        self._trial = None

    # -- helpers ---------------------------------------------------------------------------
    def open_regions(self):
        """The open regions (seeksim.Region), in the observation's row order."""
        return self._trial.search["open"] if self._trial is not None and not self._done else []

    def frame(self):
        """The latest look's snapshot (a seeksim.Frame without labels), or None."""
        return self._trial.frame if self._trial is not None and not self._done else None

    def _action(self, action):
        if isinstance(action, str):
            return action
        a = int(action)
        if a == self.FOUND:
            return "found"
        if a == self.ABSENT:
            return "absent"
        return a

    def _observation(self, search=None):
        regions = np.zeros((self.max_regions, len(REGION_COLUMNS)))
        ids = np.zeros(self.max_regions, dtype=np.int64)
        mask = np.zeros(self.max_regions, dtype=np.int8)
        posterior = 0.0
        if self._trial is not None and not self._trial.done:
            search = search or self._trial.search
            for i, r in enumerate(search["open"]):
                regions[i] = (r.centre[0], r.centre[1], r.half[0], r.half[1], r.depth, r.probability)
                ids[i] = r.id
                mask[i] = 1
        if search is not None and search["last_look"] is not None:
            posterior = search["last_look"]["posterior"]
        obs = {"regions": regions, "region_ids": ids, "mask": mask, "posterior": np.float64(posterior)}
        # The view just taken (read-only arrays over the snapshot's memory); zeros before the first
        # look and where the look captured nothing.
        frame = self._trial.frame if self._trial is not None and not self._trial.done else None
        obs["rgb"] = frame.rgb if frame is not None else np.zeros((self.height, self.width, 3), dtype=np.uint8)
        # NaN where the camera measures no depth (the ST12's colour camera measures none).
        if frame is not None and frame.has_depth:
            obs["depth"] = frame.depth
        else:
            obs["depth"] = np.full((self.height, self.width), np.nan, dtype=np.float32)
        return obs

    def _final(self):
        record = self._trial.finish()
        record["success"] = bool(record["success"])
        self._trial = None
        return record


def likeliest(obs):
    """Best-first's choice in an observation: the open region of highest priority, the first opened
    (lowest id) among equals."""
    best = None
    for i in range(int(obs["mask"].sum())):
        p, rid = obs["regions"][i, 5], obs["region_ids"][i]
        if best is None or p > best[0] or (p == best[0] and rid < best[1]):
            best = (p, rid, i)
    return best[2]


__all__ = ["GreenBoxSearchEnv", "likeliest", "REGION_COLUMNS"]
