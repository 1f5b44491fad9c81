"""Builds the whole report for one or several sweeps of a store: the paper's claims checked
(paper sweeps), the paper's figure layouts (Exp I, II, III presets), every measure against every
axis, collected over time, the pairwise tests, and last the summary and the sweep metadata."""

import os
import re

from swarmforage_analysis import output_dir, paper_values, render
from swarmforage_analysis.anyaxis import any_axis_sections
from swarmforage_analysis.claims import claims_section, sweep_claims
from swarmforage_analysis.comparisons import comparisons_caption, pairwise_table
from swarmforage_analysis.document import Notice, Report, Section, Table
from swarmforage_analysis.errors import ReportError
from swarmforage_analysis.exp1 import exp1_section
from swarmforage_analysis.exp2 import exp2_section
from swarmforage_analysis.exp3 import exp3_section
from swarmforage_analysis.model import ARENA, COUNT, prepare
from swarmforage_analysis.store import list_sweeps, load_sweep, open_store, quote, select_sweep
from swarmforage_analysis.summary import metadata_section, summary_section
from swarmforage_analysis.timeseries import timeseries_section


def load(store_path, selectors):
    """Opens the store and loads the selected sweeps (one read transaction; ReportError on any
    bad input, its message starting with the store's name). selectors: None or [] = the only
    sweep; otherwise names or ids, each once."""
    connection = open_store(store_path)
    try:
        sweeps = list_sweeps(connection)
        chosen = [select_sweep(sweeps, None)] if not selectors else [
            select_sweep(sweeps, s) for s in selectors]
        ids = [info.sweep_id for info in chosen]
        if len(set(ids)) != len(ids):
            raise ReportError("--sweep names the same sweep twice")
        return [load_sweep(connection, info) for info in chosen]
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


def experiment_sections(data, done, design, out_dir, welch, center="mean"):
    """The paper presets this sweep's axes call for, every measure against every axis,
    collected over time, then the pairwise tests."""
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
        sections.append(exp2_section(data, done, design, out_dir, welch))
    sections += any_axis_sections(data, done, design, out_dir, welch, center)
    sections.append(timeseries_section(data, done, design, out_dir))
    sections.append(_comparison_section(comparisons, design, welch))
    return sections


def build_report(store_path, out_dir, selectors=None, welch=True, style=None, center="mean"):
    """Writes report.html, report.md, every figure (PNG + SVG + PDF) and table (CSV) into
    out_dir. selectors: sweep names or ids (None: the only sweep); several give one report
    with a part per sweep, each in its own subfolder.

    The report is written into a temporary folder beside out_dir and renamed into place when
    it is complete (output_dir.py), so out_dir always holds one whole report: the previous one
    until the new one is done. Everything is checked before anything is written."""
    if isinstance(selectors, str):
        selectors = [selectors]
    target = output_dir.check(out_dir, store_path)  # before reading the store
    render.apply_style(style)
    parts = load(store_path, selectors)
    prepared = [(data,) + prepare(data) for data in parts]
    with output_dir.Staging(target) as staging:
        report = _write(prepared, staging.path, welch, center)
        staging.commit()
    return report


def part_folder(data, used):
    """A file-name-safe, unique folder name for one sweep of a several-sweep report."""
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", data.info.name).strip("._") or "sweep"
    if name in used:
        name = f"{name}-{data.info.sweep_id}"
    used.add(name)
    return name


def _replicate_notice(prepared):
    fewer = [(data.info.name, data.info.replicates) for data, _, _ in prepared
             if data.info.replicates < paper_values.PAPER_RUNS_PER_SETUP]
    if not fewer:
        return None
    what = ", ".join(f"{name}: {n}" for name, n in fewer)
    return Notice(f"Fewer than {paper_values.PAPER_RUNS_PER_SETUP} replicates.",
                  f"This report has fewer runs per cell than the paper's "
                  f"{paper_values.PAPER_RUNS_PER_SETUP} ({what}): its intervals are wider and its "
                  "tests weaker than the paper's, and a claim may fail to reproduce for want of "
                  "runs alone.")


def _write(prepared, out_dir, welch, center):
    several = len(prepared) > 1
    names = [data.info.name for data, _, _ in prepared]
    title = (f"swarmforage report: sweeps {', '.join(names)}" if several else
             f"swarmforage report: sweep {names[0]} (id {prepared[0][0].info.sweep_id})")
    report = Report(title)
    notice = _replicate_notice(prepared)
    if notice:
        report.notices.append(notice)
    for data, done, design in prepared:
        if data.n_stored_runs < data.info.total_runs:
            report.notices.append(Notice(
                f"Sweep {data.info.name} is incomplete.",
                f"The store holds {data.n_stored_runs} of its {data.info.total_runs} planned "
                "runs: every number uses the runs present."))
    claims = []
    for data, done, design in prepared:
        claims += sweep_claims(data, done, design)
    if claims:
        report.sections.append(claims_section(claims, [d.info.name for d, _, _ in prepared]))
    used = set()
    trailing = []
    for data, done, design in prepared:
        folder = part_folder(data, used) if several else ""
        part_dir = os.path.join(out_dir, folder) if folder else out_dir
        if folder:
            os.mkdir(part_dir)
        sections = experiment_sections(data, done, design, part_dir, welch, center)
        sections.append(summary_section(data, done, design))
        meta = metadata_section(data, design, welch)
        if several:
            report.sections.append(Section(f"Sweep {data.info.name}"))
            for section in sections + [meta]:
                section.level = 3
                section.title = f"{data.info.name}: {section.title}"
                _prefix_stems(section, folder)
        report.sections += sections
        trailing.append(meta)
    if several:
        report.sections.append(Section("Sweep metadata"))
    report.sections += trailing
    render.write_tables(report, out_dir)
    render.write_markdown(report, os.path.join(out_dir, "report.md"))
    render.write_html(report, out_dir, os.path.join(out_dir, "report.html"))
    return report


def _prefix_stems(section, folder):
    for block in section.blocks:
        if hasattr(block, "stem"):
            block.stem = f"{folder}/{block.stem}"
