"""Experiment I style: time to 100 % per number of resources, notched boxes with t-test stars."""

from swarmforage_analysis.comparisons import t_test_name
from swarmforage_analysis.document import Figure, Section
from swarmforage_analysis.model import (COUNT, MEASURE_PICKUP, cap_facets, facet_slug,
                                        facet_title, facets)
from swarmforage_analysis.plots import grouped_boxplot, new_figure
from swarmforage_analysis.render import save_figure

STAR_KEY = "(*** p<0.001, ** p<0.01, * p<0.05, - n.s.)"
BOX_NOTE = ("notch = median ± 1.57·IQR/√n, the 95 % CI of the median (matplotlib, bootstrap "
            "off); box = quartiles, whiskers = 1.5·IQR, circles = outliers")


def measure_label(design):
    if design.measure == MEASURE_PICKUP:
        return "time to pick up 100 % of resources (s)"
    return "completion time, last delivery (s)"


def stars_lookup(comparisons, facet, x_column):
    """{(x value, algorithm a, algorithm b): stars} for the comparison rows of one facet."""
    if comparisons.empty:
        return {}
    rows = comparisons
    for column, value in facet.items():
        rows = rows[rows[column] == value]
    return {(r[x_column], r["algorithm_a"], r["algorithm_b"]): r["stars"]
            for _, r in rows.iterrows()}


def boxplot_figure(group, facet, design, comparisons, x_column, x_label, out_dir, stem):
    """Saves the grouped notched box plot of one facet as <stem>.png/.svg."""
    fig, ax = new_figure()
    grouped_boxplot(ax, group, x_column, design.algorithms,
                    stars_lookup(comparisons, facet, x_column))
    ax.set_xlabel(x_label)
    ax.set_ylabel(measure_label(design))
    ax.set_title(f"{facet_title(facet)} (n = {len(group)} runs)", fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    save_figure(fig, out_dir, stem)


def boxplot_caption(what, group, design, welch, x_name):
    n_censored = int(group["censored"].sum())
    stars = (f" Brackets: {t_test_name(welch)} between each pair of algorithms at each "
             f"{x_name} {STAR_KEY}; all p-values in comparisons.csv."
             if len(design.algorithms) > 1 else " One algorithm only: no significance tests.")
    censored = (f" {n_censored} run(s) did not reach 100 % and are drawn at their sim_time_s "
                "(black ×), i.e. censored." if n_censored else " Every run reached 100 %.")
    return (f"{what}: notched box plots of the {design.measure} per {x_name}, algorithms side "
            f"by side ({', '.join(design.algorithms)}; n = {len(group)} runs); {BOX_NOTE}."
            + stars + censored)


def exp1_section(done, design, comparisons, out_dir, welch):
    section = Section("Experiment I: time to 100 % vs number of resources")
    notes = []
    groups = cap_facets(facets(done, [c for c in design.cell_columns if c != COUNT]), notes,
                        "Experiment I")
    if len(design.algorithms) < 2:
        section.text(f"The sweep runs one algorithm ({design.algorithms[0]}): the boxes are "
                     "shown without significance stars.")
    for facet, group in groups:
        stem = f"exp1_boxplot_{facet_slug(facet)}"
        boxplot_figure(group, facet, design, comparisons, COUNT, "number of resources", out_dir,
                       stem)
        section.add(Figure(stem, boxplot_caption(f"Experiment I, {facet_title(facet)}", group,
                                                 design, welch, "number of resources")))
    for note in notes:
        section.text(note)
    section.text("The paper prints no numbers for Experiment I (its Figure 3 is box plots "
                 "only), so there is no published column to compare with here.")
    return section
