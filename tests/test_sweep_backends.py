"""The sweep's backends: what a run asks Ray for (no cluster: `ray`'s calls are stood in for)."""

from __future__ import annotations

import dataclasses

import pytest

from learn.experiments import sweep_backends
from learn.experiments.sweep_cells import cell_config
from learn.experiments.sweep_spec import SweepSpec

ray = pytest.importorskip("ray")

SPEC = SweepSpec(name="cpus", tasks=("box",), designs=("handle",), methods=("ours", "random"), steps=1000)


class FakeTask:
    """`ray.remote(run_cell)` that records each run's `.options(...)` and returns the run's name, untrained."""

    def __init__(self, asked: list):
        self.asked = asked

    def options(self, **resources):
        self.asked.append(resources)
        return self

    def remote(self, cell, run_dir, spec):
        return {"run": cell.name}


@dataclasses.dataclass
class StandInRay:
    asked: list  # the resources of each run's `.options(...)`, in the order asked
    cpus: dict  # `ray.cluster_resources()`


@pytest.fixture
def stand_in(monkeypatch) -> StandInRay:
    """A Ray of 8 CPUs that runs nothing."""
    asked, cpus = [], {"CPU": 8}
    monkeypatch.setattr(ray, "init", lambda **kwargs: None)
    monkeypatch.setattr(ray, "shutdown", lambda: None)
    monkeypatch.setattr(ray, "cluster_resources", lambda: cpus)
    monkeypatch.setattr(ray, "remote", lambda *args, **kwargs: FakeTask(asked))
    monkeypatch.setattr(ray, "wait", lambda pending, num_returns: (pending[:num_returns], pending[num_returns:]))
    monkeypatch.setattr(ray, "get", lambda ref: ref)
    return StandInRay(asked, cpus)


def jobs_of(spec, tmp_path):
    return [(cell, tmp_path / "runs" / cell.name, spec) for cell in spec.cells()]


def test_a_ray_run_asks_for_a_cpu_per_environment_worker(stand_in, tmp_path):
    jobs = jobs_of(SPEC, tmp_path)
    rows = list(sweep_backends.run_ray(jobs, address=None))
    assert [r["run"] for r in rows] == [c.name for c in SPEC.cells()]
    assert [a["num_cpus"] for a in stand_in.asked] == [cell_config(*job).num_envs for job in jobs] == [2, 2]


def test_a_ray_run_asks_for_its_own_configs_workers_up_to_the_clusters_cpus(stand_in, monkeypatch, tmp_path):
    workers = {"ours": 6, "random": 3}

    def configured(cell, run_dir, spec):
        return dataclasses.replace(cell_config(cell, run_dir, spec), num_envs=workers[cell.method])

    monkeypatch.setattr(sweep_backends, "cell_config", configured)
    list(sweep_backends.run_ray(jobs_of(SPEC, tmp_path), address=None))
    stand_in.cpus["CPU"] = 4  # a run wanting more CPUs than the cluster has would never start
    list(sweep_backends.run_ray(jobs_of(SPEC, tmp_path), address=None))
    assert [a["num_cpus"] for a in stand_in.asked] == [6, 3, 4, 3]
