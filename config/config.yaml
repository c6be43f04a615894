# The default configuration: the whole reproduction sized for 2 cores, 344 jobs, every job on
# one thread, two jobs at a time (in the timing of 2026-12-23 the two-thread jobs kept 1.0-1.7
# of the two cores busy: disk runs 1.33, H2 1.0). Results do not depend on the thread count; to
# give one job more threads: `--set-threads disk_T50=2`. Timed from a clean folder on the 2-vCPU
# AMD EPYC (benchmarks/2026-12-24-default-workflow): 425 jobs in 64 min 0 s with the studies
# past the thesis listed below, which have since gone to config/thesis.yaml; from that run's own
# job times the 344 left take about 56 min (estimated, not timed).
profile: default
# Shock tubes: every table and figure of thesis Chapter 2 (Sections 2.3-2.5). The studies past
# it run in config/thesis.yaml (and, small, in config/smoke.yaml), not here. Five have figures
# of their own, which this configuration does not build (the report says so; 15.4 of the 125
# job-minutes of the 2026-12-24 timing): failure-map (ch2_failure_map), fig2.9-eq27
# (ch2_neighbour_floor), speed-mach2 and speed-mach20 (ch2_speed_accuracy_*) and courant
# (ch2_courant). Three add curves to a thesis figure, drawn here without them (6.5 job-minutes
# on 2026-12-23): mach-scan (Table 2.1 to Mach 80), fig2.5-long and Fig 2.7 at resolutions 4 and
# 6 in the thesis's box (too coarse for it; there at 6-12).
# Every key of a sweep but `name` lists values; the sweep runs every combination. All keys:
# workflow/schemas/config.schema.yaml.
# At the thesis's resolutions (8 particles per unit length for Section 2.4 and Figs 2.2-2.6,
# 11 for Figs 2.8-2.11, 6-12 for Fig 2.7) on a quarter of its cross-section: `half_width: [0.5]`
# is the periodic box |y|, |z| < 0.5 where the thesis has 1. The lattices of Fig 2.1 repeat
# with period 1/resolution in y and z, so the narrow box holds the same tube: at resolution 8
# it gives 74 of the 80 cells of Tables 2.1 and 2.4 exactly and 77 within a layer, for 3.9
# times less CPU (benchmarks/2026-12-21-ch2-failures/half_width; the 3 others are cells that
# a 1e-6 d displacement of the lattice moves further in either box). config/thesis.yaml keeps
# the thesis's box.
# Every tube holds h to at least 30 neighbours (experiments.shocktube MIN_NEIGHBOURS; without it
# XSPH's Mach 20 gas, compressed in x only, stacks into columns and runs away to 28 times the
# analytic density: fig2.9-eq27 in config/thesis.yaml).
shocktube:
  threads: 1
  sweeps:
    - {name: calibration, scheme: [sph], lattice: [offset], eos: [isothermal], v0: [1],
       resolution: [8], t_end_v0: [4], alpha: [0], half_length: [auto], half_width: [0.5],
       pressure_free: [true]}
    - {name: table2.1, scheme: [sph, xsph, asph, axsph], lattice: [offset], eos: [isothermal],
       v0: [1, 2, 5, 10, 20], resolution: [8], t_end_v0: [4], half_length: [auto],
       half_width: [0.5]}
    - {name: table2.4, scheme: [sph, xsph, asph, axsph], lattice: [unaligned],
       eos: [isothermal], v0: [1, 2, 5, 10, 20], resolution: [8], t_end_v0: [4],
       half_length: [auto], half_width: [0.5]}
    - {name: table2.2, scheme: [asph, axsph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [8], t_end_v0: [4], source_factor: [1, 2, 4, 10], half_length: [auto],
       half_width: [0.5]}
    - {name: table2.3, scheme: [xsph], lattice: [offset], eos: [isothermal], v0: [1, 5],
       resolution: [8], t_end_v0: [2], alpha: [0, 1],
       epsilon: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0], half_length: [auto], half_width: [0.5]}
    - {name: fig2.2-alpha0, scheme: [sph, xsph], lattice: [offset], eos: [isothermal], v0: [1],
       resolution: [8], t_end: [1], alpha: [0], epsilon: [1.0], half_width: [0.5]}
    - {name: fig2.2-alpha1, scheme: [sph, asph], lattice: [offset], eos: [isothermal], v0: [1],
       resolution: [8], t_end: [1], half_width: [0.5]}
    - {name: fig2.4, scheme: [xsph], lattice: [offset], eos: [isothermal], v0: [5],
       resolution: [8], t_end_v0: [2], half_width: [0.5]}
    - {name: fig2.6, scheme: [asph], lattice: [cubic], eos: [isothermal], v0: [5],
       resolution: [8], t_end_v0: [4], half_length: [auto], half_width: [0.5]}
    # Fig 2.7 at the thesis's 8-12 in the narrow box
    - {name: fig2.7, scheme: [asph], lattice: [unaligned], eos: [isothermal], v0: [5],
       resolution: [8, 10, 12], t_end_v0: [4], half_length: [auto], half_width: [0.5]}
    - {name: fig2.8, scheme: [sph, xsph, asph, axsph], lattice: [unaligned],
       eos: [isothermal], v0: [1], resolution: [11], t_end: [1], half_width: [0.5]}
    - {name: fig2.9, scheme: [sph, xsph, asph, axsph], lattice: [unaligned],
       eos: [isothermal], v0: [10], resolution: [11], t_end: [0.25], half_width: [0.5]}
    - {name: fig2.10, scheme: [sph, xsph, asph, axsph], lattice: [unaligned],
       eos: [adiabatic], v0: [1], resolution: [11], t_end: [1], half_width: [0.5]}
    - {name: fig2.11, scheme: [sph, xsph, asph, axsph], lattice: [unaligned],
       eos: [adiabatic], v0: [10], resolution: [11], t_end: [0.1], half_width: [0.5]}
chapter2:
  fig2_1_resolution: 8
# Test-particle settling and SPH initial conditions of the disk (thesis Section 4.5) at 1e5
# particles, 2e5 at 50 K (the thesis settles 1e6 and draws 1e5 of them as Fig 4.2): ~15 s per
# settled run at 1e5,
# a few seconds per set of initial conditions on 2 cores.
settle:
  threads: 1
  fig4_2_n: 100000
ics:
  threads: 1
  sets:
    - {name: T10, n: 100000, temperature: 10}
    - {name: T50, n: 200000, temperature: 50}  # the thesis too runs 50 K finer (4e6 to 1e6)
    - {name: T100, n: 100000, temperature: 100}
    - {name: T1000, n: 100000, temperature: 1000}
    - {name: T10000, n: 100000, temperature: 10000}
    - {name: two-phase, n: 100000, two_phase: true}             # Section 6.1, 1e9 Msun
    - {name: N2-T100, n: 100000, temperature: 100, n_arms: 2}     # Fig 4.8
    - {name: N2-T10000, n: 100000, temperature: 10000, n_arms: 2}
    # Chapter 4 convergence chart (results/figures/ch4_convergence.png): 50 K at 2.5e4, 5e4 and
    # 1e5 particles beside T50 (2e5); the contrast and peak density at 100 Myr against N.
    - {name: conv-T50-n25000, n: 25000, temperature: 50}
    - {name: conv-T50-n50000, n: 50000, temperature: 50}
    - {name: conv-T50-n100000, n: 100000, temperature: 50}
    # The 50 K disk in the potential with Phantom's constants (corotation 10.9 kpc, the thesis's
    # stated ~11 kpc; galsph.potentials.NAMED_POTENTIALS), beside Phantom's own run of it in
    # results/figures/disk_rings.png.
    - {name: T50-corotation11, n: 100000, temperature: 50, potential: corotation11}
disk:
  # The SPH disk runs (Sections 4.5-4.6, 6.1) at 1e5 particles, a tenth of the thesis's 1e6
  # (the 50 K runs T50 and T50-tracks at 2e5, the thesis's 4e6 / 20):
  # enough to show the spiral shocks, the temperature dependence of the arm contrast and the
  # spurs of Chapter 4 (see the issue notes for the convergence check against N).
  threads: 1
  integrator: leapfrog
  runs:
    - {name: T10, ics: T10, temperature: 10, t_end: 100, snapshot_every: 10}
    - {name: T50, ics: T50, temperature: 50, t_end: 300, snapshot_every: 10}
    - {name: T100, ics: T100, temperature: 100, t_end: 200, snapshot_every: 10}
    - {name: T1000, ics: T1000, temperature: 1000, t_end: 200, snapshot_every: 10}
    - {name: T10000, ics: T10000, temperature: 10000, t_end: 200, snapshot_every: 10}
    - {name: two-phase, ics: two-phase, two_phase: true, t_end: 200, snapshot_every: 10}
    - {name: N2-T100, ics: N2-T100, temperature: 100, t_end: 100, snapshot_every: 10}
    - {name: N2-T10000, ics: N2-T10000, temperature: 10000, t_end: 100, snapshot_every: 10}
    # Chapter 4 analyses (workflow/rules/figures_ch4.smk): the convergence runs (100 Myr at
    # 50 K, 2.5e4, 5e4 and 1e5 particles) and T50 again to 120 Myr with a snapshot every 2 Myr, the
    # particle tracks through the shock of Figs 4.11-4.13 and 4.22 (10 Myr apart the jump in
    # L_z at the shock, a few Myr long, is missed).
    - {name: conv-T50-n25000, ics: conv-T50-n25000, temperature: 50, t_end: 100, snapshot_every: 10}
    - {name: conv-T50-n50000, ics: conv-T50-n50000, temperature: 50, t_end: 100, snapshot_every: 10}
    - {name: conv-T50-n100000, ics: conv-T50-n100000, temperature: 50, t_end: 100, snapshot_every: 10}
    - {name: T50-tracks, ics: T50, temperature: 50, t_end: 120, snapshot_every: 2}
    - {name: T50-corotation11, ics: T50-corotation11, temperature: 50, t_end: 260,
       snapshot_every: 20}
# Zoom re-simulations (galsph zoom, thesis Section 7.2; workflow/rules/zoom.smk): Fig 7.3, a
# 300 x 300 pc section of spiral arm of the 50 K run (2e5 particles of 2500 Msun) at 100 Myr, its
# particles split 80 ways at 80 Myr (31 Msun each; the thesis: 80 times its 125 Msun) and the
# disk re-run to 100 Myr, about 90 s on 2 cores. The centre, in the pattern frame of the maps,
# is the arm's densest 300 pc cell at R = 6.5-8.5 kpc (415 particles at 2e5).
# T50-section: the 1.2 x 1.2 kpc section of Fig 6.8 split 15 ways (167 Msun, the thesis's
# particle mass) from 80 to 100 Myr, about a minute: Fig 6.8's clouds (clumps.section_runs).
# two-phase-section: the same section of the two-phase run (1e5 particles of 1e4 Msun) split
# 60 ways (167 Msun) from 50 to 100 Myr, about 4 minutes: Fig 6.7's clouds. Its cloud count
# depends on how long the gas has been at the fine mass: 18 from 80 Myr, 50 from 50 Myr, 45
# from 20 Myr (the thesis: 88; benchmarks/2026-12-21-zoom-clouds).
# convergence: that section again at K = 8 and 27 (312 and 93 Msun; zooms T50-section-K8 ...),
# about a minute with their H2 and catalogues: its clouds against particle mass
# (results/figures/zoom_convergence.png). Adding 64 to the factors (39 Msun, about 3.5 more
# minutes; benchmarks/2026-12-21-zoom-clouds) no longer fits the hour beside Chapter 2's
# failure map and neighbour-floor runs.
zoom:
  threads: 1
  runs:
    - {name: fig7.3, run: T50, time: 100, start: 80, centre: [5.15, 5.15], frame: pattern,
       size: 0.3, factor: 80}
    - {name: T50-section, run: T50, time: 100, start: 80, centre: [-7.2, -2.3], size: 1.2,
       factor: 15}
    - {name: two-phase-section, run: two-phase, time: 100, start: 50, centre: [-7.2, -2.3],
       size: 1.2, factor: 60}
  fig7_3: fig7.3
  convergence: {of: T50-section, factors: [8, 27]}
# Thesis Chapter 3 (Table 3.1, Figs 3.1-3.16) at 1e4 particles per run (the thesis: 2e5, and
# 2e6 / 3e6 for the fractals); one seed (config/thesis.yaml runs three: the scatter between
# realisations); the slope against N for two scenes at 5e3, 1e4 and 2e4. All keys:
# workflow/schemas/config.schema.yaml.
chapter3:
  threads: 1
  n: 10000
  seeds: [1]
  convergence:
    scenes: [sp-clumps0.1, sp-fractal2.2]
    n: [5000, 10000, 20000]
# H2 post-processed over the disk runs and the H2 figures of Chapters 5-6 (workflow/rules/h2.smk;
# every key and its thesis default: workflow/schemas/config.schema.yaml). Each run at disk mass
# x 1 and photodissociation x 1; the 50 K run swept over disk mass and photodissociation x {0.1,
# 1, 10} (9 points, each its own target); the model choices (dust, column length, column lag,
# sub-steps) on the 50 K run's 10 Myr snapshots (config/thesis.yaml: on its 2 Myr ones; adding
# T50-tracks to variants.runs here gives both cadences, 6 jobs and about 4 job-minutes more);
# the fraction against N from the Chapter 4 convergence runs. About a minute per 1e5-particle
# post-processing on 2 cores.
h2:
  threads: 1
  model: {recombination_efficiency: 0.3, zeta_cr: 6.0e-18, zeta_diss0: 4.17e-11, dust: true,
          column: scale-height, column_time: previous, substeps: 1}
  runs: [T10, T50, T100, T1000, T10000, two-phase, N2-T100, N2-T10000, T50-section,
         two-phase-section]
  sweeps:
    - {name: mass-photo, run: T50, disk_mass_factor: [0.1, 1, 10],
       photodissociation_factor: [0.1, 1, 10]}
  variants:
    runs: [T50]
    list:
      - {name: no-dust, dust: false}
      - {name: smoothing-length, column: smoothing-length}
      - {name: current-column, column_time: current}
      - {name: substeps-10, substeps: 10}
      - {name: midpoint-10, column_time: midpoint, substeps: 10}
  resolution_runs: [conv-T50-n25000, conv-T50-n50000, conv-T50-n100000, T50]
  resolution_t_max: 100
  figures:
    single_run: T50
    two_phase_run: two-phase
    fig5_3_run: T50
    fig5_7_times: [100, 290]
    fig5_10_times: [100, 120, 140]
# Figures and tables of the disk runs (thesis Chapter 4, Section 6.2 dynamics;
# workflow/rules/figures_ch4.smk) from the runs of disk.runs at 1e5 particles, 2e5 at 50 K
# (thesis: 1e6, 4e6 at 50 K, 6e6 two-phase). Each figure reads the snapshots nearest the thesis's times; the
# tracks figures (4.11-4.13, 4.22) read T50-tracks (2 Myr apart); the convergence chart compares
# 2.5e4, 5e4, 1e5 and 2e5 particles at 50 K after 100 Myr.
chapter4:
  runs: {t10: T10, t50: T50, t100: T100, t1000: T1000, t10000: T10000, two_phase: two-phase,
         n2_t100: N2-T100, n2_t10000: N2-T10000, tracks: T50-tracks}
  convergence: [conv-T50-n25000, conv-T50-n50000, conv-T50-n100000, T50]
  settled: 100000
  threads: 1
# Molecular cloud catalogues and their figures (thesis Sections 5.4, 6.2.1-6.2.3;
# workflow/rules/clumps.smk; every key: workflow/schemas/config.schema.yaml). CF1 and CF2 on the
# two-phase and 50 K runs at 100 Myr and the two-phase run at 200 Myr, 5 pc cells, thresholds
# 100 Msun per cell (CF1) and 0.001 g cm^-2 (CF2). The section of Figs 6.7-6.8 is a 1.2 x 1.2 kpc
# box centred on the arm at R = 7.5 kpc, azimuth -162 deg (x = -7.2, y = -2.3 kpc), where the H2
# of both runs peaks at 100 Myr; Fig 6.9 is over the quarter x < 0, y < 0. The l-v catalogues:
# CF1 at 10 Msun per cell on the 50 K and two-phase runs at 100 Myr. The resolution table
# (results/tables/clumps_resolution.csv) sets the 50 K catalogues at 2.5e4, 5e4, 1e5 and 2e5 side
# by side.
clumps:
  threads: 1
  catalogues:
    - {run: two-phase, time: 100, method: cf1}
    - {run: two-phase, time: 100, method: cf2}
    - {run: T50, time: 100, method: cf1}
    - {run: T50, time: 100, method: cf2}
    - {run: two-phase, time: 200, method: cf1}
    - {run: two-phase, time: 200, method: cf2}
    # CF2 of the section zooms (their CF1 comes with section_runs below)
    - {run: two-phase-section, time: 100, method: cf2}
    - {run: T50-section, time: 100, method: cf2}
  resolution_runs: [conv-T50-n25000, conv-T50-n50000, conv-T50-n100000, T50]
  cell_pc: 5
  thresholds: {cf1: 100, cf2: 0.001}
  min_particles: 30
  two_phase_run: two-phase
  single_run: T50
  # Figs 6.7 and 6.8 from the zooms two-phase-section and T50-section, at the thesis's
  # 167 Msun per particle
  section_runs: {two: two-phase-section, single: T50-section}
  time: 100
  late_time: 200
  section: [-7.8, -6.6, -2.9, -1.7]
  quarter: [-10.0, 0.0, -10.0, 0.0]
  lv: {runs: [T50], two_phase_run: two-phase, time: 100, threshold: 10}
# Section 7.2's simulations, Fig 7.1 (self-gravity, `gravity`) and Fig 7.2 (a live stellar disk,
# `stellar_disk`), are in config/thesis.yaml (and tiny in config/smoke.yaml): at this profile's
# sizes Fig 7.2 alone would add about 25 CPU minutes (5e4 stars for 250 Myr and 1e5 two-phase
# gas in their potential for 200 Myr; benchmarks/2026-12-25-live-stellar-disk), and the default
# already takes its hour.
gravity: {collapse: []}
stellar_disk: {runs: []}
