"""rootstab_lib — the algorithms behind the *rootstab* course book.

Generic methods (know nothing about any paper):

* :mod:`rootstab_lib.poly` — coefficients, Routh table, Hurwitz test, spectral abscissa
* :mod:`rootstab_lib.rootlocus` — families Φ(p) + ρΨ(p): class [n; m], T(x), critical points
* :mod:`rootstab_lib.plotting` — one figure style for the whole book
* :mod:`rootstab_lib.widgets` — pure figure-data functions, live and static (kernel-free) front ends

Paper models live in :mod:`rootstab_lib.models`; what each paper *prints* lives, as data, in
:mod:`rootstab_lib.papers`.

Convention used everywhere: polynomial coefficients are given **highest power first**, as the
papers write them: ``[a0, a1, ..., an]`` means ``a0 p^n + a1 p^(n-1) + ... + an``.
"""

__version__ = "0.1.0"
