"""The report as a list of sections; each section is a list of blocks (text, figure, table)."""

from dataclasses import dataclass, field


@dataclass
class Figure:
    """A figure saved as <stem>.png and <stem>.svg in the output directory."""

    stem: str
    caption: str


@dataclass
class Table:
    """A table saved as <stem>.csv (full precision) and shown rounded in the report."""

    stem: str
    caption: str
    frame: object  # pandas.DataFrame


@dataclass
class Code:
    """Preformatted text (e.g. the resolved base configuration)."""

    title: str
    text: str


@dataclass
class Section:
    title: str
    blocks: list = field(default_factory=list)

    def text(self, paragraph):
        self.blocks.append(paragraph)

    def add(self, block):
        self.blocks.append(block)


@dataclass
class Report:
    title: str
    sections: list = field(default_factory=list)

    def figures(self):
        return [b for s in self.sections for b in s.blocks if isinstance(b, Figure)]

    def tables(self):
        return [b for s in self.sections for b in s.blocks if isinstance(b, Table)]
