// Bounded waits: poll a condition until a deadline, never a fixed long sleep.

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/// A sleep that does not keep the process alive: the bound of a race that usually ends sooner.
export const bound = (ms) => new Promise((resolve) => setTimeout(resolve, ms).unref());

/// Polls `check` (sync or async) until it returns a truthy value, which is returned; throws
/// "timed out waiting for WHAT" after `timeout` ms.
export async function waitFor(what, check, { timeout = 10000, every = 100 } = {}) {
  const deadline = Date.now() + timeout;
  let last;
  for (;;) {
    try {
      const v = await check();
      if (v) return v;
    } catch (e) {
      last = e;
    }
    if (Date.now() > deadline)
      throw new Error(`timed out after ${timeout} ms waiting for ${what}${last ? ` (last error: ${last.message})` : ''}`);
    await sleep(every);
  }
}
