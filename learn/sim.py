"""The simulator: a `Sim` owns one PyBullet client in DIRECT mode (headless).

Nothing else in the project opens a PyBullet connection; every other module takes a `Sim` and calls
PyBullet through `sim.p`, which carries the client id. Units: SI (metres, seconds, radians).
"""

from __future__ import annotations

import contextlib
import os
import sys
from dataclasses import dataclass

import pybullet
import pybullet_data
from pybullet_utils import bullet_client


@dataclass(frozen=True)
class PhysicsConfig:
    """Physics settings shared by the environments and the throughput benchmark."""

    dt_s: float = 1.0 / 240.0
    solver_iterations: int = 50
    gravity_m_s2: float = -9.81


@contextlib.contextmanager
def _quiet_stdout():
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


class Sim:
    def __init__(self, physics: PhysicsConfig = PhysicsConfig()):
        self.physics = physics
        with _quiet_stdout():  # the C library prints its argv on connect
            self.p = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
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
        for _ in range(n):
            self.p.stepSimulation()

    def close(self) -> None:
        if self.p is not None:
            self.p.disconnect()
            self.p = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: the client may already be gone
            pass
