/* signtrans web player: plays the glTF asset that `signtrans player` embeds in signing.js.
 *
 * A classic script (not a module) and the asset inlined as base64, because browsers refuse
 * module scripts and fetch() from file:// pages: the folder must work opened from the disk as
 * well as from any static host, with no network request.
 *
 * The time is driven here, not by three.js's clock: every frame sets the mixer to `time`, so a
 * seek, a replay of one sign and a change of speed are exact. window.signtransPlayer is the
 * page's small API (also what the browser tests use).
 */
(function () {
  'use strict';
  var data = window.SIGNTRANS_DATA;
  var $ = function (id) { return document.getElementById(id); };
  var canvas = $('view'), playBtn = $('play'), seek = $('seek'), clock = $('clock');
  var speedIn = $('speed'), speedOut = $('speed-value'), caption = $('caption');
  var glossList = $('glosses'), statusEl = $('status'), errorEl = $('error');

  var state = { time: 0, playing: false, speed: 1, stopAt: null, duration: 0, ready: false };
  var renderer, scene, camera, controls, mixer, home = null, glossButtons = [];
  var resolveReady, rejectReady;
  var ready = new Promise(function (res, rej) { resolveReady = res; rejectReady = rej; });
  ready.catch(function () {});

  function fail(message) {
    errorEl.hidden = false;
    errorEl.textContent = message;
    statusEl.hidden = true;
    document.body.dataset.error = message;
    rejectReady(new Error(message));
  }

  function decodeBase64(text) {
    var raw = atob(text), out = new Uint8Array(raw.length);
    for (var i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
    return out.buffer;
  }

  function cueAt(cues, t) {
    for (var i = 0; i < cues.length; i++) {
      if (t >= cues[i].start && t < cues[i].end) return i;
    }
    return -1;
  }

  // -- the scene ------------------------------------------------------------------------------
  function setUp() {
    renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    scene = new THREE.Scene();
    scene.background = new THREE.Color(data.background || '#d9dde3');
    // The offline renderer's lights (render/renderer.py Lighting, linear RGB), in camera
    // terms: a key from above the camera's left, a fill from its right and a little below,
    // and a sky/ground ambient. three.js's Lambert term carries a 1/pi that the offline shader
    // does not, so the intensities are pi.
    var linear = function (r, g, b) { return new THREE.Color().setRGB(r, g, b, THREE.LinearSRGBColorSpace); };
    scene.add(new THREE.HemisphereLight(linear(0.55, 0.58, 0.65), linear(0.30, 0.27, 0.25), Math.PI));
    camera = new THREE.PerspectiveCamera(30, 16 / 9, 0.05, 50);
    scene.add(camera);
    var key = new THREE.DirectionalLight(linear(1.55, 1.5, 1.4), Math.PI);
    key.position.set(-0.45, 0.55, 0.75);
    var fill = new THREE.DirectionalLight(linear(0.42, 0.45, 0.52), Math.PI);
    fill.position.set(0.7, -0.1, 0.7);
    [key, fill].forEach(function (light) {
      camera.add(light);
      camera.add(light.target);  // at the camera: the light shines along the camera's view
    });
  }

  function resize() {
    var w = canvas.clientWidth, h = canvas.clientHeight;
    if (!w || !h) return;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }

  function useAssetCamera(gltf) {
    gltf.scene.updateMatrixWorld(true);
    var src = gltf.cameras && gltf.cameras[0];
    var target = new THREE.Vector3(0, 1, 0);
    if (src) {
      src.getWorldPosition(camera.position);
      src.getWorldQuaternion(camera.quaternion);
      camera.fov = src.fov; camera.near = src.near; camera.far = src.far;
      var t = src.userData && src.userData.target;
      if (t && t.length === 3) {
        // extras are in the asset's Z-up space: the camera's parent maps them to the scene
        target.set(t[0], t[1], t[2]).applyMatrix4(src.parent.matrixWorld);
      }
    }
    controls = new THREE.OrbitControls(camera, canvas);
    controls.target.copy(target);
    controls.enableDamping = false;
    controls.update();
    home = { position: camera.position.clone(), target: target.clone() };
    resize();
  }

  function resetView() {
    if (!home) return;
    camera.position.copy(home.position);
    controls.target.copy(home.target);
    controls.update();
  }

  function orbitBy(dAzimuth, dPolar, zoom) {
    var offset = camera.position.clone().sub(controls.target);
    var s = new THREE.Spherical().setFromVector3(offset);
    s.theta += dAzimuth;
    s.phi = Math.min(Math.PI - 0.05, Math.max(0.05, s.phi + dPolar));
    s.radius *= zoom;
    camera.position.copy(controls.target).add(new THREE.Vector3().setFromSpherical(s));
    controls.update();
  }

  // -- time -----------------------------------------------------------------------------------
  function setTime(t) {
    state.time = Math.min(Math.max(t, 0), state.duration);
    if (mixer) mixer.setTime(state.time);
    seek.value = state.time.toFixed(2);
    clock.textContent = state.time.toFixed(1) + ' s';
    var w = cueAt(data.words, state.time);
    var text = w < 0 ? '' : data.words[w].text;
    if (caption.textContent !== text) caption.textContent = text;
    var g = cueAt(data.glosses, state.time);
    glossButtons.forEach(function (b) {
      var on = Number(b.dataset.index) === g;
      if ((b.getAttribute('aria-current') === 'true') !== on) b.setAttribute('aria-current', on ? 'true' : 'false');
    });
  }

  function setPlaying(on) {
    if (on && state.time >= state.duration - 1e-6) setTime(0);
    state.playing = on;
    if (!on) state.stopAt = null;
    playBtn.textContent = on ? '❚❚' : '▶';
    playBtn.setAttribute('aria-label', on ? 'Pause' : 'Play');
    playBtn.setAttribute('aria-pressed', on ? 'true' : 'false');
    last = null;
  }

  function setSpeed(v) {
    state.speed = Math.min(1.5, Math.max(0.5, Number(v) || 1));
    speedIn.value = String(state.speed);
    speedOut.textContent = state.speed + '×';
  }

  function replay(index) {
    var cue = data.glosses[index];
    if (!cue) return;
    setTime(cue.start);
    setPlaying(true);
    state.stopAt = cue.end;
  }

  var last = null;
  function frame(now) {
    requestAnimationFrame(frame);
    if (!state.ready) return;
    if (state.playing) {
      var dt = last === null ? 0 : (now - last) / 1000;
      var t = state.time + dt * state.speed;
      var end = state.stopAt !== null ? state.stopAt : state.duration;
      if (t >= end) { setTime(end); setPlaying(false); } else setTime(t);
    }
    last = now;
    renderer.render(scene, camera);
  }

  // -- the page -------------------------------------------------------------------------------
  function buildGlosses() {
    data.glosses.forEach(function (cue, i) {
      if (cue.kind === 'pause') return;
      var li = document.createElement('li');
      var b = document.createElement('button');
      b.type = 'button';
      b.textContent = cue.text;
      b.dataset.index = String(i);
      var words = data.words.filter(function (w) { return w.start < cue.end && w.end > cue.start; })
        .map(function (w) { return w.text; }).join(' ');
      b.setAttribute('aria-label', 'Replay the sign ' + cue.text + (words ? ' (' + words + ')' : ''));
      b.setAttribute('aria-current', 'false');
      b.addEventListener('click', function () { replay(i); });
      li.appendChild(b);
      glossList.appendChild(li);
      glossButtons.push(b);
    });
  }

  function wire() {
    playBtn.addEventListener('click', function () { setPlaying(!state.playing); });
    seek.addEventListener('input', function () { setPlaying(false); setTime(Number(seek.value)); });
    speedIn.addEventListener('input', function () { setSpeed(speedIn.value); });
    $('reset-view').addEventListener('click', resetView);
    canvas.addEventListener('keydown', function (e) {
      var step = Math.PI / 36, handled = true;
      if (e.key === 'ArrowLeft') orbitBy(-step, 0, 1);
      else if (e.key === 'ArrowRight') orbitBy(step, 0, 1);
      else if (e.key === 'ArrowUp') orbitBy(0, -step, 1);
      else if (e.key === 'ArrowDown') orbitBy(0, step, 1);
      else if (e.key === '+' || e.key === '=') orbitBy(0, 0, 0.9);
      else if (e.key === '-') orbitBy(0, 0, 1 / 0.9);
      else handled = false;
      if (handled) { e.preventDefault(); e.stopPropagation(); }
    });
    document.addEventListener('keydown', function (e) {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      var tag = (e.target && e.target.tagName) || '';
      var inControl = tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA';
      var k = e.key;
      if (k === ' ' && (tag === 'BUTTON' || inControl)) return;  // the control's own action
      if (k === ' ' || k === 'k' || k === 'K') setPlaying(!state.playing);
      else if (k === 'j' || k === 'J') setTime(state.time - 1);
      else if (k === 'l' || k === 'L') setTime(state.time + 1);
      else if (k === 'Home' && !inControl) { setPlaying(false); setTime(0); }
      else if (k === '[') setSpeed(state.speed - 0.25);
      else if (k === ']') setSpeed(state.speed + 0.25);
      else return;
      e.preventDefault();
    });
    window.addEventListener('resize', function () { if (renderer) resize(); });
  }

  function start() {
    if (!data || !data.glb) { fail('The page has no signing data (signing.js is missing).'); return; }
    if (!window.THREE || !THREE.GLTFLoader) { fail('three.bundle.min.js is missing.'); return; }
    try { setUp(); } catch (e) { fail('WebGL is not available in this browser: ' + e.message); return; }
    wire();
    buildGlosses();
    new THREE.GLTFLoader().parse(decodeBase64(data.glb), '', function (gltf) {
      scene.add(gltf.scene);
      useAssetCamera(gltf);
      var clip = gltf.animations[0];
      state.duration = clip ? clip.duration : 0;
      if (clip) {
        mixer = new THREE.AnimationMixer(gltf.scene);
        var action = mixer.clipAction(clip);
        action.setLoop(THREE.LoopOnce, 1);
        action.clampWhenFinished = true;
        action.play();
      }
      seek.max = state.duration.toFixed(2);
      [playBtn, seek, speedIn, $('reset-view')].forEach(function (el) { el.disabled = false; });
      setTime(0);
      statusEl.hidden = true;
      state.ready = true;
      document.body.dataset.ready = 'true';
      resolveReady();
    }, function (err) { fail('The signing could not be loaded: ' + (err && err.message || err)); });
    requestAnimationFrame(frame);
  }

  window.signtransPlayer = {
    ready: ready,
    get time() { return state.time; },
    get playing() { return state.playing; },
    get duration() { return state.duration; },
    get speed() { return state.speed; },
    play: function () { setPlaying(true); },
    pause: function () { setPlaying(false); },
    seek: function (t) { setTime(t); },
    setSpeed: setSpeed,
    replay: replay,
    glosses: function () { return data.glosses.slice(); },
    cameraPosition: function () { return camera.position.toArray(); },
    /** The view at the current time as a PNG data URL (rendered now, so it is exact). */
    snapshot: function () { resize(); if (mixer) mixer.setTime(state.time); renderer.render(scene, camera); return canvas.toDataURL('image/png'); }
  };
  start();
})();
