"""bifurc.stream: labelled frames from fresh anatomies, deterministic per seed, shardable."""

import _thread
import importlib.util
import threading
import time

import numpy as np
import pytest

from conftest import DEFAULT

# Small, fast anatomies: a 20 mm sweep on a 64 x 64 grid.
FAST = {"scan.length_mm": 20, "probe.image_width_px": 64, "probe.image_height_px": 64,
        "probe.num_scanlines": 64, "probe.samples_per_line": 128}
PARAMS = {"probe.depth_mm": "uniform(40,60)", "ultrasound.realism.enabled": "choice(true,false)"}


def stream(bifurc, **kw):
    args = dict(set=FAST, params=PARAMS, seed=100, count=3, frames_per_anatomy=4)
    args.update(kw)
    return bifurc.stream(DEFAULT, **args)


def collect(s):
    return [dict(f) for f in s]


@pytest.fixture(scope="module")
def frames(bifurc):
    return collect(stream(bifurc, threads=2))


def test_frames_have_the_documented_shapes_and_values(bifurc, frames):
    assert len(frames) == 3 * 4
    assert [f["seed"] for f in frames] == [100] * 4 + [101] * 4 + [102] * 4
    assert [f["frame"] for f in frames] == [0, 1, 2, 3] * 3
    for f in frames:
        assert f["image"].dtype == np.uint8 and f["image"].shape == (64, 64)
        assert f["mask"].dtype == np.uint8 and set(np.unique(f["mask"])) <= {0, 1}
        assert f["labels"].dtype == np.uint16 and f["labels"].shape == (64, 64)
        # segmentation.classes = vessels: the mask is every labelled vessel.
        assert np.array_equal(f["mask"] == 1, f["labels"] != 0)
        assert f["pose"].shape == (4, 4) and np.allclose(f["pose"][3], [0, 0, 0, 1])
    assert any(f["mask"].any() for f in frames)


def test_the_same_seeds_give_the_same_frames_whatever_the_threads(bifurc, frames):
    again = collect(stream(bifurc, threads=1, prefetch=1))
    assert len(again) == len(frames)
    for a, b in zip(frames, again):
        assert a["seed"] == b["seed"] and np.array_equal(a["image"], b["image"])
        assert np.array_equal(a["labels"], b["labels"])
    # An anatomy is a function of its seed: a stream starting at 101 has the same anatomy 101.
    later = collect(stream(bifurc, seed=101, count=1, threads=1))
    assert all(np.array_equal(a["image"], b["image"]) for a, b in zip(frames[4:8], later))
    # Different seeds, different anatomies.
    assert not np.array_equal(frames[0]["image"], frames[4]["image"])


def test_anatomy_stacks_are_writable_views_that_outlive_the_stream(bifurc):
    s = stream(bifurc, count=1, threads=1)
    native = s._native(s.seed, s.seed_step, 1)
    d = native.next_anatomy()
    native.close()
    del native
    images, masks, labels = d["images"], d["masks"], d["labels"]
    del d
    for a, dtype in ((images, np.uint8), (masks, np.uint8), (labels, np.uint16)):
        assert a.shape == (4, 64, 64) and a.dtype == dtype and a.flags.c_contiguous
        assert not a.flags.owndata and a.flags.writeable  # the anatomy's block, no copy
    again = collect(stream(bifurc, count=1, threads=1))
    assert all(np.array_equal(images[k], f["image"]) and np.array_equal(labels[k], f["labels"])
               and np.array_equal(masks[k], f["mask"]) for k, f in enumerate(again))
    images[0, 0, 0] ^= 1  # writable: the memory is this array's alone
    assert not np.array_equal(images[0], again[0]["image"])


def test_drawn_keys_follow_their_distributions(bifurc):
    s = stream(bifurc)
    anatomies = list(s.anatomies())
    for a in anatomies:
        drawn = dict(o.split("=", 1) for o in a["overrides"])
        assert 40 <= float(drawn["probe.depth_mm"]) <= 60
        assert drawn["ultrasound.realism.enabled"] in ("true", "false")
        assert f"  depth_mm: {drawn['probe.depth_mm']}\n" in s.scenario_yaml(a["seed"])
    assert len({a["overrides"][0] for a in anatomies}) == 3


def test_each_anatomy_carries_the_ground_truth_of_its_run(bifurc, tmp_path):
    s = stream(bifurc, count=1, threads=1)
    (a,) = list(s.anatomies())
    truth = a["ground_truth"]
    assert truth["seed"] == 100 and truth["frames"] == 4
    assert truth["bifurcations"], "the default anatomy has a bifurcation"
    path = tmp_path / "anatomy.yaml"
    path.write_text(s.scenario_yaml(100))
    assert truth == bifurc.run(str(path)).ground_truth


def test_bad_keys_and_specs_raise_at_once(bifurc):
    with pytest.raises(bifurc.UnknownKeyError):
        bifurc.stream(DEFAULT, params={"probe.nope": "uniform(1,2)"}, count=1)
    with pytest.raises(bifurc.InputError, match="probe.depth_mm"):
        bifurc.stream(DEFAULT, params={"probe.depth_mm": "uniform(1"}, count=1)


def test_shards_hold_disjoint_seeds_that_cover_the_stream(bifurc):
    from bifurc.data import shard_range
    for count in (0, 1, 7, 10):
        for n in (1, 2, 3):
            seeds = []
            for k in range(n):
                first, step, c = shard_range(1000, 3, count, k, n)
                seeds.append([first + i * step for i in range(c)])
            flat = sorted(x for part in seeds for x in part)
            assert flat == [1000 + 3 * i for i in range(count)]
            assert len(flat) == len(set(flat))
    s = stream(bifurc, count=5)
    parts = [s.shard(k, 2).seeds() for k in range(2)]
    assert parts == [[100, 102, 104], [101, 103]]


@pytest.mark.skipif(importlib.util.find_spec("torch") is None, reason="python3-torch is not installed")
def test_a_dataloader_with_two_workers_yields_disjoint_seeds(bifurc):
    import torch
    import bifurc.torchdata
    s = stream(bifurc, count=4, frames_per_anatomy=2)
    loader = torch.utils.data.DataLoader(bifurc.torchdata.StreamDataset(s), batch_size=2, num_workers=2)
    seeds_by_worker = {}
    for batch in loader:
        assert batch["image"].shape == (2, 1, 64, 64) and batch["image"].dtype == torch.float32
        assert float(batch["image"].max()) <= 1.0
        for w, seed in zip(batch["worker"], batch["seed"]):
            seeds_by_worker.setdefault(int(w), set()).add(int(seed))
    assert seeds_by_worker == {0: {100, 102}, 1: {101, 103}}


def test_keyboard_interrupt_stops_waiting_and_cancels_the_producers(bifurc):
    # Long anatomies (400 frames each), unbounded: nothing is ready within the 0.3 s.
    s = bifurc.stream(DEFAULT, seed=1, frames_per_anatomy=400, threads=1)
    it = s.anatomies()
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.monotonic()
    timer.start()
    # The interrupt leaves the generator, which closes its C++ stream: the running simulation
    # stops before its next frame (a mesh being built is finished first) and is joined.
    with pytest.raises(KeyboardInterrupt):
        next(it)
    timer.cancel()
    assert time.monotonic() - t0 < 4.0
    with pytest.raises(StopIteration):
        next(it)
