/**
 * The environments' worker (./prepared.ts): decodes or generates an environment and makes its
 * SH9 irradiance and sampling tables, off the page's main thread. One request per environment.
 */
import { loadEnvironment } from './environments';
import { prepareImage, transferables, type PrepareAnswer, type PrepareRequest } from './prepared';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<PrepareRequest>) => void) | null;
  postMessage(m: PrepareAnswer, transfer: Transferable[]): void;
};

scope.onmessage = (e) => {
  const { id } = e.data;
  loadEnvironment(id).then(
    (image) => {
      const prepared = prepareImage(image, 'worker');
      scope.postMessage({ id, prepared }, transferables(prepared));
    },
    (err: unknown) => scope.postMessage({ id, error: err instanceof Error ? err.message : String(err) }, []),
  );
};
