// The design explorer of pkm-report (no dependency, no network): a scatter of two columns
// chosen from menus, parallel coordinates of the objectives with brushing, and a detail
// panel of the selected row. The data is the JSON of <script id="explorer-data">.
(function () {
  "use strict";
  var NS = "http://www.w3.org/2000/svg";
  var data = JSON.parse(document.getElementById("explorer-data").textContent);
  var columns = data.columns, rows = data.rows;
  var brushes = {}; // column index -> [lo, hi]
  var selected = null;

  function el(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function html(name, attrs, parent, text) {
    var e = document.createElement(name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  function label(c) {
    return c.unit ? c.name + " [" + c.unit + "]" : c.name;
  }
  // the shown text of a value: 6 significant digits, "-" when missing
  function show(v) {
    return v === null ? "-" : Number(v.toPrecision(6)).toString();
  }
  function extent(j) {
    var lo = Infinity, hi = -Infinity;
    rows.forEach(function (r) {
      var v = r.values[j];
      if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    });
    if (!(lo <= hi)) return [0, 1];
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) return [lo - 0.5, hi + 0.5];
    var pad = 0.05 * (hi - lo);
    return [lo - pad, hi + pad];
  }
  function kept(r) {
    for (var j in brushes) {
      var v = r.values[j], b = brushes[j];
      if (v === null || v < b[0] || v > b[1]) return false;
    }
    return true;
  }
  var objectives = [];
  columns.forEach(function (c, j) { if (c.kind === "objective") objectives.push(j); });
  var axes = objectives.length >= 2 ? objectives : columns.map(function (c, j) { return j; });

  // --- menus
  var menus = document.getElementById("menus");
  function menu(name, initial) {
    var s = html("select", { id: "menu-" + name }, null);
    columns.forEach(function (c, j) {
      var o = html("option", { value: j }, s, label(c));
      if (j === initial) o.selected = true;
    });
    html("label", {}, menus, name + " ").appendChild(s);
    s.addEventListener("change", draw);
    return s;
  }
  var mx = menu("x", axes[0]), my = menu("y", axes.length > 1 ? axes[1] : axes[0]);

  // --- scatter
  var W = 460, H = 360, M = { l: 70, r: 15, t: 15, b: 45 };
  var scatter = el("svg", { id: "scatter", width: W, height: H, viewBox: "0 0 " + W + " " + H });
  document.getElementById("scatter-box").appendChild(scatter);
  function ticks(lo, hi) {
    var raw = (hi - lo) / 4, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    var step = [1, 2, 5, 10].map(function (m) { return m * mag; }).find(function (s) { return s >= raw; });
    var out = [];
    for (var t = Math.ceil(lo / step) * step; t <= hi; t += step) out.push(Number(t.toPrecision(6)));
    return out;
  }
  function draw() {
    while (scatter.firstChild) scatter.removeChild(scatter.firstChild);
    var jx = +mx.value, jy = +my.value, ex = extent(jx), ey = extent(jy);
    var sx = function (v) { return M.l + (v - ex[0]) / (ex[1] - ex[0]) * (W - M.l - M.r); };
    var sy = function (v) { return H - M.b - (v - ey[0]) / (ey[1] - ey[0]) * (H - M.t - M.b); };
    el("rect", { x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b, fill: "none", stroke: "#000" }, scatter);
    ticks(ex[0], ex[1]).forEach(function (t) {
      el("text", { x: sx(t), y: H - M.b + 14, "font-size": 10, "text-anchor": "middle" }, scatter).textContent = t;
    });
    ticks(ey[0], ey[1]).forEach(function (t) {
      el("text", { x: M.l - 4, y: sy(t) + 3, "font-size": 10, "text-anchor": "end" }, scatter).textContent = t;
    });
    el("text", { x: (M.l + W - M.r) / 2, y: H - 8, "font-size": 12, "text-anchor": "middle" }, scatter).textContent = label(columns[jx]);
    el("text", { transform: "translate(14 " + (H - M.b + M.t) / 2 + ") rotate(-90)", "font-size": 12, "text-anchor": "middle" }, scatter).textContent = label(columns[jy]);
    rows.forEach(function (r, i) {
      var x = r.values[jx], y = r.values[jy];
      if (x === null || y === null) return;
      var on = kept(r);
      var c = el("circle", {
        cx: sx(x), cy: sy(y), r: i === selected ? 7 : 5, "data-row": i,
        "class": "point" + (on ? "" : " filtered") + (i === selected ? " selected" : ""),
        fill: i === selected ? "#d62728" : on ? "#1f77b4" : "#cccccc", stroke: "#fff"
      }, scatter);
      el("title", {}, c).textContent = r.label;
      c.addEventListener("click", function () { select(i); });
    });
    parallel();
  }

  // --- parallel coordinates with brushing (drag along an axis; a click clears it)
  var PW = 760, PH = 300, PM = { t: 30, b: 30, l: 50, r: 50 };
  var pc = el("svg", { id: "parallel", width: PW, height: PH, viewBox: "0 0 " + PW + " " + PH });
  document.getElementById("parallel-box").appendChild(pc);
  var pcAxes = objectives.length > 0 ? objectives : axes;
  function px(k) { return PM.l + k * (PW - PM.l - PM.r) / Math.max(1, pcAxes.length - 1); }
  function py(j, v) { var e = extent(j); return PH - PM.b - (v - e[0]) / (e[1] - e[0]) * (PH - PM.t - PM.b); }
  function pv(j, y) { var e = extent(j); return e[0] + (PH - PM.b - y) / (PH - PM.t - PM.b) * (e[1] - e[0]); }
  function parallel() {
    while (pc.firstChild) pc.removeChild(pc.firstChild);
    rows.forEach(function (r, i) {
      var pts = [];
      pcAxes.forEach(function (j, k) { if (r.values[j] !== null) pts.push(px(k) + "," + py(j, r.values[j])); });
      var on = kept(r);
      var line = el("polyline", {
        points: pts.join(" "), fill: "none", "data-row": i,
        stroke: i === selected ? "#d62728" : on ? "#1f77b4" : "#dddddd",
        "stroke-width": i === selected ? 3 : 1.2, "class": on ? "line" : "line filtered"
      }, pc);
      line.addEventListener("click", function () { select(i); });
    });
    pcAxes.forEach(function (j, k) {
      var x = px(k), e = extent(j);
      el("line", { x1: x, y1: PM.t, x2: x, y2: PH - PM.b, stroke: "#000" }, pc);
      el("text", { x: x, y: PM.t - 10, "font-size": 11, "text-anchor": "middle" }, pc).textContent = label(columns[j]);
      el("text", { x: x, y: PH - PM.b + 14, "font-size": 10, "text-anchor": "middle" }, pc).textContent = show(e[0]);
      el("text", { x: x, y: PM.t + 10, "font-size": 10, "text-anchor": "start" }, pc).textContent = " " + show(e[1]);
      var b = brushes[j];
      if (b) {
        var y0 = py(j, b[1]), y1 = py(j, b[0]);
        el("rect", { x: x - 8, y: y0, width: 16, height: Math.max(1, y1 - y0), fill: "#ff7f0e", "fill-opacity": 0.35, "class": "brush" }, pc);
      }
      var hit = el("rect", { x: x - 10, y: PM.t, width: 20, height: PH - PM.t - PM.b, fill: "transparent", "class": "axis", "data-column": j }, pc);
      hit.addEventListener("mousedown", function (ev) { startBrush(ev, j); });
    });
  }
  function svgY(ev) {
    var r = pc.getBoundingClientRect();
    return (ev.clientY - r.top) * PH / r.height;
  }
  function startBrush(ev, j) {
    ev.preventDefault();
    var y0 = svgY(ev), moved = false;
    function move(e) {
      moved = true;
      var a = pv(j, y0), b = pv(j, svgY(e));
      brushes[j] = [Math.min(a, b), Math.max(a, b)];
      draw();
    }
    function up() {
      window.removeEventListener("mousemove", move);
      window.removeEventListener("mouseup", up);
      if (!moved) { delete brushes[j]; draw(); }
      count();
    }
    window.addEventListener("mousemove", move);
    window.addEventListener("mouseup", up);
  }
  function count() {
    document.getElementById("count").textContent =
      rows.filter(kept).length + " of " + rows.length + " shown";
  }

  // --- detail panel
  function select(i) {
    selected = i;
    var r = rows[i], d = document.getElementById("detail");
    d.innerHTML = "";
    d.setAttribute("data-row", i);
    html("h2", {}, d, r.label);
    [["variable", "Variables"], ["objective", "Objectives"], ["constraint", "Constraint margins (g <= 0 is met)"]].forEach(function (kind) {
      var js = [];
      columns.forEach(function (c, j) { if (c.kind === kind[0]) js.push(j); });
      if (js.length === 0) return;
      html("h3", {}, d, kind[1]);
      var t = html("table", {}, d);
      js.forEach(function (j) {
        var tr = html("tr", {}, t);
        html("th", {}, tr, label(columns[j]));
        html("td", { "class": "value", "data-column": columns[j].name }, tr, show(r.values[j]));
      });
    });
    var pic = html("div", { id: "drawing" }, d);
    var tpl = r.drawing && document.getElementById("drawing-" + i);
    if (tpl) pic.appendChild(tpl.content.cloneNode(true));
    draw();
  }

  draw();
  count();
})();
