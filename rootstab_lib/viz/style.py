"""One figure style for the whole book (matplotlib).

Call :func:`use_style` once at the top of a notebook; every static figure then shares fonts,
sizes, colours and grid.  :data:`COLORS` is also the colour order of the plotly widgets.

Examples
--------
>>> use_style()
>>> import matplotlib.pyplot as plt
>>> plt.rcParams["axes.grid"]
True
"""

from __future__ import annotations

import matplotlib as mpl

__all__ = ["COLORS", "STYLE", "use_style"]

#: Colour cycle of the book (colour-blind safe, Okabe–Ito).
COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"]

#: The matplotlib ``rcParams`` entries that :func:`use_style` sets.  Sized for the book's
#: content column (about 760 px): a default figure is shown at its natural size, and the page
#: never scales an output image below 66 % (its box scrolls instead, book/_ext/static), so
#: 11 pt text (15 px at 100 dpi) never falls below 10 px, even on a 390 px phone screen.
STYLE: dict[str, object] = {
    "figure.figsize": (6.8, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "savefig.bbox": "tight",
    "font.size": 11,
    "axes.titlesize": 12,
    "axes.labelsize": 11,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": mpl.cycler(color=COLORS),
    "lines.linewidth": 1.6,
    "legend.frameon": False,
    "legend.fontsize": 10,
    "image.cmap": "viridis",
    "svg.hashsalt": "rootstab",
}


def use_style() -> None:
    """Apply the book's matplotlib style (idempotent).

    Updates ``matplotlib.rcParams`` with :data:`STYLE`; calling it twice changes nothing.

    Returns
    -------
    None

    Examples
    --------
    >>> use_style()
    >>> import matplotlib as mpl
    >>> mpl.rcParams["svg.hashsalt"]
    'rootstab'
    """
    mpl.rcParams.update(STYLE)
