"""The simulator: a `Sim` owns one PyBullet client in DIRECT mode (headless).

Nothing else in the project opens a PyBullet connection; every other module takes a `Sim` and calls
PyBullet through `sim.p`, which carries the client id. Units: SI (metres, seconds, radians).
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass

import pybullet_data  # data files only: no C library

from learn.sim.c_output import quiet_stdout, silenced

# pybullet prints its build time to stderr when imported: every command would start with it. This is
# the project's one import of pybullet (the others use `sim.p`), so the one place to silence it.
with silenced(2):
    import pybullet


@dataclass(frozen=True)
class PhysicsConfig:
    """Physics settings shared by the environments and the throughput benchmark."""

    dt_s: float = 1.0 / 240.0
    solver_iterations: int = 50
    gravity_m_s2: float = -9.81


class Client:
    """PyBullet's module functions bound to one client id: `client.stepSimulation()`.

    pybullet_utils' BulletClient does the same but inspects every attribute on every call, which
    cost a few percent of an environment step; here each bound function is made once and kept.
    """

    def __init__(self, client_id: int):
        self._client_id = client_id

    def __getattr__(self, name: str):
        attribute = getattr(pybullet, name)
        if callable(attribute):
            attribute = functools.partial(attribute, physicsClientId=self._client_id)
        setattr(self, name, attribute)
        return attribute


class Sim:
    def __init__(self, physics: PhysicsConfig = PhysicsConfig()):
        self.physics = physics
        self.physics_time_s = 0.0  # wall time spent inside stepSimulation (for the benchmark)
        with quiet_stdout():  # the C library prints its argv on connect
            self.p = Client(pybullet.connect(pybullet.DIRECT))  # noqa: TID251 (the one place)
        self.p.setAdditionalSearchPath(pybullet_data.getDataPath())
        # Adaptation meshes change between episodes under content-hashed names; no stale cache.
        self.p.setPhysicsEngineParameter(enableFileCaching=0)
        self.reset_world()

    def reset_world(self) -> None:
        p = self.p
        p.resetSimulation()
        p.setGravity(0.0, 0.0, self.physics.gravity_m_s2)
        p.setTimeStep(self.physics.dt_s)
        p.setPhysicsEngineParameter(numSolverIterations=self.physics.solver_iterations)
        self.plane = p.loadURDF("plane.urdf")

    def step(self, n: int) -> None:
        step = self.p.stepSimulation
        start = time.perf_counter()
        for _ in range(n):
            step()
        self.physics_time_s += time.perf_counter() - start

    def close(self) -> None:
        if self.p is not None:
            self.p.disconnect()
            self.p = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: the client may already be gone
            pass
