#!/usr/bin/python3
"""Trains the 512 px wound segmenter of `segmentation.wound` method "net" (issue #21 part 1).

Successor of tools/wound/train_unet.py (kept: it wrote the 256 px network shipped before). A
5-level U-Net of MobileNetV2-style inverted-residual blocks (1x1 expand, 3x3 depthwise, 1x1
project, BatchNorm, ReLU; residual when the shape allows), trained from scratch on random crops
of the photos at their full resolution and run fully convolutionally on the whole 512 px photo.
An ensemble of K members (different seeds) is exported as ONE ONNX graph that averages the
members' sigmoids (one OpenCV dnn call). The normalisation is inside the graph: the runtime
(pipeline/segmentation/wound/WoundNet.cpp) feeds RGB 0-255 as float NCHW, 1x3xS x S, and reads one
probability channel of the same size. A sidecar FILE.json beside FILE.onnx gives the runtime the
input side, the flips it should average and the ONNX's SHA-256 (a stale sidecar is refused).

Splits of the 600-pair FUSeg subset, by index i in name order (fixed, independent of --seed):
  report      i >= 500 (the last 100, names 501st-600th): never read by training or selection;
              the acceptance figures and the `data` test (`pedis-cli wound eval --names
              tools/wound/fuseg_report_split.txt`, the same as `--first 500 --count 100`).
  validation  i < 500 and i % 10 == 9 (50 pairs): model selection (best epoch).
  train       the other 450 pairs.
The old network was trained on 0-449 and validated on 450-499, so the report split is held out
from both the old and the new networks and their figures compare directly.

Deterministic given --seed and --threads (fixed seeds, torch.use_deterministic_algorithms, a
fixed thread count); resumable: --checkpoint DIR holds DIR/member<k>/last.pt (model, optimiser,
scheduler, epoch, step within the epoch, RNG states, best score), written atomically after every
epoch and every --checkpoint-minutes within one; --resume continues from it, also after a kill.

    nice -n 19 /usr/bin/python3 tools/wound/train_segmenter.py \\
        --data ../shared/data/wounds/fuseg_train_subset --checkpoint /work/ckpt/woundseg \\
        --members 3 --epochs 40 --resume --out resources/wound/fuseg_unet.onnx
    /usr/bin/python3 tools/wound/train_segmenter.py --smoke --data ... --checkpoint /tmp/smoke

Only the export writes --out (and its .json sidecar), and only once every member has finished;
--export-only exports the members' best checkpoints without training.

Debian packages (only to retrain): apt-get install python3-torch python3-onnx python3-pil
"""
import argparse
import hashlib
import json
import math
import os
import signal
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
from PIL import Image

MEAN = (0.485 * 255, 0.456 * 255, 0.406 * 255)
STD = (0.229 * 255, 0.224 * 255, 0.225 * 255)
FORMAT = "pedis-wound-net"
SMALL_SHARE = 0.01  # issue #21: "small wounds" cover under 1 % of the photo


# --- data -----------------------------------------------------------------------------------

def split_of(i, count):
    """The fixed split of pair i (name order) of the 600-pair subset."""
    if i >= count - 100:
        return "report"
    return "validation" if i % 10 == 9 else "train"


def list_pairs(data):
    names = sorted(os.listdir(os.path.join(data, "images")))
    missing = [n for n in names if not os.path.exists(os.path.join(data, "labels", n))]
    if missing:
        raise SystemExit(f"{data}/labels lacks {len(missing)} masks, e.g. {missing[0]}; give the FUSeg subset")
    return names


def load_pairs(data, names):
    xs, ys = [], []
    for n in names:
        img = np.asarray(Image.open(os.path.join(data, "images", n)).convert("RGB"))
        lab = np.asarray(Image.open(os.path.join(data, "labels", n)).convert("L")) > 127
        if img.shape[:2] != lab.shape:
            raise SystemExit(f"{n}: photo {img.shape[1]}x{img.shape[0]} and mask differ in size")
        xs.append(img)
        ys.append(lab)
    if len({x.shape for x in xs}) != 1:
        raise SystemExit("the photos differ in size; this script expects the FUSeg 512 x 512 photos")
    x = torch.from_numpy(np.stack(xs).transpose(0, 3, 1, 2).copy())  # uint8 N x 3 x H x W
    y = torch.from_numpy(np.stack(ys)[:, None].copy())  # bool N x 1 x H x W
    return x, y


def wound_census(y, names):
    share = y.float().mean((1, 2, 3))
    empty = int((share == 0).sum())
    small = int(((share > 0) & (share < SMALL_SHARE)).sum())
    print(f"wound area census on {len(names)} pairs: {empty} without wound, {small} with a wound under "
          f"{100 * SMALL_SHARE:.0f} % of the photo ({100 * small / max(1, len(names) - empty):.0f} % of the "
          f"photos with a wound), median share {100 * float(share[share > 0].median()):.2f} %", flush=True)


def crop_centres(y, crop, wound_bias, g):
    """Normalised crop centres: with probability wound_bias on a random wound pixel (jittered
    within the crop), else anywhere."""
    n, _, h, w = y.shape
    half = crop / h
    cx = (2 * torch.rand(n, generator=g) - 1) * (1 - half)
    cy = (2 * torch.rand(n, generator=g) - 1) * (1 - half)
    pick = torch.rand(n, generator=g)
    jit = (2 * torch.rand(n, 2, generator=g) - 1) * half * 0.7
    for i in range(n):
        idx = torch.nonzero(y[i, 0])
        if pick[i] < wound_bias and len(idx):
            v, u = idx[int(torch.randint(len(idx), (1,), generator=g))].tolist()
            cx[i] = (2 * (u + 0.5) / w - 1 + jit[i, 0]).clamp(-(1 - half), 1 - half)
            cy[i] = (2 * (v + 0.5) / h - 1 + jit[i, 1]).clamp(-(1 - half), 1 - half)
    return cx, cy, half


def augment(x, y, g, crop, wound_bias):
    """A crop x crop window at full resolution (wound-biased), flips, a quarter turn, rotation
    +-25 deg, scale 0.8-1.25, colour jitter (brightness, contrast, saturation, white balance)."""
    x, y = x.float(), y.float()
    n = x.shape[0]
    r = lambda lo, hi: lo + (hi - lo) * torch.rand(n, generator=g)
    ang = (r(-25, 25) + 90 * torch.randint(4, (n,), generator=g)) * math.pi / 180
    sc = 1.0 / r(0.8, 1.25)
    fx = torch.where(torch.rand(n, generator=g) < 0.5, -1.0, 1.0)
    tx, ty, half = crop_centres(y > 0.5, crop, wound_bias, g)
    sc = sc * half
    cos, sin = torch.cos(ang) * sc, torch.sin(ang) * sc
    theta = torch.stack([torch.stack([cos * fx, -sin, tx], 1), torch.stack([sin * fx, cos, ty], 1)], 1)
    grid = F.affine_grid(theta, [n, 3, crop, crop], align_corners=False)
    x = F.grid_sample(x, grid, mode="bilinear", padding_mode="reflection", align_corners=False)
    y = F.grid_sample(y, grid, mode="bilinear", padding_mode="reflection", align_corners=False)
    b = r(0.7, 1.3).view(n, 1, 1, 1)
    c = r(0.7, 1.3).view(n, 1, 1, 1)
    s = r(0.65, 1.35).view(n, 1, 1, 1)
    gain = 1 + 0.1 * (2 * torch.rand(n, 3, 1, 1, generator=g) - 1)
    x = x * b * gain
    grey = x.mean(1, keepdim=True)
    x = grey + (x - grey) * s
    m = x.mean((1, 2, 3), keepdim=True)
    x = m + (x - m) * c
    return x.clamp(0, 255), y


# --- network --------------------------------------------------------------------------------

def cbr(cin, cout, k=1, stride=1, groups=1, relu=True):
    layers = [nn.Conv2d(cin, cout, k, stride, k // 2, groups=groups, bias=False), nn.BatchNorm2d(cout)]
    if relu:
        layers.append(nn.ReLU(inplace=True))  # ReLU, not ReLU6: a plain Relu node in ONNX
    return layers


class InvertedResidual(nn.Module):
    """MobileNetV2 block: 1x1 expand, 3x3 depthwise (stride 1 or 2), 1x1 linear projection."""

    def __init__(self, cin, cout, stride, expand):
        super().__init__()
        hid = cin * expand
        layers = cbr(cin, hid) if expand != 1 else []
        layers += cbr(hid, hid, 3, stride, groups=hid) + cbr(hid, cout, relu=False)
        self.body = nn.Sequential(*layers)
        self.residual = stride == 1 and cin == cout

    def forward(self, x):
        return x + self.body(x) if self.residual else self.body(x)


class IRUNet(nn.Module):
    """U-Net of len(widths) levels: level 0 at the input's resolution (a thin 3x3 convolution and a
    depthwise-separable one: the full-resolution detail of small wounds at little cost), each next
    level halves the resolution (input side a multiple of 2^(levels-1)). Encoder level l >= 1: a
    stride-2 inverted-residual block then blocks[l] - 1 more (expansion 2 at level 1, `expand`
    deeper); decoder: 2x2 transposed convolution, concatenation with the skip, 1x1 fuse, one
    inverted-residual block (depthwise-separable at level 0)."""

    def __init__(self, widths, blocks, expand):
        super().__init__()
        if len(blocks) != len(widths):
            raise SystemExit(f"--blocks needs one count per level ({len(widths)})")
        self.register_buffer("mean", torch.tensor(MEAN).view(1, 3, 1, 1))
        self.register_buffer("inv_std", 1.0 / torch.tensor(STD).view(1, 3, 1, 1))
        ex = lambda l: 1 if l == 0 else (2 if l == 1 else expand)
        self.stem = nn.Sequential(*cbr(3, widths[0], 3),
                                  *[InvertedResidual(widths[0], widths[0], 1, 1) for _ in range(blocks[0])])
        self.enc = nn.ModuleList()
        for l in range(1, len(widths)):
            layers = [InvertedResidual(widths[l - 1], widths[l], 2, ex(l))]
            layers += [InvertedResidual(widths[l], widths[l], 1, ex(l)) for _ in range(blocks[l] - 1)]
            self.enc.append(nn.Sequential(*layers))
        self.up, self.fuse, self.dec = nn.ModuleList(), nn.ModuleList(), nn.ModuleList()
        for l in range(len(widths) - 1, 0, -1):
            self.up.append(nn.ConvTranspose2d(widths[l], widths[l - 1], 2, stride=2))
            self.fuse.append(nn.Sequential(*cbr(2 * widths[l - 1], widths[l - 1])))
            self.dec.append(InvertedResidual(widths[l - 1], widths[l - 1], 1, ex(l - 1)))
        self.head = nn.Conv2d(widths[0], 1, 1)

    def normalise(self, x):  # RGB 0-255 -> the ImageNet-normalised input
        return (x - self.mean) * self.inv_std

    def logits(self, x, normalised=False):
        x = self.stem(x if normalised else self.normalise(x))
        skips = [x]
        for e in self.enc:
            x = e(x)
            skips.append(x)
        for up, fuse, dec, s in zip(self.up, self.fuse, self.dec, reversed(skips[:-1])):
            x = dec(fuse(torch.cat([up(x), s], 1)))
        return self.head(x)

    def forward(self, x):
        return torch.sigmoid(self.logits(x))


class Ensemble(nn.Module):
    """The exported graph: the mean of the members' probabilities (Sigmoid, Add, Mul)."""

    def __init__(self, members):
        super().__init__()
        self.members = nn.ModuleList(members)
        # A 1x1x1x1 initializer like the normalisation's (a 0-d Constant node is riskier in 4.6).
        self.register_buffer("inv_k", torch.full((1, 1, 1, 1), 1.0 / len(members)))

    def forward(self, x):
        z = self.members[0].normalise(x)  # once: shared constants would become Identity nodes
        p = torch.sigmoid(self.members[0].logits(z, True))
        for m in self.members[1:]:
            p = p + torch.sigmoid(m.logits(z, True))
        return p * self.inv_k if len(self.members) > 1 else p


def build(a):
    return IRUNet([int(v) for v in a.widths.split(",")], [int(v) for v in a.blocks.split(",")], a.expand)


# --- loss and scores ------------------------------------------------------------------------

def loss_fn(logit, y):
    bce = F.binary_cross_entropy_with_logits(logit, y)
    p = torch.sigmoid(logit)
    inter = (p * y).sum((1, 2, 3))
    dice = 1 - (2 * inter + 1) / (p.sum((1, 2, 3)) + y.sum((1, 2, 3)) + 1)
    return bce + dice.mean()


FLIP_DIMS = {"none": [[]], "h": [[], [3]], "hv": [[], [3], [2], [2, 3]]}


def predict(net, x, flips="h"):
    """Probability of whole photos (uint8 N x 3 x H x W), one at a time, averaged over the flips
    named (none, h = horizontal, hv = horizontal, vertical and both: as the runtime's net_flips)."""
    out = []
    with torch.no_grad():
        for i in range(len(x)):
            xi = x[i:i + 1].float()
            dims = FLIP_DIMS[flips]
            p = sum(net(xi.flip(d)).flip(d) if d else net(xi) for d in dims) / len(dims)
            out.append(p)
    return torch.cat(out)


def scores(prob, y):
    """dice_pooled (FUSeg's data-based Dice), dice_mean (empty on empty counts 1), and both over
    the photos whose wound covers under 1 % (small)."""
    p, t = prob > 0.5, y.bool()
    tp = (p & t).sum((1, 2, 3)).double()
    sp, st = p.sum((1, 2, 3)).double(), t.sum((1, 2, 3)).double()
    per = torch.where(sp + st == 0, torch.ones_like(tp), 2 * tp / (sp + st).clamp(min=1))
    small = (st > 0) & (st < SMALL_SHARE * t[0].numel())
    pooled = lambda m: float(2 * tp[m].sum() / (sp[m].sum() + st[m].sum()).clamp(min=1))
    allm = torch.ones_like(small)
    return {"dice_pooled": pooled(allm), "dice_mean": float(per.mean()),
            "small_dice_pooled": pooled(small) if small.any() else float("nan"),
            "small_dice_mean": float(per[small].mean()) if small.any() else float("nan"),
            "small_images": int(small.sum())}


# --- checkpoints ----------------------------------------------------------------------------

def save_atomic(obj, path):
    tmp = path + ".tmp"
    torch.save(obj, tmp)
    with open(tmp, "rb") as f:
        os.fsync(f.fileno())
    os.replace(tmp, path)


STOP = {"signal": None}


def on_signal(sig, _frame):
    STOP["signal"] = sig  # finish the step, write last.pt, exit


def train_member(k, a, xt, yt, xv, yv, names_val, t_start):
    """Trains (or resumes) member k; returns True when it has finished all its epochs."""
    mdir = os.path.join(a.checkpoint, f"member{k}")
    os.makedirs(mdir, exist_ok=True)
    last, bestp = os.path.join(mdir, "last.pt"), os.path.join(mdir, "best.pt")
    seed = a.seed + 1000 * k
    torch.manual_seed(seed)
    np.random.seed(seed)
    net = build(a)
    opt = torch.optim.AdamW(net.parameters(), lr=a.lr, weight_decay=a.weight_decay)
    steps = a.steps_per_epoch or math.ceil(len(xt) / a.batch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.lr, total_steps=a.epochs * steps,
                                                pct_start=0.1, anneal_strategy="cos")
    g = torch.Generator().manual_seed(seed)
    state = {"epoch": 0, "step": 0, "order": None, "loss_sum": 0.0, "best": -1.0, "best_epoch": -1,
             "history": [], "done": False}
    fixed = {"epochs": a.epochs, "steps": steps, "widths": a.widths, "blocks": a.blocks, "expand": a.expand,
             "crop": a.crop, "batch": a.batch, "lr": a.lr, "seed": seed, "smoke": a.smoke}
    if os.path.exists(last):
        if not a.resume:
            raise SystemExit(f"{last} exists; add --resume to continue it, or give another --checkpoint "
                             f"(nothing is overwritten)")
        ck = torch.load(last)
        if ck["fixed"] != fixed:
            diff = {key: (ck['fixed'].get(key), v) for key, v in fixed.items() if ck["fixed"].get(key) != v}
            raise SystemExit(f"{last} was started with other settings {diff}; resume with the same options")
        net.load_state_dict(ck["model"])
        opt.load_state_dict(ck["opt"])
        sched.load_state_dict(ck["sched"])
        g.set_state(ck["rng"])
        torch.set_rng_state(ck["torch_rng"])
        np.random.set_state(ck["np_rng"])
        state = ck["state"]
        if not state["done"]:
            print(f"member {k}: resumed from {last} at epoch {state['epoch'] + 1}, step {state['step']} "
                  f"(best so far {state['best']:.4f} at epoch {state['best_epoch'] + 1})", flush=True)
    if state["done"]:
        print(f"member {k}: finished earlier (best {state['best']:.4f} at epoch {state['best_epoch'] + 1})")
        return True

    def checkpoint():
        save_atomic({"model": net.state_dict(), "opt": opt.state_dict(), "sched": sched.state_dict(),
                     "rng": g.get_state(), "torch_rng": torch.get_rng_state(), "np_rng": np.random.get_state(),
                     "state": state, "fixed": fixed}, last)

    print(f"member {k} (seed {seed}): {sum(p.numel() for p in net.parameters())} parameters, "
          f"{steps} steps of {a.batch} crops of {a.crop} px per epoch", flush=True)
    last_save = time.time()
    while state["epoch"] < a.epochs:
        te = time.time()
        if state["order"] is None:
            n_needed = steps * a.batch
            reps = math.ceil(n_needed / len(xt))
            state["order"] = torch.cat([torch.randperm(len(xt), generator=g) for _ in range(reps)])[:n_needed]
        net.train()
        step0 = state["step"]
        while state["step"] < steps:
            s = state["step"]
            idx = state["order"][s * a.batch:(s + 1) * a.batch]
            bx, by = augment(xt[idx], yt[idx], g, a.crop, a.wound_bias)
            loss = loss_fn(net.logits(bx), by)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            state["loss_sum"] += loss.item()
            state["step"] += 1
            if STOP["signal"] or time.time() - last_save > 60 * a.checkpoint_minutes:
                checkpoint()
                last_save = time.time()
                if STOP["signal"]:
                    print(f"member {k}: stopped by signal {STOP['signal']} at epoch {state['epoch'] + 1} step "
                          f"{state['step']}; {last} written, continue with --resume", flush=True)
                    sys.exit(3)
        t_train = time.time() - te
        net.eval()
        tv = time.time()
        sc = scores(predict(net, xv, a.val_flips), yv)
        t_val = time.time() - tv
        sel = 0.5 * (sc["dice_pooled"] + sc["dice_mean"])  # the selection score
        epoch = state["epoch"]
        improved = sel > state["best"]
        if improved:
            state["best"], state["best_epoch"] = sel, epoch
            save_atomic({"model": net.state_dict(), "epoch": epoch, "scores": sc, "fixed": fixed,
                         "validation": names_val}, bestp)
        state["history"].append({"epoch": epoch + 1, "loss": state["loss_sum"] / steps, **sc})
        per_step = t_train / max(1, steps - step0)
        print(f"member {k} epoch {epoch + 1}/{a.epochs}: loss {state['loss_sum'] / steps:.4f}, validation "
              f"dice_pooled {sc['dice_pooled']:.4f} dice_mean {sc['dice_mean']:.4f} (small wounds, "
              f"{sc['small_images']} photos: pooled {sc['small_dice_pooled']:.4f} mean {sc['small_dice_mean']:.4f})"
              f"{' *best*' if improved else ''}; train {t_train:.0f} s ({per_step:.2f} s/step), "
              f"validation {t_val:.0f} s, epoch {t_train + t_val:.0f} s; at this pace {a.epochs - epoch - 1} more "
              f"epochs and {a.members - k - 1} more members take "
              f"{((a.epochs - epoch - 1) + (a.members - k - 1) * a.epochs) * (per_step * steps + t_val) / 3600:.1f} h",
              flush=True)
        state.update(epoch=epoch + 1, step=0, order=None, loss_sum=0.0)
        state["done"] = state["epoch"] >= a.epochs
        checkpoint()
        last_save = time.time()
        elapsed = (time.time() - t_start) / 60
        if not state["done"] and a.time_budget_minutes and \
                elapsed + (t_train + t_val) / 60 > a.time_budget_minutes:
            print(f"time budget {a.time_budget_minutes} min: stopping after epoch {epoch + 1} "
                  f"({elapsed:.0f} min used); continue with --resume", flush=True)
            return False
    print(f"member {k}: done, best validation score {state['best']:.4f} at epoch {state['best_epoch'] + 1}")
    return True


# --- export ---------------------------------------------------------------------------------

def export(a, names, split, flips_runtime):
    members = []
    info = []
    for k in range(a.members):
        bestp = os.path.join(a.checkpoint, f"member{k}", "best.pt")
        if not os.path.exists(bestp):
            raise SystemExit(f"{bestp} is missing: train member {k} first")
        ck = torch.load(bestp)
        net = build(a)
        net.load_state_dict(ck["model"])
        members.append(net.eval())
        info.append({"member": k, "seed": ck["fixed"]["seed"], "best_epoch": ck["epoch"] + 1, **ck["scores"]})
    ens = Ensemble(members).eval()
    size = a.export_size
    if size % 16:
        raise SystemExit(f"--export-size {size} must be a multiple of 16 (5 levels)")
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    tmp = a.out + ".tmp"
    # Opset 11, batch 1, static shape (OpenCV 4.6's importer refuses dynamic axes' Identity nodes);
    # in eval mode the exporter folds BatchNorm into the convolutions.
    torch.onnx.export(ens, torch.zeros(1, 3, size, size), tmp, opset_version=11, input_names=["rgb"],
                      output_names=["wound"], do_constant_folding=True)
    import onnx
    m = onnx.load(tmp)
    onnx.checker.check_model(m)
    ops = sorted({n.op_type for n in m.graph.node})
    allowed = {"Conv", "Relu", "Add", "Mul", "Sub", "Concat", "ConvTranspose", "Sigmoid"}
    if set(ops) - allowed:
        os.remove(tmp)
        raise SystemExit(f"the graph uses {sorted(set(ops) - allowed)}, which OpenCV 4.6 dnn may lack")
    side = {"format": FORMAT, "version": 1, "input_px": size, "multiple_of": 16, "members": a.members,
            "flips": flips_runtime, "threshold": 0.5,
            "architecture": f"inverted-residual U-Net, widths {a.widths}, blocks {a.blocks}, expansion {a.expand}",
            "training": {"data": "FUSeg subset (600 pairs, name order)",
                         "train": "i < 500 and i % 10 != 9 (450 pairs)",
                         "validation": "i < 500 and i % 10 == 9 (50 pairs)",
                         "report": f"i >= 500 ({names[500]}..{names[-1]}, 100 pairs), never read",
                         "crop_px": a.crop, "epochs": a.epochs, "members": info},
            "licence": "derived from FUSeg (CC BY-NC 4.0), non-commercial use only"}
    for key, v in {"pedis_format": FORMAT, "input": f"1x3x{size}x{size} RGB 0-255 float",
                   "sidecar": json.dumps(side)}.items():
        p = m.metadata_props.add()
        p.key, p.value = key, v
    onnx.save(m, tmp)
    with open(tmp, "rb") as f:
        side["onnx_sha256"] = hashlib.sha256(f.read()).hexdigest()
    side_path = os.path.splitext(a.out)[0] + ".json"
    with open(side_path + ".tmp", "w") as f:
        json.dump(side, f, indent=1)
        f.write("\n")
    os.replace(tmp, a.out)
    os.replace(side_path + ".tmp", side_path)
    print(f"wrote {a.out} ({os.path.getsize(a.out)} bytes, ops {', '.join(ops)}) and {side_path}")
    try:
        import cv2
    except ImportError:
        print("python3-opencv is not installed: the ONNX was not test-loaded with cv2.dnn here "
              "(build/tests/bench_woundnet does it)")
        return
    cvnet = cv2.dnn.readNetFromONNX(a.out)
    x = (np.arange(3 * size * size, dtype=np.float32).reshape(1, 3, size, size) % 255)
    cvnet.setInput(x)
    t = time.time()
    out = cvnet.forward()
    ref = ens(torch.from_numpy(x)).detach().numpy()
    print(f"cv2 {cv2.__version__} dnn: output {out.shape}, max |cv2 - torch| {np.abs(out - ref).max():.2e}, "
          f"{time.time() - t:.2f} s per call")


def probe_input(size):
    """The deterministic probe photo of the test network: RGB (37 u + 11 v + 73 c) mod 256."""
    c, v, u = np.meshgrid(np.arange(3), np.arange(size), np.arange(size), indexing="ij")
    return ((37 * u + 11 * v + 73 * c) % 256).astype(np.float32)[None]


def export_test_net(path, seed):
    """A tiny random 2-member ensemble of the same architecture (64 px) with the torch output on
    the probe photo in its sidecar: tests/woundtissue/test_woundnet.cpp checks that OpenCV dnn
    reads the architecture's graph and computes the same numbers (no training data involved)."""
    torch.manual_seed(seed)
    members = []
    for _ in range(2):
        net = IRUNet([4, 8, 8, 8, 8], [1, 1, 1, 1, 1], 2)
        for m in net.modules():  # non-trivial BatchNorm statistics, folded by the exporter
            if isinstance(m, nn.BatchNorm2d):
                m.running_mean.uniform_(-0.2, 0.2)
                m.running_var.uniform_(0.5, 1.5)
                m.weight.data.uniform_(0.5, 1.5)
                m.bias.data.uniform_(-0.2, 0.2)
        net.eval()
        with torch.no_grad():  # logits on the probe scaled to median 0, deviation 2: spread over (0, 1)
            z = net.logits(torch.from_numpy(probe_input(64)))
            net.head.weight.mul_(2 / float(z.std()))
            net.head.bias.mul_(2 / float(z.std()))
            net.head.bias.sub_(float(net.logits(torch.from_numpy(probe_input(64))).median()))
        members.append(net)
    ens = Ensemble(members).eval()
    size = 64
    tmp = path + ".tmp"
    torch.onnx.export(ens, torch.zeros(1, 3, size, size), tmp, opset_version=11, input_names=["rgb"],
                      output_names=["wound"], do_constant_folding=True)
    out = ens(torch.from_numpy(probe_input(size))).detach().numpy()[0, 0]
    with open(tmp, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    order = np.argsort(out.ravel())  # the least and most probable pixels, and the median one
    picks = [int(order[0]), int(order[len(order) // 2]), int(order[-1]), 0, size * size - 1, 17 * size + 31]
    probes = [[i % size, i // size, float(out.ravel()[i])] for i in picks]
    side = {"format": FORMAT, "version": 1, "input_px": size, "multiple_of": 16, "members": 2, "flips": "none",
            "threshold": 0.5, "architecture": "test network: random weights, widths 4,8,8,8,8",
            "probe": {"input": "RGB (37 u + 11 v + 73 c) mod 256", "mean": float(out.mean()), "pixels_u_v_p": probes},
            "onnx_sha256": digest}
    with open(os.path.splitext(path)[0] + ".json", "w") as f:
        json.dump(side, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)
    print(f"wrote the test network {path} ({os.path.getsize(path)} bytes), probe mean {out.mean():.6f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--export-test-net", default="", help="write the tiny random test network (no data) and stop")
    ap.add_argument("--data", required=True, help="folder with images/ and labels/ (the 600-pair FUSeg subset)")
    ap.add_argument("--checkpoint", required=True, help="folder of the members' last.pt and best.pt")
    ap.add_argument("--out", default="", help="ONNX file to write once every member is done (and FILE.json)")
    ap.add_argument("--resume", action="store_true", help="continue from the checkpoints in --checkpoint")
    ap.add_argument("--members", type=int, default=3, help="ensemble size K (seeds seed + 1000 k)")
    ap.add_argument("--epochs", type=int, default=40)
    ap.add_argument("--steps-per-epoch", type=int, default=0, help="0 = train pairs / batch")
    ap.add_argument("--time-budget-minutes", type=float, default=0, help="stop at an epoch boundary before it")
    ap.add_argument("--checkpoint-minutes", type=float, default=10, help="also write last.pt this often in an epoch")
    ap.add_argument("--crop", type=int, default=256, help="training crop side, px (full resolution)")
    ap.add_argument("--wound-bias", type=float, default=0.8, help="share of crops centred near a wound pixel")
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--lr", type=float, default=3e-3)
    ap.add_argument("--weight-decay", type=float, default=1e-4)
    ap.add_argument("--widths", default="8,16,32,64,96", help="channels per level (5 levels)")
    ap.add_argument("--blocks", default="1,2,2,3,2", help="inverted-residual blocks per level")
    ap.add_argument("--expand", type=int, default=4, help="inverted-residual expansion")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--val-flips", default="h", choices=["none", "h", "hv"],
                    help="flips averaged in the per-epoch validation (h: 2 runs per photo)")
    ap.add_argument("--export-size", type=int, default=512, help="input side of the exported graph")
    ap.add_argument("--runtime-flips", default="none", choices=["none", "h", "hv"],
                    help="flips the runtime averages with net_flips on (sidecar; hv = 4 network "
                         "calls, h = 2, none = 1: the ensemble is in the graph); choose with bench_woundnet")
    ap.add_argument("--export-only", action="store_true", help="export the members' best.pt, no training")
    ap.add_argument("--write-splits", default="", help="write train/validation/report name lists into DIR")
    ap.add_argument("--smoke", action="store_true", help="2 steps on 4 photos, 2 validation photos")
    ap.add_argument("--census", action="store_true", help="print the wound-area census of all pairs and stop")
    if "--export-test-net" in sys.argv:  # needs neither data nor checkpoints
        i = sys.argv.index("--export-test-net")
        torch.set_num_threads(1)
        return export_test_net(sys.argv[i + 1], 21)
    a = ap.parse_args()

    torch.set_num_threads(a.threads)
    torch.use_deterministic_algorithms(True)
    t0 = time.time()
    names = list_pairs(a.data)
    if len(names) != 600 and not a.smoke:
        raise SystemExit(f"{a.data}: expected the 600-pair FUSeg subset, found {len(names)} pairs")
    split = [split_of(i, len(names)) for i in range(len(names))]
    if a.write_splits:
        os.makedirs(a.write_splits, exist_ok=True)
        for s in ("train", "validation", "report"):
            with open(os.path.join(a.write_splits, f"fuseg_{s}_split.txt"), "w") as f:
                f.write("".join(n + "\n" for n, t in zip(names, split) if t == s))
        print(f"split name lists written to {a.write_splits}")
    if a.census:  # reads the labels only (also the report split's: counting, not training)
        share = torch.tensor([float((np.asarray(Image.open(os.path.join(a.data, "labels", n)).convert("L")) > 127)
                                    .mean()) for n in names])
        for name, sel in (("all", range(len(names))), ("report", [i for i in range(len(names)) if split[i] == "report"])):
            sh = share[list(sel)]
            wound = sh > 0
            print(f"{name} ({len(sh)} pairs): {int((~wound).sum())} without wound, "
                  f"{int((wound & (sh < SMALL_SHARE)).sum())} with a wound under 1 % of the photo, "
                  f"median wound share {100 * float(sh[wound].median()):.2f} %")
        return 0
    if a.export_only:
        return export(a, names, split, a.runtime_flips)
    tr = [i for i, s in enumerate(split) if s == "train"]
    va = [i for i, s in enumerate(split) if s == "validation"]
    if a.smoke:
        tr, va = tr[:4], va[:2]
        a.epochs, a.steps_per_epoch, a.batch = 2, 1, 2  # 2 epochs of 1 step: trains, validates, resumes
        a.members = min(a.members, 2)
    x, y = load_pairs(a.data, [names[i] for i in tr + va])
    print(f"data: {len(tr)} train, {len(va)} validation pairs of {x.shape[3]}x{x.shape[2]} px "
          f"(report split {names[500] if len(names) == 600 else '-'}.. never read) in {time.time() - t0:.0f} s",
          flush=True)
    if not a.smoke:
        wound_census(y, tr + va)  # the report split is not read: the census of all 600 is in ATTRIBUTION.md
    xt, yt, xv, yv = x[:len(tr)], y[:len(tr)], x[len(tr):], y[len(tr):]
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    for k in range(a.members):
        if not train_member(k, a, xt, yt, xv, yv, [names[i] for i in va], t0):
            return 0  # time budget reached
    print(f"all {a.members} members done in {(time.time() - t0) / 60:.1f} min (this session)")
    if a.out:
        export(a, names, split, a.runtime_flips)
    return 0


if __name__ == "__main__":
    sys.exit(main())
