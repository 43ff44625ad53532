"""A4 pages that fill from the top: headings, paragraphs, tables, figures, captions.

:class:`Document` is a small flow layout on matplotlib figures (one figure a
page). Content is placed top to bottom; whatever does not fit on the current
page starts the next one, and a table that runs over repeats its header.
:meth:`Document.finish` stamps every page with the running header and
"page i of n" and returns the figures; writing them to a PDF is the adapter's
job (pipeline.adapters.files.write_pdf).

Everything is positioned in inches from the page's top-left corner and
converted to figure fractions here, so nothing depends on a renderer: the same
data always gives the same pages.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import matplotlib
from matplotlib import font_manager, ft2font
from matplotlib.figure import Figure

PAGE_IN = (8.27, 11.69)                  # A4 portrait
MARGIN_IN = {"left": 0.75, "right": 0.75, "top": 0.75, "bottom": 0.7}
TEXT_WIDTH_IN = PAGE_IN[0] - MARGIN_IN["left"] - MARGIN_IN["right"]
INK = "0.1"
MUTED = "0.35"
RULE = "0.55"
NOTICE_BG = "#fbefd5"
NOTICE_EDGE = "#c8963e"

# the one style of every page and figure (the PDF backend reads pdf.fonttype at save time)
STYLE = {
    "font.family": "DejaVu Sans", "font.size": 8.0, "axes.titlesize": 8.5, "axes.labelsize": 8.0,
    "xtick.labelsize": 7.0, "ytick.labelsize": 7.0, "legend.fontsize": 7.0, "legend.frameon": False,
    "axes.grid": True, "grid.alpha": 0.3, "grid.linewidth": 0.5, "lines.linewidth": 1.1,
    "axes.spines.top": False, "axes.spines.right": False, "axes.prop_cycle": matplotlib.cycler(
        color=["#1f4e79", "#c0504d", "#4f8a3c", "#8064a2", "#d08b2c", "#2c9fb0", "#7f7f7f", "#b5527f"]),
    "pdf.fonttype": 42, "image.interpolation": "nearest",
}


_NO_HINTING = ft2font.LoadFlags.NO_HINTING if hasattr(ft2font, "LoadFlags") else ft2font.LOAD_NO_HINTING


@functools.lru_cache(maxsize=4)
def _font(bold: bool):
    """FreeType face of the report's font (DejaVu Sans ships with matplotlib)."""
    properties = font_manager.FontProperties(family=STYLE["font.family"], weight="bold" if bold else "normal")
    return ft2font.FT2Font(font_manager.findfont(properties, fallback_to_default=True))


@functools.lru_cache(maxsize=20000)
def text_width_in(text: str, *, size_pt: float, bold: bool = False) -> float:
    """Advance width of ``text`` set in the report's font [in], from the font's own metrics."""
    if not text:
        return 0.0
    face = _font(bold)
    face.set_size(size_pt, 72)
    face.set_text(str(text), 0.0, flags=_NO_HINTING)     # the PDF sets unhinted advances
    width_26_6, _ = face.get_width_height()      # 1/64 pixel at 72 dpi, i.e. 1/64 point
    return width_26_6 / 64.0 / 72.0


# where a word longer than its line is best cut: after the separators of addresses, names and paths
SOFT_BREAKS = "._/-"


def wrap(text: str, *, width_in: float, size_pt: float, bold: bool = False) -> list[str]:
    """Lines of ``text`` (greedy, by words) that fit ``width_in`` at ``size_pt``; a word
    longer than the line (an address, a path, a digest) is cut after its last separator
    that fits (``trunk_coupling.`` / ``axial.k1_n_per_m``), else where it must."""
    lines = []
    for paragraph in str(text).split("\n"):
        line = ""
        for word in paragraph.split():
            trial = f"{line} {word}" if line else word
            if text_width_in(trial, size_pt=size_pt, bold=bold) <= width_in:
                line = trial
                continue
            if line:
                lines.append(line)
            line = word
            while len(line) > 1 and text_width_in(line, size_pt=size_pt, bold=bold) > width_in:
                cut = len(line) - 1
                while cut > 1 and text_width_in(line[:cut], size_pt=size_pt, bold=bold) > width_in:
                    cut -= 1
                soft = max(line.rfind(mark, 0, cut) for mark in SOFT_BREAKS)
                cut = soft + 1 if soft > 0 else cut
                lines.append(line[:cut])
                line = line[cut:]
        lines.append(line)
    return lines


def line_height_in(size_pt: float) -> float:
    return 1.3 * size_pt / 72.0


@dataclass(frozen=True)
class Section:
    number: int
    title: str
    page: int            # 1-based


class Pages(list):
    """The finished pages (matplotlib figures, in order) and their ``outline``: one
    (title, 0-based page) bookmark per section, for the PDF writer."""

    def __init__(self, pages, /, *, outline=()):
        super().__init__(pages)
        self.outline = list(outline)


class Document:
    """Pages of one report. ``header``: the running header of every page."""

    def __init__(self, *, header: str):
        self.header = header
        self.pages: list[Figure] = []
        self.sections: list[Section] = []
        self._pending: list = []      # (height [in], draw) of headings placed with the next content
        self._y = 0.0
        self._new_page()

    # --- page mechanics -------------------------------------------------
    def _new_page(self) -> None:
        self.pages.append(Figure(figsize=PAGE_IN))
        self._y = MARGIN_IN["top"]

    @property
    def _page(self) -> Figure:
        return self.pages[-1]

    @property
    def _bottom(self) -> float:
        return PAGE_IN[1] - MARGIN_IN["bottom"]

    def _room(self, height_in: float) -> None:
        """Start a new page unless ``height_in`` (and any heading waiting to be placed
        above it) still fits below the cursor; then place the waiting headings, so a
        heading never ends a page without the content it introduces."""
        waiting = sum(height for height, _ in self._pending)
        if self._y + waiting + height_in > self._bottom and self._y > MARGIN_IN["top"] + 1e-9:
            self._new_page()
        pending, self._pending = self._pending, []
        for _, draw in pending:
            draw()

    def remaining_in(self) -> float:
        return self._bottom - self._y

    def new_page(self) -> None:
        if self._y > MARGIN_IN["top"] + 1e-9:
            self._new_page()

    def space(self, height_in: float) -> None:
        self._y = min(self._y + height_in, self._bottom)

    @staticmethod
    def _fx(x_in: float) -> float:
        return x_in / PAGE_IN[0]

    @staticmethod
    def _fy(y_in: float) -> float:
        return 1.0 - y_in / PAGE_IN[1]

    def _text(self, x_in, y_in, text, **style):
        self._page.text(self._fx(x_in), self._fy(y_in), text, va="top", color=style.pop("color", INK), **style)

    # --- content --------------------------------------------------------
    def title(self, text: str, subtitle: str = "") -> None:
        self._text(MARGIN_IN["left"], self._y, text, fontsize=17, weight="bold")
        self._y += line_height_in(17) + 0.05
        for line in wrap(subtitle, width_in=TEXT_WIDTH_IN, size_pt=10):
            self._text(MARGIN_IN["left"], self._y, line, fontsize=10, color=MUTED)
            self._y += line_height_in(10)
        self._y += 0.15

    def section(self, number: int, title: str) -> None:
        """A numbered section heading, placed with the first content that follows it."""
        def draw():
            if self._y > MARGIN_IN["top"] + 1e-9:
                self._y += 0.12
            self.sections.append(Section(number, title, len(self.pages)))
            self._text(MARGIN_IN["left"], self._y, f"{number}. {title}", fontsize=13, weight="bold")
            self._y += line_height_in(13) + 0.02
            self._page.add_artist(matplotlib.lines.Line2D(
                [self._fx(MARGIN_IN["left"]), self._fx(PAGE_IN[0] - MARGIN_IN["right"])],
                [self._fy(self._y)] * 2, color=RULE, lw=0.6))
            self._y += 0.1

        self._pending.append((0.12 + line_height_in(13) + 0.12, draw))

    def heading(self, text: str) -> None:
        """A sub-heading, placed with the first content that follows it."""
        def draw():
            self._y += 0.05
            self._text(MARGIN_IN["left"], self._y, text, fontsize=9.5, weight="bold")
            self._y += line_height_in(9.5) + 0.03

        self._pending.append((0.08 + line_height_in(9.5), draw))

    def paragraph(self, text: str, *, size_pt: float = 8.0, color: str = INK, style: str = "normal",
                  indent_in: float = 0.0) -> None:
        lines = wrap(text, width_in=TEXT_WIDTH_IN - indent_in, size_pt=size_pt)
        self._room(min(len(lines), 3) * line_height_in(size_pt))     # no lone first line at a page's foot
        for line in lines:
            self._room(line_height_in(size_pt))
            self._text(MARGIN_IN["left"] + indent_in, self._y, line, fontsize=size_pt, color=color, style=style)
            self._y += line_height_in(size_pt)
        self._y += 0.06

    def bullets(self, items, *, size_pt: float = 8.0) -> None:
        self._room(2 * line_height_in(size_pt))
        for item in items:
            lines = wrap(item, width_in=TEXT_WIDTH_IN - 0.2, size_pt=size_pt)
            for k, line in enumerate(lines):
                self._room(line_height_in(size_pt))
                if k == 0:
                    self._text(MARGIN_IN["left"] + 0.05, self._y, "•", fontsize=size_pt)
                self._text(MARGIN_IN["left"] + 0.2, self._y, line, fontsize=size_pt)
                self._y += line_height_in(size_pt)
        self._y += 0.06

    def notice(self, text: str, *, label: str = "Not available") -> None:
        """A shaded box stating plainly what is missing (or flagged) and why."""
        size = 8.0
        lines = wrap(f"{label}: {text}", width_in=TEXT_WIDTH_IN - 0.2, size_pt=size)
        height = len(lines) * line_height_in(size) + 0.12
        self._room(height + 0.05)
        top = self._y
        self._page.add_artist(matplotlib.patches.Rectangle(
            (self._fx(MARGIN_IN["left"]), self._fy(top + height)), TEXT_WIDTH_IN / PAGE_IN[0], height / PAGE_IN[1],
            facecolor=NOTICE_BG, edgecolor=NOTICE_EDGE, lw=0.6, transform=self._page.transFigure))
        y = top + 0.06
        for line in lines:
            self._text(MARGIN_IN["left"] + 0.1, y, line, fontsize=size)
            y += line_height_in(size)
        self._y = top + height + 0.1

    def table(self, columns, rows, *, size_pt: float = 7.0, align=None, title: str | None = None,
              note: str | None = None, max_width_in: float | None = None) -> None:
        """A ruled table. ``columns``: header strings (units in them); ``rows``:
        lists of already formatted strings; ``align``: per column "l" or "r"
        (default: text left, numbers right). Long cells wrap; the header repeats
        on a new page."""
        columns = [str(c) for c in columns]
        rows = [[("" if v is None else str(v)) for v in row] for row in rows]
        if align is None:
            align = [_alignment([r[i] for r in rows]) for i in range(len(columns))]
        widths = _column_widths(columns, rows, size_pt=size_pt, total_in=max_width_in or TEXT_WIDTH_IN)
        pad = 0.06
        header_lines = [wrap(c, width_in=w - pad, size_pt=size_pt, bold=True) for c, w in zip(columns, widths)]
        header_height = max(len(h) for h in header_lines) * line_height_in(size_pt) + 0.06
        if title:
            self.heading(title)
        cell_lines = [[wrap(v, width_in=w - pad, size_pt=size_pt) for v, w in zip(row, widths)] for row in rows]
        first_row = (max(len(c) for c in cell_lines[0]) if cell_lines else 1) * line_height_in(size_pt)
        self._room(header_height + first_row + 0.1)
        self._table_header(header_lines, widths, align, size_pt, header_height)
        for lines in cell_lines:
            height = max(len(c) for c in lines) * line_height_in(size_pt) + 0.03
            if self._y + height > self._bottom:
                self._new_page()
                self._table_header(header_lines, widths, align, size_pt, header_height)
            x = MARGIN_IN["left"]
            for cell, width, how in zip(lines, widths, align):
                for k, line in enumerate(cell):
                    left = how == "l"
                    self._page.text(self._fx(x + (pad / 2 if left else width - pad / 2)),
                                    self._fy(self._y + 0.015 + k * line_height_in(size_pt)), line,
                                    ha="left" if left else "right", va="top", fontsize=size_pt, color=INK)
                x += width
            self._y += height
        self._rule(sum(widths), lw=0.6)
        self._y += 0.05
        if note:
            self.paragraph(note, size_pt=7.0, color=MUTED)
        else:
            self._y += 0.06

    def _rule(self, width_in: float, *, lw: float) -> None:
        self._page.add_artist(matplotlib.lines.Line2D(
            [self._fx(MARGIN_IN["left"]), self._fx(MARGIN_IN["left"] + width_in)], [self._fy(self._y)] * 2,
            color=RULE, lw=lw))

    def _table_header(self, header_lines, widths, align, size_pt, height) -> None:
        self._rule(sum(widths), lw=0.8)
        x = MARGIN_IN["left"]
        for lines, width, how in zip(header_lines, widths, align):
            for k, line in enumerate(lines):
                left = how == "l"
                self._page.text(self._fx(x + (0.03 if left else width - 0.03)),
                                self._fy(self._y + 0.03 + k * line_height_in(size_pt)), line,
                                ha="left" if left else "right", va="top", fontsize=size_pt, weight="bold", color=INK)
            x += width
        self._y += height
        self._rule(sum(widths), lw=0.5)
        self._y += 0.01

    def figure(self, height_in: float, *, caption: str, nrows: int = 1, ncols: int = 1,
               left_in: float = 0.65, right_in: float = 0.15, top_in: float = 0.25, bottom_in: float = 0.45,
               wspace_in: float = 0.65, hspace_in: float = 0.6, sharex: bool = False):
        """Axes (a list, row by row) in a block ``height_in`` tall across the text
        width, with the caption below it saying what to look at."""
        caption_lines = wrap(caption, width_in=TEXT_WIDTH_IN, size_pt=7.5)
        caption_height = len(caption_lines) * line_height_in(7.5) + 0.08
        self._room(height_in + caption_height)
        top = self._y
        cell_w = (TEXT_WIDTH_IN - left_in - right_in - (ncols - 1) * wspace_in) / ncols
        cell_h = (height_in - top_in - bottom_in - (nrows - 1) * hspace_in) / nrows
        axes = []
        for r in range(nrows):
            for c in range(ncols):
                x0 = MARGIN_IN["left"] + left_in + c * (cell_w + wspace_in)
                y1 = top + top_in + r * (cell_h + hspace_in) + cell_h
                rect = [self._fx(x0), self._fy(y1), cell_w / PAGE_IN[0], cell_h / PAGE_IN[1]]
                share = axes[c] if sharex and r > 0 else None
                axes.append(self._page.add_axes(rect, sharex=share))
        self._y = top + height_in
        for line in caption_lines:
            self._text(MARGIN_IN["left"], self._y, line, fontsize=7.5, color=MUTED, style="italic")
            self._y += line_height_in(7.5)
        self._y += 0.12
        return axes

    def image(self, image, *, height_in: float, caption: str) -> None:
        """An RGB(A) uint8 image scaled to fit ``height_in`` and the text width, centred."""
        rows, cols = image.shape[:2]
        width = min(TEXT_WIDTH_IN, height_in * cols / rows)
        height = width * rows / cols
        axes, = self.figure(height, caption=caption, left_in=(TEXT_WIDTH_IN - width) / 2,
                            right_in=(TEXT_WIDTH_IN - width) / 2, top_in=0.0, bottom_in=0.0)
        axes.imshow(image, aspect="auto")
        axes.set_axis_off()

    # --- finishing ------------------------------------------------------
    def finish(self, *, contents: bool = True) -> Pages:
        """Stamp header and page numbers; if ``contents``, the section list goes on page 1
        below whatever page 1 already holds (the caller leaves room with :meth:`contents_room`)."""
        if self._pending:
            self._room(0.0)
        total = len(self.pages)
        for number, page in enumerate(self.pages, start=1):
            page.text(self._fx(MARGIN_IN["left"]), self._fy(0.4), self.header, fontsize=7, color=MUTED, va="top")
            page.text(self._fx(PAGE_IN[0] - MARGIN_IN["right"]), self._fy(PAGE_IN[1] - 0.4),
                      f"page {number} of {total}", fontsize=7, color=MUTED, ha="right", va="bottom")
        if contents and self._contents_at is not None:
            page, y = self.pages[0], self._contents_at
            for section in self.sections:
                page.text(self._fx(MARGIN_IN["left"] + 0.1), self._fy(y), f"{section.number}. {section.title}",
                          fontsize=9, va="top", color=INK)
                page.text(self._fx(PAGE_IN[0] - MARGIN_IN["right"]), self._fy(y), f"page {section.page}",
                          fontsize=9, va="top", ha="right", color=INK)
                y += line_height_in(9) + 0.02
        return Pages(self.pages, outline=[(f"{s.number}. {s.title}", s.page - 1) for s in self.sections])

    _contents_at = None

    def contents_room(self, n_sections: int) -> None:
        """Leave room on this page for the list of sections that finish() writes."""
        self.heading("Contents")
        height = n_sections * (line_height_in(9) + 0.02) + 0.15
        self._room(height)
        self._contents_at = self._y
        self._y += height


def _alignment(cells) -> str:
    """"r" for a column of numbers (cells that say a value is missing do not count), else "l"."""
    present = [c for c in cells if c and c not in ("n/a", "-", "not given")]
    return "r" if present and all(_numeric(c) for c in present) else "l"


def _numeric(text: str) -> bool:
    """A cell that reads as one or more numbers ("1.2", "−3 ± 0.4", "14, 28"): right-aligned."""
    parts = text.replace("−", "-").replace("±", " ").replace(",", " ").replace("%", " ").split()
    try:
        [float(part) for part in parts]
    except ValueError:
        return False
    return bool(parts)


def _column_widths(columns, rows, *, size_pt, total_in):
    """Natural widths (longest cell, longest header word); if they overflow
    ``total_in``, the widest columns are capped at one width (water filling) and wrap."""
    pad = 0.1
    natural = []
    for i, column in enumerate(columns):
        longest_cell = max((text_width_in(r[i], size_pt=size_pt) for r in rows), default=0.0)
        longest_word = max((text_width_in(w, size_pt=size_pt, bold=True) for w in column.split()), default=0.0)
        header = min(text_width_in(column, size_pt=size_pt, bold=True), max(longest_word, 0.9))
        natural.append(max(longest_cell, header) + pad)
    if sum(natural) <= total_in:
        return natural
    ordered = sorted(natural)
    spent = 0.0
    for k, width in enumerate(ordered):
        cap = (total_in - spent) / (len(ordered) - k)
        if width > cap:
            return [min(w, cap) for w in natural]
        spent += width
    return natural
