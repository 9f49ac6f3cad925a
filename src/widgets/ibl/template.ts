/**
 * The shadow DOM of <pbr-ibl>: the split view and the heat map, the error table, the three
 * images side by side, the current pixel, the pipeline (environment, irradiance, the prefiltered
 * mips, the DFG LUT) and the panel. The mip figures are added by ./mips-view.ts.
 */
export const IBL_TEMPLATE = /* html */ `
<div class="frame" aria-busy="true">
  <p class="caption" hidden></p>
  <p class="status" role="status" aria-live="polite"></p>
  <div class="messages" role="status" hidden><ul></ul></div>
  <section class="compare" aria-label="Split sum against the ground truth">
    <figure class="main">
      <div class="stage">
        <canvas data-view="split" tabindex="0" role="img"></canvas>
        <div class="pick-marker" hidden></div>
      </div>
      <figcaption><span class="what"></span> <span class="hint">(drag or use the arrow keys to move the line)</span></figcaption>
    </figure>
    <figure class="heat">
      <canvas data-view="heat" role="img"></canvas>
      <figcaption><span class="what"></span>
        <span class="legend" aria-hidden="true"><span class="bar"></span><span class="lo">0</span><span class="max"></span></span>
      </figcaption>
    </figure>
  </section>
  <table class="errors"><caption></caption>
    <thead><tr><th scope="col">Method</th><th scope="col">RMSE</th><th scope="col">Max error</th><th scope="col">Precompute</th></tr></thead>
    <tbody></tbody>
  </table>
  <section class="side" aria-label="The three images side by side">
    <figure><canvas data-view="split-sum" role="img"></canvas><figcaption>Split sum (ours)</figcaption></figure>
    <figure><canvas data-view="ground-truth" role="img"></canvas><figcaption>Ground truth (Monte Carlo)</figcaption></figure>
    <figure><canvas data-view="three" role="img"></canvas><figcaption class="three-caption"></figcaption></figure>
  </section>
  <section class="pick" aria-label="Current pixel" hidden></section>
  <details class="pipeline" open>
    <summary>The pipeline, step by step</summary>
    <div class="steps">
      <figure class="wide"><canvas data-view="environment" role="img"></canvas>
        <figcaption>1. The environment (latitude-longitude), as loaded</figcaption></figure>
      <figure class="wide"><canvas data-view="irradiance" role="img"></canvas>
        <figcaption>2. Diffuse irradiance E(n) / π
          <span class="irr-toggle" role="radiogroup" aria-label="Irradiance shown">
            <span><input type="radio" value="sh"><label>SH</label></span>
            <span><input type="radio" value="convolution"><label>convolution</label></span>
            <span><input type="radio" value="difference"><label>difference</label></span>
          </span>
          <span class="irr-legend" hidden>(ramp top: 10% of the brightest irradiance)</span>
        </figcaption></figure>
    </div>
    <h3 class="steps-title">3. The specular prefiltered chain (n = v = R), one mip per roughness</h3>
    <div class="mips"></div>
    <p class="mips-note"></p>
    <div class="lut-box">
      <figure class="lutfig">
        <div class="stage lut-stage">
          <canvas data-view="lut" tabindex="0" role="img"></canvas>
          <div class="lut-marker" hidden title="The current pixel's lookup"></div>
          <div class="lut-cursor" hidden></div>
        </div>
        <figcaption>4. The DFG LUT: n·v → (right), roughness ↑ (up); red = scale A, green = bias B.
          The ring marks the current pixel's lookup.</figcaption>
      </figure>
      <p class="lut-readout" aria-live="polite"></p>
    </div>
  </details>
  <div class="controls"></div>
</div>`;
