// The end-to-end browser test of issue #18, as a person uses the viewer: Debian's chromium,
// headless, driven by puppeteer-core, opens the page `labansim serve` serves, picks the walk,
// loads it and runs it, and waits for the last frame. In the page it checks that the joint
// positions the page holds equal the frames file (JSON Lines) within the tolerance, that the
// timeline holds the run's messages, and, after an error is typed into the score, that the
// error is shown at its line:col. It takes a screenshot of the stage and measures a region's
// pixel variance (a blank stage has none), one of the whole page, and measures the first frame's latency (reported,
// not asserted).
//
// usage: node browser_check.mjs NODE_MODULES CHROMIUM URL SCORE FRAMES SCREENSHOT.png ERROR_AT
//        [TOL_M]
// ERROR_AT: the line:col `labansim check` gives for the score with its first "place low forward"
// changed to "place lwo forward" (the error the test types).
// Prints one JSON line of results and exits 0 when every check holds, 1 when one does not,
// 2 on bad input, 3 when puppeteer-core cannot be loaded.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modulesDir, chromium, url, score, framesPath, screenshot, errorAt, tolText = '1e-6'] =
    process.argv.slice(2);
if (!errorAt) {
  console.error('usage: node browser_check.mjs NODE_MODULES CHROMIUM URL SCORE FRAMES SCREENSHOT.png ERROR_AT [TOL_M]');
  process.exit(2);
}
const tolerance = Number(tolText);
let puppeteer;
try {
  puppeteer = (await import(pathToFileURL(join(modulesDir, 'puppeteer-core', 'lib', 'puppeteer',
                                                 'puppeteer-core.js')).href)).default;
} catch (e) {
  console.error(`browser_check: cannot load puppeteer-core from ${modulesDir} (${e.message})`);
  process.exit(3);
}

const expected = readFileSync(framesPath, 'utf8').split('\n').filter((l) => l).map((l) => JSON.parse(l));
const result = { checks: {} };
const check = (name, ok, detail) => { result.checks[name] = { ok, ...detail }; };

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--window-size=1280,860', '--disable-dev-shm-usage'],
  defaultViewport: { width: 1280, height: 860 },
});
try {
  const page = await browser.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.labansim && window.labansim.ready, { timeout: 30000 });
  // As a person does: pick the score, load it, run it.
  await page.select('#scores', score);
  await page.click('#load');
  await page.waitForFunction((s) => document.getElementById('text').value.length > 0 &&
                                    window.labansim.name === s.split('/').pop(), {}, score);
  await page.click('#run');
  await page.waitForFunction(() => window.labansim.status !== 'running', { timeout: 60000 });
  const run = await page.evaluate(() => ({
    status: window.labansim.status,
    error: window.labansim.error,
    frames: window.labansim.frames,
    latency: window.labansim.firstFrameLatencyMs,
    startLatency: window.labansim.startLatencyMs,
    end: window.labansim.end && { frames: window.labansim.end.frames, messages: window.labansim.end.messages,
                                  lanes: window.labansim.end.timeline.lanes, types: window.labansim.end.timeline.types },
    timeline: window.labansim.timelineCount(),
    clock: document.getElementById('clock').textContent,
  }));
  result.first_frame_latency_ms = run.latency;
  result.start_latency_ms = run.startLatency;
  check('run finished', run.status === 'done', { status: run.status, error: run.error });

  // The joints the page holds against the frames file.
  let maxError = 0;
  let joints = 0;
  const figureOf = (f, name) => (f.figures ? f.figures[name] : f);
  for (let i = 0; i < Math.min(run.frames.length, expected.length); ++i) {
    const e = expected[i];
    for (const name of e.figures ? Object.keys(e.figures) : [e.figure]) {
      const want = figureOf(e, name).joints;
      const got = figureOf(run.frames[i], name).joints;
      for (const [j, p] of Object.entries(want)) {
        const q = got[j];
        maxError = Math.max(maxError, q ? Math.hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]) : Infinity);
        ++joints;
      }
    }
  }
  check('frames equal the frames file', run.frames.length === expected.length && maxError <= tolerance,
        { frames: run.frames.length, expected: expected.length, joints, max_error_m: maxError });
  check('timeline holds the run\'s messages',
        run.end !== null && run.timeline > 0 && run.timeline === run.end.messages &&
        run.end.types.includes('BeginCycle') && run.end.lanes.some((l) => l.endsWith(' monitor')),
        { messages: run.timeline, reported: run.end && run.end.messages, lanes: run.end && run.end.lanes.length });

  // The stage is drawn: a screenshot of it, a central region's variance.
  await page.click('#step-back');
  await page.click('#step');
  const stage = await page.$('#stage');
  const png = await stage.screenshot({ path: screenshot });
  const variance = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const w = Math.floor(img.width / 2);
    const h = Math.floor(img.height / 2);
    const d = g.getImageData(Math.floor(img.width / 4), Math.floor(img.height / 4), w, h).data;
    let sum = 0;
    let sum2 = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      const v = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2];
      sum += v;
      sum2 += v * v;
    }
    return sum2 / n - (sum / n) ** 2;
  }, Buffer.from(png).toString('base64'));
  check('stage is not blank', variance > 20, { region_variance: variance });
  // The whole page too (docs/viewer.md shows it): SCREENSHOT with .page.png.
  await page.screenshot({ path: screenshot.replace(/\.png$/, '.page.png') });

  // A score with an error: shown at its line:col, in the list and marked in the text.
  await page.$eval('#text', (t) => {
    t.value = t.value.replace('place low forward', 'place lwo forward');
    t.dispatchEvent(new Event('input'));
  });
  await page.click('#run');
  await page.waitForFunction(() => window.labansim.status !== 'running', { timeout: 30000 });
  const shown = await page.evaluate(() => ({
    status: window.labansim.status,
    diagnostics: window.labansim.error && window.labansim.error.diagnostics,
    list: [...document.querySelectorAll('#diagnostics li')].map((li) => li.textContent),
    mark: [...document.querySelectorAll('#backdrop mark')].map((m) => `${m.dataset.line}:${m.dataset.column}`),
  }));
  const first = shown.diagnostics && shown.diagnostics[0];
  const at = first ? `${first.line}:${first.column}` : '';
  check('error shown at its line:col',
        shown.status === 'error' && at === errorAt && shown.list.some((t) => t.startsWith(`${at}:`)) &&
        shown.mark.includes(at),
        { at, expected: errorAt, list: shown.list, marks: shown.mark });
  check('no page errors', pageErrors.length === 0, { errors: pageErrors });
} finally {
  await browser.close();
}
result.ok = Object.values(result.checks).every((c) => c.ok);
console.log(JSON.stringify(result));
process.exit(result.ok ? 0 : 1);
