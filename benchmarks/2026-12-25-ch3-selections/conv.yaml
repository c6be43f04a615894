# Chapter 3 convergence study (issue 16): every row of Table 3.1 at 2.5e4, 5e4 and 1e5, seed 1.
chapter3:
  threads: 1
  n: 100000
  n_fractal: 100000
  seeds: [1]
  scenes: [st-m10-uniform, st-m10-clumps0.1, st-m10-clumps0.2, st-m20-uniform, st-m20-clumps0.1,
           st-m20-clumps0.2, sp-uniform, sp-clumps0.1, sp-clumps0.2, sp-nested, sp-fractal2.2,
           sp-fractal2.7]
  convergence:
    scenes: [st-m10-uniform, st-m10-clumps0.1, st-m10-clumps0.2, st-m20-uniform, st-m20-clumps0.1,
             st-m20-clumps0.2, sp-uniform, sp-clumps0.1, sp-clumps0.2, sp-nested, sp-fractal2.2,
             sp-fractal2.7]
    n: [25000, 50000]
