/**
 * The playground's GLSL editor: CodeMirror 6 in the widget's shadow root, with C-like
 * highlighting (@codemirror/lang-cpp: GLSL's syntax is C's), line numbers, bracket matching,
 * undo, search (Ctrl/Cmd-F), inline diagnostics (@codemirror/lint) and a diff against the
 * starting text (@codemirror/merge, unified in the same editor). Tab indents; Escape then Tab
 * moves the focus on, as CodeMirror documents for keyboard users (so Tab never traps anyone).
 */
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { cpp } from '@codemirror/lang-cpp';
import { bracketMatching, defaultHighlightStyle, indentOnInput, syntaxHighlighting } from '@codemirror/language';
import { type Diagnostic, lintGutter, setDiagnostics } from '@codemirror/lint';
import { unifiedMergeView } from '@codemirror/merge';
import { highlightSelectionMatches, searchKeymap } from '@codemirror/search';
import { Compartment, EditorState, type Text } from '@codemirror/state';
import { drawSelection, EditorView, highlightActiveLine, highlightActiveLineGutter, highlightSpecialChars, keymap, lineNumbers } from '@codemirror/view';

export interface EditorProblem {
  line: number;
  column: number;
  message: string;
  hint?: string;
  severity: 'error' | 'warning';
}

export interface GlslEditorOptions {
  parent: HTMLElement;
  root: ShadowRoot;
  text: string;
  /** The editor's accessible name. */
  label: string;
  /** id of an element that describes the editor (the keyboard help). */
  describedBy: string;
  onChange: (text: string) => void;
}

/** Offsets of a 1-based line and column in a document, clamped into it. */
export function problemRange(doc: Text, line: number, column: number): { from: number; to: number } {
  const l = doc.line(Math.min(Math.max(1, line), doc.lines));
  const from = Math.min(l.to, l.from + Math.max(0, column - 1));
  const word = /^\w+/.exec(doc.sliceString(from, l.to))?.[0].length ?? 0;
  return { from, to: word > 0 ? from + word : Math.max(from, Math.min(l.to, from + 1)) };
}

/** Type and line height through CodeMirror's own theme, so its line measurements and the gutter agree. */
const EDITOR_THEME = EditorView.theme({
  '&': { fontSize: 'calc(13px * var(--_text-scale, 1))' },
  '.cm-scroller': { fontFamily: 'ui-monospace, SFMono-Regular, Menlo, Consolas, monospace', lineHeight: '1.45' },
});

export class GlslEditor {
  readonly view: EditorView;
  private readonly diff = new Compartment();

  constructor(o: GlslEditorOptions) {
    this.view = new EditorView({
      root: o.root,
      parent: o.parent,
      state: EditorState.create({
        doc: o.text,
        extensions: [
          lineNumbers(),
          highlightActiveLineGutter(),
          highlightSpecialChars(),
          history(),
          drawSelection(),
          indentOnInput(),
          bracketMatching(),
          highlightActiveLine(),
          highlightSelectionMatches(),
          syntaxHighlighting(defaultHighlightStyle, { fallback: true }),
          cpp(),
          // Wrapped lines and an editor as tall as its text: no scrolled region to reach by keyboard.
          EditorView.lineWrapping,
          EDITOR_THEME,
          lintGutter(),
          keymap.of([...defaultKeymap, ...historyKeymap, ...searchKeymap, indentWithTab]),
          EditorView.contentAttributes.of({ 'aria-label': o.label, 'aria-describedby': o.describedBy }),
          EditorView.updateListener.of((u) => {
            if (u.docChanged) o.onChange(u.state.doc.toString());
          }),
          this.diff.of([]),
        ],
      }),
    });
  }

  get text(): string {
    return this.view.state.doc.toString();
  }

  /** Replace the whole text (reset, an exercise's starter): one undoable change. */
  setText(text: string): void {
    this.view.dispatch({ changes: { from: 0, to: this.view.state.doc.length, insert: text } });
  }

  /** Show these problems inline (replacing the previous ones). */
  showProblems(problems: readonly EditorProblem[]): void {
    const doc = this.view.state.doc;
    const diagnostics: Diagnostic[] = problems.map((p) => ({
      ...problemRange(doc, p.line, p.column),
      severity: p.severity,
      message: p.hint ? `${p.message}\n${p.hint}` : p.message,
    }));
    this.view.dispatch(setDiagnostics(this.view.state, diagnostics));
  }

  /** Show the changes against `original` in the editor (null: hide them). */
  showDiff(original: string | null): void {
    this.view.dispatch({ effects: this.diff.reconfigure(original === null ? [] : unifiedMergeView({ original, mergeControls: false })) });
  }

  focus(): void {
    this.view.focus();
  }

  destroy(): void {
    this.view.destroy();
  }
}
