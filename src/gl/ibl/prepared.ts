/**
 * The CPU side of an environment's precomputation: the decoded (or generated) image, its SH9
 * irradiance and its importance-sampling tables. Made off the main thread where the page allows
 * a worker (./environment.worker.ts: decoding an EXR and the two sums took 160 to 250 ms here,
 * one task), and on it where it does not (a host page's CSP without worker-src 'self', say).
 */
import type { Vec3 } from '../../brdf/index';
import { buildSamplingTables, type EquirectImage, type SamplingTables } from './equirect';
import { loadEnvironment, type EnvironmentId } from './environments';
import { irradianceCoefficients, projectSH9 } from './sh9';
import { trustedScriptUrl } from '../../trustedTypes';
import WORKER_URL from './environment.worker.ts?worker&url';

export interface PreparedEnvironment {
  image: EquirectImage;
  /** Irradiance SH coefficients E_lm = A_l L_lm (./sh9.ts). */
  sh: Vec3[];
  /** Time of the SH projection (ms), where it ran. */
  shMs: number;
  tables: SamplingTables;
  /** Where it was made. */
  thread: 'worker' | 'main';
}

/** The sums of an image, on this thread. */
export function prepareImage(image: EquirectImage, thread: PreparedEnvironment['thread']): PreparedEnvironment {
  const t0 = performance.now();
  const sh = irradianceCoefficients(projectSH9(image));
  const shMs = performance.now() - t0;
  return { image, sh, shMs, tables: buildSamplingTables(image), thread };
}

/** The buffers a prepared environment can hand over without a copy. */
export function transferables(p: PreparedEnvironment): ArrayBuffer[] {
  return [p.image.data.buffer, p.tables.marginal.buffer, p.tables.conditional.buffer] as ArrayBuffer[];
}

/** A request to the worker, and its answer. */
export interface PrepareRequest {
  id: EnvironmentId;
}
export type PrepareAnswer = { id: EnvironmentId; prepared: PreparedEnvironment } | { id: EnvironmentId; error: string };

let worker: Worker | null | undefined;
const waiting = new Map<EnvironmentId, { resolve: (p: PreparedEnvironment) => void; reject: (e: Error) => void }[]>();

/** The page's worker, or null where none can be made (it is then never tried again). */
function environmentWorker(): Worker | null {
  if (worker !== undefined) return worker;
  try {
    worker = new Worker(trustedScriptUrl(WORKER_URL), { type: 'module', name: 'pbr-lab environments' });
  } catch {
    worker = null;
    return null;
  }
  worker.onmessage = (e: MessageEvent<PrepareAnswer>) => settle(e.data);
  // A worker refused by the page (CSP) or broken: every request waiting on it goes to the main thread.
  worker.onerror = (e) => {
    e.preventDefault();
    worker?.terminate();
    worker = null;
    for (const id of [...waiting.keys()]) fallBack(id);
  };
  return worker;
}

function settle(answer: PrepareAnswer): void {
  const list = waiting.get(answer.id) ?? [];
  waiting.delete(answer.id);
  for (const w of list) {
    if ('prepared' in answer) w.resolve(answer.prepared);
    else w.reject(new Error(answer.error));
  }
}

function fallBack(id: EnvironmentId): void {
  loadEnvironment(id).then(
    (image) => settle({ id, prepared: prepareImage(image, 'main') }),
    (e: unknown) => settle({ id, error: e instanceof Error ? e.message : String(e) }),
  );
}

const cache = new Map<EnvironmentId, Promise<PreparedEnvironment>>();

/** The environment, decoded and summed, once per page (in the worker where there is one). */
export function prepareEnvironment(id: EnvironmentId): Promise<PreparedEnvironment> {
  let p = cache.get(id);
  if (!p) {
    p = new Promise<PreparedEnvironment>((resolve, reject) => {
      const list = waiting.get(id) ?? [];
      list.push({ resolve, reject });
      waiting.set(id, list);
      if (list.length > 1) return;
      const w = environmentWorker();
      if (w) w.postMessage({ id } satisfies PrepareRequest);
      else fallBack(id);
    });
    cache.set(id, p);
    p.catch(() => cache.delete(id)); // a failed load may be retried
  }
  return p;
}
