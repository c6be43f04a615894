# The thesis configuration: the thesis resolutions (see the README for the cost).
profile: thesis
# The shock tubes of thesis Chapter 2 at the thesis resolutions (8 particles per unit length for
# Section 2.4, 11 for Section 2.5, 6-12 for Fig 2.7). Mach number = 2 v0 (v0 in units of the
# sound speed). Every run also writes its history (max alpha, layers past x = 0 against time),
# so one run to t = 4/v0 gives both columns of Tables 2.1, 2.2 and 2.4. `half_length: [auto]`
# lengthens the box beyond the thesis's -4 < x < 4 only as far as needed to keep the inflow
# boundary layers off the shock until t_end (e.g. L = 8 for v0 = 1 at t = 4). About 4 hours on
# 2 cores (one thread per run, two runs at a time); meant for a cluster (profiles/slurm) or a
# long local run.
shocktube:
  threads: 1
  runtime: 720
  sweeps:
    - name: calibration  # no pressure, no viscosity: the free-streaming layer counts of Section 2.4
      scheme: [sph]
      lattice: [cubic, unaligned, offset]
      eos: [isothermal]
      v0: [1]
      resolution: [8]
      t_end_v0: [4]
      alpha: [0]
      half_length: [auto]
      pressure_free: [true]
    - name: table2.1  # particle penetration, offset lattice, layers counted at t = 2/v0 and 4/v0
      scheme: [sph, xsph, asph, axsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [1, 2, 5, 10, 20]
      resolution: [8]
      t_end_v0: [4]
      half_length: [auto]
    - name: table2.4  # the same on the unaligned lattice
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [1, 2, 5, 10, 20]
      resolution: [8]
      t_end_v0: [4]
      half_length: [auto]
    - name: table2.2  # alpha source term raised by a factor, offset lattice, Mach 10
      scheme: [asph, axsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [5]
      resolution: [8]
      t_end_v0: [4]
      source_factor: [1, 2, 4, 10]
      half_length: [auto]
    - name: table2.3  # XSPH epsilon with and without viscosity; t = 2/v0 (matches Table 2.1)
      scheme: [xsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [1, 5]
      resolution: [8]
      t_end_v0: [2]
      alpha: [0, 1]
      epsilon: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
      half_length: [auto]
    - name: failure-map  # where each code fails: Mach 2-80 against resolutions 4-12
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [1, 5, 10, 20, 40]
      resolution: [4, 6, 8, 10, 12]
      t_end_v0: [4]
      half_length: [auto]
    - name: mach-scan  # penetration beyond the thesis's Mach 40, up to v0 = 40 (Mach 80)
      scheme: [sph, xsph, asph, axsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [30, 40]
      resolution: [8]
      t_end_v0: [4]
      half_length: [auto]
    - name: fig2.2-alpha0  # Fig 2.2 top: no viscosity, SPH and full XSPH (epsilon = 1)
      scheme: [sph, xsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [1]
      resolution: [8]
      t_end: [1]
      alpha: [0]
      epsilon: [1.0]
    - name: fig2.2-alpha1  # Fig 2.2 bottom: SPH with alpha = 1 and alpha-SPH (and Fig 2.3)
      scheme: [sph, asph]
      lattice: [offset]
      eos: [isothermal]
      v0: [1]
      resolution: [8]
      t_end: [1]
    - name: fig2.4  # 4 layers of penetration: XSPH, Mach 10, t = 2/v0
      scheme: [xsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [5]
      resolution: [8]
      t_end_v0: [2]
    - name: fig2.5-long  # Mach 40 alpha keeps rising after 4/v0 (Section 2.4.1: ~3.5 eventually)
      scheme: [asph, axsph]
      lattice: [offset]
      eos: [isothermal]
      v0: [20]
      resolution: [8]
      t_end_v0: [8]
      half_length: [auto]
    - name: fig2.6  # max alpha, Mach 10: the cubic lattice (offset and unaligned: Tables 2.1, 2.4)
      scheme: [asph]
      lattice: [cubic]
      eos: [isothermal]
      v0: [5]
      resolution: [8]
      t_end_v0: [4]
      half_length: [auto]
    - name: fig2.7  # max alpha, Mach 10, unaligned lattice, resolutions 6-12
      scheme: [asph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [5]
      resolution: [6, 8, 10, 12]
      t_end_v0: [4]
      half_length: [auto]
    - name: fig2.8  # Mach 2 isothermal, t = 1
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [1]
      resolution: [11]
      t_end: [1]
    - name: fig2.9  # Mach 20 isothermal, t = 0.25
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [10]
      resolution: [11]
      t_end: [0.25]
    - name: fig2.9-eq27  # the same with eq 2.7's h alone, no neighbour floor
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [10]
      resolution: [11]
      t_end: [0.25]
      min_neighbours: [0]
    - name: fig2.10  # Mach 2 adiabatic, t = 1
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [adiabatic]
      v0: [1]
      resolution: [11]
      t_end: [1]
    - name: fig2.11  # Mach 20 adiabatic, t = 0.1
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [adiabatic]
      v0: [10]
      resolution: [11]
      t_end: [0.1]
    - name: speed-mach2  # L1 density error against wall time, Mach 2 isothermal at t = 1
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [1]
      resolution: [4, 6, 8]
      t_end: [1]
      integrator: [rk2, leapfrog]
      half_length: [auto]
    - name: speed-mach20  # the same for Mach 20 at t = 0.25, up to 12 (issue 15)
      scheme: [sph, xsph, asph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [10]
      resolution: [4, 6, 8, 10, 12]
      t_end: [0.25]
      integrator: [rk2, leapfrog]
      half_length: [auto]
    - name: courant  # Mach 20: the Courant factor at which each integrator trips a guard, with
                     # the force criterion (f = 0.25) and without it (f = 1000)
      scheme: [sph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [10]
      resolution: [8]
      t_end: [0.25]
      integrator: [rk2, leapfrog]
      courant: [0.3, 0.6, 1.2, 2.4, 4.8]
      force_factor: [0.25, 1000]
# Initial conditions of the disk runs at the thesis's particle numbers (Sections 4.5, 4.6, 6.1):
# 1e6 particles (Figs 4.4, 4.19), 4e6 at 50 K (Section 4.6.2), 6e6 in the two-phase disk of
# 1e9 Msun (Section 6.1), and the two-armed runs of Fig 4.8. Fig 4.2 draws 1e5 of the 1e6 settled.
settle:
  threads: 4
  runtime: 240
  mem_mb: 8000
  fig4_2_n: 1000000
ics:
  threads: 4
  runtime: 120
  mem_mb: 16000
  sets:
    - {name: T10, n: 1000000, temperature: 10}
    - {name: T50, n: 4000000, temperature: 50}
    - {name: T100, n: 1000000, temperature: 100}
    - {name: T1000, n: 1000000, temperature: 1000}
    - {name: T10000, n: 1000000, temperature: 10000}
    - {name: two-phase, n: 6000000, two_phase: true}
    - {name: N2-T100, n: 1000000, temperature: 100, n_arms: 2}
    - {name: N2-T10000, n: 1000000, temperature: 10000, n_arms: 2}
    # Fig 7.2: two-phase gas on circular orbits of the axisymmetric potential, for the live disk
    - {name: two-phase-axisymmetric, n: 1000000, two_phase: true, spiral: false}
    # the Chapter 4 convergence chart: 50 K at 2.5e5 and 1e6 beside T50 (4e6)
    - {name: conv-T50-n250000, n: 250000, temperature: 50}
    - {name: conv-T50-n1000000, n: 1000000, temperature: 50}
disk:
  # Thesis Sections 4.5-4.6, 6.1: 1e6 particles for 200-300 Myr (4e6 at 50 K, 6e6 two-phase),
  # with the thesis's Runge-Kutta integrator.
  threads: 4
  mem_mb: 16000
  runtime: 2880
  integrator: rk2
  runs:
    - {name: T10, ics: T10, temperature: 10, t_end: 300, snapshot_every: 10}
    - {name: T50, ics: T50, temperature: 50, t_end: 300, snapshot_every: 10}
    - {name: T100, ics: T100, temperature: 100, t_end: 300, snapshot_every: 10}
    - {name: T1000, ics: T1000, temperature: 1000, t_end: 300, snapshot_every: 10}
    - {name: T10000, ics: T10000, temperature: 10000, t_end: 300, snapshot_every: 10}
    - {name: two-phase, ics: two-phase, two_phase: true, t_end: 300, snapshot_every: 10}
    - {name: N2-T100, ics: N2-T100, temperature: 100, t_end: 300, snapshot_every: 10}
    - {name: N2-T10000, ics: N2-T10000, temperature: 10000, t_end: 300, snapshot_every: 10}
    # Chapter 4: the convergence runs (100 Myr at 50 K); the 1e6 one to 120 Myr with a snapshot
    # every 2 Myr also gives the particle tracks of Figs 4.11-4.13 and 4.22.
    - {name: conv-T50-n250000, ics: conv-T50-n250000, temperature: 50, t_end: 100, snapshot_every: 10}
    - {name: conv-T50-n1000000, ics: conv-T50-n1000000, temperature: 50, t_end: 120, snapshot_every: 2}
    # Section 7.2: the 10^4 K disk with self-gravity at 1, 2 and 5e9 Msun (Fig 7.1 is the 2e9
    # one; the thesis's 5e9 disk "collapses rapidly in the spiral arms"), with sink particles
    # (which need the leapfrog integrator).  Sinks form at 1000 cm^-3 (31 Msun pc^-3), below
    # the density where SPH stops resolving the Jeans mass at 5e3 Msun per particle (2 x 57
    # particles per Jeans mass, Bate & Burkert 1997: ~180 Msun pc^-3 at 10^4 K), within 10 pc
    # (~1.5 h there).
    - {name: G1e9, ics: T10000, temperature: 10000, t_end: 100, snapshot_every: 10,
       integrator: leapfrog, self_gravity: true, disk_mass: 1.0e+9, sink_density_cm3: 1000,
       sink_radius_pc: 10}
    - {name: G2e9, ics: T10000, temperature: 10000, t_end: 100, snapshot_every: 10,
       integrator: leapfrog, self_gravity: true, disk_mass: 2.0e+9, sink_density_cm3: 1000,
       sink_radius_pc: 10}
    - {name: G5e9, ics: T10000, temperature: 10000, t_end: 100, snapshot_every: 10,
       integrator: leapfrog, self_gravity: true, disk_mass: 5.0e+9, sink_density_cm3: 1000,
       sink_radius_pc: 10}
    # Section 7.2, Fig 7.2: the two-phase gas (1e6, the thesis's usual number; its Fig 7.2
    # does not say) in the potential of the live stellar disk below.
    - {name: two-phase-live, ics: two-phase-axisymmetric, two_phase: true, t_end: 250,
       snapshot_every: 10, integrator: leapfrog, stellar_disk: live}
# Fig 7.1 and the collapse chart from the self-gravitating runs above.
gravity:
  fig7_1: {run: G2e9, compare: T10000, time: 100}
  collapse: [G1e9, G2e9, G5e9]
# Fig 7.2: a live exponential stellar disk (3e10 Msun, Q = 1.3, the model's defaults) of 5e5
# star particles in the thesis's halo, 250 Myr, and the two-phase gas in it beside the fixed
# spiral's (the thesis's N-body disk, Sellwood & Carlberg 1984, is not specified further).
stellar_disk:
  threads: 4
  mem_mb: 16000
  runtime: 2880
  runs:
    - {name: live, n: 500000, t_end: 250, dt: 0.5, snapshot_every: 5}
  fig7_2: {gas: two-phase-live, compare: two-phase, time: 150}
# Fig 7.3 as the thesis made it: the 300 x 300 pc section of the 50 K run (4e6 particles of
# 125 Msun) re-run at 80 times the resolution (1.6 Msun per particle), from 80 to 100 Myr.
# The clouds of the Fig 6.8 section below the thesis's particle mass: zoomed 8 ways (16 Msun)
# and 27 ways (4.6 Msun), beside the 4e6-particle run itself (results/figures/zoom_convergence).
zoom:
  threads: 4
  mem_mb: 16000
  runtime: 2880
  runs:
    - {name: fig7.3, run: T50, time: 100, start: 80, centre: [5.15, 5.15], frame: pattern,
       size: 0.3, factor: 80}
    - {name: T50-section, run: T50, time: 100, start: 80, centre: [-7.2, -2.3], size: 1.2,
       factor: 8}
  fig7_3: fig7.3
  convergence: {of: T50-section, factors: [27]}
# Thesis Chapter 3 at the thesis's particle numbers: 2e5 per run and every N^H point of the
# fractals (1953125 and 2985984; n_fractal caps both), three seeds, the slope against N up to
# 2e5 and 1e6 for the fractal.
chapter3:
  threads: 4
  runtime: 2880
  mem_mb: 16000
  n: 200000
  n_fractal: 3000000
  seeds: [1, 2, 3]
  convergence:
    scenes: [sp-clumps0.1, sp-fractal2.2]
    n: [10000, 20000, 50000, 100000, 200000]
# H2 at the thesis's particle numbers (1e6; 4e6 at 50 K, 6e6 two-phase): the runs above, the
# sweep of Section 5.3.2 over the 50 K run, the variants on it; the fraction against N needs
# runs at several N (here only T50 itself).
h2:
  threads: 4
  mem_mb: 32000
  runtime: 240
  runs: [T10, T50, T100, T1000, T10000, two-phase, N2-T100, N2-T10000]
  variants:
    runs: [T50]
  resolution_runs: [T50]
  resolution_t_max: 300
  figures:
    fig5_3_run: T50
# Chapter 4 / Section 6.2 products at the thesis's particle numbers; the tracks from the 1e6
# run at 50 K, the convergence chart at 2.5e5, 1e6 and 4e6 particles.
chapter4:
  runs: {tracks: conv-T50-n1000000}
  convergence: [conv-T50-n250000, conv-T50-n1000000, T50]
  settled: 1000000
  threads: 4
  mem_mb: 32000
  runtime: 240
# Molecular cloud catalogues at the thesis's particle numbers: the thesis's runs, times,
# thresholds and cell (Sections 5.4, 6.2.2); the section of Figs 6.7-6.8 on the arm at 7.5 kpc.
clumps:
  threads: 4
  mem_mb: 32000
  runtime: 120
  catalogues:
    - {run: two-phase, time: 100, method: cf1}
    - {run: two-phase, time: 100, method: cf2}
    - {run: T50, time: 100, method: cf1}
    - {run: T50, time: 100, method: cf2}
    - {run: two-phase, time: 200, method: cf1}
    - {run: two-phase, time: 200, method: cf2}
  resolution_runs: [conv-T50-n250000, conv-T50-n1000000, T50]
  cell_pc: 5
  thresholds: {cf1: 100, cf2: 0.001}
  min_particles: 30
  # Figs 6.7-6.8 from the runs themselves, at the thesis's particle mass
  section_runs: {two: two-phase, single: T50}
  two_phase_run: two-phase
  single_run: T50
  time: 100
  late_time: 200
  section: [-7.8, -6.6, -2.9, -1.7]
  quarter: [-10.0, 0.0, -10.0, 0.0]
  lv: {runs: [T50], two_phase_run: two-phase, time: 100, threshold: 10}
