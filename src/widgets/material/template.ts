/** The shadow DOM of <pbr-material>. */
export const MATERIAL_TEMPLATE = `
  <div class="frame">
    <div class="stage">
      <canvas tabindex="0" role="img" aria-describedby="help"></canvas>
      <div class="marker" hidden></div>
      <div class="badge" hidden></div>
    </div>
    <p class="caption" hidden></p>
    <p class="status" aria-live="polite"></p>
    <div class="messages" role="status" hidden><ul></ul></div>
    <div class="controls"></div>
    <section class="pick" hidden aria-label="Picked point"></section>
    <p id="help" class="sr-only">Arrow keys move the light; Shift and arrow keys orbit the camera;
      Enter picks the point at the centre; Escape clears the pick.</p>
  </div>`;
