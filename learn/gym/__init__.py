"""The Gymnasium face: the registered ids (`import learn` registers them) and wrappers for other RL libraries."""
