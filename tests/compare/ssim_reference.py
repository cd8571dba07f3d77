#!/usr/bin/env python3
"""SSIM of image pairs by scikit-image, the independent reference of tests/compare/ssim_test.cpp.

Usage: ssim_reference.py LIST. Each line of LIST is "name width height channels a.f32 b.f32":
two images as raw little-endian float32, rows top first, channels interleaved. For each pair
it prints "name interior full":

  interior  skimage.metrics.structural_similarity with Wang et al. (2004)'s parameters: an
            11 x 11 Gaussian window of sigma 1.5 (scikit-image truncates at 3.5 sigma: radius
            5), K1 = 0.01, K2 = 0.03, population covariance, data range 1. scikit-image
            averages the map over the pixels at least 5 from every border, where the window
            lies inside the image (its border mode, reflect, then changes nothing); with
            several channels, the mean of the per-channel means.
  full      the same map where the window is cut at the border and renormalised (shadelab's
            convention, src/analysis/compare/ssim.h), averaged over every pixel: scipy's
            Gaussian filter with zero padding divided by the same filter of ones.

Exits 3 with a message when scikit-image or scipy cannot be imported.
"""
import sys

try:
    import numpy as np
    from scipy import ndimage
    from skimage.metrics import structural_similarity
except ImportError as e:  # the test reports this; it must not pass without the reference
    print(f"ssim_reference.py: cannot import scikit-image/scipy ({e}); run .ci/install-deps "
          "(Debian's python3-skimage)", file=sys.stderr)
    sys.exit(3)

SIGMA, TRUNCATE, K1, K2, DATA_RANGE = 1.5, 3.5, 0.01, 0.03, 1.0


def load(path, w, h, c):
    return np.fromfile(path, dtype="<f4").reshape(h, w, c).astype(np.float64)


def renormalised_ssim_map(x, y):
    def blur(p):
        return ndimage.gaussian_filter(p, SIGMA, mode="constant", cval=0.0, truncate=TRUNCATE)

    weight = blur(np.ones_like(x))
    mx, my = blur(x) / weight, blur(y) / weight
    vx = blur(x * x) / weight - mx * mx
    vy = blur(y * y) / weight - my * my
    cxy = blur(x * y) / weight - mx * my
    c1, c2 = (K1 * DATA_RANGE) ** 2, (K2 * DATA_RANGE) ** 2
    return ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2))


def main():
    with open(sys.argv[1]) as f:
        for line in f:
            if not line.strip():
                continue
            name, w, h, c, pa, pb = line.split()
            w, h, c = int(w), int(h), int(c)
            a, b = load(pa, w, h, c), load(pb, w, h, c)
            args = dict(gaussian_weights=True, sigma=SIGMA, use_sample_covariance=False,
                        data_range=DATA_RANGE, K1=K1, K2=K2)
            if c == 1:
                interior = structural_similarity(a[:, :, 0], b[:, :, 0], **args)
            else:  # per channel, then the mean of the channels' means, as shadelab pools them
                interior = structural_similarity(a, b, channel_axis=2, **args)
            full = np.mean([renormalised_ssim_map(a[:, :, k], b[:, :, k]).mean() for k in range(c)])
            print(f"{name} {interior:.12f} {full:.12f}")


main()
