/**
 * What a reader wrote, kept per exercise in localStorage so a reload loses nothing, and which
 * exercises they passed. Storage may be off (private mode, a sandboxed frame): every call then
 * does nothing and says so by returning null/false; the widget works without it.
 */
const PREFIX = 'pbr-playground:';

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

export function textKey(scope: string): string {
  return `${PREFIX}${scope}:text`;
}

export function passedKey(scope: string): string {
  return `${PREFIX}${scope}:passed`;
}

export function loadText(scope: string): string | null {
  try {
    return storage()?.getItem(textKey(scope)) ?? null;
  } catch {
    return null;
  }
}

export function saveText(scope: string, text: string): boolean {
  try {
    storage()?.setItem(textKey(scope), text);
    return true;
  } catch {
    return false; // quota or storage off: the text stays in the editor
  }
}

export function forgetText(scope: string): void {
  try {
    storage()?.removeItem(textKey(scope));
  } catch {
    // storage off: nothing was kept
  }
}

export function loadPassed(scope: string): boolean {
  try {
    return storage()?.getItem(passedKey(scope)) === '1';
  } catch {
    return false;
  }
}

export function savePassed(scope: string): void {
  try {
    storage()?.setItem(passedKey(scope), '1');
  } catch {
    // storage off: passing is shown for this visit only
  }
}
