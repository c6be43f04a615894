"""Running a Simulation to the end with outputs, progress, checkpoints and resume.

Checkpoints are taken at sync points (all particles at the same time) at most every
`checkpoint_every` wall-clock seconds, and after every output, into a folder that keeps the last
two.  A run whose checkpoint folder already holds a checkpoint of the same configuration
continues from it; since a checkpoint holds the full state in tree order, the continuation is bit
for bit the uninterrupted run (with the same thread count or not: every particle's sums are taken
in a fixed order).  If the newest checkpoint is truncated or corrupt (each array carries a
CRC-32), the run falls back to the one before it and says so.  The checkpoint folder is locked
while a run uses it: a second process on the same folder is refused, not interleaved.
"""
import hashlib
import logging
import time

import yaml

from ..errors import InputError
from ..io import Checkpointer, checkpoint_attrs, run_lock
from .integrator import Simulation

log = logging.getLogger(__name__)


def config_digest(config):
    """Short hash identifying the configuration a checkpoint belongs to."""
    return hashlib.sha256(yaml.safe_dump(config, sort_keys=True).encode()).hexdigest()[:16]


def run(make_simulation, config, t_end, output_times=(), on_output=None, checkpoint_dir=None,
        checkpoint_every=600.0, progress=None, external=None):
    """Advance a run to `t_end`, calling on_output(sim) at each output time; returns the run.

    make_simulation() builds the initial Simulation (it is not called when resuming); `config`
    is the run's configuration, whose digest must match the checkpoint's to resume; output times
    (and t_end) must be multiples of dt_max; progress(t) is called after every evaluation;
    `external` is re-attached to a resumed run.
    """
    if checkpoint_dir is None:
        return _run(make_simulation(), None, None, t_end, output_times, on_output,
                    checkpoint_every, progress)
    digest = config_digest(config)
    ckpt = Checkpointer(checkpoint_dir)
    with run_lock(checkpoint_dir):
        sim = resume(ckpt, digest, external)
        if sim is None:
            sim = make_simulation()
        return _run(sim, ckpt, digest, t_end, output_times, on_output, checkpoint_every,
                    progress)


def resume(ckpt, digest, external=None):
    """The run continued from the newest checkpoint of `ckpt` that reads back whole, or None if
    there is none.  A newer checkpoint that is truncated or corrupt is renamed `*.h5.corrupt`
    (kept for inspection) with a warning, once an older one has loaded; InputError if none
    loads, or if one belongs to a configuration whose digest is not `digest`."""
    bad = []
    for path in reversed(ckpt.paths()):
        try:
            found = checkpoint_attrs(path).get("config_digest")
            sim = Simulation.load_checkpoint(path, external=external) if found == digest else None
        except InputError as err:
            log.warning("%s; trying the checkpoint before it", err)
            bad.append((path, err))
            continue
        if sim is None:
            raise InputError(f"{path} belongs to a different configuration; remove "
                             f"{ckpt.directory} to start afresh")
        for p, _ in bad:
            p.rename(p.with_name(p.name + ".corrupt"))
        log.info("resuming from %s at t = %g", path, sim.time)
        return sim
    if bad:
        raise InputError(f"no checkpoint in {ckpt.directory} can be read (the newest: "
                         f"{bad[0][1]}); remove the folder to start afresh")
    return None


def _run(sim, ckpt, digest, t_end, output_times, on_output, checkpoint_every, progress):
    """The loop of `run` over the output times, checkpointing into `ckpt` (None: never)."""
    fresh = sim.tick < 0
    last_save = time.monotonic()

    def save(s):
        nonlocal last_save
        path = s.save_checkpoint(ckpt.next_path(), {"config_digest": digest})
        ckpt.prune()
        last_save = time.monotonic()
        log.info("checkpoint %s at t = %g", path, s.time)

    def on_sync(s):
        # never at the output time itself: a checkpoint there, taken before the output is
        # written, would make a resumed run skip that output (`save` follows the output)
        if (ckpt is not None and time.monotonic() - last_save >= checkpoint_every
                and s.tick != target):
            save(s)

    for t in sorted({float(t) for t in output_times if t < t_end} | {float(t_end)}):
        if t < sim.time or (t == sim.time and not fresh):
            continue  # written before the checkpoint we resumed from
        target = sim.tick_of(t)
        sim.advance_to(t, progress=progress, on_sync=on_sync)
        if on_output is not None:
            on_output(sim)
        if ckpt is not None and t < t_end:
            save(sim)
    return sim
