// The replay page of one tethersim run: a three.js scene (world frame, z up)
// driven by the packed time series, dygraphs plots with a cursor, and the
// controls. It knows nothing of the physics: it draws what the run recorded.
(function () {
  'use strict';
  const run = JSON.parse(document.getElementById('run-data').textContent);
  const scene = run.scene;

  // The block's shape in its body frame (origin at the centre of mass): a box,
  // a cylinder along its body axis, or the triangles of a mesh's convex parts
  // (scene.json's block.parts; older runs have only block.size_m: a box).
  function blockGeometry(b) {
    const size = b.size_m;
    if (b.shape === 'cylinder') {
      const axis = b.cylinder_axis || 'z';
      const length = size[{ x: 0, y: 1, z: 2 }[axis]];
      const g = new THREE.CylinderBufferGeometry(b.radius_m, b.radius_m, length, 48);   // along three's y
      if (axis === 'z') g.rotateX(Math.PI / 2);
      if (axis === 'x') g.rotateZ(Math.PI / 2);
      return g;
    }
    if (b.shape === 'mesh' && b.parts) {
      const xyz = [];
      for (const part of b.parts)
        for (const t of part.triangles)
          for (const k of t) xyz.push(part.vertices_m[k][0], part.vertices_m[k][1], part.vertices_m[k][2]);
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(xyz, 3));
      g.computeVertexNormals();
      return g;
    }
    return new THREE.BoxBufferGeometry(size[0], size[1], size[2]);
  }

  // --- data: row-major Float32Array frames x columns ----------------------
  function decode(b64) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Float32Array(bytes.buffer);
  }
  const nFrames = run.frames;
  const series = decode(run.series);
  const nCols = run.columns.length;
  const colIndex = {};
  run.columns.forEach((c, i) => { colIndex[c] = i; });
  const has = (name) => name in colIndex;
  const val = (f, name) => series[f * nCols + colIndex[name]];
  const links = run.links ? decode(run.links) : null;
  const nLinkCols = run.link_columns ? run.link_columns.length : 0;
  const linkIndex = {};
  (run.link_columns || []).forEach((c, i) => { linkIndex[c] = i; });
  const times = new Float64Array(nFrames);
  for (let f = 0; f < nFrames; ++f) times[f] = val(f, 'time_s');

  const notices = [];
  if (!links) notices.push('This run has no link positions (run it with --set output.tether_links=true): tethers are drawn as straight lines between their ends.');
  if (!run.complete) notices.push('The run stopped early: ' + run.failure);

  // --- block pose: the quaternion columns when present, else the tilt about +y
  const useQuat = has('block_qw') && has('block_qx') && has('block_qy') && has('block_qz');
  function blockQuat(f, q) {
    if (useQuat) return q.set(val(f, 'block_qx'), val(f, 'block_qy'), val(f, 'block_qz'), val(f, 'block_qw')).normalize();
    const a = val(f, 'block_angle_rad');
    return q.set(0, Math.sin(a / 2), 0, Math.cos(a / 2));
  }
  // The tilt about world +y of a block orientation, as block_angle_rad.
  function tiltAboutY(q) {
    const r20 = 2 * (q.x * q.z - q.w * q.y), r00 = 1 - 2 * (q.y * q.y + q.z * q.z);
    return Math.atan2(-r20, r00);
  }

  // --- three.js scene --------------------------------------------------------
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xdfe6ee);
  view.insertBefore(renderer.domElement, view.firstChild);
  const world = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  controls.addEventListener('change', () => { dirty = true; });

  world.add(new THREE.HemisphereLight(0xffffff, 0x888877, 0.85));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-1.5, -2.5, 4);
  world.add(sun);

  const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(6, 6), new THREE.MeshLambertMaterial({ color: 0xc9c4b8 }));
  ground.name = 'ground';
  world.add(ground);
  const grid = new THREE.GridHelper(6, 60, 0x8a8578, 0xaaa597);
  grid.rotation.x = Math.PI / 2;   // GridHelper lies in x-z; the ground is x-y
  grid.position.z = 0.0005;
  world.add(grid);
  const axes = new THREE.AxesHelper(0.2);
  axes.position.z = 0.001;
  world.add(axes);

  const blockColor = new THREE.Color(0xe07a10);
  const block = new THREE.Mesh(blockGeometry(scene.block), new THREE.MeshLambertMaterial({ color: blockColor }));
  block.name = 'block';
  // Edges where faces meet at more than 20 degrees: a box's, a mesh's, a cylinder's rims.
  block.add(new THREE.LineSegments(new THREE.EdgesGeometry(block.geometry, 20),
                                   new THREE.LineBasicMaterial({ color: 0x5a2e00 })));
  world.add(block);

  let ghost = null;
  if (scene.control) {
    const t = scene.control.target;
    ghost = new THREE.Mesh(block.geometry, new THREE.MeshBasicMaterial({ color: 0x3070ff, transparent: true, opacity: 0.15, depthWrite: false }));
    ghost.add(new THREE.LineSegments(new THREE.EdgesGeometry(block.geometry), new THREE.LineBasicMaterial({ color: 0x2050d0 })));
    ghost.name = 'target';
    ghost.position.fromArray(t.p_m);
    ghost.quaternion.set(t.q_wxyz[1], t.q_wxyz[2], t.q_wxyz[3], t.q_wxyz[0]);
    world.add(ghost);
  }

  // Robots: chassis, four wheels (axles along the robot's y), the hitch.
  const rm = scene.robot;
  const chassisGeo = new THREE.BoxBufferGeometry(rm.chassis_size_m[0], rm.chassis_size_m[1], rm.chassis_size_m[2]);
  const wheelGeo = new THREE.CylinderBufferGeometry(rm.wheel_radius_m, rm.wheel_radius_m, rm.wheel_width_m, 24);
  const wheelMat = new THREE.MeshLambertMaterial({ color: 0x222222 });
  const robotColors = [0x2a9d8f, 0x8e5bd0, 0x3a86ff, 0xd04a7a, 0x6a994e, 0xbc6c25];
  const robots = scene.robots.map((r, i) => {
    const g = new THREE.Group();
    g.name = 'robot:' + r.name;
    const chassis = new THREE.Mesh(chassisGeo, new THREE.MeshLambertMaterial({ color: robotColors[i % robotColors.length] }));
    chassis.name = 'chassis';
    g.add(chassis);
    for (const [fx, ly] of [[1, 1], [1, -1], [-1, 1], [-1, -1]]) {
      const w = new THREE.Mesh(wheelGeo, wheelMat);
      w.name = 'wheel';
      w.position.set(fx * rm.wheelbase_m / 2, ly * rm.track_m / 2, 0);
      g.add(w);
    }
    const hitch = new THREE.Mesh(new THREE.SphereBufferGeometry(0.008, 12, 8), new THREE.MeshLambertMaterial({ color: 0x444444 }));
    hitch.position.fromArray(rm.hitch_m);
    g.add(hitch);
    world.add(g);
    return { name: r.name, group: g, x: r.name + '_x_m', y: r.name + '_y_m', heading: r.name + '_heading_rad' };
  });

  // Robot i's hitch (where a drum on it sits) in the world, into out.
  function hitchOf(i, out) {
    robots[i].group.updateMatrixWorld(true);
    return out.fromArray(rm.hitch_m).applyMatrix4(robots[i].group.matrixWorld);
  }

  // Tethers: one cylinder per link, coloured by the tension, from the
  // block-end sensor's reading to the far end's along the chain when the run
  // has both, else by the tether's mean tension.
  const linkGeo = new THREE.CylinderBufferGeometry(1, 1, 1, 8);
  const tethers = scene.tethers.map((t) => {
    const g = new THREE.Group();
    g.name = 'tether:' + t.name;
    const n = links ? t.links : 1;
    const r = Math.max(t.radius_m, 0.004);
    const segs = [];
    for (let k = 0; k < n; ++k) {
      const m = new THREE.Mesh(linkGeo, new THREE.MeshBasicMaterial({ color: 0x999999 }));  // unlit: the colour is data
      m.scale.set(r, 1, r);
      g.add(m);
      segs.push(m);
    }
    world.add(g);
    const cols = [];
    if (links) {
      for (let k = 0; k <= t.links; ++k) cols.push(linkIndex[t.name + '_p' + k + '_x_m']);
    }
    // A winch: its drum at its point, and (with the links drawn) the straight
    // rope from the chain's far end to it.
    let rope = null;
    if (t.end.type === 'winch') {
      const dr = t.end.drum_radius_m;
      const drum = new THREE.Mesh(new THREE.CylinderBufferGeometry(dr, dr, 3 * dr, 24),
                                  new THREE.MeshLambertMaterial({ color: 0x8a6d3b }));
      drum.name = 'drum:' + t.name;
      if (t.end.robot_index !== undefined) {
        // A drum on a robot rides at its hitch, its axis the robot's y.
        drum.position.fromArray(rm.hitch_m);
        robots[t.end.robot_index].group.add(drum);
      } else {
        drum.position.fromArray(t.end.point_m);
        world.add(drum);
      }
      if (links) {
        rope = new THREE.Mesh(linkGeo, new THREE.MeshBasicMaterial({ color: 0x999999 }));
        rope.scale.set(0.5 * r, 1, 0.5 * r);
        g.add(rope);
      }
    }
    const ends = has(t.name + '_block_end_N') && has(t.name + '_far_end_N');
    return { spec: t, group: g, segs: segs, linkCols: cols, rope: rope, tension: t.name + '_tension_N',
             blockEnd: ends ? t.name + '_block_end_N' : null, farEnd: ends ? t.name + '_far_end_N' : null,
             desired: t.name + '_desired_N', drawn: true, reversed: false };
  });

  const maxTension = Math.max(1e-6, ...run.summary.tethers.map((t) => t.max_tension_N || 0));
  document.getElementById('tmax').textContent = maxTension.toFixed(2);
  function tensionColor(tN, out) {
    if (!(tN > 0.02 * maxTension)) return out.setRGB(0.62, 0.62, 0.62);
    const f = Math.min(1, tN / maxTension);
    return out.setHSL((1 - f) * 0.66, 0.9, 0.5);
  }

  const up = new THREE.Vector3(0, 1, 0);
  const pa = new THREE.Vector3(), pb = new THREE.Vector3(), dir = new THREE.Vector3();
  function placeSegment(m, a, b) {
    dir.subVectors(b, a);
    const len = dir.length();
    m.position.addVectors(a, b).multiplyScalar(0.5);
    if (len > 1e-9) m.quaternion.setFromUnitVectors(up, dir.divideScalar(len));
    m.scale.y = Math.max(len, 1e-6);
  }
  function pathPoint(path, t, out) {
    if (t <= path[0][0]) return out.set(path[0][1], path[0][2], path[0][3]);
    for (let i = 1; i < path.length; ++i) {
      if (t <= path[i][0]) {
        const s = (t - path[i - 1][0]) / (path[i][0] - path[i - 1][0]);
        return out.set(path[i - 1][1] + s * (path[i][1] - path[i - 1][1]), path[i - 1][2] + s * (path[i][2] - path[i - 1][2]),
                       path[i - 1][3] + s * (path[i][3] - path[i - 1][3]));
      }
    }
    const l = path[path.length - 1];
    return out.set(l[1], l[2], l[3]);
  }

  // --- one frame ---------------------------------------------------------------
  let frame = 0;
  let dirty = true;
  const q = new THREE.Quaternion();
  const tmpColor = new THREE.Color();
  // Frame f, or while playing, the way from frame f to f + 1 at fraction u
  // (positions and tensions linear, the block's orientation by slerp).
  const q1 = new THREE.Quaternion();
  function showFrame(f, u) {
    frame = Math.max(0, Math.min(nFrames - 1, f | 0));
    const g = frame + 1 < nFrames && u > 0 ? frame + 1 : frame;
    const w = g === frame ? 0 : u;
    const at = (name) => val(frame, name) + w * (val(g, name) - val(frame, name));
    const tNow = times[frame] + w * (times[g] - times[frame]);
    block.position.set(at('block_x_m'), at('block_y_m'), at('block_z_m'));
    block.quaternion.copy(blockQuat(frame, q));
    if (w > 0) block.quaternion.slerp(blockQuat(g, q1), w);
    block.updateMatrixWorld(true);
    for (const r of robots) {
      const h0 = val(frame, r.heading), dh = Math.atan2(Math.sin(val(g, r.heading) - h0), Math.cos(val(g, r.heading) - h0));
      r.group.position.set(at(r.x), at(r.y), rm.chassis_z_m);
      r.group.rotation.set(0, 0, h0 + w * dh);
      r.group.updateMatrixWorld(true);
    }
    for (const t of tethers) {
      const mean = has(t.tension) ? at(t.tension) : 0;
      const nSeg = t.segs.length;
      for (let k = 0; k < nSeg; ++k) {
        let tN = mean;
        if (t.blockEnd) {
          const s = nSeg > 1 ? k / (nSeg - 1) : 0.5;   // 0 at the block end
          tN = (1 - s) * at(t.blockEnd) + s * at(t.farEnd);
        }
        t.segs[t.reversed ? nSeg - 1 - k : k].material.color.copy(tensionColor(tN, tmpColor));
      }
      if (links) {
        const b0 = frame * nLinkCols, b1 = g * nLinkCols;
        const lk = (c) => links[b0 + c] + w * (links[b1 + c] - links[b0 + c]);
        for (let k = 0; k < t.segs.length; ++k) {
          const c0 = t.linkCols[k], c1 = t.linkCols[k + 1];
          pa.set(lk(c0), lk(c0 + 1), lk(c0 + 2));
          pb.set(lk(c1), lk(c1 + 1), lk(c1 + 2));
          placeSegment(t.segs[k], pa, pb);
        }
        if (t.rope) {
          const cFar = t.linkCols[t.reversed ? 0 : t.linkCols.length - 1];
          pa.set(lk(cFar), lk(cFar + 1), lk(cFar + 2));
          if (t.spec.end.robot_index !== undefined) hitchOf(t.spec.end.robot_index, pb);
          else pb.fromArray(t.spec.end.point_m);
          placeSegment(t.rope, pa, pb);
          t.rope.material.color.copy(tensionColor(t.farEnd ? at(t.farEnd) : mean, tmpColor));
        }
        continue;
      }
      pa.fromArray(t.spec.block_point_m).applyMatrix4(block.matrixWorld);
      const e = t.spec.end;
      t.drawn = true;
      if (e.robot_index !== undefined) hitchOf(e.robot_index, pb);   // a robot's hitch, or its drum
      else if (e.type === 'fixed' || e.type === 'winch') pb.fromArray(e.point_m);
      else if (e.type === 'path') pathPoint(e.path_t_s_xyz_m, tNow, pb);
      else t.drawn = false;   // a force end: its position is not recorded
      t.group.visible = t.drawn;
      if (t.drawn) {
        placeSegment(t.segs[0], pa, pb);
        t.far = pb.toArray();
      }
    }
    slider.value = String(frame);
    timeLabel.textContent = 't = ' + tNow.toFixed(2) + ' / ' + times[nFrames - 1].toFixed(2) + ' s';
    moveCursors(tNow);
    dirty = true;
  }

  // --- camera presets --------------------------------------------------------
  const centre = new THREE.Vector3();
  function sceneCentre() {
    const xs = [val(0, 'block_x_m')], ys = [val(0, 'block_y_m')];
    for (const r of robots) { xs.push(val(0, r.x)); ys.push(val(0, r.y)); }
    centre.set((Math.min(...xs) + Math.max(...xs)) / 2, (Math.min(...ys) + Math.max(...ys)) / 2, scene.block.size_m[2] / 2);
    return Math.max(0.8, Math.max(...xs) - Math.min(...xs) + 0.4, Math.max(...ys) - Math.min(...ys) + 0.4);
  }
  function setView(name) {
    const span = sceneCentre();
    const d = span / (2 * Math.tan(THREE.Math.degToRad(camera.fov / 2))) * 1.15;
    if (name === 'top') camera.position.set(centre.x, centre.y - 0.001 * d, d + centre.z);
    else if (name === 'report') camera.position.set(centre.x + 0.45 * d, centre.y - 0.8 * d, centre.z + 0.45 * d);
    else camera.position.set(centre.x, centre.y - d, centre.z);
    controls.target.copy(centre);
    controls.update();
    dirty = true;
  }
  document.querySelectorAll('#presets button').forEach((b) => b.addEventListener('click', () => setView(b.dataset.view)));

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    dirty = true;
  }
  window.addEventListener('resize', () => { resize(); plots.forEach((p) => p.g.resize()); moveCursors(times[frame]); });

  // --- plots ---------------------------------------------------------------------
  const plotsDiv = document.getElementById('plots');
  const plots = [];
  function addPlot(title, labels, rowFn, ylabel) {
    const box = document.createElement('div');
    box.className = 'plot';
    box.innerHTML = '<div class="title"></div><div class="graph"></div><div class="cursor"></div>';
    box.querySelector('.title').textContent = title;
    plotsDiv.appendChild(box);
    const rows = new Array(nFrames);
    for (let f = 0; f < nFrames; ++f) rows[f] = rowFn(f);
    const g = new Dygraph(box.querySelector('.graph'), rows, {
      labels: labels, ylabel: ylabel, xlabel: 'time (s)', legend: 'always', labelsSeparateLines: false,
      strokeWidth: 1.3, axisLabelFontSize: 11, xLabelHeight: 14, yLabelWidth: 14,
      colors: ['#d62728', '#1f77b4', '#2ca02c', '#9467bd'],
    });
    plots.push({ g: g, cursor: box.querySelector('.cursor'), graphDiv: box.querySelector('.graph') });
  }
  for (const t of tethers) {
    const name = t.spec.name;
    const labels = ['t', 'measured'];
    if (has(t.desired)) labels.push('desired');
    addPlot(name + ' tension (N)', labels,
            (f) => (has(t.desired) ? [times[f], val(f, t.tension), val(f, t.desired)] : [times[f], val(f, t.tension)]), 'N');
  }
  const angleCol = has('block_angle_rad') ? 'block_angle_rad' : null;
  function angleAt(f) { return angleCol ? val(f, angleCol) : tiltAboutY(blockQuat(f, q)); }
  // Pose errors: the run's own error columns when it records them, else
  // computed here from the planar target (angle about +y and x).
  const errorCols = run.columns.filter((c) => /_error_(rad|m)$/.test(c));
  if (scene.control && errorCols.length) {
    addPlot('pose errors (' + errorCols.join(', ') + ')', ['t'].concat(errorCols),
            (f) => [times[f]].concat(errorCols.map((c) => val(f, c))), '');
  } else if (scene.control) {
    const c = scene.control;
    const refCol = c.x_reference === 'pivot' && has('pivot_x_m') ? 'pivot_x_m' : 'block_x_m';
    const xTarget = val(0, refCol) + c.target_dx_m;
    addPlot('pose errors (target minus block): angle (rad), x (m); tolerances ' + c.angle_tolerance_rad + ' rad, ' + c.x_tolerance_m + ' m',
            ['t', 'angle error (rad)', 'x error (m)'], (f) => [times[f], c.target_angle_rad - angleAt(f), xTarget - val(f, refCol)], '');
  } else {
    addPlot('block pose: tilt about +y (rad), x (m)', ['t', 'angle (rad)', 'x (m)'],
            (f) => [times[f], angleAt(f), val(f, 'block_x_m')], '');
  }
  function moveCursors(t) {
    for (const p of plots) {
      const area = p.g.getArea();
      const x = p.g.toDomXCoord(t);
      p.cursor.style.left = (p.graphDiv.offsetLeft + x) + 'px';
      p.cursor.style.top = (p.graphDiv.offsetTop + area.y) + 'px';
      p.cursor.style.height = area.h + 'px';
    }
  }

  // --- controls ------------------------------------------------------------------
  const slider = document.getElementById('slider');
  const timeLabel = document.getElementById('time');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  slider.max = String(nFrames - 1);
  let playing = false;
  let playTime = 0;
  let lastWall = 0;
  function frameAt(t) {   // the last frame at or before t
    let lo = 0, hi = nFrames - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function setPlaying(on) {
    if (playing && !on) showFrame(frame);   // paused: on a recorded frame
    playing = on;
    if (on && frame >= nFrames - 1) showFrame(0);
    playTime = times[frame];
    lastWall = performance.now();
    playButton.textContent = on ? 'pause' : 'play';
  }
  slider.addEventListener('input', () => { setPlaying(false); showFrame(Number(slider.value)); });
  playButton.addEventListener('click', () => setPlaying(!playing));
  document.getElementById('back').addEventListener('click', () => { setPlaying(false); showFrame(frame - 1); });
  document.getElementById('fwd').addEventListener('click', () => { setPlaying(false); showFrame(frame + 1); });
  window.addEventListener('keydown', (e) => {
    if (e.target === speedSelect) return;
    if (e.key === ' ') { setPlaying(!playing); e.preventDefault(); }
    else if (e.key === 'ArrowLeft') { setPlaying(false); showFrame(frame - 1); e.preventDefault(); }
    else if (e.key === 'ArrowRight') { setPlaying(false); showFrame(frame + 1); e.preventDefault(); }
  });

  function tick(now) {
    if (playing) {
      playTime += (now - lastWall) / 1000 * Number(speedSelect.value);
      lastWall = now;
      if (playTime >= times[nFrames - 1]) { showFrame(nFrames - 1); setPlaying(false); }
      else {
        const f = frameAt(playTime);
        showFrame(f, f + 1 < nFrames ? (playTime - times[f]) / (times[f + 1] - times[f]) : 0);
      }
    }
    if (dirty) { renderer.render(world, camera); dirty = false; }
    requestAnimationFrame(tick);
  }

  // --- header --------------------------------------------------------------------
  document.getElementById('title').textContent = scene.scenario;
  const status = document.getElementById('status');
  const ctl = run.summary.control;
  if (!run.complete) { status.textContent = 'stopped early'; status.className = 'bad'; }
  else if (ctl) {
    status.textContent = ctl.converged ? 'converged, settled at ' + Number(ctl.settle_time_s).toFixed(1) + ' s' : 'not converged';
    status.className = ctl.converged ? 'ok' : 'bad';
  }
  document.getElementById('facts').textContent = run.summary.simulated_s.toFixed(1) + ' s simulated, ' + tethers.length +
      ' tethers, ' + robots.length + ' robots; frames at ' + run.frame_rate_hz.toFixed(0) + ' Hz (from ' +
      run.source_rate_hz.toFixed(0) + ' Hz)';
  document.getElementById('notice').textContent = notices.join(' ');

  // Which end of each recorded chain is at the block (the writer's order, checked).
  if (links) {
    block.position.set(val(0, 'block_x_m'), val(0, 'block_y_m'), val(0, 'block_z_m'));
    block.quaternion.copy(blockQuat(0, q));
    block.updateMatrixWorld(true);
    for (const t of tethers) {
      pa.fromArray(t.spec.block_point_m).applyMatrix4(block.matrixWorld);
      const c0 = t.linkCols[0], cn = t.linkCols[t.linkCols.length - 1];
      const d0 = pa.distanceTo(pb.set(links[c0], links[c0 + 1], links[c0 + 2]));
      const dn = pa.distanceTo(pb.set(links[cn], links[cn + 1], links[cn + 2]));
      t.reversed = dn < d0;
    }
  }

  resize();
  setView('side');
  showFrame(0);
  renderer.render(world, camera);
  dirty = false;
  requestAnimationFrame(tick);

  // What a test (or a console user) reads back from the page.
  window.replay = {
    frames: nFrames,
    setView: setView,
    frame: () => frame,
    setFrame: (f) => { showFrame(f); dirty = true; },
    tetherObjects: () => world.children.filter((o) => o.name.startsWith('tether:')).length,
    robotObjects: () => world.children.filter((o) => o.name.startsWith('robot:')).length,
    wheelObjects: () => world.children.reduce((n, o) => n + o.children.filter((c) => c.name === 'wheel').length, 0),
    linkSegments: () => tethers.reduce((n, t) => n + t.segs.length, 0),
    drumObjects: () => {
      let n = 0;
      world.traverse((o) => { if (o.name.startsWith('drum:')) ++n; });
      return n;
    },
    // Without the links: the far end [m] of a tether's straight line at the frame shown.
    tetherFarEnd: (name) => { const t = tethers.find((x) => x.spec.name === name); return t && t.far ? t.far : null; },
    // A drum's world position [m] at the frame shown, and what carries it ('world' or 'robot:<name>').
    drumAt: (tether) => {
      const drum = world.getObjectByName('drum:' + tether);
      if (!drum) return null;
      world.updateMatrixWorld(true);
      const p = new THREE.Vector3().setFromMatrixPosition(drum.matrixWorld);
      return { x_m: p.x, y_m: p.y, z_m: p.z, on: drum.parent === world ? 'world' : drum.parent.name };
    },
    blockPose: () => ({ x_m: block.position.x, y_m: block.position.y, z_m: block.position.z,
                        q_wxyz: [block.quaternion.w, block.quaternion.x, block.quaternion.y, block.quaternion.z],
                        angle_rad: tiltAboutY(block.quaternion) }),
    // A point of the block (in its frame, m; default its centre) in page pixels, and the canvas size.
    blockOnScreen: (p_B) => {
      renderer.render(world, camera);
      const p = new THREE.Vector3().fromArray(p_B || [0, 0, 0]).applyMatrix4(block.matrixWorld).project(camera);
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height, width: r.width, height: r.height };
    },
    blockColor: '#' + blockColor.getHexString(),
    loadMs: performance.now(),
    ready: true,
  };
})();
