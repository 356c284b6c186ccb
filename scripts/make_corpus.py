"""Generate the bundled 50-field corpus ``data/fields/fields.geojson`` (paper tab:corpus).

The recipe is the original study's (spec data.md §10, decision D-45): ten rectangles, ten
L-shapes and five hand-made "real" outlines are deterministic; ten irregular near-convex and
fifteen irregular concave fields (ten of them with one or two round obstacles) are drawn from
one ``numpy.random.default_rng(0xF1E1D)`` stream in a fixed order. The polygons are written
exactly as generated: five concave fields have obstacles that cross their outline, and the
loader repairs them (``ctlib.fields_io``). Coordinates are local metres.

It also writes the five-field farm of the time budget (fig:f11, data.md §10.4),
``data/fields/farm_5field.geojson``: the five largest fields side by side along a road, with
the chosen road legs. Run from the repository root::

    python scripts/make_corpus.py            # rewrites both files
    python scripts/make_corpus.py --check    # exit 1 if a committed file differs
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

SEED = 0xF1E1D  # spec models.md §0: field corpus generator
OUT = Path(__file__).resolve().parents[1] / "data" / "fields" / "fields.geojson"
FARM_OUT = OUT.with_name("farm_5field.geojson")
#: Five-field farm of fig:f11 (data.md §10.4): the five largest fields, in tour order.
FARM_IDS = ("field_010", "field_020", "field_019", "field_009", "field_044")
#: Road legs depot -> 010 -> 020 -> 019 -> 009 -> 044 -> depot [m] (chosen layout, D-13).
FARM_ROAD_LEGS_M = (200, 220, 200, 240, 220, 240)
FARM_GAP_M = 40.0  # spacing of the fields' bounding boxes along the farm road [m]

RECTANGLES_M = [
    (50, 100),
    (75, 100),
    (100, 100),
    (50, 200),
    (60, 150),
    (80, 200),
    (100, 200),
    (120, 200),
    (150, 200),
    (200, 400),
]
# (w, h, cut_w, cut_h): the top-right corner cut_w x cut_h is removed.
L_SHAPES_M = [
    (100, 100, 30, 30),
    (120, 100, 40, 30),
    (150, 120, 50, 40),
    (100, 80, 25, 35),
    (200, 150, 60, 50),
    (140, 100, 30, 50),
    (180, 140, 80, 60),
    (160, 110, 40, 30),
    (220, 180, 100, 70),
    (250, 200, 120, 80),
]

Ring = list[tuple[float, float]]


def _shoelace_m2(ring: Ring) -> float:
    xy = np.asarray(ring, dtype=float)
    x, y = xy[:, 0], xy[:, 1]
    return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _real_shapes() -> list[tuple[Ring, str]]:
    quarter_t = np.linspace(0, np.pi / 2, 12)
    peanut_t = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    peanut_r = 80 + 30 * np.cos(2 * peanut_t)
    return [
        ([(0, 0), (320, -10), (340, 30), (15, 35)], "river-edge strip"),
        ([(0, 0), (180, 0), (160, 110), (20, 110)], "road-frontage trapezoid"),
        ([(0, 0), (150, 0), (180, 80), (90, 140), (-20, 80)], "pentagon"),
        (
            [
                (0.0, 0.0),
                *list(
                    zip(
                        (120 * np.cos(quarter_t)).tolist(),
                        (120 * np.sin(quarter_t)).tolist(),
                        strict=True,
                    )
                ),
            ],
            "quarter circle, radius 120 m",
        ),
        (
            list(
                zip(
                    (peanut_r * np.cos(peanut_t)).tolist(),
                    (peanut_r * np.sin(peanut_t)).tolist(),
                    strict=True,
                )
            ),
            "two-lobe peanut",
        ),
    ]


def generate(seed: int = SEED) -> list[dict]:
    """The 50 fields as GeoJSON feature dicts, in id order (field_001 ... field_050)."""
    rng = np.random.default_rng(seed)
    fields: list[tuple[str, Ring, list[Ring], str]] = []
    for w, h in RECTANGLES_M:
        fields.append(("rectangle", [(0, 0), (w, 0), (w, h), (0, h)], [], f"{w} x {h} m"))
    for w, h, cw, ch in L_SHAPES_M:
        ring = [(0, 0), (w, 0), (w, h - ch), (w - cw, h - ch), (w - cw, h), (0, h)]
        fields.append(("L_shape", ring, [], f"{w} x {h} m, {cw} x {ch} m corner removed"))

    # Random stream: all convex fields first, then all concave fields (draw order of data.md §10.2).
    random_fields: list[tuple[str, Ring, list[Ring], str]] = []
    for _ in range(10):
        n = int(rng.integers(6, 12))
        r = float(rng.uniform(40, 110))
        angles = np.sort(rng.uniform(0, 2 * np.pi, n))
        radii = rng.uniform(0.7 * r, r, n)
        ring = list(
            zip((radii * np.cos(angles)).tolist(), (radii * np.sin(angles)).tolist(), strict=True)
        )
        random_fields.append(("irregular_convex", ring, [], f"{n}-gon, radius {r:.1f} m"))
    hole_t = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    for k in range(15):
        n = int(rng.integers(8, 16))
        r = float(rng.uniform(50, 130))
        c = float(rng.uniform(0.20, 0.55))
        angles = np.sort(rng.uniform(0, 2 * np.pi, n))
        radii = np.empty(n)
        for i in range(n):  # one draw per vertex, plus a notch draw right after odd vertices
            b = float(rng.uniform(0.85 * r, r))
            if i % 2 == 1:
                b *= 1 - c * float(rng.uniform(0.4, 0.9))
            radii[i] = b
        ring = list(
            zip((radii * np.cos(angles)).tolist(), (radii * np.sin(angles)).tolist(), strict=True)
        )
        n_holes = 0 if k <= 4 else (1 if k <= 9 else 2)
        holes: list[Ring] = []
        for _ in range(n_holes):
            hr = float(rng.uniform(5, 12))
            cx = float(rng.uniform(-0.3 * r, 0.3 * r))
            cy = float(rng.uniform(-0.3 * r, 0.3 * r))
            holes.append(
                list(
                    zip(
                        (cx + hr * np.cos(hole_t)).tolist(),
                        (cy + hr * np.sin(hole_t)).tolist(),
                        strict=True,
                    )
                )
            )
        text = f"star-shaped {n}-gon, radius {r:.1f} m, notch depth {c:.2f}"
        if n_holes:
            text += f", {n_holes} round obstacle{'s' if n_holes > 1 else ''}"
        random_fields.append(("irregular_concave", ring, holes, text))
    fields.extend(random_fields)
    fields.extend(("real_shape", ring, [], text) for ring, text in _real_shapes())

    features = []
    for idx, (shape_class, shell, holes, text) in enumerate(fields, start=1):
        area_m2 = _shoelace_m2(shell) - sum(_shoelace_m2(h) for h in holes)
        rings = [
            [[float(x), float(y)] for x, y in ring] + [[float(ring[0][0]), float(ring[0][1])]]
            for ring in [shell, *holes]
        ]
        features.append(
            {
                "type": "Feature",
                "properties": {
                    "id": f"field_{idx:03d}",
                    "shape_class": shape_class,
                    "nominal_area_ha": round(area_m2 / 1e4, 4),
                    "description": text,
                },
                "geometry": {"type": "Polygon", "coordinates": rings},
            }
        )
    return features


def render(seed: int = SEED) -> str:
    """The GeoJSON text of the corpus (stable: fixed key order, one feature per line)."""
    head = {
        "type": "FeatureCollection",
        "name": "cabletract_field_corpus",
        # Non-standard but widely read: declares the local metric frame (no geographic CRS).
        "crs": {"type": "name", "properties": {"name": "LOCAL_METRES"}},
        "generator": f"scripts/make_corpus.py, numpy default_rng({seed:#x})",
    }
    lines = json.dumps(head)[:-1] + ', "features": [\n'
    body = ",\n".join(json.dumps(f) for f in generate(seed))
    return lines + body + "\n]}\n"


def farm_features(seed: int = SEED) -> list[dict]:
    """The five farm fields, laid out side by side along a road (no overlaps)."""
    by_id = {f["properties"]["id"]: f for f in generate(seed)}
    out, left_m = [], 0.0
    for fid in FARM_IDS:
        feat = json.loads(json.dumps(by_id[fid]))
        rings = feat["geometry"]["coordinates"]
        xy = np.asarray(rings[0])
        dx, dy = left_m - xy[:, 0].min(), -xy[:, 1].min()
        feat["geometry"]["coordinates"] = [[[x + dx, y + dy] for x, y in r] for r in rings]
        left_m += float(xy[:, 0].max() - xy[:, 0].min()) + FARM_GAP_M
        out.append(feat)
    return out


def render_farm(seed: int = SEED) -> str:
    """GeoJSON text of the five-field farm, with its road legs as a foreign member."""
    head = {
        "type": "FeatureCollection",
        "name": "cabletract_five_field_farm",
        "crs": {"type": "name", "properties": {"name": "LOCAL_METRES"}},
        "road_legs_m": list(FARM_ROAD_LEGS_M),
        "road_legs_note": "depot -> fields in file order -> depot; chosen layout (decision D-13)",
    }
    body = ",\n".join(json.dumps(f) for f in farm_features(seed))
    return json.dumps(head)[:-1] + ', "features": [\n' + body + "\n]}\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--check", action="store_true", help="compare with the file, write nothing")
    args = parser.parse_args(argv)
    outputs = {args.out: render(), args.out.with_name(FARM_OUT.name): render_farm()}
    if args.check:
        same = {path: path.exists() and path.read_text() == text for path, text in outputs.items()}
        for path, ok in same.items():
            print(f"{path}: {'identical' if ok else 'DIFFERS'}")
        return 0 if all(same.values()) else 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    for path, text in outputs.items():
        path.write_text(text)
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
