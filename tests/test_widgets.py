"""rootstab_lib.widgets: the widget pattern (pure compute, live front end, static twin)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rootstab_lib import widgets as W
from rootstab_lib.widgets import Frame, line, live, markers, safe_compute, show, static_slider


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
    box2 = live(_compute, {"a": [1.0, 2.0]})
    assert isinstance(box2.children[0], ipywidgets.Dropdown)
    with pytest.raises(TypeError, match=r"controls\['a'\]"):
        live(_compute, {"a": "x"})


def test_figure_applies_frame_layout_and_escapes_the_message() -> None:
    fr = Frame([line([0], [0])], message="<b>", layout={"yaxis": {"type": "log"}})
    fig = W.figure(fr)
    assert fig.layout.title.text == "&lt;b&gt;" and fig.layout.yaxis.type == "log"
    assert np.isclose(fig.layout.height, 460)
