"""Two example objects beyond the paper's three, made the way the built-in ones are (procedural URDF,
exact boxes): what a user's own object looks like to the tool, and what `learn train --task` trains on
without any code of its own (neither has a scripted demonstration).

- `wide_drawer`: a wide, shallow drawer (0.60 wide, 0.30 deep, a 0.10 m high front), 1.2 kg, pulled
  open 0.15 m, as in a low sideboard.
- `toolbox`: a lid hinged on the long side of a 0.36 x 0.18 m toolbox, 0.35 kg, opened to 90 deg.
- `lever`: a quarter-turn lever (as on a ball valve or a gate latch) on a 0.25 m post, 0.18 m from
  its pivot to the grip, turned 90 deg toward the robot to its stop.

Regenerate with `python -m learn.object_kit.build_examples` (a test checks the committed folders are current).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from learn.object_kit.build_builtin import (
    OBJECTS_DIR,
    BoxDims,
    DrawerDims,
    Joint,
    Link,
    Part,
    build_box,
    build_drawer,
    frame_rpy,
    write_object_folder,
)
from learn.objects.catalogue import DOWN_FINGERS_X, DOWN_FINGERS_Y

WIDE_DRAWER = DrawerDims(width_m=0.60, depth_m=0.30, height_m=0.28, opening_bottom_m=0.15, opening_top_m=0.255,
                         tray_depth_m=0.25, travel_m=0.24, drawer_mass_kg=1.2, open_m=0.15)
TOOLBOX = BoxDims(width_m=0.36, depth_m=0.18, height_m=0.14, lid_m=0.012, lid_mass_kg=0.35)



@dataclass
class LeverDims:
    post_m: float = 0.25  # the pivot's height above the floor
    post_width_m: float = 0.08
    hub_radius_m: float = 0.025
    hub_m: float = 0.03
    reach_m: float = 0.18  # pivot to the grip site's centre, along the lever
    bar_length_m: float = 0.23
    bar_width_m: float = 0.065
    bar_m: float = 0.012
    grip_m: float = 0.08  # the length of the lever's end a part may take
    lever_mass_kg: float = 0.25
    damping: float = 0.2  # N m s: about the drawer's 5 N s/m at the grip
    turn_rad: float = math.pi / 2


def build_lever(d: LeverDims) -> tuple[list[Link], list[Joint], dict]:
    """A lever turning about a vertical pivot, at rest along +y; turning it toward the robot (-x) is
    positive. No gravity acts along its motion, so it stays wherever it is left."""
    w = d.post_width_m
    post = Link("post", 10.0, [Part("box", (w, w, d.post_m), (0, 0, d.post_m / 2)),
                               Part("box", (0.25, 0.25, 0.02), (0, 0, 0.01))], (0.35, 0.35, 0.4, 1.0))
    lever = Link("lever", d.lever_mass_kg, [
        Part("cylinder", (d.hub_radius_m, d.hub_m), (0, 0, d.hub_m / 2)),
        Part("box", (d.bar_width_m, d.bar_length_m, d.bar_m), (0, d.bar_length_m / 2, d.hub_m - d.bar_m / 2)),
    ], (0.8, 0.15, 0.1, 1.0))
    pivot = Joint("lever_pivot", "revolute", "post", "lever", (0, 0, d.post_m), (0, 0, 1), (0.0, d.turn_rad),
                  damping=d.damping)
    meta = {
        "name": "lever",
        "fixed_base": True,
        "self_collision": False,
        "attach_link": "lever",
        "attach_frame": {"xyz_m": [0.0, d.reach_m, d.hub_m], "rpy_rad": frame_rpy((0, 1, 0), (0, 0, 1))},
        "site": {"kind": "face", "face_size_m": [d.grip_m, d.bar_width_m]},
        "state": {"kind": "joint", "joint": "lever_pivot", "target": d.turn_rad, "tolerance": 0.05, "unit": "rad"},
        "dims": vars(d),
    }
    return [post, lever], [pivot], meta


LEVER = LeverDims()

# Layouts as the built-in drawer's and box's: the site about 0.6 m in front of the robot's base, the hand
# starting above and in front of it, gripper down, fingers closing across the knob's long side.
EXAMPLES = {
    "wide_drawer": (lambda: build_drawer(WIDE_DRAWER), ((0.75, 0.0, 0.0), (0.49, 0.0, 0.34), DOWN_FINGERS_Y)),
    # 0.1 m nearer than the box: the lid's far swing puts its site 0.2 m back at the target, out of reach at 0.64
    "toolbox": (lambda: build_box(TOOLBOX), ((0.54, 0.0, 0.0), (0.40, 0.0, 0.46), DOWN_FINGERS_X)),
    # The grip swings from 0.18 m left of the pivot to 0.18 m in front of it; the hand starts above the
    # grip's rest position.
    "lever": (lambda: build_lever(LEVER), ((0.58, -0.06, 0.0), (0.52, 0.10, 0.45), DOWN_FINGERS_Y)),
}


def write_example(name: str, out_dir: Path = OBJECTS_DIR) -> Path:
    build, layout = EXAMPLES[name]
    return write_object_folder(name, build(), layout, out_dir)


def main() -> None:
    for name in EXAMPLES:
        print(write_example(name))


if __name__ == "__main__":
    main()
