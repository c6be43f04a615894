$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  galsph workflow configuration. snakemake.utils.validate fills the defaults given here.
type: object
additionalProperties: false
# every number anywhere in the configuration is finite: YAML's .nan passes every bound
# (nan < 0 and nan > 0 are both false), and .inf passes any minimum (see $defs/finite)
$ref: "#/$defs/finite"
properties:
  profile:
    description: the name of this configuration (default, smoke, thesis), shown on the report page
    type: string
    default: custom
  shocktube:
    description: colliding-flow shock tubes (thesis Sections 2.3-2.5)
    type: object
    default: {}
    additionalProperties: false
    properties:
      threads: {type: integer, minimum: 1, default: 1, description: numba threads per run}
      mem_mb: {type: integer, minimum: 1, default: 2000, description: memory per run (MB)}
      runtime: {type: integer, minimum: 1, default: 60, description: wall time per run (minutes)}
      history_samples:
        type: integer
        minimum: 1
        default: 100
        description: evenly spaced times at which each run's history is sampled
      sweeps:
        description: >
          A list (so that a --configfile replaces it rather than merging into it) of named
          sweeps. A sweep lists values for each `galsph shocktube` option and runs every
          combination; its snapshots are results/shocktube/<name>/<run>.nc. Options left out
          take the thesis defaults.
        type: array
        default: []
        items: {$ref: "#/$defs/sweep"}
  settle:
    description: test-particle settling of the disk (thesis Section 4.5, Fig 4.2)
    type: object
    default: {}
    additionalProperties: false
    properties:
      seed: {type: integer, minimum: 0, default: 1, description: random seed of the positions}
      dt: {type: number, exclusiveMinimum: 0, default: 1.0, description: leapfrog step (Myr)}
      t_settle:
        description: settling time (Myr); null means 330 Myr (1.7 circular orbits at 7.5 kpc)
        type: [number, "null"]
        minimum: 0
        default: null
      spiral_ramp:
        description: time over which the spiral grows to full strength (Myr); null means the whole settling time
        type: [number, "null"]
        minimum: 0
        default: null
      switch_on:
        description: how the spiral's amplitude grows over spiral_ramp (quintic is Dehnen's 2000 smooth switch)
        enum: [linear, quintic]
        default: quintic
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per run}
      mem_mb: {type: integer, minimum: 1, default: 2000, description: memory per run (MB)}
      runtime: {type: integer, minimum: 1, default: 60, description: wall time per run (minutes)}
      fig4_2_n:
        description: the settled run (number of particles, four arms) drawn as Fig 4.2
        type: integer
        minimum: 1
        default: 100000
      fig4_2_shown: {type: integer, minimum: 1, default: 100000, description: particles drawn}
      fig4_1_spacing: {type: number, exclusiveMinimum: 0, default: 0.1, description: grid (kpc)}
  ics:
    description: 3D SPH initial conditions of the disk from settled particles (Section 4.5)
    type: object
    default: {}
    additionalProperties: false
    properties:
      seed: {type: integer, minimum: 0, default: 1, description: random seed of z, v, phases}
      scale_height: {type: number, exclusiveMinimum: 0, maximum: 10, default: 0.1, description: Gaussian sigma of z (kpc)}
      dispersion: {type: number, minimum: 0, maximum: 1, default: 0.025, description: of the orbital speed}
      threads: {type: integer, minimum: 1, default: 2, description: neighbour-search threads}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per set (MB)}
      runtime: {type: integer, minimum: 1, default: 60, description: wall time per set (minutes)}
      sets:
        description: >
          A list of named initial conditions, results/ics/<name>.nc; each is made from the
          settled run of its number of particles (and arms).
        type: array
        default: []
        items: {$ref: "#/$defs/ics_set"}
  disk:
    description: the SPH disk runs of thesis Sections 4.5-4.6 and 6.1 (galsph disk)
    type: object
    default: {}
    additionalProperties: false
    properties:
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per run}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per run (MB)}
      runtime: {type: integer, minimum: 1, default: 240, description: wall time per run (minutes)}
      integrator:
        description: time integrator of every run unless the run names one
        enum: [rk2, leapfrog]
        default: leapfrog
      runs:
        description: one entry per run; `ics` names a set of config ics.sets
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [name, ics, t_end, snapshot_every]
          properties:
            name: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
            ics: {type: string, description: "initial conditions: results/ics/<ics>.nc"}
            temperature: {type: number, exclusiveMinimum: 0, maximum: 1.0e+8, description: "K, single phase"}
            two_phase: {type: boolean, description: "keep the two phases of the ICs (Section 6.1)"}
            t_end: {type: number, exclusiveMinimum: 0, description: end time (Myr)}
            snapshot_every: {type: number, exclusiveMinimum: 0, description: snapshot interval (Myr)}
            integrator: {enum: [rk2, leapfrog]}
            self_gravity: {type: boolean, default: false, description: "the gas's own gravity (galsph disk --self-gravity; Section 7.2)"}
            gravity_theta: {type: number, exclusiveMinimum: 0, maximum: 1.5, description: "opening angle of the gravity tree (default 0.5)"}
            sink_density_cm3: {type: number, exclusiveMinimum: 0, description: "with self_gravity: gas denser than this (H cm^-3) may form sink particles (galsph disk --sink-density)"}
            sink_radius_pc: {type: number, exclusiveMinimum: 0, description: "the sinks' accretion radius (pc), with sink_density_cm3"}
            disk_mass: {type: number, exclusiveMinimum: 0, description: "rescale the particle masses to this total (Msun; galsph disk --disk-mass)"}
            stellar_disk: {type: string, description: "a run of config stellar_disk.runs: the gas feels its rigid halo and its stars instead of the fixed spiral (galsph disk --stellar-disk; Fig 7.2)"}
            sph:
              description: >
                SPH parameters of the run (galsph disk --alpha, --beta, ...; the engine's
                SPHParameters, whose docstring says what each is); unset: galsph disk's defaults
              type: object
              additionalProperties: false
              properties:
                alpha: {type: number, minimum: 0}
                beta: {type: number, minimum: 0}
                courant: {type: number, exclusiveMinimum: 0}
                force_factor: {type: number, exclusiveMinimum: 0}
                force_criterion: {enum: [total, hydro]}
                signal_speed: {enum: [monaghan1989, phantom]}
                timestepping: {enum: [individual, global]}
                min_neighbours: {type: integer, minimum: 0}
                h_tolerance: {type: number, exclusiveMinimum: 0}
                limiter_levels: {type: integer, minimum: 1}
                wake_up: {type: boolean}
          dependentRequired:
            sink_radius_pc: [sink_density_cm3]
          dependentSchemas:
            sink_density_cm3: {required: [sink_radius_pc], properties: {self_gravity: {const: true}}}
          oneOf:
            - {required: [temperature]}
            - {required: [two_phase], properties: {two_phase: {const: true}}}
  gravity:
    description: >
      self-gravitating disks (thesis Section 7.2; workflow/rules/gravity.smk): Fig 7.1 and the
      collapse of heavier disks into sink particles. The runs are disk.runs with self_gravity.
    type: object
    default: {}
    additionalProperties: false
    properties:
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per figure (MB)}
      runtime: {type: integer, minimum: 1, default: 30, description: wall time per figure (minutes)}
      fig7_1:
        description: "Fig 7.1: the self-gravitating run, the run without self-gravity beside it, the time"
        type: object
        additionalProperties: false
        required: [run, time]
        properties:
          run: {type: string, description: "a disk run with self_gravity (thesis: 2e9 Msun, 10^4 K)"}
          compare: {type: string, description: "the same gas without self-gravity (Fig 4.4d's run)"}
          time: {type: number, minimum: 0, description: "snapshot time (Myr; thesis 100)"}
      collapse:
        description: "disk runs with self_gravity and sinks for the sink-mass chart (thesis: 1, 2, 5e9 Msun)"
        type: array
        default: []
        items: {type: string}
  stellar_disk:
    description: >
      live stellar disks (thesis Section 7.2, Fig 7.2; workflow/rules/stellar_disk.smk): N-body
      runs of star particles (galsph stellar-disk) whose potential disk.runs with
      `stellar_disk` feel, and Fig 7.2 from one of them.
    type: object
    default: {}
    additionalProperties: false
    properties:
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per run}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per run (MB)}
      runtime: {type: integer, minimum: 1, default: 240, description: wall time per run (minutes)}
      runs:
        description: "one entry per N-body run: results/stellar/<name>/stars_<t>Myr.nc"
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [name, n, t_end]
          properties:
            name: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
            n: {type: integer, minimum: 100, description: number of star particles}
            t_end: {type: number, exclusiveMinimum: 0, description: end time (Myr)}
            dt: {type: number, exclusiveMinimum: 0, default: 0.5, description: leapfrog step (Myr)}
            snapshot_every: {type: number, exclusiveMinimum: 0, default: 5.0, description: "snapshot interval (Myr): the gas interpolates between snapshots"}
            theta: {type: number, exclusiveMinimum: 0, maximum: 1.5, default: 0.5, description: opening angle of the tree}
            seed: {type: integer, minimum: 0, default: 1}
            model:
              description: "the disk (galsph.ics.stellar_disk.StellarDiskModel; galsph stellar-disk --q-toomre, ...); unset: its defaults"
              type: object
              additionalProperties: false
              default: {}
              properties:
                disk_mass: {type: number, exclusiveMinimum: 0, description: Msun}
                scale_length: {type: number, exclusiveMinimum: 0, description: kpc}
                scale_height: {type: number, exclusiveMinimum: 0, description: "z0 of sech^2 (kpc)"}
                r_max: {type: number, exclusiveMinimum: 0, description: kpc}
                q_toomre: {type: number, exclusiveMinimum: 0}
                r_match: {type: number, exclusiveMinimum: 0, description: kpc}
                softening: {type: number, exclusiveMinimum: 0, description: kpc}
      fig7_2:
        description: "Fig 7.2: the gas run in a live disk, that disk, the fixed-potential run beside them, the time"
        type: object
        additionalProperties: false
        required: [gas, time]
        properties:
          gas: {type: string, description: "a disk run with stellar_disk (two-phase, as the thesis's)"}
          compare: {type: string, description: "the two-phase gas of the fixed spiral (Fig 6.1's run)"}
          time: {type: number, minimum: 0, description: "snapshot time (Myr)"}
  zoom:
    description: >
      zoom re-simulations of a section of a disk run at K times its mass resolution (galsph
      zoom; thesis Section 7.2, Fig 7.3)
    type: object
    default: {}
    additionalProperties: false
    properties:
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per zoom}
      mem_mb: {type: integer, minimum: 1, default: 6000, description: memory per zoom (MB)}
      runtime: {type: integer, minimum: 1, default: 240, description: wall time per zoom (minutes)}
      fig7_3: {type: string, description: "the zoom (a name of zoom.runs) drawn as Fig 7.3"}
      convergence:
        description: >
          the CF1 clouds of one zoom's section against particle mass
          (results/figures/zoom_convergence.png): the zoom `of` re-run at each factor of
          `factors` (zooms named <of>-K<factor>) beside its global run
        type: object
        additionalProperties: false
        required: [of, factors]
        properties:
          of: {type: string, description: "a zoom of zoom.runs (its centre in the snapshot frame)"}
          factors:
            type: array
            minItems: 1
            items: {type: integer, minimum: 2, maximum: 10000}
          cost_exponent:
            type: number
            exclusiveMinimum: 0
            default: 1.46
            description: >
              the engine's cost per simulated Myr grows as N^this: a global run at a zoom's
              particle mass (benchmarks/2026-12-18-signal-speed: 1.46)
      runs:
        description: one entry per zoom; `run` names a run of disk.runs
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [name, run, time, start, centre, size, factor]
          properties:
            name: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
            run: {type: string, description: "the global run: results/disk/<run>"}
            time: {type: number, exclusiveMinimum: 0, description: "time of the section (Myr), a snapshot of the run"}
            start: {type: number, minimum: 0, description: "snapshot the split particles start from (Myr)"}
            centre:
              description: centre of the section at `time` (x, y kpc, in `frame`)
              type: array
              minItems: 2
              maxItems: 2
              items: {type: number, minimum: -100, maximum: 100}
            frame:
              description: frame of `centre`, the snapshot's or the spiral pattern's (the maps')
              enum: [snapshot, pattern]
              default: snapshot
            size: {type: number, exclusiveMinimum: 0, maximum: 20, description: side of the square section (kpc)}
            factor: {type: integer, minimum: 2, maximum: 10000, description: children per split particle}
            buffer: {type: number, minimum: 0, maximum: 20, description: "margin split too (kpc; default half the size)"}
  chapter2:
    description: tables and figures of thesis Chapter 2 (workflow/rules/figures_ch2.smk)
    type: object
    default: {}
    additionalProperties: false
    properties:
      fig2_1_resolution: {type: integer, minimum: 2, default: 8, description: lattice of Fig 2.1}
      calibration_resolution:
        type: integer
        minimum: 2
        default: 8
        description: resolution of the exact free-streaming layer counts (thesis 8)
      speed_window_mach2:
        type: number
        exclusiveMinimum: 0
        default: 1.25
        description: L1 density error over |x| < this, Mach 2 (shock at 0.62 at t = 1)
      speed_window_mach20:
        type: number
        exclusiveMinimum: 0
        default: 0.25
        description: L1 density error over |x| < this, Mach 20 (shock at 0.025 at t = 0.25)
      mem_mb: {type: integer, minimum: 1, default: 2000, description: memory per product (MB)}
      runtime: {type: integer, minimum: 1, default: 30, description: wall time per product (minutes)}
  chapter3:
    description: the shocks and velocity dispersions of thesis Chapter 3 (Table 3.1, Figs 3.1-3.16)
    type: object
    default: {}
    additionalProperties: false
    properties:
      threads: {type: integer, minimum: 1, default: 1, description: numba threads per job}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per run (MB)}
      runtime: {type: integer, minimum: 1, default: 120, description: wall time per run (minutes)}
      n:
        description: >
          particles per run (about; the lattices and clumps round it), every scene; the thesis
          used 2e5, and all N^H fractal points (2e6 / 3e6)
        type: integer
        minimum: 100
        default: 10000
      n_fractal:
        description: particles of the fractal runs; null means n
        type: [integer, "null"]
        minimum: 100
        default: null
      seeds:
        description: >
          seeds of the distributions; every scene with random clumps or fractals runs once per
          seed (the uniform lattice and the oblique shocks only with the first); the mass
          loading and fractal tables use seeds 1..mass_loading.n_seeds
        type: array
        minItems: 1
        items: {type: integer, minimum: 0}
        default: [1, 2]
      scenes:
        description: the scenes to run (Table 3.1 rows and the oblique shocks of Section 3.2.5)
        type: array
        items:
          enum: [st-m10-uniform, st-m10-clumps0.1, st-m10-clumps0.2, st-m20-uniform,
                 st-m20-clumps0.1, st-m20-clumps0.2, sp-uniform, sp-clumps0.1, sp-clumps0.2,
                 sp-nested, sp-fractal2.2, sp-fractal2.7, sp-oblique45-clumps0.1,
                 sp-oblique30-clumps0.1]
        default: [st-m10-uniform, st-m10-clumps0.1, st-m10-clumps0.2, st-m20-uniform,
                  st-m20-clumps0.1, st-m20-clumps0.2, sp-uniform, sp-clumps0.1, sp-clumps0.2,
                  sp-nested, sp-fractal2.2, sp-fractal2.7, sp-oblique45-clumps0.1,
                  sp-oblique30-clumps0.1]
      convergence:
        description: the slope against N (first seed) of these scenes, at these particle numbers
        type: object
        default: {}
        additionalProperties: false
        properties:
          scenes:
            type: array
            items: {type: string}
            default: [sp-clumps0.1, sp-fractal2.2]
          n:
            type: array
            items: {type: integer, minimum: 100}
            default: [5000, 10000, 20000]
      settle:
        type: object
        default: {}
        additionalProperties: false
        properties:
          crossings: {type: number, exclusiveMinimum: 0, default: 2.0, description: "settling time, sound crossings of the clump radius"}
          segments: {type: integer, minimum: 1, default: 8, description: velocity resets while settling}
      dispersion:
        description: the measurement of Section 3.2.4 (galsph dispersion)
        type: object
        default: {}
        additionalProperties: false
        properties:
          size_min: {type: number, exclusiveMinimum: 0, default: 0.01}
          size_max: {type: number, exclusiveMinimum: 0, default: 1.0}
          n_sizes: {type: integer, minimum: 2, default: 15}
          max_regions: {type: integer, minimum: 1, default: 50}
          min_particles: {type: integer, minimum: 2, default: 10}
          selections:
            description: >
              shocked-gas rules measured (galsph dispersion --selection); the figures use
              energy (so it must be one), Table 3.1 gives the slope on each
            type: array
            uniqueItems: true
            contains: {const: energy}
            items: {enum: [energy, dense, density]}
            default: [energy, dense, density]
          los_step: {type: number, exclusiveMinimum: 0, maximum: 90, default: 10, description: "Fig 3.10 angle step (degrees)"}
          fit_min_h: {type: number, exclusiveMinimum: 0, default: 3.0, description: "slope fit from this many median h of the shocked gas (to where sigma levels off: analysis.dispersion.fit_range)"}
          fit_max: {type: number, exclusiveMinimum: 0, default: 0.5, description: slope fit up to this size}
      mass_loading:
        description: the semi-analytic estimate of Section 3.2.6 (Fig 3.11)
        type: object
        default: {}
        additionalProperties: false
        properties:
          n_seeds: {type: integer, minimum: 2, default: 20}
          n: {type: integer, minimum: 100, default: 200000, description: particles of the clumpy distribution}
          n_fractal: {type: [integer, "null"], minimum: 100, default: null, description: "fractal particles; null: all N^H points"}
          cell: {type: number, exclusiveMinimum: 0, default: 0.03125, description: grid cell side}
          min_cells: {type: integer, minimum: 2, default: 5, description: cells a region needs to count}
      analytic:
        description: the clump collisions of Section 3.3 (Figs 3.12-3.16)
        type: object
        default: {}
        additionalProperties: false
        properties:
          n_collisions: {type: integer, minimum: 1, default: 200}
          seed: {type: integer, minimum: 0, default: 1}
  h2:
    description: >
      H2 post-processed over the disk runs and the H2 figures of thesis Chapters 5-6
      (workflow/rules/h2.smk). Every run named here must be a run of disk.runs.
    type: object
    default: {}
    additionalProperties: false
    properties:
      enabled: {type: boolean, default: true, description: "false: no H2 rules or targets"}
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per job}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per job (MB)}
      runtime: {type: integer, minimum: 1, default: 60, description: wall time per job (minutes)}
      model:
        description: the constants of eqs 5.3-5.4 and the column model (thesis values)
        type: object
        default: {}
        additionalProperties: false
        properties:
          recombination_efficiency: {type: number, minimum: 0, maximum: 1, default: 0.3, description: "S of R_gr = 2.2e-18 S T^0.5"}
          zeta_cr: {type: number, minimum: 0, default: 6.0e-18, description: "cosmic-ray rate (s^-1)"}
          zeta_diss0: {type: number, exclusiveMinimum: 0, default: 4.17e-11, description: "unshielded photodissociation rate (s^-1)"}
          dust: {type: boolean, default: true, description: "exp(-3.74 A_V), A_V = N_H / 1.87e21 cm^-2"}
          column: {enum: [scale-height, smoothing-length], default: scale-height}
          column_time: {enum: [previous, current, midpoint], default: previous, description: "previous frame (thesis), self-consistent, or the exponential midpoint rule"}
          substeps: {type: integer, minimum: 1, default: 1, description: exponential sub-steps between snapshots}
          scale_height_cell: {type: number, exclusiveMinimum: 0, default: 0.25, description: "cell side (kpc) of the local scale height"}
          scale_height_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.6666666666666666, description: "mass fraction below the scale height (Section 4.5: 2/3)"}
          scale_height_min_particles: {type: integer, minimum: 1, default: 16}
      runs:
        description: disk runs post-processed at disk mass x 1, photodissociation x 1
        type: array
        default: [T10, T50, T100, T1000, T10000, two-phase, N2-T100, N2-T10000]
        items: {type: string}
      sweeps:
        description: >
          Paramspace sweeps over one run: every combination of the listed factors is a target
          results/h2/<run>/disk_mass_factor~F_photodissociation_factor~G.nc (Section 5.3.2)
        type: array
        default: [{name: mass-photo, run: T50, disk_mass_factor: [0.1, 1, 10], photodissociation_factor: [0.1, 1, 10]}]
        items:
          type: object
          additionalProperties: false
          required: [name, run, disk_mass_factor, photodissociation_factor]
          properties:
            name: {type: string, pattern: "^[A-Za-z0-9.-]+$"}
            run: {type: string}
            disk_mass_factor: {$ref: "#/$defs/positive"}
            photodissociation_factor: {$ref: "#/$defs/positive"}
      variants:
        description: model choices shown against the default (h2_variants figure)
        type: object
        default: {}
        additionalProperties: false
        properties:
          runs: {type: array, minItems: 1, items: {type: string}, default: [T50]}
          list:
            type: array
            default:
              - {name: no-dust, dust: false}
              - {name: smoothing-length, column: smoothing-length}
              - {name: current-column, column_time: current}
              - {name: substeps-10, substeps: 10}
              - {name: midpoint-10, column_time: midpoint, substeps: 10}
            items:
              type: object
              required: [name]
              additionalProperties: false
              properties:
                name: {type: string, pattern: "^[A-Za-z0-9.-]+$"}
                dust: {type: boolean}
                column: {enum: [scale-height, smoothing-length]}
                column_time: {enum: [previous, current, midpoint]}
                substeps: {type: integer, minimum: 1}
                scale_height_cell: {type: number, exclusiveMinimum: 0}
                recombination_efficiency: {type: number, minimum: 0, maximum: 1}
      resolution_runs:
        description: runs of one temperature at several N (the H2 fraction against N)
        type: array
        minItems: 1
        items: {type: string}
        default: [conv-T50-n25000, conv-T50-n50000, T50]
      resolution_t_max: {type: number, exclusiveMinimum: 0, default: 100, description: "Myr: compare up to this time"}
      parcel:
        description: the single parcel of Fig 5.1 (galsph h2-parcel)
        type: object
        default: {}
        additionalProperties: false
        properties:
          t_end: {type: number, exclusiveMinimum: 0, default: 30, description: Myr}
          output_every: {type: number, exclusiveMinimum: 0, default: 0.1, description: Myr}
          step: {type: number, exclusiveMinimum: 0, default: 0.001, description: Myr}
          column_length: {type: number, exclusiveMinimum: 0, default: 10, description: "fixed column length (pc)"}
          n0: {type: number, exclusiveMinimum: 0, default: 1, description: "pre-shock density (cm^-3)"}
          v0: {type: number, exclusiveMinimum: 0, default: 15, description: "shock speed (km/s)"}
      figures:
        description: which runs and times the figures use
        type: object
        default: {}
        additionalProperties: false
        properties:
          single_run: {type: string, default: T50, description: "Figs 5.2, 5.6, 5.7, 5.10, 6.6"}
          two_phase_run: {type: string, default: two-phase, description: "Figs 6.4-6.6"}
          fig5_3_run: {type: string, default: T50, description: "the run of the tracks"}
          fig5_3_point:
            description: "start point (kpc) of the tracks; null: where the most molecular particle starts"
            oneOf:
              - {type: "null"}
              - {type: array, items: {type: number}, minItems: 2, maxItems: 2}
            default: null
          fig5_4_runs: {type: array, minItems: 1, items: {type: string}, default: [T10, T50, T100, T1000, T10000]}
          fig5_5_runs: {type: array, minItems: 1, items: {type: string}, default: [T10, T100, T1000, T10000]}
          fig5_2_time: {type: number, minimum: 0, default: 100}
          fig5_5_time: {type: number, minimum: 0, default: 100}
          fig5_6_time: {type: number, minimum: 0, default: 100}
          fig5_7_times: {type: array, minItems: 1, items: {type: number, minimum: 0}, default: [100, 290]}
          fig5_10_times: {type: array, minItems: 1, items: {type: number, minimum: 0}, default: [100, 120, 140]}
          fig5_10_photodissociation_factor: {type: number, exclusiveMinimum: 0, default: 0.1}
          fig6_4_time: {type: number, minimum: 0, default: 100}
          fig6_5_time: {type: number, minimum: 0, default: 100}
  chapter4:
    description: >
      Figures and tables of the disk runs, thesis Chapter 4 and the dynamics of Section 6.2
      (workflow/rules/figures_ch4.smk). A role whose run is not in disk.runs is left out, and
      with it every product that needs it.
    type: object
    default: {}
    additionalProperties: false
    properties:
      runs:
        description: the disk run (a name of disk.runs) that plays each role
        type: object
        default: {t10: T10, t50: T50, t100: T100, t1000: T1000, t10000: T10000,
                  two_phase: two-phase, n2_t100: N2-T100, n2_t10000: N2-T10000,
                  tracks: T50-tracks}
        additionalProperties: false
        properties:
          t10: {type: string, description: "10 K (Fig 4.4)"}
          t50: {type: string, description: "50 K (Figs 4.3, 4.5-4.7, 4.9, 4.14-4.18, 4.20, 6.3)"}
          t100: {type: string, description: "100 K (Figs 4.4, 4.19)"}
          t1000: {type: string, description: "1000 K (Figs 4.4, 4.5, 4.19, 4.21)"}
          t10000: {type: string, description: "10^4 K (Figs 4.4, 4.5, 4.19)"}
          two_phase: {type: string, description: "two-phase disk (Figs 6.1-6.3)"}
          n2_t100: {type: string, description: "two-armed potential, 100 K (Fig 4.8)"}
          n2_t10000: {type: string, description: "two-armed potential, 10^4 K (Fig 4.8)"}
          tracks: {type: string, description: "50 K with frequent snapshots (Figs 4.11-4.13, 4.22)"}
      convergence:
        description: 50 K runs of several N for results/figures/ch4_convergence.png
        type: array
        default: [conv-T50-n25000, conv-T50-n50000, T50]
        items: {type: string}
      settled:
        description: particles of the settled run (four arms) whose test particles give Fig 4.10; null for none
        type: [integer, "null"]
        minimum: 1
        default: 100000
      fig4_10_t_end: {type: number, exclusiveMinimum: 0, default: 120.0, description: "Myr of test-particle tracks"}
      fig4_18_extent:
        description: the 2 x 4 kpc box of Fig 4.18 (x_min, x_max, y_min, y_max, kpc; the thesis does not say where)
        type: array
        minItems: 4
        maxItems: 4
        items: {type: number}
        default: [-8.0, -6.0, -3.0, 1.0]
      ring_time: {type: number, minimum: 0, default: 100.0, description: "Myr of the ring measures of disk_summary.csv"}
      spur_time: {type: number, minimum: 0, default: 160.0, description: "Myr of the spur spacing of disk_summary.csv"}
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per product}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per product (MB)}
      runtime: {type: integer, minimum: 1, default: 30, description: wall time per product (minutes)}
  clumps:
    description: >
      Molecular cloud catalogues (galsph clumps, thesis Sections 5.4, 6.2.1-6.2.3) and their
      figures and tables (workflow/rules/clumps.smk): results/clumps/<run>/<method>_t<time>.nc.
      A catalogue whose run is not in disk.runs (or with h2.enabled false) is left out, and with
      it every product that needs it.
    type: object
    default: {}
    additionalProperties: false
    properties:
      enabled: {type: boolean, default: true, description: "false: no clump rules or targets"}
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per job}
      mem_mb: {type: integer, minimum: 1, default: 4000, description: memory per job (MB)}
      runtime: {type: integer, minimum: 1, default: 30, description: wall time per job (minutes)}
      catalogues:
        description: >
          the catalogues to build, one per (run, time, method); all of them feed the slopes
          table (results/tables/cloud_spectra.csv) and results/tables/clumps_summary.csv
        type: array
        default:
          - {run: two-phase, time: 100, method: cf1}
          - {run: two-phase, time: 100, method: cf2}
          - {run: T50, time: 100, method: cf1}
          - {run: T50, time: 100, method: cf2}
          - {run: two-phase, time: 200, method: cf1}
          - {run: two-phase, time: 200, method: cf2}
        items:
          type: object
          additionalProperties: false
          required: [run, time, method]
          properties:
            run: {type: string, description: a run of disk.runs (with its H2 at the default point)}
            time: {type: number, minimum: 0, description: "snapshot time (Myr)"}
            method: {enum: [cf1, cf2], description: "grid finder CF1 (threshold) or CF2 (clumpfind)"}
      resolution_runs:
        description: >
          runs of one setup at several particle numbers: CF1 and CF2 at `time` for each, and
          results/tables/clumps_resolution.csv, the catalogue numbers against particle mass
        type: array
        items: {type: string}
        default: []
      cell_pc: {type: number, exclusiveMinimum: 0, default: 5, description: "grid cell (pc), Section 6.2.2"}
      thresholds:
        description: the finder thresholds (Section 6.2.2, both ~4 Msun pc^-2 on 5 pc cells)
        type: object
        default: {}
        additionalProperties: false
        properties:
          cf1: {type: number, exclusiveMinimum: 0, default: 100, description: "Msun of H2 per cell"}
          cf2: {type: number, exclusiveMinimum: 0, default: 0.001, description: "H2 column (g cm^-2)"}
      connectivity: {enum: [4, 8], default: 8, description: "cell neighbours: sides (4) or sides and corners (8)"}
      min_particles: {type: integer, minimum: 1, default: 30, description: "clumps with more than this many particles are the thesis's resolved clumps (Figs 6.7-6.12)"}
      two_phase_run: {type: string, default: two-phase, description: "the two-phase run of Figs 6.7, 6.9-6.12 (its CF1 catalogue at `time`)"}
      single_run: {type: string, default: T50, description: "the single-phase (50 K) run of Figs 6.8-6.10"}
      section_runs:
        description: >
          the runs of the section figures, Fig 6.7 (two) and Fig 6.8 (single), when not the
          global runs: a zoom of config zoom.runs covering `section` at the thesis's particle
          mass (<= 170 Msun), so that "more than 30 particles" means what it did there
        type: object
        default: {}
        additionalProperties: false
        properties:
          two: {type: string}
          single: {type: string}
      time: {type: number, minimum: 0, default: 100, description: "Myr of the figures' catalogues (thesis: 100)"}
      late_time: {type: number, minimum: 0, default: 200, description: "Myr of the later two-phase numbers of clumps_summary.csv (thesis: 200)"}
      section:
        description: >
          the 1.2 x 1.2 kpc section of Figs 6.7-6.8 (x_min, x_max, y_min, y_max, kpc, snapshot
          frame; the thesis does not say where): default a box on an arm at R = 7.5 kpc,
          azimuth -162 deg, where the H2 of both runs peaks at 100 Myr
        type: array
        minItems: 4
        maxItems: 4
        items: {type: number}
        default: [-7.8, -6.6, -2.9, -1.7]
      quarter:
        description: the quarter of the disk of Fig 6.9 (x_min, x_max, y_min, y_max, kpc)
        type: array
        minItems: 4
        maxItems: 4
        items: {type: number}
        default: [-10.0, 0.0, -10.0, 0.0]
      lv:
        description: >
          the l-v catalogues (Section 5.4: CF1, 5 pc cells, cells over 10 Msun of H2) and the
          l-v figures 5.11-5.14 (single-phase runs) and 6.13 (two-phase run);
          results/clumps/<run>/lv_t<time>.nc
        type: object
        default: {}
        additionalProperties: false
        properties:
          runs: {type: array, items: {type: string}, default: [T50], description: "single-phase runs (the first gives Figs 5.11-5.14)"}
          two_phase_run: {type: [string, "null"], default: two-phase, description: "the run of Fig 6.13 (null: none)"}
          time: {type: number, minimum: 0, default: 100, description: "snapshot time (Myr)"}
          threshold: {type: number, exclusiveMinimum: 0, default: 10, description: "Msun of H2 per cell"}
          extent:
            description: the grid of the l-v catalogues (kpc)
            type: array
            minItems: 4
            maxItems: 4
            items: {type: number}
            default: [-10.0, 10.0, -10.0, 10.0]
$defs:
  finite:
    # Refuses .nan, .inf and -.inf at any depth of the configuration. No JSON-schema bound
    # catches NaN (every comparison with it is false), so this matches what is NOT a finite
    # number: a NaN satisfies both `minimum: 0` and `exclusiveMaximum: 0`, which no real
    # number does, and an infinity lies beyond the largest double.
    description: no NaN or infinity anywhere
    not:
      anyOf:
        - {type: number, minimum: 0, exclusiveMaximum: 0}
        - {type: number, exclusiveMinimum: 1.7976931348623157e+308}
        - {type: number, exclusiveMaximum: -1.7976931348623157e+308}
    items: {$ref: "#/$defs/finite"}
    additionalProperties: {$ref: "#/$defs/finite"}
  ics_set:
    type: object
    additionalProperties: false
    required: [name, n]
    oneOf:
      - required: [temperature]
      - required: [two_phase]
    properties:
      name: {type: string, pattern: "^[A-Za-z0-9.-]+$", description: file name of the set}
      n: {type: integer, minimum: 2, description: number of particles}
      temperature: {type: number, exclusiveMinimum: 0, maximum: 1.0e+8, description: one temperature (K)}
      two_phase: {const: true, description: half the particles at 100 K, half at 1e4 K}
      disk_mass: {type: number, exclusiveMinimum: 0, description: "Msun (default 5e8; 1e9 two-phase)"}
      n_arms: {type: integer, minimum: 1, maximum: 16, description: spiral arms (default 4)}
      potential:
        description: named potential variant to settle in (galsph.potentials.NAMED_POTENTIALS)
        enum: [printed, corotation11]
        default: printed
      spiral:
        description: "settle with the spiral (default) or in its axisymmetric part alone, on circular orbits (the gas of a run in a live stellar disk, Fig 7.2)"
        type: boolean
        default: true
  numbers:
    type: array
    minItems: 1
    items: {type: number}
  positive:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  sweep:
    type: object
    additionalProperties: false
    required: [name, scheme, lattice, eos, v0, resolution]
    oneOf:
      - required: [t_end]
      - required: [t_end_v0]
    properties:
      name: {type: string, pattern: "^[A-Za-z0-9.-]+$", description: folder of the snapshots}
      scheme:
        type: array
        minItems: 1
        items: {enum: [sph, xsph, asph, axsph]}
      lattice:
        type: array
        minItems: 1
        items: {enum: [cubic, unaligned, offset]}
      eos:
        type: array
        minItems: 1
        items: {enum: [isothermal, adiabatic]}
      v0: {$ref: "#/$defs/positive", description: speed of each stream (units of the sound speed)}
      resolution:
        description: particles per unit length
        type: array
        minItems: 1
        items: {type: integer, minimum: 2}
      t_end: {$ref: "#/$defs/positive", description: end time}
      t_end_v0: {$ref: "#/$defs/positive", description: end time in units of 1/v0 (Table 2.1)}
      alpha: {$ref: "#/$defs/numbers"}
      beta: {$ref: "#/$defs/numbers"}
      epsilon: {$ref: "#/$defs/numbers"}
      source_factor: {$ref: "#/$defs/positive"}
      integrator:
        type: array
        minItems: 1
        items: {enum: [rk2, leapfrog]}
      timestepping:
        type: array
        minItems: 1
        items: {enum: [individual, global]}
      courant: {$ref: "#/$defs/positive"}
      force_factor: {$ref: "#/$defs/positive", description: "f of the force criterion dt = f sqrt(h/|a|)"}
      half_length:
        description: box half-length in x (default 4, the thesis's), or auto (long enough)
        type: array
        minItems: 1
        items:
          oneOf:
            - {type: number, exclusiveMinimum: 0}
            - {const: auto}
      half_width:
        description: "periodic box half-width in y and z (default 1, the thesis's; 0.5: the same lattice, a quarter of the particles)"
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
      pressure_free:
        description: no pressure (with alpha 0, free streaming; Section 2.4 calibration)
        type: array
        minItems: 1
        items: {type: boolean}
      min_neighbours:
        description: "neighbour-number floor of h (0: eq 2.7 alone; Fig 2.9 with and without)"
        type: array
        minItems: 1
        items: {type: integer, minimum: 0}
