"""Helpers of workflow/rules/chapter3.smk: the runs, inputs and targets of thesis Chapter 3."""
CH3 = config["chapter3"]
CH3_RANDOM = ("clumps", "nested", "fractal")  # scenes whose distribution depends on the seed


def ch3_n(scene):
    """Particles of a scene's runs in the config."""
    if "fractal" in scene and CH3["n_fractal"] is not None:
        return CH3["n_fractal"]
    return CH3["n"]


def ch3_seeds(scene):
    """Seeds a scene runs with: all for random Table 3.1 distributions, else the first."""
    random = any(k in scene for k in CH3_RANDOM) and "oblique" not in scene
    return CH3["seeds"] if random else CH3["seeds"][:1]


def ch3_runs(scenes=None):
    """Run names <scene>_n<N>_s<seed> of the configured scenes (and the convergence runs)."""
    names = [f"{s}_n{ch3_n(s)}_s{seed}" for s in (scenes or CH3["scenes"]) for seed in ch3_seeds(s)]
    if scenes is None:
        conv = CH3["convergence"]
        names += [f"{s}_n{n}_s{CH3['seeds'][0]}" for s in conv["scenes"] for n in conv["n"]]
    return list(dict.fromkeys(names))


def ch3_first(scene):
    """The run of a scene at the configured N and first seed (what the pictures show)."""
    return f"results/ch3/runs/{scene}_n{ch3_n(scene)}_s{CH3['seeds'][0]}"


def ch3_disp(scenes):
    return [f"results/ch3/dispersion/{r}.csv" for r in ch3_runs(scenes)
            if r.rsplit("_n", 1)[0] in CH3["scenes"]]


CH3_TABLE_SCENES = [s for s in CH3["scenes"] if "oblique" not in s]
CH3_ML = ["clumps0.1", "fractal2.2", "fractal2.7"]
CH3_OBLIQUE = ["sp-oblique45-clumps0.1", "sp-oblique30-clumps0.1"]
# product -> (scenes whose first run it draws, scenes whose dispersion tables it reads,
# whether it reads the mass-loading tables)
CH3_PRODUCTS = {
    "fig3_1": (["sp-uniform", "sp-clumps0.1"], [], False),
    "fig3_2": (["sp-nested"], [], False),
    "fig3_3": (["sp-fractal2.2"], [], False),
    "fig3_4": ([], [f"st-m{m}-{d}" for m in (10, 20) for d in ("uniform", "clumps0.1",
                                                                "clumps0.2")], False),
    "fig3_5": ([], ["sp-uniform", "sp-clumps0.1", "sp-clumps0.2"], False),
    "fig3_6": ([], ["sp-nested"], False),
    "fig3_7": ([], ["sp-fractal2.2", "sp-fractal2.7"], False),
    "fig3_8": (["sp-oblique45-clumps0.1"], [], False),
    "fig3_9": ([], CH3_OBLIQUE, False),
    "fig3_10": ([], CH3_OBLIQUE, False),
    "fig3_11": ([], ["sp-clumps0.1", "sp-fractal2.2", "sp-fractal2.7"], True),
    **{f"fig3_{k}": ([], [], False) for k in range(12, 17)},
    "ch3_convergence": ([], [], False),
}


def ch3_product_inputs(wildcards):
    runs, disp, ml = CH3_PRODUCTS[wildcards.product]
    if wildcards.product == "ch3_convergence":
        tables = [f"results/ch3/dispersion/{r}.csv" for r in ch3_runs()]
    else:
        tables = ch3_disp(disp)
    return {"runs": [ch3_first(s) for s in runs], "disp": tables,
            "ml": [f"results/ch3/mass_loading/{d}.csv" for d in CH3_ML] if ml else []}


def ch3_targets():
    """Every Chapter 3 figure and table whose scenes the config runs."""
    configured = set(CH3["scenes"])
    figures = [p for p, (runs, disp, ml) in CH3_PRODUCTS.items()
               if set(runs + disp) <= configured
               and (not ml or {"sp-clumps0.1", "sp-fractal2.2", "sp-fractal2.7"} <= configured)]
    tables = ["results/tables/table3_1.csv", "results/tables/ch3_cost.csv",
              "results/tables/ch3_fractals.csv"]
    if {"sp-clumps0.1", "sp-fractal2.2", "sp-fractal2.7"} <= configured:
        tables.append("results/tables/ch3_mass_loading.csv")
    return [*(f"results/figures/{p}.png" for p in figures), *tables]
