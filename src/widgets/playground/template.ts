/** The shadow DOM of <pbr-playground>. */
export const PLAYGROUND_TEMPLATE = `
  <div class="frame">
    <section class="task" hidden aria-label="Exercise">
      <h3 class="task-title"></h3>
      <p class="task-text"></p>
      <p class="passed" hidden>Passed: every check holds.</p>
    </section>
    <div class="editor-pane">
      <div class="toolbar" role="toolbar" aria-label="Editor">
        <button type="button" class="reset">Reset to the start</button>
        <button type="button" class="diff" aria-pressed="false">Show changes from the start</button>
        <span class="compile-status" aria-live="polite"></span>
      </div>
      <div class="editor"></div>
      <p id="editor-help" class="sr-only">GLSL editor. Tab indents; press Escape and then Tab to move on
        to the next control. Ctrl+F searches, Ctrl+Z undoes. Errors are listed under the editor.</p>
      <section class="problems" aria-label="Compile errors" aria-live="polite" hidden>
        <h4 class="problems-title"></h4>
        <ol class="problem-list"></ol>
      </section>
    </div>
    <div class="stage">
      <div class="labels" aria-hidden="true"><span>Yours</span><span class="right-label">Reference</span></div>
      <canvas role="img"></canvas>
      <div class="scale" hidden>
        <span class="scale-bar" aria-hidden="true"></span>
        <span class="scale-text"></span>
      </div>
      <p class="legend">Marked on yours: <span class="swatch nonfinite" aria-hidden="true"></span> NaN or infinite,
        <span class="swatch negative" aria-hidden="true"></span> negative,
        <span class="swatch energy" aria-hidden="true"></span> reflects more than arrives (white furnace at the pixel's n·v).</p>
      <p class="caption" hidden></p>
      <p class="status" aria-live="polite"></p>
    </div>
    <div class="messages" role="status" hidden><ul></ul></div>
    <section class="checks" hidden aria-label="Checks">
      <h4>Checks</h4>
      <ul class="check-list"></ul>
      <p class="hint" hidden></p>
      <button type="button" class="next-hint" hidden>Show a hint</button>
    </section>
    <div class="own-controls" hidden></div>
    <div class="controls"></div>
  </div>`;
