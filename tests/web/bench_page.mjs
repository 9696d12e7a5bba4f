// Frames per second of the page against a running gateway (a benchmark, not a CTest test):
//   node tests/web/bench_page.mjs 'http://127.0.0.1:8080/?token=OBSERVER_TOKEN' [--seconds 10] [--size 1280x720]
// Prints `page_fps agents=N fps=F` (pictures drawn per second, by requestAnimationFrame counting),
// with the page's own figure and the agent frames it drew per second.
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const args = process.argv.slice(2);
const url = args.find((a) => !a.startsWith('--'));
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : fallback;
};
if (!url) {
  console.error('usage: node bench_page.mjs URL_WITH_TOKEN [--seconds S] [--size WxH] [--camera overview|top|follow|first]');
  process.exit(2);
}
const seconds = Number(option('seconds', '10'));
const [width, height] = option('size', '1280x720').split('x').map(Number);
const camera = option('camera', null);

const source = process.env.VELOS_SOURCE ?? path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const puppeteer = createRequire(path.join(source, 'client/web/package.json'))('puppeteer-core');
const browser = await puppeteer.launch({
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--headless=new', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--ignore-gpu-blocklist'],
});
const watchdog = setTimeout(() => {
  console.error('bench_page: no result in time');
  browser.process()?.kill('SIGKILL');
  process.exit(1);
}, (seconds + 60) * 1000);
try {
  const page = await browser.newPage();
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  const target = new URL(url);
  if (camera) target.searchParams.set('camera', camera);
  if (process.env.NOBODIES) await page.evaluateOnNewDocument(() => { globalThis.__nobodies = true; });
  await page.goto(target.href, { waitUntil: 'load', timeout: 20000 });
  await page.waitForFunction(() => window.velos?.state?.frames > 2, { timeout: 20000, polling: 100 });
  const r = await page.evaluate(
    (ms) =>
      new Promise((resolve) => {
        const s = window.velos.state;
        const frames0 = s.frames;
        let count = 0;
        const t0 = performance.now();
        const tick = (now) => {
          count += 1;
          if (now - t0 < ms) return requestAnimationFrame(tick);
          const dt = (now - t0) / 1000;
          resolve({ raf: count / dt, pageFps: s.fps, agentFrames: (s.frames - frames0) / dt, agents: s.lastFrame?.count ?? 0, gpu: s.gpu });
        };
        requestAnimationFrame(tick);
      }),
    seconds * 1000,
  );
  console.log(`page_fps agents=${r.agents} fps=${r.raf.toFixed(1)}`);
  console.log(`  page's own figure ${r.pageFps.toFixed(1)} frames/s; agent frames drawn ${r.agentFrames.toFixed(1)}/s; ${width}x${height}; ${r.gpu}`);
} finally {
  clearTimeout(watchdog);
  await browser.close();
}
