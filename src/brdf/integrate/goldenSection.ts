import { GOLDEN_SECTION } from '../constants';

/**
 * The maximiser of f on [a, b], f unimodal there, by golden-section search (Kiefer 1953): each
 * step keeps GOLDEN_SECTION of the bracket, at most `steps` steps and none once the bracket is
 * `tolerance` wide. On a tie the bracket shrinks toward a.
 */
export function goldenSectionMax(f: (x: number) => number, a: number, b: number, steps: number, tolerance = 0): number {
  const g = GOLDEN_SECTION;
  let x1 = b - g * (b - a);
  let x2 = a + g * (b - a);
  let f1 = f(x1);
  let f2 = f(x2);
  for (let k = 0; k < steps && b - a > tolerance; k++) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    }
  }
  return (a + b) / 2;
}
