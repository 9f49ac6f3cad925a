/**
 * What every widget says about the page's shared WebGL context, and the retry it offers when the
 * context does not come back. Its own module: the page renderer (three.js) is imported only when
 * the retry is asked for, so a page of plots alone never loads it.
 */
import type { ContextState } from '../../gl/core/renderer';
import type { MessageAction } from './messages';

/** What a widget says in each state (null: nothing to say). */
const CONTEXT_MESSAGES: Readonly<Record<ContextState, string | null>> = {
  ok: null,
  lost: 'The graphics context was lost; restoring…',
  gone: 'The graphics context was lost and has not come back.',
  unavailable: 'This picture needs WebGL2, which this browser has switched off or does not offer; the numbers and plots still work.',
};

/** Start the page's graphics again (a new context); the renderer is loaded whenever a context can be gone. */
function retryContext(): void {
  void import('../../gl/core/renderer').then((m) => m.getPageRenderer().retry());
}

/** The message for `state`, and the button that goes with it (only once the context is gone). */
export function contextNotice(state: ContextState): { message: string | null; action: MessageAction | null } {
  const message = CONTEXT_MESSAGES[state];
  return { message, action: state === 'gone' && message ? { message, label: 'Start the graphics again', run: retryContext } : null };
}
