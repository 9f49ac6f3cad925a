/** The read-outs' number formatting (src/format.ts). */
import { describe, expect, it } from 'vitest';
import { degrees, fixed } from '../../src/format';

describe('fixed and degrees', () => {
  it('never print a negative zero: a tiny negative rounds to 0, not -0', () => {
    expect(fixed(-0.04, 1)).toBe('0.0');
    expect(fixed(-0, 1)).toBe('0.0');
    expect(fixed(-0.4, 0)).toBe('0');
    expect(degrees(-1e-9, 1)).toBe('0.0°');
  });

  it('keep real values, negative ones included, as toFixed writes them', () => {
    expect(fixed(-0.05, 1)).toBe((-0.05).toFixed(1));
    expect(fixed(-12.34, 1)).toBe('-12.3');
    expect(fixed(0.05, 1)).toBe('0.1');
    expect(degrees(45, 0)).toBe('45°');
    expect(degrees(-30.25, 1)).toBe('-30.3°');
  });
});
