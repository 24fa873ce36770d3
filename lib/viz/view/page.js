// frames view: the replay of a record (lib/viz/record_view.hpp writes the data this reads from
// the element #stride-data). three.js r111 API (Debian's libjs-three): THREE global,
// BufferGeometry.setAttribute, *BufferGeometry primitives, THREE.OrbitControls from
// examples/js. No network: everything is in this page.
(function () {
  "use strict";
  const data = JSON.parse(document.getElementById("stride-data").textContent);

  function floats(b64) {
    const s = atob(b64);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
    return new Float32Array(bytes.buffer);
  }
  // The last entry of a time-sorted list with t <= time (binary search), or null.
  function latest(list, time) {
    let lo = 0, hi = list.length - 1, found = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (list[mid].t <= time + 1e-9) { found = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return found < 0 ? null : list[found];
  }
  // Turbo-like colour map for the elevation map layers, v in [0, 1].
  function colormap(v, out, i) {
    const stops = [[0.19, 0.07, 0.23], [0.16, 0.47, 0.93], [0.1, 0.85, 0.6], [0.65, 0.95, 0.2],
                   [0.98, 0.7, 0.15], [0.85, 0.2, 0.05]];
    if (!Number.isFinite(v)) { out[i] = out[i + 1] = out[i + 2] = 0.5; return; }  // no data
    const x = Math.min(Math.max(v, 0), 1) * (stops.length - 1);
    const k = Math.min(Math.floor(x), stops.length - 2), f = x - k;
    for (let c = 0; c < 3; ++c) out[i + c] = stops[k][c] * (1 - f) + stops[k + 1][c] * f;
  }

  const container = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setClearColor(0x20242a);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-2, -3, 6);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 200);
  camera.up.set(0, 0, 1);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  const layers = {};  // name -> Object3D, toggled by the check boxes
  function layer(name) {
    const g = new THREE.Group();
    scene.add(g);
    layers[name] = g;
    return g;
  }

  // Terrain: the heightfield of the Terrain frame (decimated nodes), shaded by height.
  if (data.terrain) {
    const tr = data.terrain, h = floats(tr.heights);
    const pos = new Float32Array(tr.nx * tr.ny * 3), col = new Float32Array(tr.nx * tr.ny * 3);
    let zmin = Infinity, zmax = -Infinity;
    for (let i = 0; i < h.length; ++i) { zmin = Math.min(zmin, h[i]); zmax = Math.max(zmax, h[i]); }
    for (let iy = 0; iy < tr.ny; ++iy) {
      for (let ix = 0; ix < tr.nx; ++ix) {
        const i = ix + tr.nx * iy;
        pos[3 * i] = tr.origin[0] + ix * tr.resolution;
        pos[3 * i + 1] = tr.origin[1] + iy * tr.resolution;
        pos[3 * i + 2] = h[i];
        const v = zmax > zmin ? (h[i] - zmin) / (zmax - zmin) : 0;
        const checker = ((Math.floor(pos[3 * i] * 2) + Math.floor(pos[3 * i + 1] * 2)) & 1) ? 0.04 : 0;
        col[3 * i] = 0.45 + 0.25 * v + checker;
        col[3 * i + 1] = 0.47 + 0.2 * v + checker;
        col[3 * i + 2] = 0.42 + 0.1 * v + checker;
      }
    }
    const index = [];
    for (let iy = 0; iy + 1 < tr.ny; ++iy) {
      for (let ix = 0; ix + 1 < tr.nx; ++ix) {
        const a = ix + tr.nx * iy, b = a + 1, c = a + tr.nx, d = c + 1;
        index.push(a, b, c, b, d, c);  // the diagonal from (ix + 1, iy) to (ix, iy + 1)
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    g.setAttribute("color", new THREE.BufferAttribute(col, 3));
    g.setIndex(index);
    g.computeVertexNormals();
    layer("terrain").add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({
      vertexColors: THREE.VertexColors, side: THREE.DoubleSide })));
  }

  // The robot: collision primitives of every link, moved by the sampled link poses.
  const robotGroup = layer("robot");
  const linkObjects = [];
  const robotMaterial = new THREE.MeshLambertMaterial({ color: 0xd03088 });
  const footMaterial = new THREE.MeshLambertMaterial({ color: 0xb02070 });
  if (data.robot) {
    for (let f = 0; f < data.robot.frames.length; ++f) {
      const o = new THREE.Group();
      o.matrixAutoUpdate = false;
      robotGroup.add(o);
      linkObjects.push(o);
    }
    for (const s of data.robot.shapes) {
      let geometry;
      if (s.type === "box") {
        geometry = new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]);
      } else if (s.type === "sphere") {
        geometry = new THREE.SphereBufferGeometry(s.size[0] / 2, 16, 12);
      } else {
        geometry = new THREE.CylinderBufferGeometry(s.size[0] / 2, s.size[0] / 2, s.size[2], 16);
        geometry.rotateX(Math.PI / 2);  // three's cylinders run along y, URDF's along z
      }
      const mesh = new THREE.Mesh(geometry, s.type === "sphere" ? footMaterial : robotMaterial);
      mesh.position.set(s.pose[0], s.pose[1], s.pose[2]);
      mesh.quaternion.set(s.pose[3], s.pose[4], s.pose[5], s.pose[6]);
      linkObjects[s.frame].add(mesh);
    }
  }
  const poses = data.robot ? floats(data.robot.poses) : new Float32Array(0);
  const bases = data.robot ? floats(data.robot.base) : new Float32Array(0);

  function lineObject(group, color) {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(0), 3));
    const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
    line.frustumCulled = false;
    group.add(line);
    return line;
  }
  function setLine(line, points, closed) {
    const n = points ? points.length / 3 : 0;
    const p = new Float32Array((closed && n > 0 ? n + 1 : n) * 3);
    if (n) p.set(points);
    if (closed && n > 0) p.set(points.slice(0, 3), 3 * n);
    line.geometry.setAttribute("position", new THREE.BufferAttribute(p, 3));
    line.geometry.setDrawRange(0, p.length / 3);
  }
  const pool = (group, n, make) => Array.from({ length: n }, () => { const o = make(); group.add(o); return o; });

  const footholdGroup = layer("footholds");
  const footholdSpheres = pool(footholdGroup, 16, () => new THREE.Mesh(
    new THREE.SphereBufferGeometry(0.025, 12, 8), new THREE.MeshLambertMaterial({ color: 0x20d040 })));
  const nominalSpheres = pool(footholdGroup, 16, () => new THREE.Mesh(
    new THREE.SphereBufferGeometry(0.015, 10, 6), new THREE.MeshLambertMaterial({ color: 0x909090 })));
  const swingGroup = layer("swing");
  const swingLines = pool(swingGroup, 8, () => lineObject(swingGroup, 0xff9a00));
  const planGroup = layer("com_plan");
  const comLine = lineObject(planGroup, 0x3366ff);
  const zmpLine = lineObject(planGroup, 0xff2020);
  const supportGroup = layer("support");
  const supportLine = lineObject(supportGroup, 0xffe020);

  // Elevation maps: a surface per kept map, coloured by the chosen layer.
  const mapGroup = layer("elevation_map");
  const mapMesh = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshLambertMaterial({
    vertexColors: THREE.VertexColors, side: THREE.DoubleSide, transparent: true, opacity: 0.85 }));
  mapMesh.frustumCulled = false;
  mapGroup.add(mapMesh);
  const layerNames = [];
  for (const m of data.maps) for (const n of Object.keys(m.layers)) if (!layerNames.includes(n)) layerNames.push(n);
  layerNames.sort();
  const picker = document.getElementById("layer");
  for (const n of layerNames) {
    const o = document.createElement("option");
    o.value = o.textContent = n;
    picker.appendChild(o);
  }
  if (layerNames.includes("score")) picker.value = "score";
  let shownMap = null, shownLayer = null;
  function showMap(m) {
    if (m === shownMap && picker.value === shownLayer) return;
    shownMap = m;
    shownLayer = picker.value;
    if (!m) { mapMesh.visible = false; return; }
    mapMesh.visible = true;
    if (!m.decoded) {
      m.decoded = {};
      for (const n of Object.keys(m.layers)) m.decoded[n] = floats(m.layers[n]);
    }
    const z = m.decoded.elevation_inpainted || m.decoded.elevation;
    const value = m.decoded[shownLayer] || z;
    let lo = Infinity, hi = -Infinity;
    for (const v of value) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    const n = m.nx * m.ny, pos = new Float32Array(3 * n), col = new Float32Array(3 * n);
    for (let iy = 0; iy < m.ny; ++iy) {
      for (let ix = 0; ix < m.nx; ++ix) {
        const i = ix + m.nx * iy;
        pos[3 * i] = m.origin[0] + (ix + 0.5) * m.resolution;
        pos[3 * i + 1] = m.origin[1] + (iy + 0.5) * m.resolution;
        pos[3 * i + 2] = Number.isFinite(z[i]) ? z[i] + 0.005 : 0;
        colormap(hi > lo ? (value[i] - lo) / (hi - lo) : 0.5, col, 3 * i);
      }
    }
    const index = [];
    for (let iy = 0; iy + 1 < m.ny; ++iy) {
      for (let ix = 0; ix + 1 < m.nx; ++ix) {
        const a = ix + m.nx * iy, b = a + 1, c = a + m.nx, d = c + 1;
        if ([a, b, c, d].every((k) => Number.isFinite(z[k]))) index.push(a, b, c, b, d, c);
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    g.setAttribute("color", new THREE.BufferAttribute(col, 3));
    g.setIndex(index);
    g.computeVertexNormals();
    mapMesh.geometry.dispose();
    mapMesh.geometry = g;
    document.getElementById("range").textContent =
      Number.isFinite(lo) ? `${lo.toPrecision(3)} .. ${hi.toPrecision(3)}` : "";
  }
  picker.addEventListener("change", () => { showMap(shownMap); render(); });

  // The time line: the robot's samples.
  const times = data.robot ? data.robot.t : [];
  const slider = document.getElementById("slider");
  slider.max = Math.max(times.length - 1, 0);
  let current = 0;
  let lastBase = null;
  function setSample(k) {
    current = Math.min(Math.max(k, 0), Math.max(times.length - 1, 0));
    const t = times.length ? times[current] : 0;
    slider.value = current;
    document.getElementById("clock").textContent = `t = ${t.toFixed(3)} s`;
    const nf = linkObjects.length;
    const m = new THREE.Matrix4(), q = new THREE.Quaternion(), p = new THREE.Vector3();
    const one = new THREE.Vector3(1, 1, 1);
    for (let f = 0; f < nf; ++f) {
      const o = 7 * (current * nf + f);
      p.set(poses[o], poses[o + 1], poses[o + 2]);
      q.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
      linkObjects[f].matrix.copy(m.compose(p, q, one));
      linkObjects[f].matrixWorldNeedsUpdate = true;
    }
    if (bases.length) {
      const base = new THREE.Vector3(bases[3 * current], bases[3 * current + 1], bases[3 * current + 2]);
      if (document.getElementById("follow").checked && lastBase) {
        const d = base.clone().sub(lastBase);
        camera.position.add(d);
        controls.target.add(d);
      }
      lastBase = base;
    }
    const fh = latest(data.footholds, t);
    footholdSpheres.forEach((s, i) => {
      s.visible = !!fh && i < fh.optimized.length / 3;
      if (s.visible) s.position.fromArray(fh.optimized, 3 * i);
    });
    nominalSpheres.forEach((s, i) => {
      s.visible = !!fh && i < fh.nominal.length / 3;
      if (s.visible) s.position.fromArray(fh.nominal, 3 * i);
    });
    const sw = latest(data.swing, t);
    swingLines.forEach((l, i) => {
      l.visible = !!sw && i < sw.paths.length;
      if (l.visible) setLine(l, sw.paths[i], false);
    });
    const plan = latest(data.plans, t);
    setLine(comLine, plan ? plan.com : null, false);
    setLine(zmpLine, plan ? plan.zmp : null, false);
    const support = latest(data.support, t);
    setLine(supportLine, support ? support.v : null, true);
    showMap(latest(data.maps, t));
    render();
  }
  function render() {
    controls.update();
    renderer.render(scene, camera);
  }
  function resize() {
    const w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    render();
  }

  for (const name of Object.keys(layers)) {
    const box = document.getElementById("show-" + name);
    if (!box) continue;
    box.addEventListener("change", () => { layers[name].visible = box.checked; render(); });
  }
  slider.addEventListener("input", () => setSample(parseInt(slider.value, 10)));
  let playing = false, lastFrame = 0, playTime = 0;
  const play = document.getElementById("play");
  play.addEventListener("click", () => {
    playing = !playing;
    play.textContent = playing ? "pause" : "play";
    if (playing) {
      if (current >= times.length - 1) setSample(0);
      playTime = times.length ? times[current] : 0;
      lastFrame = performance.now();
      requestAnimationFrame(step);
    }
  });
  function step(now) {
    if (!playing) return;
    playTime += (now - lastFrame) / 1000 * parseFloat(document.getElementById("speed").value);
    lastFrame = now;
    let k = current;
    while (k + 1 < times.length && times[k + 1] <= playTime) ++k;
    setSample(k);
    if (k >= times.length - 1) { playing = false; play.textContent = "play"; return; }
    requestAnimationFrame(step);
  }
  controls.addEventListener("change", () => renderer.render(scene, camera));
  window.addEventListener("resize", resize);

  // Start: behind and to the left of the robot, looking at its base.
  const b0 = bases.length ? new THREE.Vector3(bases[0], bases[1], bases[2]) : new THREE.Vector3();
  camera.position.set(b0.x - 1.6, b0.y - 2.2, b0.z + 1.1);
  controls.target.copy(b0);
  resize();
  setSample(0);

  // For scripts and tests: the sample times, moving to a time, where a world point is drawn.
  window.strideView = {
    times,
    setTime(t) {
      let k = 0;
      while (k + 1 < times.length && times[k + 1] <= t + 1e-9) ++k;
      setSample(k);
      return times[k];
    },
    project(x, y, z) {
      const v = new THREE.Vector3(x, y, z).project(camera);
      const r = renderer.domElement.getBoundingClientRect();
      return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height];
    },
    base(k) { return [bases[3 * k], bases[3 * k + 1], bases[3 * k + 2]]; },
    ready: true,
  };
})();
