// sprout's 3-D view of a plan (figures/scene_html.cpp): reads the scene JSON that sprout wrote
// into the page, builds it with three.js (r111, a classic script: pages opened from file:// load
// no modules) and draws on demand. Every number shown comes from sprout's cost model
// (figures/scene_paths.cpp); this script only draws. When the first frame is drawn it publishes
// what it drew in window.sproutScene and in #sprout-stats (the browser test reads them).
(function () {
  'use strict';
  var started = performance.now();  // the scene's build starts: three.js is parsed by now
  var data = JSON.parse(document.getElementById('sprout-scene').textContent);
  // Where the time goes, phase by phase, in ms (published with the rest).
  var phases = {}, lapped = started;
  function lap(name) {
    var now = performance.now();
    phases[name] = now - lapped;
    lapped = now;
  }
  lap('data');
  var stats = { ready: false };
  window.sproutScene = stats;

  var BACKGROUND = 0xf4f6f8;
  var HARD = 0x8e1b1b, DANGER = 0xf4a582, BROKEN = 0xff1010, START = 0x1a9850, TARGET = 0x3f37c9;
  var BAND = 0x2b6cb0;
  var RAMP_LOW = new THREE.Color(0x1f78b4), RAMP_HIGH = new THREE.Color(0xffa000);
  var PALETTE = [0x1f77b4, 0x9467bd, 0x2ca02c, 0x8c564b, 0x17becf, 0xe377c2, 0x7f7f7f, 0xbcbd22];
  var TUBE_SIDES = 8;
  // page.html?view=WxH draws a fixed W x H view at the top left instead of filling the window:
  // a figure of a known size, and a view that stays put while a headless browser resizes its
  // window for a screenshot (the browser test reads the screenshot where the page says).
  var fixedView = /[?&]view=(\d+)x(\d+)/.exec(window.location.search);
  function viewSize() {
    if (fixedView) return { w: Number(fixedView[1]), h: Number(fixedView[2]) };
    return { w: window.innerWidth, h: window.innerHeight };
  }

  // A benchmark's paths are told apart by colour first; a plan's path by what it costs.
  var bench = data.paths.some(function (p) { return p.role === 'seeder'; });
  var state = { exaggeration: 1, colourBy: bench ? 'path' : 'cost' };
  var renderer, camera, controls, scene, world, pathGroup, markerGroup, highlight;
  var built = { exaggeration: 1, terrainTriangles: 0, threatMeshes: 0, threatTriangles: 0, tubeTriangles: 0 };
  var extent = boundsExtent();
  var tubeRadius = extent.diagonal * 0.004;

  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function fmt(v, digits) {
    return v === null || v === undefined ? 'none' : Number(v).toFixed(digits === undefined ? 1 : digits);
  }
  function hex(c) { return '#' + new THREE.Color(c).getHexString(); }

  function boundsExtent() {
    var min = data.bounds.min.slice(), max = data.bounds.max.slice();
    if (data.terrain) {
      var t = data.terrain;
      min[0] = Math.min(min[0], t.xs[0]); max[0] = Math.max(max[0], t.xs[t.xs.length - 1]);
      min[1] = Math.min(min[1], t.ys[0]); max[1] = Math.max(max[1], t.ys[t.ys.length - 1]);
      min[2] = Math.min(min[2], t.min); max[2] = Math.max(max[2], t.max);
    }
    var d = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
    return { min: min, max: max, diagonal: Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) || 1 };
  }

  // Terrain heights coloured from lowland green to rock and snow, shaded by the sun.
  function terrainColour(f, out) {
    var stops = [[0, 0x4f7f3a], [0.4, 0x9aa55b], [0.7, 0xb8976a], [0.9, 0x8a7560], [1, 0xe9e5de]];
    for (var i = 1; i < stops.length; ++i) {
      if (f <= stops[i][0] || i === stops.length - 1) {
        var a = new THREE.Color(stops[i - 1][1]), b = new THREE.Color(stops[i][1]);
        var s = (f - stops[i - 1][0]) / (stops[i][0] - stops[i - 1][0]);
        return out.copy(a).lerp(b, Math.max(0, Math.min(1, s)));
      }
    }
    return out;
  }

  function terrainMesh(t, lift, material) {
    var rows = t.ys.length, cols = t.xs.length;
    var positions = new Float32Array(rows * cols * 3), colours = new Float32Array(rows * cols * 3);
    var c = new THREE.Color(), span = (t.max - t.min) || 1;
    for (var r = 0; r < rows; ++r) {
      for (var k = 0; k < cols; ++k) {
        var i = r * cols + k, h = t.heights[i];
        positions[3 * i] = t.xs[k]; positions[3 * i + 1] = t.ys[r]; positions[3 * i + 2] = h + lift;
        terrainColour((h - t.min) / span, c);
        colours[3 * i] = c.r; colours[3 * i + 1] = c.g; colours[3 * i + 2] = c.b;
      }
    }
    var count = (rows - 1) * (cols - 1) * 6;
    var index = rows * cols > 65535 ? new Uint32Array(count) : new Uint16Array(count), n = 0;
    for (r = 0; r + 1 < rows; ++r) {
      for (k = 0; k + 1 < cols; ++k) {
        var a = r * cols + k, b = a + 1, d = a + cols, e = d + 1;
        index[n++] = a; index[n++] = b; index[n++] = e;
        index[n++] = a; index[n++] = e; index[n++] = d;
      }
    }
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    g.setIndex(new THREE.BufferAttribute(index, 1));
    g.computeVertexNormals();
    return { mesh: new THREE.Mesh(g, material), triangles: count / 3 };
  }

  // The band's floor and ceiling as outlines (a filled plane would hide what is under it):
  // rectangles over the box for an absolute band, the terrain's edge profile lifted for a band
  // measured above the terrain.
  function bandOutlines() {
    var group = new THREE.Group(), mat = new THREE.LineBasicMaterial({ color: BAND });
    var b = data.bounds, t = data.terrain;
    [data.altitude.min, data.altitude.max].forEach(function (h) {
      var pts = [];
      if (data.altitude.reference === 'terrain' && t) {
        var rows = t.ys.length, cols = t.xs.length, at = function (r, k) {
          return new THREE.Vector3(t.xs[k], t.ys[r], t.heights[r * cols + k] + h);
        };
        for (var k = 0; k < cols; ++k) pts.push(at(0, k));
        for (var r = 0; r < rows; ++r) pts.push(at(r, cols - 1));
        for (k = cols - 1; k >= 0; --k) pts.push(at(rows - 1, k));
        for (r = rows - 1; r >= 0; --r) pts.push(at(r, 0));
      } else {
        [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]].forEach(function (c) {
          pts.push(new THREE.Vector3(c[0] ? b.max[0] : b.min[0], c[1] ? b.max[1] : b.min[1], h));
        });
      }
      group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), mat));
    });
    if (data.altitude.reference !== 'terrain') {
      var v = [];
      [[0, 0], [1, 0], [1, 1], [0, 1]].forEach(function (c) {
        var x = c[0] ? b.max[0] : b.min[0], y = c[1] ? b.max[1] : b.min[1];
        v.push(new THREE.Vector3(x, y, data.altitude.min), new THREE.Vector3(x, y, data.altitude.max));
      });
      group.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(v), mat));
    }
    return group;
  }

  // One shared geometry per shape, scaled per threat: hundreds of threats cost draw calls only.
  function threatMeshes() {
    var many = data.threats.length > 50;
    var sphere = new THREE.SphereBufferGeometry(1, many ? 16 : 32, many ? 10 : 16);
    var cylinder = new THREE.CylinderBufferGeometry(1, 1, 1, many ? 16 : 32, 1, false);
    cylinder.rotateX(Math.PI / 2);  // three's cylinders stand along y; sprout's along z
    var hard = new THREE.MeshLambertMaterial({ color: HARD });
    var danger = new THREE.MeshLambertMaterial({ color: DANGER, transparent: true, opacity: 0.22,
      depthWrite: false });
    var solid = new THREE.Group(), zones = new THREE.Group(), counts = { sphere: 0, cylinder: 0 };
    function triangles(g) { return g.index.count / 3; }
    data.threats.forEach(function (t) {
      counts[t.shape]++;
      [[t.hard, hard, solid], [t.danger, danger, zones]].forEach(function (m) {
        var g = t.shape === 'sphere' ? sphere : cylinder, mesh = new THREE.Mesh(g, m[1]);
        if (t.shape === 'sphere') {
          mesh.position.set(t.center[0], t.center[1], t.center[2]);
          mesh.scale.set(m[0], m[0], m[0]);
        } else {
          mesh.position.set(t.center[0], t.center[1], (t.z[0] + t.z[1]) / 2);
          // The danger zone a hair taller: coplanar caps would flicker (z-fighting).
          mesh.scale.set(m[0], m[0], (t.z[1] - t.z[0]) * (m[1] === danger ? 1.002 : 1));
        }
        m[2].add(mesh);
        built.threatMeshes++;
        built.threatTriangles += triangles(g);
      });
    });
    return { solid: solid, zones: zones, counts: counts };
  }

  function pathColour(path, index, j) {
    if (state.colourBy === 'path') return new THREE.Color(PALETTE[index % PALETTE.length]);
    return RAMP_LOW.clone().lerp(RAMP_HIGH, path.threat[j]);
  }

  // A tube along the waypoints with one ring per waypoint, framed by parallel transport so that
  // it does not twist; each segment has its own rings so that a segment breaking the turn or
  // pitch limit is red from end to end.
  function tube(path, index, radius) {
    var ex = state.exaggeration, n = path.points.length, P = [], T = [], N = [], B = [];
    for (var j = 0; j < n; ++j) P.push(new THREE.Vector3(path.points[j][0], path.points[j][1], path.points[j][2] * ex));
    for (j = 0; j < n; ++j) {
      var t = P[Math.min(j + 1, n - 1)].clone().sub(P[Math.max(j - 1, 0)]);
      if (t.lengthSq() === 0) t.set(1, 0, 0);
      T.push(t.normalize());
    }
    var nrm = Math.abs(T[0].z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
    for (j = 0; j < n; ++j) {
      nrm = nrm.clone().sub(T[j].clone().multiplyScalar(nrm.dot(T[j])));
      if (nrm.lengthSq() < 1e-12) nrm = new THREE.Vector3(0, 0, 1).cross(T[j]);
      N.push(nrm.normalize());
      B.push(T[j].clone().cross(nrm));
    }
    var segs = n - 1, per = 2 * TUBE_SIDES;
    var pos = new Float32Array(segs * per * 3), nor = new Float32Array(segs * per * 3);
    var col = new Float32Array(segs * per * 3), idx = [], red = new THREE.Color(BROKEN);
    for (var s = 0; s < segs; ++s) {
      for (var end = 0; end < 2; ++end) {
        var w = s + end, c = path.bad[s] ? red : pathColour(path, index, w);
        for (var k = 0; k < TUBE_SIDES; ++k) {
          var a = 2 * Math.PI * k / TUBE_SIDES;
          var dir = N[w].clone().multiplyScalar(Math.cos(a)).add(B[w].clone().multiplyScalar(Math.sin(a)));
          var v = (s * per + end * TUBE_SIDES + k) * 3;
          pos[v] = P[w].x + radius * dir.x; pos[v + 1] = P[w].y + radius * dir.y; pos[v + 2] = P[w].z + radius * dir.z;
          nor[v] = dir.x; nor[v + 1] = dir.y; nor[v + 2] = dir.z;
          col[v] = c.r; col[v + 1] = c.g; col[v + 2] = c.b;
        }
      }
      for (k = 0; k < TUBE_SIDES; ++k) {
        var a0 = s * per + k, a1 = s * per + (k + 1) % TUBE_SIDES;
        idx.push(a0, a1, a1 + TUBE_SIDES, a0, a1 + TUBE_SIDES, a0 + TUBE_SIDES);
      }
    }
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setAttribute('normal', new THREE.BufferAttribute(nor, 3));
    g.setAttribute('color', new THREE.BufferAttribute(col, 3));
    g.setIndex(idx);
    built.tubeTriangles += idx.length / 3;
    return new THREE.Mesh(g, new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors }));
  }

  // Paths and endpoints are built in exaggerated coordinates (a scaled tube would flatten);
  // terrain, band and threats sit in `world`, scaled in z.
  function rebuildPaths() {
    var ex = state.exaggeration;
    if (controls && ex !== built.exaggeration) {
      // Keep looking at the middle of the box as it stretches.
      var rise = (extent.min[2] + extent.max[2]) / 2 * (ex - built.exaggeration);
      controls.target.z += rise;
      camera.position.z += rise;
      controls.update();
    }
    built.exaggeration = ex;
    world.scale.set(1, 1, ex);
    [pathGroup, markerGroup].forEach(function (g) {
      while (g.children.length) {
        var m = g.children.pop();
        m.geometry.dispose();
        m.material.dispose();
      }
    });
    built.tubeTriangles = 0;
    data.paths.forEach(function (p, i) {
      var mesh = tube(p, i, tubeRadius * (i === 0 ? 1 : 0.7));
      mesh.visible = p.visible;
      mesh.userData.path = i;
      pathGroup.add(mesh);
    });
    var r = tubeRadius * 3;
    [[data.start, START], [data.target, TARGET]].forEach(function (e) {
      var m = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 24, 16), new THREE.MeshLambertMaterial({ color: e[1] }));
      m.position.set(e[0][0], e[0][1], e[0][2] * ex);
      markerGroup.add(m);
    });
  }

  function render() { renderer.render(scene, camera); }

  function buildScene() {
    var canvas = document.getElementById('view');
    renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    var view = viewSize();
    if (fixedView) {
      canvas.style.width = view.w + 'px';
      canvas.style.height = view.h + 'px';
    }
    renderer.setSize(view.w, view.h, false);
    renderer.setClearColor(BACKGROUND, 1);
    scene = new THREE.Scene();
    world = new THREE.Group();
    pathGroup = new THREE.Group();
    markerGroup = new THREE.Group();
    scene.add(world, pathGroup, markerGroup);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 0.75));
    var sun = new THREE.DirectionalLight(0xffffff, 0.55);
    sun.position.set(-0.5, -0.8, 1.2);
    scene.add(sun);

    var e = extent, size = Math.max(e.max[0] - e.min[0], e.max[1] - e.min[1], e.max[2] - e.min[2]);
    camera = new THREE.PerspectiveCamera(40, view.w / view.h, size / 500, size * 20);
    camera.up.set(0, 0, 1);
    var centre = new THREE.Vector3((e.min[0] + e.max[0]) / 2, (e.min[1] + e.max[1]) / 2, (e.min[2] + e.max[2]) / 2);
    camera.position.copy(centre).add(new THREE.Vector3(-0.25 * size, -1.25 * size, 0.95 * size));
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.screenSpacePanning = true;
    controls.update();
    controls.addEventListener('change', render);

    lap('renderer');
    if (data.terrain) {
      var mat = new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors, side: THREE.DoubleSide });
      var t = terrainMesh(data.terrain, 0, mat);
      world.add(t.mesh);
      built.terrain = t.mesh;
      built.terrainTriangles = t.triangles;
    }
    lap('terrain');
    world.add(bandOutlines());
    var threats = threatMeshes();
    lap('threats');
    world.add(threats.solid, threats.zones);
    built.zones = threats.zones;
    built.counts = threats.counts;
    highlight = new THREE.Mesh(new THREE.SphereBufferGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ color: 0x000000 }));
    highlight.visible = false;
    scene.add(highlight);
    rebuildPaths();
    lap('paths');
    window.addEventListener('resize', function () {
      fitView();
      render();
      if (stats.ready) publish();  // where things are on screen has changed
    });
  }

  // The scene's centre is drawn in the middle of what the panel leaves free, left of it.
  function fitView() {
    var now = viewSize(), panel = document.getElementById('panel');
    var shift = panel && panel.offsetWidth ? Math.min(panel.offsetWidth + 20, now.w / 2) / 2 : 0;
    renderer.setSize(now.w, now.h, false);
    camera.aspect = now.w / now.h;
    camera.setViewOffset(now.w, now.h, shift, 0, now.w, now.h);
  }

  function screenOf(x, y, z) {
    var v = new THREE.Vector3(x, y, z).project(camera);
    var view = viewSize();
    return { x: (v.x + 1) / 2 * view.w, y: (1 - v.y) / 2 * view.h, depth: v.z };
  }

  // The colour drawn at a CSS pixel of the canvas, read back from WebGL.
  function pixelAt(p) {
    var gl = renderer.getContext(), ratio = renderer.getPixelRatio(), out = new Uint8Array(4);
    // The pixel whose square holds the point; WebGL counts rows from the bottom.
    var x = Math.floor(p.x * ratio), y = Math.floor(viewSize().h * ratio) - 1 - Math.floor(p.y * ratio);
    gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return [out[0], out[1], out[2], out[3]];
  }

  // Whether a mesh (terrain, a threat, even a translucent zone, or a tube) lies between the eye
  // and the point, more than `margin` in front of it.
  function occluded(p, margin) {
    var eye = camera.position, dir = p.clone().sub(eye), far = dir.length();
    var ray = new THREE.Raycaster(eye, dir.normalize(), 0, far - margin);
    var targets = [pathGroup];
    world.children.forEach(function (c) { if (c.type !== 'Group' || c.children[0] instanceof THREE.Mesh) targets.push(c); });
    return ray.intersectObjects(targets, true).some(function (hit) { return hit.object.visible; });
  }

  // Where a point is drawn, the colour read back there, whether something hides it, and the
  // colour of what is drawn at it (a marker's material; null for a path, whose colour varies).
  function probe(name, point, colour) {
    var ex = state.exaggeration, s = screenOf(point[0], point[1], point[2] * ex), c = null;
    if (colour !== null) {
      var k = new THREE.Color(colour);
      c = [Math.round(k.r * 255), Math.round(k.g * 255), Math.round(k.b * 255)];
    }
    var hidden = occluded(new THREE.Vector3(point[0], point[1], point[2] * ex), tubeRadius * 4);
    return { name: name, x: s.x, y: s.y, rgba: pixelAt(s), colour: c, occluded: hidden };
  }

  function publish() {
    var info = renderer.info.render, main = data.paths[0];
    stats.threats = data.threats.length;
    stats.spheres = built.counts.sphere;
    stats.cylinders = built.counts.cylinder;
    stats.threat_meshes = built.threatMeshes;
    stats.paths = data.paths.length;
    stats.visible_paths = data.paths.filter(function (p) { return p.visible; }).length;
    stats.tubes = pathGroup.children.length;
    stats.waypoints = data.paths.reduce(function (n, p) { return n + p.points.length; }, 0);
    stats.terrain_triangles = built.terrainTriangles;
    stats.terrain_grid = data.terrain ? [data.terrain.ys.length, data.terrain.xs.length] : null;
    stats.built_triangles = built.terrainTriangles + built.threatTriangles + built.tubeTriangles;
    stats.drawn_triangles = info.triangles;
    stats.draw_calls = info.calls;
    var bg = new THREE.Color(BACKGROUND);
    stats.background = [Math.round(bg.r * 255), Math.round(bg.g * 255), Math.round(bg.b * 255)];
    var view = viewSize();
    stats.viewport = [view.w, view.h];
    stats.probes = [probe('start', data.start, START), probe('target', data.target, TARGET)];
    if (main) stats.probes.push(probe('path', main.points[Math.floor(main.points.length / 2)], null));
    stats.phases_ms = phases;
    stats.ready = true;
    document.getElementById('sprout-stats').textContent = JSON.stringify(stats);
    document.documentElement.setAttribute('data-ready', '1');
  }

  try {
    buildScene();
    window.sproutPanel(data, state, {
      rebuild: function () { rebuildPaths(); render(); },
      render: render,
      setDanger: function (on) { built.zones.visible = on; render(); },
      setTerrain: function (on) { if (built.terrain) built.terrain.visible = on; render(); },
      pathMesh: function (i) { return pathGroup.children[i]; },
      screenOf: screenOf,
      highlight: function (p) {
        highlight.visible = !!p;
        if (p) {
          highlight.position.set(p[0], p[1], p[2] * state.exaggeration);
          highlight.scale.setScalar(tubeRadius * 1.8);
        }
        render();
      },
      colours: { ramp: [hex(RAMP_LOW), hex(RAMP_HIGH)], broken: hex(BROKEN), hard: hex(HARD),
        danger: hex(DANGER), start: hex(START), target: hex(TARGET), band: hex(BAND),
        palette: PALETTE.map(hex) },
      el: el, fmt: fmt
    });
    lap('panel');
    fitView();
    render();
    // What a reader waits for: the first frame drawn (the probes publish() adds are the test's).
    lap('first_frame');
    stats.build_ms = performance.now() - started;
    stats.ready_ms = performance.now();  // since navigation started
    publish();
  } catch (err) {
    stats.error = String(err && err.message || err);
    document.getElementById('sprout-stats').textContent = JSON.stringify(stats);
    document.documentElement.setAttribute('data-ready', 'error');
    document.body.appendChild(el('div', { id: 'error' }, 'The scene could not be drawn: ' + stats.error));
  }
})();
