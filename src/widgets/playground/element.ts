/**
 * <pbr-playground>: live GLSL in the library. The reader edits BRDF functions with the library's
 * signatures (D_GGX, G_SchlickGGX / V_SchlickGGX, V_SmithGGXCorrelated, F_Schlick, Fd_Lambert,
 * Fd_Burley, ...); the text is compiled into the same material program the other widgets use
 * (src/gl/playground/compose.ts), drawn beside the reference on the page's one context, and,
 * with `exercise="id"`, graded by physics (src/gl/playground/checks.ts).
 *
 *   <pbr-playground exercise="fresnel-schlick"></pbr-playground>
 *   <pbr-playground><script type="x-shader/x-fragment"> ...GLSL... </script></pbr-playground>
 *
 * - Live: each edit recompiles after COMPILE_DEBOUNCE_MS; the driver checks the text first
 *   (KHR_parallel_shader_compile where present, src/gl/playground/program.ts), and only a text
 *   that compiled becomes the picture: the last good picture stays while the text has errors,
 *   and a broken text never reaches three.js or another widget.
 * - Errors: every one at the reader's line and column, inline (@codemirror/lint) and listed,
 *   each with a plain-language hint where a common mistake explains it.
 * - Controls from the source: `uniform float uX; // @slider 0 1 0.5 "Label"`, @color, @toggle
 *   (src/gl/playground/annotations.ts); a bad annotation is a warning at its line.
 * - The text is kept per exercise (or per page and widget) in localStorage; Reset and the diff
 *   against the start bring the original back.
 * - `readout`: { compiled, errors, checks, passed, ... } after every compile and check run; a
 *   `pbr-compile` event (bubbles, composed) fires after each compile, `pbr-checks` after each
 *   check run.
 */
import { paintInCanvasTheme } from './theme';
import type { WebGLRenderer } from 'three';
import * as THREE from 'three';
import { hexToLinear } from '../../color/srgb';
import type { RenderClient } from '../../gl/core/renderer';
import { getPageRenderer } from '../../gl/core/renderer';
import { SHADER_FILES } from '../../gl/core/shaderLoader';
import { type Annotated, type AnnotationProblem, parseAnnotations } from '../../gl/playground/annotations';
import type { CheckResult } from '../../gl/playground/checks';
import { type ReaderDiagnostic, readerDiagnostics } from '../../gl/playground/compose';
import { buildReaderShaders, checkCompile, variantForReader } from '../../gl/playground/program';
import { type PictureMeasures, PlaygroundView, type ReaderUniformValue, readerMaterial } from '../../gl/playground/view';
import {
  PLAYGROUND_CONTROL_GROUPS,
  PLAYGROUND_DEFAULT_CONTROLS,
  PLAYGROUND_GROUP_LABELS,
  PLAYGROUND_SCHEMA,
  type PlaygroundParamName,
  type PlaygroundParams,
  type PlaygroundSchema,
} from '../../state/playground';
import { quoted } from '../../format';
import type { LinkValue } from '../../state/link';
import { type ParamChange, ParamStore, type Schema } from '../../state/schema';
import { buildControlPanel, type Control, fieldset, schemaControl, selectControls } from '../base/controls';
import { defineWidget, PbrElement } from '../base/element';
import { RendererHandle } from '../base/renderer';
import { widgetStyles } from '../base/styles';
import { CHECK_DEBOUNCE_MS, COMPILE_DEBOUNCE_MS } from './constants';
import type { EditorProblem, GlslEditor } from './editor';
import { EnergyTableKeeper } from './energy';
import { LazyEditor } from './lazy-editor';
import { EXERCISE_IDS, type Exercise, exerciseById } from './exercises/index';
import { forgetText, loadPassed, loadText, savePassed, saveText } from './storage';
import STYLES from './styles.css?inline';
import { PLAYGROUND_TEMPLATE } from './template';

/** The link's names for the reader's text and (with the uniform's name after it) its own uniforms. */
const LINK_SOURCE = 'source';
const LINK_UNIFORM_PREFIX = 'uniform.';

/** What the playground starts from without an exercise or a script: the library's own D_GGX. */
export function defaultStartText(): string {
  const lib = SHADER_FILES['brdf/D_GGX.glsl'] ?? '';
  const region = /\/\/ #region D_GGX\n([\s\S]*?)\/\/ #endregion D_GGX/.exec(lib)?.[1] ?? '';
  return `// Your GGX normal distribution: edit it and watch the left sphere.\n// Any library function with the same signature (F_Schlick, V_SmithGGXCorrelated, Fd_Lambert, ...) can be written here too.\n${region}`;
}

/** The text of a <script type="x-shader/x-fragment"> child, its common indentation removed. */
export function scriptText(host: Element): string | null {
  const script = host.querySelector(':scope > script[type="x-shader/x-fragment"]');
  if (!script) return null;
  const lines = (script.textContent ?? '')
    .replace(/^\s*\n/, '')
    .replace(/\s+$/, '')
    .split('\n');
  const indent = Math.min(...lines.filter((l) => l.trim()).map((l) => /^\s*/.exec(l)![0].length));
  return `${lines.map((l) => l.slice(Number.isFinite(indent) ? indent : 0)).join('\n')}\n`;
}

export interface PlaygroundError {
  line: number;
  column: number;
  message: string;
  hint?: string;
}

export interface PlaygroundReadout {
  /** The current text compiled (the picture shows it). */
  compiled: boolean;
  /** Every compile error of the current text, at the reader's lines. */
  errors: PlaygroundError[];
  /** The exercise's checks of the last compiled text ([] without an exercise). */
  checks: { name: string; passed: boolean; worst: number; tolerance: number; message: string; hint?: string }[];
  /** Every check passed (false without an exercise). */
  passed: boolean;
  /** Bad annotations (no control made), at their lines. */
  annotationProblems: AnnotationProblem[];
  /** The library functions the reader's text replaces, as signatures. */
  replaced: string[];
  /** What the last draw of the reader's sphere measured (null before one). */
  measures: PictureMeasures | null;
  /**
   * The energy-gain overlay's table: the directional albedo (largest channel) of the reader's BRDF
   * at the sliders' material, at n.v = (k / 16)^2 (src/gl/playground/energy-lookup.ts); null
   * until it is computed for the current text.
   */
  energyTable: number[] | null;
  /** Good compiles so far. */
  compiles: number;
  /** Compile runs finished so far, good or not (tests wait on it). */
  attempts: number;
  /** Milliseconds of the last runs (performance.now() times for the `...At` ones), for the benchmark. */
  timings: PlaygroundTimings;
}

export interface PlaygroundTimings {
  /** The driver's compile and link of the last text (./program.ts checkCompile). */
  driverMs: number;
  /** three.js building its program of the last good text. */
  threeMs: number;
  /** The warm-up draw of that program on one pixel, waited for without blocking (SwiftShader builds its pipeline then). */
  warmMs: number;
  /** The last draw: both spheres, the composite and the read-back. */
  drawMs: number;
  /** The last check run. */
  checksMs: number;
  /** When the first picture of the last good text was drawn. */
  pictureAt: number;
}

const DIFFERENCE_SCALES = [1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1, 3, 10];

/**
 * @fires pbr-compile - A compile of the reader's text finished: detail is the read-out ({ compiled, errors, ... }). Bubbles and is composed.
 * @fires pbr-checks - The exercise's checks of the last compiled text finished: detail is the read-out ({ checks, passed, ... }). Bubbles and is composed.
 */
export class PbrPlayground extends PbrElement<PlaygroundSchema> implements RenderClient {
  static override schema = PLAYGROUND_SCHEMA;
  static override commonAttributes = ['controls', 'label'] as const;
  static override extraAttributes = ['exercise'] as const;
  static override template = PLAYGROUND_TEMPLATE;
  static override styles = widgetStyles(STYLES);

  readonly canvas: HTMLCanvasElement;
  private readonly view = new PlaygroundView();
  private readonly energy = new EnergyTableKeeper((table) => {
    this.view.setEnergyTable(table);
    this.renderer.invalidate();
  });
  private readonly renderer = new RendererHandle(this, this, {
    onRelease: () => {
      this.energy.dispose();
      this.view.dispose();
    },
    onRestored: () => this.energy.restart(),
  });
  private readonly controlsShown = new Map<PlaygroundParamName, Control>();
  private readonly els: Record<
    | 'task'
    | 'taskTitle'
    | 'taskText'
    | 'passed'
    | 'status'
    | 'compileStatus'
    | 'problems'
    | 'problemsTitle'
    | 'problemList'
    | 'editorHost'
    | 'checks'
    | 'checkList'
    | 'hint'
    | 'nextHint'
    | 'own'
    | 'controls'
    | 'scale'
    | 'scaleText'
    | 'rightLabel',
    HTMLElement
  >;
  private editor: LazyEditor | null = null;
  private exercise: Exercise | null = null;
  private startText = '';
  private scope = '';
  private compileTimer: ReturnType<typeof setTimeout> | 0 = 0;
  private checkTimer: ReturnType<typeof setTimeout> | 0 = 0;
  private saveTimer: ReturnType<typeof setTimeout> | 0 = 0;
  private compileSeq = 0;
  private checkSeq = 0;
  private diffShown = false;
  private hintsShown = 0;
  private state: Omit<PlaygroundReadout, 'measures' | 'energyTable'> = {
    compiled: false,
    errors: [],
    checks: [],
    passed: false,
    annotationProblems: [],
    replaced: [],
    compiles: 0,
    attempts: 0,
    timings: { driverMs: 0, threeMs: 0, warmMs: 0, drawMs: 0, checksMs: 0, pictureAt: 0 },
  };
  private own: { store: ParamStore<Schema>; controls: Annotated[]; key: string } | null = null;
  private differenceScale = 0.1;
  /** A new reader material waits for its first draw. */
  private newPicture = false;
  /** A link's values for the reader's own uniforms, until the text that declares them is parsed. */
  private linkedUniforms: Record<string, unknown> = {};
  /** A link's text, until the editor exists. */
  private linkedSource: string | null = null;

  constructor() {
    super();
    const q = (sel: string) => this.root.querySelector(sel) as HTMLElement;
    this.canvas = q('canvas') as HTMLCanvasElement;
    this.els = {
      task: q('.task'),
      taskTitle: q('.task-title'),
      taskText: q('.task-text'),
      passed: q('.passed'),
      status: q('.status'),
      compileStatus: q('.compile-status'),
      problems: q('.problems'),
      problemsTitle: q('.problems-title'),
      problemList: q('.problem-list'),
      editorHost: q('.editor'),
      checks: q('.checks'),
      checkList: q('.check-list'),
      hint: q('.hint'),
      nextHint: q('.next-hint'),
      own: q('.own-controls'),
      controls: q('.controls'),
      scale: q('.scale'),
      scaleText: q('.scale-text'),
      rightLabel: q('.right-label'),
    };
    q('.reset').addEventListener('click', () => this.reset());
    q('.diff').addEventListener('click', (e) => this.toggleDiff(e.currentTarget as HTMLButtonElement));
    this.els.nextHint.addEventListener('click', () => this.showNextHint());
    paintInCanvasTheme(this, this.canvas, q('.scale-bar'));
    this.view.setReader(null, variantForReader([]));
    this.applyToView();
    this.buildControls();
  }

  get readout(): PlaygroundReadout {
    return {
      ...this.state,
      errors: this.state.errors.map((e) => ({ ...e })),
      checks: this.state.checks.map((c) => ({ ...c })),
      measures: this.view.measures ? { ...this.view.measures } : null,
      energyTable: this.view.energyTable,
      timings: { ...this.state.timings },
    };
  }

  /** The editor's text. Setting it replaces the text (as typing would: it is kept and compiled). */
  get source(): string {
    return this.editor?.text ?? this.startText;
  }

  set source(text: string) {
    this.editor?.setText(String(text));
  }

  /** The editor's CodeMirror view (for tests and for pages that add extensions); null until the editor has loaded (near the viewport). */
  get editorView(): GlslEditor['view'] | null {
    return this.editor?.view ?? null;
  }

  override connectedCallback(): void {
    super.connectedCallback();
    if (!this.editor) this.startEditor();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    clearTimeout(this.compileTimer);
    clearTimeout(this.checkTimer);
  }

  /** RenderClient: both spheres and the composite, with the shared renderer. */
  draw(renderer: WebGLRenderer, width: number, height: number): void {
    const start = performance.now();
    this.view.draw(renderer, width, height);
    const end = performance.now();
    this.state.timings.drawMs = end - start;
    if (this.newPicture) {
      this.newPicture = false;
      this.state.timings.pictureAt = end;
    }
    this.afterDraw();
  }

  protected paramChanged({ name }: ParamChange): void {
    this.applyToView();
    this.controlsShown.get(name as PlaygroundParamName)?.sync();
  }

  protected override extraAttributeChanged(attr: string, value: string | null): void {
    if (attr === 'exercise' && this.editor) this.loadExercise(value, true);
  }

  protected override updated(changed: Map<PropertyKey, unknown>): void {
    super.updated(changed as never);
    if (changed.has('controls')) this.buildControls();
  }

  // ---- text, exercise, storage -------------------------------------------------------------

  private startEditor(): void {
    this.loadExercise(this.getAttribute('exercise'), false);
    const stored = loadText(this.scope);
    this.editor = new LazyEditor(
      {
        parent: this.els.editorHost,
        root: this.root,
        text: this.linkedSource ?? stored ?? this.startText,
        label: this.exercise ? `GLSL editor: ${this.exercise.title}` : 'GLSL editor',
        describedBy: 'editor-help',
        onChange: (text) => this.textChanged(text),
      },
      this,
    );
    void this.compileNow();
  }

  /** Set the exercise (task, starter, hints, storage scope); with `replaceText`, show its starter (or the kept text). */
  private loadExercise(id: string | null, replaceText: boolean): void {
    const exercise = id ? exerciseById(id) : undefined;
    this.setMessage('exercise', id && !exercise ? `exercise=${quoted(id)} is not an exercise; known: ${EXERCISE_IDS.join(', ')}.` : null);
    this.exercise = exercise ?? null;
    this.startText = exercise?.starter ?? scriptText(this) ?? defaultStartText();
    this.scope = exercise ? `exercise:${exercise.id}` : `${location.pathname}:${this.renderId}`;
    this.hintsShown = 0;
    this.state = { ...this.state, checks: [], passed: false };
    const t = this.els;
    t.task.hidden = !exercise;
    t.checks.hidden = !exercise;
    t.taskTitle.textContent = exercise?.title ?? '';
    t.taskText.textContent = exercise?.task ?? '';
    t.passed.hidden = !(exercise && loadPassed(this.scope));
    t.hint.hidden = true;
    t.nextHint.hidden = !exercise || exercise.hints.length === 0;
    t.checkList.replaceChildren();
    if (replaceText && this.editor) this.editor.setText(loadText(this.scope) ?? this.startText);
    if (this.diffShown) this.editor?.showDiff(this.startText);
  }

  private textChanged(text: string): void {
    clearTimeout(this.saveTimer);
    this.saveTimer = setTimeout(() => {
      if (text === this.startText) forgetText(this.scope);
      else saveText(this.scope, text);
      // After the pause, not per keystroke: a page's link and an embedding page follow the text.
      this.fireChange(LINK_SOURCE, text, 'keyboard');
    }, COMPILE_DEBOUNCE_MS);
    clearTimeout(this.compileTimer);
    this.els.compileStatus.textContent = 'Editing…';
    this.compileTimer = setTimeout(() => void this.compileNow(), COMPILE_DEBOUNCE_MS);
  }

  private reset(): void {
    forgetText(this.scope);
    this.editor?.setText(this.startText);
    // A reader's action, announced at once (not after the typing pause): the page's link drops the text now.
    this.fireChange(LINK_SOURCE, this.startText, 'control');
  }

  private toggleDiff(button: HTMLButtonElement): void {
    this.diffShown = !this.diffShown;
    button.setAttribute('aria-pressed', String(this.diffShown));
    this.editor?.showDiff(this.diffShown ? this.startText : null);
  }

  // ---- compiling -----------------------------------------------------------------------------

  /** Compile the current text; the picture changes only if the driver accepts it. */
  private async compileNow(): Promise<void> {
    if (!this.editor) return;
    const seq = ++this.compileSeq;
    const text = this.editor.text;
    const annotations = parseAnnotations(text);
    this.updateOwnControls(annotations.controls);
    this.els.compileStatus.textContent = 'Compiling…';
    const build = buildReaderShaders(text);
    const warnings = [...annotationWarnings(annotations.problems), ...signatureWarnings(build.composed)];
    let errors: ReaderDiagnostic[] = [];
    if (!build.ok) errors = build.diagnostics;
    else {
      const page = getPageRenderer();
      if (!page.hasContext()) {
        this.finishCompile(seq, [], warnings, annotations.problems, false, build.composed.replaced);
        this.els.compileStatus.textContent = 'Not compiled: the graphics context is not available.';
        return;
      }
      const renderer = page.renderer;
      const gl = renderer.getContext() as WebGL2RenderingContext;
      const started = performance.now();
      const result = await checkCompile(gl, build.vertex, build.fragment);
      const checked = performance.now();
      if (seq !== this.compileSeq) return; // a newer text is on its way
      if (!result.ok) errors = readerDiagnostics(result.log, build.composed.files);
      else {
        const material = readerMaterial(`pbr-playground ${this.renderId} ${seq}`, { vertex: build.vertex, fragment: build.fragment }, this.ownUniformValues());
        await this.precompile(renderer, material);
        this.state.timings.driverMs = checked - started;
        this.state.timings.threeMs = performance.now() - checked;
        const warmed = performance.now();
        if (seq === this.compileSeq) await this.view.warm(renderer, material);
        this.state.timings.warmMs = performance.now() - warmed;
        if (seq !== this.compileSeq) {
          material.dispose();
          return;
        }
        this.view.setReader(material, build.variant);
        this.energy.setProgram(build.composed.files);
        this.newPicture = true;
        this.renderer.invalidate();
        this.finishCompile(seq, [], warnings, annotations.problems, true, build.composed.replaced);
        this.scheduleChecks(text);
        return;
      }
    }
    if (seq !== this.compileSeq) return;
    this.finishCompile(seq, errors, warnings, annotations.problems, false, build.composed.replaced);
  }

  /** Let three.js build its program off the draw path (parallel compile where the browser has it). */
  private async precompile(renderer: WebGLRenderer, material: THREE.Material): Promise<void> {
    const scene = new THREE.Scene();
    scene.add(new THREE.Mesh(new THREE.SphereGeometry(1, 4, 2), material));
    try {
      await renderer.compileAsync(scene, new THREE.PerspectiveCamera());
    } catch {
      // compiled at its first draw instead
    }
    for (const child of scene.children) (child as THREE.Mesh).geometry.dispose();
  }

  private finishCompile(
    _seq: number,
    errors: readonly ReaderDiagnostic[],
    warnings: readonly EditorProblem[],
    annotationProblems: AnnotationProblem[],
    compiled: boolean,
    replaced: string[],
  ): void {
    const list = errors.map((e) => ({ line: e.line, column: e.column, message: e.message, ...(e.hint ? { hint: e.hint } : {}) }));
    this.state = {
      ...this.state,
      compiled,
      errors: list,
      annotationProblems,
      replaced,
      compiles: this.state.compiles + (compiled ? 1 : 0),
      attempts: this.state.attempts + 1,
      ...(compiled ? {} : { checks: this.state.checks }),
    };
    this.editor?.showProblems([...list.map((e) => ({ ...e, severity: 'error' as const })), ...warnings]);
    this.renderProblems(list, warnings);
    this.els.compileStatus.textContent = compiled
      ? 'Compiled: the left sphere shows your text.'
      : list.length
        ? `${list.length} error${list.length === 1 ? '' : 's'}: the picture shows the last text that compiled.`
        : '';
    this.dispatchEvent(new CustomEvent<PlaygroundReadout>('pbr-compile', { bubbles: true, composed: true, detail: this.readout }));
  }

  private renderProblems(errors: readonly PlaygroundError[], warnings: readonly EditorProblem[]): void {
    const all = [...errors.map((e) => ({ ...e, severity: 'error' as const })), ...warnings];
    this.els.problems.hidden = all.length === 0;
    this.els.problemsTitle.textContent = errors.length
      ? `${errors.length} compile error${errors.length === 1 ? '' : 's'}`
      : `${warnings.length} note${warnings.length === 1 ? '' : 's'}`;
    this.els.problemList.replaceChildren(
      ...all.map((p) => {
        const li = document.createElement('li');
        const go = document.createElement('button');
        go.type = 'button';
        go.textContent = `Line ${p.line}:${p.column}`;
        go.setAttribute('aria-label', `Go to line ${p.line}, column ${p.column}`);
        go.addEventListener('click', () => this.goTo(p.line, p.column));
        li.append(go, ` ${p.severity === 'warning' ? 'note: ' : ''}${p.message}`);
        if (p.hint) {
          const hint = document.createElement('span');
          hint.className = 'problem-hint';
          hint.textContent = p.hint;
          li.append(hint);
        }
        return li;
      }),
    );
  }

  private goTo(line: number, column: number): void {
    void this.editor?.load().then(() => this.goToLoaded(line, column));
  }

  private goToLoaded(line: number, column: number): void {
    const view = this.editor?.view;
    if (!view) return;
    const l = view.state.doc.line(Math.min(Math.max(1, line), view.state.doc.lines));
    view.dispatch({ selection: { anchor: Math.min(l.to, l.from + column - 1) }, scrollIntoView: true });
    view.focus();
  }

  // ---- checks --------------------------------------------------------------------------------

  private scheduleChecks(text: string): void {
    const exercise = this.exercise;
    if (!exercise) return;
    clearTimeout(this.checkTimer);
    this.checkTimer = setTimeout(() => void this.runChecksNow(exercise, text), CHECK_DEBOUNCE_MS);
  }

  private async runChecksNow(exercise: Exercise, text: string): Promise<void> {
    const seq = ++this.checkSeq;
    const page = getPageRenderer();
    if (!page.hasContext()) return;
    const gl = page.renderer.getContext() as WebGL2RenderingContext;
    this.els.compileStatus.textContent = 'Compiled; checking…';
    let results: CheckResult[];
    const started = performance.now();
    try {
      const { runChecks } = await import('../../gl/playground/checks');
      results = await runChecks(gl, exercise, text);
      this.state.timings.checksMs = performance.now() - started;
    } catch (error) {
      results = [
        {
          name: 'Checks ran',
          passed: false,
          worst: 1,
          tolerance: 0,
          message: `The checks could not run: ${error instanceof Error ? error.message : String(error)}`,
        },
      ];
    }
    // A failed check shows where it fails: its curve, plotted (loaded only when one is needed).
    const plots = results.some((r) => !r.passed && r.plot) ? await import('./check-plot') : null;
    if (seq !== this.checkSeq || exercise !== this.exercise) return;
    const passed = results.length > 0 && results.every((r) => r.passed);
    this.state = {
      ...this.state,
      checks: results.map((r) => ({
        name: r.name,
        passed: r.passed,
        worst: r.worst,
        tolerance: r.tolerance,
        message: r.message,
        ...(r.hint ? { hint: r.hint } : {}),
      })),
      passed,
    };
    if (passed) savePassed(this.scope);
    this.renderChecks(results, passed, plots?.checkPlotFigure);
    this.els.compileStatus.textContent = passed ? 'Compiled; every check passes.' : 'Compiled; some checks fail (see Checks).';
    this.dispatchEvent(new CustomEvent<PlaygroundReadout>('pbr-checks', { bubbles: true, composed: true, detail: this.readout }));
  }

  private renderChecks(results: readonly CheckResult[], passed: boolean, figure?: (plot: NonNullable<CheckResult['plot']>) => HTMLElement): void {
    this.els.passed.hidden = !(passed || loadPassed(this.scope));
    this.els.checkList.replaceChildren(
      ...results.map((r) => {
        const li = document.createElement('li');
        li.className = r.passed ? 'ok' : 'fail';
        const mark = document.createElement('span');
        mark.className = 'mark';
        mark.textContent = r.passed ? 'Passed' : 'Failed';
        li.append(mark, ` ${r.name}: ${r.message}`);
        if (!r.passed && r.plot && figure) li.append(figure(r.plot));
        return li;
      }),
    );
    const failed = results.find((r) => !r.passed);
    if (failed?.hint) this.showHint(failed.hint);
    else if (passed) this.els.hint.hidden = true;
  }

  private showNextHint(): void {
    const hints = this.exercise?.hints ?? [];
    if (hints.length === 0) return;
    const hint = hints[Math.min(this.hintsShown, hints.length - 1)]!;
    this.hintsShown = Math.min(this.hintsShown + 1, hints.length);
    this.showHint(`Hint ${Math.min(this.hintsShown, hints.length)} of ${hints.length}: ${hint}`);
    this.els.nextHint.textContent = this.hintsShown < hints.length ? 'Show the next hint' : 'Show the last hint again';
  }

  private showHint(text: string): void {
    this.els.hint.textContent = text;
    this.els.hint.hidden = false;
  }

  // ---- the link -------------------------------------------------------------------------------

  /**
   * In a link: the reader's text where it differs from the start, and the values of the
   * reader's own uniforms that differ from their annotated defaults (`uniform.<name>`).
   */
  protected override linkExtras(): Record<string, LinkValue> | null {
    const x: Record<string, LinkValue> = {};
    if (this.editor && this.source !== this.startText) x[LINK_SOURCE] = this.source;
    for (const c of this.own?.controls ?? []) {
      const value = this.own!.store.values[c.uniform] as LinkValue;
      if (value !== c.param.default) x[`${LINK_UNIFORM_PREFIX}${c.uniform}`] = value;
    }
    return Object.keys(x).length ? x : null;
  }

  /**
   * A link's text replaces the editor's (it is compiled as typing would be); its uniform values
   * go through the annotation's schema when the text declaring them has been read, as a
   * control's would.
   */
  protected override applyLinkExtras(extras: Readonly<Record<string, unknown>>): string[] {
    const bad: string[] = [];
    for (const [name, value] of Object.entries(extras)) {
      if (name === LINK_SOURCE && typeof value === 'string') this.setLinkedSource(value);
      else if (name.startsWith(LINK_UNIFORM_PREFIX)) this.linkedUniforms[name.slice(LINK_UNIFORM_PREFIX.length)] = value;
      else bad.push(name);
    }
    this.applyLinkedUniforms();
    return bad;
  }

  private setLinkedSource(text: string): void {
    if (this.editor) this.editor.setText(text);
    else this.linkedSource = text;
  }

  /** Linked values for uniforms the current text already declares: its controls are made again with them. */
  private applyLinkedUniforms(): void {
    const own = this.own;
    if (!own || !own.controls.some((c) => c.uniform in this.linkedUniforms)) return;
    this.own = { ...own, key: '' };
    this.updateOwnControls(own.controls);
  }

  // ---- the reader's own controls -------------------------------------------------------------

  private updateOwnControls(controls: Annotated[]): void {
    const key = JSON.stringify(controls.map((c) => c.param));
    if (this.own?.key === key) return;
    const previous = this.own;
    const schema: Record<string, Annotated['param']> = {};
    for (const c of controls) schema[c.uniform] = c.param;
    const store = new ParamStore<Schema>(schema);
    for (const c of controls) {
      const before = previous?.controls.find((p) => p.uniform === c.uniform && p.kind === c.kind);
      if (before) store.set(c.uniform, previous!.store.values[c.uniform], 'property');
      if (c.uniform in this.linkedUniforms) store.set(c.uniform, this.linkedUniforms[c.uniform], 'link');
    }
    this.linkedUniforms = {};
    store.onChange(() => this.applyToView());
    this.own = { store, controls, key };
    const host = this.els.own;
    host.hidden = controls.length === 0;
    const rows = controls.map((c) => {
      const control = schemaControl(store, c.uniform, 'own', (value) => {
        store.set(c.uniform, value, 'control');
        control.sync();
        this.fireChange(`${LINK_UNIFORM_PREFIX}${c.uniform}`, store.values[c.uniform], 'control');
      });
      return control.row;
    });
    host.replaceChildren(...(rows.length ? [fieldset('Your uniforms', rows)] : []));
    this.applyToView();
  }

  private ownUniformValues(): Record<string, ReaderUniformValue> {
    const out: Record<string, ReaderUniformValue> = {};
    for (const c of this.own?.controls ?? []) {
      const value = this.own!.store.values[c.uniform];
      if (c.kind === 'color') out[c.uniform] = hexToLinear(String(value));
      else if (c.kind === 'toggle') out[c.uniform] = c.glslType === 'bool' ? Boolean(value) : value ? 1 : 0;
      else out[c.uniform] = Number(value);
    }
    return out;
  }

  // ---- state -> view -------------------------------------------------------------------------

  private applyToView(): void {
    const p: PlaygroundParams = this.store.values;
    const albedo = hexToLinear(p.albedo);
    this.energy.setMaterial({ albedo, metallic: p.metallic, roughness: p.roughness });
    this.view.setValues({
      albedo,
      metallic: p.metallic,
      roughness: p.roughness,
      lightAzimuth: p.lightAzimuth,
      lightElevation: p.lightElevation,
      lightIntensity: p.lightIntensity,
      exposure: p.exposure,
      toneMapping: p.toneMapping,
      showDifference: p.compare === 'difference',
      overlay: p.overlay,
      differenceScale: this.differenceScale,
      readerUniforms: this.ownUniformValues(),
    });
    this.els.rightLabel.textContent = p.compare === 'difference' ? 'Difference' : 'Reference';
    this.els.scale.hidden = p.compare !== 'difference';
    const label = this.getAttribute('label');
    const description = `Your sphere (left) beside ${p.compare === 'difference' ? 'its difference from the reference' : 'the reference sphere'} (right): albedo ${p.albedo}, metallic ${p.metallic}, roughness ${p.roughness}.`;
    this.canvas.setAttribute('aria-label', label ? `${label}. ${description}` : description);
    this.renderer.invalidate();
  }

  /** After a draw: the overlay counts in words, and the difference scale fitted to what was drawn. */
  private afterDraw(): void {
    const m = this.view.measures;
    if (!m) return;
    const bad = [
      m.nonFinite ? `${m.nonFinite} pixels NaN or infinite` : '',
      m.negative ? `${m.negative} pixels negative` : '',
      m.energyGain ? `${m.energyGain} pixels that reflect more light than arrives` : '',
    ].filter(Boolean);
    this.els.status.textContent = `${bad.length ? `Your sphere has ${bad.join(' and ')}. ` : ''}Largest difference from the reference: ${m.maxDifference.toPrecision(3)}.`;
    if (this.store.values.compare !== 'difference') return;
    const scale = DIFFERENCE_SCALES.find((s) => s >= m.maxDifference) ?? DIFFERENCE_SCALES[DIFFERENCE_SCALES.length - 1]!;
    this.els.scaleText.textContent = `0 to ${scale}: |yours − reference|, summed over R, G and B (linear radiance)`;
    if (scale !== this.differenceScale) {
      this.differenceScale = scale;
      this.applyToView();
    }
  }

  private buildControls(): void {
    const selection = selectControls(this.getAttribute('controls'), PLAYGROUND_CONTROL_GROUPS, PLAYGROUND_SCHEMA, PLAYGROUND_DEFAULT_CONTROLS);
    this.setMessage('controls', selection.message);
    this.els.controls.replaceChildren(
      ...buildControlPanel(this.store, PLAYGROUND_CONTROL_GROUPS, PLAYGROUND_GROUP_LABELS, selection.names, this.controlsShown),
    );
  }
}

/** Bad annotations as editor warnings. */
function annotationWarnings(problems: readonly AnnotationProblem[]): EditorProblem[] {
  return problems.map((p) => ({ ...p, severity: 'warning' }));
}

/** A text that replaces nothing, or a function whose signature matches no library overload, as warnings. */
function signatureWarnings(composed: ReturnType<typeof buildReaderShaders>['composed']): EditorProblem[] {
  const out: EditorProblem[] = composed.mismatched.map((m) => ({
    line: m.line,
    column: 1,
    severity: 'warning',
    message: `${m.declaration} has none of the library's parameter lists, so the library's is drawn: ${m.expected.join('; ')}`,
  }));
  if (composed.replaced.length === 0 && composed.mismatched.length === 0)
    out.push({
      line: 1,
      column: 1,
      severity: 'warning',
      message:
        "This text replaces none of the library's functions: write one with the library's signature (D_GGX, F_Schlick, V_SmithGGXCorrelated, Fd_Lambert, ...).",
    });
  return out;
}

export interface PbrPlayground extends PlaygroundParams {}

defineWidget('pbr-playground', PbrPlayground);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-playground': PbrPlayground;
  }
}
