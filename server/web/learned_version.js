// POST .../versions' reply followed to the version it learns: a job that learns it (202, for one
// demo and for several), polled while the view is shown, or the version itself (200: the same demos
// and params learned before) (docs/web.md).
import { api } from './api.js';
import { current, onLeave } from './page.js';

// Waits while the view `gen` is shown: `fn` again every `ms` until it returns a value other than
// undefined. A failed poll is tried again, unless its error is marked `final`.
export function until(gen, ms, fn) {
  return new Promise((resolve, reject) => {
    let timer = null;
    onLeave(() => { clearTimeout(timer); reject(new Error('left the page')); });
    const tick = async () => {
      if (!current(gen)) return;
      let value;
      try { value = await fn(); } catch (err) { if (err.final) { reject(err); return; } value = undefined; }
      if (value !== undefined) resolve(value);
      else timer = setTimeout(tick, ms);
    };
    tick();
  });
}

// The learned version's number; `say` hears the job's state while it runs.
export function learnedVersion(gen, reply, say = () => {}) {
  if (reply.version) return Promise.resolve(reply.version.number);
  return until(gen, 500, async () => {
    const job = await api(`/v1/jobs/${reply.job.id}`);
    if (job.state === 'done') return job.result_version;
    if (job.state === 'failed') throw Object.assign(new Error(`${job.error?.code}: ${job.error?.message}`), { final: true });
    say(`learning (job #${job.id}): ${job.state}`);
    return undefined;
  });
}
