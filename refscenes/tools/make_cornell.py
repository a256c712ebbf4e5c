#!/usr/bin/env python3
"""Writes refscenes/cornell_box.json from the measured Cornell box data in refscenes/data/.

Every surface of the geometry CSV becomes a two-triangle mesh (the measured walls are not exact
parallelograms); the paints are the measured reflectance columns; the light quad emits the
measured spectrum as an area light (M = π·I/A for the intensity I along its normal) with an
emitting quad for the camera to see. The camera is the one of the Cornell data page (position 278, 273, -800,
looking along +z, 35 mm lens with a 25 mm film → vertical fov 2·atan(12.5/35) = 39.3°)."""
import csv, json, math, os, collections

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
quads = collections.OrderedDict()
with open(os.path.join(root, "data", "cornell_box_geometry_mm.csv")) as f:
    for row in csv.DictReader(f):
        # Mirrored in x (x → 556 − x): the data is right-handed, our camera (like POV-Ray's) is
        # left-handed, and mirroring shows the box as photographed, red wall on the left.
        quads.setdefault(row["surface"], []).append([round(556.0 - float(row["x"]), 3), float(row["y"]), float(row["z"])])

def paint(name):
    if "red" in name: return "red"
    if "green" in name: return "green"
    return "white"

objects = []
for name, pts in quads.items():
    if name == "light":
        continue
    objects.append({"type": "mesh", "name": name, "positions": pts, "triangles": [[0, 1, 2], [0, 2, 3]],
                    "material": paint(name)})
light = quads["light"]
p0, p1, p3 = light[0], light[1], light[3]
e1 = [p1[i] - p0[i] for i in range(3)]
e2 = [p3[i] - p0[i] for i in range(3)]
n_y = e1[2] * e2[0] - e1[0] * e2[2]  # y of e1 × e2
if n_y > 0:  # it must emit downwards
    e1, e2 = e2, e1
area = math.hypot(e1[0], e1[2]) * math.hypot(e2[0], e2[2])
intensity = 2.0e4  # the lamp spectrum's scale as intensity along the normal (the former point light)
exitance = math.pi * intensity / area
objects.append({"type": "quad", "name": "light", "corner": p0, "edge1": e1, "edge2": e2, "material": "lamp_panel"})
scene = {
    "description": "The Cornell box from its measured geometry and spectral reflectances, lit by its measured "
                   "light as an area light (soft shadows, the measured emission spectrum). "
                   "Direct lighting only: interreflection is the radiosity issue's.",
    "camera": {"position": [278, 273, -800], "look_at": [278, 273, 0], "up": [0, 1, 0],
               "fov": round(2 * math.degrees(math.atan(12.5 / 35)), 4), "resolution": [160, 160]},
    "spectra": {
        "white_paint": {"file": "data/cornell_box_reflectance.csv", "column": "white"},
        "green_paint": {"file": "data/cornell_box_reflectance.csv", "column": "green"},
        "red_paint": {"file": "data/cornell_box_reflectance.csv", "column": "red"},
        "lamp": {"file": "data/cornell_box_light_emission.csv", "outside": "zero"},
    },
    "materials": dict({m: {"model": "lambert", "kd": f"{m}_paint", "ka": f"{m}_paint"} for m in ("white", "green", "red")},
                      lamp_panel={"model": "lambert", "emission": {"spectrum": "lamp", "scale": round(exitance / math.pi, 6)}}),
    "lights": [
        {"type": "ambient", "name": "fill", "Ea": {"spectrum": "lamp", "scale": 0.002}},
        {"type": "area", "name": "lamp", "shape": "quad", "corner": p0, "edge1": e1, "edge2": e2,
         "M": {"spectrum": "lamp", "scale": round(exitance, 6)}, "samples": 16},
    ],
    "objects": objects,
    "render": {"wavelengths": 8, "spp": 16, "seed": 1},
    "compare": {"max_mean_delta_e": 2.0, "max_p99_delta_e": 10.0, "spp": 16,
                "reason": "measured spectra reduced to RGB for POV-Ray: products of non-flat spectra are not RGB "
                          "products, so the colours differ by a few ΔE00 (fidelity table); the area light is one "
                          "cos θ_Q light per stratum in POV-Ray. Measured at 16 spp: mean 1.28, p99 6.2"},
}
with open(os.path.join(root, "cornell_box.json"), "w") as f:
    json.dump(scene, f, indent=1)
    f.write("\n")
