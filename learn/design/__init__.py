"""The adaptation's design: parameters, design spaces, geometry, mountability, print cost and strength.

All that fab's CAD needs, with no simulator and no torch."""
