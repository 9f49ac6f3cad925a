/**
 * The shadow DOM of <pbr-energy>: the headline, then the body (the panels, the legend and the
 * controls are filled in by the element). Two parts, so that in a pair the headlines share a row
 * and the plots start at one height (./styles.css).
 */
export const ENERGY_TEMPLATE = `
  <div class="frame">
    <p class="headline"></p>
    <div class="body">
      <div class="panels"></div>
      <ul class="legend"></ul>
      <p class="busy" aria-live="polite"></p>
      <ul class="messages" role="status" hidden></ul>
      <div class="controls"></div>
    </div>
  </div>`;
