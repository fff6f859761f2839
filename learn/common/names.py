"""Names the command line offers as choices, apart from the modules that use them.

`learn.sim.hands` imports the simulator (pybullet) and `learn.object_kit.site` trimesh and scipy; `learn --help`
lists these names, so they live here and those modules import them from here.
"""

HANDS = ("panda", "barrett")
"""the end effectors (`learn.sim.hands.make_hand`)"""

FACES = ("+x", "-x", "+y", "-y", "+z", "-z")
"""the sides of a link's collision bounds a part can stand on, in the link's frame (`learn object init --face`)"""
