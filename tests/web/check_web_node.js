/*
 * check_web_node.js PAGE NATIVE_TXT - the browser page without a browser, in
 * Node (>= 18): where chromium is missing this is what can be tested of
 * build/web/gait.html (docs/web.md). Two parts:
 *
 *  1. The module embedded in the page, driven as gait.js drives it: the
 *     default run (preset 0, the sliders at model.md's values) must give the
 *     native build's bits (objective_hex of NATIVE_TXT, tests/web/native.c),
 *     the model sliders moved (web_set_model 0.6, 0.8, 30) native's
 *     model_objective_hex, and back at the defaults the default bits again;
 *     sliders out of range are refused; on the terrain "step:-0.1@5"
 *     (web_terrain) native's terrain_objective_hex, a fall; a bad terrain
 *     refused with its reason; the stride analysis's constants the page
 *     reads from the module (web_cycle_points, web_cycle_skip,
 *     web_body_mass, web_gravity) native's; no WASI import is called.
 *  2. The page's own script (gait.js, inline in the page) against a stub DOM
 *     (elements that hold value and textContent, a canvas context that
 *     accepts every call): opened as gait.html#fast it runs the default gait
 *     and must say "no fall" and "the same bits"; then the plantarflexor
 *     slider at 20 % and the dorsiflexion limit at 40 deg must run a
 *     different, labelled model. Any exception fails.
 *
 * Prints "check_web_node: N passed, N failed"; exit 1 on a failure. Run by
 * `make check-web-node` (examples/web/web.mk). Not a substitute for
 * check_web.py: nothing is drawn or laid out here.
 */
'use strict';
const fs = require('fs');

const [pagePath, nativePath] = process.argv.slice(2);
let passed = 0, failed = 0;
function check(cond, what) {
  if (cond) passed++;
  else { failed++; console.log('FAIL check_web_node: ' + what); }
}
const html = fs.readFileSync(pagePath, 'utf8');
const native = Object.fromEntries(fs.readFileSync(nativePath, 'utf8').trim().split('\n')
  .map((l) => [l.slice(0, l.indexOf(' ')), l.slice(l.indexOf(' ') + 1)]));
const hex = (x) => {
  const dv = new DataView(new ArrayBuffer(8));
  dv.setFloat64(0, x);
  return dv.getBigUint64(0).toString(16).padStart(16, '0');
};
const b64 = html.split('<script id="gait-wasm" type="application/octet-stream">')[1].split('</script>')[0]
  .replace(/\s+/g, '');
const script = html.split('<script>\n').pop().split('</script>')[0];

async function moduleTests() {
  const calls = [];  /* the module imports wasi-libc's stdio and must never call it */
  const wasi = new Proxy({}, { get: (o, name) => () => { calls.push(name); return 52; } });
  const { instance } = await WebAssembly.instantiate(Buffer.from(b64, 'base64'),
    { wasi_snapshot_preview1: wasi });
  const ex = instance.exports;
  if (ex._initialize) ex._initialize();
  const frame = () => new Float64Array(ex.memory.buffer, ex.web_frame(), ex.web_frame_size());
  const runOnce = (model) => {
    check(ex.web_set_model(...model) === 0, 'web_set_model ' + model);
    ex.web_preset_env(0);
    const f = frame();
    const env = [f[19], f[20], f[21], f[22], f[30]];
    check(ex.web_setup(0, 0, ...env) === 0, 'web_setup');
    while (!ex.web_advance(0.02)) { /* as the page does, as fast as possible */ }
    const g = frame();
    return { hex: hex(g[4]), hs: g[11] + ' ' + g[12] };
  };
  const consts = [ex.web_cycle_points(), ex.web_cycle_skip(), ex.web_body_mass(), ex.web_gravity()];
  check(consts.join() === [native.cycle_points, native.cycle_skip, native.body_mass, native.gravity].map(Number).join(),
    'the stride analysis constants ' + consts + ', native ' +
    [native.cycle_points, native.cycle_skip, native.body_mass, native.gravity]);
  const defaults = [0, 1, 2].map((k) => ex.web_model_default(k));
  check(defaults.join() === '1,1,20', 'model.md\'s slider values ' + defaults);
  const d = runOnce(defaults);
  check(d.hex === native.objective_hex, 'default run: wasm ' + d.hex + ', native ' + native.objective_hex);
  check(d.hs === native.heel_strikes, 'heel strikes ' + d.hs + ', native ' + native.heel_strikes);
  const m = runOnce([0.6, 0.8, 30]);
  check(m.hex === native.model_objective_hex && m.hex !== d.hex,
    'model run: wasm ' + m.hex + ', native ' + native.model_objective_hex);
  check(m.hs === native.model_heel_strikes, 'model heel strikes ' + m.hs);
  check(runOnce(defaults).hex === d.hex, 'back at the defaults: the default bits');
  check(ex.web_set_model(0.1, 1, 20) === -1 && ex.web_set_model(1, 1, 9) === -1 &&
        ex.web_set_model(NaN, 1, 20) === -1, 'sliders out of range refused');
  const cstr = (ptr) => {
    const b = new Uint8Array(ex.memory.buffer, ptr);
    let n = 0;
    while (b[n]) n++;
    return new TextDecoder().decode(b.subarray(0, n));
  };
  const putText = (t) => {
    const u = new TextEncoder().encode(t);
    new Uint8Array(ex.memory.buffer, ex.web_text(), u.length).set(u);
    return u.length;
  };
  check(ex.web_terrain(putText('step:-0.1@5')) === 0, 'web_terrain step:-0.1@5');
  const t = runOnce(defaults);
  check(t.hex === native.terrain_objective_hex && frame()[2] === 2,
    'terrain run: wasm ' + t.hex + ', native ' + native.terrain_objective_hex + ', end ' + frame()[2]);
  check(ex.web_terrain(putText('step:1')) === -7 && /a step is/.test(cstr(ex.web_terrain_why())),
    'a bad terrain form refused: ' + cstr(ex.web_terrain_why()));
  check(ex.web_terrain(putText('0 0\n1 0.01\n0.5 0')) === -7 && ex.web_terrain_line() === 3,
    'unsorted points refused at line 3');
  check(ex.web_terrain(0) === 0 && runOnce(defaults).hex === d.hex, 'flat again: the default bits');
  check(calls.length === 0, 'no WASI calls: ' + calls.join());
}

/* ------------------------------------------------------- the stub DOM */

function pageTests() {
  return new Promise((resolve) => {
    const els = {};
    const ctx = new Proxy({}, { get: (o, k) => k in o ? o[k] : () => ({}), set: (o, k, v) => { o[k] = v; return true; } });
    const el = (id) => els[id] || (els[id] = {
      id, value: '', textContent: '', className: '', dataset: {}, width: 960, height: 360,
      listeners: {}, children: [],
      addEventListener(type, fn) { this.listeners[type] = fn; },
      appendChild(c) { this.children.push(c); if (this.value === '') this.value = c.value; },
      getContext: () => ctx
    });
    /* the inputs' initial values, as page.html sets them */
    for (const m of html.matchAll(/<input id="([^"]+)"[^>]*?value="([^"]*)"/g)) el(m[1]).value = m[2];
    el('integrator').value = '0';
    el('scale').value = '1';
    el('gait-wasm').textContent = b64;
    el('paramtext').value = '';
    el('bits-native').textContent = html.match(/<span class="mono" id="bits-native">([^<]*)</)[1];
    const errors = [];
    const sandbox = {
      document: { getElementById: el, createElement: () => ({ value: '', textContent: '' }),
                  hidden: false, body: { dataset: {} } },
      location: { hash: '#fast' },
      requestAnimationFrame: (cb) => setTimeout(() => cb(performance.now()), 0),
      setTimeout, performance, TextEncoder, TextDecoder, atob, WebAssembly, Proxy, console
    };
    const fn = new Function(...Object.keys(sandbox), script);
    const status = () => el('status').textContent;
    const waitFor = (pred, then, t0 = Date.now()) => {
      if (pred()) then();
      else if (Date.now() - t0 > 600000) { check(false, 'timed out: ' + status()); resolve(); }
      else setTimeout(() => waitFor(pred, then, t0), 50);
    };
    const ended = () => /^(Finished|Fell|Stopped|Bad input)/.test(status());
    process.on('uncaughtException', (e) => errors.push(e));
    fn(...Object.values(sandbox));
    waitFor(ended, () => {
      check(/no fall/.test(status()), 'default run: ' + status());
      check(el('bits-cmp').textContent === ': the same bits.', 'the same bits: ' + el('bits-cmp').textContent +
        ' ' + el('bits-page').textContent);
      check(el('m-plantar').value === '100' && el('m-dorsi').value === '100' && el('m-limit').value === '20',
        'sliders at model.md\'s values');
      check(el('m-plantar').min === '20' && el('m-plantar').max === '100' && el('m-limit').min === '10' &&
        el('m-limit').max === '40', 'slider ranges from the library');
      const before = el('o-obj').textContent;
      el('m-plantar').value = '20';
      el('m-limit').value = '40';
      el('bits-page').textContent = '';
      el('run').listeners.click();
      check(/model: plantarflexor strength 20 %, dorsiflexor strength 100 %, ankle dorsiflexion limit 40/
        .test(status()), 'the model in the status line: ' + status());
      waitFor(ended, () => {
        check(el('o-obj').textContent !== before, 'the model changed the objective: ' +
          el('o-obj').textContent + ' vs ' + before);
        check(el('bits-page').textContent === '', 'a model run is not compared with native');
        console.log('check_web_node: model run: ' + status());
        el('m-reset').listeners.click();
        check(el('m-plantar').value === '100' && el('m-limit').value === '20', 'reset to model.md\'s');
        /* a terrain: labelled, drawn (no exception), the default gait falls */
        check(el('terrain').value === 'flat', 'the terrain input starts flat');
        el('terrain').value = 'step:1';
        el('run').listeners.click();
        check(/^Bad input: the terrain: a step is step:H@X/.test(status()), 'a bad terrain: ' + status());
        el('terrain').value = 'step:-0.1@5';
        el('run').listeners.click();
        check(/on terrain step:-0.1@5/.test(status()), 'the terrain in the status line: ' + status());
        waitFor(ended, () => {
          check(/^Fell/.test(status()), 'on a 10 cm step-down the default gait falls: ' + status());
          el('terrain').value = 'flat';
          check(errors.length === 0, 'no exceptions: ' + errors.join('; '));
          resolve();
        });
      });
    });
  });
}

moduleTests().then(pageTests).then(() => {
  console.log('check_web_node: ' + passed + ' passed, ' + failed + ' failed');
  process.exit(failed ? 1 : 0);
}, (e) => { console.log('FAIL check_web_node: ' + (e && e.stack || e)); process.exit(1); });
