"""The chapters' widget frame functions (each returns a :class:`~rootstab_lib.viz.frame.Frame`).

One module per chapter; each imports its mechanism from :mod:`rootstab_lib.models` and builds
pure figure data with :mod:`rootstab_lib.viz.frame` (no plotting library is imported), shown in
the notebooks by :func:`rootstab_lib.viz.live` and :func:`rootstab_lib.viz.static_slider`.

* :mod:`rootstab_lib.chapters.ch1_root_trajectories` — Bendrikov & Fonseca Araujo 1971;
* :mod:`rootstab_lib.chapters.ch2_manipulator` — Borovoy 1990;
* :mod:`rootstab_lib.chapters.ch3_balancing_robot` — Golubev 2003 (also the robot drawing);
* :mod:`rootstab_lib.chapters.ch4_three_mass` — Koryukin 2014 (also the oval curves).

Imports flow one way: ``chapters → viz.frame, models → generic methods``; nothing in
``models`` or the generic modules imports ``chapters`` or ``viz``.
"""
