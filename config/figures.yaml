# Manifest of every figure and table of the Dobbs (2007) thesis, in thesis order: for each,
# its thesis caption (shortened to its first sentence, quoted as the thesis prints it), whether
# galsph reproduces it, the file the default workflow (Snakefile, config/config.yaml) writes for
# it (`output`), and the CSV that puts the numbers the thesis quotes beside ours (`numbers`,
# where one exists); figures galsph does not reproduce give the `reason` instead (observations,
# diagrams and future work of Chapters 1 and 7, Table 1.1).  Figs 4.7 and 4.12, drawn diagrams
# in the thesis, are drawn here from data.  `extras:` lists the other figures and tables the
# workflow makes beyond the thesis's own: by the default configuration, or, marked
# `profile: thesis`, by config/thesis.yaml (and small in config/smoke.yaml) only.  Checked by
# tests/test_manifest.py.
figures:
  - id: fig1_1
    thesis: "Fig 1.1"
    caption: "The surface column density of HI, H<sub>2</sub> and total HI + H<sub>2</sub> are shown for the Galaxy (Wolfire et. al., 2003)."
    status: not reproduced
    reason: "observation: the Galaxy's HI and H2 surface densities of Wolfire et al. (2003), quoted, not simulated"
  - id: table1_1
    thesis: "Table 1.1"
    caption: "Table showing properties in relation to the distribution of the different components of atomic hydrogen in the ISM."
    status: not reproduced
    reason: "observation: filling factors, densities and scale heights of the ISM components from Cox (2005)"
  - id: fig1_2
    thesis: "Fig 1.2"
    caption: "The main spiral arms in the Galaxy, as mapped by Vallee (2005)."
    status: not reproduced
    reason: "diagram: a map of the Galaxy's spiral arms (Vallee 2005) with the coverage of CO surveys"
  - id: fig1_3
    thesis: "Fig 1.3"
    caption: "$^{12}\\text{CO}$ emission from the FCRAO Outer Galaxy Survey (Heyer et. al., 1998)."
    status: not reproduced
    reason: "observation: 12CO emission of the FCRAO Outer Galaxy Survey (Heyer et al. 1998)"
  - id: fig1_4
    thesis: "Fig 1.4"
    caption: "The velocity dispersion is plotted as a function of size scale, using data for 273 molecular clouds from Solomon et. al., 1987."
    status: not reproduced
    reason: "observation: velocity dispersion against size of the Solomon et al. (1987) clouds"
  - id: fig1_5
    thesis: "Fig 1.5"
    caption: "Colour image of H I 21 cm emission in M33 from Deul & van der Hulst (1987) with molecular clouds from Engargiola et. al., 2003."
    status: not reproduced
    reason: "observation: HI and molecular-cloud image of M33 (Deul & van der Hulst 1987; Engargiola et al. 2003)"
  - id: fig2_1
    thesis: "Fig 2.1"
    caption: "The different particle distributions used: cubic lattice (left), unaligned lattice (centre) and offset distribution (right)."
    status: reproduced
    output: results/figures/fig2_1.png
    numbers: results/figures/fig2_1_numbers.csv
  - id: fig2_2
    thesis: "Fig 2.2"
    caption: "Comparison of particle penetration for the SPH, XSPH and $\\alpha$ SPH codes."
    status: reproduced
    output: results/figures/fig2_2.png
    numbers: results/figures/fig2_2_numbers.csv
  - id: fig2_3
    thesis: "Fig 2.3"
    caption: "The values of $\\alpha$ for the particles in the $\\alpha$ SPH simulation shown in Figure 2.2."
    status: reproduced
    output: results/figures/fig2_3.png
    numbers: results/figures/fig2_3_numbers.csv
  - id: fig2_4
    thesis: "Fig 2.4"
    caption: "Example showing 4 layers of particle interpenetration."
    status: reproduced
    output: results/figures/fig2_4.png
    numbers: results/figures/fig2_4_numbers.csv
  - id: table2_1
    thesis: "Table 2.1"
    caption: "Table showing the number of particles for each layer which cross into the opposing stream for SPH, XSPH, $\\alpha$ SPH and $\\alpha$ XSPH codes."
    status: reproduced
    output: results/tables/table2_1.csv
    numbers: results/tables/table2_1_cells.csv
  - id: fig2_5
    thesis: "Fig 2.5"
    caption: "Plot showing values of the maximum value of $\\alpha$ with time, obtained for the $\\alpha$ SPH and $\\alpha$ XSPH codes, using results from the same simulations as given in Table 1."
    status: reproduced
    output: results/figures/fig2_5.png
    numbers: results/figures/fig2_5_numbers.csv
  - id: table2_2
    thesis: "Table 2.2"
    caption: "Table showing the number of particles for each layer which cross into the opposing stream for $\\alpha$ SPH and $\\alpha$ XSPH codes."
    status: reproduced
    output: results/tables/table2_2.csv
    numbers: results/tables/table2_2_cells.csv
  - id: table2_3
    thesis: "Table 2.3"
    caption: "The number of particles crossing into the opposing stream is tabulated for different values of $\\epsilon$."
    status: reproduced
    output: results/tables/table2_3.csv
    numbers: results/tables/table2_3_cells.csv
  - id: table2_4
    thesis: "Table 2.4"
    caption: "Table showing the number of particles for each layer which cross into the opposing stream for SPH, XSPH, $\\alpha$ SPH and $\\alpha$ XSPH codes."
    status: reproduced
    output: results/tables/table2_4.csv
    numbers: results/tables/table2_4_cells.csv
  - id: fig2_6
    thesis: "Fig 2.6"
    caption: "Plot showing the variation of the maximum value of $\\alpha$ with time for the unaligned lattice (solid), cubic lattice (dotted) and offset (dashed) distributions."
    status: reproduced
    output: results/figures/fig2_6.png
    numbers: results/figures/fig2_6_numbers.csv
  - id: fig2_7
    thesis: "Fig 2.7"
    caption: "Plot showing the variation of the maximum value of $\\alpha$ with time, for a resolution of 6 (solid), 8 (dotted), 10 (dashed) and 12 (dot-dash) particles per unit length."
    status: reproduced
    output: results/figures/fig2_7.png
    numbers: results/figures/fig2_7_numbers.csv
  - id: fig2_8
    thesis: "Fig 2.8"
    caption: "Comparison of Mach 2 isothermal shock for SPH , XSPH, $\\alpha$ SPH and $\\alpha$ XSPH at $t = 1$."
    status: reproduced
    output: results/figures/fig2_8.png
    numbers: results/figures/fig2_8_numbers.csv
  - id: fig2_9
    thesis: "Fig 2.9"
    caption: "Comparison of Mach 20 isothermal shock for SPH, XSPH, $\\alpha$ SPH and $\\alpha$ XSPH at $t=0.25$."
    status: reproduced
    output: results/figures/fig2_9.png
    numbers: results/figures/fig2_9_numbers.csv
  - id: fig2_10
    thesis: "Fig 2.10"
    caption: "Comparison of adiabatic Mach 2 shock for SPH, XSPH, $\\alpha$ SPH and $\\alpha$ XSPH at $t=1$."
    status: reproduced
    output: results/figures/fig2_10.png
    numbers: results/figures/fig2_10_numbers.csv
  - id: fig2_11
    thesis: "Fig 2.11"
    caption: "Comparison of adiabatic Mach 20 shock for SPH, XSPH, $\\alpha$ SPH and $\\alpha$ XSPH at $t=0.1$."
    status: reproduced
    output: results/figures/fig2_11.png
    numbers: results/figures/fig2_11_numbers.csv
  - id: table3_1
    thesis: "Table 3.1"
    caption: "Table showing the different runs performed and the distributions of gas used for initial conditions."
    status: reproduced
    output: results/tables/table3_1.csv
    numbers: results/tables/table3_1.csv
  - id: fig3_1
    thesis: "Fig 3.1"
    caption: "The column density distribution is shown for linear shock tests where gas is passed through a sinusoidal potential."
    status: reproduced
    output: results/figures/fig3_1.png
  - id: fig3_2
    thesis: "Fig 3.2"
    caption: "The column density distribution is shown for a shock test where the initial distribution consists of different radii clumps."
    status: reproduced
    output: results/figures/fig3_2.png
  - id: fig3_3
    thesis: "Fig 3.3"
    caption: "The column density distribution is shown for a shock test where gas distributed according to a 2.2D fractal is passed through a sinusoidal potential."
    status: reproduced
    output: results/figures/fig3_3.png
  - id: fig3_4
    thesis: "Fig 3.4"
    caption: "The one-dimensional velocity dispersion of the post-shock gas is plotted against size-scale for the 3D shock tube test."
    status: reproduced
    output: results/figures/fig3_4.png
    numbers: results/tables/table3_1.csv
  - id: fig3_5
    thesis: "Fig 3.5"
    caption: "This figure shows the one-dimensional velocity dispersion of the post-shock gas plotted against size-scale for the sinusoidal potential."
    status: reproduced
    output: results/figures/fig3_5.png
    numbers: results/tables/table3_1.csv
  - id: fig3_6
    thesis: "Fig 3.6"
    caption: "The 1D velocity dispersion dependence on size-scale is plotted for post-shock gas using an initial distribution of different size clumps."
    status: reproduced
    output: results/figures/fig3_6.png
    numbers: results/tables/table3_1.csv
  - id: fig3_7
    thesis: "Fig 3.7"
    caption: "The 1D velocity dispersion dependence on size-scale is plotted for post-shock gas where the initial distributions are a 2.2D (solid) and 2.7 D (dotted) fractal."
    status: reproduced
    output: results/figures/fig3_7.png
    numbers: results/tables/table3_1.csv
  - id: fig3_8
    thesis: "Fig 3.8"
    caption: "The column density distribution is shown for an oblique shock where the shock front is inclined at $45^\\circ$ to the $y$ axis."
    status: reproduced
    output: results/figures/fig3_8.png
  - id: fig3_9
    thesis: "Fig 3.9"
    caption: "The $v_x$ (solid) and $v_y$ (dotted) velocity dispersions are plotted against size-scale for post-shock gas where the shock is inclined at $45^\\circ$ (left) and $30^\\circ$ (right) to the $y$ axis."
    status: reproduced
    output: results/figures/fig3_9.png
  - id: fig3_10
    thesis: "Fig 3.10"
    caption: "The maximum velocity dispersion along the line sight is plotted against viewing angle $\\phi$ for the $45^\\circ$ (solid) and $30^\\circ$ (dotted) oblique shocks."
    status: reproduced
    output: results/figures/fig3_10.png
  - id: fig3_11
    thesis: "Fig 3.11"
    caption: "The dependence of the one-dimensional velocity dispersion of the post-shock gas on size-scale is plotted from our simulations (solid) (as in Figures 3.5 and 3.7) and the corresponding semi-analytical result (dotted)."
    status: reproduced
    output: results/figures/fig3_11.png
  - id: fig3_12
    thesis: "Fig 3.12"
    caption: "Diagram showing a collision with impact parameter $b$ between 2 spheres."
    status: reproduced
    output: results/figures/fig3_12.png
  - id: fig3_13
    thesis: "Fig 3.13"
    caption: "The velocity (solid line) is plotted for a cross-section of post-shock material when 2 spheres collide."
    status: reproduced
    output: results/figures/fig3_13.png
  - id: fig3_14
    thesis: "Fig 3.14"
    caption: "The mass-weighted velocity dispersion predicted for the collision of 2 spherical clumps, each of radii 1 and initially travelling at $v_0 = 1$."
    status: reproduced
    output: results/figures/fig3_14.png
  - id: fig3_15
    thesis: "Fig 3.15"
    caption: "The mass-weighted velocity dispersion predicted for the collision of 2 spherical clumps travelling with initial velocity $v_0 = 1$."
    status: reproduced
    output: results/figures/fig3_15.png
  - id: fig3_16
    thesis: "Fig 3.16"
    caption: "The mass-weighted velocity dispersion predicted for the collision of multiple spherical clumps."
    status: reproduced
    output: results/figures/fig3_16.png
  - id: fig4_1
    thesis: "Fig 4.1"
    caption: "The sum of the spiral and disk potentials corresponding to equations 4.10 and 4.12."
    status: reproduced
    output: results/figures/fig4_1.png
  - id: fig4_2
    thesis: "Fig 4.2"
    caption: "The initial positions of particles obtained from the test particle simulation are plotted."
    status: reproduced
    output: results/figures/fig4_2.png
  - id: fig4_3
    thesis: "Fig 4.3"
    caption: "The distribution of mass as a function of gas density at the beginning (diamonds), after 100 Myr (crosses) and at the end (280 Myr) (squares) of the 50 K simulation."
    status: reproduced
    output: results/figures/fig4_3.png
    numbers: results/tables/ch4_thesis_comparison.csv
  - id: fig4_4
    thesis: "Fig 4.4"
    caption: "These figures show the column density after 100 Myr for simulations at different temperatures (in all cases 1 million particles are used)."
    status: reproduced
    output: results/figures/fig4_4.png
    numbers: results/tables/ch4_thesis_comparison.csv
  - id: fig4_5
    thesis: "Fig 4.5"
    caption: "The density is plotted versus azimuth for the 50 K (blue), 1000 K (green) and $10^4$ K (red) simulations after 100 Myr."
    status: reproduced
    output: results/figures/fig4_5.png
    numbers: results/tables/ch4_thesis_comparison.csv
  - id: fig4_6
    thesis: "Fig 4.6"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) showing a 5 kpc by 5 kpc section of the disk (with Cartesian coordinates $-9 \\text{ kpc} < x < -4 \\text{ kpc}$ and $-5 \\text{ kpc} < y < 0 \\text{ kpc}$ )."
    status: reproduced
    output: results/figures/fig4_6.png
  - id: fig4_7
    thesis: "Fig 4.7"
    caption: "Diagram showing the cross section of a spiral potential through a galactic disk."
    status: reproduced
    output: results/figures/fig4_7.png
  - id: fig4_8
    thesis: "Fig 4.8"
    caption: "The density is plotted versus azimuth for 100 K (blue) and $10^4$ K (red) gas for a 2 arm potential."
    status: reproduced
    output: results/figures/fig4_8.png
    numbers: results/tables/ch4_thesis_comparison.csv
  - id: fig4_9
    thesis: "Fig 4.9"
    caption: "These figures show the angular momentum for the particles in a section of the disk, where $\\theta$ is the azimuthal angle measured clockwise round the disk."
    status: reproduced
    output: results/figures/fig4_9.png
  - id: fig4_10
    thesis: "Fig 4.10"
    caption: "The angular momentum ( $z$ -component) with time of 10 selected particles from the test calculation (without hydrodynamics)."
    status: reproduced
    output: results/figures/fig4_10.png
  - id: fig4_11
    thesis: "Fig 4.11"
    caption: "The angular momentum ( $z$ -component) with time of 10 selected particles with $6.8 \\text{ kpc} < r < 7.8 \\text{ kpc}$."
    status: reproduced
    output: results/figures/fig4_11.png
    numbers: results/figures/fig4_11_numbers.csv
  - id: fig4_12
    thesis: "Fig 4.12"
    caption: "Typical passage of particle through spiral arm, in the rest frame of the spiral potential."
    status: reproduced
    output: results/figures/fig4_12.png
  - id: fig4_13
    thesis: "Fig 4.13"
    caption: "The jump in the z-component of angular momentum ( $L_z(2) - L_z(1)$ ) is plotted as a function of post-shock density ( $\\rho(2)$ ) for a number of particles."
    status: reproduced
    output: results/figures/fig4_13.png
  - id: fig4_14
    thesis: "Fig 4.14"
    caption: "The number of particles ( $N(L_z)$ ) which have the value of the $z$ component of the angular momentum $L_z$."
    status: reproduced
    output: results/figures/fig4_14.png
  - id: fig4_15
    thesis: "Fig 4.15"
    caption: "The top figure shows particles in a section of the disk in coordinates $(r, \\theta)$."
    status: reproduced
    output: results/figures/fig4_15.png
  - id: fig4_16
    thesis: "Fig 4.16"
    caption: "The velocity dispersion plotted against azimuth ( $\\theta$ ) for a ring whereby $r=7.5$ kpc and $\\Delta r=200$ pc."
    status: reproduced
    output: results/figures/fig4_16.png
    numbers: results/tables/ch4_thesis_comparison.csv
  - id: fig4_17
    thesis: "Fig 4.17"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) when $T=50$ K after a) 0, b) 60, c) 160 and d) 260 Myr."
    status: reproduced
    output: results/figures/fig4_17.png
  - id: fig4_18
    thesis: "Fig 4.18"
    caption: "Time evolution of feathering and spurs."
    status: reproduced
    output: results/figures/fig4_18.png
    numbers: results/tables/ch4_thesis_comparison.csv
  - id: fig4_19
    thesis: "Fig 4.19"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) when the temperature is a) 100, b) $10^3$ and c) $10^4$ K."
    status: reproduced
    output: results/figures/fig4_19.png
  - id: fig4_20
    thesis: "Fig 4.20"
    caption: "Formation of a spur (right hand plot, after 160 Myr) from a dense clump of gas in the spiral arm (left hand plot, after 100 Myr)."
    status: reproduced
    output: results/figures/fig4_20.png
  - id: fig4_21
    thesis: "Fig 4.21"
    caption: "Formation of a spur (right hand plot, after 220 Myr) from a dense clump of gas in the spiral arm (left hand plot, after 180 Myr)."
    status: reproduced
    output: results/figures/fig4_21.png
  - id: fig4_22
    thesis: "Fig 4.22"
    caption: "The orbits of 5 selected particles are displayed pre- and post-shock (top) where the $xy$ -coordinates correspond to a fixed Cartesian grid centred at the midpoint of the disk."
    status: reproduced
    output: results/figures/fig4_22.png
  - id: fig5_1
    thesis: "Fig 5.1"
    caption: "Plots showing the behaviour of Equation 5.3 for different densities (left) and temperatures (right)."
    status: reproduced
    output: results/figures/fig5_1.png
    numbers: results/figures/fig5_1_numbers.csv
  - id: fig5_2
    thesis: "Fig 5.2"
    caption: "The distribution of the molecular fraction of particles is shown versus their density for the 50 K simulation, after 100 Myr."
    status: reproduced
    output: results/figures/fig5_2.png
    numbers: results/figures/fig5_2_numbers.csv
  - id: fig5_3
    thesis: "Fig 5.3"
    caption: "The molecular fraction is shown with time for 6 particles from the 50 K simulations."
    status: reproduced
    output: results/figures/fig5_3.png
    numbers: results/figures/fig5_3_numbers.csv
  - id: fig5_4
    thesis: "Fig 5.4"
    caption: "The total percentage of $\\text{H}_2$ with time is shown for simulations with gas temperatures of 10, 50, 100 and 1000 K."
    status: reproduced
    output: results/figures/fig5_4.png
    numbers: results/tables/h2_summary.csv
  - id: fig5_5
    thesis: "Fig 5.5"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) showing density of molecular hydrogen (red) against overall density (black and white)."
    status: reproduced
    output: results/figures/fig5_5.png
  - id: fig5_6
    thesis: "Fig 5.6"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) showing density of molecular hydrogen (red) against overall density (black and white)."
    status: reproduced
    output: results/figures/fig5_6.png
  - id: fig5_7
    thesis: "Fig 5.7"
    caption: "Density of molecular gas (solid) and total density (dotted) are plotted against azimuth ( $\\theta$ ), where $\\theta$ is the angle measured in the direction of flow."
    status: reproduced
    output: results/figures/fig5_7.png
    numbers: results/figures/fig5_7_numbers.csv
  - id: fig5_8
    thesis: "Fig 5.8"
    caption: "Formation of H<sub>2</sub> compared to the total mass of the disk, and rate of photodissociation compared with Draine & Bertoldi (1996) ( $\\zeta(0)$ )."
    status: reproduced
    output: results/figures/fig5_8.png
    numbers: results/figures/fig5_8_numbers.csv
  - id: fig5_9
    thesis: "Fig 5.9"
    caption: "Fractional abundance of $\\text{H}_2$ in the arm (solid) and interarm regions (dotted) compared to the total disk mass (left) and photodissociation rate (right)."
    status: reproduced
    output: results/figures/fig5_9.png
    numbers: results/figures/fig5_9_numbers.csv
  - id: fig5_10
    thesis: "Fig 5.10"
    caption: "A 3 kpc by 3 kpc region of the disk showing the transfer of molecular hydrogen between spiral arms."
    status: reproduced
    output: results/figures/fig5_10.png
  - id: fig5_11
    thesis: "Fig 5.11"
    caption: "The position of each local standard of rest (crosses) is compared to the overall distribution of molecular clouds."
    status: reproduced
    output: results/figures/fig5_11.png
    numbers: results/figures/fig5_11_numbers.csv
  - id: fig5_12
    thesis: "Fig 5.12"
    caption: "$V_{lsr}$ plotted against galactic longitude for molecular clouds from these simulations and the FCRAO CO survey."
    status: reproduced
    output: results/figures/fig5_12.png
    numbers: results/figures/fig5_12_numbers.csv
  - id: fig5_13
    thesis: "Fig 5.13"
    caption: "$V_{lsr}$ plotted against galactic longitude for molecular clouds from these simulations and the CO molecular line survey."
    status: reproduced
    output: results/figures/fig5_13.png
    numbers: results/figures/fig5_13_numbers.csv
  - id: fig5_14
    thesis: "Fig 5.14"
    caption: "$V_{rms}$ plotted against galactic longitude from simulated data."
    status: reproduced
    output: results/figures/fig5_14.png
    numbers: results/figures/fig5_14_numbers.csv
  - id: fig6_1
    thesis: "Fig 6.1"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) showing a 5 kpc by 5 kpc section of the disk (with Cartesian coordinates $-9 \\text{ kpc} < x < -4 \\text{ kpc}$ and $-5 \\text{ kpc} < y < 0 \\text{ kpc}$."
    status: reproduced
    output: results/figures/fig6_1.png
    numbers: results/tables/ch6_two_phase.csv
  - id: fig6_2
    thesis: "Fig 6.2"
    caption: "The particle positions are shown for a section of the disk, assuming a Cartesian grid centred on the midpoint of the disk."
    status: reproduced
    output: results/figures/fig6_2.png
    numbers: results/tables/ch6_two_phase.csv
  - id: fig6_3
    thesis: "Fig 6.3"
    caption: "The distribution of mass as a function of gas density is shown after 100 Myr for the single and multi-phase simulations."
    status: reproduced
    output: results/figures/fig6_3.png
    numbers: results/tables/ch6_two_phase.csv
  - id: fig6_4
    thesis: "Fig 6.4"
    caption: "Column density plots ( $\\text{g cm}^{-2}$ ) showing density of molecular hydrogen (red) against overall density (black and white)."
    status: reproduced
    output: results/figures/fig6_4.png
    numbers: results/figures/fig6_4_numbers.csv
  - id: fig6_5
    thesis: "Fig 6.5"
    caption: "The average density is plotted versus azimuth, calculated for a ring centred at 7.5 kpc."
    status: reproduced
    output: results/figures/fig6_5.png
    numbers: results/figures/fig6_5_numbers.csv
  - id: fig6_6
    thesis: "Fig 6.6"
    caption: "The typical time over which gas contains over a certain fraction of H<sub>2</sub> is shown in this figure."
    status: reproduced
    output: results/figures/fig6_6.png
    numbers: results/figures/fig6_6_numbers.csv
  - id: fig6_7
    thesis: "Fig 6.7"
    caption: "The left panel shows the distribution of clumps found using the clump-finding algorithm CF1 for a 1.2 by 1.2 kpc subsection of the disk after 100 Myr."
    status: reproduced
    output: results/figures/fig6_7.png
    numbers: results/figures/fig6_7_numbers.csv
  - id: fig6_8
    thesis: "Fig 6.8"
    caption: "The left panel shows the distribution of clumps found using the clump-finding algorithm CF1 for a 1.2 by 1.2 kpc subsection of the disk after 100 Myr."
    status: reproduced
    output: results/figures/fig6_8.png
    numbers: results/figures/fig6_8_numbers.csv
  - id: fig6_9
    thesis: "Fig 6.9"
    caption: "The mass and radius of the clumps are plotted using CF1 over a quarter of the disk."
    status: reproduced
    output: results/figures/fig6_9.png
    numbers: results/figures/fig6_9_numbers.csv
  - id: fig6_10
    thesis: "Fig 6.10"
    caption: "The clump mass spectrum is shown for all clumps from the multi-phase simulation (solid) and the 50 K simulation (dotted)."
    status: reproduced
    output: results/figures/fig6_10.png
    numbers: results/figures/fig6_10_numbers.csv
  - id: fig6_11
    thesis: "Fig 6.11"
    caption: "The distribution of clumps across the disk is displayed for the multi-phase simulation, using CF1 after 100 Myr."
    status: reproduced
    output: results/figures/fig6_11.png
    numbers: results/figures/fig6_11_numbers.csv
  - id: fig6_12
    thesis: "Fig 6.12"
    caption: "The clump mass spectrum is shown for the clumps from the multi-phase simulation."
    status: reproduced
    output: results/figures/fig6_12.png
    numbers: results/figures/fig6_12_numbers.csv
  - id: fig6_13
    thesis: "Fig 6.13"
    caption: "Figures showing $V_{lsr}$ plotted against galactic longitude for molecular clouds from the multi-phase simulation."
    status: reproduced
    output: results/figures/fig6_13.png
    numbers: results/figures/fig6_13_numbers.csv
  - id: fig7_1
    thesis: "Fig 7.1"
    caption: "The column density plot ( $\\text{g cm}^{-2}$ ) shows a disk of $2 \\times 10^9 M_{\\odot}$ , with gas temperature $10^4 \\text{ K}$ , where self gravity is included."
    status: reproduced
    profile: thesis
    output: results/figures/fig7_1.png
    numbers: results/figures/fig7_1_numbers.csv
  - id: fig7_2
    thesis: "Fig 7.2"
    caption: "The spiral structure is displayed for a disk where a time-dependent spiral potential taken from an N-body calculation has been applied."
    status: reproduced
    profile: thesis
    output: results/figures/fig7_2.png
    numbers: results/figures/fig7_2_numbers.csv
  - id: fig7_3
    thesis: "Fig 7.3"
    caption: "A section of spiral arm ( $300 \\text{ pc} \\times 300 \\text{ pc}$ ) is shown from the $50 \\text{ K}$ simulation, where part of the disk has been re-run with 80 times the resolution of the original calculation."
    status: reproduced
    output: results/figures/fig7_3.png
    numbers: results/figures/fig7_3_numbers.csv

extras:
  - id: fig7_2_modes
    profile: thesis
    output: results/figures/fig7_2_modes.png
    description: "Section 7.2: arm number, pitch angle, amplitude and arm/interarm contrast against time of the live stellar disk, the two-phase gas in it and the gas in the fixed spiral (Fig 7.2)"
  - id: gravity_collapse
    profile: thesis
    output: results/figures/gravity_collapse.png
    description: "Section 7.2: the mass in sink particles against time for 10^4 K disks of 1, 2 and 5e9 Msun with self-gravity, and Toomre's Q(R) of each at the start"
  - id: ch2_speed_accuracy_mach2
    profile: thesis
    output: results/figures/ch2_speed_accuracy_mach2.png
    description: "Chapter 2: accuracy against run time of the four codes, Mach 2 isothermal shock"
  - id: ch2_speed_accuracy_mach20
    profile: thesis
    output: results/figures/ch2_speed_accuracy_mach20.png
    description: "Chapter 2: accuracy against run time of the four codes, Mach 20 isothermal shock"
  - id: ch2_penetration_mach
    output: results/figures/ch2_penetration_mach.png
    description: "Chapter 2: layers of particle penetration against Mach number (Table 2.1 extended to Mach 30, 40)"
  - id: ch2_courant
    profile: thesis
    output: results/figures/ch2_courant.png
    description: "Chapter 2: accuracy and cost against the Courant and force time-step factors"
  - id: ch2_source_term
    output: results/figures/ch2_source_term.png
    description: "Chapter 2: shock density and width against the alpha source-term factor (Table 2.2 runs)"
  - id: ch2_neighbour_floor
    profile: thesis
    output: results/figures/ch2_neighbour_floor.png
    description: "Chapter 2: Fig 2.9 (isothermal Mach 20) with and without a neighbour-number floor on h, the cure of XSPH's column runaway"
  - id: ch2_failure_map
    profile: thesis
    output: results/figures/ch2_failure_map.png
    description: "Chapter 2: where each code fails (guard, shock density, penetration) against Mach number and resolution"
  - id: penetration_calibration
    output: results/tables/penetration_calibration.csv
    description: "Chapter 2: free-streaming layer counts of our penetration measure against the thesis's 9 and 18"
  - id: penetration_calibration_spacing
    output: results/tables/penetration_calibration_spacing.csv
    description: "Chapter 2: the x-layer spacings (layers per unit length, per lattice phase) whose free streaming gives the thesis's 9 and 18 layers"
  - id: ch3_convergence
    output: results/figures/ch3_convergence.png
    description: "Chapter 3: velocity-dispersion slope against particle number and time"
  - id: ch3_cost
    output: results/tables/ch3_cost.csv
    description: "Chapter 3: particles, particle updates and wall time of each scene"
  - id: ch3_fractals
    output: results/tables/ch3_fractals.csv
    description: "Chapter 3: fractal dimensions and filling factors of the fractal initial conditions"
  - id: ch3_mass_loading
    output: results/tables/ch3_mass_loading.csv
    description: "Chapter 3: semi-analytic (mass-loading) slopes of sigma(r) over seeds, beside the thesis's"
  - id: potential
    output: results/tables/potential.csv
    description: "Chapter 4: the numbers Sections 4.3-4.5 quote about the potential (corotation, pattern speed), and ours"
  - id: fig4_20_members
    output: results/figures/fig4_20_members.csv
    description: "Chapter 4: the particles of the clump traced in Fig 4.20"
  - id: fig4_21_members
    output: results/figures/fig4_21_members.csv
    description: "Chapter 4: the particles of the clump traced in Fig 4.21"
  - id: disk_summary
    output: results/tables/disk_summary.csv
    description: "Chapter 4: one row per disk run: contrast, shock offset, densities, dispersion, clump and spur spacing, cost"
  - id: ch4_thesis_comparison
    output: results/tables/ch4_thesis_comparison.csv
    description: "Chapter 4 and Section 6.2: the thesis's findings beside ours"
  - id: ch4_convergence
    output: results/figures/ch4_convergence.png
    description: "Chapter 4: arm contrast and peak density against particle number and CPU time"
  - id: disk_rings
    output: results/figures/disk_rings.png
    description: "Chapters 4-6: rings or arms, the Sigma(R) measures of every disk run against time, beside Phantom's 50 K disks"
  - id: ch6_two_phase
    output: results/tables/ch6_two_phase.csv
    description: "Section 6.2: the two-phase disk's findings beside ours"
  - id: h2_integration
    output: results/figures/h2_integration.png
    description: "Chapters 5-6: H2 fraction against the integration of the H2 rate equation (steps, scheme)"
  - id: h2_variants
    output: results/figures/h2_variants.png
    description: "Chapters 5-6: H2 fraction with one model choice changed (dust, column, smoothing length, substeps)"
  - id: h2_resolution
    output: results/figures/h2_resolution.png
    description: "Chapters 5-6: H2 fraction against the resolution of the disk run"
  - id: h2_summary
    output: results/tables/h2_summary.csv
    description: "Chapters 5-6: the H2 numbers the thesis quotes (Figs 5.1-5.9, 6.4-6.6) beside ours"
  - id: cloud_spectra
    output: results/tables/cloud_spectra.csv
    description: "Sections 5.4 and 6.2: mass-spectrum slopes of every cloud catalogue"
  - id: clumps_summary
    output: results/tables/clumps_summary.csv
    description: "Sections 5.4 and 6.2: the thesis's cloud numbers beside ours"
  - id: zoom_convergence
    output: results/figures/zoom_convergence.png
    description: "Section 6.2: the clouds of one section from zooms at several particle masses (count, largest, H2 in clouds, bound fraction, spectrum slope), each zoom's wall time beside a global run's"
  - id: clumps_resolution
    output: results/tables/clumps_resolution.csv
    description: "Section 6.2: the 50 K catalogues at several particle numbers, against particle mass and the thesis's 30-particle cut"
