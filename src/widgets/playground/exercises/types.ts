/**
 * A playground exercise: a task for the reader, the GLSL they start from, a reference solution,
 * ordered hints, and the checks that grade it by physics (src/gl/playground/checks.ts).
 * `<pbr-playground exercise="<id>">` loads one.
 */
import type { CheckSpec } from '../../../gl/playground/checks';

export interface Exercise {
  /** the `exercise` attribute's value */
  id: string;
  /** the lesson it belongs in: the slug of lessons/<slug>.md */
  lesson: string;
  title: string;
  /** what to do, in plain words (a few sentences) */
  task: string;
  /** the GLSL the editor starts with: functions with the library's reference signatures */
  starter: string;
  /** a text that passes every check */
  solution: string;
  /** shown one at a time, in order, as the reader asks or fails */
  hints: readonly string[];
  /** run in order; the exercise is passed when every one passes */
  checks: readonly CheckSpec[];
  /** the names of the checks the starter is written to fail (tested) */
  starterFails: readonly string[];
}
