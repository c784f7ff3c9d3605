// quadevo 3D replay (docs/report.md): draws a recorded episode, every rigid
// body of the robot and the terrain under it, with three.js.
//
// A classic script, inlined into the page by `quadevo report` / `quadevo
// replay` after window.QUADEVO_THREE_MODULES = [[file, base64 source], ...]
// (three.js's ES modules in import order). A page opened from file:// may not
// import other files, so each module becomes a blob: URL whose relative
// imports are rewritten to the blob URLs of the modules before it.
//
// Each <div class="qe-replay"> holds a canvas, the controls and its data in
// <script type="application/json" class="qe-replay-data">: bodies (name,
// kind box|capsule, size), times (s), frames (7 numbers per body and time:
// x y z qw qx qy qz, world frame, z up) and terrain (a height grid), and
// optionally a timeline (`quadevo adapt --html`): rows of labelled spans over
// time (which controller drives, what the estimator says, the true ground)
// and marks (the controller switches), drawn under the slider.
(function () {
  'use strict';

  // P1..P4, as in the report's figures.
  const LEG_COLOURS = [0xd62728, 0x2ca02c, 0x1f77b4, 0xff7f0e];

  function decodeBase64(text) {
    const bin = atob(text);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  let threePromise = null;
  function loadThree() {
    if (threePromise) return threePromise;
    const modules = window.QUADEVO_THREE_MODULES || [];
    const urls = {};
    let last = null;
    for (const [name, b64] of modules) {
      let text = new TextDecoder().decode(decodeBase64(b64));
      for (const dep of Object.keys(urls)) {
        text = text.split("'./" + dep + "'").join(JSON.stringify(urls[dep]));
        text = text.split('"./' + dep + '"').join(JSON.stringify(urls[dep]));
      }
      last = urls[name] = URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
    }
    threePromise = last ? import(last) : Promise.reject(new Error('three.js is not inlined in this page'));
    return threePromise;
  }

  function showError(root, err) {
    const status = root.querySelector('.qe-status');
    if (status) {
      status.textContent = '3D replay unavailable: ' + (err && err.message ? err.message : err);
      status.classList.add('qe-error');
    }
    console.error('quadevo replay:', err);
  }

  function checkerTexture(THREE) {
    const c = document.createElement('canvas');
    c.width = c.height = 64;
    const g = c.getContext('2d');
    g.fillStyle = '#c9c2b2';
    g.fillRect(0, 0, 64, 64);
    g.fillStyle = '#b3ab99';
    g.fillRect(0, 0, 32, 32);
    g.fillRect(32, 32, 32, 32);
    const tex = new THREE.CanvasTexture(c);
    tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
    tex.colorSpace = THREE.SRGBColorSpace;
    tex.anisotropy = 4;
    return tex;
  }

  function buildTerrain(THREE, t) {
    const n = t.nx * t.ny;
    const pos = new Float32Array(3 * n), uv = new Float32Array(2 * n), col = new Float32Array(3 * n);
    let zmin = Infinity, zmax = -Infinity;
    for (const z of t.z) { zmin = Math.min(zmin, z); zmax = Math.max(zmax, z); }
    const span = zmax - zmin;
    const tile = 0.5;  // m per checker square (the texture holds 2 x 2)
    for (let iy = 0; iy < t.ny; iy++) {
      for (let ix = 0; ix < t.nx; ix++) {
        const k = iy * t.nx + ix;
        const x = t.x0 + ix * t.step, y = t.y0 + iy * t.step, z = t.z[k];
        pos.set([x, y, z], 3 * k);
        uv.set([x / (2 * tile), y / (2 * tile)], 2 * k);
        // Rough ground: higher is lighter (the slope's trend is taken out).
        const s = span > 0.005 && t.step < 0.1 ? 0.72 + 0.28 * (z - zmin) / span : 1.0;
        col.set([s, s, s], 3 * k);
      }
    }
    const idx = [];
    for (let iy = 0; iy + 1 < t.ny; iy++) {
      for (let ix = 0; ix + 1 < t.nx; ix++) {
        const a = iy * t.nx + ix, b = a + 1, c = a + t.nx, d = c + 1;
        idx.push(a, b, d, a, d, c);
      }
    }
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geo.setAttribute('uv', new THREE.BufferAttribute(uv, 2));
    geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
    geo.setIndex(n > 65535 ? new THREE.Uint32BufferAttribute(idx, 1) : new THREE.Uint16BufferAttribute(idx, 1));
    geo.computeVertexNormals();
    const mat = new THREE.MeshLambertMaterial({ map: checkerTexture(THREE), vertexColors: true });
    const mesh = new THREE.Mesh(geo, mat);
    mesh.receiveShadow = true;
    mesh.name = 'terrain';
    return mesh;
  }

  function groundAt(t, x, y) {
    const fx = Math.min(Math.max((x - t.x0) / t.step, 0), t.nx - 1);
    const fy = Math.min(Math.max((y - t.y0) / t.step, 0), t.ny - 1);
    return t.z[Math.round(fy) * t.nx + Math.round(fx)];
  }

  function buildBody(THREE, b) {
    let geo;
    if (b.kind === 'capsule') {
      geo = new THREE.CapsuleGeometry(b.size[0], b.size[1], 6, 14);
      geo.rotateX(Math.PI / 2);  // three's capsule lies along y, ODE's along z
    } else {
      geo = new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]);
    }
    const leg = /^leg(\d)\.(\w+)/.exec(b.name);
    let colour = 0x46505a;
    if (leg) {
      colour = LEG_COLOURS[(+leg[1] - 1) % 4];
      if (leg[2] === 'foot') colour = 0x333333;
    }
    const mesh = new THREE.Mesh(geo, new THREE.MeshStandardMaterial({ color: colour, roughness: 0.55, metalness: 0.1 }));
    mesh.castShadow = true;
    mesh.name = b.name;
    if (b.name === 'torso') {
      // A marker on the nose shows where forward (+x) is.
      const nose = new THREE.Mesh(new THREE.BoxGeometry(0.03, b.size[1] * 0.6, b.size[2] * 1.05),
                                  new THREE.MeshStandardMaterial({ color: 0xf2f2f2, roughness: 0.6 }));
      nose.position.x = b.size[0] / 2 - 0.02;
      mesh.add(nose);
    }
    return mesh;
  }

  // Span colours by ground class; unknown kinds take the next of OTHER.
  const KIND_COLOURS = { flat: '#9ccf7c', rough: '#c79a62', slope: '#7fa7d9' };
  const OTHER_COLOURS = ['#c6a0d8', '#e3c35a', '#8fd0c8', '#e39a9a'];

  // The timeline under the slider: one track per row, a mark per switch, a
  // playhead. Click a track to go to that time, a mark to go to its switch.
  function buildTimeline(root, timeline, duration, seek) {
    const box = document.createElement('div');
    box.className = 'qe-timeline';
    const others = {};
    const colourOf = (kind) => KIND_COLOURS[kind] ||
      (others[kind] = others[kind] || OTHER_COLOURS[Object.keys(others).length % OTHER_COLOURS.length]);
    const pct = (t) => (100 * Math.min(Math.max(t / duration, 0), 1)).toFixed(3) + '%';
    const tracks = [];
    const addTrack = (name) => {
      const row = document.createElement('div');
      row.className = 'qe-tl-row';
      const label = document.createElement('span');
      label.className = 'qe-tl-name';
      label.textContent = name;
      const track = document.createElement('div');
      track.className = 'qe-tl-track';
      track.addEventListener('click', (e) => {
        if (e.target.closest('.qe-tl-mark')) return;
        const r = track.getBoundingClientRect();
        seek((e.clientX - r.left) / Math.max(r.width, 1) * duration);
      });
      const head = document.createElement('div');
      head.className = 'qe-tl-head';
      track.appendChild(head);
      row.append(label, track);
      box.appendChild(row);
      tracks.push({ track, head });
      return track;
    };
    const rows = (timeline.rows || []).map((r) => {
      const track = addTrack(r.name);
      for (const s of r.spans) {
        const el = document.createElement('div');
        el.className = 'qe-tl-span';
        el.style.left = pct(s.start);
        el.style.width = 'calc(' + pct(s.end) + ' - ' + pct(s.start) + ')';
        el.style.background = colourOf(s.kind);
        el.title = r.name + ': ' + s.label + ' (' + s.start.toFixed(2) + '\u2013' + s.end.toFixed(2) + ' s)';
        el.textContent = s.label;
        track.insertBefore(el, track.lastChild);
      }
      return r;
    });
    const marks = timeline.marks || [];
    const markTrack = addTrack('switches (' + marks.length + ')');
    markTrack.classList.add('qe-tl-marks');
    const markEls = marks.map((m, i) => {
      const blend = document.createElement('div');
      blend.className = 'qe-tl-blend';
      blend.style.left = pct(m.time);
      blend.style.width = 'calc(' + pct(m.blend_end) + ' - ' + pct(m.time) + ')';
      markTrack.insertBefore(blend, markTrack.lastChild);
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'qe-tl-mark';
      b.style.left = pct(m.time);
      b.dataset.index = String(i);
      b.title = 'switch ' + (i + 1) + ': ' + m.label + ' at ' + m.time.toFixed(2) + ' s, x = ' + m.x.toFixed(2) + ' m';
      b.setAttribute('aria-label', b.title);
      b.addEventListener('click', () => seek(m.time));
      markTrack.insertBefore(b, markTrack.lastChild);
      return b;
    });
    const now = document.createElement('div');
    now.className = 'qe-tl-now';
    box.appendChild(now);
    root.querySelector('.qe-controls').after(box);

    const spanAt = (spans, t) => spans.find((s) => t >= s.start && t < s.end) || spans[spans.length - 1];
    return {
      marks: markEls,
      show(t) {
        for (const { head } of tracks) head.style.left = pct(t);
        const parts = rows.map((r) => { const s = spanAt(r.spans, t); return r.name + ': ' + (s ? s.label : '\u2013'); });
        const m = marks.find((x) => t >= x.time && t < x.blend_end);
        if (m) parts.push('blending ' + m.label);
        now.textContent = parts.join(' \u00b7 ');
        markEls.forEach((b, i) => b.classList.toggle('qe-tl-current', marks[i] === m));
      },
    };
  }

  // Times are sorted; [i0, i1, a] with times[i0] <= time < times[i1] and a
  // the fraction of the way from i0 to i1.
  function frameAt(times, time) {
    const nf = times.length;
    let lo = 0, hi = nf - 1;
    if (time <= times[0]) return [0, 0, 0];
    if (time >= times[hi]) return [hi, hi, 0];
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= time) lo = mid; else hi = mid;
    }
    const a = (time - times[lo]) / Math.max(times[hi] - times[lo], 1e-9);
    return [lo, hi, a];
  }

  // Renderer, scene, camera and lights; the sun follows the view (placeCamera).
  function buildStage(THREE, canvas) {
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    renderer.shadowMap.enabled = true;
    renderer.shadowMap.type = THREE.PCFShadowMap;

    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xdfe8f0);
    scene.fog = new THREE.Fog(0xdfe8f0, 5, 13);  // hides the terrain's edge; follows the zoom
    const camera = new THREE.PerspectiveCamera(42, 16 / 9, 0.02, 200);
    camera.up.set(0, 0, 1);

    const hemi = new THREE.HemisphereLight(0xffffff, 0x8d8470, 1.7);
    hemi.position.set(0, 0, 1);
    scene.add(hemi);
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.castShadow = true;
    sun.shadow.mapSize.set(1024, 1024);
    sun.shadow.camera.left = sun.shadow.camera.bottom = -1.5;
    sun.shadow.camera.right = sun.shadow.camera.top = 1.5;
    sun.shadow.camera.near = 0.1;
    sun.shadow.camera.far = 12;
    scene.add(sun, sun.target);
    return { renderer, scene, camera, sun };
  }

  // The torso's path on the ground, and the start line.
  function addGroundLines(THREE, scene, data, torsoIndex) {
    const nb = data.bodies.length, nf = data.times.length, frames = data.frames;
    const path = [];
    for (let k = 0; k < nf; k++) {
      const o = (k * nb + torsoIndex) * 7;
      path.push(new THREE.Vector3(frames[o], frames[o + 1], groundAt(data.terrain, frames[o], frames[o + 1]) + 0.004));
    }
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(path),
                             new THREE.LineBasicMaterial({ color: 0x7a3db8 })));
    const y0 = data.terrain.y0, y1 = data.terrain.y0 + (data.terrain.ny - 1) * data.terrain.step;
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([
      new THREE.Vector3(0, y0, groundAt(data.terrain, 0, y0) + 0.004), new THREE.Vector3(0, y1, groundAt(data.terrain, 0, y1) + 0.004)]),
    new THREE.LineBasicMaterial({ color: 0xffffff })));
  }

  // A post where each switch began, in the colour of the controller switched to.
  function addSwitchPosts(THREE, scene, data, timeline, torsoIndex) {
    const nb = data.bodies.length, nf = data.times.length, frames = data.frames;
    const kindOf = {};
    for (const r of timeline.rows || []) if (r.name === 'controller') for (const s of r.spans) kindOf[s.label] = s.kind;
    for (const m of timeline.marks || []) {
      const k = Math.min(nf - 1, Math.max(0, frameAt(data.times, m.time)[0]));
      const o = (k * nb + torsoIndex) * 7;
      const x = frames[o], y = frames[o + 1], g = groundAt(data.terrain, x, y);
      const post = new THREE.Mesh(new THREE.CylinderGeometry(0.012, 0.012, 0.5, 8),
                                  new THREE.MeshStandardMaterial({ color: KIND_COLOURS[kindOf[m.to]] || '#c6a0d8', roughness: 0.5 }));
      post.rotateX(Math.PI / 2);  // three's cylinder stands along y
      post.position.set(x, y, g + 0.25);
      post.name = 'switch';
      scene.add(post);
    }
  }

  // Every body's mesh at `time`, between the recorded frames around it.
  function makePoser(THREE, data, meshes) {
    const nb = data.bodies.length, frames = data.frames;
    const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
    return function applyPose(time) {
      const [i0, i1, a] = frameAt(data.times, time);
      for (let b = 0; b < nb; b++) {
        const o0 = (i0 * nb + b) * 7, o1 = (i1 * nb + b) * 7;
        const m = meshes[b];
        m.position.set(frames[o0] + a * (frames[o1] - frames[o0]),
                       frames[o0 + 1] + a * (frames[o1 + 1] - frames[o0 + 1]),
                       frames[o0 + 2] + a * (frames[o1 + 2] - frames[o0 + 2]));
        qa.set(frames[o0 + 4], frames[o0 + 5], frames[o0 + 6], frames[o0 + 3]);
        qb.set(frames[o1 + 4], frames[o1 + 5], frames[o1 + 6], frames[o1 + 3]);
        m.quaternion.copy(qa.slerp(qb, a));
      }
    };
  }

  // Drag to turn the view, wheel to zoom; `changed` asks for a redraw.
  function bindViewControls(canvas, view, changed) {
    let drag = null;
    canvas.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      view.azimuth -= (e.clientX - drag.x) * 0.008;
      view.elevation = Math.min(Math.max(view.elevation + (e.clientY - drag.y) * 0.006, 0.02), 1.5);
      drag = { x: e.clientX, y: e.clientY };
      changed();
    });
    canvas.addEventListener('pointerup', () => { drag = null; });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      view.distance = Math.min(Math.max(view.distance * Math.exp(e.deltaY * 0.001), 0.4), 20);
      changed();
    }, { passive: false });
    window.addEventListener('resize', changed);
  }

  // The replay's controls in its root element.
  function findControls(root) {
    const q = (c) => root.querySelector(c);
    return {
      canvas: q('.qe-canvas'), playBtn: q('.qe-play'), slider: q('.qe-time'), clock: q('.qe-clock'),
      speedSel: q('.qe-speed'), followBox: q('.qe-follow'), loopBox: q('.qe-loop'), status: q('.qe-status'),
    };
  }

  // Stage, terrain, bodies, ground lines and switch posts; applyPose(t) moves the bodies.
  function buildScene(THREE, canvas, data) {
    const torsoIndex = Math.max(0, data.bodies.findIndex((b) => b.name === 'torso'));
    const stage = buildStage(THREE, canvas);
    stage.scene.add(buildTerrain(THREE, data.terrain));
    const meshes = data.bodies.map((b) => buildBody(THREE, b));
    meshes.forEach((m) => stage.scene.add(m));
    addGroundLines(THREE, stage.scene, data, torsoIndex);
    const timeline = data.timeline || null;
    if (timeline) addSwitchPosts(THREE, stage.scene, data, timeline, torsoIndex);
    return { ...stage, meshes, torsoIndex, timeline, applyPose: makePoser(THREE, data, meshes) };
  }

  // The camera orbits `target` (the torso when following) at `view`'s angles and distance.
  function makeCameraPlacer(THREE, world, view, followBox, frames) {
    const { camera, scene, sun, meshes, torsoIndex } = world;
    const i = torsoIndex * 7;
    const target = new THREE.Vector3(frames[i], frames[i + 1], frames[i + 2]);
    return function placeCamera() {
      if (followBox.checked) target.copy(meshes[torsoIndex].position);
      const ce = Math.cos(view.elevation);
      camera.position.set(target.x + view.distance * ce * Math.cos(view.azimuth),
                          target.y + view.distance * ce * Math.sin(view.azimuth),
                          target.z + view.distance * Math.sin(view.elevation));
      camera.lookAt(target);
      scene.fog.near = view.distance + 2.5;
      scene.fog.far = view.distance + 10.5;
      sun.position.set(target.x + 2.0, target.y - 2.5, target.z + 5.0);
      sun.target.position.copy(target);
    };
  }

  // Size the drawing buffer to the canvas on screen; true when it changed.
  function fitCanvas(canvas, renderer, camera) {
    const w = canvas.clientWidth || canvas.width, h = canvas.clientHeight || canvas.height;
    const pr = renderer.getPixelRatio();
    if (canvas.width === Math.round(w * pr) && canvas.height === Math.round(h * pr)) return false;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    return true;
  }

  // Play button, time slider, follow box and the space key.
  function bindPlayback(root, controls, toggle, setTime, changed) {
    controls.playBtn.addEventListener('click', toggle);
    controls.slider.addEventListener('input', () => setTime(controls.slider.value));
    controls.followBox.addEventListener('change', changed);
    root.addEventListener('keydown', (e) => {
      if (e.key === ' ' && e.target.tagName !== 'BUTTON') { e.preventDefault(); toggle(); }
    });
  }

  function start(THREE, root, data) {
    const { canvas, playBtn, slider, clock, speedSel, followBox, loopBox, status } = findControls(root);
    const nb = data.bodies.length, nf = data.times.length;
    if (!nb || !nf) throw new Error('the replay has no recorded frames');
    const duration = data.times[nf - 1];
    const world = buildScene(THREE, canvas, data);
    const { renderer, scene, camera, meshes, torsoIndex, timeline, applyPose } = world;
    const view = { azimuth: -1.05, elevation: 0.38, distance: 2.3 };
    const placeCamera = makeCameraPlacer(THREE, world, view, followBox, data.frames);

    let t = 0, playing = false, last = null, renders = 0, dirty = true;


    function showTime() {
      clock.textContent = t.toFixed(2) + ' s / ' + duration.toFixed(2) + ' s';
      if (bar) bar.show(t);
      if (document.activeElement !== slider || !slider.matches(':active')) slider.value = String(t);
      playBtn.innerHTML = playing ? '&#10074;&#10074; Pause' : '&#9654; Play';
    }

    function setTime(time) {
      t = Math.min(Math.max(+time || 0, 0), duration);
      dirty = true;
    }

    function draw() {
      if (fitCanvas(canvas, renderer, camera)) dirty = true;
      applyPose(t);
      placeCamera();
      renderer.render(scene, camera);
      renders++;
      showTime();
      dirty = false;
    }

    function tick(now) {
      if (playing) {
        if (last !== null) {
          t += (now - last) / 1000 * (+speedSel.value || 1);
          if (t >= duration) {
            if (loopBox.checked) t = 0;
            else { t = duration; playing = false; }
          }
        }
        last = now;
        dirty = true;
      }
      if (dirty) draw();
      requestAnimationFrame(tick);
    }

    function play() { if (t >= duration) t = 0; playing = true; last = null; dirty = true; }
    function pause() { playing = false; dirty = true; }

    const toggle = () => (playing ? pause() : play());
    bindPlayback(root, { playBtn, slider, followBox }, toggle, (x) => setTime(x), () => { dirty = true; });
    bindViewControls(canvas, view, () => { dirty = true; });

    const bar = timeline ? buildTimeline(root, timeline, duration, (x) => { setTime(x); draw(); }) : null;

    const info = data.info || {};
    status.textContent = (info.summary || '') + (info.summary ? ' · ' : '') + nf + ' frames of ' + nb +
      ' bodies · drag to turn the view, wheel to zoom, space to play/pause';
    draw();
    requestAnimationFrame(tick);

    const api = {
      root, duration, frames: nf, bodies: nb,
      time: () => t,
      setTime: (x) => { setTime(x); draw(); },
      play, pause,
      isPlaying: () => playing,
      torsoPosition: () => meshes[torsoIndex].position.toArray(),
      renders: () => renders,
      switchTimes: () => (timeline ? (timeline.marks || []).map((m) => m.time) : []),
      timelineText: () => (bar ? root.querySelector('.qe-tl-now').textContent : ''),
    };
    root.quadevoReplay = api;
    return api;
  }

  function boot() {
    const roots = Array.from(document.querySelectorAll('.qe-replay'));
    if (!roots.length) return;
    window.quadevoReplays = [];
    loadThree().then((THREE) => {
      for (const root of roots) {
        try {
          const data = JSON.parse(root.querySelector('.qe-replay-data').textContent);
          window.quadevoReplays.push(start(THREE, root, data));
        } catch (err) {
          showError(root, err);
        }
      }
      document.documentElement.dataset.replayReady = String(window.quadevoReplays.length);
    }, (err) => roots.forEach((r) => showError(r, err)));
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', boot);
  else boot();
})();
