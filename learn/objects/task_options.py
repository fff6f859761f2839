"""The command line's two ways of naming an object: `--task NAME` (a built-in object) or `--object DIR`
(a user's object folder, made by `learn object init`). Commands take the result as `EnvConfig.task`."""

from __future__ import annotations

from pathlib import Path

import click

from learn.objects.folders import object_names, task_name


def task_option(help_text: str = "built-in object/task", default: str | None = None):
    shown = f"  [default: {default}]" if default else ""
    return click.option("--task", type=click.Choice(object_names()), default=None, help=help_text + shown)


def object_option():
    return click.option("--object", "object_dir", type=click.Path(path_type=Path, file_okay=False),
                        help="your own object: a folder with an object.json (`learn object init` makes one); "
                             "instead of --task")


def task_or_object(task: str | None, object_dir: Path | None) -> str | None:
    """The `EnvConfig.task` the options name (`learn.objects.catalogue.task_name`); the folder itself is checked by
    `learn.objects.catalogue.load_object` where the command loads it."""
    if object_dir is None:
        return task
    if task is not None:
        raise click.UsageError("name the object once: --task for a built-in one or --object for a folder")
    return task_name(object_dir)
