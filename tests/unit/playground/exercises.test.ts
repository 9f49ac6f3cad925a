/**
 * The exercise data (src/widgets/playground/exercises): every exercise sits in a lesson that
 * exists, has a task, hints and checks, and its starter and solution are texts whose functions
 * really replace the library's (composeReaderFiles: a signature typo would leave the library's
 * function in use and the reader editing nothing). The names in starterFails are names of the
 * exercise's own checks. Whether the GLSL grades as intended is tests/gpu/playground-checks.spec.ts.
 */
import { existsSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { referenceEvaluator } from '../../../src/gl/playground/check-inputs';
import { runChecksWith } from '../../../src/gl/playground/checks';
import { composeReaderFiles } from '../../../src/gl/playground/compose';
import { EXERCISE_IDS, EXERCISES, exerciseById } from '../../../src/widgets/playground/exercises/index';

const ISSUE_EXERCISES = ['fresnel-schlick', 'ggx-normalisation', 'smith-g', 'cook-torrance', 'common-mistakes', 'break-energy'];

test('the six exercises of the issue, each id once, each found by id', () => {
  expect([...EXERCISE_IDS].sort()).toEqual([...ISSUE_EXERCISES].sort());
  for (const id of ISSUE_EXERCISES) expect(exerciseById(id)?.id).toBe(id);
  expect(exerciseById('no-such-exercise')).toBeUndefined();
});

test('the exercises are in lesson order', () => {
  const lessons = EXERCISES.map((e) => e.lesson);
  expect(lessons).toEqual([...lessons].sort());
});

describe.each(EXERCISES.map((e) => [e.id, e] as const))('%s', (_id, e) => {
  test('belongs to a lesson that exists, and has a title, a task and hints', () => {
    expect(existsSync(`lessons/${e.lesson}.md`), `lessons/${e.lesson}.md`).toBe(true);
    expect(e.title.length).toBeGreaterThan(5);
    expect(e.task.length).toBeGreaterThan(60);
    expect(e.hints.length).toBeGreaterThanOrEqual(2);
    expect(e.checks.length).toBeGreaterThanOrEqual(2);
  });

  test('starter and solution replace the same library functions, none mismatched', () => {
    const starter = composeReaderFiles(e.starter);
    const solution = composeReaderFiles(e.solution);
    expect(starter.mismatched).toEqual([]);
    expect(solution.mismatched).toEqual([]);
    expect(starter.replaced.length).toBeGreaterThan(0);
    expect(solution.replaced).toEqual(expect.arrayContaining(starter.replaced));
    expect(e.solution).not.toBe(e.starter);
  });

  test('starterFails names checks of this exercise', async () => {
    const names = (await runChecksWith(referenceEvaluator(), e.checks)).map((r) => r.name);
    expect(names).toEqual(expect.arrayContaining([...e.starterFails]));
    expect(e.starterFails.length).toBeGreaterThan(0);
  });
});
