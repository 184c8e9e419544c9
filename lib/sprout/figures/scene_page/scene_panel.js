// The 3-D page's title, controls, legend and waypoint tip (scene.js draws, this explains).
// window.sproutPanel(data, state, view) is called by scene.js once the scene is built.
(function () {
  'use strict';

  function zLine(path, fmt) {
    var e = path.evaluation;
    if (e.z === null) return 'Z = infinite (not feasible' + (e.violation ? ': ' + e.violation : '') + ')';
    var terms = e.terms.map(function (t, i) {
      return (t.weight === 1 ? '' : fmt(t.weight, 2) + '\u00b7') + 'Z' + (i + 1) + ' ' + t.name + ' ' + fmt(t.value, 1);
    });
    return 'Z = ' + fmt(e.z, 1) + ' = ' + terms.join(' + ');
  }

  function title(data, view) {
    var box = document.getElementById('title'), el = view.el, main = data.paths[0];
    box.appendChild(el('h1', {}, data.title));
    if (!main) {
      box.appendChild(el('div', {}, 'no path to show'));
      return;
    }
    box.appendChild(el('div', { 'class': 'z' }, zLine(main, view.fmt)));
    // A route has a symbol per threat: with hundreds, its start stands for it (the tip of the
    // path list has it whole).
    var route = main.route.length > 40 ? main.route.slice(0, 40) + '\u2026 (' + main.route.length + ' threats)' : main.route;
    var e = main.evaluation, notes = [main.label + ', route ' + (route || '(no threats)')];
    notes.push('max turn ' + view.fmt(e.max_yaw_deg) + '\u00b0, max pitch ' + view.fmt(e.max_pitch_deg) + '\u00b0');
    box.appendChild(el('div', {}, notes.join(' \u00b7 ')));
    if (main.broken_segments > 0) {
      box.appendChild(el('div', { 'class': 'bad' }, main.broken_segments + ' segment(s) break the turn or pitch limit (red)'));
    }
  }

  function swatch(el, colour, text, opacity) {
    var row = el('div', {}), s = el('span', { 'class': 'swatch' });
    s.style.background = colour;
    if (opacity) s.style.opacity = opacity;
    row.appendChild(s);
    row.appendChild(document.createTextNode(text));
    return row;
  }

  function checkbox(el, text, checked, onChange) {
    var label = el('label', {}), box = el('input', { type: 'checkbox' });
    box.checked = checked;
    box.addEventListener('change', function () { onChange(box.checked); });
    label.appendChild(box);
    label.appendChild(document.createTextNode(' ' + text));
    return label;
  }

  function pathList(panel, data, state, view) {
    var el = view.el;
    panel.appendChild(el('h2', {}, 'paths'));
    data.paths.forEach(function (p, i) {
      var z = p.evaluation.z === null ? 'infeasible' : 'Z ' + view.fmt(p.evaluation.z, 1);
      var text = p.label + ' \u2014 ' + z + (p.route ? ', route ' + p.route : '');
      var label = checkbox(el, text, p.visible, function (on) {
        p.visible = on;
        view.pathMesh(i).visible = on;
        view.render();
      });
      label.title = text;
      label.setAttribute('data-path', String(i));
      // The path's own colour, which "colour paths by: path" draws it in.
      var mark = el('span', { 'class': 'swatch' });
      mark.style.background = view.colours.palette[i % view.colours.palette.length];
      label.insertBefore(mark, label.childNodes[1]);
      panel.appendChild(label);
    });
    if (!data.paths.length) panel.appendChild(el('div', { 'class': 'note' }, 'none'));
  }

  function controls(panel, data, state, view) {
    var el = view.el;
    panel.appendChild(el('h2', {}, 'view'));
    var row = el('label', {}, 'vertical exaggeration '), value = el('span', {}, '1\u00d7');
    var range = el('input', { type: 'range', min: '1', max: '10', step: '0.5', value: '1', id: 'exaggeration' });
    range.addEventListener('input', function () {
      state.exaggeration = Number(range.value);
      value.textContent = range.value + '\u00d7';
      view.rebuild();
    });
    row.appendChild(range);
    row.appendChild(value);
    panel.appendChild(row);
    var colour = el('label', {}, 'colour paths by '), select = el('select', { id: 'colour-by' });
    [['cost', 'cost along the path'], ['path', 'path']].forEach(function (o) {
      select.appendChild(el('option', { value: o[0] }, o[1]));
    });
    select.value = state.colourBy;
    select.addEventListener('change', function () { state.colourBy = select.value; view.rebuild(); });
    colour.appendChild(select);
    panel.appendChild(colour);
    panel.appendChild(checkbox(el, 'danger zones', true, view.setDanger));
    if (data.terrain) panel.appendChild(checkbox(el, 'terrain', true, view.setTerrain));
  }

  function legend(panel, data, view) {
    var el = view.el, c = view.colours;
    panel.appendChild(el('h2', {}, 'legend'));
    var ramp = el('div', {}), bar = el('span', { 'class': 'ramp' });
    bar.style.background = 'linear-gradient(to right, ' + c.ramp[0] + ', ' + c.ramp[1] + ')';
    ramp.appendChild(document.createTextNode('threat level 0'));
    ramp.appendChild(bar);
    ramp.appendChild(document.createTextNode('1 (hard radius)'));
    panel.appendChild(ramp);
    panel.appendChild(swatch(el, c.broken, 'segment breaking the turn (' + data.limits.yaw_deg +
      '\u00b0) or pitch (' + data.limits.pitch_deg + '\u00b0) limit'));
    panel.appendChild(swatch(el, c.hard, 'threat: hard radius (collision)'));
    panel.appendChild(swatch(el, c.danger, 'threat: danger radius (pays threat cost)', 0.5));
    panel.appendChild(swatch(el, c.start, 'start'));
    panel.appendChild(swatch(el, c.target, 'target'));
    panel.appendChild(swatch(el, c.band, 'altitude band ' + data.altitude.min + '\u2013' + data.altitude.max +
      ' m' + (data.altitude.reference === 'terrain' ? ' above terrain' : '')));
    var t = data.terrain, note;
    if (t) {
      note = 'terrain: ' + t.source_cols + ' \u00d7 ' + t.source_rows + ' nodes, drawn from ' +
        t.xs.length + ' \u00d7 ' + t.ys.length + (t.stride > 1 ? ' (every ' + t.stride + 'th node)' : ' (all)');
    } else {
      note = 'no terrain (ground at z = 0)';
    }
    panel.appendChild(el('div', { 'class': 'note', id: 'terrain-note' }, note));
    panel.appendChild(el('div', { 'class': 'note' }, 'drag: orbit \u00b7 right-drag or shift-drag: pan \u00b7 wheel: zoom \u00b7 point at a waypoint for its figures'));
  }

  // The waypoint nearest the pointer on screen, among the shown paths, within 14 px.
  function nearest(data, state, view, mx, my) {
    var best = null, bestD = 14 * 14;
    data.paths.forEach(function (p, i) {
      if (!p.visible) return;
      p.points.forEach(function (q, j) {
        var s = view.screenOf(q[0], q[1], q[2] * state.exaggeration);
        var d = (s.x - mx) * (s.x - mx) + (s.y - my) * (s.y - my);
        if (s.depth < 1 && d < bestD) { bestD = d; best = { path: i, index: j }; }
      });
    });
    return best;
  }

  function tipText(data, hit, fmt) {
    var p = data.paths[hit.path], j = hit.index, q = p.points[j];
    return [p.label + ': waypoint ' + j + ' of ' + (p.points.length - 1),
      'x, y, z    ' + fmt(q[0]) + ', ' + fmt(q[1]) + ', ' + fmt(q[2]) + ' m',
      'above terrain  ' + fmt(p.agl[j]) + ' m',
      'threat clearance  ' + (p.clearance[j] === null ? 'no threat' : fmt(p.clearance[j]) + ' m to the nearest hard radius'),
      'threat level  ' + fmt(p.threat[j], 2),
      'turn  ' + fmt(p.yaw[j]) + '\u00b0 (limit ' + data.limits.yaw_deg + '\u00b0)',
      'pitch  ' + fmt(p.pitch[j]) + '\u00b0 (limit ' + data.limits.pitch_deg + '\u00b0)' +
        (p.bad[Math.min(j, p.bad.length - 1)] ? '  breaks a limit' : '')].join('\n');
  }

  function hover(data, state, view) {
    var tip = document.getElementById('tip'), canvas = document.getElementById('view'), last = null;
    canvas.addEventListener('mousemove', function (ev) {
      var hit = nearest(data, state, view, ev.clientX, ev.clientY);
      var key = hit ? hit.path + ':' + hit.index : null;
      if (key === last) return;
      last = key;
      tip.hidden = !hit;
      view.highlight(hit ? data.paths[hit.path].points[hit.index] : null);
      if (!hit) return;
      tip.textContent = tipText(data, hit, view.fmt);
      tip.style.left = Math.min(ev.clientX + 16, window.innerWidth - 360) + 'px';
      tip.style.top = Math.min(ev.clientY + 16, window.innerHeight - 150) + 'px';
    });
  }

  window.sproutPanel = function (data, state, view) {
    title(data, view);
    var panel = document.getElementById('panel');
    pathList(panel, data, state, view);
    controls(panel, data, state, view);
    legend(panel, data, view);
    hover(data, state, view);
  };
})();
