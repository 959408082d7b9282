/* rootstab book: light pages and figures that fit (see book/_ext/rootstab_ext.py).
 *
 * A figure written by rootstab_lib.viz.show() is a <div class="rootstab-plotly"> and an inline
 * script calling window.Plotly.newPlot(el, data, layout, config) once window.Plotly exists.
 * This file (loaded in <head>, before those scripts) makes window.Plotly a stand-in that
 *   - fits the figure to its column: the title (the verdict for the current parameters) moves
 *     to a caption under the figure, which wraps and follows the slider; the legend goes above
 *     the plot area (never over the slider or the plot); slider tick labels that would overlap
 *     are hidden (the current value stays readable);
 *   - draws it when it comes near the viewport, loading the vendored plotly.js
 *     (_static/plotly.min.js) only then: a page is usable before plotly arrives.
 * Where plotly.js was loaded eagerly (a page with a live widget manager), the real Plotly is
 * wrapped the same way.  Output images keep a readable minimum width (their box scrolls), and
 * the search page takes snippets from the page's text, not from its table of contents.
 */
(function () {
  "use strict";
  var me = document.currentScript && document.currentScript.src;
  var PLOTLY_SRC = me ? me.replace(/rootstab\.js(\?.*)?$/, "plotly.min.js") : "_static/plotly.min.js";
  var MIN_IMAGE_SCALE = 0.66; // 10 pt text at 100 dpi is 13.9 px: never shown below 9 px
  var real = (window.Plotly && window.Plotly.newPlot) ? window.Plotly : null;
  var loading = false;
  var waiting = [];

  function loadPlotly() {
    if (real || loading) { return; }
    loading = true;
    var s = document.createElement("script");
    s.src = PLOTLY_SRC;
    s.onload = function () {
      real = window.Plotly;
      window.Plotly = stub;
      for (var k in real) { if (!(k in stub)) { stub[k] = real[k]; } }
      var w = waiting; waiting = [];
      w.forEach(function (job) { job(); });
    };
    document.head.appendChild(s);
  }

  function titleText(t) {
    if (!t) { return ""; }
    return typeof t === "string" ? t : (t.text || "");
  }

  function fit(el, data, layout) {
    layout = layout || {};
    var meta = (layout.meta && layout.meta.rootstab) || {};
    var title = meta.title || "";
    var first = titleText(layout.title);
    layout.title = {text: ""};
    var slider = layout.sliders && layout.sliders[0];
    var messages = null;
    var width = el.clientWidth || document.documentElement.clientWidth;
    if (slider && slider.steps) {
      messages = slider.steps.map(function (st) {
        var a = st.args && st.args[1];
        if (a && Object.prototype.hasOwnProperty.call(a, "title.text")) {
          var m = a["title.text"];
          delete a["title.text"];
          return m;
        }
        return null;
      });
      var longest = slider.steps.reduce(function (n, st) {
        return Math.max(n, String(st.label || "").length);
      }, 1);
      if (slider.steps.length * (longest * 7 + 10) > 0.9 * width) {
        slider.font = {color: "rgba(0,0,0,0)"};
        slider.currentvalue = Object.assign({}, slider.currentvalue, {font: {color: "#333", size: 14}});
      }
    }
    layout.legend = Object.assign({}, layout.legend, {
      orientation: "h", x: 0, xanchor: "left", y: 1.02, yanchor: "bottom"
    });
    layout.margin = Object.assign({}, layout.margin, {t: 24});
    // the legend's rows take height from the plot: give them back
    var entries = (data || []).filter(function (tr) {
      return tr.visible !== false && tr.showlegend !== false && tr.name;
    }).length;
    var perRow = Math.max(1, Math.floor(width / 210));
    layout.height = (layout.height || 460) + 19 * Math.ceil(entries / perRow);
    var xs = Object.keys(layout).filter(function (k) {
      return /^xaxis\d*$/.test(k) && layout[k].domain;
    }).sort();
    if (width < 600 && xs.length >= 2) {
      // side-by-side panels are stacked on a phone: each keeps the full width
      var n = xs.length, gap = 0.16;
      xs.forEach(function (k, i) {
        var yk = "y" + k.slice(1);
        layout[k] = Object.assign({}, layout[k], {domain: [0, 1]});
        var top = 1 - i / n - (i > 0 ? gap / 2 : 0);
        var bottom = 1 - (i + 1) / n + (i < n - 1 ? gap / 2 : 0);
        layout[yk] = Object.assign({}, layout[yk], {domain: [bottom, top]});
      });
      layout.height += 300 * (n - 1);
    }
    if (width < 600) {
      // fewer x ticks: no rotated tick labels reaching down into the slider
      Object.keys(layout).forEach(function (k) {
        if (/^xaxis\d*$/.test(k)) {
          var d = layout[k].domain || [0, 1];
          layout[k] = Object.assign({nticks: d[1] - d[0] < 0.6 ? 3 : 5}, layout[k]);
        }
      });
      ["xaxis"].forEach(function (k) { if (!layout[k]) { layout[k] = {nticks: 5}; } });
      if (slider) { slider.pad = Object.assign({}, slider.pad, {t: 56}); }
      layout.margin.l = Math.min(layout.margin.l || 60, 50);
      layout.margin.r = Math.min(layout.margin.r || 20, 10);
    }
    var cap = document.createElement("p");
    cap.className = "rootstab-caption";
    cap.setAttribute("aria-live", "polite");
    el.parentNode.insertBefore(cap, el.nextSibling);
    function caption(m) {
      cap.innerHTML = (title ? "<strong>" + title + "</strong> " : "") + (m || "");
      cap.hidden = !cap.innerHTML;
    }
    caption(first);
    return function () {
      el.on("plotly_sliderchange", function (e) {
        if (!messages) { return; }
        var k = (e.step && e.step._index != null) ? e.step._index : e.slider.active;
        if (messages[k] != null) { caption(messages[k]); }
      });
    };
  }

  function newPlot(el, data, layout, config) {
    if (typeof el === "string") { el = document.getElementById(el); }
    var after = fit(el, data, layout);
    config = Object.assign({responsive: true, displaylogo: false, typesetMath: false}, config);
    function draw() {
      return real.newPlot(el, data, layout, config).then(function (gd) { after(); return gd; });
    }
    function request() {
      if (real) { draw(); } else { waiting.push(draw); loadPlotly(); }
    }
    if ("IntersectionObserver" in window) {
      var io = new IntersectionObserver(function (entries) {
        if (entries.some(function (e) { return e.isIntersecting; })) { io.disconnect(); request(); }
      }, {rootMargin: "600px 0px"});
      io.observe(el);
    } else {
      request();
    }
    return Promise.resolve(el);
  }

  var stub = {newPlot: newPlot, rootstab: true};
  if (real) { for (var k in real) { if (!(k in stub)) { stub[k] = real[k]; } } }
  window.Plotly = stub;

  function readableImages() {
    document.querySelectorAll(".bd-article .cell_output img").forEach(function (img) {
      function set() {
        if (img.naturalWidth > 0) {
          img.style.minWidth = Math.round(img.naturalWidth * MIN_IMAGE_SCALE) + "px";
          img.style.maxWidth = img.naturalWidth + "px";
        }
      }
      if (img.complete) { set(); } else { img.addEventListener("load", set); }
    });
  }

  function searchSnippetsFromText() {
    // searchtools.js declares `const Search`: a global binding, not a window property
    var S = (typeof Search !== "undefined") ? Search : window.Search;
    if (!S || !S.htmlToText || S.htmlToText._rootstab) { return; }
    var orig = S.htmlToText;
    S.htmlToText = function (htmlString, anchor) {
      var doc = new DOMParser().parseFromString(htmlString, "text/html");
      var main = doc.querySelector('[role="main"]');
      var article = doc.querySelector("article.bd-article");
      if (main && article) {
        main.innerHTML = article.innerHTML;
        htmlString = "<html><body>" + main.outerHTML + "</body></html>";
      }
      return orig(htmlString, anchor);
    };
    S.htmlToText._rootstab = true;
  }

  function runLocallyInDownloadMenu() {
    var d = window.rootstabDownloads;
    if (!d) { return; }
    document.querySelectorAll(".dropdown-download-buttons .dropdown-menu").forEach(function (menu) {
      var li = document.createElement("li");
      li.className = "rootstab-run-locally";
      var html = "<strong>Run a chapter locally</strong><ol>";
      d.lines.forEach(function (line, i) {
        var t = line.replace(/^\d+\.\s*/, "").replace(/&/g, "&amp;").replace(/</g, "&lt;");
        if (i === 0) {
          [d.wheel, d.zip].forEach(function (name) {
            t = t.replace(name, '<a href="' + d.base + "/" + name + '" download>' + name + "</a>");
          });
        }
        html += "<li>" + t + "</li>";
      });
      li.innerHTML = html + "</ol>";
      menu.appendChild(li);
    });
  }

  document.addEventListener("DOMContentLoaded", function () {
    runLocallyInDownloadMenu();
    readableImages();
    searchSnippetsFromText();
  });
})();
