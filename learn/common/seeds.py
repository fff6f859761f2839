"""Where every random number comes from: a seed derived from (run seed, stream, counter).

A stream is one use of randomness (episode resets, action noise, design samples, ...); deriving each
seed from its stream and a counter, never from shared generator state, makes a run the same whatever
the process timing, and a resumed run the same as an uninterrupted one. The stream ids are listed
here so that no two uses share one. `fab.verify` uses 1001 for its verification episodes.
"""

from __future__ import annotations

import numpy as np

# Training (learn.training.ppo, learn.training.agent).
STREAM_ENV, STREAM_NOISE, STREAM_DESIGN, STREAM_MINIBATCH, STREAM_RANDOM_DESIGN, STREAM_INIT = range(6)
STREAM_DEMO, STREAM_DEMO_NOISE = 6, 7  # learn.training.demo_start: the demonstrations' resets and their action noise
STREAM_FIXED_DESIGN = 8  # learn.gym.wrappers: FixedDesignEnv's uniform designs
STREAM_EVAL = 1000  # learn eval: episodes disjoint from training's
STREAM_VERIFY = 1001  # fab verify: disjoint from training's and from learn eval's


def derive_seed(*keys: int) -> int:
    """A 32-bit seed from integer keys (run seed, stream id, counter): independent streams."""
    return int(np.random.SeedSequence([int(k) for k in keys]).generate_state(1)[0])
