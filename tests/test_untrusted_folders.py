"""Opening a run, export or printout someone else made never runs their code, never reads outside the
folder, and ends in a one-line error with exit 1 when anything in it is not ours.

A crafted policy or checkpoint here is a torch file whose pickle would create a marker file when
unpickled: every command must refuse it without unpickling it, so the marker never appears.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from learn.common.torch_files import load_torch
from learn.runs import folder as runs

REPO = Path(__file__).resolve().parent.parent
RUN = REPO / "tests" / "data" / "runs" / "drawer_primitive"
PRINTOUT = REPO / "printouts" / "drawer-panda"


class _RunsCode:
    """Unpickling this runs `touch <marker>`: what an attacker's policy.pt would do."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


def _write_malicious(path: Path, marker: Path, keys: tuple[str, ...]) -> None:
    torch.save({key: _RunsCode(marker) for key in keys}, path)


def cli(module: str, *args, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", module, *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=900)


def _refused(done: subprocess.CompletedProcess, marker: Path, words: str) -> None:
    assert done.returncode == 1, done.stderr
    assert "Traceback" not in done.stderr and words in done.stderr, done.stderr
    assert not marker.exists(), "the crafted pickle ran"


@pytest.fixture
def evil_run(tmp_path) -> tuple[Path, Path]:
    run = tmp_path / "shared" / "drawer_primitive"
    shutil.copytree(RUN, run)
    marker = tmp_path / "pwned"
    _write_malicious(run / runs.POLICY_FILE, marker, ("agent", "format"))
    return run, marker


def test_the_crafted_pickle_would_run_code_if_unpickled(tmp_path):
    """The fixture is real: torch's unsafe loader runs it (so the refusals below are meaningful)."""
    marker = tmp_path / "pwned"
    _write_malicious(tmp_path / "policy.pt", marker, ("agent",))
    torch.load(tmp_path / "policy.pt", weights_only=False)
    assert marker.exists()


def test_load_torch_refuses_code_without_running_it(tmp_path):
    marker = tmp_path / "pwned"
    _write_malicious(tmp_path / "x.pt", marker, ("agent",))
    with pytest.raises(runs.RunError, match="could run code"):
        load_torch(tmp_path / "x.pt", ("agent",), runs.RunError)
    assert not marker.exists()


def test_learn_eval_refuses_a_policy_that_would_run_code(evil_run, tmp_path):
    run, marker = evil_run
    _refused(cli("learn.cli.main", "eval", "--run", run, "--episodes", 1, cwd=tmp_path), marker, "could run code")
    assert not (run / "eval.json").exists()


def test_fab_export_refuses_a_policy_that_would_run_code(evil_run, tmp_path):
    run, marker = evil_run
    _refused(cli("fab.cli", "export", "--run", run, "--out", tmp_path / "out", cwd=tmp_path), marker,
             "could run code")
    assert not (tmp_path / "out" / run.name).exists()


def test_fab_verify_refuses_a_printout_whose_policy_would_run_code(tmp_path):
    folder = tmp_path / "drawer-panda"
    shutil.copytree(PRINTOUT, folder)
    report = json.loads((folder / "report.json").read_text())
    marker = tmp_path / "pwned"
    _write_malicious(folder / report["run_dir"] / runs.POLICY_FILE, marker, ("agent", "format"))
    before = (folder / "report.json").read_bytes()
    _refused(cli("fab.cli", "verify", folder, "--episodes", 1, cwd=tmp_path), marker, "could run code")
    assert (folder / "report.json").read_bytes() == before


def test_learn_train_resume_refuses_a_checkpoint_that_would_run_code(evil_run, tmp_path):
    run, marker = evil_run
    shutil.copy(RUN / runs.POLICY_FILE, run / runs.POLICY_FILE)
    (run / "eval.json").unlink(missing_ok=True)
    _write_malicious(run / "ckpt_000000512.pt", marker, ("agent", "optimizer", "state", "rng"))
    _refused(cli("learn.cli.main", "train", "--resume", run, cwd=tmp_path), marker, "could run code")


def test_a_cmaes_checkpoint_from_another_machine_is_not_resumed(tmp_path, monkeypatch):
    """The CMA-ES optimiser is a pickle: resumed only under this machine's seal, never from a shared folder."""
    import pickle

    from learn.common.machine_seal import seal
    from learn.common.torch_files import numpy_rng_state, save_torch
    from learn.training.cmaes import _resume

    monkeypatch.setenv("ROBOT_ADAPTATIONS_STATE", str(tmp_path / "here"))
    marker = tmp_path / "pwned"
    state = {"env_steps": 64, "iteration": 1, "last_checkpoint_steps": 64, "metrics": []}
    honest = pickle.dumps({"mean": [0.0, 1.0]})
    save_torch(tmp_path / "mine.pt", {"es": honest, "es_seal": seal(honest), "numpy_rng": numpy_rng_state(),
                                      "state": state})
    es, resumed = _resume(tmp_path / "mine.pt")
    assert es == {"mean": [0.0, 1.0]} and resumed.env_steps == 64
    evil = pickle.dumps(_RunsCode(marker))
    monkeypatch.setenv("ROBOT_ADAPTATIONS_STATE", str(tmp_path / "elsewhere"))  # another machine's key
    save_torch(tmp_path / "theirs.pt", {"es": evil, "es_seal": seal(evil), "numpy_rng": numpy_rng_state(),
                                        "state": state})
    monkeypatch.setenv("ROBOT_ADAPTATIONS_STATE", str(tmp_path / "here"))
    with pytest.raises(runs.RunError, match="not written on this machine"):
        _resume(tmp_path / "theirs.pt")
    assert not marker.exists()


@pytest.mark.parametrize("change, words", [
    (lambda c: c.update(seed="zero"), "seed must be a int"),
    (lambda c: c.update(total_steps=10**30), "total_steps must be a int"),
    (lambda c: c["ppo"].update(policy_lr=float("nan")), "policy_lr must be a float"),
    (lambda c: c["env"].update(control_steps=10**9), "control_steps"),
    (lambda c: c.update(surprise=1), "surprise"),
    (lambda c: c["ppo"].update(policy_hidden=list(range(1, 100))), "policy_hidden"),
])
def test_a_config_with_wrong_types_huge_numbers_nan_or_unknown_keys_is_refused(tmp_path, change, words):
    run = tmp_path / "run"
    shutil.copytree(RUN, run)
    config = json.loads((run / "config.json").read_text())
    change(config)
    (run / "config.json").write_text(json.dumps(config))  # json writes NaN as the token NaN
    with pytest.raises(runs.RunError, match=words):
        runs.load_config(run)
    done = cli("learn.cli.main", "eval", "--run", run, "--episodes", 1, cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr and words.split()[0] in done.stderr


def test_run_files_that_are_symlinks_out_of_the_folder_are_not_read(tmp_path):
    secret = tmp_path / "secret.json"
    secret.write_text((RUN / "config.json").read_text())
    run = tmp_path / "run"
    shutil.copytree(RUN, run)
    (run / "config.json").unlink()
    (run / "config.json").symlink_to(secret)
    with pytest.raises(runs.RunError, match="leads outside the folder"):
        runs.load_config(run)
    (run / "config.json").unlink()
    shutil.copy(RUN / "config.json", run / "config.json")
    (run / "design.json").unlink()
    (run / "design.json").symlink_to(RUN / "design.json")
    done = cli("learn.cli.main", "eval", "--run", run, "--episodes", 1, cwd=tmp_path)
    assert done.returncode == 1 and "leads outside the folder" in done.stderr and "Traceback" not in done.stderr


def _printout(tmp_path: Path) -> tuple[Path, dict]:
    folder = tmp_path / "drawer-panda"
    shutil.copytree(PRINTOUT, folder)
    return folder, json.loads((folder / "report.json").read_text())


@pytest.mark.parametrize("name", ["../../../outside.stl", "/etc/passwd"])
def test_a_report_naming_a_piece_outside_its_folder_is_refused(tmp_path, name):
    folder, report = _printout(tmp_path)
    report["pieces"][0]["file"] = name
    (folder / "report.json").write_text(json.dumps(report))
    done = cli("fab.cli", "verify", folder, "--episodes", 1, cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert "outside the folder" in done.stderr or "not an absolute one" in done.stderr, done.stderr


@pytest.mark.parametrize("name", ["../../outside.obj", "package://robot/meshes/x.obj", "/tmp/x.obj"])
def test_an_exported_urdf_naming_meshes_outside_its_folder_is_refused(tmp_path, name):
    from fab.verify import VerifyError, exported_adaptation

    folder, _ = _printout(tmp_path)
    urdf = folder / "sim" / "object_adapted.urdf"
    text = urdf.read_text()
    first = text.index('filename="') + len('filename="')
    urdf.write_text(text[:first] + name + text[text.index('"', first):])
    with pytest.raises(VerifyError, match="outside the folder|a URL|not an absolute one"):
        exported_adaptation(folder)
    done = cli("fab.cli", "verify", folder, "--episodes", 1, cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr and "changed after export" in done.stderr
    report = json.loads((folder / "report.json").read_text())  # a crafted folder records its own hashes
    report["files_sha256"]["sim/object_adapted.urdf"] = hashlib.sha256(urdf.read_bytes()).hexdigest()
    (folder / "report.json").write_text(json.dumps(report))
    done = cli("fab.cli", "verify", folder, "--episodes", 1, cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr and "mesh" in done.stderr


def test_a_shared_report_is_not_followed_to_a_run_outside_its_folder(tmp_path):
    """A report someone else wrote may name any folder as its run: only this machine's exports (sealed)
    and runs the printout carries are followed; any other needs --run."""
    from fab.handoff import resolve_run
    from fab.verify import VerifyError

    folder, report = _printout(tmp_path)
    elsewhere = tmp_path / "their_run"
    shutil.move(folder / report["run_dir"], elsewhere)  # not carried any more: only named
    report["run_dir"] = "../their_run"
    with pytest.raises(VerifyError, match="pass --run"):
        resolve_run(report, None, folder)
    assert resolve_run(report, elsewhere, folder) == elsewhere


@pytest.mark.parametrize("name", sorted(p.name for p in (REPO / "printouts").iterdir() if p.is_dir()))
def test_the_committed_printouts_still_load_safely(name):
    from fab.handoff import resolve_run
    from fab.verify import exported_adaptation, load_run, read_report

    folder = REPO / "printouts" / name
    report = read_report(folder)
    run = load_run(resolve_run(report, None, folder), report)
    assert run.weights and exported_adaptation(folder).urdf_path.is_file()
