/**
 * The playground's editor, loaded on demand: CodeMirror (./editor.ts, ~150 kB of gzipped
 * JavaScript with its language, lint and merge packages) is fetched with a dynamic import when
 * the playground first comes within EDITOR_LOAD_MARGIN of the viewport, or when the reader
 * focuses the text before that. Until then the text is shown read-only in a <pre> with a
 * "Loading the editor…" note, and everything else works on the text itself: the playground
 * compiles, draws and checks without waiting for the editor. What the widget asks of the editor
 * meanwhile (a new text, problems to mark, the diff) is kept and applied when it arrives; a
 * focus on the <pre> moves into the editor once it exists.
 */
import type { EditorProblem, GlslEditor, GlslEditorOptions } from './editor';

/** How far outside the viewport a playground starts loading its editor (a screen or so of scrolling ahead). */
export const EDITOR_LOAD_MARGIN = '800px 0px';

export class LazyEditor {
  private editor: GlslEditor | null = null;
  private pendingText: string;
  private pendingProblems: readonly EditorProblem[] = [];
  private pendingDiff: string | null = null;
  private loading: Promise<void> | null = null;
  private readonly fallback: HTMLElement;
  private observer: IntersectionObserver | null = null;
  private destroyed = false;

  /** `near`: the element whose approach to the viewport loads the editor (the widget). */
  constructor(
    private readonly o: GlslEditorOptions,
    near: Element,
  ) {
    this.pendingText = o.text;
    this.fallback = document.createElement('div');
    this.fallback.className = 'editor-fallback';
    const pre = document.createElement('pre');
    pre.tabIndex = 0;
    pre.setAttribute('aria-label', `${o.label} (read-only until the editor has loaded)`);
    pre.setAttribute('aria-describedby', o.describedBy);
    pre.textContent = o.text;
    pre.addEventListener('focus', () => void this.load());
    const note = document.createElement('p');
    note.className = 'editor-loading';
    note.setAttribute('role', 'status');
    note.textContent = 'Loading the editor…';
    this.fallback.append(note, pre);
    o.parent.append(this.fallback);
    if (typeof IntersectionObserver === 'undefined') void this.load();
    else {
      this.observer = new IntersectionObserver(
        (entries) => {
          if (entries.some((e) => e.isIntersecting)) void this.load();
        },
        { rootMargin: EDITOR_LOAD_MARGIN },
      );
      this.observer.observe(near);
    }
  }

  get text(): string {
    return this.editor?.text ?? this.pendingText;
  }

  /** CodeMirror's view, once loaded. */
  get view(): GlslEditor['view'] | null {
    return this.editor?.view ?? null;
  }

  get loaded(): boolean {
    return this.editor !== null;
  }

  /** Replace the whole text; before the editor exists the <pre> shows it and the change is reported as typing would be. */
  setText(text: string): void {
    if (this.editor) {
      this.editor.setText(text);
      return;
    }
    this.pendingText = text;
    this.fallback.querySelector('pre')!.textContent = text;
    this.o.onChange(text);
  }

  showProblems(problems: readonly EditorProblem[]): void {
    if (this.editor) this.editor.showProblems(problems);
    else this.pendingProblems = problems;
  }

  showDiff(original: string | null): void {
    if (this.editor) this.editor.showDiff(original);
    else this.pendingDiff = original;
  }

  /** Load the editor now (once); resolves when it is there. */
  load(): Promise<void> {
    this.observer?.disconnect();
    this.observer = null;
    this.loading ??= import('./editor').then(
      ({ GlslEditor }) => {
        if (this.destroyed) return;
        const hadFocus = this.o.root.activeElement === this.fallback.querySelector('pre');
        this.fallback.remove();
        this.editor = new GlslEditor({ ...this.o, text: this.pendingText });
        this.editor.showProblems(this.pendingProblems);
        if (this.pendingDiff !== null) this.editor.showDiff(this.pendingDiff);
        if (hadFocus) this.editor.focus();
      },
      () => {
        // Offline, say: the text stays readable, and the next focus tries again.
        this.loading = null;
        this.fallback.querySelector('.editor-loading')!.textContent = 'The editor could not load: the text is shown read-only.';
      },
    );
    return this.loading;
  }

  destroy(): void {
    this.destroyed = true;
    this.observer?.disconnect();
    this.editor?.destroy();
  }
}
