# The smoke configuration: every product from tiny runs, in minutes (CI runs it end to end).
profile: smoke
# CI smoke test: two tiny shock tubes (the plainest scheme and the one with every switch on),
# and every Chapter 2 product at 4 particles per unit length from the fewest runs that feed it
# (Figs 2.9, 2.11, the Mach 20 speed chart and the Mach scan reuse code the others test; the
# Courant sweep has one stable run and one the timestep guard stops).
shocktube:
  threads: 1
  history_samples: 20
  sweeps:
    - name: smoke
      scheme: [sph, axsph]
      lattice: [unaligned]
      eos: [isothermal]
      v0: [1.0]
      resolution: [4]
      t_end: [0.2]
    - {name: calibration, scheme: [sph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [4], alpha: [0], half_length: [auto], pressure_free: [true]}
    - {name: table2.1, scheme: [asph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [4], half_length: [auto]}
    - {name: table2.4, scheme: [asph], lattice: [unaligned], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [4], half_length: [auto]}
    - {name: table2.2, scheme: [axsph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [4], source_factor: [1, 10], half_length: [auto]}
    - {name: table2.3, scheme: [xsph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [2], alpha: [0], epsilon: [1.0], half_length: [auto]}
    - {name: fig2.2-alpha0, scheme: [sph, xsph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [1], alpha: [0], epsilon: [1.0]}
    - {name: fig2.2-alpha1, scheme: [sph, asph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [1]}
    - {name: fig2.4, scheme: [xsph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [2]}
    - {name: fig2.6, scheme: [asph], lattice: [cubic], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [4], half_length: [auto]}
    - {name: fig2.7, scheme: [asph], lattice: [unaligned], eos: [isothermal], v0: [5],
       resolution: [4], t_end_v0: [1]}
    - {name: fig2.8, scheme: [sph], lattice: [unaligned], eos: [isothermal], v0: [1],
       resolution: [4], t_end: [0.3]}
    - {name: fig2.10, scheme: [axsph], lattice: [unaligned], eos: [adiabatic], v0: [1],
       resolution: [4], t_end: [0.3]}
    - {name: speed-mach2, scheme: [sph], lattice: [unaligned], eos: [isothermal], v0: [1],
       resolution: [4], t_end: [0.3], integrator: [rk2, leapfrog]}
    - {name: fig2.9-eq27, scheme: [xsph], lattice: [unaligned], eos: [isothermal], v0: [10],
       resolution: [4], t_end: [0.05], min_neighbours: [0, 30]}
    - {name: failure-map, scheme: [asph], lattice: [unaligned], eos: [isothermal], v0: [1],
       resolution: [4], t_end_v0: [4], half_length: [auto]}
    - {name: courant, scheme: [sph], lattice: [unaligned], eos: [isothermal], v0: [10],
       resolution: [4], t_end: [0.1], integrator: [rk2], courant: [0.3, 8.0],
       force_factor: [1000]}
# Two tiny sets of disk initial conditions from 2000 test particles settled for 50 Myr.
settle:
  threads: 1
  t_settle: 50.0
  fig4_2_n: 2000
  fig4_2_shown: 2000
  fig4_1_spacing: 0.5
ics:
  threads: 1
  sets:
    - {name: smoke-T50, n: 2000, temperature: 50}
    - {name: smoke-two-phase, n: 2000, two_phase: true}
    - {name: smoke-two-phase-axisymmetric, n: 2000, two_phase: true, spiral: false}
disk:
  threads: 1
  runs:
    - {name: smoke-T50, ics: smoke-T50, temperature: 50, t_end: 4, snapshot_every: 2}
    - {name: smoke-two-phase, ics: smoke-two-phase, two_phase: true, t_end: 2, snapshot_every: 2}
    - {name: smoke-G5e9, ics: smoke-T50, temperature: 10000, t_end: 2, snapshot_every: 2,
       integrator: leapfrog, self_gravity: true, disk_mass: 5.0e+9, sink_density_cm3: 30,
       sink_radius_pc: 200}
    - {name: smoke-two-phase-live, ics: smoke-two-phase-axisymmetric, two_phase: true,
       t_end: 2, snapshot_every: 2, stellar_disk: smoke-stars}
# A tiny live stellar disk, the two-phase gas in it and Fig 7.2.
stellar_disk:
  threads: 1
  runs:
    - {name: smoke-stars, n: 400, t_end: 2, dt: 0.5, snapshot_every: 1}
  fig7_2: {gas: smoke-two-phase-live, compare: smoke-two-phase, time: 2}
# Fig 7.1 and the collapse chart from the tiny self-gravitating run.
gravity:
  fig7_1: {run: smoke-G5e9, compare: smoke-T50, time: 2}
  collapse: [smoke-G5e9]
# A tiny zoom of the 50 K run (2 to 4 Myr, a 1 kpc section split 4 ways) and Fig 7.3 from it.
zoom:
  threads: 1
  runs:
    - {name: smoke-zoom, run: smoke-T50, time: 4, start: 2, centre: [7.5, 0.0], size: 1.0,
       factor: 4, buffer: 1.0}
  fig7_3: smoke-zoom
  convergence: {of: smoke-zoom, factors: [8]}
# Two tiny Chapter 3 runs (uniform gas with constant-pressure boundaries and a 2.2D fractal with
# the pressure switch) and the analytic figures, for the workflow test.
chapter3:
  threads: 1
  n: 1000
  seeds: [1]
  scenes: [sp-uniform, sp-fractal2.2]
  convergence: {scenes: [], n: []}
  settle: {crossings: 0.5, segments: 2}
  mass_loading: {n_seeds: 2}
  analytic: {n_collisions: 5}
# H2 on the two tiny disk runs: every H2 product at 2000 particles and 2-4 Myr.
h2:
  threads: 1
  runs: [smoke-T50, smoke-two-phase]
  sweeps:
    - {name: mass-photo, run: smoke-T50, disk_mass_factor: [0.1, 1, 10],
       photodissociation_factor: [0.1, 1]}
  variants:
    runs: [smoke-T50]
    list:
      - {name: no-dust, dust: false}
      - {name: current-column, column_time: current}
  resolution_runs: [smoke-T50]
  resolution_t_max: 4
  parcel: {t_end: 2, output_every: 0.5, step: 0.05}
  figures:
    single_run: smoke-T50
    two_phase_run: smoke-two-phase
    fig5_3_run: smoke-T50
    fig5_4_runs: [smoke-T50]
    fig5_5_runs: [smoke-T50, smoke-two-phase]
    fig5_2_time: 4
    fig5_5_time: 2
    fig5_6_time: 4
    fig5_7_times: [2, 4]
    fig5_10_times: [2, 4]
    fig6_4_time: 2
    fig6_5_time: 2
# The Chapter 4 / Section 6.2 products of the two tiny disk runs (the others have no run here).
chapter4:
  runs: {t50: smoke-T50, two_phase: smoke-two-phase, tracks: smoke-T50}
  convergence: [smoke-T50]
  settled: 2000
  fig4_10_t_end: 10.0
  threads: 1
# Cloud catalogues of the two tiny disk runs (both have their H2 above): CF1 and CF2 at 2 Myr,
# the 50 K run again at 4 Myr, thresholds lowered to suit 2000 particles (1e9 / 2000 Msun each).
clumps:
  threads: 1
  catalogues:
    - {run: smoke-two-phase, time: 2, method: cf1}
    - {run: smoke-two-phase, time: 2, method: cf2}
    - {run: smoke-T50, time: 2, method: cf1}
    - {run: smoke-T50, time: 2, method: cf2}
    - {run: smoke-T50, time: 4, method: cf1}
  resolution_runs: [smoke-T50]
  cell_pc: 50
  thresholds: {cf1: 1, cf2: 1.0e-6}
  min_particles: 2
  two_phase_run: smoke-two-phase
  single_run: smoke-T50
  # the global run (merged over config.yaml, whose section run is its own zoom)
  section_runs: {two: smoke-two-phase, single: smoke-T50}
  time: 2
  late_time: 2
  section: [-9.0, -3.0, -6.0, 0.0]
  quarter: [-10.0, 0.0, -10.0, 0.0]
  lv: {runs: [smoke-T50], two_phase_run: smoke-two-phase, time: 2, threshold: 1}
