/**
 * How long a removed widget keeps its GPU resources: a move (removed, then added elsewhere in
 * the same task or soon after) keeps them; a widget that stays removed gives them back. Its own
 * module (no three.js), for views that load their GL code on demand.
 */
export const RELEASE_DELAY_MS = 1000;
