#!/usr/bin/env python3
"""Pictures of the geometry gallery for the manual.

Writes each case's reference surface with `ssmesh gallery NAME -o FILE.stl`,
then draws it with a small software rasteriser (orthographic view, flat
shading, a colour per patch, some patches left out to see inside) into
doc/Semistructured_mesh_3/fig/gallery_NAME.png.

usage: scripts/render_gallery.py PATH/TO/ssmesh [CASE ...]
Needs numpy (Debian: python3-numpy).
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

import numpy as np

# case: (azimuth, elevation in degrees, patches left out)
VIEWS = {
    "box_cylinder": (-60, 30, {"ceiling", "side_left"}),
    "leaned_cylinder": (-60, 30, {"ceiling", "symmetry"}),
    "flat_plate": (-60, 35, {"front", "farfield"}),
    "cylinder_slab": (-60, 45, {"front"}),
    "annular_cascade": (70, 30, {"casing", "periodic_upper"}),
    "turbine_vane": (80, 55, {"shroud", "periodic_upper"}),
    "half_nacelle": (60, 20, {"farfield", "inlet", "outlet"}),
    "transition_duct": (-55, 25, set()),
    "lobed_mixer": (-130, 25, {"casing", "outlet", "inlet_bypass"}),
    "wing_pylon_nacelle": (-140, -25, {"farfield", "inlet", "outlet", "symmetry"}),
}
PALETTE = np.array([[214, 96, 77], [67, 147, 195], [102, 189, 99], [253, 174, 97], [153, 112, 171],
                    [90, 180, 172], [244, 165, 130], [140, 140, 140], [222, 119, 174], [166, 217, 106]])


def read_stl(path):
    triangles, patches, names, corners = [], [], [], []
    with open(path) as stl:
        for line in stl:
            words = line.split()
            if not words:
                continue
            if words[0] == "solid":
                names.append(words[1])
            elif words[0] == "vertex":
                corners.append([float(w) for w in words[1:4]])
            elif words[0] == "endloop":
                triangles.append(corners)
                patches.append(len(names) - 1)
                corners = []
    return np.array(triangles), np.array(patches), names


def write_png(path, image):
    height, width, _ = image.shape
    raw = b"".join(b"\x00" + image[row].tobytes() for row in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as png:
        png.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                  chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def render(stl, png, azimuth, elevation, hidden, width=480, height=320):
    triangles, patches, names = read_stl(stl)
    keep = np.array([names[p] not in hidden for p in patches])
    triangles, patches = triangles[keep], patches[keep]
    a, e = np.radians(azimuth), np.radians(elevation)
    toward_camera = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    right = np.array([-np.sin(a), np.cos(a), 0.0])
    up = np.cross(toward_camera, right)
    points = triangles.reshape(-1, 3)
    points = points - points.mean(axis=0)
    x, y, depth = points @ right, points @ up, points @ toward_camera
    scale = 0.92 * min(width / (x.max() - x.min()), height / (y.max() - y.min()))
    px = ((x - (x.max() + x.min()) / 2) * scale + width / 2).reshape(-1, 3)
    py = (height / 2 - (y - (y.max() + y.min()) / 2) * scale).reshape(-1, 3)
    depth = depth.reshape(-1, 3)
    normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    normals /= np.linalg.norm(normals, axis=1)[:, None] + 1e-300
    shade = 0.35 + 0.65 * np.abs(normals @ toward_camera)
    image = np.full((height, width, 3), 255, np.uint8)
    nearest = np.full((height, width), -np.inf)
    for t in range(len(px)):
        xs, ys, zs = px[t], py[t], depth[t]
        x0, x1 = max(int(np.floor(xs.min())), 0), min(int(np.ceil(xs.max())), width - 1)
        y0, y1 = max(int(np.floor(ys.min())), 0), min(int(np.ceil(ys.max())), height - 1)
        if x1 < x0 or y1 < y0:
            continue
        det = (ys[1] - ys[2]) * (xs[0] - xs[2]) + (xs[2] - xs[1]) * (ys[0] - ys[2])
        if abs(det) < 1e-12:
            continue
        gx, gy = np.meshgrid(np.arange(x0, x1 + 1) + 0.5, np.arange(y0, y1 + 1) + 0.5)
        l0 = ((ys[1] - ys[2]) * (gx - xs[2]) + (xs[2] - xs[1]) * (gy - ys[2])) / det
        l1 = ((ys[2] - ys[0]) * (gx - xs[2]) + (xs[0] - xs[2]) * (gy - ys[2])) / det
        l2 = 1 - l0 - l1
        inside = (l0 >= 0) & (l1 >= 0) & (l2 >= 0)
        z = l0 * zs[0] + l1 * zs[1] + l2 * zs[2]
        window = nearest[y0:y1 + 1, x0:x1 + 1]
        inside &= z > window
        window[inside] = z[inside]
        image[y0:y1 + 1, x0:x1 + 1][inside] = (PALETTE[patches[t] % len(PALETTE)] * shade[t]).astype(np.uint8)
    write_png(png, image)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    ssmesh = sys.argv[1]
    cases = sys.argv[2:] or list(VIEWS)
    figures = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "doc", "Semistructured_mesh_3", "fig")
    os.makedirs(figures, exist_ok=True)
    with tempfile.TemporaryDirectory() as scratch:
        for case in cases:
            stl = os.path.join(scratch, case + ".stl")
            subprocess.run([ssmesh, "gallery", case, "-o", stl], check=True, stdout=subprocess.DEVNULL)
            azimuth, elevation, hidden = VIEWS[case]
            png = os.path.join(figures, "gallery_" + case + ".png")
            render(stl, png, azimuth, elevation, hidden)
            print(png)


if __name__ == "__main__":
    main()
