"""Builds the whole report for one sweep: chooses the sections from the axes the sweep varies."""

import os

from swarmforage_analysis import output_dir, render
from swarmforage_analysis.comparisons import comparisons_caption, pairwise_table
from swarmforage_analysis.document import Report, Section, Table
from swarmforage_analysis.errors import ReportError
from swarmforage_analysis.exp1 import exp1_section
from swarmforage_analysis.exp2 import exp2_section
from swarmforage_analysis.exp3 import exp3_section
from swarmforage_analysis.model import ARENA, COUNT, prepare
from swarmforage_analysis.store import list_sweeps, load_sweep, open_store, quote, select_sweep
from swarmforage_analysis.summary import metadata_section, summary_section


def load(store_path, selector):
    """Opens the store and loads the selected sweep (ReportError on any bad input, its message
    starting with the store's name)."""
    connection = open_store(store_path)
    try:
        return load_sweep(connection, select_sweep(list_sweeps(connection), selector))
    except ReportError as error:
        raise ReportError(f"{quote(store_path)}: {error}") from None
    finally:
        connection.close()


def _comparison_section(comparisons, design, welch):
    section = Section("Pairwise tests")
    if comparisons.empty:
        section.text("Fewer than two algorithms in every cell: no pairwise tests.")
    else:
        section.add(Table("comparisons", comparisons_caption(welch, design.measure), comparisons))
    return section


def experiment_sections(data, done, design, out_dir, welch):
    """The experiment-style sections this sweep's axes call for, then the pairwise tests."""
    if done.empty:
        section = Section("Results")
        section.text("The sweep has no finished runs: nothing to plot.")
        return [section]
    comparisons = pairwise_table(done, design, welch)
    sections = []
    if design.varies(COUNT):
        sections.append(exp1_section(done, design, comparisons, out_dir, welch))
    if design.varies(ARENA):
        sections.append(exp3_section(done, design, comparisons, out_dir, welch))
    if not design.varies(COUNT) and not design.varies(ARENA):
        sections.append(exp2_section(data, done, design, out_dir))
    sections.append(_comparison_section(comparisons, design, welch))
    return sections


def build_report(store_path, out_dir, selector=None, welch=True):
    """Writes report.html, report.md, every figure (PNG + SVG) and table (CSV) into out_dir.

    The report is written into a temporary folder beside out_dir and renamed into place when
    it is complete (output_dir.py), so out_dir always holds one whole report: the previous one
    until the new one is done. Everything is checked before anything is written."""
    target = output_dir.check(out_dir, store_path)  # before reading the store
    data = load(store_path, selector)
    done, design = prepare(data)
    with output_dir.Staging(target) as staging:
        report = _write(data, done, design, staging.path, welch)
        staging.commit()
    return report


def _write(data, done, design, out_dir, welch):
    report = Report(f"swarmforage report: sweep {data.info.name} (id {data.info.sweep_id})")
    report.sections.append(metadata_section(data, design, welch))
    report.sections.append(summary_section(data, done, design))
    report.sections += experiment_sections(data, done, design, out_dir, welch)
    render.write_tables(report, out_dir)
    render.write_markdown(report, os.path.join(out_dir, "report.md"))
    render.write_html(report, out_dir, os.path.join(out_dir, "report.html"))
    return report
