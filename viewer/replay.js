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
// x y z qw qx qy qz, world frame, z up) and terrain (a height grid).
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

  function start(THREE, root, data) {
    const canvas = root.querySelector('.qe-canvas');
    const playBtn = root.querySelector('.qe-play');
    const slider = root.querySelector('.qe-time');
    const clock = root.querySelector('.qe-clock');
    const speedSel = root.querySelector('.qe-speed');
    const followBox = root.querySelector('.qe-follow');
    const loopBox = root.querySelector('.qe-loop');
    const status = root.querySelector('.qe-status');

    const bodies = data.bodies, times = data.times, frames = data.frames;
    const nb = bodies.length, nf = times.length;
    if (!nb || !nf) throw new Error('the replay has no recorded frames');
    const duration = times[nf - 1];
    const torsoIndex = Math.max(0, bodies.findIndex((b) => b.name === 'torso'));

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

    scene.add(buildTerrain(THREE, data.terrain));
    const meshes = bodies.map((b) => buildBody(THREE, b));
    meshes.forEach((m) => scene.add(m));

    // The torso's path on the ground, and the start line.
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

    // The view: orbit around the target (the torso when following).
    const view = { azimuth: -1.05, elevation: 0.38, distance: 2.3 };
    const target = new THREE.Vector3(frames[torsoIndex * 7], frames[torsoIndex * 7 + 1], frames[torsoIndex * 7 + 2]);

    let t = 0, playing = false, last = null, renders = 0, dirty = true;
    const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();

    function frameAt(time) {
      // Times are sorted; find i with times[i] <= time < times[i+1].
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

    function applyPose(time) {
      const [i0, i1, a] = frameAt(time);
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
    }

    function placeCamera() {
      const torso = meshes[torsoIndex].position;
      if (followBox.checked) target.copy(torso);
      const ce = Math.cos(view.elevation);
      camera.position.set(target.x + view.distance * ce * Math.cos(view.azimuth),
                          target.y + view.distance * ce * Math.sin(view.azimuth),
                          target.z + view.distance * Math.sin(view.elevation));
      camera.lookAt(target);
      scene.fog.near = view.distance + 2.5;
      scene.fog.far = view.distance + 10.5;
      sun.position.set(target.x + 2.0, target.y - 2.5, target.z + 5.0);
      sun.target.position.copy(target);
    }

    function resize() {
      const w = canvas.clientWidth || canvas.width, h = canvas.clientHeight || canvas.height;
      const pr = renderer.getPixelRatio();
      if (canvas.width !== Math.round(w * pr) || canvas.height !== Math.round(h * pr)) {
        renderer.setSize(w, h, false);
        camera.aspect = w / h;
        camera.updateProjectionMatrix();
        dirty = true;
      }
    }

    function showTime() {
      clock.textContent = t.toFixed(2) + ' s / ' + duration.toFixed(2) + ' s';
      if (document.activeElement !== slider || !slider.matches(':active')) slider.value = String(t);
      playBtn.innerHTML = playing ? '&#10074;&#10074; Pause' : '&#9654; Play';
    }

    function setTime(time) {
      t = Math.min(Math.max(+time || 0, 0), duration);
      dirty = true;
    }

    function draw() {
      resize();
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

    playBtn.addEventListener('click', () => (playing ? pause() : play()));
    slider.addEventListener('input', () => setTime(slider.value));
    followBox.addEventListener('change', () => { dirty = true; });
    root.addEventListener('keydown', (e) => {
      if (e.key === ' ' && e.target.tagName !== 'BUTTON') { e.preventDefault(); playing ? pause() : play(); }
    });

    // Drag to turn the view, wheel to zoom.
    let drag = null;
    canvas.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      view.azimuth -= (e.clientX - drag.x) * 0.008;
      view.elevation = Math.min(Math.max(view.elevation + (e.clientY - drag.y) * 0.006, 0.02), 1.5);
      drag = { x: e.clientX, y: e.clientY };
      dirty = true;
    });
    canvas.addEventListener('pointerup', () => { drag = null; });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      view.distance = Math.min(Math.max(view.distance * Math.exp(e.deltaY * 0.001), 0.4), 20);
      dirty = true;
    }, { passive: false });
    window.addEventListener('resize', () => { dirty = true; });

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
