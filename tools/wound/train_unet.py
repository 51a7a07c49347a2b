#!/usr/bin/python3
"""(Superseded by tools/wound/train_segmenter.py, issue #21; kept: it wrote the shipped 256 px network.)
Trains the wound segmentation network of `segmentation.wound` method "net" (issue #8 item 5).

A compact U-Net on the photo resized to SIZE x SIZE RGB (box/area averaging), output the wound
probability. The normalisation is inside the network, so the runtime (OpenCV dnn, see
pipeline/segmentation/wound/WoundNet.cpp) feeds plain RGB values 0-255 as float NCHW, and reads one
sigmoid channel of the same size.

Data: the FUSeg subset, sorted by name. Only the first 500 pairs are ever read: pairs 0-449 train,
pairs 450-499 validate (Dice printed per epoch, the best epoch kept). The held-out pairs 500-599
are never touched here; `pedis-cli wound eval --first 500 --count 100` scores them.

Deterministic given --seed (one CPU thread, fixed seeds, deterministic algorithms).

    /usr/bin/python3 tools/wound/train_unet.py \
        --data ../shared/data/wounds/fuseg_train_subset --out resources/wound/fuseg_unet.onnx

Debian packages (not needed to build or test Pedis, only to retrain): apt-get install python3-torch python3-onnx python3-pil
"""
import argparse
import math
import os
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
from PIL import Image

MEAN = (0.485 * 255, 0.456 * 255, 0.406 * 255)
STD = (0.229 * 255, 0.224 * 255, 0.225 * 255)


def area_resize(a, size):
    """Box average to size x size (integer factor, as OpenCV INTER_AREA); float32."""
    h, w = a.shape[:2]
    if h % size or w % size or h // size != w // size:
        raise SystemExit(f"photo {w}x{h} is not an integer multiple of {size}; use a size dividing it")
    f = h // size
    a = a.astype(np.float32)
    return a.reshape(size, f, size, f, -1).mean(axis=(1, 3))


def load_cache(data, size, count, cache):
    if cache and os.path.exists(cache):
        z = np.load(cache)
        return z["x"], z["y"], list(z["names"])
    names = sorted(os.listdir(os.path.join(data, "images")))[:count]
    xs, ys = [], []
    for n in names:
        img = np.asarray(Image.open(os.path.join(data, "images", n)).convert("RGB"))
        lab = np.asarray(Image.open(os.path.join(data, "labels", n)).convert("L"))
        xs.append(area_resize(img, size))  # H x W x 3, 0-255
        ys.append(area_resize((lab > 127).astype(np.float32), size)[..., 0])  # soft 0-1
    x = np.stack(xs).transpose(0, 3, 1, 2).copy()
    y = np.stack(ys)[:, None].copy()
    if cache:
        np.savez(cache, x=x, y=y, names=np.array(names))
    return x, y, names


def block(cin, cout):
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, padding=1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True),
        nn.Conv2d(cout, cout, 3, padding=1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class UNet(nn.Module):
    def __init__(self, widths):
        super().__init__()
        self.register_buffer("mean", torch.tensor(MEAN).view(1, 3, 1, 1))
        self.register_buffer("inv_std", 1.0 / torch.tensor(STD).view(1, 3, 1, 1))
        self.enc = nn.ModuleList()
        cin = 3
        for w in widths:
            self.enc.append(block(cin, w))
            cin = w
        self.up = nn.ModuleList()
        self.dec = nn.ModuleList()
        for w in reversed(widths[:-1]):
            self.up.append(nn.ConvTranspose2d(cin, w, 2, stride=2))
            self.dec.append(block(2 * w, w))
            cin = w
        self.head = nn.Conv2d(cin, 1, 1)

    def logits(self, x):
        x = (x - self.mean) * self.inv_std
        skips = []
        for i, e in enumerate(self.enc):
            if i:
                x = F.max_pool2d(x, 2)
            x = e(x)
            skips.append(x)
        for up, dec, s in zip(self.up, self.dec, reversed(skips[:-1])):
            x = dec(torch.cat([up(x), s], 1))
        return self.head(x)

    def forward(self, x):  # the exported graph: RGB 0-255 in, probability out
        return torch.sigmoid(self.logits(x))


def crop_centres(y, crop, g):
    """Normalised crop centres: 60 % on a random wound pixel (jittered), else anywhere."""
    n, _, h, w = y.shape
    half = crop / h  # half the crop side in normalised units
    cx = (2 * torch.rand(n, generator=g) - 1) * (1 - half)
    cy = (2 * torch.rand(n, generator=g) - 1) * (1 - half)
    pick = torch.rand(n, generator=g)
    jit = (2 * torch.rand(n, 2, generator=g) - 1) * half * 0.7
    for i in range(n):
        idx = torch.nonzero(y[i, 0] > 0.5)
        if pick[i] < 0.6 and len(idx):
            v, u = idx[int(torch.randint(len(idx), (1,), generator=g))].tolist()
            cx[i] = (2 * (u + 0.5) / w - 1 + jit[i, 0]).clamp(-(1 - half), 1 - half)
            cy[i] = (2 * (v + 0.5) / h - 1 + jit[i, 1]).clamp(-(1 - half), 1 - half)
    return cx, cy, half


def augment(x, y, g, crop=0):
    """Flips, rotation +-20 deg, scale 0.85-1.2, shift, colour jitter; x 0-255, y 0-1.
    With `crop`, a crop x crop window of the photo at full resolution (wound-biased)."""
    n = x.shape[0]
    r = lambda lo, hi: lo + (hi - lo) * torch.rand(n, generator=g)
    ang = r(-20, 20) * math.pi / 180
    sc = 1.0 / r(0.85, 1.2)
    fx = torch.where(torch.rand(n, generator=g) < 0.5, -1.0, 1.0)
    fy = torch.where(torch.rand(n, generator=g) < 0.5, -1.0, 1.0)
    tx, ty = r(-0.1, 0.1), r(-0.1, 0.1)
    size = list(x.shape)
    if crop:
        tx, ty, half = crop_centres(y, crop, g)
        sc = sc * half
        size[2] = size[3] = crop
    cos, sin = torch.cos(ang) * sc, torch.sin(ang) * sc
    theta = torch.stack([torch.stack([cos * fx, -sin * fy, tx], 1),
                         torch.stack([sin * fx, cos * fy, ty], 1)], 1)
    grid = F.affine_grid(theta, size, align_corners=False)
    x = F.grid_sample(x, grid, mode="bilinear", padding_mode="reflection", align_corners=False)
    y = F.grid_sample(y, grid, mode="bilinear", padding_mode="reflection", align_corners=False)
    # colour: brightness, contrast, saturation, per-channel gain (hue/white balance)
    b = r(0.75, 1.25).view(n, 1, 1, 1)
    c = r(0.75, 1.25).view(n, 1, 1, 1)
    s = r(0.7, 1.3).view(n, 1, 1, 1)
    gain = (1 + 0.08 * (2 * torch.rand(n, 3, 1, 1, generator=g) - 1))
    x = x * b * gain
    grey = x.mean(1, keepdim=True)
    x = grey + (x - grey) * s
    m = x.mean((1, 2, 3), keepdim=True)
    x = m + (x - m) * c
    return x.clamp(0, 255), y


def loss_fn(logit, y):
    bce = F.binary_cross_entropy_with_logits(logit, y)
    p = torch.sigmoid(logit)
    inter = (p * y).sum((1, 2, 3))
    dice = 1 - (2 * inter + 1) / (p.sum((1, 2, 3)) + y.sum((1, 2, 3)) + 1)
    return bce + dice.mean()


def dice_mean(prob, y):
    """FUSeg-style mean Dice over images at the network's size (empty on empty counts 1)."""
    p = prob > 0.5
    t = y > 0.5
    tp = (p & t).sum((1, 2, 3)).double()
    d = p.sum((1, 2, 3)).double() + t.sum((1, 2, 3)).double()
    return torch.where(d == 0, torch.ones_like(d), 2 * tp / d.clamp(min=1)).mean().item()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="folder with images/ and labels/ (FUSeg subset)")
    ap.add_argument("--out", required=True, help="ONNX file to write")
    ap.add_argument("--cache", default="", help="npz cache of the downscaled pairs (made once)")
    ap.add_argument("--size", type=int, default=128, help="network input side, px (divides the photos)")
    ap.add_argument("--widths", default="16,32,64,96", help="U-Net channels per level")
    ap.add_argument("--crop", type=int, default=0, help="train on crop x crop windows (0 = whole photo)")
    ap.add_argument("--epochs", type=int, default=24)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--lr", type=float, default=3e-3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--train-count", type=int, default=450, help="pairs 0..N-1 train, N..499 validate")
    ap.add_argument("--state", default="", help="also save the best weights (torch) here")
    ap.add_argument("--from-state", default="", help="no training: export weights saved by --state")
    ap.add_argument("--best-epoch", type=int, default=0, help="with --from-state: the epoch, for the metadata")
    ap.add_argument("--time-only", action="store_true", help="time one epoch's worth of steps and stop")
    a = ap.parse_args()

    torch.set_num_threads(1)
    torch.manual_seed(a.seed)
    np.random.seed(a.seed)
    torch.use_deterministic_algorithms(True)

    t0 = time.time()
    x, y, names = load_cache(a.data, a.size, 500, a.cache)
    if len(names) != 500:
        raise SystemExit(f"expected 500 training pairs, found {len(names)}")
    print(f"data: {len(names)} pairs {names[0]}..{names[-1]} at {a.size}px in {time.time() - t0:.1f} s", flush=True)
    x, y = torch.from_numpy(x), torch.from_numpy(y)
    xt, yt = x[:a.train_count], y[:a.train_count]
    xv, yv = x[a.train_count:], y[a.train_count:]

    widths = [int(w) for w in a.widths.split(",")]
    net = UNet(widths)
    params = sum(p.numel() for p in net.parameters())
    print(f"U-Net widths {widths}: {params} parameters", flush=True)
    opt = torch.optim.AdamW(net.parameters(), lr=a.lr, weight_decay=1e-4)
    steps_per_epoch = math.ceil(len(xt) / a.batch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.lr, total_steps=a.epochs * steps_per_epoch,
                                                pct_start=0.15)
    g = torch.Generator().manual_seed(a.seed)
    best, best_state, best_epoch = -1.0, None, -1
    if a.from_state:
        saved = torch.load(a.from_state)
        best_state = saved.get("state", saved)
        net.load_state_dict(best_state)
        net.eval()
        with torch.no_grad():
            best = dice_mean(torch.cat([net(xv[i:i + 10]) for i in range(0, len(xv), 10)]), yv)
        best_epoch = saved.get("best_epoch", a.best_epoch - 1)
        print(f"weights from {a.from_state}: validation dice_mean {best:.4f}")
    for epoch in range(0 if a.from_state else a.epochs):
        te = time.time()
        net.train()
        order = torch.randperm(len(xt), generator=g)
        total = 0.0
        for s in range(steps_per_epoch):
            idx = order[s * a.batch:(s + 1) * a.batch]
            bx, by = augment(xt[idx], yt[idx], g, a.crop)
            loss = loss_fn(net.logits(bx), by)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total += loss.item() * len(idx)
            if a.time_only and s == 4:
                dt = (time.time() - te) / 5
                print(f"{dt:.2f} s/step -> {dt * steps_per_epoch:.0f} s/epoch", flush=True)
                return
        net.eval()
        with torch.no_grad():
            pv = torch.cat([net(xv[i:i + 10]) for i in range(0, len(xv), 10)])
        d = dice_mean(pv, yv)
        if d > best:
            best, best_epoch = d, epoch
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
            if a.state:  # the best weights so far, should the run be stopped
                torch.save({"state": best_state, "best_epoch": best_epoch}, a.state)
        print(f"epoch {epoch + 1}/{a.epochs}: loss {total / len(xt):.4f}, validation dice_mean {d:.4f} "
              f"(pairs {a.train_count}-499), {time.time() - te:.0f} s", flush=True)

    net.load_state_dict(best_state)
    net.eval()
    print(f"best validation dice_mean {best:.4f} at epoch {best_epoch + 1}; total {time.time() - t0:.0f} s")
    dummy = torch.zeros(1, 3, a.size, a.size)
    tmp = a.out + ".tmp"
    if a.state:
        torch.save({"state": net.state_dict(), "best_epoch": best_epoch}, a.state)
    # Opset 11, batch 1 (OpenCV 4.6's importer refuses the Identity nodes of dynamic axes).
    torch.onnx.export(net, dummy, tmp, opset_version=11, input_names=["rgb"], output_names=["wound"],
                      do_constant_folding=True)
    import onnx
    m = onnx.load(tmp)
    onnx.checker.check_model(m)
    meta = {"pedis_format": "pedis-wound-net", "input": f"1x3x{a.size}x{a.size} RGB 0-255 float, area resize",
            "crop": str(a.crop),
            "output": "wound probability, same size", "threshold": "0.5", "seed": str(a.seed),
            "training": f"FUSeg subset pairs 0-{a.train_count - 1} ({names[0]}..{names[a.train_count - 1]}), "
                        f"validation {a.train_count}-499, best epoch {best_epoch + 1} of {a.epochs}, "
                        f"validation dice_mean {best:.4f}",
            "licence": "derived from FUSeg (CC BY-NC 4.0), non-commercial use only"}
    for k, v in meta.items():
        p = m.metadata_props.add()
        p.key, p.value = k, v
    onnx.save(m, tmp)
    os.replace(tmp, a.out)
    print(f"wrote {a.out} ({os.path.getsize(a.out)} bytes)")


if __name__ == "__main__":
    sys.exit(main())
