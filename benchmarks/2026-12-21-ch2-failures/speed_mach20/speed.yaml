# Speed against accuracy at Mach 20, resolutions 8-12 (issue 15), in the narrow box
# (|y|, |z| < 0.5; ../half_width). Merged over config/config.yaml, it replaces the shock-tube
# sweeps by this one:
#   snakemake -s Snakefile -d /tmp/speed20 --configfile config/config.yaml \
#     benchmarks/2026-12-21-ch2-failures/speed_mach20/speed.yaml --cores 2 \
#     results/figures/ch2_speed_accuracy_mach20.png
shocktube:
  sweeps:
    - {name: speed-mach20, scheme: [sph, xsph, asph, axsph], lattice: [unaligned],
       eos: [isothermal], v0: [10], resolution: [8, 10, 12], t_end: [0.25],
       integrator: [rk2, leapfrog], half_length: [auto], half_width: [0.5]}
