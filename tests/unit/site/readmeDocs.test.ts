/**
 * The README's widget attribute tables are generated (src/site/readme-docs.ts) from the widget
 * analysis behind custom-elements.json: this fails when they are stale, and `npm run docs`
 * (UPDATE_DOCS=1) rewrites them.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { DOCS_BEGIN, DOCS_END, widgetAttributeDocs, withWidgetDocs } from '../../../src/site/readme-docs';
import { analyzeWidgets } from '../../../src/site/reference-manifest';

const ROOT = path.resolve(import.meta.dirname, '../../..');
const README = path.join(ROOT, 'README.md');

describe('README widget attributes', () => {
  it('match the schemas and the widgets (npm run docs regenerates them)', () => {
    const { manifest } = analyzeWidgets(ROOT);
    const docs = widgetAttributeDocs(manifest);
    // Each schema attribute appears in its widget's table (two the lessons use most, as a spot check of the content).
    expect(docs).toContain('| `roughness` |');
    expect(docs).toContain('| `controls-from` |');
    const current = readFileSync(README, 'utf8');
    const wanted = withWidgetDocs(current, docs);
    if (process.env.UPDATE_DOCS) writeFileSync(README, wanted);
    else expect(current, `README.md's tables between ${DOCS_BEGIN} and ${DOCS_END} are stale: run npm run docs`).toBe(wanted);
  }, 120_000);
});
