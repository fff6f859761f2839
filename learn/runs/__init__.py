"""Run folders: the training configuration, config.json, checkpoints, metrics and their boards, run names,
locks, format migrations, and the finished runs of a results folder."""
