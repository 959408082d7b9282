"""rootstab_lib — the algorithms behind the *rootstab* course book.

Generic methods (know nothing about any paper):

* :mod:`rootstab_lib.poly` — coefficients, Routh table, Hurwitz test, spectral abscissa
* :mod:`rootstab_lib.rootlocus` — families Φ(p) + ρΨ(p): class [n; m], T(x), critical points

Paper models (mechanisms only) live in :mod:`rootstab_lib.models`; what each paper *prints*
lives, as data, in :mod:`rootstab_lib.papers`; :mod:`rootstab_lib.checks` re-checks every
printed record with the library (imports flow one way: papers ← checks → models → generic).

For the book (the ``book`` extra: matplotlib, plotly, ipywidgets):

* :mod:`rootstab_lib.viz` — the figure style, figure builders, widget frames and front ends
* :mod:`rootstab_lib.chapters` — each chapter's widget frame functions

The core (everything above except ``viz`` and ``chapters``) needs only numpy, scipy, sympy and
mpmath, and importing it imports no plotting library.

Convention used everywhere: polynomial coefficients are given **highest power first**, as the
papers write them: ``[a0, a1, ..., an]`` means ``a0 p^n + a1 p^(n-1) + ... + an``.
"""

__version__ = "0.1.0"
