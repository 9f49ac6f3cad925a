/** The page's User Timing entries for PBR Lab's main-thread work. */
/**
 * Name the main-thread work since `start` (a performance.now()) in the page's User Timing, as
 * "pbr <name>": the browser's performance panel shows each precomputation stage by name, and
 * tests read them with performance.getEntriesByType('measure').
 */
export function markStage(name: string, start: number): void {
  performance.measure(`pbr ${name}`, { start, end: performance.now() });
}
