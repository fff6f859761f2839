"""A three-finger hand in the manner of the Barrett BH8 series, written from its public kinematics.

No Barrett model can be installed here, so this URDF is built from the published layout: a round
palm, two fingers on a shared spread joint (rotating about the palm normal, mirrored) and one fixed
finger opposite them, each finger a proximal and a distal link with coupled flexion (the controller
drives the distal joint at one third of the proximal angle, as the BH8's coupling does before
breakaway). Dimensions (metres, kilograms), close to the BH8-282 data sheet:

| part | size |
| --- | --- |
| palm | cylinder, radius 0.045, height 0.08 |
| knuckles | fixed finger at y = +0.04, spread fingers at (x, y) = (+-0.025, -0.04) on the palm top |
| proximal link | 0.07 long, 0.02 x 0.02 section, flexion 0-140 deg |
| distal link | 0.056 long, 0.018 x 0.018 section, flexion 0-48 deg |
| mass | palm 0.8, proximal 0.08, distal 0.05 each (about 1.2 kg in all) |

The hand is driven as a floating hand (a fixed constraint to the world moved each control step),
not mounted on the Panda arm; palm frame: origin at the palm's base centre, +z the approach
direction, fingers closing along the palm's y axis. Regenerate with `python -m learn.object_kit.build_barrett`.
"""

from __future__ import annotations

import math
from pathlib import Path

from learn.object_kit.build_builtin import OBJECTS_DIR, Joint, Link, Part, urdf_robot
from learn.sim.adapted_urdf import write_robot_urdf
from learn.sim.barrett_model import DISTAL_M, FINGERS, PALM_HEIGHT_M, PALM_RADIUS_M, PROXIMAL_M


def build_barrett() -> tuple[list[Link], list[Joint]]:
    links = [Link("palm", 0.8, [Part("cylinder", (PALM_RADIUS_M, PALM_HEIGHT_M), (0, 0, PALM_HEIGHT_M / 2))],
                  (0.2, 0.2, 0.22, 1.0))]
    joints = []
    grey = (0.35, 0.35, 0.38, 1.0)
    for name, (x, y, yaw) in FINGERS.items():
        # Each finger closes toward its local -y: the knuckle yaw turns that toward the palm centre.
        links.append(Link(f"{name}_knuckle", 0.02, [Part("box", (0.02, 0.02, 0.01), (0, 0, 0.005))], grey))
        spread = "revolute" if name != "f3" else "fixed"
        joints.append(Joint(f"{name}_spread", spread, "palm", f"{name}_knuckle", (x, y, PALM_HEIGHT_M),
                            (0, 0, 1), (0.0, math.pi) if spread == "revolute" else (0.0, 0.0),
                            rpy=(0.0, 0.0, yaw), damping=0.1, effort=5.0))
        links.append(Link(f"{name}_proximal", 0.08,
                          [Part("box", (0.02, 0.02, PROXIMAL_M), (0, 0, PROXIMAL_M / 2))], grey))
        joints.append(Joint(f"{name}_flex", "revolute", f"{name}_knuckle", f"{name}_proximal", (0, 0, 0.01),
                            (1, 0, 0), (0.0, math.radians(140)), damping=0.05, effort=10.0))
        links.append(Link(f"{name}_distal", 0.05,
                          [Part("box", (0.018, 0.018, DISTAL_M), (0, 0, DISTAL_M / 2))], grey))
        joints.append(Joint(f"{name}_tip", "revolute", f"{name}_proximal", f"{name}_distal", (0, 0, PROXIMAL_M),
                            (1, 0, 0), (0.0, math.radians(48)), damping=0.05, effort=5.0))
    return links, joints


def write_barrett(out_dir: Path = OBJECTS_DIR) -> Path:
    folder = out_dir / "barrett"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "barrett_hand.urdf"
    links, joints = build_barrett()
    return write_robot_urdf(urdf_robot("barrett_hand", links, joints), path)


if __name__ == "__main__":
    print(write_barrett())
