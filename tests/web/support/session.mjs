// One browser test's world: a real velos-server on its own DDS domain (recording), a real
// velos-gateway with invitations for every role, and headless Chromium through puppeteer-core.
// runWebTest() sets it up, runs the test, prints what happened, and always takes it all down.
import { createHash, randomBytes } from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startProcess } from './processes.mjs';
import { bound, waitFor } from './wait.mjs';

const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--no-sandbox', '--headless=new', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--ignore-gpu-blocklist'];
const WATCHDOG_MS = 110000; // below CTest's TIMEOUT 120, so that we, not CTest, end the children

export const ROLES = ['designer', 'crew', 'passenger', 'observer'];
const NAMES = { designer: 'Anna', crew: 'Bosun', passenger: 'Pax 1', observer: 'Owner' };

function required(name) {
  const v = process.env[name];
  if (!v) throw new Error(`${name} is not set (CTest sets it; see tests/web/CMakeLists.txt)`);
  return v;
}

function mustExist(file, what) {
  if (!fs.existsSync(file)) throw new Error(`${what} is missing: ${file} (tools/install-deps.sh installs it; build the project first)`);
  return file;
}

/// 150..189, from the test's name and this process: the range tests/support/DomainIds.hpp leaves
/// to the browser tests (which run one at a time), so that they never meet another test's session.
export function domainFor(testName) {
  const h = createHash('sha1').update(`${testName}:${process.pid}`).digest();
  return 150 + (h.readUInt32LE(0) % 40);
}

function loadPuppeteer(source) {
  const fromPage = createRequire(path.join(source, 'client/web/package.json'));
  try {
    return fromPage('puppeteer-core');
  } catch (e) {
    throw new Error(`puppeteer-core is not installed in client/web/node_modules (run tools/install-deps.sh): ${e.message}`);
  }
}

export class WebSession {
  constructor(testName) {
    this.testName = testName;
    this.build = required('VELOS_BUILD');
    this.source = required('VELOS_SOURCE');
    this.webRoot = required('VELOS_WEB_ROOT');
    this.artifacts = process.env.VELOS_ARTIFACTS || path.join(this.build, 'tests/artifacts');
    this.domain = domainFor(testName);
    this.dir = fs.mkdtempSync(path.join(os.tmpdir(), `velos-web-${testName}-`));
    this.recording = path.join(this.dir, 'session.sqlite');
    this.tokens = Object.fromEntries(ROLES.map((r) => [r, `${r}-${randomBytes(12).toString('hex')}`]));
    this.pages = [];
    this.browserLog = [];
  }

  /// replay: record a whole session first and serve the recording (velos-gateway --recording).
  /// scene: a scene file or folder instead of scenes/ropax-deck5-session.
  async start({ serverArgs = [], replay = false, scene: sceneFile = null } = {}) {
    mustExist(CHROMIUM, 'Chromium');
    const server = mustExist(path.join(this.build, 'server/velos-server'), 'velos-server');
    const gateway = mustExist(path.join(this.build, 'server/velos-gateway'), 'velos-gateway');
    mustExist(path.join(this.webRoot, 'app.js'), 'the page bundle (target velos_web)');
    const puppeteer = loadPuppeteer(this.source);

    const invites = path.join(this.dir, 'invites.yaml');
    fs.writeFileSync(invites, 'invites:\n' + ROLES.map((r) => `  - {token: ${this.tokens[r]}, name: "${NAMES[r]}", role: ${r}}\n`).join(''));

    const scene = sceneFile ?? path.join(this.source, 'scenes/ropax-deck5-session');
    const common = ['--listen', '127.0.0.1:0', '--invites', invites, '--web-root', this.webRoot];
    if (replay) {
      // A whole session recorded as fast as it steps, then served as a replay (no DDS).
      this.server = startProcess('server', server, [scene, '--domain', String(this.domain), '--record', this.recording, '--fast', '--rate', '10', ...serverArgs]);
      const done = await Promise.race([this.server.exited, bound(30000).then(() => null)]);
      if (!done || done.code !== 0) throw new Error(`velos-server did not record the session: ${JSON.stringify(done)}`);
      this.gateway = startProcess('gateway', gateway, ['--recording', this.recording, ...common]);
    } else {
      this.server = startProcess('server', server, [scene, '--domain', String(this.domain), '--record', this.recording, '--rate', '30', ...serverArgs]);
      this.gateway = startProcess('gateway', gateway, ['--domain', String(this.domain), ...common]);
    }
    const port = await waitFor('the gateway to say where it listens', () => {
      if (!this.gateway.alive) throw new Error('velos-gateway exited');
      for (const line of this.gateway.lines) {
        const m = /velos-gateway: listening on http:\/\/127\.0\.0\.1:(\d+)/.exec(line);
        if (m) return Number(m[1]);
      }
      return null;
    }, { timeout: 20000 });
    this.base = `http://127.0.0.1:${port}`;
    this.browser = await puppeteer.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
    return this;
  }

  /// A page opened with `role`'s token (or `token`), at `camera`, in a window of `width` x `height`.
  async open({ role, token, camera, width = 1000, height = 800, waitForFrames = true, waitForJoin = waitForFrames } = {}) {
    // A browser context of its own is a window of its own: visible, so it draws (a background tab
    // gets no animation frames).
    const context = await this.browser.createBrowserContext();
    const page = await context.newPage();
    await page.setViewport({ width, height, deviceScaleFactor: 1 });
    const tag = role ?? 'page';
    page.on('console', (m) => this.browserLog.push(`[${tag} console.${m.type()}] ${m.text()}`));
    page.on('pageerror', (e) => this.browserLog.push(`[${tag} error] ${e.message}`));
    const query = new URLSearchParams({ token: token ?? this.tokens[role] });
    if (camera) query.set('camera', camera);
    await page.goto(`${this.base}/?${query}`, { waitUntil: 'load', timeout: 20000 });
    this.pages.push(page);
    if (waitForFrames) {
      await waitForPage(page, 'frames to be drawn', () => window.velos?.state?.frames > 2, 20000);
    }
    if (waitForJoin) await waitForPage(page, 'the server to list this person', () => window.velos.state.participant !== null, 15000);
    return page;
  }

  /// Stops the server cleanly (SIGINT), so that its recording is whole.
  async stopServer() {
    const r = await this.server.stop('SIGINT', 10000);
    return r;
  }

  /// Rows of `sql` on the recording, as objects (the sqlite3 CLI's -json).
  query(sql) {
    let out;
    try {
      out = execFileSync('sqlite3', ['-json', this.recording, sql], { encoding: 'utf8' });
    } catch (e) {
      if (e.code === 'ENOENT') throw new Error('the sqlite3 program is missing (Debian package sqlite3; tools/install-deps.sh)');
      throw e;
    }
    return out.trim() ? JSON.parse(out) : [];
  }

  async close() {
    const bounded = (p, ms) => Promise.race([p, bound(ms)]);
    if (this.browser) await bounded(this.browser.close().catch(() => {}), 5000);
    this.browser?.process()?.kill('SIGKILL');
    if (this.gateway) await this.gateway.stop('SIGTERM', 5000);
    if (this.server) await this.server.stop('SIGTERM', 5000);
  }

  /// What each page knew, for a failure's report.
  async pagesReport() {
    const out = [];
    for (const page of this.pages) {
      const st = await Promise.race([
        page.evaluate(() => {
          const s = window.velos?.state;
          if (!s) return 'no window.velos';
          return JSON.stringify({
            url: location.search, httpStatus: s.httpStatus, connected: s.connected, closed: s.closed,
            welcome: s.welcome, participant: s.participant, avatar: s.avatar, status: s.session?.status,
            frames: s.frames, lastFrame: s.lastFrame, refused: s.refused, events: s.events.slice(-12),
          });
        }).catch((e) => `cannot read the page: ${e.message}`),
        bound(3000).then(() => 'the page did not answer'),
      ]);
      out.push(`[page] ${st}`);
    }
    return out.join('\n');
  }

  report() {
    return [...(this.server?.lines ?? []), ...(this.gateway?.lines ?? []), ...this.browserLog].join('\n');
  }
}

/// Waits until `fn` (run in the page) returns a truthy value, which is returned.
export async function waitForPage(page, what, fn, timeout = 10000, arg = undefined) {
  try {
    const handle = await page.waitForFunction(fn, { timeout, polling: 100 }, arg);
    return handle.jsonValue();
  } catch (e) {
    throw new Error(`timed out after ${timeout} ms waiting in the page for ${what}: ${e.message}`);
  }
}

/// The page's window.velos.state, copied out.
export const stateOf = (page) => page.evaluate(() => JSON.parse(JSON.stringify(window.velos.state)));

/// Runs `body(session)` as the test `name`: exit status 0 on success, 1 on any failure.
export async function runWebTest(name, body, options = {}) {
  const watchdog = setTimeout(() => {
    console.error(`${name}: FAIL: still running after ${WATCHDOG_MS} ms`);
    process.exit(1);
  }, WATCHDOG_MS);
  const started = Date.now();
  let session = null;
  let failed = false;
  try {
    session = new WebSession(name);
    await session.start(options);
    await body(session);
  } catch (e) {
    failed = true;
    console.error(`${name}: FAIL: ${e.stack ?? e}`);
    if (session) console.error(`--- what the programs and the browser said ---\n${session.report()}\n${await session.pagesReport()}`);
  } finally {
    if (session) await session.close();
    clearTimeout(watchdog);
  }
  if (!failed) {
    console.log(`${name}: ok (${((Date.now() - started) / 1000).toFixed(1)} s)`);
    if (session) fs.rmSync(session.dir, { recursive: true, force: true });
  } else if (session) {
    console.error(`kept ${session.dir}`);
  }
  console.log(failed ? '0 passed, 1 failed' : '1 passed, 0 failed');
  process.exitCode = failed ? 1 : 0;
}
