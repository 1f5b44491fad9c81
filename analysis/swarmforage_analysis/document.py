"""The report as a list of sections; each section is a list of blocks (text, figure, table)."""

from dataclasses import dataclass, field


@dataclass
class Figure:
    """A figure saved as <stem>.png, <stem>.svg and <stem>.pdf in the output directory."""

    stem: str
    caption: str


@dataclass
class Table:
    """A table saved as <stem>.csv (full precision) and shown rounded in the report."""

    stem: str
    caption: str
    frame: object  # pandas.DataFrame
    display: object = None  # what the report shows instead (e.g. human column names), or None
    css_class: str = ""
    row_classes: list = None  # one HTML class per displayed row (e.g. a claim's verdict)
    max_rows: int = 80  # rows the report shows (the CSV has all); 0: only the link

    def shown(self):
        """(frame the report shows, note or None when rows are left out)."""
        frame = self.frame if self.display is None else self.display
        if self.max_rows is None or len(frame) <= self.max_rows:
            return frame, None
        note = (f"{len(frame)} rows: see {self.stem}.csv." if self.max_rows == 0 else
                f"The first {self.max_rows} of {len(frame)} rows; all in {self.stem}.csv.")
        return frame.head(self.max_rows), note


@dataclass
class Code:
    """Preformatted text (e.g. the resolved base configuration)."""

    title: str
    text: str


@dataclass
class Notice:
    """A highlighted note at the top of the report (e.g. fewer replicates than the paper)."""

    title: str
    text: str


@dataclass
class Section:
    title: str
    blocks: list = field(default_factory=list)
    level: int = 2  # heading level: 2 for a section, 3 inside a part of a several-sweep report

    def text(self, paragraph):
        self.blocks.append(paragraph)

    def add(self, block):
        self.blocks.append(block)


@dataclass
class Report:
    title: str
    sections: list = field(default_factory=list)
    notices: list = field(default_factory=list)

    def figures(self):
        return [b for s in self.sections for b in s.blocks if isinstance(b, Figure)]

    def tables(self):
        return [b for s in self.sections for b in s.blocks if isinstance(b, Table)]
