/**
 * A GLSL compile error in the browser names the original shader file and line, through both
 * paths the project compiles with: raw WebGL2 (src/gl/core/shaderLoader.ts compileShader, used by the
 * probe and LUT programs) and three.js (src/gl/core/programs.ts installShaderErrorReporting, used by
 * the site's materials, where three.js prepends its own lines). The errors are injected through
 * variant defines, so the shader files stay valid.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { openProbe } from './compare';

/** 1-based line of the first line of shaders/<path> containing `text`. */
function lineOf(path: string, text: string): number {
  const lines = readFileSync(new URL(`../../shaders/${path}`, import.meta.url), 'utf8').split('\n');
  const index = lines.findIndex((l) => l.includes(text));
  if (index < 0) throw new Error(`${text} not in shaders/${path}`);
  return index + 1;
}

const CASES: { what: string; defines: Record<string, string>; at: () => string }[] = [
  {
    what: 'an error in the entry file',
    defines: { MATERIAL_MAX_LIGHTS: 'undeclaredLightCount' },
    at: () => `shaders/material.frag:${lineOf('material.frag', 'uLightDirection[MATERIAL_MAX_LIGHTS]')}:`,
  },
  {
    what: 'an error in an included file',
    defines: { BRDF_TERM_D: '1.5.2' },
    at: () => `shaders/lesson/terms.glsl:${lineOf('lesson/terms.glsl', '#if !BRDF_TERM_D')}:`,
  },
];

for (const via of ['raw', 'three'] as const)
  for (const c of CASES)
    test(`${via}: ${c.what} is reported at its file and line`, async ({ page }) => {
      await openProbe(page);
      const message = await page.evaluate(([d, v]) => window.brdfProbe.compileFailure(d, v), [c.defines, via] as const);
      console.log(`${via}: ${message.split('\n').slice(0, 3).join(' | ')}`);
      expect(message).toContain(c.at());
      // No line of the concatenated source leaks through as a position.
      expect(message).not.toMatch(/ERROR: \d+:\d+:/);
    });
