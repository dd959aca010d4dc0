/*
 * gait.js - the browser page of gait (examples/web/page.html): loads the
 * embedded WebAssembly module (examples/web/web.c over the library), runs a
 * simulation chunk by chunk, draws the walker on a canvas and, when the run
 * ends, the gait cycle against Bovi et al. 2011. Plain JavaScript, no
 * dependencies. The offsets F and C mirror the enums of web.c; the stride
 * analysis's constants (points per cycle, strides skipped, body mass and
 * gravity of the model) are read from the module (examples/gaitcycle.h's).
 */
'use strict';
(function () {
  const F = {
    T: 0, DONE: 1, END_REASON: 2, END_STATUS: 3, OBJ: 4, JFAIL: 5, JVEL: 6, JHEAD: 7,
    JEFFORT: 8, SPEED: 9, DIST: 10, HS_R: 11, HS_L: 12, MET_MEAN: 13, MET_NOW: 14,
    TFALL: 15, STEPS: 16, REJECTED: 17, EVALS: 18, INCLINE: 19, LOAD: 20, TARGET: 21,
    DURATION: 22, COM_X: 23, COM_Y: 24, COM_VX: 25, TOUCH_R: 26, TOUCH_L: 27,
    MODE_R: 28, MODE_L: 29, INTEGRATOR: 30, GRF: 32, PTS: 40
  };
  const P = { HEAD: 0, HIP: 1, KNEE_R: 2, ANKLE_R: 3, HEEL_R: 4, BALL_R: 5, KNEE_L: 6,
              ANKLE_L: 7, HEEL_L: 8, BALL_L: 9, LOAD: 10 };
  const C = { STRIDES: 0, ALL_STRIDES: 1, DISCARDED: 2, TOE_OFF: 3, STRIDE_T: 4,
              STRIDE_L: 5, EXP_TOE_OFF: 6, REBOUNDS: 7, PCT: 8, DATA: 16, NVAR: 6,
              NPT: 0, SKIP: 0 /* from the module (load) */ };
  const END = { NONE: 0, TIME: 1, FALL: 2, RANGE: 3, INTEGRATOR: 4, BUDGET: 5 };
  const ST = { OK: 0, EINVAL: -1, EMAXSTEPS: -2, EMAXEVALS: -3, EHMIN: -4, EPARSE: -7 };
  const $ = (id) => document.getElementById(id);

  let ex = null;          /* the module's exports */
  let run = null;         /* the current run, or null */
  let defaultEnv = null;  /* preset 0's environment, to recognise the default gait */
  /* The model's sliders (web_set_model's arguments, in order): the input, its
   * unit's factor to web.c's value, and model.md's value (web_model_default). */
  const MODEL = [
    { id: 'm-plantar', name: 'plantarflexor strength', unit: ' %', scale: 100, def: null },
    { id: 'm-dorsi', name: 'dorsiflexor strength', unit: ' %', scale: 100, def: null },
    { id: 'm-limit', name: 'ankle dorsiflexion limit', unit: '\u00b0', scale: 1, def: null }
  ];

  /* ------------------------------------------------------------ module */

  function cstr(ptr) {
    const m = new Uint8Array(ex.memory.buffer);
    let end = ptr;
    while (m[end]) end++;
    return new TextDecoder().decode(m.subarray(ptr, end));
  }
  const frame = () => new Float64Array(ex.memory.buffer, ex.web_frame(), ex.web_frame_size());
  const statusString = (st) => cstr(ex.web_status_string(st));

  function hex(x) {
    const dv = new DataView(new ArrayBuffer(8));
    dv.setFloat64(0, x);
    return dv.getBigUint64(0).toString(16).padStart(16, '0');
  }

  async function load() {
    const b64 = $('gait-wasm').textContent.replace(/\s+/g, '');
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    /* The module imports nothing today; WASI calls, should a libc change add
     * some, fail with ENOSYS instead of breaking the page. */
    const wasi = new Proxy({}, { get: (o, name) => name === 'proc_exit'
      ? () => { throw new Error('proc_exit'); } : () => 52 });
    const { instance } = await WebAssembly.instantiate(bytes, { wasi_snapshot_preview1: wasi });
    ex = instance.exports;
    if (ex._initialize) ex._initialize();
    C.NPT = ex.web_cycle_points();
    C.SKIP = ex.web_cycle_skip();
  }

  /* ------------------------------------------------------------ inputs */

  function fillPresets() {
    const sel = $('preset');
    for (let i = 0; i < ex.web_preset_count(); i++) {
      const o = document.createElement('option');
      o.value = String(i);
      o.textContent = cstr(ex.web_preset_name(i));
      sel.appendChild(o);
    }
    sel.addEventListener('change', presetChanged);
    ex.web_preset_env(0);
    const f = frame();
    defaultEnv = [f[F.INCLINE], f[F.LOAD], f[F.TARGET], f[F.DURATION], f[F.INTEGRATOR]];
    presetChanged();
  }

  function presetChanged() {
    const i = Number($('preset').value);
    $('preset-desc').textContent = cstr(ex.web_preset_description(i));
    ex.web_preset_env(i);
    const f = frame();
    $('incline').value = String(+(f[F.INCLINE] * 180 / Math.PI).toFixed(4));
    $('load').value = String(f[F.LOAD]);
    $('speed').value = String(f[F.TARGET]);
    $('duration').value = String(f[F.DURATION]);
    $('integrator').value = String(f[F.INTEGRATOR]);
  }

  /* The sliders from the library: model.md's values and the allowed ranges. */
  function fillModel() {
    MODEL.forEach((m, k) => {
      const el = $(m.id);
      m.def = ex.web_model_default(k);
      el.min = String(+(ex.web_model_lo(k) * m.scale).toFixed(6));
      el.max = String(+(ex.web_model_hi(k) * m.scale).toFixed(6));
      el.addEventListener('input', () => { $(m.id + '-v').textContent = el.value; });
    });
    $('m-reset').addEventListener('click', resetModel);
    resetModel();
  }

  function resetModel() {
    for (const m of MODEL) {
      $(m.id).value = String(m.def * m.scale);
      $(m.id + '-v').textContent = $(m.id).value;
    }
  }

  /* web_set_model's arguments from the sliders (percent / 100 and degrees:
   * at the defaults exactly 1, 1 and 20, so the run is model.md's to the bit). */
  const modelValues = () => MODEL.map((m) => Number($(m.id).value) / m.scale);
  const modelIsDefault = (v) => v.every((x, k) => x === MODEL[k].def);
  const modelLabel = (v) => MODEL.map((m, k) => m.name + ' ' + +(v[k] * m.scale).toFixed(4) + m.unit)
    .join(', ');

  /* Reads a number input; null if it is not a finite number. */
  function num(id) {
    const s = $(id).value.trim();
    const x = s === '' ? NaN : Number(s);
    return Number.isFinite(x) ? x : null;
  }

  /* The parse error of line `line` of text in words, with the word the
   * library's reason (a static text, gait_params_parse_why) is about. */
  function parseMessage(text, line, reason) {
    const words = (text.split('\n')[line - 1] || '').split('#')[0].split(/[ \t\r]+/)
      .filter((w) => w !== '').map((w) => w.length > 40 ? w.slice(0, 40) + '...' : w);
    const name = words[0] || '', value = words[1] || '';
    if (reason.startsWith('unknown design variable')) return "unknown design variable '" + name + "'";
    if (reason.startsWith('no value')) return "no value after '" + name + "'";
    if (reason.startsWith('not a number') || reason.startsWith('not finite'))
      return "'" + value + "' is " + reason;
    if (reason.startsWith('out of range')) return 'value ' + value + ' ' + reason;
    if (reason.startsWith('trailing text')) return reason + ": '" + words.slice(2).join(' ') + "'";
    return reason;
  }

  function setStatus(text, cls) {
    $('status').textContent = text;
    $('status').className = cls;
  }

  /* -------------------------------------------------------------- runs */

  function start() {
    stop(false);
    const names = { incline: 'incline', load: 'load', speed: 'target speed', duration: 'duration' };
    const v = {};
    for (const id of Object.keys(names)) {
      v[id] = num(id);
      if (v[id] === null) {
        setStatus('Bad input: ' + names[id] + ' is not a number. Nothing was run.', 'bad');
        return;
      }
    }
    const preset = Number($('preset').value);
    /* the terrain first, through the same text buffer: a --terrain form, or
     * "x h" pairs separated by ';' (the lines of a file) */
    const tval = $('terrain') ? $('terrain').value.trim() : '';
    const ttext = new TextEncoder().encode(tval === 'flat' ? '' : tval.replace(/;/g, '\n'));
    if (ttext.length > ex.web_text_cap()) {
      setStatus('Bad input: the terrain is longer than ' + ex.web_text_cap() + ' bytes.', 'bad');
      return;
    }
    new Uint8Array(ex.memory.buffer, ex.web_text(), ttext.length).set(ttext);
    if (ex.web_terrain(ttext.length) !== ST.OK) {
      const line = ex.web_terrain_line();
      setStatus('Bad input: the terrain' + (line > 0 ? ', point ' + line : '') + ': ' +
        cstr(ex.web_terrain_why()) + '. Nothing was run.', 'bad');
      return;
    }
    const text = new TextEncoder().encode($('paramtext').value);
    if (text.length > ex.web_text_cap()) {
      setStatus('Bad input: the parameter file is longer than ' + ex.web_text_cap() + ' bytes.', 'bad');
      return;
    }
    new Uint8Array(ex.memory.buffer, ex.web_text(), text.length).set(text);
    const incline = v.incline * Math.PI / 180;
    const integrator = Number($('integrator').value);
    const mv = modelValues();
    if (ex.web_set_model(...mv) !== ST.OK) {
      setStatus('Bad input: a model slider is out of its range (' + modelLabel(mv) + '). Nothing was run.',
        'bad');
      return;
    }
    const st = ex.web_setup(preset, text.length, incline, v.load, v.speed, v.duration, integrator);
    if (st !== ST.OK) {
      let why = statusString(st);
      if (st === ST.EPARSE) {
        why = 'the parameter file, line ' + ex.web_parse_line() + ': ' +
          parseMessage($('paramtext').value, ex.web_parse_line(), cstr(ex.web_parse_why()) || why);
      } else if (st === ST.EINVAL && cstr(ex.web_model_field())) {
        /* the model's first invalid field (gait_spec_invalid) and its range */
        why = 'model field ' + cstr(ex.web_model_field()) + ' out of range (allowed: ' +
          cstr(ex.web_model_range()) + ')';
      } else if (st === ST.EINVAL && cstr(ex.web_env_field())) {
        /* the first invalid field (gait_env_invalid), its value and range */
        const field = cstr(ex.web_env_field());
        const input = { incline: 'incline', load: 'load', target_speed: 'target speed',
                        duration: 'duration' };
        const value = { incline: v.incline, load: v.load, target_speed: v.speed,
                        duration: v.duration };
        why = field === 'incline' ? 'incline = ' + v.incline + ' deg is outside (-45, 45) deg'
          : (input[field] || field) + ' = ' + (field in value ? value[field] : '?') +
            ' is outside ' + cstr(ex.web_env_range());
      }
      setStatus('Bad input: ' + why + '. Nothing was run.', 'bad');
      return;
    }
    run = {
      isDefault: preset === 0 && text.length === 0 && modelIsDefault(mv) && ttext.length === 0 &&
        [incline, v.load, v.speed, v.duration, integrator].every((x, k) => x === defaultEnv[k]),
      simTarget: 0, lastTs: null, computeMs: 0, done: false,
      label: cstr(ex.web_preset_name(preset)) + (text.length ? ' + parameter file' : '') +
        (ttext.length ? ' on terrain ' + (tval.includes(';') ? '(points)' : tval) : '') +
        (modelIsDefault(mv) ? '' : ' (model: ' + modelLabel(mv) + ')')
    };
    drawCycle();
    $('cycle-note').textContent = '(the simulation\'s curves when the run ends)';
    setStatus('Running ' + run.label + '...', 'run');
    draw();
    const r = run;
    schedule((ts) => tick(r, ts));
  }

  function stop(byUser) {
    if (!run || run.done) return;
    run.done = true;
    if (byUser) finish(true);
  }

  /* The next tick: at the next display frame in real time (a timer where the
   * page is hidden, as frames pause there); as fast as possible, at once
   * (the browser still paints between ticks, without waiting for a frame). */
  function schedule(cb) {
    if (Number($('scale').value) === 0) setTimeout(() => cb(performance.now()), 0);
    else if (document.hidden) setTimeout(() => cb(performance.now()), 16);
    else requestAnimationFrame(cb);
  }

  /* One displayed frame of run r (a tick of a run that was replaced or stopped
   * does nothing). */
  function tick(r, ts) {
    if (r !== run || r.done) return;
    const scale = Number($('scale').value);
    const t0 = performance.now();
    let done;
    if (scale === 0) {
      /* as fast as possible: about 40 ms of computing per displayed frame */
      do done = ex.web_advance(0.02); while (!done && performance.now() - t0 < 40);
    } else {
      /* at most 0.1 s of wall time per frame, so a stall is not caught up in one go */
      const dtWall = r.lastTs === null ? 0 : Math.min(ts - r.lastTs, 100) / 1000;
      r.simTarget += dtWall * scale;
      done = ex.web_advance(Math.max(r.simTarget - frame()[F.T], 0));
    }
    r.computeMs += performance.now() - t0;
    r.lastTs = ts;
    draw();
    if (done) {
      r.done = true;
      finish(false);
    } else {
      schedule((t) => tick(r, t));
    }
  }

  /* Why the run ended, in words. */
  function endText(f, byUser) {
    const t = f[F.T].toFixed(3);
    if (byUser) return 'Stopped by you at t = ' + t + ' s (objective so far).';
    switch (f[F.END_REASON]) {
      case END.TIME: return 'Finished: walked the full ' + f[F.DURATION] + ' s, no fall.';
      case END.FALL: return 'Fell at t = ' + t + ' s: the centre of mass dropped below 0.7 m.';
      case END.RANGE: return 'Fell at t = ' + t + ' s: a joint left its range (range stop).';
      case END.INTEGRATOR:
        return 'Stopped at t = ' + t + ' s: the integrator gave up (' +
          statusString(f[F.END_STATUS]) + ').';
      case END.BUDGET:
        return 'Stopped at t = ' + t + ' s by a budget, not a fall (' +
          statusString(f[F.END_STATUS]) + '); scored as a fall there.';
      default: return 'Ended at t = ' + t + ' s.';
    }
  }

  function finish(byUser) {
    const f = frame();
    const ok = !byUser && f[F.END_REASON] === END.TIME;
    setStatus(endText(f, byUser) + ' Objective ' + f[F.OBJ].toPrecision(8) + '.', ok ? 'ok' : 'bad');
    if (run.isDefault && !byUser) showBits(f[F.OBJ], 'run');
    drawCycle();
  }

  function showBits(obj, how) {
    const page = hex(obj), native = $('bits-native').textContent.trim();
    $('bits-page').textContent = page + ' (' + obj.toPrecision(17) + ', ' + how + ')';
    if (!/^[0-9a-f]{16}$/.test(native)) return;
    const dv = new DataView(new ArrayBuffer(8));
    dv.setBigUint64(0, BigInt('0x' + native));
    const n = dv.getFloat64(0);
    $('bits-cmp').textContent = page === native ? ': the same bits.'
      : ': they differ, by ' + Math.abs(obj - n).toExponential(3) + ' (relative ' +
        Math.abs((obj - n) / n).toExponential(2) + ') (docs/web.md).';
  }

  function bench() {
    stop(true);
    setStatus('Timing one evaluation of the default gait (gait_eval, 10 s simulated)...', 'run');
    setTimeout(() => {
      const t0 = performance.now();
      const obj = ex.web_eval_default();
      const ms = performance.now() - t0;
      $('bench').dataset.ms = ms.toFixed(0);
      showBits(obj, 'gait_eval');
      setStatus('One evaluation of the default gait took ' + ms.toFixed(0) + ' ms in this browser ' +
        '(objective ' + obj.toPrecision(8) + ').', 'ok');
    }, 20);
  }

  /* ------------------------------------------------------------ walker */

  function draw() {
    const cv = $('walker'), g = cv.getContext('2d');
    const f = frame();
    const W = cv.width, H = cv.height, s = 140;            /* px per m */
    const pt = (k) => [f[F.PTS + 2 * k], f[F.PTS + 2 * k + 1]];
    const hip = pt(P.HIP), inc = f[F.INCLINE];
    const ct = Math.cos(inc), st = Math.sin(inc);
    /* camera: the hip's distance along the ground, centred */
    const along = hip[0] * ct + hip[1] * st;
    const cx = along * ct, cy = along * st;
    const X = (x) => W / 2 + (x - cx) * s;
    const Y = (y) => H * 0.88 - (y - cy) * s;

    g.clearRect(0, 0, W, H);
    g.fillStyle = '#fbfbf8';
    g.fillRect(0, 0, W, H);
    /* ground: the line through the origin along (cos, sin), ticks every 0.5 m;
     * on a terrain its profile h(u) drawn on that line (u t + h n), sampled
     * every pixel (docs/terrain.md) */
    const half = W / s;
    const a0 = along - half, a1 = along + half;
    const terr = ex.web_has_terrain();
    const gp = (u) => {
      const h = terr ? ex.web_ground(u) : 0;
      return [u * ct - h * st, u * st + h * ct];
    };
    const profile = () => {
      const n = terr ? Math.ceil((a1 - a0) * s) : 1;
      for (let i = 0; i <= n; i++) {
        const p = gp(a0 + (a1 - a0) * i / n);
        if (i === 0) g.moveTo(X(p[0]), Y(p[1]));
        else g.lineTo(X(p[0]), Y(p[1]));
      }
    };
    g.beginPath();
    profile();
    g.lineTo(X(a1 * ct), H + 10);
    g.lineTo(X(a0 * ct), H + 10);
    g.closePath();
    g.fillStyle = '#e4ddcf';
    g.fill();
    g.strokeStyle = '#8a7f6a';
    g.lineWidth = 2;
    g.beginPath();
    profile();
    g.stroke();
    g.fillStyle = '#6b624f';
    g.font = '11px Helvetica, Arial, sans-serif';
    for (let m = Math.ceil(a0 * 2) / 2; m <= a1; m += 0.5) {
      const [x, y] = gp(m);
      g.beginPath();
      g.moveTo(X(x), Y(y));
      g.lineTo(X(x + 0.04 * st), Y(y - 0.04 * ct));
      g.stroke();
      if (Math.abs(m - Math.round(m)) < 1e-9) g.fillText(m.toFixed(0) + ' m', X(x) + 3, Y(y) + 18);
    }

    const seg = (a, b, color, w) => {
      g.strokeStyle = color;
      g.lineWidth = w;
      g.lineCap = 'round';
      g.beginPath();
      g.moveTo(X(a[0]), Y(a[1]));
      g.lineTo(X(b[0]), Y(b[1]));
      g.stroke();
    };
    const leg = (knee, ankle, heel, ball, color) => {
      seg(hip, pt(knee), color, 9);
      seg(pt(knee), pt(ankle), color, 7);
      g.fillStyle = color;
      g.beginPath();
      g.moveTo(X(pt(ankle)[0]), Y(pt(ankle)[1]));
      g.lineTo(X(pt(heel)[0]), Y(pt(heel)[1]));
      g.lineTo(X(pt(ball)[0]), Y(pt(ball)[1]));
      g.closePath();
      g.fill();
      for (const k of [heel, ball]) {
        g.beginPath();
        g.arc(X(pt(k)[0]), Y(pt(k)[1]), 0.01 * s, 0, 2 * Math.PI);
        g.fill();
      }
    };
    /* the far (left) leg first, lighter */
    leg(P.KNEE_L, P.ANKLE_L, P.HEEL_L, P.BALL_L, '#9db4cf');
    seg(hip, pt(P.HEAD), '#34495e', 13);
    g.fillStyle = '#34495e';
    g.beginPath();
    const head = pt(P.HEAD), ux = head[0] - hip[0], uy = head[1] - hip[1];
    const ul = Math.hypot(ux, uy) || 1;
    g.arc(X(head[0] + 0.11 * ux / ul), Y(head[1] + 0.11 * uy / ul), 0.1 * s, 0, 2 * Math.PI);
    g.fill();
    if (f[F.LOAD] > 0) {
      const l = pt(P.LOAD), r = (0.05 + 0.08 * Math.min(f[F.LOAD], 40) / 40) * s;
      g.fillStyle = '#b5651d';
      g.fillRect(X(l[0]) - r, Y(l[1]) - r, 2 * r, 2 * r);
      g.fillStyle = '#fff';
      g.font = 'bold 11px Helvetica, Arial, sans-serif';
      g.textAlign = 'center';
      g.fillText(f[F.LOAD].toFixed(0) + ' kg', X(l[0]), Y(l[1]) + 4);
      g.textAlign = 'left';
    }
    leg(P.KNEE_R, P.ANKLE_R, P.HEEL_R, P.BALL_R, '#1f4e89');

    /* GRF arrows: 1 body weight = 0.5 m */
    const k = 0.5 / (ex.web_body_mass() * ex.web_gravity());
    for (let L = 0; L < 2; L++) {
      const ft = f[F.GRF + 4 * L], fn = f[F.GRF + 4 * L + 1];
      if (!(fn > 1)) continue;
      const px = f[F.GRF + 4 * L + 2], py = f[F.GRF + 4 * L + 3];
      const vx = k * (ft * ct - fn * st), vy = k * (ft * st + fn * ct);
      arrow(g, X(px), Y(py), X(px + vx), Y(py + vy), L ? '#e08b2f' : '#c0392b');
    }

    g.fillStyle = '#222';
    g.font = '13px Helvetica, Arial, sans-serif';
    g.fillText('t = ' + f[F.T].toFixed(2) + ' s   incline ' + (inc * 180 / Math.PI).toFixed(1) +
      '\u00b0   load ' + f[F.LOAD] + ' kg   COM velocity ' + f[F.COM_VX].toFixed(2) + ' m/s', 10, 20);
    g.fillStyle = '#c0392b';
    g.fillText('\u2192 GRF right', 10, 38);
    g.fillStyle = '#e08b2f';
    g.fillText('\u2192 GRF left (1 BW = 0.5 m)', 90, 38);
    readouts(f);
  }

  function arrow(g, x0, y0, x1, y1, color) {
    const a = Math.atan2(y1 - y0, x1 - x0), h = 9;
    g.strokeStyle = g.fillStyle = color;
    g.lineWidth = 3;
    g.beginPath();
    g.moveTo(x0, y0);
    g.lineTo(x1, y1);
    g.stroke();
    g.beginPath();
    g.moveTo(x1, y1);
    g.lineTo(x1 - h * Math.cos(a - 0.4), y1 - h * Math.sin(a - 0.4));
    g.lineTo(x1 - h * Math.cos(a + 0.4), y1 - h * Math.sin(a + 0.4));
    g.closePath();
    g.fill();
  }

  function readouts(f) {
    const mass = ex.web_body_mass() + f[F.LOAD];
    const set = (id, v) => { $(id).textContent = v; };
    set('o-t', f[F.T].toFixed(3));
    set('o-obj', f[F.OBJ].toPrecision(8));
    set('o-jfail', (500000 * f[F.JFAIL]).toPrecision(6));
    set('o-jvel', (50 * f[F.JVEL]).toPrecision(6));
    set('o-jhead', (25 * f[F.JHEAD]).toPrecision(6));
    set('o-jeffort', f[F.JEFFORT].toPrecision(6));
    set('o-speed', f[F.SPEED].toFixed(3));
    set('o-hs', f[F.HS_R] + ', ' + f[F.HS_L]);
    set('o-met', (f[F.MET_NOW] / mass).toFixed(2));
    set('o-metmean', (f[F.MET_MEAN] / mass).toFixed(3));
    set('o-steps', f[F.STEPS] + ' (+' + f[F.REJECTED] + ' rejected)');
    set('o-wall', run ? (run.computeMs / 1000).toFixed(3) : '-');
  }

  /* --------------------------------------------------------- gait cycle */

  const PANELS = [
    { v: 0, title: 'Hip flexion', unit: 'deg' },
    { v: 1, title: 'Knee flexion', unit: 'deg' },
    { v: 2, title: 'Ankle dorsiflexion', unit: 'deg' },
    { v: 3, title: 'Hip extensor moment', unit: 'N m/kg' },
    { v: 4, title: 'Knee extensor moment', unit: 'N m/kg' },
    { v: 5, title: 'Ankle plantarflexor moment', unit: 'N m/kg' }
  ];

  function drawCycle() {
    const c = new Float64Array(ex.memory.buffer, ex.web_cycle(), C.DATA + C.NVAR * 4 * C.NPT);
    const n = c[C.STRIDES], cv = $('cycle'), g = cv.getContext('2d');
    g.fillStyle = '#fff';
    g.fillRect(0, 0, cv.width, cv.height);
    $('cycle-note').textContent = n > 0
      ? '(' + n + ' strides after the first ' + C.SKIP + '; stride ' + c[C.STRIDE_L].toFixed(2) + ' m in ' +
        c[C.STRIDE_T].toFixed(3) + ' s; toe-off at ' + c[C.TOE_OFF].toFixed(1) + ' %' +
        (c[C.REBOUNDS] > 0 ? '; ' + c[C.REBOUNDS] + ' right heel rebound' +
          (c[C.REBOUNDS] === 1 ? '' : 's') + ', no stride' : '') + ')'
      : '(no stride left after skipping the first ' + C.SKIP + ': experimental data only)';
    legend(g, 20, 16);
    PANELS.forEach((p, k) => panel(g, c, p, 20 + 315 * (k % 3), 52 + 250 * Math.floor(k / 3),
      n > 0));
  }

  function panel(g, c, p, x0, y0, have) {
    const N = C.NPT, d = C.DATA + p.v * 4 * N, w = 270, h = 180, top = y0 + 22;
    const sm = c.subarray(d, d + N), ss = c.subarray(d + N, d + 2 * N);
    const em = c.subarray(d + 2 * N, d + 3 * N), es = c.subarray(d + 3 * N, d + 4 * N);
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < N; i++) {
      lo = Math.min(lo, em[i] - es[i]);
      hi = Math.max(hi, em[i] + es[i]);
      if (have) { lo = Math.min(lo, sm[i] - ss[i]); hi = Math.max(hi, sm[i] + ss[i]); }
    }
    const pad = 0.05 * (hi - lo || 1);
    lo -= pad; hi += pad;
    const X = (i) => x0 + 40 + (w - 40) * i / (N - 1);
    const Y = (y) => top + h - h * (y - lo) / (hi - lo);
    g.fillStyle = '#222';
    g.font = 'bold 13px Helvetica, Arial, sans-serif';
    g.fillText(p.title + ', ' + p.unit + (p.v === 2 ? ' (data +20\u00b0)' : ''), x0, y0);
    g.font = '11px Helvetica, Arial, sans-serif';
    if (have) {
      g.fillStyle = '#1f4e89';
      g.fillText(c[C.PCT + p.v].toFixed(0) + ' % of the cycle within 1 SD', x0, y0 + 14);
    }
    /* axes, ticks */
    g.strokeStyle = '#999';
    g.lineWidth = 1;
    g.strokeRect(X(0), top, w - 40, h);
    g.fillStyle = '#555';
    const step = niceStep((hi - lo) / 4);
    for (let y = Math.ceil(lo / step) * step; y <= hi; y += step) {
      g.beginPath(); g.moveTo(X(0) - 4, Y(y)); g.lineTo(X(0), Y(y)); g.stroke();
      g.fillText(+y.toFixed(6) + '', x0, Y(y) + 4);
    }
    for (let q = 0; q <= 100; q += 25) g.fillText(q + '', X(q) - 6, top + h + 13);
    g.fillText('% gait cycle', X(38), top + h + 26);
    if (lo < 0 && hi > 0) {
      g.strokeStyle = '#ddd';
      g.beginPath(); g.moveTo(X(0), Y(0)); g.lineTo(X(100), Y(0)); g.stroke();
    }
    band(g, X, Y, em, es, 'rgba(120,120,120,0.30)');
    line(g, X, Y, em, '#555', 1.3, [5, 3]);
    vline(g, X(c[C.EXP_TOE_OFF]), top, h, '#555');
    if (!have) return;
    band(g, X, Y, sm, ss, 'rgba(31,78,137,0.18)');
    line(g, X, Y, sm, '#1f4e89', 2.2, []);
    if (c[C.TOE_OFF] >= 0) vline(g, X(c[C.TOE_OFF]), top, h, '#1f4e89');
  }

  function legend(g, x, y) {
    g.font = '12px Helvetica, Arial, sans-serif';
    g.fillStyle = 'rgba(120,120,120,0.30)';
    g.fillRect(x, y - 9, 26, 12);
    line(g, (i) => x + 26 * i, () => y - 3, [0, 1], '#555', 1.3, [5, 3]);
    g.fillStyle = '#222';
    g.fillText('Bovi et al. 2011, mean \u00b1 1 SD', x + 32, y);
    x += 230;
    g.fillStyle = 'rgba(31,78,137,0.18)';
    g.fillRect(x, y - 9, 26, 12);
    line(g, (i) => x + 26 * i, () => y - 3, [0, 1], '#1f4e89', 2.2, []);
    g.fillStyle = '#222';
    g.fillText('simulation, mean \u00b1 1 SD across strides', x + 32, y);
    x += 290;
    vline(g, x + 4, y - 11, 14, '#555');
    vline(g, x + 12, y - 11, 14, '#1f4e89');
    g.fillStyle = '#222';
    g.fillText('toe-off (experiment, simulation)', x + 20, y);
  }

  function niceStep(x) {
    const e = Math.pow(10, Math.floor(Math.log10(x)));
    const m = x / e;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * e;
  }

  function band(g, X, Y, m, s, color) {
    g.fillStyle = color;
    g.beginPath();
    for (let i = 0; i < m.length; i++) g.lineTo(X(i), Y(m[i] + s[i]));
    for (let i = m.length - 1; i >= 0; i--) g.lineTo(X(i), Y(m[i] - s[i]));
    g.closePath();
    g.fill();
  }

  function line(g, X, Y, m, color, width, dash) {
    g.strokeStyle = color;
    g.lineWidth = width;
    g.setLineDash(dash);
    g.beginPath();
    for (let i = 0; i < m.length; i++) g.lineTo(X(i), Y(m[i]));
    g.stroke();
    g.setLineDash([]);
  }

  function vline(g, x, top, h, color) {
    g.strokeStyle = color;
    g.lineWidth = 1.2;
    g.setLineDash([2, 3]);
    g.beginPath(); g.moveTo(x, top); g.lineTo(x, top + h); g.stroke();
    g.setLineDash([]);
  }

  /* -------------------------------------------------------------- start */

  load().then(() => {
    $('version').textContent = cstr(ex.web_version());
    fillPresets();
    fillModel();
    $('run').addEventListener('click', start);
    $('stop').addEventListener('click', () => stop(true));
    $('bench').addEventListener('click', bench);
    ex.web_setup(0, 0, ...defaultEnv);
    draw();
    drawCycle();
    $('cycle-note').textContent = '(after the run)';
    setStatus('Ready: choose a gait and press Run.', 'run');
    document.body.dataset.ready = '1';
    /* The default gait starts at once, in real time; gait.html#fast runs it as
     * fast as possible, gait.html#idle waits for Run. */
    if (location.hash.indexOf('fast') >= 0) $('scale').value = '0';
    if (location.hash.indexOf('idle') < 0) start();
  }, (err) => setStatus('Error: the WebAssembly module did not load (' + err + ').', 'bad'));
})();
