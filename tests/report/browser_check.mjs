// Opens a quadevo report (or replay page) in headless Chromium the way a person
// would, and prints what it saw as one JSON object on stdout (read by
// tests/report/test_browser.cpp):
//   node browser_check.mjs PAGE.html SCREENSHOT.png PLAYWRIGHT_DIR
// The page is loaded from file:// with every non-file request blocked and
// recorded; console errors and uncaught exceptions are collected; every
// <figure class="qe-figure"> image must have loaded; the 3D canvas is read
// back; the time slider is clicked with the mouse and the robot must move.
// A page with a timeline (quadevo adapt --html): its marks are counted and the
// last one is clicked with the mouse.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [page_path, shot_path, playwright_dir] = process.argv.slice(2);
const { chromium } = await import(pathToFileURL(path.join(playwright_dir, 'index.mjs')).href);

const T0 = Date.now();
const out = { timings: {}, console_errors: [], page_errors: [], requests_blocked: [], figures: [], broken_figures: [] };
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'quadevo-chromium-'));
let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.QUADEVO_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1200, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           '--enable-unsafe-swiftshader'],
  });
  out.timings.launch = Date.now() - T0;
  const page = context.pages()[0] || await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') out.console_errors.push(m.text()); });
  page.on('pageerror', (e) => out.page_errors.push(String(e && e.message || e)));
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) return route.continue();
    out.requests_blocked.push(url);
    return route.abort();
  });

  const t0 = Date.now();
  await page.goto(pathToFileURL(path.resolve(page_path)).href, { waitUntil: 'load' });
  out.title = await page.title();
  out.timings.loaded = Date.now() - T0;

  // Every figure, and whether its image decoded.
  const figs = await page.$$eval('figure.qe-figure', (els) => els.map((f) => {
    const img = f.querySelector('img');
    return { id: f.id, loaded: !!img && img.complete && img.naturalWidth > 0, width: img ? img.naturalWidth : 0 };
  }));
  out.figures = figs.map((f) => f.id);
  out.broken_figures = figs.filter((f) => !f.loaded).map((f) => f.id);
  out.missing_box = await page.$$eval('#missing li', (els) => els.map((e) => e.textContent));

  // The replay.
  out.has_replay = (await page.$('.qe-replay canvas')) !== null;
  if (out.has_replay) {
    await page.waitForFunction(() => document.documentElement.dataset.replayReady !== undefined ||
                                     document.querySelector('.qe-status.qe-error'), null, { timeout: 20000 });
    out.replay_status = await page.$eval('.qe-status', (e) => e.textContent);
    out.replay_ready = await page.evaluate(() => Number(document.documentElement.dataset.replayReady || 0));
    out.load_ms = Date.now() - t0;
    out.timings.replay_ready = Date.now() - T0;

    // Read the canvas back: how much of it differs from the sky colour, and a coarse signature.
    const readCanvas = () => page.evaluate(() => {
      const c = document.querySelector('.qe-replay canvas');
      const w = 160, h = 90;
      const tmp = document.createElement('canvas');
      tmp.width = w; tmp.height = h;
      const g = tmp.getContext('2d');
      g.drawImage(c, 0, 0, w, h);
      const d = g.getImageData(0, 0, w, h).data;
      const colours = new Set();
      let nonSky = 0;
      const sig = [];
      for (let i = 0; i < d.length; i += 4) {
        colours.add((d[i] >> 4) << 8 | (d[i + 1] >> 4) << 4 | (d[i + 2] >> 4));
        if (Math.abs(d[i] - 0xdf) + Math.abs(d[i + 1] - 0xe8) + Math.abs(d[i + 2] - 0xf0) > 24) nonSky++;
        sig.push(d[i] + d[i + 1] + d[i + 2]);
      }
      return { colours: colours.size, non_sky_fraction: nonSky / (w * h), sig };
    });
    const api = () => page.evaluate(() => {
      const r = window.quadevoReplays[0];
      return { time: r.time(), renders: r.renders(), playing: r.isPlaying(), torso: r.torsoPosition(), duration: r.duration, frames: r.frames, bodies: r.bodies };
    });

    const before = await readCanvas();
    const a0 = await api();
    out.canvas = { colours: before.colours, non_sky_fraction: before.non_sky_fraction };
    out.frames = a0.frames;
    out.bodies = a0.bodies;
    out.duration = a0.duration;
    out.start_torso = a0.torso;
    await page.screenshot({ path: shot_path, fullPage: false, clip: undefined });
    const block = await page.$('.qe-replay');
    await block.scrollIntoViewIfNeeded();
    await page.screenshot({ path: shot_path.replace(/\.png$/, '') + '_replay.png' });

    out.timings.screenshots = Date.now() - T0;
    // Move the slider as a person would: click three quarters along it.
    const box = await page.$eval('.qe-replay .qe-time', (e) => {
      const r = e.getBoundingClientRect();
      return { x: r.left, y: r.top, w: r.width, h: r.height };
    });
    await page.mouse.click(box.x + 0.75 * box.w, box.y + box.h / 2);
    await page.waitForTimeout(300);
    const a1 = await api();
    const after = await readCanvas();
    let changed = 0;
    for (let i = 0; i < before.sig.length; i++) if (Math.abs(before.sig[i] - after.sig[i]) > 30) changed++;
    out.slider = {
      value: Number(await page.$eval('.qe-replay .qe-time', (e) => e.value)),
      time: a1.time,
      torso: a1.torso,
      moved: Math.hypot(a1.torso[0] - a0.torso[0], a1.torso[1] - a0.torso[1], a1.torso[2] - a0.torso[2]),
      changed_pixels_fraction: changed / before.sig.length,
      clock: await page.$eval('.qe-replay .qe-clock', (e) => e.textContent),
    };
    await page.screenshot({ path: shot_path.replace(/\.png$/, '') + '_after_slider.png' });

    // The timeline, if any: count what is drawn, click the last switch mark.
    if (await page.$('.qe-replay .qe-timeline')) {
      const switchTimes = await page.evaluate(() => window.quadevoReplays[0].switchTimes());
      const marks = await page.$$('.qe-replay .qe-tl-mark');
      out.timeline = {
        switch_times: switchTimes,
        drawn_marks: marks.length,
        rows: await page.$$eval('.qe-replay .qe-tl-name', (els) => els.map((e) => e.textContent)),
        spans: await page.$$eval('.qe-replay .qe-tl-span', (els) => els.length),
      };
      if (marks.length) {
        const last = marks[marks.length - 1];
        await last.scrollIntoViewIfNeeded();
        const b = await last.boundingBox();
        await page.mouse.click(b.x + b.width / 2, b.y + b.height / 2);
        await page.waitForTimeout(200);
        out.timeline.clicked = {
          time: await page.evaluate(() => window.quadevoReplays[0].time()),
          text: await page.evaluate(() => window.quadevoReplays[0].timelineText()),
          title: await last.getAttribute('title'),
          current: await last.evaluate((e) => e.classList.contains('qe-tl-current')),
        };
        await page.screenshot({ path: shot_path.replace(/\.png$/, '') + '_switch.png' });
      }
    }

    // Play for a moment: time must advance.
    await page.click('.qe-replay .qe-play');
    if (!(await api()).playing) await page.click('.qe-replay .qe-play');  // it was playing: the click paused it
    // On a loaded machine frames come late (software WebGL drew 6 frames in 5 s
    // with both cores busy): wait up to 30 s for the clock to move. It returns
    // as soon as it has, so a fast machine waits no longer.
    await page.waitForFunction((t) => Math.abs(window.quadevoReplays[0].time() - t) > 0.06, a1.time,
                               { timeout: 30000 }).catch(() => {});
    const a2 = await api();
    // Time runs on (it may wrap around: the replay loops).
    out.play = { playing: a2.playing, advanced: ((a2.time - a1.time) % a2.duration + a2.duration) % a2.duration, renders: a2.renders - a1.renders };
  } else {
    await page.screenshot({ path: shot_path, fullPage: false });
  }
  out.timings.done = Date.now() - T0;
  out.ok = true;
} catch (err) {
  out.ok = false;
  out.error = String(err && err.stack || err);
} finally {
  if (context) await context.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(out));
