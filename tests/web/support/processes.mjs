// Child processes that are always ended: SIGTERM, then SIGKILL after a bound, and SIGKILL on any
// exit of the test process, so a failed test leaves nothing running.
import { spawn } from 'node:child_process';
import { bound } from './wait.mjs';

const running = new Set();

process.on('exit', () => {
  for (const child of running) {
    try {
      child.kill('SIGKILL');
    } catch {
      /* already gone */
    }
  }
});

/// Starts `file args`; its output is kept (the last 200 lines) for the failure report.
export function startProcess(name, file, args) {
  const child = spawn(file, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  const lines = [];
  const listeners = new Set();
  const take = (stream) => (chunk) => {
    for (const line of chunk.toString().split('\n')) {
      if (!line) continue;
      lines.push(`[${name} ${stream}] ${line}`);
      if (lines.length > 200) lines.shift();
      for (const l of listeners) l(line);
    }
  };
  child.stdout.on('data', take('out'));
  child.stderr.on('data', take('err'));
  const exited = new Promise((resolve) => {
    child.on('exit', (code, signal) => {
      running.delete(child);
      resolve({ code, signal });
    });
    child.on('error', (e) => {
      lines.push(`[${name}] cannot start ${file}: ${e.message}`);
      running.delete(child);
      resolve({ code: null, signal: null, error: e });
    });
  });
  running.add(child);
  return {
    name,
    child,
    lines,
    exited,
    onLine: (f) => listeners.add(f),
    get alive() {
      return child.exitCode === null && child.signalCode === null && running.has(child);
    },
    /// SIGTERM (or `signal`), then SIGKILL if it has not gone within `graceMs`.
    async stop(signal = 'SIGTERM', graceMs = 5000) {
      if (!running.has(child)) return exited;
      child.kill(signal);
      const done = await Promise.race([exited, bound(graceMs).then(() => null)]);
      if (done) return done;
      child.kill('SIGKILL');
      return exited;
    },
  };
}
