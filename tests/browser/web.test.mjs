// Headless Chromium test of the rins-explorer web build. Run by scripts/test-web.sh, which
// builds dist/, serves it on 127.0.0.1 and passes the address:
//
//   node web.test.mjs --url http://127.0.0.1:PORT/ --out DIR [--chromium /usr/bin/chromium]
//
// egui draws everything into one canvas, so the checks read pixels of screenshots: the app
// must draw (not a blank canvas), its 3D view and plots must have content, a control must
// change the plots, a #s=... link must reproduce its scenario, and a broken link must show a
// notice without an error. Any console.error, page error or request off 127.0.0.1 fails it.
//
// Prints one line per check, then 'N passed, N failed'; exits 1 on any failure.

import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import fs from 'node:fs';
import zlib from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..', '..');

function arg(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

const BASE_URL = arg('url', process.env.RINS_WEB_URL);
const OUT_DIR = path.resolve(arg('out', path.join(ROOT, 'target', 'browser-screenshots')));
const CHROMIUM = arg('chromium', process.env.CHROMIUM || '/usr/bin/chromium');
const DIST = arg('dist', null);
const FIRST_FRAME_TIMEOUT_MS = 30_000;
// Targets: the first frame within 3 s of navigation, the module at most 3 MB gzipped.
const FIRST_FRAME_BUDGET_MS = Number(process.env.RINS_FIRST_FRAME_BUDGET_MS || 3000);
const WASM_GZIP_BUDGET_BYTES = 3_000_000;
// The long session (issue 11.5): seconds of fastest playback, and what the heaps may grow by
// after the warm-up (a leak of a frame's worth, thousands of frames, would be far more).
const SOAK_S = Number(process.env.RINS_WEB_SOAK_S || 90);
const SOAK_GROWTH_BUDGET_BYTES = 4 << 20;
// The timing target is reported (a WARN line) unless RINS_STRICT_TIMING=1 makes it a check: on
// a loaded 2-core machine a software-rendered first frame can miss it through no fault here.
const STRICT_TIMING = process.env.RINS_STRICT_TIMING === '1';
const VIEWPORT = { width: 1440, height: 900 };

// Issue 8 and 11's limits for work the page does between frames: a task (a frame's update) at
// most FRAME_BUDGET_MS, the whole sensitivity matrix within MATRIX_BUDGET_MS.
const FRAME_BUDGET_MS = Number(process.env.RINS_FRAME_BUDGET_MS || 50);
const MATRIX_BUDGET_MS = Number(process.env.RINS_MATRIX_BUDGET_MS || 3000);
const SLOW_RUN_TIMEOUT_MS = 120_000;
// A scheme whose net turn per period (1.414... deg) never brings the IMU back to its start,
// with a gyro scale-factor asymmetry (whose |w| keeps it off the closed form of such schemes):
// 2 h at 1000 deg/s is 20,000 periods of 13 quadrature pieces, walked one by one (about a
// second of engine work in wasm, spread over many frames).
const SLOW_RUN_TOML = `name = "never returns, 1000 deg/s"
latitude_deg = 30.0

[gyro_mounting_arcsec]
zx = 10.0

[gyro_scale_asymmetry_ppm]
x = 10.0

[imu]
tilt_deg = 45.0

[scheme]
preset = "custom"
steps = [{ axis = "outer", angle_deg = 361.41421356, rate_deg_s = 1000.0 }]

[run]
duration_h = 2.0
`;
// The benches' design scenario (benches/design.toml): 72 h of four-position rotate-stop with 15
// terms carrying a sigma; its matrix is 27 terms x 6 schemes, 162 runs of 72 h.
const MATRIX_TOML = fs.readFileSync(path.join(ROOT, 'benches', 'design.toml'), 'utf8');
// Collects the page's long tasks (over 50 ms: the Long Tasks API's threshold).
const LONG_TASKS = `window.__rinsLongTasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__rinsLongTasks.push({ start: e.startTime, ms: e.duration });
  }).observe({ type: 'longtask', buffered: true });`;

if (!BASE_URL) {
  console.error('usage: node web.test.mjs --url http://127.0.0.1:PORT/ [--out DIR]');
  process.exit(2);
}
const BASE = new URL(BASE_URL);
if (BASE.hostname !== '127.0.0.1') {
  console.error(`web.test: refusing to test ${BASE_URL}: only 127.0.0.1 is allowed`);
  process.exit(2);
}
fs.mkdirSync(OUT_DIR, { recursive: true });

// ---------------------------------------------------------------------------------------------
// Scenario links, made here as the app makes them: `s=` + base64url (no padding) of the TOML.

function fragmentOf(toml) {
  return 's=' + Buffer.from(toml, 'utf8').toString('base64url');
}

const LINK_SCENARIO_FILE = path.join(ROOT, 'assets', 'scenarios', 'sec4_four_position.toml');
const LINK_FRAGMENT = fragmentOf(fs.readFileSync(LINK_SCENARIO_FILE, 'utf8'));
const BROKEN_FRAGMENT = 's=%%%garbage';

// ---------------------------------------------------------------------------------------------
// Pixels.

function decode(buffer) {
  return PNG.sync.read(buffer);
}

/** A rectangle in CSS pixels (= screenshot pixels: deviceScaleFactor 1). */
function rect(x, y, w, h) {
  return { x: Math.round(x), y: Math.round(y), w: Math.round(w), h: Math.round(h) };
}

function clampRect(img, r) {
  const x0 = Math.max(0, Math.min(img.width, r.x));
  const y0 = Math.max(0, Math.min(img.height, r.y));
  const x1 = Math.max(x0, Math.min(img.width, r.x + r.w));
  const y1 = Math.max(y0, Math.min(img.height, r.y + r.h));
  return { x0, y0, x1, y1 };
}

/** Distinct colours, the most common colour's share, and how many pixels differ from it. */
function stats(img, r = rect(0, 0, img.width, img.height)) {
  const { x0, y0, x1, y1 } = clampRect(img, r);
  const counts = new Map();
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      const key = (img.data[i] << 16) | (img.data[i + 1] << 8) | img.data[i + 2];
      counts.set(key, (counts.get(key) || 0) + 1);
    }
  }
  const total = Math.max(1, (x1 - x0) * (y1 - y0));
  let top = 0;
  let topKey = 0;
  for (const [k, n] of counts) {
    if (n > top) {
      top = n;
      topKey = k;
    }
  }
  return {
    distinct: counts.size,
    background: '#' + topKey.toString(16).padStart(6, '0'),
    foreground: (total - top) / total,
    total,
  };
}

/** Share of the pixels of `r` whose colour differs (any channel by more than `tol`). */
function diff(a, b, r = rect(0, 0, a.width, a.height), tol = 24) {
  const { x0, y0, x1, y1 } = clampRect(a, r);
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * a.width + x) * 4;
      if (
        Math.abs(a.data[i] - b.data[i]) > tol ||
        Math.abs(a.data[i + 1] - b.data[i + 1]) > tol ||
        Math.abs(a.data[i + 2] - b.data[i + 2]) > tol
      ) {
        n++;
      }
    }
  }
  return n / Math.max(1, (x1 - x0) * (y1 - y0));
}

function fmtPct(x) {
  return (100 * x).toFixed(2) + '%';
}

// ---------------------------------------------------------------------------------------------
// The checks' bookkeeping.

const results = [];
function check(name, ok, detail = '') {
  results.push({ name, ok });
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` (${detail})` : ''}`);
  return ok;
}

const problems = []; // console errors, page errors, refused requests: each fails the run
const timings = {};

async function save(page, name, buffer) {
  const file = path.join(OUT_DIR, `${name}.png`);
  fs.writeFileSync(file, buffer ?? (await page.screenshot()));
  return file;
}

// ---------------------------------------------------------------------------------------------
// Pages.

/**
 * Opens `BASE#fragment` in a fresh context (empty local storage: the app persists its state
 * there; requests off the test server refused; console and page errors recorded).
 * Returns { context, page, url } once the navigation has committed.
 */
async function open(browser, name, fragment, { initScript, viewport = VIEWPORT, hasTouch = false } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch });
  await context.route('**/*', (route) => {
    const url = new URL(route.request().url());
    if (url.hostname === '127.0.0.1' && url.port === BASE.port) return route.continue();
    problems.push(`${name}: request off the test server refused: ${url.href}`);
    return route.abort('blockedbyclient');
  });
  // Notes when the app's first frame is painted: the end of the first animation-frame callback
  // that issues a WebGL draw call (eframe paints in its animation frame).
  await context.addInitScript(() => {
    let drew = false;
    for (const C of [window.WebGL2RenderingContext, window.WebGLRenderingContext]) {
      if (!C) continue;
      for (const m of ['drawArrays', 'drawElements', 'drawArraysInstanced',
        'drawElementsInstanced', 'drawRangeElements']) {
        const f = C.prototype[m];
        if (f) C.prototype[m] = function (...a) { drew = true; return f.apply(this, a); };
      }
    }
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) =>
      raf((ts) => {
        drew = false;
        try {
          cb(ts);
        } finally {
          if (drew && window.__rinsFirstPaint === undefined) {
            window.__rinsFirstPaint = performance.now();
          }
        }
      });
  });
  if (initScript) await context.addInitScript(initScript);
  const page = await context.newPage();
  page.on('console', (msg) => {
    const text = msg.text();
    if (msg.type() === 'error') problems.push(`${name}: console.error: ${text}`);
    else if (msg.type() === 'warning') console.log(`     [${name}] console.warn: ${text}`);
  });
  page.on('pageerror', (err) => problems.push(`${name}: page error: ${err.message}`));
  page.on('crash', () => problems.push(`${name}: the page crashed`));

  const url = new URL(BASE.href);
  url.hash = fragment ? '#' + fragment : '';
  await page.goto(url.href, { waitUntil: 'commit' });
  return { context, page, url: url.href };
}

/** Polls screenshots until the app has drawn (loading indicator gone, canvas not uniform). */
async function waitForFirstFrame(page, name) {
  const deadline = Date.now() + FIRST_FRAME_TIMEOUT_MS;
  for (;;) {
    // Right after the navigation commits the document may not exist yet, or be replaced
    // while this runs: such a poll counts as "still loading".
    const state = await page.evaluate(() => ({
      started: document.documentElement?.dataset?.rinsStarted ?? null,
      loading: !document.getElementById('rins-loading')?.hidden,
      message: document.getElementById('rins-message')?.hidden === false
        ? document.getElementById('rins-message').textContent
        : null,
      timeOrigin: performance.timeOrigin,
    })).catch(() => ({ started: null, loading: true, message: null, timeOrigin: 0 }));
    if (state.message !== null) {
      return { ok: false, why: `the page shows: ${state.message}` };
    }
    if (!state.loading) {
      const buffer = await page.screenshot();
      const shotAt = Date.now();
      const img = decode(buffer);
      const s = stats(img);
      if (s.distinct >= 4 && s.foreground > 0.0002) {
        const startedMs = state.started === null ? null : Number(state.started);
        const paintedMs = await page.evaluate(() => window.__rinsFirstPaint ?? null);
        return {
          ok: true,
          img,
          buffer,
          // Upper bound: the pixels were in this screenshot, taken by shotAt.
          visibleMs: shotAt - state.timeOrigin,
          // When the app's first frame was painted (its animation frame ended).
          paintedMs,
          startedMs,
        };
      }
    }
    if (Date.now() > deadline) {
      await save(page, `${name}-timeout`);
      return { ok: false, why: `no frame within ${FIRST_FRAME_TIMEOUT_MS / 1000} s` };
    }
    await page.waitForTimeout(50);
  }
}

/**
 * Waits until two screenshots 400 ms apart agree outside `ignore` (the animated 3D view), at
 * most `maxMs`. Returns the last screenshot.
 */
async function settle(page, { ignore = null, maxMs = 8000 } = {}) {
  const deadline = Date.now() + maxMs;
  let prev = decode(await page.screenshot());
  for (;;) {
    await page.waitForTimeout(400);
    const buffer = await page.screenshot();
    const img = decode(buffer);
    const changed = diffOutside(prev, img, ignore);
    if (changed < 0.0005 || Date.now() > deadline) return { img, buffer, changed };
    prev = img;
  }
}

function diffOutside(a, b, ignore) {
  if (!ignore) return diff(a, b);
  // Whole image minus the ignored rectangle: the four bands around it.
  const W = a.width;
  const H = a.height;
  const bands = [
    rect(0, 0, W, ignore.y),
    rect(0, ignore.y + ignore.h, W, H - ignore.y - ignore.h),
    rect(0, ignore.y, ignore.x, ignore.h),
    rect(ignore.x + ignore.w, ignore.y, W - ignore.x - ignore.w, ignore.h),
  ];
  let n = 0;
  let total = 0;
  for (const r of bands) {
    const area = Math.max(0, r.w) * Math.max(0, r.h);
    if (area === 0) continue;
    n += diff(a, b, r) * area;
    total += area;
  }
  return n / Math.max(1, total);
}

// ---------------------------------------------------------------------------------------------
// The app's layout in a VIEWPORT-sized page (egui lays out deterministically): a top bar with
// the notice, the controls panel on the left, lessons on the right, the time bar at the
// bottom, and in the middle the 3D view above four plots. Coordinates in CSS pixels.

const LAYOUT = {
  topBar: rect(0, 0, VIEWPORT.width, 34),
  // Fallbacks; findLayout() measures the real ones from a screenshot.
  view3d: rect(390, 70, 700, 360),
  plots: rect(390, 445, 700, 400),
  // The "Sensitivity matrix" tab of the central panel's tab strip.
  sensitivityTab: { x: 590, y: 51 },
  // Where the mouse rests between actions: the empty lower part of the lessons panel.
  rest: { x: 1300, y: 860 },
  // The gyro mounting angle eta_xz's drag value in the controls panel: dragged right.
  control: { x: 170, y: 142, dx: 150 },
};

function px(img, x, y) {
  const i = (y * img.width + x) * 4;
  return [img.data[i], img.data[i + 1], img.data[i + 2]];
}
const luma = ([r, g, b]) => 0.299 * r + 0.587 * g + 0.114 * b;
const same = (a, b) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

/**
 * The middle column's 3D view (a dark rectangle) and plots (below it), measured: the panels'
 * widths follow their content, so fixed coordinates would drift.
 */
function findLayout(img) {
  // Row 100 crosses the 3D view's dark background: the longest run of dark pixels (gaps of
  // up to 12 px bridged, for the lines drawn over it) is the view's width.
  const y = 100;
  let best = null;
  let run = null;
  let gap = 0;
  for (let x = 0; x < img.width; x++) {
    if (luma(px(img, x, y)) < 50) {
      if (!run) run = { x0: x, x1: x };
      run.x1 = x;
      gap = 0;
    } else if (run && ++gap > 12) {
      if (!best || run.x1 - run.x0 > best.x1 - best.x0) best = run;
      run = null;
    }
  }
  if (run && (!best || run.x1 - run.x0 > best.x1 - best.x0)) best = run;
  if (!best || best.x1 - best.x0 < 200) return null;
  const { x0, x1 } = best;
  let top = y;
  while (top > 0 && luma(px(img, x0 + 3, top - 1)) < 50) top--;
  let bottom = y;
  while (bottom < img.height - 1 && luma(px(img, x0 + 3, bottom + 1)) < 50) bottom++;
  return {
    view3d: rect(x0, top, x1 - x0 + 1, bottom - top + 1),
    plots: rect(x0, bottom + 8, x1 - x0 + 1, img.height - 52 - (bottom + 8)),
    left: x0,
  };
}

/** The time bar's first two buttons (play/pause, restart), left to right, as click points. */
function findTimeButtons(img, left) {
  for (let y = img.height - 28; y < img.height - 4; y++) {
    const bg = px(img, Math.max(0, left - 4), y);
    const runs = [];
    let start = -1;
    for (let x = left - 4; x < left + 400 && x < img.width; x++) {
      const c = px(img, x, y);
      const inButton = !same(c, bg) && Math.abs(luma(c) - luma(bg)) < 40;
      if (inButton && start < 0) start = x;
      if (!inButton && start >= 0) {
        if (x - start >= 25) runs.push({ x: Math.round((start + x) / 2), y });
        start = -1;
      }
    }
    if (runs.length >= 2) return runs.slice(0, 2);
  }
  return null;
}

/** Stops the gimbal animation at t = 0 so that screenshots are reproducible. */
async function pauseAtZero(page, name) {
  for (const which of [0, 1]) {
    const buffer = await page.screenshot();
    const img = decode(buffer);
    const layout = findLayout(img);
    // The time bar spans the whole window: its buttons start at its left edge.
    const buttons = layout && findTimeButtons(img, 8);
    if (!buttons) {
      await save(page, `${name}-layout-not-found`, buffer);
      return false;
    }
    if (which === 0) {
      LAYOUT.view3d = layout.view3d;
      LAYOUT.plots = layout.plots;
    }
    await page.mouse.click(buttons[which].x, buttons[which].y);
    await page.mouse.move(LAYOUT.rest.x, LAYOUT.rest.y);
    await page.waitForTimeout(300);
  }
  return true;
}

async function dragControl(page) {
  const c = LAYOUT.control;
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(c.x + (c.dx * i) / 10, c.y);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await page.mouse.move(LAYOUT.rest.x, LAYOUT.rest.y);
}

/** Colourful pixels (plot lines, the shaded model), a share of the region. */
function colourful(img, r) {
  const { x0, y0, x1, y1 } = clampRect(img, r);
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      const mx = Math.max(img.data[i], img.data[i + 1], img.data[i + 2]);
      const mn = Math.min(img.data[i], img.data[i + 1], img.data[i + 2]);
      if (mx - mn > 60) n++;
    }
  }
  return n / Math.max(1, (x1 - x0) * (y1 - y0));
}

/**
 * Reads the app's status (window.__rinsStatus, src/web.rs `status`) every 100 ms until `done`
 * holds or `timeoutMs` passes: the readings, whether it got there, and when (ms).
 */
async function watchStatus(page, done, timeoutMs) {
  const seen = [];
  const t0 = Date.now();
  for (;;) {
    const s = await page.evaluate(() => (window.__rinsStatus ? window.__rinsStatus() : null));
    seen.push(s);
    if (done(s)) return { seen, done: true, ms: Date.now() - t0 };
    if (Date.now() - t0 > timeoutMs) return { seen, done: false, ms: Date.now() - t0 };
    await page.waitForTimeout(100);
  }
}

/** What the frames spent (the app's FrameTimes) and the page's long tasks, as a detail line. */
function frameDetail(times, longest) {
  if (!times) return 'no frame times reported';
  return `engine at most ${times.engine_ms_longest.toFixed(1)} ms a frame over ${times.frames} frames ` +
    `(update at most ${times.update_ms_longest.toFixed(1)} ms); page tasks at most ${longest.ms.toFixed(0)} ms, ` +
    `${longest.count} over 50 ms (software rendering)`;
}

/** Frames whose engine work went over the app's budget between two status readings. */
function overBudget(before, times) {
  if (!times) return NaN;
  return times.frames_over_budget - (before?.frame_times?.frames_over_budget ?? 0);
}

/** The longest task the page ran after `sinceMs` (performance.now() time), and how many. */
async function longestTaskSince(page, sinceMs) {
  const tasks = await page.evaluate((t) => (window.__rinsLongTasks || []).filter((e) => e.start >= t), sinceMs ?? 0);
  return { ms: tasks.reduce((m, e) => Math.max(m, e.ms), 0), count: tasks.length };
}

/** Opens a page and waits for its first frame; records a failed check when it has none. */
async function openApp(browser, name, fragment, options = {}) {
  const app = await open(browser, name, fragment, options);
  const first = await waitForFirstFrame(app.page, name);
  if (!check(`${name}: the app draws`, first.ok, first.ok ? '' : first.why)) {
    await save(app.page, `${name}-failed`);
    return null;
  }
  await save(app.page, `${name}-first-frame`, first.buffer);
  return { ...app, first };
}

/** Pauses at t = 0, waits for the picture to settle, saves it; checks that it settled. */
async function pausedShot(app, name) {
  const found = await pauseAtZero(app.page, name);
  const shot = await settle(app.page);
  await save(app.page, name, shot.buffer);
  check(`${name}: the animation pauses at t = 0 (time bar's buttons found)`,
    found && shot.changed < 0.0005,
    found ? `${fmtPct(shot.changed)} changed between the last two screenshots, 3D view at ` +
      `${JSON.stringify(LAYOUT.view3d)}` : 'the 3D view or the time bar was not found');
  return shot.img;
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/**
 * One finger through CDP: `points` [x, y] from the touch to the lift, each event sent once the
 * page has handled the one before and `stepMs` more have passed. In headless Chromium on
 * SwiftShader that is 250 to 300 ms an event (the page handles input at its 3 to 4 frames a
 * second, and CDP answers only then): a slow drag, whatever `stepMs` says.
 */
async function finger(cdp, points, stepMs) {
  const at = ([x, y]) => [{ x, y, id: 0, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(points[0]) });
  for (const p of points.slice(1)) {
    await sleep(stepMs);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(p) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/**
 * A finger at its own pace: `events` [type, [x, y] or null for the lift, ms after the one
 * before], each sent at its time without waiting for the page (see `finger`), as a phone's
 * screen reports a finger. The page gets them as fast as it handles them: a flick's moves
 * coalesced into its few frames, two taps 80 ms apart within a frame or two.
 */
async function fingerAtItsPace(cdp, events) {
  const sent = [];
  for (const [type, p, afterMs] of events) {
    if (afterMs > 0) await sleep(afterMs);
    const touchPoints = p ? [{ x: p[0], y: p[1], id: 0, radiusX: 4, radiusY: 4, force: 1 }] : [];
    sent.push(cdp.send('Input.dispatchTouchEvent', { type, touchPoints }));
  }
  await Promise.all(sent);
}

/** `points` as a stroke for `fingerAtItsPace`: the touch, the moves `stepMs` apart, the lift `liftMs` after the last. */
const stroke = (points, stepMs, liftMs = 0) => [
  ['touchStart', points[0], 0],
  ...points.slice(1).map((p) => ['touchMove', p, stepMs]),
  ['touchEnd', null, liftMs],
];

/** A tap at `p`, 40 ms down. */
const tapAt = (p) => [['touchStart', p, 0], ['touchEnd', null, 40]];

/** A double tap at `p`: two taps 80 ms apart. */
const doubleTapAt = (p) => [...tapAt(p), ['touchStart', p, 80], ['touchEnd', null, 40]];

/** `n + 1` points from `from` by `[dx, dy]`. */
const line = ([x, y], [dx, dy], n) =>
  Array.from({ length: n + 1 }, (_, i) => [x + (dx * i) / n, y + (dy * i) / n]);

/** The app's status (src/web.rs `status`). */
const appStatus = (page) => page.evaluate(() => window.__rinsStatus());

/** Section 4d: the phone's touch screen, at 390x844. */
async function touchChecks(browser) {
  const viewport = { width: 390, height: 844 };
  // A link's scenario without a lesson: the column starts with the 3D view near the top.
  const fragment = LINK_FRAGMENT;
  // A point of the 3D view (below its toolbar; the view is 260 points tall).
  const view = [195, 330];
  const swipes = await openApp(browser, 'touch', fragment, { viewport, hasTouch: true });
  if (swipes) {
    const cdp = await swipes.context.newCDPSession(swipes.page);
    await settle(swipes.page, { maxMs: 3000 });
    await finger(cdp, line(view, [0, -240], 20), 30);
    await sleep(1500);
    let st = await appStatus(swipes.page);
    check('touch: a slow swipe up from the 3D view scrolls the column', st.column_scroll > 150,
      `scrolled ${st.column_scroll.toFixed(0)} points`);
    check('touch: ... and leaves the camera', !st.camera_moved);
    // A quick flick (240 points in 24 moves 15 ms apart) scrolls on after the finger lifts
    // (touch::flick_scroll): the column goes past the finger's 240 points.
    const before = st.column_scroll;
    await fingerAtItsPace(cdp, stroke(line(view, [0, -240], 24), 15));
    const atLift = (await appStatus(swipes.page)).column_scroll;
    await sleep(2000);
    st = await appStatus(swipes.page);
    check('touch: a quick flick scrolls the column on after the finger lifts',
      st.column_scroll > before + 240 + 50,
      `column at ${before.toFixed(0)} before, ${atLift.toFixed(0)} as the finger lifted, ` +
      `${st.column_scroll.toFixed(0)} 2 s later`);
    await save(swipes.page, 'touch-after-flick');
    await swipes.context.close();
  }
  const taps = await openApp(browser, 'touch-taps', fragment, { viewport, hasTouch: true });
  if (taps) {
    const cdp = await taps.context.newCDPSession(taps.page);
    await settle(taps.page, { maxMs: 3000 });
    await finger(cdp, [view], 0);
    await sleep(500);
    await finger(cdp, line(view, [100, 40], 10), 30);
    await sleep(500);
    let st = await appStatus(taps.page);
    check('touch: a tap, then a drag on the 3D view orbits the camera', st.camera_moved,
      `column at ${st.column_scroll.toFixed(0)} points`);
    await fingerAtItsPace(cdp, doubleTapAt(view));
    await sleep(800);
    st = await appStatus(taps.page);
    check('touch: a double tap resets the 3D view', !st.camera_moved);
    await touchPlotChecks(taps.page, cdp);
    await taps.context.close();
  }
}

/**
 * The `eps^n` plot on a phone: a tap engages it, a drag pans it, a double tap puts it back.
 * The time paused first (a tap on the time bar's Pause): while it plays the plot follows it.
 */
async function touchPlotChecks(page, cdp) {
  await fingerAtItsPace(cdp, tapAt([33, 780]));
  await sleep(600);
  let st = await appStatus(page);
  if (!check('touch: a tap on Pause pauses', st.playing === false)) return;
  const [l, t, r, b] = st.eps_frame ?? [0, 0, 0, 0];
  const at = [(l + r) / 2, (t + b) / 2];
  if (!check('touch: the eps plot is on the screen', t >= 0 && b <= 844 && r - l > 100,
    `frame ${st.eps_frame.map((v) => v.toFixed(0)).join(', ')}`)) return;
  await fingerAtItsPace(cdp, tapAt(at));
  await sleep(600);
  // A pan that rests before the lift: nothing glides.
  await fingerAtItsPace(cdp, stroke(line(at, [-120, 0], 8), 30, 400));
  await sleep(600);
  st = await appStatus(page);
  const panned = st.eps_detached;
  await save(page, 'touch-plot-panned');
  await fingerAtItsPace(cdp, doubleTapAt(at));
  await sleep(800);
  st = await appStatus(page);
  check('touch: a tap, then a drag pans the eps plot, and a double tap puts it back',
    panned && !st.eps_detached, `panned: ${panned}, detached after the double tap: ${st.eps_detached}`);
  await save(page, 'touch-plot-double-tapped');
}

// ---------------------------------------------------------------------------------------------

async function main() {
  if (DIST) {
    const wasm = fs.readFileSync(path.join(DIST, 'rins_explorer_bg.wasm'));
    const gz = zlib.gzipSync(wasm, { level: 9 }).length;
    timings.wasmBytes = wasm.length;
    timings.wasmGzipBytes = gz;
    check('size: the wasm module is at most 3 MB gzipped', gz <= WASM_GZIP_BUDGET_BYTES,
      `${(wasm.length / 1e6).toFixed(2)} MB raw, ${(gz / 1e6).toFixed(2)} MB gzip -9`);
  }
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    // Playwright gives each launch a fresh profile folder (under $TMPDIR); it refuses
    // --user-data-dir in `args`.
    args: [
      '--headless',
      '--no-sandbox',
      '--enable-unsafe-swiftshader',
      '--disable-background-networking',
      '--disable-component-update',
      '--no-first-run',
      '--disable-sync',
      '--no-proxy-server',
    ],
  });
  console.log(`chromium ${browser.version()}, testing ${BASE.href}, screenshots in ${OUT_DIR}`);

  try {
    // 1. The default scenario: it draws, the 3D view and the plots have content.
    const def = await openApp(browser, 'default');
    let defImg = null;
    if (def) {
      timings.visibleMs = def.first.visibleMs;
      timings.paintedMs = def.first.paintedMs;
      timings.startedMs = def.first.startedMs;
      const firstMs = def.first.paintedMs ?? def.first.visibleMs;
      const within = firstMs <= FIRST_FRAME_BUDGET_MS;
      const detail = `painted ${Math.round(firstMs)} ms after navigation start`;
      if (STRICT_TIMING) check(`default: first frame within ${FIRST_FRAME_BUDGET_MS / 1000} s`, within, detail);
      else if (!within) console.log(`WARN default: first frame later than the ${FIRST_FRAME_BUDGET_MS / 1000} s target (${detail})`);
      defImg = await pausedShot(def, 'default');
      const v = stats(defImg, LAYOUT.view3d);
      const p = stats(defImg, LAYOUT.plots);
      check('default: the 3D view is drawn', v.distinct >= 64 && v.foreground > 0.05,
        `${v.distinct} colours, ${fmtPct(v.foreground)} not background ${v.background}`);
      const pc = colourful(defImg, LAYOUT.plots);
      check('default: the plots are drawn', p.distinct >= 16 && p.foreground > 0.02 && pc > 0.002,
        `${p.distinct} colours, ${fmtPct(p.foreground)} not background, ${fmtPct(pc)} coloured`);

      // 2. A control changes the plots.
      await dragControl(def.page);
      const changed = await settle(def.page);
      await save(def.page, 'control-changed', changed.buffer);
      const d = diff(defImg, changed.img, LAYOUT.plots);
      check('control: dragging a mounting angle changes the plots', d > 0.005,
        `${fmtPct(d)} of the plot pixels changed`);

      // 2b. The page's URL now holds the changed scenario: opened afresh (empty local storage),
      // it draws what its author saw.
      const shared = new URL(def.page.url());
      check('share: a change writes the scenario into the URL fragment', shared.hash.length > 8,
        `fragment of ${shared.hash.length} characters`);

      // 2c. Local storage keeps it: the bare address, reopened in the same browser profile after
      // the app's save interval, shows the changed scenario.
      await def.page.waitForTimeout(2500);
      await def.page.close();
      const again = await def.context.newPage();
      again.on('console', (msg) => {
        if (msg.type() === 'error') problems.push(`persisted: console.error: ${msg.text()}`);
      });
      again.on('pageerror', (err) => problems.push(`persisted: page error: ${err.message}`));
      await again.goto(BASE.href, { waitUntil: 'commit' });
      const first = await waitForFirstFrame(again, 'persisted');
      if (check('persisted: the app draws', first.ok, first.ok ? '' : first.why)) {
        const img = await pausedShot({ page: again }, 'persisted');
        const d3 = diff(changed.img, img, LAYOUT.plots);
        check('persisted: reopened without a link, local storage brings the change back',
          d3 < 0.002, `${fmtPct(d3)} of the plot pixels differ from before closing`);
      }
      await def.context.close();
      if (shared.hash.length > 8) {
        const again = await openApp(browser, 'shared-link', shared.hash.slice(1));
        if (again) {
          const img = await pausedShot(again, 'shared-link');
          const d2 = diff(changed.img, img, LAYOUT.plots);
          check('share: the copied link reproduces the changed plots', d2 < 0.002,
            `${fmtPct(d2)} of the plot pixels differ from the author's`);
          await again.context.close();
        }
      }
    }

    // 3. A link with a scenario reproduces it: differs from the default, same on two loads.
    const shots = [];
    for (const n of [1, 2]) {
      const app = await openApp(browser, `link-${n}`, LINK_FRAGMENT);
      if (app) {
        shots.push(await pausedShot(app, `link-${n}`));
        await app.context.close();
      }
    }
    if (shots.length === 2) {
      const same = diff(shots[0], shots[1]);
      check('link: two loads of the same link draw the same', same < 0.002,
        `${fmtPct(same)} of the pixels differ`);
      if (defImg) {
        const other = diff(defImg, shots[0], LAYOUT.plots);
        check('link: its scenario is not the default one', other > 0.01,
          `${fmtPct(other)} of the plot pixels differ from the default's`);
      }
    }

    // What a refused start shows in `img` (the case `what`): a notice in the top bar over the
    // plots of the default's scenario, `scenario`.
    const checkNoticeOver = (img, what, scenario) => {
      const notice = diff(defImg, img, LAYOUT.topBar);
      check(`${what}: a notice shows in the top bar`, notice > 0.01,
        `${fmtPct(notice)} of the top bar differs from the default's`);
      const plots = diff(defImg, img, LAYOUT.plots);
      check(`${what}: ${scenario} is open`, plots < 0.002,
        `${fmtPct(plots)} of the plot pixels differ from the default's`);
    };

    // 4. A broken link: the default scenario and a notice, no error. 4b. An empty scenario
    // (#s=) is a broken link too (issue 10.11): the default and a notice, not an all-zero
    // scenario.
    for (const [name, fragment, what] of [
      ['broken-link', BROKEN_FRAGMENT, 'broken link'],
      ['empty-link', 's=', 'empty link (#s=)'],
    ]) {
      const opened = await openApp(browser, name, fragment);
      if (!opened) continue;
      const img = await pausedShot(opened, name);
      if (defImg) checkNoticeOver(img, what, 'the default scenario');
      await opened.context.close();
    }

    // 4d. A corrupted or foreign stored state (issue 11.6): the first start's scenario and a
    // notice, no error; and a full storage: reported in a notice, the session goes on.
    const storageCases = [
      ['corrupted-storage', () => {
        localStorage.setItem('rins_scenario_toml', '(not a stored scenario');
        localStorage.setItem('rins_view', 'garbage');
      }],
      ['full-storage', () => {
        const setItem = Storage.prototype.setItem;
        Storage.prototype.setItem = function (key, value) {
          if (String(key).startsWith('rins_')) {
            throw new DOMException('the quota has been exceeded', 'QuotaExceededError');
          }
          return setItem.call(this, key, value);
        };
      }],
    ];
    for (const [name, initScript] of storageCases) {
      const app = await openApp(browser, name, '', { initScript });
      if (!app) continue;
      // The app saves every second on the web: wait for a save to have been refused.
      await app.page.waitForTimeout(2500);
      const img = await pausedShot(app, name);
      if (defImg) checkNoticeOver(img, name, "the first start's scenario");
      await app.context.close();
    }

    // 4c. A phone (390x844, issue 10.5): one column that fits the screen, drawn.
    const phone = await openApp(browser, 'phone', '', { viewport: { width: 390, height: 844 } });
    if (phone) {
      const shot = await settle(phone.page, { maxMs: 4000 });
      await save(phone.page, 'phone-390x844', shot.buffer);
      const widths = await phone.page.evaluate(() => ({
        doc: document.documentElement.scrollWidth,
        canvas: document.getElementById('rins-canvas').getBoundingClientRect().width,
      }));
      check('phone: the page does not scroll sideways', widths.doc <= 390 && widths.canvas <= 390,
        `document ${widths.doc} px, canvas ${widths.canvas} px wide`);
      const whole = stats(shot.img, rect(0, 0, 390, 844));
      check('phone: the app draws its column', whole.distinct >= 16 && whole.foreground > 0.02,
        `${whole.distinct} colours, ${fmtPct(whole.foreground)} not background`);
      await phone.context.close();
    }

    // 4d. A phone's touch screen (issue 16): a swipe from the 3D view scrolls the column (not
    // the camera), a flick goes on after the finger lifts, a tap engages the view, a double
    // tap resets it; touch logs no console error (it logged "Unable to preventDefault inside
    // passive event listener" on every move of a finger).
    await touchChecks(browser);

    // 4e. A long session: the dual-axis lesson at the fastest playback for SOAK_S seconds. The
    // JS heap and the wasm module's memory stay flat after the warm-up; no console error.
    {
      // eframe stores each value as RON; a RON string is written as a JSON string is.
      const toml = fs.readFileSync(
        path.join(ROOT, 'assets', 'scenarios', 'sec3_3_skew_dual_axis.toml'), 'utf8');
      const app = await openApp(browser, 'soak', '', {
        initScript: `localStorage.setItem('rins_scenario_toml', ${JSON.stringify(JSON.stringify(toml))});
          localStorage.setItem('rins_view', '(speed:10000.0,lesson:Some("sec3_3_skew_dual_axis"))');
          ${LONG_TASKS}`,
      });
      if (app) {
        const cdp = await app.context.newCDPSession(app.page);
        const sample = async () => {
          const heap = await cdp.send('Runtime.getHeapUsage');
          const wasmBytes = await app.page.evaluate(
            () => window.__rinsWasmMemory?.buffer.byteLength ?? null);
          return { js: heap.usedSize, wasm: wasmBytes };
        };
        const warmUpS = Math.min(20, SOAK_S / 4);
        await app.page.waitForTimeout(warmUpS * 1000);
        await cdp.send('HeapProfiler.collectGarbage');
        const start = await sample();
        let most = { js: 0, wasm: 0 };
        const samples = [];
        for (let t = warmUpS; t < SOAK_S; t += 10) {
          await app.page.waitForTimeout(10_000);
          const s = await sample();
          samples.push(s);
          most = { js: Math.max(most.js, s.js), wasm: Math.max(most.wasm, s.wasm ?? 0) };
        }
        await cdp.send('HeapProfiler.collectGarbage');
        const end = await sample();
        const mb = (b) => (b / 1048576).toFixed(2);
        timings.soak = { seconds: SOAK_S, start, end, most };
        await save(app.page, 'soak-end');
        // The frames' own cost, with no engine work in them: the baseline the slow-run and
        // matrix checks below are read against.
        const status = await app.page.evaluate(() => (window.__rinsStatus ? window.__rinsStatus() : null));
        const tasks = await longestTaskSince(app.page, 0);
        if (status?.frame_times) {
          console.log(`soak: ${status.frame_times.frames} frames in about ${SOAK_S + 5} s, ` +
            frameDetail(status.frame_times, tasks));
        }
        check('soak: the wasm memory is known', start.wasm !== null,
          start.wasm !== null ? `${mb(start.wasm)} MB` : 'window.__rinsWasmMemory missing');
        check(`soak: ${SOAK_S} s at 10000x, the JS heap stays flat after ${warmUpS} s`,
          end.js - start.js < SOAK_GROWTH_BUDGET_BYTES,
          `${mb(start.js)} MB -> ${mb(end.js)} MB (at most ${mb(most.js)} MB)`);
        check(`soak: the wasm memory stays flat after ${warmUpS} s`,
          (end.wasm ?? 0) - (start.wasm ?? 0) < SOAK_GROWTH_BUDGET_BYTES,
          `${mb(start.wasm ?? 0)} MB -> ${mb(end.wasm ?? 0)} MB`);
        await app.context.close();
      }
    }

    // 4f. A slow accepted run (a scheme that never returns to its start, walked piece by piece:
    // millions of pieces) is walked in slices over the frames: the readout shows its progress,
    // the page stays live (no task over FRAME_BUDGET_MS after the first frame), and the run
    // completes.
    {
      const app = await openApp(browser, 'slow-run', fragmentOf(SLOW_RUN_TOML),
        { initScript: LONG_TASKS });
      if (app) {
        const baseline = await app.page.evaluate(() => (window.__rinsStatus ? window.__rinsStatus() : null));
        await save(app.page, 'slow-run-computing'); // the readout's progress bar, mid-run
        const watched = await watchStatus(app.page, (s) => s && s.has_run && s.run_progress === null,
          SLOW_RUN_TIMEOUT_MS);
        const fractions = watched.seen.map((s) => s?.run_progress).filter((f) => f != null);
        const growing = fractions.length >= 2 && fractions[fractions.length - 1] > fractions[0];
        check('slow run: the readout shows a growing progress while it walks',
          growing && fractions.every((f) => f >= 0 && f <= 1),
          `${fractions.length} readings, ${fractions.map((f) => (100 * f).toFixed(0) + '%').slice(0, 6).join(' ')}` +
          `${fractions.length > 6 ? ' ...' : ''}`);
        check('slow run: it completes', watched.done,
          watched.done ? `in ${(watched.ms / 1000).toFixed(1)} s` : `not within ${SLOW_RUN_TIMEOUT_MS / 1000} s`);
        const longest = await longestTaskSince(app.page, app.first.paintedMs ?? app.first.visibleMs);
        const times = watched.seen[watched.seen.length - 1]?.frame_times;
        timings.slowRun = { ms: watched.ms, longestTaskMs: longest.ms, longTasks: longest.count, times };
        const over = overBudget(baseline, times);
        check(`slow run: no frame after the first spends over ${FRAME_BUDGET_MS} ms on the engine`,
          over === 0, `${over} frames over; ${frameDetail(times, longest)}`);
        await save(app.page, 'slow-run-done');
        await app.context.close();
      }
    }

    // 4g. The sensitivity matrix of every error term for six schemes (72 h each), computed in
    // the browser a time box a frame: at most MATRIX_BUDGET_MS in all, no task over
    // FRAME_BUDGET_MS meanwhile, the tab strip showing the progress.
    {
      const app = await openApp(browser, 'matrix', fragmentOf(MATRIX_TOML), { initScript: LONG_TASKS });
      if (app) {
        await pauseAtZero(app.page, 'matrix');
        const before = await app.page.evaluate(() => performance.now());
        const atStart = await app.page.evaluate(() => (window.__rinsStatus ? window.__rinsStatus() : null))
          .then((x) => x?.frame_times);
        await app.page.mouse.click(LAYOUT.sensitivityTab.x, LAYOUT.sensitivityTab.y);
        await app.page.mouse.move(LAYOUT.rest.x, LAYOUT.rest.y);
        const watched = await watchStatus(app.page,
          (s) => s && s.design_tab === 'Sensitivity matrix' && s.design_finished, 60_000);
        const opened = watched.seen.some((s) => s?.design_tab === 'Sensitivity matrix');
        const progress = watched.seen.map((s) => s?.design_progress).filter(Boolean);
        check('matrix: the tab opens and shows its progress while it computes',
          opened && progress.length >= 1, `${progress.length} progress readings, e.g. ${JSON.stringify(progress[0] ?? null)}`);
        const longest = await longestTaskSince(app.page, before);
        const times = watched.seen[watched.seen.length - 1]?.frame_times;
        const engineMs = times && atStart ? times.engine_ms_total - atStart.engine_ms_total : NaN;
        timings.matrix = { ms: watched.ms, engineMs, longestTaskMs: longest.ms, longTasks: longest.count, times };
        // The engine's share is what the page computes; the rest of the wall time is the frames
        // between its slices, which headless Chromium renders in software (SwiftShader).
        check(`matrix: computed within ${MATRIX_BUDGET_MS / 1000} s of engine time`,
          watched.done && engineMs <= MATRIX_BUDGET_MS,
          watched.done ? `${(engineMs / 1000).toFixed(2)} s of engine work, done ${(watched.ms / 1000).toFixed(2)} s after the click`
            : 'not done within 60 s');
        const over = overBudget({ frame_times: atStart }, times);
        check(`matrix: no frame spends over ${FRAME_BUDGET_MS} ms on the engine`,
          over === 0, `${over} frames over; ${frameDetail(times, longest)}`);
        const shot = await settle(app.page);
        await save(app.page, 'matrix', shot.buffer);
        const heatmap = rect(390, 80, 700, 700);
        const coloured = colourful(shot.img, heatmap);
        check('matrix: the heatmap is drawn', coloured > 0.05,
          `${fmtPct(coloured)} of the area below the tab strip coloured`);
        await app.context.close();
      }
    }

    // 4h. F5 presents, as it does natively (issue 16): the page takes a bare F5 from the
    // browser's reload and leaves it Ctrl+R, Ctrl+Shift+R, Ctrl+F5 and Shift+F5.
    {
      const app = await openApp(browser, 'f5');
      if (app) {
        const page = app.page;
        // Synthetic keydowns on the window: the page's own listener sees them (eframe's, on
        // the document, does not), and a synthetic event never reloads whatever it says.
        const prevented = await page.evaluate(() => Object.fromEntries(
          [['F5', {}], ['Ctrl+R', { key: 'r', ctrlKey: true }],
            ['Ctrl+Shift+R', { key: 'R', ctrlKey: true, shiftKey: true }],
            ['Ctrl+F5', { key: 'F5', ctrlKey: true }], ['Shift+F5', { key: 'F5', shiftKey: true }]]
            .map(([name, init]) => [name, !window.dispatchEvent(new KeyboardEvent('keydown',
              { key: 'F5', bubbles: true, cancelable: true, ...init }))])));
        check('f5: a bare F5 is kept from the browser, the reload keys are not',
          prevented.F5 && !prevented['Ctrl+R'] && !prevented['Ctrl+Shift+R'] &&
            !prevented['Ctrl+F5'] && !prevented['Shift+F5'], JSON.stringify(prevented));
        // A real F5 on the app: it presents, and the page is the same page.
        await page.evaluate(() => { window.__rinsSamePage = true; });
        await page.mouse.click(LAYOUT.rest.x, LAYOUT.rest.y);
        await page.keyboard.press('F5');
        const on = await watchStatus(page, (s) => s && s.presenting, 5000);
        const same = await page.evaluate(() => window.__rinsSamePage === true).catch(() => false);
        check('f5: F5 starts presenting without reloading the page', on.done && same,
          `presenting: ${on.done}, same page: ${same}`);
        await save(page, 'f5-presenting');
        await page.keyboard.press('F5');
        const off = await watchStatus(page, (s) => s && !s.presenting, 5000);
        check('f5: F5 again stops presenting', off.done);
        await app.context.close();
      }
    }

    // 5. A browser with neither WebGPU nor WebGL2 gets a message, not a blank page.
    const nographics = await open(browser, 'no-graphics', '', {
      initScript: () => {
        delete Navigator.prototype.gpu;
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
          return /webgl|webgpu/.test(kind) ? null : getContext.call(this, kind, ...rest);
        };
      },
    });
    await nographics.page.waitForLoadState('load');
    const msg = nographics.page.locator('#rins-message');
    await msg.waitFor({ state: 'visible', timeout: 10_000 }).catch(() => {});
    const text = (await msg.isVisible()) ? await msg.textContent() : '';
    await save(nographics.page, 'no-graphics');
    check('no graphics: the page says so', /neither WebGPU nor WebGL2/.test(text),
      text ? JSON.stringify(text.slice(0, 80)) : 'no message shown');
    await nographics.context.close();
  } finally {
    await browser.close();
  }

  for (const p of problems) check(p, false);
  check('no console error, page error or request off 127.0.0.1', problems.length === 0,
    `${problems.length} seen`);

  if (timings.paintedMs !== undefined || timings.visibleMs !== undefined) {
    const r = (x) => (x == null ? '?' : Math.round(x));
    console.log(`first frame (default scenario, ${VIEWPORT.width}x${VIEWPORT.height}): ` +
      `start() resolved at ${r(timings.startedMs)} ms, first frame painted at ${r(timings.paintedMs)} ms, ` +
      `seen in a screenshot by ${r(timings.visibleMs)} ms after navigation start`);
  }
  if (timings.soak) {
    const { seconds, start, end, most } = timings.soak;
    const mb = (b) => ((b ?? 0) / 1048576).toFixed(2);
    console.log(`soak: ${seconds} s at 10000x: JS heap ${mb(start.js)} -> ${mb(end.js)} MB ` +
      `(at most ${mb(most.js)}), wasm memory ${mb(start.wasm)} -> ${mb(end.wasm)} MB`);
  }
  for (const [name, t] of [['slow run', timings.slowRun], ['sensitivity matrix', timings.matrix]]) {
    if (t) console.log(`${name}: done ${(t.ms / 1000).toFixed(2)} s after it started` +
      `${t.engineMs !== undefined ? `, ${(t.engineMs / 1000).toFixed(2)} s of it engine work` : ''}; ` +
      frameDetail(t.times, { ms: t.longestTaskMs, count: t.longTasks }));
  }
  if (timings.wasmBytes !== undefined) {
    console.log(`wasm: ${timings.wasmBytes} bytes, gzip -9: ${timings.wasmGzipBytes} bytes`);
  }
  const failed = results.filter((r) => !r.ok).length;
  console.log(`${results.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  console.log(`${results.filter((r) => r.ok).length} passed, ${results.filter((r) => !r.ok).length + 1} failed`);
  process.exit(1);
});
