"""Particle penetration in the colliding-flow tests (thesis Section 2.4, Tables 2.1-2.4).

The thesis counts "the number of layers of particles which cross into the opposing stream".  Our
definition: a layer (the particles that started in one x-layer of the lattice) has crossed when
more than half of its particles lie past the plane x = 0 where the two streams meet (for the
symmetric collision the contact surface stays there, and Section 2.4 says an ideal shock stops the
particles "as they reach the yz plane at x = 0").  The count of a stream is the number of its
layers that have crossed; the table value is the larger count of the two streams.

Layers are numbered by depth: depth 0 is the layer of a stream that starts nearest x = 0.  The
held inflow boundary layers are left out.  With no pressure and no viscosity the streams pass
through each other, and at resolution n a stream has moved n v0 t layers across x = 0 by time t:
16 at t = 2/v0 and 32 at t = 4/v0 for n = 8, where the thesis quotes 9 and 18 (see
experiments/chapter2.py, `free_streaming_calibration`).
"""
import numpy as np

THRESHOLD = 0.5  # fraction of a layer's particles that must be across x = 0


def layer_depth(layer, stream):
    """Depth of each particle's initial layer below the interface (0 = the layer nearest x = 0).

    The lattice has an even number of layers, the first half in the stream at x < 0 (stream +1).
    """
    half = (int(layer.max()) + 1) // 2
    return np.where(stream > 0, half - 1 - layer, layer - half)


def crossed_fraction(x, layer, stream, boundary, n_depth):
    """(2, n_depth) fraction of the particles of each layer past x = 0; row 0 the stream from
    x < 0 (stream +1), row 1 the stream from x > 0; depths 0..n_depth-1, boundary layers left
    out (their entries are 0)."""
    depth = layer_depth(layer, stream)
    free = (boundary == 0) & (depth < n_depth)
    across = stream * x > 0.0
    out = np.zeros((2, n_depth))
    for row, s in enumerate((1, -1)):
        sel = free & (stream == s)
        total = np.bincount(depth[sel], minlength=n_depth)
        crossed = np.bincount(depth[sel & across], minlength=n_depth)
        out[row] = np.divide(crossed, total, out=np.zeros(n_depth), where=total > 0)
    return out


def penetrated_layers(fraction, threshold=THRESHOLD):
    """Number of crossed layers of each stream (the rows of `crossed_fraction`)."""
    return (np.asarray(fraction) > threshold).sum(axis=-1)


def penetration_count(fraction, threshold=THRESHOLD):
    """The table value: the larger of the two streams' counts."""
    return int(penetrated_layers(fraction, threshold).max())


def penetration_distance(x, stream, boundary):
    """(2,) how far past x = 0 the deepest particle of each stream has gone (0 if none has)."""
    free = boundary == 0
    out = np.zeros(2)
    for row, s in enumerate((1, -1)):
        sel = free & (stream == s)
        out[row] = max(0.0, float((s * x[sel]).max())) if sel.any() else 0.0
    return out
