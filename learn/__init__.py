"""Design and control learning for robot adaptations (the dual MDP, PPO, the baselines, sweeps)."""

import os
import sys

# numpy chooses its SIMD kernels per machine when it is imported, and its AVX-512 kernels (numpy 2.4's
# X86_V4 and up) round some float64 functions differently in the last digit from its AVX2 ones. PPO
# does not feel that, but CMA-ES does: one flipped ranking of candidates and the search goes elsewhere
# (a Control UP + CMA-ES run parted at generation 7 between an AVX2 and an AVX-512 machine). Capped at
# AVX2 (X86_V3) here, before anything of ours imports numpy, a run is the same on every x86-64 machine
# with AVX2. Worker processes inherit the setting. A value the user has set, even empty, is kept; if
# numpy was imported first, nothing is set, so that parent and workers use the same kernels.
NUMPY_CPU_CAP = "X86_V4 AVX512_ICL AVX512_SPR"
if "numpy" not in sys.modules:
    os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", NUMPY_CPU_CAP)

# After the numpy setting above: registration imports gymnasium (and so numpy), not the simulator.
from learn.gym import registration as _registration  # noqa: E402,F401  `import learn` registers the gym ids
