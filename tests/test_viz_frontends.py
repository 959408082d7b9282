"""rootstab_lib.viz (frame, frontends): the widget pattern (pure compute, live front end,
static twin)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rootstab_lib import viz as W
from rootstab_lib.viz import Frame, line, live, markers, safe_compute, show, static_slider


def _compute(a: float) -> Frame:
    if a == 0:
        raise ValueError("a: must be nonzero")
    if a < -5:
        raise RuntimeError("a bug, not a parameter error")
    return Frame([line([0, 1], [0, a], name="y"), markers([1], [a])], message=f"a={a:g}",
                 data={"a": a})


def test_line_turns_nan_and_inf_into_gaps() -> None:
    tr = line([0, 1, 2], [1.0, math.nan, math.inf])
    assert tr["y"] == [1.0, None, None]
    assert tr["type"] == "scatter" and tr["mode"] == "lines"


def test_safe_compute_turns_parameter_errors_into_messages() -> None:
    assert safe_compute(_compute, a=2.0).data == {"a": 2.0}
    fr = safe_compute(_compute, a=0.0)
    assert fr.traces == [] and fr.message == "⚠ a: must be nonzero"
    with pytest.raises(RuntimeError):  # a bug still propagates (so nbval fails)
        safe_compute(_compute, a=-6.0)
    with pytest.raises(TypeError, match="Frame"):
        safe_compute(lambda a: 1, a=1)


def test_static_slider_stores_every_frame_and_toggles_visibility() -> None:
    vals = [-1.0, 0.0, 1.0, 2.0]
    fig = static_slider(_compute, "a", vals, initial=2.0, layout={"xaxis": {"range": [0, 1]}})
    steps = fig.layout.sliders[0].steps
    assert len(steps) == 4 and fig.layout.sliders[0].active == 3
    assert len(fig.data) == 2 + 0 + 2 + 2
    vis = [t.visible for t in fig.data]
    assert vis == [False, False, False, False, True, True]
    for k, st in enumerate(steps):
        mask = st.args[0]["visible"]
        assert sum(mask) == (0 if vals[k] == 0 else 2)
    assert steps[1].args[1]["title.text"] == "⚠ a: must be nonzero"
    assert fig.layout.title.text == "a=2"
    assert tuple(fig.layout.xaxis.range) == (0, 1)


def test_static_slider_validates_its_arguments() -> None:
    with pytest.raises(ValueError, match="values"):
        static_slider(_compute, "a", [])
    with pytest.raises(ValueError, match="initial"):
        static_slider(_compute, "a", [1.0], initial=3.0)
    with pytest.raises(ValueError, match="fixed"):
        static_slider(_compute, "a", [1.0], fixed={"a": 1.0})
    with pytest.raises(TypeError, match="param"):
        static_slider(_compute, "", [1.0])


def test_show_emits_plotly_json_and_a_cdn_free_div_with_a_stable_id() -> None:
    fig = static_slider(_compute, "a", [1.0, 2.0])
    b1 = show(fig)._repr_mimebundle_()
    b2 = show(fig)._repr_mimebundle_()
    assert b1["text/html"] == b2["text/html"]  # deterministic: re-execution changes nothing
    html = b1["text/html"]
    assert 'class="rootstab-plotly"' in html and "window.Plotly" in html
    assert "cdn" not in html.lower() and "<script src" not in html
    assert b1["application/vnd.plotly.v1+json"]["data"][0]["type"] == "scatter"
    with pytest.raises(TypeError, match="fig"):
        show({"data": []})


def test_live_builds_controls_and_renders_a_message_for_bad_values() -> None:
    import ipywidgets

    box = live(_compute, {"a": (-1.0, 1.0, 0.5, 0.0)})
    assert isinstance(box, ipywidgets.VBox)
    slider = box.children[0]
    assert isinstance(slider, ipywidgets.FloatSlider) and slider.value == 0.0
    slider.value = 1.0  # the callback runs without a kernel front end; no exception
    outs = box.children[-1].outputs
    assert len(outs) == 1 and "application/vnd.plotly.v1+json" in outs[0]["data"]
    slider.value = 0.0  # a = 0 is a parameter error: a message, not a traceback
    (out,) = box.children[-1].outputs
    assert "a: must be nonzero" in out["data"]["text/html"] or "a: must be nonzero" in str(
        out["data"]["application/vnd.plotly.v1+json"])
    box2 = live(_compute, {"a": [1.0, 2.0]})
    assert isinstance(box2.children[0], ipywidgets.Dropdown)
    with pytest.raises(TypeError, match=r"controls\['a'\]"):
        live(_compute, {"a": "x"})


def test_figure_applies_frame_layout_and_escapes_the_message() -> None:
    fr = Frame([line([0], [0])], message="<b>", layout={"yaxis": {"type": "log"}})
    fig = W.figure(fr)
    assert fig.layout.title.text == "&lt;b&gt;" and fig.layout.yaxis.type == "log"
    assert np.isclose(fig.layout.height, 460)


def test_root_locus_frame_counts_rhp_roots_exactly_around_the_crossings() -> None:
    from rootstab_lib.rootlocus import RootLocus

    rl = RootLocus([1, 3, 2, 0], [1, 5])  # stable for 0 < ρ < 3 (Bendrikov [3;1] д))
    counts = {r: root_locus_frame_rhp(rl, r) for r in (-2.0, -0.01, 0.01, 2.99, 3.01, 8.0)}
    assert counts == {-2.0: 1, -0.01: 1, 0.01: 0, 2.99: 0, 3.01: 2, 8.0: 2}
    fr = W.root_locus_frame(rl, 0.0, rho_max=10)
    assert fr.data["axis"] == 1 and fr.data["verdict"].startswith("on the stability boundary")
    assert "(0, 3)" in fr.message


def root_locus_frame_rhp(rl, rho: float) -> int:
    return W.root_locus_frame(rl, rho, rho_max=10.0).data["rhp"]


def test_root_locus_frame_singular_and_bad_values_give_messages() -> None:
    from rootstab_lib.rootlocus import RootLocus

    rl = RootLocus([1, 2, 1], [1, 0, 4])  # class [2;2]: at ρ = -1 the degree drops
    fr = safe_compute(W.root_locus_frame, rl=rl, rho=-1.0, rho_max=10.0)
    assert fr.traces == [] and "leading coefficient" in fr.message and "rho" in fr.message
    fr = safe_compute(W.root_locus_frame, rl=rl, rho=float("nan"), rho_max=10.0)
    assert fr.message.startswith("⚠ rho")
    fr = safe_compute(W.root_locus_frame, rl=rl, rho=1.0, rho_max=0.0)
    assert fr.message.startswith("⚠ rho_max")
    # slider extremes: very large |ρ| still works (the roots approach the zeros ±2j)
    fr = W.root_locus_frame(rl, 1e6, rho_max=10.0)
    assert np.allclose(np.sort(np.abs(fr.data["roots"].imag)), [2, 2], atol=1e-3)


def test_animation_html_is_cdn_free_and_keeps_the_player() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    fig, ax = plt.subplots()
    (ln,) = ax.plot([0, 1], [0, 1])
    anim = FuncAnimation(fig, lambda i: ln.set_ydata([0, i]), frames=3)
    html = W.animation_html(anim, default_mode="once").data
    plt.close(fig)
    assert "http://" not in html and "https://" not in html and "font-awesome" not in html
    assert '<i class="fa' not in html and "▶" in html and "‖" in html
    assert html.count("data:image/png;base64") == 3  # every frame embedded
    with pytest.raises(TypeError, match="anim"):
        W.animation_html(fig)


def test_figure_data_rounded_to_seven_significant_digits() -> None:
    tr = markers([1 / 3, 123456789.0], [2 / 3, -1e-12 / 3])
    assert tr["x"] == [0.3333333, 123456800.0] and tr["y"] == [0.6666667, -3.333333e-13]


def test_root_locus_frame_and_locus_traces_reject_wrong_types() -> None:
    from rootstab_lib.rootlocus import RootLocus

    rl = RootLocus([1, 3, 2, 0], [1, 5])
    with pytest.raises(TypeError, match="rl"):
        W.root_locus_frame([1, 3, 2, 0], 1.0, rho_max=10.0)
    with pytest.raises(TypeError, match="rl"):
        W.locus_traces(None, 10.0)
    with pytest.raises(TypeError, match="rho"):
        W.root_locus_frame(rl, "1", rho_max=10.0)
    with pytest.raises(TypeError, match="rho_max"):
        W.locus_traces(rl, None)
    with pytest.raises(ValueError, match="rho_max"):
        W.locus_traces(rl, math.inf)


def test_twin_labels_in_the_book_notation_short_title_and_legend_outside_the_plot() -> None:
    from rootstab_lib.viz.frontends import NOTATION

    def compute(rho: float, gamma3: float = 1.0) -> Frame:
        return Frame([line([0, 1], [0, rho], name="y")], message=f"ρ={rho:g}: verdict",
                     title="Short")

    fig = static_slider(compute, "rho", [1.0, 2.0])
    assert fig.layout.sliders[0].currentvalue.prefix == "ρ = "
    assert static_slider(compute, "gamma3", [1.0], fixed={"rho": 1.0}).layout.sliders[
        0].currentvalue.prefix == f"{NOTATION['gamma3']} = " == "γ₃ = "
    assert static_slider(compute, "rho", [1.0], label="ρ (gain)").layout.sliders[
        0].currentvalue.prefix == "ρ (gain) = "
    # the verdict stays the message (title in Jupyter, a caption in the book); the short
    # title rides in layout.meta; `title=` overrides the frame's
    assert fig.layout.title.text == "ρ=2: verdict"
    assert fig.layout.meta["rootstab"]["title"] == "Short"
    assert static_slider(compute, "rho", [1.0], title="T &").layout.meta["rootstab"][
        "title"] == "T &amp;"
    # the legend is above the plot area (paper y > 1): it cannot cover the plot or the slider
    assert fig.layout.legend.y > 1 and fig.layout.legend.yanchor == "bottom"
    assert fig.layout.legend.orientation == "h"
    # unknown names stay as they are
    assert static_slider(_compute, "a", [1.0]).layout.sliders[0].currentvalue.prefix == "a = "
    import ipywidgets

    box = live(compute, {"gamma3": (0.0, 1.0, 0.5)}, fixed={"rho": 1.0})
    assert isinstance(box.children[0], ipywidgets.FloatSlider)
    assert box.children[0].description == "γ₃"


def test_live_updates_send_the_same_figure_as_figure_builds() -> None:
    # live() sends _figure_json(frame, layout) on every move (no plotly validation, for speed):
    # it must be the JSON of figure(frame, layout), the figure the static page shows
    import json

    import plotly.io as pio

    from rootstab_lib.chapters import ch1_root_trajectories as ch1
    from rootstab_lib.rootlocus import RootLocus
    from rootstab_lib.viz.frontends import _figure_json

    rl = RootLocus([1, 3, 2, 0], [1, 5])
    frames = [ch1.rho_slider_frame("ex32", 1.3), ch1.family31_frame(-5.0),
              W.root_locus_frame(rl, 2.0, rho_max=10.0), safe_compute(_compute, a=0.0),
              Frame([line([0, 1], [0, 2])], message="a < b", layout={"yaxis": {"type": "log"}},
                    title="t & u")]
    for fr in frames:
        for lay in (None, {"xaxis": {"range": [-6, 1]}, "height": 300}):
            fast = json.loads(_figure_json(fr, lay))
            assert fast == json.loads(pio.to_json(W.figure(fr, lay), validate=False))


def test_live_box_has_a_plot_view_and_keeps_the_output_for_kernel_less_clients() -> None:
    box = live(_compute, {"a": (-1.0, 1.0, 0.5, 0.5)})
    plot, out = box.children[-2], box.children[-1]
    assert "rootstab-live" in box._dom_classes and "rootstab-live-initial" in out._dom_classes
    assert not plot.drawn and plot.figure_json == ""  # nothing sent before a browser asks
    plot._on_msg(plot, {"type": "figure?"}, [])  # what the browser view sends once it renders
    assert '"a=0.5"' in plot.figure_json
    plot.drawn = True  # the browser drew it: from now on only the plot view is updated
    box.children[0].value = 1.0
    assert '"a=1"' in plot.figure_json and "a=0.5" in str(out.outputs[0]["data"]["text/html"])


def test_live_restarts_a_plot_view_that_never_drew_when_a_control_moves() -> None:
    """A busy page may fail to start the plot view (anywidget's 2-s limit): the first moves
    start a fresh one (at most twice), the Output keeps showing every state meanwhile, and the
    fresh view takes over once it has drawn."""
    from rootstab_lib.viz.frontends import _PLOT_VIEW_RESTARTS

    box = live(_compute, {"a": (-1.0, 1.0, 0.5, 0.5)})
    first = box.children[-2]
    box.children[0].value = 1.0  # the first view never said "drawn"
    second = box.children[-2]
    assert second is not first and second.pending is not None
    assert "a=1" in str(box.children[-1].outputs[0]["data"]["text/html"])
    views = {id(first), id(second)}
    for v in (0.0, -0.5, -1.0, 0.5):
        box.children[0].value = v
        views.add(id(box.children[-2]))
    assert len(views) == 1 + _PLOT_VIEW_RESTARTS  # bounded: no view churn without a browser
    assert "a=0.5" in str(box.children[-1].outputs[0]["data"]["text/html"])
    last = box.children[-2]
    last._on_msg(last, {"type": "figure?"}, [])  # the fresh view renders and asks
    last.drawn = True
    box.children[0].value = -1.0
    assert box.children[-2] is last and '"a=-1"' in last.figure_json


def test_busy_shows_its_message_before_the_block_runs() -> None:
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()) as shown:
        with pytest.raises(ZeroDivisionError), W.busy("dividing"):
            assert shown.getvalue() == "⏳ dividing\n"  # shown before the computation
            1 / 0  # noqa: B018
    for bad in ("", None, 3):
        with pytest.raises(TypeError, match="message"), W.busy(bad):
            pass


def test_progress_bar_grows_block_by_block_and_ends_in_a_deterministic_line() -> None:
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()) as shown:
        with W.progress("checking", width=4) as bar:
            assert shown.getvalue() == "⏳ checking\n["      # shown before the first step
            seen = []
            for i in range(10):
                bar(i + 1, 10)
                seen.append(shown.getvalue().count("█"))
    assert seen == [0, 0, 1, 1, 2, 2, 2, 3, 3, 4]          # 4 × done // total blocks
    assert shown.getvalue() == "⏳ checking\n[████] 10/10\n"


def test_progress_bar_closes_on_an_error_and_rejects_bad_steps() -> None:
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()) as shown:
        with pytest.raises(ZeroDivisionError), W.progress("dividing", width=2) as bar:
            bar(1, 2)
            1 / 0  # noqa: B018
        assert shown.getvalue() == "⏳ dividing\n[█] 1/2\n"
        with W.progress("nothing"):
            pass
        assert shown.getvalue().endswith("⏳ nothing\n[] done\n")
        with W.progress("bad steps") as bar:
            bar(2, 4)
            for (done, total), name in [((1, 4), "done"), ((5, 4), "done"), ((3, 5), "total"),
                                        ((3, 0), "total"), ((1.5, 4), "done"), ((3, "4"), "total")]:
                with pytest.raises((ValueError, TypeError), match=name):
                    bar(done, total)
    for kwargs, name in [({"message": ""}, "message"), ({"message": None}, "message"),
                         ({"message": "x", "width": 0}, "width"),
                         ({"message": "x", "width": 201}, "width"),
                         ({"message": "x", "width": 2.0}, "width")]:
        with pytest.raises((ValueError, TypeError), match=name), W.progress(**kwargs):
            pass


def test_live_gives_an_integer_parameter_an_integer_slider() -> None:
    """A (min, max, step, value) tuple of ints is an IntSlider: a FloatSlider's keyboard steps
    accumulate round-off (JupyterLab sent 6.000000000000001 for 4 → 5 → 6 with step 1), which an
    integer-only compute function rejects."""
    import ipywidgets

    seen = []

    def compute(n: int) -> Frame:
        if not isinstance(n, int):
            raise TypeError(f"n: must be an integer (got {type(n).__name__})")
        seen.append(n)
        return Frame([line([0, 1], [0, n])], message=f"n = {n}")

    box = live(compute, {"n": (1, 16, 1, 4)})
    sl = box.children[0]
    assert isinstance(sl, ipywidgets.IntSlider) and (sl.min, sl.max, sl.step, sl.value) == (1, 16, 1, 4)
    for v in (5, 6, 7):
        sl.value = v
    assert seen == [4, 5, 6, 7]
    # a float in the tuple keeps the float slider
    box = live(lambda n: Frame([], message=f"{n!r}"), {"n": (1.0, 16, 1, 4)})
    assert isinstance(box.children[0], ipywidgets.FloatSlider)
