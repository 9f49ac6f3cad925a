/** The playground's timings (pure: the benchmark reads them in Node). */

/** Quiet time after a keystroke before the text is compiled (a typing burst compiles once). */
export const COMPILE_DEBOUNCE_MS = 300;
/** Quiet time after a good compile before the checks run (they draw many probe passes). */
export const CHECK_DEBOUNCE_MS = 500;
