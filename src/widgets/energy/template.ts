/** The shadow DOM of <pbr-energy> (the panels, the legend and the controls are filled in by the element). */
export const ENERGY_TEMPLATE = `
  <div class="frame">
    <p class="headline"></p>
    <div class="panels"></div>
    <ul class="legend"></ul>
    <p class="busy" aria-live="polite"></p>
    <ul class="messages" role="status" hidden></ul>
    <div class="controls"></div>
  </div>`;
