"""Why aXSPH at v0 = 20, resolution 4 trips "h = ... is too large for the periodic box".

Runs (one thread each), writing CSVs beside this file:

  runs.csv                   the matrix: scheme x v0 x lattice x resolution x epsilon/alpha_init x
                             wake_up, status, guard time, the largest h of the run (any particle,
                             i.e. including the h *predicted* for particles asleep in mid-step)
                             and the largest h actually solved from a density sum
  track_guard_particle.csv   the particle that trips the guard (axsph, offset, v0 = 20, res 4,
                             wake_up=False), evaluation by evaluation
  neighbours_at_last_eval.csv  its neighbours at its last density evaluation (t = 0.175)
  maxh_timeseries.csv        largest predicted / solved h against time, wake_up False and True
  maxh.png                   the same, plotted

  .venv/bin/python benchmarks/2026-12-21-ch2-failures/h_guard/h_guard.py [--quick]

--quick skips the resolution-6/8 runs (full: ~17 CPU minutes on one thread; --floor,
--cap, --plot run only those parts).  Also written: floor_guard.csv (the epsilon = 1 run's
timestep-floor stop), cap_test.csv (the failing runs with the h prediction bounded, in-process).
The evolution is that of run_shocktube_history (same setup_shocktube + runner.run; the history
sampling does not change the run); `reproduce()` also calls run_shocktube_history itself.
"""
import csv
import math
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from galsph.errors import SimulationError  # noqa: E402
from galsph.experiments.shocktube import run_shocktube_history, setup_shocktube  # noqa: E402
from galsph.parallel import set_threads  # noqa: E402
from galsph.sph.density import SLACK  # noqa: E402
from galsph.sph.kernel import dw_q, sigma  # noqa: E402
from galsph.sph.runner import run  # noqa: E402

HERE = Path(__file__).resolve().parent
set_threads(1)
H_LIMIT = 1.0 / (2.0 * SLACK)  # guard: 2 SLACK max(h) >= max_search_radius = 1 (box width 2)


def _write(name, rows):
    with open(HERE / name, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {name} ({len(rows)} rows)", flush=True)


def one_run(scheme, v0, resolution=4, lattice="offset", wake_up=True, series=None,
            watch=None, **opts):
    """Run to t = 4/v0; return a summary dict (and fill `series` / `watch` if given)."""
    t_end = 4.0 / v0
    sim, lab = setup_shocktube(scheme, lattice, "isothermal", float(v0), resolution, t_end,
                               half_length="auto", wake_up=wake_up, **opts)
    best = {"h_pred": 0.0, "h_solved": 0.0}

    def cb(t):
        s = sim
        tick = s.tick
        fr = ~s.fixed
        hf = np.where(fr, s.h, 0.0)
        i = int(np.argmax(hf))
        solved = fr & (s.th == tick)
        hs = float(s.h[solved].max()) if solved.any() else 0.0
        if hf[i] > best["h_pred"]:
            pid = int(s.id[i])
            best.update(h_pred=float(hf[i]), t_pred=t, id=pid, stream=int(lab["stream"][pid]),
                        layer=int(lab["layer"][pid]), x=float(s.x[i, 0]),
                        asleep=int(s.th[i] != tick), divv=float(s.divv[i]),
                        bin=int(s.bin[i]), last_solved_h=float(s.hb[i]))
        if hs > best["h_solved"]:
            best.update(h_solved=hs, t_solved=t)
        if series is not None:
            series.append((t, float(hf[i]), hs))
        if watch is not None:
            watch(s, lab, t)

    wall = time.process_time()
    status, gt, msg = "completed", "", ""
    try:
        run(lambda: sim, {}, t_end, progress=cb)
    except SimulationError as err:
        # the guard trips inside an evaluation, before its progress call: take its state here
        status, msg = "guard", str(err)
        gt = msg.split(":")[0].replace("t = ", "")
        i = int(np.argmax(np.where(free_now(sim), sim.h, 0.0)))
        pid = int(sim.id[i])
        best.update(h_pred=float(sim.h[i]), t_pred=float(gt), id=pid,
                    stream=int(lab["stream"][pid]), layer=int(lab["layer"][pid]),
                    x=float(sim.x[i, 0]), asleep=int(sim.th[i] != sim.th.max()),
                    divv=float(sim.divv[i]), bin=int(sim.bin[i]), last_solved_h=float(sim.hb[i]))
    cpu = time.process_time() - wall
    row = {"scheme": scheme, "v0": v0, "mach": 2 * v0, "lattice": lattice,
           "resolution": resolution, "h0": round(1.2 / resolution, 4),
           "h0_over_limit": round(1.2 / resolution / H_LIMIT, 3),
           "epsilon": opts.get("epsilon", 0.5 if "xsph" in scheme else 0.0),
           "alpha_init": opts.get("alpha_init", 0.1 if scheme.startswith("a") else 1.0),
           "wake_up": int(wake_up), "status": status, "guard_time": gt,
           "max_h_any": round(best["h_pred"], 4), "t_max_h_any": round(best.get("t_pred", 0), 5),
           "maxh_particle": best.get("id"), "maxh_stream": best.get("stream"),
           "maxh_layer": best.get("layer"), "maxh_x": round(best.get("x", 0), 3),
           "maxh_asleep": best.get("asleep"), "maxh_divv": round(best.get("divv", 0), 1),
           "maxh_bin": best.get("bin"), "maxh_last_solved_h": round(best.get("last_solved_h", 0), 4),
           "max_h_solved": round(best["h_solved"], 4),
           "t_max_h_solved": round(best.get("t_solved", 0), 5),
           "n_evaluations": sim.n_evaluations, "cpu_s": round(cpu, 1), "guard_message": msg}
    print({k: row[k] for k in ("scheme", "v0", "lattice", "resolution", "epsilon", "alpha_init",
                               "wake_up", "status", "guard_time", "max_h_any", "maxh_asleep",
                               "max_h_solved", "cpu_s")}, flush=True)
    return row


def free_now(s):
    return ~s.fixed


def neighbour_census(s, lab, j):
    """Neighbours of particle index j within 2 h_j (periodic in y, z) and their div v terms."""
    d = s.x - s.x[j]
    for a in (1, 2):
        d[:, a] -= 2.0 * np.round(d[:, a] / 2.0)
    r = np.sqrt((d ** 2).sum(1))
    hj = s.h[j]
    nb = np.flatnonzero((r < 2 * hj) & (np.arange(s.n) != j))
    q = r[nb] / hj
    dv = s.v[nb] - s.v[j]
    proj = (dv * (-d[nb])).sum(1) / np.where(r[nb] > 0, r[nb], 1.0)
    dw = np.array([dw_q(float(v)) for v in q])
    term = s.mass[nb] * proj * dw * sigma(3) / hj ** 4 / s.rho[j]
    return nb, d[nb], r[nb], term


def track(watch_id):
    """The guard case again, following particle `watch_id` at every evaluation."""
    rows, census = [], []

    def watch(s, lab, t):
        j = int(np.flatnonzero(s.id == watch_id)[0])
        active = int(s.th[j] == s.tick)
        row = {"t": round(t, 6), "active": active, "x": s.x[j, 0], "y": s.x[j, 1],
               "z": s.x[j, 2], "vx": s.v[j, 0], "rho": s.rho[j], "h": s.h[j],
               "h_last_solved": s.hb[j], "divv": s.divv[j], "bin": int(s.bin[j]),
               "phase": int(s.phase[j]), "nneigh": int(s.nneigh[j]), "alpha": s.alpha[j],
               "n_opposite": "", "divv_from_opposite": "", "divv_from_own": ""}
        if active:
            nb, d, r, term = neighbour_census(s, lab, j)
            opp = lab["stream"][s.id[nb]] != lab["stream"][watch_id]
            row.update(n_opposite=int(opp.sum()), divv_from_opposite=term[opp].sum(),
                       divv_from_own=term[~opp].sum())
            census[:] = [{"t": round(t, 6), "id": int(s.id[k]),
                          "stream": int(lab["stream"][s.id[k]]),
                          "layer": int(lab["layer"][s.id[k]]), "dx": d[m, 0], "r": r[m],
                          "vx": s.v[k, 0], "rho": s.rho[k], "h": s.h[k], "divv_term": term[m]}
                         for m, k in enumerate(nb)]
        keep = active or t > 0.17 or len(rows) % 20 == 0
        if keep:
            rows.append({k: (round(v, 5) if isinstance(v, float) else v) for k, v in row.items()})

    ser = []
    out = one_run("axsph", 20, wake_up=False, watch=watch, series=ser)
    _write("track_guard_particle.csv", rows)
    _write("neighbours_at_last_eval.csv",
           [{k: (round(v, 4) if isinstance(v, float) else v) for k, v in c.items()}
            for c in census])
    return out, ser


def reproduce():
    """The reported call, through the public API: HEAD (wake_up on) and wake_up=False."""
    out = []
    for wake in (True, False):
        snap, _ = run_shocktube_history("axsph", "offset", "isothermal", 20.0, 4, 0.2,
                                        half_length="auto", on_guard="record", threads=1,
                                        samples=200, wake_up=wake)
        out.append(f"wake_up={wake}: {snap.attrs['status']} "
                   f"{snap.attrs.get('guard_message', '')} max h {float(snap.h.max()):.4f}")
        print(out[-1], flush=True)
    return out


def main(quick=False):
    print("\n".join(reproduce()))
    series = {}
    rows = []
    # 1. the guard particle, followed through the failing run (pre-issue-20 engine: no wake-up)
    tr, series[False] = track(673)
    # 2. schemes x v0, offset lattice, resolution 4, with and without the wake-up
    for wake in (False, True):
        for scheme in ("sph", "xsph", "asph", "axsph"):
            for v0 in (10, 20):
                if (scheme, v0, wake) == ("axsph", 20, False):
                    rows.append(tr)
                    continue
                ser = [] if (scheme, v0) == ("axsph", 20) else None
                rows.append(one_run(scheme, v0, wake_up=wake, series=ser))
                if ser is not None:
                    series[wake] = ser
    # 3. unaligned lattice
    for wake in (False, True):
        for scheme in ("sph", "xsph", "asph", "axsph"):
            rows.append(one_run(scheme, 20, lattice="unaligned", wake_up=wake))
    # 4. XSPH epsilon and initial alpha (axsph, offset, v0 = 20, res 4)
    for wake in (False, True):
        for eps in (0.25, 1.0):
            rows.append(one_run("axsph", 20, wake_up=wake, epsilon=eps))
        rows.append(one_run("axsph", 20, wake_up=wake, alpha_init=1.0))
    # 5. resolution (h0 smaller against the box's limit 1/(2 SLACK) = 0.4545)
    if not quick:
        for res in (6, 8):
            for wake in (False, True):
                rows.append(one_run("axsph", 20, resolution=res, wake_up=wake))
    _write("runs.csv", rows)
    # the reference pair of curves (axsph, offset, v0 = 20, res 4)
    ts = []
    for wake, ser in sorted(series.items()):
        step = max(1, len(ser) // 1500)
        ts += [{"wake_up": int(wake), "t": round(t, 6), "max_h_any": round(a, 4),
                "max_h_solved": round(b, 4)} for t, a, b in ser[::step] + ser[-5:]]
    _write("maxh_timeseries.csv", ts)
    plot(ts)


def floor_guard():
    """The epsilon = 1, wake_up=False run stops on the timestep floor instead: the state of the
    particle it names, and of the densest free particles, when it stops."""
    sim, lab = setup_shocktube("axsph", "offset", "isothermal", 20.0, 4, 0.2,
                               half_length="auto", wake_up=False, epsilon=1.0)
    try:
        run(lambda: sim, {}, 0.2)
        print("floor_guard: completed")
        return
    except SimulationError as err:
        msg = str(err)
    pid = int(msg.split("particle ")[1].split(":")[0])
    now = sim.th.max()
    free = np.flatnonzero(~sim.fixed)
    dense = free[np.argsort(sim.rho[free])[-4:]]
    rows = []
    for i in [int(np.flatnonzero(sim.id == pid)[0]), *dense]:
        q = int(sim.id[i])
        a = float(np.sqrt((sim.acc[i] ** 2).sum()))
        rows.append({"guard": msg, "id": q, "stream": int(lab["stream"][q]),
                     "layer": int(lab["layer"][q]), "x": round(sim.x[i, 0], 4),
                     "vx": round(sim.v[i, 0], 3), "active": int(sim.th[i] == now),
                     "rho": round(sim.rho[i], 2), "h": sim.h[i], "nneigh": int(sim.nneigh[i]),
                     "divv": round(sim.divv[i], 1), "mu_max": round(sim.mu_max[i], 2),
                     "acc": a, "dt_force": 0.25 * math.sqrt(sim.h[i] / a) if a > 0 else ""})
    _write("floor_guard.csv", rows)


def cap_test(factor=2.0, quick=False):
    """Causal test, in this process only (src untouched): the engine's `predict` with the eq-2.9
    prediction of a sleeping particle's h bounded to within `factor` of its last solved h;
    the failing runs again without the wake-up."""
    import galsph.sph.integrator as integ
    from numba import njit, prange

    cap = math.log(factor)

    @njit(cache=False, error_model="numpy", parallel=True)
    def capped_predict(tick, tick_dt, ndim, xb, kx, vb, kv, ub, ku, alb, kal, hb, divv, th, tb,
                       x, v, u, alpha, h, kind, lo, hi):
        n = x.shape[0]
        out = np.zeros(n)
        for i in prange(n):
            dt = (tick - tb[i]) * tick_dt
            for a in range(3):
                xa = xb[i, a] + dt * kx[i, a]
                if kind[a] == integ.REFLECTIVE and (xa < lo[a] or xa > hi[a]):
                    wall = lo[a] if xa < lo[a] else hi[a]
                    xb[i, a] = 2.0 * wall - xb[i, a]
                    kx[i, a] = -kx[i, a]
                    vb[i, a] = -vb[i, a]
                    kv[i, a] = -kv[i, a]
                    xa = xb[i, a] + dt * kx[i, a]
                elif kind[a] == integ.PERIODIC:
                    out[i] = max(out[i], lo[a] - xa, xa - hi[a])
                x[i, a] = xa
                v[i, a] = vb[i, a] + dt * kv[i, a]
            u[i] = ub[i] + dt * ku[i]
            alpha[i] = alb[i] + dt * kal[i]
            g = (tick - th[i]) * tick_dt * divv[i] / ndim
            h[i] = hb[i] * math.exp(min(max(g, -cap), cap))
        return out.max() if n else 0.0

    original = integ.predict
    integ.predict = capped_predict
    rows = []
    try:
        for res, opts in ((4, {}), (4, {"epsilon": 1.0}), (8, {})):
            if quick and res > 4:
                continue
            r = one_run("axsph", 20, resolution=res, wake_up=False, **opts)
            rows.append({"h_prediction_cap": factor, **r})
    finally:
        integ.predict = original
    _write("cap_test.csv", rows)


def plot(ts):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for wake, col in ((0, "C3"), (1, "C0")):
        r = [x for x in ts if x["wake_up"] == wake]
        if not r:
            continue
        t = [x["t"] for x in r]
        lab = "wake_up=False (pre-issue-20)" if wake == 0 else "wake_up=True (HEAD default)"
        ax.plot(t, [x["max_h_any"] for x in r], col, label=f"{lab}: largest h of a free particle")
    if (HERE / "track_guard_particle.csv").exists():
        with open(HERE / "track_guard_particle.csv") as f:
            tr = [r for r in csv.DictReader(f) if float(r["t"]) >= 0.1495]
        ax.plot([float(r["t"]) for r in tr], [float(r["h"]) for r in tr], "C1", lw=1,
                label="wake_up=False: the guard particle (673), asleep after t = 0.175")
        ev = [r for r in tr if r["active"] == "1"]
        ax.plot([float(r["t"]) for r in ev], [float(r["h"]) for r in ev], "o", color="C1",
                ms=4, label="its density evaluations (step 0.15-0.2, midpoint 0.175)")
    ax.axhline(H_LIMIT, color="k", ls="--", lw=0.8, label="guard 1/(2 SLACK) = 0.4545")
    ax.set_xlabel("t")
    ax.set_ylabel("h (solved or predicted by eq 2.9)")
    ax.set_ylim(0.1, 0.48)
    ax.set_title("aXSPH, offset, isothermal, v0 = 20, 4 particles/unit")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "maxh.png", dpi=120)
    print("wrote maxh.png")


if __name__ == "__main__":
    if "--cap" in sys.argv:
        cap_test()
    elif "--floor" in sys.argv:
        floor_guard()
    elif "--plot" in sys.argv:
        with open(HERE / "maxh_timeseries.csv") as f:
            plot([{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)])
    else:
        main(quick="--quick" in sys.argv)
        floor_guard()
        cap_test(quick="--quick" in sys.argv)
