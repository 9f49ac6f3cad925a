/**
 * The site's build entries (src/site/plugin.ts): every published lesson, never a draft (the
 * draft lessons/00-sample.md is served by the dev server for writing, and must not ship).
 */
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { listLessons } from '../../../src/site/lessons';
import { lessonsPlugin } from '../../../src/site/plugin';

const ROOT = path.resolve(import.meta.dirname, '../../..');

describe('lessons plugin build input', () => {
  it('names each published lesson and no draft', () => {
    const plugin = lessonsPlugin() as unknown as { config: (c: { root: string }) => { build: { rolldownOptions: { input: Record<string, string> } } } };
    const input = plugin.config({ root: ROOT }).build.rolldownOptions.input;
    const lessons = listLessons(path.join(ROOT, 'lessons'), ROOT);
    const drafts = lessons.filter((l) => l.draft);
    expect(
      drafts.map((l) => l.slug),
      'the repository has a draft to leave out',
    ).toContain('00-sample');
    for (const l of lessons) expect(Object.hasOwn(input, `lessons/${l.slug}`), l.slug).toBe(!l.draft);
  });
});
