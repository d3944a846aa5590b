"""Preview renders of mien's shipped head, for looking at it while working on headgen.

Reads a GLB with morph targets (dense or sparse accessors), applies target weights and
draws it with a tiny z-buffered rasteriser: "real" (Lambert key and fill light, a little
specular, skin tones) and "drawing" (two flat tones per material and outlines at depth,
crease and material edges). The camera is on +Z looking at the origin, so the
character's left (+X) is on the image's right.

Usage: python3 tools/headgen/preview.py [assets/faces/head.glb] [/tmp/headgen-preview]
Needs numpy and Pillow. Writes one PNG per expression and style, and sheet_<style>.png.
"""
import json
import os
import struct
import sys

import numpy as np
from PIL import Image

EXPRESSIONS = {
    "neutral": {},
    "smile": {"mouthSmileLeft": 1, "mouthSmileRight": 1, "cheekSquintLeft": 0.5, "cheekSquintRight": 0.5},
    "smile_left": {"mouthSmileLeft": 1},
    "jaw_open_0.6": {"jawOpen": 0.6},
    "blink": {"eyeBlinkLeft": 1, "eyeBlinkRight": 1},
    "surprise": {"browInnerUp": 1, "browOuterUpLeft": 1, "browOuterUpRight": 1,
                 "eyeWideLeft": 1, "eyeWideRight": 1, "jawOpen": 0.35},
    "anger": {"browDownLeft": 1, "browDownRight": 1, "mouthFrownLeft": 0.7, "mouthFrownRight": 0.7,
              "eyeSquintLeft": 0.5, "eyeSquintRight": 0.5, "mouthPressLeft": 0.5, "mouthPressRight": 0.5},
    "funnel": {"mouthFunnel": 1},
    "sad": {"browInnerUp": 1, "mouthFrownLeft": 1, "mouthFrownRight": 1, "mouthShrugLower": 0.4},
    "look_left": {"eyeLookOutLeft": 1, "eyeLookInRight": 1},
    "tongue_out": {"jawOpen": 0.5, "tongueOut": 1},
    "wink_left": {"eyeBlinkLeft": 1, "mouthSmileLeft": 0.6, "cheekSquintLeft": 1},
}


def load(path):
    """Returns (target names, primitives) of the GLB's first mesh."""
    data = open(path, "rb").read()
    json_len = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_len])
    binary = data[20 + json_len + 8:]

    def accessor(i):
        a = doc["accessors"][i]
        n = a["count"]
        comps = {"SCALAR": 1, "VEC3": 3}[a["type"]]
        dt = np.dtype({5126: np.float32, 5123: np.uint16, 5125: np.uint32}[a["componentType"]])
        out = np.zeros((n, comps), dt)
        if "bufferView" in a:
            v = doc["bufferViews"][a["bufferView"]]
            off = v.get("byteOffset", 0) + a.get("byteOffset", 0)
            stride = v.get("byteStride", comps * dt.itemsize)
            for k in range(comps):
                out[:, k] = np.ndarray((n,), dt, binary, off + k * dt.itemsize, (stride,))
        if "sparse" in a:
            s = a["sparse"]
            iv = doc["bufferViews"][s["indices"]["bufferView"]]
            it = np.dtype({5121: np.uint8, 5123: np.uint16, 5125: np.uint32}[s["indices"]["componentType"]])
            idx = np.frombuffer(binary, it, s["count"], iv.get("byteOffset", 0) + s["indices"].get("byteOffset", 0))
            vv = doc["bufferViews"][s["values"]["bufferView"]]
            val = np.frombuffer(binary, dt, s["count"] * comps, vv.get("byteOffset", 0) + s["values"].get("byteOffset", 0))
            out[idx.astype(np.int64)] = val.reshape(-1, comps)
        return out if comps > 1 else out[:, 0]

    mesh = doc["meshes"][0]
    prims = []
    for p in mesh["primitives"]:
        mat = doc["materials"][p["material"]]
        prims.append({
            "name": mat["name"],
            "color": np.array(mat["pbrMetallicRoughness"]["baseColorFactor"][:3]),
            "pos": accessor(p["attributes"]["POSITION"]).astype(np.float64),
            "nor": accessor(p["attributes"]["NORMAL"]).astype(np.float64),
            "idx": accessor(p["indices"]).astype(np.int64).reshape(-1, 3),
            "tp": [accessor(t["POSITION"]).astype(np.float64) for t in p["targets"]],
            "tn": [accessor(t["NORMAL"]).astype(np.float64) for t in p["targets"]],
        })
    return mesh["extras"]["targetNames"], prims


def to_srgb(lin):
    lin = np.clip(lin, 0, None)
    return np.clip(np.where(lin <= 0.0031308, lin * 12.92, 1.055 * lin ** (1 / 2.4) - 0.055), 0, 1)


def render(names, prims, weights, out, style="real", size=560, yaw=0.0, pitch=0.0, width_m=0.26, distance_m=0.75):
    """Renders the head with the given target weights to `out` (PNG)."""
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    rot = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]]) @ np.array([[1, 0, 0], [0, cp, -sp], [0, sp, cp]])
    focal = (size / 2) / (width_m / (2 * distance_m))
    zbuf = np.full((size, size), np.inf)
    nbuf = np.zeros((size, size, 3))
    ibuf = np.full((size, size), -1)
    for pi, p in enumerate(prims):
        pos, nor = p["pos"].copy(), p["nor"].copy()
        for name, w in weights.items():
            k = names.index(name)
            pos += w * p["tp"][k]
            nor += w * p["tn"][k]
        nor /= np.linalg.norm(nor, axis=1, keepdims=True) + 1e-12
        pos, nor = pos @ rot.T, nor @ rot.T
        z = distance_m - pos[:, 2]
        sx = size / 2 + focal * pos[:, 0] / z
        sy_ = size / 2 - focal * pos[:, 1] / z
        for t in p["idx"]:
            xs, ys, zs = sx[t], sy_[t], z[t]
            area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0])
            if area >= 0:  # back face (counter-clockwise in the world is clockwise on screen)
                continue
            x0, x1 = max(int(xs.min()), 0), min(int(np.ceil(xs.max())), size - 1)
            y0, y1 = max(int(ys.min()), 0), min(int(np.ceil(ys.max())), size - 1)
            if x0 > x1 or y0 > y1:
                continue
            gx, gy = np.meshgrid(np.arange(x0, x1 + 1) + 0.5, np.arange(y0, y1 + 1) + 0.5)
            w0 = ((xs[1] - gx) * (ys[2] - gy) - (xs[2] - gx) * (ys[1] - gy)) / area
            w1 = ((xs[2] - gx) * (ys[0] - gy) - (xs[0] - gx) * (ys[2] - gy)) / area
            w2 = 1 - w0 - w1
            zz = w0 * zs[0] + w1 * zs[1] + w2 * zs[2]
            sub = zbuf[y0:y1 + 1, x0:x1 + 1]
            m = (w0 >= 0) & (w1 >= 0) & (w2 >= 0) & (zz < sub)
            if not m.any():
                continue
            sub[m] = zz[m]
            n = w0[..., None] * nor[t[0]] + w1[..., None] * nor[t[1]] + w2[..., None] * nor[t[2]]
            nbuf[y0:y1 + 1, x0:x1 + 1][m] = n[m]
            ibuf[y0:y1 + 1, x0:x1 + 1][m] = pi
    img = np.tile(np.array([0.86, 0.89, 0.93]), (size, size, 1))
    cover = ibuf >= 0
    n = nbuf / (np.linalg.norm(nbuf, axis=2, keepdims=True) + 1e-12)
    base = np.zeros((size, size, 3))
    for pi, p in enumerate(prims):
        base[ibuf == pi] = p["color"]
    key = np.array([-0.45, 0.55, 0.7]) / np.linalg.norm([-0.45, 0.55, 0.7])
    lam = np.clip(n @ key, 0, 1)[..., None]
    if style == "real":
        fill = np.clip(n @ (np.array([0.5, 0.1, 0.8]) / np.linalg.norm([0.5, 0.1, 0.8])), 0, 1)[..., None]
        half = (key + [0, 0, 1]) / np.linalg.norm(key + [0, 0, 1])
        lin = base * (0.18 + 0.75 * lam + 0.25 * fill) + 0.25 * np.clip(n @ half, 0, 1)[..., None] ** 40
        img[cover] = to_srgb(lin)[cover]
    else:
        img[cover] = to_srgb(base * np.where(lam > 0.45, 1.0, 0.78))[cover]
        depth = np.where(cover, zbuf, 0.0)
        edge = np.zeros((size, size), bool)
        for dy, dx in [(0, 1), (1, 0)]:
            a, b = (slice(0, size - dy), slice(0, size - dx)), (slice(dy, size), slice(dx, size))
            ca, cb = cover[a], cover[b]
            e = (ca != cb) | (ca & cb & ((np.abs(depth[a] - depth[b]) > 0.004)
                                         | ((n[a] * n[b]).sum(-1) < 0.6) | (ibuf[a] != ibuf[b])))
            edge[a] |= e
            edge[b] |= e
        img[edge] = [0.15, 0.1, 0.1]
    Image.fromarray((img * 255).astype(np.uint8)).save(out)


def main():
    glb = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../assets/faces/head.glb")
    out = sys.argv[2] if len(sys.argv) > 2 else "/tmp/headgen-preview"
    os.makedirs(out, exist_ok=True)
    names, prims = load(glb)
    for style in ["real", "drawing"]:
        tiles = []
        for key, weights in EXPRESSIONS.items():
            path = os.path.join(out, f"{key}_{style}.png")
            render(names, prims, weights, path, style)
            tiles.append(Image.open(path).crop((90, 150, 470, 530)))
        sheet = Image.new("RGB", (380 * 4, 380 * ((len(tiles) + 3) // 4)))
        for i, tile in enumerate(tiles):
            sheet.paste(tile, ((i % 4) * 380, (i // 4) * 380))
        sheet.save(os.path.join(out, f"sheet_{style}.png"))
        print(f"{out}/sheet_{style}.png")


if __name__ == "__main__":
    main()
