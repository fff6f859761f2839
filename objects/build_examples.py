"""Two example objects beyond the paper's three, made the way the built-in ones are (procedural URDF,
exact boxes): what a user's own object looks like to the tool, and what `learn train --task` trains on
without any code of its own (neither has a scripted demonstration).

- `wide_drawer`: a wide, shallow drawer (0.60 wide, 0.30 deep, a 0.10 m high front), 1.2 kg, pulled
  open 0.15 m, as in a low sideboard.
- `toolbox`: a lid hinged on the long side of a 0.36 x 0.18 m toolbox, 0.35 kg, opened to 90 deg.

Regenerate with `python -m objects.build_examples` (a test checks the committed folders are current).
"""

from __future__ import annotations

from pathlib import Path

from learn.objects import DOWN_FINGERS_X, DOWN_FINGERS_Y
from objects.build_objects import OBJECTS_DIR, BoxDims, DrawerDims, build_box, build_drawer, write_object_folder

WIDE_DRAWER = DrawerDims(width_m=0.60, depth_m=0.30, height_m=0.28, opening_bottom_m=0.15, opening_top_m=0.255,
                         tray_depth_m=0.25, travel_m=0.24, drawer_mass_kg=1.2, open_m=0.15)
TOOLBOX = BoxDims(width_m=0.36, depth_m=0.18, height_m=0.14, lid_m=0.012, lid_mass_kg=0.35)

# Layouts as the built-in drawer's and box's: the site about 0.6 m in front of the robot's base, the hand
# starting above and in front of it, gripper down, fingers closing across the knob's long side.
EXAMPLES = {
    "wide_drawer": (lambda: build_drawer(WIDE_DRAWER), ((0.75, 0.0, 0.0), (0.49, 0.0, 0.34), DOWN_FINGERS_Y)),
    # 0.1 m nearer than the box: the lid's far swing puts its site 0.2 m back at the target, out of reach at 0.64
    "toolbox": (lambda: build_box(TOOLBOX), ((0.54, 0.0, 0.0), (0.40, 0.0, 0.46), DOWN_FINGERS_X)),
}


def write_example(name: str, out_dir: Path = OBJECTS_DIR) -> Path:
    build, layout = EXAMPLES[name]
    return write_object_folder(name, build(), layout, out_dir)


def main() -> None:
    for name in EXAMPLES:
        print(write_example(name))


if __name__ == "__main__":
    main()
