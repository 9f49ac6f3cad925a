import { describe, expect, test } from 'vitest';
import { earlyModeScript } from '../../../src/state/pageMode';

/**
 * Runs the head's early script as a page would: a fresh function with only the browser names it
 * may use (document, localStorage, location, URLSearchParams); anything else it named would be a
 * ReferenceError here, as in the page.
 */
function runEarly(search: string, stored: string | null | 'throws'): string | null {
  const attributes = new Map<string, string>();
  const document = {
    documentElement: {
      setAttribute: (k: string, v: string) => void attributes.set(k, v),
      removeAttribute: (k: string) => void attributes.delete(k),
    },
  };
  const localStorage = {
    getItem: () => {
      if (stored === 'throws') throw new DOMException('denied', 'SecurityError');
      return stored;
    },
  };
  new Function('document', 'localStorage', 'location', 'URLSearchParams', earlyModeScript())(document, localStorage, { search }, URLSearchParams);
  return attributes.get('data-pbr-mode') ?? null;
}

describe('the early projector-mode script', () => {
  test.each([
    ['', null, null],
    ['', 'projector', 'projector'],
    ['', 'default', null],
    ['?projector', null, 'projector'],
    ['?projector=1', 'default', 'projector'],
    ['?projector=0', 'projector', null],
    ['?projector=OFF', 'projector', null],
    ['?other=1', 'projector', 'projector'],
    ['', 'throws', null],
    ['?projector', 'throws', 'projector'],
  ] as const)('search %j, stored %j: mode %j', (search, stored, want) => {
    expect(runEarly(search, stored)).toBe(want);
  });
});
