/**
 * The shadow DOM of <pbr-lobe>: the polar plot's host, the 3D view (canvas, colour key, help,
 * and the view-angle slider shown in 3D-only mode), legend, readout, messages, the CSV button
 * with the view switch, and the control panel. Ids only need to be unique in the shadow root.
 */
export const LOBE_TEMPLATE = `
  <div class="frame">
    <div class="plot-wrap"></div>
    <div class="view3d" hidden>
      <canvas tabindex="0" role="img" aria-describedby="help3d"></canvas>
      <p class="key3d" aria-hidden="true"><span class="key-normal"></span>n<span class="key-view"></span>v<span class="key-mirror"></span>mirror<span class="key-surface"></span>low to high value</p>
      <p id="help3d" class="sr-only">Arrow keys or dragging orbit the camera.</p>
      <div class="theta3d" hidden></div>
    </div>
    <ul class="legend"></ul>
    <p class="readout"></p>
    <ul class="messages" role="status" hidden></ul>
    <div class="actions"><button type="button" class="csv">Download CSV</button>
      <span class="view-switch"><label for="view-select">View</label><select id="view-select"></select></span></div>
    <div class="controls"></div>
  </div>`;
