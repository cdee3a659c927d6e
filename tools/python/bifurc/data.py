"""The training stream (docs/python.md, "Training stream"): labelled frames from fresh anatomies.

    for f in bifurc.stream("scenarios/default.yaml", params={"phantom.human.artery_radius_mm": "uniform(3,4)"},
                           seed=1000, count=50):
        f["image"], f["mask"]     # uint8 H x W B-mode, uint8 H x W 0/1 vessel mask

A stream is a list of anatomies by scenario seed: seed, seed + seed_step, ... (`count` of them,
or unbounded). The anatomy with seed S is the base scenario with `set`, then the randomised
keys `params` (KEY -> SPEC, the distributions of `bifurc sweep --random`: uniform(A,B),
loguniform(A,B), randint(A,B), choice(V1,V2,...), or a grid spec taken as a choice) drawn as a
function of (key_seed, S) only, then seed=S, then a straight sweep's frame rate set so that it
gives frames_per_anatomy frames. Its frames are therefore the same whichever process, thread,
shard or prefetch depth simulates them, and iterating a Stream twice gives the same frames.

Sharding (DataLoader workers, machines): shard(k, n) keeps every n-th anatomy from the k-th,
so that n shards hold disjoint seeds and together the stream's. `bifurc.torchdata.StreamDataset`
(imports torch) does it per DataLoader worker.
"""

from . import _bifurc

__all__ = ["Stream", "stream", "shard_range"]


def shard_range(seed, seed_step, count, index, num_shards):
    """The (seed, seed_step, count) of shard `index` of `num_shards` of a stream: its anatomies
    index, index + num_shards, ... of the stream's. count None: unbounded."""
    if num_shards < 1 or not 0 <= index < num_shards:
        raise ValueError(f"shard: index must be in 0..{num_shards - 1} (got {index} of {num_shards})")
    first = seed + index * seed_step
    step = seed_step * num_shards
    if count is None:
        return first, step, None
    return first, step, max(0, (count - index + num_shards - 1) // num_shards)


class Stream:
    """An iterable of labelled frames (see the module's doc). Each iteration starts a fresh
    C++ producer (`threads` background threads, `prefetch` anatomies ahead) and yields dicts:

      image   uint8 H x W   B-mode on the segmentation grid (row 0 at the skin)
      mask    uint8 H x W   exact vessel mask for segmentation.classes: 1 vessel, 0 not
      labels  uint16 H x W  exact label ids (0 background, else the vessel's id)
      seed    int           the anatomy's scenario seed
      frame   int           frame index in its sweep (0..frames_per_anatomy-1)
      time_s  float         frame time in the sweep (s)
      pose    float64 4 x 4 true image-plane pose X_WI (metres)

    The arrays of one frame are views of its anatomy's arrays (anatomies() yields those: N x H x
    W stacks and the drawn overrides); copy one to keep it past the stream.
    """

    def __init__(self, base, *, set=None, params=None, seed=1, seed_step=1, count=None,
                 frames_per_anatomy=100, key_seed=1, threads=0, prefetch=0, skip_invalid=False):
        from . import scenario, Scenario
        self.base = base if isinstance(base, Scenario) and set is None else scenario(base, set)
        if isinstance(params, dict):
            self.params = [f"{k}={v}" for k, v in params.items()]
        else:
            self.params = list(params or [])
        self.seed, self.seed_step, self.count = int(seed), int(seed_step), count
        self.frames_per_anatomy, self.key_seed = int(frames_per_anatomy), int(key_seed)
        self.threads, self.prefetch, self.skip_invalid = int(threads), int(prefetch), bool(skip_invalid)
        # Checks the keys and specs now (the first anatomy's scenario), not in the first next().
        self._native(self.seed, self.seed_step, 0).close()

    def _native(self, seed, step, count):
        return _bifurc._Stream(self.base, self.params, self.key_seed, seed, step,
                               -1 if count is None else int(count), self.frames_per_anatomy, self.threads,
                               self.prefetch, self.skip_invalid)

    def shard(self, index, num_shards):
        """The index-th of num_shards disjoint parts of this stream (a new Stream)."""
        seed, step, count = shard_range(self.seed, self.seed_step, self.count, index, num_shards)
        s = object.__new__(Stream)
        s.__dict__.update(self.__dict__)
        s.seed, s.seed_step, s.count = seed, step, count
        return s

    def seeds(self, limit=None):
        """The anatomies' seeds in order (the first `limit` of an unbounded stream)."""
        n = self.count if self.count is not None else limit
        if n is None:
            raise ValueError("seeds: an unbounded stream needs a limit")
        return [self.seed + i * self.seed_step for i in range(n)]

    def scenario_yaml(self, seed):
        """The resolved scenario of the anatomy with this seed (drawn keys included)."""
        native = self._native(seed, 1, 0)
        try:
            return native.scenario_yaml(seed)
        finally:
            native.close()

    def anatomies(self):
        """Yields one dict per anatomy: images, masks, labels (N x H x W), frame, time_s (N),
        poses_true (N x 4 x 4), seed, overrides (the drawn KEY=VALUE), classes, artery_ids,
        pixel_spacing_mm, ground_truth (the dict of the run's ground_truth.json: bifurcations,
        carinas, insertion ranges in W, mm); or, with skip_invalid, {"seed", "skipped": True, "reason"} for an
        anatomy whose drawn keys are impossible."""
        native = self._native(self.seed, self.seed_step, self.count)
        try:
            while True:
                try:
                    a = native.next_anatomy()
                except StopIteration:
                    return
                yield a
        finally:
            native.close()

    def __iter__(self):
        for a in self.anatomies():
            if a["skipped"]:
                continue
            images, masks, labels, poses = a["images"], a["masks"], a["labels"], a["poses_true"]
            frames, times, seed = a["frame"], a["time_s"], a["seed"]
            for k in range(images.shape[0]):
                yield {"image": images[k], "mask": masks[k], "labels": labels[k], "seed": seed,
                       "frame": int(frames[k]), "time_s": float(times[k]), "pose": poses[k]}

    def __repr__(self):
        return (f"<bifurc.Stream seeds {self.seed}+{self.seed_step}k, count={self.count}, "
                f"{self.frames_per_anatomy} frames per anatomy, params={self.params}>")


def stream(base, **kwargs):
    """A Stream over `base` (a scenario file, dict or Scenario); keyword arguments as Stream's."""
    return Stream(base, **kwargs)
