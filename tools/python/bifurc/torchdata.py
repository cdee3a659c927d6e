"""A PyTorch IterableDataset over a bifurc.Stream (docs/python.md, "Training stream").

    import torch, bifurc, bifurc.torchdata
    s = bifurc.stream("scenarios/default.yaml", seed=1000, count=64)
    loader = torch.utils.data.DataLoader(bifurc.torchdata.StreamDataset(s), batch_size=16, num_workers=2)

Each DataLoader worker iterates its own shard of the stream (Stream.shard(worker id, workers):
disjoint seeds, together the stream's), so no anatomy is simulated twice. Items are dicts of
tensors: image (float32 1 x H x W in [0, 1]), mask (float32 1 x H x W, 0/1), seed, frame,
worker (the DataLoader worker that simulated it).
Importing this module imports torch (Debian's python3-torch); `import bifurc` does not.
"""

import torch
from torch.utils.data import IterableDataset, get_worker_info

__all__ = ["StreamDataset"]


class StreamDataset(IterableDataset):
    """The frames of `stream` (a bifurc.Stream), sharded over the DataLoader's workers.
    threads: C++ producer threads per worker (default 1 with workers, else the stream's)."""

    def __init__(self, stream, threads=None):
        super().__init__()
        self.stream = stream
        self.threads = threads

    def _part(self):
        info = get_worker_info()
        s = self.stream if info is None else self.stream.shard(info.id, info.num_workers)
        if self.threads is not None or info is not None:
            s = s.shard(0, 1)  # a copy
            s.threads = self.threads if self.threads is not None else 1
        return s

    def __iter__(self):
        info = get_worker_info()
        worker = 0 if info is None else info.id
        for f in self._part():
            yield {"image": torch.from_numpy(f["image"]).unsqueeze(0).float().div_(255.0),
                   "mask": torch.from_numpy(f["mask"]).unsqueeze(0).float(),
                   "seed": f["seed"], "frame": f["frame"], "worker": worker}
