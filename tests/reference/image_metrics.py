#!/usr/bin/python3
"""The reference numbers of tests/core/test_image_metrics.cpp: writes the two test pictures (when missing) and
prints what scikit-image says of them, the values the test holds `filters::compareImages` to.

    tests/reference/image_metrics.py          # installs python3-skimage when it is missing

SSIM: skimage.metrics.structural_similarity of the luminance 0.299 R + 0.587 G + 0.114 B in 0..1, with its
defaults (7 x 7 uniform windows, K1 0.01, K2 0.03) and data_range 1; PSNR: peak_signal_noise_ratio over R, G and
B in 0..1 with data_range 1."""
import subprocess
import sys
from pathlib import Path

try:
    import numpy as np
    from PIL import Image
    from skimage.metrics import peak_signal_noise_ratio, structural_similarity
except ImportError:
    subprocess.run(["apt-get", "install", "-y", "-qq", "python3-skimage", "python3-pil"], check=True)
    import numpy as np
    from PIL import Image
    from skimage.metrics import peak_signal_noise_ratio, structural_similarity

DATA = Path(__file__).resolve().parent.parent / "core" / "data"


def make_pictures():
    """A: smooth colour ramps with a ring pattern; B: A with noise, a shifted block and a dimmed corner."""
    h, w = 48, 64
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    r = 0.5 + 0.5 * np.sin(np.hypot(x - 30, y - 20) / 3.0)
    a = np.stack([x / (w - 1), r, 1.0 - y / (h - 1)], axis=-1)
    rng = np.random.default_rng(17)
    b = a + rng.normal(0.0, 0.04, a.shape)
    b[10:22, 40:56] = a[14:26, 36:52]
    b[30:, :20] *= 0.7
    return [(np.clip(v, 0, 1) * 255 + 0.5).astype(np.uint8) for v in (a, b)]


def main():
    DATA.mkdir(parents=True, exist_ok=True)
    pa, pb = DATA / "metrics_a.png", DATA / "metrics_b.png"
    if not pa.exists() or not pb.exists():
        a, b = make_pictures()
        Image.fromarray(a, "RGB").save(pa)
        Image.fromarray(b, "RGB").save(pb)
    a = np.asarray(Image.open(pa).convert("RGB"), dtype=np.float64) / 255.0
    b = np.asarray(Image.open(pb).convert("RGB"), dtype=np.float64) / 255.0
    weights = np.array([0.299, 0.587, 0.114])
    ssim = structural_similarity(a @ weights, b @ weights, data_range=1.0)
    psnr = peak_signal_noise_ratio(a, b, data_range=1.0)
    diff = np.abs(a - b)
    over = np.mean(np.max(np.round(diff * 255), axis=-1) > 1)
    print(f"ssim {ssim:.6f}\npsnr {psnr:.6f}\nmax {diff.reshape(-1, 3).max(0)}\nmean {diff.reshape(-1, 3).mean(0)}"
          f"\nover_1_255 {over:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
