"""Experiment I preset (the paper's Fig. 3): time to collect 100 % per number of resources, one
panel per distribution, notched boxes with t-test stars."""

from swarmforage_analysis.comparisons import t_test_name
from swarmforage_analysis.document import Figure, Section
from swarmforage_analysis.labels import algorithm_name
from swarmforage_analysis.model import (COUNT, MEASURE_PICKUP, cap_facets, facet_slug,
                                        facet_title, facets, title_of)
from swarmforage_analysis.plots import grouped_boxplot, new_figure
from swarmforage_analysis.render import save_figure

STAR_KEY = "(*** p<0.001, ** p<0.01, * p<0.05, - n.s.)"
BOX_NOTE = ("notch = median ± 1.57·IQR/√n, the 95 % CI of the median (matplotlib, bootstrap "
            "off); box = quartiles, whiskers = 1.5·IQR, circles = outliers")


def measure_label(design):
    if design.measure == MEASURE_PICKUP:
        return "Time to collect 100 % (s)"
    return "Completion time, last delivery (s)"


def stars_lookup(comparisons, facet, x_column):
    """{(x value, algorithm a, algorithm b): stars} for the comparison rows of one facet."""
    if comparisons.empty:
        return {}
    rows = comparisons
    for column, value in facet.items():
        rows = rows[rows[column] == value]
    return {(r[x_column], r["algorithm_a"], r["algorithm_b"]): r["stars"]
            for _, r in rows.iterrows()}


def boxplot_figure(group, facet, design, comparisons, x_column, x_label, out_dir, stem,
                   x_labels=None):
    """Saves the grouped notched box plot of one facet as <stem>.png/.svg/.pdf."""
    fig, ax = new_figure()
    grouped_boxplot(ax, group, x_column, design.algorithms,
                    stars_lookup(comparisons, facet, x_column), x_labels=x_labels)
    ax.set_xlabel(x_label)
    ax.set_ylabel(measure_label(design))
    ax.set_title(title_of(facet, group))
    save_figure(fig, out_dir, stem)


def algorithm_list(design):
    return ", ".join(algorithm_name(a) for a in design.algorithms)


def boxplot_caption(what, group, design, welch, x_name):
    n_censored = int(group["censored"].sum())
    stars = (f" Brackets: {t_test_name(welch)} between each pair of algorithms at each "
             f"{x_name} {STAR_KEY}; all p-values in comparisons.csv."
             if len(design.algorithms) > 1 else " One algorithm only: no significance tests.")
    censored = (f" {n_censored} run(s) did not reach 100 % and are drawn at their sim_time_s "
                "(black ×), i.e. censored." if n_censored else " Every run reached 100 %.")
    return (f"{what}: notched box plots of the {design.measure} per {x_name}, algorithms side "
            f"by side ({algorithm_list(design)}; n = {len(group)} runs); {BOX_NOTE}."
            + stars + censored)


def exp1_section(done, design, comparisons, out_dir, welch):
    section = Section("Experiment I: time to collect 100 % vs number of resources")
    notes = []
    groups = cap_facets(facets(done, [c for c in design.cell_columns if c != COUNT]), notes,
                        "Experiment I")
    if len(design.algorithms) < 2:
        section.text(f"The sweep runs one algorithm ({algorithm_list(design)}): the boxes are "
                     "shown without significance stars.")
    for facet, group in groups:
        stem = f"exp1_boxplot_{facet_slug(facet)}"
        boxplot_figure(group, facet, design, comparisons, COUNT, "Number of resources", out_dir,
                       stem)
        section.add(Figure(stem, boxplot_caption(f"Experiment I (the paper's Fig. 3), "
                                                 f"{facet_title(facet)}", group, design, welch,
                                                 "number of resources")))
    for note in notes:
        section.text(note)
    section.text("The paper prints no numbers for Experiment I (its Figure 3 is box plots "
                 "only); its claims about it are checked in the paper-claims table.")
    return section
