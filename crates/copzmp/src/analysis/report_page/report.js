// copzmp report: time cursor, top view and time series drawn on plain <canvas> (no library).
// Data: the JSON in <script id="copzmp-data"> (docs/formats.md, "report.html"), SI units;
// shown in mm, degrees and N. URL hash: "#t=4.2" puts the cursor at 4.2 s; "#selftest" runs
// the self-test the browser test reads (a <pre id="selftest"> with the result).
(function () {
  'use strict';
  var errors = window.__copzmpErrors || [];
  var D = JSON.parse(document.getElementById('copzmp-data').textContent);
  var C = D.colors;
  var T = D.t;
  var N = T.length;
  var $ = function (id) { return document.getElementById(id); };
  if (N === 0) { $('explorer').textContent = 'No samples.'; return; }

  // ---- numbers for reading (the rules of analysis::readable) ----
  function fixed(v, d) {
    var s = v.toFixed(d);
    return /^-[0.]*$/.test(s) ? s.slice(1) : s;
  }
  function sig(v) {
    var a = Math.abs(v);
    if (!isFinite(v)) return '—';
    if (a === 0) return '0';
    if (a >= 100) return fixed(v, 1);
    if (a >= 10) return fixed(v, 2);
    if (a >= 0.001) return fixed(v, Math.max(0, 2 - Math.floor(Math.log10(a))));
    var s = v.toExponential(2).split('e');
    return s[0].replace(/\.?0+$/, '') + 'e' + s[1].replace('+', '');
  }
  function scaleOf(unit) { return unit === 'm' ? 1000 : unit === 'rad' ? 180 / Math.PI : 1; }
  function unitName(unit) { return unit === 'm' ? 'mm' : unit === 'rad' ? '°' : unit; }
  function fmt(v, unit) {
    if (v === null || v === undefined) return '—';
    var u = unitName(unit);
    return sig(v * scaleOf(unit)) + (u === '°' ? '°' : ' ' + u);
  }
  var PHASES = ['flight', 'single support', 'double support'];

  // ---- state ----
  var cur = 0;
  var view = [T[0], T[N - 1] > T[0] ? T[N - 1] : T[0] + 1];
  var playing = false;
  var slider = $('cursor');
  slider.max = String(N - 1);

  function frameAt(t) { // first frame at or after t, or the nearest
    var lo = 0, hi = N - 1;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (T[mid] < t) lo = mid + 1; else hi = mid; }
    if (lo > 0 && Math.abs(T[lo - 1] - t) < Math.abs(T[lo] - t)) lo -= 1;
    return lo;
  }
  function series(key) { return D.series[key]; }
  function val(key, k) { var s = series(key); return s ? s.v[k] : null; }

  // ---- canvas helpers ----
  function setup(canvas) {
    var r = canvas.getBoundingClientRect();
    var dpr = window.devicePixelRatio || 1;
    var w = Math.max(50, Math.round(r.width)), h = Math.max(50, Math.round(r.height));
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
    }
    var g = canvas.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    g.fillStyle = '#fff'; g.fillRect(0, 0, w, h);
    return { g: g, w: w, h: h };
  }
  function niceStep(span, count) {
    var raw = span / Math.max(1, count), p = Math.pow(10, Math.floor(Math.log10(raw)));
    var m = raw / p;
    return (m < 1.5 ? 1 : m < 3 ? 2 : m < 7 ? 5 : 10) * p;
  }
  function ticks(a, b, count) {
    var s = niceStep(b - a, count), out = [];
    for (var v = Math.ceil(a / s) * s; v <= b + 1e-9 * s; v += s) out.push(Math.abs(v) < 1e-12 * s ? 0 : v);
    return { step: s, values: out };
  }
  function tickLabel(v, step) {
    var d = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    return fixed(v, d);
  }
  function alpha(hex, a) {
    var n = parseInt(hex.slice(1), 16);
    return 'rgba(' + (n >> 16) + ',' + ((n >> 8) & 255) + ',' + (n & 255) + ',' + a + ')';
  }

  // ---- top view ----
  var top = $('top-view');
  var POINTS = [
    { key: 'cop', label: D.series['honda.x'] ? 'CoP / pseudo-CoP-ZMP' : 'CoP', shape: 'disc' },
    { key: 'zmp', label: 'ZMP (model)', shape: 'ring' },
    { key: 'honda', label: 'Honda virtual ZMP', shape: 'diamond' },
    { key: 'dcm', label: 'capture point', shape: 'cross' }
  ].filter(function (p) { return series(p.key + '.x'); });
  var bounds = (function () {
    var x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    function add(x, y) {
      if (x === null || y === null) return;
      if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
    }
    function addFlat(a) { if (a) for (var i = 0; i + 1 < a.length; i += 2) add(a[i], a[i + 1]); }
    D.contacts.forEach(function (c) {
      c.foot.forEach(addFlat);
      for (var k = 0; k < N; k++) add(c.cop_x[k], c.cop_y[k]);
    });
    D.support.forEach(addFlat);
    D.areas.forEach(function (a) { addFlat(a.poly); });
    POINTS.forEach(function (p) {
      var sx = series(p.key + '.x'), sy = series(p.key + '.y');
      for (var k = 0; k < N; k++) add(sx.v[k], sy.v[k]);
    });
    if (!isFinite(x0)) { x0 = -0.5; x1 = 0.5; y0 = -0.5; y1 = 0.5; }
    var span = Math.max(x1 - x0, y1 - y0, 0.05) * 1.1;
    var cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    return { x0: cx - span / 2, x1: cx + span / 2, y0: cy - span / 2, y1: cy + span / 2 };
  })();
  var TRAIL_SECONDS = 0.4;

  function drawTop() {
    var c = setup(top), g = c.g;
    var pad = 44, size = Math.min(c.w, c.h) - pad - 8;
    var sx = function (x) { return pad + (x - bounds.x0) / (bounds.x1 - bounds.x0) * size; };
    var sy = function (y) { return 8 + size - (y - bounds.y0) / (bounds.y1 - bounds.y0) * size; };
    // grid and axes (m, world)
    var tx = ticks(bounds.x0, bounds.x1, 6), ty = ticks(bounds.y0, bounds.y1, 6);
    g.strokeStyle = '#eee'; g.lineWidth = 1; g.fillStyle = '#444'; g.font = '11px sans-serif';
    tx.values.forEach(function (v) {
      g.beginPath(); g.moveTo(sx(v), 8); g.lineTo(sx(v), 8 + size); g.stroke();
      g.textAlign = 'center'; g.fillText(tickLabel(v, tx.step), sx(v), 8 + size + 14);
    });
    ty.values.forEach(function (v) {
      g.beginPath(); g.moveTo(pad, sy(v)); g.lineTo(pad + size, sy(v)); g.stroke();
      g.textAlign = 'right'; g.fillText(tickLabel(v, ty.step), pad - 4, sy(v) + 4);
    });
    g.strokeStyle = '#999'; g.strokeRect(pad, 8, size, size);
    g.textAlign = 'center'; g.fillText('x (m, world)', pad + size / 2, 8 + size + 30);
    g.save(); g.translate(11, 8 + size / 2); g.rotate(-Math.PI / 2); g.fillText('y (m, world)', 0, 0); g.restore();
    g.save(); g.beginPath(); g.rect(pad, 8, size, size); g.clip();
    function poly(a, fill, stroke, width, dash) {
      if (!a || a.length < 6) return;
      g.beginPath(); g.moveTo(sx(a[0]), sy(a[1]));
      for (var i = 2; i + 1 < a.length; i += 2) g.lineTo(sx(a[i]), sy(a[i + 1]));
      g.closePath();
      if (fill) { g.fillStyle = fill; g.fill(); }
      if (stroke) { g.setLineDash(dash || []); g.strokeStyle = stroke; g.lineWidth = width; g.stroke(); g.setLineDash([]); }
    }
    var k = cur, mask = D.loaded[k];
    D.contacts.forEach(function (ct, i) {
      var loaded = Math.floor(mask / Math.pow(2, i)) % 2 === 1;
      var f = ct.foot[k];
      if (loaded) poly(f, alpha(ct.color, 0.55), ct.color, 1.5);
      else poly(f, 'rgba(160,160,160,0.18)', alpha(ct.color, 0.9), 1.2, [5, 4]);
    });
    poly(D.support[k], 'rgba(85,85,85,0.06)', C.support, 1.5);
    var area = null;
    for (var a = 0; a < D.areas.length && D.areas[a].frame <= k; a++) area = D.areas[a];
    if (area && D.loaded[area.frame] === mask) poly(area.poly, alpha(C.zmp_area, 0.10), C.zmp_area, 2, [6, 3]);
    D.contacts.forEach(function (ct) {
      if (ct.cop_x[k] === null) return;
      g.fillStyle = C.contact_cop; g.beginPath(); g.arc(sx(ct.cop_x[k]), sy(ct.cop_y[k]), 3, 0, 2 * Math.PI); g.fill();
    });
    var first = frameAt(T[k] - TRAIL_SECONDS);
    POINTS.forEach(function (p) {
      var xs = series(p.key + '.x').v, ys = series(p.key + '.y').v, color = C[p.key];
      g.lineWidth = 1.5;
      for (var j = Math.max(first, 1); j <= k; j++) {
        if (xs[j] === null || xs[j - 1] === null) continue;
        g.strokeStyle = alpha(color, 0.1 + 0.8 * (j - first) / Math.max(1, k - first));
        g.beginPath(); g.moveTo(sx(xs[j - 1]), sy(ys[j - 1])); g.lineTo(sx(xs[j]), sy(ys[j])); g.stroke();
      }
      if (xs[k] === null) return;
      var x = sx(xs[k]), y = sy(ys[k]);
      g.fillStyle = color; g.strokeStyle = color; g.lineWidth = 2; g.beginPath();
      if (p.shape === 'disc') { g.arc(x, y, 5, 0, 2 * Math.PI); g.fill(); }
      else if (p.shape === 'ring') { g.arc(x, y, 8, 0, 2 * Math.PI); g.stroke(); }
      else if (p.shape === 'diamond') { g.moveTo(x, y - 7); g.lineTo(x + 7, y); g.lineTo(x, y + 7); g.lineTo(x - 7, y); g.closePath(); g.stroke(); }
      else { g.moveTo(x - 7, y - 7); g.lineTo(x + 7, y + 7); g.moveTo(x + 7, y - 7); g.lineTo(x - 7, y + 7); g.stroke(); }
    });
    g.restore();
  }

  function buildTopLegend() {
    var items = [];
    var some = function (a) { return a.some(function (x) { return x && x.length; }); };
    D.contacts.forEach(function (c) {
      if (some(c.foot)) items.push([alpha(c.color, 0.55), c.name + ' foot (dashed, grey: unloaded)']);
    });
    if (some(D.support)) items.push(['#fff;border:2px solid ' + C.support, 'support polygon']);
    if (D.areas.length) items.push(['#fff;border:2px dashed ' + C.zmp_area, 'ZMP support area']);
    POINTS.forEach(function (p) { items.push([C[p.key], p.label]); });
    if (D.contacts.some(function (c) { return c.cop_x.some(function (x) { return x !== null; }); })) {
      items.push([C.contact_cop, 'each contact\u2019s CoP']);
    }
    $('top-legend').innerHTML = items.map(function (it) {
      return '<span><span class="key" style="background:' + it[0] + '"></span>' + escapeHtml(it[1]) + '</span>';
    }).join('');
  }
  function escapeHtml(s) {
    return String(s).replace(/[&<>"']/g, function (c) {
      return { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c];
    });
  }

  // ---- readout ----
  function point(key, k) {
    var x = val(key + '.x', k), y = val(key + '.y', k);
    return x === null || x === undefined ? '—' : fmt(x, 'm') + ', ' + fmt(y, 'm');
  }
  function drawReadout() {
    var k = cur, rows = [];
    rows.push(['time', sig(T[k]) === '0' ? '0 s' : fixed(T[k], 3) + ' s']);
    rows.push(['phase', PHASES[D.phase[k]] || '—']);
    var names = D.contacts.filter(function (c, i) { return Math.floor(D.loaded[k] / Math.pow(2, i)) % 2 === 1; })
      .map(function (c) { return c.name; });
    rows.push(['loaded', names.length ? names.join(' + ') : 'none']);
    POINTS.forEach(function (p) { rows.push([p.label + ' (x, y)', point(p.key, k)]); });
    [['distance', 'CoP–ZMP distance'], ['margin', 'CoP margin to the support polygon'],
      ['zmp_area_margin', 'ZMP margin to the ZMP support area'],
      ['dcm_margin', 'capture-point margin to the support polygon'], ['force_residual', 'force residual'],
      ['honda.angle', 'Honda violation angle']].forEach(function (r) {
      var s = series(r[0]);
      if (s) rows.push([r[1], fmt(s.v[k], s.unit)]);
    });
    D.contacts.forEach(function (c) { rows.push([c.name + ' normal force', fmt(c.force.v[k], 'N')]); });
    $('readout').innerHTML = rows.map(function (r) {
      return '<tr><td>' + escapeHtml(r[0]) + '</td><td class="num">' + escapeHtml(r[1]) + '</td></tr>';
    }).join('');
    $('time-label').textContent = 't = ' + fixed(T[k], 3) + ' s';
  }

  // ---- time series ----
  var CHARTS = [
    { title: 'x against time', unit: 'm', lines: [['cop.x', 'cop'], ['zmp.x', 'zmp'], ['honda.x', 'honda'], ['dcm.x', 'dcm']] },
    { title: 'y against time', unit: 'm', lines: [['cop.y', 'cop'], ['zmp.y', 'zmp'], ['honda.y', 'honda'], ['dcm.y', 'dcm']] },
    { title: 'CoP–ZMP distance', unit: 'm', zero: true, lines: [['distance', 'distance']] },
    { title: 'Margins (> 0: inside)', unit: 'm', zero: true, lines: [['margin', 'margin'], ['zmp_area_margin', 'zmp_area'], ['dcm_margin', 'dcm']] },
    { title: 'Normal forces', unit: 'N', zero: true, contacts: true, lines: [] },
    { title: 'Newton–Euler force residual |R^c + R^gi|', unit: 'N', zero: true, lines: [['force_residual', 'force_residual']] },
    { title: 'Honda violation angle', unit: 'rad', zero: true, lines: [['honda.angle', 'honda']] }
  ];
  var charts = [];
  function buildCharts() {
    var host = $('charts');
    CHARTS.forEach(function (def) {
      var lines = def.lines.filter(function (l) { return series(l[0]); }).map(function (l) {
        var s = series(l[0]);
        return { label: s.label, color: C[l[1]], s: s, width: l[1] === 'cop' ? 2.6 : 1.3 };
      });
      if (def.contacts) {
        lines = D.contacts.map(function (c) { return { label: c.name, color: c.color, s: c.force, width: 1.5 }; });
      }
      if (!lines.length) return;
      var div = document.createElement('div'); div.className = 'chart';
      var h = document.createElement('h3');
      h.textContent = def.title + ' (' + unitName(def.unit) + ')';
      var legend = document.createElement('div'); legend.className = 'legend';
      legend.innerHTML = lines.map(function (l) {
        return '<span><span class="key" style="background:' + l.color + '"></span>' + escapeHtml(l.label) + '</span>';
      }).join('');
      var canvas = document.createElement('canvas');
      var tip = document.createElement('div'); tip.className = 'tooltip';
      div.appendChild(h); div.appendChild(legend); div.appendChild(canvas); div.appendChild(tip);
      host.appendChild(div);
      var ch = { def: def, lines: lines, canvas: canvas, tip: tip, hover: null };
      charts.push(ch);
      attach(ch);
    });
  }
  var PAD = { l: 64, r: 12, t: 8, b: 24 };
  function xOf(ch, t) { return PAD.l + (t - view[0]) / (view[1] - view[0]) * (ch.w - PAD.l - PAD.r); }
  function tOf(ch, x) { return view[0] + (x - PAD.l) / (ch.w - PAD.l - PAD.r) * (view[1] - view[0]); }
  function visible() { // frame range covering the view
    var a = Math.max(0, frameAt(view[0]) - 1), b = Math.min(N - 1, frameAt(view[1]) + 1);
    return [a, b];
  }
  function drawChart(ch) {
    var c = setup(ch.canvas), g = c.g; ch.w = c.w; ch.h = c.h;
    var def = ch.def, sc = scaleOf(def.unit), r = visible();
    var lo = Infinity, hi = -Infinity;
    ch.lines.forEach(function (l) {
      var a = l.s.lo || l.s.v, b = l.s.hi || l.s.v;
      for (var k = r[0]; k <= r[1]; k++) {
        if (a[k] !== null && a[k] < lo) lo = a[k];
        if (b[k] !== null && b[k] > hi) hi = b[k];
      }
    });
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    lo *= sc; hi *= sc;
    if (def.zero) { lo = Math.min(lo, 0); hi = Math.max(hi, 0); }
    var span = Math.max(hi - lo, def.unit === 'm' ? 1 : 1e-3);
    lo -= 0.06 * span; hi += 0.06 * span;
    var ph = c.h - PAD.t - PAD.b;
    var yOf = function (v) { return PAD.t + (hi - v * sc) / (hi - lo) * ph; };
    ch.yOf = yOf;
    // phases
    D.spans.forEach(function (s) {
      if (s[1] < view[0] || s[0] > view[1]) return;
      g.fillStyle = s[2] === 2 ? 'rgba(255,170,80,0.22)' : 'rgba(120,120,255,0.18)';
      var x0 = Math.max(PAD.l, xOf(ch, s[0])), x1 = Math.min(c.w - PAD.r, xOf(ch, s[1]));
      g.fillRect(x0, PAD.t, Math.max(1, x1 - x0), ph);
    });
    // grid
    g.font = '11px sans-serif'; g.lineWidth = 1;
    var ty = ticks(lo, hi, 4);
    ty.values.forEach(function (v) {
      var y = PAD.t + (hi - v) / (hi - lo) * ph;
      g.strokeStyle = v === 0 ? '#999' : '#eee'; g.beginPath(); g.moveTo(PAD.l, y); g.lineTo(c.w - PAD.r, y); g.stroke();
      g.fillStyle = '#444'; g.textAlign = 'right'; g.fillText(tickLabel(v, ty.step), PAD.l - 5, y + 4);
    });
    var tx = ticks(view[0], view[1], 10);
    tx.values.forEach(function (v) {
      var x = xOf(ch, v);
      g.strokeStyle = '#f0f0f0'; g.beginPath(); g.moveTo(x, PAD.t); g.lineTo(x, PAD.t + ph); g.stroke();
      g.fillStyle = '#444'; g.textAlign = 'center'; g.fillText(tickLabel(v, tx.step), x, c.h - 8);
    });
    g.textAlign = 'right'; g.fillText('s', c.w - PAD.r, c.h - 8);
    g.strokeStyle = '#aaa'; g.strokeRect(PAD.l, PAD.t, c.w - PAD.l - PAD.r, ph);
    g.save(); g.beginPath(); g.rect(PAD.l, PAD.t, c.w - PAD.l - PAD.r, ph); g.clip();
    // lines: per pixel column min/max so that spikes survive any zoom
    ch.lines.forEach(function (l) {
      var a = l.s.lo || l.s.v, b = l.s.hi || l.s.v;
      g.strokeStyle = l.color; g.lineWidth = l.width; g.beginPath();
      var open = false, col = null, cmin = 0, cmax = 0, last = 0;
      function flush() {
        if (col === null) return;
        if (!open) { g.moveTo(col, yOf(cmin)); open = true; } else g.lineTo(col, yOf(cmin));
        if (cmax !== cmin) g.lineTo(col, yOf(cmax));
        g.lineTo(col, yOf(last));
      }
      for (var k = r[0]; k <= r[1]; k++) {
        if (a[k] === null) { flush(); col = null; open = false; continue; }
        var x = Math.round(xOf(ch, T[k]) * 2) / 2;
        if (x !== col) { flush(); col = x; cmin = a[k]; cmax = b[k]; last = l.s.v[k] === null ? a[k] : l.s.v[k]; }
        else { if (a[k] < cmin) cmin = a[k]; if (b[k] > cmax) cmax = b[k]; last = l.s.v[k] === null ? a[k] : l.s.v[k]; }
      }
      flush();
      g.stroke();
    });
    // marks: gait events and worst instants
    D.marks.forEach(function (m) {
      if (m.t < view[0] || m.t > view[1]) return;
      var x = xOf(ch, m.t);
      g.strokeStyle = m.kind === 'worst' ? '#b22' : '#666'; g.lineWidth = 1; g.setLineDash([4, 3]);
      g.beginPath(); g.moveTo(x, PAD.t); g.lineTo(x, PAD.t + ph); g.stroke(); g.setLineDash([]);
      if (m.kind === 'worst') {
        g.fillStyle = '#b22'; g.beginPath(); g.moveTo(x - 5, PAD.t); g.lineTo(x + 5, PAD.t); g.lineTo(x, PAD.t + 7); g.fill();
      } else {
        g.fillStyle = '#666'; g.fillRect(x - 3, PAD.t, 6, 6);
      }
    });
    // cursor and its markers
    var xc = xOf(ch, T[cur]);
    g.strokeStyle = '#111'; g.lineWidth = 1.2; g.beginPath(); g.moveTo(xc, PAD.t); g.lineTo(xc, PAD.t + ph); g.stroke();
    ch.lines.forEach(function (l) {
      var v = l.s.v[cur];
      if (v === null) return;
      g.fillStyle = l.color; g.beginPath(); g.arc(xc, yOf(v), 3.5, 0, 2 * Math.PI); g.fill();
    });
    if (ch.hover !== null) {
      var xh = xOf(ch, T[ch.hover]);
      g.strokeStyle = 'rgba(0,0,0,0.35)'; g.setLineDash([2, 2]); g.beginPath(); g.moveTo(xh, PAD.t); g.lineTo(xh, PAD.t + ph); g.stroke(); g.setLineDash([]);
    }
    g.restore();
  }
  function markNear(ch, x) {
    var best = null, bd = 6;
    D.marks.forEach(function (m) { var d = Math.abs(xOf(ch, m.t) - x); if (d < bd) { bd = d; best = m; } });
    return best;
  }
  function tooltip(ch, x, y) {
    var k = ch.hover;
    if (k === null) { ch.tip.style.display = 'none'; return; }
    var html = 't = ' + fixed(T[k], 3) + ' s';
    ch.lines.forEach(function (l) {
      var v = fmt(l.s.v[k], ch.def.unit);
      if (l.s.lo && l.s.lo[k] !== null && l.s.lo[k] !== l.s.hi[k]) {
        v += ' (frame ' + fmt(l.s.lo[k], ch.def.unit) + ' … ' + fmt(l.s.hi[k], ch.def.unit) + ')';
      }
      html += '<br><span style="color:' + l.color + '">■</span> ' + escapeHtml(l.label) + ': ' + escapeHtml(v);
    });
    var m = markNear(ch, x);
    if (m) html += '<br><b>' + escapeHtml(m.label) + '</b> at ' + fixed(m.t, 3) + ' s (click)';
    ch.tip.innerHTML = html;
    ch.tip.style.display = 'block';
    var left = Math.min(x + 14, ch.w - 260);
    ch.tip.style.left = Math.max(0, left) + 'px';
    ch.tip.style.top = (ch.canvas.offsetTop + Math.min(y + 10, ch.h - 60)) + 'px';
  }
  function attach(ch) {
    var canvas = ch.canvas, drag = null;
    function pos(e) { var r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; }
    canvas.addEventListener('wheel', function (e) {
      e.preventDefault();
      var p = pos(e), t = tOf(ch, p[0]), f = e.deltaY < 0 ? 1 / 1.25 : 1.25;
      var full = T[N - 1] - T[0], minSpan = N > 1 ? 4 * (T[N - 1] - T[0]) / (N - 1) : 1;
      var span = Math.min(full, Math.max(minSpan, (view[1] - view[0]) * f));
      var a = t - (t - view[0]) / (view[1] - view[0]) * span;
      setView(a, a + span);
    }, { passive: false });
    canvas.addEventListener('mousedown', function (e) { var p = pos(e); drag = { x: p[0], v: view.slice(), moved: false }; });
    window.addEventListener('mouseup', function (e) {
      if (!drag) return;
      var p = pos(e), d = drag; drag = null;
      if (d.moved) return;
      var m = markNear(ch, p[0]);
      setCursor(m ? frameAt(m.t) : frameAt(tOf(ch, p[0])));
    });
    window.addEventListener('mousemove', function (e) {
      if (!drag) return;
      var p = pos(e), dx = p[0] - drag.x;
      if (Math.abs(dx) > 3) drag.moved = true;
      if (!drag.moved) return;
      var dt = dx / (ch.w - PAD.l - PAD.r) * (drag.v[1] - drag.v[0]);
      setView(drag.v[0] - dt, drag.v[1] - dt);
    });
    canvas.addEventListener('mousemove', function (e) {
      var p = pos(e);
      ch.hover = frameAt(tOf(ch, p[0]));
      drawChart(ch); tooltip(ch, p[0], p[1]);
    });
    canvas.addEventListener('mouseleave', function () { ch.hover = null; drawChart(ch); tooltip(ch, 0, 0); });
    canvas.addEventListener('dblclick', function () { setView(T[0], T[N - 1]); });
  }
  function setView(a, b) {
    var full0 = T[0], full1 = T[N - 1] > T[0] ? T[N - 1] : T[0] + 1, span = b - a;
    if (span >= full1 - full0) { a = full0; b = full1; }
    else if (a < full0) { a = full0; b = a + span; }
    else if (b > full1) { b = full1; a = b - span; }
    view = [a, b];
    charts.forEach(drawChart);
  }

  // ---- marks list ----
  function buildMarks() {
    var host = $('marks');
    if (!D.marks.length) { host.textContent = 'none'; return; }
    D.marks.slice().sort(function (a, b) { return a.t - b.t; }).forEach(function (m) {
      var b = document.createElement('button');
      b.className = m.kind;
      var v = m.value !== undefined ? ': ' + fmt(m.value, m.unit) : '';
      b.textContent = m.label + v + ' @ ' + fixed(m.t, 3) + ' s';
      b.addEventListener('click', function () {
        var k = frameAt(m.t);
        if (T[k] < view[0] || T[k] > view[1]) { var s = view[1] - view[0]; setView(T[k] - s / 2, T[k] + s / 2); }
        setCursor(k);
      });
      host.appendChild(b);
    });
  }

  // ---- cursor, play, keys ----
  function setCursor(k) {
    cur = Math.max(0, Math.min(N - 1, k | 0));
    if (String(cur) !== slider.value) slider.value = String(cur);
    drawTop(); drawReadout(); charts.forEach(drawChart);
  }
  slider.addEventListener('input', function () { setCursor(parseInt(slider.value, 10)); });
  var play = $('play'), last = null, clock = 0;
  function step(now) {
    if (!playing) return;
    if (last !== null) clock += (now - last) / 1000 * parseFloat($('speed').value);
    last = now;
    var k = frameAt(clock);
    if (k >= N - 1 || clock > T[N - 1]) { setCursor(N - 1); togglePlay(false); return; }
    if (k !== cur) setCursor(k);
    window.requestAnimationFrame(step);
  }
  function togglePlay(on) {
    playing = on === undefined ? !playing : on;
    play.textContent = playing ? 'Pause' : 'Play';
    if (playing) {
      if (cur >= N - 1) setCursor(0);
      clock = T[cur]; last = null; window.requestAnimationFrame(step);
    }
  }
  play.addEventListener('click', function () { togglePlay(); });
  document.addEventListener('keydown', function (e) {
    if (e.target === slider || e.target.tagName === 'SELECT') return; // the slider moves itself
    var n = e.shiftKey ? 10 : 1;
    if (e.key === 'ArrowRight') { setCursor(cur + n); e.preventDefault(); }
    else if (e.key === 'ArrowLeft') { setCursor(cur - n); e.preventDefault(); }
    else if (e.key === 'Home') { setCursor(0); e.preventDefault(); }
    else if (e.key === 'End') { setCursor(N - 1); e.preventDefault(); }
    else if (e.key === ' ' && e.target.tagName !== 'BUTTON') { togglePlay(); e.preventDefault(); }
  });
  window.addEventListener('resize', function () { drawTop(); charts.forEach(drawChart); });

  // ---- start ----
  buildTopLegend(); buildCharts(); buildMarks();
  $('decimation').textContent = D.decimated
    ? D.samples + ' samples shown as ' + N + ' frames: the curves draw each frame\u2019s min and max (spikes survive), the cursor shows the state at each frame\u2019s first sample.'
    : D.samples + ' samples, every sample shown.';
  var m = /t=([0-9.eE+-]+)/.exec(window.location.hash);
  setCursor(m ? frameAt(parseFloat(m[1])) : 0);

  // ---- self-test (read by the browser test) ----
  function canvasDigest(canvas) {
    var g = canvas.getContext('2d'), d = g.getImageData(0, 0, canvas.width, canvas.height).data;
    var h = 0, ink = 0;
    for (var i = 0; i < d.length; i += 4) {
      h = (h * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) % 1000000007;
      if (d[i] < 240 || d[i + 1] < 240 || d[i + 2] < 240) ink++;
    }
    return { hash: h, ink: ink };
  }
  if (/selftest/.test(window.location.hash)) {
    var r = { errors: errors };
    setCursor(0);
    var beforeText = $('readout').textContent, before = canvasDigest(top);
    slider.value = String(Math.floor(N * 0.55));
    slider.dispatchEvent(new Event('input'));
    var afterText = $('readout').textContent, after = canvasDigest(top);
    document.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight' }));
    r.frames = N;
    r.charts = charts.length;
    r.cursor = cur;
    r.arrow_moved = cur === Math.floor(N * 0.55) + 1 || N < 3;
    r.readout_changed = beforeText !== afterText;
    r.top_view_changed = before.hash !== after.hash;
    r.top_view_ink = after.ink;
    r.chart_ink = charts.length ? canvasDigest(charts[0].canvas).ink : 0;
    r.readout_before = beforeText;
    r.readout_after = afterText;
    r.ok = errors.length === 0 && r.readout_changed && r.top_view_changed && r.top_view_ink > 500 && r.chart_ink > 500 && r.arrow_moved;
    var pre = document.createElement('pre'); pre.id = 'selftest'; pre.textContent = JSON.stringify(r);
    document.body.appendChild(pre);
  }
})();
