"""Writes figures (PNG, SVG, PDF), tables (CSV) and the report as Markdown and self-contained
HTML, in the paper-ready style (`apply_style`)."""

import base64
import html
import math
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)

from swarmforage_analysis.document import Code, Figure, Notice, Table  # noqa: E402
from swarmforage_analysis.errors import ReportError  # noqa: E402

PNG_DPI = 150
# Figures are drawn at the width they are printed at, so the fonts below are their printed
# sizes: the LNCS text width (122 mm, the paper's template), or half of it for a panel of two.
PRINT_WIDTH_IN = 4.8
HALF_WIDTH_IN = 2.4
# The built-in paper style: 8-9 pt text at the printed width, thin lines, light grid.
PAPER_STYLE = {
    "font.family": "sans-serif", "font.size": 8.0, "axes.titlesize": 9.0,
    "axes.labelsize": 8.0, "xtick.labelsize": 7.5, "ytick.labelsize": 7.5,
    "legend.fontsize": 7.5, "legend.title_fontsize": 7.5, "figure.titlesize": 9.5,
    "axes.linewidth": 0.6, "lines.linewidth": 1.2, "lines.markersize": 3.5,
    "xtick.major.width": 0.6, "ytick.major.width": 0.6, "grid.linewidth": 0.4,
    "grid.alpha": 0.5, "axes.grid": True, "axes.axisbelow": True, "legend.frameon": False,
    "axes.spines.top": False, "axes.spines.right": False, "figure.dpi": 100,
    "savefig.pad_inches": 0.03,
}
# Always, whatever the style file says: text stays text in SVG (editable, searchable) and PDF
# (TrueType), and SVG ids are stable, so the same store gives the same files.
FIXED_STYLE = {"svg.fonttype": "none", "pdf.fonttype": 42, "svg.hashsalt": "swarmforage"}
FIGURE_FORMATS = ("png", "svg", "pdf")


def apply_style(style_file=None):
    """Resets matplotlib to its defaults, then the paper style, then `style_file` (a matplotlib
    style file, e.g. fonts or sizes for another template), then FIXED_STYLE. ReportError naming
    the file and line if it cannot be read or has a key or value matplotlib does not accept."""
    matplotlib.rcdefaults()
    matplotlib.rcParams.update(PAPER_STYLE)
    if style_file:
        matplotlib.rcParams.update(read_style(style_file))
    matplotlib.rcParams.update(FIXED_STYLE)


def _strip_comment(line):
    """The line without a '#' comment; a '#' inside quotes (a colour) stays."""
    quoted = False
    for i, char in enumerate(line):
        if char == '"':
            quoted = not quoted
        elif char == "#" and not quoted:
            return line[:i].strip()
    return line.strip()


def read_style(style_file):
    """The validated settings of a matplotlib style file (`key: value` lines, # comments)."""
    try:
        with open(style_file, encoding="utf-8") as handle:
            lines = handle.read().splitlines()
    except FileNotFoundError:
        raise ReportError(f"--style {style_file}: no such style file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ReportError(f"--style {style_file}: cannot read it: {error}") from None
    params = matplotlib.RcParams()
    for number, line in enumerate(lines, start=1):
        line = _strip_comment(line)
        if not line:
            continue
        key, colon, value = (part.strip() for part in line.partition(":"))
        where = f"--style {style_file}, line {number}"
        if not colon:
            raise ReportError(f"{where}: expected 'key: value', got {line!r}")
        if len(value) >= 2 and value[0] == value[-1] == '"':
            value = value[1:-1]
        try:
            params[key] = value
        except KeyError:
            raise ReportError(f"{where}: {key!r} is not a matplotlib setting") from None
        except (ValueError, TypeError) as error:
            raise ReportError(f"{where}: bad value for {key!r}: {error}") from None
    return params


apply_style()


def save_figure(fig, out_dir, stem, tight=True):
    """Saves `fig` as <stem>.png (PNG_DPI), <stem>.svg and <stem>.pdf and closes it. tight:
    crop to the drawn area (costs a second drawing per file; panel grids have fixed margins)."""
    metadata = {"png": None, "svg": {"Date": None}, "pdf": {"CreationDate": None}}
    for extension in FIGURE_FORMATS:
        kwargs = {"dpi": PNG_DPI} if extension == "png" else {"metadata": metadata[extension]}
        fig.savefig(os.path.join(out_dir, f"{stem}.{extension}"),
                    bbox_inches="tight" if tight else None, **kwargs)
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
    for notice in report.notices:
        lines += [f"> **{notice.title}** {notice.text}", ""]
    for section in report.sections:
        lines += [f"{'#' * section.level} {section.title}", ""]
        for block in section.blocks:
            lines += _markdown_block(block) + [""]
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines))


def _markdown_block(block):
    if isinstance(block, Figure):
        return [f"![{block.stem}]({block.stem}.png)", "",
                f"*{block.caption}* ([SVG]({block.stem}.svg), [PDF]({block.stem}.pdf))"]
    if isinstance(block, Table):
        shown, note = block.shown()
        lines = [f"**{block.caption}** ([{block.stem}.csv]({block.stem}.csv))", ""]
        if len(shown):
            lines.append(markdown_table(shown))
        return lines + (["", f"*{note}*"] if note else [])
    if isinstance(block, Code):
        return [f"**{block.title}**", "", "```", block.text.rstrip("\n"), "```"]
    if isinstance(block, Notice):
        return [f"> **{block.title}** {block.text}"]
    return [str(block)]


# Fits a 1400 px window: the page is at most 1360 px wide, figures scale down, wide tables
# and code scroll inside their own box, long words break.
HTML_STYLE = """*{box-sizing:border-box}
body{font-family:sans-serif;max-width:1360px;margin:1.5em auto;padding:0 1em;color:#222;
line-height:1.4;overflow-wrap:anywhere}
h1{font-size:1.6em}h2{font-size:1.3em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
h3{font-size:1.1em;margin-top:1.6em}
.scroll{max-width:100%;overflow-x:auto;margin:.5em 0 1.5em}
table{border-collapse:collapse;font-size:12px}
td,th{border:1px solid #bbb;padding:2px 6px;text-align:right;overflow-wrap:normal}
th{background:#eee}td.text{text-align:left}
table.claims th,table.claims td{text-align:left}table.claims td{overflow-wrap:anywhere;max-width:28em}
tr.no td{background:#fde8e8}tr.yes td{background:#e8f5e9}tr.partly td{background:#fff6db}
figure{margin:1em 0 2em;max-width:100%}img{max-width:100%;height:auto}
figcaption{font-size:13px;color:#444;max-width:100em}
.notice{border:2px solid #d08700;background:#fff6db;padding:.6em 1em;margin:1em 0}
nav{font-size:13px;margin:1em 0}nav a{margin-right:1em}
pre{background:#f6f6f6;padding:.5em;font-size:12px;overflow-x:auto;max-width:100%}"""


def _anchor(title):
    return "s-" + "".join(c if c.isalnum() else "-" for c in title.lower()).strip("-")


def write_html(report, out_dir, path):
    """One HTML file with every figure embedded as a base64 PNG (no external files)."""
    parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
             "<meta name='viewport' content='width=device-width, initial-scale=1'>",
             f"<title>{html.escape(report.title)}</title><style>{HTML_STYLE}</style></head><body>",
             f"<h1>{html.escape(report.title)}</h1>"]
    parts += [_html_block(notice, out_dir) for notice in report.notices]
    top = [s for s in report.sections if s.level == 2]
    if len(top) > 2:
        links = "".join(f"<a href='#{_anchor(s.title)}'>{html.escape(s.title)}</a>" for s in top)
        parts.append(f"<nav>{links}</nav>")
    for section in report.sections:
        tag = f"h{section.level}"
        parts.append(f"<{tag} id='{_anchor(section.title)}'>{html.escape(section.title)}</{tag}>")
        parts += [_html_block(block, out_dir) for block in section.blocks]
    parts.append("</body></html>")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(parts))


def _html_block(block, out_dir):
    if isinstance(block, Figure):
        with open(os.path.join(out_dir, block.stem + ".png"), "rb") as handle:
            data = base64.b64encode(handle.read()).decode("ascii")
        return (f"<figure><img alt='{html.escape(block.stem)}' "
                f"src='data:image/png;base64,{data}'>"
                f"<figcaption>{html.escape(block.caption)}</figcaption></figure>")
    if isinstance(block, Table):
        shown, note = block.shown()
        table = (f"<div class='scroll'>{_html_table(shown, block.css_class, block.row_classes)}"
                 "</div>" if len(shown) else "")
        note = f"<p class='note'>{html.escape(note)}</p>" if note else ""
        return f"<p><b>{html.escape(block.caption)}</b></p>" + table + note
    if isinstance(block, Code):
        return (f"<details><summary>{html.escape(block.title)}</summary>"
                f"<pre>{html.escape(block.text)}</pre></details>")
    if isinstance(block, Notice):
        return (f"<div class='notice'><b>{html.escape(block.title)}</b> "
                f"{html.escape(block.text)}</div>")
    return f"<p>{html.escape(str(block))}</p>"


def _html_table(frame, css_class="", row_classes=None):
    columns, rows = _rows(frame)
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    text_columns = {i for i, c in enumerate(frame.columns) if frame[c].dtype == object}
    body = []
    for r, row in enumerate(rows):
        css = f" class='{row_classes[r]}'" if row_classes and row_classes[r] else ""
        cells = "".join(f"<td class='text'>{html.escape(x)}</td>" if i in text_columns
                        else f"<td>{html.escape(x)}</td>" for i, x in enumerate(row))
        body.append(f"<tr{css}>{cells}</tr>")
    table_class = f" class='{css_class}'" if css_class else ""
    return f"<table{table_class}><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"
