#!/usr/bin/python3
"""Train the `learned` segmentation backend's U-Net on a `bifurc dataset` folder, on the CPU.

    python3 tools/train_segmentation.py DATA --out MODEL.onnx [--epochs N] [--size S] [--base C]
    python3 tools/train_segmentation.py --stream SCENARIO --train-seeds A..B --val-seeds C..D
        [--param KEY=SPEC]... [--set KEY=VALUE]... [--frames-per-anatomy N] --out MODEL.onnx

With --stream the frames come from the Python module's training stream (docs/python.md,
PYTHONPATH=build/python) instead of files: fresh anatomies of SCENARIO with seeds A..B (train)
and C..D (val, also the held-out set unless --test-seeds), the keys of --param drawn per
anatomy (the distributions of `bifurc sweep --random`), simulated in memory.

DATA is what `bifurc dataset` writes (manifest.csv: image, mask, anatomy, preset, split, ...).
The network is a plain U-Net sized for a CPU (docs/segmentation.md, "learned"): `--levels`
poolings, `--base` channels at full resolution doubling per level (capped at 8 x base), batch
norm, ReLU, nearest upsampling; trained with the soft Dice loss (the paper's loss) and Adam on
the `train` split, the `val` split scored after every epoch (the best epoch is kept), and the
`test` split (or val, when there is no test) scored per anatomy at the end. Frames are resized
to --size x --size (area interpolation), scaled to [0, 1]; augmentation: left-right flips and
a gain jitter. Seeded: the same data, options and torch build give the same model.

Writes MODEL.onnx (input `bmode` 1x1xSxS float in [0, 1], output `vessel_probability`
1x1xSxS, the sigmoid inside: the contract of pipeline/segmentation/learned_model.h) and MODEL.json (the
command, the data, per-epoch losses, held-out IoU per anatomy and per preset, times).

Needs Debian's python3-torch, python3-numpy and python3-pil (tools/setup.sh installs them).
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import time

import numpy as np

try:
    import torch
    import torch.nn as nn
    import torch.nn.functional as F
except ImportError:  # pragma: no cover
    sys.exit("train_segmentation.py: python3-torch is missing (apt-get install python3-torch)")
from PIL import Image


# --- data ---------------------------------------------------------------------------------

def load_split(root, rows, size):
    """Images and masks of manifest rows as uint8 arrays N x size x size."""
    n = len(rows)
    images = np.zeros((n, size, size), np.uint8)
    masks = np.zeros((n, size, size), np.uint8)
    for i, r in enumerate(rows):
        im = Image.open(os.path.join(root, r["image"])).convert("L")
        mk = Image.open(os.path.join(root, r["mask"])).convert("L")
        if im.size != (size, size):
            im = im.resize((size, size), Image.BOX)
            mk = mk.resize((size, size), Image.BOX)  # area fraction, thresholded below
        images[i] = np.asarray(im)
        masks[i] = (np.asarray(mk) >= 128).astype(np.uint8)
    return images, masks


def parse_seeds(text):
    """A..B (inclusive) as a list of ints."""
    try:
        a, b = (int(x) for x in text.split(".."))
    except ValueError:
        sys.exit(f"train_segmentation.py: seeds {text!r}: must be A..B")
    if b < a:
        sys.exit(f"train_segmentation.py: seeds {text!r}: B must be >= A")
    return list(range(a, b + 1))


def stream_split(a, seeds_text):
    """Frames of the anatomies with seeds A..B from the training stream, as load_split returns
    them, with manifest-like rows (anatomy, preset) for the per-anatomy scores."""
    if not seeds_text:
        return np.zeros((0, a.size, a.size), np.uint8), np.zeros((0, a.size, a.size), np.uint8), []
    try:
        import bifurc
    except ImportError:
        sys.exit("train_segmentation.py: --stream needs the bifurc module (PYTHONPATH=build/python; docs/python.md)")
    seeds = parse_seeds(seeds_text)
    base = bifurc.scenario(a.stream, set=a.set)
    base_preset = base.to_dict()["phantom"]["preset"]
    s = bifurc.stream(base, params=a.param, seed=seeds[0], count=len(seeds),
                      frames_per_anatomy=a.frames_per_anatomy)
    images, masks, rows = [], [], []
    for anat in s.anatomies():
        x, y = anat["images"], anat["masks"]
        if x.shape[1:] != (a.size, a.size):
            from PIL import Image
            x = np.stack([np.asarray(Image.fromarray(f).resize((a.size, a.size), Image.BOX)) for f in x])
            y = np.stack([np.asarray(Image.fromarray(f * 255).resize((a.size, a.size), Image.BOX)) >= 128
                          for f in y]).astype(np.uint8)
        drawn = dict(o.split("=", 1) for o in anat["overrides"])
        preset = drawn.get("phantom.preset", base_preset)
        images.append(x)
        masks.append(y)
        rows += [{"anatomy": f"seed{anat['seed']}", "preset": preset}] * len(x)
    return np.concatenate(images), np.concatenate(masks), rows


def read_manifest(root):
    path = os.path.join(root, "manifest.csv")
    if not os.path.exists(path):
        sys.exit(f"train_segmentation.py: {path}: cannot open file (make DATA with `bifurc dataset`)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for key in ("image", "mask", "anatomy", "preset", "split"):
        if rows and key not in rows[0]:
            sys.exit(f"train_segmentation.py: {path}: no column '{key}'")
    return rows


# --- the network --------------------------------------------------------------------------

def block(cin, cout):
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, padding=1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True),
        nn.Conv2d(cout, cout, 3, padding=1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class UNet(nn.Module):
    """U-Net: `levels` max-poolings, `base` channels doubling per level up to 8 x base."""

    def __init__(self, base=8, levels=4):
        super().__init__()
        ch = [min(base * 2 ** i, base * 8) for i in range(levels + 1)]
        self.down = nn.ModuleList([block(1, ch[0])] + [block(ch[i - 1], ch[i]) for i in range(1, levels + 1)])
        self.up = nn.ModuleList([block(ch[i + 1] + ch[i], ch[i]) for i in reversed(range(levels))])
        self.head = nn.Conv2d(ch[0], 1, 1)

    def logits(self, x):
        skips = []
        for i, d in enumerate(self.down):
            x = d(x if i == 0 else F.max_pool2d(x, 2))
            skips.append(x)
        skips.pop()
        for u in self.up:
            x = F.interpolate(x, scale_factor=2, mode="nearest")
            x = u(torch.cat([x, skips.pop()], dim=1))
        return self.head(x)

    def forward(self, x):
        return torch.sigmoid(self.logits(x))


def dice_loss(logits, target, eps=1.0):
    """Soft Dice loss over the batch (the paper's loss)."""
    p = torch.sigmoid(logits)
    inter = (p * target).sum()
    return 1 - (2 * inter + eps) / (p.sum() + target.sum() + eps)


def iou_per_frame(pred, target):
    """IoU per frame of binary arrays N x H x W; a frame empty in both counts as 1 (as the C++)."""
    inter = np.logical_and(pred, target).sum(axis=(1, 2))
    union = np.logical_or(pred, target).sum(axis=(1, 2))
    return np.where(union == 0, 1.0, inter / np.maximum(union, 1))


def predict(model, images, threshold, batch=16):
    model.eval()
    out = []
    with torch.no_grad():
        for i in range(0, len(images), batch):
            x = torch.from_numpy(images[i:i + batch]).float().div_(255).unsqueeze(1)
            out.append((model(x)[:, 0] > threshold).numpy())
    return np.concatenate(out) if out else np.zeros((0,) + images.shape[1:], bool)


# --- progress -----------------------------------------------------------------------------

class Progress:
    """One status line on stderr: a bar, step, loss, last validation IoU, elapsed time."""

    def __init__(self, total, quiet):
        self.total, self.quiet, self.t0 = max(total, 1), quiet, time.time()
        self.tty = sys.stderr.isatty()

    def show(self, step, text, final=False):
        if self.quiet:
            return
        frac = step / self.total
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        line = f"[{bar}] {step}/{self.total} {text} {time.time() - self.t0:.0f}s"
        if self.tty:
            sys.stderr.write("\r" + line + ("\n" if final else ""))
        elif final or step % max(1, self.total // 20) == 0:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


# --- main ---------------------------------------------------------------------------------

def git_commit():
    try:
        here = os.path.dirname(os.path.abspath(__file__))
        c = subprocess.run(["git", "-C", here, "rev-parse", "HEAD"], capture_output=True, text=True, check=True)
        dirty = subprocess.run(["git", "-C", here, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return c.stdout.strip() + ("+dirty" if dirty else "")
    except Exception:
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("data", nargs="?", help="a `bifurc dataset` folder (manifest.csv); or --stream")
    ap.add_argument("--stream", help="train on the bifurc module's stream of this scenario instead of DATA")
    ap.add_argument("--train-seeds", help="--stream: the training anatomies' seeds, A..B")
    ap.add_argument("--val-seeds", help="--stream: the validation anatomies' seeds, C..D")
    ap.add_argument("--test-seeds", help="--stream: held-out anatomies' seeds (default: the val seeds)")
    ap.add_argument("--param", action="append", default=[], help="--stream: KEY=SPEC drawn per anatomy")
    ap.add_argument("--set", action="append", default=[], help="--stream: KEY=VALUE for every anatomy")
    ap.add_argument("--frames-per-anatomy", type=int, default=100, help="--stream: frames per anatomy")
    ap.add_argument("--out", required=True, help="the ONNX model to write (MODEL.json beside it)")
    ap.add_argument("--test", help="a second `bifurc dataset` folder whose frames (every split) are the "
                    "held-out test set (default: DATA's test split, else its val split)")
    ap.add_argument("--epochs", type=int, default=10)
    ap.add_argument("--size", type=int, default=256, help="network input size S (frames resized to S x S)")
    ap.add_argument("--base", type=int, default=8, help="channels at full resolution (8-16 for a CPU)")
    ap.add_argument("--levels", type=int, default=4, help="poolings (S must be divisible by 2^levels)")
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--lr", type=float, default=1e-3, help="Adam learning rate (paper: 1e-4, pretrained encoder)")
    ap.add_argument("--threshold", type=float, default=0.5, help="probability threshold for IoU")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    ap.add_argument("--max-steps", type=int, default=0, help="stop after this many steps (0: no limit)")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args()
    if a.size % (2 ** a.levels):
        sys.exit(f"train_segmentation.py: --size {a.size}: must be divisible by 2^levels = {2 ** a.levels}")

    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    rng = np.random.default_rng(a.seed)
    t_start = time.time()

    if a.stream:
        if a.data or not a.train_seeds:
            sys.exit("train_segmentation.py: --stream takes no DATA folder and needs --train-seeds")
        train_x, train_y, train_rows = stream_split(a, a.train_seeds)
        val_x, val_y, val_rows = stream_split(a, a.val_seeds)
        by_split = {"train": train_rows, "val": val_rows, "test": []}
        held_name = "test" if a.test_seeds else "val"
        held_x, held_y, held_rows = stream_split(a, a.test_seeds) if a.test_seeds else (val_x, val_y, val_rows)
        by_split["test"] = held_rows if a.test_seeds else []
        anat = lambda s: sorted({r["anatomy"] for r in by_split[s]})
        if not a.quiet:
            print(f"data: stream of {a.stream}: train {len(train_x)} frames of {len(anat('train'))} anatomies, "
                  f"val {len(val_x)} of {len(anat('val'))}", file=sys.stderr)
    elif not a.data:
        sys.exit("train_segmentation.py: give a DATA folder or --stream SCENARIO")
    else:
        rows = read_manifest(a.data)
        by_split = {s: [r for r in rows if r["split"] == s] for s in ("train", "val", "test")}
        if not by_split["train"]:
            sys.exit(f"train_segmentation.py: {a.data}/manifest.csv: no frame in the train split")
        held_name = "test" if by_split["test"] else "val"
        held_root, held_rows = a.data, by_split[held_name]
        if a.test:
            held_root, held_rows, held_name = a.test, read_manifest(a.test), "--test " + a.test
            train_anat = {r["anatomy"] for r in rows}
            both = sorted(train_anat & {r["anatomy"] for r in held_rows})
            if both:
                print(f"train_segmentation.py: warning: anatomies in both DATA and --test: {', '.join(both)}",
                      file=sys.stderr)
        train_x, train_y = load_split(a.data, by_split["train"], a.size)
        val_x, val_y = load_split(a.data, by_split["val"], a.size)
        held_x, held_y = (val_x, val_y) if held_name == "val" else load_split(held_root, held_rows, a.size)
        anat = lambda s: sorted({r["anatomy"] for r in by_split[s]})
        if not a.quiet:
            print(f"data: {a.data}: train {len(train_x)} frames of {len(anat('train'))} anatomies, "
                  f"val {len(val_x)} of {len(anat('val'))}, test {len(by_split['test'])} of {len(anat('test'))}",
                  file=sys.stderr)

    model = UNet(a.base, a.levels)
    params = sum(p.numel() for p in model.parameters())
    opt = torch.optim.Adam(model.parameters(), lr=a.lr)
    steps_per_epoch = (len(train_x) + a.batch - 1) // a.batch
    total = steps_per_epoch * a.epochs if not a.max_steps else min(a.max_steps, steps_per_epoch * a.epochs)
    progress = Progress(total, a.quiet)
    history, best, best_state, step, val_iou = [], -1.0, None, 0, float("nan")
    t_train = time.time()
    for epoch in range(a.epochs):
        model.train()
        order = rng.permutation(len(train_x))
        losses = []
        for b in range(steps_per_epoch):
            if a.max_steps and step >= a.max_steps:
                break
            idx = order[b * a.batch:(b + 1) * a.batch]
            x = train_x[idx].astype(np.float32) / 255
            y = train_y[idx].astype(np.float32)
            # Augmentation: left-right flips (either leg), a gain jitter of +-20 %.
            flip = rng.random(len(idx)) < 0.5
            x[flip] = x[flip, :, ::-1]
            y[flip] = y[flip, :, ::-1]
            x = np.clip(x * rng.uniform(0.8, 1.2, (len(idx), 1, 1)).astype(np.float32), 0, 1)
            xt = torch.from_numpy(np.ascontiguousarray(x)).unsqueeze(1)
            yt = torch.from_numpy(np.ascontiguousarray(y)).unsqueeze(1)
            opt.zero_grad()
            loss = dice_loss(model.logits(xt), yt)
            loss.backward()
            opt.step()
            losses.append(loss.item())
            step += 1
            progress.show(step, f"epoch {epoch + 1}/{a.epochs} loss {np.mean(losses[-20:]):.3f} val IoU {val_iou:.3f}")
        if len(val_x):
            val_iou = float(iou_per_frame(predict(model, val_x, a.threshold), val_y.astype(bool)).mean())
        else:
            val_iou = float("nan")
        history.append({"epoch": epoch + 1, "loss": float(np.mean(losses)) if losses else None,
                        "val_iou": None if np.isnan(val_iou) else val_iou, "seconds": time.time() - t_train})
        if np.isnan(val_iou) or val_iou > best:
            best = val_iou
            best_state = {k: v.clone() for k, v in model.state_dict().items()}
        progress.show(step, f"epoch {epoch + 1}/{a.epochs} loss {np.mean(losses) if losses else 0:.3f} "
                            f"val IoU {val_iou:.3f}", final=(epoch + 1 == a.epochs or (a.max_steps and step >= a.max_steps)))
        if a.max_steps and step >= a.max_steps:
            break
    train_seconds = time.time() - t_train
    model.load_state_dict(best_state)
    model.eval()

    # Held-out IoU per anatomy and per preset.
    per_anatomy, per_preset = {}, {}
    if len(held_x):
        ious = iou_per_frame(predict(model, held_x, a.threshold), held_y.astype(bool))
        for name in sorted({r["anatomy"] for r in held_rows}):
            sel = [i for i, r in enumerate(held_rows) if r["anatomy"] == name]
            per_anatomy[name] = {"preset": held_rows[sel[0]]["preset"], "frames": len(sel),
                                 "iou": float(ious[sel].mean())}
        for preset in sorted({v["preset"] for v in per_anatomy.values()}):
            sel = [i for i, r in enumerate(held_rows) if r["preset"] == preset]
            per_preset[preset] = {"frames": len(sel), "iou": float(ious[sel].mean())}

    # ONNX export: fixed 1x1xSxS input, probability output (pipeline/segmentation/learned_model.h).
    out_dir = os.path.dirname(os.path.abspath(a.out))
    os.makedirs(out_dir, exist_ok=True)
    tmp = a.out + ".tmp"
    torch.onnx.export(model, torch.zeros(1, 1, a.size, a.size), tmp, opset_version=11,
                      input_names=["bmode"], output_names=["vessel_probability"], do_constant_folding=True)
    os.replace(tmp, a.out)

    card = {
        "command": " ".join([os.path.basename(sys.executable), "tools/train_segmentation.py"] + sys.argv[1:]),
        "data": os.path.abspath(a.data) if a.data else f"stream: {a.stream}",
        "data_result": json.load(open(os.path.join(a.data, "result.json"))) if a.data and os.path.exists(
            os.path.join(a.data, "result.json")) else None,
        "git_commit": git_commit(),
        "torch": torch.__version__,
        "options": vars(a),
        "parameters": params,
        "train": {"frames": len(train_x), "anatomies": anat("train")},
        "val": {"frames": len(val_x), "anatomies": anat("val"), "best_iou": None if best < 0 else best},
        "held_out_split": held_name,
        "held_out_iou_per_anatomy": per_anatomy,
        "held_out_iou_per_preset": per_preset,
        "history": history,
        "train_seconds": train_seconds,
        "total_seconds": time.time() - t_start,
        "onnx": os.path.basename(a.out),
        "onnx_bytes": os.path.getsize(a.out),
    }
    with open(os.path.splitext(a.out)[0] + ".json", "w") as f:
        json.dump(card, f, indent=2)
        f.write("\n")

    print(f"model: {a.out} ({params} parameters, {os.path.getsize(a.out) / 1e6:.2f} MB), "
          f"trained {train_seconds:.0f} s, best val IoU {best:.3f}")
    print(f"held-out IoU per anatomy ({held_name} split):")
    for name, v in per_anatomy.items():
        print(f"  {name:32s} {v['preset']:8s} {v['frames']:5d} frames  IoU {v['iou']:.3f}")
    for preset, v in per_preset.items():
        print(f"  preset {preset:25s} {v['frames']:5d} frames  IoU {v['iou']:.3f}")


if __name__ == "__main__":
    main()
