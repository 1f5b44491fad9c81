"""Writes figures (PNG + SVG), tables (CSV) and the report as Markdown and self-contained HTML."""

import base64
import html
import math
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)

from swarmforage_analysis.document import Code, Figure, Table  # noqa: E402

PNG_DPI = 150
matplotlib.rcParams["svg.hashsalt"] = "swarmforage"  # stable SVG ids: same store, same files


def save_figure(fig, out_dir, stem):
    """Saves `fig` as <stem>.png and <stem>.svg and closes it."""
    fig.savefig(os.path.join(out_dir, stem + ".png"), dpi=PNG_DPI, bbox_inches="tight")
    fig.savefig(os.path.join(out_dir, stem + ".svg"), bbox_inches="tight",
                metadata={"Date": None})
    plt.close(fig)


def write_tables(report, out_dir):
    for table in report.tables():
        table.frame.to_csv(os.path.join(out_dir, table.stem + ".csv"), index=False)


def format_cell(column, value):
    """Display text: p-values 3 significant digits, percentages 2 decimals, times 1 decimal."""
    if value is None:
        return "–"
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if not isinstance(value, (float, np.floating)):
        return str(value)
    value = float(value)
    if math.isnan(value):
        return "–"
    if column.endswith("_p"):
        return f"{value:.3g}"
    if column.endswith("_pct"):
        return f"{value:+.2f}"
    return f"{value:.1f}" if abs(value) >= 10 else f"{value:.3g}"


def _rows(frame):
    columns = [str(c) for c in frame.columns]
    return columns, [[format_cell(c, v) for c, v in zip(columns, row)]
                     for row in frame.itertuples(index=False, name=None)]


def markdown_table(frame):
    columns, rows = _rows(frame)
    escape = lambda text: text.replace("|", "\\|")  # noqa: E731
    lines = ["| " + " | ".join(escape(c) for c in columns) + " |",
             "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(escape(x) for x in row) + " |" for row in rows]
    return "\n".join(lines)


def write_markdown(report, path):
    lines = [f"# {report.title}", ""]
    for section in report.sections:
        lines += [f"## {section.title}", ""]
        for block in section.blocks:
            lines += _markdown_block(block) + [""]
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines))


def _markdown_block(block):
    if isinstance(block, Figure):
        return [f"![{block.stem}]({block.stem}.png)", "",
                f"*{block.caption}* ([SVG]({block.stem}.svg))"]
    if isinstance(block, Table):
        return [f"**{block.caption}** ([{block.stem}.csv]({block.stem}.csv))", "",
                markdown_table(block.frame)]
    if isinstance(block, Code):
        return [f"**{block.title}**", "", "```", block.text.rstrip("\n"), "```"]
    return [str(block)]


HTML_STYLE = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;font-size:12px;margin:.5em 0 1.5em}
td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}
figure{margin:1em 0 2em}img{max-width:100%}figcaption{font-size:13px;color:#444}
pre{background:#f6f6f6;padding:.5em;font-size:12px;overflow-x:auto}"""


def write_html(report, out_dir, path):
    """One HTML file with every figure embedded as a base64 PNG (no external files)."""
    parts = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
             f"<title>{html.escape(report.title)}</title><style>{HTML_STYLE}</style></head><body>",
             f"<h1>{html.escape(report.title)}</h1>"]
    for section in report.sections:
        parts.append(f"<h2>{html.escape(section.title)}</h2>")
        parts += [_html_block(block, out_dir) for block in section.blocks]
    parts.append("</body></html>")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(parts))


def _html_block(block, out_dir):
    if isinstance(block, Figure):
        with open(os.path.join(out_dir, block.stem + ".png"), "rb") as handle:
            data = base64.b64encode(handle.read()).decode("ascii")
        return (f"<figure><img alt='{block.stem}' src='data:image/png;base64,{data}'>"
                f"<figcaption>{html.escape(block.caption)}</figcaption></figure>")
    if isinstance(block, Table):
        return f"<p><b>{html.escape(block.caption)}</b></p>" + _html_table(block.frame)
    if isinstance(block, Code):
        return (f"<details><summary>{html.escape(block.title)}</summary>"
                f"<pre>{html.escape(block.text)}</pre></details>")
    return f"<p>{html.escape(str(block))}</p>"


def _html_table(frame):
    columns, rows = _rows(frame)
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(x)}</td>" for x in row) + "</tr>"
                   for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
