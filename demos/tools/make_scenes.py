#!/usr/bin/env python3
"""Writes the built-in scenes to demos/scenes/*.json (format tumble-scene/1, docs/scenes.md).

The committed .json files are what `tumble run` reads; this script only saves typing out the
bigger ones (pyramid, pile) by hand and keeps the geometry exact (touching stacks, the cone's
resting height, the slope's tilt). Run it from anywhere: python3 demos/tools/make_scenes.py
"""

import json
import math
import pathlib
import random

SCENES_DIR = pathlib.Path(__file__).resolve().parent.parent / "scenes"
DT = 1.0 / 60.0


def floor():
    # A large static box whose top face is the plane y = 0, never an infinite plane: FCL's
    # half-space gets cone contacts wrong (docs/collision.md, FCL 0.7 caveats).
    return {"name": "floor", "type": "static", "shape": {"box": {"half_extents": [50.0, 0.5, 50.0]}},
            "position": [0.0, -0.5, 0.0]}


def cube(name, position, size=1.0, **extra):
    body = {"name": name, "shape": {"box": {"size": [size, size, size]}}, "position": position}
    body.update(extra)
    return body


def about_axis(axis, angle):
    """[w, x, y, z] for a rotation of `angle` radians about the unit vector `axis`."""
    s = math.sin(angle / 2.0)
    return [math.cos(angle / 2.0), axis[0] * s, axis[1] * s, axis[2] * s]


def rotate(q, v):
    """v rotated by the unit quaternion q = [w, x, y, z]."""
    w, x, y, z = q
    # t = 2 (q_vec x v); v' = v + w t + q_vec x t
    t = [2.0 * (y * v[2] - z * v[1]), 2.0 * (z * v[0] - x * v[2]), 2.0 * (x * v[1] - y * v[0])]
    return [v[0] + w * t[0] + (y * t[2] - z * t[1]),
            v[1] + w * t[1] + (z * t[0] - x * t[2]),
            v[2] + w * t[2] + (x * t[1] - y * t[0])]


def scene(name, description, bodies, duration, **world):
    settings = {"gravity": [0.0, -9.81, 0.0], "dt": DT, "duration": duration}
    settings.update(world)
    return {"format": "tumble-scene/1", "name": name, "description": description,
            "world": settings, "bodies": bodies}


def tutorial():
    bodies = [floor()]
    spins = [[0.0, 2.0, 0.0], [1.0, 0.0, 0.5], [0.3, 1.5, -0.7]]
    for i, size in enumerate([0.5, 1.0, 1.5]):
        bodies.append(cube(f"cube-{size:g}m", [-6.0 + 2.0 * i, 2.0, 0.0], size, mass=1.0,
                           angular_velocity=spins[i], linear_damping=0.2, angular_damping=0.2))
    bodies.append({"name": "solid-sphere", "shape": {"sphere": {"radius": 0.5}}, "mass": 1.0,
                   "position": [0.0, 2.0, 0.0], "angular_velocity": [0.0, 0.0, -3.0],
                   "linear_damping": 0.2, "angular_damping": 0.2})
    bodies.append({"name": "hollow-sphere", "shape": {"sphere": {"radius": 0.5, "hollow": True}},
                   "mass": 1.0, "position": [2.0, 2.0, 0.0], "angular_velocity": [0.0, 0.0, -3.0],
                   "linear_damping": 0.2, "angular_damping": 0.2})
    for i, (radius, height) in enumerate([(0.5, 1.0), (0.3, 1.2)]):
        bodies.append({"name": f"cone-{i + 1}", "shape": {"cone": {"radius": radius, "height": height}},
                       "mass": 1.0, "position": [4.0 + 2.0 * i, 2.0, 0.0],
                       "angular_velocity": [0.5, 2.0, 0.0], "linear_damping": 0.2,
                       "angular_damping": 0.2})
    return scene("tutorial",
                 "the angular-motion chapter's scene: cubes of three sizes, solid and hollow spheres "
                 "and cones spinning above a floor, with the chapter's integrator and damping",
                 bodies, 10.0, integrator="tutorial", rotation_update="tutorial",
                 damping_model="per_frame")


def tower():
    bodies = [floor()] + [cube(f"cube-{i}", [0.0, 0.5 + i, 0.0]) for i in range(10)]
    return scene("tower", "10 unit cubes stacked on the floor, each exactly touching the next",
                 bodies, 10.0)


def pyramid():
    bodies = [floor()]
    base = 10
    for row in range(base):
        count = base - row
        for i in range(count):
            x = (i - (count - 1) / 2.0) * 1.0
            bodies.append(cube(f"cube-{row}-{i}", [x, 0.5 + row, 0.0]))
    return scene("pyramid", "a pyramid of 55 unit cubes, 10 along its base, resting on the floor",
                 bodies, 10.0)


def dzhanibekov():
    box = {"name": "box", "shape": {"box": {"size": [1.0, 2.0, 3.0]}}, "mass": 1.0,
           "angular_velocity": [0.01, 5.0, 0.01]}
    return scene("dzhanibekov",
                 "a 1 x 2 x 3 m box spun about its intermediate axis flips every few seconds",
                 [box], 60.0, gravity=[0.0, 0.0, 0.0])


def cradle():
    radius = 0.5
    bodies = []
    for i in range(5):
        bodies.append({"name": f"ball-{i + 1}", "shape": {"sphere": {"radius": radius}}, "mass": 1.0,
                       "position": [2.0 * radius * i, 0.0, 0.0],
                       "linear_velocity": [0.0, 0.0, 0.0],
                       "friction": 0.0, "restitution": 1.0})
    # The first ball starts touching its neighbour and moving into it: the impact is immediate.
    # 2 m/s is above the 1 m/s restitution threshold, below which contacts do not bounce.
    bodies[0]["linear_velocity"] = [2.0, 0.0, 0.0]
    return scene("cradle",
                 "Newton's cradle without strings: 5 equal touching spheres, restitution 1, no "
                 "gravity; the first hits the row at 2 m/s",
                 bodies, 10.0, gravity=[0.0, 0.0, 0.0])


def slope():
    angle = math.radians(27.5)
    tilt = about_axis([0.0, 0.0, 1.0], angle)
    half = [5.0, 0.25, 2.0]
    centre = [0.0, 2.6, 0.0]
    ramp = {"name": "slope", "type": "static", "shape": {"box": {"half_extents": half}},
            "position": centre, "orientation": tilt, "friction": 0.5}
    # The block sits on the ramp's top face, just touching it, a little up the slope.
    offset = rotate(tilt, [1.5, half[1] + 0.5, 0.0])
    block = cube("block", [centre[k] + offset[k] for k in range(3)], orientation=tilt, friction=0.5)
    return scene("slope",
                 "a unit cube on a static ramp tilted 27.5 degrees, friction 0.5: just past "
                 "atan(0.5) = 26.6 degrees, so it slides slowly, a = g (sin a - mu cos a)",
                 [floor(), ramp, block], 5.0)


def bounce():
    radius = 0.5
    ball = {"name": "ball", "shape": {"sphere": {"radius": radius}}, "mass": 1.0,
            "position": [0.0, 1.0 + radius, 0.0], "restitution": 0.8}
    return scene("bounce",
                 "a sphere dropped with its lowest point 1 m above the floor, restitution 0.8: "
                 "each bounce peaks at 0.64 of the last",
                 [floor(), ball], 5.0)


def cone_roll():
    bodies = [floor()]
    specs = [(0.5, 1.0, 2.0), (0.3, 1.2, 3.0), (0.6, 0.8, -1.5)]
    for i, (r, h, rate) in enumerate(specs):
        slant = math.hypot(r, h)
        # Lying on its side, a cone touches the floor along one slant line. Turn it about z so
        # that the slant line's outward normal (h, r, 0)/slant points down.
        turn = -math.pi / 2.0 - math.atan2(r, h)
        q = about_axis([0.0, 0.0, 1.0], turn)
        height = 3.0 * h * r / (4.0 * slant)  # centroid to slant line, the resting height
        position = [0.0, height, -3.0 + 3.0 * i]
        # Rolling without slipping spins it about the contact line through the apex.
        apex = rotate(q, [0.0, 0.75 * h, 0.0])
        apex = [position[k] + apex[k] for k in range(3)]
        along = rotate(q, [r / slant, -h / slant, 0.0])
        omega = [rate * a for a in along]
        lever = [position[k] - apex[k] for k in range(3)]
        velocity = [omega[1] * lever[2] - omega[2] * lever[1],
                    omega[2] * lever[0] - omega[0] * lever[2],
                    omega[0] * lever[1] - omega[1] * lever[0]]
        bodies.append({"name": f"cone-{i + 1}", "shape": {"cone": {"radius": r, "height": h}},
                       "density": 500.0, "position": position, "orientation": q,
                       "linear_velocity": velocity, "angular_velocity": omega})
    return scene("cone_roll",
                 "three cones on their sides on the floor, spun about their contact lines so "
                 "that they roll in circles about their apexes",
                 bodies, 10.0)


def mass_ratio():
    bodies = [floor(), cube("light", [0.0, 0.5, 0.0], mass=1.0),
              cube("heavy", [0.0, 1.5, 0.0], mass=100.0)]
    return scene("mass_ratio", "a 100 kg unit cube resting on a 1 kg unit cube on the floor",
                 bodies, 5.0)


def pile():
    rng = random.Random(20261213)
    inner, wall, height = 7.0, 0.25, 3.0  # m: inside width, wall half thickness, wall height
    # The bottom is a thick slab: a cone hammered apex-first into it by the bodies landing on top
    # must not reach its mid-plane, past which the contact normal would point the other way.
    floor_half = 1.0
    walls = [{"name": "bin-bottom", "type": "static",
              "shape": {"box": {"half_extents": [inner / 2 + 2 * wall, floor_half, inner / 2 + 2 * wall]}},
              "position": [0.0, -floor_half, 0.0]}]
    for name, x, z, hx, hz in [("bin-left", -(inner / 2 + wall), 0.0, wall, inner / 2 + 2 * wall),
                               ("bin-right", inner / 2 + wall, 0.0, wall, inner / 2 + 2 * wall),
                               ("bin-back", 0.0, -(inner / 2 + wall), inner / 2, wall),
                               ("bin-front", 0.0, inner / 2 + wall, inner / 2, wall)]:
        walls.append({"name": name, "type": "static",
                      "shape": {"box": {"half_extents": [hx, height / 2, hz]}},
                      "position": [x, height / 2, z]})
    bodies = list(walls)
    cell, columns, layers = 1.0, 6, 9
    index = 0
    for layer in range(layers):
        for i in range(columns):
            for k in range(columns):
                # Each body fits inside a sphere of radius 0.45 m centred in its cell, so nothing
                # overlaps at the start whatever its orientation.
                centre = [(i - (columns - 1) / 2) * cell + rng.uniform(-0.03, 0.03),
                          height + 1.0 + layer * cell,
                          (k - (columns - 1) / 2) * cell + rng.uniform(-0.03, 0.03)]
                v = [rng.gauss(0.0, 1.0) for _ in range(4)]
                norm = math.sqrt(sum(c * c for c in v))
                q = [c / norm for c in v]
                kind = index % 3
                if kind == 0:
                    shape = {"sphere": {"radius": round(rng.uniform(0.2, 0.45), 3)}}
                elif kind == 1:
                    # Half extents whose half diagonal stays below 0.45 m.
                    shape = {"box": {"half_extents": [round(rng.uniform(0.12, 0.25), 3)
                                                      for _ in range(3)]}}
                else:
                    # Radius and height such that the cone fits in a 0.45 m sphere about its centroid.
                    shape = {"cone": {"radius": round(rng.uniform(0.15, 0.3), 3),
                                      "height": round(rng.uniform(0.3, 0.5), 3)}}
                bodies.append({"name": f"piece-{index}", "shape": shape, "density": 500.0,
                               "position": centre, "orientation": q})
                index += 1
    return scene("pile",
                 f"{index} mixed spheres, boxes and cones raining into an open bin of 5 static walls",
                 bodies, 10.0)


def dump(value, indent=0):
    """JSON with one body per line: short enough to read, easy to diff."""
    pad = " " * indent
    if isinstance(value, dict) and indent == 0:
        items = [f'  {json.dumps(k)}: {dump(v, 2)}' for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n}"
    if isinstance(value, list) and value and isinstance(value[0], dict):
        return "[\n" + ",\n".join(pad + "  " + json.dumps(v) for v in value) + "\n" + pad + "]"
    return json.dumps(value)


def main():
    SCENES_DIR.mkdir(parents=True, exist_ok=True)
    for make in [tutorial, tower, pyramid, dzhanibekov, cradle, slope, bounce, cone_roll,
                 mass_ratio, pile]:
        data = make()
        (SCENES_DIR / f"{data['name']}.json").write_text(dump(data) + "\n")


if __name__ == "__main__":
    main()
