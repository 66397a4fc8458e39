"""Environments with the Gymnasium API over seeksim's closed loop (reset, step, action_space,
observation_space), without depending on Gymnasium."""

import math

import numpy as np

from seeksim import spaces
from seeksim._seeksim import Scenario

# Columns of the "regions" observation, one row per open region.
REGION_COLUMNS = ("x", "y", "half_x", "half_y", "depth", "probability")


class _TrialEnv:
    """What both environments share: a scenario of one kind, a trial an episode (laid out from the
    scenario's seed and its index alone), reset's rules, and the reward at the end."""

    metadata = {"render_modes": []}
    KIND = None

    def __init__(self, scenario, success_reward, failure_penalty, settings):
        self.scenario = Scenario.load(scenario, **settings)
        if self.scenario.kind != self.KIND:
            raise ValueError(f"{type(self).__name__}: scenario {scenario!r} is of kind {self.scenario.kind}, not {self.KIND}")
        self.success_reward = float(success_reward)
        self.failure_penalty = float(failure_penalty)
        self._settings = dict(settings)
        self._name = scenario
        self._next_trial = 0
        self._trial = None
        self._done = False
        self.width, self.height = self.scenario.image_size

    def reset(self, seed=None, options=None):
        """Starts the next trial (or options["trial"]); seed sets the scenario's seed and starts at trial 0."""
        options = options or {}
        if seed is not None:
            self.scenario = Scenario.load(self._name, **{**self._settings, "seed": int(seed)})
            self._next_trial = 0
        index = int(options.get("trial", self._next_trial))
        if not 0 <= index < self.scenario.trials:
            raise ValueError(f"{type(self).__name__}.reset: trial {index} is not one of the scenario's {self.scenario.trials} trials")
        self._next_trial = index + 1
        self._trial = None
        self._begin(index)
        self._done = self._trial.done
        obs = self._observation()
        info = {"trial": index, "seed": self.scenario.seed}
        if self._done:  # the trial's world could not be laid out
            info.update(self._final())
        return obs, info

    def close(self):
        self._trial = None

    def _check_step(self):
        if self._done:
            raise RuntimeError(f"{type(self).__name__}.step: the episode has ended; call reset()")
        if self._trial is None:
            raise RuntimeError(f"{type(self).__name__}.step: call reset() first")

    def _end(self, info, reward):
        """The episode's end: the trial's record into info, and the reward with the outcome's."""
        self._done = True
        final = self._final()
        info.update(final)
        return reward + (self.success_reward if final["success"] else -self.failure_penalty)

    def _final(self):
        record = self._trial.finish()
        record["success"] = bool(record["success"])
        self._trial = None
        return record


class GreenBoxSearchEnv(_TrialEnv):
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

    KIND = "green_box"

    def __init__(self, scenario="st12_green_box", success_reward=100.0, failure_penalty=100.0, detector=None, **settings):
        super().__init__(scenario, success_reward, failure_penalty, settings)
        self._detector = detector
        options = self.scenario.search_options
        rows, cols, depth = options["initial_rows"], options["initial_cols"], options["max_depth"]
        # At most every region of the quadtree down to MAXDEPTH is open at once.
        self.max_regions = rows * cols * (4 ** depth - 1) // 3
        side = options["workspace"]["side"]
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

    # -- the Gymnasium API (reset: _TrialEnv's) ----------------------------------------------
    def _begin(self, index):
        self._trial = self.scenario.begin_trial(index, detector=self._detector)
        self._snapshots = 0

    def step(self, action):
        self._check_step()
        self._trial.act(self._action(action))
        search = self._trial.search
        snapshots = search["result"]["snapshots"]
        reward = -float(snapshots - self._snapshots)
        self._snapshots = snapshots
        obs = self._observation(search)
        info = {"look": search["last_look"], "snapshots": snapshots}
        terminated = self._trial.done
        if terminated:
            reward = self._end(info, reward)
        return obs, reward, terminated, False, info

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

class ActiveViewEnv(_TrialEnv):
    """Seed 000's detection from more than one view: the Baxter chooses its wrist camera's next view
    until the graph detector finds the target.

    Each episode is one trial of a detection scenario (drawer_detection, pointing_hand_detection):
    trial i is laid out from the scenario's seed and i alone, as `seeksim run` lays it out. An action
    is a view, six numbers: the eye and the point it looks at (base frame, m). The words 'home' (a
    view drawn near the arm's home view, as every trial's first), 'stop' (declare what the last
    scored view found) and an int k (the k-th eye of the planned next view, toward its look point)
    are actions too. A view the arm cannot reach, or too close for the sensor, takes no view and
    costs nothing. Every view taken is rendered, put through the sensor model and the scenario's
    faults, and the graph detector runs on it; after a view that finds nothing, the view's partial
    scene graph proposes the next view (planner/next_view.h), which the observation carries.

    The episode terminates when a view finds a target or at 'stop', and is truncated when the
    scenario's views are spent or after max_steps actions. The reward is -1 a view taken (lost ones
    included) and, when the episode ends, +success_reward for a success (the target found within
    5 cm, or nothing reported where it is absent) or -failure_penalty otherwise. Ground truth
    reaches `info` only when the episode ends.
    """

    KIND = "detection"
    # Eyes and look points lie within this many metres of the Baxter's base.
    REACH = 5.0

    def __init__(self, scenario="drawer_detection", success_reward=100.0, failure_penalty=100.0, max_steps=None, **settings):
        super().__init__(scenario, success_reward, failure_penalty, settings)
        probe = self.scenario.begin_trial(0)
        self.max_plan_eyes = probe.max_plan_eyes
        # As many actions as a trial may draw home views: enough for every view, unreachable ones included.
        self.max_steps = int(max_steps) if max_steps is not None else probe.home_draws_left
        probe = None
        r = self.REACH
        self.action_space = spaces.box(-r, r, (6,), "float64")
        self.observation_space = spaces.dict_space({
            "rgb": spaces.box(0, 255, (self.height, self.width, 3), "uint8"),
            "depth": spaces.box(0.0, math.inf, (self.height, self.width), "float32"),
            "eye": spaces.box(-r, r, (3,), "float64"),
            "look": spaces.box(-r, r, (3,), "float64"),
            "home_look": spaces.box(-r, r, (3,), "float64"),
            "detections": spaces.box(0, 2 ** 31 - 1, (), "int64"),
            "views_left": spaces.box(0, 2 ** 31 - 1, (), "int64"),
            "plan_look": spaces.box(-r, r, (3,), "float64"),
            "plan_eyes": spaces.box(-r, r, (self.max_plan_eyes, 3), "float64"),
            "plan_mask": spaces.multi_binary(self.max_plan_eyes),
            "plan_score": spaces.box(0.0, 1.0, (), "float64"),
        })

    # -- the Gymnasium API (reset: _TrialEnv's) ----------------------------------------------
    def _begin(self, index):
        self._trial = self.scenario.begin_trial(index)
        self._steps = 0
        self._views = 0
        self._last = self._trial.last

    def step(self, action):
        self._check_step()
        result = self._trial.act(self._action(action))
        self._steps += 1
        self._last = self._trial.last
        reward = -float(self._last["views"] - self._views)
        self._views = self._last["views"]
        obs = self._observation()
        info = {"result": result, "views": self._views, "detections": self._last["detections"],
                "next_view": self._last["next_view"]}
        terminated = truncated = False
        if self._trial.done:
            stopped = isinstance(action, str) and action == "stop"
            terminated = self._last["views_left"] > 0 or bool(self._last["detections"]) or stopped
            truncated = not terminated
        elif self._steps >= self.max_steps:
            self._trial.note(f"ActiveViewEnv: truncated after {self._steps} actions")
            self._trial.act("stop")
            truncated = True
        if terminated or truncated:
            reward = self._end(info, reward)
        return obs, reward, terminated, truncated, info

    # -- helpers ---------------------------------------------------------------------------
    def next_view(self):
        """Where the latest scored view's scene graph points (look, eyes, surface, score), or None."""
        return self._last["next_view"] if self._trial is not None and not self._done else None

    def frame(self):
        """The latest view's frame (a seeksim.Frame without labels), or None."""
        return self._trial.frame if self._trial is not None and not self._done else None

    def _action(self, action):
        if isinstance(action, str):
            return action
        if isinstance(action, (int, np.integer)) and not isinstance(action, bool):
            plan = self._last["next_view"]
            k = int(action)
            if plan is None:
                raise ValueError(f"ActiveViewEnv.step: action {k} names a planned eye, but no next view is planned")
            if not 0 <= k < len(plan["eyes"]):
                raise ValueError(f"ActiveViewEnv.step: the next view has {len(plan['eyes'])} eyes; {k} is not one")
            return (plan["eyes"][k], plan["look"])
        return np.asarray(action, dtype=np.float64).reshape(-1)

    def _observation(self):
        last = self._last
        obs = {
            "eye": np.asarray(last.get("eye", (0.0, 0.0, 0.0)), dtype=np.float64),
            "look": np.asarray(last.get("look", (0.0, 0.0, 0.0)), dtype=np.float64),
            "home_look": np.asarray(self._trial.home_look if self._trial is not None else (0.0, 0.0, 0.0), dtype=np.float64),
            "detections": np.int64(len(last["detections"])),
            "views_left": np.int64(last["views_left"]),
        }
        eyes = np.zeros((self.max_plan_eyes, 3))
        mask = np.zeros(self.max_plan_eyes, dtype=np.int8)
        plan = last["next_view"]
        if plan is not None:
            for i, e in enumerate(plan["eyes"]):
                eyes[i] = e
                mask[i] = 1
        obs["plan_look"] = np.asarray(plan["look"] if plan is not None else (0.0, 0.0, 0.0), dtype=np.float64)
        obs["plan_eyes"] = eyes
        obs["plan_mask"] = mask
        obs["plan_score"] = np.float64(plan["score"] if plan is not None else 0.0)
        # The view just taken (read-only arrays over its frame's memory); zeros and NaN depth before the
        # first view and where the frame was dropped.
        frame = self._trial.frame if self._trial is not None else None
        obs["rgb"] = frame.rgb if frame is not None else np.zeros((self.height, self.width, 3), dtype=np.uint8)
        obs["depth"] = frame.depth if frame is not None else np.full((self.height, self.width), np.nan, dtype=np.float32)
        return obs

class SecondLook:
    """Seed 000's own policy over ActiveViewEnv, as `seeksim run` plays a detection scenario with
    second_look on: home views until one is scored (a lost or unreachable one is drawn again), then
    the planned next view from its first reachable eye (after a lost one, the same plan again from
    its first eye), and a stop when nothing is planned or no planned eye is reachable. Call it with
    each observation and info (reset's first); it returns the next action."""

    def __init__(self):
        self._scored = False
        self._eye = 0

    def __call__(self, obs, info):
        result = info.get("result")
        if result is None:  # reset's info: a new episode
            self._scored = False
        if result == "scored":
            self._scored = True
        if not self._scored:
            return "home"
        eyes = int(obs["plan_mask"].sum())
        self._eye = self._eye + 1 if result == "unreachable" else 0
        if eyes == 0 or self._eye >= eyes:
            return "stop"
        return self._eye


def likeliest(obs):
    """Best-first's choice in an observation: the open region of highest priority, the first opened
    (lowest id) among equals."""
    best = None
    for i in range(int(obs["mask"].sum())):
        p, rid = obs["regions"][i, 5], obs["region_ids"][i]
        if best is None or p > best[0] or (p == best[0] and rid < best[1]):
            best = (p, rid, i)
    return best[2]


__all__ = ["ActiveViewEnv", "GreenBoxSearchEnv", "SecondLook", "likeliest", "REGION_COLUMNS"]
